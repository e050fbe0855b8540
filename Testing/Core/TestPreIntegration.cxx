// Unit tests of the VTK-free pre-integration core (Core/bccPreIntegration.h),
// built and run without VTK: the homogeneous closed form (tiny and infinite
// extinction), agreement with an independent fine quadrature of the
// front-to-back recurrence, the splitting (compositing) property, reversal,
// the table against IntegrateSegment texel by texel and its trilinear lookup
// against the exact integral, bounds, the opacity conversion, the shading
// term and argument checks. Prints the build time of a 128 x 128 x 32 table.
#include "bccCoreTest.h"
#include "bccPreIntegration.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace
{
using bcc::TransferFunctionSamples;
const double Inf = std::numeric_limits<double>::infinity();

TransferFunctionSamples MakeTF(const std::vector<float>& colour, const std::vector<float>& extinction)
{
  TransferFunctionSamples tf;
  tf.Bins = static_cast<int>(extinction.size());
  tf.Colour = colour;
  tf.Extinction = extinction;
  return tf;
}

// 7 bins, distinct colours, one transparent and one dense bin.
TransferFunctionSamples SevenBins()
{
  return MakeTF({ 1.0f, 0.0f, 0.0f, 0.2f, 0.9f, 0.1f, 0.5f, 0.5f, 0.5f, 0.0f, 0.3f, 1.0f, 0.8f, 0.8f,
                  0.0f, 0.1f, 0.2f, 0.3f, 0.9f, 0.4f, 0.7f },
    { 0.8f, 2.5f, 0.0f, 1.2f, 6.0f, 0.3f, 1.7f });
}

// A smooth transfer function on many bins.
TransferFunctionSamples Smooth(int bins)
{
  TransferFunctionSamples tf;
  tf.Bins = bins;
  for (int b = 0; b < bins; ++b)
  {
    const double u = bcc::BinCentre(b, bins);
    tf.Colour.push_back(static_cast<float>(0.5 + 0.5 * std::sin(6.283185307179586 * u)));
    tf.Colour.push_back(static_cast<float>(u));
    tf.Colour.push_back(static_cast<float>(1.0 - u * u));
    tf.Extinction.push_back(static_cast<float>(2.0 + 1.5 * std::cos(3.0 * u)));
  }
  return tf;
}

// A random transfer function with transparent, opaque (+inf) and dense bins.
TransferFunctionSamples RandomTF(int bins, std::mt19937& rng)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  TransferFunctionSamples tf;
  tf.Bins = bins;
  for (int b = 0; b < bins; ++b)
  {
    for (int q = 0; q < 3; ++q)
    {
      tf.Colour.push_back(static_cast<float>(unit(rng)));
    }
    const double r = unit(rng);
    tf.Extinction.push_back(
      static_cast<float>(r < 0.1 ? 0.0 : (r < 0.15 ? Inf : (r < 0.3 ? 50.0 * unit(rng) : 3.0 * unit(rng)))));
  }
  return tf;
}

// Distance in float ulps (both finite, same sign or zero).
std::int64_t UlpDistance(float a, float b)
{
  std::int32_t ia, ib;
  std::memcpy(&ia, &a, 4);
  std::memcpy(&ib, &b, 4);
  return std::abs(static_cast<std::int64_t>(ia) - static_cast<std::int64_t>(ib));
}

// Independent reference: n midpoint steps of the front-to-back recurrence
// (each step homogeneous at its midpoint's bin, attenuated exactly).
void Quadrature(const TransferFunctionSamples& tf, double uf, double ub, double l, int n, double out[4])
{
  double T = 1.0, C[3] = { 0.0, 0.0, 0.0 };
  const double dt = l / n;
  for (int k = 0; k < n; ++k)
  {
    const double s = uf + (ub - uf) * (k + 0.5) / n;
    const int b = std::min(tf.Bins - 1, static_cast<int>(std::floor(s * tf.Bins)));
    const double a = 1.0 - std::exp(-static_cast<double>(tf.Extinction[b]) * dt);
    for (int q = 0; q < 3; ++q)
    {
      C[q] += T * a * tf.Colour[3 * b + q];
    }
    T *= 1.0 - a;
  }
  out[0] = C[0];
  out[1] = C[1];
  out[2] = C[2];
  out[3] = 1.0 - T;
}

// F over B, premultiplied.
void Over(const float f[4], const float b[4], double out[4])
{
  for (int q = 0; q < 4; ++q)
  {
    out[q] = f[q] + (1.0 - f[3]) * b[q];
  }
}

