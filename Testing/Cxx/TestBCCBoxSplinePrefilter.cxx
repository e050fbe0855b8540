// vtkBCCQuinticBoxSplineInterpolator with the INTERPOLATING prefilter
// (Core/bccBoxSplinePrefilter.h): the default, reproduces every sample
// (boundary ones included), reproduces linear fields everywhere and cubics
// in the interior, the
// out-of-domain policy beyond the sample bounds, prefilter switching, a
// non-finite sample, and the RMS error on the radial chirp and
// Marschner-Lobb at BCC 51x51x102 against the quasi-interpolant and the
// Cartesian interpolating cubic B-spline at CC 64^3 (about the same number
// of samples), measured the same way.
#include "BCCTestUtilities.h"

#include "vtkBCCAnalyticField.h"
#include "vtkBCCAnalyticSource.h"
#include "vtkBCCCartesianInterpolator.h"
#include "vtkBCCQuinticBoxSplineInterpolator.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkImageData> MakeVolume(int fieldType,
  const double bounds[6],
  const int dims[3],
  bool bcc = true)
{
  vtkNew<vtkBCCAnalyticSource> source;
  if (bcc)
  {
    source->SetLatticeToBCC();
  }
  else
  {
    source->SetLatticeToCartesian();
  }
  source->SetFieldType(fieldType);
  source->SetChirpC(5.0);
  source->SetBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  source->SetDimensions(dims[0], dims[1], dims[2]);
  source->SetOutputScalarTypeToDouble();
  source->Update();
  vtkSmartPointer<vtkImageData> out = source->GetOutput();
  return out;
}

double Cubic(const double x[3])
{
  return 0.5 + 0.2 * x[0] - 0.1 * x[1] + 0.3 * x[2] + 0.5 * x[0] * x[0] - 0.2 * x[1] * x[2] +
    0.3 * x[2] * x[2] + 0.4 * x[0] * x[1] * x[2] - 0.2 * x[0] * x[0] * x[0] +
    0.1 * x[1] * x[1] * x[2];
}

void CubicGradient(const double x[3], double g[3])
{
  g[0] = 0.2 + 1.0 * x[0] + 0.4 * x[1] * x[2] - 0.6 * x[0] * x[0];
  g[1] = -0.1 - 0.2 * x[2] + 0.4 * x[0] * x[2] + 0.2 * x[1] * x[2];
  g[2] = 0.3 - 0.2 * x[1] + 0.6 * x[2] + 0.4 * x[0] * x[1] + 0.1 * x[1] * x[1];
}

double Rand(std::mt19937& rng, double lo, double hi)
{
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

// RMS error against the analytic field at n random points of [-1 + m, 1 - m]^3.
double RMS(vtkBCCInterpolator* interp, int fieldType, double margin, int n)
{
  vtkNew<vtkBCCAnalyticField> field;
  field->SetFieldType(fieldType);
  field->SetChirpC(5.0);
  std::mt19937 rng(2024);
  std::vector<double> xyz(3 * static_cast<size_t>(n)), values(static_cast<size_t>(n));
  for (double& c : xyz)
  {
    c = Rand(rng, -1.0 + margin, 1.0 - margin);
  }
  interp->EvaluateBatch(n, xyz.data(), values.data());
  double sum = 0.0;
  for (int p = 0; p < n; ++p)
  {
    const double e =
      values[static_cast<size_t>(p)] - field->Evaluate(&xyz[3 * static_cast<size_t>(p)]);
    sum += e * e;
  }
  return std::sqrt(sum / n);
}
}

