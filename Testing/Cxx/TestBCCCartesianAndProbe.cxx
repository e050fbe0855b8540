// Tests of vtkBCCCartesianInterpolator (trilinear, Catmull-Rom, prefiltered
// cubic B-spline), vtkBCCInterpolatorFactory, vtkBCCProbeFilter and the
// Scheme option of vtkBCCResampleToCartesian.
#include "BCCTestUtilities.h"

#include "bccLattice.h"

#include "vtkBCCAnalyticField.h"
#include "vtkBCCCartesianInterpolator.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCProbeFilter.h"
#include "vtkBCCResampleToCartesian.h"
#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCharArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageBSplineCoefficients.h"
#include "vtkImageBSplineInterpolator.h"
#include "vtkImageData.h"
#include "vtkImageInterpolator.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace
{
using Field = std::function<double(const double*)>;

// Counts error events of an object (bad-input checks).
struct ErrorCounter
{
  int Count = 0;
  vtkSmartPointer<vtkCallbackCommand> Command;
  void Watch(vtkObject* object)
  {
    Command = vtkSmartPointer<vtkCallbackCommand>::New();
    Command->SetClientData(this);
    Command->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      ++static_cast<ErrorCounter*>(self)->Count;
    });
    object->AddObserver(vtkCommand::ErrorEvent, Command);
  }
};

// A Cartesian volume with origin o, spacing h, extent e, sampling f.
vtkSmartPointer<vtkImageData> MakeCC(const int e[6], const double o[3], const double h[3], const Field& f)
{
  return bcctest::MakeSampledVolume<vtkImageData>(e, o, h, f);
}

vtkSmartPointer<vtkBCCImageData> MakeBCC(const int e[6], const double o[3], const double s[3], const Field& f)
{
  return bcctest::MakeSampledVolume<vtkBCCImageData>(e, o, s, f);
}

vtkSmartPointer<vtkBCCCartesianInterpolator> NewCartesian(int method, vtkImageData* image)
{
  auto interpolator = vtkSmartPointer<vtkBCCCartesianInterpolator>::New();
  interpolator->SetInterpolationMode(method);
  BCC_CHECK(interpolator->Initialize(image));
  return interpolator;
}

const int Methods[3] = { vtkBCCCartesianInterpolator::TRILINEAR,
  vtkBCCCartesianInterpolator::CUBIC_BSPLINE, vtkBCCCartesianInterpolator::CATMULL_ROM };

double Linear(const double* x)
{
  return 0.7 * x[0] - 1.3 * x[1] + 2.1 * x[2] + 0.4;
}

