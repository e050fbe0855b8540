# pytest suites of the vtkbcc Python package, run against this build tree
# (conftest.py finds the package through BCC_BUILD_DIR).
foreach (suite IN ITEMS import io sidecars checked_reader corrupt_files cli cli_robustness demo hard_cases report
    plane_and_cell_schemes sheared_and_spline_schemes projection_prefilters ray_cast_mapper probe_gradient two_lattice_bspline
    projected_tetrahedra_mapper projected_benchmark gpu_ray_cast gpu_ray_cast_benchmark texture_slicing
    shading_defaults shading_benchmark isotropic_field isotropic_benchmark
    pieces mpi
    clip)
  add_test(NAME Python.${suite}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
            "${CMAKE_CURRENT_SOURCE_DIR}/test_${suite}.py"
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
  set_tests_properties(Python.${suite} PROPERTIES
    ENVIRONMENT "BCC_BUILD_DIR=${CMAKE_BINARY_DIR}" LABELS "Python")
endforeach ()

# CC -> BCC -> CC restores the Cartesian grid (issue 17, round trip).
add_test(NAME Python.round_trip
  COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
          "${CMAKE_CURRENT_SOURCE_DIR}/test_round_trip.py"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
set_tests_properties(Python.round_trip PROPERTIES
  ENVIRONMENT "BCC_BUILD_DIR=${CMAKE_BINARY_DIR}" LABELS "Python")

# Resampling keeps the data's type; interpolators read every input type (issue 18).
add_test(NAME Python.scalar_types
  COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
          "${CMAKE_CURRENT_SOURCE_DIR}/test_scalar_types.py"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
set_tests_properties(Python.scalar_types PROPERTIES
  ENVIRONMENT "BCC_BUILD_DIR=${CMAKE_BINARY_DIR}" LABELS "Python")

# Initialize of every scheme and the tetrahedra conversion report progress (issue 18).
add_test(NAME Python.progress
  COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
          "${CMAKE_CURRENT_SOURCE_DIR}/test_progress.py"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
set_tests_properties(Python.progress PROPERTIES
  ENVIRONMENT "BCC_BUILD_DIR=${CMAKE_BINARY_DIR}" LABELS "Python")

# The memory benchmark runs (issue 18).
add_test(NAME Python.memory_benchmark
  COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
          "${CMAKE_CURRENT_SOURCE_DIR}/test_memory_benchmark.py"
  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
set_tests_properties(Python.memory_benchmark PROPERTIES
  ENVIRONMENT "BCC_BUILD_DIR=${CMAKE_BINARY_DIR}" LABELS "Python")
