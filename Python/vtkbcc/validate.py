"""Strict pre-checks of the files the suite hands to stock VTK readers.

VTK-free (standard library only). ``sniff(path)`` names a file's format by
its content (sisl magic, NRRD magic, MetaImage keys, VTK XML image header)
and only then by its extension; ``check(path, fmt)`` parses the header of a
NRRD (.nrrd/.nhdr), MetaImage (.mha/.mhd) or VTK XML image (.vti) file with
its own small parser and raises :class:`InvalidFile` (a ValueError) with the
reason for anything a stock reader would crash on, hang on or read wrongly:

- header: NUL bytes, over-long headers or lines, missing or repeated fields;
- dimension counts outside 1-3 (4 only when the first axis is declared as
  components), sizes <= 0 or >= 2^31, size products over the memory budget;
- unknown, string, block or ID scalar types; component counts < 1 or > 256;
- NaN/Inf/zero/negative spacing, NaN/Inf origin and directions;
- VTI extents inverted or past 2^31, pieces outside the whole extent or not
  covering it, arrays whose size does not match their piece;
- payloads shorter or longer than the header declares; gzip/zlib/lzma
  payloads are decompressed (bounded by the expected size) and checked.

Its C++ counterpart for C++ and ParaView users is Core/bccImageFileChecks.h
(used by vtkBCCImageFileReader): the same rules and reasons, kept in step by
the tests (Testing/Core/TestImageFileChecks.cxx and
Testing/Cxx/TestBCCImageFileReader.cxx expect the reasons of
Testing/Python/test_corrupt_files.py; ``python3 -m vtkbcc fuzz
--checked-reader`` counts the cases where the two disagree).

Returns a dict with what the header declares ("dims", "components",
"scalar_type", "spacing", "origin"), which :func:`vtkbcc.io.read` compares
with the reader's output. The memory budget (bytes) is
``VTKBCC_MEMORY_BUDGET`` from the environment, 4 GiB by default.
"""
import base64
import lzma
import math
import os
import re
import struct
import xml.etree.ElementTree as ElementTree
import zlib

__all__ = ["InvalidFile", "sniff", "check", "memory_budget", "MAX_COMPONENTS"]

MAX_COMPONENTS = 256
MAX_HEADER = 1 << 20          # bytes of a NRRD / MetaImage header
MAX_LINE = 1 << 16            # bytes of one header line
MAX_XML_HEADER = 64 << 20     # bytes of a VTI file before its appended data
MAX_EXTENT = 2 ** 31 - 1


class InvalidFile(ValueError):
    """A file that the suite refuses before any VTK reader sees it (``reason`` says why)."""

    def __init__(self, message, reason=None):
        super().__init__(message)
        self.reason = reason or message


def memory_budget():
    """Largest decoded volume (bytes) a read may allocate."""
    text = os.environ.get("VTKBCC_MEMORY_BUDGET")
    if text:
        try:
            value = int(text)
            if value > 0:
                return value
        except ValueError:
            pass
    return 4 << 30


def _fail(path, reason):
    raise InvalidFile("invalid file %s: %s" % (path, reason), reason)


# ----------------------------------------------------------------------------
# Sniffing
_MHA_KEY = re.compile(rb"^\s*(ObjectType|NDims|DimSize|ElementType|ElementDataFile|"
                      rb"Comment|ObjectSubType|TransformType|BinaryData)\s*=", re.I)


def sniff(path):
    """The format extension a file's content says (".sisl", ".nrrd", ".mha", ".vti"), or None."""
    try:
        with open(path, "rb") as stream:
            head = stream.read(512)
    except OSError:
        return None
    if head[:4] in (b"BBCC", b"CCBB"):
        return ".sisl"
    if head.startswith(b"NRRD000"):
        return ".nrrd"
    stripped = head.lstrip(b"\xef\xbb\xbf \t\r\n")
    if stripped.startswith(b"<?xml") or stripped.startswith(b"<VTKFile"):
        if re.search(rb"<VTKFile[^>]*type\s*=\s*\"ImageData\"", head) or b"<VTKFile" not in head:
            return ".vti"
        return None
    first = stripped.split(b"\n", 1)[0]
    if _MHA_KEY.match(first):
        return ".mha"
    return None


# ----------------------------------------------------------------------------
# Shared helpers
def _number(path, field, text, kind=float):
    try:
        value = kind(text)
    except (TypeError, ValueError, OverflowError):
        _fail(path, "%s: %r is not a number" % (field, text))
    return value


def _finite(path, field, values):
    for v in values:
        if not math.isfinite(v):
            _fail(path, "%s holds a non-finite number (%s)" % (field, " ".join(map(str, values))))
    return values


def _positive_spacing(path, field, values):
    _finite(path, field, values)
    for v in values:
        if not v > 0.0:
            _fail(path, "%s must be positive, got %s" % (field, " ".join(map(str, values))))
    return values