void TestLinearPrecisionAndSamples()
{
  const int e[6] = { -3, 5, -4, 2, -2, 6 };
  const double o[3] = { -0.5, 0.25, -1.0 }, h[3] = { 0.3, 0.2, 0.45 };
  auto image = MakeCC(e, o, h, Linear);
  double b[6];
  image->GetBounds(b);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int method : Methods)
  {
    auto interpolator = NewCartesian(method, image);
    double worst = 0.0, worstGradient = 0.0;
    // Random points, plus points exactly on faces, edges and vertices.
    for (int n = 0; n < 4000; ++n)
    {
      double x[3];
      for (int a = 0; a < 3; ++a)
      {
        x[a] = b[2 * a] + unit(rng) * (b[2 * a + 1] - b[2 * a]);
        if (n % 4 == 1)
        {
          x[a] = b[2 * a] + std::round(unit(rng) * (e[2 * a + 1] - e[2 * a])) * h[a];
        }
      }
      if (n % 4 == 2)
      {
        x[n % 3] = b[2 * (n % 3) + (n / 4) % 2];
      }
      // Catmull-Rom reads a sample beyond the volume in the outermost cells
      // (clamped there), so it is linear-exact one cell inside the bounds.
      bool interior = true;
      for (int a = 0; a < 3; ++a)
      {
        interior = interior && x[a] >= b[2 * a] + h[a] && x[a] <= b[2 * a + 1] - h[a];
      }
      if (method == vtkBCCCartesianInterpolator::CATMULL_ROM && !interior)
      {
        continue;
      }
      double v, g[3];
      interpolator->EvaluateWithGradient(x, v, g);
      worst = std::max(worst, std::abs(v - Linear(x)));
      worstGradient = std::max(worstGradient,
        std::max(std::abs(g[0] - 0.7), std::max(std::abs(g[1] + 1.3), std::abs(g[2] - 2.1))));
    }
    std::printf("%s linear: max |error| %.3g, gradient %.3g\n", interpolator->GetSchemeName(),
      worst, worstGradient);
    BCC_CHECK(worst < 1e-9);
    BCC_CHECK(worstGradient < 1e-8);
  }

  // Interpolation at the samples of a non-polynomial field.
  vtkBCCAnalyticField* ml = vtkBCCAnalyticField::New();
  ml->SetFieldTypeToMarschnerLobb();
  auto mlImage = MakeCC(e, o, h, [ml](const double* x) { return ml->Evaluate(x); });
  for (int method : Methods)
  {
    auto interpolator = NewCartesian(method, mlImage);
    double worst = 0.0;
    for (vtkIdType id = 0; id < mlImage->GetNumberOfPoints(); ++id)
    {
      double x[3];
      mlImage->GetPoint(id, x);
      worst = std::max(worst, std::abs(interpolator->Evaluate(x) - ml->Evaluate(x)));
    }
    std::printf("%s at samples: max |error| %.3g\n", interpolator->GetSchemeName(), worst);
    BCC_CHECK(worst < 1e-12);
  }
  ml->Delete();
}

void TestAgainstVTK()
{
  vtkBCCAnalyticField* ml = vtkBCCAnalyticField::New();
  ml->SetFieldTypeToMarschnerLobb();
  const int e[6] = { 0, 31, 0, 31, 0, 31 };
  const double o[3] = { -1, -1, -1 }, h[3] = { 2.0 / 31, 2.0 / 31, 2.0 / 31 };
  auto image = MakeCC(e, o, h, [ml](const double* x) { return ml->Evaluate(x); });
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> inside(-1.0, 1.0), centre(-0.2, 0.2);

  auto linear = vtkSmartPointer<vtkImageInterpolator>::New();
  linear->SetInterpolationModeToLinear();
  linear->SetBorderModeToClamp();
  linear->Initialize(image);
  auto cubic = vtkSmartPointer<vtkImageInterpolator>::New();
  cubic->SetInterpolationModeToCubic();
  cubic->SetBorderModeToClamp();
  cubic->Initialize(image);
  auto coefficients = vtkSmartPointer<vtkImageBSplineCoefficients>::New();
  coefficients->SetInputData(image);
  coefficients->SetSplineDegree(3);
  coefficients->SetBorderModeToMirror();
  coefficients->SetOutputScalarTypeToDouble();
  coefficients->Update();
  auto bspline = vtkSmartPointer<vtkImageBSplineInterpolator>::New();
  bspline->SetSplineDegree(3);
  bspline->Initialize(coefficients->GetOutput());

  auto trilinear = NewCartesian(vtkBCCCartesianInterpolator::TRILINEAR, image);
  auto catmullRom = NewCartesian(vtkBCCCartesianInterpolator::CATMULL_ROM, image);
  auto cubicBSpline = NewCartesian(vtkBCCCartesianInterpolator::CUBIC_BSPLINE, image);
  double worst[3] = { 0, 0, 0 };
  for (int n = 0; n < 3000; ++n)
  {
    double x[3] = { inside(rng), inside(rng), inside(rng) };
    double expected;
    linear->Interpolate(x, &expected);
    worst[0] = std::max(worst[0], std::abs(trilinear->Evaluate(x) - expected));
    cubic->Interpolate(x, &expected);
    worst[1] = std::max(worst[1], std::abs(catmullRom->Evaluate(x) - expected));
    // The boundary extensions differ (mirror there, point-symmetric here);
    // the difference decays as 0.268^d with the distance d in samples.
    double c[3] = { centre(rng), centre(rng), centre(rng) };
    bspline->Interpolate(c, &expected);
    worst[2] = std::max(worst[2], std::abs(cubicBSpline->Evaluate(c) - expected));
  }
  std::printf("vs vtkImageInterpolator: trilinear %.3g, catmull-rom %.3g, b-spline (centre) %.3g\n",
    worst[0], worst[1], worst[2]);
  // vtkImageInterpolator agrees to single precision (its weights are floats).
  BCC_CHECK(worst[0] < 1e-5);
  BCC_CHECK(worst[1] < 1e-5);
  BCC_CHECK(worst[2] < 1e-5);
  ml->Delete();
}

