"""Hostile input: the regression files of Testing/Data/corrupt, the lattice description,
overflowing resampler parameters, allocation failures, and a quick corruption run.

Every corrupted file must end in a clean error (a one-line message, exit status 1
or 2, no traceback) or a correct read; never a crash, hang or silent zero fill.
"""
import os
import pathlib
import sys
import resource
import subprocess

import numpy as np
import pytest
import vtk
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

import vtkbcc
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "Fuzz"))
import bcc_fuzz as bccfuzz  # noqa: E402  (Testing/Fuzz: the corruption generator)
from vtkbcc import io as bccio

from conftest import DATA

CORRUPT = DATA / "corrupt"

#: file -> a piece of the clean error it must give
EXPECTED_ERRORS = {
    "nrrd_short_payload.nrrd": "shorter than declared",
    "nrrd_long_payload.nrrd": "longer than declared",
    "nrrd_gzip_short.nrrd": "decompresses to 50 bytes",
    "nrrd_gzip_truncated.nrrd": "truncated",
    "nrrd_dimension5.nrrd": "dimension 5",
    "nrrd_size_zero.nrrd": "must be >= 1",
    "nrrd_sizes_overflow.nrrd": "memory budget",
    "nrrd_type_block.nrrd": "unsupported type 'block'",
    "nrrd_nan_spacing.nrrd": "non-finite",
    "nrrd_nul_header.nrrd": "NUL byte",
    "nrrd_inf_origin.nrrd": "non-finite",
    "mha_no_compressed_size.mha": "needs CompressedDataSize",
    "mha_unknown_key.mha": "unknown MetaImage key DimSise",
    "mha_key_case.mha": "unknown MetaImage key ComprEssedDataSize",
    "mha_string_type.mha": "MET_STRING",
    "mha_zero_spacing.mha": "must be positive",
    "mha_inf_origin.mha": "non-finite",
    "mha_short_payload.mha": "shorter than declared",
    "mha_ndims4.mha": "NDims 4",
    "mha_channels0.mha": "0 components",
    "vti_huge_extent.vti": "536870912 expected",
    "vti_inverted_extent.vti": "inverted",
    "vti_extent_past_2_31.vti": "past 2^31",
    "vti_nan_origin.vti": "non-finite",
    "vti_negative_spacing.vti": "must be positive",
    "vti_overflowing_bounds.vti": "bounds overflow",
    "vti_string_array.vti": "unsupported type 'String'",
    "vti_short_ascii.vti": "3 values, 60 expected",
    "vti_no_point_data.vti": "no point data arrays",
    "vti_entity.vti": "DOCTYPE/ENTITY",
    "vti_deep_nesting.vti": "nested too deeply",
    "nrrd_gzip_two_members.nrrd": "a second gzip member",
    "nrrd_gzip_trailing_garbage.nrrd": "bytes follow the end of the stream (trailing data)",
    "nrrd_kinds_rgb_six.nrrd": "the kind has 3",
    "mha_zlib_trailing_garbage.mha": "bytes follow the end of the stream",
    "vti_appended_one_byte_short.vti": "a payload is shorter than its header says",
    "vti_appended_tag_doubled.vti": "'_' mark",
    "vti_lattice_version2.vti": "unknown version 2",
    "vti_lattice_two_values.vti": "must hold one value",
    "raw_sidecar_components_1e308.raw": "components must be 1 to 256",
    "raw_sidecar_dims_nested.raw": "dims must be an integer",
    "raw_sidecar_nan_spacing.raw": "spacing must be a finite number",
}


@pytest.mark.parametrize("name", sorted(EXPECTED_ERRORS))
def test_regression_file_gives_a_clean_error(name):
    path = str(CORRUPT / name)
    with pytest.raises((OSError, ValueError)) as raised:
        bccio.read(path)
    assert EXPECTED_ERRORS[name] in str(raised.value)
    # info and a reader update in a time-limited forked subprocess
    outcome, detail = bccfuzz.run_case(path, timeout=20)
    assert outcome == "clean error", detail
    assert EXPECTED_ERRORS[name] in detail


def test_regression_files_are_all_listed():
    names = {p.name for p in CORRUPT.iterdir()
             if p.suffix not in (".py", ".json") and "_ok." not in p.name}
    assert names == set(EXPECTED_ERRORS)


