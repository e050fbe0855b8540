// Unit tests of the VTK-free interpolation prefilter of the quintic box
// spline (Core/bccBoxSplinePrefilter.h), built and run without VTK: the
// stencil against the exact kernel at every site, the symbol's bounds, the
// mirror extension, convergence of the solver, sample reproduction at every
// sample (boundary included, on a box whose transforms take every FFT path)
// and cubic reproduction in the interior.
#include "bccCoreTest.h"
#include "bccBoxSplinePrefilter.h"
#include "bccReconstructionBoxSpline.h"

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

// A serial parallel-for, and one that splits the planes in small chunks
// (the result must not depend on the split).
const auto Serial = [](Index b, Index e, const auto& body) { body(b, e); };
const auto Chunked = [](Index b, Index e, const auto& body)
{
  for (Index s = b; s < e; s += 3)
  {
    body(s, std::min(e, s + 3));
  }
};

void TestStencil()
{
  const auto st = bcc::BoxSplineInterpolationStencil::Compute();
  CHECK(std::abs(st.Centre - 0.4) < 1e-14);
  CHECK(std::abs(st.Nearest - 0.05) < 1e-14);
  CHECK(std::abs(st.Second - 1.0 / 30.0) < 1e-14);
  // Every other site carries zero, and the 15 values sum to one.
  double sum = 0.0;
  int nonZero = 0;
  for (Index X = -6; X <= 6; ++X)
    for (Index Y = -6; Y <= 6; ++Y)
      for (Index Z = -6; Z <= 6; ++Z)
      {
        if (((X ^ Y) & 1) || ((Y ^ Z) & 1))
        {
          continue;
        }
        const double L[3] = { double(X), double(Y), double(Z) };
        const double k = bcc::QuinticBoxSplineKernel(L, nullptr);
        const Index m = std::max({ std::abs(X), std::abs(Y), std::abs(Z) });
        const Index l1 = std::abs(X) + std::abs(Y) + std::abs(Z);
        const double expected =
          l1 == 0 ? st.Centre : (m == 1 ? st.Nearest : (l1 == 2 ? st.Second : 0.0));
        CHECK(std::abs(k - expected) < 1e-15);
        nonZero += k != 0.0;
        sum += k;
      }
  CHECK(nonZero == 15);
  CHECK(std::abs(sum - 1.0) < 1e-14);
  // The symbol lies in [1/5, 1] (positive definite, condition number 5).
  double lo = 1e300, hi = -1e300;
  const int n = 48;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b)
      for (int c = 0; c <= n; ++c)
      {
        const double w[3] = { M_PI * a / n, M_PI * b / n, M_PI * c / n };
        const double s = st.Symbol(w);
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
  // The symbol from the cosines (SolveMirroredConvolution's form) is the
  // DFT of the 15 taps.
  for (int n2 = 0; n2 < 200; ++n2)
  {
    const double w[3] = { 0.037 * n2, 0.5 - 0.021 * n2, 0.013 * n2 * n2 };
    double dft = st.Centre;
    for (const Lattice3& d : bcc::NearestNeighbourOffsets())
    {
      dft += st.Nearest * std::cos(w[0] * d[0] + w[1] * d[1] + w[2] * d[2]);
    }
    for (const Lattice3& d : bcc::SecondNeighbourOffsets())
    {
      dft += st.Second * std::cos(w[0] * d[0] + w[1] * d[1] + w[2] * d[2]);
    }
    const double c[3] = { std::cos(w[0]), std::cos(w[1]), std::cos(w[2]) };
    CHECK(std::abs(st.SymbolOfCosines(c) - dft) < 1e-14);
  }
  std::printf("symbol range [%.6f, %.6f]\n", lo, hi);
  CHECK(std::abs(lo - 0.2) < 1e-12 && std::abs(hi - 1.0) < 1e-12);
  // Preconditioned by the quasi-interpolation filter Q: symbol of Q A in
  // [1/3, 1], condition number 3 (file doc of bccBoxSplinePrefilter.h).
  double qlo = 1e300, qhi = -1e300;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; b <= n; ++b)
      for (int c = 0; c <= n; ++c)
      {
        const double w[3] = { M_PI * a / n, M_PI * b / n, M_PI * c / n };
        const double q = 5.0 / 3.0 - 2.0 / 3.0 * std::cos(w[0]) * std::cos(w[1]) * std::cos(w[2]);
        qlo = std::min(qlo, q * st.Symbol(w));
        qhi = std::max(qhi, q * st.Symbol(w));
      }
  CHECK(std::abs(qlo - 1.0 / 3.0) < 1e-12 && std::abs(qhi - 1.0) < 1e-12);
}

