#include "vtkBCCTextureSlicingMapper.h"

#include "vtkBCCAllocation.h"

#include "bccOccupancyGrid.h"
#include "bccPreIntegration.h"
#include "vtkBCCGLSLReconstruction.h"
#include "vtkBCCGradientFilter.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCSMPTools.h"
#include "vtkBCCTextureSlicingGL.h"
#include "vtkBCCTransferFunctionTable.h"
#include "vtkBCCVolumeMapperHelper.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkTimerLog.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkBCCTextureSlicingMapper);

namespace
{
using Content = vtkBCCTextureSlicingGL::Content;
constexpr int TransferFunctionBins = vtkBCCTextureSlicingGL::TransferFunctionBins;
constexpr int MaxSlices = 16384;
/** Samples per brick edge of empty-space skipping: a slice is cut along the faces of the bricks
 * (2D) or of boxes of them (3D), each edge one more pass over the pixel blocks it crosses, so the
 * bricks are coarser than a ray caster's (3D merges its bricks, so they can be smaller). */
constexpr int SkippingBrickSize2D = 16;
/** 3D: the smallest brick edge (a power of 2 from SmallestBrickSize3D) that keeps the volume
 * within MaximumBricks3D bricks: finer bricks leave out more of a small volume, while the boxes
 * and pieces of a large one's many bricks would cost more on the host than they save. */
constexpr int SmallestBrickSize3D = 4;
constexpr double MaximumBricks3D = 16384;
/** The fraction of empty bricks below which skipping draws the whole slices. */
constexpr double MinimumEmptyFraction = 0.1;

/** A fresh, increasing modification time. */
vtkMTimeType Stamp()
{
  vtkTimeStamp stamp;
  stamp.Modified();
  return stamp.GetMTime();
}
}

/** The input as last analysed, the CPU copies of the data and tables, and the GL part. */
class vtkBCCTextureSlicingMapper::vtkInternals
{
public:
  explicit vtkInternals(vtkVolumeMapper* mapper)
    : Helper(mapper)
  {
  }

  // The scalars last checked against the memory budget (Render), and when.
  vtkDataArray* BudgetScalars = nullptr;
  vtkMTimeType BudgetTime = 0;

  vtkBCCVolumeMapperHelper Helper;

  // ---- the progress of the frame being drawn (vtkBCCVolumeMapperHelper::FrameProgress):
  // its stages in the order Render() runs them, -1 for one the frame cannot run
  struct Stages
  {
    vtkBCCVolumeMapperHelper::FrameProgress* Progress = nullptr;
    int Samples = -1, Derived = -1, Texture = -1, Skipping = -1, Tables = -1;
  } Stage;
  /** Declares the frame's stages. Relative costs: a prefilter is several passes over the
   * volume, a gradient estimate one stencil pass, a copy, upload or table one pass. */
  void PlanProgress(vtkBCCTextureSlicingMapper* self,
    vtkBCCVolumeMapperHelper::FrameProgress& progress, const vtkBCCTextureSlicingGL::Frame& frame);
  /** Begins `stage` of the frame (nothing without a frame's progress). */
  void Begin(int stage) const
  {
    if (this->Stage.Progress)
    {
      this->Stage.Progress->Begin(stage);
    }
  }
  vtkCommand* Forwarder() const
  {
    return this->Stage.Progress ? this->Stage.Progress->GetForwarder() : nullptr;
  }

  // ---- the input as last analysed
  vtkImageData* Input = nullptr;
  vtkDataArray* Scalars = nullptr;
  vtkMTimeType InputTime = 0, ScalarsTime = 0;
  bool StacksStale = false; // the resident stacks hold older data: freed at the next frame
  double Bounds[6] = { 0, 1, 0, 1, 0, 1 };
  double DrawBox[6] = { 0, 1, 0, 1, 0, 1 }; // Bounds grown by 1e-3 of each extent: the polygons' box
  // The box this frame's polygons are cut from: DrawBox, grown for slice groups by the steps to
  // the slabs behind so that a group's polygon covers their samples too (PlanGroups).
  double SliceBox[6] = { 0, 1, 0, 1, 0, 1 };
  double EquivalentSpacing = 1.0; // default slice spacing
  bool HasFinite = false;
  vtkBCCTextureSlicingGL::Samples Samples; // lattice and CPU arrays the textures are made from
  std::string GradientKey;                 // what Samples.Gradients were built from
  std::string ClassifiedKey;

  // ---- transfer function samples (vtkBCCTransferFunctionTable's bins over Samples.Range)
  std::string TFKey;
  std::vector<float> TF;            // RGBA per bin, the texture's texels
  bcc::TransferFunctionTable Table; // the same texels, read as the shaders read the texture
  vtkMTimeType TFTime = 0;
  bcc::PreIntegrationTable PreIntegration;
  std::string PreIntegrationKey;
  vtkMTimeType PreIntegrationTime = 0;

  vtkBCCTextureSlicingGL GL;

  // ---- the last frame
  int LastSlices = 0;
  int LastGroups = 0;
  double LastSpacing = 0.0;
  int LastAxis = -1;
  int LastShearAxis = -1;
  double LastTime = 0.0;
  bool LastFetch = false; // the termination tests read the framebuffer

  std::vector<float> Vertices;

  // ---- empty-space skipping (bccOccupancyGrid.h)
  bcc::OccupancyGrid Occupancy;
  std::string OccupancyKey;           // the data, array and reach the grid was built from
  std::vector<double> BrickPlanes[3]; // brick boundaries per axis (inner ones in DrawBox, outer ones SliceBox's)
  std::vector<unsigned char> Drawn;   // per brick: slices are drawn in it this frame
  // 3D: the drawn bricks merged into disjoint boxes (brick ranges [lo, hi) per axis), and the
  // box of each brick (-1: not drawn)
  std::vector<std::array<bcc::Index, 6>> Boxes;
  std::vector<int> BoxOf;
  bool Skipping = false;              // this frame draws only in the Drawn bricks
  double SliceArea = 0.0, DrawnArea = 0.0; // of the frame's slice polygons
  double LastSkipped = 0.0;

  using Frame = vtkBCCTextureSlicingGL::Frame;

  // ---- the steps of Render(), in order
  /** The frame's choices; an error text for a refusal (empty when it can be drawn). */
  std::string Choose(vtkBCCTextureSlicingMapper* self, vtkImageData* image, vtkDataArray* scalars,
    vtkVolumeProperty* property, Frame& frame);
  /** CPU copies and tables; -1 after an error, 0 when there is nothing to draw. */
  int Prepare(vtkBCCTextureSlicingMapper* self, vtkImageData* image, vtkDataArray* scalars,
    vtkVolumeProperty* property, Frame& frame);
  /** Matrices, camera and directions in data coordinates; false without an OpenGL camera. */
  bool SetUpView(vtkRenderer* renderer, vtkVolume* volume, Frame& frame);
  /** The texture of the frame (3D volume or the principal stack); false after an error. */
  bool UploadTexture(vtkBCCTextureSlicingMapper* self, Frame& frame);
  /** The slice polygons back to front (3D: view-aligned; 2D: the principal stack's planes). */
  bool Slices3D(vtkBCCTextureSlicingMapper* self, Frame& frame);
  bool Slices2D(vtkBCCTextureSlicingMapper* self, Frame& frame);
  /** Slice groups: the slab length and the polygons' box (SliceBox). */
  void PlanGroups(Frame& frame);
  /** Empty-space skipping for the frame: the grid built, classified, Drawn set; false: draw all. */
  bool ReadySkipping(vtkBCCTextureSlicingMapper* self, const Frame& frame);
  /** The reach of the frame's reconstruction in storage indices; false when unknown. */
  bool SkipReach(const Frame& frame, std::array<double, 3>& reach) const;
  /** The test on a brick's [min, max] that says that it adds nothing to the frame's image. */
  std::function<bool(double, double)> EmptyTest(const Frame& frame) const;
  /** Merges the drawn bricks into Boxes (greedily along x, then y, then z) and fills BoxOf. */
  void MergeBoxes();
  /** Per slice s (t = (first - s) spacing): the boxes the plane n.x = t may cut. */
  std::vector<std::vector<int>> BoxesPerSlice(
    const double n[3], double spacing, double first, int slices) const;
  /** Appends the triangles of plane n.x = t inside box `box` (none when it misses); its area. */
  double AppendBoxPiece(const double n[3], double t, int box, std::vector<float>& vertices) const;
  /** The transfer-function table and, when asked, the pre-integration table, uploaded. */
  bool UploadTables(vtkBCCTextureSlicingMapper* self, vtkVolumeProperty* property,
    bool preIntegration, Frame& frame);

