"""Examples/Python/demo.py runs end to end and its numbers are sane."""
import re
import subprocess
import sys

import pytest

pytest.importorskip("matplotlib")


def test_demo(tmp_path, module_env):
    from conftest import REPOSITORY

    out = tmp_path / "demo"
    result = subprocess.run(
        [sys.executable, str(REPOSITORY / "Examples" / "Python" / "demo.py"), "--out", str(out),
         "--points", "3000", "--size", "128"], env=module_env, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    for name in ["ml_cc_64.vti", "ml_bcc_budget.vti", "ml_bcc_45.vti", "ml_bcc_45.sisl",
                 "fuel_bcc_trilinear.vti", "fuel_bcc_bspline.vti", "ml_comparison.png",
                 "ml_bcc_45_slice.png", "fuel_cc_slice.png", "report.md",
                 "speed-report/report.md", "speed-report/speed_vs_error.png",
                 "pt_ml_bcc_45.png", "pt_ml_cc_64.png", "pt_fuel_bcc_bspline.png", "pt_fuel_cc.png",
                 "slicing_ml_bcc_45_3d.png", "slicing_ml_cc_64_2d.png"]:
        assert (out / name).stat().st_size > 0, name
    report = (out / "report.md").read_text()
    assert "barycentric" in report and "trilinear" in report
    assert "0 points fell outside" in report
    pt = {m.group(1): (int(m.group(2)), int(m.group(3)), float(m.group(4))) for m in re.finditer(
        r"^\| ((?:ML|Fuel) (?:BCC|CC) [^|]+?) \| (\d+) \| (\d+) \(.*\| ([0-9.]+) dB \|$", report, re.M)}
    assert set(pt) == {"ML BCC 45x45x90", "ML CC 64^3", "Fuel BCC 45x45x90", "Fuel CC 64^3"}
    assert pt["ML BCC 45x45x90"][0] == 1033824 and pt["ML CC 64^3"][0] == 5 * 63 ** 3
    for tetrahedra, visible, value in pt.values():
        assert 0 < visible < tetrahedra and value > 28.0
    slicing = [float(m.group(1)) for m in re.finditer(
        r"^\| [23]D slicing, ML (?:BCC|CC) [^|]+ \| \d+ \| [0-9.]+ s \| ([0-9.]+) dB \|$", report, re.M)]
    assert len(slicing) == 4 and min(slicing) > 25.0, slicing
    rows = {m.group(1): (float(m.group(2)), float(m.group(3))) for m in re.finditer(
        r"^\| (ML [^|]+?) \|.*\| ([0-9.]+) \| ([0-9.]+) \|$", report, re.M)}
    assert set(rows) == {"ML CC", "ML BCC equal samples", "ML BCC equal quality"}
    for rms, maximum in rows.values():  # linear reconstructions of ML at this density
        assert 0.005 < rms < 0.03 and rms < maximum < 0.15
