// vtkBCCImageFileReader on the regression files of Testing/Data/corrupt: each
// corrupt file ends in one clean vtkErrorMacro error carrying the same reason
// as Python's vtkbcc.io.read, an error code and an empty output (and no
// crash); the *_ok files and the Cartesian test volumes read correctly, with
// the format named by content (a sisl file named *.bcc) and the BCC lattice
// description kept (the output is a vtkBCCImageData); CanReadFile goes by
// content on every reader of the suite.
#include "BCCTestUtilities.h"

#include "vtkBCCImageData.h"
#include "vtkBCCImageFileReader.h"
#include "vtkBCCRawReader.h"
#include "vtkBCCSislReader.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkXMLImageDataWriter.h"

#include <cstdio>
#include <fstream>
#include <map>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

namespace
{
class MessageCounter : public vtkCommand
{
public:
  static MessageCounter* New() { return new MessageCounter; }
  void Execute(vtkObject*, unsigned long event, void* message) override
  {
    if (event == vtkCommand::ErrorEvent)
    {
      ++this->Errors;
      this->Text += message ? static_cast<const char*>(message) : "";
    }
  }
  int Errors = 0;
  std::string Text;
};

struct Outcome
{
  int Errors;
  std::string Text;
  unsigned long Code;
  vtkIdType Points;
  vtkSmartPointer<vtkImageData> Output;
};

Outcome Read(const std::string& path)
{
  vtkNew<vtkBCCImageFileReader> reader;
  // The reader's own errors are counted; the executive's "returned failure
  // for request" that follows each of them is VTK's and only kept quiet.
  vtkNew<MessageCounter> messages;
  vtkNew<MessageCounter> executive;
  reader->AddObserver(vtkCommand::ErrorEvent, messages);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, executive);
  reader->SetFileName(path.c_str());
  reader->Update();
  Outcome outcome{ messages->Errors, messages->Text, reader->GetErrorCode(),
    reader->GetOutput() ? reader->GetOutput()->GetNumberOfPoints() : 0, reader->GetOutput() };
  return outcome;
}
}

