/**
 * @class   vtkBCCProjectedTetrahedraMapper
 * @brief   projected-tetrahedra volume mapper for BCC (and Cartesian) volumes
 *
 * Cell projection on the natural tetrahedra of a regular lattice (thesis
 * chapter 5, sections 6.4 and 7.5, Mattausch 2003): the Delaunay tetrahedra
 * of a BCC volume (6 per sample), or 5 per cube of a Cartesian volume in
 * alternating states, each split into 3 or 4 triangles around its thick
 * point (Shirley and Tuchman 1990; exact for orthographic projection). Only
 * tetrahedra of non-zero opacity are visited, through traversal complexes
 * (thesis 5.6, after Orchard and Moeller 2001) rebuilt when the data or the
 * opacity change, and complexes outside the view frustum are skipped.
 * VisibilityOrder: EXACT sorts BCC tetrahedra by the power order of their
 * circumcentres (Edelsbrunner 1989); TRAVERSAL draws complex after complex
 * as the thesis does (not exact on BCC); Cartesian cubes are always drawn in
 * exact axis order. OpticalModel: LINEAR, EXPONENTIAL (Stein, Becker and Max
 * 1994) or PRE_INTEGRATED (thesis eq. 5.1, Roettger et al. 2003;
 * bccPreIntegration.h). Shading (thesis 5.9) follows ShadingModel over the
 * renderer's first 8 lights with gradients from GradientArrayName or
 * GradientMethod. Colour and opacity come from component 0 of the
 * vtkVolumeProperty (vtkBCCTransferFunctionTable over the mapped array's
 * finite range). Needs OpenGL 3.2; the GL side is vtkBCCProjectedTetrahedraGL.
 *
 * @sa vtkBCCRayCastMapper vtkBCCImageDataToUnstructuredGrid vtkBCCGradientFilter
 */
#ifndef vtkBCCProjectedTetrahedraMapper_h
#define vtkBCCProjectedTetrahedraMapper_h

#include "vtkBCCGradientFilter.h"   // For the GradientMethod range
#include "vtkBCCRenderingModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include <string> // For GradientArrayName

class vtkDataArray;
class vtkImageData;
class vtkRenderer;
class vtkVolume;
class vtkWindow;

