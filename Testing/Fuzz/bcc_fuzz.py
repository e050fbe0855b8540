"""Corruption generator: hostile variants of every format the suite reads and writes.

``python3 Testing/Fuzz/bcc_fuzz.py --cases N --out DIR [--seed S] [--timeout T] [--keep] [-q]``
(with the ``vtkbcc`` package on PYTHONPATH, e.g. ``build/lib/python3.11/dist-packages``)
writes small, valid seed volumes (sisl, raw + JSON sidecar, .vti compressed and not, .mha/.mhd
compressed and not, .nrrd raw and gzip, .nhdr + data), then ``N`` corrupted read cases and
``N`` write cases.

Read cases: truncations, bit flips (mostly in headers), per-format header field mutations
(numbers replaced by 0, -1, NaN, inf, 1e308, 2^31, ...; type names by string/ID/unknown types;
NUL bytes; dimension counts; sisl binary fields; sidecar values), structural XML (nesting
depth, entity declarations, huge attributes), multi-member and trailing compressed streams,
special files (FIFO, device, directory, link to /dev/zero as the file, its data file or its
sidecar) and sidecar type games (version, numbers as strings, nulls, booleans). Each runs in
a forked, time- and memory-limited child through every path: the CLI's ``info``, Python's
``vtkbcc.io.read`` and the C++ checked reader (vtkBCCImageFileReader, ParaView's path).

Write cases: ``convert`` (in a forked child) to every writable format onto an existing
output, on a full disk (a 2 MB tmpfs, when run as root), to a special file (FIFO, directory,
device), or killed at a random moment (SIGTERM, SIGINT, SIGKILL); then a second convert to the
same output, which must remove the killed write's staging folder.

Outcomes: a clean error (one ``error:`` line, exit 1 or 2, the documented exception, an
empty C++ output), a correct read / write, or a failure: crash (a signal), hang (time limit),
traceback, silent accept (a read that succeeds on a file that must be refused, with zero-filled
samples or non-finite geometry), disagreement (one path reads a file another refuses), data
loss (the old output changed by a failed or interrupted write), leftover (a staging folder the
next write did not remove). The run prints the counts per path and returns 1 on any failure;
the failing cases are kept in DIR/failures.
"""
import argparse
import gzip
import json
import math
import os
import random
import re
import resource
import select
import shutil
import signal
import stat
import struct
import sys
import time

OUTCOMES = ("clean error", "correct read", "crash", "hang", "traceback", "silent accept",
            "disagreement")
WRITE_OUTCOMES = ("clean error", "correct write", "crash", "hang", "traceback", "data loss",
                  "leftover")
HOSTILE_NUMBERS = ("0", "-1", "-2147483648", "2147483648", "4294967297", "99999999999999999999",
                   "1e308", "-1e308", "nan", "inf", "-inf", "1e-320", "9", "1", "3", "0.0", "",
                   "abc", "1" * 400)
HOSTILE_TYPES = {
    ".nrrd": ("block", "string", "uchar ", "long double", "int64", "float", "double",
              "unsigned char x"),
    ".mha": ("MET_STRING", "MET_OTHER", "MET_UCHAR_ARRAY", "MET_NONE", "MET_DOUBLE",
             "MET_LONG_LONG", "MET_FOO"),
    ".vti": ("String", "idtype", "Bit", "UInt64", "Float64", "Char", "Int128", "vtkIdType"),
}


# ----------------------------------------------------------------------------
# Seeds
def _values(count, seed):
    rng = random.Random(seed)
    return bytes(rng.randint(1, 255) for _ in range(count))


def make_seeds(directory):
    """Write the seed files into ``directory``; {name: path}."""
    from vtkmodules.vtkCommonCore import vtkUnsignedCharArray, vtkShortArray
    from vtkmodules.vtkCommonDataModel import vtkImageData

    from vtkbcc import io as bccio
    from vtkbcc.vtkBCCDataModel import vtkBCCImageData

    os.makedirs(directory, exist_ok=True)
    dims = (6, 5, 8)
    count = dims[0] * dims[1] * dims[2]
    payload = _values(count, 1)

    def filled(image, array_type=vtkUnsignedCharArray):
        image.SetDimensions(*dims)
        array = array_type()
        array.SetName("Scalars")
        array.SetNumberOfTuples(count)
        for i, b in enumerate(payload):
            array.SetValue(i, b if array_type is vtkUnsignedCharArray else 100 + 3 * b)
        image.GetPointData().SetScalars(array)
        return image

    bcc = filled(vtkBCCImageData())
    bcc.SetSpacing(1.0, 1.0, 0.5)
    cc = filled(vtkImageData())
    cc.SetSpacing(0.5, 0.75, 1.0)
    cc.SetOrigin(1.0, -2.0, 0.5)
    cc16 = filled(vtkImageData(), vtkShortArray)
    seeds = {}

    def put(name, data, **options):
        path = os.path.join(directory, name)
        bccio.write(data, path, **options)
        seeds[name] = path

    put("bcc.sisl", bcc)
    put("bcc.raw", bcc)
    put("bcc_cosets.raw", bcc, layout="cosets", byte_order="big")
    put("bcc.vti", bcc)
    put("bcc_plain.vti", bcc, compress=False)
    put("cc.vti", cc, compress=False)
    put("cc.mha", cc)
    put("cc16.mha", cc16)
    put("cc_z.mha", cc, compress=True)
    put("cc.mhd", cc)
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

    for name, data, compress in (("cc_rawappended.vti", cc, True),
                                 ("bcc_rawappended_plain.vti", bcc, False),
                                 ("cc_inline.vti", cc, True)):
        writer = vtkXMLImageDataWriter()  # appended data in raw binary, as C++ VTK writes it
        writer.SetInputData(data)
        writer.SetEncodeAppendedData(False)
        if "inline" in name:
            writer.SetDataModeToBinary()  # base64 inside each DataArray
        if not compress:
            writer.SetCompressorTypeToNone()
        writer.SetFileName(os.path.join(directory, name))
        writer.Write()
        seeds[name] = os.path.join(directory, name)
    header = ("NRRD0004\ntype: uchar\ndimension: 3\nsizes: %d %d %d\nspacings: 0.5 0.75 1\n"
              "space origin: (1,-2,0.5)\nencoding: %%s\n" % dims)
    for name, encoding, body in (("cc.nrrd", "raw", payload),
                                 ("cc_gz.nrrd", "gzip", gzip.compress(payload))):
        path = os.path.join(directory, name)
        with open(path, "wb") as stream:
            stream.write((header % encoding).encode() + b"\n" + body)
        seeds[name] = path
    shorts = struct.pack("<%dh" % count, *(100 + 3 * b for b in payload))
    with open(os.path.join(directory, "cc16.data"), "wb") as stream:
        stream.write(shorts)
    path = os.path.join(directory, "cc16.nhdr")
    with open(path, "w", encoding="ascii") as stream:
        stream.write("NRRD0004\ntype: short\ndimension: 3\nsizes: %d %d %d\nendian: little\n"
                     "encoding: raw\ndata file: cc16.data\n" % dims)
    seeds["cc16.nhdr"] = path
    return seeds


