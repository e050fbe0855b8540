/**
 * @class   vtkBCCProjectedTetrahedraGL
 * @brief   the OpenGL resources of vtkBCCProjectedTetrahedraMapper (private)
 *
 * Everything of the projected-tetrahedra mapper that talks to OpenGL, kept
 * out of the mapper's public header: the shader program variant (optical
 * model x shading scheme, Shaders/vtkBCCProjectedTetrahedra{VS,FS}.glsl) and
 * its vertex layout, the textures of the transfer function, the
 * pre-integration table and the shading tables (uploaded when marked
 * stale), the uniforms of a frame, the floating-point framebuffer the fans
 * are blended into (BlendPass) and the upload and drawing of a chunk of fans
 * (Draw()). Not a vtkObject, not installed, not wrapped; errors are reported
 * as the mapper given to each call.
 *
 * @sa vtkBCCProjectedTetrahedraMapper bccFanEmitter.h
 */
#ifndef vtkBCCProjectedTetrahedraGL_h
#define vtkBCCProjectedTetrahedraGL_h

#include "vtkBCCGraphicsReleaseHook.h" // For the release hook
#include "vtkNew.h"
#include "vtkOpenGLState.h" // For the scoped state of BlendPass
#include "vtkSmartPointer.h"

#include <vector>

class vtkMatrix3x3;
class vtkMatrix4x4;
class vtkObject;
class vtkOpenGLBufferObject;
class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkOpenGLVertexArrayObject;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace bcc
{
class FanStream;
class PreIntegrationTable;
struct TransferFunctionSamples;
}

class vtkBCCProjectedTetrahedraGL
{
public:
  vtkBCCProjectedTetrahedraGL();
  ~vtkBCCProjectedTetrahedraGL();
  vtkBCCProjectedTetrahedraGL(const vtkBCCProjectedTetrahedraGL&) = delete;
  void operator=(const vtkBCCProjectedTetrahedraGL&) = delete;

  /** Lights the shaders sum over (at most MaxLights), eye space. */
  static constexpr int MaxLights = 8;
  struct Lights
  {
    int Count = 0;
    int Positional[MaxLights] = {};
    float Vector[MaxLights][3] = {}; ///< towards a directional light, or a point light's position
    float Diffuse[MaxLights][3] = {}; ///< colour times intensity
    float Specular[MaxLights][3] = {};
  };
  /** The renderer's lights (vtkBCCVolumeMapperHelper::CollectLights, the
   * first MaxLights) in eye space. */
  static Lights CollectLights(vtkRenderer* renderer, vtkMatrix4x4* worldToEye);

  /** Releases the resources of another context when `window` is new. */
  void UseContext(vtkOpenGLRenderWindow* window);

  /** Frees every GL object (made in `window`; nullptr when it is gone). */
  void ReleaseGraphicsResources(vtkWindow* window);

  /**
   * The shading variants of the program (BCC_SHADING in the shaders): none,
   * or one per vtkBCCProjectedTetrahedraMapper::ShadingModels.
   */
  enum ShadingModes
  {
    SHADING_OFF = 0,
    SHADING_PRE_INTEGRATION_GOURAUD = 1,
    SHADING_PRE_INTEGRATION_PHONG = 2,
    SHADING_PRE_INTEGRATED_GOURAUD = 3
  };
  /** The variant for the property's Shade and the mapper's ShadingModel. */
  static int GetShadingMode(bool shade, int shadingModel);

  /**
   * Compiles (through the window's shader cache) and binds the program
   * variant of `opticalModel` (vtkBCCProjectedTetrahedraMapper::OpticalModels)
   * and `shadingMode` (ShadingModes) and its vertex layout. False (after an
   * error) on failure.
   */
  bool ReadyProgram(vtkObject* caller, int opticalModel, int shadingMode);

