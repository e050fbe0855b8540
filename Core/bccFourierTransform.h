/**
 * @file bccFourierTransform.h
 * @brief VTK-free discrete Fourier transform of any length: a Stockham
 *        radix-4 FFT (one radix-2 pass for odd powers) for powers of two,
 *        Bluestein's chirp-z algorithm (a power-of-two convolution) for every
 *        other length.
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
 * Power-of-two lengths use the Stockham autosort formulation (Van Loan,
 * "Computational Frameworks for the Fast Fourier Transform", SIAM 1992,
 * section 1.7): each pass reads one buffer and writes the other, so no bit
 * reversal is needed, the innermost loop runs over contiguous values and
 * every twiddle factor comes from one table of the N-th roots of unity.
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
#include <algorithm>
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
      this->Roots = RootsOfUnity(n);
      return;
    }
    this->M = 1;
    while (this->M < 2 * n - 1)
    {
      this->M <<= 1;
    }
    this->Roots = RootsOfUnity(this->M);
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
    std::vector<Complex> work(this->M);
    PowerOfTwo(this->ChirpSpectrum.data(), work.data(), this->M, this->Roots, false);
  }

  std::size_t Size() const { return this->N; }

  /** Complex values of scratch space a call needs. */
  std::size_t ScratchSize() const { return 2 * (this->M > this->N ? this->M : this->N); }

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

  /** exp(-2 pi i k / n), k < n. */
  static std::vector<Complex> RootsOfUnity(std::size_t n)
  {
    std::vector<Complex> roots(n);
    const double pi = 3.14159265358979323846;
    for (std::size_t k = 0; k < n; ++k)
    {
      roots[k] = std::polar(1.0, -2.0 * pi * static_cast<double>(k) / static_cast<double>(n));
    }
    return roots;
  }

  /**
   * The transform of the n (a power of two) contiguous values x, with work
   * (n values) as the other buffer of the Stockham passes (file doc; the
   * conjugate roots when inverse, no 1/n); the result ends in x. Complex
   * products are written out (no library NaN recovery on the hot path).
   */
  static void PowerOfTwo(
    Complex* x, Complex* work, std::size_t n, const std::vector<Complex>& roots, bool inverse)
  {
    if (n <= 1)
    {
      return;
    }
    const double sign = inverse ? -1.0 : 1.0;
    const double* w = reinterpret_cast<const double*>(roots.data());
    // Pass with sub-transform length l = n / s: x[q + s (p + j l / r)] (j < r) become
    // y[q + s (r p + j)], times the roots p j s of n, for p < l / r and q < s.
    double* in = reinterpret_cast<double*>(x);
    double* out = reinterpret_cast<double*>(work);
    std::size_t s = 1;
    for (std::size_t l = n; l > 1; s *= (l == 2 ? 2 : 4), l /= (l == 2 ? 2 : 4))
    {
      if (l == 2)
      {
        // The last pass of an odd power of two (no twiddles).
        for (std::size_t q = 0; q < s; ++q)
        {
          const double ar = in[2 * q], ai = in[2 * q + 1];
          const double br = in[2 * (q + s)], bi = in[2 * (q + s) + 1];
          out[2 * q] = ar + br;
          out[2 * q + 1] = ai + bi;
          out[2 * (q + s)] = ar - br;
          out[2 * (q + s) + 1] = ai - bi;
        }
      }
      else
      {
        const std::size_t quarter = l / 4;
        for (std::size_t p = 0; p < quarter; ++p)
        {
          const double w1r = w[2 * p * s], w1i = sign * w[2 * p * s + 1];
          const double w2r = w[4 * p * s], w2i = sign * w[4 * p * s + 1];
          const double w3r = w[6 * p * s], w3i = sign * w[6 * p * s + 1];
          const double* a = in + 2 * s * p;
          const double* b = in + 2 * s * (p + quarter);
          const double* c = in + 2 * s * (p + 2 * quarter);
          const double* d = in + 2 * s * (p + 3 * quarter);
          double* y = out + 2 * s * 4 * p;
          for (std::size_t q = 0; q < s; ++q)
          {
            const double apcr = a[2 * q] + c[2 * q], apci = a[2 * q + 1] + c[2 * q + 1];
            const double amcr = a[2 * q] - c[2 * q], amci = a[2 * q + 1] - c[2 * q + 1];
            const double bpdr = b[2 * q] + d[2 * q], bpdi = b[2 * q + 1] + d[2 * q + 1];
            // -i (b - d) forward, +i (b - d) inverse.
            const double jr = sign * (b[2 * q + 1] - d[2 * q + 1]);
            const double ji = -sign * (b[2 * q] - d[2 * q]);
            const double y1r = amcr + jr, y1i = amci + ji;
            const double y2r = apcr - bpdr, y2i = apci - bpdi;
            const double y3r = amcr - jr, y3i = amci - ji;
            y[2 * q] = apcr + bpdr;
            y[2 * q + 1] = apci + bpdi;
            y[2 * (q + s)] = y1r * w1r - y1i * w1i;
            y[2 * (q + s) + 1] = y1r * w1i + y1i * w1r;
            y[2 * (q + 2 * s)] = y2r * w2r - y2i * w2i;
            y[2 * (q + 2 * s) + 1] = y2r * w2i + y2i * w2r;
            y[2 * (q + 3 * s)] = y3r * w3r - y3i * w3i;
            y[2 * (q + 3 * s) + 1] = y3r * w3i + y3i * w3r;
          }
        }
      }
      std::swap(in, out);
    }
    if (in != reinterpret_cast<double*>(x))
    {
      std::copy(in, in + 2 * n, reinterpret_cast<double*>(x));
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
      PowerOfTwo(scratch, scratch + this->N, this->N, this->Roots, inverse);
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
    PowerOfTwo(scratch, scratch + this->M, this->M, this->Roots, false);
    for (std::size_t k = 0; k < this->M; ++k)
    {
      Multiply(scratch[k], this->ChirpSpectrum[k]);
    }
    PowerOfTwo(scratch, scratch + this->M, this->M, this->Roots, true);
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
  std::vector<Complex> Roots; // the power-of-two length's roots of unity (PowerOfTwo)
  std::vector<Complex> Chirp;
  std::vector<Complex> ChirpSpectrum;
};
}

#endif
