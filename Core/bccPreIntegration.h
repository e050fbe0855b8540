/**
 * @file bccPreIntegration.h
 * @brief VTK-free pre-integration of the volume rendering integral over the
 *        ray segments of a projected-tetrahedra mapper: the exact integral of
 *        one segment and the 3D lookup table (s_f, s_b, l) the GL mapper
 *        samples.
 *
 * Optical model. Max, "Optical models for direct volume rendering", IEEE
 * TVCG 1(2), 1995 (emission-absorption). Along a ray segment of length l
 * through a tetrahedron the scalar varies linearly from s_f (front, towards
 * the viewer) to s_b (back). With extinction tau(s) per unit length and
 * colour c(s), the segment's premultiplied (associated) colour and opacity
 * are (Mattausch 2003, eq. 5.1, after Roettger, Guthe, Weiskopf, Ertl,
 * Strasser, "Smart hardware-accelerated volume rendering", VisSym 2003)
 *   RGB   = int_0^l exp(-int_0^t tau(s(u)) du) c(s(t)) tau(s(t)) dt,
 *   alpha = 1 - exp(-int_0^l tau(s(t)) dt),
 * and the segment composites over what lies behind it as
 * I' = RGB + (1 - alpha) I (blend GL_ONE, GL_ONE_MINUS_SRC_ALPHA).
 * Pre-integration (Engel, Kraus, Ertl, "High-quality pre-integrated volume
 * rendering using hardware-accelerated pixel shading", Graphics Hardware
 * 2001) tabulates this integral over (s_f, s_b) for a fixed length;
 * Roettger et al. add the length as the third table axis, as here.
 *
 * Transfer-function model. The scalar is normalised to u in [0, 1] and the
 * transfer function is piecewise constant on B equal bins: bin b covers
 * [b/B, (b+1)/B] with colour c_b and extinction tau_b (a point on a bin
 * boundary belongs to the upper bin, u = 1 to bin B - 1). The ramp from
 * u_f to u_b crosses bins k = 1..K in ray order; the sub-segment in bin k has
 * length l_k = l |part_k| / |u_b - u_f| (|part_k| the length of the bin's
 * part of the scalar interval), on which tau and c are constant. The
 * integral is then exact sub-segment by sub-segment compositing:
 *   a_k = 1 - exp(-tau_k l_k),  T_k = prod_{k' < k} exp(-tau_k' l_k'),
 *   RGB = sum_k c_k T_k a_k,    alpha = 1 - exp(-sum_k tau_k l_k),
 * with no approximation beyond the model (unlike the neglected
 * self-attenuation of Roettger et al.'s fast tables). u_f == u_b is the
 * homogeneous segment, alpha = 1 - exp(-tau l), RGB = c alpha. The a_k and
 * alpha are evaluated with expm1 (no cancellation for tiny tau l); +inf
 * extinction gives a_k = 1 after any positive sub-length and never NaN.
 *
 * Table. The table's lengths are l_m = m dl (dl = MaxLength / (M - 1)). For
 * fixed (u_f, u_b) every sub-length scales with l, l_k(m) = m l_k(1), so
 * with E_k = exp(-tau_k l_k(1)) and A_k = 1 - E_k
 *   exp(-tau_k l_k(m)) = E_k^m,   a_k(m) = A_k + E_k a_k(m - 1),
 * a recurrence of non-negative terms (no cancellation; relative rounding
 * error O(m eps) in double). Build thus spends one exp per crossed bin and
 * texel column instead of one per texel and bin, and its texels equal
 * IntegrateSegment at the texel parameters to float precision (the unit
 * tests bound the difference in float ulps).
 *
 * Pre-integrated Gouraud shading (Mattausch 2003, section 5.9) reuses the
 * machinery with a tabulated shading term instead of a transfer function
 * (MakeShadingTermSamples).
 */
#ifndef bccPreIntegration_h
#define bccPreIntegration_h

