"""Corruption generator: hostile variants of every format the suite reads.

``python3 -m vtkbcc fuzz --cases N --out DIR [--seed S] [--timeout T] [--keep]``
writes small, valid seed volumes (sisl, raw + JSON sidecar, .vti compressed
and not, .mha/.mhd compressed and not, .nrrd raw and gzip, .nhdr + data), then
``N`` corrupted variants: truncations at many offsets, bit flips (mostly in
headers), and per-format header field mutations (numbers replaced by 0, -1,
NaN, inf, 1e308, 2^31, ...; type names by string/ID/unknown types; NUL bytes;
dimension counts; sisl binary fields; sidecar values).

Each case runs in a forked SUBPROCESS with a time limit and an address-space
limit: ``python3 -m vtkbcc info FILE`` (the CLI's main()) and a plain
``vtkbcc.io.read`` (a reader Update). The outcome is classified as

- clean error: info exits 1 or 2 with a one-line ``error:`` message, the read
  raises the documented exception, and no traceback is printed;
- correct read: both succeed and the volume has finite geometry and no more
  zero samples than one corrupted byte can make (the seeds hold no zeros);
- crash (a signal), hang (time limit), traceback, silent accept (a read that
  succeeds with zero-filled samples or non-finite geometry).

The run prints the counts and returns 1 when any case is not a clean error
or a correct read; the failing files are kept in DIR/failures.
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
import struct
import sys
import time

OUTCOMES = ("clean error", "correct read", "crash", "hang", "traceback", "silent accept")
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

    from . import io as bccio
    from .vtkBCCDataModel import vtkBCCImageData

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
        if rng.random() < 0.05 and ext == ".sisl":
            renamed = os.path.join(case_dir, "lattice.bcc")  # sniffing by content
            target = renamed
            what += " (named .bcc)"
        with open(target, "wb") as stream:
            stream.write(data)
        result.append((target, what))
    return result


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
        from . import cli
        from . import io as bccio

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
    except BaseException:  # noqa: B902
        outcome["child_traceback"] = traceback.format_exc()[-2000:]
    try:
        os.write(write_fd, (json.dumps(outcome) + "\n").encode())
    finally:
        os._exit(0)


def run_case(path, timeout=10.0, memory_limit=3 << 30):
    """(outcome, detail) of one file, run in a forked child with a time limit."""
    read_fd, write_fd = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(read_fd)
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.dup2(null, 2)
        _child(path, write_fd, memory_limit)
    os.close(write_fd)
    chunks = []
    deadline = time.monotonic() + timeout
    timed_out = False
    while True:
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            timed_out = True
            break
        ready, _, _ = select.select([read_fd], [], [], remaining)
        if ready:
            chunk = os.read(read_fd, 65536)
            if not chunk:
                break
            chunks.append(chunk)
    os.close(read_fd)
    if timed_out:
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
        return "hang", "no result after %.0f s" % timeout
    _, status = os.waitpid(pid, 0)
    if os.WIFSIGNALED(status):
        return "crash", "signal %d" % os.WTERMSIG(status)
    try:
        outcome = json.loads(b"".join(chunks).decode())
    except ValueError:
        return "crash", "no result (exit status %d)" % os.WEXITSTATUS(status)
    return classify(outcome)


def classify(outcome):
    """The class of a child's outcome dict and a one-line detail."""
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


def _checked_reader_child(path, write_fd, memory_limit):
    """Forked child: the C++ checked reader (vtkBCCImageFileReader) on ``path``."""
    outcome = {}
    try:
        if memory_limit:
            resource.setrlimit(resource.RLIMIT_AS, (memory_limit, memory_limit))
        from vtkmodules.util.misc import calldata_type
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.util.vtkConstants import VTK_STRING

        from .vtkBCCIO import vtkBCCImageFileReader

        reader = vtkBCCImageFileReader()
        errors = []
        catch = calldata_type(VTK_STRING)(lambda caller, event, text: errors.append(text))
        reader.AddObserver("ErrorEvent", catch)
        reader.AddObserver("WarningEvent", lambda caller, event: None)
        reader.GetExecutive().AddObserver("ErrorEvent", lambda caller, event: None)
        reader.SetFileName(path)
        reader.Update()
        data = reader.GetOutput()
        outcome["errors"] = len(errors)
        outcome["code"] = reader.GetErrorCode()
        scalars = data.GetPointData().GetScalars() if data is not None else None
        values = vtk_to_numpy(scalars) if scalars is not None else None
        outcome["samples"] = int(values.size) if values is not None else 0
        outcome["points"] = int(data.GetNumberOfPoints()) if data is not None else 0
        outcome["zeros"] = int((values == 0).sum()) if values is not None else -1
        outcome["geometry_finite"] = data is not None and all(
            math.isfinite(v) for v in data.GetSpacing() + data.GetOrigin())
    except BaseException:  # noqa: B902
        import traceback

        outcome["child_traceback"] = traceback.format_exc()[-2000:]
    try:
        os.write(write_fd, (json.dumps(outcome) + "\n").encode())
    finally:
        os._exit(0)


def run_checked_reader_case(path, timeout=10.0, memory_limit=3 << 30):
    """(outcome, detail) of the C++ checked reader on one file, in a time-limited forked child.

    A clean error is at least one error, an error code and an empty output; a
    correct read has samples, finite geometry and no zero-filled samples (the
    seeds hold none).
    """
    outcome = _run_forked(_checked_reader_child, path, timeout, memory_limit)
    if isinstance(outcome, tuple):
        return outcome
    if "child_traceback" in outcome:
        return "traceback", outcome["child_traceback"].strip().splitlines()[-1]
    if outcome["errors"]:
        if outcome["code"] and outcome["points"] == 0:
            return "clean error", "code %d" % outcome["code"]
        return "silent accept", "an error but code %d and %d points" % (outcome["code"],
                                                                       outcome["points"])
    if not outcome["geometry_finite"]:
        return "silent accept", "non-finite geometry"
    if outcome["samples"] == 0 or outcome["zeros"] > 2:
        return "silent accept", "%d of %d samples are zero" % (outcome["zeros"], outcome["samples"])
    return "correct read", "%d samples" % outcome["samples"]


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


