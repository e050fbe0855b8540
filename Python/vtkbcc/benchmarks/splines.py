"""The two-lattice cubic B-spline beside the quintic box spline: faces, waves, ringing, cubic
precision (``python3 -m vtkbcc splines``; a benchmark, not a test).

The prefiltered BCC splines compared, with barycentric (no prefilter, never rings) and the
interpolating CC cubic B-spline of about the same sample count as references:

1. Faces: Marschner-Lobb (f_M = 6, alpha = 0.25) on BCC 33x33x66 (and CC 42^3, 1.03x the
   samples) filling [-1, 1]^3, RMS error at random points of the whole box, split by the distance
   to the nearest face (within FACE_MARGIN lattice constants T, beyond): the boundary extension
   of the prefilters decides the first column.
2. Waves: vtkBCCAnalyticField ISOTROPIC_WAVES (plane waves of directions spread over the sphere,
   random phases, RMS 1) at |k| T = 0.6, 1.2, 2.0 rad per T on the same lattices, at points beyond
   FACE_MARGIN T and beyond DEEP_MARGIN T from the faces; the two-lattice / quintic RMS ratio.
3. Ringing on real data: the CT head and MNI152 (../shared/data/volumes, when present) and Fuel
   (Testing/Data), resampled to BCC as harness.data_volumes does (trilinear): the under- and
   overshoot beyond the samples' range at random points, in % of the range (the CC cubic
   B-spline on the Cartesian original beside).
4. Cubic precision: a cubic polynomial sampled on the same lattices; the maximum error beyond
   FACE_MARGIN and DEEP_MARGIN T from the faces, relative to the polynomial's maximum (the
   interpolating cubic B-splines reproduce cubics: Csebfalvi, "An evaluation of prefiltered
   B-spline reconstruction for quasi-interpolation on the body-centered cubic lattice", IEEE
   TVCG 16(3), 2010; the quintic box spline has approximation order 4, Entezari et al., TVCG
   14(2), 2008).

5. Regularisation (theory, nothing measured): the exact Fourier error kernels of the
   interpolating CC cubic B-spline on spacing h and of the two-lattice spline on the equivalent
   BCC lattice (T = sqrt(2) h, 0.707x the samples) solved with lambda R (the alias sums over the
   dual lattices, bccReconstructionTwoLattice.h), averaged over isotropic directions: the RMS
   ratio per lambda and |k| h, how the default lambda was chosen.

The spline targets are printed as rows: faces error no worse than the quintic's; CT
undershoot within 2x the quintic's; the set-up time (<= 2x the quintic's) and peak bytes per
sample (<= 16) come from the memory benchmark's snapshot (``python3 -m vtkbcc memory``,
memory.json), which measures them in fresh processes: they are read, not measured again.

Outputs: splines.md, splines.json, splines_faces.png (RMS against the distance to the faces).
"""
import dataclasses
import json
import math
import os
import time
from dataclasses import dataclass, field as dataclass_field

import numpy as np

from . import harness
from .harness import format_number, markdown_table
from .registry import Command, option, positive_int, positive_float

SUMMARY_TITLE = "Two-lattice cubic B-spline beside the quintic box spline"
SUMMARY_TEXT = ("Faces, waves, ringing on CT and cubic precision of the prefiltered BCC splines "
                "(`python3 -m vtkbcc splines`).")

COMMAND = Command(
    "splines", help="two-lattice cubic B-spline vs quintic box spline: faces, waves, ringing",
    description="The two-lattice cubic B-spline beside the quintic box spline (barycentric and "
                "the CC cubic B-spline as references, about equal sample counts): Marschner-Lobb "
                "RMS near the faces and inside, isotropic plane waves at several |k| T, under- "
                "and overshoot on CT/MRI volumes, cubic precision, and the spline targets "
                "(set-up time and bytes per sample read from the memory benchmark's "
                "memory.json). Writes splines.md, splines.json and splines_faces.png.",
    epilog="Example: python3 -m vtkbcc splines --quick --volumes ../shared/data/volumes",
    quick="4000 points, 20 wave directions, 10^4 points per volume, CT head and Fuel",
    data="folder with fuel_64x64x64_uint8.nhdr (default $BCC_DATA_DIR or a Testing/Data found "
         "near the package)")

