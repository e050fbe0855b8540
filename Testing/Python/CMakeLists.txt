# pytest suites of the vtkbcc Python package, run against this build tree
# (conftest.py finds the package through BCC_BUILD_DIR).
foreach (suite IN ITEMS import io corrupt_files cli demo hard_cases report plane_and_cell_schemes sheared_and_spline_schemes ray_cast_mapper probe_gradient projected_tetrahedra_mapper projected_benchmark gpu_ray_cast gpu_ray_cast_benchmark texture_slicing pieces mpi)
  add_test(NAME Python.${suite}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
            "${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py"
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
  set_tests_properties(Python.${suite} PROPERTIES
    ENVIRONMENT "BCC_BUILD_DIR=${CMAKE_BINARY_DIR}" LABELS "Python")
endforeach ()
