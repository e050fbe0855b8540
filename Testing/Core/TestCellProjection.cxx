// Unit tests of the VTK-free projected-tetrahedra core (Core/bccCellProjection.h),
// built and run without VTK:
//  1. ProjectTetrahedron exactness: linear interpolation over the Shirley-Tuchman fan
//     reproduces the exact ray/tetrahedron intersection (entry and exit depth, chord
//     length, a linear field at entry and exit), the fan tiles the projected hull
//     (no gaps, no overlaps, nothing outside), the weights are convex.
//  2. Degenerate views (axes, diagonals, edges, grazing angles) through ViewTable::Build
//     on the true-BCC and the Cartesian layouts.
//  3. ComplexLayout: the BCC complex against bcc::Tetrahedron and TetrahedronEnumeration,
//     the Cartesian 5-tetrahedra split and its matching face diagonals.
//  4. VisibleComplexes: counts, traversal completeness, back-to-front order of
//     face-adjacent complexes (orthographic and perspective), memory, virtual complexes.
//  5. Visibility orders on BCC: the power (circumcentre) order is exact; the thesis's
//     complex traversal is measured (and is exact on the Cartesian layout).
//  6. SortByKey against std::stable_sort, special keys, argument checks.
// Prints the measured figures (counts, maximum errors, violated-pair fractions).
#include "bccCellProjection.h"
#include "bccCoreTest.h"
#include "bccLattice.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

