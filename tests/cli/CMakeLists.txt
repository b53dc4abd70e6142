# formation-cli on bad input: every tests/data/bad/NAME.json with its
# NAME.expected (see tests/data/bad/README.md), usage errors, and generated
# inputs at and beyond the documented limits.
option(FD_SANITIZED "The build uses sanitizers (no ulimit -v in the CLI tests)" OFF)
set(sanitized "")
if(FD_SANITIZED)
  set(sanitized sanitized)
endif()
set(bad_dir ${PROJECT_SOURCE_DIR}/tests/data/bad)
set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/out)
file(GLOB bad_files CONFIGURE_DEPENDS ${bad_dir}/*.json)
list(LENGTH bad_files bad_count)
if(bad_count LESS 30)
  message(FATAL_ERROR "tests/data/bad holds ${bad_count} scenario files, expected at least 30")
endif()
foreach(f IN LISTS bad_files)
  get_filename_component(name ${f} NAME_WE)
  add_test(NAME cli.bad.${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_bad.sh $<TARGET_FILE:formation-cli> ${f} ${out_dir}/bad ${sanitized})
  set_tests_properties(cli.bad.${name} PROPERTIES TIMEOUT 150 LABELS bad-input)
endforeach()
add_test(NAME cli.usage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/usage.sh $<TARGET_FILE:formation-cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/good.json ${out_dir}/usage)
add_test(NAME cli.limits
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/limits.sh $<TARGET_FILE:formation-cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/good.json ${out_dir}/limits ${sanitized})
set_tests_properties(cli.usage PROPERTIES TIMEOUT 600 LABELS bad-input)
set_tests_properties(cli.limits PROPERTIES TIMEOUT 1800 LABELS bad-input)
add_test(NAME cli.generate
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generate.sh $<TARGET_FILE:formation-cli> ${out_dir}/generate)
set_tests_properties(cli.generate PROPERTIES TIMEOUT 300)
add_test(NAME cli.full_disk
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh $<TARGET_FILE:formation-cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/good.json ${out_dir}/full_disk)
