# Tests of the simulation views (issue 4), QTest, offscreen.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)
if(NOT TARGET formation_ui)
  # The designer library is not there yet: build the simulation sources alone.
  add_library(formation_sim_dev STATIC)
  set(FD_SIM_TARGET formation_sim_dev)
  include(${CMAKE_CURRENT_SOURCE_DIR}/../../ui/sim/sim.cmake)
  set(FD_SIM_LIB formation_sim_dev)
else()
  set(FD_SIM_LIB formation_ui)
endif()

function(fd_sim_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${FD_SIM_LIB} Qt6::Test)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_compile_definitions(${name} PRIVATE FD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
endfunction()

fd_sim_test(sim_model_test)
fd_sim_test(sim_views_test)
fd_sim_test(plots_test)
