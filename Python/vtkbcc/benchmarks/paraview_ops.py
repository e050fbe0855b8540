"""ParaView's everyday operations on BCC volumes against the stock ones on the Cartesian original
(``python3 -m vtkbcc paraview-ops``; a benchmark, not a test).

For each volume (the MNI152 brain and the CT head when given, else Fuel and Neghip from
Testing/Data), the Cartesian (CC) original is resampled to the equivalent BCC lattice
(vtkBCCResampleFromCartesian, cubic B-spline, 0.707x the samples) and each operation runs twice,
through ParaView's own proxies in this process (paraview.simple, built-in session, the plugin
loaded): the stock operation on the CC original (Contour, Slice, Clip, Plot Over Line) and its BCC
counterpart on the BCC volume (BCC Contour, BCC Slice, BCC Clip, BCC Plot Over Line). Both are
timed as the VTK algorithm behind the proxy re-executing (Modified + Update), alternately, and
the median of the repetitions is kept.

Accuracy is measured against the CC data itself: at every output point of a BCC operation the CC
original is probed (trilinear, vtkProbeFilter) and compared with the output's value (for a
contour: with the iso value). The reference is the error of the BCC samples themselves against the
same probe at their positions, over the samples the output is reconstructed from: the two ends of
every lattice edge the cut crosses (the nearest and second neighbours, which hold the Delaunay
tetrahedra's edges; contour, slice), those plus the kept samples (clip), the
samples within one cube edge T of the line (plot over line). An operation that reconstructs
between the samples as the Delaunay tetrahedra do stays close to it (target: RMS <= 1.2x). The
whole volume's sample RMS is reported beside it. For Contour the surface areas of the BCC and CC
iso-surfaces are compared too (target: within 1%), with controls: marching tetrahedra on
the CC samples (the extraction's share of a difference, not the lattice's), the level sets of
the CC samples' trilinear and cubic B-spline interpolants on a grid twice as fine (how far
ParaView's Contour itself is from the level set of the function the BCC volume is sampled from)
and the Contour's area change when the iso value moves by 1% (how well the area is conditioned
at that iso value). Contour runs twice more with the same triangles and the vertices moved along
their cut edges: to the roots of the quintic box spline (BCC Contour's Scheme; ROOT_SCHEME) and
to the roots of each edge's cubic Hermite interpolant (BCC Contour's Vertex Placement, the
recommended setting; HERMITE), whose control is marching tetrahedra with the same Hermite
vertices on the CC samples.

Where a contour's area differs and from what: the interpolants' level sets are refined up to 8x
(REFINEMENTS, in slabs) and extrapolated to their limits, the converged references; BCC Contour
runs on BCC volumes sampled 2x and 4x finer from the same cubic B-spline (it converges to that
function's level set); each surface's area is split into its largest connected component and the
others and into blocks of the grid by how steep the Contour is there; ParaView's own triangles
with Hermite vertices separate the vertex placement from the tetrahedra; and the BCC Delaunay
tetrahedra regrouped into octahedra, each split along any of its three diagonals, bound what any
topology choice inside the lattice can do to the area (_bcc_octahedra_areas).

Fast operations are repeated until each side has run at least MIN_TIMED_SECONDS in all (at most
MAX_REPEATS times), so that the medians of small volumes are not those of three noisy runs.

Targets: BCC Contour <= 1.5x ParaView's Contour on the CC original; BCC Slice, BCC Clip
and BCC Plot Over Line <= 1.5x their stock counterparts.

Outputs in the output folder: paraview_ops.md (the tables), paraview_ops.json (every figure) and
paraview_ops.png (time ratio and error ratio per operation and volume).
"""
import dataclasses
import math
import os
import statistics
import time
from dataclasses import dataclass, field as dataclass_field

import numpy as np

from . import harness
from .harness import format_ms, format_number, markdown_table
from .registry import Command, option, positive_int

#: (key, stock proxy, BCC proxy, what is compared)
OPERATIONS = (
    ("contour", "Contour", "BCCContour", "iso-surface"),
    ("slice", "Slice", "BCCSlice", "oblique plane through the centre"),
    ("clip", "Clip", "BCCClip", "oblique plane through the centre"),
    ("plot-over-line", "PlotOverLine", "BCCPlotOverLine", "diagonal of the bounds, 1000 segments"),
)
OPERATION_KEYS = tuple(o[0] for o in OPERATIONS)
#: the Testing/Data volumes used without --brain/--head
DATA_FILES = ("fuel_64x64x64_uint8.nhdr", "neghip_64x64x64_uint8.nhdr")
#: iso values per volume key: the CT head's skin (500) and bone (1150), the values of VTK's
#: Medical examples for this scan; otherwise the fraction DEFAULT_ISO_FRACTION of the range
ISO_VALUES = {"head": (500.0, 1150.0)}
DEFAULT_ISO_FRACTION = 0.35
PLANE_NORMAL = (0.3, 0.4, 0.866)
TIME_TARGET = 1.5
RMS_TARGET = 1.2
AREA_TARGET = 0.01

SUMMARY_TITLE = "ParaView operations"
SUMMARY_TEXT = ("Contour, Slice, Clip and Plot Over Line: the BCC filters on the BCC volume against "
                "ParaView's stock filters on the Cartesian original (time ratio, accuracy against "
                "the CC data at the output's points).")

COMMAND = Command(
    "paraview-ops", help="BCC Contour/Slice/Clip/Plot Over Line against ParaView's on CC",
    description="ParaView's Contour, Slice, Clip and Plot Over Line on the Cartesian original "
                "against the plugin's BCC Contour, BCC Slice, BCC Clip and BCC Plot Over Line "
                "on its equivalent BCC resampling (0.707x the samples), through ParaView's "
                "proxies in this process: time ratios (medians, stock and BCC alternated) and "
                "the accuracy of every BCC output against the CC data probed at its points, "
                "beside the BCC samples' own error. Writes paraview_ops.md, paraview_ops.json "
                "and paraview_ops.png. Without --brain/--head it runs on Fuel and Neghip.",
    epilog="Example: python3 -m vtkbcc paraview-ops --out ops --brain "
           "../shared/data/volumes/mni152_t1_197x233x189_uint8.nhdr --head "
           "../shared/data/volumes/headsq_quarter_64x64x93_int16.nhdr",
    quick="one execution each",
    data="folder with Fuel and Neghip (used without --brain/--head)",
    data_unless=("brain", "head"))


@dataclass
class Settings:
    """What one run measures (defaults: the full benchmark)."""
    repeats: int = option(3, "timed executions per operation and side (default 3)",
                          type=positive_int, metavar="N")
    operations: tuple = option(OPERATION_KEYS, "among contour, slice, clip, plot-over-line "
                               "(default all)", nargs="+", metavar="OP")
    # the MNI152 .nhdr (197x233x189); None or absent: skipped
    brain: str = option(None, "the MNI152 brain (197x233x189)", metavar="NHDR")
    # a CT head .nhdr; None or absent: skipped
    head: str = option(None, "a CT head volume", metavar="NHDR")
    data_dir: str = None       # Testing/Data (Fuel, Neghip) when neither is given
    # BCCVolume.so (default: next to the package)
    plugin: str = option(None, "BCCVolume.so (default: beside the package, or "
                         "$BCC_PARAVIEW_PLUGIN)", metavar="SO")
    refinements: tuple = option(None, "refinement factors of the contour's level-set "
                                "references (default 2 4 8; --quick: 2 4)", nargs="+",
                                type=positive_int, metavar="K")
    quick: bool = False

    def __post_init__(self):
        if self.refinements is None:
            self.refinements = (2, 4) if self.quick else REFINEMENTS

    @classmethod
    def quick_settings(cls, **changes):
        """A quick look: one repetition, references refined up to 4x."""
        return dataclasses.replace(cls(repeats=1, quick=True), **changes)


@dataclass
class Results:
    settings: Settings
    machine: dict = dataclass_field(default_factory=dict)
    # volume key -> {"label", "cc_dims", "bcc_dims", "samples_rms", "iso"}
    volumes: dict = dataclass_field(default_factory=dict)
    # (volume key, operation key) -> dict of figures
    table: dict = dataclass_field(default_factory=dict)
    seconds: float = 0.0
    # {"stock": (VTK's SMP backend, threads), "bcc": (vtkBCCSMPTools' backend, threads)}
    threads: dict = dataclass_field(default_factory=dict)


def _volume_files(settings):
    files = []
    for key, path in (("brain", settings.brain), ("head", settings.head)):
        if path and os.path.exists(path):
            files.append((key, os.path.basename(path), path))
    if not files and settings.data_dir:
        for name in DATA_FILES:
            path = os.path.join(settings.data_dir, name)
            if os.path.exists(path):
                files.append((name.split("_")[0], name, path))
    return files


