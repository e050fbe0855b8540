/**
 * @class   vtkBCCTwoLatticeBSplineInterpolator
 * @brief   two-sub-lattice tricubic B-spline reconstruction on BCC volumes
 *
 * The space of tensor-product cubic B-splines of scale T (the cube edge) on
 * both Cartesian sub-lattices of the BCC lattice, the even and the odd
 * planes, with the coefficients of both solved jointly (Csebfalvi, "An
 * evaluation of prefiltered B-spline reconstruction for quasi-interpolation
 * on the body-centered cubic lattice", IEEE TVCG 16(3), 2010). A point
 * touches 4 x 4 x 4 coefficients per sub-lattice, 128 in all. The
 * reconstruction is C2; its gradient is the analytic derivative.
 *
 * Initialize() solves the regularised interpolation
 * (A + Regularization R) c = f - l: A, the interpolation matrix, is singular
 * (the coset-alternating coefficients give the zero function), l is the
 * samples' least-squares linear trend (solved exactly) and R = ((I - M) / 2)^4
 * (M: the mean over the 8 nearest neighbours) is 1 on the alternating mode and
 * vanishes to eighth order at zero frequency. The solve is direct (cosine
 * transforms, O(N log N), in float, in place); the maths is in
 * bccReconstructionTwoLattice.h.
 *
 * Conventions: at every sample the reconstruction is f - lambda R c, so cubic
 * polynomials are reproduced away from the faces, linear fields everywhere in
 * the sample bounds, smooth data nearly so, and content near the alternating
 * mode (noise, the sharpest CT edges) is damped: GetIsInterpolating() is
 * false. Beyond the volume the coefficients extend as the quintic box
 * spline's (trend plus even mirror), which bends the reconstruction a few T
 * into the volume. Boundary policies act beyond the sample bounds only
 * (vtkBCCPrefilteredSplineInterpolator). Every coefficient depends on every
 * sample (one non-finite sample makes the whole reconstruction NaN; infinite
 * support radius). The volume needs at least 2 samples along each axis.
 *
 * @sa vtkBCCQuinticBoxSplineInterpolator vtkBCCCartesianInterpolator
 */
#ifndef vtkBCCTwoLatticeBSplineInterpolator_h
#define vtkBCCTwoLatticeBSplineInterpolator_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCPrefilteredSplineInterpolator.h"

#include <memory> // For std::unique_ptr

class VTKBCCFILTERS_EXPORT vtkBCCTwoLatticeBSplineInterpolator
  : public vtkBCCPrefilteredSplineInterpolator
{
public:
  static vtkBCCTwoLatticeBSplineInterpolator* New();
  vtkTypeMacro(vtkBCCTwoLatticeBSplineInterpolator, vtkBCCPrefilteredSplineInterpolator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The regularisation lambda of the interpolation solve (default 0.03,
   * chosen by the exact Fourier error kernel on isotropic band-limited data,
   * which Examples/Python/benchmark_two_lattice.py prints per lambda; larger
   * values smooth more and condition the solve better).
   * Must be positive. Changing it after Initialize() recomputes the
   * coefficients.
   */
  void SetRegularization(double lambda);
  vtkGetMacro(Regularization, double);
  ///@}

  bool GetIsInterpolating() override { return false; }
  bool GetHasLinearPrecision() override { return true; }
  /** The prefilter reads the samples in their own type. */
  bool GetNeedsDoubleSamples() override { return false; }
  /**
   * The float coefficients on the padded box and the solve's scratch:
   * measured 4.55 (MNI152) to 5.0 (128^3) B/sample at peak, with a 20% margin.
   */
  double GetSetUpBytesPerSample() override { return 6.0; }

protected:
  vtkBCCTwoLatticeBSplineInterpolator();
  ~vtkBCCTwoLatticeBSplineInterpolator() override;

  bool Prepare() override;
  double EvaluateLattice(const double L[3], double* gradient) const override;
#ifndef __VTK_WRAP__
  double CoefficientAt(const bcc::Lattice3& L) const override;
#endif

  double Regularization;

private:
  vtkBCCTwoLatticeBSplineInterpolator(const vtkBCCTwoLatticeBSplineInterpolator&) = delete;
  void operator=(const vtkBCCTwoLatticeBSplineInterpolator&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
