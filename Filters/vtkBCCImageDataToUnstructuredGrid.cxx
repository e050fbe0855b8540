#include "vtkBCCImageDataToUnstructuredGrid.h"

#include "bccLattice.h"
#include "vtkBCCFilterUtilities.h"
#include "vtkBCCImageData.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetAttributes.h"
#include "vtkCellType.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkBCCSMPTools.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkBCCImageDataToUnstructuredGrid);

namespace
{
// Work is done in this many blocks, with a progress update after each.
constexpr int ProgressBlocks = 20;
}

//------------------------------------------------------------------------------
vtkBCCImageDataToUnstructuredGrid::vtkBCCImageDataToUnstructuredGrid() = default;

//------------------------------------------------------------------------------
vtkBCCImageDataToUnstructuredGrid::~vtkBCCImageDataToUnstructuredGrid() = default;

//------------------------------------------------------------------------------
int vtkBCCImageDataToUnstructuredGrid::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCImageDataToUnstructuredGrid::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  vtkSmartPointer<vtkBCCImageData> bccInput = bcc::GetBCCInput(this, input,
    "Resample Cartesian data with vtkBCCResampleFromCartesian first.");
  if (!bccInput)
  {
    return 0;
  }

  bcc::Geometry geometry;
  bcc::Extent extent;
  bccInput->GetLatticeGeometry(geometry);
  bccInput->GetLatticeExtent(extent);
  const bcc::TetrahedronEnumeration enumeration(extent);
  const vtkIdType numberOfPoints = extent.NumberOfSamples();
  const vtkIdType numberOfCells = enumeration.NumberOfTetrahedra();

  // Up front, the arrays it allocates (exact): 3 double coordinates per
  // point; per tetrahedron 4 connectivity ids, an offset (vtkIdType) and the
  // cell type vtkUnstructuredGrid keeps (1 byte). A piece's ghost bytes
  // (1 per tetrahedron) are checked when they are allocated.
  const double cellBytes = 5.0 * sizeof(vtkIdType) + 1.0;
  const double bytes = numberOfPoints * 3.0 * sizeof(double) + numberOfCells * cellBytes;
  if (!bcc::CheckMemoryBudget(this, bytes,
        "The tetrahedral grid (" + std::to_string(numberOfCells) + " tetrahedra)",
        "render with a BCC volume mapper (GPU ray caster, texture slicing, CPU ray caster), "
        "extract a sub-volume first (vtkBCCExtractVOI) or use a smaller volume",
        static_cast<double>(numberOfPoints)))
  {
    output->Initialize();
    return 0;
  }

  // Points: the sample positions, in point-id order.
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  if (!bcc::AllocateTuples(this, coordinates, numberOfPoints) ||
    !bcc::AllocateTuples(this, offsets, numberOfCells + 1) ||
    !bcc::AllocateTuples(this, connectivity, 4 * numberOfCells))
  {
    return 0;
  }
  double* xyz = coordinates->GetPointer(0);
  const bool pointsDone = bcc::ParallelForWithProgress(
    this, 0, numberOfPoints,
    [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType id = begin; id < end; ++id)
      {
        const auto ijk = extent.PointIndex(id);
        geometry.IndexToPosition(ijk[0], ijk[1], ijk[2], xyz + 3 * id);
      }
    },
    0.0, 0.2, ProgressBlocks);

  // Cells: positively oriented tetrahedra in enumeration order.
  vtkIdType* offset = offsets->GetPointer(0);
  vtkIdType* ids = connectivity->GetPointer(0);
  offset[numberOfCells] = 4 * numberOfCells;
  const bool cellsDone = pointsDone &&
    bcc::ParallelForWithProgress(this, 0, numberOfCells, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType cellId = begin; cellId < end; ++cellId)
      {
        const bcc::Tetrahedron t = enumeration.GetTetrahedron(cellId);
        // (V0, V1, V2, V3) or (V0, V1, V3, V2), whichever is positive.
        const bool positive = t.IsPositivelyOrdered();
        vtkIdType* cell = ids + 4 * cellId;
        cell[0] = extent.PointId(t.Vertex(0));
        cell[1] = extent.PointId(t.Vertex(1));
        cell[2] = extent.PointId(t.Vertex(positive ? 2 : 3));
        cell[3] = extent.PointId(t.Vertex(positive ? 3 : 2));
        offset[cellId] = 4 * cellId;
      }
    },
      0.2, 1.0, ProgressBlocks);
  if (!cellsDone)
  {
    output->Initialize();
    return 1;
  }

  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  output->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  output->SetCells(VTK_TETRA, cells);

  output->GetPointData()->PassData(bccInput->GetPointData());
  vtkCellData* inCellData = bccInput->GetCellData();
  if (inCellData->GetNumberOfArrays() > 0)
  {
    if (inCellData->GetNumberOfTuples() == numberOfCells)
    {
      output->GetCellData()->PassData(inCellData);
    }
    else
    {
      vtkWarningMacro("The input's cell data have " << inCellData->GetNumberOfTuples()
                                                    << " tuples, not one per tetrahedron ("
                                                    << numberOfCells << "): not passed.");
    }
  }

  // Pieces: the tetrahedra this piece does not own are ghost cells.
  bcc::PieceOwnership ownership;
  std::string ownershipError;
  if (!vtkBCCImageData::GetPieceOwnership(bccInput, ownership, &ownershipError))
  {
    vtkErrorMacro("Cannot tell which tetrahedra this piece owns: " << ownershipError << ".");
    output->Initialize();
    return 0;
  }
  if (!ownership.OwnsAll())
  {
    vtkNew<vtkUnsignedCharArray> ghosts;
    ghosts->SetName(vtkDataSetAttributes::GhostArrayName());
    if (!bcc::AllocateTuples(this, ghosts, numberOfCells))
    {
      output->Initialize();
      return 0;
    }
    auto* passed = vtkArrayDownCast<vtkUnsignedCharArray>(
      output->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName()));
    unsigned char* g = ghosts->GetPointer(0);
    vtkBCCSMPTools::For(0, numberOfCells, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType cellId = begin; cellId < end; ++cellId)
      {
        const unsigned char previous = passed ? passed->GetValue(cellId) : 0;
        g[cellId] = ownership.Owns(enumeration.GetTetrahedron(cellId))
          ? previous
          : static_cast<unsigned char>(previous | vtkDataSetAttributes::DUPLICATECELL);
      }
    });
    output->GetCellData()->AddArray(ghosts);
  }

  // Field data without the lattice description (a fresh object: the pipeline
  // may have shared the input's arrays with the output's field data).
  vtkNew<vtkFieldData> fieldData;
  if (bccInput->GetFieldData())
  {
    fieldData->ShallowCopy(bccInput->GetFieldData());
  }
  fieldData->RemoveArray(vtkBCCImageData::GetLatticeArrayName());
  output->SetFieldData(fieldData);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCImageDataToUnstructuredGrid::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}

//------------------------------------------------------------------------------
vtkTypeBool vtkBCCImageDataToUnstructuredGrid::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  return bcc::ReportingOutOfMemory(
    this, outInfo, [&] { return this->Superclass::ProcessRequest(request, inInfo, outInfo); });
}