@pytest.mark.parametrize("name", ["nrrd_dimension5.nrrd", "vti_lattice_version2.vti",
                                  "raw_sidecar_components_1e308.raw"])
def test_cli_info_is_one_line_without_traceback(name, run_module):
    result = run_module("info", CORRUPT / name)
    assert result.returncode in (1, 2)
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("python3 -m vtkbcc info: error: "), lines


def test_small_first_axis_is_not_taken_for_components():
    volume = bccio.read(CORRUPT / "nrrd_small_first_axis_ok.nrrd")
    assert volume.GetDimensions() == (3, 4, 5)
    assert volume.GetPointData().GetScalars().GetNumberOfComponents() == 1
    np.testing.assert_array_equal(vtk_to_numpy(volume.GetPointData().GetScalars()),
                                  np.arange(1, 61, dtype=np.uint8))


def test_nrrd_with_declared_components(tmp_path):
    path = tmp_path / "vectors.nrrd"
    path.write_bytes(b"NRRD0004\ntype: uchar\ndimension: 4\nsizes: 2 3 4 5\n"
                     b"kinds: vector domain domain domain\nencoding: raw\n\n" + bytes(range(1, 121)))
    volume = bccio.read(path)
    assert volume.GetDimensions() == (3, 4, 5)
    assert volume.GetPointData().GetScalars().GetNumberOfComponents() == 2


def test_sisl_named_bcc_opens_by_its_magic():
    with pytest.warns(RuntimeWarning, match="element type float32 was inferred"):
        volume = bccio.read(CORRUPT / "sisl_named_bcc_ok.bcc")  # no sidecar: the type is said
    assert vtkbcc.is_bcc(volume)
    assert bccio.format_name(str(CORRUPT / "sisl_named_bcc_ok.bcc")) == "sisl BCC lattice"


def test_content_decides_over_extension(tmp_path):
    nrrd = (CORRUPT / "nrrd_small_first_axis_ok.nrrd").read_bytes()
    disguised = tmp_path / "volume.vti"
    disguised.write_bytes(nrrd)
    assert bccio.read(disguised).GetDimensions() == (3, 4, 5)
    unknown = tmp_path / "volume.dat"
    unknown.write_bytes(b"\x01\x02\x03")
    with pytest.raises(bccio.FormatError):
        bccio.read(unknown)


def test_valid_files_still_read():
    assert bccio.read(CORRUPT / "vti_ascii_ok.vti").GetDimensions() == (3, 4, 5)
    assert vtkbcc.is_bcc(bccio.read(CORRUPT / "vti_lattice_ok.vti"))


# -- the field-data lattice description ---------------------------------------
def _image_with_description(array):
    image = vtk.vtkImageData()
    image.SetDimensions(3, 3, 4)
    image.GetPointData().SetScalars(numpy_to_vtk(np.ones(36)))
    array.SetName("BCCLattice")
    image.GetFieldData().AddArray(array)
    return image


def _description(values, array_type=vtk.vtkDoubleArray, components=1):
    array = array_type()
    array.SetNumberOfComponents(components)
    for v in values:
        array.InsertNextValue(v)
    return array


@pytest.mark.parametrize("array,reason", [
    (_description([2]), "unknown version 2"),
    (_description([0]), "unknown version 0"),
    (_description([float("nan")]), "not an integer"),
    (_description([float("inf")]), "not an integer"),
    (_description([1.5]), "not an integer"),
    (_description([1e300]), "unknown version"),
    (_description([1, 1], components=2), "must hold one value"),
    (_description([]), "must hold one value"),
    (_description([1, 2]), "unknown version 2"),
])
def test_malformed_lattice_description_is_an_error(array, reason):
    image = _image_with_description(array)
    error = vtkbcc.vtkBCCImageData.GetLatticeDescriptionError(image)
    assert reason in error
    with bccio.capture_vtk_errors() as errors:
        assert not vtkbcc.vtkBCCImageData.HasLatticeDescription(image)
        assert vtkbcc.vtkBCCImageData.GetBCCView(image) is None
    assert any("Malformed BCC lattice description" in e for e in errors)


