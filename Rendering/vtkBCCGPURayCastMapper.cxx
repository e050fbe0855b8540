#include "vtkBCCGPURayCastMapper.h"

#include "vtkBCCAllocation.h"
#include "vtkBCCGLSLReconstruction.h"
#include "vtkBCCInterpolator.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCSMPTools.h"
#include "vtkBCCTextureLimits.h"
#include "vtkBCCVolumeMapperHelper.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkContourValues.h"
#include "vtkMultiVolume.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkTextureObject.h"
#include "vtkUnsignedCharArray.h"
#include "vtkShaderProperty.h"
#include "vtkSmartPointer.h"
#include "vtkUniforms.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkVolumeInputHelper.h"
#include "vtkVolumeTexture.h"
#include "vtkWeakPointer.h"

#include "vtkBCCEmptySpaceSkipping.h"
#include "vtkBCCGPURayCastGradient.h"
#include "vtkBCCGlobalSampleGrid.h"
#include "vtkBCCOwnedRegion.h"
#include "vtkBCCToneShading.h"

#include "bccOccupancyGrid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

vtkStandardNewMacro(vtkBCCGPURayCastMapper);

namespace
{
const char* const UniformsTag = "//VTK::CustomUniforms::Dec";
const char* const GradientTag = "//VTK::ComputeGradient::Dec";
const char* const LightingTag = "//VTK::ComputeLighting::Dec";
// Right after VTK's ray initialisation (Base::Init), before its cropping.
const char* const SampleGridTag = "//VTK::Cropping::Init";
// Per sample, before VTK's cropping test.
const char* const OwnedRegionTag = "//VTK::Cropping::Impl";
// Per ray, right before VTK's loop (after its clipping).
const char* const RayStartTag = "//VTK::Shading::Init";

// How to get under the texture limits when a scheme uploads float coefficients.
const char* const CoefficientTextureRemedy =
  "Render a smaller volume (vtkBCCExtractVOI, \"BCC Extract Subset\" in ParaView) or the "
  "barycentric scheme, which uploads the samples in their own type.";

// An owned region's bound where the piece ends with the volume (no ownership test there).
constexpr float Unbounded = 1e30f;
// The margin of the box VTK rasterises around the samples' box, a fraction of the whole
// volume's diagonal (WidenBox).
constexpr double BoxMargin = 1e-4;
// The fewest entries of VTK's GPU scalar-opacity table (vtkOpenGLVolumeOpacityTable).
constexpr int OpacityTableSize = 1024;
// The edge of an empty-space skipping brick in storage samples: the smallest of 2, 4, 8, ...
// that keeps the grid (18 bytes per brick on the host) within MaximumBricks bricks. Finer
// bricks skip more samples near surfaces; the ray tests the occupancy only where it may leave
// a box of bricks of one state, so their number costs little on the GPU.
constexpr int SmallestBrickSize = 2;
constexpr double MaximumBricks = 2097152.0;

/** The stages of a frame's progress (vtkBCCVolumeMapperHelper::FrameProgress), -1 for
 * a stage this frame cannot run. */
struct FrameStages
{
  vtkBCCVolumeMapperHelper::FrameProgress* Progress = nullptr;
  int Coefficients = -1;
  int Occupancy = -1;
  int Upload = -1;

  void Begin(int stage) const
  {
    if (this->Progress)
    {
      this->Progress->Begin(stage);
    }
  }
  vtkCommand* Forwarder() const
  {
    return this->Progress ? this->Progress->GetForwarder() : nullptr;
  }
};

/** Whether the superclass's GPURender loads its volume texture this frame: VTK 9.2's test
 * in vtkOpenGLGPUVolumeRayCastMapper's UpdateInputs (a new input, or the input or its
 * scalars newer than the texture), and after a release of the graphics resources. */
bool LoadsVolume(vtkOpenGLGPUVolumeRayCastMapper* mapper, vtkVolume* vol, bool released)
{
  auto* input = mapper->GetTransformedInput(0);
  if (!input)
  {
    return false;
  }
  auto it = mapper->AssembledInputs.find(0);
  if (released || it == mapper->AssembledInputs.end() || it->second.Volume != vol ||
    !it->second.Texture)
  {
    return true;
  }
  int cellFlag = 0;
  vtkDataArray* scalars = vtkAbstractMapper::GetScalars(input, mapper->GetScalarMode(),
    mapper->GetArrayAccessMode(), mapper->GetArrayId(), mapper->GetArrayName(), cellFlag);
  vtkVolumeTexture* texture = it->second.Texture;
  return input->GetMTime() > texture->UploadTime || scalars != texture->GetLoadedScalars() ||
    (scalars && scalars->GetMTime() > texture->UploadTime);
}

/** Prefiltered coefficients that the superclass uploads in place of the samples, computed
 * again when the samples or the input change. */
struct CachedCoefficients
{
  vtkNew<vtkFloatArray> Array;
  vtkDataArray* Source = nullptr;
  vtkMTimeType Time = 0;

  /** Brings Array up to date with `scalars` of `input` (`compute` fills it, false when it
   * fails), names it after the samples (else `name`) and makes it report their range. */
  template <typename Compute>
  bool Update(vtkImageData* input, vtkDataArray* scalars, const char* name, Compute compute)
  {
    const vtkMTimeType sourceTime = std::max(scalars->GetMTime(), input->GetMTime());
    if (this->Source != scalars || this->Time < sourceTime)
    {
      if (!compute(this->Array.GetPointer()))
      {
        return false;
      }
      this->Source = scalars;
      this->Time = sourceTime;
    }
    this->Array->SetName(scalars->GetName() ? scalars->GetName() : name);
    vtkBCCGLSLReconstruction::ReportSampleRange(this->Array, scalars);
    return true;
  }

  /** True when Array holds what `compute` gives for `scalars` of `input` now. */
  bool IsCurrent(vtkImageData* input, vtkDataArray* scalars) const
  {
    return this->Source == scalars &&
      this->Time >= std::max(scalars->GetMTime(), input->GetMTime());
  }

