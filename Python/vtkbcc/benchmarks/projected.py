"""Projected tetrahedra on BCC volumes against stock VTK, CC and ray casting
(``python3 -m vtkbcc projected``, also part of the full ``python3 -m vtkbcc report``;
a benchmark, not a test).

vtkBCCProjectedTetrahedraMapper draws the Delaunay tetrahedra of a BCC volume,
and the 5-tetrahedra split of a Cartesian (CC) volume in its "CC mode". This
benchmark follows the suite's measurement protocol (docs: speed and accuracy
together, ratios side by side in one run, medians of repeated frames, the
machine named) on Fuel and Neghip (the thesis's Hipiph; Testing/Data, CC 64^3
and resampled to BCC 45x45x90 with vtkBCCResampleFromCartesian, trilinear)
and Marschner-Lobb (vtkBCCAnalyticSource on CC 64^3 and BCC 45x45x90), each
with a sparse transfer function (a few percent of the tetrahedra visible, as
in Mattausch 2003, Table 7.4) and a dense one (every tetrahedron visible):

(a) the mapper against stock VTK's vtkProjectedTetrahedraMapper on the
    identical mesh (vtkBCCImageDataToUnstructuredGrid of the BCC volume), same
    transfer function: ratio of frame times (targets: >= 20x faster with the
    sparse one, faster with the dense one);
(b) BCC against the mapper's own CC mode on the equivalent CC volume, per
    optical model and shading scheme (the rows of the thesis's Table 7.4):
    frame-time ratio BCC / CC (target <= 0.85; thesis about 0.82);
(c) against vtkGPUVolumeRayCastMapper on the CC volume: time ratio and each
    image's error (PSNR, RMS) against a ground truth: the analytic field for
    Marschner-Lobb, the CC data under the interpolating cubic B-spline for
    Fuel and Neghip, both ray-cast by vtkBCCRayCastMapper at a small sample
    distance;
(d) the mapper's structure statistics beside the thesis's own Table 7.4;
and the EXACT (power order) against the TRAVERSAL (complex by complex)
visibility order: time and PSNR between the two images.

Frames are timed as the wall time of vtkRenderWindow.Render() followed by
WaitForCompletion() (glFinish) in offscreen windows of one size with one
orthographic camera per view; the first frame of every configuration (it
builds the visibility structure, the tables and the shaders) is reported
apart; the methods that are compared are rendered alternately, frame by frame,
so that the load of a shared machine falls on all of them alike.

Outputs in the output folder: projected.md (the tables), projected_times.png
(frame time against image error, one point per method and volume),
projected_images.png (the image sheet) and projected.json (every figure).
Needs an X display (run under ``xvfb-run -a``).
"""
import dataclasses
import math
import statistics
import time
from dataclasses import dataclass, field as dataclass_field

import numpy as np

from .. import io as bccio
from ..vtkBCCFilters import vtkBCCAnalyticField, vtkBCCImageDataToUnstructuredGrid
from ..vtkBCCRendering import vtkBCCProjectedTetrahedraMapper, vtkBCCRayCastMapper
from . import harness
from .registry import Command, option, positive_int
from .harness import format_ms, format_number, have_display, markdown_table, psnr, rms

# ----------------------------------------------------------------------------
# What is measured
#: (key, label, Testing/Data file or None for the analytic field, the thesis's name)
VOLUMES = (
    ("fuel", "Fuel", "fuel_64x64x64_uint8.nhdr", "Fuel"),
    ("neghip", "Neghip", "neghip_64x64x64_uint8.nhdr", "Hipiph"),
    ("marschner-lobb", "Marschner-Lobb", None, None),
)
VOLUME_KEYS = tuple(v[0] for v in VOLUMES)
DATA_FILES = tuple(v[2] for v in VOLUMES if v[2])

#: view key -> the direction the rays travel along (orthographic cameras)
VIEWS = (
    ("oblique", harness.OBLIQUE_VIEW),        # the report's view direction
    ("near-axis", (0.05, 0.1, -0.99)),        # d_x + d_y > 0 > d_x + d_z: no order of complexes
    ("near-diagonal", (0.56, 0.6, 0.57)),     # close to the lattice diagonal (1, 1, 1)
)
VIEW_KEYS = tuple(v[0] for v in VIEWS)
VIEWS_BY_KEY = dict(VIEWS)


@dataclass(frozen=True)
class Model:
    """An optical model and, when shading is on, a shading scheme of the mapper."""
    key: str
    label: str
    optical: int            # vtkBCCProjectedTetrahedraMapper::OpticalModels
    shading: int = None     # ::ShadingModels; None: unshaded
    thesis: str = None      # the row of the thesis's Table 7.4


_PT = vtkBCCProjectedTetrahedraMapper
MODELS = (
    Model("linear", "linear", _PT.LINEAR, None, "linear"),
    Model("exponential", "exponential", _PT.EXPONENTIAL, None, "exponential"),
    Model("pre-int", "pre-integrated, unshaded", _PT.PRE_INTEGRATED, None, None),
    Model("pre-int-gouraud", "pre-int + Gouraud", _PT.PRE_INTEGRATED,
          _PT.PRE_INTEGRATION_GOURAUD, "pre-int and Gouraud"),
    Model("pre-int-phong", "pre-int + Phong", _PT.PRE_INTEGRATED,
          _PT.PRE_INTEGRATION_PHONG, "pre-int and Phong"),
    Model("pre-integrated-gouraud", "pre-integrated Gouraud", _PT.PRE_INTEGRATED,
          _PT.PRE_INTEGRATED_GOURAUD, "pre-integrated Gouraud"),
)
MODELS_BY_KEY = {m.key: m for m in MODELS}
#: the model of (a), (c), the visibility orders and the dense TF: the mapper's default
DEFAULT_MODEL = "pre-int"

TRANSFER_FUNCTIONS = ("sparse", "dense")
#: sparse: opacity zero up to this quantile of the CC cube maxima (about 5% of the cells visible)
SPARSE_QUANTILE = 0.95

#: targets of the issue (a benchmark: reported as PASS / MISS, never asserted)
TARGET_STOCK_SPARSE = 20.0    # stock time / our time, sparse transfer function
TARGET_STOCK_DENSE = 1.0      # ... dense transfer function: faster
TARGET_BCC_CC = 0.85          # BCC time / CC time

#: Mattausch 2003, sec. 7.5.2, Table 7.4 (Athlon 1.4 GHz, GeForce4 Ti, 800x800 pixels).
THESIS_TABLE_7_4 = {
    ("Fuel", "bcc"): {"tetrahedra": 1093500, "points": 182250, "nz_tetrahedra": 51821,
                      "nz_complexes": 5147, "tets_per_complex": 10.068, "tets_per_nz": 21.101,
                      "ms": {"linear": 62, "exponential": 64, "pre-int and Gouraud": 47,
                             "pre-int and Phong": 55, "pre-integrated Gouraud": 80}},
    ("Fuel", "cc"): {"tetrahedra": 1310720, "points": 262144, "nz_tetrahedra": 61469,
                     "nz_complexes": 13015, "tets_per_complex": 4.722, "tets_per_nz": 21.323,
                     "ms": {"linear": 75, "exponential": 76, "pre-int and Gouraud": 57,
                            "pre-int and Phong": 65, "pre-integrated Gouraud": 95}},
    ("Hipiph", "bcc"): {"tetrahedra": 1093500, "points": 182250, "nz_tetrahedra": 40463,
                        "nz_complexes": 4373, "tets_per_complex": 9.253, "tets_per_nz": 27.025,
                        "ms": {"linear": 53, "exponential": 52, "pre-int and Gouraud": 39,
                               "pre-int and Phong": 44, "pre-integrated Gouraud": 64}},
    ("Hipiph", "cc"): {"tetrahedra": 1310720, "points": 262144, "nz_tetrahedra": 49804,
                       "nz_complexes": 10966, "tets_per_complex": 4.542, "tets_per_nz": 26.318,
                       "ms": {"linear": 65, "exponential": 65, "pre-int and Gouraud": 51,
                              "pre-int and Phong": 58, "pre-integrated Gouraud": 79}},
}
THESIS_CITATION = ("Mattausch 2003 (TU Wien), sec. 7.5.2, Table 7.4: Athlon 1.4 GHz, GeForce4 Ti, "
                   "800x800 pixels")

