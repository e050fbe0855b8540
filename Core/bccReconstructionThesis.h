/**
 * @file bccReconstructionThesis.h
 * @brief VTK-free kernels of the thesis's own BCC reconstruction schemes
 *        (Mattausch 2003, sections 3.1-3.4): nearest sample, bilinear in a
 *        plane stack, simplified (mid-plane) trilinear, bilinear plus
 *        spatial, barycentric in the Delaunay tetrahedra, and trilinear in
 *        the cube shared by a primary and a secondary cell with 2 or 6
 *        samples per missing corner.
 *
 * Everything works in doubled lattice coordinates L (bccLattice.h): a point
 * x maps to L = Geometry::PositionToLattice(x), lattice sites are the integer
 * triples of equal parity. Gradients are the exact derivatives of the
 * piecewise polynomials, converted to world units with dL_a/dx_a
 * (2/s_x, 2/s_y, 1/s_z).
 *
 * Plane stacks (3.1, 3.2): the lattice is symmetric under permutations of
 * the axes, so the planes L_a = m (m integer) perpendicular to any axis a are
 * a stack of 2D Cartesian grids: on plane m the sites have the two other
 * doubled coordinates of parity m, spaced by 2 (T in a true BCC lattice), and
 * the planes are one doubled unit apart (T/2). The stack used is the one whose
 * normal is most parallel to the view direction, ties to the lower axis.
 *
 * Samples are read only through SampleGrid (bccSampleGrid.h), so its
 * out-of-domain policy decides what lies beyond the volume. A sample whose
 * weight is exactly zero is not combined, so under the NaN policy a point on
 * a face of its cell does not become NaN because of the cell's far side (the
 * value is NaN exactly where a sample with a non-zero weight is missing; a
 * gradient is NaN where any sample of the cell is missing). Points with a
 * non-finite coordinate or farther than 2^52 lattice units from the origin
 * evaluate to NaN.
 */
#ifndef bccReconstructionThesis_h
#define bccReconstructionThesis_h

#include "bccLattice.h"
#include "bccSampleGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bcc
{
namespace thesis
{
/** Largest |L| component evaluated (beyond it no fractional position is representable). */
constexpr double MaximumLatticeCoordinate = 4503599627370496.0; // 2^52

/** Linear interpolation that ignores b when t is exactly 0 (see the file comment). */
inline double Lerp(double a, double b, double t)
{
  return t == 0.0 ? a : a + t * (b - a);
}

/** w * f, or 0 when w is exactly 0 (so a missing sample of weight 0 is harmless). */
inline double Weighted(double w, double f)
{
  return w == 0.0 ? 0.0 : w * f;
}

/**
 * The plane stack whose normal (a coordinate axis) is most parallel to the
 * direction d: the axis of largest |d_a|, ties to the lower axis index.
 */
inline int SelectPlaneStackAxis(const double d[3])
{
  int axis = 0;
  for (int a = 1; a < 3; ++a)
  {
    if (std::abs(d[a]) > std::abs(d[axis]))
    {
      axis = a;
    }
  }
  return axis;
}

/**
 * Fast read access to the sites of a SampleGrid: a stencil that lies inside
 * the extent is read directly, any other one through SampleGrid::AtSite (which
 * applies the out-of-domain policy). Holds the per-volume constants the
 * kernels need; cheap to construct (no allocation).
 */
template <typename T>
class SiteReaderOf
{
public:
  explicit SiteReaderOf(const SampleGridOf<T>& grid)
    : Grid(grid)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Lo[a] = grid.Box.LatticeLo(a);
      this->Hi[a] = grid.Box.LatticeHi(a);
      // Physical length of one doubled lattice unit along a, and its inverse.
      this->Unit[a] = a < 2 ? 0.5 * grid.Lattice.Spacing[a] : grid.Lattice.Spacing[a];
      this->Scale[a] = 1.0 / this->Unit[a];
    }
    this->Nx = grid.Box.Dimension(0);
    this->Nxy = this->Nx * grid.Box.Dimension(1);
  }

  const SampleGridOf<T>& GetGrid() const { return this->Grid; }
  /** Physical length of one doubled lattice unit along each axis. */
  const double* GetUnit() const { return this->Unit; }

  /** World position -> doubled lattice coordinates; false for a point that cannot be evaluated. */
  bool ToLattice(const double x[3], double L[3]) const
  {
    this->Grid.Lattice.PositionToLattice(x, L);
    for (int a = 0; a < 3; ++a)
    {
      if (!(std::abs(L[a]) <= MaximumLatticeCoordinate))
      {
        return false;
      }
    }
    return true;
  }

  /** Lattice-coordinate gradient -> world gradient. */
  void ToWorldGradient(const double gL[3], double g[3]) const
  {
    for (int a = 0; a < 3; ++a)
    {
      g[a] = gL[a] * this->Scale[a];
    }
  }

  /** True when the lattice box [lo, hi] lies inside the volume's extent. */
  bool Inside(const Index lo[3], const Index hi[3]) const
  {
    return lo[0] >= this->Lo[0] && hi[0] <= this->Hi[0] && lo[1] >= this->Lo[1] &&
      hi[1] <= this->Hi[1] && lo[2] >= this->Lo[2] && hi[2] <= this->Hi[2];
  }

  /** Value of site (X, Y, Z); `inside` must say whether the site lies in the extent
   * (true only when it does; false is always correct). */
  double Site(Index X, Index Y, Index Z, bool inside) const
  {
    if (inside)
    {
      return static_cast<double>(this->Grid.Data[this->SiteId(X, Y, Z)]);
    }
    return this->Grid.AtSite(Lattice3{ X, Y, Z });
  }

  /** Point id of site (X, Y, Z), which must lie in the extent. */
  Index SiteId(Index X, Index Y, Index Z) const
  {
    const Index p = Z & 1;
    const Extent& box = this->Grid.Box;
    return (((X - p) >> 1) - box.Lo[0]) + this->Nx * (((Y - p) >> 1) - box.Lo[1]) +
      this->Nxy * (Z - box.Lo[2]);
  }
  Index SiteId(const Lattice3& L) const { return this->SiteId(L[0], L[1], L[2]); }

  /** Point-id offset between the sites L and L + 2 e_axis (same sub-lattice). */
  Index SiteIdStep(int axis) const
  {
    return axis == 0 ? 1 : (axis == 1 ? this->Nx : 2 * this->Nxy);
  }
  double Site(const Lattice3& L, bool inside) const { return this->Site(L[0], L[1], L[2], inside); }

private:
  const SampleGridOf<T>& Grid;
  Index Lo[3];
  Index Hi[3];
  Index Nx;
  Index Nxy;
  double Unit[3];
  double Scale[3];
};

