"""Read and write BCC and Cartesian volumes by file extension.

``read(path, **options)`` returns a :class:`vtkBCCImageData` for a BCC file
and a plain ``vtkImageData`` for a Cartesian one; ``write(data, path,
**options)`` writes either. A file that is read is named by its content
(sisl magic, NRRD magic, MetaImage keys, VTK XML image header), then by its
extension, and read by the C++ checked reader vtkBCCImageFileReader, the one
implementation of the file rules (docs/formats.md, "Validation"); a written
one follows the extension:

========== ============================== ===================== =========
extension  reader / writer                lattice               writable
========== ============================== ===================== =========
.vti       vtkXMLImageData{Reader,Writer} both (field-data tag) yes
.nhdr      vtkBCCImageFileReader          Cartesian             no
.nrrd      vtkBCCImageFileReader          Cartesian             no
.mha .mhd  vtkMetaImage{Reader,Writer}    Cartesian             yes
.sisl      vtkBCCSisl{Reader,Writer}      BCC                   yes
.raw       vtkBCCRaw{Reader,Writer}       BCC (sidecar: both)   yes
========== ============================== ===================== =========

A ``.raw`` file has no header. Writing one also writes a JSON sidecar
``<file>.json`` with everything the reader needs (see :data:`RAW_OPTIONS`);
reading picks the sidecar up automatically, and keyword options override it.

Every failure raises a Python exception with the reason: :class:`FormatError`
(a ValueError) for an unknown extension or a lattice the format cannot hold,
ValueError for bad options, FileNotFoundError for a missing file and
:class:`VTKError` (an OSError) for anything the VTK reader or writer reports;
a failed read never returns partial data. Writes are atomic: the files are
written into a temporary folder beside the target and moved into place only
when the writer succeeded.
"""
import contextlib
import json
import math
import os
import re
import shutil
import struct
import tempfile
import warnings
import zlib

from vtkmodules.util import vtkConstants
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import (
    vtkLogger, vtkOutputWindow, vtkStringOutputWindow)
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonMisc import vtkErrorCode
from vtkmodules.vtkIOImage import (
    vtkImageReader2, vtkMetaImageReader, vtkMetaImageWriter)
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter

from . import vtkBCCDataModel
from .vtkBCCIO import vtkBCCRawReader

__all__ = [
    "FormatError", "VTKError", "VTKFileNotFoundError", "read", "write", "run_algorithm", "capture_vtk_errors",
    "detach", "check_writable", "format_name", "lattices_of_format", "format_of", "lattice_of",
    "RAW_OPTIONS", "SCALAR_TYPES", "READABLE_EXTENSIONS", "WRITABLE_EXTENSIONS",
]


class FormatError(ValueError):
    """Unknown extension, or a lattice/format combination that cannot be stored."""


class VTKError(OSError):
    """A VTK reader or writer reported an error (the message carries VTK's reason).

    ``code`` is the algorithm's vtkErrorCode (0 when it set none) and
    ``code_name`` its name (``"FileFormatError"``, ``"PrematureEndOfFileError"``, ...).
    """

    def __init__(self, message, code=0):
        super().__init__(message)
        self.code = code
        self.code_name = vtkErrorCode.GetStringFromErrorCode(code) if code else "NoError"


class VTKFileNotFoundError(VTKError, FileNotFoundError):
    """A VTK reader reported vtkErrorCode::FileNotFoundError (also a FileNotFoundError)."""


#: vtkErrorCode -> the exception class run_algorithm raises for it (VTKError otherwise)
_ERROR_CLASSES = {vtkErrorCode.FileNotFoundError: VTKFileNotFoundError}


#: extension -> (format name, lattices it can hold, writable)
_FORMATS = {
    ".vti": ("VTK XML image", ("bcc", "cc"), True),
    ".nhdr": ("NRRD, detached header", ("cc",), False),
    ".nrrd": ("NRRD", ("cc",), False),
    ".mha": ("MetaImage", ("cc",), True),
    ".mhd": ("MetaImage, detached data", ("cc",), True),
    ".sisl": ("sisl BCC lattice", ("bcc",), True),
    ".raw": ("headerless raw + JSON sidecar", ("bcc", "cc"), True),
}
READABLE_EXTENSIONS = tuple(sorted(_FORMATS))
WRITABLE_EXTENSIONS = tuple(sorted(e for e, f in _FORMATS.items() if f[2]))

#: scalar type names accepted in options and sidecars -> VTK type id
SCALAR_TYPES = {
    "int8": vtkConstants.VTK_SIGNED_CHAR, "uint8": vtkConstants.VTK_UNSIGNED_CHAR,
    "int16": vtkConstants.VTK_SHORT, "uint16": vtkConstants.VTK_UNSIGNED_SHORT,
    "int32": vtkConstants.VTK_INT, "uint32": vtkConstants.VTK_UNSIGNED_INT,
    "float32": vtkConstants.VTK_FLOAT, "float64": vtkConstants.VTK_DOUBLE,
}
_SCALAR_ALIASES = {
    "char": "int8", "schar": "int8", "signed char": "int8", "uchar": "uint8",
    "unsigned char": "uint8", "short": "int16", "ushort": "uint16",
    "unsigned short": "uint16", "int": "int32", "uint": "uint32",
    "unsigned int": "uint32", "float": "float32", "double": "float64",
}
_SCALAR_NAMES = {v: k for k, v in SCALAR_TYPES.items()}
_ELEMENT_SIZES = {"int8": 1, "uint8": 1, "int16": 2, "uint16": 2, "int32": 4, "uint32": 4,
                  "float32": 4, "float64": 8}

#: the options of a .raw file (keyword arguments of read(), keys of the sidecar)
RAW_OPTIONS = ("lattice", "dims", "scalar_type", "components", "byte_order",
               "header_size", "layout", "spacing", "origin", "array_name")
