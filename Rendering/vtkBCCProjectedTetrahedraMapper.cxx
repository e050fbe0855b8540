#include "vtkBCCProjectedTetrahedraMapper.h"

#include "bccCellProjection.h"
#include "bccLattice.h"
#include "bccPreIntegration.h"
#include "vtkBCCGradientFilter.h"
#include "vtkBCCImageData.h"
#include "vtkBCCVolumeMapperHelper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkSmartPointer.h"
#include "vtkTextureObject.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include "vtkBCCProjectedTetrahedraFS.h"
#include "vtkBCCProjectedTetrahedraVS.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBCCProjectedTetrahedraMapper);

namespace
{
// Bins of the sampled transfer function (pre-integration, visibility).
constexpr int TransferFunctionBins = 256;
constexpr int VisibilityBins = 1024;
// Tetrahedra per vertex upload.
constexpr std::size_t ChunkTetrahedra = 16384;
// Largest extinction times the longest chord handed to the GPU: opacity
// 1 - exp(-1e4) is 1 in any precision, and the value stays finite in half
// floats, so interpolating it never meets inf * 0.
constexpr double MaxOpticalDepth = 1e4;

/** Floats per vertex: eye position, ramp (u_f, u_b, l), normals when shading. */
int VertexFloats(bool shading)
{
  return shading ? 12 : 6;
}

/** Lights the shaders sum over (eye space, see vtkBCCVolumeMapperHelper). */
constexpr int MaxLights = 8;
struct EyeLights
{
  int Count = 0;
  int Positional[MaxLights] = {};
  float Vector[MaxLights][3] = {};  // towards the light (directional), or its position
  float Diffuse[MaxLights][3] = {}; // colour times intensity
  float Specular[MaxLights][3] = {};
};

/** The renderer's lights (the first MaxLights of them) in eye space. */
EyeLights CollectLights(vtkRenderer* renderer, vtkMatrix4x4* worldToEye)
{
  EyeLights out;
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
}

namespace
{
/** What a classification was made from: a function, its MTime, and settings. */
struct ClassificationKey
{
  const void* Function = nullptr;
  vtkMTimeType Time = 0;
  int Channels = 0;
  double UnitDistance = 0.0;
  bool operator!=(const ClassificationKey& o) const
  {
    return this->Function != o.Function || this->Time != o.Time || this->Channels != o.Channels ||
      this->UnitDistance != o.UnitDistance;
  }
};
}

//------------------------------------------------------------------------------
class vtkBCCProjectedTetrahedraMapper::vtkInternals
{
public:
  explicit vtkInternals(vtkVolumeMapper* mapper)
    : Helper(mapper)
  {
  }

  vtkBCCVolumeMapperHelper Helper;

  // ---- the input, analysed when it (or the mapped array) changes
  vtkImageData* Input = nullptr;
  vtkMTimeType InputTime = 0;
  vtkDataArray* Scalars = nullptr;
  vtkMTimeType ScalarsTime = 0;
  vtkBCCVolumeMapperHelper::Lattice Lattice;
  bool IsBCC = false;
  bool Valid = false;
  int Dimensions[3] = { 0, 0, 0 };
  int Extent[6] = { 0, -1, 0, -1, 0, -1 };
  double Origin[3] = { 0, 0, 0 };
  double Spacing[3] = { 1, 1, 1 };
  double Range[2] = { 0, 1 };
  std::vector<float> Values; // scalars normalised to [0, 1] over Range
  bcc::ComplexLayout Layout;
  std::int64_t ComplexCount[3] = { 0, 0, 0 };
  int FirstPrimaryPlane = 0; // BCC: relative index of the first even absolute k
  std::int64_t VertexDelta[11] = {};
  double MaxLength = 1.0;
  std::int64_t TetrahedronCount = 0;

  // ---- normals (unit gradients), built when shading first needs them
  std::vector<float> Normals;
  bool NormalsValid = false;
  int NormalsMethod = -1;

  // ---- the transfer function and the visibility structure
  ClassificationKey VisibilityKey; // the opacity function
  ClassificationKey SamplesKey;    // the colour function, its channels, the unit distance
  bcc::TransferFunctionSamples Samples;
  std::vector<std::int32_t> VisibleBinsPrefix; // VisibilityBins + 1
  bcc::VisibleComplexes Structure;
  std::int64_t ComplexVertices = 0;
  bool StructureValid = false;

  // ---- pre-integration tables
  bcc::PreIntegrationTable PreIntegration;
  bool PreIntegrationValid = false;
  int PreIntegrationSize[2] = { 0, 0 };
  bcc::PreIntegrationTable DiffuseTable, SpecularTable;
  bool ShadingTablesValid = false;
  double ShadingTablesExtinction = -1.0;
  double ShadingTablesPower = -1.0;

  // ---- statistics and timings
  std::int64_t DrawnTetrahedra = 0;
  int Axes[3] = { 2, 1, 0 }; // slow, medium, fast of the last frame
  double StructureTime = 0.0, TraversalTime = 0.0, RenderTime = 0.0;

  // ---- OpenGL resources
  vtkSmartPointer<vtkOpenGLBufferObject> VBO;
  vtkSmartPointer<vtkOpenGLBufferObject> IBO;
  vtkSmartPointer<vtkOpenGLVertexArrayObject> VAO;
  vtkShaderProgram* Program = nullptr;
  vtkSmartPointer<vtkTextureObject> TransferTexture, PreIntegrationTexture, DiffuseTexture,
    SpecularTexture;
  vtkTimeStamp TransferTextureTime, PreIntegrationTextureTime, ShadingTextureTime;
  vtkSmartPointer<vtkOpenGLFramebufferObject> Framebuffer;
  int FramebufferSize[2] = { 0, 0 };
  bool FramebufferFailed = false;
  vtkWindow* Context = nullptr;

  // ---- per frame: a chunk of fans (vertices, triangle indices)
  std::vector<float> Vertices;
  std::vector<std::uint32_t> Indices;
  std::size_t VertexCount = 0;
  std::size_t IndexCount = 0;
  std::vector<float> SortKeys;
  std::vector<double> AnchorsEye; // eye-space anchor of every visible complex (exact order)
  std::vector<std::uint32_t> SortCodes;

  void ReleaseGraphicsResources(vtkWindow* window)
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
    this->Framebuffer = nullptr;
    this->FramebufferSize[0] = this->FramebufferSize[1] = 0;
    this->Program = nullptr;
    this->Context = nullptr;
  }

  /** Analyses the input: lattice, scalars, layout. False when it cannot be drawn. */
  bool Analyse(vtkImageData* image, vtkDataArray* scalars);
  /** Unit normals from the gradient array or an estimator (sets NormalsValid). */
  void PrepareNormals(vtkImageData* image, const std::string& arrayName, int method);
  /** Orders, projects and draws the visible tetrahedra. */
  void Draw(vtkBCCProjectedTetrahedraMapper* self, vtkRenderer* renderer, vtkVolume* volume,
    vtkOpenGLRenderWindow* window, int shadingMode);
  /** Appends one tetrahedron's fan (orthographic: from the view table). */
  void EmitTable(const bcc::ViewTable& table, int type, const double anchorEye[3],
    std::int64_t base, bool shading);
  /** Appends one tetrahedron's fan, classified on its own (perspective). */
  void EmitGeneral(int type, const double anchorEye[3], const bcc::ViewTable& table,
    std::int64_t base, bool shading, vtkMatrix4x4* projection);
  /** Indexes the fan of the tetrahedron whose vertices were just written. */
  void AppendFan(int outlineCount);
  /** Uploads and draws the vertices collected so far. */
  void Flush(bool shading);

