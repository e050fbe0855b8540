/**
 * @class   vtkBCCProjectedTetrahedraMapper
 * @brief   projected-tetrahedra volume mapper for BCC (and Cartesian) volumes
 *
 * Cell projection on the natural tetrahedra of a regular lattice (thesis
 * chapter 5, sections 6.4 and 7.5): the Delaunay tetrahedra of a BCC volume
 * (6 per sample), or, for a plain Cartesian vtkImageData, the 5-tetrahedra
 * split of every cube with the two rotational states alternating in a
 * checkerboard (Shirley and Tuchman 1990) so that the faces match. Each
 * tetrahedron is split into 3 or 4 triangles around its "thick" point by
 * its projected outline; the ray integral through the thick point is set
 * at that vertex, and the rasteriser interpolates the rest (exact for
 * orthographic projection: front scalar, back scalar and length vary
 * affinely over each triangle).
 *
 * Structures (all built here, none stored in the input):
 * - Traversal complexes: on BCC the three octahedra around the primary edges
 *   from a primary sample towards +x, +y and +z (12 tetrahedra; every
 *   tetrahedron has exactly one primary edge, so each is visited once); on
 *   Cartesian data the cube (5 tetrahedra).
 * - A visibility structure after Orchard and Moeller (2001) as adapted by the
 *   thesis (section 5.6): only complexes with at least one tetrahedron of
 *   non-zero opacity are stored, each with a bit mask of its visible
 *   tetrahedra, grouped in scanlines (the thesis's box-face complexes) and
 *   slices (box-edge complexes), with the slow axis outermost. It is rebuilt
 *   only when the input, the scalar array or the opacity transfer function
 *   change; no per-frame work is spent on invisible tetrahedra.
 * - Per-view tables for the 12 (BCC) or 10 (Cartesian) tetrahedron types:
 *   depth order inside a complex, projection class, outline order, the
 *   barycentric weights of the thick point's entry and exit points and the
 *   thickness. The transformed position of a complex's anchor is reused for
 *   all its vertices (an affine map: anchor plus per-view offsets).
 * - Complexes entirely outside the view frustum's side planes are skipped
 *   (a bounding ball per complex), so zooming in draws only what is seen.
 *
 * Order: back to front along the slow, medium and fast axes (the axis most
 * collinear with the view outermost, each axis walked away from the eye).
 * On Cartesian data this order is exact for orthographic and perspective
 * projection (every cube is separated from the next by an axis plane). On
 * BCC the complexes are not separable by axis planes: two neighbouring
 * complexes can each hold a tetrahedron in front of one of the other's, so
 * no order of whole complexes is correct (Testing/Core/TestCellProjection:
 * the thesis's complex order is a visibility order only for view directions
 * whose three components have the same sign; elsewhere up to 7% of the
 * face-adjacent pairs come out of order). VisibilityOrder EXACT (default)
 * therefore sorts the visible tetrahedra by the depth of their circumcentres
 * (for a viewpoint at infinity), or by the distance of the circumcentres
 * from the eye (perspective): the power order, which is a correct
 * visibility order for Delaunay tetrahedralisations (Edelsbrunner 1989,
 * "An acyclicity theorem for cell complexes in d dimensions"). TRAVERSAL
 * draws complex after complex as the thesis does (depth-sorted inside each
 * complex), faster, with the ordering error that the tests measure.
 *
 * Optical models (OpticalModel):
 * - LINEAR: the original algorithm: colour and opacity of the thick vertex
 *   (colour at the mean scalar, opacity 1 - exp(-tau l)) interpolated
 *   linearly to the outline's zero opacity.
 * - EXPONENTIAL: exponential transparency (Stein, Becker, Max 1994): the
 *   extinction tau and the length l are interpolated, the fragment computes
 *   1 - exp(-tau l).
 * - PRE_INTEGRATED (default): a 3D table over (s_f, s_b, l) of the exact ray
 *   integral of a linear ramp (thesis eq. 5.1; Roettger et al. 2003),
 *   associated colours, blended with (ONE, ONE_MINUS_SRC_ALPHA); its
 *   resolution is PreIntegrationScalarResolution x
 *   PreIntegrationScalarResolution x PreIntegrationLengthResolution.
 *
 * Shading (when the vtkVolumeProperty's Shade is on; thesis section 5.9),
 * with the property's Ambient, Diffuse, Specular and SpecularPower, summed
 * over the renderer's switched-on lights (the first 8; directional lights,
 * and positional ones as point lights without attenuation or cone, as
 * vtkBCCVolumeMapperHelper collects them; a white headlight if none is on),
 * two-sided:
 * - PRE_INTEGRATION_GOURAUD: lighting per vertex, interpolated, modulating
 *   the optical model's colour; the highlight is added afterwards.
 * - PRE_INTEGRATION_PHONG: the normals are interpolated and the lighting
 *   computed per fragment.
 * - PRE_INTEGRATED_GOURAUD: separate pre-integration tables for the diffuse
 *   term (over (n.l)_f, (n.l)_b, l) and the specular term (over
 *   (n.h)^n_f, (n.h)^n_b, l) with a constant extinction
 *   (ShadingExtinction) added to the ambient (transfer-function) table.
 * Gradients come from the point array GradientArrayName when the input has
 * it (e.g. vtkBCCGradientFilter's "Gradient"), otherwise they are estimated
 * with GradientMethod (vtkBCCGradientFilter's methods on BCC, central
 * differences on Cartesian data; vtkBCCVolumeMapperHelper::EstimateGradients)
 * when shading first needs them. The default, CENTRAL_DIFFERENCES_3, is the
 * best of the estimates measured for shading (`python3 -m vtkbcc shading`,
 * docs/shading.md: against a fine quintic-box-spline reference it beats CD1
 * and Sobel on the CT head, the MNI152 brain, Fuel and Neghip (by 0.5-1.8 dB
 * over the better of the two) and trails CD1 by 0.3 dB on Nucleon); the quintic box spline's gradient at
 * the samples (vtkBCCGradientFilter RECONSTRUCTION, handed over as the
 * "Gradient" array) is 0.8-2.9 dB closer still, for the box-spline
 * prefilter's setup.
 *
 * Colour and opacity come from the vtkVolumeProperty (component 0: its
 * colour or grey transfer function, scalar opacity and
 * ScalarOpacityUnitDistance, as for VTK's own mappers), sampled at 256 bins
 * over the finite scalar range of the mapped array (what the models and the
 * pre-integration see); which tetrahedra are visible is decided on 1024 bins
 * plus the opacity function's nodes, so no visible tetrahedron is dropped. Perspective cameras are supported: cells are
 * then classified per tetrahedron in normalized device coordinates and the
 * thickness measured in eye space; the attributes are interpolated linearly
 * in screen space, an approximation whose error the tests measure against
 * the ray caster. Without an OpenGL 3.2 context the mapper reports an
 * error and draws nothing.
 *
 * @sa vtkBCCRayCastMapper vtkBCCImageDataToUnstructuredGrid vtkBCCGradientFilter
 */
#ifndef vtkBCCProjectedTetrahedraMapper_h
#define vtkBCCProjectedTetrahedraMapper_h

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
  /** The shading scheme used when the volume property's Shade is on
   * (default PRE_INTEGRATION_PHONG). */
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
  vtkSetClampMacro(GradientMethod, int, 0, 5);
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
