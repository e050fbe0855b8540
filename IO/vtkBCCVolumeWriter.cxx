#include "vtkBCCVolumeWriter.h"

#include "vtkAlgorithm.h"
#include "vtkBCCAllocation.h"
#include "vtkBCCImageData.h"
#include "vtkBCCVolumeReader.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <cstdio>

//------------------------------------------------------------------------------
vtkBCCVolumeWriter::vtkBCCVolumeWriter() = default;

//------------------------------------------------------------------------------
vtkBCCVolumeWriter::~vtkBCCVolumeWriter()
{
  this->SetFileName(nullptr);
}

//------------------------------------------------------------------------------
int vtkBCCVolumeWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

//------------------------------------------------------------------------------
void vtkBCCVolumeWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  const std::string fileName = this->FileName ? this->FileName : "";
  if (fileName.empty())
  {
    vtkErrorMacro("No FileName was set.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  vtkDataObject* input = this->GetInput();
  vtkSmartPointer<vtkBCCImageData> view = vtkBCCImageData::GetBCCView(input);
  if (!view)
  {
    vtkErrorMacro("Cannot write '" << fileName << "': the input ("
                                   << (input ? input->GetClassName() : "none")
                                   << ") is not a BCC volume (a vtkBCCImageData or a vtkImageData "
                                      "carrying the '"
                                   << vtkBCCImageData::GetLatticeArrayName()
                                   << "' description). Resample Cartesian data with "
                                      "vtkBCCResampleFromCartesian first.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return;
  }
  vtkDataArray* scalars = view->GetPointData()->GetScalars();
  if (!scalars || scalars->GetNumberOfTuples() != view->GetNumberOfPoints() ||
    view->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("Cannot write '" << fileName
                                   << "': the input has no active point scalars (or no samples).");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return;
  }
  if (vtkBCCVolumeReader::GetElementSizeOfScalarType(scalars->GetDataType()) == 0)
  {
    vtkErrorMacro("Cannot write '" << fileName << "': unsupported scalar type "
                                   << scalars->GetDataTypeAsString() << ".");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return;
  }
  const int* extent = view->GetExtent();
  if (extent[4] % 2 != 0)
  {
    vtkErrorMacro("Cannot write '" << fileName << "': the input's extent starts at the odd plane k = "
                                   << extent[4]
                                   << ", but the file's first plane is a primary (even) plane. "
                                      "Extract an extent that starts at an even k.");
    this->SetErrorCode(vtkErrorCode::FileFormatError);
    return;
  }

  // Up front, before any file exists: the subclass's buffers and the
  // array-of-structs copy of scalars in another layout.
  const bool standard = scalars->HasStandardMemoryLayout();
  const double samples = static_cast<double>(view->GetNumberOfPoints());
  const double payload = samples * scalars->GetNumberOfComponents() * scalars->GetDataTypeSize();
  if (!bcc::CheckMemoryBudget(this,
        this->EstimateWorkBytes(view, scalars) + (standard ? 0.0 : payload),
        "Writing '" + fileName + "' (" + this->GetClassName() + " buffers" +
          (standard ? "" : " and the copy of the scalars in the standard layout") + ")",
        "write a smaller volume (vtkBCCExtractVOI) or free memory", samples))
  {
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return;
  }
  vtkSmartPointer<vtkDataArray> copy;
  if (!standard)
  {
    copy = vtkSmartPointer<vtkDataArray>::Take(
      vtkDataArray::CreateDataArray(scalars->GetDataType()));
    copy->DeepCopy(scalars);
    copy->SetName(scalars->GetName());
    scalars = copy;
  }

  bcc::io::AtomicFileWriter file;
  std::string error = file.Open(fileName);
  if (!error.empty())
  {
    vtkErrorMacro("Cannot write '" << fileName << "': " << error);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
    return;
  }
  this->UpdateProgress(0.0);
  error = this->WriteSamples(view, scalars, file);
  if (error.empty())
  {
    // Every byte on disk before the sidecar replaces the old one.
    error = file.Close();
  }
  const std::string sidecarPath = bcc::sidecar::PathOf(fileName);
  if (error.empty() && this->WriteSidecar)
  {
    // The sidecar first: a reader never sees the new file beside an old sidecar.
    bcc::sidecar::Sidecar sidecar;
    const int type = scalars->GetDataType();
    sidecar.ScalarType = type == VTK_SIGNED_CHAR || type == VTK_CHAR ? "int8"
      : type == VTK_UNSIGNED_CHAR                                    ? "uint8"
      : type == VTK_SHORT                                            ? "int16"
      : type == VTK_UNSIGNED_SHORT                                   ? "uint16"
      : type == VTK_INT                                              ? "int32"
      : type == VTK_UNSIGNED_INT                                     ? "uint32"
      : type == VTK_LONG_LONG                                        ? "int64"
      : type == VTK_UNSIGNED_LONG_LONG                               ? "uint64"
      : type == VTK_FLOAT                                            ? "float32"
                                                                     : "float64";
    const double* spacing = view->GetSpacing();
    const double* origin = view->GetOrigin();
    for (int a = 0; a < 3; ++a)
    {
      sidecar.Spacing[a] = spacing[a];
      sidecar.Origin[a] = origin[a] + extent[2 * a] * spacing[a]; // the first sample's place
    }
    sidecar.HasSpacing = sidecar.HasOrigin = true;
    sidecar.ArrayName = scalars->GetName() ? scalars->GetName() : "Scalars";
    sidecar.FileSize = static_cast<std::int64_t>(file.BytesWritten());
    if (vtkDataArray* grid =
          input->GetFieldData()->GetArray(vtkBCCImageData::GetCartesianGridArrayName()))
    {
      // The record of the Cartesian grid the volume was resampled from.
      if (grid->GetNumberOfComponents() == 1 &&
        grid->GetNumberOfTuples() == static_cast<vtkIdType>(bcc::sidecar::CartesianGridValues))
      {
        for (vtkIdType i = 0; i < grid->GetNumberOfTuples(); ++i)
        {
          sidecar.CartesianGrid.push_back(grid->GetComponent(i, 0));
        }
      }
      else
      {
        vtkWarningMacro("'" << fileName << "': the input's "
                            << vtkBCCImageData::GetCartesianGridArrayName()
                            << " record is malformed; it is not written.");
      }
    }
    this->DescribeSidecar(view, scalars, sidecar);
    bcc::io::AtomicFileWriter sidecarFile;
    const std::string text = bcc::sidecar::Format(sidecar);
    error = sidecarFile.Open(sidecarPath);
    if (error.empty())
    {
      error = sidecarFile.Write(text.data(), text.size());
    }
    if (error.empty())
    {
      error = sidecarFile.Commit();
    }
  }
  if (error.empty())
  {
    error = file.Commit();
  }
  if (error.empty() && !this->WriteSidecar)
  {
    // An old sidecar of the suite would describe the previous file: remove it.
    const std::string format = bcc::sidecar::FormatOf(fileName);
    if (format == bcc::sidecar::RawFormat || format == bcc::sidecar::SislFormat)
    {
      std::remove(sidecarPath.c_str());
    }
  }
  if (!error.empty())
  {
    file.Discard();
    vtkErrorMacro("Cannot write '" << fileName << "': " << error);
    this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
    return;
  }
  this->UpdateProgress(1.0);
}

//------------------------------------------------------------------------------
std::string vtkBCCVolumeWriter::GetMemoryBudgetRefusal(
  double bytes, const char* what, const char* instead, double samples)
{
  return bcc::MemoryBudgetRefusal(bytes, what ? what : "Writing",
    instead ? instead : "write a smaller volume or free memory", samples);
}

//------------------------------------------------------------------------------
void vtkBCCVolumeWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "WriteSidecar: " << (this->WriteSidecar ? "on" : "off") << "\n";
}

//------------------------------------------------------------------------------
vtkTypeBool vtkBCCVolumeWriter::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  return bcc::ReportingOutOfMemory(
    this, outInfo, [&] { return this->Superclass::ProcessRequest(request, inInfo, outInfo); });
}
