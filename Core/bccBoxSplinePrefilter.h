/**
 * @file bccBoxSplinePrefilter.h
 * @brief VTK-free interpolation prefilter of the quintic box spline on the
 *        BCC lattice: the coefficients c with sum_m c_m K(L_j - L_m) = f_j
 *        at every sample L_j (generalized interpolation).
 *
 * Entezari, Van De Ville, Moeller, "Practical box splines for reconstruction
 * on the body centered cubic lattice", IEEE TVCG 14(2), 2008, pair the
 * quintic box spline with the discrete filter that makes it interpolating
 * (generalized interpolation in the sense of Unser, "Splines: a perfect fit
 * for signal and image processing", IEEE Signal Processing Magazine, 1999).
 *
 * Stencil. The kernel K of bccReconstructionBoxSpline.h vanishes on the
 * boundary of its support |X_a| + |X_b| < 4 (doubled lattice units; it is
 * C2), so among the lattice sites only the centre, the 8 nearest neighbours
 * (+-1, +-1, +-1) and the 6 second neighbours (+-2, 0, 0), ... carry a
 * non-zero value: 2/5, 1/20 and 1/30 (evaluated with the exact kernel here,
 * checked against these values and against zero at every other site by the
 * unit tests). The sampled kernel is the symmetric 15-point convolution A,
 * with symbol (w the frequency in doubled lattice units)
 *   A(w) = 2/5 + 2/5 cos w1 cos w2 cos w3 + 1/15 (cos 2w1 + cos 2w2 + cos 2w3),
 * which lies in [1/5, 1] (the unit tests evaluate it on a frequency grid):
 * A is positive definite with condition number at most 5.
 *
 * Boundary. The samples are split into their least-squares linear trend
 * l and the rest, f = l + g. The box spline reproduces linear functions
 * (Entezari et al.; see bccReconstructionBoxSpline.h), and its sampled
 * kernel sums l to itself, so the coefficients of l on the whole lattice are
 * l's values at the sites; only g is prefiltered, and its coefficients
 * beyond the volume are the mirror extension of those inside
 * (ExtendedCoefficient): so linear fields are reproduced everywhere, and
 * the mirror's effect on other fields decays geometrically into the volume.
 * The mirror is the reflection across the outermost sample planes of the box,
 * X = 2 Lo_x and X = 2 Hi_x + 1 (and likewise Y), Z = Lo_z and Z = Hi_z.
 * These reflections map the BCC lattice onto itself, so the extension is
 * defined for every site (MirrorIntoBox), and the equations are solved for
 * the coefficients of the volume's own sites: the interpolation conditions
 * hold at every sample, boundary ones included. The mirrored operator is the
 * restriction of a convolution on the periodic lattice (period: twice the
 * box) to the mirror-symmetric sequences, hence self-adjoint in the inner
 * product that weights each site by its number of images on that period
 * (1/2 per axis for sites on a mirror plane; MirrorWeight), with eigenvalues
 * among the symbol's values: the conjugate gradient method applies in that
 * inner product.
 *
 * Solver. Preconditioned conjugate gradients (Saad, "Iterative Methods for
 * Sparse Linear Systems", 2nd ed., 2003, alg. 9.1), started from and
 * preconditioned by the quasi-interpolation prefilter Q of
 * bccReconstructionBoxSpline.h, c = 5/3 f - 1/12 sum of the 8 nearest
 * neighbours, whose symbol 5/3 - 2/3 cos w1 cos w2 cos w3 lies in [1, 7/3]
 * (Q is positive and mirror-symmetric too). Q A has condition number 3, so
 * the residual shrinks by about (sqrt 3 - 1) / (sqrt 3 + 1) = 0.27 per
 * iteration. Every pass over the volume is a loop over planes handed to a
 * caller-supplied parallel-for; the inner products are summed per plane and
 * then in plane order, so the result does not depend on the number of
 * threads.
 */
#ifndef bccBoxSplinePrefilter_h
#define bccBoxSplinePrefilter_h

#include "bccLattice.h"
#include "bccReconstructionBoxSpline.h"

#include <array>
#include <cmath>
#include <vector>

namespace bcc
{
/** The values of the quintic box spline kernel at the lattice sites (file doc). */
struct BoxSplineInterpolationStencil
{
  double Centre;  ///< K(0, 0, 0)
  double Nearest; ///< K(+-1, +-1, +-1)
  double Second;  ///< K(+-2, 0, 0) and permutations

