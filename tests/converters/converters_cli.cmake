# `steadymap align-gt` and `steadymap cloud` on the real sample, and their failure cases.
# Inputs: STEADYMAP (the executable), SAMPLE (the real traversal), GT_ONLY (a folder without
# scans or odometry), WORK (scratch folder).
cmake_policy(VERSION 3.18)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(expect_contains text expected what)
  string(FIND "${text}" "${expected}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "${what} lacks '${expected}':\n${text}")
  endif()
endfunction()

# align-gt with the sample's gps.csv (it has no ins.csv).
execute_process(COMMAND ${STEADYMAP} align-gt --traversal ${SAMPLE} -o ${WORK}/gt_world.tum
                OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "align-gt failed (${rc}): ${err}")
endif()
message(STATUS "align-gt:\n${out}")
foreach(expected "world frame     gps" "built-in SDK values" "pairs           2250" "rmse            2." "converged"
                 "velodyne poses  65, path length 4")
  expect_contains("${out}" "${expected}" "align-gt output")
endforeach()
file(STRINGS ${WORK}/gt_world.tum lines)
list(LENGTH lines n)
if(NOT n EQUAL 65)
  message(FATAL_ERROR "gt_world.tum has ${n} poses, expected 65")
endif()
list(GET lines 0 first)
expect_contains("${first}" "1547131046.710002 " "the first TUM pose")

# cloud --frame sensor on one scan: the PLY body is exactly the scan's points (16 bytes each).
set(stamp 1547131046909609)
execute_process(COMMAND ${STEADYMAP} cloud --traversal ${SAMPLE} --from ${stamp} --to ${stamp} --frame sensor
                        -o ${WORK}/scan.ply OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cloud --frame sensor failed (${rc}): ${err}")
endif()
file(SIZE ${SAMPLE}/velodyne_left/${stamp}.bin bin_size)
file(SIZE ${WORK}/scan.ply ply_size)
file(READ ${WORK}/scan.ply header LIMIT 400)
string(FIND "${header}" "end_header\n" header_end)
math(EXPR body "${ply_size} - ${header_end} - 11")
math(EXPR points "${bin_size} / 16")
if(NOT body EQUAL bin_size)
  message(FATAL_ERROR "scan.ply holds ${body} bytes of points, the .bin ${bin_size}")
endif()
expect_contains("${out}" "wrote ${points} points (frame velodyne_left@${stamp})" "cloud output")

# cloud in the world frame with ground-truth poses, as PCD.
execute_process(COMMAND ${STEADYMAP} cloud --traversal ${SAMPLE} --from 1547131046710002 --to 1547131046809509
                        --poses gt -o ${WORK}/world.pcd OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/world.pcd)
  message(FATAL_ERROR "cloud --poses gt failed (${rc}): ${err}")
endif()
expect_contains("${out}" "(frame world)" "cloud output")

# A traversal whose .timestamps lists a scan that is not there.
file(MAKE_DIRECTORY ${WORK}/broken/velodyne_left)
file(WRITE ${WORK}/broken/velodyne_left.timestamps "1547131046710002 1\n")

# Failures: each must exit non-zero with a one-line reason (exit 2 for bad input).
set(cases
  "align-gt^-o^${WORK}/x.tum|--traversal is required"
  "align-gt^--traversal^${WORK}/none^-o^${WORK}/x.tum|expected a traversal folder"
  "align-gt^--traversal^${SAMPLE}^--odometry^ins^-o^${WORK}/x.tum|cannot open INS file"
  "align-gt^--traversal^${SAMPLE}^--odometry^radar^-o^${WORK}/x.tum|expected 'auto', 'ins' or 'gps'"
  "align-gt^--traversal^${SAMPLE}^--loss^l1^-o^${WORK}/x.tum|expected 'none', 'huber' or 'cauchy'"
  "align-gt^--traversal^${GT_ONLY}^-o^${WORK}/x.tum|expected the Velodyne scan list"
  "align-gt^--traversal^${SAMPLE}^--extrinsics^${WORK}/none^-o^${WORK}/x.tum|expected an extrinsics folder"
  "align-gt^--traversal^${WORK}/broken^-o^${WORK}/x.tum|lists scan 1547131046710002"
  "cloud^--traversal^${SAMPLE}^--poses^vo^-o^${WORK}/x.ply|expected 'gt' or 'ins'"
  "cloud^--traversal^${SAMPLE}^--frame^map^-o^${WORK}/x.ply|expected 'sensor' or 'world'"
  "cloud^--traversal^${SAMPLE}^--from^1547131046710002^--to^1547131046710002^-o^${WORK}/x.xyz|.pcd or .ply"
  "cloud^--traversal^${SAMPLE}^--from^5^--to^1^-o^${WORK}/x.ply|expected 0 ≤ --from ≤ --to"
  "cloud^--traversal^${SAMPLE}^--from^1^--to^2^-o^${WORK}/x.ply|expected at least one scan stamp"
  "cloud^--traversal^${SAMPLE}^--poses^ins^-o^${WORK}/x.ply|cannot open INS file")
foreach(case ${cases})
  string(FIND "${case}" "|" bar)
  string(SUBSTRING "${case}" 0 ${bar} args)
  math(EXPR after "${bar} + 1")
  string(SUBSTRING "${case}" ${after} -1 expected)
  string(REPLACE "^" ";" parts "${args}")
  execute_process(COMMAND ${STEADYMAP} ${parts} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # 2 = bad input (InputError); CLI11 usage errors have their own non-zero codes.
  if(rc EQUAL 0 OR (NOT expected MATCHES "is required" AND NOT rc EQUAL 2))
    message(FATAL_ERROR "'steadymap ${parts}' should fail with exit code 2, got ${rc}: ${err}")
  endif()
  expect_contains("${out}${err}" "${expected}" "'steadymap ${parts}' (exit ${rc})")
  string(FIND "${err}" "internal error" internal)
  if(NOT internal EQUAL -1)
    message(FATAL_ERROR "'steadymap ${parts}' failed with an internal error: ${err}")
  endif()
endforeach()
if(EXISTS ${WORK}/x.tum OR EXISTS ${WORK}/x.ply)
  message(FATAL_ERROR "a failed command left an output file")
endif()
