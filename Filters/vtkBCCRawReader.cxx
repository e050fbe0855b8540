#include "vtkBCCRawReader.h"

#include "vtkDataArray.h"
#include "vtkObjectFactory.h"

#include <sstream>

vtkStandardNewMacro(vtkBCCRawReader);

//------------------------------------------------------------------------------
vtkBCCRawReader::vtkBCCRawReader() = default;

//------------------------------------------------------------------------------
vtkBCCRawReader::~vtkBCCRawReader() = default;

//------------------------------------------------------------------------------
std::string vtkBCCRawReader::DescribeFile(FileDescription& description)
{
  const char* axes = "xyz";
  for (int a = 0; a < 3; ++a)
  {
    if (this->DataDimensions[a] <= 0)
    {
      std::ostringstream msg;
      msg << "DataDimensions must be positive, but dimension " << axes[a] << " is "
          << this->DataDimensions[a];
      return msg.str();
    }
    description.Shape.Dimensions[a] = static_cast<std::uint64_t>(this->DataDimensions[a]);
  }
  const int elementSize = vtkBCCVolumeReader::GetElementSizeOfScalarType(this->DataScalarType);
  if (elementSize == 0)
  {
    std::ostringstream msg;
    msg << "unsupported DataScalarType " << this->DataScalarType << " ("
        << vtkImageScalarTypeNameMacro(this->DataScalarType) << ")";
    return msg.str();
  }
  if (this->NumberOfScalarComponents <= 0)
  {
    std::ostringstream msg;
    msg << "NumberOfScalarComponents must be positive, not " << this->NumberOfScalarComponents;
    return msg.str();
  }
  description.Shape.Components = static_cast<std::uint64_t>(this->NumberOfScalarComponents);
  description.Shape.ElementSize = static_cast<std::uint64_t>(elementSize);
  description.ScalarType = this->DataScalarType;
  const bcc::io::ByteOrder order =
    this->DataByteOrder == BYTE_ORDER_BIG_ENDIAN ? bcc::io::ByteOrder::Big : bcc::io::ByteOrder::Little;
  description.SwapBytes = order != bcc::io::HostByteOrder();

  std::uint64_t samples, payload, fileSize;
  std::string error = bcc::io::ComputeVolumeSizes(description.Shape, samples, payload);
  if (error.empty())
  {
    error = bcc::io::GetFileSize(this->FileName ? this->FileName : "", fileSize);
  }
  if (error.empty())
  {
    error = bcc::io::CheckFileSize(fileSize, static_cast<std::uint64_t>(this->HeaderSize), payload);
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
  const auto layout = static_cast<bcc::io::RawLayout>(this->Layout);
  // The box's rows: one block per plane when the box spans whole planes.
  const std::uint64_t i0 = static_cast<std::uint64_t>(extent[0]);
  const std::uint64_t j0 = static_cast<std::uint64_t>(extent[2]);
  const std::uint64_t boxRowBytes = static_cast<std::uint64_t>(extent[1] - extent[0] + 1) * sampleBytes;
  const std::uint64_t boxRows = static_cast<std::uint64_t>(extent[3] - extent[2] + 1);
  const bool wholePlanes = boxRowBytes == rowBytes && boxRows == shape.Dimensions[1];
  const std::uint64_t header = static_cast<std::uint64_t>(this->HeaderSize);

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
