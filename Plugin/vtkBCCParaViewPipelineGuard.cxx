#include "vtkBCCParaViewPipelineGuard.h"

#include "vtkAlgorithm.h"
#include "vtkBCCPipelineGuard.h"
#include "vtkDataObject.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

#ifdef BCC_GUARD_PYTHON_CALCULATOR
#include "vtkPythonCalculator.h"
#endif

#include <cstring>
#include <string>

vtkStandardNewMacro(vtkBCCParaViewPipelineGuard);

namespace
{
// The Python Calculator evaluates its expression with numpy on the input's
// points and cells (vtkmodules.numpy_interface): the value functions are
// correct on BCC data, the ones below differentiate or measure cells, which
// it maps back to the points wrongly (a BCC volume has about six
// tetrahedra per sample) or measures as Cartesian voxels.
std::string PythonCalculatorRefusal(vtkAlgorithm* algorithm, vtkInformationVector** inInfoVec)
{
#ifdef BCC_GUARD_PYTHON_CALCULATOR
  auto* calculator = vtkPythonCalculator::SafeDownCast(algorithm);
  const char* expression = calculator ? calculator->GetExpression() : nullptr;
  if (!expression || algorithm->GetNumberOfInputPorts() < 1)
  {
    return std::string();
  }
  bool bcc = false;
  for (int i = 0; i < inInfoVec[0]->GetNumberOfInformationObjects(); ++i)
  {
    bcc = bcc ||
      vtkBCCPipelineGuard::ContainsBCCVolume(
        inInfoVec[0]->GetInformationObject(i)->Get(vtkDataObject::DATA_OBJECT()));
  }
  static const char* const cellFunctions[] = { "gradient", "curl", "divergence", "laplacian",
    "strain", "vorticity", "volume", "area", "aspect", "jacobian", "diagonal", "skew", "shear",
    "condition", "max_angle", "min_angle", "cell_" };
  for (const char* function : cellFunctions)
  {
    if (bcc && std::strstr(expression, function))
    {
      return std::string(algorithm->GetClassName()) +
        " would treat the samples of a BCC lattice as Cartesian (BCC volume on input port 0): "
        "its expression uses '" + function +
        "', which works on the cells; use \"BCC Gradient\" (vtkBCCGradientFilter) for "
        "gradients, or \"BCC To Tetrahedra\" (vtkBCCImageDataToUnstructuredGrid) first and "
        "apply Python Calculator to its output instead.";
    }
  }
#else
  (void)algorithm;
  (void)inInfoVec;
#endif
  return std::string();
}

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
  vtkBCCPipelineGuard::RestorePlainOutputs(outInfoVec, this->Replaced);
  const std::string calculatorRefusal = PythonCalculatorRefusal(algorithm, inInfoVec);
  if (!calculatorRefusal.empty() && algorithm->GetMTime() > this->LastRefusal)
  {
    vtkErrorWithObjectMacro(algorithm, << calculatorRefusal.c_str());
    this->LastRefusal = algorithm->GetMTime();
  }
  if (!calculatorRefusal.empty() ||
    vtkBCCPipelineGuard::Refuse(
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
  vtkBCCPipelineGuard::FinishOutputs(algorithm, inInfoVec, outInfoVec, this->Replaced);
  return result;
}

//------------------------------------------------------------------------------
void vtkBCCParaViewPipelineGuard::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Installed: " << (vtkBCCParaViewPipelineGuard::IsInstalled() ? "yes" : "no")
     << "\n";
}
