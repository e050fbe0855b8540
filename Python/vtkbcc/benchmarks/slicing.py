"""Texture slicing on BCC and CC volumes (``python3 -m vtkbcc slicing``; a benchmark, not a test).

vtkBCCTextureSlicingMapper (thesis chapter 4) measured by the suite's protocol: speed and
accuracy together, side by side in one run (every method rendered alternately, frame by frame),
medians of repeated frames (Render() + glFinish), the machine named. Volumes: Fuel and Neghip
(Testing/Data, CC 64^3 and resampled to BCC 45x45x90) and Marschner-Lobb sampled on CC 64^3 and
BCC 45x45x90, with a dense transfer function (every sample visible). Methods: 3D slicing on BCC
per scheme and on CC, 2D slicing (slices on the planes, multi-texture blending at h/2,
pre-integrated slabs) on BCC and CC, shaded 3D on both, vtkGPUVolumeRayCastMapper on CC and
vtkBCCGPURayCastMapper on BCC at the same sample distance (the equivalent CC spacing h).
Image error: PSNR against a ground truth rendered by vtkBCCRayCastMapper (the analytic field for
Marschner-Lobb, the CC data under the interpolating cubic B-spline for Fuel and Neghip).

Empty-space skipping (when --brain and/or --head are given): on the MNI152 brain and the CT
head with CT-like transfer functions (air and the background transparent), 3D slicing of the BCC
resampling and of the CC original with EmptySpaceSkipping on and off against stock
vtkGPUVolumeRayCastMapper on the CC original at the CC spacing, frames interleaved, ratios from
the same run, and the fraction of the slice area skipped (GetLastSkippedFraction; the early ray
termination that skipping adds to composite blending is not in it).

Outputs: slicing.md (tables, the issue's ratios beside the thesis's Table 7.3), slicing.json,
slicing_times.png (frame time against PSNR). Needs an X display (xvfb-run).
"""
import dataclasses
import os
import statistics
import time
from dataclasses import dataclass, field as dataclass_field

from . import harness
from .registry import Command, option, positive_int

VOLUMES = (
    ("fuel", "Fuel", "fuel_64x64x64_uint8.nhdr"),
    ("neghip", "Neghip", "neghip_64x64x64_uint8.nhdr"),
    ("marschner-lobb", "Marschner-Lobb", None),
)
VOLUME_KEYS = tuple(v[0] for v in VOLUMES)
DATA_FILES = tuple(v[2] for v in VOLUMES if v[2])
VIEWS = (("oblique", harness.OBLIQUE_VIEW), ("near-axis", (0.05, 0.1, -0.99)),
         ("near-diagonal", (0.56, 0.6, 0.57)))
VIEWS_BY_KEY = dict(VIEWS)

