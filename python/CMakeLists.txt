# The Python module `formation` (pybind11): a package in build/python/formation
# (the extension _formation plus the Python files), importable with
# PYTHONPATH=build/python; `cmake --install` copies it into FD_PYTHON_INSTALL_DIR,
# relative to the install prefix by default. setup.py (pip install .) builds the
# target _formation only.

pybind11_add_module(_formation
  src/module.cpp
  src/common.cpp
  src/scenario_bindings.cpp
  src/run_bindings.cpp
  src/sweep_bindings.cpp
  src/simulation_bindings.cpp
)
target_link_libraries(_formation PRIVATE formation_core)
set(FD_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
set_target_properties(_formation PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${FD_PYTHON_DIR}/formation)

# The pure-Python part (and the stubs), copied next to the extension at build time.
set(fd_python_sources
    formation/__init__.py formation/_api.py formation/_classes.py formation/_results.py
    formation/distributed.py formation/_formation.pyi formation/py.typed)
# formation.__version__: the project's version.
configure_file(formation/_version.py.in ${FD_PYTHON_DIR}/formation/_version.py @ONLY)
foreach(f IN LISTS fd_python_sources)
  add_custom_command(OUTPUT ${FD_PYTHON_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${FD_PYTHON_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND fd_python_outputs ${FD_PYTHON_DIR}/${f})
endforeach()
add_custom_target(formation_python ALL DEPENDS ${fd_python_outputs} _formation)

# Relative to the prefix (cmake --install build --prefix P puts it under P), in the interpreter's layout:
# lib/python3.X/dist-packages for Debian's python3 (on its sys.path under /usr and /usr/local),
# lib/python3.X/site-packages otherwise. An absolute path is used as it is.
if(Python3_SITEARCH MATCHES "dist-packages")
  set(fd_python_site dist-packages)
else()
  set(fd_python_site site-packages)
endif()
set(fd_python_rel lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${fd_python_site})
set(FD_PYTHON_INSTALL_DIR ${fd_python_rel} CACHE PATH
    "Where cmake --install puts the Python package formation (relative: under the install prefix)")
if(FD_PYTHON_INSTALL_DIR STREQUAL Python3_SITEARCH)  # the old default (an absolute path) in an existing cache
  set(FD_PYTHON_INSTALL_DIR ${fd_python_rel} CACHE PATH
      "Where cmake --install puts the Python package formation (relative: under the install prefix)" FORCE)
endif()
install(TARGETS _formation LIBRARY DESTINATION ${FD_PYTHON_INSTALL_DIR}/formation)
install(FILES ${fd_python_sources} ${FD_PYTHON_DIR}/formation/_version.py
        DESTINATION ${FD_PYTHON_INSTALL_DIR}/formation)

if(FD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
