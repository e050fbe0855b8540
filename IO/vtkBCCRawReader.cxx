#include "vtkBCCRawReader.h"

#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkObjectFactory.h"

#include <sstream>

vtkStandardNewMacro(vtkBCCRawReader);

//------------------------------------------------------------------------------
vtkBCCRawReader::vtkBCCRawReader() = default;

//------------------------------------------------------------------------------
vtkBCCRawReader::~vtkBCCRawReader() = default;

//------------------------------------------------------------------------------
int vtkBCCRawReader::CanReadFile(const char* fileName)
{
  // A headerless file: it is ours when its sidecar says so.
  return fileName && bcc::sidecar::FormatOf(fileName) == bcc::sidecar::RawFormat ? 1 : 0;
}

//------------------------------------------------------------------------------
const char* vtkBCCRawReader::GetSidecarFormat()
{
  return bcc::sidecar::RawFormat;
}

//------------------------------------------------------------------------------
std::string vtkBCCRawReader::DescribeFile(FileDescription& description)
{
  bcc::sidecar::Sidecar sidecar;
  bool hasSidecar = false;
  std::string error;
  if (!this->StartDescription(description, sidecar, hasSidecar, error))
  {
    return error;
  }
  int dims[3] = { this->DataDimensions[0], this->DataDimensions[1], this->DataDimensions[2] };
  int scalarType = this->DataScalarType;
  int components = this->NumberOfScalarComponents;
  int byteOrder = this->DataByteOrder;
  std::uint64_t headerSize = static_cast<std::uint64_t>(this->HeaderSize);
  int layout = this->Layout;
  if (hasSidecar)
  {
    const std::string path = bcc::sidecar::PathOf(this->FileName);
    if (sidecar.Format != bcc::sidecar::RawFormat)
    {
      description.ErrorCode = vtkErrorCode::FileFormatError;
      return "its sidecar " + path + " describes a sisl file, not a raw one";
    }
    if (sidecar.Lattice != "bcc")
    {
      description.ErrorCode = vtkErrorCode::FileFormatError;
      return "its sidecar " + path +
        " describes a Cartesian raw file (vtkBCCRawReader reads BCC ones; vtkbcc.io.read reads both)";
    }
    const int type = vtkBCCVolumeReader::ScalarTypeOfName(sidecar.ScalarType);
    long double described = static_cast<long double>(sidecar.HeaderSize) +
      static_cast<long double>(vtkBCCVolumeReader::GetElementSizeOfScalarType(type)) *
        sidecar.Components * sidecar.Dimensions[0] * sidecar.Dimensions[1] * sidecar.Dimensions[2];
    // A sidecar that disagrees with its file is an error.
    std::uint64_t fileSize = 0;
    if (bcc::io::GetFileSize(this->FileName, fileSize).empty())
    {
      const std::string misfit = this->CheckSidecarFits(sidecar,
        described > 1.8e19L ? ~std::uint64_t(0) : static_cast<std::uint64_t>(described), fileSize);
      if (!misfit.empty())
      {
        // A file shorter than its sidecar says is a premature end.
        description.ErrorCode = static_cast<long double>(fileSize) < described ||
            (sidecar.FileSize >= 0 && static_cast<std::uint64_t>(sidecar.FileSize) > fileSize)
          ? vtkErrorCode::PrematureEndOfFileError
          : vtkErrorCode::FileFormatError;
        return misfit;
      }
    }
    {
      for (int a = 0; a < 3; ++a)
      {
        dims[a] = sidecar.Dimensions[a];
        description.Spacing[a] = sidecar.Spacing[a];
        description.Origin[a] = sidecar.Origin[a];
      }
      scalarType = type;
      components = sidecar.Components;
      byteOrder = sidecar.ByteOrder == "big" ? BYTE_ORDER_BIG_ENDIAN : BYTE_ORDER_LITTLE_ENDIAN;
      headerSize = static_cast<std::uint64_t>(sidecar.HeaderSize);
      layout = sidecar.Layout == "cosets" ? SEPARATE_COSETS : INTERLEAVED_PLANES;
      description.ArrayName = sidecar.ArrayName;
    }
  }
  description.HeaderSize = headerSize;
  description.Layout = layout;
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a)
  {
    if (dims[a] <= 0)
    {
      std::ostringstream msg;
      msg << "DataDimensions must be positive, but dimension " << axes[a] << " is " << dims[a];
      description.ErrorCode = vtkErrorCode::UserError;
      return msg.str();
    }
    description.Shape.Dimensions[a] = static_cast<std::uint64_t>(dims[a]);
  }
  const int elementSize = vtkBCCVolumeReader::GetElementSizeOfScalarType(scalarType);
  if (elementSize == 0)
  {
    std::ostringstream msg;
    msg << "unsupported DataScalarType " << scalarType << " ("
        << vtkImageScalarTypeNameMacro(scalarType) << ")";
    description.ErrorCode = vtkErrorCode::UserError;
    return msg.str();
  }
  if (components <= 0)
  {
    std::ostringstream msg;
    msg << "NumberOfScalarComponents must be positive, not " << components;
    description.ErrorCode = vtkErrorCode::UserError;
    return msg.str();
  }
  description.Shape.Components = static_cast<std::uint64_t>(components);
  description.Shape.ElementSize = static_cast<std::uint64_t>(elementSize);
  description.ScalarType = scalarType;
  const bcc::io::ByteOrder order =
    byteOrder == BYTE_ORDER_BIG_ENDIAN ? bcc::io::ByteOrder::Big : bcc::io::ByteOrder::Little;
  description.SwapBytes = order != bcc::io::HostByteOrder();

  std::uint64_t samples, payload, fileSize;
  error = bcc::io::ComputeVolumeSizes(description.Shape, samples, payload);
  if (error.empty())
  {
    error = bcc::io::GetFileSize(this->FileName ? this->FileName : "", fileSize);
  }
  if (error.empty())
  {
    error = bcc::io::CheckFileSize(fileSize, headerSize, payload);
    if (!error.empty() && fileSize < headerSize + payload)
    {
      description.ErrorCode = vtkErrorCode::PrematureEndOfFileError;
    }
  }
  return error;
}