def _check_dims(path, field, dims, element_size, components):
    for n in dims:
        if n < 1:
            _fail(path, "%s must be >= 1, got %s" % (field, " ".join(map(str, dims))))
        if n > MAX_EXTENT:
            _fail(path, "%s %d is past 2^31" % (field, n))
    if not 1 <= components <= MAX_COMPONENTS:
        _fail(path, "%d components (allowed 1-%d)" % (components, MAX_COMPONENTS))
    total = element_size * components
    for n in dims:
        total *= n
    if total > memory_budget():
        _fail(path, "%s x %d components x %d bytes = %d bytes is over the memory budget of %d "
              "bytes (VTKBCC_MEMORY_BUDGET)" % ("x".join(map(str, dims)), components,
                                                element_size, total, memory_budget()))
    return total


def _decompressed_size(path, data, expected, method):
    """Decompress ``data`` (gzip/zlib/lzma), reading at most expected+1 bytes; the size."""
    if method == "gzip":
        decoder = zlib.decompressobj(16 + zlib.MAX_WBITS)
    elif method == "zlib":
        decoder = zlib.decompressobj()
    else:
        decoder = lzma.LZMADecompressor()
    total = 0
    chunk = 1 << 20
    try:
        if method == "lzma":
            pending = data
            while total <= expected:
                out = decoder.decompress(pending, max_length=chunk)
                pending = b""
                total += len(out)
                if decoder.eof or (not out and decoder.needs_input):
                    break
        else:
            pending = data
            while total <= expected:
                out = decoder.decompress(pending, chunk)
                total += len(out)
                pending = decoder.unconsumed_tail
                if decoder.eof or (not out and not pending):
                    break
            if not decoder.eof and total <= expected:
                _fail(path, "the %s payload is truncated (its stream does not end)" % method)
    except (zlib.error, lzma.LZMAError, EOFError) as error:
        _fail(path, "the %s payload is corrupt (%s)" % (method, error))
    return total


def _read_text_header(path, stop):
    """Header bytes of a text format up to the line ``stop`` says ends it; (lines, data offset)."""
    with open(path, "rb") as stream:
        blob = stream.read(MAX_HEADER + 1)
    lines = []
    offset = 0
    while True:
        end = blob.find(b"\n", offset)
        if end < 0:
            if len(blob) > MAX_HEADER:
                _fail(path, "the header is longer than %d bytes" % MAX_HEADER)
            line, offset = blob[offset:], len(blob)
        else:
            line, offset = blob[offset:end], end + 1
        if len(line) > MAX_LINE:
            _fail(path, "a header line is longer than %d bytes" % MAX_LINE)
        if b"\0" in line:
            _fail(path, "the header holds a NUL byte (line %d)" % (len(lines) + 1))
        try:
            text = line.decode("ascii").rstrip("\r")
        except UnicodeDecodeError:
            _fail(path, "the header holds non-ASCII bytes (line %d)" % (len(lines) + 1))
        lines.append(text)
        if stop(text) or end < 0:
            return lines, offset


def _data_file(path, name):
    if not name or "%" in name or name.upper() == "LIST" or " " in name.strip():
        _fail(path, "data file %r is not supported (one file name only)" % name)
    target = os.path.join(os.path.dirname(os.path.abspath(path)), name)
    if not os.path.isfile(target):
        _fail(path, "its data file %s does not exist" % target)
    return target


def _check_payload(path, source, offset, expected, compression, what="payload"):
    """The raw (or decompressed) bytes from ``offset`` of ``source`` must be exactly ``expected``."""
    size = os.path.getsize(source)
    available = size - offset
    if compression is None:
        if available < expected:
            _fail(path, "the %s is shorter than declared: %d bytes, %d expected"
                  % (what, max(available, 0), expected))
        if available > expected:
            _fail(path, "the %s is longer than declared: %d bytes, %d expected"
                  % (what, available, expected))
        return
    if available <= 0:
        _fail(path, "the compressed %s is empty" % what)
    with open(source, "rb") as stream:
        stream.seek(offset)
        data = stream.read()
    got = _decompressed_size(path, data, expected, compression)
    if got != expected:
        _fail(path, "the %s decompresses to %s bytes, %d declared"
              % (what, "more than %d" % expected if got > expected else str(got), expected))


# ----------------------------------------------------------------------------
# NRRD
_NRRD_TYPES = {}
for _names, _size, _kind in (
        (("signed char", "int8", "int8_t"), 1, "int8"),
        (("uchar", "unsigned char", "uint8", "uint8_t"), 1, "uint8"),
        (("short", "short int", "signed short", "signed short int", "int16", "int16_t"), 2, "int16"),
        (("ushort", "unsigned short", "unsigned short int", "uint16", "uint16_t"), 2, "uint16"),
        (("int", "signed int", "int32", "int32_t"), 4, "int32"),
        (("uint", "unsigned int", "uint32", "uint32_t"), 4, "uint32"),
        (("longlong", "long long", "long long int", "signed long long", "signed long long int",
          "int64", "int64_t"), 8, "int64"),
        (("ulonglong", "unsigned long long", "unsigned long long int", "uint64", "uint64_t"),
         8, "uint64"),
        (("float",), 4, "float32"), (("double",), 8, "float64")):
    for _name in _names:
        _NRRD_TYPES[_name] = (_size, _kind)