#: (key, label, lattice, mapper settings); mapper "gpu" is the GPU ray caster of the lattice
METHODS = (
    ("bcc-3d", "BCC 3D alternative-sheared-trilinear", "bcc", {}),
    ("bcc-3d-nearest", "BCC 3D nearest", "bcc", {"scheme": "nearest"}),
    ("bcc-3d-barycentric", "BCC 3D barycentric", "bcc", {"scheme": "barycentric"}),
    ("bcc-3d-trilinear-2", "BCC 3D trilinear-2", "bcc", {"scheme": "trilinear-2"}),
    ("bcc-3d-cosine", "BCC 3D cosine-bspline", "bcc", {"scheme": "cosine-bspline"}),
    ("cc-3d", "CC 3D trilinear", "cc", {}),
    ("bcc-2d", "BCC 2D", "bcc", {"mode": "2d"}),
    ("cc-2d", "CC 2D", "cc", {"mode": "2d"}),
    ("bcc-2d-blend", "BCC 2D multi-texture (h/2)", "bcc", {"mode": "2d", "blend": True}),
    ("cc-2d-blend", "CC 2D multi-texture (h/2)", "cc", {"mode": "2d", "blend": True}),
    ("bcc-2d-preint", "BCC 2D pre-integrated", "bcc", {"mode": "2d", "preint": True}),
    ("cc-2d-preint", "CC 2D pre-integrated", "cc", {"mode": "2d", "preint": True}),
    ("bcc-3d-shaded", "BCC 3D shaded", "bcc", {"shade": True}),
    ("cc-3d-shaded", "CC 3D shaded", "cc", {"shade": True}),
    ("cc-gpu", "vtkGPUVolumeRayCastMapper CC", "cc", {"gpu": True}),
    ("bcc-gpu", "vtkBCCGPURayCastMapper BCC", "bcc", {"gpu": True}),
)
METHOD_KEYS = tuple(m[0] for m in METHODS)
#: the methods timed on the MNI152 brain (one view; no ground truth at that size)
BRAIN_METHODS = ("bcc-3d", "cc-3d", "bcc-2d", "cc-2d", "cc-gpu", "bcc-gpu")
BRAIN_FILE = "mni152_t1_197x233x189_uint8.nhdr"
HEAD_FILE = "headsq_quarter_64x64x93_int16.nhdr"
COST_BRAIN = 90.0
COST_SKIPPING = 60.0  # seconds per volume of the skipping comparison
#: the least number of timed frames per method in the skipping comparison (its ratio to stock
#: is a target: the median of more alternated frames is steadier under a shared machine's load)
SKIP_FRAMES = 9

#: the skipping comparison: (key, label, lattice, options); "gpu" is stock vtkGPUVolumeRayCastMapper
SKIP_METHODS = (
    ("cc-gpu", "vtkGPUVolumeRayCastMapper CC", "cc", {"gpu": True}),
    ("bcc-3d-skip", "BCC 3D slicing, skipping", "bcc", {"skipping": True}),
    ("bcc-3d-noskip", "BCC 3D slicing, no skipping", "bcc", {"skipping": False}),
    ("cc-3d-skip", "CC 3D slicing, skipping", "cc", {"skipping": True}),
    ("cc-3d-noskip", "CC 3D slicing, no skipping", "cc", {"skipping": False}),
)
#: CT-like opacity per volume: (value, opacity) nodes as fractions of the scalar range, or values
#: (the CT head: air 0, skin from 500, bone from 1150, the values of VTK's head examples)
CT_OPACITY = {"brain": ((0.0, 0.0), (0.25, 0.0), (0.45, 0.05), (0.75, 0.4), (1.0, 0.8)),
              "head": ((0.0, 0.0), (400.0, 0.0), (600.0, 0.05), (1150.0, 0.4), (4000.0, 0.8))}
SKIP_TARGET = 0.8
LABELS = {m[0]: m[1] for m in METHODS}

#: (text, numerator, denominator, target, the thesis's Table 7.3 at 64^3 (ATI 9700))
RATIOS = (
    ("BCC 3D sheared / CC 3D slicing", "bcc-3d", "cc-3d", 1.0, "220 / 86 ms = 2.56"),
    ("BCC 3D sheared slicing / vtkGPUVolumeRayCastMapper CC", "bcc-3d", "cc-gpu", 1.0, "-"),
    ("CC 3D slicing / vtkGPUVolumeRayCastMapper CC", "cc-3d", "cc-gpu", None, "-"),
    ("BCC 2D / CC 2D slicing", "bcc-2d", "cc-2d", 0.8, "50-51 / 36 ms = 1.39-1.42"),
    ("BCC 2D multi-texture / CC 2D multi-texture", "bcc-2d-blend", "cc-2d-blend", None,
     "61-63 / 64 ms = 0.95-0.98"),
    ("BCC 2D pre-integrated / CC", "bcc-2d-preint", "cc-2d-preint", None, "66 / 58 ms = 1.14"),
    ("BCC 3D shaded / CC 3D shaded", "bcc-3d-shaded", "cc-3d-shaded", None,
     "412-415 / 262 ms = 1.58"),
)

