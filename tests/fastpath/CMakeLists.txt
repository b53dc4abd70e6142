# Equality tests of the fast paths against the straightforward reference.
find_package(TBB REQUIRED)
add_executable(fastpath_tests concurrent_simulate_test.cpp fast_stepper_test.cpp neighbour_grid_test.cpp theorem1_fast_test.cpp)
target_link_libraries(fastpath_tests PRIVATE formation_oracles TBB::tbb GTest::gtest_main)
gtest_discover_tests(fastpath_tests)
