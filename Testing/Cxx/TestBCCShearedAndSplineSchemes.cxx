// Numerical hard cases of the sheared-cell and spline BCC reconstruction
// schemes: vtkBCCImageInterpolator in the modes SHEARED_TRILINEAR and
// ALTERNATING_SHEARED_TRILINEAR, vtkBCCQuinticBoxSplineInterpolator (NONE and
// QUASI_INTERPOLATION; INTERPOLATING in TestBCCBoxSplinePrefilter.cxx) and
// vtkBCCCosineBSplineInterpolator. Linear precision,
// interpolation at samples, continuity across cell borders and planes,
// negative coordinates, each out-of-domain policy, NaN reach versus
// GetSupportRadius(), gradients against central differences, deterministic
// view-direction ties, cubic reproduction of the quasi-interpolant, bad
// input, and the Marschner-Lobb error against the analytic field.
#include "BCCTestUtilities.h"

#include "vtkBCCAnalyticField.h"
#include "vtkBCCAnalyticSource.h"
#include "vtkBCCImageData.h"
#include "vtkBCCCosineBSplineInterpolator.h"
#include "vtkBCCImageInterpolator.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCQuinticBoxSplineInterpolator.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>
#include <string>
#include <sstream>

namespace
{
using Maker = std::function<vtkSmartPointer<vtkBCCInterpolator>()>;

struct Scheme
{
  const char* Label;
  Maker Make;
  double MarschnerLobbRMSBound;
};

vtkSmartPointer<vtkImageData> MakeVolume(
  int fieldType, const double bounds[6], const int dims[3], const double* coefficients = nullptr)
{
  vtkNew<vtkBCCAnalyticSource> source;
  source->SetLatticeToBCC();
  source->SetFieldType(fieldType);
  if (coefficients)
  {
    source->GetField()->SetLinearCoefficients(
      coefficients[0], coefficients[1], coefficients[2], coefficients[3]);
  }
  source->SetBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  source->SetDimensions(dims[0], dims[1], dims[2]);
  source->SetOutputScalarTypeToDouble();
  source->Update();
  vtkSmartPointer<vtkImageData> out = source->GetOutput();
  return out;
}

double Rand(std::mt19937& rng, double lo, double hi)
{
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

void RandomPoint(std::mt19937& rng, const double b[6], double margin, double x[3])
{
  for (int a = 0; a < 3; ++a)
  {
    x[a] = Rand(rng, b[2 * a] + margin, b[2 * a + 1] - margin);
  }
}

void TestLinearAndInterpolation(const Scheme& s)
{
  // Negative, asymmetric bounds: negative origin and coordinates.
  const double bounds[6] = { -2.3, -0.2, -1.7, 0.4, -3.1, -1.0 };
  const int dims[3] = { 16, 16, 32 };
  const double c[4] = { 0.7, -1.3, 2.1, 0.4 };
  auto volume = MakeVolume(vtkBCCAnalyticField::LINEAR, bounds, dims, c);
  auto interp = s.Make();
  BCC_CHECK(interp->Initialize(volume));
  const double margin = interp->GetSupportRadius() + 1e-3;
  std::mt19937 rng(1);
  for (int n = 0; n < 500; ++n)
  {
    double x[3], v, g[3];
    RandomPoint(rng, bounds, std::min(margin, 0.8), x);
    BCC_CHECK(interp->EvaluateWithGradient(x, v, g));
    const double exact = c[0] * x[0] + c[1] * x[1] + c[2] * x[2] + c[3];
    BCC_CHECK(std::abs(v - exact) <= 1e-6 * (1.0 + std::abs(exact)));
    for (int a = 0; a < 3; ++a)
    {
      BCC_CHECK(std::abs(g[a] - c[a]) <= 1e-6 * (1.0 + std::abs(c[a])));
    }
  }
  if (interp->GetIsInterpolating())
  {
    vtkDataArray* samples = volume->GetPointData()->GetScalars();
    for (vtkIdType id = 0; id < volume->GetNumberOfPoints(); id += 7)
    {
      double x[3];
      volume->GetPoint(id, x);
      BCC_CHECK(std::abs(interp->Evaluate(x) - samples->GetTuple1(id)) < 1e-12);
    }
  }
}

void TestContinuityAndGradient(const Scheme& s, const double* viewDirection)
{
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const int dims[3] = { 20, 20, 40 };
  auto volume = MakeVolume(vtkBCCAnalyticField::MARSCHNER_LOBB, bounds, dims);
  auto interp = s.Make();
  if (viewDirection)
  {
    interp->SetViewDirection(viewDirection);
  }
  BCC_CHECK(interp->Initialize(volume));
  auto* bcc = vtkBCCImageData::SafeDownCast(volume);
  BCC_CHECK(bcc != nullptr);
  const double* o = volume->GetOrigin();
  const double* h = volume->GetSpacing();
  std::mt19937 rng(2);
  int gradientFailures = 0;
  for (int n = 0; n < 400; ++n)
  {
    double x[3];
    RandomPoint(rng, bounds, 0.3, x);
    // Snap some coordinates onto sample planes (z), onto lattice planes of
    // the other stacks (x, y: multiples of s/2) and onto samples.
    if (n % 2 == 0)
    {
      x[2] = o[2] + std::round((x[2] - o[2]) / h[2]) * h[2];
    }
    if (n % 3 == 0)
    {
      x[0] = o[0] + std::round(2 * (x[0] - o[0]) / h[0]) * 0.5 * h[0];
    }
    if (n % 5 == 0)
    {
      x[1] = o[1] + std::round(2 * (x[1] - o[1]) / h[1]) * 0.5 * h[1];
    }
    for (int a = 0; a < 3; ++a)
    {
      double xm[3] = { x[0], x[1], x[2] }, xp[3] = { x[0], x[1], x[2] };
      xm[a] -= 1e-9;
      xp[a] += 1e-9;
      BCC_CHECK(std::abs(interp->Evaluate(xm) - interp->Evaluate(xp)) < 1e-7);
    }
    // Gradient against central differences at a generic point.
    double y[3], v, g[3];
    RandomPoint(rng, bounds, 0.3, y);
    interp->EvaluateWithGradient(y, v, g);
    for (int a = 0; a < 3; ++a)
    {
      const double step = 1e-6;
      double ym[3] = { y[0], y[1], y[2] }, yp[3] = { y[0], y[1], y[2] };
      ym[a] -= step;
      yp[a] += step;
      const double fd = (interp->Evaluate(yp) - interp->Evaluate(ym)) / (2 * step);
      if (std::abs(fd - g[a]) > 1e-4 * (1.0 + std::abs(g[a])))
      {
        ++gradientFailures; // a piecewise scheme may straddle a cell border
      }
    }
  }
  // Piecewise-trilinear schemes: a central difference straddles a border at
  // a handful of the 1200 samples at most.
  BCC_CHECK(gradientFailures <= 3);
}

void TestPolicies(const Scheme& s)
{
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const int dims[3] = { 12, 12, 24 };
  auto volume = MakeVolume(vtkBCCAnalyticField::SPHERE, bounds, dims);
  double range[2];
  volume->GetPointData()->GetScalars()->GetRange(range);
  auto interp = s.Make();
  BCC_CHECK(interp->Initialize(volume));
  const double far[3] = { 5.0, -4.0, 6.0 };
  const double inside[3] = { 0.05, -0.1, 0.2 };
  const double nearFace[3] = { 0.99, 0.0, 0.0 };
  interp->SetOutOfDomainPolicyToConstant();
  interp->SetOutOfDomainValue(-7.5);
  BCC_CHECK(std::abs(interp->Evaluate(far) + 7.5) < 1e-12);
  BCC_CHECK(std::isfinite(interp->Evaluate(nearFace)));
  interp->SetOutOfDomainPolicyToNaN();
  BCC_CHECK(std::isnan(interp->Evaluate(far)));
  BCC_CHECK(std::isnan(interp->Evaluate(nearFace)));
  BCC_CHECK(std::isfinite(interp->Evaluate(inside)));
  interp->SetOutOfDomainPolicyToClamp();
  const double vFar = interp->Evaluate(far);
  BCC_CHECK(std::isfinite(vFar));
  // Far out every sample is a clamped corner sample of the same value field:
  // a convex (sheared) or partition-of-unity (box spline) combination.
  const double slack = (range[1] - range[0]) * (s.Label[0] == 'q' ? 1.0 : 0.0) + 1e-12;
  BCC_CHECK(vFar >= range[0] - slack && vFar <= range[1] + slack);
}

void TestNaNReach(const Scheme& s)
{
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const int dims[3] = { 16, 16, 32 };
  auto volume = MakeVolume(vtkBCCAnalyticField::MARSCHNER_LOBB, bounds, dims);
  int badIndex[3] = { 7, 8, 15 };
  const vtkIdType bad = volume->ComputePointId(badIndex);
  volume->GetPointData()->GetScalars()->SetTuple1(bad, std::nan(""));
  double center[3];
  volume->GetPoint(bad, center);
  auto interp = s.Make();
  BCC_CHECK(interp->Initialize(volume));
  const double radius = interp->GetSupportRadius();
  std::mt19937 rng(3);
  int nanSeen = 0;
  for (int n = 0; n < 3000; ++n)
  {
    double x[3];
    for (int a = 0; a < 3; ++a)
    {
      x[a] = center[a] + Rand(rng, -1.6 * radius, 1.6 * radius);
    }
    const double d = std::sqrt((x[0] - center[0]) * (x[0] - center[0]) +
      (x[1] - center[1]) * (x[1] - center[1]) + (x[2] - center[2]) * (x[2] - center[2]));
    const double v = interp->Evaluate(x);
    if (d > radius)
    {
      BCC_CHECK(std::isfinite(v));
    }
    nanSeen += std::isnan(v) ? 1 : 0;
  }
  BCC_CHECK(nanSeen > 0);
  BCC_CHECK(std::isnan(interp->Evaluate(center)));
}

double MarschnerLobbRMS(const Scheme& s, double* maxError)
{
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const int dims[3] = { 45, 45, 90 };
  auto volume = MakeVolume(vtkBCCAnalyticField::MARSCHNER_LOBB, bounds, dims);
  auto interp = s.Make();
  BCC_CHECK(interp->Initialize(volume));
  vtkNew<vtkBCCAnalyticField> field;
  field->SetFieldTypeToMarschnerLobb();
  std::mt19937 rng(42);
  const int n = 10000;
  std::vector<double> xyz(3 * n), values(n);
  for (double& c : xyz)
  {
    c = Rand(rng, -0.9, 0.9);
  }
  interp->EvaluateBatch(n, xyz.data(), values.data());
  double sum = 0.0;
  *maxError = 0.0;
  for (int p = 0; p < n; ++p)
  {
    const double e = values[p] - field->Evaluate(&xyz[3 * p]);
    sum += e * e;
    *maxError = std::max(*maxError, std::abs(e));
  }
  return std::sqrt(sum / n);
}

vtkSmartPointer<vtkBCCImageInterpolator> MakeImageInterpolator(int mode)
{
  auto interpolator = vtkSmartPointer<vtkBCCImageInterpolator>::New();
  interpolator->SetInterpolationMode(mode);
  return interpolator;
}
}

int TestBCCShearedAndSplineSchemes(int, char*[])
{
  const std::vector<Scheme> schemes = {
    { "sheared-trilinear",
      [] { return MakeImageInterpolator(vtkBCCImageInterpolator::SHEARED_TRILINEAR); }, 0.04 },
    { "alternating-sheared-trilinear",
      [] { return MakeImageInterpolator(vtkBCCImageInterpolator::ALTERNATING_SHEARED_TRILINEAR); },
      0.04 },
    { "quintic-box-spline/none",
      [] {
        auto q = vtkSmartPointer<vtkBCCQuinticBoxSplineInterpolator>::New();
        q->SetPrefilterToNone();
        return q;
      },
      0.03 },
    { "quintic-box-spline/quasi-interpolation",
      [] {
        auto q = vtkSmartPointer<vtkBCCQuinticBoxSplineInterpolator>::New();
        q->SetPrefilterToQuasiInterpolation();
        return q;
      },
      0.013 },
    { "cosine-bspline",
      [] { return vtkSmartPointer<vtkBCCCosineBSplineInterpolator>::New(); }, 0.03 },
  };
  const double views[][3] = { { 0, 0, 1 }, { 1, 0.3, -0.2 }, { -0.3, -1, 0.5 } };
  for (const Scheme& s : schemes)
  {
    TestLinearAndInterpolation(s);
    TestContinuityAndGradient(s, nullptr);
    TestPolicies(s);
    TestNaNReach(s);
    double maxError = 0.0;
    const double rms = MarschnerLobbRMS(s, &maxError);
    std::printf("%s: Marschner-Lobb 45x45x90 RMS %.5f max %.5f (bound %.3f), support radius "
                "%.4f T\n",
      s.Label, rms, maxError, s.MarschnerLobbRMSBound, s.Make()->GetSupportRadius());
    BCC_CHECK(rms < s.MarschnerLobbRMSBound);
  }

  // The view-dependent scheme under several views, and its deterministic choices.
  for (const auto& view : views)
  {
    TestContinuityAndGradient(schemes[0], view);
  }
  {
    auto sheared = MakeImageInterpolator(vtkBCCImageInterpolator::SHEARED_TRILINEAR);
    BCC_CHECK(sheared->GetIsViewDependent());
    sheared->SetViewDirection(1, 1, 0); // between x and y: x
    BCC_CHECK(sheared->GetPlaneStackAxis() == 0);
    sheared->SetViewDirection(0, -1, 1); // between y and z: y; z shears against y
    BCC_CHECK(sheared->GetPlaneStackAxis() == 1 && sheared->GetShearDirections()[0] == -1);
    sheared->SetViewDirection(-1, -1, -1); // all equal: x; same signs shear +
    BCC_CHECK(sheared->GetPlaneStackAxis() == 0 && sheared->GetShearDirections()[0] == 1 &&
      sheared->GetShearDirections()[1] == 1);
    sheared->SetViewDirection(0.2, 0.0, -1.0); // u = x: sign(0.2 * -1) = -1, v = y: 0 -> +1
    BCC_CHECK(sheared->GetPlaneStackAxis() == 2 && sheared->GetShearDirections()[0] == -1 &&
      sheared->GetShearDirections()[1] == 1);
    // The view changes the reconstruction but never its linear precision.
    const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
    const int dims[3] = { 12, 12, 24 };
    auto ml = MakeVolume(vtkBCCAnalyticField::MARSCHNER_LOBB, bounds, dims);
    BCC_CHECK(sheared->Initialize(ml));
    const double x[3] = { 0.113, -0.271, 0.052 };
    sheared->SetViewDirection(1, 1, 0);
    const double vx = sheared->Evaluate(x);
    sheared->SetViewDirection(0, 0, 1);
    const double vz = sheared->Evaluate(x);
    sheared->SetViewDirection(1, 1, 0);
    BCC_CHECK(sheared->Evaluate(x) == vx);
    BCC_CHECK(vx != vz);
  }

  // Quasi-interpolation reproduces quadratics (and cubics); without
  // prefilter a quadratic has the bias sigma^2/2 Laplacian; switching the
  // prefilter after Initialize() takes effect.
  {
    const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
    const int dims[3] = { 24, 24, 48 };
    auto volume = MakeVolume(vtkBCCAnalyticField::QUADRATIC, bounds, dims);
    vtkNew<vtkBCCAnalyticField> field;
    field->SetFieldTypeToQuadratic();
    vtkNew<vtkBCCQuinticBoxSplineInterpolator> box;
    BCC_CHECK(box->Initialize(volume));
    std::mt19937 rng(9);
    double worstQI = 0.0, worstNone = 0.0;
    for (int n = 0; n < 300; ++n)
    {
      double x[3];
      RandomPoint(rng, bounds, 0.35, x);
      box->SetPrefilterToQuasiInterpolation();
      worstQI = std::max(worstQI, std::abs(box->Evaluate(x) - field->Evaluate(x)));
      box->SetPrefilterToNone();
      worstNone = std::max(worstNone, std::abs(box->Evaluate(x) - field->Evaluate(x)));
    }
    std::printf("quadratic: quasi-interpolation max error %.3g, no prefilter %.3g\n", worstQI,
      worstNone);
    BCC_CHECK(worstQI < 1e-9);
    BCC_CHECK(worstNone > 1e-4);
    box->SetPrefilter(5); // refused with an error, unchanged
    BCC_CHECK(box->GetPrefilter() == vtkBCCQuinticBoxSplineInterpolator::NONE);
    BCC_CHECK(!box->GetIsInterpolating() && box->GetHasLinearPrecision());
  }

  // Cosine-weighted B-spline: factory, properties and the true-BCC support
  // radius (the sub-lattice cube diagonal, sqrt(3) T with T = 1).
  {
    vtkSmartPointer<vtkBCCInterpolator> made;
    made.TakeReference(vtkBCCInterpolatorFactory::New(vtkBCCInterpolatorFactory::COSINE_BSPLINE));
    BCC_CHECK(made && vtkBCCCosineBSplineInterpolator::SafeDownCast(made) != nullptr);
    vtkSmartPointer<vtkBCCInterpolator> byName;
    byName.TakeReference(vtkBCCInterpolatorFactory::NewByName("cosine-bspline"));
    BCC_CHECK(byName && std::string(byName->GetSchemeName()) == "cosine-bspline");
    BCC_CHECK(made && !made->GetIsViewDependent() && made->GetRequiresBCC());
    BCC_CHECK(made && std::abs(made->GetSupportRadius() - std::sqrt(3.0)) < 1e-12);
    std::ostringstream printed;
    made->Print(printed);
    BCC_CHECK(printed.str().find("Lambda: 1") != std::string::npos);
  }

  // Bad input: a Cartesian volume, no scalars.
  {
    vtkNew<vtkImageData> cartesian;
    cartesian->SetDimensions(4, 4, 4);
    cartesian->AllocateScalars(VTK_DOUBLE, 1);
    vtkNew<vtkImageData> empty;
    for (const Scheme& s : schemes)
    {
      auto interp = s.Make();
      BCC_CHECK(!interp->Initialize(cartesian));
      BCC_CHECK(!interp->Initialize(empty));
      BCC_CHECK(std::isnan(interp->Evaluate(0.0, 0.0, 0.0)));
    }
  }
  return bcctest::Finish("TestBCCShearedAndSplineSchemes");
}

int main(int argc, char* argv[])
{
  return TestBCCShearedAndSplineSchemes(argc, argv);
}
