/**
 * @file bccReconstructionBoxSpline.h
 * @brief VTK-free quintic (8-direction) box spline reconstruction on the BCC
 *        lattice (Entezari, Van De Ville, Moeller, "Practical box splines for
 *        reconstruction on the body centered cubic lattice", IEEE TVCG 14(2),
 *        2008).
 *
 * Kernel. In doubled lattice coordinates L = (X, Y, Z) (bccLattice.h) the
 * nearest-neighbour vectors are the four principal diagonals
 *   xi1 = (1, 1, 1), xi2 = (1, -1, -1), xi3 = (-1, 1, -1), xi4 = (-1, -1, 1)
 * and the quintic box spline of Entezari et al. is the box spline of the
 * direction matrix [xi1 xi1 xi2 xi2 xi3 xi3 xi4 xi4]: C2, piecewise
 * polynomial of degree 8 - 3 = 5, centred (the directions sum to zero),
 * supported on the rhombic dodecahedron |X_a| + |X_b| <= 4 (radius 2T along
 * the axes, sqrt(3) T along the diagonals).
 *
 * Exact evaluation (our construction, from the definition of box splines as
 * convolutions of segment measures, de Boor, Hoellig, Riemenschneider, "Box
 * Splines", 1993, ch. I): with G = [xi1 xi2 xi3] (|det G| = 4, G Z^3 = BCC)
 * and y = G^-1 L = ((X+Y)/2, (X-Z)/2, (Y-Z)/2), the box spline of
 * [xi1 xi1 xi2 xi2 xi3 xi3] is prod_i B(y_i) / 4, where B is the linear
 * B-spline (hat) on [0, 2]; convolving with the doubled segment along
 * xi4 = -G(1, 1, 1) gives
 *   K(L) = 4 M(L) = integral_0^2 B(s) B(y1 + s) B(y2 + s) B(y3 + s) ds.
 * K is normalised so that its BCC shifts sum to one (partition of unity:
 * the integer shifts of B sum to one).
 *
 * Reconstruction. The sites are L_m = G m (m integer), so with coefficients
 * c_m the reconstruction is, by linearity of the integral,
 *   f(L) = sum_m c_m K(L - L_m) = integral_0^2 B(s) g(y + s (1, 1, 1)) ds,
 *   g(u) = sum_m c_m prod_i B(u_i - m_i),
 * where g is the trilinear interpolant of the c_m on the unit cells of the
 * integer grid of m (a sheared grid in space). Along the segment
 * u = y + s (1, 1, 1), s in (0, 2), g is a cubic in s on each of the at most
 * 7 cells the segment crosses, and B is linear on [0, 1] and [1, 2]; so the
 * integrand is a quartic on each of at most 8 pieces and a 3-point
 * Gauss-Legendre rule per piece (exact to degree 5) evaluates f exactly up
 * to rounding, reading the coefficients of the support cell by cell; the
 * derivatives df/dy_i (cubic integrands) likewise. The kernel itself is the
 * case c_m = delta_m0.
 *
 * Prefilter. Without prefilter the samples are the coefficients; the scheme
 * is then approximating (not interpolating) with linear precision. The
 * discrete moments of K are those of the box spline (it reproduces cubics,
 * Strang-Fix order 4): second moment sigma^2 = 2/3 per axis (sum over the 8
 * directions of xi xi^T / 12), odd moments zero by symmetry. Hence for a
 * cubic p, sum_L K(x - L) p(L) = p(x) + (sigma^2 / 2) Laplacian p(x). The
 * quasi-interpolation prefilter
 *   c_L = f_L - (sigma^2 / 2) D f_L,   D f_L = (1/4) sum_n (f_{L+n} - f_L)
 * over the 8 nearest neighbours n (D is exact on cubics) cancels that term,
 * so the quasi-interpolant reproduces cubics: approximation order 4, the
 * full order of the quintic box spline. This is the standard construction
 * of a discrete quasi-interpolant from the kernel's moments (de Boor,
 * Hoellig, Riemenschneider, "Box Splines", 1993, ch. III: the correction by
 * a difference operator of the polynomial part of the box spline's Fourier
 * transform), as applied to box splines on the BCC lattice by Entezari,
 * Mirzargar, Kalantari, "Quasi-interpolation on the body centered cubic
 * lattice", Computer Graphics Forum 28(3), 2009, and to the BCC B-splines by
 * Csebfalvi, IEEE TVCG 16(3), 2010; the weights
 * c_L = (5/3) f_L - (1/12) sum_n f_{L+n} are derived here and verified by
 * the unit tests (cubic reproduction).
 */
#ifndef bccReconstructionBoxSpline_h
#define bccReconstructionBoxSpline_h

