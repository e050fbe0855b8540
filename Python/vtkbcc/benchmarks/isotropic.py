"""Accuracy and speed on isotropic band-limited data: the BCC and CC frontiers
(``python3 -m vtkbcc isotropic``; composed into ``python3 -m vtkbcc report``; a benchmark, not
a test).

Marschner-Lobb puts its energy where the Cartesian kernels are weakest, and a few random plane
waves bias a BCC/CC ratio by 10-30% (the CC error varies 4x with the direction of the wave,
the BCC error 1.7x). So the report also measures every scheme on isotropic band-limited fields:
vtkBCCAnalyticField ISOTROPIC_WAVES, sqrt(2/N) sum_n cos(k d_n . x + phi_n) over N directions
d_n of a Fibonacci sphere with seeded random phases (RMS 1), at several |k| h, h the spacing of
the Cartesian grid (the BCC lattice of equal sample count has cube edge T = 2^(1/3) h, so
|k| T = 1.26 |k| h; at 0.707x the count T = sqrt(2) h, design.md).

What it measures, in one run (the times on one thread):

- the RMS error of every scheme variant (harness.scheme_variants(): one row per scheme and
  prefilter, so schemes and prefilters added to the factory appear by themselves) at random
  points well inside the volume (DOMAIN_MARGIN lattice constants from the faces), per |k| h,
  on CC n^3, on BCC of equal sample count and on BCC of 0.707x the count;
- the time per point (values only, one EvaluatePoints() call over all points, vtkSMPTools with
  one thread), the variants interleaved round by round, median of the rounds; ratios to the
  interpolating CC cubic B-spline;
- the error per direction: single plane waves (PLANE_WAVE) of many directions, RMS against the
  angle to the nearest axis, for the best variants of each lattice;
- the frontier table: for every CC variant, the best (lowest RMS) BCC variant with a lower RMS
  at no more than FRONTIER_TIME_FACTOR times its time per point; at 0.707x the count, the best
  BCC variant against the interpolating CC cubic B-spline at full count;
- the theory beside the measurements: exact Fourier error kernels (numpy) of the kernels whose
  Fourier transform is known, the quintic box spline on BCC and the tensor-product B-splines on
  CC, with no, quasi-interpolation, interpolation and orthogonal-projection prefilters.

Theory (Blu and Unser, "Quantitative Fourier analysis of approximation techniques: Part I -
Interpolators and projectors", IEEE Trans. Signal Processing 47(10), 1999: their error kernel,
the sum of the minimum E_min and the residual term of the prefilter): a scheme f ~ sum_m c_m phi(x - x_m) on a lattice {x_m} with coefficients c = q * f(x_m)
(a discrete prefilter q, symbol Q(w)) approximates the complex exponential exp(i w . x) with
the mean square error (over x, or over shifts)

    E(w) = 1 - 2 Re(Q(w) phi^(w)) + |Q(w)|^2 A(w),   A(w) = sum_k |phi^(w + k)|^2,

k over the dual lattice, phi^ the Fourier transform of phi normalised to phi^(0) = 1 (the
kernel's lattice shifts sum to one). Q = 1 is "no prefilter", Q = 1 / sum_m phi(x_m)
exp(-i w . x_m) interpolation, and the orthogonal projection gives the minimum E_min = 1 -
|phi^|^2 / A. A real wave cos(w . x + phi) has the relative mean square error E(w) (the cross
terms average out over phases), so the isotropic field's predicted RMS error is
sqrt(mean_n E(k d_n)) and a plane wave's sqrt(E(k d) / 2).

- Quintic box spline on BCC (Entezari, Van De Ville, Moeller, TVCG 14(2), 2008; directions in
  Core/bccReconstructionBoxSpline.h): the four principal diagonals xi = (T/2)(+-1, +-1, +-1),
  each twice: phi^(w) = prod_{i=1..4} sinc^2(w . xi_i / 2); dual lattice FCC (2 pi / T){k :
  k1 + k2 + k3 even}; values at the lattice points (from the integral of
  bccReconstructionBoxSpline.h, partition of unity 2/5 + 8/20 + 6/30 = 1): 2/5 at the centre,
  1/20 at the 8 nearest neighbours, 1/30 at the 6 second neighbours. Quasi-interpolation:
  the suite's prefilter 5/3 f - 1/12 sum of the 8 neighbours.
- Tensor-product B-spline of degree n on CC: phi^(w) = prod_a sinc^(n+1)(w_a h / 2);
  A(w) = prod_a sum_m beta^(2n+1)(m) exp(-i w_a h m) exactly (the sampled B-spline of degree
  2n + 1); interpolation Q = 1 / prod_a sum_m beta^n(m) exp(-i w_a h m);
  quasi-interpolation (cubic): the 3-tap (-1/6, 4/3, -1/6) per axis, which cancels the
  h^2 term of the cubic B-spline (derived here; not a scheme of the suite yet).

Outputs in the output folder: isotropic.md, isotropic.json, isotropic_speed_vs_error.png (the
frontiers), isotropic_directions.png (error per direction, the theory's prediction marked per direction).
"""
import dataclasses
import math
import statistics
import time
from dataclasses import dataclass, field as dataclass_field

import numpy as np

from . import harness
from .harness import format_number, markdown_table
from .registry import Command, option, positive_float, positive_int, seed as seed_type

SUMMARY_TITLE = "Isotropic band-limited fields"
SUMMARY_TEXT = ("Every scheme variant on sums of plane waves over a Fibonacci sphere (random "
                "phases) at several |k| h, single-threaded: the BCC and CC frontiers of time per "
                "point against RMS error (`python3 -m vtkbcc isotropic`; isotropic.md has the "
                "frontier table, the theory's predicted ratios and the error per direction).")

#: no data files: every field is analytic
DATA_FILES = ()
#: Settings.schemes names vtkBCCInterpolatorFactory schemes (the report passes its own on)
FACTORY_SCHEMES = True

COMMAND = Command(
    "isotropic", help="isotropic band-limited fields: BCC and CC frontiers and theory",
    description="Every scheme variant (one per scheme and prefilter) on sums of plane waves "
                "with directions spread evenly over the sphere (random phases) at several "
                "|k| h, on CC, BCC of equal sample count and BCC of 0.707x the count: RMS "
                "error, single-threaded time per point (variants interleaved), the frontier "
                "table, the predicted errors of Blu and Unser's exact Fourier error kernel, "
                "and the error per direction of single plane waves. Writes isotropic.md, "
                "isotropic.json, isotropic_speed_vs_error.png and isotropic_directions.png "
                "and prints the tables.",
    epilog="Example: python3 -m vtkbcc isotropic --quick --out isotropic-quick",
    quick="CC 32^3, |k|h 0.6 1.0 1.4, 2 10^4 points, 16 plane waves")
