/**
 * @file bccFourierTransform.h
 * @brief VTK-free discrete Fourier transform of any length: a mixed-radix
 *        Stockham FFT (radices 4, 2, 3, 5 and a direct odd-prime butterfly)
 *        for lengths with small prime factors, Bluestein's chirp-z
 *        algorithm (a convolution of a 2-3-5-smooth length) for the others;
 *        optionally only the first few outputs.
 *
 * Conventions: Forward computes X_m = sum_n x_n exp(-2 pi i m n / N),
 * Inverse computes x_n = (1/N) sum_m X_m exp(+2 pi i m n / N), so
 * Inverse(Forward(x)) = x. A transform built for `outputs` < N values writes
 * only the first `outputs` entries (m < outputs) and leaves the others as
 * they were.
 *
 * Mixed radix. The Stockham autosort formulation (Van Loan, "Computational
 * Frameworks for the Fast Fourier Transform", SIAM 1992, sections 1.7 and
 * 2.3): for N = r_1 r_2 ... r_k, pass j reads one buffer and writes the
 * other, one radix-r_j butterfly per output group followed by its twiddle
 * factors, so no digit reversal is needed, the innermost loop runs over
 * contiguous values and every twiddle factor comes from one table of the
 * N-th roots of unity. Radices 2, 3, 4 and 5 have written-out butterflies
 * (Van Loan, section 2.3, "small-n DFTs"); any other prime factor is summed
 * directly, its values paired as x_j +- x_(r-j) (about r^2 / 2 real
 * products per r values).
 *
 * Bluestein (Bluestein, "A linear filtering approach to the computation of
 * discrete Fourier transform", IEEE Trans. Audio Electroacoustics 18(4),
 * 1970): with m n = (m^2 + n^2 - (m - n)^2) / 2 and the chirp
 * b_n = exp(i pi n^2 / N), X_m = conj(b_m) sum_n (x_n conj(b_n)) b_(m-n),
 * a linear convolution of the N weighted inputs with the chirp at the lags
 * m - n in [-(N - 1), outputs - 1], computed as a cyclic one of any length
 * M >= N + outputs - 1 (so only the wanted outputs are free of wrap-around;
 * a half-length output needs 3N/2 instead of 2N). M is the 2-3-5-smooth
 * length of least estimated cost; a length is transformed directly when its
 * own factors make that cheaper than Bluestein's two transforms of length
 * M. The chirp's phase is reduced modulo 2N before the exponential (n^2
 * grows beyond the precision of its product with pi / N).
 *
 * A transform object is immutable after construction, so one object may
 * serve concurrent calls, each with its own scratch buffer
 * (ScratchSize() complex values).
 */
#ifndef bccFourierTransform_h
#define bccFourierTransform_h

#include <algorithm>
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

  /** Length n; outputs (0: n) of the values are computed (file doc). */
  explicit FourierTransform(std::size_t n, std::size_t outputs = 0)
    : N(n)
    , Outputs(outputs == 0 || outputs > n ? n : outputs)
  {
    if (n <= 1)
    {
      return;
    }
    const std::vector<std::size_t> own = Factorize(n);
    double best = Cost(n, own);
    std::size_t chosen = 0;
    // Bluestein's cost: two transforms of length M and three products per
    // value, at least 5 M (every pass costs at least 1 per value).
    for (std::size_t m = this->N + this->Outputs - 1; 5.0 * static_cast<double>(m) < best; ++m)
    {
      if (!IsSmooth(m))
      {
        continue;
      }
      const double cost = 2.0 * Cost(m, Factorize(m)) + 3.0 * static_cast<double>(m);
      if (cost < best)
      {
        best = cost;
        chosen = m;
      }
    }
    if (chosen == 0)
    {
      this->Radices = own;
      this->Roots = RootsOfUnity(n);
      return;
    }
    this->M = chosen;
    this->Radices = Factorize(this->M);
    this->Roots = RootsOfUnity(this->M);
    const double pi = 3.14159265358979323846;
    this->Chirp.resize(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      const std::size_t phase = (k * k) % (2 * n);
      this->Chirp[k] = std::polar(1.0, pi * static_cast<double>(phase) / static_cast<double>(n));
    }
    // The chirp at the lags 0 .. outputs - 1 and -(N - 1) .. -1 (cyclically),
    // transformed, with the inverse transform's 1/M folded in.
    this->ChirpSpectrum.assign(this->M, Complex(0.0, 0.0));
    for (std::size_t k = 0; k < this->Outputs; ++k)
    {
      this->ChirpSpectrum[k] = this->Chirp[k];
    }
    for (std::size_t k = 1; k < n; ++k)
    {
      this->ChirpSpectrum[this->M - k] = this->Chirp[k];
    }
    std::vector<Complex> work(this->M);
    this->Execute(this->ChirpSpectrum.data(), work.data(), false);
    for (Complex& v : this->ChirpSpectrum)
    {
      v /= static_cast<double>(this->M);
    }
  }

  std::size_t Size() const { return this->N; }

  /** The number of outputs a call writes (file doc). */
  std::size_t OutputSize() const { return this->Outputs; }

  /** The length of the FFTs a call runs: N, or Bluestein's convolution length. */
  std::size_t WorkLength() const { return this->M ? this->M : this->N; }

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
    for (std::size_t k = 0; k < this->Outputs; ++k)
    {
      x[k * stride] *= scale;
    }
  }

