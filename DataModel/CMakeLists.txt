set(classes
  vtkBCCImageAlgorithm
  vtkBCCImageData
  vtkBCCSMPTools)
# The lattice arithmetic it builds on, bccLattice.h, is in BCC::Core.
# vtkBCCAllocation.h: the allocation guards and the memory budget of
# BCC::Filters, BCC::IO and BCC::Rendering (installed, not wrapped).
vtk_module_add_module(BCC::DataModel
  CLASSES ${classes}
  SOURCES vtkBCCAllocation.cxx
  NOWRAP_HEADERS vtkBCCAllocation.h)
