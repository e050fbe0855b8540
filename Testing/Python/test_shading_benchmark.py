"""The shading benchmark (vtkbcc.benchmarks.shading, ``python3 -m vtkbcc shading``) on a tiny
run: the structure of its tables (a row per gradient source; a row per volume and method, the
absent CT head skipped with a reason), finite numbers, the files it writes; never speed.
Needs a display (xvfb-run).
"""
import json
import math
import os

import numpy as np
import pytest

from vtkbcc.benchmarks import harness
from vtkbcc.benchmarks import shading as sb

pytest.importorskip("matplotlib")
pytestmark = pytest.mark.skipif(not harness.have_display(), reason="needs an X display (xvfb-run)")


@pytest.fixture(scope="module")
def tiny(tmp_path_factory, data_dir):
    settings = sb.Settings(size=40, repeats=1, points=2000, reference_step=0.25,
                           volumes=("ct-head", "nucleon"), data_dir=str(data_dir),
                           shared_dir=str(tmp_path_factory.getbasetemp() / "absent"))
    out = tmp_path_factory.mktemp("shading")
    results = sb.measure(settings, log=lambda *_: None)
    written = sb.write_report(results, str(out), command="test")
    return results, out, written


def test_angle_rows(tiny):
    results, _, _ = tiny
    assert [r["key"] for r in results.angles] == [s[0] for s in sb.ANGLE_SOURCES]
    for r in results.angles:
        assert 0.0 <= r["mean"] <= r["rms"] <= 90.0 and r["points"] > 0
        assert math.isfinite(r["rate"]) and r["rate"] > 0
    angle = {r["key"]: r["rms"] for r in results.angles}
    # Theory's order: the exact derivative of a C2 spline beats any sample estimate, which
    # beats the piecewise-constant barycentric derivative.
    assert angle["quintic-derivative"] < angle["bary-cd3"] < angle["bary-derivative"]


def test_image_rows_and_files(tiny):
    results, out, written = tiny
    rows = [r for r in results.rows if r["volume"] == "nucleon"]
    assert [r["method"] for r in rows] == [m[0] for m in sb.METHODS]
    for r in rows:
        assert math.isfinite(r["psnr"]) and math.isfinite(r["hatch"]) and r["ms"] > 0
        assert math.isfinite(r["hatch_cc"])
    # issue 19's row: the prefiltered GPU schemes against the barycentric default, per volume
    targets = [t for t, _, _ in sb.summary_rows(results)]
    assert any(t.startswith("nucleon: GPU quintic and two-lattice") for t in targets)
    assert not [r for r in results.rows if r["volume"] == "ct-head"]
    assert any("CT head" in what for what, _ in results.skipped)
    assert written == ["shading.md", "shading.json", "shading_images_nucleon.png",
                       "shading_psnr_time.png"]
    for name in written:
        assert os.path.getsize(os.path.join(out, name)) > 0
    content = json.load(open(os.path.join(out, "shading.json"), encoding="utf-8"))
    assert len(content["rows"]) == len(results.rows)
    assert sb.estimate_seconds(sb.Settings.quick_settings()) < sb.estimate_seconds(sb.Settings())


def test_unknown_volume_is_refused():
    with pytest.raises(harness.BenchmarkError):
        sb.measure(sb.Settings(volumes=("walnut",)), log=lambda *_: None)


def test_band_energy_finds_a_lattice_frequency_pattern():
    """A cosine at the lattice frequency f_L lands in the lattice band, a slow one in the low
    band; the reference's uncovered pixels count for nothing."""
    n, pixels_per_T = 128, 8.0
    y, x = np.mgrid[0:n, 0:n].astype(float)
    reference = np.full((n, n, 3), 0.5)
    f_lattice = math.sqrt(2.0) / pixels_per_T
    fast = reference + 0.05 * np.cos(2 * math.pi * f_lattice * x)[..., None]
    slow = reference + 0.05 * np.cos(2 * math.pi * 0.25 * f_lattice * y)[..., None]
    e_fast = sb.band_energy(fast, reference, pixels_per_T)
    e_slow = sb.band_energy(slow, reference, pixels_per_T)
    assert e_fast["f_L"] == pytest.approx(f_lattice)
    assert e_fast["lattice"] > 20 * e_fast["low"] and e_slow["low"] > 20 * e_slow["lattice"]
    dark = np.zeros_like(reference)
    assert math.isnan(sb.band_energy(fast, dark, pixels_per_T)["lattice"])


def test_noise_study_rows():
    """The pattern study's noise part at a tiny size: a row per variant and level, and the
    interpolating prefilter's gain on noise (the quintic box spline's symbol 1/S reaches 5 at
    the Nyquist corners) roughens the shading more than no prefilter does."""
    settings = sb.Settings(size=64, reference_step=0.25, noise=(0.0, 0.02), pattern=True)
    progress = harness.Progress("test", 1.0, log=lambda *_: None).start()
    rows, images = sb.measure_noise(settings, progress, harness.have_display())
    keys = [m for m in sb.NOISE_METHODS if m.startswith("cpu") or harness.have_display()]
    assert [(r["noise"], r["method"]) for r in rows] == [(n, k) for n in (0.0, 0.02) for k in keys]
    hatch = {(r["noise"], r["method"]): r["hatch_cc"] for r in rows}
    assert hatch[(0.02, "cpu-quintic")] > hatch[(0.0, "cpu-quintic")]
    assert hatch[(0.02, "cpu-quintic-none")] < hatch[(0.02, "cpu-quintic")]
    assert "cc-reference" in images


def test_cleaner_verdict_allows_the_stated_psnr_tolerance():
    """The "shades cleaner" row: a lower cross-hatch with a PSNR at most PSNR_TOLERANCE_DB lower
    is cleaner (and the row says so); a larger PSNR drop or a higher cross-hatch is not."""
    def verdict(psnr_drop, hatch_new):
        results = sb.Results(settings=sb.Settings(), machine={})
        results.images = {"v": {}}
        results.rows = [dict(volume="v", mapper="cpu", default="old", method="a", hatch=4.0,
                             psnr=32.60, ms=10.0),
                        dict(volume="v", mapper="cpu", default="new", method="b", hatch=hatch_new,
                             psnr=32.60 - psnr_drop, ms=9.0)]
        (row,) = [r for r in sb.summary_rows(results) if r[0].startswith("CPU ray caster")]
        assert "%g dB" % sb.PSNR_TOLERANCE_DB in row[0]
        return row[2]

    tolerance = sb.PSNR_TOLERANCE_DB
    assert verdict(0.0, 2.6) == "yes"
    assert verdict(-0.5, 2.6) == "yes"
    assert verdict(0.4 * tolerance, 2.6) == "yes"
    assert verdict(2.0 * tolerance, 2.6) == "no"
    assert verdict(0.0, 4.1) == "no"
