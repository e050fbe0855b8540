/**
 * bccSidecar.h: VTK-free reading and writing of the JSON sidecars that carry
 * what raw and sisl files do not record (docs/formats.md, "Sidecars").
 *
 * A sidecar is `<file>.json` beside `<file>`: a JSON object with "format"
 * ("vtkbcc-raw" or "vtkbcc-sisl"), "version" 1, the geometry and element type
 * (raw: also lattice, dims, components, byte order, header size, layout) and
 * "file_size", the size in bytes of the file it was written for. Readers use
 * file_size to tell a stale sidecar (one left beside a file that was
 * rewritten without it) from the file's own, and warn when they disagree.
 *
 * The JSON parser accepts what Python's json module writes (including NaN and
 * Infinity, which the validation then refuses); the validation gives the same
 * reasons as vtkbcc.io (e.g. "components must be 1 to 256").
 */
#ifndef bccSidecar_h
#define bccSidecar_h

#include "bccFileAccess.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace bcc
{
namespace sidecar
{

constexpr const char* RawFormat = "vtkbcc-raw";
constexpr const char* SislFormat = "vtkbcc-sisl";
constexpr int Version = 1;
constexpr std::size_t MaxSidecarBytes = 1u << 20;
/** Values of the BCCCartesianGrid record a sidecar may carry ("cartesian_grid"). */
constexpr std::size_t CartesianGridValues = 22;

/**
 * The sidecar of `file`: `<file>.json` beside the file a symbolic link
 * points to (bcc::io::FollowLinks), where the writers put it and vtkbcc.io
 * looks for it.
 */
inline std::string PathOf(const std::string& file)
{
  return bcc::io::FollowLinks(file) + ".json";
}

/** A parsed JSON value. */
struct Value
{
  enum Kind
  {
    Null,
    Bool,
    Number,
    String,
    Array,
    Object
  } Type = Null;
  bool Boolean = false;
  double Real = 0.0;
  bool Integral = false; // written without fraction or exponent
  std::string Text;
  std::vector<Value> Items;
  std::map<std::string, Value> Members;
};

namespace detail
{
class Parser
{
public:
  explicit Parser(const std::string& text)
    : Text(text)
  {
  }
  bool Parse(Value& value, std::string& error)
  {
    if (!this->ParseValue(value, 0))
    {
      error = this->Error;
      return false;
    }
    this->Space();
    if (this->Position != this->Text.size())
    {
      error = "junk after the JSON value at byte " + std::to_string(this->Position);
      return false;
    }
    return true;
  }

private:
  bool Fail(const std::string& what)
  {
    this->Error = what + " at byte " + std::to_string(this->Position);
    return false;
  }
  void Space()
  {
    while (this->Position < this->Text.size() &&
      (this->Text[this->Position] == ' ' || this->Text[this->Position] == '\t' ||
        this->Text[this->Position] == '\n' || this->Text[this->Position] == '\r'))
    {
      ++this->Position;
    }
  }
  bool Word(const char* word)
  {
    const std::size_t n = std::char_traits<char>::length(word);
    if (this->Text.compare(this->Position, n, word) == 0)
    {
      this->Position += n;
      return true;
    }
    return false;
  }
  bool ParseString(std::string& out)
  {
    ++this->Position; // the opening quote
    while (this->Position < this->Text.size())
    {
      const char c = this->Text[this->Position++];
      if (c == '"')
      {
        return true;
      }
      if (static_cast<unsigned char>(c) < 0x20)
      {
        return this->Fail("a control character in a string");
      }
      if (c != '\\')
      {
        out += c;
        continue;
      }
      if (this->Position >= this->Text.size())
      {
        break;
      }
      const char e = this->Text[this->Position++];
      switch (e)
      {
        case '"':
        case '\\':
        case '/':
          out += e;
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u':
        {
          if (this->Position + 4 > this->Text.size())
          {
            return this->Fail("a truncated \\u escape");
          }
          char* end = nullptr;
          const std::string hex = this->Text.substr(this->Position, 4);
          const long code = std::strtol(hex.c_str(), &end, 16);
          if (!end || *end != '\0')
          {
            return this->Fail("a malformed \\u escape");
          }
          this->Position += 4;
          if (code < 0x80)
          {
            out += static_cast<char>(code);
          }
          else if (code < 0x800)
          {
            out += static_cast<char>(0xc0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3f));
          }
          else
          {
            out += static_cast<char>(0xe0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3f));
            out += static_cast<char>(0x80 | (code & 0x3f));
          }
          break;
        }
        default:
          return this->Fail("an unknown escape");
      }
    }
    return this->Fail("an unterminated string");
  }
  bool ParseValue(Value& v, int depth)
  {
    if (depth > 32)
    {
      return this->Fail("values nested too deeply");
    }
    this->Space();
    if (this->Position >= this->Text.size())
    {
      return this->Fail("a value was expected");
    }
    const char c = this->Text[this->Position];
    if (c == '{')
    {
      v.Type = Value::Object;
      ++this->Position;
      this->Space();
      if (this->Word("}"))
      {
        return true;
      }
      while (true)
      {
        this->Space();
        if (this->Position >= this->Text.size() || this->Text[this->Position] != '"')
        {
          return this->Fail("a member name was expected");
        }
        std::string key;
        if (!this->ParseString(key))
        {
          return false;
        }
        this->Space();
        if (!this->Word(":"))
        {
          return this->Fail("':' was expected");
        }
        Value member;
        if (!this->ParseValue(member, depth + 1))
        {
          return false;
        }
        v.Members[key] = std::move(member);
        this->Space();
        if (this->Word(","))
        {
          continue;
        }
        if (this->Word("}"))
        {
          return true;
        }
        return this->Fail("',' or '}' was expected");
      }
    }
    if (c == '[')
    {
      v.Type = Value::Array;
      ++this->Position;
      this->Space();
      if (this->Word("]"))
      {
        return true;
      }
      while (true)
      {
        Value item;
        if (!this->ParseValue(item, depth + 1))
        {
          return false;
        }
        v.Items.push_back(std::move(item));
        this->Space();
        if (this->Word(","))
        {
          continue;
        }
        if (this->Word("]"))
        {
          return true;
        }
        return this->Fail("',' or ']' was expected");
      }
    }
    if (c == '"')
    {
      v.Type = Value::String;
      return this->ParseString(v.Text);
    }
    if (this->Word("true") || this->Word("false"))
    {
      v.Type = Value::Bool;
      v.Boolean = this->Text[this->Position - 1] == 'e' && this->Text[this->Position - 2] == 'u';
      return true;
    }
    if (this->Word("null"))
    {
      v.Type = Value::Null;
      return true;
    }
    v.Type = Value::Number;
    if (this->Word("NaN"))
    {
      v.Real = std::numeric_limits<double>::quiet_NaN();
      return true;
    }
    if (this->Word("Infinity"))
    {
      v.Real = std::numeric_limits<double>::infinity();
      return true;
    }
    if (this->Word("-Infinity"))
    {
      v.Real = -std::numeric_limits<double>::infinity();
      return true;
    }
    const std::size_t start = this->Position;
    while (this->Position < this->Text.size() &&
      std::string("+-0123456789.eE").find(this->Text[this->Position]) != std::string::npos)
    {
      ++this->Position;
    }
    const std::string number = this->Text.substr(start, this->Position - start);
    char* end = nullptr;
    v.Real = std::strtod(number.c_str(), &end);
    if (number.empty() || !end || *end != '\0')
    {
      return this->Fail("a value was expected");
    }
    v.Integral = number.find_first_of(".eE") == std::string::npos;
    return true;
  }

  const std::string& Text;
  std::size_t Position = 0;
  std::string Error;
};

inline std::string Repr(const Value& v)
{
  std::ostringstream out;
  switch (v.Type)
  {
    case Value::Null:
      return "None";
    case Value::Bool:
      return v.Boolean ? "True" : "False";
    case Value::Number:
      if (std::isnan(v.Real))
      {
        return "nan";
      }
      if (std::isinf(v.Real))
      {
        return v.Real > 0 ? "inf" : "-inf";
      }
      out << std::setprecision(17) << v.Real;
      return out.str();
    case Value::String:
      return "'" + v.Text + "'";
    case Value::Array:
    {
      out << "[";
      for (std::size_t i = 0; i < v.Items.size(); ++i)
      {
        out << (i ? ", " : "") << Repr(v.Items[i]);
      }
      out << "]";
      return out.str();
    }
    default:
      return "{...}";
  }
}

/** An integer in [low, high] (an integral number), or an error "NAME must be ...". */
inline bool Integer(const std::string& name, const Value& v, double low, double high,
  std::int64_t& out, std::string& error)
{
  if (v.Type != Value::Number || !std::isfinite(v.Real) || v.Real != std::floor(v.Real))
  {
    error = name + " must be an integer, got " + Repr(v);
    return false;
  }
  if (v.Real < low || v.Real > high)
  {
    std::ostringstream range;
    range << std::setprecision(20) << low << " to " << high;
    error = name + " must be " + range.str() + ", got " + Repr(v);
    return false;
  }
  out = static_cast<std::int64_t>(v.Real);
  return true;
}

inline bool Triple(const std::string& name, const Value& v, bool integers, double out[3],
  std::string& error)
{
  if (v.Type != Value::Array || v.Items.size() != 3)
  {
    error = name + " must be three numbers, got " + Repr(v);
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    const Value& item = v.Items[static_cast<std::size_t>(a)];
    if (integers)
    {
      std::int64_t n = 0;
      if (!Integer(name, item, 1, 2147483647.0, n, error))
      {
        return false;
      }
      out[a] = static_cast<double>(n);
    }
    else
    {
      if (item.Type != Value::Number || !std::isfinite(item.Real))
      {
        error = name + " must be a finite number, got " + Repr(item);
        return false;
      }
      out[a] = item.Real;
    }
  }
  return true;
}
} // namespace detail

