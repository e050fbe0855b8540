// Unit tests of the VTK-free two-sub-lattice tricubic B-spline
// (Core/bccReconstructionTwoLattice.h), built and run without VTK: the
// 91-tap stencil against the kernel at every site, the symbol's range and
// its zero on the Brillouin-zone boundary, the regularised solve (the
// identity s(x_j) = f_j - lambda c_j at every sample, boundary included;
// independence of the thread split), linear precision everywhere in the
// bounds, gradients against finite differences and C2 continuity across
// the sub-lattice cell faces.
#include "bccCoreTest.h"
#include "bccReconstructionTwoLattice.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace
{
using bcc::Index;
using bcc::Lattice3;

const auto Serial = [](Index b, Index e, const auto& body) { body(b, e); };
const auto Chunked = [](Index b, Index e, const auto& body)
{
  for (Index s = b; s < e; s += 3)
  {
    body(s, std::min(e, s + 3));
  }
};

// The conjugate-gradient reference of the regularised solve: the mirrored
// operator applied tap by tap (an implementation independent of the direct
// solver's cosine transforms) and plain CG (Saad, "Iterative Methods for
// Sparse Linear Systems", 2nd ed., 2003, alg. 6.18).
/**
 * out = scale * (sum over taps of Weight * in[site + Offset]) on box
 * (point-id order), with the mirror extension beyond the box (file doc);
 * adds that to out instead when accumulate is true. Taps must be symmetric
 * (every offset with its negative, same weight) for the mirrored operator to
 * be self-adjoint. `halo` (resized here, reusable between calls) receives
 * `in` on the box grown by the taps' reach, its rim filled by the mirror, so
 * every site then reads its taps at fixed offsets. parallelFor as in
 * SolveTwoLatticeInterpolation.
 */
template <size_t N, typename ParallelFor>
void ApplyMirroredStencil(const bcc::Extent& box,
  const std::array<bcc::TwoLatticeTap, N>& taps,
  const double* in,
  double* out,
  bool accumulate,
  double scale,
  std::vector<double>& halo,
  const ParallelFor& parallelFor)
{
  // Reach of the taps per axis in storage indices (x, y) and planes (z).
  bcc::Index reach[3] = { 0, 0, 0 };
  for (const bcc::TwoLatticeTap& t : taps)
  {
    reach[0] = std::max(reach[0], (std::abs(t.Offset[0]) + 1) / 2);
    reach[1] = std::max(reach[1], (std::abs(t.Offset[1]) + 1) / 2);
    reach[2] = std::max(reach[2], std::abs(t.Offset[2]));
  }
  bcc::Extent grown = box;
  for (int a = 0; a < 3; ++a)
  {
    grown.Lo[a] -= reach[a];
    grown.Hi[a] += reach[a];
  }
  halo.resize(static_cast<size_t>(grown.NumberOfSamples()));
  parallelFor(0,
    grown.Dimension(2),
    [&](bcc::Index kb, bcc::Index ke)
    {
      for (bcc::Index kr = kb; kr < ke; ++kr)
      {
        const bcc::Index k = grown.Lo[2] + kr;
        for (bcc::Index j = grown.Lo[1]; j <= grown.Hi[1]; ++j)
        {
          for (bcc::Index i = grown.Lo[0]; i <= grown.Hi[0]; ++i)
          {
            halo[static_cast<size_t>(grown.PointId(i, j, k))] = box.ContainsIndex(i, j, k)
              ? in[box.PointId(i, j, k)]
              : in[box.PointId(bcc::MirrorIntoBox(box, bcc::IndexToLattice(i, j, k)))];
          }
        }
      }
    });
  // Point-id offsets of the taps in the grown box, per plane parity.
  std::array<std::array<bcc::Index, N>, 2> offsets;
  for (int p = 0; p < 2; ++p)
  {
    const bcc::Index k = bcc::Parity(box.Lo[2]) == p ? box.Lo[2] : box.Lo[2] + 1;
    const bcc::Lattice3 base = bcc::IndexToLattice(box.Lo[0], box.Lo[1], k);
    for (size_t q = 0; q < N; ++q)
    {
      const bcc::Lattice3& d = taps[q].Offset;
      offsets[p][q] =
        grown.PointId({ base[0] + d[0], base[1] + d[1], base[2] + d[2] }) - grown.PointId(base);
    }
  }
  const double* source = halo.data();
  parallelFor(0,
    box.Dimension(2),
    [&](bcc::Index kb, bcc::Index ke)
    {
      for (bcc::Index kr = kb; kr < ke; ++kr)
      {
        const bcc::Index k = box.Lo[2] + kr;
        const Index* o = offsets[bcc::Parity(k)].data();
        for (bcc::Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
        {
          const bcc::Index first = box.PointId(box.Lo[0], j, k);
          const bcc::Index firstGrown = grown.PointId(box.Lo[0], j, k);
          for (bcc::Index di = 0; di < box.Dimension(0); ++di)
          {
            const double* centre = source + firstGrown + di;
            double sum = 0.0;
            for (size_t q = 0; q < N; ++q)
            {
              sum += taps[q].Weight * centre[o[q]];
            }
            double& target = out[first + di];
            target = (accumulate ? target : 0.0) + scale * sum;
          }
        }
      }
    });
}

/**
 * out = R in, the regulariser (file doc) on box with the mirror extension;
 * scratch holds NumberOfSamples values, halo as in ApplyMirroredStencil.
 */
template <typename ParallelFor>
void ApplyTwoLatticeSmoothing(const bcc::Extent& box, const double* in, double* out,
  double* scratch, std::vector<double>& halo, const ParallelFor& parallelFor)
{
  static_assert(bcc::TwoLatticeSmoothingOrder % 2 == 0, "the passes alternate between two buffers");
  const auto& h = bcc::TwoLatticeSmoothingStencil();
  const double* source = in;
  for (int pass = 0; pass < bcc::TwoLatticeSmoothingOrder; ++pass)
  {
    double* target = pass % 2 == 0 ? scratch : out;
    ApplyMirroredStencil(box, h, source, target, false, 1.0, halo, parallelFor);
    source = target;
  }
}

/**
 * The coefficients of samples f on box (point-id order) for the
 * regularisation lambda (file doc): the result's linear trend (whose
 * coefficients are TrendAt / 2) and in c (same layout) the coefficients of
 * the rest, solving (A + lambda R) c = f - l by conjugate gradients, started
 * from c = (f - l) / 2, until the relative residual is at most tolerance or
 * maxIterations iterations were done. TwoLatticeExtendedCoefficient gives
 * the coefficient of any site. parallelFor(begin, end, body) must run
 * body(b, e) over disjoint sub-ranges covering [begin, end) (relative
 * plane numbers), possibly concurrently.
 * Samples within rounding (1e-12 relative) of their linear trend need no
 * iteration. The box needs at least 2 samples along each axis and
 * lambda > 0 (otherwise nothing is computed and the result says not
 * converged).
 */
template <typename ParallelFor>
bcc::PrefilterResult SolveTwoLatticeByCG(const bcc::Extent& box,
  const double* f,
  double* c,
  double lambda,
  double tolerance,
  int maxIterations,
  const ParallelFor& parallelFor)
{
  const bcc::Index nx = box.Dimension(0), ny = box.Dimension(1), nz = box.Dimension(2);
  const size_t n = static_cast<size_t>(box.NumberOfSamples());
  bcc::PrefilterResult result;
  int iterations = 0;
  double relativeResidual = 0.0;
  if (nx < 2 || ny < 2 || nz < 2 || !(lambda > 0.0) || !bcc::FitLinearTrend(box, f, result.Trend))
  {
    return result;
  }
  std::vector<double> r(n), p(n), q(n), smooth(n), scratch(n), halo;
  // Mirror inner product, summed per plane then in plane order.
  std::vector<double> planeSums(static_cast<size_t>(nz));
  auto dot = [&](const double* a, const double* b)
  {
    parallelFor(0,
      nz,
      [&](bcc::Index kb, bcc::Index ke)
      {
        for (bcc::Index kr = kb; kr < ke; ++kr)
        {
          const bcc::Index k = box.Lo[2] + kr;
          double sum = 0.0;
          for (bcc::Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
          {
            for (bcc::Index i = box.Lo[0]; i <= box.Hi[0]; ++i)
            {
              const bcc::Index id = box.PointId(i, j, k);
              sum += bcc::MirrorWeight(box, bcc::IndexToLattice(i, j, k)) * a[id] * b[id];
            }
          }
          planeSums[static_cast<size_t>(kr)] = sum;
        }
      });
    double total = 0.0;
    for (double s : planeSums)
    {
      total += s;
    }
    return total;
  };
  // y = alpha x + beta y.
  auto update = [&](double alpha, const double* x, double beta, double* y)
  {
    parallelFor(0,
      nz,
      [&](bcc::Index kb, bcc::Index ke)
      {
        const size_t end = static_cast<size_t>(ke * nx * ny);
        for (size_t id = static_cast<size_t>(kb * nx * ny); id < end; ++id)
        {
          y[id] = alpha * x[id] + beta * y[id];
        }
      });
  };
  // out = (A + lambda R) in.
  auto apply = [&](const double* in, double* out)
  {
    ApplyTwoLatticeSmoothing(box, in, smooth.data(), scratch.data(), halo, parallelFor);
    ApplyMirroredStencil(box, bcc::TwoLatticeStencil(), in, out, false, 1.0, halo, parallelFor);
    update(lambda, smooth.data(), 1.0, out);
  };

  for (bcc::Index id = 0; id < box.NumberOfSamples(); ++id)
  {
    const auto ijk = box.PointIndex(id);
    r[static_cast<size_t>(id)] = f[id] - result.TrendAt(bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]));
    c[id] = 0.5 * r[static_cast<size_t>(id)];
  }
  const double norm = std::sqrt(dot(r.data(), r.data()));
  // Samples that are their trend up to rounding: nothing to iterate on.
  if (!(norm > 1e-12 * std::sqrt(dot(f, f))))
  {
    result.Converged = true;
    return result;
  }
  apply(c, q.data());
  update(-1.0, q.data(), 1.0, r.data());
  p = r;
  double rr = dot(r.data(), r.data());
  relativeResidual = std::sqrt(rr) / norm;
  while (!(relativeResidual <= tolerance) && iterations < maxIterations)
  {
    apply(p.data(), q.data());
    const double alpha = rr / dot(p.data(), q.data());
    update(alpha, p.data(), 1.0, c);
    update(-alpha, q.data(), 1.0, r.data());
    ++iterations;
    const double rrNext = dot(r.data(), r.data());
    relativeResidual = std::sqrt(rrNext) / norm;
    if (!std::isfinite(relativeResidual))
    {
      break;
    }
    update(1.0, r.data(), rrNext / rr, p.data());
    rr = rrNext;
  }
  result.Converged = relativeResidual <= tolerance;
  return result;
}


// The 1D cubic B-spline, written independently of the taps.
double B3(double t)
{
  t = std::abs(t);
  if (t < 1.0)
  {
    return 2.0 / 3.0 - t * t + 0.5 * t * t * t;
  }
  if (t < 2.0)
  {
    return (2.0 - t) * (2.0 - t) * (2.0 - t) / 6.0;
  }
  return 0.0;
}

double Kernel(const double X[3])
{
  return B3(0.5 * X[0]) * B3(0.5 * X[1]) * B3(0.5 * X[2]);
}

void TestStencil()
{
  const auto& stencil = bcc::TwoLatticeStencil();
  double sum = 0.0;
  int nonZero = 0;
  for (Index X = -6; X <= 6; ++X)
    for (Index Y = -6; Y <= 6; ++Y)
      for (Index Z = -6; Z <= 6; ++Z)
      {
        const Lattice3 L = { X, Y, Z };
        if (!bcc::IsLatticeSite(L))
        {
          continue;
        }
        const double d[3] = { double(X), double(Y), double(Z) };
        const double k = Kernel(d);
        double tap = 0.0;
        for (const auto& t : stencil)
        {
          if (t.Offset == L)
          {
            tap = t.Weight;
          }
        }
        CHECK(std::abs(k - tap) < 1e-15);
        nonZero += k != 0.0;
        sum += k;
      }
  CHECK(nonZero == 91);
  CHECK(std::abs(sum - 2.0) < 1e-14);
}

void TestSymbol()
{
  const auto& stencil = bcc::TwoLatticeStencil();
  double lowest = 1e9, highest = -1e9, regularised = 1e9;
  const int n = 24;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c)
      {
        const double w[3] = { M_PI * a / n, M_PI * b / n, M_PI * c / n };
        const double A = bcc::TwoLatticeSymbol(w);
        // The DFT of the stencil.
        double dft = 0.0;
        for (const auto& t : stencil)
        {
          dft +=
            t.Weight * std::cos(w[0] * t.Offset[0] + w[1] * t.Offset[1] + w[2] * t.Offset[2]);
        }
        CHECK(std::abs(A - dft) < 1e-13);
        // The regulariser's symbol: the 4th power of the DFT of H's 9 taps.
        double h = 0.0;
        for (const auto& t : bcc::TwoLatticeSmoothingStencil())
        {
          h += t.Weight * std::cos(w[0] * t.Offset[0] + w[1] * t.Offset[1] + w[2] * t.Offset[2]);
        }
        CHECK(std::abs(bcc::TwoLatticeSmoothingSymbol(w) - std::pow(h, 4)) < 1e-14);
        CHECK(h >= -1e-15 && h <= 1.0 + 1e-15);
        regularised = std::min(regularised, A + 0.03 * bcc::TwoLatticeSmoothingSymbol(w));
        // The solver's form, from the cosines.
        const double cosines[3] = { std::cos(w[0]), std::cos(w[1]), std::cos(w[2]) };
        CHECK(std::abs(bcc::TwoLatticeRegularisedSymbolOfCosines(cosines, 0.03) -
                (A + 0.03 * bcc::TwoLatticeSmoothingSymbol(w))) < 1e-14);
        lowest = std::min(lowest, A);
        highest = std::max(highest, A);
      }
  CHECK(lowest > -1e-14);
  // The file doc: the smallest eigenvalue of A + lambda R lies in [lambda / 2, lambda].
  CHECK(regularised >= 0.015 && regularised <= 0.03);
  CHECK(std::abs(highest - 2.0) < 1e-14);
  const double zone[3] = { M_PI, 0.0, 0.0 };
  CHECK(std::abs(bcc::TwoLatticeSymbol(zone)) < 1e-15);
  // Quartic vanishing at the zero.
  const double near[3] = { M_PI, 0.01, 0.0 };
  CHECK(bcc::TwoLatticeSymbol(near) < 1e-6);
  const double zero[3] = { 0.0, 0.0, 0.0 };
  CHECK(std::abs(bcc::TwoLatticeSymbol(zero) - 2.0) < 1e-15);
  // R is 1 on the alternating mode and 0 at zero frequency.
  CHECK(std::abs(bcc::TwoLatticeSmoothingSymbol(zone) - 1.0) < 1e-15);
  CHECK(bcc::TwoLatticeSmoothingSymbol(zero) == 0.0);
}