void TestPoliciesAndNaN()
{
  const int e[6] = { 0, 9, 0, 9, 0, 9 };
  const double o[3] = { 0, 0, 0 }, h[3] = { 1, 1, 1 };
  auto image = MakeCC(e, o, h, Linear);
  const double beyond[3] = { 11.5, 4.25, 3.5 }, onFace[3] = { 9.0, 4.25, 3.5 };
  const double inOuterCell[3] = { 8.5, 4.25, 3.5 };
  for (int method : Methods)
  {
    auto interpolator = NewCartesian(method, image);
    interpolator->SetOutOfDomainPolicyToClamp();
    double v, g[3];
    interpolator->EvaluateWithGradient(beyond, v, g);
    BCC_CHECK(std::abs(v - interpolator->Evaluate(onFace)) < 1e-12 ||
      method == vtkBCCCartesianInterpolator::CATMULL_ROM);
    BCC_CHECK(std::abs(g[0]) < 1e-12); // flat beyond the clamp
    interpolator->SetOutOfDomainPolicyToConstant();
    interpolator->SetOutOfDomainValue(-7.0);
    BCC_CHECK(interpolator->Evaluate(beyond) == -7.0);
    BCC_CHECK(std::abs(interpolator->Evaluate(onFace) - Linear(onFace)) < 1e-9);
    interpolator->SetOutOfDomainPolicyToNaN();
    BCC_CHECK(std::isnan(interpolator->Evaluate(beyond)));
    BCC_CHECK(std::abs(interpolator->Evaluate(onFace) - Linear(onFace)) < 1e-9);
    // Catmull-Rom needs a sample beyond the volume in the outermost cell.
    const bool needsOutside = method == vtkBCCCartesianInterpolator::CATMULL_ROM;
    BCC_CHECK(std::isnan(interpolator->Evaluate(inOuterCell)) == needsOutside);
    const double nanPoint[3] = { std::numeric_limits<double>::quiet_NaN(), 1, 1 };
    BCC_CHECK(std::isnan(interpolator->Evaluate(nanPoint)));
  }

  // A NaN sample reaches only points within the support radius.
  auto holed = MakeCC(e, o, h, Linear);
  const int centre[3] = { 4, 5, 4 };
  holed->GetPointData()->GetScalars()->SetComponent(holed->ComputePointId(const_cast<int*>(centre)), 0,
    std::numeric_limits<double>::quiet_NaN());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> inside(0.0, 9.0);
  for (int method : Methods)
  {
    auto interpolator = NewCartesian(method, holed);
    const double radius = interpolator->GetSupportRadius();
    int farNaN = 0, nearNaN = 0, near = 0;
    for (int n = 0; n < 3000; ++n)
    {
      const double x[3] = { inside(rng), inside(rng), inside(rng) };
      const double d = std::sqrt((x[0] - 4) * (x[0] - 4) + (x[1] - 5) * (x[1] - 5) + (x[2] - 4) * (x[2] - 4));
      const bool isNaN = std::isnan(interpolator->Evaluate(x));
      if (d > radius)
      {
        farNaN += isNaN;
      }
      // Within half a cell of the sample every scheme uses it.
      if (std::abs(x[0] - 4) < 0.5 && std::abs(x[1] - 5) < 0.5 && std::abs(x[2] - 4) < 0.5)
      {
        ++near;
        nearNaN += isNaN;
      }
    }
    std::printf("%s NaN locality: radius %g, NaN beyond it %d, near %d/%d\n",
      interpolator->GetSchemeName(), radius, farNaN, nearNaN, near);
    BCC_CHECK(farNaN == 0);
    BCC_CHECK(nearNaN == near);
    const double atSample[3] = { 5, 5, 4 }; // a neighbour sample: exact, NaN unread
    BCC_CHECK(method == vtkBCCCartesianInterpolator::CUBIC_BSPLINE ||
      std::abs(interpolator->Evaluate(atSample) - Linear(atSample)) < 1e-12);
  }
  auto bspline = NewCartesian(vtkBCCCartesianInterpolator::CUBIC_BSPLINE, holed);
  BCC_CHECK(std::isinf(bspline->GetSupportRadius()));
}