def run_checked_reader(cases, out, seed=0, timeout=10.0, quiet=False, stream=None):
    """The generated cases through the C++ checked reader, beside the Python read of each.

    Counts the C++ outcomes and the cases where Python and C++ disagree (one
    reads the file, the other refuses it); the counts dict (plus failures).
    """
    stream = stream or sys.stdout
    seeds = make_seeds(os.path.join(out, "seeds"))
    generated = generate(seeds, cases, seed, os.path.join(out, "cases"))
    counts = dict.fromkeys(OUTCOMES, 0)
    counts["disagreements"] = 0
    failures = []
    started = time.monotonic()
    for path, what in generated:
        outcome, detail = run_checked_reader_case(path, timeout)
        counts[outcome] += 1
        python_outcome, python_detail = run_case(path, timeout)
        disagree = (outcome == "correct read") != (python_outcome == "correct read")
        counts["disagreements"] += disagree
        if outcome not in ("clean error", "correct read") or disagree:
            failures.append((path, what, outcome, detail))
            if not quiet:
                print("%s: %s [%s]: C++ %s; Python %s: %s" % (
                    outcome.upper(), os.path.relpath(path, out), what, detail, python_outcome,
                    python_detail), file=stream)
    shutil.rmtree(os.path.join(out, "cases"), ignore_errors=True)
    print("checked reader: cases %d, clean errors %d, correct reads %d, crashes %d, hangs %d, "
          "tracebacks %d, silent accepts %d, disagreements with Python %d (%.1f s, seed %d)" % (
              cases, counts["clean error"], counts["correct read"], counts["crash"],
              counts["hang"], counts["traceback"], counts["silent accept"],
              counts["disagreements"], time.monotonic() - started, seed), file=stream)
    counts["failures"] = failures
    return counts


def run(cases, out, seed=0, timeout=10.0, keep=False, quiet=False, stream=None):
    """Generate and run ``cases`` cases under ``out``; the counts dict (plus failures)."""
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
    for path, what in generated:
        outcome, detail = run_case(path, timeout)
        counts[outcome] += 1
        if outcome not in ("clean error", "correct read"):
            failures.append((path, what, outcome, detail))
            if not quiet:
                print("%s: %s [%s]: %s" % (outcome.upper(), os.path.relpath(path, out), what, detail),
                      file=stream)
    elapsed = time.monotonic() - started
    if failures:
        failed_dir = os.path.join(out, "failures")
        os.makedirs(failed_dir, exist_ok=True)
        for path, *_ in failures:
            shutil.copytree(os.path.dirname(path),
                            os.path.join(failed_dir, os.path.basename(os.path.dirname(path))),
                            dirs_exist_ok=True)
    if not keep:
        shutil.rmtree(os.path.join(out, "cases"), ignore_errors=True)
    print("cases %d, clean errors %d, correct reads %d, crashes %d, hangs %d, tracebacks %d, "
          "silent accepts %d (%.1f s, seed %d)" % (
              cases, counts["clean error"], counts["correct read"], counts["crash"],
              counts["hang"], counts["traceback"], counts["silent accept"], elapsed, seed),
          file=stream)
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


def add_parser(sub):
    """The ``fuzz`` sub-command of the CLI."""
    parser = sub.add_parser(
        "fuzz", help="run the corruption generator against the readers",
        description="Write hostile variants of every readable format and run each through "
                    "'info' and a reader in a time-limited subprocess; print the counts.")
    parser.add_argument("--cases", type=_bounded(int, 1, 10 ** 7), default=1000,
                        help="number of cases (default 1000)")
    parser.add_argument("--out", required=True, help="working folder (seeds, cases, failures)")
    parser.add_argument("--seed", type=_bounded(int, 0, 2 ** 32 - 1), default=0,
                        help="random seed (default 0)")
    parser.add_argument("--timeout", type=_bounded(float, 0.1, 3600.0), default=10.0,
                        help="seconds per case (default 10)")
    parser.add_argument("--keep", action="store_true", help="keep every case file")
    parser.add_argument("-q", "--quiet", action="store_true", help="print only the counts")
    parser.add_argument("--checked-reader", action="store_true",
                        help="run the cases through the C++ checked reader (vtkBCCImageFileReader, "
                             "what ParaView uses) and compare with the Python read")
    return parser


def command_fuzz(args):
    if not 1 <= args.cases <= 10 ** 7 or not 0 < args.timeout <= 3600:
        raise ValueError("--cases must be 1 to 10^7 and --timeout 0 to 3600 s")
    if args.checked_reader:
        counts = run_checked_reader(args.cases, args.out, args.seed, args.timeout, args.quiet)
    else:
        counts = run(args.cases, args.out, args.seed, args.timeout, args.keep, args.quiet)
    return 0 if not counts["failures"] else 1


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m vtkbcc.fuzz")
    sub = parser.add_subparsers(dest="command", required=True)
    add_parser(sub)
    args = parser.parse_args(["fuzz"] + list(sys.argv[1:] if argv is None else argv))
    return command_fuzz(args)


if __name__ == "__main__":
    sys.exit(main())
