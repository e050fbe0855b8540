#include "vtkBCCGPURayCastMapper.h"

#include "vtkBCCGLSLReconstruction.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCSMPTools.h"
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
// Per sample, after VTK's cropping test (empty-space skipping's record of taken samples).
const char* const TakenTag = "//VTK::CompositeMask::Impl";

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

/** The uniforms of the serial ray's sample grid: the whole volume's box and the owned
 * region (dataset coordinates; +-1e30 where unbounded: no ownership test where it is
 * unbounded on every side), whether VTK jitters the rays, and whether only the samples
 * inside the whole box are taken (vtkBCCOwnedRegion.glsl). */
void SetSampleGridUniforms(vtkUniforms* uniforms, const double wholeBounds[6],
  const float ownedMin[3], const float ownedMax[3], bool jittering, bool insideOnly)
{
  bool piece = false;
  for (int a = 0; a < 3; ++a)
  {
    piece = piece || ownedMin[a] > -1e30f || ownedMax[a] < 1e30f;
  }
  uniforms->SetUniformi("bccPiece", piece ? 1 : 0);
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
 * its value's type, so the occupancy sampler's unit (an int) would be declared `uniform
 * int`: that declaration is renamed away and the sampler declared under the name VTK sets. */
std::string EmptySpaceDeclarations()
{
  return std::string("#define bccOccupancy bccOccupancyUnit\n") + UniformsTag +
    "\n#undef bccOccupancy\nuniform sampler3D bccOccupancy;\nbool bccPreviousTaken = false;\n"
         "vec3 bccBrickSeen = vec3(-1.0);\nbool bccBrickEmpty = false;\n";
}

/** After VTK's cropping: whether the sample is taken (the iso-surface rule of the leap). */
std::string EmptySpaceTakenCode()
{
  return std::string("    bccPreviousTaken = !g_skip;\n") + TakenTag + "\n";
}

/** The per-sample leap, after the owned-region code (if any) and before VTK's cropping. */
std::string EmptySpaceCode()
{
  return std::string(vtkBCCEmptySpaceSkipping) + "\n";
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
    default:
      return false;
  }
}
}

/** What the mapper keeps between frames. */
class vtkBCCGPURayCastMapper::vtkInternals
{
public:
  explicit vtkInternals(vtkBCCGPURayCastMapper* mapper)
    : Helper(mapper)
  {
    // Bricks of 4^3 samples: on the CT head (BCC 45x45x131) 56% of the rays' samples lie in
    // empty bricks against 40% with 8^3, on MNI152 72% against 68%, and a BCC sample costs
    // more than the leap over a brick (python3 -m vtkbcc gpu --brain ... --ct ...).
    this->Occupancy.BrickSize = 4;
  }

  vtkBCCVolumeMapperHelper Helper;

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
  std::string TakenCode;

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

  // Quintic box spline coefficients of the current input.
  vtkNew<vtkFloatArray> Coefficients;
  vtkDataArray* CoefficientSource = nullptr;
  vtkMTimeType CoefficientTime = 0;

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
  vtkNew<vtkFloatArray> TwoLattice;
  vtkDataArray* TwoLatticeSource = nullptr;
  vtkMTimeType TwoLatticeTime = 0;
  int TwoLatticeDims[3] = { 0, 0, 0 };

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
    const std::string& ownedRegion, const std::string& taken)
  {
    if (property != this->Property)
    {
      this->Remove();
      this->Property = property;
    }
    Replace(property, TakenTag, taken, this->TakenCode);
    Replace(property, UniformsTag, uniforms, this->UniformsCode);
    Replace(property, GradientTag, gradient, this->GradientCode);
    Replace(property, LightingTag, lighting, this->LightingCode);
    Replace(property, SampleGridTag, sampleGrid, this->SampleGridCode);
    Replace(property, OwnedRegionTag, ownedRegion, this->OwnedRegionCode);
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
      Replace(property, TakenTag, std::string(), this->TakenCode);
    }
    // Nothing is installed anywhere now (a deleted property had them all).
    this->UniformsCode.clear();
    this->GradientCode.clear();
    this->LightingCode.clear();
    this->SampleGridCode.clear();
    this->OwnedRegionCode.clear();
    this->TakenCode.clear();
    this->Property = nullptr;
  }
};

