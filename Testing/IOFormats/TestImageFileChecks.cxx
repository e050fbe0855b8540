// The VTK-free pre-checks of bccImageFileChecks.h on the regression files of
// Testing/Data/corrupt: every corrupt NRRD, MetaImage and VTI file is refused
// with the reason vtkbcc.io.read reports through vtkBCCImageFileReader (the pieces of text below
// are those of Testing/Python/test_corrupt_files.py), every *_ok file and the
// Cartesian test volumes are accepted with the declared geometry, content
// sniffing names each format whatever the extension, and payload and budget
// failures carry their class. Argument: the Testing/Data folder.
//
// Compressed payloads are decompressed with zlib (a test-only dependency):
// the core itself takes the decompressor from its caller.
#include "bccCoreTest.h"
#include "bccImageFiles.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include <zlib.h>

namespace
{
using bcc::files::CheckResult;
using bcc::files::Compression;
using bcc::files::Failure;
using bcc::files::FileKind;
using bcc::files::ImageFileDescription;

// zlib inflater for gzip and zlib streams (lzma is not needed by these files).
std::string Inflate(Compression method, const unsigned char* data, std::size_t n,
  std::uint64_t limit, std::uint64_t& produced)
{
  produced = 0;
  if (method != Compression::Gzip && method != Compression::Zlib)
  {
    return "unsupported method";
  }
  z_stream stream{};
  if (inflateInit2(&stream, method == Compression::Gzip ? 16 + MAX_WBITS : MAX_WBITS) != Z_OK)
  {
    return "inflateInit failed";
  }
  stream.next_in = const_cast<unsigned char*>(data);
  stream.avail_in = static_cast<uInt>(n);
  unsigned char chunk[1 << 14];
  int status = Z_OK;
  while (produced < limit)
  {
    stream.next_out = chunk;
    stream.avail_out = sizeof(chunk);
    status = inflate(&stream, Z_NO_FLUSH);
    produced += sizeof(chunk) - stream.avail_out;
    if (status == Z_STREAM_END)
    {
      if (stream.avail_in > 0) // the Inflater contract: bytes after the stream are an error
      {
        const bool member = method == Compression::Gzip && stream.avail_in >= 2 &&
          stream.next_in[0] == 0x1f && stream.next_in[1] == 0x8b;
        const std::string message = std::to_string(stream.avail_in) +
          " bytes follow the end of the stream" + (member ? " (a second gzip member)" : " (trailing data)");
        inflateEnd(&stream);
        return message;
      }
      break;
    }
    if (status == Z_BUF_ERROR || (status == Z_OK && stream.avail_in == 0 && stream.avail_out != 0))
    {
      inflateEnd(&stream);
      return "truncated";
    }
    if (status != Z_OK)
    {
      const std::string message = stream.msg ? stream.msg : "inflate failed";
      inflateEnd(&stream);
      return message;
    }
  }
  inflateEnd(&stream);
  produced = std::min<std::uint64_t>(produced, limit);
  return "";
}

const bcc::files::Inflater Inflater = Inflate;

CheckResult CheckPath(const std::string& path, ImageFileDescription& d, FileKind& kind)
{
  kind = bcc::files::SniffFile(path);
  return bcc::files::CheckImageFile(path, kind, d, &Inflater);
}

void Write(const std::string& path, const std::string& content)
{
  std::ofstream out(path, std::ios::binary);
  out << content;
}
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::printf("usage: %s <Testing/Data> [<temporary folder>]\n", argv[0]);
    return EXIT_FAILURE;
  }
  const std::string data = argv[1];
  const std::string corrupt = data + "/corrupt";
  const std::string temporary = argc > 2 ? argv[2] : std::string(".");

  // file -> a piece of the reason (as in test_corrupt_files.py) and its class
  const std::map<std::string, std::pair<std::string, Failure>> expected = {
    { "nrrd_short_payload.nrrd", { "shorter than declared", Failure::PrematureEnd } },
    { "nrrd_long_payload.nrrd", { "longer than declared", Failure::FileFormat } },
    { "nrrd_gzip_short.nrrd", { "decompresses to 50 bytes", Failure::PrematureEnd } },
    { "nrrd_gzip_truncated.nrrd", { "truncated", Failure::PrematureEnd } },
    { "nrrd_dimension5.nrrd", { "dimension 5", Failure::FileFormat } },
    { "nrrd_size_zero.nrrd", { "must be >= 1", Failure::FileFormat } },
    { "nrrd_sizes_overflow.nrrd", { "memory budget", Failure::OverBudget } },
    { "nrrd_type_block.nrrd", { "unsupported type 'block'", Failure::FileFormat } },
    { "nrrd_nan_spacing.nrrd", { "non-finite", Failure::FileFormat } },
    { "nrrd_nul_header.nrrd", { "NUL byte", Failure::FileFormat } },
    { "nrrd_inf_origin.nrrd", { "non-finite", Failure::FileFormat } },
    { "mha_no_compressed_size.mha", { "needs CompressedDataSize", Failure::FileFormat } },
    { "mha_unknown_key.mha", { "unknown MetaImage key DimSise", Failure::FileFormat } },
    { "mha_key_case.mha", { "unknown MetaImage key ComprEssedDataSize", Failure::FileFormat } },
    { "mha_string_type.mha", { "MET_STRING", Failure::FileFormat } },
    { "mha_zero_spacing.mha", { "must be positive", Failure::FileFormat } },
    { "mha_inf_origin.mha", { "non-finite", Failure::FileFormat } },
    { "mha_short_payload.mha", { "shorter than declared", Failure::PrematureEnd } },
    { "mha_ndims4.mha", { "NDims 4", Failure::FileFormat } },
    { "mha_channels0.mha", { "0 components", Failure::FileFormat } },
    { "vti_huge_extent.vti", { "536870912 expected", Failure::FileFormat } },
    { "vti_inverted_extent.vti", { "inverted", Failure::FileFormat } },
    { "vti_extent_past_2_31.vti", { "past 2^31", Failure::FileFormat } },
    { "vti_nan_origin.vti", { "non-finite", Failure::FileFormat } },
    { "vti_negative_spacing.vti", { "must be positive", Failure::FileFormat } },
    { "vti_overflowing_bounds.vti", { "bounds overflow", Failure::FileFormat } },
    { "vti_string_array.vti", { "unsupported type 'String'", Failure::FileFormat } },
    { "vti_short_ascii.vti", { "3 values, 60 expected", Failure::FileFormat } },
    { "vti_no_point_data.vti", { "no point data arrays", Failure::FileFormat } },
    { "vti_entity.vti", { "DOCTYPE/ENTITY", Failure::FileFormat } },
    { "vti_deep_nesting.vti", { "nested too deeply", Failure::FileFormat } },
    { "nrrd_gzip_two_members.nrrd", { "a second gzip member", Failure::FileFormat } },
    { "nrrd_gzip_trailing_garbage.nrrd", { "bytes follow the end of the stream (trailing data)", Failure::FileFormat } },
    { "nrrd_kinds_rgb_six.nrrd", { "the kind has 3", Failure::FileFormat } },
    { "mha_zlib_trailing_garbage.mha", { "bytes follow the end of the stream", Failure::FileFormat } },
    { "vti_appended_one_byte_short.vti", { "a payload is shorter than its header says", Failure::PrematureEnd } },
    { "vti_appended_tag_doubled.vti", { "'_' mark", Failure::FileFormat } },
  };
  // Files these pre-checks accept: valid files, and files refused later than
  // the header check (the lattice description by the reader, raw sidecars).
  const std::map<std::string, FileKind> accepted = {
    { "nrrd_small_first_axis_ok.nrrd", FileKind::Nrrd },
    { "vti_ascii_ok.vti", FileKind::VTI },
    { "vti_lattice_ok.vti", FileKind::VTI },
    { "vti_lattice_version2.vti", FileKind::VTI },
    { "vti_lattice_two_values.vti", FileKind::VTI },
    { "sisl_named_bcc_ok.bcc", FileKind::Sisl },
  };
  const std::set<std::string> notImages = { "raw_sidecar_components_1e308.raw",
    "raw_sidecar_dims_nested.raw", "raw_sidecar_nan_spacing.raw" };

  // Every regression file is listed (a new one must be added here too).
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(corrupt))
  {
    const std::string name = entry.path().filename().string();
    const std::string ext = entry.path().extension().string();
    if (ext == ".py" || ext == ".json")
    {
      continue;
    }
    ++seen;
    const bool listed = expected.count(name) || accepted.count(name) || notImages.count(name);
    if (!listed)
    {
      std::printf("unlisted regression file %s\n", name.c_str());
    }
    CHECK(listed);
  }
  CHECK(seen == static_cast<int>(expected.size() + accepted.size() + notImages.size()));

  for (const auto& item : expected)
  {
    ImageFileDescription d;
    FileKind kind;
    const CheckResult r = CheckPath(corrupt + "/" + item.first, d, kind);
    const bool refused = !r.Ok() && r.Reason.find(item.second.first) != std::string::npos;
    if (!refused || r.Class != item.second.second)
    {
      std::printf("%s: class %d, reason '%s' (expected '%s', class %d)\n", item.first.c_str(),
        static_cast<int>(r.Class), r.Reason.c_str(), item.second.first.c_str(),
        static_cast<int>(item.second.second));
    }
    CHECK(refused);
    CHECK(r.Class == item.second.second);
  }
  for (const auto& item : accepted)
  {
    ImageFileDescription d;
    FileKind kind;
    const CheckResult r = CheckPath(corrupt + "/" + item.first, d, kind);
    if (!r.Ok())
    {
      std::printf("%s refused: %s\n", item.first.c_str(), r.Reason.c_str());
    }
    CHECK(r.Ok());
    CHECK(kind == item.second);
    if (kind != FileKind::Sisl)
    {
      // All of them declare 3 x 4 x 5 single-component samples.
      CHECK(d.Dimensions[0] == 3 && d.Dimensions[1] == 4 && d.Dimensions[2] == 5);
      CHECK(d.Components == 1);
    }
  }
  for (const auto& name : notImages)
  {
    CHECK(bcc::files::SniffFile(corrupt + "/" + name) == FileKind::Unknown);
  }

  // The Cartesian test volumes (detached headers) are accepted as declared.
  for (const char* name : { "fuel_64x64x64_uint8.nhdr", "neghip_64x64x64_uint8.nhdr" })
  {
    ImageFileDescription d;
    FileKind kind;
    const CheckResult r = CheckPath(data + "/" + name, d, kind);
    CHECK(r.Ok());
    CHECK(kind == FileKind::Nrrd);
    CHECK(d.Dimensions[0] == 64 && d.Dimensions[1] == 64 && d.Dimensions[2] == 64);
    CHECK(d.ScalarType == "uint8" && d.PayloadBytes == 64 * 64 * 64);
  }

  // Valid seeds written here: a MetaImage with a component count, a compressed
  // one, and a VTI with appended raw data; then single-field mutations of them.
  const std::string samples(2 * 3 * 4 * 2, '\x07');
  const std::string mha = temporary + "/bccImageFileChecks_seed.mha";
  const std::string head = "ObjectType = Image\nNDims = 3\nBinaryData = True\nDimSize = 2 3 4\n"
                           "ElementSpacing = 0.5 0.5 0.25\nOffset = 1 2 3\n"
                           "ElementNumberOfChannels = 2\nElementType = MET_UCHAR\n";
  Write(mha, head + "ElementDataFile = LOCAL\n" + samples);
  {
    ImageFileDescription d;
    FileKind kind;
    CHECK(CheckPath(mha, d, kind).Ok());
    CHECK(kind == FileKind::MetaImage && d.Components == 2 && d.Dimensions[2] == 4);
    CHECK(d.Spacing[2] == 0.25 && d.Origin[1] == 2.0);
  }
  {
    // compressed: CompressedDataSize must match, the stream must inflate to the size
    std::string packed(compressBound(samples.size()), '\0');
    uLongf packedSize = static_cast<uLongf>(packed.size());
    compress(reinterpret_cast<Bytef*>(&packed[0]), &packedSize,
      reinterpret_cast<const Bytef*>(samples.data()), samples.size());
    packed.resize(packedSize);
    const std::string zmha = temporary + "/bccImageFileChecks_seed_z.mha";
    Write(zmha, head + "CompressedData = True\nCompressedDataSize = " + std::to_string(packedSize) +
        "\nElementDataFile = LOCAL\n" + packed);
    ImageFileDescription d;
    FileKind kind;
    CHECK(CheckPath(zmha, d, kind).Ok());
    // without a decompressor the check is bounded (this stream could hold the samples)
    CHECK(bcc::files::CheckMetaImageFile(zmha, d).Ok());
    // a stream that inflates to fewer bytes is a premature end
    std::string fewer(packed.size() + 16, '\0');
    uLongf fewerSize = static_cast<uLongf>(fewer.size());
    compress(reinterpret_cast<Bytef*>(&fewer[0]), &fewerSize,
      reinterpret_cast<const Bytef*>(samples.data()), samples.size() - 5);
    fewer.resize(fewerSize);
    Write(zmha, head + "CompressedData = True\nCompressedDataSize = " + std::to_string(fewerSize) +
        "\nElementDataFile = LOCAL\n" + fewer);
    const CheckResult r = CheckPath(zmha, d, kind);
    CHECK(!r.Ok() && r.Class == Failure::PrematureEnd &&
      r.Reason.find("decompresses to 43 bytes") != std::string::npos);
    std::remove(zmha.c_str());
  }
  // mutations of the MetaImage seed, each with its reason
  const std::map<std::string, std::string> mutations = {
    { "DimSize = 2 3 4", "DimSize = 2 -3 4" }, { "ElementSpacing = 0.5 0.5 0.25", "ElementSpacing = 0.5 inf 0.25" },
    { "Offset = 1 2 3", "Offset = 1 2 nan" }, { "ElementNumberOfChannels = 2", "ElementNumberOfChannels = 300" },
    { "ElementType = MET_UCHAR", "ElementType = MET_UCHAR_ARRAY" }, { "NDims = 3", "NDims = 0" },
  };
  const std::map<std::string, std::string> reasons = { { "DimSize = 2 -3 4", "must be >= 1" },
    { "ElementSpacing = 0.5 inf 0.25", "non-finite" }, { "Offset = 1 2 nan", "non-finite" },
    { "ElementNumberOfChannels = 300", "300 components" },
    { "ElementType = MET_UCHAR_ARRAY", "unsupported ElementType" }, { "NDims = 0", "NDims 0" } };
  for (const auto& m : mutations)
  {
    std::string text = head;
    text.replace(text.find(m.first), m.first.size(), m.second);
    Write(mha, text + "ElementDataFile = LOCAL\n" + samples);
    ImageFileDescription d;
    FileKind kind;
    const CheckResult r = CheckPath(mha, d, kind);
    const bool ok = !r.Ok() && r.Reason.find(reasons.at(m.second)) != std::string::npos;
    if (!ok)
    {
      std::printf("mutation '%s': '%s'\n", m.second.c_str(), r.Reason.c_str());
    }
    CHECK(ok);
  }
  // the memory budget comes from VTKBCC_MEMORY_BUDGET
  Write(mha, head + "ElementDataFile = LOCAL\n" + samples);
  setenv("VTKBCC_MEMORY_BUDGET", "40", 1);
  {
    ImageFileDescription d;
    FileKind kind;
    const CheckResult r = CheckPath(mha, d, kind);
    CHECK(!r.Ok() && r.Class == Failure::OverBudget &&
      r.Reason.find("over the memory budget of 40 bytes") != std::string::npos);
  }
  unsetenv("VTKBCC_MEMORY_BUDGET");
  std::remove(mha.c_str());

  // VTI with appended raw data: accepted; a truncation of the appended block is a premature end.
  const std::string vti = temporary + "/bccImageFileChecks_seed.vti";
  const std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" "
                          "byte_order=\"LittleEndian\" header_type=\"UInt32\">\n"
                          "<ImageData WholeExtent=\"0 1 0 2 0 3\" Origin=\"0 0 0\" Spacing=\"1 1 0.5\">\n"
                          "<Piece Extent=\"0 1 0 2 0 3\"><PointData Scalars=\"s\">\n"
                          "<DataArray type=\"Float32\" Name=\"s\" format=\"appended\" offset=\"0\"/>\n"
                          "</PointData></Piece></ImageData>\n<AppendedData encoding=\"raw\">\n_";
  const std::uint32_t nbytes = 24 * 4;
  std::string block(reinterpret_cast<const char*>(&nbytes), 4);
  block += std::string(nbytes, '\0');
  Write(vti, xml + block + "\n</AppendedData>\n</VTKFile>\n");
  {
    ImageFileDescription d;
    FileKind kind;
    const CheckResult r = CheckPath(vti, d, kind);
    if (!r.Ok())
    {
      std::printf("appended vti: %s\n", r.Reason.c_str());
    }
    CHECK(r.Ok() && kind == FileKind::VTI && d.ScalarType == "Float32" && d.Dimensions[2] == 4);
    Write(vti, xml + block.substr(0, 40));
    const CheckResult t = CheckPath(vti, d, kind);
    CHECK(!t.Ok() && t.Class == Failure::PrematureEnd);
    // a piece that leaves samples uncovered
    std::string partial = xml;
    partial.replace(partial.find("<Piece Extent=\"0 1 0 2 0 3\""), 27, "<Piece Extent=\"0 1 0 2 0 2\"");
    Write(vti, partial + block + "\n</AppendedData>\n</VTKFile>\n");
    const CheckResult p = CheckPath(vti, d, kind);
    CHECK(!p.Ok() && p.Reason.find("the pieces cover 18 of the 24 samples") != std::string::npos);
  }
  std::remove(vti.c_str());

  // Sniffing goes by content, not by name.
  CHECK(bcc::files::SniffFile(corrupt + "/sisl_named_bcc_ok.bcc") == FileKind::Sisl);
  CHECK(bcc::files::SniffFile(data + "/fuel_64x64x64_uint8.raw") == FileKind::Unknown);
  CHECK(bcc::files::SniffFile(data + "/no_such_file.vti") == FileKind::Unknown);
  {
    ImageFileDescription d;
    const CheckResult r = bcc::files::CheckVTIFile(data + "/no_such_file.vti", d);
    CHECK(!r.Ok() && r.Class == Failure::CannotOpen);
  }

  std::printf("%d failure(s)\n", Failures);
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