  /** The next Update() computes Array again. */
  void Invalidate() { this->Source = nullptr; }
};

/** The part of `source` from `marker` to `end` (or to its end). */
std::string Section(const std::string& source, const char* marker, const char* end)
{
  const std::size_t begin = source.find(marker);
  const std::size_t stop = end ? source.find(end) : std::string::npos;
  return source.substr(begin, stop == std::string::npos ? stop : stop - begin) + "\n";
}

/** vtkBCCGlobalSampleGrid.glsl split: its declarations (they go with the uniforms) and its
 * ray setup (after VTK's, followed by `tag`). */
std::string SampleGridDeclarations()
{
  const std::string source = vtkBCCGlobalSampleGrid;
  return source.substr(0, source.find("//VTK::BCCGlobalSampleGrid::Init")) + "\n";
}
std::string SampleGridSetup()
{
  const std::string source = vtkBCCGlobalSampleGrid;
  return source.substr(source.find("//VTK::BCCGlobalSampleGrid::Init")) + "\n" + SampleGridTag +
    "\n";
}

/** Whether an owned region is bounded on some side (a piece's; the ownership test). */
bool IsBounded(const float ownedMin[3], const float ownedMax[3])
{
  bool bounded = false;
  for (int a = 0; a < 3; ++a)
  {
    bounded = bounded || ownedMin[a] > -Unbounded || ownedMax[a] < Unbounded;
  }
  return bounded;
}

/** The uniforms of the serial ray's sample grid: the whole volume's box and the owned
 * region (dataset coordinates; +-Unbounded where unbounded: no ownership test where it is
 * unbounded on every side), whether VTK jitters the rays, and whether only the samples
 * inside the whole box are taken (vtkBCCOwnedRegion.glsl). */
void SetSampleGridUniforms(vtkUniforms* uniforms, const double wholeBounds[6],
  const float ownedMin[3], const float ownedMax[3], bool jittering, bool insideOnly)
{
  uniforms->SetUniformi("bccPiece", IsBounded(ownedMin, ownedMax) ? 1 : 0);
  const float wholeMin[3] = { static_cast<float>(wholeBounds[0]),
    static_cast<float>(wholeBounds[2]), static_cast<float>(wholeBounds[4]) };
  const float wholeMax[3] = { static_cast<float>(wholeBounds[1]),
    static_cast<float>(wholeBounds[3]), static_cast<float>(wholeBounds[5]) };
  uniforms->SetUniform3f("bccWholeMin", wholeMin);
  uniforms->SetUniform3f("bccWholeMax", wholeMax);
  uniforms->SetUniform3f("bccOwnedMinData", ownedMin);
  uniforms->SetUniform3f("bccOwnedMaxData", ownedMax);
  uniforms->SetUniformi("bccJittering", jittering ? 1 : 0);
  uniforms->SetUniformi("bccInsideOnly", insideOnly ? 1 : 0);
}


//------------------------------------------------------------------------------
// Empty-space skipping (PrepareEmptySpaceSkipping, vtkBCCEmptySpaceSkipping.glsl).

/** Its declarations, for the custom uniforms' tag. VTK declares every custom uniform from
 * its value's type, so the occupancy sampler's unit (an int) would be declared `uniform int`:
 * that declaration is renamed away and the sampler declared under the name VTK sets. */
std::string EmptySpaceDeclarations()
{
  const std::string source = vtkBCCEmptySpaceSkipping;
  return std::string("#define bccOccupancy bccOccupancyUnit\n") + UniformsTag +
    "\n#undef bccOccupancy\nuniform sampler3D bccOccupancy;\n" +
    source.substr(0, source.find("//VTK::BCCEmptySpaceSkipping::Start")) + "\n";
}

/**
 * VTK 9.2 maps the cropping planes to texture coordinates with the dataset-to-texture matrix
 * alone (vtkVolumeShaderComposer.h, CroppingInit), but the rays' positions also carry the
 * texel-centre map of point data (in_cellToPoint: t -> (t (n - 1) + 1/2) / n on a texture of
 * n texels): a plane at x cut at x + (x - centre) / (n - 1), up to half a texel outwards,
 * farther on the coarser sub-lattice textures than on the samples' layout. Clipping planes
 * were measured off by the same amount (test_cropping_schemes.py). The planes handed to VTK
 * go through that map, in dataset coordinates on the box `origin` + [0, dims - 1] `spacing`
 * (the uploaded copy's): x -> origin + (x - origin) (n - 1) / n + width / (2 n).
 */
struct TexelCentreMap
{
  double Scale[3];
  double Shift[3];
  double Lower[3];
  double Upper[3];
  TexelCentreMap(const double origin[3], const double spacing[3], const int dims[3])
  {
    for (int a = 0; a < 3; ++a)
    {
      const double width = (dims[a] - 1) * spacing[a];
      this->Scale[a] = (dims[a] - 1.0) / dims[a];
      this->Shift[a] = origin[a] * (1.0 - this->Scale[a]) + 0.5 * width / dims[a];
      this->Lower[a] = std::min(origin[a], origin[a] + width);
      this->Upper[a] = std::max(origin[a], origin[a] + width);
    }
  }
  /** Cropping planes: each one inside the box mapped; one on or beyond a face stays (VTK
   * clamps it to the face, which keeps every sample). */
  void CroppingPlanes(const double planes[6], double out[6]) const
  {
    for (int i = 0; i < 6; ++i)
    {
      const int a = i / 2;
      const double x = planes[i];
      out[i] = x > this->Lower[a] && x < this->Upper[a] ? this->Scale[a] * x + this->Shift[a] : x;
    }
  }
  /** A clipping plane (world coordinates, `dataToWorld` the volume's matrix): the origin
   * through the map, the normal through its inverse transpose, in dataset coordinates. */
  void ClippingPlane(vtkPlane* plane, vtkMatrix4x4* dataToWorld, vtkPlane* out) const
  {
    vtkNew<vtkMatrix4x4> worldToData;
    vtkMatrix4x4::Invert(dataToWorld, worldToData);
    double world[4] = { 0, 0, 0, 1 };
    double data[4];
    plane->GetOrigin(world);
    worldToData->MultiplyPoint(world, data);
    for (int a = 0; a < 3; ++a)
    {
      data[a] = this->Scale[a] * data[a] / data[3] + this->Shift[a];
    }
    data[3] = 1.0;
    dataToWorld->MultiplyPoint(data, world);
    out->SetOrigin(world);
    // A normal goes through the inverse transpose: to the data by M^T, back by M^-T.
    vtkNew<vtkMatrix4x4> transposed;
    vtkMatrix4x4::Transpose(dataToWorld, transposed);
    plane->GetNormal(world);
    world[3] = 0.0;
    transposed->MultiplyPoint(world, data);
    for (int a = 0; a < 3; ++a)
    {
      data[a] /= this->Scale[a];
    }
    data[3] = 0.0;
    worldToData->Transpose();
    worldToData->MultiplyPoint(data, world);
    out->SetNormal(world);
  }
};

/** The per-sample part of vtkBCCOwnedRegion.glsl (before VTK's cropping), for a piece
 * (`piece`: the ownership test) or a whole volume. */
std::string OwnedRegionCode(bool piece)
{
  return std::string("#define BCC_PIECE ") + (piece ? "1" : "0") + "\n" +
    Section(vtkBCCOwnedRegion, "//VTK::BCCOwnedRegion::Impl", nullptr);
}

/** Per ray, before VTK's loop: the first sample on the serial ray's grid (`ownedRegion`),
 * then the skipping's cut of the ray to its occupied bricks (`skipping`; `iso`: the rule of
 * iso-surface blending), then VTK's tag. */
std::string RayStartCode(bool ownedRegion, bool skipping, bool iso)
{
  return (ownedRegion ? Section(vtkBCCOwnedRegion, "//VTK::BCCOwnedRegion::Start",
                          "//VTK::BCCOwnedRegion::Impl")
                      : std::string()) +
    (skipping ? std::string("#define BCC_SAMPLE_GRID ") + (ownedRegion ? "1" : "0") +
          "\n#define BCC_SKIP_ISO " + (iso ? "1" : "0") + "\n" +
          Section(vtkBCCEmptySpaceSkipping, "//VTK::BCCEmptySpaceSkipping::Start", nullptr)
              : std::string()) +
    RayStartTag + "\n";
}

/** The reach of the kernel that samples the storage with the factory scheme `scheme` (-1:
 * Cartesian data, VTK's filtering by `interpolation`); false for the schemes the
 * occupancy grid does not know (they are not skipped). */
bool OccupancyKernelOf(int scheme, int interpolation, bcc::OccupancyKernel& kernel)
{
  using K = bcc::OccupancyKernel;
  if (scheme < 0)
  {
    kernel = interpolation == VTK_NEAREST_INTERPOLATION ? K::CartesianNearest : K::CartesianTrilinear;
    return true;
  }
  switch (scheme)
  {
    case vtkBCCInterpolatorFactory::NEAREST:
      kernel = K::Nearest;
      return true;
    case vtkBCCInterpolatorFactory::ALTERNATING_SHEARED_TRILINEAR:
      kernel = K::Sheared;
      return true;
    case vtkBCCInterpolatorFactory::BARYCENTRIC:
      kernel = K::Barycentric;
      return true;
    case vtkBCCInterpolatorFactory::TRILINEAR_2:
      kernel = K::Trilinear2;
      return true;
    case vtkBCCInterpolatorFactory::COSINE_BSPLINE:
      kernel = K::CosineBSpline;
      return true;
    case vtkBCCInterpolatorFactory::QUINTIC_BOX_SPLINE:
      kernel = K::QuinticBoxSpline; // on the uploaded coefficients
      return true;
    case vtkBCCInterpolatorFactory::TWO_LATTICE_CUBIC_BSPLINE:
      kernel = K::TwoLatticeBSpline; // on the coefficients, in the storage layout
      return true;
    default:
      return false;
  }
}
}

/** What the mapper keeps between frames. */
class vtkBCCGPURayCastMapper::vtkInternals
{
public:
  // The scalars last checked against the memory budget (ScalarsRefusal), and when.
  vtkDataArray* BudgetScalars = nullptr;
  vtkMTimeType BudgetTime = 0;

  explicit vtkInternals(vtkBCCGPURayCastMapper* mapper)
    : Helper(mapper)
  {
  }

  vtkBCCVolumeMapperHelper Helper;
  // The clipping planes handed to the superclass for a BCC frame (TexelCentreMap).
  vtkNew<vtkPlaneCollection> MappedClippingPlanes;

  // The progress stages of the frame being drawn (GPURender), and whether the graphics
  // resources were released since the last frame (the volume texture is loaded again).
  FrameStages Stages;
  bool Released = true;

  /** Declares the frame's stages for the GLSL scheme `glslScheme`. Relative costs: a
   * prefilter is several passes over the volume, the texture load one conversion and copy,
   * the occupancy grid one read. */
  void PlanProgress(
    vtkBCCVolumeMapperHelper::FrameProgress& progress, int glslScheme, bool skipping)
  {
    using GLSL = vtkBCCGLSLReconstruction;
    this->Stages = FrameStages();
    this->Stages.Progress = &progress;
    if (glslScheme == GLSL::QuinticBoxSpline)
    {
      this->Stages.Coefficients =
        progress.AddStage("Computing the quintic box spline coefficients", 6.0);
    }
    else if (glslScheme == GLSL::TwoLatticeCubicBSpline)
    {
      this->Stages.Coefficients =
        progress.AddStage("Computing the two-lattice cubic B-spline coefficients", 6.0);
    }
    if (skipping)
    {
      this->Stages.Occupancy = progress.AddStage("Building the empty-space skipping grid", 1.0);
    }
    this->Stages.Upload = progress.AddStage("Uploading the volume texture", 2.0);
  }

  /** Begins the texture load's stage when the superclass loads the texture in the frame
   * it draws next. */
  void BeginUploadProgress(vtkOpenGLGPUVolumeRayCastMapper* mapper, vtkVolume* vol)
  {
    if (LoadsVolume(mapper, vol, this->Released))
    {
      this->Stages.Begin(this->Stages.Upload);
    }
    this->Released = false;
  }

