#include "vtkBCCVolumeReader.h"

#include "vtkBCCAllocation.h"
#include "vtkBCCImageData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkFieldData.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

//------------------------------------------------------------------------------
vtkBCCVolumeReader::vtkBCCVolumeReader()
{
  this->SetNumberOfInputPorts(0);
  this->SetScalarArrayName("Scalars");
}

//------------------------------------------------------------------------------
vtkBCCVolumeReader::~vtkBCCVolumeReader()
{
  this->SetReadOptions(nullptr);
  this->SetFileName(nullptr);
  this->SetScalarArrayName(nullptr);
}

//------------------------------------------------------------------------------
int vtkBCCVolumeReader::GetElementSizeOfScalarType(int type)
{
  switch (type)
  {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR:
    case VTK_UNSIGNED_CHAR:
      return 1;
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT:
      return 2;
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_FLOAT:
      return 4;
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

//------------------------------------------------------------------------------
bool vtkBCCVolumeReader::StartDescription(
  FileDescription& description, bcc::sidecar::Sidecar& sidecar, bool& found, std::string& error)
{
  for (int a = 0; a < 3; ++a)
  {
    description.Spacing[a] = this->DataSpacing[a];
    description.Origin[a] = this->DataOrigin[a];
  }
  description.ArrayName = this->ScalarArrayName ? this->ScalarArrayName : "Scalars";
  found = false;
  error.clear();
  const std::string options = this->ReadOptions ? this->ReadOptions : "";
  if ((!this->UseSidecar && options.empty()) || !this->FileName)
  {
    return true;
  }
  found = bcc::sidecar::Read(
    this->FileName, sidecar, error, options, this->GetSidecarFormat(), this->UseSidecar != 0);
  if (!error.empty())
  {
    description.ErrorCode = error.compare(0, 13, "read options:") == 0
      ? vtkErrorCode::UserError
      : vtkErrorCode::FileFormatError;
    return false;
  }
  description.CartesianGrid = sidecar.CartesianGrid;
  return true;
}

//------------------------------------------------------------------------------
int vtkBCCVolumeReader::ScalarTypeOfName(const std::string& name)
{
  static const std::pair<const char*, int> types[] = { { "int8", VTK_SIGNED_CHAR },
    { "uint8", VTK_UNSIGNED_CHAR }, { "int16", VTK_SHORT }, { "uint16", VTK_UNSIGNED_SHORT },
    { "int32", VTK_INT }, { "uint32", VTK_UNSIGNED_INT }, { "float32", VTK_FLOAT },
    { "float64", VTK_DOUBLE }, { "int64", VTK_LONG_LONG }, { "uint64", VTK_UNSIGNED_LONG_LONG } };
  const std::string canonical = bcc::sidecar::CanonicalScalarType(name);
  for (const auto& t : types)
  {
    if (canonical == t.first)
    {
      return t.second;
    }
  }
  return 0;
}

//------------------------------------------------------------------------------
std::string vtkBCCVolumeReader::CheckSidecarFits(
  const bcc::sidecar::Sidecar& sidecar, std::uint64_t describedBytes, std::uint64_t fileSize)
{
  const std::string path = bcc::sidecar::PathOf(this->FileName);
  std::ostringstream why;
  if (sidecar.FileSize >= 0 && static_cast<std::uint64_t>(sidecar.FileSize) != fileSize)
  {
    why << "its sidecar " << path << " was written for a file of " << sidecar.FileSize
        << " bytes, but the file has " << fileSize << " bytes: the sidecar is stale (remove it or "
        << "write the file again)";
  }
  else if (describedBytes != fileSize)
  {
    why << "its sidecar " << path << " describes " << describedBytes << " bytes, but the file has "
        << fileSize << " bytes: the sidecar disagrees with the file";
  }
  return why.str();
}

//------------------------------------------------------------------------------
unsigned long vtkBCCVolumeReader::DescribeErrorCode(const FileDescription& description)
{
  if (!this->FileName || !*this->FileName)
  {
    return vtkErrorCode::NoFileNameError;
  }
  struct stat info;
  if (::stat(this->FileName, &info) != 0)
  {
    return vtkErrorCode::FileNotFoundError;
  }
  if (!S_ISREG(info.st_mode) || !std::ifstream(this->FileName, std::ios::binary))
  {
    return vtkErrorCode::CannotOpenFileError;
  }
  return description.ErrorCode ? description.ErrorCode : vtkErrorCode::FileFormatError;
}

//------------------------------------------------------------------------------
int vtkBCCVolumeReader::Fail(
  const std::string& error, vtkInformationVector* outputVector, unsigned long code)
{
  this->SetErrorCode(code);
  vtkErrorMacro("Cannot read '" << (this->FileName ? this->FileName : "") << "': " << error);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (vtkDataObject* output = outInfo->Get(vtkDataObject::DATA_OBJECT()))
  {
    output->Initialize();
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkBCCVolumeReader::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  FileDescription description;
  const std::string error = this->DescribeFile(description);
  if (!error.empty())
  {
    return this->Fail(error, outputVector, this->DescribeErrorCode(description));
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int wholeExtent[6] = { 0, static_cast<int>(description.Shape.Dimensions[0] - 1), 0,
    static_cast<int>(description.Shape.Dimensions[1] - 1), 0,
    static_cast<int>(description.Shape.Dimensions[2] - 1) };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), wholeExtent, 6);
  outInfo->Set(vtkDataObject::SPACING(), description.Spacing, 3);
  outInfo->Set(vtkDataObject::ORIGIN(), description.Origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(
    outInfo, description.ScalarType, static_cast<int>(description.Shape.Components));
  // Pieces read only their extent (and ghost planes) from the file.
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

//------------------------------------------------------------------------------
int vtkBCCVolumeReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The file is described again: it may have changed since RequestInformation.
  this->SetErrorCode(vtkErrorCode::NoError);
  FileDescription description;
  std::string error = this->DescribeFile(description);
  if (!error.empty())
  {
    return this->Fail(error, outputVector, this->DescribeErrorCode(description));
  }
  vtkBCCImageData* output = vtkBCCImageData::GetData(outputVector, 0);
  if (!output)
  {
    vtkErrorMacro("The output is not a vtkBCCImageData.");
    return 0;
  }
  const bcc::io::VolumeShape& shape = description.Shape;
  // The requested extent (a piece with its ghost planes; the whole volume
  // when nothing asks for less), clipped to the file's samples.
  int extent[6] = { 0, static_cast<int>(shape.Dimensions[0] - 1), 0,
    static_cast<int>(shape.Dimensions[1] - 1), 0, static_cast<int>(shape.Dimensions[2] - 1) };
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int requested[6];
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), requested);
    for (int a = 0; a < 3; ++a)
    {
      extent[2 * a] = std::max(extent[2 * a], requested[2 * a]);
      extent[2 * a + 1] = std::min(extent[2 * a + 1], requested[2 * a + 1]);
    }
  }
  output->Initialize();
  if (extent[1] < extent[0] || extent[3] < extent[2] || extent[5] < extent[4])
  {
    // An empty request (a piece beyond the volume's planes): an empty output.
    return 1;
  }
  vtkSmartPointer<vtkDataArray> scalars;
  scalars.TakeReference(vtkDataArray::CreateDataArray(description.ScalarType));
  scalars->SetName(description.ArrayName.c_str());
  scalars->SetNumberOfComponents(static_cast<int>(shape.Components));
  const vtkIdType tuples = static_cast<vtkIdType>(extent[1] - extent[0] + 1) *
    (extent[3] - extent[2] + 1) * (extent[5] - extent[4] + 1);
  if (!bcc::AllocateTuples(this, scalars, tuples))
  {
    return this->Fail("cannot allocate memory for the samples", outputVector, vtkErrorCode::UnknownError);
  }

  this->UpdateProgress(0.0);
  error = this->ReadSamples(description, extent, static_cast<unsigned char*>(scalars->GetVoidPointer(0)));
  if (!error.empty())
  {
    return this->Fail(error, outputVector, vtkErrorCode::PrematureEndOfFileError);
  }
  if (description.SwapBytes)
  {
    bcc::io::SwapBytes(scalars->GetVoidPointer(0),
      static_cast<std::uint64_t>(tuples) * shape.Components,
      static_cast<unsigned>(shape.ElementSize));
  }

  output->Initialize();
  output->SetExtent(extent);
  output->SetSpacing(description.Spacing);
  output->SetOrigin(description.Origin);
  output->GetPointData()->SetScalars(scalars);
  if (!description.CartesianGrid.empty())
  {
    vtkNew<vtkDoubleArray> record;
    record->SetName(vtkBCCImageData::GetCartesianGridArrayName());
    record->SetNumberOfTuples(static_cast<vtkIdType>(description.CartesianGrid.size()));
    std::copy(description.CartesianGrid.begin(), description.CartesianGrid.end(),
      record->GetPointer(0));
    output->GetFieldData()->AddArray(record);
  }
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCVolumeReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "DataSpacing: " << this->DataSpacing[0] << " " << this->DataSpacing[1] << " "
     << this->DataSpacing[2] << "\n";
  os << indent << "DataOrigin: " << this->DataOrigin[0] << " " << this->DataOrigin[1] << " "
     << this->DataOrigin[2] << "\n";
  os << indent << "UseSidecar: " << (this->UseSidecar ? "on" : "off") << "\n";
  os << indent << "ReadOptions: " << (this->ReadOptions ? this->ReadOptions : "(none)") << "\n";
  os << indent << "ScalarArrayName: " << (this->ScalarArrayName ? this->ScalarArrayName : "(none)")
     << "\n";
}
