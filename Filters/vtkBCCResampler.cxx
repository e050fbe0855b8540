#include "vtkBCCResampler.h"

#include "vtkBCCFilterUtilities.h"

#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <cmath>

//------------------------------------------------------------------------------
vtkBCCResampler::vtkBCCResampler() = default;

//------------------------------------------------------------------------------
vtkBCCResampler::~vtkBCCResampler() = default;

//------------------------------------------------------------------------------
bool vtkBCCResampler::StoreDimensions(const double count[3], int dims[3])
{
  constexpr double maximumSamples = 1099511627776.0; // 2^40
  constexpr double maximumPerAxis = 2147483647.0;     // 2^31 - 1 (an int extent)
  for (int a = 0; a < 3; ++a)
  {
    // NaN fails every comparison: test for what is allowed, not for what is not.
    if (!(count[a] >= 1.0 && count[a] <= maximumPerAxis))
    {
      vtkErrorMacro("Invalid output sample count along axis "
        << a << " (" << count[0] << " x " << count[1] << " x " << count[2]
        << "): every axis needs 1 to 2^31-1 samples; check the spacing and size parameters.");
      return false;
    }
  }
  if (!(count[0] * count[1] * count[2] <= maximumSamples))
  {
    vtkErrorMacro("Too many output samples (" << count[0] << " x " << count[1] << " x "
                                              << count[2] << "); the limit is 2^40.");
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    dims[a] = static_cast<int>(count[a]);
  }
  return true;
}

//------------------------------------------------------------------------------
int vtkBCCResampler::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  int inExtent[6] = { 0, -1, 0, -1, 0, -1 };
  double inOrigin[3] = { 0.0, 0.0, 0.0 }, inSpacing[3] = { 1.0, 1.0, 1.0 };
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), inExtent);
  }
  if (inInfo->Has(vtkDataObject::ORIGIN()))
  {
    inInfo->Get(vtkDataObject::ORIGIN(), inOrigin);
  }
  if (inInfo->Has(vtkDataObject::SPACING()))
  {
    inInfo->Get(vtkDataObject::SPACING(), inSpacing);
  }
  int dims[3];
  double origin[3], spacing[3];
  // A factor outside [1e-6, 1e6] makes a one-sample or a 2^40-sample volume
  // (or overflows): refuse it rather than write such a volume over a good file.
  if (this->SizeMode == SPACING_FACTOR &&
    !(this->SpacingFactor >= 1e-6 && this->SpacingFactor <= 1e6))
  {
    vtkErrorMacro("SpacingFactor must be between 1e-6 and 1e6, not " << this->SpacingFactor << ".");
    if (auto* output = vtkImageData::GetData(outInfo))
    {
      output->Initialize();
    }
    return 0;
  }
  if (!this->ComputeOutputGeometry(inExtent, inOrigin, inSpacing, dims, origin, spacing))
  {
    if (auto* output = vtkImageData::GetData(outInfo))
    {
      output->Initialize();
    }
    return 0;
  }
  for (int a = 0; a < 3; ++a)
  {
    if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]) || !std::isfinite(origin[a]) ||
      !std::isfinite(origin[a] + (dims[a] - 1) * spacing[a]))
    {
      vtkErrorMacro("The output geometry overflows: axis "
        << a << " has spacing " << spacing[a] << " and origin " << origin[a]
        << "; check the input spacing and the size parameters.");
      if (auto* output = vtkImageData::GetData(outInfo))
      {
        output->Initialize();
      }
      return 0;
    }
  }
  const int wholeExtent[6] = { 0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  int type = this->OutputScalarType;
  int components = 1;
  if (vtkInformation* scalarInfo = vtkDataObject::GetActiveFieldInformation(
        inInfo, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS))
  {
    if (type == -1 && scalarInfo->Has(vtkDataObject::FIELD_ARRAY_TYPE()))
    {
      type = scalarInfo->Get(vtkDataObject::FIELD_ARRAY_TYPE());
    }
    if (scalarInfo->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS()))
    {
      components = scalarInfo->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS());
    }
  }
  vtkDataObject::SetPointDataActiveScalarInfo(outInfo, type == -1 ? VTK_FLOAT : type, components);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCResampler::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  int wholeExtent[6];
  inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent);
  bcc::RequestInputExtent(inInfo, wholeExtent);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCResampler::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SizeMode: "
     << (this->SizeMode == SPACING_FACTOR ? "SpacingFactor"
                                          : (this->SizeMode == DIMENSIONS ? "Dimensions" : "SourceGrid"))
     << "\n";
  os << indent << "SpacingFactor: " << this->SpacingFactor << "\n";
  os << indent << "OutputDimensions: (" << this->OutputDimensions[0] << ", "
     << this->OutputDimensions[1] << ", " << this->OutputDimensions[2] << ")\n";
  os << indent << "OutputScalarType: "
     << (this->OutputScalarType == -1 ? "same as input"
                                      : vtkImageScalarTypeNameMacro(this->OutputScalarType))
     << "\n";
}
