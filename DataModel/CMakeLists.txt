set(classes
  vtkBCCImageData
  vtkBCCSMPTools)
# The lattice arithmetic it builds on, bccLattice.h, is in BCC::Core.
vtk_module_add_module(BCC::DataModel
  CLASSES ${classes})