def test_string_lattice_description_is_an_error():
    array = vtk.vtkStringArray()
    array.InsertNextValue("1")
    image = _image_with_description(array)
    assert "not a numeric array" in vtkbcc.vtkBCCImageData.GetLatticeDescriptionError(image)
    with bccio.capture_vtk_errors():
        assert not vtkbcc.vtkBCCImageData.HasLatticeDescription(image)


def test_valid_lattice_descriptions():
    for values in ([1], [1, 1, 1]):  # appended pieces repeat the version
        image = _image_with_description(_description(values, vtk.vtkIntArray))
        assert vtkbcc.vtkBCCImageData.GetLatticeDescriptionError(image) == ""
        assert vtkbcc.vtkBCCImageData.HasLatticeDescription(image)
    plain = vtk.vtkImageData()
    assert vtkbcc.vtkBCCImageData.GetLatticeDescriptionError(plain) == ""
    assert not vtkbcc.vtkBCCImageData.HasLatticeDescription(plain)


def test_add_description_replaces_a_malformed_one():
    image = _image_with_description(_description([7]))
    with bccio.capture_vtk_errors():
        vtkbcc.vtkBCCImageData.AddLatticeDescription(image)
        assert vtkbcc.vtkBCCImageData.HasLatticeDescription(image)


# -- numeric parameters and allocation ----------------------------------------
def _cartesian(spacing=(1.0, 1.0, 1.0)):
    image = vtk.vtkImageData()
    image.SetDimensions(8, 8, 8)
    image.SetSpacing(*spacing)
    image.GetPointData().SetScalars(numpy_to_vtk(np.linspace(1, 2, 512)))
    return image


@pytest.mark.parametrize("factor", [float("nan"), float("inf"), 1e308, 1e-308, -1.0, 0.0])
def test_resampler_refuses_overflowing_spacing_factor(factor):
    resampler = vtkbcc.vtkBCCResampleFromCartesian()
    resampler.SetInputData(_cartesian())
    resampler.SetSpacingFactor(factor)
    with pytest.raises(bccio.VTKError):
        bccio.run_algorithm(resampler, "resample")


@pytest.mark.parametrize("spacing", [(1e308, 1.0, 1.0), (1.0, float("nan"), 1.0)])
def test_resampler_refuses_overflowing_input_spacing(spacing):
    resampler = vtkbcc.vtkBCCResampleFromCartesian()
    resampler.SetInputData(_cartesian(spacing))
    with pytest.raises(bccio.VTKError):
        bccio.run_algorithm(resampler, "resample")


def test_interpolator_allocation_failure_is_an_error():
    """Initialize under an address-space limit: false with an error, not std::terminate,
    for a scheme that needs the samples as doubles (128 MiB); barycentric reads the
    uint8 samples in place and needs no more memory."""
    n = 256 ** 3  # 16 MiB of uint8 samples, 128 MiB as doubles
    pid = os.fork()
    if pid == 0:
        status = 3
        try:
            volume = vtkbcc.vtkBCCImageData()
            volume.SetDimensions(256, 256, 256)
            volume.GetPointData().SetScalars(numpy_to_vtk(np.ones(n, np.uint8), deep=1))
            interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName("quintic-box-spline")
            in_place = vtkbcc.vtkBCCInterpolatorFactory.NewByName("barycentric")
            with open("/proc/self/status") as stream:
                vm = [int(line.split()[1]) * 1024 for line in stream if line.startswith("VmSize")][0]
            limit = vm + 64 * 1024 * 1024
            resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
            with bccio.capture_vtk_errors() as errors:
                ok = interpolator.Initialize(volume)
            status = 0 if (not ok and any("allocate" in e for e in errors)) else 1
            if status == 0 and not in_place.Initialize(volume):
                status = 2
        finally:
            os._exit(status)
    _, status = os.waitpid(pid, 0)
    assert os.WIFEXITED(status), "the child died of signal %d" % os.WTERMSIG(status)
    assert os.WEXITSTATUS(status) == 0


# -- the corruption generator ---------------------------------------------------
def test_quick_corruption_run(tmp_path, capsys):
    counts = bccfuzz.run(300, str(tmp_path), seed=11, timeout=20)
    print(capsys.readouterr().out)
    assert counts["failures"] == [], counts["failures"][:5]
    assert counts["clean error"] + counts["correct read"] == 300
    assert counts["clean error"] > 100 and counts["correct read"] > 10


