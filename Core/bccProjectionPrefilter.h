/**
 * @file bccProjectionPrefilter.h
 * @brief VTK-free orthogonal-projection (least-squares) prefilters: the
 *        quintic box spline on the BCC lattice (exact, by FFT, and a
 *        27-tap FIR approximation applied after the interpolation solve) and
 *        the tensor-product cubic B-spline on Cartesian grids.
 *
 * Framework (Blu, Unser, "Quantitative Fourier analysis of approximation
 * techniques: part I - interpolators and projectors", IEEE Trans. Signal
 * Processing 47(10), 1999; for BCC box splines Entezari, Van De Ville,
 * Moeller, IEEE TVCG 14(2), 2008). Let phi be a kernel with integral 1 and
 * Fourier transform phi^, and f a function band-limited to the Brillouin
 * zone Z of the sampling lattice (the Voronoi cell of its dual, where its
 * samples are an exact representation). The least-squares approximation of
 * f in the space spanned by the lattice shifts of phi has the coefficients
 *   C(w) = F(w) phi^(w) / A(w),   w in Z,
 * where F is the discrete-time Fourier transform of the samples and
 *   A(w) = sum_k |phi^(w + 2 pi k)|^2   (k over the dual lattice)
 * is the symbol of the sampled autocorrelation phi * phi (normal equations
 * in the Fourier domain; derivation for a plane wave exp(i w.x): the
 * coefficients alpha exp(i w.L) give the mean-square error
 * |1 - alpha phi^(w)|^2 + alpha^2 (A(w) - phi^(w)^2), least at
 * alpha = phi^(w) / A(w), where it is 1 - phi^(w)^2 / A(w); interpolation,
 * alpha = 1 / S(w) with S(w) = sum_k phi^(w + 2 pi k) the symbol of the
 * sampled kernel, exceeds it by A(w) (1/S(w) - phi^(w)/A(w))^2). The
 * projection prefilter on the samples is therefore P(w) = phi^(w) / A(w) on
 * Z, extended periodically; applied to the interpolation coefficients it is
 * R(w) = S(w) phi^(w) / A(w) (the interpolation coefficients are F / S).
 * P and R are continuous across the boundary of Z (phi^ has the cube's
 * symmetries, which include the half-turn about every zone-face normal) but
 * have a kink there, so their spatial taps decay only algebraically.
 * P(0) = R(0) = 1 and R - 1 = O(|w|^4) (P - 1 = O(|w|^2), like the
 * interpolation prefilter 1 / S), so constants, linear functions and the
 * approximation order are kept.
 *
 * BCC, quintic box spline (bccReconstructionBoxSpline.h). In doubled lattice
 * units the sites are the integer points with X = Y = Z (mod 2) (4 units of
 * volume per site); the dual lattice, times 2 pi, is pi times the integer
 * points with an even coordinate sum (an FCC lattice), and Z is the rhombic
 * dodecahedron |w_a| + |w_b| <= pi. The kernel K = 4 M, M the box spline of
 * the four principal diagonals xi_j each used twice (integral 1), so
 *   phi^(w) = M^(w) = prod_j sinc(xi_j . w / 2)^2,   sinc x = sin x / x,
 * and, by Poisson's summation formula, A(w) = (1/4) sum_L (K * K)(L) cos(w.L)
 * over the lattice sites L (BoxSplineAutocorrelation). The functions below
 * give the exact BCC projection (ProjectBoxSpline), its 27-tap FIR
 * approximation (BoxSplineProjectionFIR) and the Cartesian cubic B-spline's
 * (ProjectCubicBSplineLine).
 */
#ifndef bccProjectionPrefilter_h
#define bccProjectionPrefilter_h

#include "bccBoxSplinePrefilter.h"
#include "bccFourierTransform.h"
#include "bccLattice.h"

#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

