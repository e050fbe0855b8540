/**
 * @class   vtkBCCCartesianInterpolator
 * @brief   reconstruction on Cartesian (CC) volumes: trilinear, Catmull-Rom,
 *          prefiltered cubic B-spline
 *
 * The Cartesian counterparts of the BCC schemes, so that comparisons between
 * lattices (speed against error, renderings) go through the same
 * vtkBCCInterpolator interface. Initialize() takes a plain Cartesian
 * vtkImageData (a volume carrying the BCC lattice description is refused).
 *
 * Interpolation modes (bccReconstructionCartesian.h has the kernels and
 * citations; the names are vtkBCCInterpolatorFactory's):
 * - TRILINEAR ("cc-trilinear"): the tensor-product hat function; support
 *   radius |h| (the spacing vector's length).
 * - CUBIC_BSPLINE ("cc-cubic-bspline"; "cc-cubic-bspline-projection" with the
 *   ORTHOGONAL_PROJECTION prefilter): the interpolating cubic B-spline;
 *   Initialize() computes the coefficients (a tridiagonal solve per line)
 *   with a point-symmetric boundary extension, so linear fields are
 *   reproduced everywhere in the sample bounds and no sample beyond the
 *   volume is needed there. The coefficients depend on every sample of their
 *   lines, so a non-finite sample spreads over the whole volume: the support
 *   radius is infinite. With Prefilter ORTHOGONAL_PROJECTION the
 *   coefficients are instead the least-squares ones (Blu and Unser's
 *   orthogonal projection, exact for data band-limited to the cube
 *   [-pi/h, pi/h]^3; bccProjectionPrefilter.h). It keeps the boundary
 *   treatment, does not reproduce the samples and has the lower RMS error on
 *   band-limited data (docs/benchmarks/prefilters.md).
 * - CATMULL_ROM ("cc-catmull-rom"): cubic convolution with a = -1/2
 *   (interpolating, C1, reproduces quadratics); support radius 2 |h|.
 *
 * Out-of-domain policy: trilinear and Catmull-Rom read samples through
 * bcc::SampleGrid, so the policy says what the samples beyond the volume are
 * (Catmull-Rom needs one beyond the volume in the outermost cell, e.g. NaN
 * there under the NaN policy). The B-spline needs no outside sample within
 * the sample bounds; beyond them CLAMP gives the value at the nearest point
 * of the bounds (the position is clamped per axis; the gradient component
 * along a clamped axis is 0; for the trilinear scheme this is exactly the
 * same as repeating the boundary samples), CONSTANT gives OutOfDomainValue
 * with a zero gradient and NAN gives NaN.
 *
 * Gradients are the exact derivatives of the reconstruction in world units;
 * on a cell face (where the trilinear derivative jumps) the cell above is
 * used, except at the upper face of the volume where the cell below is.
 *
 * @sa vtkBCCInterpolator vtkBCCInterpolatorFactory
 */
#ifndef vtkBCCCartesianInterpolator_h
#define vtkBCCCartesianInterpolator_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCInterpolator.h"

#include <vector> // For the B-spline coefficients

class VTKBCCFILTERS_EXPORT vtkBCCCartesianInterpolator : public vtkBCCInterpolator
{
public:
  static vtkBCCCartesianInterpolator* New();
  vtkTypeMacro(vtkBCCCartesianInterpolator, vtkBCCInterpolator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum InterpolationModes
  {
    TRILINEAR = 0,
    CUBIC_BSPLINE = 1,
    CATMULL_ROM = 2
  };

  ///@{
  /**
   * The reconstruction kernel (default TRILINEAR). Changing it after
   * Initialize() requires a new Initialize() (the B-spline coefficients are
   * computed there); until then evaluation returns NaN.
   */
  vtkSetClampMacro(InterpolationMode, int, TRILINEAR, CATMULL_ROM);
  int GetInterpolationMode() override { return this->InterpolationMode; }
  void SetInterpolationModeToTrilinear() { this->SetInterpolationMode(TRILINEAR); }
  void SetInterpolationModeToCubicBSpline() { this->SetInterpolationMode(CUBIC_BSPLINE); }
  void SetInterpolationModeToCatmullRom() { this->SetInterpolationMode(CATMULL_ROM); }
  ///@}

  enum Prefilters
  {
    INTERPOLATING = 0,
    ORTHOGONAL_PROJECTION = 1
  };

  ///@{
  /**
   * The prefilter of CUBIC_BSPLINE (default INTERPOLATING; the other modes
   * take none and ignore it). Changing it after Initialize() recomputes the
   * coefficients.
   */
  void SetPrefilter(int prefilter);
  vtkGetMacro(Prefilter, int);
  void SetPrefilterToInterpolating() { this->SetPrefilter(INTERPOLATING); }
  void SetPrefilterToOrthogonalProjection() { this->SetPrefilter(ORTHOGONAL_PROJECTION); }
  const char* GetPrefilterAsString();
  ///@}

  bool GetRequiresBCC() override { return false; }
  bool GetIsInterpolating() override
  {
    return this->InterpolationMode != CUBIC_BSPLINE || this->Prefilter == INTERPOLATING;
  }
  bool GetHasLinearPrecision() override { return true; }
  double GetSupportRadius() override;
  /** Only the cubic B-spline's prefilter needs the samples as doubles. */
  bool GetNeedsDoubleSamples() override { return this->InterpolationMode == CUBIC_BSPLINE; }
  /**
   * Cubic B-spline: the double coefficients (8 B/sample; the peak measured
   * 16.0 B/sample with the double samples, at 128^3), with a 25% margin.
   */
  double GetSetUpBytesPerSample() override
  {
    return this->InterpolationMode == CUBIC_BSPLINE ? 10.0 : 0.0;
  }

protected:
  vtkBCCCartesianInterpolator();
  ~vtkBCCCartesianInterpolator() override;

  bool Prepare() override;
  void EvaluateRange(
    vtkIdType n, const double* xyz, double* values, double* gradients) const override;

  int InterpolationMode = TRILINEAR;
  int Prefilter = INTERPOLATING;

private:
  vtkBCCCartesianInterpolator(const vtkBCCCartesianInterpolator&) = delete;
  void operator=(const vtkBCCCartesianInterpolator&) = delete;

  void EvaluateBSpline(vtkIdType n, const double* xyz, double* values, double* gradients) const;

  std::vector<double> Coefficients; // cubic B-spline coefficients (point-id order) or empty
};

#endif
