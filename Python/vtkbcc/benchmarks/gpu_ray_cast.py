"""Benchmark of vtkBCCGPURayCastMapper: VTK's GPU ray caster on BCC volumes against VTK's own
vtkGPUVolumeRayCastMapper on the equivalent Cartesian volume.

For each volume (Marschner-Lobb sampled on BCC 45x45x90 and CC 64^3; Fuel and Neghip, CC 64^3
and their cubic B-spline resampling to BCC 45x45x90; the MNI152 brain 197x233x189 when the shared
data is present) and each GPU scheme: the frame time relative to the stock mapper on CC at the
equivalent sample distance (both step T/sqrt(2) = h; medians over several views, frames
alternated between the compared mappers), and the PSNR of the image against the ground truth
(vtkBCCRayCastMapper on the analytic field for Marschner-Lobb; on the CC data under the
interpolating cubic B-spline for Fuel and Neghip; none for the brain, whose BCC image is compared
with the CC one), beside the PSNR of the CPU ray caster with the barycentric, quintic and
two-lattice schemes at the same step (what the column can resolve), and where their error lies
(the share of each image's squared error in the footprint of the faces' outermost sample planes
and the PSNR outside it, the PSNRs of the volume with those planes replaced by their neighbours
and of the BCC volume with its samples taken from the reference, and the reconstruction error at
random points by distance from the faces). Also: the
equal-sample-count comparison (BCC 51x51x102 against CC 64^3), MIP and
iso-surface blending with the sheared and barycentric schemes, and the thesis's Table 7.2 (CPU ray
casting, Fuel) beside our ratios. With --brain and --ct (the MNI152 brain, the CT head): empty-space
skipping under a CT-like transfer function (opacity 0 below 30% of the range): frame times with
and without skipping for BCC (barycentric, sheared) and for the CC volume through
vtkBCCGPURayCastMapper, and for BCC and CC through vtkBCCTextureSlicingMapper (3D slicing, its
defaults), against the stock mapper on the CC original at the same step (frames interleaved), the
largest image difference between skipping on and off, and the fraction of the rays' samples
inside the volume that the ray caster skips (those before the first and after the last sample in
an occupied brick) beside the fraction that lie in empty bricks; for texture slicing the fraction
of the slice polygons' area that skipping leaves out. Writes gpu_ray_cast.md,
gpu_ray_cast.json and a speed-against-error plot.

Command: ``xvfb-run -a python3 -m vtkbcc gpu --out DIR [--data Testing/Data] [--brain NHDR]
[--ct NHDR] [--quick]``.
"""
import dataclasses
import math
import os
import statistics
from dataclasses import dataclass

import numpy as np

from . import harness
from .registry import Command, option, positive_int
from .harness import (BenchmarkError, Progress, display_keeper, format_ms, format_number,
                      machine_description, machine_summary, markdown_heading, markdown_table,
                      orthographic_camera, psnr, publish, pyplot, render_to_image, sample_field,
                      json_clean, settings_json, write_outputs)

SUMMARY_TITLE = "GPU ray casting"
SUMMARY_TEXT = ("vtkBCCGPURayCastMapper (VTK's GPU ray caster sampling the BCC reconstruction) "
                "against vtkGPUVolumeRayCastMapper on the equivalent Cartesian volume at the same "
                "sample distance; frame-time ratios from interleaved frames on one machine.")

#: (key, label, GPU scheme name); the first is the target's "sheared scheme"
SCHEMES = (
    ("sheared", "alternating sheared trilinear (1 fetch)", "alternating-sheared-trilinear"),
    ("nearest", "nearest", "nearest"),
    ("barycentric", "barycentric (linear box spline)", "barycentric"),
    ("trilinear-2", "trilinear-2 (linear DC-spline)", "trilinear-2"),
    ("cosine", "cosine-weighted B-spline", "cosine-bspline"),
    ("box-spline", "quintic box spline (interpolating)", "quintic-box-spline"),
    ("two-lattice", "two-lattice cubic B-spline (8 four-channel fetches)", "two-lattice-cubic-bspline"),
)
SCHEME_KEYS = tuple(s[0] for s in SCHEMES)
#: the quintic box spline's other GPU evaluations (vtkBCCGPURayCastMapper.QuinticEvaluation; the
#: default, 22 texel fetches in the paired layout, is "box-spline"): on request (--schemes)
QUINTIC_FORMS = (
    ("box-spline-linear", "quintic box spline, 16 hardware linear fetches", "quintic-box-spline",
     "SetQuinticEvaluationToLinearFetches"),
    ("box-spline-samples", "quintic box spline, samples' layout (32 fetches cell by cell)",
     "quintic-box-spline", "SetQuinticEvaluationToSampleLayout"),
)
SCHEMES_BY_KEY = {s[0]: s for s in SCHEMES + QUINTIC_FORMS}
CC = "cc"  # the stock mapper on the Cartesian volume

#: (key, label, Testing/Data file or None for the analytic field)
VOLUMES = (
    ("marschner-lobb", "Marschner-Lobb", None),
    ("fuel", "Fuel", "fuel_64x64x64_uint8.nhdr"),
    ("neghip", "Neghip", "neghip_64x64x64_uint8.nhdr"),
)
VOLUME_KEYS = tuple(v[0] for v in VOLUMES)
DATA_FILES = tuple(v[2] for v in VOLUMES if v[2])
BRAIN_FILE = "mni152_t1_197x233x189_uint8.nhdr"

VIEWS = ((-0.36, -0.48, -0.8), (0.7, -0.3, -0.65), (-0.2, 0.9, -0.4))

TARGET_SHEARED_TIME = 1.0     # sheared / CC frame time
TARGET_SHEARED_PSNR = -1.0    # sheared PSNR - CC PSNR (dB)
TARGET_BEST_TIME = 2.0        # the best scheme at equal count: within 2x the CC time ...
TARGET_MODES_TIME = 1.2       # MIP and iso-surface, sheared / CC
TARGET_SKIPPING_TIME = 1.0    # BCC barycentric with empty-space skipping / stock CC
TARGET_SLICING_SKIPPING_TIME = 0.8  # BCC 3D texture slicing with skipping / stock CC
CT_FILE = "headsq_quarter_64x64x93_int16.nhdr"

#: the empty-space skipping rows: (key, label, lattice, scheme or None for CC ("slicing": the
#: texture-slicing mapper with its default scheme), skipping or None for the stock mapper)
SKIPPING_SCENES = (
    ("cc", "stock vtkGPUVolumeRayCastMapper (CC)", "cc", None, None),
    ("cc-skip", "vtkBCCGPURayCastMapper on CC, skipping", "cc", None, True),
    ("cc-noskip", "vtkBCCGPURayCastMapper on CC, no skipping", "cc", None, False),
    ("barycentric-skip", "BCC barycentric, skipping", "bcc", "barycentric", True),
    ("barycentric-noskip", "BCC barycentric, no skipping", "bcc", "barycentric", False),
    ("sheared-skip", "BCC sheared, skipping", "bcc", "sheared", True),
    ("sheared-noskip", "BCC sheared, no skipping", "bcc", "sheared", False),
    ("slicing-skip", "BCC 3D texture slicing, skipping", "bcc", "slicing", True),
    ("slicing-noskip", "BCC 3D texture slicing, no skipping", "bcc", "slicing", False),
    ("cc-slicing-skip", "vtkBCCTextureSlicingMapper on CC, skipping", "cc", "slicing", True),
    ("cc-slicing-noskip", "vtkBCCTextureSlicingMapper on CC, no skipping", "cc", "slicing",
     False),
)

