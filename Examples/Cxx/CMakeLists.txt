# A plain consumer of the built or installed suite:
#   cmake -S Examples/Cxx -B build-example -DBCCVolume_DIR=<prefix>/lib/cmake/bcc
cmake_minimum_required(VERSION 3.16)
project(BCCExamples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(BCCVolume REQUIRED)
find_package(VTK REQUIRED COMPONENTS IOXML IOImage RenderingCore RenderingOpenGL2 RenderingVolume)

# Rung 1: the VTK-free core only (BCC::Core is header-only: no VTK library linked).
add_executable(LatticeCore LatticeCore.cxx)
target_link_libraries(LatticeCore PRIVATE BCC::Core)

# Rung 2: VTK C++ pipeline with the suite's classes.
add_executable(AnalyticToTetrahedra AnalyticToTetrahedra.cxx)
target_link_libraries(AnalyticToTetrahedra PRIVATE BCC::DataModel BCC::Filters VTK::IOXML)

# Rung 2b: direct volume rendering with the projected-tetrahedra mapper.
add_executable(ProjectedTetrahedra ProjectedTetrahedra.cxx)
target_link_libraries(ProjectedTetrahedra PRIVATE BCC::DataModel BCC::Filters BCC::Rendering
  VTK::IOImage VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume)
vtk_module_autoinit(TARGETS ProjectedTetrahedra MODULES VTK::RenderingOpenGL2)
