/**
 * @file bccLattice.h
 * @brief VTK-free lattice arithmetic of the Body-Centered Cubic (BCC) grid.
 *
 * This header is the single home of BCC lattice arithmetic in the suite. It
 * depends only on the C++ standard library and is unit-tested on its own
 * (Testing/Core); the VTK classes hold and call it.
 *
 * Conventions (docs/lattice.md has the derivations):
 *
 * - Storage index (i, j, k) is the thesis's eq. 1.9 scheme: plane k holds an
 *   nx x ny Cartesian grid, odd planes shifted by half a sample in x and y.
 *   The parity p = k mod 2 is taken on the absolute k (also for k < 0).
 * - The *doubled lattice coordinates* L = (X, Y, Z) are integers with
 *   X = 2i + p, Y = 2j + p, Z = k; the lattice is exactly the set of integer
 *   triples with X = Y = Z (mod 2). All-even triples form the primary
 *   sub-lattice (even planes), all-odd triples the secondary one.
 * - Physical position: x = ox + X*sx/2, y = oy + Y*sy/2, z = oz + Z*sz.
 *   With sx = sy = 2*sz = T this is a true BCC lattice of cube edge T.
 * - All index arithmetic is 64-bit, so volumes beyond 2^31 samples and
 *   negative indices are exact.
 *
 * Delaunay tetrahedra (true BCC; for scaled lattices the same combinatorial
 * mesh is used): each tetrahedron has one primary edge (P, P + 2e_a) and one
 * secondary edge perpendicular to it,
 *   V0 = P, V1 = P + 2e_a, V2 = P + e_a - e_b + s e_c, V3 = P + e_a + e_b + s e_c
 * with P all-even, a the primary-edge axis, b != a the secondary-edge axis,
 * c the remaining axis and s = +-1. These are the 12 tetrahedron types.
 */
