/**
 * @file bccReconstructionCosine.h
 * @brief VTK-free cosine-weighted B-spline (CWB) reconstruction on the BCC
 *        lattice (Csebfalvi 2013).
 *
 * B. Csebfalvi, "Cosine-Weighted B-Spline Interpolation: A Fast and
 * High-Quality Reconstruction Scheme for the Body-Centered Cubic Lattice",
 * IEEE TVCG 19(9), 2013: the BCC lattice is the union of two interleaved
 * Cartesian cubic (CC) lattices of cube edge T, the primary sub-lattice (all
 * doubled lattice coordinates even, see bccLattice.h) and the secondary one
 * (all odd). Each sub-lattice is reconstructed on its own with the trilinear
 * B-spline (its cube cells, bcc::PrimaryCell / bcc::SecondaryCell), giving
 * f0 and f1, and the two are blended with a cosine weight:
 *
 *   f(L) = w(L) f0(L) + (1 - w(L)) f1(L),
 *   w(L) = 1/2 + (lambda / 6) (cos(pi X) + cos(pi Y) + cos(pi Z)),
 *
 * with L = (X, Y, Z) the continuous doubled lattice coordinates (cos(pi X) is
 * cos(2 pi x / T) on a true BCC lattice). On a lattice site the three cosines
 * are all +1 (primary) or all -1 (secondary), so for lambda = 1 the weight is
 * the indicator of the sample's own sub-lattice: w = 1 on primary and 0 on
 * secondary sites, and f passes through every sample (f0 and f1 interpolate
 * their own sub-lattice). For 0 <= lambda <= 1 the weight stays in [0, 1], so
 * f is a convex combination of two trilinear reconstructions: it is
 * continuous (C0, the cosine weight is smooth), needs no prefilter and
 * reproduces linear fields exactly (both f0 and f1 do, and the weights sum to
 * one). lambda < 1 trades the interpolation property for smoothing; lambda = 0
 * is the plain average of the two trilinear reconstructions.
 *
 * The definition (trilinear B-splines on both sub-lattices, no prefilter, the
 * cosine weight with parameter lambda in (0, 1], default 1) was
 * cross-checked against the public Voreen-based implementation in
 * Elima85/bccfccraycaster (its "Cosine-Weighted B-spline" BCC reconstruction);
 * this is an independent implementation of the formulas above.
 *
 * A point needs the 8 corners of its primary cube and the 8 corners of its
 * secondary cube: every sample influencing it is closer than the cube
 * diagonal sqrt(sx^2 + sy^2 + (2 sz)^2) (sqrt(3) T on a true BCC lattice).
 * Gradients are the exact derivatives of f inside the cubes,
 *   grad f = w grad f0 + (1 - w) grad f1 + (f0 - f1) grad w.
 */
#ifndef bccReconstructionCosine_h
#define bccReconstructionCosine_h

#include "bccLattice.h"
#include "bccSampleGrid.h"

#include <cmath>
#include <limits>