#: a BCC variant must be at most this many times slower per point than a CC variant to count
#: as dominating it (the issue's target)
FRONTIER_TIME_FACTOR = 1.25
#: the Cartesian reference of the 0.707x target and of the time ratios
REFERENCE_SCHEME = "cc-cubic-bspline"
#: the random points keep this many coarsest lattice constants from the faces: the
#: prefilters' boundary extension decays by about 10x per lattice constant
DOMAIN_MARGIN = 5.0
#: the |k| h of the error-per-direction plane waves
DIRECTION_KH = 1.0

#: vtkBCCAnalyticField::FieldTypes (no VTK needed to load this module)
MARSCHNER_LOBB = 0
ISOTROPIC_WAVES = 6
PLANE_WAVE = 7
#: the key of the Marschner-Lobb column in Results.rms (beside the |k| h values)
MARSCHNER_LOBB_KEY = "marschner-lobb"

#: seconds on the reference machine (2 shared cores): per 10^6 points and volume of 10^6
#: samples, sampling 300 waves, the truth, one variant's set-up and evaluation, one timing;
#: the set-up of a step
COST_SAMPLE = 3.0
COST_TRUTH = 4.0
COST_VARIANT = 1.0
COST_TIMING = 1.0
COST_STEP = 0.05


@dataclass(frozen=True)
class Lattices:
    """CC n^3 and the two BCC partners, all filling [-1, 1]^3 (vtkBCCAnalyticSource)."""
    cc: tuple
    bcc_equal: tuple
    bcc_fewer: tuple

    def volumes(self):
        """[(key, lattice, dims)]: "cc", "bcc" (equal count), "bcc-0.707" (0.707x)."""
        return [("cc", "cc", self.cc), ("bcc", "bcc", self.bcc_equal),
                ("bcc-0.707", "bcc", self.bcc_fewer)]

    @property
    def h(self):
        return harness.lattice_constant("cc", self.cc)


#: full report: 262144 CC samples; 265302 (1.012x, T = 1.248 h) and 182250 (0.695x, T =
#: 1.416 h) BCC samples
FULL_LATTICES = Lattices((64, 64, 64), (51, 51, 102), (45, 45, 90))
#: quick report: 32768 CC samples; 31250 (0.954x, T = 1.265 h) and 21296 (0.650x, T = 1.442 h)
QUICK_LATTICES = Lattices((32, 32, 32), (25, 25, 50), (22, 22, 44))
#: the plane waves of the error per direction (equal count: CC and the first BCC lattice)
DIRECTION_LATTICES = QUICK_LATTICES
VOLUME_LABELS = {"cc": "CC", "bcc": "BCC equal count", "bcc-0.707": "BCC 0.707x count"}


@dataclass
class Settings:
    """What one run measures (defaults: the full report)."""
    kh: tuple = option((0.6, 0.8, 1.0, 1.2, 1.4), "|k| h values (default 0.6 0.8 1.0 1.2 1.4)",
                       nargs="+", type=positive_float, metavar="KH")
    lattices: Lattices = FULL_LATTICES
    points: int = option(200000, "random points (default 2 10^5; --quick 2 10^4)",
                         type=positive_int, metavar="N")
    wave_directions: int = option(300, "wave directions of the isotropic field (default 300)",
                                  flag="--directions", type=positive_int, metavar="N")
    wave_seed: int = 1
    seed: int = option(2010, "random seed of the points (default 2010)", type=seed_type)
    # interleaved timing rounds (median)
    rounds: int = option(7, "interleaved timing rounds, the median is kept (default 7)",
                         type=positive_int, metavar="N")
    # directions of the error per direction (a hemisphere)
    plane_wave_directions: int = option(48, "directions of the error per direction (default 48; "
                                        "--quick 16)", flag="--plane-waves", type=positive_int,
                                        metavar="N")
    direction_points: int = 20000
    # scheme names; empty: every scheme variant of the factory
    schemes: tuple = option((), "scheme names (default every scheme; each prefilter of a scheme "
                            "is its own variant)", nargs="+", metavar="S")
    quick: bool = False

    @classmethod
    def quick_settings(cls, **changes):
        """The quick run (report --quick, tests): CC 32^3, three |k| h, 2 10^4 points."""
        quick = cls(kh=(0.6, 1.0, 1.4), lattices=QUICK_LATTICES, points=20000, rounds=7,
                    plane_wave_directions=16, direction_points=5000, quick=True)
        return dataclasses.replace(quick, **changes)


# ----------------------------------------------------------------------------
# Theory: exact Fourier error kernels (numpy only)
def hemisphere_directions(count):
    """``count`` directions of the upper half of a Fibonacci sphere of 2 ``count`` points (a
    plane wave along d is the wave along -d)."""
    return harness.fibonacci_sphere(2 * count)[:count]


def angle_to_nearest_axis(directions):
    """Degrees between each unit direction and the nearest coordinate axis (0 to 54.7)."""
    directions = np.atleast_2d(directions)
    cosine = np.max(np.abs(directions), axis=1) / np.linalg.norm(directions, axis=1)
    return np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))


def _sinc(x):
    """sin(x) / x."""
    return np.sinc(np.asarray(x) / math.pi)


#: the four principal diagonals of the quintic box spline, in units of T / 2
BOX_SPLINE_DIRECTIONS = np.array([(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)], float)
#: (offset in units of T, value) of the quintic box spline at the BCC points of its support
BOX_SPLINE_SAMPLES = ([((0, 0, 0), 2.0 / 5.0)]
                      + [((0.5 * a, 0.5 * b, 0.5 * c), 1.0 / 20.0)
                         for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)]
                      + [(tuple(s * (a == axis) for a in range(3)), 1.0 / 30.0)
                         for axis in range(3) for s in (-1, 1)])
#: beta^n at the integers 0, 1, 2, 3 (B-splines of degree n centred at 0)
BSPLINE_SAMPLES = {1: (1.0,), 3: (2.0 / 3.0, 1.0 / 6.0),
                   7: (2416.0 / 5040.0, 1191.0 / 5040.0, 120.0 / 5040.0, 1.0 / 5040.0)}
#: the autocorrelation of beta^n sampled: beta^(2n+1)
BSPLINE_AUTOCORRELATION = {1: (2.0 / 3.0, 1.0 / 6.0), 3: BSPLINE_SAMPLES[7]}


def fcc_dual_points(T, shells):
    """The dual lattice of BCC with cube edge T: (2 pi / T) k, k integer with even sum, |k_a| <=
    shells (an n x 3 array)."""
    r = np.arange(-shells, shells + 1)
    k = np.stack(np.meshgrid(r, r, r, indexing="ij"), axis=-1).reshape(-1, 3)
    return (2.0 * math.pi / T) * k[k.sum(axis=1) % 2 == 0]


