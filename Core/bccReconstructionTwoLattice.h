/**
 * @file bccReconstructionTwoLattice.h
 * @brief VTK-free two-sub-lattice tricubic reconstruction on the BCC lattice:
 *        tensor-product cubic B-splines of scale T on both Cartesian
 *        sub-lattices, with coefficients solved jointly by a regularised
 *        interpolation (a direct cosine-transform solve).
 *
 * Space (Csebfalvi, "An evaluation of prefiltered B-spline reconstruction for
 * quasi-interpolation on the body-centered cubic lattice", IEEE TVCG 16(3),
 * 2010). The BCC lattice is the union of two Cartesian (CC) lattices of cube
 * edge T: the even planes (doubled lattice coordinates (2a, 2b, 2c), thesis
 * storage k = 2c) and the odd planes ((2a+1, 2b+1, 2c+1), k = 2c + 1). On
 * each one sits the tensor-product cubic B-spline of scale T,
 *   K(X) = b3(X0 / 2) b3(X1 / 2) b3(X2 / 2)   (doubled lattice units),
 * and the reconstruction is s(L) = sum over every site m of c_m K(L - m):
 * 4^3 coefficients per sub-lattice, 128 per point. s is C2, piecewise cubic
 * per axis; each sub-lattice part alone reproduces cubic polynomials, so the
 * sum does with coefficients that are half the polynomial's values (any
 * split between the cosets works; this is the one the solver keeps for the
 * linear trend below).
 *
 * Sampled kernel. At the lattice sites K takes the values
 *   same sub-lattice, offset (2a, 2b, 2c), a, b, c in {-1, 0, 1}:
 *     u(a) u(b) u(c), u(0) = 2/3, u(+-1) = 1/6 (27 taps);
 *   other sub-lattice, offset (d0, d1, d2), d in {-3, -1, 1, 3}:
 *     v(d0) v(d1) v(d2), v(+-1) = b3(1/2) = 23/48, v(+-3) = b3(3/2) = 1/48
 *     (64 taps);
 * so the interpolation matrix A is the 91-tap convolution with symbol
 * (w in doubled lattice units)
 *   A(w) = prod_a (2/3 + 1/3 cos 2w_a) + prod_a (23/24 cos w_a + 1/24 cos 3w_a).
 * By Poisson summation A(w) = (1/4) sum over the dual (FCC) lattice of
 * Khat(w + n), Khat = 8 prod sinc^4 >= 0, so A is positive semi-definite with
 * A(0) = 2 (both partitions of unity), but it vanishes at the Brillouin-zone
 * boundary points (pi, 0, 0) and their images (every alias there has a
 * component at a non-zero multiple of pi), quartically: the plain
 * interpolation problem is singular on a finite lattice that holds those
 * frequencies and ill-posed in general (the two coset spaces nearly overlap).
 *
 * The zero is the coset-alternating mode c = (-1)^k (each coset's
 * B-splines reproduce constants, so +1 on the even planes and -1 on the odd
 * ones is the zero function) and smooth modulations of it: the two coset
 * spaces overlap.
 *
 * Regularisation. Instead of A c = g the solver takes (A + lambda R) c = g
 * with the smoothness operator R = H^4, H = (I - M) / 2, M the mean over the
 * 8 nearest neighbours (symbol of R: ((1 - cos w1 cos w2 cos w3) / 2)^4).
 * R is positive semi-definite, equals 1 on the alternating mode and vanishes
 * only at zero frequency, to eighth order (|w|^8 / 256); it annihilates
 * polynomials of degree up to 7. So A + lambda R is positive definite
 * (its smallest eigenvalue lies between lambda / 2 and lambda for
 * lambda <= 0.1), cubic
 * polynomials are still reproduced exactly away from the boundary (their
 * unregularised coefficients, half the polynomial on each coset, satisfy
 * R c = 0), and at the samples the reconstruction is f - lambda R c: a
 * frequency w of the samples comes back scaled by A / (A + lambda R),
 * damped (not amplified) only near the alternating mode. Plain Lavrentiev
 * (R = I) biases every frequency by lambda / 2, so it needs a tiny lambda and
 * a large condition number; R = H^4 keeps the low frequencies and lets the
 * default lambda = 0.03 be large (`python3 -m vtkbcc splines` prints the
 * exact Fourier error kernels per lambda).
 *
 * Boundary: as for the quintic box spline (bccBoxSplinePrefilter.h). The
 * least-squares linear trend l of the samples is taken out; its coefficients
 * on the whole lattice are l / 2 (A sums a linear sequence to twice itself),
 * solved exactly, so linear fields are reproduced everywhere in the sample
 * bounds, regularisation or not. The rest is solved with the mirror
 * extension of bccBoxSplinePrefilter.h (MirrorIntoBox, MirrorWeight): A and
 * R are convolutions with taps symmetric along each axis, so the mirrored
 * A + lambda R is diagonal in the separable cosine basis described there and
 * SolveMirroredConvolution solves it directly (its symbol is at least
 * lambda / 2). ExtrapolateSamples can extend the samples beyond the faces
 * first; TwoLatticeExtrapolationLayers says why the interpolator does not.
 */
