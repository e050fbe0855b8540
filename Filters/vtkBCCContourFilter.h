/**
 * @class   vtkBCCContourFilter
 * @brief   iso-surfaces of a BCC volume by marching tetrahedra on its implicit Delaunay tetrahedra
 *
 * The output vtkPolyData holds the triangles of the iso-surfaces of one point
 * array (SetInputArrayToProcess, default the active scalars; ArrayComponent)
 * at the contour values (SetValue, GenerateValues, as vtkContourFilter): the
 * level sets of the piecewise-linear interpolant on the lattice's Delaunay
 * tetrahedra (the BARYCENTRIC scheme), found by marching tetrahedra (Doi and
 * Koide 1991) without building the mesh; see Carr, Theussl and Moeller,
 * "Isosurfaces on optimal regular samples", VisSym 2003. The result equals
 * vtkBCCImageDataToUnstructuredGrid followed by vtkContourFilter up to point
 * and triangle order and quadrilateral diagonals. Two options move each
 * vertex along its edge: VertexPlacement CUBIC_HERMITE to the root of the
 * edge's monotone cubic Hermite interpolant (central-differences-2 gradients;
 * Fritsch and Carlson 1980), Scheme (another BCC reconstruction) to that
 * scheme's root. Each cut edge gives one point, so surfaces are watertight
 * away from the boundary; triangles wind counter-clockwise around normals
 * pointing towards decreasing values. ComputeScalars adds the contour value,
 * ComputeNormals "Normals" (NormalMethod, vtkBCCGradientFilter's
 * estimators); point arrays are interpolated along the edge. NaN samples
 * leave holes. The input is a vtkBCCImageData or a vtkImageData carrying the
 * lattice description; the whole extent is contoured.
 *
 * @sa vtkContourFilter vtkBCCSliceFilter vtkBCCImageDataToUnstructuredGrid bccMarchingTetrahedra.h
 */
#ifndef vtkBCCContourFilter_h
#define vtkBCCContourFilter_h

#include "vtkBCCFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkSmartPointer.h" // For Root

class vtkBCCImageData;
class vtkBCCInterpolator;
class vtkContourValues;
class vtkDataArray;

