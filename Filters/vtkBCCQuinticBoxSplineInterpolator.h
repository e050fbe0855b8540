/**
 * @class   vtkBCCQuinticBoxSplineInterpolator
 * @brief   quintic (8-direction, C2) box spline reconstruction on BCC volumes
 *
 * Entezari, Van De Ville, Moeller, "Practical box splines for reconstruction
 * on the body centered cubic lattice", IEEE TVCG 14(2), 2008: the box spline
 * whose directions are the four principal diagonals of the cube (the BCC
 * nearest-neighbour vectors), each used twice. It is C2, piecewise quintic,
 * non-negative, symmetric under the cube's 48 symmetries and supported on a
 * rhombic dodecahedron reaching 2T along the axes and sqrt(3) T along the
 * diagonals (T the cube edge of the lattice).
 *
 * Prefilter:
 * - NONE: the samples are the spline coefficients. Approximating (not
 *   interpolating); linear fields are reproduced, quadratics get a constant
 *   bias sigma^2/2 times their Laplacian.
 * - QUASI_INTERPOLATION: a discrete 9-point prefilter on the sample and its
 *   8 nearest neighbours, c = 5/3 f - 1/12 sum f_n (doubled lattice units),
 *   cancels that bias, so cubic polynomials are reproduced exactly away from
 *   the boundary: approximation order 4. Still not interpolating. The
 *   prefilter reaches sqrt(3)/2 T further.
 * - INTERPOLATING (default; RMS error on Marschner-Lobb
 *   at 51x51x102 samples 0.0011, against 0.0068 with QUASI_INTERPOLATION and
 *   0.0014 for the Cartesian cubic B-spline at 64^3): the coefficients solve the
 *   interpolation conditions sum_m c_m M(x_j - x_m) = f_j at every sample
 *   (generalized interpolation, the pairing of Entezari et al.), so the
 *   reconstruction returns the samples at the samples and reproduces cubic
 *   polynomials away from the boundary. Initialize() solves the 15-point
 *   system directly (fast cosine transforms, in float, in place:
 *   bccBoxSplinePrefilter.h); it fails with an error if the volume has
 *   fewer than 2 samples along an axis. Boundary:
 *   the least-squares linear trend of the samples is taken out (its
 *   coefficients are its own values on the whole lattice) and the
 *   coefficients of the rest beyond the volume are the mirror extension of
 *   those inside (reflection across the outermost sample planes). So linear
 *   fields are reproduced everywhere in the sample bounds; for other fields
 *   the mirror's effect decays by about a factor 10 per T into the volume
 *   (cubics are reproduced to 1e-9 relative beyond about 7 T from a face).
 *   No sample beyond the volume is used within the sample bounds, and the
 *   out-of-domain policy acts only beyond them, as for the Cartesian cubic
 *   B-spline: CLAMP gives the value at the nearest point of the bounds
 *   (the gradient component along a clamped axis is 0), CONSTANT gives the
 *   OutOfDomainValue with a zero gradient, NAN gives NaN. Every coefficient
 *   depends on every sample (a non-finite sample makes the whole
 *   reconstruction NaN), so the support radius is infinite.
 * - ORTHOGONAL_PROJECTION: the least-squares coefficients (Blu and Unser's
 *   orthogonal projection): for data band-limited to the lattice's Brillouin
 *   zone the reconstruction is the closest function of the spline space in
 *   the L2 norm, so on isotropic band-limited data its RMS error is 0.42 to
 *   0.49 times INTERPOLATING's at |k| h = 0.6 to 1.4 (and 0.74 to 0.79 times
 *   the Cartesian cubic B-spline's projection at the same sample count). It
 *   does not reproduce the samples. Initialize() computes the exact filter
 *   by FFTs of the mirror-extended samples (bccProjectionPrefilter.h; about
 *   128 bytes of scratch per sample). Its symbol has a kink on the
 *   Brillouin-zone boundary, so its taps decay only algebraically and the
 *   kink that the mirror puts at the faces of non-symmetric data reaches far
 *   into the volume: on an isotropic field at |k| h = 0.6 its error 7 to
 *   15 T from the faces is still 2 to 3x the FIR's (python3 -m vtkbcc
 *   prefilters).
 *   It is the reference for band-limited mirror-symmetric (or periodic)
 *   data; on finite volumes of other data prefer ORTHOGONAL_PROJECTION_FIR.
 * - ORTHOGONAL_PROJECTION_FIR: the interpolation coefficients followed by a
 *   symmetric 27-tap FIR approximation of the projection (its RMS error on
 *   isotropic plane waves is within 7% of the exact projection's from
 *   |k| h = 0.6 to 1.4; bccProjectionPrefilter.h states the fit). Compact,
 *   so its boundary effects decay like the interpolation's (within 2-4 T of
 *   the faces); its scratch is one float copy of the coefficients.
 *   Both projections keep the boundary treatment (linear trend plus mirror),
 *   the out-of-domain policy and the global NaN effect of INTERPOLATING, and
 *   reproduce linear fields everywhere in the sample bounds and cubics away
 *   from the boundary. They are exact least squares for band-limited data
 *   (the residual is orthogonal to every kernel shift); an element of the
 *   spline space is not band-limited, so its samples are not mapped back to
 *   its own coefficients exactly.
 *   The three global prefilters store their coefficients less the linear
 *   trend, in float, on the volume's box grown by the kernel's reach (one
 *   array: the solve writes into it and the mirror extension fills the rest
 *   in place); the trend, which the box spline reproduces, is added in
 *   double, so linear fields keep double precision.
 *
 * The gradient is the analytic derivative of the spline. Evaluation is exact
 * up to rounding (see bccReconstructionBoxSpline.h, VTK-free and unit-tested,
 * for the construction and the derivation of the prefilter).
 */
