// Unit tests of the thesis's reconstruction kernels (Core/bccReconstructionThesis.h),
// built and run without VTK: exactness where the theory promises it (linear
// precision, interpolation, exact gradients on linear fields), agreement with
// independent computations (brute-force tetrahedron search, central
// differences, closed-form corner values), continuity across cell,
// tetrahedron and plane boundaries, out-of-domain policies, NaN locality
// within the support radius, and deterministic view-direction ties.
#include "bccCoreTest.h"
#include "bccReconstructionThesis.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace
{
using bcc::Index;
using bcc::Lattice3;
using Field = std::function<double(const double x[3])>;

/** A volume: samples of `field` on an extent and geometry. */
struct Volume
{
  std::vector<double> Values;
  bcc::SampleGrid Grid;

  Volume(const bcc::Extent& box, const bcc::Geometry& g, const Field& field)
  {
    Grid.Box = box;
    Grid.Lattice = g;
    Values.resize(static_cast<size_t>(box.NumberOfSamples()));
    for (Index id = 0; id < box.NumberOfSamples(); ++id)
    {
      const auto ijk = box.PointIndex(id);
      double x[3];
      g.IndexToPosition(ijk[0], ijk[1], ijk[2], x);
      Values[static_cast<size_t>(id)] = field(x);
    }
    Grid.Data = Values.data();
  }
};

/** One scheme under test: a name, its kernel and its promised properties. */
struct Scheme
{
  const char* Name;
  std::function<double(const bcc::thesis::SiteReader&, const double*, double*)> Evaluate;
  std::function<double(const bcc::thesis::SiteReader&)> Radius;
  bool Continuous;
  bool LinearEverywhere;
};

std::vector<Scheme> Schemes(int axis, const bcc::Geometry& g)
{
  std::vector<Scheme> s;
  bcc::thesis::NearestKernel nearest;
  s.push_back({ "nearest",
    [=](const bcc::thesis::SiteReader& r, const double* x, double* gr) {
      return nearest.Evaluate(r, x, gr);
    },
    [](const bcc::thesis::SiteReader& r) { return bcc::thesis::NearestKernel::SupportRadius(r); },
    false, false });
  bcc::thesis::BilinearKernel bilinear;
  bilinear.Axis = axis;
  s.push_back({ "bilinear",
    [=](const bcc::thesis::SiteReader& r, const double* x, double* gr) {
      return bilinear.Evaluate(r, x, gr);
    },
    [=](const bcc::thesis::SiteReader& r) { return bilinear.SupportRadius(r); }, false, false });
  bcc::thesis::SimplifiedTrilinearKernel simplified;
  simplified.Axis = axis;
  simplified.Shear[0] = 1;
  simplified.Shear[1] = -1;
  s.push_back({ "simplified-trilinear",
    [=](const bcc::thesis::SiteReader& r, const double* x, double* gr) {
      return simplified.Evaluate(r, x, gr);
    },
    [=](const bcc::thesis::SiteReader& r) { return simplified.SupportRadius(r); }, false, false });
  bcc::thesis::BilinearSpatialKernel spatial;
  spatial.Axis = axis;
  s.push_back({ "bilinear-spatial",
    [=](const bcc::thesis::SiteReader& r, const double* x, double* gr) {
      return spatial.Evaluate(r, x, gr);
    },
    [=](const bcc::thesis::SiteReader& r) { return spatial.SupportRadius(r); }, true, true });
  bcc::thesis::BarycentricKernel barycentric;
  s.push_back({ "barycentric",
    [=](const bcc::thesis::SiteReader& r, const double* x, double* gr) {
      return barycentric.Evaluate(r, x, gr);
    },
    [](const bcc::thesis::SiteReader& r) {
      return bcc::thesis::BarycentricKernel::SupportRadius(r);
    },
    true, true });
  for (int corners : { 2, 6 })
  {
    bcc::thesis::TrilinearKernel tri;
    tri.SetCornerSamples(corners);
    tri.SetInverseDistanceWeights(g);
    s.push_back({ corners == 2 ? "trilinear-2" : "trilinear-6",
      [=](const bcc::thesis::SiteReader& r, const double* x, double* gr) {
        return tri.Evaluate(r, x, gr);
      },
      [=](const bcc::thesis::SiteReader& r) { return tri.SupportRadius(r); }, true, true });
  }
  return s;
}

bcc::Extent Box(Index i0, Index i1, Index j0, Index j1, Index k0, Index k1)
{
  bcc::Extent e;
  e.Lo[0] = i0;
  e.Hi[0] = i1;
  e.Lo[1] = j0;
  e.Hi[1] = j1;
  e.Lo[2] = k0;
  e.Hi[2] = k1;
  return e;
}

double Linear(const double x[3])
{
  return 0.7 * x[0] - 1.3 * x[1] + 2.1 * x[2] + 0.4;
}
const double LinearGradient[3] = { 0.7, -1.3, 2.1 };

double Smooth(const double x[3])
{
  return std::sin(1.3 * x[0] + 0.2) * std::cos(0.9 * x[1] - 0.4) + 0.5 * std::sin(1.1 * x[2]);
}

/** Random point whose lattice coordinates lie in [lo + margin, hi - margin]. */
void RandomInterior(std::mt19937& rng, const bcc::SampleGrid& grid, double margin, double L[3])
{
  for (int a = 0; a < 3; ++a)
  {
    std::uniform_real_distribution<double> u(
      grid.Box.LatticeLo(a) + margin, grid.Box.LatticeHi(a) - margin);
    L[a] = u(rng);
  }
}

void Position(const bcc::SampleGrid& grid, const double L[3], double x[3])
{
  grid.Lattice.LatticeToPosition(L, x);
}

// Linear fields: exact values (1e-9 relative) and exact gradients wherever the
// support is inside the volume; on the planes (and mid-planes) for the
// plane-projecting schemes. Also on a scaled lattice with negative origin and
// negative extent.
void TestLinearPrecision()
{
  bcc::Geometry geometries[2];
  geometries[1].Origin[0] = -3.0;
  geometries[1].Origin[1] = -0.5;
  geometries[1].Origin[2] = -2.25;
  geometries[1].Spacing[0] = 0.3;
  geometries[1].Spacing[1] = 0.7;
  geometries[1].Spacing[2] = 0.45;
  const bcc::Extent boxes[2] = { Box(0, 7, 0, 7, 0, 15), Box(-6, 2, -3, 5, -9, 6) };
  std::mt19937 rng(7);
  for (int v = 0; v < 2; ++v)
  {
    Volume vol(boxes[v], geometries[v], Linear);
    const bcc::thesis::SiteReader reader(vol.Grid);
    for (int axis = 0; axis < 3; ++axis)
    {
      for (const Scheme& s : Schemes(axis, geometries[v]))
      {
        int bad = 0, badGradient = 0;
        for (int n = 0; n < 2000; ++n)
        {
          double L[3], x[3], g[3];
          RandomInterior(rng, vol.Grid, 4.0, L);
          if (!s.LinearEverywhere)
          {
            if (std::string(s.Name) == "nearest")
            {
              // exact only at the sites
              const Lattice3 site = bcc::NearestSite(geometries[v], L);
              for (int a = 0; a < 3; ++a)
              {
                L[a] = static_cast<double>(site[a]);
              }
            }
            else
            {
              // on a plane (bilinear) or a plane / mid-plane (simplified)
              const double step = std::string(s.Name) == "bilinear" ? 1.0 : 0.5;
              L[axis] = std::round(L[axis] / step) * step;
            }
          }
          Position(vol.Grid, L, x);
          const double value = s.Evaluate(reader, x, g);
          const double truth = Linear(x);
          if (!(std::abs(value - truth) <= 1e-9 * (1.0 + std::abs(truth))))
          {
            ++bad;
          }
          for (int a = 0; a < 3; ++a)
          {
            double expected = LinearGradient[a];
            if (std::string(s.Name) == "nearest" || (!s.LinearEverywhere && a == axis))
            {
              expected = 0.0; // piecewise constant / constant along the normal
            }
            if (!(std::abs(g[a] - expected) <= 1e-9 * 4.0))
            {
              ++badGradient;
            }
          }
        }
        if (bad || badGradient)
        {
          std::printf("linear precision %s axis %d volume %d: %d values, %d gradients wrong\n",
            s.Name, axis, v, bad, badGradient);
        }
        CHECK(bad == 0 && badGradient == 0);
      }
    }
  }
}

// Interpolating: every scheme returns the sample value at every sample, with
// random data, including the boundary samples and negative indices.
void TestInterpolation()
{
  bcc::Geometry g;
  g.Origin[0] = -1.0;
  g.Origin[1] = -2.0;
  g.Origin[2] = -0.75;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Volume vol(Box(-3, 2, -2, 3, -5, 4), g, [&](const double*) { return u(rng); });
  for (const auto policy : { bcc::OutOfDomain::Clamp, bcc::OutOfDomain::NaN })
  {
    vol.Grid.Policy = policy;
    const bcc::thesis::SiteReader reader(vol.Grid);
    for (int axis = 0; axis < 3; ++axis)
    {
      for (const Scheme& s : Schemes(axis, g))
      {
        int bad = 0;
        for (Index id = 0; id < vol.Grid.Box.NumberOfSamples(); ++id)
        {
          const auto ijk = vol.Grid.Box.PointIndex(id);
          double x[3];
          g.IndexToPosition(ijk[0], ijk[1], ijk[2], x);
          if (s.Evaluate(reader, x, nullptr) != vol.Values[static_cast<size_t>(id)])
          {
            ++bad;
          }
        }
        if (bad)
        {
          std::printf("interpolation %s axis %d policy %d: %d samples wrong\n", s.Name, axis,
            static_cast<int>(policy), bad);
        }
        CHECK(bad == 0);
      }
    }
  }
}

// Gradients against central differences of the value, where the one-sided
// differences agree (i.e. away from the pieces' boundaries; most points).
void TestGradients()
{
  bcc::Geometry g;
  g.Spacing[0] = 0.2;
  g.Spacing[1] = 0.2;
  g.Spacing[2] = 0.1;
  Volume vol(Box(0, 15, 0, 15, 0, 31), g, Smooth);
  const bcc::thesis::SiteReader reader(vol.Grid);
  std::mt19937 rng(5);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (const Scheme& s : Schemes(axis, g))
    {
      int tested = 0, bad = 0;
      for (int n = 0; n < 1000; ++n)
      {
        double L[3], x[3], grad[3];
        RandomInterior(rng, vol.Grid, 4.0, L);
        Position(vol.Grid, L, x);
        const double f = s.Evaluate(reader, x, grad);
        bool smooth = true;
        double central[3];
        for (int a = 0; a < 3; ++a)
        {
          const double h = 1e-6;
          double xp[3] = { x[0], x[1], x[2] }, xm[3] = { x[0], x[1], x[2] };
          xp[a] += h;
          xm[a] -= h;
          const double fp = s.Evaluate(reader, xp, nullptr), fm = s.Evaluate(reader, xm, nullptr);
          smooth = smooth && std::abs((fp - f) - (f - fm)) <= 1e-9;
          central[a] = (fp - fm) / (2 * h);
        }
        if (!smooth)
        {
          continue;
        }
        ++tested;
        for (int a = 0; a < 3; ++a)
        {
          if (!(std::abs(grad[a] - central[a]) <= 1e-5 * (1.0 + std::abs(central[a]))))
          {
            ++bad;
          }
        }
      }
      if (bad || tested < 900)
      {
        std::printf("gradient %s axis %d: %d of %d wrong\n", s.Name, axis, bad, tested);
      }
      CHECK(bad == 0 && tested >= 900);
    }
  }
}

