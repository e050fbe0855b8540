// Tests of the BCC file readers and writers (vtkBCCRawReader/Writer,
// vtkBCCSislReader/Writer): lossless round trips, files written by hand
// byte by byte with known values at known sites (so that layout mistakes
// are caught, not only symmetric ones), every bad-input case (an error and
// an empty output) and writers that never leave a half-written file.
#include "BCCTestUtilities.h"

#include "vtkBCCImageData.h"
#include "vtkBCCRawReader.h"
#include "vtkBCCRawWriter.h"
#include "vtkBCCSislReader.h"
#include "vtkBCCSislWriter.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace
{
std::string TempDir;

std::string TempPath(const std::string& name)
{
  return TempDir + "/TestBCCReaders_" + name;
}

bool FileExists(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0;
}

std::vector<unsigned char> ReadFileBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<unsigned char>(
    (std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void WriteFileBytes(const std::string& path, const std::vector<unsigned char>& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

/** Counts the errors and warnings of the objects it observes (and keeps them quiet). */
class MessageCounter : public vtkCommand
{
public:
  static MessageCounter* New() { return new MessageCounter; }
  void Execute(vtkObject*, unsigned long event, void* message) override
  {
    if (event == vtkCommand::ErrorEvent)
    {
      ++this->Errors;
      this->LastError = message ? static_cast<const char*>(message) : "";
    }
    else if (event == vtkCommand::WarningEvent)
    {
      ++this->Warnings;
    }
  }
  void Watch(vtkAlgorithm* algorithm)
  {
    for (vtkObject* object : { static_cast<vtkObject*>(algorithm),
           static_cast<vtkObject*>(algorithm->GetExecutive()) })
    {
      object->AddObserver(vtkCommand::ErrorEvent, this);
      object->AddObserver(vtkCommand::WarningEvent, this);
    }
  }
  int Errors = 0;
  int Warnings = 0;
  std::string LastError;
};

/** Deterministic sample values that fit every tested type. */
double SampleValue(vtkIdType id, int component, int type)
{
  const double base = static_cast<double>((id * 131 + component * 17) % 251);
  switch (type)
  {
    case VTK_SIGNED_CHAR:
      return base - 125;
    case VTK_UNSIGNED_CHAR:
      return base;
    case VTK_SHORT:
      return base * 100 - 12000;
    case VTK_UNSIGNED_SHORT:
      return base * 250 + 3;
    case VTK_INT:
      return base * 100003 - 12000000;
    case VTK_FLOAT:
      return static_cast<float>(base * 0.37 - 5);
    default:
      return base * 0.37 - 5 + 1e-9 * static_cast<double>(id);
  }
}

vtkSmartPointer<vtkBCCImageData> MakeVolume(const int dims[3], int type, int components)
{
  auto volume = vtkSmartPointer<vtkBCCImageData>::New();
  volume->SetDimensions(dims[0], dims[1], dims[2]);
  volume->SetSpacing(0.8, 0.8, 0.4);
  volume->SetOrigin(1.0, -2.0, 3.5);
  volume->AllocateScalars(type, components);
  vtkDataArray* scalars = volume->GetPointData()->GetScalars();
  scalars->SetName("Scalars");
  for (vtkIdType id = 0; id < scalars->GetNumberOfTuples(); ++id)
  {
    for (int c = 0; c < components; ++c)
    {
      scalars->SetComponent(id, c, SampleValue(id, c, type));
    }
  }
  return volume;
}

/** Same extent, same scalar type and components, bit-identical samples. */
bool SameSamples(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* sa = a->GetPointData()->GetScalars();
  vtkDataArray* sb = b->GetPointData()->GetScalars();
  if (!sa || !sb || sa->GetDataType() != sb->GetDataType() ||
    sa->GetNumberOfComponents() != sb->GetNumberOfComponents() ||
    sa->GetNumberOfTuples() != sb->GetNumberOfTuples())
  {
    return false;
  }
  const int* ea = a->GetExtent();
  const int* eb = b->GetExtent();
  for (int i = 0; i < 6; ++i)
  {
    if (ea[i] != eb[i])
    {
      return false;
    }
  }
  return std::memcmp(sa->GetVoidPointer(0), sb->GetVoidPointer(0),
           static_cast<size_t>(sa->GetDataSize() * sa->GetDataTypeSize())) == 0;
}

bool SameGeometry(vtkImageData* image, const double spacing[3], const double origin[3])
{
  for (int a = 0; a < 3; ++a)
  {
    if (image->GetSpacing()[a] != spacing[a] || image->GetOrigin()[a] != origin[a])
    {
      return false;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void TestRawRoundTrips()
{
  const int shapes[][3] = { { 5, 4, 7 }, { 3, 3, 2 }, { 4, 3, 1 }, { 1, 1, 1 } };
  const int types[] = { VTK_UNSIGNED_CHAR, VTK_SIGNED_CHAR, VTK_SHORT, VTK_UNSIGNED_SHORT, VTK_INT,
    VTK_FLOAT, VTK_DOUBLE };
  int run = 0;
  for (const auto& dims : shapes)
  {
    for (int type : types)
    {
      for (int layout : { vtkBCCRawReader::INTERLEAVED_PLANES, vtkBCCRawReader::SEPARATE_COSETS })
      {
        for (int order :
          { vtkBCCRawReader::BYTE_ORDER_LITTLE_ENDIAN, vtkBCCRawReader::BYTE_ORDER_BIG_ENDIAN })
        {
          const int components = (run++ % 3 == 0) ? 2 : 1;
          auto volume = MakeVolume(dims, type, components);
          const std::string path = TempPath("roundtrip.raw");
          vtkNew<vtkBCCRawWriter> writer;
          writer->SetInputData(volume);
          writer->SetFileName(path.c_str());
          writer->SetLayout(layout);
          writer->SetDataByteOrder(order);
          BCC_CHECK(writer->Write() == 1);

          vtkNew<vtkBCCRawReader> reader;
          reader->SetFileName(path.c_str());
          reader->SetDataDimensions(const_cast<int*>(dims));
          reader->SetDataScalarType(type);
          reader->SetNumberOfScalarComponents(components);
          reader->SetLayout(layout);
          reader->SetDataByteOrder(order);
          reader->SetDataSpacing(volume->GetSpacing());
          reader->SetDataOrigin(volume->GetOrigin());
          reader->Update();
          auto* output = vtkBCCImageData::SafeDownCast(reader->GetOutputDataObject(0));
          BCC_CHECK(output != nullptr);
          if (output)
          {
            BCC_CHECK(SameSamples(volume, output));
            BCC_CHECK(SameGeometry(output, volume->GetSpacing(), volume->GetOrigin()));
            BCC_CHECK(vtkBCCImageData::HasLatticeDescription(output));
          }
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
// Raw files written by hand: value 1000 k + 100 j + i (unsigned short) at
// storage index (i, j, k), in the file's plane order and byte order.
std::string WriteHandMadeRaw(const int dims[3], bool cosets, bool bigEndian, int header)
{
  std::vector<unsigned char> bytes(static_cast<size_t>(header), 0xAB);
  std::vector<int> planeOrder;
  for (int k = 0; k < dims[2]; ++k)
  {
    if (!cosets || k % 2 == 0)
    {
      planeOrder.push_back(k);
    }
  }
  for (int k = 1; cosets && k < dims[2]; k += 2)
  {
    planeOrder.push_back(k);
  }
  for (int k : planeOrder)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i)
      {
        const unsigned value = 1000u * k + 100u * j + i;
        const unsigned char lo = value & 0xff, hi = (value >> 8) & 0xff;
        bytes.push_back(bigEndian ? hi : lo);
        bytes.push_back(bigEndian ? lo : hi);
      }
    }
  }
  const std::string path = TempPath(std::string("handmade_") + (cosets ? "cosets" : "planes") +
    (bigEndian ? "_be" : "_le") + ".raw");
  WriteFileBytes(path, bytes);
  return path;
}

void TestHandMadeRaw()
{
  const int dims[3] = { 3, 2, 5 };
  const double spacing[3] = { 2.0, 3.0, 0.75 };
  const double origin[3] = { -1.0, 0.5, 10.0 };
  for (bool cosets : { false, true })
  {
    for (bool bigEndian : { false, true })
    {
      const std::string path = WriteHandMadeRaw(dims, cosets, bigEndian, 7);
      vtkNew<vtkBCCRawReader> reader;
      reader->SetFileName(path.c_str());
      reader->SetDataDimensions(const_cast<int*>(dims));
      reader->SetDataScalarTypeToUnsignedShort();
      reader->SetHeaderSize(7);
      reader->SetDataSpacing(const_cast<double*>(spacing));
      reader->SetDataOrigin(const_cast<double*>(origin));
      if (cosets)
      {
        reader->SetLayoutToSeparateCosets();
      }
      if (bigEndian)
      {
        reader->SetDataByteOrderToBigEndian();
      }
      // RequestInformation alone gives the whole extent and the geometry.
      reader->UpdateInformation();
      vtkInformation* info = reader->GetOutputInformation(0);
      int whole[6];
      info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
      BCC_CHECK(whole[0] == 0 && whole[1] == 2 && whole[2] == 0 && whole[3] == 1 &&
        whole[4] == 0 && whole[5] == 4);
      BCC_CHECK(info->Get(vtkDataObject::SPACING())[2] == 0.75);

      reader->Update();
      auto* output = vtkBCCImageData::SafeDownCast(reader->GetOutputDataObject(0));
      BCC_CHECK(output && output->GetNumberOfPoints() == 30);
      if (!output || output->GetNumberOfPoints() != 30)
      {
        continue;
      }
      BCC_CHECK(output->GetScalarType() == VTK_UNSIGNED_SHORT);
      for (int k = 0; k < dims[2]; ++k)
      {
        for (int j = 0; j < dims[1]; ++j)
        {
          for (int i = 0; i < dims[0]; ++i)
          {
            const vtkIdType id = i + dims[0] * (j + dims[1] * k);
            BCC_CHECK(output->GetPointData()->GetScalars()->GetComponent(id, 0) ==
              1000.0 * k + 100.0 * j + i);
            // Position by the lattice definition (design.md), written out here.
            const double half = (k % 2) * 0.5;
            double x[3];
            output->GetPoint(id, x);
            BCC_CHECK(x[0] == origin[0] + (i + half) * spacing[0]);
            BCC_CHECK(x[1] == origin[1] + (j + half) * spacing[1]);
            BCC_CHECK(x[2] == origin[2] + k * spacing[2]);
          }
        }
      }
    }
  }
  // The writer produces exactly these bytes (layout and byte order).
  for (bool cosets : { false, true })
  {
    for (bool bigEndian : { false, true })
    {
      const std::string expectedPath = WriteHandMadeRaw(dims, cosets, bigEndian, 0);
      vtkNew<vtkBCCImageData> volume;
      volume->SetDimensions(const_cast<int*>(dims));
      volume->AllocateScalars(VTK_UNSIGNED_SHORT, 1);
      for (int k = 0; k < dims[2]; ++k)
      {
        for (int j = 0; j < dims[1]; ++j)
        {
          for (int i = 0; i < dims[0]; ++i)
          {
            volume->SetScalarComponentFromDouble(i, j, k, 0, 1000.0 * k + 100.0 * j + i);
          }
        }
      }
      const std::string path = TempPath("written_like_handmade.raw");
      vtkNew<vtkBCCRawWriter> writer;
      writer->SetInputData(volume);
      writer->SetFileName(path.c_str());
      writer->SetLayout(cosets ? vtkBCCRawReader::SEPARATE_COSETS : vtkBCCRawReader::INTERLEAVED_PLANES);
      writer->SetDataByteOrder(
        bigEndian ? vtkBCCRawReader::BYTE_ORDER_BIG_ENDIAN : vtkBCCRawReader::BYTE_ORDER_LITTLE_ENDIAN);
      BCC_CHECK(writer->Write() == 1);
      BCC_CHECK(ReadFileBytes(path) == ReadFileBytes(expectedPath));
    }
  }
}

//------------------------------------------------------------------------------
// sisl files written by hand, independently of IO/Formats/bccSislFormat.h: header words
// in the chosen byte order, samples (ax*any + ay)*anz + az, value f(x, y, z)
// at site x = 2 ax + z%2, y = 2 ay + z%2, z = az (sisl's
// body_centered_cubic.hpp), T() = 0 at the sites outside [0,nx]x[0,ny]x[0,nz].
void PutWord(std::vector<unsigned char>& bytes, std::uint32_t w, bool bigEndian)
{
  for (int b = 0; b < 4; ++b)
  {
    bytes.push_back(static_cast<unsigned char>(w >> (8 * (bigEndian ? 3 - b : b))));
  }
}

std::vector<unsigned char> SislHeaderBytes(int nx, int ny, int nz, bool bigEndian)
{
  std::vector<unsigned char> bytes;
  PutWord(bytes, 0x42424343u, bigEndian); // 'BBCC'
  PutWord(bytes, static_cast<std::uint32_t>(nx), bigEndian);
  PutWord(bytes, static_cast<std::uint32_t>(ny), bigEndian);
  PutWord(bytes, static_cast<std::uint32_t>(nz), bigEndian);
  PutWord(bytes, 0x53534c41u, bigEndian);
  PutWord(bytes, static_cast<std::uint32_t>((nx + 2) / 2), bigEndian);
  PutWord(bytes, static_cast<std::uint32_t>((ny + 2) / 2), bigEndian);
  PutWord(bytes, static_cast<std::uint32_t>(nz + 1), bigEndian);
  return bytes;
}

// type: 'f' float, 'd' double, 'c' signed char.
std::string WriteHandMadeSisl(const std::string& name, int nx, int ny, int nz, char type,
  bool bigEndian, const std::function<double(int, int, int)>& f)
{
  std::vector<unsigned char> bytes = SislHeaderBytes(nx, ny, nz, bigEndian);
  const int anx = (nx + 2) / 2, any = (ny + 2) / 2, anz = nz + 1;
  for (int ax = 0; ax < anx; ++ax)
  {
    for (int ay = 0; ay < any; ++ay)
    {
      for (int az = 0; az < anz; ++az)
      {
        const int x = 2 * ax + az % 2, y = 2 * ay + az % 2, z = az;
        const double v = (x <= nx && y <= ny) ? f(x, y, z) : 0.0;
        unsigned char raw[8];
        size_t n = 1;
        if (type == 'f')
        {
          const float fv = static_cast<float>(v);
          std::memcpy(raw, &fv, n = 4);
        }
        else if (type == 'd')
        {
          std::memcpy(raw, &v, n = 8);
        }
        else
        {
          raw[0] = static_cast<unsigned char>(static_cast<signed char>(v));
        }
        // This host is little-endian (checked in main).
        for (size_t b = 0; b < n; ++b)
        {
          bytes.push_back(raw[bigEndian ? n - 1 - b : b]);
        }
      }
    }
  }
  const std::string path = TempPath(name);
  WriteFileBytes(path, bytes);
  return path;
}

void CheckSislSites(vtkBCCImageData* output, int nx, int ny,
  const std::function<double(int, int, int)>& f, vtkIdType expectedPadding)
{
  vtkDataArray* scalars = output->GetPointData()->GetScalars();
  vtkIdType padding = 0;
  for (vtkIdType id = 0; id < output->GetNumberOfPoints(); ++id)
  {
    double p[3];
    output->GetPoint(id, p);
    // With the default spacing (2, 2, 1) positions are sisl's integer sites.
    const int x = static_cast<int>(std::lround(p[0])), y = static_cast<int>(std::lround(p[1])),
              z = static_cast<int>(std::lround(p[2]));
    BCC_CHECK(p[0] == x && p[1] == y && p[2] == z);
    BCC_CHECK(x % 2 == z % 2 && y % 2 == z % 2);
    const bool inside = x <= nx && y <= ny;
    padding += inside ? 0 : 1;
    BCC_CHECK(scalars->GetComponent(id, 0) == (inside ? f(x, y, z) : 0.0));
  }
  BCC_CHECK(padding == expectedPadding);
}

void TestHandMadeSisl()
{
  // nx even: the odd planes carry one padding column (x = nx + 1).
  {
    auto f = [](int x, int y, int z) { return 100.0 * x + 10.0 * y + z + 1.0; };
    const std::string path = WriteHandMadeSisl("even.sisl", 4, 3, 2, 'f', false, f);
    BCC_CHECK(ReadFileBytes(path)[0] == 0x43 && ReadFileBytes(path)[3] == 0x42); // "CCBB"
    vtkNew<vtkBCCSislReader> reader;
    vtkNew<MessageCounter> messages;
    messages->Watch(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    auto* output = vtkBCCImageData::SafeDownCast(reader->GetOutputDataObject(0));
    BCC_CHECK(output && output->GetNumberOfPoints() == 3 * 2 * 3);
    BCC_CHECK(messages->Errors == 0 && messages->Warnings == 2); // padding, inferred float32
    BCC_CHECK(reader->GetFileScalarType() == VTK_FLOAT);
    BCC_CHECK(reader->GetNumberOfPaddingSamples() == 2);
    BCC_CHECK(reader->GetLatticeExtent()[0] == 4 && reader->GetLatticeExtent()[2] == 2);
    if (output && output->GetNumberOfPoints() == 18)
    {
      int dims[3];
      output->GetDimensions(dims);
      BCC_CHECK(dims[0] == 3 && dims[1] == 2 && dims[2] == 3);
      BCC_CHECK(output->GetScalarType() == VTK_FLOAT);
      CheckSislSites(output, 4, 3, f, 2);
      // Sample (i, j, k) = (1, 0, 1) is site (3, 1, 1).
      BCC_CHECK(output->GetScalarComponentAsDouble(1, 0, 1, 0) == f(3, 1, 1));
      // (2, 1, 1) is site (5, 3, 1): padding outside sisl's box.
      BCC_CHECK(output->GetScalarComponentAsDouble(2, 1, 1, 0) == 0.0);
    }
    // The warnings are given once per file.
    reader->Modified();
    reader->Update();
    BCC_CHECK(messages->Warnings == 2);
  }
  // nx odd, signed char: no padding. One byte per sample does not say whether
  // the samples are signed: without a type the read is an error.
  {
    auto f = [](int x, int y, int z) { return 16.0 * x + 4.0 * y + z - 40.0; };
    const std::string path = WriteHandMadeSisl("odd.sisl", 3, 3, 3, 'c', false, f);
    vtkNew<vtkBCCSislReader> reader;
    vtkNew<MessageCounter> messages;
    messages->Watch(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    BCC_CHECK(messages->Errors >= 1 && reader->GetErrorCode() == vtkErrorCode::FileFormatError);
    messages->Errors = 0;
    reader->SetDataScalarType(VTK_SIGNED_CHAR);
    reader->Update();
    auto* output = vtkBCCImageData::SafeDownCast(reader->GetOutputDataObject(0));
    BCC_CHECK(output && output->GetNumberOfPoints() == 2 * 2 * 4);
    BCC_CHECK(messages->Errors == 0 && messages->Warnings == 0);
    BCC_CHECK(reader->GetNumberOfPaddingSamples() == 0);
    if (output && output->GetNumberOfPoints() == 16)
    {
      BCC_CHECK(output->GetScalarType() == VTK_SIGNED_CHAR);
      CheckSislSites(output, 3, 3, f, 0);
      BCC_CHECK(output->GetScalarComponentAsDouble(1, 1, 3, 0) == f(3, 3, 3));
    }
  }
  // Big-endian file (signature bytes "BBCC"): swapped on read.
  {
    auto f = [](int x, int y, int z) { return 0.125 * x - 3.5 * y + 1e-7 * z; };
    const std::string path = WriteHandMadeSisl("big.sisl", 5, 1, 4, 'd', true, f);
    BCC_CHECK(ReadFileBytes(path)[0] == 0x42 && ReadFileBytes(path)[3] == 0x43);
    vtkNew<vtkBCCSislReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    auto* output = vtkBCCImageData::SafeDownCast(reader->GetOutputDataObject(0));
    BCC_CHECK(output && output->GetNumberOfPoints() == 3 * 1 * 5);
    if (output && output->GetNumberOfPoints() == 15)
    {
      BCC_CHECK(output->GetScalarType() == VTK_DOUBLE);
      CheckSislSites(output, 5, 1, f, 0);
    }
  }
}

//------------------------------------------------------------------------------
void TestSislRoundTrips()
{
  const int shapes[][3] = { { 3, 4, 5 }, { 2, 2, 1 }, { 1, 3, 2 }, { 4, 1, 6 } };
  for (const auto& dims : shapes)
  {
    for (int type : { VTK_FLOAT, VTK_DOUBLE, VTK_SIGNED_CHAR, VTK_UNSIGNED_CHAR, VTK_SHORT })
    {
      for (bool bigEndian : { false, true })
      {
        auto volume = MakeVolume(dims, type, 1);
        volume->SetSpacing(2, 2, 1);
        volume->SetOrigin(0, 0, 0);
        const std::string path = TempPath("roundtrip.sisl");
        vtkNew<vtkBCCSislWriter> writer;
        writer->SetInputData(volume);
        writer->SetFileName(path.c_str());
        if (bigEndian)
        {
          writer->SetDataByteOrderToBigEndian();
        }
        BCC_CHECK(writer->Write() == 1);
        const std::vector<unsigned char> bytes = ReadFileBytes(path);
        const size_t samples = static_cast<size_t>(dims[0] * dims[1] * dims[2]);
        BCC_CHECK(bytes.size() == 32 + samples * volume->GetScalarSize());
        BCC_CHECK(bytes.size() > 4 && bytes[0] == (bigEndian ? 0x42 : 0x43));

        vtkNew<vtkBCCSislReader> reader;
        reader->SetFileName(path.c_str());
        if (type == VTK_UNSIGNED_CHAR)
        {
          reader->SetDataScalarTypeToUnsignedChar(); // inference would give signed char
        }
        reader->Update();
        auto* output = vtkBCCImageData::SafeDownCast(reader->GetOutputDataObject(0));
        BCC_CHECK(output != nullptr);
        if (output)
        {
          BCC_CHECK(SameSamples(volume, output));
          BCC_CHECK(SameGeometry(output, volume->GetSpacing(), volume->GetOrigin()));
        }
        BCC_CHECK(reader->GetLatticeExtent()[0] == 2 * dims[0] - 1);
        BCC_CHECK(reader->GetLatticeExtent()[1] == 2 * dims[1] - 1);
        BCC_CHECK(reader->GetLatticeExtent()[2] == dims[2] - 1);
        BCC_CHECK(reader->GetNumberOfPaddingSamples() == 0);
      }
    }
  }
}

//------------------------------------------------------------------------------
// A reader configured by `setup` must fail: an error event, a failed update
// and an output without points (even after an earlier successful read).
void ExpectReadFailure(vtkBCCVolumeReader* reader, const char* what)
{
  vtkNew<MessageCounter> messages;
  messages->Watch(reader);
  const vtkTypeBool ok = reader->GetExecutive()->Update();
  auto* output = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
  const bool failed = !ok && messages->Errors > 0 && output && output->GetNumberOfPoints() == 0;
  if (!failed)
  {
    std::printf("  bad input accepted: %s\n", what);
  }
  BCC_CHECK(failed);
}

void TestBadRawInput()
{
  const int dims[3] = { 3, 2, 5 };
  const std::string good = WriteHandMadeRaw(dims, false, false, 0); // 60 bytes
  auto configured = [&](const std::string& path) {
    auto reader = vtkSmartPointer<vtkBCCRawReader>::New();
    reader->SetFileName(path.c_str());
    reader->SetDataDimensions(const_cast<int*>(dims));
    reader->SetDataScalarTypeToUnsignedShort();
    return reader;
  };
  {
    // A good read first, so that a stale output would be noticed.
    auto reader = configured(good);
    reader->Update();
    BCC_CHECK(reader->GetOutput()->GetNumberOfPoints() == 30);
    reader->SetFileName(TempPath("does_not_exist.raw").c_str());
    ExpectReadFailure(reader, "missing file");
  }
  {
    auto reader = configured(good);
    reader->SetFileName(nullptr);
    ExpectReadFailure(reader, "no file name");
  }
  {
    auto reader = configured(TempDir);
    ExpectReadFailure(reader, "a directory");
  }
  {
    auto reader = configured(good);
    reader->SetDataDimensions(0, 2, 5);
    ExpectReadFailure(reader, "zero dimension");
    reader->SetDataDimensions(3, -2, 5);
    ExpectReadFailure(reader, "negative dimension");
  }
  {
    auto reader = configured(good);
    reader->SetDataScalarType(VTK_STRING);
    ExpectReadFailure(reader, "unsupported scalar type");
    reader->SetDataScalarType(VTK_BIT);
    ExpectReadFailure(reader, "bit scalar type");
  }
  {
    auto reader = configured(good);
    reader->SetNumberOfScalarComponents(0);
    ExpectReadFailure(reader, "zero components");
  }
  {
    auto reader = configured(good);
    reader->SetHeaderSize(100);
    ExpectReadFailure(reader, "header offset past the end");
  }
  {
    auto reader = configured(good);
    reader->SetHeaderSize(2);
    ExpectReadFailure(reader, "header makes the file too small");
    reader->SetHeaderSize(0);
    reader->SetDataDimensions(3, 2, 6);
    ExpectReadFailure(reader, "truncated file");
    reader->SetDataDimensions(3, 2, 4);
    ExpectReadFailure(reader, "file larger than expected");
    reader->SetDataDimensions(3, 2, 5);
    reader->SetDataScalarTypeToFloat();
    ExpectReadFailure(reader, "wrong scalar type for the file size");
  }
  {
    // (2^31 - 1)^3 samples overflow 64 bits.
    auto reader = configured(good);
    reader->SetDataDimensions(INT_MAX, INT_MAX, INT_MAX);
    ExpectReadFailure(reader, "overflowing dimensions");
    reader->SetDataDimensions(INT_MAX, INT_MAX, 4);
    reader->SetDataScalarTypeToDouble();
    reader->SetNumberOfScalarComponents(INT_MAX);
    ExpectReadFailure(reader, "overflowing payload");
  }
}

void TestBadSislInput()
{
  auto f = [](int x, int y, int z) { return x + 2.0 * y + 3.0 * z; };
  const std::string good = WriteHandMadeSisl("good.sisl", 3, 3, 3, 'f', false, f);
  const std::vector<unsigned char> goodBytes = ReadFileBytes(good);
  auto variant = [&](const std::string& name, const std::function<void(std::vector<unsigned char>&)>& edit) {
    std::vector<unsigned char> bytes = goodBytes;
    edit(bytes);
    const std::string path = TempPath(name);
    WriteFileBytes(path, bytes);
    auto reader = vtkSmartPointer<vtkBCCSislReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  };
  auto setWord = [](std::vector<unsigned char>& bytes, size_t at, std::uint32_t w) {
    for (int b = 0; b < 4; ++b)
    {
      bytes[at + b] = static_cast<unsigned char>(w >> (8 * b));
    }
  };
  {
    vtkNew<vtkBCCSislReader> reader;
    reader->SetFileName(good.c_str());
    reader->Update();
    BCC_CHECK(reader->GetOutput()->GetNumberOfPoints() == 16);
    reader->SetFileName(TempPath("does_not_exist.sisl").c_str());
    ExpectReadFailure(reader, "sisl: missing file");
  }
  ExpectReadFailure(variant("empty.sisl", [](std::vector<unsigned char>& b) { b.clear(); }),
    "sisl: empty file");
  ExpectReadFailure(variant("short.sisl", [](std::vector<unsigned char>& b) { b.resize(20); }),
    "sisl: file shorter than the header");
  ExpectReadFailure(variant("magic.sisl", [](std::vector<unsigned char>& b) { b[0] = 'X'; }),
    "sisl: wrong magic");
  ExpectReadFailure(
    variant("arraysig.sisl", [&](std::vector<unsigned char>& b) { setWord(b, 16, 0x53534c42u); }),
    "sisl: array signature mismatch");
  ExpectReadFailure(
    variant("arraydims.sisl", [&](std::vector<unsigned char>& b) { setWord(b, 20, 3); }),
    "sisl: array dimensions disagree with the extent");
  ExpectReadFailure(variant("negative.sisl",
                      [&](std::vector<unsigned char>& b) {
                        setWord(b, 4, 0xffffffffu); // nx = -1
                        setWord(b, 20, 0);
                      }),
    "sisl: negative extent (zero array dimension)");
  ExpectReadFailure(variant("overflow.sisl",
                      [&](std::vector<unsigned char>& b) {
                        for (int a = 0; a < 3; ++a)
                        {
                          setWord(b, 4 + 4 * a, 0x7fffffffu);
                        }
                        setWord(b, 20, 1u << 30);
                        setWord(b, 24, 1u << 30);
                        setWord(b, 28, 1u << 31);
                      }),
    "sisl: dimensions whose product overflows");
  ExpectReadFailure(
    variant("truncated.sisl", [](std::vector<unsigned char>& b) { b.resize(b.size() - 4); }),
    "sisl: truncated payload");
  ExpectReadFailure(
    variant("three_bytes.sisl", [](std::vector<unsigned char>& b) { b.resize(32 + 16 * 3); }),
    "sisl: 3 bytes per sample");
  ExpectReadFailure(
    variant("larger.sisl", [](std::vector<unsigned char>& b) { b.resize(b.size() + 1); }),
    "sisl: file larger than its samples");
  {
    auto reader = variant("typed.sisl", [](std::vector<unsigned char>&) {});
    reader->SetDataScalarTypeToDouble();
    ExpectReadFailure(reader, "sisl: explicit type disagrees with the file size");
    reader->SetDataScalarType(VTK_STRING);
    ExpectReadFailure(reader, "sisl: unknown explicit type");
    reader->SetDataScalarTypeToInt(); // 4 bytes: accepted, the bits of the floats
    reader->Update();
    BCC_CHECK(reader->GetOutput()->GetScalarType() == VTK_INT);
  }
}

//------------------------------------------------------------------------------
template <class Writer>
void ExpectWriteFailure(Writer* writer, const std::string& path, const char* what)
{
  vtkNew<MessageCounter> messages;
  writer->AddObserver(vtkCommand::ErrorEvent, messages);
  writer->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, messages);
  writer->SetFileName(path.c_str());
  const int ok = writer->Write();
  const bool failed = ok == 0 && messages->Errors > 0 && !FileExists(path + ".partial");
  if (!failed)
  {
    std::printf("  bad write accepted: %s\n", what);
  }
  BCC_CHECK(failed);
}

void TestWriterFailures()
{
  const int dims[3] = { 3, 3, 4 };
  vtkNew<vtkImageData> cartesian;
  cartesian->SetDimensions(3, 3, 4);
  cartesian->AllocateScalars(VTK_FLOAT, 1);
  const std::string path = TempPath("must_not_exist.out");
  std::remove(path.c_str());
  {
    vtkNew<vtkBCCRawWriter> writer;
    writer->SetInputData(cartesian);
    ExpectWriteFailure(writer.Get(), path, "raw: Cartesian input");
    BCC_CHECK(!FileExists(path));
    vtkNew<vtkBCCSislWriter> sisl;
    sisl->SetInputData(cartesian);
    ExpectWriteFailure(sisl.Get(), path, "sisl: Cartesian input");
    BCC_CHECK(!FileExists(path));
  }
  {
    auto volume = MakeVolume(dims, VTK_FLOAT, 1);
    vtkNew<vtkBCCRawWriter> writer;
    writer->SetInputData(volume);
    const std::string missingDir = TempPath("no_such_dir/volume.raw");
    ExpectWriteFailure(writer.Get(), missingDir, "raw: missing directory");
    BCC_CHECK(!FileExists(missingDir));
  }
  {
    // A three-component volume cannot be a sisl file: the old file survives.
    auto single = MakeVolume(dims, VTK_FLOAT, 1);
    const std::string existing = TempPath("existing.sisl");
    vtkNew<vtkBCCSislWriter> writer;
    writer->SetInputData(single);
    writer->SetFileName(existing.c_str());
    BCC_CHECK(writer->Write() == 1);
    const std::vector<unsigned char> before = ReadFileBytes(existing);
    auto triple = MakeVolume(dims, VTK_FLOAT, 3);
    writer->SetInputData(triple);
    ExpectWriteFailure(writer.Get(), existing, "sisl: three components");
    BCC_CHECK(ReadFileBytes(existing) == before);
  }
  {
    auto volume = MakeVolume(dims, VTK_FLOAT, 1);
    volume->SetExtent(0, 2, 0, 2, 1, 4); // starts on an odd plane
    vtkNew<vtkBCCRawWriter> writer;
    writer->SetInputData(volume);
    ExpectWriteFailure(writer.Get(), path, "raw: extent starting at an odd plane");
    BCC_CHECK(!FileExists(path));
  }
  {
    vtkNew<vtkBCCImageData> empty;
    empty->SetDimensions(2, 2, 2);
    vtkNew<vtkBCCRawWriter> writer;
    writer->SetInputData(empty);
    ExpectWriteFailure(writer.Get(), path, "raw: no scalars");
    BCC_CHECK(!FileExists(path));
  }
}
}

int TestBCCReaders(int argc, char* argv[])
{
  TempDir = bcctest::TempDir(argc, argv);
  ::mkdir(TempDir.c_str(), 0755);
  const std::uint16_t probe = 1;
  unsigned char first;
  std::memcpy(&first, &probe, 1);
  if (first != 1)
  {
    std::printf("TestBCCReaders: the hand-made files assume a little-endian host\n");
    return EXIT_FAILURE;
  }
  TestRawRoundTrips();
  TestHandMadeRaw();
  TestHandMadeSisl();
  TestSislRoundTrips();
  TestBadRawInput();
  TestBadSislInput();
  TestWriterFailures();
  return bcctest::Finish("TestBCCReaders");
}

int main(int argc, char* argv[])
{
  return TestBCCReaders(argc, argv);
}