/** What a sidecar says (the raw keys are unset in a sisl sidecar). */
struct Sidecar
{
  std::string Format; // RawFormat or SislFormat
  std::string Lattice = "bcc";
  int Dimensions[3] = { 0, 0, 0 };
  std::string ScalarType; // int8 ... float64, "" when not given
  int Components = 1;
  std::string ByteOrder = "little";
  std::int64_t HeaderSize = 0;
  std::string Layout = "interleaved";
  bool HasSpacing = false;
  double Spacing[3] = { 1.0, 1.0, 0.5 };
  bool HasOrigin = false;
  double Origin[3] = { 0.0, 0.0, 0.0 };
  std::string ArrayName = "Scalars";
  std::int64_t FileSize = -1; // -1: not recorded (sidecars written before file_size)
  std::vector<double> CartesianGrid; // the BCCCartesianGrid record, empty when none
};

/** Bytes of a sidecar scalar type name (and its aliases); 0 for an unknown name. */
inline int ElementSizeOf(const std::string& name)
{
  static const std::map<std::string, int> sizes = { { "int8", 1 }, { "uint8", 1 },
    { "int16", 2 }, { "uint16", 2 }, { "int32", 4 }, { "uint32", 4 }, { "float32", 4 },
    { "float64", 8 }, { "int64", 8 }, { "uint64", 8 }, { "char", 1 }, { "schar", 1 }, { "signed char", 1 }, { "uchar", 1 },
    { "unsigned char", 1 }, { "short", 2 }, { "ushort", 2 }, { "unsigned short", 2 },
    { "int", 4 }, { "uint", 4 }, { "unsigned int", 4 }, { "float", 4 }, { "double", 8 } };
  const auto it = sizes.find(name);
  return it == sizes.end() ? 0 : it->second;
}

