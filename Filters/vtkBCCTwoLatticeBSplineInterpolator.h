/**
 * @class   vtkBCCTwoLatticeBSplineInterpolator
 * @brief   two-sub-lattice tricubic B-spline reconstruction on BCC volumes
 *
 * The space of tensor-product cubic B-splines of scale T (the cube edge) on
 * both Cartesian sub-lattices of the BCC lattice, the even and the odd
 * planes, with the coefficients of both solved jointly (Csebfalvi, "An
 * evaluation of prefiltered B-spline reconstruction for quasi-interpolation
 * on the body-centered cubic lattice", IEEE TVCG 16(3), 2010). A point
 * touches 4^3 coefficients per sub-lattice, 128 in all; the reconstruction
 * is C2 and its gradient analytic.
 *
 * Initialize() solves the regularised interpolation (A + Regularization R)
 * c = f - l directly (cosine transforms, in float, in place): A is singular
 * (the coset-alternating coefficients give the zero function), l is the
 * samples' least-squares linear trend and R = ((I - M) / 2)^4 damps the
 * alternating mode; bccReconstructionTwoLattice.h has the maths. So the
 * reconstruction is f - lambda R c at the samples (GetIsInterpolating() is
 * false): cubics are reproduced away from the faces, linear fields in the
 * whole sample bounds, content near the alternating mode is damped. Beyond
 * the volume the coefficients extend as the quintic box spline's; boundary
 * policies act beyond the sample bounds only; one non-finite sample makes the
 * whole reconstruction NaN. At least 2 samples along each axis are needed.
 *
 * @sa vtkBCCPrefilteredSplineInterpolator vtkBCCQuinticBoxSplineInterpolator vtkBCCCartesianInterpolator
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
   * which `python3 -m vtkbcc splines` prints per lambda; larger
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
   * The float coefficients on the padded box and the solve's scratch, sized
   * from the memory benchmark's peak (docs/benchmarks/memory.md) with a margin.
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
