/**
 * @class   vtkBCCTextureSlicingGL
 * @brief   the OpenGL resources of vtkBCCTextureSlicingMapper (private)
 *
 * Everything of the texture-slicing mapper that talks to OpenGL, kept out of
 * the mapper's public header: the volume textures (the 3D texture of the
 * storage, its copies re-laid along x or y for ShearAlongView, the 2D texture
 * arrays of the axis-aligned stacks) with their layouts (as vtkVolumeTexture
 * keeps the layout of VTK's GPU ray caster), the transfer-function and
 * pre-integration textures, the program variant of a frame
 * (Shaders/vtkBCCTextureSlicing{VS,FS}.glsl and the shared GLSL library) and
 * its uniforms, the floating-point framebuffer the slices are blended into,
 * the resolve pass of MIP / MinIP / additive blending (
 * Shaders/vtkBCCTextureSlicingResolveFS.glsl) and the copy back to the
 * window. The mapper keeps the lattice, the CPU copies of the data, the
 * tables and the slice polygons (data coordinates), and hands them over in a
 * Samples and a Frame. Not a vtkObject, not installed, not wrapped; errors
 * are reported as the mapper given to each call.
 *
 * @sa vtkBCCTextureSlicingMapper vtkBCCGLSLReconstruction
 */
#ifndef vtkBCCTextureSlicingGL_h
#define vtkBCCTextureSlicingGL_h

#include "vtkBCCGraphicsReleaseHook.h" // For the release hook
#include "vtkBCCTextureLimits.h"       // For the texture checks
#include "vtkMatrix4x4.h"              // For the frame's matrices
#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>
#include <vector>

class vtkObject;
class vtkOpenGLBufferObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkVolumeProperty;
class vtkWindow;

namespace bcc
{
class PreIntegrationTable;
}

class vtkBCCTextureSlicingGL
{
public:
  vtkBCCTextureSlicingGL();
  ~vtkBCCTextureSlicingGL();
  vtkBCCTextureSlicingGL(const vtkBCCTextureSlicingGL&) = delete;
  void operator=(const vtkBCCTextureSlicingGL&) = delete;

  /** Bins of the transfer-function texture (vtkBCCTransferFunctionTable's bins). */
  static constexpr int TransferFunctionBins = 1024;
  /** Pre-integration table: scalars x scalars x slab lengths. */
  static constexpr int PreIntegrationScalars = 256;
  static constexpr int PreIntegrationLengths = 8;
  static constexpr int MaxLights = 8;

  /** What a volume texture holds. */
  enum class Content
  {
    None,
    Scalar,         ///< 1 component: the scalar
    Coefficients,   ///< 1: the quintic box spline's (vtkBCCGLSLReconstruction paired layout)
    TwoLatticeCoefficients, ///< 1: the two-lattice cubic B-spline's (vtkBCCGLSLReconstruction layout)
    ScalarGradient, ///< 4: scalar, gradient (data units)
    Classified      ///< 4: associated colour and opacity per unit distance
  };
  static int ComponentsOf(Content c);

  /**
   * The samples as the mapper analysed them (VTK point order) and the
   * lattice they lie on (thesis eq. 1.9); the CPU arrays the textures are
   * made from, with the time each last changed.
   */
  struct Samples
  {
    bool BCC = false;
    int Dims[3] = { 0, 0, 0 };
    int FirstParity = 0;             ///< parity of the first plane (absolute k)
    double First[3] = { 0, 0, 0 };   ///< position of sample (0, 0, 0)
    double Spacing[3] = { 1, 1, 1 };
    double Range[2] = { 0, 1 };      ///< finite scalar range (normalisation)
    bool ByteScalars = false;        ///< uint8 samples: the scalar texture is GL_R8
    std::vector<float> Values;       ///< one per sample
    std::vector<float> Gradients;    ///< three per sample (when built)
    std::vector<float> Classified;   ///< associated RGBA per sample (when built)
    std::vector<float> Coefficients; ///< quintic box spline at the samples' sites (when built)
    std::vector<float> BoxSplinePairs; ///< the same in its texture (the paired layout)
    int BoxSplinePairsDims[3] = { 0, 0, 0 }; ///< that texture's dimensions
    float BoxSplineMap[2] = { 0.0f, 1.0f }; ///< its fixed-point map (offset, step)
    std::vector<float> TwoLattice;   ///< two-lattice cubic B-spline (when built)
    int TwoLatticeDims[3] = { 0, 0, 0 }; ///< its texture: two stacked sub-lattice grids
    vtkMTimeType DataTime = 0, GradientTime = 0, ClassifiedTime = 0;

