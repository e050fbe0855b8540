#include "vtkBCCVolumeRepresentation.h"

#include "vtkBCCImageData.h"
#include "vtkBCCProjectedTetrahedraMapper.h"

#include "vtkAlgorithm.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOutlineSource.h"
#include "vtkSmartPointer.h"

vtkStandardNewMacro(vtkBCCVolumeRepresentation);

//------------------------------------------------------------------------------
vtkBCCVolumeRepresentation::vtkBCCVolumeRepresentation()
{
  // Replaces the superclass's vtkMultiBlockVolumeMapper; the superclass
  // connects it to the delivered data and the actor on every render request.
  this->VolumeMapper = vtkSmartPointer<vtkBCCProjectedTetrahedraMapper>::New();
}

//------------------------------------------------------------------------------
vtkBCCVolumeRepresentation::~vtkBCCVolumeRepresentation() = default;

//------------------------------------------------------------------------------
vtkBCCProjectedTetrahedraMapper* vtkBCCVolumeRepresentation::GetBCCMapper()
{
  return static_cast<vtkBCCProjectedTetrahedraMapper*>(this->VolumeMapper.GetPointer());
}

//------------------------------------------------------------------------------
int vtkBCCVolumeRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCVolumeRepresentation::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The superclass caches a vtkImageData::ShallowCopy of the input (field
  // data, and so the lattice description, included) and takes the outline
  // and the geometry bounds from the cache's vtkImageData bounds.
  if (!this->Superclass::RequestData(request, inputVector, outputVector))
  {
    return 0;
  }
  // On a BCC volume those bounds miss the half shift of the odd planes:
  // take the lattice's (the mapper's) bounds instead.
  if (vtkSmartPointer<vtkBCCImageData> bcc = vtkBCCImageData::GetBCCView(this->Cache))
  {
    double bounds[6];
    bcc->GetBounds(bounds);
    if (vtkMath::AreBoundsInitialized(bounds))
    {
      this->OutlineSource->SetBounds(bounds);
      this->OutlineSource->Update();
      this->OutlineSource->GetBounds(this->DataBounds);
    }
  }
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetOpticalModel(int model)
{
  this->GetBCCMapper()->SetOpticalModel(model);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetShadingModel(int model)
{
  this->GetBCCMapper()->SetShadingModel(model);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetVisibilityOrder(int order)
{
  this->GetBCCMapper()->SetVisibilityOrder(order);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetPreIntegrationScalarResolution(int resolution)
{
  this->GetBCCMapper()->SetPreIntegrationScalarResolution(resolution);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetPreIntegrationLengthResolution(int resolution)
{
  this->GetBCCMapper()->SetPreIntegrationLengthResolution(resolution);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetShadingExtinction(double extinction)
{
  this->GetBCCMapper()->SetShadingExtinction(extinction);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetGradientMethod(int method)
{
  this->GetBCCMapper()->SetGradientMethod(method);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetGradientArrayName(const char* name)
{
  this->GetBCCMapper()->SetGradientArrayName(name);
}

//------------------------------------------------------------------------------
int vtkBCCVolumeRepresentation::GetRenderingBCC()
{
  // The mapper only knows its input once a frame was drawn.
  return this->GetBCCMapper()->GetInput() && this->GetBCCMapper()->IsRenderingBCC() ? 1 : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCVolumeRepresentation::GetNumberOfTetrahedra()
{
  return this->GetBCCMapper()->GetNumberOfTetrahedra();
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCVolumeRepresentation::GetNumberOfVisibleTetrahedra()
{
  return this->GetBCCMapper()->GetNumberOfVisibleTetrahedra();
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCVolumeRepresentation::GetNumberOfDrawnTetrahedra()
{
  return this->GetBCCMapper()->GetNumberOfDrawnTetrahedra();
}

//------------------------------------------------------------------------------
double vtkBCCVolumeRepresentation::GetLastRenderTime()
{
  return this->GetBCCMapper()->GetLastRenderTime();
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BCCMapper:\n";
  this->GetBCCMapper()->PrintSelf(os, indent.GetNextIndent());
}
