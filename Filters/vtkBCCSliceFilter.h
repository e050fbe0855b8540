/**
 * @class   vtkBCCSliceFilter
 * @brief   cuts a BCC volume with a plane through its implicit Delaunay tetrahedra
 *
 * The output vtkPolyData is what vtkCutter gives on the volume's Delaunay
 * tetrahedral mesh (vtkBCCImageDataToUnstructuredGrid) cut by the plane: the
 * triangles of the cut through every tetrahedron it crosses, one merged point
 * per cut lattice edge, and every point array interpolated linearly along the
 * edge, exact for the piecewise-linear (BARYCENTRIC) reconstruction. It runs
 * vtkBCCContourFilter's marching-tetrahedra engine (bccMarchingTetrahedra.h)
 * on the signed distance to the plane without building the mesh; triangles
 * face the plane's normal. The signed distance is monotone along every row,
 * so only the tetrahedra near the plane are visited (work proportional to
 * the output). With Scheme set to another reconstruction of
 * vtkBCCInterpolatorFactory, the array to process (default the active
 * scalars, component 0) is replaced by that scheme's values at the output
 * points (a double array of the same name); the other arrays stay linear.
 * The input is a vtkBCCImageData or a vtkImageData carrying the lattice
 * description (anything else is an error); a plane that misses the volume
 * gives an empty output.
 *
 * @sa vtkCutter vtkBCCContourFilter vtkBCCProbeFilter vtkBCCInterpolatorFactory
 */
#ifndef vtkBCCSliceFilter_h
#define vtkBCCSliceFilter_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

class vtkPlane;

class VTKBCCFILTERS_EXPORT vtkBCCSliceFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkBCCSliceFilter* New();
  vtkTypeMacro(vtkBCCSliceFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The cutting plane (default: through the origin, normal +z). The
   * normal need not be unit length but must not be zero.
   */
  void SetPlane(vtkPlane* plane);
  vtkGetObjectMacro(Plane, vtkPlane);
  ///@}

  ///@{
  /**
   * The reconstruction of the processed array at the output points
   * (vtkBCCInterpolatorFactory numbering; default BARYCENTRIC: the linear
   * values, nothing is resampled). A Cartesian scheme is refused.
   */
  vtkSetMacro(Scheme, int);
  vtkGetMacro(Scheme, int);
  ///@}

  ///@{
  /**
   * Out-of-domain policy of the resampling scheme (vtkBCCInterpolator's
   * numbering, default CLAMP).
   */
  vtkSetClampMacro(OutOfDomainPolicy, int, 0, 2);
  vtkGetMacro(OutOfDomainPolicy, int);
  ///@}

  ///@{
  /**
   * Precision of the output points: vtkAlgorithm::SINGLE_PRECISION (also for
   * DEFAULT_PRECISION, the default) or DOUBLE_PRECISION.
   */
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

  /** Includes the plane's modification time. */
  vtkMTimeType GetMTime() override;

  /**
   * Reports a failed allocation as an error and a failed request instead of
   * letting VTK's std::bad_alloc abort the process.
   */
  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo) override;

protected:
  vtkBCCSliceFilter();
  ~vtkBCCSliceFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkPlane* Plane = nullptr;
  int Scheme;
  int OutOfDomainPolicy = 0;
  int OutputPointsPrecision = DEFAULT_PRECISION;

private:
  vtkBCCSliceFilter(const vtkBCCSliceFilter&) = delete;
  void operator=(const vtkBCCSliceFilter&) = delete;
};

#endif
