// Unit tests of the VTK-free orthogonal-projection prefilters
// (Core/bccProjectionPrefilter.h, Core/bccFourierTransform.h), built and run
// without VTK: the FFT against the direct sum, the box spline's
// autocorrelation samples against their defining properties and the alias
// sum of the Fourier transform, the Brillouin-zone folding, the projection
// symbol (value, order, continuity across the zone), the FIR fit's stated
// error, and the exact projections on mirror-symmetric plane waves (BCC)
// and odd sine waves (Cartesian), where the result is known in closed form.
#include "bccCoreTest.h"
#include "bccProjectionPrefilter.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace
{
using bcc::Index;
using bcc::Lattice3;
using Complex = std::complex<double>;
const double Pi = 3.14159265358979323846;

const auto Serial = [](Index b, Index e, const auto& body) { body(b, e); };
const auto Chunked = [](Index b, Index e, const auto& body)
{
  for (Index s = b; s < e; s += 3)
  {
    body(s, std::min(e, s + 3));
  }
};

void TestFourierTransform()
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // Powers of two, 2-3-5-smooth lengths (mixed radix), lengths with a prime
  // factor above 5 (direct butterfly: 7, 28, 121) and primes or large prime
  // factors (Bluestein: 89, 241, 1445 = 5 17 17, 2892 = 4 3 241), each with
  // every output, about half of them (the mirror cosine transforms) and one.
  for (std::size_t n : { 1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u, 9u, 15u, 16u, 25u, 28u, 45u, 89u, 100u,
         121u, 241u, 360u, 1445u, 2892u })
  {
    for (std::size_t outputs : { n, (n + 1) / 2, std::size_t(1) })
    {
      std::vector<Complex> x(n);
      for (Complex& v : x)
      {
        v = Complex(u(rng), u(rng));
      }
      // Stride 2: the transform must touch every other value only, and of
      // those only the first `outputs`.
      std::vector<Complex> strided(2 * n, Complex(7.0, 7.0));
      for (std::size_t k = 0; k < n; ++k)
      {
        strided[2 * k] = x[k];
      }
      std::vector<Complex> inverse = strided;
      const bcc::FourierTransform transform(n, outputs);
      CHECK(transform.OutputSize() == outputs);
      std::vector<Complex> scratch(transform.ScratchSize());
      transform.Forward(strided.data(), 2, scratch.data());
      transform.Inverse(inverse.data(), 2, scratch.data());
      double worst = 0.0, worstInverse = 0.0, untouched = 0.0;
      for (std::size_t m = 0; m < n; ++m)
      {
        Complex direct(0.0, 0.0);
        for (std::size_t k = 0; k < n; ++k)
        {
          direct += x[k] * std::polar(1.0, -2.0 * Pi * static_cast<double>((m * k) % n) / n);
        }
        if (m < outputs)
        {
          worst = std::max(worst, std::abs(direct - strided[2 * m]));
          // The inverse of x is conj(Forward(conj x)) / n.
          Complex conjugate(0.0, 0.0);
          for (std::size_t k = 0; k < n; ++k)
          {
            conjugate += x[k] * std::polar(1.0, 2.0 * Pi * static_cast<double>((m * k) % n) / n);
          }
          worstInverse =
            std::max(worstInverse, std::abs(conjugate / static_cast<double>(n) - inverse[2 * m]));
        }
        else
        {
          untouched = std::max(untouched, std::abs(strided[2 * m] - x[m]));
          untouched = std::max(untouched, std::abs(inverse[2 * m] - x[m]));
        }
        untouched = std::max(untouched, std::abs(strided[2 * m + 1] - Complex(7.0, 7.0)));
      }
      if (outputs == n)
      {
        transform.Inverse(strided.data(), 2, scratch.data());
        double roundTrip = 0.0;
        for (std::size_t k = 0; k < n; ++k)
        {
          roundTrip = std::max(roundTrip, std::abs(strided[2 * k] - x[k]));
        }
        CHECK(roundTrip < 1e-12);
      }
      if (outputs != 1 || n <= 2)
      {
        std::printf("FFT n = %4zu, %4zu outputs (work length %4zu): max |FFT - direct| %.2e, "
                    "inverse %.2e\n",
          n, outputs, transform.WorkLength(), worst, worstInverse);
      }
      CHECK(worst < 1e-11 * static_cast<double>(n));
      CHECK(worstInverse < 1e-13);
      CHECK(untouched == 0.0);
    }
  }
  // The plans: smooth lengths directly, large prime factors by Bluestein at
  // a length of at least N + outputs - 1.
  CHECK(bcc::FourierTransform(360).WorkLength() == 360);
  CHECK(bcc::FourierTransform(28).WorkLength() == 28);
  CHECK(bcc::FourierTransform(2892, 1447).WorkLength() >= 2892 + 1447 - 1);
  CHECK(bcc::FourierTransform(2892, 1447).WorkLength() < 2 * 2892 - 1);
}