// Continuity of the continuous schemes at points exactly on planes, cube
// faces, edges and vertices, tetrahedron faces (|r_b| = |r_c|) and sites:
// approached from both sides along random directions (eps 1e-9).
void TestContinuity()
{
  bcc::Geometry g;
  g.Origin[0] = -2.0;
  g.Origin[1] = -1.5;
  g.Origin[2] = -3.0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Volume vol(Box(-4, 4, -4, 4, -8, 8), g, [&](const double*) { return u(rng); });
  const bcc::thesis::SiteReader reader(vol.Grid);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (const Scheme& s : Schemes(axis, g))
    {
      if (!s.Continuous)
      {
        continue;
      }
      double worst = 0.0;
      for (int n = 0; n < 3000; ++n)
      {
        double L[3];
        RandomInterior(rng, vol.Grid, 4.0, L);
        const int kind = n % 6;
        if (kind == 0) // a plane / cube face
        {
          L[n % 3] = std::round(L[n % 3]);
        }
        else if (kind == 1) // a cube edge
        {
          L[n % 3] = std::round(L[n % 3]);
          L[(n + 1) % 3] = std::round(L[(n + 1) % 3]);
        }
        else if (kind == 2) // a vertex or site
        {
          for (double& c : L)
          {
            c = std::round(c);
          }
        }
        else if (kind == 3) // a tetrahedron face |r_b| = |r_c| in the primary cube
        {
          const double cb = 2.0 * std::floor(L[1] * 0.5) + 1.0;
          const double cc = 2.0 * std::floor(L[2] * 0.5) + 1.0;
          L[2] = cc + (L[1] - cb);
        }
        else if (kind == 4) // a primary-cube face (sub-lattice boundary of the octants)
        {
          L[n % 3] = 2.0 * std::round(L[n % 3] * 0.5);
        }
        // kind 5: a generic point
        double x[3];
        Position(vol.Grid, L, x);
        double d[3] = { u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5 };
        const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        double xp[3], xm[3];
        for (int a = 0; a < 3; ++a)
        {
          xp[a] = x[a] + 1e-9 * d[a] / len;
          xm[a] = x[a] - 1e-9 * d[a] / len;
        }
        const double f0 = s.Evaluate(reader, x, nullptr);
        worst = std::max(worst, std::abs(s.Evaluate(reader, xp, nullptr) - f0));
        worst = std::max(worst, std::abs(s.Evaluate(reader, xm, nullptr) - f0));
      }
      if (!(worst <= 1e-7))
      {
        std::printf("continuity %s axis %d: jump %g\n", s.Name, axis, worst);
      }
      CHECK(worst <= 1e-7);
    }
  }
}

