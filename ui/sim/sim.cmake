# Simulation, checks and plots of the designer (issue 4). Included by
# ui/CMakeLists.txt; adds its sources to formation_ui (or to FD_SIM_TARGET).
if(NOT DEFINED FD_SIM_TARGET)
  set(FD_SIM_TARGET formation_ui)
endif()
find_package(Qt6 REQUIRED COMPONENTS Widgets Concurrent PrintSupport Svg)
find_package(QCustomPlotQt6 REQUIRED)

set(_fd_ui "${CMAKE_CURRENT_LIST_DIR}/..")
set(FD_SIM_SOURCES
  ${_fd_ui}/sim/simresult.h
  ${_fd_ui}/sim/simcompute.h ${_fd_ui}/sim/simcompute.cpp
  ${_fd_ui}/sim/simworker.h ${_fd_ui}/sim/simworker.cpp
  ${_fd_ui}/sim/simulationmodel.h ${_fd_ui}/sim/simulationmodel.cpp
  ${_fd_ui}/sim/checks.h ${_fd_ui}/sim/checks.cpp
  ${_fd_ui}/sim/simoverlayitems.h ${_fd_ui}/sim/simoverlayitems.cpp
  ${_fd_ui}/sim/simoverlay.h ${_fd_ui}/sim/simoverlay.cpp
  ${_fd_ui}/sim/simcontrols.h ${_fd_ui}/sim/simcontrols.cpp
  ${_fd_ui}/sim/simexport.h ${_fd_ui}/sim/simexport.cpp
  ${_fd_ui}/panels/checkspanel.h ${_fd_ui}/panels/checkspanel.cpp
  ${_fd_ui}/plots/historyseries.h ${_fd_ui}/plots/historyseries.cpp
  ${_fd_ui}/plots/plotcontent.h ${_fd_ui}/plots/plotcontent.cpp
  ${_fd_ui}/plots/simplot.h ${_fd_ui}/plots/simplot.cpp
  ${_fd_ui}/plots/plotpanel.h ${_fd_ui}/plots/plotpanel.cpp
)
if(FD_SIM_TARGET STREQUAL "formation_ui")
  # Needs the designer's MainWindow and Document.
  list(APPEND FD_SIM_SOURCES ${_fd_ui}/sim/simulationdocks.h ${_fd_ui}/sim/simulationdocks.cpp)
endif()
target_sources(${FD_SIM_TARGET} PRIVATE ${FD_SIM_SOURCES})
target_include_directories(${FD_SIM_TARGET} PUBLIC ${_fd_ui})
target_link_libraries(${FD_SIM_TARGET} PUBLIC formation_core Qt6::Widgets Qt6::Concurrent Qt6::PrintSupport Qt6::Svg
  QCustomPlotQt6::QCustomPlotQt6)
set_target_properties(${FD_SIM_TARGET} PROPERTIES AUTOMOC ON)
