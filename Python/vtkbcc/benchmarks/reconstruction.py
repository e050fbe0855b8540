"""Speed against error of the suite's reconstruction schemes (the first part of
``python3 -m vtkbcc report``; vtkbcc.benchmarks.report composes it with the others).

For every scheme of vtkBCCInterpolatorFactory (the BCC schemes on BCC volumes,
the Cartesian ones on Cartesian volumes) and for VTK's own trilinear
vtkImageInterpolator (the throughput reference), on lattice pairings of equal
quality or equal sample count and on three analytic fields (Marschner-Lobb,
the radial chirp, a sphere's signed distance), the report measures:

- RMS and maximum error against the analytic value at uniform random points
  of the common domain: the box [-1, 1]^3 shrunk by 2.5 times the coarsest
  lattice constant (the widest kernels, cubic and quintic box splines, reach
  two lattice constants along an axis, and a BCC sub-lattice stops half a
  constant short of the box), so that no kernel of finite support needs a
  sample beyond any lattice;
- the angle between the reconstruction's gradient and the analytic one
  (degrees, mean and RMS) where the analytic gradient is significant (at
  least a tenth of its largest magnitude over the points);
- throughput in million evaluations per second (values only, one
  EvaluatePoints() call over all points, median of repetitions) on one thread
  and on all, with vtkSMPTools' STDThread backend;
- the PSNR of a vtkBCCRayCastMapper image (RenderToImage(), no window)
  against the same ray caster on the analytic field.

It also times the ray caster on Fuel and neghip (Testing/Data, resampled to
BCC with vtkBCCResampleFromCartesian) and on the sphere field (the artificial
data set, as the thesis's Cube) as ratios to Cartesian trilinear, beside the
ratios of Mattausch 2003, Table 7.2, and checks the issue's targets (a
benchmark: PASS/MISS is reported, never asserted).

Outputs in the output folder: report.md (the tables), speed_vs_error.png (one
panel per field: M evals/s against RMS error, log scales), images.png (the
ray-cast images of one pairing with their PSNR), popping.png (run() only)
and results.json (every figure, for scripts and tests).
"""
import dataclasses
import math
import statistics
import time
from dataclasses import dataclass, field as dataclass_field

import numpy as np

from .. import io as bccio
from .. import vtkBCCRendering
from ..vtkBCCFilters import vtkBCCAnalyticField, vtkBCCInterpolatorFactory
from . import harness
from .harness import format_number, markdown_table, psnr
from .registry import option, positive_int, seed as seed_type


# ----------------------------------------------------------------------------
# What is measured
@dataclass(frozen=True)
class Pairing:
    """A Cartesian and a BCC lattice compared with each other, both filling [-1, 1]^3."""
    key: str
    cc: tuple
    bcc: tuple
    why: str

    @property
    def title(self):
        return "CC %s vs BCC %s" % ("x".join(map(str, self.cc)), "x".join(map(str, self.bcc)))


PAIRINGS = (
    Pairing("equal-quality", (64, 64, 64), (45, 45, 90),
            "equal quality: BCC cube edge T = sqrt(2) h, 29.3% fewer samples "
            "(Mattausch 2003, sec. 1.4; Theussl et al. 2001)"),
    Pairing("equal-samples", (64, 64, 64), (51, 51, 102),
            "equal sample count: 262144 CC vs 265302 BCC samples"),
    Pairing("small", (48, 48, 48), (38, 38, 76),
            "a smaller equal sample count: 110592 CC vs 109744 BCC samples"),
)
PAIRINGS_BY_KEY = {p.key: p for p in PAIRINGS}
#: the pairing the issue's per-point and chirp targets are defined on
TARGET_PAIRING = "equal-samples"

#: report field key -> (vtkBCCAnalyticField::FieldTypes, label, transfer function peak)
FIELDS = {
    "marschner-lobb": (vtkBCCAnalyticField.MARSCHNER_LOBB, "Marschner-Lobb", 0.5),
    "chirp": (vtkBCCAnalyticField.RADIAL_CHIRP, "radial chirp", 0.0),
    "sphere": (vtkBCCAnalyticField.SPHERE, "sphere", 0.0),
}

#: VTK's own trilinear interpolation, the throughput reference (CC volumes only)
VTK_REFERENCE = "vtkImageInterpolator"
#: the Cartesian scheme the ray-casting timings are relative to
RAYCAST_REFERENCE = "cc-trilinear"

#: Mattausch 2003, sec. 7.3.2, Table 7.2: ray-casting seconds (512x512 pixels,
#: Athlon 2.2 GHz) for Cube, Fuel and Device. The sample distance of the upper
#: half is the bilinear interpolator's, that of the lower half the simplified
#: trilinear interpolator's; each half has its own CC trilinear row.
THESIS_TABLE_7_2 = {
    "upper": {
        "cc-trilinear": (1.520, 5.803, 7.501),
        "bilinear": (1.269, 4.446, 5.596),
        "barycentric": (1.924, 7.246, 8.930),
        "alternating-sheared-trilinear": (1.735, 6.648, 8.320),
        "sheared-trilinear": (1.776, 6.787, 8.462),
        "bilinear-spatial": (1.766, 6.696, 8.233),
        "trilinear-2": (2.507, 10.351, 12.469),
        "trilinear-6": (3.926, 17.592, 20.900),
    },
    "lower": {
        "cc-trilinear": (2.650, 10.670, 12.723),
        "simplified-trilinear": (2.339, 9.675, 12.176),
        "barycentric": (3.586, 13.721, 17.129),
        "alternating-sheared-trilinear": (3.089, 12.318, 15.491),
        "sheared-trilinear": (3.146, 12.575, 15.877),
        "bilinear-spatial": (3.141, 12.418, 15.597),
        "trilinear-2": (4.726, 20.100, 24.235),
        "trilinear-6": (7.694, 34.662, 40.951),
    },
}

