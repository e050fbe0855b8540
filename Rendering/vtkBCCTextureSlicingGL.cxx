#include "vtkBCCTextureSlicingGL.h"

#include "bccPreIntegration.h"
#include "vtkBCCGLSLReconstruction.h"
#include "vtkBCCTextureLimits.h"
#include "vtkBCCVolumeMapperHelper.h"

#include "vtkObject.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTextureUnitManager.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include "vtkBCCLatticeSampling.h"
#include "vtkBCCLatticeUniforms.h"
#include "vtkBCCTextureSlicingFS.h"
#include "vtkBCCTextureSlicingResolveFS.h"
#include "vtkBCCTextureSlicingVS.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

namespace
{
using Content = vtkBCCTextureSlicingGL::Content;
using Samples = vtkBCCTextureSlicingGL::Samples;
using StackLayout = vtkBCCTextureSlicingGL::StackLayout;

/** The CPU array of `content` (the scalar and its gradient interleaved into `scratch`). */
const std::vector<float>& DataOf(const Samples& samples, Content content, std::vector<float>& scratch)
{
  if (content == Content::Scalar)
  {
    return samples.Values;
  }
  if (content == Content::Classified)
  {
    return samples.Classified;
  }
  if (content == Content::Coefficients)
  {
    return samples.BoxSplinePairs;
  }
  if (content == Content::TwoLatticeCoefficients)
  {
    return samples.TwoLattice;
  }
  const std::size_t n = samples.Values.size();
  scratch.resize(4 * n);
  for (std::size_t id = 0; id < n; ++id)
  {
    scratch[4 * id] = samples.Values[id];
    for (int c = 0; c < 3; ++c)
    {
      scratch[4 * id + 1 + c] = samples.Gradients[3 * id + c];
    }
  }
  return scratch;
}

/** The time the CPU array of `content` last changed. */
vtkMTimeType TimeOf(const Samples& samples, Content content)
{
  vtkMTimeType time = samples.DataTime;
  if (content == Content::Classified)
  {
    time = std::max(time, samples.ClassifiedTime);
  }
  if (content == Content::ScalarGradient)
  {
    time = std::max(time, samples.GradientTime);
  }
  return time;
}

/**
 * The pixels (x, y, width, height) of a width x height viewport that the
 * box BoundsLo..BoundsHi of `frame` can cover (its corners projected, one
 * pixel of margin); the whole viewport when a corner is behind the camera.
 */
std::array<int, 4> ScreenRectangle(const vtkBCCTextureSlicingGL::Frame& frame, int width, int height)
{
  const std::array<int, 4> all = { 0, 0, width, height };
  double lo[2] = { 1.0, 1.0 }, hi[2] = { -1.0, -1.0 };
  for (int c = 0; c < 8; ++c)
  {
    const double p[4] = { c & 1 ? frame.BoundsHi[0] : frame.BoundsLo[0],
      c & 2 ? frame.BoundsHi[1] : frame.BoundsLo[1], c & 4 ? frame.BoundsHi[2] : frame.BoundsLo[2],
      1.0 };
    double clip[4] = { 0, 0, 0, 0 };
    for (int i = 0; i < 4; ++i)
    {
      for (int j = 0; j < 4; ++j)
      {
        clip[i] += frame.DataToClipGL->GetElement(j, i) * p[j]; // GL's column order
      }
    }
    if (!(clip[3] > 1e-9))
    {
      return all;
    }
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::min(lo[a], clip[a] / clip[3]);
      hi[a] = std::max(hi[a], clip[a] / clip[3]);
    }
  }
  const int size[2] = { width, height };
  int r[4];
  for (int a = 0; a < 2; ++a)
  {
    const double first = std::floor(0.5 * (std::max(lo[a], -1.0) + 1.0) * size[a]) - 1.0;
    const double end = std::ceil(0.5 * (std::min(hi[a], 1.0) + 1.0) * size[a]) + 1.0;
    r[a] = static_cast<int>(std::max(0.0, first));
    r[2 + a] = std::max(0, static_cast<int>(std::min<double>(size[a], end)) - r[a]);
  }
  return { r[0], r[1], r[2], r[3] };
}

void SetUpTexture(vtkTextureObject* texture, int components, bool linear, bool bytes = false)
{
  texture->SetWrapS(vtkTextureObject::ClampToEdge);
  texture->SetWrapT(vtkTextureObject::ClampToEdge);
  texture->SetWrapR(vtkTextureObject::ClampToEdge);
  const int filter = linear ? vtkTextureObject::Linear : vtkTextureObject::Nearest;
  texture->SetMinificationFilter(filter);
  texture->SetMagnificationFilter(filter);
  texture->SetInternalFormat(components == 1 ? (bytes ? GL_R8 : GL_R32F) : GL_RGBA32F);
  texture->SetFormat(components == 1 ? GL_RED : GL_RGBA);
}

/**
 * The layout of the stack of `axis` (class doc of the mapper): on BCC the x
 * and y families hold 2 n planes of ceil(nz / 2) rows (only the planes k of
 * one parity), the z family the storage planes; the odd planes' half shift
 * goes into the offsets.
 */
