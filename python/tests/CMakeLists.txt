# The module's pytest suites and the examples/python scripts, run by ctest
# with PYTHONPATH=build/python (headless matplotlib: MPLBACKEND=Agg).

set(fd_python_env
    PYTHONPATH=${FD_PYTHON_DIR}
    FORMATION_CLI=$<TARGET_FILE:formation-cli>
    FD_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    MPLBACKEND=Agg
    PYTHONDONTWRITEBYTECODE=1
    FD_BUILD_DIR=${PROJECT_BINARY_DIR}
    FD_VERSION=${PROJECT_VERSION}
    FD_PYTHON_INSTALL_DIR=${FD_PYTHON_INSTALL_DIR}
    "FD_PIP_CMAKE_ARGS=-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DFD_WERROR=${FD_WERROR}")
foreach(suite cli_equality distributed errors setters simulation sweep threads
        pickling pitfalls interrupt results stubs install)
  add_test(NAME python.${suite}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py)
  set_tests_properties(python.${suite} PROPERTIES ENVIRONMENT "${fd_python_env}" TIMEOUT 900 LABELS python)
endforeach()
# A real LocalCluster of two worker processes (offline, on 127.0.0.1); its workers find the module through
# PYTHONPATH above.
set_tests_properties(python.distributed python.pickling PROPERTIES TIMEOUT 300)
# cmake --install writes into the build directory: not beside another install.
set_tests_properties(python.install PROPERTIES RUN_SERIAL TRUE)

# pip install . into a venv: configures and builds formation_core and the module again (through ccache
# when it is configured, -j2): minutes on a cold cache, so it has the label `pip` (ctest -LE pip skips it).
add_test(NAME python.pip
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -s -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_pip.py)
set_tests_properties(python.pip PROPERTIES ENVIRONMENT "${fd_python_env}" TIMEOUT 3600 LABELS "python;pip"
                     RUN_SERIAL TRUE)

set(fd_example_out ${PROJECT_BINARY_DIR}/python/examples)
file(GLOB fd_python_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
foreach(script IN LISTS fd_python_examples)
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME python.example.${name}
           COMMAND ${Python3_EXECUTABLE} ${script} --out ${fd_example_out}/${name}.png --quick
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.example.${name} PROPERTIES ENVIRONMENT "${fd_python_env}" TIMEOUT 900 LABELS python)
endforeach()
