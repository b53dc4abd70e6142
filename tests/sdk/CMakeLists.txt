# The installed C++ SDK used by a project of its own (consumer.sh).
add_test(NAME sdk.consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer.sh ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 $<TARGET_FILE:formation-cli> ${PROJECT_SOURCE_DIR}/examples/fig07-proposed.json
                 ${CMAKE_CURRENT_BINARY_DIR}/out "${CMAKE_CXX_COMPILER_LAUNCHER}")
set_tests_properties(sdk.consumer PROPERTIES TIMEOUT 600 LABELS sdk)
