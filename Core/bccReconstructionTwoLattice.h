/**
 * @file bccReconstructionTwoLattice.h
 * @brief VTK-free two-sub-lattice tricubic reconstruction on the BCC lattice:
 *        tensor-product cubic B-splines of scale T on both Cartesian
 *        sub-lattices, with coefficients solved jointly by a regularised
 *        interpolation (conjugate gradients).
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
 * Regularisation (Lavrentiev: A c = g becomes (A + lambda I) c = g). The
 * solution minimises ||A c - g||^2 + lambda c^T A c, i.e. the data misfit
 * plus lambda times the energy of the coefficients seen through the kernel.
 * At frequency w the reproduced samples are g times A / (A + lambda): a
 * relative error lambda / (A + lambda), about lambda / 2 at low frequencies
 * and 1 only in the small neighbourhood of the zeros (|A| < lambda), whose
 * content is damped instead of amplified. The condition number is at most
 * (2 + lambda) / lambda, which sets the conjugate gradient iterations.
 *
 * Boundary: as for the quintic box spline (bccBoxSplinePrefilter.h). The
 * least-squares linear trend l of the samples is taken out; its coefficients
 * on the whole lattice are l / 2 (A sums a linear sequence to twice itself),
 * solved exactly, so linear fields are reproduced everywhere in the sample
 * bounds, regularisation or not. The rest is solved with the mirror
 * extension of bccBoxSplinePrefilter.h (MirrorIntoBox, MirrorWeight): the
 * mirrored A + lambda I is self-adjoint and positive definite in the mirror
 * inner product, so plain conjugate gradients apply (Saad, "Iterative Methods
 * for Sparse Linear Systems", 2nd ed., 2003, alg. 6.18). Every pass over the
 * volume is a loop over planes handed to a caller-supplied parallel-for, and
 * inner products are summed per plane and then in plane order, so the result
 * does not depend on the number of threads.
 */
#ifndef bccReconstructionTwoLattice_h
#define bccReconstructionTwoLattice_h

#include "bccBoxSplinePrefilter.h"
#include "bccLattice.h"
#include "bccReconstructionCartesian.h"
#include "bccSampleGrid.h"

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

/**
 * The coefficients of samples f on box (point-id order) for the
 * regularisation lambda (file doc): the result's linear trend (whose
 * coefficients are TrendAt / 2) and in c (same layout) the coefficients of
 * the rest, solving (A + lambda I) c = f - l by conjugate gradients, started
 * from c = (f - l) / 2, until the relative residual is at most tolerance or
 * maxIterations iterations were done. TwoLatticeExtendedCoefficient gives
 * the coefficient of any site. parallelFor as in SolveBoxSplineInterpolation.
 * The box needs at least 2 samples along each axis and lambda > 0
 * (otherwise nothing is computed and the result says not converged).
 */
