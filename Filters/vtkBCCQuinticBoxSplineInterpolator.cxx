#include "vtkBCCQuinticBoxSplineInterpolator.h"

#include "bccBoxSplinePrefilter.h"
#include "bccProjectionPrefilter.h"
#include "bccReconstructionBoxSpline.h"
#include "bccSampleGrid.h"
#include "vtkObjectFactory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <string>
#include <vector>

namespace
{
// Sites of mirror-extended coefficients stored around the volume: the
// kernel of a point within the sample bounds reaches 2 indices along x and
// y and 3 planes along z beyond them; one more each for safety.
constexpr bcc::Index CoefficientPadding[3] = { 3, 3, 4 };
}

struct vtkBCCQuinticBoxSplineInterpolator::Internals
{
  // NONE and QUASI_INTERPOLATION: on the double samples.
  bcc::QuinticBoxSpline LocalSpline;
  // The global prefilters: the coefficients less the samples' linear trend,
  // in float on the padded box, as a sample grid; the trend (which the box
  // spline reproduces) is added in double.
  bcc::QuinticBoxSplineOf<float> Spline;
  std::vector<float> Coefficients;
  bcc::SampleGridOf<float> CoefficientGrid;
  bcc::PrefilterResult Trend;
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
bool vtkBCCQuinticBoxSplineInterpolator::GetUsesGlobalPrefilter() const
{
  return this->Prefilter != NONE && this->Prefilter != QUASI_INTERPOLATION;
}

//------------------------------------------------------------------------------
double vtkBCCQuinticBoxSplineInterpolator::GetSetUpBytesPerSample()
{
  // The peaks `python3 -m vtkbcc memory` measured at 128^3 (interpolating 5.0 B/sample,
  // projection FIR 9.0, projection 130) with a 20% margin.
  switch (this->Prefilter)
  {
    case INTERPOLATING:
      return 6.0;
    case ORTHOGONAL_PROJECTION_FIR:
      return 11.0;
    case ORTHOGONAL_PROJECTION:
      return 156.0;
    default:
      return 0.0;
  }
}

//------------------------------------------------------------------------------
bool vtkBCCQuinticBoxSplineInterpolator::Prepare()
{
  Internals& internal = *this->Internal;
  internal.Coefficients.clear();
  internal.Coefficients.shrink_to_fit();
  if (!this->GetUsesGlobalPrefilter())
  {
    this->BeginPrepare(nullptr);
    const bcc::SampleGrid& grid = this->GetSamples();
    if (!grid.Data)
    {
      // Initialize() copied no doubles: the samples are in another type.
      vtkErrorMacro("The " << this->GetPrefilterAsString()
                           << " prefilter reads the samples as doubles: call Initialize() again "
                              "after switching to it from a global prefilter.");
      return false;
    }
    internal.LocalSpline.Prepare(&grid, this->Prefilter == QUASI_INTERPOLATION);
    this->EndPrepare();
    return true;
  }
  const std::string what = std::string(this->GetPrefilterAsString()) + " prefilter";
  if (!this->BeginPrepare(what.c_str()))
  {
    return false;
  }
  const bool finite = this->HasFiniteSamples();
  this->ReportProgress(0.05);
  const bcc::Extent& box = this->GetSamples().Box;
  const size_t n = static_cast<size_t>(box.NumberOfSamples());
  // The coefficients (less the trend) are solved into the start of the
  // padded store and extended in place (StoreMirroredCoefficients).
  std::vector<float>& coefficients = internal.Coefficients;
  coefficients.reserve(static_cast<size_t>(PaddedBox(box, CoefficientPadding).NumberOfSamples()));
  coefficients.resize(n);
  bcc::PrefilterResult result;
  if (!finite)
  {
    // Every coefficient depends on every sample (class doc).
    std::fill(coefficients.begin(), coefficients.end(), std::numeric_limits<float>::quiet_NaN());
  }
  else if (this->Prefilter == INTERPOLATING)
  {
    // The default: solved in float, in place (bccBoxSplinePrefilter.h).
    if (!this->SolveInterpolation(coefficients.data(), result))
    {
      return false;
    }
  }
  else if (!this->SolveProjection(coefficients.data(), result))
  {
    return false;
  }
  this->ReportProgress(0.85);
  internal.Trend = result;
  this->StoreMirroredCoefficients(
    box, CoefficientPadding, coefficients, internal.CoefficientGrid);
  internal.Spline.Prepare(&internal.CoefficientGrid, false);
  this->EndPrepare();
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCQuinticBoxSplineInterpolator::SolveInterpolation(
  float* coefficients, bcc::PrefilterResult& result)
{
  this->DispatchSamples(
    [&](const auto& grid)
    {
      result = bcc::SolveBoxSplineInterpolation(
        grid.Box, grid.Data, coefficients, this->MakeParallelFor(0.05, 0.85, 4.0));
    });
  if (!result.Converged)
  {
    vtkErrorMacro("The interpolation prefilter could not fit the linear trend of the samples.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCQuinticBoxSplineInterpolator::SolveProjection(
  float* coefficients, bcc::PrefilterResult& result)
{
  const bcc::Extent& box = this->GetSamples().Box;
  if (this->Prefilter == ORTHOGONAL_PROJECTION_FIR)
  {
    // The interpolation coefficients solved in float, in place, then the FIR
    // (bccProjectionPrefilter.h; one float copy as its scratch).
    this->DispatchSamples(
      [&](const auto& grid)
      {
        result = bcc::SolveBoxSplineInterpolation(
          box, grid.Data, coefficients, this->MakeParallelFor(0.05, 0.8, 4.0));
      });
    if (result.Converged)
    {
      bcc::ApplyBoxSplineProjectionFIR(box, coefficients, this->MakeParallelFor(0.8, 0.85, 1.0));
    }
  }
  else
  {
    try
    {
      // Read from the samples in their own type (the transforms run in double).
      this->DispatchSamples(
        [&](const auto& grid)
        {
          result = bcc::ProjectBoxSpline(
            box, grid.Data, coefficients, this->MakeParallelFor(0.05, 0.85, 12.0));
        });
    }
    catch (const std::bad_alloc&)
    {
      vtkErrorMacro("Not enough memory for the orthogonal projection's FFT grids (about 128 "
                    "bytes per sample, "
        << box.NumberOfSamples() << " samples); ORTHOGONAL_PROJECTION_FIR needs none.");
      return false;
    }
  }
  if (!result.Converged)
  {
    vtkErrorMacro("The " << this->GetPrefilterAsString()
                         << " prefilter could not fit the linear trend of the samples.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
double vtkBCCQuinticBoxSplineInterpolator::CoefficientAt(const bcc::Lattice3& L) const
{
  const Internals& internal = *this->Internal;
  if (!this->GetUsesGlobalPrefilter())
  {
    return internal.LocalSpline.Coefficient(L);
  }
  return internal.Spline.Coefficient(L) + internal.Trend.TrendAt(L);
}

//------------------------------------------------------------------------------
double vtkBCCQuinticBoxSplineInterpolator::EvaluateLattice(const double L[3], double* gradient) const
{
  const Internals& internal = *this->Internal;
  if (!this->GetUsesGlobalPrefilter())
  {
    return internal.LocalSpline.Evaluate(L, gradient);
  }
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
double vtkBCCQuinticBoxSplineInterpolator::GetLocalSupportRadius()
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
  double radius = std::sqrt(best);
  if (this->Prefilter == QUASI_INTERPOLATION)
  {
    const double neighbour[3] = { 1.0, 1.0, 1.0 };
    radius += std::sqrt(geometry.Distance2(neighbour));
  }
  return radius;
}

//------------------------------------------------------------------------------
void vtkBCCQuinticBoxSplineInterpolator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Prefilter: " << this->GetPrefilterAsString() << "\n";
}