#: the summary of this benchmark in the composed report (vtkbcc.benchmarks.report)
SUMMARY_TITLE = "Projected tetrahedra"
SUMMARY_TEXT = ("vtkBCCProjectedTetrahedraMapper against stock vtkProjectedTetrahedraMapper, its "
                "own CC mode and vtkGPUVolumeRayCastMapper, with image errors and the thesis's "
                "Table 7.4: the full tables are in [projected.md](projected.md) "
                "(`python3 -m vtkbcc projected`).")

#: Seconds per unit of work on the reference machine (2 cores shared with other jobs, Mesa
#: llvmpipe; measured there, they vary by 2x with the load), the weights of the progress steps
#: and of estimate_seconds(), at 512^2 pixels on a 64^3-class volume: a ground-truth image (at
#: the default sample distances), a scene's window and shaders, the set-up of its first frame
#: (structure, tables), a frame with the sparse / dense transfer function (our mapper or the
#: GPU ray caster), a frame of stock vtkProjectedTetrahedraMapper with the sparse / dense one.
COST_TRUTH = 12.0
COST_SCENE = 0.4
COST_FIRST = 1.0
COST_FRAME_SPARSE = 0.15
COST_FRAME_DENSE = 2.5
COST_STOCK_FRAME_SPARSE = 7.0
COST_STOCK_FRAME_DENSE = 20.0

COMMAND = Command(
    "projected", help="projected tetrahedra: BCC against stock VTK, CC and ray casting",
    description="Benchmark vtkBCCProjectedTetrahedraMapper on Fuel, Neghip (BCC 45x45x90 "
                "resampled from CC 64^3) and Marschner-Lobb with a sparse and a dense "
                "transfer function: (a) against stock vtkProjectedTetrahedraMapper on the "
                "identical tetrahedral mesh, (b) BCC against the mapper's CC mode per "
                "optical model and shading scheme, (c) against vtkGPUVolumeRayCastMapper "
                "with each image's error against a ground truth, (d) structure statistics "
                "beside the thesis's Table 7.4, and the EXACT against the TRAVERSAL "
                "visibility order. Writes projected.md, projected.json, projected_times.png "
                "and projected_images.png and prints the tables. Needs an X display "
                "(xvfb-run -a). A full run takes 6 to 10 minutes on 2 shared cores with "
                "software OpenGL (--quick about 1 minute); it prints its estimate first, "
                "then every step with the time left.",
    epilog="Example: xvfb-run -a python3 -m vtkbcc projected --quick --out projected-quick",
    quick="data volumes shrunk to 32^3 (BCC 22x22x44), Marschner-Lobb CC 32^3 / BCC 23x23x46, "
          "256 pixels, the oblique view, fewer frames",
    display=True,
    data="folder with fuel_64x64x64_uint8.nhdr and neghip_64x64x64_uint8.nhdr (default "
         "$BCC_DATA_DIR or a Testing/Data found near the package; without one, Marschner-Lobb "
         "only)")


@dataclass
class Settings:
    """What one run measures (defaults: the full benchmark)."""
    # pixels per side of every window and image
    size: int = option(512, "window side in pixels (default 512; --quick 256)", type=positive_int,
                       metavar="PIXELS")
    # timed frames per view after the first (median)
    repeats: int = option(5, "timed frames per view after the first, sparse TF (default 5; "
                          "--quick 2)", type=positive_int, metavar="N")
    # ... with the dense transfer function (oblique view only)
    dense_repeats: int = option(3, "timed frames with the dense TF, first view only (default 3)",
                                type=positive_int, metavar="N")
    # ... of stock vtkProjectedTetrahedraMapper (oblique view only)
    stock_repeats: int = option(1, "timed frames of stock vtkProjectedTetrahedraMapper, first "
                                "view only (default 1: seconds per frame on a million "
                                "tetrahedra)", type=positive_int, metavar="N")
    views: tuple = option(VIEW_KEYS, "views among oblique, near-axis, near-diagonal (default all; "
                          "the first one is the view of the images and the dense TF)", nargs="+",
                          metavar="V")
    volumes: tuple = option(VOLUME_KEYS, "volumes among fuel, neghip, marschner-lobb (default "
                            "all)", nargs="+", metavar="VOL")
    models: tuple = option(tuple(m.key for m in MODELS), "optical models / shading schemes among "
                           "linear, exponential, pre-int, pre-int-gouraud, pre-int-phong, "
                           "pre-integrated-gouraud (default all; pre-int is always measured)",
                           nargs="+", metavar="M")
    data_dir: str = None             # Testing/Data (Fuel, Neghip); None: Marschner-Lobb only
    shrink: int = 1                  # shrink factor of the data volumes (tests, --quick)
    ml_cc_dims: tuple = (64, 64, 64)
    ml_bcc_dims: tuple = (45, 45, 90)
    truth_sample_fraction: float = 0.25   # truth sample distance, in CC spacings (Fuel, Neghip)
    truth_sample_distance_ml: float = 0.005  # ... of the analytic Marschner-Lobb (CC h = 0.0317)
    stock: bool = option(True, "skip stock vtkProjectedTetrahedraMapper", flag="--no-stock")
    gpu: bool = True                 # measure vtkGPUVolumeRayCastMapper
    quick: bool = False

    @classmethod
    def quick_settings(cls, **changes):
        """A quick look (minutes): data volumes shrunk to 32^3, 256 pixels, the oblique view."""
        quick = cls(size=256, repeats=2, dense_repeats=1, stock_repeats=1, views=("oblique",),
                    shrink=2, ml_cc_dims=(32, 32, 32), ml_bcc_dims=(23, 23, 46),
                    truth_sample_fraction=0.5, truth_sample_distance_ml=0.02, quick=True)
        return dataclasses.replace(quick, **changes)


# ----------------------------------------------------------------------------
# VTK helpers (the OpenGL modules are imported when a scene is made)
def _vtk():
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401  (the OpenGL volume mappers)
    from vtkmodules import vtkRenderingCore, vtkRenderingVolume
    return vtkRenderingCore, vtkRenderingVolume