  /** The refusal of the volume texture the superclass loads in the frame it draws next
   * ("" when it fits, or when nothing is loaded): vtkBCCTextureLimits probes it first,
   * since the superclass would draw an empty texture without a word. */
  std::string VolumeTextureRefusal(vtkOpenGLGPUVolumeRayCastMapper* mapper, vtkRenderer* ren,
    vtkVolume* vol, vtkDataArray* uploaded, const int dims[3], const char* name,
    const char* remedy)
  {
    if (!uploaded || !LoadsVolume(mapper, vol, this->Released))
    {
      return std::string();
    }
    vtkBCCTextureLimits::Texture texture;
    texture.Name = name;
    std::copy_n(dims, 3, texture.Dims);
    texture.Components = uploaded->GetNumberOfComponents();
    texture.ScalarType = uploaded->GetDataType();
    texture.Remedy = remedy;
    return vtkBCCTextureLimits::Probe(
      vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()), texture);
  }

  /** Ends the frame's progress (1.0 when a stage began). */
  void FinishProgress()
  {
    if (this->Stages.Progress)
    {
      this->Stages.Progress->Finish();
    }
    this->Stages = FrameStages();
  }

  // The shader property that holds the replacements below. It belongs to the
  // volume drawn last (vtkProp::GetShaderProperty), which can be deleted
  // while the mapper lives: ParaView's vtkPVLODVolume makes a new vtkVolume
  // for every SetMapper (vtkLODProp3D::RemoveLOD/AddLOD), so switching away
  // from this mapper and back deletes the property. A weak pointer: a deleted
  // property took its replacements with it.
  vtkWeakPointer<vtkShaderProperty> Property;
  std::string UniformsCode;
  std::string GradientCode;
  std::string LightingCode;
  std::string SampleGridCode;
  std::string OwnedRegionCode;
  std::string RayStartCode;

  // Empty-space skipping: the occupancy grid of the uploaded scalars, what it was built
  // from and classified for, its texture, and the geometry of the last frame's bricks.
  bcc::OccupancyGrid Occupancy;
  vtkDataArray* OccupancySource = nullptr;
  vtkMTimeType OccupancySourceTime = 0;
  std::array<int, 6> OccupancyShape{ { 0, 0, 0, 0, 0, -1 } }; // dims, parity, BCC, kernel
  bool OccupancyClassified = false;
  bcc::Index OccupancyEmpty = 0; // empty bricks of the last classification
  std::array<double, 8> ClassifiedFor{};
  vtkNew<vtkTextureObject> OccupancyTexture;
  bool OccupancyUploaded = false;
  bool LastSkipped = false;
  double OccupancyFirst[3] = { 0, 0, 0 };
  double OccupancySpacing[3] = { 1, 1, 1 };

  // Quintic box spline coefficients of the current input at its sites (the skipping grid's
  // array) and the same in the texture layout of the QuinticEvaluation's form,
  // vtkBCCGLSLReconstruction::BoxSplineCoefficients (dims BoxSplineBlocksDims).
  CachedCoefficients BoxSpline;
  CachedCoefficients BoxSplineBlocks;
  int BoxSplineBlocksDims[3] = { 0, 0, 0 };
  // The layout BoxSplineBlocks holds (vtkBCCGLSLReconstruction::BoxSplineForm) and its
  // fixed-point map (offset, step) for the paired layout.
  int BoxSplineBlocksForm = -1;
  float BoxSplineMap[2] = { 0.0f, 1.0f };

  /** The dataset position of storage index 0 and the spacing (GetOccupancy). */
  void SetOccupancyGeometry(vtkImageData* input)
  {
    const double* origin = input->GetOrigin();
    const double* spacing = input->GetSpacing();
    const int* extent = input->GetExtent();
    for (int a = 0; a < 3; ++a)
    {
      this->OccupancyFirst[a] = origin[a] + extent[2 * a] * spacing[a];
      this->OccupancySpacing[a] = spacing[a];
    }
  }

  // Two-lattice cubic B-spline coefficients of the current input, in the texture layout of
  // vtkBCCGLSLReconstruction::TwoLatticeCoefficients (dims TwoLatticeDims).
  CachedCoefficients TwoLattice;
  int TwoLatticeDims[3] = { 0, 0, 0 };
  // Its z windows (GLSL::TwoLatticeWindows), the texture the shader samples, and the
  // coefficients (array and time) they were uploaded from.
  vtkNew<vtkTextureObject> TwoLatticeWindowsTexture;
  vtkDataArray* TwoLatticeWindowsSource = nullptr;
  vtkMTimeType TwoLatticeWindowsTime = 0;

  /** The windows texture's limits entry (TextureRefusal, BindTwoLatticeWindows). */
  vtkBCCTextureLimits::Texture TwoLatticeWindowsLimits(const int dims[3]) const
  {
    vtkBCCTextureLimits::Texture texture;
    std::copy_n(dims, 3, texture.Dims);
    texture.Components = 4;
    texture.ScalarType = VTK_FLOAT;
    texture.Name = "The GPU ray caster's two-lattice coefficient windows texture";
    texture.Remedy = CoefficientTextureRemedy;
    return texture;
  }

  /** Uploads the z windows of the two-lattice texels (unless the texture holds them),
   * activates the texture and names its unit; "" or the refusal. */
  std::string BindTwoLatticeWindows(vtkOpenGLRenderWindow* window, vtkUniforms* uniforms)
  {
    vtkTextureObject* texture = this->TwoLatticeWindowsTexture;
    texture->SetContext(window);
    vtkFloatArray* texels = this->TwoLattice.Array;
    if (!texture->GetHandle() || this->TwoLatticeWindowsSource != texels ||
      this->TwoLatticeWindowsTime != texels->GetMTime())
    {
      vtkNew<vtkFloatArray> windows;
      if (!vtkBCCGLSLReconstruction::TwoLatticeWindows(texels, this->TwoLatticeDims, windows))
      {
        return "The two-lattice coefficient windows could not be built.";
      }
      texture->SetMinificationFilter(vtkTextureObject::Linear);
      texture->SetMagnificationFilter(vtkTextureObject::Linear);
      texture->SetWrapS(vtkTextureObject::ClampToEdge);
      texture->SetWrapT(vtkTextureObject::ClampToEdge);
      texture->SetWrapR(vtkTextureObject::ClampToEdge);
      const std::string refusal = vtkBCCTextureLimits::Create3D(
        texture, this->TwoLatticeWindowsLimits(this->TwoLatticeDims), windows->GetPointer(0));
      if (!refusal.empty())
      {
        this->TwoLatticeWindowsSource = nullptr;
        return refusal;
      }
      this->TwoLatticeWindowsSource = texels;
      this->TwoLatticeWindowsTime = texels->GetMTime();
    }
    texture->Activate();
    uniforms->SetUniformi("bccTwoLatticeWindows", texture->GetTextureUnit());
    return std::string();
  }

  /** Binds the one-brick texture of a frame that does not skip. The shader declares the
   * occupancy sampler whether or not the frame skips: it must name a 3D texture of its own
   * (GL refuses to draw with samplers of two types on one unit). */
  bool BindWithoutSkipping(vtkUniforms* uniforms)
  {
    vtkTextureObject* texture = this->OccupancyTexture;
    if (this->OccupancyUploaded || !texture->GetHandle())
    {
      const unsigned char occupied = 0; // distance 0 to an occupied brick
      texture->SetMinificationFilter(vtkTextureObject::Nearest);
      texture->SetMagnificationFilter(vtkTextureObject::Nearest);
      if (!texture->Create3DFromRaw(
            1, 1, 1, 1, VTK_UNSIGNED_CHAR, const_cast<unsigned char*>(&occupied)))
      {
        return false;
      }
      this->OccupancyUploaded = false;
    }
    texture->Activate();
    uniforms->SetUniformi("bccOccupancy", texture->GetTextureUnit());
    return true;
  }

  /** Brings the occupancy grid up to date with the uploaded array `scalars` (rebuilt when
   * it, its shape or the kernel change); false when it cannot be built. */
  bool BuildOccupancy(vtkDataArray* scalars, const int dims[3], bool bcc, int firstParity,
    bcc::OccupancyKernel kernel)
  {
    const std::array<int, 6> shape = { { dims[0], dims[1], dims[2], firstParity, bcc ? 1 : 0,
      static_cast<int>(kernel) } };
    if (this->OccupancySource == scalars && this->OccupancySourceTime == scalars->GetMTime() &&
      this->OccupancyShape == shape)
    {
      return true;
    }
    this->Stages.Begin(this->Stages.Occupancy);
    this->Occupancy.BrickSize =
      bcc::OccupancyGrid::BrickSizeWithin(dims, SmallestBrickSize, MaximumBricks);
    const bcc::Index size[3] = { dims[0], dims[1], dims[2] };
    const auto parallelFor = [](bcc::Index begin, bcc::Index end, const auto& body)
    { vtkBCCSMPTools::For(begin, end, [&](vtkIdType b, vtkIdType e) { body(b, e); }); };
    bool built = false;
    if (kernel == bcc::OccupancyKernel::TwoLatticeBSpline)
    {
      built = this->BuildTwoLatticeOccupancy(scalars, dims, firstParity, parallelFor);
    }
    else
    {
      switch (scalars->GetDataType())
      {
        vtkTemplateMacro(built = this->Occupancy.Build(
                           static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), 1, 0, size,
                           bcc, firstParity, bcc::KernelIndexReach(kernel), parallelFor));
      }
    }
    this->OccupancySource = built ? scalars : nullptr;
    this->OccupancySourceTime = scalars->GetMTime();
    this->OccupancyShape = shape;
    this->OccupancyClassified = false;
    this->OccupancyUploaded = false;
    return built;
  }

  /**
   * The two-lattice cubic B-spline's grid: its texture (`texels`, TwoLatticeDims: the two
   * sub-lattices' doubled coefficients stacked, vtkBCCGLSLReconstruction::
   * TwoLatticeCoefficients) read back into the storage layout of the `dims` samples, grown by
   * a margin of whole bricks (at least the two sites the B-spline reaches past a face), the
   * texels beyond the texture clamped as the shader clamps its fetches into each sub-lattice's
   * block; built with the B-spline's reach, then shrunk to the storage (the edge bricks take in
   * the margin). The reconstruction averages a convex combination of each sub-lattice's
   * doubled coefficients, so it lies within their min/max.
   */
  template <typename ParallelFor>
  bool BuildTwoLatticeOccupancy(
    vtkDataArray* texels, const int dims[3], int firstParity, const ParallelFor& parallelFor)
  {
    auto* coefficients = vtkFloatArray::SafeDownCast(texels);
    const int* t = this->TwoLatticeDims;
    if (!coefficients ||
      coefficients->GetNumberOfTuples() != static_cast<vtkIdType>(t[0]) * t[1] * t[2] ||
      t[2] % 2 != 0)
    {
      return false;
    }
    const int B = this->Occupancy.BrickSize;
    const int margin = (4 + B - 1) / B; // bricks; 4 samples or more, an even count
    const int grow = margin * B;
    const int P = vtkBCCGLSLReconstruction::TwoLatticePadding;
    const int block = t[2] / 2;
    const bcc::Index grown[3] = { dims[0] + 2 * grow, dims[1] + 2 * grow, dims[2] + 2 * grow };
    std::vector<float> values(static_cast<std::size_t>(grown[0] * grown[1] * grown[2]));
    const float* in = coefficients->GetPointer(0);
    vtkBCCSMPTools::For(0, grown[2],
      [&](vtkIdType kb, vtkIdType ke)
      {
        for (vtkIdType kk = kb; kk < ke; ++kk)
        {
          // Doubled z of plane k = kk - grow (p0 the first plane's parity), its sub-lattice s
          // and that sub-lattice's plane m; texel z of block s: m - first_s + P.
          const int Z = static_cast<int>(kk) - grow + firstParity;
          const int sub = Z & 1;
          const int m = (Z - sub) / 2;
          const int first = (firstParity - sub + 1) >> 1;
          const int z = std::min(block - 1, std::max(0, m - first + P)) + sub * block;
          for (bcc::Index j = 0; j < grown[1]; ++j)
          {
            const int y = std::min(t[1] - 1, std::max(0, static_cast<int>(j) - grow + P));
            const float* row = in + (static_cast<std::size_t>(z) * t[1] + y) * t[0];
            float* out = values.data() + (static_cast<std::size_t>(kk) * grown[1] + j) * grown[0];
            for (bcc::Index i = 0; i < grown[0]; ++i)
            {
              out[i] = row[std::min(t[0] - 1, std::max(0, static_cast<int>(i) - grow + P))];
            }
          }
        }
      });
    // grow is even: the grown storage's first plane has the same parity.
    return this->Occupancy.Build(values.data(), 1, 0, grown, true, firstParity,
             bcc::KernelIndexReach(bcc::OccupancyKernel::TwoLatticeBSpline), parallelFor) &&
      this->Occupancy.ShrinkMargin(margin);
  }

  /** Classifies the bricks against the transfer functions and the blend mode (class doc),
   * again only when one of them changed. `range`: the scalar opacity's GPU table range; the
   * table interpolates between OpacityTableSize or more entries, so the interval tested
   * grows by two of them. VTK (9.2) looks the table up at the scalar normalised over the
   * array's range (its texture's scale and bias), so a value v reads the table at
   * range[0] + (v - lo) (range[1] - range[0]) / (hi - lo), [lo, hi] the array's range: the
   * identity with the SCALAR range type, an affine map with NATIVE. */
  void ClassifyOccupancy(vtkVolumeProperty* property, vtkPiecewiseFunction* opacity,
    vtkDataArray* scalars, int blend, const double range[2], const double average[2])
  {
    vtkContourValues* iso = property->GetIsoSurfaceValues();
    const std::array<double, 8> key = { { static_cast<double>(property->GetMTime()),
      static_cast<double>(opacity->GetMTime()), static_cast<double>(iso->GetMTime()),
      static_cast<double>(blend), range[0], range[1], average[0], average[1] } };
    if (this->OccupancyClassified && this->ClassifiedFor == key)
    {
      return;
    }
    std::vector<double> x(static_cast<std::size_t>(opacity->GetSize()));
    std::vector<double> y(x.size());
    for (int n = 0; n < opacity->GetSize(); ++n)
    {
      double node[4];
      opacity->GetNodeValue(n, node);
      x[n] = node[0];
      y[n] = node[1];
    }
    const bcc::ZeroOpacityRanges zero(
      x, y, [opacity](double v) { return opacity->GetValue(v); }, range[0], range[1]);
    const double cell = (range[1] - range[0]) / (OpacityTableSize - 1);
    const double margin =
      std::max(2.0 * cell, 1e-6 * std::max(std::abs(range[0]), std::abs(range[1])));
    double dataRange[2];
    scalars->GetRange(dataRange, 0);
    const double tolerance = 1e-4 * std::max(dataRange[1] - dataRange[0], 1e-30);
    // Data values to where they read the table (monotone: intervals stay intervals).
    const double stretch = dataRange[1] > dataRange[0]
      ? (range[1] - range[0]) / (dataRange[1] - dataRange[0])
      : 1.0;
    const double shift = dataRange[1] > dataRange[0] ? range[0] - dataRange[0] * stretch : 0.0;
    const auto table = [&](double v) { return shift + stretch * v; };
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> isoValues(static_cast<std::size_t>(iso->GetNumberOfContours()));
    iso->GetValues(isoValues.data());
    bcc::OccupancyGrid& grid = this->Occupancy;
    switch (blend)
    {
      case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
        this->OccupancyEmpty =
          grid.Classify([&](double, double hi) { return zero.IsZeroOver(-inf, table(hi) + margin); });
        break;
      case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
        this->OccupancyEmpty =
          grid.Classify([&](double lo, double) { return zero.IsZeroOver(table(lo) - margin, inf); });
        break;
      case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
        this->OccupancyEmpty = grid.Classify([&](double lo, double hi)
          { return hi < average[0] - tolerance || lo > average[1] + tolerance; });
        break;
      case vtkVolumeMapper::ISOSURFACE_BLEND:
        this->OccupancyEmpty = grid.Classify(
          [&](double lo, double hi)
          {
            return std::none_of(isoValues.begin(), isoValues.end(),
              [&](double v) { return v >= lo - tolerance && v <= hi + tolerance; });
          });
        break;
      default: // composite, additive
        this->OccupancyEmpty = grid.Classify(
          [&](double lo, double hi)
          { return zero.IsZeroOver(table(lo) - margin, table(hi) + margin); });
        break;
    }
    this->ClassifiedFor = key;
    this->OccupancyClassified = true;
    this->OccupancyUploaded = false;
  }

  /** Uploads the classified bricks, one byte each: the chessboard distance in bricks to the
   * nearest occupied brick (bcc::OccupancyGrid::StateDistances; 0 on occupied bricks), unless
   * the texture holds them already; false (and why) when the upload fails. */
  bool UploadOccupancy(std::string& refusal)
  {
    vtkTextureObject* texture = this->OccupancyTexture;
    if (this->OccupancyUploaded && texture->GetHandle())
    {
      return true;
    }
    std::vector<unsigned char> bytes, toEmpty;
    this->Occupancy.StateDistances(255, bytes, toEmpty);
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
    texture->SetWrapR(vtkTextureObject::ClampToEdge);
    const auto& bricks = this->Occupancy.Bricks;
    vtkBCCTextureLimits::Texture limits;
    limits.Name = "The GPU ray caster's occupancy texture";
    for (int a = 0; a < 3; ++a)
    {
      limits.Dims[a] = static_cast<int>(bricks[a]);
    }
    limits.Components = 1;
    limits.ScalarType = VTK_UNSIGNED_CHAR;
    limits.Consequence = "rendering without empty-space skipping";
    refusal = vtkBCCTextureLimits::Create3D(texture, limits, bytes.data());
    if (!refusal.empty())
    {
      return false;
    }
    this->OccupancyUploaded = true;
    return true;
  }

  /** Keeps `property`'s replacement of `tag` equal to `code` (none for empty code). */
  static void Replace(
    vtkShaderProperty* property, const char* tag, const std::string& code, std::string& current)
  {
    if (code == current)
    {
      return;
    }
    if (!current.empty())
    {
      property->ClearFragmentShaderReplacement(tag, true);
    }
    if (!code.empty())
    {
      property->AddFragmentShaderReplacement(tag, true, code, false);
    }
    current = code;
  }

  void Install(vtkShaderProperty* property, const std::string& uniforms,
    const std::string& gradient, const std::string& lighting, const std::string& sampleGrid,
    const std::string& ownedRegion, const std::string& rayStart)
  {
    if (property != this->Property)
    {
      this->Remove();
      this->Property = property;
    }
    Replace(property, UniformsTag, uniforms, this->UniformsCode);
    Replace(property, GradientTag, gradient, this->GradientCode);
    Replace(property, LightingTag, lighting, this->LightingCode);
    Replace(property, SampleGridTag, sampleGrid, this->SampleGridCode);
    Replace(property, OwnedRegionTag, ownedRegion, this->OwnedRegionCode);
    Replace(property, RayStartTag, rayStart, this->RayStartCode);
  }

  /** Removes the replacements from the property that holds them, if it still exists. */
  void Remove()
  {
    if (vtkShaderProperty* property = this->Property)
    {
      Replace(property, UniformsTag, std::string(), this->UniformsCode);
      Replace(property, GradientTag, std::string(), this->GradientCode);
      Replace(property, LightingTag, std::string(), this->LightingCode);
      Replace(property, SampleGridTag, std::string(), this->SampleGridCode);
      Replace(property, OwnedRegionTag, std::string(), this->OwnedRegionCode);
      Replace(property, RayStartTag, std::string(), this->RayStartCode);
    }
    // Nothing is installed anywhere now (a deleted property had them all).
    this->UniformsCode.clear();
    this->GradientCode.clear();
    this->LightingCode.clear();
    this->SampleGridCode.clear();
    this->OwnedRegionCode.clear();
    this->RayStartCode.clear();
    this->Property = nullptr;
  }
};

