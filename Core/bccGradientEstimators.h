/**
 * @file bccGradientEstimators.h
 * @brief VTK-free gradient estimators at the samples of a BCC volume
 *        (thesis section 3.7, Table 3.1).
 *
 * All estimators work in doubled lattice coordinates (bccLattice.h) and give
 * world-unit gradients for any spacing (sx, sy, sz): on a sub-lattice (the
 * primary or secondary CC grid) the neighbour along axis a is 2 e_a away in
 * lattice coordinates, at the world distance h_a = (sx, sy, 2 sz)[a].
 *
 * Boundary: a neighbour outside the volume is never read. A central
 * difference whose far sample is missing becomes the one-sided difference
 * with the sample itself (forward or backward, divided by h_a); with both
 * missing (a single sample along the axis) the component is 0. Every
 * estimator is therefore exact on linear fields at every sample, including
 * the border ones.
 *
 * The estimators take any Grid with SampleGrid's read interface (members Box
 * and Lattice, AtSite(L) returning a double): a bcc::SampleGrid of doubles,
 * or a view of samples of another type that converts on read.
 */
#ifndef bccGradientEstimators_h
#define bccGradientEstimators_h

#include "bccSampleGrid.h"

#include <cmath>

namespace bcc
{
/** World step between sub-lattice neighbours along each axis. */
inline void SubLatticeSteps(const Geometry& g, double h[3])
{
  h[0] = g.Spacing[0];
  h[1] = g.Spacing[1];
  h[2] = 2.0 * g.Spacing[2];
}

inline Lattice3 Offset(const Lattice3& L, int axis, Index by)
{
  Lattice3 r = L;
  r[axis] += by;
  return r;
}

/**
 * Derivative along `axis` from the sub-lattice neighbours of L, central where
 * both exist, one-sided otherwise. adaptive = true selects the adaptive grey
 * level rule (Cohen, Yagel and Kaufman, "Normal estimation in 3D discrete
 * space", The Visual Computer 8(5-6), 1992, as described after Table 3.1 of
 * the thesis): where the sample is a local extremum along the axis (not
 * between its two neighbours, both inclusive), only the neighbour with the
 * larger difference is used (forward on ties).
 */
template <typename Grid>
inline double SubLatticeDifference(
  const Grid& grid, const Lattice3& L, int axis, double h, bool adaptive)
{
  const Lattice3 plus = Offset(L, axis, 2), minus = Offset(L, axis, -2);
  const bool hasPlus = grid.Box.Contains(plus), hasMinus = grid.Box.Contains(minus);
  const double f0 = grid.AtSite(L);
  if (hasPlus && hasMinus)
  {
    const double fp = grid.AtSite(plus), fm = grid.AtSite(minus);
    const double forward = fp - f0, backward = f0 - fm;
    if (adaptive && forward * backward < 0.0)
    {
      return (std::abs(forward) >= std::abs(backward) ? forward : backward) / h;
    }
    return (fp - fm) / (2.0 * h);
  }
  if (hasPlus)
  {
    return (grid.AtSite(plus) - f0) / h;
  }
  if (hasMinus)
  {
    return (f0 - grid.AtSite(minus)) / h;
  }
  return 0.0;
}

/** Central differences 1 (thesis eq. 3.8; Theussl et al. 2001): same sub-lattice. */
template <typename Grid>
inline void CentralDifferences1(const Grid& grid, const Lattice3& L, double g[3])
{
  double h[3];
  SubLatticeSteps(grid.Lattice, h);
  for (int a = 0; a < 3; ++a)
  {
    g[a] = SubLatticeDifference(grid, L, a, h[a], false);
  }
}

/** Adaptive grey level estimation on the same sub-lattice (thesis 3.7). */
template <typename Grid>
inline void AdaptiveGreyLevel(const Grid& grid, const Lattice3& L, double g[3])
{
  double h[3];
  SubLatticeSteps(grid.Lattice, h);
  for (int a = 0; a < 3; ++a)
  {
    g[a] = SubLatticeDifference(grid, L, a, h[a], true);
  }
}

/**
 * Central differences 2 (thesis eq. 3.9-3.10; Theussl et al. 2001): the mean
 * of the central differences along the four edges parallel to each axis of
 * the cube of the other sub-lattice around L (its 8 nearest neighbours,
 * L + (+-1, +-1, +-1)). Edges with a corner outside the volume are left out;
 * when none is left the component is the one of central differences 1.
 */
/**
 * Central differences 2 of a site whose 8 nearest neighbours all lie in the
 * volume, from their values f in NearestNeighbours() order (bccLattice.h;
 * neighbour (dx, dy, dz) at index 4 (dz > 0) + 2 (dy > 0) + (dx > 0)) and the
 * sub-lattice steps h: the same sums, in the same order, as the general
 * CentralDifferences2 below.
 */
inline void CentralDifferences2Interior(const double f[8], const double h[3], double g[3])
{
  for (int a = 0; a < 3; ++a)
  {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    double sum = 0.0;
    for (int su = 0; su <= 1; ++su)
    {
      for (int sv = 0; sv <= 1; ++sv)
      {
        const int edge = (su << u) | (sv << v);
        sum += (f[edge | (1 << a)] - f[edge]) / h[a];
      }
    }
    g[a] = sum / 4;
  }
}

template <typename Grid>
inline void CentralDifferences2(const Grid& grid, const Lattice3& L, double g[3])
{
  double h[3];
  SubLatticeSteps(grid.Lattice, h);
  const std::array<Lattice3, 8> neighbours = NearestNeighbours(L);
  bool interior = true;
  for (const Lattice3& n : neighbours)
  {
    interior = interior && grid.Box.Contains(n);
  }
  if (interior)
  {
    double f[8];
    for (int c = 0; c < 8; ++c)
    {
      f[c] = grid.AtSite(neighbours[c]);
    }
    CentralDifferences2Interior(f, h, g);
    return;
  }
  for (int a = 0; a < 3; ++a)
  {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    double sum = 0.0;
    int edges = 0;
    for (int su = -1; su <= 1; su += 2)
    {
      for (int sv = -1; sv <= 1; sv += 2)
      {
        const Lattice3 mid = Offset(Offset(L, u, su), v, sv);
        const Lattice3 plus = Offset(mid, a, 1), minus = Offset(mid, a, -1);
        if (grid.Box.Contains(plus) && grid.Box.Contains(minus))
        {
          sum += (grid.AtSite(plus) - grid.AtSite(minus)) / h[a];
          ++edges;
        }
      }
    }
    g[a] = edges > 0 ? sum / edges : SubLatticeDifference(grid, L, a, h[a], false);
  }
}

/** Central differences 3 (thesis eq. 3.11): the mean of 1 and 2. */
template <typename Grid>
inline void CentralDifferences3(const Grid& grid, const Lattice3& L, double g[3])
{
  double g1[3], g2[3];
  CentralDifferences1(grid, L, g1);
  CentralDifferences2(grid, L, g2);
  for (int a = 0; a < 3; ++a)
  {
    g[a] = 0.5 * (g1[a] + g2[a]);
  }
}

/**
 * The 3D Sobel operator on the same sub-lattice (27 samples): the derivative
 * kernel (-1, 0, 1) / (2 h) along the axis, smoothed by (1, 2, 1) / 4 along
 * each of the two others (the separable Sobel-Feldman operator). A
 * transverse neighbour outside the volume is replaced by the centre line
 * (the clamp of bccSampleGrid.h); along the axis the rule of
 * SubLatticeDifference applies.
 */
template <typename Grid>
inline void Sobel(const Grid& grid, const Lattice3& L, double g[3])
{
  static const double weights[3] = { 0.25, 0.5, 0.25 };
  double h[3];
  SubLatticeSteps(grid.Lattice, h);
  for (int a = 0; a < 3; ++a)
  {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    double sum = 0.0;
    for (int du = -1; du <= 1; ++du)
    {
      for (int dv = -1; dv <= 1; ++dv)
      {
        Lattice3 line = Offset(L, u, 2 * du);
        if (!grid.Box.Contains(line))
        {
          line = L;
        }
        const Lattice3 lineV = Offset(line, v, 2 * dv);
        if (grid.Box.Contains(lineV))
        {
          line = lineV;
        }
        sum += weights[du + 1] * weights[dv + 1] * SubLatticeDifference(grid, line, a, h[a], false);
      }
    }
    g[a] = sum;
  }
}
}

#endif
