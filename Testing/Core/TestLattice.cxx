// Unit tests of the VTK-free lattice core (Core/bccLattice.h).
// Built and run without VTK: every property is checked against an independent
// brute-force computation or the closed-form geometry of the BCC lattice.
#include "bccCoreTest.h"
#include "bccLattice.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <set>
#include <vector>

namespace
{
using bcc::Index;
using bcc::Lattice3;

double Dist(const bcc::Geometry& g, const Lattice3& a, const Lattice3& b)
{
  const double d[3] = { double(a[0] - b[0]), double(a[1] - b[1]), double(a[2] - b[2]) };
  return std::sqrt(g.Distance2(d));
}

void TestIndexing()
{
  const Index big = (Index(1) << 33) + 7; // beyond 2^31 samples per axis
  const Index cases[][3] = { { 0, 0, 0 }, { 3, 4, 5 }, { -1, -2, -3 }, { -7, 9, -4 },
    { big, -big, big + 1 }, { 5, 5, -big } };
  for (const auto& c : cases)
  {
    const Lattice3 L = bcc::IndexToLattice(c[0], c[1], c[2]);
    CHECK(bcc::IsLatticeSite(L));
    CHECK(bcc::IsPrimary(L) == (bcc::Parity(c[2]) == 0));
    const auto back = bcc::LatticeToIndex(L);
    CHECK(back[0] == c[0] && back[1] == c[1] && back[2] == c[2]);
  }
  CHECK(bcc::Parity(-3) == 1 && bcc::Parity(-4) == 0 && bcc::Parity(big) == 1);
  CHECK(!bcc::IsLatticeSite({ 1, 0, 0 }) && !bcc::IsLatticeSite({ 1, 1, 0 }));

  // Position formula of design.md: o + ((i + p/2) sx, (j + p/2) sy, k sz).
  bcc::Geometry g;
  g.Origin[0] = -1.5;
  g.Origin[1] = 2.0;
  g.Origin[2] = 0.25;
  g.Spacing[0] = 0.4;
  g.Spacing[1] = 0.3;
  g.Spacing[2] = 0.7;
  for (Index k = -3; k <= 3; ++k)
  {
    double x[3], y[3];
    g.IndexToPosition(2, -1, k, x);
    const double p = double(((k % 2) + 2) % 2);
    CHECK(std::abs(x[0] - (-1.5 + (2 + p / 2) * 0.4)) < 1e-12);
    CHECK(std::abs(x[1] - (2.0 + (-1 + p / 2) * 0.3)) < 1e-12);
    CHECK(std::abs(x[2] - (0.25 + k * 0.7)) < 1e-12);
    g.LatticeToPosition(bcc::IndexToLattice(2, -1, k), y);
    CHECK(std::abs(x[0] - y[0]) < 1e-12 && std::abs(x[1] - y[1]) < 1e-12 &&
      std::abs(x[2] - y[2]) < 1e-12);
    double L[3];
    g.PositionToLattice(x, L);
    const Lattice3 n = bcc::NearestSite(g, L);
    const auto ijk = bcc::LatticeToIndex(n);
    CHECK(ijk[0] == 2 && ijk[1] == -1 && ijk[2] == k);
  }
}

void TestTetrahedronShape()
{
  bcc::Geometry g; // true BCC, T = 1
  const double T = 1.0;
  for (int type = 0; type < 12; ++type)
  {
    const bcc::Tetrahedron t = bcc::Tetrahedron::FromType(type, { 2, -4, 6 });
    CHECK(t.Type() == type);
    Lattice3 v[4];
    for (int n = 0; n < 4; ++n)
    {
      v[n] = t.Vertex(n);
      CHECK(bcc::IsLatticeSite(v[n]));
      CHECK(bcc::IsPrimary(v[n]) == (n < 2));
    }
    CHECK(std::abs(Dist(g, v[0], v[1]) - T) < 1e-12);
    CHECK(std::abs(Dist(g, v[2], v[3]) - T) < 1e-12);
    for (int p = 0; p < 2; ++p)
    {
      for (int s = 2; s < 4; ++s)
      {
        CHECK(std::abs(Dist(g, v[p], v[s]) - std::sqrt(3.0) / 2 * T) < 1e-12);
      }
    }
    // Barycentric coordinates of the vertices are the unit vectors.
    for (int n = 0; n < 4; ++n)
    {
      const double L[3] = { double(v[n][0]), double(v[n][1]), double(v[n][2]) };
      double w[4];
      t.Barycentric(L, w);
      for (int m = 0; m < 4; ++m)
      {
        CHECK(w[m] == (m == n ? 1.0 : 0.0));
      }
    }
    // Signed volume via the determinant equals 2/3 in lattice units.
    double e[3][3];
    for (int r = 0; r < 3; ++r)
    {
      for (int a = 0; a < 3; ++a)
      {
        e[r][a] = double(v[r + 1][a] - v[0][a]);
      }
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
      e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
      e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    CHECK(std::abs(std::abs(det) / 6.0 - bcc::Tetrahedron::LatticeVolume()) < 1e-12);
    CHECK((det > 0) == t.IsPositivelyOrdered());
  }
}

bool Contains(const bcc::Tetrahedron& t, const double L[3], double tol)
{
  double w[4];
  t.Barycentric(L, w);
  return w[0] >= -tol && w[1] >= -tol && w[2] >= -tol && w[3] >= -tol;
}

void TestLocate()
{
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-9.0, 9.0);
  // Random points: the located tetrahedron contains the point, weights sum
  // to one and reproduce the position.
  for (int n = 0; n < 200000; ++n)
  {
    const double L[3] = { u(rng), u(rng), u(rng) };
    const bcc::Tetrahedron t = bcc::LocateTetrahedron(L);
    double w[4];
    t.Barycentric(L, w);
    CHECK(w[0] >= 0 && w[1] >= 0 && w[2] >= 0 && w[3] >= 0);
    CHECK(std::abs(w[0] + w[1] + w[2] + w[3] - 1.0) < 1e-14);
    double r[3] = { 0, 0, 0 };
    for (int m = 0; m < 4; ++m)
    {
      const Lattice3 v = t.Vertex(m);
      for (int a = 0; a < 3; ++a)
      {
        r[a] += w[m] * double(v[a]);
      }
    }
    CHECK(std::abs(r[0] - L[0]) < 1e-12 && std::abs(r[1] - L[1]) < 1e-12 &&
      std::abs(r[2] - L[2]) < 1e-12);
    if (Failures > 20)
    {
      return;
    }
  }
  // Points on vertices, edges, faces (half-integers and quarter points in
  // doubled coordinates hit every kind of boundary), negative ones included.
  for (int x = -8; x <= 8; ++x)
  {
    for (int y = -8; y <= 8; ++y)
    {
      for (int z = -8; z <= 8; ++z)
      {
        const double L[3] = { x * 0.5, y * 0.5, z * 0.5 };
        const bcc::Tetrahedron t = bcc::LocateTetrahedron(L);
        CHECK(Contains(t, L, 0.0));
        // Deterministic: the same answer each time.
        const bcc::Tetrahedron t2 = bcc::LocateTetrahedron(L);
        CHECK(t2.Type() == t.Type() && t2.P == t.P);
      }
    }
  }
  // Far from the origin (2^40) the decision is still exact.
  const double far = std::ldexp(1.0, 40);
  for (int n = 0; n < 1000; ++n)
  {
    const double L[3] = { far + u(rng), -far + u(rng), far * 0.5 + u(rng) };
    const bcc::Tetrahedron t = bcc::LocateTetrahedron(L);
    CHECK(Contains(t, L, 1e-9));
  }
}

// Brute force: the tetrahedra of a box, found by scanning every candidate.
std::vector<bcc::Tetrahedron> BruteForceTetrahedra(const bcc::Extent& e)
{
  std::vector<bcc::Tetrahedron> out;
  for (int type = 0; type < 12; ++type)
  {
    for (Index X = e.LatticeLo(0) - 4; X <= e.LatticeHi(0) + 4; ++X)
    {
      for (Index Y = e.LatticeLo(1) - 4; Y <= e.LatticeHi(1) + 4; ++Y)
      {
        for (Index Z = e.LatticeLo(2) - 4; Z <= e.LatticeHi(2) + 4; ++Z)
        {
          if ((X & 1) || (Y & 1) || (Z & 1))
          {
            continue;
          }
          const bcc::Tetrahedron t = bcc::Tetrahedron::FromType(type, { X, Y, Z });
          bool inside = true;
          for (int n = 0; n < 4; ++n)
          {
            inside = inside && e.Contains(t.Vertex(n));
          }
          if (inside)
          {
            out.push_back(t);
          }
        }
      }
    }
  }
  return out;
}

void TestEnumeration()
{
  const int extents[][6] = { { 0, 3, 0, 3, 0, 5 }, { 0, 4, 0, 2, 1, 6 }, { -3, 1, 2, 4, -5, -1 },
    { 0, 0, 0, 0, 0, 0 }, { 0, 5, 0, 5, 0, 0 }, { 0, 5, 0, 5, 3, 4 }, { 0, 1, 0, 1, 0, 1 },
    { 2, 6, -1, 3, 7, 13 } };
  for (const auto& ex : extents)
  {
    const bcc::Extent e = bcc::Extent::FromInts(ex);
    const bcc::TetrahedronEnumeration en(e);
    const auto brute = BruteForceTetrahedra(e);
    CHECK(en.NumberOfTetrahedra() == Index(brute.size()));
    std::set<Index> ids;
    for (const auto& t : brute)
    {
      const Index id = en.GetId(t);
      CHECK(id >= 0 && id < en.NumberOfTetrahedra());
      ids.insert(id);
      const bcc::Tetrahedron back = en.GetTetrahedron(id);
      CHECK(back.Type() == t.Type() && back.P == t.P);
    }
    CHECK(Index(ids.size()) == en.NumberOfTetrahedra());
    // A tetrahedron with a vertex outside the box has no id.
    CHECK(en.GetId(bcc::Tetrahedron::FromType(0, { e.LatticeLo(0) - 2, 0, 0 })) == -1);
  }
  // One plane or a 1x1 footprint has no tetrahedra.
  CHECK(bcc::TetrahedronEnumeration(bcc::Extent::FromInts(extents[4])).NumberOfTetrahedra() == 0);
  // The thesis's 45x45x90: about 6 tetrahedra per sample (boundary losses).
  const int thesis[6] = { 0, 44, 0, 44, 0, 89 };
  const bcc::Extent te = bcc::Extent::FromInts(thesis);
  const Index nt = bcc::TetrahedronEnumeration(te).NumberOfTetrahedra();
  const double perSample = double(nt) / double(te.NumberOfSamples());
  std::printf("45x45x90: %lld samples, %lld tetrahedra (%.4f per sample)\n",
    static_cast<long long>(te.NumberOfSamples()), static_cast<long long>(nt), perSample);
  CHECK(perSample > 5.5 && perSample < 6.0);
  // Large boxes approach 6 per sample; sizes beyond 2^31 are exact integers.
  const int large[6] = { 0, 1999, 0, 1999, 0, 3999 };
  const bcc::Extent le = bcc::Extent::FromInts(large);
  const Index nl = bcc::TetrahedronEnumeration(le).NumberOfTetrahedra();
  CHECK(le.NumberOfSamples() > (Index(1) << 33));
  CHECK(std::abs(double(nl) / double(le.NumberOfSamples()) - 6.0) < 0.01);
  const bcc::TetrahedronEnumeration len(le);
  CHECK(len.GetId(len.GetTetrahedron(nl - 1)) == nl - 1);
}

void TestPartition()
{
  // Inside the covered region of a box, every point lies in exactly one of
  // the box's tetrahedra (strictly inside, away from faces) or on a shared
  // boundary; the located tetrahedron is one of them. The covered volume
  // (count * 2/3) agrees with a Monte Carlo estimate of the union.
  const int ex[6] = { 0, 3, 0, 2, 1, 6 };
  const bcc::Extent e = bcc::Extent::FromInts(ex);
  const bcc::TetrahedronEnumeration en(e);
  const auto tets = BruteForceTetrahedra(e);
  std::mt19937_64 rng(7);
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = double(e.LatticeLo(a));
    hi[a] = double(e.LatticeHi(a));
  }
  int covered = 0;
  const int samples = 40000;
  for (int n = 0; n < samples; ++n)
  {
    double L[3];
    for (int a = 0; a < 3; ++a)
    {
      L[a] = std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
    }
    int strict = 0, closed = 0;
    for (const auto& t : tets)
    {
      strict += Contains(t, L, -1e-9) ? 1 : 0;
      closed += Contains(t, L, 1e-9) ? 1 : 0;
    }
    CHECK(strict <= 1);
    const bcc::Tetrahedron loc = bcc::LocateTetrahedron(L);
    const bool valid = en.GetId(loc) >= 0;
    CHECK(valid == (closed >= 1) || closed > strict); // ambiguity only on faces
    covered += valid ? 1 : 0;
  }
  const double boxVolume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  const double mc = boxVolume * covered / samples;
  const double exact = en.NumberOfTetrahedra() * bcc::Tetrahedron::LatticeVolume();
  std::printf("covered volume: exact %.4f, Monte Carlo %.4f\n", exact, mc);
  CHECK(std::abs(mc - exact) < 0.03 * exact);
}

