/**
 * @class   vtkBCCQuinticBoxSplineInterpolator
 * @brief   quintic (8-direction, C2) box spline reconstruction on BCC volumes
 *
 * Entezari, Van De Ville, Moeller, "Practical box splines for reconstruction
 * on the body centered cubic lattice", IEEE TVCG 14(2), 2008: the box spline
 * whose directions are the four principal diagonals of the cube (the BCC
 * nearest-neighbour vectors), each used twice; C2, piecewise quintic,
 * non-negative, supported on a rhombic dodecahedron reaching 2T along the
 * axes and sqrt(3) T along the diagonals. The gradient is its analytic
 * derivative.
 *
 * Prefilter: NONE (the samples are the coefficients; approximating),
 * QUASI_INTERPOLATION (a 9-point prefilter that reproduces cubics away from
 * the boundary), INTERPOLATING (default; the coefficients solve the
 * interpolation conditions, so the spline passes through the samples;
 * bccBoxSplinePrefilter.h), ORTHOGONAL_PROJECTION (least squares, exact for
 * band-limited data; Blu and Unser; bccProjectionPrefilter.h) and
 * ORTHOGONAL_PROJECTION_FIR (its compact 27-tap approximation). The global
 * prefilters fail with an error below 2 samples along an axis, reproduce
 * linear fields everywhere in the sample bounds (linear trend plus mirror
 * extension) and spread a non-finite sample over the whole volume; beyond the
 * bounds the out-of-domain policy applies. Filters/README.md compares them.
 *
 * @sa vtkBCCPrefilteredSplineInterpolator bccReconstructionBoxSpline.h vtkBCCTwoLatticeBSplineInterpolator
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
   * The global prefilters' coefficients, padding and scratch, sized from the
   * memory benchmark's peaks (docs/benchmarks/memory.md) with a margin; the
   * local variants none (the base counts their double samples).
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
