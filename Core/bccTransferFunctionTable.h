/**
 * @file   bccTransferFunctionTable.h
 * @brief  a transfer function tabulated on equal bins, and the one bin convention of the mappers
 *
 * Bin convention. A table of B bins over the scalar interval [lo, hi] splits
 * it into B equal bins of width w = (hi - lo) / B; bin b covers
 * [lo + b w, lo + (b + 1) w] and holds the function's value at its centre
 * lo + (b + 0.5) w (BinCentre() in normalised units). Between two centres
 * the table is linear; in the outer half bins it is constant (the first and
 * last values). This is how OpenGL reads a B-texel texture with linear
 * filtering and clamp-to-edge at the texture coordinate u = (s - lo) /
 * (hi - lo), whose texel centres lie at (b + 0.5) / B, so a table uploaded
 * as is needs no rescaling of u on the GPU; it is also the piecewise-constant
 * bin model of the pre-integration tables (bccPreIntegration.h: a point on a
 * bin boundary belongs to the upper bin, BinOf()).
 *
 * (VTK's GetTable(lo, hi, n) of vtkColorTransferFunction and
 * vtkPiecewiseFunction samples at lo + i (hi - lo) / (n - 1), the end points
 * included; the same samples as a table of B bins come from GetTable over
 * [lo + w / 2, hi - w / 2].)
 *
 * Beyond the first and last bin centres (Span) a lookup gives the end
 * values when Clamp is true and zero otherwise, as vtkColorTransferFunction
 * and vtkPiecewiseFunction do beyond their first and last nodes with
 * Clamping on or off (a table whose end centres lie on a function's end
 * nodes has exactly the function's rule).
 *
 * Opacity correction (CorrectOpacity()): an opacity alpha defined for the
 * unit distance d_ref becomes 1 - (1 - alpha)^(d / d_ref) over a segment of
 * length d (Max, "Optical models for direct volume rendering", IEEE TVCG
 * 1(2), 1995: the transparency of a homogeneous segment is exponential in
 * its length).
 */
#ifndef bccTransferFunctionTable_h
#define bccTransferFunctionTable_h

#include <algorithm>
#include <cmath>
#include <vector>

namespace bcc
{
/** The normalised scalar at the centre of bin b of bins: (b + 0.5) / bins. */
inline double BinCentre(int b, int bins)
{
  return (static_cast<double>(b) + 0.5) / static_cast<double>(bins);
}

/** The bin of normalised scalar u in [0, 1] (boundaries go up, 1 to the last bin). */
inline int BinOf(double u, int bins)
{
  const int b = static_cast<int>(u * static_cast<double>(bins));
  return std::min(std::max(b, 0), bins - 1);
}

/**
 * The opacity of a segment of length `distance` for an opacity `alpha`
 * defined over `unitDistance` (file doc); alpha itself when either length
 * is not positive. alpha is clamped to [0, 1] first.
 */
inline double CorrectOpacity(double alpha, double distance, double unitDistance)
{
  alpha = std::min(std::max(alpha, 0.0), 1.0);
  if (!(distance > 0.0) || !(unitDistance > 0.0) || distance == unitDistance)
  {
    return alpha;
  }
  return 1.0 - std::pow(1.0 - alpha, distance / unitDistance);
}

/** A function of the scalar tabulated at the bin centres (file doc). */
struct TransferFunctionTable
{
  double Range[2] = { 0.0, 0.0 }; ///< the interval the bins cover
  double Span[2] = { 0.0, 0.0 };  ///< the first and last bin centres
  int Bins = 0;
  int Components = 1;
  bool Clamp = true;
  std::vector<double> Values; ///< Bins * Components, bin after bin

  /** Allocates `bins` zero bins of `components` over [lo, hi]. */
  void Reset(double lo, double hi, int bins, int components)
  {
    this->Range[0] = lo;
    this->Range[1] = hi;
    this->Bins = std::max(bins, 0);
    this->Components = std::max(components, 1);
    this->Clamp = true;
    this->Values.assign(static_cast<std::size_t>(this->Bins) * this->Components, 0.0);
    this->Span[0] = this->Bins > 0 ? this->BinScalar(0) : lo;
    this->Span[1] = this->Bins > 0 ? this->BinScalar(this->Bins - 1) : hi;
  }

  /** The scalar at the centre of bin b. */
  double BinScalar(int b) const
  {
    return this->Range[0] + (this->Range[1] - this->Range[0]) * BinCentre(b, this->Bins);
  }

  /** The value at scalar x (Components values; zeros for an empty table). */
  void Lookup(double x, double* out) const
  {
    const int n = this->Bins;
    const double width = this->Range[1] - this->Range[0];
    if (n <= 0 || (!this->Clamp && (x < this->Span[0] || x > this->Span[1])) || std::isnan(x))
    {
      std::fill(out, out + this->Components, 0.0);
      return;
    }
    // Position in bin-centre units: bin b's centre at t = b.
    double t = width > 0.0 ? (x - this->Range[0]) / width * n - 0.5 : 0.0;
    t = std::min(std::max(t, 0.0), static_cast<double>(n - 1));
    const int i0 = std::min(static_cast<int>(t), std::max(n - 2, 0));
    const int i1 = std::min(i0 + 1, n - 1);
    const double f = t - i0;
    const double* v0 = this->Values.data() + static_cast<std::size_t>(i0) * this->Components;
    const double* v1 = this->Values.data() + static_cast<std::size_t>(i1) * this->Components;
    for (int c = 0; c < this->Components; ++c)
    {
      out[c] = (1.0 - f) * v0[c] + f * v1[c];
    }
  }
};
} // namespace bcc

#endif