def box_spline_hat(omega, T):
    """Fourier transform of the quintic box spline of cube edge T (phi^(0) = 1); omega (... x 3)."""
    projections = np.asarray(omega) @ (0.5 * T * BOX_SPLINE_DIRECTIONS.T)
    return np.prod(_sinc(projections / 2.0) ** 2, axis=-1)


def box_spline_alias_sum(omega, T, shells=5, squared=True):
    """sum_k phi^(omega + k)^p over the FCC dual lattice (|k_a| <= shells in units of 2 pi / T),
    p = 2 (A(omega)) or 1 (the symbol of the sampled kernel, which converges slowly)."""
    omega = np.atleast_2d(omega)
    total = np.zeros(len(omega))
    for k in fcc_dual_points(T, shells):
        value = box_spline_hat(omega + k, T)
        total += value * value if squared else value
    return total


def box_spline_sampled_symbol(omega, T):
    """sum_m phi(x_m) exp(-i omega . x_m) over the BCC points of the support (exact; real)."""
    omega = np.atleast_2d(omega)
    total = np.zeros(len(omega))
    for offset, value in BOX_SPLINE_SAMPLES:
        total += value * np.cos(omega @ (T * np.asarray(offset, float)))
    return total


def box_spline_quasi_symbol(omega, T):
    """The suite's quasi-interpolation prefilter 5/3 f - 1/12 sum over the 8 nearest neighbours."""
    omega = np.atleast_2d(omega)
    return 5.0 / 3.0 - (2.0 / 3.0) * np.prod(np.cos(omega * (T / 2.0)), axis=1)


def _cosine_series(samples, x):
    """samples[0] + 2 sum_m samples[m] cos(m x) (the DTFT of a symmetric sequence)."""
    total = np.full(np.shape(x), samples[0])
    for m, v in enumerate(samples[1:], start=1):
        total += 2.0 * v * np.cos(m * x)
    return total


def bspline_hat(omega, h, degree):
    """Fourier transform of the tensor-product B-spline of ``degree`` and spacing h."""
    return np.prod(_sinc(np.atleast_2d(omega) * (h / 2.0)) ** (degree + 1), axis=1)


def bspline_alias_sum(omega, h, degree):
    """A(omega) of the tensor-product B-spline, exactly: prod_a of the DTFT of beta^(2n+1)."""
    return np.prod(_cosine_series(BSPLINE_AUTOCORRELATION[degree], np.atleast_2d(omega) * h),
                   axis=1)


def bspline_alias_sum_truncated(omega, h, degree, shells=40):
    """A(omega) by the truncated dual sum sum_k |phi^(omega + 2 pi k / h)|^2 (per axis), the
    direct computation bspline_alias_sum is tested against."""
    omega = np.atleast_2d(omega)
    k = np.arange(-shells, shells + 1) * (2.0 * math.pi / h)
    per_axis = [np.sum(_sinc((omega[:, a, None] + k[None, :]) * (h / 2.0)) ** (2 * degree + 2),
                       axis=1) for a in range(3)]
    return np.prod(per_axis, axis=0)


def bspline_sampled_symbol(omega, h, degree):
    return np.prod(_cosine_series(BSPLINE_SAMPLES[degree], np.atleast_2d(omega) * h), axis=1)


def bspline_quasi_symbol(omega, h):
    """The 3-tap quasi-interpolation prefilter (-1/6, 4/3, -1/6) per axis (cubic B-spline)."""
    return np.prod(4.0 / 3.0 - np.cos(np.atleast_2d(omega) * h) / 3.0, axis=1)


@dataclass(frozen=True)
class TheoryKernel:
    """A kernel whose Fourier transform is known, on its lattice."""
    key: str
    label: str
    lattice: str
    degree: int = None  # tensor B-splines only

    def hat(self, omega, spacing):
        if self.lattice == "bcc":
            return box_spline_hat(omega, spacing)
        return bspline_hat(omega, spacing, self.degree)

    def alias_sum(self, omega, spacing):
        if self.lattice == "bcc":
            return box_spline_alias_sum(omega, spacing)
        return bspline_alias_sum(omega, spacing, self.degree)

    def prefilter_symbol(self, prefilter, omega, spacing):
        """Q(omega) of "none", "quasi-interpolation", "interpolating" (None for "projection")."""
        omega = np.atleast_2d(omega)
        if prefilter == "none":
            return np.ones(len(omega))
        if prefilter == "interpolating":
            sampled = (box_spline_sampled_symbol(omega, spacing) if self.lattice == "bcc"
                       else bspline_sampled_symbol(omega, spacing, self.degree))
            return 1.0 / sampled
        if prefilter == "quasi-interpolation":
            if self.lattice == "bcc":
                return box_spline_quasi_symbol(omega, spacing)
            return bspline_quasi_symbol(omega, spacing)
        if prefilter == "projection":
            return None
        raise ValueError("unknown prefilter %r" % prefilter)

    def prefilters(self):
        """The prefilters of the theory table (the trilinear kernel interpolates as it is)."""
        return (("none", "projection") if self.degree == 1
                else ("none", "quasi-interpolation", "interpolating", "projection"))


THEORY_KERNELS = (
    TheoryKernel("quintic-box-spline", "quintic box spline (BCC)", "bcc"),
    TheoryKernel("cc-cubic-bspline", "tensor cubic B-spline (CC)", "cc", 3),
    TheoryKernel("cc-trilinear", "trilinear (CC)", "cc", 1),
)
THEORY_BY_KEY = {k.key: k for k in THEORY_KERNELS}


def error_kernel(kernel, prefilter, omega, spacing):
    """Blu and Unser's E(omega) (relative mean square error of exp(i omega . x)) of ``kernel``
    with ``prefilter`` on its lattice of constant ``spacing`` (T or h); omega (n x 3)."""
    omega = np.atleast_2d(np.asarray(omega, float))
    hat = kernel.hat(omega, spacing)
    alias = kernel.alias_sum(omega, spacing)
    q = kernel.prefilter_symbol(prefilter, omega, spacing)
    if q is None:
        return np.maximum(1.0 - hat * hat / alias, 0.0)
    return np.maximum(1.0 - 2.0 * q * hat + q * q * alias, 0.0)


def predicted_isotropic_rms(kernel, prefilter, wave_number, spacing, wave_directions):
    """The predicted RMS error on ISOTROPIC_WAVES (RMS 1) of ``wave_directions`` directions."""
    omega = wave_number * harness.fibonacci_sphere(wave_directions)
    return float(math.sqrt(np.mean(error_kernel(kernel, prefilter, omega, spacing))))


