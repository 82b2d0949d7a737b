# End-to-end tests: the whole pipeline through the CLI (needs every module).
add_test(NAME e2e_experiment_tiny
  COMMAND ${CMAKE_COMMAND} -DSTEADYMAP=$<TARGET_FILE:steadymap> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/experiment_tiny
          -DPYTHON=/usr/bin/python3 -P ${CMAKE_CURRENT_SOURCE_DIR}/experiment_tiny.cmake)
set_tests_properties(e2e_experiment_tiny PROPERTIES TIMEOUT 600 LABELS e2e)

# Crash safety and output errors on one simulated tiny data set, written once.
set(TINY_DATA ${CMAKE_CURRENT_BINARY_DIR}/tiny_data)
add_test(NAME e2e_tiny_data
  COMMAND /bin/sh -c "rm -rf '${TINY_DATA}' && '$<TARGET_FILE:steadymap>' simulate --preset tiny --out '${TINY_DATA}' --quiet")
set_tests_properties(e2e_tiny_data PROPERTIES FIXTURES_SETUP tiny_data LABELS e2e)
add_test(NAME e2e_output_errors
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/output_errors.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/output_errors)
add_test(NAME e2e_kill_resume
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/kill_resume)
# Two worlds (the fixture's and one more seed) x two localiser profiles, cut short.
add_test(NAME e2e_experiment_worlds
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/experiment_worlds.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/experiment_worlds)
# Clean interrupts, nothing left behind, "say when localisation did not work".
add_test(NAME e2e_stale_and_silent
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/stale_and_silent.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/stale_and_silent)
set_tests_properties(e2e_output_errors e2e_kill_resume e2e_stale_and_silent e2e_experiment_worlds PROPERTIES FIXTURES_REQUIRED tiny_data TIMEOUT 600 LABELS e2e)
# One recording counts once (build, merge), special outputs written through, outputs never one file.
add_test(NAME e2e_same_recording
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/same_recording.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/same_recording)
set_tests_properties(e2e_same_recording PROPERTIES FIXTURES_REQUIRED tiny_data TIMEOUT 600 LABELS e2e)
# A map's recorded command line holds every option given; a plan forwards the builds' options.
add_test(NAME e2e_provenance
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/provenance.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/provenance)
set_tests_properties(e2e_provenance PROPERTIES FIXTURES_REQUIRED tiny_data TIMEOUT 300 LABELS e2e)
# A KITTI sequence and a PCD folder through build -> localize -> evaluate.
add_test(NAME e2e_sources
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/sources.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/sources)
set_tests_properties(e2e_sources PROPERTIES FIXTURES_REQUIRED tiny_data TIMEOUT 600 LABELS e2e)
# A simulated traversal as ROS 2 bags (MCAP): the same map and localisation; broken bags refused.
add_test(NAME e2e_bags
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/bags.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/bags)
set_tests_properties(e2e_bags PROPERTIES FIXTURES_REQUIRED tiny_data TIMEOUT 600 LABELS e2e)
# Kill points scale with a reference run's wall time: keep the other heavy end-to-end runs apart.
set_tests_properties(e2e_kill_resume e2e_experiment_tiny e2e_experiment_worlds PROPERTIES RESOURCE_LOCK e2e_timing)
# Progress to a pipe: plain lines, no \r; --quiet: none.
add_test(NAME e2e_progress_plain
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/progress_plain.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/progress_plain)
set_tests_properties(e2e_progress_plain PROPERTIES FIXTURES_REQUIRED tiny_data TIMEOUT 600 LABELS e2e)
# The experiment and a city-scale build plan through the scripts of --emit, on a one-node
# Slurm cluster the test starts (slurm-wlm, munge) and on GNU parallel, against the same plans run
# here with --jobs 2 (the fixture, which also checks the merge against one build of both traversals).
# The engine tests skip (77) only when their packages are not installed (scripts/install_deps.sh).
add_test(NAME e2e_cluster_local
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/cluster_local.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/cluster_local)
set_tests_properties(e2e_cluster_local PROPERTIES FIXTURES_REQUIRED tiny_data FIXTURES_SETUP cluster_reference TIMEOUT 300 LABELS e2e)
foreach(engine slurm parallel)
  add_test(NAME e2e_cluster_${engine}
    COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/cluster_engines.py --engine ${engine} --steadymap $<TARGET_FILE:steadymap>
            --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/cluster_${engine} --reference ${CMAKE_CURRENT_BINARY_DIR}/cluster_local)
  set_tests_properties(e2e_cluster_${engine} PROPERTIES FIXTURES_REQUIRED "tiny_data;cluster_reference" SKIP_RETURN_CODE 77
                       TIMEOUT 300 LABELS e2e)
endforeach()
set_tests_properties(e2e_cluster_local e2e_cluster_slurm e2e_cluster_parallel PROPERTIES RESOURCE_LOCK e2e_timing)
# The experiment's inputs known by content (a scan rewritten with its size and mtime kept re-runs the
# jobs that read it), and no results left looking current after a failed run.
add_test(NAME e2e_experiment_content
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/experiment_content.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/experiment_content)
set_tests_properties(e2e_experiment_content PROPERTIES FIXTURES_REQUIRED tiny_data TIMEOUT 600 LABELS e2e)
# The experiment on a KITTI data set and a PCD data set (written from the fixture's scans).
add_test(NAME e2e_experiment_sources
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/experiment_sources.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/experiment_sources)
set_tests_properties(e2e_experiment_sources PROPERTIES FIXTURES_REQUIRED tiny_data TIMEOUT 600 LABELS e2e)
# Localisation that is not in this map says so: a traversal of another world, or kilometres away,
# fails `localize --strict`; one of the same world passes with both measures in its JSON summary.
add_test(NAME e2e_not_this_map
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/not_this_map.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --work ${CMAKE_CURRENT_BINARY_DIR}/not_this_map)
set_tests_properties(e2e_not_this_map PROPERTIES FIXTURES_REQUIRED tiny_data TIMEOUT 300 LABELS e2e)
# Both localiser profiles through the CLI: the same TUM with 1 and 2 threads, and the recorded estimates.
add_test(NAME e2e_localize_golden
  COMMAND /usr/bin/python3 -s ${CMAKE_CURRENT_SOURCE_DIR}/localize_golden.py --steadymap $<TARGET_FILE:steadymap>
          --data ${TINY_DATA} --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/localize_golden)
set_tests_properties(e2e_localize_golden PROPERTIES FIXTURES_REQUIRED tiny_data TIMEOUT 600 LABELS e2e)
