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
 * among the symbol's values; the direct solver below diagonalises it.
 *
 * Direct solver. A convolution whose taps are symmetric along each axis
 * separately (this stencil, and the two-lattice B-spline's operators of
 * bccReconstructionTwoLattice.h) maps the separable cosine
 *   phi_t(L) = cos(pi t0 d0 / W0) cos(pi t1 d1 / W1) cos(pi t2 d2 / W2),
 * d = L - (LatticeLo(0), LatticeLo(1), LatticeLo(2)), to its symbol at
 * w = (pi t0 / W0, pi t1 / W1, pi t2 / W2) times phi_t, on the whole lattice
 * (the sine terms cancel tap pair by tap pair). With W0 = 2 nx - 1,
 * W1 = 2 ny - 1 (the mirror planes' distance along x and y) and W2 = nz - 1,
 * phi_t is symmetric under the mirror reflections, so it is an eigenvector of
 * the mirrored operator. Replacing t0 by W0 - t0 multiplies phi_t by
 * (-1)^d0, which is the same on a plane as (-1)^d1 (and +-(-1)^d2): the
 * phi_t with t0 < nx, t1 < ny, t2 <= W2 are nx ny nz functions, orthogonal in
 * the mirror inner product (per plane, the x and y sums of each parity equal
 * half the full DCT-I sums, since W0 and W1 are odd), hence a basis. The
 * norms are (W0 / 2 or W0 / 4) (W1 / 2 or W1 / 4) (W2 or W2 / 2), the first
 * value at t = 0 (and t2 = W2). SolveMirroredConvolution therefore
 * transforms along x and y on every plane (per line a length-W DFT of the
 * sub-lattice line's periodic mirror extension), along z (a DCT-I through a
 * length-2 W2 DFT), divides by symbol times norm and transforms back: O(N
 * log N) (bccFourierTransform.h: mixed radix or Bluestein, computing only
 * the n outputs a line needs), in place, with two real lines per complex
 * transform; the z pass copies blocks of neighbouring lines out in double,
 * so that each plane is visited once per block. Every pass is a loop over
 * planes or rows handed to a caller-supplied parallel-for and each line is
 * transformed alone, so the result does not depend on the number of
 * threads. The symbol lies in [1/5, 1], so the solve is well conditioned
 * and its float version loses only single-precision rounding.
 */
#ifndef bccBoxSplinePrefilter_h
#define bccBoxSplinePrefilter_h

#include "bccLattice.h"
#include "bccFourierTransform.h"
#include "bccReconstructionBoxSpline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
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
    const double c[3] = { std::cos(w[0]), std::cos(w[1]), std::cos(w[2]) };
    return this->SymbolOfCosines(c);
  }

  /** The symbol from c_a = cos(w_a) (cos 2 w = 2 c^2 - 1; SolveMirroredConvolution). */
  double SymbolOfCosines(const double c[3]) const
  {
    return this->Centre + 8.0 * this->Nearest * c[0] * c[1] * c[2] +
      2.0 * this->Second * (2.0 * (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) - 3.0);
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

/** Outcome of the prefilter solves (SolveBoxSplineInterpolation, SolveTwoLatticeInterpolation). */
struct PrefilterResult
{
  bool Converged = false; ///< the coefficients were computed
  /** The linear trend l(L) = Trend[0] L0 + Trend[1] L1 + Trend[2] L2 + Trend[3]. */
  double Trend[4] = { 0.0, 0.0, 0.0, 0.0 };

  /** The trend at site L. */
  double TrendAt(const Lattice3& L) const
  {
    const double x[3] = { static_cast<double>(L[0]), static_cast<double>(L[1]),
      static_cast<double>(L[2]) };
    return this->TrendAt(x);
  }

  /** The trend at continuous doubled lattice coordinates L. */
  double TrendAt(const double L[3]) const
  {
    return this->Trend[0] * L[0] + this->Trend[1] * L[1] + this->Trend[2] * L[2] + this->Trend[3];
  }
};

/**
 * The least-squares linear function of the samples f on box (point-id
 * order), in doubled lattice coordinates, into trend (file doc). The box
 * needs at least 2 samples along each axis (otherwise the fit is not
 * unique and false is returned).
 */
template <typename S>
bool FitLinearTrend(const Extent& box, const S* f, double trend[4])
{
  // Normal equations in coordinates centred on the box (conditioning).
  const double centre[3] = { 0.5 * (box.LatticeLo(0) + box.LatticeHi(0)),
    0.5 * (box.LatticeLo(1) + box.LatticeHi(1)),
    0.5 * (box.LatticeLo(2) + box.LatticeHi(2)) };
  // Row by row (X = X0 + 2 i along a row, Y and Z fixed): the data enter as
  // the row's sums of f and i f, the rest is geometry in closed form.
  double m[4][5] = { { 0.0 } };
  const Index nx = box.Dimension(0);
  const double n = static_cast<double>(nx);
  const double sumI = 0.5 * n * (n - 1.0), sumII = (n - 1.0) * n * (2.0 * n - 1.0) / 6.0;
  const S* row = f;
  for (Index k = box.Lo[2]; k <= box.Hi[2]; ++k)
  {
    for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j, row += nx)
    {
      double sf = 0.0, sfi = 0.0;
      for (Index i = 0; i < nx; ++i)
      {
        const double v = static_cast<double>(row[i]);
        sf += v;
        sfi += v * static_cast<double>(i);
      }
      const Lattice3 L = IndexToLattice(box.Lo[0], j, k);
      const double x0 = L[0] - centre[0], y = L[1] - centre[1], z = L[2] - centre[2];
      const double sx = n * x0 + 2.0 * sumI, sxx = n * x0 * x0 + 4.0 * x0 * sumI + 4.0 * sumII;
      const double row4[4][5] = { { sxx, y * sx, z * sx, sx, x0 * sf + 2.0 * sfi },
        { 0.0, n * y * y, n * y * z, n * y, y * sf }, { 0.0, 0.0, n * z * z, n * z, z * sf },
        { 0.0, 0.0, 0.0, n, sf } };
      for (int r = 0; r < 4; ++r)
      {
        for (int q = r; q < 5; ++q)
        {
          m[r][q] += row4[r][q];
        }
      }
    }
  }
  for (int r = 1; r < 4; ++r)
  {
    for (int q = 0; q < r; ++q)
    {
      m[r][q] = m[q][r];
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
 * c = f - l, l the least-squares linear trend of f on box (stored in
 * result.Trend), for the direct solvers; false when the box has fewer than 2
 * samples along an axis or a sample is not finite. c may be f.
 */
template <typename S, typename T, typename ParallelFor>
bool RemoveLinearTrend(
  const Extent& box, const S* f, T* c, PrefilterResult& result, const ParallelFor& parallelFor)
{
  if (box.Dimension(0) < 2 || box.Dimension(1) < 2 || box.Dimension(2) < 2 ||
    !FitLinearTrend(box, f, result.Trend))
  {
    return false;
  }
  bool finite = std::isfinite(result.Trend[3]);
  std::vector<char> planeFinite(static_cast<size_t>(box.Dimension(2)), 1);
  parallelFor(0,
    box.Dimension(2),
    [&](Index kb, Index ke)
    {
      for (Index kr = kb; kr < ke; ++kr)
      {
        const Index k = box.Lo[2] + kr;
        bool ok = true;
        // Along a row X grows by 2 per sample.
        const double step = 2.0 * result.Trend[0];
        for (Index j = box.Lo[1]; j <= box.Hi[1]; ++j)
        {
          const Index id = box.PointId(box.Lo[0], j, k);
          const double first = result.TrendAt(IndexToLattice(box.Lo[0], j, k));
          for (Index i = 0; i < box.Dimension(0); ++i)
          {
            const double v = static_cast<double>(f[id + i]);
            ok = ok && std::isfinite(v);
            c[id + i] = static_cast<T>(v - (first + step * static_cast<double>(i)));
          }
        }
        planeFinite[static_cast<size_t>(kr)] = ok ? 1 : 0;
      }
    });
  for (char ok : planeFinite)
  {
    finite = finite && ok;
  }
  return finite;
}

/**
 * Mirror cosine transforms along one axis of a box (file doc, "Direct
 * solver"). Along x and y (Planes false) a line holds the n sites of one
 * sub-lattice, at doubled offsets d = 2 i + p from the box's first site
 * (p: the plane's parity), and the mirror period is 2W, W = 2n - 1; along
 * z (Planes true) a line holds the n planes, d = i, W = n - 1. Forward
 * maps the values v_i to G_t = sum_i w_i v_i cos(pi t d_i / W) (t < n; w_i
 * = 1/2 for a site on a mirror plane, else 1); Inverse maps a_t to
 * sum_t a_t cos(pi t d_i / W) at the sites. Both go through one complex
 * DFT (bccFourierTransform.h) of the line's periodic extension (length W
 * along x and y, 2W along z) and transform two real lines at once (as the
 * real and imaginary parts: each line's transform is real).
 */
class MirrorCosineAxis
{
public:
  using Complex = std::complex<double>;

  MirrorCosineAxis(Index n, bool planes)
    : N(n)
    , W(planes ? n - 1 : 2 * n - 1)
    , Planes(planes)
    , Transform(static_cast<std::size_t>(planes ? 2 * (n - 1) : 2 * n - 1),
        static_cast<std::size_t>(n))
  {
    const double pi = 3.14159265358979323846;
    this->Phase.resize(static_cast<size_t>(n));
    for (Index t = 0; t < n; ++t)
    {
      this->Phase[static_cast<size_t>(t)] = std::polar(1.0, pi * double(t) / double(this->W));
    }
  }

  Index Size() const { return this->N; }
  Index Width() const { return this->W; }
  /** Complex values of workspace a call needs. */
  std::size_t WorkSize() const { return this->Transform.Size() + this->Transform.ScratchSize(); }

  /** Forward on the lines a and b (b may be null) of stride `stride`, parity p (x and y). */
  template <typename T>
  void Forward(T* a, T* b, Index stride, int p, Complex* work) const
  {
    Complex* line = work;
    const Index m = static_cast<Index>(this->Transform.Size());
    auto at = [&](Index i) { return Complex(a[i * stride], b ? double(b[i * stride]) : 0.0); };
    for (Index i = 0; i < this->N; ++i)
    {
      line[i] = at(i);
    }
    for (Index i = this->N; i < m; ++i)
    {
      line[i] = at(this->Planes ? 2 * this->W - i : (p == 0 ? this->W - i : this->W - 1 - i));
    }
    this->Transform.Forward(line, 1, work + this->Transform.Size());
    for (Index t = 0; t < this->N; ++t)
    {
      Complex g = 0.5 * line[t];
      if (!this->Planes && p == 1)
      {
        g *= std::conj(this->Phase[static_cast<size_t>(t)]);
      }
      a[t * stride] = static_cast<T>(g.real());
      if (b)
      {
        b[t * stride] = static_cast<T>(g.imag());
      }
    }
  }

  /** Inverse on the lines a and b (b may be null), parity p (x and y). */
  template <typename T>
  void Inverse(T* a, T* b, Index stride, int p, Complex* work) const
  {
    Complex* line = work;
    const Index m = static_cast<Index>(this->Transform.Size());
    auto at = [&](Index t) { return Complex(a[t * stride], b ? double(b[t * stride]) : 0.0); };
    if (this->Planes)
    {
      // sum_t a_t cos(pi t d / W) is Forward of a_t / w_t.
      for (Index t = 0; t < this->N; ++t)
      {
        const double scale = (t == 0 || t == this->W) ? 2.0 : 1.0;
        line[t] = scale * at(t);
      }
      for (Index t = this->N; t < m; ++t)
      {
        line[t] = line[2 * this->W - t];
      }
      this->Transform.Forward(line, 1, work + m);
      for (Index i = 0; i < this->N; ++i)
      {
        a[i * stride] = static_cast<T>(0.5 * line[i].real());
        if (b)
        {
          b[i * stride] = static_cast<T>(0.5 * line[i].imag());
        }
      }
      return;
    }
    // The Hermitian sequence s_0 = a_0, s_t = a_t e^(i pi t p / W) / 2,
    // s_(W - t) = conj of that (per line), summed with e^(2 pi i t i' / W).
    line[0] = at(0);
    for (Index t = 1; t < this->N; ++t)
    {
      const Complex phase = p == 1 ? this->Phase[static_cast<size_t>(t)] : Complex(1.0, 0.0);
      const double ra = double(a[t * stride]), rb = b ? double(b[t * stride]) : 0.0;
      const Complex sa = 0.5 * ra * phase, sb = 0.5 * rb * phase;
      line[t] = sa + Complex(0.0, 1.0) * sb;
      line[m - t] = std::conj(sa) + Complex(0.0, 1.0) * std::conj(sb);
    }
    this->Transform.Inverse(line, 1, work + m);
    for (Index i = 0; i < this->N; ++i)
    {
      const Complex v = double(m) * line[i];
      a[i * stride] = static_cast<T>(v.real());
      if (b)
      {
        b[i * stride] = static_cast<T>(v.imag());
      }
    }
  }

  /** sum_i w_i cos^2(pi t d_i / W) over one line (the same for both parities along x and y). */
  double Norm(Index t) const
  {
    const double w = static_cast<double>(this->W);
    if (this->Planes)
    {
      return (t == 0 || t == this->W) ? w : 0.5 * w;
    }
    return t == 0 ? 0.5 * w : 0.25 * w;
  }

  /** cos(pi t / W), t < Size(): the cosine of the frequency of t. */
  double Cosine(Index t) const { return this->Phase[static_cast<size_t>(t)].real(); }

private:
  Index N, W;
  bool Planes;
  FourierTransform Transform;
  std::vector<Complex> Phase;
};

/**
 * In place: c becomes the solution u of S u = c, S the mirrored
 * convolution (file doc) of a box with at least 2 planes whose taps are
 * symmetric along each axis separately, given by its symbol as a function
 * symbol(c) of the cosines c_a = cos(w_a) (w in doubled lattice units; such
 * a symbol is a polynomial in them), positive at every frequency pi t / W
 * of the box. c holds the box's NumberOfSamples values (point-id order) in any
 * floating-point type; the transforms keep double precision per line. No
 * scratch array beyond a few lines per thread. parallelFor as in
 * SolveBoxSplineInterpolation (plane and row ranges).
 */
template <typename T, typename Symbol, typename ParallelFor>
void SolveMirroredConvolution(
  const Extent& box, T* c, const Symbol& symbol, const ParallelFor& parallelFor)
{
  using Complex = std::complex<double>;
  const Index nx = box.Dimension(0), ny = box.Dimension(1), nz = box.Dimension(2);
  const Index plane = nx * ny;
  const MirrorCosineAxis ax(nx, false), ay(ny, false), az(nz, true);
  const std::size_t work = std::max(ax.WorkSize(), std::max(ay.WorkSize(), az.WorkSize()));
  // x then y (forward) or y then x (inverse) on every plane, with its parity.
  auto planes = [&](bool forward)
  {
    parallelFor(0,
      nz,
      [&](Index kb, Index ke)
      {
        std::vector<Complex> scratch(work);
        for (Index kr = kb; kr < ke; ++kr)
        {
          const int p = Parity(box.Lo[2] + kr);
          T* base = c + kr * plane;
          for (int pass = 0; pass < 2; ++pass)
          {
            const bool alongX = (pass == 0) == forward;
            const MirrorCosineAxis& axis = alongX ? ax : ay;
            const Index lines = alongX ? ny : nx, step = alongX ? nx : 1,
                        stride = alongX ? 1 : nx;
            for (Index l = 0; l < lines; l += 2)
            {
              T* a = base + l * step;
              T* b = l + 1 < lines ? a + step : nullptr;
              if (forward)
              {
                axis.Forward(a, b, stride, p, scratch.data());
              }
              else
              {
                axis.Inverse(a, b, stride, p, scratch.data());
              }
            }
          }
        }
      });
  };
  planes(true);
  // Along z per (t0, t1): forward, divide by symbol times norm, inverse; the
  // lines of Block neighbouring t0 are copied out together (in double), so
  // that each plane is visited once per block rather than per line.
  constexpr Index Block = 8;
  parallelFor(0,
    ny,
    [&](Index jb, Index je)
    {
      std::vector<Complex> scratch(work);
      std::vector<double> block(static_cast<size_t>(Block * nz));
      for (Index t1 = jb; t1 < je; ++t1)
      {
        for (Index t0b = 0; t0b < nx; t0b += Block)
        {
          const Index lines = std::min(Block, nx - t0b);
          T* column = c + t1 * nx + t0b;
          for (Index t2 = 0; t2 < nz; ++t2)
          {
            for (Index l = 0; l < lines; ++l)
            {
              block[static_cast<size_t>(l * nz + t2)] = double(column[t2 * plane + l]);
            }
          }
          for (Index l = 0; l < lines; l += 2)
          {
            double* a = block.data() + l * nz;
            double* b = l + 1 < lines ? a + nz : nullptr;
            az.Forward(a, b, 1, 0, scratch.data());
            for (Index s = l; s < std::min(lines, l + 2); ++s)
            {
              double* line = block.data() + s * nz;
              const Index u = t0b + s;
              double cosines[3] = { ax.Cosine(u), ay.Cosine(t1), 0.0 };
              const double norm = ax.Norm(u) * ay.Norm(t1);
              for (Index t2 = 0; t2 < nz; ++t2)
              {
                cosines[2] = az.Cosine(t2);
                line[t2] /= symbol(cosines) * norm * az.Norm(t2);
              }
            }
            az.Inverse(a, b, 1, 0, scratch.data());
          }
          for (Index t2 = 0; t2 < nz; ++t2)
          {
            for (Index l = 0; l < lines; ++l)
            {
              column[t2 * plane + l] = static_cast<T>(block[static_cast<size_t>(l * nz + t2)]);
            }
          }
        }
      }
    });
  planes(false);
}

/**
 * The interpolation coefficients of samples f on box (point-id order, file
 * doc): the result's linear trend, and in c (same layout, NumberOfSamples
 * values, any floating-point type; c may be f) the coefficients of the
 * rest, by the direct solver (SolveMirroredConvolution).
 * ExtendedCoefficient gives the coefficient of any site. parallelFor(begin,
 * end, body) must run body(b, e) over disjoint sub-ranges covering [begin,
 * end) (plane or row numbers relative to the box), possibly concurrently.
 * The box needs at least 2 samples along each axis and finite samples
 * (otherwise nothing is computed and the result says not converged).
 */
template <typename S, typename T, typename ParallelFor>
PrefilterResult SolveBoxSplineInterpolation(
  const Extent& box, const S* f, T* c, const ParallelFor& parallelFor)
{
  PrefilterResult result;
  if (!RemoveLinearTrend(box, f, c, result, parallelFor))
  {
    return result;
  }
  const BoxSplineInterpolationStencil stencil = BoxSplineInterpolationStencil::Compute();
  SolveMirroredConvolution(
    box, c, [&](const double cosines[3]) { return stencil.SymbolOfCosines(cosines); },
    parallelFor);
  result.Converged = true;
  return result;
}

/**
 * The coefficient of any lattice site: the trend there plus the mirror
 * extension of c (the output of SolveBoxSplineInterpolation on box).
 */
template <typename T>
double ExtendedCoefficient(
  const Extent& box, const T* c, const PrefilterResult& result, const Lattice3& L)
{
  return result.TrendAt(L) + static_cast<double>(c[box.PointId(MirrorIntoBox(box, L))]);
}
}

#endif
