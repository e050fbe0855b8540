# BCC::ParaViewRendering: the "BCC Volume" representation of the plugin and its
# BCC-correct "Slice" representation of image data.
vtk_module_add_module(BCC::ParaViewRendering
  CLASSES vtkBCCSliceRepresentation vtkBCCVolumeRepresentation)