_NRRD_COMPONENT_KINDS = {"vector", "covariant-vector", "normal", "list", "point", "stub",
                         "scalar", "2-vector", "3-color", "rgb-color", "hsv-color", "xyz-color",
                         "4-color", "rgba-color", "3-vector", "3-gradient", "3-normal",
                         "4-vector", "quaternion", "2d-symmetric-matrix", "2d-masked-symmetric-matrix",
                         "2d-matrix", "2d-masked-matrix", "3d-symmetric-matrix",
                         "3d-masked-symmetric-matrix", "3d-matrix", "3d-masked-matrix", "complex"}


def _nrrd_vector(path, field, text):
    text = text.strip()
    if text == "none":
        return None
    match = re.fullmatch(r"\(([^()]*)\)", text)
    if not match:
        _fail(path, "%s: %r is not a vector" % (field, text))
    return _finite(path, field, [_number(path, field, v) for v in match.group(1).split(",")])


def check_nrrd(path):
    """Pre-check a NRRD file (attached .nrrd or detached .nhdr)."""
    lines, data_offset = _read_text_header(path, lambda text: text == "")
    if not re.fullmatch(r"NRRD000[1-5]", lines[0]):
        _fail(path, "not a NRRD file (magic %r)" % lines[0][:16])
    fields = {}
    for number, line in enumerate(lines[1:], 2):
        if not line or line.startswith("#"):
            continue
        if ":=" in line:
            continue  # key/value pair, not read by VTK
        if ": " not in line:
            _fail(path, "line %d is not 'field: value'" % number)
        key, value = line.split(": ", 1)
        key = key.strip().lower()
        if key in fields:
            _fail(path, "field %r is given twice" % key)
        fields[key] = value.strip()
    attached = "data file" not in fields and "datafile" not in fields
    if attached and lines[-1] != "":
        _fail(path, "the header does not end with an empty line before the data")
    for required in ("type", "dimension", "sizes", "encoding"):
        if required not in fields:
            _fail(path, "the header has no %r field" % required)
    type_name = fields["type"].lower()
    if type_name not in _NRRD_TYPES:
        _fail(path, "unsupported type %r" % fields["type"])
    element_size, kind = _NRRD_TYPES[type_name]
    dimension = _number(path, "dimension", fields["dimension"], int)
    if not 1 <= dimension <= 4:
        _fail(path, "dimension %d (allowed 1-3, or 4 with components first)" % dimension)
    sizes = [_number(path, "sizes", v, int) for v in fields["sizes"].split()]
    if len(sizes) != dimension:
        _fail(path, "sizes has %d values for dimension %d" % (len(sizes), dimension))
    kinds = fields.get("kinds", "").split()
    if kinds and len(kinds) != dimension:
        _fail(path, "kinds has %d values for dimension %d" % (len(kinds), dimension))
    component_axis = False
    if dimension == 4:
        if not kinds or kinds[0].lower() not in _NRRD_COMPONENT_KINDS:
            _fail(path, "a 4-dimensional NRRD needs a first axis of a component kind (kinds: "
                  "vector ... domain domain domain)")
        component_axis = True
    elif kinds and kinds[0].lower() in _NRRD_COMPONENT_KINDS and dimension > 1:
        component_axis = True
    for i, k in enumerate(kinds):
        if i > 0 or not component_axis:
            if k.lower() not in ("domain", "space", "time", "???", "none"):
                _fail(path, "axis %d has the non-spatial kind %r" % (i, k))
    components = sizes[0] if component_axis else 1
    dims = sizes[1:] if component_axis else sizes
    expected = _check_dims(path, "sizes", dims, element_size, components)
    encoding = fields["encoding"].lower()
    if encoding in ("gzip", "gz"):
        compression = "gzip"
    elif encoding == "raw":
        compression = None
    else:
        _fail(path, "unsupported encoding %r (raw or gzip)" % fields["encoding"])
    if element_size > 1 and fields.get("endian", "").lower() not in ("little", "big"):
        _fail(path, "a %d-byte type needs 'endian: little' or 'endian: big'" % element_size)
    for key in ("line skip", "lineskip"):
        if key in fields and _number(path, key, fields[key], int) != 0:
            _fail(path, "line skip is not supported")
    skip = 0
    for key in ("byte skip", "byteskip"):
        if key in fields:
            skip = _number(path, key, fields[key], int)
            if skip < 0:
                _fail(path, "byte skip %d is not supported (>= 0 only)" % skip)
    spatial = dimension - (1 if component_axis else 0)
    spacing = [1.0] * spatial
    if "spacings" in fields:
        values = [_number(path, "spacings", v) for v in fields["spacings"].split()]
        if len(values) != dimension:
            _fail(path, "spacings has %d values for dimension %d" % (len(values), dimension))
        spacing = values[1:] if component_axis else values
        _positive_spacing(path, "spacings", spacing)
    if "space directions" in fields:
        vectors = re.findall(r"\([^()]*\)|none", fields["space directions"])
        if len(vectors) != dimension:
            _fail(path, "space directions has %d vectors for dimension %d" % (len(vectors), dimension))
        norms = []
        for i, text in enumerate(vectors):
            vector = _nrrd_vector(path, "space directions", text)
            if vector is None:
                if not (component_axis and i == 0):
                    _fail(path, "space direction %d is 'none' on a spatial axis" % i)
                continue
            norm = math.sqrt(sum(v * v for v in vector))
            if not norm > 0.0 or not math.isfinite(norm):
                _fail(path, "space direction %d has length %s" % (i, norm))
            axis = len(norms)
            if len(vector) != spatial or any(v != 0.0 for j, v in enumerate(vector) if j != axis):
                _fail(path, "space directions %s are not axis-aligned (rotated volumes are not "
                      "supported)" % fields["space directions"])
            if vector[axis] < 0.0:
                _fail(path, "space direction %d points backwards (not supported)" % i)
            norms.append(norm)
        spacing = norms
    origin = [0.0] * spatial
    if "space origin" in fields:
        origin = _nrrd_vector(path, "space origin", fields["space origin"]) or origin
    for key in ("axis mins", "axismins", "axis maxs", "axismaxs"):
        if key in fields:
            values = [_number(path, key, v) for v in fields[key].split()]
            _finite(path, key, [v for i, v in enumerate(values) if not (component_axis and i == 0)])
    if attached:
        source, offset = path, data_offset + skip
    else:
        source, offset = _data_file(path, fields.get("data file", fields.get("datafile"))), skip
    if compression is not None and skip:
        _fail(path, "byte skip with gzip encoding is not supported")
    _check_payload(path, source, offset, expected, compression)
    if len(origin) != spatial:
        _fail(path, "space origin has %d values for %d axes" % (len(origin), spatial))
    pad = 3 - spatial
    return {"format": "nrrd", "dims": dims + [1] * pad, "components": components,
            "scalar_type": kind, "spacing": spacing + [1.0] * pad, "origin": origin + [0.0] * pad,
            "source": source, "offset": offset, "compression": compression,
            "endian": fields.get("endian", "little").lower(), "nbytes": expected}


