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
import os
import re
import sys
import shutil
import tempfile
import warnings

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
    "FormatError", "VTKError", "VTKFileNotFoundError", "VTKOptionError", "read", "write", "run_algorithm", "capture_vtk_errors",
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
        # (VTK names UserError "NoError")
        self.code_name = "UserError" if code == vtkErrorCode.UserError else \
            vtkErrorCode.GetStringFromErrorCode(code) if code else "NoError"


class VTKFileNotFoundError(VTKError, FileNotFoundError):
    """A VTK reader reported vtkErrorCode::FileNotFoundError (also a FileNotFoundError)."""


class VTKOptionError(VTKError, ValueError):
    """A VTK reader refused its settings (vtkErrorCode::UserError: a bad read option)."""


#: vtkErrorCode -> the exception class run_algorithm raises for it (VTKError otherwise)
_ERROR_CLASSES = {vtkErrorCode.FileNotFoundError: VTKFileNotFoundError,
                  vtkErrorCode.UserError: VTKOptionError}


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
_SCALAR_NAMES = {v: k for k, v in SCALAR_TYPES.items()}

#: the options of a .raw file (keyword arguments of read(), keys of the sidecar)
RAW_OPTIONS = ("lattice", "dims", "scalar_type", "components", "byte_order",
               "header_size", "layout", "spacing", "origin", "array_name")
#: layout / byte order option values -> vtkBCCRawReader::LayoutType / ::ByteOrderType
_LAYOUTS = {"interleaved": vtkBCCRawReader.INTERLEAVED_PLANES,
            "cosets": vtkBCCRawReader.SEPARATE_COSETS}
_BYTE_ORDERS = {"little": vtkBCCRawReader.BYTE_ORDER_LITTLE_ENDIAN,
                "big": vtkBCCRawReader.BYTE_ORDER_BIG_ENDIAN}
_SIDECAR_FORMAT = "vtkbcc-raw"
_SIDECAR_VERSION = 1


def memory_budget():
    """Largest decoded volume (bytes) a read may allocate (VTKBCC_MEMORY_BUDGET, default 4 GiB).

    The same variable, when set, is the budget of every algorithm of the suite
    (DataModel/vtkBCCAllocation.h; MemAvailable when it is unset)."""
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
def resolve_link(path):
    """``path`` with symbolic links followed (a dangling link gives its target): files
    are written to and their companions (sidecar, .mhd data) live beside the real file,
    so writing through a link keeps the link."""
    path = os.fspath(path)
    return os.path.realpath(path) if os.path.islink(path) else path


def sidecar_path(path):
    """The JSON sidecar of a .raw or .sisl file: ``<file>.json`` beside the real file."""
    return resolve_link(path) + ".json"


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


#: the checked reader's format names -> the extension key of _FORMATS
_SNIFFED = {"sisl": ".sisl", "nrrd": ".nrrd", "metaimage": ".mha", "vti": ".vti", "raw": ".raw"}


def _options_json(options):
    """The read options as the JSON object the C++ readers parse (bccSidecar.h)."""
    def plain(value):
        if hasattr(value, "tolist"):  # numpy scalars and arrays
            return value.tolist()
        if isinstance(value, (tuple, set)):
            return list(value)
        raise ValueError("read option values must be numbers, strings or lists of them, got %r"
                         % (value,))
    return json.dumps(options, default=plain)