/** The reader of double samples. */
using SiteReader = SiteReaderOf<double>;

/** Writes NaN into the value and, when given, the gradient; returns the value. */
/** Points per block of the kernels' EvaluateMany (their scratch arrays live on the stack). */
constexpr int BatchBlock = 64;

inline double NotANumber(double* gradient)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (gradient)
  {
    gradient[0] = gradient[1] = gradient[2] = nan;
  }
  return nan;
}

//------------------------------------------------------------------------------
/**
 * Nearest sample: the value of the lattice site nearest to the point
 * (bcc::NearestSite; ties to the primary sub-lattice, then the lower
 * coordinate). Piecewise constant: the gradient is 0.
 */
struct NearestKernel
{
  template <class Reader>
  double Evaluate(const Reader& reader, const double x[3], double* gradient) const
  {
    double L[3];
    if (!reader.ToLattice(x, L))
    {
      return NotANumber(gradient);
    }
    const Lattice3 site = NearestSite(reader.GetGrid().Lattice, L);
    if (gradient)
    {
      gradient[0] = gradient[1] = gradient[2] = 0.0;
    }
    return reader.Site(site, reader.Inside(site.data(), site.data()));
  }

  /**
   * Values (no gradients) at n points, the same as Evaluate: per block of
   * points the sites are found first and the samples read afterwards, so
   * the reads, which miss the cache for scattered points, overlap.
   */
  template <class Reader>
  void EvaluateMany(const Reader& reader, Index n, const double* xyz, double* values) const
  {
    Index ids[BatchBlock];
    for (Index begin = 0; begin < n; begin += BatchBlock)
    {
      const int count = static_cast<int>(std::min<Index>(BatchBlock, n - begin));
      for (int q = 0; q < count; ++q)
      {
        double L[3];
        ids[q] = -1;
        if (!reader.ToLattice(xyz + 3 * (begin + q), L))
        {
          values[begin + q] = NotANumber(nullptr);
          continue;
        }
        const Lattice3 site = NearestSite(reader.GetGrid().Lattice, L);
        if (reader.Inside(site.data(), site.data()))
        {
          ids[q] = reader.SiteId(site);
        }
        else
        {
          values[begin + q] = reader.Site(site, false);
        }
      }
      const auto* data = reader.GetGrid().Data;
      for (int q = 0; q < count; ++q)
      {
        if (ids[q] >= 0)
        {
          values[begin + q] = data[ids[q]];
        }
      }
    }
  }