def read_payload(declared):
    """The decoded payload bytes of a file check_nrrd() accepted (exactly ``nbytes``)."""
    with open(declared["source"], "rb") as stream:
        stream.seek(declared["offset"])
        if declared["compression"] is None:
            data = stream.read(declared["nbytes"])
        else:
            decoder = zlib.decompressobj(16 + zlib.MAX_WBITS)
            data = decoder.decompress(stream.read(), declared["nbytes"] + 1)
    if len(data) != declared["nbytes"]:
        raise InvalidFile("the payload of %s changed while it was read" % declared["source"])
    return data


# ----------------------------------------------------------------------------
# MetaImage
_MET_TYPES = {
    "MET_CHAR": (1, "int8"), "MET_UCHAR": (1, "uint8"), "MET_SHORT": (2, "int16"),
    "MET_USHORT": (2, "uint16"), "MET_INT": (4, "int32"), "MET_UINT": (4, "uint32"),
    "MET_LONG": (4, "int32"), "MET_ULONG": (4, "uint32"), "MET_LONG_LONG": (8, "int64"),
    "MET_ULONG_LONG": (8, "uint64"), "MET_FLOAT": (4, "float32"), "MET_DOUBLE": (8, "float64"),
}
_MET_KEYS = {k for k in (
    "Comment", "ObjectType", "ObjectSubType", "TransformType", "NDims", "Name", "ID", "ParentID",
    "CompressedData", "CompressedDataSize", "BinaryData", "BinaryDataByteOrderMSB",
    "ElementByteOrderMSB", "Color", "Position", "Offset", "Origin", "Orientation", "Rotation",
    "TransformMatrix", "CenterOfRotation", "AnatomicalOrientation", "ElementSpacing", "DimSize",
    "HeaderSize", "Modality", "SequenceID", "ElementMin", "ElementMax",
    "ElementNumberOfChannels", "ElementSize", "ElementType", "ElementDataFile",
    "AcquisitionDate", "DistanceUnits")}
_MET_BOOLS = {"true": True, "false": False, "1": True, "0": False}


def _met_bool(path, key, fields, default):
    if key.lower() not in fields:
        return default
    value = fields[key.lower()].lower()
    if value not in _MET_BOOLS:
        _fail(path, "%s = %r is not True or False" % (key, fields[key.lower()]))
    return _MET_BOOLS[value]


