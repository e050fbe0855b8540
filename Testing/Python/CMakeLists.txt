# pytest suites of the vtkbcc Python package, run against this build tree
# (conftest.py finds the package through BCC_BUILD_DIR): every test_<suite>.py
# in this folder is the ctest test Python.<suite>, so a new file is always run.
file(GLOB bcc_python_tests CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach (file IN LISTS bcc_python_tests)
  string(REGEX REPLACE "^test_(.*)\\.py$" "\\1" suite "${file}")
  add_test(NAME Python.${suite}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
            "${CMAKE_CURRENT_SOURCE_DIR}/${file}"
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
  set_tests_properties(Python.${suite} PROPERTIES
    ENVIRONMENT "BCC_BUILD_DIR=${CMAKE_BINARY_DIR}" LABELS "Python")
endforeach ()