void TestMirror()
{
  bcc::Extent box;
  box.Lo[0] = -3, box.Hi[0] = 2, box.Lo[1] = 1, box.Hi[1] = 4, box.Lo[2] = -5, box.Hi[2] = 2;
  std::mt19937 rng(3);
  std::uniform_int_distribution<Index> d(-40, 40);
  for (int n = 0; n < 2000; ++n)
  {
    const Index Z = d(rng), p = Z & 1;
    const Lattice3 L = { 2 * d(rng) + p, 2 * d(rng) + p, Z };
    const Lattice3 M = bcc::MirrorIntoBox(box, L);
    CHECK(box.Contains(M));
    CHECK(((M[0] ^ M[2]) & 1) == 0 && ((M[1] ^ M[2]) & 1) == 0); // a lattice site
    if (box.Contains(L))
    {
      CHECK(M == L);
    }
    // Invariant under each mirror reflection.
    for (int a = 0; a < 3; ++a)
    {
      Lattice3 R = L, S = L;
      R[a] = 2 * box.LatticeLo(a) - L[a];
      S[a] = 2 * box.LatticeHi(a) - L[a];
      CHECK(bcc::MirrorIntoBox(box, R) == M && bcc::MirrorIntoBox(box, S) == M);
    }
  }
}

struct Samples
{
  bcc::Extent Box;
  std::vector<double> Values;
  template <typename F>
  Samples(const Index lo[3], const Index hi[3], F f)
  {
    for (int a = 0; a < 3; ++a)
    {
      Box.Lo[a] = lo[a];
      Box.Hi[a] = hi[a];
    }
    Values.resize(static_cast<size_t>(Box.NumberOfSamples()));
    for (Index id = 0; id < Box.NumberOfSamples(); ++id)
    {
      const auto ijk = Box.PointIndex(id);
      const Lattice3 S = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
      const double L[3] = { double(S[0]), double(S[1]), double(S[2]) };
      Values[static_cast<size_t>(id)] = f(L);
    }
  }
};

// sum_m c_m K(L - L_m) over the extended coefficients, by brute force.
double Reconstruct(const bcc::Extent& box,
  const std::vector<double>& c,
  const bcc::PrefilterResult& result,
  const double L[3])
{
  double v = 0.0;
  const Index X0 = Index(std::floor(L[0])), Y0 = Index(std::floor(L[1])),
              Z0 = Index(std::floor(L[2]));
  for (Index X = X0 - 4; X <= X0 + 5; ++X)
    for (Index Y = Y0 - 4; Y <= Y0 + 5; ++Y)
      for (Index Z = Z0 - 4; Z <= Z0 + 5; ++Z)
      {
        if (((X ^ Y) & 1) || ((Y ^ Z) & 1))
        {
          continue;
        }
        const double d[3] = { L[0] - X, L[1] - Y, L[2] - Z };
        const double k = bcc::QuinticBoxSplineKernel(d, nullptr);
        if (k != 0.0)
        {
          v += k * bcc::ExtendedCoefficient(box, c.data(), result, { X, Y, Z });
        }
      }
  return v;
}

double Cubic(const double L[3])
{
  return 0.5 + 0.2 * L[0] - 0.1 * L[1] + 0.3 * L[2] + 0.05 * L[0] * L[0] - 0.02 * L[1] * L[2] +
    0.03 * L[2] * L[2] + 0.004 * L[0] * L[1] * L[2] - 0.002 * L[0] * L[0] * L[0] +
    0.001 * L[1] * L[1] * L[2];
}

