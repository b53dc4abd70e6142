add_executable(core_tests smoke_test.cpp)
target_link_libraries(core_tests PRIVATE formation_core GTest::gtest_main)
gtest_discover_tests(core_tests)
