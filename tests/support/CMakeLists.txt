# Test oracles: the straightforward Theorem 1 sum and the column-blocked one
# theorem1Sum() replaced, kept out of the production library. The equality
# tests (tests/fastpath, tests/core) compare with them and bench_analysis uses
# them as its baselines. They reuse the core's private series helpers.
add_library(formation_oracles STATIC theorem1_reference.cpp theorem1_columns.cpp)
target_include_directories(formation_oracles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                                             PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(formation_oracles PUBLIC formation_core)
# At -O3 like the production series (core/CMakeLists.txt), so the baselines are fair.
set_source_files_properties(theorem1_columns.cpp PROPERTIES COMPILE_OPTIONS "-O3")