def estimate_seconds(settings):
    # contour: the default, the ROOT_SCHEME (its set-up included) and the HERMITE rows
    per_op = {"contour": 10.0, "slice": 0.5, "clip": 25.0, "plot-over-line": 35.0}
    total = 0.0
    for key, _, path in _volume_files(settings):
        scale = 1.0 if key in ("brain",) else 0.05
        total += 5.0 * scale + settings.repeats * scale * sum(
            per_op[o] for o in settings.operations)
        if "contour" in settings.operations:
            # the level-set references: about 0.5 us per fine sample, per iso value
            isos = len(ISO_VALUES.get(key, (None,)))
            samples = {"brain": 197 * 233 * 189, "head": 64 * 64 * 93}.get(key, 64 ** 3)
            total += isos * sum(0.5e-6 * samples * k ** 3 for k in settings.refinements
                                if samples * k ** 3 <= REFINED_MAX_POINTS)
    return max(total, 5.0)


def plugin_path(settings=None):
    """The BCCVolume plugin beside the package (build tree or install), or $BCC_PARAVIEW_PLUGIN."""
    if settings is not None and settings.plugin:
        return settings.plugin
    if os.environ.get("BCC_PARAVIEW_PLUGIN"):
        return os.environ["BCC_PARAVIEW_PLUGIN"]
    import vtkbcc
    lib = os.path.dirname(os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(vtkbcc.__file__)))))
    return os.path.join(lib, "paraview-5.11", "plugins", "BCCVolume", "BCCVolume.so")


def _check(settings):
    unknown = [o for o in settings.operations if o not in OPERATION_KEYS]
    if unknown:
        raise harness.BenchmarkError("unknown operation(s) %s; choose among %s"
                                     % (", ".join(unknown), ", ".join(OPERATION_KEYS)))
    if not _volume_files(settings):
        raise harness.BenchmarkError("no volume: give --brain or --head, or --data with "
                                     + " and ".join(DATA_FILES))
    if not os.path.exists(plugin_path(settings)):
        raise harness.BenchmarkError("the ParaView plugin is not at %s (set --plugin or "
                                     "$BCC_PARAVIEW_PLUGIN)" % plugin_path(settings))


# ----------------------------------------------------------------------------
# Geometry and accuracy
def _points(data):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    if data is None or data.GetNumberOfPoints() == 0:
        return np.zeros((0, 3))
    if data.IsA("vtkImageData"):
        from ..vtkBCCDataModel import vtkBCCImageData
        if vtkBCCImageData.HasLatticeDescription(data):
            bcc = vtkBCCImageData.SafeDownCast(data)
            if bcc is None:
                bcc = vtkBCCImageData()
                bcc.ShallowCopy(data)
            return _lattice_points(bcc)
    return vtk_to_numpy(data.GetPoints().GetData()).astype(float)


def _lattice_points(bcc):
    """The sample positions of a BCC volume (design.md's lattice), x fastest."""
    e = bcc.GetExtent()
    o = bcc.GetOrigin()
    s = bcc.GetSpacing()
    i = np.arange(e[0], e[1] + 1, dtype=float)
    j = np.arange(e[2], e[3] + 1, dtype=float)
    k = np.arange(e[4], e[5] + 1)
    kk, jj, ii = np.meshgrid(k, j, i, indexing="ij")
    p = (kk % 2) * 0.5
    return np.column_stack([(o[0] + (ii + p) * s[0]).ravel(), (o[1] + (jj + p) * s[1]).ravel(),
                            (o[2] + kk * s[2]).ravel()])


def _sample_grid(bcc, values):
    """``values`` (one per sample, x fastest) as a (nz, ny, nx) array and the parity of plane 0."""
    e = bcc.GetExtent()
    shape = (e[5] - e[4] + 1, e[3] - e[2] + 1, e[1] - e[0] + 1)
    return np.asarray(values).reshape(shape), e[4] % 2


def _cut_edge_ends(bcc, positive):
    """Samples at either end of a lattice edge whose ends differ in ``positive`` (one bool per
    sample, x fastest): the second neighbours along i, j and two planes along k, and the nearest
    neighbours on the next plane (odd planes are shifted by half a spacing in x and y)."""
    s, parity = _sample_grid(bcc, positive)
    mark = np.zeros_like(s, dtype=bool)

    def pair(a, b, mark_a, mark_b):
        m = a != b
        mark_a |= m
        mark_b |= m

    pair(s[:, :, 1:], s[:, :, :-1], mark[:, :, 1:], mark[:, :, :-1])
    pair(s[:, 1:, :], s[:, :-1, :], mark[:, 1:, :], mark[:, :-1, :])
    pair(s[2:], s[:-2], mark[2:], mark[:-2])
    ny, nx = s.shape[1:]
    for k in range(s.shape[0] - 1):
        even, odd = (k, k + 1) if (k + parity) % 2 == 0 else (k + 1, k)
        for dj in (0, 1):
            for di in (0, 1):
                # even-plane (i, j) neighbours odd-plane (i - di, j - dj)
                pair(s[even, dj:, di:], s[odd, :ny - dj, :nx - di],
                     mark[even, dj:, di:], mark[odd, :ny - dj, :nx - di])
    return mark.ravel()


def _reference_samples(okey, bcc, lattice, values, iso):
    """The samples an operation's output is reconstructed from (see the module's docstring)."""
    center = np.asarray(bcc.GetCenter())
    normal = np.asarray(PLANE_NORMAL) / np.linalg.norm(PLANE_NORMAL)
    if okey == "contour":
        return _cut_edge_ends(bcc, values > iso)
    if okey in ("slice", "clip"):
        distance = (lattice - center) @ normal
        cut = _cut_edge_ends(bcc, distance > 0)
        # ParaView's Clip keeps the side the normal points away from (Invert on)
        return cut | (distance <= 0) if okey == "clip" else cut
    bounds = bcc.GetBounds()
    p1 = np.array([bounds[0], bounds[2], bounds[4]])
    direction = np.array([bounds[1], bounds[3], bounds[5]]) - p1
    direction /= np.linalg.norm(direction)
    offset = lattice - p1
    distance = np.linalg.norm(offset - np.outer(offset @ direction, direction), axis=1)
    return distance <= bcc.GetSpacing()[0]


