/**
 * @class   vtkBCCTextureSlicingMapper
 * @brief   texture-slicing volume mapper for BCC and Cartesian volumes (thesis chapter 4)
 *
 * Renders a volume as textured, semi-transparent slices blended back to front
 * (thesis 4.1) with its own OpenGL 3.2 program
 * (Shaders/vtkBCCTextureSlicing*.glsl); BCC volumes (a vtkBCCImageData or any
 * vtkImageData carrying the `BCCLattice` description) and Cartesian volumes
 * run through the same code. MODE_3D (default, thesis 4.5): view-aligned
 * slices at SliceSpacing (default the equivalent Cartesian spacing
 * T/sqrt(2)) through one 3D texture of the samples in VTK point order, each
 * fragment reconstructed with a scheme of the shared GLSL library
 * (vtkBCCGLSLReconstruction; default the inverse shear of thesis 4.5).
 * MODE_2D (thesis 4.2-4.4): three stacks of 2D textures, one per axis-aligned
 * plane family, with MultiTextureBlending for intermediate slices.
 * Classification: post (default), pre, or pre-integrated slabs (thesis 4.4);
 * opacity is corrected for each fragment's slab length against
 * ScalarOpacityUnitDistance (under parallel projection every slab has the
 * same length, and post-classified compositing reads a transfer-function
 * table corrected for it). Blend modes: composite, MIP, MinIP, additive,
 * iso-surface; Phong or Gooch tone shading (thesis 7.4.1) from the scheme's
 * derivative or a gradient texture (GradientSource). EmptySpaceSkipping
 * draws each slice only where its bricks can be seen, and SlicesPerFragment
 * lets one polygon stand for neighbouring slices (its fragments composite
 * their slabs); the image is the same.
 * Modes, conventions and refusals in detail: Rendering/README.md.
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
   * bricks (bccOccupancyGrid.h; in 3D 4^3 samples, or 8^3 and up for
   * volumes of more than 16384 such bricks, merged into boxes; 16^3 in 2D)
   * that can add to the image, decided per frame from the range of
   * the samples (or quintic coefficients) within the scheme's reach of each
   * brick and the current transfer function and blend mode. Composite and
   * iso-surface blending also composite the slices front to back and end
   * each pixel once its opacity is within half an 8-bit level of 1 (early
   * ray termination). The image is the same as without it within 1/255.
   */
  vtkSetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkGetMacro(EmptySpaceSkipping, vtkTypeBool);
  vtkBooleanMacro(EmptySpaceSkipping, vtkTypeBool);
  ///@}

  ///@{
  /**
   * 3D mode: how many neighbouring slices one polygon stands for (1 to 4,
   * default 4). It lies on the nearest of them, and each fragment
   * composites its own slab and the ones behind it along its ray (front to
   * back, each slab with its own opacity correction), so that fewer
   * fragments are rasterised and blended. The polygon reaches as far as the
   * samples of the slices behind project onto it; with empty-space skipping
   * a brick counts as empty only where the slabs behind it are transparent
   * too (the kernel's reach grows by those slabs). The farthest slices form
   * a smaller group when the count does not divide. The image is that of
   * single slices within 1/255. The quintic box spline (whose fragments
   * evaluate all their points in one loop) and 2D mode draw single slices.
   */
  vtkSetClampMacro(SlicesPerFragment, int, 1, 4);
  vtkGetMacro(SlicesPerFragment, int);
  ///@}

  ///@{
  /**
   * Early ray termination (EmptySpaceSkipping with composite or iso-surface
   * blending) tests the composite's opacity every few slabs in a pass over
   * the volume's rectangle on the screen. With FramebufferFetch on (default)
   * and a driver that offers EXT_shader_framebuffer_fetch, that pass reads
   * the composite as its own framebuffer, so the slices and the tests go to
   * one draw buffer without a switch in between (a switch ends the batch of
   * work a tile-based renderer such as Mesa's llvmpipe spreads over its
   * threads); otherwise, and when off, it samples the composite as a texture
   * while drawing to another buffer. The image is the same either way.
   */
  vtkSetMacro(FramebufferFetch, vtkTypeBool);
  vtkGetMacro(FramebufferFetch, vtkTypeBool);
  vtkBooleanMacro(FramebufferFetch, vtkTypeBool);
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
  /** Polygons among them that stood for more than one slice (SlicesPerFragment). */
  int GetLastSliceGroups();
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
  /** Whether the early ray termination tests read the framebuffer (FramebufferFetch; false when
   * the frame ended no rays early or tested by the texture). */
  bool GetLastFramebufferFetch();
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
  int SlicesPerFragment = 4;
  vtkTypeBool FramebufferFetch = 1;
  char* GradientArrayName = nullptr;

private:
  vtkBCCTextureSlicingMapper(const vtkBCCTextureSlicingMapper&) = delete;
  void operator=(const vtkBCCTextureSlicingMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