void TestSolve()
{
  // Negative, odd-parity-starting indices; a wave with structure at the boundary.
  const Index lo[3] = { -5, -2, -7 }, hi[3] = { 4, 6, 10 };
  auto wave = [](const double L[3])
  { return std::sin(0.9 * L[0] + 0.4 * L[1]) * std::cos(0.7 * L[2]) + 0.05 * L[2]; };
  Samples s(lo, hi, wave);
  std::vector<double> c(s.Values.size()), c2(s.Values.size());
  const auto r =
    bcc::SolveBoxSplineInterpolation(s.Box, s.Values.data(), c.data(), Serial);
  CHECK(r.Converged);
  const auto r2 =
    bcc::SolveBoxSplineInterpolation(s.Box, s.Values.data(), c2.data(), Chunked);
  CHECK(r2.Converged && c2 == c); // independent of the split
  // Reproduction at every sample, boundary ones included.
  double worst = 0.0;
  for (Index id = 0; id < s.Box.NumberOfSamples(); ++id)
  {
    const auto ijk = s.Box.PointIndex(id);
    const Lattice3 S = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
    const double L[3] = { double(S[0]), double(S[1]), double(S[2]) };
    worst = std::max(worst, std::abs(Reconstruct(s.Box, c, r, L) - s.Values[size_t(id)]));
  }
  std::printf("wave: max sample reproduction error %.3g\n", worst);
  CHECK(worst < 1e-10);
  // The evaluator of bccReconstructionBoxSpline.h on the extended
  // coefficients of a padded box (as vtkBCCQuinticBoxSplineInterpolator
  // stores them: 3 indices along x and y, 4 planes) agrees with the
  // brute-force sum everywhere within the sample range.
  bcc::Extent padded = s.Box;
  for (int a = 0; a < 3; ++a)
  {
    padded.Lo[a] -= a < 2 ? 3 : 4;
    padded.Hi[a] += a < 2 ? 3 : 4;
  }
  std::vector<double> pc(static_cast<size_t>(padded.NumberOfSamples()));
  for (Index id = 0; id < padded.NumberOfSamples(); ++id)
  {
    const auto ijk = padded.PointIndex(id);
    pc[size_t(id)] =
      bcc::ExtendedCoefficient(s.Box, c.data(), r, bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]));
  }
  bcc::SampleGrid cg;
  cg.Data = pc.data();
  cg.Box = padded;
  bcc::QuinticBoxSpline spline;
  spline.Prepare(&cg, false);
  std::mt19937 rng(7);
  for (int n = 0; n < 300; ++n)
  {
    double L[3];
    for (int a = 0; a < 3; ++a)
    {
      L[a] = std::uniform_real_distribution<double>(s.Box.LatticeLo(a), s.Box.LatticeHi(a))(rng);
    }
    CHECK(std::abs(spline.Evaluate(L, nullptr) - Reconstruct(s.Box, c, r, L)) < 1e-12);
  }

  // Linear fields: reproduced everywhere in the sample range, no iteration
  // beyond rounding noise.
  auto linear = [](const double L[3]) { return 0.3 * L[0] - 1.7 * L[1] + 0.9 * L[2] + 2.5; };
  Samples lin(lo, hi, linear);
  std::vector<double> cl(lin.Values.size());
  const auto rl =
    bcc::SolveBoxSplineInterpolation(lin.Box, lin.Values.data(), cl.data(), Serial);
  CHECK(rl.Converged && std::abs(rl.Trend[0] - 0.3) < 1e-12 &&
    std::abs(rl.Trend[1] + 1.7) < 1e-12 && std::abs(rl.Trend[2] - 0.9) < 1e-12 &&
    std::abs(rl.Trend[3] - 2.5) < 1e-12);
  double worstLinear = 0.0;
  for (int n = 0; n < 300; ++n)
  {
    double L[3];
    for (int a = 0; a < 3; ++a)
    {
      L[a] =
        std::uniform_real_distribution<double>(lin.Box.LatticeLo(a), lin.Box.LatticeHi(a))(rng);
    }
    worstLinear = std::max(worstLinear, std::abs(Reconstruct(lin.Box, cl, rl, L) - linear(L)));
  }
  std::printf("linear: max error in the whole sample range %.3g\n", worstLinear);
  CHECK(worstLinear < 1e-11);
  // Too few samples along an axis: refused.
  const Index thinHi[3] = { -5, 6, 10 };
  Samples thin(lo, thinHi, linear);
  std::vector<double> ct(thin.Values.size());
  CHECK(
    !bcc::SolveBoxSplineInterpolation(thin.Box, thin.Values.data(), ct.data(), Serial)
      .Converged);

  // Cubic reproduction away from the boundary (its influence decays
  // geometrically with the distance).
  const Index clo[3] = { -12, -11, -24 }, chi[3] = { 11, 12, 23 };
  Samples cub(clo, chi, Cubic);
  std::vector<double> cc(cub.Values.size());
  const auto rc =
    bcc::SolveBoxSplineInterpolation(cub.Box, cub.Values.data(), cc.data(), Serial);
  CHECK(rc.Converged);
  double worstCubic = 0.0;
  for (int n = 0; n < 300; ++n)
  {
    double L[3];
    for (int a = 0; a < 3; ++a)
    {
      L[a] = std::uniform_real_distribution<double>(-8.0, 8.0)(rng);
    }
    worstCubic = std::max(worstCubic,
      std::abs(Reconstruct(cub.Box, cc, rc, L) - Cubic(L)) / (1.0 + std::abs(Cubic(L))));
  }
  std::printf("cubic: max relative error in the interior %.3g\n", worstCubic);
  CHECK(worstCubic < 1e-8);

  // Zero samples: zero coefficients, no iteration. Non-finite samples: not converged.
  std::vector<double> zero(s.Values.size(), 0.0), cz(s.Values.size(), 1.0);
  const auto rz =
    bcc::SolveBoxSplineInterpolation(s.Box, zero.data(), cz.data(), Serial);
  CHECK(rz.Converged &&
    std::all_of(cz.begin(), cz.end(), [](double v) { return v == 0.0; }));
  s.Values[17] = std::nan("");
  const auto rn =
    bcc::SolveBoxSplineInterpolation(s.Box, s.Values.data(), c.data(), Serial);
  CHECK(!rn.Converged);
}

