#include "vtkBCCImageAlgorithm.h"

#include "vtkBCCAllocation.h"

#include "vtkBCCImageData.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"

//------------------------------------------------------------------------------
vtkBCCImageAlgorithm::vtkBCCImageAlgorithm() = default;

//------------------------------------------------------------------------------
vtkBCCImageAlgorithm::~vtkBCCImageAlgorithm() = default;

//------------------------------------------------------------------------------
bool vtkBCCImageAlgorithm::OutputIsBCC(int)
{
  return true;
}

//------------------------------------------------------------------------------
vtkTypeBool vtkBCCImageAlgorithm::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inInfo, outInfo);
  }
  return bcc::ReportingOutOfMemory(
    this, outInfo, [&] { return this->Superclass::ProcessRequest(request, inInfo, outInfo); });
}

//------------------------------------------------------------------------------
int vtkBCCImageAlgorithm::RequestDataObject(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outInfo)
{
  for (int port = 0; port < this->GetNumberOfOutputPorts(); ++port)
  {
    vtkInformation* info = outInfo->GetInformationObject(port);
    vtkDataObject* current = info->Get(vtkDataObject::DATA_OBJECT());
    const bool wantBCC = this->OutputIsBCC(port);
    const bool isBCC = vtkBCCImageData::SafeDownCast(current) != nullptr;
    if (current && vtkImageData::SafeDownCast(current) && wantBCC == isBCC)
    {
      continue;
    }
    vtkSmartPointer<vtkImageData> output;
    if (wantBCC)
    {
      output = vtkSmartPointer<vtkBCCImageData>::New();
    }
    else
    {
      output = vtkSmartPointer<vtkImageData>::New();
    }
    info->Set(vtkDataObject::DATA_OBJECT(), output);
  }
  return 1;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkBCCImageData> bcc::GetBCCInput(vtkAlgorithm* algorithm, vtkDataObject* input,
  const char* forCartesian, const std::string& subject)
{
  vtkSmartPointer<vtkBCCImageData> view = vtkBCCImageData::GetBCCView(input);
  if (!view)
  {
    vtkErrorWithObjectMacro(algorithm,
      << subject << " (" << input->GetClassName()
                    << ") is not a BCC volume: it is neither a vtkBCCImageData nor a "
                       "vtkImageData carrying the '"
                    << vtkBCCImageData::GetLatticeArrayName() << "' field-data description. "
                    << forCartesian);
  }
  return view;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkBCCImageData> vtkBCCImageAlgorithm::GetBCCInput(
  vtkInformationVector** inInfo, int port, int connection)
{
  vtkInformation* info = inInfo[port]->GetInformationObject(connection);
  vtkDataObject* input = info ? info->Get(vtkDataObject::DATA_OBJECT()) : nullptr;
  if (!input)
  {
    vtkErrorMacro("No input on port " << port << ".");
    return nullptr;
  }
  return bcc::GetBCCInput(this, input,
    "Resample Cartesian data with vtkBCCResampleFromCartesian first.",
    "Input on port " + std::to_string(port));
}

//------------------------------------------------------------------------------
void vtkBCCImageAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