TARGET_TWO_LATTICE_TIME = 4.0  # two-lattice / barycentric frame time, at the highest GPU PSNR
TARGET_QUINTIC_TIME = 6.0     # quintic box spline / stock CC frame time

#: Mattausch 2003, Table 7.2 (CPU ray casting on an Athlon, Fuel 64^3, sample distance of the
#: bilinear interpolator): seconds, and the ratio to trilinear on CC
THESIS_TABLE_7_2 = (("trilinear (CC)", 5.803), ("alternative sheared trilinear", 6.648),
                    ("sheared trilinear", 6.787), ("barycentric", 7.246),
                    ("trilinear 2 samples", 10.351), ("trilinear 6 samples", 17.592))
THESIS_CITATION = ("Mattausch 2003 (TU Wien), sec. 7.3.2, Table 7.2: software ray casting, "
                   "Fuel, 512x512; Table 7.3 (texture slicing) belongs to the slicing benchmark.")

COMMAND = Command(
    "gpu", help="GPU ray casting: BCC schemes against vtkGPUVolumeRayCastMapper on CC",
    description="vtkBCCGPURayCastMapper with every GPU scheme on Marschner-Lobb (BCC 45x45x90 "
                "and 51x51x102 against CC 64^3), Fuel and Neghip (CC 64^3 and their cubic "
                "B-spline resampling to BCC) and, with --brain, the MNI152 brain, against "
                "VTK's vtkGPUVolumeRayCastMapper on the Cartesian volume at the same sample "
                "distance: frame-time ratios (interleaved frames, medians over views) and "
                "PSNR against the ground truth (CPU ray caster on the analytic field or the "
                "CC data under the cubic B-spline); MIP and iso-surface; the thesis's Table "
                "7.2 beside. Writes gpu_ray_cast.md, gpu_ray_cast.json and "
                "gpu_ray_cast_speed_error.png. Needs an X display. About 8 minutes here "
                "(2 shared cores, software OpenGL), --quick about a minute; it prints its "
                "estimate first, then every step with the time left.",
    epilog="Example: xvfb-run -a python3 -m vtkbcc gpu --out gpu-bench --data Testing/Data "
           "--brain ../shared/data/volumes/mni152_t1_197x233x189_uint8.nhdr",
    out="gpu-output", quick="128 pixels, one view, Marschner-Lobb only (about a minute)",
    display=True, data_when_quick=False,
    data="folder with the Fuel and Neghip files (default $BCC_DATA_DIR or a Testing/Data found "
         "near the package; without it Marschner-Lobb only)")

# Weights (seconds on the reference machine: 2 cores, Mesa llvmpipe) for the duration estimate.
COST_FRAME = {"cc": 0.3, "sheared": 0.3, "nearest": 0.35, "barycentric": 0.35,
              "trilinear-2": 0.55, "cosine": 0.9, "box-spline": 2.0, "two-lattice": 1.0,
              "box-spline-linear": 2.0, "box-spline-samples": 3.6}
COST_TRUTH = 13.0             # one 512x512 ground-truth image (per view)
COST_CPU_CHECK = 4.0          # one 512x512 CPU image of a scheme at the GPU step (per view)
#: the GPU schemes whose CPU evaluation (vtkBCCRayCastMapper with the factory scheme of the same
#: name) is rendered at the GPU's step beside the truth: what the PSNR column can resolve
CPU_CHECK_SCHEMES = ("barycentric", "box-spline", "two-lattice")
COST_SETUP = 4.0              # loading / resampling / first frames of one volume
#: distance bands (CC spacings h) from the nearest face of the volume's box for the point-sample
#: breakdown of the reconstruction error ("Where the error lies")
FACE_BANDS = ((0.0, 1.0), (1.0, 2.0), (2.0, 4.0), (4.0, math.inf))
FACE_POINTS = 200000          # random points per volume for that breakdown
COST_FACES = 3.0              # the breakdown's point evaluations of one volume


@dataclass
class Settings:
    """What one run measures (defaults: the full benchmark)."""
    size: int = option(512, "window size (default 512; --quick 128)", type=positive_int,
                       metavar="PIXELS")
    # timed frames per view and mapper (median over views x repeats)
    repeats: int = option(3, "timed frames per view and mapper (default 3)", type=positive_int,
                          metavar="N")
    views: int = 3
    volumes: tuple = VOLUME_KEYS
    schemes: tuple = option(SCHEME_KEYS, "GPU schemes among: sheared, nearest, barycentric, "
                            "trilinear-2, cosine, box-spline, two-lattice (default all), and the quintic's other "
                            "GPU forms box-spline-linear, box-spline-samples", nargs="+",
                            metavar="S")
    data_dir: str = None         # Testing/Data (Fuel, Neghip); None: Marschner-Lobb only
    brain: str = option(None, "the MNI152 brain (197x233x189); skipped with a message when "
                        "absent", metavar="NHDR")  # None: skipped with a message
    ml_cc_dims: tuple = (64, 64, 64)
    ml_bcc_dims: tuple = (45, 45, 90)
    ml_equal_dims: tuple = (51, 51, 102)
    truth_step_fraction: float = 0.25  # ground-truth sample distance in CC spacings
    modes: bool = True           # MIP and iso-surface rows
    cpu_check: bool = True       # the CPU schemes at the GPU step (CPU_CHECK_SCHEMES)
    faces: bool = True           # where the error lies: faces' sample planes, face bands
    ct: str = option(None, "the CT head (headsq_quarter_64x64x93_int16.nhdr): with --brain, the "
                     "empty-space skipping rows; skipped with a message when absent",
                     metavar="NHDR")  # None: skipped
    skipping: bool = option(True, "leave out the empty-space skipping rows",
                            flag="--no-skipping")  # rows on the brain and the CT head
    quick: bool = False

    @classmethod
    def quick_settings(cls, **changes):
        """A quick look (about a minute): 128 pixels, one view, Marschner-Lobb only."""
        quick = cls(size=128, repeats=1, views=1, volumes=("marschner-lobb",),
                    ml_cc_dims=(32, 32, 32), ml_bcc_dims=(23, 23, 46),
                    ml_equal_dims=(26, 26, 52), truth_step_fraction=0.5, quick=True)
        return dataclasses.replace(quick, **changes)


def scale_of(settings):
    return (settings.size / 512.0) ** 2


def estimate_seconds(settings):
    frames = settings.views * (settings.repeats + 1)
    per_volume = COST_SETUP + frames * (COST_FRAME["cc"] + sum(COST_FRAME[s] for s in settings.schemes))
    per_volume += settings.views * (COST_TRUTH + len(CPU_CHECK_SCHEMES) * COST_CPU_CHECK)
    scale = scale_of(settings)
    count = len(settings.volumes) + (1 if "marschner-lobb" in settings.volumes else 0)
    total = count * per_volume * scale
    if settings.faces:
        # the point samples of every volume; the data volumes without their faces' planes
        data = len([v for v in settings.volumes if v != "marschner-lobb"])
        total += len(settings.volumes) * COST_FACES + data * scale * settings.views * (
            COST_TRUTH + 2 * len(CPU_CHECK_SCHEMES) * COST_CPU_CHECK +
            2 * sum(COST_FRAME[s] for s in ("cc",) + tuple(settings.schemes)))
    if settings.modes:
        total += 2 * frames * 4 * COST_FRAME["sheared"] * scale
    if settings.brain:
        total += 60.0 + settings.views * (settings.repeats + 1) * 2.5 * (
            COST_FRAME["cc"] + COST_FRAME["sheared"] + COST_FRAME["barycentric"])
    if settings.skipping:
        volumes = (1 if settings.brain else 0) + (1 if settings.ct else 0)
        total += volumes * (10.0 + settings.views * (settings.repeats + 1) * 2.5 *
                            len(SKIPPING_SCENES) * COST_FRAME["cc"] * scale)
    return total


