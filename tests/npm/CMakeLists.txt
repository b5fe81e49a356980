# The MCAP recordings `apfm` writes, read back by the reference implementations (validate_mcap.mjs
# with the packages of package-lock.json). These tests fail, never skip, when node or
# node_modules is missing: run `npm ci` here once (tools/setup.sh does).
find_program(APFM_NODE node)
set(APFM_NPM_DIR ${CMAKE_CURRENT_SOURCE_DIR})
foreach(case simulate resolve evaluate)
  add_test(NAME npm_validate_mcap_${case}
           COMMAND ${CMAKE_COMMAND} -DCASE=${case} -DAPFM=$<TARGET_FILE:apfm> -DNODE=${APFM_NODE}
                   -DNPM_DIR=${APFM_NPM_DIR} -DSAMPLES=${APFM_SOURCE_DIR}/samples
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_mcap.cmake)
endforeach()