#include "bccTransferFunctionTable.h" // BinCentre, BinOf: the bin convention

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace bcc
{
/**
 * Extinction per unit length of an opacity alpha given for a unit distance
 * d (VTK's ScalarOpacityUnitDistance): -log(1 - alpha) / d (log1p, exact for
 * tiny alpha), +inf for alpha >= 1, 0 for alpha <= 0. Throws
 * std::invalid_argument for a NaN alpha or a d that is not finite and > 0.
 */
inline double ExtinctionFromOpacity(double alpha, double unitDistance)
{
  if (!(unitDistance > 0.0) || !std::isfinite(unitDistance))
  {
    throw std::invalid_argument("ExtinctionFromOpacity: unit distance must be finite and > 0");
  }
  if (std::isnan(alpha))
  {
    throw std::invalid_argument("ExtinctionFromOpacity: opacity is NaN");
  }
  if (alpha <= 0.0)
  {
    return 0.0;
  }
  if (alpha >= 1.0)
  {
    return std::numeric_limits<double>::infinity();
  }
  return -std::log1p(-alpha) / unitDistance;
}

/**
 * A transfer function sampled on Bins equal bins over the normalised scalar
 * interval [0, 1]: bin b covers [b/Bins, (b+1)/Bins], constant colour and
 * extinction inside (piecewise-constant model, file doc). Sample a
 * continuous transfer function at the bin centres (BinCentre).
 */
struct TransferFunctionSamples
{
  int Bins = 0;
  std::vector<float> Colour;     ///< 3*Bins, RGB in [0,1]
  std::vector<float> Extinction; ///< Bins, >= 0, may be +inf (opaque)
};

/**
 * Throws std::invalid_argument unless tf has Bins > 0 and arrays of the
 * right sizes; with checkValues also unless every extinction is >= 0 (not
 * NaN; +inf allowed) and every colour finite.
 */
inline void ValidateTransferFunction(const TransferFunctionSamples& tf, bool checkValues)
{
  if (tf.Bins <= 0)
  {
    throw std::invalid_argument("pre-integration: the transfer function has no bins");
  }
  const std::size_t bins = static_cast<std::size_t>(tf.Bins);
  if (tf.Colour.size() != 3 * bins || tf.Extinction.size() != bins)
  {
    throw std::invalid_argument("pre-integration: transfer function arrays must hold 3*Bins "
                                "colours and Bins extinctions");
  }
  if (checkValues)
  {
    for (float tau : tf.Extinction)
    {
      if (!(tau >= 0.0f))
      {
        throw std::invalid_argument("pre-integration: extinction must be >= 0 (not NaN)");
      }
    }
    for (float c : tf.Colour)
    {
      if (!std::isfinite(c))
      {
        throw std::invalid_argument("pre-integration: colours must be finite");
      }
    }
  }
}

namespace detail
{
/** u clamped to [0, 1], NaN to 0. */
inline double ClampUnit(double u)
{
  return u > 0.0 ? (u < 1.0 ? u : 1.0) : 0.0;
}

/** An extinction with NaN and negative values read as 0 (transparent). */
inline double SanitisedExtinction(float tau)
{
  return tau > 0.0f ? static_cast<double>(tau) : 0.0;
}

/**
 * exp(-x) and 1 - exp(-x) for x >= 0 (+inf allowed), each with relative
 * precision: the smaller one is computed directly, the other as 1 minus it.
 */
inline void Attenuation(double x, double& transmit, double& absorb)
{
  if (x < 0.6931471805599453) // ln 2: below, 1 - exp(-x) < 1/2
  {
    absorb = -std::expm1(-x);
    transmit = 1.0 - absorb;
  }
  else
  {
    transmit = std::exp(-x);
    absorb = 1.0 - transmit;
  }
}

/**
 * Calls f(b, w) for every bin b the ramp from uf to ub (clamped to [0, 1])
 * crosses, in ray order (front to back), with w = |part_b| / |ub - uf| > 0
 * the fraction of the segment's length in bin b (file doc); uf == ub gives
 * f(BinOf(uf), 1).
 */
template <typename F>
void ForEachBinPart(int bins, double uf, double ub, const F& f)
{
  uf = ClampUnit(uf);
  ub = ClampUnit(ub);
  if (uf == ub)
  {
    f(BinOf(uf, bins), 1.0);
    return;
  }
  const double lo = std::min(uf, ub), hi = std::max(uf, ub), diff = hi - lo;
  const int b0 = BinOf(lo, bins), b1 = BinOf(hi, bins);
  const double scale = static_cast<double>(bins);
  auto part = [&](int b)
  {
    const double blo = std::max(lo, static_cast<double>(b) / scale);
    const double bhi = std::min(hi, static_cast<double>(b + 1) / scale);
    const double p = bhi - blo;
    if (p > 0.0)
    {
      f(b, std::min(p / diff, 1.0));
    }
  };
  if (uf < ub)
  {
    for (int b = b0; b <= b1; ++b)
    {
      part(b);
    }
  }
  else
  {
    for (int b = b1; b >= b0; --b)
    {
      part(b);
    }
  }
}
} // namespace detail

/**
 * Exact integral of one segment for the piecewise-constant model (file
 * doc): front/back normalised scalars uf, ub (clamped to [0, 1], NaN read as
 * 0), length >= 0 (+inf allowed); writes premultiplied RGBA into rgba.
 * Length 0, negative or NaN gives 0. NaN or negative extinctions are read as
 * 0. Throws std::invalid_argument for a tf without bins or with arrays of
 * the wrong sizes.
 */
inline void IntegrateSegment(
  const TransferFunctionSamples& tf, double uf, double ub, double length, float rgba[4])
{
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0f;
  ValidateTransferFunction(tf, false);
  if (!(length > 0.0))
  {
    return;
  }
  double transmittance = 1.0, depth = 0.0, colour[3] = { 0.0, 0.0, 0.0 };
  detail::ForEachBinPart(tf.Bins,
    uf,
    ub,
    [&](int b, double w)
    {
      const double tau = detail::SanitisedExtinction(tf.Extinction[static_cast<std::size_t>(b)]);
      if (!(tau > 0.0) || transmittance == 0.0)
      {
        return;
      }
      const double x = tau * (w * length);
      double transmit, absorb;
      detail::Attenuation(x, transmit, absorb);
      const double weight = transmittance * absorb;
      const float* c = &tf.Colour[3 * static_cast<std::size_t>(b)];
      colour[0] += weight * c[0];
      colour[1] += weight * c[1];
      colour[2] += weight * c[2];
      transmittance *= transmit;
      depth += x;
    });
  rgba[0] = static_cast<float>(colour[0]);
  rgba[1] = static_cast<float>(colour[1]);
  rgba[2] = static_cast<float>(colour[2]);
  rgba[3] = static_cast<float>(-std::expm1(-depth));
}

/**
 * The 3D lookup table (s_f, s_b, l): ScalarResolution N texels per scalar
 * axis, LengthResolution M along l. Texel (i, j, m) holds IntegrateSegment(
 * u_f = i/(N-1), u_b = j/(N-1), l = m/(M-1) * MaxLength) at float offset
 * 4*((m*N + j)*N + i): x = front scalar, y = back scalar, z = length, the
 * layout of a GL 3D texture of width N, height N, depth M
 * (glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA32F, N, N, M, 0, GL_RGBA, GL_FLOAT,
 * data) with GL_LINEAR and GL_CLAMP_TO_EDGE). A shader maps a normalised
 * scalar u to the texture coordinate (u*(N-1)+0.5)/N, and l to
 * (l/MaxLength*(M-1)+0.5)/M: texel centres then sit exactly on the tabulated
 * parameters. Lengths beyond MaxLength clamp to MaxLength.
 */
class PreIntegrationTable
{
public:
  /** Largest ScalarResolution and LengthResolution Build accepts. */
  static constexpr int MaxResolution = 16384;
  /** Largest table Build allocates, bytes (4 GiB). */
  static constexpr double MaxBytes = 4294967296.0;

  /**
   * Builds the table from tf (file doc: exact per texel column by the
   * attenuation recurrence), on threads threads (<= 0: hardware
   * concurrency); the result does not depend on the number of threads.
   * Throws std::invalid_argument for N < 2, M < 2, a MaxLength that is not
   * finite and > 0, or an invalid tf (ValidateTransferFunction with values),
   * and std::length_error for N or M above MaxResolution or a table above
   * MaxBytes. On a throw the table is unchanged.
   */
  void Build(const TransferFunctionSamples& tf,
    int scalarResolution,
    int lengthResolution,
    double maxLength,
    int threads = 0)
  {
    if (scalarResolution < 2 || lengthResolution < 2)
    {
      throw std::invalid_argument("PreIntegrationTable: resolutions must be >= 2");
    }
    if (!(maxLength > 0.0) || !std::isfinite(maxLength))
    {
      throw std::invalid_argument("PreIntegrationTable: MaxLength must be finite and > 0");
    }
    ValidateTransferFunction(tf, true);
    if (scalarResolution > MaxResolution || lengthResolution > MaxResolution)
    {
      throw std::length_error("PreIntegrationTable: resolution above MaxResolution");
    }
    const std::size_t n = static_cast<std::size_t>(scalarResolution);
    const std::size_t m = static_cast<std::size_t>(lengthResolution);
    // Both factors are <= 2^14, so the product is exact in double and the
    // byte count cannot overflow size_t after the check.
    const double bytes = 4.0 * sizeof(float) * static_cast<double>(n) * static_cast<double>(n) *
      static_cast<double>(m);
    if (bytes > MaxBytes || bytes / sizeof(float) > static_cast<double>(std::vector<float>().max_size()))
    {
      throw std::length_error("PreIntegrationTable: table above MaxBytes");
    }
    std::vector<float> data(4 * n * n * m, 0.0f);

    unsigned workers = threads > 0 ? static_cast<unsigned>(threads) : std::thread::hardware_concurrency();
    workers = std::max(1u, std::min(workers, static_cast<unsigned>(scalarResolution)));
    // Per-worker scratch, allocated here so no worker allocates (or throws).
    std::vector<Scratch> scratch(workers);
    for (Scratch& s : scratch)
    {
      s.Resize(static_cast<std::size_t>(tf.Bins), m);
    }
    const double dl = maxLength / static_cast<double>(lengthResolution - 1);
    std::atomic<int> nextRow(0);
    auto work = [&](Scratch& s)
    {
      for (int j = nextRow++; j < scalarResolution; j = nextRow++)
      {
        for (int i = 0; i < scalarResolution; ++i)
        {
          this->Column(tf, scalarResolution, lengthResolution, dl, i, j, s, data.data());
        }
      }
    };
    std::vector<std::thread> pool;
    pool.reserve(workers - 1);
    for (unsigned t = 1; t < workers; ++t)
    {
      try
      {
        pool.emplace_back(work, std::ref(scratch[t]));
      }
      catch (const std::system_error&)
      {
        break; // fewer threads: the rows are pulled from a shared counter
      }
    }
    work(scratch[0]);
    for (std::thread& t : pool)
    {
      t.join();
    }
    this->Data.swap(data);
    this->ScalarResolution = scalarResolution;
    this->LengthResolution = lengthResolution;
    this->MaxLength = maxLength;
  }

  /** N, texels per scalar axis (0 before Build). */
  int GetScalarResolution() const { return this->ScalarResolution; }
  /** M, texels along the length axis (0 before Build). */
  int GetLengthResolution() const { return this->LengthResolution; }
  /** The length of the last texel layer (0 before Build). */
  double GetMaxLength() const { return this->MaxLength; }
  /** The texels, 4*N*N*M floats in the layout of the class doc. */
  const std::vector<float>& GetData() const { return this->Data; }
  /** The table's size in bytes. */
  std::size_t GetMemorySize() const { return this->Data.size() * sizeof(float); }

  /**
   * Trilinear lookup with the GL texture-coordinate convention of the class
   * doc (GL_LINEAR, GL_CLAMP_TO_EDGE, in double: GPUs interpolate with fewer
   * fraction bits) for CPU checks. Scalars clamp to [0, 1], lengths to
   * [0, MaxLength] (NaN to 0). Gives 0 before Build.
   */
  void Lookup(double uf, double ub, double length, float rgba[4]) const
  {
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0.0f;
    if (this->Data.empty())
    {
      return;
    }
    const int n = this->ScalarResolution, m = this->LengthResolution;
    int i0, j0, k0;
    double fx, fy, fz;
    Cell(detail::ClampUnit(uf) * (n - 1), n, i0, fx);
    Cell(detail::ClampUnit(ub) * (n - 1), n, j0, fy);
    Cell(detail::ClampUnit(length / this->MaxLength) * (m - 1), m, k0, fz);
    double sum[4] = { 0.0, 0.0, 0.0, 0.0 };
    for (int c = 0; c < 8; ++c)
    {
      const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
      const double w = (di ? fx : 1.0 - fx) * (dj ? fy : 1.0 - fy) * (dk ? fz : 1.0 - fz);
      const float* t = &this->Data[Offset(n, i0 + di, j0 + dj, k0 + dk)];
      for (int q = 0; q < 4; ++q)
      {
        sum[q] += w * t[q];
      }
    }
    for (int q = 0; q < 4; ++q)
    {
      rgba[q] = static_cast<float>(sum[q]);
    }
  }

  /** Float offset of texel (i, j, k) in a table of scalar resolution n. */
  static std::size_t Offset(int n, int i, int j, int k)
  {
    const std::size_t sn = static_cast<std::size_t>(n);
    return 4 * ((static_cast<std::size_t>(k) * sn + static_cast<std::size_t>(j)) * sn +
             static_cast<std::size_t>(i));
  }

private:
  /** A worker's buffers: the crossed bins and the per-length accumulators. */
  struct Scratch
  {
    std::vector<int> Bin;
    std::vector<double> Weight;
    std::vector<double> Absorb, Transmit, Transmittance, Colour;

    void Resize(std::size_t bins, std::size_t m)
    {
      this->Bin.reserve(bins + 1);
      this->Weight.reserve(bins + 1);
      this->Absorb.resize(m);
      this->Transmit.resize(m);
      this->Transmittance.resize(m);
      this->Colour.resize(3 * m);
    }
  };

  /** Texel space coordinate x in [0, size-1] to its cell start and fraction. */
  static void Cell(double x, int size, int& start, double& fraction)
  {
    start = std::min(static_cast<int>(x), size - 2);
    fraction = x - start;
  }

  /** Texel column (i, j, 0..M-1), by the attenuation recurrence (file doc). */
  static void Column(const TransferFunctionSamples& tf,
    int n,
    int m,
    double dl,
    int i,
    int j,
    Scratch& s,
    float* data)
  {
    const double uf = static_cast<double>(i) / static_cast<double>(n - 1);
    const double ub = static_cast<double>(j) / static_cast<double>(n - 1);
    s.Bin.clear();
    s.Weight.clear();
    detail::ForEachBinPart(tf.Bins,
      uf,
      ub,
      [&](int b, double w)
      {
        s.Bin.push_back(b);
        s.Weight.push_back(w);
      });
    const std::size_t layers = static_cast<std::size_t>(m);
    std::fill(s.Transmittance.begin(), s.Transmittance.end(), 1.0);
    std::fill(s.Colour.begin(), s.Colour.end(), 0.0);
    double depth = 0.0; // optical depth of one length step dl
    for (std::size_t k = 0; k < s.Bin.size(); ++k)
    {
      const std::size_t b = static_cast<std::size_t>(s.Bin[k]);
      const double tau = detail::SanitisedExtinction(tf.Extinction[b]);
      if (!(tau > 0.0) || s.Transmittance[1] == 0.0)
      {
        continue; // transparent, or everything behind is hidden at every length > 0
      }
      const double x = tau * (s.Weight[k] * dl);
      double e, a;
      detail::Attenuation(x, e, a);
      depth += x;
      const double cr = tf.Colour[3 * b], cg = tf.Colour[3 * b + 1], cb = tf.Colour[3 * b + 2];
      double absorb = a, transmit = e;
      for (std::size_t q = 1; q < layers; ++q)
      {
        const double weight = s.Transmittance[q] * absorb;
        s.Colour[3 * q] += weight * cr;
        s.Colour[3 * q + 1] += weight * cg;
        s.Colour[3 * q + 2] += weight * cb;
        s.Transmittance[q] *= transmit;
        absorb = a + e * absorb; // 1 - e^(q+1), no cancellation
        transmit *= e;           // e^(q+1)
      }
    }
    for (std::size_t q = 1; q < layers; ++q)
    {
      float* t = data + Offset(n, i, j, static_cast<int>(q));
      t[0] = static_cast<float>(s.Colour[3 * q]);
      t[1] = static_cast<float>(s.Colour[3 * q + 1]);
      t[2] = static_cast<float>(s.Colour[3 * q + 2]);
      t[3] = static_cast<float>(-std::expm1(-(static_cast<double>(q) * depth)));
    }
  }

  int ScalarResolution = 0;
  int LengthResolution = 0;
  double MaxLength = 0.0;
  std::vector<float> Data;
};

/**
 * A tabulated shading term for pre-integrated Gouraud shading (Mattausch
 * 2003, section 5.9): grey colour coefficient * x on bin centres x (x in
 * [0, 1] being (n.l) or (n.h)^n, interpolated linearly along the segment
 * like a scalar), constant extinction. Its table gives the shading term
 * integrated along the segment under that extinction's attenuation. Throws
 * std::invalid_argument for bins < 1, a non-finite coefficient or an
 * extinction that is negative or NaN (+inf allowed).
 */
inline TransferFunctionSamples MakeShadingTermSamples(double coefficient, double extinction, int bins)
{
  if (bins < 1)
  {
    throw std::invalid_argument("MakeShadingTermSamples: bins must be >= 1");
  }
  if (!std::isfinite(coefficient))
  {
    throw std::invalid_argument("MakeShadingTermSamples: coefficient must be finite");
  }
  if (!(extinction >= 0.0))
  {
    throw std::invalid_argument("MakeShadingTermSamples: extinction must be >= 0");
  }
  TransferFunctionSamples tf;
  tf.Bins = bins;
  tf.Colour.resize(3 * static_cast<std::size_t>(bins));
  tf.Extinction.assign(static_cast<std::size_t>(bins), static_cast<float>(extinction));
  for (int b = 0; b < bins; ++b)
  {
    const float grey = static_cast<float>(coefficient * BinCentre(b, bins));
    for (int q = 0; q < 3; ++q)
    {
      tf.Colour[3 * static_cast<std::size_t>(b) + static_cast<std::size_t>(q)] = grey;
    }
  }
  return tf;
}
} // namespace bcc

#endif
