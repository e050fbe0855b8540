/**
 * @file bccReconstructionCartesian.h
 * @brief VTK-free reconstruction kernels on Cartesian (CC) grids: trilinear,
 *        Catmull-Rom and the prefiltered (interpolating) cubic B-spline.
 *
 * The three schemes are tensor products of 1D kernels. A point at continuous
 * index coordinate u (per axis) uses the taps floor(u) + {0, 1} (linear) or
 * floor(u) + {-1, 0, 1, 2} (cubics) with weights w(t), t = u - floor(u), and
 * derivative weights w'(t) (per unit of u). On the last sample of an axis
 * (u == hi) the cell below is used (t = 1), so values and one-sided
 * derivatives at the upper face need no sample beyond the volume.
 *
 * Sample reads go through bcc::SampleGrid (the out-of-domain policy); taps
 * whose weight is exactly zero are not read, so a point on a sample never
 * depends on its neighbours' values.
 *
 * Cubic B-spline coefficients: the interpolating spline needs coefficients c
 * with (c[k-1] + 4 c[k] + c[k+1]) / 6 = s[k] (Unser, "Splines: a perfect fit
 * for signal and image processing", IEEE Signal Processing Magazine 16(6),
 * 1999). The finite signal is extended point-symmetrically about its end
 * samples (s[lo - m] = 2 s[lo] - s[lo + m], likewise at hi), which keeps
 * linear signals linear, so the spline reproduces linear fields everywhere in
 * the sample bounds. With l the line through the end samples, c = l + d where
 * d is odd about both ends (d[lo] = d[hi] = 0) and solves the tridiagonal
 * system (d[k-1] + 4 d[k] + d[k+1]) = 6 (s[k] - l[k]) for the interior k.
 * The coefficient array is extended in the same point-symmetric way.
 */
#ifndef bccReconstructionCartesian_h
#define bccReconstructionCartesian_h

#include "bccSampleGrid.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace bcc
{
/** The taps of one axis: indices First .. First + Count - 1. */
struct AxisTaps
{
  int Count = 0;
  Index First = 0;
  double W[4] = { 0.0, 0.0, 0.0, 0.0 }; ///< value weights
  double D[4] = { 0.0, 0.0, 0.0, 0.0 }; ///< derivative weights (per unit index)
};

/**
 * u rounded to the nearest integer when it is within 1e-12 (relative) of it,
 * so that points computed on a sample plane (e.g. a face of the bounds) are
 * not pushed outside the volume by rounding.
 */
inline double SnapToSample(double u)
{
  const double nearest = std::round(u);
  return std::abs(u - nearest) <= 1e-12 * std::max(1.0, std::abs(u)) ? nearest : u;
}

/** Cell index and fraction of u; the last sample of [lo, hi] uses the cell below. */
inline Index CellOf(double u, Index lo, Index hi, double& t)
{
  Index base = static_cast<Index>(std::floor(u));
  if (u == static_cast<double>(hi) && hi > lo)
  {
    base = hi - 1;
  }
  t = u - static_cast<double>(base);
  return base;
}

/** Linear interpolation taps (the hat function). */
inline void LinearTaps(double u, Index lo, Index hi, AxisTaps& taps)
{
  double t;
  taps.First = CellOf(u, lo, hi, t);
  taps.Count = 2;
  taps.W[0] = 1.0 - t;
  taps.W[1] = t;
  taps.D[0] = -1.0;
  taps.D[1] = 1.0;
}

/**
 * Catmull-Rom taps: the cubic convolution kernel with a = -1/2 (Keys, "Cubic
 * convolution interpolation for digital image processing", IEEE Trans. ASSP
 * 29(6), 1981; Catmull and Rom 1974). Interpolating, reproduces quadratics.
 */
inline void CatmullRomTaps(double u, Index lo, Index hi, AxisTaps& taps)
{
  double t;
  taps.First = CellOf(u, lo, hi, t) - 1;
  taps.Count = 4;
  const double t2 = t * t, t3 = t2 * t;
  taps.W[0] = 0.5 * (-t3 + 2.0 * t2 - t);
  taps.W[1] = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
  taps.W[2] = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
  taps.W[3] = 0.5 * (t3 - t2);
  taps.D[0] = 0.5 * (-3.0 * t2 + 4.0 * t - 1.0);
  taps.D[1] = 0.5 * (9.0 * t2 - 10.0 * t);
  taps.D[2] = 0.5 * (-9.0 * t2 + 8.0 * t + 1.0);
  taps.D[3] = 0.5 * (3.0 * t2 - 2.0 * t);
}

/** Uniform cubic B-spline taps (applied to the coefficients, not the samples). */
inline void CubicBSplineTaps(double u, Index lo, Index hi, AxisTaps& taps)
{
  double t;
  taps.First = CellOf(u, lo, hi, t) - 1;
  taps.Count = 4;
  const double s = 1.0 - t, t2 = t * t, t3 = t2 * t;
  taps.W[0] = s * s * s / 6.0;
  taps.W[1] = (3.0 * t3 - 6.0 * t2 + 4.0) / 6.0;
  taps.W[2] = (-3.0 * t3 + 3.0 * t2 + 3.0 * t + 1.0) / 6.0;
  taps.W[3] = t3 / 6.0;
  taps.D[0] = -0.5 * s * s;
  taps.D[1] = 0.5 * (3.0 * t2 - 4.0 * t);
  taps.D[2] = 0.5 * (-3.0 * t2 + 2.0 * t + 1.0);
  taps.D[3] = 0.5 * t2;
}

/**
 * Tensor-product evaluation: value = sum Wx Wy Wz f, gradient[a] = the same
 * with D on axis a, divided by spacing[a]. fetch(i, j, k) gives the value at
 * a tap; it is only called for taps with a non-zero weight in a requested
 * output. gradient may be null.
 */
template <typename Fetch>
double TensorProduct(
  const AxisTaps taps[3], const Fetch& fetch, const double spacing[3], double* gradient)
{
  double value = 0.0, g[3] = { 0.0, 0.0, 0.0 };
  for (int c = 0; c < taps[2].Count; ++c)
  {
    for (int b = 0; b < taps[1].Count; ++b)
    {
      const double wyz = taps[1].W[b] * taps[2].W[c];
      const double dyz = taps[1].D[b] * taps[2].W[c];
      const double ydz = taps[1].W[b] * taps[2].D[c];
      for (int a = 0; a < taps[0].Count; ++a)
      {
        const double wv = taps[0].W[a] * wyz;
        double wg[3] = { 0.0, 0.0, 0.0 };
        if (gradient)
        {
          wg[0] = taps[0].D[a] * wyz;
          wg[1] = taps[0].W[a] * dyz;
          wg[2] = taps[0].W[a] * ydz;
        }
        if (wv == 0.0 && wg[0] == 0.0 && wg[1] == 0.0 && wg[2] == 0.0)
        {
          continue;
        }
        const double f = fetch(taps[0].First + a, taps[1].First + b, taps[2].First + c);
        if (wv != 0.0)
        {
          value += wv * f;
        }
        for (int axis = 0; axis < 3; ++axis)
        {
          if (wg[axis] != 0.0)
          {
            g[axis] += wg[axis] * f;
          }
        }
      }
    }
  }
  if (gradient)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      gradient[axis] = g[axis] / spacing[axis];
    }
  }
  return value;
}

