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
 * (A + Regularization R) c = f - l, where l is the samples' least-squares
 * linear trend (solved exactly) and R = ((I - M) / 2)^4 a smoothness
 * operator (M: the mean over the 8 nearest neighbours) that is 1 on the
 * alternating mode and vanishes to eighth order at zero frequency. With the
 * mirror boundary both operators are convolutions diagonal in the separable
 * cosine basis of the lattice, so the solve is direct: fast cosine
 * transforms along the three axes, a division per frequency and the inverse
 * transforms (O(N log N), in float, in place; bccBoxSplinePrefilter.h).
 * The boundary extension is the interpolating quintic box spline's
 * (vtkBCCQuinticBoxSplineInterpolator): the trend, and beyond the volume the
 * even mirror of the other coefficients. The faces are the scheme's weaker
 * region (the mirror bends the reconstruction a few T into the volume), with
 * errors there comparable to the quintic box spline's (Filters/README.md).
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
 * Boundary policies act beyond the sample bounds only
 * (vtkBCCPrefilteredSplineInterpolator). Every coefficient depends on every
 * sample (a non-finite sample makes the whole
 * reconstruction NaN), so the support radius is infinite. The volume needs
 * at least 2 samples along each axis.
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
   * The regularisation lambda of the interpolation solve (default 0.03:
   * the Fourier error kernel on isotropic band-limited data is then within 4%
   * of the unregularised one up to |k|h = 1.4, at a condition number below
   * 100; larger values smooth more, Filters/README.md).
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