def predicted_plane_wave_rms(kernel, prefilter, wave_number, spacing, directions):
    """The predicted RMS error of cos(k d . x + phi) (RMS 1/sqrt(2)) per unit direction d."""
    omega = wave_number * np.atleast_2d(directions)
    return np.sqrt(error_kernel(kernel, prefilter, omega, spacing) / 2.0)


def theory_of(variant):
    """(TheoryKernel, prefilter) that predicts ``variant`` (a harness.SchemeVariant), or None."""
    kernel = THEORY_BY_KEY.get(variant.scheme)
    if kernel is None:  # a factory row naming a prefilter variant: <kernel>-projection
        kernel = next((k for k in THEORY_KERNELS if variant.scheme.startswith(k.key + "-")),
                      None)
    if kernel is None:
        return None
    name = (variant.prefilter_name or "").lower()
    if "fir" in name:  # an approximation of the projection: no closed-form kernel
        return None
    if "projection" in name or "least-squares" in name:
        prefilter = "projection"
    elif "quasi" in name:
        prefilter = "quasi-interpolation"
    elif "interp" in name:
        prefilter = "interpolating"
    elif name == "none":
        prefilter = "none"
    elif not name:  # no prefilter option: the scheme's fixed behaviour
        prefilter = "none" if kernel.degree == 1 else "interpolating"
    else:
        return None
    return kernel, prefilter


# ----------------------------------------------------------------------------
# Frontier logic (pure Python: tested on synthetic tables)
@dataclass
class Point:
    """One variant on one volume: its label, lattice, seconds per point and RMS error."""
    label: str
    lattice: str
    time: float
    rms: float


def pareto_frontier(points):
    """The points no other point beats in both time and RMS, fastest first (a point with the
    same time and RMS as a kept one is dropped)."""
    usable = [p for p in points if math.isfinite(p.time) and math.isfinite(p.rms)]
    frontier = []
    for p in sorted(usable, key=lambda p: (p.time, p.rms)):
        if not frontier or p.rms < frontier[-1].rms:
            frontier.append(p)
    return frontier


def dominating(cc_points, bcc_points, time_factor=FRONTIER_TIME_FACTOR):
    """[(CC point, best BCC point or None)]: for every CC point, the BCC point of lowest RMS among
    those with a lower RMS at no more than ``time_factor`` times its time."""
    result = []
    for c in cc_points:
        candidates = [b for b in bcc_points if math.isfinite(b.rms) and b.rms < c.rms
                      and b.time <= time_factor * c.time]
        result.append((c, min(candidates, key=lambda b: (b.rms, b.time)) if candidates else None))
    return result


# ----------------------------------------------------------------------------
# Measurements
@dataclass
class Results:
    settings: Settings
    variants: list                                             # harness.SchemeVariant
    domain: tuple
    # (kh or MARSCHNER_LOBB_KEY, volume key, label) -> RMS
    rms: dict = dataclass_field(default_factory=dict)
    truth_rms: dict = dataclass_field(default_factory=dict)    # kh -> the field's RMS at the points
    seconds_per_point: dict = dataclass_field(default_factory=dict)  # label -> s (1 thread)
    directions: np.ndarray = None                              # plane-wave unit directions
    direction_rms: dict = dataclass_field(default_factory=dict)  # label -> [RMS per direction]
    direction_variants: list = dataclass_field(default_factory=list)
    notes: list = dataclass_field(default_factory=list)
    seconds: float = 0.0


def _chosen_variants(settings):
    variants = harness.scheme_variants()
    if settings.schemes:
        known = sorted({v.scheme for v in variants})
        for name in settings.schemes:
            if harness.canonical_scheme(name) not in known:
                raise harness.BenchmarkError("unknown scheme %r (this build has: %s)"
                                             % (name, ", ".join(known)))
        wanted = {harness.canonical_scheme(n) for n in settings.schemes}
        variants = [v for v in variants if v.scheme in wanted]
    return variants


def _check(settings):
    if not settings.kh or any(not (0.0 < kh < math.pi) for kh in settings.kh):
        raise harness.BenchmarkError("|k| h must lie in (0, pi) (below the CC Nyquist limit), "
                                     "got %s" % (settings.kh,))
    if settings.points < 1000:
        raise harness.BenchmarkError("--points must be at least 1000, got %d" % settings.points)
    if settings.wave_directions < 1 or settings.plane_wave_directions < 1:
        raise harness.BenchmarkError("the direction counts must be positive")


def _samples(dims):
    return float(np.prod(dims))


def estimate_seconds(settings):
    """Estimated seconds of measure(settings) on the reference machine."""
    _check(settings)
    variants = _chosen_variants(settings)
    millions = settings.points / 1e6
    total = 0.0
    volumes = settings.lattices.volumes()
    for _ in settings.kh:
        total += COST_TRUTH * millions * settings.wave_directions / 300.0
        for _, lattice, dims in volumes:
            total += COST_SAMPLE * _samples(dims) / 1e6 * settings.wave_directions / 300.0
            count = sum(1 for v in variants if v.is_bcc == (lattice == "bcc"))
            total += count * (COST_STEP + COST_VARIANT * (millions + _samples(dims) / 1e6))
    for _, lattice, dims in volumes:  # Marschner-Lobb
        count = sum(1 for v in variants if v.is_bcc == (lattice == "bcc"))
        total += COST_STEP + count * (COST_STEP + COST_VARIANT * (millions + _samples(dims) / 1e6))
    total += (settings.rounds + 1) * len(variants) * COST_TIMING * millions
    d_volumes = DIRECTION_LATTICES.volumes()[:2]
    per_direction = sum(COST_STEP + 4 * COST_VARIANT * (settings.direction_points
                                                        + _samples(dims)) / 1e6
                        for _, _, dims in d_volumes)
    return total + settings.plane_wave_directions * per_direction


def _points(settings, lattices):
    constants = [harness.lattice_constant(lattice, dims) for _, lattice, dims in lattices.volumes()]
    margin = DOMAIN_MARGIN * max(constants)
    if margin >= 0.9:
        raise harness.BenchmarkError("the lattices are too coarse for a margin of %g lattice "
                                     "constants" % DOMAIN_MARGIN)
    rng = np.random.default_rng(settings.seed)
    return rng.uniform(-1.0 + margin, 1.0 - margin, size=(settings.points, 3)), (-1.0 + margin,
                                                                              1.0 - margin)


def _rms(values, truth):
    error = values - truth
    return float(np.sqrt(np.mean(error ** 2))) if np.all(np.isfinite(error)) else math.nan