// Barycentric against a brute-force search over all tetrahedra near the point.
void TestBarycentricBruteForce()
{
  bcc::Geometry g;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Volume vol(Box(0, 5, 0, 5, 0, 11), g, [&](const double*) { return u(rng); });
  const bcc::thesis::SiteReader reader(vol.Grid);
  const bcc::thesis::BarycentricKernel kernel{};
  int bad = 0;
  for (int n = 0; n < 2000; ++n)
  {
    double L[3], x[3];
    RandomInterior(rng, vol.Grid, 3.0, L);
    Position(vol.Grid, L, x);
    bool found = false;
    double expected = 0.0;
    const Lattice3 base = bcc::PrimaryCell(L);
    for (int type = 0; type < 12 && !found; ++type)
    {
      for (Index dz = -2; dz <= 2 && !found; dz += 2)
      {
        for (Index dy = -2; dy <= 2 && !found; dy += 2)
        {
          for (Index dx = -2; dx <= 2 && !found; dx += 2)
          {
            const bcc::Tetrahedron t = bcc::Tetrahedron::FromType(
              type, Lattice3{ base[0] + dx, base[1] + dy, base[2] + dz });
            double w[4];
            t.Barycentric(L, w);
            if (w[0] >= -1e-12 && w[1] >= -1e-12 && w[2] >= -1e-12 && w[3] >= -1e-12)
            {
              found = true;
              for (int v = 0; v < 4; ++v)
              {
                expected += w[v] * vol.Grid.AtSite(t.Vertex(v));
              }
            }
          }
        }
      }
    }
    if (!found || !(std::abs(kernel.Evaluate(reader, x, nullptr) - expected) <= 1e-12))
    {
      ++bad;
    }
  }
  CHECK(bad == 0);
}

