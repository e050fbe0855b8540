# BenchmarkCheckedVTIRead.py: the checked .vti read against vtkXMLImageDataReader, time and
# peak memory (run with the build tree's vtkbcc on PYTHONPATH; see its docstring).
# Speed benchmark of the reconstruction schemes (an executable, not a test:
# timings do not belong in tests). Run bccBenchmarkInterpolators from the
# build tree; see the program's header comment for what is timed.
add_executable(bccBenchmarkInterpolators BenchmarkInterpolators.cxx)
target_link_libraries(bccBenchmarkInterpolators PRIVATE BCC::Filters BCC::DataModel
  VTK::CommonCore VTK::CommonDataModel VTK::ImagingCore)
# BenchmarkVTICompression.py: .vti write/read time and size per compression method and the
# quantisation error of integer resampling (run with the build tree's vtkbcc on PYTHONPATH).
