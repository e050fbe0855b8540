#include "vtkBCCSliceFilter.h"

#include "bccMarchingTetrahedra.h"
#include "vtkBCCFilterUtilities.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolator.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCMarchingTetrahedra.h"

#include "vtkCellArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkBCCSliceFilter);
vtkCxxSetObjectMacro(vtkBCCSliceFilter, Plane, vtkPlane);

namespace
{
/**
 * The signed distance to the plane, A i + B[row] at sample (i, j, k) of row
 * (j, k): monotone in i along every row (rounding is monotone), so the
 * class changes at most once per row and is found by bisection.
 */
struct PlaneDistance
{
  double A = 0.0;
  std::vector<double> B;

  double Value(bcc::Index, bcc::Index i, bcc::Index row) const
  {
    return this->A * static_cast<double>(i) + this->B[static_cast<size_t>(row)];
  }
  int Class(bcc::Index pid, bcc::Index i, bcc::Index row) const
  {
    return this->Value(pid, i, row) >= 0.0 ? 1 : 0;
  }
};

/** The signed distance to the unit-normal plane (origin, normal) per row of `extent`. */
PlaneDistance MakePlaneDistance(const bcc::Geometry& geometry, const bcc::Extent& extent,
  const double origin[3], const double normal[3])
{
  // n . (x(i, j, k) - o) = A i + B(j, k).
  PlaneDistance field;
  field.A = normal[0] * geometry.Spacing[0];
  field.B.resize(static_cast<size_t>(extent.Dimension(1) * extent.Dimension(2)));
  for (bcc::Index k = extent.Lo[2]; k <= extent.Hi[2]; ++k)
  {
    for (bcc::Index j = extent.Lo[1]; j <= extent.Hi[1]; ++j)
    {
      double x[3];
      geometry.IndexToPosition(0, j, k, x);
      field.B[static_cast<size_t>(
        (j - extent.Lo[1]) + extent.Dimension(1) * (k - extent.Lo[2]))] =
        normal[0] * (x[0] - origin[0]) + normal[1] * (x[1] - origin[1]) +
        normal[2] * (x[2] - origin[2]);
    }
  }
  return field;
}

/** The trim of row (j, k): where its class changes, found by bisection. */
void TrimRow(
  const PlaneDistance& field, const bcc::Extent& extent, bcc::Index j, bcc::Index k, bcc::RowTrim& t)
{
  const bcc::Index row = (j - extent.Lo[1]) + extent.Dimension(1) * (k - extent.Lo[2]);
  t.ClassLo = field.Class(0, extent.Lo[0], row) == 1;
  t.ClassHi = field.Class(0, extent.Hi[0], row) == 1;
  t.Changes = t.ClassLo != t.ClassHi;
  if (!t.Changes)
  {
    t.Lo = extent.Hi[0] + 1;
    t.Hi = extent.Lo[0] - 1;
    return;
  }
  // First sample of the other class: in (lo, hi].
  bcc::Index lo = extent.Lo[0], hi = extent.Hi[0];
  while (hi - lo > 1)
  {
    const bcc::Index mid = lo + (hi - lo) / 2;
    ((field.Class(0, mid, row) == 1) == t.ClassLo ? lo : hi) = mid;
  }
  t.Lo = hi;
  t.Hi = hi - 1;
}

/** Outcome of ResampleOnSlice. */
enum class ResampleResult
{
  Done,
  Aborted,
  Failed
};

/**
 * Replaces the processed array of the output's point data by its
 * reconstruction with `scheme` at `positions` (3 per output point).
 */
ResampleResult ResampleOnSlice(vtkBCCSliceFilter* self, vtkBCCImageData* bccInput,
  vtkDataArray* processed, int scheme, int outOfDomainPolicy, const double normal[3],
  const std::vector<double>& positions, vtkIdType numberOfPoints, vtkPointData* outPD,
  vtkPolyData* output)
{
  // The processed array as the active scalars of a shallow copy.
  vtkSmartPointer<vtkBCCImageData> volume = vtkSmartPointer<vtkBCCImageData>::New();
  volume->ShallowCopy(bccInput);
  volume->GetPointData()->SetScalars(processed);
  vtkSmartPointer<vtkBCCInterpolator> interpolator =
    vtkSmartPointer<vtkBCCInterpolator>::Take(vtkBCCInterpolatorFactory::New(scheme));
  if (!interpolator)
  {
    vtkErrorWithObjectMacro(self, "Cannot create the interpolator of scheme " << scheme << ".");
    return ResampleResult::Failed;
  }
  interpolator->SetOutOfDomainPolicy(outOfDomainPolicy);
  interpolator->SetViewDirection(normal);
  if (!interpolator->Initialize(volume))
  {
    vtkErrorWithObjectMacro(self,
      "The scheme " << vtkBCCInterpolatorFactory::GetSchemeName(scheme)
                    << " cannot reconstruct the array '"
                    << (processed->GetName() ? processed->GetName() : "") << "'.");
    return ResampleResult::Failed;
  }
  vtkNew<vtkDoubleArray> values;
  values->SetName(processed->GetName());
  if (!bcc::AllocateTuples(self, values, numberOfPoints))
  {
    return ResampleResult::Failed;
  }
  double* v = values->GetPointer(0);
  const bool done = bcc::ParallelForWithProgress(
    self, 0, numberOfPoints,
    [&](vtkIdType begin, vtkIdType end) {
      interpolator->EvaluateBatch(end - begin, positions.data() + 3 * begin, v + begin);
    },
    0.6, 1.0, 10);
  if (!done)
  {
    return ResampleResult::Aborted;
  }
  int index = -1;
  if (processed->GetName())
  {
    outPD->GetAbstractArray(processed->GetName(), index);
  }
  const int attribute = index >= 0 ? outPD->IsArrayAnAttribute(index) : -1;
  if (processed->GetName())
  {
    output->GetPointData()->RemoveArray(processed->GetName());
  }
  output->GetPointData()->AddArray(values);
  if (attribute >= 0)
  {
    output->GetPointData()->SetActiveAttribute(processed->GetName(), attribute);
  }
  return ResampleResult::Done;
}
}

