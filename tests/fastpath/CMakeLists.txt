# Equality tests of the fast paths against the straightforward reference.
add_executable(fastpath_tests fast_stepper_test.cpp neighbour_grid_test.cpp theorem1_fast_test.cpp)
target_link_libraries(fastpath_tests PRIVATE formation_core GTest::gtest_main)
gtest_discover_tests(fastpath_tests)