// Trilinear corners in closed form: at a missing corner q = (1, 0, 0) the value
// is (f(0,0,0) + f(2,0,0)) / 2 (2 samples) or the octahedron combination
// (6 samples); at a cube centre the mean of the 8 corners. Weights for a true
// lattice: (sqrt 2 - 1)/2 and (2 - sqrt 2)/4; 2 w_ab + 4 w_cf = 1 on any lattice.
void TestTrilinearCorners()
{
  bcc::Geometry g;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Volume vol(Box(-2, 3, -2, 3, -4, 5), g, [&](const double*) { return u(rng); });
  const bcc::thesis::SiteReader reader(vol.Grid);
  bcc::thesis::TrilinearKernel two, six;
  two.SetCornerSamples(2);
  six.SetInverseDistanceWeights(g);
  CHECK(std::abs(six.GetWeightAB(0) - (std::sqrt(2.0) - 1.0) / 2.0) < 1e-15);
  CHECK(std::abs(six.GetWeightCF(2) - (2.0 - std::sqrt(2.0)) / 4.0) < 1e-15);
  auto f = [&](Index X, Index Y, Index Z) { return vol.Grid.AtSite(Lattice3{ X, Y, Z }); };
  const double L[3] = { 1.0, 0.0, 0.0 };
  double x[3];
  Position(vol.Grid, L, x);
  CHECK(std::abs(two.Evaluate(reader, x, nullptr) - 0.5 * (f(0, 0, 0) + f(2, 0, 0))) < 1e-14);
  const double octahedron = six.GetWeightAB(0) * (f(0, 0, 0) + f(2, 0, 0)) +
    six.GetWeightCF(0) * (f(1, 1, 1) + f(1, -1, 1) + f(1, 1, -1) + f(1, -1, -1));
  CHECK(std::abs(six.Evaluate(reader, x, nullptr) - octahedron) < 1e-14);
  // Corner (0, 1, 0) of the same cube: odd-one-out axis y.
  const double L2[3] = { 0.0, -1.0, 0.0 };
  Position(vol.Grid, L2, x);
  CHECK(std::abs(two.Evaluate(reader, x, nullptr) - 0.5 * (f(0, 0, 0) + f(0, -2, 0))) < 1e-14);

  bcc::Geometry scaled;
  scaled.Spacing[0] = 0.3;
  scaled.Spacing[1] = 0.9;
  scaled.Spacing[2] = 0.2;
  bcc::thesis::TrilinearKernel k;
  k.SetInverseDistanceWeights(scaled);
  for (int a = 0; a < 3; ++a)
  {
    CHECK(std::abs(2.0 * k.GetWeightAB(a) + 4.0 * k.GetWeightCF(a) - 1.0) < 1e-15);
  }
}