//------------------------------------------------------------------------------
vtkBCCGPURayCastMapper::vtkBCCGPURayCastMapper()
  : Scheme(vtkBCCInterpolatorFactory::BARYCENTRIC)
  , Internals(new vtkInternals(this))
{
  this->Internals->Coefficients->SetName("BCCBoxSplineCoefficients");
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
void vtkBCCGPURayCastMapper::GPURender(vtkRenderer* ren, vtkVolume* vol)
{
  vtkShaderProperty* shaderProperty = vol->GetShaderProperty();
  this->Internals->LastSkipped = false; // until PrepareEmptySpaceSkipping says otherwise
  auto* input = vtkImageData::SafeDownCast(this->GetInput());
  const vtkBCCVolumeMapperHelper::Lattice lattice = vtkBCCVolumeMapperHelper::GetLattice(input);
  if (!lattice.IsBCC)
  {
    // Cartesian input: the superclass, and for a piece of a split volume (ParaView with
    // MPI crops a Cartesian piece to its cells, neighbours share a plane) the serial ray's
    // sample grid: each piece composites the half-open box [first plane, last plane) on
    // the sides where a neighbour continues, so every sample is taken by one piece.
    this->LastSampleDistance = this->SampleDistance;
    int whole[6];
    if (input)
    {
      this->GetPieceWholeExtent(input, whole);
    }
    const bool piece = input && !std::equal(whole, whole + 6, input->GetExtent());
    const bool skipping = this->EmptySpaceSkipping && input;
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
          : -1e30f;
        ownedMax[a] = extent[2 * a + 1] < whole[2 * a + 1]
          ? static_cast<float>(origin[a] + extent[2 * a + 1] * spacing[a])
          : 1e30f;
      }
      this->Internals->Install(shaderProperty,
        (skipping ? EmptySpaceDeclarations() : std::string(UniformsTag) + "\n") +
          SampleGridDeclarations(),
        std::string(), std::string(), SampleGridSetup(),
        std::string(vtkBCCOwnedRegion) + "\n" + (skipping ? EmptySpaceCode() : std::string()) +
          OwnedRegionTag + "\n",
        skipping ? EmptySpaceTakenCode() : std::string());
      SetSampleGridUniforms(shaderProperty->GetFragmentCustomUniforms(), wholeBounds, ownedMin,
        ownedMax, this->GetUseJittering(), false);
    }
    else if (skipping)
    {
      this->Internals->Install(shaderProperty, EmptySpaceDeclarations(), std::string(),
        std::string(), std::string(), EmptySpaceCode() + OwnedRegionTag + "\n",
        EmptySpaceTakenCode());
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
        ren, vol, cellFlag ? nullptr : scalars, dims, false, 0, -1, scale, offset);
      this->Internals->SetOccupancyGeometry(input);
    }
    this->Superclass::GPURender(ren, vol);
    if (activated)
    {
      this->Internals->OccupancyTexture->Deactivate();
    }
    return;
  }
  vtkVolumeProperty* property = vol->GetProperty();
  const int effectiveScheme = property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION
    ? static_cast<int>(vtkBCCInterpolatorFactory::NEAREST)
    : this->Scheme;
  const int glslScheme = vtkBCCGLSLReconstruction::SchemeNumber(effectiveScheme);
  auto* clone = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
  // The superclass copies the input again only when the input changed: a copy still holding
  // another scheme's coefficients (quintic box spline, two-lattice texture with its own
  // extent) after a scheme change is made the input's again.
  if (clone)
  {
    vtkDataArray* held = clone->GetPointData()->GetScalars();
    if ((held == this->Internals->Coefficients.GetPointer() && glslScheme != 6) ||
      (held == this->Internals->TwoLattice.GetPointer() && glslScheme != 7))
    {
      this->TransformInput(0);
      clone = vtkImageData::SafeDownCast(this->GetTransformedInput(0));
    }
  }
  int dims[3];
  input->GetDimensions(dims);
  double* direction = input->GetDirectionMatrix()->GetData();
  const bool identityDirection = direction[0] == 1.0 && direction[4] == 1.0 &&
    direction[8] == 1.0 && direction[1] == 0.0 && direction[2] == 0.0 && direction[3] == 0.0 &&
    direction[5] == 0.0 && direction[6] == 0.0 && direction[7] == 0.0;
  std::string error;
  if (glslScheme == 0)
  {
    const char* name = vtkBCCInterpolatorFactory::GetSchemeName(effectiveScheme);
    error = std::string("The scheme '") + (name ? name : "?") +
      "' has no GPU implementation; use one of " + vtkBCCGLSLReconstruction::SupportedNames() +
      ".";
  }
  else if (!clone)
  {
    error = "The input was not prepared by the superclass.";
  }
  else if (vtkMultiVolume::SafeDownCast(vol))
  {
    error = "vtkMultiVolume is not supported on BCC volumes.";
  }
  else if (this->MaskInput)
  {
    error = "Masks are not supported on BCC volumes.";
  }
  else if (this->CellFlag)
  {
    error = "BCC volumes need point scalars (the samples are lattice sites).";
  }
  else if (!identityDirection)
  {
    error = "BCC volumes with a non-identity direction matrix are not supported.";
  }
  else if (this->ToneShading && !property->GetShade())
  {
    error = "Tone shading needs the volume property's Shade on.";
  }
  else if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2)
  {
    std::ostringstream message;
    message << "The GPU ray caster needs at least 2 samples along each axis of a BCC volume, got "
            << dims[0] << " x " << dims[1] << " x " << dims[2] << ".";
    error = message.str();
  }
  vtkDataArray* scalars = nullptr;
  if (error.empty())
  {
    int cellFlag = 0;
    scalars = vtkAbstractMapper::GetScalars(
      clone, this->ScalarMode, this->ArrayAccessMode, this->ArrayId, this->ArrayName, cellFlag);
    if (!scalars)
    {
      error = "The input has no scalars to render.";
    }
    else if (glslScheme == 6 && scalars->GetNumberOfComponents() != 1 &&
      scalars != this->Internals->Coefficients.GetPointer())
    {
      error = "The quintic box spline reconstructs one-component scalars only.";
    }
    else if (glslScheme == 7 && scalars->GetNumberOfComponents() != 1)
    {
      error = "The two-lattice cubic B-spline reconstructs one-component scalars only.";
    }
    else if (glslScheme == 7 && vtkBCCVolumeMapperHelper::IsPiece(input))
    {
      error = "The two-lattice cubic B-spline's solve is global: a piece of a split volume "
              "(ghost samples present) cannot reproduce the serial coefficients; use another "
              "scheme for distributed rendering.";
    }
    else if (glslScheme == 6 && vtkBCCVolumeMapperHelper::IsPiece(input))
    {
      error = "The quintic box spline's prefilter is global: a piece of a split volume "
              "(ghost samples present) cannot reproduce the serial coefficients; use another "
              "scheme for distributed rendering.";
    }
  }
  if (!error.empty())
  {
    vtkErrorMacro(<< error);
    return;
  }

  // The quintic box spline samples its coefficients: they replace the scalars
  // of the superclass's copy of the input (never the input itself).
  if (glslScheme == 6 && scalars != this->Internals->Coefficients.GetPointer())
  {
    vtkInternals& internals = *this->Internals;
    const vtkMTimeType sourceTime = std::max(scalars->GetMTime(), input->GetMTime());
    if (internals.CoefficientSource != scalars || internals.CoefficientTime < sourceTime)
    {
      if (!vtkBCCGLSLReconstruction::BoxSplineCoefficients(input, scalars, internals.Coefficients))
      {
        vtkErrorMacro("Could not compute the quintic box spline coefficients.");
        return;
      }
      internals.CoefficientSource = scalars;
      internals.CoefficientTime = sourceTime;
    }
    internals.Coefficients->SetName(scalars->GetName() ? scalars->GetName() : "BCCBoxSplineCoefficients");
    vtkBCCGLSLReconstruction::ReportSampleRange(internals.Coefficients, scalars);
    vtkPointData* pointData = clone->GetPointData();
    if (pointData->GetScalars() == scalars)
    {
      pointData->SetScalars(internals.Coefficients);
    }
    else
    {
      pointData->AddArray(internals.Coefficients);
    }
  }

  // The two-lattice cubic B-spline samples its two sub-lattice grids of coefficients, one
  // texture of other dimensions (vtkBCCGLSLReconstruction::TwoLatticeCoefficients): they
  // replace the copy's scalars and extent (until the superclass copies a changed input again).
  int textureDims[3] = { dims[0], dims[1], dims[2] };
  if (glslScheme == 7 && scalars == this->Internals->TwoLattice.GetPointer())
  {
    std::copy_n(this->Internals->TwoLatticeDims, 3, textureDims);
  }
  else if (glslScheme == 7)
  {
    vtkInternals& internals = *this->Internals;
    const vtkMTimeType sourceTime = std::max(scalars->GetMTime(), input->GetMTime());
    if (internals.TwoLatticeSource != scalars || internals.TwoLatticeTime < sourceTime)
    {
      if (!vtkBCCGLSLReconstruction::TwoLatticeCoefficients(
            input, scalars, internals.TwoLattice, internals.TwoLatticeDims))
      {
        vtkErrorMacro("Could not compute the two-lattice cubic B-spline coefficients.");
        return;
      }
      internals.TwoLatticeSource = scalars;
      internals.TwoLatticeTime = sourceTime;
    }
    internals.TwoLattice->SetName(scalars->GetName() ? scalars->GetName() : "BCCTwoLatticeCoefficients");
    vtkBCCGLSLReconstruction::ReportSampleRange(internals.TwoLattice, scalars);
    std::copy_n(internals.TwoLatticeDims, 3, textureDims);
    clone->SetExtent(0, textureDims[0] - 1, 0, textureDims[1] - 1, 0, textureDims[2] - 1);
    vtkPointData* pointData = clone->GetPointData();
    pointData->Initialize();
    pointData->SetScalars(internals.TwoLattice);
  }

  // Widen the copy's box to the BCC bounds; the shader undoes it. A piece of
  // a split volume composites only the samples of its owned region (below),
  // while the box and the texture keep the ghost planes the reconstruction
  // reads across the piece boundary.
  double bounds[6], owned[6];
  vtkBCCVolumeMapperHelper::GetSampleBounds(input, bounds);
  vtkBCCVolumeMapperHelper::GetOwnedBounds(input, owned);
  const double* origin = input->GetOrigin();
  const double* spacing = input->GetSpacing();
  const int* extent = input->GetExtent();
  double boxOrigin[3], boxSpacing[3];
  float indexScale[3], indexOffset[3];
  // The whole volume's box (dataset coordinates), where the serial ray enters: the
  // samples' box grown by the planes the whole extent has beyond the piece's.
  int whole[6];
  this->GetPieceWholeExtent(input, whole);
  double wholeBounds[6];
  for (int a = 0; a < 3; ++a)
  {
    wholeBounds[2 * a] = bounds[2 * a] - (extent[2 * a] - whole[2 * a]) * spacing[a];
    wholeBounds[2 * a + 1] = bounds[2 * a + 1] + (whole[2 * a + 1] - extent[2 * a + 1]) * spacing[a];
  }
  // The box VTK rasterises is 1e-4 of the whole volume's diagonal larger than the samples'
  // box on every side (the same margin in every piece; a pixel spanning more than 1e-4 of
  // the diagonal / 256, the rasteriser's sub-pixel precision, is covered), so that every
  // pixel whose ray meets the volume gets a fragment however the box's triangles are
  // rasterised; the shader decides from the ray which samples it has
  // (vtkBCCOwnedRegion.glsl), the same in every piece and in the serial render. (A larger
  // margin moved silhouette samples: 1e-3 cost 0.4 dB on Marschner-Lobb.)
  const double margin = 1e-4 *
    std::sqrt(vtkMath::Distance2BetweenPoints(
      std::array<double, 3>{ wholeBounds[0], wholeBounds[2], wholeBounds[4] }.data(),
      std::array<double, 3>{ wholeBounds[1], wholeBounds[3], wholeBounds[5] }.data()));
  for (int a = 0; a < 3; ++a)
  {
    // Position of index 0 of the copy (VTK rebased the extent to 0).
    const double first = origin[a] + extent[2 * a] * spacing[a];
    boxOrigin[a] = bounds[2 * a] - margin;
    boxSpacing[a] = (bounds[2 * a + 1] - bounds[2 * a] + 2.0 * margin) / (textureDims[a] - 1);
    // u = ((boxOrigin - first) + (tc n - 1/2) boxSpacing) / spacing, n the texture's size.
    const double ratio = boxSpacing[a] / spacing[a];
    indexScale[a] = static_cast<float>(textureDims[a] * ratio);
    indexOffset[a] = static_cast<float>((boxOrigin[a] - first) / spacing[a] - 0.5 * ratio);
  }
  clone->SetOrigin(boxOrigin);
  clone->SetSpacing(boxSpacing);
  // The owned region in dataset coordinates (where the shader computes the serial ray's
  // samples); unbounded where the piece ends with the volume.
  float ownedMin[3], ownedMax[3];
  for (int a = 0; a < 3; ++a)
  {
    ownedMin[a] = owned[2 * a] > bounds[2 * a] ? static_cast<float>(owned[2 * a]) : -1e30f;
    ownedMax[a] =
      owned[2 * a + 1] < bounds[2 * a + 1] ? static_cast<float>(owned[2 * a + 1]) : 1e30f;
  }
  // The ghost planes only feed the reconstruction: no blanking (see GetInput).
  // (The copy persists while the input is unchanged: decide on the input.)
  const bool piece = input->GetPointData()->GetArray(vtkDataSetAttributes::GhostArrayName()) ||
    input->GetCellData()->GetArray(vtkDataSetAttributes::GhostArrayName());
  clone->GetPointData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());
  clone->GetCellData()->RemoveArray(vtkDataSetAttributes::GhostArrayName());

  // Shader library and uniforms.
  std::ostringstream code;
  code << (this->EmptySpaceSkipping ? EmptySpaceDeclarations() : std::string(UniformsTag) + "\n")
       << SampleGridDeclarations()
       << vtkBCCGLSLReconstruction::Library(
            effectiveScheme, property->GetInterpolationType() == VTK_LINEAR_INTERPOLATION)
       << "vec4 bccTexture3D(sampler3D volume, vec3 tc)\n{\n  return bccReconstruct(volume, tc);\n}\n"
       << "#undef texture3D\n#define texture3D bccTexture3D\n";
  std::string gradient;
  if (this->GetEffectiveGradientSource(effectiveScheme) == SCHEME_DERIVATIVE)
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
    std::string(vtkBCCOwnedRegion) + "\n" +
      (this->EmptySpaceSkipping ? EmptySpaceCode() : std::string()) + OwnedRegionTag + "\n",
    this->EmptySpaceSkipping ? EmptySpaceTakenCode() : std::string());
  vtkUniforms* uniforms = shaderProperty->GetFragmentCustomUniforms();
  uniforms->SetUniform3f("bccIndexScale", indexScale);
  uniforms->SetUniform3f("bccIndexOffset", indexOffset);
  SetSampleGridUniforms(
    uniforms, wholeBounds, ownedMin, ownedMax, this->GetUseJittering(), true);
  uniforms->SetUniformi("bccFirstParity", lattice.FirstPlaneParity);
  const float doubledSpacing[3] = { static_cast<float>(0.5 * spacing[0]),
    static_cast<float>(0.5 * spacing[1]), static_cast<float>(spacing[2]) };
  uniforms->SetUniform3f("bccDoubledSpacing", doubledSpacing);
  uniforms->SetUniformf("bccCosineLambda", 1.0f);

  // Sample distance: the lattice's equivalent Cartesian spacing T / sqrt(2)
  // (in world units through the volume's matrix) instead of the smallest
  // spacing, set without Modified() so no shader is rebuilt.
  const double savedDistance = this->SampleDistance;
  const vtkTypeBool savedAuto = this->AutoAdjustSampleDistances;
  if (savedAuto)
  {
    const double* h = lattice.EquivalentCartesianSpacing;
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
  this->LastSampleDistance = this->SampleDistance;
  // Empty-space skipping over the array the superclass uploads (the quintic box spline's
  // coefficients in place of the samples).
  bool activated = false;
  if (this->EmptySpaceSkipping)
  {
    vtkDataArray* uploaded = glslScheme == 6 ? this->Internals->Coefficients.GetPointer() : scalars;
    activated = this->PrepareEmptySpaceSkipping(ren, vol, uploaded, dims, true,
      lattice.FirstPlaneParity, effectiveScheme, indexScale, indexOffset);
    this->Internals->SetOccupancyGeometry(input);
  }
  this->PieceWithoutGhosts = piece ? clone : nullptr;
  this->Superclass::GPURender(ren, vol);
  if (activated)
  {
    this->Internals->OccupancyTexture->Deactivate();
  }
  this->PieceWithoutGhosts = nullptr;
  this->SampleDistance = savedDistance;
  this->AutoAdjustSampleDistances = savedAuto;
}