namespace
{
using Vec3 = std::array<double, 3>;
const double Inf = std::numeric_limits<double>::infinity();
const double Pi = 3.14159265358979323846;

std::mt19937_64 Rng(0x5eedce11u);
double Uniform(double a, double b)
{
  return std::uniform_real_distribution<double>(a, b)(Rng);
}
int UniformInt(int a, int b)
{
  return std::uniform_int_distribution<int>(a, b)(Rng);
}

Vec3 Sub(const double* a, const double* b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Vec3 Cross(const Vec3& a, const Vec3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Dot(const Vec3& a, const Vec3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double Norm(const Vec3& a)
{
  return std::sqrt(Dot(a, a));
}
Vec3 Normalize(const Vec3& a)
{
  const double n = Norm(a);
  return { a[0] / n, a[1] / n, a[2] / n };
}
double Orient2(const double* a, const double* b, const double* c)
{
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}
double SignedVolume(const double v[4][3])
{
  return Dot(Sub(v[1], v[0]), Cross(Sub(v[2], v[0]), Sub(v[3], v[0]))) / 6.0;
}

/** Rows u, v, w of a proper rotation with w = towardsViewer (normalised); the
 * first row is the world axis least aligned with w made orthogonal (exact for
 * axis-aligned views), then rolled about w by `roll`. */
void ViewFromDirection(const Vec3& towardsViewer, double roll, double R[3][3])
{
  const Vec3 w = Normalize(towardsViewer);
  int a = 0;
  for (int k = 1; k < 3; ++k)
  {
    if (std::abs(w[k]) < std::abs(w[a]))
    {
      a = k;
    }
  }
  Vec3 e = { 0, 0, 0 };
  e[a] = 1.0;
  const double d = Dot(e, w);
  const Vec3 u0 = Normalize({ e[0] - d * w[0], e[1] - d * w[1], e[2] - d * w[2] });
  const Vec3 v0 = Cross(w, u0);
  const double c = roll == 0.0 ? 1.0 : std::cos(roll), s = roll == 0.0 ? 0.0 : std::sin(roll);
  for (int k = 0; k < 3; ++k)
  {
    R[0][k] = c * u0[k] + s * v0[k];
    R[1][k] = -s * u0[k] + c * v0[k];
    R[2][k] = w[k];
  }
}

Vec3 RandomUnit()
{
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3 v;
  do
  {
    v = { n(Rng), n(Rng), n(Rng) };
  } while (Norm(v) < 1e-3);
  return Normalize(v);
}

void RandomRotation(double R[3][3])
{
  ViewFromDirection(RandomUnit(), Uniform(0.0, 2.0 * Pi), R);
}

void Apply(const double R[3][3], const double x[3], double y[3])
{
  for (int r = 0; r < 3; ++r)
  {
    y[r] = R[r][0] * x[0] + R[r][1] * x[1] + R[r][2] * x[2];
  }
}

// ---------------------------------------------------------------------------
// 1. Exactness of one projection
// ---------------------------------------------------------------------------
struct ExactnessStats
{
  long Tetrahedra = 0, Class1 = 0, Class2 = 0, BadClass = 0;
  long InsidePoints = 0, Misses = 0, Overlaps = 0;
  long OutsidePoints = 0, OutsideHits = 0;
  long BadWeights = 0, BadThickness = 0;
  double MaxDepthError = 0, MaxChordError = 0, MaxFieldError = 0;
  double MaxAreaError = 0, MaxThickOffset = 0, MaxWeightSumError = 0;
  double MaxError() const { return std::max({ MaxDepthError, MaxChordError, MaxFieldError }); }
  void Print(const char* name) const
  {
    std::printf("  %s: %ld tetrahedra (class 1: %ld, class 2: %ld, bad: %ld), %ld inside points "
                "(misses %ld, overlaps %ld), %ld outside points (hits %ld)\n",
      name, Tetrahedra, Class1, Class2, BadClass, InsidePoints, Misses, Overlaps, OutsidePoints,
      OutsideHits);
    std::printf("    max rel. error: depth %.3g, chord %.3g, field %.3g; fan-area %.3g; thick-point "
                "xy offset %.3g; weight sum %.3g; bad weights %ld, bad thickness %ld\n",
      MaxDepthError, MaxChordError, MaxFieldError, MaxAreaError, MaxThickOffset,
      MaxWeightSumError, BadWeights, BadThickness);
  }
};

/** Convex hull (counter-clockwise) of the projections of the 4 vertices. */
std::vector<std::array<double, 2>> Hull(const double v[4][3])
{
  std::vector<std::array<double, 2>> p(4);
  for (int n = 0; n < 4; ++n)
  {
    p[n] = { v[n][0], v[n][1] };
  }
  std::sort(p.begin(), p.end());
  auto cross = [](const std::array<double, 2>& o, const std::array<double, 2>& a,
                 const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  };
  std::vector<std::array<double, 2>> h(8);
  int k = 0;
  for (int i = 0; i < 4; ++i)
  {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0)
    {
      --k;
    }
    h[k++] = p[i];
  }
  for (int i = 2, t = k + 1; i >= 0; --i)
  {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0)
    {
      --k;
    }
    h[k++] = p[i];
  }
  h.resize(static_cast<std::size_t>(std::max(0, k - 1)));
  return h;
}

/** Exact entry (zmax) and exit (zmin) of the vertical line through (x, y):
 * clips it by the four face half-spaces; false when it misses. */
bool ExactChord(const double v[4][3], double x, double y, double& zEntry, double& zExit)
{
  static const int faces[4][3] = { { 1, 2, 3 }, { 0, 2, 3 }, { 0, 1, 3 }, { 0, 1, 2 } };
  double lo = -Inf, hi = Inf;
  for (int o = 0; o < 4; ++o)
  {
    const double* a = v[faces[o][0]];
    Vec3 n = Cross(Sub(v[faces[o][1]], a), Sub(v[faces[o][2]], a));
    if (Dot(n, Sub(v[o], a)) > 0)
    {
      n = { -n[0], -n[1], -n[2] };
    }
    // n . ((x, y, z) - a) <= 0
    const double c = n[0] * (x - a[0]) + n[1] * (y - a[1]) - n[2] * a[2];
    if (n[2] > 0)
    {
      hi = std::min(hi, -c / n[2]);
    }
    else if (n[2] < 0)
    {
      lo = std::max(lo, -c / n[2]);
    }
    else if (c > 0)
    {
      return false;
    }
  }
  zEntry = hi;
  zExit = lo;
  return lo <= hi;
}

/**
 * Checks projection p of tetrahedron v (view coordinates): class and outline,
 * weights, thickness, fan area against the hull, and at random screen points
 * the interpolated (entry, exit, chord, field at entry, field at exit) against
 * the exact clip of the vertical line; points outside the hull hit no triangle.
 */
void CheckProjection(const double v[4][3], const bcc::TetrahedronProjection& p, int points,
  ExactnessStats& s, bool verbose = false)
{
  ++s.Tetrahedra;
  double scale = 0.0;
  for (int a = 0; a < 4; ++a)
  {
    for (int b = a + 1; b < 4; ++b)
    {
      scale = std::max(scale, Norm(Sub(v[a], v[b])));
    }
  }
  // Class and outline.
  bool classOk = (p.Class == 1 && p.OutlineCount == 3) || (p.Class == 2 && p.OutlineCount == 4);
  int thickVertex = -1;
  if (classOk)
  {
    bool seen[4] = { false, false, false, false };
    for (int k = 0; k < p.OutlineCount; ++k)
    {
      const int o = p.Outline[k];
      classOk = classOk && o >= 0 && o < 4 && !seen[o];
      if (o >= 0 && o < 4)
      {
        seen[o] = true;
      }
    }
    if (p.Class == 1)
    {
      for (int n = 0; n < 4; ++n)
      {
        if (!seen[n])
        {
          thickVertex = n;
        }
      }
      // The thick vertex is one end of the thick chord.
      classOk = classOk && thickVertex >= 0 &&
        (p.Front[thickVertex] == 1.0 || p.Back[thickVertex] == 1.0);
    }
  }
  if (!classOk)
  {
    ++s.BadClass;
    std::printf("    bad class %d / outline count %d\n", p.Class, p.OutlineCount);
    return;
  }
  (p.Class == 1 ? s.Class1 : s.Class2)++;
  // Weights: convex, finite.
  double sf = 0, sb = 0;
  bool weightsOk = true;
  for (int n = 0; n < 4; ++n)
  {
    weightsOk = weightsOk && std::isfinite(p.Front[n]) && std::isfinite(p.Back[n]) &&
      p.Front[n] >= 0.0 && p.Back[n] >= 0.0;
    sf += p.Front[n];
    sb += p.Back[n];
  }
  s.MaxWeightSumError = std::max({ s.MaxWeightSumError, std::abs(sf - 1.0), std::abs(sb - 1.0) });
  if (!weightsOk || !(std::abs(sf - 1.0) <= 1e-12) || !(std::abs(sb - 1.0) <= 1e-12))
  {
    ++s.BadWeights;
  }
  // Thick point: entry and exit project to the same screen point.
  double F[3] = { 0, 0, 0 }, B[3] = { 0, 0, 0 };
  for (int n = 0; n < 4; ++n)
  {
    for (int r = 0; r < 3; ++r)
    {
      F[r] += p.Front[n] * v[n][r];
      B[r] += p.Back[n] * v[n][r];
    }
  }
  s.MaxThickOffset =
    std::max(s.MaxThickOffset, std::hypot(F[0] - B[0], F[1] - B[1]) / scale);
  if (!(F[2] >= B[2]) || !(std::abs(p.Thickness - (F[2] - B[2])) <= 1e-12 * scale) ||
    !(p.Thickness > 0.0) || !(p.Thickness <= scale * (1.0 + 1e-12)))
  {
    ++s.BadThickness;
  }
  // Fan triangles: thick point, Outline[k], Outline[k + 1].
  const double T[3] = { F[0], F[1], 0.0 };
  const int m = p.OutlineCount;
  double fanAbs = 0.0, fanSigned = 0.0;
  for (int k = 0; k < m; ++k)
  {
    const double A = Orient2(T, v[p.Outline[k]], v[p.Outline[(k + 1) % m]]);
    fanAbs += std::abs(A);
    fanSigned += A;
  }
  const auto hull = Hull(v);
  double hullArea = 0.0;
  for (std::size_t k = 0; k < hull.size(); ++k)
  {
    const auto& a = hull[k];
    const auto& b = hull[(k + 1) % hull.size()];
    hullArea += a[0] * b[1] - a[1] * b[0];
  }
  const double areaError = std::max(std::abs(fanAbs - hullArea), std::abs(std::abs(fanSigned) - hullArea)) /
    (scale * scale);
  s.MaxAreaError = std::max(s.MaxAreaError, areaError);

  // The field and the per-vertex attributes.
  const Vec3 g = RandomUnit();
  const double g0 = Uniform(-1.0, 1.0);
  auto field = [&](const double* x) { return g0 + g[0] * x[0] + g[1] * x[1] + g[2] * x[2]; };
  double thick[5] = { F[2], B[2], p.Thickness, 0.0, 0.0 };
  for (int n = 0; n < 4; ++n)
  {
    thick[3] += p.Front[n] * field(v[n]);
    thick[4] += p.Back[n] * field(v[n]);
  }
  auto locate = [&](const double q[2], int& tri, double bary[3]) {
    double best = -Inf;
    int strictly = 0;
    tri = -1;
    for (int k = 0; k < m; ++k)
    {
      const double* a = v[p.Outline[k]];
      const double* b = v[p.Outline[(k + 1) % m]];
      const double A = Orient2(T, a, b);
      if (!(std::abs(A) > 1e-14 * scale * scale))
      {
        continue; // zero-area triangle of a boundary case
      }
      const double b0 = Orient2(q, a, b) / A;
      const double b1 = Orient2(T, q, b) / A;
      const double b2 = 1.0 - b0 - b1;
      const double mn = std::min({ b0, b1, b2 });
      if (mn > 1e-9)
      {
        ++strictly;
      }
      if (mn > best)
      {
        best = mn;
        tri = k;
        bary[0] = b0;
        bary[1] = b1;
        bary[2] = b2;
      }
    }
    if (strictly > 1)
    {
      ++s.Overlaps;
    }
    return best;
  };
  std::exponential_distribution<double> expo(1.0);
  for (int n = 0; n < points; ++n)
  {
    // Inside: a random convex combination of the projected vertices.
    double w[4], ws = 0;
    for (double& x : w)
    {
      x = expo(Rng);
      ws += x;
    }
    double q[2] = { 0, 0 };
    for (int k = 0; k < 4; ++k)
    {
      q[0] += w[k] / ws * v[k][0];
      q[1] += w[k] / ws * v[k][1];
    }
    ++s.InsidePoints;
    int tri;
    double bary[3];
    const double best = locate(q, tri, bary);
    double zEntry, zExit;
    if (tri < 0 || best < -1e-9 || !ExactChord(v, q[0], q[1], zEntry, zExit))
    {
      ++s.Misses;
      continue;
    }
    const double* a = v[p.Outline[tri]];
    const double* b = v[p.Outline[(tri + 1) % m]];
    double value[5];
    const double va[5] = { a[2], a[2], 0.0, field(a), field(a) };
    const double vb[5] = { b[2], b[2], 0.0, field(b), field(b) };
    for (int c = 0; c < 5; ++c)
    {
      value[c] = bary[0] * thick[c] + bary[1] * va[c] + bary[2] * vb[c];
    }
    const double pe[3] = { q[0], q[1], zEntry }, px[3] = { q[0], q[1], zExit };
    const double de = std::max(std::abs(value[0] - zEntry), std::abs(value[1] - zExit)) / scale;
    const double dc = std::abs(value[2] - (zEntry - zExit)) / scale;
    const double df =
      std::max(std::abs(value[3] - field(pe)), std::abs(value[4] - field(px))) / scale;
    if (verbose && std::max({ de, dc, df }) > 1e-9)
    {
      std::printf("    point (%.17g, %.17g): errors %.3g %.3g %.3g\n", q[0], q[1], de, dc, df);
    }
    s.MaxDepthError = std::max(s.MaxDepthError, de);
    s.MaxChordError = std::max(s.MaxChordError, dc);
    s.MaxFieldError = std::max(s.MaxFieldError, df);
  }
  // Outside: random points of the enlarged bounding box clearly outside the hull.
  double lo[2] = { Inf, Inf }, hi[2] = { -Inf, -Inf };
  for (int k = 0; k < 4; ++k)
  {
    for (int c = 0; c < 2; ++c)
    {
      lo[c] = std::min(lo[c], v[k][c]);
      hi[c] = std::max(hi[c], v[k][c]);
    }
  }
  for (int n = 0; n < points; ++n)
  {
    double q[2];
    for (int c = 0; c < 2; ++c)
    {
      const double e = 0.5 * (hi[c] - lo[c]) + 0.1 * scale;
      q[c] = Uniform(lo[c] - e, hi[c] + e);
    }
    double outside = -Inf; // largest distance outside a hull edge
    for (std::size_t k = 0; k < hull.size(); ++k)
    {
      const auto& a = hull[k];
      const auto& b = hull[(k + 1) % hull.size()];
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      const double cr = (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
      outside = std::max(outside, -cr / len);
    }
    if (outside < 1e-6 * scale)
    {
      continue;
    }
    ++s.OutsidePoints;
    int tri;
    double bary[3];
    if (locate(q, tri, bary) >= -1e-12)
    {
      ++s.OutsideHits;
    }
  }
}

bool Passed(const ExactnessStats& s, double tolerance = 1e-9)
{
  return s.BadClass == 0 && s.Misses == 0 && s.Overlaps == 0 && s.OutsideHits == 0 &&
    s.BadWeights == 0 && s.BadThickness == 0 && s.MaxError() < tolerance &&
    s.MaxAreaError < tolerance && s.MaxThickOffset < tolerance;
}

/** World positions of a BCC tetrahedron (T = 2: world = doubled coordinates). */
void LatticeTetrahedron(const bcc::Tetrahedron& t, double x[4][3])
{
  for (int n = 0; n < 4; ++n)
  {
    const auto L = t.Vertex(n);
    for (int a = 0; a < 3; ++a)
    {
      x[n][a] = static_cast<double>(L[a]);
    }
  }
}

void TestProjectionExactness()
{
  std::printf("1. ProjectTetrahedron exactness\n");
  ExactnessStats random, lattice, slivers;
  for (int n = 0; n < 3000; ++n)
  {
    double v[4][3];
    do
    {
      for (auto& x : v)
      {
        for (double& c : x)
        {
          c = Uniform(-1.0, 1.0);
        }
      }
    } while (std::abs(SignedVolume(v)) < 1e-3);
    bcc::TetrahedronProjection p;
    CHECK(bcc::ProjectTetrahedron(v, p));
    CheckProjection(v, p, 40, random);
  }
  random.Print("random tetrahedra");
  CHECK(Passed(random));
  CHECK(random.Class1 > 0 && random.Class2 > 0);

  // Thin but valid tetrahedra: a vertex close to the plane of the others.
  for (int n = 0; n < 1000; ++n)
  {
    double v[4][3];
    for (auto& x : v)
    {
      for (double& c : x)
      {
        c = Uniform(-1.0, 1.0);
      }
    }
    const double eps = std::pow(10.0, -Uniform(2.0, 6.0));
    for (int c = 0; c < 3; ++c)
    {
      v[3][c] = (v[0][c] + v[1][c] + v[2][c]) / 3.0 + eps * Uniform(-1.0, 1.0);
    }
    if (std::abs(SignedVolume(v)) < 1e-12)
    {
      continue;
    }
    bcc::TetrahedronProjection p;
    if (!bcc::ProjectTetrahedron(v, p))
    {
      continue; // vanishing projected area (seen edge-on)
    }
    CheckProjection(v, p, 20, slivers);
  }
  slivers.Print("thin tetrahedra");
  CHECK(Passed(slivers, 1e-9));

  for (int type = 0; type < 12; ++type)
  {
    double x[4][3];
    LatticeTetrahedron(bcc::Tetrahedron::FromType(type, { 0, 0, 0 }), x);
    for (int r = 0; r < 200; ++r)
    {
      double R[3][3], v[4][3];
      RandomRotation(R);
      for (int n = 0; n < 4; ++n)
      {
        Apply(R, x[n], v[n]);
      }
      bcc::TetrahedronProjection p;
      CHECK(bcc::ProjectTetrahedron(v, p));
      CheckProjection(v, p, 40, lattice);
    }
  }
  lattice.Print("rotated BCC tetrahedra");
  CHECK(Passed(lattice));

  // A flat tetrahedron (zero volume) seen edge-on has no projected area.
  {
    const double v[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 0, 1 }, { 1, 0, 1 } };
    bcc::TetrahedronProjection p;
    CHECK(!bcc::ProjectTetrahedron(v, p));
    CHECK(p.Class == 0);
  }
}

// ---------------------------------------------------------------------------
// 2. Degenerate views through ViewTable::Build
// ---------------------------------------------------------------------------
struct NamedView
{
  const char* Name;
  Vec3 Direction; // towards the viewer
  bool Exact;     // exactly degenerate (rolls 0, pi/4, pi/2 too)
};

std::vector<NamedView> DegenerateViews()
{
  std::vector<NamedView> views = {
    { "+x", { 1, 0, 0 }, true },
    { "-x", { -1, 0, 0 }, true },
    { "+y", { 0, 1, 0 }, true },
    { "-y", { 0, -1, 0 }, true },
    { "+z", { 0, 0, 1 }, true },
    { "-z", { 0, 0, -1 }, true },
    { "(1,1,1)", { 1, 1, 1 }, true },
    { "(-1,1,-1)", { -1, 1, -1 }, true },
    { "(1,1,0)", { 1, 1, 0 }, true },
    { "(0,1,-1)", { 0, 1, -1 }, true },
    { "(1,0,1)", { 1, 0, 1 }, true },
    // Edges of the BCC tetrahedra (doubled coordinates = world for T = 2): the
    // nearest-neighbour edge (1, 1, 1) is above; edges (1, 1, 2) type do not
    // exist; the secondary and primary edges are axis-aligned. On the Cartesian
    // layout the face diagonals (1, 1, 0) and the edges are above.
    { "(2,1,1)", { 2, 1, 1 }, true },
    { "(1,2,0)", { 1, 2, 0 }, true },
  };
  // Grazing angles, densest around the class-2 threshold (crossing parameter 1e-9).
  const double grazing[] = { 1e-3, 1e-6, 1e-8, 4e-9, 2e-9, 1e-9, 5e-10, 2e-10, 1e-10, 1e-13 };
  static const char* names[] = { "z+1e-3x", "z+1e-6x", "z+1e-8x", "z+4e-9x", "z+2e-9x", "z+1e-9x",
    "z+5e-10x", "z+2e-10x", "z+1e-10x", "z+1e-13x" };
  static const char* names2[] = { "d+1e-3", "d+1e-6", "d+1e-8", "d+4e-9", "d+2e-9", "d+1e-9",
    "d+5e-10", "d+2e-10", "d+1e-10", "d+1e-13" };
  static const char* names3[] = { "xy+1e-3z", "xy+1e-6z", "xy+1e-8z", "xy+4e-9z", "xy+2e-9z",
    "xy+1e-9z", "xy+5e-10z", "xy+2e-10z", "xy+1e-10z", "xy+1e-13z" };
  for (int n = 0; n < 10; ++n)
  {
    const double e = grazing[n];
    views.push_back({ names[n], { e, 0.3 * e, 1 }, false });
    views.push_back({ names2[n], { 1 + e, 1 - 0.5 * e, 1 }, false });
    views.push_back({ names3[n], { 1, 1, e }, false });
  }
  return views;
}

void CheckViewTable(const bcc::ComplexLayout& layout, const double spacing[3],
  const double R[3][3], ExactnessStats& s, long& tableErrors)
{
  bcc::ViewTable table;
  table.Build(layout, spacing, R);
  for (int n = 0; n < layout.NumberOfVertices; ++n)
  {
    double x[3], y[3];
    layout.Position(n, spacing, x);
    Apply(R, x, y);
    for (int r = 0; r < 3; ++r)
    {
      tableErrors += std::abs(table.Vertex[n][r] - y[r]) > 1e-14 ? 1 : 0;
    }
  }
  const int states = layout.IsBCC ? 1 : 2;
  for (int t = 0; t < layout.NumberOfTetrahedra; ++t)
  {
    double v[4][3];
    double longest = 0.0;
    for (int n = 0; n < 4; ++n)
    {
      std::copy_n(table.Vertex[layout.Tetrahedra[t][n]], 3, v[n]);
    }
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        longest = std::max(longest, Norm(Sub(v[a], v[b])));
      }
    }
    const bcc::TetrahedronProjection& p = table.Projection[t];
    bool ok = (p.Class == 1 || p.Class == 2) && std::isfinite(p.Thickness) && p.Thickness > 0.0 &&
      p.Thickness <= longest * (1.0 + 1e-12);
    for (int n = 0; n < 4; ++n)
    {
      ok = ok && std::isfinite(p.Front[n]) && std::isfinite(p.Back[n]);
    }
    tableErrors += ok ? 0 : 1;
    // The table's entry point of the thick chord.
    for (int r = 0; r < 3; ++r)
    {
      double e = 0.0;
      for (int n = 0; n < 4; ++n)
      {
        e += p.Front[n] * v[n][r];
      }
      tableErrors += std::abs(e - table.Thick[t][r]) > 1e-12 * longest ? 1 : 0;
    }
    // Sort point: circumcentre (BCC) or centroid (CC), in view space.
    double w[4][3], c[3] = { 0, 0, 0 };
    for (int n = 0; n < 4; ++n)
    {
      layout.Position(layout.Tetrahedra[t][n], spacing, w[n]);
    }
    if (layout.IsBCC)
    {
      CHECK(bcc::Circumcentre(w, c));
      double r0 = Norm(Sub(w[0], c)), spread = 0.0;
      for (int n = 1; n < 4; ++n)
      {
        spread = std::max(spread, std::abs(Norm(Sub(w[n], c)) - r0));
      }
      tableErrors += spread > 1e-12 ? 1 : 0;
    }
    else
    {
      for (int n = 0; n < 4; ++n)
      {
        for (int k = 0; k < 3; ++k)
        {
          c[k] += 0.25 * w[n][k];
        }
      }
    }
    double cv[3];
    Apply(R, c, cv);
    for (int r = 0; r < 3; ++r)
    {
      tableErrors += std::abs(cv[r] - table.SortPoint[t][r]) > 1e-12 ? 1 : 0;
    }
    tableErrors += table.SortDepth[t] == table.SortPoint[t][2] ? 0 : 1;
    if (ok)
    {
      CheckProjection(v, p, 30, s);
    }
  }
  for (int state = 0; state < states; ++state)
  {
    const int first = layout.FirstTetrahedron(state), count = layout.TetrahedraPerComplex();
    std::vector<int> order(table.Order[state], table.Order[state] + count);
    std::vector<int> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (int k = 0; k < count; ++k)
    {
      tableErrors += sorted[k] == first + k ? 0 : 1;
      if (k > 0)
      {
        tableErrors += table.SortDepth[order[k - 1]] <= table.SortDepth[order[k]] ? 0 : 1;
      }
    }
  }
  const int axes[3] = { table.Slow, table.Medium, table.Fast };
  tableErrors += (axes[0] + axes[1] + axes[2] == 3 && axes[0] != axes[1] && axes[1] != axes[2] &&
                   axes[0] != axes[2])
    ? 0
    : 1;
  tableErrors += std::abs(R[2][table.Slow]) >= std::abs(R[2][table.Medium]) &&
      std::abs(R[2][table.Medium]) >= std::abs(R[2][table.Fast])
    ? 0
    : 1;
  for (int a = 0; a < 3; ++a)
  {
    tableErrors += table.Direction[a] == (R[2][a] >= 0.0 ? 1 : -1) ? 0 : 1;
  }
}