void TestExtinctionFromOpacity()
{
  CHECK(bcc::ExtinctionFromOpacity(0.0, 1.0) == 0.0);
  CHECK(bcc::ExtinctionFromOpacity(-0.5, 1.0) == 0.0);
  CHECK(bcc::ExtinctionFromOpacity(1.0, 1.0) == Inf);
  CHECK(bcc::ExtinctionFromOpacity(1.5, 2.0) == Inf);
  CHECK(std::abs(bcc::ExtinctionFromOpacity(0.5, 2.0) - std::log(2.0) / 2.0) < 1e-15);
  // log1p: relative precision for tiny opacities.
  CHECK(std::abs(bcc::ExtinctionFromOpacity(1e-15, 1.0) / 1e-15 - 1.0) < 1e-12);
  // Round trip: the opacity over the unit distance is recovered.
  for (double a : { 1e-9, 0.01, 0.3, 0.9, 0.999999 })
  {
    for (double d : { 0.1, 1.0, 7.0 })
    {
      const double tau = bcc::ExtinctionFromOpacity(a, d);
      CHECK(std::abs(-std::expm1(-tau * d) - a) <= 1e-14 * a + 1e-16);
    }
  }
  auto throws = [](double a, double d)
  {
    try
    {
      bcc::ExtinctionFromOpacity(a, d);
    }
    catch (const std::invalid_argument&)
    {
      return true;
    }
    return false;
  };
  CHECK(throws(0.5, 0.0));
  CHECK(throws(0.5, -1.0));
  CHECK(throws(0.5, Inf));
  CHECK(throws(0.5, std::nan("")));
  CHECK(throws(std::nan(""), 1.0));
}

void TestHomogeneous()
{
  const float c[3] = { 0.2f, 0.5f, 0.9f };
  const TransferFunctionSamples one = MakeTF({ c[0], c[1], c[2] }, { 0.0f });
  for (double tau : { 1e-12, 1e-9, 1e-6, 0.3, 2.0, 50.0 })
  {
    TransferFunctionSamples tf = one;
    tf.Extinction[0] = static_cast<float>(tau);
    const double t = tf.Extinction[0]; // the float the table holds
    for (double l : { 1e-3, 0.7, 3.0 })
    {
      for (double u : { 0.0, 0.37, 1.0 })
      {
        float rgba[4];
        bcc::IntegrateSegment(tf, u, u, l, rgba);
        const double alpha = -std::expm1(-t * l);
        CHECK(std::abs(rgba[3] - alpha) <= 1e-6 * alpha);
        for (int q = 0; q < 3; ++q)
        {
          CHECK(std::abs(rgba[q] - c[q] * alpha) <= 1e-6 * c[q] * alpha);
        }
      }
    }
  }
  // Opaque: alpha exactly 1, RGB the colour, never NaN (also a tiny length for +inf).
  for (double tau : { 1e6, Inf })
  {
    TransferFunctionSamples tf = one;
    tf.Extinction[0] = static_cast<float>(tau);
    for (double l : { 1e-300, 0.5, 1e6, Inf })
    {
      if (tau != Inf && l < 1e-3)
      {
        continue;
      }
      float rgba[4];
      bcc::IntegrateSegment(tf, 0.4, 0.4, l, rgba);
      CHECK(rgba[3] == 1.0f);
      for (int q = 0; q < 3; ++q)
      {
        CHECK(std::isfinite(rgba[q]) && rgba[q] == c[q]);
      }
      // Across bins with an opaque one in the middle: finite, alpha 1.
      const TransferFunctionSamples three =
        MakeTF({ 0.1f, 0.2f, 0.3f, c[0], c[1], c[2], 1.0f, 1.0f, 1.0f },
          { 0.5f, static_cast<float>(tau), 0.0f });
      bcc::IntegrateSegment(three, 0.1, 0.9, l, rgba);
      CHECK(rgba[3] == 1.0f);
      for (int q = 0; q < 4; ++q)
      {
        CHECK(std::isfinite(rgba[q]));
      }
    }
  }
  // Transparent: zero.
  {
    float rgba[4];
    bcc::IntegrateSegment(one, 0.3, 0.3, 5.0, rgba);
    CHECK(rgba[0] == 0.0f && rgba[1] == 0.0f && rgba[2] == 0.0f && rgba[3] == 0.0f);
  }
  // A ramp inside one bin is the homogeneous segment; bin boundaries go up.
  const TransferFunctionSamples tf = SevenBins();
  float ramp[4], flat[4];
  bcc::IntegrateSegment(tf, 0.30, 0.32, 1.1, ramp);
  bcc::IntegrateSegment(tf, 0.31, 0.31, 1.1, flat);
  CHECK(std::memcmp(ramp, flat, sizeof ramp) == 0);
  CHECK(bcc::BinOf(3.0 / 7.0, 7) == 3 || bcc::BinOf(3.0 / 7.0, 7) == 2); // rounding of 3/7
  CHECK(bcc::BinOf(0.5, 4) == 2 && bcc::BinOf(1.0, 4) == 3 && bcc::BinOf(0.0, 4) == 0);
}

