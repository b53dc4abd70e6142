cmake_minimum_required(VERSION 3.22)
project(FormationDesigner VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(FD_BUILD_GUI "Build the Qt designer (ui/ and formation-designer)" ON)
option(FD_BUILD_TESTS "Build the tests" ON)
option(FD_BUILD_BENCH "Build the benchmarks" ON)
option(FD_WERROR "Treat compiler warnings as errors (on in .ci/run)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(FD_WERROR)
  add_compile_options(-Werror)
endif()

include(GNUInstallDirs)  # CMAKE_INSTALL_BINDIR, _LIBDIR, _INCLUDEDIR, _DATADIR, _MANDIR
enable_testing()
add_subdirectory(core)
if(FD_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

# The Python module (python/): on when pybind11 and the Python headers are found.
# python3-numpy, -pytest and -matplotlib are Debian's, installed for /usr/bin/python3;
# another python3 earlier in PATH (pyenv, conda) may lack them, so that one is preferred.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
# Off in sanitizer builds (scripts/ci-sanitize.sh): an ASan-built module cannot load into python3.
if(Python3_FOUND AND pybind11_FOUND AND NOT FD_SANITIZED)
  set(fd_python_default ON)
else()
  set(fd_python_default OFF)
endif()
option(FD_BUILD_PYTHON "Build the Python module formation (python/)" ${fd_python_default})
if(FD_BUILD_PYTHON)
  if(NOT (Python3_FOUND AND pybind11_FOUND))
    message(FATAL_ERROR "FD_BUILD_PYTHON needs python3-dev and pybind11-dev")
  endif()
  add_subdirectory(python)
endif()
if(FD_BUILD_TESTS OR FD_BUILD_BENCH)
  add_subdirectory(tests/support)  # the test oracles, also the benchmarks' baselines
endif()
if(FD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(FD_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Installed with the programs: the Python examples, the Slurm scripts
# (docs/cli.md "Installing").
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/python DESTINATION ${CMAKE_INSTALL_DATADIR}/formation-designer/examples
        COMPONENT data FILES_MATCHING PATTERN "*.py")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scripts/slurm/ DESTINATION ${CMAKE_INSTALL_DATADIR}/formation-designer/slurm
        USE_SOURCE_PERMISSIONS COMPONENT cli)