// Solves for f on box and builds the padded coefficient grid.
struct Solved
{
  bcc::PrefilterResult Result;
  std::vector<double> C, Padded;
  bcc::SampleGrid Grid;
  bcc::TwoLatticeBSpline Spline;
};

template <typename ParallelFor>
void Solve(const bcc::Extent& box, const std::vector<double>& f, double lambda,
  const ParallelFor& parallelFor, Solved& s)
{
  s.C.assign(f.size(), 0.0);
  s.Result = bcc::SolveTwoLatticeInterpolation(box, f.data(), s.C.data(), lambda, parallelFor);
  bcc::Extent padded = box;
  const Index pad[3] = { 3, 3, 5 };
  for (int a = 0; a < 3; ++a)
  {
    padded.Lo[a] -= pad[a];
    padded.Hi[a] += pad[a];
  }
  s.Padded.resize(static_cast<size_t>(padded.NumberOfSamples()));
  for (Index id = 0; id < padded.NumberOfSamples(); ++id)
  {
    const auto ijk = padded.PointIndex(id);
    s.Padded[static_cast<size_t>(id)] = bcc::TwoLatticeExtendedCoefficient(
      box, s.C.data(), s.Result, bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]));
  }
  s.Grid.Data = s.Padded.data();
  s.Grid.Box = padded;
  s.Spline.Prepare(&s.Grid);
}