# ----------------------------------------------------------------------------
# Scenes (harness.VolumeScene)
def transfer_function(low, high, step):
    """Colour ramp over [low, high], opacity rising from 30% to full of the range; unit distance
    = the CC spacing, so both lattices composite the same optical depth."""
    rc = harness.rendering_modules()
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

    prop = rc.vtkVolumeProperty()
    colour = rc.vtkColorTransferFunction()
    r = high - low
    colour.AddRGBPoint(low, 0.1, 0.2, 1.0)
    colour.AddRGBPoint(low + 0.5 * r, 0.2, 1.0, 0.3)
    colour.AddRGBPoint(high, 1.0, 0.3, 0.1)
    alpha = vtkPiecewiseFunction()
    alpha.AddPoint(low, 0.0)
    alpha.AddPoint(low + 0.3 * r, 0.0)
    alpha.AddPoint(low + 0.6 * r, 0.3)
    alpha.AddPoint(high, 0.6)
    prop.SetColor(colour)
    prop.SetScalarOpacity(alpha)
    prop.SetScalarOpacityUnitDistance(step)
    prop.SetInterpolationTypeToLinear()
    return prop


def cc_mapper(step):
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

    mapper = vtkOpenGLGPUVolumeRayCastMapper()
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(step)
    return mapper


def bcc_mapper(scheme, step):
    from ..vtkBCCRendering import vtkBCCGPURayCastMapper

    mapper = vtkBCCGPURayCastMapper()
    if not mapper.SetSchemeByName(SCHEMES_BY_KEY[scheme][2]):
        raise BenchmarkError("the GPU ray caster does not know the scheme %s" % scheme)
    if len(SCHEMES_BY_KEY[scheme]) > 3:
        getattr(mapper, SCHEMES_BY_KEY[scheme][3])()
    mapper.SetAutoAdjustSampleDistances(0)
    mapper.SetSampleDistance(step)
    return mapper


def cameras(bounds, count):
    return [orthographic_camera(bounds, d) for d in VIEWS[:count]]


def time_scenes(scenes, views, repeats):
    """Median frame seconds per scene and the last image per scene and view; frames alternate
    between the scenes (the machine is shared), the first frame per view is not timed."""
    times = {key: [] for key in scenes}
    images = {key: [] for key in scenes}
    for camera in views:
        for scene in scenes.values():
            scene.frame(camera)
        for _ in range(repeats):
            for key, scene in scenes.items():
                times[key].append(scene.frame(camera))
        for key, scene in scenes.items():
            images[key].append(scene.rgb())
    return {key: statistics.median(t) for key, t in times.items()}, images


def truth_images(bcc, cc, field, prop, views, size, step):
    """Ground truth per view: the analytic field (``field``) or the CC data under the
    interpolating cubic B-spline, ray cast on the CPU at ``step``."""
    from ..vtkBCCFilters import vtkBCCInterpolatorFactory
    from ..vtkBCCRendering import vtkBCCRayCastMapper

    caster = vtkBCCRayCastMapper()
    if field is not None:
        caster.SetInputData(bcc)
        caster.SetAnalyticField(field)
    else:
        caster.SetInputData(cc)
        caster.SetInterpolator(vtkBCCInterpolatorFactory.NewByName("cc-cubic-bspline"))
    caster.SetSampleDistance(step)
    return [np.clip(render_to_image(caster, camera, size, prop)[0], 0.0, 1.0) for camera in views]


def cpu_images(bcc, scheme, prop, views, size, step):
    """The CPU ray caster's images of the BCC volume under the factory scheme of the GPU scheme
    ``scheme`` at ``step`` (the GPU's): the same reconstruction and step as the GPU image,
    sampled from each ray's entry as the truth is."""
    from ..vtkBCCFilters import vtkBCCInterpolatorFactory
    from ..vtkBCCRendering import vtkBCCRayCastMapper

    caster = vtkBCCRayCastMapper()
    caster.SetInputData(bcc)
    caster.SetInterpolator(vtkBCCInterpolatorFactory.NewByName(SCHEMES_BY_KEY[scheme][2]))
    caster.SetSampleDistance(step)
    return [np.clip(render_to_image(caster, camera, size, prop)[0], 0.0, 1.0) for camera in views]


def mean_psnr(images, truths):
    return float(np.mean([psnr(i, t) for i, t in zip(images, truths)]))


def without_face_planes(cc):
    """A copy of the Cartesian volume ``cc`` whose outermost sample plane on each of the six
    faces holds the values of the plane next to it (x, then y, then z): the reference without
    what lies only in the faces' sample planes (e.g. a boundary condition written into the
    first plane)."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

    nx, ny, nz = cc.GetDimensions()
    scalars = cc.GetPointData().GetScalars()
    values = vtk_to_numpy(scalars).reshape(nz, ny, nx).copy()
    for axis in (2, 1, 0):  # numpy axes of x, y, z
        if values.shape[axis] > 2:
            first = [slice(None)] * 3
            second = list(first)
            for end, neighbour in ((0, 1), (-1, -2)):
                first[axis], second[axis] = end, neighbour
                values[tuple(first)] = values[tuple(second)]
    copy = cc.NewInstance()
    copy.DeepCopy(cc)
    array = numpy_to_vtk(values.ravel(), deep=True)
    array.SetName(scalars.GetName() or "scalars")
    copy.GetPointData().SetScalars(array)
    return copy


def face_plane_footprint(truths, truths_without):
    """Per view, the pixels where the truth changes by more than 1/255 when the faces' sample
    planes are replaced by their neighbours (without_face_planes)."""
    return np.array([np.abs(a[..., :3] - b[..., :3]).max(axis=-1) > 1.0 / 255.0
                     for a, b in zip(truths, truths_without)])


def reference_samples(cc, bcc):
    """A copy of the BCC volume ``bcc`` whose samples are the reference at its sites: the CC
    data ``cc`` under the interpolating cubic B-spline (the truth's reconstruction, with its
    boundary), stored in the samples' own type (integers rounded and clamped, as the resampling
    stores them)."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

    scalars = bcc.GetPointData().GetScalars()
    dtype = vtk_to_numpy(scalars).dtype
    values = harness.evaluate(harness.new_interpolator("cc-cubic-bspline", cc),
                              harness.lattice_positions(bcc))
    if np.issubdtype(dtype, np.integer):
        limits = np.iinfo(dtype)
        values = np.clip(np.round(values), limits.min, limits.max)
    copy = bcc.NewInstance()
    copy.DeepCopy(bcc)
    array = numpy_to_vtk(np.ascontiguousarray(values.astype(dtype)), deep=True)
    array.SetName(scalars.GetName() or "scalars")
    copy.GetPointData().SetScalars(array)
    return copy


def still_images(cc, bcc, schemes, cpu_schemes, prop, views, settings, step):
    """(GPU images per scheme, and of the stock mapper on ``cc`` unless it is None; CPU images
    per CPU scheme) of one frame per view at ``step``, untimed."""
    gpu = {}
    for scheme in ((CC,) if cc is not None else ()) + tuple(schemes):
        scene = harness.VolumeScene(cc if scheme == CC else bcc,
                                    cc_mapper(step) if scheme == CC else bcc_mapper(scheme, step),
                                    prop, settings.size)
        gpu[scheme] = []
        for camera in views:
            scene.frame(camera)
            gpu[scheme].append(scene.rgb())
        scene.close()
    cpu = {scheme: cpu_images(bcc, scheme, prop, views, settings.size, step)
           for scheme in cpu_schemes}
    return gpu, cpu


