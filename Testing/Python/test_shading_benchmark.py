"""The shading benchmark (vtkbcc.benchmarks.shading, ``python3 -m vtkbcc shading``) on a tiny
run: the structure of its tables (a row per gradient source; a row per volume and method, the
absent CT head skipped with a reason), finite numbers, the files it writes; never speed.
Needs a display (xvfb-run).
"""
import json
import math
import os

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