    /** True when `content` is uploaded as normalised bytes (uint8 scalars). */
    bool IsByte(Content content) const { return content == Content::Scalar && this->ByteScalars; }
  };

  /** The layout of one 2D stack (a GL 2D texture array of one axis family's planes). */
  struct StackLayout
  {
    int Layers = 0, Width = 0, Height = 0;
    int PlaneAxes[2] = { 0, 1 }; ///< data axes of the texture's s and t
    double PlaneOrigin = 0.0, PlaneSpacing = 1.0; ///< layer 0 and the layer spacing
    int ParityBase = 0;          ///< layer l has parity (l + base) & 1
    float Scale[2] = { 1, 1 };   ///< data -> texel index in the plane
    float Offset[2][2] = { { 0, 0 }, { 0, 0 } }; ///< per layer parity
  };

  /** What one frame draws: the choices and the view, in data coordinates. */
  struct Frame
  {
    bool ThreeD = true;       ///< MODE_3D (view-aligned slices) or MODE_2D (stacks)
    bool BCC = false, Nearest = false, Shade = false, GradientTexture = false;
    bool Perspective = false;
    bool NearestLayer = true; ///< 2D: slices on the planes (no multi-texture blending)
    int Classification = 0;   ///< vtkBCCTextureSlicingMapper::Classifications
    int Scheme = 0, GLSLScheme = 0;
    int Blend = 0;   ///< BCC_BLEND: 0 composite, 1 max, 2 min, 3 additive, 4 iso-surface
    int Shading = 0; ///< BCC_SHADING: 0 none, 1 Phong, 2 tone
    double IsoValue = 0.0;
    Content Texture = Content::Scalar;
    vtkNew<vtkMatrix4x4> DataToClipGL, WorldToData;
    double Eye[4] = { 0, 0, 0, 1 };  ///< camera position
    double Ray[3] = { 0, 0, -1 };    ///< orthographic ray direction
    double Normal[3] = { 0, 0, -1 }; ///< view-aligned slice normal, away from the viewer
    double SliceNormal[3] = { 0, 0, -1 };
    int StackAxis = 2;
    int VolumeAxis = 2; ///< 3D: the volume texture drawn (2: the storage)
    double Spacing = 1.0, UnitDistance = 1.0, MaxLength = 1.0;
    /** Orthographic views: the length of every fragment's slab along its ray (the same for all). */
    double SlabLength = 1.0;
    /**
     * Post-classified composite blending in an orthographic view: every slab
     * has length SlabLength, so the fragments read an opacity table corrected
     * for it (UploadTables) instead of correcting per fragment.
     */
    bool SlabTable() const { return !this->Perspective && this->Classification == 0 && this->Blend == 0; }
    /** The box fragments are kept in (the polygons reach a little beyond it). */
    double BoundsLo[3] = { 0, 0, 0 }, BoundsHi[3] = { 1, 1, 1 };
    /**
     * Composite and iso-surface blending: SliceStarts[s] is the first vertex
     * of slice s (the vertices come back to front). When given (and the
     * scene's depth is in the framebuffer), the slices are composited front
     * to back (under) into the accumulation buffer, and every
     * TerminationInterval slabs a pixel whose opacity has reached
     * TerminationOpacity takes no more fragments (early ray termination by
     * the depth test). Empty: back to front (over) into the composite.
     */
    std::vector<std::size_t> SliceStarts;
    /**
     * The termination tests read the accumulation buffer as the framebuffer
     * (EXT_shader_framebuffer_fetch, where HasFramebufferFetch()): it stays
     * the draw buffer from the first slice to the last. False: they sample it
     * as a texture with the composite as the draw buffer, a switch each way.
     */
    bool FetchTermination = false;
    /**
     * 3D slice groups (vtkBCCTextureSlicingMapper::SlicesPerFragment): each polygon stands for
     * Slabs neighbouring slices, its fragments compositing its own slab and the Slabs - 1
     * behind it; the vertices before GroupsBegin are the farthest group, of FirstGroupSlabs.
     */
    int Slabs = 1;
    std::size_t GroupsBegin = 0;
    int FirstGroupSlabs = 1;
    /** Slabs per fragment of the vertices from `first` on. */
    int SlabsAt(std::size_t first) const
    {
      return first < this->GroupsBegin ? this->FirstGroupSlabs : this->Slabs;
    }
  };

