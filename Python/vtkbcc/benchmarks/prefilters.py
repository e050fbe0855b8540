"""Prefilters of the spline schemes: their theory, the FIR fit and their setup cost.

``python3 -m vtkbcc prefilters [--quick]`` prints three tables:

1. Theory (exact Fourier error kernels of Blu and Unser, computed here with numpy from the
   kernels' Fourier transforms and alias sums, independently of the C++ code): the RMS error
   on isotropic band-limited plane waves (directions on a Fibonacci sphere) of the quintic box
   spline on BCC and the cubic B-spline on CC, interpolating and orthogonal projection, and
   of the 27-tap FIR approximation of the BCC projection, at equal sample count.
2. The FIR fit: the weights of ``BoxSplineProjectionFIR`` (Core/bccProjectionPrefilter.h) are
   the output of ``fit_projection_fir()``; the table shows the refit next to the weights in
   the C++ code and the symbol error.
3. Setup: the time of ``Initialize()`` (median of repetitions, all threads) of each
   prefilter on Marschner-Lobb volumes, and the peak memory it adds (measured in a child
   process: the resident high-water mark, reset just before; Linux), beside the scratch the
   method needs by construction.

It asserts nothing (tests assert correctness; Testing/Python/test_projection_prefilters.py
checks the measured errors of the schemes against the same theory).
"""
import dataclasses
import itertools
import json
import math
import os
import subprocess
import sys
import time

import numpy as np

from vtkbcc.benchmarks.harness import (
    Progress, all_threads, fibonacci_sphere, format_number, machine_summary, markdown_heading,
    markdown_table, publish, settings_json, write_outputs)
from vtkbcc.benchmarks.registry import Command

DATA_FILES = ()

COMMAND = Command(
    "prefilters", help="projection prefilters: theory, FIR fit, setup time and memory",
    description="The orthogonal-projection prefilters of the quintic box spline (BCC) and "
                "the cubic B-spline (CC): their RMS error on isotropic band-limited plane "
                "waves from the exact Fourier error kernels, the 27-tap FIR fit, and the "
                "time and peak memory of Initialize() for every prefilter. Writes "
                "prefilters.md and prefilters.json. No X display needed.",
    epilog="Example: python3 -m vtkbcc prefilters --quick --out prefilters-quick",
    quick="one small volume pair, one repetition, no memory measurement")

SUMMARY_TITLE = "Projection prefilters"
SUMMARY_TEXT = ("Theory of the orthogonal-projection prefilters (BCC quintic box spline, CC cubic "
                "B-spline) at equal sample count, the 27-tap FIR fit and the setup cost.")

#: (scheme name, label) of the prefilters whose setup is timed
SETUP_SCHEMES = (
    ("quintic-box-spline", "BCC box spline, interpolating (direct, float)"),
    ("quintic-box-spline-projection", "BCC box spline, exact projection (FFT)"),
    ("quintic-box-spline-projection-fir", "BCC box spline, direct + 27-tap FIR"),
    ("two-lattice-cubic-bspline", "BCC two-lattice cubic B-spline (direct, float)"),
    ("cc-cubic-bspline", "CC cubic B-spline, interpolating"),
    ("cc-cubic-bspline-projection", "CC cubic B-spline, projection (FFT per line)"),
)


@dataclasses.dataclass
class Settings:
    #: BCC dims (nx, ny, nz) paired with the CC dims of the same sample count
    pairs: tuple = (((45, 45, 90), (64, 64, 64)), ((64, 64, 128), (81, 81, 81)))
    frequencies: tuple = (0.6, 1.0, 1.4)   # |k| h, h the CC spacing at equal count
    directions: int = 400                  # Fibonacci sphere
    repetitions: int = 3
    memory: bool = True                    # peak memory in child processes
    #: the measured check: BCC and CC dims of about the same count, plane waves, points
    measured_dims: tuple = ((40, 40, 80), (50, 50, 50))
    waves: int = 200
    points: int = 20000

    @classmethod
    def quick_settings(cls):
        return cls(pairs=(((23, 23, 46), (32, 32, 32)),), directions=100, repetitions=1,
                   memory=False, measured_dims=((24, 24, 48), (30, 30, 30)), waves=50,
                   points=4000)


