#include "vtkBCCRawWriter.h"

#include "vtkBCCImageData.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"

#include <vector>

vtkStandardNewMacro(vtkBCCRawWriter);

//------------------------------------------------------------------------------
vtkBCCRawWriter::vtkBCCRawWriter() = default;

//------------------------------------------------------------------------------
vtkBCCRawWriter::~vtkBCCRawWriter() = default;

//------------------------------------------------------------------------------
void vtkBCCRawWriter::DescribeSidecar(
  vtkBCCImageData* input, vtkDataArray* scalars, bcc::sidecar::Sidecar& sidecar)
{
  sidecar.Format = bcc::sidecar::RawFormat;
  sidecar.Lattice = "bcc";
  const int* dims = input->GetDimensions();
  for (int a = 0; a < 3; ++a)
  {
    sidecar.Dimensions[a] = dims[a];
  }
  sidecar.Components = scalars->GetNumberOfComponents();
  sidecar.ByteOrder = this->DataByteOrder == vtkBCCRawReader::BYTE_ORDER_BIG_ENDIAN ? "big" : "little";
  sidecar.HeaderSize = 0;
  sidecar.Layout = this->Layout == vtkBCCRawReader::SEPARATE_COSETS ? "cosets" : "interleaved";
}

//------------------------------------------------------------------------------
double vtkBCCRawWriter::EstimateWorkBytes(vtkBCCImageData* input, vtkDataArray* scalars)
{
  // The file-plane table, and one plane to swap bytes in.
  const int* dims = input->GetDimensions();
  const bool swap = (this->DataByteOrder == vtkBCCRawReader::BYTE_ORDER_BIG_ENDIAN
                        ? bcc::io::ByteOrder::Big
                        : bcc::io::ByteOrder::Little) != bcc::io::HostByteOrder();
  const double planeBytes = static_cast<double>(dims[0]) * dims[1] *
    scalars->GetNumberOfComponents() * scalars->GetDataTypeSize();
  return sizeof(std::uint64_t) * static_cast<double>(dims[2]) + (swap ? planeBytes : 0.0);
}

//------------------------------------------------------------------------------
std::string vtkBCCRawWriter::WriteSamples(
  vtkBCCImageData* input, vtkDataArray* scalars, bcc::io::AtomicFileWriter& file)
{
  const int* dims = input->GetDimensions();
  const std::uint64_t elementSize = static_cast<std::uint64_t>(scalars->GetDataTypeSize());
  const std::uint64_t planeValues = static_cast<std::uint64_t>(dims[0]) *
    static_cast<std::uint64_t>(dims[1]) * static_cast<std::uint64_t>(scalars->GetNumberOfComponents());
  const std::uint64_t planeBytes = planeValues * elementSize;
  const std::uint64_t planes = static_cast<std::uint64_t>(dims[2]);
  const bool swap = (this->DataByteOrder == vtkBCCRawReader::BYTE_ORDER_BIG_ENDIAN
                        ? bcc::io::ByteOrder::Big
                        : bcc::io::ByteOrder::Little) != bcc::io::HostByteOrder();
  const auto* samples = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));

  // File plane f holds storage plane k: invert bcc::io::RawFilePlane.
  std::vector<std::uint64_t> storagePlane(static_cast<size_t>(planes));
  const auto layout = static_cast<bcc::io::RawLayout>(this->Layout);
  for (std::uint64_t k = 0; k < planes; ++k)
  {
    storagePlane[static_cast<size_t>(bcc::io::RawFilePlane(k, planes, layout))] = k;
  }
  std::vector<unsigned char> swapped(swap ? static_cast<size_t>(planeBytes) : 0);
  for (std::uint64_t f = 0; f < planes; ++f)
  {
    const unsigned char* plane = samples + storagePlane[static_cast<size_t>(f)] * planeBytes;
    if (swap)
    {
      std::copy(plane, plane + planeBytes, swapped.begin());
      bcc::io::SwapBytes(swapped.data(), planeValues, static_cast<unsigned>(elementSize));
      plane = swapped.data();
    }
    const std::string error = file.Write(plane, planeBytes);
    if (!error.empty())
    {
      return error;
    }
    this->UpdateProgress(static_cast<double>(f + 1) / static_cast<double>(planes));
  }
  return std::string();
}

//------------------------------------------------------------------------------
void vtkBCCRawWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Layout: "
     << (this->Layout == vtkBCCRawReader::SEPARATE_COSETS ? "SEPARATE_COSETS"
                                                          : "INTERLEAVED_PLANES")
     << "\n";
  os << indent << "DataByteOrder: "
     << (this->DataByteOrder == vtkBCCRawReader::BYTE_ORDER_BIG_ENDIAN ? "BYTE_ORDER_BIG_ENDIAN"
                                                                       : "BYTE_ORDER_LITTLE_ENDIAN")
     << "\n";
}
