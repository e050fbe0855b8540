#include "vtkBCCSislReader.h"

#include "vtkErrorCode.h"
#include "vtkObjectFactory.h"

#include "bccImageFileChecks.h"

#include <algorithm>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkBCCSislReader);

//------------------------------------------------------------------------------
vtkBCCSislReader::vtkBCCSislReader()
{
  // sisl's integer site coordinates: (X, Y, Z) = (x, y, z).
  this->DataSpacing[0] = 2.0;
  this->DataSpacing[1] = 2.0;
  this->DataSpacing[2] = 1.0;
}

//------------------------------------------------------------------------------
vtkBCCSislReader::~vtkBCCSislReader() = default;

//------------------------------------------------------------------------------
int vtkBCCSislReader::CanReadFile(const char* fileName)
{
  return fileName && bcc::files::SniffFile(fileName) == bcc::files::FileKind::Sisl ? 1 : 0;
}

//------------------------------------------------------------------------------
const char* vtkBCCSislReader::GetSidecarFormat()
{
  return bcc::sidecar::SislFormat;
}

//------------------------------------------------------------------------------
std::string vtkBCCSislReader::DescribeFile(FileDescription& description)
{
  bcc::sidecar::Sidecar sidecar;
  bool hasSidecar = false;
  std::string sidecarError;
  if (!this->StartDescription(description, sidecar, hasSidecar, sidecarError))
  {
    return sidecarError;
  }
  if (hasSidecar && sidecar.Format != bcc::sidecar::SislFormat)
  {
    description.ErrorCode = vtkErrorCode::FileFormatError;
    return "its sidecar " + bcc::sidecar::PathOf(this->FileName) + " describes a raw file, not a sisl one";
  }
  int dataScalarType = this->DataScalarType;
  std::uint64_t requestedSize = 0;
  if (dataScalarType != INFER_FROM_FILE_SIZE)
  {
    requestedSize = static_cast<std::uint64_t>(
      vtkBCCVolumeReader::GetElementSizeOfScalarType(dataScalarType));
    if (requestedSize == 0)
    {
      std::ostringstream msg;
      msg << "unsupported DataScalarType " << dataScalarType << " ("
          << vtkImageScalarTypeNameMacro(dataScalarType) << ")";
      description.ErrorCode = vtkErrorCode::UserError;
      return msg.str();
    }
  }
  const std::string fileName = this->FileName ? this->FileName : "";
  std::uint64_t fileSize = 0;
  std::string error = bcc::io::GetFileSize(fileName, fileSize);
  unsigned char headerBytes[bcc::io::SislHeaderSize] = {};
  if (error.empty())
  {
    bcc::io::BlockReader file;
    error = file.Open(fileName);
    if (error.empty())
    {
      const std::uint64_t available = std::min<std::uint64_t>(fileSize, sizeof(headerBytes));
      error = file.Read(0, available, headerBytes);
    }
  }
  bcc::io::SislHeader header;
  if (error.empty())
  {
    error = bcc::io::ParseSislHeader(headerBytes, fileSize, header);
  }
  if (error.empty() && hasSidecar)
  {
    // The sidecar's element type must account for the file's payload.
    const std::uint64_t samples =
      header.ArrayDimensions[0] * header.ArrayDimensions[1] * header.ArrayDimensions[2];
    const int sidecarType = vtkBCCVolumeReader::ScalarTypeOfName(sidecar.ScalarType);
    const std::uint64_t described = sidecarType
      ? bcc::io::SislHeaderSize +
        samples * static_cast<std::uint64_t>(vtkBCCVolumeReader::GetElementSizeOfScalarType(sidecarType))
      : fileSize;
    const std::string misfit = this->CheckSidecarFits(sidecar, described, fileSize);
    if (!misfit.empty())
    {
      description.ErrorCode = fileSize < described ||
          (sidecar.FileSize >= 0 && static_cast<std::uint64_t>(sidecar.FileSize) > fileSize)
        ? vtkErrorCode::PrematureEndOfFileError
        : vtkErrorCode::FileFormatError;
      return misfit;
    }
    {
      if (sidecarType)
      {
        dataScalarType = sidecarType;
        requestedSize = static_cast<std::uint64_t>(
          vtkBCCVolumeReader::GetElementSizeOfScalarType(sidecarType));
      }
      for (int a = 0; a < 3; ++a)
      {
        if (sidecar.HasSpacing)
        {
          description.Spacing[a] = sidecar.Spacing[a];
        }
        if (sidecar.HasOrigin)
        {
          description.Origin[a] = sidecar.Origin[a];
        }
      }
      description.ArrayName = sidecar.ArrayName;
    }
  }
  std::uint64_t elementSize = 0;
  if (error.empty())
  {
    error = bcc::io::ResolveSislElementSize(header, fileSize, requestedSize, elementSize);
  }
  if (!error.empty())
  {
    return error;
  }

  int scalarType = dataScalarType;
  if (scalarType == INFER_FROM_FILE_SIZE)
  {
    // sisl records no element type. 4 and 8 bytes per sample are float32 and float64
    // (the types sisl's lattices hold), said in a warning; 1 and 2 bytes could be signed
    // or unsigned, so they need the type given.
    if (elementSize < 4)
    {
      description.ErrorCode = vtkErrorCode::FileFormatError;
      return "the file holds " + std::to_string(elementSize) +
        "-byte samples and no element type: whether they are signed cannot be inferred; give "
        "the type (a sidecar \"scalar_type\", the read option scalar_type, --raw-type, or "
        "vtkBCCSislReader::SetDataScalarType)";
    }
    scalarType = elementSize == 4 ? VTK_FLOAT : VTK_DOUBLE;
    if (this->InferenceWarnedFile != fileName)
    {
      this->InferenceWarnedFile = fileName;
      vtkWarningMacro("'" << fileName << "': the element type " << (elementSize == 4 ? "float32" : "float64")
                          << " was inferred from the payload size (" << elementSize
                          << " bytes per sample); set it with a sidecar \"scalar_type\", the read "
                             "option scalar_type or vtkBCCSislReader::SetDataScalarType.");
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    description.Shape.Dimensions[a] = header.ArrayDimensions[a];
    this->LatticeExtent[a] = header.LatticeExtent[a];
  }
  description.Shape.Components = 1;
  description.Shape.ElementSize = elementSize;
  description.ScalarType = scalarType;
  description.SwapBytes = header.Order != bcc::io::HostByteOrder();
  this->FileScalarType = scalarType;
  this->NumberOfPaddingSamples = static_cast<vtkIdType>(bcc::io::SislPaddingSampleCount(header));
  if (this->NumberOfPaddingSamples > 0 && this->PaddingWarnedFile != fileName)
  {
    this->PaddingWarnedFile = fileName;
    vtkWarningMacro("'" << fileName << "': the sisl extent (" << header.LatticeExtent[0] << ", "
                        << header.LatticeExtent[1]
                        << ") has an even entry, so the last sample of each row of the odd planes "
                           "lies just outside sisl's box and holds sisl's padding value ("
                        << this->NumberOfPaddingSamples << " samples); they are kept as samples.");
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkBCCSislReader::ReadSamples(
  const FileDescription& description, const int extent[6], unsigned char* storage)
{
  const bcc::io::VolumeShape& shape = description.Shape;
  const unsigned elementSize = static_cast<unsigned>(shape.ElementSize);
  // sisl stores x slowest: read one slab of constant ax at a time and
  // scatter the box's part of it into our x-fastest storage.
  const std::uint64_t slabBytes = shape.Dimensions[1] * shape.Dimensions[2] * elementSize;
  std::vector<unsigned char> slab(static_cast<size_t>(slabBytes));
  const std::uint64_t lo[3] = { static_cast<std::uint64_t>(extent[0]),
    static_cast<std::uint64_t>(extent[2]), static_cast<std::uint64_t>(extent[4]) };
  const std::uint64_t hi[3] = { static_cast<std::uint64_t>(extent[1]),
    static_cast<std::uint64_t>(extent[3]), static_cast<std::uint64_t>(extent[5]) };

  bcc::io::BlockReader file;
  std::string error = file.Open(this->FileName);
  for (std::uint64_t ax = lo[0]; ax <= hi[0] && error.empty(); ++ax)
  {
    error = file.Read(bcc::io::SislHeaderSize + ax * slabBytes, slabBytes, slab.data());
    if (error.empty())
    {
      bcc::io::ScatterSislSlabBox(slab.data(), ax, shape.Dimensions, lo, hi, elementSize, storage);
    }
    this->UpdateProgress(static_cast<double>(ax - lo[0] + 1) / static_cast<double>(hi[0] - lo[0] + 1));
  }
  return error;
}

//------------------------------------------------------------------------------
void vtkBCCSislReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DataScalarType: "
     << (this->DataScalarType == INFER_FROM_FILE_SIZE
            ? "infer from file size"
            : vtkImageScalarTypeNameMacro(this->DataScalarType))
     << "\n";
  os << indent << "LatticeExtent: " << this->LatticeExtent[0] << " " << this->LatticeExtent[1]
     << " " << this->LatticeExtent[2] << "\n";
  os << indent << "FileScalarType: " << vtkImageScalarTypeNameMacro(this->FileScalarType) << "\n";
  os << indent << "NumberOfPaddingSamples: " << this->NumberOfPaddingSamples << "\n";
}