  /** Opacity from which a pixel takes no more slices (FrontToBack): what is behind adds at most
   * half a level of an 8-bit channel. */
  static constexpr double TerminationOpacity = 1.0 - 0.5 / 255.0;
  /** Slabs drawn between two tests of the pixels' opacity (a slice group draws all of its own). */
  static constexpr int TerminationInterval = 16;

  /** Releases the resources of another context when `window` is new. */
  void UseContext(vtkOpenGLRenderWindow* window);

  /** Whether the current context offers EXT_shader_framebuffer_fetch (after UseContext()). */
  bool HasFramebufferFetch() const { return this->FramebufferFetch; }

  /** Whether the last Draw() ended rays early with tests that read the framebuffer. */
  bool GetLastFetchTermination() const { return this->LastFetchTermination; }

  /** Frees every GL object (made in `window`; nullptr when it is gone). */
  void ReleaseGraphicsResources(vtkWindow* window);

  /** Frees the stacks and the re-laid volumes (made from older data). */
  void DropDerivedTextures();

  ///@{
  /**
   * Makes the volume texture of `axis` (2: the storage; 0, 1: re-laid so
   * that its z-interleaved storage runs along x, y) or the stack of `axis`
   * hold `content` of `samples` (uploaded when older), with linear or nearest
   * filtering. "" on success, else why the texture cannot be made
   * (vtkBCCTextureLimits: checked before the texels are assembled).
   */
  std::string UploadVolume(int axis, const Samples& samples, Content content, bool linear);
  std::string UploadStack(int axis, const Samples& samples, Content content, bool linear);
  ///@}

  /** True when the volume texture (`volume`) or the stack of `axis` holds `content` of
   * `samples` already (UploadVolume / UploadStack would upload nothing). */
  bool Holds(bool volume, int axis, const Samples& samples, Content content) const;

  /** The layout of the stack of `axis` (valid after UploadStack()). */
  const StackLayout& GetStackLayout(int axis) const;

  /**
   * Uploads the transfer function (TransferFunctionBins RGBA, opacity per
   * unit distance) when newer than the texture, with its opacity corrected
   * for slabs of frame.SlabLength when frame.SlabTable(), and the
   * pre-integration table when given; "" on success, else why a table cannot
   * be made.
   */
  std::string UploadTables(const Frame& frame, const std::vector<float>& transferFunction,
    vtkMTimeType time, const bcc::PreIntegrationTable* preIntegration,
    vtkMTimeType preIntegrationTime);

  /**
   * Draws `vertices` (triangles, data coordinates, back to front) with the
   * program variant of `frame` into the renderer's tile, blended over the
   * scene (and resolves MIP / MinIP / additive). Errors go to `caller`.
   */
  void Draw(vtkObject* caller, vtkRenderer* renderer, vtkVolumeProperty* property,
    const Samples& samples, const Frame& frame, const std::vector<float>& vertices);

  ///@{
  /** Resident textures: is the stack of `axis` built, its bytes, bytes of all volume textures. */
  bool GetStackResident(int axis) const;
  double GetStackMemory(int axis) const;
  double GetResidentTextureMemory() const;
  ///@}

private:
  /**
   * A 3D texture of the samples: the storage itself (Axes (0, 1, 2)), or a
   * BCC lattice re-laid so that its z-interleaved storage runs along data
   * axis Axes[2] (thesis 4.5: shear planes perpendicular to the principal
   * view axis). Texture axis t reads data axis Axes[t]; Origin and Spacing
   * are the re-laid lattice's (eq. 1.9 with first parity 0).
   */
  struct Volume3D
  {
    vtkSmartPointer<vtkTextureObject> Texture;
    Content Held = Content::None;
    vtkMTimeType Time = 0;
    int Dims[3] = { 0, 0, 0 };
    int Axes[3] = { 0, 1, 2 };
    double Origin[3] = { 0, 0, 0 };
    double Spacing[3] = { 1, 1, 1 };
    int FirstParity = 0;
    double Bytes = 0.0;
  };

