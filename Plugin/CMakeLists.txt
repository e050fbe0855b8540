# The BCCVolume ParaView plugin: wraps the suite's modules (built by the
# top-level vtk_module_build) for client-server use, registers their proxies
# from the server-manager XML below, and installs vtkBCCParaViewPipelineGuard
# (vtkBCCPipelineGuard's rule as a ParaView executive) when the plugin loads.

# BCC::ParaViewRendering (Representation/): the "BCC Volume" representation
# (vtkBCCVolumeRepresentation, a vtkImageVolumeRepresentation drawing with
# BCC::Rendering's vtkBCCProjectedTetrahedraMapper). It depends on ParaView's
# RemotingViews, so it is scanned and built here, only with the plugin; its
# library goes beside the suite's other libraries (same RUNPATH).
vtk_module_scan(
  MODULE_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  REQUEST_MODULES   BCC::ParaViewRendering
  PROVIDES_MODULES  bcc_paraview_modules
  ENABLE_TESTS      OFF
  HIDE_MODULES_FROM_CACHE ON)
vtk_module_build(
  MODULES             ${bcc_paraview_modules}
  PACKAGE             BCCParaViewRendering
  INSTALL_HEADERS     OFF
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/bcc"
  VERSION             "${PROJECT_VERSION}")

paraview_add_plugin(BCCVolume
  REQUIRED_ON_CLIENT
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}"
  MODULES
    BCC::DataModel
    BCC::Filters
    BCC::IO
    BCC::ParaViewRendering
  SOURCES
    bccPluginInitializer.cxx
    bccPluginInitializer.h
    vtkBCCParaViewPipelineGuard.cxx
    vtkBCCParaViewPipelineGuard.h
  EXTRA_INCLUDES
    "${CMAKE_CURRENT_SOURCE_DIR}/bccPluginInitializer.h"
  INITIALIZERS
    bccInstallPipelineGuard
  SERVER_MANAGER_XML
    BCCSources.xml
    BCCReaders.xml
    BCCFilters.xml
    BCCWriters.xml
    BCCRepresentations.xml)

target_link_libraries(BCCVolume
  PRIVATE
    BCC::DataModel
    BCC::Filters
    ParaView::VTKExtensionsCore
    VTK::CommonExecutionModel)
# The guard reads the Python Calculator's expression (ParaView with Python).
if (TARGET ParaView::VTKExtensionsFiltersPython)
  target_link_libraries(BCCVolume PRIVATE ParaView::VTKExtensionsFiltersPython)
  target_compile_definitions(BCCVolume PRIVATE BCC_GUARD_PYTHON_CALCULATOR)
endif ()
