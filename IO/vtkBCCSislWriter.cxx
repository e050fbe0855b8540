#include "vtkBCCSislWriter.h"

#include "vtkBCCImageData.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"

#include <vector>

vtkStandardNewMacro(vtkBCCSislWriter);

//------------------------------------------------------------------------------
vtkBCCSislWriter::vtkBCCSislWriter() = default;

//------------------------------------------------------------------------------
vtkBCCSislWriter::~vtkBCCSislWriter() = default;

//------------------------------------------------------------------------------
void vtkBCCSislWriter::DescribeSidecar(
  vtkBCCImageData* input, vtkDataArray* scalars, bcc::sidecar::Sidecar& sidecar)
{
  sidecar.Format = bcc::sidecar::SislFormat;
  (void)input;
  (void)scalars;
}

//------------------------------------------------------------------------------
double vtkBCCSislWriter::EstimateWorkBytes(vtkBCCImageData* input, vtkDataArray* scalars)
{
  // One slab of constant x, gathered (and swapped) before it is written.
  const int* dims = input->GetDimensions();
  return static_cast<double>(dims[1]) * dims[2] * scalars->GetDataTypeSize();
}

//------------------------------------------------------------------------------
std::string vtkBCCSislWriter::WriteSamples(
  vtkBCCImageData* input, vtkDataArray* scalars, bcc::io::AtomicFileWriter& file)
{
  if (scalars->GetNumberOfComponents() != 1)
  {
    return "sisl lattices hold one value per site, but the active scalars have " +
      std::to_string(scalars->GetNumberOfComponents()) + " components";
  }
  const int* d = input->GetDimensions();
  const std::uint64_t dims[3] = { static_cast<std::uint64_t>(d[0]),
    static_cast<std::uint64_t>(d[1]), static_cast<std::uint64_t>(d[2]) };
  const bcc::io::ByteOrder order = this->DataByteOrder == vtkBCCRawReader::BYTE_ORDER_BIG_ENDIAN
    ? bcc::io::ByteOrder::Big
    : bcc::io::ByteOrder::Little;
  bcc::io::SislHeader header;
  std::string error = bcc::io::MakeSislHeader(dims, order, header);
  if (!error.empty())
  {
    return error;
  }
  unsigned char headerBytes[bcc::io::SislHeaderSize];
  bcc::io::EncodeSislHeader(header, headerBytes);
  error = file.Write(headerBytes, sizeof(headerBytes));

  // sisl stores x slowest: gather one slab of constant ax at a time.
  const unsigned elementSize = static_cast<unsigned>(scalars->GetDataTypeSize());
  const std::uint64_t slabValues = dims[1] * dims[2];
  std::vector<unsigned char> slab(static_cast<size_t>(slabValues * elementSize));
  const bool swap = order != bcc::io::HostByteOrder();
  const auto* samples = static_cast<const unsigned char*>(scalars->GetVoidPointer(0));
  for (std::uint64_t ax = 0; ax < dims[0] && error.empty(); ++ax)
  {
    bcc::io::GatherSislSlab(samples, ax, dims, elementSize, slab.data());
    if (swap)
    {
      bcc::io::SwapBytes(slab.data(), slabValues, elementSize);
    }
    error = file.Write(slab.data(), slab.size());
    this->UpdateProgress(static_cast<double>(ax + 1) / static_cast<double>(dims[0]));
  }
  return error;
}

//------------------------------------------------------------------------------
void vtkBCCSislWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DataByteOrder: "
     << (this->DataByteOrder == vtkBCCRawReader::BYTE_ORDER_BIG_ENDIAN ? "BYTE_ORDER_BIG_ENDIAN"
                                                                       : "BYTE_ORDER_LITTLE_ENDIAN")
     << "\n";
}