//------------------------------------------------------------------------------
vtkBCCGPURayCastMapper::vtkBCCGPURayCastMapper()
  : Scheme(vtkBCCInterpolatorFactory::BARYCENTRIC)
  , Internals(new vtkInternals(this))
{
  this->Internals->BoxSpline.Array->SetName("BCCBoxSplineCoefficients");
}

//------------------------------------------------------------------------------
vtkBCCGPURayCastMapper::~vtkBCCGPURayCastMapper() = default;

//------------------------------------------------------------------------------
bool vtkBCCGPURayCastMapper::IsSchemeSupported(int scheme)
{
  return vtkBCCGLSLReconstruction::IsSupported(scheme);
}

//------------------------------------------------------------------------------
bool vtkBCCGPURayCastMapper::SetSchemeByName(const char* name)
{
  const int scheme = vtkBCCGLSLReconstruction::SchemeFromName(this, name);
  if (scheme >= 0)
  {
    this->SetScheme(scheme);
  }
  return scheme >= 0;
}

//------------------------------------------------------------------------------
const char* vtkBCCGPURayCastMapper::GetSchemeName()
{
  return vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme);
}

//------------------------------------------------------------------------------
void vtkBCCGPURayCastMapper::SetPartitions(unsigned short x, unsigned short y, unsigned short z)
{
  if (x > 1 || y > 1 || z > 1)
  {
    vtkErrorMacro("Partitions are not supported on BCC volumes (the blocks would overlap by one "
                  "sample and ignore the lattice's parity); keeping one block.");
    return;
  }
  this->Superclass::SetPartitions(x, y, z);
}

//------------------------------------------------------------------------------
double* vtkBCCGPURayCastMapper::GetBounds()
{
  return this->Internals->Helper.ComputeBounds(this->Bounds);
}

//------------------------------------------------------------------------------
void vtkBCCGPURayCastMapper::GetPieceWholeExtent(vtkImageData* input, int whole[6])
{
  input->GetExtent(whole);
  if (this->WholeExtent[0] <= this->WholeExtent[1] && this->WholeExtent[2] <= this->WholeExtent[3] &&
    this->WholeExtent[4] <= this->WholeExtent[5])
  {
    std::copy(this->WholeExtent, this->WholeExtent + 6, whole);
  }
  else if (vtkInformation* info = this->GetInputInformation(0, 0))
  {
    if (info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    }
  }
}

