#include "vtkBCCImageData.h"

#include "bccLattice.h"

#include "vtkAbstractArray.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkFieldData.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkTetra.h"
#include "vtkUnsignedCharArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkPointData.h"
#include "vtkCellData.h"
#include "vtkStructuredData.h"

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkBCCImageData);
vtkStandardExtendedNewMacro(vtkBCCImageData);

namespace
{
constexpr const char* LatticeArrayName = "BCCLattice";
constexpr int LatticeDescriptionVersion = 1;

std::string LatticeDescriptionError(vtkFieldData* fieldData);

// Oriented vertices of a tetrahedron (VTK's vtkTetra convention).
void OrientedVertices(const bcc::Tetrahedron& t, bcc::Lattice3 v[4])
{
  const bool positive = t.IsPositivelyOrdered();
  v[0] = t.Vertex(0);
  v[1] = t.Vertex(1);
  v[2] = t.Vertex(positive ? 2 : 3);
  v[3] = t.Vertex(positive ? 3 : 2);
}
}

//------------------------------------------------------------------------------
vtkBCCImageData::vtkBCCImageData()
  : Tetra(vtkSmartPointer<vtkTetra>::New())
  , HoldsCartesianImage(false)
{
  this->PointBuffer[0] = this->PointBuffer[1] = this->PointBuffer[2] = 0.0;
  // A true BCC lattice of unit cube edge by default.
  this->SetSpacing(1.0, 1.0, 0.5);
  vtkBCCImageData::AddLatticeDescription(this);
}

//------------------------------------------------------------------------------
vtkBCCImageData::~vtkBCCImageData() = default;

//------------------------------------------------------------------------------
const char* vtkBCCImageData::GetLatticeArrayName()
{
  return LatticeArrayName;
}

//------------------------------------------------------------------------------
const char* vtkBCCImageData::GetCartesianGridArrayName()
{
  return "BCCCartesianGrid";
}

//------------------------------------------------------------------------------
int vtkBCCImageData::GetLatticeDescriptionVersion()
{
  return LatticeDescriptionVersion;
}