int TestBCCBoxSplinePrefilter(int, char*[])
{
  // Properties of the default.
  {
    vtkNew<vtkBCCQuinticBoxSplineInterpolator> box;
    BCC_CHECK(box->GetPrefilter() == vtkBCCQuinticBoxSplineInterpolator::INTERPOLATING);
    BCC_CHECK(std::string(box->GetPrefilterAsString()) == "Interpolating");
    BCC_CHECK(box->GetIsInterpolating() && box->GetHasLinearPrecision());
    BCC_CHECK(std::isinf(box->GetSupportRadius()));
    box->SetPrefilterToQuasiInterpolation();
    BCC_CHECK(!box->GetIsInterpolating() && std::isfinite(box->GetSupportRadius()));
  }

  // Every sample is reproduced, boundary samples included (negative,
  // asymmetric bounds).
  const double bounds[6] = { -2.3, -0.2, -1.7, 0.4, -3.1, -1.0 };
  const int dims[3] = { 17, 16, 33 };
  auto ml = MakeVolume(vtkBCCAnalyticField::MARSCHNER_LOBB, bounds, dims);
  vtkNew<vtkBCCQuinticBoxSplineInterpolator> box;
  BCC_CHECK(box->Initialize(ml));
  {
    vtkDataArray* samples = ml->GetPointData()->GetScalars();
    double worst = 0.0;
    for (vtkIdType id = 0; id < ml->GetNumberOfPoints(); ++id)
    {
      double x[3];
      ml->GetPoint(id, x);
      worst = std::max(worst, std::abs(box->Evaluate(x) - samples->GetTuple1(id)));
    }
    std::printf("Marschner-Lobb 17x16x33: max sample reproduction error %.3g\n", worst);
    // The solve runs in float: single-precision rounding of the coefficients.
    BCC_CHECK(worst < 2e-7);
  }

  // Out-of-domain policy beyond the sample bounds; inside they play no role.
  {
    double sb[6];
    ml->GetBounds(sb);
    const double inside[3] = { 0.5 * (sb[0] + sb[1]), sb[2] + 1e-3, 0.5 * (sb[4] + sb[5]) };
    const double beyond[3] = { inside[0], sb[2] - 0.3, inside[2] };
    const double onBound[3] = { inside[0], sb[2], inside[2] };
    const double vInside = box->Evaluate(inside);
    box->SetOutOfDomainPolicyToNaN();
    BCC_CHECK(std::isnan(box->Evaluate(beyond)) && box->Evaluate(inside) == vInside);
    box->SetOutOfDomainPolicyToConstant();
    box->SetOutOfDomainValue(-7.5);
    double v, g[3];
    BCC_CHECK(box->EvaluateWithGradient(beyond, v, g));
    BCC_CHECK(v == -7.5 && g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0);
    BCC_CHECK(box->Evaluate(inside) == vInside);
    box->SetOutOfDomainPolicyToClamp();
    double vb, gb[3];
    BCC_CHECK(box->EvaluateWithGradient(beyond, v, g));
    BCC_CHECK(box->EvaluateWithGradient(onBound, vb, gb));
    BCC_CHECK(std::abs(v - vb) < 1e-14);
    BCC_CHECK(g[1] == 0.0 && std::abs(g[0] - gb[0]) < 1e-12 && std::abs(g[2] - gb[2]) < 1e-12);
  }

  // Switching prefilters after Initialize() recomputes; an unknown one is refused.
  {
    const double x[3] = { -1.21, -0.63, -2.07 };
    const double vi = box->Evaluate(x);
    box->SetPrefilterToQuasiInterpolation();
    const double vq = box->Evaluate(x);
    box->SetPrefilterToInterpolating();
    BCC_CHECK(vq != vi && box->Evaluate(x) == vi);
    box->SetPrefilter(5); // refused with an error, unchanged
    BCC_CHECK(box->GetPrefilter() == vtkBCCQuinticBoxSplineInterpolator::INTERPOLATING);
  }

  // Linear fields are reproduced everywhere in the sample bounds (the
  // default x + y + z), with their gradient.
  {
    auto linear = MakeVolume(vtkBCCAnalyticField::LINEAR, bounds, dims);
    vtkNew<vtkBCCQuinticBoxSplineInterpolator> interp;
    BCC_CHECK(interp->Initialize(linear));
    double lb[6];
    linear->GetBounds(lb);
    std::mt19937 rng(4);
    double worst = 0.0;
    for (int n = 0; n < 500; ++n)
    {
      double x[3], v, g[3];
      for (int a = 0; a < 3; ++a)
      {
        x[a] = Rand(rng, lb[2 * a], lb[2 * a + 1]);
      }
      BCC_CHECK(interp->EvaluateWithGradient(x, v, g));
      worst = std::max({ worst,
        std::abs(v - (x[0] + x[1] + x[2])),
        std::abs(g[0] - 1.0),
        std::abs(g[1] - 1.0),
        std::abs(g[2] - 1.0) });
    }
    std::printf("linear field in the whole sample bounds: max error %.3g\n", worst);
    BCC_CHECK(worst < 1e-9);
  }

  // Cubic polynomials are reproduced in the interior, with their gradient.
  {
    const double cb[6] = { -1, 1, -1, 1, -1, 1 };
    const int cd[3] = { 32, 32, 64 };
    auto cubic = MakeVolume(vtkBCCAnalyticField::LINEAR, cb, cd);
    vtkDataArray* samples = cubic->GetPointData()->GetScalars();
    for (vtkIdType id = 0; id < cubic->GetNumberOfPoints(); ++id)
    {
      double x[3];
      cubic->GetPoint(id, x);
      samples->SetTuple1(id, Cubic(x));
    }
    samples->Modified();
    vtkNew<vtkBCCQuinticBoxSplineInterpolator> interp;
    BCC_CHECK(interp->Initialize(cubic));
    std::mt19937 rng(5);
    double worst = 0.0, worstGradient = 0.0;
    for (int n = 0; n < 500; ++n)
    {
      double x[3], v, g[3], e[3];
      for (double& c : x)
      {
        c = Rand(rng, -0.5, 0.5);
      }
      BCC_CHECK(interp->EvaluateWithGradient(x, v, g));
      CubicGradient(x, e);
      worst = std::max(worst, std::abs(v - Cubic(x)));
      for (int a = 0; a < 3; ++a)
      {
        worstGradient = std::max(worstGradient, std::abs(g[a] - e[a]));
      }
    }
    std::printf("cubic 32x32x64, |x| < 0.5: max error %.3g, gradient %.3g\n", worst, worstGradient);
    BCC_CHECK(worst < 2e-7 && worstGradient < 1e-5); // float solve
  }

  // A non-finite sample: every coefficient depends on it, all is NaN.
  {
    auto bad = MakeVolume(vtkBCCAnalyticField::MARSCHNER_LOBB, bounds, dims);
    bad->GetPointData()->GetScalars()->SetTuple1(100, std::nan(""));
    vtkNew<vtkBCCQuinticBoxSplineInterpolator> interp;
    BCC_CHECK(interp->Initialize(bad));
    const double x[3] = { -2.0, 0.2, -1.2 };
    BCC_CHECK(std::isnan(interp->Evaluate(x)));
  }

  // Accuracy at equal sample count: BCC 51x51x102 (265302 samples) against
  // CC 64^3 (262144), 10^5 random points in [-1, 1]^3 shrunk by 2.5 T.
  {
    const double cube[6] = { -1, 1, -1, 1, -1, 1 };
    const int bccDims[3] = { 51, 51, 102 }, ccDims[3] = { 64, 64, 64 };
    const double T = 2.0 / (51 - 0.5);
    const int n = 100000;
    for (int field : { vtkBCCAnalyticField::RADIAL_CHIRP, vtkBCCAnalyticField::MARSCHNER_LOBB })
    {
      auto bccVolume = MakeVolume(field, cube, bccDims);
      auto ccVolume = MakeVolume(field, cube, ccDims, false);
      vtkNew<vtkBCCQuinticBoxSplineInterpolator> interpolating, quasi;
      quasi->SetPrefilterToQuasiInterpolation();
      vtkNew<vtkBCCCartesianInterpolator> cc;
      cc->SetInterpolationModeToCubicBSpline();
      BCC_CHECK(interpolating->Initialize(bccVolume) && quasi->Initialize(bccVolume) &&
        cc->Initialize(ccVolume));
      const double ri = RMS(interpolating, field, 2.5 * T, n);
      const double rq = RMS(quasi, field, 2.5 * T, n);
      const double rc = RMS(cc, field, 2.5 * T, n);
      std::printf("%s RMS: BCC 51x51x102 quintic box spline interpolating %.5f, "
                  "quasi-interpolating %.5f; CC 64^3 cubic B-spline %.5f\n",
        field == vtkBCCAnalyticField::RADIAL_CHIRP ? "chirp c=5" : "Marschner-Lobb",
        ri,
        rq,
        rc);
      BCC_CHECK(ri < 0.5 * rq);
    }
  }
  return bcctest::Finish("TestBCCBoxSplinePrefilter");
}

int main(int argc, char* argv[])
{
  return TestBCCBoxSplinePrefilter(argc, argv);
}