StackLayout LayoutStack(int axis, const Samples& samples)
{
  StackLayout s;
  const int nx = samples.Dims[0], ny = samples.Dims[1], nz = samples.Dims[2];
  const int k0 = samples.FirstParity;
  const double* sp = samples.Spacing;
  const double* f = samples.First;
  if (axis == 2)
  {
    s.PlaneAxes[0] = 0;
    s.PlaneAxes[1] = 1;
    s.Layers = nz;
    s.Width = nx;
    s.Height = ny;
    s.PlaneOrigin = f[2];
    s.PlaneSpacing = sp[2];
    s.ParityBase = samples.BCC ? k0 : 0;
    s.Scale[0] = static_cast<float>(1.0 / sp[0]);
    s.Scale[1] = static_cast<float>(1.0 / sp[1]);
    for (int p = 0; p < 2; ++p)
    {
      const double shift = samples.BCC ? 0.5 * p : 0.0;
      s.Offset[p][0] = static_cast<float>(-f[0] / sp[0] - shift);
      s.Offset[p][1] = static_cast<float>(-f[1] / sp[1] - shift);
    }
    return s;
  }
  const int b = 1 - axis; // the other in-plane axis (x for the y stack, y for the x stack)
  s.PlaneAxes[0] = b;
  s.PlaneAxes[1] = 2;
  s.Width = samples.Dims[b];
  s.ParityBase = 0;
  s.Scale[0] = static_cast<float>(1.0 / sp[b]);
  s.PlaneOrigin = f[axis];
  if (samples.BCC)
  {
    s.Layers = 2 * samples.Dims[axis];
    s.Height = (nz + 1) / 2;
    s.PlaneSpacing = 0.5 * sp[axis];
    s.Scale[1] = static_cast<float>(1.0 / (2.0 * sp[2]));
    for (int q = 0; q < 2; ++q)
    {
      const int first = q ^ k0; // the first relative plane k of parity q
      s.Offset[q][0] = static_cast<float>(-f[b] / sp[b] - 0.5 * q);
      s.Offset[q][1] = static_cast<float>(-f[2] / (2.0 * sp[2]) - 0.5 * first);
    }
  }
  else
  {
    s.Layers = samples.Dims[axis];
    s.Height = nz;
    s.PlaneSpacing = sp[axis];
    s.Scale[1] = static_cast<float>(1.0 / sp[2]);
    for (int q = 0; q < 2; ++q)
    {
      s.Offset[q][0] = static_cast<float>(-f[b] / sp[b]);
      s.Offset[q][1] = static_cast<float>(-f[2] / sp[2]);
    }
  }
  return s;
}
}

//------------------------------------------------------------------------------
int vtkBCCTextureSlicingGL::ComponentsOf(Content c)
{
  return c == Content::Scalar || c == Content::Coefficients ||
      c == Content::TwoLatticeCoefficients
    ? 1
    : 4;
}

//------------------------------------------------------------------------------
vtkBCCTextureLimits::Texture vtkBCCTextureSlicingGL::TextureOf(
  const Samples& samples, Content content, int components)
{
  vtkBCCTextureLimits::Texture texture;
  const bool coefficients =
    content == Content::Coefficients || content == Content::TwoLatticeCoefficients;
  texture.Name = coefficients ? "Texture slicing's float coefficient texture"
                              : "Texture slicing's volume texture";
  texture.Components = components;
  texture.ScalarType = samples.IsByte(content) ? VTK_UNSIGNED_CHAR : VTK_FLOAT;
  texture.Remedy = std::string("Render a smaller volume (vtkBCCExtractVOI, \"BCC Extract "
                               "Subset\" in ParaView)") +
    (coefficients ? " or a scheme without a prefilter (barycentric), which uploads the samples "
                    "in their own type."
                  : content == Content::Scalar
                  ? "."
                  : " or post-classification without gradients, which uploads the scalars alone.");
  return texture;
}

//------------------------------------------------------------------------------
vtkBCCTextureSlicingGL::vtkBCCTextureSlicingGL()
{
  // The window frees everything (in its context) when it releases its
  // resources, also while another mapper is on the volume.
  this->ReleaseHook->OnRelease = [this](vtkWindow* window) { this->ReleaseGraphicsResources(window); };
}