SUMMARY_TITLE = "Texture slicing"
SUMMARY_TEXT = ("vtkBCCTextureSlicingMapper (thesis chapter 4): 3D slicing per scheme and 2D "
                "slicing on BCC against the same mapper on CC and the GPU ray casters; frame-time "
                "ratios, medians of alternated frames.")

# Seconds on the reference machine (2 cores, llvmpipe, 512^2): per frame, scene, truth.
COST_FRAME = 0.3
COST_SCENE = 0.5
COST_TRUTH = 10.0

COMMAND = Command(
    "slicing", help="texture slicing: BCC against CC and the GPU ray casters",
    description="Benchmark vtkBCCTextureSlicingMapper (thesis chapter 4) on Fuel, Neghip "
                "(BCC 45x45x90 resampled from CC 64^3) and Marschner-Lobb: 3D slicing per "
                "scheme and 2D slicing (on the planes, multi-texture blending, "
                "pre-integrated) on BCC and CC, shaded 3D, vtkGPUVolumeRayCastMapper on CC "
                "and vtkBCCGPURayCastMapper on BCC; median frame times of alternated frames "
                "and PSNR against a ground truth; the issue's ratios beside the thesis's "
                "Table 7.3. Writes slicing.md, slicing.json and slicing_times.png. Needs an "
                "X display (xvfb-run -a). About 4 minutes on 2 shared cores with software "
                "OpenGL (--quick under a minute).",
    epilog="Example: xvfb-run -a python3 -m vtkbcc slicing --quick --out slicing-quick",
    quick="256 pixels, 2 frames, the oblique view, data volumes shrunk", display=True,
    data="folder with fuel_64x64x64_uint8.nhdr and neghip_64x64x64_uint8.nhdr (default "
         "$BCC_DATA_DIR or a Testing/Data found near the package; without one, Marschner-Lobb "
         "only)")


@dataclass
class Settings:
    """What one run measures (defaults: the full benchmark)."""
    size: int = option(512, "window side in pixels (default 512)", type=positive_int,
                       metavar="PIXELS")
    repeats: int = option(5, "timed frames per view after the first (default 5)",
                          type=positive_int, metavar="N")
    views: tuple = option(("oblique", "near-axis"), "views among oblique, near-axis, "
                          "near-diagonal (default oblique near-axis)", nargs="+", metavar="V")
    volumes: tuple = option(VOLUME_KEYS, "volumes among fuel, neghip, marschner-lobb (default "
                            "all)", nargs="+", metavar="VOL")
    methods: tuple = METHOD_KEYS
    data_dir: str = None
    shrink: int = 1
    ml_cc_dims: tuple = (64, 64, 64)
    ml_bcc_dims: tuple = (45, 45, 90)
    truth_fraction: float = 0.25      # truth sample distance in CC spacings
    # the MNI152 .nhdr (197x233x189); None or absent: skipped
    brain: str = option(None, "the MNI152 brain (197x233x189): frame times of 3D/2D slicing and "
                        "the GPU ray casters; skipped with a message when absent", metavar="NHDR")
    # the CT head .nhdr (64x64x93); None or absent: skipped
    head: str = option(None, "the CT head (64x64x93): with --brain, the empty-space skipping "
                       "comparison against stock GPU ray casting; skipped when absent",
                       metavar="NHDR")
    quick: bool = False

    @classmethod
    def quick_settings(cls, **changes):
        """A quick look (under a minute): 256 pixels, 2 frames, the oblique view, data shrunk."""
        quick = cls(size=256, repeats=2, views=("oblique",), shrink=2, ml_cc_dims=(32, 32, 32),
                    ml_bcc_dims=(23, 23, 46), truth_fraction=0.5, quick=True)
        return dataclasses.replace(quick, **changes)


