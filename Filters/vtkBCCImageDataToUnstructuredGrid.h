/**
 * @class   vtkBCCImageDataToUnstructuredGrid
 * @brief   convert a BCC volume to its Delaunay tetrahedral mesh
 *
 * The output vtkUnstructuredGrid holds every sample of the input BCC volume
 * as a point (same point ids, positions from the lattice) and the lattice's
 * Delaunay tetrahedra as VTK_TETRA cells, positively oriented (vtkTetra's
 * convention), in the order of bcc::TetrahedronEnumeration: cell ids equal
 * the cell ids of vtkBCCImageData. Every tetrahedron has one edge of each
 * sub-lattice (length T) and four of length sqrt(3)/2 T, volume T^3/12 on a
 * true BCC lattice of cube edge T.
 *
 * Point data are passed (shallow). Cell data are passed only when they are
 * per-tetrahedron (as vtkPointDataToCellData makes them on a BCC volume);
 * voxel cell data of a plain image are dropped with a warning. Field data are
 * passed except the lattice description: the output is no longer image data.
 *
 * This is the suite's route to generic VTK filters that would otherwise treat
 * the samples as Cartesian (vtkContourFilter, vtkCutter, vtkGeometryFilter,
 * ...; see vtkBCCPipelineGuard): they are exact on the tetrahedral mesh
 * (piecewise-linear interpolation in the Delaunay tetrahedra).
 *
 * The input is a vtkBCCImageData or a plain vtkImageData carrying the lattice
 * description; anything else is refused with an error.
 *
 * Pieces: a piece of a split volume holds the tetrahedra whose four vertices
 * are in the piece (its ghost planes included). Those it does not own under
 * the suite's ownership rule (bcc::PieceOwnership: the lowest storage index of
 * a tetrahedron's vertices lies in the piece's owned range on every axis;
 * the owned range comes from the input's point ghost array) are marked
 * vtkDataSetAttributes::DUPLICATECELL in the cell array vtkGhostType. With
 * one ghost level requested, the owned tetrahedra of all pieces are the
 * serial set, each exactly once; with none, the tetrahedra spanning a shared
 * plane are missing.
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