// Support radii: closed forms for a true BCC lattice (T = 1), and a NaN sample
// changes only points within the radius (and does change the sample itself).
void TestSupportAndNaN()
{
  bcc::Geometry g;
  Volume probe(Box(0, 1, 0, 1, 0, 1), g, Linear);
  const bcc::thesis::SiteReader r(probe.Grid);
  CHECK(std::abs(bcc::thesis::NearestKernel::SupportRadius(r) - std::sqrt(5.0) / 4.0) < 1e-15);
  CHECK(std::abs(bcc::thesis::BarycentricKernel::SupportRadius(r) - 1.0) < 1e-15);
  {
    // The Voronoi vertex (T/2, T/4, 0) is sqrt(5)/4 from its nearest sites.
    const double L[3] = { 1.0, 0.5, 0.0 };
    const Lattice3 s = bcc::NearestSite(g, L);
    const double d[3] = { L[0] - s[0], L[1] - s[1], L[2] - s[2] };
    CHECK(std::abs(std::sqrt(g.Distance2(d)) - std::sqrt(5.0) / 4.0) < 1e-15);
  }
  const bcc::Geometry geometries[2] = { g, [] {
                                         bcc::Geometry s;
                                         s.Spacing[0] = 0.8;
                                         s.Spacing[1] = 1.1;
                                         s.Spacing[2] = 0.35;
                                         return s;
                                       }() };
  std::mt19937 rng(23);
  for (const bcc::Geometry& geo : geometries)
  {
    Volume vol(Box(0, 7, 0, 7, 0, 15), geo, Smooth);
    const Lattice3 bad = bcc::IndexToLattice(3, 4, 7);
    vol.Values[static_cast<size_t>(vol.Grid.Box.PointId(bad))] =
      std::numeric_limits<double>::quiet_NaN();
    double badPos[3];
    geo.LatticeToPosition(bad, badPos);
    const bcc::thesis::SiteReader reader(vol.Grid);
    for (int axis = 0; axis < 3; ++axis)
    {
      for (const Scheme& s : Schemes(axis, geo))
      {
        const double radius = s.Radius(reader);
        int violations = 0, affected = 0;
        for (int n = 0; n < 20000; ++n)
        {
          double L[3], x[3];
          for (int a = 0; a < 3; ++a)
          {
            std::uniform_real_distribution<double> u(bad[a] - 8.0, bad[a] + 8.0);
            L[a] = u(rng);
          }
          Position(vol.Grid, L, x);
          if (std::isnan(s.Evaluate(reader, x, nullptr)))
          {
            ++affected;
            const double d = std::sqrt((x[0] - badPos[0]) * (x[0] - badPos[0]) +
              (x[1] - badPos[1]) * (x[1] - badPos[1]) + (x[2] - badPos[2]) * (x[2] - badPos[2]));
            if (d > radius * (1.0 + 1e-12))
            {
              ++violations;
            }
          }
        }
        if (violations)
        {
          std::printf("NaN locality %s axis %d: %d points beyond radius %g\n", s.Name, axis,
            violations, radius);
        }
        CHECK(violations == 0 && affected > 0);
        CHECK(std::isnan(s.Evaluate(reader, badPos, nullptr)));
      }
    }
  }
}