void TestOctahedraAndNeighbours()
{
  const Lattice3 prim = { 4, -2, 6 }, sec = { 3, 5, -1 };
  for (int axis = 0; axis < 3; ++axis)
  {
    for (const Lattice3& Q : { prim, sec })
    {
      const auto oct = bcc::OctahedronAroundEdge(Q, axis);
      const auto tets = bcc::TetrahedraAroundEdge(Q, axis);
      std::set<Index> types;
      for (const auto& t : tets)
      {
        // Every tetrahedron's vertices are octahedron vertices and it holds the edge.
        int edgeEnds = 0;
        for (int n = 0; n < 4; ++n)
        {
          const Lattice3 v = t.Vertex(n);
          bool found = false;
          for (const auto& o : oct)
          {
            found = found || o == v;
          }
          CHECK(found);
          edgeEnds += (v == oct[0] || v == oct[1]) ? 1 : 0;
        }
        CHECK(edgeEnds == 2);
        types.insert(t.Type() * 1000003 + t.P[0] * 101 + t.P[1] * 11 + t.P[2]);
      }
      CHECK(types.size() == 4);
      // The octahedron centre lies in all four (on their shared edge).
      const double c[3] = { Q[0] + (axis == 0 ? 1.0 : 0.0), Q[1] + (axis == 1 ? 1.0 : 0.0),
        Q[2] + (axis == 2 ? 1.0 : 0.0) };
      for (const auto& t : tets)
      {
        CHECK(Contains(t, c, 0.0));
      }
    }
  }
  bcc::Geometry g;
  for (const auto& n : bcc::NearestNeighbours(prim))
  {
    CHECK(bcc::IsLatticeSite(n) && !bcc::IsPrimary(n));
    CHECK(std::abs(Dist(g, n, prim) - std::sqrt(3.0) / 2) < 1e-12);
  }
  for (const auto& n : bcc::SecondNeighbours(sec))
  {
    CHECK(bcc::IsLatticeSite(n) && !bcc::IsPrimary(n));
    CHECK(std::abs(Dist(g, n, sec) - 1.0) < 1e-12);
  }
}

