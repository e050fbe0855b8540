"""``python3 -m vtkbcc memory --quick`` runs and writes its tables (the benchmark
measures; this checks that it runs and reports every stage for both lattices)."""
import json
import sys

import pytest


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_memory_quick(tmp_path, cli):
    status, out, err = cli("memory", "--quick", "--out", tmp_path, "-q")
    assert status == 0, err
    results = json.loads((tmp_path / "memory.json").read_text())
    assert [r["stage"] for r in results["rows"]] == [
        "resample-trilinear", "resample-bspline", "linear-setup", "spline-setup",
        "two-lattice-setup"]
    for row in results["rows"]:
        for lattice in ("bcc", "cc"):
            assert row[lattice]["peak"] >= 0 and row[lattice]["samples"] > 0
    for row in results["rows"][:2]:  # the resamplings: CC grid of the nearest count
        assert abs(row["cc"]["samples"] - row["bcc"]["samples"]) < 0.01 * row["bcc"]["samples"]
    payload = results["payload"]
    assert payload["bcc_type"] == payload["cc_type"] == "unsigned char"
    assert payload["bcc_bytes"] < 0.72 * payload["cc_bytes"]
    assert "BCC/CC peak" in (tmp_path / "memory.md").read_text()


def test_same_count_grid():
    """The CC analogue of a resampling: over the input's box, the count nearest to the BCC
    output's among the per-axis counts next below and above the isotropic one."""
    import itertools

    from vtkmodules.vtkCommonDataModel import vtkImageData

    from vtkbcc.benchmarks.memory import _same_count_grid

    image = vtkImageData()
    image.SetDimensions(197, 233, 189)
    image.SetSpacing(1.0, 1.0, 1.5)
    for target in (6063736, 5000000, 94222083 // 16):
        dims, spacing = _same_count_grid(image, target)
        product = dims[0] * dims[1] * dims[2]
        scale = (197 * 233 * 189 / target) ** (1.0 / 3.0)
        ideal = [(d - 1) / scale + 1 for d in (197, 233, 189)]
        for n in itertools.product(*[(int(m), int(m) + 1) for m in ideal]):
            assert abs(product - target) <= abs(n[0] * n[1] * n[2] - target)
        for a, (d, h) in enumerate(zip((197, 233, 189), (1.0, 1.0, 1.5))):
            assert abs((dims[a] - 1) * spacing[a] - (d - 1) * h) < 1e-9 * d  # spans the box
            assert abs(dims[a] - ideal[a]) < 1.0


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_memory_repeat(tmp_path, cli):
    """--repeat N: every child N times; the median run's peak with the range of all."""
    status, _, err = cli("memory", "--quick", "--repeat", "3", "--out", tmp_path, "-q")
    assert status == 0, err
    results = json.loads((tmp_path / "memory.json").read_text())
    for row in results["rows"]:
        for lattice in ("bcc", "cc"):
            m = row[lattice]
            assert len(m["peaks"]) == 3 and sorted(m["peaks"])[1] == m["peak"]
            assert m["peak_min"] == min(m["peaks"]) and m["peak_max"] == max(m["peaks"])
    assert "| range |" in (tmp_path / "memory.md").read_text()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_memory_baseline_rows(tmp_path, cli):
    """--baseline puts an earlier run's BCC rows beside this run's."""
    first = tmp_path / "first"
    status, _, err = cli("memory", "--quick", "--out", first, "-q")
    assert status == 0, err
    second = tmp_path / "second"
    status, _, err = cli("memory", "--quick", "--baseline", first / "memory.json", "--out",
                         second, "-q")
    assert status == 0, err
    text = (second / "memory.md").read_text()
    assert "Before and after" in text and "two-lattice spline set-up" in text
    status, _, err = cli("memory", "--quick", "--baseline", tmp_path / "missing.json", "--out",
                         tmp_path / "third", "-q")
    assert status != 0 and "baseline" in err


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_memory_scale_run(tmp_path, cli):
    """--scale N: the volume is made, converted and read; under a budget of 512 KiB the
    barycentric set-up (nothing per sample) works and the tetrahedra (268 B/sample) are
    refused up front with the bytes they need; the volumes are deleted afterwards."""
    files = tmp_path / "files"
    status, out, err = cli("memory", "--scale", 24, "--scale-stages", "read",
                           "setup-barycentric", "tetrahedra", "--scale-budget", 0.0005,
                           "--scale-dir", files, "--out", tmp_path, "-q")
    assert status == 0, err
    results = json.loads((tmp_path / "memory-scale.json").read_text())
    rows = {r["stage"]: r for r in results["rows"]}
    assert list(rows) == ["generate", "convert", "read", "setup-barycentric", "tetrahedra"]
    for stage in ("generate", "convert", "read", "setup-barycentric"):
        assert rows[stage]["result"] == "works", rows[stage]
        assert rows[stage]["peak"] > 0
    assert rows["tetrahedra"]["result"] == "refused"
    assert "Memory budget: The tetrahedral grid" in rows["tetrahedra"]["message"]
    assert " bytes: " in rows["tetrahedra"]["message"]
    assert "refused" in (tmp_path / "memory-scale.md").read_text()
    assert not any(files.iterdir())


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc")
def test_memory_scale_keep_and_stop(tmp_path, cli):
    """--scale-keep leaves the volumes in --scale-dir and a second run reuses them; a stage
    stopped at the time limit reports the CPU time it had used (and how far its progress
    events got when it sent any)."""
    files = tmp_path / "files"
    common = ("memory", "--scale", 24, "--scale-dir", files, "--scale-keep", "-q")
    status, _, err = cli(*common, "--scale-stages", "read", "--out", tmp_path / "a")
    assert status == 0, err
    assert sorted(p.name for p in files.iterdir()) == ["bcc.raw", "bcc.raw.json", "cc.nhdr",
                                                       "cc.raw"]
    status, _, err = cli(*common, "--scale-stages", "setup-quintic-box-spline",
                         "--scale-timeout", 1, "--out", tmp_path / "b")
    assert status == 0, err
    rows = {r["stage"]: r for r in
            json.loads((tmp_path / "b" / "memory-scale.json").read_text())["rows"]}
    assert rows["generate"]["result"] == rows["convert"]["result"] == "reused"
    stopped = rows["setup-quintic-box-spline"]
    if stopped["result"] == "stopped":  # (a fast machine may finish within the second)
        assert "s of CPU time" in stopped["message"], stopped
    else:
        assert stopped["result"] == "works", stopped
