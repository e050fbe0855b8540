// Unit tests of the VTK-free advanced reconstruction kernels
// (Core/bccReconstructionSheared.h, Core/bccReconstructionBoxSpline.h),
// built and run without VTK. Properties are checked against closed forms
// (linear/cubic reproduction, moments), independent evaluations (the
// index-space sheared scheme against the generic one) and finite differences.
#include "bccCoreTest.h"
#include "bccReconstructionBoxSpline.h"
#include "bccReconstructionSheared.h"

#include <algorithm>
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

// A volume of samples of f (a function of doubled lattice coordinates) on a
// box with negative indices.
struct Volume
{
  std::vector<double> Values;
  bcc::SampleGrid Grid;

  Volume(const Field& f, const Index lo[3], const Index hi[3])
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Grid.Box.Lo[a] = lo[a];
      this->Grid.Box.Hi[a] = hi[a];
    }
    this->Grid.Lattice.Origin[0] = -0.75;
    this->Grid.Lattice.Origin[1] = 0.5;
    this->Grid.Lattice.Origin[2] = -1.25;
    this->Values.resize(static_cast<size_t>(this->Grid.Box.NumberOfSamples()));
    for (Index k = lo[2]; k <= hi[2]; ++k)
      for (Index j = lo[1]; j <= hi[1]; ++j)
        for (Index i = lo[0]; i <= hi[0]; ++i)
        {
          const Lattice3 S = bcc::IndexToLattice(i, j, k);
          const double L[3] = { double(S[0]), double(S[1]), double(S[2]) };
          this->Values[static_cast<size_t>(this->Grid.Box.PointId(i, j, k))] = f(L);
        }
    this->Grid.Data = this->Values.data();
  }
};

double Linear(const double L[3])
{
  return 0.3 * L[0] - 1.7 * L[1] + 0.9 * L[2] + 2.5;
}

double Cubic(const double L[3])
{
  return 0.5 + 0.2 * L[0] - 0.1 * L[1] + 0.3 * L[2] + 0.05 * L[0] * L[0] - 0.02 * L[1] * L[2] +
    0.03 * L[2] * L[2] + 0.004 * L[0] * L[1] * L[2] - 0.002 * L[0] * L[0] * L[0] +
    0.001 * L[1] * L[1] * L[2];
}

double CubicLaplacian(const double L[3])
{
  return 2 * 0.05 + 2 * 0.03 - 6 * 0.002 * L[0] + 2 * 0.001 * L[2];
}

const Index Lo[3] = { -4, -3, -8 };
const Index Hi[3] = { 4, 5, 9 };

bool Near(double a, double b, double tol)
{
  return std::abs(a - b) <= tol * (1.0 + std::abs(b));
}