  bool Analyse(vtkImageData* image, vtkDataArray* scalars);
  void BuildGradients(vtkImageData* image, const char* arrayName);
  void UpdateTransferFunction(vtkVolumeProperty* property);
  void Classify();
  bool BuildCoefficients(vtkImageData* image);
  bool BuildTwoLattice(vtkImageData* image);
  bool BuildPreIntegration(
    vtkBCCTextureSlicingMapper* self, vtkVolumeProperty* property, const Frame& frame);
};

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::Analyse(vtkImageData* image, vtkDataArray* scalars)
{
  vtkBCCVolumeMapperHelper::Lattice lattice = vtkBCCVolumeMapperHelper::GetLattice(image);
  this->Samples.BCC = lattice.IsBCC;
  this->Samples.FirstParity = lattice.FirstPlaneParity;
  image->GetDimensions(this->Samples.Dims);
  const double* origin = image->GetOrigin();
  const double* spacing = image->GetSpacing();
  const int* extent = image->GetExtent();
  for (int a = 0; a < 3; ++a)
  {
    this->Samples.Spacing[a] = spacing[a];
    this->Samples.First[a] = origin[a] + extent[2 * a] * spacing[a];
  }
  vtkBCCVolumeMapperHelper::GetSampleBounds(image, this->Bounds);
  for (int a = 0; a < 3; ++a)
  {
    // The polygons reach a little beyond the samples' box and the fragment
    // shader keeps the fragments inside it: its faces are then decided per
    // fragment, the same for one polygon per slice or one per brick.
    const double margin = 1e-3 * (this->Bounds[2 * a + 1] - this->Bounds[2 * a]);
    this->DrawBox[2 * a] = this->Bounds[2 * a] - margin;
    this->DrawBox[2 * a + 1] = this->Bounds[2 * a + 1] + margin;
  }
  this->EquivalentSpacing = std::min({ lattice.EquivalentCartesianSpacing[0],
    lattice.EquivalentCartesianSpacing[1], lattice.EquivalentCartesianSpacing[2] });
  const vtkIdType n = scalars->GetNumberOfTuples();
  if (n != image->GetNumberOfPoints())
  {
    return false;
  }
  this->Samples.Values.resize(static_cast<std::size_t>(n));
  for (vtkIdType id = 0; id < n; ++id)
  {
    this->Samples.Values[id] = static_cast<float>(scalars->GetComponent(id, 0));
  }
  this->Samples.ByteScalars = scalars->GetDataType() == VTK_UNSIGNED_CHAR;
  this->HasFinite = vtkBCCVolumeMapperHelper::GetFiniteRange(scalars, 0, this->Samples.Range);
  if (this->HasFinite && !(this->Samples.Range[1] > this->Samples.Range[0]))
  {
    this->Samples.Range[1] = this->Samples.Range[0] + 1.0;
  }
  this->Samples.Gradients.clear();
  this->GradientKey.clear();
  this->ClassifiedKey.clear();
  this->Samples.Coefficients.clear();
  this->Samples.BoxSplinePairs.clear();
  this->Samples.TwoLattice.clear();
  this->Samples.DataTime = Stamp();
  this->StacksStale = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::BuildGradients(vtkImageData* image, const char* arrayName)
{
  const std::string key = arrayName && *arrayName ? std::string("array:") + arrayName : "estimated";
  if (key == this->GradientKey && !this->Samples.Gradients.empty())
  {
    return;
  }
  this->Begin(this->Stage.Derived);
  const std::size_t n = this->Samples.Values.size();
  this->Samples.Gradients.assign(3 * n, 0.0f);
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
      image, this->Scalars, vtkBCCGradientFilter::CENTRAL_DIFFERENCES_3, this->Forwarder());
  }
  if (estimated)
  {
    for (std::size_t id = 0; id < n; ++id)
    {
      for (int c = 0; c < 3; ++c)
      {
        this->Samples.Gradients[3 * id + c] = static_cast<float>(estimated->GetComponent(id, c));
      }
    }
  }
  this->GradientKey = key;
  this->Samples.GradientTime = Stamp();
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::UpdateTransferFunction(vtkVolumeProperty* property)
{
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  vtkColorTransferFunction* colour = property->GetRGBTransferFunction(0);
  vtkPiecewiseFunction* grey =
    property->GetColorChannels(0) == 1 ? property->GetGrayTransferFunction(0) : nullptr;
  std::ostringstream key;
  key.precision(17);
  key << opacity << ":" << (opacity ? opacity->GetMTime() : 0) << ":" << colour << ":"
      << (colour ? colour->GetMTime() : 0) << ":" << grey << ":" << (grey ? grey->GetMTime() : 0)
      << ":" << this->Samples.Range[0] << ":" << this->Samples.Range[1];
  if (key.str() == this->TFKey)
  {
    return;
  }
  this->TFKey = key.str();
  // Opacity per unit distance: the shaders correct it per fragment for the
  // length of its slab along its ray, which differs from slice to slice in
  // oblique and perspective views.
  const int bins = TransferFunctionBins;
  const double lo = this->Samples.Range[0], hi = this->Samples.Range[1];
  this->TF = vtkBCCTransferFunctionTable::TabulateRGBA(property, 0, lo, hi, bins, 0.0);
  this->Table.Reset(lo, hi, bins, 4);
  std::copy(this->TF.begin(), this->TF.end(), this->Table.Values.begin());
  this->TFTime = Stamp();
  this->ClassifiedKey.clear();
  this->PreIntegrationKey.clear();
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::Classify()
{
  if (this->ClassifiedKey == this->TFKey && !this->Samples.Classified.empty())
  {
    return;
  }
  this->Begin(this->Stage.Derived);
  const std::size_t n = this->Samples.Values.size();
  this->Samples.Classified.assign(4 * n, 0.0f);
  for (std::size_t id = 0; id < n; ++id)
  {
    const double s = this->Samples.Values[id];
    if (!std::isfinite(s))
    {
      continue; // empty
    }
    double rgba[4];
    this->Table.Lookup(s, rgba);
    for (int c = 0; c < 3; ++c)
    {
      this->Samples.Classified[4 * id + c] = static_cast<float>(rgba[c] * rgba[3]);
    }
    this->Samples.Classified[4 * id + 3] = static_cast<float>(rgba[3]);
  }
  this->ClassifiedKey = this->TFKey;
  this->Samples.ClassifiedTime = Stamp();
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::BuildCoefficients(vtkImageData* image)
{
  if (!this->Samples.Coefficients.empty())
  {
    return true;
  }
  this->Begin(this->Stage.Derived);
  // The sites' coefficients (the skipping grid's array) and the paired texture, from one
  // set-up.
  vtkNew<vtkFloatArray> coefficients;
  vtkNew<vtkFloatArray> texels;
  if (!vtkBCCGLSLReconstruction::BoxSplineCoefficients(image, this->Scalars, coefficients,
        this->Forwarder(), texels, this->Samples.BoxSplinePairsDims,
        vtkBCCGLSLReconstruction::BoxSplineTexelFetches, this->Samples.BoxSplineMap) ||
    static_cast<std::size_t>(coefficients->GetNumberOfTuples()) != this->Samples.Values.size())
  {
    return false;
  }
  this->Samples.Coefficients.assign(coefficients->GetPointer(0),
    coefficients->GetPointer(0) + this->Samples.Values.size());
  this->Samples.BoxSplinePairs.assign(
    texels->GetPointer(0), texels->GetPointer(0) + texels->GetNumberOfTuples());
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::BuildTwoLattice(vtkImageData* image)
{
  if (!this->Samples.TwoLattice.empty())
  {
    return true;
  }
  this->Begin(this->Stage.Derived);
  vtkNew<vtkFloatArray> texels;
  if (!vtkBCCGLSLReconstruction::TwoLatticeCoefficients(
        image, this->Scalars, texels, this->Samples.TwoLatticeDims, this->Forwarder()))
  {
    return false;
  }
  this->Samples.TwoLattice.assign(
    texels->GetPointer(0), texels->GetPointer(0) + texels->GetNumberOfTuples());
  return true;
}

//------------------------------------------------------------------------------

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

int vtkBCCTextureSlicingMapper::GetLastSliceGroups()
{
  return this->Internals->LastGroups;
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
double vtkBCCTextureSlicingMapper::GetLastSkippedFraction()
{
  return this->Internals->LastSkipped;
}
bool vtkBCCTextureSlicingMapper::GetLastFramebufferFetch()
{
  return this->Internals->LastFetch;
}
bool vtkBCCTextureSlicingMapper::GetStackResident(int axis)
{
  return this->Internals->GL.GetStackResident(axis);
}
double vtkBCCTextureSlicingMapper::GetStackMemory(int axis)
{
  return this->Internals->GL.GetStackMemory(axis);
}
double vtkBCCTextureSlicingMapper::GetResidentTextureMemory()
{
  return this->Internals->GL.GetResidentTextureMemory();
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->GL.ReleaseGraphicsResources(window);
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

/** Area of a planar polygon (Newell's normal). */
double PolygonArea(const double p[][3], int count)
{
  double normal[3] = { 0, 0, 0 };
  for (int i = 0; i < count; ++i)
  {
    const double* a = p[i];
    const double* b = p[(i + 1) % count];
    normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
    normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
    normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return 0.5 * vtkMath::Norm(normal);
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
  frame.ThreeD = self->Mode == MODE_3D;
  frame.NearestLayer = !self->MultiTextureBlending;
  frame.Classification = self->Classification;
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
  if (frame.BCC && threeD && frame.GLSLScheme == vtkBCCGLSLReconstruction::NoScheme)
  {
    const char* name = vtkBCCInterpolatorFactory::GetSchemeName(frame.Scheme);
    return std::string("The scheme '") + (name ? name : "?") +
      "' has no slicing implementation; use one of " +
      vtkBCCGLSLReconstruction::SupportedNames() + ".";
  }
  if (frame.BCC && threeD && frame.GLSLScheme == vtkBCCGLSLReconstruction::QuinticBoxSpline &&
    (self->Classification == PRE_CLASSIFICATION || (frame.Shade && frame.GradientTexture)))
  {
    return "The quintic box spline reconstructs the scalar only: use post-classification or "
           "pre-integration and the scheme's derivative.";
  }
  if (frame.BCC && threeD &&
    frame.GLSLScheme == vtkBCCGLSLReconstruction::TwoLatticeCubicBSpline &&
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
  if (frame.Blend == 4)
  {
    frame.IsoValue = property->GetIsoSurfaceValues()->GetValue(0);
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
    this->Begin(this->Stage.Samples);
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
  this->UpdateTransferFunction(property);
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
  else if (frame.BCC && self->Mode == MODE_3D &&
    frame.GLSLScheme == vtkBCCGLSLReconstruction::QuinticBoxSpline)
  {
    if (!this->BuildCoefficients(image))
    {
      vtkErrorWithObjectMacro(self, "Could not compute the quintic box spline coefficients.");
      return -1;
    }
    frame.Texture = Content::Coefficients;
  }
  else if (frame.BCC && self->Mode == MODE_3D &&
    frame.GLSLScheme == vtkBCCGLSLReconstruction::TwoLatticeCubicBSpline)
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
  for (int a = 0; a < 3; ++a)
  {
    const double slack = 1e-6 * (box[2 * a + 1] - box[2 * a]);
    frame.BoundsLo[a] = box[2 * a] - slack;
    frame.BoundsHi[a] = box[2 * a + 1] + slack;
  }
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

namespace
{
double MinRayCosine(const vtkBCCTextureSlicingGL::Frame& frame);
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
  const int slices = static_cast<int>(first - last) + 1;
  // Slice groups (SlicesPerFragment): the polygons are cut from SliceBox (PlanGroups).
  std::copy_n(this->DrawBox, 6, this->SliceBox);
  const bool quintic = frame.BCC && frame.GLSLScheme == vtkBCCGLSLReconstruction::QuinticBoxSpline;
  frame.Slabs = quintic ? 1 : std::max(1, std::min(self->SlicesPerFragment, slices));
  if (frame.Slabs > 1)
  {
    this->PlanGroups(frame);
  }
  const bool skip = slices > 0 && this->ReadySkipping(self, frame);
  std::vector<std::vector<int>> boxes;
  if (skip)
  {
    boxes = this->BoxesPerSlice(n, spacing, first, slices);
  }
  // Back to front: the farthest group (slices 0 .. rest - 1, or a full group), then groups of
  // frame.Slabs slices, each drawn on its front slice f (the nearest to the viewer): its
  // fragments composite slab f and the ones behind it, f - 1, ...
  const int k = frame.Slabs;
  const int rest = slices % k == 0 ? k : slices % k;
  const int groups = slices > 0 ? 1 + (slices - rest) / k : 0;
  // Each group's polygon, cut on its own (threads), then appended in order.
  struct Group
  {
    std::vector<float> Vertices;
    std::vector<double> Areas; // the whole slice's, then each piece's
    int Cut = 0;               // slices of the group that cut the volume's box
    bool Drawn = false;
  };
  std::vector<Group> out(static_cast<std::size_t>(groups));
  auto cutGroup = [&](int g) {
    Group& group = out[static_cast<std::size_t>(g)];
    const int slice = g == 0 ? rest - 1 : rest - 1 + g * k;
    const int count = g == 0 ? rest : k;
    const double t = (first - slice) * spacing;
    for (int j = 0; j < count; ++j)
    {
      double cut[6][3];
      group.Cut += ClipPlaneToBox(n, (first - slice + j) * spacing, this->DrawBox, cut) >= 3;
    }
    double poly[6][3];
    const int corners = ClipPlaneToBox(n, t, this->SliceBox, poly);
    if (corners < 3)
    {
      return;
    }
    group.Drawn = true;
    if (!skip)
    {
      AppendPolygon(group.Vertices, poly, corners);
      return;
    }
    // One piece per box of drawn bricks the plane cuts (the empty bricks add nothing, as
    // without skipping). Where the pieces of two boxes meet, both have a vertex at every
    // point where either one's edge ends (AppendBoxPiece), so the shared edges rasterise
    // without cracks or double hits.
    group.Areas.push_back(PolygonArea(poly, corners));
    for (const int b : boxes[slice])
    {
      group.Areas.push_back(this->AppendBoxPiece(n, t, b, group.Vertices));
    }
  };
  vtkBCCSMPTools::For(0, groups, 1, [&](vtkIdType begin, vtkIdType end) {
    for (vtkIdType g = begin; g < end; ++g)
    {
      cutGroup(static_cast<int>(g));
    }
  });
  frame.FirstGroupSlabs = rest;
  for (int g = 0; g < groups; ++g)
  {
    const Group& group = out[static_cast<std::size_t>(g)];
    this->LastSlices += group.Cut;
    if (g == 1)
    {
      frame.GroupsBegin = this->Vertices.size() / 3;
    }
    if (!group.Drawn)
    {
      continue;
    }
    this->LastGroups += (g == 0 ? rest : k) > 1 ? 1 : 0;
    frame.SliceStarts.push_back(this->Vertices.size() / 3);
    this->Vertices.insert(this->Vertices.end(), group.Vertices.begin(), group.Vertices.end());
    for (std::size_t a = 0; a < group.Areas.size(); ++a)
    {
      (a == 0 ? this->SliceArea : this->DrawnArea) += group.Areas[a];
    }
  }
  if (groups <= 1)
  {
    frame.GroupsBegin = this->Vertices.size() / 3;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::PlanGroups(Frame& frame)
{
  // A fragment of a group's polygon (on its front slice) composites the slabs whose fronts lie
  // on the slices behind, j steps v further along its ray (j < Slabs): v = Ray SlabLength in
  // parallel views; in perspective every ray's step is at most the slab length of the most
  // oblique ray. The polygons reach every point p with p + j v in the box: the box grown so.
  frame.SlabLength =
    frame.Spacing / std::max(std::abs(vtkMath::Dot(frame.Ray, frame.SliceNormal)), 1e-3);
  const double longest = frame.Spacing / std::max(MinRayCosine(frame), 1e-3);
  const double steps = frame.Slabs - 1.0;
  for (int a = 0; a < 3; ++a)
  {
    const double v = frame.Ray[a] * frame.SlabLength;
    const double margin = 1e-3 * (this->DrawBox[2 * a + 1] - this->DrawBox[2 * a]);
    this->SliceBox[2 * a] -=
      1.001 * steps * (frame.Perspective ? longest : std::max(v, 0.0)) + margin;
    this->SliceBox[2 * a + 1] +=
      1.001 * steps * (frame.Perspective ? longest : std::max(-v, 0.0)) + margin;
  }
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::Slices2D(
  vtkBCCTextureSlicingMapper* self, Frame& frame)
{
  const double* box = this->DrawBox;
  std::copy_n(box, 6, this->SliceBox);
  const int axis = frame.StackAxis;
  const vtkBCCTextureSlicingGL::StackLayout& s = this->GL.GetStackLayout(axis);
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
  const bool skip = this->ReadySkipping(self, frame);
  const double area = (box[2 * b + 1] - box[2 * b]) * (box[2 * c + 1] - box[2 * c]);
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
    ++this->LastSlices;
    frame.SliceStarts.push_back(this->Vertices.size() / 3);
    if (!skip)
    {
      AppendPolygon(this->Vertices, poly, 4);
      continue;
    }
    // The rectangles of the drawn bricks of the brick layer that holds the
    // plane (half-open, the last layer closed).
    this->SliceArea += area;
    const std::vector<double>& layers = this->BrickPlanes[axis];
    const bcc::Index layer = std::min<bcc::Index>(
      std::max<bcc::Index>(std::upper_bound(layers.begin(), layers.end(), x) - layers.begin() - 1, 0),
      static_cast<bcc::Index>(layers.size()) - 2);
    const std::vector<double>& pb = this->BrickPlanes[b];
    const std::vector<double>& pc = this->BrickPlanes[c];
    for (std::size_t jc = 0; jc + 1 < pc.size(); ++jc)
    {
      for (std::size_t jb = 0; jb + 1 < pb.size(); ++jb)
      {
        bcc::Index brick[3];
        brick[axis] = layer;
        brick[b] = static_cast<bcc::Index>(jb);
        brick[c] = static_cast<bcc::Index>(jc);
        if (!this->Drawn[this->Occupancy.BrickIndex(brick[0], brick[1], brick[2])])
        {
          continue;
        }
        const double piece[4][2] = { { pb[jb], pc[jc] }, { pb[jb + 1], pc[jc] },
          { pb[jb + 1], pc[jc + 1] }, { pb[jb], pc[jc + 1] } };
        for (int v = 0; v < 4; ++v)
        {
          poly[v][b] = piece[v][0];
          poly[v][c] = piece[v][1];
        }
        AppendPolygon(this->Vertices, poly, 4);
        this->DrawnArea += (pb[jb + 1] - pb[jb]) * (pc[jc + 1] - pc[jc]);
      }
    }
  }
  return true;
}


//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::SkipReach(
  const Frame& frame, std::array<double, 3>& reach) const
{
  if (!frame.BCC)
  {
    // Trilinear (3D) or bilinear in the plane and between two layers (2D).
    reach = bcc::KernelIndexReach(bcc::OccupancyKernel::CartesianTrilinear);
    return true;
  }
  if (!frame.ThreeD)
  {
    // A stack's plane is a square grid of one parity's samples (rows two
    // storage planes apart along z, columns one sample apart), read
    // bilinearly; layers half a sample (x, y stacks) or one plane (z stack)
    // apart, blended or the nearest one.
    reach = { 1.0, 1.0, 2.0 };
    return true;
  }
  // The same box in the data holds the kernel's support in the storage and
  // in the copies re-laid along x or y (ShearAlongView).
  bcc::OccupancyKernel kernel;
  switch (frame.Scheme)
  {
    case vtkBCCInterpolatorFactory::NEAREST:
      kernel = bcc::OccupancyKernel::Nearest;
      break;
    case vtkBCCInterpolatorFactory::ALTERNATING_SHEARED_TRILINEAR:
      kernel = bcc::OccupancyKernel::Sheared;
      break;
    case vtkBCCInterpolatorFactory::BARYCENTRIC:
      kernel = bcc::OccupancyKernel::Barycentric;
      break;
    case vtkBCCInterpolatorFactory::TRILINEAR_2:
      kernel = bcc::OccupancyKernel::Trilinear2;
      break;
    case vtkBCCInterpolatorFactory::COSINE_BSPLINE:
      kernel = bcc::OccupancyKernel::CosineBSpline;
      break;
    case vtkBCCInterpolatorFactory::QUINTIC_BOX_SPLINE:
      kernel = bcc::OccupancyKernel::QuinticBoxSpline;
      break;
    default:
      return false;
  }
  reach = bcc::KernelIndexReach(kernel);
  return true;
}

//------------------------------------------------------------------------------
std::function<bool(double, double)> vtkBCCTextureSlicingMapper::vtkInternals::EmptyTest(
  const Frame& frame) const
{
  // The opacity as the shaders read it: the table, linear between its bin
  // centres and constant in the outer half bins (bccTransferFunctionTable.h),
  // with the bin centres as its nodes; half a bin of margin either side covers
  // the texture filter's rounding.
  const bcc::TransferFunctionTable& table = this->Table;
  const int bins = table.Bins;
  const double r0 = table.Range[0], r1 = table.Range[1];
  std::vector<double> x(bins), y(bins);
  for (int b = 0; b < bins; ++b)
  {
    x[b] = table.BinScalar(b);
    y[b] = table.Values[4 * b + 3];
  }
  auto value = [table](double s) {
    double rgba[4];
    table.Lookup(s, rgba);
    return rgba[3];
  };
  const bcc::ZeroOpacityRanges zero(x, y, value, r0, r1);
  const double bin = 0.5 * (r1 - r0) / bins;
  if (frame.Blend == 1)
  {
    // MIP: the brick's values stay below the first visible value, so the
    // maximum along a ray is either elsewhere or classified transparent.
    return [zero, r0, bin](double, double hi) { return zero.IsZeroOver(r0, hi + bin); };
  }
  if (frame.Blend == 2)
  {
    return [zero, r1, bin](double lo, double) { return zero.IsZeroOver(lo - bin, r1); };
  }
  if (frame.Blend == 4)
  {
    // The surface crosses a slab only where the iso value lies between its scalars.
    const double iso = frame.IsoValue, margin = 1e-5 * (r1 - r0);
    return [iso, margin](double lo, double hi) { return hi < iso - margin || lo > iso + margin; };
  }
  if (frame.Classification == PRE_INTEGRATION)
  {
    // The slab integrates the function between its scalars; the table's
    // entries and their filtering reach a few of its 256 steps further.
    const double margin = 3.0 * (r1 - r0) / 255.0 + bin;
    return [zero, margin](double lo, double hi) { return zero.IsZeroOver(lo - margin, hi + margin); };
  }
  // Composite (post- or pre-classified) and additive: zero opacity adds nothing.
  return [zero, bin](double lo, double hi) { return zero.IsZeroOver(lo - bin, hi + bin); };
}

namespace
{
/** The smallest |cos| between a drawn fragment's ray and the slice normal (the view frustum's edges). */
double MinRayCosine(const vtkBCCTextureSlicingGL::Frame& frame)
{
  if (!frame.Perspective)
  {
    return std::abs(vtkMath::Dot(frame.Ray, frame.SliceNormal));
  }
  vtkNew<vtkMatrix4x4> clipToData;
  vtkMatrix4x4::Transpose(frame.DataToClipGL, clipToData);
  clipToData->Invert();
  double cosine = 1.0;
  for (int corner = 0; corner < 4; ++corner)
  {
    double ends[2][4];
    for (int e = 0; e < 2; ++e)
    {
      const double clip[4] = { corner & 1 ? 1.0 : -1.0, corner & 2 ? 1.0 : -1.0, e ? 1.0 : -1.0, 1.0 };
      clipToData->MultiplyPoint(clip, ends[e]);
      for (int a = 0; a < 3; ++a)
      {
        ends[e][a] /= ends[e][3];
      }
    }
    double d[3] = { ends[1][0] - ends[0][0], ends[1][1] - ends[0][1], ends[1][2] - ends[0][2] };
    vtkMath::Normalize(d);
    cosine = std::min(cosine, std::abs(vtkMath::Dot(d, frame.SliceNormal)));
  }
  return cosine;
}
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::ReadySkipping(
  vtkBCCTextureSlicingMapper* self, const Frame& frame)
{
  this->Skipping = false;
  std::array<double, 3> reach;
  if (!self->EmptySpaceSkipping || !this->SkipReach(frame, reach))
  {
    return false;
  }
  // What a fragment reads beyond its own point along its ray, a step v (a slab) further each:
  // the back of its slab (iso-surfaces, pre-integration) and, in a slice group, the fronts of
  // the slabs behind (and the back of the last). The reach grows on each axis by that axis's
  // share of those steps, on the side the steps go (both sides in perspective views, by the
  // longest slab). Exact: a fragment at p of brick b (storage indices [b B, (b + 1) B] per
  // axis) reads the sites within the kernel's reach r of p + t v, 0 <= t <= steps, so on axis
  // a the sites s with b B - (r + below) <= s <= (b + 1) B + (r + above), below and above the
  // steps' share on that axis. The sites lie on multiples of half a sample (the odd planes of
  // BCC storage are shifted by half a sample in x and y; z and Cartesian indices are whole) and
  // b B is whole, so the window whose ends r + below and r + above are rounded down to half
  // samples holds the same sites (the 1e-6 keeps a site that rounding puts just outside). A
  // brick is then empty only where every point a fragment in it reads is transparent, the
  // pieces of a group's front slice cover every slab of the group that can be seen, and the
  // grid is rebuilt only when a window gains or loses sites.
  const int steps =
    (frame.Blend == 4 || frame.Classification == PRE_INTEGRATION ? 1 : 0) + frame.Slabs - 1;
  std::array<double, 3> offset = { { 0.0, 0.0, 0.0 } };
  if (steps > 0)
  {
    const double longest = frame.Spacing / std::max(MinRayCosine(frame), 1e-3);
    const double slab =
      frame.Spacing / std::max(std::abs(vtkMath::Dot(frame.Ray, frame.SliceNormal)), 1e-3);
    for (int a = 0; a < 3; ++a)
    {
      const double v = frame.Ray[a] * slab;
      const double below = steps * (frame.Perspective ? longest : std::max(-v, 0.0));
      const double above = steps * (frame.Perspective ? longest : std::max(v, 0.0));
      const double l = std::floor(2.0 * (reach[a] + below / this->Samples.Spacing[a]) + 1e-6);
      const double h = std::floor(2.0 * (reach[a] + above / this->Samples.Spacing[a]) + 1e-6);
      reach[a] = 0.25 * (l + h);
      offset[a] = 0.25 * (h - l);
    }
  }
  // The grid of the array the fragments reconstruct (the quintic box
  // spline's coefficients, or the samples), built when it changes.
  const bool coefficients = frame.Texture == Content::Coefficients;
  const std::vector<float>& values = coefficients ? this->Samples.Coefficients : this->Samples.Values;
  std::ostringstream key;
  const int brickSize =
    frame.ThreeD
    ? bcc::OccupancyGrid::BrickSizeWithin(this->Samples.Dims, SmallestBrickSize3D, MaximumBricks3D)
    : SkippingBrickSize2D;
  key << this->Samples.DataTime << ":" << coefficients << ":" << brickSize << ":" << reach[0]
      << ":" << reach[1] << ":" << reach[2] << ":" << offset[0] << ":" << offset[1] << ":"
      << offset[2];
  if (key.str() != this->OccupancyKey)
  {
    const bcc::Index dims[3] = { this->Samples.Dims[0], this->Samples.Dims[1], this->Samples.Dims[2] };
    auto parallelFor = [](bcc::Index begin, bcc::Index end, const auto& f) {
      vtkBCCSMPTools::For(begin, end, 1, [&f](vtkIdType b, vtkIdType e) { f(b, e); });
    };
    this->Begin(this->Stage.Skipping);
    this->Occupancy.BrickSize = brickSize;
    this->Occupancy.ReachOffset = offset;
    if (!this->Occupancy.Build(values.data(), 1, 0, dims, this->Samples.BCC,
          this->Samples.FirstParity, reach, parallelFor))
    {
      this->OccupancyKey.clear();
      return false;
    }
    this->OccupancyKey = key.str();
    const double* box = this->DrawBox;
    for (int a = 0; a < 3; ++a)
    {
      std::vector<double>& planes = this->BrickPlanes[a];
      planes.assign(static_cast<std::size_t>(this->Occupancy.Bricks[a]) + 1, box[2 * a]);
      for (std::size_t b = 1; b + 1 < planes.size(); ++b)
      {
        const double x = this->Samples.First[a] +
          static_cast<double>(b) * this->Occupancy.BrickSize * this->Samples.Spacing[a];
        planes[b] = std::min(box[2 * a + 1], std::max(box[2 * a], x));
      }
      planes.back() = box[2 * a + 1];
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    this->BrickPlanes[a].front() = this->SliceBox[2 * a];
    this->BrickPlanes[a].back() = this->SliceBox[2 * a + 1];
  }
  // Classified against this frame's tables (O(bricks)). Pieces cost
  // polygons: with few empty bricks the whole slices are drawn (the same image).
  const bcc::Index empty = this->Occupancy.Classify(this->EmptyTest(frame));
  if (empty < MinimumEmptyFraction * this->Occupancy.NumberOfBricks())
  {
    return false;
  }
  this->Drawn = this->Occupancy.Occupied;
  if (frame.ThreeD)
  {
    this->MergeBoxes();
  }
  this->Skipping = true;
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::MergeBoxes()
{
  const auto& n = this->Occupancy.Bricks;
  this->Boxes.clear();
  this->BoxOf.assign(this->Drawn.size(), -1);
  auto free = [&](bcc::Index x, bcc::Index y, bcc::Index z) {
    const bcc::Index b = this->Occupancy.BrickIndex(x, y, z);
    return this->Drawn[b] && this->BoxOf[b] < 0;
  };
  for (bcc::Index z = 0; z < n[2]; ++z)
  {
    for (bcc::Index y = 0; y < n[1]; ++y)
    {
      for (bcc::Index x = 0; x < n[0]; ++x)
      {
        if (!free(x, y, z))
        {
          continue;
        }
        bcc::Index x1 = x + 1, y1 = y + 1, z1 = z + 1;
        while (x1 < n[0] && free(x1, y, z))
        {
          ++x1;
        }
        auto rowFree = [&](bcc::Index yy, bcc::Index zz) {
          for (bcc::Index xx = x; xx < x1; ++xx)
          {
            if (!free(xx, yy, zz))
            {
              return false;
            }
          }
          return true;
        };
        while (y1 < n[1] && rowFree(y1, z))
        {
          ++y1;
        }
        auto layerFree = [&](bcc::Index zz) {
          for (bcc::Index yy = y; yy < y1; ++yy)
          {
            if (!rowFree(yy, zz))
            {
              return false;
            }
          }
          return true;
        };
        while (z1 < n[2] && layerFree(z1))
        {
          ++z1;
        }
        const int id = static_cast<int>(this->Boxes.size());
        this->Boxes.push_back({ x, x1, y, y1, z, z1 });
        for (bcc::Index zz = z; zz < z1; ++zz)
        {
          for (bcc::Index yy = y; yy < y1; ++yy)
          {
            for (bcc::Index xx = x; xx < x1; ++xx)
            {
              this->BoxOf[this->Occupancy.BrickIndex(xx, yy, zz)] = id;
            }
          }
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
std::vector<std::vector<int>> vtkBCCTextureSlicingMapper::vtkInternals::BoxesPerSlice(
  const double n[3], double spacing, double first, int slices) const
{
  std::vector<std::vector<int>> boxes(static_cast<std::size_t>(slices));
  for (int b = 0; b < static_cast<int>(this->Boxes.size()); ++b)
  {
    const auto& r = this->Boxes[b];
    double tmin = std::numeric_limits<double>::infinity(), tmax = -tmin;
    for (int c = 0; c < 8; ++c)
    {
      const double p[3] = { this->BrickPlanes[0][r[(c & 1)]],
        this->BrickPlanes[1][r[2 + ((c >> 1) & 1)]], this->BrickPlanes[2][r[4 + ((c >> 2) & 1)]] };
      tmin = std::min(tmin, vtkMath::Dot(n, p));
      tmax = std::max(tmax, vtkMath::Dot(n, p));
    }
    // Slices s with t = (first - s) spacing in [tmin, tmax].
    const double from = std::max(0.0, first - std::floor(tmax / spacing));
    const double to = std::min(slices - 1.0, first - std::ceil(tmin / spacing));
    for (double s = from; s <= to; s += 1.0)
    {
      boxes[static_cast<std::size_t>(s)].push_back(b);
    }
  }
  return boxes;
}

namespace
{
/**
 * The point of plane n.x = t on the grid line whose coordinates along axes a < b are x_a, x_b
 * (along the third axis c it is free). The same line and plane give the same point, whichever
 * box asks.
 */
void PointOnLine(const double n[3], double t, int a, double xa, int b, double xb, double out[3])
{
  const int c = 3 - a - b;
  out[a] = xa;
  out[b] = xb;
  out[c] = (t - n[a] * xa - n[b] * xb) / n[c];
}

/** A vertex of a box's piece: its position and the box faces it lies on (bit 2 axis + side). */
struct PieceVertex
{
  double P[3];
  int Faces;
};
}

//------------------------------------------------------------------------------
double vtkBCCTextureSlicingMapper::vtkInternals::AppendBoxPiece(
  const double n[3], double t, int box, std::vector<float>& vertices) const
{
  const auto& r = this->Boxes[box];
  const std::vector<double>* planes = this->BrickPlanes;
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = planes[a][r[2 * a]];
    hi[a] = planes[a][r[2 * a + 1]];
  }
  // The corners: the plane on the box's 12 edges. An edge crosses where its ends' signed
  // distances differ in sign (a distance of 0 counts as positive), as ClipPlaneToBox decides.
  auto distance = [&](const double p[3]) { return n[0] * p[0] + n[1] * p[1] + n[2] * p[2] - t; };
  // Scratch per thread (the groups are cut in parallel), kept between calls.
  thread_local std::vector<PieceVertex> corners, ring;
  thread_local std::vector<std::pair<double, int>> order;
  thread_local std::vector<std::pair<double, PieceVertex>> cuts; // (parameter along p -> q, point)
  corners.clear();
  for (int c = 0; c < 3; ++c)
  {
    const int a = c == 0 ? 1 : 0, b = c == 2 ? 1 : 2; // the fixed axes, a < b
    for (int side = 0; side < 4; ++side)
    {
      const int sa = side & 1, sb = side >> 1;
      double p0[3], p1[3];
      p0[a] = p1[a] = sa ? hi[a] : lo[a];
      p0[b] = p1[b] = sb ? hi[b] : lo[b];
      p0[c] = lo[c];
      p1[c] = hi[c];
      const double d0 = distance(p0), d1 = distance(p1);
      if ((d0 < 0.0) == (d1 < 0.0) || d0 == d1)
      {
        continue;
      }
      PieceVertex v;
      PointOnLine(n, t, a, p0[a], b, p0[b], v.P);
      v.P[c] = std::min(hi[c], std::max(lo[c], v.P[c]));
      v.Faces = (1 << (2 * a + sa)) | (1 << (2 * b + sb));
      auto same = std::find_if(corners.begin(), corners.end(), [&](const PieceVertex& w) {
        return w.P[0] == v.P[0] && w.P[1] == v.P[1] && w.P[2] == v.P[2];
      });
      if (same != corners.end())
      {
        same->Faces |= v.Faces; // a box corner on the plane
      }
      else
      {
        corners.push_back(v);
      }
    }
  }
  const int count = static_cast<int>(corners.size());
  if (count < 3)
  {
    return 0.0;
  }
  // Counter-clockwise about n, as ClipPlaneToBox orders them.
  double centre[3] = { 0, 0, 0 };
  for (const PieceVertex& v : corners)
  {
    for (int a = 0; a < 3; ++a)
    {
      centre[a] += v.P[a] / count;
    }
  }
  double u[3], w[3];
  vtkMath::Perpendiculars(n, u, w, 0.0);
  order.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
  {
    const double d[3] = { corners[i].P[0] - centre[0], corners[i].P[1] - centre[1],
      corners[i].P[2] - centre[2] };
    order[i] = { std::atan2(vtkMath::Dot(d, w), vtkMath::Dot(d, u)), i };
  }
  std::sort(order.begin(), order.end());
  double outline[12][3];
  for (int i = 0; i < count && i < 12; ++i)
  {
    std::copy_n(corners[order[i].second].P, 3, outline[i]);
  }
  const double area = PolygonArea(outline, std::min(count, 12));
  // Along each edge (on one face of the box), the points where the piece of a box beyond
  // that face begins or ends: the edge's crossings with the brick grid's lines on the face
  // where the box of the brick across changes. The neighbour's piece has its own corner or
  // such a point there, at the same position (PointOnLine), so the two share every vertex of
  // their common edges (no T-junctions).
  ring.clear();
  for (int i = 0; i < count; ++i)
  {
    const PieceVertex& p = corners[order[i].second];
    const PieceVertex& q = corners[order[(i + 1) % count].second];
    ring.push_back(p);
    const int common = p.Faces & q.Faces;
    if (common == 0 || (common & (common - 1)) != 0)
    {
      continue; // no face, or along a box edge
    }
    int face = 0;
    while (!(common & (1 << face)))
    {
      ++face;
    }
    const int a = face / 2, side = face % 2;
    const bcc::Index across = side ? r[2 * a + 1] : r[2 * a] - 1;
    if (across < 0 || across >= this->Occupancy.Bricks[a])
    {
      continue; // the volume's face
    }
    const double x = side ? hi[a] : lo[a];
    cuts.clear();
    for (int b = 0; b < 3; ++b)
    {
      if (b == a || p.P[b] == q.P[b])
      {
        continue;
      }
      for (bcc::Index j = r[2 * b] + 1; j < r[2 * b + 1]; ++j)
      {
        const double y = planes[b][j];
        const double s = (y - p.P[b]) / (q.P[b] - p.P[b]);
        if (!(s > 0.0 && s < 1.0))
        {
          continue;
        }
        PieceVertex v;
        if (a < b)
        {
          PointOnLine(n, t, a, x, b, y, v.P);
        }
        else
        {
          PointOnLine(n, t, b, y, a, x, v.P);
        }
        v.Faces = 1 << face;
        cuts.emplace_back(s, v);
      }
    }
    if (cuts.empty())
    {
      continue;
    }
    std::sort(cuts.begin(), cuts.end(),
      [](const std::pair<double, PieceVertex>& l, const std::pair<double, PieceVertex>& m) {
        return l.first < m.first;
      });
    // The box across at the middle of each stretch between cuts.
    auto boxAcross = [&](double s0, double s1) {
      const double s = 0.5 * (s0 + s1);
      bcc::Index brick[3];
      brick[a] = across;
      for (int b = 0; b < 3; ++b)
      {
        if (b != a)
        {
          const double y = p.P[b] + s * (q.P[b] - p.P[b]);
          const auto at = std::upper_bound(planes[b].begin(), planes[b].end(), y) - planes[b].begin() - 1;
          brick[b] = std::min<bcc::Index>(std::max<bcc::Index>(at, r[2 * b]), r[2 * b + 1] - 1);
        }
      }
      return this->BoxOf[this->Occupancy.BrickIndex(brick[0], brick[1], brick[2])];
    };
    int before = boxAcross(0.0, cuts[0].first);
    for (std::size_t k = 0; k < cuts.size(); ++k)
    {
      const double next = k + 1 < cuts.size() ? cuts[k + 1].first : 1.0;
      const int after = boxAcross(cuts[k].first, next);
      if (after != before)
      {
        ring.push_back(cuts[k].second);
      }
      before = after;
    }
  }
  // Triangles by ear clipping: an ear (p, v, q) is cut off only where p and q share no face,
  // so that no triangle is flat and no chord passes through a vertex of the ring.
  auto emit = [&](const PieceVertex& p0, const PieceVertex& p1, const PieceVertex& p2) {
    for (const PieceVertex* v : { &p0, &p1, &p2 })
    {
      for (int a = 0; a < 3; ++a)
      {
        vertices.push_back(static_cast<float>(v->P[a]));
      }
    }
  };
  while (ring.size() > 3)
  {
    const std::size_t m = ring.size();
    std::size_t ear = m;
    for (std::size_t i = 0; i < m; ++i)
    {
      if (!(ring[(i + m - 1) % m].Faces & ring[(i + 1) % m].Faces))
      {
        ear = i;
        break;
      }
    }
    if (ear == m)
    {
      // No such ear: a fan about the centre (strictly inside the convex piece).
      PieceVertex c{ { centre[0], centre[1], centre[2] }, 0 };
      for (std::size_t i = 0; i < m; ++i)
      {
        emit(c, ring[i], ring[(i + 1) % m]);
      }
      return area;
    }
    emit(ring[(ear + m - 1) % m], ring[ear], ring[(ear + 1) % m]);
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(ear));
  }
  if (!(ring[0].Faces & ring[1].Faces & ring[2].Faces))
  {
    emit(ring[0], ring[1], ring[2]);
  }
  return area;
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::BuildPreIntegration(
  vtkBCCTextureSlicingMapper* self, vtkVolumeProperty* property, const Frame& frame)
{
  std::ostringstream key;
  key.precision(17);
  key << this->TFKey << ":" << frame.MaxLength << ":" << frame.UnitDistance;
  if (key.str() == this->PreIntegrationKey)
  {
    return true;
  }
  this->Begin(this->Stage.Tables);
  // The functions themselves on the table's bins (bccPreIntegration.h), the
  // extinction capped where a slab of the longest length is opaque anyway.
  bcc::TransferFunctionSamples samples;
  vtkBCCTransferFunctionTable::TabulateColourAndExtinction(
    property, 0, this->Samples.Range[0], this->Samples.Range[1], 512, samples);
  for (float& tau : samples.Extinction)
  {
    tau = static_cast<float>(std::min<double>(1e4 / frame.MaxLength, tau));
  }
  try
  {
    this->PreIntegration.Build(samples, vtkBCCTextureSlicingGL::PreIntegrationScalars,
      vtkBCCTextureSlicingGL::PreIntegrationLengths, frame.MaxLength);
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(self, "Cannot build the pre-integration table: " << e.what());
    return false;
  }
  this->PreIntegrationKey = key.str();
  this->PreIntegrationTime = Stamp();
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::UploadTables(
  vtkBCCTextureSlicingMapper* self, vtkVolumeProperty* property, bool preIntegration, Frame& frame)
{
  // Longest slab the pre-integration table holds: oblique rays in 2D mode and
  // off-axis rays in perspective views are longer than the spacing.
  frame.MaxLength = frame.Spacing * (self->Mode == MODE_2D ? std::sqrt(3.0) : 2.0);
  if (preIntegration && !this->BuildPreIntegration(self, property, frame))
  {
    return false;
  }
  const std::string refusal = this->GL.UploadTables(frame, this->TF, this->TFTime,
    preIntegration ? &this->PreIntegration : nullptr, this->PreIntegrationTime);
  if (!refusal.empty())
  {
    vtkErrorWithObjectMacro(self, << refusal);
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCTextureSlicingMapper::vtkInternals::UploadTexture(
  vtkBCCTextureSlicingMapper* self, Frame& frame)
{
  if (this->StacksStale)
  {
    this->GL.DropDerivedTextures();
    this->StacksStale = false;
  }
  const bool linear = !frame.Nearest;
  if (self->Mode == MODE_3D)
  {
    // (The sub-lattice textures of the two-lattice spline and the quintic have one layout:
    // no re-laid volume.)
    frame.VolumeAxis = frame.BCC && self->ShearAlongView &&
        frame.Texture != Content::TwoLatticeCoefficients && frame.Texture != Content::Coefficients
      ? frame.StackAxis
      : 2;
    this->LastShearAxis = frame.VolumeAxis;
    if (!this->GL.Holds(true, frame.VolumeAxis, this->Samples, frame.Texture))
    {
      this->Begin(this->Stage.Texture);
    }
    const std::string refusal =
      this->GL.UploadVolume(frame.VolumeAxis, this->Samples, frame.Texture, linear);
    if (!refusal.empty())
    {
      vtkErrorWithObjectMacro(self, << refusal);
      return false;
    }
    return true;
  }
  if (!this->GL.Holds(false, frame.StackAxis, this->Samples, frame.Texture))
  {
    this->Begin(this->Stage.Texture);
  }
  const std::string refusal =
    this->GL.UploadStack(frame.StackAxis, this->Samples, frame.Texture, linear);
  if (!refusal.empty())
  {
    vtkErrorWithObjectMacro(self, << refusal);
    return false;
  }
  this->LastAxis = frame.StackAxis;
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::vtkInternals::PlanProgress(vtkBCCTextureSlicingMapper* self,
  vtkBCCVolumeMapperHelper::FrameProgress& progress, const Frame& frame)
{
  using GLSL = vtkBCCGLSLReconstruction;
  this->Stage = Stages();
  this->Stage.Progress = &progress;
  this->Stage.Samples = progress.AddStage("Reading the samples", 1.0);
  const bool threeD = frame.BCC && self->Mode == MODE_3D;
  if (self->Classification == PRE_CLASSIFICATION)
  {
    this->Stage.Derived = progress.AddStage("Classifying the samples", 1.0);
  }
  else if (frame.GradientTexture)
  {
    this->Stage.Derived = progress.AddStage("Estimating the gradients", 2.0);
  }
  else if (threeD && frame.GLSLScheme == GLSL::QuinticBoxSpline)
  {
    this->Stage.Derived = progress.AddStage("Computing the quintic box spline coefficients", 6.0);
  }
  else if (threeD && frame.GLSLScheme == GLSL::TwoLatticeCubicBSpline)
  {
    this->Stage.Derived =
      progress.AddStage("Computing the two-lattice cubic B-spline coefficients", 6.0);
  }
  this->Stage.Texture = progress.AddStage(
    self->Mode == MODE_3D ? "Uploading the volume texture" : "Uploading the texture stack", 2.0);
  if (self->EmptySpaceSkipping)
  {
    this->Stage.Skipping = progress.AddStage("Building the empty-space skipping grid", 1.0);
  }
  if (self->Classification == PRE_INTEGRATION)
  {
    this->Stage.Tables = progress.AddStage("Building the pre-integration table", 1.0);
  }
}

//------------------------------------------------------------------------------
void vtkBCCTextureSlicingMapper::Render(vtkRenderer* renderer, vtkVolume* volume)
{
  vtkNew<vtkTimerLog> timer;
  timer->StartTimer();
  vtkInternals& in = *this->Internals;
  in.LastSlices = 0;
  in.LastGroups = 0;
  in.LastAxis = -1;
  in.LastShearAxis = -1;
  in.Vertices.clear();
  in.Skipping = false;
  in.LastFetch = false;
  in.SliceArea = in.DrawnArea = in.LastSkipped = 0.0;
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
  std::string refusal = in.Choose(this, input.Image, input.Scalars, property, frame);
  if (refusal.empty() &&
    (in.BudgetScalars != input.Scalars || in.BudgetTime < input.Scalars->GetMTime()))
  {
    // The memory budget (vtkBCCAllocation.h), up front on new data: the float relay of the
    // samples (4 B per component) and the texture in the array's type, with its upload
    // copy (uint8: peak measured 7.9 B/sample at 144^3, 9 counted here).
    vtkDataArray* scalars = input.Scalars;
    const double samples = static_cast<double>(scalars->GetNumberOfTuples());
    const int nc = scalars->GetNumberOfComponents();
    const double texel = scalars->GetDataType() == VTK_UNSIGNED_CHAR && nc == 1 ? 1.0 : 4.0 * nc;
    refusal = bcc::MemoryBudgetRefusal(1.5 * (4.0 * nc + 2.0 * texel) * samples,
      "Texture slicing's first frame (float relay and texture)",
      "use the GPU ray caster or a smaller volume (vtkBCCExtractVOI)", samples);
    in.BudgetScalars = refusal.empty() ? scalars : nullptr;
    in.BudgetTime = scalars->GetMTime();
  }
  if (!refusal.empty())
  {
    vtkErrorMacro(<< refusal);
    return;
  }
  vtkBCCVolumeMapperHelper::FrameProgress progress(this, window);
  in.PlanProgress(this, progress, frame);
  struct ProgressEnd // ends the frame's progress on every return
  {
    vtkInternals& Internals;
    ~ProgressEnd()
    {
      this->Internals.Stage.Progress->Finish();
      this->Internals.Stage = vtkInternals::Stages();
    }
  } progressEnd{ in };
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
  in.GL.UseContext(window);
  if (!in.UploadTexture(this, frame) ||
    !(this->Mode == MODE_3D ? in.Slices3D(this, frame) : in.Slices2D(this, frame)))
  {
    return;
  }
  in.LastSpacing = frame.Spacing;
  in.LastSkipped =
    in.Skipping && in.SliceArea > 0.0 ? std::max(0.0, 1.0 - in.DrawnArea / in.SliceArea) : 0.0;
  frame.SlabLength =
    frame.Spacing / std::max(std::abs(vtkMath::Dot(frame.Ray, frame.SliceNormal)), 1e-3);
  if (!in.UploadTables(this, property, this->Classification == PRE_INTEGRATION, frame))
  {
    return;
  }
  if (!this->EmptySpaceSkipping || (frame.Blend != 0 && frame.Blend != 4))
  {
    // Only composite and iso-surface blending end rays early, and only with skipping on
    // (vtkBCCTextureSlicingGL::Frame::SliceStarts).
    frame.SliceStarts.clear();
  }
  frame.FetchTermination = this->FramebufferFetch && in.GL.HasFramebufferFetch();
  if (!in.Vertices.empty())
  {
    in.GL.Draw(this, renderer, property, in.Samples, frame, in.Vertices);
    in.LastFetch = in.GL.GetLastFetchTermination();
  }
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
  os << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n";
  os << indent << "SlicesPerFragment: " << this->SlicesPerFragment << "\n";
  os << indent << "FramebufferFetch: " << this->FramebufferFetch << "\n";
  os << indent << "GradientArrayName: " << (this->GradientArrayName ? this->GradientArrayName : "(none)")
     << "\n";
}
