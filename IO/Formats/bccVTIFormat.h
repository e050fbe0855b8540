/**
 * bccVTIFormat.h: VTK-free pre-check of VTK XML image data files (.vti): the
 * XML header (bccXML.h), extents and pieces, data arrays, and the exact size
 * of every inline (base64) or appended (raw or base64) payload, compressed
 * blocks included (zlib, lzma, lz4 headers), on the shared rules of
 * bccImageFileChecks.h.
 */
#ifndef bccVTIFormat_h
#define bccVTIFormat_h

#include "bccImageFileChecks.h"
#include "bccXML.h"

namespace bcc
{
namespace files
{
namespace detail
{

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

/**
 * The steps of the pre-check of one .vti file, in order (CheckVTI runs them); what a
 * step learns (the mapped file, the root element and its settings, the ImageData
 * element, the arrays, the appended spans) is kept for the steps after it.
 */
struct VTIChecker
{
  const std::string& path;
  ImageFileDescription& d;
  // Mapped, not read: the pre-check touches the header and the array headers, and
  // releases what it scans of a base64 payload, so it holds little of a large file.
  bcc::io::MappedFile mapped;
  std::string_view blob;
  bool appended = false;
  std::string appendedEncoding = "raw";
  std::uint64_t appendedStart = 0;
  std::unique_ptr<XMLElement> root;
  std::string byteOrder;
  std::string headerType;
  Compression compressor = Compression::None;
  const XMLElement* image = nullptr;
  std::vector<std::int64_t> whole;
  std::vector<double> origin, spacing;
  std::vector<const XMLElement*> pieces;
  bool bigEndian = false;
  ArrayBlocks blocks{ nullptr, 4, false, Compression::None, nullptr };
  std::string_view appendedRaw, appendedText; // views into blob
  std::vector<std::pair<const XMLElement*, std::int64_t>> arrays; // count -1: field data
  // [begin, end) of every appended array in the appended section (bytes or base64 characters)
  std::vector<std::pair<std::uint64_t, std::uint64_t>> spans;

  /** Base64Valid in windows of 8 MiB, each released once scanned. */
  bool Valid64(std::string_view text)
  {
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
      this->mapped.Release(part.data(), part.data() + part.size());
    }
    return true;
  }

  /** Maps the file, checks its XML header and finds the AppendedData tag; the XML to parse. */
  std::string MapHead()
  {
    const std::uint64_t size = FileSize(path);
    const std::uint64_t limit = std::min<std::uint64_t>(size, MemoryBudget() + MaxXMLHeader);
    const std::string mapError = this->mapped.Open(path, limit);
    if (!mapError.empty())
    {
      Fail(mapError, Failure::CannotOpen);
    }
    this->blob = this->mapped.View();
    const auto marker = blob.find("<AppendedData");
    const std::string head(marker == std::string::npos ? blob : blob.substr(0, marker));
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
    return text;
  }

  /** The VTKFile root element: type, byte order, header type, compressor, version. */
  void CheckRoot(const std::string& text)
  {
    this->root = XMLParser(text).Parse();
    const std::string* type = root->Attribute("type");
    if (root->Name != "VTKFile" || !type || *type != "ImageData")
    {
      Fail("not a VTK XML image data file (VTKFile type=" + (type ? "'" + *type + "'" : std::string("None")) + ")");
    }
    const std::string* order = root->Attribute("byte_order");
    this->byteOrder = order ? *order : "LittleEndian";
    if (byteOrder != "LittleEndian" && byteOrder != "BigEndian")
    {
      Fail("byte_order '" + byteOrder + "'");
    }
    const std::string* headerTypeAttr = root->Attribute("header_type");
    this->headerType = headerTypeAttr ? *headerTypeAttr : "UInt32";
    if (headerType != "UInt32" && headerType != "UInt64")
    {
      Fail("header_type '" + headerType + "'");
    }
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
  }

