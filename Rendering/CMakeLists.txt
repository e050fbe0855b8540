# Every vtkBCC*.cxx here is a class of the module (header of the same name);
# the wrapped ones are vtkObjects. The helper every mapper holds and the
# transfer-function tables are installed but not wrapped (not vtkObjects); the
# OpenGL parts of the projected-tetrahedra and texture-slicing mappers, the GPU
# mappers' GLSL reconstruction library, the mappers' hook on a window's
# release of its graphics resources and the texture-limit checks are private
# (neither installed nor wrapped).
set(nowrap_classes vtkBCCVolumeMapperHelper vtkBCCTransferFunctionTable)
set(private_classes vtkBCCProjectedTetrahedraGL vtkBCCTextureSlicingGL vtkBCCGLSLReconstruction
  vtkBCCGraphicsReleaseHook vtkBCCTextureLimits)
file(GLOB bcc_rendering_sources CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/vtkBCC*.cxx")
set(classes)
foreach (source IN LISTS bcc_rendering_sources)
  get_filename_component(class "${source}" NAME_WE)
  list(APPEND classes "${class}")
endforeach ()
list(REMOVE_ITEM classes ${nowrap_classes} ${private_classes})
list(SORT classes)

# GLSL sources of the mappers, embedded as C strings.
include("${VTK_DIR}/vtkEncodeString.cmake")
set(shader_sources)
set(shader_headers)
foreach (shader IN ITEMS
    vtkBCCProjectedTetrahedraVS vtkBCCProjectedTetrahedraFS vtkBCCProjectedTetrahedraLights
    vtkBCCLatticeSampling vtkBCCReconstructionThesis vtkBCCReconstructionCosine
    vtkBCCReconstructionBoxSpline vtkBCCGPURayCastGradient vtkBCCToneShading vtkBCCGlobalSampleGrid vtkBCCOwnedRegion vtkBCCEmptySpaceSkipping
    vtkBCCReconstructionTwoLattice
    vtkBCCLatticeUniforms vtkBCCTextureSlicingVS vtkBCCTextureSlicingFS vtkBCCTextureSlicingResolveFS)
  vtk_encode_string(
    INPUT         "${CMAKE_CURRENT_SOURCE_DIR}/../Shaders/${shader}.glsl"
    NAME          "${shader}"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

vtk_module_add_module(BCC::Rendering
  CLASSES ${classes}
  NOWRAP_CLASSES ${nowrap_classes}
  PRIVATE_CLASSES ${private_classes}
  SOURCES ${shader_sources}
  PRIVATE_HEADERS ${shader_headers})
