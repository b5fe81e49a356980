# `import apfm`: the project's libraries for Debian's own Python (pybind11). Built into
# BUILD/python/apfm, so that `PYTHONPATH=BUILD/python /usr/bin/python3 -c "import apfm"` works,
# and installed into Debian's dist-packages.

# Debian's interpreter, never another python3 on PATH (pyenv, conda, a venv): the module is
# built for one ABI, and Debian's python3-numpy, -dask and -distributed are that one's.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# The package's Depends name the interpreter the module is built for (cmake/ApfmPackage.cmake).
set(APFM_PYTHON_MINOR ${Python3_VERSION_MINOR} PARENT_SCOPE)
find_package(pybind11 2.10 CONFIG REQUIRED)
find_package(pybind11_json 0.2 CONFIG REQUIRED)

# A Python extension is a shared object, so the static libraries it links are compiled as
# position-independent code. -fno-semantic-interposition keeps the calls inside them direct
# (and inlinable), as they are in the programs' -fPIE build.
foreach(lib apfm_core apfm_bag apfm_sim apfm_eval)
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
endforeach()

pybind11_add_module(_apfm NO_EXTRAS
  src/module.cpp
  src/python_json.cpp
  src/python_parameters.cpp
  src/py_scan.cpp
  src/py_run.cpp
  src/py_solution.cpp
  src/load_function.cpp
  src/solve_function.cpp
  src/py_planner.cpp
  src/simulate_function.cpp
  src/evaluate_function.cpp
)
target_link_libraries(_apfm PRIVATE apfm_eval apfm_sim apfm_bag apfm_core pybind11_json)
target_compile_definitions(_apfm PRIVATE APFM_VERSION="${PROJECT_VERSION}")
apfm_set_warnings(_apfm)

set(APFM_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/apfm)
set_target_properties(_apfm PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${APFM_PYTHON_PACKAGE_DIR})
set(APFM_PYTHON_FILES apfm/__init__.py apfm/_apfm.pyi apfm/py.typed)
foreach(f ${APFM_PYTHON_FILES})
  configure_file(${f} ${CMAKE_CURRENT_BINARY_DIR}/${f} COPYONLY)
endforeach()

# Debian's place for modules of every Python 3 (the .deb installs under /usr).
set(APFM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where `cmake --install` puts the apfm package, relative to the prefix")
install(TARGETS _apfm LIBRARY DESTINATION ${APFM_PYTHON_INSTALL_DIR}/apfm)
install(FILES ${APFM_PYTHON_FILES} DESTINATION ${APFM_PYTHON_INSTALL_DIR}/apfm)
