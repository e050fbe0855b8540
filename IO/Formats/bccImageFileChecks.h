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

#include "bccFileAccess.h"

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

}
}

#endif
