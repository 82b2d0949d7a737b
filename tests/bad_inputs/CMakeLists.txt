# The CLI bad-input corpus (issue 9 §2): cases.tsv lists each case (command line with {DIR} = files/,
# {OUT} = a fresh scratch folder, expected exit status, expected message substring); run_cases.py
# runs them with a timeout each and checks status, message, no crash and no partial output.
find_program(STEADYMAP_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(STEADYMAP_PYTHON3)
  add_test(NAME bad_inputs.cli
           COMMAND ${STEADYMAP_PYTHON3} -s ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.py
                   --steadymap $<TARGET_FILE:steadymap> --cases ${CMAKE_CURRENT_SOURCE_DIR}/cases.tsv
                   --files ${CMAKE_CURRENT_SOURCE_DIR}/files --scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch
                   --shared-data ${STEADYMAP_SHARED_DATA})
  set_tests_properties(bad_inputs.cli PROPERTIES TIMEOUT 600 LABELS bad_inputs)
endif()