#: the ray-casting timing data sets: key -> (label, Testing/Data file or None for the sphere field)
TIMING_DATASETS = (
    ("cube", "Sphere field (artificial; the thesis's Cube)", None),
    ("fuel", "Fuel 64^3 (simulation)", "fuel_64x64x64_uint8.nhdr"),
    ("neghip", "Neghip 64^3 (real; the thesis's Device)", "neghip_64x64x64_uint8.nhdr"),
)
DATA_FILES = tuple(name for _, _, name in TIMING_DATASETS if name)

#: the common domain is [-1, 1]^3 shrunk by this many coarsest lattice constants (see above)
DOMAIN_MARGIN = 2.5
#: the view direction (rays travel along it) of every image and of the view-dependent schemes
VIEW_DIRECTION = harness.OBLIQUE_VIEW
#: the view-up vector of every camera of the report
VIEW_UP = (0.0, 1.0, 0.0)

#: Seconds per unit of work on the reference machine (2 cores shared with other jobs; measured
#: there), the weights of the progress steps and of estimate_seconds(): per 10^6 points, the
#: analytic truth, one scheme's values and gradients, one throughput run (values only); one
#: PSNR image of 160^2 pixels; one ray-casting timing frame of 256^2 pixels; the set-up of a step.
COST_TRUTH = 2.5
COST_EVALUATE = 0.5
COST_THROUGHPUT = 0.2
COST_IMAGE = 0.3
COST_RAYCAST = 0.55
COST_STEP = 0.05


@dataclass
class Settings:
    """What one run of the reconstruction schemes measures (defaults: the full report; the
    options are those of ``python3 -m vtkbcc report``, whose Settings, report.Settings, add the
    composed benchmarks)."""
    points: int = option(1000000, "random points per field (default 10^6; --quick 10^5)",
                         type=positive_int, metavar="N")
    seed: int = option(2003, "random seed (default 2003)", type=seed_type)
    pairings: tuple = option(tuple(p.key for p in PAIRINGS), "lattice pairings among: %s"
                             % ", ".join(p.key for p in PAIRINGS), nargs="+", metavar="P")
    fields: tuple = option(tuple(FIELDS), "fields among: %s (default all)" % ", ".join(FIELDS),
                           nargs="+", metavar="F", choices=list(FIELDS))
    # scheme names; empty: every scheme the factory makes
    schemes: tuple = option((), "scheme names (GetSchemeName(), or %s; default all)"
                            % VTK_REFERENCE, nargs="+", metavar="S")
    # pixels per side of the PSNR images
    image_size: int = option(160, "side of the PSNR images (default 160; --quick 64)",
                             type=positive_int, metavar="PIXELS")
    # pixels per side of the ray-casting timings
    timing_image_size: int = option(256, "side of the ray-casting timing images (default 256; "
                                    "--quick 96)", type=positive_int, metavar="PIXELS")
    # repetitions per throughput figure (median)
    repeats: int = option(5, "runs per throughput figure, the median is kept (default 5; "
                          "--quick 3)", type=positive_int, metavar="N")
    # "all threads" (0: every core this process may use)
    threads: int = option(0, "threads of the 'all threads' figures (default: every usable core)",
                          type=positive_int, metavar="N")
    data_dir: str = None             # Testing/Data (Fuel, neghip); None: ray-casting timings of the sphere only
    raycast_timings: bool = option(True, "skip the ray-casting timings",
                                   flag="--no-raycast-timings")
    quick: bool = False

    @classmethod
    def quick_settings(cls, **changes):
        """The quick report (README demo, tests): 10^5 points, two pairings, small images."""
        quick = cls(points=100000, pairings=("equal-quality", TARGET_PAIRING), image_size=64,
                    timing_image_size=96, repeats=3, quick=True)
        return dataclasses.replace(quick, **changes)


class ReportError(harness.BenchmarkError):
    """Settings the report cannot run with (unknown scheme, field or pairing)."""


# ----------------------------------------------------------------------------
# VTK helpers
def available_schemes():
    """[(scheme name, is BCC)] of every scheme vtkBCCInterpolatorFactory makes in this build
    (each in its default configuration)."""
    return [(v.scheme, v.is_bcc) for v in harness.scheme_variants() if v.default]


def sample_field(field_key, lattice, dims):
    """(volume, vtkBCCAnalyticField) of the report's field ``field_key`` on ``lattice``."""
    return harness.sample_field(FIELDS[field_key][0], lattice, dims)


def new_interpolator(name, volume):
    """The factory's scheme ``name`` initialised on ``volume`` (view direction VIEW_DIRECTION)."""
    return harness.new_interpolator(name, volume, VIEW_DIRECTION)


class PointSet:
    """Random points of the common domain as a vtkPoints (no copy) with the truth of a field."""

    def __init__(self, count, low, high, seed):
        self.low, self.high = low, high
        self._use(np.random.default_rng(seed).uniform(low, high, size=(count, 3)))

    @classmethod
    def in_ball(cls, count, radius, seed):
        """Uniform random points of the ball of ``radius`` around the origin."""
        rng = np.random.default_rng(seed)
        directions = rng.normal(size=(count, 3))
        directions /= np.linalg.norm(directions, axis=1)[:, None]
        point_set = cls.__new__(cls)
        point_set.low, point_set.high = -radius, radius
        point_set._use(directions * (radius * rng.uniform(0.0, 1.0, count) ** (1.0 / 3.0))[:, None])
        return point_set

    def _use(self, xyz):
        from vtkmodules.util.numpy_support import numpy_to_vtk
        from vtkmodules.vtkCommonCore import vtkPoints

        self.xyz = np.ascontiguousarray(xyz)
        self.points = vtkPoints()
        self.points.SetData(numpy_to_vtk(self.xyz, deep=False))

    def __len__(self):
        return len(self.xyz)

    def truth(self, analytic):
        """Values (n) and gradients (n x 3) of a vtkBCCAnalyticField at the points."""
        coordinates = self.xyz.tolist()
        values = np.array([analytic.EvaluateAt(x, y, z) for x, y, z in coordinates])
        gradients = np.empty((len(coordinates), 3))
        g = [0.0, 0.0, 0.0]
        for n, x in enumerate(coordinates):
            analytic.EvaluateGradient(x, g)
            gradients[n] = g
        return values, gradients