# ----------------------------------------------------------------------------
# Kernels in the Fourier domain (doubled lattice units on BCC, spacing 1 on CC)
DIAGONALS = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], float)


def _sinc(x):
    return np.sinc(x / np.pi)


def box_spline_hat(w):
    """Fourier transform of the quintic box spline with integral 1 (each diagonal twice)."""
    value = np.ones(w.shape[:-1])
    for xi in DIAGONALS:
        value = value * _sinc(w @ xi / 2) ** 2
    return value


def bcc_aliases(reach):
    """2 pi times the dual lattice of BCC (doubled units): pi n, n integer with an even sum."""
    return np.pi * np.array([n for n in itertools.product(range(-reach, reach + 1), repeat=3)
                             if sum(n) % 2 == 0], float)


def bcc_symbols(w, reach=6):
    """(M^, S, A) of the box spline at w: the transform, the sampled kernel's symbol and the
    sampled autocorrelation's symbol (alias sums; S in closed form, its alias sum converging
    slowly)."""
    m = box_spline_hat(w)
    a = sum(box_spline_hat(w + k) ** 2 for k in bcc_aliases(reach))
    c = np.cos(w)
    s = 0.4 + 0.4 * c[..., 0] * c[..., 1] * c[..., 2] + (np.cos(2 * w).sum(-1)) / 15.0
    return m, s, a


def cc_symbols(w):
    """(M^, S, A) of the tensor-product cubic B-spline (closed forms per axis)."""
    m = np.prod(_sinc(w / 2) ** 4, axis=-1)
    s = np.prod((4 + 2 * np.cos(w)) / 6, axis=-1)
    a = np.prod((2416 + 2382 * np.cos(w) + 240 * np.cos(2 * w) + 2 * np.cos(3 * w)) / 5040,
                axis=-1)
    return m, s, a


def plane_wave_errors(m, s, a, gain=None):
    """Mean-square errors of a unit plane wave: interpolation (coefficients 1/S), projection
    (M^/A) and, with ``gain`` (the filter applied to the interpolation coefficients), the
    interpolation followed by that filter."""
    interpolation = 1 - 2 * m / s + a / s ** 2
    projection = 1 - m ** 2 / a
    if gain is None:
        return interpolation, projection
    alpha = gain / s
    return interpolation, projection, 1 - 2 * alpha * m + alpha ** 2 * a


def fold_into_zone(w):
    """w minus the nearest point of pi D3 (the BCC Brillouin zone's representative)."""
    n = np.round(w / np.pi)
    d = w / np.pi - n
    odd = (n.sum(-1) % 2) != 0
    worst = np.argmax(np.abs(d), -1)
    rows = np.nonzero(odd)[0]
    n[rows, worst[rows]] += np.where(d[rows, worst[rows]] >= 0, 1.0, -1.0)
    return w - np.pi * n


# ----------------------------------------------------------------------------
# The 27-tap FIR (sites (0,0,0), (1,1,1), (2,0,0), (2,2,0) and their symmetric images)
ORBITS = ((0, 0, 0), (1, 1, 1), (2, 0, 0), (2, 2, 0))
#: the weights in Core/bccProjectionPrefilter.h (Nearest and Second; the other two follow)
CXX_FIR = {"Nearest": -0.00975273, "Second": 0.00273555}
#: the fit's band: |k| h from 0.6 to 1.4 (equal count)
FIT_FREQUENCIES = tuple(np.round(np.arange(0.6, 1.41, 0.1), 2))
#: the ball on which the symbol error is stated: |w| <= 0.9 doubled units (|k| h <= 1.43)
FIT_RADIUS = 0.9