@dataclass
class Results:
    settings: Settings
    machine: dict = dataclass_field(default_factory=dict)
    # (volume label, view, method key) -> (median ms, PSNR dB, errors)
    table: dict = dataclass_field(default_factory=dict)
    # method key -> (median ms, errors) on the MNI152 brain, and why it was skipped
    brain: dict = dataclass_field(default_factory=dict)
    brain_note: str = ""
    # (volume label, method key) -> (median ms, skipped fraction, errors)
    skipping: dict = dataclass_field(default_factory=dict)
    skipping_note: str = ""
    seconds: float = 0.0


def _volumes(settings):
    keys = [k for k in settings.volumes if k == "marschner-lobb" or settings.data_dir]
    return [v for v in VOLUMES if v[0] in keys]


def estimate_seconds(settings):
    scale = (settings.size / 512.0) ** 2
    per_volume = len(settings.methods) * (COST_SCENE + len(settings.views) * (
        settings.repeats + 1) * COST_FRAME * scale) + len(settings.views) * COST_TRUTH * scale
    brain = COST_BRAIN if settings.brain and os.path.exists(settings.brain) else 0.0
    skipping = COST_SKIPPING * len(_skip_volumes(settings))
    return len(_volumes(settings)) * per_volume + brain + skipping


def _skip_volumes(settings):
    """(key, label, path) of the skipping comparison's volumes that exist."""
    found = [("brain", "MNI152 brain 197x233x189", settings.brain),
             ("head", "CT head 64x64x93", settings.head)]
    return [v for v in found if v[2] and os.path.exists(v[2])]


def _check(settings):
    unknown = [k for k in settings.volumes if k not in VOLUME_KEYS]
    unknown += [k for k in settings.views if k not in VIEWS_BY_KEY]
    unknown += [k for k in settings.methods if k not in METHOD_KEYS]
    if unknown:
        raise harness.BenchmarkError("unknown volume, view or method %s"
                                     % ", ".join(map(repr, unknown)))
    if not harness.have_display():
        raise harness.BenchmarkError("no X display: run the texture-slicing benchmark under "
                                     "xvfb-run -a")


def _property(low, high, h, shade=False):
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
    span = high - low
    opacity = vtkPiecewiseFunction()
    for x, y in ((low, 0.004), (low + 0.5 * span, 0.03), (high, 0.25)):
        opacity.AddPoint(x, y)
    colour = vtkColorTransferFunction()
    for x, r, g, b in ((low, 0.23, 0.30, 0.75), (low + 0.5 * span, 0.86, 0.86, 0.86),
                       (high, 0.9, 0.35, 0.1)):
        colour.AddRGBPoint(x, r, g, b)
    prop = vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(h)
    prop.SetInterpolationTypeToLinear()
    prop.SetShade(bool(shade))
    prop.SetAmbient(0.25)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.3)
    prop.SetSpecularPower(20.0)
    return prop


def _mapper(volumes, lattice, options, h):
    from .. import vtkBCCRendering
    data = volumes[lattice]
    if options.get("gpu"):
        if lattice == "cc":
            from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
            mapper = vtkOpenGLGPUVolumeRayCastMapper()
            mapper.AutoAdjustSampleDistancesOff()
            mapper.SetSampleDistance(h)
        else:
            mapper = vtkBCCRendering.vtkBCCGPURayCastMapper()  # samples at h itself
        mapper.SetInputData(data)
        return mapper
    mapper = vtkBCCRendering.vtkBCCTextureSlicingMapper()
    mapper.SetInputData(data)
    if "skipping" in options:
        mapper.SetEmptySpaceSkipping(options["skipping"])
    if options.get("mode") == "2d":
        mapper.SetModeTo2D()
    if options.get("blend"):
        mapper.MultiTextureBlendingOn()
        mapper.SetSliceSpacing(0.5 * h)
    if options.get("preint"):
        mapper.SetClassificationToPreIntegration()
    if options.get("scheme"):
        mapper.SetSchemeByName(options["scheme"])
    return mapper