/** The canonical name of a scalar type name or alias ("" when unknown). */
inline std::string CanonicalScalarType(const std::string& name)
{
  static const std::map<std::string, std::string> aliases = { { "char", "int8" },
    { "schar", "int8" }, { "signed char", "int8" }, { "uchar", "uint8" },
    { "unsigned char", "uint8" }, { "short", "int16" }, { "ushort", "uint16" },
    { "unsigned short", "uint16" }, { "int", "int32" }, { "uint", "uint32" },
    { "unsigned int", "uint32" }, { "float", "float32" }, { "double", "float64" } };
  const auto it = aliases.find(name);
  if (it != aliases.end())
  {
    return it->second;
  }
  return ElementSizeOf(name) ? name : std::string();
}

namespace detail
{
/** The member `key` of `root`; null when it is absent or a JSON null. */
inline const Value* MemberOf(const Value& root, const char* key)
{
  const auto it = root.Members.find(key);
  return it == root.Members.end() || it->second.Type == Value::Null ? nullptr : &it->second;
}

/**
 * The keys of a raw file's sidecar (dims, scalar_type, components,
 * header_size, and the values of lattice, byte_order and layout) into `s`;
 * false with the reason in `why`.
 */
inline bool ValidateRawKeys(const Value& root, Sidecar& s, std::string& why)
{
  const Value* dims = MemberOf(root, "dims");
  if (!dims || s.ScalarType.empty())
  {
    why = std::string("a .raw file needs ") +
      (!dims && s.ScalarType.empty() ? "dims and scalar_type"
                                     : !dims ? "dims" : "scalar_type") +
      " (give them as read options or in a .json sidecar)";
    return false;
  }
  double d[3];
  if (!detail::Triple("dims", *dims, true, d, why))
  {
    return false;
  }
  for (int a = 0; a < 3; ++a)
  {
    s.Dimensions[a] = static_cast<int>(d[a]);
  }
  std::int64_t n = 1;
  if (const Value* c = MemberOf(root, "components"))
  {
    if (!detail::Integer("raw components", *c, 1, 256, n, why))
    {
      return false;
    }
  }
  s.Components = static_cast<int>(n);
  if (const Value* h = MemberOf(root, "header_size"))
  {
    if (!detail::Integer("raw header_size", *h, 0, 4611686018427387904.0, s.HeaderSize, why))
    {
      return false;
    }
  }
  if (s.Lattice != "bcc" && s.Lattice != "cc")
  {
    why = "raw lattice must be 'bcc' or 'cc', got '" + s.Lattice + "'";
    return false;
  }
  if (s.ByteOrder != "little" && s.ByteOrder != "big")
  {
    why = "raw byte_order must be one of little, big, got '" + s.ByteOrder + "'";
    return false;
  }
  if (s.Layout != "interleaved" && s.Layout != "cosets")
  {
    why = "raw layout must be one of interleaved, cosets, got '" + s.Layout + "'";
    return false;
  }
  if (s.Lattice == "cc")
  {
    s.Spacing[2] = 1.0;
  }
  return true;
}

/**
 * The keys every sidecar may carry after its format's own (spacing, origin,
 * cartesian_grid, file_size) into `s`; `raw` for a raw file's sidecar; false
 * with the reason in `why`.
 */
inline bool ValidateCommonKeys(const Value& root, bool raw, Sidecar& s, std::string& why)
{
  if (const Value* v = MemberOf(root, "spacing"))
  {
    if (!detail::Triple("spacing", *v, false, s.Spacing, why))
    {
      return false;
    }
    for (double x : s.Spacing)
    {
      if (!(x > 0.0))
      {
        why = "spacing must be positive, got " + detail::Repr(*v);
        return false;
      }
    }
    s.HasSpacing = true;
  }
  if (const Value* v = MemberOf(root, "origin"))
  {
    if (!detail::Triple("origin", *v, false, s.Origin, why))
    {
      return false;
    }
    s.HasOrigin = true;
  }
  if (const Value* v = MemberOf(root, "cartesian_grid"))
  {
    // The BCCCartesianGrid field-data record (vtkBCCImageData::
    // GetCartesianGridArrayName): its values, the record's version first.
    if (raw && s.Lattice != "bcc")
    {
      why = "cartesian_grid describes the grid a BCC volume was resampled from; "
            "a Cartesian raw file has none";
      return false;
    }
    if (v->Type != Value::Array || v->Items.size() != CartesianGridValues)
    {
      why = "cartesian_grid must be " + std::to_string(CartesianGridValues) +
        " numbers, got " + detail::Repr(*v);
      return false;
    }
    for (const Value& item : v->Items)
    {
      if (item.Type != Value::Number || !std::isfinite(item.Real))
      {
        why = "cartesian_grid must be finite numbers, got " + detail::Repr(item);
        return false;
      }
      s.CartesianGrid.push_back(item.Real);
    }
    if (s.CartesianGrid[0] != 1.0)
    {
      why = "cartesian_grid must start with its version 1, got " + detail::Repr(v->Items[0]);
      return false;
    }
  }
  if (const Value* v = MemberOf(root, "file_size"))
  {
    if (!detail::Integer("file_size", *v, 0, 9.0e18, s.FileSize, why))
    {
      return false;
    }
  }
  return true;
}

/**
 * Validates a parsed sidecar `root` into `s`; `label` names it in the
 * reasons ("sidecar <path>" or "read options"). Strict: the version is the
 * integer 1, numbers are numbers, no key is null.
 */
inline bool Validate(const Value& root, const std::string& label, Sidecar& s, std::string& error)
{
  const Value* format = MemberOf(root, "format");
  if (root.Type != Value::Object || !format || format->Type != Value::String ||
    (format->Text != RawFormat && format->Text != SislFormat))
  {
    error = label + " is not a vtkbcc sidecar (no \"format\": \"" + RawFormat + "\" or \"" +
      SislFormat + "\")";
    return false;
  }
  s = Sidecar();
  s.Format = format->Text;
  const bool raw = s.Format == RawFormat;
  const auto fail = [&](const std::string& why) {
    error = label + ": " + why;
    return false;
  };
  // Strict: the version is the integer 1, and no key is null (a null is not "unset").
  for (const auto& entry : root.Members)
  {
    if (entry.second.Type == Value::Null)
    {
      return fail(entry.first + " must not be null");
    }
  }
  const auto version = root.Members.find("version");
  if (version == root.Members.end())
  {
    return fail("it has no \"version\" (the suite writes \"version\": 1)");
  }
  if (version->second.Type != Value::Number || !version->second.Integral ||
    version->second.Real != Version)
  {
    return fail("version must be the integer 1, got " + detail::Repr(version->second));
  }
  const auto text_of = [&](const char* key, std::string& out) {
    const Value* v = MemberOf(root, key);
    if (!v)
    {
      return true;
    }
    if (v->Type != Value::String)
    {
      error = label + ": " + (raw ? "raw " : "") + key +
        " must be a string, got " + detail::Repr(*v);
      return false;
    }
    out = v->Text;
    return true;
  };
  if (!text_of("lattice", s.Lattice) || !text_of("scalar_type", s.ScalarType) ||
    !text_of("byte_order", s.ByteOrder) || !text_of("layout", s.Layout) ||
    !text_of("array_name", s.ArrayName))
  {
    return false;
  }
  if (!s.ScalarType.empty())
  {
    const std::string canonical = CanonicalScalarType(s.ScalarType);
    if (canonical.empty())
    {
      return fail("unknown scalar type '" + s.ScalarType + "'");
    }
    s.ScalarType = canonical;
  }
  std::string why;
  if ((raw && !ValidateRawKeys(root, s, why)) || !ValidateCommonKeys(root, raw, s, why))
  {
    return fail(why);
  }
  return true;
}

/** The keys read options may set for a sidecar of `format` (RawFormat or SislFormat). */
inline const std::vector<std::string>& OptionKeys(const std::string& format)
{
  static const std::vector<std::string> raw = { "lattice", "dims", "scalar_type", "components",
    "byte_order", "header_size", "layout", "spacing", "origin", "array_name" };
  static const std::vector<std::string> sisl = { "scalar_type", "spacing", "origin",
    "array_name" };
  return format == RawFormat ? raw : sisl;
}
} // namespace detail