/** sum over the dual lattice (|n_a| <= reach, even sum) of M^(w + pi n)^power. */
double AliasSum(const double w[3], int power, int reach)
{
  double sum = 0.0;
  for (int a = -reach; a <= reach; ++a)
  {
    for (int b = -reach; b <= reach; ++b)
    {
      for (int c = -reach; c <= reach; ++c)
      {
        if ((a + b + c) % 2 != 0)
        {
          continue;
        }
        const double v[3] = { w[0] + Pi * a, w[1] + Pi * b, w[2] + Pi * c };
        sum += std::pow(bcc::QuinticBoxSplineFourierTransform(v), power);
      }
    }
  }
  return sum;
}

void TestAutocorrelation()
{
  const auto& table = bcc::BoxSplineAutocorrelation::Get();
  // Every site with a non-zero value is within the reach, the values are
  // positive, symmetric, and sum to 4 = (integral K)^2 / (volume per site).
  double sum = 0.0;
  int sites = 0;
  for (Index X = -8; X <= 8; ++X)
  {
    for (Index Y = -8; Y <= 8; ++Y)
    {
      for (Index Z = -8; Z <= 8; ++Z)
      {
        if ((X - Y) % 2 != 0 || (X - Z) % 2 != 0)
        {
          continue;
        }
        const double v = bcc::BoxSplineAutocorrelation::Evaluate({ X, Y, Z });
        CHECK(v >= 0.0);
        if (v > 0.0)
        {
          ++sites;
          CHECK(std::abs(X) <= table.Reach && std::abs(Y) <= table.Reach &&
            std::abs(Z) <= table.Reach);
          CHECK(std::abs(v - bcc::BoxSplineAutocorrelation::Evaluate({ -Y, Z, X })) < 1e-15);
        }
        sum += v;
      }
    }
  }
  std::printf("autocorrelation: %d sites, sum %.15f\n", sites, sum);
  CHECK(sites == 175);
  CHECK(std::abs(sum - 4.0) < 1e-12);
  // Its symbol is the alias sum of M^2 (an independent evaluation), and the
  // kernel's own sampled symbol that of M (checked at a coarser tolerance: the
  // alias sum of M converges slowly).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-Pi, Pi);
  const auto stencil = bcc::BoxSplineInterpolationStencil::Compute();
  double worstA = 0.0, worstS = 0.0;
  for (int t = 0; t < 40; ++t)
  {
    const double w[3] = { u(rng), u(rng), u(rng) };
    worstA = std::max(worstA, std::abs(table.Symbol(w) - AliasSum(w, 2, 6)));
    worstS = std::max(worstS, std::abs(stencil.Symbol(w) - AliasSum(w, 1, 6)));
  }
  std::printf("autocorrelation symbol vs alias sum: %.2e (sampled kernel: %.2e)\n", worstA, worstS);
  CHECK(worstA < 1e-8);
  CHECK(worstS < 1e-3);
}