namespace bcc
{
namespace projection
{
constexpr double Pi = 3.14159265358979323846;

inline double Sinc(double x)
{
  return std::abs(x) < 1e-8 ? 1.0 - x * x / 6.0 : std::sin(x) / x;
}

/** The cardinal cubic B-spline on [0, 4]. */
inline double CubicBSpline(double t)
{
  if (t <= 0.0 || t >= 4.0)
  {
    return 0.0;
  }
  if (t < 1.0)
  {
    return t * t * t / 6.0;
  }
  if (t < 2.0)
  {
    return (((-3.0 * t + 12.0) * t - 12.0) * t + 4.0) / 6.0;
  }
  if (t < 3.0)
  {
    return (((3.0 * t - 24.0) * t + 60.0) * t - 44.0) / 6.0;
  }
  const double u = 4.0 - t;
  return u * u * u / 6.0;
}
}

/**
 * The Fourier transform M^(w) of the quintic box spline with integral 1
 * (file doc), w in doubled lattice units (radians per doubled unit).
 */
inline double QuinticBoxSplineFourierTransform(const double w[3])
{
  const double d[4] = { w[0] + w[1] + w[2], w[0] - w[1] - w[2], -w[0] + w[1] - w[2],
    -w[0] - w[1] + w[2] };
  double value = 1.0;
  for (double x : d)
  {
    const double s = projection::Sinc(0.5 * x);
    value *= s * s;
  }
  return value;
}

/**
 * The samples of the kernel's autocorrelation K * K at the lattice sites.
 * K * K = 16 M * M, and M * M is the box spline of
 * the four diagonals each used four times: in the coordinates
 * y = G^-1 L of bccReconstructionBoxSpline.h,
 *   (K * K)(L) = 4 integral_0^4 B3(s) B3(y1 + s) B3(y2 + s) B3(y3 + s) ds
 * with B3 the cardinal cubic B-spline on [0, 4] (the same construction as
 * the kernel's, with the linear B-spline B replaced by B3). At the sites the
 * y_i are integers, the integrand is a polynomial of degree 12 on each unit
 * interval, and a 7-point Gauss-Legendre rule per interval gives the 175
 * non-zero values exactly up to rounding (the unit tests compare A with the
 * alias sum and check sum_L (K * K)(L) = 4). They are grouped for the symbol
 * A(w) = sum over the terms of Weight cos(w0 X) cos(w1 Y) cos(w2 Z), one
 * term per site with X, Y, Z >= 0 (its Weight gathers the sign-flipped sites
 * and the factor 1/4).
 */
class BoxSplineAutocorrelation
{
public:
  struct Term
  {
    Lattice3 L;    ///< X, Y, Z >= 0
    double Value;  ///< (K * K)(L)
    double Weight; ///< Value * (number of sign variants of L) / 4
  };

  /** The one table (computed on first use; thread-safe static init). */
  static const BoxSplineAutocorrelation& Get()
  {
    static const BoxSplineAutocorrelation table;
    return table;
  }

  const std::vector<Term>& GetTerms() const { return this->Terms; }

  /** (K * K)(L) at any site (0 beyond the support). */
  static double Evaluate(const Lattice3& L)
  {
    // y = G^-1 L = ((X+Y)/2, (X-Z)/2, (Y-Z)/2), integers at the sites.
    const Index y[3] = { (L[0] + L[1]) / 2, (L[0] - L[2]) / 2, (L[1] - L[2]) / 2 };
    // 7-point Gauss-Legendre on [-1, 1] (exact to degree 13).
    static const double node[7] = { -0.9491079123427585, -0.7415311855993945,
      -0.4058451513773972, 0.0, 0.4058451513773972, 0.7415311855993945, 0.9491079123427585 };
    static const double weight[7] = { 0.1294849661688697, 0.2797053914892766,
      0.3818300505051189, 0.4179591836734694, 0.3818300505051189, 0.2797053914892766,
      0.1294849661688697 };
    double sum = 0.0;
    for (int piece = 0; piece < 4; ++piece)
    {
      for (int q = 0; q < 7; ++q)
      {
        const double s = piece + 0.5 + 0.5 * node[q];
        sum += 0.5 * weight[q] * projection::CubicBSpline(s) *
          projection::CubicBSpline(static_cast<double>(y[0]) + s) *
          projection::CubicBSpline(static_cast<double>(y[1]) + s) *
          projection::CubicBSpline(static_cast<double>(y[2]) + s);
      }
    }
    return 4.0 * sum;
  }

