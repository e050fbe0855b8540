// Unit tests of the VTK-free occupancy grid (Core/bccOccupancyGrid.h), built
// and run without VTK: per-brick min/max exactly equal to a brute force over
// every site in reach and the edge planes' clamped sites (BCC both parities, Cartesian, every kernel, thread
// split); a brick-boundary site that only the wide kernels reach (quintic box
// spline, two-lattice B-spline) keeps the brick occupied, and the kernels
// really weigh it there; every reconstructed value inside a brick lies in its
// [Min, Max] (quintic box spline and two-lattice B-spline, brute-force sums);
// NaN handling; the zero-opacity test against dense sampling; the chessboard
// distances between empty and occupied bricks against a brute force.
#include "bccCoreTest.h"
#include "bccOccupancyGrid.h"
#include "bccReconstructionBoxSpline.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

namespace
{
using bcc::Index;
using bcc::OccupancyGrid;
using bcc::OccupancyKernel;

const auto Chunked = [](Index b, Index e, const auto& body)
{
  for (Index s = b; s < e; s += 2)
  {
    body(s, std::min(e, s + 2));
  }
};

// Continuous storage index of site (i, j, k).
void SitePosition(Index i, Index j, Index k, bool bcc, int parity, double u[3])
{
  const double shift = bcc ? 0.5 * ((k + parity) & 1) : 0.0;
  u[0] = i + shift;
  u[1] = j + shift;
  u[2] = static_cast<double>(k);
}

// The 1D cubic B-spline (independent of the two-lattice code).
double B3(double t)
{
  t = std::abs(t);
  if (t < 1.0)
  {
    return 2.0 / 3.0 - t * t + 0.5 * t * t * t;
  }
  return t < 2.0 ? (2.0 - t) * (2.0 - t) * (2.0 - t) / 6.0 : 0.0;
}

void TestBruteForce()
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-5.0, 5.0);
  const OccupancyKernel kernels[] = { OccupancyKernel::Nearest, OccupancyKernel::Sheared,
    OccupancyKernel::Barycentric, OccupancyKernel::QuinticBoxSpline,
    OccupancyKernel::CartesianNearest, OccupancyKernel::CartesianTrilinear };
  const Index dims[3] = { 13, 9, 18 };
  std::vector<float> values(static_cast<std::size_t>(2 * dims[0] * dims[1] * dims[2]));
  for (float& v : values)
  {
    v = static_cast<float>(value(rng));
  }
  // Centred windows, and windows moved by ReachOffset (a reach grown on one side per axis).
  const std::array<double, 3> offsets[2] = { { { 0.0, 0.0, 0.0 } }, { { 0.75, -1.25, 1.5 } } };
  for (OccupancyKernel kernel : kernels)
  {
    const bool bcc = bcc::IsBCCKernel(kernel);
    for (int run = 0; run < 4; ++run)
    {
      const int parity = run & 1;
      const std::array<double, 3>& offset = offsets[run >> 1];
      OccupancyGrid grid;
      grid.BrickSize = 4;
      grid.ReachOffset = offset;
      auto reach = bcc::KernelIndexReach(kernel);
      for (int a = 0; a < 3; ++a)
      {
        reach[a] += std::abs(offset[a]);
      }
      CHECK(grid.Build(values.data(), 2, 1, dims, bcc, parity, reach, Chunked));
      CHECK(grid.Bricks[0] == 4 && grid.Bricks[1] == 3 && grid.Bricks[2] == 5);
      for (Index bz = 0; bz < grid.Bricks[2]; ++bz)
      {
        for (Index by = 0; by < grid.Bricks[1]; ++by)
        {
          for (Index bx = 0; bx < grid.Bricks[0]; ++bx)
          {
            const Index b[3] = { bx, by, bz };
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (Index k = 0; k < dims[2]; ++k)
            {
              for (Index j = 0; j < dims[1]; ++j)
              {
                for (Index i = 0; i < dims[0]; ++i)
                {
                  double u[3];
                  SitePosition(i, j, k, bcc, parity, u);
                  // In reach, or (BCC) a site of the first / last plane that the kernel reads
                  // clamped from beyond it, half a sample further in x and y.
                  const auto inReach = [&](double growth)
                  {
                    bool in = true;
                    for (int a = 0; a < 3; ++a)
                    {
                      const double r = reach[a] + (a < 2 ? growth : 0.0);
                      const double first = b[a] == 0 ? -1e30 : b[a] * 4.0 - r + offset[a];
                      const double last =
                        b[a] == grid.Bricks[a] - 1 ? 1e30 : (b[a] + 1) * 4.0 + r + offset[a];
                      in = in && u[a] >= first && u[a] <= last;
                    }
                    return in;
                  };
                  const bool below = bz == 0 || bz * 4.0 - reach[2] + offset[2] < 0.0;
                  const bool above =
                    bz == grid.Bricks[2] - 1 || (bz + 1) * 4.0 + reach[2] + offset[2] > dims[2] - 1;
                  const bool edge = bcc && ((k == 0 && below) || (k == dims[2] - 1 && above));
                  const bool in = inReach(0.0) || (edge && inReach(0.5));
                  if (in)
                  {
                    const double v = values[static_cast<std::size_t>(2 * (i + dims[0] * (j + dims[1] * k)) + 1)];
                    lo = std::min(lo, v);
                    hi = std::max(hi, v);
                  }
                }
              }
            }
            const Index n = grid.BrickIndex(bx, by, bz);
            CHECK(grid.Min[n] == lo && grid.Max[n] == hi && grid.HasNaN[n] == 0);
          }
        }
      }
    }
  }
}