def sparse_threshold(cc):
    """The SPARSE_QUANTILE quantile of the maxima of the cubes of a CC volume (numpy)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    nx, ny, nz = cc.GetDimensions()
    a = vtk_to_numpy(cc.GetPointData().GetScalars()).astype(float).reshape(nz, ny, nx)
    m = a[:-1, :-1, :-1].copy()
    for dz in (0, 1):
        for dy in (0, 1):
            for dx in (0, 1):
                np.maximum(m, a[dz:nz - 1 + dz, dy:ny - 1 + dy, dx:nx - 1 + dx], out=m)
    return float(np.quantile(m, SPARSE_QUANTILE))


@dataclass
class TransferFunction:
    """Colour and opacity points (scalar value, ...) shared by every mapper of one volume."""
    key: str
    opacity: list
    colour: list
    unit_distance: float
    description: str

    def volume_property(self, shade=False):
        vtkRenderingCore, _ = _vtk()
        from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

        opacity = vtkPiecewiseFunction()
        for x, y in self.opacity:
            opacity.AddPoint(x, y)
        colour = vtkRenderingCore.vtkColorTransferFunction()
        for x, r, g, b in self.colour:
            colour.AddRGBPoint(x, r, g, b)
        prop = vtkRenderingCore.vtkVolumeProperty()
        prop.SetColor(colour)
        prop.SetScalarOpacity(opacity)
        prop.SetScalarOpacityUnitDistance(self.unit_distance)
        prop.SetInterpolationTypeToLinear()
        prop.SetShade(bool(shade))
        prop.SetAmbient(0.25)
        prop.SetDiffuse(0.7)
        prop.SetSpecular(0.3)
        prop.SetSpecularPower(20.0)
        return prop


def transfer_functions(low, high, threshold, h):
    """The sparse and dense transfer functions of a volume of values [low, high], CC spacing h."""
    span = high - low
    t = min(max(threshold, low), high - 0.02 * span)
    sparse = TransferFunction(
        "sparse", [(low, 0.0), (t, 0.0), (t + 0.3 * (high - t), 0.4), (high, 0.8)],
        [(t, 0.23, 0.30, 0.75), (t + 0.3 * (high - t), 0.86, 0.86, 0.86), (high, 0.9, 0.35, 0.1)],
        h, "opacity 0 up to %.4g (the %.0f%% quantile of the CC cube maxima), then rising to "
           "0.4 at %.4g and 0.8 at the maximum %.4g, per CC spacing"
           % (t, 100 * SPARSE_QUANTILE, t + 0.3 * (high - t), high))
    dense = TransferFunction(
        "dense", [(low, 0.004), (low + 0.5 * span, 0.03), (high, 0.25)],
        [(low, 0.23, 0.30, 0.75), (low + 0.5 * span, 0.86, 0.86, 0.86), (high, 0.9, 0.35, 0.1)],
        h, "opacity 0.004 at the minimum (so every tetrahedron is visible), 0.03 at mid-range, "
           "0.25 at the maximum, per CC spacing")
    return {"sparse": sparse, "dense": dense}


# ----------------------------------------------------------------------------
# Volumes
@dataclass
class Volume:
    key: str
    label: str
    thesis: str
    cc: object
    bcc: object
    analytic: object      # vtkBCCAnalyticField or None
    h: float              # CC spacing
    bounds: tuple         # of the CC volume: every camera of the volume frames it
    tfs: dict = None
    mesh: object = None   # the BCC volume's vtkUnstructuredGrid

    def dims(self, lattice):
        return tuple((self.bcc if lattice == "bcc" else self.cc).GetDimensions())


def load_volume(key, settings):
    label, filename, thesis = {v[0]: v[1:] for v in VOLUMES}[key]
    analytic = None
    if filename is None:
        ml = vtkBCCAnalyticField.MARSCHNER_LOBB
        cc, _ = harness.sample_field(ml, "cc", settings.ml_cc_dims)
        bcc, analytic = harness.sample_field(ml, "bcc", settings.ml_bcc_dims)
    else:
        if settings.data_dir is None:
            raise harness.BenchmarkError("no Testing/Data folder for %s" % label)
        cc, bcc = harness.data_volumes(settings.data_dir, filename, settings.shrink)
    volume = Volume(key, label, thesis, cc, bcc, analytic, min(cc.GetSpacing()), cc.GetBounds())
    low, high = cc.GetPointData().GetScalars().GetRange()
    volume.tfs = transfer_functions(low, high, sparse_threshold(cc), volume.h)
    return volume


def tetrahedral_mesh(volume):
    """The BCC volume as the vtkUnstructuredGrid of its Delaunay tetrahedra."""
    if volume.mesh is None:
        convert = vtkBCCImageDataToUnstructuredGrid()
        convert.SetInputData(volume.bcc)
        bccio.run_algorithm(convert, "cannot convert %s to tetrahedra" % volume.label)
        volume.mesh = convert.GetOutputDataObject(0)
    return volume.mesh


# ----------------------------------------------------------------------------
# Scenes: one offscreen window per mapper
class Scene:
    """An offscreen window drawing one volume with one mapper and transfer function."""

    def __init__(self, name, mapper, prop, volume, size):
        vtkRenderingCore, _ = _vtk()
        self.name = name
        self.mapper = mapper
        self.bounds = volume.bounds
        self.actor = vtkRenderingCore.vtkVolume()
        self.actor.SetMapper(mapper)
        self.actor.SetProperty(prop)
        self.renderer = vtkRenderingCore.vtkRenderer()
        self.renderer.AddVolume(self.actor)
        self.renderer.SetBackground(0.0, 0.0, 0.0)
        self.window = vtkRenderingCore.vtkRenderWindow()
        self.window.SetSize(size, size)
        self.window.SetOffScreenRendering(1)
        self.window.AddRenderer(self.renderer)
        self.size = size
        self.view = None
        self.first = None          # seconds of the first frame
        self.build = None          # structure build seconds of the first frame (our mapper)
        self.times = {}            # view -> [seconds of the timed frames]
        self.traversal = {}        # view -> [CPU traversal seconds] (our mapper)
        self.images = {}           # view -> RGB image
        self.errors = []
        self._watch_mapper()

    @property
    def ours(self):
        return hasattr(self.mapper, "GetNumberOfVisibleComplexes")

    def set_view(self, view):
        if view != self.view:
            self.renderer.SetActiveCamera(harness.orthographic_camera(self.bounds,
                                                                      VIEWS_BY_KEY[view]))
            self.view = view

    def _watch_mapper(self):
        """Collect the mapper's errors and warnings (the notes of the report). Only the
        mapper's: a fatal error of the window (no X server) must still reach stderr."""
        from vtkmodules.util.misc import calldata_type
        from vtkmodules.util.vtkConstants import VTK_STRING

        @calldata_type(VTK_STRING)
        def collect(_caller, event, text):
            message = "%s: %s" % (event.replace("Event", "").lower(),
                                  " ".join(str(text).split()))
            if message not in self.errors:
                self.errors.append(message)
        self.mapper.AddObserver("ErrorEvent", collect)
        self.mapper.AddObserver("WarningEvent", collect)

    def frame(self):
        start = time.perf_counter()
        self.window.Render()
        self.window.WaitForCompletion()
        return time.perf_counter() - start

    def first_frame(self, view):
        self.set_view(view)
        self.first = self.frame()
        if self.ours:
            self.build = self.mapper.GetLastStructureBuildTime()

    def timed_frame(self):
        seconds = self.frame()
        self.times.setdefault(self.view, []).append(seconds)
        if self.ours:
            self.traversal.setdefault(self.view, []).append(self.mapper.GetLastTraversalTime())

    def capture(self):
        """The last frame as an RGB image (floats in [0, 1], row 0 at the bottom)."""
        vtkRenderingCore, _ = _vtk()
        from vtkmodules.util.numpy_support import vtk_to_numpy

        grab = vtkRenderingCore.vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.ShouldRerenderOff()
        grab.Update()
        image = grab.GetOutput()
        width, height, _ = image.GetDimensions()
        pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(height, width, 3)
        self.images[self.view] = pixels.astype(np.float32) / 255.0

    def median(self, view):
        times = self.times.get(view)
        return statistics.median(times) if times else None

    def capabilities(self):
        return self.window.ReportCapabilities() or ""

    def close(self):
        self.window.Finalize()
        self.renderer.RemoveAllViewProps()
        self.actor = self.renderer = self.window = self.mapper = None


def ours_scene(name, volume, lattice, tf, model, size, order=_PT.EXACT):
    mapper = vtkBCCProjectedTetrahedraMapper()
    mapper.SetInputData(volume.bcc if lattice == "bcc" else volume.cc)
    mapper.SetOpticalModel(model.optical)
    if model.shading is not None:
        mapper.SetShadingModel(model.shading)
    mapper.SetVisibilityOrder(order)
    return Scene(name, mapper, tf.volume_property(model.shading is not None), volume, size)