def fir_weights(nearest, second):
    """All four weights from the two free ones: symbol(0) = 1 and no second-order term."""
    third = -(nearest + second) / 4.0
    return {"Centre": 1.0 - 5.0 * nearest - 3.0 * second, "Nearest": nearest,
            "Second": second, "Third": third}


def fir_symbol(w, weights):
    c = np.cos(w)
    c2 = np.cos(2 * w)
    return (weights["Centre"] + 8 * weights["Nearest"] * c[..., 0] * c[..., 1] * c[..., 2]
            + 2 * weights["Second"] * c2.sum(-1)
            + 4 * weights["Third"] * (c2[..., 0] * c2[..., 1] + c2[..., 0] * c2[..., 2]
                                      + c2[..., 1] * c2[..., 2]))


def projection_on_interpolation(w):
    """R = S M^(zone) / A: the exact projection applied to the interpolation coefficients."""
    m, s, a = bcc_symbols(w)
    return s * box_spline_hat(fold_into_zone(w)) / a


def ball_samples(count, radius, seed=3):
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(count, 3))
    v /= np.linalg.norm(v, axis=1)[:, None]
    return v * (radius * rng.uniform(0, 1, count) ** (1 / 3))[:, None]


def fit_projection_fir(frequencies=FIT_FREQUENCIES, directions=400):
    """Least-squares fit of the two free FIR weights: the sum over the |k| h of
    ``frequencies`` (equal count) of the direction-averaged excess mean-square error the FIR
    adds to the exact projection, A / S^2 (FIR - R)^2, relative to that projection's mean-square
    error there; deterministic (Fibonacci directions)."""
    rows, rhs = [], []
    for kh in frequencies:
        w = fibonacci_sphere(directions) * kh / 4.0 ** (1.0 / 3.0)
        m, s, a = bcc_symbols(w)
        target = s * m / a      # inside the zone at these |w|
        scale = np.sqrt(a / s ** 2 / float(np.mean(1 - m ** 2 / a)) / directions)
        base = fir_symbol(w, fir_weights(0.0, 0.0))
        columns = [fir_symbol(w, fir_weights(1.0, 0.0)) - base,
                   fir_symbol(w, fir_weights(0.0, 1.0)) - base]
        rows.append(np.stack(columns, -1) * scale[:, None])
        rhs.append((target - base) * scale)
    (nearest, second), *_ = np.linalg.lstsq(np.concatenate(rows), np.concatenate(rhs),
                                            rcond=None)
    return fir_weights(float(nearest), float(second))


def fir_symbol_error(weights, radius=FIT_RADIUS, count=4000):
    """Max |FIR - R| on the ball |w| <= radius and over the whole zone."""
    w = ball_samples(count, radius, seed=9)
    ball = float(np.max(np.abs(fir_symbol(w, weights) - projection_on_interpolation(w))))
    rng = np.random.default_rng(4)
    z = fold_into_zone(rng.uniform(-np.pi, np.pi, (count, 3)))
    zone = float(np.max(np.abs(fir_symbol(z, weights) - projection_on_interpolation(z))))
    return ball, zone


