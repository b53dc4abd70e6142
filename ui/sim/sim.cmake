# Simulation, checks and plots of the designer. Included by
# ui/CMakeLists.txt; adds its sources to formation_ui.
find_package(Qt6 REQUIRED COMPONENTS Widgets Concurrent PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)

set(_fd_ui "${CMAKE_CURRENT_LIST_DIR}/..")
set(FD_SIM_SOURCES
  ${_fd_ui}/sim/simresult.h
  ${_fd_ui}/sim/simcompute.h ${_fd_ui}/sim/simcompute.cpp
  ${_fd_ui}/sim/simworker.h ${_fd_ui}/sim/simworker.cpp
  ${_fd_ui}/sim/simmodel.h ${_fd_ui}/sim/simmodel.cpp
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
  ${_fd_ui}/sim/simdocks.h ${_fd_ui}/sim/simdocks.cpp
)
target_sources(formation_ui PRIVATE ${FD_SIM_SOURCES})
target_include_directories(formation_ui PUBLIC ${_fd_ui})
target_link_libraries(formation_ui PUBLIC formation_core Qt6::Widgets Qt6::Concurrent Qt6::PrintSupport
  QCustomPlotQt6::QCustomPlotQt6)
set_target_properties(formation_ui PROPERTIES AUTOMOC ON)