//------------------------------------------------------------------------------
vtkBCCTextureSlicingGL::~vtkBCCTextureSlicingGL()
{
  this->ReleaseHook->OnRelease = nullptr;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingGL::UseContext(vtkOpenGLRenderWindow* window)
{
  if (this->Context != window)
  {
    // The old context's objects are freed in the old context.
    this->ReleaseGraphicsResources(this->Context);
    window->MakeCurrent();
    this->ReleaseHook->Watch(window);
    this->Context = window;
    this->FramebufferFetch = false;
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count && !this->FramebufferFetch; ++i)
    {
      const GLubyte* name = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
      this->FramebufferFetch = name &&
        std::string(reinterpret_cast<const char*>(name)) == "GL_EXT_shader_framebuffer_fetch";
    }
    while (glGetError() != GL_NO_ERROR)
    {
    }
  }
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingGL::ReleaseGraphicsResources(vtkWindow* window)
{
  for (Volume3D& v : this->Volumes)
  {
    if (v.Texture)
    {
      v.Texture->ReleaseGraphicsResources(window);
    }
    v = Volume3D();
  }
  auto* context = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (context && context == this->Context)
  {
    context->MakeCurrent();
  }
  for (Stack& s : this->Stacks)
  {
    if (s.Texture && context && context == this->Context)
    {
      glDeleteTextures(1, &s.Texture);
    }
    s = Stack();
  }
  for (auto* t : { this->TFTexture.Get(), this->SlabTFTexture.Get(), this->PreIntegrationTexture.Get() })
  {
    if (t)
    {
      t->ReleaseGraphicsResources(window);
    }
  }
  for (auto* b : { this->VBO.Get(), this->QuadVBO.Get() })
  {
    if (b)
    {
      b->ReleaseGraphicsResources();
    }
  }
  for (auto* a : { this->VAO.Get(), this->QuadVAO.Get() })
  {
    if (a)
    {
      a->ReleaseGraphicsResources();
    }
  }
  if (this->Framebuffer)
  {
    this->Framebuffer->ReleaseGraphicsResources(window);
  }
  this->TFTexture = this->SlabTFTexture = this->PreIntegrationTexture = nullptr;
  this->TFUploaded = this->SlabTFUploaded = this->PreIntegrationUploaded = 0;
  this->SlabTFFactor = 0.0;
  this->VBO = this->QuadVBO = nullptr;
  this->VAO = this->QuadVAO = nullptr;
  this->Framebuffer = nullptr;
  this->FramebufferSize[0] = this->FramebufferSize[1] = 0;
  this->FramebufferFailed = false;
  this->Context = nullptr;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingGL::DropDerivedTextures()
{
  for (Stack& s : this->Stacks)
  {
    if (s.Texture)
    {
      glDeleteTextures(1, &s.Texture);
    }
    s = Stack();
  }
  for (int axis = 0; axis < 2; ++axis)
  {
    if (this->Volumes[axis].Texture)
    {
      this->Volumes[axis].Texture->ReleaseGraphicsResources(this->Context);
    }
    this->Volumes[axis] = Volume3D();
  }
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingGL::GetStackResident(int axis) const
{
  return axis >= 0 && axis < 3 && this->Stacks[axis].Texture != 0;
}

//------------------------------------------------------------------------------
double vtkBCCTextureSlicingGL::GetStackMemory(int axis) const
{
  return this->GetStackResident(axis) ? this->Stacks[axis].Bytes : 0.0;
}

//------------------------------------------------------------------------------
double vtkBCCTextureSlicingGL::GetResidentTextureMemory() const
{
  double bytes = 0.0;
  for (const Volume3D& v : this->Volumes)
  {
    if (v.Texture && v.Held != Content::None)
    {
      bytes += v.Bytes;
    }
  }
  for (const Stack& s : this->Stacks)
  {
    bytes += s.Texture ? s.Bytes : 0.0;
  }
  return bytes;
}

//------------------------------------------------------------------------------
const vtkBCCTextureSlicingGL::StackLayout& vtkBCCTextureSlicingGL::GetStackLayout(int axis) const
{
  return this->Stacks[axis].Layout;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingGL::RelaidDims(int axis, const Samples& samples, int dims[3])
{
  // Texture axes (b, z, axis): the other horizontal axis, the rows of planes of one
  // parity (Relay), the planes X of the axis family.
  dims[0] = samples.Dims[1 - axis];
  dims[1] = (samples.FirstParity + samples.Dims[2] - 1) / 2 + 1;
  dims[2] = 2 * samples.Dims[axis];
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingGL::Relay(int axis, const Samples& samples, Content content,
  const std::vector<float>& data, Volume3D& v, std::vector<float>& relaid)
{
  // The planes X (spacing s_a / 2) of the axis family become the storage
  // planes; plane X of parity q holds the samples of the absolute planes
  // k = q + 2 m (rows m, spacing 2 sz from the even plane below the first)
  // and the columns along the other horizontal axis b, shifted by q / 2:
  // the z-interleaved storage of eq. 1.9 with first parity 0. Rows without
  // a plane of that parity repeat the nearest one (clamp to edge).
  const int components = ComponentsOf(content);
  const int nx = samples.Dims[0], ny = samples.Dims[1], nz = samples.Dims[2];
  const int k0 = samples.FirstParity;
  const int b = 1 - axis;
  RelaidDims(axis, samples, v.Dims);
  const int na = samples.Dims[axis], nb = v.Dims[0], rows = v.Dims[1];
  v.Axes[0] = b;
  v.Axes[1] = 2;
  v.Axes[2] = axis;
  v.Origin[0] = samples.First[b];
  v.Origin[1] = samples.First[2] - k0 * samples.Spacing[2];
  v.Origin[2] = samples.First[axis];
  v.Spacing[0] = samples.Spacing[b];
  v.Spacing[1] = 2.0 * samples.Spacing[2];
  v.Spacing[2] = 0.5 * samples.Spacing[axis];
  v.FirstParity = 0;
  relaid.resize(static_cast<std::size_t>(components) * nb * rows * 2 * na);
  float* out = relaid.data();
  for (int X = 0; X < 2 * na; ++X)
  {
    const int q = X & 1, plane = X >> 1;
    for (int m = 0; m < rows; ++m)
    {
      int k = q + 2 * m - k0; // relative plane
      if (k < 0)
      {
        k += 2;
      }
      if (k > nz - 1)
      {
        k -= 2;
      }
      k = std::min(std::max(k, 0), nz - 1);
      for (int u = 0; u < nb; ++u)
      {
        const int i = axis == 0 ? plane : u, j = axis == 0 ? u : plane;
        const float* in = &data[components *
          (i + static_cast<std::size_t>(nx) * (j + static_cast<std::size_t>(ny) * k))];
        if (content == Content::ScalarGradient)
        {
          // The gradient in the re-laid axes (b, z, a).
          out[0] = in[0];
          out[1] = in[1 + b];
          out[2] = in[3];
          out[3] = in[1 + axis];
        }
        else
        {
          std::copy_n(in, components, out);
        }
        out += components;
      }
    }
  }
}

//------------------------------------------------------------------------------
std::string vtkBCCTextureSlicingGL::UploadVolume(
  int axis, const Samples& samples, Content content, bool linear)
{
  const vtkMTimeType time = TimeOf(samples, content);
  Volume3D& v = this->Volumes[axis];
  if (!v.Texture)
  {
    v.Texture = vtkSmartPointer<vtkTextureObject>::New();
    v.Texture->SetContext(this->Context);
  }
  const int components = ComponentsOf(content);
  SetUpTexture(v.Texture, components, linear, samples.IsByte(content));
  if (v.Held == content && v.Time >= time)
  {
    return std::string();
  }
  // The texture's dimensions (those Relay gives a re-laid lattice) against the driver's
  // limits before any texel is assembled.
  vtkBCCTextureLimits::Texture limits = TextureOf(samples, content, components);
  if (axis == 2)
  {
    std::copy_n(content == Content::TwoLatticeCoefficients ? samples.TwoLatticeDims
        : content == Content::Coefficients                 ? samples.BoxSplinePairsDims
                                                           : samples.Dims,
      3, limits.Dims);
  }
  else
  {
    RelaidDims(axis, samples, limits.Dims);
  }
  std::string refusal = vtkBCCTextureLimits::DimensionRefusal(this->Context, limits);
  if (!refusal.empty())
  {
    v.Held = Content::None;
    return refusal;
  }
  std::vector<float> scratch;
  const std::vector<float>& data = DataOf(samples, content, scratch);
  std::vector<float> relaid;
  const float* texels = data.data();
  if (axis == 2)
  {
    std::copy_n(samples.Dims, 3, v.Dims);
    for (int t = 0; t < 3; ++t)
    {
      v.Axes[t] = t;
      v.Origin[t] = samples.First[t];
      v.Spacing[t] = samples.Spacing[t];
    }
    v.FirstParity = samples.BCC ? samples.FirstParity : 0;
    if (content == Content::TwoLatticeCoefficients)
    {
      // Two stacked sub-lattice grids over the same lattice (the shader's layout).
      std::copy_n(samples.TwoLatticeDims, 3, v.Dims);
    }
    else if (content == Content::Coefficients)
    {
      std::copy_n(samples.BoxSplinePairsDims, 3, v.Dims); // the quintic's paired layout
    }
  }
  else
  {
    Relay(axis, samples, content, data, v, relaid);
    texels = relaid.data();
  }
  // uint8 scalars are uploaded as they are (GL_R8, 1 byte per texel; the
  // shader's scalarShift / scalarScale undo the normalisation).
  std::vector<unsigned char> bytes;
  if (samples.IsByte(content))
  {
    bytes.assign(texels, texels + static_cast<std::size_t>(v.Dims[0]) * v.Dims[1] * v.Dims[2]);
  }
  std::copy_n(v.Dims, 3, limits.Dims);
  refusal = vtkBCCTextureLimits::Create3D(v.Texture, limits,
    bytes.empty() ? static_cast<void*>(const_cast<float*>(texels))
                  : static_cast<void*>(bytes.data()));
  if (!refusal.empty())
  {
    v.Held = Content::None;
    return refusal;
  }
  v.Held = content;
  v.Time = time;
  v.Bytes = (bytes.empty() ? 4.0 : 1.0) * components * v.Dims[0] *
    static_cast<double>(v.Dims[1]) * v.Dims[2];
  return std::string();
}

//------------------------------------------------------------------------------
std::vector<float> vtkBCCTextureSlicingGL::StackTexels(int axis, const Samples& samples,
  const StackLayout& s, int components, const std::vector<float>& data)
{
  const int nx = samples.Dims[0], ny = samples.Dims[1], nz = samples.Dims[2];
  const int k0 = samples.FirstParity;
  const std::size_t layer = static_cast<std::size_t>(s.Width) * s.Height * components;
  std::vector<float> texels(layer * s.Layers);
  for (int l = 0; l < s.Layers; ++l)
  {
    float* out = &texels[layer * l];
    for (int t = 0; t < s.Height; ++t)
    {
      for (int u = 0; u < s.Width; ++u)
      {
        int i = u, j = t, k = l;
        if (axis != 2)
        {
          int plane = l, row = t;
          if (samples.BCC)
          {
            const int q = l & 1;
            plane = (l - q) / 2;
            const int first = q ^ k0;
            // Rows past the last plane of this parity repeat it (clamp to edge).
            const int last = first + 2 * ((nz - 1 - first) / 2);
            row = std::min(first + 2 * t, std::max(first, last));
            row = std::min(row, nz - 1);
          }
          k = row;
          i = axis == 0 ? plane : u;
          j = axis == 0 ? u : plane;
        }
        const float* v = &data[components *
          (i + static_cast<std::size_t>(nx) * (j + static_cast<std::size_t>(ny) * k))];
        std::copy_n(v, components, out + components * (u + static_cast<std::size_t>(s.Width) * t));
      }
    }
  }
  return texels;
}

//------------------------------------------------------------------------------
std::string vtkBCCTextureSlicingGL::CreateStackTexture(Stack& s,
  const std::vector<float>& texels, int components, bool bytes, bool linear,
  const vtkBCCTextureLimits::Texture& limits)
{
  const StackLayout& l = s.Layout;
  if (!s.Texture)
  {
    glGenTextures(1, &s.Texture);
  }
  glBindTexture(GL_TEXTURE_2D_ARRAY, s.Texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  vtkBCCTextureLimits::ClearErrors();
  if (bytes)
  {
    const std::vector<unsigned char> values(texels.begin(), texels.end());
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R8, l.Width, l.Height, l.Layers, 0, GL_RED,
      GL_UNSIGNED_BYTE, values.data());
  }
  else
  {
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, components == 1 ? GL_R32F : GL_RGBA32F, l.Width,
      l.Height, l.Layers, 0, components == 1 ? GL_RED : GL_RGBA, GL_FLOAT, texels.data());
  }
  const std::string refusal = vtkBCCTextureLimits::AllocationRefusal(limits);
  const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  if (!refusal.empty())
  {
    glDeleteTextures(1, &s.Texture);
    s.Texture = 0;
    vtkBCCTextureLimits::ClearErrors();
  }
  return refusal;
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingGL::Holds(
  bool volume, int axis, const Samples& samples, Content content) const
{
  const vtkMTimeType time = TimeOf(samples, content);
  if (volume)
  {
    const Volume3D& v = this->Volumes[axis];
    return v.Texture && v.Held == content && v.Time >= time;
  }
  const Stack& s = this->Stacks[axis];
  return s.Texture && s.Held == content && s.Time >= time;
}

//------------------------------------------------------------------------------
std::string vtkBCCTextureSlicingGL::UploadStack(
  int axis, const Samples& samples, Content content, bool linear)
{
  Stack& s = this->Stacks[axis];
  const vtkMTimeType time = TimeOf(samples, content);
  s.Layout = LayoutStack(axis, samples);
  if (s.Texture && s.Held == content && s.Time >= time)
  {
    glBindTexture(GL_TEXTURE_2D_ARRAY, s.Texture);
    const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, filter);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    return std::string();
  }
  const int components = ComponentsOf(content);
  vtkBCCTextureLimits::Texture limits = TextureOf(samples, content, components);
  limits.Name = "Texture slicing's 2D texture stack of axis " + std::to_string(axis);
  limits.Array2D = true;
  limits.Dims[0] = s.Layout.Width;
  limits.Dims[1] = s.Layout.Height;
  limits.Dims[2] = s.Layout.Layers;
  std::string refusal = vtkBCCTextureLimits::DimensionRefusal(this->Context, limits);
  if (!refusal.empty())
  {
    s.Held = Content::None;
    return refusal;
  }
  std::vector<float> scratch;
  const std::vector<float> texels =
    StackTexels(axis, samples, s.Layout, components, DataOf(samples, content, scratch));
  const bool bytes = samples.IsByte(content);
  refusal = CreateStackTexture(s, texels, components, bytes, linear, limits);
  if (!refusal.empty())
  {
    s.Held = Content::None;
    return refusal;
  }
  s.Held = content;
  s.Time = time;
  s.Bytes = (bytes ? 1.0 : 4.0) * texels.size();
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkBCCTextureSlicingGL::UploadTables(const Frame& frame,
  const std::vector<float>& transferFunction, vtkMTimeType time,
  const bcc::PreIntegrationTable* preIntegration, vtkMTimeType preIntegrationTime)
{
  if (!this->TFTexture)
  {
    this->TFTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->TFTexture->SetContext(this->Context);
    SetUpTexture(this->TFTexture, 4, true);
  }
  if (this->TFUploaded < time)
  {
    this->TFTexture->Create1DFromRaw(
      TransferFunctionBins, 4, VTK_FLOAT, const_cast<float*>(transferFunction.data()));
    this->TFUploaded = time;
  }
  const double factor = frame.SlabLength / frame.UnitDistance;
  if (frame.SlabTable() && (this->SlabTFUploaded < time || this->SlabTFFactor != factor))
  {
    // The fragment shader's correctOpacity per bin: a slab of length l keeps
    // 1 - (1 - a)^(l / unit distance) of opacity a per unit distance.
    if (!this->SlabTFTexture)
    {
      this->SlabTFTexture = vtkSmartPointer<vtkTextureObject>::New();
      this->SlabTFTexture->SetContext(this->Context);
      SetUpTexture(this->SlabTFTexture, 4, true);
    }
    std::vector<float> corrected(transferFunction);
    for (std::size_t b = 3; b < corrected.size(); b += 4)
    {
      const double a = corrected[b];
      corrected[b] = static_cast<float>(
        a >= 1.0 ? 1.0 : (a > 0.0 ? -std::expm1(std::log1p(-a) * factor) : 0.0));
    }
    this->SlabTFTexture->Create1DFromRaw(TransferFunctionBins, 4, VTK_FLOAT, corrected.data());
    this->SlabTFUploaded = time;
    this->SlabTFFactor = factor;
  }
  if (!preIntegration)
  {
    return std::string();
  }
  if (!this->PreIntegrationTexture)
  {
    this->PreIntegrationTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->PreIntegrationTexture->SetContext(this->Context);
    SetUpTexture(this->PreIntegrationTexture, 4, true);
  }
  if (this->PreIntegrationUploaded < preIntegrationTime)
  {
    vtkBCCTextureLimits::Texture limits;
    limits.Name = "Texture slicing's pre-integration table";
    limits.Dims[0] = limits.Dims[1] = PreIntegrationScalars;
    limits.Dims[2] = PreIntegrationLengths;
    limits.Components = 4;
    limits.ScalarType = VTK_FLOAT;
    limits.Remedy = "Use post-classification.";
    const std::string refusal = vtkBCCTextureLimits::Create3D(this->PreIntegrationTexture,
      limits, const_cast<float*>(preIntegration->GetData().data()));
    if (!refusal.empty())
    {
      return refusal;
    }
    this->PreIntegrationUploaded = preIntegrationTime;
  }
  return std::string();
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkBCCTextureSlicingGL::ReadyProgram(
  vtkObject* caller, const Frame& frame, const std::vector<float>& vertices)
{
  std::ostringstream defines;
  defines << "#define BCC_SLICING_MODE " << (frame.ThreeD ? 3 : 2) << "\n"
          << "#define BCC_LATTICE " << (frame.BCC ? 1 : 0) << "\n"
          << "#define BCC_NEAREST_LAYER " << (frame.NearestLayer ? 1 : 0) << "\n"
          << "#define BCC_CLASSIFICATION " << frame.Classification << "\n"
          << "#define BCC_BLEND " << frame.Blend << "\n"
          << "#define BCC_SHADING " << frame.Shading << "\n"
          << "#define BCC_GRADIENT " << (frame.GradientTexture ? 1 : 0) << "\n"
          << "#define BCC_PERSPECTIVE " << (frame.Perspective ? 1 : 0) << "\n"
          << "#define BCC_SLAB_TABLE " << (frame.SlabTable() ? 1 : 0) << "\n"
          << "#define BCC_SLABS " << frame.Slabs << "\n";
  std::string library = vtkBCCLatticeUniforms;
  if (frame.ThreeD && frame.BCC)
  {
    // The quintic box spline in the sorted frame on its paired texture (the ray caster's
    // default form; the mapper uploads that layout).
    library += std::string("\n") +
      vtkBCCGLSLReconstruction::Library(
        frame.Scheme, !frame.Nearest, vtkBCCGLSLReconstruction::BoxSplineTexelFetches);
  }
  else
  {
    // Cartesian 3D (the lattice sampling's index trilinear) or 2D: no BCC scheme.
    library += "\n" +
      vtkBCCGLSLReconstruction::Defines(vtkBCCGLSLReconstruction::NoScheme, !frame.Nearest) +
      (frame.ThreeD ? std::string(vtkBCCLatticeSampling) + "\n" : std::string());
  }
  std::string fs = vtkBCCTextureSlicingFS;
  vtkShaderProgram::Substitute(fs, "//VTK::BCCSlicingDefines::Dec", defines.str());
  vtkShaderProgram::Substitute(fs, "//VTK::BCCLibrary::Dec", library);
  vtkShaderProgram* program =
    this->Context->GetShaderCache()->ReadyShaderProgram(vtkBCCTextureSlicingVS, fs.c_str(), "");
  if (!program)
  {
    vtkErrorWithObjectMacro(caller, "Cannot compile the texture-slicing shaders (OpenGL 3.2 needed).");
    return nullptr;
  }
  if (!this->VBO)
  {
    this->VBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->VBO->GenerateBuffer(vtkOpenGLBufferObject::ArrayBuffer);
    this->VAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  }
  this->VBO->Upload(vertices, vtkOpenGLBufferObject::ArrayBuffer);
  this->VAO->ShaderProgramChanged();
  this->VAO->Bind();
  const bool bound = this->VAO->AddAttributeArray(
    program, this->VBO, "vertexData", 0, 3 * sizeof(float), VTK_FLOAT, 3, false);
  this->VAO->Release();
  if (!bound)
  {
    vtkErrorWithObjectMacro(caller, "Cannot bind the slice vertices.");
    return nullptr;
  }
  return program;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingGL::SetUniforms(vtkShaderProgram* program, vtkRenderer* renderer,
  vtkVolumeProperty* property, const Samples& samples, const Frame& frame)
{
  program->SetUniformMatrix("dataToClip", frame.DataToClipGL.GetPointer());
  auto set3 = [&](const char* name, const double v[3]) {
    const float f[3] = { static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]) };
    program->SetUniform3f(name, f);
  };
  // The reconstruction library's lattice (vtkBCCLatticeUniforms.glsl): the
  // texture coordinate handed to it is the data position.
  const Volume3D& v = this->Volumes[frame.VolumeAxis];
  const double scale[3] = { 1.0 / v.Spacing[0], 1.0 / v.Spacing[1], 1.0 / v.Spacing[2] };
  const double offset[3] = { -v.Origin[0] * scale[0], -v.Origin[1] * scale[1],
    -v.Origin[2] * scale[2] };
  const double doubled[3] = { 0.5 * v.Spacing[0], 0.5 * v.Spacing[1], v.Spacing[2] };
  set3("bccIndexScale", scale);
  set3("bccIndexOffset", offset);
  program->SetUniformi("bccFirstParity", v.FirstParity);
  program->SetUniform1iv("bccAxes", 3, v.Axes);
  set3("bccDoubledSpacing", doubled);
  program->SetUniformf("bccCosineLambda", 1.0f);
  program->SetUniform2f("bccBoxSplineMap", samples.BoxSplineMap);
  // The points a fragment reconstructs the quintic at (vtkBCCTextureSlicingFS.glsl,
  // BCC_ONE_EVALUATION): its own, the slab's back (iso-surface, pre-integration), the hit.
  program->SetUniformi("bccEvaluations",
    frame.Blend == 4 ? (frame.Shading != 0 ? 3 : 2) : (frame.Classification == 2 ? 2 : 1));
  // Slabs per fragment: Composite() sets it per draw.
  program->SetUniformi("bccSlabs", frame.Slabs);
  // The frame.
  set3("sliceNormal", frame.SliceNormal);
  program->SetUniformf("sliceSpacing", static_cast<float>(frame.Spacing));
  program->SetUniformf("slabLength", static_cast<float>(frame.SlabLength));
  set3("cameraData", frame.Eye);
  set3("viewDirection", frame.Ray);
  set3("boundsLo", frame.BoundsLo);
  set3("boundsHi", frame.BoundsHi);
  program->SetUniformf("unitDistance", static_cast<float>(frame.UnitDistance));
  // A GL_R8 texture holds s / 255.
  const double* range = samples.Range;
  const double texel = samples.IsByte(frame.Texture) ? 255.0 : 1.0;
  program->SetUniformf("scalarShift", static_cast<float>(range[0] / texel));
  program->SetUniformf("scalarScale", static_cast<float>(texel / (range[1] - range[0])));
  // Textures.
  auto activate = [&](vtkTextureObject* texture, const char* name) {
    texture->Activate();
    program->SetUniformi(name, texture->GetTextureUnit());
    this->Active.push_back(texture);
  };
  activate(frame.SlabTable() ? this->SlabTFTexture : this->TFTexture, "transferFunction");
  if (frame.ThreeD)
  {
    activate(this->Volumes[frame.VolumeAxis].Texture, "bccVolume");
  }
  else
  {
    const Stack& stack = this->Stacks[frame.StackAxis];
    const StackLayout& s = stack.Layout;
    this->StackUnit = this->Context->GetTextureUnitManager()->Allocate();
    this->Context->GetState()->vtkglActiveTexture(GL_TEXTURE0 + this->StackUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, stack.Texture);
    program->SetUniformi("bccStack", this->StackUnit);
    program->SetUniformi("stackAxis", frame.StackAxis);
    const int axes[2] = { s.PlaneAxes[0], s.PlaneAxes[1] };
    program->SetUniform2i("stackPlaneAxes", axes);
    program->SetUniformf("stackPlaneOrigin", static_cast<float>(s.PlaneOrigin));
    program->SetUniformf("stackPlaneSpacing", static_cast<float>(s.PlaneSpacing));
    program->SetUniformi("stackLayers", s.Layers);
    program->SetUniformi("stackParityBase", s.ParityBase);
    program->SetUniform2f("stackScale", s.Scale);
    program->SetUniform2fv("stackOffset", 2, s.Offset);
    const float size[2] = { static_cast<float>(s.Width), static_cast<float>(s.Height) };
    program->SetUniform2f("stackSize", size);
  }
  if (frame.Classification == 2)
  {
    activate(this->PreIntegrationTexture, "preIntegration");
    const float size[3] = { static_cast<float>(PreIntegrationScalars),
      static_cast<float>(PreIntegrationScalars), static_cast<float>(PreIntegrationLengths) };
    program->SetUniform3f("preIntegrationSize", size);
    program->SetUniformf("preIntegrationMaxLength", static_cast<float>(frame.MaxLength));
  }
  if (frame.Blend == 4)
  {
    program->SetUniformf("isoValue",
      static_cast<float>((frame.IsoValue - range[0]) / (range[1] - range[0])));
  }
  if (frame.Shade)
  {
    this->SetLightUniforms(program, renderer, property, frame);
  }
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingGL::SetLightUniforms(vtkShaderProgram* program, vtkRenderer* renderer,
  vtkVolumeProperty* property, const Frame& frame)
{
  int count = 0;
  int positional[MaxLights] = {};
  float vec[MaxLights][3] = {}, diff[MaxLights][3] = {}, spec[MaxLights][3] = {};
  for (const auto& light : vtkBCCVolumeMapperHelper::CollectLights(renderer, frame.WorldToData))
  {
    if (count == MaxLights)
    {
      break;
    }
    positional[count] = light.Positional ? 1 : 0;
    for (int c = 0; c < 3; ++c)
    {
      vec[count][c] = static_cast<float>(light.Vector[c]);
      diff[count][c] = static_cast<float>(light.Diffuse[c]);
      spec[count][c] = static_cast<float>(light.Specular[c]);
    }
    ++count;
  }
  program->SetUniformi("lightCount", count);
  program->SetUniform1iv("lightPositional", MaxLights, positional);
  program->SetUniform3fv("lightVector", MaxLights, vec);
  program->SetUniform3fv("lightDiffuse", MaxLights, diff);
  program->SetUniform3fv("lightSpecular", MaxLights, spec);
  program->SetUniformf("ambient", static_cast<float>(property->GetAmbient(0)));
  program->SetUniformf("diffuse", static_cast<float>(property->GetDiffuse(0)));
  program->SetUniformf("specular", static_cast<float>(property->GetSpecular(0)));
  program->SetUniformf("specularPower", static_cast<float>(property->GetSpecularPower(0)));
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingGL::DeactivateTextures()
{
  for (vtkTextureObject* texture : this->Active)
  {
    texture->Deactivate();
  }
  this->Active.clear();
  if (this->StackUnit >= 0)
  {
    this->Context->GetState()->vtkglActiveTexture(GL_TEXTURE0 + this->StackUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    this->Context->GetTextureUnitManager()->Free(this->StackUnit);
    this->StackUnit = -1;
  }
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingGL::ReadyFramebuffer(int width, int height)
{
  if (this->FramebufferFailed || width <= 0 || height <= 0)
  {
    return false;
  }
  if (!this->Framebuffer)
  {
    this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
    this->Framebuffer->SetContext(this->Context);
  }
  if (this->FramebufferSize[0] != width || this->FramebufferSize[1] != height)
  {
    // Attachment 0: the composite (the scene's colour first); 1: the
    // MIP / MinIP / additive accumulation.
    vtkOpenGLState* state = this->Context->GetState();
    state->PushFramebufferBindings();
    const int depthBits = this->Context->GetDepthBufferSize();
    if (this->Framebuffer->PopulateFramebuffer(
          width, height, true, 2, VTK_FLOAT, true, depthBits > 0 ? depthBits : 24, 0))
    {
      this->FramebufferSize[0] = width;
      this->FramebufferSize[1] = height;
    }
    else
    {
      this->FramebufferFailed = true;
    }
    state->PopFramebufferBindings();
  }
  return !this->FramebufferFailed;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingGL::Resolve(vtkObject* caller, int blend)
{
  std::string resolve = vtkBCCTextureSlicingResolveFS;
  vtkShaderProgram::Substitute(resolve, "//VTK::BCCSlicingDefines::Dec",
    std::string(blend == 6 ? "#extension GL_EXT_shader_framebuffer_fetch : require\n" : "") +
      "#define BCC_BLEND " + std::to_string(blend) + "\n");
  vtkShaderProgram* resolver = this->Context->GetShaderCache()->ReadyShaderProgram(
    vtkBCCTextureSlicingVS, resolve.c_str(), "");
  if (!resolver)
  {
    vtkErrorWithObjectMacro(caller, "Cannot compile the resolve shader.");
    return;
  }
  if (!this->QuadVBO)
  {
    this->QuadVBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->QuadVBO->GenerateBuffer(vtkOpenGLBufferObject::ArrayBuffer);
    this->QuadVAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
    const std::vector<float> quad = { -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0 };
    this->QuadVBO->Upload(quad, vtkOpenGLBufferObject::ArrayBuffer);
  }
  this->QuadVAO->ShaderProgramChanged();
  this->QuadVAO->Bind();
  this->QuadVAO->AddAttributeArray(
    resolver, this->QuadVBO, "vertexData", 0, 3 * sizeof(float), VTK_FLOAT, 3, false);
  vtkNew<vtkMatrix4x4> toClip; // the quad is in clip coordinates
  if (blend >= 5)
  {
    // At the near end of the depth range (GL's column order: clip z = -(1 - 1e-6) w), so that
    // the depth test rejects the pixels that ended before it is shaded.
    toClip->SetElement(2, 2, 0.0);
    toClip->SetElement(3, 2, -(1.0 - 1e-6));
  }
  resolver->SetUniformMatrix("dataToClip", toClip);
  if (blend == 6)
  {
    // The accumulation buffer is the draw buffer, read by the shader (no texture).
    resolver->SetUniformf("terminationOpacity", static_cast<float>(TerminationOpacity));
    glDrawArrays(GL_TRIANGLES, 0, 6);
    this->QuadVAO->Release();
    return;
  }
  vtkTextureObject* accumulation = this->Framebuffer->GetColorAttachmentAsTextureObject(1);
  accumulation->Activate();
  resolver->SetUniformi("accumulation", accumulation->GetTextureUnit());
  // Blend 0 and 5 run between slices: the transfer function stays on the slices' unit.
  const bool classify = blend >= 1 && blend <= 3;
  if (classify)
  {
    this->TFTexture->Activate();
    resolver->SetUniformi("transferFunction", this->TFTexture->GetTextureUnit());
  }
  if (blend == 5)
  {
    resolver->SetUniformf("terminationOpacity", static_cast<float>(TerminationOpacity));
  }
  glDrawArrays(GL_TRIANGLES, 0, 6);
  if (classify)
  {
    this->TFTexture->Deactivate();
  }
  accumulation->Deactivate();
  this->QuadVAO->Release();
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingGL::Composite(vtkObject* caller, vtkRenderer* renderer,
  vtkShaderProgram* program, const Frame& frame, std::size_t vertexCount)
{
  vtkOpenGLState* state = this->Context->GetState();
  const bool accumulate = frame.Blend >= 1 && frame.Blend <= 3;
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglViewport viewport(state);
  vtkOpenGLState::ScopedglClearColor clearColour(state);
  vtkOpenGLState::ScopedglEnableDisable blendEnable(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cullFace(state, GL_CULL_FACE);
  int width = 0, height = 0, x0 = 0, y0 = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  const bool useFramebuffer = this->ReadyFramebuffer(width, height);
  if (!useFramebuffer && accumulate)
  {
    vtkErrorWithObjectMacro(
      caller, "MIP, MinIP and additive blending need a floating-point framebuffer.");
    this->DeactivateTextures();
    return;
  }
  // The scene's colour and depth into the float framebuffer, so that opaque
  // geometry hides the volume (the window itself when there is none).
  bool depthCopied = false;
  if (useFramebuffer)
  {
    state->PushFramebufferBindings();
    this->Framebuffer->Bind(vtkOpenGLFramebufferObject::GetDrawMode());
    this->Framebuffer->ActivateDrawBuffer(0);
    state->vtkglBlitFramebuffer(
      x0, y0, x0 + width, y0 + height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    state->vtkglViewport(0, 0, width, height);
    while (glGetError() != GL_NO_ERROR)
    {
    }
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglBlitFramebuffer(
      x0, y0, x0 + width, y0 + height, 0, 0, width, height, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    depthCopied = glGetError() == GL_NO_ERROR;
    this->Context->GetShaderCache()->ReadyShaderProgram(program);
  }
  // In the framebuffer, nothing reaches beyond the box's rectangle on the screen: the slices
  // and the full-viewport passes between and after them (Resolve) stay inside it.
  vtkOpenGLState::ScopedglScissor scissorBox(state);
  vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
  if (useFramebuffer)
  {
    const std::array<int, 4> r = ScreenRectangle(frame, width, height);
    state->vtkglScissor(r[0], r[1], r[2], r[3]);
    state->vtkglEnable(GL_SCISSOR_TEST);
  }
  state->vtkglEnable(GL_BLEND);
  state->vtkglDepthMask(GL_FALSE);
  if (!useFramebuffer || depthCopied)
  {
    state->vtkglEnable(GL_DEPTH_TEST);
  }
  else
  {
    state->vtkglDisable(GL_DEPTH_TEST);
  }
  state->vtkglDisable(GL_CULL_FACE);
  // Front to back into the accumulation buffer (cleared), with early ray termination: this
  // needs the depth buffer (the scene's copied into the framebuffer).
  const bool frontToBack = !accumulate && !frame.SliceStarts.empty() && useFramebuffer && depthCopied;
  this->LastFetchTermination = frontToBack && frame.FetchTermination && this->FramebufferFetch;
  if (frontToBack)
  {
    this->Framebuffer->ActivateDrawBuffer(1);
    state->vtkglClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    state->vtkglBlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    const std::size_t slices = frame.SliceStarts.size();
    int slabs = frame.Slabs;
    std::size_t slabsDrawn = 0, nextTest = TerminationInterval;
    for (std::size_t done = 0; done < slices; ++done)
    {
      const std::size_t s = slices - 1 - done; // the vertices come back to front
      const std::size_t first = frame.SliceStarts[s];
      const std::size_t end = s + 1 < slices ? frame.SliceStarts[s + 1] : vertexCount;
      if (slabsDrawn >= nextTest)
      {
        nextTest = slabsDrawn + TerminationInterval;
        // The pixels that are opaque by now take no more fragments (the near depth there).
        vtkOpenGLState::ScopedglColorMask colourMask(state);
        vtkOpenGLState::ScopedglDepthFunc depthFunction(state);
        state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        state->vtkglDepthFunc(GL_LESS);
        state->vtkglDepthMask(GL_TRUE);
        if (this->LastFetchTermination)
        {
          this->Resolve(caller, 6);
        }
        else
        {
          this->Framebuffer->ActivateDrawBuffer(0);
          this->Resolve(caller, 5);
          this->Framebuffer->ActivateDrawBuffer(1);
        }
        state->vtkglDepthMask(GL_FALSE);
        this->Context->GetShaderCache()->ReadyShaderProgram(program);
      }
      if (end > first)
      {
        if (frame.SlabsAt(first) != slabs)
        {
          slabs = frame.SlabsAt(first);
          program->SetUniformi("bccSlabs", slabs);
        }
        this->VAO->Bind();
        glDrawArrays(GL_TRIANGLES, static_cast<GLint>(first), static_cast<GLsizei>(end - first));
        this->VAO->Release();
      }
      slabsDrawn += static_cast<std::size_t>(frame.SlabsAt(first));
    }
    this->DeactivateTextures();
    // The composite over the scene.
    this->Framebuffer->ActivateDrawBuffer(0);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    this->Resolve(caller, 0);
  }
  else if (accumulate)
  {
    // The extremum (GL_MAX / GL_MIN) or the sum of the scalar, classified by Resolve().
    this->Framebuffer->ActivateDrawBuffer(1);
    const float clear = frame.Blend == 1 ? -1e30f : (frame.Blend == 2 ? 1e30f : 0.0f);
    state->vtkglClearColor(clear, frame.Blend == 2 ? 1.0f : 0.0f, 0.0f, 0.0f);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE, GL_ONE, GL_ONE);
    state->vtkglBlendEquation(
      frame.Blend == 1 ? GL_MAX : (frame.Blend == 2 ? GL_MIN : GL_FUNC_ADD));
  }
  else
  {
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
  if (!frontToBack)
  {
    // Back to front: the farthest group first, then the others (their slabs per fragment).
    const std::size_t groups = std::min(frame.GroupsBegin, vertexCount);
    this->VAO->Bind();
    if (groups > 0)
    {
      program->SetUniformi("bccSlabs", frame.FirstGroupSlabs);
      glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(groups));
    }
    if (groups < vertexCount)
    {
      program->SetUniformi("bccSlabs", frame.Slabs);
      glDrawArrays(GL_TRIANGLES, static_cast<GLint>(groups), static_cast<GLsizei>(vertexCount - groups));
    }
    this->VAO->Release();
    this->DeactivateTextures();
  }
  if (accumulate)
  {
    state->vtkglBlendEquation(GL_FUNC_ADD);
    this->Framebuffer->ActivateDrawBuffer(0);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    this->Resolve(caller, frame.Blend);
  }
  if (useFramebuffer)
  {
    state->vtkglDisable(GL_SCISSOR_TEST); // the blit copies the whole tile back
    this->Framebuffer->ActivateDrawBuffer(0);
    this->Framebuffer->Bind(vtkOpenGLFramebufferObject::GetReadMode());
    this->Framebuffer->ActivateReadBuffer(0);
    state->PopDrawFramebufferBinding();
    state->vtkglBlitFramebuffer(
      0, 0, width, height, x0, y0, x0 + width, y0 + height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    state->PopReadFramebufferBinding();
  }
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingGL::Draw(vtkObject* caller, vtkRenderer* renderer,
  vtkVolumeProperty* property, const Samples& samples, const Frame& frame,
  const std::vector<float>& vertices)
{
  this->LastFetchTermination = false;
  vtkShaderProgram* program = this->ReadyProgram(caller, frame, vertices);
  if (!program)
  {
    return;
  }
  this->SetUniforms(program, renderer, property, samples, frame);
  this->Composite(caller, renderer, program, frame, vertices.size() / 3);
}
