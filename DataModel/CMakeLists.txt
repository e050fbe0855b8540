set(classes
  vtkBCCImageAlgorithm
  vtkBCCImageData
  vtkBCCSMPTools)
# The lattice arithmetic it builds on, bccLattice.h, is in BCC::Core.
# vtkBCCAllocation.h: the allocation guards of BCC::Filters and BCC::IO
# (installed, not wrapped).
vtk_module_add_module(BCC::DataModel
  CLASSES ${classes}
  NOWRAP_HEADERS vtkBCCAllocation.h)
