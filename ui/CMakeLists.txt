# Designer library (formation_ui): document, undo commands, canvas, panels,
# main window. See docs in the headers; app/designer_main.cpp is the thin exe.
find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets Svg PrintSupport Concurrent)
find_package(QCustomPlotQt6 REQUIRED)

set(CMAKE_AUTOMOC ON)

add_library(formation_ui STATIC
  document.h document.cpp
  commands/command.h
  commands/addrobot.h commands/addrobot.cpp
  commands/removerobots.h commands/removerobots.cpp
  commands/moverobots.h commands/moverobots.cpp
  commands/rotaterobot.h commands/rotaterobot.cpp
  commands/movetargets.h commands/movetargets.cpp
  commands/connectrobots.h commands/connectrobots.cpp
  commands/disconnectrobots.h commands/disconnectrobots.cpp
  commands/changeparameter.h commands/changeparameter.cpp
  commands/changeexpression.h commands/changeexpression.cpp
  commands/setlaw.h commands/setlaw.cpp
  commands/setavoidance.h commands/setavoidance.cpp
  commands/formationfrompositions.h commands/formationfrompositions.cpp
  commands/renamescenario.h commands/renamescenario.cpp
  commands/setleader.h commands/setleader.cpp
  canvas/canvas.h
  canvas/robotitem.h canvas/robotitem.cpp
  canvas/targetitem.h canvas/targetitem.cpp
  canvas/edgeitem.h canvas/edgeitem.cpp
  canvas/formationscene.h canvas/formationscene.cpp
  canvas/canvasview.h canvas/canvasview.cpp
  canvas/canvasmenu.h canvas/canvasmenu.cpp
  canvas/tool.h canvas/selecttool.cpp canvas/addrobottool.cpp canvas/connecttool.cpp
  panels/expressionfield.h panels/expressionfield.cpp
  panels/parameterpanel.h panels/parameterpanel.cpp
  icons.h icons.cpp
  filecontroller.h filecontroller.cpp
  atomicwrite.h
  shortcutfilter.h shortcutfilter.cpp
  shortcutsdialog.h shortcutsdialog.cpp
  mainwindow.h mainwindow.cpp
  estimate/estimatedialog.h estimate/estimatedialog.cpp
)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim/sim.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/recovery/recovery.cmake)

target_include_directories(formation_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(formation_ui
  PUBLIC formation_core Qt6::Widgets Qt6::Svg Qt6::PrintSupport Qt6::Concurrent QCustomPlotQt6::QCustomPlotQt6)
# Examples are found next to the installed binary (../share/formation-designer/examples)
# and, for a build tree, in the source tree.
target_compile_definitions(formation_ui PRIVATE FD_SOURCE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/ DESTINATION share/formation-designer/examples
        FILES_MATCHING PATTERN "*.json")