def face_plane_images(cc, bcc, truths, prop, views, settings, schemes, cpu_schemes, step):
    """Where a data volume's error lies: the footprint masks per view of its faces' sample
    planes (without_face_planes); (the truth of the volume without them, its GPU images per
    scheme, its CPU images per CPU scheme at ``step``), the BCC volume resampled from it as the
    benchmark's own; and (GPU, CPU images) of ``bcc`` with its samples taken from the
    reference (reference_samples), or None when those samples are ``bcc``'s own (the
    resampling's spline is the reference's): its images then serve unchanged."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    cc_without = without_face_planes(cc)
    truths_without = truth_images(None, cc_without, None, prop, views, settings.size,
                                  settings.truth_step_fraction * cc_spacing(cc))
    without = still_images(cc_without, resampled(cc_without), schemes, cpu_schemes, prop, views,
                           settings, step)
    from_reference = reference_samples(cc, bcc)
    exact = None
    if not np.array_equal(vtk_to_numpy(from_reference.GetPointData().GetScalars()),
                          vtk_to_numpy(bcc.GetPointData().GetScalars())):
        exact = still_images(None, from_reference, schemes, cpu_schemes, prop, views, settings,
                             step)
    return face_plane_footprint(truths, truths_without), (truths_without,) + without, exact


def split_error(images, truths, masks):
    """(share of the squared RGB error inside ``masks``, PSNR over the pixels outside them) of
    ``images`` against ``truths``, all views together."""
    squared = np.array([np.sum((np.asarray(i)[..., :3] - t[..., :3]) ** 2, axis=-1)
                        for i, t in zip(images, truths)])
    total = float(squared.sum())
    outside = float(squared[~masks].sum()) / (3.0 * max(1, int((~masks).sum())))
    share = float(squared[masks].sum()) / total if total > 0.0 else 0.0
    return share, (math.inf if outside == 0.0 else 10.0 * math.log10(1.0 / outside))


def face_band_errors(key, label, cc, bcc, field, prop, schemes, seed=19):
    """Where the reconstruction error lies, from point samples: at FACE_POINTS random points
    of the BCC volume's box, each CPU scheme's value against the reference (the analytic field,
    or the CC data under the interpolating cubic B-spline), as the RMS error weighted by the
    transfer function's opacity at the reference value, per band of distance from the nearest
    face (FACE_BANDS, in CC spacings h), in % of the scalar range; and the deviation of the BCC
    samples themselves from the reference at the lattice sites (RMS and largest, per band).
    Rows: one per scheme, then the samples' two rows (scheme None, "statistic" rms, largest)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    h = cc_spacing(cc)
    low, high = cc.GetPointData().GetScalars().GetRange()
    span = (high - low) or 1.0
    bounds = bcc.GetBounds()
    lo, hi = np.array(bounds[0::2]), np.array(bounds[1::2])
    rng = np.random.default_rng(seed)
    xyz = lo + (hi - lo) * rng.random((FACE_POINTS, 3))
    sites = harness.lattice_positions(bcc)
    if field is not None:
        reference = harness.analytic_values(field, xyz)
        at_sites = harness.analytic_values(field, sites)
    else:
        truth = harness.new_interpolator("cc-cubic-bspline", cc)
        reference, at_sites = harness.evaluate(truth, xyz), harness.evaluate(truth, sites)
    table = [0.0] * 1024
    prop.GetScalarOpacity().GetTable(low, high, len(table), table)
    weight = np.interp(reference, np.linspace(low, high, len(table)), table)

    def band(points):
        return np.min(np.minimum(points - lo, hi - points), axis=1) / h

    distance, site_distance = band(xyz), band(sites)
    masks = [(distance >= a) & (distance < b) for a, b in FACE_BANDS]
    rows = []
    for scheme in schemes:
        name = SCHEMES_BY_KEY[scheme][2]
        interpolator = harness.new_interpolator(name, bcc)
        error = harness.evaluate(interpolator, xyz)
        squared = weight * (error - reference) ** 2

        def rms(m):
            return 100.0 * math.sqrt(squared[m].sum() / weight[m].sum()) / span \
                if weight[m].sum() > 0 else None

        rows.append({"volume": key, "label": label, "scheme": scheme,
                     "all": rms(np.ones(len(xyz), bool)), "bands": [rms(m) for m in masks],
                     "share_within_2h": float(squared[distance < 2.0].sum() / squared.sum())
                     if squared.sum() > 0 else 0.0})
    deviation = np.abs(vtk_to_numpy(bcc.GetPointData().GetScalars()).astype(float) - at_sites)
    site_masks = [np.ones(len(sites), bool)] + [(site_distance >= a) & (site_distance < b)
                                                for a, b in FACE_BANDS]
    for statistic, of in (("rms", lambda d: math.sqrt(float(np.mean(d ** 2))) if d.size else 0.0),
                          ("largest", lambda d: float(d.max(initial=0.0)))):
        values = [100.0 * of(deviation[m]) / span for m in site_masks]
        rows.append({"volume": key, "label": label, "scheme": None, "statistic": statistic,
                     "all": values[0], "bands": values[1:]})
    return rows


# ----------------------------------------------------------------------------
# Volumes
def marschner_lobb(settings, bcc_dims):
    from ..vtkBCCFilters import vtkBCCAnalyticField

    cc, field = sample_field(vtkBCCAnalyticField.MARSCHNER_LOBB, "cc", settings.ml_cc_dims)
    bcc, _ = sample_field(vtkBCCAnalyticField.MARSCHNER_LOBB, "bcc", bcc_dims)
    return cc, bcc, field


def resampled(cc):
    """The cubic B-spline resampling of a CC volume to the equivalent BCC lattice."""
    from .. import io as bccio
    from ..vtkBCCFilters import vtkBCCResampleFromCartesian

    resampler = vtkBCCResampleFromCartesian()
    resampler.SetInputData(cc)
    resampler.SetMethodToCubicBSpline()
    bccio.run_algorithm(resampler, "cannot resample to BCC")
    return bccio.detach(resampler.GetOutputDataObject(0))


def data_volume(data_dir, filename):
    from .. import io as bccio

    cc = bccio.read(os.path.join(data_dir, filename))
    return cc, resampled(cc), None


def cc_spacing(cc):
    return min(cc.GetSpacing())


