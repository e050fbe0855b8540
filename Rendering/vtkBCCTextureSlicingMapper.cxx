#include "vtkBCCTextureSlicingMapper.h"

#include "vtkBCCGraphicsReleaseHook.h"

#include "bccPreIntegration.h"
#include "vtkBCCGradientFilter.h"
#include "vtkBCCGLSLReconstruction.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCVolumeMapperHelper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkTextureUnitManager.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include "vtkBCCLatticeSampling.h"
#include "vtkFloatArray.h"
#include "vtkBCCLatticeUniforms.h"
#include "vtkBCCTextureSlicingFS.h"
#include "vtkBCCTextureSlicingResolveFS.h"
#include "vtkBCCTextureSlicingVS.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBCCTextureSlicingMapper);

namespace
{
constexpr int TransferFunctionBins = 1024;
constexpr int PreIntegrationScalars = 256;
constexpr int PreIntegrationLengths = 8;
constexpr int MaxSlices = 16384;
constexpr int MaxLights = 8;

/** What a volume texture holds. */
enum class Content
{
  None,
  Scalar,       // 1 component: the scalar
  Coefficients, // 1: the quintic box spline's prefiltered coefficients
  TwoLatticeCoefficients, // 1: the two-lattice cubic B-spline's (vtkBCCGLSLReconstruction layout)
  ScalarGradient, // 4: scalar, gradient (data units)
  Classified    // 4: associated colour and opacity per unit distance
};

/** A fresh, increasing modification time. */
vtkMTimeType Stamp()
{
  vtkTimeStamp stamp;
  stamp.Modified();
  return stamp.GetMTime();
}

int ComponentsOf(Content c)
{
  return c == Content::Scalar || c == Content::Coefficients ||
      c == Content::TwoLatticeCoefficients
    ? 1
    : 4;
}

/**
 * A 3D texture of the samples: the storage itself (Axes (0, 1, 2)), or a BCC
 * lattice re-laid so that its z-interleaved storage runs along data axis
 * Axes[2] (thesis 4.5: shear planes perpendicular to the principal view
 * axis). Texture axis t reads data axis Axes[t]; Origin and Spacing are the
 * re-laid lattice's (eq. 1.9 with first parity 0).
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
};

/** One 2D stack: a GL 2D texture array of the planes of one axis family. */
struct Stack
{
  unsigned int Texture = 0;
  Content Held = Content::None;
  vtkMTimeType Time = 0; // of the CPU data it was built from
  int Layers = 0, Width = 0, Height = 0;
  double Bytes = 0.0;
  // Geometry, see the fragment shader's stack uniforms.
  int PlaneAxes[2] = { 0, 1 };
  double PlaneOrigin = 0.0, PlaneSpacing = 1.0;
  int ParityBase = 0;
  float Scale[2] = { 1, 1 };
  float Offset[2][2] = { { 0, 0 }, { 0, 0 } };
};
}

/** Lattice, CPU copies of the data, and the OpenGL resources. */
class vtkBCCTextureSlicingMapper::vtkInternals
{
public:
  explicit vtkInternals(vtkVolumeMapper* mapper)
    : Helper(mapper)
  {
    // The window frees everything (in its context) when it releases its
    // resources, also while another mapper is on the volume.
    this->ReleaseHook->OnRelease = [this](vtkWindow* window) { this->Release(window); };
  }

  ~vtkInternals() { this->ReleaseHook->OnRelease = nullptr; }

  vtkBCCVolumeMapperHelper Helper;

  // ---- the input as last analysed
  vtkImageData* Input = nullptr;
  vtkDataArray* Scalars = nullptr;
  vtkMTimeType InputTime = 0, ScalarsTime = 0;
  vtkMTimeType DataTime = 0; // bumped when the CPU data below change
  bool StacksStale = false;  // the resident stacks hold older data: freed at the next frame
  bool IsBCC = false;
  int Dims[3] = { 0, 0, 0 };
  int K0 = 0;                       // parity of the first plane
  double First[3] = { 0, 0, 0 };    // position of sample (0, 0, 0)
  double Spacing[3] = { 1, 1, 1 };
  double Bounds[6] = { 0, 1, 0, 1, 0, 1 };
  double EquivalentSpacing = 1.0; // default slice spacing
  double Range[2] = { 0, 1 };
  bool HasFinite = false;
  std::vector<float> Values;    // one per sample, VTK point order
  bool ByteScalars = false;     // uint8 samples: the scalar texture is GL_R8 (1 byte each)
  std::vector<float> Gradients; // three per sample (when built)
  std::string GradientKey;      // what Gradients were built from
  vtkMTimeType GradientTime = 0;
  std::vector<float> Classified;
  std::vector<float> Coefficients; // quintic box spline (built on first use)
  std::vector<float> TwoLattice;   // two-lattice cubic B-spline (built on first use)
  int TwoLatticeDims[3] = { 0, 0, 0 };
  std::string ClassifiedKey;
  vtkMTimeType ClassifiedTime = 0;

  // ---- transfer function samples
  std::string TFKey;
  std::vector<float> TF; // RGBA per bin
  vtkMTimeType TFTime = 0;
  bcc::PreIntegrationTable PreIntegration;
  std::string PreIntegrationKey;
  vtkMTimeType PreIntegrationTime = 0;

  // ---- OpenGL
  vtkOpenGLRenderWindow* Context = nullptr; // reset when the window releases (ReleaseHook)
  vtkNew<vtkBCCGraphicsReleaseHook> ReleaseHook;
  Volume3D Volumes[3]; // [2]: the storage; [0], [1]: re-laid along x, y (ShearAlongView)
  Stack Stacks[3];
  vtkSmartPointer<vtkTextureObject> TFTexture;
  vtkMTimeType TFUploaded = 0;
  vtkSmartPointer<vtkTextureObject> PreIntegrationTexture;
  vtkMTimeType PreIntegrationUploaded = 0;
  vtkSmartPointer<vtkOpenGLBufferObject> VBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
  vtkSmartPointer<vtkOpenGLBufferObject> QuadVBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> QuadVAO;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  int FramebufferSize[2] = { 0, 0 };
  bool FramebufferFailed = false;

  // ---- the last frame
  int LastSlices = 0;
  double LastSpacing = 0.0;
  int LastAxis = -1;
  int LastShearAxis = -1;
  double LastTime = 0.0;

  std::vector<float> Vertices;

  void UseContext(vtkOpenGLRenderWindow* window)
  {
    if (this->Context != window)
    {
      // The old context's objects are freed in the old context.
      this->Release(this->Context);
      window->MakeCurrent();
      this->ReleaseHook->Watch(window);
      this->Context = window;
    }
  }