def theory_rows(settings, weights):
    directions = fibonacci_sphere(settings.directions)
    bcc_spacing = 4.0 ** (1.0 / 3.0)   # CC spacing (doubled BCC units) of the same count
    rows = []
    for kh in settings.frequencies:
        wb = directions * kh / bcc_spacing
        m, s, a = bcc_symbols(wb)
        b_int, b_proj, b_fir = plane_wave_errors(m, s, a, fir_symbol(wb, weights))
        c_int, c_proj = plane_wave_errors(*cc_symbols(directions * kh))
        r = lambda x, y: math.sqrt(float(np.mean(x)) / float(np.mean(y)))
        rows.append({"kh": kh, "bcc_int": math.sqrt(float(np.mean(b_int))),
                     "bcc_proj": math.sqrt(float(np.mean(b_proj))),
                     "bcc_fir": math.sqrt(float(np.mean(b_fir))),
                     "cc_int": math.sqrt(float(np.mean(c_int))),
                     "cc_proj": math.sqrt(float(np.mean(c_proj))),
                     "bcc_over_cc_int": r(b_int, c_int), "bcc_over_cc_proj": r(b_proj, c_proj),
                     "fir_over_proj": r(b_fir, b_proj), "bcc_fir_over_cc_proj": r(b_fir, c_proj),
                     "bcc_proj_over_int": r(b_proj, b_int), "cc_proj_over_int": r(c_proj, c_int)})
    return rows


# ----------------------------------------------------------------------------
# Measured: the schemes on an isotropic sum of plane waves in a finite volume
MEASURED_SCHEMES = ("quintic-box-spline", "quintic-box-spline-projection",
                    "quintic-box-spline-projection-fir", "cc-cubic-bspline",
                    "cc-cubic-bspline-projection")


def _volume_from_values(positions, dims, spacing, values, bcc):
    import vtk
    import vtkbcc
    from vtk.util import numpy_support

    volume = vtkbcc.vtkBCCImageData() if bcc else vtk.vtkImageData()
    volume.SetDimensions(*dims)
    volume.SetSpacing(*spacing)
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values(positions)), deep=1)
    array.SetName("f")
    volume.GetPointData().SetScalars(array)
    return volume


def _lattice_positions(dims, spacing, bcc):
    k, j, i = np.meshgrid(np.arange(dims[2]), np.arange(dims[1]), np.arange(dims[0]),
                          indexing="ij")
    p = (k % 2) / 2.0 if bcc else 0.0
    return np.stack([(i + p) * spacing[0], (j + p) * spacing[1], k * spacing[2]],
                    -1).reshape(-1, 3)


def _evaluate(interpolator, xyz):
    import vtk
    from vtk.util import numpy_support

    points = vtk.vtkPoints()
    points.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(xyz), deep=1))
    values = vtk.vtkDoubleArray()
    interpolator.EvaluatePoints(points, values)
    return numpy_support.vtk_to_numpy(values).copy()


def measure_isotropic(settings):
    """Relative RMS errors of MEASURED_SCHEMES on a sum of ``waves`` plane waves (Fibonacci
    directions, random phases) at each |k| h, BCC (T = 2^(1/3) h, the same density) and CC
    (spacing h = 1), at random points at least 6 h from the faces; and, at the lowest |k| h,
    the BCC errors by distance to the faces (the boundary extension's reach)."""
    import vtkbcc

    bcc_dims, cc_dims = settings.measured_dims
    h, T = 1.0, 2.0 ** (1.0 / 3.0)
    bcc_spacing, cc_spacing = (T, T, T / 2.0), (h, h, h)
    bcc_extent = np.array([(bcc_dims[0] - 0.5) * T, (bcc_dims[1] - 0.5) * T,
                           (bcc_dims[2] - 1) * T / 2.0])
    cc_extent = np.array([(d - 1) * h for d in cc_dims], float)
    rng = np.random.default_rng(1)
    directions = fibonacci_sphere(settings.waves)
    phases = rng.uniform(0, 2 * np.pi, settings.waves)
    margin = 6.0 * h
    points = rng.uniform(margin, np.minimum(bcc_extent, cc_extent) - margin,
                         (settings.points, 3))
    shell_points = rng.uniform(0, bcc_extent, (3 * settings.points, 3))
    distance = np.min(np.minimum(shell_points, bcc_extent - shell_points), axis=1) / T
    shells = ((0, 2), (2, 4), (4, 7), (7, 10), (10, 15))
    rows, by_distance = [], {}
    for kh in settings.frequencies:
        k = directions * kh / h

        def field(x):
            return np.cos(x @ k.T + phases).sum(-1)

        volumes = {True: _volume_from_values(_lattice_positions(bcc_dims, bcc_spacing, True),
                                             bcc_dims, bcc_spacing, field, True),
                   False: _volume_from_values(_lattice_positions(cc_dims, cc_spacing, False),
                                              cc_dims, cc_spacing, field, False)}
        truth = field(points)
        norm = math.sqrt(float(np.mean(truth ** 2)))
        row = {"kh": kh}
        for name in MEASURED_SCHEMES:
            interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName(name)
            bcc = not name.startswith("cc-")
            interpolator.Initialize(volumes[bcc])
            error = _evaluate(interpolator, points) - truth
            row[name] = math.sqrt(float(np.mean(error ** 2))) / norm
            if bcc and kh == min(settings.frequencies):
                shell_error = _evaluate(interpolator, shell_points) - field(shell_points)
                by_distance[name] = [
                    math.sqrt(float(np.mean(shell_error[(distance >= a) & (distance < b)] ** 2)))
                    / norm for a, b in shells]
        rows.append(row)
    return {"rows": rows, "shells": shells, "by_distance": by_distance,
            "bcc_dims": list(bcc_dims), "cc_dims": list(cc_dims)}


