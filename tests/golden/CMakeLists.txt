find_package(nlohmann_json 3.10 REQUIRED)
add_executable(golden_tests golden_test.cpp)
target_link_libraries(golden_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(golden_tests PRIVATE
  FD_CLI_PATH="$<TARGET_FILE:formation-cli>"
  FD_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/tests/data/golden")
add_dependencies(golden_tests formation-cli)
gtest_discover_tests(golden_tests DISCOVERY_TIMEOUT 60)
