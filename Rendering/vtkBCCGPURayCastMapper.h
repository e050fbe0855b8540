/**
 * @class   vtkBCCGPURayCastMapper
 * @brief   VTK's GPU ray caster sampling the BCC reconstruction
 *
 * A vtkOpenGLGPUVolumeRayCastMapper whose every volume fetch reconstructs the
 * BCC lattice instead of reading its storage as a Cartesian grid. The volume
 * texture holds the samples in VTK point order, which for a BCC volume is the
 * thesis's storage (eq. 1.9, z-interleaved sub-lattices); the mapper adds a
 * fragment-shader library before VTK's own code (the volume's
 * vtkShaderProperty, tag `//VTK::CustomUniforms::Dec`) that maps texture
 * coordinates to doubled lattice coordinates and redefines `texture3D`, so
 * VTK's composer samples the scheme chosen here everywhere: composite, MIP,
 * MinIP, additive, average and iso-surface blending, shading with the
 * renderer's lights, gradient opacity, 2D transfer functions, cropping,
 * clipping planes, jittering, depth compositing with opaque geometry and
 * picking all run through VTK's code unchanged.
 *
 * Inputs: a vtkBCCImageData or any vtkImageData carrying the `BCCLattice`
 * field-data description (what ParaView delivers), with point scalars.
 * Plain Cartesian image data renders exactly as with the superclass.
 *
 * Reconstruction (Scheme, the vtkBCCInterpolatorFactory numbering; each
 * GLSL scheme follows the CPU kernel of the same name and is tested against
 * it, Shaders/vtkBCCReconstruction*.glsl):
 * - BARYCENTRIC (default; linear box spline, 4 fetches): on Marschner-Lobb the
 *   image quality of the Cartesian trilinear GPU ray caster at 0.707x the
 *   samples (the suite's CPU default too);
 * - ALTERNATING_SHEARED_TRILINEAR: thesis 3.6 / 4.5, the index grid
 *   inverse-sheared and one hardware trilinear fetch (the fastest, about
 *   twice the RMS error of BARYCENTRIC);
 * - NEAREST (1 fetch), TRILINEAR_2 (linear DC-spline, 8), COSINE_BSPLINE (trilinear B-splines on both sub-lattices,
 *   4 hardware fetches), QUINTIC_BOX_SPLINE (the coefficients of
 *   vtkBCCQuinticBoxSplineInterpolator, prefilter INTERPOLATING, are uploaded
 *   in place of the samples; up to 64 fetches), TWO_LATTICE_CUBIC_BSPLINE
 *   (the coefficients of vtkBCCTwoLatticeBSplineInterpolator, one padded
 *   Cartesian grid per sub-lattice stacked in one float texture of its own
 *   extent, each tricubic by 8 hardware trilinear fetches: Sigg and Hadwiger,
 *   GPU Gems 2 ch. 20, 2005; 16 per sample, 64 with the exact gradient).
 * The prefiltered schemes' coefficients report the samples' range to VTK (its
 * transfer-function tables span the uploaded array's range). Other schemes have no GPU form and are refused with an error. The volume
 * property's InterpolationType is honoured: NEAREST renders the nearest
 * scheme whatever Scheme says; LINEAR renders Scheme, with hardware filtering
 * where the scheme uses it.
 *
 * Gradients (Shade, gradient opacity, 2D transfer functions): GradientSource
 * SCHEME_DERIVATIVE is the exact derivative of the scheme (the nearest scheme
 * is shaded with the barycentric gradient of the same samples);
 * CENTRAL_DIFFERENCES keeps VTK's on-the-fly central differences of the
 * reconstruction (six extra reconstructions per sample, one voxel of the
 * storage apart: (T, T, T/2)); AUTOMATIC (default) is SCHEME_DERIVATIVE for
 * the schemes whose derivative is continuous (QUINTIC_BOX_SPLINE,
 * TWO_LATTICE_CUBIC_BSPLINE, vtkBCCVolumeMapperHelper::HasContinuousGradient) and CENTRAL_DIFFERENCES
 * for the others. The trade-off (docs/shading.md, `python3 -m vtkbcc
 * shading`): the barycentric derivative is constant per tetrahedron and draws
 * the tetrahedra as a cross-hatch over the flat surfaces of CT scans; central
 * differences remove most of it (2-core llvmpipe, against a fine CPU
 * quintic reference: CT head cross-hatch 6.0% -> 4.6%, PSNR 27.6 -> 27.8 dB;
 * MNI152 brain 4.6% -> 3.3%, 30.2 -> 31.7 dB; RMS angle error on
 * Marschner-Lobb 42.7 -> 21.1 degrees) at 2.3-2.8x the frame time of a
 * shaded frame; the quintic box spline, the clean scheme with an exact
 * derivative, costs 4.3-9.2x. Unshaded frames without gradient opacity
 * compute no gradient and cost nothing extra.
 *
 * Geometry: the texture's box is widened to the BCC bounds (the odd planes'
 * +T/2 strip on +x and +y, which VTK's Cartesian box would cut off), the first
 * plane's parity survives VTK's extent rebasing, and GetBounds() returns the
 * BCC bounds. With AutoAdjustSampleDistances on (VTK's default), the sample
 * distance is the lattice's equivalent Cartesian spacing T/sqrt(2), not the
 * smallest spacing T/2 VTK would pick (1.41x the samples per ray); interactive
 * reduction of the sample distance is not applied. With it off, SampleDistance
 * is used as given.
 *
 * Pieces (distributed rendering, ParaView with MPI): an input with ghost
 * samples (point array vtkGhostType, DUPLICATEPOINT) is a piece of a split
 * volume. Its box and texture keep the ghost planes, so the reconstruction
 * samples across the piece boundary exactly as in the whole volume, but only
 * the samples inside the piece's owned region
 * (vtkBCCVolumeMapperHelper::GetOwnedBounds: cut at the first and last owned
 * plane where ghost planes lie beyond; half-open, so the regions of
 * neighbouring pieces tile the serial box) are composited, and every ray
 * samples the points of the serial ray's grid (the ray from the camera's
 * matrices and the pixel, its entry into the whole volume's box, steps of the
 * sample distance; Shaders/vtkBCCGlobalSampleGrid.glsl) instead of starting a
 * step after its entry into the rasterised box: which samples a ray has (those
 * inside the whole box; one at the middle of a crossing shorter than the
 * first sample's offset) and which piece owns each are decided from that grid
 * alone, so each sample of the serial ray is taken by exactly one piece (the
 * box VTK rasterises is 1e-4 of the whole diagonal larger than the samples'
 * box, so every pixel whose ray meets the volume has a fragment). A
 * Cartesian piece of a split volume (WholeExtent larger than its extent) gets
 * the same sample grid, its owned region the half-open box [first plane, last
 * plane); a whole Cartesian volume is drawn by the superclass unchanged. The ghost arrays are hidden
 * from the superclass, which would read them as blanking. The schemes other than
 * the quintic box spline
 * read at most two planes beyond a sample (three ghost levels are plenty);
 * the quintic box spline's prefilter is global and is refused on pieces.
 *
 * Refused with an error (instead of a wrong image): partitions (SetPartitions
 * with more than one block), masks, cell scalars, a vtkMultiVolume, a
 * non-identity direction matrix, a BCC volume with fewer than 2 samples along
 * an axis, the quintic box spline on multi-component data. Do not put a BCC
 * volume behind vtkSmartVolumeMapper: it may resample the input, which
 * destroys the lattice; use this mapper directly.
 *
 * Empty-space skipping (EmptySpaceSkipping, on by default; BCC and Cartesian
 * input): the storage is cut into bricks of 4^3 samples whose min/max cover
 * every site the scheme's kernel reaches from inside the brick
 * (Core/bccOccupancyGrid.h; the two-lattice cubic B-spline and schemes the
 * grid does not know are not skipped). Against the current transfer
 * functions and blend mode (reclassified in O(bricks) when they change) a
 * brick is empty where no sample inside can change the pixel, and VTK's own
 * ray loop leaps over it by whole steps (Shaders/vtkBCCEmptySpaceSkipping.glsl),
 * so the samples keep their positions on the ray's grid and the image, the
 * jitter and a piece's ownership of samples are those without skipping. Per
 * blend mode (the scalar opacity's range is that of its GPU table, grown by
 * two table entries): composite and additive: the scalar opacity is 0 on the
 * brick's [min, max] (gradient opacity multiplies it); maximum intensity: 0 on
 * everything up to the brick's max (a skipped sample could only be a maximum
 * that is transparent, and then every smaller maximum is transparent too);
 * minimum intensity: 0 on everything from the brick's min up; average: the
 * brick's [min, max] misses the AverageIPScalarRange (VTK counts transparent
 * samples inside it); iso-surface: no iso-value in [min, max], and a leap
 * starts one sample into the brick, so VTK's comparison with the previous
 * sample is unchanged. Not skipped: slice blending, 2D transfer functions,
 * multi-component scalars, cell scalars, masks, and frames where fewer than a
 * third of the bricks are empty (the per-sample test would cost more than it
 * saves). GetOccupancy() returns the last frame's bricks.
 *
 * The mapper adds its replacements to the volume's shader property (and
 * removes them again when the input is Cartesian and needs none); user
 * replacements of other tags keep working.
 */
