"""The GPU ray-casting benchmark (vtkbcc.benchmarks.gpu_ray_cast, ``python3 -m vtkbcc gpu``)
on tiny volumes.

Checks the structure of its tables (a row per volume and scheme plus the Cartesian reference,
the equal-count rows, the blend modes), that every number is finite and positive and the
reference's ratio is 1, and the files it writes; never speed. Needs a display (xvfb-run).
"""
import json
import math
import os

import pytest

from vtkbcc.benchmarks import gpu_ray_cast as gb
from vtkbcc.benchmarks import harness

pytest.importorskip("matplotlib")
pytestmark = pytest.mark.skipif(not harness.have_display(), reason="needs an X display (xvfb-run)")


def finite_positive(value):
    return value is not None and math.isfinite(value) and value > 0


@pytest.fixture(scope="module")
def tiny(tmp_path_factory, data_dir):
    settings = gb.Settings(size=40, repeats=1, views=2, ml_cc_dims=(12, 12, 12),
                           ml_bcc_dims=(9, 9, 18), ml_equal_dims=(10, 10, 20),
                           truth_step_fraction=0.5, data_dir=str(data_dir),
                           brain=str(tmp_path_factory.getbasetemp() / "absent.nhdr"))
    out = tmp_path_factory.mktemp("gpu")
    results = gb.measure(settings, log=lambda *_: None)
    written = gb.write_report(results, str(out), command="test")
    return results, out, written


def test_a_row_per_volume_and_scheme(tiny):
    results, _, _ = tiny
    for volume in gb.VOLUME_KEYS:
        rows = [r for r in results.rows if r["volume"] == volume]
        assert [r["scheme"] for r in rows] == [gb.CC] + list(gb.SCHEME_KEYS)
        for r in rows:
            assert finite_positive(r["frame_ms"]) and finite_positive(r["time_ratio"])
            assert finite_positive(r["psnr"])
            assert r["samples"] > 0
        assert rows[0]["time_ratio"] == 1.0
        assert rows[0]["samples"] > rows[1]["samples"]  # BCC 0.707x the samples
    assert [r["scheme"] for r in results.equal_rows] == [gb.CC] + list(gb.SCHEME_KEYS)
    equal = {r["scheme"]: r["samples"] for r in results.equal_rows}
    assert abs(equal["sheared"] / equal[gb.CC] - 1.0) < 0.25  # equal sample count


def test_cpu_schemes_at_the_gpu_step(tiny):
    """Beside each volume's GPU PSNRs, the CPU ray caster's with the barycentric, quintic and
    two-lattice schemes at the same step (and only those; none at equal count), in the report."""
    results, out, _ = tiny
    for volume in gb.VOLUME_KEYS:
        checked = {r["scheme"] for r in results.rows if r["volume"] == volume and "cpu_psnr" in r}
        assert checked == set(gb.CPU_CHECK_SCHEMES)
        assert all(finite_positive(r["cpu_psnr"]) for r in results.rows if "cpu_psnr" in r)
    assert not any("cpu_psnr" in r for r in results.equal_rows)
    text = open(os.path.join(out, "gpu_ray_cast.md"), encoding="utf-8").read()
    assert "the CPU schemes at the GPU step" in text


def test_blend_modes_and_summary(tiny):
    results, _, _ = tiny
    assert {(r["mode"], r["scheme"]) for r in results.mode_rows} == {
        (m, s) for m in ("mip", "isosurface") for s in ("sheared", "barycentric")}
    assert all(finite_positive(r["time_ratio"]) for r in results.mode_rows)
    summary = gb.summary_rows(results)
    assert len(summary) == len(gb.VOLUME_KEYS) + 1 + 2 + 2 * len(gb.VOLUME_KEYS)
    assert len(gb.prefiltered_summary_rows(results)) == 2 * len(gb.VOLUME_KEYS)
    assert all(row[2] in ("PASS", "MISS") for row in summary)
    assert "absent" in results.brain_note and not results.brain_rows


def test_files(tiny):
    results, out, written = tiny
    assert written == ["gpu_ray_cast.md", "gpu_ray_cast.json", "gpu_ray_cast_speed_error.png"]
    for name in written:
        assert os.path.getsize(os.path.join(out, name)) > 0
    text = open(os.path.join(out, "gpu_ray_cast.md"), encoding="utf-8").read()
    assert "Thesis Table 7.2" in text and "Targets" in text
    content = json.load(open(os.path.join(out, "gpu_ray_cast.json"), encoding="utf-8"))
    assert len(content["rows"]) == len(results.rows)
    assert estimate_positive(results.settings)


