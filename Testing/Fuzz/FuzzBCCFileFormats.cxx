// libFuzzer harness for the BCC file formats: the VTK-free parsing core
// (IO/Formats: bccRawFormat.h, bccSislFormat.h) on the raw bytes, then the full VTK readers on the same
// bytes written to a temporary file, and the VTK-free pre-checks of NRRD,
// MetaImage and VTI files (bccImageFileChecks.h) with the checked reader
// (vtkBCCImageFileReader) on it. Any crash, sanitizer report, hang, or
// reader that reports success with an inconsistent output is a finding.
#include "bccFileAccess.h"
#include "bccImageFiles.h"
#include "bccRawFormat.h"
#include "bccSislFormat.h"

#include "vtkBCCImageData.h"
#include "vtkBCCImageFileReader.h"
#include "vtkBCCRawReader.h"
#include "vtkBCCSislReader.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
void Require(bool condition)
{
  if (!condition)
  {
    std::abort();
  }
}

std::uint32_t Word(const std::uint8_t* data, std::size_t size, std::size_t at)
{
  std::uint32_t w = 0;
  for (std::size_t b = 0; b < 4 && at + b < size; ++b)
  {
    w |= std::uint32_t(data[at + b]) << (8 * b);
  }
  return w;
}

// The sisl core: parse, size, scatter/gather round trip of the payload.
void FuzzSislCore(const std::uint8_t* data, std::size_t size)
{
  bcc::io::SislHeader header;
  if (!bcc::io::ParseSislHeader(data, size, header).empty())
  {
    return;
  }
  std::uint64_t elementSize = 0;
  if (!bcc::io::ResolveSislElementSize(header, size, 0, elementSize).empty())
  {
    return;
  }
  const std::uint64_t dims[3] = { header.ArrayDimensions[0], header.ArrayDimensions[1],
    header.ArrayDimensions[2] };
  const std::uint64_t count = dims[0] * dims[1] * dims[2];
  Require(bcc::io::SislHeaderSize + count * elementSize == size);
  Require(bcc::io::SislPaddingSampleCount(header) <= count);
  const unsigned es = static_cast<unsigned>(elementSize);
  const std::uint64_t slabBytes = dims[1] * dims[2] * es;
  std::vector<unsigned char> storage(static_cast<std::size_t>(count * es));
  for (std::uint64_t ax = 0; ax < dims[0]; ++ax)
  {
    bcc::io::ScatterSislSlab(data + bcc::io::SislHeaderSize + ax * slabBytes, ax, dims, es,
      storage.data());
  }
  std::vector<unsigned char> slab(static_cast<std::size_t>(slabBytes));
  for (std::uint64_t ax = 0; ax < dims[0]; ++ax)
  {
    bcc::io::GatherSislSlab(storage.data(), ax, dims, es, slab.data());
    Require(std::equal(slab.begin(), slab.end(), data + bcc::io::SislHeaderSize + ax * slabBytes));
  }
  // The header we would write for these dimensions parses back identically
  // (whenever the dimensions are representable).
  bcc::io::SislHeader rewritten;
  if (bcc::io::MakeSislHeader(dims, header.Order, rewritten).empty())
  {
    unsigned char bytes[bcc::io::SislHeaderSize];
    bcc::io::EncodeSislHeader(rewritten, bytes);
    bcc::io::SislHeader parsed;
    Require(bcc::io::ParseSislHeader(bytes, sizeof(bytes), parsed).empty());
    for (int a = 0; a < 3; ++a)
    {
      Require(parsed.ArrayDimensions[a] == dims[a]);
    }
  }
}

// The raw core: arbitrary 32-bit dimensions, components, element size and
// header size taken from the input; sizes must never overflow silently.
void FuzzRawCore(const std::uint8_t* data, std::size_t size)
{
  bcc::io::VolumeShape shape;
  for (int a = 0; a < 3; ++a)
  {
    shape.Dimensions[a] = Word(data, size, 4 * a);
  }
  shape.Components = Word(data, size, 12) & 0xff;
  shape.ElementSize = Word(data, size, 16) & 0xf;
  const std::uint64_t headerSize = Word(data, size, 20);
  std::uint64_t samples = 0, bytes = 0;
  if (!bcc::io::ComputeVolumeSizes(shape, samples, bytes).empty())
  {
    return;
  }
  // Independent check of the product in 128-bit arithmetic.
  const unsigned __int128 exact = static_cast<unsigned __int128>(shape.Dimensions[0]) *
    shape.Dimensions[1] * shape.Dimensions[2] * shape.Components * shape.ElementSize;
  Require(exact == bytes);
  Require(samples == shape.Dimensions[0] * shape.Dimensions[1] * shape.Dimensions[2]);
  const bool sizeOk = bcc::io::CheckFileSize(size, headerSize, bytes).empty();
  Require(sizeOk == (static_cast<unsigned __int128>(headerSize) + bytes == size));
  // The cosets permutation maps the planes onto 0..n2-1 bijectively.
  const std::uint64_t n2 = std::min<std::uint64_t>(shape.Dimensions[2], 4096);
  std::vector<bool> seen(static_cast<std::size_t>(n2), false);
  for (std::uint64_t k = 0; k < n2; ++k)
  {
    const std::uint64_t f = bcc::io::RawFilePlane(k, n2, bcc::io::RawLayout::SeparateCosets);
    Require(f < n2 && !seen[static_cast<std::size_t>(f)]);
    seen[static_cast<std::size_t>(f)] = true;
  }
}

