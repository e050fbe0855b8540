// Tests the nearest-sample, plane-stack and cell schemes (thesis 3.1-3.4)
// through the vtkBCCInterpolator interface (vtkBCCImageInterpolator in the
// modes NEAREST, BILINEAR, SIMPLIFIED_TRILINEAR, BILINEAR_SPATIAL,
// BARYCENTRIC, TRILINEAR_2 and TRILINEAR_6) on volumes from
// vtkBCCAnalyticSource: properties, refusal
// of Cartesian volumes, exactness on linear fields (negative origin; wherever
// the NaN policy leaves a value), interpolation of the samples, gradients
// against central differences and exact on linear fields, a NaN sample
// affecting only points within the support radius, the out-of-domain
// policies, deterministic view-direction ties, batch = single evaluation,
// and the RMS / max error on Marschner-Lobb BCC 45x45x90 at 10^4 random points
// in [-0.9, 0.9]^3 below a bound per scheme (printed).
#include "BCCTestUtilities.h"

#include "vtkBCCAnalyticField.h"
#include "vtkBCCAnalyticSource.h"
#include "vtkBCCImageData.h"
#include "vtkBCCImageInterpolator.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
class ErrorCounter : public vtkCommand
{
public:
  static ErrorCounter* New() { return new ErrorCounter; }
  void Execute(vtkObject*, unsigned long, void*) override { ++this->Count; }
  int Count = 0;
};

struct SchemeCase
{
  const char* Name;
  int Mode; // vtkBCCImageInterpolator::InterpolationModes
  bool Interpolating;
  bool Linear;
  bool ViewDependent;
  double RmsBound; // Marschner-Lobb 45x45x90, 10^4 points in [-0.9, 0.9]^3
};

const SchemeCase Cases[] = {
  { "nearest", vtkBCCImageInterpolator::NEAREST, true, false, false, 0.045 },
  { "bilinear", vtkBCCImageInterpolator::BILINEAR, true, false, true, 0.036 },
  { "simplified-trilinear", vtkBCCImageInterpolator::SIMPLIFIED_TRILINEAR, true, false, true,
    0.040 },
  { "bilinear-spatial", vtkBCCImageInterpolator::BILINEAR_SPATIAL, true, true, true, 0.034 },
  { "barycentric", vtkBCCImageInterpolator::BARYCENTRIC, true, true, false, 0.021 },
  { "trilinear-2", vtkBCCImageInterpolator::TRILINEAR_2, true, true, false, 0.023 },
  { "trilinear-6", vtkBCCImageInterpolator::TRILINEAR_6, true, true, false, 0.029 },
};

vtkSmartPointer<vtkBCCImageInterpolator> Make(int mode)
{
  auto interpolator = vtkSmartPointer<vtkBCCImageInterpolator>::New();
  interpolator->SetInterpolationMode(mode);
  return interpolator;
}

vtkSmartPointer<vtkImageData> Source(int fieldType, const double bounds[6], const int dims[3],
  int lattice = vtkBCCAnalyticSource::BCC)
{
  vtkNew<vtkBCCAnalyticSource> source;
  source->SetFieldType(fieldType);
  source->GetField()->SetLinearCoefficients(0.7, -1.3, 2.1, 0.4);
  source->SetBounds(bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]);
  source->SetDimensions(dims[0], dims[1], dims[2]);
  source->SetLattice(lattice);
  source->SetOutputScalarTypeToDouble();
  source->Update();
  vtkSmartPointer<vtkImageData> image = vtkImageData::SafeDownCast(source->GetOutputDataObject(0));
  return image;
}

double LinearField(const double x[3])
{
  return 0.7 * x[0] - 1.3 * x[1] + 2.1 * x[2] + 0.4;
}