def measure(settings, log=print):
    """Every measurement of ``settings``; the Results."""
    started = time.perf_counter()
    _check(settings)
    variants = _chosen_variants(settings)
    progress = harness.Progress("isotropic band-limited fields", estimate_seconds(settings),
                                log).start()
    lattices = settings.lattices
    xyz, domain = _points(settings, lattices)
    points = harness.vtk_points(xyz)
    results = Results(settings, variants, domain)
    harness.set_threads(harness.all_threads())  # errors on every core; timings on one
    millions = settings.points / 1e6
    timing_interpolators = {}
    for kh in settings.kh:
        wave_number = kh / lattices.h
        truth = None
        for key, lattice, dims in lattices.volumes():
            progress.step("|k|h = %.2f: sampling %s %s" % (kh, lattice.upper(),
                                                          "x".join(map(str, dims))),
                          COST_SAMPLE * _samples(dims) / 1e6 * settings.wave_directions / 300.0
                          + (COST_TRUTH * millions if truth is None else 0.0))
            volume, analytic = harness.sample_field(
                ISOTROPIC_WAVES, lattice, dims, WaveNumber=wave_number,
                NumberOfWaveDirections=settings.wave_directions, WaveSeed=settings.wave_seed)
            if truth is None:
                truth = harness.analytic_values(analytic, xyz)
                results.truth_rms[kh] = float(np.sqrt(np.mean(truth ** 2)))
            for variant in variants:
                if variant.is_bcc != (lattice == "bcc"):
                    continue
                progress.step("  %-16s %s" % (VOLUME_LABELS[key], variant.label),
                              COST_STEP + COST_VARIANT * (millions + _samples(dims) / 1e6))
                interpolator = variant.new_interpolator(volume)
                results.rms[(kh, key, variant.label)] = _rms(harness.evaluate(interpolator, points), truth)
                if key in ("cc", "bcc") and kh == settings.kh[0]:
                    timing_interpolators[variant.label] = interpolator
    _measure_marschner_lobb(settings, results, xyz, points, progress)
    _time_per_point(settings, results, timing_interpolators, points, progress)
    _measure_directions(settings, results, progress)
    results.seconds = time.perf_counter() - started
    progress.done()
    return results


def _measure_marschner_lobb(settings, results, xyz, points, progress):
    """The same variants, volumes and points on Marschner-Lobb (f_M = 6, alpha = 0.25), for
    contrast: its energy lies where the Cartesian kernels are weakest."""
    millions = settings.points / 1e6
    truth = None
    for key, lattice, dims in settings.lattices.volumes():
        progress.step("Marschner-Lobb: sampling %s %s" % (lattice.upper(),
                                                         "x".join(map(str, dims))),
                      COST_STEP + (COST_TRUTH * millions / 300.0 if truth is None else 0.0))
        volume, analytic = harness.sample_field(MARSCHNER_LOBB, lattice, dims)
        if truth is None:
            truth = harness.analytic_values(analytic, xyz)
        for variant in results.variants:
            if variant.is_bcc != (lattice == "bcc"):
                continue
            progress.step("  %-16s %s" % (VOLUME_LABELS[key], variant.label),
                          COST_STEP + COST_VARIANT * (millions + _samples(dims) / 1e6))
            results.rms[(MARSCHNER_LOBB_KEY, key, variant.label)] = _rms(
                harness.evaluate(variant.new_interpolator(volume), points), truth)


def _time_per_point(settings, results, interpolators, points, progress):
    """Single-threaded seconds per point of every variant, interleaved round by round."""
    millions = settings.points / 1e6
    harness.set_threads(1)
    times = {label: [] for label in interpolators}
    for round_number in range(settings.rounds + 1):  # round 0 warms the caches
        progress.step("  timing round %d of %d (1 thread, %d variants interleaved)"
                      % (round_number, settings.rounds, len(interpolators)),
                      len(interpolators) * COST_TIMING * millions)
        for label, interpolator in interpolators.items():
            start = time.perf_counter()
            harness.evaluate(interpolator, points)
            if round_number > 0:
                times[label].append((time.perf_counter() - start) / settings.points)
    results.seconds_per_point = {label: statistics.median(t) for label, t in times.items()}
    harness.set_threads(harness.all_threads())