/**
 * Reads and validates the sidecar of `file` (when `useFile`), with the read
 * options `options` over it: a JSON object of sidecar keys (those of
 * OptionKeys(format), e.g. {"dims": [9, 8, 14], "scalar_type": "uint16"})
 * that replace the sidecar's values or, without a sidecar, describe the file
 * as a sidecar of `format` would. The merged description is validated by the
 * same rules (one parser for sidecars and options). Returns false when there
 * is neither a sidecar nor options (`error` empty) or when either is
 * unreadable or invalid (`error` says why: "sidecar <path>: ..." for the
 * sidecar, "read options: ..." for the options).
 */
inline bool Read(const std::string& file, Sidecar& s, std::string& error,
  const std::string& options = std::string(), const std::string& format = std::string(),
  bool useFile = true)
{
  error.clear();
  const std::string path = PathOf(file);
  Value root;
  bool found = false;
  if (useFile)
  {
    std::string text;
    bool missing = false;
    const std::string unreadable = bcc::io::ReadRegularFile(path, MaxSidecarBytes, text, missing);
    if (!missing)
    {
      if (!unreadable.empty())
      {
        error = "cannot read sidecar " + path + ": " + unreadable;
        return false;
      }
      if (text.size() > MaxSidecarBytes)
      {
        error = "sidecar " + path + " is longer than 1 MiB";
        return false;
      }
      std::string why;
      if (!detail::Parser(text).Parse(root, why))
      {
        error = "cannot read sidecar " + path + ": " + why;
        return false;
      }
      if (!detail::Validate(root, "sidecar " + path, s, error))
      {
        return false;
      }
      found = true;
    }
  }
  if (options.empty())
  {
    return found;
  }
  Value given;
  std::string why;
  if (options.size() > MaxSidecarBytes || !detail::Parser(options).Parse(given, why) ||
    given.Type != Value::Object)
  {
    error = "read options: " + (why.empty() ? std::string("not a JSON object") : why);
    return false;
  }
  if (!found)
  {
    root = Value();
    root.Type = Value::Object;
    root.Members["format"].Type = Value::String;
    root.Members["format"].Text = format == SislFormat ? SislFormat : RawFormat;
    root.Members["version"].Type = Value::Number;
    root.Members["version"].Real = Version;
    root.Members["version"].Integral = true;
  }
  const std::string merged = root.Members["format"].Text;
  const auto& keys = detail::OptionKeys(merged);
  std::string unknown;
  for (const auto& entry : given.Members)
  {
    if (std::find(keys.begin(), keys.end(), entry.first) == keys.end())
    {
      unknown += (unknown.empty() ? "" : ", ") + entry.first;
    }
    root.Members[entry.first] = entry.second;
  }
  if (!unknown.empty())
  {
    std::string known;
    for (const auto& k : keys)
    {
      known += (known.empty() ? "" : ", ") + k;
    }
    error = std::string("read options: unknown ") + (merged == RawFormat ? "raw" : ".sisl") +
      " option(s) " + unknown + " (known: " + known + ")";
    return false;
  }
  const std::int64_t fileSize = found ? s.FileSize : -1; // recorded by the sidecar only
  if (!detail::Validate(root, "read options", s, error))
  {
    return false;
  }
  s.FileSize = fileSize;
  return true;
}

