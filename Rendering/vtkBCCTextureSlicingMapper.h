/**
 * @class   vtkBCCTextureSlicingMapper
 * @brief   texture-slicing volume mapper for BCC and Cartesian volumes (thesis chapter 4)
 *
 * Renders a volume as textured, semi-transparent slices blended back to
 * front (thesis 4.1), through OpenGL 3.2 with its own shaders
 * (Shaders/vtkBCCTextureSlicing{VS,FS}.glsl). BCC volumes (a vtkBCCImageData
 * or any vtkImageData carrying the `BCCLattice` field-data description) and
 * Cartesian volumes run through the same code.
 *
 * Modes (SetMode):
 * - MODE_3D (default, thesis 4.5): one 3D texture of the samples in VTK point
 *   order (the thesis's BCC storage, eq. 1.9); view-aligned slices at
 *   SliceSpacing (default: the lattice's equivalent Cartesian spacing
 *   T/sqrt(2) on BCC, the smallest spacing on Cartesian data), anchored to a
 *   fixed family of planes so that slices do not swim as the camera moves,
 *   each polygon the plane clipped to the BCC bounds (the odd planes' +T/2
 *   strip included). Every fragment reconstructs the lattice with a scheme of
 *   the shared GLSL library (Shaders/vtkBCCReconstruction*.glsl, the
 *   vtkBCCInterpolatorFactory names): the inverse shear of thesis 4.5
 *   (alternative-sheared-trilinear, one hardware fetch, default), nearest,
 *   barycentric, trilinear-2, cosine-bspline, quintic-box-spline (its
 *   prefiltered coefficients, vtkBCCQuinticBoxSplineInterpolator INTERPOLATING,
 *   are uploaded in place of the samples; scalar only),
 *   two-lattice-cubic-bspline (its coefficients as two stacked sub-lattice
 *   grids, 16 hardware trilinear fetches; scalar only, never re-laid along the
 *   view by ShearAlongView). Cartesian data: one
 *   hardware trilinear fetch.
 * - MODE_2D (thesis 4.2-4.4): three axis-aligned stacks of 2D textures (one
 *   GL 2D texture array each). Every axis-aligned plane family of a BCC
 *   lattice is a square grid of edge T at spacing T/2, alternate planes
 *   offset by (T/2, T/2): the x and y stacks hold 2 nx (2 ny) planes of
 *   ny x ceil(nz/2) (nx x ceil(nz/2)) samples, the z stack the nz storage
 *   planes; the offset of odd planes is applied to their texture coordinates
 *   (the thesis's second choice). The stack most perpendicular to the view is
 *   drawn; a stack is built on the first view that needs it and kept
 *   (GetStackResident(), GetResidentTextureMemory()). Without
 *   MultiTextureBlending the slices lie on the lattice planes (bilinear in
 *   the planes); with it, intermediate slices at SliceSpacing blend the two
 *   neighbouring planes (thesis 4.3, eq. 4.1: on BCC the bilinear plus
 *   spatial interpolation of a sheared cell).
 *
 * Texture formats: uint8 samples are uploaded as they are (GL_R8, one byte
 * per texel); other types, the samples with their gradient (shading), the
 * pre-classified colours and the box-spline coefficients as 32-bit floats.
 *
 * Classification (SetClassification): POST_CLASSIFICATION (default; the
 * vtkVolumeProperty's colour and scalar opacity, tabulated over the finite
 * range of the scalars on the bins of vtkBCCTransferFunctionTable, the
 * table every classification, the skipping test and the pre-integration
 * input read), PRE_CLASSIFICATION (the samples are classified on
 * the CPU into associated RGBA, which is then interpolated), PRE_INTEGRATION
 * (slabs between adjacent slices, thesis 4.4: front and back scalar and the
 * slab length index the 3D table of bccPreIntegration.h, exact for the
 * piecewise-linear ramp). Opacity is corrected for the length of each
 * fragment's slab along its ray (slice spacing over the cosine between the
 * ray and the slice normal: T/2 per lattice plane in 2D mode, per axis,
 * perspective included) against ScalarOpacityUnitDistance.
 *
 * Blend modes (vtkVolumeMapper::BlendMode): COMPOSITE; MAXIMUM_INTENSITY and
 * MINIMUM_INTENSITY (glBlendEquation MAX / MIN of the scalar into an
 * offscreen buffer, classified afterwards, as VTK's GPU mapper does);
 * ADDITIVE (the sum of opacity x normalised scalar x slab length / unit
 * distance, grey); ISOSURFACE (the vtkVolumeProperty's first iso-surface
 * value: a fragment is kept when the value lies between the scalar on its
 * slice and on the next slice behind it, shaded, coloured and made opaque by
 * the transfer functions at the iso value; every other fragment is
 * discarded). AVERAGE_INTENSITY is refused with an error.
 *
 * Shading (vtkVolumeProperty Shade, composite and iso-surface): Phong with the
 * renderer's lights (two-sided, VTK's rule, vtkBCCVolumeMapperHelper), the
 * property's ambient, diffuse, specular and power; with ToneShading on,
 * Gooch tone shading (cool-to-warm by n.l, thesis 7.4.1). Gradients
 * (GradientSource): SCHEME_DERIVATIVE (3D mode: the exact derivative of the
 * reconstruction; Cartesian: of the trilinear interpolation),
 * GRADIENT_TEXTURE (per-sample gradients uploaded with the scalars and
 * reconstructed like them: vtkBCCGradientFilter's central differences 3 on
 * BCC, central differences on Cartesian data, or the point array
 * GradientArrayName when set), or AUTOMATIC (default): SCHEME_DERIVATIVE for
 * BCC schemes whose derivative is continuous (the quintic box spline,
 * vtkBCCVolumeMapperHelper::HasContinuousGradient), GRADIENT_TEXTURE
 * otherwise. The derivative of the default inverse shear (and of
 * barycentric, trilinear-2, cosine-bspline) jumps between cells and draws
 * their cross-hatch over the flat surfaces of CT scans; the gradient texture
 * removes it at no extra frame time (a 4-component fetch instead of the
 * derivative's arithmetic; 2-core llvmpipe, against a fine CPU quintic
 * reference: CT head cross-hatch 9.6% -> 5.2%, PSNR 24.3 -> 27.5 dB; MNI152
 * brain 8.7% -> 3.3%, 28.3 -> 33.9 dB; 0.6-1.0x the frame time; measured by
 * `python3 -m vtkbcc shading`, docs/shading.md), for a one-time estimate and
 * 4x the texture memory. 2D mode always shades with the gradient
 * texture.
 *
 * Empty-space skipping (EmptySpaceSkipping, default on): the samples (the
 * quintic box spline's coefficients when it is the scheme) are cut into
 * bricks of 16^3 (bcc::OccupancyGrid, bccOccupancyGrid.h), each with the range
 * of every site whose kernel reaches it; every frame classifies the bricks
 * against the transfer-function table and the blend mode (composite,
 * additive, pre-classified: zero opacity over the range; MIP / MinIP: below
 * the first / above the last visible value; iso-surface: the value outside
 * the range; pre-integration and iso-surfaces widen the reach by the longest
 * slab), and each slice is drawn only where bricks are not empty (whole,
 * when fewer than a tenth of the bricks are empty): in 3D over the bounding
 * box of the non-empty bricks the plane cuts (one polygon per slice), in 2D as
 * the rectangles of the non-empty bricks of its layer. The pieces tile the slice polygon exactly, and the polygons reach
 * slightly past the samples' box whose faces the fragment shader applies,
 * so the image equals the one without skipping (up to the rounding of the
 * interpolated positions).
 *
 * Compositing: slices are blended with premultiplied colour (ONE,
 * ONE_MINUS_SRC_ALPHA) into a floating-point framebuffer that starts with
 * the scene's colour and depth, so opaque geometry in front hides the
 * volume; the result is copied back to the window.
 *
 * Degenerate input: a flat volume (one plane of a BCC lattice, one sample
 * along an axis of a Cartesian grid) encloses no volume and draws nothing.
 * Non-finite samples (NaN, Inf) are empty space: fragments whose
 * reconstruction meets one are discarded.
 *
 * Refused with an error: multi-component scalars, cell scalars, gradient
 * opacity, 2D transfer functions, cropping, clipping planes, masks, a
 * non-identity direction matrix, schemes without a GPU form, the quintic box
 * spline with pre-classification or a gradient texture, shaded pre-classification, pre-integration with a blend mode
 * other than COMPOSITE, AVERAGE_INTENSITY.
 *
 * @sa vtkBCCGPURayCastMapper vtkBCCProjectedTetrahedraMapper vtkBCCRayCastMapper
 */