#: layout / byte order option values -> vtkBCCRawReader::LayoutType / ::ByteOrderType
_LAYOUTS = {"interleaved": vtkBCCRawReader.INTERLEAVED_PLANES,
            "cosets": vtkBCCRawReader.SEPARATE_COSETS}
_BYTE_ORDERS = {"little": vtkBCCRawReader.BYTE_ORDER_LITTLE_ENDIAN,
                "big": vtkBCCRawReader.BYTE_ORDER_BIG_ENDIAN}
_SIDECAR_FORMAT = "vtkbcc-raw"
_SISL_SIDECAR_FORMAT = "vtkbcc-sisl"
_SISL_OPTIONS = ("scalar_type", "spacing", "origin", "array_name")
_SIDECAR_VERSION = 1
MAX_EXTENT = 2 ** 31 - 1
MAX_COMPONENTS = 256


def memory_budget():
    """Largest decoded volume (bytes) a read may allocate (VTKBCC_MEMORY_BUDGET, default 4 GiB)."""
    from .vtkBCCIO import vtkBCCImageFileReader

    return vtkBCCImageFileReader.GetMemoryBudget()


def format_of(path):
    """The lower-case extension of ``path``; FormatError when it is not supported."""
    ext = os.path.splitext(str(path))[1].lower()
    if ext not in _FORMATS:
        raise FormatError(
            "unsupported file extension %r for %s (supported: %s)"
            % (ext or "(none)", path, ", ".join(READABLE_EXTENSIONS)))
    return ext


def format_name(path):
    """A readable name of ``path``'s format ("VTK XML image", "sisl BCC lattice", ...).

    For an existing file the content decides (see :func:`read_format_of`).
    """
    if os.path.isfile(str(path)):
        return _FORMATS[read_format_of(path)][0]
    return _FORMATS[format_of(path)][0]


def lattices_of_format(path):
    """The lattices ('bcc', 'cc') that ``path``'s format holds."""
    return _FORMATS[format_of(path)][1]


def check_writable(path, lattice=None):
    """FormatError unless write() can store a ``lattice`` volume (any when None) in ``path``."""
    ext = format_of(path)
    name, lattices, writable = _FORMATS[ext]
    if not writable:
        raise FormatError("cannot write %s: %s files are read-only here (write .vti or .mha)"
                          % (path, name))
    if lattice is not None and lattice not in lattices:
        raise FormatError("cannot write a %s volume to %s: %s files hold only %s volumes" % (
            "BCC" if lattice == "bcc" else "Cartesian", path, name,
            "Cartesian" if lattices == ("cc",) else "BCC"))


def lattice_of(data):
    """'bcc' or 'cc' for a vtkImageData (BCC when it carries the lattice description)."""
    return "bcc" if vtkBCCDataModel.vtkBCCImageData.HasLatticeDescription(data) else "cc"


def scalar_type_id(name):
    """VTK type id of a scalar type name ('uint8', 'float', 'double', ...)."""
    key = str(name).strip().lower()
    key = _SCALAR_ALIASES.get(key, key)
    if key not in SCALAR_TYPES:
        raise ValueError("unknown scalar type %r (use one of %s)"
                         % (name, ", ".join(SCALAR_TYPES)))
    return SCALAR_TYPES[key]


def scalar_type_name(type_id):
    """The sidecar name ('uint8', 'float32', ...) of a VTK scalar type id."""
    if type_id not in _SCALAR_NAMES:
        raise ValueError("scalar type %d cannot be stored in a raw file" % type_id)
    return _SCALAR_NAMES[type_id]


# ----------------------------------------------------------------------------
# Error capture
_MESSAGE_HEAD = re.compile(r"^(?:ERROR|Warning): In .*, line \d+\s*$")
_MESSAGE_OBJECT = re.compile(r"^\w+ \(0x[0-9a-fA-F]+\): ")


def _clean_message(text):
    """The reason of a VTK error text, without the file/line/object prefix."""
    lines = [ln for ln in str(text).strip().splitlines() if ln.strip()]
    if lines and _MESSAGE_HEAD.match(lines[0]):
        lines = lines[1:]
    if not lines:
        return ""
    return _MESSAGE_OBJECT.sub("", lines[0]).strip()


@contextlib.contextmanager
def capture_vtk_errors(*objects):
    """Collect VTK error messages while the block runs (and keep them off stderr).

    Yields a list that receives the cleaned error messages: those of
    ``objects`` (algorithms; their executives are watched too) and those of
    any other VTK object, caught through the global output window. VTK
    warnings become Python RuntimeWarnings when the block ends.
    """
    errors = []
    warning_messages = []

    @calldata_type(VTK_STRING)
    def on_warning(_caller, _event, text):
        message = _clean_message(text)
        if message and message not in warning_messages:
            warning_messages.append(message)

    @calldata_type(VTK_STRING)
    def on_error(_caller, _event, text):
        message = _clean_message(text)
        if message and message not in errors:
            errors.append(message)

    watched = []
    for obj in objects:
        watched.append((obj, obj.AddObserver("ErrorEvent", on_error)))
        watched.append((obj, obj.AddObserver("WarningEvent", on_warning)))
        executive = obj.GetExecutive() if hasattr(obj, "GetExecutive") else None
        if executive is not None:
            watched.append((executive, executive.AddObserver("ErrorEvent", on_error)))
    previous_window = vtkOutputWindow.GetInstance()
    previous_window.Register(None)
    window = vtkStringOutputWindow()
    window.AddObserver("ErrorEvent", on_error)
    window.AddObserver("WarningEvent", on_warning)
    vtkOutputWindow.SetInstance(window)
    previous_verbosity = vtkLogger.GetCurrentVerbosityCutoff()
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    try:
        yield errors
    finally:
        vtkLogger.SetStderrVerbosity(previous_verbosity)
        vtkOutputWindow.SetInstance(previous_window)
        previous_window.UnRegister(None)
        for obj, tag in watched:
            obj.RemoveObserver(tag)
    for message in warning_messages:
        warnings.warn("VTK: " + message, RuntimeWarning, stacklevel=3)


