# ctest driver: configure, build and run Examples/Cxx against the suite's
# CMake package, as an outside consumer would.
# Inputs: SOURCE_DIR, BINARY_DIR, BCC_DIR, VTK_DIR, GENERATOR.
file(REMOVE_RECURSE "${BINARY_DIR}")
execute_process(
  COMMAND "${CMAKE_COMMAND}" -S "${SOURCE_DIR}" -B "${BINARY_DIR}" -G "${GENERATOR}"
          "-DBCCVolume_DIR=${BCC_DIR}" "-DVTK_DIR=${VTK_DIR}"
  RESULT_VARIABLE result)
if (result)
  message(FATAL_ERROR "configuring the examples failed")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${BINARY_DIR}" RESULT_VARIABLE result)
if (result)
  message(FATAL_ERROR "building the examples failed")
endif ()
foreach (example IN ITEMS LatticeCore AnalyticToTetrahedra ProjectedTetrahedra)
  execute_process(COMMAND "${BINARY_DIR}/${example}" "${BINARY_DIR}/ml_bcc"
    WORKING_DIRECTORY "${BINARY_DIR}" RESULT_VARIABLE result)
  if (result)
    message(FATAL_ERROR "example ${example} failed")
  endif ()
endforeach ()
