#include "vtkBCCProjectedTetrahedraMapper.h"

#include "bccCellProjection.h"
#include "bccFanEmitter.h"
#include "bccLattice.h"
#include "bccPreIntegration.h"
#include "vtkBCCAllocation.h"
#include "vtkBCCGradientFilter.h"
#include "vtkBCCImageData.h"
#include "vtkBCCProjectedTetrahedraGL.h"
#include "vtkBCCTransferFunctionTable.h"
#include "vtkBCCVolumeMapperHelper.h"

#include "vtkColorTransferFunction.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBCCProjectedTetrahedraMapper);

// The mapper's parts: vtkInternals holds the input analysis, the
// classification (visibility structure, sampled transfer function, tables)
// and the traversal of a frame; bccFanEmitter.h turns the visited tetrahedra
// into fans; vtkBCCProjectedTetrahedraGL owns everything OpenGL.

namespace
{
// Bins of the sampled transfer function (pre-integration, visibility).
constexpr int TransferFunctionBins = 256;
constexpr int VisibilityBins = 1024;
// Tetrahedra per vertex upload.
constexpr std::size_t ChunkTetrahedra = 16384;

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

/**
 * The geometry of one frame: data -> eye, the per-view table, the eye-space
 * position of anchor (0, 0, 0) and the steps per index, the eye in
 * complex-grid coordinates, and the side planes of the view frustum.
 */
struct FrameView
{
  vtkNew<vtkMatrix4x4> WorldToEye, DataToEye, EyeToClip;
  vtkMatrix4x4* Projection = nullptr; // eye -> clip for the shader (GL's transposed)
  double EyeToClipRows[4][4];         // eye -> clip, row-major
  bool Perspective = false;
  double ToView[3][3];
  bcc::ViewTable Table;
  double Eye0[3];
  double Step[3][3];
  // The eye in complex-grid coordinates (perspective), or the side of each
  // axis the viewer is on (orthographic).
  double EyeGrid[3];
  double CullRadius = 0.0;
  double Planes[4][4];

  /** Eye-space position of index-space (i, j, k) (relative to the extent start). */
  void IndexToEye(const double ijk[3], double out[3]) const
  {
    for (int r = 0; r < 3; ++r)
    {
      out[r] = this->Eye0[r] + ijk[0] * this->Step[0][r] + ijk[1] * this->Step[1][r] +
        ijk[2] * this->Step[2][r];
    }
  }