#include "bccLattice.h"
#include "bccSampleGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace bcc
{
namespace boxspline
{
/**
 * integral_0^2 B(s) g(y + s (1, 1, 1)) ds for the trilinear interpolant g of
 * coefficients c_m (file doc), and its gradient with respect to y in dy when
 * not null. fetch(n, c) stores in c[e0 + 2 e1 + 4 e2] the coefficient of
 * m = n - (1, 1, 1) + e, the corners of the cell {u : floor(u) = n}, whose
 * trilinear weights are t_i (e_i = 1) and 1 - t_i (e_i = 0), t = u - n.
 */
template <typename Fetch>
double IntegrateAlongDiagonal(const double y[3], const Fetch& fetch, double* dy)
{
  // 3-point Gauss-Legendre on [-1, 1]: nodes 0, +-sqrt(3/5), weights 8/9, 5/9.
  static const double node[3] = { -0.7745966692414834, 0.0, 0.7745966692414834 };
  static const double weight[3] = { 5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0 };
  // u_i = y_i + s enters cell n_i + 1 at s = a_i + h, h = 0, 1 (a_i in (0, 1]).
  Index n[3];
  double a[3];
  for (int i = 0; i < 3; ++i)
  {
    const double fl = std::floor(y[i]);
    n[i] = static_cast<Index>(fl);
    a[i] = 1.0 - (y[i] - fl);
  }
  int order[3] = { 0, 1, 2 }; // axes by increasing a
  if (a[order[1]] < a[order[0]])
  {
    std::swap(order[0], order[1]);
  }
  if (a[order[2]] < a[order[1]])
  {
    std::swap(order[1], order[2]);
    if (a[order[1]] < a[order[0]])
    {
      std::swap(order[0], order[1]);
    }
  }
  // One accumulator per Gauss node: independent sums (shorter dependency chains).
  double value[3] = { 0.0, 0.0, 0.0 }, d0[3] = { 0.0, 0.0, 0.0 }, d1[3] = { 0.0, 0.0, 0.0 },
         d2[3] = { 0.0, 0.0, 0.0 };
  for (int h = 0; h < 2; ++h)
  {
    double previous = 0.0;
    for (int piece = 0; piece < 4; ++piece)
    {
      const double next = piece < 3 ? a[order[piece]] : 1.0;
      if (next > previous)
      {
        double c[8];
        fetch(n, c);
        const double t0 = y[0] - static_cast<double>(n[0]) + h;
        const double t1 = y[1] - static_cast<double>(n[1]) + h;
        const double t2 = y[2] - static_cast<double>(n[2]) + h;
        const double half = 0.5 * (next - previous), mid = 0.5 * (next + previous);
        for (int q = 0; q < 3; ++q)
        {
          const double s = mid + half * node[q]; // s - h
          const double w = half * weight[q] * (h == 0 ? s : 1.0 - s); // times B(s + h)
          const double u0 = t0 + s, u1 = t1 + s, u2 = t2 + s;
          const double x00 = c[0] + u0 * (c[1] - c[0]), x10 = c[2] + u0 * (c[3] - c[2]);
          const double x01 = c[4] + u0 * (c[5] - c[4]), x11 = c[6] + u0 * (c[7] - c[6]);
          const double v0 = x00 + u1 * (x10 - x00), v1 = x01 + u1 * (x11 - x01);
          value[q] += w * (v0 + u2 * (v1 - v0));
          if (dy)
          {
            const double e00 = c[1] - c[0], e10 = c[3] - c[2], e01 = c[5] - c[4],
                         e11 = c[7] - c[6];
            const double f0 = e00 + u1 * (e10 - e00), f1 = e01 + u1 * (e11 - e01);
            d0[q] += w * (f0 + u2 * (f1 - f0));
            const double g0 = x10 - x00, g1 = x11 - x01;
            d1[q] += w * (g0 + u2 * (g1 - g0));
            d2[q] += w * (v1 - v0);
          }
        }
      }
      if (piece < 3)
      {
        ++n[order[piece]];
      }
      previous = next;
    }
  }
  if (dy)
  {
    dy[0] = d0[0] + d0[1] + d0[2];
    dy[1] = d1[0] + d1[1] + d1[2];
    dy[2] = d2[0] + d2[1] + d2[2];
  }
  return value[0] + value[1] + value[2];
}

/** y = G^-1 L (file doc): the lattice sites are the integer y. */
inline void LatticeToDiagonalCoordinates(const double L[3], double y[3])
{
  y[0] = 0.5 * (L[0] + L[1]);
  y[1] = 0.5 * (L[0] - L[2]);
  y[2] = 0.5 * (L[1] - L[2]);
}

/** dF/dL from dF/dy, y = ((X+Y)/2, (X-Z)/2, (Y-Z)/2). */
inline void DiagonalToLatticeGradient(const double dy[3], double gradL[3])
{
  gradL[0] = 0.5 * (dy[0] + dy[1]);
  gradL[1] = 0.5 * (dy[0] + dy[2]);
  gradL[2] = -0.5 * (dy[1] + dy[2]);
}

/** The lattice site G m, m = (m1, m2, m3) (file doc). */
inline Lattice3 DiagonalToLattice(Index m1, Index m2, Index m3)
{
  return { m1 + m2 - m3, m1 - m2 + m3, m1 - m2 - m3 };
}
}

/**
 * The quintic box spline kernel K (shifts on the BCC lattice sum to one) at
 * doubled lattice offset L; dK/dL in grad when not null.
 */
inline double QuinticBoxSplineKernel(const double L[3], double* grad)
{
  double y[3], dy[3];
  boxspline::LatticeToDiagonalCoordinates(L, y);
  // The coefficients are delta_m0: only the cells with n in {0, 1}^3 have it
  // as a corner (e = 1 - n).
  const double value = boxspline::IntegrateAlongDiagonal(
    y,
    [](const Index n[3], double c[8]) {
      std::fill(c, c + 8, 0.0);
      if (n[0] >= 0 && n[0] <= 1 && n[1] >= 0 && n[1] <= 1 && n[2] >= 0 && n[2] <= 1)
      {
        c[(1 - n[0]) + 2 * (1 - n[1]) + 4 * (1 - n[2])] = 1.0;
      }
    },
    grad ? dy : nullptr);
  if (grad)
  {
    boxspline::DiagonalToLatticeGradient(dy, grad);
  }
  return value;
}

/** Half-width of the kernel's support in doubled lattice units (|X_a| + |X_b| < 4). */
constexpr double QuinticBoxSplineSupport = 4.0;

/** Second moment of the kernel per axis, doubled lattice units (see the file doc). */
constexpr double QuinticBoxSplineSecondMoment = 2.0 / 3.0;

/**
 * The quintic box spline reconstruction of a sample grid, with or without
 * the quasi-interpolation prefilter.
 *
 * The grid holds the samples (or, without the prefilter, any coefficients,
 * e.g. those of a global prefilter on a padded box) stored as T; the
 * evaluation is in double. Coefficients of sites whose 8 nearest neighbours
 * all lie in the volume are precomputed, in T (they do not depend on the
 * out-of-domain policy); the others are computed on the fly from
 * SampleGridOf::At, so the policy applies and may change between
 * evaluations.
 */
template <typename T>
class QuinticBoxSplineOf
{
public:
  /** Precomputes the coefficients; grid must outlive this object's use. */
  void Prepare(const SampleGridOf<T>* grid, bool quasiInterpolation)
  {
    this->Grid = grid;
    this->QuasiInterpolation = quasiInterpolation;
    const Extent& box = grid->Box;
    this->Core = box;
    this->Coefficients.clear();
    if (!quasiInterpolation)
    {
      this->ComputeCornerOffsets(box);
      return;
    }
    // Sites with all neighbours inside (neighbour planes k +- 1, i and j
    // within +- 1 of the site's own).
    for (int a = 0; a < 3; ++a)
    {
      this->Core.Lo[a] = box.Lo[a] + 1;
      this->Core.Hi[a] = box.Hi[a] - 1;
    }
    this->ComputeCornerOffsets(this->Core);
    if (this->Core.IsEmpty())
    {
      return;
    }
    this->Coefficients.resize(static_cast<size_t>(this->Core.NumberOfSamples()));
    for (Index k = this->Core.Lo[2]; k <= this->Core.Hi[2]; ++k)
    {
      for (Index j = this->Core.Lo[1]; j <= this->Core.Hi[1]; ++j)
      {
        for (Index i = this->Core.Lo[0]; i <= this->Core.Hi[0]; ++i)
        {
          this->Coefficients[static_cast<size_t>(this->Core.PointId(i, j, k))] =
            static_cast<T>(this->Prefiltered(IndexToLattice(i, j, k)));
        }
      }
    }
  }

  bool GetQuasiInterpolation() const { return this->QuasiInterpolation; }

  /** Coefficient of a lattice site (the prefiltered, policy-extended samples). */
  double Coefficient(const Lattice3& L) const
  {
    if (!this->QuasiInterpolation)
    {
      return this->Grid->AtSite(L);
    }
    const auto ijk = LatticeToIndex(L);
    if (this->Core.ContainsIndex(ijk[0], ijk[1], ijk[2]))
    {
      return static_cast<double>(
        this->Coefficients[static_cast<size_t>(this->Core.PointId(ijk[0], ijk[1], ijk[2]))]);
    }
    return this->Prefiltered(L);
  }

  /**
   * Value at continuous doubled lattice coordinates L; dValue/dL in gradL
   * when not null. NaN (value and gradient) for a non-finite L or one beyond
   * 2^52 lattice units.
   */
  double Evaluate(const double L[3], double* gradL) const
  {
    if (!(std::abs(L[0]) < MaximumCoordinate && std::abs(L[1]) < MaximumCoordinate &&
          std::abs(L[2]) < MaximumCoordinate))
    {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      if (gradL)
      {
        gradL[0] = gradL[1] = gradL[2] = nan;
      }
      return nan;
    }
    double y[3], dy[3];
    boxspline::LatticeToDiagonalCoordinates(L, y);
    const Extent& stored = this->QuasiInterpolation ? this->Core : this->Grid->Box;
    const T* data = this->QuasiInterpolation ? this->Coefficients.data() : this->Grid->Data;
    const double value = boxspline::IntegrateAlongDiagonal(
      y,
      [&](const Index n[3], double c[8]) {
        const Lattice3 base = boxspline::DiagonalToLattice(n[0] - 1, n[1] - 1, n[2] - 1);
        const auto ijk = LatticeToIndex(base);
        if (this->DirectCells.ContainsIndex(ijk[0], ijk[1], ijk[2]))
        {
          // Every corner is stored: read them directly.
          const T* corner = data + stored.PointId(ijk[0], ijk[1], ijk[2]);
          const Index* offset = this->CornerOffsets[Parity(base[2])];
          for (int e = 0; e < 8; ++e)
          {
            c[e] = static_cast<double>(corner[offset[e]]);
          }
          return;
        }
        this->CellCoefficients(n, c);
      },
      gradL ? dy : nullptr);
    if (gradL)
    {
      boxspline::DiagonalToLatticeGradient(dy, gradL);
    }
    return value;
  }

private:
  /** Beyond this |L| component no fractional position is representable (2^52). */
  static constexpr double MaximumCoordinate = 4503599627370496.0;

  /**
   * CornerOffsets[p][e]: point-id offset in `box` from the site G m (of plane
   * parity p) to the site G (m + e), e = (e & 1, (e >> 1) & 1, e >> 2);
   * DirectCells: the sites G m whose 8 corners all lie in `box`.
   */
  void ComputeCornerOffsets(const Extent& box)
  {
    // From the site (i, j, k) of G m the corners G (m + e) are at index
    // offsets in [-1, 1] x [-1, 1] x [-2, 1] (the offsets below).
    this->DirectCells = box;
    this->DirectCells.Lo[0] += 1;
    this->DirectCells.Hi[0] -= 1;
    this->DirectCells.Lo[1] += 1;
    this->DirectCells.Hi[1] -= 1;
    this->DirectCells.Lo[2] += 2;
    this->DirectCells.Hi[2] -= 1;
    for (int p = 0; p < 2; ++p)
    {
      const Lattice3 base = { p, p, p };
      for (int e = 0; e < 8; ++e)
      {
        const Lattice3 d = boxspline::DiagonalToLattice(e & 1, (e >> 1) & 1, (e >> 2) & 1);
        const Lattice3 corner = { base[0] + d[0], base[1] + d[1], base[2] + d[2] };
        this->CornerOffsets[p][e] = box.PointId(corner) - box.PointId(base);
      }
    }
  }

  /** The coefficients of the corners G (n - (1, 1, 1) + e) of a cell (IntegrateAlongDiagonal). */
  void CellCoefficients(const Index n[3], double c[8]) const
  {
    for (int e = 0; e < 8; ++e)
    {
      c[e] = this->Coefficient(boxspline::DiagonalToLattice(
        n[0] - 1 + (e & 1), n[1] - 1 + ((e >> 1) & 1), n[2] - 1 + ((e >> 2) & 1)));
    }
  }

  double Prefiltered(const Lattice3& L) const
  {
    // c = f - (sigma^2 / 2) (1/4) sum_n (f_n - f) = (1 + 8 w) f - w sum_n f_n,
    // w = sigma^2 / 8 = 1/12 (file doc).
    const double w = QuinticBoxSplineSecondMoment / 8.0;
    double sum = 0.0;
    for (const Lattice3& n : NearestNeighbours(L))
    {
      sum += this->Grid->AtSite(n);
    }
    return (1.0 + 8.0 * w) * this->Grid->AtSite(L) - w * sum;
  }

  const SampleGridOf<T>* Grid = nullptr;
  bool QuasiInterpolation = false;
  Extent Core;
  std::vector<T> Coefficients;
  Index CornerOffsets[2][8] = { { 0 } };
  Extent DirectCells;
};

/** The reconstruction of double samples. */
using QuinticBoxSpline = QuinticBoxSplineOf<double>;
}

#endif