class Terminated(BaseException):
    """SIGTERM arrived during :func:`deferred_signals` (like KeyboardInterrupt for Ctrl-C)."""


class _SignalState:
    active = False
    pending = []  # signal numbers received while deferred
    running = []  # algorithms inside run_algorithm, aborted when a signal arrives
    staging = []  # staging folders of the writes in progress
    import threading as _threading
    moving = _threading.Lock()  # held while staged files replace the old ones


def _defer_signal(number, _frame):
    _SignalState.pending.append(number)
    for algorithm in _SignalState.running:
        algorithm.SetAbortExecute(1)


def _signal_exception():
    import signal

    number = _SignalState.pending[0]
    return Terminated() if number == signal.SIGTERM else KeyboardInterrupt()


def check_signals():
    """Raise KeyboardInterrupt / Terminated for a signal that :func:`deferred_signals` held."""
    if _SignalState.pending:
        raise _signal_exception()


@contextlib.contextmanager
def deferred_signals():
    """Ctrl-C (SIGINT) and SIGTERM, while the block runs in the main thread, abort the
    running VTK algorithm and raise KeyboardInterrupt / :class:`Terminated` once VTK has
    returned (at the next :func:`check_signals`, or when the block ends), instead of
    interrupting VTK mid-call: an exception raised in a VTK observer is swallowed by VTK,
    and a Ctrl-C there ends the process without cleanup. So every ``finally`` runs and
    :func:`write` removes its staging folder. The previous handlers come back afterwards."""
    import signal
    import threading

    if _SignalState.active or threading.current_thread() is not threading.main_thread():
        yield
        return
    numbers = (signal.SIGINT, signal.SIGTERM)
    previous = {number: signal.signal(number, _defer_signal) for number in numbers}
    _SignalState.active, _SignalState.pending = True, []
    watchdog = _SignalWatchdog()
    try:
        yield
    except BaseException:
        if _SignalState.pending:  # a failure caused by the abort: report the signal
            raise _signal_exception() from None
        raise
    else:
        check_signals()
    finally:
        watchdog.stop()
        for number, handler in previous.items():
            signal.signal(number, handler)
        _SignalState.active, _SignalState.pending = False, []


class _SignalWatchdog:
    """Ends the process (status 128 + signal) when SIGINT/SIGTERM is not answered in time.

    Python runs its signal handlers only between bytecodes, so a signal that
    arrives while VTK is busy in C++ (a long read or write that never looks at
    AbortExecute) would wait for it. The C-level handler writes the signal
    number to a wake-up pipe; this thread (which blocks both signals itself,
    so they go to the main thread) wakes, and when the main thread has not
    left :func:`deferred_signals` within ``GRACE`` seconds, it prints why and
    calls ``os._exit``. Nothing is lost: writes go to a staging folder that
    replaces the old output only at the end (with the signals blocked), and a
    staging folder left behind is removed by the next write of that output.
    """

    GRACE = 3.0

    def __init__(self):
        import signal
        import threading

        self.done = threading.Event()
        self.read_fd, self.write_fd = os.pipe()
        os.set_blocking(self.write_fd, False)
        try:
            self.previous_fd = signal.set_wakeup_fd(self.write_fd, warn_on_full_buffer=False)
        except (ValueError, OSError):  # not the main thread of the main interpreter
            self.previous_fd = None
            os.close(self.read_fd)
            os.close(self.write_fd)
            self.thread = None
            return
        self.thread = threading.Thread(target=self._watch, name="vtkbcc-signal-watchdog",
                                       daemon=True)
        self.thread.start()

    def _watch(self):
        import select
        import signal
        import sys

        if hasattr(signal, "pthread_sigmask"):
            signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})
        while not self.done.is_set():
            ready, _, _ = select.select([self.read_fd], [], [], 0.5)
            if not ready:
                continue
            data = os.read(self.read_fd, 64)
            if not data or self.done.is_set():
                continue
            if self.done.wait(self.GRACE):
                return
            number = data[-1]
            try:
                _SignalState.moving.acquire()  # never cut the final moves short
                for folder in list(_SignalState.staging):
                    shutil.rmtree(folder, ignore_errors=True)
                sys.stderr.write("%s by signal %d while VTK was busy; existing output files are "
                                 "unchanged\n" % ("terminated" if number == signal.SIGTERM
                                                   else "interrupted", number))
                sys.stderr.flush()
            finally:
                os._exit(128 + number)

    def stop(self):
        import signal

        if self.thread is None:
            return
        self.done.set()
        signal.set_wakeup_fd(self.previous_fd if self.previous_fd is not None else -1)
        os.write(self.write_fd, b"\0")
        self.thread.join(1.0)
        os.close(self.read_fd)
        os.close(self.write_fd)


@contextlib.contextmanager
def _running(algorithm):
    _SignalState.running.append(algorithm)
    try:
        if _SignalState.pending:
            algorithm.SetAbortExecute(1)
        yield
    finally:
        _SignalState.running.remove(algorithm)