#ifndef vtkBCCGPURayCastMapper_h
#define vtkBCCGPURayCastMapper_h

#include "vtkBCCRenderingModule.h" // For export macro
#include "vtkOpenGLGPUVolumeRayCastMapper.h"

#include <memory> // For std::unique_ptr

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
   * BARYCENTRIC. SetSchemeByName takes the factory's names
   * and returns false (with an error) for an unknown one.
   */
  vtkSetMacro(Scheme, int);
  vtkGetMacro(Scheme, int);
  bool SetSchemeByName(const char* name);
  const char* GetSchemeName();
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
  /** Where shading and gradient opacity take the gradient from (default
   * AUTOMATIC; see the class doc). */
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

  /** The BCC bounds of the samples (or the Cartesian bounds of plain image data). */
  double* GetBounds() override;
  void GetBounds(double bounds[6]) override { this->Superclass::GetBounds(bounds); }

  /**
   * Refuses more than one block with an error: the superclass's blocks
   * overlap by one sample and ignore the lattice's parity.
   */
  void SetPartitions(unsigned short x, unsigned short y, unsigned short z);

  ///@{
  /**
   * Empty-space skipping (class doc), default on. Off: every sample of every
   * ray is taken, as without this feature.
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

  /** The sample distance the last frame used (world units). */
  vtkGetMacro(LastSampleDistance, double);

  ///@{
  /**
   * The whole extent of the split volume the input is a piece of: its rays
   * sample where the whole volume's rays would (Shaders/
   * vtkBCCGlobalSampleGrid.glsl). Default (an empty extent): the WHOLE_EXTENT
   * of the input's pipeline information, else the input's extent. The
   * ParaView representation sets it.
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
  double LastSampleDistance = 0.0;
  vtkImageData* PieceWithoutGhosts = nullptr; // set while the superclass draws a piece
  int WholeExtent[6] = { 0, -1, 0, -1, 0, -1 };

  // The whole extent the rays align their samples to (see SetWholeExtent).
  void GetPieceWholeExtent(vtkImageData* input, int whole[6]);

  // Empty-space skipping of this frame: builds and classifies the occupancy
  // grid of `scalars` (storage dims, BCC parity, kernel of `scheme`, -1 for
  // Cartesian data), sets the shader's uniforms (its switch off where this
  // frame does not skip) and activates the occupancy texture (a one-brick
  // one where it does not skip): true when the caller deactivates it after
  // the frame.
  bool PrepareEmptySpaceSkipping(vtkRenderer* ren, vtkVolume* vol, vtkDataArray* scalars,
    const int dims[3], bool bcc, int firstParity, int scheme, const float indexScale[3],
    const float indexOffset[3]);

private:
  vtkBCCGPURayCastMapper(const vtkBCCGPURayCastMapper&) = delete;
  void operator=(const vtkBCCGPURayCastMapper&) = delete;

  class vtkInternals;
  std::unique_ptr<vtkInternals> Internals;
};

#endif
