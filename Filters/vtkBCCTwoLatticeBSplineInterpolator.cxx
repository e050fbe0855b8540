#include "vtkBCCTwoLatticeBSplineInterpolator.h"

#include "bccReconstructionTwoLattice.h"
#include "bccSampleGrid.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
// Coefficient sites stored around the solved box: the 4 x 4 x 4 taps of
// either sub-lattice of a point within the sample bounds reach 2 indices
// along x and y and 4 planes along z beyond them; one more each for safety.
constexpr bcc::Index CoefficientPadding[3] = { 3, 3, 5 };
}

struct vtkBCCTwoLatticeBSplineInterpolator::Internals
{
  bcc::TwoLatticeBSplineOf<float> Spline;
  // The coefficients less those of the linear trend (half the trend on both
  // sub-lattices, which reconstruct the trend exactly: it is added in double).
  std::vector<float> Coefficients; // on the padded box
  bcc::SampleGridOf<float> CoefficientGrid;
  bcc::PrefilterResult Trend;
};

vtkStandardNewMacro(vtkBCCTwoLatticeBSplineInterpolator);

//------------------------------------------------------------------------------
vtkBCCTwoLatticeBSplineInterpolator::vtkBCCTwoLatticeBSplineInterpolator()
  : Regularization(0.03)
  , Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkBCCTwoLatticeBSplineInterpolator::~vtkBCCTwoLatticeBSplineInterpolator() = default;

//------------------------------------------------------------------------------
void vtkBCCTwoLatticeBSplineInterpolator::SetRegularization(double lambda)
{
  if (!(lambda > 0.0) || !std::isfinite(lambda))
  {
    vtkErrorMacro("The regularization must be a positive finite number (the plain interpolation "
                  "problem is singular), got "
      << lambda << ".");
    return;
  }
  if (lambda == this->Regularization)
  {
    return;
  }
  this->Regularization = lambda;
  if (this->IsInitialized())
  {
    this->Prepare();
  }
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkBCCTwoLatticeBSplineInterpolator::Prepare()
{
  Internals& internal = *this->Internal;
  internal.Coefficients.clear();
  internal.Coefficients.shrink_to_fit();
  if (!this->BeginPrepare("two-lattice cubic B-spline"))
  {
    return false;
  }
  // The solve runs in float, in place, on the samples less their trend
  // (bcc::ExtrapolateSamples with bcc::TwoLatticeExtrapolationLayers, none:
  // the quintic box spline's boundary extension), at the start of the padded
  // coefficient store, which StoreMirroredCoefficients then extends in place.
  // Progress: 0.05 after the copy, the solve to 0.8 (one step per parallel
  // pass), the coefficient extension to 1.
  bcc::Extent grown = this->GetSamples().Box;
  for (int a = 0; a < 3; ++a)
  {
    const bcc::Index layers = (a == 2 ? 2 : 1) * bcc::TwoLatticeExtrapolationLayers;
    grown.Lo[a] -= layers;
    grown.Hi[a] += layers;
  }
  std::vector<float>& solution = internal.Coefficients;
  solution.reserve(static_cast<size_t>(PaddedBox(grown, CoefficientPadding).NumberOfSamples()));
  bcc::Extent solved;
  bcc::PrefilterResult result, trend;
  const bool finite = this->HasFiniteSamples();
  this->DispatchSamples(
    [&](const auto& grid)
    {
      // The samples' trend comes out in double before the float extension.
      trend.Converged = finite && bcc::FitLinearTrend(grid.Box, grid.Data, trend.Trend);
      bcc::ExtrapolateSamples(grid.Box, grid.Data, bcc::TwoLatticeExtrapolationLayers, solution,
        solved, trend.Converged ? &trend : nullptr);
    });
  this->ReportProgress(0.05);
  if (trend.Converged)
  {
    result = bcc::SolveTwoLatticeInterpolation(solved, solution.data(), solution.data(),
      this->Regularization, this->MakeParallelFor(0.05, 0.8, 4.0));
    for (int q = 0; q < 4; ++q)
    {
      result.Trend[q] += trend.Trend[q];
    }
  }
  if (finite && !result.Converged)
  {
    vtkErrorMacro("The linear trend of the samples could not be fitted.");
    return false;
  }
  if (!finite)
  {
    // A non-finite sample: every coefficient depends on it (class doc).
    std::fill(solution.begin(), solution.end(), std::numeric_limits<float>::quiet_NaN());
  }
  this->ReportProgress(0.8);
  internal.Trend = result;
  this->StoreMirroredCoefficients(solved, CoefficientPadding, solution, internal.CoefficientGrid);
  internal.Spline.Prepare(&internal.CoefficientGrid);
  this->EndPrepare();
  return true;
}

//------------------------------------------------------------------------------
double vtkBCCTwoLatticeBSplineInterpolator::EvaluateLattice(const double L[3], double* gradient) const
{
  const Internals& internal = *this->Internal;
  const double value = internal.Spline.Evaluate(L, gradient) + internal.Trend.TrendAt(L);
  if (gradient)
  {
    for (int a = 0; a < 3; ++a)
    {
      gradient[a] += internal.Trend.Trend[a];
    }
  }
  return value;
}

//------------------------------------------------------------------------------
double vtkBCCTwoLatticeBSplineInterpolator::CoefficientAt(const bcc::Lattice3& L) const
{
  const Internals& internal = *this->Internal;
  return internal.CoefficientGrid.AtSite(L) + 0.5 * internal.Trend.TrendAt(L);
}

//------------------------------------------------------------------------------
void vtkBCCTwoLatticeBSplineInterpolator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Regularization: " << this->Regularization << "\n";
}
