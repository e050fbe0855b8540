"""CC -> BCC -> CC restores the Cartesian grid (issue 17, "Round trip").

vtkBCCResampleFromCartesian records the input grid in field data
(BCCCartesianGrid); vtkBCCResampleToCartesian's default SizeMode SOURCE_GRID,
the command line's ``convert`` and (Testing/Plugin/TestBCCVTIRoundTrip.py)
ParaView's "Resample BCC To Cartesian" resample back onto exactly that grid.
The outermost planes of the restored grid can lie beyond the BCC samples'
hull; the round trip there must be finite and, over the whole grid, at least
as accurate as today's grid (which drops those planes) is on the planes it
keeps.
"""
import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLImageDataWriter

import vtkbcc
from vtkbcc import io as bccio
from vtkbcc.benchmarks.harness import psnr

GRID = "BCCCartesianGrid"


def analytic_image(dims=(31, 27, 22), spacing=(0.5, 0.7, 0.9), origin=(1.0, -2.0, 3.0),
                   extent_start=(0, 0, 0)):
    """A smooth analytic field on a Cartesian grid (odd sizes, anisotropic spacing)."""
    image = vtkImageData()
    image.SetExtent(*[v for a in range(3)
                      for v in (extent_start[a], extent_start[a] + dims[a] - 1)])
    image.SetSpacing(spacing)
    image.SetOrigin(origin)
    axes = [origin[a] + spacing[a] * (extent_start[a] + np.arange(dims[a])) for a in range(3)]
    z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
    f = np.sin(0.3 * x) * np.cos(0.25 * y) + 0.04 * (z - 10.0) ** 2
    array = numpy_to_vtk(f.ravel().astype(np.float64), deep=True)
    array.SetName("f")
    image.GetPointData().SetScalars(array)
    return image


def values(image):
    dims = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).astype(float).reshape(dims[::-1])


def to_bcc(image):
    resampler = vtkbcc.vtkBCCResampleFromCartesian()
    resampler.SetInputData(image)
    resampler.Update()
    return resampler.GetOutput()


def to_cc(bcc, configure=None):
    resampler = vtkbcc.vtkBCCResampleToCartesian()
    resampler.SetOutputScalarTypeToDouble()
    if configure:
        configure(resampler)
    resampler.SetInputData(bcc)
    resampler.Update()
    return resampler, resampler.GetOutput()


def first_sample(image):
    return [image.GetOrigin()[a] + image.GetExtent()[2 * a] * image.GetSpacing()[a]
            for a in range(3)]


def assert_same_grid(result, original):
    assert result.GetDimensions() == original.GetDimensions()
    assert result.GetSpacing() == original.GetSpacing()
    assert first_sample(result) == first_sample(original)


@pytest.mark.parametrize("extent_start", [(0, 0, 0), (3, -2, 5)])
def test_filter_restores_the_grid_exactly(extent_start):
    original = analytic_image(extent_start=extent_start)
    bcc = to_bcc(original)
    record = bcc.GetFieldData().GetArray(GRID)
    assert record is not None and record.GetNumberOfValues() == 22
    assert vtkbcc.vtkBCCResampleFromCartesian.GetCartesianGridArrayName() == GRID
    dims, origin, spacing = [0, 0, 0], [0.0] * 3, [0.0] * 3
    assert vtkbcc.vtkBCCResampleFromCartesian.GetCartesianGrid(bcc, dims, origin, spacing)
    assert tuple(dims) == original.GetDimensions() and tuple(spacing) == original.GetSpacing()
    resampler, result = to_cc(bcc)
    assert resampler.GetSizeMode() == vtkbcc.vtkBCCResampleToCartesian.SOURCE_GRID
    assert resampler.GetUsedSourceGrid()
    assert_same_grid(result, original)
    assert result.GetExtent()[::2] == (0, 0, 0)
    # The Cartesian result carries neither the lattice nor the grid description.
    assert result.GetFieldData().GetArray(GRID) is None
    assert not vtkbcc.vtkBCCImageData.HasLatticeDescription(result)


