"""The memory budget (issue 18, "Scale"): algorithms refuse up front, naming the bytes.

Every algorithm a user can select on a big volume estimates the peak bytes of what it
would allocate before it allocates anything (DataModel/vtkBCCAllocation.h,
bcc::CheckMemoryBudget): over the budget (here VTKBCC_MEMORY_BUDGET, set very low) it
refuses with an error that names those bytes, the bytes per sample, the bytes available
and what to do instead, and its output is empty; with the normal budget (MemAvailable)
the same calls work. The bytes named are checked against each estimate's formula. The
volumes are small: nothing here allocates more than a few MiB.
"""
import math
import re

import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk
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


@pytest.mark.parametrize("method", [0, 1])
def test_resample_from_cartesian(monkeypatch, cc, bcc, method):
    """Output in uint8 (1 B/sample) and, for the cubic B-spline, the input as doubles."""
    def make():
        r = vtkbcc.vtkBCCResampleFromCartesian()
        r.SetMethod(method)
        return r
    expected = bcc.GetNumberOfPoints() * 1 + method * cc.GetNumberOfPoints() * 8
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