  /** Is the complex whose anchor lies at `a` (eye space) entirely off screen? */
  bool OffScreen(const double a[3]) const
  {
    for (const auto& plane : this->Planes)
    {
      if (plane[0] * a[0] + plane[1] * a[1] + plane[2] * a[2] + plane[3] < -this->CullRadius)
      {
        return true;
      }
    }
    return false;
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
  // A piece of a split volume draws the tetrahedra it owns only.
  bcc::PieceOwnership Ownership;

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

  // ---- statistics and timings
  std::int64_t DrawnTetrahedra = 0;
  int Axes[3] = { 2, 1, 0 }; // slow, medium, fast of the last frame
  double StructureTime = 0.0, TraversalTime = 0.0, RenderTime = 0.0;

  // ---- OpenGL resources
  vtkBCCProjectedTetrahedraGL GL;

  // ---- per frame: a chunk of fans, the exact order's sort
  bcc::FanStream Fans;
  std::vector<float> SortKeys;
  std::vector<double> AnchorsEye; // eye-space anchor of every visible complex (exact order)
  std::vector<std::uint32_t> SortCodes;

  /** Analyses the input: lattice, scalars, layout. False when it cannot be drawn. */
  bool Analyse(vtkImageData* image, vtkDataArray* scalars);
  /** Unit normals from the gradient array or an estimator (sets NormalsValid). */
  void PrepareNormals(
    vtkImageData* image, const std::string& arrayName, int method, vtkCommand* progress);

  /** Samples the colour and extinction of the property over Range. */
  void SampleTransferFunction(vtkVolumeProperty* property);
  /** Rebuilds the visibility structure for the opacity function. False when out of memory. */
  bool BuildVisibility(vtkPiecewiseFunction* opacity);
  /** Rebuilds the stale pre-integration and shading tables. False (after an error) on failure. */
  bool UpdateTables(vtkBCCProjectedTetrahedraMapper* self, int shadingMode,
    vtkBCCVolumeMapperHelper::FrameProgress& progress, int stage);

  /** The frame's matrices, view table, eye and frustum. False without an OpenGL camera. */
  bool SetUpView(vtkRenderer* renderer, vtkVolume* volume, FrameView& view) const;
  /** Orders, projects and draws the visible tetrahedra. */
  void Draw(vtkBCCProjectedTetrahedraMapper* self, vtkRenderer* renderer, vtkVolume* volume,
    vtkOpenGLRenderWindow* window, int shadingMode);
  /** Visits the visible tetrahedra on screen in the power order (BCC, EXACT):
   * emit(complex, type, anchorEye). */
  template <typename Emit>
  void VisitExactOrder(const FrameView& view, Emit&& emit);
  /** Visits them complex after complex, back to front (thesis 5.4). */
  template <typename Emit>
  void VisitTraversalOrder(const FrameView& view, Emit&& emit);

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
  /** Eye-space position of an anchor in `view`. */
  void AnchorEye(const FrameView& view, const std::int32_t a[3], double out[3]) const
  {
    double ijk[3];
    this->AnchorIndex(a, ijk);
    view.IndexToEye(ijk, out);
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
  this->Internals->GL.ReleaseGraphicsResources(window);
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
  std::string ownershipError;
  if (!vtkBCCImageData::GetPieceOwnership(image, in->Ownership, &ownershipError))
  {
    vtkGenericWarningMacro("Cannot tell which tetrahedra this piece owns ("
      << ownershipError << "): drawing all of them.");
    in->Ownership = bcc::PieceOwnership();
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
  vtkImageData* image, const std::string& arrayName, int method, vtkCommand* progress)
{
  this->NormalsValid = false;
  const std::size_t n = this->Values.size();
  vtkDataArray* gradient = arrayName.empty() ? nullptr : image->GetPointData()->GetArray(arrayName.c_str());
  vtkSmartPointer<vtkDataArray> estimated;
  if (!gradient || gradient->GetNumberOfComponents() != 3 ||
    static_cast<std::size_t>(gradient->GetNumberOfTuples()) != n)
  {
    estimated = vtkBCCVolumeMapperHelper::EstimateGradients(image, this->Scalars, method, progress);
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
bool vtkBCCProjectedTetrahedraMapper::vtkInternals::SetUpView(
  vtkRenderer* renderer, vtkVolume* volume, FrameView& view) const
{
  // Matrices: data -> eye (actual), eye -> clip for the shader.
  auto* camera = vtkOpenGLCamera::SafeDownCast(renderer->GetActiveCamera());
  if (!camera)
  {
    return false;
  }
  vtkMatrix4x4 *wcvc, *vcdc, *wcdc;
  vtkMatrix3x3* normalsUnused;
  camera->GetKeyMatrices(renderer, wcvc, normalsUnused, vcdc, wcdc);
  vtkNew<vtkMatrix4x4> modelToWorld;
  vtkMatrix4x4::Transpose(wcvc, view.WorldToEye);
  volume->GetModelToWorldMatrix(modelToWorld);
  vtkMatrix4x4::Multiply4x4(view.WorldToEye, modelToWorld, view.DataToEye);
  vtkMatrix4x4::Transpose(vcdc, view.EyeToClip);
  view.Projection = vcdc;
  for (int r = 0; r < 4; ++r)
  {
    for (int c = 0; c < 4; ++c)
    {
      view.EyeToClipRows[r][c] = view.EyeToClip->GetElement(r, c);
    }
  }
  view.Perspective = camera->GetParallelProjection() == 0;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      view.ToView[r][c] = view.DataToEye->GetElement(r, c);
    }
  }
  view.Table.Build(this->Layout, this->Spacing, view.ToView);

  // Anchor (0, 0, 0) and the per-index steps in eye space.
  const double start[4] = { this->Origin[0] + this->Extent[0] * this->Spacing[0],
    this->Origin[1] + this->Extent[2] * this->Spacing[1],
    this->Origin[2] + this->Extent[4] * this->Spacing[2], 1.0 };
  double eye0[4];
  view.DataToEye->MultiplyPoint(start, eye0);
  std::copy_n(eye0, 3, view.Eye0);
  for (int a = 0; a < 3; ++a)
  {
    for (int r = 0; r < 3; ++r)
    {
      view.Step[a][r] = view.ToView[r][a] * this->Spacing[a];
    }
  }
  if (view.Perspective)
  {
    vtkNew<vtkMatrix4x4> eyeToData;
    vtkMatrix4x4::Invert(view.DataToEye, eyeToData);
    const double origin[4] = { 0, 0, 0, 1 };
    double e[4];
    eyeToData->MultiplyPoint(origin, e);
    for (int a = 0; a < 3; ++a)
    {
      view.EyeGrid[a] = (e[a] / e[3] - start[a]) / this->Spacing[a];
    }
    if (this->IsBCC)
    {
      view.EyeGrid[2] = (view.EyeGrid[2] - this->FirstPrimaryPlane) / 2.0;
    }
  }
  else
  {
    for (int a = 0; a < 3; ++a)
    {
      view.EyeGrid[a] = view.Table.Direction[a] > 0 ? std::numeric_limits<double>::infinity()
                                                    : -std::numeric_limits<double>::infinity();
    }
  }

  // Culling: a ball around the anchor holding the whole complex, tested
  // against the four side planes of the view frustum (clip-space w +- x >= 0,
  // w +- y >= 0 as planes in eye space; exact for orthographic and
  // perspective cameras).
  view.CullRadius = 0.0;
  for (int v = 0; v < this->Layout.NumberOfVertices; ++v)
  {
    const double* p = view.Table.Vertex[v];
    view.CullRadius = std::max(view.CullRadius, std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]));
  }
  for (int k = 0; k < 4; ++k)
  {
    const int row = k / 2;
    const double sign = (k % 2) ? -1.0 : 1.0;
    double length = 0.0;
    for (int c = 0; c < 4; ++c)
    {
      view.Planes[k][c] = view.EyeToClipRows[3][c] + sign * view.EyeToClipRows[row][c];
      length += c < 3 ? view.Planes[k][c] * view.Planes[k][c] : 0.0;
    }
    length = std::sqrt(length);
    for (int c = 0; c < 4; ++c)
    {
      view.Planes[k][c] = length > 0.0 ? view.Planes[k][c] / length : 0.0;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
template <typename Emit>
void vtkBCCProjectedTetrahedraMapper::vtkInternals::VisitExactOrder(
  const FrameView& view, Emit&& emit)
{
  // The power order: circumcentres far to near (see the class comment).
  // Each complex's anchor is transformed once; the sorted emission reuses it.
  const auto& complexes = this->Structure.Complexes();
  const bcc::ViewTable& table = view.Table;
  this->SortKeys.clear();
  this->SortCodes.clear();
  this->AnchorsEye.resize(3 * complexes.size());
  for (std::size_t ci = 0; ci < complexes.size(); ++ci)
  {
    double* a = &this->AnchorsEye[3 * ci];
    this->AnchorEye(view, complexes[ci].Anchor, a);
    if (view.OffScreen(a))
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
      if (view.Perspective)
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

//------------------------------------------------------------------------------
template <typename Emit>
void vtkBCCProjectedTetrahedraMapper::vtkInternals::VisitTraversalOrder(
  const FrameView& view, Emit&& emit)
{
  const auto& complexes = this->Structure.Complexes();
  const bcc::ViewTable& table = view.Table;
  const int perComplex = this->Layout.TetrahedraPerComplex();
  this->Structure.Traverse(table.Slow, table.Medium, table.Fast, view.EyeGrid, [&](std::int32_t ci) {
    const auto& c = complexes[ci];
    double a[3];
    this->AnchorEye(view, c.Anchor, a);
    if (view.OffScreen(a))
    {
      return;
    }
    const int first = this->Layout.FirstTetrahedron(c.State);
    int order[12];
    std::copy_n(table.Order[this->IsBCC ? 0 : c.State], perComplex, order);
    if (view.Perspective && !this->IsBCC)
    {
      // Inside a cube: corner tetrahedra whose face plane hides them from
      // the eye first, then the central one, then the others.
      double local[3];
      for (int k = 0; k < 3; ++k)
      {
        local[k] = view.EyeGrid[k] - c.Anchor[k];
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

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::vtkInternals::Draw(vtkBCCProjectedTetrahedraMapper* self,
  vtkRenderer* renderer, vtkVolume* volume, vtkOpenGLRenderWindow* window, int shadingMode)
{
  vtkOpenGLClearErrorMacro();
  const bool shading = shadingMode != vtkBCCProjectedTetrahedraGL::SHADING_OFF;
  vtkVolumeProperty* property = volume->GetProperty();
  vtkBCCProjectedTetrahedraGL& gl = this->GL;
  gl.UseContext(window);
  FrameView view;
  if (!this->SetUpView(renderer, volume, view))
  {
    vtkErrorWithObjectMacro(self, "The renderer has no OpenGL camera.");
    return;
  }

  // ---- program, textures, uniforms
  const bool preIntegrated = self->OpticalModel == PRE_INTEGRATED;
  const bool shadingTables =
    shadingMode == vtkBCCProjectedTetrahedraGL::SHADING_PRE_INTEGRATED_GOURAUD;
  if (!gl.ReadyProgram(self, self->OpticalModel, shadingMode) ||
    !gl.UploadTextures(self, this->Samples, this->MaxLength,
      preIntegrated ? &this->PreIntegration : nullptr,
      shadingTables ? &this->DiffuseTable : nullptr, shadingTables ? &this->SpecularTable : nullptr))
  {
    return;
  }
  vtkBCCProjectedTetrahedraGL::Uniforms uniforms;
  uniforms.Projection = view.Projection;
  uniforms.Perspective = view.Perspective;
  uniforms.MaxLength = this->MaxLength;
  vtkBCCProjectedTetrahedraGL::Lights lights;
  vtkNew<vtkMatrix3x3> normalMatrix; // inverse transpose of data -> eye, transposed for GL
  if (shading)
  {
    lights = vtkBCCProjectedTetrahedraGL::CollectLights(renderer, view.WorldToEye);
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        normalMatrix->SetElement(r, c, view.ToView[r][c]);
      }
    }
    normalMatrix->Invert();
    uniforms.NormalMatrix = normalMatrix;
    uniforms.EyeLights = &lights;
    uniforms.Ambient = property->GetAmbient(0);
    uniforms.Diffuse = property->GetDiffuse(0);
    uniforms.Specular = property->GetSpecular(0);
    uniforms.SpecularPower = property->GetSpecularPower(0);
  }
  gl.SetUniforms(uniforms);

  {
    vtkBCCProjectedTetrahedraGL::BlendPass pass(gl, self, renderer, window);

    // ---- traversal and emission
    vtkNew<vtkTimerLog> traversalTimer;
    traversalTimer->StartTimer();
    try
    {
      this->Fans.Allocate(ChunkTetrahedra, shading);
    }
    catch (const std::bad_alloc&)
    {
      gl.DeactivateTextures();
      vtkErrorWithObjectMacro(self, "Out of memory for the vertex chunk.");
      return;
    }
    bcc::FanSource source;
    source.Layout = &this->Layout;
    source.VertexDelta = this->VertexDelta;
    source.Values = this->Values.data();
    source.Normals = shading ? this->Normals.data() : nullptr;
    const bcc::OrthographicFanEmitter orthographic(source, view.Table);
    const bcc::PerspectiveFanEmitter perspective(source, view.Table, view.EyeToClipRows);
    auto emit = [&](const bcc::VisibleComplexes::Complex& c, int type, const double a[3]) {
      const std::int64_t base = this->AnchorSample(c.Anchor[0], c.Anchor[1], c.Anchor[2]);
      if (view.Perspective)
      {
        perspective.Emit(type, a, base, this->Fans);
      }
      else
      {
        orthographic.Emit(type, a, base, this->Fans);
      }
      if (this->Fans.Full())
      {
        gl.Draw(this->Fans);
      }
    };
    if (this->IsBCC && self->VisibilityOrder == EXACT)
    {
      this->VisitExactOrder(view, emit);
    }
    else
    {
      this->VisitTraversalOrder(view, emit);
    }
    gl.Draw(this->Fans);
    traversalTimer->StopTimer();
    this->TraversalTime = traversalTimer->GetElapsedTime();
    this->DrawnTetrahedra = this->Fans.GetFanCount();
    this->Axes[0] = view.Table.Slow;
    this->Axes[1] = view.Table.Medium;
    this->Axes[2] = view.Table.Fast;
    gl.DeactivateTextures();
  } // the pass copies the framebuffer back and restores the GL state
  vtkOpenGLCheckErrorMacro("failed after vtkBCCProjectedTetrahedraMapper::Draw");
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::vtkInternals::SampleTransferFunction(
  vtkVolumeProperty* property)
{
  this->PreIntegrationValid = false;
  this->ShadingTablesValid = false;
  this->GL.InvalidateTransferFunction();
  vtkBCCTransferFunctionTable::TabulateColourAndExtinction(
    property, 0, this->Range[0], this->Range[1], TransferFunctionBins, this->Samples);
}

//------------------------------------------------------------------------------
bool vtkBCCProjectedTetrahedraMapper::vtkInternals::BuildVisibility(vtkPiecewiseFunction* opacity)
{
  const double lo = this->Range[0], hi = this->Range[1];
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
        visible[bcc::BinOf(u, VisibilityBins)] = 1;
      }
    }
  }
  this->VisibleBinsPrefix.assign(VisibilityBins + 1, 0);
  for (int b = 0; b < VisibilityBins; ++b)
  {
    this->VisibleBinsPrefix[b + 1] = this->VisibleBinsPrefix[b] + visible[b];
  }
  const std::int32_t* prefix = this->VisibleBinsPrefix.data();
  auto visibleRange = [prefix](float a, float b) {
    const float lo2 = std::min(a, b), hi2 = std::max(a, b);
    const int b0 = bcc::BinOf(lo2, VisibilityBins);
    const int b1 = bcc::BinOf(hi2, VisibilityBins);
    return prefix[b1 + 1] - prefix[b0] > 0;
  };
  const float* values = this->Values.data();
  std::vector<char> vertexUsed;
  try
  {
    vertexUsed.assign(this->Values.size(), 0);
  }
  catch (const std::bad_alloc&)
  {
    return false;
  }
  const bcc::ComplexLayout& layout = this->Layout;
  const bool ownsAll = this->Ownership.OwnsAll();
  this->Structure.Build(this->ComplexCount,
    [&](std::int64_t i, std::int64_t j, std::int64_t k, int& state) -> std::uint32_t {
      const std::int32_t anchor[3] = { static_cast<std::int32_t>(i), static_cast<std::int32_t>(j),
        static_cast<std::int32_t>(k) };
      const std::int64_t base = this->AnchorSample(i, j, k);
      state = layout.IsBCC
        ? 0
        : static_cast<int>((i + j + k + this->Extent[0] + this->Extent[2] + this->Extent[4]) & 1);
      // Which complex vertices exist (only border complexes lose some).
      bool inside[11];
      const bool border = i == 0 || j == 0 || k == 0 || i + 1 >= this->ComplexCount[0] ||
        j + 1 >= this->ComplexCount[1] || k + 1 >= this->ComplexCount[2];
      for (int v = 0; v < layout.NumberOfVertices; ++v)
      {
        inside[v] = !border || this->VertexInside(anchor, v);
      }
      std::uint32_t mask = 0;
      const int first = layout.FirstTetrahedron(state);
      double anchorIndex[3];
      this->AnchorIndex(anchor, anchorIndex);
      for (int t = 0; t < layout.TetrahedraPerComplex(); ++t)
      {
        const auto& tet = layout.Tetrahedra[first + t];
        if (!inside[tet[0]] || !inside[tet[1]] || !inside[tet[2]] || !inside[tet[3]])
        {
          continue;
        }
        if (!ownsAll)
        {
          // The lowest absolute storage index of the vertices, per axis.
          bcc::Index lowest[3];
          for (int a = 0; a < 3; ++a)
          {
            int d = layout.Index[tet[0]][a];
            for (int c = 1; c < 4; ++c)
            {
              d = std::min(d, layout.Index[tet[c]][a]);
            }
            lowest[a] = this->Extent[2 * a] + static_cast<bcc::Index>(anchorIndex[a]) + d;
          }
          if (!this->Ownership.OwnsLowestIndex(lowest))
          {
            continue;
          }
        }
        float umin = std::numeric_limits<float>::infinity(), umax = -umin;
        bool finite = true;
        for (int c = 0; c < 4; ++c)
        {
          const float u = values[base + this->VertexDelta[tet[c]]];
          finite = finite && std::isfinite(u);
          umin = std::min(umin, u);
          umax = std::max(umax, u);
        }
        if (finite && visibleRange(umin, umax))
        {
          mask |= 1u << t;
          for (int c = 0; c < 4; ++c)
          {
            vertexUsed[static_cast<std::size_t>(base + this->VertexDelta[tet[c]])] = 1;
          }
        }
      }
      return mask;
    });
  this->ComplexVertices = std::count(vertexUsed.begin(), vertexUsed.end(), 1);
  this->StructureValid = true;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCProjectedTetrahedraMapper::vtkInternals::UpdateTables(
  vtkBCCProjectedTetrahedraMapper* self, int shadingMode,
  vtkBCCVolumeMapperHelper::FrameProgress& progress, int stage)
{
  const int scalarResolution = self->PreIntegrationScalarResolution;
  const int lengthResolution = self->PreIntegrationLengthResolution;
  if (self->OpticalModel == PRE_INTEGRATED &&
    (!this->PreIntegrationValid || this->PreIntegrationSize[0] != scalarResolution ||
      this->PreIntegrationSize[1] != lengthResolution))
  {
    progress.Begin(stage);
    try
    {
      this->PreIntegration.Build(this->Samples, scalarResolution, lengthResolution, this->MaxLength);
    }
    catch (const std::exception& e)
    {
      vtkErrorWithObjectMacro(self, "Cannot build the pre-integration table: " << e.what());
      return false;
    }
    this->PreIntegrationSize[0] = scalarResolution;
    this->PreIntegrationSize[1] = lengthResolution;
    this->PreIntegrationValid = true;
    this->GL.InvalidatePreIntegration();
  }
  if (shadingMode != vtkBCCProjectedTetrahedraGL::SHADING_PRE_INTEGRATED_GOURAUD)
  {
    return true;
  }
  double extinction = self->ShadingExtinction;
  if (!(extinction > 0.0))
  {
    double sum = 0.0;
    int count = 0;
    for (float tau : this->Samples.Extinction)
    {
      if (tau > 0.0f && std::isfinite(tau))
      {
        sum += tau;
        ++count;
      }
    }
    extinction = count ? sum / count : 1.0;
  }
  if (!this->ShadingTablesValid || this->ShadingTablesExtinction != extinction)
  {
    progress.Begin(stage);
    try
    {
      const int n = std::min(64, scalarResolution);
      this->DiffuseTable.Build(bcc::MakeShadingTermSamples(1.0, extinction, TransferFunctionBins),
        n, lengthResolution, this->MaxLength);
      this->SpecularTable = this->DiffuseTable;
    }
    catch (const std::exception& e)
    {
      vtkErrorWithObjectMacro(self, "Cannot build the shading tables: " << e.what());
      return false;
    }
    this->ShadingTablesExtinction = extinction;
    this->ShadingTablesValid = true;
    this->GL.InvalidateShadingTables();
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCProjectedTetrahedraMapper::RenderVolume(
  vtkRenderer* renderer, vtkVolume* volume, vtkImageData* image, vtkDataArray* scalars)
{
  vtkInternals& in = *this->Internals;
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkVolumeProperty* property = volume->GetProperty();
  // The frame's progress: the set-up stages that run (relative costs: a pass over the
  // samples, over the cells, a gradient estimate, the tables), then the frame's sort and
  // draw, reported only after a set-up (a frame that sets nothing up reports nothing).
  vtkBCCVolumeMapperHelper::FrameProgress progress(this, window);
  const int analysing = progress.AddStage("Reading the samples", 1.0);
  const int visibility = progress.AddStage("Building the visibility structure", 2.0);
  const int normals = progress.AddStage("Estimating the gradients", 2.0);
  const int tables = progress.AddStage("Building the pre-integration tables", 1.0);
  const int drawing = progress.AddStage("Sorting and drawing the tetrahedra", 2.0);
  // ---- input analysis
  if (in.Input != image || in.InputTime < image->GetMTime() || in.Scalars != scalars ||
    in.ScalarsTime < scalars->GetMTime() || !in.Valid)
  {
    in.Input = image;
    in.InputTime = image->GetMTime();
    in.Scalars = scalars;
    in.ScalarsTime = scalars->GetMTime();
    // The memory budget (vtkBCCAllocation.h), up front: the tetrahedra's visibility
    // structure, per-vertex tables and sort keys grow with the samples (peak slope measured
    // 125 B/sample between 96^3 and 144^3 Cartesian sources, 160 with a margin).
    const double samples = static_cast<double>(image->GetNumberOfPoints());
    const std::string refusal = bcc::MemoryBudgetRefusal(160.0 * samples,
      "The projected-tetrahedra mapper's first frame",
      "use the GPU ray caster or texture slicing, or a smaller volume (vtkBCCExtractVOI)",
      samples);
    if (!refusal.empty())
    {
      in.Valid = false;
      in.StructureValid = false;
      vtkErrorMacro(<< refusal);
      return;
    }
    progress.Begin(analysing);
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
  const ClassificationKey visibilityKey = { opacity, opacity ? opacity->GetMTime() : 0, 0, 0.0 };
  const ClassificationKey samplesKey = { colourFunction,
    colourFunction ? colourFunction->GetMTime() : 0, property->GetColorChannels(0),
    property->GetScalarOpacityUnitDistance(0) };
  const bool visibilityChanged = !in.StructureValid || in.VisibilityKey != visibilityKey;
  if (visibilityChanged || in.SamplesKey != samplesKey)
  {
    in.SamplesKey = samplesKey;
    in.SampleTransferFunction(property);
  }
  if (visibilityChanged)
  {
    vtkNew<vtkTimerLog> timer;
    timer->StartTimer();
    in.VisibilityKey = visibilityKey;
    progress.Begin(visibility);
    if (!in.BuildVisibility(opacity))
    {
      vtkErrorMacro("Out of memory building the visibility structure.");
      return;
    }
    timer->StopTimer();
    in.StructureTime = timer->GetElapsedTime();
  }

  const bool shading = property->GetShade(0) != 0;
  if (shading && (!in.NormalsValid || in.NormalsMethod != this->GradientMethod))
  {
    progress.Begin(normals);
    in.PrepareNormals(
      image, this->GradientArrayName, this->GradientMethod, progress.GetForwarder());
    if (!in.NormalsValid)
    {
      return;
    }
  }
  const int shadingMode = vtkBCCProjectedTetrahedraGL::GetShadingMode(shading, this->ShadingModel);
  if (!in.UpdateTables(this, shadingMode, progress, tables))
  {
    return;
  }
  if (progress.IsStarted())
  {
    progress.Begin(drawing);
  }
  in.Draw(this, renderer, volume, window, shadingMode);
}