void TestNearest()
{
  // Against brute force over a box, on a scaled (anisotropic) lattice too.
  bcc::Geometry g;
  g.Spacing[0] = 1.3;
  g.Spacing[1] = 0.7;
  g.Spacing[2] = 0.45;
  const int ex[6] = { -2, 3, -1, 4, -3, 4 };
  const bcc::Extent e = bcc::Extent::FromInts(ex);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-12.0, 12.0);
  for (int n = 0; n < 3000; ++n)
  {
    const double L[3] = { u(rng), u(rng), u(rng) };
    double best = 1e300;
    for (Index k = e.Lo[2]; k <= e.Hi[2]; ++k)
    {
      for (Index j = e.Lo[1]; j <= e.Hi[1]; ++j)
      {
        for (Index i = e.Lo[0]; i <= e.Hi[0]; ++i)
        {
          const Lattice3 s = bcc::IndexToLattice(i, j, k);
          const double d[3] = { L[0] - s[0], L[1] - s[1], L[2] - s[2] };
          best = std::min(best, g.Distance2(d));
        }
      }
    }
    Lattice3 site;
    CHECK(bcc::NearestSampleInExtent(g, e, L, site));
    CHECK(e.Contains(site));
    const double d[3] = { L[0] - site[0], L[1] - site[1], L[2] - site[2] };
    CHECK(std::abs(g.Distance2(d) - best) < 1e-9);
  }
}

