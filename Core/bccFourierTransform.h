/**
 * @file bccFourierTransform.h
 * @brief VTK-free discrete Fourier transform of any length: the in-place
 *        iterative radix-2 FFT for powers of two, Bluestein's chirp-z
 *        algorithm (a radix-2 convolution) for every other length.
 *
 * Conventions: Forward computes X_m = sum_n x_n exp(-2 pi i m n / N),
 * Inverse computes x_n = (1/N) sum_m X_m exp(+2 pi i m n / N), so
 * Inverse(Forward(x)) = x.
 *
 * Bluestein (Bluestein, "A linear filtering approach to the computation of
 * discrete Fourier transform", IEEE Trans. Audio Electroacoustics 18(4),
 * 1970): with m n = (m^2 + n^2 - (m - n)^2) / 2 and the chirp
 * b_n = exp(i pi n^2 / N), X_m = conj(b_m) sum_n (x_n conj(b_n)) b_(m-n),
 * a linear convolution computed with radix-2 FFTs of a power-of-two length
 * M >= 2N - 1. The chirp's phase is reduced modulo 2N before the
 * exponential (n^2 grows beyond the precision of its product with pi / N).
 *
 * A transform object is immutable after construction, so one object may
 * serve concurrent calls, each with its own scratch buffer
 * (ScratchSize() complex values).
 */
#ifndef bccFourierTransform_h
#define bccFourierTransform_h

#include <cmath>
#include <complex>
#include <cstddef>
#include <utility>
#include <vector>

namespace bcc
{
/** Complex DFT of one fixed length (file doc). */
class FourierTransform
{
public:
  using Complex = std::complex<double>;

  explicit FourierTransform(std::size_t n)
    : N(n)
  {
    if (n <= 1 || IsPowerOfTwo(n))
    {
      this->Twiddles = RadixTwoTwiddles(n);
      this->Swaps = BitReversal(n);
      return;
    }
    this->M = 1;
    while (this->M < 2 * n - 1)
    {
      this->M <<= 1;
    }
    this->Twiddles = RadixTwoTwiddles(this->M);
    this->Swaps = BitReversal(this->M);
    const double pi = 3.14159265358979323846;
    this->Chirp.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      const std::size_t phase = (k * k) % (2 * n);
      this->Chirp[k] = std::polar(1.0, pi * static_cast<double>(phase) / static_cast<double>(n));
    }
    this->ChirpSpectrum.assign(this->M, Complex(0.0, 0.0));
    this->ChirpSpectrum[0] = this->Chirp[0];
    for (std::size_t k = 1; k < n; ++k)
    {
      this->ChirpSpectrum[k] = this->ChirpSpectrum[this->M - k] = this->Chirp[k];
    }
    RadixTwo(this->ChirpSpectrum.data(), this->M, this->Twiddles, this->Swaps, false);
  }

  std::size_t Size() const { return this->N; }

  /** Complex values of scratch space a call needs. */
  std::size_t ScratchSize() const { return this->M > this->N ? this->M : this->N; }

  /** In-place forward transform of x[0], x[stride], ..., x[(N - 1) stride]. */
  void Forward(Complex* x, std::size_t stride, Complex* scratch) const
  {
    this->Transform(x, stride, scratch, false);
  }

  /** In-place inverse transform (with the 1/N factor). */
  void Inverse(Complex* x, std::size_t stride, Complex* scratch) const
  {
    this->Transform(x, stride, scratch, true);
    const double scale = 1.0 / static_cast<double>(this->N);
    for (std::size_t k = 0; k < this->N; ++k)
    {
      x[k * stride] *= scale;
    }
  }

private:
  static bool IsPowerOfTwo(std::size_t n) { return (n & (n - 1)) == 0; }

  /** exp(-2 pi i k / n), k < n / 2. */
  static std::vector<Complex> RadixTwoTwiddles(std::size_t n)
  {
    std::vector<Complex> twiddles(n / 2);
    const double pi = 3.14159265358979323846;
    for (std::size_t k = 0; k < n / 2; ++k)
    {
      twiddles[k] = std::polar(1.0, -2.0 * pi * static_cast<double>(k) / static_cast<double>(n));
    }
    return twiddles;
  }