  /**
   * Farthest distance from a point to its nearest site. In the primary cube
   * around a point the nearest of the centre (a secondary site) and the
   * nearest corner is at most the largest |p| on the bisector plane of the
   * centre and a corner within one octant; the maximum of |p|^2 on that
   * polygon is at one of its vertices, found on the edges of the octant box.
   * For a true BCC lattice this is the circumradius sqrt(5)/4 T of the
   * truncated-octahedron Voronoi cell.
   */
  template <class Reader>
  static double SupportRadius(const Reader& reader)
  {
    const double* h = reader.GetUnit(); // the octant box is [0,h0]x[0,h1]x[0,h2]
    const double c = 0.5 * (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]); // plane p.h = c
    double best = 0.0;
    for (int free = 0; free < 3; ++free)
    {
      const int u = (free + 1) % 3, v = (free + 2) % 3;
      for (int cu = 0; cu < 2; ++cu)
      {
        for (int cv = 0; cv < 2; ++cv)
        {
          double p[3];
          p[u] = cu * h[u];
          p[v] = cv * h[v];
          p[free] = (c - p[u] * h[u] - p[v] * h[v]) / h[free];
          if (p[free] >= 0.0 && p[free] <= h[free])
          {
            best = std::max(best, p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
          }
        }
      }
    }
    return std::sqrt(best);
  }
};

//------------------------------------------------------------------------------
/**
 * Bilinear interpolation on plane L_a = m of the stack perpendicular to axis
 * a (u, v: the other two axes, cyclic). Returns the value; when `dLu`/`dLv`
 * are given also the derivatives with respect to L_u and L_v.
 */
template <class Reader>
inline double PlaneBilinear(const Reader& reader, int a, Index m, const double L[3],
  double* dLu = nullptr, double* dLv = nullptr)
{
  const int u = (a + 1) % 3, v = (a + 2) % 3;
  const Index parity = m & 1;
  // Sites of the plane: L_u, L_v of the plane's parity, spaced by 2.
  const Index bu = 2 * static_cast<Index>(std::floor((L[u] - parity) * 0.5)) + parity;
  const Index bv = 2 * static_cast<Index>(std::floor((L[v] - parity) * 0.5)) + parity;
  const double tu = (L[u] - static_cast<double>(bu)) * 0.5;
  const double tv = (L[v] - static_cast<double>(bv)) * 0.5;
  Index lo[3], hi[3];
  lo[a] = hi[a] = m;
  lo[u] = bu;
  hi[u] = bu + 2;
  lo[v] = bv;
  hi[v] = bv + 2;
  const bool inside = reader.Inside(lo, hi);
  Lattice3 s;
  s[a] = m;
  s[u] = bu;
  s[v] = bv;
  const double f00 = reader.Site(s, inside);
  s[u] = bu + 2;
  const double f10 = reader.Site(s, inside);
  s[v] = bv + 2;
  const double f11 = reader.Site(s, inside);
  s[u] = bu;
  const double f01 = reader.Site(s, inside);
  if (dLu)
  {
    *dLu = 0.5 * ((1.0 - tv) * (f10 - f00) + tv * (f11 - f01));
    *dLv = 0.5 * ((1.0 - tu) * (f01 - f00) + tu * (f11 - f10));
  }
  return Lerp(Lerp(f00, f10, tu), Lerp(f01, f11, tu), tv);
}

/**
 * Bilinear interpolation (thesis 3.1): the point is projected along the
 * stack normal onto the nearest plane of the stack (L_a = floor(L_a + 1/2),
 * so a point exactly half-way goes to the upper plane) and interpolated
 * bilinearly in that plane's 2D Cartesian grid (4 samples). The thesis uses
 * it with ray samples placed on the planes, where it is exact; between planes
 * the reconstruction is by nature discontinuous (it jumps half-way between
 * two planes) and constant along the normal, so the normal derivative is 0.
 */
struct BilinearKernel
{
  int Axis = 2; ///< stack normal

  template <class Reader>
  double Evaluate(const Reader& reader, const double x[3], double* gradient) const
  {
    double L[3];
    if (!reader.ToLattice(x, L))
    {
      return NotANumber(gradient);
    }
    const int a = this->Axis;
    const Index m = static_cast<Index>(std::floor(L[a] + 0.5));
    if (!gradient)
    {
      return PlaneBilinear(reader, a, m, L);
    }
    double gL[3];
    gL[a] = 0.0;
    const double value = PlaneBilinear(reader, a, m, L, &gL[(a + 1) % 3], &gL[(a + 2) % 3]);
    reader.ToWorldGradient(gL, gradient);
    return value;
  }