def check_metaimage(path):
    """Pre-check a MetaImage file (.mha with local data or .mhd with a data file)."""
    lines, data_offset = _read_text_header(
        path, lambda text: re.match(r"\s*ElementDataFile\s*=", text, re.I) is not None)
    fields = {}
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        if "=" not in line:
            _fail(path, "line %d is not 'Key = Value'" % number)
        key, value = line.split("=", 1)
        key = key.strip()
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", key):
            _fail(path, "line %d has the key %r" % (number, key))
        canonical = key.lower()
        if key not in _MET_KEYS:  # MetaIO matches keys case-sensitively
            _fail(path, "unknown MetaImage key %s (line %d)" % (key, number))
        if canonical in fields:
            _fail(path, "key %s is given twice" % key)
        fields[canonical] = value.strip()
    if "elementdatafile" not in fields:
        _fail(path, "the header has no ElementDataFile line")
    object_type = fields.get("objecttype", "Image")
    if object_type.lower() != "image":
        _fail(path, "ObjectType %r is not Image" % object_type)
    if "ndims" not in fields or "dimsize" not in fields or "elementtype" not in fields:
        _fail(path, "the header needs NDims, DimSize and ElementType")
    ndims = _number(path, "NDims", fields["ndims"], int)
    if not 1 <= ndims <= 3:
        _fail(path, "NDims %d (allowed 1-3; components go in ElementNumberOfChannels)" % ndims)
    dims = [_number(path, "DimSize", v, int) for v in fields["dimsize"].split()]
    if len(dims) != ndims:
        _fail(path, "DimSize has %d values for NDims %d" % (len(dims), ndims))
    element_type = fields["elementtype"].upper()
    if element_type not in _MET_TYPES:
        _fail(path, "unsupported ElementType %r" % fields["elementtype"])
    element_size, kind = _MET_TYPES[element_type]
    components = _number(path, "ElementNumberOfChannels",
                         fields.get("elementnumberofchannels", "1"), int)
    expected = _check_dims(path, "DimSize", dims, element_size, components)
    spacing = [1.0] * ndims
    for key in ("elementspacing", "elementsize"):
        if key in fields:
            values = [_number(path, key, v) for v in fields[key].split()]
            if len(values) != ndims:
                _fail(path, "%s has %d values for NDims %d" % (key, len(values), ndims))
            _positive_spacing(path, key, values)
            if key == "elementspacing":
                spacing = values
    origin = [0.0] * ndims
    for key in ("offset", "position", "origin", "centerofrotation"):
        if key in fields:
            values = [_number(path, key, v) for v in fields[key].split()]
            if len(values) != ndims:
                _fail(path, "%s has %d values for NDims %d" % (key, len(values), ndims))
            _finite(path, key, values)
            if key != "centerofrotation":
                origin = values
    for key in ("transformmatrix", "rotation", "orientation"):
        if key in fields:
            values = [_number(path, key, v) for v in fields[key].split()]
            if len(values) != ndims * ndims:
                _fail(path, "%s has %d values for NDims %d" % (key, len(values), ndims))
            _finite(path, key, values)
    for key in ("elementmin", "elementmax"):
        if key in fields:
            _finite(path, key, [_number(path, key, fields[key])])
    if not _met_bool(path, "BinaryData", fields, True):
        _fail(path, "ASCII MetaImage data (BinaryData = False) is not supported")
    for key in ("binarydatabyteordermsb", "elementbyteordermsb"):
        _met_bool(path, key, fields, False)
    compressed = _met_bool(path, "CompressedData", fields, False)
    compressed_size = None
    if "compresseddatasize" in fields:
        compressed_size = _number(path, "CompressedDataSize", fields["compresseddatasize"], int)
        if compressed_size < 1:
            _fail(path, "CompressedDataSize %d is not positive" % compressed_size)
    if compressed and compressed_size is None:
        _fail(path, "CompressedData = True needs CompressedDataSize")
    header_size = 0
    if "headersize" in fields:
        header_size = _number(path, "HeaderSize", fields["headersize"], int)
        if header_size < 0:
            _fail(path, "HeaderSize %d is not supported (>= 0 only)" % header_size)
        if compressed and header_size:
            _fail(path, "HeaderSize with CompressedData is not supported")
    name = fields["elementdatafile"]
    if name.upper() == "LOCAL":
        source, offset = path, data_offset + header_size
    else:
        source, offset = _data_file(path, name), header_size
    if compressed and os.path.getsize(source) - offset != compressed_size:
        _fail(path, "CompressedDataSize %d does not match the %d payload bytes"
              % (compressed_size, os.path.getsize(source) - offset))
    _check_payload(path, source, offset, expected, "zlib" if compressed else None)
    return {"format": "metaimage", "dims": dims + [1] * (3 - ndims), "components": components,
            "scalar_type": kind, "spacing": spacing, "origin": origin}


# ----------------------------------------------------------------------------
# VTK XML image data
_VTK_TYPES = {"Int8": 1, "UInt8": 1, "Int16": 2, "UInt16": 2, "Int32": 4, "UInt32": 4,
              "Int64": 8, "UInt64": 8, "Float32": 4, "Float64": 8}
_COMPRESSORS = {"vtkZLibDataCompressor": "zlib", "vtkLZMADataCompressor": "lzma",
                "vtkLZ4DataCompressor": "lz4"}


def _ints(path, field, text, count):
    values = [_number(path, field, v, int) for v in (text or "").split()]
    if len(values) != count:
        _fail(path, "%s needs %d integers, got %r" % (field, count, text))
    return values


