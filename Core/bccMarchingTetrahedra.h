/**
 * @file bccMarchingTetrahedra.h
 * @brief VTK-free combinatorics of the implicit Delaunay tetrahedra of a BCC
 *        volume: an edge numbering, per-type tetrahedron stencils, their
 *        iteration by plane and row, and the marching-tetrahedra case table.
 *
 * The filters that cut the Delaunay tetrahedra without materialising them
 * (contour, slice, clip) share this header; bccLattice.h defines the lattice,
 * the tetrahedra and their enumeration.
 *
 * Edge numbering. Every Delaunay edge joins a site to one of its 8 nearest
 * neighbours (L + (+-1, +-1, +-1)) or one of its 6 second neighbours
 * (L +- 2 e_a). Each edge is owned by one of its two ends, the "lower" one:
 * for a nearest-neighbour edge the end in the lower plane (Z), for a
 * second-neighbour edge the end with the lower coordinate along the edge's
 * axis. Every site thus owns 7 forward edges, numbered by direction
 *   0..3: (dX, dY, +1) with dX = +-1, dY = +-1, direction = (dX > 0) + 2 (dY > 0),
 *   4, 5, 6: +2 e_x, +2 e_y, +2 e_z,
 * and the edge id of (owner, direction) within a box is
 *   7 * PointId(owner) + direction.
 * This is a bijection between the Delaunay edges with both ends in the box and
 * a subset of [0, 7 N) (N samples): distinct edges have distinct owners or
 * directions, and the owner and direction are recovered from the id.
 *
 * Stencils. A tetrahedron of type t (bcc::Tetrahedron::Type) with primary-edge
 * start P is anchored at the storage index (i_P, j_P, k), where (i_P, j_P) is
 * P's storage index and k the lowest plane of its four vertices (Z of P, or
 * one below). Its vertices are the anchor plus constant storage offsets
 * (di, dj, dk) with dk in {0, 1, 2}: the stencil of the type. Six types are
 * anchored on even planes and six on odd planes, six tetrahedra per sample.
 * Every tetrahedron of a box has exactly one anchor, so iterating the anchors
 * of each plane k (and within a plane, of each row j) visits each tetrahedron
 * of bcc::TetrahedronEnumeration exactly once, in disjoint per-plane or
 * per-row batches suited to threads. A stencil lists its vertices in positive
 * order (vtkTetra's convention, bcc::Tetrahedron::IsPositivelyOrdered) and
 * its six edges in vtkTetra's edge order (0,1), (1,2), (2,0), (0,3), (1,3),
 * (2,3), each with its owning vertex and direction.
 *
 * Marching tetrahedra (Doi and Koide, "An efficient method of triangulating
 * equi-valued surfaces by using tetrahedral cells", IEICE Transactions E74(1),
 * 1991; on the BCC Delaunay tetrahedra: Carr, Theussl and Moeller,
 * "Isosurfaces on optimal regular samples", VisSym 2003). The case of a
 * positively ordered tetrahedron has bit n set when vertex n is "above"
 * (value >= iso); its 0, 1 or 2 triangles are given by the stencil's edge
 * indices and are oriented so that their right-hand normal points to the
 * above vertices, i.e. along the gradient of the linear interpolant. The
 * orientation holds for every position of the cut points on their edges, so
 * the triangles of neighbouring tetrahedra are consistently oriented.
 */
#ifndef bccMarchingTetrahedra_h
#define bccMarchingTetrahedra_h

#include "bccLattice.h"

#include <array>
#include <utility>

