/**
 * @class   vtkBCCImageData
 * @brief   image data sampled on a Body-Centered Cubic (BCC) lattice
 *
 * Stores samples in the thesis's eq. 1.9 scheme: an extent (i, j, k) like
 * vtkImageData, but sample (i, j, k) sits at
 *   origin + ((i + p/2) sx, (j + p/2) sy, k sz),   p = k mod 2
 * with p taken on the ABSOLUTE extent index k, so any piece of a split volume
 * is still correct. Even planes form the primary Cartesian sub-lattice, odd
 * planes the secondary one; it is a true BCC lattice of cube edge T when
 * sx = sy = 2 sz = T, a scaled lattice otherwise. The direction matrix must
 * be the identity.
 *
 * Everything geometric of vtkDataSet is BCC-correct (GetPoint, the bounds,
 * FindPoint, and the cells: the lattice's Delaunay tetrahedra, VTK_TETRA,
 * about 6 per sample), so generic vtkDataSet consumers give correct results;
 * stock filters that special-case image data are refused by
 * vtkBCCPipelineGuard. The lattice description also lives in field data
 * (GetLatticeArrayName()), so that it survives ParaView's data delivery, the
 * XML reader and ShallowCopy, which hand back a plain vtkImageData;
 * HasLatticeDescription() recognises such an image and GetBCCView() wraps it
 * without copying samples.
 *
 * @sa bccLattice.h vtkBCCPipelineGuard vtkBCCImageDataToUnstructuredGrid
 */
#ifndef vtkBCCImageData_h
#define vtkBCCImageData_h

#include "vtkBCCDataModelModule.h" // For export macro
#include "vtkImageData.h"
#include "vtkSmartPointer.h" // For GetBCCView

#include <memory> // For std::unique_ptr
#include <string> // For GetLatticeDescriptionError

class vtkInformation;
class vtkInformationVector;
class vtkPoints;
class vtkTetra;

#ifndef __VTK_WRAP__
namespace bcc
{
struct Geometry;
struct Extent;
struct PieceOwnership;
}
#endif

class VTKBCCDATAMODEL_EXPORT vtkBCCImageData : public vtkImageData
{
public:
  static vtkBCCImageData* New();
  static vtkBCCImageData* ExtendedNew();
  vtkTypeMacro(vtkBCCImageData, vtkImageData);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The field-data description of the lattice. A vtkImageData whose field
   * data holds an integer array of this name whose first value is
   * GetLatticeDescriptionVersion() is a BCC volume to every consumer of the
   * suite. A vtkBCCImageData always carries it.
   *
   * The description is validated exactly: one tuple of one component whose
   * value is a finite integer equal to GetLatticeDescriptionVersion(). An
   * array of that name that is anything else (another version, NaN, several
   * values, a string array, ...) is malformed: HasLatticeDescription()
   * reports it as a VTK error and returns false, and
   * GetLatticeDescriptionError() returns the reason ("" when the object
   * carries a valid description or none).
   */
  static const char* GetLatticeArrayName();
  /**
   * Name of the field-data record of the Cartesian grid a BCC volume was
   * resampled from ("BCCCartesianGrid"; its values and checks:
   * vtkBCCResampleFromCartesian::AddCartesianGrid / GetCartesianGrid). The
   * suite's raw and sisl files keep it in their sidecar.
   */
  static const char* GetCartesianGridArrayName();
  static int GetLatticeDescriptionVersion();
  static bool HasLatticeDescription(vtkDataObject* object);
  static std::string GetLatticeDescriptionError(vtkDataObject* object);
  static void AddLatticeDescription(vtkImageData* image);
  static void RemoveLatticeDescription(vtkDataObject* object);
  ///@}

  /**
   * A vtkBCCImageData for a BCC volume: the object itself when it already is
   * one, otherwise a new vtkBCCImageData sharing the arrays of a plain
   * vtkImageData that carries the lattice description (no samples are
   * copied). Returns nullptr for anything else.
   */
  static vtkSmartPointer<vtkBCCImageData> GetBCCView(vtkDataObject* object);

  ///@{
  /**
   * Retrieve an instance of this class from an information object.
   */
  static vtkBCCImageData* GetData(vtkInformation* info);
  static vtkBCCImageData* GetData(vtkInformationVector* v, int i = 0);
  ///@}

  ///@{
  /**
   * Lattice queries. A true BCC lattice has sx = sy = 2 sz; its cube edge is
   * GetLatticeSpacing() = sx. The equivalent Cartesian spacing (same quality
   * for isotropic band-limited data, Theussl et al. 2001) is T / sqrt(2) per
   * axis, i.e. (sx, sy, 2 sz) / sqrt(2).
   */
  bool IsTrueBCC();
  double GetLatticeSpacing();
  void GetEquivalentCartesianSpacing(double h[3]);
  ///@}

  ///@{
  /**
   * Sub-lattices: 0 = primary (even absolute k), 1 = secondary (odd k).
   */
  static int GetSubLatticeOfPlane(int k);
  int GetSubLatticeOfPoint(vtkIdType ptId);
  vtkIdType GetNumberOfSamplesOfSubLattice(int subLattice);
  ///@}

  /**
   * Position of the sample with absolute storage index (i, j, k); the index
   * need not lie in the extent.
   */
  void GetSamplePosition(int i, int j, int k, double x[3]);

  /**
   * Fill `points` with the positions of all samples, in point-id order.
   */
  void GetPoints(vtkPoints* points);