def _checked_reader(path, progress, options=None):
    """The C++ checked reader (vtkBCCImageFileReader) on ``path``, updated; VTKError on a refusal.

    It is the one implementation of the file rules: the same file is accepted or
    refused, for the same reason, in Python, the command line, C++ and ParaView.
    ``options`` (raw/sisl read options) go to it as JSON, parsed and validated
    by the sidecar's parser; a bad option is a VTKOptionError (a ValueError).
    """
    from .vtkBCCIO import vtkBCCImageFileReader

    reader = vtkBCCImageFileReader()
    reader.SetFileName(str(path))
    if options:
        reader.SetReadOptions(_options_json(options))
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
    output checks). Options replace the sidecar's values (or stand in for a
    missing sidecar) and are parsed by the same C++ parser: for .raw any of
    :data:`RAW_OPTIONS`, for .sisl ``scalar_type``, ``spacing``, ``origin``,
    ``array_name``; none for the other formats.
    """
    path = resolve_link(path)
    if not os.path.lexists(path):
        format_of(path)
        raise FileNotFoundError("no such file: %s" % path)
    return detach(_checked_reader(path, progress, options).GetOutputDataObject(0))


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
            _replace_all(staging, target_dir, names)
    finally:
        _SignalState.staging.remove(staging)
        shutil.rmtree(staging, ignore_errors=True)


def _replace_all(staging, target_dir, names):
    """Moves the staged files ``names`` over their targets, in order (the main file last:
    a reader never sees it without its data), or none of them.

    Before a target is replaced its old version is kept in the staging folder (a hard
    link, or the file itself moved there where the file system has no links). When a move
    fails, the files moved so far are put back, so a new sidecar never stays beside the
    old data file; the error says so.
    """
    kept = []  # (target, its old version in staging or None)
    try:
        for name in names:
            target = os.path.join(target_dir, name)
            old = None
            if os.path.lexists(target):
                old = os.path.join(staging, name + ".previous")
                try:
                    os.link(target, old, follow_symlinks=False)
                except OSError:
                    os.replace(target, old)
            kept.append((target, old))
            os.replace(os.path.join(staging, name), target)
    except OSError as error:
        restored = True
        for target, old in reversed(kept):
            try:
                if old is not None:
                    os.replace(old, target)
                elif os.path.lexists(target):
                    os.remove(target)
            except OSError:
                restored = False
        raise type(error)(error.errno, "cannot write %s: %s; %s" % (
            os.path.join(target_dir, names[-1]), error.strerror,
            "the old files are unchanged" if restored else
            "the old files could not all be put back")) from None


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


def _verify_written(path, staged, ext, data):
    """VTKError unless the staged file reads back through the checked reader's pre-check.

    Writers that do not report a failed stream (MetaIO prints \"file stream is
    fail after write\" and returns) would otherwise leave a truncated file; a
    file that fails here never replaces the old output. A volume whose samples
    are over the readers' decoded-size limit (memory_budget()) is not checked:
    the pre-check refuses any file of that size before it looks at it.
    """
    from .vtkBCCIO import vtkBCCImageFileReader

    if ext == ".raw" and not os.path.exists(staged + ".json"):
        return
    scalars = data.GetPointData().GetScalars()
    if scalars is not None and \
            scalars.GetDataSize() * scalars.GetDataTypeSize() > memory_budget():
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


#: the compression methods of write()'s ``compression`` option
COMPRESSIONS = ("auto", "none", "zlib", "lz4")
#: the methods each written format can store ('auto' picks among them)
FORMAT_COMPRESSIONS = {".vti": ("none", "zlib", "lz4"), ".mha": ("none", "zlib"),
                       ".mhd": ("none", "zlib"), ".raw": ("none",), ".sisl": ("none",)}
#: scalar bytes from which 'auto' writes a .vti with lz4 instead of zlib: below it
#: zlib's write takes a fraction of a second and its file is smaller; above it zlib's
#: write grows to several times lz4's (docs/benchmarks/compression.md)
AUTO_LZ4_BYTES = 16 * 2 ** 20


def compression_of(ext, data, options):
    """The compression method write() uses for ``data`` in format ``ext``.

    Reads ``compression`` and ``compress`` from ``options`` (see write()); raises
    ValueError for an unknown method, for both options at once, and for a method
    the format cannot store.
    """
    method = options.get("compression")
    if method is not None and "compress" in options:
        raise ValueError("give compression or compress, not both")
    if method is None:
        if "compress" not in options:
            method = "auto"
        elif not options["compress"]:
            method = "none"
        else:
            method = "auto" if ext == ".vti" else "zlib"
    check_compression(ext, method)
    if method != "auto":
        return method
    if ext != ".vti":
        return "none"
    scalars = data.GetPointData().GetScalars()
    size = 0 if scalars is None else scalars.GetDataSize() * scalars.GetDataTypeSize()
    return "lz4" if size >= AUTO_LZ4_BYTES else "zlib"


def check_compression(ext, method):
    """ValueError unless ``method`` (one of COMPRESSIONS) can be written to format ``ext``."""
    if method not in COMPRESSIONS:
        raise ValueError("unknown compression %r (known: %s)" % (method, ", ".join(COMPRESSIONS)))
    allowed = FORMAT_COMPRESSIONS.get(ext, ("none",))
    if method != "auto" and method not in allowed:
        raise ValueError("%s files cannot be written with %s compression (%s stores %s)" % (
            ext, method, ext, " or ".join(allowed) if len(allowed) > 1 else "none only"))


def write(data, path, progress=None, **options):
    """Write the image ``data`` (BCC or Cartesian) to ``path``, atomically.

    Options: ``compression`` ('auto', 'none', 'zlib' or 'lz4'; see
    COMPRESSIONS): .vti honours all four ('auto': zlib below AUTO_LZ4_BYTES of
    scalars, lz4 from there on), .mha/.mhd 'none' and 'zlib' ('auto': none),
    .raw and .sisl 'none' only ('auto': none); a method a format cannot store
    is refused (ValueError), never ignored. ``compress`` (a bool) is the older
    spelling: False is 'none', True the format's compressing method (.vti
    'auto', .mha/.mhd 'zlib'). .raw ``layout`` ('interleaved' or 'cosets', BCC
    only) and ``byte_order`` ('little' or 'big'). A .raw file gets a JSON sidecar
    ``<file>.json`` that read() uses; a .sisl file gets one for the spacing,
    origin, element type and array name, which sisl does not store.
    """
    path = resolve_link(path)
    if os.path.islink(path):  # links followed to the end are no link: this one loops
        raise OSError("cannot write %s: it is a symbolic link loop" % path)
    ext = format_of(path)
    if not isinstance(data, vtkImageData):
        raise TypeError("write() needs a vtkImageData, got %s" % type(data).__name__)
    lattice = lattice_of(data)
    check_writable(path, lattice)
    scalars = data.GetPointData().GetScalars()
    if scalars is None and ext != ".vti":
        raise ValueError("cannot write %s: the volume has no active point scalars" % path)
    method = compression_of(ext, data, options)
    _check_write_budget(path, ext, method, data, lattice, options)

    with deferred_signals(), _atomic_directory(path) as staging:
        staged = os.path.join(staging, os.path.basename(path))
        if ext == ".vti":
            _check_options(ext, options, ("compress", "compression"))
            writer = vtkXMLImageDataWriter()
            # appended data as raw bytes, as ParaView writes it: base64 would add a third
            writer.SetEncodeAppendedData(False)
            if method == "none":
                writer.SetCompressorTypeToNone()
            elif method == "lz4":
                writer.SetCompressorTypeToLZ4()
            else:
                writer.SetCompressorTypeToZLib()
            writer.SetInputData(data)
        elif ext in (".mha", ".mhd"):
            _check_options(ext, options, ("compress", "compression"))
            writer = vtkMetaImageWriter()
            writer.SetCompression(method == "zlib")
            if ext == ".mhd":
                writer.SetRAWFileName(os.path.splitext(staged)[0] + ".raw")
            writer.SetInputData(data)
        elif ext == ".sisl":
            _check_options(ext, options, ("compress", "compression"))
            writer = _sisl_writer(data, staged)
        else:
            _check_options(ext, options, ("layout", "byte_order", "compress", "compression"))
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
        _verify_written(path, staged, ext, data)


#: the uncompressed block of vtkXMLWriter (its BlockSize default): it compresses and
#: writes a .vti's arrays block by block
XML_BLOCK_BYTES = 32768


def write_work_bytes(ext, method, data, lattice, options=None):
    """The bytes write() allocates beside the samples when it writes ``data`` to format
    ``ext`` with compression ``method``, and what allocates them (for the memory budget).

    .vti: vtkXMLWriter's block and its compressed copy (appended raw, no encoded one). .mha/.mhd with zlib:
    MetaIO deflates the whole payload into one buffer of the payload's size before it
    writes, and when the data do not compress that buffer grows by copying into a larger
    one: counted as three payloads, its peak on random bytes. A
    Cartesian .raw: numpy's byte-swapped copy when the byte order is not the host's. The
    BCC .raw and .sisl writers (vtkBCCVolumeWriter) check their own buffers; the JSON
    sidecars are a few hundred bytes. Returns (0, "") when nothing of the volume's size
    is allocated.
    """
    scalars = data.GetPointData().GetScalars()
    if scalars is None:
        return 0, ""
    payload = float(scalars.GetDataSize()) * scalars.GetDataTypeSize()
    if ext == ".vti":
        return 2 * XML_BLOCK_BYTES, "vtkXMLImageDataWriter's blocks"
    if ext in (".mha", ".mhd") and method == "zlib":
        return 3 * payload, "MetaIO's in-memory zlib copy of the samples"
    if ext == ".raw" and lattice == "cc":
        order = (options or {}).get("byte_order") or "little"
        if scalars.GetDataTypeSize() > 1 and order != sys.byteorder:
            return payload, "the byte-swapped copy of the samples"
    return 0, ""


def _check_write_budget(path, ext, method, data, lattice, options):
    """VTKError naming the bytes when write()'s work space does not fit the memory budget
    (DataModel/vtkBCCAllocation.h); nothing has been created yet."""
    from .vtkBCCIO import vtkBCCVolumeWriter

    work, what = write_work_bytes(ext, method, data, lattice, options)
    if not work:
        return
    instead = "write without compression, a smaller volume or free memory" \
        if method not in ("none", "auto") else "write a smaller volume or free memory"
    refusal = vtkBCCVolumeWriter.GetMemoryBudgetRefusal(
        float(work), "Writing %s (%s)" % (path, what), instead, float(data.GetNumberOfPoints()))
    if refusal:
        raise VTKError("cannot write %s: %s The old output is unchanged." % (path, refusal),
                       vtkErrorCode.UnknownError)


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
    settings = {
        "lattice": lattice,
        "dims": [extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1],
        "scalar_type": scalar_type_name(scalars.GetDataType()),
        "components": scalars.GetNumberOfComponents(),
        "byte_order": options.get("byte_order") or "little",
        "header_size": 0,
        "layout": options.get("layout") or "interleaved",
        "spacing": list(data.GetSpacing()),
        "origin": _first_sample_origin(data),
        "array_name": scalars.GetName() or "Scalars",
    }
    for key, known in (("byte_order", _BYTE_ORDERS), ("layout", _LAYOUTS)):
        if settings[key] not in known:
            raise ValueError("raw %s must be one of %s, got %r" % (key, ", ".join(known),
                                                                   settings[key]))
    if lattice == "cc" and settings["layout"] != "interleaved":
        raise ValueError("a Cartesian raw file has no cosets; layout must be 'interleaved'")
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
