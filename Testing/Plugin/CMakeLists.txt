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
  FAIL_REGULAR_EXPRESSION "ERR\\||ERROR:|Traceback"
  LABELS "Plugin")