def evaluate(interpolator, point_set, with_gradients):
    """(values, gradients or None) of ``interpolator`` at the points (one EvaluatePoints call)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkDoubleArray

    values = vtkDoubleArray()
    gradients = vtkDoubleArray() if with_gradients else None
    interpolator.EvaluatePoints(point_set.points, values, gradients)
    return vtk_to_numpy(values), (vtk_to_numpy(gradients) if with_gradients else None)


class ImageProbe:
    """vtkImageProbeFilter with a trilinear vtkImageInterpolator over a Cartesian volume."""

    def __init__(self, volume, point_set):
        from vtkmodules.vtkCommonDataModel import vtkPolyData
        from vtkmodules.vtkImagingCore import vtkImageInterpolator, vtkImageProbeFilter

        cloud = vtkPolyData()
        cloud.SetPoints(point_set.points)
        interpolator = vtkImageInterpolator()
        interpolator.SetInterpolationModeToLinear()
        self.probe = vtkImageProbeFilter()
        self.probe.SetInputData(cloud)
        self.probe.SetSourceData(volume)
        self.probe.SetInterpolator(interpolator)

    def run(self):
        self.probe.Modified()
        bccio.run_algorithm(self.probe, "vtkImageProbeFilter failed")

    def values(self):
        from vtkmodules.util.numpy_support import vtk_to_numpy

        self.run()
        data = self.probe.GetOutput().GetPointData()
        values = vtk_to_numpy(data.GetScalars()).astype(float)
        valid = vtk_to_numpy(data.GetArray("MaskScalars")).astype(bool)
        return np.where(valid, values, np.nan)


def median_rate(run, count, repeats):
    """Million evaluations per second: ``count`` over the median wall time of ``repeats`` runs."""
    run()  # warm the caches and the thread pool
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        times.append(time.perf_counter() - start)
    return count / statistics.median(times) / 1e6


# ----------------------------------------------------------------------------
# Error statistics
def value_errors(values, truth):
    """RMS and max |error| over the finite values; the count of non-finite ones."""
    error = values - truth
    finite = np.isfinite(error)
    if not finite.any():
        return {"rms": math.nan, "max": math.nan, "nonfinite": int(error.size)}
    return {"rms": float(np.sqrt(np.mean(error[finite] ** 2))),
            "max": float(np.max(np.abs(error[finite]))),
            "nonfinite": int(np.count_nonzero(~finite))}


def angle_errors(gradients, truth):
    """Mean and RMS angle (degrees) between reconstructed and analytic gradients.

    Only where the analytic gradient is significant (|grad f| >= 0.1 max |grad f|
    over the points); a vanishing or non-finite reconstructed gradient counts as
    undefined there. None when the scheme gives no gradient at most such points.
    """
    magnitude = np.linalg.norm(truth, axis=1)
    significant = magnitude >= 0.1 * magnitude.max()
    reconstructed = np.linalg.norm(gradients, axis=1)
    usable = significant & np.isfinite(reconstructed) & (reconstructed > 1e-12)
    if np.count_nonzero(usable) < 0.5 * np.count_nonzero(significant):
        return None
    cosine = np.sum(gradients[usable] * truth[usable], axis=1) / (
        reconstructed[usable] * magnitude[usable])
    angles = np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))
    return {"mean": float(angles.mean()), "rms": float(np.sqrt(np.mean(angles ** 2))),
            "points": int(np.count_nonzero(usable))}


# ----------------------------------------------------------------------------
# Ray casting
def camera_for(bounds, direction=VIEW_DIRECTION):
    """An orthographic vtkCamera looking along ``direction`` at the whole box ``bounds``."""
    return harness.orthographic_camera(bounds, direction, VIEW_UP)


def volume_property(low, peak, high, sample_distance):
    """Post-classification of one shaded iso-layer around ``peak`` in the value range [low, high]."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty

    width = 0.06 * (high - low)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(low, 0.0)
    opacity.AddPoint(peak - width, 0.0)
    opacity.AddPoint(peak, 0.6)
    opacity.AddPoint(peak + width, 0.0)
    opacity.AddPoint(high, 0.0)
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(low, 0.23, 0.30, 0.75)
    colour.AddRGBPoint(peak, 0.86, 0.86, 0.86)
    colour.AddRGBPoint(high, 0.71, 0.02, 0.15)
    prop = vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(sample_distance)
    prop.ShadeOn()
    prop.SetAmbient(0.25)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.3)
    prop.SetSpecularPower(20.0)
    return prop


class RayCaster:
    """vtkBCCRayCastMapper.RenderToImage with one camera, property and sample distance."""

    def __init__(self, rendering, bounds, prop, sample_distance, size):
        self.rendering = rendering
        self.camera = camera_for(bounds)
        self.prop = prop
        self.sample_distance = sample_distance
        self.size = size

    def render(self, volume, interpolator=None, analytic=None):
        """(RGB image (size x size x 3, floats in [0, 1]), seconds)."""
        mapper = self.rendering.vtkBCCRayCastMapper()
        mapper.SetInputData(volume)
        mapper.SetSampleDistance(self.sample_distance)
        # Each scheme is shaded with its own derivative (the image measures the scheme), not
        # with the mapper's default estimate (docs/shading.md).
        mapper.SetGradientSourceToInterpolator()
        if interpolator is not None:
            mapper.SetInterpolator(interpolator)
        if analytic is not None:
            mapper.SetAnalyticField(analytic)
        return harness.render_to_image(mapper, self.camera, self.size, self.prop)


# ----------------------------------------------------------------------------
# The measurements
@dataclass
class Row:
    """One scheme on one volume of one field."""
    field: str
    lattice: str
    dims: tuple
    scheme: str
    rms: float
    max: float
    nonfinite: int
    angle: dict = None
    rate_1: float = None
    rate_all: float = None
    psnr: float = None

    @property
    def volume(self):
        return "%s %s" % (self.lattice.upper(), "x".join(map(str, self.dims)))

    @property
    def samples(self):
        return int(np.prod(self.dims))