  /**
   * The Delaunay tetrahedron containing x, with its point ids (positively
   * oriented) and barycentric weights. Returns its cell id, or -1 when x is
   * outside every tetrahedron of the extent.
   */
  vtkIdType FindTetrahedron(const double x[3], vtkIdType ptIds[4], double weights[4]);

  ///@{
  /**
   * vtkDataSet API, BCC-correct. Cells are the Delaunay tetrahedra.
   */
  double* GetPoint(vtkIdType ptId) VTK_SIZEHINT(3) override;
  void GetPoint(vtkIdType id, double x[3]) override;
  vtkIdType FindPoint(double x, double y, double z) override
  {
    double p[3] = { x, y, z };
    return this->FindPoint(p);
  }
  vtkIdType FindPoint(double x[3]) override;
  void ComputeBounds() override;
  vtkIdType GetNumberOfCells() override;
  vtkCell* GetCell(vtkIdType cellId) override;
  vtkCell* GetCell(int i, int j, int k) override;
  void GetCell(vtkIdType cellId, vtkGenericCell* cell) override;
  void GetCellBounds(vtkIdType cellId, double bounds[6]) override;
  int GetCellType(vtkIdType cellId) override;
  vtkIdType GetCellSize(vtkIdType cellId) override;
  using vtkImageData::GetCellPoints;
  void GetCellPoints(vtkIdType cellId, vtkIdList* ptIds) override;
  void GetPointCells(vtkIdType ptId, vtkIdList* cellIds) override;
  int GetMaxCellSize() override { return 4; }
  void GetCellNeighbors(vtkIdType cellId, vtkIdList* ptIds, vtkIdList* cellIds) override;
  vtkIdType FindCell(double x[3], vtkCell* cell, vtkIdType cellId, double tol2, int& subId,
    double pcoords[3], double* weights) override;
  vtkIdType FindCell(double x[3], vtkCell* cell, vtkGenericCell* gencell, vtkIdType cellId,
    double tol2, int& subId, double pcoords[3], double* weights) override;
  vtkCell* FindAndGetCell(double x[3], vtkCell* cell, vtkIdType cellId, double tol2, int& subId,
    double pcoords[3], double* weights) override;
  bool HasAnyBlankCells() override { return false; }
  ///@}

  /**
   * Ghost marking of a piece, called by VTK's pipeline on the output of an
   * algorithm that produces sub-extents (CAN_PRODUCE_SUB_EXTENT) when ghost
   * levels are requested. Points outside the piece's zero extent `zeroExt`
   * are marked vtkDataSetAttributes::DUPLICATEPOINT in the point array
   * vtkGhostType, as vtkDataSet does; the cells are the tetrahedra, and those
   * the piece does not own (bcc::PieceOwnership: the lowest storage index of a
   * tetrahedron's vertices lies in the owned range on every axis) are marked
   * DUPLICATECELL in the cell array vtkGhostType, one value per tetrahedron
   * in cell-id order. The owned tetrahedra of all pieces are the serial ones,
   * each once. A Cartesian image is marked by the superclass.
   */
  void GenerateGhostArray(int zeroExt[6], bool cellOnly) override;
  using vtkImageData::GenerateGhostArray;

  /**
   * The tetrahedra a piece owns, from its point ghost array (the zero extent
   * is the box of the points not marked DUPLICATEPOINT; an axis is closed at
   * its upper end where no ghost plane lies beyond it). An image without
   * ghost points owns everything. Returns false (with the reason in `error`)
   * when the ghost points do not leave a box.
   */
  static bool GetPieceOwnership(vtkImageData* image, int ownedExtent[6], bool closedHi[3],
    std::string* error = nullptr);
#ifndef __VTK_WRAP__
  static bool GetPieceOwnership(
    vtkImageData* image, bcc::PieceOwnership& ownership, std::string* error = nullptr);
#endif

  ///@{
  /**
   * Copies keep the lattice: a copy of a BCC volume (a vtkBCCImageData or a
   * vtkImageData carrying the description) is BCC. A copy of a Cartesian
   * image stays Cartesian: the object then behaves exactly like a
   * vtkImageData (its points, bounds and cells are the superclass's, it
   * carries no description and HasLatticeDescription() is false). This keeps
   * Cartesian data Cartesian in pipelines that reuse a vtkBCCImageData output
   * for a new, Cartesian input. DeclareBCC() makes the current samples BCC.
   */
  void CopyStructure(vtkDataSet* ds) override;
  void ShallowCopy(vtkDataObject* src) override;
  void DeepCopy(vtkDataObject* src) override;
  void Initialize() override;
  void DeclareBCC();
  bool GetHoldsCartesianImage() { return this->HoldsCartesianImage; }
  ///@}

#ifndef __VTK_WRAP__
  ///@{
  /**
   * The lattice in the terms of the VTK-free core (bccLattice.h).
   */
  void GetLatticeGeometry(bcc::Geometry& geometry);
  void GetLatticeExtent(bcc::Extent& extent);
  ///@}
#endif

protected:
  vtkBCCImageData();
  ~vtkBCCImageData() override;

private:
  vtkBCCImageData(const vtkBCCImageData&) = delete;
  void operator=(const vtkBCCImageData&) = delete;

  bool CheckDirection();
  void AdoptLatticeOf(vtkDataObject* src);
  void FillTetrahedron(vtkIdType cellId, vtkIdType ptIds[4]);

  vtkSmartPointer<vtkTetra> Tetra;
  double PointBuffer[3];
  bool HoldsCartesianImage;
};

#endif