  /** The symbol A(w) (file doc). */
  double Symbol(const double w[3]) const
  {
    double sum = 0.0;
    for (const Term& t : this->Terms)
    {
      sum += t.Weight * std::cos(w[0] * static_cast<double>(t.L[0])) *
        std::cos(w[1] * static_cast<double>(t.L[1])) *
        std::cos(w[2] * static_cast<double>(t.L[2]));
    }
    return sum;
  }

  /** Largest |X|, |Y|, |Z| of a site in the support (6). */
  static constexpr Index Reach = 6;

private:
  BoxSplineAutocorrelation()
  {
    for (Index X = 0; X <= Reach; ++X)
    {
      for (Index Y = X % 2; Y <= Reach; Y += 2)
      {
        for (Index Z = X % 2; Z <= Reach; Z += 2)
        {
          const double value = Evaluate({ X, Y, Z });
          if (value != 0.0)
          {
            const int variants = (X ? 2 : 1) * (Y ? 2 : 1) * (Z ? 2 : 1);
            this->Terms.push_back({ { X, Y, Z }, value, 0.25 * value * variants });
          }
        }
      }
    }
  }

  std::vector<Term> Terms;
};

/**
 * w minus the point of the dual lattice (pi times the integer points with an
 * even sum) nearest to it: its representative in the Brillouin zone
 * |w_a| + |w_b| <= pi (the nearest-point rule of the D3 lattice, Conway and
 * Sloane, "Sphere Packings, Lattices and Groups", ch. 20).
 */
inline void FoldIntoBrillouinZone(const double w[3], double folded[3])
{
  double n[3], d[3];
  int worst = 0;
  for (int a = 0; a < 3; ++a)
  {
    const double u = w[a] / projection::Pi;
    n[a] = std::round(u);
    d[a] = u - n[a];
    if (std::abs(d[a]) > std::abs(d[worst]))
    {
      worst = a;
    }
  }
  if (std::fmod(std::abs(n[0] + n[1] + n[2]), 2.0) != 0.0)
  {
    n[worst] += d[worst] >= 0.0 ? 1.0 : -1.0;
  }
  for (int a = 0; a < 3; ++a)
  {
    folded[a] = w[a] - projection::Pi * n[a];
  }
}

/** The exact projection prefilter on the BCC samples, P(w) (file doc). */
inline double BoxSplineProjectionSymbol(const double w[3])
{
  double z[3];
  FoldIntoBrillouinZone(w, z);
  return QuinticBoxSplineFourierTransform(z) / BoxSplineAutocorrelation::Get().Symbol(w);
}

/**
 * The 27-tap FIR approximation of R = S P: weights of the centre, of each
 * of the 8 nearest, 6 second and 12 third neighbours.
 *
 * R, the filter applied to the
 * interpolation coefficients, is approximated by the symmetric 27-tap filter
 * on the sites (0,0,0), the 8 (+-1,+-1,+-1), the 6 (+-2,0,0) and the 12
 * (+-2,+-2,0), with symbol
 *   a0 + 8 a1 c1 c2 c3 + 2 a2 (C1 + C2 + C3) + 4 a3 (C1 C2 + C1 C3 + C2 C3),
 * c_a = cos w_a, C_a = cos 2 w_a. The weights are our least-squares fit (the
 * script vtkbcc.benchmarks.prefilters reproduces them): two are free after
 * the constraints symbol(0) = 1 and a vanishing second-order term (so that
 * constants, linear functions and order 4 are kept like the exact filter),
 * and they minimise the excess mean-square error A / S^2 (FIR - R)^2 on
 * isotropic plane waves at |k| h = 0.6, 0.7, ..., 1.4 (h the spacing of a
 * Cartesian grid of the same sample count), relative to the exact
 * projection's error there. The fit holds inside a ball around the origin
 * and frequencies near the Nyquist limit are not projected;
 * docs/benchmarks/prefilters.md gives its symbol and RMS errors against the
 * exact projection.
 */
struct BoxSplineProjectionFIR
{
  // The two fitted weights; the other two follow from symbol(0) = 1 and the
  // vanishing second-order term (Nearest + Second + 4 Third = 0).
  static constexpr double Nearest = -0.00975273;
  static constexpr double Second = 0.00273555;
  static constexpr double Third = -(Nearest + Second) / 4.0;
  static constexpr double Centre = 1.0 - 5.0 * Nearest - 3.0 * Second;