  /** Evaluates them with the exact kernel. */
  static BoxSplineInterpolationStencil Compute()
  {
    const double centre[3] = { 0.0, 0.0, 0.0 };
    const double nearest[3] = { 1.0, 1.0, 1.0 };
    const double second[3] = { 2.0, 0.0, 0.0 };
    return { QuinticBoxSplineKernel(centre, nullptr),
      QuinticBoxSplineKernel(nearest, nullptr),
      QuinticBoxSplineKernel(second, nullptr) };
  }

  /** The symbol (discrete Fourier transform) at frequency w, doubled lattice units. */
  double Symbol(const double w[3]) const
  {
    return this->Centre + 8.0 * this->Nearest * std::cos(w[0]) * std::cos(w[1]) * std::cos(w[2]) +
      2.0 * this->Second * (std::cos(2.0 * w[0]) + std::cos(2.0 * w[1]) + std::cos(2.0 * w[2]));
  }
};

/** Offsets (doubled lattice units) of the 6 second neighbours. */
inline const std::array<Lattice3, 6>& SecondNeighbourOffsets()
{
  static const std::array<Lattice3, 6> offsets = {
    { { 2, 0, 0 }, { -2, 0, 0 }, { 0, 2, 0 }, { 0, -2, 0 }, { 0, 0, 2 }, { 0, 0, -2 } }
  };
  return offsets;
}

/** Offsets (doubled lattice units) of the 8 nearest neighbours. */
inline const std::array<Lattice3, 8>& NearestNeighbourOffsets()
{
  static const std::array<Lattice3, 8> offsets = { { { 1, 1, 1 },
    { 1, 1, -1 },
    { 1, -1, 1 },
    { 1, -1, -1 },
    { -1, 1, 1 },
    { -1, 1, -1 },
    { -1, -1, 1 },
    { -1, -1, -1 } } };
  return offsets;
}

/**
 * The site of a box whose coefficient the mirror extension (file doc) gives
 * to site L. The box needs at least two planes (Dimension(2) >= 2).
 */
inline Lattice3 MirrorIntoBox(const Extent& box, const Lattice3& L)
{
  Lattice3 r;
  for (int a = 0; a < 3; ++a)
  {
    const Index lo = box.LatticeLo(a), width = box.LatticeHi(a) - lo;
    const Index period = 2 * width;
    Index u = (L[a] - lo) % period;
    if (u < 0)
    {
      u += period;
    }
    r[a] = lo + (u > width ? period - u : u);
  }
  return r;
}

/** Weight of a site in the inner product of the mirrored operators (file doc). */
inline double MirrorWeight(const Extent& box, const Lattice3& L)
{
  double w = 1.0;
  for (int a = 0; a < 3; ++a)
  {
    if (L[a] == box.LatticeLo(a) || L[a] == box.LatticeHi(a))
    {
      w *= 0.5;
    }
  }
  return w;
}

/** Outcome of SolveBoxSplineInterpolation. */
struct PrefilterResult
{
  bool Converged = false;
  int Iterations = 0;
  double RelativeResidual = 0.0; ///< ||g - A c|| / ||g|| in the mirror inner product
  /** The linear trend l(L) = Trend[0] L0 + Trend[1] L1 + Trend[2] L2 + Trend[3]. */
  double Trend[4] = { 0.0, 0.0, 0.0, 0.0 };

