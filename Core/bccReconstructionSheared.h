/**
 * @file bccReconstructionSheared.h
 * @brief VTK-free sheared trilinear reconstruction on the BCC lattice
 *        (Mattausch 2003, thesis sections 3.5 and 3.6).
 *
 * The BCC lattice is a sheared and scaled Cartesian lattice (thesis 3.5,
 * after Theussl et al.). Pick a stack of 2D Cartesian planes of the lattice,
 * the planes perpendicular to axis a (in doubled lattice coordinates
 * L = (X, Y, Z) of bccLattice.h the planes L_a = c, c integer, whose sites
 * have in-plane coordinates of the parity of c and spacing 2). A sheared cubic
 * cell between planes c and c + 1 has four short edges, from a site P of plane
 * c to P + s_u e_u + s_v e_v + e_a (a nearest neighbour, s = +-1 the shear
 * direction per in-plane axis u = (a+1)%3, v = (a+2)%3), and eight long edges
 * of length 2 in the planes. Its corners are
 *   P + 2 du e_u + 2 dv e_v + w (s_u e_u + s_v e_v + e_a),  du, dv, w in {0, 1},
 * and the reconstruction is trilinear in the cell's own coordinates
 * (fu, fv, t): first along the short edges with weights t, 1 - t (t is the
 * distance from plane c in units of the plane spacing), then bilinear.
 *
 * - ShearedTrilinear() evaluates the scheme for any stack axis and any shear
 *   directions, which may differ between cells starting on even and on odd
 *   planes (ShearedCells). Thesis 3.5 uses one direction for all cells;
 *   thesis 3.6 alternates.
 * - AlternatingShearedTrilinear() is thesis 3.6 ("alternative sheared
 *   trilinear interpolation": shear directions alternating per plane) in
 *   index space: the storage indices are read as a Cartesian grid and the
 *   resample location in index
 *   coordinates (i, j, k) is inverse-sheared by the tent offset of eq. 3.4,
 *   o(z) = min(z - floor z, 1 - (z - floor z)) with z = k / 2 (T = 1), i.e.
 *   o = t / 2 above an even plane and (1 - t) / 2 above an odd one
 *   (t = k - floor k); eq. 3.5 maps (i, j, k) to (i - o, j - o, k), where
 *   standard trilinear interpolation on the index grid follows. It equals
 *   ShearedTrilinear() on axis Z with shear +1 for cells above even planes
 *   and -1 above odd planes (ShearedCells::StorageOrder()).
 *
 * Both are continuous (neighbouring cells share their bilinear faces),
 * interpolating, and reproduce linear fields (trilinear interpolation is
 * affine invariant). Gradients are the exact derivatives of the
 * reconstruction inside a cell.
 */
#ifndef bccReconstructionSheared_h
#define bccReconstructionSheared_h

#include "bccLattice.h"
#include "bccSampleGrid.h"

#include <algorithm>
#include <cmath>

namespace bcc
{
/** Stack axis and shear directions of the sheared cubic cells. */
struct ShearedCells
{
  int Axis = 2; ///< the planes L_Axis = const
  /** Shear direction along u = (Axis+1)%3 and v = (Axis+2)%3 for cells whose
   * lower plane is even ([0]) or odd ([1]). */
  int ShearU[2] = { 1, 1 };
  int ShearV[2] = { 1, 1 };

  /**
   * Thesis 3.5: planes most perpendicular to the view direction d (largest
   * |d_a|, ties towards the lower axis), shear directions that make the short
   * cell edges as parallel as possible to the ray, s = sign(d_u d_a) (+1 when
   * d_u = 0), the same for all cells.
   */
  static ShearedCells ForViewDirection(const double d[3])
  {
    ShearedCells cells;
    int a = 0;
    for (int b = 1; b < 3; ++b)
    {
      if (std::abs(d[b]) > std::abs(d[a]))
      {
        a = b;
      }
    }
    cells.Axis = a;
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    const int su = d[u] * d[a] < 0.0 ? -1 : 1;
    const int sv = d[v] * d[a] < 0.0 ? -1 : 1;
    cells.ShearU[0] = cells.ShearU[1] = su;
    cells.ShearV[0] = cells.ShearV[1] = sv;
    return cells;
  }