#ifndef vtkBCCTextureSlicingMapper_h
#define vtkBCCTextureSlicingMapper_h

#include "vtkBCCRenderingModule.h" // For export macro
#include "vtkVolumeMapper.h"

#include <memory> // For std::unique_ptr

class vtkRenderer;
class vtkVolume;
class vtkWindow;

class VTKBCCRENDERING_EXPORT vtkBCCTextureSlicingMapper : public vtkVolumeMapper
{
public:
  static vtkBCCTextureSlicingMapper* New();
  vtkTypeMacro(vtkBCCTextureSlicingMapper, vtkVolumeMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Modes
  {
    MODE_3D = 0,
    MODE_2D = 1
  };

  ///@{
  /** 3D view-aligned slices (default) or 2D axis-aligned stacks. */
  vtkSetClampMacro(Mode, int, MODE_3D, MODE_2D);
  vtkGetMacro(Mode, int);
  void SetModeTo3D() { this->SetMode(MODE_3D); }
  void SetModeTo2D() { this->SetMode(MODE_2D); }
  ///@}

  enum Classifications
  {
    POST_CLASSIFICATION = 0,
    PRE_CLASSIFICATION = 1,
    PRE_INTEGRATION = 2
  };

  ///@{
  /** Where the transfer function is applied (see the class doc). */
  vtkSetClampMacro(Classification, int, POST_CLASSIFICATION, PRE_INTEGRATION);
  vtkGetMacro(Classification, int);
  void SetClassificationToPost() { this->SetClassification(POST_CLASSIFICATION); }
  void SetClassificationToPre() { this->SetClassification(PRE_CLASSIFICATION); }
  void SetClassificationToPreIntegration() { this->SetClassification(PRE_INTEGRATION); }
  ///@}

  ///@{
  /**
   * 3D mode: the reconstruction scheme (vtkBCCInterpolatorFactory::Scheme),
   * default ALTERNATIVE_SHEARED_TRILINEAR. SetSchemeByName takes the factory's
   * names and returns false (with an error) for an unknown one. Ignored on
   * Cartesian data (trilinear). The volume property's NEAREST interpolation
   * selects the nearest scheme (and nearest filtering of the 2D stacks).
   */
  vtkSetMacro(Scheme, int);
  vtkGetMacro(Scheme, int);
  bool SetSchemeByName(const char* name);
  const char* GetSchemeName();
  ///@}

  /** True when `scheme` (factory numbering) can be sliced here. */
  static bool IsSchemeSupported(int scheme);

  ///@{
  /**
   * Distance between slices in data units; 0 (default) for the lattice's
   * default: 3D mode the equivalent Cartesian spacing (T/sqrt(2) on BCC), 2D
   * mode the plane spacing of the principal stack. 2D mode uses it only with
   * MultiTextureBlending (slices on the planes otherwise).
   */
  vtkSetClampMacro(SliceSpacing, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SliceSpacing, double);
  ///@}

  ///@{
  /**
   * 3D mode on BCC volumes: shear planes perpendicular to the principal view
   * axis (end of thesis 4.5). The storage is z-interleaved, so the inverse
   * shear (and every scheme's parity rule) runs along z; with this on, views
   * whose principal axis is x or y draw from a copy of the samples re-laid
   * as the z-interleaved storage of that axis (built when a view needs it,
   * resident beside the storage: up to 3x the texture memory), and the image
   * pops where the principal axis changes. Default off.
   */
  vtkSetMacro(ShearAlongView, vtkTypeBool);
  vtkGetMacro(ShearAlongView, vtkTypeBool);
  vtkBooleanMacro(ShearAlongView, vtkTypeBool);
  ///@}

  ///@{
  /** 2D mode: intermediate slices blend adjacent planes (thesis 4.3). Default off. */
  vtkSetMacro(MultiTextureBlending, vtkTypeBool);
  vtkGetMacro(MultiTextureBlending, vtkTypeBool);
  vtkBooleanMacro(MultiTextureBlending, vtkTypeBool);
  ///@}

  ///@{
  /** Gooch tone shading instead of Phong when the property shades. Default off. */
  vtkSetMacro(ToneShading, vtkTypeBool);
  vtkGetMacro(ToneShading, vtkTypeBool);
  vtkBooleanMacro(ToneShading, vtkTypeBool);
  ///@}

  enum GradientSources
  {
    SCHEME_DERIVATIVE = 0,
    GRADIENT_TEXTURE = 1,
    AUTOMATIC = 2
  };

  ///@{
  /** Where shading takes its gradient from (default AUTOMATIC; see the class doc). */
  vtkSetClampMacro(GradientSource, int, SCHEME_DERIVATIVE, AUTOMATIC);
  vtkGetMacro(GradientSource, int);
  void SetGradientSourceToSchemeDerivative() { this->SetGradientSource(SCHEME_DERIVATIVE); }
  void SetGradientSourceToGradientTexture() { this->SetGradientSource(GRADIENT_TEXTURE); }
  void SetGradientSourceToAutomatic() { this->SetGradientSource(AUTOMATIC); }
  ///@}

  ///@{
  /**
   * Empty-space skipping (default on): each slice is drawn only over the
   * bricks of 16^3 samples (bccOccupancyGrid.h) that can add to the
   * image (3D: over their bounding box in the slice), decided per frame from the range of the samples (or quintic
   * coefficients) within the scheme's reach of each brick and the current
   * transfer function and blend mode; the image is the same as without it.
   */
  vtkSetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkGetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkBooleanMacro(EmptySpaceSkipping, vtkTypeBool);
  ///@}

  /** The gradient source of 3D slicing of a BCC (`bcc` true) or Cartesian
   * volume with the scheme `scheme`: SCHEME_DERIVATIVE or GRADIENT_TEXTURE
   * (AUTOMATIC resolved). */
  int GetEffectiveGradientSource(bool bcc, int scheme);

  ///@{
  /** A 3-component point array of gradients to upload for GRADIENT_TEXTURE (empty: estimated). */
  vtkSetStringMacro(GradientArrayName);
  vtkGetStringMacro(GradientArrayName);
  ///@}

  /** The BCC bounds of the samples (the Cartesian bounds of plain image data). */
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { this->Superclass::GetBounds(bounds); }

  ///@{
  /** What the last frame did. */
  /** Slices drawn. */
  int GetLastSliceCount();
  /** Slice spacing used (data units). */
  double GetLastSliceSpacing();
  /** 2D mode: the stack axis (0 x, 1 y, 2 z); -1 in 3D mode or before a frame. */
  int GetLastStackAxis();
  /** 3D mode: the axis the drawn texture's storage interleaves along (2 unless ShearAlongView). */
  int GetLastShearAxis();
  /** Wall time of Render() in seconds (CPU side; the GL work may finish later). */
  double GetLastRenderTime();
  /** The fraction of the slice polygons' area that empty-space skipping left out (0 without it). */
  double GetLastSkippedFraction();
  ///@}

  ///@{
  /** Resident textures: is the 2D stack of `axis` built; bytes of all the mapper's volume textures. */
  bool GetStackResident(int axis);
  double GetStackMemory(int axis);
  double GetResidentTextureMemory();
  ///@}

  void Render(vtkRenderer* renderer, vtkVolume* volume) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkBCCTextureSlicingMapper();
  ~vtkBCCTextureSlicingMapper() override;

  int Mode = MODE_3D;
  int Classification = POST_CLASSIFICATION;
  int Scheme;
  double SliceSpacing = 0.0;
  vtkTypeBool MultiTextureBlending = 0;
  vtkTypeBool ToneShading = 0;
  vtkTypeBool ShearAlongView = 0;
  int GradientSource = AUTOMATIC;
  vtkTypeBool EmptySpaceSkipping = 1;
  char* GradientArrayName = nullptr;

private:
  vtkBCCTextureSlicingMapper(const vtkBCCTextureSlicingMapper&) = delete;
  void operator=(const vtkBCCTextureSlicingMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
