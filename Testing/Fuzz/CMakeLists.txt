# bcc_fuzz.py here is the corruption generator of every read and write path (plain Python,
# no build step: docs/formats.md, "The corruption generator"); below, the libFuzzer harness.
# libFuzzer harnesses (configure with -DBCC_BUILD_FUZZERS=ON and clang, e.g.
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DBCC_BUILD_FUZZERS=ON \
#     -DBCC_BUILD_TESTING=OFF -DBCC_BUILD_PARAVIEW_PLUGIN=OFF -DVTK_DIR=... )
# and run, e.g.
#   build-fuzz/bin/bccFuzzBCCFileFormats -max_total_time=300 <work-corpus> Testing/Fuzz/corpus
# The BCC::IO and BCC::Filters libraries are instrumented too (coverage, ASan, UBSan), so
# the harness also fuzzes the VTK readers; BCC_BUILD_TESTING must be OFF in
# such a build because the ordinary test executables are not sanitized.
if (NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BCC_BUILD_FUZZERS needs clang (libFuzzer); CMAKE_CXX_COMPILER is ${CMAKE_CXX_COMPILER_ID}.")
endif ()
if (BCC_BUILD_TESTING)
  message(FATAL_ERROR "BCC_BUILD_FUZZERS instruments BCC::IO and BCC::Filters; configure it with -DBCC_BUILD_TESTING=OFF.")
endif ()

set(bcc_fuzz_sanitizers "address,undefined")
foreach (module IN ITEMS BCC::IO BCC::Filters)
  get_target_property(bcc_module_target ${module} ALIASED_TARGET)
  target_compile_options(${bcc_module_target} PRIVATE
    "-fsanitize=fuzzer-no-link,${bcc_fuzz_sanitizers}" -fno-omit-frame-pointer -g)
endforeach ()

add_executable(bccFuzzBCCFileFormats FuzzBCCFileFormats.cxx)
target_compile_options(bccFuzzBCCFileFormats PRIVATE
  "-fsanitize=fuzzer,${bcc_fuzz_sanitizers}" -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
target_link_options(bccFuzzBCCFileFormats PRIVATE "-fsanitize=fuzzer,${bcc_fuzz_sanitizers}")
target_link_libraries(bccFuzzBCCFileFormats PRIVATE BCC::IOFormats BCC::IO BCC::Filters BCC::DataModel
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
