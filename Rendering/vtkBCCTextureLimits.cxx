#include "vtkBCCTextureLimits.h"

#include "vtkBCCAllocation.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkTextureObject.h"
#include "vtkType.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace
{
/** A testing hook's positive value (class doc), or 0 when unset or not a positive number. */
double Hook(const char* name)
{
  const char* text = std::getenv(name);
  if (!text || !*text)
  {
    return 0.0;
  }
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  return end && *end == '\0' && value > 0.0 ? value : 0.0;
}

/** The VTK type the driver stores (64-bit types are uploaded as float). */
int StoredType(int type)
{
  switch (type)
  {
    case VTK_DOUBLE:
    case VTK_LONG:
    case VTK_UNSIGNED_LONG:
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_ID_TYPE:
      return VTK_FLOAT;
    default:
      return type;
  }
}

/** "The ...'s volume texture (723 x 723 x 1447 texels, 1 x 4 B: 3025555452 bytes, 2.82 GiB)". */
std::string Describe(const vtkBCCTextureLimits::Texture& texture)
{
  std::ostringstream text;
  text << texture.Name << " (" << texture.Dims[0] << " x " << texture.Dims[1] << " x "
       << texture.Dims[2] << (texture.Array2D ? " texels, a 2D array" : " texels") << ", "
       << texture.Components << " x " << vtkDataArray::GetDataTypeSize(StoredType(texture.ScalarType))
       << " B each: " << static_cast<long long>(texture.Bytes()) << " bytes, "
       << bcc::FormatBytes(texture.Bytes()) << ")";
  return text.str();
}

std::string Remedy(const vtkBCCTextureLimits::Texture& texture)
{
  return "; " + texture.Consequence + "." + (texture.Remedy.empty() ? "" : " " + texture.Remedy);
}

const char* ErrorName(GLenum error)
{
  switch (error)
  {
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    default:
      return "an OpenGL error";
  }
}

/** Collects the errors a vtkTextureObject reports (VTK checks glTexImage3D itself in
 * builds that report OpenGL errors, which clears the flag): they are this refusal's. */
struct ErrorCatcher
{
  explicit ErrorCatcher(vtkObject* object)
    : Object(object)
  {
    this->Callback->SetClientData(this);
    this->Callback->SetCallback(
      [](vtkObject*, unsigned long, void* client, void* call)
      {
        auto* self = static_cast<ErrorCatcher*>(client);
        self->Caught = true;
        self->Text = call ? static_cast<const char*>(call) : "";
      });
    this->Tag = object->AddObserver(vtkCommand::ErrorEvent, this->Callback);
  }
  ~ErrorCatcher() { this->Object->RemoveObserver(this->Tag); }
  ErrorCatcher(const ErrorCatcher&) = delete;
  ErrorCatcher& operator=(const ErrorCatcher&) = delete;

  vtkObject* Object;
  vtkNew<vtkCallbackCommand> Callback;
  unsigned long Tag = 0;
  bool Caught = false;
  std::string Text;
};

/** The refusal for an error of the allocation (the flag, or one VTK reported). */
std::string Refusal(const vtkBCCTextureLimits::Texture& texture, GLenum error, const ErrorCatcher* vtk)
{
  const double hook = Hook("VTKBCC_MAX_TEXTURE_BYTES");
  const bool hooked = hook > 0.0 && texture.Bytes() > hook;
  bool outOfMemory = error == GL_OUT_OF_MEMORY || hooked;
  if (vtk && vtk->Caught && error == GL_NO_ERROR)
  {
    // VTK read the flag (and cleared it): its text names the error.
    outOfMemory = outOfMemory || vtk->Text.find("1285") != std::string::npos ||
      vtk->Text.find("out of memory") != std::string::npos ||
      vtk->Text.find("Out of memory") != std::string::npos;
    if (!outOfMemory)
    {
      return Describe(texture) + " could not be allocated: " + vtk->Text + Remedy(texture);
    }
  }
  if (outOfMemory)
  {
    return Describe(texture) +
      " could not be allocated: the OpenGL driver reported GL_OUT_OF_MEMORY" +
      (hooked ? " (VTKBCC_MAX_TEXTURE_BYTES testing hook)" : "") +
      " (a driver's texture limit in bytes cannot be queried; Mesa's llvmpipe keeps textures "
      "in host memory)" +
      Remedy(texture);
  }
  if (error != GL_NO_ERROR)
  {
    return Describe(texture) + " could not be allocated: the OpenGL driver reported " +
      ErrorName(error) + Remedy(texture);
  }
  return std::string();
}
}

