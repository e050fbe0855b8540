/**
 * @class   vtkBCCCartesianInterpolator
 * @brief   reconstruction on Cartesian (CC) volumes: trilinear, Catmull-Rom, cubic B-spline
 *
 * The Cartesian counterparts of the BCC schemes, so that comparisons between
 * lattices go through the same vtkBCCInterpolator interface. Initialize()
 * takes a plain Cartesian vtkImageData (a volume carrying the BCC lattice
 * description is refused). Modes (kernels and citations in
 * bccReconstructionCartesian.h; factory names in brackets):
 * - TRILINEAR ("cc-trilinear"): support radius |h|.
 * - CUBIC_BSPLINE ("cc-cubic-bspline"): the interpolating cubic B-spline (a
 *   tridiagonal solve per line, point-symmetric boundary extension: linear
 *   fields reproduced in the whole sample bounds; a non-finite sample spreads
 *   over the volume). Prefilter ORTHOGONAL_PROJECTION
 *   ("cc-cubic-bspline-projection"): the least-squares coefficients (Blu and
 *   Unser; bccProjectionPrefilter.h).
 * - CATMULL_ROM ("cc-catmull-rom"): cubic convolution, a = -1/2;
 *   interpolating, C1; support radius 2 |h|.
 * Trilinear and Catmull-Rom read samples beyond the volume through the
 * out-of-domain policy (bcc::SampleGrid); the B-spline needs none inside the
 * sample bounds and applies the policy beyond them. Gradients are exact
 * derivatives in world units; on a cell face the cell above is used (below
 * at the volume's upper face).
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
   * Cubic B-spline: its double coefficients, sized from the memory
   * benchmark's peak (docs/benchmarks/memory.md) with a margin.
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