  /** The trend at site L. */
  double TrendAt(const Lattice3& L) const
  {
    return this->Trend[0] * static_cast<double>(L[0]) + this->Trend[1] * static_cast<double>(L[1]) +
      this->Trend[2] * static_cast<double>(L[2]) + this->Trend[3];
  }
};

/**
 * The least-squares linear function of the samples f on box (point-id
 * order), in doubled lattice coordinates, into trend (file doc). The box
 * needs at least 2 samples along each axis (otherwise the fit is not
 * unique and false is returned).
 */
inline bool FitLinearTrend(const Extent& box, const double* f, double trend[4])
{
  // Normal equations in coordinates centred on the box (conditioning).
  const double centre[3] = { 0.5 * (box.LatticeLo(0) + box.LatticeHi(0)),
    0.5 * (box.LatticeLo(1) + box.LatticeHi(1)),
    0.5 * (box.LatticeLo(2) + box.LatticeHi(2)) };
  double m[4][5] = { { 0.0 } };
  for (Index id = 0; id < box.NumberOfSamples(); ++id)
  {
    const auto ijk = box.PointIndex(id);
    const Lattice3 L = IndexToLattice(ijk[0], ijk[1], ijk[2]);
    const double b[4] = { L[0] - centre[0], L[1] - centre[1], L[2] - centre[2], 1.0 };
    for (int r = 0; r < 4; ++r)
    {
      for (int q = 0; q < 4; ++q)
      {
        m[r][q] += b[r] * b[q];
      }
      m[r][4] += b[r] * f[id];
    }
  }
  // Gaussian elimination with partial pivoting.
  for (int col = 0; col < 4; ++col)
  {
    int pivot = col;
    for (int r = col + 1; r < 4; ++r)
    {
      if (std::abs(m[r][col]) > std::abs(m[pivot][col]))
      {
        pivot = r;
      }
    }
    if (!(std::abs(m[pivot][col]) > 1e-9 * static_cast<double>(box.NumberOfSamples())))
    {
      return false;
    }
    std::swap(m[col], m[pivot]);
    for (int r = 0; r < 4; ++r)
    {
      if (r != col)
      {
        const double factor = m[r][col] / m[col][col];
        for (int q = col; q < 5; ++q)
        {
          m[r][q] -= factor * m[col][q];
        }
      }
    }
  }
  for (int q = 0; q < 3; ++q)
  {
    trend[q] = m[q][4] / m[q][q];
  }
  trend[3] = m[3][4] / m[3][3] - trend[0] * centre[0] - trend[1] * centre[1] - trend[2] * centre[2];
  return true;
}

/**
 * The interpolation coefficients of samples f on box (point-id order, file
 * doc): the result's linear trend, and in c (same layout, NumberOfSamples
 * values) the coefficients of the rest, iterating until its relative
 * residual is at most tolerance or maxIterations iterations were done.
 * ExtendedCoefficient gives the coefficient of any site. parallelFor(begin,
 * end, body) must run body(b, e) over disjoint sub-ranges covering the
 * planes [begin, end) (relative plane numbers 0 .. Dimension(2) - 1),
 * possibly concurrently. A linear f needs no iteration (c is zero up to
 * rounding). The box needs at least 2 samples along each axis (otherwise
 * nothing is computed and the result says not converged).
 */
template <typename ParallelFor>
PrefilterResult SolveBoxSplineInterpolation(const Extent& box,
  const double* f,
  double* c,
  double tolerance,
  int maxIterations,
  const ParallelFor& parallelFor)
{
  const BoxSplineInterpolationStencil stencil = BoxSplineInterpolationStencil::Compute();
  const Index nx = box.Dimension(0), ny = box.Dimension(1), nz = box.Dimension(2);
  const size_t n = static_cast<size_t>(box.NumberOfSamples());
  // Interior sites (every stencil neighbour inside): direct point-id offsets
  // per plane parity.
  Index nearestOffset[2][8], secondOffset[2][6];
  for (int p = 0; p < 2; ++p)
  {
    // Any site of plane parity p (the point-id offsets are linear in the index).
    const Index k = Parity(box.Lo[2]) == p ? box.Lo[2] : box.Lo[2] + 1;
    const Lattice3 base = IndexToLattice(box.Lo[0], box.Lo[1], k);
    for (int q = 0; q < 8; ++q)
    {
      const Lattice3& d = NearestNeighbourOffsets()[q];
      nearestOffset[p][q] =
        box.PointId({ base[0] + d[0], base[1] + d[1], base[2] + d[2] }) - box.PointId(base);
    }
    for (int q = 0; q < 6; ++q)
    {
      const Lattice3& d = SecondNeighbourOffsets()[q];
      secondOffset[p][q] =
        box.PointId({ base[0] + d[0], base[1] + d[1], base[2] + d[2] }) - box.PointId(base);
    }
  }
  // out = (centre I + nearest N + second S) in; S is skipped when second = 0.
  auto apply = [&](const double* in, double* out, double centre, double nearest, double second)
  {
    parallelFor(0,
      nz,
      [&](Index kb, Index ke)
      {
        for (Index kr = kb; kr < ke; ++kr)
        {
          const Index k = box.Lo[2] + kr;
          const int parity = Parity(k);
          const bool interiorPlane = kr >= 2 && kr < nz - 2;
          for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
          {
            const bool interiorRow = interiorPlane && j > box.Lo[1] && j < box.Hi[1];
            for (Index i = box.Lo[0]; i <= box.Hi[0]; ++i)
            {
              const Index id = box.PointId(i, j, k);
              double sumNearest = 0.0, sumSecond = 0.0;
              if (interiorRow && i > box.Lo[0] && i < box.Hi[0])
              {
                for (int q = 0; q < 8; ++q)
                {
                  sumNearest += in[id + nearestOffset[parity][q]];
                }
                if (second != 0.0)
                {
                  for (int q = 0; q < 6; ++q)
                  {
                    sumSecond += in[id + secondOffset[parity][q]];
                  }
                }
              }
              else
              {
                const Lattice3 L = IndexToLattice(i, j, k);
                for (const Lattice3& d : NearestNeighbourOffsets())
                {
                  const Lattice3 n = { L[0] + d[0], L[1] + d[1], L[2] + d[2] };
                  sumNearest += in[box.PointId(MirrorIntoBox(box, n))];
                }
                if (second != 0.0)
                {
                  for (const Lattice3& d : SecondNeighbourOffsets())
                  {
                    const Lattice3 n = { L[0] + d[0], L[1] + d[1], L[2] + d[2] };
                    sumSecond += in[box.PointId(MirrorIntoBox(box, n))];
                  }
                }
              }
              out[id] = centre * in[id] + nearest * sumNearest + second * sumSecond;
            }
          }
        }
      });
  };
  // Mirror inner product, summed per plane then in plane order.
  std::vector<double> planeSums(static_cast<size_t>(nz));
  auto dot = [&](const double* u, const double* v)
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
              sum += MirrorWeight(box, IndexToLattice(i, j, k)) * u[id] * v[id];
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
  // The quasi-interpolation filter (bccReconstructionBoxSpline.h).
  const double qw = QuinticBoxSplineSecondMoment / 8.0;
  auto precondition = [&](const double* in, double* out)
  { apply(in, out, 1.0 + 8.0 * qw, -qw, 0.0); };
  auto axpy = [&](double alpha, const double* x, double* y)
  {
    parallelFor(0,
      nz,
      [&](Index kb, Index ke)
      {
        const size_t end = static_cast<size_t>(ke * nx * ny);
        for (size_t id = static_cast<size_t>(kb * nx * ny); id < end; ++id)
        {
          y[id] += alpha * x[id];
        }
      });
  };

  PrefilterResult result;
  if (nx < 2 || ny < 2 || nz < 2 || !FitLinearTrend(box, f, result.Trend))
  {
    return result;
  }
  std::vector<double> g(n), r(n), z(n), p(n), q(n);
  for (Index id = 0; id < box.NumberOfSamples(); ++id)
  {
    const auto ijk = box.PointIndex(id);
    g[static_cast<size_t>(id)] = f[id] - result.TrendAt(IndexToLattice(ijk[0], ijk[1], ijk[2]));
  }
  const double norm = std::sqrt(dot(g.data(), g.data()));
  precondition(g.data(), c);
  if (norm == 0.0)
  {
    result.Converged = true;
    return result;
  }
  apply(c, q.data(), stencil.Centre, stencil.Nearest, stencil.Second);
  for (size_t id = 0; id < n; ++id)
  {
    r[id] = g[id] - q[id];
  }
  precondition(r.data(), z.data());
  p = z;
  double rz = dot(r.data(), z.data());
  result.RelativeResidual = std::sqrt(dot(r.data(), r.data())) / norm;
  while (!(result.RelativeResidual <= tolerance) && result.Iterations < maxIterations)
  {
    apply(p.data(), q.data(), stencil.Centre, stencil.Nearest, stencil.Second);
    const double alpha = rz / dot(p.data(), q.data());
    axpy(alpha, p.data(), c);
    axpy(-alpha, q.data(), r.data());
    ++result.Iterations;
    result.RelativeResidual = std::sqrt(dot(r.data(), r.data())) / norm;
    if (!std::isfinite(result.RelativeResidual))
    {
      break;
    }
    precondition(r.data(), z.data());
    const double rzNext = dot(r.data(), z.data());
    const double beta = rzNext / rz;
    rz = rzNext;
    for (size_t id = 0; id < n; ++id)
    {
      p[id] = z[id] + beta * p[id];
    }
  }
  result.Converged = result.RelativeResidual <= tolerance;
  return result;
}

/**
 * The coefficient of any lattice site: the trend there plus the mirror
 * extension of c (the output of SolveBoxSplineInterpolation on box).
 */
inline double ExtendedCoefficient(const Extent& box,
  const double* c,
  const PrefilterResult& result,
  const Lattice3& L)
{
  return result.TrendAt(L) + c[box.PointId(MirrorIntoBox(box, L))];
}
}

#endif