  /** Its symbol at w (doubled lattice units). */
  static double Symbol(const double w[3])
  {
    const double c0 = std::cos(w[0]), c1 = std::cos(w[1]), c2 = std::cos(w[2]);
    const double C0 = std::cos(2.0 * w[0]), C1 = std::cos(2.0 * w[1]), C2 = std::cos(2.0 * w[2]);
    return Centre + 8.0 * Nearest * c0 * c1 * c2 + 2.0 * Second * (C0 + C1 + C2) +
      4.0 * Third * (C0 * C1 + C0 * C2 + C1 * C2);
  }

  /** Offsets of the 12 third neighbours (+-2, +-2, 0) and permutations. */
  static const std::array<Lattice3, 12>& ThirdNeighbourOffsets()
  {
    static const std::array<Lattice3, 12> offsets = { { { 2, 2, 0 }, { 2, -2, 0 }, { -2, 2, 0 },
      { -2, -2, 0 }, { 2, 0, 2 }, { 2, 0, -2 }, { -2, 0, 2 }, { -2, 0, -2 }, { 0, 2, 2 },
      { 0, 2, -2 }, { 0, -2, 2 }, { 0, -2, -2 } } };
    return offsets;
  }
};

/**
 * Replaces the coefficients c (box's point-id order, the detrended
 * interpolation coefficients of SolveBoxSplineInterpolation; float or
 * double) by the FIR filter applied to their mirror extension (file doc),
 * summed in double. Scratch: one copy of c in T. parallelFor as in
 * SolveBoxSplineInterpolation.
 */
template <typename T, typename ParallelFor>
void ApplyBoxSplineProjectionFIR(const Extent& box, T* c, const ParallelFor& parallelFor)
{
  using FIR = BoxSplineProjectionFIR;
  const std::vector<T> in(c, c + box.NumberOfSamples());
  const Index nx = box.Dimension(0), ny = box.Dimension(1);
  // Every offset reaches at most 1 index along x and y and 2 planes along z;
  // within that margin of the faces no neighbour is mirrored, and a
  // neighbour's point-id offset depends only on the plane's parity.
  std::array<Lattice3, 26> offsets;
  std::copy(NearestNeighbourOffsets().begin(), NearestNeighbourOffsets().end(), offsets.begin());
  std::copy(SecondNeighbourOffsets().begin(), SecondNeighbourOffsets().end(), offsets.begin() + 8);
  std::copy(FIR::ThirdNeighbourOffsets().begin(), FIR::ThirdNeighbourOffsets().end(),
    offsets.begin() + 14);
  Index step[2][26];
  for (int p = 0; p < 2; ++p)
  {
    for (int n = 0; n < 26; ++n)
    {
      const Lattice3& d = offsets[static_cast<std::size_t>(n)];
      const int q = Parity(p + d[2]);
      step[p][n] = (p + d[0] - q) / 2 + nx * ((p + d[1] - q) / 2 + ny * d[2]);
    }
  }
  parallelFor(0,
    box.Dimension(2),
    [&](Index kb, Index ke)
    {
      for (Index id = kb * nx * ny; id < ke * nx * ny; ++id)
      {
        const auto ijk = box.PointIndex(id);
        const double centre = static_cast<double>(in[static_cast<std::size_t>(id)]);
        double sums[3] = { 0.0, 0.0, 0.0 }; // nearest, second, third neighbours
        if (ijk[0] > box.Lo[0] && ijk[0] < box.Hi[0] && ijk[1] > box.Lo[1] &&
          ijk[1] < box.Hi[1] && ijk[2] > box.Lo[2] + 1 && ijk[2] < box.Hi[2] - 1)
        {
          const Index* s = step[Parity(ijk[2])];
          for (int n = 0; n < 26; ++n)
          {
            sums[n < 8 ? 0 : (n < 14 ? 1 : 2)] +=
              static_cast<double>(in[static_cast<std::size_t>(id + s[n])]);
          }
        }
        else
        {
          const Lattice3 L = IndexToLattice(ijk[0], ijk[1], ijk[2]);
          for (int n = 0; n < 26; ++n)
          {
            const Lattice3& d = offsets[static_cast<std::size_t>(n)];
            const Lattice3 m = { L[0] + d[0], L[1] + d[1], L[2] + d[2] };
            sums[n < 8 ? 0 : (n < 14 ? 1 : 2)] +=
              static_cast<double>(in[static_cast<std::size_t>(box.PointId(MirrorIntoBox(box, m)))]);
          }
        }
        c[id] = static_cast<T>(FIR::Centre * centre + FIR::Nearest * sums[0] +
          FIR::Second * sums[1] + FIR::Third * sums[2]);
      }
    });
}

namespace projection
{
/**
 * In-place 3D FFT of a grid of dims[0] x dims[1] x dims[2] complex values
 * (x fastest), axis by axis, lines in parallel.
 */
template <typename ParallelFor>
void Transform3D(std::complex<double>* data, const std::size_t dims[3], bool inverse,
  const ParallelFor& parallelFor)
{
  const std::size_t strides[3] = { 1, dims[0], dims[0] * dims[1] };
  for (int axis = 0; axis < 3; ++axis)
  {
    const FourierTransform transform(dims[axis]);
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const std::size_t lines = dims[u] * dims[v];
    parallelFor(0,
      static_cast<Index>(lines),
      [&](Index begin, Index end)
      {
        std::vector<std::complex<double>> scratch(transform.ScratchSize());
        for (Index line = begin; line < end; ++line)
        {
          const std::size_t l = static_cast<std::size_t>(line);
          std::complex<double>* start = data + (l % dims[u]) * strides[u] + (l / dims[u]) * strides[v];
          if (inverse)
          {
            transform.Inverse(start, strides[axis], scratch.data());
          }
          else
          {
            transform.Forward(start, strides[axis], scratch.data());
          }
        }
      });
  }
}
}

/**
 * The exact least-squares (orthogonal projection) coefficients of samples f
 * (any arithmetic type, read as double) on box (point-id order): the linear
 * trend in the result and the coefficients of the rest in c (same layout;
 * float or double, the transforms run in double), for ExtendedCoefficient.
 * The box needs at least 2 samples along each axis (otherwise nothing is
 * computed and the result says not converged).
 *
 * The samples minus their
 * least-squares linear trend (kept exactly, as in bccBoxSplinePrefilter.h)
 * are mirror-extended across the outermost sample planes (MirrorIntoBox),
 * which makes them periodic with period P_a = 2 (LatticeHi(a) - LatticeLo(a))
 * along each axis; both cosets (the sites on planes of the parity of the
 * box's first plane, A, and the others, B) are then sampled on Cartesian
 * grids of spacing 2 and N_a = P_a / 2 points, and transformed by 3D FFTs
 * (bccFourierTransform.h). A coset frequency w = pi m / N stands for the two
 * BCC frequencies w and w + pi (1, 1, 1); with H1 = P(w), H2 = P(w + pi
 * (1, 1, 1)) and d the offset from coset A to coset B, the filtered cosets
 * are (polyphase form of the BCC convolution)
 *   G_A = (H1 + H2)/2 F_A + (H1 - H2)/2 exp(-i w.d) F_B,
 *   G_B = (H1 - H2)/2 exp(+i w.d) F_A + (H1 + H2)/2 F_B.
 * The filter has the reflection symmetries of the mirror, so the result is
 * mirror-symmetric again and its values at the box's sites are the
 * coefficients (extended beyond the box by the same mirror plus the trend:
 * ExtendedCoefficient of bccBoxSplinePrefilter.h). Cost: two complex grids
 * of (2 nx - 1) (2 ny - 1) (nz - 1) values (about 128 bytes per sample) and
 * 4 3D FFTs. A non-finite sample makes every coefficient non-finite.
 */
template <typename S, typename T, typename ParallelFor>
PrefilterResult ProjectBoxSpline(const Extent& box, const S* f, T* c,
  const ParallelFor& parallelFor)
{
  using Complex = std::complex<double>;
  PrefilterResult result;
  if (box.Dimension(0) < 2 || box.Dimension(1) < 2 || box.Dimension(2) < 2 ||
    !FitLinearTrend(box, f, result.Trend))
  {
    return result;
  }
  // The coset grids (file doc): coset A on the planes of the parity of the
  // box's first plane, offsets (relative to LatticeLo) oA and oB.
  const Index pA = Parity(box.Lo[2]);
  const Lattice3 offset[2] = { { pA, pA, 0 }, { 1 - pA, 1 - pA, 1 } };
  std::size_t dims[3];
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = static_cast<std::size_t>(box.LatticeHi(a) - box.LatticeLo(a));
  }
  const std::size_t cells = dims[0] * dims[1] * dims[2];
  std::vector<Complex> coset[2] = { std::vector<Complex>(cells), std::vector<Complex>(cells) };
  for (int s = 0; s < 2; ++s)
  {
    parallelFor(0,
      static_cast<Index>(dims[2]),
      [&](Index kb, Index ke)
      {
        for (Index n2 = kb; n2 < ke; ++n2)
        {
          for (std::size_t n1 = 0; n1 < dims[1]; ++n1)
          {
            for (std::size_t n0 = 0; n0 < dims[0]; ++n0)
            {
              const Lattice3 L = { box.LatticeLo(0) + offset[s][0] + 2 * static_cast<Index>(n0),
                box.LatticeLo(1) + offset[s][1] + 2 * static_cast<Index>(n1),
                box.LatticeLo(2) + offset[s][2] + 2 * n2 };
              const Lattice3 site = MirrorIntoBox(box, L);
              const Index id = box.PointId(site);
              coset[s][n0 + dims[0] * (n1 + dims[1] * static_cast<std::size_t>(n2))] =
                Complex(static_cast<double>(f[id]) - result.TrendAt(site), 0.0);
            }
          }
        }
      });
    projection::Transform3D(coset[s].data(), dims, false, parallelFor);
  }
  // The polyphase filter, per coset frequency w = pi m / N. A(w) from
  // per-axis cosine tables; A(w + pi (1, 1, 1)) flips the sign of the terms
  // on odd sites (X + Y + Z odd).
  const auto& autocorrelation = BoxSplineAutocorrelation::Get();
  const std::size_t reach = static_cast<std::size_t>(BoxSplineAutocorrelation::Reach) + 1;
  std::vector<double> cosines[3];
  for (int a = 0; a < 3; ++a)
  {
    cosines[a].resize(dims[a] * reach);
    for (std::size_t m = 0; m < dims[a]; ++m)
    {
      for (std::size_t X = 0; X < reach; ++X)
      {
        cosines[a][m * reach + X] = std::cos(projection::Pi * static_cast<double>(m * X) / dims[a]);
      }
    }
  }
  const Lattice3 d = { offset[1][0] - offset[0][0], offset[1][1] - offset[0][1],
    offset[1][2] - offset[0][2] };
  parallelFor(0,
    static_cast<Index>(dims[2]),
    [&](Index kb, Index ke)
    {
      for (Index m2 = kb; m2 < ke; ++m2)
      {
        const double* c2 = cosines[2].data() + static_cast<std::size_t>(m2) * reach;
        for (std::size_t m1 = 0; m1 < dims[1]; ++m1)
        {
          const double* c1 = cosines[1].data() + m1 * reach;
          for (std::size_t m0 = 0; m0 < dims[0]; ++m0)
          {
            const double* c0 = cosines[0].data() + m0 * reach;
            double even = 0.0, odd = 0.0;
            for (const BoxSplineAutocorrelation::Term& t : autocorrelation.GetTerms())
            {
              const double v = t.Weight * c0[t.L[0]] * c1[t.L[1]] * c2[t.L[2]];
              (t.L[0] % 2 ? odd : even) += v;
            }
            const double w[3] = { projection::Pi * static_cast<double>(m0) / dims[0],
              projection::Pi * static_cast<double>(m1) / dims[1],
              projection::Pi * static_cast<double>(m2) / dims[2] };
            const double w2[3] = { w[0] + projection::Pi, w[1] + projection::Pi,
              w[2] + projection::Pi };
            double z[3], z2[3];
            FoldIntoBrillouinZone(w, z);
            FoldIntoBrillouinZone(w2, z2);
            const double h1 = QuinticBoxSplineFourierTransform(z) / (even + odd);
            const double h2 = QuinticBoxSplineFourierTransform(z2) / (even - odd);
            const Complex phase =
              std::polar(1.0, -(w[0] * d[0] + w[1] * d[1] + w[2] * d[2]));
            const std::size_t id = m0 + dims[0] * (m1 + dims[1] * static_cast<std::size_t>(m2));
            const Complex fa = coset[0][id], fb = coset[1][id];
            const double sum = 0.5 * (h1 + h2), difference = 0.5 * (h1 - h2);
            coset[0][id] = sum * fa + difference * phase * fb;
            coset[1][id] = difference * std::conj(phase) * fa + sum * fb;
          }
        }
      }
    });
  for (int s = 0; s < 2; ++s)
  {
    projection::Transform3D(coset[s].data(), dims, true, parallelFor);
  }
  // The box's sites: coset by plane parity relative to the first plane.
  for (Index id = 0; id < box.NumberOfSamples(); ++id)
  {
    const auto ijk = box.PointIndex(id);
    const Lattice3 L = IndexToLattice(ijk[0], ijk[1], ijk[2]);
    const int s = Parity(ijk[2] - box.Lo[2]);
    std::size_t n[3];
    for (int a = 0; a < 3; ++a)
    {
      n[a] = static_cast<std::size_t>((L[a] - box.LatticeLo(a) - offset[s][a]) / 2);
    }
    c[id] = static_cast<T>(coset[s][n[0] + dims[0] * (n[1] + dims[1] * n[2])].real());
  }
  result.Converged = true;
  return result;
}