void TestProperties(const SchemeCase& c)
{
  auto scheme = Make(c.Mode);
  BCC_CHECK(std::strcmp(scheme->GetSchemeName(), c.Name) == 0);
  BCC_CHECK(scheme->GetIsInterpolating() == c.Interpolating);
  BCC_CHECK(scheme->GetHasLinearPrecision() == c.Linear);
  BCC_CHECK(scheme->GetIsViewDependent() == c.ViewDependent);
  BCC_CHECK(scheme->GetRequiresBCC());
  BCC_CHECK(scheme->GetSupportRadius() > 0.0);
  BCC_CHECK(std::isnan(scheme->Evaluate(0.0, 0.0, 0.0))); // before Initialize
  std::ostringstream os;
  scheme->Print(os);
  BCC_CHECK(os.str().find("SupportRadius") != std::string::npos);

  // A Cartesian volume and a non-image are refused with an error.
  vtkNew<ErrorCounter> errors;
  scheme->AddObserver(vtkCommand::ErrorEvent, errors);
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const int dims[3] = { 8, 8, 8 };
  BCC_CHECK(!scheme->Initialize(
    Source(vtkBCCAnalyticField::SPHERE, bounds, dims, vtkBCCAnalyticSource::CARTESIAN)));
  BCC_CHECK(!scheme->Initialize(nullptr));
  BCC_CHECK(errors->Count == 2);
}

// Linear fields on a volume with negative origin: exact (1e-6 relative) where
// the support is inside the volume (linear-precision schemes), and under the
// NaN policy wherever a value is defined; at every sample (all schemes).
void TestLinear(const SchemeCase& c)
{
  const double bounds[6] = { -3.0, -1.0, -2.5, -0.5, -1.75, 0.25 };
  const int dims[3] = { 9, 9, 18 };
  auto image = Source(vtkBCCAnalyticField::LINEAR, bounds, dims);
  auto scheme = Make(c.Mode);
  BCC_CHECK(scheme->Initialize(image));
  const double r = scheme->GetSupportRadius();
  std::mt19937 rng(1);
  const int n = 5000;
  std::vector<double> xyz(3 * n), values(n), gradients(3 * n);
  for (int i = 0; i < n; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      std::uniform_real_distribution<double> u(bounds[2 * a] + r, bounds[2 * a + 1] - r);
      xyz[3 * i + a] = u(rng);
    }
  }
  if (c.Linear)
  {
    scheme->EvaluateBatch(n, xyz.data(), values.data(), gradients.data());
    int bad = 0;
    for (int i = 0; i < n; ++i)
    {
      const double truth = LinearField(&xyz[3 * i]);
      bad += !(std::abs(values[i] - truth) <= 1e-6 * (1.0 + std::abs(truth)));
      bad += !(std::abs(gradients[3 * i] - 0.7) <= 1e-6 &&
        std::abs(gradients[3 * i + 1] + 1.3) <= 1e-6 && std::abs(gradients[3 * i + 2] - 2.1) <= 1e-6);
    }
    BCC_CHECK(bad == 0);
    // Everywhere in the domain: under the NaN policy every defined value is exact.
    scheme->SetOutOfDomainPolicyToNaN();
    std::uniform_real_distribution<double> ux(bounds[0], bounds[1]), uy(bounds[2], bounds[3]),
      uz(bounds[4], bounds[5]);
    int defined = 0;
    bad = 0;
    for (int i = 0; i < n; ++i)
    {
      const double x[3] = { ux(rng), uy(rng), uz(rng) };
      const double v = scheme->Evaluate(x);
      if (std::isfinite(v))
      {
        ++defined;
        bad += !(std::abs(v - LinearField(x)) <= 1e-6 * (1.0 + std::abs(LinearField(x))));
      }
    }
    BCC_CHECK(bad == 0 && defined > n / 4);
    scheme->SetOutOfDomainPolicyToClamp();
  }
  // Every sample (all schemes are interpolating).
  int bad = 0;
  vtkDataArray* scalars = image->GetPointData()->GetScalars();
  for (vtkIdType id = 0; id < image->GetNumberOfPoints(); ++id)
  {
    double x[3];
    image->GetPoint(id, x);
    const double v = scalars->GetTuple1(id);
    bad += !(std::abs(scheme->Evaluate(x) - v) <= 1e-12 * (1.0 + std::abs(v)));
  }
  BCC_CHECK(bad == 0);
}

