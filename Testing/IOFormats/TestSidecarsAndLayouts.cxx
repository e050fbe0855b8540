// VTK-free tests of the sidecar parser (sidecars and read options, one rule set), the
// BCCCartesianGrid record it carries, and the raw and sisl layouts (IO/Formats).
#include "../Core/bccCoreTest.h"
#include "bccRawFormat.h"
#include "bccSidecar.h"
#include "bccSislFormat.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace
{
void WriteText(const std::string& path, const std::string& text)
{
  std::ofstream(path, std::ios::binary) << text;
}

bool Has(const std::string& text, const char* part)
{
  return text.find(part) != std::string::npos;
}
}

int main(int argc, char* argv[])
{
  const std::filesystem::path dir =
    std::filesystem::path(argc > 1 ? argv[1] : ".") / "IOFormatsSidecars";
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "v.sisl").string();
  WriteText(file, std::string(32, '\0'));
  std::remove((file + ".json").c_str());
  using namespace bcc::sidecar;
  Sidecar s;
  std::string error;

  // No sidecar, no options: nothing to apply.
  CHECK(!Read(file, s, error) && error.empty());

  // Format() writes what Read() reads back, the Cartesian grid record included.
  Sidecar written;
  written.Format = SislFormat;
  written.ScalarType = "uint8";
  written.HasSpacing = written.HasOrigin = true;
  written.Spacing[2] = 0.25;
  written.Origin[0] = -3.5;
  written.ArrayName = "density \"q\"";
  written.FileSize = 32;
  written.CartesianGrid.assign(CartesianGridValues, 2.0);
  written.CartesianGrid[0] = 1.0;
  WriteText(file + ".json", Format(written));
  CHECK(Read(file, s, error) && error.empty());
  CHECK(s.Format == SislFormat && s.ScalarType == "uint8" && s.Spacing[2] == 0.25);
  CHECK(s.Origin[0] == -3.5 && s.ArrayName == "density \"q\"" && s.FileSize == 32);
  CHECK(s.CartesianGrid == written.CartesianGrid);

  // Read options replace the sidecar's keys (through the same validation) ...
  CHECK(Read(file, s, error, "{\"spacing\": [2, 2, 1], \"scalar_type\": \"float\"}", SislFormat));
  CHECK(error.empty() && s.Spacing[0] == 2.0 && s.ScalarType == "float32" && s.FileSize == 32);
  // ... and are as strict: unknown keys, strings for numbers, nulls.
  CHECK(!Read(file, s, error, "{\"dims\": [1, 2, 3]}", SislFormat));
  CHECK(Has(error, "read options: unknown .sisl option(s) dims"));
  CHECK(!Read(file, s, error, "{\"spacing\": [\"6\", \"5\", \"4\"]}", SislFormat));
  CHECK(Has(error, "read options:") && Has(error, "spacing must be a finite number"));
  CHECK(!Read(file, s, error, "{\"origin\": null}", SislFormat) && Has(error, "must not be null"));
  CHECK(!Read(file, s, error, "[1]", SislFormat) && Has(error, "read options"));

  // Without a sidecar, options describe the file as a raw sidecar would.
  std::remove((file + ".json").c_str());
  CHECK(!Read(file, s, error, "{\"spacing\": [1, 1, 1]}", RawFormat));
  CHECK(Has(error, "a .raw file needs dims and scalar_type"));
  CHECK(Read(file, s, error, "{\"dims\": [4, 2, 2], \"scalar_type\": \"uint16\"}", RawFormat));
  CHECK(error.empty() && s.Format == RawFormat && s.Dimensions[0] == 4 && s.FileSize == -1);

  // The sidecar itself is strict: version exactly the integer 1, the record 22 finite
  // numbers with its version first, no record on a Cartesian raw file.
  const std::string head = "{\"format\": \"vtkbcc-sisl\", ";
  for (const char* bad : { "\"version\": 1.0", "\"version\": \"1\"", "\"version\": null",
         "\"version\": 1, \"cartesian_grid\": [1, 2]",
         "\"version\": 1, \"cartesian_grid\": [2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, "
         "0, 0, 0, 0, 0, 0]" })
  {
    WriteText(file + ".json", head + bad + "}");
    CHECK(!Read(file, s, error) && Has(error, "sidecar "));
  }
  WriteText(file + ".json",
    "{\"format\": \"vtkbcc-raw\", \"version\": 1, \"lattice\": \"cc\", \"dims\": [1, 1, 1], "
    "\"scalar_type\": \"uint8\", \"cartesian_grid\": [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, "
    "0, 0, 0, 0, 0, 0, 0, 0, 0]}");
  CHECK(!Read(file, s, error) && Has(error, "a Cartesian raw file has none"));
  std::remove((file + ".json").c_str());

  // Raw layout: cosets store the even planes first.
  using bcc::io::RawLayout;
  CHECK(bcc::io::RawFilePlane(3, 5, RawLayout::InterleavedPlanes) == 3);
  CHECK(bcc::io::RawFilePlane(0, 5, RawLayout::SeparateCosets) == 0);
  CHECK(bcc::io::RawFilePlane(4, 5, RawLayout::SeparateCosets) == 2);
  CHECK(bcc::io::RawFilePlane(1, 5, RawLayout::SeparateCosets) == 3);

  // sisl header: written, parsed back, in both byte orders; a bad signature refused.
  for (auto order : { bcc::io::ByteOrder::Little, bcc::io::ByteOrder::Big })
  {
    const std::uint64_t dims[3] = { 5, 4, 7 };
    bcc::io::SislHeader h, back;
    CHECK(bcc::io::MakeSislHeader(dims, order, h).empty());
    unsigned char bytes[bcc::io::SislHeaderSize];
    bcc::io::EncodeSislHeader(h, bytes);
    CHECK(bcc::io::ParseSislHeader(bytes, sizeof(bytes), back).empty());
    CHECK(back.Order == order);
    for (int a = 0; a < 3; ++a)
    {
      CHECK(back.ArrayDimensions[a] == dims[a]);
    }
    bytes[0] ^= 0xFF;
    CHECK(!bcc::io::ParseSislHeader(bytes, sizeof(bytes), back).empty());
  }
  std::printf("%d failure(s)\n", Failures);
  return Failures ? EXIT_FAILURE : EXIT_SUCCESS;
}
