# Tests of the simulation model, views and pipeline, QTest, offscreen.
find_package(Qt6 REQUIRED COMPONENTS Test Widgets)

function(fd_sim_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE formation_ui Qt6::Test)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_compile_definitions(${name} PRIVATE FD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/../data")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 120)
endfunction()

fd_sim_test(sim_model_test)
fd_sim_test(sim_views_test)
fd_sim_test(plots_test)
fd_sim_test(sim_checks_test)
# largeScenarioGetsItsBounds sums three series (21), the sharp bound and the certified Lemma 1 at
# n = 2100: about 27 s of CPU, more on a loaded machine.
set_tests_properties(sim_checks_test PROPERTIES TIMEOUT 300)