def _probe_cc(cc, points):
    """The CC volume's scalars at ``points`` by trilinear interpolation; NaN outside."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    from vtkmodules.vtkFiltersCore import vtkProbeFilter

    if len(points) == 0:
        return np.zeros(0)
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=float), deep=True))
    probe_points = vtkPolyData()
    probe_points.SetPoints(vtk_points)
    probe = vtkProbeFilter()
    probe.SetInputData(probe_points)
    probe.SetSourceData(cc)
    probe.Update()
    out = probe.GetOutput()
    values = vtk_to_numpy(out.GetPointData().GetArray(cc.GetPointData().GetScalars().GetName()))
    valid = vtk_to_numpy(out.GetPointData().GetArray(probe.GetValidPointMaskArrayName()))
    values = values.astype(float).reshape(len(points), -1)[:, 0]
    values[valid == 0] = np.nan
    return values


def _values(data, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    array = data.GetPointData().GetArray(name) if data is not None else None
    if array is None:
        return None
    return vtk_to_numpy(array).astype(float).reshape(data.GetNumberOfPoints(), -1)[:, 0]


def _rms(a, b):
    ok = np.isfinite(a) & np.isfinite(b)
    if not ok.any():
        return None
    return float(np.sqrt(np.mean((a[ok] - b[ok]) ** 2)))


def _surface_area(poly):
    points, triangles = _triangles(poly)
    return float(_triangle_areas(points, triangles).sum())


#: the largest CC volume whose tetrahedra (5 per cube) the area control builds
CONTROL_MAX_SAMPLES = 2_000_000
#: BCC Contour's vertex scheme of the extra rows: the roots of the quintic box spline along
#: the cut edges (vtkBCCInterpolatorFactory.QUINTIC_BOX_SPLINE)
ROOT_SCHEME = ("quintic-box-spline", 10)
#: BCC Contour's recommended vertex placement of the extra rows: the root of each cut edge's
#: cubic Hermite interpolant (vtkBCCContourFilter.CUBIC_HERMITE)
HERMITE = ("cubic-hermite", 1)
#: the contour variants: (row label suffix, proxy property, value); None: the defaults
CONTOUR_VARIANTS = (None, ("%s roots" % ROOT_SCHEME[0], "Scheme", ROOT_SCHEME[1]),
                    ("%s vertices" % HERMITE[0], "VertexPlacement", HERMITE[1]))
#: each side of a comparison runs at least this long in all (fast operations repeat)
MIN_TIMED_SECONDS = 1.0
MAX_REPEATS = 25


#: bins of the histogram that tells whether an iso value lies in a plateau of the data
HISTOGRAM_BINS = 64


def _iso_density(values, iso):
    """How common values near ``iso`` are: the CC samples in the histogram bin (HISTOGRAM_BINS
    over the range) around ``iso``, over the mean count of the bins above the lowest
    (background) one. Well below 1: a boundary between materials (a valley of the histogram);
    above 1: a plateau, where noise moves the surface through many samples."""
    low, high = float(values.min()), float(values.max())
    if high <= low:
        return None
    width = (high - low) / HISTOGRAM_BINS
    counts = np.histogram(values, bins=HISTOGRAM_BINS, range=(low, high))[0]
    near = np.count_nonzero(np.abs(values - iso) <= 0.5 * width)
    return float(near / counts[1:].mean()) if counts[1:].any() else None


#: refinement factors of the level-set references: marching cubes on each interpolant resampled
#: on a grid this many times finer (the settings' ``refinements``; a factor is skipped when the
#: fine grid would exceed REFINED_MAX_POINTS)
REFINEMENTS = (2, 4, 8)
#: the largest fine grid of a level-set reference (it is evaluated and contoured in slabs)
REFINED_MAX_POINTS = 200_000_000
#: fine samples per slab of a level-set reference
REFINED_SLAB_POINTS = 12_000_000
#: the interpolants of the CC samples whose level sets are the area references
LEVEL_SET_KINDS = ("trilinear", "cubic")


def _cc_array(cc, scalars):
    """The CC samples as a float array indexed [i, j, k] (x fastest in VTK's order)."""
    nx, ny, nz = cc.GetDimensions()
    return _values(cc, scalars).reshape(nz, ny, nx).transpose(2, 1, 0)


def _gradient_magnitude(cc, scalars, points):
    """|grad f| at ``points`` of the CC samples' central-difference gradients (one-sided at the
    border), interpolated trilinearly: where an iso-surface is steep (a boundary between
    materials) or flat (a plateau, where noise folds it)."""
    values = _cc_array(cc, scalars).astype(np.float32)
    spacing = np.asarray(cc.GetSpacing(), dtype=float)
    gradient = np.linalg.norm(np.stack(np.gradient(values, *spacing), axis=-1), axis=-1)
    shape = np.asarray(values.shape)
    origin = np.asarray(cc.GetOrigin()) + spacing * np.asarray(cc.GetExtent()[::2])
    u = np.clip((np.asarray(points, dtype=float) - origin) / spacing, 0.0, shape - 1.000001)
    i = np.floor(u).astype(int)
    f = u - i
    out = np.zeros(len(u))
    for corner in range(8):
        offset = np.array([(corner >> a) & 1 for a in range(3)])
        weight = np.prod(np.where(offset, f, 1.0 - f), axis=1)
        out += weight * gradient[tuple((i + offset).T)]
    return out


def _triangles(poly):
    """(points, triangles) of ``poly``'s polygons split into triangles."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkFiltersCore import vtkTriangleFilter

    if poly is None or poly.GetNumberOfCells() == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=int)
    triangles = vtkTriangleFilter()
    triangles.SetInputData(poly)
    triangles.Update()
    tri = triangles.GetOutput()
    return (vtk_to_numpy(tri.GetPoints().GetData()).astype(float),
            vtk_to_numpy(tri.GetPolys().GetConnectivityArray()).reshape(-1, 3))


def _triangle_areas(points, triangles):
    a, b, c = (points[triangles[:, n]] for n in range(3))
    return 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1)


#: edge of the blocks (in CC cells) by which the contour's area is decomposed
DECOMPOSITION_BLOCK = 4
#: parts of the decomposition by steepness: blocks in quarters of ParaView's Contour's area
DECOMPOSITION_PARTS = 4


def _block_keys(cc, points):
    """The DECOMPOSITION_BLOCK^3-cell block of the CC grid holding each of ``points``, as one
    integer per point."""
    spacing = np.asarray(cc.GetSpacing(), dtype=float)
    origin = np.asarray(cc.GetOrigin()) + spacing * np.asarray(cc.GetExtent()[::2])
    dims = np.asarray(cc.GetDimensions())
    blocks = (dims - 2) // DECOMPOSITION_BLOCK + 1
    index = np.floor((np.asarray(points) - origin) / (spacing * DECOMPOSITION_BLOCK)).astype(int)
    index = np.clip(index, 0, blocks - 1)
    return (index[:, 2] * blocks[1] + index[:, 1]) * blocks[0] + index[:, 0]


def _gradient_bins(cc, scalars, poly):
    """Blocks of DECOMPOSITION_BLOCK^3 CC cells sorted by how steep ParaView's Contour
    ``poly`` is in them (the area-weighted mean of |grad f| over its triangles there) and cut
    into DECOMPOSITION_PARTS parts of about equal area, flattest first: {"keys": the blocks that
    hold Contour triangles, sorted, "part": the part of each}. A part is a set of places, so
    any surface's area can be summed in it whatever its triangles' sizes; area in blocks the
    Contour does not reach counts in an extra last part."""
    points, triangles = _triangles(poly)
    if len(triangles) == 0:
        return None
    centroids = points[triangles].mean(axis=1)
    areas = _triangle_areas(points, triangles)
    keys, inverse = np.unique(_block_keys(cc, centroids), return_inverse=True)
    block_area = np.bincount(inverse, weights=areas)
    steepness = np.bincount(inverse, weights=areas * _gradient_magnitude(cc, scalars, centroids))
    steepness /= np.maximum(block_area, 1e-300)
    order = np.argsort(steepness, kind="stable")
    cumulative = np.cumsum(block_area[order]) / block_area.sum()
    part = np.empty(len(keys), dtype=int)
    part[order] = np.minimum((cumulative * DECOMPOSITION_PARTS - 1e-9).astype(int),
                             DECOMPOSITION_PARTS - 1)
    return {"keys": keys, "part": part}


def _binned_areas(cc, points, triangles, bins):
    """The area of the triangles in each part of ``bins`` (_gradient_bins, by their centroids'
    blocks), plus the area outside the Contour's blocks last."""
    if bins is None:
        return None
    areas = _triangle_areas(points, triangles)
    keys = _block_keys(cc, points[triangles].mean(axis=1))
    where = np.clip(np.searchsorted(bins["keys"], keys), 0, len(bins["keys"]) - 1)
    found = bins["keys"][where] == keys
    part = np.where(found, bins["part"][where], DECOMPOSITION_PARTS)
    return [float(x) for x in np.bincount(part, weights=areas, minlength=DECOMPOSITION_PARTS + 1)]


#: a triangle counts as degenerate below this area (in units of the smallest spacing squared)
DEGENERATE_AREA = 1e-6
#: a triangle counts as a sliver when its smallest angle is below this (degrees)
SLIVER_DEGREES = 5.0


def _area_decomposition(cc, poly, bins):
    """Where the area of iso-surface ``poly`` lies: in its largest connected component (points
    merged, as both contour filters output them) and in the others, in each part of ``bins``
    (_gradient_bins, flattest first, then outside the Contour's blocks), in slivers (an angle below SLIVER_DEGREES) and how many triangles are
    degenerate (area below DEGENERATE_AREA h^2)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkFiltersCore import vtkPolyDataConnectivityFilter, vtkTriangleFilter

    if poly is None or poly.GetNumberOfCells() == 0:
        return None
    triangles = vtkTriangleFilter()
    triangles.SetInputData(poly)
    connectivity = vtkPolyDataConnectivityFilter()
    connectivity.SetInputConnection(triangles.GetOutputPort())
    connectivity.SetExtractionModeToAllRegions()
    connectivity.ColorRegionsOn()
    connectivity.Update()
    out = connectivity.GetOutput()
    points = vtk_to_numpy(out.GetPoints().GetData()).astype(float)
    cells = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    region = vtk_to_numpy(out.GetPointData().GetArray("RegionId"))[cells[:, 0]]
    areas = _triangle_areas(points, cells)
    per_region = np.bincount(region, weights=areas)
    edges = [points[cells[:, (n + 1) % 3]] - points[cells[:, n]] for n in range(3)]
    lengths = [np.linalg.norm(e, axis=1) for e in edges]
    smallest = np.full(len(cells), 180.0)
    for n in range(3):
        a, b = -edges[(n + 2) % 3], edges[n]
        la, lb = lengths[(n + 2) % 3], lengths[n]
        ok = (la > 0) & (lb > 0)
        cosine = np.where(ok, (a * b).sum(axis=1) / np.where(ok, la * lb, 1.0), 1.0)
        smallest = np.minimum(smallest, np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0))))
    h2 = min(cc.GetSpacing()) ** 2
    return {"area": float(areas.sum()), "components": int(len(per_region)),
            "largest_component": float(per_region.max()),
            "by_part": _binned_areas(cc, points, cells, bins),
            "sliver_area": float(areas[smallest < SLIVER_DEGREES].sum()),
            "degenerate_triangles": int(np.count_nonzero(areas < DEGENERATE_AREA * h2)),
            "triangles": int(len(cells))}


def _level_set_areas(cc, iso, factors, bins=None):
    """Areas of the level sets of the CC samples' trilinear and cubic B-spline interpolants
    (the latter is what vtkBCCResampleFromCartesian samples the BCC volume from): marching cubes
    (vtkFlyingEdges3D) on each interpolant resampled (vtkImageReslice) on grids ``factors``
    times finer, in slabs that share their boundary planes. Marching cubes on the samples is
    ParaView's Contour, the first term of the sequence; it converges to the interpolant's own
    level set at second order where that is smooth, so the last two terms are extrapolated as
    A_k + (A_k - A_{k/2}) / 3 (Richardson). Returns {kind: {"factors": [[factor, area], ...],
    "by_part": the finest's areas per part of ``bins`` (_binned_areas), "limit": the extrapolation or
    None}}; a factor whose grid exceeds REFINED_MAX_POINTS is skipped."""
    from vtkmodules.vtkCommonCore import VTK_FLOAT
    from vtkmodules.vtkFiltersCore import vtkFlyingEdges3D
    from vtkmodules.vtkImagingCore import (vtkImageBSplineCoefficients,
                                           vtkImageBSplineInterpolator, vtkImageCast,
                                           vtkImageInterpolator, vtkImageReslice)

    dims = np.asarray(cc.GetDimensions())
    spacing = np.asarray(cc.GetSpacing(), dtype=float)
    extent = np.asarray(cc.GetExtent()[::2])
    factors = [k for k in sorted(factors) if np.prod((dims - 1) * k + 1) <= REFINED_MAX_POINTS]
    cast = vtkImageCast()
    cast.SetInputData(cc)
    cast.SetOutputScalarTypeToFloat()
    cast.Update()
    results = {}
    for kind in LEVEL_SET_KINDS:
        if kind == "trilinear":
            source = cast.GetOutput()
        else:
            coefficients = vtkImageBSplineCoefficients()
            coefficients.SetInputConnection(cast.GetOutputPort())
            coefficients.SetSplineDegree(3)
            coefficients.Update()
            source = coefficients.GetOutput()
        areas, by_part = {}, None
        for k in factors:
            reslice = vtkImageReslice()
            reslice.SetInputData(source)
            if kind == "trilinear":
                interpolator = vtkImageInterpolator()
                interpolator.SetInterpolationModeToLinear()
                # vtkImageReslice imposes its own mode on a vtkImageInterpolator
                reslice.SetInterpolationModeToLinear()
            else:
                interpolator = vtkImageBSplineInterpolator()
                interpolator.SetSplineDegree(3)
            reslice.SetInterpolator(interpolator)
            reslice.SetOutputOrigin(*(np.asarray(cc.GetOrigin()) + spacing * extent))
            reslice.SetOutputSpacing(*(spacing / k))
            reslice.SetOutputScalarType(VTK_FLOAT)
            contour = vtkFlyingEdges3D()
            contour.SetInputConnection(reslice.GetOutputPort())
            contour.SetValue(0, iso)
            contour.ComputeNormalsOff()
            contour.ComputeGradientsOff()
            contour.ComputeScalarsOff()
            fine = (dims - 1) * k + 1
            planes = max(1, REFINED_SLAB_POINTS // int(fine[0] * fine[1]))
            total, binned = 0.0, None
            for z0 in range(0, int(fine[2]) - 1, planes):
                reslice.SetOutputExtent(0, int(fine[0]) - 1, 0, int(fine[1]) - 1, z0,
                                        min(int(fine[2]) - 1, z0 + planes))
                contour.Update()
                points, triangles = _triangles(contour.GetOutput())
                total += float(_triangle_areas(points, triangles).sum())
                if bins is not None and k == factors[-1] and len(triangles):
                    part = np.asarray(_binned_areas(cc, points, triangles, bins))
                    binned = part if binned is None else binned + part
            areas[k] = total
            by_part = [float(x) for x in binned] if binned is not None else None
        limit = None
        if len(factors) >= 2:
            fine_area, coarse_area = areas[factors[-1]], areas[factors[-2]]
            ratio = (factors[-1] / factors[-2]) ** 2
            limit = fine_area + (fine_area - coarse_area) / (ratio - 1.0)
        results[kind] = {"factors": [[k, areas[k]] for k in factors], "by_part": by_part,
                         "limit": limit}
    return results


#: the largest finer BCC resampling the convergence control contours
FINER_BCC_MAX_SAMPLES = 20_000_000


def _finer_bcc_areas(cc, iso, factors):
    """BCC Contour (linear cuts and cubic Hermite vertices) on BCC volumes sampled from the same
    cubic B-spline as the benchmark's but on lattices ``factors`` times finer
    (vtkBCCResampleFromCartesian's SpacingFactor divided by the factor): whether BCC Contour
    converges to the level set of the function its samples come from. [[factor, linear area,
    Hermite area], ...]; a factor above FINER_BCC_MAX_SAMPLES samples is skipped."""
    from ..vtkBCCFilters import vtkBCCContourFilter, vtkBCCResampleFromCartesian

    rows = []
    for k in sorted(factors):
        resampler = vtkBCCResampleFromCartesian()
        resampler.SetInputData(cc)
        resampler.SetMethodToCubicBSpline()
        if cc.GetNumberOfPoints() * 0.71 * k ** 3 > FINER_BCC_MAX_SAMPLES:
            continue
        resampler.SetSpacingFactor(resampler.GetSpacingFactor() / k)
        resampler.Update()
        row = [k]
        for placement in (vtkBCCContourFilter.LINEAR_CUT, vtkBCCContourFilter.CUBIC_HERMITE):
            contour = vtkBCCContourFilter()
            contour.SetInputData(resampler.GetOutputDataObject(0))
            contour.SetValue(0, iso)
            contour.SetVertexPlacement(placement)
            contour.ComputeNormalsOff()
            contour.Update()
            row.append(_surface_area(contour.GetOutput()))
        rows.append(row)
    return rows


def _cc_cubes_hermite_area(cc, scalars, iso, poly):
    """The area of marching cubes' triangles (``poly``, ParaView's Contour on the CC samples)
    with each vertex moved along its grid edge to the root of the edge's monotone cubic Hermite
    interpolant (central-difference gradients, as _marching_tetrahedra_area places them): the
    cubes' topology with BCC Contour's CUBIC_HERMITE placement, which separates the vertex
    placement's share of an area difference from the tetrahedra's. Vertices on samples stay."""
    points, triangles = _triangles(poly)
    if len(triangles) == 0:
        return 0.0
    values = _cc_array(cc, scalars)
    spacing = np.asarray(cc.GetSpacing(), dtype=float)
    origin = np.asarray(cc.GetOrigin()) + spacing * np.asarray(cc.GetExtent()[::2])
    shape = np.asarray(values.shape)
    u = (points - origin) / spacing
    fraction = np.abs(u - np.round(u))
    axis = np.argmax(fraction, axis=1)
    rows = np.arange(len(u))
    start = np.round(u).astype(int)
    start[rows, axis] = np.floor(u[rows, axis]).astype(int)
    start = np.clip(start, 0, shape - 1)
    end = start.copy()
    end[rows, axis] = np.minimum(end[rows, axis] + 1, shape[axis] - 1)
    a, b = values[tuple(start.T)] - iso, values[tuple(end.T)] - iso
    cut = (fraction[rows, axis] > 1e-9) & ((a < 0.0) != (b < 0.0))
    gradient = np.gradient(values, *spacing)
    length = spacing[axis]
    d0 = np.choose(axis, [g[tuple(start.T)] for g in gradient]) * length
    d1 = np.choose(axis, [g[tuple(end.T)] for g in gradient]) * length
    t = _monotone_hermite_roots(a[cut], b[cut], d0[cut], d1[cut])
    moved = points.copy()
    moved[np.flatnonzero(cut), axis[cut]] = origin[axis[cut]] + (start[cut, axis[cut]] + t) * length[cut]
    return float(_triangle_areas(moved, triangles).sum())


def _cc_tetrahedra_area(cc, scalars, iso):
    """Area of the iso-surface of the CC samples' own piecewise-linear interpolant on their cubes
    split into tetrahedra (vtkDataSetTriangleFilter, then vtkContourFilter): what marching
    tetrahedra give on the very same samples, which separates the interpolant's share of an area
    difference from the lattice's. None above CONTROL_MAX_SAMPLES samples."""
    if cc.GetNumberOfPoints() > CONTROL_MAX_SAMPLES:
        return None
    from vtkmodules.vtkFiltersCore import vtkContourFilter
    from vtkmodules.vtkFiltersGeneral import vtkDataSetTriangleFilter

    tetrahedra = vtkDataSetTriangleFilter()
    tetrahedra.SetInputData(cc)
    contour = vtkContourFilter()
    contour.SetInputConnection(tetrahedra.GetOutputPort())
    contour.SetInputArrayToProcess(0, 0, 0, 0, scalars)
    contour.SetValue(0, iso)
    contour.Update()
    return _surface_area(contour.GetOutput())


#: the 6 tetrahedra of a cube's Freudenthal (Kuhn) split, as corner numbers (bit a: +1 along a):
#: each is the path 0 -> e_a -> e_a + e_b -> 7 of one order (a, b, c) of the axes, so the
#: diagonals of neighbouring cubes' shared faces agree
FREUDENTHAL_TETRAHEDRA = tuple((0, 1 << a, (1 << a) | (1 << b), 7)
                               for a, b in ((0, 1), (0, 2), (1, 0), (1, 2), (2, 0), (2, 1)))
#: cubes per slab of the Hermite control (bounds its arrays to a few tens of MB)
CONTROL_SLAB_CUBES = 200_000


def _monotone_hermite_roots(a, b, d0, d1):
    """Roots in [0, 1] of the monotone cubic Hermite interpolants of edges with end values a, b
    (of opposite signs, the iso value subtracted) and derivatives d0, d1 per unit t, limited as
    Fritsch and Carlson do (SIAM J. Numer. Anal. 17(2), 1980), found by bisection: the placement
    of BCC Contour's CUBIC_HERMITE, here in numpy for the CC control."""
    s = b - a
    alpha, beta = np.maximum(0.0, d0 / s), np.maximum(0.0, d1 / s)
    radius = np.hypot(alpha, beta)
    tau = np.where(radius > 3.0, 3.0 / np.maximum(radius, 1e-300), 1.0)
    d0, d1 = alpha * tau * s, beta * tau * s
    c2, c3 = 3.0 * s - 2.0 * d0 - d1, d0 + d1 - 2.0 * s
    lo, hi = np.zeros_like(a), np.ones_like(a)
    for _ in range(40):
        t = 0.5 * (lo + hi)
        same = (a + t * (d0 + t * (c2 + t * c3)) < 0.0) == (a < 0.0)
        lo, hi = np.where(same, t, lo), np.where(same, hi, t)
    # an end on the iso value is the root (the bisection above would leave it when a = 0)
    return np.where(a == 0.0, 0.0, np.where(b == 0.0, 1.0, 0.5 * (lo + hi)))


def _tetrahedra_areas(x, f, g=None):
    """The area of the iso-surface in each tetrahedron by marching tetrahedra: vertex positions
    ``x`` (n, 4, 3), values ``f`` (n, 4) with the iso value subtracted, and with gradients ``g``
    (n, 4, 3) each vertex at the root of its edge's monotone cubic Hermite interpolant
    (_monotone_hermite_roots), without at the linear cut. Quadrilaterals are split along one
    diagonal."""
    area = np.zeros(len(f))
    # a vertex is above at values >= the iso value, as in BCC Contour
    code = ((f >= 0.0) * (1 << np.arange(4))).sum(axis=1)

    def cut(rows, i, j):
        a, b = f[rows, i], f[rows, j]
        edge = x[rows, j] - x[rows, i]
        if g is not None:
            t = _monotone_hermite_roots(a, b, (g[rows, i] * edge).sum(axis=1),
                                        (g[rows, j] * edge).sum(axis=1))
        else:
            t = a / (a - b)
        return x[rows, i] + t[:, None] * edge

    def triangle_area(p, q, r):
        return 0.5 * np.linalg.norm(np.cross(q - p, r - p), axis=1)

    for case in range(1, 15):
        rows = np.flatnonzero(code == case)
        if not len(rows):
            continue
        above = [v for v in range(4) if case >> v & 1]
        below = [v for v in range(4) if not case >> v & 1]
        if len(above) == 2:
            (a, b), (c, d) = above, below
            p0, p1, p2, p3 = cut(rows, a, c), cut(rows, a, d), cut(rows, b, d), cut(rows, b, c)
            area[rows] = triangle_area(p0, p1, p2) + triangle_area(p0, p2, p3)
        else:
            lone, others = (above[0], below) if len(above) == 1 else (below[0], above)
            area[rows] = triangle_area(*(cut(rows, lone, other) for other in others))
    return area


def _marching_tetrahedra_area(values, spacing, iso, hermite):
    """Area of the iso-surface of samples ``values`` (array [x, y, z]) on a Cartesian grid of
    ``spacing`` by marching tetrahedra (_tetrahedra_areas) on the Freudenthal split of its
    cubes, each vertex at the linear cut of its edge or (``hermite``) at the root of the edge's
    monotone cubic Hermite interpolant of the two samples and their central-difference
    gradients (one-sided at the border; exact on linear fields), as BCC Contour's CUBIC_HERMITE
    places them on the BCC lattice."""
    values = np.asarray(values, dtype=float)
    spacing = np.asarray(spacing, dtype=float)
    gradients = np.stack(np.gradient(values, *spacing), axis=-1) if hermite else None
    corners = np.array([[(c >> a) & 1 for a in range(3)] for c in range(8)])
    nx, ny, nz = (n - 1 for n in values.shape)
    planes = max(1, CONTROL_SLAB_CUBES // max(1, nx * ny))
    total = 0.0
    for z0 in range(0, nz, planes):
        cubes = np.stack(np.meshgrid(np.arange(nx), np.arange(ny), np.arange(z0, min(nz, z0 + planes)),
                                     indexing="ij"), axis=-1).reshape(-1, 3)
        for tetrahedron in FREUDENTHAL_TETRAHEDRA:
            ijk = cubes[:, None, :] + corners[list(tetrahedron)][None, :, :]
            f = values[ijk[..., 0], ijk[..., 1], ijk[..., 2]] - iso
            g = gradients[ijk[..., 0], ijk[..., 1], ijk[..., 2]] if hermite else None
            total += float(_tetrahedra_areas(ijk * spacing, f, g).sum())
    return total


#: the three ways to split a BCC octahedron into 4 tetrahedra, by its local vertices (0, 1: the
#: ends of its primary second-neighbour edge, the Delaunay diagonal; 2..5: the four secondary
#: sites around it in cyclic order): along 0-1 (the Delaunay tetrahedra), 2-4 or 3-5
OCTAHEDRON_SPLITS = (((0, 1, 2, 3), (0, 1, 3, 4), (0, 1, 4, 5), (0, 1, 5, 2)),
                     ((2, 4, 0, 3), (2, 4, 3, 1), (2, 4, 1, 5), (2, 4, 5, 0)),
                     ((3, 5, 0, 2), (3, 5, 2, 1), (3, 5, 1, 4), (3, 5, 4, 0)))
#: the diagonal (pair of local vertices) of each split
OCTAHEDRON_DIAGONALS = ((0, 1), (2, 4), (3, 5))


def _bcc_octahedra_areas(bcc, scalars, iso):
    """How much the topology inside the BCC lattice's octahedra can change BCC Contour's area.
    The Delaunay tetrahedra of the BCC lattice group, four around each second-neighbour edge of
    the primary sub-lattice, into octahedra that tile space; an octahedron's 8 faces do not
    depend on how it is split, so each can be split along any of its 3 diagonals (the Delaunay
    edge or one of the two diagonals of its square of secondary sites, OCTAHEDRON_SPLITS) and
    the mesh stays conforming: 3^n topologies, the tetrahedral analogue of marching cubes'
    ambiguous faces. Over the octahedra whose 6 sites are all in the volume, by marching
    tetrahedra with linear cuts and with cubic Hermite vertices (central differences 2
    gradients, the 8 nearest neighbours, as BCC Contour's in the interior): the area of the
    Delaunay split (BCC Contour's), of the data-dependent split whose diagonal's mean value is
    the closest to the mean of the 6 sites (a choice from the samples alone), and the smallest
    area any choice gives (each octahedron's smallest; no reconstruction principle picks it).
    {"delaunay": [linear, Hermite], "rule": [...], "minimum": [...], "octahedra": n}, or None
    above CONTROL_MAX_SAMPLES samples."""
    if bcc.GetNumberOfPoints() > CONTROL_MAX_SAMPLES:
        return None
    nx, ny, nz = bcc.GetDimensions()
    e = bcc.GetExtent()
    spacing = np.asarray(bcc.GetSpacing(), dtype=float)
    half = np.array([0.5 * spacing[0], 0.5 * spacing[1], spacing[2]])
    values = _values(bcc, scalars).reshape(nz, ny, nx).transpose(2, 1, 0)
    # the samples on the doubled-coordinate grid (X, Y, Z) = (2 i + p, 2 j + p, k), NaN off sites
    k0 = e[4]
    shape = (2 * nx + 1, 2 * ny + 1, nz)
    grid = np.full(shape, np.nan)
    for k in range(nz):
        p = (k0 + k) & 1
        grid[p:2 * nx + p:2, p:2 * ny + p:2, k] = values[:, :, k]
    origin = (np.asarray(bcc.GetOrigin()) + spacing * np.array([e[0], e[2], 0.0]) +
              half * np.array([0.0, 0.0, k0]))

    def shifted(d):
        out = np.full(shape, np.nan)  # out[L] = grid[L + d]
        src = tuple(slice(max(0, o), n + min(0, o)) for o, n in zip(d, shape))
        dst = tuple(slice(max(0, -o), n + min(0, -o)) for o, n in zip(d, shape))
        out[dst] = grid[src]
        return out

    gradient = np.zeros(shape + (3,))
    for a in range(3):
        u, v = (a + 1) % 3, (a + 2) % 3
        total = 0.0
        for su in (-1, 1):
            for sv in (-1, 1):
                plus, minus = [0, 0, 0], [0, 0, 0]
                plus[a], minus[a] = 1, -1
                plus[u] = minus[u] = su
                plus[v] = minus[v] = sv
                total = total + (shifted(plus) - shifted(minus)) / (2.0 * half[a])
        # one-sided second-neighbour differences where a nearest neighbour is missing
        step = [0, 0, 0]
        step[a] = 2
        forward, backward = shifted(step), shifted([-x for x in step])
        fallback = np.where(np.isnan(forward), grid - backward, forward - grid) / (2.0 * half[a])
        both = ~np.isnan(forward) & ~np.isnan(backward)
        fallback[both] = (forward - backward)[both] / (4.0 * half[a])
        gradient[..., a] = np.where(np.isnan(total), fallback, total / 4.0)
    # the primary sub-lattice: the sites on even (absolute) planes
    primary = np.argwhere(~np.isnan(grid) & ((np.arange(shape[2]) + k0) % 2 == 0)[None, None, :])
    areas = {name: [0.0, 0.0] for name in ("delaunay", "rule", "minimum")}
    count = 0
    for a in range(3):
        u, v = (a + 1) % 3, (a + 2) % 3
        axis = np.zeros(3, dtype=int)
        axis[a] = 2
        sites = [primary, primary + axis]
        for su, sv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            offset = np.zeros(3, dtype=int)
            offset[a], offset[u], offset[v] = 1, su, sv
            sites.append(primary + offset)
        inside = np.ones(len(primary), dtype=bool)
        for site in sites:
            inside &= np.all((site >= 0) & (site < np.array(shape)), axis=1)
        sites = [site[inside] for site in sites]
        f = np.stack([grid[tuple(site.T)] for site in sites], axis=1) - iso
        known = ~np.isnan(f).any(axis=1)
        sites = [site[known] for site in sites]
        f = f[known]
        x = np.stack([origin + site * half for site in sites], axis=1)
        g = np.stack([gradient[tuple(site.T)] for site in sites], axis=1)
        count += len(f)
        means = np.stack([f[:, list(d)].mean(axis=1) for d in OCTAHEDRON_DIAGONALS], axis=1)
        rule = np.argmin(np.abs(means - f.mean(axis=1)[:, None]), axis=1)
        for placement, gradients in enumerate((None, g)):
            per_split = np.stack([sum(_tetrahedra_areas(
                x[:, list(t)], f[:, list(t)], None if gradients is None else gradients[:, list(t)])
                for t in split) for split in OCTAHEDRON_SPLITS], axis=1)
            areas["delaunay"][placement] += float(per_split[:, 0].sum())
            areas["rule"][placement] += float(per_split[np.arange(len(f)), rule].sum())
            areas["minimum"][placement] += float(per_split.min(axis=1).sum())
    areas["octahedra"] = count
    return areas


def _cc_tetrahedra_hermite_area(cc, scalars, iso):
    """The control of the cubic Hermite rows: marching tetrahedra with cubic Hermite vertices on
    the CC samples themselves (_marching_tetrahedra_area), the share of an area difference that
    comes from the extraction (tetrahedra and this placement against marching cubes) rather
    than from the lattice. None above CONTROL_MAX_SAMPLES samples."""
    if cc.GetNumberOfPoints() > CONTROL_MAX_SAMPLES:
        return None
    return _marching_tetrahedra_area(_cc_array(cc, scalars), cc.GetSpacing(), iso, hermite=True)


#: relative changes of the iso value for the sensitivity of the reference area
ISO_STEPS = (-0.05, -0.01, 0.01, 0.05)


def _iso_sensitivity(cc, scalars, iso):
    """How strongly the reference area depends on the iso value: the relative change of the
    area of vtkContourFilter (the filter behind ParaView's Contour) on the CC samples when the
    iso value is moved by each of ISO_STEPS (relative), in their order."""
    from vtkmodules.vtkFiltersCore import vtkContourFilter

    def area(value):
        contour = vtkContourFilter()
        contour.SetInputData(cc)
        contour.SetInputArrayToProcess(0, 0, 0, 0, scalars)
        contour.SetValue(0, value)
        contour.Update()
        return _surface_area(contour.GetOutput())

    base = area(iso)
    if base <= 0.0:
        return None
    return [area(iso * (1.0 + step)) / base - 1.0 for step in ISO_STEPS]


# ----------------------------------------------------------------------------
# The proxies
class _Session:
    """paraview.simple in this process with the suite's plugin loaded."""

    def __init__(self, settings):
        from paraview import simple
        self.simple = simple
        self.ns = {}
        simple.LoadPlugin(plugin_path(settings), remote=False, ns=self.ns)

    def producer(self, data):
        producer = self.simple.TrivialProducer()
        producer.GetClientSideObject().SetOutput(data)
        return producer

    def proxy(self, name, producer):
        factory = getattr(self.simple, name, None) or self.ns.get(name)
        if factory is None:
            raise harness.BenchmarkError("ParaView has no proxy %s (is the plugin current?)" % name)
        return factory(Input=producer)

    def delete(self, *proxies):
        for proxy in proxies:
            self.simple.Delete(proxy)


def _configure(key, proxy, data, scalars, iso, bcc, variant=None):
    center = list(data.GetCenter())
    bounds = data.GetBounds()
    if key == "contour":
        proxy.ContourBy = ["POINTS", scalars]
        proxy.Isosurfaces = [iso]
        if not bcc:
            proxy.ComputeScalars = 1
        elif variant is not None:
            proxy.SetPropertyWithName(variant[1], variant[2])
    elif key in ("slice", "clip"):
        plane = proxy.SliceType if key == "slice" else proxy.ClipType
        plane.Origin = center
        plane.Normal = list(PLANE_NORMAL)
    elif key == "plot-over-line":
        proxy.Point1 = [bounds[0], bounds[2], bounds[4]]
        proxy.Point2 = [bounds[1], bounds[3], bounds[5]]


def _run(proxy):
    algorithm = proxy.GetClientSideObject()
    algorithm.Modified()
    start = time.perf_counter()
    algorithm.Update()
    seconds = time.perf_counter() - start
    return seconds, algorithm.GetOutputDataObject(0)


def _load(key, path):
    from .. import io as bccio
    from ..vtkBCCFilters import vtkBCCResampleFromCartesian

    cc = bccio.read(path)
    resampler = vtkBCCResampleFromCartesian()
    resampler.SetInputData(cc)
    resampler.SetMethodToCubicBSpline()
    bccio.run_algorithm(resampler, "cannot resample %s to BCC" % path)
    return cc, bccio.detach(resampler.GetOutputDataObject(0))


def measure(settings, log=print):
    _check(settings)
    results = Results(settings=settings, machine=harness.machine_description())
    progress = harness.Progress("paraview-ops benchmark", estimate_seconds(settings), log).start()
    started = time.perf_counter()
    session = _Session(settings)
    from vtkmodules.vtkCommonCore import vtkSMPTools
    from ..vtkBCCDataModel import vtkBCCSMPTools
    results.threads = {
        "stock": [vtkSMPTools.GetBackend(), vtkSMPTools.GetEstimatedNumberOfThreads()],
        "bcc": [vtkBCCSMPTools.GetBackend(), vtkBCCSMPTools.GetEstimatedNumberOfThreads()]}
    for vkey, label, path in _volume_files(settings):
        progress.step("%s: load and resample to BCC" % label, 5.0)
        cc, bcc = _load(vkey, path)
        scalars = cc.GetPointData().GetScalars().GetName()
        low, high = cc.GetScalarRange()
        isos = ISO_VALUES.get(vkey, (low + DEFAULT_ISO_FRACTION * (high - low),))
        lattice = _points(bcc)
        sample_values = _values(bcc, scalars)
        sample_errors = sample_values - _probe_cc(cc, lattice)
        samples_rms = _rms(sample_errors, np.zeros(len(sample_errors)))
        results.volumes[vkey] = {"label": label, "cc_dims": list(cc.GetDimensions()),
                                 "bcc_dims": list(bcc.GetDimensions()),
                                 "samples_rms": samples_rms, "iso": list(isos)}
        cc_producer, bcc_producer = session.producer(cc), session.producer(bcc)
        # Contour in each variant: the default (linear cuts), the vertices on the roots of
        # ROOT_SCHEME and on the cubic Hermite roots
        cases = [(okey, stock_name, bcc_name, iso, variant)
                 for okey, stock_name, bcc_name, _ in OPERATIONS if okey in settings.operations
                 for iso in (isos if okey == "contour" else (isos[0],))
                 for variant in (CONTOUR_VARIANTS if okey == "contour" else (None,))]
        bins = None  # set by each iso value's default row, used by its variants
        for okey, stock_name, bcc_name, iso, variant in cases:
            case = "contour %g" % iso if okey == "contour" else okey
            scheme = ROOT_SCHEME if variant is not None and variant[1] == "Scheme" else None
            if variant is not None:
                case += ", %s" % variant[0]
            progress.step("%s: %s" % (label, case), 1.0)
            stock = session.proxy(stock_name, cc_producer)
            ours = session.proxy(bcc_name, bcc_producer)
            _configure(okey, stock, cc, scalars, iso, False)
            _configure(okey, ours, bcc, scalars, iso, True, variant)
            times = {"stock": [], "bcc": []}
            outputs = {}
            while (len(times["stock"]) < settings.repeats or (
                    not settings.quick and len(times["stock"]) < MAX_REPEATS and
                    min(sum(t) for t in times.values()) < MIN_TIMED_SECONDS)):
                for side, proxy in (("stock", stock), ("bcc", ours)):
                    seconds, outputs[side] = _run(proxy)
                    times[side].append(seconds)
            first_ms = 1e3 * times["bcc"][0]
            if scheme is not None and len(times["bcc"]) > 1:
                # the first execution sets the scheme up (kept while the input is unchanged);
                # the median is taken over the re-executions
                times["bcc"] = times["bcc"][1:]
            row = {"operation": okey, "iso": iso if okey == "contour" else None,
                   "scheme": scheme[0] if scheme else None,
                   "variant": variant[0] if variant else None, "bcc_first_ms": first_ms,
                   "repeats": len(times["stock"]),
                   "stock_ms": 1e3 * statistics.median(times["stock"]),
                   "bcc_ms": 1e3 * statistics.median(times["bcc"]),
                   "stock_points": outputs["stock"].GetNumberOfPoints(),
                   "bcc_points": outputs["bcc"].GetNumberOfPoints(),
                   "stock_cells": outputs["stock"].GetNumberOfCells(),
                   "bcc_cells": outputs["bcc"].GetNumberOfCells()}
            row["time_ratio"] = row["bcc_ms"] / row["stock_ms"] if row["stock_ms"] > 0 else None
            probed = _probe_cc(cc, _points(outputs["bcc"]))
            if okey == "contour":
                row["bcc_rms"] = _rms(np.full(len(probed), iso), probed)
                row["stock_area"] = _surface_area(outputs["stock"])
                row["bcc_area"] = _surface_area(outputs["bcc"])
                row["area_difference"] = (abs(row["bcc_area"] / row["stock_area"] - 1.0)
                                          if row["stock_area"] > 0 else None)
                if variant is None:
                    # the gradient bins of this iso value's decompositions (the variants follow)
                    bins = _gradient_bins(cc, scalars, outputs["stock"])
                    row["stock_decomposition"] = _area_decomposition(cc, outputs["stock"], bins)
                    row["cc_tetrahedra_area"] = _cc_tetrahedra_area(cc, scalars, iso)
                    progress.step("%s: %s, level-set references" % (label, case), 1.0)
                    row["level_sets"] = _level_set_areas(cc, iso,
                                                         settings.refinements, bins)
                    row["upsampled_areas"] = {kind: dict(row["level_sets"][kind]["factors"]).get(2)
                                              for kind in LEVEL_SET_KINDS}
                    row["finer_bcc_areas"] = _finer_bcc_areas(
                        cc, iso, [k for k in settings.refinements
                                  if k <= (2 if settings.quick else 4)])
                    row["bcc_octahedra_areas"] = _bcc_octahedra_areas(bcc, scalars, iso)
                    row["iso_density"] = _iso_density(_values(cc, scalars), iso)
                    row["iso_sensitivity"] = _iso_sensitivity(cc, scalars, iso)
                elif variant[1] == "VertexPlacement":
                    # the same extraction on the CC samples, and the cubes with its placement
                    row["cc_tetrahedra_area"] = _cc_tetrahedra_hermite_area(cc, scalars, iso)
                    row["cc_cubes_hermite_area"] = _cc_cubes_hermite_area(cc, scalars, iso,
                                                                          outputs["stock"])
                row["bcc_decomposition"] = _area_decomposition(cc, outputs["bcc"], bins)
            else:
                row["bcc_rms"] = _rms(_values(outputs["bcc"], scalars), probed)
            reference = _reference_samples(okey, bcc, lattice, sample_values, iso)
            row["reference_samples"] = int(reference.sum())
            row["reference_rms"] = _rms(sample_errors[reference], np.zeros(int(reference.sum())))
            row["rms_ratio"] = (row["bcc_rms"] / row["reference_rms"]
                                if row["bcc_rms"] is not None and row["reference_rms"] else None)
            results.table[(vkey, case)] = row
            session.delete(ours, stock)
        session.delete(bcc_producer, cc_producer)
    progress.done()
    results.seconds = time.perf_counter() - started
    return results


# ----------------------------------------------------------------------------
# Report
def _passes(row):
    okey = row["operation"]
    ok = row["time_ratio"] is not None and row["time_ratio"] <= TIME_TARGET
    ok = ok and row["rms_ratio"] is not None and row["rms_ratio"] <= RMS_TARGET
    if okey == "contour":
        ok = ok and row["area_difference"] is not None and row["area_difference"] <= AREA_TARGET
    return ok


def summary_rows(results):
    rows = []
    for (vkey, case), row in results.table.items():
        label = results.volumes[vkey]["label"]
        measured = "%.2fx time, RMS %.2fx the samples'" % (row["time_ratio"] or math.nan,
                                                           row["rms_ratio"] or math.nan)
        if row["operation"] == "contour":
            measured += ", area %+.2f%%" % (100.0 * (row["bcc_area"] / row["stock_area"] - 1.0)
                                            if row["stock_area"] else math.nan)
        rows.append(("BCC %s on %s: <= %.1fx, RMS <= %.1fx" % (case, label, TIME_TARGET, RMS_TARGET),
                     measured, "pass" if _passes(row) else "FAIL"))
    return rows


def markdown_report(results, command=None):
    text = harness.markdown_heading("BCC filters against ParaView's on the Cartesian original",
                                    command)
    repeats = [row.get("repeats", results.settings.repeats) for row in results.table.values()]
    text += ["Machine: %s. Each time is the median of %d to %d re-executions of the VTK algorithm "
             "behind the proxy, stock and BCC alternated (at least %d, more until each side has "
             "run %g s in all, at most %d)."
             % (harness.machine_summary(), min(repeats or [0]), max(repeats or [0]),
                results.settings.repeats, MIN_TIMED_SECONDS, MAX_REPEATS), ""]
    if results.threads:
        text += ["Threads: the stock filters run on VTK's SMP backend %s (%d thread(s)), the BCC "
                 "filters on vtkBCCSMPTools' %s (%d thread(s); `VTKBCC_THREADS=1` runs them on "
                 "one)." % (results.threads["stock"][0], results.threads["stock"][1],
                            results.threads["bcc"][0], results.threads["bcc"][1]), ""]
    volume_lines = [(v["label"], "x".join(map(str, v["cc_dims"])),
                     "x".join(map(str, v["bcc_dims"])), ", ".join(format_number(x) for x in v["iso"]),
                     format_number(v["samples_rms"])) for v in results.volumes.values()]
    text += [markdown_table(("volume", "CC dims", "BCC dims", "iso values",
                             "RMS of all BCC samples vs CC"), volume_lines), ""]
    lines = []
    for (vkey, case), row in results.table.items():
        area = ("%+.2f%%" % (100.0 * (row["bcc_area"] / row["stock_area"] - 1.0))
                if row["operation"] == "contour" and row["stock_area"] else "-")
        control = row.get("cc_tetrahedra_area")
        if control and row["stock_area"]:
            area += " (CC tetrahedra %+.2f%%)" % (100.0 * (control / row["stock_area"] - 1.0))
        bcc_ms = format_ms(row["bcc_ms"])
        if row.get("scheme"):
            bcc_ms += " (first %s)" % format_ms(row["bcc_first_ms"])
        lines.append((results.volumes[vkey]["label"], case, format_ms(row["stock_ms"]),
                      bcc_ms, format_number(row["time_ratio"], 3),
                      "%d / %d" % (row["stock_cells"], row["bcc_cells"]),
                      format_number(row["bcc_rms"]), format_number(row["reference_rms"]),
                      format_number(row["rms_ratio"], 3), area,
                      "pass" if _passes(row) else "FAIL"))
    text += [markdown_table(("volume", "operation", "stock CC ms", "BCC ms", "BCC / stock",
                             "cells stock / BCC", "RMS vs CC", "its samples' RMS",
                             "RMS / samples' RMS",
                             "area BCC vs CC", "targets"), lines), ""]
    text += ["Targets: time <= %.1fx the stock operation's, RMS <= %.1fx the RMS against the CC "
             "data of the BCC samples the output is reconstructed from (\"its samples' RMS\": the "
             "ends of the lattice edges the cut crosses; for Clip also the kept samples; for Plot "
             "Over Line the samples within one cube edge of the line), contour area within %.0f%%. In "
             "brackets: the area that marching tetrahedra give on the CC samples themselves (their "
             "cubes split into 5 tetrahedra; in the cubic Hermite rows into the 6 Freudenthal "
             "tetrahedra with the same Hermite vertices, central-difference gradients), the share "
             "of an area difference that comes from the extraction (tetrahedra and their vertex "
             "placement against ParaView's marching cubes) rather than from the lattice (volumes "
             "up to %d samples)."
             % (TIME_TARGET, RMS_TARGET, 100 * AREA_TARGET, CONTROL_MAX_SAMPLES), ""]
    text += ["Rows \"%s roots\": BCC Contour with Scheme %s, the vertices at the roots of that "
             "reconstruction along the cut edges instead of the linear cuts; its time is the "
             "median of the re-executions (the scheme's set-up is kept while the input is "
             "unchanged), the first execution's (with the set-up) in brackets. Rows \"%s "
             "vertices\": BCC Contour with Vertex Placement Cubic Hermite (the recommended "
             "setting), the vertices at the roots of each cut edge's cubic Hermite interpolant "
             "(its samples and their central-differences-2 gradients); no set-up."
             % (ROOT_SCHEME[0], ROOT_SCHEME[0], HERMITE[0]), ""]
    text += _reference_report(results)
    text += _decomposition_report(results)
    return "\n".join(text)


def _percent(value, reference):
    """value / reference - 1 as a signed percentage; '-' without both."""
    if value is None or not reference:
        return "-"
    return "%+.2f%%" % (100.0 * (value / reference - 1.0))


def _share(value, reference):
    return "-" if value is None or not reference else "%.2f" % (100.0 * value / reference)


def _reference_report(results):
    """The table of the area references: the interpolants' level sets under refinement, BCC
    Contour on finer BCC samplings, how the iso value sits in the data."""
    lines = []
    for (vkey, case), row in results.table.items():
        level_sets = row.get("level_sets")
        if not level_sets or not row["stock_area"]:
            continue
        stock = row["stock_area"]
        cells = []
        for kind in LEVEL_SET_KINDS:
            refined = level_sets[kind]
            cells.append(" / ".join("%dx %s" % (k, _percent(area, stock))
                                    for k, area in refined["factors"]) or "-")
            cells.append(_percent(refined["limit"], stock))
        finer = row.get("finer_bcc_areas") or []
        cells.append(" / ".join("%dx %s; %s" % (k, _percent(linear, stock), _percent(hermite, stock))
                                for k, linear, hermite in finer) or "-")
        lines.append((results.volumes[vkey]["label"], case, *cells,
                      format_number(row.get("iso_density"), 3),
                      " / ".join("%+.2f%%" % (100.0 * x) for x in row["iso_sensitivity"])
                      if row.get("iso_sensitivity") else "-"))
    if not lines:
        return []
    text = ["Area references, each against ParaView's Contour on the CC samples (which is marching "
            "cubes on the samples: the first term of each refinement sequence). The level sets of "
            "the CC samples' trilinear interpolant and of their cubic B-spline interpolant (the "
            "function the BCC volume is sampled from), measured by marching cubes on the "
            "interpolant resampled on grids k times finer (grids up to %d points, in slabs); "
            "\"limit\": the last two extrapolated at second order (A_k + (A_k - A_k/2) / 3), "
            "the converged references. \"BCC Contour on finer BCC\": BCC Contour with linear "
            "cuts; with cubic Hermite vertices, on BCC volumes sampled from the same cubic "
            "B-spline on lattices k times finer (up to %d samples): it converges to the "
            "B-spline's level set, the function the BCC samples hold, not to ParaView's Contour. "
            "Iso density: the CC samples within half a histogram bin (%d bins over the range) of "
            "the iso value over the mean count of the bins above the background one; below 1 the "
            "iso value separates materials, above 1 it lies in a plateau of the data, where noise "
            "folds any iso-surface. Iso sensitivity: the change of the Contour's area when the iso "
            "value moves by %s."
            % (REFINED_MAX_POINTS, FINER_BCC_MAX_SAMPLES, HISTOGRAM_BINS,
               " / ".join("%+g%%" % (100 * step) for step in ISO_STEPS)), ""]
    text += [markdown_table(("volume", "operation", "trilinear level set", "its limit",
                             "cubic B-spline level set", "its limit",
                             "BCC Contour on finer BCC (linear; Hermite)", "iso density",
                             "iso sensitivity"), lines), ""]
    return text


def _decomposition_report(results):
    """The table of where each contour's area lies, against the converged references."""
    lines = []
    defaults = {(vkey, row["iso"]): row for (vkey, _), row in results.table.items()
                if row["operation"] == "contour" and row["variant"] is None}

    def line(label, case, surface, area, limits, stock, decomposition=None, parts=None):
        d = decomposition or {}
        parts = parts if parts is not None else d.get("by_part")
        largest = d.get("largest_component")
        return (label, case, surface, _percent(area, stock),
                _percent(area, limits.get("trilinear")),
                _percent(area, limits.get("cubic")),
                _share(largest, stock),
                _share(area - largest, stock) if largest is not None else "-",
                " / ".join(_share(x, stock) for x in parts) if parts else "-",
                _share(d.get("sliver_area"), stock),
                "%d / %d" % (d["degenerate_triangles"], d["triangles"]) if d else "-")

    for (vkey, case), row in results.table.items():
        if row["operation"] != "contour" or not row["stock_area"]:
            continue
        base = defaults.get((vkey, row["iso"]))
        if base is None or base.get("stock_decomposition") is None:
            continue
        label, stock = results.volumes[vkey]["label"], row["stock_area"]
        level_sets = base.get("level_sets") or {}
        limits = {kind: level_sets[kind]["limit"] for kind in level_sets}
        if row["variant"] is None:
            lines.append(line(label, case, "ParaView's Contour", stock, limits, stock,
                              base["stock_decomposition"]))
            for kind in LEVEL_SET_KINDS:
                refined = level_sets.get(kind)
                if refined and refined["factors"]:
                    k, area = refined["factors"][-1]
                    lines.append(line(label, case, "%s level set, %dx" % (kind, k), area, limits,
                                      stock, parts=refined["by_part"]))
            if row.get("cc_tetrahedra_area"):
                lines.append(line(label, case, "CC tetrahedra (5 per cube), linear cuts",
                                  row["cc_tetrahedra_area"], limits, stock))
        lines.append(line(label, case, "BCC Contour", row["bcc_area"], limits, stock,
                          row.get("bcc_decomposition")))
        octahedra = base.get("bcc_octahedra_areas")
        placement = {None: 0, "%s vertices" % HERMITE[0]: 1}.get(row["variant"])
        if octahedra and placement is not None:
            for key, surface in (("delaunay", "Delaunay diagonals"),
                                 ("rule", "diagonals by the mean rule"),
                                 ("minimum", "area-minimising diagonals (a bound)")):
                lines.append(line(label, case, "BCC inner octahedra, %s" % surface,
                                  octahedra[key][placement], limits, stock))
        if row.get("cc_cubes_hermite_area"):
            lines.append(line(label, case, "CC cubes (ParaView's triangles), Hermite vertices",
                              row["cc_cubes_hermite_area"], limits, stock))
        if row["variant"] is not None and row.get("cc_tetrahedra_area"):
            lines.append(line(label, case, "CC Freudenthal tetrahedra, Hermite vertices",
                              row["cc_tetrahedra_area"], limits, stock))
    if not lines:
        return []
    text = ["Where the contour areas differ, against the converged references (the limits above): "
            "each surface's area against ParaView's Contour and against the limits of the "
            "trilinear and the cubic B-spline level sets, then where it lies, in %% of the "
            "Contour's area: its largest connected component and the other components; the "
            "blocks of %d^3 CC cells in quarters of the Contour's area, from the flattest "
            "quarter (lowest area-weighted |grad f| of the Contour there; central differences) "
            "to the steepest, then outside the blocks the Contour reaches; triangles with an "
            "angle below %g degrees (slivers); and the triangles of area below %g h^2 "
            "(degenerate) of all. Controls on the CC samples: ParaView's triangles with each "
            "vertex moved to the cubic Hermite root of its edge (the vertex placement's share); "
            "marching tetrahedra (the tetrahedra's share). \"BCC inner octahedra\": the BCC "
            "Delaunay tetrahedra grouped in the octahedra around the primary second-neighbour "
            "edges (those with all 6 sites in the volume; BCC Contour also has the boundary "
            "layer's tetrahedra), each split along its Delaunay diagonal (BCC Contour's "
            "topology), along the diagonal whose mean value is closest to the mean of the 6 sites "
            "(a data-dependent topology), or along the one that gives it the smallest area (the "
            "least area any of the 3^n topologies gives), with the row's vertex placement."
            % (DECOMPOSITION_BLOCK, SLIVER_DEGREES, DEGENERATE_AREA), ""]
    text += [markdown_table(("volume", "operation", "surface", "vs Contour",
                             "vs trilinear limit", "vs cubic B-spline limit",
                             "largest component", "other components",
                             "flattest ... steepest quarter / outside", "slivers",
                             "degenerate / triangles"), lines), ""]
    return text


def _plot(results, path):
    if not results.table:
        return False
    plt = harness.pyplot()
    keys = list(results.table)
    labels = ["%s\n%s" % (results.volumes[v]["label"].split("_")[0], o) for v, o in keys]
    fig, axes = plt.subplots(1, 2, figsize=(max(6, 1.1 * len(keys)), 3.6), constrained_layout=True)
    x = np.arange(len(keys))
    axes[0].bar(x, [results.table[k]["time_ratio"] or 0 for k in keys])
    axes[0].axhline(TIME_TARGET, color="r", linestyle="--", linewidth=1)
    axes[0].set_ylabel("BCC time / stock CC time")
    axes[1].bar(x, [results.table[k]["rms_ratio"] or 0 for k in keys], color="tab:orange")
    axes[1].axhline(RMS_TARGET, color="r", linestyle="--", linewidth=1)
    axes[1].set_ylabel("RMS vs CC / BCC samples' RMS")
    for ax in axes:
        ax.set_xticks(x)
        ax.set_xticklabels(labels, fontsize=7)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def write_report(results, out, command=None):
    content = {"settings": harness.settings_json(results.settings), "machine": results.machine,
               "volumes": results.volumes, "seconds": results.seconds,
               "threads": results.threads,
               "table": [dict(volume=v, case=c, **row)
                         for (v, c), row in results.table.items()]}
    return harness.write_outputs(out, ("paraview_ops.md", markdown_report(results, command)),
                                 ("paraview_ops.json", harness.json_clean(content)),
                                 [("paraview_ops.png", lambda p: _plot(results, p))])


def run(settings, out, log=print, command=None):
    results = measure(settings, log)
    return harness.publish(results, out, write_report, markdown_report, log, command)