class VTKBCCFILTERS_EXPORT vtkBCCContourFilter : public vtkPolyDataAlgorithm
{
public:
  static vtkBCCContourFilter* New();
  vtkTypeMacro(vtkBCCContourFilter, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The contour values (as vtkContourFilter).
   */
  void SetValue(int i, double value);
  double GetValue(int i);
  double* GetValues();
  void GetValues(double* contourValues);
  void SetNumberOfContours(int number);
  vtkIdType GetNumberOfContours();
  void GenerateValues(int numContours, double range[2]);
  void GenerateValues(int numContours, double rangeStart, double rangeEnd);
  ///@}

  /** Includes the contour values' modification time. */
  vtkMTimeType GetMTime() override;

  ///@{
  /**
   * Write the contoured array, holding the contour value (default on).
   */
  vtkSetMacro(ComputeScalars, vtkTypeBool);
  vtkGetMacro(ComputeScalars, vtkTypeBool);
  vtkBooleanMacro(ComputeScalars, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Write point normals "Normals" (default on).
   */
  vtkSetMacro(ComputeNormals, vtkTypeBool);
  vtkGetMacro(ComputeNormals, vtkTypeBool);
  vtkBooleanMacro(ComputeNormals, vtkTypeBool);
  ///@}

  ///@{
  /**
   * The gradient estimator of the normals, vtkBCCGradientFilter's numbering
   * without RECONSTRUCTION: CENTRAL_DIFFERENCES_1 (default, 6 samples) to
   * ADAPTIVE_GREY_LEVEL.
   */
  vtkSetClampMacro(NormalMethod, int, 0, 4);
  vtkGetMacro(NormalMethod, int);
  ///@}

  ///@{
  /**
   * Where a vertex lies on its cut edge (vtkBCCInterpolatorFactory
   * numbering). BARYCENTRIC (the default): where VertexPlacement says (by
   * default the linear interpolation of the edge's two samples, the exact
   * level set of the Delaunay tetrahedra's piecewise-linear interpolant).
   * Another BCC scheme: at the root of that
   * scheme's reconstruction minus the contour value along the edge (bracketed
   * regula falsi from the linear cut, a few batched evaluations), so the
   * vertices lie on the scheme's iso-surface while the triangles keep the
   * tetrahedra's connectivity; an edge whose ends the scheme does not put on
   * both sides of the value (a non-interpolating scheme) keeps the linear
   * cut. Normals and point arrays are interpolated at the refined cut. A
   * Cartesian scheme is refused. The scheme's set-up (a prefilter's solve)
   * is kept between executions while the scheme, ArrayComponent, the
   * contoured array (object and modification time) and the lattice stay
   * the same, so changing only the contour values does not repeat it.
   */
  vtkSetMacro(Scheme, int);
  vtkGetMacro(Scheme, int);
  ///@}

  /** Where the vertices lie on their cut edges with the BARYCENTRIC Scheme. */
  enum VertexPlacements
  {
    LINEAR_CUT = 0,
    CUBIC_HERMITE = 1
  };

  ///@{
  /**
   * Vertex placement with the BARYCENTRIC Scheme (with another Scheme the
   * vertices are at its roots and this is not used). LINEAR_CUT (the
   * default): the linear interpolation of the edge's two samples, the exact
   * level set of the Delaunay tetrahedra's piecewise-linear interpolant.
   * CUBIC_HERMITE: the root of the cubic Hermite interpolant along the edge
   * of its two samples and of the directional derivatives of the gradient
   * estimates at them, central differences 2 (the mean differences along
   * the edges of the cube of 8 nearest neighbours, the scale of the
   * Delaunay edges; vtkBCCGradientFilter's CENTRAL_DIFFERENCES_2), limited
   * as Fritsch and Carlson do (SIAM J. Numer. Anal. 17(2), 1980) so that
   * the cubic is monotone on the edge and the root unique, found by
   * bracketed Newton steps. Linear fields keep the linear cut (the
   * estimator is exact on them); a sample whose gradient reads a NaN keeps
   * the linear cut. The triangles, their orientation and the merged points
   * are those of LINEAR_CUT, so the surface stays watertight; normals and
   * point arrays are interpolated at the moved cut (with NormalMethod
   * CENTRAL_DIFFERENCES_2 the same gradients give the normals). No set-up
   * and no reconstruction is evaluated: it approximates the roots of a
   * smooth (C1) reconstruction of the samples at the cost of the two
   * gradient estimates and one cubic root per vertex.
   */
  vtkSetClampMacro(VertexPlacement, int, LINEAR_CUT, CUBIC_HERMITE);
  vtkGetMacro(VertexPlacement, int);
  void SetVertexPlacementToLinearCut() { this->SetVertexPlacement(LINEAR_CUT); }
  void SetVertexPlacementToCubicHermite() { this->SetVertexPlacement(CUBIC_HERMITE); }
  const char* GetVertexPlacementAsString();
  ///@}

  ///@{
  /**
   * Component of the contoured array (default 0).
   */
  vtkSetClampMacro(ArrayComponent, int, 0, VTK_INT_MAX);
  vtkGetMacro(ArrayComponent, int);
  ///@}

  ///@{
  /**
   * Precision of the output points: vtkAlgorithm::SINGLE_PRECISION (also for
   * DEFAULT_PRECISION, the default) or DOUBLE_PRECISION.
   */
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

  /**
   * Reports a failed allocation as an error and a failed request instead of
   * letting VTK's std::bad_alloc abort the process.
   */
  vtkTypeBool ProcessRequest(
    vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo) override;

protected:
  vtkBCCContourFilter();
  ~vtkBCCContourFilter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkContourValues* ContourValues;
  vtkTypeBool ComputeScalars = 1;
  vtkTypeBool ComputeNormals = 1;
  int NormalMethod = 0;
  int ArrayComponent = 0;
  int OutputPointsPrecision = DEFAULT_PRECISION;
  int Scheme;
  int VertexPlacement = LINEAR_CUT;

private:
  /** What the kept scheme set-up was made for. */
  struct RootSchemeKey
  {
    int Scheme = -1;
    int Component = 0;
    vtkDataArray* Array = nullptr;
    vtkMTimeType ArrayTime = 0;
    double Origin[3] = { 0, 0, 0 };
    double Spacing[3] = { 0, 0, 0 };
    int Extent[6] = { 0, -1, 0, -1, 0, -1 };
    bool operator==(const RootSchemeKey& o) const
    {
      bool same = this->Scheme == o.Scheme && this->Component == o.Component &&
        this->Array == o.Array && this->ArrayTime == o.ArrayTime;
      for (int a = 0; a < 3; ++a)
      {
        same = same && this->Origin[a] == o.Origin[a] && this->Spacing[a] == o.Spacing[a] &&
          this->Extent[2 * a] == o.Extent[2 * a] && this->Extent[2 * a + 1] == o.Extent[2 * a + 1];
      }
      return same;
    }
  };
  /** The Scheme's interpolator for `array` of `input`, initialised (kept or
   * made); nullptr with an error when it cannot be. */
  vtkBCCInterpolator* GetRootScheme(vtkBCCImageData* input, vtkDataArray* array);
  void ReleaseRootScheme();
  vtkSmartPointer<vtkBCCInterpolator> Root;
  RootSchemeKey RootKey;

  vtkBCCContourFilter(const vtkBCCContourFilter&) = delete;
  void operator=(const vtkBCCContourFilter&) = delete;
};

#endif
