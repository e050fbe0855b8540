/**
 * bccMetaImageFormat.h: VTK-free pre-check of MetaImage files (.mha with local
 * data, .mhd with a data file): the keys, the type, the geometry and the
 * payload (raw or one zlib stream, CompressedDataSize exact), on the shared
 * rules of bccImageFileChecks.h.
 */
#ifndef bccMetaImageFormat_h
#define bccMetaImageFormat_h

#include "bccImageFileChecks.h"

namespace bcc
{
namespace files
{
namespace detail
{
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

/** The fields of a MetaImage header, by lower-case key (known keys only, each once). */
inline std::map<std::string, std::string> MetFields(const std::vector<std::string>& lines)
{
  static const std::set<std::string> known = { "Comment", "ObjectType", "ObjectSubType",
    "TransformType", "NDims", "Name", "ID", "ParentID", "CompressedData", "CompressedDataSize",
    "BinaryData", "BinaryDataByteOrderMSB", "ElementByteOrderMSB", "Color", "Position", "Offset",
    "Origin", "Orientation", "Rotation", "TransformMatrix", "CenterOfRotation",
    "AnatomicalOrientation", "ElementSpacing", "DimSize", "HeaderSize", "Modality", "SequenceID",
    "ElementMin", "ElementMax", "ElementNumberOfChannels", "ElementSize", "ElementType",
    "ElementDataFile", "AcquisitionDate", "DistanceUnits" };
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
  return fields;
}

/**
 * The spacing, origin, orientation and element range keys of a MetaImage: the
 * spacing and origin they give (`spacing` and `origin` hold the defaults).
 */
inline void MetGeometry(std::map<std::string, std::string>& fields, std::int64_t ndims,
  std::vector<double>& spacing, std::vector<double>& origin)
{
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
}

inline void CheckMetaImage(const std::string& path, const Inflater* inflater, ImageFileDescription& d)
{
  std::uint64_t dataOffset = 0;
  const auto lines = ReadTextHeader(path,
    [](const std::string& t) {
      const std::string s = Lower(Trim(t));
      return StartsWith(s, "elementdatafile") && Trim(s.substr(15)).compare(0, 1, "=") == 0;
    },
    dataOffset);
  std::map<std::string, std::string> fields = MetFields(lines);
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
  std::vector<double> origin(static_cast<std::size_t>(ndims), 0.0);
  MetGeometry(fields, ndims, spacing, origin);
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

/** Pre-checks a MetaImage file (.mha with local data or .mhd with a data file). */
inline CheckResult CheckMetaImageFile(
  const std::string& path, ImageFileDescription& description, const Inflater* inflater = nullptr)
{
  return detail::Guarded(description,
    [&](ImageFileDescription& d) { detail::CheckMetaImage(path, inflater, d); });
}

}
}

#endif
