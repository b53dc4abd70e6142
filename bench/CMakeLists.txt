# Google Benchmark programs (built by default, not run by ctest):
#   bench_simulation  one step and whole runs, FastStepper vs FormationController
#   bench_analysis    Theorem 1 sum, (C1)/(C2) check
#   bench_estimate    10 000 samples of the estimate of E against one analyze run
#   bench_design      a 100-point kappa sweep against one analyze, edge ranking, kappa advice
#   bench_ui          designer frames while playing, mouse moves while dragging (GUI only)
find_package(benchmark REQUIRED)
foreach(name bench_simulation bench_analysis bench_estimate bench_design)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE formation_core benchmark::benchmark)
endforeach()
target_link_libraries(bench_analysis PRIVATE formation_oracles)  # the Theorem 1 baselines (tests/support)
target_compile_definitions(bench_estimate PRIVATE FD_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")

# bench_ui needs the designer library, so it is built only with FD_BUILD_GUI.
if(TARGET formation_ui)
  add_executable(bench_ui bench_ui.cpp)
  target_link_libraries(bench_ui PRIVATE formation_ui benchmark::benchmark)
endif()