void TestQuadrature()
{
  const TransferFunctionSamples tf = SevenBins();
  const double cases[][3] = { { 0.05, 0.93, 1.3 }, { 0.93, 0.05, 1.3 }, { 0.2, 0.6, 0.8 },
    { 0.71, 0.33, 2.0 }, { 0.0, 1.0, 0.5 }, { 1.0, 0.0, 0.5 }, { 0.5, 0.52, 3.0 } };
  double maxError = 0.0;
  for (const auto& k : cases)
  {
    float rgba[4];
    double ref[4];
    bcc::IntegrateSegment(tf, k[0], k[1], k[2], rgba);
    Quadrature(tf, k[0], k[1], k[2], 200000, ref);
    for (int q = 0; q < 4; ++q)
    {
      maxError = std::max(maxError, std::abs(rgba[q] - ref[q]));
      CHECK(std::abs(rgba[q] - ref[q]) < 1e-5);
    }
  }
  std::printf("exact vs 200000-step quadrature: max error %.2e\n", maxError);
}

void TestSplitting()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const TransferFunctionSamples tf = RandomTF(23, rng);
  double maxError = 0.0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const double uf = unit(rng), ub = trial % 10 == 0 ? uf : unit(rng), l = 3.0 * unit(rng);
    const double t = unit(rng), um = uf + t * (ub - uf);
    float whole[4], front[4], back[4];
    bcc::IntegrateSegment(tf, uf, ub, l, whole);
    bcc::IntegrateSegment(tf, uf, um, l * t, front);
    bcc::IntegrateSegment(tf, um, ub, l * (1.0 - t), back);
    double composite[4];
    Over(front, back, composite);
    for (int q = 0; q < 4; ++q)
    {
      maxError = std::max(maxError, std::abs(composite[q] - whole[q]));
      CHECK(std::abs(composite[q] - whole[q]) < 1e-6);
    }
  }
  std::printf("splitting property: max error %.2e\n", maxError);
}

void TestReversal()
{
  // Red and dense at low scalars, blue at high ones.
  const TransferFunctionSamples tf =
    MakeTF({ 1.0f, 0.0f, 0.0f, 0.5f, 0.5f, 0.5f, 0.0f, 0.0f, 1.0f }, { 4.0f, 0.5f, 1.0f });
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial)
  {
    const double uf = unit(rng), ub = unit(rng), l = 2.0 * unit(rng);
    float forward[4], reverse[4];
    bcc::IntegrateSegment(tf, uf, ub, l, forward);
    bcc::IntegrateSegment(tf, ub, uf, l, reverse);
    CHECK(std::abs(forward[3] - reverse[3]) <= 2e-7);
  }
  float forward[4], reverse[4];
  bcc::IntegrateSegment(tf, 0.05, 0.95, 1.0, forward);
  bcc::IntegrateSegment(tf, 0.95, 0.05, 1.0, reverse);
  CHECK(std::abs(forward[3] - reverse[3]) <= 2e-7);
  CHECK(forward[0] > reverse[0] + 0.1); // red in front
  CHECK(reverse[2] > forward[2] + 0.1); // blue in front
}

