/**
 * @class   vtkBCCGradientFilter
 * @brief   gradient estimation at the samples of a BCC volume
 *
 * Input: a BCC volume (vtkBCCImageData or a vtkImageData carrying the lattice
 * description). Output: the same volume with its arrays passed and the point
 * arrays "Gradient" (world units, any spacing) and "GradientMagnitude" of
 * component Component of the active scalars. Methods (thesis section 3.7,
 * Table 3.1; bccGradientEstimators.h): CENTRAL_DIFFERENCES_1 (eq. 3.8, own
 * sub-lattice), CENTRAL_DIFFERENCES_2 (eq. 3.9, 3.10, the 8 nearest
 * neighbours), CENTRAL_DIFFERENCES_3 (eq. 3.11, their mean, default), SOBEL
 * (27 samples of the own sub-lattice), ADAPTIVE_GREY_LEVEL (Cohen, Yagel,
 * Kaufman 1992) and RECONSTRUCTION (the derivative of Scheme, a BCC factory
 * scheme, default BARYCENTRIC, with the CLAMP policy).
 *
 * Samples beyond the volume are never used: at the border the differences
 * become one-sided, CENTRAL_DIFFERENCES_2 leaves out edges that leave the
 * volume and SOBEL clamps its transverse neighbours. All methods but
 * RECONSTRUCTION are exact on linear fields at every sample and on quadratic
 * fields away from the border. Pieces: the requested extent grown by the
 * stencils' reach (one index along i and j, two planes along k; the whole
 * volume for RECONSTRUCTION), so a piece's gradients equal the serial ones.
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