#ifndef bccReconstructionTwoLattice_h
#define bccReconstructionTwoLattice_h

#include "bccBoxSplinePrefilter.h"
#include "bccLattice.h"
#include "bccReconstructionCartesian.h"
#include "bccSampleGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace bcc
{
/** One tap of the sampled two-lattice kernel: a lattice offset and K there. */
struct TwoLatticeTap
{
  Lattice3 Offset;
  double Weight;
};

/** The 91 non-zero values of the kernel at the lattice sites (file doc). */
inline const std::array<TwoLatticeTap, 91>& TwoLatticeStencil()
{
  static const std::array<TwoLatticeTap, 91> taps = []()
  {
    std::array<TwoLatticeTap, 91> t{};
    const double u[3] = { 1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0 };                 // offsets -2, 0, 2
    const double v[4] = { 1.0 / 48.0, 23.0 / 48.0, 23.0 / 48.0, 1.0 / 48.0 }; // -3, -1, 1, 3
    int n = 0;
    for (int c = 0; c < 3; ++c)
      for (int b = 0; b < 3; ++b)
        for (int a = 0; a < 3; ++a)
          t[n++] = { { 2 * a - 2, 2 * b - 2, 2 * c - 2 }, u[a] * u[b] * u[c] };
    for (int c = 0; c < 4; ++c)
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a)
          t[n++] = { { 2 * a - 3, 2 * b - 3, 2 * c - 3 }, v[a] * v[b] * v[c] };
    return t;
  }();
  return taps;
}

/** The symbol A(w) of the sampled kernel, w in doubled lattice units (file doc). */
inline double TwoLatticeSymbol(const double w[3])
{
  double same = 1.0, other = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    same *= 2.0 / 3.0 + std::cos(2.0 * w[a]) / 3.0;
    other *= 23.0 / 24.0 * std::cos(w[a]) + std::cos(3.0 * w[a]) / 24.0;
  }
  return same + other;
}

/** Taps of the regulariser's factor H = (I - M) / 2, M the mean of the 8 nearest neighbours. */
inline const std::array<TwoLatticeTap, 9>& TwoLatticeSmoothingStencil()
{
  static const std::array<TwoLatticeTap, 9> taps = []()
  {
    std::array<TwoLatticeTap, 9> t{};
    t[0] = { { 0, 0, 0 }, 0.5 };
    for (int q = 0; q < 8; ++q)
    {
      t[q + 1] = { NearestNeighbourOffsets()[q], -1.0 / 16.0 };
    }
    return t;
  }();
  return taps;
}

