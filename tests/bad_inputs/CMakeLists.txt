# The CLI bad-input corpus: each cases*.tsv lists cases (command line with {DIR} = a copy of files/,
# {OUT} = a fresh scratch folder, expected exit status, expected message substring); run_cases.py
# runs them with a timeout each and checks status, message, no crash, no partial output and that no
# input changed. One ctest per file, so the files run in parallel.
find_program(STEADYMAP_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(STEADYMAP_PYTHON3)
  file(GLOB case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases*.tsv)
  foreach(case_file IN LISTS case_files)
    get_filename_component(case_set ${case_file} NAME_WE)
    string(REPLACE "cases" "cli" test_name ${case_set})
    add_test(NAME bad_inputs.${test_name}
             COMMAND ${STEADYMAP_PYTHON3} -s ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.py
                     --steadymap $<TARGET_FILE:steadymap> --cases ${case_file}
                     --files ${CMAKE_CURRENT_SOURCE_DIR}/files --tests ${PROJECT_SOURCE_DIR}/tests
                     --scratch ${CMAKE_CURRENT_BINARY_DIR}/scratch_${case_set}
                     --shared-data ${STEADYMAP_SHARED_DATA})
    set_tests_properties(bad_inputs.${test_name} PROPERTIES TIMEOUT 600 LABELS bad_inputs)
  endforeach()
endif()