  /** Farthest sample: half a plane distance along the normal, one cell diagonal in the plane. */
  template <class Reader>
  double SupportRadius(const Reader& reader) const
  {
    const double* h = reader.GetUnit();
    const int a = this->Axis, u = (a + 1) % 3, v = (a + 2) % 3;
    return std::sqrt(0.25 * h[a] * h[a] + 4.0 * (h[u] * h[u] + h[v] * h[v]));
  }
};

//------------------------------------------------------------------------------
/**
 * Bilinear plus spatial interpolation (thesis 3.2, eq. 3.1): bilinear on the
 * two planes L_a = m and m + 1 that enclose the point, then linear along the
 * normal with the distance weights of eq. 3.1 normalised to the plane
 * distance: S = (1 - t) S_m + t S_{m+1}, t = L_a - m in [0, 1). Continuous,
 * interpolating, reproduces linear fields; 8 samples.
 */
struct BilinearSpatialKernel
{
  int Axis = 2; ///< stack normal

  template <class Reader>
  double Evaluate(const Reader& reader, const double x[3], double* gradient) const
  {
    double L[3];
    if (!reader.ToLattice(x, L))
    {
      return NotANumber(gradient);
    }
    const int a = this->Axis, u = (a + 1) % 3, v = (a + 2) % 3;
    const double fm = std::floor(L[a]);
    const Index m = static_cast<Index>(fm);
    const double t = L[a] - fm;
    if (!gradient)
    {
      const double s0 = PlaneBilinear(reader, a, m, L);
      return t == 0.0 ? s0 : Lerp(s0, PlaneBilinear(reader, a, m + 1, L), t);
    }
    double du0, dv0, du1, dv1;
    const double s0 = PlaneBilinear(reader, a, m, L, &du0, &dv0);
    const double s1 = PlaneBilinear(reader, a, m + 1, L, &du1, &dv1);
    double gL[3];
    gL[a] = s1 - s0;
    gL[u] = Lerp(du0, du1, t);
    gL[v] = Lerp(dv0, dv1, t);
    reader.ToWorldGradient(gL, gradient);
    return Lerp(s0, s1, t);
  }

  /** Farthest sample: one plane distance along the normal, one cell diagonal in the plane. */
  template <class Reader>
  double SupportRadius(const Reader& reader) const
  {
    const double* h = reader.GetUnit();
    const int a = this->Axis, u = (a + 1) % 3, v = (a + 2) % 3;
    return std::sqrt(h[a] * h[a] + 4.0 * (h[u] * h[u] + h[v] * h[v]));
  }
};

//------------------------------------------------------------------------------
/**
 * Simplified trilinear interpolation (thesis 3.1, the intermediate sample of
 * Wan et al. exactly half-way between two planes, computed with the sheared
 * trilinear interpolator of 3.5 specialised to the mid-plane).
 *
 * The stack is refined to half the plane distance: the planes L_a = m and the
 * mid-planes L_a = m + 1/2. A point is projected along the stack normal onto
 * the nearest of them (floor(2 L_a + 1/2) / 2; a point exactly between goes
 * up) and then
 * - on a plane: bilinear interpolation in the plane (as BilinearKernel);
 * - on the mid-plane between planes m and m + 1: the sheared cell's four
 *   short edges join a site P of plane m to P + Su e_u + Sv e_v + e_a of
 *   plane m + 1; their midpoints (the average of the two ends: the
 *   specialised linear step with weight 1/2) form a 2D grid of spacing 2
 *   offset by (Su, Sv)/2, and the value is the bilinear interpolation of the
 *   four midpoints around the point (8 samples, constant normal weights).
 * The shear directions Su, Sv follow 3.5: the short edges are made as
 * parallel to the view as possible (S = sign of the view's component along
 * the in-plane axis times its component along the normal; +1 on a tie).
 * Like BilinearKernel this is exact where the ray samples lie (planes and
 * mid-planes), discontinuous between them, and constant along the normal.
 */
struct SimplifiedTrilinearKernel
{
  int Axis = 2;          ///< stack normal
  int Shear[2] = { 1, 1 }; ///< shear directions along u = (a+1)%3 and v = (a+2)%3