/** The power of H in the regulariser R = H^TwoLatticeSmoothingOrder (file doc). */
constexpr int TwoLatticeSmoothingOrder = 4;

/** The symbol of the regulariser R, w in doubled lattice units (file doc). */
inline double TwoLatticeSmoothingSymbol(const double w[3])
{
  const double h = 0.5 * (1.0 - std::cos(w[0]) * std::cos(w[1]) * std::cos(w[2]));
  return std::pow(h, TwoLatticeSmoothingOrder);
}

/**
 * The symbol TwoLatticeSymbol + lambda TwoLatticeSmoothingSymbol of the
 * regularised operator A + lambda R from c_a = cos(w_a), w in doubled
 * lattice units (cos 2w = 2 c^2 - 1, cos 3w = 4 c^3 - 3 c), for
 * SolveMirroredConvolution.
 */
inline double TwoLatticeRegularisedSymbolOfCosines(const double c[3], double lambda)
{
  double same = 1.0, other = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    const double c2 = c[a] * c[a];
    same *= (1.0 + 2.0 * c2) / 3.0;
    other *= c[a] * (20.0 + 4.0 * c2) / 24.0;
  }
  const double h = 0.5 * (1.0 - c[0] * c[1] * c[2]);
  const double h2 = h * h;
  static_assert(TwoLatticeSmoothingOrder == 4, "the regulariser's power is written out");
  return same + other + lambda * h2 * h2;
}

/**
 * The coefficients of samples f on box (point-id order) for the
 * regularisation lambda (file doc): the result's linear trend (whose
 * coefficients are TrendAt / 2) and in c (same layout, any floating-point
 * type; c may be f) the coefficients of the rest, the solution of
 * (A + lambda R) c = f - l by the direct solver of bccBoxSplinePrefilter.h
 * (SolveMirroredConvolution). TwoLatticeExtendedCoefficient gives the
 * coefficient of any site. parallelFor(begin, end, body) must run body(b, e)
 * over disjoint sub-ranges covering [begin, end) (plane or row numbers
 * relative to the box), possibly concurrently. The box needs at least 2
 * samples along each axis, finite samples and lambda > 0 (otherwise nothing
 * is computed and the result says not converged).
 */
template <typename S, typename T, typename ParallelFor>
PrefilterResult SolveTwoLatticeInterpolation(
  const Extent& box, const S* f, T* c, double lambda, const ParallelFor& parallelFor)
{
  PrefilterResult result;
  if (!(lambda > 0.0) || !std::isfinite(lambda) || !RemoveLinearTrend(box, f, c, result, parallelFor))
  {
    return result;
  }
  SolveMirroredConvolution(
    box, c,
    [lambda](const double cosines[3])
    { return TwoLatticeRegularisedSymbolOfCosines(cosines, lambda); },
    parallelFor);
  result.Converged = true;
  return result;
}

/**
 * Layers of extrapolated samples per side (sub-lattice steps) that
 * vtkBCCTwoLatticeBSplineInterpolator solves with (ExtrapolateSamples): none,
 * i.e. the quintic box spline's extension (trend and mirror). A cubic layer
 * helps smooth data at low frequencies but raises the face error near the
 * top of the band, on Marschner-Lobb and on CT, where it also rings
 * (`python3 -m vtkbcc splines` measures the faces and the ringing of this
 * choice).
 */
constexpr Index TwoLatticeExtrapolationLayers = 0;

/**
 * The samples f of box (point-id order) extended by `layers` sub-lattice
 * steps beyond every face (layers indices along x and y, 2 layers planes
 * along z) into `extended` (its box in extendedBox): along each axis in
 * turn (x, then y, then z), every missing sample is the cubic through the 4
 * nearest samples of the same sub-lattice on that line, extrapolated
 * (Lagrange weights). Cubic polynomials are extended exactly, so the solve
 * on the extended box meets the mirror boundary (file doc) only `layers`
 * steps outside the volume (the even mirror of the coefficients bends the
 * reconstruction near the faces, whatever lambda). Returns false, with
 * extended = f and extendedBox = box, when an axis has fewer than 4 samples
 * of a sub-lattice (nx or ny < 4, nz < 8): such volumes are solved as they
 * are. With `trend`, the extension is that of f minus the trend (computed
 * in double before the conversion to T, so a float extension of samples
 * close to their trend keeps their precision).
 */
