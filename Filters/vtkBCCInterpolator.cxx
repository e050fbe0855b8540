#include "vtkBCCInterpolator.h"

#include "bccSampleGrid.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkBCCSMPTools.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <stdexcept>
#include <vector>

struct vtkBCCInterpolator::Internals
{
  std::vector<double> Values;
  bcc::SampleGrid Grid;
};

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

  Internals& internal = *this->Internal;
  try
  {
    internal.Values.resize(static_cast<size_t>(n));
  }
  catch (const std::bad_alloc&)
  {
    internal.Values.clear();
    internal.Values.shrink_to_fit();
    vtkErrorMacro("Cannot allocate memory for the " << n << " samples of the volume.");
    return false;
  }
  catch (const std::length_error&)
  {
    vtkErrorMacro("The volume's " << n << " samples are too many to hold.");
    return false;
  }
  const int component = this->Component;
  vtkBCCSMPTools::For(0, n, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType id = begin; id < end; ++id)
    {
      internal.Values[static_cast<size_t>(id)] = scalars->GetComponent(id, component);
    }
  });
  bcc::SampleGrid& grid = internal.Grid;
  grid.Data = internal.Values.data();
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