void TestDegenerateViews()
{
  std::printf("2. Degenerate views through ViewTable::Build\n");
  const auto views = DegenerateViews();
  const double bccSpacing[3] = { 2, 2, 1 }, ccSpacing[3] = { 1, 1, 1 };
  const bcc::ComplexLayout layouts[2] = { bcc::ComplexLayout::BCC(), bcc::ComplexLayout::Cartesian() };
  for (int l = 0; l < 2; ++l)
  {
    ExactnessStats all;
    long tableErrors = 0;
    int failedViews = 0;
    const char* worstView = "";
    double worstError = -1.0, exactViewsError = 0.0;
    for (const auto& view : views)
    {
      ExactnessStats s;
      const double rolls[] = { 0.0, Pi / 4, Pi / 2, Uniform(0.0, 2 * Pi) };
      for (double roll : rolls)
      {
        double R[3][3];
        ViewFromDirection(view.Direction, roll, R);
        CheckViewTable(layouts[l], l == 0 ? bccSpacing : ccSpacing, R, s, tableErrors);
      }
      const double err = std::max({ s.MaxError(), s.MaxAreaError, s.MaxThickOffset });
      if (err > worstError)
      {
        worstError = err;
        worstView = view.Name;
      }
      if (view.Exact)
      {
        exactViewsError = std::max(exactViewsError, err);
      }
      if (!Passed(s))
      {
        ++failedViews;
        std::printf("  view %s failed:\n", view.Name);
        s.Print(view.Name);
      }
      all.Tetrahedra += s.Tetrahedra;
      all.Class1 += s.Class1;
      all.Class2 += s.Class2;
      all.BadClass += s.BadClass;
      all.InsidePoints += s.InsidePoints;
      all.Misses += s.Misses;
      all.Overlaps += s.Overlaps;
      all.OutsidePoints += s.OutsidePoints;
      all.OutsideHits += s.OutsideHits;
      all.BadWeights += s.BadWeights;
      all.BadThickness += s.BadThickness;
      all.MaxDepthError = std::max(all.MaxDepthError, s.MaxDepthError);
      all.MaxChordError = std::max(all.MaxChordError, s.MaxChordError);
      all.MaxFieldError = std::max(all.MaxFieldError, s.MaxFieldError);
      all.MaxAreaError = std::max(all.MaxAreaError, s.MaxAreaError);
      all.MaxThickOffset = std::max(all.MaxThickOffset, s.MaxThickOffset);
      all.MaxWeightSumError = std::max(all.MaxWeightSumError, s.MaxWeightSumError);
    }
    std::printf("  %s layout: %zu views x 4 rolls, %d views failed, %ld table errors\n",
      l == 0 ? "BCC" : "Cartesian", views.size(), failedViews, tableErrors);
    all.Print(l == 0 ? "BCC (all views)" : "Cartesian (all views)");
    std::printf("    worst view %s: max rel. error (values, fan area, thick-point offset) %.3g; "
                "exactly degenerate views: %.3g\n",
      worstView, worstError, exactViewsError);
    CHECK(exactViewsError < 1e-12);
    CHECK(failedViews == 0);
    CHECK(tableErrors == 0);
    CHECK(Passed(all));
  }
}