def _floats(path, field, text, count):
    values = [_number(path, field, v) for v in (text or "").split()]
    if len(values) != count:
        _fail(path, "%s needs %d numbers, got %r" % (field, count, text))
    return _finite(path, field, values)


def _extent(path, field, text):
    e = _ints(path, field, text, 6)
    for a in range(3):
        if e[2 * a] > e[2 * a + 1]:
            _fail(path, "%s %s is inverted" % (field, text))
    for v in e:
        if abs(v) > MAX_EXTENT:
            _fail(path, "%s %s is past 2^31" % (field, text))
    if any(e[2 * a + 1] - e[2 * a] + 1 > MAX_EXTENT for a in range(3)):
        _fail(path, "%s %s spans more than 2^31 samples" % (field, text))
    return e


def _extent_points(e):
    return (e[1] - e[0] + 1) * (e[3] - e[2] + 1) * (e[5] - e[4] + 1)


def _extent_cells(e):
    return max(e[1] - e[0], 1) * max(e[3] - e[2], 1) * max(e[5] - e[4], 1)


class _AppendedBlock:
    """The appended data section of a VTI file (raw encoding)."""

    def __init__(self, path, blob, start, header_type, compressor):
        self.path, self.blob, self.start = path, blob, start
        self.word = 8 if header_type == "UInt64" else 4
        self.fmt = "Q" if self.word == 8 else "I"
        self.compressor = compressor

    def _words(self, offset, count, endian):
        end = offset + self.word * count
        if end > len(self.blob):
            _fail(self.path, "an appended array header at offset %d runs past the end of the file"
                  % (offset - self.start))
        return list(struct.unpack(endian + self.fmt * count, self.blob[offset:end])), end

    def check(self, offset, expected, endian, name):
        position = self.start + offset
        if self.compressor is None:
            (nbytes,), data = self._words(position, 1, endian)
            if nbytes != expected:
                _fail(self.path, "array %r holds %d bytes, %d expected" % (name, nbytes, expected))
            if data + nbytes > len(self.blob):
                _fail(self.path, "array %r runs past the end of the file" % name)
            return data + nbytes
        (blocks, block_size, last_size), after = self._words(position, 3, endian)
        if blocks > (1 << 24) or (blocks and block_size == 0) or last_size > block_size:
            _fail(self.path, "array %r has a corrupt compression header" % name)
        sizes, data = self._words(after, blocks, endian)
        total = 0 if blocks == 0 else (blocks - 1) * block_size + (last_size or block_size)
        if total != expected:
            _fail(self.path, "array %r decompresses to %d bytes, %d expected" % (name, total, expected))
        if data + sum(sizes) > len(self.blob):
            _fail(self.path, "array %r runs past the end of the file" % name)
        if self.compressor == "lz4":
            return data + sum(sizes)
        for i, size in enumerate(sizes):
            want = last_size if (i == blocks - 1 and last_size) else block_size
            piece = self.blob[data:data + size]
            data += size
            got = _decompressed_size(self.path, piece, want, self.compressor)
            if got != want:
                _fail(self.path, "array %r block %d decompresses to %d bytes, %d declared"
                      % (name, i, got, want))
        return data