  /** Thesis 3.6: planes of constant k, shear + above even and - above odd planes. */
  static ShearedCells StorageOrder()
  {
    ShearedCells cells;
    cells.Axis = 2;
    cells.ShearU[0] = cells.ShearV[0] = 1;
    cells.ShearU[1] = cells.ShearV[1] = -1;
    return cells;
  }
};

/**
 * Largest physical distance between a point of a sheared cell and the cell's
 * corners (the longest cell diagonal), over the cells above even and odd
 * planes: the radius beyond which samples do not influence a point.
 */
inline double ShearedCellDiameter(const Geometry& g, const ShearedCells& cells)
{
  const int a = cells.Axis, u = (a + 1) % 3, v = (a + 2) % 3;
  double best = 0.0;
  for (int q = 0; q < 2; ++q)
  {
    for (int corner = 0; corner < 8; ++corner)
    {
      for (int other = 0; other < 8; ++other)
      {
        double d[3];
        const int c[2] = { corner, other };
        double p[2][3];
        for (int n = 0; n < 2; ++n)
        {
          const int du = c[n] & 1, dv = (c[n] >> 1) & 1, w = (c[n] >> 2) & 1;
          p[n][a] = w;
          p[n][u] = 2 * du + cells.ShearU[q] * w;
          p[n][v] = 2 * dv + cells.ShearV[q] * w;
        }
        for (int b = 0; b < 3; ++b)
        {
          d[b] = p[1][b] - p[0][b];
        }
        best = std::max(best, g.Distance2(d));
      }
    }
  }
  return std::sqrt(best);
}

/**
 * Sheared trilinear value (and, when gradL is not null, the gradient with
 * respect to the doubled lattice coordinates) at continuous doubled lattice
 * coordinates L.
 */
template <typename T>
inline double ShearedTrilinear(
  const SampleGridOf<T>& grid, const ShearedCells& cells, const double L[3], double* gradL)
{
  const int a = cells.Axis, u = (a + 1) % 3, v = (a + 2) % 3;
  const double fc = std::floor(L[a]);
  const Index c = static_cast<Index>(fc);
  const int q = Parity(c);
  const double t = L[a] - fc;
  const int su = cells.ShearU[q], sv = cells.ShearV[q];
  // Inverse shear onto plane c, then the 2D cell of that plane.
  const double up = L[u] - su * t, vp = L[v] - sv * t;
  const double fu0 = 2.0 * std::floor(0.5 * (up - q)) + q;
  const double fv0 = 2.0 * std::floor(0.5 * (vp - q)) + q;
  const double fu = 0.5 * (up - fu0), fv = 0.5 * (vp - fv0);
  const Index u0 = static_cast<Index>(fu0), v0 = static_cast<Index>(fv0);

  double s[2][2][2]; // s[w][dv][du]
  for (int w = 0; w < 2; ++w)
  {
    for (int dv = 0; dv < 2; ++dv)
    {
      for (int du = 0; du < 2; ++du)
      {
        Lattice3 site;
        site[a] = c + w;
        site[u] = u0 + 2 * du + su * w;
        site[v] = v0 + 2 * dv + sv * w;
        s[w][dv][du] = grid.AtSite(site);
      }
    }
  }
  // Along the short edges first (thesis 3.5: the values a, b, c, d), then bilinear.
  double e[2][2];
  for (int dv = 0; dv < 2; ++dv)
  {
    for (int du = 0; du < 2; ++du)
    {
      e[dv][du] = (1.0 - t) * s[0][dv][du] + t * s[1][dv][du];
    }
  }
  const double e0 = (1.0 - fu) * e[0][0] + fu * e[0][1];
  const double e1 = (1.0 - fu) * e[1][0] + fu * e[1][1];
  const double value = (1.0 - fv) * e0 + fv * e1;
  if (gradL)
  {
    // d/dfu, d/dfv, d/dt of the trilinear form, then the chain rule through
    // fu = (L_u - su t - u0)/2, fv = (L_v - sv t - v0)/2, t = L_a - c.
    const double dfu = (1.0 - fv) * (e[0][1] - e[0][0]) + fv * (e[1][1] - e[1][0]);
    const double dfv = e1 - e0;
    double dt = 0.0;
    for (int dv = 0; dv < 2; ++dv)
    {
      for (int du = 0; du < 2; ++du)
      {
        const double wuv = (du ? fu : 1.0 - fu) * (dv ? fv : 1.0 - fv);
        dt += wuv * (s[1][dv][du] - s[0][dv][du]);
      }
    }
    gradL[u] = 0.5 * dfu;
    gradL[v] = 0.5 * dfv;
    gradL[a] = dt - 0.5 * su * dfu - 0.5 * sv * dfv;
  }
  return value;
}

/**
 * The constants of the index-space evaluation (thesis 3.6), precomputed once
 * per volume: world -> index scale factors and the sample strides.
 */
struct AlternatingShearedTrilinearSetup
{
  double Origin[3] = { 0.0, 0.0, 0.0 };
  double InvSpacing[3] = { 1.0, 1.0, 2.0 };
  Index Lo[3] = { 0, 0, 0 };
  Index Hi[3] = { -1, -1, -1 }; ///< highest valid lower cell corner (Hi of the box - 1)
  Index StrideJ = 0, StrideK = 0;