#: (scheme, lattice, label); the first two are compared, the others are references
SCHEMES = (
    ("quintic-box-spline", "bcc", "quintic box spline"),
    ("two-lattice-cubic-bspline", "bcc", "two-lattice cubic B-spline"),
    ("barycentric", "bcc", "barycentric (reference)"),
    ("cc-cubic-bspline", "cc", "CC cubic B-spline (reference)"),
)
QUINTIC, TWO_LATTICE = "quintic-box-spline", "two-lattice-cubic-bspline"
#: the faces' region: points closer than this many T to a face of the box
FACE_MARGIN = 5.0
#: the deep interior: points beyond this many T (the waves and cubic tables show both margins)
DEEP_MARGIN = 10.0
#: distance bins (in T) of the figure and of the json
DISTANCE_BINS = ((0, 1), (1, 2), (2, 3), (3, 5), (5, 8), (8, 100))
#: (key, label, folder: "shared" or "data", file, shrink) as in the shading benchmark
VOLUMES = (
    ("ct-head", "CT head 64x64x93 (int16)", "shared", "headsq_quarter_64x64x93_int16.nhdr", 1),
    ("mni152", "MNI152 brain 197x233x189 (shrunk 2x)", "shared",
     "mni152_t1_197x233x189_uint8.nhdr", 2),
    ("fuel", "Fuel 64^3 (uint8)", "data", "fuel_64x64x64_uint8.nhdr", 1),
)
VOLUME_KEYS = tuple(v[0] for v in VOLUMES)
DATA_FILES = tuple(v[3] for v in VOLUMES if v[2] == "data")
#: vtkBCCAnalyticField::FieldTypes (no VTK needed to load this module)
MARSCHNER_LOBB, LINEAR, ISOTROPIC_WAVES = 0, 4, 6
#: the regularisation table's lambdas (the interpolator's default is REGULARISATION_DEFAULT)
#: and |k| h (h the CC spacing; the BCC lattice is the equivalent T = sqrt(2) h)
REGULARISATIONS = (0.0, 0.003, 0.01, 0.03, 0.1, 0.3)
REGULARISATION_DEFAULT = 0.03
THEORY_KH = (0.6, 1.0, 1.4)
#: the memory benchmark's stage names of the two set-ups (memory.json "rows")
MEMORY_STAGES = {"spline-setup": QUINTIC, "two-lattice-setup": TWO_LATTICE}


@dataclass
class Settings:
    bcc_dims: tuple = (33, 33, 66)
    cc_dims: tuple = (42, 42, 42)
    points: int = option(20000, "random points of the faces and waves tables (default 20000)",
                         type=positive_int, metavar="N")
    wave_kt: tuple = option((0.6, 1.2, 2.0), "|k| T of the waves in rad per T (default 0.6 1.2 "
                            "2.0)", flag="--kt", nargs="+", type=positive_float, metavar="KT")
    wave_directions: int = option(100, "wave directions of the isotropic field (default 100)",
                                  flag="--directions", type=positive_int, metavar="N")
    volume_points: int = option(60000, "random points per CT/MRI volume (default 60000)",
                                type=positive_int, metavar="N")
    volumes: tuple = option(VOLUME_KEYS, "volumes among ct-head, mni152, fuel (default all; "
                            "--quick: ct-head fuel)", flag="--only", nargs="+", metavar="VOL")
    data_dir: str = None
    shared_dir: str = option(None, "folder with headsq_quarter_64x64x93_int16.nhdr and "
                             "mni152_t1_197x233x189_uint8.nhdr (e.g. ../shared/data/volumes); "
                             "each is skipped with a message when absent", flag="--volumes",
                             metavar="DIR")
    memory_json: str = option(None, "the memory benchmark's memory.json (default: "
                              "docs/benchmarks/memory.json of the source tree, when found)",
                              metavar="FILE")
    seed: int = 18
    quick: bool = False

    @classmethod
    def quick_settings(cls, **changes):
        quick = cls(points=4000, wave_directions=20, volume_points=10000,
                    volumes=("ct-head", "fuel"), quick=True)
        return dataclasses.replace(quick, **changes)


@dataclass
class Results:
    settings: Settings
    faces: dict = dataclass_field(default_factory=dict)    # scheme -> {faces, interior, bins}
    waves: dict = dataclass_field(default_factory=dict)    # (kT, scheme) -> (RMS, RMS deep)
    ringing: list = dataclass_field(default_factory=list)  # rows per volume and scheme
    cubic: dict = dataclass_field(default_factory=dict)    # scheme -> (rel. max error, deep)
    theory: dict = dataclass_field(default_factory=dict)   # (lambda, kh) -> RMS ratio
    memory: dict = None                                    # from memory.json, or None
    memory_source: str = None
    skipped: list = dataclass_field(default_factory=list)
    seconds: float = 0.0


