#include "vtkBCCVolumeRepresentation.h"

#include "vtkBCCGPURayCastMapper.h"
#include "vtkBCCImageData.h"
#include "vtkBCCProjectedTetrahedraMapper.h"
#include "vtkBCCRayCastMapper.h"
#include "vtkBCCTextureSlicingMapper.h"
#include "vtkBCCVolumeMapperHelper.h"

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkObjectFactory.h"
#include "vtkOutlineSource.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkStandardNewMacro(vtkBCCVolumeRepresentation);

//------------------------------------------------------------------------------
vtkBCCVolumeRepresentation::vtkBCCVolumeRepresentation()
{
  // Replaces the superclass's vtkMultiBlockVolumeMapper; the superclass
  // connects it to the delivered data and the actor on every render request.
  this->VolumeMapper = this->GetGPURayCastMapper();
}

//------------------------------------------------------------------------------
vtkBCCVolumeRepresentation::~vtkBCCVolumeRepresentation() = default;

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::ObserveMapper(vtkAlgorithm* mapper)
{
  // (The member-function observers hold the representation weakly.)
  mapper->AddObserver(
    vtkCommand::ProgressEvent, this, &vtkBCCVolumeRepresentation::OnMapperProgress);
  mapper->AddObserver(vtkCommand::EndEvent, this, &vtkBCCVolumeRepresentation::OnMapperProgress);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::OnMapperProgress(
  vtkObject* caller, unsigned long event, void* callData)
{
  auto* mapper = vtkAlgorithm::SafeDownCast(caller);
  const char* text = mapper ? mapper->GetProgressText() : nullptr;
  if (event == vtkCommand::EndEvent)
  {
    this->SetProgressText(nullptr);
    return;
  }
  if (!text || !*text || !callData)
  {
    return; // the mapper's own (empty) pipeline pass
  }
  this->SetProgressText(text);
  this->UpdateProgress(*static_cast<const double*>(callData));
}

//------------------------------------------------------------------------------
vtkVolumeMapper* vtkBCCVolumeRepresentation::GetActiveMapper()
{
  return this->VolumeMapper;
}

//------------------------------------------------------------------------------
vtkBCCProjectedTetrahedraMapper* vtkBCCVolumeRepresentation::GetProjectedTetrahedraMapper()
{
  if (!this->ProjectedTetrahedra)
  {
    this->ProjectedTetrahedra = vtkSmartPointer<vtkBCCProjectedTetrahedraMapper>::New();
    this->ObserveMapper(this->ProjectedTetrahedra);
  }
  return this->ProjectedTetrahedra;
}

//------------------------------------------------------------------------------
vtkBCCGPURayCastMapper* vtkBCCVolumeRepresentation::GetGPURayCastMapper()
{
  if (!this->GPURayCast)
  {
    this->GPURayCast = vtkSmartPointer<vtkBCCGPURayCastMapper>::New();
    this->ObserveMapper(this->GPURayCast);
    if (this->Scheme >= 0)
    {
      this->GPURayCast->SetScheme(this->Scheme);
    }
  }
  return this->GPURayCast;
}

//------------------------------------------------------------------------------
vtkBCCRayCastMapper* vtkBCCVolumeRepresentation::GetCPURayCastMapper()
{
  if (!this->CPURayCast)
  {
    this->CPURayCast = vtkSmartPointer<vtkBCCRayCastMapper>::New();
    this->ObserveMapper(this->CPURayCast);
    if (this->Scheme >= 0)
    {
      this->CPURayCast->SetScheme(this->Scheme);
    }
  }
  return this->CPURayCast;
}

//------------------------------------------------------------------------------
vtkBCCTextureSlicingMapper* vtkBCCVolumeRepresentation::GetTextureSlicingMapper()
{
  if (!this->TextureSlicing)
  {
    this->TextureSlicing = vtkSmartPointer<vtkBCCTextureSlicingMapper>::New();
    this->ObserveMapper(this->TextureSlicing);
    if (this->Scheme >= 0)
    {
      this->TextureSlicing->SetScheme(this->Scheme);
    }
  }
  return this->TextureSlicing;
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetSlicingMode(int mode)
{
  this->GetTextureSlicingMapper()->SetMode(mode);
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetSlicingClassification(int classification)
{
  this->GetTextureSlicingMapper()->SetClassification(classification);
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetSliceSpacing(double spacing)
{
  this->GetTextureSlicingMapper()->SetSliceSpacing(spacing);
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetMultiTextureBlending(int on)
{
  this->GetTextureSlicingMapper()->SetMultiTextureBlending(on);
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetToneShading(int on)
{
  this->GetTextureSlicingMapper()->SetToneShading(on);
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetShearAlongView(int on)
{
  this->GetTextureSlicingMapper()->SetShearAlongView(on);
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetMapperType(int type)
{
  if (type == this->MapperType && this->VolumeMapper)
  {
    return;
  }
  vtkVolumeMapper* next = nullptr;
  switch (type)
  {
    case GPU_RAY_CAST:
      next = this->GetGPURayCastMapper();
      break;
    case PROJECTED_TETRAHEDRA:
      next = this->GetProjectedTetrahedraMapper();
      break;
    case CPU_RAY_CAST:
      next = this->GetCPURayCastMapper();
      break;
    case TEXTURE_SLICING:
      next = this->GetTextureSlicingMapper();
      break;
    default:
      vtkErrorMacro("Unknown mapper type " << type << " (0 GPU ray casting, 1 projected "
                                         "tetrahedra, 2 CPU ray casting, 3 texture slicing).");
      return;
  }
  // Keep what ParaView forwarded to the previous mapper.
  if (vtkVolumeMapper* previous = this->VolumeMapper)
  {
    next->SetBlendMode(previous->GetBlendMode());
    next->SetCropping(previous->GetCropping());
    next->SetCroppingRegionPlanes(previous->GetCroppingRegionPlanes());
    next->SetCroppingRegionFlags(previous->GetCroppingRegionFlags());
    previous->RemoveAllInputs();
  }
  this->MapperType = type;
  this->VolumeMapper = next;
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetScheme(int scheme)
{
  this->Scheme = scheme;
  if (this->GPURayCast)
  {
    this->GPURayCast->SetScheme(scheme);
  }
  if (this->TextureSlicing)
  {
    this->TextureSlicing->SetScheme(scheme);
  }
  if (this->CPURayCast)
  {
    this->CPURayCast->SetScheme(scheme);
  }
  this->MarkModified();
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetGPUGradientSource(int source)
{
  this->GetGPURayCastMapper()->SetGradientSource(source);
  this->MarkModified();
}

//------------------------------------------------------------------------------
int vtkBCCVolumeRepresentation::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCVolumeRepresentation::RequestUpdateExtent(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // ParaView asks for piece (rank, ranks) without ghost levels; the mappers
  // reconstruct across piece boundaries from ghost planes.
  if (!this->Superclass::RequestUpdateExtent(request, inputVector, outputVector))
  {
    return 0;
  }
  for (int i = 0; i < inputVector[0]->GetNumberOfInformationObjects(); ++i)
  {
    vtkInformation* info = inputVector[0]->GetInformationObject(i);
    if (info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) > 1)
    {
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(),
        vtkBCCVolumeRepresentation::PieceGhostLevels);
    }
  }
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
  auto* input = inputVector[0]->GetNumberOfInformationObjects() == 1
    ? vtkImageData::GetData(inputVector[0], 0)
    : nullptr;
  if (input && vtkBCCVolumeMapperHelper::IsBCC(input) && vtkBCCVolumeMapperHelper::IsPiece(input))
  {
    // A piece of a split BCC volume: the superclass cropped its ghost cells
    // (reading the cell ghost array as voxels); the mappers need the ghost
    // planes instead and draw only the owned region, which is also what the
    // view orders the pieces by (the bounds below). A Cartesian piece keeps
    // the superclass's cropping (its voxels are the cells the ghost array
    // describes), as ParaView's own volume representation does.
    if (this->MapperType == CPU_RAY_CAST || this->MapperType == TEXTURE_SLICING)
    {
      vtkErrorMacro("The " << (this->MapperType == CPU_RAY_CAST ? "CPU ray caster" : "texture slicing mapper")
                           << " cannot draw a piece of a split volume (distributed rendering with "
                              "MPI): it does not restrict itself to the piece's region. Use GPU Ray "
                              "Casting or Projected Tetrahedra; nothing is drawn on this process.");
      this->Cache = vtkSmartPointer<vtkImageData>::New();
      this->VolumeMapper->RemoveAllInputs();
      return 1;
    }
    auto cache = vtkSmartPointer<vtkImageData>::New();
    cache->ShallowCopy(input);
    this->GetGPURayCastMapper()->SetWholeExtent(this->WholeExtent);
    this->VolumeMapper->SetInputData(cache);
    this->DataSize = cache->GetActualMemorySize();
    this->Cache = cache;
    double bounds[6];
    vtkBCCVolumeMapperHelper::GetOwnedBounds(cache, bounds);
    if (vtkMath::AreBoundsInitialized(bounds))
    {
      this->OutlineSource->SetBounds(bounds);
      this->OutlineSource->Update();
      this->OutlineSource->GetBounds(this->DataBounds);
    }
    return 1;
  }
  // The whole volume's extent also for a (cropped) Cartesian piece: the GPU ray
  // caster's rays then sample the serial ray's grid.
  this->GetGPURayCastMapper()->SetWholeExtent(this->WholeExtent);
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
  this->GetProjectedTetrahedraMapper()->SetOpticalModel(model);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetShadingModel(int model)
{
  this->GetProjectedTetrahedraMapper()->SetShadingModel(model);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetVisibilityOrder(int order)
{
  this->GetProjectedTetrahedraMapper()->SetVisibilityOrder(order);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetPreIntegrationScalarResolution(int resolution)
{
  this->GetProjectedTetrahedraMapper()->SetPreIntegrationScalarResolution(resolution);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetPreIntegrationLengthResolution(int resolution)
{
  this->GetProjectedTetrahedraMapper()->SetPreIntegrationLengthResolution(resolution);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetShadingExtinction(double extinction)
{
  this->GetProjectedTetrahedraMapper()->SetShadingExtinction(extinction);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetGradientMethod(int method)
{
  this->GetProjectedTetrahedraMapper()->SetGradientMethod(method);
  this->GetCPURayCastMapper()->SetGradientMethod(method);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::SetGradientArrayName(const char* name)
{
  this->GetProjectedTetrahedraMapper()->SetGradientArrayName(name);
  this->GetCPURayCastMapper()->SetGradientArrayName(name);
  this->GetTextureSlicingMapper()->SetGradientArrayName(name);
}

//------------------------------------------------------------------------------
int vtkBCCVolumeRepresentation::GetRenderingBCC()
{
  if (this->MapperType == PROJECTED_TETRAHEDRA)
  {
    // The mapper only knows its input once a frame was drawn.
    vtkBCCProjectedTetrahedraMapper* mapper = this->GetProjectedTetrahedraMapper();
    return mapper->GetInput() && mapper->IsRenderingBCC() ? 1 : 0;
  }
  return vtkBCCImageData::HasLatticeDescription(this->VolumeMapper->GetInput()) ? 1 : 0;
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCVolumeRepresentation::GetNumberOfTetrahedra()
{
  return this->GetProjectedTetrahedraMapper()->GetNumberOfTetrahedra();
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCVolumeRepresentation::GetNumberOfVisibleTetrahedra()
{
  return this->GetProjectedTetrahedraMapper()->GetNumberOfVisibleTetrahedra();
}

//------------------------------------------------------------------------------
vtkIdType vtkBCCVolumeRepresentation::GetNumberOfDrawnTetrahedra()
{
  return this->GetProjectedTetrahedraMapper()->GetNumberOfDrawnTetrahedra();
}

//------------------------------------------------------------------------------
double vtkBCCVolumeRepresentation::GetLastRenderTime()
{
  switch (this->MapperType)
  {
    case PROJECTED_TETRAHEDRA:
      return this->GetProjectedTetrahedraMapper()->GetLastRenderTime();
    case GPU_RAY_CAST:
      return this->GetGPURayCastMapper()->GetTimeToDraw();
    case TEXTURE_SLICING:
      return this->GetTextureSlicingMapper()->GetLastRenderTime();
    default:
      return this->GetCPURayCastMapper()->GetTimeToDraw();
  }
}

//------------------------------------------------------------------------------
void vtkBCCVolumeRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MapperType: " << this->MapperType << "\n";
  os << indent << "Scheme: " << this->Scheme << "\n";
  os << indent << "Mapper:\n";
  this->VolumeMapper->PrintSelf(os, indent.GetNextIndent());
}
