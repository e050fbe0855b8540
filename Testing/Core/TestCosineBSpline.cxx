// Unit tests of the VTK-free cosine-weighted B-spline kernel
// (Core/bccReconstructionCosine.h, Csebfalvi 2013), built and run without
// VTK. The kernel is checked against an independent evaluation of its
// definition as a sum over all samples (shifted tensor-product hat functions
// times the cosine weight), and for interpolation at the samples, linear
// precision on a scaled lattice, continuity across cube faces, gradients
// against central differences, the weight's range, the out-of-domain
// policies and the reach of a NaN sample.
#include "bccCoreTest.h"
#include "bccReconstructionCosine.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <vector>

namespace
{
using bcc::Index;
using bcc::Lattice3;
using Field = std::function<double(const double L[3])>;

const Index Lo[3] = { -4, -3, -8 };
const Index Hi[3] = { 4, 5, 9 };

// Samples of f (a function of doubled lattice coordinates) on the box above,
// with a negative origin and a scaled (not true BCC) spacing.
struct Volume
{
  std::vector<double> Values;
  bcc::SampleGrid Grid;

  explicit Volume(const Field& f)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Grid.Box.Lo[a] = Lo[a];
      this->Grid.Box.Hi[a] = Hi[a];
    }
    this->Grid.Lattice.Origin[0] = -0.75;
    this->Grid.Lattice.Origin[1] = 0.5;
    this->Grid.Lattice.Origin[2] = -1.25;
    this->Grid.Lattice.Spacing[0] = 0.8;
    this->Grid.Lattice.Spacing[1] = 1.1;
    this->Grid.Lattice.Spacing[2] = 0.45;
    this->Values.resize(static_cast<size_t>(this->Grid.Box.NumberOfSamples()));
    for (Index k = Lo[2]; k <= Hi[2]; ++k)
      for (Index j = Lo[1]; j <= Hi[1]; ++j)
        for (Index i = Lo[0]; i <= Hi[0]; ++i)
        {
          const Lattice3 S = bcc::IndexToLattice(i, j, k);
          const double L[3] = { double(S[0]), double(S[1]), double(S[2]) };
          this->Values[static_cast<size_t>(this->Grid.Box.PointId(i, j, k))] = f(L);
        }
    this->Grid.Data = this->Values.data();
  }

  void ToWorld(const double L[3], double x[3]) const { this->Grid.Lattice.LatticeToPosition(L, x); }
};

double Linear(const double L[3])
{
  return 0.3 * L[0] - 1.7 * L[1] + 0.9 * L[2] + 2.5;
}

double Wavy(const double L[3])
{
  return std::sin(0.7 * L[0] + 0.2) * std::cos(0.45 * L[1]) + 0.3 * std::sin(0.9 * L[2] - 0.4);
}

bool Near(double a, double b, double tol)
{
  return std::abs(a - b) <= tol * (1.0 + std::abs(b));
}