  /** Sample id of anchor (i, j, k) of the complex grid. */
  std::int64_t AnchorSample(std::int64_t i, std::int64_t j, std::int64_t k) const
  {
    const std::int64_t ks = this->IsBCC ? this->FirstPrimaryPlane + 2 * k : k;
    return i + static_cast<std::int64_t>(this->Dimensions[0]) *
      (j + static_cast<std::int64_t>(this->Dimensions[1]) * ks);
  }
  /** Index-space (i, j, k) of an anchor, relative to the extent start. */
  void AnchorIndex(const std::int32_t a[3], double ijk[3]) const
  {
    ijk[0] = a[0];
    ijk[1] = a[1];
    ijk[2] = this->IsBCC ? this->FirstPrimaryPlane + 2.0 * a[2] : a[2];
  }
  /** Does vertex n of the complex at anchor a lie in the volume? */
  bool VertexInside(const std::int32_t a[3], int n) const
  {
    double ijk[3];
    this->AnchorIndex(a, ijk);
    for (int c = 0; c < 3; ++c)
    {
      const double v = ijk[c] + this->Layout.Index[n][c];
      if (v < 0.0 || v > this->Dimensions[c] - 1)
      {
        return false;
      }
    }
    return true;
  }
};

//------------------------------------------------------------------------------
vtkBCCProjectedTetrahedraMapper::vtkBCCProjectedTetrahedraMapper()
  : OpticalModel(PRE_INTEGRATED)
  , ShadingModel(PRE_INTEGRATION_PHONG)
  , VisibilityOrder(EXACT)
  , PreIntegrationScalarResolution(128)
  , PreIntegrationLengthResolution(32)
  , ShadingExtinction(0.0)
  , GradientMethod(vtkBCCGradientFilter::CENTRAL_DIFFERENCES_3)
  , GradientArrayName("Gradient")
  , Internals(new vtkInternals(this))
{
}

