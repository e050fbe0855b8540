#include "vtkBCCInterpolator.h"

#include "bccSampleGrid.h"
#include "vtkBCCAllocation.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkBCCSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

struct vtkBCCInterpolator::Internals
{
  std::vector<double> Values;         // the samples as doubles, when needed
  vtkSmartPointer<vtkDataArray> Array; // one-component samples in their own type
  int Type = VTK_DOUBLE;
  const void* Data = nullptr;
  bcc::SampleGrid Grid;
};

namespace
{
/** Types DispatchSamples() reads in place. */
bool IsDispatchedType(int type)
{
  switch (type)
  {
    case VTK_UNSIGNED_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_FLOAT:
    case VTK_DOUBLE:
      return true;
    default:
      return false;
  }
}
}

//------------------------------------------------------------------------------
vtkBCCInterpolator::vtkBCCInterpolator()
  : OutOfDomainPolicy(OUT_OF_DOMAIN_CLAMP)
  , OutOfDomainValue(0.0)
  , Component(0)
  , Internal(new Internals)
  , Initialized(false)
{
  this->ViewDirection[0] = 0.0;
  this->ViewDirection[1] = 0.0;
  this->ViewDirection[2] = 1.0;
}

//------------------------------------------------------------------------------
vtkBCCInterpolator::~vtkBCCInterpolator() = default;

//------------------------------------------------------------------------------
void vtkBCCInterpolator::SetViewDirection(double x, double y, double z)
{
  if (!(std::isfinite(x) && std::isfinite(y) && std::isfinite(z)) || (x == 0 && y == 0 && z == 0))
  {
    vtkErrorMacro("The view direction must be a finite, non-zero vector.");
    return;
  }
  if (x == this->ViewDirection[0] && y == this->ViewDirection[1] && z == this->ViewDirection[2])
  {
    return;
  }
  this->ViewDirection[0] = x;
  this->ViewDirection[1] = y;
  this->ViewDirection[2] = z;
  this->ViewDirectionChanged();
  this->Modified();
}

//------------------------------------------------------------------------------
const char* vtkBCCInterpolator::GetSchemeName()
{
  return vtkBCCInterpolatorFactory::GetSchemeName(vtkBCCInterpolatorFactory::GetScheme(this));
}

//------------------------------------------------------------------------------
const bcc::SampleGrid& vtkBCCInterpolator::GetSamples() const
{
  return this->Internal->Grid;
}

//------------------------------------------------------------------------------
void vtkBCCInterpolator::ReportProgress(double progress)
{
  double value = std::min(1.0, std::max(0.0, progress));
  this->InvokeEvent(vtkCommand::ProgressEvent, &value);
}

//------------------------------------------------------------------------------
void vtkBCCInterpolator::ReportIterativeProgress(
  long long steps, double from, double to, double halfway)
{
  if (steps % 8 == 0)
  {
    const double done = static_cast<double>(steps);
    this->ReportProgress(from + (to - from) * done / (done + halfway));
  }
}

//------------------------------------------------------------------------------
int vtkBCCInterpolator::GetSampleType() const
{
  return this->Internal->Type;
}

//------------------------------------------------------------------------------
const void* vtkBCCInterpolator::GetSampleData() const
{
  return this->Internal->Data;
}