def estimate_positive(settings):
    return gb.estimate_seconds(settings) > 0 and gb.estimate_seconds(
        gb.Settings.quick_settings()) < gb.estimate_seconds(gb.Settings())


def test_empty_space_skipping_rows(data_dir):
    """The skipping rows of a CT-like volume (Fuel here, for the CT head and the brain): a row
    per scene, the stock mapper's ratio 1, the skipped fraction in (0, 1) and the frames with
    and without skipping within 1/255 (the ray caster and texture slicing); the summary's
    target rows."""
    from vtkbcc import io as bccio

    settings = gb.Settings(size=48, repeats=1, views=1)
    cc = bccio.read(os.path.join(str(data_dir), "fuel_64x64x64_uint8.nhdr"))
    progress = harness.Progress("test", 1.0, lambda *_: None).start()
    rows = gb.measure_skipping("ct-head", "CT head", cc, settings, progress)
    assert [r["scene"] for r in rows] == [s[0] for s in gb.SKIPPING_SCENES]
    assert rows[0]["time_ratio"] == 1.0
    for r in rows:
        assert finite_positive(r["frame_ms"]) and finite_positive(r["time_ratio"])
        if r["scene"].endswith("-skip") and "slicing" in r["scene"]:
            assert 0.0 < r["skipped_fraction"] < 1.0 and "empty_fraction" not in r
            assert r["max_difference_255"] <= 1.0
        elif r["scene"].endswith("-skip"):
            assert 0.0 < r["skipped_fraction"] <= r["empty_fraction"] < 1.0
            assert r["max_difference_255"] <= 1.0
        else:
            assert "skipped_fraction" not in r
    results = gb.Results(settings, {}, [], [], [], [], "", {}, rows, "")
    assert [row[0] for row in gb.summary_rows(results)] == [
        "CT head: BCC barycentric with skipping <= 1.0x stock CC",
        "CT head: BCC texture slicing with skipping <= 0.8x stock CC"]
    assert "## Empty-space skipping" in gb.markdown_report(results)


def test_where_the_error_lies(tiny):
    """The faces' section: on the data volumes (Fuel, Neghip) each row's share of the squared
    error in the footprint of the faces' sample planes, the PSNR outside it and the PSNRs
    without those planes; none on Marschner-Lobb (its truth is the analytic field). The point
    rows: one per CPU scheme and two for the samples per volume, and Marschner-Lobb's samples,
    point samples of the field, deviate from it by nothing."""
    results, out, _ = tiny
    for r in results.rows:
        if r["volume"] in ("fuel", "neghip"):
            assert 0.0 <= r["face_plane_share"] <= 1.0 and 0.0 < r["face_plane_pixels"] < 1.0
            assert finite_positive(r["psnr_outside_face_planes"])
            assert finite_positive(r["psnr_without_face_planes"])
            assert ("cpu_psnr_without_face_planes" in r) == ("cpu_psnr" in r)
            assert ("cpu_psnr_reference_samples" in r) == ("cpu_psnr" in r)
            assert ("psnr_reference_samples" in r) == (r["scheme"] != gb.CC)
            assert r["scheme"] == gb.CC or finite_positive(r["psnr_reference_samples"])
        else:
            assert "face_plane_share" not in r
    for volume in gb.VOLUME_KEYS:
        rows = [r for r in results.face_rows if r["volume"] == volume]
        assert [r["scheme"] for r in rows] == list(gb.CPU_CHECK_SCHEMES) + [None, None]
        assert [r["statistic"] for r in rows[-2:]] == ["rms", "largest"]
        for r in rows:
            assert len(r["bands"]) == len(gb.FACE_BANDS)
            assert all(v is None or (math.isfinite(v) and v >= 0.0)
                       for v in [r["all"]] + r["bands"])
    samples = [r for r in results.face_rows
               if r["volume"] == "marschner-lobb" and r["scheme"] is None]
    assert max(r["all"] for r in samples) < 1e-9
    text = open(os.path.join(out, "gpu_ray_cast.md"), encoding="utf-8").read()
    assert "## Where the error lies: the faces" in text
    content = json.load(open(os.path.join(out, "gpu_ray_cast.json"), encoding="utf-8"))
    assert len(content["face_rows"]) == len(results.face_rows)