def run_algorithm(algorithm, failure, information_only=False):
    """Update (or Write) ``algorithm``; VTKError("<failure>: <VTK's reason>") on failure.

    Used for readers, writers and filters alike: no VTK message reaches the
    console, and an error reported by any VTK object during the update (or a
    failed status) becomes the exception. ``information_only`` runs only
    the information pass (output extent, spacing, origin).
    """
    with capture_vtk_errors(algorithm) as errors, _running(algorithm):
        if information_only:
            status = algorithm.UpdateInformation()
        elif hasattr(algorithm, "Write"):
            status = algorithm.Write()
        else:
            status = algorithm.Update()
    check_signals()
    error_code = algorithm.GetErrorCode() if hasattr(algorithm, "GetErrorCode") else 0
    if errors or error_code or status == 0:
        # The exception's class follows the error code the algorithm set; the
        # message is the reason VTK reported (the executive's generic
        # "returned failure for request" only when there is no other).
        specific = [e for e in errors if "returned failure for request" not in e]
        errors = specific or [e.split(" for request")[0] for e in errors]
        reason = "; ".join(errors) if errors else "VTK error %s" % (
            vtkErrorCode.GetStringFromErrorCode(error_code) if error_code else "(no code)")
        raise _ERROR_CLASSES.get(error_code, VTKError)("%s: %s" % (failure, reason), error_code)


def _attach_progress(algorithm, progress):
    if progress is not None:
        algorithm.AddObserver("ProgressEvent", lambda caller, _event: progress(caller.GetProgress()))


# ----------------------------------------------------------------------------
# Raw options
def _integer(name, value, low=None, high=None):
    """An int option: an int, an integral finite float or a decimal string, within [low, high]."""
    result = None
    if isinstance(value, bool):
        result = None
    elif isinstance(value, int):
        result = value
    elif isinstance(value, float) and math.isfinite(value) and value == int(value):
        result = int(value)
    elif isinstance(value, str) and re.fullmatch(r"\s*[-+]?\d{1,20}\s*", value):
        result = int(value)
    if result is None:
        raise ValueError("%s must be an integer, got %r" % (name, value))
    if (low is not None and result < low) or (high is not None and result > high):
        raise ValueError("%s must be %s, got %r" % (
            name, "at least %d" % low if high is None else "%d to %d" % (low, high), value))
    return result


def _real(name, value):
    """A finite float option."""
    try:
        result = float(value) if not isinstance(value, bool) else None
    except (TypeError, ValueError, OverflowError):
        result = None
    if result is None or not math.isfinite(result):
        raise ValueError("%s must be a finite number, got %r" % (name, value))
    return result


def _triple(name, value, kind):
    if isinstance(value, (str, bytes, dict)) or not hasattr(value, "__iter__"):
        raise ValueError("%s must be three numbers, got %r" % (name, value))
    values = list(value)
    if len(values) != 3:
        raise ValueError("%s must be three numbers, got %r" % (name, value))
    if kind is int:
        return [_integer(name, v, 1, MAX_EXTENT) for v in values]
    return [_real(name, v) for v in values]


def _normalise_raw_options(options):
    """Validated raw options with defaults (dims and scalar_type are required)."""
    unknown = sorted(set(options) - set(RAW_OPTIONS))
    if unknown:
        raise ValueError("unknown raw option(s) %s (known: %s)"
                         % (", ".join(unknown), ", ".join(RAW_OPTIONS)))
    missing = [k for k in ("dims", "scalar_type") if options.get(k) is None]
    if missing:
        raise ValueError("a .raw file needs %s (give them as options or in a .json sidecar)"
                         % " and ".join(missing))
    for key in ("lattice", "scalar_type", "byte_order", "layout", "array_name"):
        if options.get(key) is not None and not isinstance(options[key], str):
            raise ValueError("raw %s must be a string, got %r" % (key, options[key]))
    result = {
        "lattice": str(options.get("lattice") or "bcc").lower(),
        "dims": _triple("dims", options["dims"], int),
        "scalar_type": scalar_type_name(scalar_type_id(options["scalar_type"])),
        "components": _integer("raw components", 1 if options.get("components") is None
                               else options["components"], 1, MAX_COMPONENTS),
        "byte_order": str(options.get("byte_order") or "little").lower(),
        "header_size": _integer("raw header_size", options.get("header_size") or 0, 0, 2 ** 62),
        "layout": str(options.get("layout") or "interleaved").lower(),
        "array_name": str(options.get("array_name") or "Scalars"),
    }
    nbytes = _ELEMENT_SIZES[result["scalar_type"]] * result["components"]
    for n in result["dims"]:
        nbytes *= n
    if nbytes > memory_budget():
        raise ValueError("raw dims %s x %d components need %d bytes, over the memory budget of "
                         "%d bytes (VTKBCC_MEMORY_BUDGET)" % (
                             "x".join(map(str, result["dims"])), result["components"], nbytes,
                             memory_budget()))
    lattice = result["lattice"]
    if lattice not in ("bcc", "cc"):
        raise ValueError("raw lattice must be 'bcc' or 'cc', got %r" % lattice)
    default_spacing = (1.0, 1.0, 0.5) if lattice == "bcc" else (1.0, 1.0, 1.0)
    result["spacing"] = _triple("spacing", options.get("spacing") or default_spacing, float)
    result["origin"] = _triple("origin", options.get("origin") or (0.0, 0.0, 0.0), float)
    if result["byte_order"] not in _BYTE_ORDERS:
        raise ValueError("raw byte_order must be one of %s, got %r"
                         % (", ".join(_BYTE_ORDERS), result["byte_order"]))
    if result["layout"] not in _LAYOUTS:
        raise ValueError("raw layout must be one of %s, got %r"
                         % (", ".join(_LAYOUTS), result["layout"]))
    if lattice == "cc" and result["layout"] != "interleaved":
        raise ValueError("a Cartesian raw file has no cosets; layout must be 'interleaved'")
    if min(result["spacing"]) <= 0.0:
        raise ValueError("raw spacing must be positive, got %s" % result["spacing"])
    return result


def resolve_link(path):
    """``path`` with symbolic links followed (a dangling link gives its target): files
    are written to and their companions (sidecar, .mhd data) live beside the real file,
    so writing through a link keeps the link."""
    path = os.fspath(path)
    return os.path.realpath(path) if os.path.islink(path) else path


