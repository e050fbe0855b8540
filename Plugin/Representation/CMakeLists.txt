# BCC::ParaViewRendering: the "BCC Volume" representation of the plugin.
vtk_module_add_module(BCC::ParaViewRendering
  CLASSES vtkBCCVolumeRepresentation)