int TestBCCImageFileReader(int argc, char* argv[])
{
  const std::string data = bcctest::DataDir(argc, argv);
  const std::string corrupt = data + "/corrupt/";
  // file -> a piece of the error (as in Testing/Python/test_corrupt_files.py) and its code
  const std::map<std::string, std::pair<std::string, unsigned long>> expected = {
    { "nrrd_short_payload.nrrd", { "shorter than declared", vtkErrorCode::PrematureEndOfFileError } },
    { "nrrd_long_payload.nrrd", { "longer than declared", vtkErrorCode::FileFormatError } },
    { "nrrd_gzip_short.nrrd", { "decompresses to 50 bytes", vtkErrorCode::PrematureEndOfFileError } },
    { "nrrd_gzip_truncated.nrrd", { "truncated", vtkErrorCode::PrematureEndOfFileError } },
    { "nrrd_dimension5.nrrd", { "dimension 5", vtkErrorCode::FileFormatError } },
    { "nrrd_size_zero.nrrd", { "must be >= 1", vtkErrorCode::FileFormatError } },
    { "nrrd_sizes_overflow.nrrd", { "memory budget", vtkErrorCode::FileFormatError } },
    { "nrrd_type_block.nrrd", { "unsupported type 'block'", vtkErrorCode::FileFormatError } },
    { "nrrd_nan_spacing.nrrd", { "non-finite", vtkErrorCode::FileFormatError } },
    { "nrrd_nul_header.nrrd", { "NUL byte", vtkErrorCode::FileFormatError } },
    { "nrrd_inf_origin.nrrd", { "non-finite", vtkErrorCode::FileFormatError } },
    { "mha_no_compressed_size.mha", { "needs CompressedDataSize", vtkErrorCode::FileFormatError } },
    { "mha_unknown_key.mha", { "unknown MetaImage key DimSise", vtkErrorCode::FileFormatError } },
    { "mha_key_case.mha", { "unknown MetaImage key ComprEssedDataSize", vtkErrorCode::FileFormatError } },
    { "mha_string_type.mha", { "MET_STRING", vtkErrorCode::FileFormatError } },
    { "mha_zero_spacing.mha", { "must be positive", vtkErrorCode::FileFormatError } },
    { "mha_inf_origin.mha", { "non-finite", vtkErrorCode::FileFormatError } },
    { "mha_short_payload.mha", { "shorter than declared", vtkErrorCode::PrematureEndOfFileError } },
    { "mha_ndims4.mha", { "NDims 4", vtkErrorCode::FileFormatError } },
    { "mha_channels0.mha", { "0 components", vtkErrorCode::FileFormatError } },
    { "vti_huge_extent.vti", { "536870912 expected", vtkErrorCode::FileFormatError } },
    { "vti_inverted_extent.vti", { "inverted", vtkErrorCode::FileFormatError } },
    { "vti_extent_past_2_31.vti", { "past 2^31", vtkErrorCode::FileFormatError } },
    { "vti_nan_origin.vti", { "non-finite", vtkErrorCode::FileFormatError } },
    { "vti_negative_spacing.vti", { "must be positive", vtkErrorCode::FileFormatError } },
    { "vti_overflowing_bounds.vti", { "bounds overflow", vtkErrorCode::FileFormatError } },
    { "vti_string_array.vti", { "unsupported type 'String'", vtkErrorCode::FileFormatError } },
    { "vti_short_ascii.vti", { "3 values, 60 expected", vtkErrorCode::FileFormatError } },
    { "vti_no_point_data.vti", { "no point data arrays", vtkErrorCode::FileFormatError } },
    { "vti_entity.vti", { "DOCTYPE/ENTITY", vtkErrorCode::FileFormatError } },
    { "vti_deep_nesting.vti", { "nested too deeply", vtkErrorCode::FileFormatError } },
    { "nrrd_gzip_two_members.nrrd", { "a second gzip member", vtkErrorCode::FileFormatError } },
    { "nrrd_gzip_trailing_garbage.nrrd", { "bytes follow the end of the stream (trailing data)", vtkErrorCode::FileFormatError } },
    { "nrrd_kinds_rgb_six.nrrd", { "the kind has 3", vtkErrorCode::FileFormatError } },
    { "mha_zlib_trailing_garbage.mha", { "bytes follow the end of the stream", vtkErrorCode::FileFormatError } },
    { "vti_appended_one_byte_short.vti", { "a payload is shorter than its header says", vtkErrorCode::PrematureEndOfFileError } },
    { "vti_appended_tag_doubled.vti", { "'_' mark", vtkErrorCode::FileFormatError } },
    { "vti_lattice_version2.vti", { "unknown version 2", vtkErrorCode::FileFormatError } },
    { "vti_lattice_two_values.vti", { "must hold one value", vtkErrorCode::FileFormatError } },
    // headerless raw files: their sidecar is validated (the reasons of vtkbcc.io)
    { "raw_sidecar_components_1e308.raw", { "components must be 1 to 256", vtkErrorCode::FileFormatError } },
    { "raw_sidecar_dims_nested.raw", { "dims must be an integer", vtkErrorCode::FileFormatError } },
    { "raw_sidecar_nan_spacing.raw", { "spacing must be a finite number", vtkErrorCode::FileFormatError } },
  };
  for (const auto& item : expected)
  {
    const Outcome o = Read(corrupt + item.first);
    const bool clean = o.Errors == 1 && o.Text.find(item.second.first) != std::string::npos &&
      o.Code == item.second.second && o.Points == 0;
    if (!clean)
    {
      std::printf("%s: %d errors, code %s, %lld points: %s\n", item.first.c_str(), o.Errors,
        vtkErrorCode::GetStringFromErrorCode(o.Code), static_cast<long long>(o.Points),
        o.Text.c_str());
    }
    BCC_CHECK(clean);
  }
  {
    // a .raw file without a sidecar or read options: the caller must describe it
    const Outcome o = Read(data + "/fuel_64x64x64_uint8.raw");
    BCC_CHECK(o.Errors == 1 && o.Code == vtkErrorCode::UserError && o.Points == 0 &&
      o.Text.find("needs dims and scalar_type") != std::string::npos);
  }
  {
    const Outcome o = Read(corrupt + "no_such_file.vti");
    BCC_CHECK(o.Errors == 1 && o.Code == vtkErrorCode::FileNotFoundError && o.Points == 0);
  }

  // Special files as the file, its sidecar or its data file: refused with what
  // they are, never opened (a FIFO would block forever, a device never ends).
  {
    const std::string dir = bcctest::TempDir(argc, argv) + "/TestBCCImageFileReader_special";
    ::mkdir(dir.c_str(), 0755);
    const std::string fifo = dir + "/pipe.vti";
    const std::string sisl = dir + "/x.sisl";
    const std::string dataFifo = dir + "/data.raw";
    for (const std::string& f : { fifo, sisl, sisl + ".json", dataFifo, dir + "/a", dir + "/b" })
    {
      std::remove(f.c_str());
    }
    BCC_CHECK(::mkfifo(fifo.c_str(), 0644) == 0 && ::mkfifo((sisl + ".json").c_str(), 0644) == 0 &&
      ::mkfifo(dataFifo.c_str(), 0644) == 0);
    {
      std::ifstream in(corrupt + "sisl_named_bcc_ok.bcc", std::ios::binary);
      std::ofstream out(sisl, std::ios::binary);
      out << in.rdbuf();
    }
    const std::string head = "ObjectType = Image\nNDims = 3\nDimSize = 3 4 5\n"
                             "ElementType = MET_UCHAR\nElementDataFile = ";
    std::ofstream(dir + "/zero.mhd") << head << "/dev/zero\n";
    std::ofstream(dir + "/pipe.mhd") << head << "data.raw\n";
    BCC_CHECK(::symlink("b", (dir + "/a").c_str()) == 0 && ::symlink("a", (dir + "/b").c_str()) == 0);
    const std::pair<std::string, std::string> special[] = {
      { fifo, "it is a FIFO (named pipe), not a regular file" },
      { "/dev/zero", "it is a character device, not a regular file" },
      { dir, "it is a directory, not a regular file" },
      { sisl, "its sidecar " + sisl + ".json cannot be read: it is a FIFO" },
      { dir + "/zero.mhd", "its data file /dev/zero cannot be read: it is a character device" },
      { dir + "/pipe.mhd", "data.raw cannot be read: it is a FIFO" },
      { dir + "/a", "Too many levels of symbolic links" },
    };
    for (const auto& item : special)
    {
      const Outcome o = Read(item.first);
      const bool clean = o.Errors == 1 && o.Text.find(item.second) != std::string::npos &&
        o.Code == vtkErrorCode::CannotOpenFileError && o.Points == 0;
      if (!clean)
      {
        std::printf("%s: %d errors, code %s: %s\n", item.first.c_str(), o.Errors,
          vtkErrorCode::GetStringFromErrorCode(o.Code), o.Text.c_str());
      }
      BCC_CHECK(clean);
      BCC_CHECK(vtkBCCImageFileReader::CanReadFile(item.first.c_str()) == 0 ||
        item.first == sisl || item.first.find(".mhd") != std::string::npos);
    }
  }

  // Valid files: the declared samples, the format by content, BCC kept.
  {
    const Outcome o = Read(corrupt + "nrrd_small_first_axis_ok.nrrd");
    BCC_CHECK(o.Errors == 0 && o.Code == vtkErrorCode::NoError);
    int dims[3];
    o.Output->GetDimensions(dims);
    BCC_CHECK(dims[0] == 3 && dims[1] == 4 && dims[2] == 5); // 3 is an axis, not components
    vtkDataArray* s = o.Output->GetPointData()->GetScalars();
    BCC_CHECK(s && s->GetNumberOfComponents() == 1 && s->GetDataType() == VTK_UNSIGNED_CHAR);
    bool values = s != nullptr;
    for (vtkIdType i = 0; values && i < 60; ++i)
    {
      values = s->GetTuple1(i) == static_cast<double>(i + 1);
    }
    BCC_CHECK(values);
    BCC_CHECK(!vtkBCCImageData::SafeDownCast(o.Output));
  }
  {
    const Outcome o = Read(corrupt + "vti_ascii_ok.vti");
    BCC_CHECK(o.Errors == 0 && o.Points == 60 && !vtkBCCImageData::SafeDownCast(o.Output));
  }
  {
    const Outcome o = Read(corrupt + "vti_lattice_ok.vti");
    BCC_CHECK(o.Errors == 0 && o.Points == 60);
    BCC_CHECK(vtkBCCImageData::SafeDownCast(o.Output) != nullptr);
    BCC_CHECK(vtkBCCImageData::HasLatticeDescription(o.Output));
  }
  {
    const Outcome o = Read(corrupt + "sisl_named_bcc_ok.bcc");
    BCC_CHECK(o.Errors == 0 && o.Points > 0);
    BCC_CHECK(vtkBCCImageData::SafeDownCast(o.Output) != nullptr);
  }
  for (const char* name : { "fuel_64x64x64_uint8.nhdr", "neghip_64x64x64_uint8.nhdr" })
  {
    const Outcome o = Read(data + "/" + name);
    BCC_CHECK(o.Errors == 0 && o.Points == 64 * 64 * 64);
  }

  // VTI files in every encoding VTK writes (appended raw or base64, inline
  // binary, ascii; uncompressed, zlib, lzma, lz4): accepted, samples intact.
  {
    vtkNew<vtkBCCImageData> volume;
    volume->SetDimensions(5, 4, 6);
    volume->SetSpacing(0.5, 0.5, 0.25);
    volume->AllocateScalars(VTK_FLOAT, 2);
    vtkDataArray* values = volume->GetPointData()->GetScalars();
    for (vtkIdType i = 0; i < values->GetNumberOfValues(); ++i)
    {
      values->SetVariantValue(i, vtkVariant(0.5 * static_cast<double>(i) - 3.0));
    }
    const std::string temp = bcctest::TempDir(argc, argv) + "/TestBCCImageFileReader_encoding.vti";
    for (int mode : { vtkXMLWriter::Appended, vtkXMLWriter::Binary, vtkXMLWriter::Ascii })
    {
      for (int compressor : { vtkXMLWriter::NONE, vtkXMLWriter::ZLIB, vtkXMLWriter::LZMA,
             vtkXMLWriter::LZ4 })
      {
        for (int encodeBase64 : { 0, 1 })
        {
          vtkNew<vtkXMLImageDataWriter> writer;
          writer->SetInputData(volume);
          writer->SetFileName(temp.c_str());
          writer->SetDataMode(mode);
          writer->SetCompressorType(compressor);
          writer->SetEncodeAppendedData(encodeBase64);
          writer->SetBlockSize(64); // several compressed blocks per array
          writer->Write();
          const Outcome o = Read(temp);
          vtkDataArray* read = o.Output ? o.Output->GetPointData()->GetScalars() : nullptr;
          bool same = read && read->GetNumberOfValues() == values->GetNumberOfValues() &&
            read->GetNumberOfComponents() == 2;
          for (vtkIdType i = 0; same && i < values->GetNumberOfValues(); ++i)
          {
            same = read->GetVariantValue(i).ToDouble() == values->GetVariantValue(i).ToDouble();
          }
          if (o.Errors || !same || !vtkBCCImageData::SafeDownCast(o.Output))
          {
            std::printf("vti mode %d compressor %d base64 %d: %s\n", mode, compressor, encodeBase64,
              o.Text.c_str());
          }
          BCC_CHECK(o.Errors == 0 && same && vtkBCCImageData::SafeDownCast(o.Output));
        }
      }
    }
    std::remove(temp.c_str());
  }

  // CanReadFile goes by content on every reader.
  BCC_CHECK(vtkBCCImageFileReader::CanReadFile((corrupt + "sisl_named_bcc_ok.bcc").c_str()) == 1);
  BCC_CHECK(vtkBCCImageFileReader::CanReadFile((corrupt + "vti_ascii_ok.vti").c_str()) == 1);
  BCC_CHECK(vtkBCCImageFileReader::CanReadFile((data + "/fuel_64x64x64_uint8.raw").c_str()) == 0);
  BCC_CHECK(vtkBCCImageFileReader::CanReadFile((corrupt + "raw_sidecar_nan_spacing.raw").c_str()) == 1);
  vtkNew<vtkBCCSislReader> sisl;
  BCC_CHECK(sisl->CanReadFile((corrupt + "sisl_named_bcc_ok.bcc").c_str()) == 1);
  BCC_CHECK(sisl->CanReadFile((corrupt + "vti_ascii_ok.vti").c_str()) == 0);
  vtkNew<vtkBCCRawReader> raw;
  BCC_CHECK(raw->CanReadFile((corrupt + "raw_sidecar_nan_spacing.raw").c_str()) == 1);
  BCC_CHECK(raw->CanReadFile((data + "/fuel_64x64x64_uint8.raw").c_str()) == 0);
  BCC_CHECK(raw->CanReadFile((corrupt + "vti_ascii_ok.vti").c_str()) == 0);
  return bcctest::Finish("TestBCCImageFileReader");
}

int main(int argc, char* argv[])
{
  return TestBCCImageFileReader(argc, argv);
}