def sidecar_path(path):
    """The JSON sidecar of a .raw or .sisl file: ``<file>.json`` beside the real file."""
    return resolve_link(path) + ".json"


def _load_sidecar(path, tag, keys):
    """The ``keys`` stored in the JSON sidecar of ``path`` ({} when there is none)."""
    sidecar = sidecar_path(path)
    if not os.path.lexists(sidecar):
        return {}
    from .vtkBCCIO import vtkBCCImageFileReader

    # validated by the one sidecar parser (C++, Core/bccSidecar.h); a FIFO is never opened
    error = vtkBCCImageFileReader.GetSidecarError(resolve_link(path))
    if error:
        raise ValueError(error)
    try:
        with open(sidecar, "r", encoding="utf-8") as stream:
            content = json.load(stream)
    except (OSError, json.JSONDecodeError) as error:
        raise ValueError("cannot read sidecar %s: %s" % (sidecar, error)) from None
    if not isinstance(content, dict) or content.get("format") != tag:
        raise ValueError("%s is not a vtkbcc sidecar (no \"format\": \"%s\")" % (sidecar, tag))
    return {k: v for k, v in content.items() if k in keys}


def _sidecar_agrees(path, content, described_bytes, consequence=""):
    """VTKError unless a sidecar's ``content`` fits the file ``path``.

    The rule of the C++ readers (vtkBCCVolumeReader::CheckSidecarFits): a
    recorded ``file_size`` must be the file's size, and the bytes the sidecar
    describes (None: not known) must be the file's size; a sidecar that
    disagrees with its file is an error, never reinterpreted or ignored.
    """
    size = os.path.getsize(path)
    recorded = content.get("file_size")
    if recorded is not None and recorded != size:
        raise VTKError("cannot read %s: its sidecar %s was written for a file of %d bytes, but the "
                       "file has %d bytes: the sidecar is stale (remove it or write the file again)"
                       % (path, sidecar_path(path), recorded, size), vtkErrorCode.FileFormatError)
    if described_bytes is not None and described_bytes != size:
        raise VTKError("cannot read %s: its sidecar %s describes %d bytes, but the file has %d "
                       "bytes: the sidecar disagrees with the file"
                       % (path, sidecar_path(path), described_bytes, size),
                       vtkErrorCode.FileFormatError)
    return True


def read_sidecar(path):
    """The raw options stored in the sidecar of the .raw file ``path`` ({} when there is none).

    A sidecar that disagrees with the file (stale) gives a RuntimeWarning; the
    file does not describe itself, so the sidecar is still used (and the read
    then fails on the file size).
    """
    content = _load_sidecar(path, _SIDECAR_FORMAT, RAW_OPTIONS + ("file_size",))
    if content:
        try:
            described = _normalise_raw_options({k: v for k, v in content.items()
                                                if k != "file_size"})
            nbytes = described["header_size"] + _ELEMENT_SIZES[described["scalar_type"]] * \
                described["components"] * math.prod(described["dims"])
        except (ValueError, KeyError, TypeError):
            nbytes = None  # invalid: the validation of the options says why
        _sidecar_agrees(path, content, nbytes)
    content.pop("file_size", None)
    return content


# ----------------------------------------------------------------------------
# Reading
def detach(output):
    """A copy of a reader's output that shares the arrays but not the pipeline."""
    if vtkBCCDataModel.vtkBCCImageData.HasLatticeDescription(output):
        result = vtkBCCDataModel.vtkBCCImageData()
    else:
        result = vtkImageData()
    result.ShallowCopy(output)
    return result


def _read_raw(path, options, progress):
    settings = _normalise_raw_options(dict(read_sidecar(path), **options))
    if settings["lattice"] == "bcc":
        reader = vtkBCCRawReader()
        reader.UseSidecarOff()  # the sidecar and the options are merged above
        reader.SetDataDimensions(settings["dims"])
        reader.SetDataScalarType(SCALAR_TYPES[settings["scalar_type"]])
        reader.SetNumberOfScalarComponents(settings["components"])
        reader.SetDataByteOrder(_BYTE_ORDERS[settings["byte_order"]])
        reader.SetHeaderSize(settings["header_size"])
        reader.SetLayout(_LAYOUTS[settings["layout"]])
        reader.SetDataSpacing(settings["spacing"])
        reader.SetDataOrigin(settings["origin"])
        reader.SetScalarArrayName(settings["array_name"])
    else:
        reader = _cartesian_raw_reader(path, settings)
    reader.SetFileName(str(path))
    _attach_progress(reader, progress)
    run_algorithm(reader, "cannot read %s" % path)
    if settings["lattice"] == "cc":  # vtkImageReader2 has no array-name setting
        reader.GetOutput().GetPointData().GetScalars().SetName(settings["array_name"])
    return reader


def _cartesian_raw_reader(path, settings):
    nx, ny, nz = settings["dims"]
    element_size = _ELEMENT_SIZES[settings["scalar_type"]]
    expected = settings["header_size"] + nx * ny * nz * settings["components"] * element_size
    actual = os.path.getsize(path)
    if actual != expected:
        raise VTKError("cannot read %s: the file has %d bytes, %d x %d x %d x %d %s samples "
                       "after a %d-byte header need %d" % (
                           path, actual, nx, ny, nz, settings["components"],
                           settings["scalar_type"], settings["header_size"], expected))
    reader = vtkImageReader2()
    reader.SetFileDimensionality(3)
    reader.SetDataExtent(0, nx - 1, 0, ny - 1, 0, nz - 1)
    reader.SetDataScalarType(SCALAR_TYPES[settings["scalar_type"]])
    reader.SetNumberOfScalarComponents(settings["components"])
    if settings["byte_order"] == "big":
        reader.SetDataByteOrderToBigEndian()
    else:
        reader.SetDataByteOrderToLittleEndian()
    reader.SetHeaderSize(settings["header_size"])
    reader.SetDataSpacing(settings["spacing"])
    reader.SetDataOrigin(settings["origin"])
    reader.FileLowerLeftOn()
    return reader