def _best_variants(results, lattice, count=2):
    """The ``count`` variants of ``lattice`` with the lowest RMS at the middle |k| h."""
    kh = results.settings.kh[len(results.settings.kh) // 2]
    key = "cc" if lattice == "cc" else "bcc"
    ranked = sorted((v for v in results.variants if v.is_bcc == (lattice == "bcc")
                     and math.isfinite(results.rms.get((kh, key, v.label), math.nan))),
                    key=lambda v: results.rms[(kh, key, v.label)])
    return ranked[:count]


def _measure_directions(settings, results, progress):
    """RMS of single plane waves (|k| h = DIRECTION_KH) per direction, best variants of each
    lattice, on DIRECTION_LATTICES at equal count."""
    chosen = _best_variants(results, "cc") + _best_variants(results, "bcc")
    reference = [v for v in results.variants if v.scheme == REFERENCE_SCHEME and v.default]
    chosen += [v for v in reference if v not in chosen]
    results.direction_variants = chosen
    if not chosen:
        return
    directions = hemisphere_directions(settings.plane_wave_directions)
    results.directions = directions
    lattices = DIRECTION_LATTICES
    constants = [harness.lattice_constant(l, d) for _, l, d in lattices.volumes()[:2]]
    margin = DOMAIN_MARGIN * max(constants)
    rng = np.random.default_rng(settings.seed + 1)
    xyz = rng.uniform(-1.0 + margin, 1.0 - margin, size=(settings.direction_points, 3))
    points = harness.vtk_points(xyz)
    wave_number = DIRECTION_KH / lattices.h
    phases = rng.uniform(0.0, 2.0 * math.pi, len(directions))
    rms = {v.label: [] for v in chosen}
    for n, (direction, phase) in enumerate(zip(directions, phases)):
        for key, lattice, dims in lattices.volumes()[:2]:
            mine = [v for v in chosen if v.is_bcc == (lattice == "bcc")]
            if not mine:
                continue
            progress.step("  plane wave %d of %d on %s" % (n + 1, len(directions), lattice.upper()),
                          COST_STEP + 4 * COST_VARIANT * (settings.direction_points
                                                          + _samples(dims)) / 1e6)
            volume, analytic = harness.sample_field(
                PLANE_WAVE, lattice, dims, WaveNumber=wave_number,
                PlaneWaveDirection=tuple(direction), PlaneWavePhase=float(phase))
            truth = harness.analytic_values(analytic, xyz)
            for variant in mine:
                rms[variant.label].append(
                    _rms(harness.evaluate(variant.new_interpolator(volume), points), truth))
    results.direction_rms = rms


# ----------------------------------------------------------------------------
# Tables
def points_of(results, kh, key):
    """[Point] of the variants measured on volume ``key`` at ``kh`` (with a time per point)."""
    out = []
    for v in results.variants:
        rms = results.rms.get((kh, key, v.label))
        seconds = results.seconds_per_point.get(v.label)
        if rms is not None and seconds is not None:
            out.append(Point(v.label, "bcc" if v.is_bcc else "cc", seconds, rms))
    return out


def _reference_label(results):
    for v in results.variants:
        if v.scheme == REFERENCE_SCHEME and (v.prefilter is None or "interp" in v.prefilter_name):
            return v.label
    return None


def frontier_rows(results):
    """[(|k| h, CC Point, dominating BCC Point or None)] at equal sample count (dominating())."""
    rows = []
    for kh in results.settings.kh:
        for c, b in dominating(points_of(results, kh, "cc"), points_of(results, kh, "bcc")):
            rows.append((kh, c, b))
    return rows


def fewer_rows(results):
    """[(|k| h, best BCC point at 0.707x, reference CC point at full count or None)]."""
    reference = _reference_label(results)
    rows = []
    for kh in results.settings.kh:
        bcc = [p for p in points_of(results, kh, "bcc-0.707") if math.isfinite(p.rms)]
        # the time of a variant at 0.707x is its time at equal count (per point, same code)
        cc = [p for p in points_of(results, kh, "cc") if p.label == reference]
        rows.append((kh, min(bcc, key=lambda p: p.rms) if bcc else None, cc[0] if cc else None))
    return rows


def summary_rows(results):
    """The issue's two targets per |k| h: (target, measured, PASS / MISS / n/a)."""
    rows = []
    by_kh = {}
    for kh, c, b in frontier_rows(results):
        by_kh.setdefault(kh, []).append((c, b))
    for kh in results.settings.kh:
        pairs = by_kh.get(kh, [])
        missing = [c.label for c, b in pairs if b is None]
        if not pairs or not points_of(results, kh, "bcc"):
            rows.append(("|k|h %.2f, equal count: the BCC frontier dominates" % kh,
                         "not measured (no CC or no BCC variant)", "n/a"))
            continue
        rows.append(("|k|h %.2f, equal count: every CC variant has a BCC variant with lower RMS "
                     "at <= %.2fx its time per point" % (kh, FRONTIER_TIME_FACTOR),
                     "all %d dominated" % len(pairs) if not missing
                     else "not dominated: %s" % ", ".join(missing),
                     "MISS" if missing else "PASS"))
    for kh, best, reference in fewer_rows(results):
        target = ("|k|h %.2f, BCC at 0.707x count: best BCC RMS <= interpolating CC cubic "
                  "B-spline at full count" % kh)
        if best is None or reference is None:
            rows.append((target, "not measured", "n/a"))
            continue
        rows.append((target, "%s %.4g vs %s %.4g (ratio %.3f)" % (
            best.label, best.rms, reference.label, reference.rms, best.rms / reference.rms),
            "PASS" if best.rms <= reference.rms else "MISS"))
    return rows


def _ns(seconds):
    return format_number(None if seconds is None else seconds * 1e9, 3)


def rms_table(results):
    s = results.settings
    reference = _reference_label(results)
    ref_time = results.seconds_per_point.get(reference)
    header = (["volume", "variant", "ns / point (1 thread)", "time / %s" % (reference or "-")]
              + ["RMS |k|h %.2f" % kh for kh in s.kh]
              + ["predicted |k|h %.2f" % kh for kh in s.kh] + ["RMS Marschner-Lobb"])
    lines = []
    for key, lattice, dims in s.lattices.volumes():
        for v in results.variants:
            if v.is_bcc != (lattice == "bcc"):
                continue
            seconds = results.seconds_per_point.get(v.label)
            theory = theory_of(v)
            predicted = []
            for kh in s.kh:
                if theory is None:
                    predicted.append("-")
                    continue
                predicted.append(format_number(predicted_isotropic_rms(
                    theory[0], theory[1], kh / s.lattices.h,
                    harness.lattice_constant(lattice, dims), s.wave_directions), 4))
            lines.append(["%s %s" % (VOLUME_LABELS[key], "x".join(map(str, dims))), v.label,
                          _ns(seconds),
                          format_number(seconds / ref_time if seconds and ref_time else None, 3)]
                         + [format_number(results.rms.get((kh, key, v.label))) for kh in s.kh]
                         + predicted
                         + [format_number(results.rms.get((MARSCHNER_LOBB_KEY, key, v.label)))])
    return markdown_table(header, lines)


def frontier_table(results):
    lines = []
    for kh, c, b in frontier_rows(results):
        lines.append(["%.2f" % kh, c.label, format_number(c.rms), _ns(c.time),
                      b.label if b else "none", format_number(b and b.rms),
                      _ns(b and b.time), format_number(b and b.rms / c.rms, 3),
                      format_number(b and b.time / c.time, 3)])
    return markdown_table(["|k|h", "CC variant", "CC RMS", "CC ns/pt", "best BCC within %.2fx"
                           % FRONTIER_TIME_FACTOR, "BCC RMS", "BCC ns/pt", "RMS ratio",
                           "time ratio"], lines)


def fewer_table(results):
    lines = []
    for kh, best, reference in fewer_rows(results):
        lines.append(["%.2f" % kh, best.label if best else "-", format_number(best and best.rms),
                      reference.label if reference else "-",
                      format_number(reference and reference.rms),
                      format_number(best.rms / reference.rms if best and reference else None, 3)])
    return markdown_table(["|k|h", "best BCC at 0.707x count", "RMS", "CC reference at full count",
                           "RMS", "ratio"], lines)


def theory_table(results):
    """Predicted RMS of every theory kernel and prefilter, and the BCC / CC ratios at equal count
    (T = 2^(1/3) h) and at 0.707x (T = sqrt(2) h), on the ideal lattices of the theory."""
    s = results.settings
    h = s.lattices.h
    spacing = {"cc": h, "bcc": 2.0 ** (1.0 / 3.0) * h, "bcc-0.707": math.sqrt(2.0) * h}
    rows = []
    for kernel in THEORY_KERNELS:
        for prefilter in kernel.prefilters():
            keys = ("cc",) if kernel.lattice == "cc" else ("bcc", "bcc-0.707")
            for key in keys:
                rows.append((kernel, prefilter, key, [predicted_isotropic_rms(
                    kernel, prefilter, kh / h, spacing[key], s.wave_directions) for kh in s.kh]))
    lines = [[k.label, p, VOLUME_LABELS[key]] + [format_number(v) for v in values]
             for k, p, key, values in rows]
    text = [markdown_table(["kernel", "prefilter", "lattice"] + ["|k|h %.2f" % kh for kh in s.kh],
                           lines), ""]
    cc = {p: v for k, p, key, v in rows if k.key == "cc-cubic-bspline"}
    box = {(p, key): v for k, p, key, v in rows if k.key == "quintic-box-spline"}
    ratio_lines = []
    for prefilter in ("interpolating", "projection", "quasi-interpolation"):
        for key in ("bcc", "bcc-0.707"):
            ratio_lines.append(["quintic box spline / cubic B-spline, both %s" % prefilter,
                                VOLUME_LABELS[key]]
                               + ["%.3f" % (b / c) for b, c in zip(box[(prefilter, key)],
                                                                  cc[prefilter])])
        if prefilter != "interpolating":
            ratio_lines.append(["quintic box spline %s / cubic B-spline interpolating"
                                % prefilter, VOLUME_LABELS["bcc-0.707"]]
                               + ["%.3f" % (b / c) for b, c in zip(box[(prefilter, "bcc-0.707")],
                                                                  cc["interpolating"])])
    text.append(markdown_table(["predicted ratio (theory)", "BCC lattice"]
                               + ["|k|h %.2f" % kh for kh in s.kh], ratio_lines))
    measured = measured_ratio_rows(results)
    if measured:
        text += ["", "Predicted beside measured, on this run's lattices: every BCC variant the "
                 "theory covers against the CC variant of the same prefilter, and against the "
                 "interpolating CC cubic B-spline (predicted / measured).", "",
                 markdown_table(["BCC variant / CC variant", "BCC volume"]
                                + ["|k|h %.2f" % kh for kh in s.kh], measured)]
    return "\n".join(text)


def measured_ratio_rows(results):
    """[[pair, BCC volume, "predicted / measured" per |k| h]] of the BCC variants with a theory
    against the CC variants with a theory of the same prefilter, and against the reference."""
    s = results.settings
    reference = _reference_label(results)
    theories = [(v, theory_of(v)) for v in results.variants]
    theories = [(v, t) for v, t in theories if t is not None]
    dims = {key: (lattice, d) for key, lattice, d in s.lattices.volumes()}
    lines = []
    for b, (b_kernel, b_prefilter) in theories:
        if not b.is_bcc:
            continue
        for c, (c_kernel, c_prefilter) in theories:
            if c.is_bcc or (c_prefilter != b_prefilter and c.label != reference):
                continue
            for key in ("bcc", "bcc-0.707"):
                cells = []
                for kh in s.kh:
                    k = kh / s.lattices.h
                    predicted = (
                        predicted_isotropic_rms(b_kernel, b_prefilter, k,
                                                harness.lattice_constant(*dims[key]),
                                                s.wave_directions)
                        / predicted_isotropic_rms(c_kernel, c_prefilter, k,
                                                  harness.lattice_constant(*dims["cc"]),
                                                  s.wave_directions))
                    mb, mc = results.rms.get((kh, key, b.label)), results.rms.get((kh, "cc",
                                                                                   c.label))
                    cells.append("%.3f / %s" % (predicted, "%.3f" % (mb / mc) if mb and mc
                                                else "-"))
                lines.append(["%s / %s" % (b.label, c.label), VOLUME_LABELS[key]] + cells)
    return lines


def direction_table(results):
    if results.directions is None or not results.direction_rms:
        return None
    angles = angle_to_nearest_axis(results.directions)
    bins = ((0, 15), (15, 30), (30, 45), (45, 55))
    lines = []
    for v in results.direction_variants:
        values = np.asarray(results.direction_rms[v.label])
        cells = []
        for low, high in bins:
            inside = (angles >= low) & (angles < high)
            cells.append(format_number(float(np.sqrt(np.mean(values[inside] ** 2)))
                                       if inside.any() else None))
        lines.append([v.label, format_number(float(values.min())), format_number(
            float(values.max())), format_number(float(values.max() / values.min()), 3)] + cells)
    return markdown_table(["variant", "min RMS", "max RMS", "max / min"]
                          + ["RMS %d-%d deg" % b for b in bins], lines)


def markdown_report(results, command=None):
    s = results.settings
    L = s.lattices
    text = harness.markdown_heading("Isotropic band-limited fields: the BCC and CC frontiers",
                                    command)
    ratio = lambda dims: _samples(dims) / _samples(L.cc)  # noqa: E731
    t_equal = harness.lattice_constant("bcc", L.bcc_equal) / L.h
    t_fewer = harness.lattice_constant("bcc", L.bcc_fewer) / L.h
    text += [
        "Field: vtkBCCAnalyticField ISOTROPIC_WAVES, sqrt(2/N) sum_n cos(k d_n . x + phi_n), "
        "N = %d directions of a Fibonacci sphere, phases from seed %d (RMS 1), |k| = (|k|h) / h "
        "with h = %.5f the spacing of CC %s. BCC at equal count: %s (%.3fx the samples, "
        "T = %.3f h, |k|T = %.3f |k|h); BCC at 0.707x: %s (%.3fx, T = %.3f h). %d uniform "
        "random points in [%.4f, %.4f]^3 (%g coarsest lattice constants from the faces), "
        "seed %d." % (s.wave_directions, s.wave_seed, L.h, "x".join(map(str, L.cc)),
                      "x".join(map(str, L.bcc_equal)), ratio(L.bcc_equal),
                      t_equal, t_equal,
                      "x".join(map(str, L.bcc_fewer)), ratio(L.bcc_fewer),
                      t_fewer, s.points, results.domain[0],
                      results.domain[1], DOMAIN_MARGIN, s.seed), "",
        "Time per point: values only, one EvaluatePoints() call over all points, one thread "
        "(vtkSMPTools STDThread), every variant once per round in turn, %d rounds after a "
        "warm-up round, median; measured on CC %s and BCC %s (a variant's time per point at "
        "0.707x is taken to be its time at equal count). Predicted: Blu and Unser's exact "
        "error kernel (module docstring) for the kernels whose Fourier transform is known."
        % (s.rounds, "x".join(map(str, L.cc)), "x".join(map(str, L.bcc_equal))), "",
        "## RMS error and time per point", "",
        "RMS errors are absolute (the field's RMS is 1 over all space; at this run's points it is "
        "%s for |k|h %s). 'predicted': the theory on this run's lattices (the theory averages "
        "over space, so it does not see the finite domain: the ratios of two schemes are the "
        "better comparison, see 'Theory'). The last column: Marschner-Lobb (f_M = 6, alpha = "
        "0.25; range [0, 1]) on the same volumes and points, for contrast." % (
            ", ".join("%.3f" % results.truth_rms[kh] for kh in s.kh if kh in results.truth_rms),
            ", ".join("%.2f" % kh for kh in s.kh)), "",
        rms_table(results), "",
        "## Frontier at equal sample count", "",
        "For every CC variant, the BCC variant of lowest RMS among those with a lower RMS at "
        "no more than %.2fx its time per point ('none': no BCC variant dominates it)."
        % FRONTIER_TIME_FACTOR, "", frontier_table(results), "",
        "## BCC at 0.707x the samples against the interpolating CC cubic B-spline", "",
        fewer_table(results), "",
        "## Theory: predicted RMS and ratios", "",
        "Predicted RMS error on this field (ideal lattices: CC h, BCC T = 2^(1/3) h at equal "
        "count and sqrt(2) h at 0.707x).", "", theory_table(results), ""]
    table = direction_table(results)
    if table:
        text += ["## Error per direction (single plane waves, |k|h = %.2f)" % DIRECTION_KH, "",
                 "cos(k d . x + phi) (RMS 0.707) for %d directions d of a hemisphere (Fibonacci), "
                 "random phases, on CC %s and BCC %s (equal count), %d points; RMS per bin of "
                 "the angle between d and the nearest axis (isotropic_directions.png plots every "
                 "direction with the theory's prediction)." % (
                     len(results.directions), "x".join(map(str, DIRECTION_LATTICES.cc)),
                     "x".join(map(str, DIRECTION_LATTICES.bcc_equal)), s.direction_points), "",
                 table, ""]
    text += ["## Targets (benchmark, not tests)", "",
             markdown_table(["target", "measured", "result"], summary_rows(results)), ""]
    text += ["- %s" % note for note in results.notes]
    text += ["", "Machine: %s; %.0f s in all. Times are for context only; ratios are "
             "measured side by side." % (harness.machine_summary(), results.seconds), ""]
    return "\n".join(text)


# ----------------------------------------------------------------------------
# Figures
def frontier_plot(results, path):
    """Time per point against RMS with the BCC and CC frontiers, one panel per |k| h (first,
    middle, last)."""
    s = results.settings
    kh_values = sorted({s.kh[0], s.kh[len(s.kh) // 2], s.kh[-1]})
    if not results.seconds_per_point:
        return False
    plt = harness.pyplot()
    fig, axes = plt.subplots(1, len(kh_values), figsize=(5.6 * len(kh_values), 4.8),
                             squeeze=False, constrained_layout=True)
    styles = {"cc": ("s", "tab:blue", "CC"), "bcc": ("o", "tab:red", "BCC equal count"),
              "bcc-0.707": ("^", "tab:orange", "BCC 0.707x count")}
    for ax, kh in zip(axes[0], kh_values):
        for key, (marker, colour, label) in styles.items():
            points = [p for p in points_of(results, kh, key) if p.rms > 0]
            if not points:
                continue
            ax.scatter([p.time * 1e9 for p in points], [p.rms for p in points], marker=marker,
                       color=colour, edgecolors="k", linewidths=0.5, s=36, label=label)
            if key != "bcc-0.707":
                for p in points:
                    ax.annotate(p.label, (p.time * 1e9, p.rms), fontsize=5.5, xytext=(3, 2),
                                textcoords="offset points")
            frontier = pareto_frontier(points)
            ax.step([p.time * 1e9 for p in frontier], [p.rms for p in frontier], where="post",
                    color=colour, linewidth=1.2, linestyle="--" if key == "bcc-0.707" else "-")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("ns per point (1 thread)")
        ax.set_ylabel("RMS error (field RMS 1)")
        ax.set_title("isotropic waves, |k|h = %.2f" % kh)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    fig.suptitle("Speed against error on isotropic band-limited data (lines: frontiers)")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def direction_plot(results, path):
    """RMS per plane-wave direction against the angle to the nearest axis, with the theory."""
    if results.directions is None or not results.direction_rms:
        return False
    plt = harness.pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 5), constrained_layout=True)
    angles = angle_to_nearest_axis(results.directions)
    L = DIRECTION_LATTICES
    colours = plt.cm.tab10.colors
    for n, v in enumerate(results.direction_variants):
        values = np.asarray(results.direction_rms[v.label])
        marker = "o" if v.is_bcc else "s"
        ax.scatter(angles, values, marker=marker, s=16, color=colours[n % 10],
                   label="%s (%s)" % (v.label, "BCC" if v.is_bcc else "CC"))
        theory = theory_of(v)
        if theory is not None:
            spacing = (harness.lattice_constant("bcc", L.bcc_equal) if v.is_bcc
                       else harness.lattice_constant("cc", L.cc))
            predicted = predicted_plane_wave_rms(theory[0], theory[1], DIRECTION_KH / L.h,
                                                 spacing, results.directions)
            ax.scatter(angles, predicted, marker="x", s=22, linewidths=0.8,
                       color=colours[n % 10])
    ax.set_yscale("log")
    ax.set_xlabel("angle between the wave vector and the nearest axis (degrees)")
    ax.set_ylabel("RMS error (wave RMS 0.707)")
    ax.set_title("Error per direction, plane waves |k|h = %.2f (x: theory)" % DIRECTION_KH)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return True


def as_json(results):
    s = results.settings
    return harness.json_clean({
        "settings": {k: (list(v) if isinstance(v, tuple) else v)
                     for k, v in vars(s).items() if k != "lattices"},
        "lattices": {key: list(dims) for key, _, dims in s.lattices.volumes()},
        "h": s.lattices.h,
        "domain": list(results.domain),
        "variants": [v.label for v in results.variants],
        "rms": [{"field": "marschner-lobb" if kh == MARSCHNER_LOBB_KEY else "isotropic-waves",
                 "kh": None if kh == MARSCHNER_LOBB_KEY else kh, "volume": key,
                 "variant": label, "rms": value}
                for (kh, key, label), value in results.rms.items()],
        "truth_rms": {str(kh): value for kh, value in results.truth_rms.items()},
        "seconds_per_point": results.seconds_per_point,
        "directions": None if results.directions is None else results.directions.tolist(),
        "direction_rms": results.direction_rms,
        "targets": summary_rows(results),
        "notes": results.notes,
        "seconds": results.seconds,
    })


def write_report(results, out, command=None):
    """Write isotropic.md, isotropic.json and the two figures to ``out``; the file names."""
    return harness.write_outputs(
        out, ("isotropic.md", markdown_report(results, command)),
        ("isotropic.json", as_json(results)),
        [("isotropic_speed_vs_error.png", lambda path: frontier_plot(results, path)),
         ("isotropic_directions.png", lambda path: direction_plot(results, path))])


def run(settings, out, log=print, command=None):
    """measure(), write the files to ``out`` and print the tables; the Results."""
    return harness.publish(measure(settings, log), out, write_report, markdown_report, log,
                           command)
