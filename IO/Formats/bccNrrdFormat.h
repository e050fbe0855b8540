/**
 * bccNrrdFormat.h: VTK-free pre-check of NRRD files (attached .nrrd and
 * detached .nhdr headers): the header fields, the type, `kinds` against
 * `dimension` and `sizes`, the geometry and the payload (raw or gzip, exactly
 * one member), on the shared rules of bccImageFileChecks.h.
 */
#ifndef bccNrrdFormat_h
#define bccNrrdFormat_h

#include "bccImageFileChecks.h"

namespace bcc
{
namespace files
{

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

/** The fields of a NRRD header (after its magic line), by lower-case name. */
inline std::map<std::string, std::string> NrrdFields(const std::vector<std::string>& lines)
{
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
  return fields;
}

/**
 * Whether axis 0 of a NRRD holds the components (a 4-dimensional file must say so);
 * checks that the other axes are spatial and a fixed-length kind's sample count.
 */
inline bool NrrdComponentAxis(
  std::int64_t dimension, const std::vector<std::string>& kinds, const std::vector<std::int64_t>& sizes)
{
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
  return componentAxis;
}

/** The byte skip of a NRRD (line skips are refused). */
inline std::int64_t NrrdByteSkip(std::map<std::string, std::string>& fields)
{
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
  return skip;
}

/** The spacing of a NRRD's axis-aligned "space directions" (`text`), axis by axis. */
inline std::vector<double> NrrdSpaceDirections(
  const std::string& text, std::int64_t dimension, bool componentAxis, std::size_t spatial)
{
  // The vectors "(...)" and the words "none", in order.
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
  return norms;
}

/** The axis mins and maxs of a NRRD, if given, are finite. */
inline void NrrdCheckAxisRanges(std::map<std::string, std::string>& fields, bool componentAxis)
{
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
}

inline void CheckNrrd(const std::string& path, const Inflater* inflater, ImageFileDescription& d)
{
  std::uint64_t dataOffset = 0;
  const auto lines = ReadTextHeader(path, [](const std::string& t) { return t.empty(); }, dataOffset);
  std::map<std::string, std::string> fields = NrrdFields(lines);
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
  const bool componentAxis = NrrdComponentAxis(dimension, kinds, sizes);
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
  const std::int64_t skip = NrrdByteSkip(fields);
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
    spacing = NrrdSpaceDirections(fields["space directions"], dimension, componentAxis, spatial);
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
  NrrdCheckAxisRanges(fields, componentAxis);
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
} // namespace detail

//------------------------------------------------------------------------------
/** Pre-checks a NRRD file (attached .nrrd or detached .nhdr). */
inline CheckResult CheckNrrdFile(
  const std::string& path, ImageFileDescription& description, const Inflater* inflater = nullptr)
{
  return detail::Guarded(description,
    [&](ImageFileDescription& d) { detail::CheckNrrd(path, inflater, d); });
}

}
}

#endif