//------------------------------------------------------------------------------
bool vtkBCCImageData::HasLatticeDescription(vtkDataObject* object)
{
  if (auto* bcc = vtkBCCImageData::SafeDownCast(object))
  {
    return !bcc->HoldsCartesianImage;
  }
  if (!vtkImageData::SafeDownCast(object) || !object->GetFieldData() ||
    !object->GetFieldData()->GetAbstractArray(LatticeArrayName))
  {
    return false;
  }
  const std::string error = vtkBCCImageData::GetLatticeDescriptionError(object);
  if (!error.empty())
  {
    vtkErrorWithObjectMacro(object, << error);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
std::string vtkBCCImageData::GetLatticeDescriptionError(vtkDataObject* object)
{
  if (vtkBCCImageData::SafeDownCast(object) || !object)
  {
    return std::string();
  }
  return LatticeDescriptionError(object->GetFieldData());
}

//------------------------------------------------------------------------------
namespace
{
std::string LatticeDescriptionError(vtkFieldData* fieldData)
{
  vtkAbstractArray* abstract = fieldData ? fieldData->GetAbstractArray(LatticeArrayName) : nullptr;
  if (!abstract)
  {
    return std::string();
  }
  const std::string prefix = std::string("Malformed BCC lattice description (field array '") +
    LatticeArrayName + "'): ";
  auto* array = vtkDataArray::SafeDownCast(abstract);
  if (!array)
  {
    return prefix + "it is a " + abstract->GetClassName() + ", not a numeric array.";
  }
  // Pieces gathered by an append filter concatenate field data: n copies of
  // the version are still one description; anything else is malformed.
  const vtkIdType tuples = array->GetNumberOfTuples();
  if (array->GetNumberOfComponents() != 1 || tuples < 1 || tuples > 65536)
  {
    return prefix + "it must hold one value (the version), not " + std::to_string(tuples) +
      " tuples of " + std::to_string(array->GetNumberOfComponents()) + " components.";
  }
  for (vtkIdType t = 0; t < tuples; ++t)
  {
    const double version = array->GetComponent(t, 0);
    if (!std::isfinite(version) || version != std::floor(version))
    {
      return prefix + "the version " + std::to_string(version) + " is not an integer.";
    }
    if (version != static_cast<double>(LatticeDescriptionVersion))
    {
      return prefix + "unknown version " +
        std::to_string(static_cast<long long>(std::max(-1e18, std::min(1e18, version)))) +
        " (this build reads version " + std::to_string(LatticeDescriptionVersion) + ").";
    }
  }
  return std::string();
}
}

//------------------------------------------------------------------------------
void vtkBCCImageData::AddLatticeDescription(vtkImageData* image)
{
  if (!image)
  {
    return;
  }
  vtkFieldData* old = image->GetFieldData();
  vtkAbstractArray* existing = old ? old->GetAbstractArray(LatticeArrayName) : nullptr;
  if (existing && LatticeDescriptionError(old).empty())
  {
    return;
  }
  // A new field data object: a shallow copy may share the old one with its
  // source, which must not change.
  vtkNew<vtkFieldData> fd;
  if (old)
  {
    fd->ShallowCopy(old);
  }
  image->SetFieldData(fd);
  vtkNew<vtkIntArray> description;
  description->SetName(LatticeArrayName);
  description->SetNumberOfValues(1);
  description->SetValue(0, LatticeDescriptionVersion);
  fd->AddArray(description);
}

//------------------------------------------------------------------------------
void vtkBCCImageData::RemoveLatticeDescription(vtkDataObject* object)
{
  if (object && object->GetFieldData())
  {
    object->GetFieldData()->RemoveArray(LatticeArrayName);
  }
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkBCCImageData> vtkBCCImageData::GetBCCView(vtkDataObject* object)
{
  if (auto* bcc = vtkBCCImageData::SafeDownCast(object))
  {
    return bcc->HoldsCartesianImage ? nullptr : bcc;
  }
  if (!vtkBCCImageData::HasLatticeDescription(object))
  {
    return nullptr;
  }
  auto view = vtkSmartPointer<vtkBCCImageData>::New();
  view->ShallowCopy(object);
  return view;
}

//------------------------------------------------------------------------------
vtkBCCImageData* vtkBCCImageData::GetData(vtkInformation* info)
{
  return info ? vtkBCCImageData::SafeDownCast(info->Get(vtkDataObject::DATA_OBJECT())) : nullptr;
}

//------------------------------------------------------------------------------
vtkBCCImageData* vtkBCCImageData::GetData(vtkInformationVector* v, int i)
{
  return vtkBCCImageData::GetData(v->GetInformationObject(i));
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GetLatticeGeometry(bcc::Geometry& geometry)
{
  const double* origin = this->GetOrigin();
  const double* spacing = this->GetSpacing();
  for (int a = 0; a < 3; ++a)
  {
    geometry.Origin[a] = origin[a];
    geometry.Spacing[a] = spacing[a];
  }
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GetLatticeExtent(bcc::Extent& extent)
{
  extent = bcc::Extent::FromInts(this->GetExtent());
}

//------------------------------------------------------------------------------
bool vtkBCCImageData::IsTrueBCC()
{
  bcc::Geometry g;
  this->GetLatticeGeometry(g);
  return g.IsTrueBCC();
}

//------------------------------------------------------------------------------
double vtkBCCImageData::GetLatticeSpacing()
{
  return this->GetSpacing()[0];
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GetEquivalentCartesianSpacing(double h[3])
{
  bcc::Geometry g;
  this->GetLatticeGeometry(g);
  g.EquivalentCartesianSpacing(h);
}

//------------------------------------------------------------------------------
int vtkBCCImageData::GetSubLatticeOfPlane(int k)
{
  return bcc::Parity(k);
}

//------------------------------------------------------------------------------
int vtkBCCImageData::GetSubLatticeOfPoint(vtkIdType ptId)
{
  bcc::Extent e;
  this->GetLatticeExtent(e);
  return bcc::Parity(e.PointIndex(ptId)[2]);
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCImageData::GetNumberOfSamplesOfSubLattice(int subLattice)
{
  bcc::Extent e;
  this->GetLatticeExtent(e);
  if (e.IsEmpty())
  {
    return 0;
  }
  vtkIdType planes = 0;
  for (bcc::Index k = e.Lo[2]; k <= e.Hi[2]; ++k)
  {
    planes += bcc::Parity(k) == (subLattice ? 1 : 0) ? 1 : 0;
  }
  return planes * e.Dimension(0) * e.Dimension(1);
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GetSamplePosition(int i, int j, int k, double x[3])
{
  bcc::Geometry g;
  this->GetLatticeGeometry(g);
  g.IndexToPosition(i, j, k, x);
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GetPoints(vtkPoints* points)
{
  if (!points)
  {
    return;
  }
  const vtkIdType n = this->GetNumberOfPoints();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType id = 0; id < n; ++id)
  {
    double x[3];
    this->GetPoint(id, x);
    points->SetPoint(id, x);
  }
}

//------------------------------------------------------------------------------
double* vtkBCCImageData::GetPoint(vtkIdType ptId)
{
  if (this->HoldsCartesianImage)
  {
    return this->Superclass::GetPoint(ptId);
  }
  this->GetPoint(ptId, this->PointBuffer);
  return this->PointBuffer;
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GetPoint(vtkIdType id, double x[3])
{
  if (this->HoldsCartesianImage)
  {
    this->Superclass::GetPoint(id, x);
    return;
  }
  bcc::Extent e;
  this->GetLatticeExtent(e);
  if (e.IsEmpty() || id < 0 || id >= e.NumberOfSamples())
  {
    vtkErrorMacro("Point id " << id << " is out of range.");
    x[0] = x[1] = x[2] = 0.0;
    return;
  }
  const auto ijk = e.PointIndex(id);
  bcc::Geometry g;
  this->GetLatticeGeometry(g);
  g.IndexToPosition(ijk[0], ijk[1], ijk[2], x);
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCImageData::FindPoint(double x[3])
{
  if (this->HoldsCartesianImage)
  {
    return this->Superclass::FindPoint(x);
  }
  bcc::Extent e;
  this->GetLatticeExtent(e);
  if (e.IsEmpty())
  {
    return -1;
  }
  const double* b = this->GetBounds();
  for (int a = 0; a < 3; ++a)
  {
    const double tol = 1e-12 * std::max(1.0, std::abs(b[2 * a + 1] - b[2 * a]));
    if (!(x[a] >= b[2 * a] - tol && x[a] <= b[2 * a + 1] + tol))
    {
      return -1;
    }
  }
  bcc::Geometry g;
  this->GetLatticeGeometry(g);
  double L[3];
  g.PositionToLattice(x, L);
  bcc::Lattice3 site;
  if (!bcc::NearestSampleInExtent(g, e, L, site))
  {
    return -1;
  }
  return e.PointId(site);
}

//------------------------------------------------------------------------------
bool vtkBCCImageData::CheckDirection()
{
  vtkMatrix3x3* m = this->GetDirectionMatrix();
  if (m && !m->IsIdentity())
  {
    vtkWarningMacro("vtkBCCImageData ignores its direction matrix: the BCC lattice is "
                    "axis-aligned. Reset it to the identity.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCImageData::ComputeBounds()
{
  if (this->HoldsCartesianImage)
  {
    this->Superclass::ComputeBounds();
    return;
  }
  if (this->GetMTime() <= this->ComputeTime)
  {
    return;
  }
  this->CheckDirection();
  bcc::Extent e;
  this->GetLatticeExtent(e);
  if (e.IsEmpty())
  {
    vtkMath::UninitializeBounds(this->Bounds);
  }
  else
  {
    bcc::Geometry g;
    this->GetLatticeGeometry(g);
    e.Bounds(g, this->Bounds);
  }
  this->ComputeTime.Modified();
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCImageData::GetNumberOfCells()
{
  if (this->HoldsCartesianImage)
  {
    return this->Superclass::GetNumberOfCells();
  }
  bcc::Extent e;
  this->GetLatticeExtent(e);
  return bcc::TetrahedronEnumeration(e).NumberOfTetrahedra();
}

//------------------------------------------------------------------------------
void vtkBCCImageData::FillTetrahedron(vtkIdType cellId, vtkIdType ptIds[4])
{
  bcc::Extent e;
  this->GetLatticeExtent(e);
  const bcc::TetrahedronEnumeration en(e);
  bcc::Lattice3 v[4];
  OrientedVertices(en.GetTetrahedron(cellId), v);
  for (int n = 0; n < 4; ++n)
  {
    ptIds[n] = e.PointId(v[n]);
  }
}

//------------------------------------------------------------------------------
vtkCell* vtkBCCImageData::GetCell(vtkIdType cellId)
{
  if (this->HoldsCartesianImage)
  {
    return this->Superclass::GetCell(cellId);
  }
  if (cellId < 0 || cellId >= this->GetNumberOfCells())
  {
    vtkErrorMacro("Cell id " << cellId << " is out of range.");
    return nullptr;
  }
  vtkIdType ids[4];
  this->FillTetrahedron(cellId, ids);
  for (int n = 0; n < 4; ++n)
  {
    double x[3];
    this->GetPoint(ids[n], x);
    this->Tetra->PointIds->SetId(n, ids[n]);
    this->Tetra->Points->SetPoint(n, x);
  }
  return this->Tetra;
}

//------------------------------------------------------------------------------
vtkCell* vtkBCCImageData::GetCell(int, int, int)
{
  vtkErrorMacro("The cells of a BCC lattice are tetrahedra, not voxels (i, j, k): "
                "use GetCell(cellId) or vtkBCCImageDataToUnstructuredGrid.");
  return nullptr;
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GetCell(vtkIdType cellId, vtkGenericCell* cell)
{
  if (this->HoldsCartesianImage)
  {
    this->Superclass::GetCell(cellId, cell);
    return;
  }
  if (cellId < 0 || cellId >= this->GetNumberOfCells())
  {
    cell->SetCellTypeToEmptyCell();
    return;
  }
  vtkIdType ids[4];
  this->FillTetrahedron(cellId, ids);
  cell->SetCellTypeToTetra();
  for (int n = 0; n < 4; ++n)
  {
    double x[3];
    this->GetPoint(ids[n], x);
    cell->PointIds->SetId(n, ids[n]);
    cell->Points->SetPoint(n, x);
  }
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GetCellBounds(vtkIdType cellId, double bounds[6])
{
  if (this->HoldsCartesianImage)
  {
    this->Superclass::GetCellBounds(cellId, bounds);
    return;
  }
  if (cellId < 0 || cellId >= this->GetNumberOfCells())
  {
    vtkMath::UninitializeBounds(bounds);
    return;
  }
  vtkIdType ids[4];
  this->FillTetrahedron(cellId, ids);
  for (int n = 0; n < 4; ++n)
  {
    double x[3];
    this->GetPoint(ids[n], x);
    for (int a = 0; a < 3; ++a)
    {
      bounds[2 * a] = n ? std::min(bounds[2 * a], x[a]) : x[a];
      bounds[2 * a + 1] = n ? std::max(bounds[2 * a + 1], x[a]) : x[a];
    }
  }
}

//------------------------------------------------------------------------------
int vtkBCCImageData::GetCellType(vtkIdType cellId)
{
  if (this->HoldsCartesianImage)
  {
    return this->Superclass::GetCellType(cellId);
  }
  return (cellId >= 0 && cellId < this->GetNumberOfCells()) ? VTK_TETRA : VTK_EMPTY_CELL;
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCImageData::GetCellSize(vtkIdType cellId)
{
  if (this->HoldsCartesianImage)
  {
    return this->Superclass::GetCellSize(cellId);
  }
  return (cellId >= 0 && cellId < this->GetNumberOfCells()) ? 4 : 0;
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GetCellPoints(vtkIdType cellId, vtkIdList* ptIds)
{
  if (this->HoldsCartesianImage)
  {
    this->Superclass::GetCellPoints(cellId, ptIds);
    return;
  }
  ptIds->Reset();
  if (cellId < 0 || cellId >= this->GetNumberOfCells())
  {
    return;
  }
  vtkIdType ids[4];
  this->FillTetrahedron(cellId, ids);
  ptIds->SetNumberOfIds(4);
  for (int n = 0; n < 4; ++n)
  {
    ptIds->SetId(n, ids[n]);
  }
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GetPointCells(vtkIdType ptId, vtkIdList* cellIds)
{
  if (this->HoldsCartesianImage)
  {
    this->Superclass::GetPointCells(ptId, cellIds);
    return;
  }
  cellIds->Reset();
  bcc::Extent e;
  this->GetLatticeExtent(e);
  if (ptId < 0 || ptId >= e.NumberOfSamples())
  {
    return;
  }
  const bcc::TetrahedronEnumeration en(e);
  const auto ijk = e.PointIndex(ptId);
  const bcc::Lattice3 L = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
  // A site is an end of exactly one edge (of its own sub-lattice) of each of
  // its tetrahedra: the 6 edges through it, 4 tetrahedra each.
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      bcc::Lattice3 start = L;
      start[axis] -= side ? 2 : 0;
      for (const auto& t : bcc::TetrahedraAroundEdge(start, axis))
      {
        const bcc::Index id = en.GetId(t);
        if (id >= 0)
        {
          cellIds->InsertNextId(id);
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GetCellNeighbors(vtkIdType cellId, vtkIdList* ptIds, vtkIdList* cellIds)
{
  if (this->HoldsCartesianImage)
  {
    this->Superclass::GetCellNeighbors(cellId, ptIds, cellIds);
    return;
  }
  // The generic implementation works through GetPointCells.
  this->vtkDataSet::GetCellNeighbors(cellId, ptIds, cellIds);
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCImageData::FindTetrahedron(
  const double x[3], vtkIdType ptIds[4], double weights[4])
{
  if (this->HoldsCartesianImage)
  {
    return -1;
  }
  bcc::Extent e;
  this->GetLatticeExtent(e);
  if (e.IsEmpty())
  {
    return -1;
  }
  bcc::Geometry g;
  this->GetLatticeGeometry(g);
  double L[3];
  g.PositionToLattice(x, L);
  if (!(std::isfinite(L[0]) && std::isfinite(L[1]) && std::isfinite(L[2])))
  {
    return -1;
  }
  const bcc::Tetrahedron t = bcc::LocateTetrahedron(L);
  const bcc::TetrahedronEnumeration en(e);
  const bcc::Index id = en.GetId(t);
  if (id < 0)
  {
    return -1;
  }
  double w[4];
  t.Barycentric(L, w);
  const bool positive = t.IsPositivelyOrdered();
  bcc::Lattice3 v[4];
  OrientedVertices(t, v);
  weights[0] = w[0];
  weights[1] = w[1];
  weights[2] = positive ? w[2] : w[3];
  weights[3] = positive ? w[3] : w[2];
  for (int n = 0; n < 4; ++n)
  {
    ptIds[n] = e.PointId(v[n]);
  }
  return id;
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCImageData::FindCell(double x[3], vtkCell* cell, vtkIdType cellId, double tol2,
  int& subId, double pcoords[3], double* weights)
{
  if (this->HoldsCartesianImage)
  {
    return this->Superclass::FindCell(x, cell, cellId, tol2, subId, pcoords, weights);
  }
  vtkIdType ids[4];
  double w[4];
  const vtkIdType id = this->FindTetrahedron(x, ids, w);
  if (id < 0)
  {
    return -1;
  }
  subId = 0;
  pcoords[0] = w[1];
  pcoords[1] = w[2];
  pcoords[2] = w[3];
  if (weights)
  {
    std::copy(w, w + 4, weights);
  }
  return id;
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCImageData::FindCell(double x[3], vtkCell* cell, vtkGenericCell* vtkNotUsed(gencell),
  vtkIdType cellId, double tol2, int& subId, double pcoords[3], double* weights)
{
  return this->FindCell(x, cell, cellId, tol2, subId, pcoords, weights);
}

//------------------------------------------------------------------------------
vtkCell* vtkBCCImageData::FindAndGetCell(double x[3], vtkCell* cell, vtkIdType cellId,
  double tol2, int& subId, double pcoords[3], double* weights)
{
  if (this->HoldsCartesianImage)
  {
    return this->Superclass::FindAndGetCell(x, cell, cellId, tol2, subId, pcoords, weights);
  }
  const vtkIdType id = this->FindCell(x, cell, cellId, tol2, subId, pcoords, weights);
  return id < 0 ? nullptr : this->GetCell(id);
}

//------------------------------------------------------------------------------
void vtkBCCImageData::GenerateGhostArray(int zeroExt[6], bool cellOnly)
{
  if (this->HoldsCartesianImage)
  {
    this->Superclass::GenerateGhostArray(zeroExt, cellOnly);
    return;
  }
  int extent[6];
  this->GetExtent(extent);
  if (std::equal(extent, extent + 6, zeroExt))
  {
    return;
  }
  const bcc::Extent box = bcc::Extent::FromInts(extent);
  const bcc::Extent zero = bcc::Extent::FromInts(zeroExt);
  if (!cellOnly)
  {
    vtkSmartPointer<vtkUnsignedCharArray> ghosts = vtkArrayDownCast<vtkUnsignedCharArray>(
      this->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
    if (!ghosts || ghosts->GetNumberOfTuples() != box.NumberOfSamples())
    {
      ghosts = vtkSmartPointer<vtkUnsignedCharArray>::New();
      ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
      ghosts->SetNumberOfTuples(box.NumberOfSamples());
      ghosts->FillValue(0);
      this->GetPointData()->AddArray(ghosts);
    }
    unsigned char* g = ghosts->GetPointer(0);
    for (vtkIdType id = 0; id < box.NumberOfSamples(); ++id)
    {
      const auto ijk = box.PointIndex(id);
      if (!zero.ContainsIndex(ijk[0], ijk[1], ijk[2]))
      {
        g[id] |= vtkDataSetAttributes::DUPLICATEPOINT;
      }
    }
  }
  // The whole extent (the executive stores it as ALL_PIECES_EXTENT) says
  // where the volume ends; without it the piece's own extent does.
  bcc::Extent reach = box;
  if (this->GetInformation()->Has(vtkDataObject::ALL_PIECES_EXTENT()))
  {
    reach = bcc::Extent::FromInts(this->GetInformation()->Get(vtkDataObject::ALL_PIECES_EXTENT()));
  }
  const bcc::PieceOwnership ownership = bcc::PieceOwnership::FromExtents(zero, reach);
  const bcc::TetrahedronEnumeration enumeration(box);
  const vtkIdType cells = enumeration.NumberOfTetrahedra();
  vtkSmartPointer<vtkUnsignedCharArray> cellGhosts = vtkArrayDownCast<vtkUnsignedCharArray>(
    this->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  if (!cellGhosts || cellGhosts->GetNumberOfTuples() != cells)
  {
    cellGhosts = vtkSmartPointer<vtkUnsignedCharArray>::New();
    cellGhosts->SetName(vtkDataSetAttributes::GhostArrayName());
    cellGhosts->SetNumberOfTuples(cells);
    cellGhosts->FillValue(0);
    this->GetCellData()->AddArray(cellGhosts);
  }
  unsigned char* g = cellGhosts->GetPointer(0);
  for (vtkIdType id = 0; id < cells; ++id)
  {
    if (!ownership.Owns(enumeration.GetTetrahedron(id)))
    {
      g[id] |= vtkDataSetAttributes::DUPLICATECELL;
    }
  }
}

//------------------------------------------------------------------------------
bool vtkBCCImageData::GetPieceOwnership(
  vtkImageData* image, int ownedExtent[6], bool closedHi[3], std::string* error)
{
  int extent[6];
  image->GetExtent(extent);
  std::copy(extent, extent + 6, ownedExtent);
  std::fill(closedHi, closedHi + 3, true);
  auto* ghosts = vtkArrayDownCast<vtkUnsignedCharArray>(
    image->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
  const bcc::Extent box = bcc::Extent::FromInts(extent);
  if (!ghosts || box.IsEmpty())
  {
    return true;
  }
  if (ghosts->GetNumberOfTuples() != box.NumberOfSamples())
  {
    if (error)
    {
      *error = "the point ghost array does not have one value per sample";
    }
    return false;
  }
  const unsigned char* g = ghosts->GetPointer(0);
  bcc::Index lo[3] = { box.Hi[0] + 1, box.Hi[1] + 1, box.Hi[2] + 1 };
  bcc::Index hi[3] = { box.Lo[0] - 1, box.Lo[1] - 1, box.Lo[2] - 1 };
  vtkIdType owned = 0;
  for (vtkIdType id = 0; id < box.NumberOfSamples(); ++id)
  {
    if (!(g[id] & vtkDataSetAttributes::DUPLICATEPOINT))
    {
      const auto ijk = box.PointIndex(id);
      for (int a = 0; a < 3; ++a)
      {
        lo[a] = std::min(lo[a], ijk[a]);
        hi[a] = std::max(hi[a], ijk[a]);
      }
      ++owned;
    }
  }
  bcc::Extent zero;
  for (int a = 0; a < 3; ++a)
  {
    zero.Lo[a] = lo[a];
    zero.Hi[a] = hi[a];
  }
  if (owned != zero.NumberOfSamples())
  {
    if (error)
    {
      *error = "the samples not marked as ghosts do not form a box";
    }
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    ownedExtent[2 * a] = static_cast<int>(zero.Lo[a]);
    ownedExtent[2 * a + 1] = static_cast<int>(zero.Hi[a]);
    closedHi[a] = box.Hi[a] <= zero.Hi[a];
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCImageData::GetPieceOwnership(
  vtkImageData* image, bcc::PieceOwnership& ownership, std::string* error)
{
  int owned[6];
  bool closedHi[3];
  if (!vtkBCCImageData::GetPieceOwnership(image, owned, closedHi, error))
  {
    return false;
  }
  ownership = bcc::PieceOwnership();
  int extent[6];
  image->GetExtent(extent);
  if (std::equal(owned, owned + 6, extent))
  {
    return true; // no ghosts: everything is owned
  }
  for (int a = 0; a < 3; ++a)
  {
    ownership.Lo[a] = owned[2 * a];
    ownership.Hi[a] = owned[2 * a + 1];
    ownership.ClosedHi[a] = closedHi[a];
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCImageData::CopyStructure(vtkDataSet* ds)
{
  this->Superclass::CopyStructure(ds);
  this->AdoptLatticeOf(ds);
}

//------------------------------------------------------------------------------
void vtkBCCImageData::ShallowCopy(vtkDataObject* src)
{
  this->Superclass::ShallowCopy(src);
  this->AdoptLatticeOf(src);
}

//------------------------------------------------------------------------------
void vtkBCCImageData::DeepCopy(vtkDataObject* src)
{
  this->Superclass::DeepCopy(src);
  this->AdoptLatticeOf(src);
}

//------------------------------------------------------------------------------
void vtkBCCImageData::AdoptLatticeOf(vtkDataObject* src)
{
  // A copy of a BCC volume is BCC. A copy of a Cartesian image is kept
  // Cartesian, so that pipelines that reuse their output object (the
  // vtkPassInputTypeAlgorithm idiom: "output->IsA(input class)") do not turn
  // Cartesian data into BCC data when their input changes lattice.
  const bool cartesian = vtkImageData::SafeDownCast(src) && !vtkBCCImageData::HasLatticeDescription(src);
  if (cartesian != this->HoldsCartesianImage)
  {
    this->HoldsCartesianImage = cartesian;
    this->Modified();
  }
  if (!cartesian)
  {
    vtkBCCImageData::AddLatticeDescription(this);
  }
}

//------------------------------------------------------------------------------
void vtkBCCImageData::DeclareBCC()
{
  if (this->HoldsCartesianImage)
  {
    this->HoldsCartesianImage = false;
    this->Modified();
  }
  vtkBCCImageData::AddLatticeDescription(this);
}

//------------------------------------------------------------------------------
void vtkBCCImageData::Initialize()
{
  this->Superclass::Initialize();
  this->HoldsCartesianImage = false;
  vtkBCCImageData::AddLatticeDescription(this);
}

//------------------------------------------------------------------------------
void vtkBCCImageData::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  if (this->HoldsCartesianImage)
  {
    os << indent << "Lattice: Cartesian (a copy of a Cartesian image; see DeclareBCC)\n";
    return;
  }
  os << indent << "Lattice: BCC (thesis eq. 1.9, parity from absolute k)\n";
  os << indent << "TrueBCC: " << (this->IsTrueBCC() ? "yes" : "no (scaled lattice)") << "\n";
  os << indent << "NumberOfTetrahedra: " << this->GetNumberOfCells() << "\n";
}