  /** Stack and shear directions for the view direction d. */
  void SetViewDirection(const double d[3])
  {
    this->Axis = SelectPlaneStackAxis(d);
    const int a = this->Axis;
    for (int n = 0; n < 2; ++n)
    {
      const double c = d[(a + 1 + n) % 3] * d[a];
      this->Shear[n] = c < 0.0 ? -1 : 1;
    }
  }

  template <class Reader>
  double Evaluate(const Reader& reader, const double x[3], double* gradient) const
  {
    double L[3];
    if (!reader.ToLattice(x, L))
    {
      return NotANumber(gradient);
    }
    const int a = this->Axis, u = (a + 1) % 3, v = (a + 2) % 3;
    const Index q = static_cast<Index>(std::floor(2.0 * L[a] + 0.5));
    double gL[3];
    gL[a] = 0.0;
    double value;
    if ((q & 1) == 0)
    {
      value = gradient ? PlaneBilinear(reader, a, q >> 1, L, &gL[u], &gL[v])
                       : PlaneBilinear(reader, a, q >> 1, L);
    }
    else
    {
      value = this->MidPlane(reader, q >> 1, L, gradient ? gL : nullptr);
    }
    if (gradient)
    {
      reader.ToWorldGradient(gL, gradient);
    }
    return value;
  }

  /** The mid-plane value between planes m and m + 1 (and its in-plane derivatives). */
  template <class Reader>
  double MidPlane(const Reader& reader, Index m, const double L[3], double* gL) const
  {
    const int a = this->Axis, u = (a + 1) % 3, v = (a + 2) % 3;
    const int su = this->Shear[0], sv = this->Shear[1];
    const Index parity = m & 1;
    // Lower ends of the short edges: the sites (bu + 2i, bv + 2j) of plane m;
    // midpoints at +(su, sv)/2, so the midpoint cell holding L starts at
    // bu + su/2 with bu = parity + 2 floor((L_u - su/2 - parity) / 2).
    const Index bu = 2 * static_cast<Index>(std::floor((L[u] - 0.5 * su - parity) * 0.5)) + parity;
    const Index bv = 2 * static_cast<Index>(std::floor((L[v] - 0.5 * sv - parity) * 0.5)) + parity;
    const double tu = (L[u] - (static_cast<double>(bu) + 0.5 * su)) * 0.5;
    const double tv = (L[v] - (static_cast<double>(bv) + 0.5 * sv)) * 0.5;
    Index lo[3], hi[3];
    lo[a] = m;
    hi[a] = m + 1;
    lo[u] = std::min(bu, bu + su);
    hi[u] = std::max(bu + 2, bu + 2 + su);
    lo[v] = std::min(bv, bv + sv);
    hi[v] = std::max(bv + 2, bv + 2 + sv);
    const bool inside = reader.Inside(lo, hi);
    double mid[2][2];
    for (int j = 0; j < 2; ++j)
    {
      for (int i = 0; i < 2; ++i)
      {
        Lattice3 p;
        p[a] = m;
        p[u] = bu + 2 * i;
        p[v] = bv + 2 * j;
        const double lower = reader.Site(p, inside);
        p[a] = m + 1;
        p[u] += su;
        p[v] += sv;
        mid[j][i] = 0.5 * (lower + reader.Site(p, inside));
      }
    }
    if (gL)
    {
      gL[u] = 0.5 * ((1.0 - tv) * (mid[0][1] - mid[0][0]) + tv * (mid[1][1] - mid[1][0]));
      gL[v] = 0.5 * ((1.0 - tu) * (mid[1][0] - mid[0][0]) + tu * (mid[1][1] - mid[0][1]));
    }
    return Lerp(Lerp(mid[0][0], mid[0][1], tu), Lerp(mid[1][0], mid[1][1], tu), tv);
  }

  /** Farthest sample: on a plane as bilinear (a quarter plane distance away at
   * most); on a mid-plane 3/4 of a plane distance along the normal and 2.5
   * doubled units along each in-plane axis. */
  template <class Reader>
  double SupportRadius(const Reader& reader) const
  {
    const double* h = reader.GetUnit();
    const int a = this->Axis, u = (a + 1) % 3, v = (a + 2) % 3;
    const double inPlane2 = h[u] * h[u] + h[v] * h[v];
    const double onPlane = std::sqrt(0.0625 * h[a] * h[a] + 4.0 * inPlane2);
    const double onMidPlane = std::sqrt(0.5625 * h[a] * h[a] + 6.25 * inPlane2);
    return std::max(onPlane, onMidPlane);
  }
};

