# Every vtkBCC*.cxx here is a class of the module (header of the same name).
file(GLOB bcc_io_sources CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/vtkBCC*.cxx")
set(classes)
foreach (source IN LISTS bcc_io_sources)
  get_filename_component(class "${source}" NAME_WE)
  list(APPEND classes "${class}")
endforeach ()
list(SORT classes)
# The VTK-free file layer (layouts, sidecars, pre-checks: bcc*.h) is
# BCC::IOFormats (Formats/), a public dependency (the reader/writer headers
# include it); the readers derive from BCC::DataModel's vtkBCCImageAlgorithm
# and size their output with its vtkBCCAllocation.h.
# vtkBCCInflater.h: the private zlib/lzma decompressor of the pre-checks.
vtk_module_add_module(BCC::IO
  CLASSES ${classes}
  PRIVATE_HEADERS vtkBCCInflater.h)
