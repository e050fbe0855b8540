#include "vtkBCCCosineBSplineInterpolator.h"

#include "bccReconstructionCosine.h"
#include "bccSampleGrid.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(vtkBCCCosineBSplineInterpolator);

//------------------------------------------------------------------------------
vtkBCCCosineBSplineInterpolator::vtkBCCCosineBSplineInterpolator()
  : Lambda(1.0)
{
}

//------------------------------------------------------------------------------
vtkBCCCosineBSplineInterpolator::~vtkBCCCosineBSplineInterpolator() = default;

//------------------------------------------------------------------------------
double vtkBCCCosineBSplineInterpolator::GetSupportRadius()
{
  const bcc::Geometry geometry =
    this->IsInitialized() ? this->GetSamples().Lattice : bcc::Geometry();
  return bcc::CosineBSplineSupportRadius(geometry);
}

//------------------------------------------------------------------------------
void vtkBCCCosineBSplineInterpolator::EvaluateRange(
  vtkIdType n, const double* xyz, double* values, double* gradients) const
{
  const double lambda = this->Lambda;
  this->DispatchSamples([&](const auto& grid) {
    for (vtkIdType p = 0; p < n; ++p)
    {
      values[p] =
        bcc::CosineBSpline(grid, lambda, xyz + 3 * p, gradients ? gradients + 3 * p : nullptr);
    }
  });
}

//------------------------------------------------------------------------------
void vtkBCCCosineBSplineInterpolator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Lambda: " << this->Lambda << "\n";
}
