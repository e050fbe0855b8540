/**
 * @class   vtkBCCGPURayCastMapper
 * @brief   VTK's GPU ray caster sampling the BCC reconstruction
 *
 * A vtkOpenGLGPUVolumeRayCastMapper whose volume fetches reconstruct the BCC
 * lattice instead of reading its storage as a Cartesian grid. The volume
 * texture holds the samples in VTK point order, the thesis's BCC storage
 * (eq. 1.9); the GLSL library of Shaders/vtkBCCReconstruction*.glsl goes
 * before VTK's fragment code through the volume's vtkShaderProperty and
 * redefines `texture3D`, so VTK's blend modes, shading, gradient opacity, 2D
 * transfer functions, cropping, clipping planes, jittering, opaque geometry
 * and picking run on the lattice with VTK's own code (user replacements of
 * other shader tags keep working). Input: a vtkBCCImageData or any
 * vtkImageData carrying the `BCCLattice` description; Cartesian data renders
 * as with the superclass (plus empty-space skipping). The drawn box is the
 * BCC bounds; AutoAdjustSampleDistances steps by the equivalent Cartesian
 * spacing; a piece composites only the samples it owns. Refusals and the
 * implementation: Rendering/README.md. Do not put a BCC volume behind
 * vtkSmartVolumeMapper: it may resample the input. References: Mattausch
 * 2003 (sections 3.6, 4.5); Sigg and Hadwiger, Fast Third-Order Texture
 * Filtering, GPU Gems 2, ch. 20, 2005; Gooch et al. 1998 (tone shading).
 *
 * @sa vtkBCCInterpolatorFactory vtkBCCRayCastMapper vtkBCCTextureSlicingMapper
 */
#ifndef vtkBCCGPURayCastMapper_h
#define vtkBCCGPURayCastMapper_h

#include "vtkBCCRenderingModule.h" // For export macro
#include "vtkOpenGLGPUVolumeRayCastMapper.h"

#include <memory> // For std::unique_ptr
#include <string> // For std::string

class vtkDataArray;

class VTKBCCRENDERING_EXPORT vtkBCCGPURayCastMapper : public vtkOpenGLGPUVolumeRayCastMapper
{
public:
  static vtkBCCGPURayCastMapper* New();
  vtkTypeMacro(vtkBCCGPURayCastMapper, vtkOpenGLGPUVolumeRayCastMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The reconstruction scheme (vtkBCCInterpolatorFactory::Scheme), default
   * BARYCENTRIC (the linear box spline). Each GLSL scheme follows the CPU
   * kernel of the same name: NEAREST, ALTERNATING_SHEARED_TRILINEAR (the index
   * grid inverse-sheared, one hardware trilinear fetch; thesis 3.6, 4.5),
   * BARYCENTRIC, TRILINEAR_2 (linear DC-spline), COSINE_BSPLINE,
   * QUINTIC_BOX_SPLINE (the interpolating coefficients of
   * vtkBCCQuinticBoxSplineInterpolator are uploaded in place of the samples)
   * and TWO_LATTICE_CUBIC_BSPLINE (those of
   * vtkBCCTwoLatticeBSplineInterpolator, one padded grid per sub-lattice).
   * Other schemes are refused with an error when rendering. The volume
   * property's InterpolationType NEAREST renders NEAREST whatever Scheme
   * says. SetSchemeByName takes the factory's names and returns false (with
   * an error) for an unknown one.
   */
  vtkSetMacro(Scheme, int);
  vtkGetMacro(Scheme, int);
  bool SetSchemeByName(const char* name);
  const char* GetSchemeName();
  ///@}

  ///@{
  /**
   * How QUINTIC_BOX_SPLINE evaluates a sample; the reconstruction is the same
   * in each (Shaders/vtkBCCReconstructionBoxSpline.glsl) away from the faces.
   * QUINTIC_SAMPLE_LAYOUT: the coefficients uploaded in the samples' layout
   * (clamped beyond the faces), 32 texel fetches cell by cell along the
   * diagonal, the exact gradient 32 more. QUINTIC_TEXEL_FETCHES (default):
   * the coefficients uploaded in the paired layout, each float texel an even
   * site and its odd partner (the site one step along (1,1,1) of the sorted
   * frame) as 12-bit fixed point over the coefficients' range (half the bytes
   * of the samples' layout; the value is exact to half a step, about 1.2e-4
   * of that range), padded with the CPU prefilter's own coefficients beyond
   * the faces (so the value equals vtkBCCQuinticBoxSplineInterpolator's up to
   * the faces), value and exact gradient in one pass in the frame of the
   * sorted fractions (no branches), 22 texel fetches. QUINTIC_LINEAR_FETCHES:
   * the coefficients as two float sub-lattice grids, the value's 32 weights,
   * each two neighbours of one sub-lattice folded into one hardware linear
   * fetch, 16 fetches (after Horacsek and Alim, ACM TOMS 49(2), 2023); GPUs
   * filter with 8-bit fractions, so the value is exact only to about 1/512 of
   * the coefficients' local differences; the gradient by 32 texel fetches in
   * the sorted frame.
   */
  enum QuinticEvaluations
  {
    QUINTIC_SAMPLE_LAYOUT = 0,
    QUINTIC_TEXEL_FETCHES = 1,
    QUINTIC_LINEAR_FETCHES = 2
  };
  vtkSetClampMacro(QuinticEvaluation, int, QUINTIC_SAMPLE_LAYOUT, QUINTIC_LINEAR_FETCHES);
  vtkGetMacro(QuinticEvaluation, int);
  void SetQuinticEvaluationToSampleLayout() { this->SetQuinticEvaluation(QUINTIC_SAMPLE_LAYOUT); }
  void SetQuinticEvaluationToTexelFetches() { this->SetQuinticEvaluation(QUINTIC_TEXEL_FETCHES); }
  void SetQuinticEvaluationToLinearFetches() { this->SetQuinticEvaluation(QUINTIC_LINEAR_FETCHES); }
  ///@}