template <typename S, typename T>
bool ExtrapolateSamples(const Extent& box, const S* f, Index layers, std::vector<T>& extended,
  Extent& extendedBox, const PrefilterResult* trend = nullptr)
{
  // f - trend at a sample (in double before the conversion to T).
  auto sample = [&](Index i, Index j, Index k)
  {
    const double v = static_cast<double>(f[box.PointId(i, j, k)]);
    return static_cast<T>(trend ? v - trend->TrendAt(IndexToLattice(i, j, k)) : v);
  };
  extendedBox = box;
  if (layers <= 0 || box.Dimension(0) < 4 || box.Dimension(1) < 4 || box.Dimension(2) < 8)
  {
    extended.resize(static_cast<size_t>(box.NumberOfSamples()));
    for (Index id = 0; id < box.NumberOfSamples(); ++id)
    {
      const auto ijk = box.PointIndex(id);
      extended[static_cast<size_t>(id)] = sample(ijk[0], ijk[1], ijk[2]);
    }
    return false;
  }
  extendedBox.Lo[0] -= layers;
  extendedBox.Hi[0] += layers;
  extendedBox.Lo[1] -= layers;
  extendedBox.Hi[1] += layers;
  extendedBox.Lo[2] -= 2 * layers;
  extendedBox.Hi[2] += 2 * layers;
  const Extent& e = extendedBox;
  extended.assign(static_cast<size_t>(e.NumberOfSamples()), T(0));
  for (Index k = box.Lo[2]; k <= box.Hi[2]; ++k)
    for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
      for (Index i = box.Lo[0]; i <= box.Hi[0]; ++i)
        extended[static_cast<size_t>(e.PointId(i, j, k))] = sample(i, j, k);
  // Lagrange weights of the nodes 0..3 at -t.
  auto weight = [](int q, Index t)
  {
    double w = 1.0;
    for (int b = 0; b < 4; ++b)
    {
      if (b != q)
      {
        w *= (-static_cast<double>(t) - b) / static_cast<double>(q - b);
      }
    }
    return w;
  };
  // at(i, j, k) of the extended array.
  auto at = [&](Index i, Index j, Index k) -> T&
  { return extended[static_cast<size_t>(e.PointId(i, j, k))]; };
  // x: rows of the volume's planes and rows.
  for (Index k = box.Lo[2]; k <= box.Hi[2]; ++k)
    for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
      for (Index t = 1; t <= layers; ++t)
      {
        double lo = 0.0, hi = 0.0;
        for (int q = 0; q < 4; ++q)
        {
          lo += weight(q, t) * at(box.Lo[0] + q, j, k);
          hi += weight(q, t) * at(box.Hi[0] - q, j, k);
        }
        at(box.Lo[0] - t, j, k) = static_cast<T>(lo);
        at(box.Hi[0] + t, j, k) = static_cast<T>(hi);
      }
  // y: over the x-extended rows.
  for (Index k = box.Lo[2]; k <= box.Hi[2]; ++k)
    for (Index i = e.Lo[0]; i <= e.Hi[0]; ++i)
      for (Index t = 1; t <= layers; ++t)
      {
        double lo = 0.0, hi = 0.0;
        for (int q = 0; q < 4; ++q)
        {
          lo += weight(q, t) * at(i, box.Lo[1] + q, k);
          hi += weight(q, t) * at(i, box.Hi[1] - q, k);
        }
        at(i, box.Lo[1] - t, k) = static_cast<T>(lo);
        at(i, box.Hi[1] + t, k) = static_cast<T>(hi);
      }
  // z: planes of the same parity, 2 apart.
  for (Index j = e.Lo[1]; j <= e.Hi[1]; ++j)
    for (Index i = e.Lo[0]; i <= e.Hi[0]; ++i)
      for (Index parity = 0; parity < 2; ++parity)
      {
        const Index lo = box.Lo[2] + parity, hi = box.Hi[2] - parity;
        for (Index t = 1; t <= layers; ++t)
        {
          double below = 0.0, above = 0.0;
          for (int q = 0; q < 4; ++q)
          {
            below += weight(q, t) * at(i, j, lo + 2 * q);
            above += weight(q, t) * at(i, j, hi - 2 * q);
          }
          at(i, j, lo - 2 * t) = static_cast<T>(below);
          at(i, j, hi + 2 * t) = static_cast<T>(above);
        }
      }
  return true;
}