//------------------------------------------------------------------------------
vtkBCCProjectedTetrahedraMapper::~vtkBCCProjectedTetrahedraMapper()
{
  this->Internals->ReleaseGraphicsResources(nullptr);
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "OpticalModel: " << this->OpticalModel << "\n";
  os << indent << "ShadingModel: " << this->ShadingModel << "\n";
  os << indent << "VisibilityOrder: " << this->VisibilityOrder << "\n";
  os << indent << "PreIntegrationScalarResolution: " << this->PreIntegrationScalarResolution
     << "\n";
  os << indent << "PreIntegrationLengthResolution: " << this->PreIntegrationLengthResolution
     << "\n";
  os << indent << "ShadingExtinction: " << this->ShadingExtinction << "\n";
  os << indent << "GradientMethod: " << this->GradientMethod << "\n";
  os << indent << "GradientArrayName: " << this->GradientArrayName << "\n";
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::SetGradientArrayName(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->GradientArrayName)
  {
    this->GradientArrayName = value;
    this->Internals->NormalsValid = false;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCProjectedTetrahedraMapper::GetNumberOfTetrahedra()
{
  return this->Internals->TetrahedronCount;
}
vtkIdType vtkBCCProjectedTetrahedraMapper::GetNumberOfVisibleTetrahedra()
{
  return this->Internals->StructureValid ? this->Internals->Structure.NumberOfVisibleTetrahedra()
                                         : 0;
}
vtkIdType vtkBCCProjectedTetrahedraMapper::GetNumberOfVisibleComplexes()
{
  return this->Internals->StructureValid
    ? static_cast<vtkIdType>(this->Internals->Structure.Complexes().size())
    : 0;
}
vtkIdType vtkBCCProjectedTetrahedraMapper::GetNumberOfVirtualComplexes()
{
  // Arranged on demand: the exact order never needs the scanlines.
  vtkInternals& in = *this->Internals;
  return in.StructureValid
    ? static_cast<vtkIdType>(in.Structure.NumberOfVirtualComplexes(in.Axes[0], in.Axes[1], in.Axes[2]))
    : 0;
}
vtkIdType vtkBCCProjectedTetrahedraMapper::GetNumberOfComplexVertices()
{
  return this->Internals->ComplexVertices;
}
vtkIdType vtkBCCProjectedTetrahedraMapper::GetNumberOfDrawnTetrahedra()
{
  return this->Internals->DrawnTetrahedra;
}
vtkIdType vtkBCCProjectedTetrahedraMapper::GetStructureMemorySize()
{
  return static_cast<vtkIdType>(this->Internals->Structure.MemorySize());
}
vtkIdType vtkBCCProjectedTetrahedraMapper::GetThesisMemoryEstimate()
{
  const vtkInternals& in = *this->Internals;
  const std::int64_t s =
    static_cast<std::int64_t>(in.Dimensions[0]) * in.Dimensions[1] * in.Dimensions[2];
  const std::int64_t t =
    static_cast<std::int64_t>(in.Structure.Complexes().size()) + this->GetNumberOfVirtualComplexes();
  return static_cast<vtkIdType>(13 * s + 17 * t + 25 * in.ComplexVertices);
}
double vtkBCCProjectedTetrahedraMapper::GetLastStructureBuildTime()
{
  return this->Internals->StructureTime;
}
double vtkBCCProjectedTetrahedraMapper::GetLastTraversalTime()
{
  return this->Internals->TraversalTime;
}
double vtkBCCProjectedTetrahedraMapper::GetLastRenderTime()
{
  return this->Internals->RenderTime;
}
bool vtkBCCProjectedTetrahedraMapper::IsRenderingBCC()
{
  return vtkBCCVolumeMapperHelper::IsBCC(this->GetInput());
}

//------------------------------------------------------------------------------
double* vtkBCCProjectedTetrahedraMapper::GetBounds()
{
  return this->Internals->Helper.ComputeBounds(this->Bounds);
}

void vtkBCCProjectedTetrahedraMapper::GetBounds(double bounds[6])
{
  std::copy_n(this->GetBounds(), 6, bounds);
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
bool vtkBCCProjectedTetrahedraMapper::vtkInternals::Analyse(
  vtkImageData* image, vtkDataArray* scalars)
{
  vtkInternals* in = this;
  in->Valid = false;
  in->StructureValid = false;
  in->NormalsValid = false;
  in->PreIntegrationValid = false;
  in->TetrahedronCount = 0;
  in->Lattice = vtkBCCVolumeMapperHelper::GetLattice(image);
  in->IsBCC = in->Lattice.IsBCC;
  image->GetDimensions(in->Dimensions);
  image->GetExtent(in->Extent);
  image->GetOrigin(in->Origin);
  image->GetSpacing(in->Spacing);
  const std::int64_t n =
    static_cast<std::int64_t>(in->Dimensions[0]) * in->Dimensions[1] * in->Dimensions[2];
  if (n <= 0 || scalars->GetNumberOfTuples() != n)
  {
    return false;
  }
  // Scalar range over the finite samples of component 0 ([0, 1] when none is).
  double range[2] = { 0.0, 1.0 };
  vtkBCCVolumeMapperHelper::GetFiniteRange(scalars, 0, range);
  double lo = range[0], hi = range[1];
  if (hi == lo)
  {
    hi = lo + 1.0;
  }
  in->Range[0] = lo;
  in->Range[1] = hi;
  try
  {
    in->Values.assign(static_cast<std::size_t>(n), 0.0f);
  }
  catch (const std::bad_alloc&)
  {
    return false;
  }
  const double scale = 1.0 / (hi - lo);
  for (std::int64_t id = 0; id < n; ++id)
  {
    const double v = scalars->GetComponent(id, 0);
    in->Values[static_cast<std::size_t>(id)] = std::isfinite(v)
      ? static_cast<float>((v - lo) * scale)
      : std::numeric_limits<float>::quiet_NaN();
  }

  in->Layout = in->IsBCC ? bcc::ComplexLayout::BCC() : bcc::ComplexLayout::Cartesian();
  const std::int64_t nx = in->Dimensions[0], ny = in->Dimensions[1], nz = in->Dimensions[2];
  if (in->IsBCC)
  {
    in->FirstPrimaryPlane = in->Lattice.FirstPlaneParity;
    in->ComplexCount[0] = nx;
    in->ComplexCount[1] = ny;
    in->ComplexCount[2] = nz > in->FirstPrimaryPlane ? (nz - in->FirstPrimaryPlane + 1) / 2 : 0;
    const bcc::Extent extent = bcc::Extent::FromInts(in->Extent);
    in->TetrahedronCount = bcc::TetrahedronEnumeration(extent).NumberOfTetrahedra();
  }
  else
  {
    in->FirstPrimaryPlane = 0;
    for (int a = 0; a < 3; ++a)
    {
      in->ComplexCount[a] = std::max<std::int64_t>(0, in->Dimensions[a] - 1);
    }
    in->TetrahedronCount = 5 * in->ComplexCount[0] * in->ComplexCount[1] * in->ComplexCount[2];
  }
  for (int v = 0; v < in->Layout.NumberOfVertices; ++v)
  {
    const auto& d = in->Layout.Index[v];
    in->VertexDelta[v] = d[0] + nx * (d[1] + ny * d[2]);
  }
  // The longest chord through a tetrahedron is its longest edge.
  in->MaxLength = 0.0;
  for (int t = 0; t < in->Layout.NumberOfTetrahedra; ++t)
  {
    for (int a = 0; a < 4; ++a)
    {
      for (int b = a + 1; b < 4; ++b)
      {
        double pa[3], pb[3];
        in->Layout.Position(in->Layout.Tetrahedra[t][a], in->Spacing, pa);
        in->Layout.Position(in->Layout.Tetrahedra[t][b], in->Spacing, pb);
        in->MaxLength = std::max(in->MaxLength, std::sqrt(vtkMath::Distance2BetweenPoints(pa, pb)));
      }
    }
  }
  in->Valid = in->MaxLength > 0.0 && std::isfinite(in->MaxLength);
  return in->Valid;
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  vtkInternals& in = *this->Internals;
  vtkNew<vtkTimerLog> totalTimer;
  totalTimer->StartTimer();
  in.DrawnTetrahedra = 0;
  in.StructureTime = 0.0;
  in.TraversalTime = 0.0;

  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!window)
  {
    vtkErrorMacro("vtkBCCProjectedTetrahedraMapper needs an OpenGL render window.");
    return;
  }
  vtkBCCVolumeMapperHelper::Input input;
  if (!in.Helper.PrepareInput(true, input))
  {
    return;
  }
  try
  {
    this->RenderVolume(renderer, volume, input.Image, input.Scalars);
  }
  catch (const std::bad_alloc&)
  {
    in.Valid = false;
    in.StructureValid = false;
    vtkErrorMacro("Out of memory: the volume is too large for the projected-tetrahedra mapper.");
  }

  totalTimer->StopTimer();
  in.RenderTime = totalTimer->GetElapsedTime();
  this->TimeToDraw = in.RenderTime;
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::vtkInternals::PrepareNormals(
  vtkImageData* image, const std::string& arrayName, int method)
{
  this->NormalsValid = false;
  const std::size_t n = this->Values.size();
  vtkDataArray* gradient = arrayName.empty() ? nullptr : image->GetPointData()->GetArray(arrayName.c_str());
  vtkSmartPointer<vtkDataArray> estimated;
  if (!gradient || gradient->GetNumberOfComponents() != 3 ||
    static_cast<std::size_t>(gradient->GetNumberOfTuples()) != n)
  {
    if (this->IsBCC)
    {
      vtkNew<vtkBCCGradientFilter> filter;
      vtkNew<vtkImageData> copy;
      copy->ShallowCopy(this->Lattice.View);
      copy->GetPointData()->SetScalars(this->Scalars);
      filter->SetInputData(copy);
      filter->SetMethod(method);
      filter->Update();
      estimated = filter->GetOutput()->GetPointData()->GetArray("Gradient");
    }
    else
    {
      // Central differences on the Cartesian grid (one-sided at the border).
      auto array = vtkSmartPointer<vtkFloatArray>::New();
      array->SetNumberOfComponents(3);
      array->SetNumberOfTuples(static_cast<vtkIdType>(n));
      const std::int64_t nx = this->Dimensions[0], ny = this->Dimensions[1],
                         nz = this->Dimensions[2];
      const std::int64_t stride[3] = { 1, nx, nx * ny };
      const std::int64_t dims[3] = { nx, ny, nz };
      for (std::int64_t k = 0; k < nz; ++k)
      {
        for (std::int64_t j = 0; j < ny; ++j)
        {
          for (std::int64_t i = 0; i < nx; ++i)
          {
            const std::int64_t ijk[3] = { i, j, k };
            const std::int64_t id = i + nx * (j + ny * k);
            float g[3] = { 0, 0, 0 };
            for (int a = 0; a < 3; ++a)
            {
              const std::int64_t lo = ijk[a] > 0 ? 1 : 0, hi = ijk[a] + 1 < dims[a] ? 1 : 0;
              if (lo + hi == 0)
              {
                continue;
              }
              const double d = this->Scalars->GetComponent(id + hi * stride[a], 0) -
                this->Scalars->GetComponent(id - lo * stride[a], 0);
              g[a] = static_cast<float>(d / ((lo + hi) * this->Spacing[a]));
            }
            array->SetTypedTuple(static_cast<vtkIdType>(id), g);
          }
        }
      }
      estimated = array;
    }
    gradient = estimated;
  }
  if (!gradient || static_cast<std::size_t>(gradient->GetNumberOfTuples()) != n)
  {
    vtkGenericWarningMacro("vtkBCCProjectedTetrahedraMapper: no gradients for shading.");
    return;
  }
  this->Normals.assign(3 * n, 0.0f);
  for (std::size_t id = 0; id < n; ++id)
  {
    double g[3];
    gradient->GetTuple(static_cast<vtkIdType>(id), g);
    const double len = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (len > 1e-30 && std::isfinite(len))
    {
      for (int c = 0; c < 3; ++c)
      {
        this->Normals[3 * id + c] = static_cast<float>(g[c] / len);
      }
    }
  }
  this->NormalsValid = true;
  this->NormalsMethod = method;
}

//------------------------------------------------------------------------------
namespace
{
/** Writes one vertex at `out` and returns the position after it. */
inline float* WriteVertex(float* out, const double p[3], float uf, float ub, float l,
  const float* nf, const float* nb, bool shading)
{
  out[0] = static_cast<float>(p[0]);
  out[1] = static_cast<float>(p[1]);
  out[2] = static_cast<float>(p[2]);
  out[3] = uf;
  out[4] = ub;
  out[5] = l;
  if (!shading)
  {
    return out + 6;
  }
  std::copy_n(nf, 3, out + 6);
  std::copy_n(nb, 3, out + 9);
  return out + 12;
}
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::vtkInternals::AppendFan(int outlineCount)
{
  // Thick vertex first, then the outline: a fan of indexed triangles
  // (Wittenbrink's fans: each vertex is sent once).
  const std::uint32_t first = static_cast<std::uint32_t>(this->VertexCount);
  std::uint32_t* index = this->Indices.data() + this->IndexCount;
  for (int k = 0; k < outlineCount; ++k)
  {
    index[3 * k] = first;
    index[3 * k + 1] = first + 1 + static_cast<std::uint32_t>(k);
    index[3 * k + 2] = first + 1 + static_cast<std::uint32_t>((k + 1) % outlineCount);
  }
  this->IndexCount += 3 * static_cast<std::size_t>(outlineCount);
  this->VertexCount += 1 + static_cast<std::size_t>(outlineCount);
  ++this->DrawnTetrahedra;
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::vtkInternals::EmitTable(const bcc::ViewTable& table,
  int type, const double anchorEye[3], std::int64_t base, bool shading)
{
  const bcc::TetrahedronProjection& proj = table.Projection[type];
  if (!proj.Class)
  {
    return;
  }
  const auto& tet = this->Layout.Tetrahedra[type];
  std::int64_t id[4];
  float u[4];
  for (int n = 0; n < 4; ++n)
  {
    id[n] = base + this->VertexDelta[tet[n]];
    u[n] = this->Values[static_cast<std::size_t>(id[n])];
  }
  double uf = 0.0, ub = 0.0;
  float nf[3] = { 0, 0, 0 }, nb[3] = { 0, 0, 0 };
  for (int n = 0; n < 4; ++n)
  {
    uf += proj.Front[n] * u[n];
    ub += proj.Back[n] * u[n];
    if (shading)
    {
      const float* g = &this->Normals[3 * static_cast<std::size_t>(id[n])];
      for (int c = 0; c < 3; ++c)
      {
        nf[c] += static_cast<float>(proj.Front[n]) * g[c];
        nb[c] += static_cast<float>(proj.Back[n]) * g[c];
      }
    }
  }
  const double thick[3] = { anchorEye[0] + table.Thick[type][0],
    anchorEye[1] + table.Thick[type][1], anchorEye[2] + table.Thick[type][2] };
  double outline[4][3];
  const float* outlineNormal[4] = { nullptr, nullptr, nullptr, nullptr };
  for (int k = 0; k < proj.OutlineCount; ++k)
  {
    const int v = tet[proj.Outline[k]];
    for (int c = 0; c < 3; ++c)
    {
      outline[k][c] = anchorEye[c] + table.Vertex[v][c];
    }
    if (shading)
    {
      outlineNormal[k] = &this->Normals[3 * static_cast<std::size_t>(id[proj.Outline[k]])];
    }
  }
  const std::size_t floats = static_cast<std::size_t>(VertexFloats(shading));
  float* out = this->Vertices.data() + this->VertexCount * floats;
  out = WriteVertex(out, thick, static_cast<float>(uf), static_cast<float>(ub),
    static_cast<float>(proj.Thickness), nf, nb, shading);
  for (int k = 0; k < proj.OutlineCount; ++k)
  {
    const float ua = u[proj.Outline[k]];
    out = WriteVertex(out, outline[k], ua, ua, 0.0f, outlineNormal[k], outlineNormal[k], shading);
  }
  this->AppendFan(proj.OutlineCount);
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::vtkInternals::EmitGeneral(int type,
  const double anchorEye[3], const bcc::ViewTable& table, std::int64_t base, bool shading,
  vtkMatrix4x4* projection)
{
  const auto& tet = this->Layout.Tetrahedra[type];
  double eye[4][3], ndc[4][3], w[4];
  std::int64_t id[4];
  float u[4];
  for (int n = 0; n < 4; ++n)
  {
    id[n] = base + this->VertexDelta[tet[n]];
    u[n] = this->Values[static_cast<std::size_t>(id[n])];
    double h[4] = { anchorEye[0] + table.Vertex[tet[n]][0], anchorEye[1] + table.Vertex[tet[n]][1],
      anchorEye[2] + table.Vertex[tet[n]][2], 1.0 };
    std::copy_n(h, 3, eye[n]);
    double q[4];
    projection->MultiplyPoint(h, q);
    if (!(q[3] > 0.0))
    {
      return; // behind the eye: not drawn
    }
    w[n] = q[3];
    ndc[n][0] = q[0] / q[3];
    ndc[n][1] = q[1] / q[3];
    ndc[n][2] = -q[2] / q[3]; // towards the viewer
  }
  bcc::TetrahedronProjection proj;
  if (!bcc::ProjectTetrahedron(ndc, proj))
  {
    return;
  }
  // Perspective-correct barycentrics: NDC weights lambda become eye-space
  // weights lambda_n w_n / sum(lambda_m w_m).
  auto toEye = [&](const double lambda[4], double out[4]) {
    double sum = 0.0;
    for (int n = 0; n < 4; ++n)
    {
      out[n] = lambda[n] * w[n];
      sum += out[n];
    }
    for (int n = 0; n < 4; ++n)
    {
      out[n] /= sum;
    }
  };
  double front[4], back[4];
  toEye(proj.Front, front);
  toEye(proj.Back, back);
  double pf[3] = { 0, 0, 0 }, pb[3] = { 0, 0, 0 };
  double uf = 0.0, ub = 0.0;
  float nf[3] = { 0, 0, 0 }, nb[3] = { 0, 0, 0 };
  for (int n = 0; n < 4; ++n)
  {
    for (int c = 0; c < 3; ++c)
    {
      pf[c] += front[n] * eye[n][c];
      pb[c] += back[n] * eye[n][c];
    }
    uf += front[n] * u[n];
    ub += back[n] * u[n];
    if (shading)
    {
      const float* g = &this->Normals[3 * static_cast<std::size_t>(id[n])];
      for (int c = 0; c < 3; ++c)
      {
        nf[c] += static_cast<float>(front[n]) * g[c];
        nb[c] += static_cast<float>(back[n]) * g[c];
      }
    }
  }
  const float l = static_cast<float>(std::sqrt(vtkMath::Distance2BetweenPoints(pf, pb)));
  const std::size_t floats = static_cast<std::size_t>(VertexFloats(shading));
  float* out = this->Vertices.data() + this->VertexCount * floats;
  out = WriteVertex(out, pf, static_cast<float>(uf), static_cast<float>(ub), l, nf, nb, shading);
  for (int k = 0; k < proj.OutlineCount; ++k)
  {
    const int a = proj.Outline[k];
    const float* na = shading ? &this->Normals[3 * static_cast<std::size_t>(id[a])] : nullptr;
    out = WriteVertex(out, eye[a], u[a], u[a], 0.0f, na, na, shading);
  }
  this->AppendFan(proj.OutlineCount);
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::vtkInternals::Flush(bool shading)
{
  if (this->IndexCount == 0)
  {
    return;
  }
  const std::size_t floats = static_cast<std::size_t>(VertexFloats(shading));
  this->VAO->Bind();
  this->VBO->Upload(this->Vertices.data(), this->VertexCount * floats,
    vtkOpenGLBufferObject::ArrayBuffer);
  this->IBO->Upload(this->Indices.data(), this->IndexCount,
    vtkOpenGLBufferObject::ElementArrayBuffer);
  glDrawRangeElements(GL_TRIANGLES, 0, static_cast<GLuint>(this->VertexCount - 1),
    static_cast<GLsizei>(this->IndexCount), GL_UNSIGNED_INT, nullptr);
  this->IBO->Release();
  this->VAO->Release();
  this->VertexCount = 0;
  this->IndexCount = 0;
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::vtkInternals::Draw(vtkBCCProjectedTetrahedraMapper* self,
  vtkRenderer* renderer, vtkVolume* volume, vtkOpenGLRenderWindow* window, int shadingMode)
{
  vtkOpenGLClearErrorMacro();
  const bool shading = shadingMode != 0;
  vtkVolumeProperty* property = volume->GetProperty();
  if (this->Context != window)
  {
    this->ReleaseGraphicsResources(this->Context);
    this->Context = window;
  }

  // ---- matrices: data -> eye (actual), eye -> clip for the shader
  auto* camera = vtkOpenGLCamera::SafeDownCast(renderer->GetActiveCamera());
  if (!camera)
  {
    vtkErrorWithObjectMacro(self, "The renderer has no OpenGL camera.");
    return;
  }
  vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
  vtkMatrix3x3* normalsUnused;
  camera->GetKeyMatrices(renderer, wcvc, normalsUnused, vcdc, wcdc);
  vtkNew<vtkMatrix4x4> worldToEye, modelToWorld, dataToEye, eyeToClip;
  vtkMatrix4x4::Transpose(wcvc, worldToEye);
  volume->GetModelToWorldMatrix(modelToWorld);
  vtkMatrix4x4::Multiply4x4(worldToEye, modelToWorld, dataToEye);
  vtkMatrix4x4::Transpose(vcdc, eyeToClip);
  const bool perspective = camera->GetParallelProjection() == 0;

  double toView[3][3];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      toView[r][c] = dataToEye->GetElement(r, c);
    }
  }
  bcc::ViewTable table;
  table.Build(this->Layout, this->Spacing, toView);

  // Anchor (0, 0, 0) and the per-index steps in eye space.
  double start[4] = { this->Origin[0] + this->Extent[0] * this->Spacing[0],
    this->Origin[1] + this->Extent[2] * this->Spacing[1],
    this->Origin[2] + this->Extent[4] * this->Spacing[2], 1.0 };
  double eye0[4];
  dataToEye->MultiplyPoint(start, eye0);
  double step[3][3];
  for (int a = 0; a < 3; ++a)
  {
    for (int r = 0; r < 3; ++r)
    {
      step[a][r] = toView[r][a] * this->Spacing[a];
    }
  }
  auto anchorEye = [&](const std::int32_t anchor[3], double out[3]) {
    double ijk[3];
    this->AnchorIndex(anchor, ijk);
    for (int r = 0; r < 3; ++r)
    {
      out[r] = eye0[r] + ijk[0] * step[0][r] + ijk[1] * step[1][r] + ijk[2] * step[2][r];
    }
  };
  // The eye in complex-grid coordinates (perspective), or the side of each
  // axis the viewer is on (orthographic).
  double eyeGrid[3];
  if (perspective)
  {
    vtkNew<vtkMatrix4x4> eyeToData;
    vtkMatrix4x4::Invert(dataToEye, eyeToData);
    const double origin[4] = { 0, 0, 0, 1 };
    double e[4];
    eyeToData->MultiplyPoint(origin, e);
    for (int a = 0; a < 3; ++a)
    {
      eyeGrid[a] = (e[a] / e[3] - start[a]) / this->Spacing[a];
    }
    if (this->IsBCC)
    {
      eyeGrid[2] = (eyeGrid[2] - this->FirstPrimaryPlane) / 2.0;
    }
  }
  else
  {
    for (int a = 0; a < 3; ++a)
    {
      eyeGrid[a] = table.Direction[a] > 0 ? std::numeric_limits<double>::infinity()
                                           : -std::numeric_limits<double>::infinity();
    }
  }

  // ---- GL program
  std::string vs = vtkBCCProjectedTetrahedraVS;
  std::string fs = vtkBCCProjectedTetrahedraFS;
  const std::string defines = "#define BCC_OPTICAL_MODEL " + std::to_string(self->OpticalModel) +
    "\n#define BCC_SHADING " + std::to_string(shadingMode) + "\n";
  vtkShaderProgram::Substitute(vs, "//VTK::BCCDefines::Dec", defines);
  vtkShaderProgram::Substitute(fs, "//VTK::BCCDefines::Dec", defines);
  vtkShaderProgram* program = window->GetShaderCache()->ReadyShaderProgram(vs.c_str(), fs.c_str(), "");
  if (!program)
  {
    vtkErrorWithObjectMacro(self, "Cannot compile the projected-tetrahedra shaders (OpenGL 3.2 needed).");
    return;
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
  this->VAO->ShaderProgramChanged();
  this->VAO->Bind();
  const std::size_t stride = sizeof(float) * static_cast<std::size_t>(VertexFloats(shading));
  bool attributes = this->VAO->AddAttributeArray(program, this->VBO, "vertexEye", 0, stride, VTK_FLOAT, 3, false) &&
    this->VAO->AddAttributeArray(program, this->VBO, "ramp", 3 * sizeof(float), stride, VTK_FLOAT, 3, false);
  if (shading)
  {
    attributes = attributes &&
      this->VAO->AddAttributeArray(program, this->VBO, "normalFront", 6 * sizeof(float), stride, VTK_FLOAT, 3, false) &&
      this->VAO->AddAttributeArray(program, this->VBO, "normalBack", 9 * sizeof(float), stride, VTK_FLOAT, 3, false);
  }
  this->VAO->Release();
  if (!attributes)
  {
    vtkErrorWithObjectMacro(self, "Cannot bind the projected-tetrahedra vertex attributes.");
    return;
  }

  // ---- textures
  if (!this->TransferTexture || this->TransferTextureTime.GetMTime() == 0)
  {
    // The transfer function changes with the classification: rebuild when stale.
    const int bins = this->Samples.Bins;
    std::vector<float> rgba(4 * static_cast<std::size_t>(bins));
    for (int b = 0; b < bins; ++b)
    {
      for (int c = 0; c < 3; ++c)
      {
        rgba[4 * b + c] = this->Samples.Colour[3 * b + c];
      }
      rgba[4 * b + 3] = static_cast<float>(
        std::min<double>(MaxOpticalDepth / this->MaxLength, this->Samples.Extinction[b]));
    }
    if (!this->TransferTexture)
    {
      this->TransferTexture = vtkSmartPointer<vtkTextureObject>::New();
      this->TransferTexture->SetContext(window);
      this->TransferTexture->SetWrapS(vtkTextureObject::ClampToEdge);
      this->TransferTexture->SetWrapT(vtkTextureObject::ClampToEdge);
      this->TransferTexture->SetMinificationFilter(vtkTextureObject::Linear);
      this->TransferTexture->SetMagnificationFilter(vtkTextureObject::Linear);
      this->TransferTexture->SetInternalFormat(GL_RGBA32F);
      this->TransferTexture->SetFormat(GL_RGBA);
    }
    this->TransferTexture->Create2DFromRaw(bins, 1, 4, VTK_FLOAT, rgba.data());
    this->TransferTextureTime.Modified();
  }
  auto make3D = [&](vtkSmartPointer<vtkTextureObject>& texture, const bcc::PreIntegrationTable& t) {
    if (!texture)
    {
      texture = vtkSmartPointer<vtkTextureObject>::New();
      texture->SetContext(window);
      texture->SetWrapS(vtkTextureObject::ClampToEdge);
      texture->SetWrapT(vtkTextureObject::ClampToEdge);
      texture->SetWrapR(vtkTextureObject::ClampToEdge);
      texture->SetMinificationFilter(vtkTextureObject::Linear);
      texture->SetMagnificationFilter(vtkTextureObject::Linear);
      texture->SetInternalFormat(GL_RGBA32F);
      texture->SetFormat(GL_RGBA);
    }
    const int n = t.GetScalarResolution(), m = t.GetLengthResolution();
    return texture->Create3DFromRaw(n, n, m, 4, VTK_FLOAT, const_cast<float*>(t.GetData().data()));
  };
  if (self->OpticalModel == PRE_INTEGRATED &&
    (!this->PreIntegrationTexture || this->PreIntegrationTextureTime.GetMTime() == 0))
  {
    if (!make3D(this->PreIntegrationTexture, this->PreIntegration))
    {
      vtkErrorWithObjectMacro(self, "Cannot create the pre-integration texture.");
      return;
    }
    this->PreIntegrationTextureTime.Modified();
  }
  if (shadingMode == 3 && (!this->DiffuseTexture || this->ShadingTextureTime.GetMTime() == 0))
  {
    if (!make3D(this->DiffuseTexture, this->DiffuseTable) ||
      !make3D(this->SpecularTexture, this->SpecularTable))
    {
      vtkErrorWithObjectMacro(self, "Cannot create the shading textures.");
      return;
    }
    this->ShadingTextureTime.Modified();
  }

  // ---- uniforms
  program->SetUniformMatrix("projection", vcdc);
  program->SetUniformi("perspective", perspective ? 1 : 0);
  this->TransferTexture->Activate();
  program->SetUniformi("transferFunction", this->TransferTexture->GetTextureUnit());
  program->SetUniformf("transferFunctionSize", static_cast<float>(this->Samples.Bins));
  program->SetUniformf("maxLength", static_cast<float>(this->MaxLength));
  if (self->OpticalModel == PRE_INTEGRATED)
  {
    this->PreIntegrationTexture->Activate();
    program->SetUniformi("preIntegration", this->PreIntegrationTexture->GetTextureUnit());
    const float size[3] = { static_cast<float>(this->PreIntegration.GetScalarResolution()),
      static_cast<float>(this->PreIntegration.GetScalarResolution()),
      static_cast<float>(this->PreIntegration.GetLengthResolution()) };
    program->SetUniform3f("preIntegrationSize", size);
  }
  if (shading)
  {
    const EyeLights lights = CollectLights(renderer, worldToEye);
    vtkNew<vtkMatrix3x3> normalMatrix; // inverse transpose of data -> eye, transposed for GL
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        normalMatrix->SetElement(r, c, toView[r][c]);
      }
    }
    normalMatrix->Invert();
    program->SetUniformMatrix("normalMatrix", normalMatrix);
    program->SetUniformi("lightCount", lights.Count);
    program->SetUniform1iv("lightPositional", MaxLights, lights.Positional);
    program->SetUniform3fv("lightVector", MaxLights, lights.Vector);
    program->SetUniform3fv("lightDiffuse", MaxLights, lights.Diffuse);
    program->SetUniform3fv("lightSpecular", MaxLights, lights.Specular);
    program->SetUniformf("ambient", static_cast<float>(property->GetAmbient(0)));
    program->SetUniformf("diffuse", static_cast<float>(property->GetDiffuse(0)));
    program->SetUniformf("specular", static_cast<float>(property->GetSpecular(0)));
    program->SetUniformf("specularPower", static_cast<float>(property->GetSpecularPower(0)));
    if (shadingMode == 3)
    {
      this->DiffuseTexture->Activate();
      this->SpecularTexture->Activate();
      program->SetUniformi("diffuseTable", this->DiffuseTexture->GetTextureUnit());
      program->SetUniformi("specularTable", this->SpecularTexture->GetTextureUnit());
      const float size[3] = { static_cast<float>(this->DiffuseTable.GetScalarResolution()),
        static_cast<float>(this->DiffuseTable.GetScalarResolution()),
        static_cast<float>(this->DiffuseTable.GetLengthResolution()) };
      program->SetUniform3f("shadingTableSize", size);
    }
  }

  // ---- GL state and the floating-point framebuffer
  vtkOpenGLState* ostate = window->GetState();
  int width = 0, height = 0, x0 = 0, y0 = 0;
  renderer->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendSaver(ostate);
  vtkOpenGLState::ScopedglDepthMask depthMaskSaver(ostate);
  vtkOpenGLState::ScopedglViewport viewportSaver(ostate);
  vtkOpenGLState::ScopedglEnableDisable blendSaver2(ostate, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(ostate, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(ostate, GL_CULL_FACE);
  bool useFramebuffer = !this->FramebufferFailed && width > 0 && height > 0;
  bool depthCopied = false;
  if (useFramebuffer)
  {
    if (!this->Framebuffer)
    {
      this->Framebuffer = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      this->Framebuffer->SetContext(window);
    }
    if (this->FramebufferSize[0] != width || this->FramebufferSize[1] != height)
    {
      ostate->PushFramebufferBindings();
      const int depthBits = window->GetDepthBufferSize();
      if (this->Framebuffer->PopulateFramebuffer(
            width, height, true, 1, VTK_FLOAT, true, depthBits > 0 ? depthBits : 24, 0))
      {
        this->FramebufferSize[0] = width;
        this->FramebufferSize[1] = height;
      }
      else
      {
        this->FramebufferFailed = true;
        useFramebuffer = false;
        vtkWarningWithObjectMacro(self, "No floating-point framebuffer: blending in the "
                                        "window's precision.");
      }
      ostate->PopFramebufferBindings();
    }
    if (useFramebuffer)
    {
      ostate->PushFramebufferBindings();
      this->Framebuffer->Bind(vtkOpenGLFramebufferObject::GetDrawMode());
      this->Framebuffer->ActivateDrawBuffer(0);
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
      window->GetShaderCache()->ReadyShaderProgram(program);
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

  // ---- traversal and emission
  vtkNew<vtkTimerLog> traversalTimer;
  traversalTimer->StartTimer();
  // A chunk holds ChunkTetrahedra fans of at most 5 vertices and 4 triangles.
  try
  {
    this->Vertices.resize(ChunkTetrahedra * 5 * static_cast<std::size_t>(VertexFloats(shading)));
    this->Indices.resize(ChunkTetrahedra * 12);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorWithObjectMacro(self, "Out of memory for the vertex chunk.");
    return;
  }
  this->VertexCount = 0;
  this->IndexCount = 0;
  const std::size_t flushVertices = (ChunkTetrahedra - 1) * 5;
  const auto& complexes = this->Structure.Complexes();
  auto emit = [&](const bcc::VisibleComplexes::Complex& c, int type, const double a[3]) {
    const std::int64_t base = this->AnchorSample(c.Anchor[0], c.Anchor[1], c.Anchor[2]);
    if (perspective)
    {
      this->EmitGeneral(type, a, table, base, shading, eyeToClip);
    }
    else
    {
      this->EmitTable(table, type, a, base, shading);
    }
    if (this->VertexCount >= flushVertices)
    {
      this->Flush(shading);
    }
  };
  // Complexes entirely outside the viewport are skipped: a ball around the
  // anchor holding the whole complex, tested against the four side planes
  // of the view frustum (clip-space w +- x >= 0, w +- y >= 0 as planes in
  // eye space; exact for orthographic and perspective cameras).
  double cullRadius = 0.0;
  for (int v = 0; v < this->Layout.NumberOfVertices; ++v)
  {
    cullRadius = std::max(cullRadius,
      std::sqrt(table.Vertex[v][0] * table.Vertex[v][0] + table.Vertex[v][1] * table.Vertex[v][1] +
        table.Vertex[v][2] * table.Vertex[v][2]));
  }
  double planes[4][4];
  for (int k = 0; k < 4; ++k)
  {
    const int row = k / 2;
    const double sign = (k % 2) ? -1.0 : 1.0;
    double length = 0.0;
    for (int c = 0; c < 4; ++c)
    {
      planes[k][c] = eyeToClip->GetElement(3, c) + sign * eyeToClip->GetElement(row, c);
      length += c < 3 ? planes[k][c] * planes[k][c] : 0.0;
    }
    length = std::sqrt(length);
    for (int c = 0; c < 4; ++c)
    {
      planes[k][c] = length > 0.0 ? planes[k][c] / length : 0.0;
    }
  }
  auto offScreen = [&](const double a[3]) {
    for (const auto& plane : planes)
    {
      if (plane[0] * a[0] + plane[1] * a[1] + plane[2] * a[2] + plane[3] < -cullRadius)
      {
        return true;
      }
    }
    return false;
  };
  if (this->IsBCC && self->VisibilityOrder == EXACT)
  {
    // The power order: circumcentres far to near (see the class comment).
    // Each complex's anchor is transformed once; the sorted emission reuses it.
    this->SortKeys.clear();
    this->SortCodes.clear();
    this->AnchorsEye.resize(3 * complexes.size());
    for (std::size_t ci = 0; ci < complexes.size(); ++ci)
    {
      double* a = &this->AnchorsEye[3 * ci];
      anchorEye(complexes[ci].Anchor, a);
      if (offScreen(a))
      {
        continue;
      }
      for (std::uint32_t mask = complexes[ci].Mask; mask; mask &= mask - 1)
      {
        int t = 0;
        while (!((mask >> t) & 1u))
        {
          ++t;
        }
        const double* sp = table.SortPoint[t];
        float key;
        if (perspective)
        {
          const double p[3] = { a[0] + sp[0], a[1] + sp[1], a[2] + sp[2] };
          key = static_cast<float>(-(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
        }
        else
        {
          key = static_cast<float>(a[2] + sp[2]);
        }
        this->SortKeys.push_back(key);
        this->SortCodes.push_back(static_cast<std::uint32_t>(ci * 12 + t));
      }
    }
    bcc::SortByKey(this->SortKeys, this->SortCodes);
    for (std::uint32_t code : this->SortCodes)
    {
      emit(complexes[code / 12], static_cast<int>(code % 12), &this->AnchorsEye[3 * (code / 12)]);
    }
  }
  else
  {
    const int perComplex = this->Layout.TetrahedraPerComplex();
    this->Structure.Traverse(table.Slow, table.Medium, table.Fast, eyeGrid, [&](std::int32_t ci) {
      const auto& c = complexes[ci];
      double a[3];
      anchorEye(c.Anchor, a);
      if (offScreen(a))
      {
        return;
      }
      const int first = this->Layout.FirstTetrahedron(c.State);
      int order[12];
      std::copy_n(table.Order[this->IsBCC ? 0 : c.State], perComplex, order);
      if (perspective && !this->IsBCC)
      {
        // Inside a cube: corner tetrahedra whose face plane hides them from
        // the eye first, then the central one, then the others.
        double local[3];
        for (int k = 0; k < 3; ++k)
        {
          local[k] = eyeGrid[k] - c.Anchor[k];
        }
        int n = 0;
        int nearOnes[4], nearCount = 0;
        for (int t = 1; t < 5; ++t)
        {
          const int corner = this->Layout.Tetrahedra[first + t][0];
          double sum = 0.0;
          for (int k = 0; k < 3; ++k)
          {
            const int ck = (corner >> k) & 1;
            sum += ck ? (1.0 - local[k]) : local[k];
          }
          if (sum < 1.0)
          {
            nearOnes[nearCount++] = first + t;
          }
          else
          {
            order[n++] = first + t;
          }
        }
        order[n++] = first;
        for (int k = 0; k < nearCount; ++k)
        {
          order[n++] = nearOnes[k];
        }
      }
      for (int k = 0; k < perComplex; ++k)
      {
        const int type = order[k];
        if ((c.Mask >> (type - first)) & 1u)
        {
          emit(c, type, a);
        }
      }
    });
  }
  this->Flush(shading);
  traversalTimer->StopTimer();
  this->TraversalTime = traversalTimer->GetElapsedTime();
  this->Axes[0] = table.Slow;
  this->Axes[1] = table.Medium;
  this->Axes[2] = table.Fast;

  // ---- restore
  this->TransferTexture->Deactivate();
  if (self->OpticalModel == PRE_INTEGRATED)
  {
    this->PreIntegrationTexture->Deactivate();
  }
  if (shadingMode == 3)
  {
    this->DiffuseTexture->Deactivate();
    this->SpecularTexture->Deactivate();
  }
  if (useFramebuffer)
  {
    this->Framebuffer->Bind(vtkOpenGLFramebufferObject::GetReadMode());
    ostate->PopDrawFramebufferBinding();
    ostate->vtkglBlitFramebuffer(0, 0, width, height, x0, y0, x0 + width, y0 + height,
      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    ostate->PopReadFramebufferBinding();
  }
  vtkOpenGLCheckErrorMacro("failed after vtkBCCProjectedTetrahedraMapper::Draw");
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::RenderVolume(
  vtkRenderer* renderer, vtkVolume* volume, vtkImageData* image, vtkDataArray* scalars)
{
  vtkInternals& in = *this->Internals;
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkVolumeProperty* property = volume->GetProperty();
  // ---- input analysis
  if (in.Input != image || in.InputTime < image->GetMTime() || in.Scalars != scalars ||
    in.ScalarsTime < scalars->GetMTime() || !in.Valid)
  {
    in.Input = image;
    in.InputTime = image->GetMTime();
    in.Scalars = scalars;
    in.ScalarsTime = scalars->GetMTime();
    if (!in.Analyse(image, scalars))
    {
      vtkErrorMacro("Cannot render this input: it has no samples, its scalars do not match "
                    "its points, or it is too large for memory.");
      return;
    }
  }
  if (in.TetrahedronCount == 0)
  {
    return; // one-plane volumes and the like have no cells: nothing to draw
  }

  // ---- classification. The visibility structure depends on the opacity
  // function only (and the data); the sampled transfer function and the
  // tables on colour, opacity and unit distance. Each is rebuilt when what it
  // depends on changed (toggling Shade or lighting rebuilds nothing).
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  vtkObject* colourFunction = property->GetColorChannels(0) == 1
    ? static_cast<vtkObject*>(property->GetGrayTransferFunction(0))
    : static_cast<vtkObject*>(property->GetRGBTransferFunction(0));
  const double unitDistance = property->GetScalarOpacityUnitDistance(0);
  const ClassificationKey visibilityKey = { opacity, opacity ? opacity->GetMTime() : 0, 0, 0.0 };
  const ClassificationKey samplesKey = { colourFunction,
    colourFunction ? colourFunction->GetMTime() : 0, property->GetColorChannels(0), unitDistance };
  const bool visibilityChanged = !in.StructureValid || in.VisibilityKey != visibilityKey;
  if (visibilityChanged || in.SamplesKey != samplesKey)
  {
    in.SamplesKey = samplesKey;
    in.PreIntegrationValid = false;
    in.ShadingTablesValid = false;
    in.TransferTextureTime = vtkTimeStamp();
    const int bins = TransferFunctionBins;
    in.Samples.Bins = bins;
    in.Samples.Colour.assign(3 * bins, 0.0f);
    in.Samples.Extinction.assign(bins, 0.0f);
    const double lo = in.Range[0], hi = in.Range[1];
    vtkColorTransferFunction* colour = property->GetRGBTransferFunction(0);
    vtkPiecewiseFunction* grey =
      property->GetColorChannels(0) == 1 ? property->GetGrayTransferFunction(0) : nullptr;
    for (int b = 0; b < bins; ++b)
    {
      const double s = lo + (hi - lo) * bcc::BinCentre(b, bins);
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
        in.Samples.Colour[3 * b + c] = static_cast<float>(std::min(1.0, std::max(0.0, rgb[c])));
      }
      const double alpha = opacity ? opacity->GetValue(s) : 1.0;
      in.Samples.Extinction[b] =
        static_cast<float>(bcc::ExtinctionFromOpacity(alpha, unitDistance > 0 ? unitDistance : 1.0));
    }
  }
  if (visibilityChanged)
  {
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    in.VisibilityKey = visibilityKey;
    const double lo = in.Range[0], hi = in.Range[1];
    // Visibility: bin b of [0, 1] is visible when the opacity is non-zero at
    // either end or at any transfer-function node inside it.
    std::vector<char> visible(VisibilityBins, 0);
    for (int b = 0; b <= VisibilityBins; ++b)
    {
      const double s = lo + (hi - lo) * b / static_cast<double>(VisibilityBins);
      if ((opacity ? opacity->GetValue(s) : 1.0) > 0.0)
      {
        if (b < VisibilityBins)
        {
          visible[b] = 1;
        }
        if (b > 0)
        {
          visible[b - 1] = 1;
        }
      }
    }
    if (opacity)
    {
      double node[4];
      for (int k = 0; k < opacity->GetSize(); ++k)
      {
        opacity->GetNodeValue(k, node);
        const double u = (node[0] - lo) / (hi - lo);
        if (node[1] > 0.0 && u >= 0.0 && u <= 1.0)
        {
          visible[std::min(VisibilityBins - 1, static_cast<int>(u * VisibilityBins))] = 1;
        }
      }
    }
    in.VisibleBinsPrefix.assign(VisibilityBins + 1, 0);
    for (int b = 0; b < VisibilityBins; ++b)
    {
      in.VisibleBinsPrefix[b + 1] = in.VisibleBinsPrefix[b] + visible[b];
    }
    const std::int32_t* prefix = in.VisibleBinsPrefix.data();
    auto visibleRange = [prefix](float a, float b) {
      const float lo2 = std::min(a, b), hi2 = std::max(a, b);
      const int b0 = std::min(VisibilityBins - 1, std::max(0, static_cast<int>(lo2 * VisibilityBins)));
      const int b1 = std::min(VisibilityBins - 1, std::max(0, static_cast<int>(hi2 * VisibilityBins)));
      return prefix[b1 + 1] - prefix[b0] > 0;
    };
    const float* values = in.Values.data();
    std::vector<char> vertexUsed;
    try
    {
      vertexUsed.assign(in.Values.size(), 0);
    }
    catch (const std::bad_alloc&)
    {
      vtkErrorMacro("Out of memory building the visibility structure.");
      return;
    }
    const bcc::ComplexLayout& layout = in.Layout;
    in.Structure.Build(in.ComplexCount,
      [&](std::int64_t i, std::int64_t j, std::int64_t k, int& state) -> std::uint32_t {
        const std::int32_t anchor[3] = { static_cast<std::int32_t>(i),
          static_cast<std::int32_t>(j), static_cast<std::int32_t>(k) };
        const std::int64_t base = in.AnchorSample(i, j, k);
        state = layout.IsBCC
          ? 0
          : static_cast<int>((i + j + k + in.Extent[0] + in.Extent[2] + in.Extent[4]) & 1);
        // Which complex vertices exist (only border complexes lose some).
        bool inside[11];
        const bool border = i == 0 || j == 0 || k == 0 || i + 1 >= in.ComplexCount[0] ||
          j + 1 >= in.ComplexCount[1] || k + 1 >= in.ComplexCount[2];
        for (int v = 0; v < layout.NumberOfVertices; ++v)
        {
          inside[v] = !border || in.VertexInside(anchor, v);
        }
        std::uint32_t mask = 0;
        const int first = layout.FirstTetrahedron(state);
        for (int t = 0; t < layout.TetrahedraPerComplex(); ++t)
        {
          const auto& tet = layout.Tetrahedra[first + t];
          if (!inside[tet[0]] || !inside[tet[1]] || !inside[tet[2]] || !inside[tet[3]])
          {
            continue;
          }
          float umin = std::numeric_limits<float>::infinity(), umax = -umin;
          bool finite = true;
          for (int c = 0; c < 4; ++c)
          {
            const float u = values[base + in.VertexDelta[tet[c]]];
            finite = finite && std::isfinite(u);
            umin = std::min(umin, u);
            umax = std::max(umax, u);
          }
          if (finite && visibleRange(umin, umax))
          {
            mask |= 1u << t;
            for (int c = 0; c < 4; ++c)
            {
              vertexUsed[static_cast<std::size_t>(base + in.VertexDelta[tet[c]])] = 1;
            }
          }
        }
        return mask;
      });
    in.ComplexVertices = std::count(vertexUsed.begin(), vertexUsed.end(), 1);
    in.StructureValid = true;
    timer->StopTimer();
    in.StructureTime = timer->GetElapsedTime();
  }

  const bool shading = property->GetShade(0) != 0;
  if (shading && (!in.NormalsValid || in.NormalsMethod != this->GradientMethod))
  {
    in.PrepareNormals(image, this->GradientArrayName, this->GradientMethod);
    if (!in.NormalsValid)
    {
      return;
    }
  }
  const int shadingMode = shading ? this->ShadingModel + 1 : 0;

  if (this->OpticalModel == PRE_INTEGRATED &&
    (!in.PreIntegrationValid || in.PreIntegrationSize[0] != this->PreIntegrationScalarResolution ||
      in.PreIntegrationSize[1] != this->PreIntegrationLengthResolution))
  {
    try
    {
      in.PreIntegration.Build(in.Samples, this->PreIntegrationScalarResolution,
        this->PreIntegrationLengthResolution, in.MaxLength);
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("Cannot build the pre-integration table: " << e.what());
      return;
    }
    in.PreIntegrationSize[0] = this->PreIntegrationScalarResolution;
    in.PreIntegrationSize[1] = this->PreIntegrationLengthResolution;
    in.PreIntegrationValid = true;
    in.PreIntegrationTextureTime = vtkTimeStamp();
  }
  if (shadingMode == 3)
  {
    double extinction = this->ShadingExtinction;
    if (!(extinction > 0.0))
    {
      double sum = 0.0;
      int count = 0;
      for (float tau : in.Samples.Extinction)
      {
        if (tau > 0.0f && std::isfinite(tau))
        {
          sum += tau;
          ++count;
        }
      }
      extinction = count ? sum / count : 1.0;
    }
    if (!in.ShadingTablesValid || in.ShadingTablesExtinction != extinction)
    {
      try
      {
        const int n = std::min(64, this->PreIntegrationScalarResolution);
        in.DiffuseTable.Build(bcc::MakeShadingTermSamples(1.0, extinction, TransferFunctionBins), n,
          this->PreIntegrationLengthResolution, in.MaxLength);
        in.SpecularTable = in.DiffuseTable;
      }
      catch (const std::exception& e)
      {
        vtkErrorMacro("Cannot build the shading tables: " << e.what());
        return;
      }
      in.ShadingTablesExtinction = extinction;
      in.ShadingTablesValid = true;
      in.ShadingTextureTime = vtkTimeStamp();
    }
  }

  in.Draw(this, renderer, volume, window, shadingMode);
}
