# One case of the MCAP reference check: make recordings with `apfm` (each run twice, as .mcap and
# as .json), then have validate_mcap.mjs read every MCAP and compare it with its JSON twin.
# -DCASE=simulate|resolve|evaluate -DAPFM=... -DNODE=... -DNPM_DIR=... -DSAMPLES=... -DWORK=...
if(NOT EXISTS "${NODE}")
  message(FATAL_ERROR "node not found (${NODE}): the MCAP reference checks need nodejs")
endif()
if(NOT EXISTS "${NPM_DIR}/node_modules/@mcap/core")
  message(FATAL_ERROR "${NPM_DIR}/node_modules is missing: run `npm ci` in ${NPM_DIR}")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}${err}")
  endif()
  message(STATUS "${out}")
endfunction()

function(validate mcap json)
  run("${NODE}" "${NPM_DIR}/validate_mcap.mjs" "${mcap}" --expect "${json}" ${ARGN})
endfunction()

if(CASE STREQUAL "simulate")
  # A short range and dropouts: many beams with no return (+inf in the MCAP).
  file(WRITE "${WORK}/params.json"
       "{\"range_max\": 2.5, \"lidar_dropout\": 0.05, \"lidar_noise_sigma\": 0.01, \"max_steps\": 120}")
  foreach(ext mcap json)
    run("${APFM}" simulate --room "${SAMPLES}/rooms/cluttered.json" --params "${WORK}/params.json"
        --out "${WORK}/run.${ext}")
  endforeach()
  validate("${WORK}/run.mcap" "${WORK}/run.json")
  # A Gazebo world, default parameters, another kernel.
  foreach(ext mcap json)
    run("${APFM}" simulate --room "${SAMPLES}/worlds/obstacle_avoidance.sdf" --kernel gaussian
        --out "${WORK}/world.${ext}")
  endforeach()
  validate("${WORK}/world.mcap" "${WORK}/world.json")
elseif(CASE STREQUAL "resolve")
  foreach(input runs/paper_room.json paper_node/paper_node_small.json paper_node/paper_node_0_359.json)
    get_filename_component(name "${input}" NAME_WE)
    foreach(ext mcap json)
      run("${APFM}" resolve "${SAMPLES}/${input}" --kernel sech --out "${WORK}/${name}.${ext}")
    endforeach()
    validate("${WORK}/${name}.mcap" "${WORK}/${name}.json")
  endforeach()
elseif(CASE STREQUAL "evaluate")
  foreach(format mcap json)
    run("${APFM}" evaluate --generate 3 --difficulty mixed --seed 7 --kernels laplace,apf
        --record "${WORK}/${format}" --record-format ${format} --out "${WORK}/${format}.csv")
  endforeach()
  file(GLOB recordings "${WORK}/mcap/*.mcap")
  list(LENGTH recordings n)
  if(NOT n EQUAL 6)
    message(FATAL_ERROR "evaluate wrote ${n} MCAP recordings, want 6")
  endif()
  foreach(mcap ${recordings})
    get_filename_component(name "${mcap}" NAME_WE)
    validate("${mcap}" "${WORK}/json/${name}.json")
  endforeach()
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()