// A random point in doubled lattice coordinates well inside the box.
void RandomInside(std::mt19937& rng, double margin, double L[3])
{
  for (int a = 0; a < 3; ++a)
  {
    const double lo = (a < 2 ? 2.0 * Lo[a] : double(Lo[a])) + margin;
    const double hi = (a < 2 ? 2.0 * Hi[a] + 1 : double(Hi[a])) - margin;
    L[a] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
}

std::vector<bcc::ShearedCells> AllCellChoices()
{
  std::vector<bcc::ShearedCells> all;
  for (int a = 0; a < 3; ++a)
    for (int su = -1; su <= 1; su += 2)
      for (int sv = -1; sv <= 1; sv += 2)
      {
        bcc::ShearedCells c;
        c.Axis = a;
        c.ShearU[0] = c.ShearU[1] = su;
        c.ShearV[0] = c.ShearV[1] = sv;
        all.push_back(c);
      }
  all.push_back(bcc::ShearedCells::StorageOrder());
  return all;
}

void TestShearedTrilinear()
{
  Volume lin(Linear, Lo, Hi);
  std::mt19937 rng(7);
  for (const auto& cells : AllCellChoices())
  {
    for (int n = 0; n < 300; ++n)
    {
      double L[3], g[3];
      RandomInside(rng, 3.0, L);
      const double v = bcc::ShearedTrilinear(lin.Grid, cells, L, g);
      CHECK(Near(v, Linear(L), 1e-12));
      CHECK(Near(g[0], 0.3, 1e-12) && Near(g[1], -1.7, 1e-12) && Near(g[2], 0.9, 1e-12));
    }
    // Interpolating: the value at every inner site is the sample.
    for (Index k = Lo[2] + 1; k < Hi[2]; ++k)
    {
      const Lattice3 S = bcc::IndexToLattice(1, -1, k);
      const double L[3] = { double(S[0]), double(S[1]), double(S[2]) };
      CHECK(Near(bcc::ShearedTrilinear(lin.Grid, cells, L, nullptr), lin.Grid.AtSite(S), 1e-14));
    }
  }

  // A non-polynomial field: continuity across planes, cell faces and edges,
  // gradient against central differences.
  auto wave = [](const double L[3]) { return std::sin(0.7 * L[0]) * std::cos(0.4 * L[1] + L[2]); };
  Volume w(wave, Lo, Hi);
  for (const auto& cells : AllCellChoices())
  {
    const int a = cells.Axis, u = (a + 1) % 3, v = (a + 2) % 3;
    for (int n = 0; n < 200; ++n)
    {
      double L[3];
      RandomInside(rng, 3.0, L);
      // Onto a plane of the stack, and onto a cell border within that plane
      // (in-plane coordinates of the plane's parity).
      L[a] = std::round(L[a]);
      const double q = double(bcc::Parity(Index(L[a])));
      if (n % 2)
      {
        L[u] = 2.0 * std::round(0.5 * (L[u] - q)) + q;
      }
      if (n % 3 == 0)
      {
        L[v] = 2.0 * std::round(0.5 * (L[v] - q)) + q;
      }
      const double eps = 1e-9;
      for (int axis = 0; axis < 3; ++axis)
      {
        double Lm[3] = { L[0], L[1], L[2] }, Lp[3] = { L[0], L[1], L[2] };
        Lm[axis] -= eps;
        Lp[axis] += eps;
        const double vm = bcc::ShearedTrilinear(w.Grid, cells, Lm, nullptr);
        const double vp = bcc::ShearedTrilinear(w.Grid, cells, Lp, nullptr);
        CHECK(std::abs(vm - vp) < 1e-8);
      }
      double Lg[3];
      RandomInside(rng, 3.0, Lg);
      double g[3];
      bcc::ShearedTrilinear(w.Grid, cells, Lg, g);
      for (int axis = 0; axis < 3; ++axis)
      {
        const double h = 1e-6;
        double Lm[3] = { Lg[0], Lg[1], Lg[2] }, Lp[3] = { Lg[0], Lg[1], Lg[2] };
        Lm[axis] -= h;
        Lp[axis] += h;
        const double fd = (bcc::ShearedTrilinear(w.Grid, cells, Lp, nullptr) -
                            bcc::ShearedTrilinear(w.Grid, cells, Lm, nullptr)) /
          (2 * h);
        CHECK(std::abs(fd - g[axis]) < 1e-5);
      }
    }
  }

  // View-direction choice: principal axis with ties to the lower axis, shear
  // signs of d_u d_a.
  {
    const double d1[3] = { 1.0, -1.0, 0.5 };
    const auto c1 = bcc::ShearedCells::ForViewDirection(d1);
    CHECK(c1.Axis == 0 && c1.ShearU[0] == -1 && c1.ShearV[0] == 1);
    const double d2[3] = { 0.2, -0.7, -0.7 };
    const auto c2 = bcc::ShearedCells::ForViewDirection(d2);
    CHECK(c2.Axis == 1 && c2.ShearU[0] == 1 && c2.ShearV[0] == -1);
    const double d3[3] = { 0.0, 0.0, -1.0 };
    const auto c3 = bcc::ShearedCells::ForViewDirection(d3);
    CHECK(c3.Axis == 2 && c3.ShearU[1] == 1 && c3.ShearV[1] == 1);
  }
}

void TestAlternatingSheared()
{
  // The index-space scheme (thesis 3.6) equals the generic sheared scheme
  // with the storage-order cells, inside, near and beyond the boundary, under
  // each out-of-domain policy.
  auto wave = [](const double L[3]) { return std::cos(0.5 * L[0] - 0.3 * L[2]) + 0.1 * L[1]; };
  Volume w(wave, Lo, Hi);
  w.Grid.Lattice.Spacing[0] = 0.8;
  w.Grid.Lattice.Spacing[1] = 1.3;
  w.Grid.Lattice.Spacing[2] = 0.45;
  bcc::AlternatingShearedTrilinearSetup setup;
  setup.Set(w.Grid);
  const auto cells = bcc::ShearedCells::StorageOrder();
  std::mt19937 rng(11);
  for (int policy = 0; policy < 3; ++policy)
  {
    w.Grid.Policy = static_cast<bcc::OutOfDomain>(policy);
    w.Grid.Constant = -3.0;
    for (int n = 0; n < 2000; ++n)
    {
      double L[3];
      RandomInside(rng, -3.0, L); // up to 3 lattice units beyond the box
      if (n % 5 == 0)
      {
        L[2] = std::round(L[2]); // exactly on a plane
      }
      double x[3];
      w.Grid.Lattice.LatticeToPosition(L, x);
      double g[3], gL[3];
      const double v = bcc::AlternatingShearedTrilinear(w.Grid, setup, x, g);
      const double ref = bcc::ShearedTrilinear(w.Grid, cells, L, gL);
      if (std::isnan(ref))
      {
        CHECK(std::isnan(v));
        continue;
      }
      CHECK(std::abs(v - ref) < 1e-12);
      const double gw[3] = { gL[0] * 2.0 / 0.8, gL[1] * 2.0 / 1.3, gL[2] / 0.45 };
      if (n % 5 == 0)
      {
        continue; // on a plane the derivative along z is one-sided: either side is right
      }
      for (int a = 0; a < 3; ++a)
      {
        CHECK(std::abs(g[a] - gw[a]) < 1e-10);
      }
    }
  }
}

template <typename F>
void ForBoxSplineNeighbours(const double L[3], F&& f)
{
  // All BCC sites within the kernel's support of L.
  for (Index Z = Index(std::floor(L[2])) - 4; Z <= Index(std::floor(L[2])) + 5; ++Z)
    for (Index Y = Index(std::floor(L[1])) - 5; Y <= Index(std::floor(L[1])) + 5; ++Y)
      for (Index X = Index(std::floor(L[0])) - 5; X <= Index(std::floor(L[0])) + 5; ++X)
      {
        if (bcc::IsLatticeSite({ X, Y, Z }))
        {
          const double d[3] = { L[0] - X, L[1] - Y, L[2] - Z };
          f(d);
        }
      }
}

// The reference: the kernel by a direct quadrature per lattice site (the
// evaluator the library used before it integrated cell by cell along the
// diagonal). K(L) = integral_0^2 B(s) B(y1 + s) B(y2 + s) B(y3 + s) ds with
// the hat B on [0, 2] (file doc of bccReconstructionBoxSpline.h): 3-point
// Gauss-Legendre on each piece between the integrand's breakpoints.
double Hat(double t)
{
  return (t <= 0.0 || t >= 2.0) ? 0.0 : (t < 1.0 ? t : 2.0 - t);
}

double HatSlope(double t)
{
  return (t <= 0.0 || t >= 2.0) ? 0.0 : (t < 1.0 ? 1.0 : -1.0);
}

double ReferenceKernel(const double L[3], double* grad)
{
  const double y[3] = { 0.5 * (L[0] + L[1]), 0.5 * (L[0] - L[2]), 0.5 * (L[1] - L[2]) };
  // Non-zero integrand: s in (0, 2) and y_i + s in (0, 2) for every i.
  double lo = 0.0, hi = 2.0;
  for (double yi : y)
  {
    lo = std::max(lo, -yi);
    hi = std::min(hi, 2.0 - yi);
  }
  if (grad)
  {
    grad[0] = grad[1] = grad[2] = 0.0;
  }
  if (!(lo < hi))
  {
    return 0.0;
  }
  double breaks[6];
  int nb = 0;
  breaks[nb++] = lo;
  const double kinks[4] = { 1.0, 1.0 - y[0], 1.0 - y[1], 1.0 - y[2] };
  for (double k : kinks)
  {
    if (k > lo && k < hi)
    {
      breaks[nb++] = k;
    }
  }
  breaks[nb++] = hi;
  for (int a = 2; a < nb - 1; ++a) // insertion sort of the (at most 4) inner breakpoints
  {
    for (int b = a; b > 1 && breaks[b] < breaks[b - 1]; --b)
    {
      std::swap(breaks[b], breaks[b - 1]);
    }
  }
  // 3-point Gauss-Legendre on [-1, 1]: nodes 0, +-sqrt(3/5), weights 8/9, 5/9.
  static const double node[3] = { -0.7745966692414834, 0.0, 0.7745966692414834 };
  static const double weight[3] = { 5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0 };
  double value = 0.0, dy[3] = { 0.0, 0.0, 0.0 };
  for (int p = 0; p + 1 < nb; ++p)
  {
    const double half = 0.5 * (breaks[p + 1] - breaks[p]);
    if (!(half > 0.0))
    {
      continue;
    }
    const double mid = 0.5 * (breaks[p + 1] + breaks[p]);
    for (int q = 0; q < 3; ++q)
    {
      const double s = mid + half * node[q];
      const double w = half * weight[q] * Hat(s);
      const double h0 = Hat(y[0] + s), h1 = Hat(y[1] + s), h2 = Hat(y[2] + s);
      value += w * h0 * h1 * h2;
      if (grad)
      {
        dy[0] += w * HatSlope(y[0] + s) * h1 * h2;
        dy[1] += w * h0 * HatSlope(y[1] + s) * h2;
        dy[2] += w * h0 * h1 * HatSlope(y[2] + s);
      }
    }
  }
  if (grad)
  {
    // y = ((X+Y)/2, (X-Z)/2, (Y-Z)/2)
    grad[0] = 0.5 * (dy[0] + dy[1]);
    grad[1] = 0.5 * (dy[0] + dy[2]);
    grad[2] = -0.5 * (dy[1] + dy[2]);
  }
  return value;
}

// The reference reconstruction: sum over the sites of the support of
// ReferenceKernel times the (prefiltered, policy-extended) coefficient;
// NaN when a site of non-zero weight has a NaN coefficient.
double ReferenceBoxSpline(
  const bcc::SampleGrid& grid, bool quasiInterpolation, const double L[3], double gradL[3])
{
  double value = 0.0;
  gradL[0] = gradL[1] = gradL[2] = 0.0;
  ForBoxSplineNeighbours(L, [&](const double d[3]) {
    double g[3];
    const double k = ReferenceKernel(d, g);
    if (k == 0.0 && g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0)
    {
      return;
    }
    const Lattice3 S = { Index(std::llround(L[0] - d[0])), Index(std::llround(L[1] - d[1])),
      Index(std::llround(L[2] - d[2])) };
    double c = grid.AtSite(S);
    if (quasiInterpolation)
    {
      double sum = 0;
      for (const auto& nb : bcc::NearestNeighbours(S))
        sum += grid.AtSite(nb);
      c = (5.0 / 3.0) * c - sum / 12.0;
    }
    value += k * c;
    for (int a = 0; a < 3; ++a)
      gradL[a] += g[a] * c;
  });
  return value;
}

// The kernel and the reconstruction against the reference at 10^5 random
// points each, to 1e-12: values and gradients, both prefilters, every
// out-of-domain policy, on a volume large enough for both the direct-read
// path (support inside) and the per-site path (support crossing the border).
void TestBoxSplineAgainstReference()
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-4.5, 4.5);
  double worst = 0.0;
  for (int n = 0; n < 100000; ++n)
  {
    const double L[3] = { u(rng), u(rng), u(rng) };
    double g[3], gr[3];
    const double k = bcc::QuinticBoxSplineKernel(L, g);
    const double kr = ReferenceKernel(L, gr);
    worst = std::max(worst, std::abs(k - kr));
    for (int a = 0; a < 3; ++a)
      worst = std::max(worst, std::abs(g[a] - gr[a]));
  }
  std::printf("box spline kernel: largest difference to the reference %.3g\n", worst);
  CHECK(worst < 1e-12);

  const Index lo[3] = { -10, -9, -20 }, hi[3] = { 10, 11, 21 };
  auto wave = [](const double L[3]) {
    return std::sin(0.3 * L[0] + 0.2 * L[1]) - 0.1 * L[2] + 0.02 * L[0] * L[2];
  };
  Volume w(wave, lo, hi);
  w.Grid.Constant = -1.5;
  worst = 0.0;
  int nanMismatches = 0, nans = 0;
  for (int policy = 0; policy < 3; ++policy)
  {
    w.Grid.Policy = static_cast<bcc::OutOfDomain>(policy);
    for (int qi = 0; qi < 2; ++qi)
    {
      bcc::QuinticBoxSpline s;
      s.Prepare(&w.Grid, qi == 1);
      for (int n = 0; n < 16667; ++n)
      {
        double L[3];
        for (int a = 0; a < 3; ++a)
        {
          const double from = (a < 2 ? 2.0 * lo[a] : double(lo[a])) - 3.0;
          const double to = (a < 2 ? 2.0 * hi[a] + 1 : double(hi[a])) + 3.0;
          L[a] = std::uniform_real_distribution<double>(from, to)(rng);
        }
        double g[3], gr[3];
        const double v = s.Evaluate(L, g);
        const double vr = ReferenceBoxSpline(w.Grid, qi == 1, L, gr);
        if (std::isnan(vr) || std::isnan(v))
        {
          ++nans;
          nanMismatches += std::isnan(vr) != std::isnan(v);
          continue;
        }
        worst = std::max(worst, std::abs(v - vr) / (1.0 + std::abs(vr)));
        for (int a = 0; a < 3; ++a)
          worst = std::max(worst, std::abs(g[a] - gr[a]) / (1.0 + std::abs(gr[a])));
      }
    }
  }
  std::printf("box spline reconstruction: largest relative difference to the reference %.3g "
              "(%d NaN points, %d NaN mismatches)\n",
    worst, nans, nanMismatches);
  CHECK(worst < 1e-12);
  CHECK(nans > 0 && nanMismatches == 0);
}