private:
  /** Prime factors, with pairs of 2 merged into 4s first. */
  static std::vector<std::size_t> Factorize(std::size_t n)
  {
    std::vector<std::size_t> radices;
    while (n % 4 == 0)
    {
      radices.push_back(4);
      n /= 4;
    }
    for (std::size_t p = 2; p * p <= n; ++p)
    {
      while (n % p == 0)
      {
        radices.push_back(p);
        n /= p;
      }
    }
    if (n > 1)
    {
      radices.push_back(n);
    }
    return radices;
  }

  static bool IsSmooth(std::size_t n)
  {
    for (std::size_t p : { 2u, 3u, 5u })
    {
      while (n % p == 0)
      {
        n /= p;
      }
    }
    return n == 1;
  }

  /** Estimated work of a mixed-radix transform (a radix-2 butterfly per value = 1). */
  static double Cost(std::size_t n, const std::vector<std::size_t>& radices)
  {
    double perValue = 0.0;
    for (std::size_t r : radices)
    {
      perValue += r == 2 ? 1.0 : (r == 4 ? 1.7 : (r == 3 ? 1.6 : (r == 5 ? 2.6 : 0.4 * r + 1.2)));
    }
    return perValue * static_cast<double>(n);
  }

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
   * One Stockham pass of radix R: in[q + s (p + j m)] (j < R) become
   * out[q + s (R p + k)], the radix-R DFT times the roots p k s of the length
   * n = R m s, for p < m, q < s (file doc). Values are interleaved real and
   * imaginary parts; sign is -1 for the inverse (conjugate roots). Complex
   * products are written out (no library NaN recovery on the hot path).
   */
  template <int R>
  static void Pass(
    const double* in, double* out, std::size_t s, std::size_t m, const double* w, double sign)
  {
    const std::size_t jump = 2 * s * m; // from a_j to a_(j+1)
    for (std::size_t p = 0; p < m; ++p)
    {
      const double* a = in + 2 * s * p;
      double* y = out + 2 * s * R * p;
      for (std::size_t q = 0; q < s; ++q)
      {
        double yr[R], yi[R];
        const double* x = a + 2 * q;
        if constexpr (R == 2)
        {
          yr[0] = x[0] + x[jump];
          yi[0] = x[1] + x[jump + 1];
          yr[R - 1] = x[0] - x[jump];
          yi[R - 1] = x[1] - x[jump + 1];
        }
        else if constexpr (R == 3)
        {
          const double* b = x + jump;
          const double* c = b + jump;
          const double h = 0.86602540378443864676; // sin(2 pi / 3)
          const double tr = b[0] + c[0], ti = b[1] + c[1];
          const double mr = x[0] - 0.5 * tr, mi = x[1] - 0.5 * ti;
          // y1 = m - i sign h (b - c), y2 = m + i sign h (b - c).
          const double nr = sign * h * (b[1] - c[1]);
          const double ni = -sign * h * (b[0] - c[0]);
          yr[0] = x[0] + tr;
          yi[0] = x[1] + ti;
          yr[1 % R] = mr + nr;
          yi[1 % R] = mi + ni;
          yr[R - 1] = mr - nr;
          yi[R - 1] = mi - ni;
        }
        else if constexpr (R == 4)
        {
          const double* b = x + jump;
          const double* c = b + jump;
          const double* d = c + jump;
          const double apcr = x[0] + c[0], apci = x[1] + c[1];
          const double amcr = x[0] - c[0], amci = x[1] - c[1];
          const double bpdr = b[0] + d[0], bpdi = b[1] + d[1];
          // -i (b - d) forward, +i (b - d) inverse.
          const double jr = sign * (b[1] - d[1]);
          const double ji = -sign * (b[0] - d[0]);
          yr[0] = apcr + bpdr;
          yi[0] = apci + bpdi;
          yr[1 % R] = amcr + jr;
          yi[1 % R] = amci + ji;
          yr[2 % R] = apcr - bpdr;
          yi[2 % R] = apci - bpdi;
          yr[R - 1] = amcr - jr;
          yi[R - 1] = amci - ji;
        }
        else
        {
          static_assert(R == 5, "radix 2, 3, 4 or 5");
          const double* b = x + jump;
          const double* c = b + jump;
          const double* d = c + jump;
          const double* e = d + jump;
          const double c1 = 0.30901699437494742410, c2 = -0.80901699437494742410; // cos 2 pi k / 5
          const double s1 = 0.95105651629515357212, s2 = 0.58778525229247312917; // sin 2 pi k / 5
          const double t1r = b[0] + e[0], t1i = b[1] + e[1];
          const double t2r = c[0] + d[0], t2i = c[1] + d[1];
          const double t3r = b[0] - e[0], t3i = b[1] - e[1];
          const double t4r = c[0] - d[0], t4i = c[1] - d[1];
          const double m1r = x[0] + c1 * t1r + c2 * t2r, m1i = x[1] + c1 * t1i + c2 * t2i;
          const double m2r = x[0] + c2 * t1r + c1 * t2r, m2i = x[1] + c2 * t1i + c1 * t2i;
          const double n1r = s1 * t3r + s2 * t4r, n1i = s1 * t3i + s2 * t4i;
          const double n2r = s2 * t3r - s1 * t4r, n2i = s2 * t3i - s1 * t4i;
          // y1, y4 = m1 -+ i sign n1; y2, y3 = m2 -+ i sign n2.
          yr[0] = x[0] + t1r + t2r;
          yi[0] = x[1] + t1i + t2i;
          yr[1 % R] = m1r + sign * n1i;
          yi[1 % R] = m1i - sign * n1r;
          yr[R - 1] = m1r - sign * n1i;
          yi[R - 1] = m1i + sign * n1r;
          yr[2 % R] = m2r + sign * n2i;
          yi[2 % R] = m2i - sign * n2r;
          yr[3 % R] = m2r - sign * n2i;
          yi[3 % R] = m2i + sign * n2r;
        }
        y[2 * q] = yr[0];
        y[2 * q + 1] = yi[0];
        for (int k = 1; k < R; ++k)
        {
          const std::size_t root = 2 * p * static_cast<std::size_t>(k) * s;
          const double wr = w[root], wi = sign * w[root + 1];
          y[2 * (q + s * k)] = yr[k] * wr - yi[k] * wi;
          y[2 * (q + s * k) + 1] = yr[k] * wi + yi[k] * wr;
        }
      }
    }
  }

  /**
   * Pass of any odd radix r (a prime above 5) by the direct sum, with the
   * values paired as x_j +- x_(r-j) so that y_k and y_(r-k) share their
   * cosine and sine sums (about r^2 / 2 real products per r complex
   * values); the roots of order r are those of n at multiples of n / r.
   */
  static void GenericPass(const double* in, double* out, std::size_t r, std::size_t s,
    std::size_t m, const double* w, std::size_t n, double sign)
  {
    const std::size_t rootStep = n / r, half = (r - 1) / 2, jump = 2 * s * m;
    // cos and sin of 2 pi t / r, t < r.
    std::vector<double> cosine(r), sine(r), sums(2 * r), differences(2 * r);
    for (std::size_t t = 0; t < r; ++t)
    {
      cosine[t] = w[2 * t * rootStep];
      sine[t] = -w[2 * t * rootStep + 1];
    }
    for (std::size_t p = 0; p < m; ++p)
    {
      for (std::size_t q = 0; q < s; ++q)
      {
        const double* x = in + 2 * (q + s * p);
        double y0r = x[0], y0i = x[1];
        for (std::size_t j = 1; j <= half; ++j)
        {
          const double* a = x + j * jump;
          const double* b = x + (r - j) * jump;
          sums[2 * j] = a[0] + b[0];
          sums[2 * j + 1] = a[1] + b[1];
          differences[2 * j] = a[0] - b[0];
          differences[2 * j + 1] = a[1] - b[1];
          y0r += sums[2 * j];
          y0i += sums[2 * j + 1];
        }
        double* y = out + 2 * (q + s * r * p);
        y[0] = y0r;
        y[1] = y0i;
        for (std::size_t k = 1; k <= half; ++k)
        {
          // a = x_0 + sum_j cos(2 pi j k / r) s_j, b = sum_j sin(2 pi j k / r) d_j;
          // y_k = a - i sign b, y_(r-k) = a + i sign b.
          double ar = x[0], ai = x[1], br = 0.0, bi = 0.0;
          std::size_t t = 0;
          for (std::size_t j = 1; j <= half; ++j)
          {
            t += k;
            t -= t >= r ? r : 0;
            ar += cosine[t] * sums[2 * j];
            ai += cosine[t] * sums[2 * j + 1];
            br += sine[t] * differences[2 * j];
            bi += sine[t] * differences[2 * j + 1];
          }
          const double values[2][2] = { { ar + sign * bi, ai - sign * br },
            { ar - sign * bi, ai + sign * br } };
          const std::size_t outputs[2] = { k, r - k };
          for (int v = 0; v < 2; ++v)
          {
            // Times the twiddle factor, root p k s of n.
            const std::size_t root = 2 * p * outputs[v] * s;
            const double wr = w[root], wi = sign * w[root + 1];
            y[2 * s * outputs[v]] = values[v][0] * wr - values[v][1] * wi;
            y[2 * s * outputs[v] + 1] = values[v][0] * wi + values[v][1] * wr;
          }
        }
      }
    }
  }

  /**
   * The transform of the WorkLength() contiguous values x (its radices),
   * with work (as many values) as the other buffer of the Stockham passes
   * (file doc; the conjugate roots when inverse, no 1/n); the result ends in x.
   */
  void Execute(Complex* x, Complex* work, bool inverse) const
  {
    const std::size_t n = this->WorkLength();
    const double sign = inverse ? -1.0 : 1.0;
    const double* w = reinterpret_cast<const double*>(this->Roots.data());
    double* in = reinterpret_cast<double*>(x);
    double* out = reinterpret_cast<double*>(work);
    std::size_t s = 1;
    for (std::size_t r : this->Radices)
    {
      const std::size_t m = n / (s * r);
      switch (r)
      {
        case 2:
          Pass<2>(in, out, s, m, w, sign);
          break;
        case 3:
          Pass<3>(in, out, s, m, w, sign);
          break;
        case 4:
          Pass<4>(in, out, s, m, w, sign);
          break;
        case 5:
          Pass<5>(in, out, s, m, w, sign);
          break;
        default:
          GenericPass(in, out, r, s, m, w, n, sign);
      }
      s *= r;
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

  /** a *= conj(b), written out. */
  static void MultiplyConjugate(Complex& a, const Complex& b)
  {
    a = Complex(a.real() * b.real() + a.imag() * b.imag(), a.imag() * b.real() - a.real() * b.imag());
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
      this->Execute(scratch, scratch + this->N, inverse);
      for (std::size_t k = 0; k < this->Outputs; ++k)
      {
        x[k * stride] = scratch[k];
      }
      return;
    }
    // The inverse transform is the conjugate of the forward one of the conjugate.
    for (std::size_t k = 0; k < this->N; ++k)
    {
      scratch[k] = inverse ? std::conj(x[k * stride]) : x[k * stride];
      MultiplyConjugate(scratch[k], this->Chirp[k]);
    }
    std::fill(scratch + this->N, scratch + this->M, Complex(0.0, 0.0));
    this->Execute(scratch, scratch + this->M, false);
    for (std::size_t k = 0; k < this->M; ++k)
    {
      Multiply(scratch[k], this->ChirpSpectrum[k]);
    }
    this->Execute(scratch, scratch + this->M, true);
    for (std::size_t k = 0; k < this->Outputs; ++k)
    {
      Complex v = scratch[k];
      MultiplyConjugate(v, this->Chirp[k]);
      x[k * stride] = inverse ? std::conj(v) : v;
    }
  }

  std::size_t N;
  std::size_t Outputs;
  std::size_t M = 0; // Bluestein's convolution length (0: transformed directly)
  std::vector<std::size_t> Radices; // of the length the passes run (WorkLength)
  std::vector<Complex> Roots; // the WorkLength()-th roots of unity
  std::vector<Complex> Chirp;
  std::vector<Complex> ChirpSpectrum;
};
}

#endif
