# Loads the BCCVolume plugin into pvbatch and drives its proxies. The test
# renders nothing, so it needs no X display.
find_program(BCC_PVBATCH_EXECUTABLE
  NAMES pvbatch
  HINTS "${ParaView_PREFIX_PATH}/${CMAKE_INSTALL_BINDIR}"
  DOC "pvbatch used by the plugin test")
if (NOT BCC_PVBATCH_EXECUTABLE)
  message(WARNING "pvbatch not found: the test Plugin.TestBCCPlugin is not added.")
  return ()
endif ()

add_test(NAME Plugin.TestBCCPlugin
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCPlugin.py"
          "$<TARGET_FILE:BCCVolume>"
          "${CMAKE_SOURCE_DIR}/Testing/Data"
          "${CMAKE_BINARY_DIR}/Testing/Temporary")
# Any error logged outside the checks (ParaView's "ERR|" lines, VTK's
# "ERROR:" messages) fails the test too; the refusal the test provokes is
# caught by an observer and never logged.
set_tests_properties(Plugin.TestBCCPlugin PROPERTIES
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:"
  LABELS "Plugin")

# The checked reader through ParaView: corrupt files give errors, not crashes.
# The refusals are logged (ERR| lines, as a user sees them) and counted by the
# script's observers; a crash, an abort or a traceback fails the test.
add_test(NAME Plugin.TestBCCImageFileReader
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCImageFileReader.py"
          "$<TARGET_FILE:BCCVolume>"
          "${CMAKE_SOURCE_DIR}/Testing/Data"
          "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(Plugin.TestBCCImageFileReader PROPERTIES
  FAIL_REGULAR_EXPRESSION "Traceback|Segmentation|Aborted|FAIL: "
  PASS_REGULAR_EXPRESSION "all checks passed"
  LABELS "Plugin")

# Stock filters on BCC data: refused naming the BCC menu item, or correct;
# BCC Extract Subset and BCC Plot Over Line. The refusals are caught by
# observers; nothing is rendered.
add_test(NAME Plugin.TestBCCStockFilters
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCStockFilters.py"
          "$<TARGET_FILE:BCCVolume>")
set_tests_properties(Plugin.TestBCCStockFilters PROPERTIES
  FAIL_REGULAR_EXPRESSION "Traceback|Segmentation|FAIL: "
  PASS_REGULAR_EXPRESSION "all checks passed"
  LABELS "Plugin")

# The pvpython rung of the examples, so it keeps working.
add_test(NAME Examples.pvpython
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_SOURCE_DIR}/Examples/Python/pvpython_bcc.py"
          "$<TARGET_FILE:BCCVolume>")
set_tests_properties(Examples.pvpython PROPERTIES
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:|Traceback|X Error"
  PASS_REGULAR_EXPRESSION "BCC Volume: [1-9][0-9]* of 1033824 tetrahedra visible"
  LABELS "Plugin")

# The "BCC Volume" representation: renders, so it needs an X display
# (xvfb-run -a ctest ...); compares with Testing/Data/Baseline.
add_test(NAME Plugin.TestBCCVolumeRepresentation
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCVolumeRepresentation.py"
          "$<TARGET_FILE:BCCVolume>"
          "${CMAKE_SOURCE_DIR}/Testing/Data"
          "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(Plugin.TestBCCVolumeRepresentation PROPERTIES
  ENVIRONMENT "PYTHONPATH=${BCC_BUILD_PYTHONPATH}"  # the harness's psnr
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:|Traceback"
  LABELS "Plugin")

# A BCC .vti opened with ParaView's default and own XML reader is BCC (data
# information, filters, "BCC Volume"); "Resample BCC To Cartesian" restores the
# Cartesian grid a BCC volume came from. Renders: needs an X display.
add_test(NAME Plugin.TestBCCVTIRoundTrip
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCVTIRoundTrip.py"
          "$<TARGET_FILE:BCCVolume>"
          "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(Plugin.TestBCCVTIRoundTrip PROPERTIES
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:|Traceback|FAIL: |X Error"
  PASS_REGULAR_EXPRESSION "all checks passed"
  LABELS "Plugin")

# "BCC Clip": the proxy against the stock BCC To Tetrahedra -> Clip pipeline.
add_test(NAME Plugin.TestBCCClip
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCClip.py"
          "$<TARGET_FILE:BCCVolume>")
set_tests_properties(Plugin.TestBCCClip PROPERTIES
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:|Traceback|FAIL: "
  PASS_REGULAR_EXPRESSION "all checks passed"
  LABELS "Plugin")