def _read_sisl(path, options, progress):
    from .vtkBCCIO import vtkBCCSislReader

    settings = dict(_read_geometry_sidecar(path), **options)
    unknown = sorted(set(settings) - set(_SISL_OPTIONS))
    if unknown:
        raise ValueError("unknown .sisl option(s) %s (known: %s)"
                         % (", ".join(unknown), ", ".join(_SISL_OPTIONS)))
    for key in ("scalar_type", "array_name"):
        if settings.get(key) is not None and not isinstance(settings[key], str):
            raise ValueError("sisl %s must be a string, got %r" % (key, settings[key]))
    reader = vtkBCCSislReader()
    reader.UseSidecarOff()  # the sidecar and the options are merged above
    if settings.get("scalar_type") is not None:
        reader.SetDataScalarType(scalar_type_id(settings["scalar_type"]))
    if settings.get("spacing") is not None:
        reader.SetDataSpacing(_triple("spacing", settings["spacing"], float))
    if settings.get("origin") is not None:
        reader.SetDataOrigin(_triple("origin", settings["origin"], float))
    if settings.get("array_name"):
        reader.SetScalarArrayName(str(settings["array_name"]))
    reader.SetFileName(str(path))
    _attach_progress(reader, progress)
    run_algorithm(reader, "cannot read %s" % path)
    return reader


def _read_geometry_sidecar(path):
    """Spacing, origin, element type and array name kept beside a .sisl file.

    The sisl format stores integer lattice coordinates and no element type;
    write() records what it cannot hold in ``<file>.json``. A sidecar that
    disagrees with the file (stale) is ignored with a RuntimeWarning.
    """
    content = _load_sidecar(path, _SISL_SIDECAR_FORMAT, _SISL_OPTIONS + ("file_size",))
    if content:
        nbytes = None
        try:
            element = _ELEMENT_SIZES.get(scalar_type_name(scalar_type_id(content["scalar_type"])))
        except (KeyError, TypeError, ValueError):
            element = None  # no or an invalid type: the reader's checks say why
        with open(path, "rb") as stream:
            head = stream.read(32)
        if element and len(head) == 32 and head[:4] in (b"BBCC", b"CCBB"):
            order = "<" if head[:4] == b"CCBB" else ">"
            dims = struct.unpack(order + "3I", head[20:32])
            nbytes = 32 + element * math.prod(dims)
        _sidecar_agrees(path, content, nbytes)
    content.pop("file_size", None)
    return content


#: the checked reader's format names -> the extension key of _FORMATS
_SNIFFED = {"sisl": ".sisl", "nrrd": ".nrrd", "metaimage": ".mha", "vti": ".vti", "raw": ".raw"}


def _checked_reader(path, progress):
    """The C++ checked reader (vtkBCCImageFileReader) on ``path``, updated; VTKError on a refusal.

    It is the one implementation of the file rules: the same file is accepted or
    refused, for the same reason, in Python, the command line, C++ and ParaView.
    """
    from .vtkBCCIO import vtkBCCImageFileReader

    reader = vtkBCCImageFileReader()
    reader.SetFileName(str(path))
    _attach_progress(reader, progress)
    try:
        run_algorithm(reader, "cannot read %s" % path)
    except VTKError as error:
        if error.code == vtkErrorCode.UnrecognizedFileTypeError and \
                os.path.splitext(str(path))[1].lower() not in _FORMATS:
            format_of(path)  # FormatError: neither the content nor the extension names a format
        message = str(error).replace("Cannot read '%s': " % path, "", 1)
        raise _ERROR_CLASSES.get(error.code, VTKError)(message, error.code) from None
    return reader


def read(path, progress=None, **options):
    """Read the volume in ``path``; the content names the format (then the extension).

    Returns a vtkBCCImageData when the file holds a BCC volume (a .vti with
    the lattice description, .sisl, a BCC .raw) and a plain vtkImageData
    otherwise. ``progress`` is an optional callable receiving the reader's
    progress in [0, 1]. Every file is read by the C++ checked reader
    (vtkBCCImageFileReader: the pre-checks, the sidecar, the reader, the
    output checks). Options (they override the sidecar, which the C++ readers
    parse): for .raw any of :data:`RAW_OPTIONS`, for .sisl ``scalar_type``,
    ``spacing``, ``origin``, ``array_name``; none for the other formats.
    """
    path = resolve_link(path)
    if not os.path.lexists(path):
        format_of(path)
        raise FileNotFoundError("no such file: %s" % path)
    ext = os.path.splitext(str(path))[1].lower()
    if options or (ext == ".raw" and read_format_of(path) == ".raw" and
                   not os.path.lexists(sidecar_path(path))):
        sniffed = read_format_of(path)
        if sniffed == ".raw":
            reader = _read_raw(path, options, progress)
        elif sniffed == ".sisl":
            reader = _read_sisl(path, options, progress)
        else:
            raise ValueError("%s files take no read options (got %s)"
                             % (sniffed, ", ".join(sorted(options))))
        output = reader.GetOutputDataObject(0)
        if output is None or output.GetNumberOfPoints() == 0:
            raise VTKError("cannot read %s: the reader produced no samples" % path)
        _check_output(path, output)
        return detach(output)
    reader = _checked_reader(path, progress)
    return detach(reader.GetOutputDataObject(0))


