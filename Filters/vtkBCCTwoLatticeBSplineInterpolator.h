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
 * Coefficients. The interpolation matrix of this space is positive
 * semi-definite but singular: the coset-alternating coefficients (+1 on the
 * even planes, -1 on the odd ones) give the zero function, and its symbol
 * vanishes at that Brillouin-zone boundary point (bccReconstructionTwoLattice.h).
 * Initialize() therefore solves the regularised interpolation
 * (A + Regularization R) c = f - l by conjugate gradients to a relative
 * residual of 1e-10, where l is the samples' least-squares linear trend
 * (solved exactly) and R = ((I - M) / 2)^4 a smoothness operator (M: the
 * mean over the 8 nearest neighbours) that is 1 on the alternating mode and
 * vanishes to eighth order at zero frequency. The volume is first extended
 * by one layer of extrapolated samples (cubic along each sub-lattice line;
 * volumes with fewer than 4 samples along x or y or 8 planes are not);
 * beyond that the coefficients are the mirror extension of the interpolating
 * quintic box spline (vtkBCCQuinticBoxSplineInterpolator,
 * bccBoxSplinePrefilter.h). The faces are the scheme's weak point: the
 * mirror bends the reconstruction up to about 5 T into the volume (6-8x more
 * accurate than the quintic box spline in the interior of Marschner-Lobb,
 * less accurate over the whole box; Filters/README.md).
 *
 * What is reproduced: at every sample the reconstruction equals
 * f - lambda R c (lambda = Regularization), so a frequency w of the samples
 * comes back scaled by A(w) / (A(w) + lambda R(w)): cubic polynomials are
 * reproduced exactly away from the boundary (the mirror's effect shrinks
 * about 2.5x per T into the volume), smooth (band-limited) data nearly so,
 * and only content near the alternating mode (noise, the sharpest edges of
 * CT scans) is damped rather than amplified. The scheme is therefore not
 * interpolating in the strict sense (GetIsInterpolating() is false). Linear
 * fields are reproduced exactly everywhere in the sample bounds.
 *
 * Boundary policies act beyond the sample bounds only, as for the
 * interpolating quintic box spline: CLAMP gives the value at the nearest
 * point of the bounds (the gradient component along a clamped axis is 0),
 * CONSTANT the OutOfDomainValue with a zero gradient, NAN gives NaN. Every
 * coefficient depends on every sample (a non-finite sample makes the whole
 * reconstruction NaN), so the support radius is infinite. The volume needs
 * at least 2 samples along each axis.
 *
 * @sa vtkBCCQuinticBoxSplineInterpolator vtkBCCCartesianInterpolator
 */
#ifndef vtkBCCTwoLatticeBSplineInterpolator_h
#define vtkBCCTwoLatticeBSplineInterpolator_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCInterpolator.h"

#include <memory> // For std::unique_ptr

class vtkFloatArray;

class VTKBCCFILTERS_EXPORT vtkBCCTwoLatticeBSplineInterpolator : public vtkBCCInterpolator
{
public:
  static vtkBCCTwoLatticeBSplineInterpolator* New();
  vtkTypeMacro(vtkBCCTwoLatticeBSplineInterpolator, vtkBCCInterpolator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The regularisation lambda of the interpolation solve (default 0.03:
   * the Fourier error kernel on isotropic band-limited data is then within 4%
   * of the unregularised one up to |k|h = 1.4, at a condition number below
   * 100; larger values smooth more and converge faster, Filters/README.md).
   * Must be positive. Changing it after Initialize() recomputes the
   * coefficients.
   */
  void SetRegularization(double lambda);
  vtkGetMacro(Regularization, double);
  ///@}

  ///@{
  /**
   * The last solve: conjugate gradient iterations and the relative residual
   * reached (0 before Initialize()).
   */
  vtkGetMacro(SolverIterations, int);
  vtkGetMacro(SolverRelativeResidual, double);
  ///@}

  /**
   * The coefficient of every lattice site of `extent` (absolute storage
   * indices, point order, one component) as floats, e.g. for the GPU mappers'
   * coefficient textures. Sites the reconstruction of a point within the
   * sample bounds reads are exact; beyond those the nearest stored
   * coefficient is repeated. False, with an error, before a successful
   * Initialize().
   */
  bool GetCoefficients(const int extent[6], vtkFloatArray* coefficients);

  bool GetIsInterpolating() override { return false; }
  bool GetHasLinearPrecision() override { return true; }
  /** Infinite: every coefficient depends on every sample. */
  double GetSupportRadius() override;

protected:
  vtkBCCTwoLatticeBSplineInterpolator();
  ~vtkBCCTwoLatticeBSplineInterpolator() override;

  bool Prepare() override;
  void EvaluateRange(
    vtkIdType n, const double* xyz, double* values, double* gradients) const override;

  double Regularization;
  int SolverIterations;
  double SolverRelativeResidual;

private:
  vtkBCCTwoLatticeBSplineInterpolator(const vtkBCCTwoLatticeBSplineInterpolator&) = delete;
  void operator=(const vtkBCCTwoLatticeBSplineInterpolator&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