void TestGradientsAndMarschnerLobb()
{
  vtkBCCAnalyticField* ml = vtkBCCAnalyticField::New();
  ml->SetFieldTypeToMarschnerLobb();
  const int e[6] = { 0, 63, 0, 63, 0, 63 };
  const double o[3] = { -1, -1, -1 }, h[3] = { 2.0 / 63, 2.0 / 63, 2.0 / 63 };
  auto image = MakeCC(e, o, h, [ml](const double* x) { return ml->Evaluate(x); });
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> unit(-0.9, 0.9);
  std::vector<double> xyz(30000), truth(10000);
  for (int n = 0; n < 10000; ++n)
  {
    for (int a = 0; a < 3; ++a)
    {
      xyz[3 * n + a] = unit(rng);
    }
    truth[n] = ml->Evaluate(&xyz[3 * n]);
  }
  const double bounds[3] = { 0.03, 0.012, 0.012 }; // trilinear, b-spline, catmull-rom
  for (int m = 0; m < 3; ++m)
  {
    auto interpolator = NewCartesian(Methods[m], image);
    std::vector<double> values(10000), gradients(30000);
    interpolator->EvaluateBatch(10000, xyz.data(), values.data(), gradients.data());
    double sum = 0.0, worstGradient = 0.0;
    for (int n = 0; n < 10000; ++n)
    {
      sum += (values[n] - truth[n]) * (values[n] - truth[n]);
      // Gradient against central differences of the reconstruction.
      if (n < 500 && Methods[m] != vtkBCCCartesianInterpolator::TRILINEAR)
      {
        for (int a = 0; a < 3; ++a)
        {
          double xp[3] = { xyz[3 * n], xyz[3 * n + 1], xyz[3 * n + 2] }, xm[3] = { xp[0], xp[1], xp[2] };
          xp[a] += 1e-6;
          xm[a] -= 1e-6;
          const double fd = (interpolator->Evaluate(xp) - interpolator->Evaluate(xm)) / 2e-6;
          worstGradient = std::max(worstGradient, std::abs(fd - gradients[3 * n + a]));
        }
      }
    }
    const double rms = std::sqrt(sum / 10000);
    std::printf("%s Marschner-Lobb CC 64^3 RMS error %.5f (bound %g); gradient vs finite "
                "differences %.3g\n",
      interpolator->GetSchemeName(), rms, bounds[m], worstGradient);
    BCC_CHECK(rms < bounds[m]);
    BCC_CHECK(worstGradient < 1e-5);
  }
  ml->Delete();
}