def stock_scene(volume, tf, size):
    _, vtkRenderingVolume = _vtk()
    mapper = vtkRenderingVolume.vtkProjectedTetrahedraMapper()
    mapper.SetInputData(tetrahedral_mesh(volume))
    return Scene("stock", mapper, tf.volume_property(), volume, size)


def gpu_scene(volume, tf, size):
    _, vtkRenderingVolume = _vtk()
    mapper = vtkRenderingVolume.vtkGPUVolumeRayCastMapper()
    mapper.SetInputData(volume.cc)
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetSampleDistance(0.5 * volume.h)
    return Scene("gpu", mapper, tf.volume_property(), volume, size)


def measure_scenes(scenes, views, repeats, capture=True):
    """First frames (at the first view), then per view ``repeats`` rounds over the scenes in
    turn (alternating frame by frame), and the images of the last round."""
    for scene in scenes:
        if scene.first is None:
            scene.first_frame(views[0])
    for view in views:
        for scene in scenes:
            scene.set_view(view)
        for _ in range(repeats):
            for scene in scenes:
                scene.timed_frame()
        if capture:
            for scene in scenes:
                scene.capture()


# ----------------------------------------------------------------------------
# Results
@dataclass
class Results:
    settings: Settings
    machine: dict = dataclass_field(default_factory=dict)
    volumes: list = dataclass_field(default_factory=list)    # [{key, label, dims, tfs, ...}]
    # (volume, tf, method) -> {"first", "build", "ms" {view: median s}, "traversal", "psnr", "rms"}
    methods: dict = dataclass_field(default_factory=dict)
    # (volume, tf, lattice) -> statistics of the mapper
    stats: dict = dataclass_field(default_factory=dict)
    # (volume, tf, view) -> PSNR between the TRAVERSAL and the EXACT image
    order_psnr: dict = dataclass_field(default_factory=dict)
    images: dict = dataclass_field(default_factory=dict)     # (volume, tf) -> [(label, img, psnr)]
    notes: list = dataclass_field(default_factory=list)
    seconds: float = 0.0


#: method keys beside the per-model ones ("bcc:<model>", "cc:<model>")
STOCK = "stock"
GPU = "gpu"
TRAVERSAL = "bcc-traversal:" + DEFAULT_MODEL
METHOD_LABELS = {
    "bcc:" + DEFAULT_MODEL: "BCC PT (ours, exact order)",
    TRAVERSAL: "BCC PT (ours, traversal order)",
    "cc:" + DEFAULT_MODEL: "CC PT (ours, CC mode)",
    STOCK: "stock vtkProjectedTetrahedraMapper (BCC mesh)",
    GPU: "vtkGPUVolumeRayCastMapper (CC)",
}


def _record(results, volume, tf, key, scene, truth=None):
    entry = {"first": scene.first, "build": scene.build,
             "ms": {v: scene.median(v) for v in scene.times},
             "frames": {v: len(t) for v, t in scene.times.items()}}
    if scene.traversal:
        entry["traversal"] = {v: statistics.median(t) for v, t in scene.traversal.items()}
    if truth is not None and truth[0] in scene.images:
        image = scene.images[truth[0]]
        entry["psnr"] = psnr(image, truth[1])
        entry["rms"] = rms(image, truth[1])
    for message in scene.errors:
        note = "%s, %s TF, %s: VTK %s" % (volume.label, tf, key, message)
        if note not in results.notes:
            results.notes.append(note)
    results.methods[(volume.key, tf, key)] = entry
    return entry


def _statistics(mapper, data):
    tets = mapper.GetNumberOfTetrahedra()
    visible = mapper.GetNumberOfVisibleTetrahedra()
    complexes = mapper.GetNumberOfVisibleComplexes()
    return {
        "tetrahedra": tets, "points": data.GetNumberOfPoints(), "nz_tetrahedra": visible,
        "visible_fraction": visible / tets if tets else math.nan,
        "nz_complexes": complexes,
        "tets_per_complex": visible / complexes if complexes else math.nan,
        "tets_per_nz": tets / visible if visible else math.nan,
        "virtual_complexes": mapper.GetNumberOfVirtualComplexes(),
        "complex_vertices": mapper.GetNumberOfComplexVertices(),
        "drawn": mapper.GetNumberOfDrawnTetrahedra(),
        "memory": mapper.GetStructureMemorySize(),
        "thesis_memory": mapper.GetThesisMemoryEstimate(),
    }


def render_truth(volume, tf, settings, view):
    """The ground-truth image of one volume and transfer function (vtkBCCRayCastMapper)."""
    caster = vtkBCCRayCastMapper()
    caster.SetInputData(volume.cc)
    if volume.analytic is not None:
        caster.SetAnalyticField(volume.analytic)
        caster.SetSampleDistance(settings.truth_sample_distance_ml)
    else:
        caster.SetInterpolator(harness.new_interpolator("cc-cubic-bspline", volume.cc))
        caster.SetSampleDistance(settings.truth_sample_fraction * volume.h)
    caster.SetEarlyRayTerminationThreshold(0.999)
    camera = harness.orthographic_camera(volume.bounds, VIEWS_BY_KEY[view])
    image, _ = harness.render_to_image(caster, camera, settings.size, tf.volume_property(),
                                       dtype=np.float32)
    return image


def truth_description(settings):
    return ("vtkBCCRayCastMapper.RenderToImage with the same camera: for Marschner-Lobb the "
            "analytic field itself (SetAnalyticField), sample distance %g (CC h = %.4g); for "
            "Fuel and Neghip the CC volume under the interpolating cubic B-spline "
            "(cc-cubic-bspline), sample distance %g CC spacings; early ray termination at 0.999"
            % (settings.truth_sample_distance_ml, 2.0 / (settings.ml_cc_dims[0] - 1),
               settings.truth_sample_fraction))


def _check_settings(settings):
    unknown = [k for k in settings.volumes if k not in VOLUME_KEYS]
    unknown += [k for k in settings.views if k not in VIEW_KEYS]
    unknown += [k for k in settings.models if k not in MODELS_BY_KEY]
    if unknown:
        raise harness.BenchmarkError("unknown volume, view or model %s"
                                     % ", ".join(map(repr, unknown)))
    if not settings.views or not settings.volumes:
        raise harness.BenchmarkError("the benchmark needs at least one view and one volume")


def _chosen_models(settings):
    return [m for m in MODELS if m.key in settings.models or m.key == DEFAULT_MODEL]


def _measured_volumes(settings):
    """The volume keys a run measures (the data volumes need a Testing/Data folder)."""
    return [k for k in settings.volumes if k == "marschner-lobb" or settings.data_dir is not None]


def _step_weights(settings, key, dense):
    """Seconds on the reference machine of the steps of one volume and transfer function:
    {"truth", "scenes", "stock", "model" (one other optical model / shading scheme)}."""
    pixels = (settings.size / 512.0) ** 2
    if key == "marschner-lobb":
        samples = float(np.prod(settings.ml_cc_dims)) / 64.0 ** 3
        finer = 0.005 / settings.truth_sample_distance_ml
    else:
        samples = 1.0 / settings.shrink ** 3
        finer = 0.25 / settings.truth_sample_fraction
    frame = (COST_FRAME_DENSE if dense else COST_FRAME_SPARSE) * math.sqrt(pixels * samples)
    first = COST_SCENE + COST_FIRST * samples
    views = 1 if dense else len(settings.views)
    repeats = settings.dense_repeats if dense else settings.repeats
    scene = first + (1 + repeats * views) * frame
    stock = (COST_STOCK_FRAME_DENSE if dense else COST_STOCK_FRAME_SPARSE) * samples
    return {"truth": COST_TRUTH * pixels * finer * samples ** (1.0 / 3.0),
            "scenes": (4 if settings.gpu else 3) * scene,
            "stock": stock * (1 + settings.stock_repeats) if settings.stock else 0.0,
            "model": 0.0 if dense else 2 * scene}