def test_fuzz_command_line(tmp_path, module_env):
    script = pathlib.Path(bccfuzz.__file__)
    result = subprocess.run([sys.executable, str(script), "--cases", "40", "--write-cases", "12",
                             "--out", str(tmp_path), "--seed", "5", "-q"],
                            capture_output=True, text=True, timeout=600, env=module_env)
    for bad in (["--cases", "0"], ["--timeout", "nan"], ["--seed", "-3"]):
        refused = subprocess.run([sys.executable, str(script), "--out", str(tmp_path)] + bad,
                                 capture_output=True, text=True, timeout=60, env=module_env)
        assert refused.returncode == 2 and "Traceback" not in refused.stderr, refused.stderr
    assert result.returncode == 0, result.stdout + result.stderr
    assert "read cases 40 " in result.stdout and "crashes 0, hangs 0, tracebacks 0, silent " \
        "accepts 0, disagreements 0" in result.stdout, result.stdout
    assert "write cases 12, " in result.stdout and "data losses 0, leftovers 0" in result.stdout


def test_quick_write_run(tmp_path, module_env):
    """Full disk (a 2 MB tmpfs as root), kills at random moments, special outputs: the old
    output survives every failed or interrupted write, the next write cleans up. Run as a
    command (a fresh interpreter's signal handling, not pytest's)."""
    script = pathlib.Path(bccfuzz.__file__)
    result = subprocess.run([sys.executable, str(script), "--cases", "1", "--write-cases", "40",
                             "--out", str(tmp_path), "--seed", "3"],
                            capture_output=True, text=True, timeout=600, env=module_env)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "write cases 40, " in result.stdout and "crashes 0, hangs 0, tracebacks 0, data " \
        "losses 0, leftovers 0" in result.stdout, result.stdout


def test_memory_budget_is_checked_before_reading(tmp_path, monkeypatch):
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", "50")  # the file holds 60 samples
    assert bccio.memory_budget() == 50
    for name in ("vti_ascii_ok.vti", "nrrd_small_first_axis_ok.nrrd"):
        with pytest.raises(bccio.VTKError, match="memory budget"):
            bccio.read(CORRUPT / name)


# -- special files: refused with what they are, never opened (a FIFO would block) ----------
def _special_files(tmp_path):
    """(path, piece of the reason) for each special-file case, made in ``tmp_path``."""
    sisl = tmp_path / "x.sisl"
    sisl.write_bytes((CORRUPT / "sisl_named_bcc_ok.bcc").read_bytes())
    os.mkfifo(str(sisl) + ".json")
    raw = tmp_path / "y.raw"
    raw.write_bytes(bytes(60))
    os.mkfifo(str(raw) + ".json")
    os.mkfifo(tmp_path / "pipe.vti")
    os.mkfifo(tmp_path / "data.raw")
    head = ("ObjectType = Image\nNDims = 3\nDimSize = 3 4 5\nElementType = MET_UCHAR\n"
            "ElementDataFile = %s\n")
    (tmp_path / "zero.mhd").write_text(head % "/dev/zero")
    (tmp_path / "random.mhd").write_text(head % "/dev/urandom")
    (tmp_path / "pipe.mhd").write_text(head % "data.raw")
    os.symlink("loop_b.vti", tmp_path / "loop_a.vti")
    os.symlink("loop_a.vti", tmp_path / "loop_b.vti")
    return [
        (sisl, "x.sisl.json cannot be read: it is a FIFO"),
        (raw, "y.raw.json cannot be read: it is a FIFO"),
        (tmp_path / "pipe.vti", "it is a FIFO (named pipe), not a regular file"),
        (tmp_path / "zero.mhd", "its data file /dev/zero cannot be read: it is a character device"),
        (tmp_path / "random.mhd", "/dev/urandom cannot be read: it is a character device"),
        (tmp_path / "pipe.mhd", "data.raw cannot be read: it is a FIFO"),
        (tmp_path / "loop_a.vti", "Too many levels of symbolic links"),
    ]