// ---------------------------------------------------------------------------
// 3. ComplexLayout
// ---------------------------------------------------------------------------
using Key = std::array<bcc::Index, 12>;
Key TetKey(std::array<bcc::Lattice3, 4> v)
{
  std::sort(v.begin(), v.end());
  Key k;
  for (int n = 0; n < 4; ++n)
  {
    for (int a = 0; a < 3; ++a)
    {
      k[3 * n + a] = v[n][a];
    }
  }
  return k;
}

void TestLayouts()
{
  std::printf("3. ComplexLayout\n");
  const auto bccLayout = bcc::ComplexLayout::BCC();
  CHECK(bccLayout.IsBCC);
  CHECK(bccLayout.NumberOfVertices == 11);
  CHECK(bccLayout.NumberOfTetrahedra == 12);
  CHECK(bccLayout.TetrahedraPerComplex() == 12);
  CHECK(bccLayout.FirstTetrahedron(0) == 0);
  const double spacing[3] = { 2, 2, 1 }; // T = 2
  bcc::Geometry geometry;
  geometry.Spacing[0] = 2;
  geometry.Spacing[1] = 2;
  geometry.Spacing[2] = 1;
  CHECK(geometry.IsTrueBCC());
  // Vertices: distinct lattice sites, Index consistent with Lattice, Position
  // consistent with the geometry.
  int vertexErrors = 0;
  for (int n = 0; n < bccLayout.NumberOfVertices; ++n)
  {
    const auto& L = bccLayout.Lattice[n];
    const auto& I = bccLayout.Index[n];
    const bcc::Lattice3 l = { L[0], L[1], L[2] };
    vertexErrors += bcc::IsLatticeSite(l) ? 0 : 1;
    const auto fromIndex = bcc::IndexToLattice(I[0], I[1], I[2]);
    vertexErrors += fromIndex == l ? 0 : 1;
    double x[3], y[3];
    bccLayout.Position(n, spacing, x);
    geometry.LatticeToPosition(l, y);
    for (int a = 0; a < 3; ++a)
    {
      vertexErrors += x[a] == y[a] ? 0 : 1;
    }
    for (int m = 0; m < n; ++m)
    {
      vertexErrors += bccLayout.Lattice[m] == L ? 1 : 0;
    }
  }
  CHECK(vertexErrors == 0);
  // The 12 tetrahedra: bcc::Tetrahedron::FromType, volume T^3 / 12.
  int typeErrors = 0;
  double maxVolumeError = 0.0;
  std::set<Key> complexTets;
  for (int type = 0; type < 12; ++type)
  {
    const auto t = bcc::Tetrahedron::FromType(type, { 0, 0, 0 });
    CHECK(t.Type() == type);
    std::array<bcc::Lattice3, 4> mine, theirs;
    double x[4][3];
    for (int n = 0; n < 4; ++n)
    {
      const int id = bccLayout.Tetrahedra[type][n];
      if (id < 0 || id >= bccLayout.NumberOfVertices)
      {
        ++typeErrors;
        continue;
      }
      const auto& L = bccLayout.Lattice[id];
      mine[n] = { L[0], L[1], L[2] };
      theirs[n] = t.Vertex(n);
      typeErrors += mine[n] == theirs[n] ? 0 : 1; // same vertex order too
      bccLayout.Position(id, spacing, x[n]);
    }
    typeErrors += TetKey(mine) == TetKey(theirs) ? 0 : 1;
    complexTets.insert(TetKey(mine));
    maxVolumeError = std::max(maxVolumeError, std::abs(std::abs(SignedVolume(x)) - 8.0 / 12.0));
  }
  CHECK(typeErrors == 0);
  CHECK(complexTets.size() == 12);
  CHECK(maxVolumeError < 1e-14);
  std::printf("  BCC complex: 11 vertices, 12 tetrahedra, max |volume - T^3/12| = %.3g\n",
    maxVolumeError);

  // The union of the complexes of the primary samples is the Delaunay mesh of a box.
  const int starts[3] = { 0, 1, -3 };
  for (int k0 : starts)
  {
    bcc::Extent e;
    e.Lo[0] = 0;
    e.Lo[1] = 0;
    e.Lo[2] = k0;
    e.Hi[0] = 5;
    e.Hi[1] = 4;
    e.Hi[2] = k0 + 6;
    std::map<Key, int> fromComplexes;
    int indexErrors = 0, anchors = 0;
    for (bcc::Index k = e.Lo[2] - 2; k <= e.Hi[2] + 2; ++k)
    {
      if (bcc::Parity(k) != 0)
      {
        continue; // anchors are primary samples (even absolute k)
      }
      for (bcc::Index j = e.Lo[1] - 2; j <= e.Hi[1] + 2; ++j)
      {
        for (bcc::Index i = e.Lo[0] - 2; i <= e.Hi[0] + 2; ++i)
        {
          const auto P = bcc::IndexToLattice(i, j, k);
          bool used = false;
          for (int t = 0; t < 12; ++t)
          {
            std::array<bcc::Lattice3, 4> v;
            bool inside = true;
            for (int n = 0; n < 4; ++n)
            {
              const int id = bccLayout.Tetrahedra[t][n];
              const auto& L = bccLayout.Lattice[id];
              const auto& I = bccLayout.Index[id];
              v[n] = { P[0] + L[0], P[1] + L[1], P[2] + L[2] };
              // The same vertex through the index offsets.
              indexErrors += bcc::IndexToLattice(i + I[0], j + I[1], k + I[2]) == v[n] ? 0 : 1;
              inside = inside && e.Contains(v[n]) &&
                e.ContainsIndex(i + I[0], j + I[1], k + I[2]);
            }
            if (inside)
            {
              ++fromComplexes[TetKey(v)];
              used = true;
            }
          }
          anchors += used ? 1 : 0;
        }
      }
    }
    const bcc::TetrahedronEnumeration enumeration(e);
    std::set<Key> enumerated;
    for (bcc::Index id = 0; id < enumeration.NumberOfTetrahedra(); ++id)
    {
      const auto t = enumeration.GetTetrahedron(id);
      enumerated.insert(TetKey({ t.Vertex(0), t.Vertex(1), t.Vertex(2), t.Vertex(3) }));
    }
    int multiple = 0, missing = 0;
    for (const auto& kv : fromComplexes)
    {
      multiple += kv.second != 1 ? 1 : 0;
      missing += enumerated.count(kv.first) ? 0 : 1;
    }
    for (const auto& k : enumerated)
    {
      missing += fromComplexes.count(k) ? 0 : 1;
    }
    std::printf("  extent 6x5x7 from k = %d: %d anchors, %zu tetrahedra from complexes, %lld "
                "enumerated, %d multiple, %d unmatched, %d index errors\n",
      k0, anchors, fromComplexes.size(), static_cast<long long>(enumeration.NumberOfTetrahedra()),
      multiple, missing, indexErrors);
    CHECK(enumeration.NumberOfTetrahedra() > 0);
    CHECK(static_cast<bcc::Index>(fromComplexes.size()) == enumeration.NumberOfTetrahedra());
    CHECK(multiple == 0);
    CHECK(missing == 0);
    CHECK(indexErrors == 0);
  }

  // Cartesian: 5 tetrahedra per state, volumes 1/3 + 4 x 1/6, matching faces.
  const auto cc = bcc::ComplexLayout::Cartesian();
  CHECK(!cc.IsBCC);
  CHECK(cc.NumberOfVertices == 8);
  CHECK(cc.NumberOfTetrahedra == 10);
  CHECK(cc.TetrahedraPerComplex() == 5);
  CHECK(cc.FirstTetrahedron(0) == 0 && cc.FirstTetrahedron(1) == 5);
  const double unit[3] = { 1, 1, 1 };
  for (int state = 0; state < 2; ++state)
  {
    double total = 0.0, volumes[5];
    double x[5][4][3];
    for (int t = 0; t < 5; ++t)
    {
      for (int n = 0; n < 4; ++n)
      {
        cc.Position(cc.Tetrahedra[5 * state + t][n], unit, x[t][n]);
      }
      volumes[t] = std::abs(SignedVolume(x[t]));
      total += volumes[t];
    }
    CHECK(std::abs(total - 1.0) < 1e-15);
    CHECK(std::abs(volumes[0] - 1.0 / 3.0) < 1e-15);
    for (int t = 1; t < 5; ++t)
    {
      CHECK(std::abs(volumes[t] - 1.0 / 6.0) < 1e-15);
    }
    // Random points of the cube lie in exactly one tetrahedron (no overlap, no gap).
    int bad = 0;
    for (int n = 0; n < 20000; ++n)
    {
      const double q[3] = { Uniform(0, 1), Uniform(0, 1), Uniform(0, 1) };
      int inside = 0;
      for (int t = 0; t < 5; ++t)
      {
        double y[4][3];
        std::copy(&x[t][0][0], &x[t][0][0] + 12, &y[0][0]);
        double mn = Inf;
        const double V = SignedVolume(y);
        for (int m = 0; m < 4; ++m)
        {
          double z[4][3];
          std::copy(&y[0][0], &y[0][0] + 12, &z[0][0]);
          std::copy_n(q, 3, z[m]);
          mn = std::min(mn, SignedVolume(z) / V);
        }
        inside += mn > 0.0 ? 1 : 0;
      }
      bad += inside == 1 ? 0 : 1;
    }
    std::printf("  Cartesian state %d: volumes %.4f + 4 x %.4f = %.15g, %d of 20000 points not in "
                "exactly one tetrahedron\n",
      state, volumes[0], volumes[1], total, bad);
    CHECK(bad == 0);
  }
  // Shared faces of neighbouring cubes: the triangles coincide for alternating
  // states (and differ for equal states, which is why the states alternate).
  auto faceTriangles = [&](int state, const int origin[3], int axis, int plane) {
    std::set<std::array<int, 9>> tris;
    for (int t = 0; t < 5; ++t)
    {
      const auto& tet = cc.Tetrahedra[5 * state + t];
      for (int skip = 0; skip < 4; ++skip)
      {
        std::vector<std::array<int, 3>> f;
        for (int n = 0; n < 4; ++n)
        {
          if (n == skip)
          {
            continue;
          }
          const auto& L = cc.Lattice[tet[n]];
          f.push_back({ origin[0] + L[0], origin[1] + L[1], origin[2] + L[2] });
        }
        if (f[0][axis] == plane && f[1][axis] == plane && f[2][axis] == plane)
        {
          std::sort(f.begin(), f.end());
          tris.insert({ f[0][0], f[0][1], f[0][2], f[1][0], f[1][1], f[1][2], f[2][0], f[2][1],
            f[2][2] });
        }
      }
    }
    return tris;
  };
  int matched = 0, sameStateMatched = 0;
  for (int i = 0; i < 2; ++i)
  {
    for (int j = 0; j < 2; ++j)
    {
      for (int k = 0; k < 2; ++k)
      {
        const int a[3] = { i, j, k };
        const int state = (i + j + k) & 1;
        for (int axis = 0; axis < 3; ++axis)
        {
          int b[3] = { i, j, k };
          ++b[axis];
          const auto fa = faceTriangles(state, a, axis, a[axis] + 1);
          const auto fb = faceTriangles(1 - state, b, axis, a[axis] + 1);
          const auto fs = faceTriangles(state, b, axis, a[axis] + 1);
          CHECK(fa.size() == 2);
          CHECK(fa == fb);
          matched += fa == fb ? 1 : 0;
          sameStateMatched += fa == fs ? 1 : 0;
        }
      }
    }
  }
  std::printf("  Cartesian shared faces: %d of 24 match for alternating states, %d of 24 for equal "
              "states\n",
    matched, sameStateMatched);
  CHECK(sameStateMatched == 0);
}