#ifndef bccLattice_h
#define bccLattice_h

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace bcc
{
using Index = std::int64_t;
using Lattice3 = std::array<Index, 3>;

/**
 * std::floor for |x| < 2^63, without a library call (x86-64's baseline has no
 * rounding instruction): the truncation, one lower for a negative fraction.
 */
inline double Floor(double x)
{
  const double t = static_cast<double>(static_cast<std::int64_t>(x));
  return t - static_cast<double>(t > x);
}

/** Parity of a plane index on the absolute index (correct for k < 0). */
inline int Parity(Index k)
{
  return static_cast<int>(k & 1);
}

/** Floor division by 2 for any sign. */
inline Index FloorHalf(Index v)
{
  return v >> 1; // arithmetic shift: floor for negatives too
}

/** Storage index -> doubled lattice coordinates. */
inline Lattice3 IndexToLattice(Index i, Index j, Index k)
{
  const Index p = Parity(k);
  return { 2 * i + p, 2 * j + p, k };
}

/** True when L is a lattice site (X = Y = Z mod 2). */
inline bool IsLatticeSite(const Lattice3& L)
{
  const Index p = L[2] & 1;
  return (L[0] & 1) == p && (L[1] & 1) == p;
}

/** Doubled lattice coordinates -> storage index (L must be a lattice site). */
inline std::array<Index, 3> LatticeToIndex(const Lattice3& L)
{
  const Index p = L[2] & 1;
  return { (L[0] - p) >> 1, (L[1] - p) >> 1, L[2] };
}

/** True for sites of the primary sub-lattice (even planes). */
inline bool IsPrimary(const Lattice3& L)
{
  return (L[2] & 1) == 0;
}

/**
 * The affine map between physical space and doubled lattice coordinates.
 */
struct Geometry
{
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double Spacing[3] = { 1.0, 1.0, 0.5 };

  /** Physical position of a lattice site (or any continuous L). */
  void LatticeToPosition(const double L[3], double x[3]) const
  {
    x[0] = this->Origin[0] + L[0] * 0.5 * this->Spacing[0];
    x[1] = this->Origin[1] + L[1] * 0.5 * this->Spacing[1];
    x[2] = this->Origin[2] + L[2] * this->Spacing[2];
  }
  void LatticeToPosition(const Lattice3& L, double x[3]) const
  {
    const double d[3] = { static_cast<double>(L[0]), static_cast<double>(L[1]),
      static_cast<double>(L[2]) };
    this->LatticeToPosition(d, x);
  }
  /** Physical position of storage sample (i, j, k) (design.md formula). */
  void IndexToPosition(Index i, Index j, Index k, double x[3]) const
  {
    const double half = 0.5 * Parity(k);
    x[0] = this->Origin[0] + (static_cast<double>(i) + half) * this->Spacing[0];
    x[1] = this->Origin[1] + (static_cast<double>(j) + half) * this->Spacing[1];
    x[2] = this->Origin[2] + static_cast<double>(k) * this->Spacing[2];
  }
  /** Physical position -> continuous doubled lattice coordinates. */
  void PositionToLattice(const double x[3], double L[3]) const
  {
    L[0] = 2.0 * (x[0] - this->Origin[0]) / this->Spacing[0];
    L[1] = 2.0 * (x[1] - this->Origin[1]) / this->Spacing[1];
    L[2] = (x[2] - this->Origin[2]) / this->Spacing[2];
  }
  /** Squared physical length of a lattice-coordinate difference. */
  double Distance2(const double dL[3]) const
  {
    const double dx = dL[0] * 0.5 * this->Spacing[0];
    const double dy = dL[1] * 0.5 * this->Spacing[1];
    const double dz = dL[2] * this->Spacing[2];
    return dx * dx + dy * dy + dz * dz;
  }
  /** True when sx = sy = 2 sz (within a relative tolerance). */
  bool IsTrueBCC(double relTol = 1e-9) const
  {
    const double t = this->Spacing[0];
    return std::abs(this->Spacing[1] - t) <= relTol * std::abs(t) &&
      std::abs(2.0 * this->Spacing[2] - t) <= relTol * std::abs(t);
  }
  /** Spacing of the Cartesian grid of equal quality: h = T / sqrt(2) per axis. */
  void EquivalentCartesianSpacing(double h[3]) const
  {
    const double r = 1.0 / std::sqrt(2.0);
    h[0] = this->Spacing[0] * r;
    h[1] = this->Spacing[1] * r;
    h[2] = 2.0 * this->Spacing[2] * r;
  }
};

/**
 * A box of storage samples: the inclusive extent [i0,i1] x [j0,j1] x [k0,k1].
 * In doubled lattice coordinates it is the axis-aligned box
 * X in [2 i0, 2 i1 + 1], Y in [2 j0, 2 j1 + 1], Z in [k0, k1]
 * restricted to lattice sites.
 */
struct Extent
{
  Index Lo[3] = { 0, 0, 0 };
  Index Hi[3] = { -1, -1, -1 };

  static Extent FromInts(const int e[6])
  {
    Extent r;
    for (int a = 0; a < 3; ++a)
    {
      r.Lo[a] = e[2 * a];
      r.Hi[a] = e[2 * a + 1];
    }
    return r;
  }
  bool IsEmpty() const { return Hi[0] < Lo[0] || Hi[1] < Lo[1] || Hi[2] < Lo[2]; }
  Index Dimension(int a) const { return Hi[a] >= Lo[a] ? Hi[a] - Lo[a] + 1 : 0; }
  Index NumberOfSamples() const { return Dimension(0) * Dimension(1) * Dimension(2); }
  /** Lattice-coordinate bounds of the box (inclusive). */
  Index LatticeLo(int a) const { return a < 2 ? 2 * Lo[a] : Lo[2]; }
  Index LatticeHi(int a) const { return a < 2 ? 2 * Hi[a] + 1 : Hi[2]; }
  /** True when the lattice site lies in the box. */
  bool Contains(const Lattice3& L) const
  {
    for (int a = 0; a < 3; ++a)
    {
      if (L[a] < LatticeLo(a) || L[a] > LatticeHi(a))
      {
        return false;
      }
    }
    return true;
  }
  bool ContainsIndex(Index i, Index j, Index k) const
  {
    return i >= Lo[0] && i <= Hi[0] && j >= Lo[1] && j <= Hi[1] && k >= Lo[2] && k <= Hi[2];
  }
  /** Point id (x fastest) of an in-box storage index. */
  Index PointId(Index i, Index j, Index k) const
  {
    return (i - Lo[0]) + Dimension(0) * ((j - Lo[1]) + Dimension(1) * (k - Lo[2]));
  }
  Index PointId(const Lattice3& L) const
  {
    const auto ijk = LatticeToIndex(L);
    return PointId(ijk[0], ijk[1], ijk[2]);
  }
  /** Storage index of a point id. */
  std::array<Index, 3> PointIndex(Index id) const
  {
    const Index nx = Dimension(0), ny = Dimension(1);
    const Index i = id % nx;
    const Index rest = id / nx;
    return { Lo[0] + i, Lo[1] + rest % ny, Lo[2] + rest / ny };
  }
  /** Physical bounds (xmin, xmax, ymin, ymax, zmin, zmax) of the samples. */
  void Bounds(const Geometry& g, double bounds[6]) const
  {
    // Lowest and highest lattice X (Y) over the parities present.
    const bool hasEven = Lo[2] <= Hi[2] && (Hi[2] > Lo[2] || Parity(Lo[2]) == 0);
    const bool hasOdd = Lo[2] <= Hi[2] && (Hi[2] > Lo[2] || Parity(Lo[2]) == 1);
    for (int a = 0; a < 2; ++a)
    {
      const Index lo = 2 * Lo[a] + (hasEven ? 0 : 1);
      const Index hi = 2 * Hi[a] + (hasOdd ? 1 : 0);
      const double x0 = g.Origin[a] + lo * 0.5 * g.Spacing[a];
      const double x1 = g.Origin[a] + hi * 0.5 * g.Spacing[a];
      bounds[2 * a] = std::min(x0, x1);
      bounds[2 * a + 1] = std::max(x0, x1);
    }
    const double z0 = g.Origin[2] + Lo[2] * g.Spacing[2];
    const double z1 = g.Origin[2] + Hi[2] * g.Spacing[2];
    bounds[4] = std::min(z0, z1);
    bounds[5] = std::max(z0, z1);
  }
};

/** Nearest lattice site (physical metric) to continuous lattice coordinates.
 * Ties go to the primary sub-lattice, then to the lower coordinate. */
inline Lattice3 NearestSite(const Geometry& g, const double L[3])
{
  Lattice3 best[2];
  double d2[2];
  for (int parity = 0; parity < 2; ++parity)
  {
    double diff[3];
    for (int a = 0; a < 3; ++a)
    {
      // nearest integer of the given parity: 2*round((L - parity)/2) + parity
      const double t = (L[a] - parity) * 0.5;
      double r = Floor(t);
      if (t - r > 0.5)
      {
        r += 1.0;
      }
      best[parity][a] = static_cast<Index>(r) * 2 + parity;
      diff[a] = L[a] - static_cast<double>(best[parity][a]);
    }
    d2[parity] = g.Distance2(diff);
  }
  return d2[1] < d2[0] ? best[1] : best[0];
}

/** Nearest sample of a box (physical metric) to continuous lattice coordinates;
 * returns false for an empty box. */
inline bool NearestSampleInExtent(
  const Geometry& g, const Extent& e, const double L[3], Lattice3& site)
{
  if (e.IsEmpty())
  {
    return false;
  }
  double bestD2 = std::numeric_limits<double>::infinity();
  bool found = false;
  for (int parity = 0; parity < 2; ++parity)
  {
    // Planes of this parity present in the box?
    Index zlo = e.Lo[2] + ((Parity(e.Lo[2]) == parity) ? 0 : 1);
    Index zhi = e.Hi[2] - ((Parity(e.Hi[2]) == parity) ? 0 : 1);
    if (zlo > zhi)
    {
      continue;
    }
    Lattice3 cand;
    double diff[3];
    for (int a = 0; a < 3; ++a)
    {
      const Index lo = a < 2 ? 2 * e.Lo[a] + parity : zlo;
      const Index hi = a < 2 ? 2 * e.Hi[a] + parity : zhi;
      const double t = (L[a] - parity) * 0.5;
      double r = Floor(t);
      if (t - r > 0.5)
      {
        r += 1.0;
      }
      // clamp in index space before converting (avoids overflow far outside)
      const double rlo = static_cast<double>((lo - parity) / 2);
      const double rhi = static_cast<double>((hi - parity) / 2);
      r = std::min(std::max(r, rlo), rhi);
      cand[a] = static_cast<Index>(r) * 2 + parity;
      diff[a] = L[a] - static_cast<double>(cand[a]);
    }
    const double d2 = g.Distance2(diff);
    if (!found || d2 < bestD2)
    {
      bestD2 = d2;
      site = cand;
      found = true;
    }
  }
  return found;
}

/** The primary cube cell containing L: corners Base + {0,2}^3 (Base all-even). */
inline Lattice3 PrimaryCell(const double L[3])
{
  Lattice3 base;
  for (int a = 0; a < 3; ++a)
  {
    base[a] = 2 * static_cast<Index>(Floor(L[a] * 0.5));
  }
  return base;
}

/** The secondary cube cell containing L: corners Base + {0,2}^3 (Base all-odd). */
inline Lattice3 SecondaryCell(const double L[3])
{
  Lattice3 base;
  for (int a = 0; a < 3; ++a)
  {
    base[a] = 2 * static_cast<Index>(Floor((L[a] - 1.0) * 0.5)) + 1;
  }
  return base;
}

/** One Delaunay tetrahedron of the BCC lattice (see the file comment). */
struct Tetrahedron
{
  Lattice3 P = { 0, 0, 0 }; ///< start of the primary edge (all-even)
  int A = 0;                ///< primary-edge axis
  int B = 1;                ///< secondary-edge axis (!= A)
  int S = 1;                ///< side (+1 / -1) of the secondary edge along the third axis

  int C() const { return 3 - A - B; }
  /** Type 0..11 = 4*A + 2*(B == (A+2)%3) + (S > 0). */
  int Type() const { return 4 * A + 2 * (B == (A + 2) % 3 ? 1 : 0) + (S > 0 ? 1 : 0); }
  static Tetrahedron FromType(int type, const Lattice3& P)
  {
    Tetrahedron t;
    t.P = P;
    t.A = type / 4;
    t.B = (type & 2) ? (t.A + 2) % 3 : (t.A + 1) % 3;
    t.S = (type & 1) ? 1 : -1;
    return t;
  }
  /** Vertex n (0..3) in doubled lattice coordinates; 0,1 primary, 2,3 secondary. */
  Lattice3 Vertex(int n) const
  {
    Lattice3 v = P;
    const int c = C();
    switch (n)
    {
      case 0:
        break;
      case 1:
        v[A] += 2;
        break;
      case 2:
        v[A] += 1;
        v[B] -= 1;
        v[c] += S;
        break;
      default:
        v[A] += 1;
        v[B] += 1;
        v[c] += S;
        break;
    }
    return v;
  }
  /** Offsets of the four vertices along one axis (relative to P), min and max. */
  void AxisOffsetRange(int axis, Index& lo, Index& hi) const
  {
    if (axis == A)
    {
      lo = 0;
      hi = 2;
    }
    else if (axis == B)
    {
      lo = -1;
      hi = 1;
    }
    else
    {
      lo = std::min<Index>(0, S);
      hi = std::max<Index>(0, S);
    }
  }
  /** Barycentric coordinates of continuous L with respect to V0..V3. */
  void Barycentric(const double L[3], double w[4]) const
  {
    const int c = C();
    const double ua = L[A] - (static_cast<double>(P[A]) + 1.0);
    const double ub = L[B] - static_cast<double>(P[B]);
    const double uc = (L[c] - static_cast<double>(P[c])) * S;
    w[0] = 0.5 * (1.0 - uc - ua);
    w[1] = 0.5 * (1.0 - uc + ua);
    w[2] = 0.5 * (uc - ub);
    w[3] = 0.5 * (uc + ub);
  }
  /** True when (V0, V1, V2, V3) is positively oriented, i.e. V3 lies on the
   * side of triangle (V0, V1, V2) its right-hand normal points to (VTK's
   * vtkTetra convention). Otherwise (V0, V1, V3, V2) is. */
  bool IsPositivelyOrdered() const { return (B == (A + 1) % 3) == (S < 0); }
  /** Volume in doubled lattice units (always 2/3); multiply by sx*sy*sz/4. */
  static double LatticeVolume() { return 2.0 / 3.0; }
};

/**
 * The Delaunay tetrahedron containing continuous lattice coordinates L.
 *
 * Exact: the decision only compares |L - S| components, where S is the
 * centre of the primary cube holding L (computed exactly in floating point),
 * so every point gets exactly one tetrahedron that contains it (closed), with
 * deterministic tie-breaking on faces, edges and vertices: no gaps, no double
 * counting. The primary cube is half-open [2m, 2m+2) per axis.
 */
inline Tetrahedron LocateTetrahedron(const double L[3])
{
  const Lattice3 base = PrimaryCell(L);
  double r[3];
  for (int a = 0; a < 3; ++a)
  {
    r[a] = L[a] - (static_cast<double>(base[a]) + 1.0); // in [-1, 1)
  }
  const double m[3] = { std::abs(r[0]), std::abs(r[1]), std::abs(r[2]) };
  // b: dominant axis (secondary edge direction); c: second; a: smallest.
  // Ties resolve to the lower axis index, deterministically.
  int b = 0;
  if (m[1] > m[b])
  {
    b = 1;
  }
  if (m[2] > m[b])
  {
    b = 2;
  }
  const int o1 = (b + 1) % 3, o2 = (b + 2) % 3;
  int c, a;
  if (m[o1] > m[o2] || (m[o1] == m[o2] && o1 < o2))
  {
    c = o1;
    a = o2;
  }
  else
  {
    c = o2;
    a = o1;
  }
  const int sigma = r[b] >= 0.0 ? 1 : -1;
  const int tau = r[c] >= 0.0 ? 1 : -1;
  Tetrahedron t;
  t.A = a;
  t.B = b;
  t.S = -tau;
  Lattice3 centre = { base[0] + 1, base[1] + 1, base[2] + 1 };
  t.P = centre;
  t.P[a] -= 1;
  t.P[b] += sigma;
  t.P[c] += tau;
  return t;
}

/** The six vertices of the octahedron around the edge (Q, Q + 2 e_axis):
 * the two edge ends, then the four sites of the transverse square. */
inline std::array<Lattice3, 6> OctahedronAroundEdge(const Lattice3& Q, int axis)
{
  std::array<Lattice3, 6> v;
  v[0] = Q;
  v[1] = Q;
  v[1][axis] += 2;
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  int n = 2;
  for (int su = -1; su <= 1; su += 2)
  {
    for (int sw = -1; sw <= 1; sw += 2)
    {
      Lattice3 p = Q;
      p[axis] += 1;
      p[u] += su;
      p[w] += sw;
      v[n++] = p;
    }
  }
  return v;
}

/** The four Delaunay tetrahedra sharing the edge (Q, Q + 2 e_axis); Q may be
 * primary (all-even) or secondary (all-odd). */
inline std::array<Tetrahedron, 4> TetrahedraAroundEdge(const Lattice3& Q, int axis)
{
  std::array<Tetrahedron, 4> tets;
  int n = 0;
  if (IsPrimary(Q))
  {
    for (int sel = 0; sel < 2; ++sel)
    {
      for (int s = -1; s <= 1; s += 2)
      {
        Tetrahedron t;
        t.P = Q;
        t.A = axis;
        t.B = (axis + 1 + sel) % 3;
        t.S = s;
        tets[n++] = t;
      }
    }
  }
  else
  {
    // Secondary edge along b = axis; primary edges are the sides of the square
    // around it: P = Q + e_b - e_a + tau e_c, secondary side s = -tau.
    for (int sel = 0; sel < 2; ++sel)
    {
      const int a = (axis + 1 + sel) % 3;
      const int c = 3 - a - axis;
      for (int tau = -1; tau <= 1; tau += 2)
      {
        Tetrahedron t;
        t.P = Q;
        t.P[axis] += 1;
        t.P[a] -= 1;
        t.P[c] += tau;
        t.A = a;
        t.B = axis;
        t.S = -tau;
        tets[n++] = t;
      }
    }
  }
  return tets;
}

/** The 8 nearest neighbours of a site: the other sub-lattice at distance
 * sqrt(3)/2 T, L + (+-1, +-1, +-1). */
inline std::array<Lattice3, 8> NearestNeighbours(const Lattice3& L)
{
  std::array<Lattice3, 8> n;
  int c = 0;
  for (int dz = -1; dz <= 1; dz += 2)
  {
    for (int dy = -1; dy <= 1; dy += 2)
    {
      for (int dx = -1; dx <= 1; dx += 2)
      {
        n[c++] = { L[0] + dx, L[1] + dy, L[2] + dz };
      }
    }
  }
  return n;
}

/** The 6 second-nearest neighbours (same sub-lattice, distance T): L +- 2 e_a. */
inline std::array<Lattice3, 6> SecondNeighbours(const Lattice3& L)
{
  std::array<Lattice3, 6> n;
  for (int a = 0; a < 3; ++a)
  {
    n[2 * a] = L;
    n[2 * a][a] -= 2;
    n[2 * a + 1] = L;
    n[2 * a + 1][a] += 2;
  }
  return n;
}

/**
 * Enumeration of the Delaunay tetrahedra whose four vertices are samples of a
 * box. Tetrahedra are grouped by type (0..11); within a type they are ordered
 * by their primary-edge start P with X fastest. The count factorises per axis,
 * so it is exact and O(1) for any box size.
 */
class TetrahedronEnumeration
{
public:
  explicit TetrahedronEnumeration(const Extent& e = Extent())
  {
    this->SetExtent(e);
  }
  void SetExtent(const Extent& e)
  {
    this->Box = e;
    Index total = 0;
    for (int type = 0; type < 12; ++type)
    {
      const Tetrahedron t = Tetrahedron::FromType(type, Lattice3{ 0, 0, 0 });
      Index count = 1;
      for (int a = 0; a < 3; ++a)
      {
        Index lo, hi;
        t.AxisOffsetRange(a, lo, hi);
        // even P_a with LatticeLo <= P_a + lo and P_a + hi <= LatticeHi
        const Index pmin = e.LatticeLo(a) - lo;
        const Index pmax = e.LatticeHi(a) - hi;
        Index first = pmin + (pmin & 1); // smallest even >= pmin
        Index last = pmax - (pmax & 1);  // largest even <= pmax
        Index n = (e.IsEmpty() || last < first) ? 0 : (last - first) / 2 + 1;
        this->First[type][a] = first;
        this->Count[type][a] = n;
        count *= n;
      }
      this->Offset[type] = total;
      total += count;
    }
    this->Offset[12] = total;
  }
  const Extent& GetExtent() const { return this->Box; }
  Index NumberOfTetrahedra() const { return this->Offset[12]; }
  Index NumberOfTetrahedraOfType(int type) const
  {
    return this->Offset[type + 1] - this->Offset[type];
  }
  /** Tetrahedron of an id in [0, NumberOfTetrahedra()). */
  Tetrahedron GetTetrahedron(Index id) const
  {
    int type = 0;
    while (type < 11 && id >= this->Offset[type + 1])
    {
      ++type;
    }
    Index local = id - this->Offset[type];
    Lattice3 P;
    for (int a = 0; a < 3; ++a)
    {
      const Index n = this->Count[type][a];
      P[a] = this->First[type][a] + 2 * (local % n);
      local /= n;
    }
    return Tetrahedron::FromType(type, P);
  }
  /** Id of a tetrahedron, or -1 when a vertex lies outside the box. */
  Index GetId(const Tetrahedron& t) const
  {
    const int type = t.Type();
    Index id = 0, stride = 1;
    for (int a = 0; a < 3; ++a)
    {
      const Index q = t.P[a] - this->First[type][a];
      if (q < 0 || (q & 1) || q / 2 >= this->Count[type][a])
      {
        return -1;
      }
      id += stride * (q / 2);
      stride *= this->Count[type][a];
    }
    return this->Offset[type] + id;
  }

private:
  Extent Box;
  Index First[12][3] = {};
  Index Count[12][3] = {};
  Index Offset[13] = {};
};

/**
 * Which cells of a split volume a piece owns: the ownership rule of pieces and
 * ghosts (docs/lattice.md, "Pieces and ghosts").
 *
 * VTK splits a structured extent into pieces that share their boundary
 * samples (vtkExtentTranslator): the "zero" (ghost-free) extents of two
 * neighbours overlap in one plane of storage indices, and ghost levels add
 * planes beyond. A BCC tetrahedron spans three planes along k and two indices
 * along i and j, so cells that cross a shared plane fit in neither piece
 * without ghosts, and some fit in both with them. The rule that makes every
 * cell belong to exactly one piece:
 *
 *   a cell (a tetrahedron, given by its vertices' storage indices) belongs to
 *   the piece whose owned range holds, on every axis, the LOWEST storage index
 *   of its vertices; the owned range of an axis is the half-open
 *   [Lo, Hi) of the piece's zero extent, closed [Lo, Hi] where Hi is the last
 *   index of the volume (no sample lies beyond it).
 *
 * The owned ranges of the pieces along an axis then tile the whole extent's
 * indices, so the owned cells of all pieces are the serial cells, each once.
 * A piece needs one ghost level to hold all its owned tetrahedra: their
 * vertices reach lowest + 2 along k (one plane past the owned range) and
 * lowest + 1 along i and j (still inside it).
 * The rule is the same for the 5-tetrahedra split of Cartesian cubes (the
 * lowest index of a cube's tetrahedron is the cube's lowest corner).
 */
struct PieceOwnership
{
  Index Lo[3] = { std::numeric_limits<Index>::min(), std::numeric_limits<Index>::min(),
    std::numeric_limits<Index>::min() };
  Index Hi[3] = { std::numeric_limits<Index>::max(), std::numeric_limits<Index>::max(),
    std::numeric_limits<Index>::max() };
  bool ClosedHi[3] = { true, true, true };

  /**
   * The ownership of a piece whose zero extent is `owned`; `reach` is an
   * extent that holds every sample beyond it (the whole extent, or the
   * piece's extent with its ghost levels): an axis is closed at Hi when
   * `reach` ends there.
   */
  static PieceOwnership FromExtents(const Extent& owned, const Extent& reach)
  {
    PieceOwnership o;
    for (int a = 0; a < 3; ++a)
    {
      o.Lo[a] = owned.Lo[a];
      o.Hi[a] = owned.Hi[a];
      o.ClosedHi[a] = reach.Hi[a] <= owned.Hi[a];
    }
    return o;
  }
  /** True when the piece owns everything (a volume that is not split). */
  bool OwnsAll() const
  {
    for (int a = 0; a < 3; ++a)
    {
      if (Lo[a] != std::numeric_limits<Index>::min() || Hi[a] != std::numeric_limits<Index>::max())
      {
        return false;
      }
    }
    return true;
  }
  /** True when `lowest` (a cell's lowest storage index on each axis) is owned. */
  bool OwnsLowestIndex(const Index lowest[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      if (lowest[a] < Lo[a] || lowest[a] > Hi[a] || (lowest[a] == Hi[a] && !ClosedHi[a]))
      {
        return false;
      }
    }
    return true;
  }
  /** True when the piece owns the BCC tetrahedron t. */
  bool Owns(const Tetrahedron& t) const
  {
    Index lowest[3] = { std::numeric_limits<Index>::max(), std::numeric_limits<Index>::max(),
      std::numeric_limits<Index>::max() };
    for (int n = 0; n < 4; ++n)
    {
      const auto ijk = LatticeToIndex(t.Vertex(n));
      for (int a = 0; a < 3; ++a)
      {
        lowest[a] = std::min(lowest[a], ijk[a]);
      }
    }
    return this->OwnsLowestIndex(lowest);
  }
};

} // namespace bcc

#endif