# ----------------------------------------------------------------------------
# Setup time and memory
_CHILD = r"""
import json, sys
import vtkbcc
from vtkbcc.benchmarks.harness import sample_field

def high_water_kib():
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("VmHWM:"))

name, lattice, dims = sys.argv[1], sys.argv[2], tuple(int(v) for v in sys.argv[3:6])
volume, _ = sample_field(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB, lattice, dims)
interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName(name)
with open("/proc/self/clear_refs", "w") as clear:
    clear.write("5")   # reset the peak to the current resident size (Linux)
before = high_water_kib()
interpolator.Initialize(volume)
print(json.dumps({"peak_kib": high_water_kib() - before}))
"""


def scratch_bytes(name, dims):
    """The scratch a prefilter needs by construction (bytes), beyond the coefficients."""
    n = dims[0] * dims[1] * dims[2]
    if name == "quintic-box-spline-projection":
        return 2 * 16 * (2 * dims[0] - 1) * (2 * dims[1] - 1) * (dims[2] - 1)
    if name == "quintic-box-spline-projection-fir":
        return 2 * 8 * n   # the double solve in place and the FIR's copy
    if name in ("quintic-box-spline", "two-lattice-cubic-bspline"):
        return 4 * n       # the float solve in place (per-thread lines aside)
    return 8 * max(dims) * 4   # per-thread line buffers


def measure_setup(name, volume, repetitions):
    import vtkbcc

    times = []
    for _ in range(repetitions):
        interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName(name)
        start = time.perf_counter()
        interpolator.Initialize(volume)
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def child_peak_kib(name, lattice, dims):
    env = dict(os.environ)
    package_root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env["PYTHONPATH"] = os.pathsep.join(p for p in (package_root, env.get("PYTHONPATH")) if p)
    try:
        out = subprocess.run([sys.executable, "-c", _CHILD, name, lattice]
                             + [str(d) for d in dims],
                             capture_output=True, text=True, env=env, timeout=600)
    except (OSError, subprocess.TimeoutExpired):
        return None
    if out.returncode != 0:
        return None
    return json.loads(out.stdout.strip().splitlines()[-1])["peak_kib"]


def estimate_seconds(settings):
    per_pair = 0.0
    for bcc_dims, _ in settings.pairs:
        n = bcc_dims[0] * bcc_dims[1] * bcc_dims[2]
        per_pair += n / 2e5 * (2.0 * settings.repetitions + (8.0 if settings.memory else 0.0))
    return 8.0 + settings.points / 1000.0 + per_pair


