# The VTK-free part of the IO layer: header-only, no VTK include and no VTK
# library, one header per format (bccRawFormat.h, bccSislFormat.h,
# bccSidecar.h, bccNrrdFormat.h, bccMetaImageFormat.h, bccVTIFormat.h) on the
# shared bits (bccFileAccess.h, bccImageFileCheck.h, bccXML.h).
# BCC::IO builds its readers and writers on it; the unit tests
# (Testing/IOFormats) and the fuzz harness use it without VTK.
file(GLOB bcc_io_format_headers CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/bcc*.h")
list(SORT bcc_io_format_headers)
vtk_module_add_module(BCC::IOFormats
  HEADER_ONLY
  HEADERS ${bcc_io_format_headers})