void TestBoxSplineKernel()
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  for (int n = 0; n < 500; ++n)
  {
    const double L[3] = { u(rng), u(rng), u(rng) };
    double g[3];
    const double k = bcc::QuinticBoxSplineKernel(L, g);
    // Non-negative, zero outside the rhombic dodecahedron |X_a| + |X_b| < 4.
    CHECK(k >= 0.0);
    const double m[3] = { std::abs(L[0]), std::abs(L[1]), std::abs(L[2]) };
    const bool inside = m[0] + m[1] < 4 && m[0] + m[2] < 4 && m[1] + m[2] < 4;
    if (!inside)
    {
      CHECK(k == 0.0 && g[0] == 0.0 && g[1] == 0.0 && g[2] == 0.0);
    }
    else if (m[0] + m[1] < 3.9 && m[0] + m[2] < 3.9 && m[1] + m[2] < 3.9)
    {
      CHECK(k > 0.0);
    }
    // The 48 symmetries of the cube: permutations and sign changes.
    const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
      { 2, 1, 0 } };
    for (const auto& p : perms)
      for (int signs = 0; signs < 8; ++signs)
      {
        const double S[3] = { (signs & 1 ? -1 : 1) * L[p[0]], (signs & 2 ? -1 : 1) * L[p[1]],
          (signs & 4 ? -1 : 1) * L[p[2]] };
        CHECK(std::abs(bcc::QuinticBoxSplineKernel(S, nullptr) - k) < 1e-14);
      }
    // Analytic gradient against central differences.
    for (int a = 0; a < 3; ++a)
    {
      const double h = 1e-6;
      double Lm[3] = { L[0], L[1], L[2] }, Lp[3] = { L[0], L[1], L[2] };
      Lm[a] -= h;
      Lp[a] += h;
      const double fd = (bcc::QuinticBoxSplineKernel(Lp, nullptr) -
                          bcc::QuinticBoxSplineKernel(Lm, nullptr)) /
        (2 * h);
      CHECK(std::abs(fd - g[a]) < 1e-8);
    }
  }
  // Integral: |det G| = 4 times the box spline, i.e. 4 (midpoint rule on a
  // fine grid over the support box; the integrand is C2, so this is accurate).
  {
    double sum = 0.0;
    const int N = 64;
    const double h = 8.0 / N;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        for (int k = 0; k < N; ++k)
        {
          const double L[3] = { -4 + (i + 0.5) * h, -4 + (j + 0.5) * h, -4 + (k + 0.5) * h };
          sum += bcc::QuinticBoxSplineKernel(L, nullptr);
        }
    CHECK(std::abs(sum * h * h * h - 4.0) < 1e-3);
  }
  // Partition of unity, zero first moments, second moments 2/3 delta_ab and
  // zero third moments of the shifts, everywhere.
  for (int n = 0; n < 200; ++n)
  {
    const double L[3] = { u(rng), u(rng), u(rng) };
    double m0 = 0, m1[3] = { 0, 0, 0 }, m2[3][3] = { { 0 } }, m3 = 0;
    ForBoxSplineNeighbours(L, [&](const double d[3]) {
      const double k = bcc::QuinticBoxSplineKernel(d, nullptr);
      m0 += k;
      for (int a = 0; a < 3; ++a)
      {
        m1[a] += k * d[a];
        for (int b = 0; b < 3; ++b)
          m2[a][b] += k * d[a] * d[b];
      }
      m3 += k * d[0] * d[1] * d[2] + k * d[0] * d[0] * d[0];
    });
    CHECK(std::abs(m0 - 1.0) < 1e-13);
    for (int a = 0; a < 3; ++a)
    {
      CHECK(std::abs(m1[a]) < 1e-12);
      for (int b = 0; b < 3; ++b)
        CHECK(std::abs(m2[a][b] - (a == b ? bcc::QuinticBoxSplineSecondMoment : 0.0)) < 1e-12);
    }
    CHECK(std::abs(m3) < 1e-11);
  }
  // C2 across the piece boundaries (the planes X_a +- X_b = even): one-sided
  // second differences agree to O(h); the gradient is continuous.
  for (int n = 0; n < 300; ++n)
  {
    double L[3] = { u(rng) * 0.7, u(rng) * 0.7, u(rng) * 0.7 };
    const int a = n % 3, b = (a + 1 + (n / 3) % 2) % 3;
    const double sign = (n / 6) % 2 ? 1.0 : -1.0;
    // Move L onto the plane L_a + sign L_b = 2 m.
    const double m = 2.0 * std::round(0.5 * (L[a] + sign * L[b]));
    L[a] = m - sign * L[b];
    const double nrm[3] = { a == 0 || b == 0 ? 1.0 : 0.0, a == 1 || b == 1 ? 1.0 : 0.0,
      a == 2 || b == 2 ? 1.0 : 0.0 };
    double dir[3];
    for (int c = 0; c < 3; ++c)
      dir[c] = (c == a ? 1.0 : (c == b ? sign : 0.0)) * nrm[c];
    auto at = [&](double t) {
      const double P[3] = { L[0] + t * dir[0], L[1] + t * dir[1], L[2] + t * dir[2] };
      return bcc::QuinticBoxSplineKernel(P, nullptr);
    };
    const double h = 1e-3;
    const double left = (at(0) - 2 * at(-h) + at(-2 * h)) / (h * h);
    const double right = (at(2 * h) - 2 * at(h) + at(0)) / (h * h);
    CHECK(std::abs(left - right) < 0.05);
    double gm[3], gp[3];
    const double Pm[3] = { L[0] - 1e-9 * dir[0], L[1] - 1e-9 * dir[1], L[2] - 1e-9 * dir[2] };
    const double Pp[3] = { L[0] + 1e-9 * dir[0], L[1] + 1e-9 * dir[1], L[2] + 1e-9 * dir[2] };
    bcc::QuinticBoxSplineKernel(Pm, gm);
    bcc::QuinticBoxSplineKernel(Pp, gp);
    for (int c = 0; c < 3; ++c)
      CHECK(std::abs(gm[c] - gp[c]) < 1e-7);
  }
}