// Out-of-domain policies: far outside, CONSTANT gives the constant (the weights
// form a partition of unity) and NAN gives NaN; CLAMP stays within the sample
// range (all weights are non-negative); a point whose support lies inside is
// finite under NAN. Non-finite or huge coordinates are NaN.
void TestPolicies()
{
  bcc::Geometry g;
  g.Origin[0] = -2.0;
  g.Origin[1] = -2.0;
  g.Origin[2] = -2.0;
  Volume vol(Box(0, 4, 0, 4, 0, 8), g, Smooth);
  double lo = vol.Values[0], hi = vol.Values[0];
  for (double v : vol.Values)
  {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double far[3] = { 40.0, -35.0, 60.0 };
  const double centre[3] = { 0.0, 0.0, 0.0 };
  const double inf = std::numeric_limits<double>::infinity();
  const double bads[3][3] = { { std::nan(""), 0.0, 0.0 }, { 0.0, inf, 0.0 }, { 0.0, 0.0, 1e300 } };
  std::mt19937 rng(29);
  for (int axis = 0; axis < 3; ++axis)
  {
    for (const Scheme& s : Schemes(axis, g))
    {
      vol.Grid.Policy = bcc::OutOfDomain::Constant;
      vol.Grid.Constant = 3.25;
      {
        const bcc::thesis::SiteReader reader(vol.Grid);
        double grad[3];
        CHECK(s.Evaluate(reader, far, grad) == 3.25);
        CHECK(grad[0] == 0.0 && grad[1] == 0.0 && grad[2] == 0.0);
      }
      vol.Grid.Policy = bcc::OutOfDomain::NaN;
      {
        const bcc::thesis::SiteReader reader(vol.Grid);
        CHECK(std::isnan(s.Evaluate(reader, far, nullptr)));
        CHECK(std::isfinite(s.Evaluate(reader, centre, nullptr)));
        for (const auto& b : bads)
        {
          double grad[3];
          CHECK(std::isnan(s.Evaluate(reader, b, grad)) && std::isnan(grad[0]));
        }
      }
      vol.Grid.Policy = bcc::OutOfDomain::Clamp;
      {
        const bcc::thesis::SiteReader reader(vol.Grid);
        int outside = 0;
        for (int n = 0; n < 2000; ++n)
        {
          std::uniform_real_distribution<double> u(-5.0, 5.0);
          const double x[3] = { u(rng), u(rng), u(rng) };
          const double v = s.Evaluate(reader, x, nullptr);
          if (!(v >= lo - 1e-12 && v <= hi + 1e-12))
          {
            ++outside;
          }
        }
        CHECK(outside == 0);
      }
    }
  }
}

// View-direction choices: ties go to the lower axis, deterministically; shear
// directions follow the view and are +1 on a tie.
void TestViewDirection()
{
  const double d1[3] = { 1.0, 1.0, 0.0 }, d2[3] = { 0.0, -1.0, 1.0 }, d3[3] = { 1.0, 1.0, 1.0 },
               d4[3] = { -0.2, 0.1, -0.3 }, d5[3] = { 0.0, 0.0, -1.0 };
  CHECK(bcc::thesis::SelectPlaneStackAxis(d1) == 0);
  CHECK(bcc::thesis::SelectPlaneStackAxis(d2) == 1);
  CHECK(bcc::thesis::SelectPlaneStackAxis(d3) == 0);
  CHECK(bcc::thesis::SelectPlaneStackAxis(d4) == 2);
  bcc::thesis::SimplifiedTrilinearKernel k;
  k.SetViewDirection(d4); // normal z (negative); u = x (-0.2), v = y (0.1)
  CHECK(k.Axis == 2 && k.Shear[0] == 1 && k.Shear[1] == -1);
  k.SetViewDirection(d5);
  CHECK(k.Axis == 2 && k.Shear[0] == 1 && k.Shear[1] == 1);
  k.SetViewDirection(d2); // normal y (-1); u = z (1), v = x (0)
  CHECK(k.Axis == 1 && k.Shear[0] == -1 && k.Shear[1] == 1);
}

// The bilinear and simplified schemes project along the normal: constant
// along it within a layer, and the layer boundaries are where documented.
void TestProjection()
{
  bcc::Geometry g;
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Volume vol(Box(0, 5, 0, 5, 0, 11), g, [&](const double*) { return u(rng); });
  const bcc::thesis::SiteReader reader(vol.Grid);
  bcc::thesis::BilinearKernel bilinear;
  bilinear.Axis = 1;
  double L[3] = { 4.3, 5.0, 4.7 }, x[3];
  Position(vol.Grid, L, x);
  const double onPlane = bilinear.Evaluate(reader, x, nullptr);
  L[1] = 5.49;
  Position(vol.Grid, L, x);
  CHECK(bilinear.Evaluate(reader, x, nullptr) == onPlane);
  L[1] = 4.5; // exactly half-way: the upper plane (5)
  Position(vol.Grid, L, x);
  CHECK(bilinear.Evaluate(reader, x, nullptr) == onPlane);
  bcc::thesis::SimplifiedTrilinearKernel simplified;
  simplified.Axis = 1;
  L[1] = 5.5;
  Position(vol.Grid, L, x);
  const double mid = simplified.Evaluate(reader, x, nullptr);
  L[1] = 5.3; // nearest layer is the mid-plane 5.5 (5.25 goes up)
  Position(vol.Grid, L, x);
  CHECK(simplified.Evaluate(reader, x, nullptr) == mid);
  L[1] = 5.25;
  Position(vol.Grid, L, x);
  CHECK(simplified.Evaluate(reader, x, nullptr) == mid);
  // At a short-edge midpoint the mid-plane value is the mean of the edge's ends.
  const double Lm[3] = { 5.5, 5.5, 5.5 }; // midpoint of (5,5,5)-(6,6,6) with shear (+1,+1)
  Position(vol.Grid, Lm, x);
  simplified.Shear[0] = 1;
  simplified.Shear[1] = 1;
  const double expected =
    0.5 * (vol.Grid.AtSite(Lattice3{ 5, 5, 5 }) + vol.Grid.AtSite(Lattice3{ 6, 6, 6 }));
  CHECK(std::abs(simplified.Evaluate(reader, x, nullptr) - expected) < 1e-15);
}
}