void TestBounds()
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const TransferFunctionSamples tf = RandomTF(64, rng);
  float cmax = 0.0f;
  for (float c : tf.Colour)
  {
    cmax = std::max(cmax, c);
  }
  for (int trial = 0; trial < 5000; ++trial)
  {
    const double uf = 1.2 * unit(rng) - 0.1, ub = 1.2 * unit(rng) - 0.1; // clamped
    const double l = trial % 3 == 0 ? 100.0 * unit(rng) : unit(rng);
    float rgba[4];
    bcc::IntegrateSegment(tf, uf, ub, l, rgba);
    CHECK(rgba[3] >= 0.0f && rgba[3] <= 1.0f);
    for (int q = 0; q < 3; ++q)
    {
      CHECK(rgba[q] >= 0.0f && rgba[q] <= rgba[3] * cmax * (1.0 + 1e-6) + 1e-30);
    }
    // Longer is at least as opaque.
    float longer[4];
    bcc::IntegrateSegment(tf, uf, ub, 1.5 * l, longer);
    CHECK(longer[3] >= rgba[3]);
    // Zero (and negative or NaN) length gives 0.
    for (double bad : { 0.0, -l - 1.0, std::nan("") })
    {
      bcc::IntegrateSegment(tf, uf, ub, bad, rgba);
      CHECK(rgba[0] == 0.0f && rgba[1] == 0.0f && rgba[2] == 0.0f && rgba[3] == 0.0f);
    }
  }
}

void TestTableTexels()
{
  std::mt19937 rng(5);
  const TransferFunctionSamples tf = RandomTF(37, rng);
  const int n = 19, m = 7;
  const double maxLength = 2.5;
  bcc::PreIntegrationTable table;
  table.Build(tf, n, m, maxLength, 1);
  CHECK(table.GetScalarResolution() == n && table.GetLengthResolution() == m);
  CHECK(table.GetMaxLength() == maxLength);
  CHECK(table.GetData().size() == std::size_t(4) * n * n * m);
  CHECK(table.GetMemorySize() == std::size_t(16) * n * n * m);
  std::int64_t maxUlps = 0;
  double maxAbs = 0.0;
  int exact = 0, total = 0;
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        float ref[4];
        bcc::IntegrateSegment(tf, double(i) / (n - 1), double(j) / (n - 1),
          double(k) / (m - 1) * maxLength, ref);
        const float* t = &table.GetData()[4 * ((std::size_t(k) * n + j) * n + i)];
        for (int q = 0; q < 4; ++q)
        {
          CHECK(std::isfinite(t[q]));
          const std::int64_t ulps = UlpDistance(t[q], ref[q]);
          maxUlps = std::max(maxUlps, ulps);
          maxAbs = std::max(maxAbs, double(std::abs(t[q] - ref[q])));
          CHECK(ulps <= 4);
          exact += ulps == 0;
          ++total;
        }
      }
  std::printf("table texels vs IntegrateSegment: max %lld float ulps, max abs %.2e, %d/%d bit-equal\n",
    static_cast<long long>(maxUlps), maxAbs, exact, total);
  // Independent of the number of threads.
  for (int threads : { 2, 3, 0 })
  {
    bcc::PreIntegrationTable other;
    other.Build(tf, n, m, maxLength, threads);
    CHECK(other.GetData() == table.GetData());
  }
  // Lookup at the texel parameters returns the texels.
  for (int k = 0; k < m; k += 3)
    for (int j = 0; j < n; j += 2)
      for (int i = 0; i < n; i += 3)
      {
        float rgba[4];
        table.Lookup(double(i) / (n - 1), double(j) / (n - 1), double(k) / (m - 1) * maxLength, rgba);
        const float* t = &table.GetData()[4 * ((std::size_t(k) * n + j) * n + i)];
        for (int q = 0; q < 4; ++q)
        {
          CHECK(std::abs(rgba[q] - t[q]) <= 1e-6);
        }
      }
  // Clamping: beyond MaxLength reads the last layer, outside [0, 1] the edges.
  float a[4], b[4];
  table.Lookup(1.3, -0.2, 10.0 * maxLength, a);
  table.Lookup(1.0, 0.0, maxLength, b);
  CHECK(std::memcmp(a, b, sizeof a) == 0);
  // Unbuilt table: zeros.
  bcc::PreIntegrationTable empty;
  empty.Lookup(0.5, 0.5, 1.0, a);
  CHECK(a[0] == 0.0f && a[3] == 0.0f && empty.GetMemorySize() == 0);
}

