/**
 * @class   vtkBCCAnalyticField
 * @brief   analytic scalar test fields with exact gradients
 *
 * The continuous "truth" against which the suite measures reconstruction
 * quality (design.md, measurement protocol). Every field is defined on all of
 * R^3; the test box is [-1,1]^3.
 *
 * Fields (FieldType; the enum documents each one's formula and spectrum):
 * MARSCHNER_LOBB (Marschner & Lobb, IEEE Visualization '94), SPHERE,
 * RADIAL_CHIRP, GAUSSIAN_BLOBS, LINEAR, QUADRATIC, ISOTROPIC_WAVES (the
 * isotropic band-limited field of the BCC/CC comparisons; Theussl et al.
 * 2001) and PLANE_WAVE.
 *
 * Evaluate() and EvaluateGradient() read the object only: any number of
 * threads may call them concurrently, as long as no property is changed at
 * the same time. The blob parameters are recomputed by the setters that
 * change them, never during evaluation.
 *
 * @sa vtkBCCAnalyticSource
 */
#ifndef vtkBCCAnalyticField_h
#define vtkBCCAnalyticField_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkObject.h"

#include <string> // For ValidateParameters
#include <vector> // For the blob parameters

class VTKBCCFILTERS_EXPORT vtkBCCAnalyticField : public vtkObject
{
public:
  static vtkBCCAnalyticField* New();
  vtkTypeMacro(vtkBCCAnalyticField, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The fields (parameter defaults in parentheses):
   * - MARSCHNER_LOBB (Marschner & Lobb, "An evaluation of reconstruction
   *   filters for volume rendering", Proc. IEEE Visualization '94, pp. 100-107,
   *   eq. of their test signal):
   *     f(x,y,z) = (1 - sin(pi z / 2) + alpha (1 + rho(sqrt(x^2 + y^2)))) / (2 (1 + alpha)),
   *     rho(r)   = cos(2 pi f_M cos(pi r / 2)),
   *   with f_M = MarschnerLobbFM (6) and alpha = MarschnerLobbAlpha (0.25).
   *   Its range is [0, 1] on [-1,1]^3.
   * - SPHERE: the signed distance |x| - SphereRadius (0.75). Its gradient
   *   x / |x| is undefined at the origin, where (0, 0, 0) is returned.
   * - RADIAL_CHIRP: cos(c^2 r^2), c = ChirpC, r = |x|. The phase c^2 r^2 has
   *   gradient 2 c^2 x, so the local frequency is the vector c^2 x / pi (cycles
   *   per unit length), of length c^2 r / pi; it is largest at the corners of
   *   [-1,1]^3 (r = sqrt(3)). The default c = 5 puts that corner frequency at
   *   25 sqrt(3) / pi = 13.8 cycles/unit, 88% of the Nyquist radius
   *   1 / (2 h) = 15.75 of a 64^3 Cartesian grid on [-1,1]^3 (h = 2/63). The
   *   whole local spectrum thus lies inside the sphere inscribed in the CC
   *   Nyquist cube, which is also (to 0.1%) the sphere inscribed in the Nyquist
   *   rhombic dodecahedron of the equivalent BCC lattice 45x45x90 (T = 2/44.5,
   *   inscribed radius 1 / (sqrt(2) T) = 15.73; Theussl et al. 2001): hard near
   *   the corners, yet representable on both lattices.
   * - GAUSSIAN_BLOBS: sum_i a_i exp(-|x - c_i|^2 / (2 s_i^2)) over
   *   NumberOfBlobs blobs drawn deterministically from std::mt19937(BlobSeed)
   *   (the raw 32-bit outputs, so the blobs are the same with every standard
   *   library): centres c_i uniform in [-0.7, 0.7]^3, amplitudes a_i uniform in
   *   [0.5, 1], widths s_i = BlobWidth * u with u uniform in [0.75, 1.25].
   *   The default BlobWidth 0.15 keeps the spectrum (exp(-2 pi^2 s^2 |k|^2))
   *   below 1e-30 at the Nyquist radius of a 64^3 grid on [-1,1]^3.
   * - LINEAR: a x + b y + c z + d with LinearCoefficients (a, b, c, d).
   * - QUADRATIC: q0 x^2 + q1 y^2 + q2 z^2 + q3 xy + q4 yz + q5 xz + q6 x +
   *   q7 y + q8 z + q9 with QuadraticCoefficients q0..q9.
   * - ISOTROPIC_WAVES: an isotropic band-limited field, a sum of N =
   *   NumberOfWaveDirections plane waves of one wave number k = WaveNumber
   *   (radians per unit length) whose directions d_n spread evenly over the
   *   sphere:
   *     f(x) = sqrt(2 / N) sum_n cos(k d_n . x + phi_n),
   *   d_n the Fibonacci sphere (z_n = 1 - (2n + 1) / N, azimuth n times the
   *   golden angle pi (3 - sqrt(5)), n = 0 .. N-1) and phases phi_n uniform in
   *   [0, 2 pi) from std::mt19937(WaveSeed) (raw 32-bit outputs u:
   *   phi = 2 pi (u + 0.5) / 2^32). The factor makes its mean square over
   *   space 1 (RMS 1). Its spectrum is the sphere |omega| = k: with k h <
   *   pi it lies inside the Nyquist cube of a Cartesian grid of spacing h, and
   *   with k T < sqrt(2) pi inside the Nyquist rhombic dodecahedron of a BCC
   *   lattice of cube edge T (inscribed radius sqrt(2) pi / T).
   * - PLANE_WAVE: one wave cos(k d . x + phi) with k = WaveNumber, d =
   *   PlaneWaveDirection normalised and phi = PlaneWavePhase (RMS 1/sqrt(2)).
   */
  enum FieldTypes
  {
    MARSCHNER_LOBB = 0,
    SPHERE = 1,
    RADIAL_CHIRP = 2,
    GAUSSIAN_BLOBS = 3,
    LINEAR = 4,
    QUADRATIC = 5,
    ISOTROPIC_WAVES = 6,
    PLANE_WAVE = 7
  };

  ///@{
  /**
   * The field to evaluate (default MARSCHNER_LOBB).
   */
  vtkSetClampMacro(FieldType, int, MARSCHNER_LOBB, PLANE_WAVE);
  vtkGetMacro(FieldType, int);
  void SetFieldTypeToMarschnerLobb() { this->SetFieldType(MARSCHNER_LOBB); }
  void SetFieldTypeToSphere() { this->SetFieldType(SPHERE); }
  void SetFieldTypeToRadialChirp() { this->SetFieldType(RADIAL_CHIRP); }
  void SetFieldTypeToGaussianBlobs() { this->SetFieldType(GAUSSIAN_BLOBS); }
  void SetFieldTypeToLinear() { this->SetFieldType(LINEAR); }
  void SetFieldTypeToQuadratic() { this->SetFieldType(QUADRATIC); }
  void SetFieldTypeToIsotropicWaves() { this->SetFieldType(ISOTROPIC_WAVES); }
  void SetFieldTypeToPlaneWave() { this->SetFieldType(PLANE_WAVE); }
  /** "MarschnerLobb", "Sphere", "RadialChirp", "GaussianBlobs", "Linear", "Quadratic",
   * "IsotropicWaves", "PlaneWave". */
  const char* GetFieldTypeAsString();
  static const char* GetFieldTypeAsString(int fieldType);
  ///@}

  ///@{
  /**
   * Marschner-Lobb parameters f_M (default 6) and alpha (default 0.25).
   */
  vtkSetMacro(MarschnerLobbFM, double);
  vtkGetMacro(MarschnerLobbFM, double);
  vtkSetMacro(MarschnerLobbAlpha, double);
  vtkGetMacro(MarschnerLobbAlpha, double);
  ///@}

  ///@{
  /**
   * Radius R of the sphere's signed distance |x| - R (default 0.75).
   */
  vtkSetMacro(SphereRadius, double);
  vtkGetMacro(SphereRadius, double);
  ///@}

  ///@{
  /**
   * The chirp constant c of cos(c^2 r^2) (default 5; see the class comment).
   */
  vtkSetMacro(ChirpC, double);
  vtkGetMacro(ChirpC, double);
  ///@}

  ///@{
  /**
   * Gaussian blobs: count (default 8, clamped to [1, 1024]), seed of the
   * std::mt19937 that places them (default 1) and nominal width (default
   * 0.15, clamped to be positive). Changing them recomputes the blobs.
   */
  void SetNumberOfBlobs(int count);
  vtkGetMacro(NumberOfBlobs, int);
  void SetBlobSeed(unsigned int seed);
  vtkGetMacro(BlobSeed, unsigned int);
  void SetBlobWidth(double width);
  vtkGetMacro(BlobWidth, double);
  ///@}

  ///@{
  /**
   * Coefficients (a, b, c, d) of the linear field a x + b y + c z + d
   * (default 1, 1, 1, 0).
   */
  vtkSetVector4Macro(LinearCoefficients, double);
  vtkGetVector4Macro(LinearCoefficients, double);
  ///@}

  ///@{
  /**
   * Coefficients q0..q9 of the quadratic field (order in the class comment;
   * default x^2 + y^2 + z^2).
   */
  void SetQuadraticCoefficients(const double q[10]);
  void GetQuadraticCoefficients(double q[10]);
  double* GetQuadraticCoefficients() VTK_SIZEHINT(10) { return this->QuadraticCoefficients; }
  ///@}

  ///@{
  /**
   * Wave number k (radians per unit length, default 20: k h = 0.635 on a
   * 64^3 Cartesian grid of [-1,1]^3) of ISOTROPIC_WAVES and PLANE_WAVE.
   */
  vtkSetMacro(WaveNumber, double);
  vtkGetMacro(WaveNumber, double);
  ///@}

  ///@{
  /**
   * ISOTROPIC_WAVES: the number of directions N (default 300, clamped to
   * [1, 100000]) and the seed of the std::mt19937 that draws the phases
   * (default 1). Changing them recomputes the waves.
   */
  void SetNumberOfWaveDirections(int count);
  vtkGetMacro(NumberOfWaveDirections, int);
  void SetWaveSeed(unsigned int seed);
  vtkGetMacro(WaveSeed, unsigned int);
  ///@}

  ///@{
  /**
   * ISOTROPIC_WAVES: the unit direction d_n and the phase phi_n of wave n
   * (n in [0, NumberOfWaveDirections)).
   */
  void GetWaveDirection(int n, double direction[3]);
  double GetWavePhase(int n);
  ///@}

  ///@{
  /**
   * PLANE_WAVE: the direction (normalised when evaluated; default (1, 0, 0),
   * must not be zero) and the phase (radians, default 0).
   */
  vtkSetVector3Macro(PlaneWaveDirection, double);
  vtkGetVector3Macro(PlaneWaveDirection, double);
  vtkSetMacro(PlaneWavePhase, double);
  vtkGetMacro(PlaneWavePhase, double);
  ///@}

  ///@{
  /**
   * Blob k's centre, amplitude and width (k in [0, NumberOfBlobs)).
   */
  void GetBlobCenter(int k, double center[3]);
  double GetBlobAmplitude(int k);
  double GetBlobSigma(int k);
  ///@}

  ///@{
  /**
   * Value of the field at x. Thread-safe (see the class comment).
   */
  double Evaluate(const double x[3]) const;
  double EvaluateAt(double x, double y, double z) const
  {
    const double p[3] = { x, y, z };
    return this->Evaluate(p);
  }
  ///@}

  /**
   * Exact gradient of the field at x. Thread-safe.
   */
  void EvaluateGradient(const double x[3], double g[3]) const;

  /**
   * Empty when the parameters of the current field type are usable (finite,
   * positive where they must be), otherwise the reason.
   */
  std::string ValidateParameters() const;

protected:
  vtkBCCAnalyticField();
  ~vtkBCCAnalyticField() override;

  int FieldType = MARSCHNER_LOBB;
  double MarschnerLobbFM = 6.0;
  double MarschnerLobbAlpha = 0.25;
  double SphereRadius = 0.75;
  double ChirpC = 5.0;
  int NumberOfBlobs = 8;
  unsigned int BlobSeed = 1;
  double BlobWidth = 0.15;
  double LinearCoefficients[4] = { 1.0, 1.0, 1.0, 0.0 };
  double QuadraticCoefficients[10] = { 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  double WaveNumber = 20.0;
  int NumberOfWaveDirections = 300;
  unsigned int WaveSeed = 1;
  double PlaneWaveDirection[3] = { 1.0, 0.0, 0.0 };
  double PlaneWavePhase = 0.0;

private:
  vtkBCCAnalyticField(const vtkBCCAnalyticField&) = delete;
  void operator=(const vtkBCCAnalyticField&) = delete;

  struct Blob
  {
    double Center[3];
    double Amplitude;
    double Sigma;
  };
  void BuildBlobs();
  std::vector<Blob> Blobs;

  struct Wave
  {
    double Direction[3];
    double Phase;
  };
  void BuildWaves();
  std::vector<Wave> Waves;
  void PlaneWaveUnitDirection(double d[3]) const;
};

#endif