// One non-zero site just beyond brick 0's narrow reach: only the wide kernels see it.
void TestBoundarySite()
{
  const Index dims[3] = { 16, 16, 16 };
  const std::size_t n = 16 * 16 * 16;
  std::vector<double> values(n, 0.0);
  // Site (9, 4, 5), an odd plane (parity 0): u = (9.5, 4.5, 5); brick 0 covers u_x < 8,
  // the narrow kernels reach it up to u_x 9 (barycentric) at most.
  values[9 + 16 * (4 + 16 * 5)] = 1.0;
  const bcc::ZeroOpacityRanges opacity(
    { 0.0, 1.0 }, { 0.0, 1.0 }, [](double s) { return std::min(1.0, std::max(0.0, s)); }, 0.0, 1.0);
  const auto isEmpty = [&](double lo, double hi) { return opacity.IsZeroOver(lo, hi); };
  for (OccupancyKernel kernel : { OccupancyKernel::Nearest, OccupancyKernel::Barycentric,
         OccupancyKernel::CosineBSpline, OccupancyKernel::QuinticBoxSpline,
         OccupancyKernel::TwoLatticeBSpline })
  {
    OccupancyGrid grid;
    CHECK(grid.Build(values.data(), 1, 0, dims, true, 0, bcc::KernelIndexReach(kernel)));
    grid.Classify(isEmpty);
    const bool wide = kernel == OccupancyKernel::QuinticBoxSpline ||
      kernel == OccupancyKernel::TwoLatticeBSpline;
    CHECK(grid.Occupied[grid.BrickIndex(0, 0, 0)] == (wide ? 1 : 0));
    CHECK(grid.Occupied[grid.BrickIndex(1, 0, 0)] == 1);
  }
  // The wide kernels do weigh that site at a point of brick 0: u = (7.9, 4.5, 5), doubled
  // lattice offset (-3.2, 0, 0) from the site at doubled (19, 9, 5).
  const double point[3] = { 2 * 7.9, 9.0, 5.0 };
  const double offset[3] = { point[0] - 19.0, point[1] - 9.0, point[2] - 5.0 };
  CHECK(std::abs(offset[0]) + std::abs(offset[1]) < 4.0);
  CHECK(bcc::QuinticBoxSplineKernel(offset, nullptr) > 0.0);
  CHECK(B3(offset[0] / 2) * B3(offset[1] / 2) * B3(offset[2] / 2) > 0.0);
}