// Max |Lookup - IntegrateSegment| over random points, and the bound
// 1/8 (Dxx + Dyy + Dzz) of multilinear interpolation (h^2/8 max |f''| per
// axis, h^2 f'' estimated by the table's largest second difference along
// each axis), doubled for the estimate, plus float rounding.
void LookupError(const TransferFunctionSamples& tf, int n, int m, double maxLength, double& error,
  double& bound)
{
  bcc::PreIntegrationTable table;
  table.Build(tf, n, m, maxLength);
  const std::vector<float>& d = table.GetData();
  auto at = [&](int i, int j, int k, int q) { return double(d[4 * ((std::size_t(k) * n + j) * n + i) + q]); };
  double D[3] = { 0.0, 0.0, 0.0 };
  for (int k = 0; k < m; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (int q = 0; q < 4; ++q)
        {
          if (i > 0 && i < n - 1)
            D[0] = std::max(D[0], std::abs(at(i - 1, j, k, q) - 2 * at(i, j, k, q) + at(i + 1, j, k, q)));
          if (j > 0 && j < n - 1)
            D[1] = std::max(D[1], std::abs(at(i, j - 1, k, q) - 2 * at(i, j, k, q) + at(i, j + 1, k, q)));
          if (k > 0 && k < m - 1)
            D[2] = std::max(D[2], std::abs(at(i, j, k - 1, q) - 2 * at(i, j, k, q) + at(i, j, k + 1, q)));
        }
  bound = 2.0 * (D[0] + D[1] + D[2]) / 8.0 + 1e-6;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  error = 0.0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const double uf = unit(rng), ub = unit(rng), l = maxLength * unit(rng);
    float look[4], ref[4];
    table.Lookup(uf, ub, l, look);
    bcc::IntegrateSegment(tf, uf, ub, l, ref);
    for (int q = 0; q < 4; ++q)
    {
      error = std::max(error, double(std::abs(look[q] - ref[q])));
    }
  }
}

void TestTableLookup()
{
  const TransferFunctionSamples tf = Smooth(1024);
  double coarseError, coarseBound, fineError, fineBound;
  LookupError(tf, 33, 9, 1.0, coarseError, coarseBound);
  LookupError(tf, 65, 17, 1.0, fineError, fineBound);
  std::printf("lookup vs exact, smooth TF, MaxLength 1: N=33 M=9 error %.2e (bound %.2e), "
              "N=65 M=17 error %.2e (bound %.2e)\n",
    coarseError, coarseBound, fineError, fineBound);
  CHECK(coarseError <= coarseBound);
  CHECK(fineError <= fineBound);
  // The stated bounds for this TF (extinction 0.5..3.5, MaxLength 1): the
  // length axis dominates (alpha'' = tau^2 e^{-tau l}, dl^2/8 tau^2 ~ 0.02 at M=9).
  CHECK(coarseError < 2.5e-2);
  CHECK(fineError < 7e-3);
  CHECK(fineError < 0.35 * coarseError); // second order: ~1/4 per halving of h
}

void TestShadingTerm()
{
  const int bins = 256;
  const double k = 0.8, tau = 2.0;
  const TransferFunctionSamples tf = bcc::MakeShadingTermSamples(k, tau, bins);
  CHECK(tf.Bins == bins && tf.Colour.size() == 3u * bins && tf.Extinction.size() == std::size_t(bins));
  for (int b = 0; b < bins; ++b)
  {
    CHECK(tf.Extinction[b] == float(tau));
    CHECK(tf.Colour[3 * b] == float(k * (b + 0.5) / bins));
    CHECK(tf.Colour[3 * b] == tf.Colour[3 * b + 1] && tf.Colour[3 * b] == tf.Colour[3 * b + 2]);
  }
  // Against the continuous linear term x(t) with constant extinction:
  // k [x_f alpha + (x_b - x_f) (1 - e^{-tau l}(1 + tau l)) / (tau l)].
  for (const auto& c : { std::array<double, 3>{ 0.1, 0.9, 0.7 }, std::array<double, 3>{ 0.95, 0.2, 2.0 },
         std::array<double, 3>{ 0.0, 1.0, 0.05 } })
  {
    const double xf = c[0], xb = c[1], l = c[2];
    const double alpha = -std::expm1(-tau * l);
    const double expected =
      k * (xf * alpha + (xb - xf) * (1.0 - std::exp(-tau * l) * (1.0 + tau * l)) / (tau * l));
    float rgba[4];
    bcc::IntegrateSegment(tf, xf, xb, l, rgba);
    CHECK(std::abs(rgba[3] - alpha) < 1e-6);
    CHECK(std::abs(rgba[0] - expected) < 1e-4);
  }
  auto throws = [](double coefficient, double extinction, int b)
  {
    try
    {
      bcc::MakeShadingTermSamples(coefficient, extinction, b);
    }
    catch (const std::invalid_argument&)
    {
      return true;
    }
    return false;
  };
  CHECK(throws(1.0, 1.0, 0));
  CHECK(throws(Inf, 1.0, 8));
  CHECK(throws(1.0, -1.0, 8));
  CHECK(throws(1.0, std::nan(""), 8));
  CHECK(!throws(1.0, Inf, 8));
}

