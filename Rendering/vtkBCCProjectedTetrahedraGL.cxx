#include "vtkBCCProjectedTetrahedraGL.h"

#include "bccFanEmitter.h"
#include "bccPreIntegration.h"
#include "vtkBCCProjectedTetrahedraMapper.h"
#include "vtkBCCVolumeMapperHelper.h"

#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObject.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkBCCTextureLimits.h"
#include "vtk_glew.h"

#include "vtkBCCProjectedTetrahedraFS.h"
#include "vtkBCCProjectedTetrahedraLights.h"
#include "vtkBCCProjectedTetrahedraVS.h"

#include <algorithm>
#include <array>
#include <string>

namespace
{
// Largest extinction times the longest chord handed to the GPU: opacity
// 1 - exp(-1e4) is 1 in any precision, and the value stays finite in half
// floats, so interpolating it never meets inf * 0.
constexpr double MaxOpticalDepth = 1e4;

/** A clamped, linearly filtered RGBA32F texture in `window`. */
vtkSmartPointer<vtkTextureObject> NewTexture(vtkOpenGLRenderWindow* window, bool threeD)
{
  auto texture = vtkSmartPointer<vtkTextureObject>::New();
  texture->SetContext(window);
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  if (threeD)
  {
    texture->SetWrapR(vtkTextureObject::ClampToEdge);
  }
  texture->SetMinificationFilter(vtkTextureObject::Linear);
  texture->SetMagnificationFilter(vtkTextureObject::Linear);
  texture->SetInternalFormat(GL_RGBA32F);
  texture->SetFormat(GL_RGBA);
  return texture;
}

/** Uploads a pre-integration table into a 3D texture (made on first use); "" or the
 * refusal (vtkBCCTextureLimits). */
std::string Upload3D(vtkOpenGLRenderWindow* window, vtkSmartPointer<vtkTextureObject>& texture,
  const bcc::PreIntegrationTable& table, const char* name)
{
  if (!texture)
  {
    texture = NewTexture(window, true);
  }
  vtkBCCTextureLimits::Texture limits;
  limits.Name = name;
  limits.Dims[0] = limits.Dims[1] = table.GetScalarResolution();
  limits.Dims[2] = table.GetLengthResolution();
  limits.Components = 4;
  limits.ScalarType = VTK_FLOAT;
  limits.Remedy = "This OpenGL driver cannot hold the mapper's tables; use the GPU ray caster "
                  "or texture slicing.";
  return vtkBCCTextureLimits::Create3D(
    texture, limits, const_cast<float*>(table.GetData().data()));
}

/** The (scalar, scalar, length) size of a table's texture, as the shaders read it. */
std::array<float, 3> TableSize(vtkTextureObject* texture)
{
  return { static_cast<float>(texture->GetWidth()), static_cast<float>(texture->GetHeight()),
    static_cast<float>(texture->GetDepth()) };
}
}

//------------------------------------------------------------------------------
vtkBCCProjectedTetrahedraGL::vtkBCCProjectedTetrahedraGL()
{
  // The window frees everything (in its context) when it releases its
  // resources, also while another mapper is on the volume.
  this->ReleaseHook->OnRelease = [this](vtkWindow* window) { this->ReleaseGraphicsResources(window); };
}

//------------------------------------------------------------------------------
vtkBCCProjectedTetrahedraGL::~vtkBCCProjectedTetrahedraGL()
{
  this->ReleaseHook->OnRelease = nullptr;
  this->ReleaseGraphicsResources(nullptr);
}