// Every value the quintic box spline (a convex combination of the coefficients) and the
// two-lattice B-spline reconstruct inside a brick lies in the brick's [Min, Max].
void TestReconstructionInBounds()
{
  const Index dims[3] = { 10, 10, 14 };
  const int parity = 1;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> value(0.0, 1.0), unit(0.0, 1.0);
  std::vector<double> values(static_cast<std::size_t>(dims[0] * dims[1] * dims[2]));
  for (Index k = 0; k < dims[2]; ++k)
  {
    for (Index j = 0; j < dims[1]; ++j)
    {
      for (Index i = 0; i < dims[0]; ++i)
      {
        // Smooth ramp plus noise, so bricks have different ranges.
        values[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))] = 0.3 * i + 0.1 * value(rng);
      }
    }
  }
  for (OccupancyKernel kernel : { OccupancyKernel::QuinticBoxSpline, OccupancyKernel::TwoLatticeBSpline })
  {
    OccupancyGrid grid;
    grid.BrickSize = 4;
    CHECK(grid.Build(values.data(), 1, 0, dims, true, parity, bcc::KernelIndexReach(kernel)));
    int outside = 0, points = 0;
    for (int t = 0; t < 800; ++t)
    {
      const double u[3] = { unit(rng) * (dims[0] - 1), unit(rng) * (dims[1] - 1),
        unit(rng) * (dims[2] - 1) };
      const double L[3] = { 2.0 * u[0], 2.0 * u[1], u[2] };
      double s = 0.0, weights = 0.0;
      for (Index k = 0; k < dims[2]; ++k)
      {
        for (Index j = 0; j < dims[1]; ++j)
        {
          for (Index i = 0; i < dims[0]; ++i)
          {
            const bcc::Lattice3 site = bcc::IndexToLattice(i, j, k + parity);
            const double d[3] = { L[0] - site[0], L[1] - site[1], L[2] - (site[2] - parity) };
            const double w = kernel == OccupancyKernel::QuinticBoxSpline
              ? bcc::QuinticBoxSplineKernel(d, nullptr)
              : 0.5 * B3(d[0] / 2) * B3(d[1] / 2) * B3(d[2] / 2); // mean of the two sub-lattices
            s += w * values[static_cast<std::size_t>(i + dims[0] * (j + dims[1] * k))];
            weights += w;
          }
        }
      }
      // Only points whose whole support lies inside the volume (partition of unity there).
      if (std::abs(weights - 1.0) > 1e-9)
      {
        continue;
      }
      ++points;
      const auto b = grid.BrickOf(u);
      const Index n = grid.BrickIndex(b[0], b[1], b[2]);
      outside += (s < grid.Min[n] - 1e-12 || s > grid.Max[n] + 1e-12) ? 1 : 0;
    }
    CHECK(points > 20);
    CHECK(outside == 0);
  }
}

void TestNaN()
{
  const Index dims[3] = { 16, 8, 8 };
  std::vector<float> values(16 * 8 * 8, 0.0f);
  values[3 + 16 * (2 + 8 * 2)] = std::numeric_limits<float>::quiet_NaN();
  OccupancyGrid grid;
  CHECK(grid.Build(values.data(), 1, 0, dims, true, 0, bcc::KernelIndexReach(OccupancyKernel::Barycentric)));
  // The NaN is ignored in the range, flagged, and its brick is never empty.
  CHECK(grid.HasNaN[0] == 1 && grid.Min[0] == 0.0 && grid.Max[0] == 0.0);
  CHECK(grid.HasNaN[1] == 0);
  CHECK(grid.Classify([](double, double) { return true; }) == 1);
  CHECK(grid.Occupied[0] == 1 && grid.Occupied[1] == 0);
  // A brick of NaN only: no range, occupied.
  std::vector<float> all(16 * 8 * 8, std::numeric_limits<float>::quiet_NaN());
  CHECK(grid.Build(all.data(), 1, 0, dims, false, 0, bcc::KernelIndexReach(OccupancyKernel::CartesianTrilinear)));
  CHECK(grid.Classify([](double, double) { return true; }) == 0);
  // The opacity test refuses NaN bounds; bad input is refused.
  const bcc::ZeroOpacityRanges zero({ 0.0, 1.0 }, { 0.0, 0.0 }, [](double) { return 0.0; }, 0.0, 1.0);
  CHECK(zero.IsZeroOver(0.0, 1.0));
  CHECK(!zero.IsZeroOver(std::nan(""), 1.0));
  CHECK(!grid.Build(values.data(), 1, 1, dims, true, 0, { 1.0, 1.0, 1.0 }));
  CHECK(!grid.Build(values.data(), 1, 0, dims, true, 0, { std::nan(""), 1.0, 1.0 }));
  CHECK(grid.NumberOfBricks() == 0);
}