# ----------------------------------------------------------------------------
# Measurements
def estimate_seconds(s):
    waves = len(s.wave_kt) * _wave_weight(s)
    return 1.0 + s.points * 1e-4 + waves + sum(_volume_weight(s, k) for k in s.volumes)


def _wave_weight(s):
    return 0.5 + s.points * s.wave_directions * 1e-6


def _volume_weight(s, key):
    return {"mni152": 6.0}.get(key, 1.0) * s.volume_points / 60000 + 0.5


def _volumes(s, field_type, bcc_dims, cc_dims, **parameters):
    return {lattice: harness.sample_field(field_type, lattice, dims, **parameters)
            for lattice, dims in (("bcc", bcc_dims), ("cc", cc_dims))}


def _face_distance(xyz, T):
    """Distance (in T) of each point to the nearest face of [-1, 1]^3."""
    return np.min(1.0 - np.abs(xyz), axis=1) / T


def _rms(error):
    return float(np.sqrt(np.mean(error ** 2))) if error.size else math.nan


def measure_faces(s, rng):
    volumes = _volumes(s, MARSCHNER_LOBB, s.bcc_dims, s.cc_dims)
    T = harness.lattice_constant("bcc", s.bcc_dims)
    xyz = rng.uniform(-1.0, 1.0, (s.points, 3))
    truth = harness.analytic_values(volumes["bcc"][1], xyz)
    distance = _face_distance(xyz, T)
    out = {}
    for scheme, lattice, _ in SCHEMES:
        error = harness.evaluate(harness.new_interpolator(scheme, volumes[lattice][0]), xyz) - truth
        out[scheme] = {"faces": _rms(error[distance < FACE_MARGIN]),
                       "interior": _rms(error[distance >= FACE_MARGIN]), "all": _rms(error),
                       "bins": [_rms(error[(distance >= a) & (distance < b)])
                                for a, b in DISTANCE_BINS]}
    return out


def _inner_points(s, rng, count):
    """(points beyond FACE_MARGIN T from the faces, mask of those beyond DEEP_MARGIN T)."""
    T = harness.lattice_constant("bcc", s.bcc_dims)
    inner = 1.0 - FACE_MARGIN * T
    xyz = rng.uniform(-inner, inner, (count, 3))
    return xyz, _face_distance(xyz, T) >= DEEP_MARGIN


def measure_waves(s, rng):
    """{(kT, scheme): (RMS beyond FACE_MARGIN T, RMS beyond DEEP_MARGIN T)}."""
    T = harness.lattice_constant("bcc", s.bcc_dims)
    xyz, deep = _inner_points(s, rng, s.points)
    out = {}
    for kt in s.wave_kt:
        volumes = _volumes(s, ISOTROPIC_WAVES, s.bcc_dims, s.cc_dims, WaveNumber=kt / T,
                           NumberOfWaveDirections=s.wave_directions, WaveSeed=1)
        truth = harness.analytic_values(volumes["bcc"][1], xyz)
        for scheme, lattice, _ in SCHEMES:
            interpolator = harness.new_interpolator(scheme, volumes[lattice][0])
            error = harness.evaluate(interpolator, xyz) - truth
            out[(kt, scheme)] = (_rms(error), _rms(error[deep]))
    return out


def _volume_path(s, key):
    _, label, folder, filename, shrink = next(v for v in VOLUMES if v[0] == key)
    base = s.shared_dir if folder == "shared" else s.data_dir
    path = os.path.join(base, filename) if base else None
    return label, path if path and os.path.isfile(path) else None, base, filename, shrink


def _scalars(volume):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    return vtk_to_numpy(volume.GetPointData().GetScalars()).astype(float)


#: how far below the samples' range a value must lie to count as "below" it, as a fraction of the
#: range: above the round-off of the float coefficient solves, far below one 8-bit step (1/255)
BELOW_MARGIN = 1e-4