// ---------------------------------------------------------------------------
// 4. VisibleComplexes
// ---------------------------------------------------------------------------
std::uint32_t Hash(std::uint64_t x)
{
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ULL;
  x ^= x >> 33;
  return static_cast<std::uint32_t>(x);
}

/** Back-to-front check of face-adjacent visible complexes for an eye in complex
 * grid coordinates; returns the violations, counts the constrained pairs. */
long CheckComplexOrder(const std::vector<bcc::VisibleComplexes::Complex>& items,
  const std::vector<int>& rank, const std::int64_t count[3], const double eye[3], long& pairs)
{
  std::vector<int> at(static_cast<std::size_t>(count[0] * count[1] * count[2]), -1);
  auto cell = [&](std::int64_t i, std::int64_t j, std::int64_t k) {
    return static_cast<std::size_t>(i + count[0] * (j + count[1] * k));
  };
  for (std::size_t n = 0; n < items.size(); ++n)
  {
    at[cell(items[n].Anchor[0], items[n].Anchor[1], items[n].Anchor[2])] = static_cast<int>(n);
  }
  long violations = 0;
  for (std::size_t n = 0; n < items.size(); ++n)
  {
    for (int a = 0; a < 3; ++a)
    {
      std::int64_t b[3] = { items[n].Anchor[0], items[n].Anchor[1], items[n].Anchor[2] };
      ++b[a];
      if (b[a] >= count[a])
      {
        continue;
      }
      const int m = at[cell(b[0], b[1], b[2])];
      if (m < 0)
      {
        continue;
      }
      const double plane = items[n].Anchor[a] + 1.0;
      if (eye[a] == plane)
      {
        continue;
      }
      ++pairs;
      // The eye above the plane: the lower cube (n) is farther and comes first.
      const bool lowerFirst = eye[a] > plane;
      if ((rank[n] < rank[m]) != lowerFirst)
      {
        ++violations;
      }
    }
  }
  return violations;
}