  /** The bit-reversal swaps of length n: pairs (i, j), i < j. */
  static std::vector<std::pair<unsigned, unsigned>> BitReversal(std::size_t n)
  {
    std::vector<std::pair<unsigned, unsigned>> swaps;
    for (std::size_t i = 1, j = 0; i < n; ++i)
    {
      std::size_t bit = n >> 1;
      for (; j & bit; bit >>= 1)
      {
        j ^= bit;
      }
      j ^= bit;
      if (i < j)
      {
        swaps.emplace_back(static_cast<unsigned>(i), static_cast<unsigned>(j));
      }
    }
    return swaps;
  }

  /**
   * In-place iterative radix-2 FFT of contiguous data of length twiddles.size() * 2
   * (conjugate twiddles when inverse); complex products written out (no
   * library NaN recovery on the hot path).
   */
  static void RadixTwo(Complex* x, std::size_t n, const std::vector<Complex>& twiddles,
    const std::vector<std::pair<unsigned, unsigned>>& swaps, bool inverse)
  {
    for (const auto& s : swaps)
    {
      std::swap(x[s.first], x[s.second]);
    }
    double* d = reinterpret_cast<double*>(x);
    const double* t = reinterpret_cast<const double*>(twiddles.data());
    const double sign = inverse ? -1.0 : 1.0;
    for (std::size_t length = 2; length <= n; length <<= 1)
    {
      const std::size_t half = length / 2, step = n / length;
      for (std::size_t start = 0; start < n; start += length)
      {
        double* u = d + 2 * start;
        double* v = d + 2 * (start + half);
        for (std::size_t k = 0; k < half; ++k)
        {
          const double wr = t[2 * k * step], wi = sign * t[2 * k * step + 1];
          const double vr = v[2 * k] * wr - v[2 * k + 1] * wi;
          const double vi = v[2 * k] * wi + v[2 * k + 1] * wr;
          const double ur = u[2 * k], ui = u[2 * k + 1];
          u[2 * k] = ur + vr;
          u[2 * k + 1] = ui + vi;
          v[2 * k] = ur - vr;
          v[2 * k + 1] = ui - vi;
        }
      }
    }
  }

  /** a *= b, written out. */
  static void Multiply(Complex& a, const Complex& b)
  {
    a = Complex(a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real());
  }

  void Transform(Complex* x, std::size_t stride, Complex* scratch, bool inverse) const
  {
    if (this->N <= 1)
    {
      return;
    }
    if (this->Chirp.empty())
    {
      for (std::size_t k = 0; k < this->N; ++k)
      {
        scratch[k] = x[k * stride];
      }
      RadixTwo(scratch, this->N, this->Twiddles, this->Swaps, inverse);
      for (std::size_t k = 0; k < this->N; ++k)
      {
        x[k * stride] = scratch[k];
      }
      return;
    }
    // The inverse transform is the conjugate of the forward one of the conjugate.
    for (std::size_t k = 0; k < this->N; ++k)
    {
      scratch[k] = inverse ? std::conj(x[k * stride]) : x[k * stride];
      Multiply(scratch[k], std::conj(this->Chirp[k]));
    }
    for (std::size_t k = this->N; k < this->M; ++k)
    {
      scratch[k] = Complex(0.0, 0.0);
    }
    RadixTwo(scratch, this->M, this->Twiddles, this->Swaps, false);
    for (std::size_t k = 0; k < this->M; ++k)
    {
      Multiply(scratch[k], this->ChirpSpectrum[k]);
    }
    RadixTwo(scratch, this->M, this->Twiddles, this->Swaps, true);
    const double scale = 1.0 / static_cast<double>(this->M);
    for (std::size_t k = 0; k < this->N; ++k)
    {
      Complex v = scratch[k] * scale;
      Multiply(v, std::conj(this->Chirp[k]));
      x[k * stride] = inverse ? std::conj(v) : v;
    }
  }

  std::size_t N;
  std::size_t M = 0; // Bluestein's convolution length (0 for radix-2 lengths)
  std::vector<Complex> Twiddles;
  std::vector<std::pair<unsigned, unsigned>> Swaps; // bit reversal of the radix-2 length
  std::vector<Complex> Chirp;
  std::vector<Complex> ChirpSpectrum;
};
}

#endif
