/**
 * bccImageFileChecks.h: VTK-free content sniffing and strict pre-checks of the
 * image files the suite hands to stock VTK readers (NRRD .nrrd/.nhdr,
 * MetaImage .mha/.mhd, VTK XML image data .vti).
 *
 * The one implementation of these rules: vtkBCCImageFileReader runs them for
 * C++, ParaView and Python (vtkbcc.io.read) alike. A file is refused before
 * any reader allocates or parses it when
 *  - its header holds NUL or non-ASCII bytes, over-long lines or headers,
 *    repeated or unknown fields, DOCTYPE/ENTITY declarations (XML);
 *  - it declares dimension counts outside 1-3 (NRRD 4 only with a component
 *    first axis declared by `kinds`), sizes < 1 or > 2^31-1, 1-256
 *    components, unknown, block, string or ID scalar types;
 *  - spacing is NaN, infinite, zero or negative, origin or directions are not
 *    finite, or the bounds overflow;
 *  - VTI extents are inverted, past 2^31, outside the whole extent, or the
 *    pieces do not cover the whole extent;
 *  - the payload is shorter or longer than declared (compressed payloads are
 *    decompressed through the caller's Inflater, reading at most the declared
 *    size + 1 byte; without one, a deflate stream is only bounded: it cannot
 *    hold more than 1032 bytes per compressed byte);
 *  - the decoded size is over the memory budget (VTKBCC_MEMORY_BUDGET bytes,
 *    default 4 GiB).
 * Every check returns a CheckResult: empty Reason on success, otherwise the
 * reason and its class (Failure), which a VTK reader maps to vtkErrorCode.
 */
#ifndef bccImageFileChecks_h
#define bccImageFileChecks_h

#include "bccFileFormats.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <sys/stat.h>

namespace bcc
{
namespace files
{

/** Formats named by content. */
enum class FileKind : int
{
  Unknown = 0,
  Sisl,
  Nrrd,
  MetaImage,
  VTI
};

/** The class of a refusal (a VTK reader turns it into a vtkErrorCode). */
enum class Failure : int
{
  None = 0,
  CannotOpen,   // missing or unreadable file (or data file)
  FileFormat,   // a header that is malformed, unsupported or lies
  PrematureEnd, // a payload shorter than declared, a truncated stream
  OverBudget    // a decoded size over the memory budget
};

/** Compression of a payload. */
enum class Compression : int
{
  None = 0,
  Gzip, // gzip container (NRRD "encoding: gzip")
  Zlib, // zlib stream (MetaImage, vtkZLibDataCompressor)
  Lzma, // xz container (vtkLZMADataCompressor)
  Lz4   // not decompressed (sizes are checked from the block header)
};

/**
 * Decompresses `n` bytes at `data` with `method`, producing at most
 * `limit` bytes, and stores how many it produced in `produced`; returns an
 * empty string, "truncated" when the stream does not end before its input
 * does (and fewer than `limit` bytes came out), or another reason when the
 * stream is corrupt or bytes follow its end (a payload is exactly one stream:
 * a second gzip member or trailing data is refused). Supplied by the caller (the VTK reader uses VTK's zlib
 * and lzma); the core itself has no decompressor.
 */
using Inflater = std::function<std::string(Compression method, const unsigned char* data,
  std::size_t n, std::uint64_t limit, std::uint64_t& produced)>;

/** What a header declares, for the reader to compare its output with. */
struct ImageFileDescription
{
  FileKind Kind = FileKind::Unknown;
  int Dimensions[3] = { 1, 1, 1 };
  int Components = 1;
  std::string ScalarType; // int8, uint8, ..., int64, uint64, float32, float64
  double Spacing[3] = { 1.0, 1.0, 1.0 };
  double Origin[3] = { 0.0, 0.0, 0.0 };
  int WholeExtent[6] = { 0, 0, 0, 0, 0, 0 };
  // Where the samples are (NRRD and MetaImage).
  std::string DataFile;
  std::uint64_t DataOffset = 0;
  std::uint64_t PayloadBytes = 0;
  Compression PayloadCompression = Compression::None;
  bool BigEndian = false;
  // Names of the field-data arrays (VTI), e.g. the lattice description's.
  std::vector<std::string> FieldArrayNames;
};

/** The outcome of a check: an empty Reason is success. */
struct CheckResult
{
  Failure Class = Failure::None;
  std::string Reason;
  bool Ok() const { return this->Class == Failure::None; }
};

constexpr int MaxComponents = 256;
constexpr std::uint64_t MaxHeader = 1u << 20;    // bytes of a NRRD / MetaImage header
constexpr std::uint64_t MaxLine = 1u << 16;      // bytes of one header line
constexpr std::uint64_t MaxXMLHeader = 64u << 20; // bytes of a VTI file before its appended data
constexpr std::int64_t MaxExtent = 2147483647;   // 2^31 - 1
constexpr double MaxDeflateRatio = 1032.0;       // most bytes one deflate byte can expand to

/** Largest decoded volume (bytes) a read may allocate: VTKBCC_MEMORY_BUDGET or 4 GiB. */
inline std::uint64_t MemoryBudget()
{
  const char* text = std::getenv("VTKBCC_MEMORY_BUDGET");
  if (text && *text)
  {
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(text, &end, 10);
    if (errno == 0 && end && *end == '\0' && value > 0)
    {
      return static_cast<std::uint64_t>(value);
    }
  }
  return std::uint64_t(4) << 30;
}

namespace detail
{
/** Thrown inside the checks; caught by the public functions. */
struct Refusal
{
  Failure Class;
  std::string Reason;
};

[[noreturn]] inline void Fail(const std::string& reason, Failure c = Failure::FileFormat)
{
  throw Refusal{ c, reason };
}

inline std::string Trim(const std::string& s)
{
  const char* ws = " \t\r\n\f\v";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string::npos)
  {
    return "";
  }
  const auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

inline std::string Lower(std::string s)
{
  for (char& c : s)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

inline std::vector<std::string> Split(const std::string& s)
{
  std::vector<std::string> out;
  std::istringstream in(s);
  std::string word;
  while (in >> word)
  {
    out.push_back(word);
  }
  return out;
}

inline std::string Join(const std::vector<std::string>& v, const char* sep = " ")
{
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    out += (i ? sep : "") + v[i];
  }
  return out;
}

template <typename T>
std::string JoinNumbers(const std::vector<T>& v, const char* sep = " ")
{
  std::ostringstream out;
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    out << (i ? sep : "") << v[i];
  }
  return out.str();
}

/** A whole-string integer (as Python's int(): surrounding blanks, a sign). */
inline std::int64_t Integer(const std::string& field, const std::string& text)
{
  const std::string t = Trim(text);
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(t.c_str(), &end, 10);
  if (t.empty() || !end || *end != '\0')
  {
    Fail(field + ": '" + text + "' is not a number");
  }
  if (errno == ERANGE)
  {
    // A number, but past 64 bits: the range checks below refuse it.
    return t[0] == '-' ? std::numeric_limits<std::int64_t>::min()
                       : std::numeric_limits<std::int64_t>::max();
  }
  return value;
}

/** A whole-string real number (nan and inf are numbers; the callers check finiteness). */
inline double Real(const std::string& field, const std::string& text)
{
  const std::string t = Trim(text);
  if (t.size() > 1 && (t[1] == 'x' || t[1] == 'X' || (t.size() > 2 && (t[2] == 'x' || t[2] == 'X'))))
  {
    Fail(field + ": '" + text + "' is not a number"); // no hexadecimal floats
  }
  char* end = nullptr;
  const double value = std::strtod(t.c_str(), &end);
  if (t.empty() || !end || *end != '\0')
  {
    Fail(field + ": '" + text + "' is not a number");
  }
  return value;
}

inline std::vector<double> Reals(const std::string& field, const std::string& text)
{
  std::vector<double> out;
  for (const auto& w : Split(text))
  {
    out.push_back(Real(field, w));
  }
  return out;
}

inline std::string Format(double v)
{
  if (std::isnan(v))
  {
    return "nan";
  }
  if (std::isinf(v))
  {
    return v > 0 ? "inf" : "-inf";
  }
  std::ostringstream out;
  out << v;
  return out.str();
}

inline std::string FormatAll(const std::vector<double>& v)
{
  std::vector<std::string> words;
  for (double x : v)
  {
    words.push_back(Format(x));
  }
  return Join(words);
}

inline const std::vector<double>& Finite(const std::string& field, const std::vector<double>& v)
{
  for (double x : v)
  {
    if (!std::isfinite(x))
    {
      Fail(field + " holds a non-finite number (" + FormatAll(v) + ")");
    }
  }
  return v;
}

inline const std::vector<double>& PositiveSpacing(
  const std::string& field, const std::vector<double>& v)
{
  Finite(field, v);
  for (double x : v)
  {
    if (!(x > 0.0))
    {
      Fail(field + " must be positive, got " + FormatAll(v));
    }
  }
  return v;
}

/** Checks sizes and components; the decoded byte count. */
inline std::uint64_t CheckDims(const std::string& field, const std::vector<std::int64_t>& dims,
  int elementSize, std::int64_t components)
{
  for (auto n : dims)
  {
    if (n < 1)
    {
      Fail(field + " must be >= 1, got " + JoinNumbers(dims));
    }
    if (n > MaxExtent)
    {
      Fail(field + " " + std::to_string(n) + " is past 2^31");
    }
  }
  if (components < 1 || components > MaxComponents)
  {
    Fail(std::to_string(components) + " components (allowed 1-" + std::to_string(MaxComponents) +
      ")");
  }
  // Products of values < 2^31 in long double: exact enough to compare with the budget.
  long double total = static_cast<long double>(elementSize) * components;
  for (auto n : dims)
  {
    total *= static_cast<long double>(n);
  }
  const std::uint64_t budget = MemoryBudget();
  if (total > static_cast<long double>(budget))
  {
    std::ostringstream out;
    out << JoinNumbers(dims, "x") << " x " << components << " components x " << elementSize
        << " bytes = " << std::fixed << std::setprecision(0) << total
        << " bytes is over the memory budget of " << budget << " bytes (VTKBCC_MEMORY_BUDGET)";
    Fail(out.str(), Failure::OverBudget);
  }
  return static_cast<std::uint64_t>(total);
}

inline std::uint64_t FileSize(const std::string& path)
{
  const std::string why = bcc::io::IrregularFileReason(path);
  if (!why.empty())
  {
    Fail(path + ": " + why, Failure::CannotOpen);
  }
  struct stat info;
  if (::stat(path.c_str(), &info) != 0)
  {
    Fail(std::string(std::strerror(errno)), Failure::CannotOpen);
  }
  return static_cast<std::uint64_t>(info.st_size);
}

inline std::string ReadBytes(const std::string& path, std::uint64_t offset, std::uint64_t count)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    Fail("cannot open " + path, Failure::CannotOpen);
  }
  in.seekg(static_cast<std::streamoff>(offset));
  std::string data;
  data.resize(static_cast<std::size_t>(count));
  in.read(&data[0], static_cast<std::streamsize>(count));
  data.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return data;
}