def test_face_planes_and_the_split():
    """without_face_planes copies each face's second sample plane onto its first (and leaves
    the inside alone); split_error puts the squared error where it lies."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkImageData

    image = vtkImageData()
    image.SetDimensions(5, 4, 3)
    values = np.arange(60, dtype=np.float32)
    image.GetPointData().SetScalars(numpy_to_vtk(values, deep=True))
    out = vtk_to_numpy(gb.without_face_planes(image).GetPointData().GetScalars()).reshape(3, 4, 5)
    v = values.reshape(3, 4, 5)
    assert np.array_equal(out[1:-1, 1:-1, 1:-1], v[1:-1, 1:-1, 1:-1])
    for first, second in ((np.s_[:, :, 0], np.s_[:, :, 1]), (np.s_[:, :, -1], np.s_[:, :, -2]),
                          (np.s_[:, 0, :], np.s_[:, 1, :]), (np.s_[:, -1, :], np.s_[:, -2, :])):
        assert np.array_equal(out[first], out[second])
    assert np.array_equal(out[0], out[1]) and np.array_equal(out[-1], out[-2])
    assert np.array_equal(vtk_to_numpy(image.GetPointData().GetScalars()), values)  # a copy

    truth = np.zeros((1, 4, 4, 3))
    image = truth.copy()
    image[0, 0, 0] = 0.1   # inside the mask
    image[0, 3, 3] = 0.01  # outside
    masks = np.zeros((1, 4, 4), bool)
    masks[0, 0, 0] = True
    share, outside = gb.split_error(image, truth, masks)
    assert abs(share - 0.03 / 0.0303) < 1e-12
    assert abs(outside - 10.0 * math.log10(1.0 / (0.0003 / (3 * 15)))) < 1e-9


def test_reference_samples():
    """reference_samples puts the reference (the CC data under the interpolating cubic
    B-spline) at the BCC sites, in the samples' type: a linear CC field comes back exactly on
    a float BCC volume (the spline reproduces linear fields in the sample bounds), rounded and
    clamped on an 8-bit one."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.util.vtkConstants import VTK_FLOAT
    from vtkmodules.vtkCommonDataModel import vtkImageData

    from vtkbcc import io as bccio
    from vtkbcc.vtkBCCFilters import vtkBCCResampleFromCartesian

    cc = vtkImageData()
    cc.SetDimensions(10, 9, 8)
    cc.SetSpacing(1.0, 1.0, 1.0)
    xyz = harness.lattice_positions(cc)
    linear = 20.0 * xyz[:, 0] + 3.0 * xyz[:, 1] - 2.0 * xyz[:, 2] + 7.0  # 0 .. 201
    cc.GetPointData().SetScalars(numpy_to_vtk(linear.astype(np.float32), deep=True))
    for scalar_type, dtype in ((VTK_FLOAT, np.float32), (None, np.float32)):
        resampler = vtkBCCResampleFromCartesian()
        resampler.SetInputData(cc)
        resampler.SetMethodToCubicBSpline()
        if scalar_type is not None:
            resampler.SetOutputScalarType(scalar_type)
        bccio.run_algorithm(resampler, "cannot resample")
        bcc = bccio.detach(resampler.GetOutputDataObject(0))
        sites = harness.lattice_positions(bcc)
        expected = 20.0 * sites[:, 0] + 3.0 * sites[:, 1] - 2.0 * sites[:, 2] + 7.0
        got = vtk_to_numpy(gb.reference_samples(cc, bcc).GetPointData().GetScalars())
        assert got.dtype == dtype and np.abs(got - expected).max() < 1e-3
    eight = vtkImageData()
    eight.DeepCopy(cc)
    eight.GetPointData().SetScalars(numpy_to_vtk(np.clip(linear * 1.5, 0, 255).astype(np.uint8),
                                                 deep=True))
    resampler = vtkBCCResampleFromCartesian()
    resampler.SetInputData(eight)
    resampler.SetMethodToCubicBSpline()
    bccio.run_algorithm(resampler, "cannot resample")
    bcc = bccio.detach(resampler.GetOutputDataObject(0))
    got = vtk_to_numpy(gb.reference_samples(eight, bcc).GetPointData().GetScalars())
    assert got.dtype == np.uint8 and got.max() == 255 and got.min() >= 0