  /** True when `scheme` (factory numbering) has a GPU implementation here. */
  static bool IsSchemeSupported(int scheme);

  enum GradientSources
  {
    SCHEME_DERIVATIVE = 0,
    CENTRAL_DIFFERENCES = 1,
    AUTOMATIC = 2
  };

  ///@{
  /**
   * Where shading and gradient opacity take the gradient from.
   * SCHEME_DERIVATIVE: the exact derivative of the scheme (NEAREST is shaded
   * with the barycentric gradient of the same samples). CENTRAL_DIFFERENCES:
   * VTK's central differences of the reconstruction, one storage voxel
   * (T, T, T/2) apart. AUTOMATIC (default): SCHEME_DERIVATIVE where the
   * derivative is continuous (vtkBCCVolumeMapperHelper::HasContinuousGradient),
   * else CENTRAL_DIFFERENCES, since a derivative constant per cell draws the
   * cells as a cross-hatch over flat surfaces (docs/shading.md). Frames without
   * shading or gradient opacity compute no gradient.
   */
  vtkSetClampMacro(GradientSource, int, SCHEME_DERIVATIVE, AUTOMATIC);
  vtkGetMacro(GradientSource, int);
  void SetGradientSourceToSchemeDerivative() { this->SetGradientSource(SCHEME_DERIVATIVE); }
  void SetGradientSourceToCentralDifferences() { this->SetGradientSource(CENTRAL_DIFFERENCES); }
  void SetGradientSourceToAutomatic() { this->SetGradientSource(AUTOMATIC); }
  ///@}

  /** The gradient source a frame with the scheme `scheme` uses:
   * SCHEME_DERIVATIVE or CENTRAL_DIFFERENCES (AUTOMATIC resolved). */
  int GetEffectiveGradientSource(int scheme);

  ///@{
  /**
   * Tone shading (Gooch et al. 1998, the thesis's NPR mode) instead of VTK's Phong colour on
   * shaded samples: cool-to-warm tones by the angle between the gradient and the view, on top
   * of VTK's lighting (its opacity, gradient opacity included, is kept). Needs the volume
   * property's Shade on (refused with an error otherwise). Default off.
   */
  vtkSetMacro(ToneShading, bool);
  vtkGetMacro(ToneShading, bool);
  vtkBooleanMacro(ToneShading, bool);
  ///@}

  /**
   * The BCC bounds of the samples, the odd planes' +T/2 strip on +x and +y
   * included (the Cartesian bounds of plain image data).
   */
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { this->Superclass::GetBounds(bounds); }

  /**
   * Refuses more than one block with an error: the superclass's blocks
   * overlap by one sample and ignore the lattice's parity.
   */
  void SetPartitions(unsigned short x, unsigned short y, unsigned short z);

  ///@{
  /**
   * Empty-space skipping, default on (BCC and Cartesian input): bricks of the
   * storage whose samples cannot change the pixel under the current transfer
   * functions and blend mode (Core/bccOccupancyGrid.h; for the prefiltered
   * schemes, over their coefficients) are skipped: each ray is cut to its
   * samples from the first to the last one in an occupied brick, on the same
   * sample grid (Shaders/vtkBCCEmptySpaceSkipping.glsl), so the samples
   * taken, and the image, are those without skipping. Frames with
   * slice blending, 2D transfer functions, multi-component or cell scalars, a
   * mask, a scheme the occupancy grid does not know, too few empty bricks,
   * or iso-surfaces with cropping or a piece's owned region are not skipped
   * (the rules per blend mode: Rendering/README.md). Off:
   * every sample of every ray is taken.
   */
  vtkSetMacro(EmptySpaceSkipping, bool);
  vtkGetMacro(EmptySpaceSkipping, bool);
  vtkBooleanMacro(EmptySpaceSkipping, bool);
  ///@}