def estimate_seconds(settings):
    """Estimated seconds of measure(settings) on the reference machine."""
    others = len([m for m in _chosen_models(settings) if m.key != DEFAULT_MODEL])
    total = 0.0
    for key in _measured_volumes(settings):
        for tf_key in TRANSFER_FUNCTIONS:
            w = _step_weights(settings, key, tf_key == "dense")
            total += w["truth"] + w["scenes"] + w["stock"] + others * w["model"]
    return total


def measure(settings, log=print):
    """Run every measurement of ``settings`` (announcing the estimated duration, then each
    step with the time left); returns the Results."""
    if not have_display():
        raise harness.BenchmarkError("no X display: run the projected-tetrahedra benchmark under "
                                     "xvfb-run -a")
    _check_settings(settings)
    progress = harness.Progress("projected tetrahedra", estimate_seconds(settings), log).start()
    keeper = harness.display_keeper()
    try:
        results = _measure(settings, progress)
    finally:
        keeper.Finalize()
    progress.done()
    return results


def _measure(settings, progress):
    started = time.perf_counter()
    results = Results(settings)
    models = _chosen_models(settings)
    views = list(settings.views)
    first_view = views[0]
    capabilities = ""
    measured = _measured_volumes(settings)
    for key in settings.volumes:
        if key not in measured:
            results.notes.append("no Testing/Data folder (--data DIR): %s skipped" % key)
            continue
        volume = load_volume(key, settings)
        results.volumes.append({
            "key": key, "label": volume.label, "thesis": volume.thesis,
            "bcc_dims": list(volume.dims("bcc")), "cc_dims": list(volume.dims("cc")),
            "bcc_points": volume.bcc.GetNumberOfPoints(),
            "cc_points": volume.cc.GetNumberOfPoints(),
            "tfs": {k: tf.description for k, tf in volume.tfs.items()}})
        for tf_key in TRANSFER_FUNCTIONS:
            tf = volume.tfs[tf_key]
            dense = tf_key == "dense"
            tf_views = [first_view] if dense else views
            repeats = settings.dense_repeats if dense else settings.repeats
            weights = _step_weights(settings, key, dense)
            progress.step("%s, %s TF: ground truth (%s view)" % (volume.label, tf_key, first_view),
                          weights["truth"])
            start = time.perf_counter()
            truth = (first_view, render_truth(volume, tf, settings, first_view))
            progress.log("  truth %.1f s" % (time.perf_counter() - start))
            sheet = results.images.setdefault((key, tf_key), [("truth", truth[1], None)])
            default = MODELS_BY_KEY[DEFAULT_MODEL]
            # the default model on both lattices, both visibility orders and the GPU ray caster,
            # frame by frame in turn
            scenes = [ours_scene("bcc:" + DEFAULT_MODEL, volume, "bcc", tf, default, settings.size),
                      ours_scene(TRAVERSAL, volume, "bcc", tf, default, settings.size,
                                 order=_PT.TRAVERSAL),
                      ours_scene("cc:" + DEFAULT_MODEL, volume, "cc", tf, default, settings.size)]
            if settings.gpu:
                scenes.append(gpu_scene(volume, tf, settings.size))
            progress.step("  %s: %s" % (", ".join(s.name for s in scenes), ", ".join(tf_views)),
                          weights["scenes"])
            measure_scenes(scenes, tf_views, repeats)
            if not capabilities:
                capabilities = scenes[0].capabilities()
            for scene in scenes:
                entry = _record(results, volume, tf_key, scene.name, scene, truth)
                if scene.name in METHOD_LABELS and "psnr" in entry:
                    sheet.append((scene.name, scene.images[first_view], entry["psnr"]))
            for lattice, scene in (("bcc", scenes[0]), ("cc", scenes[2])):
                results.stats[(key, tf_key, lattice)] = _statistics(
                    scene.mapper, volume.bcc if lattice == "bcc" else volume.cc)
            for view in tf_views:
                results.order_psnr[(key, tf_key, view)] = psnr(scenes[1].images[view],
                                                               scenes[0].images[view])
            for scene in scenes:
                scene.close()
            del scenes
            # stock VTK on the identical mesh (seconds per frame: the oblique view only)
            if settings.stock:
                tetrahedral_mesh(volume)
                scene = stock_scene(volume, tf, settings.size)
                progress.step("  stock vtkProjectedTetrahedraMapper: %s, 1 + %d frames"
                              % (first_view, settings.stock_repeats), weights["stock"])
                measure_scenes([scene], [first_view], settings.stock_repeats)
                entry = _record(results, volume, tf_key, STOCK, scene, truth)
                if "psnr" in entry:
                    sheet.append((STOCK, scene.images[first_view], entry["psnr"]))
                scene.close()
                del scene
            if dense:
                continue
            # the other optical models and shading schemes, BCC and CC in turn
            for model in models:
                if model.key == DEFAULT_MODEL:
                    continue
                pair = [ours_scene("bcc:" + model.key, volume, "bcc", tf, model, settings.size),
                        ours_scene("cc:" + model.key, volume, "cc", tf, model, settings.size)]
                progress.step("  %s: BCC, CC" % model.label, weights["model"])
                measure_scenes(pair, tf_views, repeats, capture=False)
                for scene in pair:
                    _record(results, volume, tf_key, scene.name, scene)
                    scene.close()
                del pair
        volume.mesh = None
    results.machine = harness.machine_description(capabilities)
    results.seconds = time.perf_counter() - started
    return results


# ----------------------------------------------------------------------------
# Derived figures
def cpu_ms(results, volume, tf, method, views):
    """Mean over ``views`` of the median CPU traversal time of our mapper, in ms."""
    entry = results.methods.get((volume, tf, method))
    cpu = entry.get("traversal", {}) if entry else {}
    chosen = [v for v in views if cpu.get(v) is not None]
    return 1000.0 * sum(cpu[v] for v in chosen) / len(chosen) if chosen else None


def frame_ms(results, volume, tf, method, views=None):
    """Mean over ``views`` (default: every view measured) of the median frame time, in ms."""
    entry = results.methods.get((volume, tf, method))
    if entry is None:
        return None
    ms = entry["ms"]
    chosen = [v for v in (views or ms) if ms.get(v) is not None]
    if not chosen:
        return None
    return 1000.0 * sum(ms[v] for v in chosen) / len(chosen)


def common_views(results, volume, tf, *methods):
    sets = [set(results.methods[(volume, tf, m)]["ms"]) for m in methods
            if (volume, tf, m) in results.methods]
    if len(sets) != len(methods):
        return None
    return [v for v in VIEW_KEYS if all(v in s for s in sets)]


def ratio(results, volume, tf, numerator, denominator):
    """Time of ``numerator`` over time of ``denominator`` on the views both measured."""
    views = common_views(results, volume, tf, numerator, denominator)
    if not views:
        return None
    a = frame_ms(results, volume, tf, numerator, views)
    b = frame_ms(results, volume, tf, denominator, views)
    return a / b if a and b else None


def stock_rows(results):
    """(a): per volume and TF: visible fraction, stock and our times, ratios, target, result."""
    rows = []
    for info in results.volumes:
        for tf in TRANSFER_FUNCTIONS:
            key = info["key"]
            if (key, tf, STOCK) not in results.methods:
                continue
            ours = "bcc:" + DEFAULT_MODEL
            value = ratio(results, key, tf, STOCK, ours)
            linear = ratio(results, key, tf, STOCK, "bcc:linear")
            views = common_views(results, key, tf, STOCK, ours)
            target = TARGET_STOCK_SPARSE if tf == "sparse" else TARGET_STOCK_DENSE
            stats = results.stats.get((key, tf, "bcc"), {})
            rows.append({
                "volume": info["label"], "tf": tf,
                "visible": stats.get("visible_fraction"),
                "stock_ms": frame_ms(results, key, tf, STOCK, views),
                "stock_first_ms": 1000 * results.methods[(key, tf, STOCK)]["first"],
                "stock_frames": sum(results.methods[(key, tf, STOCK)]["frames"].values()),
                "ours_ms": frame_ms(results, key, tf, ours, views),
                "ratio": value, "ratio_linear": linear,
                "target": (">= %gx" % target) if tf == "sparse" else "> 1x (faster)",
                "result": None if value is None else
                ("PASS" if (value >= target if tf == "sparse" else value > target) else "MISS")})
    return rows