def round_trip_figures(original):
    """PSNR of the restored grid (whole, and on today's grid's points) and of
    today's default grid, which drops the planes beyond the BCC samples."""
    bcc = to_bcc(original)
    _, restored = to_cc(bcc)
    _, today = to_cc(bcc, lambda r: r.SetSizeModeToSpacingFactor())
    assert_same_grid(restored, original)
    a, r, t = values(original), values(restored), values(today)
    assert np.all(np.isfinite(r))
    nz, ny, nx = t.shape
    # Today's grid starts at the same first sample with the same spacing here.
    assert today.GetOrigin() == tuple(first_sample(original))
    assert np.allclose(today.GetSpacing(), original.GetSpacing(), rtol=1e-12)
    shell = np.ones(a.shape, bool)
    shell[1:-1, 1:-1, 1:-1] = False
    pairs = {"whole": (a, r), "common": (a[:nz, :ny, :nx], r[:nz, :ny, :nx]),
             "today": (a[:nz, :ny, :nx], t), "shell": (a[shell], r[shell]),
             "inside": (a[~shell], r[~shell])}
    # peak: the value range of the original's samples compared
    figures = {key: psnr(result, reference, peak=np.ptp(reference))
               for key, (reference, result) in pairs.items()}
    return dict(figures, today_shape=t.shape[::-1])


def test_engine_block_dimensions():
    """The issue's case: 256x256x128 came back as 254x254x127."""
    image = vtkImageData()
    image.SetDimensions(256, 256, 128)
    array = numpy_to_vtk(np.zeros(256 * 256 * 128, np.uint8), deep=True)
    array.SetName("s")
    image.GetPointData().SetScalars(array)
    bcc = to_bcc(image)
    assert bcc.GetDimensions() == (180, 180, 180)
    _, restored = to_cc(bcc)
    assert_same_grid(restored, image)
    _, today = to_cc(bcc, lambda r: r.SetSizeModeToSpacingFactor())
    assert today.GetDimensions() == (254, 254, 127)


def test_round_trip_accuracy_smooth_field():
    figures = round_trip_figures(analytic_image())
    print("smooth field: PSNR whole grid %(whole).2f dB, outermost planes %(shell).2f dB, "
          "inside %(inside).2f dB; on today's %(today_shape)s points %(common).2f dB, "
          "today %(today).2f dB" % figures)
    # On the points today's grid keeps, the restored grid is the same
    # reconstruction at the same positions.
    assert abs(figures["common"] - figures["today"]) < 0.01
    # The outermost planes are extrapolated over up to a BCC spacing (here
    # 0.9 of one along y): a smooth field loses less than 1 dB over the whole
    # grid against today's interior PSNR, and the planes stay within 10 dB of
    # the inside.
    assert figures["whole"] > figures["today"] - 1.0
    assert figures["shell"] > figures["inside"] - 10.0


def test_extrapolation_exact_on_linear_fields():
    image = analytic_image()
    x = np.array([image.GetPoint(n) for n in range(image.GetNumberOfPoints())])
    f = 1.5 * x[:, 0] - 2.0 * x[:, 1] + 0.75 * x[:, 2] + 0.25
    array = numpy_to_vtk(f, deep=True)
    array.SetName("f")
    image.GetPointData().SetScalars(array)
    resampler = vtkbcc.vtkBCCResampleFromCartesian()
    resampler.SetOutputScalarTypeToDouble()
    resampler.SetInputData(image)
    resampler.Update()
    _, restored = to_cc(resampler.GetOutput())
    # Also the outermost planes, beyond the BCC samples' hull.
    assert np.abs(values(restored).ravel() - f).max() < 1e-10


def test_round_trip_accuracy_fuel(data_dir):
    original = bccio.read(data_dir / "fuel_64x64x64_uint8.nhdr")
    figures = round_trip_figures(original)
    print("fuel: PSNR whole grid %(whole).2f dB, outermost planes %(shell).2f dB, "
          "inside %(inside).2f dB; on today's %(today_shape)s points %(common).2f dB, "
          "today %(today).2f dB" % figures)
    assert abs(figures["common"] - figures["today"]) < 0.01
    assert figures["whole"] >= figures["today"]
    assert figures["shell"] > 35.0