/** The "format" of the sidecar of `file` ("" when there is none or it is not JSON with one). */
inline std::string FormatOf(const std::string& file)
{
  std::string text;
  bool missing = false;
  if (!bcc::io::ReadRegularFile(PathOf(file), MaxSidecarBytes, text, missing).empty())
  {
    return "";
  }
  Value root;
  std::string error;
  if (text.size() > MaxSidecarBytes || !detail::Parser(text).Parse(root, error) ||
    root.Type != Value::Object)
  {
    return "";
  }
  const auto it = root.Members.find("format");
  return it != root.Members.end() && it->second.Type == Value::String ? it->second.Text : "";
}

/** The JSON text of a sidecar (the keys vtkbcc.io.write writes, plus file_size). */
inline std::string Format(const Sidecar& s)
{
  std::ostringstream out;
  out << std::setprecision(17);
  const auto triple = [&](const double v[3]) {
    out << "[" << v[0] << ", " << v[1] << ", " << v[2] << "]";
  };
  out << "{\n  \"format\": \"" << s.Format << "\",\n  \"version\": " << Version << ",\n";
  if (s.Format == RawFormat)
  {
    out << "  \"lattice\": \"" << s.Lattice << "\",\n  \"dims\": [" << s.Dimensions[0] << ", "
        << s.Dimensions[1] << ", " << s.Dimensions[2] << "],\n";
  }
  out << "  \"scalar_type\": \"" << s.ScalarType << "\",\n";
  if (s.Format == RawFormat)
  {
    out << "  \"components\": " << s.Components << ",\n  \"byte_order\": \"" << s.ByteOrder
        << "\",\n  \"header_size\": " << s.HeaderSize << ",\n  \"layout\": \"" << s.Layout
        << "\",\n";
  }
  out << "  \"spacing\": ";
  triple(s.Spacing);
  out << ",\n  \"origin\": ";
  triple(s.Origin);
  std::string name;
  for (char c : s.ArrayName)
  {
    if (c == '"' || c == '\\')
    {
      name += '\\';
      name += c;
    }
    else if (static_cast<unsigned char>(c) < 0x20)
    {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned>(c));
      name += escaped;
    }
    else
    {
      name += c;
    }
  }
  out << ",\n  \"array_name\": \"" << name << "\",\n";
  if (!s.CartesianGrid.empty())
  {
    out << "  \"cartesian_grid\": [";
    for (std::size_t i = 0; i < s.CartesianGrid.size(); ++i)
    {
      out << (i ? ", " : "") << s.CartesianGrid[i];
    }
    out << "],\n";
  }
  out << "  \"file_size\": " << s.FileSize << "\n}\n";
  return out.str();
}

}
}

#endif