@dataclass
class Results:
    settings: Settings
    schemes: list
    missing_schemes: list
    domain: tuple
    rows: list = dataclass_field(default_factory=list)
    images: dict = dataclass_field(default_factory=dict)    # (field, volume) -> [(scheme, image, psnr)]
    timings: dict = dataclass_field(default_factory=dict)   # dataset -> {scheme: seconds}
    notes: list = dataclass_field(default_factory=list)
    seconds: float = 0.0
    popping: list = dataclass_field(default_factory=list)   # [(scheme, psnr, image_a, image_b)]
    chirp_ball: tuple = None  # (bcc scheme, RMS, cc scheme, RMS) in the domain's inscribed ball
    # the composed benchmarks that ran (vtkbcc.benchmarks.report): [(title, text, summary rows)]
    summaries: list = dataclass_field(default_factory=list)


def _volumes(settings):
    """The distinct (lattice, dims) of the chosen pairings, Cartesian first."""
    result = []
    for key in settings.pairings:
        pairing = PAIRINGS_BY_KEY[key]
        for entry in (("cc", pairing.cc), ("bcc", pairing.bcc)):
            if entry not in result:
                result.append(entry)
    return sorted(result, key=lambda v: (v[0] != "cc", -int(np.prod(v[1]))))


def _check_settings(settings, schemes):
    for key in settings.pairings:
        if key not in PAIRINGS_BY_KEY:
            raise ReportError("unknown pairing %r (known: %s)" % (key, ", ".join(PAIRINGS_BY_KEY)))
    for key in settings.fields:
        if key not in FIELDS:
            raise ReportError("unknown field %r (known: %s)" % (key, ", ".join(FIELDS)))
    known = [name for name, _ in schemes] + [VTK_REFERENCE]
    for name in settings.schemes:
        if name not in known:
            raise ReportError("unknown scheme %r (this build has: %s)" % (name, ", ".join(known)))
    if settings.points < 1000:
        raise ReportError("--points must be at least 1000, got %d" % settings.points)
    if not settings.pairings or not settings.fields:
        raise ReportError("the report needs at least one pairing and one field")


def _plan(settings):
    """(built schemes, chosen names, name -> is BCC, volumes) of a run; ReportError for bad
    settings."""
    built = available_schemes()
    _check_settings(settings, built)
    every = [name for name, _ in built] + [VTK_REFERENCE]
    chosen = [n for n in every if not settings.schemes or n in settings.schemes]
    is_bcc = dict(built)
    is_bcc[VTK_REFERENCE] = False
    return built, chosen, is_bcc, _volumes(settings)


def _image_weight(settings):
    return COST_IMAGE * (settings.image_size / 160.0) ** 2


def _scheme_weight(settings, first_field):
    """Seconds (reference machine) of one scheme on one volume of one field."""
    millions = settings.points / 1e6
    weight = COST_STEP + COST_EVALUATE * millions + _image_weight(settings)
    if first_field:  # the throughput: 1 + repeats runs on one thread and on all
        weight += 2 * (settings.repeats + 1) * COST_THROUGHPUT * millions
    return weight


def _raycast_schemes(chosen):
    schemes = [n for n in chosen if n != VTK_REFERENCE]
    if RAYCAST_REFERENCE not in schemes:
        schemes.insert(0, RAYCAST_REFERENCE)
    return schemes


def _raycast_weight(settings):
    """Seconds (reference machine) of the ray-casting timings of one scheme on one data set."""
    repeats = max(1, min(settings.repeats, 3))
    return COST_STEP + (repeats + 1) * COST_RAYCAST * (settings.timing_image_size / 256.0) ** 2


def estimate_seconds(settings, extras=False):
    """Estimated seconds of measure(settings) on the reference machine; with ``extras``, of
    run(settings) (the popping and chirp-in-the-ball measurements too)."""
    _, chosen, is_bcc, volumes = _plan(settings)
    millions = settings.points / 1e6
    total = 0.0
    for f_index, _ in enumerate(settings.fields):
        total += COST_TRUTH * millions + _image_weight(settings)
        for lattice, _dims in volumes:
            count = sum(1 for n in chosen if is_bcc[n] == (lattice == "bcc"))
            total += count * _scheme_weight(settings, f_index == 0)
    if settings.raycast_timings:
        datasets = len(TIMING_DATASETS) if settings.data_dir else 1
        total += datasets * len(_raycast_schemes(chosen)) * _raycast_weight(settings)
    if extras:
        total += 2 * len(POPPING_SCHEMES) * _image_weight(settings)
        if "chirp" in settings.fields:
            total += COST_TRUTH * millions + 2 * COST_EVALUATE * millions
    return total