def measure_ringing(s, key, rng):
    """Rows {volume, scheme, under, over (% of range), dims} of one CT/MRI volume."""
    label, path, base, filename, shrink = _volume_path(s, key)
    cc, bcc = harness.data_volumes(base, filename, shrink)
    b_bcc, b_cc = np.array(bcc.GetBounds()), np.array(cc.GetBounds())
    low, high = np.maximum(b_bcc[0::2], b_cc[0::2]), np.minimum(b_bcc[1::2], b_cc[1::2])
    xyz = rng.uniform(low, high, (s.volume_points, 3))
    rows = []
    for scheme, lattice, _ in SCHEMES:
        volume = bcc if lattice == "bcc" else cc
        samples = _scalars(volume)
        lo, hi = samples.min(), samples.max()
        values = harness.evaluate(harness.new_interpolator(scheme, volume), xyz)
        rows.append({"volume": key, "label": label, "scheme": scheme,
                     "dims": list(volume.GetDimensions()),
                     "under": 100.0 * max(0.0, lo - values.min()) / (hi - lo),
                     "over": 100.0 * max(0.0, values.max() - hi) / (hi - lo),
                     "below": 100.0 * float(np.mean(values < lo - BELOW_MARGIN * (hi - lo)))})
    return rows


def cubic(xyz):
    x, y, z = np.asarray(xyz).T
    return 0.5 * x ** 3 - x * y * z + 0.8 * y ** 2 * z - 0.6 * z ** 3 + 0.3 * x * y - 0.2 * z + 0.1


def measure_cubic(s, rng):
    from vtkmodules.util.numpy_support import numpy_to_vtk

    """{scheme: (relative max error beyond FACE_MARGIN T, beyond DEEP_MARGIN T)}."""
    out = {}
    xyz, deep = _inner_points(s, rng, s.points)
    truth = cubic(xyz)
    volumes = _volumes(s, LINEAR, s.bcc_dims, s.cc_dims)
    for lattice, (volume, _) in volumes.items():
        array = numpy_to_vtk(cubic(harness.lattice_positions(volume)), deep=True)
        array.SetName("cubic")
        volume.GetPointData().SetScalars(array)
    for scheme, lattice, _ in SCHEMES:
        values = harness.evaluate(harness.new_interpolator(scheme, volumes[lattice][0]), xyz)
        error = np.abs(values - truth)
        out[scheme] = (float(np.max(error) / np.max(np.abs(truth))),
                       float(np.max(error[deep]) / np.max(np.abs(truth[deep]))))
    return out


# Exact Fourier error kernels: the mean squared relative error of a prefiltered spline at
# frequency xi is |1 - c_0|^2 + sum_{nu != 0} |c_nu|^2, c_nu the spline's response to xi at
# the alias xi + nu of the dual lattice (Z^3 scaled for CC, FCC for BCC).
_ALIASES = np.array(np.meshgrid(*[np.arange(-4, 5)] * 3, indexing="ij")).reshape(3, -1).T
_FCC_ALIASES = _ALIASES[(_ALIASES.sum(1) % 2) == 0]


def _sinc(u):
    return np.sinc(u / np.pi)


def _kernel_error(phis, denominator, zero):
    coefficients = phis / denominator[:, None]
    return np.abs(1 - coefficients[:, zero][:, 0]) ** 2 + np.sum(coefficients[:, ~zero] ** 2,
                                                                    axis=1)


def theory_cc(xi, h):
    """Mean squared relative error of the interpolating CC cubic B-spline at frequencies xi."""
    phis = np.prod(_sinc((xi[:, None, :] + 2 * np.pi / h * _ALIASES[None]) * h / 2) ** 4, axis=2)
    return _kernel_error(phis, np.prod(2 / 3 + np.cos(xi * h) / 3, axis=1),
                         np.all(_ALIASES == 0, axis=1))


def theory_two_lattice(xi, T, lam):
    """The same for the two-lattice spline solved with lam R, R = ((I - M) / 2)^4
    (bccReconstructionTwoLattice.h)."""
    phis = 2.0 * np.prod(_sinc((xi[:, None, :] + 2 * np.pi / T * _FCC_ALIASES[None]) * T / 2)
                         ** 4, axis=2)
    r = ((1 - np.prod(np.cos(xi * T / 2), axis=1)) / 2) ** 4
    return _kernel_error(phis, phis.sum(1) + lam * r, np.all(_FCC_ALIASES == 0, axis=1))