bcc::Extent OddBox()
{
  bcc::Extent box;
  // Odd extents and an odd first plane.
  box.Lo[0] = -2;
  box.Hi[0] = 6;
  box.Lo[1] = 1;
  box.Hi[1] = 7;
  box.Lo[2] = 3;
  box.Hi[2] = 16;
  return box;
}

void TestSolveReproducesSamples()
{
  const bcc::Extent box = OddBox();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> f(static_cast<size_t>(box.NumberOfSamples()));
  for (double& v : f)
  {
    v = uniform(rng);
  }
  for (double lambda : { 1e-1, 3e-2 })
  {
    Solved s, t;
    Solve(box, f, lambda, Serial, s);
    Solve(box, f, lambda, Chunked, t);
    CHECK(s.Result.Converged);
    CHECK(s.C == t.C);
    // A c + lambda R c = f - l at every sample, so s(x_j) = f_j - lambda (R c)_j.
    std::vector<double> smooth(s.C.size()), scratch(s.C.size()), halo;
    ApplyTwoLatticeSmoothing(box, s.C.data(), smooth.data(), scratch.data(), halo, Serial);
    double worst = 0.0, misfit = 0.0;
    for (Index id = 0; id < box.NumberOfSamples(); ++id)
    {
      const auto ijk = box.PointIndex(id);
      const Lattice3 L = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
      const double x[3] = { double(L[0]), double(L[1]), double(L[2]) };
      const double value = s.Spline.Evaluate(x, nullptr);
      const size_t k = static_cast<size_t>(id);
      worst = std::max(worst, std::abs(value + lambda * smooth[k] - f[k]));
      misfit = std::max(misfit, std::abs(value - f[k]));
    }
    CHECK(worst < 1e-10);
    // White noise is not band-limited: the regularisation shows.
    CHECK(misfit > 1e-3);
  }
}

