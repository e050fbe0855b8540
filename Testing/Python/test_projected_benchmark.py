"""The projected-tetrahedra benchmark (vtkbcc.benchmarks.projected, ``python3 -m vtkbcc
projected``) on tiny volumes.

Checks the structure of its tables (rows per volume, transfer function, model, method and
view) and that every number is finite and positive, never speed. Needs a display (run under
xvfb-run).
"""
import json
import math
import os

import pytest

from vtkbcc.benchmarks import projected as pb
from vtkbcc.benchmarks import report

pytest.importorskip("matplotlib")
pytestmark = pytest.mark.skipif(not pb.have_display(), reason="needs an X display (xvfb-run)")

VIEWS = ("oblique", "near-axis")
METHODS = ("bcc:pre-int", pb.TRAVERSAL, "cc:pre-int", pb.STOCK, pb.GPU)


def finite_positive(value):
    return value is not None and math.isfinite(value) and value > 0


@pytest.fixture(scope="module")
def tiny(tmp_path_factory, data_dir):
    """One run: data volumes shrunk to 16^3, Marschner-Lobb CC 12^3 / BCC 9x9x18, 48 pixels."""
    settings = pb.Settings(size=48, repeats=1, dense_repeats=1, stock_repeats=1, views=VIEWS,
                           shrink=4, ml_cc_dims=(12, 12, 12), ml_bcc_dims=(9, 9, 18),
                           truth_sample_fraction=0.5, truth_sample_distance_ml=0.04,
                           data_dir=str(data_dir))
    out = tmp_path_factory.mktemp("projected")
    results = pb.measure(settings, log=lambda *_: None)
    written = pb.write_report(results, str(out), command="test")
    return results, out, written


def test_volumes_and_transfer_functions(tiny):
    results, _, _ = tiny
    assert [v["key"] for v in results.volumes] == list(pb.VOLUME_KEYS)
    for v in results.volumes:
        assert v["cc_points"] > v["bcc_points"] > 0
        for lattice in ("bcc", "cc"):
            sparse = results.stats[(v["key"], "sparse", lattice)]
            dense = results.stats[(v["key"], "dense", lattice)]
            assert 0 < sparse["nz_tetrahedra"] < sparse["tetrahedra"]
            assert 0 < sparse["visible_fraction"] < 0.5
            assert dense["nz_tetrahedra"] == dense["tetrahedra"]  # every tetrahedron visible
            assert sparse["nz_complexes"] > 0 and sparse["memory"] > 0
            assert sparse["thesis_memory"] > 0
            assert 1 <= sparse["tets_per_complex"] <= (12 if lattice == "bcc" else 5)


def test_every_method_was_timed(tiny):
    results, _, _ = tiny
    for v in pb.VOLUME_KEYS:
        for tf in pb.TRANSFER_FUNCTIONS:
            views = set(VIEWS) if tf == "sparse" else {VIEWS[0]}
            for method in METHODS:
                entry = results.methods[(v, tf, method)]
                assert finite_positive(entry["first"])
                expected = {VIEWS[0]} if method == pb.STOCK else views
                assert set(entry["ms"]) == expected, (v, tf, method)
                assert all(finite_positive(t) for t in entry["ms"].values())
            for model in pb.MODELS:
                present = tf == "sparse" or model.key == pb.DEFAULT_MODEL
                for lattice in ("bcc", "cc"):
                    assert ((v, tf, "%s:%s" % (lattice, model.key)) in results.methods) == present


def test_stock_rows(tiny):
    results, _, _ = tiny
    rows = pb.stock_rows(results)
    assert [(r["volume"], r["tf"]) for r in rows] == [
        (v, tf) for v in ("Fuel", "Neghip", "Marschner-Lobb") for tf in ("sparse", "dense")]
    for r in rows:
        assert finite_positive(r["ratio"]) and finite_positive(r["stock_ms"])
        assert finite_positive(r["ours_ms"]) and r["result"] in ("PASS", "MISS")
        assert (r["ratio_linear"] is not None) == (r["tf"] == "sparse")


