# VTK-free unit tests of the core (Core/, the header-only BCC::Core) and of the
# file layer (IOFormats/, the header-only BCC::IOFormats of IO/Formats): include
# directories only, no VTK library. One rule per layer: every <Layer>/Test<Name>.cxx
# is the executable bccTest<Name> and the test <Layer>.<Name>, so a new file is
# always run. A test that needs more names it by <Name> in
# bcc_core_test_<Name>_libraries / bcc_core_test_<Name>_arguments, set before the loop.
#
# The image-file pre-checks on Testing/Data/corrupt; zlib (a test-only dependency)
# decompresses the compressed payloads the checks ask about.
find_package(ZLIB REQUIRED)
set(bcc_core_test_ImageFileChecks_libraries ZLIB::ZLIB)
set(bcc_core_test_ImageFileChecks_arguments
  "${CMAKE_SOURCE_DIR}/Testing/Data" "${CMAKE_BINARY_DIR}/Testing/Temporary")
set(bcc_core_test_SidecarsAndLayouts_arguments "${CMAKE_BINARY_DIR}/Testing/Temporary")

foreach (layer IN ITEMS Core IOFormats)
  file(GLOB bcc_layer_tests CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
    "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/Test*.cxx")
  foreach (source IN LISTS bcc_layer_tests)
    string(REGEX REPLACE "^${layer}/Test(.*)\\.cxx$" "\\1" name "${source}")
    add_executable(bccTest${name} "${source}")
    # bccCoreTest.h, the checks' shared test helpers
    target_include_directories(bccTest${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/Core")
    target_link_libraries(bccTest${name} PRIVATE BCC::${layer} ${bcc_core_test_${name}_libraries})
    add_test(NAME ${layer}.${name} COMMAND bccTest${name} ${bcc_core_test_${name}_arguments})
  endforeach ()
endforeach ()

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