def measure_volume(key, label, cc, bcc, field, settings, progress, schemes):
    """Rows of one volume: per scheme, the frame time ratio and the PSNR."""
    rc = harness.rendering_modules()  # noqa: F841
    from .. import io as bccio  # noqa: F401

    h = cc_spacing(cc)
    low, high = cc.GetPointData().GetScalars().GetRange()
    prop = transfer_function(low, high, h)
    bounds = cc.GetBounds()
    views = cameras(bounds, settings.views)
    scenes = {CC: harness.VolumeScene(cc, cc_mapper(h), prop, settings.size)}
    step_bcc = h  # T / sqrt(2) of the equivalent lattice
    for scheme in schemes:
        scenes[scheme] = harness.VolumeScene(bcc, bcc_mapper(scheme, step_bcc), prop,
                                             settings.size)
    progress.step("%s: frames of %s" % (label, ", ".join(scenes)),
                  settings.views * (settings.repeats + 1) *
                  (COST_FRAME["cc"] + sum(COST_FRAME[s] for s in schemes)))
    medians, images = time_scenes(scenes, views, settings.repeats)
    for scene in scenes.values():
        scene.close()
    truths = None
    if field is not None or key != "brain":
        progress.step("%s: ground truth on the CPU (%d views)" % (label, len(views)),
                      settings.views * COST_TRUTH)
        truths = truth_images(bcc, cc, field, prop, views, settings.size,
                              settings.truth_step_fraction * h)
    cpu_psnr = {}
    if truths is not None and settings.cpu_check and key != "marschner-lobb-equal":
        checked = [s for s in CPU_CHECK_SCHEMES if s in schemes]
        progress.step("%s: CPU %s at the GPU step" % (label, ", ".join(checked)),
                      settings.views * len(checked) * COST_CPU_CHECK)
        for scheme in checked:
            cpu_psnr[scheme] = cpu_images(bcc, scheme, prop, views, settings.size, step_bcc)
    masks = without = exact = None
    if truths is not None and settings.faces and field is None:
        progress.step("%s: without the faces' sample planes, and the samples from the "
                      "reference: truth, GPU and CPU images" % label,
                      settings.views * (COST_TRUTH + 2 * len(cpu_psnr) * COST_CPU_CHECK +
                                        2 * sum(COST_FRAME[s] for s in schemes)))
        masks, without, exact = face_plane_images(cc, bcc, truths, prop, views, settings,
                                                  schemes, tuple(cpu_psnr), step_bcc)
    rows = []
    for scheme in (CC,) + tuple(schemes):
        row = {"volume": key, "label": label, "scheme": scheme,
               "lattice": "CC %s" % "x".join(map(str, cc.GetDimensions())) if scheme == CC
               else "BCC %s" % "x".join(map(str, bcc.GetDimensions())),
               "samples": cc.GetNumberOfPoints() if scheme == CC else bcc.GetNumberOfPoints(),
               "frame_ms": 1000.0 * medians[scheme],
               "time_ratio": medians[scheme] / medians[CC]}
        if truths is not None:
            row["psnr"] = mean_psnr(images[scheme], truths)
            if scheme in cpu_psnr:
                row["cpu_psnr"] = mean_psnr(cpu_psnr[scheme], truths)
            if masks is not None:
                row["face_plane_pixels"] = float(np.mean(masks))
                row["face_plane_share"], row["psnr_outside_face_planes"] = split_error(
                    images[scheme], truths, masks)
                if scheme in cpu_psnr:
                    _, row["cpu_psnr_outside_face_planes"] = split_error(
                        cpu_psnr[scheme], truths, masks)
                truths_without, gpu_without, cpu_without = without
                row["psnr_without_face_planes"] = mean_psnr(gpu_without[scheme], truths_without)
                if scheme in cpu_without:
                    row["cpu_psnr_without_face_planes"] = mean_psnr(cpu_without[scheme],
                                                                    truths_without)
                gpu_exact, cpu_exact = exact if exact is not None else (
                    {s: images[s] for s in schemes}, cpu_psnr)
                if scheme in gpu_exact:
                    row["psnr_reference_samples"] = mean_psnr(gpu_exact[scheme], truths)
                if scheme in cpu_exact:
                    row["cpu_psnr_reference_samples"] = mean_psnr(cpu_exact[scheme], truths)
        else:
            row["psnr_vs_cc"] = mean_psnr(images[scheme], images[CC])
        rows.append(row)
    return rows, images, truths


def measure_modes(cc, bcc, settings, progress):
    """MIP and iso-surface frame-time ratios (BCC sheared and barycentric against CC)."""
    h = cc_spacing(cc)
    low, high = cc.GetPointData().GetScalars().GetRange()
    views = cameras(cc.GetBounds(), settings.views)
    rows = []
    for mode in ("mip", "isosurface"):
        prop = transfer_function(low, high, h)
        if mode == "isosurface":
            prop.SetShade(1)
            prop.GetIsoSurfaceValues().SetValue(0, low + 0.5 * (high - low))
        scenes = {CC: harness.VolumeScene(cc, cc_mapper(h), prop, settings.size)}
        for scheme in ("sheared", "barycentric"):
            scenes[scheme] = harness.VolumeScene(bcc, bcc_mapper(scheme, h), prop, settings.size)
        for scene in scenes.values():
            if mode == "mip":
                scene.mapper.SetBlendModeToMaximumIntensity()
            else:
                scene.mapper.SetBlendModeToIsoSurface()
        progress.step("Marschner-Lobb: %s frames" % mode,
                      settings.views * (settings.repeats + 1) * 3 * COST_FRAME["sheared"])
        medians, _ = time_scenes(scenes, views, settings.repeats)
        for scene in scenes.values():
            scene.close()
        for scheme in ("sheared", "barycentric"):
            rows.append({"mode": mode, "scheme": scheme, "cc_ms": 1000.0 * medians[CC],
                         "frame_ms": 1000.0 * medians[scheme],
                         "time_ratio": medians[scheme] / medians[CC]})
    return rows


def skipping_mapper(lattice, scheme, skipping, step):
    if skipping is None:
        return cc_mapper(step)
    if scheme == "slicing":
        from ..vtkBCCRendering import vtkBCCTextureSlicingMapper

        mapper = vtkBCCTextureSlicingMapper()  # 3D, slices at the equivalent CC spacing
        mapper.SetSliceSpacing(step)
    elif lattice == "bcc":
        mapper = bcc_mapper(scheme, step)
    else:
        from ..vtkBCCRendering import vtkBCCGPURayCastMapper

        mapper = vtkBCCGPURayCastMapper()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(step)
    mapper.SetEmptySpaceSkipping(skipping)
    return mapper


