# BCC::ParaViewRendering: the "BCC Volume" representation of the plugin and its
# BCC-correct "Slice" representation of image data, and the "Outline"
# representation drawing a BCC volume's lattice bounds.
vtk_module_add_module(BCC::ParaViewRendering
  CLASSES vtkBCCOutlineRepresentation vtkBCCSliceRepresentation vtkBCCVolumeRepresentation)