def measure(settings, log=print, progress=None):
    """Run every measurement of ``settings``; returns the Results. ``progress``: the
    harness.Progress of a larger run (default: one of its own, announced and closed here)."""
    started = time.perf_counter()
    built, chosen, is_bcc, volumes = _plan(settings)
    own = progress is None
    if own:
        progress = harness.Progress("reconstruction schemes", estimate_seconds(settings), log)
        progress.start()
    factory = vtkBCCInterpolatorFactory
    missing = [factory.GetSchemeName(n) for n in range(factory.GetNumberOfSchemes())
               if factory.GetSchemeName(n) not in is_bcc]
    threads = settings.threads or harness.all_threads()
    constants = [harness.lattice_constant(lattice, dims) for lattice, dims in volumes]
    margin = DOMAIN_MARGIN * max(constants)
    point_set = PointSet(settings.points, -1.0 + margin, 1.0 - margin, settings.seed)
    results = Results(settings, chosen, missing, (-1.0 + margin, 1.0 - margin))
    sample_distance = 0.25 * min(constants)
    for f_index, field_key in enumerate(settings.fields):
        field_label = FIELDS[field_key][1]
        truth = None
        for lattice, dims in volumes:
            volume, analytic = sample_field(field_key, lattice, dims)
            if truth is None:
                progress.step("%s: analytic values and gradients at %d points"
                              % (field_label, len(point_set)),
                              COST_TRUTH * settings.points / 1e6 + _image_weight(settings))
                truth = point_set.truth(analytic)
                value_range = volume.GetPointData().GetScalars().GetRange()
                prop = volume_property(value_range[0], FIELDS[field_key][2], value_range[1],
                                       sample_distance)
                caster = RayCaster(vtkBCCRendering, (-1, 1, -1, 1, -1, 1), prop, sample_distance,
                                   settings.image_size)
                reference_image, _ = caster.render(volume, analytic=analytic)
            label = "%s %s" % (lattice.upper(), "x".join(map(str, dims)))
            sheet = results.images.setdefault((field_key, label), [("analytic", reference_image, None)])
            for name in chosen:
                if is_bcc[name] != (lattice == "bcc"):
                    continue
                progress.step("  %-16s %-30s" % (label, name),
                              _scheme_weight(settings, f_index == 0))
                if name == VTK_REFERENCE:
                    probe = ImageProbe(volume, point_set)
                    row = Row(field_key, lattice, dims, name, **value_errors(probe.values(), truth[0]))
                    if f_index == 0:
                        row.rate_1, row.rate_all = _rates(probe.run, len(point_set), settings,
                                                          threads)
                    results.rows.append(row)
                    continue
                interpolator = new_interpolator(name, volume)
                harness.set_threads(threads)
                values, gradients = evaluate(interpolator, point_set, True)
                row = Row(field_key, lattice, dims, name, **value_errors(values, truth[0]))
                row.angle = angle_errors(gradients, truth[1])
                if f_index == 0:  # throughput does not depend on the field: measure it once
                    def run():
                        evaluate(interpolator, point_set, False)
                    row.rate_1, row.rate_all = _rates(run, len(point_set), settings, threads)
                image, _ = caster.render(volume, interpolator=interpolator)
                row.psnr = psnr(image, reference_image)
                sheet.append((name, image, row.psnr))
                results.rows.append(row)
    _share_rates(results.rows)
    harness.set_threads(threads)
    if settings.raycast_timings:
        _raycast_timings(settings, results, chosen, is_bcc, progress)
    results.seconds = time.perf_counter() - started
    if own:
        progress.done()
    return results


def _rates(run, count, settings, threads):
    """(M evaluations/s on one thread, on ``threads``) of ``run``."""
    harness.set_threads(1)
    rate_1 = median_rate(run, count, settings.repeats)
    harness.set_threads(threads)
    return rate_1, median_rate(run, count, settings.repeats)


def _share_rates(rows):
    """Copy the throughput measured on the first field to the other fields' rows."""
    measured = {(r.lattice, r.dims, r.scheme): r for r in rows if r.rate_1 is not None}
    for r in rows:
        if r.rate_1 is None and (r.lattice, r.dims, r.scheme) in measured:
            source = measured[(r.lattice, r.dims, r.scheme)]
            r.rate_1, r.rate_all = source.rate_1, source.rate_all


def _timing_volumes(settings, key, filename):
    """(CC volume, BCC volume, value range, TF peak) of one ray-casting timing data set."""
    if filename is None:
        cc, _ = sample_field("sphere", "cc", (64, 64, 64))
        bcc, _ = sample_field("sphere", "bcc", (45, 45, 90))
        low, high = cc.GetPointData().GetScalars().GetRange()
        return cc, bcc, (low, high), 0.0
    cc, bcc = harness.data_volumes(settings.data_dir, filename)
    low, high = cc.GetPointData().GetScalars().GetRange()
    return cc, bcc, (low, high), low + 0.4 * (high - low)


def _raycast_timings(settings, results, chosen, is_bcc, progress):
    datasets = list(TIMING_DATASETS)
    if settings.data_dir is None:
        datasets = [d for d in datasets if d[2] is None]
        results.notes.append("no Testing/Data folder (--data DIR or $BCC_DATA_DIR): "
                             "Fuel and neghip timings skipped")
    schemes = _raycast_schemes(chosen)
    repeats = max(1, min(settings.repeats, 3))
    for key, label, filename in datasets:
        cc, bcc, (low, high), peak = _timing_volumes(settings, key, filename)
        bounds = cc.GetBounds()
        spacing = min(cc.GetSpacing())
        prop = volume_property(low, peak, high, 0.5 * spacing)
        caster = RayCaster(vtkBCCRendering, bounds, prop, 0.5 * spacing, settings.timing_image_size)
        seconds = {}
        for name in schemes:
            volume = bcc if is_bcc.get(name, False) else cc
            progress.step("  ray-casting %-8s %s" % (key, name), _raycast_weight(settings))
            interpolator = new_interpolator(name, volume)
            caster.render(volume, interpolator=interpolator)  # warm-up
            seconds[name] = statistics.median(
                caster.render(volume, interpolator=interpolator)[1] for _ in range(repeats))
        results.timings[key] = seconds


