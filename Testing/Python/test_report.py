"""The speed-against-error report (vtkbcc.benchmarks.reconstruction, ``python3 -m vtkbcc
report``) on a tiny run.

Checks the structure of the tables and that the numbers are sane against
bounds that follow from the schemes and fields, never speed.
"""
import json
import math

import pytest

from vtkbcc.benchmarks import reconstruction as report

pytest.importorskip("matplotlib")

SCHEMES = ("barycentric", "cc-trilinear", report.VTK_REFERENCE)


@pytest.fixture(scope="module")
def tiny(tmp_path_factory, data_dir):
    """One run: 10^4 points, the equal-quality pairing, three fields, two schemes and VTK's."""
    settings = report.Settings.quick_settings(
        points=10000, pairings=("equal-quality",), schemes=SCHEMES, image_size=24,
        timing_image_size=16, repeats=1, data_dir=str(data_dir))
    out = tmp_path_factory.mktemp("report")
    results = report.measure(settings, log=lambda *_: None)
    written = report.write_report(results, str(out), command="test")
    return results, out, written


def rows_of(results, field):
    return {(r.lattice, r.scheme): r for r in results.rows if r.field == field}


def test_every_field_has_a_row_per_scheme_and_volume(tiny):
    results, _, _ = tiny
    for field in report.FIELDS:
        rows = rows_of(results, field)
        assert set(rows) == {("bcc", "barycentric"), ("cc", "cc-trilinear"),
                             ("cc", report.VTK_REFERENCE)}
        assert rows[("bcc", "barycentric")].dims == (45, 45, 90)
        assert rows[("cc", "cc-trilinear")].dims == (64, 64, 64)


def test_errors_are_finite_and_bounded(tiny):
    results, _, _ = tiny
    margin = 2.5 * 2 / 44.5  # 2.5 BCC 45x45x90 cube edges T (coarser than CC 64^3's h)
    assert results.domain == pytest.approx((-1 + margin, 1 - margin))
    h = {"cc": 2 / 63, "bcc": 2 / 44.5}
    for r in results.rows:
        assert r.nonfinite == 0 and math.isfinite(r.rms) and math.isfinite(r.max), r
        assert 0 < r.rms <= r.max, r
        if r.field == "marschner-lobb":
            # linear reconstructions of ML at this density (as in the demo test)
            assert 0.005 < r.rms < 0.03 and r.max < 0.15, r
        elif r.field == "chirp":
            # |f| <= 1 and the weights are convex: |error| <= 2; the chirp
            # cos(25 r^2) is under-sampled towards the corners, so no better
            assert r.max <= 2.0 and r.rms < 0.5, r
        else:
            # |x| - R is 1-Lipschitz and the weights are convex over samples
            # within a cell's diameter: |error| <= sqrt(3) h (CC), T (BCC)
            assert r.max <= math.sqrt(3) * h[r.lattice], r


def test_vtk_reference_agrees_with_cc_trilinear(tiny):
    # Two implementations of the same trilinear interpolation on the same
    # samples (to 1e-5: vtkImageInterpolator is not bit-identical to ours).
    results, _, _ = tiny
    for field in report.FIELDS:
        rows = rows_of(results, field)
        ours, vtks = rows[("cc", "cc-trilinear")], rows[("cc", report.VTK_REFERENCE)]
        assert ours.rms == pytest.approx(vtks.rms, rel=1e-5)
        assert ours.max == pytest.approx(vtks.max, abs=1e-5)


def test_gradient_angles(tiny):
    results, _, _ = tiny
    for r in results.rows:
        if r.scheme == report.VTK_REFERENCE:
            assert r.angle is None  # vtkImageProbeFilter gives no gradient
            continue
        assert r.angle is not None and r.angle["points"] > 1000, r
        assert 0 <= r.angle["mean"] <= r.angle["rms"] < 90, r
        if r.field == "sphere":
            # a smooth surface sampled finely: the linear schemes' piecewise
            # gradients stay within a few degrees on average
            assert r.angle["mean"] < 5, r


def test_throughput_and_psnr(tiny):
    results, _, _ = tiny
    for r in results.rows:
        assert r.rate_1 > 0 and r.rate_all > 0 and math.isfinite(r.rate_all), r
    for r in results.rows:
        if r.scheme == report.VTK_REFERENCE:
            assert r.psnr is None
        else:
            # the same iso-layer seen through a linear reconstruction
            assert math.isfinite(r.psnr) and 10 < r.psnr < 100, r


def test_targets_and_timings(tiny):
    results, _, _ = tiny
    checks = report.targets(results)
    assert len(checks) == 5
    assert all(result in ("PASS", "MISS", "n/a") for _, _, result in checks)
    chirp = checks[-1]
    assert chirp[2] in ("PASS", "MISS") and "barycentric" in chirp[1]
    assert set(results.timings) == {"cube", "fuel", "neghip"}
    for seconds in results.timings.values():
        assert set(seconds) == {"barycentric", "cc-trilinear"}
        assert all(s > 0 for s in seconds.values())


def test_thesis_ratios_are_table_7_2():
    upper, lower = report.thesis_ratios("upper"), report.thesis_ratios("lower")
    assert upper["cc-trilinear"] == (1.0, 1.0, 1.0)
    assert upper["bilinear"][0] == pytest.approx(1.269 / 1.520)
    assert upper["trilinear-6"][2] == pytest.approx(20.900 / 7.501)
    assert lower["simplified-trilinear"][1] == pytest.approx(9.675 / 10.670)


def test_written_files(tiny):
    results, out, written = tiny
    assert set(written) == {"report.md", "results.json", "speed_vs_error.png", "images.png"}
    for name in written:
        assert (out / name).stat().st_size > 0
    text = (out / "report.md").read_text()
    for heading in ("## Marschner-Lobb", "## radial chirp", "## sphere", "## Targets"):
        assert heading in text
    assert "| volume | samples | scheme | RMS error | max error |" in text
    table = [line for line in text.splitlines() if line.startswith("| BCC 45x45x90 |")]
    assert len(table) == 3 and all(line.count("|") == 11 for line in table)
    content = json.loads((out / "results.json").read_text())
    assert len(content["rows"]) == len(results.rows) == 9
    # thesis barycentric / CC trilinear on the Cube, upper / lower half of Table 7.2
    assert "Table 7.2" in text and "| 1.266 / 1.353 |" in text


def test_cli_report_and_bad_options(tmp_path, cli):
    out = tmp_path / "cli"
    status, stdout, err = cli("report", "--quick", "--points", "2000", "--schemes", "barycentric",
                              "--fields", "sphere", "--pairings", "equal-quality",
                              "--image-size", "8", "--repeats", "1", "--no-raycast-timings",
                              "--out", out)
    assert status == 0, err
    assert (out / "report.md").is_file() and "| BCC 45x45x90 | 182250 | barycentric |" in stdout
    status, _, err = cli("report", "--schemes", "no-such-scheme", "--out", tmp_path / "bad")
    assert status == 2 and "unknown scheme 'no-such-scheme'" in err
    status, _, err = cli("report", "--pairings", "huge", "--out", tmp_path / "bad")
    assert status == 2 and "unknown pairing 'huge'" in err
    status, _, err = cli("report", "--data", tmp_path, "--out", tmp_path / "bad")
    assert status == 2 and "does not hold" in err