def _companions(path):
    """Files that travel with ``path`` (sidecar, detached data)."""
    result = []
    for extra in (path + ".json",):
        if os.path.exists(extra):
            result.append(extra)
    base, ext = os.path.splitext(path)
    if ext == ".mhd" and os.path.exists(base + ".raw"):
        result.append(base + ".raw")
    if ext == ".nhdr":
        result.append(os.path.join(os.path.dirname(path), "cc16.data"))
    return result


# ----------------------------------------------------------------------------
# Mutations
def _header_end(name, blob):
    ext = os.path.splitext(name)[1]
    if ext == ".sisl":
        return 32
    if ext == ".raw":
        return 0
    if ext == ".vti":
        marker = blob.find(b"<AppendedData")
        return len(blob) if marker < 0 else marker + 40
    if ext == ".nrrd":
        end = blob.find(b"\n\n")
        return len(blob) if end < 0 else end + 2
    if ext in (".mha", ".mhd"):
        end = blob.find(b"ElementDataFile")
        end = blob.find(b"\n", end)
        return len(blob) if end < 0 else end + 1
    return len(blob)


_NUMBER = re.compile(rb"(?<![A-Za-z_])-?\d+(?:\.\d+)?(?:e[-+]?\d+)?", re.I)


def _mutate_text_header(rng, ext, blob, end):
    head, tail = blob[:end], blob[end:]
    choice = rng.random()
    numbers = list(_NUMBER.finditer(head))
    if choice < 0.55 and numbers:
        match = rng.choice(numbers)
        value = rng.choice(HOSTILE_NUMBERS).encode()
        return head[:match.start()] + value + head[match.end():] + tail, "number %r -> %r" % (
            match.group(0).decode(), value.decode()[:20])
    if choice < 0.7:
        types = HOSTILE_TYPES.get(ext if ext != ".mhd" else ".mha", ())
        patterns = {".nrrd": rb"type: [^\n]*", ".nhdr": rb"type: [^\n]*",
                    ".mha": rb"ElementType = [^\n]*", ".mhd": rb"ElementType = [^\n]*",
                    ".vti": rb'type="(?!ImageData)[A-Za-z0-9]+"'}
        pattern = patterns.get(ext)
        if pattern and types:
            found = list(re.finditer(pattern, head))
            if found:
                match = rng.choice(found)
                new = rng.choice(types).encode()
                if ext == ".vti":
                    replacement = b'type="' + new + b'"'
                elif ext in (".mha", ".mhd"):
                    replacement = b"ElementType = " + new
                else:
                    replacement = b"type: " + new
                return head[:match.start()] + replacement + head[match.end():] + tail, \
                    "type -> %s" % new.decode()
    if choice < 0.8:
        position = rng.randrange(max(len(head), 1))
        return head[:position] + b"\0" + head[position + 1:] + tail, "NUL at %d" % position
    lines = head.split(b"\n")
    if len(lines) > 2:
        i = rng.randrange(1, len(lines) - 1)
        if rng.random() < 0.5:
            del lines[i]
            what = "line %d removed" % i
        else:
            lines.insert(i, lines[i])
            what = "line %d doubled" % i
        return b"\n".join(lines) + tail, what
    return blob, "unchanged"


def _mutate_sisl(rng, blob):
    offset = rng.choice((0, 4, 8, 12, 16, 20, 24, 28))
    value = rng.choice((0, 1, -1, 2, 3, 0x7FFFFFFF, -0x80000000, 0x10000, 1 << 20, 7, 100))
    if offset == 0:
        value = rng.choice((0, 0x43434242, 0x4242434))
    packed = struct.pack("<i" if value < 0 else "<I", value & 0xFFFFFFFF if value >= 0 else value)
    return blob[:offset] + packed + blob[offset + 4:], "sisl field @%d -> %d" % (offset, value)