def measure(settings, log=print):
    import vtkbcc
    from vtkbcc.benchmarks.harness import sample_field

    progress = Progress("prefilters", estimate_seconds(settings), log).start()
    weights = fit_projection_fir()
    cxx = fir_weights(CXX_FIR["Nearest"], CXX_FIR["Second"])
    ball, zone = fir_symbol_error(cxx)
    theory = theory_rows(settings, cxx)
    progress.step("theory and FIR fit", 8.0)
    measured = measure_isotropic(settings)
    progress.step("isotropic field, measured", settings.points / 1000.0)
    setup = []
    for bcc_dims, cc_dims in settings.pairs:
        volumes = {
            "bcc": sample_field(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB, "bcc", bcc_dims)[0],
            "cc": sample_field(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB, "cc", cc_dims)[0]}
        for name, label in SETUP_SCHEMES:
            lattice = "cc" if name.startswith("cc-") else "bcc"
            dims = cc_dims if lattice == "cc" else bcc_dims
            seconds = measure_setup(name, volumes[lattice], settings.repetitions)
            peak = child_peak_kib(name, lattice, dims) if settings.memory else None
            setup.append({"scheme": name, "label": label, "dims": list(dims),
                          "samples": dims[0] * dims[1] * dims[2], "seconds": seconds,
                          "peak_mib": None if peak is None else peak / 1024.0,
                          "scratch_mib": scratch_bytes(name, dims) / 2.0 ** 20})
        n = bcc_dims[0] * bcc_dims[1] * bcc_dims[2]
        progress.step("setup at %s / %s" % ("x".join(map(str, bcc_dims)),
                                            "x".join(map(str, cc_dims))),
                      n / 2e5 * (2.0 * settings.repetitions + (8.0 if settings.memory else 0.0)))
    progress.done()
    return {"settings": settings_json(settings), "machine": machine_summary(),
            "threads": all_threads(), "theory": theory, "fir_fit": weights, "fir_cxx": cxx,
            "fir_error_ball": ball, "fir_error_zone": zone, "fit_radius": FIT_RADIUS,
            "measured": measured, "setup": setup}