//------------------------------------------------------------------------------
void vtkBCCInterpolator::SetOutOfDomainPolicy(int policy)
{
  policy = std::min(std::max(policy, static_cast<int>(OUT_OF_DOMAIN_CLAMP)),
    static_cast<int>(OUT_OF_DOMAIN_NAN));
  if (policy != this->OutOfDomainPolicy)
  {
    this->OutOfDomainPolicy = policy;
    this->Internal->Grid.Policy = static_cast<bcc::OutOfDomain>(policy);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkBCCInterpolator::SetOutOfDomainValue(double value)
{
  if (value != this->OutOfDomainValue)
  {
    this->OutOfDomainValue = value;
    this->Internal->Grid.Constant = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
double vtkBCCInterpolator::EstimateInitializeBytes(vtkDataObject* volume)
{
  auto* image = vtkImageData::SafeDownCast(volume);
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  if (!scalars)
  {
    return 0.0;
  }
  const double n = static_cast<double>(image->GetNumberOfPoints());
  // The copy Initialize() makes (the same cases, in the same order).
  double copy = 8.0; // doubles
  if (IsDispatchedType(scalars->GetDataType()))
  {
    if (scalars->GetNumberOfComponents() == 1 && scalars->HasStandardMemoryLayout())
    {
      copy = this->GetNeedsDoubleSamples() && scalars->GetDataType() != VTK_DOUBLE ? 8.0 : 0.0;
    }
    else if (!this->GetNeedsDoubleSamples())
    {
      copy = scalars->GetDataTypeSize();
    }
  }
  return n * (copy + this->GetSetUpBytesPerSample());
}

//------------------------------------------------------------------------------
bool vtkBCCInterpolator::Initialize(vtkDataObject* volume)
{
  this->Initialized = false;
  auto* image = vtkImageData::SafeDownCast(volume);
  if (!image)
  {
    vtkErrorMacro("Initialize needs a vtkImageData, got "
      << (volume ? volume->GetClassName() : "nullptr") << ".");
    return false;
  }
  const bool isBCC = vtkBCCImageData::HasLatticeDescription(image);
  if (isBCC != this->GetRequiresBCC())
  {
    vtkErrorMacro(<< this->GetSchemeName() << " reconstructs "
                  << (this->GetRequiresBCC() ? "BCC" : "Cartesian") << " volumes; the input is "
                  << (isBCC ? "BCC" : "Cartesian") << ".");
    return false;
  }
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  if (direction && !direction->IsIdentity())
  {
    vtkErrorMacro("Volumes with a non-identity direction matrix are not supported.");
    return false;
  }
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  if (!scalars)
  {
    vtkErrorMacro("The volume has no active point scalars.");
    return false;
  }
  if (this->Component >= scalars->GetNumberOfComponents())
  {
    vtkErrorMacro("Component " << this->Component << " does not exist: the scalars have "
                               << scalars->GetNumberOfComponents() << ".");
    return false;
  }
  const vtkIdType n = image->GetNumberOfPoints();
  if (n == 0 || scalars->GetNumberOfTuples() != n)
  {
    vtkErrorMacro("The volume has " << n << " points but " << scalars->GetNumberOfTuples()
                                    << " scalar tuples.");
    return false;
  }

  // Up front: the copy of the samples and the set-up's coefficients.
  const char* scheme = this->GetSchemeName() ? this->GetSchemeName() : this->GetClassName();
  if (!bcc::CheckMemoryBudget(this, this->EstimateInitializeBytes(image),
        std::string("The ") + scheme + " set-up (samples and coefficients)",
        this->GetSetUpBytesPerSample() > 0.0
          ? "use a scheme without a prefilter (e.g. barycentric) or a smaller volume"
          : "use a smaller volume",
        static_cast<double>(n)))
  {
    return false;
  }

  this->ReportProgress(0.0);
  Internals& internal = *this->Internal;
  internal.Values.clear();
  internal.Values.shrink_to_fit();
  internal.Array = nullptr;
  internal.Data = nullptr;
  const int component = this->Component;
  const bool inPlace = IsDispatchedType(scalars->GetDataType());
  try
  {
    if (inPlace && scalars->GetNumberOfComponents() == 1 && scalars->HasStandardMemoryLayout())
    {
      internal.Array = scalars;
    }
    else if (inPlace && !this->GetNeedsDoubleSamples())
    {
      // Component `component` alone, in its own type.
      internal.Array =
        vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(scalars->GetDataType()));
      internal.Array->SetNumberOfComponents(1);
      internal.Array->SetNumberOfTuples(n);
      internal.Array->CopyComponent(0, scalars, component);
    }
    if (!internal.Array || this->GetNeedsDoubleSamples())
    {
      if (internal.Array && internal.Array->GetDataType() == VTK_DOUBLE)
      {
        // Double samples in place: no copy.
      }
      else
      {
        internal.Values.resize(static_cast<size_t>(n));
        vtkBCCSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
          for (vtkIdType id = begin; id < end; ++id)
          {
            internal.Values[static_cast<size_t>(id)] = scalars->GetComponent(id, component);
          }
        });
      }
    }
  }
  catch (const std::bad_alloc&)
  {
    internal.Values.clear();
    internal.Values.shrink_to_fit();
    internal.Array = nullptr;
    vtkErrorMacro("Cannot allocate memory for the " << n << " samples of the volume.");
    return false;
  }
  catch (const std::length_error&)
  {
    vtkErrorMacro("The volume's " << n << " samples are too many to hold.");
    return false;
  }
  if (internal.Array && (internal.Values.empty() || internal.Array->GetDataType() == VTK_DOUBLE))
  {
    internal.Type = internal.Array->GetDataType();
    internal.Data = internal.Array->GetVoidPointer(0);
  }
  else
  {
    internal.Array = nullptr;
    internal.Type = VTK_DOUBLE;
    internal.Data = internal.Values.data();
  }
  bcc::SampleGrid& grid = internal.Grid;
  grid.Data = internal.Type == VTK_DOUBLE ? static_cast<const double*>(internal.Data) : nullptr;
  grid.Box = bcc::Extent::FromInts(image->GetExtent());
  grid.IsBCC = isBCC;
  for (int a = 0; a < 3; ++a)
  {
    grid.Lattice.Origin[a] = image->GetOrigin()[a];
    grid.Lattice.Spacing[a] = image->GetSpacing()[a];
    if (!(grid.Lattice.Spacing[a] > 0.0) || !std::isfinite(grid.Lattice.Spacing[a]))
    {
      vtkErrorMacro("The spacing must be positive and finite along every axis.");
      return false;
    }
  }
  try
  {
    this->Initialized = this->Prepare();
    if (this->Initialized)
    {
      this->ReportProgress(1.0);
    }
  }
  catch (const std::bad_alloc&)
  {
    this->Initialized = false;
    vtkErrorMacro("Cannot allocate memory for the " << this->GetSchemeName()
                                                    << " reconstruction of " << n << " samples.");
  }
  catch (const std::length_error&)
  {
    this->Initialized = false;
    vtkErrorMacro("The " << this->GetSchemeName() << " reconstruction of " << n
                         << " samples needs more memory than can be addressed.");
  }
  return this->Initialized;
}

//------------------------------------------------------------------------------
double vtkBCCInterpolator::Evaluate(const double x[3])
{
  double value = std::numeric_limits<double>::quiet_NaN();
  if (this->Initialized)
  {
    this->EvaluateRange(1, x, &value, nullptr);
  }
  return value;
}

//------------------------------------------------------------------------------
bool vtkBCCInterpolator::EvaluateWithGradient(const double x[3], double& value, double gradient[3])
{
  if (!this->Initialized)
  {
    value = std::numeric_limits<double>::quiet_NaN();
    gradient[0] = gradient[1] = gradient[2] = value;
    return false;
  }
  this->EvaluateRange(1, x, &value, gradient);
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCInterpolator::EvaluateBatch(
  vtkIdType n, const double* xyz, double* values, double* gradients)
{
  if (!this->Initialized)
  {
    std::fill(values, values + n, std::numeric_limits<double>::quiet_NaN());
    if (gradients)
    {
      std::fill(gradients, gradients + 3 * n, std::numeric_limits<double>::quiet_NaN());
    }
    return;
  }
  const vtkBCCInterpolator* self = this;
  vtkBCCSMPTools::For(0, n, 1024, [&](vtkIdType begin, vtkIdType end) {
    self->EvaluateRange(end - begin, xyz + 3 * begin, values + begin,
      gradients ? gradients + 3 * begin : nullptr);
  });
}

//------------------------------------------------------------------------------
void vtkBCCInterpolator::EvaluatePoints(
  vtkPoints* points, vtkDoubleArray* values, vtkDoubleArray* gradients)
{
  if (!points || !values)
  {
    vtkErrorMacro("EvaluatePoints needs points and a values array.");
    return;
  }
  const vtkIdType n = points->GetNumberOfPoints();
  std::vector<double> xyz(static_cast<size_t>(3 * n));
  for (vtkIdType id = 0; id < n; ++id)
  {
    points->GetPoint(id, xyz.data() + 3 * id);
  }
  values->SetNumberOfComponents(1);
  values->SetNumberOfTuples(n);
  if (gradients)
  {
    gradients->SetNumberOfComponents(3);
    gradients->SetNumberOfTuples(n);
  }
  this->EvaluateBatch(
    n, xyz.data(), values->GetPointer(0), gradients ? gradients->GetPointer(0) : nullptr);
}

//------------------------------------------------------------------------------
void vtkBCCInterpolator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Scheme: " << this->GetSchemeName() << "\n";
  os << indent << "OutOfDomainPolicy: " << this->OutOfDomainPolicy << "\n";
  os << indent << "OutOfDomainValue: " << this->OutOfDomainValue << "\n";
  os << indent << "Component: " << this->Component << "\n";
  os << indent << "ViewDirection: (" << this->ViewDirection[0] << ", " << this->ViewDirection[1]
     << ", " << this->ViewDirection[2] << ")\n";
  os << indent << "Initialized: " << (this->Initialized ? "yes" : "no") << "\n";
}