def test_integer_output_keeps_the_type_range(data_dir):
    original = bccio.read(data_dir / "fuel_64x64x64_uint8.nhdr")
    resampler = vtkbcc.vtkBCCResampleFromCartesian()
    resampler.SetOutputScalarTypeToInputType()
    resampler.SetInputData(original)
    resampler.Update()
    back, restored = to_cc(resampler.GetOutput(), lambda r: r.SetOutputScalarTypeToInputType())
    assert restored.GetPointData().GetScalars().GetDataTypeAsString() == "unsigned char"
    assert_same_grid(restored, original)


def test_record_survives_vti(tmp_path):
    original = analytic_image()
    path = str(tmp_path / "bcc.vti")
    writer = vtkXMLImageDataWriter()
    writer.SetInputData(to_bcc(original))
    writer.SetFileName(path)
    assert writer.Write() == 1
    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    # Connected to the reader (not SetInputData): the record is found although
    # the reader has not executed before the resampler's information pass.
    resampler = vtkbcc.vtkBCCResampleToCartesian()
    resampler.SetInputConnection(reader.GetOutputPort())
    resampler.Update()
    assert resampler.GetUsedSourceGrid()
    assert_same_grid(resampler.GetOutput(), original)


def test_cli_round_trip(tmp_path, cli):
    original = analytic_image()
    cc_path, bcc_path, back_path = (str(tmp_path / n) for n in ("cc.vti", "bcc.vti", "back.vti"))
    bccio.write(original, cc_path)
    assert cli("convert", cc_path, bcc_path)[0] == 0
    assert cli("convert", bcc_path, back_path)[0] == 0
    assert_same_grid(bccio.read(back_path), original)
    status, out, _ = cli("info", bcc_path, "--json")
    assert status == 0 and "resampled from" in out
    # --factor and --dims still size the grid explicitly.
    assert cli("convert", bcc_path, back_path, "--factor", "0.7071067811865476")[0] == 0
    assert bccio.read(back_path).GetDimensions() != original.GetDimensions()
    assert cli("convert", bcc_path, back_path, "--dims", "20", "20", "20")[0] == 0
    assert bccio.read(back_path).GetDimensions() == (20, 20, 20)


def test_record_dropped_where_the_geometry_changed():
    bcc = to_bcc(analytic_image())
    _, today = to_cc(bcc, lambda r: r.SetSizeModeToSpacingFactor())
    # A copy with another spacing, origin or extent keeps the field data (as
    # VTK's pipeline passes it) but the record no longer applies.
    for change in (lambda c: c.SetSpacing([2.0 * s for s in c.GetSpacing()]),
                   lambda c: c.SetOrigin([o + 0.1 for o in c.GetOrigin()]),
                   lambda c: c.SetExtent(0, c.GetDimensions()[0] - 1, 0,
                                         c.GetDimensions()[1] - 1, 0, c.GetDimensions()[2] - 3)):
        changed = vtkImageData()
        changed.DeepCopy(bcc)
        change(changed)
        if changed.GetNumberOfPoints() != bcc.GetNumberOfPoints():
            array = numpy_to_vtk(np.zeros(changed.GetNumberOfPoints()), deep=True)
            array.SetName("f")
            changed.GetPointData().SetScalars(array)
        assert changed.GetFieldData().GetArray(GRID) is not None
        resampler, result = to_cc(changed)
        assert not resampler.GetUsedSourceGrid()
        spacing_mode, expected = to_cc(changed, lambda r: r.SetSizeModeToSpacingFactor())
        assert result.GetDimensions() == expected.GetDimensions()
        assert result.GetSpacing() == expected.GetSpacing()
    # Unchanged, the record applies.
    assert to_cc(bcc)[0].GetUsedSourceGrid()
    assert today.GetDimensions() != bcc.GetFieldData().GetArray(GRID).GetTuple1(1)