//------------------------------------------------------------------------------
vtkDataSet* vtkBCCGPURayCastMapper::GetInput()
{
  return this->PieceWithoutGhosts ? this->PieceWithoutGhosts : this->Superclass::GetInput();
}

//------------------------------------------------------------------------------
vtkDataSet* vtkBCCGPURayCastMapper::GetInput(int port)
{
  return this->PieceWithoutGhosts && port == 0 ? this->PieceWithoutGhosts
                                               : this->Superclass::GetInput(port);
}

//------------------------------------------------------------------------------
/** What GPURender prepares for the superclass on BCC input, step by step. */
struct vtkBCCGPURayCastMapper::BCCFrame
{
  vtkImageData* Input = nullptr;
  vtkBCCVolumeMapperHelper::Lattice Lattice;
  // The factory scheme drawn (NEAREST where the property asks for it) and its GLSL id.
  int Scheme = vtkBCCInterpolatorFactory::BARYCENTRIC;
  int GLSLScheme = vtkBCCGLSLReconstruction::NoScheme;
  // The superclass's copy of the input (what it uploads) and the samples selected in it.
  vtkImageData* Copy = nullptr;
  vtkDataArray* Scalars = nullptr;
  int Dims[3] = { 0, 0, 0 };        // the input's
  int TextureDims[3] = { 0, 0, 0 }; // the uploaded texture's
  double SampleBounds[6] = { 0, 0, 0, 0, 0, 0 };
  double WholeBounds[6] = { 0, 0, 0, 0, 0, 0 };
  // Texture coordinates to storage indices: u = tc IndexScale + IndexOffset.
  float IndexScale[3] = { 1, 1, 1 };
  float IndexOffset[3] = { 0, 0, 0 };
  float OwnedMin[3] = { -Unbounded, -Unbounded, -Unbounded };
  float OwnedMax[3] = { Unbounded, Unbounded, Unbounded };
  bool Piece = false; // ghost samples present
};

//------------------------------------------------------------------------------
void vtkBCCGPURayCastMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  this->Internals->LastSkipped = false; // until PrepareEmptySpaceSkipping says otherwise
  vtkBCCVolumeMapperHelper::FrameProgress progress(this, ren->GetRenderWindow());
  struct ProgressEnd // ends the frame's progress on every return
  {
    vtkInternals& Internals;
    ~ProgressEnd() { this->Internals.FinishProgress(); }
  } progressEnd{ *this->Internals };
  BCCFrame frame;
  frame.Input = vtkImageData::SafeDownCast(this->GetInput());
  frame.Lattice = vtkBCCVolumeMapperHelper::GetLattice(frame.Input);
  if (!frame.Lattice.IsBCC)
  {
    this->Internals->PlanProgress(
      progress, vtkBCCGLSLReconstruction::NoScheme, this->EmptySpaceSkipping);
    this->RenderCartesian(ren, vol, frame.Input);
    return;
  }
  std::string error = this->PrepareCopy(vol, frame);
  this->Internals->PlanProgress(progress, frame.GLSLScheme, this->EmptySpaceSkipping);
  if (error.empty())
  {
    error = this->ScalarsRefusal(frame);
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return;
  }
  error = this->TextureRefusal(ren, vol, frame);
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return;
  }
  if (!this->UploadCoefficients(frame))
  {
    return;
  }
  this->WidenBox(frame);
  this->SetOwnedRegion(frame);
  this->InstallReconstruction(vol, frame);

  const double savedDistance = this->SampleDistance;
  const vtkTypeBool savedAuto = this->AutoAdjustSampleDistances;
  this->SetLatticeSampleDistance(vol, frame.Lattice.EquivalentCartesianSpacing);
  this->LastSampleDistance = this->SampleDistance;
  // Empty-space skipping over the array the superclass uploads (the quintic box spline's
  // coefficients in place of the samples).
  bool activated = false;
  if (this->EmptySpaceSkipping)
  {
    // The two-lattice texture is read back into the storage layout (BuildTwoLatticeOccupancy).
    vtkDataArray* uploaded = frame.GLSLScheme == vtkBCCGLSLReconstruction::QuinticBoxSpline
      ? this->Internals->BoxSpline.Array.GetPointer()
      : frame.GLSLScheme == vtkBCCGLSLReconstruction::TwoLatticeCubicBSpline
      ? this->Internals->TwoLattice.Array.GetPointer()
      : frame.Scalars;
    activated = this->PrepareEmptySpaceSkipping(ren, vol, uploaded, frame.Dims, true,
      frame.Lattice.FirstPlaneParity, frame.Scheme, IsBounded(frame.OwnedMin, frame.OwnedMax),
      frame.IndexScale, frame.IndexOffset);
    this->Internals->SetOccupancyGeometry(frame.Input);
  }
  const bool windows = frame.GLSLScheme == vtkBCCGLSLReconstruction::TwoLatticeCubicBSpline;
  if (windows)
  {
    const std::string refusal = this->Internals->BindTwoLatticeWindows(
      vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow()),
      vol->GetShaderProperty()->GetFragmentCustomUniforms());
    if (!refusal.empty())
    {
      if (activated)
      {
        this->Internals->OccupancyTexture->Deactivate();
      }
      this->SampleDistance = savedDistance;
      this->AutoAdjustSampleDistances = savedAuto;
      vtkErrorMacro(<< refusal);
      return;
    }
  }
  else if (this->Internals->TwoLatticeWindowsTexture->GetHandle())
  {
    // Another scheme: the windows' texture memory goes (rebuilt from the cached coefficients).
    this->Internals->TwoLatticeWindowsTexture->ReleaseGraphicsResources(ren->GetRenderWindow());
    this->Internals->TwoLatticeWindowsSource = nullptr;
  }
  this->PieceWithoutGhosts = frame.Piece ? frame.Copy : nullptr;
  this->Internals->BeginUploadProgress(this, vol);
  // The cuts where the planes are on every texture (TexelCentreMap), for this frame only:
  // the planes read back are the user's.
  const TexelCentreMap texelCentres(
    frame.Copy->GetOrigin(), frame.Copy->GetSpacing(), frame.TextureDims);
  double userPlanes[6];
  std::copy_n(this->CroppingRegionPlanes, 6, userPlanes);
  if (this->Cropping)
  {
    texelCentres.CroppingPlanes(userPlanes, this->CroppingRegionPlanes);
  }
  vtkPlaneCollection* userClipping = this->ClippingPlanes;
  if (userClipping && userClipping->GetNumberOfItems() > 0)
  {
    vtkPlaneCollection* mapped = this->Internals->MappedClippingPlanes;
    while (mapped->GetNumberOfItems() > userClipping->GetNumberOfItems())
    {
      mapped->RemoveItem(mapped->GetNumberOfItems() - 1);
    }
    while (mapped->GetNumberOfItems() < userClipping->GetNumberOfItems())
    {
      mapped->AddItem(vtkNew<vtkPlane>());
    }
    for (int i = 0; i < userClipping->GetNumberOfItems(); ++i)
    {
      texelCentres.ClippingPlane(userClipping->GetItem(i), vol->GetMatrix(), mapped->GetItem(i));
    }
    this->ClippingPlanes = mapped;
  }
  this->Superclass::GPURender(ren, vol);
  this->ClippingPlanes = userClipping;
  std::copy_n(userPlanes, 6, this->CroppingRegionPlanes);
  if (activated)
  {
    this->Internals->OccupancyTexture->Deactivate();
  }
  if (windows)
  {
    this->Internals->TwoLatticeWindowsTexture->Deactivate();
  }
  this->PieceWithoutGhosts = nullptr;
  this->SampleDistance = savedDistance;
  this->AutoAdjustSampleDistances = savedAuto;
}