// The block paths (EvaluateMany: nearest, barycentric) give exactly the
// per-point values, for points inside, across the border and beyond the
// volume, for bad coordinates, under every policy, with NaN samples, and for
// counts that are not a multiple of the block.
void TestEvaluateMany()
{
  bcc::Geometry g;
  g.Origin[0] = -1.5;
  g.Origin[1] = 0.25;
  g.Origin[2] = -2.0;
  g.Spacing[0] = 0.8;
  g.Spacing[1] = 1.1;
  g.Spacing[2] = 0.45;
  Volume vol(Box(-3, 4, -2, 5, -5, 7), g, Smooth);
  vol.Values[17] = std::nan("");
  const Index n = 3 * bcc::thesis::BatchBlock + 5;
  std::vector<double> xyz(static_cast<size_t>(3 * n));
  std::mt19937 rng(31);
  for (Index p = 0; p < n; ++p)
  {
    double L[3];
    RandomInterior(rng, vol.Grid, -4.0, L);
    Position(vol.Grid, L, &xyz[static_cast<size_t>(3 * p)]);
  }
  xyz[3] = std::nan("");
  xyz[7] = std::numeric_limits<double>::infinity();
  xyz[11] = 1e300;
  const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  for (int policy = 0; policy < 3; ++policy)
  {
    vol.Grid.Policy = static_cast<bcc::OutOfDomain>(policy);
    vol.Grid.Constant = -0.75;
    const bcc::thesis::SiteReader reader(vol.Grid);
    std::vector<double> nearest(static_cast<size_t>(n)), barycentric(static_cast<size_t>(n));
    bcc::thesis::NearestKernel{}.EvaluateMany(reader, n, xyz.data(), nearest.data());
    bcc::thesis::BarycentricKernel{}.EvaluateMany(reader, n, xyz.data(), barycentric.data());
    int mismatches = 0;
    for (Index p = 0; p < n; ++p)
    {
      const double* x = &xyz[static_cast<size_t>(3 * p)];
      mismatches += !same(nearest[p], bcc::thesis::NearestKernel{}.Evaluate(reader, x, nullptr));
      mismatches +=
        !same(barycentric[p], bcc::thesis::BarycentricKernel{}.Evaluate(reader, x, nullptr));
    }
    CHECK(mismatches == 0);
  }
}

int main()
{
  TestLinearPrecision();
  TestInterpolation();
  TestGradients();
  TestContinuity();
  TestBarycentricBruteForce();
  TestTrilinearCorners();
  TestSupportAndNaN();
  TestPolicies();
  TestViewDirection();
  TestProjection();
  TestEvaluateMany();
  std::printf("TestPlaneAndCellSchemes: %s (%d failures)\n", Failures ? "FAILED" : "OK", Failures);
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