# ----------------------------------------------------------------------------
# Targets (a benchmark: reported, never asserted)
def targets(results):
    """[(target, measured text, PASS / MISS / n/a)] of the issue's four targets."""
    rows = results.rows
    if TARGET_PAIRING in results.settings.pairings:
        pairing = PAIRINGS_BY_KEY[TARGET_PAIRING]
    else:
        pairing = PAIRINGS_BY_KEY[results.settings.pairings[0]]
    where = " (%s)" % pairing.title
    first_field = results.settings.fields[0]

    def rate(lattice, dims, scheme):
        for r in rows:
            if (r.field, r.lattice, r.dims, r.scheme) == (first_field, lattice, tuple(dims), scheme):
                return r.rate_1
        return None

    reference = rate("cc", pairing.cc, VTK_REFERENCE)
    checks = []

    def speed(target, scheme, bound, faster):
        value = rate("bcc", pairing.bcc, harness.canonical_scheme(scheme))
        if reference is None or value is None:
            checks.append((target + where, "not measured", "n/a"))
            return
        slowdown = reference / value
        ok = slowdown < 1.0 if faster else slowdown <= bound
        checks.append((target + where, "%.2fx the time per point of %s (%.1f vs %.1f M/s, 1 thread)"
                       % (slowdown, VTK_REFERENCE, value, reference), "PASS" if ok else "MISS"))

    speed("alternating-sheared-trilinear within 1.25x of vtkImageInterpolator per point",
          "alternating-sheared-trilinear", 1.25, False)
    speed("bilinear faster than vtkImageInterpolator", "bilinear", None, True)
    speed("barycentric faster than vtkImageInterpolator", "barycentric", None, True)
    speed("quintic-box-spline within 6x of vtkImageInterpolator", "quintic-box-spline", 6.0, False)
    if "chirp" in results.settings.fields:
        chirp = [r for r in rows if r.field == "chirp" and math.isfinite(r.rms)]
        bcc = [r for r in chirp if r.lattice == "bcc" and r.dims == tuple(pairing.bcc)]
        cc = [r for r in chirp if r.lattice == "cc" and r.dims == tuple(pairing.cc)]
        if bcc and cc:
            best_bcc = min(bcc, key=lambda r: r.rms)
            best_cc = min(cc, key=lambda r: r.rms)
            checks.append(("best BCC RMS on the chirp <= best CC RMS" + where,
                           "%s %.4g vs %s %.4g" % (best_bcc.scheme, best_bcc.rms, best_cc.scheme,
                                                   best_cc.rms),
                           "PASS" if best_bcc.rms <= best_cc.rms else "MISS"))
        if results.chirp_ball:
            b_name, b_rms, c_name, c_rms = results.chirp_ball
            checks.append(("supplement: the same in the ball inscribed in the common domain"
                           + where, "%s %.4g vs %s %.4g" % (b_name, b_rms, c_name, c_rms),
                           "PASS" if b_rms <= c_rms else "MISS"))
    else:
        checks.append(("best BCC RMS on the chirp <= best CC RMS", "chirp not measured", "n/a"))
    return checks


# ----------------------------------------------------------------------------
# Writing it down
def error_table(results, field_key):
    """The markdown table of one field: every volume and scheme."""
    threads = results.settings.threads or harness.all_threads()
    header = ["volume", "samples", "scheme", "RMS error", "max error", "angle mean (deg)",
              "angle RMS (deg)", "M evals/s 1 thread", "M evals/s %d threads" % threads,
              "PSNR (dB)"]
    lines = []
    for r in results.rows:
        if r.field != field_key:
            continue
        lines.append([r.volume, r.samples, r.scheme, format_number(r.rms), format_number(r.max),
                      format_number(r.angle and r.angle["mean"], 3),
                      format_number(r.angle and r.angle["rms"], 3), format_number(r.rate_1, 3),
                      format_number(r.rate_all, 3), format_number(r.psnr, 3)])
    return markdown_table(header, lines)


def thesis_ratios(half):
    """Scheme -> (Cube, Fuel, Device) ratios to CC trilinear within one half of Table 7.2."""
    table = THESIS_TABLE_7_2[half]
    base = table["cc-trilinear"]
    return {name: tuple(t / b for t, b in zip(times, base)) for name, times in table.items()}


def timing_table(results):
    if not results.timings:
        return None
    keys = list(results.timings)
    # the thesis's names as the factory spells them (an alias maps to its scheme's name)
    upper, lower = ({harness.canonical_scheme(name): ratios
                     for name, ratios in thesis_ratios(half).items()} for half in ("upper", "lower"))
    header = (["scheme"] + ["%s s" % k for k in keys] + ["%s ratio" % k for k in keys]
              + ["thesis Cube", "thesis Fuel", "thesis Device"])
    names = []
    for seconds in results.timings.values():
        names += [n for n in seconds if n not in names]
    lines = []
    for name in names:
        line = [name]
        line += [format_number(results.timings[k].get(name), 3) for k in keys]
        line += [format_number(results.timings[k][name] / results.timings[k][RAYCAST_REFERENCE], 3)
                 if name in results.timings[k] else "-" for k in keys]
        thesis = upper.get(name) or lower.get(name)
        if name in upper and name in lower and name != RAYCAST_REFERENCE:
            line += ["%.3f / %.3f" % (upper[name][c], lower[name][c]) for c in range(3)]
        elif thesis is not None:
            line += ["%.3f" % v for v in thesis]
        else:
            line += ["-"] * 3
        lines.append(line)
    return markdown_table(header, lines)


#: Two views 1 degree apart on either side of the bisector of the x and z
#: axes: the principal view axis (and so the plane stack of the view-dependent
#: schemes) switches from z to x between them.
POPPING_VIEWS = tuple((math.sin(math.radians(a)), 0.15, math.cos(math.radians(a)))
                      for a in (44.5, 45.5))
POPPING_SCHEMES = ("sheared-trilinear", "bilinear-spatial", "barycentric")
POPPING_FIELD = "marschner-lobb"


def measure_popping(settings, results, progress):
    """Ray-cast Marschner-Lobb on BCC 45x45x90 from the two POPPING_VIEWS with view-dependent
    and view-independent schemes; the PSNR between the two images shows the jump (popping) of
    the view-dependent ones when the principal axis changes (thesis sec. 3.5)."""
    built = dict(available_schemes())
    volume, _ = sample_field(POPPING_FIELD, "bcc", (45, 45, 90))
    low, high = volume.GetPointData().GetScalars().GetRange()
    sample_distance = 0.25 * harness.lattice_constant("bcc", (45, 45, 90))
    prop = volume_property(low, low + 0.5 * (high - low), high, sample_distance)
    for name in map(harness.canonical_scheme, POPPING_SCHEMES):
        if name not in built:
            continue
        progress.step("  popping: %s" % name, 2 * _image_weight(settings))
        images = []
        for direction in POPPING_VIEWS:
            caster = RayCaster(vtkBCCRendering, volume.GetBounds(), prop, sample_distance,
                               settings.image_size)
            caster.camera = camera_for(volume.GetBounds(), direction)
            image, _ = caster.render(volume, new_interpolator(name, volume))
            images.append(image)
        value = psnr(images[0], images[1])
        results.popping.append((name, value, images[0], images[1]))
        progress.log("  popping: %-28s PSNR between the two views %.1f dB" % (name, value))


