# Google Benchmark programs (built by default, not run by ctest):
#   bench_simulation  one step and whole runs, FastStepper vs FormationController
#   bench_analysis    Theorem 1 sum, (C1)/(C2) check
find_package(benchmark REQUIRED)
foreach(name bench_simulation bench_analysis)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE formation_core benchmark::benchmark)
endforeach()
