// Unit tests of the VTK-free marching-tetrahedra core (Core/bccMarchingTetrahedra.h):
// the stencils against bcc::Tetrahedron, the per-plane iteration against
// bcc::TetrahedronEnumeration, the edge numbering against a brute-force edge
// set, and the case table by orientation and watertightness on real fields.
#include "bccCoreTest.h"
#include "bccMarchingTetrahedra.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace
{
using bcc::Index;
using bcc::Lattice3;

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

std::vector<bcc::Extent> Boxes()
{
  return { Box(0, 3, 0, 3, 0, 4), Box(-2, 1, 3, 7, -3, 2), Box(0, 4, 0, 2, 1, 6),
    Box(0, 0, 0, 5, 0, 5), Box(0, 5, 0, 5, 3, 3), Box(0, 1, 0, 1, 0, 1), Box(2, 6, -1, 3, 5, 8) };
}

Lattice3 Add(const Lattice3& a, const Lattice3& b)
{
  return { a[0] + b[0], a[1] + b[1], a[2] + b[2] };
}

// Physical orientation of four lattice sites on a true BCC lattice.
double SignedVolume(const Lattice3 v[4])
{
  bcc::Geometry g;
  g.Spacing[0] = g.Spacing[1] = 1.0;
  g.Spacing[2] = 0.5;
  double x[4][3];
  for (int n = 0; n < 4; ++n)
  {
    g.LatticeToPosition(v[n], x[n]);
  }
  double a[3], b[3], c[3];
  for (int d = 0; d < 3; ++d)
  {
    a[d] = x[1][d] - x[0][d];
    b[d] = x[2][d] - x[0][d];
    c[d] = x[3][d] - x[0][d];
  }
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
    a[2] * (b[0] * c[1] - b[1] * c[0]);
}

void TestEdgeDirections()
{
  for (int d = 0; d < bcc::EdgesPerSite; ++d)
  {
    for (int parity = 0; parity < 2; ++parity)
    {
      const Lattice3 owner = bcc::IndexToLattice(3, 5, 4 + parity);
      const Lattice3 other = Add(owner, bcc::EdgeDirectionOffset(d));
      CHECK(bcc::IsLatticeSite(other));
      const auto ijk = bcc::LatticeToIndex(other);
      const auto off = bcc::EdgeEndStorageOffset(d, parity);
      CHECK(ijk[0] == 3 + off[0] && ijk[1] == 5 + off[1] && ijk[2] == 4 + parity + off[2]);
      bool ownerIsU = false;
      CHECK(bcc::EdgeDirection(owner, other, ownerIsU) == d && ownerIsU);
      CHECK(bcc::EdgeDirection(other, owner, ownerIsU) == d && !ownerIsU);
    }
  }
  bool ignored;
  CHECK(bcc::EdgeDirection({ 0, 0, 0 }, { 2, 2, 0 }, ignored) == -1);
  CHECK(bcc::EdgeDirection({ 0, 0, 0 }, { 0, 0, 0 }, ignored) == -1);
  CHECK(bcc::EdgeDirection({ 0, 0, 0 }, { 1, 1, 3 }, ignored) == -1);
}

void TestStencils()
{
  const auto& stencils = bcc::TetrahedronStencils();
  std::set<int> types;
  for (int s = 0; s < 12; ++s)
  {
    const bcc::TetrahedronStencil& st = stencils[s];
    types.insert(st.Type);
    CHECK(st.AnchorParity == (s < 6 ? 0 : 1));
    CHECK(st.Lo[2] == 0 && st.Hi[2] >= 1 && st.Hi[2] <= 2);
    for (int a = 0; a < 2; ++a)
    {
      CHECK(st.Lo[a] <= 0 && st.Hi[a] >= 0 && st.Hi[a] - st.Lo[a] <= 1);
    }
    for (Index k : { Index(-4), Index(2), Index(7) })
    {
      if (bcc::Parity(k) != st.AnchorParity)
      {
        continue;
      }
      const bcc::Tetrahedron t = st.At(-3, 4, k);
      CHECK(t.Type() == st.Type);
      // The stencil's vertices are the tetrahedron's, positively ordered.
      Lattice3 v[4];
      std::set<Lattice3> fromTet, fromStencil;
      Index zmin = t.Vertex(0)[2];
      for (int n = 0; n < 4; ++n)
      {
        fromTet.insert(t.Vertex(n));
        zmin = std::min(zmin, t.Vertex(n)[2]);
        v[n] = bcc::IndexToLattice(-3 + st.Vertex[n][0], 4 + st.Vertex[n][1], k + st.Vertex[n][2]);
        fromStencil.insert(v[n]);
      }
      CHECK(zmin == k);
      CHECK(fromTet == fromStencil);
      CHECK(v[0] == t.Vertex(0) && v[1] == t.Vertex(1));
      CHECK(SignedVolume(v) > 0.0);
      // Edges: owner and direction reproduce the edge's two vertices.
      for (int e = 0; e < 6; ++e)
      {
        const int a = bcc::TetrahedronEdgeVertices[e][0], b = bcc::TetrahedronEdgeVertices[e][1];
        const int owner = st.EdgeOwner[e];
        CHECK(owner == a || owner == b);
        const Lattice3 end = Add(v[owner], bcc::EdgeDirectionOffset(st.EdgeDirection[e]));
        CHECK(end == v[owner == a ? b : a]);
      }
    }
  }
  CHECK(types.size() == 12);
}

void TestIterationAndEdgeIds()
{
  for (const bcc::Extent& box : Boxes())
  {
    const bcc::TetrahedronEnumeration enumeration(box);
    const Index nx = box.Dimension(0), nxy = nx * box.Dimension(1);
    std::set<Index> seen;
    Index count = 0;
    bool inBox = true, edgesAgree = true, offsetsAgree = true;
    std::map<Index, std::pair<Lattice3, Lattice3>> edges;
    for (Index k = box.Lo[2]; k <= box.Hi[2]; ++k)
    {
      bcc::ForEachTetrahedronOfPlane(
        box, k, [&](const bcc::TetrahedronStencil& st, Index i, Index j) {
          ++count;
          inBox = inBox && box.ContainsIndex(i, j, k);
          const bcc::Tetrahedron t = st.At(i, j, k);
          seen.insert(enumeration.GetId(t));
          Lattice3 v[4];
          for (int n = 0; n < 4; ++n)
          {
            v[n] = bcc::IndexToLattice(i + st.Vertex[n][0], j + st.Vertex[n][1], k + st.Vertex[n][2]);
            offsetsAgree = offsetsAgree &&
              box.PointId(v[n]) == box.PointId(i, j, k) + st.VertexPointOffset(n, nx, nxy);
          }
          for (int e = 0; e < 6; ++e)
          {
            const Lattice3 a = v[bcc::TetrahedronEdgeVertices[e][0]];
            const Lattice3 b = v[bcc::TetrahedronEdgeVertices[e][1]];
            const Index id = bcc::EdgeIdOf(box, a, b);
            edgesAgree = edgesAgree && id >= 0 &&
              id == bcc::EdgesPerSite * box.PointId(i, j, k) + st.EdgeIdOffset(e, nx, nxy) &&
              id < bcc::EdgesPerSite * box.NumberOfSamples();
            const auto key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
            const auto found = edges.find(id);
            if (found == edges.end())
            {
              edges[id] = key;
            }
            else
            {
              edgesAgree = edgesAgree && found->second == key; // one id, one edge
            }
            Lattice3 owner, other;
            bcc::EdgeEnds(box, id, owner, other);
            const auto decoded =
              owner < other ? std::make_pair(owner, other) : std::make_pair(other, owner);
            edgesAgree = edgesAgree && decoded == key;
          }
        });
    }
    CHECK(inBox && offsetsAgree && edgesAgree);
    CHECK(count == enumeration.NumberOfTetrahedra());
    CHECK(static_cast<Index>(seen.size()) == count && seen.count(-1) == 0);
    // Distinct ids <-> distinct edges, and every Delaunay edge whose ends lie
    // one lattice unit inside the box faces is an edge of a tetrahedron (all
    // tetrahedra around it are then in the box); brute force over the sites.
    std::set<std::pair<Lattice3, Lattice3>> distinct;
    for (const auto& kv : edges)
    {
      distinct.insert(kv.second);
    }
    CHECK(distinct.size() == edges.size());
    auto interior = [&](const Lattice3& L) {
      for (int a = 0; a < 3; ++a)
      {
        if (L[a] <= box.LatticeLo(a) || L[a] >= box.LatticeHi(a))
        {
          return false;
        }
      }
      return true;
    };
    bool interiorCovered = true;
    for (Index id = 0; id < box.NumberOfSamples(); ++id)
    {
      const auto ijk = box.PointIndex(id);
      const Lattice3 L = bcc::IndexToLattice(ijk[0], ijk[1], ijk[2]);
      for (int d = 0; d < bcc::EdgesPerSite; ++d)
      {
        const Lattice3 M = Add(L, bcc::EdgeDirectionOffset(d));
        if (interior(L) && interior(M))
        {
          interiorCovered = interiorCovered && edges.count(bcc::EdgesPerSite * id + d) == 1;
        }
      }
    }
    CHECK(interiorCovered);
  }
}

// The case table on real tetrahedra: triangles cut exactly the sign-changing
// edges, their normals point along the linear interpolant's gradient.
void TestCaseTable()
{
  int counts[5] = { 0, 1, 2, 1, 0 };
  for (int c = 0; c < 16; ++c)
  {
    int bits = 0;
    for (int n = 0; n < 4; ++n)
    {
      bits += (c >> n) & 1;
    }
    const bcc::TetrahedronCase& tc = bcc::MarchingTetrahedraCase(c);
    CHECK(tc.NumberOfTriangles == counts[bits]);
    std::set<int> used;
    for (int t = 0; t < tc.NumberOfTriangles; ++t)
    {
      for (int m = 0; m < 3; ++m)
      {
        const int e = tc.Triangles[t][m];
        const int a = bcc::TetrahedronEdgeVertices[e][0], b = bcc::TetrahedronEdgeVertices[e][1];
        CHECK(((c >> a) & 1) != ((c >> b) & 1));
        used.insert(e);
      }
    }
    CHECK(static_cast<int>(used.size()) == (bits == 2 ? 4 : (bits == 0 || bits == 4 ? 0 : 3)));
  }

  std::mt19937 rng(17);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  bcc::Geometry g;
  g.Spacing[0] = g.Spacing[1] = 1.0;
  g.Spacing[2] = 0.5;
  bool oriented = true;
  for (const bcc::TetrahedronStencil& st : bcc::TetrahedronStencils())
  {
    for (int trial = 0; trial < 200; ++trial)
    {
      double x[4][3], f[4];
      int c = 0;
      for (int n = 0; n < 4; ++n)
      {
        g.IndexToPosition(st.Vertex[n][0], st.Vertex[n][1], st.AnchorParity + st.Vertex[n][2], x[n]);
        f[n] = value(rng);
        c |= (f[n] >= 0.0 ? 1 : 0) << n;
      }
      // Gradient of the linear interpolant: solve [x_n - x_0] grad = f_n - f_0.
      double m[3][3], r[3];
      for (int n = 0; n < 3; ++n)
      {
        for (int d = 0; d < 3; ++d)
        {
          m[n][d] = x[n + 1][d] - x[0][d];
        }
        r[n] = f[n + 1] - f[0];
      }
      const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
        m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
        m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      double grad[3];
      for (int d = 0; d < 3; ++d)
      {
        double mm[3][3];
        for (int a = 0; a < 3; ++a)
        {
          for (int b = 0; b < 3; ++b)
          {
            mm[a][b] = b == d ? r[a] : m[a][b];
          }
        }
        grad[d] = (mm[0][0] * (mm[1][1] * mm[2][2] - mm[1][2] * mm[2][1]) -
                    mm[0][1] * (mm[1][0] * mm[2][2] - mm[1][2] * mm[2][0]) +
                    mm[0][2] * (mm[1][0] * mm[2][1] - mm[1][1] * mm[2][0])) /
          det;
      }
      const bcc::TetrahedronCase& tc = bcc::MarchingTetrahedraCase(c);
      for (int t = 0; t < tc.NumberOfTriangles; ++t)
      {
        double p[3][3];
        for (int q = 0; q < 3; ++q)
        {
          const int e = tc.Triangles[t][q];
          const int a = bcc::TetrahedronEdgeVertices[e][0], b = bcc::TetrahedronEdgeVertices[e][1];
          const double s = f[a] / (f[a] - f[b]);
          for (int d = 0; d < 3; ++d)
          {
            p[q][d] = x[a][d] + s * (x[b][d] - x[a][d]);
          }
        }
        double u[3], w[3];
        for (int d = 0; d < 3; ++d)
        {
          u[d] = p[1][d] - p[0][d];
          w[d] = p[2][d] - p[0][d];
        }
        const double nrm[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2],
          u[0] * w[1] - u[1] * w[0] };
        const double area2 = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        if (area2 > 1e-9)
        {
          oriented = oriented && nrm[0] * grad[0] + nrm[1] * grad[1] + nrm[2] * grad[2] > 0.0;
        }
      }
    }
  }
  CHECK(oriented);
}