void TestFactory()
{
  vtkObject::GlobalWarningDisplayOff(); // schemes not in this build report an error
  for (int s = 0; s < vtkBCCInterpolatorFactory::GetNumberOfSchemes(); ++s)
  {
    const char* name = vtkBCCInterpolatorFactory::GetSchemeName(s);
    BCC_CHECK(name != nullptr);
    BCC_CHECK(vtkBCCInterpolatorFactory::GetSchemeFromName(name) == s);
    vtkBCCInterpolator* interpolator = vtkBCCInterpolatorFactory::New(s);
    std::printf("factory %2d %-30s %s\n", s, name, interpolator ? "available" : "not available");
    if (interpolator)
    {
      BCC_CHECK(std::string(interpolator->GetSchemeName()) == name);
      BCC_CHECK(interpolator->GetRequiresBCC() == vtkBCCInterpolatorFactory::IsBCCScheme(s));
      BCC_CHECK(vtkBCCInterpolatorFactory::GetScheme(interpolator) == s);
      vtkBCCInterpolator* like = vtkBCCInterpolatorFactory::NewLike(interpolator);
      BCC_CHECK(like && vtkBCCInterpolatorFactory::GetScheme(like) == s);
      if (like)
      {
        like->Delete();
      }
      interpolator->Delete();
    }
  }
  // Former names stay accepted by name and are never returned.
  BCC_CHECK(vtkBCCInterpolatorFactory::GetNumberOfAliases() == 1);
  BCC_CHECK(std::string(vtkBCCInterpolatorFactory::GetAlias(0)) == "alternative-sheared-trilinear");
  BCC_CHECK(vtkBCCInterpolatorFactory::GetAliasScheme(0) ==
    vtkBCCInterpolatorFactory::ALTERNATING_SHEARED_TRILINEAR);
  BCC_CHECK(vtkBCCInterpolatorFactory::GetSchemeFromName("alternative-sheared-trilinear") ==
    vtkBCCInterpolatorFactory::ALTERNATING_SHEARED_TRILINEAR);
  BCC_CHECK(vtkBCCInterpolatorFactory::ALTERNATIVE_SHEARED_TRILINEAR ==
    vtkBCCInterpolatorFactory::ALTERNATING_SHEARED_TRILINEAR);
  vtkBCCInterpolator* aliased = vtkBCCInterpolatorFactory::NewByName("alternative-sheared-trilinear");
  BCC_CHECK(aliased && std::string(aliased->GetSchemeName()) == "alternating-sheared-trilinear");
  if (aliased)
  {
    aliased->Delete();
  }
  BCC_CHECK(vtkBCCInterpolatorFactory::GetAlias(1) == nullptr &&
    vtkBCCInterpolatorFactory::GetAliasScheme(-1) == -1);
  BCC_CHECK(vtkBCCInterpolatorFactory::GetScheme(nullptr) == -1);
  vtkObject::GlobalWarningDisplayOn();
  BCC_CHECK(vtkBCCInterpolatorFactory::GetSchemeName(-1) == nullptr);
  BCC_CHECK(vtkBCCInterpolatorFactory::GetSchemeName(vtkBCCInterpolatorFactory::NUMBER_OF_SCHEMES) == nullptr);
  BCC_CHECK(!vtkBCCInterpolatorFactory::IsBCCScheme(vtkBCCInterpolatorFactory::CC_TRILINEAR));
  BCC_CHECK(vtkBCCInterpolatorFactory::IsBCCScheme(vtkBCCInterpolatorFactory::BARYCENTRIC));
  vtkObject::GlobalWarningDisplayOff();
  BCC_CHECK(vtkBCCInterpolatorFactory::New(99) == nullptr);
  BCC_CHECK(vtkBCCInterpolatorFactory::NewByName("no-such-scheme") == nullptr);
  BCC_CHECK(vtkBCCInterpolatorFactory::NewByName(nullptr) == nullptr);
  vtkObject::GlobalWarningDisplayOn();
  vtkBCCInterpolator* catmullRom = vtkBCCInterpolatorFactory::NewByName("cc-catmull-rom");
  BCC_CHECK(catmullRom && !catmullRom->GetRequiresBCC());
  if (catmullRom)
  {
    catmullRom->Delete();
  }
}

