# Designer library (formation_ui): everything the designer shows. This file
# lists the top-level pieces (document, file controller, main window and the
# assembly of its docks); each folder's CMakeLists.txt lists its own sources.
# app/designer_main.cpp is the thin executable.
find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Svg PrintSupport Concurrent)
find_package(QCustomPlotQt6 REQUIRED)
find_package(TBB REQUIRED)  # the simulation worker's low-priority arena (sim/simworker.cpp)

set(CMAKE_AUTOMOC ON)

add_library(formation_ui STATIC
  document.h document.cpp
  icons.h icons.cpp
  filecontroller.h filecontroller.cpp
  atomicwrite.h
  shortcutfilter.h shortcutfilter.cpp
  shortcutsdialog.h shortcutsdialog.cpp
  mainwindow.h mainwindow.cpp
  docklayout.h docklayout.cpp
  simdocks.h simdocks.cpp
  exportactions.h exportactions.cpp
  batch.h batch.cpp
  suggestions.h suggestions.cpp
  designerwindow.h designerwindow.cpp
)
add_subdirectory(commands)  # one QUndoCommand per file pair
add_subdirectory(canvas)    # the design canvas: scene, items, tools
add_subdirectory(panels)    # parameter panel, expression field, checks panel
add_subdirectory(sim)       # the simulation model: worker, pipeline call, result, checks
add_subdirectory(playback)  # views of a run: canvas overlay, play controls, run export
add_subdirectory(plots)     # the plots dock
add_subdirectory(estimate)  # the estimate-of-E dialog
add_subdirectory(design)    # the Design dock: sweeps and their plots
add_subdirectory(report)    # the PDF report
add_subdirectory(recovery)  # autosave and the recovery prompt

target_include_directories(formation_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(formation_ui
  PUBLIC formation_core Qt6::Widgets Qt6::Svg Qt6::PrintSupport Qt6::Concurrent QCustomPlotQt6::QCustomPlotQt6
  PRIVATE TBB::tbb)
# Examples are found next to the installed binary (../share/formation-designer/examples)
# and, for a build tree, in the source tree (only the file controller needs the path).
set_source_files_properties(filecontroller.cpp PROPERTIES
  COMPILE_DEFINITIONS FD_SOURCE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION share/formation-designer/examples
        FILES_MATCHING PATTERN "*.json")