// A closed iso-surface (sphere inside the box): every triangle side (a pair of
// edge ids) is shared by exactly two triangles, traversed in opposite directions.
void TestWatertight()
{
  const bcc::Extent box = Box(0, 9, 0, 9, 0, 19);
  bcc::Geometry g;
  g.Spacing[0] = g.Spacing[1] = 1.0;
  g.Spacing[2] = 0.5;
  std::vector<double> f(static_cast<size_t>(box.NumberOfSamples()));
  for (Index id = 0; id < box.NumberOfSamples(); ++id)
  {
    const auto ijk = box.PointIndex(id);
    double x[3];
    g.IndexToPosition(ijk[0], ijk[1], ijk[2], x);
    const double dx = x[0] - 4.6, dy = x[1] - 4.7, dz = x[2] - 4.8;
    f[id] = 3.3 - std::sqrt(dx * dx + dy * dy + dz * dz); // above = inside
  }
  const Index nx = box.Dimension(0), nxy = nx * box.Dimension(1);
  std::map<std::pair<Index, Index>, int> sides;
  Index triangles = 0;
  for (Index k = box.Lo[2]; k <= box.Hi[2]; ++k)
  {
    bcc::ForEachTetrahedronOfPlane(box, k, [&](const bcc::TetrahedronStencil& st, Index i, Index j) {
      const Index anchor = box.PointId(i, j, k);
      int c = 0;
      for (int n = 0; n < 4; ++n)
      {
        c |= (f[anchor + st.VertexPointOffset(n, nx, nxy)] >= 0.0 ? 1 : 0) << n;
      }
      const bcc::TetrahedronCase& tc = bcc::MarchingTetrahedraCase(c);
      for (int t = 0; t < tc.NumberOfTriangles; ++t)
      {
        Index id[3];
        for (int q = 0; q < 3; ++q)
        {
          id[q] = bcc::EdgesPerSite * anchor + st.EdgeIdOffset(tc.Triangles[t][q], nx, nxy);
        }
        for (int q = 0; q < 3; ++q)
        {
          ++sides[{ id[q], id[(q + 1) % 3] }];
        }
        ++triangles;
      }
    });
  }
  CHECK(triangles > 100);
  bool closed = true;
  for (const auto& kv : sides)
  {
    const auto reverse = sides.find({ kv.first.second, kv.first.first });
    closed = closed && kv.second == 1 && reverse != sides.end() && reverse->second == 1;
  }
  CHECK(closed);
}
}

int main()
{
  TestEdgeDirections();
  TestStencils();
  TestIterationAndEdgeIds();
  TestCaseTable();
  TestWatertight();
  if (Failures)
  {
    std::printf("%d failures\n", Failures);
  }
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