# "BCC Volume": every ordered pair of the four mappers and back (A -> B -> A),
# rendering after each switch, with scheme, blend-mode and property changes
# between renders (issue 17: returning to GPU Ray Casting was a SIGSEGV).
# Renders, so it needs an X display.
add_test(NAME Plugin.TestBCCMapperSwitching
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCMapperSwitching.py"
          "$<TARGET_FILE:BCCVolume>"
          "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(Plugin.TestBCCMapperSwitching PROPERTIES
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:|Traceback|Segmentation|FAIL: "
  PASS_REGULAR_EXPRESSION "all checks passed"
  LABELS "Plugin")

# "BCC Slice": the BCC reconstruction on an axis-aligned slice plane against
# the analytic field and the Cartesian-index reading (issue 17). Renders, so it
# needs an X display.
add_test(NAME Plugin.TestBCCSliceRepresentation
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCSliceRepresentation.py"
          "$<TARGET_FILE:BCCVolume>"
          "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(Plugin.TestBCCSliceRepresentation PROPERTIES
  ENVIRONMENT "PYTHONPATH=${BCC_BUILD_PYTHONPATH}"  # the harness's psnr
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:|Traceback|Segmentation|FAIL: "
  PASS_REGULAR_EXPRESSION "all checks passed"
  LABELS "Plugin")

# "BCC Contour" and "BCC Slice" through ParaView: the proxies give the VTK
# classes' output.
add_test(NAME Plugin.TestBCCContourSlice
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCContourSlice.py"
          "$<TARGET_FILE:BCCVolume>")
# The reference VTK classes come from this build tree's vtkbcc package.
set_tests_properties(Plugin.TestBCCContourSlice PROPERTIES
  ENVIRONMENT "PYTHONPATH=${BCC_BUILD_PYTHONPATH}"
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:|Traceback|FAIL: "
  PASS_REGULAR_EXPRESSION "all checks passed"
  LABELS "Plugin")

# ParaView's geometry representations (Points, Surface, Wireframe, Surface With
# Edges, Outline) of BCC data: the samples at their lattice positions with their values
# (issue 17, branch contour). Renders, so it needs an X display.
add_test(NAME Plugin.TestBCCGeometryRepresentations
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCGeometryRepresentations.py"
          "$<TARGET_FILE:BCCVolume>")
set_tests_properties(Plugin.TestBCCGeometryRepresentations PROPERTIES
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:|Traceback|Segmentation|FAIL: "
  PASS_REGULAR_EXPRESSION "all checks passed"
  LABELS "Plugin")

# The "BCC Volume" representation forwards its mappers' first-frame progress to
# ParaView's progress handler (issue 18). Renders, so it needs an X display.
add_test(NAME Plugin.TestBCCMapperProgress
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCMapperProgress.py"
          "$<TARGET_FILE:BCCVolume>")
set_tests_properties(Plugin.TestBCCMapperProgress PROPERTIES
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:|Traceback|Segmentation|FAIL: "
  PASS_REGULAR_EXPRESSION "all checks passed"
  LABELS "Plugin")

# ParaView's "Outline" representation of BCC data draws the lattice's bounds
# (the plugin's OutlineRepresentation), the Information panel and the view
# report them; other data keeps ParaView's outline. Renders: needs an X display.
add_test(NAME Plugin.TestBCCOutlineRepresentation
  COMMAND "${BCC_PVBATCH_EXECUTABLE}"
          "${CMAKE_CURRENT_SOURCE_DIR}/TestBCCOutlineRepresentation.py"
          "$<TARGET_FILE:BCCVolume>"
          "${CMAKE_BINARY_DIR}/Testing/Temporary")
set_tests_properties(Plugin.TestBCCOutlineRepresentation PROPERTIES
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:|Traceback|Segmentation|FAIL: "
  PASS_REGULAR_EXPRESSION "all checks passed"
  LABELS "Plugin")

# Each script above needs its own arguments and pass/fail rules, so the tests
# are listed by hand; this rule keeps a new Test*.py from being silently left
# out: configuring fails until it has its block.
file(GLOB bcc_plugin_test_scripts CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/Test*.py")
foreach (script IN LISTS bcc_plugin_test_scripts)
  get_filename_component(name "${script}" NAME_WE)
  if (NOT TEST Plugin.${name})
    message(FATAL_ERROR
      "Testing/Plugin/${script} is not registered: add its add_test(NAME Plugin.${name} ...) block.")
  endif ()
endforeach ()
