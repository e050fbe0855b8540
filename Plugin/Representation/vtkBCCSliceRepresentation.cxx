#include "vtkBCCSliceRepresentation.h"

#include "vtkBCCImageData.h"
#include "vtkBCCInterpolatorFactory.h"
#include "vtkBCCResampleToCartesian.h"
#include "vtkBCCVolumeMapperHelper.h"

#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(vtkBCCSliceRepresentation);

//------------------------------------------------------------------------------
vtkBCCSliceRepresentation::vtkBCCSliceRepresentation()
  : Scheme(vtkBCCInterpolatorFactory::BARYCENTRIC)
{
  this->Resampler->SetMethodToBarycentric();
}

//------------------------------------------------------------------------------
vtkBCCSliceRepresentation::~vtkBCCSliceRepresentation() = default;

//------------------------------------------------------------------------------
void vtkBCCSliceRepresentation::SetScheme(int scheme)
{
  if (scheme == this->Scheme)
  {
    return;
  }
  this->Scheme = scheme;
  // Barycentric is the resampler's own method (a point outside every
  // tetrahedron of the jagged boundary takes its nearest sample); any other
  // scheme goes through the factory's interpolator.
  this->Resampler->SetScheme(scheme == vtkBCCInterpolatorFactory::BARYCENTRIC ? -1 : scheme);
  this->MarkModified();
}

//------------------------------------------------------------------------------
int vtkBCCSliceRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->SlicingBCC = false;
  vtkImageData* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkImageData::GetData(inputVector[0], 0)
    : nullptr;
  if (!input || !vtkBCCImageData::HasLatticeDescription(input))
  {
    // Cartesian data (or none on this process): the superclass's plane of the samples.
    return this->Superclass::RequestData(request, inputVector, outputVector);
  }
  vtkMath::UninitializeBounds(this->WholeBounds);
  if (this->SliceBCC(input))
  {
    this->SlicingBCC = true;
  }
  else
  {
    this->SliceData->Initialize();
  }
  // What the superclass's superclass does after the slice is made (the
  // superclass itself would extract a plane of the samples).
  return this->vtkPVDataRepresentation::RequestData(request, inputVector, outputVector);
}

//------------------------------------------------------------------------------
bool vtkBCCSliceRepresentation::SliceBCC(vtkImageData* input)
{
  if (vtkBCCVolumeMapperHelper::IsPiece(input))
  {
    vtkErrorMacro("The Slice representation of a BCC volume needs the whole lattice; a piece of a "
                  "split volume (distributed rendering with MPI) is not supported. Use the BCC "
                  "Slice filter or Resample To Cartesian instead; nothing is drawn.");
    return false;
  }
  vtkSmartPointer<vtkBCCImageData> lattice = vtkBCCImageData::GetBCCView(input);
  if (!lattice)
  {
    vtkErrorMacro("The input's BCC lattice description is invalid; nothing is drawn.");
    return false;
  }
  lattice->GetBounds(this->WholeBounds);

  // The coloured point array becomes the active scalars of a copy: the
  // resampler reconstructs the active scalars, under their name.
  auto copy = vtkSmartPointer<vtkImageData>::New();
  copy->ShallowCopy(input);
  vtkDataArray* array = nullptr;
  vtkInformation* arrayInfo = this->GetInputArrayInformation(0);
  const char* name = arrayInfo && arrayInfo->Has(vtkDataObject::FIELD_NAME())
    ? arrayInfo->Get(vtkDataObject::FIELD_NAME())
    : nullptr;
  if (name && name[0])
  {
    const int association = arrayInfo->Has(vtkDataObject::FIELD_ASSOCIATION())
      ? arrayInfo->Get(vtkDataObject::FIELD_ASSOCIATION())
      : vtkDataObject::FIELD_ASSOCIATION_POINTS;
    if (association != vtkDataObject::FIELD_ASSOCIATION_POINTS)
    {
      vtkErrorMacro("The Slice representation of a BCC volume reconstructs point arrays (the "
                    "samples at the lattice sites); '"
        << name << "' is not one. Colour by a point array; nothing is drawn.");
      return false;
    }
    array = copy->GetPointData()->GetArray(name);
  }
  if (!array)
  {
    array = copy->GetPointData()->GetScalars();
  }
  if (!array && copy->GetPointData()->GetNumberOfArrays() > 0)
  {
    array = copy->GetPointData()->GetArray(0);
  }
  if (!array)
  {
    vtkErrorMacro("The BCC volume has no point array to show on the slice; nothing is drawn.");
    return false;
  }
  copy->GetPointData()->SetScalars(array);

  // The resampler's Cartesian grid, and its plane nearest to the position
  // of the Slice index on the input's index grid.
  this->Resampler->SetInputData(copy);
  this->Resampler->UpdateInformation();
  vtkInformation* outInfo = this->Resampler->GetOutputInformation(0);
  if (!outInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()) ||
    !outInfo->Has(vtkDataObject::ORIGIN()) || !outInfo->Has(vtkDataObject::SPACING()))
  {
    return false; // the resampler reported why
  }
  int whole[6];
  double origin[3], spacing[3];
  outInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
  outInfo->Get(vtkDataObject::ORIGIN(), origin);
  outInfo->Get(vtkDataObject::SPACING(), spacing);
  const int axis = this->SliceMode == YZ_PLANE ? 0 : (this->SliceMode == XZ_PLANE ? 1 : 2);
  const int* extent = input->GetExtent();
  const int planes = extent[2 * axis + 1] - extent[2 * axis] + 1;
  const int slice = std::min(static_cast<int>(std::min<unsigned int>(this->Slice, VTK_INT_MAX)),
    std::max(planes - 1, 0));
  const double position =
    input->GetOrigin()[axis] + (extent[2 * axis] + slice) * input->GetSpacing()[axis];
  const long nearest = std::lround((position - origin[axis]) / spacing[axis]);
  const int plane = static_cast<int>(std::min<long>(
    std::max<long>(nearest, whole[2 * axis]), whole[2 * axis + 1]));
  int planeExtent[6];
  std::copy(whole, whole + 6, planeExtent);
  planeExtent[2 * axis] = planeExtent[2 * axis + 1] = plane;
  if (!this->Resampler->UpdateExtent(planeExtent))
  {
    return false;
  }
  vtkImageData* resampled = this->Resampler->GetOutput();
  if (!resampled->GetPointData()->GetScalars())
  {
    return false; // the resampler reported why
  }
  this->SliceData->ShallowCopy(resampled);
  return true;
}

//------------------------------------------------------------------------------
void vtkBCCSliceRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const char* name = vtkBCCInterpolatorFactory::GetSchemeName(this->Scheme);
  os << indent << "Scheme: " << (name ? name : "(unknown)") << "\n";
  os << indent << "SlicingBCC: " << (this->SlicingBCC ? "yes" : "no") << "\n";
}