void TestZoneAndSymbol()
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int t = 0; t < 2000; ++t)
  {
    const double w[3] = { u(rng), u(rng), u(rng) };
    double z[3], zz[3];
    bcc::FoldIntoBrillouinZone(w, z);
    // In the zone, by a dual-lattice vector, and folding again keeps it.
    CHECK(std::abs(z[0]) + std::abs(z[1]) <= Pi + 1e-12);
    CHECK(std::abs(z[0]) + std::abs(z[2]) <= Pi + 1e-12);
    CHECK(std::abs(z[1]) + std::abs(z[2]) <= Pi + 1e-12);
    double n[3];
    for (int a = 0; a < 3; ++a)
    {
      n[a] = (w[a] - z[a]) / Pi;
      CHECK(std::abs(n[a] - std::round(n[a])) < 1e-9);
    }
    CHECK(std::fmod(std::abs(std::round(n[0]) + std::round(n[1]) + std::round(n[2])), 2.0) == 0.0);
    bcc::FoldIntoBrillouinZone(z, zz);
    CHECK(std::abs(zz[0] - z[0]) + std::abs(zz[1] - z[1]) + std::abs(zz[2] - z[2]) < 1e-12);
    // The projection gives every frequency a gain at most 1 / M^ ... and the
    // plane-wave error 1 - M^2 / A is in [0, 1].
    const double m = bcc::QuinticBoxSplineFourierTransform(z);
    const double error = 1.0 - m * m / bcc::BoxSplineAutocorrelation::Get().Symbol(w);
    CHECK(error >= -1e-12 && error <= 1.0);
  }
  // P(0) = 1 and, on the interpolation coefficients, R = S P = 1 + O(|w|^4)
  // (constants, linears, order 4 kept).
  const double zero[3] = { 0.0, 0.0, 0.0 };
  CHECK(std::abs(bcc::BoxSplineProjectionSymbol(zero) - 1.0) < 1e-14);
  const auto sampled = bcc::BoxSplineInterpolationStencil::Compute();
  for (double e : { 1e-2, 2e-2 })
  {
    const double w[3] = { e, 0.5 * e, -0.3 * e };
    const double r = sampled.Symbol(w) * bcc::BoxSplineProjectionSymbol(w);
    CHECK(std::abs((r - 1.0) / std::pow(e, 4)) < 0.1);
  }
  // Continuous across the zone's faces (the symbol's kink is allowed).
  const double face[3][3] = { { 0.5 * Pi, 0.5 * Pi, 0.3 }, { 0.9 * Pi, 0.1 * Pi, -0.2 },
    { 0.3, -0.6 * Pi, -0.4 * Pi } };
  for (const auto& f : face)
  {
    double normal[3] = { 0.0, 0.0, 0.0 };
    int a = 0, b = 1;
    for (int p = 0; p < 3; ++p)
    {
      for (int q = p + 1; q < 3; ++q)
      {
        if (std::abs(std::abs(f[p]) + std::abs(f[q]) - Pi) < 1e-12)
        {
          a = p;
          b = q;
        }
      }
    }
    normal[a] = f[a] > 0 ? 1.0 : -1.0;
    normal[b] = f[b] > 0 ? 1.0 : -1.0;
    const double h = 1e-7;
    const double in[3] = { f[0] - h * normal[0], f[1] - h * normal[1], f[2] - h * normal[2] };
    const double out[3] = { f[0] + h * normal[0], f[1] + h * normal[1], f[2] + h * normal[2] };
    CHECK(std::abs(bcc::BoxSplineProjectionSymbol(in) - bcc::BoxSplineProjectionSymbol(out)) <
      1e-5);
  }
}

void TestFIR()
{
  using FIR = bcc::BoxSplineProjectionFIR;
  CHECK(std::abs(FIR::Centre + 8 * FIR::Nearest + 6 * FIR::Second + 12 * FIR::Third - 1.0) < 1e-12);
  CHECK(std::abs(FIR::Nearest + FIR::Second + 4 * FIR::Third) < 1e-12); // no second-order term
  // Its stated error against R = S P on the ball |w| <= 0.9.
  const auto stencil = bcc::BoxSplineInterpolationStencil::Compute();
  std::mt19937 rng(8);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int t = 0; t < 20000; ++t)
  {
    double w[3] = { g(rng), g(rng), g(rng) };
    const double r = 0.9 * std::cbrt(u(rng)) / std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    for (double& c : w)
    {
      c *= r;
    }
    const double exact = stencil.Symbol(w) * bcc::BoxSplineProjectionSymbol(w);
    worst = std::max(worst, std::abs(FIR::Symbol(w) - exact));
  }
  std::printf("FIR symbol error on |w| <= 0.9: %.2e\n", worst);
  CHECK(worst < 1.8e-3);
}

/**
 * The exact BCC projection of a mirror-symmetric product of cosines is the
 * samples times P at its frequency (file doc), on boxes of both first-plane
 * parities.
 */
