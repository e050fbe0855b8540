# VTK-free unit tests of the core (Core/, the header-only BCC::Core: include
# directories only, no VTK library).
add_executable(bccTestLattice Core/TestLattice.cxx)
target_link_libraries(bccTestLattice PRIVATE BCC::Core)
add_test(NAME Core.Lattice COMMAND bccTestLattice)
add_executable(bccTestPlaneAndCellSchemes Core/TestPlaneAndCellSchemes.cxx)
target_link_libraries(bccTestPlaneAndCellSchemes PRIVATE BCC::Core)
add_test(NAME Core.PlaneAndCellSchemes COMMAND bccTestPlaneAndCellSchemes)
add_executable(bccTestShearedAndSplineSchemes Core/TestShearedAndSplineSchemes.cxx)
target_link_libraries(bccTestShearedAndSplineSchemes PRIVATE BCC::Core)
add_test(NAME Core.ShearedAndSplineSchemes COMMAND bccTestShearedAndSplineSchemes)
add_executable(bccTestCosineBSpline Core/TestCosineBSpline.cxx)
target_link_libraries(bccTestCosineBSpline PRIVATE BCC::Core)
add_test(NAME Core.CosineBSpline COMMAND bccTestCosineBSpline)
add_executable(bccTestBoxSplinePrefilter Core/TestBoxSplinePrefilter.cxx)
target_link_libraries(bccTestBoxSplinePrefilter PRIVATE BCC::Core)
add_test(NAME Core.BoxSplinePrefilter COMMAND bccTestBoxSplinePrefilter)
add_executable(bccTestProjectionPrefilter Core/TestProjectionPrefilter.cxx)
target_link_libraries(bccTestProjectionPrefilter PRIVATE BCC::Core)
add_test(NAME Core.ProjectionPrefilter COMMAND bccTestProjectionPrefilter)
add_executable(bccTestTwoLatticeBSpline Core/TestTwoLatticeBSpline.cxx)
target_link_libraries(bccTestTwoLatticeBSpline PRIVATE BCC::Core)
add_test(NAME Core.TwoLatticeBSpline COMMAND bccTestTwoLatticeBSpline)
add_executable(bccTestPreIntegration Core/TestPreIntegration.cxx)
target_link_libraries(bccTestPreIntegration PRIVATE BCC::Core)
add_test(NAME Core.PreIntegration COMMAND bccTestPreIntegration)
add_executable(bccTestCellProjection Core/TestCellProjection.cxx)
target_link_libraries(bccTestCellProjection PRIVATE BCC::Core)
add_test(NAME Core.CellProjection COMMAND bccTestCellProjection)
add_executable(bccTestFanEmitter Core/TestFanEmitter.cxx)
target_link_libraries(bccTestFanEmitter PRIVATE BCC::Core)
add_test(NAME Core.FanEmitter COMMAND bccTestFanEmitter)
add_executable(bccTestMarchingTetrahedra Core/TestMarchingTetrahedra.cxx)
target_link_libraries(bccTestMarchingTetrahedra PRIVATE BCC::Core)
add_test(NAME Core.MarchingTetrahedra COMMAND bccTestMarchingTetrahedra)
# VTK-free unit tests of the file layer (IO/Formats, the header-only
# BCC::IOFormats): the image-file pre-checks on Testing/Data/corrupt; zlib (a
# test-only dependency) decompresses the compressed payloads the checks ask about.
find_package(ZLIB REQUIRED)
add_executable(bccTestImageFileChecks IOFormats/TestImageFileChecks.cxx)
target_include_directories(bccTestImageFileChecks PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
target_link_libraries(bccTestImageFileChecks PRIVATE BCC::IOFormats ZLIB::ZLIB)
add_test(NAME IOFormats.ImageFileChecks COMMAND bccTestImageFileChecks
  "${CMAKE_SOURCE_DIR}/Testing/Data" "${CMAKE_BINARY_DIR}/Testing/Temporary")
add_executable(bccTestSidecarsAndLayouts IOFormats/TestSidecarsAndLayouts.cxx)
target_link_libraries(bccTestSidecarsAndLayouts PRIVATE BCC::IOFormats)
add_test(NAME IOFormats.SidecarsAndLayouts COMMAND bccTestSidecarsAndLayouts
  "${CMAKE_BINARY_DIR}/Testing/Temporary")

add_subdirectory(Cxx)
add_subdirectory(Python)
add_subdirectory(Benchmarks)

# The C++ examples, built against the build tree's CMake package.
add_test(NAME Examples.Cxx COMMAND "${CMAKE_COMMAND}"
  "-DSOURCE_DIR=${CMAKE_SOURCE_DIR}/Examples/Cxx"
  "-DBINARY_DIR=${CMAKE_BINARY_DIR}/Testing/Temporary/Examples"
  "-DBCC_DIR=${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/bcc"
  "-DVTK_DIR=${VTK_DIR}"
  "-DGENERATOR=${CMAKE_GENERATOR}"
  -P "${CMAKE_CURRENT_SOURCE_DIR}/BuildExamples.cmake")

# The ParaView plugin, exercised through pvbatch.
if (BCC_BUILD_PARAVIEW_PLUGIN)
  add_subdirectory(Plugin)
endif ()