/** The Cartesian cubic B-spline's projection prefilter P(w), |w| <= pi, per axis (file doc). */
inline double CubicBSplineProjectionSymbol(double w)
{
  const double s = projection::Sinc(0.5 * w);
  const double autocorrelation =
    (2416.0 + 2382.0 * std::cos(w) + 240.0 * std::cos(2.0 * w) + 2.0 * std::cos(3.0 * w)) / 5040.0;
  return s * s * s * s / autocorrelation;
}

/**
 * Turns the samples of one line (n values, `stride` apart) into the
 * coefficients of their cubic B-spline projection in place. Per axis (spacing
 * 1, aliases 2 pi k), phi^(w) = sinc(w/2)^4 and A(w) = (2416 + 2382 cos w +
 * 240 cos 2w + 2 cos 3w) / 5040, the sampled symbol of the degree-7
 * B-spline (the autocorrelation of the cubic B-spline); the 3D filter is
 * the product of the per-axis filters (the zone is the cube [-pi, pi]^3),
 * applied line by line like the interpolation prefilter of
 * bccReconstructionCartesian.h, with the same boundary: the line through the
 * end samples is kept and the rest is extended oddly about both ends
 * (period 2 (n - 1)), so the coefficient array extends point-symmetrically
 * (PointSymmetricCoefficient).
 *
 * transform has length 2 (n - 1); scratch holds 2 (n - 1) +
 * transform.ScratchSize() values. Lines of fewer than 3 samples are linear
 * and stay as they are.
 */
