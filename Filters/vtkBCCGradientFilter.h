/**
 * @class   vtkBCCGradientFilter
 * @brief   gradient estimation at the samples of a BCC volume
 *
 * Input: a BCC volume (vtkBCCImageData or a vtkImageData carrying the
 * lattice description). Output: the same BCC volume with its arrays passed
 * and two new point arrays: "Gradient" (3 components, world units, for any
 * spacing including scaled lattices) and "GradientMagnitude". The estimate is
 * of component Component of the active scalars.
 *
 * Methods (thesis section 3.7, Table 3.1; bccGradientEstimators.h):
 * - CENTRAL_DIFFERENCES_1 (eq. 3.8): central differences on the sample's
 *   own sub-lattice (6 samples).
 * - CENTRAL_DIFFERENCES_2 (eq. 3.9, 3.10): the mean of the edge differences
 *   of the other sub-lattice's cube around the sample (its 8 nearest
 *   neighbours).
 * - CENTRAL_DIFFERENCES_3 (eq. 3.11, default): the mean of 1 and 2.
 * - SOBEL: the 3D Sobel operator on the own sub-lattice (27 samples).
 * - ADAPTIVE_GREY_LEVEL: central differences where the sample lies between
 *   its two neighbours along an axis, else the one-sided difference towards
 *   the neighbour with the larger difference (Cohen, Yagel, Kaufman 1992).
 * - RECONSTRUCTION: the gradient of the reconstruction of Scheme
 *   (vtkBCCInterpolatorFactory numbering, a BCC scheme; default
 *   BARYCENTRIC) at each sample; useful with smooth schemes (box splines),
 *   where the derivative is defined at the samples. The scheme's
 *   out-of-domain policy is CLAMP.
 *
 * Boundary: samples beyond the volume are never used. At the border the
 * differences become one-sided (forward or backward with the sample itself);
 * CENTRAL_DIFFERENCES_2 leaves out the edges that leave the volume (falling
 * back to central differences 1 when none is left) and SOBEL clamps its
 * transverse neighbours to the centre line. All methods but RECONSTRUCTION
 * are exact on linear fields at every sample, the border included, and
 * (being symmetric stencils) exact on quadratic fields away from the border.
 *
 * Pieces: the filter produces sub-extents. For a piece (or any update
 * extent) it asks for the extent grown by the stencils' reach (one index
 * along i and j, two planes along k), so the piece's gradients equal the
 * serial ones;
 * RECONSTRUCTION asks for the whole volume. Cell data are not passed to a
 * piece smaller than its input.
 *
 * @sa vtkBCCInterpolator vtkBCCInterpolatorFactory
 */
#ifndef vtkBCCGradientFilter_h
#define vtkBCCGradientFilter_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkBCCImageAlgorithm.h"

class VTKBCCFILTERS_EXPORT vtkBCCGradientFilter : public vtkBCCImageAlgorithm
{
public:
  static vtkBCCGradientFilter* New();
  vtkTypeMacro(vtkBCCGradientFilter, vtkBCCImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Methods
  {
    CENTRAL_DIFFERENCES_1 = 0,
    CENTRAL_DIFFERENCES_2 = 1,
    CENTRAL_DIFFERENCES_3 = 2,
    SOBEL = 3,
    ADAPTIVE_GREY_LEVEL = 4,
    RECONSTRUCTION = 5
  };

  ///@{
  /**
   * The estimator (default CENTRAL_DIFFERENCES_3).
   */
  vtkSetClampMacro(Method, int, CENTRAL_DIFFERENCES_1, RECONSTRUCTION);
  vtkGetMacro(Method, int);
  void SetMethodToCentralDifferences1() { this->SetMethod(CENTRAL_DIFFERENCES_1); }
  void SetMethodToCentralDifferences2() { this->SetMethod(CENTRAL_DIFFERENCES_2); }
  void SetMethodToCentralDifferences3() { this->SetMethod(CENTRAL_DIFFERENCES_3); }
  void SetMethodToSobel() { this->SetMethod(SOBEL); }
  void SetMethodToAdaptiveGreyLevel() { this->SetMethod(ADAPTIVE_GREY_LEVEL); }
  void SetMethodToReconstruction() { this->SetMethod(RECONSTRUCTION); }
  const char* GetMethodAsString();
  ///@}

  ///@{
  /**
   * The reconstruction scheme for Method RECONSTRUCTION (a BCC scheme of
   * vtkBCCInterpolatorFactory; default BARYCENTRIC).
   */
  vtkSetMacro(Scheme, int);
  vtkGetMacro(Scheme, int);
  ///@}

  ///@{
  /**
   * Component of the active scalars whose gradient is estimated (default 0).
   */
  vtkSetClampMacro(Component, int, 0, VTK_INT_MAX);
  vtkGetMacro(Component, int);
  ///@}

protected:
  vtkBCCGradientFilter();
  ~vtkBCCGradientFilter() override;

  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Method = CENTRAL_DIFFERENCES_3;
  int Scheme;
  int Component = 0;

private:
  vtkBCCGradientFilter(const vtkBCCGradientFilter&) = delete;
  void operator=(const vtkBCCGradientFilter&) = delete;

  bool EstimateByReconstruction(vtkBCCImageData* input, double* gradients);
};

#endif