def markdown_report(results, command=None):
    text = markdown_heading("Projection prefilters", command)
    text += ["Machine: %s (%d threads)." % (results["machine"], results["threads"]), "",
             "## Theory: RMS error on isotropic band-limited plane waves, equal sample count", "",
             "Exact Fourier error kernels (Blu and Unser 1999) of the quintic box spline on BCC "
             "and the cubic B-spline on CC, averaged over %d directions of a Fibonacci sphere; "
             "h is the CC spacing." % results["settings"]["directions"], ""]
    lines = [[format_number(r["kh"], 2), format_number(r["bcc_int"]), format_number(r["bcc_proj"]),
              format_number(r["bcc_fir"]), format_number(r["cc_int"]), format_number(r["cc_proj"]),
              format_number(r["bcc_over_cc_int"], 3), format_number(r["bcc_over_cc_proj"], 3),
              format_number(r["bcc_fir_over_cc_proj"], 3), format_number(r["fir_over_proj"], 3),
              format_number(r["bcc_proj_over_int"], 3), format_number(r["cc_proj_over_int"], 3)]
             for r in results["theory"]]
    text += [markdown_table(["\\|k\\| h", "BCC interp.", "BCC proj.", "BCC FIR", "CC interp.",
                            "CC proj.", "BCC/CC interp.", "BCC/CC proj.", "BCC FIR / CC proj.",
                            "FIR / proj.", "BCC proj./interp.", "CC proj./interp."], lines)]
    measured = results["measured"]
    text += ["", "## Measured: a sum of %d plane waves in a finite volume" % results["settings"]["waves"],
             "", "Relative RMS error of the schemes on BCC %s (T = 2^(1/3) h) and CC %s (h) at random "
             "points at least 6 h from the faces; the theory's ratios above hold for the "
             "interpolating schemes, the FIR and the CC projection. The exact BCC projection's "
             "symbol has a kink on the Brillouin-zone boundary, so the mirror extension's kink at "
             "the faces reaches far into the volume (second table, by distance to the nearest "
             "face in units of T, at the lowest |k| h)."
             % ("x".join(map(str, measured["bcc_dims"])), "x".join(map(str, measured["cc_dims"]))),
             ""]
    text += [markdown_table(["\\|k\\| h"] + list(MEASURED_SCHEMES)
                            + ["BCC/CC interp.", "BCC/CC proj.", "BCC FIR / CC proj."],
                            [[format_number(r["kh"], 2)]
                             + [format_number(r[n]) for n in MEASURED_SCHEMES]
                             + [format_number(r["quintic-box-spline"] / r["cc-cubic-bspline"], 3),
                                format_number(r["quintic-box-spline-projection"]
                                              / r["cc-cubic-bspline-projection"], 3),
                                format_number(r["quintic-box-spline-projection-fir"]
                                              / r["cc-cubic-bspline-projection"], 3)]
                             for r in measured["rows"]])]
    text += ["", markdown_table(["scheme"] + ["%g-%g T" % tuple(s) for s in measured["shells"]],
                                [[n] + [format_number(v) for v in values]
                                 for n, values in measured["by_distance"].items()])]
    fit, cxx = results["fir_fit"], results["fir_cxx"]
    text += ["", "## The 27-tap FIR approximation of the BCC projection", "",
             "Applied to the interpolation coefficients; fitted to the exact filter on isotropic "
             "plane waves at |k| h = 0.6, 0.7, ..., 1.4 (equal count), with symbol(0) = 1 and no "
             "second-order term imposed (fit_projection_fir).", ""]
    text += [markdown_table(["weight", "refit", "in the C++ code"],
                           [[k, "%.7g" % fit[k], "%.7g" % cxx[k]]
                            for k in ("Centre", "Nearest", "Second", "Third")])]
    text += ["", "Symbol error of the C++ weights: max %.3g on |w| <= %g, %.3g over the whole "
             "Brillouin zone (frequencies near the Nyquist limit are not projected)."
             % (results["fir_error_ball"], results["fit_radius"], results["fir_error_zone"]), "",
             "## Setup: Initialize() on Marschner-Lobb", "",
             "Median of %d runs, %d threads; peak memory added by Initialize() in a child process "
             "(resident high-water mark, reset before; MiB; '-' when not measured; it includes "
             "the coefficients kept) beside the scratch the method needs by construction." % (results["settings"]["repetitions"], results["threads"]), ""]
    text += [markdown_table(["prefilter", "scheme", "dims", "samples", "setup (s)",
                            "us / sample", "peak (MiB)", "scratch (MiB)"],
                           [[r["label"], r["scheme"], "x".join(map(str, r["dims"])),
                             str(r["samples"]), format_number(r["seconds"], 3),
                             format_number(1e6 * r["seconds"] / r["samples"], 3),
                             format_number(r["peak_mib"], 3), format_number(r["scratch_mib"], 3)]
                            for r in results["setup"]])]
    return "\n".join(text)


def write_report(results, out, command=None):
    return write_outputs(out, ("prefilters.md", markdown_report(results, command)),
                         ("prefilters.json", results))


def summary_rows(results):
    rows = []
    for r in results["theory"]:
        rows.append(("BCC/CC RMS with projection on both, |k|h = %g (theory 0.74-0.79)" % r["kh"],
                     format_number(r["bcc_over_cc_proj"], 3), "theory"))
    return rows


def run(settings, out, log=print, command=None):
    results = measure(settings, log)
    return publish(results, out, write_report, markdown_report, log, command)


if __name__ == "__main__":
    weights = fit_projection_fir()
    print(json.dumps(weights, indent=1))
    print("symbol error (ball, zone):", fir_symbol_error(weights))
