# Every vtkBCC*.cxx here is a class of the module (header of the same name).
file(GLOB bcc_filter_sources CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/vtkBCC*.cxx")
set(classes)
foreach (source IN LISTS bcc_filter_sources)
  get_filename_component(class "${source}" NAME_WE)
  list(APPEND classes "${class}")
endforeach ()
list(SORT classes)
# The VTK-free kernels (bcc*.h) are in BCC::Core, a public dependency;
# vtkBCCFilterUtilities.h holds the module's private VTK helpers (the
# allocation guards it shares with BCC::IO are in BCC::DataModel).
vtk_module_add_module(BCC::Filters
  CLASSES ${classes}
  PRIVATE_HEADERS vtkBCCFilterUtilities.h
                  vtkBCCMarchingTetrahedra.h)
