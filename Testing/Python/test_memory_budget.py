"""The memory budget (issue 18, "Scale"): algorithms refuse up front, naming the bytes.

Every algorithm a user can select on a big volume estimates the peak bytes of what it
would allocate before it allocates anything (DataModel/vtkBCCAllocation.h,
bcc::CheckMemoryBudget): over the budget (here VTKBCC_MEMORY_BUDGET, set very low) it
refuses with an error that names those bytes, the bytes per sample, the bytes available
and what to do instead, and its output is empty; with the normal budget (MemAvailable)
the same calls work. The bytes named are checked against each estimate's formula. The
volumes are small: nothing here allocates more than a few MiB.
"""
import hashlib
import math
import os
import re
import sys

import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkbcc
from vtkbcc import io as bccio
from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401
                           transfer_function)

TINY = "1000"  # bytes: below every guarded estimate of the volumes here


def cartesian(dims=(24, 22, 20)):
    """A smooth uint8 field on a Cartesian grid."""
    z, y, x = np.meshgrid(*[np.arange(n, dtype=float) for n in dims[::-1]], indexing="ij")
    f = np.rint(120.0 + 100.0 * np.sin(0.4 * x) * np.cos(0.3 * y) * np.cos(0.2 * z))
    image = vtkImageData()
    image.SetDimensions(dims)
    array = numpy_to_vtk(f.ravel().astype(np.uint8), deep=True)
    array.SetName("f")
    image.GetPointData().SetScalars(array)
    return image


@pytest.fixture(scope="module")
def cc():
    return cartesian()


@pytest.fixture(scope="module")
def bcc(cc):
    resampler = vtkbcc.vtkBCCResampleFromCartesian()
    resampler.SetInputData(cc)
    resampler.Update()
    return resampler.GetOutput()


def named_bytes(errors):
    """The bytes a budget refusal names (its "(N bytes" figure), from the first one."""
    refusals = [e for e in errors if "Memory budget:" in e]
    assert refusals, errors
    found = re.search(r"\((\d+) bytes", refusals[0])
    assert found, refusals[0]
    # what needs it, per sample, the budget and its source, then what to do instead
    assert re.search(r"B/sample x [0-9.e+]+ samples\), more than the .* available "
                     r"\(VTKBCC_MEMORY_BUDGET\); \w+", refusals[0]), refusals[0]
    return int(found.group(1))


def run(algorithm, input_data):
    """Update algorithm on input_data: (success, errors, output)."""
    algorithm.SetInputData(input_data)
    with bccio.capture_vtk_errors(algorithm) as errors:
        ok = algorithm.GetExecutive().Update()
    return ok, errors, algorithm.GetOutputDataObject(0)


def refuses(monkeypatch, make, input_data, expected):
    """`make()`'s algorithm refuses under the tiny budget naming `expected` bytes (rounded
    up) with an empty output, and works under the normal budget."""
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", TINY)
    ok, errors, output = run(make(), input_data)
    assert not ok
    assert named_bytes(errors) == math.ceil(expected)
    assert output.GetNumberOfPoints() == 0
    monkeypatch.delenv("VTKBCC_MEMORY_BUDGET")
    ok, errors, output = run(make(), input_data)
    assert ok and not errors, errors
    assert output.GetNumberOfPoints() > 0
    return output


@pytest.mark.parametrize("method,double", [(0, False), (1, False), (1, True)])
def test_resample_from_cartesian(monkeypatch, cc, bcc, method, double):
    """Output in uint8 (1 B/sample; 8 for a double output) and, for the cubic B-spline, the
    coefficients: float for the uint8 input (4 B per input sample), double for a double
    output."""
    def make():
        r = vtkbcc.vtkBCCResampleFromCartesian()
        r.SetMethod(method)
        if double:
            r.SetOutputScalarTypeToDouble()
        return r
    size = 8 if double else 1
    expected = bcc.GetNumberOfPoints() * size + method * cc.GetNumberOfPoints() * (
        8 if double else 4)
    refuses(monkeypatch, make, cc, expected)