def regularisation_theory(directions=300):
    """(lambda, kh) -> RMS of the two-lattice spline at T = sqrt(2) h over the CC cubic
    B-spline's at h, both from their exact error kernels, averaged over directions."""
    h, T = 1.0, math.sqrt(2.0)
    unit = harness.fibonacci_sphere(directions)
    ratios = {}
    for kh in THEORY_KH:
        cc = math.sqrt(theory_cc(unit * kh / h, h).mean())
        for lam in REGULARISATIONS:
            ratios[(lam, kh)] = math.sqrt(theory_two_lattice(unit * kh / h, T, lam).mean()) / cc
    return ratios


def _default_memory_json():
    here = os.path.dirname(os.path.abspath(__file__))
    for _ in range(7):
        here = os.path.dirname(here)
        candidate = os.path.join(here, "docs", "benchmarks", "memory.json")
        if os.path.isfile(candidate):
            return candidate
    return None


def read_memory(path):
    """{scheme: {seconds, bytes_per_sample, samples}} of the two set-ups in memory.json."""
    with open(path, encoding="utf-8") as stream:
        content = json.load(stream)
    out = {}
    for row in content.get("rows", ()):
        scheme = MEMORY_STAGES.get(row.get("stage"))
        if scheme and row.get("bcc"):
            b = row["bcc"]
            out[scheme] = {"seconds": b["seconds"], "samples": b["samples"],
                           "bytes_per_sample": b["peak"] / b["samples"]}
    return out if len(out) == 2 else None


def measure(settings, log=print):
    s = settings
    unknown = [v for v in s.volumes if v not in VOLUME_KEYS]
    if unknown:
        raise harness.BenchmarkError("unknown volume %s (known: %s)"
                                     % (", ".join(unknown), ", ".join(VOLUME_KEYS)))
    started = time.perf_counter()
    results = Results(s)
    harness.set_threads(harness.all_threads())
    rng = np.random.default_rng(s.seed)
    progress = harness.Progress("splines benchmark", estimate_seconds(s), log).start()
    progress.step("Marschner-Lobb near the faces, %d points" % s.points, 1.0 + s.points * 1e-4)
    results.faces = measure_faces(s, rng)
    for kt in s.wave_kt:
        progress.step("isotropic waves |k|T = %g" % kt, _wave_weight(s))
        results.waves.update(measure_waves(dataclasses.replace(s, wave_kt=(kt,)), rng))
    for key in s.volumes:
        label, path, *_ = _volume_path(s, key)
        if path is None:
            results.skipped.append((label, "file not found (--data / --volumes folder)"))
            log("skipped %s: file not found" % label)
            continue
        progress.step("%s: under- and overshoot at %d points" % (label, s.volume_points),
                      _volume_weight(s, key))
        results.ringing += measure_ringing(s, key, rng)
    results.cubic = measure_cubic(s, rng)
    results.theory = regularisation_theory()
    path = s.memory_json or _default_memory_json()
    if path and os.path.isfile(path):
        results.memory, results.memory_source = read_memory(path), path
    if results.memory is None:
        results.skipped.append(("set-up targets", "no memory.json with both set-ups (run "
                                "python3 -m vtkbcc memory, or pass --memory-json)"))
    progress.done()
    results.seconds = time.perf_counter() - started
    return results


# ----------------------------------------------------------------------------
# Tables
LABELS = {scheme: label for scheme, _, label in SCHEMES}


def _verdict(ok):
    return "PASS" if ok else "MISS"