// The mirrored stencil applied to the extended coefficients at every sample,
// minus the sample (the interpolation conditions' residual), worst |.|.
template <typename T>
double WorstResidual(const Samples& s, const std::vector<T>& c, const bcc::PrefilterResult& r)
{
  const auto st = bcc::BoxSplineInterpolationStencil::Compute();
  double worst = 0.0;
  for (Index id = 0; id < s.Box.NumberOfSamples(); ++id)
  {
    const auto ijk = s.Box.PointIndex(id);
    const Lattice3 L = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
    double v = st.Centre * bcc::ExtendedCoefficient(s.Box, c.data(), r, L);
    for (const Lattice3& d : bcc::NearestNeighbourOffsets())
    {
      v += st.Nearest *
        bcc::ExtendedCoefficient(s.Box, c.data(), r, { L[0] + d[0], L[1] + d[1], L[2] + d[2] });
    }
    for (const Lattice3& d : bcc::SecondNeighbourOffsets())
    {
      v += st.Second *
        bcc::ExtendedCoefficient(s.Box, c.data(), r, { L[0] + d[0], L[1] + d[1], L[2] + d[2] });
    }
    worst = std::max(worst, std::abs(v - s.Values[size_t(id)]));
  }
  return worst;
}

// The direct solver on a box whose cosine transforms take every path of
// bccFourierTransform.h: along x 8 sites (length 15 = 3 5, mixed radix),
// along y 45 (length 89, prime: Bluestein with 45 outputs), along z 43
// planes (length 84 = 4 3 7, the direct radix-7 butterfly); the samples are
// reproduced, in double and in float, and the result does not depend on the
// split into ranges.
void TestSolveTransformPaths()
{
  CHECK(bcc::FourierTransform(15, 8).WorkLength() == 15);
  CHECK(bcc::FourierTransform(89, 45).WorkLength() > 89);
  CHECK(bcc::FourierTransform(84, 43).WorkLength() == 84);
  const Index lo[3] = { -3, 2, -20 }, hi[3] = { 4, 46, 22 };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 255.0);
  Samples s(lo, hi, [&](const double*) { return u(rng); });
  std::vector<double> c(s.Values.size()), cs(s.Values.size());
  std::vector<float> cf(s.Values.size());
  const auto r = bcc::SolveBoxSplineInterpolation(s.Box, s.Values.data(), c.data(), Chunked);
  const auto rs = bcc::SolveBoxSplineInterpolation(s.Box, s.Values.data(), cs.data(), Serial);
  const auto rf = bcc::SolveBoxSplineInterpolation(s.Box, s.Values.data(), cf.data(), Serial);
  CHECK(r.Converged && rs.Converged && rf.Converged && c == cs);
  const double worst = WorstResidual(s, c, r), worstFloat = WorstResidual(s, cf, rf);
  double scale = 0.0, floatDifference = 0.0;
  for (size_t k = 0; k < c.size(); ++k)
  {
    scale = std::max(scale, std::abs(c[k]));
    floatDifference = std::max(floatDifference, std::abs(double(cf[k]) - c[k]));
  }
  std::printf("8 x 45 x 43: max residual %.3g (float %.3g), float - double %.3g of %.3g\n",
    worst, worstFloat, floatDifference, scale);
  CHECK(worst < 1e-10);
  CHECK(floatDifference < 1e-6 * scale);
  CHECK(worstFloat < 1e-5 * 255.0);
}
}

int main()
{
  TestStencil();
  TestMirror();
  TestSolve();
  TestSolveTransformPaths();
  std::printf("TestBoxSplinePrefilter: %s (%d failures)\n", Failures ? "FAILED" : "OK", Failures);
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
