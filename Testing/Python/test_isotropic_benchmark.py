"""The isotropic-fields benchmark (vtkbcc.benchmarks.isotropic, ``python3 -m vtkbcc isotropic``):
the frontier logic on synthetic tables, the theory's error kernels against direct
computations, the theory against the suite's schemes, the scheme list (one row per prefilter)
and a tiny run. Never speed."""
import json
import math

import numpy as np
import pytest

from vtkbcc.benchmarks import harness
from vtkbcc.benchmarks import isotropic as iso

pytest.importorskip("matplotlib")


# ----------------------------------------------------------------------------
# Frontier logic
def P(label, lattice, time, rms):
    return iso.Point(label, lattice, time, rms)


def test_pareto_frontier_of_a_synthetic_table():
    points = [P("a", "cc", 1.0, 0.5), P("b", "cc", 2.0, 0.6), P("c", "cc", 2.0, 0.3),
              P("d", "cc", 4.0, 0.3), P("e", "cc", 8.0, 0.1), P("f", "cc", 0.5, math.nan)]
    frontier = iso.pareto_frontier(points)
    # b is beaten by c (same time, lower error), d ties c's error at a higher time, f is unusable
    assert [p.label for p in frontier] == ["a", "c", "e"]
    assert iso.pareto_frontier([]) == []


def test_dominating_bcc_scheme_of_a_synthetic_table():
    cc = [P("cc-fast", "cc", 1.0, 0.2), P("cc-slow", "cc", 10.0, 0.01)]
    bcc = [P("b1", "bcc", 1.2, 0.15),    # within 1.25x of cc-fast, lower error
           P("b2", "bcc", 1.3, 0.05),    # lower still, but 1.3x: too slow for cc-fast
           P("b3", "bcc", 12.5, 0.009),  # exactly 1.25x of cc-slow: allowed
           P("b4", "bcc", 5.0, 0.01)]    # ties cc-slow's error: not lower
    result = dict((c.label, b and b.label) for c, b in iso.dominating(cc, bcc))
    assert result == {"cc-fast": "b1", "cc-slow": "b3"}
    result = dict((c.label, b and b.label) for c, b in iso.dominating(cc, bcc, time_factor=1.0))
    assert result == {"cc-fast": None, "cc-slow": None}


# ----------------------------------------------------------------------------
# Theory
OMEGA = np.array([[0.7, 0.3, -0.2], [2.0, 1.0, 0.5], [0.0, 0.0, 0.1], [2.9, -2.5, 1.3]])


@pytest.mark.parametrize("degree", [1, 3])
def test_bspline_alias_sum_closed_form_against_the_dual_sum(degree):
    # sum_k sinc^(2n+2) over the dual lattice == the DTFT of beta^(2n+1) at the integers
    for h in (1.0, 0.3):
        exact = iso.bspline_alias_sum(OMEGA / h, h, degree)
        direct = iso.bspline_alias_sum_truncated(OMEGA / h, h, degree, shells=400)
        assert exact == pytest.approx(direct, rel=1e-6)


def test_box_spline_samples_against_its_fourier_transform():
    # The values of the quintic box spline at the lattice points (partition of unity) and its
    # Fourier transform on the FCC dual lattice describe the same kernel: the DTFT of the
    # samples equals the aliased sum of phi^ (Poisson), which converges slowly.
    assert sum(v for _, v in iso.BOX_SPLINE_SAMPLES) == pytest.approx(1.0, abs=1e-15)
    for T in (1.0, 0.05):
        exact = iso.box_spline_sampled_symbol(OMEGA / T, T)
        aliased = iso.box_spline_alias_sum(OMEGA / T, T, shells=12, squared=False)
        assert exact == pytest.approx(aliased, abs=1e-5)
    # phi^ vanishes at every non-zero dual point (the kernel reproduces constants)
    dual = iso.fcc_dual_points(0.7, 2)
    values = iso.box_spline_hat(dual, 0.7)
    assert values[np.all(dual == 0, axis=1)] == pytest.approx([1.0])
    assert np.max(np.abs(values[np.any(dual != 0, axis=1)])) < 1e-12