def _best_chirp_schemes(results, pairing):
    chirp = [r for r in results.rows if r.field == "chirp" and math.isfinite(r.rms)]
    bcc = [r for r in chirp if r.lattice == "bcc" and r.dims == tuple(pairing.bcc)]
    cc = [r for r in chirp if r.lattice == "cc" and r.dims == tuple(pairing.cc)]
    if not bcc or not cc:
        return None, None
    return min(bcc, key=lambda r: r.rms), min(cc, key=lambda r: r.rms)


def measure_chirp_in_ball(settings, results, progress):
    """RMS of the best BCC and best CC chirp schemes at random points of the ball inscribed in
    the common domain. In the cube the chirp's highest frequencies sit in the corners, where
    its wave vector points along a cube diagonal: the direction in which the Cartesian
    passband (a cube) reaches furthest. The ball removes that anisotropic advantage."""
    if "chirp" not in settings.fields:
        return
    pairing = PAIRINGS_BY_KEY[TARGET_PAIRING if TARGET_PAIRING in settings.pairings
                              else settings.pairings[0]]
    best_bcc, best_cc = _best_chirp_schemes(results, pairing)
    if best_bcc is None:
        return
    radius = results.domain[1]
    progress.step("  chirp in the inscribed ball: %s and %s" % (best_bcc.scheme, best_cc.scheme),
                  (COST_TRUTH + 2 * COST_EVALUATE) * settings.points / 1e6)
    point_set = PointSet.in_ball(settings.points, radius, settings.seed + 1)
    figures = []
    for row in (best_bcc, best_cc):
        volume, analytic = sample_field("chirp", row.lattice, row.dims)
        values, _ = evaluate(new_interpolator(row.scheme, volume), point_set, False)
        truth, _ = point_set.truth(analytic)
        figures += [row.scheme, float(np.sqrt(np.mean((values - truth) ** 2)))]
    results.chirp_ball = tuple(figures)
    progress.log("  chirp in the inscribed ball (r = %.4f): %s %.4g vs %s %.4g"
        % ((radius,) + results.chirp_ball))


def popping_table(results):
    lines = []
    for name, value, _, _ in results.popping:
        dependent = name != harness.canonical_scheme("barycentric")
        lines.append([name, "yes" if dependent else "no", format_number(value, 3)])
    return markdown_table(["scheme", "view-dependent", "PSNR between the two views (dB)"], lines)


def popping_figure(results, path):
    """The two views and their difference per scheme of the popping measurement."""
    rows = []
    for name, value, a, b in results.popping:
        rows.append([(a, "%s\nview at 44.5 deg" % name), (b, "%s\nview at 45.5 deg" % name),
                     (np.abs(a - b) * 4.0, "%s, %s dB\n|difference| x 4"
                      % (name, format_number(value, 3)))])
    return harness.image_grid(rows, path, "Popping when the principal view axis changes (z -> x)",
                              cell=(2.2, 2.3))


def markdown_report(results, command=None):
    s = results.settings
    text = harness.markdown_heading("Speed against error of the reconstruction schemes", command)
    text += [
        "%d uniform random points in the common domain [%.4f, %.4f]^3 (the box [-1, 1]^3 shrunk "
        "by 2.5 coarsest lattice constants: no kernel of finite support leaves the samples), seed %d. Errors are against the analytic field "
        "(vtkBCCAnalyticField); the angle is between the reconstruction's gradient and the "
        "analytic gradient where |grad f| >= 0.1 max |grad f| ('-': the scheme gives no gradient). "
        "Throughput: values only, one EvaluatePoints() call over all points (the copy of the points "
        "included), median of %d runs, vtkSMPTools STDThread backend; %s runs vtkImageProbeFilter "
        "(trilinear) over the same points. View-dependent schemes use the view direction %s."
        % (s.points, results.domain[0], results.domain[1], s.seed, s.repeats, VTK_REFERENCE,
           VIEW_DIRECTION), "",
        "PSNR: vtkBCCRayCastMapper.RenderToImage (%dx%d, orthographic, shaded iso-layer, one "
        "sample distance for every image) against the same ray caster on the analytic field." % (
            s.image_size, s.image_size), "",
        "Pairings:", ""]
    text += ["- %s: %s" % (PAIRINGS_BY_KEY[k].title, PAIRINGS_BY_KEY[k].why) for k in s.pairings]
    text.append("")
    for field_key in s.fields:
        text += ["## %s" % FIELDS[field_key][1], "", error_table(results, field_key), ""]
    text += ["## Targets (benchmark, not tests)", "",
             markdown_table(["target", "measured", "result"], targets(results)), ""]
    if results.chirp_ball:
        text += ["The chirp's highest frequencies lie in the corners of the cube domain, where its "
                 "wave vector points along a cube diagonal, the direction in which the Cartesian "
                 "passband (a cube) reaches furthest (sqrt(3) times its axis extent); the BCC "
                 "passband is the more isotropic rhombic dodecahedron. The supplementary row "
                 "measures both best schemes at random points of the inscribed ball instead.", ""]
    timing = timing_table(results)
    text += ["## Ray-casting time relative to CC trilinear", ""]
    if timing:
        text += [
            "vtkBCCRayCastMapper.RenderToImage, %dx%d pixels, one sample distance (half the "
            "Cartesian spacing) for every scheme, median of runs. BCC volumes: the Cartesian "
            "64^3 resampled to 45x45x90 (vtkBCCResampleFromCartesian, trilinear); the sphere "
            "field sampled on CC 64^3 and BCC 45x45x90. Thesis columns: Mattausch 2003, "
            "sec. 7.3.2, Table 7.2, each time divided by the CC trilinear time of its half "
            "(upper / lower half: the sample distance of the bilinear / simplified trilinear "
            "interpolator; 512x512 pixels, Athlon 2.2 GHz); its real data set is Device, ours "
            "neghip." % (s.timing_image_size, s.timing_image_size), "", timing, ""]
    if results.popping:
        text += ["## Popping at a change of the principal view axis", "",
                 "Marschner-Lobb on BCC 45x45x90 ray-cast from two views 1 degree apart on either "
                 "side of the bisector of the x and z axes (%s and %s): the view-dependent "
                 "schemes switch their plane stack from z to x between them (thesis sec. 3.5), "
                 "so their images jump; a view-independent scheme changes only by the 1 degree "
                 "rotation. Lower PSNR = larger change; popping.png shows the images." % (
                     tuple(round(c, 3) for c in POPPING_VIEWS[0]),
                     tuple(round(c, 3) for c in POPPING_VIEWS[1])), "",
                 popping_table(results), ""]
    for title, summary, rows in results.summaries:
        text += ["## %s" % title, "", summary, "",
                 markdown_table(["target", "measured", "result"], rows), ""]
    text += ["- %s" % note for note in results.notes]
    if results.missing_schemes:
        text.append("- schemes not in this build's factory: %s" % ", ".join(results.missing_schemes))
    text += ["", "Machine: %s; %.0f s in all. Times are for context only." % (
        harness.machine_summary(), results.seconds), ""]
    return "\n".join(text)