void TestLinearPrecision()
{
  const bcc::Extent box = OddBox();
  auto linear = [](const double L[3]) { return 0.3 * L[0] - 1.1 * L[1] + 0.7 * L[2] + 2.0; };
  std::vector<double> f(static_cast<size_t>(box.NumberOfSamples()));
  for (Index id = 0; id < box.NumberOfSamples(); ++id)
  {
    const auto ijk = box.PointIndex(id);
    const Lattice3 L = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
    const double x[3] = { double(L[0]), double(L[1]), double(L[2]) };
    f[static_cast<size_t>(id)] = linear(x);
  }
  Solved s;
  Solve(box, f, 1e-3, Serial, s);
  CHECK(s.Result.Converged);
  std::mt19937 rng(3);
  double worst = 0.0, worstGradient = 0.0;
  for (int n = 0; n < 2000; ++n)
  {
    double L[3];
    for (int a = 0; a < 3; ++a)
    {
      std::uniform_real_distribution<double> u(
        double(box.LatticeLo(a)), double(box.LatticeHi(a)));
      L[a] = u(rng);
    }
    double g[3];
    const double value = s.Spline.Evaluate(L, g);
    worst = std::max(worst, std::abs(value - linear(L)));
    worstGradient = std::max({ worstGradient, std::abs(g[0] - 0.3), std::abs(g[1] + 1.1),
      std::abs(g[2] - 0.7) });
  }
  CHECK(worst < 1e-11);
  CHECK(worstGradient < 1e-11);
}