class _Base64Block:
    """The appended data section of a VTI file (base64 encoding)."""

    def __init__(self, path, blob, start, header_type, compressor):
        end = blob.find(b"</AppendedData>", start)
        if end < 0:
            _fail(path, "the AppendedData element is not closed")
        self.path, self.text = path, blob[start:end].rstrip()
        self.word = 8 if header_type == "UInt64" else 4
        self.fmt = "Q" if self.word == 8 else "I"
        self.compressor = compressor

    @classmethod
    def inline(cls, path, text, header_type, compressor):
        """The block of one inline binary DataArray (its base64 text)."""
        block = cls.__new__(cls)
        block.path, block.text = path, re.sub(r"\s+", "", text or "").encode("ascii", "replace")
        block.word = 8 if header_type == "UInt64" else 4
        block.fmt = "Q" if block.word == 8 else "I"
        block.compressor = compressor
        return block

    @staticmethod
    def _chars(nbytes):
        return 4 * ((nbytes + 2) // 3)

    def _decode(self, start, nchars, name):
        chunk = self.text[start:start + nchars]
        if len(chunk) < nchars:
            _fail(self.path, "array %r runs past the end of the appended data" % name)
        try:
            return base64.b64decode(chunk, validate=True)
        except (ValueError, TypeError):
            _fail(self.path, "array %r is not valid base64" % name)

    def check(self, offset, expected, endian, name):
        word, fmt = self.word, self.fmt
        if self.compressor is None:
            head = self._decode(offset, self._chars(word) if word % 3 == 0 else 4 * (word // 3 + 1), name)
            (nbytes,) = struct.unpack(endian + fmt, head[:word])
            if nbytes != expected:
                _fail(self.path, "array %r holds %d bytes, %d expected" % (name, nbytes, expected))
            data = self._decode(offset, self._chars(word + nbytes), name)
            if len(data) < word + nbytes:
                _fail(self.path, "array %r is truncated" % name)
            return
        first = self._decode(offset, self._chars(3 * word), name)
        blocks, block_size, last_size = struct.unpack(endian + fmt * 3, first[:3 * word])
        if blocks > (1 << 24) or (blocks and block_size == 0) or last_size > block_size:
            _fail(self.path, "array %r has a corrupt compression header" % name)
        header_chars = self._chars((3 + blocks) * word)
        header = self._decode(offset, header_chars, name)
        if len(header) < (3 + blocks) * word:
            _fail(self.path, "array %r has a truncated compression header" % name)
        sizes = struct.unpack(endian + fmt * blocks, header[3 * word:(3 + blocks) * word])
        total = 0 if blocks == 0 else (blocks - 1) * block_size + (last_size or block_size)
        if total != expected:
            _fail(self.path, "array %r decompresses to %d bytes, %d expected" % (name, total, expected))
        if sum(sizes) > len(self.text):
            _fail(self.path, "array %r runs past the end of the appended data" % name)
        data = self._decode(offset + header_chars, self._chars(sum(sizes)), name)
        if len(data) < sum(sizes):
            _fail(self.path, "array %r is truncated" % name)
        if self.compressor == "lz4":
            return
        position = 0
        for i, size in enumerate(sizes):
            want = last_size if (i == blocks - 1 and last_size) else block_size
            piece = data[position:position + size]
            position += size
            got = _decompressed_size(self.path, piece, want, self.compressor)
            if got != want:
                _fail(self.path, "array %r block %d decompresses to %d bytes, %d declared"
                      % (name, i, got, want))


def check_vti(path):
    """Pre-check a VTK XML image data file (.vti)."""
    size = os.path.getsize(path)
    with open(path, "rb") as stream:
        blob = stream.read(min(size, memory_budget() + MAX_XML_HEADER))
    marker = blob.find(b"<AppendedData")
    head = blob if marker < 0 else blob[:marker]
    if len(head) > MAX_XML_HEADER:
        _fail(path, "the XML header is longer than %d bytes" % MAX_XML_HEADER)
    if b"\0" in head:
        _fail(path, "the XML header holds a NUL byte at %d" % head.index(b"\0"))
    if re.search(rb"<!(DOCTYPE|ENTITY)", head):
        _fail(path, "DOCTYPE/ENTITY declarations are not allowed")
    appended = None
    text = head
    if marker >= 0:
        tag_end = blob.find(b">", marker)
        if tag_end < 0:
            _fail(path, "the AppendedData element is not closed")
        tag = blob[marker:tag_end + 1]
        encoding = re.search(rb'encoding\s*=\s*"([^"]*)"', tag)
        encoding = encoding.group(1).decode("ascii", "replace") if encoding else "raw"
        underscore = blob.find(b"_", tag_end)
        if underscore < 0 or blob[tag_end + 1:underscore].strip(b" \t\r\n"):
            _fail(path, "the appended data does not start with its '_' mark")
        appended = (encoding, underscore + 1)
        text = head + b"</VTKFile>"
    try:
        root = ElementTree.fromstring(text)
    except ElementTree.ParseError as error:
        _fail(path, "the XML header cannot be parsed (%s)" % error)
    except (ValueError, RecursionError) as error:
        _fail(path, "the XML cannot be parsed (%s)" % error)
    if root.tag != "VTKFile" or root.get("type") != "ImageData":
        _fail(path, "not a VTK XML image data file (VTKFile type=%r)" % root.get("type"))
    byte_order = root.get("byte_order", "LittleEndian")
    if byte_order not in ("LittleEndian", "BigEndian"):
        _fail(path, "byte_order %r" % byte_order)
    endian = "<" if byte_order == "LittleEndian" else ">"
    header_type = root.get("header_type", "UInt32")
    if header_type not in ("UInt32", "UInt64"):
        _fail(path, "header_type %r" % header_type)
    compressor = root.get("compressor")
    if compressor is not None and compressor not in _COMPRESSORS:
        _fail(path, "unknown compressor %r" % compressor)
    compressor = _COMPRESSORS.get(compressor)
    version = root.get("version", "0.1")
    if not re.fullmatch(r"\d{1,3}\.\d{1,3}", version):
        _fail(path, "version %r" % version)
    images = root.findall("ImageData")
    if len(images) != 1:
        _fail(path, "%d ImageData elements (one expected)" % len(images))
    image = images[0]
    whole = _extent(path, "WholeExtent", image.get("WholeExtent"))
    origin = _floats(path, "Origin", image.get("Origin", "0 0 0"), 3)
    spacing = _positive_spacing(path, "Spacing",
                                _floats(path, "Spacing", image.get("Spacing", "1 1 1"), 3))
    if image.get("Direction") is not None:
        _floats(path, "Direction", image.get("Direction"), 9)
    pieces = image.findall("Piece")
    if not pieces:
        _fail(path, "no Piece element")
    block = None
    if appended is not None:
        if appended[0] == "raw":
            block = _AppendedBlock(path, blob, appended[1], header_type, compressor)
        elif appended[0] == "base64":
            block = _Base64Block(path, blob, appended[1], header_type, compressor)
        else:
            _fail(path, "appended data encoding %r" % appended[0])
    covered = 0
    scalar_info = None
    field_data = image.find("FieldData")
    arrays = [] if field_data is None else [(a, None) for a in field_data.findall("DataArray")]
    for piece in pieces:
        extent = _extent(path, "Piece Extent", piece.get("Extent"))
        for a in range(3):
            if extent[2 * a] < whole[2 * a] or extent[2 * a + 1] > whole[2 * a + 1]:
                _fail(path, "Piece Extent %s is outside WholeExtent %s"
                      % (piece.get("Extent"), image.get("WholeExtent")))
        covered += _extent_points(extent)
        for section, count in (("PointData", _extent_points(extent)),
                               ("CellData", _extent_cells(extent))):
            node = piece.find(section)
            if node is not None:
                arrays += [(a, count) for a in node.findall("DataArray")]
    if not any(a is not None and count is not None and section_is_point(a, image)
               for a, count in arrays):
        _fail(path, "the file holds no point data arrays (no samples)")
    total_points = _extent_points(whole)
    if covered < total_points:
        _fail(path, "the pieces cover %d of the %d samples of WholeExtent" % (covered, total_points))
    decoded = 0
    for array, count in arrays:
        name = array.get("Name", "")
        type_name = array.get("type")
        if type_name not in _VTK_TYPES:
            _fail(path, "array %r has the unsupported type %r" % (name, type_name))
        components = _number(path, "NumberOfComponents", array.get("NumberOfComponents", "1"), int)
        if not 1 <= components <= MAX_COMPONENTS:
            _fail(path, "array %r has %d components (allowed 1-%d)" % (name, components, MAX_COMPONENTS))
        if count is None:
            count = _number(path, "NumberOfTuples", array.get("NumberOfTuples", "1"), int)
            if not 0 <= count <= MAX_EXTENT:
                _fail(path, "field array %r has %d tuples" % (name, count))
        expected = count * components * _VTK_TYPES[type_name]
        decoded += expected
        if decoded > memory_budget():
            _fail(path, "the arrays need %d bytes, over the memory budget of %d bytes "
                  "(VTKBCC_MEMORY_BUDGET)" % (decoded, memory_budget()))
        form = array.get("format", "ascii")
        if form == "appended":
            if appended is None:
                _fail(path, "array %r is appended but the file has no AppendedData" % name)
            offset = _number(path, "offset", array.get("offset"), int)
            if offset < 0:
                _fail(path, "array %r has a negative offset" % name)
            if block is not None:
                block.check(offset, expected, endian, name)
        elif form == "ascii":
            values = (array.text or "").split()
            if len(values) != count * components:
                _fail(path, "ascii array %r has %d values, %d expected"
                      % (name, len(values), count * components))
        elif form == "binary":
            if compressor is not None:
                _Base64Block.inline(path, array.text, header_type, compressor).check(
                    0, expected, endian, name)
            else:
                try:
                    raw = base64.b64decode((array.text or "").strip(), validate=False)
                except (ValueError, TypeError):
                    _fail(path, "binary array %r is not base64" % name)
                word = 8 if header_type == "UInt64" else 4
                if len(raw) < word:
                    _fail(path, "binary array %r is truncated" % name)
                (nbytes,) = struct.unpack(endian + ("Q" if word == 8 else "I"), raw[:word])
                if nbytes != expected or len(raw) - word < expected:
                    _fail(path, "binary array %r holds %d bytes, %d expected"
                          % (name, len(raw) - word, expected))
        else:
            _fail(path, "array %r has the format %r" % (name, form))
        if count and section_is_point(array, image) and scalar_info is None:
            scalar_info = (components, type_name)
    dims = [whole[1] - whole[0] + 1, whole[3] - whole[2] + 1, whole[5] - whole[4] + 1]
    return {"format": "vti", "dims": dims, "components": scalar_info[0] if scalar_info else None,
            "scalar_type": scalar_info[1] if scalar_info else None,
            "spacing": spacing, "origin": origin, "extent": whole}


def section_is_point(array, image):
    """Whether ``array`` is a PointData array of ``image``."""
    for piece in image.findall("Piece"):
        node = piece.find("PointData")
        if node is not None and any(a is array for a in node.findall("DataArray")):
            return True
    return False


_CHECKS = {".nrrd": check_nrrd, ".nhdr": check_nrrd, ".mha": check_metaimage,
           ".mhd": check_metaimage, ".vti": check_vti}


def check(path, fmt):
    """Pre-check ``path`` as format ``fmt`` (an extension); the declared geometry, or None."""
    function = _CHECKS.get(fmt)
    if function is None:
        return None
    try:
        return function(path)
    except OSError as error:
        reason = str(error.strerror or error)
        raise InvalidFile("invalid file %s: %s" % (path, reason), reason) from None
    except (MemoryError, RecursionError, OverflowError) as error:
        reason = "the header cannot be checked (%s)" % type(error).__name__
        raise InvalidFile("invalid file %s: %s" % (path, reason), reason) from None