def _mutate_sidecar(rng, text):
    content = json.loads(text)
    key = rng.choice([k for k in content if k not in ("format",)])
    value = rng.choice((0, -1, 2 ** 31, 2 ** 64, 1e308, float("nan"), float("inf"), None, "x",
                        [1, 2], [0, 5, 8], [6, 5, 9], [6, 5, 7], [5, 6, 8], [8, 6, 5], [-6, -5, 8],
                        [1e308, 1, 1], [float("nan"), 1, 1], {"a": 1}, "float64", "int16", 3, 2,
                        "cosets", "big", [6, 5, 8, 1]))
    content[key] = value
    return json.dumps(content).encode(), "sidecar %s -> %r" % (key, value)


def generate(seeds, cases, seed, directory):
    """Write ``cases`` corrupted files into ``directory``; a list of (path, description)."""
    rng = random.Random(seed)
    names = sorted(seeds)
    blobs = {name: open(seeds[name], "rb").read() for name in names}
    os.makedirs(directory, exist_ok=True)
    result = []
    for number in range(cases):
        name = names[number % len(names)]
        blob = blobs[name]
        ext = os.path.splitext(name)[1]
        end = _header_end(name, blob)
        kind = rng.random()
        case_dir = os.path.join(directory, "case%05d" % number)
        os.makedirs(case_dir, exist_ok=True)
        target = os.path.join(case_dir, name)
        for companion in _companions(seeds[name]):
            shutil.copy(companion, os.path.join(case_dir, os.path.basename(companion)))
        sidecar = target + ".json"
        data = None
        if kind < 0.3:
            # truncation: half in the header, half anywhere
            limit = end if (rng.random() < 0.5 and end > 1) else len(blob)
            offset = rng.randrange(0, max(limit, 1))
            data, what = blob[:offset], "truncated at %d of %d" % (offset, len(blob))
        elif kind < 0.55:
            span = end if (rng.random() < 0.7 and end > 0) else len(blob)
            position = rng.randrange(max(span, 1))
            bit = rng.randrange(8)
            data = blob[:position] + bytes([blob[position] ^ (1 << bit)]) + blob[position + 1:]
            what = "bit %d of byte %d flipped" % (bit, position)
        elif ext == ".sisl" and kind < 0.8:
            data, what = _mutate_sisl(rng, blob)
        elif os.path.exists(sidecar) and kind < 0.9:
            data = blob
            with open(sidecar, "rb") as stream:
                mutated, what = _mutate_sidecar(rng, stream.read().decode())
            with open(sidecar, "wb") as stream:
                stream.write(mutated)
        elif ext == ".raw":
            cut = rng.choice((1, 7, 40, len(blob) // 2))
            if rng.random() < 0.5:
                data, what = blob[:-cut], "raw short by %d" % cut
            else:
                data, what = blob + b"\x01" * cut, "raw long by %d" % cut
        elif ext in (".mhd", ".nhdr") and rng.random() < 0.3:
            data = blob
            companion = [c for c in os.listdir(case_dir) if c != name and not c.endswith(".json")]
            companion_path = os.path.join(case_dir, companion[0])
            payload = open(companion_path, "rb").read()
            cut = rng.randrange(0, len(payload))
            with open(companion_path, "wb") as stream:
                stream.write(payload[:cut] if rng.random() < 0.7 else payload + payload[:cut + 1])
            what = "detached data resized"
        elif ext != ".sisl":
            data, what = _mutate_text_header(rng, ext, blob, end)
        else:
            position = rng.randrange(len(blob))
            data, what = blob[:position] + b"\xff\xff\xff\x7f" + blob[position + 4:], "sisl 0x7fffffff at %d" % position
        must_fail = False
        if rng.random() < 0.3:  # the families of issue 20's outside corpus
            data, what, must_fail = _hostile_family(rng, name, blob, target, case_dir)
        if rng.random() < 0.05 and ext == ".sisl":
            renamed = os.path.join(case_dir, "lattice.bcc")  # sniffing by content
            target = renamed
            what += " (named .bcc)"
        if data is not None:
            with open(target, "wb") as stream:
                stream.write(data)
        result.append((target, what, must_fail))
    return result


def _special_file(rng, path):
    """Replaces ``path`` by a special file; what it is."""
    if os.path.lexists(path):
        if os.path.isdir(path) and not os.path.islink(path):
            shutil.rmtree(path)
        else:
            os.remove(path)
    kind = rng.choice(("fifo", "directory", "device", "/dev/zero", "/dev/urandom", "loop"))
    if kind == "fifo":
        os.mkfifo(path)
    elif kind == "directory":
        os.mkdir(path)
    elif kind == "device":
        try:
            os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(1, 3))  # a /dev/null node (root)
        except (OSError, AttributeError):
            os.symlink("/dev/null", path)
            kind = "link to /dev/null"
    elif kind == "loop":
        os.symlink(os.path.basename(path), path)
    else:
        os.symlink(kind, path)
        kind = "link to " + kind
    return kind


def _hostile_family(rng, name, blob, target, case_dir):
    """(data or None, description, must_fail) of one case of the newer families."""
    ext = os.path.splitext(name)[1]
    sidecar = target + ".json"
    family = rng.random()
    if family < 0.25:
        # special files as the file itself, its data file or its sidecar (never opened blocking)
        data_files = [os.path.join(case_dir, c) for c in os.listdir(case_dir)
                      if c != name and not c.endswith(".json")]
        choices = ["file"] + (["data file"] if data_files else []) + \
            (["sidecar"] if os.path.exists(sidecar) else [])
        role = rng.choice(choices)
        if role == "file":
            return None, "the file is a " + _special_file(rng, target), True
        with open(target, "wb") as stream:
            stream.write(blob)
        victim = data_files[0] if role == "data file" else sidecar
        return None, "the %s is a %s" % (role, _special_file(rng, victim)), True
    if ext == ".vti" and family < 0.6:
        return _structural_xml(rng, blob)
    if name in ("cc_gz.nrrd", "cc_z.mha") and family < 0.6:
        if name == "cc_gz.nrrd":
            end = blob.find(b"\n\n") + 2
            payload = gzip.decompress(blob[end:])
            extra = gzip.compress(payload[:rng.randint(1, len(payload))]) if rng.random() < 0.5 \
                else bytes(rng.randint(0, 255) for _ in range(rng.randint(1, 40)))
            return blob + extra, "gzip payload + %s" % (
                "a second member" if extra[:2] == b"\x1f\x8b" else "%d trailing bytes" % len(extra)), True
        extra = bytes(rng.randint(0, 255) for _ in range(rng.randint(1, 40)))
        return blob + extra, "zlib payload + %d trailing bytes" % len(extra), True
    if os.path.exists(sidecar):
        with open(sidecar, "rb") as stream:
            content = json.loads(stream.read().decode())
        key = rng.choice(sorted(k for k in content if k != "format"))
        value = content[key]
        games = [None, True, "1", 1.0 if key == "version" else "x", [value], {"v": value}]
        if isinstance(value, list):
            games += [[str(v) for v in value], [None] * len(value), value + value[:1], value[:-1]]
        if isinstance(value, int) and not isinstance(value, bool):
            games += [str(value), float(value) + 0.5, -value - 1]
        new = rng.choice(games)
        content[key] = new
        text = json.dumps(content)
        if rng.random() < 0.2:
            text = text.replace("{", '{"version": 1, ', 1)  # a duplicate key
            new = "%r + duplicate version" % (new,)
        with open(sidecar, "w") as stream:
            stream.write(text)
        # a game on the geometry or the type of a valid value is refused; one that keeps the
        # value (a duplicate key of the same value) may read
        return blob, "sidecar %s -> %r" % (key, new), not (key in ("array_name",) and isinstance(new, str))
    return blob + b"\0" * rng.randint(1, 16), "trailing NUL bytes", ext in (".sisl", ".raw")


def _structural_xml(rng, blob):
    """A structural attack on a .vti header: nesting depth, entities, huge attributes."""
    start = blob.find(b"<ImageData")
    kind = rng.choice(("depth", "entity", "attribute", "attributes", "comment"))
    if kind == "depth":
        depth = rng.choice((100, 2000, 20000, 200000))
        return blob[:start] + b"<a>" * depth + b"</a>" * depth + blob[start:], \
            "%d nested elements" % depth, True
    if kind == "entity":
        header = (b'<?xml version="1.0"?>\n<!DOCTYPE VTKFile [<!ENTITY a "' + b"x" * 64 +
                  b'"><!ENTITY b "' + b"&a;" * 64 + b'"><!ENTITY c "' + b"&b;" * 64 + b'">]>\n')
        body = blob if not blob.startswith(b"<?xml") else blob[blob.find(b"?>") + 2:].lstrip()
        return header + body.replace(b"<ImageData", b"<ImageData x=\"&c;\"", 1), \
            "entity expansion", True
    if kind == "attribute":
        size = rng.choice((10 ** 4, 10 ** 6, 5 * 10 ** 6))
        return blob[:start] + b"<ImageData junk=\"" + b"A" * size + b"\"" + \
            blob[start + len(b"<ImageData"):], "a %d-byte attribute" % size, size > 1 << 16
    if kind == "attributes":
        count = rng.choice((100, 10 ** 4, 10 ** 5))
        attrs = b"".join(b" a%d=\"1\"" % i for i in range(count))
        return blob[:start + len(b"<ImageData")] + attrs + blob[start + len(b"<ImageData"):], \
            "%d attributes" % count, count > 256
    return blob[:start] + b"<!-- unterminated" + blob[start:], "an unterminated comment", True


# ----------------------------------------------------------------------------
# Running a case in a forked child
def _child(path, write_fd, memory_limit):
    """Runs in the forked child: info + read; writes one JSON line; never returns."""
    import io as stdio
    import traceback

    outcome = {}
    try:
        if memory_limit:
            resource.setrlimit(resource.RLIMIT_AS, (memory_limit, memory_limit))
        from vtkbcc import cli
        from vtkbcc import io as bccio

        err = stdio.StringIO()
        out = stdio.StringIO()
        saved = sys.stderr, sys.stdout
        sys.stderr, sys.stdout = err, out
        try:
            status = cli.main(["info", path])
        except BaseException:  # noqa: B902  anything escaping main() is a traceback
            status = None
            err.write(traceback.format_exc())
        finally:
            sys.stderr, sys.stdout = saved
        outcome["info_status"] = status
        outcome["info_stderr"] = err.getvalue()[-2000:]
        try:
            data = bccio.read(path)
        except (OSError, ValueError) as error:
            outcome["read_error"] = "%s: %s" % (type(error).__name__, error)
        except BaseException:  # noqa: B902
            outcome["read_traceback"] = traceback.format_exc()[-2000:]
        else:
            from vtkmodules.util.numpy_support import vtk_to_numpy

            scalars = data.GetPointData().GetScalars()
            values = vtk_to_numpy(scalars) if scalars is not None else None
            outcome["read"] = {
                "dims": list(data.GetDimensions()),
                "zeros": int((values == 0).sum()) if values is not None else -1,
                "samples": int(values.size) if values is not None else 0,
                "geometry_finite": all(math.isfinite(v) for v in data.GetSpacing() + data.GetOrigin()),
            }
        outcome["cxx"] = _cxx_read(path)
    except BaseException:  # noqa: B902
        outcome["child_traceback"] = traceback.format_exc()[-2000:]
    try:
        os.write(write_fd, (json.dumps(outcome) + "\n").encode())
    finally:
        os._exit(0)


def _cxx_read(path):
    """The C++ checked reader (vtkBCCImageFileReader, ParaView's path) on ``path``."""
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.util.vtkConstants import VTK_STRING

    from vtkbcc.vtkBCCIO import vtkBCCImageFileReader

    reader = vtkBCCImageFileReader()
    errors = []
    catch = calldata_type(VTK_STRING)(lambda caller, event, text: errors.append(text))
    reader.AddObserver("ErrorEvent", catch)
    reader.AddObserver("WarningEvent", lambda caller, event: None)
    reader.GetExecutive().AddObserver("ErrorEvent", lambda caller, event: None)
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    scalars = data.GetPointData().GetScalars() if data is not None else None
    values = vtk_to_numpy(scalars) if scalars is not None else None
    return {"errors": len(errors), "code": reader.GetErrorCode(),
            "points": int(data.GetNumberOfPoints()) if data is not None else 0,
            "samples": int(values.size) if values is not None else 0,
            "zeros": int((values == 0).sum()) if values is not None else -1,
            "geometry_finite": data is not None and all(
                math.isfinite(v) for v in data.GetSpacing() + data.GetOrigin())}


def run_case(path, timeout=10.0, memory_limit=3 << 30, must_fail=False):
    """(outcome, detail) of one file, run in a forked child with a time limit."""
    outcome = _run_forked(_child, path, timeout, memory_limit)
    if isinstance(outcome, tuple):  # crash or hang
        return outcome
    return classify(outcome, must_fail)


def classify(outcome, must_fail=False):
    """The class of a child's outcome dict and a one-line detail.

    ``must_fail``: the case is one every path must refuse (a read is a silent accept).
    """
    outcome_class, detail = _classify_python(outcome)
    if outcome_class not in ("clean error", "correct read"):
        return outcome_class, detail
    cxx = outcome.get("cxx")
    if cxx is not None:
        cxx_read = not cxx["errors"]
        if cxx["errors"] and (not cxx["code"] or cxx["points"]):
            return "silent accept", "C++: an error but code %d and %d points" % (cxx["code"],
                                                                              cxx["points"])
        if cxx_read and (not cxx["geometry_finite"] or cxx["samples"] == 0 or cxx["zeros"] > 2):
            return "silent accept", "C++: %d of %d samples are zero" % (cxx["zeros"],
                                                                       cxx["samples"])
        if cxx_read != (outcome_class == "correct read"):
            return "disagreement", "C++ %s, CLI/Python %s" % (
                "reads" if cxx_read else "refuses", outcome_class)
    if must_fail and outcome_class == "correct read":
        return "silent accept", "read a file that must be refused: " + detail
    return outcome_class, detail


def _classify_python(outcome):
    for key in ("child_traceback", "read_traceback"):
        if key in outcome:
            return "traceback", outcome[key].strip().splitlines()[-1]
    stderr = outcome.get("info_stderr", "")
    status = outcome.get("info_status")
    if "Traceback" in stderr or status is None:
        return "traceback", stderr.strip().splitlines()[-1] if stderr.strip() else "no status"
    errors = [ln for ln in stderr.splitlines() if ": error: " in ln]
    if "read" in outcome and status == 0:
        read = outcome["read"]
        if not read["geometry_finite"]:
            return "silent accept", "non-finite geometry"
        if read["samples"] == 0 or read["zeros"] > 2:
            return "silent accept", "%d of %d samples are zero" % (read["zeros"], read["samples"])
        return "correct read", "dims %s" % read["dims"]
    if status not in (1, 2) or len(errors) != 1 or not errors[0].startswith("python3 -m vtkbcc info"):
        return "traceback", "unclean error (status %s): %s" % (status, stderr.strip()[:300])
    if "\n" in errors[0].strip():
        return "traceback", "multi-line error"
    return "clean error", errors[0].split(": error: ", 1)[1][:500]


def _run_forked(child, path, timeout, memory_limit):
    """The JSON outcome ``child(path, write_fd, memory_limit)`` writes, or ("crash"|"hang", detail)."""
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(read_fd)
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.dup2(null, 2)
        child(path, write_fd, memory_limit)
    os.close(write_fd)
    chunks = []
    deadline = time.monotonic() + timeout
    while True:
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            os.close(read_fd)
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            return "hang", "no result after %.0f s" % timeout
        ready, _, _ = select.select([read_fd], [], [], remaining)
        if ready:
            chunk = os.read(read_fd, 65536)
            if not chunk:
                break
            chunks.append(chunk)
    os.close(read_fd)
    _, status = os.waitpid(pid, 0)
    if os.WIFSIGNALED(status):
        return "crash", "signal %d" % os.WTERMSIG(status)
    try:
        return json.loads(b"".join(chunks).decode())
    except ValueError:
        return "crash", "no result (exit status %d)" % os.WEXITSTATUS(status)


def _copy_case(source, destination):
    """Copies a case folder; special files (FIFO, device) are named, never opened."""
    os.makedirs(destination, exist_ok=True)
    for name in os.listdir(source):
        path = os.path.join(source, name)
        if os.path.islink(path) or not os.path.isfile(path):
            with open(os.path.join(destination, name + ".what"), "w") as stream:
                stream.write("a link to %s\n" % os.readlink(path) if os.path.islink(path)
                             else "a special file (%o)\n" % os.lstat(path).st_mode)
        else:
            shutil.copy2(path, os.path.join(destination, name))


# ----------------------------------------------------------------------------
# Write cases: full disk, kills, special outputs
WRITABLE = {".vti": ("bcc", "cc"), ".mha": ("cc",), ".mhd": ("cc",), ".sisl": ("bcc",),
            ".raw": ("bcc", "cc")}


def make_write_inputs(directory):
    """Two different volumes per lattice (A: the old output, B: the new one), 48^3 uint8."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData

    from vtkbcc import io as bccio
    from vtkbcc.vtkBCCDataModel import vtkBCCImageData

    os.makedirs(directory, exist_ok=True)
    inputs = {}
    for lattice in ("bcc", "cc"):
        for version in ("A", "B"):
            image = vtkBCCImageData() if lattice == "bcc" else vtkImageData()
            image.SetDimensions(48, 48, 48)
            if lattice == "bcc":
                image.SetSpacing(1.0, 1.0, 0.5)
            values = np.random.RandomState(ord(version)).randint(1, 255, 48 ** 3).astype(np.uint8)
            array = numpy_to_vtk(values, deep=1)
            array.SetName("Scalars")
            image.GetPointData().SetScalars(array)
            path = os.path.join(directory, "%s_%s.vti" % (lattice, version))
            bccio.write(image, path, compress=False)
            inputs[lattice, version] = path
    return inputs


def _convert_child(argv):
    """Forked child: the CLI's convert; exits with its status, its stderr on fd 2."""
    from vtkbcc import cli

    try:
        try:
            status = cli.main(argv)
        except KeyboardInterrupt:  # what vtkbcc/__main__.py does
            status = cli.EXIT_INTERRUPTED
    except BaseException:  # noqa: B902
        import traceback

        traceback.print_exc()
        status = 99
    sys.stderr.flush()
    os._exit(status if isinstance(status, int) else 99)


def _convert(argv, timeout, kill=None):
    """(status or -signal or None on a hang, stderr) of ``convert argv`` in a forked child;
    ``kill`` = (signal, delay) sends that signal after that many seconds."""
    import tempfile as _tempfile

    err = _tempfile.TemporaryFile()
    pid = os.fork()
    if pid == 0:
        os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
        os.dup2(err.fileno(), 2)
        # a fresh interpreter's signal handling and streams, whatever the caller (pytest) set
        signal.signal(signal.SIGINT, signal.default_int_handler)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        sys.stdout, sys.stderr = open(os.devnull, "w"), os.fdopen(2, "w", buffering=1)
        _convert_child(["convert"] + argv)
    if kill:
        time.sleep(kill[1])
        try:
            os.kill(pid, kill[0])
        except ProcessLookupError:
            pass
    deadline = time.monotonic() + timeout
    while True:
        done, status = os.waitpid(pid, os.WNOHANG)
        if done:
            break
        if time.monotonic() > deadline:
            os.kill(pid, signal.SIGKILL)
            os.waitpid(pid, 0)
            return None, "no result after %.0f s" % timeout
        time.sleep(0.005)
    err.seek(0)
    text = err.read().decode(errors="replace")
    return (-os.WTERMSIG(status) if os.WIFSIGNALED(status) else os.WEXITSTATUS(status)), text


def _snapshot(folder):
    """{name: bytes} of the regular files in ``folder`` (staging folders excluded)."""
    result = {}
    for name in os.listdir(folder):
        path = os.path.join(folder, name)
        if os.path.isfile(path) and not os.path.islink(path):
            with open(path, "rb") as stream:
                result[name] = stream.read()
    return result


def _staging_left(folder, name):
    return [n for n in os.listdir(folder) if n.startswith("." + name + ".")]


def _tmpfs(directory):
    """A 2 MB tmpfs mounted at ``directory`` (root only); None when it cannot be mounted."""
    if os.geteuid() != 0:
        return None
    os.makedirs(directory, exist_ok=True)
    if os.path.ismount(directory):
        return directory
    result = os.system("mount -t tmpfs -o size=2m bccfuzz %s 2>/dev/null" % directory)
    return directory if result == 0 else None


def _fill(folder, leave):
    """Fills the file system of ``folder`` but ``leave`` bytes; the filler's path."""
    filler = os.path.join(folder, "filler")
    free = os.statvfs(folder).f_bavail * os.statvfs(folder).f_frsize
    if free > 64 << 20:
        raise RuntimeError("%s is not the fuzzer's small tmpfs (%d bytes free)" % (folder, free))
    with open(filler, "wb") as stream:
        try:
            stream.write(b"\0" * max(free - leave, 0))
        except OSError:
            pass
    return filler


def _valid_output(path, lattice, version_path):
    """Whether ``path`` reads back as the volume of ``version_path``."""
    from vtkbcc import io as bccio

    try:
        written, source = bccio.read(path), bccio.read(version_path)
    except (OSError, ValueError):
        return False
    from vtkmodules.util.numpy_support import vtk_to_numpy

    return written.GetDimensions() == source.GetDimensions() and (
        vtk_to_numpy(written.GetPointData().GetScalars()).tolist() ==
        vtk_to_numpy(source.GetPointData().GetScalars()).tolist())


def run_write_case(rng, number, inputs, work, tmpfs, timeout):
    """(outcome, detail, folder) of one write case."""
    ext = rng.choice(sorted(WRITABLE))
    lattice = rng.choice(WRITABLE[ext])
    kinds = ["kill", "special output"] + (["disk full"] if tmpfs else [])
    kind = rng.choice(kinds)
    if kind == "disk full" and not os.path.ismount(tmpfs) and _tmpfs(tmpfs) is None:
        return "traceback", "the 2 MB tmpfs at %s is gone and cannot be mounted again" % tmpfs, \
            tmpfs
    folder = tmpfs if kind == "disk full" else os.path.join(work, "write%05d" % number)
    if kind == "disk full":
        for name in os.listdir(folder):
            path = os.path.join(folder, name)
            shutil.rmtree(path) if os.path.isdir(path) else os.remove(path)
    os.makedirs(folder, exist_ok=True)
    name = "out" + ext
    out = os.path.join(folder, name)
    old, new = inputs[lattice, "A"], inputs[lattice, "B"]
    copy = ["--to", lattice]  # a lossless format copy: the new output is known exactly
    status, err = _convert([old, out] + copy, timeout)
    if status != 0:
        return "traceback", "the old output could not be written: %s" % err.strip()[-300:], folder
    before = _snapshot(folder)
    what = kind
    if kind == "special output":
        for companion in list(before):
            os.remove(os.path.join(folder, companion))
        what = "the output is a " + _special_file(rng, out)
        status, err = _convert([new, out] + copy, timeout)
        if status is None:
            return "hang", what, folder
        if status == 0:
            return "data loss", what + ": convert succeeded", folder
        errors = [ln for ln in err.splitlines() if ": error: " in ln]
        if status not in (1, 2) or len(errors) != 1 or "Traceback" in err:
            return "traceback", what + ": " + err.strip()[-300:], folder
        return "clean error", what + ": " + errors[0][:200], folder
    if kind == "disk full":
        leave = rng.randint(0, sum(len(v) for v in before.values()))
        filler = _fill(folder, leave)
        before = {k: v for k, v in _snapshot(folder).items() if k != "filler"}
        status, err = _convert([new, out] + copy, timeout)
        os.remove(filler)
        what = "disk full (%d bytes left)" % leave
    else:
        number_ = rng.choice((signal.SIGTERM, signal.SIGINT, signal.SIGKILL))
        delay = rng.uniform(0.0, 0.25)
        status, err = _convert([new, out] + copy, timeout, kill=(number_, delay))
        what = "%s after %.3f s" % (signal.Signals(number_).name, delay)
        if status in (-signal.SIGTERM, -signal.SIGINT, -signal.SIGKILL, 143, 130):
            status = "killed"
    if status is None:
        return "hang", what, folder
    if isinstance(status, int) and status < 0:
        return "crash", what + ": signal %d" % -status, folder
    after = {k: v for k, v in _snapshot(folder).items() if k != "filler"}
    if status == 0 or (status == "killed" and after != before):
        if not _valid_output(out, lattice, new):
            return "data loss", what + ": the output is neither the old nor the new one", folder
        outcome = "correct write"
    elif after != before:
        return "data loss", what + ": status %s and the old output changed" % status, folder
    elif status != "killed" and (status not in (1, 2) or "Traceback" in err or
                                 len([ln for ln in err.splitlines() if ": error: " in ln]) != 1):
        return "traceback", what + ": status %s: %s" % (status, err.strip()[-300:]), folder
    else:
        outcome = "clean error"
    # the next write to the same output removes what a killed write left
    status, err = _convert([old, out] + copy, timeout)
    if status != 0:
        return "traceback", what + ": the next write failed: " + err.strip()[-300:], folder
    left = _staging_left(folder, name)
    if left:
        return "leftover", what + ": %s left after the next write" % ", ".join(left), folder
    return outcome, what, folder


def run_writes(cases, out, seed=0, timeout=30.0, quiet=False, stream=None):
    """``cases`` write cases under ``out``; the counts dict (plus failures)."""
    stream = stream or sys.stdout
    rng = random.Random(seed + 1)
    inputs = make_write_inputs(os.path.join(out, "write_inputs"))
    work = os.path.join(out, "writes")
    tmpfs = _tmpfs(os.path.join(out, "tmpfs"))
    counts = dict.fromkeys(WRITE_OUTCOMES, 0)
    failures = []
    started = time.monotonic()
    try:
        for number in range(cases):
            outcome, detail, folder = run_write_case(rng, number, inputs, work, tmpfs, timeout)
            counts[outcome] += 1
            if outcome not in ("clean error", "correct write"):
                failures.append((folder, detail, outcome, detail))
                if not quiet:
                    print("WRITE %s: %s" % (outcome.upper(), detail), file=stream)
            if folder != tmpfs:
                shutil.rmtree(folder, ignore_errors=True)
    finally:
        if tmpfs and os.path.ismount(tmpfs):
            os.system("umount %s" % tmpfs)
    shutil.rmtree(work, ignore_errors=True)
    print("write cases %d, clean errors %d, correct writes %d, crashes %d, hangs %d, "
          "tracebacks %d, data losses %d, leftovers %d (full disk on a 2 MB tmpfs: %s; %.1f s, "
          "seed %d)" % (cases, counts["clean error"], counts["correct write"], counts["crash"],
                        counts["hang"], counts["traceback"], counts["data loss"],
                        counts["leftover"], "yes" if tmpfs else "no (needs root)",
                        time.monotonic() - started, seed), file=stream)
    counts["failures"] = failures
    return counts


def run(cases, out, seed=0, timeout=10.0, keep=False, quiet=False, stream=None, write_cases=0):
    """Generate and run ``cases`` read cases (and ``write_cases`` write cases) under ``out``;
    the counts dict (plus failures; the write counts under "writes")."""
    stream = stream or sys.stdout
    seeds = make_seeds(os.path.join(out, "seeds"))
    for name, path in sorted(seeds.items()):
        outcome, detail = run_case(path, timeout)
        if outcome != "correct read":
            raise RuntimeError("seed %s does not read back: %s (%s)" % (name, outcome, detail))
    generated = generate(seeds, cases, seed, os.path.join(out, "cases"))
    counts = dict.fromkeys(OUTCOMES, 0)
    failures = []
    started = time.monotonic()
    for path, what, must_fail in generated:
        outcome, detail = run_case(path, timeout, must_fail=must_fail)
        counts[outcome] += 1
        if outcome not in ("clean error", "correct read"):
            failures.append((path, what, outcome, detail))
            if not quiet:
                print("%s: %s [%s]: %s" % (outcome.upper(), os.path.relpath(path, out), what, detail),
                      file=stream)
    elapsed = time.monotonic() - started
    if failures:
        failed_dir = os.path.join(out, "failures")
        for path, *_ in failures:
            _copy_case(os.path.dirname(path),
                       os.path.join(failed_dir, os.path.basename(os.path.dirname(path))))
    if not keep:
        shutil.rmtree(os.path.join(out, "cases"), ignore_errors=True)
    print("read cases %d (each through info, vtkbcc.io.read and vtkBCCImageFileReader): clean "
          "errors %d, correct reads %d, crashes %d, hangs %d, tracebacks %d, silent accepts %d, "
          "disagreements %d (%.1f s, seed %d)" % (
              cases, counts["clean error"], counts["correct read"], counts["crash"],
              counts["hang"], counts["traceback"], counts["silent accept"],
              counts["disagreement"], elapsed, seed), file=stream)
    if write_cases:
        writes = run_writes(write_cases, out, seed, max(timeout, 30.0), quiet, stream)
        failures += writes.pop("failures")
        counts["writes"] = writes
    counts["failures"] = failures
    return counts


def _bounded(kind, low, high):
    """An argparse type: a ``kind`` (int or float) number from ``low`` to ``high``."""
    def parse(text):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError("%r is not %s" % (
                text, "an integer" if kind is int else "a number")) from None
        if not low <= value <= high:  # also refuses NaN
            raise argparse.ArgumentTypeError("%s is not from %s to %s" % (text, low, high))
        return value
    return parse


def build_parser():
    """The fuzzer's command line."""
    parser = argparse.ArgumentParser(
        prog="bcc_fuzz.py",
        description="Write hostile variants of every readable format and run each through "
                    "'info', vtkbcc.io.read and the C++ checked reader in a time-limited "
                    "subprocess, then write cases (full disk, kills, special outputs) through "
                    "'convert'; print the counts.")
    parser.add_argument("--cases", type=_bounded(int, 1, 10 ** 7), default=1000,
                        help="number of read cases (default 1000)")
    parser.add_argument("--out", required=True, help="working folder (seeds, cases, failures)")
    parser.add_argument("--seed", type=_bounded(int, 0, 2 ** 32 - 1), default=0,
                        help="random seed (default 0)")
    parser.add_argument("--timeout", type=_bounded(float, 0.1, 3600.0), default=10.0,
                        help="seconds per case (default 10)")
    parser.add_argument("--write-cases", type=_bounded(int, 0, 10 ** 7), default=None,
                        help="number of write cases (full disk, kills, special outputs; "
                             "default: --cases)")
    parser.add_argument("--keep", action="store_true", help="keep every case file")
    parser.add_argument("-q", "--quiet", action="store_true", help="print only the counts")
    return parser


def main(argv=None):
    """Runs the fuzzer; 0 when every case was a clean error or a correct read/write."""
    args = build_parser().parse_args(argv)
    counts = run(args.cases, args.out, args.seed, args.timeout, args.keep, args.quiet,
                 write_cases=args.cases if args.write_cases is None else args.write_cases)
    return 0 if not counts["failures"] else 1


if __name__ == "__main__":
    sys.exit(main())
