cmake_minimum_required(VERSION 3.16)
project(BCCVolume VERSION 0.1.0 LANGUAGES C CXX)

# BCC volume suite: the VTK-free core (BCC::Core, header-only) and file layer
# (BCC::IOFormats, header-only), VTK modules
# (BCC::DataModel, BCC::Filters, BCC::IO, BCC::Rendering), the `vtkbcc`
# Python package and a ParaView plugin. A VTK-only build (no plugin) works with
#   -DBCC_BUILD_PARAVIEW_PLUGIN=OFF -DVTK_DIR=<ParaView's bundled VTK>/cmake/...
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

set(BUILD_SHARED_LIBS ON)
option(BCC_BUILD_PARAVIEW_PLUGIN "Build the ParaView plugin" ON)
option(BCC_BUILD_TESTING "Build the tests" ON)
option(BCC_BUILD_FUZZERS "Build libFuzzer harnesses (needs clang)" OFF)

if (BCC_BUILD_PARAVIEW_PLUGIN)
  find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingViews)
endif ()
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMisc CommonSystem
  FiltersCore FiltersGeneral FiltersGeometry FiltersModeling FiltersSources FiltersVerdict ImagingCore ImagingGeneral IOCore IOImage IOXML IOLegacy
  RenderingCore RenderingVolume RenderingVolumeOpenGL2 RenderingOpenGL2 RenderingUI InteractionStyle TestingRendering glew opengl
  WrappingPythonCore Python)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

include(GNUInstallDirs)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
# Installed libraries find each other (and the build tree keeps its own RUNPATH).
set(CMAKE_INSTALL_RPATH "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")

# Where `import vtkbcc` lives, relative to the prefix (a directory that
# /usr/bin/python3 has on sys.path for the default /usr/local prefix).
if (NOT BCC_PYTHON_SITE_DIR)
  execute_process(
    COMMAND "${Python3_EXECUTABLE}" -c "import sys; print('lib/python{}.{}/dist-packages'.format(*sys.version_info[:2]))"
    OUTPUT_VARIABLE BCC_PYTHON_SITE_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif ()

vtk_module_find_modules(bcc_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Core" "${CMAKE_CURRENT_SOURCE_DIR}/DataModel" "${CMAKE_CURRENT_SOURCE_DIR}/Filters" "${CMAKE_CURRENT_SOURCE_DIR}/IO" "${CMAKE_CURRENT_SOURCE_DIR}/Rendering")
vtk_module_scan(
  MODULE_FILES      ${bcc_module_files}
  REQUEST_MODULES   BCC::Core BCC::DataModel BCC::Filters BCC::IOFormats BCC::IO BCC::Rendering
  PROVIDES_MODULES  bcc_modules
  ENABLE_TESTS      OFF)
vtk_module_build(
  MODULES             ${bcc_modules}
  INSTALL_EXPORT      BCCVolume
  INSTALL_HEADERS     ON
  HEADERS_DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/bcc"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/bcc"
  VERSION             "${PROJECT_VERSION}")

# find_package(BCCVolume) for consumers, from the build tree or the install.
set(bcc_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/bcc")
configure_file(cmake/BCCVolumeConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${bcc_cmake_dir}/BCCVolumeConfig.cmake" @ONLY)
install(FILES "${CMAKE_BINARY_DIR}/${bcc_cmake_dir}/BCCVolumeConfig.cmake"
  DESTINATION "${bcc_cmake_dir}")

vtk_module_wrap_python(
  MODULES             ${bcc_modules}
  TARGET              BCC::Python
  PYTHON_PACKAGE      vtkbcc
  MODULE_DESTINATION  "${BCC_PYTHON_SITE_DIR}"
  CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/bcc"
  INSTALL_HEADERS     OFF
  BUILD_STATIC        OFF
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}")

add_subdirectory(Python)

if (BCC_BUILD_PARAVIEW_PLUGIN)
  paraview_plugin_scan(
    PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
    PROVIDES_PLUGINS  bcc_plugins
    ENABLE_BY_DEFAULT ON)
  paraview_plugin_build(
    PLUGINS                    ${bcc_plugins}
    AUTOLOAD                   ${bcc_plugins}
    RUNTIME_DESTINATION        "${CMAKE_INSTALL_BINDIR}"
    LIBRARY_DESTINATION        "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY_SUBDIRECTORY       "paraview-5.11/plugins"
    DISABLE_XML_DOCUMENTATION  ON)
endif ()

if (BCC_BUILD_TESTING)
  include(CTest)
  enable_testing()
  add_subdirectory(Testing)
endif ()
if (BCC_BUILD_FUZZERS)
  add_subdirectory(Testing/Fuzz)
endif ()
