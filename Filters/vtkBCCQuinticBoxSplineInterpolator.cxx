#include "vtkBCCQuinticBoxSplineInterpolator.h"

#include "bccBoxSplinePrefilter.h"
#include "bccProjectionPrefilter.h"
#include "bccReconstructionBoxSpline.h"
#include "bccSampleGrid.h"
#include "vtkFloatArray.h"
#include "vtkObjectFactory.h"
#include "vtkBCCFilterUtilities.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <vector>

namespace
{
// Relative residual and iteration bound of the interpolation solve (about
// 20 iterations suffice: bccBoxSplinePrefilter.h).
constexpr double InterpolationTolerance = 1e-12;
constexpr int InterpolationMaximumIterations = 200;
// Sites of mirror-extended coefficients stored around the volume: the
// kernel of a point within the sample bounds reaches 2 indices along x and
// y and 3 planes along z beyond them; one more each for safety.
constexpr bcc::Index CoefficientPadding[3] = { 3, 3, 4 };
}

struct vtkBCCQuinticBoxSplineInterpolator::Internals
{
  bcc::QuinticBoxSpline Spline;
  // INTERPOLATING and the projections: the coefficients on the padded box, as a sample grid.
  std::vector<double> Coefficients;
  bcc::SampleGrid CoefficientGrid;
  double SampleBounds[6] = { 0, 0, 0, 0, 0, 0 };
  bool Valid = false;
};

vtkStandardNewMacro(vtkBCCQuinticBoxSplineInterpolator);

//------------------------------------------------------------------------------
vtkBCCQuinticBoxSplineInterpolator::vtkBCCQuinticBoxSplineInterpolator()
  : Prefilter(INTERPOLATING)
  , Internal(new Internals)
{
}

//------------------------------------------------------------------------------
vtkBCCQuinticBoxSplineInterpolator::~vtkBCCQuinticBoxSplineInterpolator() = default;

//------------------------------------------------------------------------------
void vtkBCCQuinticBoxSplineInterpolator::SetPrefilter(int prefilter)
{
  if (prefilter < NONE || prefilter > ORTHOGONAL_PROJECTION_FIR)
  {
    vtkErrorMacro("Unknown prefilter "
      << prefilter
      << ": use NONE (0), QUASI_INTERPOLATION (1), INTERPOLATING (2), ORTHOGONAL_PROJECTION (3) "
         "or ORTHOGONAL_PROJECTION_FIR (4).");
    return;
  }
  if (prefilter == this->Prefilter)
  {
    return;
  }
  this->Prefilter = prefilter;
  if (this->IsInitialized())
  {
    this->Prepare();
  }
  this->Modified();
}

//------------------------------------------------------------------------------
const char* vtkBCCQuinticBoxSplineInterpolator::GetPrefilterAsString()
{
  switch (this->Prefilter)
  {
    case NONE:
      return "None";
    case QUASI_INTERPOLATION:
      return "QuasiInterpolation";
    case ORTHOGONAL_PROJECTION:
      return "OrthogonalProjection";
    case ORTHOGONAL_PROJECTION_FIR:
      return "OrthogonalProjectionFIR";
    default:
      return "Interpolating";
  }
}