#ifndef vtkBCCQuinticBoxSplineInterpolator_h
#define vtkBCCQuinticBoxSplineInterpolator_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCPrefilteredSplineInterpolator.h"

#include <memory> // For std::unique_ptr

namespace bcc
{
struct PrefilterResult;
}

class VTKBCCFILTERS_EXPORT vtkBCCQuinticBoxSplineInterpolator : public vtkBCCPrefilteredSplineInterpolator
{
public:
  static vtkBCCQuinticBoxSplineInterpolator* New();
  vtkTypeMacro(vtkBCCQuinticBoxSplineInterpolator, vtkBCCPrefilteredSplineInterpolator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Prefilters
  {
    NONE = 0,
    QUASI_INTERPOLATION = 1,
    INTERPOLATING = 2,
    ORTHOGONAL_PROJECTION = 3,
    ORTHOGONAL_PROJECTION_FIR = 4
  };

  ///@{
  /**
   * The discrete prefilter applied to the samples (default INTERPOLATING).
   * Changing it after Initialize() recomputes the coefficients. NONE and
   * QUASI_INTERPOLATION read the samples as doubles, which Initialize()
   * provides only for them: switching to them from a global prefilter on
   * samples of another type fails with an error (evaluation gives NaN) until
   * the next Initialize().
   */
  void SetPrefilter(int prefilter);
  vtkGetMacro(Prefilter, int);
  void SetPrefilterToNone() { this->SetPrefilter(NONE); }
  void SetPrefilterToQuasiInterpolation() { this->SetPrefilter(QUASI_INTERPOLATION); }
  void SetPrefilterToInterpolating() { this->SetPrefilter(INTERPOLATING); }
  void SetPrefilterToOrthogonalProjection() { this->SetPrefilter(ORTHOGONAL_PROJECTION); }
  void SetPrefilterToOrthogonalProjectionFIR() { this->SetPrefilter(ORTHOGONAL_PROJECTION_FIR); }
  const char* GetPrefilterAsString();
  ///@}

  // GetCoefficients() (vtkBCCPrefilteredSplineInterpolator): the prefiltered
  // samples, or the samples with NONE.

  bool GetIsInterpolating() override { return this->Prefilter == INTERPOLATING; }
  bool GetHasLinearPrecision() override { return true; }
  /** NONE and QUASI_INTERPOLATION evaluate the samples as doubles. */
  bool GetNeedsDoubleSamples() override { return !this->GetUsesGlobalPrefilter(); }
  /**
   * The global prefilters' coefficients, padding and scratch (peaks
   * measured at 128^3, with a 20% margin): interpolating 5.0 B/sample,
   * projection FIR 9.0, projection 130; the local variants none (the base
   * counts their double samples).
   */
  double GetSetUpBytesPerSample() override;

protected:
  vtkBCCQuinticBoxSplineInterpolator();
  ~vtkBCCQuinticBoxSplineInterpolator() override;

  bool Prepare() override;
  bool GetUsesGlobalPrefilter() const override;
  /** The kernel's reach (plus the prefilter's with QUASI_INTERPOLATION), world units. */
  double GetLocalSupportRadius() override;
  double EvaluateLattice(const double L[3], double* gradient) const override;
#ifndef __VTK_WRAP__
  double CoefficientAt(const bcc::Lattice3& L) const override;
#endif

  int Prefilter;

private:
#ifndef __VTK_WRAP__
  bool SolveInterpolation(float* coefficients, bcc::PrefilterResult& result);
  bool SolveProjection(float* coefficients, bcc::PrefilterResult& result);
#endif

  vtkBCCQuinticBoxSplineInterpolator(const vtkBCCQuinticBoxSplineInterpolator&) = delete;
  void operator=(const vtkBCCQuinticBoxSplineInterpolator&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