// Gradients of the reconstruction against central differences of Evaluate
// (where one-sided differences agree), and batch = single evaluation; the RMS
// and max error on Marschner-Lobb.
void TestMarschnerLobb(const SchemeCase& c)
{
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const int dims[3] = { 45, 45, 90 };
  auto image = Source(vtkBCCAnalyticField::MARSCHNER_LOBB, bounds, dims);
  vtkNew<vtkBCCAnalyticField> field;
  field->SetFieldTypeToMarschnerLobb();
  auto scheme = Make(c.Mode);
  scheme->SetViewDirection(0.3, -0.2, 1.0);
  BCC_CHECK(scheme->Initialize(image));
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  const int n = 10000;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < n; ++i)
  {
    points->InsertNextPoint(u(rng), u(rng), u(rng));
  }
  vtkNew<vtkDoubleArray> values;
  vtkNew<vtkDoubleArray> gradients;
  scheme->EvaluatePoints(points, values, gradients);
  double sum2 = 0.0, worst = 0.0;
  int mismatch = 0, tested = 0, badGradient = 0;
  for (int i = 0; i < n; ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    const double e = values->GetValue(i) - field->Evaluate(x);
    sum2 += e * e;
    worst = std::max(worst, std::abs(e));
    double v, g[3];
    scheme->EvaluateWithGradient(x, v, g);
    mismatch += v != values->GetValue(i) || g[0] != gradients->GetComponent(i, 0);
    if (i % 10 == 0)
    {
      const double h = 1e-7;
      bool smooth = true;
      double central[3];
      for (int a = 0; a < 3; ++a)
      {
        double xp[3] = { x[0], x[1], x[2] }, xm[3] = { x[0], x[1], x[2] };
        xp[a] += h;
        xm[a] -= h;
        const double fp = scheme->Evaluate(xp), fm = scheme->Evaluate(xm);
        smooth = smooth && std::abs((fp - v) - (v - fm)) <= 1e-9;
        central[a] = (fp - fm) / (2 * h);
      }
      if (smooth)
      {
        ++tested;
        for (int a = 0; a < 3; ++a)
        {
          badGradient += !(std::abs(g[a] - central[a]) <= 1e-4 * (1.0 + std::abs(central[a])));
        }
      }
    }
  }
  const double rms = std::sqrt(sum2 / n);
  std::printf("Marschner-Lobb 45x45x90, 1e4 points in [-0.9,0.9]^3: %-21s RMS %.5f max %.5f "
              "(bound %.3f), support radius %.4f\n",
    c.Name, rms, worst, c.RmsBound, scheme->GetSupportRadius());
  BCC_CHECK(rms < c.RmsBound);
  BCC_CHECK(mismatch == 0);
  BCC_CHECK(badGradient == 0 && tested >= 900);
}

// A NaN sample inside the volume: only points within GetSupportRadius() of it
// become NaN (at the boundary, CLAMP would repeat it outwards).
void TestNaNSample(const SchemeCase& c)
{
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const int dims[3] = { 12, 12, 24 };
  auto image = Source(vtkBCCAnalyticField::SPHERE, bounds, dims);
  const vtkIdType bad = 6 + 12 * (6 + 12 * 12); // sample (6, 6, 12), away from the boundary
  image->GetPointData()->GetScalars()->SetTuple1(bad, std::numeric_limits<double>::quiet_NaN());
  double p[3];
  image->GetPoint(bad, p);
  auto scheme = Make(c.Mode);
  scheme->SetViewDirection(1.0, 0.2, 0.1);
  BCC_CHECK(scheme->Initialize(image));
  const double r = scheme->GetSupportRadius();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.5 * r, 2.5 * r);
  int violations = 0, affected = 0;
  for (int i = 0; i < 20000; ++i)
  {
    const double x[3] = { p[0] + u(rng), p[1] + u(rng), p[2] + u(rng) };
    if (std::isnan(scheme->Evaluate(x)))
    {
      ++affected;
      const double d = std::sqrt(
        (x[0] - p[0]) * (x[0] - p[0]) + (x[1] - p[1]) * (x[1] - p[1]) + (x[2] - p[2]) * (x[2] - p[2]));
      violations += d > r * (1.0 + 1e-12);
    }
  }
  if (violations || !affected)
  {
    std::printf("NaN sample %s: %d of %d affected points beyond %g\n", c.Name, violations, affected, r);
  }
  BCC_CHECK(violations == 0 && affected > 0);
  BCC_CHECK(std::isnan(scheme->Evaluate(p)));
}