  /** One 2D stack: a GL 2D texture array of the planes of one axis family. */
  struct Stack
  {
    unsigned int Texture = 0;
    Content Held = Content::None;
    vtkMTimeType Time = 0; // of the CPU data it was built from
    double Bytes = 0.0;
    StackLayout Layout;
  };

  /** The re-laid storage of `axis` (0, 1) in v: its geometry and texels. */
  static void Relay(int axis, const Samples& samples, Content content, const std::vector<float>& data,
    Volume3D& v, std::vector<float>& relaid);
  /** The dims of the volume texture Relay makes for `axis` (0 or 1). */
  static void RelaidDims(int axis, const Samples& samples, int dims[3]);
  /** The limits check's description of a texture of `content` (vtkBCCTextureLimits; no dims). */
  static vtkBCCTextureLimits::Texture TextureOf(
    const Samples& samples, Content content, int components);
  /** The texels of the stack layers of `axis`. */
  static std::vector<float> StackTexels(int axis, const Samples& samples, const StackLayout& layout,
    int components, const std::vector<float>& data);
  /** Fills the GL texture array of s (described by `limits`); "" or the refusal of a GL error. */
  static std::string CreateStackTexture(Stack& s, const std::vector<float>& texels,
    int components, bool bytes, bool linear, const vtkBCCTextureLimits::Texture& limits);

  /** The program variant of the frame, with `vertices` bound; null after an error. */
  vtkShaderProgram* ReadyProgram(vtkObject* caller, const Frame& frame,
    const std::vector<float>& vertices);
  /** Uniforms, and the textures activated (until DeactivateTextures()). */
  void SetUniforms(vtkShaderProgram* program, vtkRenderer* renderer, vtkVolumeProperty* property,
    const Samples& samples, const Frame& frame);
  void SetLightUniforms(vtkShaderProgram* program, vtkRenderer* renderer,
    vtkVolumeProperty* property, const Frame& frame);
  void DeactivateTextures();
  /** The float framebuffer of the renderer's tile (made or resized); false without one. */
  bool ReadyFramebuffer(int width, int height);
  /** Blends the slices over the scene (and resolves MIP / MinIP / additive). */
  void Composite(vtkObject* caller, vtkRenderer* renderer, vtkShaderProgram* program,
    const Frame& frame, std::size_t vertexCount);
  /** Classifies the accumulation buffer over the composite (MIP / MinIP / additive), lays the
   * front-to-back composite over it (blend 0) or marks its opaque pixels in the depth
   * buffer (early ray termination: blend 5 samples the accumulation buffer, drawn with the
   * composite as the draw buffer; blend 6 reads it as the draw buffer itself, FetchTermination). */
  void Resolve(vtkObject* caller, int blend);

  Volume3D Volumes[3]; // [2]: the storage; [0], [1]: re-laid along x, y (ShearAlongView)
  Stack Stacks[3];
  vtkSmartPointer<vtkTextureObject> TFTexture; // 1D: a linear fetch reads 2 texels (4 in 2D)
  vtkMTimeType TFUploaded = 0;
  vtkSmartPointer<vtkTextureObject> SlabTFTexture; // the opacity corrected for SlabLength
  vtkMTimeType SlabTFUploaded = 0;
  double SlabTFFactor = 0.0; // SlabLength / UnitDistance it was corrected for
  vtkSmartPointer<vtkTextureObject> PreIntegrationTexture;
  vtkMTimeType PreIntegrationUploaded = 0;
  vtkSmartPointer<vtkOpenGLBufferObject> VBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
  vtkSmartPointer<vtkOpenGLBufferObject> QuadVBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> QuadVAO;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  int FramebufferSize[2] = { 0, 0 };
  bool FramebufferFailed = false;
  std::vector<vtkTextureObject*> Active; // activated by SetUniforms
  int StackUnit = -1;                    // texture unit of the stack (2D mode)
  vtkOpenGLRenderWindow* Context = nullptr; // reset when the window releases (ReleaseHook)
  bool FramebufferFetch = false;            // the Context offers EXT_shader_framebuffer_fetch
  bool LastFetchTermination = false;
  vtkNew<vtkBCCGraphicsReleaseHook> ReleaseHook;
};

#endif
