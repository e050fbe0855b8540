#include "vtkBCCParaViewPipelineGuard.h"

#include "vtkAlgorithm.h"
#include "vtkBCCImageData.h"
#include "vtkBCCPipelineGuard.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationDoubleKey.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkBCCParaViewPipelineGuard);

namespace
{
// Read access to vtkAlgorithm's (protected) default executive prototype.
class DefaultPrototype : public vtkAlgorithm
{
public:
  static vtkExecutive* Get() { return vtkAlgorithm::DefaultExecutivePrototype; }
};
}

//------------------------------------------------------------------------------
vtkBCCParaViewPipelineGuard::vtkBCCParaViewPipelineGuard() = default;

//------------------------------------------------------------------------------
vtkBCCParaViewPipelineGuard::~vtkBCCParaViewPipelineGuard() = default;

//------------------------------------------------------------------------------
void vtkBCCParaViewPipelineGuard::Install()
{
  if (vtkBCCParaViewPipelineGuard::IsInstalled())
  {
    return;
  }
  vtkNew<vtkBCCParaViewPipelineGuard> prototype;
  vtkAlgorithm::SetDefaultExecutivePrototype(prototype);
}

//------------------------------------------------------------------------------
bool vtkBCCParaViewPipelineGuard::IsInstalled()
{
  vtkExecutive* prototype = DefaultPrototype::Get();
  return prototype && prototype->IsA("vtkBCCParaViewPipelineGuard");
}

//------------------------------------------------------------------------------
int vtkBCCParaViewPipelineGuard::ExecuteData(
  vtkInformation* request, vtkInformationVector** inInfoVec, vtkInformationVector* outInfoVec)
{
  vtkAlgorithm* algorithm = this->GetAlgorithm();
  this->RestoreAlgorithmOutputs(outInfoVec);
  if (vtkBCCPipelineGuard::CheckInputs(algorithm, inInfoVec) >= 0)
  {
    // Refused: prepare the outputs as for an execution, then abort without
    // running the algorithm (ExecuteDataEnd initializes aborted outputs).
    this->ExecuteDataStart(request, inInfoVec, outInfoVec);
    algorithm->SetAbortOutput(true);
    this->ExecuteDataEnd(request, inInfoVec, outInfoVec);
    return 1;
  }
  const int result = this->Superclass::ExecuteData(request, inInfoVec, outInfoVec);
  this->DeclareBCCOutputs(outInfoVec);
  return result;
}

//------------------------------------------------------------------------------
void vtkBCCParaViewPipelineGuard::RestoreAlgorithmOutputs(vtkInformationVector* outInfoVec)
{
  const int ports = std::min(static_cast<int>(this->StandIns.size()),
    outInfoVec->GetNumberOfInformationObjects());
  for (int port = 0; port < ports; ++port)
  {
    StandIn& standIn = this->StandIns[port];
    vtkInformation* outInfo = outInfoVec->GetInformationObject(port);
    if (standIn.BCC && outInfo->Get(vtkDataObject::DATA_OBJECT()) == standIn.BCC)
    {
      // Not SetOutputData(): that would reset the pipeline information.
      outInfo->Set(vtkDataObject::DATA_OBJECT(), standIn.AlgorithmOutput);
    }
  }
}

//------------------------------------------------------------------------------
void vtkBCCParaViewPipelineGuard::DeclareBCCOutputs(vtkInformationVector* outInfoVec)
{
  const int ports = outInfoVec->GetNumberOfInformationObjects();
  this->StandIns.resize(static_cast<size_t>(ports));
  for (int port = 0; port < ports; ++port)
  {
    vtkInformation* outInfo = outInfoVec->GetInformationObject(port);
    vtkDataObject* output = outInfo->Get(vtkDataObject::DATA_OBJECT());
    // Exactly a vtkImageData (not a subclass: a vtkBCCImageData is BCC
    // already, other subclasses are left alone), generated and carrying a
    // valid description.
    auto* image = vtkImageData::SafeDownCast(output);
    if (!image || strcmp(image->GetClassName(), "vtkImageData") != 0 ||
      outInfo->Get(vtkAlgorithm::ABORTED()) ||
      !vtkBCCImageData::HasLatticeDescription(image))
    {
      continue;
    }
    StandIn& standIn = this->StandIns[port];
    if (!standIn.BCC)
    {
      standIn.BCC = vtkSmartPointer<vtkBCCImageData>::New();
    }
    standIn.AlgorithmOutput = image;
    standIn.BCC->ShallowCopy(image);
    // What the pipeline recorded on the data it generated (piece, ghost
    // levels, time), so that it does not execute again for the same request.
    vtkInformation* from = image->GetInformation();
    vtkInformation* to = standIn.BCC->GetInformation();
    to->CopyEntry(from, vtkDataObject::DATA_PIECE_NUMBER());
    to->CopyEntry(from, vtkDataObject::DATA_NUMBER_OF_PIECES());
    to->CopyEntry(from, vtkDataObject::DATA_NUMBER_OF_GHOST_LEVELS());
    to->CopyEntry(from, vtkDataObject::DATA_TIME_STEP());
    standIn.BCC->DataHasBeenGenerated();
    outInfo->Set(vtkDataObject::DATA_OBJECT(), standIn.BCC);
  }
}

//------------------------------------------------------------------------------
void vtkBCCParaViewPipelineGuard::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Installed: " << (vtkBCCParaViewPipelineGuard::IsInstalled() ? "yes" : "no")
     << "\n";
}