void TestBoxSplineReconstruction()
{
  Volume lin(Linear, Lo, Hi);
  Volume cub(Cubic, Lo, Hi);
  std::mt19937 rng(5);
  for (int qi = 0; qi < 2; ++qi)
  {
    bcc::QuinticBoxSpline lins, cubs;
    lins.Prepare(&lin.Grid, qi == 1);
    cubs.Prepare(&cub.Grid, qi == 1);
    for (int n = 0; n < 300; ++n)
    {
      double L[3], g[3];
      RandomInside(rng, 6.0, L); // support 4 plus the prefilter's reach
      // Linear precision, with the exact gradient.
      CHECK(Near(lins.Evaluate(L, g), Linear(L), 1e-12));
      CHECK(Near(g[0], 0.3, 1e-11) && Near(g[1], -1.7, 1e-11) && Near(g[2], 0.9, 1e-11));
      // Cubics: exact with quasi-interpolation; p + (sigma^2/2) Laplacian p without.
      const double expected =
        Cubic(L) + (qi ? 0.0 : 0.5 * bcc::QuinticBoxSplineSecondMoment * CubicLaplacian(L));
      CHECK(Near(cubs.Evaluate(L, nullptr), expected, 1e-12));
    }
  }
  // Every policy at and beyond the boundary: the evaluator (fast path inside,
  // per-site coefficients near the boundary) equals a direct sum over the
  // policy-extended samples and their prefiltered values.
  auto wave = [](const double L[3]) { return std::sin(0.3 * L[0] + 0.2 * L[1]) - 0.1 * L[2]; };
  Volume w(wave, Lo, Hi);
  for (int policy = 0; policy < 3; ++policy)
  {
    w.Grid.Policy = static_cast<bcc::OutOfDomain>(policy);
    w.Grid.Constant = 2.0;
    for (int qi = 0; qi < 2; ++qi)
    {
      bcc::QuinticBoxSpline s;
      s.Prepare(&w.Grid, qi == 1);
      for (int n = 0; n < 200; ++n)
      {
        double L[3];
        RandomInside(rng, -2.0, L);
        double direct = 0.0;
        bool touchesNaN = false;
        ForBoxSplineNeighbours(L, [&](const double d[3]) {
          const double k = bcc::QuinticBoxSplineKernel(d, nullptr);
          if (k > 0.0)
          {
            const Lattice3 S = { Index(std::llround(L[0] - d[0])), Index(std::llround(L[1] - d[1])),
              Index(std::llround(L[2] - d[2])) };
            double c = w.Grid.AtSite(S);
            if (qi)
            {
              double sum = 0;
              for (const auto& nb : bcc::NearestNeighbours(S))
                sum += w.Grid.AtSite(nb);
              c = (5.0 / 3.0) * c - sum / 12.0;
            }
            touchesNaN = touchesNaN || std::isnan(c);
            direct += k * c;
          }
        });
        const double v = s.Evaluate(L, nullptr);
        if (touchesNaN)
        {
          CHECK(std::isnan(v));
        }
        else
        {
          CHECK(std::abs(v - direct) < 1e-12);
        }
      }
    }
  }
}
}

int main()
{
  TestShearedTrilinear();
  TestAlternatingSheared();
  TestBoxSplineKernel();
  TestBoxSplineReconstruction();
  TestBoxSplineAgainstReference();
  std::printf("TestShearedAndSplineSchemes: %s (%d failures)\n", Failures ? "FAILED" : "OK", Failures);
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