def read_format_of(path):
    """The format (an extension key) of the existing file ``path``: by content, then extension.

    A file whose content names its format (sisl magic, NRRD magic, MetaImage
    keys, VTK XML image) is read as that format whatever its extension (a
    sisl file named ``*.bcc`` opens); a headerless ``.raw`` file keeps its
    extension; anything else needs a supported extension. The content is
    sniffed by the C++ checked reader (vtkBCCImageFileReader.SniffFileFormat).
    """
    from .vtkBCCIO import vtkBCCImageFileReader

    ext = os.path.splitext(str(path))[1].lower()
    if ext == ".raw":
        return ext
    sniffed = _SNIFFED.get(vtkBCCImageFileReader.SniffFileFormat(str(path)))
    if sniffed is None:
        return format_of(path)
    if sniffed == ".nrrd" and ext == ".nhdr":
        return ".nhdr"
    if sniffed == ".mha" and ext == ".mhd":
        return ".mhd"
    return sniffed


def _check_output(path, output):
    """VTKError unless an option-driven raw/sisl read made finite, well-formed geometry."""
    def fail(reason):
        raise VTKError("cannot read %s: %s" % (path, reason))

    spacing, origin = output.GetSpacing(), output.GetOrigin()
    if not all(math.isfinite(v) for v in spacing + origin):
        fail("non-finite spacing or origin")
    if any(not v > 0.0 for v in spacing):
        fail("spacing %s is not positive" % " ".join(map(str, spacing)))
    extent = output.GetExtent()
    if not all(math.isfinite(origin[a] + extent[2 * a + b] * spacing[a])
               for a in range(3) for b in (0, 1)):
        fail("the bounds overflow (spacing %s, origin %s)" % (
            " ".join(map(str, spacing)), " ".join(map(str, origin))))
    if vtkBCCDataModel.vtkBCCImageData.GetLatticeDescriptionError(output):
        fail(vtkBCCDataModel.vtkBCCImageData.GetLatticeDescriptionError(output))


# ----------------------------------------------------------------------------
# Writing
@contextlib.contextmanager
def _atomic_directory(path):
    """A temporary folder beside ``path``; its files replace the targets on success."""
    target_dir = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(target_dir):
        raise FileNotFoundError("cannot write %s: no such directory %s" % (path, target_dir))
    if os.path.exists(path) and not os.path.isfile(path):
        raise IsADirectoryError("cannot write %s: it is not a regular file" % path) \
            if os.path.isdir(path) else OSError("cannot write %s: it is not a regular file "
                                                "(a FIFO or a device)" % path)
    prefix = "." + os.path.basename(path) + "."
    _remove_stale_staging(target_dir, prefix)
    try:
        staging = tempfile.mkdtemp(prefix="%s%d." % (prefix, os.getpid()), dir=target_dir)
    except OSError as error:
        raise type(error)(error.errno, "cannot write %s: %s" % (path, error.strerror)) from None
    _SignalState.staging.append(staging)
    try:
        yield staging
        check_signals()  # interrupted while writing: keep the old files
        main = os.path.basename(path)
        names = sorted(os.listdir(staging), key=lambda name: name == main)
        with _signals_held(), _SignalState.moving:  # Ctrl-C / SIGTERM wait for every file
            for name in names:  # the main file last: a reader never sees it without its data
                os.replace(os.path.join(staging, name), os.path.join(target_dir, name))
    finally:
        _SignalState.staging.remove(staging)
        shutil.rmtree(staging, ignore_errors=True)


def _remove_stale_staging(target_dir, prefix):
    """Removes the staging folders ``<prefix><pid>.XXXX`` of writes whose process is gone
    (killed before the final move); those of running processes stay."""
    try:
        names = os.listdir(target_dir)
    except OSError:
        return
    for name in names:
        match = re.fullmatch(re.escape(prefix) + r"(\d+)\.\w+", name)
        folder = os.path.join(target_dir, name)
        if not match or os.path.islink(folder) or not os.path.isdir(folder):
            continue
        pid = int(match.group(1))
        try:
            os.kill(pid, 0)
            continue  # its writer still runs
        except ProcessLookupError:
            pass
        except (PermissionError, OverflowError):
            continue
        shutil.rmtree(folder, ignore_errors=True)


def _verify_written(path, staged, ext):
    """VTKError unless the staged file reads back through the checked reader's pre-check.

    Writers that do not report a failed stream (MetaIO prints \"file stream is
    fail after write\" and returns) would otherwise leave a truncated file; a
    file that fails here never replaces the old output.
    """
    from .vtkBCCIO import vtkBCCImageFileReader

    if ext == ".raw" and not os.path.exists(staged + ".json"):
        return
    reader = vtkBCCImageFileReader()
    reader.SetFileName(staged)
    try:
        run_algorithm(reader, "x", information_only=True)
    except VTKError as error:
        reason = str(error).split(": ", 1)[-1].replace("Cannot read '%s': " % staged, "")
        full = _disk_full(staged)
        raise VTKError("cannot write %s: the written file is incomplete%s (%s); the old output "
                       "is unchanged" % (path, ": no space left on device" if full else "",
                                         reason), vtkErrorCode.OutOfDiskSpaceError if full
                       else vtkErrorCode.FileFormatError) from None


def _disk_full(staged):
    """Whether the file system of ``staged`` has (almost) no space left."""
    try:
        free = os.statvfs(os.path.dirname(staged))
    except OSError:
        return False
    return free.f_bavail * free.f_frsize < (1 << 16)


@contextlib.contextmanager
def _signals_held():
    """SIGINT and SIGTERM are held back (delivered on exit) in the main thread."""
    import signal
    import threading

    held = {signal.SIGINT, signal.SIGTERM}
    if threading.current_thread() is not threading.main_thread() or \
            not hasattr(signal, "pthread_sigmask"):
        yield
        return
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def _write_json(path, content):
    with open(path, "w", encoding="utf-8") as stream:
        json.dump(content, stream, indent=2)
        stream.write("\n")