  template <typename T>
  void Set(const SampleGridOf<T>& grid)
  {
    for (int a = 0; a < 3; ++a)
    {
      this->Origin[a] = grid.Lattice.Origin[a];
      this->InvSpacing[a] = 1.0 / grid.Lattice.Spacing[a];
      this->Lo[a] = grid.Box.Lo[a];
      this->Hi[a] = grid.Box.Hi[a] - 1;
    }
    this->StrideJ = grid.Box.Dimension(0);
    this->StrideK = this->StrideJ * grid.Box.Dimension(1);
  }
};

/**
 * Thesis 3.6, eq. 3.4/3.5, at world position x. Returns the value; fills the
 * world-space gradient g when not null. Reads the sample buffer directly when
 * the whole cell is inside the volume and goes through SampleGrid::At (the
 * out-of-domain policy) otherwise.
 */
template <typename T>
inline double AlternatingShearedTrilinear(const SampleGridOf<T>& grid,
  const AlternatingShearedTrilinearSetup& setup, const double x[3], double* g)
{
  // Index coordinates: sample (i, j, k) sits at (i + p/2, j + p/2, k).
  const double ic = (x[0] - setup.Origin[0]) * setup.InvSpacing[0];
  const double jc = (x[1] - setup.Origin[1]) * setup.InvSpacing[1];
  const double kc = (x[2] - setup.Origin[2]) * setup.InvSpacing[2];
  const double fk = std::floor(kc);
  const double tz = kc - fk;
  const Index k0 = static_cast<Index>(fk);
  // Eq. 3.4 in plane units: o rises from 0 to 1/2 above even planes and
  // falls back to 0 above odd planes (a tent of period two planes).
  const bool evenPlane = Parity(k0) == 0;
  const double offset = evenPlane ? 0.5 * tz : 0.5 * (1.0 - tz);
  const double slope = evenPlane ? 0.5 : -0.5; // d offset / d k
  // Eq. 3.5: the inverse shear, then trilinear interpolation on the index grid.
  const double ii = ic - offset, jj = jc - offset;
  const double fi = std::floor(ii), fj = std::floor(jj);
  const double tx = ii - fi, ty = jj - fj;
  const Index i0 = static_cast<Index>(fi), j0 = static_cast<Index>(fj);

  double s000, s100, s010, s110, s001, s101, s011, s111;
  if (i0 >= setup.Lo[0] && i0 <= setup.Hi[0] && j0 >= setup.Lo[1] && j0 <= setup.Hi[1] &&
    k0 >= setup.Lo[2] && k0 <= setup.Hi[2])
  {
    const auto* p = grid.Data + (i0 - setup.Lo[0]) + (j0 - setup.Lo[1]) * setup.StrideJ +
      (k0 - setup.Lo[2]) * setup.StrideK;
    const Index sj = setup.StrideJ, sk = setup.StrideK;
    s000 = p[0];
    s100 = p[1];
    s010 = p[sj];
    s110 = p[sj + 1];
    s001 = p[sk];
    s101 = p[sk + 1];
    s011 = p[sk + sj];
    s111 = p[sk + sj + 1];
  }
  else
  {
    s000 = grid.At(i0, j0, k0);
    s100 = grid.At(i0 + 1, j0, k0);
    s010 = grid.At(i0, j0 + 1, k0);
    s110 = grid.At(i0 + 1, j0 + 1, k0);
    s001 = grid.At(i0, j0, k0 + 1);
    s101 = grid.At(i0 + 1, j0, k0 + 1);
    s011 = grid.At(i0, j0 + 1, k0 + 1);
    s111 = grid.At(i0 + 1, j0 + 1, k0 + 1);
  }
  const double a00 = s000 + tx * (s100 - s000);
  const double a10 = s010 + tx * (s110 - s010);
  const double a01 = s001 + tx * (s101 - s001);
  const double a11 = s011 + tx * (s111 - s011);
  const double b0 = a00 + ty * (a10 - a00);
  const double b1 = a01 + ty * (a11 - a01);
  const double value = b0 + tz * (b1 - b0);
  if (g)
  {
    const double ux = 1.0 - tx, uy = 1.0 - ty, uz = 1.0 - tz;
    const double dI = uz * (uy * (s100 - s000) + ty * (s110 - s010)) +
      tz * (uy * (s101 - s001) + ty * (s111 - s011));
    const double dJ = uz * (ux * (s010 - s000) + tx * (s110 - s100)) +
      tz * (ux * (s011 - s001) + tx * (s111 - s101));
    const double dK = b1 - b0;
    // (ii, jj, kk) = (ic - o(kc), jc - o(kc), kc): chain rule, then index -> world.
    g[0] = dI * setup.InvSpacing[0];
    g[1] = dJ * setup.InvSpacing[1];
    g[2] = (dK - slope * (dI + dJ)) * setup.InvSpacing[2];
  }
  return value;
}
}

#endif