  /** The ImageData element: extent, origin, spacing, direction, pieces. */
  void CheckImage()
  {
    const auto images = root->Find("ImageData");
    if (images.size() != 1)
    {
      Fail(std::to_string(images.size()) + " ImageData elements (one expected)");
    }
    this->image = images[0];
    this->whole = Extent("WholeExtent", image->Attribute("WholeExtent"));
    const std::string* originText = image->Attribute("Origin");
    const std::string* spacingText = image->Attribute("Spacing");
    this->origin = Floats("Origin", originText ? *originText : "0 0 0", 3);
    this->spacing =
      PositiveSpacing("Spacing", Floats("Spacing", spacingText ? *spacingText : "1 1 1", 3));
    if (const std::string* direction = image->Attribute("Direction"))
    {
      Floats("Direction", *direction, 9);
    }
    this->pieces = image->Find("Piece");
    if (pieces.empty())
    {
      Fail("no Piece element");
    }
    if (appended && appendedEncoding != "raw" && appendedEncoding != "base64")
    {
      Fail("appended data encoding '" + appendedEncoding + "'");
    }
    this->bigEndian = byteOrder == "BigEndian";
    this->blocks = ArrayBlocks{ &path, headerType == "UInt64" ? 8 : 4, bigEndian, compressor, nullptr };
  }

  /** The appended section: raw bytes from the _ mark on, or its base64 text. */
  void LocateAppended()
  {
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
  }

  /** The arrays of the field data and of every piece; the pieces cover WholeExtent. */
  void CollectArrays()
  {
    std::uint64_t covered = 0;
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
  }

  /** Every array: its type, size and payload, within the memory budget. */
  void CheckArrays()
  {
    long double decoded = 0;
    bool haveScalars = false;
    const std::uint64_t budget = MemoryBudget();
    // [begin, end) of every appended array in the appended section (bytes or base64 characters)
    for (const auto& entry : this->arrays)
    {
      this->CheckArray(entry.first, entry.second, decoded, haveScalars, budget);
    }
  }

  /** One array (`count` tuples, -1: a field array that declares its own). */
  void CheckArray(const XMLElement* array, std::int64_t count, long double& decoded,
    bool& haveScalars, std::uint64_t budget)
  {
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
      this->CheckAppendedArray(array, name, expected);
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
      this->CheckBinaryArray(array, name, expected);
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

  /** An appended array: its offset and payload. */
  void CheckAppendedArray(const XMLElement* array, const std::string& name, std::uint64_t expected)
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
      this->CheckAppendedBase64(name, offset, expected);
    }
  }

  /** An array in base64 appended data, from its offset (in characters). */
  void CheckAppendedBase64(const std::string& name, std::int64_t offset, std::uint64_t expected)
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
      if (!this->Valid64(chars.substr(0, static_cast<std::size_t>(dataChars))))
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
      if (!this->Valid64(chars.substr(0, static_cast<std::size_t>(nchars))))
      {
        Fail("array '" + name + "' is not valid base64");
      }
      spans.emplace_back(
        static_cast<std::uint64_t>(offset), static_cast<std::uint64_t>(offset) + nchars);
    }
  }

  /** An inline binary (base64) array. */
  void CheckBinaryArray(const XMLElement* array, const std::string& name, std::uint64_t expected)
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

  /** The appended arrays tile their section. */
  void CheckSpans()
  {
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
  }

  /** Finite bounds; fills the description. */
  void Describe()
  {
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
};

inline void CheckVTI(const std::string& path, const Inflater* inflater, ImageFileDescription& d)
{
  VTIChecker checker{ path, d };
  checker.CheckRoot(checker.MapHead());
  checker.CheckImage();
  // Compressed blocks are checked by their sizes (count, block sizes, the bytes they
  // take), not inflated: vtkXMLDataParser inflates each block and refuses one that
  // does not decompress to its declared size, so a second inflate here would only
  // double the read time.
  (void)inflater;
  checker.LocateAppended();
  checker.CollectArrays();
  checker.CheckArrays();
  checker.CheckSpans();
  checker.Describe();
}
} // namespace detail

//------------------------------------------------------------------------------
/** Pre-checks a VTK XML image data file (.vti). */
inline CheckResult CheckVTIFile(
  const std::string& path, ImageFileDescription& description, const Inflater* inflater = nullptr)
{
  return detail::Guarded(description,
    [&](ImageFileDescription& d) { detail::CheckVTI(path, inflater, d); });
}

}
}

#endif