def bcc_cc_rows(results):
    """(b): per volume and model: BCC ms, CC ms, BCC/CC, thesis BCC/CC, result."""
    rows = []
    for info in results.volumes:
        key = info["key"]
        for tf in TRANSFER_FUNCTIONS:
            for model in MODELS:
                bcc, cc = "bcc:" + model.key, "cc:" + model.key
                value = ratio(results, key, tf, bcc, cc)
                if value is None:
                    continue
                views = common_views(results, key, tf, bcc, cc)
                thesis = None
                if info["thesis"] and model.thesis and tf == "sparse":
                    b = THESIS_TABLE_7_4[(info["thesis"], "bcc")]["ms"][model.thesis]
                    c = THESIS_TABLE_7_4[(info["thesis"], "cc")]["ms"][model.thesis]
                    thesis = b / c
                entry_b = results.methods[(key, tf, bcc)]
                entry_c = results.methods[(key, tf, cc)]
                rows.append({
                    "volume": info["label"], "tf": tf, "model": model.label, "model_key": model.key,
                    "views": len(views),
                    "bcc_ms": frame_ms(results, key, tf, bcc, views),
                    "cc_ms": frame_ms(results, key, tf, cc, views),
                    "bcc_first_ms": 1000 * entry_b["first"], "cc_first_ms": 1000 * entry_c["first"],
                    "bcc_cpu_ms": cpu_ms(results, key, tf, bcc, views),
                    "cc_cpu_ms": cpu_ms(results, key, tf, cc, views),
                    "ratio": value, "thesis": thesis,
                    "result": "PASS" if value <= TARGET_BCC_CC else "MISS"})
    return rows


def geometric_mean(values):
    values = [v for v in values if v and v > 0 and math.isfinite(v)]
    return math.exp(sum(math.log(v) for v in values) / len(values)) if values else None


def accuracy_rows(results):
    """(c): per volume, TF and method: time at the truth's view, ratio to the GPU ray caster,
    PSNR and RMS against the truth."""
    rows = []
    first_view = results.settings.views[0]
    for info in results.volumes:
        key = info["key"]
        for tf in TRANSFER_FUNCTIONS:
            gpu = frame_ms(results, key, tf, GPU, [first_view])
            for method, label in METHOD_LABELS.items():
                entry = results.methods.get((key, tf, method))
                if entry is None:
                    continue
                ms = frame_ms(results, key, tf, method, [first_view])
                rows.append({"volume": info["label"], "tf": tf, "method": method, "label": label,
                             "ms": ms, "to_gpu": ms / gpu if ms and gpu else None,
                             "psnr": entry.get("psnr"), "rms": entry.get("rms")})
    return rows


def order_rows(results):
    """EXACT against TRAVERSAL: per volume, TF and view."""
    rows = []
    for info in results.volumes:
        key = info["key"]
        for tf in TRANSFER_FUNCTIONS:
            exact = results.methods.get((key, tf, "bcc:" + DEFAULT_MODEL))
            traversal = results.methods.get((key, tf, TRAVERSAL))
            if not exact or not traversal:
                continue
            for view in VIEW_KEYS:
                if view not in exact["ms"] or view not in traversal["ms"]:
                    continue
                rows.append({
                    "volume": info["label"], "tf": tf, "view": view,
                    "exact_ms": 1000 * exact["ms"][view],
                    "traversal_ms": 1000 * traversal["ms"][view],
                    "exact_cpu_ms": 1000 * exact.get("traversal", {}).get(view, math.nan),
                    "traversal_cpu_ms": 1000 * traversal.get("traversal", {}).get(view, math.nan),
                    "ratio": traversal["ms"][view] / exact["ms"][view],
                    "psnr": results.order_psnr.get((key, tf, view))})
    return rows


# ----------------------------------------------------------------------------
# Writing it down
def stock_table(results):
    lines = []
    for r in stock_rows(results):
        visible = format_number(100 * r["visible"], 3) + "%" if r["visible"] else "-"
        linear = format_number(r["ratio_linear"], 3) + "x" if r["ratio_linear"] else "-"
        lines.append([r["volume"], r["tf"], visible, format_ms(r["stock_first_ms"]),
                      "%s (%d)" % (format_ms(r["stock_ms"]), r["stock_frames"]),
                      format_ms(r["ours_ms"]), format_number(r["ratio"], 3) + "x", linear,
                      r["target"], r["result"] or "n/a"])
    return markdown_table(["volume", "TF", "visible tets", "stock first frame ms",
                           "stock ms (timed frames)", "ours ms (pre-int)", "stock / ours",
                           "stock / ours linear", "target", "result"], lines)


def bcc_cc_table(results):
    lines = []
    for r in bcc_cc_rows(results):
        cpu = (r["bcc_cpu_ms"] / r["cc_cpu_ms"]) if r["bcc_cpu_ms"] and r["cc_cpu_ms"] else None
        lines.append([r["volume"], r["tf"], r["model"], format_ms(r["bcc_first_ms"]),
                      format_ms(r["cc_first_ms"]), format_ms(r["bcc_ms"]), format_ms(r["cc_ms"]),
                      "%s / %s (%s)" % (format_ms(r["bcc_cpu_ms"]), format_ms(r["cc_cpu_ms"]),
                                        format_number(cpu, 3)),
                      format_number(r["ratio"], 3), format_number(r["thesis"], 3), r["result"]])
    return markdown_table(["volume", "TF", "model", "BCC first ms", "CC first ms", "BCC ms",
                           "CC ms", "CPU ms BCC / CC (ratio)", "BCC / CC", "thesis BCC / CC",
                           "result (<= %.2f)" % TARGET_BCC_CC], lines)


def accuracy_table(results):
    lines = [[r["volume"], r["tf"], r["label"], format_ms(r["ms"]), format_number(r["to_gpu"], 3),
              format_number(r["psnr"], 3), format_number(r["rms"], 3)]
             for r in accuracy_rows(results)]
    return markdown_table(["volume", "TF", "method", "ms (%s view)" % results.settings.views[0],
                           "time / GPU ray caster", "PSNR (dB)", "RMS"], lines)


def order_table(results):
    lines = [[r["volume"], r["tf"], r["view"], format_ms(r["exact_ms"]),
              format_ms(r["traversal_ms"]), format_ms(r["exact_cpu_ms"]),
              format_ms(r["traversal_cpu_ms"]), format_number(r["ratio"], 3),
              format_number(r["psnr"], 3)] for r in order_rows(results)]
    return markdown_table(["volume", "TF", "view", "EXACT ms", "TRAVERSAL ms", "EXACT CPU ms",
                           "TRAVERSAL CPU ms", "TRAVERSAL / EXACT", "PSNR between them (dB)"],
                          lines)


STAT_ROWS = (
    ("tetrahedra", "# tetrahedra", 0),
    ("points", "# data points", 0),
    ("nz_tetrahedra", "# nz tetrahedra", 0),
    ("visible_fraction", "nz tetrahedra / tetrahedra", 4),
    ("nz_complexes", "# nz traversal complexes", 0),
    ("tets_per_complex", "nz tetrahedra / traversal complex", 4),
    ("tets_per_nz", "tetrahedra / nz tetrahedra", 4),
    ("virtual_complexes", "# virtual complexes", 0),
    ("complex_vertices", "# complex vertices q", 0),
    ("memory", "structure memory (bytes)", 0),
    ("thesis_memory", "13 s + 17 t + 25 q (bytes)", 0),
)