def summary_rows(results):
    """Issue 18's targets: (target, measured, PASS / MISS / n/a)."""
    rows = []
    f = results.faces
    if f:
        rows.append(("faces (< %g T) RMS of the two-lattice spline <= the quintic's"
                     % FACE_MARGIN, "%.3g vs %.3g" % (f[TWO_LATTICE]["faces"], f[QUINTIC]["faces"]),
                     _verdict(f[TWO_LATTICE]["faces"] <= f[QUINTIC]["faces"])))
    for key in dict.fromkeys(r["volume"] for r in results.ringing):
        by = {r["scheme"]: r for r in results.ringing if r["volume"] == key}
        q, t = by[QUINTIC]["under"], by[TWO_LATTICE]["under"]
        rows.append(("%s undershoot of the two-lattice spline <= 2x the quintic's" % key,
                     "%.2f%% vs %.2f%% of the range (%.2fx)" % (t, q, t / q if q else math.inf),
                     _verdict(t <= 2.0 * q)))
    m = results.memory
    if m:
        ratio = m[TWO_LATTICE]["seconds"] / m[QUINTIC]["seconds"]
        rows.append(("two-lattice set-up <= 2x the quintic's (memory benchmark, %d samples)"
                     % m[TWO_LATTICE]["samples"], "%.3g s vs %.3g s (%.2fx)" % (
                         m[TWO_LATTICE]["seconds"], m[QUINTIC]["seconds"], ratio),
                     _verdict(ratio <= 2.0)))
        bps = m[TWO_LATTICE]["bytes_per_sample"]
        rows.append(("two-lattice set-up peak <= 16 B/sample (memory benchmark)",
                     "%.3g B/sample" % bps, _verdict(bps <= 16.0)))
    else:
        rows.append(("two-lattice set-up time and B/sample", "no memory.json", "n/a"))
    if results.cubic:
        c = results.cubic[TWO_LATTICE][1]
        rows.append(("two-lattice cubic precision beyond %g T (relative max error < 1e-5)"
                     % DEEP_MARGIN, "%.2g" % c, _verdict(c < 1e-5)))
    return rows


def faces_table(results):
    lines = [[LABELS[scheme], format_number(r["faces"]), format_number(r["interior"]),
              format_number(r["all"]),
              format_number(r["faces"] / results.faces[QUINTIC]["faces"], 3)]
             for scheme, r in results.faces.items()]
    return markdown_table(["scheme", "RMS < %g T from a face" % FACE_MARGIN,
                           "RMS beyond %g T" % FACE_MARGIN, "RMS whole box",
                           "faces / quintic"], lines)


def waves_table(results):
    s = results.settings
    lines = []
    w = results.waves
    for scheme, _, label in SCHEMES:
        lines.append([label] + [format_number(w[(kt, scheme)][m]) for m in (0, 1)
                                for kt in s.wave_kt])
    lines.append(["two-lattice / quintic"] + [
        format_number(w[(kt, TWO_LATTICE)][m] / w[(kt, QUINTIC)][m], 3) for m in (0, 1)
        for kt in s.wave_kt])
    return markdown_table(["scheme"] + ["RMS kT=%g, > %g T" % (kt, margin)
                                        for margin in (FACE_MARGIN, DEEP_MARGIN)
                                        for kt in s.wave_kt], lines)


def ringing_table(results):
    lines = [[r["label"], LABELS[r["scheme"]], "x".join(map(str, r["dims"])), "%.3f" % r["under"],
              "%.3f" % r["over"], "%.3f" % r["below"]] for r in results.ringing]
    return markdown_table(["volume", "scheme", "dims", "undershoot (% of range)",
                           "overshoot (% of range)", "points below the range by > 0.01% of it (%)"], lines)


def cubic_table(results):
    return markdown_table(["scheme", "relative max error > %g T" % FACE_MARGIN,
                           "relative max error > %g T" % DEEP_MARGIN],
                          [[LABELS[k], "%.3g" % v[0], "%.3g" % v[1]]
                           for k, v in results.cubic.items()])


def theory_table(results):
    lines = [["%g%s" % (lam, " (default)" if lam == REGULARISATION_DEFAULT else "")]
             + [format_number(results.theory[(lam, kh)], 3) for kh in THEORY_KH]
             for lam in REGULARISATIONS]
    return markdown_table(["lambda"] + ["\\|k\\|h = %g" % kh for kh in THEORY_KH], lines)