def skipped_fraction(mapper, camera, bounds, step, rays=64):
    """Of the samples inside ``bounds`` of ``rays`` x ``rays`` rays of the (orthographic or
    perspective) ``camera`` (step ``step`` from the entry, as the ray caster takes them): the
    fraction that the ray caster skips (before the ray's first and after its last sample in a
    brick ``mapper``'s last frame found occupied, vtkBCCGPURayCastMapper.GetOccupancy) and the
    fraction that lie in empty bricks; (0, 0) when it did not skip."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonDataModel import vtkImageData

    bricks = vtkImageData()
    if not mapper.GetOccupancy(bricks):
        return 0.0, 0.0
    nx, ny, nz = bricks.GetDimensions()
    occupied = vtk_to_numpy(bricks.GetPointData().GetScalars()).reshape(nz, ny, nx)
    spacing = np.array(bricks.GetSpacing())
    first = np.array(bricks.GetOrigin()) - 0.5 * spacing  # where brick 0 starts
    m = camera.GetCompositeProjectionTransformMatrix(1.0, -1.0, 1.0)
    inverse = np.linalg.inv(np.array([[m.GetElement(i, j) for j in range(4)] for i in range(4)]))
    xs = (np.arange(rays) + 0.5) / rays * 2.0 - 1.0
    x, y = np.meshgrid(xs, xs)

    def unproject(z):
        p = inverse @ np.stack([x.ravel(), y.ravel(), np.full(x.size, z), np.ones(x.size)])
        return (p[:3] / p[3]).T

    near, far = unproject(-1.0), unproject(1.0)
    direction = far - near
    direction /= np.linalg.norm(direction, axis=1)[:, None]
    low = np.array(bounds[0::2])
    high = np.array(bounds[1::2])
    with np.errstate(divide="ignore", invalid="ignore"):
        t0 = (low - near) / direction
        t1 = (high - near) / direction
    enter = np.nanmax(np.minimum(t0, t1), axis=1)
    leave = np.nanmin(np.maximum(t0, t1), axis=1)
    total = skipped = empty = 0
    last = np.array([nx - 1, ny - 1, nz - 1])
    for r in np.nonzero(leave > enter)[0]:
        t = enter[r] + step * np.arange(1, int((leave[r] - enter[r]) / step) + 1)
        if t.size == 0:
            continue
        points = near[r] + t[:, None] * direction[r]
        index = np.clip(np.floor((points - first) / spacing).astype(int), 0, last)
        hit = np.nonzero(occupied[index[:, 2], index[:, 1], index[:, 0]])[0]
        total += t.size
        skipped += t.size - (hit[-1] - hit[0] + 1 if hit.size else 0)
        empty += t.size - hit.size
    return (skipped / total, empty / total) if total else (0.0, 0.0)


def measure_skipping(key, label, cc, settings, progress):
    """Empty-space skipping rows of one CT-like volume (module doc)."""
    h = cc_spacing(cc)
    low, high = cc.GetPointData().GetScalars().GetRange()
    prop = transfer_function(low, high, h)
    progress.step("%s: resampling to BCC" % label, 10.0)
    bcc = resampled(cc)
    views = cameras(cc.GetBounds(), settings.views)
    scenes = {}
    for name, _, lattice, scheme, skipping in SKIPPING_SCENES:
        scenes[name] = harness.VolumeScene(bcc if lattice == "bcc" else cc,
                                           skipping_mapper(lattice, scheme, skipping, h), prop,
                                           settings.size)
    progress.step("%s: skipping on/off frames" % label,
                  settings.views * (settings.repeats + 1) * len(scenes) * COST_FRAME["cc"])
    medians, images = time_scenes(scenes, views, settings.repeats)
    fractions = {}
    for name, scene in scenes.items():
        if name.endswith("-skip") and "slicing" in name:
            fractions[name] = (scene.mapper.GetLastSkippedFraction(), None)  # the last frame's
        elif name.endswith("-skip"):
            # The last frame of each scene was drawn with the last view.
            fractions[name] = skipped_fraction(scene.mapper, views[-1],
                                               scene.mapper.GetBounds(), h)
    for scene in scenes.values():
        scene.close()
    rows = []
    for name, row_label, lattice, scheme, skipping in SKIPPING_SCENES:
        row = {"volume": key, "label": label, "scene": name, "mapper": row_label,
               "lattice": "%s %s" % (lattice.upper(), "x".join(map(str, (
                   bcc if lattice == "bcc" else cc).GetDimensions()))),
               "frame_ms": 1000.0 * medians[name], "time_ratio": medians[name] / medians["cc"]}
        if skipping:
            row["skipped_fraction"], empty = fractions[name]
            if empty is not None:
                row["empty_fraction"] = empty
            off = name.replace("-skip", "-noskip")
            row["max_difference_255"] = float(max(
                np.abs(a - b).max() for a, b in zip(images[name], images[off])) * 255.0)
        rows.append(row)
    return rows


@dataclass
class Results:
    settings: Settings
    machine: dict
    rows: list
    equal_rows: list
    mode_rows: list
    brain_rows: list
    brain_note: str
    figure_data: dict
    skipping_rows: list = dataclasses.field(default_factory=list)
    skipping_note: str = ""
    face_rows: list = dataclasses.field(default_factory=list)


def measure(settings, log=print):
    for scheme in settings.schemes:
        if scheme not in SCHEMES_BY_KEY:
            raise BenchmarkError("unknown scheme %r; known: %s" % (scheme, ", ".join(SCHEMES_BY_KEY)))
    for volume in settings.volumes:
        if volume not in VOLUME_KEYS:
            raise BenchmarkError("unknown volume %r; known: %s" % (volume, ", ".join(VOLUME_KEYS)))
    keeper = display_keeper()  # one window for the whole run
    capabilities = keeper.ReportCapabilities()
    progress = Progress("GPU ray casting benchmark", estimate_seconds(settings), log).start()
    rows, equal_rows, mode_rows, brain_rows, face_rows = [], [], [], [], []
    brain_note = ""
    figure_data = {}
    for key, label, filename in VOLUMES:
        if key not in settings.volumes:
            continue
        progress.step("%s: preparing the volumes" % label, COST_SETUP)
        if filename is None:
            cc, bcc, field = marschner_lobb(settings, settings.ml_bcc_dims)
        elif settings.data_dir is None:
            log("%s skipped: no Testing/Data (give --data)" % label)
            continue
        else:
            cc, bcc, field = data_volume(settings.data_dir, filename)
        volume_rows, images, truths = measure_volume(key, label, cc, bcc, field, settings,
                                                     progress, settings.schemes)
        rows += volume_rows
        figure_data[key] = volume_rows
        checked = [k for k in CPU_CHECK_SCHEMES if k in settings.schemes]
        if settings.faces and checked:
            progress.step("%s: reconstruction error by distance from the faces" % label,
                          COST_FACES)
            low, high = cc.GetPointData().GetScalars().GetRange()
            face_rows += face_band_errors(key, label, cc, bcc, field,
                                          transfer_function(low, high, cc_spacing(cc)), checked)
        if filename is None:
            progress.step("Marschner-Lobb at equal sample count: preparing", COST_SETUP)
            _, equal, _ = marschner_lobb(settings, settings.ml_equal_dims)
            equal_rows, _, _ = measure_volume("marschner-lobb-equal", "Marschner-Lobb, equal count",
                                              cc, equal, field, settings, progress,
                                              settings.schemes)
            if settings.modes:
                mode_rows = measure_modes(cc, bcc, settings, progress)
    if settings.brain and os.path.exists(settings.brain):
        from .. import io as bccio

        progress.step("MNI152 brain: reading and resampling to BCC", 60.0)
        cc = bccio.read(settings.brain)
        bcc = resampled(cc)
        brain_rows, _, _ = measure_volume("brain", "MNI152 brain", cc, bcc, None, settings,
                                          progress, ("sheared", "barycentric"))
    else:
        brain_note = ("MNI152 brain skipped: %s (give --brain, e.g. ../shared/data/volumes/%s)"
                      % ("%s is absent" % settings.brain if settings.brain else "no file given",
                         BRAIN_FILE))
        log(brain_note)
    skipping_rows, skipping_notes = [], []
    if settings.skipping:
        from .. import io as bccio

        for key, label, path in (("brain", "MNI152 brain", settings.brain),
                                 ("ct-head", "CT head", settings.ct)):
            if path and os.path.exists(path):
                skipping_rows += measure_skipping(key, label, bccio.read(path), settings, progress)
            else:
                skipping_notes.append("%s skipped: %s" % (label, "%s is absent" % path if path
                                                          else "no file given"))
    progress.done()
    keeper.Finalize()
    machine = machine_description(capabilities)
    machine["summary"] = "%s; OpenGL: %s (%s)" % (machine_summary(), machine["gl_renderer"], machine["gl_kind"])
    return Results(settings, machine, rows, equal_rows, mode_rows, brain_rows, brain_note,
                   figure_data, skipping_rows,
                   "; ".join(skipping_notes) + (" (give --brain and --ct, e.g. "
                                                 "../shared/data/volumes/%s and %s)"
                                                 % (BRAIN_FILE, CT_FILE) if skipping_notes else ""),
                   face_rows)


# ----------------------------------------------------------------------------
# Report
def _best_within(rows, limit):
    """The highest-PSNR BCC row within ``limit`` times the CC frame time."""
    candidates = [r for r in rows if r["scheme"] != CC and r["time_ratio"] <= limit]
    return max(candidates, key=lambda r: r["psnr"]) if candidates else None


def summary_rows(results):
    out = []
    for key in VOLUME_KEYS:
        rows = [r for r in results.rows if r["volume"] == key]
        cc = next((r for r in rows if r["scheme"] == CC), None)
        sheared = next((r for r in rows if r["scheme"] == "sheared"), None)
        if cc and sheared and "psnr" in cc:
            ok = (sheared["time_ratio"] <= TARGET_SHEARED_TIME and
                  sheared["psnr"] >= cc["psnr"] + TARGET_SHEARED_PSNR)
            out.append(("%s: sheared <= %.1fx CC time, PSNR >= CC %+.0f dB" % (
                cc["label"], TARGET_SHEARED_TIME, TARGET_SHEARED_PSNR),
                "%.2fx, %.1f vs %.1f dB" % (sheared["time_ratio"], sheared["psnr"], cc["psnr"]),
                "PASS" if ok else "MISS"))
    if results.equal_rows:
        cc = next(r for r in results.equal_rows if r["scheme"] == CC)
        best = _best_within(results.equal_rows, TARGET_BEST_TIME)
        out.append(("ML equal count: best scheme within %.0fx CC time beats CC PSNR" % TARGET_BEST_TIME,
                    "%s %.2fx, %.1f vs %.1f dB" % (best["scheme"], best["time_ratio"], best["psnr"],
                                                  cc["psnr"]) if best else "none within 2x",
                    "PASS" if best and best["psnr"] > cc["psnr"] else "MISS"))
    for row in results.skipping_rows:
        if row["scene"] == "barycentric-skip":
            out.append(("%s: BCC barycentric with skipping <= %.1fx stock CC" % (
                row["label"], TARGET_SKIPPING_TIME), "%.2fx" % row["time_ratio"],
                "PASS" if row["time_ratio"] <= TARGET_SKIPPING_TIME else "MISS"))
        if row["scene"] == "slicing-skip":
            out.append(("%s: BCC texture slicing with skipping <= %.1fx stock CC" % (
                row["label"], TARGET_SLICING_SKIPPING_TIME), "%.2fx" % row["time_ratio"],
                "PASS" if row["time_ratio"] <= TARGET_SLICING_SKIPPING_TIME else "MISS"))
    for row in results.mode_rows:
        if row["scheme"] == "sheared":
            out.append(("%s: sheared <= %.1fx CC time" % (row["mode"], TARGET_MODES_TIME),
                        "%.2fx" % row["time_ratio"],
                        "PASS" if row["time_ratio"] <= TARGET_MODES_TIME else "MISS"))
    return out + prefiltered_summary_rows(results)


def prefiltered_summary_rows(results):
    """The prefiltered schemes' targets per volume with a CPU reference: the two-lattice
    cubic B-spline has the highest PSNR of the GPU schemes at <= TARGET_TWO_LATTICE_TIME x the
    barycentric frame; the quintic box spline <= TARGET_QUINTIC_TIME x the stock frame."""
    out = []
    for key in VOLUME_KEYS:
        rows = {r["scheme"]: r for r in results.rows if r["volume"] == key and "psnr" in r}
        two, bary, quintic = rows.get("two-lattice"), rows.get("barycentric"), rows.get("box-spline")
        if two and bary:
            best = max((r for k, r in rows.items() if k != CC), key=lambda r: r["psnr"])
            ratio = two["frame_ms"] / bary["frame_ms"]
            ok = best is two and ratio <= TARGET_TWO_LATTICE_TIME
            out.append(("%s: two-lattice highest GPU PSNR at <= %.0fx barycentric time" % (
                two["label"], TARGET_TWO_LATTICE_TIME),
                "%.2fx, %.1f dB (best other: %s %.1f dB)" % (
                    ratio, two["psnr"],
                    *max(((k, r["psnr"]) for k, r in rows.items() if k not in (CC, "two-lattice")),
                         key=lambda kv: kv[1])),
                "PASS" if ok else "MISS"))
        if quintic:
            out.append(("%s: quintic box spline <= %.0fx stock time" % (
                quintic["label"], TARGET_QUINTIC_TIME), "%.2fx" % quintic["time_ratio"],
                "PASS" if quintic["time_ratio"] <= TARGET_QUINTIC_TIME else "MISS"))
    return out


def _scheme_label(key):
    return "stock vtkGPUVolumeRayCastMapper (CC)" if key == CC else SCHEMES_BY_KEY[key][1]


def markdown_report(results, command=None):
    s = results.settings
    lines = list(markdown_heading("GPU ray casting: BCC against Cartesian", command))
    lines.append("Machine: %s. %dx%d pixels, %d view(s), median of %d frame(s) per view, frames "
                 "alternated between the mappers; sample distance h (CC spacing) on both lattices "
                 "(T/sqrt(2) on BCC). Ratios are what to read: the machine is shared. No GPU here "
                 "means software OpenGL: the cost follows the texel fetches per sample."
                 % (results.machine.get("summary", "?"), s.size, s.size, s.views, s.repeats))
    lines.append("")
    lines.append("## Targets")
    lines.append(markdown_table(("target", "measured", "result"), summary_rows(results)))
    lines.append("")
    lines.append("## Frame time and error per scheme")
    table = []
    for r in results.rows + results.equal_rows:
        table.append((r["label"], r["lattice"], _scheme_label(r["scheme"]), format_ms(r["frame_ms"]),
                      "%.2f" % r["time_ratio"], format_number(r.get("psnr"), 3)))
    lines.append(markdown_table(("volume", "lattice", "mapper / scheme", "frame ms",
                                 "time / CC", "PSNR vs truth dB"), table))
    checked = [r for r in results.rows if "cpu_psnr" in r]
    if checked:
        lines.append("")
        lines.append("## What the PSNR resolves: the CPU schemes at the GPU step")
        lines.append("vtkBCCRayCastMapper with the same reconstruction (the factory scheme of the "
                     "same name) at the GPU's sample distance h, against the same truth (sampled "
                     "at %g h): at equal step the images differ from the truth mostly by the "
                     "step, so schemes whose CPU PSNRs tie here cannot be told apart by the "
                     "column above either." % s.truth_step_fraction)
        lines.append(markdown_table(("volume", "scheme", "GPU PSNR vs truth dB",
                                     "CPU PSNR vs truth dB (same step)"),
                                    [(r["label"], r["scheme"], format_number(r["psnr"], 3),
                                      format_number(r["cpu_psnr"], 3)) for r in checked]))
    lines += faces_report(results)
    if results.mode_rows:
        lines.append("")
        lines.append("## Blend modes (Marschner-Lobb, BCC %s against CC %s)"
                     % ("x".join(map(str, s.ml_bcc_dims)), "x".join(map(str, s.ml_cc_dims))))
        lines.append(markdown_table(("mode", "scheme", "CC frame ms", "BCC frame ms", "time / CC"),
                                    [(r["mode"], r["scheme"], format_ms(r["cc_ms"]),
                                      format_ms(r["frame_ms"]), "%.2f" % r["time_ratio"])
                                     for r in results.mode_rows]))
    lines.append("")
    lines.append("## MNI152 brain (197x233x189, cubic B-spline resampling to BCC)")
    if results.brain_rows:
        lines.append(markdown_table(("mapper / scheme", "frame ms", "time / CC", "PSNR vs CC image dB"),
                                    [(_scheme_label(r["scheme"]), format_ms(r["frame_ms"]),
                                      "%.2f" % r["time_ratio"], format_number(r.get("psnr_vs_cc"), 3))
                                     for r in results.brain_rows]))
        lines.append("No ground truth for the brain (a 512x512 CPU reference takes too long here); "
                     "the BCC image is compared with the CC one.")
    else:
        lines.append(results.brain_note)
    lines.append("")
    lines.append("## Empty-space skipping (CT-like transfer function)")
    if results.skipping_rows:
        lines.append("Opacity 0 below 30% of the scalar range; BCC: the cubic B-spline resampling; "
                     "all at the CC spacing h; frames interleaved; time / stock is against the "
                     "stock mapper on the CC original. Skipped: the fraction of the rays' samples "
                     "inside the volume that the ray caster skips (each ray is cut to its samples "
                     "from the first to the last one in an occupied brick); in empty bricks: the "
                     "fraction that lie in empty bricks (64x64 rays of the last view; early ray "
                     "termination not modelled); texture-slicing rows: the fraction of the slice "
                     "polygons' area that skipping leaves out (the last frame). Difference: the "
                     "largest RGB difference between the frames with and without skipping (1/255 "
                     "units).")
        lines.append(markdown_table(
            ("volume", "lattice", "mapper", "frame ms", "time / stock", "skipped",
             "in empty bricks", "difference"),
            [(r["label"], r["lattice"], r["mapper"], format_ms(r["frame_ms"]),
              "%.2f" % r["time_ratio"],
              "%.0f%%" % (100.0 * r["skipped_fraction"]) if "skipped_fraction" in r else "-",
              "%.0f%%" % (100.0 * r["empty_fraction"]) if "empty_fraction" in r else "-",
              "%.0f" % r["max_difference_255"] if "max_difference_255" in r else "-")
             for r in results.skipping_rows]))
    else:
        lines.append(results.skipping_note or "Not measured.")
    lines.append("")
    lines.append("## Thesis Table 7.2 beside ours")
    cc_fuel = next((r for r in results.rows if r["volume"] == "fuel" and r["scheme"] == CC), None)
    ours = {r["scheme"]: r for r in results.rows if r["volume"] == "fuel"}
    mapping = {"trilinear (CC)": CC, "alternative sheared trilinear": "sheared",
               "barycentric": "barycentric", "trilinear 2 samples": "trilinear-2"}
    thesis_rows = []
    for name, seconds in THESIS_TABLE_7_2:
        key = mapping.get(name)
        mine = ours.get(key) if key and cc_fuel else None
        thesis_rows.append((name, "%.3f s" % seconds, "%.2f" % (seconds / THESIS_TABLE_7_2[0][1]),
                            "%.2f" % mine["time_ratio"] if mine else "-"))
    lines.append(markdown_table(("scheme", "thesis time", "thesis / CC", "ours (GPU, Fuel) / CC"),
                                thesis_rows))
    lines.append(THESIS_CITATION)
    return "\n".join(lines) + "\n"


def _db(value):
    return "-" if value is None else "%.2f" % value


def faces_report(results):
    """The "Where the error lies" section (empty when it was not measured)."""
    lines = []
    split = [r for r in results.rows if "face_plane_share" in r]
    if not (split or results.face_rows):
        return lines
    lines.append("")
    lines.append("## Where the error lies: the faces")
    if split:
        lines.append("Footprint: the pixels whose truth changes by more than 1/255 when the "
                     "outermost sample plane of each face of the CC volume is replaced by its "
                     "neighbour (what lies only in the faces' sample planes, e.g. a boundary "
                     "condition written into the first plane). Share: the part of the image's "
                     "squared error inside the footprint; outside: the PSNR over the other "
                     "pixels, against the same truth. Without the planes: the PSNR of the "
                     "volume with its faces' sample planes so replaced (resampled to BCC as "
                     "above) against its own truth, at the same step. Samples from the "
                     "reference: the BCC volume with its samples replaced by the reference at "
                     "its sites (the CC data under the truth's interpolating cubic B-spline, "
                     "boundary included, stored in the samples' type), against the same truth. "
                     "vtkBCCResampleFromCartesian resamples with that spline, so these columns "
                     "check the PSNR column; the samples' deviation from the reference (table "
                     "below) is their rounding to the samples' type and the clamping of the "
                     "spline's overshoot to its range (e.g. next to Fuel's inlet on the -x "
                     "face). The PSNR column and the targets above are unchanged by this "
                     "section.")
        lines.append(markdown_table(
            ("volume", "scheme", "footprint pixels", "GPU PSNR dB", "share in footprint",
             "GPU PSNR outside dB", "CPU PSNR outside dB (same step)",
             "GPU PSNR without the planes dB", "CPU PSNR without the planes dB",
             "GPU PSNR, samples from the reference dB", "CPU PSNR, samples from the reference dB"),
            [(r["label"], r["scheme"], "%.2f%%" % (100.0 * r["face_plane_pixels"]),
              _db(r["psnr"]), "%.1f%%" % (100.0 * r["face_plane_share"]),
              _db(r["psnr_outside_face_planes"]), _db(r.get("cpu_psnr_outside_face_planes")),
              _db(r["psnr_without_face_planes"]), _db(r.get("cpu_psnr_without_face_planes")),
              _db(r.get("psnr_reference_samples")), _db(r.get("cpu_psnr_reference_samples")))
             for r in split]))
    if results.face_rows:
        lines.append("")
        lines.append("Point samples (%d random points of the BCC volume's box per volume): the "
                     "CPU scheme's value against the reference (the analytic field; the CC data "
                     "under the interpolating cubic B-spline), RMS weighted by the transfer "
                     "function's opacity at the reference value, %% of the scalar range, by "
                     "distance from the nearest face in CC spacings h; share: the part of the "
                     "weighted squared error within 2 h of a face. \"BCC samples\": the RMS "
                     "and the largest deviation of the BCC volume's own samples from the "
                     "reference at the lattice sites, unweighted (%% of the range; 0 where they "
                     "are point samples of it; otherwise the rounding and clamping to the "
                     "samples' type)."
                     % FACE_POINTS)
        bands = ["%g-%g h" % b if math.isfinite(b[1]) else ">= %g h" % b[0] for b in FACE_BANDS]
        lines.append(markdown_table(
            ("volume", "scheme", "all") + tuple(bands) + ("share within 2 h",),
            [(r["label"], r["scheme"] or "BCC samples (%s)" % r["statistic"],
              format_number(r["all"], 3))
             + tuple(format_number(b, 3) for b in r["bands"])
             + ("%.1f%%" % (100.0 * r["share_within_2h"]) if "share_within_2h" in r else "-",)
             for r in results.face_rows]))
    return lines


def figure(results, path):
    """The speed-against-error plot, one panel per volume; False when there is nothing to draw."""
    keys = [k for k in results.figure_data]
    if not keys:
        return False
    plt = pyplot()
    fig, axes = plt.subplots(1, len(keys), figsize=(4.5 * len(keys), 4), squeeze=False)
    for ax, key in zip(axes[0], keys):
        rows = [r for r in results.figure_data[key] if "psnr" in r]
        for r in rows:
            marker = "s" if r["scheme"] == CC else "o"
            ax.plot(r["time_ratio"], r["psnr"], marker, color="k" if r["scheme"] == CC else None)
            ax.annotate("CC" if r["scheme"] == CC else r["scheme"], (r["time_ratio"], r["psnr"]),
                        fontsize=7, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_xlabel("frame time / stock CC")
        ax.set_ylabel("PSNR against the truth (dB)")
        ax.set_title(rows[0]["label"] if rows else key)
        ax.grid(True, alpha=0.3)
    fig.suptitle("GPU ray casting: speed against error (BCC schemes, stock CC)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def write_report(results, out, command=None):
    content = {"settings": settings_json(results.settings), "machine": results.machine,
               "rows": results.rows, "equal_count_rows": results.equal_rows,
               "mode_rows": results.mode_rows, "brain_rows": results.brain_rows,
               "skipping_rows": results.skipping_rows, "face_rows": results.face_rows,
               "summary": summary_rows(results)}
    return write_outputs(out, ("gpu_ray_cast.md", markdown_report(results, command)),
                         ("gpu_ray_cast.json", json_clean(content)),
                         [("gpu_ray_cast_speed_error.png", lambda path: figure(results, path))])


def run(settings, out, log=print, command=None):
    results = measure(settings, log)
    return publish(results, out, write_report, markdown_report, log, command)