//------------------------------------------------------------------------------
vtkBCCSliceFilter::vtkBCCSliceFilter()
  : Scheme(vtkBCCInterpolatorFactory::BARYCENTRIC)
{
  this->Plane = vtkPlane::New();
  this->Plane->SetNormal(0.0, 0.0, 1.0);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

//------------------------------------------------------------------------------
vtkBCCSliceFilter::~vtkBCCSliceFilter()
{
  this->SetPlane(nullptr);
}

//------------------------------------------------------------------------------
vtkMTimeType vtkBCCSliceFilter::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Plane)
  {
    t = std::max(t, this->Plane->GetMTime());
  }
  return t;
}

//------------------------------------------------------------------------------
int vtkBCCSliceFilter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCSliceFilter::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Missing input or output.");
    return 0;
  }
  vtkSmartPointer<vtkBCCImageData> bccInput = bcc::GetBCCInput(this, input,
    "Slice Cartesian data with vtkCutter, or resample it with "
    "vtkBCCResampleFromCartesian first.");
  if (!bccInput)
  {
    return 0;
  }
  if (!this->Plane)
  {
    vtkErrorMacro("No plane: SetPlane() first.");
    return 0;
  }
  double origin[3], normal[3];
  this->Plane->GetOrigin(origin);
  this->Plane->GetNormal(normal);
  const double length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  if (!(length > 0.0) || !std::isfinite(length) || !std::isfinite(origin[0]) ||
    !std::isfinite(origin[1]) || !std::isfinite(origin[2]))
  {
    vtkErrorMacro("The plane needs a finite origin and a non-zero finite normal (normal "
      << normal[0] << " " << normal[1] << " " << normal[2] << ").");
    return 0;
  }
  for (double& n : normal)
  {
    n /= length;
  }
  const bool resample = this->Scheme != vtkBCCInterpolatorFactory::BARYCENTRIC;
  if (resample && !vtkBCCInterpolatorFactory::IsBCCScheme(this->Scheme))
  {
    const char* name = vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme);
    vtkErrorMacro("Scheme " << this->Scheme << " (" << (name ? name : "unknown")
                            << ") is not a BCC reconstruction scheme.");
    return 0;
  }
  vtkDataArray* processed = this->GetInputArrayToProcess(0, bccInput);
  if (resample && !processed)
  {
    vtkErrorMacro("No point array to resample with scheme "
      << vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme)
      << ": set the input array to process (the active scalars by default, and the input "
         "has none).");
    return 0;
  }

  bcc::Geometry geometry;
  bcc::Extent extent;
  bccInput->GetLatticeGeometry(geometry);
  bccInput->GetLatticeExtent(extent);

  // The signed distance per row: n . (x(i, j, k) - o) = A i + B(j, k).
  const PlaneDistance field = MakePlaneDistance(geometry, extent, origin, normal);
  auto trim = [&](bcc::Index j, bcc::Index k, bcc::RowTrim& t) { TrimRow(field, extent, j, k, t); };

  bcc::MarchingTetrahedraPlan plan;
  if (!plan.Build(this, extent, 0.0, field, trim, 0.0, 0.3))
  {
    output->Initialize();
    return 1;
  }
  const vtkIdType numberOfPoints = plan.GetNumberOfPoints();
  const vtkIdType numberOfTriangles = plan.GetNumberOfTriangles();

  bcc::OutputCoordinates coordinates;
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  vtkNew<vtkPointData> outPD;
  bcc::EdgeAttributeInterpolator attributes;
  if (!coordinates.Allocate(
        this, this->OutputPointsPrecision == vtkAlgorithm::DOUBLE_PRECISION, numberOfPoints) ||
    !bcc::AllocateTuples(this, offsets, numberOfTriangles + 1) ||
    !bcc::AllocateTuples(this, connectivity, 3 * numberOfTriangles) ||
    !attributes.Initialize(this, bccInput->GetPointData(), outPD, numberOfPoints, nullptr))
  {
    output->Initialize();
    return 0;
  }
  // Resampled values need the exact (double) positions.
  std::vector<double> positions(resample ? static_cast<size_t>(3 * numberOfPoints) : 0);
  auto point = [&](bcc::Index out, bcc::Index a, bcc::Index b, bcc::Index i, bcc::Index j,
                 bcc::Index k, int d, double t) {
    double x[3];
    bcc::EdgePosition(geometry, i, j, k, d, t, x);
    coordinates.Set(out, x);
    if (resample)
    {
      std::copy(x, x + 3, positions.data() + 3 * out);
    }
    attributes.Interpolate(out, a, b, t);
  };
  if (!plan.Generate(this, field, point, connectivity->GetPointer(0), 0, false, 0.3,
        resample ? 0.6 : 1.0))
  {
    output->Initialize();
    return 1;
  }
  bcc::FillTriangleOffsets(offsets->GetPointer(0), numberOfTriangles);

  bcc::SetTriangleOutput(output, coordinates, offsets, connectivity, outPD);

  if (resample && numberOfPoints > 0)
  {
    const ResampleResult resampled = ResampleOnSlice(this, bccInput, processed, this->Scheme,
      this->OutOfDomainPolicy, normal, positions, numberOfPoints, outPD, output);
    if (resampled != ResampleResult::Done)
    {
      output->Initialize();
      return resampled == ResampleResult::Aborted ? 1 : 0;
    }
  }

  vtkNew<vtkFieldData> fieldData;
  if (bccInput->GetFieldData())
  {
    fieldData->ShallowCopy(bccInput->GetFieldData());
  }
  fieldData->RemoveArray(vtkBCCImageData::GetLatticeArrayName());
  output->SetFieldData(fieldData);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCSliceFilter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Plane: " << this->Plane << "\n";
  os << indent << "Scheme: " << this->Scheme << "\n";
  os << indent << "OutOfDomainPolicy: " << this->OutOfDomainPolicy << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
}

//------------------------------------------------------------------------------
vtkTypeBool vtkBCCSliceFilter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  return bcc::ReportingOutOfMemory(
    this, outInfo, [&] { return this->Superclass::ProcessRequest(request, inInfo, outInfo); });
}