// The regulariser annihilates polynomials of degree <= 7, so a cubic is
// reproduced exactly away from the faces (the mirror's effect decays into
// the volume).
void TestCubicPrecision()
{
  bcc::Extent box;
  box.Lo[0] = box.Lo[1] = 0;
  box.Hi[0] = box.Hi[1] = 21;
  box.Lo[2] = 1;
  box.Hi[2] = 44;
  auto cubic = [](const double L[3])
  {
    return 1e-3 * (L[0] * L[0] * L[1] - 2.0 * L[2] * L[2] * L[2] + 3.0 * L[0] * L[1] * L[2]) +
      0.01 * L[1] * L[1] - 0.2 * L[0] + 1.0;
  };
  std::vector<double> f(static_cast<size_t>(box.NumberOfSamples()));
  for (Index id = 0; id < box.NumberOfSamples(); ++id)
  {
    const auto ijk = box.PointIndex(id);
    const Lattice3 L = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
    const double x[3] = { double(L[0]), double(L[1]), double(L[2]) };
    f[static_cast<size_t>(id)] = cubic(x);
  }
  Solved s;
  Solve(box, f, 3e-2, Serial, s);
  CHECK(s.Result.Converged);
  std::mt19937 rng(5);
  // The centre: about 10 T (20 doubled units) from every face.
  std::uniform_real_distribution<double> ux(19.0, 25.0), uz(19.0, 26.0);
  double worst = 0.0, scale = 0.0;
  for (int n = 0; n < 500; ++n)
  {
    const double L[3] = { ux(rng), ux(rng), uz(rng) };
    worst = std::max(worst, std::abs(s.Spline.Evaluate(L, nullptr) - cubic(L)));
    scale = std::max(scale, std::abs(cubic(L)));
  }
  std::printf("cubic reproduction in the centre: max error %.2e (field scale %.2e)\n", worst,
    scale);
  // Measured: 7e-6 relative about 10 T from the faces, 7e-8 at 15 T (the
  // mirror's effect shrinks about 2.5x per T).
  CHECK(worst < 2e-5 * scale);
}