inline std::string DirectoryOf(const std::string& path)
{
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

inline std::string DataFile(const std::string& path, const std::string& name)
{
  if (name.empty() || name.find('%') != std::string::npos || Lower(name) == "list" ||
    Trim(name).find(' ') != std::string::npos)
  {
    Fail("data file '" + name + "' is not supported (one file name only)");
  }
  const std::string target = name[0] == '/' ? name : DirectoryOf(path) + "/" + name;
  bool missing = false;
  const std::string why = bcc::io::IrregularFileReason(target, &missing);
  if (missing)
  {
    Fail("its data file " + target + " does not exist", Failure::CannotOpen);
  }
  if (!why.empty())
  {
    Fail("its data file " + target + " cannot be read: " + why, Failure::CannotOpen);
  }
  return target;
}

/** Decompressed size of `data`, at most expected + 1 (bounded without an inflater). */
inline std::uint64_t DecompressedSize(std::string_view data, std::uint64_t expected,
  Compression method, const Inflater* inflater, const char* methodName)
{
  if (!inflater || !*inflater)
  {
    // Bounded only: a deflate stream cannot produce more than ~1032 bytes per byte.
    if (method != Compression::Lzma &&
      static_cast<long double>(data.size()) * MaxDeflateRatio < static_cast<long double>(expected))
    {
      Fail(std::string("the ") + methodName + " payload is truncated (" +
          std::to_string(data.size()) + " compressed bytes cannot hold " +
          std::to_string(expected) + ")",
        Failure::PrematureEnd);
    }
    return expected;
  }
  std::uint64_t produced = 0;
  const std::string error = (*inflater)(method,
    reinterpret_cast<const unsigned char*>(data.data()), data.size(), expected + 1, produced);
  if (error == "truncated")
  {
    if (produced <= expected)
    {
      Fail(std::string("the ") + methodName + " payload is truncated (its stream does not end)",
        Failure::PrematureEnd);
    }
  }
  else if (!error.empty())
  {
    Fail(std::string("the ") + methodName + " payload is corrupt (" + error + ")");
  }
  return produced;
}

inline const char* CompressionName(Compression c)
{
  switch (c)
  {
    case Compression::Gzip:
      return "gzip";
    case Compression::Zlib:
      return "zlib";
    case Compression::Lzma:
      return "lzma";
    case Compression::Lz4:
      return "lz4";
    default:
      return "raw";
  }
}

/** The payload from `offset` of `source` must be (or decompress to) exactly `expected` bytes. */
inline void CheckPayload(const std::string& source, std::uint64_t offset, std::uint64_t expected,
  Compression compression, const Inflater* inflater)
{
  const std::uint64_t size = FileSize(source);
  const std::int64_t available = static_cast<std::int64_t>(size) - static_cast<std::int64_t>(offset);
  if (compression == Compression::None)
  {
    if (available < static_cast<std::int64_t>(expected))
    {
      Fail("the payload is shorter than declared: " + std::to_string(std::max<std::int64_t>(available, 0)) +
          " bytes, " + std::to_string(expected) + " expected",
        Failure::PrematureEnd);
    }
    if (available > static_cast<std::int64_t>(expected))
    {
      Fail("the payload is longer than declared: " + std::to_string(available) + " bytes, " +
        std::to_string(expected) + " expected");
    }
    return;
  }
  if (available <= 0)
  {
    Fail("the compressed payload is empty", Failure::PrematureEnd);
  }
  const std::string data = ReadBytes(source, offset, static_cast<std::uint64_t>(available));
  const std::uint64_t got =
    DecompressedSize(data, expected, compression, inflater, CompressionName(compression));
  if (got != expected)
  {
    Fail("the payload decompresses to " +
        (got > expected ? "more than " + std::to_string(expected) : std::to_string(got)) +
        " bytes, " + std::to_string(expected) + " declared",
      got < expected ? Failure::PrematureEnd : Failure::FileFormat);
  }
}

/** Header lines of a text format up to the line `stop` says ends it; sets the data offset. */
inline std::vector<std::string> ReadTextHeader(const std::string& path,
  const std::function<bool(const std::string&)>& stop, std::uint64_t& dataOffset)
{
  FileSize(path);
  const std::string blob = ReadBytes(path, 0, MaxHeader + 1);
  std::vector<std::string> lines;
  std::size_t offset = 0;
  while (true)
  {
    const std::size_t end = blob.find('\n', offset);
    std::string line;
    if (end == std::string::npos)
    {
      if (blob.size() > MaxHeader)
      {
        Fail("the header is longer than " + std::to_string(MaxHeader) + " bytes");
      }
      line = blob.substr(offset);
      offset = blob.size();
    }
    else
    {
      line = blob.substr(offset, end - offset);
      offset = end + 1;
    }
    if (line.size() > MaxLine)
    {
      Fail("a header line is longer than " + std::to_string(MaxLine) + " bytes");
    }
    if (line.find('\0') != std::string::npos)
    {
      Fail("the header holds a NUL byte (line " + std::to_string(lines.size() + 1) + ")");
    }
    for (unsigned char c : line)
    {
      if (c >= 0x80)
      {
        Fail("the header holds non-ASCII bytes (line " + std::to_string(lines.size() + 1) + ")");
      }
    }
    while (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    lines.push_back(line);
    if (stop(line) || end == std::string::npos)
    {
      dataOffset = offset;
      return lines;
    }
  }
}

template <typename Function>
CheckResult Guarded(ImageFileDescription& description, Function&& check)
{
  CheckResult result;
  try
  {
    check(description);
  }
  catch (const Refusal& refusal)
  {
    result.Class = refusal.Class;
    result.Reason = refusal.Reason;
  }
  catch (const std::bad_alloc&)
  {
    result.Class = Failure::OverBudget;
    result.Reason = "the header cannot be checked (out of memory)";
  }
  catch (const std::exception& error)
  {
    result.Class = Failure::FileFormat;
    result.Reason = std::string("the header cannot be checked (") + error.what() + ")";
  }
  return result;
}

inline bool StartsWith(const std::string& s, const char* prefix)
{
  return s.compare(0, std::strlen(prefix), prefix) == 0;
}
} // namespace detail

//------------------------------------------------------------------------------
/** The format a file's content says (sisl magic, NRRD magic, MetaImage key, VTK XML image). */
inline FileKind SniffFile(const std::string& path)
{
  if (!bcc::io::IrregularFileReason(path).empty())
  {
    return FileKind::Unknown; // never open a FIFO or a device (it may block or never end)
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return FileKind::Unknown;
  }
  char buffer[512];
  in.read(buffer, sizeof(buffer));
  const std::string head(buffer, static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  if (head.compare(0, 4, "BBCC") == 0 || head.compare(0, 4, "CCBB") == 0)
  {
    return FileKind::Sisl;
  }
  if (head.compare(0, 7, "NRRD000") == 0)
  {
    return FileKind::Nrrd;
  }
  std::size_t start = 0;
  while (start < head.size() &&
    (std::strchr(" \t\r\n", head[start]) || static_cast<unsigned char>(head[start]) == 0xef ||
      static_cast<unsigned char>(head[start]) == 0xbb || static_cast<unsigned char>(head[start]) == 0xbf))
  {
    ++start;
  }
  const std::string stripped = head.substr(start);
  if (detail::StartsWith(stripped, "<?xml") || detail::StartsWith(stripped, "<VTKFile"))
  {
    const auto tag = head.find("<VTKFile");
    if (tag == std::string::npos)
    {
      return FileKind::VTI; // the check decides
    }
    const auto close = head.find('>', tag);
    const std::string element = head.substr(tag, close == std::string::npos ? std::string::npos : close - tag);
    const auto type = element.find("type");
    if (type != std::string::npos)
    {
      std::size_t p = type + 4;
      while (p < element.size() && std::isspace(static_cast<unsigned char>(element[p])))
      {
        ++p;
      }
      if (p < element.size() && element[p] == '=')
      {
        ++p;
        while (p < element.size() && std::isspace(static_cast<unsigned char>(element[p])))
        {
          ++p;
        }
        if (element.compare(p, 11, "\"ImageData\"") == 0)
        {
          return FileKind::VTI;
        }
      }
    }
    return FileKind::Unknown;
  }
  const std::string first = detail::Lower(detail::Trim(stripped.substr(0, stripped.find('\n'))));
  static const char* keys[] = { "objecttype", "ndims", "dimsize", "elementtype", "elementdatafile",
    "comment", "objectsubtype", "transformtype", "binarydata" };
  for (const char* key : keys)
  {
    if (detail::StartsWith(first, key))
    {
      const std::string rest = detail::Trim(first.substr(std::strlen(key)));
      if (!rest.empty() && rest[0] == '=')
      {
        return FileKind::MetaImage;
      }
    }
  }
  return FileKind::Unknown;
}

//------------------------------------------------------------------------------
// NRRD
namespace detail
{
inline bool NrrdType(const std::string& name, int& size, std::string& kind)
{
  static const std::map<std::string, std::pair<int, const char*>> types = {
    { "signed char", { 1, "int8" } }, { "int8", { 1, "int8" } }, { "int8_t", { 1, "int8" } },
    { "uchar", { 1, "uint8" } }, { "unsigned char", { 1, "uint8" } }, { "uint8", { 1, "uint8" } },
    { "uint8_t", { 1, "uint8" } }, { "short", { 2, "int16" } }, { "short int", { 2, "int16" } },
    { "signed short", { 2, "int16" } }, { "signed short int", { 2, "int16" } },
    { "int16", { 2, "int16" } }, { "int16_t", { 2, "int16" } }, { "ushort", { 2, "uint16" } },
    { "unsigned short", { 2, "uint16" } }, { "unsigned short int", { 2, "uint16" } },
    { "uint16", { 2, "uint16" } }, { "uint16_t", { 2, "uint16" } }, { "int", { 4, "int32" } },
    { "signed int", { 4, "int32" } }, { "int32", { 4, "int32" } }, { "int32_t", { 4, "int32" } },
    { "uint", { 4, "uint32" } }, { "unsigned int", { 4, "uint32" } }, { "uint32", { 4, "uint32" } },
    { "uint32_t", { 4, "uint32" } }, { "longlong", { 8, "int64" } }, { "long long", { 8, "int64" } },
    { "long long int", { 8, "int64" } }, { "signed long long", { 8, "int64" } },
    { "signed long long int", { 8, "int64" } }, { "int64", { 8, "int64" } },
    { "int64_t", { 8, "int64" } }, { "ulonglong", { 8, "uint64" } },
    { "unsigned long long", { 8, "uint64" } }, { "unsigned long long int", { 8, "uint64" } },
    { "uint64", { 8, "uint64" } }, { "uint64_t", { 8, "uint64" } }, { "float", { 4, "float32" } },
    { "double", { 8, "float64" } }
  };
  const auto it = types.find(name);
  if (it == types.end())
  {
    return false;
  }
  size = it->second.first;
  kind = it->second.second;
  return true;
}

inline bool NrrdComponentKind(const std::string& kind)
{
  static const std::set<std::string> kinds = { "vector", "covariant-vector", "normal", "list",
    "point", "stub", "scalar", "2-vector", "3-color", "rgb-color", "hsv-color", "xyz-color",
    "4-color", "rgba-color", "3-vector", "3-gradient", "3-normal", "4-vector", "quaternion",
    "2d-symmetric-matrix", "2d-masked-symmetric-matrix", "2d-matrix", "2d-masked-matrix",
    "3d-symmetric-matrix", "3d-masked-symmetric-matrix", "3d-matrix", "3d-masked-matrix",
    "complex" };
  return kinds.count(Lower(kind)) > 0;
}

/** A NRRD vector "(a,b,c)"; false for "none". */
inline bool NrrdVector(const std::string& field, const std::string& text, std::vector<double>& out)
{
  const std::string t = Trim(text);
  if (t == "none")
  {
    return false;
  }
  if (t.size() < 2 || t.front() != '(' || t.back() != ')' ||
    t.find_first_of("()", 1) != t.size() - 1)
  {
    Fail(field + ": '" + t + "' is not a vector");
  }
  out.clear();
  std::string inner = t.substr(1, t.size() - 2);
  std::size_t start = 0;
  while (true)
  {
    const auto comma = inner.find(',', start);
    out.push_back(Real(field, inner.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos)
    {
      break;
    }
    start = comma + 1;
  }
  Finite(field, out);
  return true;
}

inline void CheckNrrd(const std::string& path, const Inflater* inflater, ImageFileDescription& d)
{
  std::uint64_t dataOffset = 0;
  const auto lines = ReadTextHeader(path, [](const std::string& t) { return t.empty(); }, dataOffset);
  const std::string& magic = lines[0];
  if (!(magic.size() == 8 && StartsWith(magic, "NRRD000") && magic[7] >= '1' && magic[7] <= '5'))
  {
    Fail("not a NRRD file (magic '" + magic.substr(0, 16) + "')");
  }
  std::map<std::string, std::string> fields;
  for (std::size_t n = 1; n < lines.size(); ++n)
  {
    const std::string& line = lines[n];
    if (line.empty() || line[0] == '#' || line.find(":=") != std::string::npos)
    {
      continue;
    }
    const auto colon = line.find(": ");
    if (colon == std::string::npos)
    {
      Fail("line " + std::to_string(n + 1) + " is not 'field: value'");
    }
    const std::string key = Lower(Trim(line.substr(0, colon)));
    if (fields.count(key))
    {
      Fail("field '" + key + "' is given twice");
    }
    fields[key] = Trim(line.substr(colon + 2));
  }
  const bool attached = !fields.count("data file") && !fields.count("datafile");
  if (attached && !lines.back().empty())
  {
    Fail("the header does not end with an empty line before the data");
  }
  for (const char* required : { "type", "dimension", "sizes", "encoding" })
  {
    if (!fields.count(required))
    {
      Fail(std::string("the header has no '") + required + "' field");
    }
  }
  int elementSize = 0;
  if (!NrrdType(Lower(fields["type"]), elementSize, d.ScalarType))
  {
    Fail("unsupported type '" + fields["type"] + "'");
  }
  const std::int64_t dimension = Integer("dimension", fields["dimension"]);
  if (dimension < 1 || dimension > 4)
  {
    Fail("dimension " + std::to_string(dimension) + " (allowed 1-3, or 4 with components first)");
  }
  std::vector<std::int64_t> sizes;
  for (const auto& w : Split(fields["sizes"]))
  {
    sizes.push_back(Integer("sizes", w));
  }
  if (static_cast<std::int64_t>(sizes.size()) != dimension)
  {
    Fail("sizes has " + std::to_string(sizes.size()) + " values for dimension " +
      std::to_string(dimension));
  }
  const auto kinds = Split(fields.count("kinds") ? fields["kinds"] : "");
  if (!kinds.empty() && static_cast<std::int64_t>(kinds.size()) != dimension)
  {
    Fail("kinds has " + std::to_string(kinds.size()) + " values for dimension " +
      std::to_string(dimension));
  }
  bool componentAxis = false;
  if (dimension == 4)
  {
    if (kinds.empty() || !NrrdComponentKind(kinds[0]))
    {
      Fail("a 4-dimensional NRRD needs a first axis of a component kind (kinds: vector ... domain "
           "domain domain)");
    }
    componentAxis = true;
  }
  else if (!kinds.empty() && NrrdComponentKind(kinds[0]) && dimension > 1)
  {
    componentAxis = true;
  }
  for (std::size_t i = 0; i < kinds.size(); ++i)
  {
    if (i > 0 || !componentAxis)
    {
      const std::string k = Lower(kinds[i]);
      if (k != "domain" && k != "space" && k != "time" && k != "???" && k != "none")
      {
        Fail("axis " + std::to_string(i) + " has the non-spatial kind '" + kinds[i] + "'");
      }
    }
  }
  if (componentAxis)
  {
    // Kinds with a fixed length (NRRD format definition, teem.sourceforge.net/nrrd/format.html,
    // "kinds"): the axis must have that many samples.
    static const std::map<std::string, std::int64_t> lengths = { { "stub", 1 }, { "scalar", 1 },
      { "complex", 2 }, { "2-vector", 2 }, { "3-color", 3 }, { "rgb-color", 3 },
      { "hsv-color", 3 }, { "xyz-color", 3 }, { "4-color", 4 }, { "rgba-color", 4 },
      { "3-vector", 3 }, { "3-gradient", 3 }, { "3-normal", 3 }, { "4-vector", 4 },
      { "quaternion", 4 }, { "2d-symmetric-matrix", 3 }, { "2d-masked-symmetric-matrix", 4 },
      { "2d-matrix", 4 }, { "2d-masked-matrix", 5 }, { "3d-symmetric-matrix", 6 },
      { "3d-masked-symmetric-matrix", 7 }, { "3d-matrix", 9 }, { "3d-masked-matrix", 10 } };
    const auto fixed = lengths.find(Lower(kinds[0]));
    if (fixed != lengths.end() && sizes[0] != fixed->second)
    {
      Fail("axis 0 of kind '" + kinds[0] + "' has " + std::to_string(sizes[0]) + " samples, the kind has " +
        std::to_string(fixed->second));
    }
  }
  const std::int64_t components = componentAxis ? sizes[0] : 1;
  const std::vector<std::int64_t> dims(sizes.begin() + (componentAxis ? 1 : 0), sizes.end());
  const std::uint64_t expected = CheckDims("sizes", dims, elementSize, components);
  const std::string encoding = Lower(fields["encoding"]);
  Compression compression = Compression::None;
  if (encoding == "gzip" || encoding == "gz")
  {
    compression = Compression::Gzip;
  }
  else if (encoding != "raw")
  {
    Fail("unsupported encoding '" + fields["encoding"] + "' (raw or gzip)");
  }
  const std::string endian = Lower(fields.count("endian") ? fields["endian"] : "");
  if (elementSize > 1 && endian != "little" && endian != "big")
  {
    Fail("a " + std::to_string(elementSize) + "-byte type needs 'endian: little' or 'endian: big'");
  }
  for (const char* key : { "line skip", "lineskip" })
  {
    if (fields.count(key) && Integer(key, fields[key]) != 0)
    {
      Fail("line skip is not supported");
    }
  }
  std::int64_t skip = 0;
  for (const char* key : { "byte skip", "byteskip" })
  {
    if (fields.count(key))
    {
      skip = Integer(key, fields[key]);
      if (skip < 0)
      {
        Fail("byte skip " + std::to_string(skip) + " is not supported (>= 0 only)");
      }
    }
  }
  const std::size_t spatial = static_cast<std::size_t>(dimension - (componentAxis ? 1 : 0));
  std::vector<double> spacing(spatial, 1.0);
  if (fields.count("spacings"))
  {
    auto values = Reals("spacings", fields["spacings"]);
    if (static_cast<std::int64_t>(values.size()) != dimension)
    {
      Fail("spacings has " + std::to_string(values.size()) + " values for dimension " +
        std::to_string(dimension));
    }
    spacing.assign(values.begin() + (componentAxis ? 1 : 0), values.end());
    PositiveSpacing("spacings", spacing);
  }
  if (fields.count("space directions"))
  {
    // The vectors "(...)" and the words "none", in order.
    const std::string& text = fields["space directions"];
    std::vector<std::string> vectors;
    for (std::size_t p = 0; p < text.size();)
    {
      if (text[p] == '(')
      {
        const auto close = text.find(')', p);
        if (close == std::string::npos)
        {
          break;
        }
        vectors.push_back(text.substr(p, close - p + 1));
        p = close + 1;
      }
      else if (text.compare(p, 4, "none") == 0)
      {
        vectors.push_back("none");
        p += 4;
      }
      else
      {
        ++p;
      }
    }
    if (static_cast<std::int64_t>(vectors.size()) != dimension)
    {
      Fail("space directions has " + std::to_string(vectors.size()) + " vectors for dimension " +
        std::to_string(dimension));
    }
    std::vector<double> norms;
    for (std::size_t i = 0; i < vectors.size(); ++i)
    {
      std::vector<double> vector;
      if (!NrrdVector("space directions", vectors[i], vector))
      {
        if (!(componentAxis && i == 0))
        {
          Fail("space direction " + std::to_string(i) + " is 'none' on a spatial axis");
        }
        continue;
      }
      double norm = 0.0;
      for (double v : vector)
      {
        norm += v * v;
      }
      norm = std::sqrt(norm);
      if (!(norm > 0.0) || !std::isfinite(norm))
      {
        Fail("space direction " + std::to_string(i) + " has length " + Format(norm));
      }
      const std::size_t axis = norms.size();
      bool aligned = vector.size() == spatial;
      for (std::size_t j = 0; aligned && j < vector.size(); ++j)
      {
        aligned = j == axis || vector[j] == 0.0;
      }
      if (!aligned)
      {
        Fail("space directions " + text + " are not axis-aligned (rotated volumes are not supported)");
      }
      if (vector[axis] < 0.0)
      {
        Fail("space direction " + std::to_string(i) + " points backwards (not supported)");
      }
      norms.push_back(norm);
    }
    spacing = norms;
  }
  std::vector<double> origin(spatial, 0.0);
  if (fields.count("space origin"))
  {
    std::vector<double> values;
    if (NrrdVector("space origin", fields["space origin"], values))
    {
      origin = values;
    }
  }
  for (const char* key : { "axis mins", "axismins", "axis maxs", "axismaxs" })
  {
    if (fields.count(key))
    {
      auto values = Reals(key, fields[key]);
      if (componentAxis && !values.empty())
      {
        values.erase(values.begin());
      }
      Finite(key, values);
    }
  }
  std::string source = path;
  std::uint64_t offset = dataOffset + static_cast<std::uint64_t>(skip);
  if (!attached)
  {
    source = DataFile(path, fields.count("data file") ? fields["data file"] : fields["datafile"]);
    offset = static_cast<std::uint64_t>(skip);
  }
  if (compression != Compression::None && skip)
  {
    Fail("byte skip with gzip encoding is not supported");
  }
  CheckPayload(source, offset, expected, compression, inflater);
  if (origin.size() != spatial)
  {
    Fail("space origin has " + std::to_string(origin.size()) + " values for " +
      std::to_string(spatial) + " axes");
  }
  d.Kind = FileKind::Nrrd;
  d.Components = static_cast<int>(components);
  for (std::size_t a = 0; a < 3; ++a)
  {
    d.Dimensions[a] = a < dims.size() ? static_cast<int>(dims[a]) : 1;
    d.Spacing[a] = a < spacing.size() ? spacing[a] : 1.0;
    d.Origin[a] = a < origin.size() ? origin[a] : 0.0;
    d.WholeExtent[2 * a] = 0;
    d.WholeExtent[2 * a + 1] = d.Dimensions[a] - 1;
  }
  d.DataFile = source;
  d.DataOffset = offset;
  d.PayloadBytes = expected;
  d.PayloadCompression = compression;
  d.BigEndian = endian == "big";
}

//------------------------------------------------------------------------------
// MetaImage
inline bool MetType(const std::string& name, int& size, std::string& kind)
{
  static const std::map<std::string, std::pair<int, const char*>> types = { { "MET_CHAR",
                                                                               { 1, "int8" } },
    { "MET_UCHAR", { 1, "uint8" } }, { "MET_SHORT", { 2, "int16" } },
    { "MET_USHORT", { 2, "uint16" } }, { "MET_INT", { 4, "int32" } }, { "MET_UINT", { 4, "uint32" } },
    { "MET_LONG", { 4, "int32" } }, { "MET_ULONG", { 4, "uint32" } },
    { "MET_LONG_LONG", { 8, "int64" } }, { "MET_ULONG_LONG", { 8, "uint64" } },
    { "MET_FLOAT", { 4, "float32" } }, { "MET_DOUBLE", { 8, "float64" } } };
  const auto it = types.find(name);
  if (it == types.end())
  {
    return false;
  }
  size = it->second.first;
  kind = it->second.second;
  return true;
}

inline bool MetBool(const std::map<std::string, std::string>& fields, const std::string& key,
  bool fallback)
{
  const auto it = fields.find(Lower(key));
  if (it == fields.end())
  {
    return fallback;
  }
  const std::string v = Lower(it->second);
  if (v == "true" || v == "1")
  {
    return true;
  }
  if (v == "false" || v == "0")
  {
    return false;
  }
  Fail(key + " = '" + it->second + "' is not True or False");
}

inline void CheckMetaImage(const std::string& path, const Inflater* inflater, ImageFileDescription& d)
{
  static const std::set<std::string> known = { "Comment", "ObjectType", "ObjectSubType",
    "TransformType", "NDims", "Name", "ID", "ParentID", "CompressedData", "CompressedDataSize",
    "BinaryData", "BinaryDataByteOrderMSB", "ElementByteOrderMSB", "Color", "Position", "Offset",
    "Origin", "Orientation", "Rotation", "TransformMatrix", "CenterOfRotation",
    "AnatomicalOrientation", "ElementSpacing", "DimSize", "HeaderSize", "Modality", "SequenceID",
    "ElementMin", "ElementMax", "ElementNumberOfChannels", "ElementSize", "ElementType",
    "ElementDataFile", "AcquisitionDate", "DistanceUnits" };
  std::uint64_t dataOffset = 0;
  const auto lines = ReadTextHeader(path,
    [](const std::string& t) {
      const std::string s = Lower(Trim(t));
      return StartsWith(s, "elementdatafile") && Trim(s.substr(15)).compare(0, 1, "=") == 0;
    },
    dataOffset);
  std::map<std::string, std::string> fields;
  for (std::size_t n = 0; n < lines.size(); ++n)
  {
    const std::string& line = lines[n];
    if (Trim(line).empty())
    {
      continue;
    }
    const auto eq = line.find('=');
    if (eq == std::string::npos)
    {
      Fail("line " + std::to_string(n + 1) + " is not 'Key = Value'");
    }
    const std::string key = Trim(line.substr(0, eq));
    bool identifier = !key.empty() && (std::isalpha(static_cast<unsigned char>(key[0])) || key[0] == '_');
    for (char c : key)
    {
      identifier = identifier && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    }
    if (!identifier)
    {
      Fail("line " + std::to_string(n + 1) + " has the key '" + key + "'");
    }
    if (!known.count(key)) // MetaIO matches keys case-sensitively
    {
      Fail("unknown MetaImage key " + key + " (line " + std::to_string(n + 1) + ")");
    }
    const std::string canonical = Lower(key);
    if (fields.count(canonical))
    {
      Fail("key " + key + " is given twice");
    }
    fields[canonical] = Trim(line.substr(eq + 1));
  }
  if (!fields.count("elementdatafile"))
  {
    Fail("the header has no ElementDataFile line");
  }
  const std::string objectType = fields.count("objecttype") ? fields["objecttype"] : "Image";
  if (Lower(objectType) != "image")
  {
    Fail("ObjectType '" + objectType + "' is not Image");
  }
  if (!fields.count("ndims") || !fields.count("dimsize") || !fields.count("elementtype"))
  {
    Fail("the header needs NDims, DimSize and ElementType");
  }
  const std::int64_t ndims = Integer("NDims", fields["ndims"]);
  if (ndims < 1 || ndims > 3)
  {
    Fail("NDims " + std::to_string(ndims) + " (allowed 1-3; components go in ElementNumberOfChannels)");
  }
  std::vector<std::int64_t> dims;
  for (const auto& w : Split(fields["dimsize"]))
  {
    dims.push_back(Integer("DimSize", w));
  }
  if (static_cast<std::int64_t>(dims.size()) != ndims)
  {
    Fail("DimSize has " + std::to_string(dims.size()) + " values for NDims " + std::to_string(ndims));
  }
  std::string elementType = fields["elementtype"];
  for (char& c : elementType)
  {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  int elementSize = 0;
  if (!MetType(elementType, elementSize, d.ScalarType))
  {
    Fail("unsupported ElementType '" + fields["elementtype"] + "'");
  }
  const std::int64_t components = Integer("ElementNumberOfChannels",
    fields.count("elementnumberofchannels") ? fields["elementnumberofchannels"] : "1");
  const std::uint64_t expected = CheckDims("DimSize", dims, elementSize, components);
  std::vector<double> spacing(static_cast<std::size_t>(ndims), 1.0);
  for (const char* key : { "elementspacing", "elementsize" })
  {
    if (fields.count(key))
    {
      const auto values = Reals(key, fields[key]);
      if (static_cast<std::int64_t>(values.size()) != ndims)
      {
        Fail(std::string(key) + " has " + std::to_string(values.size()) + " values for NDims " +
          std::to_string(ndims));
      }
      PositiveSpacing(key, values);
      if (std::string(key) == "elementspacing")
      {
        spacing = values;
      }
    }
  }
  std::vector<double> origin(static_cast<std::size_t>(ndims), 0.0);
  for (const char* key : { "offset", "position", "origin", "centerofrotation" })
  {
    if (fields.count(key))
    {
      const auto values = Reals(key, fields[key]);
      if (static_cast<std::int64_t>(values.size()) != ndims)
      {
        Fail(std::string(key) + " has " + std::to_string(values.size()) + " values for NDims " +
          std::to_string(ndims));
      }
      Finite(key, values);
      if (std::string(key) != "centerofrotation")
      {
        origin = values;
      }
    }
  }
  for (const char* key : { "transformmatrix", "rotation", "orientation" })
  {
    if (fields.count(key))
    {
      const auto values = Reals(key, fields[key]);
      if (static_cast<std::int64_t>(values.size()) != ndims * ndims)
      {
        Fail(std::string(key) + " has " + std::to_string(values.size()) + " values for NDims " +
          std::to_string(ndims));
      }
      Finite(key, values);
    }
  }
  for (const char* key : { "elementmin", "elementmax" })
  {
    if (fields.count(key))
    {
      Finite(key, { Real(key, fields[key]) });
    }
  }
  if (!MetBool(fields, "BinaryData", true))
  {
    Fail("ASCII MetaImage data (BinaryData = False) is not supported");
  }
  MetBool(fields, "BinaryDataByteOrderMSB", false);
  MetBool(fields, "ElementByteOrderMSB", false);
  const bool compressed = MetBool(fields, "CompressedData", false);
  std::int64_t compressedSize = -1;
  if (fields.count("compresseddatasize"))
  {
    compressedSize = Integer("CompressedDataSize", fields["compresseddatasize"]);
    if (compressedSize < 1)
    {
      Fail("CompressedDataSize " + std::to_string(compressedSize) + " is not positive");
    }
  }
  if (compressed && compressedSize < 0)
  {
    Fail("CompressedData = True needs CompressedDataSize");
  }
  std::int64_t headerSize = 0;
  if (fields.count("headersize"))
  {
    headerSize = Integer("HeaderSize", fields["headersize"]);
    if (headerSize < 0)
    {
      Fail("HeaderSize " + std::to_string(headerSize) + " is not supported (>= 0 only)");
    }
    if (compressed && headerSize)
    {
      Fail("HeaderSize with CompressedData is not supported");
    }
  }
  const std::string name = fields["elementdatafile"];
  std::string source = path;
  std::uint64_t offset = dataOffset + static_cast<std::uint64_t>(headerSize);
  std::string upper = name;
  for (char& c : upper)
  {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  if (upper != "LOCAL")
  {
    source = DataFile(path, name);
    offset = static_cast<std::uint64_t>(headerSize);
  }
  if (compressed)
  {
    const std::int64_t payload =
      static_cast<std::int64_t>(FileSize(source)) - static_cast<std::int64_t>(offset);
    if (payload != compressedSize)
    {
      Fail("CompressedDataSize " + std::to_string(compressedSize) + " does not match the " +
        std::to_string(payload) + " payload bytes");
    }
  }
  CheckPayload(source, offset, expected, compressed ? Compression::Zlib : Compression::None, inflater);
  d.Kind = FileKind::MetaImage;
  d.Components = static_cast<int>(components);
  for (std::size_t a = 0; a < 3; ++a)
  {
    d.Dimensions[a] = a < dims.size() ? static_cast<int>(dims[a]) : 1;
    d.Spacing[a] = a < spacing.size() ? spacing[a] : 1.0;
    d.Origin[a] = a < origin.size() ? origin[a] : 0.0;
    d.WholeExtent[2 * a] = 0;
    d.WholeExtent[2 * a + 1] = d.Dimensions[a] - 1;
  }
  d.DataFile = source;
  d.DataOffset = offset;
  d.PayloadBytes = expected;
  d.PayloadCompression = compressed ? Compression::Zlib : Compression::None;
}
} // namespace detail

//------------------------------------------------------------------------------
// VTK XML image data: a small XML reader of the header (elements, attributes,
// text), enough for what VTK's writers produce; no DTD, no entities but the
// five predefined ones and character references.
namespace detail
{
struct XMLElement
{
  std::string Name;
  std::map<std::string, std::string> Attributes;
  std::string Text;
  std::vector<std::unique_ptr<XMLElement>> Children;
  std::vector<const XMLElement*> Find(const std::string& name) const
  {
    std::vector<const XMLElement*> out;
    for (const auto& child : this->Children)
    {
      if (child->Name == name)
      {
        out.push_back(child.get());
      }
    }
    return out;
  }
  const XMLElement* First(const std::string& name) const
  {
    const auto all = this->Find(name);
    return all.empty() ? nullptr : all[0];
  }
  const std::string* Attribute(const std::string& name) const
  {
    const auto it = this->Attributes.find(name);
    return it == this->Attributes.end() ? nullptr : &it->second;
  }
};

class XMLParser
{
public:
  explicit XMLParser(const std::string& text)
    : Text(text)
  {
  }

  std::unique_ptr<XMLElement> Parse()
  {
    this->SkipProlog();
    auto root = this->Element(0);
    this->SkipMisc();
    if (this->Position != this->Text.size())
    {
      this->Error("junk after the document element");
    }
    return root;
  }

private:
  [[noreturn]] void Error(const std::string& what)
  {
    Fail("the XML header cannot be parsed (" + what + " at byte " + std::to_string(this->Position) +
      ")");
  }
  bool At(const char* s) const { return this->Text.compare(this->Position, std::strlen(s), s) == 0; }
  void SkipSpace()
  {
    while (this->Position < this->Text.size() &&
      std::isspace(static_cast<unsigned char>(this->Text[this->Position])))
    {
      ++this->Position;
    }
  }
  void SkipPast(const char* end)
  {
    const auto p = this->Text.find(end, this->Position);
    if (p == std::string::npos)
    {
      this->Error(std::string("unclosed construct (no '") + end + "')");
    }
    this->Position = p + std::strlen(end);
  }
  void SkipMisc()
  {
    while (true)
    {
      this->SkipSpace();
      if (this->At("<!--"))
      {
        this->SkipPast("-->");
      }
      else if (this->At("<?"))
      {
        this->SkipPast("?>");
      }
      else
      {
        return;
      }
    }
  }
  void SkipProlog()
  {
    if (this->Text.compare(0, 3, "\xef\xbb\xbf") == 0)
    {
      this->Position = 3;
    }
    this->SkipMisc();
  }
  std::string Name()
  {
    const std::size_t start = this->Position;
    while (this->Position < this->Text.size())
    {
      const char c = this->Text[this->Position];
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' || c == '.')
      {
        ++this->Position;
      }
      else
      {
        break;
      }
    }
    if (start == this->Position)
    {
      this->Error("a name was expected");
    }
    return this->Text.substr(start, this->Position - start);
  }
  std::string Unescape(const std::string& raw)
  {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i)
    {
      if (raw[i] != '&')
      {
        out += raw[i];
        continue;
      }
      const auto semi = raw.find(';', i);
      if (semi == std::string::npos || semi - i > 10)
      {
        this->Error("a malformed entity reference");
      }
      const std::string entity = raw.substr(i + 1, semi - i - 1);
      static const std::map<std::string, char> predefined = { { "lt", '<' }, { "gt", '>' },
        { "amp", '&' }, { "quot", '"' }, { "apos", '\'' } };
      if (predefined.count(entity))
      {
        out += predefined.at(entity);
      }
      else if (entity.size() > 1 && entity[0] == '#')
      {
        char* end = nullptr;
        const long code = entity[1] == 'x' ? std::strtol(entity.c_str() + 2, &end, 16)
                                           : std::strtol(entity.c_str() + 1, &end, 10);
        if (!end || *end != '\0' || code <= 0 || code > 0x7f)
        {
          this->Error("an unsupported character reference");
        }
        out += static_cast<char>(code);
      }
      else
      {
        this->Error("an undefined entity &" + entity + ";");
      }
      i = semi;
    }
    return out;
  }
  std::unique_ptr<XMLElement> Element(int depth)
  {
    if (depth > 64)
    {
      this->Error("elements nested too deeply");
    }
    if (!this->At("<"))
    {
      this->Error("an element was expected");
    }
    ++this->Position;
    auto element = std::unique_ptr<XMLElement>(new XMLElement);
    element->Name = this->Name();
    while (true)
    {
      this->SkipSpace();
      if (this->At("/>"))
      {
        this->Position += 2;
        return element;
      }
      if (this->At(">"))
      {
        ++this->Position;
        break;
      }
      const std::string name = this->Name();
      this->SkipSpace();
      if (!this->At("="))
      {
        this->Error("'=' was expected after attribute " + name);
      }
      ++this->Position;
      this->SkipSpace();
      if (this->Position >= this->Text.size() ||
        (this->Text[this->Position] != '"' && this->Text[this->Position] != '\''))
      {
        this->Error("a quoted attribute value was expected");
      }
      const char quote = this->Text[this->Position++];
      const auto end = this->Text.find(quote, this->Position);
      if (end == std::string::npos)
      {
        this->Error("an unclosed attribute value");
      }
      const std::string value = this->Unescape(this->Text.substr(this->Position, end - this->Position));
      if (value.find('<') != std::string::npos && this->Text.compare(this->Position, end - this->Position, value) == 0)
      {
        this->Error("'<' in an attribute value");
      }
      this->Position = end + 1;
      if (element->Attributes.count(name))
      {
        this->Error("attribute " + name + " given twice");
      }
      element->Attributes[name] = value;
    }
    // Content: text, comments, children, then the end tag.
    while (true)
    {
      const auto lt = this->Text.find('<', this->Position);
      if (lt == std::string::npos)
      {
        this->Error("element " + element->Name + " is not closed");
      }
      element->Text += this->Unescape(this->Text.substr(this->Position, lt - this->Position));
      this->Position = lt;
      if (this->At("</"))
      {
        this->Position += 2;
        if (this->Name() != element->Name)
        {
          this->Error("mismatched end tag of " + element->Name);
        }
        this->SkipSpace();
        if (!this->At(">"))
        {
          this->Error("'>' was expected");
        }
        ++this->Position;
        return element;
      }
      if (this->At("<!--"))
      {
        this->SkipPast("-->");
      }
      else if (this->At("<![CDATA["))
      {
        this->Position += 9;
        const auto end = this->Text.find("]]>", this->Position);
        if (end == std::string::npos)
        {
          this->Error("an unclosed CDATA section");
        }
        element->Text += this->Text.substr(this->Position, end - this->Position);
        this->Position = end + 3;
      }
      else if (this->At("<?"))
      {
        this->SkipPast("?>");
      }
      else
      {
        element->Children.push_back(this->Element(depth + 1));
      }
    }
  }

  const std::string& Text;
  std::size_t Position = 0;
};

inline int VTKTypeSize(const std::string& name)
{
  static const std::map<std::string, int> sizes = { { "Int8", 1 }, { "UInt8", 1 }, { "Int16", 2 },
    { "UInt16", 2 }, { "Int32", 4 }, { "UInt32", 4 }, { "Int64", 8 }, { "UInt64", 8 },
    { "Float32", 4 }, { "Float64", 8 } };
  const auto it = sizes.find(name);
  return it == sizes.end() ? 0 : it->second;
}

inline std::vector<std::int64_t> Extent(const std::string& field, const std::string* text)
{
  std::vector<std::int64_t> e;
  for (const auto& w : Split(text ? *text : ""))
  {
    e.push_back(Integer(field, w));
  }
  if (e.size() != 6)
  {
    Fail(field + " needs 6 integers, got '" + (text ? *text : "") + "'");
  }
  for (int a = 0; a < 3; ++a)
  {
    if (e[2 * a] > e[2 * a + 1])
    {
      Fail(field + " " + *text + " is inverted");
    }
  }
  for (auto v : e)
  {
    if (v > MaxExtent || v < -MaxExtent)
    {
      Fail(field + " " + *text + " is past 2^31");
    }
  }
  for (int a = 0; a < 3; ++a)
  {
    if (e[2 * a + 1] - e[2 * a] + 1 > MaxExtent)
    {
      Fail(field + " " + *text + " spans more than 2^31 samples");
    }
  }
  return e;
}

inline std::vector<double> Floats(const std::string& field, const std::string& text, std::size_t n)
{
  const auto values = Reals(field, text);
  if (values.size() != n)
  {
    Fail(field + " needs " + std::to_string(n) + " numbers, got '" + text + "'");
  }
  return Finite(field, values);
}

inline std::uint64_t ExtentPoints(const std::vector<std::int64_t>& e)
{
  return static_cast<std::uint64_t>(e[1] - e[0] + 1) * static_cast<std::uint64_t>(e[3] - e[2] + 1) *
    static_cast<std::uint64_t>(e[5] - e[4] + 1);
}

inline std::uint64_t ExtentCells(const std::vector<std::int64_t>& e)
{
  return static_cast<std::uint64_t>(std::max<std::int64_t>(e[1] - e[0], 1)) *
    static_cast<std::uint64_t>(std::max<std::int64_t>(e[3] - e[2], 1)) *
    static_cast<std::uint64_t>(std::max<std::int64_t>(e[5] - e[4], 1));
}

/** Appends the bytes of the base64 `text` to `out`; `ok` false for invalid base64. */
inline void Base64DecodeAppend(std::string_view text, std::string& out, bool& ok)
{
  static const auto table = [] {
    std::array<signed char, 256> t{};
    t.fill(-1);
    const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i)
    {
      t[static_cast<unsigned char>(alphabet[i])] = static_cast<signed char>(i);
    }
    return t;
  }();
  ok = text.size() % 4 == 0;
  if (!ok)
  {
    return;
  }
  std::size_t padding = 0;
  while (padding < 2 && padding < text.size() && text[text.size() - 1 - padding] == '=')
  {
    ++padding;
  }
  const std::size_t start = out.size();
  out.resize(start + text.size() / 4 * 3);
  char* o = &out[0] + start;
  const auto* in = reinterpret_cast<const unsigned char*>(text.data());
  for (std::size_t i = 0; i < text.size(); i += 4)
  {
    const bool last = i + 4 == text.size();
    const int a = table[in[i]], b = table[in[i + 1]];
    const int c = last && padding == 2 ? 0 : table[in[i + 2]];
    const int d = last && padding >= 1 ? 0 : table[in[i + 3]];
    if ((a | b | c | d) < 0)
    {
      ok = false;
      out.resize(start);
      return;
    }
    const std::uint32_t v = (static_cast<std::uint32_t>(a) << 18) |
      (static_cast<std::uint32_t>(b) << 12) | (static_cast<std::uint32_t>(c) << 6) |
      static_cast<std::uint32_t>(d);
    *o++ = static_cast<char>((v >> 16) & 0xff);
    *o++ = static_cast<char>((v >> 8) & 0xff);
    *o++ = static_cast<char>(v & 0xff);
  }
  out.resize(out.size() - padding);
}

/** Whether `text` is valid base64 (whole quadruples, padding only at the end). */
inline bool Base64Valid(std::string_view text)
{
  static const auto table = [] {
    std::array<bool, 256> t{};
    for (const char c : std::string_view(
           "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/"))
    {
      t[static_cast<unsigned char>(c)] = true;
    }
    return t;
  }();
  if (text.size() % 4 != 0)
  {
    return false;
  }
  std::size_t end = text.size();
  for (int pad = 0; pad < 2 && end > 0 && text[end - 1] == '='; ++pad)
  {
    --end;
  }
  const auto* p = reinterpret_cast<const unsigned char*>(text.data());
  bool ok = true;
  for (std::size_t i = 0; i < end; ++i)
  {
    ok &= table[p[i]];
  }
  return ok;
}

/** The bytes of the base64 `text`; `ok` false for invalid base64. */
inline std::string Base64Decode(std::string_view text, bool& ok)
{
  std::string out;
  Base64DecodeAppend(text, out, ok);
  return out;
}

/** Little- or big-endian unsigned word of 4 or 8 bytes at `p`. */
inline std::uint64_t Word(const unsigned char* p, int size, bool bigEndian)
{
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i)
  {
    const int b = bigEndian ? i : size - 1 - i;
    v = (v << 8) | p[b];
  }
  return v;
}

/** The data of one (appended or inline) array: a byte buffer and its offset. */
struct ArrayBlocks
{
  const std::string* Path;
  int WordSize;
  bool BigEndian;
  Compression Compressor;
  const Inflater* Inflate;

  /**
   * Checks the array at `offset` of `bytes` holds `expected` decoded bytes; the end offset.
   * `size` is the length of the section `bytes` starts (default: `bytes`'s own): a caller
   * that has only the array's header at hand passes the section's length, and the
   * blocks are then checked by their sizes (Inflate must be null).
   */
  std::uint64_t Check(std::string_view bytes, std::uint64_t offset, std::uint64_t expected,
    const std::string& name, std::uint64_t size = ~std::uint64_t(0)) const
  {
    const std::uint64_t available = size == ~std::uint64_t(0) ? bytes.size() : size;
    const auto word = static_cast<std::uint64_t>(this->WordSize);
    auto words = [&](std::uint64_t at, std::uint64_t count, std::vector<std::uint64_t>& out) {
      if (count > (std::uint64_t(1) << 24) || at + word * count > bytes.size())
      {
        Fail("an appended array header at offset " + std::to_string(at) +
            " runs past the end of the file",
          Failure::PrematureEnd);
      }
      out.resize(static_cast<std::size_t>(count));
      for (std::uint64_t i = 0; i < count; ++i)
      {
        out[i] = Word(reinterpret_cast<const unsigned char*>(bytes.data()) + at + word * i,
          this->WordSize, this->BigEndian);
      }
      return at + word * count;
    };
    std::vector<std::uint64_t> head;
    if (this->Compressor == Compression::None)
    {
      const std::uint64_t data = words(offset, 1, head);
      if (head[0] != expected)
      {
        Fail("array '" + name + "' holds " + std::to_string(head[0]) + " bytes, " +
          std::to_string(expected) + " expected");
      }
      if (data + head[0] > available)
      {
        Fail("array '" + name + "' runs past the end of the file", Failure::PrematureEnd);
      }
      return data + head[0];
    }
    const std::uint64_t after = words(offset, 3, head);
    const std::uint64_t blocks = head[0], blockSize = head[1], lastSize = head[2];
    if (blocks > (std::uint64_t(1) << 24) || (blocks && blockSize == 0) || lastSize > blockSize)
    {
      Fail("array '" + name + "' has a corrupt compression header");
    }
    std::vector<std::uint64_t> sizes;
    std::uint64_t data = words(after, blocks, sizes);
    const long double total =
      blocks == 0 ? 0.0L : static_cast<long double>(blocks - 1) * blockSize + (lastSize ? lastSize : blockSize);
    if (total != static_cast<long double>(expected))
    {
      Fail("array '" + name + "' decompresses to " + std::to_string(static_cast<std::uint64_t>(std::min<long double>(total, 1.8e19L))) +
        " bytes, " + std::to_string(expected) + " expected");
    }
    long double sum = 0;
    for (auto s : sizes)
    {
      sum += s;
    }
    if (static_cast<long double>(data) + sum > static_cast<long double>(available))
    {
      Fail("array '" + name + "' runs past the end of the file", Failure::PrematureEnd);
    }
    if (this->Compressor == Compression::Lz4)
    {
      return data + static_cast<std::uint64_t>(sum);
    }
    for (std::uint64_t i = 0; i < blocks; ++i)
    {
      const std::uint64_t want = (i == blocks - 1 && lastSize) ? lastSize : blockSize;
      std::uint64_t got = want;
      if (this->Inflate && *this->Inflate)
      {
        const std::string_view piece =
          bytes.substr(static_cast<std::size_t>(data), static_cast<std::size_t>(sizes[i]));
        got = DecompressedSize(
          piece, want, this->Compressor, this->Inflate, CompressionName(this->Compressor));
      }
      else if (this->Compressor != Compression::Lzma &&
        static_cast<long double>(sizes[i]) * MaxDeflateRatio < static_cast<long double>(want))
      {
        Fail("array '" + name + "' block " + std::to_string(i) + " is truncated (" +
            std::to_string(sizes[i]) + " compressed bytes cannot hold " + std::to_string(want) + ")",
          Failure::PrematureEnd);
      }
      data += sizes[i];
      if (got != want)
      {
        Fail("array '" + name + "' block " + std::to_string(i) + " decompresses to " +
            std::to_string(got) + " bytes, " + std::to_string(want) + " declared",
          got < want ? Failure::PrematureEnd : Failure::FileFormat);
      }
    }
    return data;
  }
};

inline bool IsPointArray(const XMLElement* array, const XMLElement* image)
{
  for (const XMLElement* piece : image->Find("Piece"))
  {
    if (const XMLElement* node = piece->First("PointData"))
    {
      for (const XMLElement* a : node->Find("DataArray"))
      {
        if (a == array)
        {
          return true;
        }
      }
    }
  }
  return false;
}

inline std::string StripSpace(const std::string& s)
{
  std::string out;
  for (char c : s)
  {
    if (!std::isspace(static_cast<unsigned char>(c)))
    {
      out += c;
    }
  }
  return out;
}

inline void CheckVTI(const std::string& path, const Inflater* inflater, ImageFileDescription& d)
{
  const std::uint64_t size = FileSize(path);
  const std::uint64_t limit = std::min<std::uint64_t>(size, MemoryBudget() + MaxXMLHeader);
  // Mapped, not read: the pre-check touches the header and the array headers, and
  // releases what it scans of a base64 payload, so it holds little of a large file.
  bcc::io::MappedFile mapped;
  const std::string mapError = mapped.Open(path, limit);
  if (!mapError.empty())
  {
    Fail(mapError, Failure::CannotOpen);
  }
  const std::string_view blob = mapped.View();
  const auto marker = blob.find("<AppendedData");
  const std::string head(marker == std::string::npos ? blob : blob.substr(0, marker));
  const auto valid64 = [&mapped](std::string_view text) {
    // Base64Valid in windows of 8 MiB, each released once scanned.
    constexpr std::size_t window = std::size_t(8) << 20;
    if (text.size() % 4 != 0)
    {
      return false;
    }
    for (std::size_t at = 0; at < text.size(); at += window)
    {
      const std::string_view part = text.substr(at, window);
      if (!Base64Valid(part))
      {
        return false;
      }
      mapped.Release(part.data(), part.data() + part.size());
    }
    return true;
  };
  if (head.size() > MaxXMLHeader)
  {
    Fail("the XML header is longer than " + std::to_string(MaxXMLHeader) + " bytes");
  }
  if (head.find('\0') != std::string::npos)
  {
    Fail("the XML header holds a NUL byte at " + std::to_string(head.find('\0')));
  }
  if (head.find("<!DOCTYPE") != std::string::npos || head.find("<!ENTITY") != std::string::npos)
  {
    Fail("DOCTYPE/ENTITY declarations are not allowed");
  }
  bool appended = false;
  std::string appendedEncoding = "raw";
  std::uint64_t appendedStart = 0;
  std::string text = head;
  if (marker != std::string::npos)
  {
    const auto tagEnd = blob.find('>', marker);
    if (tagEnd == std::string::npos)
    {
      Fail("the AppendedData element is not closed");
    }
    const std::string tag(blob.substr(marker, tagEnd + 1 - marker));
    const auto enc = tag.find("encoding");
    if (enc != std::string::npos)
    {
      const auto q1 = tag.find('"', enc);
      const auto q2 = q1 == std::string::npos ? q1 : tag.find('"', q1 + 1);
      if (q2 != std::string::npos)
      {
        appendedEncoding = tag.substr(q1 + 1, q2 - q1 - 1);
      }
    }
    const auto underscore = blob.find('_', tagEnd);
    if (underscore == std::string::npos ||
      !Trim(std::string(blob.substr(tagEnd + 1, underscore - tagEnd - 1))).empty())
    {
      Fail("the appended data does not start with its '_' mark");
    }
    appended = true;
    appendedStart = underscore + 1;
    text = head + "</VTKFile>";
  }
  const auto root = XMLParser(text).Parse();
  const std::string* type = root->Attribute("type");
  if (root->Name != "VTKFile" || !type || *type != "ImageData")
  {
    Fail("not a VTK XML image data file (VTKFile type=" + (type ? "'" + *type + "'" : std::string("None")) + ")");
  }
  const std::string* order = root->Attribute("byte_order");
  const std::string byteOrder = order ? *order : "LittleEndian";
  if (byteOrder != "LittleEndian" && byteOrder != "BigEndian")
  {
    Fail("byte_order '" + byteOrder + "'");
  }
  const std::string* headerTypeAttr = root->Attribute("header_type");
  const std::string headerType = headerTypeAttr ? *headerTypeAttr : "UInt32";
  if (headerType != "UInt32" && headerType != "UInt64")
  {
    Fail("header_type '" + headerType + "'");
  }
  Compression compressor = Compression::None;
  if (const std::string* c = root->Attribute("compressor"))
  {
    if (*c == "vtkZLibDataCompressor")
    {
      compressor = Compression::Zlib;
    }
    else if (*c == "vtkLZMADataCompressor")
    {
      compressor = Compression::Lzma;
    }
    else if (*c == "vtkLZ4DataCompressor")
    {
      compressor = Compression::Lz4;
    }
    else
    {
      Fail("unknown compressor '" + *c + "'");
    }
  }
  if (const std::string* version = root->Attribute("version"))
  {
    const auto dot = version->find('.');
    bool ok = dot != std::string::npos && dot >= 1 && dot <= 3 && version->size() - dot - 1 >= 1 &&
      version->size() - dot - 1 <= 3;
    for (std::size_t i = 0; ok && i < version->size(); ++i)
    {
      ok = i == dot || std::isdigit(static_cast<unsigned char>((*version)[i]));
    }
    if (!ok)
    {
      Fail("version '" + *version + "'");
    }
  }
  const auto images = root->Find("ImageData");
  if (images.size() != 1)
  {
    Fail(std::to_string(images.size()) + " ImageData elements (one expected)");
  }
  const XMLElement* image = images[0];
  const auto whole = Extent("WholeExtent", image->Attribute("WholeExtent"));
  const std::string* originText = image->Attribute("Origin");
  const std::string* spacingText = image->Attribute("Spacing");
  const auto origin = Floats("Origin", originText ? *originText : "0 0 0", 3);
  const auto spacing =
    PositiveSpacing("Spacing", Floats("Spacing", spacingText ? *spacingText : "1 1 1", 3));
  if (const std::string* direction = image->Attribute("Direction"))
  {
    Floats("Direction", *direction, 9);
  }
  const auto pieces = image->Find("Piece");
  if (pieces.empty())
  {
    Fail("no Piece element");
  }
  if (appended && appendedEncoding != "raw" && appendedEncoding != "base64")
  {
    Fail("appended data encoding '" + appendedEncoding + "'");
  }
  const bool bigEndian = byteOrder == "BigEndian";
  // Compressed blocks are checked by their sizes (count, block sizes, the bytes they
  // take), not inflated: vtkXMLDataParser inflates each block and refuses one that
  // does not decompress to its declared size, so a second inflate here would only
  // double the read time.
  (void)inflater;
  const ArrayBlocks blocks{ &path, headerType == "UInt64" ? 8 : 4, bigEndian, compressor, nullptr };
  // The appended section: raw bytes from the '_' on, or its base64 text.
  std::string_view appendedRaw, appendedText; // views into blob
  if (appended)
  {
    if (appendedEncoding == "raw")
    {
      appendedRaw = blob.substr(static_cast<std::size_t>(appendedStart));
    }
    else
    {
      // From the end: base64 holds no '<', and a forward search would read the whole payload.
      auto end = blob.rfind("</AppendedData>");
      if (end != std::string_view::npos && end < appendedStart)
      {
        end = std::string_view::npos;
      }
      if (end == std::string::npos)
      {
        Fail("the AppendedData element is not closed");
      }
      appendedText = blob.substr(
        static_cast<std::size_t>(appendedStart), end - static_cast<std::size_t>(appendedStart));
      while (!appendedText.empty() && std::isspace(static_cast<unsigned char>(appendedText.front())))
      {
        appendedText.remove_prefix(1);
      }
      while (!appendedText.empty() && std::isspace(static_cast<unsigned char>(appendedText.back())))
      {
        appendedText.remove_suffix(1);
      }
    }
  }
  std::uint64_t covered = 0;
  std::vector<std::pair<const XMLElement*, std::int64_t>> arrays; // count -1: field data
  if (const XMLElement* fieldData = image->First("FieldData"))
  {
    for (const XMLElement* a : fieldData->Find("DataArray"))
    {
      arrays.emplace_back(a, -1);
      const std::string* name = a->Attribute("Name");
      d.FieldArrayNames.push_back(name ? *name : "");
    }
  }
  bool anyPointArray = false;
  for (const XMLElement* piece : pieces)
  {
    const std::string* extentText = piece->Attribute("Extent");
    const auto extent = Extent("Piece Extent", extentText);
    for (int a = 0; a < 3; ++a)
    {
      if (extent[2 * a] < whole[2 * a] || extent[2 * a + 1] > whole[2 * a + 1])
      {
        Fail("Piece Extent " + *extentText + " is outside WholeExtent " +
          *image->Attribute("WholeExtent"));
      }
    }
    covered += ExtentPoints(extent);
    if (const XMLElement* node = piece->First("PointData"))
    {
      for (const XMLElement* a : node->Find("DataArray"))
      {
        arrays.emplace_back(a, static_cast<std::int64_t>(ExtentPoints(extent)));
        anyPointArray = true;
      }
    }
    if (const XMLElement* node = piece->First("CellData"))
    {
      for (const XMLElement* a : node->Find("DataArray"))
      {
        arrays.emplace_back(a, static_cast<std::int64_t>(ExtentCells(extent)));
      }
    }
  }
  if (!anyPointArray)
  {
    Fail("the file holds no point data arrays (no samples)");
  }
  const std::uint64_t totalPoints = ExtentPoints(whole);
  if (covered < totalPoints)
  {
    Fail("the pieces cover " + std::to_string(covered) + " of the " + std::to_string(totalPoints) +
      " samples of WholeExtent");
  }
  long double decoded = 0;
  bool haveScalars = false;
  const std::uint64_t budget = MemoryBudget();
  // [begin, end) of every appended array in the appended section (bytes or base64 characters)
  std::vector<std::pair<std::uint64_t, std::uint64_t>> spans;
  for (const auto& entry : arrays)
  {
    const XMLElement* array = entry.first;
    std::int64_t count = entry.second;
    const std::string* nameAttr = array->Attribute("Name");
    const std::string name = nameAttr ? *nameAttr : "";
    const std::string* typeAttr = array->Attribute("type");
    const int elementSize = typeAttr ? VTKTypeSize(*typeAttr) : 0;
    if (!elementSize)
    {
      Fail("array '" + name + "' has the unsupported type " + (typeAttr ? "'" + *typeAttr + "'" : std::string("None")));
    }
    const std::string* componentsAttr = array->Attribute("NumberOfComponents");
    const std::int64_t components = Integer("NumberOfComponents", componentsAttr ? *componentsAttr : "1");
    if (components < 1 || components > MaxComponents)
    {
      Fail("array '" + name + "' has " + std::to_string(components) + " components (allowed 1-" +
        std::to_string(MaxComponents) + ")");
    }
    if (count < 0)
    {
      const std::string* tuples = array->Attribute("NumberOfTuples");
      count = Integer("NumberOfTuples", tuples ? *tuples : "1");
      if (count < 0 || count > MaxExtent)
      {
        Fail("field array '" + name + "' has " + std::to_string(count) + " tuples");
      }
    }
    const long double expectedBytes = static_cast<long double>(count) * components * elementSize;
    decoded += expectedBytes;
    if (decoded > static_cast<long double>(budget))
    {
      std::ostringstream out;
      out << "the arrays need " << std::fixed << std::setprecision(0) << decoded
          << " bytes, over the memory budget of " << budget << " bytes (VTKBCC_MEMORY_BUDGET)";
      Fail(out.str(), Failure::OverBudget);
    }
    const auto expected = static_cast<std::uint64_t>(expectedBytes);
    const std::string* formatAttr = array->Attribute("format");
    const std::string form = formatAttr ? *formatAttr : "ascii";
    if (form == "appended")
    {
      if (!appended)
      {
        Fail("array '" + name + "' is appended but the file has no AppendedData");
      }
      const std::string* offsetAttr = array->Attribute("offset");
      const std::int64_t offset = Integer("offset", offsetAttr ? *offsetAttr : "");
      if (offset < 0)
      {
        Fail("array '" + name + "' has a negative offset");
      }
      if (appendedEncoding == "raw")
      {
        spans.emplace_back(static_cast<std::uint64_t>(offset),
          blocks.Check(appendedRaw, static_cast<std::uint64_t>(offset), expected, name));
      }
      else
      {
        // Base64: decode from the array's offset (in characters) to the end of the section.
        if (static_cast<std::uint64_t>(offset) > appendedText.size())
        {
          Fail("array '" + name + "' runs past the end of the appended data", Failure::PrematureEnd);
        }
        std::string_view chars = appendedText.substr(static_cast<std::size_t>(offset));
        // An array's base64 ends where the next one starts; decode whole quadruples of the
        // header first to learn its length.
        const std::uint64_t word = static_cast<std::uint64_t>(blocks.WordSize);
        const std::uint64_t headerWords = compressor == Compression::None ? 1 : 3;
        auto decodePrefix = [&](std::uint64_t nbytes) {
          const std::uint64_t nchars = 4 * ((nbytes + 2) / 3);
          if (nchars > chars.size())
          {
            Fail("array '" + name + "' runs past the end of the appended data", Failure::PrematureEnd);
          }
          bool ok = true;
          std::string out = Base64Decode(chars.substr(0, static_cast<std::size_t>(nchars)), ok);
          if (!ok)
          {
            Fail("array '" + name + "' is not valid base64");
          }
          return out;
        };
        std::string first = decodePrefix(headerWords * word);
        std::uint64_t headerBytes = headerWords * word;
        if (compressor != Compression::None)
        {
          const std::uint64_t nblocks = Word(reinterpret_cast<const unsigned char*>(first.data()),
            blocks.WordSize, bigEndian);
          if (nblocks > (std::uint64_t(1) << 24))
          {
            Fail("array '" + name + "' has a corrupt compression header");
          }
          headerBytes = (3 + nblocks) * word;
          // VTK encodes the compression header and the data as two base64 runs.
          const std::string header = decodePrefix(headerBytes);
          const std::uint64_t headerChars = 4 * ((headerBytes + 2) / 3);
          std::vector<std::uint64_t> sizes;
          long double sum = 0;
          for (std::uint64_t i = 0; i < nblocks; ++i)
          {
            sum += Word(reinterpret_cast<const unsigned char*>(header.data()) + (3 + i) * word,
              blocks.WordSize, bigEndian);
          }
          if (sum > static_cast<long double>(chars.size()))
          {
            Fail("array '" + name + "' runs past the end of the appended data", Failure::PrematureEnd);
          }
          chars = chars.substr(static_cast<std::size_t>(headerChars));
          const std::uint64_t dataChars = 4 * ((static_cast<std::uint64_t>(sum) + 2) / 3);
          if (dataChars > chars.size())
          {
            Fail("array '" + name + "' runs past the end of the appended data", Failure::PrematureEnd);
          }
          if (!valid64(chars.substr(0, static_cast<std::size_t>(dataChars))))
          {
            Fail("array '" + name + "' is not valid base64");
          }
          blocks.Check(header, 0, expected, name, headerBytes + static_cast<std::uint64_t>(sum));
          spans.emplace_back(static_cast<std::uint64_t>(offset),
            static_cast<std::uint64_t>(offset) + headerChars + dataChars);
        }
        else
        {
          const std::uint64_t nbytes = Word(reinterpret_cast<const unsigned char*>(first.data()),
            blocks.WordSize, bigEndian);
          if (nbytes != expected)
          {
            Fail("array '" + name + "' holds " + std::to_string(nbytes) + " bytes, " +
              std::to_string(expected) + " expected");
          }
          const std::uint64_t nchars = 4 * ((word + nbytes + 2) / 3);
          if (nchars > chars.size())
          {
            Fail("array '" + name + "' is truncated", Failure::PrematureEnd);
          }
          if (!valid64(chars.substr(0, static_cast<std::size_t>(nchars))))
          {
            Fail("array '" + name + "' is not valid base64");
          }
          spans.emplace_back(
            static_cast<std::uint64_t>(offset), static_cast<std::uint64_t>(offset) + nchars);
        }
      }
    }
    else if (form == "ascii")
    {
      const std::size_t values = Split(array->Text).size();
      if (static_cast<long double>(values) != static_cast<long double>(count) * components)
      {
        Fail("ascii array '" + name + "' has " + std::to_string(values) + " values, " +
          std::to_string(count * components) + " expected");
      }
    }
    else if (form == "binary")
    {
      const std::string chars = StripSpace(array->Text);
      bool ok = true;
      if (compressor != Compression::None)
      {
        // Two base64 runs: the compression header, then the blocks.
        const std::uint64_t word = static_cast<std::uint64_t>(blocks.WordSize);
        const std::string first = Base64Decode(chars.substr(0, static_cast<std::size_t>(4 * ((3 * word + 2) / 3))), ok);
        if (!ok || first.size() < 3 * word)
        {
          Fail("array '" + name + "' is not valid base64");
        }
        const std::uint64_t nblocks =
          Word(reinterpret_cast<const unsigned char*>(first.data()), blocks.WordSize, bigEndian);
        if (nblocks > (std::uint64_t(1) << 24))
        {
          Fail("array '" + name + "' has a corrupt compression header");
        }
        const std::uint64_t headerChars = 4 * (((3 + nblocks) * word + 2) / 3);
        if (headerChars > chars.size())
        {
          Fail("array '" + name + "' has a truncated compression header", Failure::PrematureEnd);
        }
        const std::string header = Base64Decode(chars.substr(0, static_cast<std::size_t>(headerChars)), ok);
        const std::string rest = Base64Decode(chars.substr(static_cast<std::size_t>(headerChars)), ok);
        if (!ok)
        {
          Fail("array '" + name + "' is not valid base64");
        }
        blocks.Check(header.substr(0, static_cast<std::size_t>((3 + nblocks) * word)) + rest, 0, expected, name);
      }
      else
      {
        const std::string raw = Base64Decode(chars, ok);
        const std::uint64_t word = static_cast<std::uint64_t>(blocks.WordSize);
        if (!ok)
        {
          Fail("binary array '" + name + "' is not base64");
        }
        if (raw.size() < word)
        {
          Fail("binary array '" + name + "' is truncated", Failure::PrematureEnd);
        }
        const std::uint64_t nbytes =
          Word(reinterpret_cast<const unsigned char*>(raw.data()), blocks.WordSize, bigEndian);
        if (nbytes != expected || raw.size() - word < expected)
        {
          Fail("binary array '" + name + "' holds " + std::to_string(raw.size() - word) + " bytes, " +
            std::to_string(expected) + " expected");
        }
      }
    }
    else
    {
      Fail("array '" + name + "' has the format '" + form + "'");
    }
    if (count && !haveScalars && IsPointArray(array, image))
    {
      haveScalars = true;
      d.Components = static_cast<int>(components);
      d.ScalarType = *typeAttr;
    }
  }
  // The appended arrays fill their section exactly: one after the other, and after the
  // last one only the line break and indentation before </AppendedData> that VTK writes
  // (a payload one byte short would otherwise take that whitespace as its last byte).
  if (appended && !spans.empty())
  {
    std::sort(spans.begin(), spans.end());
    const char* unit = appendedEncoding == "raw" ? " bytes" : " base64 characters";
    for (std::size_t i = 0; i + 1 < spans.size(); ++i)
    {
      if (spans[i].second != spans[i + 1].first)
      {
        Fail("the appended array at offset " + std::to_string(spans[i].first) + " takes " +
          std::to_string(spans[i].second - spans[i].first) + unit + ", but the next one starts at " +
          std::to_string(spans[i + 1].first));
      }
    }
    if (spans.front().first != 0)
    {
      Fail("the appended data holds " + std::to_string(spans.front().first) + unit +
        " before its first array");
    }
    const std::uint64_t last = spans.back().second;
    if (appendedEncoding == "raw")
    {
      const auto close = appendedRaw.rfind("</AppendedData>");
      if (close == std::string_view::npos || last > close)
      {
        Fail("the last appended array runs past the end of the appended data", Failure::PrematureEnd);
      }
      const std::string_view gap = appendedRaw.substr(static_cast<std::size_t>(last), close - last);
      const bool blank = std::all_of(gap.begin(), gap.end(),
        [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; });
      if (!blank)
      {
        Fail("the appended data holds " + std::to_string(gap.size()) +
          " bytes after its last array (a payload is longer than its header says)");
      }
      if (gap.empty() || (gap.front() != '\n' && gap.front() != '\r'))
      {
        Fail("the appended arrays end " + std::to_string(gap.size()) +
            " bytes before </AppendedData>, inside its indentation (a payload is shorter than "
            "its header says)",
          Failure::PrematureEnd);
      }
    }
    else if (last != appendedText.size())
    {
      Fail("the appended data holds " + std::to_string(appendedText.size() - last) +
        " base64 characters after its last array");
    }
  }
  // The bounds must be finite numbers (origin + extent x spacing).
  for (int a = 0; a < 3; ++a)
  {
    for (int b = 0; b < 2; ++b)
    {
      if (!std::isfinite(origin[a] + static_cast<double>(whole[2 * a + b]) * spacing[a]))
      {
        Fail("the bounds overflow (spacing " + FormatAll(spacing) + ", origin " + FormatAll(origin) + ")");
      }
    }
  }
  d.Kind = FileKind::VTI;
  for (int a = 0; a < 3; ++a)
  {
    d.Dimensions[a] = static_cast<int>(whole[2 * a + 1] - whole[2 * a] + 1);
    d.Spacing[a] = spacing[a];
    d.Origin[a] = origin[a];
    d.WholeExtent[2 * a] = static_cast<int>(whole[2 * a]);
    d.WholeExtent[2 * a + 1] = static_cast<int>(whole[2 * a + 1]);
  }
}
} // namespace detail

//------------------------------------------------------------------------------
/** Pre-checks a NRRD file (attached .nrrd or detached .nhdr). */
inline CheckResult CheckNrrdFile(
  const std::string& path, ImageFileDescription& description, const Inflater* inflater = nullptr)
{
  return detail::Guarded(description,
    [&](ImageFileDescription& d) { detail::CheckNrrd(path, inflater, d); });
}

/** Pre-checks a MetaImage file (.mha with local data or .mhd with a data file). */
inline CheckResult CheckMetaImageFile(
  const std::string& path, ImageFileDescription& description, const Inflater* inflater = nullptr)
{
  return detail::Guarded(description,
    [&](ImageFileDescription& d) { detail::CheckMetaImage(path, inflater, d); });
}

/** Pre-checks a VTK XML image data file (.vti). */
inline CheckResult CheckVTIFile(
  const std::string& path, ImageFileDescription& description, const Inflater* inflater = nullptr)
{
  return detail::Guarded(description,
    [&](ImageFileDescription& d) { detail::CheckVTI(path, inflater, d); });
}

/** Pre-checks `path` as the format `kind` names (sisl: nothing to do here, the sisl reader checks). */
inline CheckResult CheckImageFile(const std::string& path, FileKind kind,
  ImageFileDescription& description, const Inflater* inflater = nullptr)
{
  switch (kind)
  {
    case FileKind::Nrrd:
      return CheckNrrdFile(path, description, inflater);
    case FileKind::MetaImage:
      return CheckMetaImageFile(path, description, inflater);
    case FileKind::VTI:
      return CheckVTIFile(path, description, inflater);
    case FileKind::Sisl:
      description.Kind = FileKind::Sisl;
      return CheckResult{};
    default:
      return CheckResult{ Failure::FileFormat, "the content names no format the suite reads" };
  }
}

}
}

#endif
