"""python3 -m vtkbcc under hostile arguments and interruptions: no traceback for any
argument, a command whose result is empty or not finite writes nothing, Ctrl-C and
SIGTERM leave the old output and no staging folder, a write through a symbolic link
keeps the link, and --threads sets the suite's thread count (vtkBCCSMPTools)."""
import hashlib
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData

from vtkbcc import cli as bcccli
from vtkbcc import io as bccio
from vtkbcc.vtkBCCDataModel import vtkBCCSMPTools


def digest(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest()


def staging_folders(folder):
    return [name for name in os.listdir(folder) if name.startswith(".")]


@pytest.fixture
def good_file(tmp_path, cli):
    """An existing output that failed commands must leave as it is."""
    path = tmp_path / "good.vti"
    status, _, err = cli("make", path, "--field", "sphere", "--lattice", "bcc",
                         "--dims", "8", "8", "16", "-q")
    assert status == 0, err
    return path


# -- no traceback for any argument ----------------------------------------------
HUGE = "9" * 400  # an integer no C type holds; float() of it is inf
HOSTILE_ARGUMENTS = [
    ["make", "{out}", "--field", "sphere", "--lattice", "bcc", "--dims", HUGE, "4", "8"],
    ["make", "{out}", "--field", "sphere", "--lattice", "bcc", "--dims", "2147483648", "4", "8"],
    ["make", "{out}", "--field", "sphere", "--lattice", "cc", "--budget", HUGE],
    ["make", "{out}", "--field", "sphere", "--lattice", "cc", "--budget", "-5"],
    ["make", "{out}", "--field", "sphere", "--lattice", "cc", "--budget", "1e3"],
    ["make", "{out}", "--field", "marschner-lobb", "--lattice", "cc", "--budget", "64",
     "--fm", "inf"],
    ["make", "{out}", "--field", "marschner-lobb", "--lattice", "cc", "--budget", "64",
     "--alpha", "nan"],
    ["make", "{out}", "--field", "marschner-lobb", "--lattice", "cc", "--budget", "64",
     "--alpha", HUGE],
    ["make", "{out}", "--field", "sphere", "--lattice", "cc", "--budget", "64",
     "--bounds", "0", "1e309", "0", "1", "0", "1"],
    ["make", "{out}", "--field", "sphere", "--lattice", "cc", "--budget", "64",
     "--bounds", "0", "nan", "0", "1", "0", "1"],
    ["make", "{out}", "--field", "blobs", "--lattice", "cc", "--budget", "64", "--seed", HUGE],
    ["make", "{out}", "--field", "blobs", "--lattice", "cc", "--budget", "64", "--seed", "-1"],
    ["make", "{out}", "--field", "sphere", "--lattice", "cc", "--budget", "64",
     "--radius", "1e999"],
    ["make", "{out}", "--field", "sphere", "--lattice", "cc", "--budget", "64",
     "--threads", "-1"],
    ["make", "{out}", "--field", "sphere", "--lattice", "cc", "--budget", "64",
     "--threads", HUGE],
    ["convert", "{good}", "{out}", "--factor", "inf"],
    ["convert", "{good}", "{out}", "--factor", "nan"],
    ["convert", "{good}", "{out}", "--factor", "1e308"],
    ["convert", "{good}", "{out}", "--dims", HUGE, "2", "2"],
    ["convert", "{good}", "{out}", "--dims", "100000", "100000", "100000"],
    ["info", "{raw}", "--raw-dims", HUGE, "2", "2", "--raw-type", "float"],
    ["info", "{raw}", "--raw-dims", "2", "2", "2", "--raw-type", "float", "--raw-header-size",
     HUGE],
    ["info", "{raw}", "--raw-dims", "2", "2", "2", "--raw-type", "float", "--raw-spacing",
     "1e308", "1e308", "1e308"],
    ["info", "{raw}", "--raw-dims", "2", "2", "2", "--raw-type", "float", "--raw-origin",
     "inf", "0", "0"],
    ["info", "{raw}", "--raw-dims", "2", "2", "2", "--raw-type", "float", "--raw-components",
     HUGE],
    ["probe", "{good}", "--at", "nan", "0", "0"],
    ["probe", "{good}", "--at", HUGE, "0", "0"],
    ["probe", "{good}", "--at", "0", "0", "0", "--view", "inf", "0", "0"],
    ["probe", "{good}", "--at", "0", "0", "0", "--threads", "x"],
    ["gradient", "{good}", "{out}", "--threads", "1e9"],
    ["report", "--seed", HUGE, "--quick"],
    ["report", "--points", HUGE, "--quick"],
]


@pytest.mark.parametrize("arguments", HOSTILE_ARGUMENTS,
                         ids=["-".join(a[:1] + [s[:12] for s in a[-2:]])
                              for a in HOSTILE_ARGUMENTS])
def test_hostile_arguments_fail_with_one_line(tmp_path, good_file, cli, arguments):
    raw = tmp_path / "eight.raw"
    raw.write_bytes(bytes(32))
    out = tmp_path / "out.vti"
    argv = [a.format(out=out, good=good_file, raw=raw, tmp=tmp_path / "fuzz") for a in arguments]
    try:
        status, stdout, stderr = cli(*argv)
    except BaseException as error:  # noqa: B036 - any escape is the failure under test
        pytest.fail("%s escaped main(): %r" % (type(error).__name__, error))
    assert status in (bcccli.EXIT_USAGE, bcccli.EXIT_FAILURE), (status, stderr)
    assert "Traceback" not in stderr
    assert stderr.strip(), "no reason given"
    assert not out.exists()
    assert staging_folders(tmp_path) == []


def test_result_check_refuses_empty_and_new_nan(tmp_path):
    image = vtkImageData()
    with pytest.raises(bcccli.ResultError, match="empty"):
        bcccli.check_result(image, "test")
    image.SetDimensions(2, 2, 2)
    values = np.arange(8, dtype=np.float32)
    image.GetPointData().SetScalars(numpy_to_vtk(values, deep=True))
    bcccli.check_result(image, "test")  # finite: fine
    values[3] = np.nan
    image.GetPointData().SetScalars(numpy_to_vtk(values, deep=True))
    with pytest.raises(bcccli.ResultError, match="1 NaN/infinite"):
        bcccli.check_result(image, "test")
    source = vtkImageData()
    source.DeepCopy(image)
    bcccli.check_result(image, "test", source=source)  # the input had NaN: carried over
    values[:] = np.inf
    image.GetPointData().SetScalars(numpy_to_vtk(values, deep=True))
    with pytest.raises(bcccli.ResultError, match="only NaN"):
        bcccli.check_result(image, "test", source=source)


def test_overflowing_field_leaves_the_old_output(cli, good_file):
    """--chirp-c 1e160: c^2 overflows, every sample is NaN; the good file stays."""
    before = digest(good_file)
    status, _, err = cli("make", good_file, "--field", "chirp", "--lattice", "bcc",
                         "--dims", "8", "8", "16", "--chirp-c", "1e160", "-q")
    assert status == bcccli.EXIT_FAILURE
    assert "NaN" in err and "nothing was written" in err
    assert digest(good_file) == before
    assert staging_folders(good_file.parent) == []


def test_convert_that_overflows_leaves_the_old_output(tmp_path, cli, good_file):
    """A finite Cartesian step at the edge of float: the cubic B-spline's overshoot at
    the step passes FLT_MAX, so the float output would hold infinities; the old output
    stays."""
    big = np.float32(3.3e38)
    values = np.where(np.indices((8, 8, 8))[0] < 4, big, -big).astype(np.float32)
    image = vtkImageData()
    image.SetDimensions(8, 8, 8)
    image.GetPointData().SetScalars(numpy_to_vtk(values.ravel(), deep=True))
    source = tmp_path / "edge.vti"
    bccio.write(image, source)
    before = digest(good_file)
    status, _, err = cli("convert", source, good_file, "--method", "bspline", "-q")
    assert status == bcccli.EXIT_FAILURE, err
    assert "NaN/infinite" in err
    assert digest(good_file) == before


# -- interruptions ---------------------------------------------------------------
@pytest.mark.parametrize("which", [signal.SIGTERM, signal.SIGINT], ids=["SIGTERM", "SIGINT"])
def test_signal_during_write_keeps_old_output(tmp_path, module_env, which):
    """The signal arrives while the new file is being written (its staging folder
    exists): the command ends with 143/130, the staging folder is gone and the old
    output is byte for byte what it was."""
    target = tmp_path / "volume.vti"
    subprocess.run([sys.executable, "-m", "vtkbcc", "make", str(target), "--field", "sphere",
                    "--lattice", "cc", "--budget", "4096", "-q"], env=module_env, check=True,
                   timeout=120)
    before = digest(target)
    process = subprocess.Popen(
        [sys.executable, "-m", "vtkbcc", "make", str(target), "--field", "marschner-lobb",
         "--lattice", "cc", "--budget", "24000000", "--type", "double", "-q"],
        env=module_env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while not staging_folders(tmp_path) and process.poll() is None and \
            time.monotonic() < deadline:
        time.sleep(0.002)
    assert staging_folders(tmp_path), "the write never started"
    process.send_signal(which)
    _, stderr = process.communicate(timeout=120)
    expected = bcccli.EXIT_TERMINATED if which == signal.SIGTERM else bcccli.EXIT_INTERRUPTED
    assert process.returncode == expected, stderr
    assert "unchanged" in stderr and "Traceback" not in stderr
    assert staging_folders(tmp_path) == []
    assert digest(target) == before


def test_sigterm_handler_is_restored(cli, tmp_path):
    """In-process callers keep their own SIGTERM handler after main() returns."""
    def mine(_number, _frame):
        pass
    previous = signal.signal(signal.SIGTERM, mine)
    try:
        status, _, err = cli("make", tmp_path / "a.vti", "--field", "sphere", "--lattice", "cc",
                             "--budget", "64", "-q")
        assert status == 0, err
        assert signal.getsignal(signal.SIGTERM) is mine
    finally:
        signal.signal(signal.SIGTERM, previous)


# -- symbolic links --------------------------------------------------------------
@pytest.mark.parametrize("name", ["linked.vti", "linked.sisl", "linked.raw", "linked.mhd"])
def test_write_through_a_link_keeps_the_link(tmp_path, cli, name):
    real_dir = tmp_path / "store"
    real_dir.mkdir()
    real = real_dir / ("real" + os.path.splitext(name)[1])
    link = tmp_path / name
    lattice = "cc" if name.endswith(".mhd") else "bcc"
    for field in ("sphere", "linear"):  # the second write replaces the first through the link
        if not link.is_symlink():
            link.symlink_to(real)
        status, _, err = cli("make", link, "--field", field, "--lattice", lattice,
                             "--dims", "6", "6", "12", "-q")
        assert status == 0, err
        assert link.is_symlink() and os.readlink(link) == str(real)
    assert real.is_file()
    companions = {".sisl": ".sisl.json", ".raw": ".raw.json", ".mhd": ".raw"}
    extension = os.path.splitext(name)[1]
    if extension in companions:  # companions live beside the real file, not the link
        assert (real_dir / ("real" + companions[extension])).is_file()
        assert not (tmp_path / ("linked" + companions[extension])).exists()
    through_link = bccio.read(link)
    direct = bccio.read(real)
    assert through_link.GetDimensions() == direct.GetDimensions()
    np.testing.assert_array_equal(through_link.GetSpacing(), direct.GetSpacing())
    assert staging_folders(tmp_path) == [] and staging_folders(real_dir) == []


def test_dangling_link_is_written_through(tmp_path, cli):
    real = tmp_path / "later.vti"
    link = tmp_path / "link.vti"
    link.symlink_to(real)
    status, _, err = cli("make", link, "--field", "sphere", "--lattice", "bcc",
                         "--dims", "6", "6", "12", "-q")
    assert status == 0, err
    assert link.is_symlink() and real.is_file()


# -- threads ---------------------------------------------------------------------
@pytest.fixture
def restore_threads():
    threads = vtkBCCSMPTools.GetNumberOfThreads()
    yield
    vtkBCCSMPTools.SetNumberOfThreads(threads)


def test_threads_setting(restore_threads):
    from vtkmodules.vtkCommonCore import vtkSMPTools

    vtkBCCSMPTools.SetNumberOfThreads(1)
    assert vtkBCCSMPTools.GetBackend() == "Sequential"
    assert vtkBCCSMPTools.GetEstimatedNumberOfThreads() == 1
    vtkBCCSMPTools.SetNumberOfThreads(0)
    if vtkSMPTools.GetBackend() == "Sequential":
        assert vtkBCCSMPTools.GetBackend() == "STDThread"
        assert vtkSMPTools.GetBackend() == "Sequential"  # the global setting is untouched
    assert vtkBCCSMPTools.GetEstimatedNumberOfThreads() >= 1


def test_threads_flag_gives_the_same_volume(tmp_path, cli, restore_threads, good_file):
    outputs = []
    for threads in ("1", "0", "2"):
        out = tmp_path / ("gradient_%s.vti" % threads)
        status, _, err = cli("gradient", good_file, out, "--threads", threads, "-q")
        assert status == 0, err
        assert vtkBCCSMPTools.GetNumberOfThreads() == int(threads)
        outputs.append(bccio.read(out))
    arrays = [o.GetPointData().GetArray("Gradient") for o in outputs]
    reference = np.array([arrays[0].GetTuple3(i) for i in range(arrays[0].GetNumberOfTuples())])
    for array in arrays[1:]:
        other = np.array([array.GetTuple3(i) for i in range(array.GetNumberOfTuples())])
        np.testing.assert_array_equal(other, reference)


def test_threads_environment_variable(module_env):
    env = dict(module_env, VTKBCC_THREADS="1")
    code = ("from vtkbcc.vtkBCCDataModel import vtkBCCSMPTools as t; "
            "print(t.GetNumberOfThreads(), t.GetBackend())")
    result = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                            text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["1", "Sequential"]
    env["VTKBCC_THREADS"] = "many"
    result = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True,
                            text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.split()[0] == "0" and "VTKBCC_THREADS" in result.stderr


# -- full disks, read-only folders, leftovers of killed writes ----------------------------
@pytest.fixture
def small_tmpfs(tmp_path):
    """A 2 MB tmpfs mounted for the test (root only; skipped with the reason otherwise)."""
    if os.geteuid() != 0:
        pytest.skip("mounting a small tmpfs needs root")
    mount = tmp_path / "full"
    mount.mkdir()
    result = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", str(mount)],
                            capture_output=True, text=True)
    if result.returncode != 0:
        pytest.skip("cannot mount a tmpfs here: %s" % result.stderr.strip())
    try:
        yield mount
    finally:
        subprocess.run(["umount", "-l", str(mount)], check=False)


def _cartesian_volume(path, n):
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    values = np.random.default_rng(n).random(n ** 3, dtype=np.float32)  # incompressible
    array = numpy_to_vtk(values, deep=1)
    array.SetName("Scalars")
    image.GetPointData().SetScalars(array)
    bccio.write(image, path)


@pytest.mark.parametrize("ext,lattice", [(".vti", "cc"), (".mha", "cc"), (".mhd", "cc"),
                                         (".raw", "cc"), (".raw", "bcc"), (".sisl", "bcc"),
                                         (".vti", "bcc")])
def test_full_disk_keeps_the_old_output(tmp_path, small_tmpfs, run_module, ext, lattice):
    """A write that runs out of space (MetaIO only prints "file stream is fail after
    write") exits 1, says why and leaves the old output and no staging folder."""
    small, big = tmp_path / "small.vti", tmp_path / "big.vti"
    _cartesian_volume(small, 6)
    _cartesian_volume(big, 100)  # 4 MB of samples: more than the 2 MB disk
    target = small_tmpfs / ("out" + ext)
    result = run_module("convert", "--to", lattice, small, target, "-q")
    assert result.returncode == 0, result.stderr
    before = {name: digest(small_tmpfs / name) for name in os.listdir(small_tmpfs)}
    result = run_module("convert", "--to", lattice, big, target, "-q")
    assert result.returncode == 1, result.stderr
    assert "Traceback" not in result.stderr
    assert "no space left on device" in result.stderr or "disk full" in result.stderr, \
        result.stderr
    assert str(target) in result.stderr and ".out" not in result.stderr.split(": error: ")[-1]
    assert result.stderr.count("MetaImage:") <= 1, result.stderr  # MetaIO's own line, once
    assert {name: digest(small_tmpfs / name) for name in os.listdir(small_tmpfs)} == before


def test_read_only_folder_message_names_the_output(tmp_path, cli, good_file):
    folder = tmp_path / "ro"
    folder.mkdir()
    if os.geteuid() == 0:
        result = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=1m,ro", "tmpfs",
                                 str(folder)], capture_output=True, text=True)
        if result.returncode != 0:
            pytest.skip("cannot mount a read-only tmpfs here: %s" % result.stderr.strip())
    else:
        folder.chmod(0o555)
    try:
        target = folder / "out.vti"
        status, _, err = cli("convert", good_file, target, "-q")
        assert status == 1
        message = err.strip().splitlines()[-1]
        assert ("cannot write %s:" % target) in message and ".out.vti." not in message, message
    finally:
        if os.geteuid() == 0:
            subprocess.run(["umount", "-l", str(folder)], check=False)
        else:
            folder.chmod(0o755)