void TestProbe()
{
  const int e[6] = { -2, 8, -1, 9, -3, 14 };
  const double o[3] = { -0.4, 0.3, -0.2 }, s[3] = { 0.25, 0.25, 0.125 };
  auto volume = MakeBCC(e, o, s, Linear);
  bcc::Geometry g;
  bcc::Extent box;
  volume->GetLatticeGeometry(g);
  volume->GetLatticeExtent(box);
  double b[6];
  box.Bounds(g, b);

  auto points = vtkSmartPointer<vtkPoints>::New();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-0.2, 1.2);
  for (int n = 0; n < 2000; ++n)
  {
    points->InsertNextPoint(b[0] + unit(rng) * (b[1] - b[0]), b[2] + unit(rng) * (b[3] - b[2]),
      b[4] + unit(rng) * (b[5] - b[4]));
  }
  auto probe = vtkSmartPointer<vtkPolyData>::New();
  probe->SetPoints(points);
  auto extra = vtkSmartPointer<vtkDoubleArray>::New();
  extra->SetName("Passed");
  extra->SetNumberOfTuples(2000);
  extra->FillValue(3.0);
  probe->GetPointData()->AddArray(extra);

  auto filter = vtkSmartPointer<vtkBCCProbeFilter>::New();
  filter->SetInputData(probe);
  filter->SetSourceData(volume);
  filter->SetScheme(vtkBCCInterpolatorFactory::BARYCENTRIC);
  filter->SetOutOfDomainPolicy(vtkBCCInterpolator::OUT_OF_DOMAIN_NAN);
  filter->ComputeGradientsOn();
  filter->Update();
  vtkDataSet* out = vtkDataSet::SafeDownCast(filter->GetOutput());
  BCC_CHECK(out && out->GetNumberOfPoints() == 2000);
  vtkDataArray* values = out->GetPointData()->GetArray("f");
  vtkDataArray* mask = out->GetPointData()->GetArray("vtkValidPointMask");
  vtkDataArray* gradient = out->GetPointData()->GetArray("Gradient");
  BCC_CHECK(values && mask && gradient && out->GetPointData()->GetArray("Passed"));
  BCC_CHECK(out->GetPointData()->GetScalars() == values);
  vtkBCCInterpolator* direct = vtkBCCInterpolatorFactory::New(vtkBCCInterpolatorFactory::BARYCENTRIC);
  if (values && mask && gradient && direct)
  {
    direct->SetOutOfDomainPolicyToNaN();
    direct->Initialize(volume);
    int mismatches = 0, valid = 0, exactInterior = 0, interior = 0;
    for (vtkIdType id = 0; id < 2000; ++id)
    {
      double x[3];
      out->GetPoint(id, x);
      const bool inside = x[0] >= b[0] && x[0] <= b[1] && x[1] >= b[2] && x[1] <= b[3] &&
        x[2] >= b[4] && x[2] <= b[5];
      valid += inside;
      mismatches += (mask->GetComponent(id, 0) == 1.0) != inside;
      const double expected = direct->Evaluate(x), got = values->GetComponent(id, 0);
      mismatches += !((std::isnan(expected) && std::isnan(got)) || expected == got);
      if (!std::isnan(got))
      {
        ++interior;
        exactInterior += std::abs(got - Linear(x)) < 1e-9 &&
          std::abs(gradient->GetComponent(id, 0) - 0.7) < 1e-8;
      }
    }
    std::printf("probe: %d valid of 2000, %d reconstructed, %d mismatches\n", valid, interior, mismatches);
    BCC_CHECK(mismatches == 0);
    BCC_CHECK(valid > 500 && valid < 2000);
    BCC_CHECK(interior > 300 && exactInterior == interior);
  }
  if (direct)
  {
    direct->Delete();
  }

  // The lattice must fit the scheme.
  ErrorCounter errors;
  errors.Watch(filter);
  filter->SetScheme(vtkBCCInterpolatorFactory::CC_TRILINEAR);
  filter->Update();
  BCC_CHECK(errors.Count > 0);
  const int ce[6] = { 0, 4, 0, 4, 0, 4 };
  const double co[3] = { 0, 0, 0 }, ch[3] = { 0.25, 0.25, 0.25 };
  auto cartesian = MakeCC(ce, co, ch, Linear);
  filter->SetSourceData(cartesian);
  filter->SetScheme(vtkBCCInterpolatorFactory::BARYCENTRIC);
  errors.Count = 0;
  filter->Update();
  BCC_CHECK(errors.Count > 0);
  filter->SetScheme(99);
  errors.Count = 0;
  filter->Update();
  BCC_CHECK(errors.Count > 0);
  // A Cartesian source with a Cartesian scheme, through SetInterpolator.
  auto catmullRom = vtkSmartPointer<vtkBCCCartesianInterpolator>::New();
  catmullRom->SetInterpolationModeToCatmullRom();
  filter->SetInterpolator(catmullRom);
  errors.Count = 0;
  filter->Update();
  BCC_CHECK(errors.Count == 0);
  vtkDataArray* ccValues = vtkDataSet::SafeDownCast(filter->GetOutput())->GetPointData()->GetScalars();
  BCC_CHECK(ccValues && ccValues->GetNumberOfTuples() == 2000);
}