  /**
   * The bricks the last frame skipped over: `bricks` becomes an unsigned char
   * image, one point per brick at its centre (dataset coordinates, spacing the
   * brick's edge), 1 where the brick may be visible and 0 where it was empty.
   * False (bricks emptied) when the last frame did not skip.
   */
  bool GetOccupancy(vtkImageData* bricks);

  /** Releases the occupancy texture with the superclass's resources. */
  void ReleaseGraphicsResources(vtkWindow* window) override;

  /**
   * The sample distance the last frame used (world units). With
   * AutoAdjustSampleDistances on (VTK's default) a BCC volume is sampled at
   * its equivalent Cartesian spacing T/sqrt(2) through the volume's matrix,
   * not at the smallest spacing T/2 that VTK would pick, and without
   * interactive reduction; with it off, at SampleDistance as given.
   */
  vtkGetMacro(LastSampleDistance, double);

  ///@{
  /**
   * The whole extent of the split volume the input is a piece of. A piece (a
   * BCC input with ghost samples, vtkGhostType DUPLICATEPOINT, or a Cartesian
   * extent inside a larger whole extent) keeps its ghost planes in its box and
   * texture, so the reconstruction reads across its boundary as in the whole
   * volume, but composites only the samples of its owned region
   * (vtkBCCVolumeMapperHelper::GetOwnedBounds, half-open), and its rays sample
   * where the whole volume's rays would (Shaders/vtkBCCGlobalSampleGrid.glsl):
   * each sample of the serial ray is taken by exactly one piece. Default (an
   * empty extent): the WHOLE_EXTENT of the input's pipeline information, else
   * the input's extent. The ParaView representation sets it.
   */
  vtkSetVector6Macro(WholeExtent, int);
  vtkGetVector6Macro(WholeExtent, int);
  ///@}

  ///@{
  /**
   * The input; while the superclass draws a piece of a split volume, its
   * prepared copy without the ghost arrays (VTK's ray caster would read
   * them as blanking and skip the samples around every ghost sample and
   * every ghost tetrahedron taken for a voxel).
   */
  vtkDataSet* GetInput() override;
  vtkDataSet* GetInput(int port) override;
  ///@}

protected:
  vtkBCCGPURayCastMapper();
  ~vtkBCCGPURayCastMapper() override;

  void GPURender(vtkRenderer* ren, vtkVolume* vol) override;

  int Scheme;
  int GradientSource = AUTOMATIC;
  bool ToneShading = false;
  bool EmptySpaceSkipping = true;
  int QuinticEvaluation = QUINTIC_TEXEL_FETCHES;
  double LastSampleDistance = 0.0;
  vtkImageData* PieceWithoutGhosts = nullptr; // set while the superclass draws a piece
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };

  // The whole extent the rays align their samples to (see SetWholeExtent).
  void GetPieceWholeExtent(vtkImageData* input, int whole[6]);

  // Empty-space skipping of this frame: builds and classifies the occupancy
  // grid of `scalars` (storage dims, BCC parity, kernel of `scheme`, -1 for
  // Cartesian data; `owned`: a piece whose owned region leaves samples out),
  // sets the shader's uniforms (its switch off where this
  // frame does not skip) and activates the occupancy texture (a one-brick
  // one where it does not skip): true when the caller deactivates it after
  // the frame.
  bool PrepareEmptySpaceSkipping(vtkRenderer* ren, vtkVolume* vol, vtkDataArray* scalars,
    const int dims[3], bool bcc, int firstParity, int scheme, bool owned,
    const float indexScale[3], const float indexOffset[3]);

private:
  // The steps of GPURender (documented in the .cxx); BCCFrame carries a BCC frame's state.
  struct BCCFrame;
  void RenderCartesian(vtkRenderer* ren, vtkVolume* vol, vtkImageData* input);
  std::string PrepareCopy(vtkVolume* vol, BCCFrame& frame);
  std::string ScalarsRefusal(BCCFrame& frame);
  std::string TextureRefusal(vtkRenderer* ren, vtkVolume* vol, BCCFrame& frame);
  bool UploadCoefficients(BCCFrame& frame);
  void WidenBox(BCCFrame& frame);
  void SetOwnedRegion(BCCFrame& frame);
  void InstallReconstruction(vtkVolume* vol, const BCCFrame& frame);
  // The vtkBCCGLSLReconstruction::BoxSplineForm of QuinticEvaluation.
  int QuinticForm() const;
  void SetLatticeSampleDistance(vtkVolume* vol, const double equivalentSpacing[3]);

  vtkBCCGPURayCastMapper(const vtkBCCGPURayCastMapper&) = delete;
  void operator=(const vtkBCCGPURayCastMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