void TestGradientAndContinuity()
{
  const bcc::Extent box = OddBox();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  std::vector<double> f(static_cast<size_t>(box.NumberOfSamples()));
  for (double& v : f)
  {
    v = uniform(rng);
  }
  Solved s;
  Solve(box, f, 3e-2, Serial, s);
  // Gradient against central differences.
  double worst = 0.0;
  for (int n = 0; n < 300; ++n)
  {
    double L[3];
    for (int a = 0; a < 3; ++a)
    {
      std::uniform_real_distribution<double> u(
        double(box.LatticeLo(a)) + 0.1, double(box.LatticeHi(a)) - 0.1);
      L[a] = u(rng);
    }
    double g[3];
    s.Spline.Evaluate(L, g);
    for (int a = 0; a < 3; ++a)
    {
      const double h = 1e-5;
      double Lp[3] = { L[0], L[1], L[2] }, Lm[3] = { L[0], L[1], L[2] };
      Lp[a] += h;
      Lm[a] -= h;
      const double fd =
        (s.Spline.Evaluate(Lp, nullptr) - s.Spline.Evaluate(Lm, nullptr)) / (2.0 * h);
      worst = std::max(worst, std::abs(fd - g[a]));
    }
  }
  CHECK(worst < 1e-7);
  // Value and gradient continuous across the cell faces of both sub-lattices
  // (even and odd L along every axis).
  double jump = 0.0;
  for (Index face = 0; face < 6; ++face)
  {
    for (int a = 0; a < 3; ++a)
    {
      double L[3] = { 1.3, 3.7, 8.4 };
      L[a] = double(face + (a < 2 ? 0 : 6));
      double Lp[3] = { L[0], L[1], L[2] }, Lm[3] = { L[0], L[1], L[2] };
      Lp[a] = std::nextafter(L[a], 1e9);
      Lm[a] = std::nextafter(L[a], -1e9);
      double gp[3], gm[3];
      const double vp = s.Spline.Evaluate(Lp, gp), vm = s.Spline.Evaluate(Lm, gm);
      jump = std::max({ jump, std::abs(vp - vm), std::abs(gp[0] - gm[0]),
        std::abs(gp[1] - gm[1]), std::abs(gp[2] - gm[2]) });
    }
  }
  CHECK(jump < 1e-12);
}

// The extrapolation extends cubic polynomials exactly (per sub-lattice
// line), keeps the volume's own samples, and leaves small volumes alone.
void TestExtrapolation()
{
  const bcc::Extent box = OddBox();
  auto cubic = [](const Lattice3& L)
  {
    const double x = double(L[0]), y = double(L[1]), z = double(L[2]);
    return 1e-3 * (x * x * y - 2.0 * z * z * z + 3.0 * x * y * z) + 0.01 * y * y - 0.2 * x + 1.0;
  };
  std::vector<double> f(static_cast<size_t>(box.NumberOfSamples()));
  for (Index id = 0; id < box.NumberOfSamples(); ++id)
  {
    const auto ijk = box.PointIndex(id);
    f[static_cast<size_t>(id)] = cubic(bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]));
  }
  std::vector<double> extended;
  bcc::Extent big;
  CHECK(bcc::ExtrapolateSamples(box, f.data(), 2, extended, big)); // 2 layers: a stronger check
  CHECK(big.Lo[0] == box.Lo[0] - 2 && big.Hi[1] == box.Hi[1] + 2 && big.Lo[2] == box.Lo[2] - 4 &&
    big.Hi[2] == box.Hi[2] + 4);
  CHECK(extended.size() == static_cast<size_t>(big.NumberOfSamples()));
  double worst = 0.0;
  for (Index id = 0; id < big.NumberOfSamples(); ++id)
  {
    const auto ijk = big.PointIndex(id);
    const double expected = cubic(bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]));
    worst = std::max(worst, std::abs(extended[static_cast<size_t>(id)] - expected));
    if (box.ContainsIndex(ijk[0], ijk[1], ijk[2]))
    {
      CHECK(extended[static_cast<size_t>(id)] == f[box.PointId(ijk[0], ijk[1], ijk[2])]);
    }
  }
  CHECK(worst < 1e-9);
  bcc::Extent thin = box;
  thin.Hi[2] = thin.Lo[2] + 6; // 7 planes: 3 of one sub-lattice
  std::vector<double> g(static_cast<size_t>(thin.NumberOfSamples()), 1.0);
  CHECK(!bcc::ExtrapolateSamples(thin, g.data(), 2, extended, big));
  CHECK(big.Lo[2] == thin.Lo[2] && extended.size() == g.size());
}