namespace bcc
{
/**
 * The cosine weight w of the primary reconstruction at continuous doubled
 * lattice coordinates L (see the file comment); fills dw/dL when dw is not
 * null. The cosines are evaluated on the offset from the primary cube's base
 * corner (an even shift, which leaves cos(pi X) unchanged), so the argument
 * stays small and w is exactly 1 (0) on primary (secondary) sites for
 * lambda = 1.
 */
inline double CosineBSplineWeight(const double L[3], double lambda, double dw[3] = nullptr)
{
  const double pi = 3.14159265358979323846;
  const Lattice3 base = PrimaryCell(L);
  double sum = 0.0;
  for (int a = 0; a < 3; ++a)
  {
    const double u = pi * (L[a] - static_cast<double>(base[a])); // in [0, 2 pi)
    sum += std::cos(u);
    if (dw)
    {
      dw[a] = -lambda / 6.0 * pi * std::sin(u);
    }
  }
  return 0.5 + lambda / 6.0 * sum;
}

/**
 * Trilinear B-spline reconstruction of one sub-lattice in its cube with base
 * corner `base` (doubled lattice coordinates, corners base + {0, 2}^3) at L.
 * Reads the samples directly from the buffer when the cube lies inside the
 * volume and through SampleGrid::AtSite (the out-of-domain policy)
 * otherwise. Fills the derivative d f / d L when dL is not null.
 */
template <typename T>
inline double SubLatticeTrilinear(
  const SampleGridOf<T>& grid, const Lattice3& base, const double L[3], double* dL)
{
  double t[3];
  for (int a = 0; a < 3; ++a)
  {
    t[a] = 0.5 * (L[a] - static_cast<double>(base[a])); // in [0, 1)
  }
  double s[2][2][2]; // s[dz][dy][dx]
  const auto ijk = LatticeToIndex(base);
  const Extent& box = grid.Box;
  if (ijk[0] >= box.Lo[0] && ijk[0] < box.Hi[0] && ijk[1] >= box.Lo[1] && ijk[1] < box.Hi[1] &&
    ijk[2] >= box.Lo[2] && ijk[2] + 2 <= box.Hi[2])
  {
    const Index strideJ = box.Dimension(0);
    const Index strideK = 2 * strideJ * box.Dimension(1); // two planes up: same sub-lattice
    const auto* p = grid.Data + box.PointId(ijk[0], ijk[1], ijk[2]);
    for (int dz = 0; dz < 2; ++dz)
    {
      for (int dy = 0; dy < 2; ++dy)
      {
        const auto* row = p + dz * strideK + dy * strideJ;
        s[dz][dy][0] = row[0];
        s[dz][dy][1] = row[1];
      }
    }
  }
  else
  {
    for (int dz = 0; dz < 2; ++dz)
    {
      for (int dy = 0; dy < 2; ++dy)
      {
        for (int dx = 0; dx < 2; ++dx)
        {
          const Lattice3 corner = { base[0] + 2 * dx, base[1] + 2 * dy, base[2] + 2 * dz };
          s[dz][dy][dx] = grid.AtSite(corner);
        }
      }
    }
  }
  // Along x, then y, then z.
  double e[2][2], ex[2][2];
  for (int dz = 0; dz < 2; ++dz)
  {
    for (int dy = 0; dy < 2; ++dy)
    {
      e[dz][dy] = s[dz][dy][0] + t[0] * (s[dz][dy][1] - s[dz][dy][0]);
      ex[dz][dy] = s[dz][dy][1] - s[dz][dy][0];
    }
  }
  const double f0 = e[0][0] + t[1] * (e[0][1] - e[0][0]);
  const double f1 = e[1][0] + t[1] * (e[1][1] - e[1][0]);
  const double value = f0 + t[2] * (f1 - f0);
  if (dL)
  {
    // d/dt per axis, then d t / d L = 1/2.
    const double gx0 = ex[0][0] + t[1] * (ex[0][1] - ex[0][0]);
    const double gx1 = ex[1][0] + t[1] * (ex[1][1] - ex[1][0]);
    const double dx = gx0 + t[2] * (gx1 - gx0);
    const double dy = (e[0][1] - e[0][0]) + t[2] * ((e[1][1] - e[1][0]) - (e[0][1] - e[0][0]));
    const double dz = f1 - f0;
    dL[0] = 0.5 * dx;
    dL[1] = 0.5 * dy;
    dL[2] = 0.5 * dz;
  }
  return value;
}

/**
 * The cosine-weighted trilinear B-spline reconstruction at world position x
 * (Csebfalvi 2013, see the file comment). Returns the value; fills the
 * world-space gradient g when not null. A non-finite position gives NaN.
 */
template <typename T>
inline double CosineBSpline(
  const SampleGridOf<T>& grid, double lambda, const double x[3], double* g)
{
  double L[3];
  grid.Lattice.PositionToLattice(x, L);
  if (!(std::isfinite(L[0]) && std::isfinite(L[1]) && std::isfinite(L[2])))
  {
    if (g)
    {
      g[0] = g[1] = g[2] = std::numeric_limits<double>::quiet_NaN();
    }
    return std::numeric_limits<double>::quiet_NaN();
  }
  double d0[3], d1[3], dw[3];
  const double f0 = SubLatticeTrilinear(grid, PrimaryCell(L), L, g ? d0 : nullptr);
  const double f1 = SubLatticeTrilinear(grid, SecondaryCell(L), L, g ? d1 : nullptr);
  const double w = CosineBSplineWeight(L, lambda, g ? dw : nullptr);
  const double value = w * f0 + (1.0 - w) * f1;
  if (g)
  {
    // d L_a / d x_a: 2 / sx, 2 / sy, 1 / sz (bccLattice.h, PositionToLattice).
    const double scale[3] = { 2.0 / grid.Lattice.Spacing[0], 2.0 / grid.Lattice.Spacing[1],
      1.0 / grid.Lattice.Spacing[2] };
    for (int a = 0; a < 3; ++a)
    {
      g[a] = (w * d0[a] + (1.0 - w) * d1[a] + (f0 - f1) * dw[a]) * scale[a];
    }
  }
  return value;
}

/** Distance beyond which samples do not influence the reconstruction: the
 * diagonal of the sub-lattice cubes, sqrt(sx^2 + sy^2 + (2 sz)^2). */
inline double CosineBSplineSupportRadius(const Geometry& geometry)
{
  const double* s = geometry.Spacing;
  return std::sqrt(s[0] * s[0] + s[1] * s[1] + 4.0 * s[2] * s[2]);
}
}

#endif