def test_without_record_default_is_unchanged():
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetDimensions(20, 18, 36)
    source.Update()
    bcc = source.GetOutput()
    assert bcc.GetFieldData().GetArray(GRID) is None
    resampler, default = to_cc(bcc)
    assert not resampler.GetUsedSourceGrid()
    _, spacing_factor = to_cc(bcc, lambda r: r.SetSizeModeToSpacingFactor())
    assert default.GetDimensions() == spacing_factor.GetDimensions()
    assert default.GetSpacing() == spacing_factor.GetSpacing()
    assert default.GetOrigin() == spacing_factor.GetOrigin()


@pytest.mark.parametrize("corrupt", ["version", "size", "dims", "spacing", "nan"])
def test_malformed_record_is_an_error(corrupt):
    bcc = vtkImageData()
    bcc.DeepCopy(to_bcc(analytic_image()))
    record = bcc.GetFieldData().GetArray(GRID)
    if corrupt == "version":
        record.SetValue(0, 2)
    elif corrupt == "size":
        record.SetNumberOfTuples(21)
    elif corrupt == "dims":
        record.SetValue(1, 2.5)
    elif corrupt == "spacing":
        record.SetValue(7, -1.0)
    else:
        record.SetValue(5, float("nan"))
    errors = []
    resampler = vtkbcc.vtkBCCResampleToCartesian()
    resampler.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
    resampler.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda o, e: None)
    resampler.SetInputData(bcc)
    resampler.Update()
    assert errors
    assert resampler.GetOutput().GetNumberOfPoints() == 0


@pytest.mark.parametrize("ext", [".raw", ".sisl"])
def test_sidecar_formats_keep_the_cartesian_grid(tmp_path, ext, run_module):
    """raw and sisl files keep the record in their sidecar ("cartesian_grid"): read back
    (Python and the C++ reader alike), BCC -> CC restores the original grid exactly."""
    import json

    image = analytic_image()
    bcc = to_bcc(image)
    path = tmp_path / ("v" + ext)
    bccio.write(bcc, path)
    sidecar = json.loads((tmp_path / ("v%s.json" % ext)).read_text())
    recorded = vtk_to_numpy(bcc.GetFieldData().GetArray(GRID))
    assert sidecar["cartesian_grid"] == recorded.tolist()
    back = bccio.read(path)
    np.testing.assert_array_equal(vtk_to_numpy(back.GetFieldData().GetArray(GRID)), recorded)
    reader = vtkbcc.vtkBCCImageFileReader()
    reader.SetFileName(str(path))
    reader.Update()
    np.testing.assert_array_equal(
        vtk_to_numpy(reader.GetOutput().GetFieldData().GetArray(GRID)), recorded)
    cc = to_cc(back)[1]
    assert cc.GetDimensions() == image.GetDimensions()
    np.testing.assert_allclose(cc.GetSpacing(), image.GetSpacing(), rtol=0, atol=1e-12)
    np.testing.assert_allclose(cc.GetOrigin(), image.GetOrigin(), rtol=0, atol=1e-12)
    # the CLI's default BCC -> CC restores it too
    out = tmp_path / "back.vti"
    result = run_module("convert", path, out)
    assert result.returncode == 0, result.stderr
    assert bccio.read(out).GetDimensions() == image.GetDimensions()


@pytest.mark.parametrize("value,reason", [
    ([1.0] * 21, "cartesian_grid must be 22 numbers"),
    ([2.0] + [1.0] * 21, "must start with its version 1"),
    ([1.0] * 21 + ["1"], "cartesian_grid must be finite numbers"),
    ("x", "cartesian_grid must be 22 numbers"),
])
def test_sidecar_cartesian_grid_is_strict(tmp_path, value, reason):
    import json

    path = tmp_path / "v.sisl"
    bccio.write(to_bcc(analytic_image(dims=(9, 8, 7))), path)
    sidecar_path = tmp_path / "v.sisl.json"
    sidecar = json.loads(sidecar_path.read_text())
    sidecar["cartesian_grid"] = value
    sidecar_path.write_text(json.dumps(sidecar))
    with pytest.raises(bccio.VTKError, match=reason):
        bccio.read(path)