//------------------------------------------------------------------------------
/**
 * Barycentric interpolation (thesis 3.3): linear in the Delaunay tetrahedron
 * holding the point (bcc::LocateTetrahedron, exact and deterministic on
 * faces, edges and vertices), 4 samples. Continuous, interpolating, linear
 * precision; the gradient is constant per tetrahedron.
 */
struct BarycentricKernel
{
  template <class Reader>
  double Evaluate(const Reader& reader, const double x[3], double* gradient) const
  {
    double L[3];
    if (!reader.ToLattice(x, L))
    {
      return NotANumber(gradient);
    }
    const Tetrahedron tet = LocateTetrahedron(L);
    double w[4];
    tet.Barycentric(L, w);
    Index lo[3], hi[3];
    for (int axis = 0; axis < 3; ++axis)
    {
      tet.AxisOffsetRange(axis, lo[axis], hi[axis]);
      lo[axis] += tet.P[axis];
      hi[axis] += tet.P[axis];
    }
    const bool inside = reader.Inside(lo, hi);
    double f[4];
    for (int n = 0; n < 4; ++n)
    {
      f[n] = reader.Site(tet.Vertex(n), inside);
    }
    if (gradient)
    {
      // d/dL of the barycentric weights (Tetrahedron::Barycentric).
      double gL[3];
      gL[tet.A] = 0.5 * (f[1] - f[0]);
      gL[tet.B] = 0.5 * (f[3] - f[2]);
      gL[tet.C()] = 0.5 * tet.S * (f[2] + f[3] - f[0] - f[1]);
      reader.ToWorldGradient(gL, gradient);
    }
    return Weighted(w[0], f[0]) + Weighted(w[1], f[1]) + Weighted(w[2], f[2]) +
      Weighted(w[3], f[3]);
  }

  /**
   * Values (no gradients) at n points, the same as Evaluate: per block of
   * points the tetrahedra and weights are found first and the samples read
   * afterwards, so the reads, which miss the cache for scattered points,
   * overlap.
   */
  template <class Reader>
  void EvaluateMany(const Reader& reader, Index n, const double* xyz, double* values) const
  {
    Index ids[BatchBlock][4];
    double weights[BatchBlock][4];
    bool direct[BatchBlock];
    for (Index begin = 0; begin < n; begin += BatchBlock)
    {
      const int count = static_cast<int>(std::min<Index>(BatchBlock, n - begin));
      for (int q = 0; q < count; ++q)
      {
        const double* x = xyz + 3 * (begin + q);
        double L[3];
        direct[q] = false;
        if (!reader.ToLattice(x, L))
        {
          values[begin + q] = NotANumber(nullptr);
          continue;
        }
        const Tetrahedron tet = LocateTetrahedron(L);
        // The vertices lie in P + [-1, 2]^3 (Tetrahedron::AxisOffsetRange); a
        // tetrahedron beyond that box's border takes the per-point path.
        const Index lo[3] = { tet.P[0] - 1, tet.P[1] - 1, tet.P[2] - 1 };
        const Index hi[3] = { tet.P[0] + 2, tet.P[1] + 2, tet.P[2] + 2 };
        if (!reader.Inside(lo, hi))
        {
          values[begin + q] = this->Evaluate(reader, x, nullptr);
          continue;
        }
        direct[q] = true;
        tet.Barycentric(L, weights[q]);
        // V1 = V0 + 2 e_A, V3 = V2 + 2 e_B (Tetrahedron::Vertex).
        ids[q][0] = reader.SiteId(tet.P);
        ids[q][1] = ids[q][0] + reader.SiteIdStep(tet.A);
        ids[q][2] = reader.SiteId(tet.Vertex(2));
        ids[q][3] = ids[q][2] + reader.SiteIdStep(tet.B);
      }
      const auto* data = reader.GetGrid().Data;
      for (int q = 0; q < count; ++q)
      {
        if (direct[q])
        {
          const double* w = weights[q];
          const Index* id = ids[q];
          values[begin + q] = Weighted(w[0], data[id[0]]) + Weighted(w[1], data[id[1]]) +
            Weighted(w[2], data[id[2]]) + Weighted(w[3], data[id[3]]);
        }
      }
    }
  }

  /** The longest tetrahedron edge bounds every point-to-vertex distance. */
  template <class Reader>
  static double SupportRadius(const Reader& reader)
  {
    const double* h = reader.GetUnit();
    const double longest = 2.0 * std::max(h[0], std::max(h[1], h[2]));
    return std::max(longest, std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]));
  }
};