class _Scene:
    """An offscreen window drawing one volume with one mapper."""

    def __init__(self, mapper, prop, size):
        from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume
        self.mapper = mapper
        self.errors = []
        mapper.AddObserver("ErrorEvent", lambda o, e: self.errors.append("error"))
        self.volume = vtkVolume()
        self.volume.SetMapper(mapper)
        self.volume.SetProperty(prop)
        self.renderer = vtkRenderer()
        self.renderer.AddVolume(self.volume)
        self.window = vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(size, size)
        self.window.AddRenderer(self.renderer)
        self.size = size
        self.times = {}

    def frame(self, view=None):
        start = time.perf_counter()
        self.window.Render()
        self.window.WaitForCompletion()
        seconds = time.perf_counter() - start
        if view is not None:
            self.times.setdefault(view, []).append(seconds)

    def capture(self):
        import numpy as np
        return harness.window_rgb(self.window).astype(np.float32)

    def close(self):
        self.window.Finalize()
        self.renderer.RemoveAllViewProps()


def _load(key, label, filename, settings):
    if filename is None:
        from ..vtkBCCFilters import vtkBCCAnalyticField as field_types
        cc, _ = harness.sample_field(field_types.MARSCHNER_LOBB, "cc", settings.ml_cc_dims)
        bcc, analytic = harness.sample_field(field_types.MARSCHNER_LOBB, "bcc", settings.ml_bcc_dims)
    else:
        cc, bcc = harness.data_volumes(settings.data_dir, filename, settings.shrink)
        analytic = None
    return {"cc": cc, "bcc": bcc}, analytic


def _truth(volumes, analytic, prop, camera, settings, h):
    from .. import vtkBCCRendering
    caster = vtkBCCRendering.vtkBCCRayCastMapper()
    caster.SetInputData(volumes["cc"])
    if analytic is not None:
        caster.SetAnalyticField(analytic)
    else:
        caster.SetInterpolator(harness.new_interpolator("cc-cubic-bspline", volumes["cc"]))
    caster.SetSampleDistance(settings.truth_fraction * h)
    caster.SetEarlyRayTerminationThreshold(0.999)
    image, _ = harness.render_to_image(caster, camera, settings.size, prop)
    return image