def scatter_plot(results, path):
    """Speed against error: M evals/s (all threads) against RMS error, one panel per field."""
    plt = harness.pyplot()
    fields = results.settings.fields
    fig, axes = plt.subplots(1, len(fields), figsize=(5.5 * len(fields), 4.8), squeeze=False,
                             constrained_layout=True)
    volumes = sorted({r.volume for r in results.rows})
    colours = dict(zip(volumes, plt.cm.tab10.colors))
    for ax, field_key in zip(axes[0], fields):
        for r in results.rows:
            if r.field != field_key or r.rate_all is None or not math.isfinite(r.rms) or r.rms <= 0:
                continue
            marker = "o" if r.lattice == "bcc" else "s"
            ax.scatter(r.rate_all, r.rms, marker=marker, color=colours[r.volume],
                       edgecolors="k", linewidths=0.5, s=40)
            ax.annotate(r.scheme, (r.rate_all, r.rms), fontsize=6, xytext=(3, 2),
                        textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("M evaluations / s (%d threads)"
                      % (results.settings.threads or harness.all_threads()))
        ax.set_ylabel("RMS error")
        ax.set_title(FIELDS[field_key][1])
        ax.grid(True, which="both", alpha=0.3)
    handles = [plt.Line2D([], [], marker="o" if v.startswith("BCC") else "s", linestyle="",
                          color=colours[v], markeredgecolor="k", label=v) for v in volumes]
    axes[0][0].legend(handles=handles, loc="best", fontsize=7)
    fig.suptitle("Speed against error (circles BCC, squares CC)")
    fig.savefig(path, dpi=110)
    plt.close(fig)


def image_sheet(results, path):
    """The ray-cast images of the first pairing's volumes, one row per field and lattice."""
    pairing = PAIRINGS_BY_KEY[results.settings.pairings[0]]
    labels = ["CC %s" % "x".join(map(str, pairing.cc)), "BCC %s" % "x".join(map(str, pairing.bcc))]
    rows = []
    keys = [(f, v) for f in results.settings.fields for v in labels if (f, v) in results.images]
    for key in keys:
        rows.append([(image, "%s\n%s (truth)" % (FIELDS[key[0]][1], key[1]) if value is None
                      else "%s\n%s dB" % (name, format_number(value, 3)))
                     for name, image, value in results.images[key]])
    return harness.image_grid(
        rows, path, "vtkBCCRayCastMapper images, %s; PSNR against the analytic field"
        % pairing.title, cell=(1.9, 2.1))


def as_json(results):
    """Every figure of the run (what results.json holds)."""
    return harness.json_clean({
        "settings": harness.settings_json(results.settings),
        "domain": list(results.domain),
        "schemes": results.schemes,
        "missing_schemes": results.missing_schemes,
        "rows": [{"field": r.field, "lattice": r.lattice, "dims": list(r.dims), "scheme": r.scheme,
                  "rms": r.rms, "max": r.max, "nonfinite": r.nonfinite,
                  "angle": r.angle, "rate_1": r.rate_1, "rate_all": r.rate_all,
                  "psnr": r.psnr} for r in results.rows],
        "timings": results.timings,
        "targets": targets(results),
        "notes": results.notes,
        "seconds": results.seconds,
    })


def write_report(results, out, command=None):
    """Write report.md, results.json, speed_vs_error.png, images.png and (when measured)
    popping.png to ``out``; the file names."""
    return harness.write_outputs(
        out, ("report.md", markdown_report(results, command)), ("results.json", as_json(results)),
        [("speed_vs_error.png", lambda path: scatter_plot(results, path)),
         ("images.png", lambda path: image_sheet(results, path)),
         ("popping.png", lambda path: popping_figure(results, path))])


def measure_all(settings, log=print, progress=None):
    """measure(), then the popping and chirp-in-the-ball measurements; the Results."""
    own = progress is None
    if own:
        progress = harness.Progress("reconstruction schemes",
                                    estimate_seconds(settings, extras=True), log).start()
    results = measure(settings, log=log, progress=progress)
    measure_popping(settings, results, progress)
    measure_chirp_in_ball(settings, results, progress)
    if own:
        progress.done()
    return results


def run(settings, out, log=print, command=None):
    """measure_all(), write the files to ``out`` and print the tables; returns the Results
    (vtkbcc.benchmarks.report.run adds the composed benchmarks)."""
    return harness.publish(measure_all(settings, log), out, write_report, markdown_report, log,
                           command)