//------------------------------------------------------------------------------
double vtkBCCTextureLimits::Texture::Bytes() const
{
  return static_cast<double>(this->Dims[0]) * this->Dims[1] * this->Dims[2] * this->Components *
    vtkDataArray::GetDataTypeSize(StoredType(this->ScalarType));
}

//------------------------------------------------------------------------------
std::string vtkBCCTextureLimits::DimensionRefusal(
  vtkOpenGLRenderWindow* window, const Texture& texture)
{
  if (!window)
  {
    return std::string();
  }
  int limits[3];
  const char* names[3];
  if (texture.Array2D)
  {
    GLint layers = 0;
    glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &layers);
    limits[0] = limits[1] = vtkTextureObject::GetMaximumTextureSize(window);
    limits[2] = static_cast<int>(layers);
    names[0] = names[1] = "GL_MAX_TEXTURE_SIZE";
    names[2] = "GL_MAX_ARRAY_TEXTURE_LAYERS";
  }
  else
  {
    limits[0] = limits[1] = limits[2] = vtkTextureObject::GetMaximumTextureSize3D(window);
    names[0] = names[1] = names[2] = "GL_MAX_3D_TEXTURE_SIZE";
  }
  const double hook = Hook("VTKBCC_MAX_3D_TEXTURE_SIZE");
  for (int a = 0; a < 3; ++a)
  {
    const bool hooked = hook > 0.0 && (limits[a] <= 0 || hook < limits[a]);
    const int limit = hooked ? static_cast<int>(hook) : limits[a];
    if (limit > 0 && texture.Dims[a] > limit)
    {
      std::ostringstream text;
      text << Describe(texture) << " is larger than this OpenGL driver allows: "
           << texture.Dims[a] << " texels along " << "xyz"[a] << ", " << names[a] << " is "
           << limit << (hooked ? " (VTKBCC_MAX_3D_TEXTURE_SIZE testing hook)" : "")
           << Remedy(texture);
      return text.str();
    }
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkBCCTextureLimits::Probe(vtkOpenGLRenderWindow* window, const Texture& texture)
{
  std::string refusal = DimensionRefusal(window, texture);
  if (!refusal.empty() || !window)
  {
    return refusal;
  }
  vtkNew<vtkTextureObject> probe;
  probe->SetContext(window);
  ClearErrors();
  GLenum error = GL_NO_ERROR;
  {
    ErrorCatcher vtk(probe);
    probe->Allocate3D(static_cast<unsigned int>(texture.Dims[0]),
      static_cast<unsigned int>(texture.Dims[1]), static_cast<unsigned int>(texture.Dims[2]),
      texture.Components, StoredType(texture.ScalarType));
    error = glGetError();
    refusal = Refusal(texture, error, &vtk);
    probe->ReleaseGraphicsResources(window);
  }
  ClearErrors();
  return refusal;
}

//------------------------------------------------------------------------------
std::string vtkBCCTextureLimits::Create3D(vtkTextureObject* object, const Texture& texture, void* data)
{
  vtkOpenGLRenderWindow* window = object->GetContext();
  std::string refusal = DimensionRefusal(window, texture);
  if (!refusal.empty())
  {
    return refusal;
  }
  ClearErrors();
  bool created = false;
  {
    ErrorCatcher vtk(object);
    created = object->Create3DFromRaw(static_cast<unsigned int>(texture.Dims[0]),
      static_cast<unsigned int>(texture.Dims[1]), static_cast<unsigned int>(texture.Dims[2]),
      texture.Components, texture.ScalarType, data);
    refusal = Refusal(texture, glGetError(), &vtk);
  }
  if (refusal.empty() && !created)
  {
    refusal = Describe(texture) + " could not be created (vtkTextureObject)" + Remedy(texture);
  }
  if (!refusal.empty() && window)
  {
    object->ReleaseGraphicsResources(window);
    ClearErrors();
  }
  return refusal;
}

//------------------------------------------------------------------------------
void vtkBCCTextureLimits::ClearErrors()
{
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i)
  {
  }
}

//------------------------------------------------------------------------------
std::string vtkBCCTextureLimits::AllocationRefusal(const Texture& texture)
{
  return Refusal(texture, glGetError(), nullptr);
}