/**
 * The coefficient of any lattice site: half the trend there plus the mirror
 * extension of c (the output of SolveTwoLatticeInterpolation on box).
 */
template <typename T>
double TwoLatticeExtendedCoefficient(
  const Extent& box, const T* c, const PrefilterResult& result, const Lattice3& L)
{
  return 0.5 * result.TrendAt(L) + static_cast<double>(c[box.PointId(MirrorIntoBox(box, L))]);
}

/**
 * Evaluation of the two-lattice spline from coefficients held as a sample
 * grid (one per lattice site, e.g. the padded extension of the solver's
 * output). Points whose 128 coefficients the grid holds read no clamped
 * value; the grid's policy decides the others.
 */
template <typename T>
class TwoLatticeBSplineOf
{
public:
  void Prepare(const SampleGridOf<T>* coefficients) { this->Coefficients = coefficients; }

  /**
   * The value at continuous doubled lattice coordinates L and, when
   * gradient is not null, its derivative per unit of L.
   */
  double Evaluate(const double L[3], double* gradient) const
  {
    const SampleGridOf<T>& grid = *this->Coefficients;
    double value = 0.0, g[3] = { 0.0, 0.0, 0.0 };
    for (int s = 0; s < 2; ++s)
    {
      // Sub-lattice s: sites 2m + s per axis; taps in units of m.
      AxisTaps taps[3];
      for (int a = 0; a < 3; ++a)
      {
        const double u = SnapToSample(0.5 * (L[a] - s));
        // Bounds far apart: plain floor (the coefficients are padded).
        CubicBSplineTaps(u, -(Index(1) << 40), Index(1) << 40, taps[a]);
      }
      for (int c = 0; c < 4; ++c)
      {
        const Index k = 2 * (taps[2].First + c) + s;
        for (int b = 0; b < 4; ++b)
        {
          const Index j = taps[1].First + b;
          const double wyz = taps[1].W[b] * taps[2].W[c];
          for (int a = 0; a < 4; ++a)
          {
            const double coefficient = grid.At(taps[0].First + a, j, k);
            value += taps[0].W[a] * wyz * coefficient;
            if (gradient)
            {
              g[0] += taps[0].D[a] * wyz * coefficient;
              g[1] += taps[0].W[a] * taps[1].D[b] * taps[2].W[c] * coefficient;
              g[2] += taps[0].W[a] * taps[1].W[b] * taps[2].D[c] * coefficient;
            }
          }
        }
      }
    }
    if (gradient)
    {
      // d/dL = (1/2) d/du.
      for (int a = 0; a < 3; ++a)
      {
        gradient[a] = 0.5 * g[a];
      }
    }
    return value;
  }

private:
  const SampleGridOf<T>* Coefficients = nullptr;
};

/** The evaluator on double coefficients. */
using TwoLatticeBSpline = TwoLatticeBSplineOf<double>;
}

#endif
