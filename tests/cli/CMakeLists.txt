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
add_test(NAME cli.analysis_edges
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/analysis_edges.sh $<TARGET_FILE:formation-cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/good.json ${out_dir}/analysis_edges)
set_tests_properties(cli.analysis_edges PROPERTIES TIMEOUT 120)

# --h5 read back with h5py (python3-h5py) and compared with the CSV exactly.
# The first python3 that has h5py and numpy (the Debian one may not be first on PATH).
find_program(FD_PATH_PYTHON python3)
set(fd_h5_python "")
foreach(py IN ITEMS ${FD_PATH_PYTHON} /usr/bin/python3)
  if(NOT fd_h5_python AND EXISTS "${py}")
    execute_process(COMMAND ${py} -c "import h5py, numpy" RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
    if(missing EQUAL 0)
      set(fd_h5_python ${py})
    endif()
  endif()
endforeach()
if(fd_h5_python)
  add_test(NAME cli.h5_roundtrip
           COMMAND ${fd_h5_python} ${CMAKE_CURRENT_SOURCE_DIR}/h5_roundtrip.py $<TARGET_FILE:formation-cli>
                   ${CMAKE_CURRENT_SOURCE_DIR}/good.json ${out_dir}/h5)
  set_tests_properties(cli.h5_roundtrip PROPERTIES TIMEOUT 300)
else()
  message(WARNING "no python3 with h5py and numpy (python3-h5py): cli.h5_roundtrip is not run")
endif()

add_test(NAME cli.estimate
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/estimate.sh $<TARGET_FILE:formation-cli>
                 ${PROJECT_SOURCE_DIR}/examples/fig07-proposed.json ${out_dir}/estimate)
set_tests_properties(cli.estimate PROPERTIES TIMEOUT 300)

add_test(NAME cli.lemma1_counterexample
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/lemma1_counterexample.py $<TARGET_FILE:formation-cli>
                 ${PROJECT_SOURCE_DIR}/tests/data/cases/lemma1-counterexample-3cycle.json ${out_dir}/lemma1_counterexample)
set_tests_properties(cli.lemma1_counterexample PROPERTIES TIMEOUT 300)

add_test(NAME cli.near_kmax_note
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/near_kmax_note.sh $<TARGET_FILE:formation-cli>
                 ${PROJECT_SOURCE_DIR}/tests/data/cases/cycle-0.999999kmax.json)
set_tests_properties(cli.near_kmax_note PROPERTIES TIMEOUT 300)

add_test(NAME cli.sharp_bound
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sharp_bound.sh $<TARGET_FILE:formation-cli>
                 ${PROJECT_SOURCE_DIR}/examples/fig07-proposed.json ${out_dir}/sharp_bound)
set_tests_properties(cli.sharp_bound PROPERTIES TIMEOUT 300)

# commands: the replay through model (1) equals simulate --csv bit for bit; readings; bad input.
add_test(NAME cli.commands
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/commands_replay.py $<TARGET_FILE:formation-cli>
                 ${PROJECT_SOURCE_DIR}/examples ${out_dir}/commands)
set_tests_properties(cli.commands PROPERTIES TIMEOUT 300)

# scripts/slurm: the array tasks as separate processes, the merge job and submit.sh (no Slurm needed).
add_test(NAME cli.slurm_shards
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_shards.sh $<TARGET_FILE:formation-cli>
                 ${PROJECT_SOURCE_DIR}/scripts/slurm ${PROJECT_SOURCE_DIR}/examples/fig07-proposed.json
                 ${out_dir}/slurm_shards)
set_tests_properties(cli.slurm_shards PROPERTIES TIMEOUT 300)

add_test(NAME cli.generate
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generate.sh $<TARGET_FILE:formation-cli> ${out_dir}/generate)
set_tests_properties(cli.generate PROPERTIES TIMEOUT 300)
add_test(NAME cli.full_disk
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh $<TARGET_FILE:formation-cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/good.json ${out_dir}/full_disk)

# sweep and suggest against analyze (every key, exactly), shards, bad arguments.
add_test(NAME cli.design
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/design.py $<TARGET_FILE:formation-cli>
                 ${PROJECT_SOURCE_DIR}/examples ${out_dir}/design)
set_tests_properties(cli.design PROPERTIES TIMEOUT 300)

# d-bar_1: the rule without a declared bound, and leader_velocity.bound (docs/analysis.md, "d-bar_1").
add_test(NAME cli.leader_velocity
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/leader_velocity.py $<TARGET_FILE:formation-cli>
                 ${PROJECT_SOURCE_DIR}/examples ${out_dir}/leader_velocity)

# --threads 1 bounds the nested parallel parts (the Theorem 1 rows): CPU <= 1.2x wall.
add_test(NAME cli.threads
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/threads.py $<TARGET_FILE:formation-cli> ${out_dir}/threads)
set_tests_properties(cli.threads PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# The verb table: --version, --help of every verb, --check of every verb.
add_test(NAME cli.verbs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verbs.sh $<TARGET_FILE:formation-cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/good.json ${out_dir}/verbs ${PROJECT_VERSION} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.verbs PROPERTIES TIMEOUT 120)

# cmake --install (components cli, data): man page, bash completion, examples, Slurm scripts, MIME type.
add_test(NAME cli.install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${out_dir}/install)
set_tests_properties(cli.install PROPERTIES TIMEOUT 120)
add_test(NAME cli.citation
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/citation.py ${PROJECT_SOURCE_DIR}/CITATION.cff ${PROJECT_VERSION})

# Provenance in every output; --merge refuses shards of another version or scenario.
add_test(NAME cli.provenance
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/provenance.py $<TARGET_FILE:formation-cli>
                 ${PROJECT_SOURCE_DIR}/examples ${out_dir}/provenance)
set_tests_properties(cli.provenance PROPERTIES TIMEOUT 300)
# SIGINT/SIGTERM mid-run: exit 128+n, one line, no temporary file, the previous output kept; SIGKILL leaves nothing.
add_test(NAME cli.signals
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/signals.sh $<TARGET_FILE:formation-cli>
                 ${PROJECT_SOURCE_DIR}/examples/fig07-proposed.json ${out_dir}/signals)
set_tests_properties(cli.signals PROPERTIES TIMEOUT 300)