def test_leftover_staging_folder_is_removed_by_the_next_write(tmp_path, cli, good_file):
    """A write killed before its final move leaves ``.out.vti.<pid>.XXXX``; the next write
    of that output removes it (a folder of a process that still runs stays)."""
    finished = subprocess.Popen(["true"])
    finished.wait()
    dead = tmp_path / (".out.vti.%d.abcdef" % finished.pid)
    alive = tmp_path / (".out.vti.%d.ghijkl" % os.getpid())
    for folder in (dead, alive):
        folder.mkdir()
        (folder / "out.vti").write_bytes(b"partial")
    status, _, err = cli("convert", good_file, tmp_path / "out.vti", "-q")
    assert status == 0, err
    assert not dead.exists() and alive.exists()


def test_signal_while_vtk_is_busy_ends_the_process(tmp_path, module_env):
    """A signal that arrives while the main thread is stuck in C++ (here a select that
    Python resumes after its handler ran) still ends the process, with 143."""
    script = ("import os, select, signal\n"
              "from vtkbcc import io\n"
              "with io.deferred_signals():\n"
              "    os.kill(os.getpid(), signal.SIGTERM)\n"
              "    select.select([], [], [], 60)\n")
    start = time.monotonic()
    result = subprocess.run([sys.executable, "-c", script], env=module_env, capture_output=True,
                            text=True, timeout=60)
    assert result.returncode == bcccli.EXIT_TERMINATED, result.stderr
    assert "unchanged" in result.stderr
    assert time.monotonic() - start < 30