void TestBoxSplineProjection()
{
  const bcc::Extent boxes[2] = { { { 0, 0, 0 }, { 6, 5, 9 } }, { { 3, -2, 5 }, { 8, 4, 12 } } };
  for (const bcc::Extent& box : boxes)
  {
    const Index modes[3] = { 2, 4, 2 };
    double w[3];
    for (int a = 0; a < 3; ++a)
    {
      w[a] = Pi * modes[a] / static_cast<double>(box.LatticeHi(a) - box.LatticeLo(a));
    }
    auto field = [&](const Lattice3& L)
    {
      double v = 1.0;
      for (int a = 0; a < 3; ++a)
      {
        v *= std::cos(w[a] * static_cast<double>(L[a] - box.LatticeLo(a)));
      }
      return v;
    };
    const Index n = box.NumberOfSamples();
    std::vector<double> f(n), c(n), cChunked(n), trendOnly(n), cTrend(n);
    for (Index id = 0; id < n; ++id)
    {
      const auto ijk = box.PointIndex(id);
      const Lattice3 L = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
      f[id] = field(L);
      trendOnly[id] = 0.25 * L[0] - 0.5 * L[1] + 0.125 * L[2] + 3.0;
    }
    const bcc::PrefilterResult result = bcc::ProjectBoxSpline(box, f.data(), c.data(), Serial);
    const bcc::PrefilterResult chunked =
      bcc::ProjectBoxSpline(box, f.data(), cChunked.data(), Chunked);
    CHECK(result.Converged && chunked.Converged);
    const double gain = bcc::BoxSplineProjectionSymbol(w);
    double worst = 0.0, split = 0.0;
    for (Index id = 0; id < n; ++id)
    {
      const auto ijk = box.PointIndex(id);
      const Lattice3 L = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
      worst = std::max(worst, std::abs(bcc::ExtendedCoefficient(box, c.data(), result, L) - gain * f[id]));
      split = std::max(split, std::abs(c[id] - cChunked[id]));
    }
    std::printf("BCC projection of a plane-wave product (gain %.6f): max error %.2e\n", gain, worst);
    CHECK(worst < 1e-11);
    CHECK(split < 1e-13);
    // The plane wave plus a linear function: the trend is taken out and kept.
    std::vector<double> sum(n), cSum(n);
    for (Index id = 0; id < n; ++id)
    {
      sum[id] = f[id] + trendOnly[id];
    }
    const bcc::PrefilterResult both = bcc::ProjectBoxSpline(box, sum.data(), cSum.data(), Serial);
    double worstSum = 0.0;
    for (Index id = 0; id < n; ++id)
    {
      const auto ijk = box.PointIndex(id);
      const Lattice3 L = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
      worstSum = std::max(worstSum,
        std::abs(bcc::ExtendedCoefficient(box, cSum.data(), both, L) - gain * f[id] - trendOnly[id]));
    }
    std::printf("  with a linear trend added: max error %.2e\n", worstSum);
    CHECK(worstSum < 1e-11);
    // A linear function is its own projection, beyond the box too.
    const bcc::PrefilterResult linear =
      bcc::ProjectBoxSpline(box, trendOnly.data(), cTrend.data(), Serial);
    double worstLinear = 0.0;
    for (Index X = box.LatticeLo(0) - 4; X <= box.LatticeHi(0) + 4; ++X)
    {
      for (Index Y = box.LatticeLo(1) - 4; Y <= box.LatticeHi(1) + 4; ++Y)
      {
        for (Index Z = box.LatticeLo(2) - 4; Z <= box.LatticeHi(2) + 4; ++Z)
        {
          if ((X - Y) % 2 != 0 || (X - Z) % 2 != 0)
          {
            continue;
          }
          const double exact = 0.25 * X - 0.5 * Y + 0.125 * Z + 3.0;
          worstLinear = std::max(worstLinear,
            std::abs(bcc::ExtendedCoefficient(box, cTrend.data(), linear, { X, Y, Z }) - exact));
        }
      }
    }
    CHECK(worstLinear < 1e-11);
  }
  // Too thin a box is refused.
  const bcc::Extent thin = { { 0, 0, 0 }, { 3, 0, 3 } };
  std::vector<double> f(thin.NumberOfSamples(), 1.0), c(f.size());
  CHECK(!bcc::ProjectBoxSpline(thin, f.data(), c.data(), Serial).Converged);
}

/** The Cartesian line projection of a line plus an odd sine (file doc). */
void TestCubicBSplineProjection()
{
  CHECK(std::abs(bcc::CubicBSplineProjectionSymbol(0.0) - 1.0) < 1e-15);
  for (Index n : { 3, 4, 17, 32 })
  {
    const bcc::FourierTransform transform(static_cast<std::size_t>(2 * (n - 1)));
    std::vector<Complex> scratch(transform.Size() + transform.ScratchSize());
    const int mode = static_cast<int>(std::min<Index>(3, n - 2));
    const double w = Pi * mode / static_cast<double>(n - 1);
    std::vector<double> line(2 * n);
    for (Index m = 0; m < n; ++m)
    {
      line[2 * m] = 2.0 - 0.5 * m + std::sin(w * m);
      line[2 * m + 1] = 42.0;
    }
    bcc::ProjectCubicBSplineLine(line.data(), 2, n, transform, scratch.data());
    const double gain = bcc::CubicBSplineProjectionSymbol(w);
    double worst = 0.0;
    for (Index m = 0; m < n; ++m)
    {
      worst = std::max(worst, std::abs(line[2 * m] - (2.0 - 0.5 * m + gain * std::sin(w * m))));
      CHECK(line[2 * m + 1] == 42.0);
    }
    std::printf("CC line projection n = %2lld (gain %.6f): max error %.2e\n",
      static_cast<long long>(n), gain, worst);
    CHECK(worst < 1e-12);
  }
}
}

int main()
{
  TestFourierTransform();
  TestAutocorrelation();
  TestZoneAndSymbol();
  TestFIR();
  TestBoxSplineProjection();
  TestCubicBSplineProjection();
  std::printf("TestProjectionPrefilter: %s (%d failures)\n", Failures ? "FAILED" : "OK", Failures);
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