// The direct solve (cosine transforms) against conjugate gradients on the
// tap-by-tap mirrored operator: equal to 1e-6 relative, for boxes of both
// first-plane parities and even and odd plane counts, in double; the float
// solve within 1e-4 of it.
void TestDirectEqualsConjugateGradients()
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  const Index boxes[4][6] = { { -2, 6, 1, 7, 3, 16 }, { 0, 5, 0, 3, 0, 10 },
    { 1, 2, -3, 3, -4, 4 }, { 0, 9, 0, 8, 1, 2 } };
  for (const auto& e : boxes)
  {
    bcc::Extent box;
    for (int a = 0; a < 3; ++a)
    {
      box.Lo[a] = e[2 * a];
      box.Hi[a] = e[2 * a + 1];
    }
    std::vector<double> f(static_cast<size_t>(box.NumberOfSamples()));
    for (double& v : f)
    {
      v = uniform(rng);
    }
    for (double lambda : { 0.1, 0.03 })
    {
      std::vector<double> direct(f.size()), reference(f.size());
      std::vector<float> single(f.size());
      const auto rd = bcc::SolveTwoLatticeInterpolation(box, f.data(), direct.data(), lambda, Serial);
      const auto rc =
        SolveTwoLatticeByCG(box, f.data(), reference.data(), lambda, 1e-13, 5000, Serial);
      const auto rf = bcc::SolveTwoLatticeInterpolation(box, f.data(), single.data(), lambda, Chunked);
      CHECK(rd.Converged && rc.Converged && rf.Converged);
      double worst = 0.0, worstFloat = 0.0, size = 0.0;
      for (size_t id = 0; id < f.size(); ++id)
      {
        worst = std::max(worst, std::abs(direct[id] - reference[id]));
        worstFloat = std::max(worstFloat, std::abs(double(single[id]) - direct[id]));
        size = std::max(size, std::abs(reference[id]));
      }
      std::printf("direct vs CG (%lld x %lld x %lld, lambda %g): %.3g, float %.3g (max |c| %.3g)\n",
        static_cast<long long>(box.Dimension(0)), static_cast<long long>(box.Dimension(1)),
        static_cast<long long>(box.Dimension(2)), lambda, worst, worstFloat, size);
      CHECK(worst <= 1e-6 * size);
      CHECK(worstFloat <= 1e-4 * size);
    }
  }
}

void TestRefusals()
{
  bcc::Extent box = OddBox();
  std::vector<double> f(static_cast<size_t>(box.NumberOfSamples()), 1.0);
  std::vector<double> c(f.size());
  // lambda must be positive.
  CHECK(!bcc::SolveTwoLatticeInterpolation(box, f.data(), c.data(), 0.0, Serial).Converged);
  // A non-finite sample: not solved.
  f[5] = std::nan("");
  CHECK(!bcc::SolveTwoLatticeInterpolation(box, f.data(), c.data(), 1e-3, Serial).Converged);
  f[5] = 1.0;
  // One plane: no trend fit, nothing computed.
  box.Hi[2] = box.Lo[2];
  CHECK(!bcc::SolveTwoLatticeInterpolation(box, f.data(), c.data(), 1e-3, Serial).Converged);
}
}

int main()
{
  TestStencil();
  TestSymbol();
  TestSolveReproducesSamples();
  TestDirectEqualsConjugateGradients();
  TestLinearPrecision();
  TestCubicPrecision();
  TestGradientAndContinuity();
  TestExtrapolation();
  TestRefusals();
  if (Failures)
  {
    std::printf("%d check(s) failed\n", Failures);
    return EXIT_FAILURE;
  }
  std::printf("all checks passed\n");
  return EXIT_SUCCESS;
}