def test_special_files_are_refused_on_every_path(tmp_path, run_module):
    for path, reason in _special_files(tmp_path):
        with pytest.raises((OSError, ValueError)) as raised:
            bccio.read(path)
        assert reason in str(raised.value), (path, raised.value)
        for command in (["info", path], ["convert", path, tmp_path / "out.vti"]):
            result = run_module(*command)
            assert result.returncode == 1, (command, result.stderr)
            assert reason in result.stderr and "Traceback" not in result.stderr, result.stderr
            assert not (tmp_path / "out.vti").exists()


def test_device_as_the_file_is_refused(run_module):
    for device in ("/dev/zero", "/dev/null"):
        with pytest.raises(OSError) as raised:
            bccio.read(device)
        assert "character device, not a regular file" in str(raised.value)


def test_deep_xml_nesting_is_refused_by_convert(tmp_path, run_module):
    """20,000 nested unknown elements crashed vtkXMLImageDataReader (SIGSEGV) in
    info and convert; the checked reader refuses the file before it."""
    for depth in (20000, 200000):
        path = tmp_path / ("deep%d.vti" % depth)
        text = (CORRUPT / "vti_ascii_ok.vti").read_text()
        path.write_text(text.replace("    <Piece", "<a>" * depth + "</a>" * depth + "<Piece", 1))
        result = run_module("convert", path, tmp_path / "out.mha")
        assert result.returncode == 1 and "nested too deeply" in result.stderr, result.stderr
        assert not (tmp_path / "out.mha").exists()


def test_corrupt_compressed_vti_blocks_are_refused(tmp_path):
    """The pre-check checks compressed VTI blocks by their sizes; vtkXMLDataParser
    inflates each and refuses a block that is corrupt or decompresses short."""
    import struct
    import zlib

    image = vtk.vtkImageData()
    image.SetDimensions(20, 20, 20)
    array = numpy_to_vtk(np.arange(8000, dtype=np.float32), deep=1)
    array.SetName("Scalars")
    image.GetPointData().SetScalars(array)
    good = tmp_path / "good.vti"
    writer = vtk.vtkXMLImageDataWriter()
    writer.SetInputData(image)
    writer.SetFileName(str(good))
    writer.SetEncodeAppendedData(0)
    writer.SetBlockSize(4096)
    writer.Write()
    blob = good.read_bytes()
    start = blob.index(b"_", blob.index(b"<AppendedData")) + 1
    blocks = struct.unpack("<I", blob[start:start + 4])[0]
    sizes = list(struct.unpack("<%dI" % blocks, blob[start + 12:start + 12 + 4 * blocks]))
    data = start + 12 + 4 * blocks
    flipped = bytearray(blob)
    flipped[data + sizes[0] // 2] ^= 0xFF
    short = zlib.compress(zlib.decompress(blob[data:data + sizes[0]])[:-16])
    shortened = (blob[:start + 12] + struct.pack("<%dI" % blocks, len(short), *sizes[1:]) + short
                 + blob[data + sizes[0]:])
    np.testing.assert_array_equal(
        vtk_to_numpy(bccio.read(good).GetPointData().GetScalars()), np.arange(8000))
    for name, content in (("flipped.vti", bytes(flipped)), ("short.vti", shortened)):
        path = tmp_path / name
        path.write_bytes(content)
        with pytest.raises(bccio.VTKError, match="cannot read"):
            bccio.read(path)


def test_exact_appended_payload_reads(tmp_path):
    """The one-byte-short reproducer with its last byte back reads the 60 samples."""
    short = (CORRUPT / "vti_appended_one_byte_short.vti").read_bytes()
    cut = short.index(b"\n  </AppendedData>")
    whole = tmp_path / "whole.vti"
    whole.write_bytes(short[:cut] + bytes([60]) + short[cut:])
    np.testing.assert_array_equal(vtk_to_numpy(bccio.read(whole).GetPointData().GetScalars()),
                                  np.arange(1, 61, dtype=np.uint8))
    longer = tmp_path / "longer.vti"
    longer.write_bytes(short[:cut] + bytes([60, 61]) + short[cut:])
    with pytest.raises(bccio.VTKError, match="bytes after its last array"):
        bccio.read(longer)