void CheckOutput(vtkBCCImageData* output, bool ok, std::size_t payloadBytes)
{
  if (!ok)
  {
    Require(output->GetNumberOfPoints() == 0);
    return;
  }
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  Require(scalars != nullptr);
  Require(scalars->GetNumberOfTuples() == output->GetNumberOfPoints());
  Require(static_cast<std::size_t>(scalars->GetDataSize() * scalars->GetDataTypeSize()) ==
    payloadBytes);
}

// The VTK readers on the same bytes, through a temporary file.
void FuzzReaders(const std::uint8_t* data, std::size_t size)
{
  static const std::string path = "/tmp/bcc-fuzz-" + std::to_string(::getpid()) + ".bin";
  {
    bcc::io::AtomicFileWriter file;
    if (!file.Open(path).empty() || !file.Write(data, size).empty() || !file.Commit().empty())
    {
      return;
    }
  }
  {
    vtkNew<vtkBCCSislReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    auto* output = vtkBCCImageData::SafeDownCast(reader->GetOutputDataObject(0));
    Require(output != nullptr);
    CheckOutput(output, output->GetNumberOfPoints() > 0, size - bcc::io::SislHeaderSize);
  }
  if (size >= 4)
  {
    // Small dimensions from the first bytes (so that some inputs match),
    // the rest of the file as samples after a header of data[3] % 8 bytes.
    vtkNew<vtkBCCRawReader> reader;
    reader->SetFileName(path.c_str());
    reader->SetDataDimensions(1 + data[0] % 8, 1 + data[1] % 8, 1 + data[2] % 8);
    reader->SetDataScalarType(data[3] & 0x10 ? VTK_SHORT : VTK_UNSIGNED_CHAR);
    reader->SetLayout(data[3] & 0x20 ? vtkBCCRawReader::SEPARATE_COSETS
                                     : vtkBCCRawReader::INTERLEAVED_PLANES);
    reader->SetDataByteOrder(data[3] & 0x40 ? vtkBCCRawReader::BYTE_ORDER_BIG_ENDIAN
                                            : vtkBCCRawReader::BYTE_ORDER_LITTLE_ENDIAN);
    reader->SetHeaderSize(data[3] % 8);
    reader->Update();
    auto* output = vtkBCCImageData::SafeDownCast(reader->GetOutputDataObject(0));
    Require(output != nullptr);
    const bool ok = output->GetNumberOfPoints() > 0;
    CheckOutput(output, ok, ok ? size - data[3] % 8 : 0);
  }
  // The pre-checks of every format on the file: an accepted header declares a
  // sane volume; then the checked reader reads it or refuses it cleanly.
  for (const auto kind :
    { bcc::files::FileKind::Nrrd, bcc::files::FileKind::MetaImage, bcc::files::FileKind::VTI })
  {
    bcc::files::ImageFileDescription d;
    const bcc::files::CheckResult r = bcc::files::CheckImageFile(path, kind, d);
    Require(r.Ok() == r.Reason.empty());
    if (r.Ok())
    {
      for (int a = 0; a < 3; ++a)
      {
        Require(d.Dimensions[a] >= 1 && std::isfinite(d.Spacing[a]) && d.Spacing[a] > 0.0 &&
          std::isfinite(d.Origin[a]));
      }
      Require(d.Components >= 1 && d.Components <= bcc::files::MaxComponents);
    }
  }
  {
    vtkNew<vtkBCCImageFileReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    auto* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
    Require(output != nullptr);
    if (output->GetNumberOfPoints() > 0)
    {
      vtkDataArray* scalars = output->GetPointData()->GetScalars();
      Require(reader->GetErrorCode() == 0 && scalars != nullptr &&
        scalars->GetNumberOfTuples() == output->GetNumberOfPoints());
    }
    else
    {
      Require(reader->GetErrorCode() != 0);
    }
  }
}
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static const bool quiet = []() {
    vtkObject::GlobalWarningDisplayOff();
    return true;
  }();
  (void)quiet;
  FuzzSislCore(data, size);
  FuzzRawCore(data, size);
  FuzzReaders(data, size);
  return 0;
}
