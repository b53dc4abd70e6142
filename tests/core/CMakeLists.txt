find_package(nlohmann_json 3.10 REQUIRED)  # the sweep test reads the JSON it checks
add_executable(core_tests
  robot_model_test.cpp
  commands_test.cpp
  controller_test.cpp
  simulator_test.cpp
  csv_writer_test.cpp
  h5_writer_test.cpp
  analysis_test.cpp
  theorem1_test.cpp
  theorem1_sharp_test.cpp
  quantization_inf_test.cpp
  lemma1_certified_test.cpp
  premises_test.cpp
  scenario_io_test.cpp
  expression_test.cpp
  laws_test.cpp
  estimate_test.cpp
  rotation_test.cpp
  settling_test.cpp
  settling_worst_test.cpp
  sweep_test.cpp
  suggest_test.cpp
  printable_test.cpp
  atomic_file_test.cpp
  rules_test.cpp
)
target_link_libraries(core_tests PRIVATE formation_oracles GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(core_tests PRIVATE FD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