namespace bcc
{
/** Forward Delaunay edges owned by each site. */
constexpr int EdgesPerSite = 7;

/** Lattice offset (doubled coordinates) from the owner to the other end of an
 * edge direction 0..6. */
inline Lattice3 EdgeDirectionOffset(int direction)
{
  if (direction < 4)
  {
    return { (direction & 1) ? 1 : -1, (direction & 2) ? 1 : -1, 1 };
  }
  Lattice3 d = { 0, 0, 0 };
  d[direction - 4] = 2;
  return d;
}

/** Storage offset (di, dj, dk) from an owner in a plane of parity `parity` to
 * the other end of an edge direction. */
inline std::array<Index, 3> EdgeEndStorageOffset(int direction, int parity)
{
  if (direction < 4)
  {
    const Index dx = (direction & 1) ? 1 : -1, dy = (direction & 2) ? 1 : -1;
    return { (2 * parity + dx - 1) / 2, (2 * parity + dy - 1) / 2, 1 };
  }
  std::array<Index, 3> d = { 0, 0, 0 };
  d[direction - 4] = direction == 6 ? 2 : 1;
  return d;
}

/**
 * The owner and direction of the Delaunay edge from site u to site v
 * (v - u is a nearest- or second-neighbour offset). Returns the direction
 * and sets `ownerIsU`; returns -1 when (u, v) is not a Delaunay edge.
 */
inline int EdgeDirection(const Lattice3& u, const Lattice3& v, bool& ownerIsU)
{
  Lattice3 d = { v[0] - u[0], v[1] - u[1], v[2] - u[2] };
  const bool nearest = (d[0] == 1 || d[0] == -1) && (d[1] == 1 || d[1] == -1) &&
    (d[2] == 1 || d[2] == -1);
  if (nearest)
  {
    ownerIsU = d[2] > 0;
    if (!ownerIsU)
    {
      d = { -d[0], -d[1], -d[2] };
    }
    return (d[0] > 0 ? 1 : 0) + (d[1] > 0 ? 2 : 0);
  }
  for (int a = 0; a < 3; ++a)
  {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    if (d[b] == 0 && d[c] == 0 && (d[a] == 2 || d[a] == -2))
    {
      ownerIsU = d[a] > 0;
      return 4 + a;
    }
  }
  return -1;
}

/** Edge id of (owner site, direction) in a box (see the file comment). */
inline Index EdgeId(const Extent& box, const Lattice3& owner, int direction)
{
  return EdgesPerSite * box.PointId(owner) + direction;
}

/** Edge id of the Delaunay edge (u, v), or -1 when it is not one or an end
 * lies outside the box. */
inline Index EdgeIdOf(const Extent& box, const Lattice3& u, const Lattice3& v)
{
  bool ownerIsU = false;
  const int direction = EdgeDirection(u, v, ownerIsU);
  if (direction < 0 || !box.Contains(u) || !box.Contains(v))
  {
    return -1;
  }
  return EdgeId(box, ownerIsU ? u : v, direction);
}

/** The two ends (owner first) of an edge id of a box. */
inline void EdgeEnds(const Extent& box, Index edgeId, Lattice3& owner, Lattice3& other)
{
  const auto ijk = box.PointIndex(edgeId / EdgesPerSite);
  owner = IndexToLattice(ijk[0], ijk[1], ijk[2]);
  const Lattice3 d = EdgeDirectionOffset(static_cast<int>(edgeId % EdgesPerSite));
  other = { owner[0] + d[0], owner[1] + d[1], owner[2] + d[2] };
}

/** vtkTetra's edge order: the two local vertices of edge 0..5. */
constexpr int TetrahedronEdgeVertices[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 },
  { 2, 3 } };

/** The constant shape of one tetrahedron type relative to its anchor. */
struct TetrahedronStencil
{
  int Type = 0;            ///< bcc::Tetrahedron::Type
  int AnchorParity = 0;    ///< parity of the anchor plane
  Index PlaneOfP = 0;      ///< Z of P minus the anchor plane (0 or 1)
  Index Vertex[4][3] = {}; ///< storage offsets (di, dj, dk), positive order
  /** Per edge (vtkTetra order): the local vertex owning it and its direction. */
  int EdgeOwner[6] = {};
  int EdgeDirection[6] = {};
  Index Lo[3] = {}; ///< smallest vertex offset per axis
  Index Hi[3] = {}; ///< largest vertex offset per axis

