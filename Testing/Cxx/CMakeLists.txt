# VTK C++ tests: each Test*.cxx is one executable and one ctest test.
file(GLOB bcc_cxx_tests CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
foreach (source IN LISTS bcc_cxx_tests)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(bcc${name} "${source}" BCCTestUtilities.h)
  target_link_libraries(bcc${name} PRIVATE BCC::DataModel BCC::Filters BCC::IO BCC::Rendering VTK::RenderingCore VTK::RenderingVolume VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore
    VTK::FiltersGeneral VTK::FiltersGeometry VTK::FiltersModeling VTK::FiltersSources VTK::FiltersVerdict VTK::ImagingCore VTK::ImagingGeneral VTK::IOXML VTK::IOImage VTK::IOLegacy VTK::TestingRendering)
  add_test(NAME Cxx.${name} COMMAND bcc${name}
    "${CMAKE_SOURCE_DIR}/Testing/Data" "${CMAKE_BINARY_DIR}/Testing/Temporary")
endforeach ()
