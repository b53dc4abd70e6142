# scripts/slurm on a real single-node Slurm started by the test itself (slurm-wlm and munge, as
# scripts/setup.sh installs them); SKIP (77) with the reason where the daemons cannot start.
add_test(NAME cluster.slurm
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster.sh $<TARGET_FILE:formation-cli>
                 ${PROJECT_SOURCE_DIR}/scripts/slurm ${PROJECT_SOURCE_DIR}/examples/fig07-proposed.json
                 ${CMAKE_CURRENT_BINARY_DIR}/out/slurm)
set_tests_properties(cluster.slurm PROPERTIES TIMEOUT 600 LABELS cluster SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