def statistics_table(results, tf="sparse"):
    """(d): our statistics and timings beside the thesis's Table 7.4 (Fuel, Hipiph)."""
    columns = []   # (header, stats dict or None, thesis dict or None, volume key, lattice)
    for info in results.volumes:
        for lattice in ("bcc", "cc"):
            stats = results.stats.get((info["key"], tf, lattice))
            if stats is None:
                continue
            name = "%s %s" % (info["label"], lattice.upper())
            columns.append((name + " (ours)", stats, None, info["key"], lattice))
            thesis = THESIS_TABLE_7_4.get((info["thesis"], lattice)) if info["thesis"] else None
            if thesis:
                columns.append(("%s %s (thesis)" % (info["thesis"], lattice.upper()), None, thesis,
                                info["key"], lattice))
    header = ["statistic"] + [c[0] for c in columns]
    lines = []
    for key, label, digits in STAT_ROWS:
        line = [label]
        for _, stats, thesis, _, _ in columns:
            if stats is not None:
                value = stats.get(key)
                if digits:
                    line.append(format_number(value, digits))
                else:
                    line.append("-" if value is None else str(int(value)))
            else:
                value = thesis.get(key)
                if value is None and key == "visible_fraction":
                    value = thesis["nz_tetrahedra"] / thesis["tetrahedra"]
                line.append("-" if value is None else
                            (format_number(value, digits) if digits else str(value)))
        lines.append(line)
    line = ["first frame ms (structure build ms)"]
    for _, stats, thesis, key, lattice in columns:
        entry = results.methods.get((key, tf, "%s:%s" % (lattice, DEFAULT_MODEL)))
        line.append("%s (%s)" % (format_ms(1000 * entry["first"]),
                                 format_ms(1000 * (entry["build"] or 0)))
                    if stats is not None and entry else "-")
    lines.append(line)
    for model in MODELS:
        line = ["%s ms" % model.label]
        for _, stats, thesis, key, lattice in columns:
            if stats is not None:
                line.append(format_ms(frame_ms(results, key, tf, "%s:%s" % (lattice, model.key))))
            else:
                line.append(str(thesis["ms"][model.thesis]) if model.thesis else "-")
        lines.append(line)
    return markdown_table(header, lines)


def summary_rows(results):
    """[(target, measured, result)]: the headline checks (for the report)."""
    checks = []
    for r in stock_rows(results):
        checks.append(("stock vtkProjectedTetrahedraMapper / ours, %s, %s TF: %s"
                       % (r["volume"], r["tf"], r["target"]),
                       "%sx (%s vs %s ms)" % (format_number(r["ratio"], 3),
                                              format_ms(r["stock_ms"]), format_ms(r["ours_ms"])),
                       r["result"] or "n/a"))
    rows = [r for r in bcc_cc_rows(results) if r["tf"] == "sparse"]
    for info in results.volumes:
        mine = [r["ratio"] for r in rows if r["volume"] == info["label"]]
        mean = geometric_mean(mine)
        if mean is not None:
            checks.append(("BCC / CC frame time, %s, sparse TF, geometric mean of %d models: "
                           "<= %.2f"
                           % (info["label"], len(mine), TARGET_BCC_CC),
                           "%s (range %s to %s)" % (format_number(mean, 3),
                                                    format_number(min(mine), 3),
                                                    format_number(max(mine), 3)),
                           "PASS" if mean <= TARGET_BCC_CC else "MISS"))
    return checks


def summary_table(results):
    return markdown_table(["target", "measured", "result"], summary_rows(results))


def markdown_report(results, command=None):
    s = results.settings
    m = results.machine
    text = harness.markdown_heading("Projected tetrahedra on BCC volumes: speed and accuracy",
                                    command)
    text += [
        "vtkBCCProjectedTetrahedraMapper on BCC volumes against stock VTK's "
        "vtkProjectedTetrahedraMapper on the identical tetrahedral mesh, against its own CC mode "
        "(5 tetrahedra per cube) on the equivalent Cartesian volume, and against "
        "vtkGPUVolumeRayCastMapper; images compared with a ground truth. A benchmark: PASS/MISS "
        "is reported, never asserted.", "",
        "**Machine**: %s; %s, %d usable core(s); OpenGL renderer \"%s\" (%s), %s; 1-minute "
        "load average %.1f at the end of the run (the machine is shared: frames are noisy, "
        "compared methods are rendered alternately, frame by frame). %.0f s in all; times are "
        "for context, ratios are the result."
        % (m.get("platform"), m.get("cpu"), m.get("cores", 0), m.get("gl_renderer"),
           m.get("gl_kind"), m.get("gl_version"), m.get("load", math.nan), results.seconds), "",
        "**Protocol**: %dx%d pixels, orthographic cameras framing the CC volume's bounds, views "
        "(the direction rays travel along): %s. Frame time = wall time of "
        "vtkRenderWindow.Render() + WaitForCompletion() (glFinish). The first frame of every "
        "configuration (visibility structure, tables, shaders, textures) is reported apart; then "
        "%d timed frames per view with the sparse TF, the median kept; the dense TF is timed on "
        "the %s view only (%d frames), stock vtkProjectedTetrahedraMapper on the %s view only "
        "(%d frame(s) after the first: seconds per frame here). Times in (b) are means over the "
        "views of the per-view medians; (a) and (c) use the views both methods were timed on."
        % (s.size, s.size, ", ".join("%s %s" % (v, VIEWS_BY_KEY[v]) for v in s.views), s.repeats,
           s.views[0], s.dense_repeats, s.views[0], s.stock_repeats), "",
        "**Volumes**: BCC volumes are the Cartesian ones resampled by vtkBCCResampleFromCartesian "
        "(trilinear) or sampled by vtkBCCAnalyticSource; BCC tetrahedra are the Delaunay "
        "tetrahedra inside the lattice's bounds (fewer than the thesis's 6 per sample, which "
        "counts the boundary), CC ones 5 per cube (the thesis counts 5 per sample).", ""]
    for info in results.volumes:
        text.append("- %s: CC %s (%d samples), BCC %s (%d samples). Sparse TF: %s. Dense TF: %s."
                    % (info["label"], "x".join(map(str, info["cc_dims"])), info["cc_points"],
                       "x".join(map(str, info["bcc_dims"])), info["bcc_points"],
                       info["tfs"]["sparse"], info["tfs"]["dense"]))
    text += ["", "Colours: blue - white - orange over the opacity's range. Shading (rows with "
             "Gouraud/Phong): ambient 0.25, diffuse 0.7, specular 0.3, power 20, the renderer's "
             "headlight. The linear and exponential rows and every image comparison are "
             "unshaded. The GPU ray caster samples every 0.5 CC spacings (no auto-adjustment).", ""]
    text += ["## Targets", "", summary_table(results), ""]
    text += ["## (a) Against stock VTK on the identical mesh", "",
             "vtkBCCImageDataToUnstructuredGrid of the BCC volume rendered by "
             "vtkProjectedTetrahedraMapper (VTK %s; its own linear optical model, cell-centre "
             "depth sort every frame) and by our mapper with its default pre-integrated model "
             "(exact order); 'stock / ours linear' divides by our linear model instead (the stock "
             "mapper's optical model). Visible tets: our mapper's non-zero-opacity tetrahedra."
             % _vtk_version(), "", stock_table(results), ""]
    text += ["## (b) BCC against the mapper's CC mode", "",
             "Same mapper, same TF, BCC 45x45x90-class volume against the equivalent CC one "
             "(the rows of the thesis's Table 7.4, plus the unshaded pre-integrated model, the "
             "mapper's default). Thesis ratio: Table 7.4's BCC time over its CC time (Fuel, "
             "Hipiph). CPU ms: the mapper's GetLastTraversalTime (visibility order, projection, "
             "vertex generation: the work per tetrahedron); the rest of a frame is the "
             "rasterisation, here on the CPU too (software OpenGL), which scales with the "
             "covered pixels, not with the tetrahedra.", "", bcc_cc_table(results), ""]
    text += ["## (c) Against vtkGPUVolumeRayCastMapper, and image error", "",
             "Ground truth: %s. PSNR and RMS over the RGB image (8-bit window read back with "
             "vtkWindowToImageFilter, values in [0, 1]), all at the %s view. 'time / GPU ray "
             "caster' < 1 means faster than it. Two effects weigh on the BCC images: the BCC "
             "volumes of Fuel and Neghip are resampled from the CC data (trilinear) whose cubic "
             "B-spline is the truth, so they carry the resampling error; and the Delaunay "
             "tetrahedra of a BCC lattice fill its bounding box minus a sawtooth rim of up to "
             "T/2 at the x and y faces (the odd planes' half shift), which the CC cubes and the "
             "ray casters fill: with opacity at the boundary (the dense TF, Fuel's nozzle at "
             "x = 0) that rim is most of the BCC error; away from it the BCC images agree with "
             "vtkBCCRayCastMapper's barycentric scheme (the same piecewise-linear field)."
             % (truth_description(s), s.views[0]), "",
             accuracy_table(results), "",
             "![frame time against image error](projected_times.png)", "",
             "![images](projected_images.png)", ""]
    text += ["## Visibility order: EXACT (power order) against TRAVERSAL (complex by complex)", "",
             "BCC, pre-integrated. CPU ms: the mapper's GetLastTraversalTime (ordering, "
             "projection, vertex generation). The PSNR between the two images shows the "
             "TRAVERSAL order's error (the near-axis view has d_x + d_y and d_x + d_z of "
             "different signs, where no order of whole complexes is correct).", "",
             order_table(results), ""]
    text += ["## (d) Statistics beside the thesis's Table 7.4 (sparse TF)", "",
             "Ours from the mapper (GetNumberOfTetrahedra, ...VisibleTetrahedra, "
             "...VisibleComplexes, ...VirtualComplexes, ...ComplexVertices, "
             "GetStructureMemorySize, GetThesisMemoryEstimate) at %dx%d, this machine; thesis "
             "columns copied from %s ('nz': non-zero opacity; its memory formula "
             "m_e = 13 s + 17 t + 25 q, eq. 7.1, counts 13 bytes per sample for the data and "
             "its normals, which the structure memory of the mapper leaves out). Our timings "
             "are the means over the views of the median frame."
             % (s.size, s.size, THESIS_CITATION), "", statistics_table(results), ""]
    dense_stats = [(info["label"], lattice, results.stats.get((info["key"], "dense", lattice)))
                   for info in results.volumes for lattice in ("bcc", "cc")]
    dense_stats = [d for d in dense_stats if d[2]]
    if dense_stats:
        text += ["Dense TF: " + "; ".join(
            "%s %s %d of %d tetrahedra visible, %d complexes, structure %d bytes" % (
                label, lattice.upper(), st["nz_tetrahedra"], st["tetrahedra"], st["nz_complexes"],
                st["memory"]) for label, lattice, st in dense_stats) + ".", ""]
    if results.notes:
        text += ["## Notes", ""] + ["- %s" % n for n in results.notes] + [""]
    return "\n".join(text)


