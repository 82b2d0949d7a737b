# ctest driver of `steadymap localize` on the simulator's tiny preset: a map of day 0 (δm = S),
# then day 1 localised from the paper's start (uniform ±20 m, [0, 2π)) with two methods.
# Bound: ATE RMSE after convergence < 0.5 m. Measured with seeds 1-8 on the first 300 scans:
# 0.16-0.29 m (converged after 1.2-2.5 s); 0.5 m is under one 0.6 m map cell, and about twice
# the worst seed.
# Arguments: -DSTEADYMAP= -DKIDNAPPED= (tests/pipeline/localize_kidnapped.cc) -DWORK=
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(run step)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${step} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "${step}:\n${out}")
  set(last_output "${out}" PARENT_SCOPE)
endfunction()
run("simulate" ${STEADYMAP} simulate --preset tiny --out ${WORK}/sim --quiet)
file(GLOB traversals LIST_DIRECTORIES true ${WORK}/sim/*-radar-oxford-10k)
list(SORT traversals)
list(GET traversals 0 day0)
list(GET traversals 1 day1)
run("build" ${STEADYMAP} build --traversal ${day0} --map-type static --poses truth --max-scans 400 -q -o ${WORK}/static.h5)
foreach(method combined baseline)
  run("localize ${method}" ${STEADYMAP} localize --map ${WORK}/static.h5 --traversal ${day1} --method ${method}
      --reference ${day1}/truth/poses_velodyne.tum --max-scans 300 -q -o ${WORK}/${method}.tum --log ${WORK}/${method}.csv)
  if(NOT last_output MATCHES "wrote [^\n]*: 300 poses")
    message(FATAL_ERROR "localize ${method}: expected 300 poses")
  endif()
  if(NOT last_output MATCHES "converged yes after [0-9.]+ s, ATE RMSE from then on ([0-9.]+) m")
    message(FATAL_ERROR "localize ${method}: did not converge")
  endif()
  if(CMAKE_MATCH_1 GREATER_EQUAL 0.5)
    message(FATAL_ERROR "localize ${method}: ATE RMSE after convergence ${CMAKE_MATCH_1} m, expected < 0.5 m")
  endif()
  file(STRINGS ${WORK}/${method}.tum rows)
  list(LENGTH rows n)
  if(NOT n EQUAL 300)
    message(FATAL_ERROR "${method}.tum: expected 300 rows, found ${n}")
  endif()
endforeach()
# --start-scan: localisation starts at the K-th scan (stamps from velodyne_left.timestamps, every
# tiny scan lies within the INS span), and a K beyond the traversal is refused.
run("localize --start-scan" ${STEADYMAP} localize --map ${WORK}/static.h5 --traversal ${day1} --method baseline
    --reference ${day1}/truth/poses_velodyne.tum --start-scan 200 --max-scans 20 -q -o ${WORK}/start200.tum)
if(NOT last_output MATCHES "wrote [^\n]*: 20 poses")
  message(FATAL_ERROR "localize --start-scan 200 --max-scans 20: expected 20 poses:\n${last_output}")
endif()
file(STRINGS ${day1}/velodyne_left.timestamps stamps)
list(GET stamps 200 stamp200)
string(REGEX REPLACE " .*" "" stamp200 "${stamp200}")
file(STRINGS ${WORK}/start200.tum start_rows)
list(GET start_rows 0 first_row)
string(REGEX REPLACE " .*" "" first_stamp "${first_row}")
string(REGEX REPLACE "\\." "" first_digits "${first_stamp}")
if(NOT first_digits STREQUAL stamp200)
  message(FATAL_ERROR "--start-scan 200: first estimate at ${first_stamp}, expected scan 200's stamp ${stamp200} (µs)")
endif()
execute_process(COMMAND ${STEADYMAP} localize --map ${WORK}/static.h5 --traversal ${day1} --start-scan 100000 -o x.tum
                RESULT_VARIABLE rc ERROR_VARIABLE err WORKING_DIRECTORY ${WORK})
if(NOT rc EQUAL 2 OR NOT err MATCHES "--start-scan: expected less than the [0-9]+ scans")
  message(FATAL_ERROR "--start-scan beyond the traversal: expected exit 2 and a reason, got ${rc}: ${err}")
endif()
# Bad input gives exit status 2 and a one-line reason.
execute_process(COMMAND ${STEADYMAP} localize --map ${WORK}/static.h5 --traversal ${day1} --method fancy -o x.tum
                RESULT_VARIABLE rc ERROR_VARIABLE err WORKING_DIRECTORY ${WORK})
if(NOT rc EQUAL 2 OR NOT err MATCHES "--method: expected baseline, filtered, static or combined")
  message(FATAL_ERROR "bad --method: expected exit 2 and a reason, got ${rc}: ${err}")
endif()
# Kidnapped vehicle on the tiny preset: at scan 450 of day 1 the vehicle is carried 20 scans
# (≈ 6 m along the street, 0.1 m down) ahead while the odometry reports one ordinary step.
# Checked: the filter notices (a lost episode), searches, and recovers: it ends tracking, and its
# last 20 estimates are within 0.3 m (xy RMSE) of the truth. Measured (2026-12-14, seed 1, map from
# --poses truth): lost at scan 479, back within 0.5 m from 514, final error 0.03 m. Kidnappings at
# 150 and 300 recover too (at 531 and 467), and all nine of 150/300/450 × seeds 1–3, and the
# three in the map from the radar ground truth (README).
run("build full" ${STEADYMAP} build --traversal ${day0} --map-type static --poses truth -q -o ${WORK}/static_full.h5)
run("localize kidnapped" ${KIDNAPPED} ${WORK}/static_full.h5 ${day1} ${day1}/truth/poses_velodyne.tum 450 20 1
    ${WORK}/kidnapped.tum ${WORK}/kidnapped.csv)
if(NOT last_output MATCHES "lost [0-9]+ \\(([0-9]+) episodes\\)" OR CMAKE_MATCH_1 LESS 1)
  message(FATAL_ERROR "kidnapped: the kidnapping was not noticed (no lost episode)")
endif()
if(NOT last_output MATCHES "final status tracking")
  message(FATAL_ERROR "kidnapped: not recovered (final status is not tracking): ${last_output}")
endif()
# Before the kidnapping it tracked: no lost scan among the first 450.
file(STRINGS ${WORK}/kidnapped.csv log_rows)
list(SUBLIST log_rows 1 450 before)
foreach(row ${before})
  if(row MATCHES "^[0-9]+,lost,")
    message(FATAL_ERROR "kidnapped: lost before the kidnapping: ${row}")
  endif()
endforeach()
# After it: the last 20 estimates against the truth.
file(STRINGS ${WORK}/kidnapped.tum poses)
list(LENGTH poses n_poses)
math(EXPR tail_begin "${n_poses} - 20")
list(SUBLIST poses ${tail_begin} 20 tail)
list(JOIN tail "\n" tail_text)
file(WRITE ${WORK}/kidnapped_tail.tum "${tail_text}\n")
run("evaluate kidnapped tail" ${STEADYMAP} evaluate --estimate ${WORK}/kidnapped_tail.tum
    --reference ${day1}/truth/poses_velodyne.tum)
if(NOT last_output MATCHES "ATE xy RMSE ([0-9.]+) m" OR NOT CMAKE_MATCH_1 LESS 0.3)
  message(FATAL_ERROR "kidnapped: the last 20 estimates are not within 0.3 m of the truth: ${last_output}")
endif()