  /** Offset of vertex n in point ids, for x stride 1, y stride nx, z stride nxy. */
  Index VertexPointOffset(int n, Index nx, Index nxy) const
  {
    return Vertex[n][0] + nx * Vertex[n][1] + nxy * Vertex[n][2];
  }
  /** Offset of edge e's id from 7 * (anchor's point id). */
  Index EdgeIdOffset(int e, Index nx, Index nxy) const
  {
    return EdgesPerSite * VertexPointOffset(EdgeOwner[e], nx, nxy) + EdgeDirection[e];
  }
  /** The tetrahedron anchored at storage index (i, j, k). */
  Tetrahedron At(Index i, Index j, Index k) const
  {
    return Tetrahedron::FromType(Type, Lattice3{ 2 * i, 2 * j, k + PlaneOfP });
  }
  /** The anchor i range [begin, end) of a row (j, k) of a box whose
   * tetrahedra have all vertices in the box; false when empty. */
  bool RowRange(const Extent& box, Index j, Index k, Index& begin, Index& end) const
  {
    if (Parity(k) != AnchorParity || j + Lo[1] < box.Lo[1] || j + Hi[1] > box.Hi[1] ||
      k < box.Lo[2] || k + Hi[2] > box.Hi[2])
    {
      return false;
    }
    begin = box.Lo[0] - Lo[0];
    end = box.Hi[0] - Hi[0] + 1;
    return begin < end;
  }
};

/** The 12 stencils: entries 0..5 anchored on even planes, 6..11 on odd ones. */
inline const std::array<TetrahedronStencil, 12>& TetrahedronStencils()
{
  static const std::array<TetrahedronStencil, 12> stencils = [] {
    std::array<TetrahedronStencil, 12> s;
    int even = 0, odd = 6;
    for (int type = 0; type < 12; ++type)
    {
      const Tetrahedron t = Tetrahedron::FromType(type, Lattice3{ 0, 0, 0 });
      const int order[4] = { 0, 1, t.IsPositivelyOrdered() ? 2 : 3,
        t.IsPositivelyOrdered() ? 3 : 2 };
      Lattice3 v[4];
      Index zmin = 0;
      for (int n = 0; n < 4; ++n)
      {
        v[n] = t.Vertex(order[n]);
        zmin = std::min(zmin, v[n][2]);
      }
      TetrahedronStencil& st = s[zmin == 0 ? even++ : odd++];
      st.Type = type;
      st.AnchorParity = zmin == 0 ? 0 : 1;
      st.PlaneOfP = -zmin;
      for (int a = 0; a < 3; ++a)
      {
        st.Lo[a] = std::numeric_limits<Index>::max();
        st.Hi[a] = std::numeric_limits<Index>::min();
      }
      for (int n = 0; n < 4; ++n)
      {
        const Index off[3] = { FloorHalf(v[n][0]), FloorHalf(v[n][1]), v[n][2] - zmin };
        for (int a = 0; a < 3; ++a)
        {
          st.Vertex[n][a] = off[a];
          st.Lo[a] = std::min(st.Lo[a], off[a]);
          st.Hi[a] = std::max(st.Hi[a], off[a]);
        }
      }
      for (int e = 0; e < 6; ++e)
      {
        const int a = TetrahedronEdgeVertices[e][0], b = TetrahedronEdgeVertices[e][1];
        bool ownerIsA = false;
        st.EdgeDirection[e] = EdgeDirection(v[a], v[b], ownerIsA);
        st.EdgeOwner[e] = ownerIsA ? a : b;
      }
    }
    return s;
  }();
  return stencils;
}

/** The six stencils anchored on planes of a parity. */
inline const TetrahedronStencil* StencilsOfParity(int parity)
{
  return TetrahedronStencils().data() + 6 * parity;
}

/**
 * Calls f(stencil, i) for every tetrahedron of the box anchored in row (j, k)
 * (anchor (i, j, k)), stencil by stencil, i increasing.
 */
template <typename F>
void ForEachTetrahedronOfRow(const Extent& box, Index j, Index k, F&& f)
{
  const TetrahedronStencil* stencils = StencilsOfParity(Parity(k));
  for (int s = 0; s < 6; ++s)
  {
    Index begin, end;
    if (stencils[s].RowRange(box, j, k, begin, end))
    {
      for (Index i = begin; i < end; ++i)
      {
        f(stencils[s], i);
      }
    }
  }
}

/**
 * Calls f(stencil, i, j) for every tetrahedron of the box anchored in plane k,
 * row by row. Anchors lie in the box: a stencil's offsets along i and j span
 * either [-1, 0] or [0, 1], so the anchor is itself a storage index of the box.
 */
template <typename F>
void ForEachTetrahedronOfPlane(const Extent& box, Index k, F&& f)
{
  for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
  {
    ForEachTetrahedronOfRow(box, j, k, [&](const TetrahedronStencil& s, Index i) { f(s, i, j); });
  }
}