void TestVisibleComplexes()
{
  std::printf("4. VisibleComplexes\n");
  const std::int64_t count[3] = { 7, 6, 5 };
  bcc::VisibleComplexes structure;
  auto classify = [](std::int64_t i, std::int64_t j, std::int64_t k, int& state) -> std::uint32_t {
    state = static_cast<int>((i + j + k) & 1);
    const std::uint32_t h = Hash(static_cast<std::uint64_t>(i + 100 * j + 10000 * k));
    return (h % 3 == 0) ? 0u : (h >> 4) & 0xFFFu;
  };
  structure.Build(count, classify);
  // Brute force.
  long complexes = 0, tetrahedra = 0;
  for (std::int64_t k = 0; k < count[2]; ++k)
  {
    for (std::int64_t j = 0; j < count[1]; ++j)
    {
      for (std::int64_t i = 0; i < count[0]; ++i)
      {
        int state;
        const std::uint32_t m = classify(i, j, k, state);
        if (m)
        {
          ++complexes;
          for (int b = 0; b < 32; ++b)
          {
            tetrahedra += (m >> b) & 1u;
          }
        }
      }
    }
  }
  const auto& items = structure.Complexes();
  CHECK(static_cast<long>(items.size()) == complexes);
  CHECK(structure.NumberOfVisibleTetrahedra() == tetrahedra);
  int itemErrors = 0;
  for (const auto& c : items)
  {
    int state;
    const std::uint32_t m = classify(c.Anchor[0], c.Anchor[1], c.Anchor[2], state);
    itemErrors += (m == c.Mask && state == c.State) ? 0 : 1;
  }
  CHECK(itemErrors == 0);
  std::printf("  7x6x5 grid: %zu visible complexes (brute force %ld), %lld visible tetrahedra "
              "(brute force %ld)\n",
    items.size(), complexes, static_cast<long long>(structure.NumberOfVisibleTetrahedra()),
    tetrahedra);

  const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 }, { 1, 2, 0 }, { 2, 0, 1 },
    { 2, 1, 0 } };
  const std::size_t memory0 = structure.MemorySize();
  CHECK(memory0 > 0);
  long orthoPairs = 0, orthoViolations = 0, perspPairs = 0, perspViolations = 0;
  int coverageErrors = 0, memoryErrors = 0, virtualErrors = 0;
  std::size_t memory = memory0;
  for (const auto& perm : perms)
  {
    const std::size_t before = structure.MemorySize();
    // Virtual complexes: slices + scanlines + 8, counted independently.
    std::set<int> slices;
    std::set<std::pair<int, int>> scanlines;
    for (const auto& c : items)
    {
      slices.insert(c.Anchor[perm[0]]);
      scanlines.insert({ c.Anchor[perm[0]], c.Anchor[perm[1]] });
    }
    virtualErrors += structure.NumberOfVirtualComplexes(perm[0], perm[1], perm[2]) ==
        static_cast<std::int64_t>(slices.size() + scanlines.size() + 8)
      ? 0
      : 1;
    memoryErrors += structure.MemorySize() > before ? 0 : 1;
    memory = structure.MemorySize();
    auto traverse = [&](const double eye[3], std::vector<int>& rank) {
      rank.assign(items.size(), -1);
      int next = 0;
      structure.Traverse(perm[0], perm[1], perm[2], eye, [&](std::int32_t ci) {
        if (ci < 0 || ci >= static_cast<std::int32_t>(items.size()) || rank[ci] >= 0)
        {
          ++coverageErrors;
          return;
        }
        rank[ci] = next++;
      });
      if (next != static_cast<int>(items.size()))
      {
        ++coverageErrors;
      }
    };
    std::vector<int> rank;
    for (int n = 0; n < 40; ++n)
    {
      const Vec3 d = RandomUnit(); // towards the viewer
      double R[3][3];
      ViewFromDirection(d, 0.0, R);
      bcc::ViewTable table;
      table.Build(bcc::ComplexLayout::Cartesian(), std::array<double, 3>{ 1, 1, 1 }.data(), R);
      double eye[3];
      for (int a = 0; a < 3; ++a)
      {
        eye[a] = table.Direction[a] > 0 ? Inf : -Inf;
      }
      traverse(eye, rank);
      orthoViolations += CheckComplexOrder(items, rank, count, eye, orthoPairs);
    }
    for (int n = 0; n < 60; ++n)
    {
      double eye[3];
      for (int a = 0; a < 3; ++a)
      {
        const double c = static_cast<double>(count[a]);
        switch (n % 4)
        {
          case 0: // anywhere around the grid
            eye[a] = Uniform(-3.0, c + 3.0);
            break;
          case 1: // inside
            eye[a] = Uniform(0.0, c);
            break;
          case 2: // on cell boundaries and centres
            eye[a] = 0.5 * UniformInt(-2, 2 * static_cast<int>(c) + 2);
            break;
          default: // far outside
            eye[a] = Uniform(-100.0, 100.0);
            break;
        }
      }
      traverse(eye, rank);
      perspViolations += CheckComplexOrder(items, rank, count, eye, perspPairs);
    }
  }
  std::printf("  6 permutations: orthographic %ld face-adjacent pairs, %ld violations; perspective "
              "%ld pairs, %ld violations; %d coverage errors\n",
    orthoPairs, orthoViolations, perspPairs, perspViolations, coverageErrors);
  std::printf("  memory: %zu bytes after Build, %zu after all 6 arrangements\n", memory0, memory);
  CHECK(coverageErrors == 0);
  CHECK(orthoViolations == 0 && orthoPairs > 0);
  CHECK(perspViolations == 0 && perspPairs > 0);
  CHECK(memoryErrors == 0);
  CHECK(virtualErrors == 0);
  CHECK(memory > memory0);

  // A new Build replaces the complexes and drops the arrangements.
  const std::int64_t small[3] = { 3, 2, 2 };
  structure.Build(small, [](std::int64_t i, std::int64_t, std::int64_t, int& state) -> std::uint32_t {
    state = 0;
    return i == 1 ? 0u : 1u;
  });
  CHECK(structure.Complexes().size() == 8);
  CHECK(structure.NumberOfVisibleTetrahedra() == 8);
  CHECK(structure.MemorySize() < memory);
  int visits = 0;
  const double eye[3] = { Inf, -Inf, 0.5 };
  structure.Traverse(0, 1, 2, eye, [&](std::int32_t) { ++visits; });
  CHECK(visits == 8);
  CHECK(structure.NumberOfVirtualComplexes(0, 1, 2) == 2 + 4 + 8);
  // Empty and negative counts.
  const std::int64_t none[3] = { 0, -4, 3 };
  structure.Build(none, [](std::int64_t, std::int64_t, std::int64_t, int&) -> std::uint32_t { return 1u; });
  CHECK(structure.Complexes().empty());
  visits = 0;
  structure.Traverse(2, 1, 0, eye, [&](std::int32_t) { ++visits; });
  CHECK(visits == 0);
  CHECK(structure.NumberOfVirtualComplexes(2, 1, 0) == 8);
  CHECK(bcc::VisibleComplexes::PopCount(0xFFFu) == 12 && bcc::VisibleComplexes::PopCount(0u) == 0);
}

// ---------------------------------------------------------------------------
// 5. Visibility orders
// ---------------------------------------------------------------------------
struct Mesh
{
  std::vector<std::array<Vec3, 4>> Tets;
  struct Pair
  {
    int A, B;         // tetrahedra
    Vec3 P, N;        // a point of the shared face, its normal
    double SideA;     // sign of N . (opposite vertex of A - P)
  };
  std::vector<Pair> Pairs;

  void Finish()
  {
    std::map<std::array<double, 9>, std::vector<std::pair<int, int>>> faces; // (tet, skipped vertex)
    for (std::size_t t = 0; t < Tets.size(); ++t)
    {
      for (int skip = 0; skip < 4; ++skip)
      {
        std::vector<Vec3> f;
        for (int n = 0; n < 4; ++n)
        {
          if (n != skip)
          {
            f.push_back(Tets[t][n]);
          }
        }
        std::sort(f.begin(), f.end());
        std::array<double, 9> k;
        for (int n = 0; n < 3; ++n)
        {
          for (int a = 0; a < 3; ++a)
          {
            k[3 * n + a] = f[n][a];
          }
        }
        faces[k].push_back({ static_cast<int>(t), skip });
      }
    }
    for (const auto& kv : faces)
    {
      CHECK(kv.second.size() <= 2);
      if (kv.second.size() != 2)
      {
        continue;
      }
      const auto& k = kv.first;
      const Vec3 a = { k[0], k[1], k[2] }, b = { k[3], k[4], k[5] }, c = { k[6], k[7], k[8] };
      Pair p;
      p.A = kv.second[0].first;
      p.B = kv.second[1].first;
      p.P = a;
      p.N = Normalize(Cross(Sub(b.data(), a.data()), Sub(c.data(), a.data())));
      const Vec3& oa = Tets[p.A][kv.second[0].second];
      const Vec3& ob = Tets[p.B][kv.second[1].second];
      p.SideA = Dot(p.N, Sub(oa.data(), a.data())) > 0 ? 1.0 : -1.0;
      CHECK(p.SideA * Dot(p.N, Sub(ob.data(), a.data())) < 0); // opposite sides
      Pairs.push_back(p);
    }
  }

  /** Violations of `rank` (back to front) for an orthographic view towards the
   * viewer w (eye == nullptr) or a perspective eye; counts constrained pairs. */
  long Violations(const std::vector<int>& rank, const Vec3& w, const Vec3* eye, long& constrained,
    int group = 0, long* intra = nullptr) const
  {
    long bad = 0;
    for (const auto& p : Pairs)
    {
      // s > 0: the viewer is on the N side of the face plane.
      const double s = eye ? Dot(p.N, Sub(eye->data(), p.P.data())) : Dot(p.N, w);
      if (std::abs(s) < 1e-9)
      {
        continue;
      }
      ++constrained;
      const bool aBehind = p.SideA * s < 0; // A on the side away from the viewer
      if ((rank[p.A] < rank[p.B]) != aBehind)
      {
        ++bad;
        if (intra && group > 0 && p.A / group == p.B / group)
        {
          ++*intra; // both in the same complex (tetrahedra stored by complex)
        }
      }
    }
    return bad;
  }
};

std::array<Vec3, 4> WorldTet(const std::array<bcc::Lattice3, 4>& L)
{
  std::array<Vec3, 4> x;
  for (int n = 0; n < 4; ++n)
  {
    for (int a = 0; a < 3; ++a)
    {
      x[n][a] = static_cast<double>(L[n][a]); // T = 2: world = doubled coordinates
    }
  }
  return x;
}