/**
 * Forward-elimination factors of the tridiagonal system (1, 4, 1) of size n
 * (Thomas algorithm), shared by every line of that length.
 */
inline std::vector<double> CubicBSplineFactors(Index n)
{
  std::vector<double> factors(static_cast<size_t>(n > 0 ? n : 0));
  double previous = 0.0;
  for (Index m = 0; m < n; ++m)
  {
    factors[static_cast<size_t>(m)] = 1.0 / (4.0 - previous);
    previous = factors[static_cast<size_t>(m)];
  }
  return factors;
}

/**
 * Turns the samples of one line (n values, `stride` apart) into cubic
 * B-spline coefficients in place, with the point-symmetric boundary of the
 * file comment. factors = CubicBSplineFactors(n - 2); scratch holds n values.
 */
inline void PrefilterCubicBSplineLine(
  double* line, Index stride, Index n, const double* factors, double* scratch)
{
  if (n < 3)
  {
    return; // one or two samples: the spline is the line through them
  }
  const double first = line[0], last = line[(n - 1) * stride];
  const double slope = (last - first) / static_cast<double>(n - 1);
  // Forward sweep on the interior unknowns d[1 .. n-2] (d[0] = d[n-1] = 0).
  double previous = 0.0;
  for (Index m = 1; m + 1 < n; ++m)
  {
    const double rhs = 6.0 * (line[m * stride] - (first + slope * static_cast<double>(m)));
    const double factor = factors[m - 1];
    previous = (rhs - previous) * factor;
    scratch[m] = previous;
  }
  // Back substitution.
  double next = 0.0;
  for (Index m = n - 2; m >= 1; --m)
  {
    next = scratch[m] - factors[m - 1] * next;
    scratch[m] = next;
  }
  for (Index m = 1; m + 1 < n; ++m)
  {
    line[m * stride] = first + slope * static_cast<double>(m) + scratch[m];
  }
}

/**
 * Coefficient at absolute index (i, j, k) of a coefficient grid (same layout
 * as a SampleGrid's Data) extended point-symmetrically about its faces:
 * c[lo - m] = 2 c[lo] - c[lo + m]. Valid for taps within two of the box.
 */
inline double PointSymmetricCoefficient(const double* data, const Extent& box, Index i, Index j,
  Index k)
{
  const Index ijk[3] = { i, j, k };
  for (int a = 0; a < 3; ++a)
  {
    if (ijk[a] >= box.Lo[a] && ijk[a] <= box.Hi[a])
    {
      continue;
    }
    if (box.Lo[a] == box.Hi[a])
    {
      Index clamped[3] = { ijk[0], ijk[1], ijk[2] };
      clamped[a] = box.Lo[a];
      return PointSymmetricCoefficient(data, box, clamped[0], clamped[1], clamped[2]);
    }
    const Index edge = ijk[a] < box.Lo[a] ? box.Lo[a] : box.Hi[a];
    Index atEdge[3] = { ijk[0], ijk[1], ijk[2] };
    Index mirrored[3] = { ijk[0], ijk[1], ijk[2] };
    atEdge[a] = edge;
    mirrored[a] = 2 * edge - ijk[a];
    return 2.0 * PointSymmetricCoefficient(data, box, atEdge[0], atEdge[1], atEdge[2]) -
      PointSymmetricCoefficient(data, box, mirrored[0], mirrored[1], mirrored[2]);
  }
  return data[box.PointId(i, j, k)];
}
}

#endif
