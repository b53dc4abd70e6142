find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)  # the rows of the Theorem 1 sum run on std::thread
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # the C library (libhdf5-dev)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
find_package(TBB REQUIRED)

add_library(formation_core STATIC
  src/robot_model.cpp
  src/scenario.cpp
  src/scenario_io.cpp
  src/expression.cpp
  src/controller.cpp
  src/laws.cpp
  src/law_proposed.cpp
  src/law_existing.cpp
  src/fast_stepper.cpp
  src/step_kernels.cpp
  src/neighbour_grid.cpp
  src/simulator.cpp
  src/history.cpp
  src/commands.cpp
  src/csv_writer.cpp
  src/h5_writer.cpp
  src/analysis.cpp
  src/pipeline.cpp
  src/analysis_premises.cpp
  src/settling.cpp
  src/sweep.cpp
  src/sweep_json.cpp
  src/suggest_graph.cpp
  src/suggest_kappa.cpp
  src/suggest_json.cpp
  src/theorem1.cpp
  src/theorem1_rows.cpp
  src/theorem1_reference.cpp
  src/theorem1_series.cpp
  src/report_json.cpp
  src/generate.cpp
  src/estimate.cpp
  src/estimate_json.cpp
  src/printable.cpp
  src/atomic_file.cpp
)
target_include_directories(formation_core PUBLIC include)
target_link_libraries(formation_core
  PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE Boost::boost nlohmann_json::nlohmann_json PkgConfig::MUPARSER PkgConfig::HDF5 TBB::tbb)
set_target_properties(formation_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The hot loops (simulation step, Theorem 1 blocks) vectorise at -O3; the
# arithmetic is the same (no fast-math, no FMA contraction in ISO mode;
# -fno-math-errno and -fno-trapping-math only drop errno and exception-flag
# semantics so that sqrt is one instruction and selects need no branch:
# every value stays the same, which the equality tests check).
set_source_files_properties(src/theorem1.cpp PROPERTIES COMPILE_OPTIONS "-O3")
set_source_files_properties(src/theorem1_rows.cpp PROPERTIES COMPILE_OPTIONS "-O3")
set_source_files_properties(src/fast_stepper.cpp PROPERTIES COMPILE_OPTIONS "-O3")
set_source_files_properties(src/step_kernels.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