void TestBounds()
{
  bcc::Geometry g;
  g.Spacing[0] = 2.0;
  g.Spacing[1] = 2.0;
  g.Spacing[2] = 1.0;
  double b[6];
  const int two[6] = { 0, 3, 0, 3, 0, 1 };
  bcc::Extent::FromInts(two).Bounds(g, b);
  CHECK(b[0] == 0.0 && b[1] == 7.0 && b[4] == 0.0 && b[5] == 1.0);
  const int oddPlane[6] = { 0, 3, 0, 3, 5, 5 };
  bcc::Extent::FromInts(oddPlane).Bounds(g, b);
  CHECK(b[0] == 1.0 && b[1] == 7.0 && b[4] == 5.0 && b[5] == 5.0);
  const int evenPlane[6] = { 0, 3, 0, 3, 4, 4 };
  bcc::Extent::FromInts(evenPlane).Bounds(g, b);
  CHECK(b[0] == 0.0 && b[1] == 6.0);
}
} // namespace

// Pieces of a split extent (as vtkExtentTranslator makes them: neighbours share
// a boundary index, ghost levels add planes beyond): the tetrahedra the pieces
// own under bcc::PieceOwnership are the whole extent's, each exactly once, for
// splits along each axis and along two at once, extents starting at negative
// and odd indices, with one ghost level; without ghosts those across a plane
// shared along k are missing.
void TestPieceOwnership()
{
  struct Split
  {
    int Axis[2];
    int Count[2];
  };
  const bcc::Extent wholes[] = { { { 0, 0, 0 }, { 5, 4, 12 } }, { { -3, 1, -5 }, { 4, 6, 8 } } };
  const Split splits[] = { { { 2, 2 }, { 3, 1 } }, { { 0, 0 }, { 3, 1 } }, { { 1, 1 }, { 2, 1 } },
    { { 2, 0 }, { 2, 3 } } };
  for (const bcc::Extent& whole : wholes)
  {
    const bcc::TetrahedronEnumeration serial(whole);
    for (const Split& split : splits)
    {
      for (int ghosts = 0; ghosts <= 1; ++ghosts)
      {
        std::vector<int> seen(static_cast<size_t>(serial.NumberOfTetrahedra()), 0);
        const int n0 = split.Count[0], n1 = split.Axis[1] == split.Axis[0] ? 1 : split.Count[1];
        for (int p0 = 0; p0 < n0; ++p0)
        {
          for (int p1 = 0; p1 < n1; ++p1)
          {
            bcc::Extent zero = whole, piece = whole;
            const int axes[2] = { split.Axis[0], split.Axis[1] };
            const int parts[2] = { p0, p1 }, counts[2] = { n0, n1 };
            for (int s = 0; s < 2; ++s)
            {
              if (counts[s] == 1)
              {
                continue;
              }
              const int a = axes[s];
              const bcc::Index cells = whole.Hi[a] - whole.Lo[a];
              zero.Lo[a] = whole.Lo[a] + cells * parts[s] / counts[s];
              zero.Hi[a] = whole.Lo[a] + cells * (parts[s] + 1) / counts[s];
              piece.Lo[a] = std::max(whole.Lo[a], zero.Lo[a] - ghosts);
              piece.Hi[a] = std::min(whole.Hi[a], zero.Hi[a] + ghosts);
            }
            const bcc::PieceOwnership owner = bcc::PieceOwnership::FromExtents(zero, whole);
            const bcc::TetrahedronEnumeration local(piece);
            for (bcc::Index id = 0; id < local.NumberOfTetrahedra(); ++id)
            {
              const bcc::Tetrahedron t = local.GetTetrahedron(id);
              if (owner.Owns(t))
              {
                const bcc::Index serialId = serial.GetId(t);
                CHECK(serialId >= 0);
                if (serialId >= 0)
                {
                  ++seen[static_cast<size_t>(serialId)];
                }
              }
            }
          }
        }
        int missing = 0, duplicated = 0;
        for (int count : seen)
        {
          missing += count == 0;
          duplicated += count > 1;
        }
        // A tetrahedron spans two indices along i and j (the shared index suffices) but
        // three planes along k: splits along k need the ghost level.
        const bool splitsK = (split.Axis[0] == 2 && n0 > 1) || (split.Axis[1] == 2 && n1 > 1);
        CHECK(duplicated == 0);
        CHECK((missing == 0) == (ghosts == 1 || !splitsK));
      }
    }
  }
  // An unsplit volume owns everything.
  CHECK(bcc::PieceOwnership().OwnsAll());
}

int main()
{
  TestIndexing();
  TestTetrahedronShape();
  TestLocate();
  TestEnumeration();
  TestPartition();
  TestOctahedraAndNeighbours();
  TestNearest();
  TestBounds();
  TestPieceOwnership();
  std::printf("%s (%d failures)\n", Failures ? "FAILED" : "OK", Failures);
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