//------------------------------------------------------------------------------
/**
 * Trilinear interpolation (thesis 3.4). The cube is the intersection of the
 * primary and the secondary cell holding the point: in doubled lattice
 * coordinates the unit cube c + [0,1]^3, c = floor(L) (edge T/2 in a true BCC
 * lattice). Two opposite corners (the all-even and the all-odd one) are
 * sites; each of the other six corners q has one coordinate axis a whose
 * parity differs from the other two, and its value is interpolated from
 * - CornerSamples 2: a = q - e_a, b = q + e_a (same sub-lattice, the two
 *   nearest sites, distance T/2): (f(a) + f(b)) / 2;
 * - CornerSamples 6: a, b and the four sites c..f = q +- e_u +- e_w of the
 *   other sub-lattice (distance T/sqrt(2)), the octahedron around the edge
 *   (a, b) (bcc::OctahedronAroundEdge). The thesis weighs them "proportional
 *   to the distance"; read as inverse-distance weights (nearer samples weigh
 *   more), normalised: w_ab = (1/d_ab) / (2/d_ab + 4/d_cf), w_cf = (1/d_cf) /
 *   (2/d_ab + 4/d_cf), with the actual physical distances d_ab = |e_a|,
 *   d_cf = |e_u + e_w| (true BCC: w_ab = (sqrt(2) - 1)/2 = 0.2071, w_cf =
 *   (2 - sqrt(2))/4 = 0.1464). Linear fields are reproduced by any weights
 *   that are equal for a and b and equal for c..f (q is the midpoint of a-b
 *   and the centroid of c..f) and sum to 1; these are exactly such weights,
 *   so the thesis's weights (in this reading) are linear-reproducing.
 *   Linear precision does not fix the split between the two groups; a
 *   literal "proportional" reading (w_ab = 0.1306, w_cf = 0.1847) would be
 *   linear-reproducing too. SetWeights() allows other splits.
 * The corner values are then interpolated trilinearly: continuous,
 * interpolating, linear precision, piecewise cubic (as the thesis states).
 */
class TrilinearKernel
{
public:
  /** 2 or 6 samples per missing corner (other values are treated as 6). */
  void SetCornerSamples(int n) { this->CornerSamples = n == 2 ? 2 : 6; }
  int GetCornerSamples() const { return this->CornerSamples; }

  /** The inverse-distance weights of the 6-sample corners for a geometry (see above). */
  void SetInverseDistanceWeights(const Geometry& g)
  {
    const double h[3] = { 0.5 * g.Spacing[0], 0.5 * g.Spacing[1], g.Spacing[2] };
    for (int a = 0; a < 3; ++a)
    {
      const int u = (a + 1) % 3, w = (a + 2) % 3;
      const double iab = 1.0 / h[a];
      const double icf = 1.0 / std::sqrt(h[u] * h[u] + h[w] * h[w]);
      const double sum = 2.0 * iab + 4.0 * icf;
      this->WeightAB[a] = iab / sum;
      this->WeightCF[a] = icf / sum;
    }
  }
  /** Explicit weights of a, b and of c..f for the corners whose odd-one-out axis is a
   * (2 wab + 4 wcf should be 1 for linear precision). */
  void SetWeights(int a, double wab, double wcf)
  {
    this->WeightAB[a] = wab;
    this->WeightCF[a] = wcf;
  }
  double GetWeightAB(int a) const { return this->WeightAB[a]; }
  double GetWeightCF(int a) const { return this->WeightCF[a]; }