template <typename E>
bool BuildThrows(bcc::PreIntegrationTable& table, const TransferFunctionSamples& tf, int n, int m,
  double maxLength)
{
  try
  {
    table.Build(tf, n, m, maxLength);
  }
  catch (const E&)
  {
    return true;
  }
  catch (...)
  {
    return false;
  }
  return false;
}

void TestBadArguments()
{
  const TransferFunctionSamples tf = SevenBins();
  bcc::PreIntegrationTable table;
  table.Build(tf, 4, 3, 1.0);
  const std::vector<float> before = table.GetData();
  using IA = std::invalid_argument;
  CHECK(BuildThrows<IA>(table, tf, 1, 8, 1.0));
  CHECK(BuildThrows<IA>(table, tf, 8, 1, 1.0));
  CHECK(BuildThrows<IA>(table, tf, -5, 8, 1.0));
  CHECK(BuildThrows<IA>(table, tf, 8, 8, 0.0));
  CHECK(BuildThrows<IA>(table, tf, 8, 8, -1.0));
  CHECK(BuildThrows<IA>(table, tf, 8, 8, Inf));
  CHECK(BuildThrows<IA>(table, tf, 8, 8, std::nan("")));
  CHECK(BuildThrows<IA>(table, TransferFunctionSamples(), 8, 8, 1.0));
  TransferFunctionSamples bad = tf;
  bad.Colour.pop_back();
  CHECK(BuildThrows<IA>(table, bad, 8, 8, 1.0));
  bad = tf;
  bad.Extinction.push_back(1.0f);
  CHECK(BuildThrows<IA>(table, bad, 8, 8, 1.0));
  bad = tf;
  bad.Extinction[2] = -1.0f;
  CHECK(BuildThrows<IA>(table, bad, 8, 8, 1.0));
  bad.Extinction[2] = std::nanf("");
  CHECK(BuildThrows<IA>(table, bad, 8, 8, 1.0));
  bad = tf;
  bad.Colour[4] = std::nanf("");
  CHECK(BuildThrows<IA>(table, bad, 8, 8, 1.0));
  // Huge tables: refused before allocating.
  using LE = std::length_error;
  CHECK(BuildThrows<LE>(table, tf, INT_MAX, INT_MAX, 1.0));
  CHECK(BuildThrows<LE>(table, tf, INT_MAX, 2, 1.0));
  CHECK(BuildThrows<LE>(table, tf, 2, INT_MAX, 1.0));
  CHECK(BuildThrows<LE>(table, tf, bcc::PreIntegrationTable::MaxResolution + 1, 2, 1.0));
  CHECK(BuildThrows<LE>(table, tf, 16384, 16384, 1.0));
  CHECK(BuildThrows<LE>(table, tf, 4096, 17, 1.0)); // 4.25 GiB > MaxBytes
  // A failed Build leaves the table as it was.
  CHECK(table.GetScalarResolution() == 4 && table.GetLengthResolution() == 3);
  CHECK(table.GetData() == before);
  // IntegrateSegment on a malformed tf.
  float rgba[4];
  bool threw = false;
  try
  {
    bcc::IntegrateSegment(TransferFunctionSamples(), 0.2, 0.4, 1.0, rgba);
  }
  catch (const IA&)
  {
    threw = true;
  }
  CHECK(threw);
}

void TimeBuild()
{
  const TransferFunctionSamples tf = Smooth(256);
  for (int threads : { 1, 2, 0 })
  {
    bcc::PreIntegrationTable table;
    double best = 1e30;
    for (int run = 0; run < 3; ++run)
    {
      const auto t0 = std::chrono::steady_clock::now();
      table.Build(tf, 128, 32, 1.0, threads);
      const auto t1 = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double>(t1 - t0).count());
    }
    std::printf("Build(N=128, M=32, 256 bins, threads=%d%s): %.1f ms (best of 3), %.1f MiB\n",
      threads, threads == 0 ? " = hardware" : "", 1e3 * best,
      double(table.GetMemorySize()) / (1024.0 * 1024.0));
  }
}
} // namespace

int main()
{
  TestExtinctionFromOpacity();
  TestHomogeneous();
  TestQuadrature();
  TestSplitting();
  TestReversal();
  TestBounds();
  TestTableTexels();
  TestTableLookup();
  TestShadingTerm();
  TestBadArguments();
  TimeBuild();
  if (Failures)
  {
    std::printf("%d check(s) failed\n", Failures);
  }
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