//------------------------------------------------------------------------------
bool vtkBCCQuinticBoxSplineInterpolator::Prepare()
{
  Internals& internal = *this->Internal;
  internal.Valid = false;
  internal.Coefficients.clear();
  const bcc::SampleGrid& grid = this->GetSamples();
  if (this->Prefilter == NONE || this->Prefilter == QUASI_INTERPOLATION)
  {
    internal.Spline.Prepare(&grid, this->Prefilter == QUASI_INTERPOLATION);
    internal.Valid = true;
    return true;
  }
  const bcc::Extent& box = grid.Box;
  if (box.Dimension(0) < 2 || box.Dimension(1) < 2 || box.Dimension(2) < 2)
  {
    vtkErrorMacro("The " << this->GetPrefilterAsString()
                         << " prefilter needs at least 2 samples along each axis, the volume has "
                         << box.Dimension(0) << " x " << box.Dimension(1) << " x "
                         << box.Dimension(2) << ".");
    return false;
  }
  // Progress: 0.05 after the checks, the solve or projection to 0.85 (one
  // step per parallel pass), the coefficient extension to 1.
  long long passes = 0;
  const auto parallelFor = [this, &passes](bcc::Index begin, bcc::Index end, const auto& body)
  {
    this->ReportIterativeProgress(++passes, 0.05, 0.85, 200.0);
    vtkBCCSMPTools::For(static_cast<vtkIdType>(begin),
      static_cast<vtkIdType>(end),
      [&](vtkIdType b, vtkIdType e) { body(static_cast<bcc::Index>(b), static_cast<bcc::Index>(e)); });
  };
  std::vector<double> coefficients(static_cast<size_t>(box.NumberOfSamples()));
  bool finite = true;
  for (size_t id = 0; id < coefficients.size() && finite; ++id)
  {
    finite = std::isfinite(grid.Data[id]);
  }
  this->ReportProgress(0.05);
  bcc::PrefilterResult result;
  if (!finite)
  {
    // A non-finite sample: every coefficient depends on it (class doc).
    std::fill(coefficients.begin(), coefficients.end(), std::numeric_limits<double>::quiet_NaN());
  }
  else if (this->Prefilter == ORTHOGONAL_PROJECTION)
  {
    try
    {
      result = bcc::ProjectBoxSpline(box, grid.Data, coefficients.data(), parallelFor);
    }
    catch (const std::bad_alloc&)
    {
      vtkErrorMacro("Not enough memory for the orthogonal projection's FFT grids (about 128 "
                    "bytes per sample, "
        << box.NumberOfSamples() << " samples); ORTHOGONAL_PROJECTION_FIR needs none.");
      return false;
    }
    if (!result.Converged)
    {
      vtkErrorMacro("The orthogonal projection could not fit the linear trend of the samples.");
      return false;
    }
  }
  else
  {
    result = bcc::SolveBoxSplineInterpolation(box,
      grid.Data,
      coefficients.data(),
      InterpolationTolerance,
      InterpolationMaximumIterations,
      parallelFor);
    if (!result.Converged)
    {
      vtkErrorMacro("The interpolation prefilter did not converge: relative residual "
        << result.RelativeResidual << " after " << result.Iterations << " iterations.");
      return false;
    }
    if (this->Prefilter == ORTHOGONAL_PROJECTION_FIR)
    {
      bcc::ApplyBoxSplineProjectionFIR(box, coefficients.data(), parallelFor);
    }
  }
  this->ReportProgress(0.85);
  // The trend plus the mirror extension on the padded box (bccBoxSplinePrefilter.h).
  bcc::Extent padded = box;
  for (int a = 0; a < 3; ++a)
  {
    padded.Lo[a] -= CoefficientPadding[a];
    padded.Hi[a] += CoefficientPadding[a];
  }
  internal.Coefficients.resize(static_cast<size_t>(padded.NumberOfSamples()));
  for (bcc::Index id = 0; id < padded.NumberOfSamples(); ++id)
  {
    const auto ijk = padded.PointIndex(id);
    internal.Coefficients[static_cast<size_t>(id)] = bcc::ExtendedCoefficient(
      box, coefficients.data(), result, bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]));
  }
  internal.CoefficientGrid = grid;
  internal.CoefficientGrid.Data = internal.Coefficients.data();
  internal.CoefficientGrid.Box = padded;
  internal.CoefficientGrid.Policy = bcc::OutOfDomain::Clamp;
  box.Bounds(grid.Lattice, internal.SampleBounds);
  internal.Spline.Prepare(&internal.CoefficientGrid, false);
  internal.Valid = true;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCQuinticBoxSplineInterpolator::GetCoefficients(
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
  const bcc::QuinticBoxSpline& spline = this->Internal->Spline;
  float* out = coefficients->GetPointer(0);
  vtkBCCSMPTools::For(0, static_cast<vtkIdType>(box.NumberOfSamples()),
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType id = begin; id < end; ++id)
      {
        const auto ijk = box.PointIndex(static_cast<bcc::Index>(id));
        out[id] = static_cast<float>(
          spline.Coefficient(bcc::IndexToLattice(ijk[0], ijk[1], ijk[2])));
      }
    });
  coefficients->Modified();
  return true;
}

