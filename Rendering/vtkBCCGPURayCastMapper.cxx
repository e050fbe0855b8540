#include "vtkBCCGPURayCastMapper.h"

#include "vtkBCCGLSLReconstruction.h"
#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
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
#include "vtkMultiVolume.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkShaderProperty.h"
#include "vtkSmartPointer.h"
#include "vtkUniforms.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtkWeakPointer.h"

#include "vtkBCCGPURayCastGradient.h"
#include "vtkBCCGlobalSampleGrid.h"
#include "vtkBCCOwnedRegion.h"
#include "vtkBCCToneShading.h"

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

}

/** What the mapper keeps between frames. */
class vtkBCCGPURayCastMapper::vtkInternals
{
public:
  explicit vtkInternals(vtkBCCGPURayCastMapper* mapper)
    : Helper(mapper)
  {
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

  // Quintic box spline coefficients of the current input.
  vtkNew<vtkFloatArray> Coefficients;
  vtkDataArray* CoefficientSource = nullptr;
  vtkMTimeType CoefficientTime = 0;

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
    const std::string& ownedRegion)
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
    }
    // Nothing is installed anywhere now (a deleted property had them all).
    this->UniformsCode.clear();
    this->GradientCode.clear();
    this->LightingCode.clear();
    this->SampleGridCode.clear();
    this->OwnedRegionCode.clear();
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
    if (input && !std::equal(whole, whole + 6, input->GetExtent()))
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
        std::string(UniformsTag) + "\n" + SampleGridDeclarations(), std::string(),
        std::string(), SampleGridSetup(),
        std::string(vtkBCCOwnedRegion) + "\n" + OwnedRegionTag + "\n");
      SetSampleGridUniforms(shaderProperty->GetFragmentCustomUniforms(), wholeBounds, ownedMin,
        ownedMax, this->GetUseJittering(), false);
    }
    else
    {
      this->Internals->Remove();
    }
    this->Superclass::GPURender(ren, vol);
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
  code << UniformsTag << "\n"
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
    SampleGridSetup(), std::string(vtkBCCOwnedRegion) + "\n" + OwnedRegionTag + "\n");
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
  this->PieceWithoutGhosts = piece ? clone : nullptr;
  this->Superclass::GPURender(ren, vol);
  this->PieceWithoutGhosts = nullptr;
  this->SampleDistance = savedDistance;
  this->AutoAdjustSampleDistances = savedAuto;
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
  os << indent << "LastSampleDistance: " << this->LastSampleDistance << "\n";
  os << indent << "WholeExtent: " << this->WholeExtent[0] << " " << this->WholeExtent[1] << " "
     << this->WholeExtent[2] << " " << this->WholeExtent[3] << " " << this->WholeExtent[4] << " "
     << this->WholeExtent[5] << "\n";
}