def test_resample_to_cartesian_with_a_scheme(monkeypatch, bcc):
    """Output (uint8), its double results, the blocks of positions and values, and the
    quintic box spline's set-up (6 B/sample)."""
    def make():
        r = vtkbcc.vtkBCCResampleToCartesian()
        r.SetScheme(vtkbcc.vtkBCCInterpolatorFactory.GetSchemeFromName("quintic-box-spline"))
        return r
    full = make()
    full.SetInputData(bcc)
    full.Update()
    out = full.GetOutput().GetNumberOfPoints()
    block = max(1024, (out + 9) // 10)  # the positions and values evaluated at once
    refuses(monkeypatch, make, bcc, out * (1 + 8) + 32 * block + 6 * bcc.GetNumberOfPoints())


def test_tetrahedra(monkeypatch, bcc):
    """3 doubles per point, per tetrahedron 4 ids, an offset and a type byte."""
    normal = vtkbcc.vtkBCCImageDataToUnstructuredGrid()
    normal.SetInputData(bcc)
    normal.Update()
    cells = normal.GetOutput().GetNumberOfCells()
    assert cells > 4 * bcc.GetNumberOfPoints()  # about 6 per sample, fewer at the faces
    refuses(monkeypatch, vtkbcc.vtkBCCImageDataToUnstructuredGrid, bcc,
            24 * bcc.GetNumberOfPoints() + 41 * cells)


@pytest.mark.parametrize("inside_out", [False, True])
def test_clip_by_scalars(monkeypatch, bcc, inside_out):
    """Refused before its passes over the tetrahedra: per sample inside the clip a point
    (3 doubles, a source id, the uint8 scalars) and 6 tetrahedra (4 ids, an offset, 32-bit
    here, and a type byte), and the work space (a double clip value and 2 bits of flags
    per sample, 7 bits per sample for the cut edges)."""
    value = 120.0
    f = np.asarray([bcc.GetPointData().GetScalars().GetValue(i)
                    for i in range(bcc.GetNumberOfPoints())], dtype=float)
    kept = int(np.count_nonzero(f < value if inside_out else f >= value))
    assert 0 < kept < f.size

    def make():
        clip = vtkbcc.vtkBCCClipFilter()
        clip.SetValue(value)
        clip.SetInsideOut(inside_out)
        return clip
    refuses(monkeypatch, make, bcc, (8.25 + 1.75) * f.size + kept * (24 + 8 + 1 + 6 * 21))


def test_clip_by_a_plane(monkeypatch, bcc):
    """A plane: the estimate counts the samples on its kept side (and a tetrahedron's reach
    beyond it), so it names fewer bytes than a clip keeping everything."""
    from vtkmodules.vtkCommonDataModel import vtkPlane

    def make(normal):
        plane = vtkPlane()
        plane.SetOrigin(bcc.GetCenter())
        plane.SetNormal(*normal)
        clip = vtkbcc.vtkBCCClipFilter()
        clip.SetClipFunction(plane)
        return clip
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", TINY)
    named = {}
    for normal in ((0.3, 0.5, 0.81), (-0.3, -0.5, -0.81)):
        ok, errors, output = run(make(normal), bcc)
        assert not ok and output.GetNumberOfPoints() == 0
        assert any("BCC Clip's output" in e for e in errors), errors
        named[normal] = named_bytes(errors)
    everything = vtkbcc.vtkBCCClipFilter()
    everything.SetValue(-1.0)  # by scalars: every sample inside
    every_bytes = named_bytes(run(everything, bcc)[1])
    assert all(b < every_bytes for b in named.values()), (named, every_bytes)
    monkeypatch.delenv("VTKBCC_MEMORY_BUDGET")
    ok, errors, output = run(make((0.3, 0.5, 0.81)), bcc)
    assert ok and not errors and output.GetNumberOfCells() > 0


@pytest.mark.parametrize("reconstruction", [False, True])
def test_gradient(monkeypatch, bcc, reconstruction):
    """Gradient and magnitude as doubles (32 B/sample), and the samples as doubles (finite
    differences) or the scheme's set-up (reconstruction: barycentric copies nothing) and its
    blocks of positions and values."""
    def make():
        g = vtkbcc.vtkBCCGradientFilter()
        if reconstruction:
            g.SetMethod(vtkbcc.vtkBCCGradientFilter.RECONSTRUCTION)
        return g
    n = bcc.GetNumberOfPoints()
    work = 32 * max(1024, (n + 9) // 10) if reconstruction else 8 * n
    refuses(monkeypatch, make, bcc, 32 * n + work)


QUASI = vtkbcc.vtkBCCQuinticBoxSplineInterpolator.QUASI_INTERPOLATION


@pytest.mark.parametrize("scheme, prefilter, per_sample", [
    ("quintic-box-spline", None, 6.0),  # float coefficients, padding, scratch
    ("quintic-box-spline-projection", None, 156.0),
    ("quintic-box-spline-projection-fir", None, 11.0),
    ("two-lattice-cubic-bspline", None, 6.0),
    ("quintic-box-spline", QUASI, 8.0),  # a local variant: the samples as doubles
])
def test_interpolator_set_up(monkeypatch, bcc, scheme, prefilter, per_sample):
    interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName(scheme)
    if prefilter is not None:
        interpolator.SetPrefilter(prefilter)
    expected = per_sample * bcc.GetNumberOfPoints()
    assert interpolator.EstimateInitializeBytes(bcc) == pytest.approx(expected)
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", TINY)
    with bccio.capture_vtk_errors(interpolator) as errors:
        assert not interpolator.Initialize(bcc)
    assert named_bytes(errors) == math.ceil(expected)
    assert not interpolator.IsInitialized()
    assert math.isnan(interpolator.Evaluate(bcc.GetCenter()))
    monkeypatch.delenv("VTKBCC_MEMORY_BUDGET")
    assert interpolator.Initialize(bcc)


@pytest.mark.parametrize("scheme", ["barycentric", "sheared-trilinear", "cosine-bspline"])
def test_cheap_schemes_need_no_budget(monkeypatch, bcc, scheme):
    """Schemes that read the uint8 samples in place allocate nothing per sample: they work
    under any budget."""
    interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName(scheme)
    assert interpolator.EstimateInitializeBytes(bcc) == 0
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", "1")
    assert interpolator.Initialize(bcc)


def test_cartesian_cubic_bspline_set_up(monkeypatch, cc):
    """The Cartesian cubic B-spline: the samples as doubles and double coefficients (10 B
    with a margin)."""
    interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName("cc-cubic-bspline")
    assert interpolator.EstimateInitializeBytes(cc) == pytest.approx(18.0 * cc.GetNumberOfPoints())


def test_reader(monkeypatch, tmp_path, cc):
    """A .vti: the decoded samples and the encoded file beside them (2.2 x the payload);
    a budget between the payload and that refuses in the reader's up-front check (the
    file rules' pre-check, which compares the payload alone, lets it through)."""
    path = tmp_path / "cc.vti"
    bccio.write(cc, path)
    payload = cc.GetNumberOfPoints()  # uint8
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", str(int(1.5 * payload)))
    reader = vtkbcc.vtkBCCImageFileReader()
    reader.SetFileName(str(path))
    with bccio.capture_vtk_errors(reader) as errors:
        assert not reader.GetExecutive().Update()
    assert named_bytes(errors) == math.ceil(2.2 * payload)
    assert reader.GetOutputDataObject(0).GetNumberOfPoints() == 0
    monkeypatch.delenv("VTKBCC_MEMORY_BUDGET")
    assert bccio.read(path).GetNumberOfPoints() == payload


# -- writers: a refusal names the bytes and creates no file ------------------------------
SMALL = "16"  # bytes: below the writers' buffers (the raw writer's plane table is 8 B/plane)


def files_in(folder):
    """Every name in folder (staging folders and .partial files included)."""
    return sorted(os.listdir(folder))


def digests(folder):
    return {name: hashlib.sha256((folder / name).read_bytes()).hexdigest()
            for name in files_in(folder)}


def soa_copy(data):
    """data with its scalars in a structure-of-arrays (non-standard) layout."""
    from vtkmodules.vtkCommonCore import vtkSOADataArrayTemplate

    scalars = data.GetPointData().GetScalars()
    values = vtk_to_numpy(scalars)
    array = vtkSOADataArrayTemplate[values.dtype.name]()
    array.SetName(scalars.GetName())
    array.SetNumberOfComponents(1)
    array.SetNumberOfTuples(values.size)
    for t, v in enumerate(values.tolist()):
        array.SetValue(t, v)
    assert not array.HasStandardMemoryLayout()
    copy = data.NewInstance()
    copy.ShallowCopy(data)
    copy.GetPointData().SetScalars(array)
    return copy


def bcc_writers(bcc):
    """(name, make(), its buffers' bytes, file name) of the BCC volume writers."""
    nx, ny, nz = bcc.GetDimensions()

    def raw(big=False):
        w = vtkbcc.vtkBCCRawWriter()
        if big:
            w.SetDataByteOrderToBigEndian()
        return w
    return [("raw", raw, 8 * nz, "v.raw"),  # the file-plane table
            ("raw big-endian", lambda: raw(True), 8 * nz + nx * ny, "v.raw"),  # and a plane
            ("sisl", vtkbcc.vtkBCCSislWriter, ny * nz, "v.sisl")]  # one slab of constant x


@pytest.mark.parametrize("index", range(3))
@pytest.mark.parametrize("soa", [False, True])
def test_bcc_writers(monkeypatch, tmp_path, bcc, index, soa):
    """vtkBCCRawWriter and vtkBCCSislWriter check their buffers (and, for scalars in a
    non-standard layout, the standard copy they write from: the payload) before they create
    anything: refused, Write() returns 0 with the bytes named, and the folder holds exactly
    what it held (the old file and its sidecar unchanged, no .partial file); with the normal
    budget they write the file, the same bytes from either layout."""
    name, make, buffers, file_name = bcc_writers(bcc)[index]
    data = soa_copy(bcc) if soa else bcc
    expected = buffers + (bcc.GetNumberOfPoints() if soa else 0)  # uint8 payload
    target = tmp_path / file_name
    target.write_bytes(b"old file")
    (tmp_path / (file_name + ".json")).write_text("{}")
    before = digests(tmp_path)
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", SMALL)
    writer = make()
    writer.SetInputData(data)
    writer.SetFileName(str(target))
    with bccio.capture_vtk_errors(writer) as errors:
        assert writer.Write() == 0
    assert named_bytes(errors) == math.ceil(expected)
    assert "Writing '%s'" % target in errors[0]
    assert digests(tmp_path) == before
    monkeypatch.delenv("VTKBCC_MEMORY_BUDGET")
    writer = make()
    writer.SetInputData(data)
    writer.SetFileName(str(target))
    with bccio.capture_vtk_errors(writer) as errors:
        assert writer.Write() == 1
    assert not errors, errors
    assert files_in(tmp_path) == sorted([file_name, file_name + ".json"])
    if soa:
        standard = tmp_path / "standard"
        standard.mkdir()
        writer = make()
        writer.SetInputData(bcc)
        writer.SetFileName(str(standard / file_name))
        assert writer.Write() == 1
        assert target.read_bytes() == (standard / file_name).read_bytes()


FAILED_WRITE = """
import resource, signal, sys
import vtkbcc
from vtkbcc import io as bccio
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # past the limit write() fails with EFBIG
data = bccio.read(sys.argv[1])
resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))
writer = {"raw": vtkbcc.vtkBCCRawWriter, "sisl": vtkbcc.vtkBCCSislWriter}[sys.argv[3]]()
writer.SetInputData(data)
writer.SetFileName(sys.argv[2])
with bccio.capture_vtk_errors(writer) as errors:
    status = writer.Write()
print(status, errors)
"""


@pytest.mark.parametrize("kind", ["raw", "sisl"])
def test_bcc_writer_failed_write_leaves_the_old_file(tmp_path, module_env, bcc, kind):
    """A write that fails half-way (a 4 KiB file size limit, so the disk refuses the rest)
    returns 0 with the reason and leaves the folder as it was: no .partial file, the old file
    and its sidecar unchanged."""
    import subprocess
    import sys

    source = tmp_path / "source.vti"
    bccio.write(bcc, source)
    assert bcc.GetNumberOfPoints() > 4096  # the limit stops it inside the samples
    folder = tmp_path / "out"
    folder.mkdir()
    target = folder / ("v." + kind)
    target.write_bytes(b"old file")
    (folder / ("v.%s.json" % kind)).write_text("{}")
    before = digests(folder)
    result = subprocess.run([sys.executable, "-c", FAILED_WRITE, str(source), str(target), kind],
                            env=module_env, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("0 "), result.stdout
    assert "disk full" in result.stdout or "failed" in result.stdout, result.stdout
    assert digests(folder) == before


def write_cases(cc, bcc):
    """(data, file name, options, lattice, work bytes write() counts) per budgeted case."""
    payload = cc.GetNumberOfPoints()  # uint8
    return [
        (cc, "v.vti", {"compression": "zlib"}, 2 * 32768),  # vtkXMLWriter's blocks
        (cc, "v.vti", {"compression": "lz4"}, 2 * 32768),
        (bcc, "v.vti", {"compression": "none"}, 2 * 32768),
        (cc, "v.mha", {"compression": "zlib"}, 3 * payload),  # MetaIO's zlib buffer
        (cc, "v.mhd", {"compression": "zlib"}, 3 * payload),
    ]


@pytest.mark.parametrize("index", range(5))
def test_io_write(monkeypatch, tmp_path, cc, bcc, index):
    """vtkbcc.io.write checks the stock writers' work space before it creates its staging
    folder: refused, VTKError names the bytes and the folder is unchanged; it works under
    the normal budget."""
    data, file_name, options, expected = write_cases(cc, bcc)[index]
    target = tmp_path / file_name
    target.write_bytes(b"old file")
    before = digests(tmp_path)
    lattice = bccio.lattice_of(data)
    assert bccio.write_work_bytes(target.suffix, options["compression"], data,
                                  lattice)[0] == expected
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", SMALL)
    with pytest.raises(bccio.VTKError) as refused:
        bccio.write(data, target, **options)
    assert named_bytes([str(refused.value)]) == math.ceil(expected)
    assert "unchanged" in str(refused.value)
    assert digests(tmp_path) == before
    monkeypatch.delenv("VTKBCC_MEMORY_BUDGET")
    bccio.write(data, target, **options)
    assert bccio.read(target).GetNumberOfPoints() == data.GetNumberOfPoints()


def test_io_write_byte_swapped_raw(monkeypatch, tmp_path):
    """A Cartesian int16 .raw in the other byte order: numpy's swapped copy (the payload)."""
    image = cartesian()
    values = vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.int16)
    array = numpy_to_vtk(values, deep=True)
    array.SetName("f")
    image.GetPointData().SetScalars(array)
    other = "big" if sys.byteorder == "little" else "little"
    assert bccio.write_work_bytes(".raw", "none", image, "cc", {"byte_order": other})[0] == \
        2 * image.GetNumberOfPoints()
    assert bccio.write_work_bytes(".raw", "none", image, "cc", {})[0] == \
        (0 if sys.byteorder == "little" else 2 * image.GetNumberOfPoints())
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", SMALL)
    with pytest.raises(bccio.VTKError) as refused:
        bccio.write(image, tmp_path / "v.raw", byte_order=other)
    assert named_bytes([str(refused.value)]) == 2 * image.GetNumberOfPoints()
    assert files_in(tmp_path) == []


@pytest.mark.parametrize("name,options", [("v.mha", {"compression": "none"}),
                                          ("v.raw", {})])
def test_io_write_without_work_space(monkeypatch, tmp_path, cc, name, options):
    """Writes that allocate nothing of the volume's size work under any budget."""
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", SMALL)
    bccio.write(cc, tmp_path / name, **options)
    monkeypatch.delenv("VTKBCC_MEMORY_BUDGET")
    assert bccio.read(tmp_path / name).GetNumberOfPoints() == cc.GetNumberOfPoints()


def test_convert_refuses_the_write(tmp_path, cli, cc, monkeypatch):
    """`convert` to a zlib .mha under a budget the read fits but the write does not: exit
    1 with the refusal, and no output."""
    source = tmp_path / "cc.vti"
    bccio.write(cc, source)
    payload = cc.GetNumberOfPoints()
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", str(int(2.5 * payload)))  # read: 2.2 x
    status, _, err = cli("convert", source, tmp_path / "out.mha", "--to", "cc",
                         "--compression", "zlib")
    assert status == 1, err
    assert "Memory budget:" in err and "(%d bytes" % (3 * payload) in err, err
    assert files_in(tmp_path) == ["cc.vti"]


def test_array_allocation_is_budgeted(monkeypatch, bcc):
    """bcc::AllocateTuples checks the budget too (here the contour's output arrays, sized
    once the contour is planned)."""
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", "2000")
    contour = vtkbcc.vtkBCCContourFilter()
    contour.SetValue(0, 120.0)
    ok, errors, output = run(contour, bcc)
    assert not ok
    assert any("Memory budget:" in e and "bytes" in e for e in errors), errors
    assert output.GetNumberOfPoints() == 0


@pytest.mark.skipif(not os.path.isfile("/proc/meminfo"), reason="reads /proc/meminfo")
def test_default_budget_is_mem_available(monkeypatch, cc):
    """With no budget set, the budget is /proc/meminfo's MemAvailable: an output far above
    it is refused naming that source and about that many bytes."""
    monkeypatch.delenv("VTKBCC_MEMORY_BUDGET", raising=False)
    r = vtkbcc.vtkBCCResampleFromCartesian()
    r.SetSizeModeToDimensions()
    r.SetOutputDimensions(8000, 8000, 8000)  # 5e11 samples: refused by the budget
    ok, errors, output = run(r, cc)
    with open("/proc/meminfo") as meminfo:
        available = next(int(line.split()[1]) * 1024.0 for line in meminfo
                         if line.startswith("MemAvailable:"))
    assert not ok and output.GetNumberOfPoints() == 0
    refusal = next(e for e in errors if "Memory budget:" in e)
    found = re.search(r"more than the ([0-9.]+) (KiB|MiB|GiB|TiB) available "
                      r"\(MemAvailable in /proc/meminfo\)", refusal)
    assert found, refusal
    named = float(found.group(1)) * 1024.0 ** ("KiB MiB GiB TiB".split().index(found.group(2)) + 1)
    assert abs(named - available) < 0.1 * available  # the figure is rounded to 3 digits


def test_bad_budget_is_ignored(monkeypatch, bcc):
    """A budget that is not a positive number of bytes is ignored (MemAvailable applies)."""
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", "12G")
    interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName("quintic-box-spline")
    assert interpolator.Initialize(bcc)


# -- mappers: a refusal is an error and an empty frame -----------------------------------
MAPPERS = {
    "gpu": (lambda: vtkbcc.vtkBCCGPURayCastMapper(), 2.0),
    "gpu-quintic": (lambda: _gpu("quintic-box-spline"), 6.0 + 12.0),
    "slicing": (lambda: vtkbcc.vtkBCCTextureSlicingMapper(), 1.5 * (4 + 2)),
    "projected-tetrahedra": (lambda: vtkbcc.vtkBCCProjectedTetrahedraMapper(), 160.0),
    "cpu-quintic": (lambda: _cpu("quintic-box-spline"), 6.0),
}


def _gpu(scheme):
    mapper = vtkbcc.vtkBCCGPURayCastMapper()
    assert mapper.SetSchemeByName(scheme)
    return mapper


def _cpu(scheme):
    mapper = vtkbcc.vtkBCCRayCastMapper()
    mapper.SetInterpolator(vtkbcc.vtkBCCInterpolatorFactory.NewByName(scheme))
    return mapper


@pytest.mark.parametrize("name", sorted(MAPPERS))
def test_mapper_first_frame(monkeypatch, bcc, name, display_keeper):  # noqa: F811
    make, per_sample = MAPPERS[name]
    monkeypatch.setenv("VTKBCC_MEMORY_BUDGET", TINY)
    scene = VolumeScene(bcc, make(), transfer_function(), 64)
    with bccio.capture_vtk_errors(scene.mapper) as errors:
        rgb = scene.rgb()
    assert named_bytes(errors) == math.ceil(per_sample * bcc.GetNumberOfPoints())
    assert np.asarray(rgb).max() == 0  # an empty (black) frame
    monkeypatch.delenv("VTKBCC_MEMORY_BUDGET")
    scene.mapper.Modified()
    with bccio.capture_vtk_errors(scene.mapper) as errors:
        rgb = scene.rgb()
    assert not errors, errors
    assert np.asarray(rgb).max() > 0
