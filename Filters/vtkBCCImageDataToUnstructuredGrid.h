/**
 * @class   vtkBCCImageDataToUnstructuredGrid
 * @brief   convert a BCC volume to its Delaunay tetrahedral mesh
 *
 * The output vtkUnstructuredGrid holds every sample of the input as a point
 * (same ids, lattice positions) and the lattice's Delaunay tetrahedra as
 * positively oriented VTK_TETRA cells in the order of
 * bcc::TetrahedronEnumeration, so cell ids equal vtkBCCImageData's. Each
 * tetrahedron has one edge of each sub-lattice (length T) and four of length
 * sqrt(3)/2 T. This is the route to generic VTK filters that would otherwise
 * treat the samples as Cartesian (vtkContourFilter, vtkCutter,
 * vtkGeometryFilter, ...; see vtkBCCPipelineGuard): they are exact on the
 * mesh for the piecewise-linear interpolant.
 *
 * Point data are passed (shallow); cell data only when per-tetrahedron (voxel
 * cell data of a plain image are dropped with a warning); field data except
 * the lattice description. The input is a vtkBCCImageData or a vtkImageData
 * carrying the description (anything else is an error). A piece holds the
 * tetrahedra whose vertices are all in it and marks those it does not own
 * (bcc::PieceOwnership) DUPLICATECELL in vtkGhostType; with one ghost level
 * the owned tetrahedra of all pieces are the serial set, each once.
 *
 * @sa vtkBCCImageData vtkBCCPipelineGuard bccLattice.h
 */
#ifndef vtkBCCImageDataToUnstructuredGrid_h
#define vtkBCCImageDataToUnstructuredGrid_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkUnstructuredGridAlgorithm.h"

class VTKBCCFILTERS_EXPORT vtkBCCImageDataToUnstructuredGrid : public vtkUnstructuredGridAlgorithm
{
public:
  static vtkBCCImageDataToUnstructuredGrid* New();
  vtkTypeMacro(vtkBCCImageDataToUnstructuredGrid, vtkUnstructuredGridAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * Reports a failed allocation as an error and a failed request instead of
   * letting VTK's std::bad_alloc abort the process.
   */
  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo) override;

protected:
  vtkBCCImageDataToUnstructuredGrid();
  ~vtkBCCImageDataToUnstructuredGrid() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkBCCImageDataToUnstructuredGrid(const vtkBCCImageDataToUnstructuredGrid&) = delete;
  void operator=(const vtkBCCImageDataToUnstructuredGrid&) = delete;
};

#endif
