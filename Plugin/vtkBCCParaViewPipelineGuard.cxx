#include "vtkBCCParaViewPipelineGuard.h"

#include "vtkAlgorithm.h"
#include "vtkBCCPipelineGuard.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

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
  vtkBCCPipelineGuard::RestorePlainOutputs(outInfoVec);
  if (vtkBCCPipelineGuard::Refuse(
        algorithm, inInfoVec, vtkBCCPipelineGuard::PARAVIEW_MENU, &this->LastRefusal))
  {
    // Refused: the outputs are prepared as for an execution and left
    // empty, without running the algorithm.
    this->ExecuteDataStart(request, inInfoVec, outInfoVec);
    vtkBCCPipelineGuard::EmptyOutputs(outInfoVec);
    this->ExecuteDataEnd(request, inInfoVec, outInfoVec);
    return 1;
  }
  const int result = this->Superclass::ExecuteData(request, inInfoVec, outInfoVec);
  vtkBCCPipelineGuard::FinishOutputs(algorithm, inInfoVec, outInfoVec);
  return result;
}

//------------------------------------------------------------------------------
void vtkBCCParaViewPipelineGuard::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Installed: " << (vtkBCCParaViewPipelineGuard::IsInstalled() ? "yes" : "no")
     << "\n";
}