//------------------------------------------------------------------------------
void vtkBCCGPURayCastMapper::RenderCartesian(
  vtkRenderer* ren, vtkVolume* vol, vtkImageData* input)
{
  // The superclass, and for a piece of a split volume (ParaView with MPI crops a Cartesian
  // piece to its cells, neighbours share a plane) the serial ray's sample grid: each piece
  // composites the half-open box [first plane, last plane) on the sides where a neighbour
  // continues, so every sample is taken by one piece.
  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
  this->LastSampleDistance = this->SampleDistance;
  int whole[6];
  if (input)
  {
    this->GetPieceWholeExtent(input, whole);
  }
  const bool piece = input && !std::equal(whole, whole + 6, input->GetExtent());
  const bool skipping = this->EmptySpaceSkipping && input;
  const bool iso = this->GetBlendMode() == vtkVolumeMapper::ISOSURFACE_BLEND;
  if (piece)
  {
    const int* extent = input->GetExtent();
    const double* origin = input->GetOrigin();
    const double* spacing = input->GetSpacing();
    double wholeBounds[6];
    float ownedMin[3], ownedMax[3];
    for (int a = 0; a < 3; ++a)
    {
      wholeBounds[2 * a] = origin[a] + whole[2 * a] * spacing[a];
      wholeBounds[2 * a + 1] = origin[a] + whole[2 * a + 1] * spacing[a];
      ownedMin[a] = extent[2 * a] > whole[2 * a]
        ? static_cast<float>(origin[a] + extent[2 * a] * spacing[a])
        : -Unbounded;
      ownedMax[a] = extent[2 * a + 1] < whole[2 * a + 1]
        ? static_cast<float>(origin[a] + extent[2 * a + 1] * spacing[a])
        : Unbounded;
    }
    this->Internals->Install(shaderProperty,
      (skipping ? EmptySpaceDeclarations() : std::string(UniformsTag) + "\n") +
        SampleGridDeclarations(),
      std::string(), std::string(), SampleGridSetup(),
      OwnedRegionCode(IsBounded(ownedMin, ownedMax)) + OwnedRegionTag + "\n",
      RayStartCode(true, skipping, iso));
    SetSampleGridUniforms(shaderProperty->GetFragmentCustomUniforms(), wholeBounds, ownedMin,
      ownedMax, this->GetUseJittering(), false);
  }
  else if (skipping)
  {
    this->Internals->Install(shaderProperty, EmptySpaceDeclarations(), std::string(),
      std::string(), std::string(), std::string(), RayStartCode(false, true, iso));
  }
  else
  {
    this->Internals->Remove();
  }
  bool activated = false;
  if (skipping)
  {
    // The superclass's texture: u = tc n - 1/2 (VTK's texel centres).
    int dims[3];
    input->GetDimensions(dims);
    const float scale[3] = { static_cast<float>(dims[0]), static_cast<float>(dims[1]),
      static_cast<float>(dims[2]) };
    const float offset[3] = { -0.5f, -0.5f, -0.5f };
    int cellFlag = 0;
    vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
      input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
    activated = this->PrepareEmptySpaceSkipping(
      ren, vol, cellFlag ? nullptr : scalars, dims, false, 0, -1, piece, scale, offset);
    this->Internals->SetOccupancyGeometry(input);
  }
  if (input)
  {
    int cellFlag = 0;
    vtkDataArray* scalars = vtkAbstractMapper::GetScalars(
      input, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
    int dims[3];
    input->GetDimensions(dims);
    for (int a = 0; cellFlag && a < 3; ++a)
    {
      dims[a] = std::max(1, dims[a] - 1);
    }
    const std::string refusal = this->Internals->VolumeTextureRefusal(this, ren, vol, scalars,
      dims, "The GPU ray caster's volume texture",
      "Render a smaller volume (vtkExtractVOI) or resample it to BCC (29.3% fewer samples).");
    if (!refusal.empty())
    {
      if (activated)
      {
        this->Internals->OccupancyTexture->Deactivate();
      }
      vtkErrorMacro(<< refusal);
      return;
    }
  }
  this->Internals->BeginUploadProgress(this, vol);
  this->Superclass::GPURender(ren, vol);
  if (activated)
  {
    this->Internals->OccupancyTexture->Deactivate();
  }
}

//------------------------------------------------------------------------------
std::string vtkBCCGPURayCastMapper::PrepareCopy(vtkVolume* vol, BCCFrame& frame)
{
  using GLSL = vtkBCCGLSLReconstruction;
  vtkVolumeProperty* property = vol->GetProperty();
  frame.Scheme = property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION
    ? static_cast<int>(vtkBCCInterpolatorFactory::NEAREST)
    : this->Scheme;
  frame.GLSLScheme = GLSL::SchemeNumber(frame.Scheme);
  frame.Copy = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  // The superclass copies the input again only when the input changed: a copy still holding
  // another scheme's coefficients (quintic box spline, two-lattice texture with its own
  // extent) after a scheme change is made the input's again.
  if (frame.Copy)
  {
    vtkDataArray* held = frame.Copy->GetPointData()->GetScalars();
    const bool quintic = frame.GLSLScheme == GLSL::QuinticBoxSpline;
    if ((held == this->Internals->BoxSplineBlocks.Array.GetPointer() &&
          !(quintic && this->Internals->BoxSplineBlocksForm == QuinticForm())) ||
      (held == this->Internals->TwoLattice.Array.GetPointer() &&
        frame.GLSLScheme != GLSL::TwoLatticeCubicBSpline))
    {
      this->TransformInput(0);
      frame.Copy = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
    }
  }
  int* dims = frame.Dims;
  frame.Input->GetDimensions(dims);
  double* direction = frame.Input->GetDirectionMatrix()->GetData();
  const bool identityDirection = direction[0] == 1.0 && direction[4] == 1.0 &&
    direction[8] == 1.0 && direction[1] == 0.0 && direction[2] == 0.0 && direction[3] == 0.0 &&
    direction[5] == 0.0 && direction[6] == 0.0 && direction[7] == 0.0;
  if (frame.GLSLScheme == GLSL::NoScheme)
  {
    const char* name = vtkBCCInterpolatorFactory::GetSchemeName(frame.Scheme);
    return std::string("The scheme '") + (name ? name : "?") +
      "' has no GPU implementation; use one of " + GLSL::SupportedNames() + ".";
  }
  if (!frame.Copy)
  {
    return "The input was not prepared by the superclass.";
  }
  if (vtkMultiVolume::SafeDownCast(vol))
  {
    return "vtkMultiVolume is not supported on BCC volumes.";
  }
  if (this->MaskInput)
  {
    return "Masks are not supported on BCC volumes.";
  }
  if (this->CellFlag)
  {
    return "BCC volumes need point scalars (the samples are lattice sites).";
  }
  if (!identityDirection)
  {
    return "BCC volumes with a non-identity direction matrix are not supported.";
  }
  if (this->ToneShading && !property->GetShade())
  {
    return "Tone shading needs the volume property's Shade on.";
  }
  if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    std::ostringstream message;
    message << "The GPU ray caster needs at least 2 samples along each axis of a BCC volume, got "
            << dims[0] << " x " << dims[1] << " x " << dims[2] << ".";
    return message.str();
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkBCCGPURayCastMapper::ScalarsRefusal(BCCFrame& frame)
{
  using GLSL = vtkBCCGLSLReconstruction;
  int cellFlag = 0;
  frame.Scalars = vtkAbstractMapper::GetScalars(
    frame.Copy, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
  vtkDataArray* scalars = frame.Scalars;
  const bool piece = vtkBCCVolumeMapperHelper::IsPiece(frame.Input);
  if (!scalars)
  {
    return "The input has no scalars to render.";
  }
  if (frame.GLSLScheme == GLSL::QuinticBoxSpline && scalars->GetNumberOfComponents() != 1 &&
    scalars != this->Internals->BoxSplineBlocks.Array.GetPointer())
  {
    return "The quintic box spline reconstructs one-component scalars only.";
  }
  if (frame.GLSLScheme == GLSL::TwoLatticeCubicBSpline && scalars->GetNumberOfComponents() != 1)
  {
    return "The two-lattice cubic B-spline reconstructs one-component scalars only.";
  }
  if (frame.GLSLScheme == GLSL::TwoLatticeCubicBSpline && piece)
  {
    return "The two-lattice cubic B-spline's solve is global: a piece of a split volume "
           "(ghost samples present) cannot reproduce the serial coefficients; use another "
           "scheme for distributed rendering.";
  }
  if (frame.GLSLScheme == GLSL::QuinticBoxSpline && piece)
  {
    return "The quintic box spline's prefilter is global: a piece of a split volume "
           "(ghost samples present) cannot reproduce the serial coefficients; use another "
           "scheme for distributed rendering.";
  }
  // The memory budget (vtkBCCAllocation.h), up front on new scalars or a scheme whose
  // coefficients are not cached: the 3D texture in the array's type and its upload copy
  // (llvmpipe keeps textures in host memory; uint8 peak measured 3.9 B/sample at 144^3
  // with the fixed costs, 2 counted here); a spline scheme also sets up its interpolator
  // and uploads float coefficients instead (measured 14.0 to 15.0 B/sample at 144^3; the
  // set-up's estimate and 3 x 4 B counted here).
  const double n = static_cast<double>(scalars->GetNumberOfTuples());
  double bytes = 2.0 * n * scalars->GetNumberOfComponents() * scalars->GetDataTypeSize();
  const bool coefficients = (frame.GLSLScheme == GLSL::QuinticBoxSpline &&
                              scalars != this->Internals->BoxSplineBlocks.Array.GetPointer()) ||
    (frame.GLSLScheme == GLSL::TwoLatticeCubicBSpline &&
      scalars != this->Internals->TwoLattice.Array.GetPointer());
  if (coefficients)
  {
    auto scheme = vtkSmartPointer<vtkBCCInterpolator>::Take(
      vtkBCCInterpolatorFactory::New(frame.Scheme));
    bytes = (scheme ? scheme->EstimateInitializeBytes(frame.Input) : 0.0) +
      3.0 * sizeof(float) * n;
  }
  else if (this->Internals->BudgetScalars == scalars &&
    this->Internals->BudgetTime >= scalars->GetMTime())
  {
    return std::string(); // uploaded: checked before
  }
  std::string refusal = bcc::MemoryBudgetRefusal(bytes,
    std::string("The GPU ray caster's first frame (") +
      (coefficients ? "scheme set-up and float coefficient texture" : "3D texture") + ")",
    coefficients ? "use the barycentric scheme or a smaller volume (vtkBCCExtractVOI)"
                 : "use a smaller volume (vtkBCCExtractVOI) or a coarser resampling",
    n);
  this->Internals->BudgetScalars = refusal.empty() ? scalars : nullptr;
  this->Internals->BudgetTime = scalars->GetMTime();
  return refusal;
}

//------------------------------------------------------------------------------
std::string vtkBCCGPURayCastMapper::TextureRefusal(vtkRenderer* ren, vtkVolume* vol, BCCFrame& frame)
{
  // The texture the superclass uploads (the samples, or a spline's float coefficients in the
  // layout UploadCoefficients gives them), checked before any coefficient is computed.
  using GLSL = vtkBCCGLSLReconstruction;
  vtkInternals& internals = *this->Internals;
  const bool quintic = frame.GLSLScheme == GLSL::QuinticBoxSpline;
  const bool twoLattice = frame.GLSLScheme == GLSL::TwoLatticeCubicBSpline;
  vtkDataArray* scalars = frame.Scalars;
  const bool cached = scalars == internals.BoxSpline.Array.GetPointer() ||
    scalars == internals.BoxSplineBlocks.Array.GetPointer() ||
    scalars == internals.TwoLattice.Array.GetPointer();
  if (!LoadsVolume(this, vol, internals.Released) && (cached || !(quintic || twoLattice)))
  {
    return std::string(); // the loaded texture stays
  }
  vtkBCCTextureLimits::Texture texture;
  std::copy_n(frame.Dims, 3, texture.Dims);
  texture.Components = scalars->GetNumberOfComponents();
  texture.ScalarType = scalars->GetDataType();
  texture.Name = "The GPU ray caster's volume texture";
  texture.Remedy = "Render a smaller volume (vtkBCCExtractVOI, \"BCC Extract Subset\" in "
                   "ParaView) or a coarser resampling.";
  if (quintic || twoLattice)
  {
    if (quintic)
    {
      GLSL::BoxSplineTextureDims(frame.Input, QuinticForm(), texture.Dims);
    }
    else if (twoLattice)
    {
      GLSL::SubLatticeTextureDims(frame.Input, GLSL::TwoLatticePadding, texture.Dims);
    }
    texture.Components = 1;
    texture.ScalarType = VTK_FLOAT;
    texture.Name = "The GPU ray caster's float coefficient texture";
    texture.Remedy = CoefficientTextureRemedy;
  }
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  std::string refusal = vtkBCCTextureLimits::Probe(window, texture);
  if (refusal.empty() && twoLattice)
  {
    // The shader samples the coefficients' z windows (BindTwoLatticeWindows), four channels.
    refusal = vtkBCCTextureLimits::Probe(window, internals.TwoLatticeWindowsLimits(texture.Dims));
  }
  return refusal;
}

//------------------------------------------------------------------------------
bool vtkBCCGPURayCastMapper::UploadCoefficients(BCCFrame& frame)
{
  using GLSL = vtkBCCGLSLReconstruction;
  vtkInternals& internals = *this->Internals;
  vtkImageData* input = frame.Input;
  vtkDataArray* scalars = frame.Scalars;
  std::copy_n(frame.Dims, 3, frame.TextureDims);
  // The quintic box spline samples its coefficients in the layout of its form (padded with the
  // prefilter's own boundary extension): they replace the scalars and extent of the
  // superclass's copy of the input (never the input itself).
  const bool quintic = frame.GLSLScheme == GLSL::QuinticBoxSpline;
  if (quintic && scalars != internals.BoxSplineBlocks.Array.GetPointer())
  {
    // One set-up gives the sites' coefficients (the skipping grid's array) and the texture: a
    // stale texture or another form's computes both again.
    const int form = QuinticForm();
    if (!internals.BoxSplineBlocks.IsCurrent(input, scalars) ||
      internals.BoxSplineBlocksForm != form)
    {
      internals.BoxSpline.Invalidate();
      internals.BoxSplineBlocks.Invalidate();
    }
    if (!internals.BoxSpline.Update(input, scalars, "BCCBoxSplineCoefficients",
          [&](vtkFloatArray* coefficients)
          {
            internals.Stages.Begin(internals.Stages.Coefficients);
            internals.BoxSplineBlocksForm = form;
            return GLSL::BoxSplineCoefficients(input, scalars, coefficients,
              internals.Stages.Forwarder(), internals.BoxSplineBlocks.Array,
              internals.BoxSplineBlocksDims, form, internals.BoxSplineMap);
          }))
    {
      vtkErrorMacro("Could not compute the quintic box spline coefficients.");
      return false;
    }
    // The texture replaces the copy's scalars and extent, as the two-lattice texture below
    // (filled above: Update only names it and marks it current).
    internals.BoxSplineBlocks.Update(
      input, scalars, "BCCBoxSplineCoefficients", [](vtkFloatArray*) { return true; });
    const int* dims = internals.BoxSplineBlocksDims;
    frame.Copy->SetExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1);
    vtkPointData* pointData = frame.Copy->GetPointData();
    pointData->Initialize();
    pointData->SetScalars(internals.BoxSplineBlocks.Array);
  }
  if (quintic)
  {
    std::copy_n(internals.BoxSplineBlocksDims, 3, frame.TextureDims);
  }
  // The two-lattice cubic B-spline samples its two sub-lattice grids of coefficients, one
  // texture of other dimensions (GLSL::TwoLatticeCoefficients): they replace the copy's
  // scalars and extent (until the superclass copies a changed input again).
  if (frame.GLSLScheme == GLSL::TwoLatticeCubicBSpline &&
    scalars == internals.TwoLattice.Array.GetPointer())
  {
    std::copy_n(internals.TwoLatticeDims, 3, frame.TextureDims);
  }
  else if (frame.GLSLScheme == GLSL::TwoLatticeCubicBSpline)
  {
    if (!internals.TwoLattice.Update(input, scalars, "BCCTwoLatticeCoefficients",
          [&](vtkFloatArray* texels) {
            internals.Stages.Begin(internals.Stages.Coefficients);
            return GLSL::TwoLatticeCoefficients(
              input, scalars, texels, internals.TwoLatticeDims, internals.Stages.Forwarder());
          }))
    {
      vtkErrorMacro("Could not compute the two-lattice cubic B-spline coefficients.");
      return false;
    }
    const int* dims = internals.TwoLatticeDims;
    std::copy_n(dims, 3, frame.TextureDims);
    frame.Copy->SetExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1);
    vtkPointData* pointData = frame.Copy->GetPointData();
    pointData->Initialize();
    pointData->SetScalars(internals.TwoLattice.Array);
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCGPURayCastMapper::WidenBox(BCCFrame& frame)
{
  // The copy's box becomes the BCC bounds; the shader undoes it through IndexScale and
  // IndexOffset. A piece keeps the ghost planes in its box and texture (the reconstruction
  // reads across the piece boundary); SetOwnedRegion limits what it composites.
  vtkImageData* input = frame.Input;
  double* bounds = frame.SampleBounds;
  vtkBCCVolumeMapperHelper::GetSampleBounds(input, bounds);
  const double* origin = input->GetOrigin();
  const double* spacing = input->GetSpacing();
  const int* extent = input->GetExtent();
  // The whole volume's box (dataset coordinates), where the serial ray enters: the
  // samples' box grown by the planes the whole extent has beyond the piece's.
  int whole[6];
  this->GetPieceWholeExtent(input, whole);
  double* wholeBounds = frame.WholeBounds;
  for (int a = 0; a < 3; ++a)
  {
    wholeBounds[2 * a] = bounds[2 * a] - (extent[2 * a] - whole[2 * a]) * spacing[a];
    wholeBounds[2 * a + 1] = bounds[2 * a + 1] + (whole[2 * a + 1] - extent[2 * a + 1]) * spacing[a];
  }
  // The box VTK rasterises is BoxMargin of the whole volume's diagonal larger than the
  // samples' box on every side (the same margin in every piece; a pixel spanning more than
  // BoxMargin of the diagonal / 256, the rasteriser's sub-pixel precision, is covered), so
  // that every pixel whose ray meets the volume gets a fragment however the box's triangles
  // are rasterised; the shader decides from the ray which samples it has
  // (vtkBCCOwnedRegion.glsl), the same in every piece and in the serial render. A larger
  // margin moves the silhouette's samples.
  const double margin = BoxMargin *
    std::sqrt(vtkMath::Distance2BetweenPoints(
      std::array<double, 3>{ wholeBounds[0], wholeBounds[2], wholeBounds[4] }.data(),
      std::array<double, 3>{ wholeBounds[1], wholeBounds[3], wholeBounds[5] }.data()));
  double boxOrigin[3], boxSpacing[3];
  for (int a = 0; a < 3; ++a)
  {
    // Position of index 0 of the copy (VTK rebased the extent to 0).
    const double first = origin[a] + extent[2 * a] * spacing[a];
    boxOrigin[a] = bounds[2 * a] - margin;
    boxSpacing[a] = (bounds[2 * a + 1] - bounds[2 * a] + 2.0 * margin) / (frame.TextureDims[a] - 1);
    // u = ((boxOrigin - first) + (tc n - 1/2) boxSpacing) / spacing, n the texture's size.
    const double ratio = boxSpacing[a] / spacing[a];
    frame.IndexScale[a] = static_cast<float>(frame.TextureDims[a] * ratio);
    frame.IndexOffset[a] = static_cast<float>((boxOrigin[a] - first) / spacing[a] - 0.5 * ratio);
  }
  frame.Copy->SetOrigin(boxOrigin);
  frame.Copy->SetSpacing(boxSpacing);
}

//------------------------------------------------------------------------------
void vtkBCCGPURayCastMapper::SetOwnedRegion(BCCFrame& frame)
{
  // The owned region in dataset coordinates (where the shader computes the serial ray's
  // samples); unbounded where the piece ends with the volume.
  double owned[6];
  vtkBCCVolumeMapperHelper::GetOwnedBounds(frame.Input, owned);
  const double* bounds = frame.SampleBounds;
  for (int a = 0; a < 3; ++a)
  {
    frame.OwnedMin[a] =
      owned[2 * a] > bounds[2 * a] ? static_cast<float>(owned[2 * a]) : -Unbounded;
    frame.OwnedMax[a] =
      owned[2 * a + 1] < bounds[2 * a + 1] ? static_cast<float>(owned[2 * a + 1]) : Unbounded;
  }
  // The ghost planes only feed the reconstruction: no blanking (see GetInput).
  // (The copy persists while the input is unchanged: decide on the input.)
  const char* ghosts = vtkDataSetAttributes::GhostArrayName();
  frame.Piece = frame.Input->GetPointData()->GetArray(ghosts) ||
    frame.Input->GetCellData()->GetArray(ghosts);
  frame.Copy->GetPointData()->RemoveArray(ghosts);
  frame.Copy->GetCellData()->RemoveArray(ghosts);
}

//------------------------------------------------------------------------------
int vtkBCCGPURayCastMapper::QuinticForm() const
{
  using GLSL = vtkBCCGLSLReconstruction;
  switch (this->QuinticEvaluation)
  {
    case QUINTIC_SAMPLE_LAYOUT:
      return GLSL::BoxSplineSampleLayout;
    case QUINTIC_LINEAR_FETCHES:
      return GLSL::BoxSplineLinearFetches;
    default:
      return GLSL::BoxSplineTexelFetches;
  }
}

//------------------------------------------------------------------------------
void vtkBCCGPURayCastMapper::InstallReconstruction(vtkVolume* vol, const BCCFrame& frame)
{
  vtkVolumeProperty* property = vol->GetProperty();
  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
  std::ostringstream code;
  const bool iso = this->GetBlendMode() == vtkVolumeMapper::ISOSURFACE_BLEND;
  const bool windows = frame.GLSLScheme == vtkBCCGLSLReconstruction::TwoLatticeCubicBSpline;
  // The two-lattice windows' sampler, declared as the occupancy's (EmptySpaceDeclarations).
  code << (windows ? "#define bccTwoLatticeWindows bccTwoLatticeWindowsUnit\n" : "")
       << (this->EmptySpaceSkipping ? EmptySpaceDeclarations() : std::string(UniformsTag) + "\n")
       << (windows ? "#undef bccTwoLatticeWindows\nuniform sampler3D bccTwoLatticeWindows;\n"
                     "#define BCC_TWO_LATTICE_WINDOWS 1\n"
                   : "")
       << SampleGridDeclarations()
       << vtkBCCGLSLReconstruction::Library(frame.Scheme,
            property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION, QuinticForm())
       << "vec4 bccTexture3D(sampler3D volume, vec3 tc)\n{\n  return bccReconstruct(volume, tc);\n}\n"
       << "#undef texture3D\n#define texture3D bccTexture3D\n";
  std::string gradient;
  if (this->GetEffectiveGradientSource(frame.Scheme) == SCHEME_DERIVATIVE)
  {
    const bool magnitude = (property->HasGradientOpacity() || property->HasLabelGradientOpacity()) &&
      !property->GetDisableGradientOpacity();
    gradient = std::string("#define BCC_GRADIENT_MAGNITUDE ") + (magnitude ? "1" : "0") + "\n" +
      vtkBCCGPURayCastGradient;
  }
  // VTK's own cropping code follows the sample grid (the tag is kept).
  this->Internals->Install(shaderProperty, code.str(), gradient,
    this->ToneShading ? std::string(LightingTag) + "\n" + vtkBCCToneShading : std::string(),
    SampleGridSetup(),
    OwnedRegionCode(IsBounded(frame.OwnedMin, frame.OwnedMax)) + OwnedRegionTag + "\n",
    RayStartCode(true, this->EmptySpaceSkipping, iso));
  vtkUniforms* uniforms = shaderProperty->GetFragmentCustomUniforms();
  uniforms->SetUniform3f("bccIndexScale", frame.IndexScale);
  uniforms->SetUniform3f("bccIndexOffset", frame.IndexOffset);
  SetSampleGridUniforms(uniforms, frame.WholeBounds, frame.OwnedMin, frame.OwnedMax,
    this->GetUseJittering(), true);
  uniforms->SetUniformi("bccFirstParity", frame.Lattice.FirstPlaneParity);
  const double* spacing = frame.Input->GetSpacing();
  const float doubledSpacing[3] = { static_cast<float>(0.5 * spacing[0]),
    static_cast<float>(0.5 * spacing[1]), static_cast<float>(spacing[2]) };
  uniforms->SetUniform3f("bccDoubledSpacing", doubledSpacing);
  uniforms->SetUniformf("bccCosineLambda", 1.0f);
  uniforms->SetUniform2f("bccBoxSplineMap", this->Internals->BoxSplineMap);
  if (!windows)
  {
    uniforms->RemoveUniform("bccTwoLatticeWindows");
  }
}

//------------------------------------------------------------------------------
void vtkBCCGPURayCastMapper::SetLatticeSampleDistance(
  vtkVolume* vol, const double equivalentSpacing[3])
{
  // The lattice's equivalent Cartesian spacing T / sqrt(2), `equivalentSpacing`, in world
  // units through the volume's matrix, instead of the smallest spacing; set without
  // Modified() so no shader is rebuilt (GPURender restores both settings after the frame).
  if (!this->AutoAdjustSampleDistances)
  {
    return;
  }
  const double* h = equivalentSpacing;
  vtkMatrix4x4* matrix = vol->GetMatrix();
  double scale = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double column[3] = { matrix->GetElement(0, c), matrix->GetElement(1, c),
      matrix->GetElement(2, c) };
    scale += vtkMath::Norm(column) / 3.0;
  }
  this->SampleDistance = static_cast<float>(std::min({ h[0], h[1], h[2] }) * scale);
  this->AutoAdjustSampleDistances = 0;
}

//------------------------------------------------------------------------------
bool vtkBCCGPURayCastMapper::PrepareEmptySpaceSkipping(vtkRenderer* ren, vtkVolume* vol,
  vtkDataArray* scalars, const int dims[3], bool bcc, int firstParity, int scheme, bool owned,
  const float indexScale[3], const float indexOffset[3])
{
  vtkInternals& internals = *this->Internals;
  vtkUniforms* uniforms = vol->GetShaderProperty()->GetFragmentCustomUniforms();
  internals.LastSkipped = false;
  uniforms->SetUniformi("bccSkipOn", 0);
  uniforms->SetUniform3f("bccSkipScale", indexScale);
  uniforms->SetUniform3f("bccSkipOffset", indexOffset);
  uniforms->SetUniformf("bccSkipBrickSize", 1.0f);
  const float one[3] = { 1.0f, 1.0f, 1.0f };
  uniforms->SetUniform3f("bccSkipBricks", one);
  uniforms->SetUniformi("bccOccupancy", 0);

  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window)
  {
    return false;
  }
  vtkTextureObject* texture = internals.OccupancyTexture;
  texture->SetContext(window);

  // What cannot be skipped (class doc).
  vtkVolumeProperty* property = vol->GetProperty();
  const int blend = this->GetBlendMode();
  bcc::OccupancyKernel kernel;
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  if (!scalars || scalars->GetNumberOfComponents() != 1 || !scalars->HasStandardMemoryLayout() ||
    this->MaskInput || property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D ||
    blend == vtkVolumeMapper::SLICE_BLEND || !opacity ||
    (blend == vtkVolumeMapper::ISOSURFACE_BLEND && (this->GetCropping() || owned)) ||
    !OccupancyKernelOf(scheme, property->GetInterpolationType(), kernel) ||
    !internals.BuildOccupancy(scalars, dims, bcc, firstParity, kernel))
  {
    return internals.BindWithoutSkipping(uniforms);
  }

  // The scalar opacity's range as its GPU table reads it.
  double range[2];
  if (this->GetScalarOpacityRangeType() == vtkGPUVolumeRayCastMapper::SCALAR)
  {
    scalars->GetRange(range, 0);
  }
  else
  {
    opacity->GetRange(range);
  }
  internals.ClassifyOccupancy(
    property, opacity, scalars, blend, range, this->GetAverageIPScalarRange());
  // Skipped where at least a third of the bricks are empty (a heuristic: below, the empty
  // ends of the rays are short, and the walks over them cost about what they save).
  if (3 * internals.OccupancyEmpty < internals.Occupancy.NumberOfBricks())
  {
    return internals.BindWithoutSkipping(uniforms);
  }
  std::string refusal;
  if (!internals.UploadOccupancy(refusal))
  {
    vtkErrorMacro(<< refusal);
    return internals.BindWithoutSkipping(uniforms);
  }
  texture->Activate();
  const auto& bricks = internals.Occupancy.Bricks;
  const float brickCount[3] = { static_cast<float>(bricks[0]), static_cast<float>(bricks[1]),
    static_cast<float>(bricks[2]) };
  uniforms->SetUniform3f("bccSkipBricks", brickCount);
  uniforms->SetUniformf("bccSkipBrickSize", static_cast<float>(internals.Occupancy.BrickSize));
  uniforms->SetUniformi("bccOccupancy", texture->GetTextureUnit());
  uniforms->SetUniformi("bccSkipOn", 1);
  internals.LastSkipped = true;
  return true;
}

//------------------------------------------------------------------------------
bool vtkBCCGPURayCastMapper::GetOccupancy(vtkImageData* bricks)
{
  if (!bricks)
  {
    return false;
  }
  const vtkInternals& internals = *this->Internals;
  if (!internals.LastSkipped)
  {
    bricks->Initialize();
    return false;
  }
  const bcc::OccupancyGrid& grid = internals.Occupancy;
  const double size = grid.BrickSize;
  bricks->SetDimensions(static_cast<int>(grid.Bricks[0]), static_cast<int>(grid.Bricks[1]),
    static_cast<int>(grid.Bricks[2]));
  double origin[3], spacing[3];
  for (int a = 0; a < 3; ++a)
  {
    // Brick b covers storage indices [b B, (b + 1) B): its centre is at index (b + 1/2) B.
    spacing[a] = size * internals.OccupancySpacing[a];
    origin[a] = internals.OccupancyFirst[a] + 0.5 * spacing[a];
  }
  bricks->SetOrigin(origin);
  bricks->SetSpacing(spacing);
  vtkNew<vtkUnsignedCharArray> occupied;
  occupied->SetName("Occupied");
  occupied->SetNumberOfTuples(static_cast<vtkIdType>(grid.Occupied.size()));
  std::copy(grid.Occupied.begin(), grid.Occupied.end(), occupied->GetPointer(0));
  bricks->GetPointData()->SetScalars(occupied);
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCGPURayCastMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Internals->OccupancyTexture->ReleaseGraphicsResources(window);
  this->Internals->OccupancyUploaded = false;
  this->Internals->TwoLatticeWindowsTexture->ReleaseGraphicsResources(window);
  this->Internals->TwoLatticeWindowsSource = nullptr;
  this->Internals->Released = true;
  this->Superclass::ReleaseGraphicsResources(window);
}

//------------------------------------------------------------------------------
int vtkBCCGPURayCastMapper::GetEffectiveGradientSource(int scheme)
{
  if (this->GradientSource != AUTOMATIC)
  {
    return this->GradientSource;
  }
  return vtkBCCVolumeMapperHelper::HasContinuousGradient(scheme) ? SCHEME_DERIVATIVE
                                                                 : CENTRAL_DIFFERENCES;
}

//------------------------------------------------------------------------------
void vtkBCCGPURayCastMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* name = this->GetSchemeName();
  os << indent << "Scheme: " << (name ? name : "(unknown)") << "\n";
  const char* sources[] = { "SchemeDerivative", "CentralDifferences", "Automatic" };
  os << indent << "GradientSource: " << sources[this->GradientSource] << "\n";
  os << indent << "ToneShading: " << (this->ToneShading ? "On" : "Off") << "\n";
  os << indent << "EmptySpaceSkipping: " << (this->EmptySpaceSkipping ? "On" : "Off") << "\n";
  os << indent << "QuinticEvaluation: " << this->QuinticEvaluation << "\n";
  os << indent << "LastSampleDistance: " << this->LastSampleDistance << "\n";
  os << indent << "WholeExtent: " << this->WholeExtent[0] << " " << this->WholeExtent[1] << " "
     << this->WholeExtent[2] << " " << this->WholeExtent[3] << " " << this->WholeExtent[4] << " "
     << this->WholeExtent[5] << "\n";
}