//------------------------------------------------------------------------------
vtkBCCProjectedTetrahedraGL::Lights vtkBCCProjectedTetrahedraGL::CollectLights(
  vtkRenderer* renderer, vtkMatrix4x4* worldToEye)
{
  Lights out;
  for (const auto& light : vtkBCCVolumeMapperHelper::CollectLights(renderer, worldToEye))
  {
    if (out.Count == MaxLights)
    {
      break;
    }
    out.Positional[out.Count] = light.Positional ? 1 : 0;
    for (int c = 0; c < 3; ++c)
    {
      out.Vector[out.Count][c] = static_cast<float>(light.Vector[c]);
      out.Diffuse[out.Count][c] = static_cast<float>(light.Diffuse[c]);
      out.Specular[out.Count][c] = static_cast<float>(light.Specular[c]);
    }
    ++out.Count;
  }
  return out;
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraGL::UseContext(vtkOpenGLRenderWindow* window)
{
  if (this->Context != window)
  {
    this->ReleaseGraphicsResources(this->Context);
    this->ReleaseHook->Watch(window);
    this->Context = window;
  }
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraGL::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->VBO)
  {
    this->VBO->ReleaseGraphicsResources();
  }
  if (this->IBO)
  {
    this->IBO->ReleaseGraphicsResources();
  }
  if (this->VAO)
  {
    this->VAO->ReleaseGraphicsResources();
  }
  for (auto* t : { this->TransferTexture.Get(), this->PreIntegrationTexture.Get(),
         this->DiffuseTexture.Get(), this->SpecularTexture.Get() })
  {
    if (t)
    {
      t->ReleaseGraphicsResources(window);
    }
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
  }
  this->VBO = nullptr;
  this->IBO = nullptr;
  this->VAO = nullptr;
  this->TransferTexture = this->PreIntegrationTexture = nullptr;
  this->DiffuseTexture = this->SpecularTexture = nullptr;
  this->Active.clear();
  this->Framebuffer = nullptr;
  this->FramebufferSize[0] = this->FramebufferSize[1] = 0;
  this->Program = nullptr;
  this->Context = nullptr;
}

//------------------------------------------------------------------------------
int vtkBCCProjectedTetrahedraGL::GetShadingMode(bool shade, int shadingModel)
{
  if (!shade)
  {
    return SHADING_OFF;
  }
  switch (shadingModel)
  {
    case vtkBCCProjectedTetrahedraMapper::PRE_INTEGRATION_GOURAUD:
      return SHADING_PRE_INTEGRATION_GOURAUD;
    case vtkBCCProjectedTetrahedraMapper::PRE_INTEGRATED_GOURAUD:
      return SHADING_PRE_INTEGRATED_GOURAUD;
    default:
      return SHADING_PRE_INTEGRATION_PHONG;
  }
}