// Out-of-domain policies through the VTK properties.
void TestPolicies(const SchemeCase& c)
{
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const int dims[3] = { 8, 8, 16 };
  auto scheme = Make(c.Mode);
  BCC_CHECK(scheme->Initialize(Source(vtkBCCAnalyticField::SPHERE, bounds, dims)));
  const double far[3] = { 9.0, -7.0, 11.0 };
  scheme->SetOutOfDomainPolicyToConstant();
  scheme->SetOutOfDomainValue(-4.5);
  BCC_CHECK(scheme->Evaluate(far) == -4.5);
  scheme->SetOutOfDomainPolicyToNaN();
  BCC_CHECK(std::isnan(scheme->Evaluate(far)));
  BCC_CHECK(std::isfinite(scheme->Evaluate(0.05, -0.1, 0.02)));
  scheme->SetOutOfDomainPolicyToClamp();
  BCC_CHECK(std::isfinite(scheme->Evaluate(far)));
  const double nanPoint[3] = { std::nan(""), 0.0, 0.0 };
  BCC_CHECK(std::isnan(scheme->Evaluate(nanPoint)));
}

void TestViewTies()
{
  auto bilinear = Make(vtkBCCImageInterpolator::BILINEAR);
  BCC_CHECK(bilinear->GetPlaneStackAxis() == 2);
  bilinear->SetViewDirection(1.0, 1.0, 0.0);
  BCC_CHECK(bilinear->GetPlaneStackAxis() == 0);
  bilinear->SetViewDirection(0.0, -1.0, 1.0);
  BCC_CHECK(bilinear->GetPlaneStackAxis() == 1);
  bilinear->SetViewDirection(-1.0, 1.0, -1.0);
  BCC_CHECK(bilinear->GetPlaneStackAxis() == 0);
  auto spatial = Make(vtkBCCImageInterpolator::BILINEAR_SPATIAL);
  spatial->SetViewDirection(0.5, 0.5, 0.5);
  BCC_CHECK(spatial->GetPlaneStackAxis() == 0);
  auto simplified = Make(vtkBCCImageInterpolator::SIMPLIFIED_TRILINEAR);
  simplified->SetViewDirection(0.0, 0.7, -0.7);
  BCC_CHECK(simplified->GetPlaneStackAxis() == 1);
  // u = z (-0.7 * 0.7 < 0), v = x (0: a tie, +1)
  BCC_CHECK(simplified->GetShearDirections()[0] == -1 && simplified->GetShearDirections()[1] == 1);

  // The tie gives the same values as the axis it picks.
  const double bounds[6] = { -1, 1, -1, 1, -1, 1 };
  const int dims[3] = { 10, 10, 20 };
  auto image = Source(vtkBCCAnalyticField::MARSCHNER_LOBB, bounds, dims);
  auto xAxis = Make(vtkBCCImageInterpolator::BILINEAR);
  xAxis->SetViewDirection(1.0, 0.0, 0.0);
  bilinear->SetViewDirection(1.0, -1.0, 0.0);
  BCC_CHECK(bilinear->Initialize(image) && xAxis->Initialize(image));
  const double x[3] = { 0.13, -0.27, 0.31 };
  BCC_CHECK(bilinear->Evaluate(x) == xAxis->Evaluate(x));

  auto tri = Make(vtkBCCImageInterpolator::TRILINEAR_6);
  vtkNew<ErrorCounter> errors;
  tri->AddObserver(vtkCommand::ErrorEvent, errors);
  tri->SetInterpolationMode(vtkBCCImageInterpolator::NUMBER_OF_INTERPOLATION_MODES);
  BCC_CHECK(
    errors->Count == 1 && tri->GetInterpolationMode() == vtkBCCImageInterpolator::TRILINEAR_6);
  tri->SetInterpolationMode(vtkBCCImageInterpolator::TRILINEAR_2);
  BCC_CHECK(tri->GetInterpolationMode() == vtkBCCImageInterpolator::TRILINEAR_2 &&
    std::strcmp(tri->GetSchemeName(), "trilinear-2") == 0);
}
}

int main(int, char*[])
{
  for (const SchemeCase& c : Cases)
  {
    TestProperties(c);
    TestLinear(c);
    TestMarschnerLobb(c);
    TestNaNSample(c);
    TestPolicies(c);
  }
  TestViewTies();
  return bcctest::Finish("TestBCCPlaneAndCellSchemes");
}