/** One marching-tetrahedra case: up to two triangles of stencil edge indices. */
struct TetrahedronCase
{
  int NumberOfTriangles = 0;
  int Triangles[2][3] = {};
};

/**
 * The marching-tetrahedra case of a positively ordered tetrahedron whose
 * vertex n is above the iso value when bit n of `index` (0..15) is set (see
 * the file comment for the orientation). The two-above cases cut a
 * quadrilateral, split along the diagonal from the lowest cut edge index.
 */
inline const TetrahedronCase& MarchingTetrahedraCase(int index)
{
  static const std::array<TetrahedronCase, 16> cases = [] {
    std::array<TetrahedronCase, 16> table;
    // A positively ordered reference tetrahedron; cut points at edge midpoints.
    const double x[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
    auto edgeOf = [](int a, int b) {
      for (int e = 0; e < 6; ++e)
      {
        const int u = TetrahedronEdgeVertices[e][0], v = TetrahedronEdgeVertices[e][1];
        if ((u == a && v == b) || (u == b && v == a))
        {
          return e;
        }
      }
      return -1;
    };
    for (int c = 0; c < 16; ++c)
    {
      TetrahedronCase& tc = table[c];
      int above[4], below[4], na = 0, nb = 0;
      for (int n = 0; n < 4; ++n)
      {
        if (c & (1 << n))
        {
          above[na++] = n;
        }
        else
        {
          below[nb++] = n;
        }
      }
      int polygon[4], np = 0;
      if (na == 1 || na == 3)
      {
        const int lone = na == 1 ? above[0] : below[0];
        for (int n = 0; n < 4; ++n)
        {
          if (n != lone)
          {
            polygon[np++] = edgeOf(lone, n);
          }
        }
      }
      else if (na == 2)
      {
        // Cyclic: (a0,b0) (a0,b1) (a1,b1) (a1,b0).
        polygon[0] = edgeOf(above[0], below[0]);
        polygon[1] = edgeOf(above[0], below[1]);
        polygon[2] = edgeOf(above[1], below[1]);
        polygon[3] = edgeOf(above[1], below[0]);
        np = 4;
        // Start the fan at the lowest edge index.
        int first = 0;
        for (int m = 1; m < 4; ++m)
        {
          if (polygon[m] < polygon[first])
          {
            first = m;
          }
        }
        int rotated[4];
        for (int m = 0; m < 4; ++m)
        {
          rotated[m] = polygon[(first + m) % 4];
        }
        std::copy(rotated, rotated + 4, polygon);
      }
      if (np < 3)
      {
        continue;
      }
      // Orient: the right-hand normal must point to the above vertices.
      double mid[4][3];
      for (int m = 0; m < np; ++m)
      {
        const int u = TetrahedronEdgeVertices[polygon[m]][0];
        const int v = TetrahedronEdgeVertices[polygon[m]][1];
        for (int a = 0; a < 3; ++a)
        {
          mid[m][a] = 0.5 * (x[u][a] + x[v][a]);
        }
      }
      double e1[3], e2[3], nrm[3], toAbove[3];
      for (int a = 0; a < 3; ++a)
      {
        e1[a] = mid[1][a] - mid[0][a];
        e2[a] = mid[2][a] - mid[0][a];
        toAbove[a] = x[above[0]][a] - mid[0][a];
      }
      nrm[0] = e1[1] * e2[2] - e1[2] * e2[1];
      nrm[1] = e1[2] * e2[0] - e1[0] * e2[2];
      nrm[2] = e1[0] * e2[1] - e1[1] * e2[0];
      const bool flip = nrm[0] * toAbove[0] + nrm[1] * toAbove[1] + nrm[2] * toAbove[2] < 0.0;
      if (flip)
      {
        // Reverse the cycle, keeping the first entry.
        std::swap(polygon[1], polygon[np - 1]);
      }
      tc.NumberOfTriangles = np - 2;
      for (int t = 0; t < np - 2; ++t)
      {
        tc.Triangles[t][0] = polygon[0];
        tc.Triangles[t][1] = polygon[t + 1];
        tc.Triangles[t][2] = polygon[t + 2];
      }
    }
    return table;
  }();
  return cases[index & 15];
}
} // namespace bcc

#endif