def periodic_cubic_interpolation_error(kh, points_per_period=64, periods=5):
    """Mean square error of the interpolating cubic B-spline on cos(k x), computed directly:
    a periodic 1D grid, coefficients by a circulant solve, the spline evaluated densely."""
    n = points_per_period * periods
    # k with an integer number of cycles in the period n h (h = 1): close to kh
    cycles = round(kh * n / (2 * math.pi))
    k = 2 * math.pi * cycles / n
    samples = np.cos(k * np.arange(n))
    symbol = 2.0 / 3.0 + np.cos(2 * math.pi * np.fft.fftfreq(n)) / 3.0
    coefficients = np.real(np.fft.ifft(np.fft.fft(samples) / symbol))
    x = np.linspace(0.0, n, 40 * n, endpoint=False)
    base = np.floor(x).astype(int)
    t = x - base
    weights = [(1 - t) ** 3 / 6, (3 * t ** 3 - 6 * t ** 2 + 4) / 6,
               (-3 * t ** 3 + 3 * t ** 2 + 3 * t + 1) / 6, t ** 3 / 6]
    value = sum(w * coefficients[(base + m - 1) % n] for m, w in enumerate(weights))
    return k, float(np.mean((value - np.cos(k * x)) ** 2))


@pytest.mark.parametrize("kh", [0.5, 1.3, 2.2])
def test_cubic_bspline_error_kernel_against_a_direct_computation(kh):
    k, mse = periodic_cubic_interpolation_error(kh)
    kernel = iso.THEORY_BY_KEY["cc-cubic-bspline"]
    predicted = iso.error_kernel(kernel, "interpolating", [[k, 0.0, 0.0]], 1.0)[0]
    assert mse == pytest.approx(predicted / 2.0, rel=1e-3)  # cos has power 1/2


def test_error_kernel_properties():
    rng = np.random.default_rng(5)
    omega = rng.uniform(-2.5, 2.5, size=(200, 3))
    for kernel in iso.THEORY_KERNELS:
        spacing = 0.9
        projection = iso.error_kernel(kernel, "projection", omega / spacing, spacing)
        for prefilter in kernel.prefilters():
            e = iso.error_kernel(kernel, prefilter, omega / spacing, spacing)
            assert np.all(e >= projection - 1e-12), (kernel.key, prefilter)  # projection is best
    # approximation order 4 of the interpolating and projected cubic B-spline and quintic box
    # spline: E ~ |w|^8, halving the frequency divides it by 2^8
    for kernel in (iso.THEORY_BY_KEY["cc-cubic-bspline"], iso.THEORY_BY_KEY["quintic-box-spline"]):
        for prefilter in ("interpolating", "quasi-interpolation", "projection"):
            w = np.array([[0.3, 0.225, 0.15]])  # small, yet E(w / 2) well above rounding
            ratio = (iso.error_kernel(kernel, prefilter, w, 1.0)
                     / iso.error_kernel(kernel, prefilter, w / 2, 1.0))[0]
            assert ratio == pytest.approx(256.0, rel=0.08), (kernel.key, prefilter)


def test_angle_to_nearest_axis():
    angles = iso.angle_to_nearest_axis([[0, 0, 1], [1, 1, 0], [1, 1, 1], [0, -3, 0.0]])
    assert angles == pytest.approx([0.0, 45.0, math.degrees(math.acos(1 / math.sqrt(3))), 0.0])
    directions = iso.hemisphere_directions(50)
    assert np.all(directions[:, 2] > 0) and len(directions) == 50


@pytest.mark.parametrize("scheme, lattice, dims", [
    ("cc-cubic-bspline", "cc", (40, 40, 40)),
    ("quintic-box-spline", "bcc", (32, 32, 64))])
def test_theory_predicts_the_suite_schemes(scheme, lattice, dims):
    # Independent methods: the C++ scheme on a sampled plane wave, measured inside the volume,
    # against Blu and Unser's kernel (numpy), for an oblique direction.
    variant = [v for v in harness.scheme_variants() if v.scheme == scheme and v.default][0]
    kernel, prefilter = iso.theory_of(variant)
    spacing = harness.lattice_constant(lattice, dims)
    direction = np.array([0.48, -0.6, 0.64])
    k = 1.1 / spacing
    volume, analytic = harness.sample_field(iso.PLANE_WAVE, lattice, dims, WaveNumber=k,
                                            PlaneWaveDirection=tuple(direction),
                                            PlaneWavePhase=0.3)
    xyz = np.random.default_rng(6).uniform(-0.6, 0.6, size=(20000, 3))
    measured = iso._rms(harness.evaluate(variant.new_interpolator(volume), xyz),
                        harness.analytic_values(analytic, xyz))
    predicted = iso.predicted_plane_wave_rms(kernel, prefilter, k, spacing, direction)[0]
    assert measured == pytest.approx(predicted, rel=0.03)


