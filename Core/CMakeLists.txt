# The VTK-free core: header-only, no VTK include and no VTK library. Every
# bcc*.h here is a header of the module (installed with the others under
# include/bcc); the VTK modules depend on it and consumers that want only the
# maths link BCC::Core (an INTERFACE target: include directories, nothing else).
file(GLOB bcc_core_headers CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/bcc*.h")
list(SORT bcc_core_headers)
vtk_module_add_module(BCC::Core
  HEADER_ONLY
  HEADERS ${bcc_core_headers})