def test_bcc_cc_rows(tiny):
    results, _, _ = tiny
    rows = pb.bcc_cc_rows(results)
    assert len(rows) == 3 * (len(pb.MODELS) + 1)
    for r in rows:
        assert finite_positive(r["ratio"]) and r["result"] in ("PASS", "MISS")
        assert r["views"] == (len(VIEWS) if r["tf"] == "sparse" else 1)
        has_thesis = (r["volume"] != "Marschner-Lobb" and r["tf"] == "sparse"
                      and r["model_key"] != pb.DEFAULT_MODEL)
        assert (r["thesis"] is not None) == has_thesis
        if has_thesis:
            assert 0.7 < r["thesis"] < 0.9  # Table 7.4's BCC/CC ratios
    fuel_linear = [r for r in rows if r["volume"] == "Fuel" and r["model_key"] == "linear"][0]
    assert fuel_linear["thesis"] == pytest.approx(62 / 75)


def test_accuracy_rows(tiny):
    results, _, _ = tiny
    rows = pb.accuracy_rows(results)
    assert len(rows) == 3 * 2 * len(METHODS)
    for r in rows:
        assert finite_positive(r["ms"]) and finite_positive(r["to_gpu"])
        # tiny volumes against the truth: visibly different, never garbage
        assert 10 < r["psnr"] < 80 and 0 < r["rms"] < 0.3, r
    assert all(r["to_gpu"] == pytest.approx(1.0) for r in rows if r["method"] == pb.GPU)


def test_visibility_orders(tiny):
    results, _, _ = tiny
    rows = pb.order_rows(results)
    assert len(rows) == 3 * (len(VIEWS) + 1)
    for r in rows:
        assert finite_positive(r["exact_ms"]) and finite_positive(r["traversal_ms"])
        assert r["psnr"] > 25  # the same tetrahedra, in a different order at worst


def test_tables_and_files(tiny):
    results, out, written = tiny
    assert set(written) == {"projected.md", "projected.json", "projected_times.png",
                            "projected_images.png"}
    for name in written:
        assert (out / name).stat().st_size > 0
    text = (out / "projected.md").read_text()
    for heading in ("## Targets", "## (a) Against stock VTK", "## (b) BCC against",
                    "## (c) Against vtkGPUVolumeRayCastMapper", "## Visibility order",
                    "## (d) Statistics beside the thesis's Table 7.4"):
        assert heading in text
    assert "Mattausch 2003" in text and "Machine" in text
    stats = pb.statistics_table(results).splitlines()
    header = [c.strip() for c in stats[0].strip("|").split("|")]
    assert header == ["statistic", "Fuel BCC (ours)", "Fuel BCC (thesis)", "Fuel CC (ours)",
                      "Fuel CC (thesis)", "Neghip BCC (ours)", "Hipiph BCC (thesis)",
                      "Neghip CC (ours)", "Hipiph CC (thesis)", "Marschner-Lobb BCC (ours)",
                      "Marschner-Lobb CC (ours)"]
    assert len(stats) == 2 + len(pb.STAT_ROWS) + 1 + len(pb.MODELS)
    assert all(line.count("|") == len(header) + 1 for line in stats)
    assert "| # nz tetrahedra |" in text and "| 51821 |" in text
    content = json.loads((out / "projected.json").read_text())
    assert len(content["targets"]) == len(pb.summary_rows(results)) == 6 + 3
    assert content["machine"]["cores"] >= 1 and content["machine"]["gl_renderer"]


def test_cli_projected_and_bad_options(tmp_path, cli):
    out = tmp_path / "cli"
    status, stdout, err = cli("projected", "--quick", "--volumes", "marschner-lobb", "--views",
                              "oblique", "--size", "24", "--repeats", "1", "--dense-repeats", "1",
                              "--models", "linear", "--no-stock", "--out", out)
    assert status == 0, err
    assert (out / "projected.md").is_file() and "| Marschner-Lobb | sparse | linear |" in stdout
    status, _, err = cli("projected", "--volumes", "nowhere", "--out", tmp_path / "bad")
    assert status == 2 and "nowhere" in err
    status, _, err = cli("projected", "--data", tmp_path, "--out", tmp_path / "bad")
    assert status == 2 and "does not hold" in err


def test_report_hook():
    # the quick report never runs the benchmark; the full one does unless told not to
    assert report.Settings.quick_settings().projected is False
    assert report.Settings().projected is True
    results = report.Results(report.Settings(projected=False), [], [], (-1, 1))
    assert report.run_projected(results.settings, results, os.devnull) == []
