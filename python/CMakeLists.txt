# The Python module tandem (docs/python.md): the package build/python/tandem/ (tandem/__init__.py and the native
# _tandem module), importable with PYTHONPATH=build/python, and its pytest tests (tests/python/, CTest python_*).
# Debian's interpreter, where python3-numpy, python3-pytest and python3-torch live (a pyenv python3 earlier on
# PATH has none of them); override with -DPython_EXECUTABLE=...
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the python that imports tandem")
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(WARNING "python: no Python development files or pybind11 (scripts/setup.sh installs python3-dev and "
                  "python3-pybind11); the tandem Python module is not built")
  return()
endif()

set(TANDEM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(_tandem tandem_module.cpp policy_bindings.cpp)
target_link_libraries(_tandem PRIVATE tandem_eval tandem_train tandem_env)
target_compile_definitions(_tandem PRIVATE TANDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
set_target_properties(_tandem PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TANDEM_PYTHON_DIR}/tandem)
# The pure-Python part of the package, copied next to the native module on every build.
add_custom_command(OUTPUT ${TANDEM_PYTHON_DIR}/tandem/__init__.py
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/tandem/__init__.py
                           ${TANDEM_PYTHON_DIR}/tandem/__init__.py
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tandem/__init__.py)
add_custom_target(tandem_python ALL DEPENDS ${TANDEM_PYTHON_DIR}/tandem/__init__.py _tandem)

# One CTest test per tests/python/test_<name>.py, named python_<name>; the tandem binary is the CLI oracle.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE tandem_pytest_missing
                OUTPUT_QUIET ERROR_QUIET)
if(tandem_pytest_missing)
  message(WARNING "python: ${Python_EXECUTABLE} lacks pytest or numpy (python3-pytest, python3-numpy); "
                  "the python_* tests are not registered")
  return()
endif()
file(GLOB tandem_python_tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/test_*.py)
foreach(test_file ${tandem_python_tests})
  get_filename_component(test_name ${test_file} NAME_WE)
  string(REGEX REPLACE "^test_" "python_" test_name ${test_name})
  add_test(NAME ${test_name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(${test_name} PROPERTIES TIMEOUT 300 ENVIRONMENT
                       "PYTHONPATH=${TANDEM_PYTHON_DIR};TANDEM_BIN=$<TARGET_FILE:tandem>;OMP_WAIT_POLICY=PASSIVE;PYTHONDONTWRITEBYTECODE=1")
endforeach()