# ----------------------------------------------------------------------------
# The scheme list
def test_scheme_variants_one_row_per_prefilter():
    variants = harness.scheme_variants()
    labels = [v.label for v in variants]
    assert len(labels) == len(set(labels))
    box = [v for v in variants if v.scheme == "quintic-box-spline"]
    assert {"quintic-box-spline:none", "quintic-box-spline:quasi-interpolation",
            "quintic-box-spline:interpolating"} <= {v.label for v in box}
    assert box[0].default and box[0].label == "quintic-box-spline:interpolating"
    assert sum(v.default for v in box) == 1
    # a scheme without the option is one row, named as the factory names it
    assert [v.label for v in variants if v.scheme == "barycentric"] == ["barycentric"]
    assert {v.scheme for v in variants if v.default} == {
        name for name, _ in __import__("vtkbcc.benchmarks.reconstruction",
                                       fromlist=["x"]).available_schemes()}


# ----------------------------------------------------------------------------
# A tiny run
@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    settings = iso.Settings.quick_settings(
        kh=(1.0,), points=3000, rounds=1, plane_wave_directions=3, direction_points=1000,
        wave_directions=60, schemes=("quintic-box-spline", "barycentric", "cc-cubic-bspline",
                                     "cc-trilinear"))
    results = iso.measure(settings, log=lambda *_: None)
    out = tmp_path_factory.mktemp("isotropic")
    return results, out, iso.write_report(results, str(out), command="test")


def test_tiny_run_rows_and_theory(tiny):
    results, _, _ = tiny
    labels = [v.label for v in results.variants]
    assert "quintic-box-spline:quasi-interpolation" in labels and "cc-trilinear" in labels
    # every |k|h and Marschner-Lobb: CC variants on CC, BCC variants on both BCC volumes
    n_bcc = sum(v.is_bcc for v in results.variants)
    assert len(results.rms) == (len(results.settings.kh) + 1) * (len(labels) + n_bcc)
    for (kh, key, label), rms in results.rms.items():
        assert math.isfinite(rms) and 0 < rms < 1.0, (key, label)
        variant = [v for v in results.variants if v.label == label][0]
        assert variant.is_bcc == (key != "cc")
        if kh == iso.MARSCHNER_LOBB_KEY:
            continue
        assert results.truth_rms[kh] == pytest.approx(1.0, abs=0.2)
        theory = iso.theory_of(variant)
        if theory is not None:
            lattice, dims = [(l, d) for k, l, d in results.settings.lattices.volumes()
                             if k == key][0]
            predicted = iso.predicted_isotropic_rms(
                theory[0], theory[1], kh / results.settings.lattices.h,
                harness.lattice_constant(lattice, dims), results.settings.wave_directions)
            assert rms == pytest.approx(predicted, rel=0.1), (key, label)
    assert set(results.seconds_per_point) == set(labels)
    assert all(s > 0 for s in results.seconds_per_point.values())


def test_tiny_run_targets_and_files(tiny):
    results, out, written = tiny
    rows = iso.summary_rows(results)
    assert len(rows) == 2 and all(r[2] in ("PASS", "MISS") for r in rows)
    assert "cc-cubic-bspline" in rows[1][1]
    assert set(written) == {"isotropic.md", "isotropic.json", "isotropic_speed_vs_error.png",
                            "isotropic_directions.png"}
    text = (out / "isotropic.md").read_text()
    for heading in ("## Frontier at equal sample count", "## Theory", "## Error per direction"):
        assert heading in text
    content = json.loads((out / "isotropic.json").read_text())
    assert len(content["direction_rms"]) == len(results.direction_variants) >= 3
    assert all(len(v) == 3 for v in content["direction_rms"].values())


def test_bad_settings_and_cli(tmp_path, cli):
    with pytest.raises(harness.BenchmarkError, match="unknown scheme 'nope'"):
        iso.measure(iso.Settings.quick_settings(schemes=("nope",)), log=lambda *_: None)
    with pytest.raises(harness.BenchmarkError, match=r"\|k\| h must lie in \(0, pi\)"):
        iso.estimate_seconds(iso.Settings.quick_settings(kh=(4.0,)))
    status, stdout, err = cli("isotropic", "--quick", "--kh", "0.8", "--points", "2000",
                              "--plane-waves", "2", "--rounds", "1", "--directions", "20",
                              "--schemes", "barycentric", "cc-trilinear", "--out", tmp_path / "o")
    assert status == 0, err
    assert "| 0.80 | cc-trilinear |" in stdout and (tmp_path / "o" / "isotropic.md").is_file()