def markdown_report(results, command=None):
    s = results.settings
    T = harness.lattice_constant("bcc", s.bcc_dims)
    dims = lambda d: "x".join(map(str, d))  # noqa: E731
    text = harness.markdown_heading("Two-lattice cubic B-spline beside the quintic box spline",
                                    command)
    text += ["Machine: %s; load %.1f at the end; %.0f s in all. BCC %s (T = %.4f) and CC %s "
             "(%.3fx the samples) fill [-1, 1]^3; %d uniform random points (seed %d)." % (
                 harness.machine_summary(), os.getloadavg()[0], results.seconds, dims(s.bcc_dims),
                 T, dims(s.cc_dims), np.prod(s.cc_dims) / np.prod(s.bcc_dims), s.points, s.seed),
             "", "## Marschner-Lobb: near the faces and inside", "",
             "f_M = 6, alpha = 0.25 (range [0, 1]); points of the whole box split by the distance "
             "to the nearest face (splines_faces.png: per distance bin).", "",
             faces_table(results), "",
             "## Isotropic plane waves", "",
             "ISOTROPIC_WAVES, %d directions (RMS 1), |k| = (|k|T) / T, points beyond %g T from "
             "the faces and the subset beyond %g T (the boundary extension's error decays "
             "inwards; at low |k| it is most of what is left); the CC cubic B-spline at |k|h = "
             "%.3f |k|T." % (s.wave_directions, FACE_MARGIN, DEEP_MARGIN,
                             harness.lattice_constant("cc", s.cc_dims) / T),
             "", waves_table(results), ""]
    if results.ringing:
        text += ["## Ringing on CT and MRI", "",
                 "The Cartesian volume resampled to BCC (harness.data_volumes: trilinear), %d "
                 "random points in the box both cover; under- and overshoot beyond the samples' "
                 "own range (the CC row: the Cartesian original's)." % s.volume_points, "",
                 ringing_table(results), ""]
    text += ["## Cubic precision", "",
             "A cubic polynomial sampled on the same lattices; maximum error at the points of "
             "the waves' region, relative to the polynomial's maximum there.", "",
             cubic_table(results), ""]
    if results.theory:
        text += ["## Regularisation (theory)", "",
                 "Exact Fourier error kernels, %d isotropic directions: RMS of the two-lattice "
                 "spline on the equivalent BCC lattice (T = sqrt(2) h, 0.707x the samples) "
                 "solved with lambda R, over the interpolating CC cubic B-spline's on spacing h. "
                 "Smaller lambdas gain nothing; larger ones smooth more." % 300, "",
                 theory_table(results), ""]
    text += ["## Targets (benchmark, not tests)", "",
             markdown_table(["target", "measured", "result"], summary_rows(results)), ""]
    if results.memory_source:
        text += ["Set-up rows: read from %s (`python3 -m vtkbcc memory`, fresh processes)."
                 % os.path.basename(results.memory_source), ""]
    text += ["Skipped %s: %s." % (what, why) for what, why in results.skipped]
    return "\n".join(text) + "\n"


def faces_plot(results, path):
    if not results.faces:
        return False
    plt = harness.pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4.2), constrained_layout=True)
    centres = [0.5 * (a + min(b, 10)) for a, b in DISTANCE_BINS]
    for scheme, r in results.faces.items():
        ax.plot(centres, r["bins"], marker="o", label=LABELS[scheme])
    ax.axvline(FACE_MARGIN, color="grey", linestyle=":")
    ax.set_yscale("log")
    ax.set_xlabel("distance to the nearest face (T)")
    ax.set_ylabel("RMS error (Marschner-Lobb, range [0, 1])")
    ax.set_title("Marschner-Lobb BCC %s: error against the distance to the faces"
                 % "x".join(map(str, results.settings.bcc_dims)), fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def as_json(results):
    return harness.json_clean({
        "settings": harness.settings_json(results.settings), "machine": harness.machine_summary(),
        "faces": results.faces, "distance_bins": DISTANCE_BINS,
        "waves": [{"kT": kt, "scheme": scheme, "rms": v[0], "rms_deep": v[1]}
                  for (kt, scheme), v in results.waves.items()],
        "margins": [FACE_MARGIN, DEEP_MARGIN],
        "ringing": results.ringing, "cubic": results.cubic, "memory": results.memory,
        "regularisation_theory": [{"lambda": lam, "kh": kh, "rms_ratio": v}
                                  for (lam, kh), v in results.theory.items()],
        "targets": summary_rows(results), "skipped": results.skipped, "seconds": results.seconds})


def write_report(results, out, command=None):
    return harness.write_outputs(out, ("splines.md", markdown_report(results, command)),
                                 ("splines.json", as_json(results)),
                                 [("splines_faces.png", lambda path: faces_plot(results, path))])


def apply_arguments(settings, args):
    """The command line's checks of --volumes and --memory-json (vtkbcc.benchmarks.registry)."""
    if settings.shared_dir is not None and not os.path.isdir(settings.shared_dir):
        raise harness.BenchmarkError("--volumes %s is not a folder" % settings.shared_dir)
    if settings.memory_json is not None and not os.path.isfile(settings.memory_json):
        raise harness.BenchmarkError("--memory-json %s is not a file" % settings.memory_json)


def run(settings, out, log=print, command=None):
    return harness.publish(measure(settings, log), out, write_report, markdown_report, log,
                           command)