//------------------------------------------------------------------------------
bool vtkBCCProjectedTetrahedraGL::ReadyProgram(vtkObject* caller, int opticalModel, int shadingMode)
{
  vtkOpenGLRenderWindow* window = this->Context;
  std::string vs = vtkBCCProjectedTetrahedraVS;
  std::string fs = vtkBCCProjectedTetrahedraFS;
  const std::string defines = "#define BCC_OPTICAL_MODEL " + std::to_string(opticalModel) +
    "\n#define BCC_SHADING " + std::to_string(shadingMode) + "\n";
  for (std::string* stage : { &vs, &fs })
  {
    vtkShaderProgram::Substitute(*stage, "//VTK::BCCDefines::Dec", defines);
    vtkShaderProgram::Substitute(*stage, "//VTK::BCCLights::Dec", vtkBCCProjectedTetrahedraLights);
  }
  vtkShaderProgram* program =
    window->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
  if (!program)
  {
    vtkErrorWithObjectMacro(
      caller, "Cannot compile the projected-tetrahedra shaders (OpenGL 3.2 needed).");
    return false;
  }
  if (!this->VBO)
  {
    this->VBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->VBO->GenerateBuffer(vtkOpenGLBufferObject::ArrayBuffer);
    this->IBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->IBO->GenerateBuffer(vtkOpenGLBufferObject::ElementArrayBuffer);
  }
  if (!this->VAO)
  {
    this->VAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  }
  // Attributes follow the program (its variant decides the vertex layout).
  this->Program = program;
  this->OpticalModel = opticalModel;
  this->ShadingMode = shadingMode;
  this->VAO->ShaderProgramChanged();
  this->VAO->Bind();
  const std::size_t stride =
    sizeof(float) *
    static_cast<std::size_t>(bcc::FanStream::VertexFloats(shadingMode != SHADING_OFF));
  auto add = [&](const char* name, int offset) {
    return this->VAO->AddAttributeArray(
      program, this->VBO, name, offset * sizeof(float), stride, VTK_FLOAT, 3, false);
  };
  bool attributes = add("vertexEye", 0) && add("ramp", 3);
  if (shadingMode != SHADING_OFF)
  {
    attributes = attributes && add("normalFront", 6) && add("normalBack", 9);
  }
  this->VAO->Release();
  if (!attributes)
  {
    vtkErrorWithObjectMacro(caller, "Cannot bind the projected-tetrahedra vertex attributes.");
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCProjectedTetrahedraGL::UploadTextures(vtkObject* caller,
  const bcc::TransferFunctionSamples& samples, double maxLength,
  const bcc::PreIntegrationTable* preIntegration, const bcc::PreIntegrationTable* diffuse,
  const bcc::PreIntegrationTable* specular)
{
  vtkOpenGLRenderWindow* window = this->Context;
  if (!this->TransferTexture || this->TransferFunctionStale)
  {
    const int bins = samples.Bins;
    std::vector<float> rgba(4 * static_cast<std::size_t>(bins));
    for (int b = 0; b < bins; ++b)
    {
      for (int c = 0; c < 3; ++c)
      {
        rgba[4 * b + c] = samples.Colour[3 * b + c];
      }
      rgba[4 * b + 3] =
        static_cast<float>(std::min<double>(MaxOpticalDepth / maxLength, samples.Extinction[b]));
    }
    if (!this->TransferTexture)
    {
      this->TransferTexture = NewTexture(window, false);
    }
    this->TransferTexture->Create2DFromRaw(bins, 1, 4, VTK_FLOAT, rgba.data());
    this->TransferFunctionStale = false;
  }
  if (preIntegration && (!this->PreIntegrationTexture || this->PreIntegrationStale))
  {
    const std::string refusal = Upload3D(window, this->PreIntegrationTexture, *preIntegration,
      "The projected-tetrahedra mapper's pre-integration table");
    if (!refusal.empty())
    {
      vtkErrorWithObjectMacro(caller, << refusal);
      return false;
    }
    this->PreIntegrationStale = false;
  }
  if (diffuse && specular && (!this->DiffuseTexture || this->ShadingTablesStale))
  {
    std::string refusal = Upload3D(window, this->DiffuseTexture, *diffuse,
      "The projected-tetrahedra mapper's diffuse shading table");
    if (refusal.empty())
    {
      refusal = Upload3D(window, this->SpecularTexture, *specular,
        "The projected-tetrahedra mapper's specular shading table");
    }
    if (!refusal.empty())
    {
      vtkErrorWithObjectMacro(caller, << refusal);
      return false;
    }
    this->ShadingTablesStale = false;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraGL::SetUniforms(const Uniforms& u)
{
  vtkShaderProgram* program = this->Program;
  this->Active.clear();
  auto activate = [&](vtkTextureObject* texture, const char* name) {
    texture->Activate();
    program->SetUniformi(name, texture->GetTextureUnit());
    this->Active.push_back(texture);
  };
  program->SetUniformMatrix("projection", u.Projection);
  program->SetUniformi("perspective", u.Perspective ? 1 : 0);
  activate(this->TransferTexture, "transferFunction");
  program->SetUniformf("maxLength", static_cast<float>(u.MaxLength));
  if (this->OpticalModel == vtkBCCProjectedTetrahedraMapper::PRE_INTEGRATED)
  {
    activate(this->PreIntegrationTexture, "preIntegration");
    program->SetUniform3f("preIntegrationSize", TableSize(this->PreIntegrationTexture).data());
  }
  if (this->ShadingMode == SHADING_OFF)
  {
    return;
  }
  const Lights& lights = *u.EyeLights;
  program->SetUniformMatrix("normalMatrix", u.NormalMatrix);
  program->SetUniformi("lightCount", lights.Count);
  program->SetUniform1iv("lightPositional", MaxLights, lights.Positional);
  program->SetUniform3fv("lightVector", MaxLights, lights.Vector);
  program->SetUniform3fv("lightDiffuse", MaxLights, lights.Diffuse);
  program->SetUniform3fv("lightSpecular", MaxLights, lights.Specular);
  program->SetUniformf("ambient", static_cast<float>(u.Ambient));
  program->SetUniformf("diffuse", static_cast<float>(u.Diffuse));
  program->SetUniformf("specular", static_cast<float>(u.Specular));
  program->SetUniformf("specularPower", static_cast<float>(u.SpecularPower));
  if (this->ShadingMode == SHADING_PRE_INTEGRATED_GOURAUD)
  {
    activate(this->DiffuseTexture, "diffuseTable");
    activate(this->SpecularTexture, "specularTable");
    program->SetUniform3f("shadingTableSize", TableSize(this->DiffuseTexture).data());
  }
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraGL::DeactivateTextures()
{
  for (vtkTextureObject* texture : this->Active)
  {
    texture->Deactivate();
  }
  this->Active.clear();
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraGL::Draw(bcc::FanStream& stream)
{
  if (stream.GetIndexCount() == 0)
  {
    return;
  }
  const std::size_t floats = static_cast<std::size_t>(bcc::FanStream::VertexFloats(stream.GetShading()));
  this->VAO->Bind();
  this->VBO->Upload(stream.GetVertices(), stream.GetVertexCount() * floats,
    vtkOpenGLBufferObject::ArrayBuffer);
  this->IBO->Upload(stream.GetIndices(), stream.GetIndexCount(),
    vtkOpenGLBufferObject::ElementArrayBuffer);
  glDrawRangeElements(GL_TRIANGLES, 0, static_cast<GLuint>(stream.GetVertexCount() - 1),
    static_cast<GLsizei>(stream.GetIndexCount()), GL_UNSIGNED_INT, nullptr);
  this->IBO->Release();
  this->VAO->Release();
  stream.Clear();
}

//------------------------------------------------------------------------------
vtkBCCProjectedTetrahedraGL::BlendPass::BlendPass(vtkBCCProjectedTetrahedraGL& gl,
  vtkObject* caller, vtkRenderer* renderer, vtkOpenGLRenderWindow* window)
  : State(window->GetState())
  , BlendFunction(window->GetState())
  , DepthMask(window->GetState())
  , Viewport(window->GetState())
  , Blend(window->GetState(), GL_BLEND)
  , DepthTest(window->GetState(), GL_DEPTH_TEST)
  , CullFace(window->GetState(), GL_CULL_FACE)
{
  vtkOpenGLState* ostate = this->State;
  int width = 0, height = 0, x0 = 0, y0 = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  bool useFramebuffer = !gl.FramebufferFailed && width > 0 && height > 0;
  bool depthCopied = false;
  if (useFramebuffer)
  {
    if (!gl.Framebuffer)
    {
      gl.Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      gl.Framebuffer->SetContext(window);
    }
    if (gl.FramebufferSize[0] != width || gl.FramebufferSize[1] != height)
    {
      ostate->PushFramebufferBindings();
      const int depthBits = window->GetDepthBufferSize();
      if (gl.Framebuffer->PopulateFramebuffer(
            width, height, true, 1, VTK_FLOAT, true, depthBits > 0 ? depthBits : 24, 0))
      {
        gl.FramebufferSize[0] = width;
        gl.FramebufferSize[1] = height;
      }
      else
      {
        gl.FramebufferFailed = true;
        useFramebuffer = false;
        vtkWarningWithObjectMacro(caller, "No floating-point framebuffer: blending in the "
                                          "window's precision.");
      }
      ostate->PopFramebufferBindings();
    }
    if (useFramebuffer)
    {
      ostate->PushFramebufferBindings();
      gl.Framebuffer->Bind(vtkOpenGLFramebufferObject::GetDrawMode());
      gl.Framebuffer->ActivateDrawBuffer(0);
      ostate->vtkglBlitFramebuffer(x0, y0, x0 + width, y0 + height, 0, 0, width, height,
        GL_COLOR_BUFFER_BIT, GL_NEAREST);
      ostate->vtkglViewport(0, 0, width, height);
      // The scene's depth, so that opaque geometry hides the volume.
      while (glGetError() != GL_NO_ERROR)
      {
      }
      ostate->vtkglDepthMask(GL_TRUE);
      ostate->vtkglBlitFramebuffer(x0, y0, x0 + width, y0 + height, 0, 0, width, height,
        GL_DEPTH_BUFFER_BIT, GL_NEAREST);
      depthCopied = glGetError() == GL_NO_ERROR;
      window->GetShaderCache()->ReadyShaderProgram(gl.Program);
      this->Framebuffer = gl.Framebuffer;
      this->Size[0] = width;
      this->Size[1] = height;
      this->Origin[0] = x0;
      this->Origin[1] = y0;
    }
  }
  ostate->vtkglEnable(GL_BLEND);
  ostate->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  ostate->vtkglDepthMask(GL_FALSE);
  if (!useFramebuffer || depthCopied)
  {
    ostate->vtkglEnable(GL_DEPTH_TEST);
  }
  else
  {
    ostate->vtkglDisable(GL_DEPTH_TEST);
  }
  ostate->vtkglDisable(GL_CULL_FACE);
}

//------------------------------------------------------------------------------
vtkBCCProjectedTetrahedraGL::BlendPass::~BlendPass()
{
  if (this->Framebuffer)
  {
    vtkOpenGLState* ostate = this->State;
    const int width = this->Size[0], height = this->Size[1];
    const int x0 = this->Origin[0], y0 = this->Origin[1];
    this->Framebuffer->Bind(vtkOpenGLFramebufferObject::GetReadMode());
    ostate->PopDrawFramebufferBinding();
    ostate->vtkglBlitFramebuffer(0, 0, width, height, x0, y0, x0 + width, y0 + height,
      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    ostate->PopReadFramebufferBinding();
  }
}