std::vector<int> RankBy(const std::vector<double>& key)
{
  std::vector<int> order(key.size()), rank(key.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  for (std::size_t n = 0; n < order.size(); ++n)
  {
    rank[order[n]] = static_cast<int>(n);
  }
  return rank;
}

/** The thesis's complex order: VisibleComplexes::Traverse over the complex grid,
 * ViewTable::Order inside each complex. Returns the rank of each mesh tetrahedron. */
std::vector<int> ComplexOrder(const bcc::ComplexLayout& layout, const double spacing[3],
  const std::int64_t count[3], const double R[3][3], const std::map<Key, int>& index)
{
  bcc::ViewTable table;
  table.Build(layout, spacing, R);
  bcc::VisibleComplexes structure;
  const bool isBCC = layout.IsBCC;
  structure.Build(count, [&](std::int64_t i, std::int64_t j, std::int64_t k, int& state) -> std::uint32_t {
    state = isBCC ? 0 : static_cast<int>((i + j + k) & 1);
    return isBCC ? 0xFFFu : 0x1Fu;
  });
  double eye[3];
  for (int a = 0; a < 3; ++a)
  {
    eye[a] = table.Direction[a] > 0 ? Inf : -Inf;
  }
  std::vector<int> rank(index.size(), -1);
  int next = 0;
  const auto& items = structure.Complexes();
  structure.Traverse(table.Slow, table.Medium, table.Fast, eye, [&](std::int32_t ci) {
    const auto& c = items[ci];
    const bcc::Lattice3 P = isBCC ? bcc::Lattice3{ 2 * c.Anchor[0], 2 * c.Anchor[1], 2 * c.Anchor[2] }
                                  : bcc::Lattice3{ c.Anchor[0], c.Anchor[1], c.Anchor[2] };
    for (int k = 0; k < layout.TetrahedraPerComplex(); ++k)
    {
      const int t = table.Order[c.State][k];
      std::array<bcc::Lattice3, 4> v;
      for (int n = 0; n < 4; ++n)
      {
        const auto& L = layout.Lattice[layout.Tetrahedra[t][n]];
        v[n] = { P[0] + L[0], P[1] + L[1], P[2] + L[2] };
      }
      const auto it = index.find(TetKey(v));
      if (it != index.end() && rank[it->second] < 0)
      {
        rank[it->second] = next++;
      }
    }
  });
  CHECK(next == static_cast<int>(index.size()));
  return rank;
}

void TestVisibilityOrder()
{
  std::printf("5. Visibility order\n");
  // (a) The power order on the Delaunay tetrahedra of a true-BCC box.
  bcc::Extent e;
  e.Hi[0] = 3;
  e.Hi[1] = 3;
  e.Hi[2] = 6;
  const bcc::TetrahedronEnumeration enumeration(e);
  Mesh mesh;
  std::vector<Vec3> centres;
  for (bcc::Index id = 0; id < enumeration.NumberOfTetrahedra(); ++id)
  {
    const auto t = enumeration.GetTetrahedron(id);
    mesh.Tets.push_back(WorldTet({ t.Vertex(0), t.Vertex(1), t.Vertex(2), t.Vertex(3) }));
    double x[4][3], c[3];
    for (int n = 0; n < 4; ++n)
    {
      std::copy_n(mesh.Tets.back()[n].data(), 3, x[n]);
    }
    CHECK(bcc::Circumcentre(x, c));
    centres.push_back({ c[0], c[1], c[2] });
  }
  mesh.Finish();
  long constrained = 0, violations = 0;
  for (int n = 0; n < 300; ++n)
  {
    const Vec3 w = RandomUnit();
    std::vector<double> key;
    for (const auto& c : centres)
    {
      key.push_back(Dot(c, w)); // view depth, larger = nearer
    }
    violations += mesh.Violations(RankBy(key), w, nullptr, constrained);
  }
  std::printf("  power order, box 4x4x7 samples: %zu tetrahedra, %zu adjacent pairs; orthographic "
              "(300 views): %ld constrained pairs, %ld violations\n",
    mesh.Tets.size(), mesh.Pairs.size(), constrained, violations);
  CHECK(violations == 0 && constrained > 0);
  constrained = 0;
  violations = 0;
  for (int n = 0; n < 300; ++n)
  {
    const Vec3 dir = RandomUnit();
    const double r = Uniform(10.0, 40.0);
    const Vec3 eye = { 3.5 + r * dir[0], 3.5 + r * dir[1], 3.0 + r * dir[2] };
    std::vector<double> key;
    for (const auto& c : centres)
    {
      key.push_back(-Norm(Sub(c.data(), eye.data()))); // farthest first
    }
    violations += mesh.Violations(RankBy(key), Vec3{}, &eye, constrained);
  }
  std::printf("  power order, perspective (300 eyes outside): %ld constrained pairs, %ld "
              "violations\n",
    constrained, violations);
  CHECK(violations == 0 && constrained > 0);

  // (b) The thesis's complex order on BCC: Traverse + ViewTable::Order.
  const auto bccLayout = bcc::ComplexLayout::BCC();
  const double bccSpacing[3] = { 2, 2, 1 };
  const std::int64_t count[3] = { 4, 4, 4 };
  Mesh complexMesh;
  std::map<Key, int> index;
  for (std::int64_t k = 0; k < count[2]; ++k)
  {
    for (std::int64_t j = 0; j < count[1]; ++j)
    {
      for (std::int64_t i = 0; i < count[0]; ++i)
      {
        for (int t = 0; t < 12; ++t)
        {
          const auto tet = bcc::Tetrahedron::FromType(t, { 2 * i, 2 * j, 2 * k });
          const std::array<bcc::Lattice3, 4> v = { tet.Vertex(0), tet.Vertex(1), tet.Vertex(2),
            tet.Vertex(3) };
          index[TetKey(v)] = static_cast<int>(complexMesh.Tets.size());
          complexMesh.Tets.push_back(WorldTet(v));
        }
      }
    }
  }
  CHECK(index.size() == complexMesh.Tets.size());
  complexMesh.Finish();
  long intraViolations = 0;
  auto measure = [&](const Vec3& d, long& c) {
    double R[3][3];
    const Vec3 w = { -d[0], -d[1], -d[2] }; // d: viewing direction; w: towards the viewer
    ViewFromDirection(w, Uniform(0, 2 * Pi), R);
    const auto rank = ComplexOrder(bccLayout, bccSpacing, count, R, index);
    return complexMesh.Violations(rank, Normalize(w), nullptr, c, 12, &intraViolations);
  };
  {
    long c = 0;
    const Vec3 d = Normalize({ 1e-3, 1.0 + 2e-3, -1.0 + 0.5e-3 });
    const long bad = measure(d, c);
    std::printf("  thesis complex order, %zu tetrahedra in 4x4x4 complexes, %zu adjacent pairs; "
                "view d = (0,1,-1)/sqrt2 perturbed: %ld of %ld constrained pairs violated "
                "(fraction %.4f)\n",
      complexMesh.Tets.size(), complexMesh.Pairs.size(), bad, c,
      c ? static_cast<double>(bad) / c : 0.0);
    CHECK(bad > 0);
  }
  {
    long totalBad = 0, totalPairs = 0, viewsBad = 0, mixedViews = 0, mixedBad = 0, sameBad = 0;
    long octantViews = 0, octantBad = 0, otherViews = 0, otherBad = 0;
    const int views = 200;
    double worst = 0.0;
    for (int n = 0; n < views; ++n)
    {
      const Vec3 d = RandomUnit();
      long c = 0;
      const long bad = measure(d, c);
      totalBad += bad;
      totalPairs += c;
      viewsBad += bad > 0 ? 1 : 0;
      worst = std::max(worst, c ? static_cast<double>(bad) / c : 0.0);
      const bool mixed = ((d[0] + d[1]) > 0) != ((d[0] + d[2]) > 0);
      // Measured: exact iff d lies in the octant of (1, 1, 1) or of -(1, 1, 1).
      const bool octant = (d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0);
      (octant ? octantViews : otherViews)++;
      (octant ? octantBad : otherBad) += bad > 0 ? 1 : 0;
      mixedViews += mixed ? 1 : 0;
      mixedBad += (mixed && bad > 0) ? 1 : 0;
      sameBad += (!mixed && bad > 0) ? 1 : 0;
    }
    std::printf("  thesis complex order, %d random views: %ld of %ld constrained pairs violated "
                "(fraction %.4f, worst view %.4f); %ld views with violations; views with "
                "sign(d_x + d_y) != sign(d_x + d_z): %ld (%ld with violations), other views with "
                "violations: %ld\n",
      views, totalBad, totalPairs, totalPairs ? static_cast<double>(totalBad) / totalPairs : 0.0,
      worst, viewsBad, mixedViews, mixedBad, sameBad);
    std::printf("  views with all d components of one sign: %ld (%ld with violations); other "
                "views: %ld (%ld with violations)\n",
      octantViews, octantBad, otherViews, otherBad);
    CHECK(mixedViews > 0 && mixedBad == mixedViews);
    CHECK(octantViews > 0 && octantBad == 0);
    CHECK(otherViews > 0 && otherBad == otherViews);
  }
  std::printf("  violations inside one complex (ViewTable::Order): %ld\n", intraViolations);
  CHECK(intraViolations == 0);

  // (c) The same traversal on the Cartesian layout is exact.
  const auto cc = bcc::ComplexLayout::Cartesian();
  const double unit[3] = { 1, 1, 1 };
  const std::int64_t ccCount[3] = { 5, 4, 4 };
  Mesh cubes;
  std::map<Key, int> ccIndex;
  for (std::int64_t k = 0; k < ccCount[2]; ++k)
  {
    for (std::int64_t j = 0; j < ccCount[1]; ++j)
    {
      for (std::int64_t i = 0; i < ccCount[0]; ++i)
      {
        const int state = static_cast<int>((i + j + k) & 1);
        for (int t = 0; t < 5; ++t)
        {
          std::array<bcc::Lattice3, 4> v;
          for (int n = 0; n < 4; ++n)
          {
            const auto& L = cc.Lattice[cc.Tetrahedra[5 * state + t][n]];
            v[n] = { i + L[0], j + L[1], k + L[2] };
          }
          ccIndex[TetKey(v)] = static_cast<int>(cubes.Tets.size());
          cubes.Tets.push_back(WorldTet(v));
        }
      }
    }
  }
  cubes.Finish();
  long ccBad = 0, ccPairs = 0;
  for (int n = 0; n < 200; ++n)
  {
    const Vec3 w = RandomUnit();
    double R[3][3];
    ViewFromDirection(w, Uniform(0, 2 * Pi), R);
    const auto rank = ComplexOrder(cc, unit, ccCount, R, ccIndex);
    ccBad += cubes.Violations(rank, w, nullptr, ccPairs);
  }
  std::printf("  Cartesian complex order, %zu tetrahedra, %zu adjacent pairs, 200 random views: "
              "%ld of %ld constrained pairs violated\n",
    cubes.Tets.size(), cubes.Pairs.size(), ccBad, ccPairs);
  CHECK(ccBad == 0 && ccPairs > 0);
}

// ---------------------------------------------------------------------------
// 6. SortByKey
// ---------------------------------------------------------------------------
bool KeyLess(float a, float b)
{
  if (std::isnan(a))
  {
    return false;
  }
  if (std::isnan(b))
  {
    return true;
  }
  return a < b;
}

bool SameKey(float a, float b)
{
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof(float)) == 0;
}