  ///@{
  /** Marks a texture stale: it is uploaded again by the next UploadTextures(). */
  void InvalidateTransferFunction() { this->TransferFunctionStale = true; }
  void InvalidatePreIntegration() { this->PreIntegrationStale = true; }
  void InvalidateShadingTables() { this->ShadingTablesStale = true; }
  ///@}

  /**
   * Uploads the stale textures the program variant reads: the transfer
   * function (colour, extinction capped so that extinction x `maxLength`
   * stays finite in half floats), the pre-integration table when
   * `preIntegration` is given, the diffuse and specular tables when
   * `diffuse` and `specular` are. False (after an error) on failure.
   */
  bool UploadTextures(vtkObject* caller, const bcc::TransferFunctionSamples& samples,
    double maxLength, const bcc::PreIntegrationTable* preIntegration,
    const bcc::PreIntegrationTable* diffuse, const bcc::PreIntegrationTable* specular);

  /** The uniforms of a frame. */
  struct Uniforms
  {
    vtkMatrix4x4* Projection = nullptr; ///< eye -> clip, as vtkOpenGLCamera gives it (transposed)
    bool Perspective = false;
    double MaxLength = 1.0;
    // Shading only:
    vtkMatrix3x3* NormalMatrix = nullptr; ///< data normals -> eye normals, transposed for GL
    const Lights* EyeLights = nullptr;
    double Ambient = 0.0, Diffuse = 0.0, Specular = 0.0, SpecularPower = 1.0;
  };
  /** Sets the uniforms and activates the textures of the program variant. */
  void SetUniforms(const Uniforms& uniforms);

  /** Deactivates the textures SetUniforms() activated. */
  void DeactivateTextures();

  /** Uploads and draws the fans of `stream`, then empties it. */
  void Draw(bcc::FanStream& stream);

  /**
   * The blending of a frame, for its lifetime: the renderer's tile is copied
   * into the floating-point framebuffer (with the scene's depth, so that
   * opaque geometry hides the volume; the window itself when no such
   * framebuffer can be made), blending is (ONE, ONE_MINUS_SRC_ALPHA) without
   * depth writes or culling; at the end the framebuffer is copied back and
   * the GL state restored.
   */
  class BlendPass
  {
  public:
    BlendPass(vtkBCCProjectedTetrahedraGL& gl, vtkObject* caller, vtkRenderer* renderer,
      vtkOpenGLRenderWindow* window);
    ~BlendPass();
    BlendPass(const BlendPass&) = delete;
    void operator=(const BlendPass&) = delete;

  private:
    vtkOpenGLState* State;
    vtkOpenGLState::ScopedglBlendFuncSeparate BlendFunction;
    vtkOpenGLState::ScopedglDepthMask DepthMask;
    vtkOpenGLState::ScopedglViewport Viewport;
    vtkOpenGLState::ScopedglEnableDisable Blend;
    vtkOpenGLState::ScopedglEnableDisable DepthTest;
    vtkOpenGLState::ScopedglEnableDisable CullFace;
    vtkOpenGLFramebufferObject* Framebuffer = nullptr; ///< null: blending in the window
    int Size[2] = { 0, 0 };
    int Origin[2] = { 0, 0 };
  };

private:
  vtkSmartPointer<vtkOpenGLBufferObject> VBO;
  vtkSmartPointer<vtkOpenGLBufferObject> IBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* Program = nullptr;
  int OpticalModel = 0; // of the program
  int ShadingMode = 0;
  vtkSmartPointer<vtkTextureObject> TransferTexture, PreIntegrationTexture, DiffuseTexture,
    SpecularTexture;
  bool TransferFunctionStale = true, PreIntegrationStale = true, ShadingTablesStale = true;
  std::vector<vtkTextureObject*> Active; // activated by SetUniforms
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  int FramebufferSize[2] = { 0, 0 };
  bool FramebufferFailed = false;
  vtkOpenGLRenderWindow* Context = nullptr; // reset when the window releases (ReleaseHook)
  vtkNew<vtkBCCGraphicsReleaseHook> ReleaseHook;
};

#endif