inline void ProjectCubicBSplineLine(double* line, Index stride, Index n,
  const FourierTransform& transform, std::complex<double>* scratch)
{
  if (n < 3)
  {
    return;
  }
  const std::size_t period = static_cast<std::size_t>(2 * (n - 1));
  const double first = line[0], last = line[(n - 1) * stride];
  const double slope = (last - first) / static_cast<double>(n - 1);
  std::complex<double>* e = scratch;
  for (Index m = 0; m < n; ++m)
  {
    const double d = line[m * stride] - (first + slope * static_cast<double>(m));
    e[m] = d;
    if (m > 0 && m < n - 1)
    {
      e[period - static_cast<std::size_t>(m)] = -d;
    }
  }
  e[0] = e[n - 1] = 0.0;
  transform.Forward(e, 1, scratch + period);
  for (std::size_t m = 0; m < period; ++m)
  {
    const std::size_t folded = m <= period / 2 ? m : period - m;
    e[m] *= CubicBSplineProjectionSymbol(2.0 * projection::Pi * static_cast<double>(folded) /
      static_cast<double>(period));
  }
  transform.Inverse(e, 1, scratch + period);
  for (Index m = 1; m + 1 < n; ++m)
  {
    line[m * stride] = first + slope * static_cast<double>(m) + e[m].real();
  }
}
}

#endif