void RandomInside(std::mt19937& rng, double margin, double L[3])
{
  for (int a = 0; a < 3; ++a)
  {
    const double lo = (a < 2 ? 2.0 * Lo[a] : double(Lo[a])) + margin;
    const double hi = (a < 2 ? 2.0 * Hi[a] + 1 : double(Hi[a])) - margin;
    L[a] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
}

// The definition as a convolution sum over every sample of the box: the
// trilinear B-spline of a sub-lattice is the tensor product of hat functions
// of half-width 2 (doubled coordinates) centred on its samples; primary
// samples carry the weight w, secondary ones 1 - w (Csebfalvi 2013).
double Reference(const Volume& v, double lambda, const double L[3])
{
  const double pi = 3.14159265358979323846;
  const double w =
    0.5 + lambda / 6.0 * (std::cos(pi * L[0]) + std::cos(pi * L[1]) + std::cos(pi * L[2]));
  double sum = 0.0;
  for (Index k = Lo[2]; k <= Hi[2]; ++k)
    for (Index j = Lo[1]; j <= Hi[1]; ++j)
      for (Index i = Lo[0]; i <= Hi[0]; ++i)
      {
        const Lattice3 S = bcc::IndexToLattice(i, j, k);
        double hat = 1.0;
        for (int a = 0; a < 3; ++a)
        {
          hat *= std::max(0.0, 1.0 - 0.5 * std::abs(L[a] - double(S[a])));
        }
        if (hat > 0.0)
        {
          sum += (bcc::IsPrimary(S) ? w : 1.0 - w) * hat * v.Grid.AtSite(S);
        }
      }
  return sum;
}

void TestWeight()
{
  std::mt19937 rng(3);
  for (Index X = -6; X <= 6; X += 2)
  {
    const double primary[3] = { double(X), double(X + 2), double(-X) };
    const double secondary[3] = { double(X + 1), double(X - 1), double(3 - X) };
    CHECK(bcc::CosineBSplineWeight(primary, 1.0) == 1.0);
    CHECK(bcc::CosineBSplineWeight(secondary, 1.0) == 0.0);
    CHECK(bcc::CosineBSplineWeight(primary, 0.4) == 0.5 + 0.2);
  }
  for (int n = 0; n < 1000; ++n)
  {
    double L[3], dw[3];
    RandomInside(rng, 0.0, L);
    const double lambda = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    const double w = bcc::CosineBSplineWeight(L, lambda, dw);
    CHECK(w >= 0.0 && w <= 1.0);
    for (int a = 0; a < 3; ++a)
    {
      double Lm[3] = { L[0], L[1], L[2] }, Lp[3] = { L[0], L[1], L[2] };
      Lm[a] -= 1e-6;
      Lp[a] += 1e-6;
      const double fd =
        (bcc::CosineBSplineWeight(Lp, lambda) - bcc::CosineBSplineWeight(Lm, lambda)) / 2e-6;
      CHECK(std::abs(fd - dw[a]) < 1e-7);
    }
  }
}

void TestAgainstDefinition()
{
  Volume wavy(Wavy);
  std::mt19937 rng(11);
  for (int n = 0; n < 400; ++n)
  {
    double L[3], x[3];
    // Margin 2: both cubes of the point lie in the box (the sum runs over
    // the box's samples only).
    RandomInside(rng, 2.0, L);
    wavy.ToWorld(L, x);
    for (double lambda : { 1.0, 0.6, 0.0 })
    {
      CHECK(Near(bcc::CosineBSpline(wavy.Grid, lambda, x, nullptr), Reference(wavy, lambda, L),
        1e-12));
    }
  }
}

void TestInterpolationAndLinearPrecision()
{
  Volume lin(Linear);
  Volume wavy(Wavy);
  const double* s = lin.Grid.Lattice.Spacing;
  const double scale[3] = { 2.0 / s[0], 2.0 / s[1], 1.0 / s[2] };
  std::mt19937 rng(5);
  for (int n = 0; n < 500; ++n)
  {
    double L[3], x[3], g[3];
    RandomInside(rng, 2.0, L);
    lin.ToWorld(L, x);
    for (double lambda : { 1.0, 0.3 })
    {
      const double v = bcc::CosineBSpline(lin.Grid, lambda, x, g);
      CHECK(Near(v, Linear(L), 1e-12));
      CHECK(Near(g[0], 0.3 * scale[0], 1e-11) && Near(g[1], -1.7 * scale[1], 1e-11) &&
        Near(g[2], 0.9 * scale[2], 1e-11));
    }
  }
  // Every sample, boundary samples included (clamp policy), is reproduced
  // exactly for lambda = 1, and not for lambda < 1.
  int moved = 0;
  for (Index k = Lo[2]; k <= Hi[2]; ++k)
    for (Index j = Lo[1]; j <= Hi[1]; ++j)
      for (Index i = Lo[0]; i <= Hi[0]; ++i)
      {
        const Lattice3 S = bcc::IndexToLattice(i, j, k);
        const double L[3] = { double(S[0]), double(S[1]), double(S[2]) };
        double x[3];
        wavy.ToWorld(L, x);
        CHECK(Near(bcc::CosineBSpline(wavy.Grid, 1.0, x, nullptr), wavy.Grid.AtSite(S), 1e-14));
        moved += std::abs(bcc::CosineBSpline(wavy.Grid, 0.5, x, nullptr) - wavy.Grid.AtSite(S)) >
            1e-6
          ? 1
          : 0;
      }
  CHECK(moved > 100);
}

void TestContinuityAndGradient()
{
  Volume wavy(Wavy);
  std::mt19937 rng(8);
  int gradientFailures = 0;
  for (int n = 0; n < 600; ++n)
  {
    double L[3], x[3];
    RandomInside(rng, 2.0, L);
    // Snap coordinates onto the faces of primary (even) and secondary (odd) cubes.
    for (int a = 0; a < 3; ++a)
    {
      if ((n >> a) & 1)
      {
        L[a] = std::round(L[a]);
      }
    }
    wavy.ToWorld(L, x);
    for (int a = 0; a < 3; ++a)
    {
      double xm[3] = { x[0], x[1], x[2] }, xp[3] = { x[0], x[1], x[2] };
      xm[a] -= 1e-9;
      xp[a] += 1e-9;
      CHECK(std::abs(bcc::CosineBSpline(wavy.Grid, 1.0, xm, nullptr) -
              bcc::CosineBSpline(wavy.Grid, 1.0, xp, nullptr)) < 1e-7);
    }
    double y[3], Ly[3], v, g[3];
    RandomInside(rng, 2.0, Ly);
    wavy.ToWorld(Ly, y);
    v = bcc::CosineBSpline(wavy.Grid, 1.0, y, g);
    CHECK(Near(v, bcc::CosineBSpline(wavy.Grid, 1.0, y, nullptr), 0.0));
    for (int a = 0; a < 3; ++a)
    {
      double ym[3] = { y[0], y[1], y[2] }, yp[3] = { y[0], y[1], y[2] };
      ym[a] -= 1e-6;
      yp[a] += 1e-6;
      const double fd = (bcc::CosineBSpline(wavy.Grid, 1.0, yp, nullptr) -
                          bcc::CosineBSpline(wavy.Grid, 1.0, ym, nullptr)) /
        2e-6;
      gradientFailures += Near(fd, g[a], 1e-5) ? 0 : 1; // may straddle a cube face
    }
  }
  CHECK(gradientFailures <= 3);
}

void TestPoliciesAndNaN()
{
  Volume wavy(Wavy);
  const double far[3] = { 40.0, -30.0, 25.0 };
  wavy.Grid.Policy = bcc::OutOfDomain::Constant;
  wavy.Grid.Constant = -3.5;
  CHECK(bcc::CosineBSpline(wavy.Grid, 1.0, far, nullptr) == -3.5);
  wavy.Grid.Policy = bcc::OutOfDomain::NaN;
  CHECK(std::isnan(bcc::CosineBSpline(wavy.Grid, 1.0, far, nullptr)));
  // Next to the lowest primary sample, inside the sample bounds, the
  // secondary cube reaches outside the box.
  double L[3] = { 2.0 * Lo[0] + 0.5, 2.0 * Lo[1] + 0.5, Lo[2] + 0.5 };
  double x[3];
  wavy.ToWorld(L, x);
  CHECK(std::isnan(bcc::CosineBSpline(wavy.Grid, 1.0, x, nullptr)));
  double inner[3] = { 0.3, 0.7, 0.2 };
  wavy.ToWorld(inner, x);
  CHECK(std::isfinite(bcc::CosineBSpline(wavy.Grid, 1.0, x, nullptr)));
  // Clamp: far out every sample is a clamped boundary sample; the result is a
  // convex combination of sample values.
  wavy.Grid.Policy = bcc::OutOfDomain::Clamp;
  const double vFar = bcc::CosineBSpline(wavy.Grid, 1.0, far, nullptr);
  CHECK(vFar >= -1.3 - 1e-12 && vFar <= 1.3 + 1e-12);
  const double nonFinite[3] = { std::nan(""), 0.0, 0.0 };
  double g[3];
  CHECK(std::isnan(bcc::CosineBSpline(wavy.Grid, 1.0, nonFinite, g)) && std::isnan(g[0]));

  // A NaN sample affects exactly the points of its 8 cubes: those closer
  // than the cube diagonal (the support radius), never beyond.
  const Index id = wavy.Grid.Box.PointId(1, 0, 2);
  wavy.Values[static_cast<size_t>(id)] = std::nan("");
  const Lattice3 bad = bcc::IndexToLattice(1, 0, 2);
  const double radius = bcc::CosineBSplineSupportRadius(wavy.Grid.Lattice);
  double center[3];
  wavy.Grid.Lattice.LatticeToPosition(bad, center);
  std::mt19937 rng(4);
  int nanSeen = 0;
  for (int n = 0; n < 4000; ++n)
  {
    double p[3], q[3];
    for (int a = 0; a < 3; ++a)
    {
      p[a] = double(bad[a]) + std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
    }
    wavy.ToWorld(p, q);
    const double v = bcc::CosineBSpline(wavy.Grid, 1.0, q, nullptr);
    const bool inCube = std::abs(p[0] - bad[0]) < 2 && std::abs(p[1] - bad[1]) < 2 &&
      std::abs(p[2] - bad[2]) < 2;
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a)
    {
      d2 += (q[a] - center[a]) * (q[a] - center[a]);
    }
    CHECK(std::isnan(v) == inCube);
    if (std::isnan(v))
    {
      CHECK(std::sqrt(d2) < radius);
      ++nanSeen;
    }
  }
  CHECK(nanSeen > 100);
}
}

int main()
{
  TestWeight();
  TestAgainstDefinition();
  TestInterpolationAndLinearPrecision();
  TestContinuityAndGradient();
  TestPoliciesAndNaN();
  if (Failures)
  {
    std::printf("TestCosineBSpline: %d failure(s)\n", Failures);
    return EXIT_FAILURE;
  }
  std::printf("TestCosineBSpline: all checks passed\n");
  return EXIT_SUCCESS;
}