def _vtk_version():
    from vtkmodules.vtkCommonCore import vtkVersion
    return vtkVersion.GetVTKVersion()


MARKERS = {"bcc:" + DEFAULT_MODEL: "o", TRAVERSAL: "D", "cc:" + DEFAULT_MODEL: "s", STOCK: "^",
           GPU: "v"}


def time_error_plot(results, path):
    """Frame time against RMS image error, one point per method and volume, one panel per TF."""
    plt = harness.pyplot()
    rows = accuracy_rows(results)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.6), squeeze=False, constrained_layout=True)
    labels = [v["label"] for v in results.volumes]
    colours = dict(zip(labels, plt.cm.tab10.colors))
    for ax, tf in zip(axes[0], TRANSFER_FUNCTIONS):
        for r in rows:
            if r["tf"] != tf or not r["ms"] or r["rms"] is None:
                continue
            ax.scatter(r["ms"], r["rms"], marker=MARKERS[r["method"]], color=colours[r["volume"]],
                       edgecolors="k", linewidths=0.5, s=50)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("frame time (ms, %s view)" % results.settings.views[0])
        ax.set_ylabel("RMS image error against the truth")
        ax.set_title("%s transfer function" % tf)
        ax.grid(True, which="both", alpha=0.3)
    handles = [plt.Line2D([], [], marker=MARKERS[k], linestyle="", color="grey",
                          markeredgecolor="k", label=METHOD_LABELS[k]) for k in METHOD_LABELS]
    handles += [plt.Line2D([], [], marker="o", linestyle="", color=colours[v], label=v)
                for v in labels]
    axes[0][1].legend(handles=handles, loc="best", fontsize=7)
    fig.suptitle("Projected tetrahedra: frame time against image error (%s)"
                 % results.machine.get("gl_kind", ""), fontsize=10)
    fig.savefig(path, dpi=100)
    plt.close(fig)


SHEET_LABELS = {"truth": "truth", "bcc:" + DEFAULT_MODEL: "BCC PT exact",
                TRAVERSAL: "BCC PT traversal",
                "cc:" + DEFAULT_MODEL: "CC PT", STOCK: "stock PT", GPU: "GPU ray caster"}


def image_sheet(results, path):
    """Every image of the accuracy comparison: one row per volume and TF."""
    labels = {v["key"]: v["label"] for v in results.volumes}
    rows = []
    for key, images in results.images.items():
        row = []
        for name, image, value in images:
            title = SHEET_LABELS.get(name, name)
            if value is None:
                title = "%s, %s TF\n%s" % (labels[key[0]], key[1], title)
            else:
                title = "%s\n%s dB" % (title, format_number(value, 3))
            row.append((image, title))
        rows.append(row)
    return harness.image_grid(rows, path, "Projected tetrahedra images, %s view, PSNR against the "
                              "truth" % results.settings.views[0], interpolation="bilinear",
                              dpi=110)


def as_json(results):
    """Every figure of the run (what projected.json holds)."""
    return harness.json_clean({
        "settings": harness.settings_json(results.settings),
        "machine": results.machine,
        "volumes": results.volumes,
        "methods": [{"volume": v, "tf": t, "method": m, **e}
                    for (v, t, m), e in results.methods.items()],
        "stats": [{"volume": v, "tf": t, "lattice": l, **e}
                  for (v, t, l), e in results.stats.items()],
        "stock": stock_rows(results), "bcc_cc": bcc_cc_rows(results),
        "accuracy": accuracy_rows(results), "orders": order_rows(results),
        "targets": summary_rows(results),
        "notes": results.notes, "seconds": results.seconds,
    })


def write_report(results, out, command=None):
    """Write projected.md, projected.json, projected_times.png and projected_images.png."""
    return harness.write_outputs(
        out, ("projected.md", markdown_report(results, command)),
        ("projected.json", as_json(results)),
        [("projected_times.png", lambda path: time_error_plot(results, path)),
         ("projected_images.png", lambda path: image_sheet(results, path))])


def run(settings, out, log=print, command=None):
    """Measure, write the files to ``out`` and print the tables; returns the Results."""
    return harness.publish(measure(settings, log=log), out, write_report, markdown_report, log,
                           command)