// The interval test against dense sampling of a piecewise-linear function with zero runs.
void TestZeroOpacity()
{
  const std::vector<double> x = { -1000.0, -200.0, 100.0, 300.0, 400.0, 3000.0 };
  const std::vector<double> y = { 0.0, 0.0, 0.0, 0.6, 0.0, 0.0 };
  const auto f = [&](double s)
  {
    if (s <= x.front())
    {
      return y.front();
    }
    for (std::size_t n = 1; n < x.size(); ++n)
    {
      if (s <= x[n])
      {
        return y[n - 1] + (y[n] - y[n - 1]) * (s - x[n - 1]) / (x[n] - x[n - 1]);
      }
    }
    return y.back();
  };
  const bcc::ZeroOpacityRanges zero(x, y, f, -1000.0, 3000.0);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> s(-1500.0, 3500.0);
  for (int t = 0; t < 2000; ++t)
  {
    double a = s(rng), b = s(rng);
    if (a > b)
    {
      std::swap(a, b);
    }
    bool dense = true;
    for (int m = 0; m <= 4000 && dense; ++m)
    {
      const double v = std::min(3000.0, std::max(-1000.0, a + (b - a) * m / 4000.0));
      dense = f(v) == 0.0;
    }
    // Exact: the nodes are the only interior maxima, so dense sampling agrees (it can only
    // miss a non-zero stretch narrower than its step, never find one that is not there).
    if (dense != zero.IsZeroOver(a, b))
    {
      CHECK(dense && !zero.IsZeroOver(a, b) && a < 300.0 && b > 300.0);
    }
  }
  CHECK(zero.IsZeroOver(-1500.0, 100.0));
  CHECK(!zero.IsZeroOver(-1500.0, 100.001));
  CHECK(zero.IsZeroOver(400.0, 5000.0));
  CHECK(!zero.IsZeroOver(299.0, 301.0));
}

// The chessboard distances to the other state equal a brute force over every brick, capped.
void TestStateDistances()
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const double emptyFraction : { 0.0, 0.3, 0.9, 1.0 })
  {
    for (const int cap : { 255, 2 })
    {
      OccupancyGrid grid;
      grid.Bricks = { { 7, 5, 6 } };
      grid.Occupied.resize(7 * 5 * 6);
      for (auto& o : grid.Occupied)
      {
        o = unit(rng) < emptyFraction ? 0 : 1;
      }
      std::vector<unsigned char> toOccupied, toEmpty;
      grid.StateDistances(cap, toOccupied, toEmpty);
      CHECK(toOccupied.size() == grid.Occupied.size() && toEmpty.size() == grid.Occupied.size());
      for (Index z = 0; z < 6; ++z)
      {
        for (Index y = 0; y < 5; ++y)
        {
          for (Index x = 0; x < 7; ++x)
          {
            const Index b = grid.BrickIndex(x, y, z);
            int nearest[2] = { cap, cap }; // to an empty, to an occupied brick
            for (Index qz = 0; qz < 6; ++qz)
            {
              for (Index qy = 0; qy < 5; ++qy)
              {
                for (Index qx = 0; qx < 7; ++qx)
                {
                  const int d = static_cast<int>(std::max({ std::abs(qx - x), std::abs(qy - y),
                    std::abs(qz - z) }));
                  int& n = nearest[grid.Occupied[grid.BrickIndex(qx, qy, qz)] ? 1 : 0];
                  n = std::min(n, d);
                }
              }
            }
            CHECK(toOccupied[b] == nearest[1]);
            CHECK(toEmpty[b] == nearest[0]);
            CHECK((toOccupied[b] == 0) == (grid.Occupied[b] != 0));
          }
        }
      }
    }
  }
}

// The brick edge the mappers choose: the smallest power-of-2 multiple of the smallest edge
// whose grid stays within the brick budget, at most 64.
void TestBrickSizeWithin()
{
  const int small[3] = { 45, 45, 131 };
  CHECK(OccupancyGrid::BrickSizeWithin(small, 2, 2097152.0) == 2);
  CHECK(OccupancyGrid::BrickSizeWithin(small, 4, 16384.0) == 4); // 12 x 12 x 33 = 4752 bricks
  const int brain[3] = { 139, 164, 266 };
  CHECK(OccupancyGrid::BrickSizeWithin(brain, 4, 16384.0) == 8); // 4^3: 96145 bricks, 8^3: 12852
  const int exact[3] = { 64, 64, 64 }; // 8^3 bricks: exactly 512, within a budget of 512
  CHECK(OccupancyGrid::BrickSizeWithin(exact, 1, 512.0) == 8);
  CHECK(OccupancyGrid::BrickSizeWithin(exact, 1, 511.0) == 16);
  const int huge[3] = { 1 << 20, 1 << 20, 1 << 20 };
  CHECK(OccupancyGrid::BrickSizeWithin(huge, 2, 8.0) == 64); // the cap
  CHECK(OccupancyGrid::BrickSizeWithin(exact, 0, 1e9) == 1);  // an edge below 1 counts as 1
}
}

int main()
{
  TestBrickSizeWithin();
  TestBruteForce();
  TestBoundarySite();
  TestReconstructionInBounds();
  TestNaN();
  TestZeroOpacity();
  TestStateDistances();
  if (Failures)
  {
    std::printf("%d failure(s)\n", Failures);
  }
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
