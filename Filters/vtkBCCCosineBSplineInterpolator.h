/**
 * @class   vtkBCCCosineBSplineInterpolator
 * @brief   cosine-weighted B-spline interpolation on the BCC lattice (Csebfalvi 2013)
 *
 * B. Csebfalvi, "Cosine-Weighted B-Spline Interpolation: A Fast and
 * High-Quality Reconstruction Scheme for the Body-Centered Cubic Lattice",
 * IEEE TVCG 19(9), 2013. The BCC lattice is read as two interleaved
 * Cartesian lattices (the primary and the secondary sub-lattice); each is
 * reconstructed by the trilinear B-spline in its own cubes of edge T, and
 * the two reconstructions f0, f1 are blended by a cosine weight,
 * f = w f0 + (1 - w) f1 with w = 1/2 + Lambda/6 (cos 2 pi x/T + cos 2 pi y/T
 * + cos 2 pi z/T) (x measured from a primary sample).
 *
 * With Lambda = 1 (the default) w is 1 on primary and 0 on secondary samples,
 * so the reconstruction interpolates the samples without any prefilter. For
 * every Lambda in [0, 1] it is continuous, reproduces linear fields and is a
 * convex combination of 16 samples (the corners of the primary and the
 * secondary cube containing the point); Lambda < 1 smooths and no longer
 * interpolates. Not view-dependent.
 *
 * The math lives in bccReconstructionCosine.h (VTK-free, unit-tested).
 *
 * @sa vtkBCCImageInterpolator vtkBCCQuinticBoxSplineInterpolator
 */
#ifndef vtkBCCCosineBSplineInterpolator_h
#define vtkBCCCosineBSplineInterpolator_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCInterpolator.h"

class VTKBCCFILTERS_EXPORT vtkBCCCosineBSplineInterpolator : public vtkBCCInterpolator
{
public:
  static vtkBCCCosineBSplineInterpolator* New();
  vtkTypeMacro(vtkBCCCosineBSplineInterpolator, vtkBCCInterpolator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Amplitude of the cosine weight, in [0, 1] (default 1: interpolating).
   * Changing it after Initialize() takes effect at once.
   */
  vtkSetClampMacro(Lambda, double, 0.0, 1.0);
  vtkGetMacro(Lambda, double);
  ///@}

  /** True only for Lambda = 1. */
  bool GetIsInterpolating() override { return this->Lambda == 1.0; }
  bool GetHasLinearPrecision() override { return true; }
  /** The diagonal of the sub-lattice cubes, sqrt(sx^2 + sy^2 + 4 sz^2) (world units). */
  double GetSupportRadius() override;
  /** The scheme reads the volume's own array (no copy). */
  bool GetNeedsDoubleSamples() override { return false; }

protected:
  vtkBCCCosineBSplineInterpolator();
  ~vtkBCCCosineBSplineInterpolator() override;

  void EvaluateRange(
    vtkIdType n, const double* xyz, double* values, double* gradients) const override;

  double Lambda;

private:
  vtkBCCCosineBSplineInterpolator(const vtkBCCCosineBSplineInterpolator&) = delete;
  void operator=(const vtkBCCCosineBSplineInterpolator&) = delete;
};

#endif
