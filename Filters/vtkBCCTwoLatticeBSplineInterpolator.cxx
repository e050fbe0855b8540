#include "vtkBCCTwoLatticeBSplineInterpolator.h"

#include "bccReconstructionTwoLattice.h"
#include "bccSampleGrid.h"
#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"
#include "vtkBCCFilterUtilities.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
// Relative residual and iteration bound of the regularised solve (the
// condition number is at most about 4 / lambda: Filters/README.md lists the
// iterations measured).
constexpr double SolverTolerance = 1e-10;
constexpr int SolverMaximumIterations = 20000;
// Coefficient sites stored around the volume: the 4 x 4 x 4 taps of either
// sub-lattice of a point within the sample bounds reach 2 indices along x
// and y and 4 planes along z beyond them; one more each for safety.
constexpr bcc::Index CoefficientPadding[3] = { 3, 3, 5 };
}

struct vtkBCCTwoLatticeBSplineInterpolator::Internals
{
  bcc::TwoLatticeBSpline Spline;
  std::vector<double> Coefficients; // on the padded box
  bcc::SampleGrid CoefficientGrid;
  double SampleBounds[6] = { 0, 0, 0, 0, 0, 0 };
  bool Valid = false;
};

vtkStandardNewMacro(vtkBCCTwoLatticeBSplineInterpolator);

//------------------------------------------------------------------------------
vtkBCCTwoLatticeBSplineInterpolator::vtkBCCTwoLatticeBSplineInterpolator()
  : Regularization(0.03)
  , SolverIterations(0)
  , SolverRelativeResidual(0.0)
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
  internal.Valid = false;
  internal.Coefficients.clear();
  this->SolverIterations = 0;
  this->SolverRelativeResidual = 0.0;
  const bcc::SampleGrid& grid = this->GetSamples();
  const bcc::Extent& box = grid.Box;
  if (box.Dimension(0) < 2 || box.Dimension(1) < 2 || box.Dimension(2) < 2)
  {
    vtkErrorMacro("The two-lattice cubic B-spline needs at least 2 samples along each axis, the "
                  "volume has "
      << box.Dimension(0) << " x " << box.Dimension(1) << " x " << box.Dimension(2) << ".");
    return false;
  }
  // The solve runs on the volume extended by extrapolated samples
  // (bcc::ExtrapolateSamples), which moves its mirror boundary out of it.
  std::vector<double> samples;
  bcc::Extent solved;
  bcc::ExtrapolateSamples(box, grid.Data, bcc::TwoLatticeExtrapolationLayers, samples, solved);
  std::vector<double> coefficients(samples.size());
  // Progress: 0.05 after the extrapolation, the solve to 0.9 (one step per
  // parallel pass), the coefficient extension to 1.
  this->ReportProgress(0.05);
  long long passes = 0;
  const bcc::PrefilterResult result = bcc::SolveTwoLatticeInterpolation(solved,
    samples.data(),
    coefficients.data(),
    this->Regularization,
    SolverTolerance,
    SolverMaximumIterations,
    [this, &passes](bcc::Index begin, bcc::Index end, const auto& body)
    {
      this->ReportIterativeProgress(++passes, 0.05, 0.9, 400.0);
      vtkBCCSMPTools::For(static_cast<vtkIdType>(begin),
        static_cast<vtkIdType>(end),
        [&](vtkIdType b, vtkIdType e)
        { body(static_cast<bcc::Index>(b), static_cast<bcc::Index>(e)); });
    });
  this->SolverIterations = result.Iterations;
  this->SolverRelativeResidual = result.RelativeResidual;
  if (!result.Converged)
  {
    bool finite = true;
    for (size_t id = 0; id < samples.size() && finite; ++id)
    {
      finite = std::isfinite(samples[id]);
    }
    if (finite)
    {
      vtkErrorMacro("The two-lattice interpolation solve did not converge: relative residual "
        << result.RelativeResidual << " after " << result.Iterations
        << " iterations (regularization " << this->Regularization << ").");
      return false;
    }
    // A non-finite sample: every coefficient depends on it (class doc).
    std::fill(coefficients.begin(), coefficients.end(), std::numeric_limits<double>::quiet_NaN());
  }
  this->ReportProgress(0.9);
  bcc::Extent padded = solved;
  for (int a = 0; a < 3; ++a)
  {
    padded.Lo[a] -= CoefficientPadding[a];
    padded.Hi[a] += CoefficientPadding[a];
  }
  internal.Coefficients.resize(static_cast<size_t>(padded.NumberOfSamples()));
  for (bcc::Index id = 0; id < padded.NumberOfSamples(); ++id)
  {
    const auto ijk = padded.PointIndex(id);
    internal.Coefficients[static_cast<size_t>(id)] = bcc::TwoLatticeExtendedCoefficient(
      solved, coefficients.data(), result, bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]));
  }
  internal.CoefficientGrid = grid;
  internal.CoefficientGrid.Data = internal.Coefficients.data();
  internal.CoefficientGrid.Box = padded;
  internal.CoefficientGrid.Policy = bcc::OutOfDomain::Clamp;
  box.Bounds(grid.Lattice, internal.SampleBounds);
  internal.Spline.Prepare(&internal.CoefficientGrid);
  internal.Valid = true;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCTwoLatticeBSplineInterpolator::GetCoefficients(
  const int extent[6], vtkFloatArray* coefficients)
{
  if (!coefficients)
  {
    vtkErrorMacro("GetCoefficients needs an output array.");
    return false;
  }
  if (!this->IsInitialized() || !this->Internal->Valid)
  {
    vtkErrorMacro("GetCoefficients needs a successful Initialize().");
    return false;
  }
  bcc::Extent box;
  for (int a = 0; a < 3; ++a)
  {
    box.Lo[a] = extent[2 * a];
    box.Hi[a] = extent[2 * a + 1];
  }
  coefficients->SetNumberOfComponents(1);
  coefficients->SetNumberOfTuples(static_cast<vtkIdType>(box.NumberOfSamples()));
  const bcc::SampleGrid& grid = this->Internal->CoefficientGrid;
  float* out = coefficients->GetPointer(0);
  vtkBCCSMPTools::For(0, static_cast<vtkIdType>(box.NumberOfSamples()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType id = begin; id < end; ++id)
      {
        const auto ijk = box.PointIndex(static_cast<bcc::Index>(id));
        out[id] = static_cast<float>(grid.At(ijk[0], ijk[1], ijk[2]));
      }
    });
  coefficients->Modified();
  return true;
}