  void Release(vtkWindow* window)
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
    for (auto* t : { this->TFTexture.Get(), this->PreIntegrationTexture.Get() })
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
    this->TFTexture = this->PreIntegrationTexture = nullptr;
    this->TFUploaded = this->PreIntegrationUploaded = 0;
    this->VBO = this->QuadVBO = nullptr;
    this->VAO = this->QuadVAO = nullptr;
    this->Framebuffer = nullptr;
    this->FramebufferSize[0] = this->FramebufferSize[1] = 0;
    this->FramebufferFailed = false;
    this->Context = nullptr;
  }

  double ResidentBytes() const
  {
    double bytes = 0.0;
    for (const Volume3D& v : this->Volumes)
    {
      if (v.Texture && v.Held != Content::None)
      {
        bytes += (this->IsByte(v.Held) ? 1.0 : 4.0) * ComponentsOf(v.Held) * v.Dims[0] *
          static_cast<double>(v.Dims[1]) * v.Dims[2];
      }
    }
    for (const Stack& s : this->Stacks)
    {
      bytes += s.Texture ? s.Bytes : 0.0;
    }
    return bytes;
  }

  /** What one frame draws: the choices and the view, in data coordinates. */
  struct Frame
  {
    bool BCC = false, Nearest = false, Shade = false, GradientTexture = false;
    bool Perspective = false;
    int Scheme = 0, GLSLScheme = 0;
    int Blend = 0;   // BCC_BLEND: 0 composite, 1 max, 2 min, 3 additive, 4 iso-surface
    int Shading = 0; // BCC_SHADING: 0 none, 1 Phong, 2 tone
    Content Texture = Content::Scalar;
    vtkNew<vtkMatrix4x4> DataToClipGL, WorldToData;
    double Eye[4] = { 0, 0, 0, 1 };   // camera position
    double Ray[3] = { 0, 0, -1 };     // orthographic ray direction
    double Normal[3] = { 0, 0, -1 };  // view-aligned slice normal, away from the viewer
    double SliceNormal[3] = { 0, 0, -1 };
    int StackAxis = 2;
    int VolumeAxis = 2; // 3D: the Volumes[] entry drawn
    double Spacing = 1.0, UnitDistance = 1.0, MaxLength = 1.0;
  };

  // ---- the steps of Render(), in order
  /** The frame's choices; an error text for a refusal (empty when it can be drawn). */
  std::string Choose(vtkBCCTextureSlicingMapper* self, vtkImageData* image, vtkDataArray* scalars,
    vtkVolumeProperty* property, Frame& frame);
  /** CPU copies and tables; -1 after an error, 0 when there is nothing to draw. */
  int Prepare(vtkBCCTextureSlicingMapper* self, vtkImageData* image, vtkDataArray* scalars,
    vtkVolumeProperty* property, Frame& frame);
  /** Matrices, camera and directions in data coordinates; false without an OpenGL camera. */
  bool SetUpView(vtkRenderer* renderer, vtkVolume* volume, Frame& frame);
  /** The slice polygons back to front (3D: view-aligned; 2D: the principal stack's planes). */
  bool Slices3D(vtkBCCTextureSlicingMapper* self, Frame& frame);
  bool Slices2D(vtkBCCTextureSlicingMapper* self, Frame& frame);
  /** The transfer-function texture and, when asked, the pre-integration table. */
  bool UploadTables(vtkBCCTextureSlicingMapper* self, bool preIntegration, Frame& frame);
  /** The program variant of the frame, with the slice vertices bound. */
  vtkShaderProgram* ReadyProgram(vtkBCCTextureSlicingMapper* self, const Frame& frame);
  /** Uniforms, and the textures activated (until DeactivateTextures()). */
  void SetUniforms(vtkBCCTextureSlicingMapper* self, vtkShaderProgram* program,
    vtkRenderer* renderer, vtkVolumeProperty* property, const Frame& frame);
  void DeactivateTextures();
  /** The float framebuffer of the renderer's tile (made or resized); false without one. */
  bool ReadyFramebuffer(int width, int height);
  /** Draws the slices blended over the scene (and resolves MIP / MinIP / additive). */
  void Composite(vtkBCCTextureSlicingMapper* self, vtkRenderer* renderer,
    vtkShaderProgram* program, const Frame& frame);
  /** Classifies the accumulation buffer over the composite (MIP / MinIP / additive). */
  void Resolve(vtkBCCTextureSlicingMapper* self, int blend);
  /** Frees the stacks built from older data. */
  void DropStaleStacks()
  {
    if (!this->StacksStale)
    {
      return;
    }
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
    this->StacksStale = false;
  }
  std::vector<vtkTextureObject*> Active; // activated by SetUniforms
  int StackUnit = -1;                    // texture unit of the stack (2D mode)

  bool Analyse(vtkImageData* image, vtkDataArray* scalars);
  void BuildGradients(vtkImageData* image, const char* arrayName);
  void SampleTransferFunction(vtkVolumeProperty* property);
  void Classify();
  bool BuildCoefficients(vtkImageData* image);
  bool BuildTwoLattice(vtkImageData* image);
  const std::vector<float>& Data(Content content, std::vector<float>& scratch) const;
  /** True when `content` is uploaded as normalised bytes (uint8 scalars). */
  bool IsByte(Content content) const { return content == Content::Scalar && this->ByteScalars; }
  bool UploadVolume(int axis, Content content, bool linear);
  bool UploadStack(int axis, Content content, bool linear);
};

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::Analyse(vtkImageData* image, vtkDataArray* scalars)
{
  vtkBCCVolumeMapperHelper::Lattice lattice = vtkBCCVolumeMapperHelper::GetLattice(image);
  this->IsBCC = lattice.IsBCC;
  this->K0 = lattice.FirstPlaneParity;
  image->GetDimensions(this->Dims);
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  const int* extent = image->GetExtent();
  for (int a = 0; a < 3; ++a)
  {
    this->Spacing[a] = spacing[a];
    this->First[a] = origin[a] + extent[2 * a] * spacing[a];
  }
  vtkBCCVolumeMapperHelper::GetSampleBounds(image, this->Bounds);
  this->EquivalentSpacing = std::min({ lattice.EquivalentCartesianSpacing[0],
    lattice.EquivalentCartesianSpacing[1], lattice.EquivalentCartesianSpacing[2] });
  const vtkIdType n = scalars->GetNumberOfTuples();
  if (n != image->GetNumberOfPoints())
  {
    return false;
  }
  this->Values.resize(static_cast<std::size_t>(n));
  for (vtkIdType id = 0; id < n; ++id)
  {
    this->Values[id] = static_cast<float>(scalars->GetComponent(id, 0));
  }
  this->ByteScalars = scalars->GetDataType() == VTK_UNSIGNED_CHAR;
  this->HasFinite = vtkBCCVolumeMapperHelper::GetFiniteRange(scalars, 0, this->Range);
  if (this->HasFinite && !(this->Range[1] > this->Range[0]))
  {
    this->Range[1] = this->Range[0] + 1.0;
  }
  this->Gradients.clear();
  this->GradientKey.clear();
  this->ClassifiedKey.clear();
  this->Coefficients.clear();
  this->TwoLattice.clear();
  this->DataTime = Stamp();
  this->StacksStale = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::BuildGradients(vtkImageData* image, const char* arrayName)
{
  const std::string key = arrayName && *arrayName ? std::string("array:") + arrayName : "estimated";
  if (key == this->GradientKey && !this->Gradients.empty())
  {
    return;
  }
  const std::size_t n = this->Values.size();
  this->Gradients.assign(3 * n, 0.0f);
  vtkDataArray* given = arrayName && *arrayName ? image->GetPointData()->GetArray(arrayName) : nullptr;
  vtkSmartPointer<vtkDataArray> estimated;
  if (given && given->GetNumberOfComponents() == 3 &&
    static_cast<std::size_t>(given->GetNumberOfTuples()) == n)
  {
    estimated = given;
  }
  else
  {
    estimated = vtkBCCVolumeMapperHelper::EstimateGradients(
      image, this->Scalars, vtkBCCGradientFilter::CENTRAL_DIFFERENCES_3);
  }
  if (estimated)
  {
    for (std::size_t id = 0; id < n; ++id)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->Gradients[3 * id + c] = static_cast<float>(estimated->GetComponent(id, c));
      }
    }
  }
  this->GradientKey = key;
  this->GradientTime = Stamp();
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::SampleTransferFunction(vtkVolumeProperty* property)
{
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  vtkColorTransferFunction* colour = property->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* grey =
    property->GetColorChannels(0) == 1 ? property->GetGrayTransferFunction(0) : nullptr;
  std::ostringstream key;
  key.precision(17);
  key << opacity << ":" << (opacity ? opacity->GetMTime() : 0) << ":" << colour << ":"
      << (colour ? colour->GetMTime() : 0) << ":" << grey << ":" << (grey ? grey->GetMTime() : 0)
      << ":" << this->Range[0] << ":" << this->Range[1] << ":"
      << property->GetScalarOpacityUnitDistance(0);
  if (key.str() == this->TFKey)
  {
    return;
  }
  this->TFKey = key.str();
  const int bins = TransferFunctionBins;
  this->TF.assign(4 * bins, 0.0f);
  for (int b = 0; b < bins; ++b)
  {
    const double s = this->Range[0] + (this->Range[1] - this->Range[0]) * b / (bins - 1.0);
    double rgb[3] = { 1.0, 1.0, 1.0 };
    if (grey)
    {
      rgb[0] = rgb[1] = rgb[2] = grey->GetValue(s);
    }
    else if (colour)
    {
      colour->GetColor(s, rgb);
    }
    for (int c = 0; c < 3; ++c)
    {
      this->TF[4 * b + c] = static_cast<float>(std::min(1.0, std::max(0.0, rgb[c])));
    }
    const double alpha = opacity ? opacity->GetValue(s) : 1.0;
    this->TF[4 * b + 3] = static_cast<float>(std::min(1.0, std::max(0.0, alpha)));
  }
  this->TFTime = Stamp();
  this->ClassifiedKey.clear();
  this->PreIntegrationKey.clear();
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::Classify()
{
  if (this->ClassifiedKey == this->TFKey && !this->Classified.empty())
  {
    return;
  }
  const std::size_t n = this->Values.size();
  this->Classified.assign(4 * n, 0.0f);
  const int bins = TransferFunctionBins;
  const double scale = (bins - 1.0) / (this->Range[1] - this->Range[0]);
  for (std::size_t id = 0; id < n; ++id)
  {
    const double s = this->Values[id];
    if (!std::isfinite(s))
    {
      continue; // empty
    }
    const double x = std::min<double>(bins - 1, std::max(0.0, (s - this->Range[0]) * scale));
    const int b0 = std::min(bins - 2, static_cast<int>(x));
    const double f = x - b0;
    float rgba[4];
    for (int c = 0; c < 4; ++c)
    {
      rgba[c] = static_cast<float>((1.0 - f) * this->TF[4 * b0 + c] + f * this->TF[4 * (b0 + 1) + c]);
    }
    for (int c = 0; c < 3; ++c)
    {
      this->Classified[4 * id + c] = rgba[c] * rgba[3];
    }
    this->Classified[4 * id + 3] = rgba[3];
  }
  this->ClassifiedKey = this->TFKey;
  this->ClassifiedTime = Stamp();
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::BuildCoefficients(vtkImageData* image)
{
  if (!this->Coefficients.empty())
  {
    return true;
  }
  vtkNew<vtkFloatArray> coefficients;
  if (!vtkBCCGLSLReconstruction::BoxSplineCoefficients(image, this->Scalars, coefficients) ||
    static_cast<std::size_t>(coefficients->GetNumberOfTuples()) != this->Values.size())
  {
    return false;
  }
  this->Coefficients.assign(coefficients->GetPointer(0),
    coefficients->GetPointer(0) + this->Values.size());
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::BuildTwoLattice(vtkImageData* image)
{
  if (!this->TwoLattice.empty())
  {
    return true;
  }
  vtkNew<vtkFloatArray> texels;
  if (!vtkBCCGLSLReconstruction::TwoLatticeCoefficients(
        image, this->Scalars, texels, this->TwoLatticeDims))
  {
    return false;
  }
  this->TwoLattice.assign(
    texels->GetPointer(0), texels->GetPointer(0) + texels->GetNumberOfTuples());
  return true;
}

//------------------------------------------------------------------------------
const std::vector<float>& vtkBCCTextureSlicingMapper::vtkInternals::Data(
  Content content, std::vector<float>& scratch) const
{
  if (content == Content::Scalar)
  {
    return this->Values;
  }
  if (content == Content::Classified)
  {
    return this->Classified;
  }
  if (content == Content::Coefficients)
  {
    return this->Coefficients;
  }
  if (content == Content::TwoLatticeCoefficients)
  {
    return this->TwoLattice;
  }
  const std::size_t n = this->Values.size();
  scratch.resize(4 * n);
  for (std::size_t id = 0; id < n; ++id)
  {
    scratch[4 * id] = this->Values[id];
    for (int c = 0; c < 3; ++c)
    {
      scratch[4 * id + 1 + c] = this->Gradients[3 * id + c];
    }
  }
  return scratch;
}

namespace
{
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
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::UploadVolume(int axis, Content content, bool linear)
{
  vtkMTimeType time = this->DataTime;
  if (content == Content::Classified)
  {
    time = std::max(time, this->ClassifiedTime);
  }
  if (content == Content::ScalarGradient)
  {
    time = std::max(time, this->GradientTime);
  }
  Volume3D& v = this->Volumes[axis];
  if (!v.Texture)
  {
    v.Texture = vtkSmartPointer<vtkTextureObject>::New();
    v.Texture->SetContext(this->Context);
  }
  const int components = ComponentsOf(content);
  SetUpTexture(v.Texture, components, linear, this->IsByte(content));
  if (v.Held == content && v.Time >= time)
  {
    return true;
  }
  std::vector<float> scratch;
  const std::vector<float>& data = this->Data(content, scratch);
  const int nx = this->Dims[0], ny = this->Dims[1], nz = this->Dims[2], k0 = this->K0;
  std::vector<float> relaid;
  const float* texels = data.data();
  if (axis == 2)
  {
    std::copy_n(this->Dims, 3, v.Dims);
    for (int t = 0; t < 3; ++t)
    {
      v.Axes[t] = t;
      v.Origin[t] = this->First[t];
      v.Spacing[t] = this->Spacing[t];
    }
    v.FirstParity = this->IsBCC ? k0 : 0;
    if (content == Content::TwoLatticeCoefficients)
    {
      // Two stacked sub-lattice grids over the same lattice (the shader's layout).
      std::copy_n(this->TwoLatticeDims, 3, v.Dims);
    }
  }
  else
  {
    // The planes X (spacing s_a / 2) of the axis family become the storage
    // planes; plane X of parity q holds the samples of the absolute planes
    // k = q + 2 m (rows m, spacing 2 sz from the even plane below the first)
    // and the columns along the other horizontal axis b, shifted by q / 2:
    // the z-interleaved storage of eq. 1.9 with first parity 0. Rows without
    // a plane of that parity repeat the nearest one (clamp to edge).
    const int b = 1 - axis;
    const int na = this->Dims[axis], nb = this->Dims[b];
    const int rows = (k0 + nz - 1) / 2 + 1;
    v.Dims[0] = nb;
    v.Dims[1] = rows;
    v.Dims[2] = 2 * na;
    v.Axes[0] = b;
    v.Axes[1] = 2;
    v.Axes[2] = axis;
    v.Origin[0] = this->First[b];
    v.Origin[1] = this->First[2] - k0 * this->Spacing[2];
    v.Origin[2] = this->First[axis];
    v.Spacing[0] = this->Spacing[b];
    v.Spacing[1] = 2.0 * this->Spacing[2];
    v.Spacing[2] = 0.5 * this->Spacing[axis];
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
          const float* in = &data[components * (i + static_cast<std::size_t>(nx) * (j + static_cast<std::size_t>(ny) * k))];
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
    texels = relaid.data();
  }
  // uint8 scalars are uploaded as they are (GL_R8, 1 byte per texel; the
  // shader's scalarShift / scalarScale undo the normalisation).
  std::vector<unsigned char> bytes;
  if (this->IsByte(content))
  {
    bytes.assign(texels, texels + static_cast<std::size_t>(v.Dims[0]) * v.Dims[1] * v.Dims[2]);
  }
  if (!(bytes.empty()
          ? v.Texture->Create3DFromRaw(v.Dims[0], v.Dims[1], v.Dims[2], components, VTK_FLOAT,
              const_cast<float*>(texels))
          : v.Texture->Create3DFromRaw(
              v.Dims[0], v.Dims[1], v.Dims[2], 1, VTK_UNSIGNED_CHAR, bytes.data())))
  {
    v.Held = Content::None;
    return false;
  }
  v.Held = content;
  v.Time = time;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::UploadStack(int axis, Content content, bool linear)
{
  Stack& s = this->Stacks[axis];
  vtkMTimeType time = this->DataTime;
  if (content == Content::Classified)
  {
    time = std::max(time, this->ClassifiedTime);
  }
  if (content == Content::ScalarGradient)
  {
    time = std::max(time, this->GradientTime);
  }
  const int nx = this->Dims[0], ny = this->Dims[1], nz = this->Dims[2];
  const int k0 = this->K0;
  const double* sp = this->Spacing;
  const double* f = this->First;
  // Geometry (class doc): on BCC the x and y families hold 2 n planes of
  // ceil(nz / 2) rows (only the planes k of one parity), the z family the
  // storage planes; the odd planes' half shift goes into the offsets.
  if (axis == 2)
  {
    s.PlaneAxes[0] = 0;
    s.PlaneAxes[1] = 1;
    s.Layers = nz;
    s.Width = nx;
    s.Height = ny;
    s.PlaneOrigin = f[2];
    s.PlaneSpacing = sp[2];
    s.ParityBase = this->IsBCC ? k0 : 0;
    s.Scale[0] = static_cast<float>(1.0 / sp[0]);
    s.Scale[1] = static_cast<float>(1.0 / sp[1]);
    for (int p = 0; p < 2; ++p)
    {
      const double shift = this->IsBCC ? 0.5 * p : 0.0;
      s.Offset[p][0] = static_cast<float>(-f[0] / sp[0] - shift);
      s.Offset[p][1] = static_cast<float>(-f[1] / sp[1] - shift);
    }
  }
  else
  {
    const int b = 1 - axis; // the other in-plane axis (x for the y stack, y for the x stack)
    s.PlaneAxes[0] = b;
    s.PlaneAxes[1] = 2;
    s.Width = this->Dims[b];
    s.ParityBase = 0;
    s.Scale[0] = static_cast<float>(1.0 / sp[b]);
    if (this->IsBCC)
    {
      s.Layers = 2 * this->Dims[axis];
      s.Height = (nz + 1) / 2;
      s.PlaneOrigin = f[axis];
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
      s.Layers = this->Dims[axis];
      s.Height = nz;
      s.PlaneOrigin = f[axis];
      s.PlaneSpacing = sp[axis];
      s.Scale[1] = static_cast<float>(1.0 / sp[2]);
      for (int q = 0; q < 2; ++q)
      {
        s.Offset[q][0] = static_cast<float>(-f[b] / sp[b]);
        s.Offset[q][1] = static_cast<float>(-f[2] / sp[2]);
      }
    }
  }
  const int components = ComponentsOf(content);
  if (s.Texture && s.Held == content && s.Time >= time)
  {
    glBindTexture(GL_TEXTURE_2D_ARRAY, s.Texture);
    const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, filter);
    glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
    return true;
  }
  std::vector<float> scratch;
  const std::vector<float>& data = this->Data(content, scratch);
  const std::size_t layer = static_cast<std::size_t>(s.Width) * s.Height * components;
  std::vector<float> texels(layer * s.Layers);
  auto sample = [&](int i, int j, int k) {
    return &data[components * (i + static_cast<std::size_t>(nx) * (j + static_cast<std::size_t>(ny) * k))];
  };
  for (int l = 0; l < s.Layers; ++l)
  {
    float* out = &texels[layer * l];
    for (int t = 0; t < s.Height; ++t)
    {
      for (int u = 0; u < s.Width; ++u)
      {
        int i = 0, j = 0, k = 0;
        if (axis == 2)
        {
          i = u;
          j = t;
          k = l;
        }
        else
        {
          int plane = l, row = t;
          if (this->IsBCC)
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
          if (axis == 0)
          {
            i = plane;
            j = u;
          }
          else
          {
            j = plane;
            i = u;
          }
        }
        const float* v = sample(i, j, k);
        std::copy_n(v, components, out + components * (u + static_cast<std::size_t>(s.Width) * t));
      }
    }
  }
  if (!s.Texture)
  {
    glGenTextures(1, &s.Texture);
  }
  glBindTexture(GL_TEXTURE_2D_ARRAY, s.Texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  while (glGetError() != GL_NO_ERROR)
  {
  }
  const bool asBytes = this->IsByte(content);
  if (asBytes)
  {
    const std::vector<unsigned char> bytes(texels.begin(), texels.end());
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R8, s.Width, s.Height, s.Layers, 0, GL_RED,
      GL_UNSIGNED_BYTE, bytes.data());
  }
  else
  {
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, components == 1 ? GL_R32F : GL_RGBA32F, s.Width,
      s.Height, s.Layers, 0, components == 1 ? GL_RED : GL_RGBA, GL_FLOAT, texels.data());
  }
  const bool ok = glGetError() == GL_NO_ERROR;
  const GLint filter = linear ? GL_LINEAR : GL_NEAREST;
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  if (!ok)
  {
    glDeleteTextures(1, &s.Texture);
    s.Texture = 0;
    s.Held = Content::None;
    return false;
  }
  s.Held = content;
  s.Time = time;
  s.Bytes = (asBytes ? 1.0 : 4.0) * texels.size();
  return true;
}

//------------------------------------------------------------------------------
vtkBCCTextureSlicingMapper::vtkBCCTextureSlicingMapper()
  : Scheme(vtkBCCInterpolatorFactory::ALTERNATIVE_SHEARED_TRILINEAR)
  , Internals(new vtkInternals(this))
{
}

//------------------------------------------------------------------------------
vtkBCCTextureSlicingMapper::~vtkBCCTextureSlicingMapper()
{
  this->SetGradientArrayName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::IsSchemeSupported(int scheme)
{
  return vtkBCCGLSLReconstruction::IsSupported(scheme);
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::SetSchemeByName(const char* name)
{
  const int scheme = vtkBCCGLSLReconstruction::SchemeFromName(this, name);
  if (scheme >= 0)
  {
    this->SetScheme(scheme);
  }
  return scheme >= 0;
}

//------------------------------------------------------------------------------
const char* vtkBCCTextureSlicingMapper::GetSchemeName()
{
  return vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme);
}

//------------------------------------------------------------------------------
double* vtkBCCTextureSlicingMapper::GetBounds()
{
  return this->Internals->Helper.ComputeBounds(this->Bounds);
}

int vtkBCCTextureSlicingMapper::GetLastSliceCount()
{
  return this->Internals->LastSlices;
}
double vtkBCCTextureSlicingMapper::GetLastSliceSpacing()
{
  return this->Internals->LastSpacing;
}
int vtkBCCTextureSlicingMapper::GetLastStackAxis()
{
  return this->Internals->LastAxis;
}
int vtkBCCTextureSlicingMapper::GetLastShearAxis()
{
  return this->Internals->LastShearAxis;
}
double vtkBCCTextureSlicingMapper::GetLastRenderTime()
{
  return this->Internals->LastTime;
}
bool vtkBCCTextureSlicingMapper::GetStackResident(int axis)
{
  return axis >= 0 && axis < 3 && this->Internals->Stacks[axis].Texture != 0;
}
double vtkBCCTextureSlicingMapper::GetStackMemory(int axis)
{
  return this->GetStackResident(axis) ? this->Internals->Stacks[axis].Bytes : 0.0;
}
double vtkBCCTextureSlicingMapper::GetResidentTextureMemory()
{
  return this->Internals->ResidentBytes();
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->Release(window);
}

namespace
{
/** The polygon of plane n.x = t inside box b, counter-clockwise about n; fewer than 3 points: none. */
int ClipPlaneToBox(const double n[3], double t, const double b[6], double out[6][3])
{
  static const int corners[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 1, 1, 0 },
    { 0, 0, 1 }, { 1, 0, 1 }, { 0, 1, 1 }, { 1, 1, 1 } };
  static const int edges[12][2] = { { 0, 1 }, { 2, 3 }, { 4, 5 }, { 6, 7 }, { 0, 2 }, { 1, 3 },
    { 4, 6 }, { 5, 7 }, { 0, 4 }, { 1, 5 }, { 2, 6 }, { 3, 7 } };
  double p[8][3], d[8];
  for (int c = 0; c < 8; ++c)
  {
    for (int a = 0; a < 3; ++a)
    {
      p[c][a] = b[2 * a + corners[c][a]];
    }
    d[c] = vtkMath::Dot(n, p[c]) - t;
  }
  double pts[12][3];
  int count = 0;
  for (const auto& e : edges)
  {
    const double d0 = d[e[0]], d1 = d[e[1]];
    if ((d0 < 0.0) == (d1 < 0.0) || d0 == d1)
    {
      continue;
    }
    const double s = d0 / (d0 - d1);
    for (int a = 0; a < 3; ++a)
    {
      pts[count][a] = p[e[0]][a] + s * (p[e[1]][a] - p[e[0]][a]);
    }
    ++count;
  }
  if (count < 3)
  {
    return 0;
  }
  double centre[3] = { 0, 0, 0 };
  for (int i = 0; i < count; ++i)
  {
    for (int a = 0; a < 3; ++a)
    {
      centre[a] += pts[i][a] / count;
    }
  }
  double u[3], v[3];
  vtkMath::Perpendiculars(n, u, v, 0.0);
  std::array<std::pair<double, int>, 12> order;
  for (int i = 0; i < count; ++i)
  {
    const double r[3] = { pts[i][0] - centre[0], pts[i][1] - centre[1], pts[i][2] - centre[2] };
    order[i] = { std::atan2(vtkMath::Dot(r, v), vtkMath::Dot(r, u)), i };
  }
  std::sort(order.begin(), order.begin() + count);
  count = std::min(count, 6);
  for (int i = 0; i < count; ++i)
  {
    std::copy_n(pts[order[i].second], 3, out[i]);
  }
  return count;
}

/** A gradient opacity function that is not the constant 1 (the default one VTK creates on access). */
bool GradientOpacityActive(vtkVolumeProperty* property)
{
  if (property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D ||
    !property->HasGradientOpacity(0) || property->GetDisableGradientOpacity(0))
  {
    return false;
  }
  vtkPiecewiseFunction* f = property->GetStoredGradientOpacity(0);
  if (!f)
  {
    return false;
  }
  double node[4];
  for (int n = 0; n < f->GetSize(); ++n)
  {
    f->GetNodeValue(n, node);
    if (node[1] != 1.0)
    {
      return true;
    }
  }
  return false;
}

/** Appends the fan of a convex polygon as triangles. */
void AppendPolygon(std::vector<float>& vertices, const double p[][3], int count)
{
  for (int i = 1; i + 1 < count; ++i)
  {
    for (int v : { 0, i, i + 1 })
    {
      for (int a = 0; a < 3; ++a)
      {
        vertices.push_back(static_cast<float>(p[v][a]));
      }
    }
  }
}
}

//------------------------------------------------------------------------------
std::string vtkBCCTextureSlicingMapper::vtkInternals::Choose(vtkBCCTextureSlicingMapper* self,
  vtkImageData* image, vtkDataArray* scalars, vtkVolumeProperty* property, Frame& frame)
{
  frame.BCC = vtkBCCVolumeMapperHelper::IsBCC(image);
  frame.Nearest = property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION;
  frame.Scheme = frame.Nearest ? static_cast<int>(vtkBCCInterpolatorFactory::NEAREST) : self->Scheme;
  frame.GLSLScheme = vtkBCCGLSLReconstruction::SchemeNumber(frame.Scheme);
  const int blend = self->BlendMode;
  frame.Blend = blend == COMPOSITE_BLEND ? 0
    : blend == MAXIMUM_INTENSITY_BLEND   ? 1
    : blend == MINIMUM_INTENSITY_BLEND   ? 2
    : blend == ADDITIVE_BLEND            ? 3
    : blend == ISOSURFACE_BLEND          ? 4
                                         : -1;
  frame.Shade = property->GetShade(0) != 0 && (frame.Blend == 0 || frame.Blend == 4);
  frame.Shading = frame.Shade ? (self->ToneShading ? 2 : 1) : 0;
  frame.GradientTexture = frame.Shade &&
    (self->Mode == MODE_2D ||
      self->GetEffectiveGradientSource(frame.BCC, frame.Scheme) == GRADIENT_TEXTURE);
  const bool threeD = self->Mode == MODE_3D;
  double* direction = image->GetDirectionMatrix()->GetData();
  const bool identity = direction[0] == 1.0 && direction[4] == 1.0 && direction[8] == 1.0 &&
    direction[1] == 0.0 && direction[2] == 0.0 && direction[3] == 0.0 && direction[5] == 0.0 &&
    direction[6] == 0.0 && direction[7] == 0.0;
  if (scalars->GetNumberOfComponents() != 1)
  {
    return "Only one-component scalars can be sliced.";
  }
  if (frame.BCC && threeD && frame.GLSLScheme == 0)
  {
    const char* name = vtkBCCInterpolatorFactory::GetSchemeName(frame.Scheme);
    return std::string("The scheme '") + (name ? name : "?") +
      "' has no slicing implementation; use one of " +
      vtkBCCGLSLReconstruction::SupportedNames() + ".";
  }
  if (frame.BCC && threeD && frame.GLSLScheme == 6 &&
    (self->Classification == PRE_CLASSIFICATION || (frame.Shade && frame.GradientTexture)))
  {
    return "The quintic box spline reconstructs the scalar only: use post-classification or "
           "pre-integration and the scheme's derivative.";
  }
  if (frame.BCC && threeD && frame.GLSLScheme == 7 &&
    (self->Classification == PRE_CLASSIFICATION || (frame.Shade && frame.GradientTexture)))
  {
    return "The two-lattice cubic B-spline reconstructs the scalar only: use "
           "post-classification or pre-integration and the scheme's derivative.";
  }
  if (blend == AVERAGE_INTENSITY_BLEND)
  {
    return "AVERAGE_INTENSITY blending is not supported by texture slicing.";
  }
  if (frame.Blend < 0)
  {
    return "Unknown blend mode.";
  }
  if (property->GetTransferFunctionMode() == vtkVolumeProperty::TF_2D)
  {
    return "2D transfer functions are not supported by texture slicing.";
  }
  if (GradientOpacityActive(property))
  {
    return "Gradient opacity is not supported by texture slicing (disable it or use "
           "vtkBCCGPURayCastMapper).";
  }
  if (self->Cropping)
  {
    return "Cropping is not supported by texture slicing.";
  }
  if (self->ClippingPlanes && self->ClippingPlanes->GetNumberOfItems() > 0)
  {
    return "Clipping planes are not supported by texture slicing.";
  }
  if (!identity)
  {
    return "Volumes with a non-identity direction matrix are not supported.";
  }
  if (self->Classification == PRE_CLASSIFICATION && frame.Shade)
  {
    return "Shaded pre-classification is not supported; use post-classification.";
  }
  if (self->Classification == PRE_INTEGRATION && frame.Blend != 0)
  {
    return "Pre-integration needs COMPOSITE blending.";
  }
  if (frame.Blend == 4 && property->GetIsoSurfaceValues()->GetNumberOfContours() < 1)
  {
    return "ISOSURFACE blending needs an iso-surface value (vtkVolumeProperty::GetIsoSurfaceValues).";
  }
  return std::string();
}

//------------------------------------------------------------------------------
int vtkBCCTextureSlicingMapper::vtkInternals::Prepare(vtkBCCTextureSlicingMapper* self,
  vtkImageData* image, vtkDataArray* scalars, vtkVolumeProperty* property, Frame& frame)
{
  if (this->Input != image || this->InputTime < image->GetMTime() || this->Scalars != scalars ||
    this->ScalarsTime < scalars->GetMTime())
  {
    this->Input = image;
    this->InputTime = image->GetMTime();
    this->Scalars = scalars;
    this->ScalarsTime = scalars->GetMTime();
    if (!this->Analyse(image, scalars))
    {
      this->Input = nullptr;
      vtkErrorWithObjectMacro(self, "The scalars do not match the points of the input.");
      return -1;
    }
  }
  const double* box = this->Bounds;
  if (!this->HasFinite || !(box[1] > box[0]) || !(box[3] > box[2]) || !(box[5] > box[4]))
  {
    return 0; // a flat volume, or no finite sample: nothing to draw
  }
  this->SampleTransferFunction(property);
  frame.Texture = Content::Scalar;
  if (self->Classification == PRE_CLASSIFICATION)
  {
    this->Classify();
    frame.Texture = Content::Classified;
  }
  else if (frame.GradientTexture)
  {
    this->BuildGradients(image, self->GradientArrayName);
    frame.Texture = Content::ScalarGradient;
  }
  else if (frame.BCC && self->Mode == MODE_3D && frame.GLSLScheme == 6)
  {
    if (!this->BuildCoefficients(image))
    {
      vtkErrorWithObjectMacro(self, "Could not compute the quintic box spline coefficients.");
      return -1;
    }
    frame.Texture = Content::Coefficients;
  }
  else if (frame.BCC && self->Mode == MODE_3D && frame.GLSLScheme == 7)
  {
    if (!this->BuildTwoLattice(image))
    {
      vtkErrorWithObjectMacro(self, "Could not compute the two-lattice cubic B-spline coefficients.");
      return -1;
    }
    frame.Texture = Content::TwoLatticeCoefficients;
  }
  const double unit = property->GetScalarOpacityUnitDistance(0);
  frame.UnitDistance = unit > 0.0 ? unit : 1.0;
  return 1;
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::SetUpView(
  vtkRenderer* renderer, vtkVolume* volume, Frame& frame)
{
  auto* camera = vtkOpenGLCamera::SafeDownCast(renderer->GetActiveCamera());
  if (!camera)
  {
    return false;
  }
  vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
  vtkMatrix3x3* normals;
  camera->GetKeyMatrices(renderer, wcvc, normals, vcdc, wcdc);
  vtkNew<vtkMatrix4x4> modelToWorld, worldToClip, dataToClip;
  volume->GetModelToWorldMatrix(modelToWorld);
  vtkMatrix4x4::Transpose(wcdc, worldToClip);
  vtkMatrix4x4::Multiply4x4(worldToClip, modelToWorld, dataToClip);
  vtkMatrix4x4::Transpose(dataToClip, frame.DataToClipGL); // GL's column order
  vtkMatrix4x4::Invert(modelToWorld, frame.WorldToData);
  frame.Perspective = camera->GetParallelProjection() == 0;
  double eyeWorld[4] = { 0, 0, 0, 1 };
  camera->GetPosition(eyeWorld);
  frame.WorldToData->MultiplyPoint(eyeWorld, frame.Eye);
  for (int a = 0; a < 3; ++a)
  {
    frame.Eye[a] /= frame.Eye[3];
  }
  double dopWorld[3];
  camera->GetDirectionOfProjection(dopWorld);
  vtkBCCVolumeMapperHelper::TransformDirection(frame.WorldToData, dopWorld, frame.Ray);
  // Planes perpendicular to the view in world space: normals go by the transpose.
  for (int a = 0; a < 3; ++a)
  {
    frame.Normal[a] = modelToWorld->GetElement(0, a) * dopWorld[0] +
      modelToWorld->GetElement(1, a) * dopWorld[1] + modelToWorld->GetElement(2, a) * dopWorld[2];
  }
  vtkMath::Normalize(frame.Normal);
  std::copy_n(frame.Normal, 3, frame.SliceNormal);
  frame.StackAxis = 0;
  for (int a = 1; a < 3; ++a)
  {
    // 2D mode's principal axis: the largest component of the view direction.
    if (std::abs(frame.Normal[a]) > std::abs(frame.Normal[frame.StackAxis]))
    {
      frame.StackAxis = a;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::Slices3D(
  vtkBCCTextureSlicingMapper* self, Frame& frame)
{
  const double* box = this->Bounds;
  const double* n = frame.Normal;
  const double spacing = frame.Spacing =
    self->SliceSpacing > 0.0 ? self->SliceSpacing : this->EquivalentSpacing;
  double tmin = std::numeric_limits<double>::infinity(), tmax = -tmin;
  for (int c = 0; c < 8; ++c)
  {
    const double p[3] = { box[c & 1], box[2 + ((c >> 1) & 1)], box[4 + ((c >> 2) & 1)] };
    tmin = std::min(tmin, vtkMath::Dot(n, p));
    tmax = std::max(tmax, vtkMath::Dot(n, p));
  }
  const double tnear = frame.Perspective ? std::max(tmin, vtkMath::Dot(n, frame.Eye)) : tmin;
  // Planes t = m spacing (fixed in the data: no swimming), back to front.
  const double first = std::floor(tmax / spacing), last = std::ceil(tnear / spacing);
  if (first - last + 1 > MaxSlices)
  {
    vtkErrorWithObjectMacro(self, "Too many slices (" << first - last + 1 << " > " << MaxSlices
                                                      << "); increase SliceSpacing.");
    return false;
  }
  for (double m = first; m >= last; m -= 1.0)
  {
    double poly[6][3];
    const int count = ClipPlaneToBox(n, m * spacing, box, poly);
    if (count >= 3)
    {
      AppendPolygon(this->Vertices, poly, count);
      ++this->LastSlices;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::Slices2D(
  vtkBCCTextureSlicingMapper* self, Frame& frame)
{
  const double* box = this->Bounds;
  const int axis = frame.StackAxis;
  const Stack& s = this->Stacks[axis];
  const double planeSpacing = s.PlaneSpacing;
  const bool blendLayers = self->MultiTextureBlending != 0;
  frame.Spacing = blendLayers && self->SliceSpacing > 0.0 ? self->SliceSpacing : planeSpacing;
  const double step = frame.Spacing / planeSpacing; // in layers
  const int count = static_cast<int>(std::floor((s.Layers - 1) / step + 1e-9)) + 1;
  if (count > MaxSlices)
  {
    vtkErrorWithObjectMacro(
      self, "Too many slices (" << count << " > " << MaxSlices << "); increase SliceSpacing.");
    return false;
  }
  const double sign = frame.Normal[axis] >= 0.0 ? 1.0 : -1.0;
  frame.SliceNormal[0] = frame.SliceNormal[1] = frame.SliceNormal[2] = 0.0;
  frame.SliceNormal[axis] = sign;
  const int b = (axis + 1) % 3, c = (axis + 2) % 3;
  const double corner[4][2] = { { box[2 * b], box[2 * c] }, { box[2 * b + 1], box[2 * c] },
    { box[2 * b + 1], box[2 * c + 1] }, { box[2 * b], box[2 * c + 1] } };
  for (int i = 0; i < count; ++i)
  {
    // Back to front: the far end of the stack first.
    const int m = sign > 0.0 ? count - 1 - i : i;
    const double x = s.PlaneOrigin + m * step * planeSpacing;
    if (frame.Perspective && (x - frame.Eye[axis]) * sign <= 0.0)
    {
      continue; // behind the camera
    }
    double poly[4][3];
    for (int v = 0; v < 4; ++v)
    {
      poly[v][axis] = x;
      poly[v][b] = corner[v][0];
      poly[v][c] = corner[v][1];
    }
    AppendPolygon(this->Vertices, poly, 4);
    ++this->LastSlices;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::UploadTables(
  vtkBCCTextureSlicingMapper* self, bool preIntegration, Frame& frame)
{
  if (!this->TFTexture)
  {
    this->TFTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->TFTexture->SetContext(this->Context);
    SetUpTexture(this->TFTexture, 4, true);
  }
  if (this->TFUploaded < this->TFTime)
  {
    this->TFTexture->Create2DFromRaw(TransferFunctionBins, 1, 4, VTK_FLOAT, this->TF.data());
    this->TFUploaded = this->TFTime;
  }
  // Longest slab the pre-integration table holds: oblique rays in 2D mode and
  // off-axis rays in perspective views are longer than the spacing.
  frame.MaxLength = frame.Spacing * (self->Mode == MODE_2D ? std::sqrt(3.0) : 2.0);
  if (!preIntegration)
  {
    return true;
  }
  std::ostringstream key;
  key.precision(17);
  key << this->TFKey << ":" << frame.MaxLength << ":" << frame.UnitDistance;
  if (key.str() != this->PreIntegrationKey)
  {
    bcc::TransferFunctionSamples samples;
    const int bins = 512;
    samples.Bins = bins;
    samples.Colour.resize(3 * bins);
    samples.Extinction.resize(bins);
    for (int bin = 0; bin < bins; ++bin)
    {
      // The tabulated function at the bin centre (linear between tabulated values).
      const double x = bcc::BinCentre(bin, bins) * (TransferFunctionBins - 1);
      const int b0 = std::min(TransferFunctionBins - 2, static_cast<int>(x));
      const double f = x - b0;
      auto at = [&](int c) { return (1.0 - f) * this->TF[4 * b0 + c] + f * this->TF[4 * (b0 + 1) + c]; };
      for (int c = 0; c < 3; ++c)
      {
        samples.Colour[3 * bin + c] = static_cast<float>(at(c));
      }
      samples.Extinction[bin] = static_cast<float>(
        std::min(1e4 / frame.MaxLength, bcc::ExtinctionFromOpacity(at(3), frame.UnitDistance)));
    }
    try
    {
      this->PreIntegration.Build(samples, PreIntegrationScalars, PreIntegrationLengths, frame.MaxLength);
    }
    catch (const std::exception& e)
    {
      vtkErrorWithObjectMacro(self, "Cannot build the pre-integration table: " << e.what());
      return false;
    }
    this->PreIntegrationKey = key.str();
    this->PreIntegrationTime = Stamp();
  }
  if (!this->PreIntegrationTexture)
  {
    this->PreIntegrationTexture = vtkSmartPointer<vtkTextureObject>::New();
    this->PreIntegrationTexture->SetContext(this->Context);
    SetUpTexture(this->PreIntegrationTexture, 4, true);
  }
  if (this->PreIntegrationUploaded < this->PreIntegrationTime)
  {
    this->PreIntegrationTexture->Create3DFromRaw(PreIntegrationScalars, PreIntegrationScalars,
      PreIntegrationLengths, 4, VTK_FLOAT, const_cast<float*>(this->PreIntegration.GetData().data()));
    this->PreIntegrationUploaded = this->PreIntegrationTime;
  }
  return true;
}

//------------------------------------------------------------------------------
vtkShaderProgram* vtkBCCTextureSlicingMapper::vtkInternals::ReadyProgram(
  vtkBCCTextureSlicingMapper* self, const Frame& frame)
{
  std::ostringstream defines;
  defines << "#define BCC_SLICING_MODE " << (self->Mode == MODE_3D ? 3 : 2) << "\n"
          << "#define BCC_LATTICE " << (frame.BCC ? 1 : 0) << "\n"
          << "#define BCC_NEAREST_LAYER " << (self->MultiTextureBlending ? 0 : 1) << "\n"
          << "#define BCC_CLASSIFICATION " << self->Classification << "\n"
          << "#define BCC_BLEND " << frame.Blend << "\n"
          << "#define BCC_SHADING " << frame.Shading << "\n"
          << "#define BCC_GRADIENT " << (frame.GradientTexture ? 1 : 0) << "\n";
  std::string library = vtkBCCLatticeUniforms;
  if (self->Mode == MODE_3D && frame.BCC)
  {
    library += std::string("\n") +
      vtkBCCGLSLReconstruction::Library(frame.Scheme, !frame.Nearest);
  }
  else
  {
    // Cartesian 3D (the lattice sampling's index trilinear) or 2D: no BCC scheme.
    library += std::string("\n#define BCC_SCHEME 0\n#define BCC_HARDWARE_FILTERING ") +
      (frame.Nearest ? "0" : "1") + "\n" +
      (self->Mode == MODE_3D ? std::string(vtkBCCLatticeSampling) + "\n" : std::string());
  }
  std::string fs = vtkBCCTextureSlicingFS;
  vtkShaderProgram::Substitute(fs, "//VTK::BCCSlicingDefines::Dec", defines.str());
  vtkShaderProgram::Substitute(fs, "//VTK::BCCLibrary::Dec", library);
  vtkShaderProgram* program =
    this->Context->GetShaderCache()->ReadyShaderProgram(vtkBCCTextureSlicingVS, fs.c_str(), "");
  if (!program)
  {
    vtkErrorWithObjectMacro(self, "Cannot compile the texture-slicing shaders (OpenGL 3.2 needed).");
    return nullptr;
  }
  if (!this->VBO)
  {
    this->VBO = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->VBO->GenerateBuffer(vtkOpenGLBufferObject::ArrayBuffer);
    this->VAO = vtkSmartPointer<vtkOpenGLVertexArrayObject>::New();
  }
  this->VBO->Upload(this->Vertices, vtkOpenGLBufferObject::ArrayBuffer);
  this->VAO->ShaderProgramChanged();
  this->VAO->Bind();
  const bool bound = this->VAO->AddAttributeArray(
    program, this->VBO, "vertexData", 0, 3 * sizeof(float), VTK_FLOAT, 3, false);
  this->VAO->Release();
  if (!bound)
  {
    vtkErrorWithObjectMacro(self, "Cannot bind the slice vertices.");
    return nullptr;
  }
  return program;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::SetUniforms(vtkBCCTextureSlicingMapper* self,
  vtkShaderProgram* program, vtkRenderer* renderer, vtkVolumeProperty* property,
  const Frame& frame)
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
  // The frame.
  set3("sliceNormal", frame.SliceNormal);
  program->SetUniformf("sliceSpacing", static_cast<float>(frame.Spacing));
  program->SetUniformi("perspective", frame.Perspective ? 1 : 0);
  set3("cameraData", frame.Eye);
  set3("viewDirection", frame.Ray);
  program->SetUniformf("unitDistance", static_cast<float>(frame.UnitDistance));
  // A GL_R8 texture holds s / 255.
  const double texel = this->IsByte(frame.Texture) ? 255.0 : 1.0;
  program->SetUniformf("scalarShift", static_cast<float>(this->Range[0] / texel));
  program->SetUniformf(
    "scalarScale", static_cast<float>(texel / (this->Range[1] - this->Range[0])));
  program->SetUniformf("transferFunctionSize", static_cast<float>(TransferFunctionBins));
  // Textures.
  auto activate = [&](vtkTextureObject* texture, const char* name) {
    texture->Activate();
    program->SetUniformi(name, texture->GetTextureUnit());
    this->Active.push_back(texture);
  };
  activate(this->TFTexture, "transferFunction");
  if (self->Mode == MODE_3D)
  {
    activate(this->Volumes[frame.VolumeAxis].Texture, "bccVolume");
  }
  else
  {
    const Stack& s = this->Stacks[frame.StackAxis];
    this->StackUnit = this->Context->GetTextureUnitManager()->Allocate();
    this->Context->GetState()->vtkglActiveTexture(GL_TEXTURE0 + this->StackUnit);
    glBindTexture(GL_TEXTURE_2D_ARRAY, s.Texture);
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
  if (self->Classification == PRE_INTEGRATION)
  {
    activate(this->PreIntegrationTexture, "preIntegration");
    const float size[3] = { static_cast<float>(PreIntegrationScalars),
      static_cast<float>(PreIntegrationScalars), static_cast<float>(PreIntegrationLengths) };
    program->SetUniform3f("preIntegrationSize", size);
    program->SetUniformf("preIntegrationMaxLength", static_cast<float>(frame.MaxLength));
  }
  if (frame.Blend == 4)
  {
    const double iso = property->GetIsoSurfaceValues()->GetValue(0);
    program->SetUniformf(
      "isoValue", static_cast<float>((iso - this->Range[0]) / (this->Range[1] - this->Range[0])));
  }
  if (frame.Shade)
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
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::DeactivateTextures()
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
bool vtkBCCTextureSlicingMapper::vtkInternals::ReadyFramebuffer(int width, int height)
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
void vtkBCCTextureSlicingMapper::vtkInternals::Resolve(vtkBCCTextureSlicingMapper* self, int blend)
{
  std::string resolve = vtkBCCTextureSlicingResolveFS;
  vtkShaderProgram::Substitute(
    resolve, "//VTK::BCCSlicingDefines::Dec", "#define BCC_BLEND " + std::to_string(blend) + "\n");
  vtkShaderProgram* resolver = this->Context->GetShaderCache()->ReadyShaderProgram(
    vtkBCCTextureSlicingVS, resolve.c_str(), "");
  if (!resolver)
  {
    vtkErrorWithObjectMacro(self, "Cannot compile the resolve shader.");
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
  vtkNew<vtkMatrix4x4> identity; // the quad is in clip coordinates
  resolver->SetUniformMatrix("dataToClip", identity);
  vtkTextureObject* accumulation = this->Framebuffer->GetColorAttachmentAsTextureObject(1);
  accumulation->Activate();
  resolver->SetUniformi("accumulation", accumulation->GetTextureUnit());
  this->TFTexture->Activate();
  resolver->SetUniformi("transferFunction", this->TFTexture->GetTextureUnit());
  resolver->SetUniformf("transferFunctionSize", static_cast<float>(TransferFunctionBins));
  glDrawArrays(GL_TRIANGLES, 0, 6);
  this->TFTexture->Deactivate();
  accumulation->Deactivate();
  this->QuadVAO->Release();
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::Composite(vtkBCCTextureSlicingMapper* self,
  vtkRenderer* renderer, vtkShaderProgram* program, const Frame& frame)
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
      self, "MIP, MinIP and additive blending need a floating-point framebuffer.");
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
  if (accumulate)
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
  this->VAO->Bind();
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(this->Vertices.size() / 3));
  this->VAO->Release();
  this->DeactivateTextures();
  if (accumulate)
  {
    state->vtkglBlendEquation(GL_FUNC_ADD);
    this->Framebuffer->ActivateDrawBuffer(0);
    state->vtkglDisable(GL_DEPTH_TEST);
    state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    this->Resolve(self, frame.Blend);
  }
  if (useFramebuffer)
  {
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
void vtkBCCTextureSlicingMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  vtkInternals& in = *this->Internals;
  in.LastSlices = 0;
  in.LastAxis = -1;
  in.LastShearAxis = -1;
  in.Vertices.clear();
  auto finish = [&]() {
    timer->StopTimer();
    in.LastTime = timer->GetElapsedTime();
    this->TimeToDraw = in.LastTime;
  };
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro("vtkBCCTextureSlicingMapper needs an OpenGL render window.");
    return;
  }
  vtkBCCVolumeMapperHelper::Input input;
  if (!in.Helper.PrepareInput(true, input))
  {
    return;
  }
  vtkVolumeProperty* property = volume->GetProperty();
  vtkInternals::Frame frame;
  const std::string refusal = in.Choose(this, input.Image, input.Scalars, property, frame);
  if (!refusal.empty())
  {
    vtkErrorMacro(<< refusal);
    return;
  }
  const int prepared = in.Prepare(this, input.Image, input.Scalars, property, frame);
  if (prepared <= 0)
  {
    finish();
    return; // an error, or nothing to draw
  }
  if (!in.SetUpView(renderer, volume, frame))
  {
    vtkErrorMacro("The renderer has no OpenGL camera.");
    return;
  }

  // Textures: the 3D volume, or the stack of the principal axis (built when
  // first needed; all stacks go when the data change).
  in.UseContext(window);
  in.DropStaleStacks();
  const bool linear = !frame.Nearest;
  if (this->Mode == MODE_3D)
  {
    // (The two-lattice texture has one layout: no re-laid volume.)
    frame.VolumeAxis = frame.BCC && this->ShearAlongView &&
        frame.Texture != Content::TwoLatticeCoefficients
      ? frame.StackAxis
      : 2;
    in.LastShearAxis = frame.VolumeAxis;
    if (!in.UploadVolume(frame.VolumeAxis, frame.Texture, linear))
    {
      vtkErrorMacro("Cannot create the volume texture (out of texture memory?).");
      return;
    }
    if (!in.Slices3D(this, frame))
    {
      return;
    }
  }
  else
  {
    if (!in.UploadStack(frame.StackAxis, frame.Texture, linear))
    {
      vtkErrorMacro("Cannot create the 2D texture stack of axis " << frame.StackAxis << ".");
      return;
    }
    if (!in.Slices2D(this, frame))
    {
      return;
    }
    in.LastAxis = frame.StackAxis;
  }
  in.LastSpacing = frame.Spacing;
  if (!in.UploadTables(this, this->Classification == PRE_INTEGRATION, frame))
  {
    return;
  }
  if (in.Vertices.empty())
  {
    finish();
    return;
  }
  vtkShaderProgram* program = in.ReadyProgram(this, frame);
  if (!program)
  {
    return;
  }
  in.SetUniforms(this, program, renderer, property, frame);
  in.Composite(this, renderer, program, frame);
  finish();
}

//------------------------------------------------------------------------------
int vtkBCCTextureSlicingMapper::GetEffectiveGradientSource(bool bcc, int scheme)
{
  if (this->GradientSource != AUTOMATIC)
  {
    return this->GradientSource;
  }
  // Cartesian volumes are sliced with trilinear interpolation, whose derivative jumps.
  return bcc && vtkBCCVolumeMapperHelper::HasContinuousGradient(scheme) ? SCHEME_DERIVATIVE
                                                                        : GRADIENT_TEXTURE;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* name = this->GetSchemeName();
  os << indent << "Mode: " << (this->Mode == MODE_3D ? "3D" : "2D") << "\n";
  os << indent << "Classification: " << this->Classification << "\n";
  os << indent << "Scheme: " << (name ? name : "(unknown)") << "\n";
  os << indent << "SliceSpacing: " << this->SliceSpacing << "\n";
  os << indent << "MultiTextureBlending: " << this->MultiTextureBlending << "\n";
  os << indent << "ToneShading: " << this->ToneShading << "\n";
  os << indent << "ShearAlongView: " << this->ShearAlongView << "\n";
  os << indent << "GradientSource: " << this->GradientSource << "\n";
  os << indent << "GradientArrayName: " << (this->GradientArrayName ? this->GradientArrayName : "(none)")
     << "\n";
}