//------------------------------------------------------------------------------
double vtkBCCQuinticBoxSplineInterpolator::GetSupportRadius()
{
  const bcc::Geometry geometry =
    this->IsInitialized() ? this->GetSamples().Lattice : bcc::Geometry();
  // Vertices of the support (doubled lattice units): (+-4, 0, 0) and
  // permutations, (+-2, +-2, +-2).
  const double r = bcc::QuinticBoxSplineSupport;
  double best = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    double d[3] = { 0.0, 0.0, 0.0 };
    d[a] = r;
    best = std::max(best, geometry.Distance2(d));
  }
  const double diagonal[3] = { 0.5 * r, 0.5 * r, 0.5 * r };
  best = std::max(best, geometry.Distance2(diagonal));
  if (this->Prefilter != NONE && this->Prefilter != QUASI_INTERPOLATION)
  {
    return std::numeric_limits<double>::infinity();
  }
  double radius = std::sqrt(best);
  if (this->Prefilter == QUASI_INTERPOLATION)
  {
    const double neighbour[3] = { 1.0, 1.0, 1.0 };
    radius += std::sqrt(geometry.Distance2(neighbour));
  }
  return radius;
}

//------------------------------------------------------------------------------
void vtkBCCQuinticBoxSplineInterpolator::EvaluateRange(
  vtkIdType n, const double* xyz, double* values, double* gradients) const
{
  const Internals& internal = *this->Internal;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!internal.Valid)
  {
    // The last prefilter change failed (Prepare() reported why).
    std::fill(values, values + n, nan);
    if (gradients)
    {
      std::fill(gradients, gradients + 3 * n, nan);
    }
    return;
  }
  const bcc::SampleGrid& grid = this->GetSamples();
  const bcc::QuinticBoxSpline& spline = internal.Spline;
  // The global prefilters store the coefficients on a padded box and apply
  // the out-of-domain policy beyond the sample bounds themselves.
  const bool global = this->Prefilter != NONE && this->Prefilter != QUASI_INTERPOLATION;
  const double scale[3] = { 2.0 / grid.Lattice.Spacing[0], 2.0 / grid.Lattice.Spacing[1],
    1.0 / grid.Lattice.Spacing[2] };
  for (vtkIdType p = 0; p < n; ++p)
  {
    double x[3] = { xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2] };
    bool clamped[3] = { false, false, false };
    if (global)
    {
      // Beyond the sample bounds the out-of-domain policy decides (class doc).
      if (bcc::ApplyOutOfDomainPolicy(x, internal.SampleBounds, grid, clamped, values[p],
            gradients ? gradients + 3 * p : nullptr))
      {
        continue;
      }
    }
    double L[3];
    grid.Lattice.PositionToLattice(x, L);
    if (gradients)
    {
      double* g = gradients + 3 * p;
      values[p] = spline.Evaluate(L, g);
      for (int a = 0; a < 3; ++a)
      {
        g[a] = clamped[a] ? 0.0 : g[a] * scale[a];
      }
    }
    else
    {
      values[p] = spline.Evaluate(L, nullptr);
    }
  }
}

//------------------------------------------------------------------------------
void vtkBCCQuinticBoxSplineInterpolator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Prefilter: " << this->GetPrefilterAsString() << "\n";
}