  template <class Reader>
  double Evaluate(const Reader& reader, const double x[3], double* gradient) const
  {
    double L[3];
    if (!reader.ToLattice(x, L))
    {
      return NotANumber(gradient);
    }
    Index c[3];
    double t[3];
    Index lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      const double f = std::floor(L[a]);
      c[a] = static_cast<Index>(f);
      t[a] = L[a] - f;
      lo[a] = c[a] - 1;
      hi[a] = c[a] + 2;
    }
    const bool inside = reader.Inside(lo, hi);
    // The 16 sites of the 4x4x4 block c - 1 .. c + 2 (all the stencils need).
    double s[4][4][4];
    for (int k = 0; k < 4; ++k)
    {
      for (int j = 0; j < 4; ++j)
      {
        for (int i = 0; i < 4; ++i)
        {
          const Index X = lo[0] + i, Y = lo[1] + j, Z = lo[2] + k;
          if ((X & 1) == (Z & 1) && (Y & 1) == (Z & 1))
          {
            s[k][j][i] = reader.Site(X, Y, Z, inside);
          }
        }
      }
    }
    // Cube corners (i, j, k) in {0,1}^3 at block position (i+1, j+1, k+1).
    double corner[2][2][2];
    for (int k = 0; k < 2; ++k)
    {
      for (int j = 0; j < 2; ++j)
      {
        for (int i = 0; i < 2; ++i)
        {
          corner[k][j][i] = this->Corner(s, c, i + 1, j + 1, k + 1);
        }
      }
    }
    // Trilinear in the unit cube (zero weights ignored, see Lerp).
    double e[2][2];
    for (int k = 0; k < 2; ++k)
    {
      for (int j = 0; j < 2; ++j)
      {
        e[k][j] = Lerp(corner[k][j][0], corner[k][j][1], t[0]);
      }
    }
    const double f0 = Lerp(e[0][0], e[0][1], t[1]);
    const double f1 = Lerp(e[1][0], e[1][1], t[1]);
    if (gradient)
    {
      double gL[3];
      gL[2] = f1 - f0;
      gL[1] = Lerp(e[0][1] - e[0][0], e[1][1] - e[1][0], t[2]);
      const double d00 = corner[0][0][1] - corner[0][0][0];
      const double d01 = corner[0][1][1] - corner[0][1][0];
      const double d10 = corner[1][0][1] - corner[1][0][0];
      const double d11 = corner[1][1][1] - corner[1][1][0];
      gL[0] = (1.0 - t[2]) * ((1.0 - t[1]) * d00 + t[1] * d01) +
        t[2] * ((1.0 - t[1]) * d10 + t[1] * d11);
      reader.ToWorldGradient(gL, gradient);
    }
    return Lerp(f0, f1, t[2]);
  }

  /**
   * Farthest sample that gets a non-zero weight: a point of the cube is at
   * most one cube diagonal from a corner it weighs; from a missing corner,
   * a, b are one unit along its axis a and c..f one unit along each other
   * axis, so the farthest are (2 h_a, h_u, h_w) (a, b) and (h_a, 2 h_u, 2 h_w)
   * (c..f) away per axis.
   */
  template <class Reader>
  double SupportRadius(const Reader& reader) const
  {
    const double* h = reader.GetUnit();
    double r2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
    for (int a = 0; a < 3; ++a)
    {
      const int u = (a + 1) % 3, w = (a + 2) % 3;
      const double others = h[u] * h[u] + h[w] * h[w];
      r2 = std::max(r2, 4.0 * h[a] * h[a] + others);
      if (this->CornerSamples == 6)
      {
        r2 = std::max(r2, h[a] * h[a] + 4.0 * others);
      }
    }
    return std::sqrt(r2);
  }

private:
  /** Value of the cube corner at block position (i, j, k) (block origin c - 1). */
  double Corner(const double s[4][4][4], const Index c[3], int i, int j, int k) const
  {
    const int px = static_cast<int>((c[0] - 1 + i) & 1);
    const int py = static_cast<int>((c[1] - 1 + j) & 1);
    const int pz = static_cast<int>((c[2] - 1 + k) & 1);
    if (px == py && py == pz)
    {
      return s[k][j][i];
    }
    // The odd-one-out axis a: its neighbours along a are the sites a, b.
    const int a = (py == pz) ? 0 : ((px == pz) ? 1 : 2);
    int n[3] = { i, j, k };
    int m[3] = { i, j, k };
    n[a] -= 1;
    m[a] += 1;
    const double ab = s[n[2]][n[1]][n[0]] + s[m[2]][m[1]][m[0]];
    if (this->CornerSamples == 2)
    {
      return 0.5 * ab;
    }
    const int u = (a + 1) % 3, w = (a + 2) % 3;
    double cf = 0.0;
    for (int du = -1; du <= 1; du += 2)
    {
      for (int dw = -1; dw <= 1; dw += 2)
      {
        int p[3] = { i, j, k };
        p[u] += du;
        p[w] += dw;
        cf += s[p[2]][p[1]][p[0]];
      }
    }
    return this->WeightAB[a] * ab + this->WeightCF[a] * cf;
  }

  int CornerSamples = 6;
  double WeightAB[3] = { 0.20710678118654752, 0.20710678118654752, 0.20710678118654752 };
  double WeightCF[3] = { 0.14644660940672624, 0.14644660940672624, 0.14644660940672624 };
};

} // namespace thesis
} // namespace bcc

#endif