class VTKBCCRENDERING_EXPORT vtkBCCProjectedTetrahedraMapper : public vtkVolumeMapper
{
public:
  static vtkBCCProjectedTetrahedraMapper* New();
  vtkTypeMacro(vtkBCCProjectedTetrahedraMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum OpticalModels
  {
    LINEAR = 0,
    EXPONENTIAL = 1,
    PRE_INTEGRATED = 2
  };

  enum ShadingModels
  {
    PRE_INTEGRATION_GOURAUD = 0,
    PRE_INTEGRATION_PHONG = 1,
    PRE_INTEGRATED_GOURAUD = 2
  };

  enum VisibilityOrders
  {
    EXACT = 0,
    TRAVERSAL = 1
  };

  ///@{
  /** The optical model (default PRE_INTEGRATED). */
  vtkSetClampMacro(OpticalModel, int, LINEAR, PRE_INTEGRATED);
  vtkGetMacro(OpticalModel, int);
  void SetOpticalModelToLinear() { this->SetOpticalModel(LINEAR); }
  void SetOpticalModelToExponential() { this->SetOpticalModel(EXPONENTIAL); }
  void SetOpticalModelToPreIntegrated() { this->SetOpticalModel(PRE_INTEGRATED); }
  ///@}

  ///@{
  /**
   * The shading scheme used when the volume property's Shade is on (default
   * PRE_INTEGRATION_PHONG): PRE_INTEGRATION_GOURAUD lights per vertex and
   * modulates the optical model's colour, adding the highlight afterwards;
   * PRE_INTEGRATION_PHONG interpolates the normals and lights per fragment;
   * PRE_INTEGRATED_GOURAUD pre-integrates the diffuse term over
   * ((n.l)_f, (n.l)_b, l) and the specular term over ((n.h)^k_f, (n.h)^k_b,
   * l) with the constant extinction ShadingExtinction.
   */
  vtkSetClampMacro(ShadingModel, int, PRE_INTEGRATION_GOURAUD, PRE_INTEGRATED_GOURAUD);
  vtkGetMacro(ShadingModel, int);
  ///@}

  ///@{
  /** How BCC tetrahedra are ordered (default EXACT); Cartesian cubes are
   * always traversed, which is exact. */
  vtkSetClampMacro(VisibilityOrder, int, EXACT, TRAVERSAL);
  vtkGetMacro(VisibilityOrder, int);
  ///@}

  ///@{
  /** Pre-integration table size: texels per scalar axis (default 128) and
   * along the segment length (default 32); clamped to [2, 512] and
   * [2, 256]. */
  vtkSetClampMacro(PreIntegrationScalarResolution, int, 2, 512);
  vtkGetMacro(PreIntegrationScalarResolution, int);
  vtkSetClampMacro(PreIntegrationLengthResolution, int, 2, 256);
  vtkGetMacro(PreIntegrationLengthResolution, int);
  ///@}

  ///@{
  /** Constant extinction (per unit length) of the diffuse and specular
   * tables of PRE_INTEGRATED_GOURAUD; <= 0 (default) means the mean
   * extinction of the transfer function where it is not zero. */
  vtkSetMacro(ShadingExtinction, double);
  vtkGetMacro(ShadingExtinction, double);
  ///@}

  ///@{
  /** Point array with precomputed gradients (3 components, world units;
   * default "Gradient"); used for shading when the input has it. */
  void SetGradientArrayName(const char* name);
  const char* GetGradientArrayName() { return this->GradientArrayName.c_str(); }
  ///@}

  ///@{
  /** Gradient estimator when the input has no gradient array
   * (vtkBCCGradientFilter::Methods; default CENTRAL_DIFFERENCES_3). */
  vtkSetClampMacro(GradientMethod, int, vtkBCCGradientFilter::CENTRAL_DIFFERENCES_1,
    vtkBCCGradientFilter::RECONSTRUCTION);
  vtkGetMacro(GradientMethod, int);
  ///@}

  ///@{
  /**
   * Statistics of the last structure build and frame (thesis Table 7.4):
   * tetrahedra of the volume, tetrahedra of non-zero opacity, traversal
   * complexes holding one (visible complexes), the virtual complexes of the
   * structure (scanlines, slices and the 8 corners), the samples that are
   * vertices of visible complexes (the thesis's q), and the tetrahedra drawn
   * in the last frame.
   */
  vtkIdType GetNumberOfTetrahedra();
  vtkIdType GetNumberOfVisibleTetrahedra();
  vtkIdType GetNumberOfVisibleComplexes();
  vtkIdType GetNumberOfVirtualComplexes();
  vtkIdType GetNumberOfComplexVertices();
  vtkIdType GetNumberOfDrawnTetrahedra();
  ///@}

  ///@{
  /**
   * Memory: the bytes this mapper's visibility structure holds, and the
   * thesis's estimate m = 13 s + 17 t + 25 q (eq. 7.1) for the same volume
   * (s samples, t visible plus virtual complexes, q complex vertices).
   */
  vtkIdType GetStructureMemorySize();
  vtkIdType GetThesisMemoryEstimate();
  ///@}

  ///@{
  /** Times of the last frame in seconds: building the structure (0 when it
   * was reused), the CPU work of the traversal (ordering, projection,
   * vertex generation) and the whole Render(). */
  double GetLastStructureBuildTime();
  double GetLastTraversalTime();
  double GetLastRenderTime();
  ///@}

  /** True when the current input is drawn as a BCC lattice (it carries the
   * lattice description), false for a Cartesian volume. */
  bool IsRenderingBCC();

  /** Draw the volume. */
  void Render(vtkRenderer* renderer, vtkVolume* volume) override;

  ///@{
  /** The bounds of the input's samples (on BCC the odd planes' half shift
   * included). */
  double* GetBounds() VTK_SIZEHINT(6) override;
  void GetBounds(double bounds[6]) override;
  ///@}

  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkBCCProjectedTetrahedraMapper();
  ~vtkBCCProjectedTetrahedraMapper() override;

  int OpticalModel;
  int ShadingModel;
  int VisibilityOrder;
  int PreIntegrationScalarResolution;
  int PreIntegrationLengthResolution;
  double ShadingExtinction;
  int GradientMethod;
  std::string GradientArrayName;

private:
  vtkBCCProjectedTetrahedraMapper(const vtkBCCProjectedTetrahedraMapper&) = delete;
  void operator=(const vtkBCCProjectedTetrahedraMapper&) = delete;

  /** Render() after its checks: analysis, classification, tables, drawing. */
  void RenderVolume(vtkRenderer* renderer, vtkVolume* volume,
    vtkImageData* image, vtkDataArray* scalars);

  class vtkInternals;
  vtkInternals* Internals;
};

#endif