//------------------------------------------------------------------------------
bool vtkBCCGPURayCastMapper::PrepareEmptySpaceSkipping(vtkRenderer* ren, vtkVolume* vol,
  vtkDataArray* scalars, const int dims[3], bool bcc, int firstParity, int scheme,
  const float indexScale[3], const float indexOffset[3])
{
  vtkInternals& internals = *this->Internals;
  vtkUniforms* uniforms = vol->GetShaderProperty()->GetFragmentCustomUniforms();
  internals.LastSkipped = false;
  uniforms->SetUniformi("bccSkipOn", 0);
  uniforms->SetUniformi("bccSkipIso", 0);
  uniforms->SetUniform3f("bccSkipScale", indexScale);
  uniforms->SetUniform3f("bccSkipOffset", indexOffset);
  uniforms->SetUniformf("bccSkipBrickSize", static_cast<float>(internals.Occupancy.BrickSize));
  const float one[3] = { 1.0f, 1.0f, 1.0f };
  uniforms->SetUniform3f("bccSkipBricks", one);
  uniforms->SetUniformi("bccOccupancy", 0);

  // The shader declares the occupancy sampler whether or not this frame skips: it must name a
  // 3D texture of its own (GL refuses to draw with samplers of two types on one unit), so a
  // frame that does not skip binds a one-brick texture.
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!window)
  {
    return false;
  }
  vtkTextureObject* texture = internals.OccupancyTexture;
  texture->SetContext(window);
  const auto bindWithoutSkipping = [&]()
  {
    if (internals.OccupancyUploaded || !texture->GetHandle())
    {
      const unsigned char occupied = 255;
      texture->SetMinificationFilter(vtkTextureObject::Nearest);
      texture->SetMagnificationFilter(vtkTextureObject::Nearest);
      if (!texture->Create3DFromRaw(1, 1, 1, 1, VTK_UNSIGNED_CHAR, const_cast<unsigned char*>(&occupied)))
      {
        return false;
      }
      internals.OccupancyUploaded = false;
    }
    texture->Activate();
    uniforms->SetUniformi("bccOccupancy", texture->GetTextureUnit());
    return true;
  };

  // What cannot be skipped (class doc).
  vtkVolumeProperty* property = vol->GetProperty();
  const int blend = this->GetBlendMode();
  bcc::OccupancyKernel kernel;
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  if (!scalars || scalars->GetNumberOfComponents() != 1 || !scalars->HasStandardMemoryLayout() ||
    this->MaskInput || property->GetTransferFunctionMode() != vtkVolumeProperty::TF_1D ||
    blend == vtkVolumeMapper::SLICE_BLEND || !opacity ||
    !OccupancyKernelOf(scheme, property->GetInterpolationType(), kernel))
  {
    return bindWithoutSkipping();
  }

  // The grid of the uploaded array (rebuilt when it, its shape or the kernel change).
  const std::array<int, 6> shape = { { dims[0], dims[1], dims[2], firstParity, bcc ? 1 : 0,
    static_cast<int>(kernel) } };
  if (internals.OccupancySource != scalars || internals.OccupancySourceTime != scalars->GetMTime() ||
    internals.OccupancyShape != shape)
  {
    const bcc::Index size[3] = { dims[0], dims[1], dims[2] };
    const auto parallelFor = [](bcc::Index begin, bcc::Index end, const auto& body)
    { vtkBCCSMPTools::For(begin, end, [&](vtkIdType b, vtkIdType e) { body(b, e); }); };
    bool built = false;
    switch (scalars->GetDataType())
    {
      vtkTemplateMacro(built = internals.Occupancy.Build(
                         static_cast<const VTK_TT*>(scalars->GetVoidPointer(0)), 1, 0, size, bcc,
                         firstParity, bcc::KernelIndexReach(kernel), parallelFor));
    }
    internals.OccupancySource = built ? scalars : nullptr;
    internals.OccupancySourceTime = scalars->GetMTime();
    internals.OccupancyShape = shape;
    internals.OccupancyClassified = false;
    internals.OccupancyUploaded = false;
    if (!built)
    {
      return bindWithoutSkipping();
    }
  }

  // Classification against the transfer functions and the blend mode: the scalar opacity
  // as its GPU table reads it (clamped to the table's range; the table interpolates
  // between 1024 or more entries, so the interval grows by two of them).
  double range[2];
  if (this->GetScalarOpacityRangeType() == vtkGPUVolumeRayCastMapper::SCALAR)
  {
    scalars->GetRange(range, 0);
  }
  else
  {
    opacity->GetRange(range);
  }
  const double* average = this->GetAverageIPScalarRange();
  vtkContourValues* iso = property->GetIsoSurfaceValues();
  const std::array<double, 8> key = { { static_cast<double>(property->GetMTime()),
    static_cast<double>(opacity->GetMTime()), static_cast<double>(iso->GetMTime()),
    static_cast<double>(blend), range[0], range[1], average[0], average[1] } };
  if (!internals.OccupancyClassified || internals.ClassifiedFor != key)
  {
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
    const double cell = (range[1] - range[0]) / 1023.0;
    const double margin = std::max(2.0 * cell, 1e-6 * std::max(std::abs(range[0]), std::abs(range[1])));
    double dataRange[2];
    scalars->GetRange(dataRange, 0);
    const double tolerance = 1e-4 * std::max(dataRange[1] - dataRange[0], 1e-30);
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> isoValues(static_cast<std::size_t>(iso->GetNumberOfContours()));
    iso->GetValues(isoValues.data());
    bcc::Index empty = 0;
    switch (blend)
    {
      case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
        empty = internals.Occupancy.Classify(
          [&](double, double hi) { return zero.IsZeroOver(-inf, hi + margin); });
        break;
      case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
        empty = internals.Occupancy.Classify(
          [&](double lo, double) { return zero.IsZeroOver(lo - margin, inf); });
        break;
      case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
        empty = internals.Occupancy.Classify([&](double lo, double hi)
          { return hi < average[0] - tolerance || lo > average[1] + tolerance; });
        break;
      case vtkVolumeMapper::ISOSURFACE_BLEND:
        empty = internals.Occupancy.Classify(
          [&](double lo, double hi)
          {
            return std::none_of(isoValues.begin(), isoValues.end(), [&](double v)
              { return v >= lo - tolerance && v <= hi + tolerance; });
          });
        break;
      default: // composite, additive
        empty = internals.Occupancy.Classify(
          [&](double lo, double hi) { return zero.IsZeroOver(lo - margin, hi + margin); });
        break;
    }
    internals.ClassifiedFor = key;
    internals.OccupancyClassified = true;
    internals.OccupancyUploaded = false;
    internals.OccupancyEmpty = empty;
  }
  // Skipping pays where at least a third of the bricks are empty: the per-sample test costs
  // more than it saves below (software GL, python3 -m vtkbcc gpu: Marschner-Lobb with 22%
  // empty bricks took 1.12x the frame time, the CT head with 62% 0.85x, MNI152 with 73% 0.66x).
  if (3 * internals.OccupancyEmpty < internals.Occupancy.NumberOfBricks())
  {
    return bindWithoutSkipping();
  }

  // The texture, one byte per brick (0 empty, 255 may be visible).
  if (!internals.OccupancyUploaded || !texture->GetHandle())
  {
    std::vector<unsigned char> bytes(internals.Occupancy.Occupied.size());
    std::transform(internals.Occupancy.Occupied.begin(), internals.Occupancy.Occupied.end(),
      bytes.begin(), [](unsigned char o) { return static_cast<unsigned char>(o ? 255 : 0); });
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
    texture->SetWrapR(vtkTextureObject::ClampToEdge);
    const auto& bricks = internals.Occupancy.Bricks;
    if (!texture->Create3DFromRaw(static_cast<unsigned int>(bricks[0]),
          static_cast<unsigned int>(bricks[1]), static_cast<unsigned int>(bricks[2]), 1,
          VTK_UNSIGNED_CHAR, bytes.data()))
    {
      vtkErrorMacro("Could not upload the occupancy texture; rendering without empty-space "
                    "skipping.");
      return bindWithoutSkipping();
    }
    internals.OccupancyUploaded = true;
  }
  texture->Activate();
  const auto& bricks = internals.Occupancy.Bricks;
  const float brickCount[3] = { static_cast<float>(bricks[0]), static_cast<float>(bricks[1]),
    static_cast<float>(bricks[2]) };
  uniforms->SetUniform3f("bccSkipBricks", brickCount);
  uniforms->SetUniformi("bccOccupancy", texture->GetTextureUnit());
  uniforms->SetUniformi("bccSkipIso", blend == vtkVolumeMapper::ISOSURFACE_BLEND ? 1 : 0);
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
  os << indent << "LastSampleDistance: " << this->LastSampleDistance << "\n";
  os << indent << "WholeExtent: " << this->WholeExtent[0] << " " << this->WholeExtent[1] << " "
     << this->WholeExtent[2] << " " << this->WholeExtent[3] << " " << this->WholeExtent[4] << " "
     << this->WholeExtent[5] << "\n";
}
