// vtkBCCTwoLatticeBSplineInterpolator from C++: the factory entry, linear
// precision with values and gradients over the whole sample bounds of a
// volume with odd extents starting at an odd plane, the regularised solve's
// bookkeeping, refused regularisations and volumes (with an ErrorEvent each),
// the out-of-domain policies beyond the bounds and the documented global
// effect of a NaN sample. The deeper cases (cubic precision, sample misfit,
// continuity, plane-wave error against the CC cubic B-spline) are in
// Testing/Core/TestTwoLatticeBSpline.cxx and
// Testing/Python/test_two_lattice_bspline.py.
#include "BCCTestUtilities.h"

#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCTwoLatticeBSplineInterpolator.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkNew.h"

#include <cmath>
#include <limits>
#include <random>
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

double Linear(const double* x)
{
  return 0.7 * x[0] - 1.3 * x[1] + 0.4 * x[2] + 2.0;
}

double Wave(const double* x)
{
  return std::cos(2.1 * x[0] - 1.4 * x[1] + 0.9 * x[2] + 0.3);
}
}

int TestBCCTwoLatticeBSpline(int, char*[])
{
  // Factory.
  const int scheme = vtkBCCInterpolatorFactory::TWO_LATTICE_CUBIC_BSPLINE;
  BCC_CHECK(vtkBCCInterpolatorFactory::GetSchemeFromName("two-lattice-cubic-bspline") == scheme);
  BCC_CHECK(vtkBCCInterpolatorFactory::IsBCCScheme(scheme));
  vtkSmartPointer<vtkBCCInterpolator> made =
    vtkSmartPointer<vtkBCCInterpolator>::Take(vtkBCCInterpolatorFactory::New(scheme));
  BCC_CHECK(vtkBCCTwoLatticeBSplineInterpolator::SafeDownCast(made) != nullptr);
  BCC_CHECK(vtkBCCInterpolatorFactory::GetScheme(made) == scheme);
  BCC_CHECK(!made->GetIsInterpolating() && made->GetHasLinearPrecision());
  BCC_CHECK(std::isinf(made->GetSupportRadius()));

  // Linear precision everywhere in the bounds, odd extents, first plane odd.
  const int extent[6] = { 1, 7, 0, 8, 3, 15 };
  const double origin[3] = { -0.3, 0.2, 0.1 };
  const double spacing[3] = { 0.2, 0.2, 0.1 };
  auto linear = bcctest::MakeSampledVolume<vtkBCCImageData>(extent, origin, spacing, Linear);
  vtkNew<vtkBCCTwoLatticeBSplineInterpolator> spline;
  BCC_CHECK(spline->GetRegularization() == 0.03);
  BCC_CHECK(spline->Initialize(linear));
  double bounds[6];
  linear->GetBounds(bounds);
  std::mt19937 rng(5);
  const vtkIdType n = 500;
  std::vector<double> xyz(3 * n), values(n), gradients(3 * n);
  for (vtkIdType p = 0; p < n; ++p)
  {
    for (int a = 0; a < 3; ++a)
    {
      std::uniform_real_distribution<double> u(bounds[2 * a], bounds[2 * a + 1]);
      xyz[3 * p + a] = p < 8 ? bounds[2 * a + ((p >> a) & 1)] : u(rng); // corners first
    }
  }
  spline->EvaluateBatch(n, xyz.data(), values.data(), gradients.data());
  double worst = 0.0, worstGradient = 0.0;
  for (vtkIdType p = 0; p < n; ++p)
  {
    worst = std::max(worst, std::abs(values[p] - Linear(&xyz[3 * p])));
    worstGradient = std::max({ worstGradient, std::abs(gradients[3 * p] - 0.7),
      std::abs(gradients[3 * p + 1] + 1.3), std::abs(gradients[3 * p + 2] - 0.4) });
  }
  BCC_CHECK(worst < 1e-10);
  BCC_CHECK(worstGradient < 1e-9);

  // A smooth non-linear field: solved; a new regularization recomputes.
  const int waveExtent[6] = { 0, 11, 0, 11, 0, 23 };
  const double waveSpacing[3] = { 0.15, 0.15, 0.075 };
  const double waveOrigin[3] = { -0.8, -0.8, -0.8 };
  auto wave =
    bcctest::MakeSampledVolume<vtkBCCImageData>(waveExtent, waveOrigin, waveSpacing, Wave);
  BCC_CHECK(spline->Initialize(wave));
  const double centre[3] = { 0.0, 0.0, 0.0 };
  const double before = spline->Evaluate(centre);
  spline->SetRegularization(0.1); // recomputes: more smoothing
  BCC_CHECK(spline->Evaluate(centre) != before);
  spline->SetRegularization(0.03);
  BCC_CHECK(spline->Evaluate(centre) == before);

  // Refusals, each with an ErrorEvent.
  vtkNew<ErrorCounter> errors;
  spline->AddObserver(vtkCommand::ErrorEvent, errors);
  spline->SetRegularization(0.0);
  spline->SetRegularization(-1.0);
  spline->SetRegularization(std::numeric_limits<double>::quiet_NaN());
  BCC_CHECK(errors->Count == 3 && spline->GetRegularization() == 0.03);
  const int onePlane[6] = { 0, 5, 0, 5, 2, 2 };
  BCC_CHECK(!spline->Initialize(
    bcctest::MakeSampledVolume<vtkBCCImageData>(onePlane, waveOrigin, waveSpacing, Wave)));
  BCC_CHECK(errors->Count == 4);
  const int cube[6] = { 0, 4, 0, 4, 0, 4 };
  BCC_CHECK(!spline->Initialize(
    bcctest::MakeSampledVolume<vtkImageData>(cube, waveOrigin, waveSpacing, Wave)));
  BCC_CHECK(errors->Count == 5);

  // Policies beyond the sample bounds.
  BCC_CHECK(spline->Initialize(wave));
  double waveBounds[6];
  wave->GetBounds(waveBounds);
  const double face[3] = { waveBounds[1], 0.1, 0.05 };
  const double beyond[3] = { waveBounds[1] + 0.4, 0.1, 0.05 };
  double faceValue, faceGradient[3], value, gradient[3];
  spline->EvaluateWithGradient(face, faceValue, faceGradient);
  spline->EvaluateWithGradient(beyond, value, gradient); // CLAMP
  BCC_CHECK(std::abs(value - faceValue) < 1e-12 && gradient[0] == 0.0);
  BCC_CHECK(std::abs(gradient[1] - faceGradient[1]) < 1e-12);
  spline->SetOutOfDomainPolicyToConstant();
  spline->SetOutOfDomainValue(-3.0);
  BCC_CHECK(spline->Evaluate(beyond) == -3.0);
  BCC_CHECK(std::abs(spline->Evaluate(face) - faceValue) < 1e-12);
  spline->SetOutOfDomainPolicyToNaN();
  BCC_CHECK(std::isnan(spline->Evaluate(beyond)) && std::isfinite(spline->Evaluate(face)));
  spline->SetOutOfDomainPolicyToClamp();

  // A NaN sample: every coefficient depends on every sample (class doc).
  vtkDoubleArray::SafeDownCast(wave->GetPointData()->GetScalars())
    ->SetValue(37, std::numeric_limits<double>::quiet_NaN());
  BCC_CHECK(spline->Initialize(wave));
  const double far[3] = { 0.6, 0.6, 0.9 };
  BCC_CHECK(std::isnan(spline->Evaluate(far)));
  BCC_CHECK(errors->Count == 5);

  return bcctest::Finish("TestBCCTwoLatticeBSpline");
}

int main(int argc, char* argv[])
{
  return TestBCCTwoLatticeBSpline(argc, argv);
}