template <typename ParallelFor>
PrefilterResult SolveTwoLatticeInterpolation(const Extent& box,
  const double* f,
  double* c,
  double lambda,
  double tolerance,
  int maxIterations,
  const ParallelFor& parallelFor)
{
  const auto& stencil = TwoLatticeStencil();
  const Index nx = box.Dimension(0), ny = box.Dimension(1), nz = box.Dimension(2);
  const size_t n = static_cast<size_t>(box.NumberOfSamples());
  PrefilterResult result;
  if (nx < 2 || ny < 2 || nz < 2 || !(lambda > 0.0) || !FitLinearTrend(box, f, result.Trend))
  {
    return result;
  }
  // Interior sites (every tap inside: 2 indices along x and y, 3 planes
  // along z): direct point-id offsets per plane parity.
  std::array<std::array<Index, 91>, 2> offsets;
  for (int p = 0; p < 2; ++p)
  {
    const Index k = Parity(box.Lo[2]) == p ? box.Lo[2] : box.Lo[2] + 1;
    const Lattice3 base = IndexToLattice(box.Lo[0], box.Lo[1], k);
    for (size_t q = 0; q < stencil.size(); ++q)
    {
      const Lattice3& d = stencil[q].Offset;
      offsets[p][q] =
        box.PointId({ base[0] + d[0], base[1] + d[1], base[2] + d[2] }) - box.PointId(base);
    }
  }
  // out = (A + lambda I) in, with the mirror extension at the boundary.
  auto apply = [&](const double* in, double* out)
  {
    parallelFor(0,
      nz,
      [&](Index kb, Index ke)
      {
        for (Index kr = kb; kr < ke; ++kr)
        {
          const Index k = box.Lo[2] + kr;
          const int parity = Parity(k);
          const bool interiorPlane = kr >= 3 && kr < nz - 3;
          for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
          {
            const bool interiorRow = interiorPlane && j >= box.Lo[1] + 2 && j <= box.Hi[1] - 2;
            for (Index i = box.Lo[0]; i <= box.Hi[0]; ++i)
            {
              const Index id = box.PointId(i, j, k);
              double sum = lambda * in[id];
              if (interiorRow && i >= box.Lo[0] + 2 && i <= box.Hi[0] - 2)
              {
                const Index* o = offsets[parity].data();
                for (size_t q = 0; q < stencil.size(); ++q)
                {
                  sum += stencil[q].Weight * in[id + o[q]];
                }
              }
              else
              {
                const Lattice3 L = IndexToLattice(i, j, k);
                for (const TwoLatticeTap& tap : stencil)
                {
                  const Lattice3 m = { L[0] + tap.Offset[0], L[1] + tap.Offset[1],
                    L[2] + tap.Offset[2] };
                  sum += tap.Weight * in[box.PointId(MirrorIntoBox(box, m))];
                }
              }
              out[id] = sum;
            }
          }
        }
      });
  };
  std::vector<double> planeSums(static_cast<size_t>(nz));
  auto dot = [&](const double* a, const double* b)
  {
    parallelFor(0,
      nz,
      [&](Index kb, Index ke)
      {
        for (Index kr = kb; kr < ke; ++kr)
        {
          const Index k = box.Lo[2] + kr;
          double sum = 0.0;
          for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
          {
            for (Index i = box.Lo[0]; i <= box.Hi[0]; ++i)
            {
              const Index id = box.PointId(i, j, k);
              sum += MirrorWeight(box, IndexToLattice(i, j, k)) * a[id] * b[id];
            }
          }
          planeSums[static_cast<size_t>(kr)] = sum;
        }
      });
    double total = 0.0;
    for (double s : planeSums)
    {
      total += s;
    }
    return total;
  };
  // y = x + beta y (update of the search direction) or y += alpha x.
  auto update = [&](double alpha, const double* x, double beta, double* y)
  {
    parallelFor(0,
      nz,
      [&](Index kb, Index ke)
      {
        const size_t end = static_cast<size_t>(ke * nx * ny);
        for (size_t id = static_cast<size_t>(kb * nx * ny); id < end; ++id)
        {
          y[id] = alpha * x[id] + beta * y[id];
        }
      });
  };

  std::vector<double> r(n), p(n), q(n);
  for (Index id = 0; id < box.NumberOfSamples(); ++id)
  {
    const auto ijk = box.PointIndex(id);
    r[static_cast<size_t>(id)] = f[id] - result.TrendAt(IndexToLattice(ijk[0], ijk[1], ijk[2]));
    c[id] = 0.5 * r[static_cast<size_t>(id)];
  }
  const double norm = std::sqrt(dot(r.data(), r.data()));
  if (norm == 0.0)
  {
    result.Converged = true;
    return result;
  }
  apply(c, q.data());
  update(-1.0, q.data(), 1.0, r.data());
  p = r;
  double rr = dot(r.data(), r.data());
  result.RelativeResidual = std::sqrt(rr) / norm;
  while (!(result.RelativeResidual <= tolerance) && result.Iterations < maxIterations)
  {
    apply(p.data(), q.data());
    const double alpha = rr / dot(p.data(), q.data());
    update(alpha, p.data(), 1.0, c);
    update(-alpha, q.data(), 1.0, r.data());
    ++result.Iterations;
    const double rrNext = dot(r.data(), r.data());
    result.RelativeResidual = std::sqrt(rrNext) / norm;
    if (!std::isfinite(result.RelativeResidual))
    {
      break;
    }
    update(1.0, r.data(), rrNext / rr, p.data());
    rr = rrNext;
  }
  result.Converged = result.RelativeResidual <= tolerance;
  return result;
}

/**
 * The coefficient of any lattice site: half the trend there plus the mirror
 * extension of c (the output of SolveTwoLatticeInterpolation on box).
 */
inline double TwoLatticeExtendedCoefficient(
  const Extent& box, const double* c, const PrefilterResult& result, const Lattice3& L)
{
  return 0.5 * result.TrendAt(L) + c[box.PointId(MirrorIntoBox(box, L))];
}

/**
 * Evaluation of the two-lattice spline from coefficients held as a sample
 * grid (one per lattice site, e.g. the padded extension of the solver's
 * output). Points whose 128 coefficients the grid holds read no clamped
 * value; the grid's policy decides the others.
 */
class TwoLatticeBSpline
{
public:
  void Prepare(const SampleGrid* coefficients) { this->Coefficients = coefficients; }

  /**
   * The value at continuous doubled lattice coordinates L and, when
   * gradient is not null, its derivative per unit of L.
   */
  double Evaluate(const double L[3], double* gradient) const
  {
    const SampleGrid& grid = *this->Coefficients;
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
  const SampleGrid* Coefficients = nullptr;
};
}

#endif
