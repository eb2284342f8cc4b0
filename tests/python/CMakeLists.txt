# The Python tests (pytest, Debian's python3-pytest), one CTest test per file so that they run in
# parallel and fail separately. They import the package from the build tree.
if(NOT TARGET seaforce_python)
  return()
endif()

file(GLOB SEAFORCE_PYTHON_TEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${SEAFORCE_PYTHON_TEST_FILES})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${SEAFORCE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(
    python.${name}
    PROPERTIES LABELS python
               ENVIRONMENT "PYTHONPATH=${SEAFORCE_PYTHON_BUILD_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1;SEAFORCE_SOURCE_DIR=${PROJECT_SOURCE_DIR};SEAFORCE_BUILD_DIR=${PROJECT_BINARY_DIR};SEAFORCE_CMAKE=${CMAKE_COMMAND}")
endforeach()
# The ctypes test loads the C ABI's shared library by its path.
if(TEST python.test_c_abi_ctypes AND TARGET seaforce_control)
  set_property(TEST python.test_c_abi_ctypes APPEND PROPERTY ENVIRONMENT
               "SEAFORCE_CONTROL_LIBRARY=$<TARGET_FILE:seaforce_control>")
endif()
# The pip route compiles the extension in a fresh copy of the tree: with a cold compiler cache
# that is minutes of work, more than the suite's default per-test timeout allows.
if(TEST python.test_pip_install)
  set_tests_properties(python.test_pip_install PROPERTIES TIMEOUT 1500)
endif()