def measure(settings, log=print):
    """Every measurement of ``settings``; returns the Results."""
    _check(settings)
    progress = harness.Progress("texture-slicing benchmark", estimate_seconds(settings), log)
    progress.start()
    results = Results(settings)
    keeper = harness.display_keeper()
    start = time.perf_counter()
    capabilities = ""
    try:
        for key, label, filename in _volumes(settings):
            volumes, analytic = _load(key, label, filename, settings)
            h = min(volumes["cc"].GetSpacing())
            low, high = volumes["cc"].GetPointData().GetScalars().GetRange()
            methods = [m for m in METHODS if m[0] in settings.methods]
            scenes = [_Scene(_mapper(volumes, lattice, options, h),
                             _property(low, high, h, options.get("shade")), settings.size)
                      for _, _, lattice, options in methods]
            bounds = volumes["cc"].GetBounds()
            for view in settings.views:
                camera = harness.orthographic_camera(bounds, VIEWS_BY_KEY[view])
                for scene in scenes:
                    scene.renderer.SetActiveCamera(camera)
                    scene.frame()  # first frame: textures, tables, shaders
                for _ in range(settings.repeats):
                    for scene in scenes:  # alternated, frame by frame
                        scene.frame(view)
                truth = _truth(volumes, analytic, _property(low, high, h), camera, settings, h)
                for (mkey, _, _, options), scene in zip(methods, scenes):
                    value = None if options.get("shade") else harness.psnr(scene.capture(), truth)
                    results.table[(label, view, mkey)] = (
                        1000.0 * statistics.median(scene.times[view]), value, list(scene.errors))
                progress.step("%s, %s" % (label, view),
                              estimate_seconds(dataclasses.replace(
                                  settings, volumes=(key,), views=(view,))))
            capabilities = capabilities or scenes[0].window.ReportCapabilities() or ""
            for scene in scenes:
                scene.close()
        if settings.brain and os.path.exists(settings.brain):
            progress.step("MNI152 brain: resampling to BCC and %d methods" % len(BRAIN_METHODS),
                          COST_BRAIN)
            _measure_brain(settings, results)
        else:
            results.brain_note = ("MNI152 brain skipped: %s (give --brain, e.g. "
                                  "../shared/data/volumes/%s)" % (
                                      "%s is absent" % settings.brain if settings.brain
                                      else "no file given", BRAIN_FILE))
            log(results.brain_note)
        skip_volumes = _skip_volumes(settings)
        for key, label, path in skip_volumes:
            progress.step("%s: empty-space skipping" % label, COST_SKIPPING)
            _measure_skipping(settings, results, key, label, path)
        if not skip_volumes:
            results.skipping_note = ("Empty-space skipping not measured: give --brain and/or "
                                     "--head (../shared/data/volumes/%s, %s)" % (BRAIN_FILE,
                                                                                 HEAD_FILE))
            log(results.skipping_note)
    finally:
        keeper.Finalize()
    results.seconds = time.perf_counter() - start
    results.machine = harness.machine_description(capabilities)
    progress.done()
    return results


def _measure_brain(settings, results):
    """Frame times of BRAIN_METHODS on the MNI152 brain and its trilinear resampling to BCC
    (the oblique view, frames alternated)."""
    cc, bcc = harness.data_volumes(os.path.dirname(settings.brain) or ".",
                                   os.path.basename(settings.brain))
    volumes = {"cc": cc, "bcc": bcc}
    h = min(cc.GetSpacing())
    low, high = cc.GetPointData().GetScalars().GetRange()
    methods = [m for m in METHODS if m[0] in BRAIN_METHODS]
    scenes = [_Scene(_mapper(volumes, lattice, options, h), _property(low, high, h),
                     settings.size) for _, _, lattice, options in methods]
    camera = harness.orthographic_camera(cc.GetBounds(), VIEWS_BY_KEY["oblique"])
    for scene in scenes:
        scene.renderer.SetActiveCamera(camera)
        scene.frame()
    for _ in range(min(settings.repeats, 3)):
        for scene in scenes:
            scene.frame("oblique")
    for (key, _, _, _), scene in zip(methods, scenes):
        results.brain[key] = (1000.0 * statistics.median(scene.times["oblique"]),
                              list(scene.errors))
        scene.close()


