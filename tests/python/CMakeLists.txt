# The Python module's tests: pytest (Debian's python3-pytest) under Debian's /usr/bin/python3,
# one ctest per file. Each compares the module with the `apfm` command line's own output.
# pytest's exit code 5 (no test collected) fails like any other.
set(APFM_PYTEST_ENV
  PYTHONPATH=${PROJECT_BINARY_DIR}/python
  PYTHONDONTWRITEBYTECODE=1
  APFM_CLI=$<TARGET_FILE:apfm>
  APFM_SAMPLES=${APFM_SOURCE_DIR}/samples
  APFM_NPM_BAGS=${APFM_NPM_BAGS_DIR}
  MPLBACKEND=Agg)
# Under ASan the interpreter must load the sanitizer's runtime first; CPython's own
# allocations are not ours to check for leaks.
if(APFM_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE APFM_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND APFM_PYTEST_ENV LD_PRELOAD=${APFM_LIBASAN}
       ASAN_OPTIONS=detect_leaks=0:abort_on_error=1)
endif()

foreach(name load solve simulate evaluate errors dask notebook planner)
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${APFM_PYTEST_ENV}" TIMEOUT 300)
endforeach()
# The GIL test hangs, not fails, when the GIL is held: a short timeout makes the hang a failure.
add_test(NAME python_gil
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_gil.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_gil PROPERTIES ENVIRONMENT "${APFM_PYTEST_ENV}" TIMEOUT 60)
# The bags the reference MCAP writer writes (tests/npm), which python_load reads.
set_tests_properties(python_load PROPERTIES FIXTURES_REQUIRED bag_npm_bags)
