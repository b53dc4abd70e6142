# libFuzzer targets for the scenario loader and the expression evaluator.
# A project of its own (clang only), built by scripts/ci-fuzz.sh:
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 && cmake --build build-fuzz
cmake_minimum_required(VERSION 3.22)
project(FormationFuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer); use -DCMAKE_CXX_COMPILER=clang++-14")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE None CACHE STRING "Build type" FORCE)
endif()

# Everything (the core too) gets coverage instrumentation and the sanitizers;
# only the targets link the libFuzzer driver.
set(FD_FUZZ_SANITIZERS "address,undefined" CACHE STRING "sanitizers for the fuzz build")
add_compile_options(-O1 -gline-tables-only -fsanitize=fuzzer-no-link,${FD_FUZZ_SANITIZERS}
                    -fno-sanitize-recover=all -fno-omit-frame-pointer)
add_link_options(-fsanitize=${FD_FUZZ_SANITIZERS})

add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../core ${CMAKE_CURRENT_BINARY_DIR}/core)

foreach(target fuzz_scenario fuzz_expression)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE formation_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