/** Sorts with SortByKey and with std::stable_sort; counts the differences. */
struct SortResult
{
  bool Ascending = true, Permutation = true, KeysFollow = true, Stable = true;
  long Mismatches = 0, NaNIn = 0, NaNOut = 0, NaNNotLast = 0;
};

SortResult RunSort(const std::vector<float>& keys)
{
  SortResult r;
  const std::size_t n = keys.size();
  std::vector<float> k = keys;
  std::vector<std::uint32_t> v(n);
  std::iota(v.begin(), v.end(), 0u);
  bcc::SortByKey(k, v);
  std::vector<std::uint32_t> ref(n);
  std::iota(ref.begin(), ref.end(), 0u);
  std::stable_sort(ref.begin(), ref.end(),
    [&](std::uint32_t a, std::uint32_t b) { return KeyLess(keys[a], keys[b]); });
  std::vector<int> seen(n, 0);
  bool nanSeen = false;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (i > 0 && KeyLess(k[i], k[i - 1]))
    {
      r.Ascending = false;
    }
    if (v[i] >= n || seen[v[i]]++)
    {
      r.Permutation = false;
      continue;
    }
    if (!SameKey(k[i], keys[v[i]]))
    {
      r.KeysFollow = false;
    }
    if (i > 0 && v[i] < v[i - 1] && !KeyLess(keys[v[i - 1]], keys[v[i]]) &&
      !KeyLess(keys[v[i]], keys[v[i - 1]]))
    {
      r.Stable = false; // equal keys out of input order
    }
    r.Mismatches += v[i] != ref[i] ? 1 : 0;
    r.NaNIn += std::isnan(keys[i]) ? 1 : 0;
    r.NaNOut += std::isnan(k[i]) ? 1 : 0;
    const bool originalNaN = std::isnan(keys[v[i]]);
    nanSeen = nanSeen || originalNaN;
    r.NaNNotLast += (nanSeen && !originalNaN) ? 1 : 0;
  }
  return r;
}

void TestSortByKey()
{
  std::printf("6. SortByKey\n");
  std::normal_distribution<float> normal(0.0f, 1.0f);
  // (a) ordinary keys: wide range of magnitudes, negatives, many duplicates.
  {
    std::vector<float> keys(100000);
    for (std::size_t i = 0; i < keys.size(); ++i)
    {
      switch (i % 3)
      {
        case 0:
          keys[i] = normal(Rng) * std::pow(10.0f, static_cast<float>(UniformInt(-30, 30)));
          break;
        case 1:
          keys[i] = static_cast<float>(UniformInt(-20, 20)) * 0.25f; // duplicates
          break;
        default:
          keys[i] = static_cast<float>(UniformInt(1, 5)) * 1e-40f * (UniformInt(0, 1) ? 1 : -1); // denormals
          break;
      }
      if (keys[i] == 0.0f)
      {
        keys[i] = 1.0f; // no signed zeros here
      }
    }
    const auto r = RunSort(keys);
    std::printf("  100000 ordinary keys: ascending %d, permutation %d, keys follow %d, stable %d, "
                "%ld mismatches against std::stable_sort\n",
      r.Ascending, r.Permutation, r.KeysFollow, r.Stable, r.Mismatches);
    CHECK(r.Ascending && r.Permutation && r.KeysFollow && r.Stable && r.Mismatches == 0);
  }
  // (b) infinities, extremes, denormals, +-0 (each zero sign on its own).
  const float FInf = std::numeric_limits<float>::infinity();
  const float specials[] = { -FInf, FInf, std::numeric_limits<float>::max(),
    -std::numeric_limits<float>::max(), std::numeric_limits<float>::min(),
    std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(), 1.0f,
    -1.0f, 0.5f };
  for (int zero = 0; zero < 2; ++zero)
  {
    std::vector<float> keys(5000);
    for (float& x : keys)
    {
      const int c = UniformInt(0, 11);
      x = c < 10 ? specials[c] : (zero ? -0.0f : 0.0f);
    }
    const auto r = RunSort(keys);
    std::printf("  5000 special keys with %s0: ascending %d, permutation %d, keys follow %d, stable "
                "%d, %ld mismatches\n",
      zero ? "-" : "+", r.Ascending, r.Permutation, r.KeysFollow, r.Stable, r.Mismatches);
    CHECK(r.Ascending && r.Permutation && r.KeysFollow && r.Stable && r.Mismatches == 0);
  }
  // (c) -0 and +0 together: equal keys, so stable_sort keeps their input order.
  {
    std::vector<float> keys(2000);
    for (float& x : keys)
    {
      const int c = UniformInt(0, 3);
      x = c == 0 ? -0.0f : c == 1 ? 0.0f : c == 2 ? -1.0f : 1.0f;
    }
    const auto r = RunSort(keys);
    std::printf("  2000 keys with -0 and +0 mixed: ascending %d, permutation %d, keys follow %d, "
                "stable %d, %ld mismatches against std::stable_sort\n",
      r.Ascending, r.Permutation, r.KeysFollow, r.Stable, r.Mismatches);
    CHECK(r.Ascending && r.Permutation && r.KeysFollow);
    CHECK(r.Stable && r.Mismatches == 0);
  }
  // (d) NaN keys (both signs) among everything else: NaN last, keys kept.
  {
    std::vector<float> keys(5000);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (float& x : keys)
    {
      const int c = UniformInt(0, 13);
      x = c < 10 ? specials[c] : c == 10 ? nan : c == 11 ? -nan : c == 12 ? 2.0f : FInf;
    }
    const auto r = RunSort(keys);
    std::printf("  5000 keys with NaN and +inf: ascending %d, permutation %d, keys follow %d, "
                "stable %d, %ld mismatches; NaN keys in %ld, out %ld; non-NaN after a NaN %ld\n",
      r.Ascending, r.Permutation, r.KeysFollow, r.Stable, r.Mismatches, r.NaNIn, r.NaNOut,
      r.NaNNotLast);
    CHECK(r.Permutation);
    CHECK(r.NaNOut == r.NaNIn); // NaN keys come back as NaN
    CHECK(r.NaNNotLast == 0);   // NaN last
    CHECK(r.KeysFollow && r.Ascending && r.Stable && r.Mismatches == 0);
  }
  // Small sizes and argument checks.
  {
    std::vector<float> k;
    std::vector<std::uint32_t> v;
    bcc::SortByKey(k, v);
    CHECK(k.empty() && v.empty());
    k = { 3.0f };
    v = { 7u };
    bcc::SortByKey(k, v);
    CHECK(k[0] == 3.0f && v[0] == 7u);
    k = { 2.0f, 1.0f };
    v = { 0u, 1u };
    bcc::SortByKey(k, v);
    CHECK(k[0] == 1.0f && k[1] == 2.0f && v[0] == 1u && v[1] == 0u);
    bool threw = false;
    k = { 1.0f, 2.0f };
    v = { 0u };
    try
    {
      bcc::SortByKey(k, v);
    }
    catch (const std::invalid_argument&)
    {
      threw = true;
    }
    CHECK(threw);
    CHECK(k.size() == 2 && v.size() == 1);
    threw = false;
    std::vector<float> k2;
    std::vector<std::uint32_t> v2 = { 1u };
    try
    {
      bcc::SortByKey(k2, v2);
    }
    catch (const std::invalid_argument&)
    {
      threw = true;
    }
    CHECK(threw);
  }
}
} // namespace

int main()
{
  TestProjectionExactness();
  TestDegenerateViews();
  TestLayouts();
  TestVisibleComplexes();
  TestVisibilityOrder();
  TestSortByKey();
  std::printf("%s (%d failures)\n", Failures ? "FAILED" : "OK", Failures);
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
