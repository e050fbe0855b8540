"""``python3 -m vtkbcc splines`` at tiny settings: it runs, writes its tables and targets, reads
the memory benchmark's set-up rows, and what it measures obeys theory where theory is exact
(barycentric never leaves the samples' range; the two-lattice spline beats barycentric near
the faces and reproduces a cubic in the deep interior)."""
import json


def _memory_json(path, quintic_seconds, two_lattice_seconds, samples=1000):
    rows = [{"stage": stage, "bcc": {"peak": 4 * samples, "seconds": seconds, "samples": samples}}
            for stage, seconds in (("spline-setup", quintic_seconds),
                                   ("two-lattice-setup", two_lattice_seconds))]
    path.write_text(json.dumps({"rows": rows}))
    return path


def test_splines_tiny(tmp_path, cli, data_dir):
    memory = _memory_json(tmp_path / "memory.json", 1.0, 3.0)
    status, out, err = cli("splines", "--quick", "--points", 2000, "--directions", 8,
                           "--kt", 1.2, 2.0, "--volume-points", 3000, "--only", "fuel",
                           "--data", data_dir, "--memory-json", memory, "--out", tmp_path, "-q")
    assert status == 0, err
    results = json.loads((tmp_path / "splines.json").read_text())
    schemes = ["quintic-box-spline", "two-lattice-cubic-bspline", "barycentric",
               "cc-cubic-bspline"]
    assert list(results["faces"]) == schemes
    assert sorted({(w["kT"], w["scheme"]) for w in results["waves"]}) == sorted(
        (kt, s) for kt in (1.2, 2.0) for s in schemes)
    assert [r["scheme"] for r in results["ringing"]] == schemes
    faces = results["faces"]
    assert faces["two-lattice-cubic-bspline"]["faces"] < faces["barycentric"]["faces"]
    barycentric = next(r for r in results["ringing"] if r["scheme"] == "barycentric")
    assert barycentric["under"] == 0.0 and barycentric["over"] == 0.0
    assert results["cubic"]["two-lattice-cubic-bspline"][1] < 1e-5
    targets = {t[0]: t[2] for t in results["targets"]}
    setup = [k for k in targets if k.startswith("two-lattice set-up <= 2x")]
    assert setup and targets[setup[0]] == "MISS"   # 3.0 s against 1.0 s in the file given
    assert all(v in ("PASS", "MISS", "n/a") for v in targets.values())
    text = (tmp_path / "splines.md").read_text()
    assert "## Targets" in text and "Ringing on CT and MRI" in text


def test_splines_refuses_a_missing_memory_file(tmp_path, cli):
    status, _, err = cli("splines", "--quick", "--memory-json", tmp_path / "none.json",
                         "--out", tmp_path, "-q")
    assert status == 2 and "memory-json" in err