//------------------------------------------------------------------------------
double vtkBCCTwoLatticeBSplineInterpolator::GetSupportRadius()
{
  return std::numeric_limits<double>::infinity();
}

//------------------------------------------------------------------------------
void vtkBCCTwoLatticeBSplineInterpolator::EvaluateRange(
  vtkIdType n, const double* xyz, double* values, double* gradients) const
{
  const Internals& internal = *this->Internal;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!internal.Valid)
  {
    // The last regularization change failed (Prepare() reported why).
    std::fill(values, values + n, nan);
    if (gradients)
    {
      std::fill(gradients, gradients + 3 * n, nan);
    }
    return;
  }
  const bcc::SampleGrid& grid = this->GetSamples();
  const double scale[3] = { 2.0 / grid.Lattice.Spacing[0], 2.0 / grid.Lattice.Spacing[1],
    1.0 / grid.Lattice.Spacing[2] };
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[3] = { xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2] };
    bool clamped[3] = { false, false, false };
    if (bcc::ApplyOutOfDomainPolicy(x, internal.SampleBounds, grid, clamped, values[p],
          gradients ? gradients + 3 * p : nullptr))
    {
      continue;
    }
    double L[3];
    grid.Lattice.PositionToLattice(x, L);
    if (gradients)
    {
      double* g = gradients + 3 * p;
      values[p] = internal.Spline.Evaluate(L, g);
      for (int a = 0; a < 3; ++a)
      {
        g[a] = clamped[a] ? 0.0 : g[a] * scale[a];
      }
    }
    else
    {
      values[p] = internal.Spline.Evaluate(L, nullptr);
    }
  }
}

//------------------------------------------------------------------------------
void vtkBCCTwoLatticeBSplineInterpolator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Regularization: " << this->Regularization << "\n";
  os << indent << "SolverIterations: " << this->SolverIterations << "\n";
  os << indent << "SolverRelativeResidual: " << this->SolverRelativeResidual << "\n";
}