void TestResampleWithScheme()
{
  const int e[6] = { 0, 10, 0, 10, 0, 21 };
  const double o[3] = { -1, -1, -1 }, s[3] = { 0.2, 0.2, 0.1 };
  auto volume = MakeBCC(e, o, s, Linear);
  auto resample = vtkSmartPointer<vtkBCCResampleToCartesian>::New();
  resample->SetInputData(volume);
  resample->SetOutputScalarTypeToDouble();
  resample->SetScheme(vtkBCCInterpolatorFactory::BARYCENTRIC);
  resample->Update();
  vtkImageData* out = resample->GetOutput();
  vtkDataArray* values = out->GetPointData()->GetScalars();
  BCC_CHECK(values && values->GetNumberOfTuples() == out->GetNumberOfPoints());
  bcc::Geometry g;
  bcc::Extent box;
  volume->GetLatticeGeometry(g);
  volume->GetLatticeExtent(box);
  double b[6];
  box.Bounds(g, b);
  double worst = 0.0;
  int interior = 0;
  for (vtkIdType id = 0; values && id < out->GetNumberOfPoints(); ++id)
  {
    double x[3];
    out->GetPoint(id, x);
    // Inside the union of the tetrahedra (half a sample from the bounds).
    if (x[0] > b[0] + 0.1 && x[0] < b[1] - 0.1 && x[1] > b[2] + 0.1 && x[1] < b[3] - 0.1 &&
      x[2] > b[4] + 0.1 && x[2] < b[5] - 0.1)
    {
      ++interior;
      worst = std::max(worst, std::abs(values->GetComponent(id, 0) - Linear(x)));
    }
  }
  std::printf("resample with barycentric scheme: %d interior points, max |error| %.3g\n", interior, worst);
  BCC_CHECK(interior > 100 && worst < 1e-9);
  // A Cartesian scheme cannot read a BCC volume.
  ErrorCounter errors;
  errors.Watch(resample);
  resample->SetScheme(vtkBCCInterpolatorFactory::CC_TRILINEAR);
  resample->Update();
  BCC_CHECK(errors.Count > 0);
}
}

int TestBCCCartesianAndProbe(int, char*[])
{
  TestLinearPrecisionAndSamples();
  TestAgainstVTK();
  TestPoliciesAndNaN();
  TestGradientsAndMarschnerLobb();
  TestFactory();
  TestProbe();
  TestResampleWithScheme();
  return bcctest::Finish("TestBCCCartesianAndProbe");
}

int main(int argc, char* argv[])
{
  return TestBCCCartesianAndProbe(argc, argv);
}