def _ct_property(key, low, high, h):
    """The CT-like transfer function of volume `key` (CT_OPACITY) over [low, high]."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty
    opacity = vtkPiecewiseFunction()
    for x, y in CT_OPACITY[key]:
        opacity.AddPoint(low + x * (high - low) if key == "brain" else x, y)
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(low, 0.55, 0.25, 0.15)
    colour.AddRGBPoint(low + 0.5 * (high - low), 0.9, 0.7, 0.55)
    colour.AddRGBPoint(high, 1.0, 1.0, 0.95)
    prop = vtkVolumeProperty()
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(h)
    prop.SetInterpolationTypeToLinear()
    return prop


def _measure_skipping(settings, results, key, label, path):
    """SKIP_METHODS on one volume (the oblique view, frames alternated, medians)."""
    cc, bcc = harness.data_volumes(os.path.dirname(path) or ".", os.path.basename(path))
    volumes = {"cc": cc, "bcc": bcc}
    h = min(cc.GetSpacing())
    low, high = cc.GetPointData().GetScalars().GetRange()
    scenes = [_Scene(_mapper(volumes, lattice, options, h), _ct_property(key, low, high, h),
                     settings.size) for _, _, lattice, options in SKIP_METHODS]
    camera = harness.orthographic_camera(cc.GetBounds(), VIEWS_BY_KEY["oblique"])
    for scene in scenes:
        scene.renderer.SetActiveCamera(camera)
        scene.frame()
    for _ in range(max(settings.repeats, SKIP_FRAMES)):
        for scene in scenes:
            scene.frame("oblique")
    for (method, _, _, options), scene in zip(SKIP_METHODS, scenes):
        skipped = scene.mapper.GetLastSkippedFraction() if "skipping" in options else None
        results.skipping[(label, method)] = (1000.0 * statistics.median(scene.times["oblique"]),
                                             skipped, list(scene.errors))
        scene.close()


def skipping_rows(results):
    """(volume, method label, ms, ratio to stock, skipped fraction) per measured method."""
    rows = []
    for (volume, method), (ms, skipped, errors) in results.skipping.items():
        stock = results.skipping.get((volume, "cc-gpu"), (None,))[0]
        rows.append((volume, dict((m[0], m[1]) for m in SKIP_METHODS)[method]
                     + (" (%s)" % ", ".join(errors) if errors else ""), ms,
                     ms / stock if stock else None, skipped))
    return rows


def ratios(results):
    """(text, median ratio or None, target, thesis) per RATIOS row: the median over volumes and
    views of the per-view ratio of median frame times."""
    rows = []
    for text, a, b, target, thesis in RATIOS:
        values = [results.table[(v, w, a)][0] / results.table[(v, w, b)][0]
                  for (v, w, m) in results.table if m == a and (v, w, b) in results.table]
        rows.append((text, statistics.median(values) if values else None, target, thesis))
    return rows


def summary_rows(results):
    rows = []
    for volume, label, _, ratio, _ in skipping_rows(results):
        if label.startswith("BCC 3D slicing, skipping"):
            rows.append(("%s: %s / stock GPU CC <= %.1f" % (volume, label, SKIP_TARGET),
                         harness.format_number(ratio, 3),
                         "met" if ratio is not None and ratio <= SKIP_TARGET else "not met"))
    for text, value, target, _ in ratios(results):
        if target is not None:
            rows.append(("%s <= %.1f" % (text, target), harness.format_number(value, 3),
                         "met" if value is not None and value <= target else "not met"))
    return rows


def markdown_report(results, command=None):
    lines = harness.markdown_heading("Texture slicing (vtkBCCTextureSlicingMapper)", command)
    machine = results.machine
    lines += ["Machine: %s, %s cores, %s (load %.1f). %d x %d pixels, medians of %d alternated "
              "frames per view; views %s." % (machine.get("cpu"), machine.get("cores"),
                                              machine.get("gl_renderer"), machine.get("load", 0),
                                              results.settings.size, results.settings.size,
                                              results.settings.repeats,
                                              ", ".join(results.settings.views)), ""]
    lines.append(harness.markdown_table(
        ["ratio", "measured", "target", "thesis Table 7.3 (64^3)"],
        [(t, harness.format_number(v, 3), "<= %.1f" % g if g else "-", th)
         for t, v, g, th in ratios(results)]))
    lines += [""]
    lines.append(harness.markdown_table(
        ["volume", "view", "method", "ms (median)", "PSNR dB"],
        [(v, w, LABELS[m] + (" (%s)" % ", ".join(e) if e else ""), harness.format_ms(ms),
          "-" if db is None else "%.1f" % db) for (v, w, m), (ms, db, e) in results.table.items()]))
    lines += ["", "Shaded rows: no PSNR (the truth is unshaded). Run time %s."
              % harness.format_duration(results.seconds), ""]
    lines += ["## MNI152 brain (197x233x189, trilinear resampling to BCC, oblique view)", ""]
    if results.brain:
        cc3d = results.brain.get("cc-3d", (None,))[0]
        lines.append(harness.markdown_table(
            ["method", "ms (median)", "/ CC 3D slicing"],
            [(LABELS[k] + (" (%s)" % ", ".join(e) if e else ""), harness.format_ms(ms),
              "%.2f" % (ms / cc3d) if cc3d else "-") for k, (ms, e) in results.brain.items()]))
        lines.append("No ground truth at this size (frame times only).")
    else:
        lines.append(results.brain_note)
    lines += ["", "## Empty-space skipping (CT-like transfer functions, oblique view)", ""]
    if results.skipping:
        lines.append(harness.markdown_table(
            ["volume", "method", "ms (median)", "/ stock GPU CC", "slice area skipped"],
            [(v, m, harness.format_ms(ms), harness.format_number(r, 3),
              "-" if f is None else "%.1f%%" % (100.0 * f))
             for v, m, ms, r, f in skipping_rows(results)]))
        lines.append("Medians of %d alternated frames per method. "
                     "Stock: vtkGPUVolumeRayCastMapper on the CC original at the CC spacing; "
                     "target BCC 3D slicing with skipping <= %.1fx stock. Skipping also ends "
                     "rays early (front-to-back compositing); the area skipped counts only the "
                     "empty bricks." % (max(results.settings.repeats, SKIP_FRAMES), SKIP_TARGET))
    else:
        lines.append(results.skipping_note)
    return "\n".join(lines)


def _plot(results, path):
    plt = harness.pyplot()
    volumes = sorted({v for v, _, _ in results.table})
    figure, axes = plt.subplots(1, len(volumes), figsize=(6 * len(volumes), 5.5), squeeze=False)
    markers = "osD^v<>ph*XP+x12"
    for axis, volume in zip(axes[0], volumes):
        for n, key in enumerate(METHOD_KEYS):
            rows = [results.table[k] for k in results.table if k[0] == volume and k[2] == key]
            if not rows or rows[0][1] is None:
                continue
            colour = ("tab:green" if "gpu" in key else
                      "tab:blue" if key.startswith("bcc") else "tab:orange")
            axis.scatter(statistics.mean(r[0] for r in rows), statistics.mean(r[1] for r in rows),
                         marker=markers[n % len(markers)], color=colour, label=LABELS[key])
        axis.set_title(volume)
        axis.set_xlabel("median frame time (ms)")
        axis.set_ylabel("PSNR against the truth (dB)")
        axis.grid(alpha=0.3)
    axes[0][-1].legend(fontsize=7, loc="best")
    figure.tight_layout()
    figure.savefig(path, dpi=90)
    plt.close(figure)


def write_report(results, out, command=None):
    content = {"settings": harness.settings_json(results.settings), "machine": results.machine,
               "rows": [{"volume": v, "view": w, "method": m, "ms": ms, "psnr": db, "errors": e}
                        for (v, w, m), (ms, db, e) in results.table.items()],
               "ratios": [{"ratio": t, "value": v, "target": g, "thesis": th}
                          for t, v, g, th in ratios(results)],
               "brain": {k: {"ms": ms, "errors": e} for k, (ms, e) in results.brain.items()},
               "brain_note": results.brain_note,
               "skipping": [{"volume": v, "method": m, "ms": ms, "ratio_to_stock": r,
                             "skipped_fraction": f}
                            for v, m, ms, r, f in skipping_rows(results)],
               "skipping_note": results.skipping_note}
    return harness.write_outputs(out, ("slicing.md", markdown_report(results, command)),
                                 ("slicing.json", harness.json_clean(content)),
                                 [("slicing_times.png", lambda path: _plot(results, path))])


def run(settings, out, log=print, command=None):
    results = measure(settings, log)
    return harness.publish(results, out, write_report, markdown_report, log, command)