def _check_options(ext, options, allowed):
    unknown = sorted(set(options) - set(allowed))
    if unknown:
        raise ValueError("unknown %s write option(s) %s (known: %s)"
                         % (ext, ", ".join(unknown), ", ".join(allowed) or "none"))


def write(data, path, progress=None, **options):
    """Write the image ``data`` (BCC or Cartesian) to ``path``, atomically.

    Options: .vti ``compress`` (default True); .mha/.mhd ``compress``
    (default False); .raw ``layout`` ('interleaved' or 'cosets', BCC only)
    and ``byte_order`` ('little' or 'big'). A .raw file gets a JSON sidecar
    ``<file>.json`` that read() uses; a .sisl file gets one for the spacing,
    origin, element type and array name, which sisl does not store.
    """
    path = resolve_link(path)
    ext = format_of(path)
    if not isinstance(data, vtkImageData):
        raise TypeError("write() needs a vtkImageData, got %s" % type(data).__name__)
    lattice = lattice_of(data)
    check_writable(path, lattice)
    scalars = data.GetPointData().GetScalars()
    if scalars is None and ext != ".vti":
        raise ValueError("cannot write %s: the volume has no active point scalars" % path)

    with deferred_signals(), _atomic_directory(path) as staging:
        staged = os.path.join(staging, os.path.basename(path))
        if ext == ".vti":
            _check_options(ext, options, ("compress",))
            writer = vtkXMLImageDataWriter()
            if not options.get("compress", True):
                writer.SetCompressorTypeToNone()
            writer.SetInputData(data)
        elif ext in (".mha", ".mhd"):
            _check_options(ext, options, ("compress",))
            writer = vtkMetaImageWriter()
            writer.SetCompression(bool(options.get("compress", False)))
            if ext == ".mhd":
                writer.SetRAWFileName(os.path.splitext(staged)[0] + ".raw")
            writer.SetInputData(data)
        elif ext == ".sisl":
            _check_options(ext, options, ())
            writer = _sisl_writer(data, staged)
        else:
            _check_options(ext, options, ("layout", "byte_order"))
            writer = _raw_writer(data, staged, lattice, options)
        if writer is not None:
            writer.SetFileName(staged)
            _attach_progress(writer, progress)
            try:
                run_algorithm(writer, "cannot write %s" % path)
            except VTKError as error:
                # the reason names the output, not the staging folder
                reason = str(error).split(": ", 1)[-1].replace(
                    staging + os.sep, os.path.dirname(os.path.abspath(path)) + os.sep)
                if not _disk_full(staged) and error.code != vtkErrorCode.OutOfDiskSpaceError:
                    raise type(error)("cannot write %s: %s" % (path, reason), error.code) from None
                raise VTKError("cannot write %s: no space left on device (%s); the old output "
                               "is unchanged" % (path, reason),
                               vtkErrorCode.OutOfDiskSpaceError) from None
        _verify_written(path, staged, ext)


def _first_sample_origin(data):
    """The origin that puts storage index (0, 0, 0) of a file at the extent's first sample."""
    extent = data.GetExtent()
    return [o + e * s for o, e, s in zip(data.GetOrigin(), extent[0::2], data.GetSpacing())]


def _sisl_writer(data, staged):
    """The vtkBCCSislWriter; it writes the sidecar itself (WriteSidecar, the default)."""
    from .vtkBCCIO import vtkBCCSislWriter

    scalar_type_name(data.GetPointData().GetScalars().GetDataType())  # a type sidecars can name
    writer = vtkBCCSislWriter()
    writer.SetInputData(data)
    return writer


def _raw_writer(data, staged, lattice, options):
    """The vtkBCCRawWriter for a BCC volume (None for Cartesian: numpy writes it)."""
    scalars = data.GetPointData().GetScalars()
    extent = data.GetExtent()
    settings = _normalise_raw_options({
        "lattice": lattice,
        "dims": [extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1],
        "scalar_type": scalar_type_name(scalars.GetDataType()),
        "components": scalars.GetNumberOfComponents(),
        "byte_order": options.get("byte_order") or "little",
        "header_size": 0,
        "layout": options.get("layout") or "interleaved",
        "spacing": data.GetSpacing(),
        "origin": _first_sample_origin(data),
        "array_name": scalars.GetName() or "Scalars",
    })
    if lattice == "bcc" and extent[4] % 2:
        # The file's first plane is primary; an odd first k would shift the lattice.
        raise FormatError("cannot write a BCC piece whose extent starts at odd k=%d to a raw "
                          "file (its planes would change sub-lattice)" % extent[4])
    if lattice == "bcc":
        from .vtkBCCIO import vtkBCCRawWriter

        writer = vtkBCCRawWriter()
        writer.SetInputData(data)
        writer.SetLayout(_LAYOUTS[settings["layout"]])
        writer.SetDataByteOrder(_BYTE_ORDERS[settings["byte_order"]])
        return writer  # it writes the sidecar itself (WriteSidecar, the default)
    from vtkmodules.util.numpy_support import vtk_to_numpy

    values = vtk_to_numpy(scalars)
    dtype = values.dtype.newbyteorder("<" if settings["byte_order"] == "little" else ">")
    try:
        values.astype(dtype, copy=False).tofile(staged)
        content = {"format": _SIDECAR_FORMAT, "version": _SIDECAR_VERSION}
        content.update(settings)
        content["file_size"] = os.path.getsize(staged)
        _write_json(sidecar_path(staged), content)
    except OSError as error:
        raise OSError("cannot write %s: %s; the old output is unchanged" % (
            staged.replace(os.path.dirname(staged), os.path.dirname(os.path.dirname(staged)), 1),
            "no space left on device" if _disk_full(staged) else error)) from None
    return None