//------------------------------------------------------------------------------
std::string vtkBCCRawReader::ReadSamples(
  const FileDescription& description, const int extent[6], unsigned char* storage)
{
  const bcc::io::VolumeShape& shape = description.Shape;
  const std::uint64_t sampleBytes = shape.Components * shape.ElementSize;
  const std::uint64_t rowBytes = shape.Dimensions[0] * sampleBytes;
  const std::uint64_t planeBytes = shape.Dimensions[1] * rowBytes;
  const std::uint64_t planes = shape.Dimensions[2];
  const auto layout = static_cast<bcc::io::RawLayout>(description.Layout);
  // The box's rows: one block per plane when the box spans whole planes.
  const std::uint64_t i0 = static_cast<std::uint64_t>(extent[0]);
  const std::uint64_t j0 = static_cast<std::uint64_t>(extent[2]);
  const std::uint64_t boxRowBytes =
    static_cast<std::uint64_t>(extent[1] - extent[0] + 1) * sampleBytes;
  const std::uint64_t boxRows = static_cast<std::uint64_t>(extent[3] - extent[2] + 1);
  const bool wholePlanes = boxRowBytes == rowBytes && boxRows == shape.Dimensions[1];
  const std::uint64_t header = description.HeaderSize;

  bcc::io::BlockReader file;
  std::string error = file.Open(this->FileName);
  for (int k = extent[4]; k <= extent[5] && error.empty(); ++k)
  {
    const std::uint64_t plane =
      header + bcc::io::RawFilePlane(static_cast<std::uint64_t>(k), planes, layout) * planeBytes;
    if (wholePlanes)
    {
      error = file.Read(plane, planeBytes, storage);
      storage += planeBytes;
    }
    for (std::uint64_t row = 0; row < boxRows && error.empty() && !wholePlanes; ++row)
    {
      error = file.Read(plane + (j0 + row) * rowBytes + i0 * sampleBytes, boxRowBytes, storage);
      storage += boxRowBytes;
    }
    this->UpdateProgress(
      static_cast<double>(k - extent[4] + 1) / static_cast<double>(extent[5] - extent[4] + 1));
  }
  return error;
}

//------------------------------------------------------------------------------
void vtkBCCRawReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DataDimensions: " << this->DataDimensions[0] << " " << this->DataDimensions[1]
     << " " << this->DataDimensions[2] << "\n";
  os << indent << "DataScalarType: " << vtkImageScalarTypeNameMacro(this->DataScalarType) << "\n";
  os << indent << "NumberOfScalarComponents: " << this->NumberOfScalarComponents << "\n";
  os << indent << "DataByteOrder: "
     << (this->DataByteOrder == BYTE_ORDER_BIG_ENDIAN ? "BYTE_ORDER_BIG_ENDIAN" : "BYTE_ORDER_LITTLE_ENDIAN") << "\n";
  os << indent << "HeaderSize: " << this->HeaderSize << "\n";
  os << indent << "Layout: "
     << (this->Layout == SEPARATE_COSETS ? "SEPARATE_COSETS" : "INTERLEAVED_PLANES") << "\n";
}
