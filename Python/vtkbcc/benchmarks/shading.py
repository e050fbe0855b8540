"""Shading defaults: gradient sources per mapper (``python3 -m vtkbcc shading``; a benchmark).

Why it exists: shading with the derivative of a C0 scheme (barycentric, the default of the ray
casters; the inverse shear of texture slicing; trilinear-2; cosine-bspline) draws the lattice's
cells over the flat surfaces of real scans as a cross-hatch, because the derivative is constant
per tetrahedron (or jumps between cells). Every mapper therefore shades by default with gradients
that do not jump (docs/shading.md); this benchmark measures what each choice costs and gains:

1. Gradient angle error against the analytic gradient of Marschner-Lobb (f_M = 6, alpha = 0.25;
   BCC 45x45x90, vtkBCCAnalyticField) at random points, per gradient source: the derivative of
   each scheme, the sample estimates of vtkBCCGradientFilter (central differences 1 / 3, Sobel)
   reconstructed barycentrically and with the quintic box spline, and the central differences of
   the barycentric reconstruction one storage voxel apart (T, T, T/2) that the GPU ray caster's
   CENTRAL_DIFFERENCES computes; with the evaluation rate of each (M points/s, all threads).
2. Shaded images of CT-like volumes (the CT head and the MNI152 brain of ../shared/data/volumes
   when present; Fuel, Neghip, Nucleon of Testing/Data), resampled to BCC with
   vtkBCCResampleFromCartesian (trilinear), one surface-like transfer function (opacity 0 below
   30% of the range, 0.8 from 35%), Phong, an orthographic oblique view, per mapper and gradient
   source: PSNR against a fine reference (vtkBCCRayCastMapper, quintic box spline and its exact
   derivative, sample distance T/8), the cross-hatch (harness.flat_region_roughness: the RMS of
   the high-frequency part of image - reference over the reference's flat region, in % of full
   scale; what the lattice's cells add), the same against the Cartesian original under the CC
   cubic B-spline (independent of every BCC scheme) and the median frame time; the GPU ray
   caster with every scheme a user shades with, each with its default gradient source, and the
   target row per volume (the quintic box spline and the two-lattice cubic B-spline
   no rougher than barycentric, against the CC reference). Frames of the GPU mappers are
   alternated between gradient sources (the machine is shared).
3. With --pattern, the dotted-pattern study on the CT head and MNI152 and a noisy
   sphere: the quintic box spline's derivative against central differences, its prefilters
   (interpolating, quasi-interpolation, none; CPU), the GPU against the CPU ray caster for the
   same scheme and derivative, and Gaussian noise; cross-hatch and the difference's spectrum in
   the lattice's frequency band (band_energy).

Outputs: shading.md (tables), shading.json, shading_images_<volume>.png (the images per
mapper and source), shading_psnr_time.png (PSNR against frame time), with --pattern
shading_pattern_<study>.png (the differences). Needs an X display for the
OpenGL mappers (xvfb-run); without one they are skipped with a message.
"""
import math
import os
import statistics
import time
from dataclasses import dataclass, field as dataclass_field

import numpy as np

from . import harness
from .registry import Command, option, positive_int

#: (key, label, folder: "shared" (../shared/data/volumes) or "data" (Testing/Data), file, shrink)
VOLUMES = (
    ("ct-head", "CT head 64x64x93 (int16)", "shared", "headsq_quarter_64x64x93_int16.nhdr", 1),
    ("mni152", "MNI152 brain 197x233x189 (shrunk 2x)", "shared",
     "mni152_t1_197x233x189_uint8.nhdr", 2),
    ("fuel", "Fuel 64^3", "data", "fuel_64x64x64_uint8.nhdr", 1),
    ("neghip", "Neghip 64^3", "data", "neghip_64x64x64_uint8.nhdr", 1),
    ("nucleon", "Nucleon 41^3", "data", "nucleon_41x41x41_uint8.nhdr", 1),
)
VOLUME_KEYS = tuple(v[0] for v in VOLUMES)
DATA_FILES = tuple(v[3] for v in VOLUMES if v[2] == "data")

#: the rendering methods: (key, mapper, label, options, default: "new" / "old" / "")
#: "new" marks each mapper's current default, "old" the default it replaced.
METHODS = (
    ("cpu-bary-derivative", "cpu", "CPU barycentric, scheme derivative",
     {"scheme": "barycentric", "source": "interpolator"}, "old"),
    ("cpu-bary-cd3", "cpu", "CPU barycentric, CD3 estimate (automatic)",
     {"scheme": "barycentric", "source": "automatic"}, "new"),
    ("cpu-bary-sobel", "cpu", "CPU barycentric, Sobel estimate",
     {"scheme": "barycentric", "source": "estimate", "method": 3}, ""),
    ("cpu-quintic", "cpu", "CPU quintic box spline, derivative (automatic)",
     {"scheme": "quintic-box-spline", "source": "automatic"}, ""),
    ("gpu-bary-derivative", "gpu", "GPU barycentric, scheme derivative",
     {"scheme": "barycentric", "source": 0}, "old"),
    ("gpu-bary-cd", "gpu", "GPU barycentric, central differences (automatic)",
     {"scheme": "barycentric", "source": 2}, "new"),
    ("gpu-quintic", "gpu", "GPU quintic box spline, derivative (automatic)",
     {"scheme": "quintic-box-spline", "source": 2}, ""),
    ("gpu-two-lattice", "gpu", "GPU two-lattice cubic B-spline, derivative (automatic)",
     {"scheme": "two-lattice-cubic-bspline", "source": 2}, ""),
    ("gpu-shear", "gpu", "GPU sheared trilinear, central differences (automatic)",
     {"scheme": "alternating-sheared-trilinear", "source": 2}, ""),
    ("gpu-trilinear-2", "gpu", "GPU trilinear-2, central differences (automatic)",
     {"scheme": "trilinear-2", "source": 2}, ""),
    ("gpu-cosine", "gpu", "GPU cosine B-spline, central differences (automatic)",
     {"scheme": "cosine-bspline", "source": 2}, ""),
    ("slicing-shear-derivative", "slicing", "Slicing sheared trilinear, scheme derivative",
     {"source": 0}, "old"),
    ("slicing-shear-texture", "slicing", "Slicing sheared trilinear, CD3 texture (automatic)",
     {"source": 2}, "new"),
    ("slicing-bary-texture", "slicing", "Slicing barycentric, CD3 texture (automatic)",
     {"scheme": "barycentric", "source": 2}, ""),
    ("pt-cd3", "pt", "Projected tetrahedra, CD3 (default)", {"method": 2}, "new"),
    ("pt-cd1", "pt", "Projected tetrahedra, CD1", {"method": 0}, ""),
    ("pt-sobel", "pt", "Projected tetrahedra, Sobel", {"method": 3}, ""),
    ("pt-quintic", "pt", "Projected tetrahedra, quintic box spline at the samples",
     {"method": 5, "reconstruction": "quintic-box-spline"}, ""),
)
METHODS_BY_KEY = {m[0]: m for m in METHODS}
GL_MAPPERS = ("gpu", "slicing", "pt")

#: gradient sources of the angle table: (key, label, scheme, how)
#: how: "derivative", ("estimate", vtkBCCGradientFilter method), or "voxel-cd"
ANGLE_SOURCES = (
    ("bary-derivative", "barycentric derivative (old CPU/GPU default)", "barycentric", "derivative"),
    ("bary-cd3", "CD3 estimate, barycentric (new CPU default)", "barycentric", ("estimate", 2)),
    ("bary-cd1", "CD1 estimate, barycentric", "barycentric", ("estimate", 0)),
    ("bary-sobel", "Sobel estimate, barycentric", "barycentric", ("estimate", 3)),
    ("bary-voxel-cd", "central differences (T, T, T/2) of barycentric (new GPU default)",
     "barycentric", "voxel-cd"),
    ("shear-derivative", "alternating sheared trilinear derivative (old slicing default)",
     "alternating-sheared-trilinear", "derivative"),
    ("shear-cd3", "CD3 estimate, alternating sheared trilinear (new slicing default)",
     "alternating-sheared-trilinear", ("estimate", 2)),
    ("trilinear-2-derivative", "trilinear-2 derivative", "trilinear-2", "derivative"),
    ("cosine-derivative", "cosine-bspline derivative", "cosine-bspline", "derivative"),
    ("cosine-cd3", "CD3 estimate, cosine-bspline", "cosine-bspline", ("estimate", 2)),
    ("quintic-derivative", "quintic box spline derivative (automatic for it)",
     "quintic-box-spline", "derivative"),
    ("quintic-cd3", "CD3 estimate, quintic box spline", "quintic-box-spline", ("estimate", 2)),
)

SUMMARY_TITLE = "Shading defaults"
SUMMARY_TEXT = ("Gradient sources per mapper: angle error on Marschner-Lobb, PSNR and cross-hatch "
                "of shaded CT-like volumes against a fine quintic reference, frame times.")

COMMAND = Command(
    "shading", help="shading defaults: gradient sources of every mapper",
    description="Benchmark the gradient sources of every BCC mapper for shading: the angle "
                "error against the analytic gradient of Marschner-Lobb (BCC 45x45x90) and "
                "shaded images of CT-like volumes (the CT head and MNI152 brain of --volumes, "
                "Fuel, Neghip, Nucleon of --data) resampled to BCC, per mapper and gradient "
                "source: PSNR against a fine reference (quintic box spline, T/8), the "
                "cross-hatch ratio over flat regions, median frame times. Writes shading.md, "
                "shading.json and PNGs. The OpenGL mappers need an X display (xvfb-run -a; "
                "skipped without one). About 5 minutes on 2 shared cores with software "
                "OpenGL (--quick under 2 minutes).",
    epilog="Example: xvfb-run -a python3 -m vtkbcc shading --quick --volumes "
           "../shared/data/volumes",
    quick="128 pixels, one timed frame, 20000 points, reference at T/4",
    data="folder with fuel, neghip and nucleon .nhdr (default $BCC_DATA_DIR or a Testing/Data "
         "found near the package)")


@dataclass
class Settings:
    size: int = option(256, "image side in pixels (default 256)", type=positive_int,
                       metavar="PIXELS")
    # timed frames per method after an untimed first one
    repeats: int = option(3, "timed frames per method (default 3)", type=positive_int,
                          metavar="N")
    points: int = 100000            # random points of the angle table
    reference_step: float = 0.125   # reference sample distance in units of T
    step: float = 0.5               # sample distance of the CPU and GPU ray casters, units of T
    volumes: tuple = option(VOLUME_KEYS, "volumes among ct-head, mni152, fuel, neghip, nucleon "
                            "(default all; --quick: ct-head nucleon)", flag="--only", nargs="+",
                            metavar="VOL")
    methods: tuple = tuple(m[0] for m in METHODS)
    data_dir: str = None            # Testing/Data
    shared_dir: str = option(None, "folder with headsq_quarter_64x64x93_int16.nhdr and "
                             "mni152_t1_197x233x189_uint8.nhdr (e.g. ../shared/data/volumes); "
                             "each is skipped with a message when absent", flag="--volumes",
                             metavar="DIR")  # ../shared/data/volumes
    threshold: float = 0.3          # opacity rises from this fraction of the scalar range
    seed: int = 12
    pattern: bool = option(False, "add the dotted-pattern study (quintic derivative, prefilter, "
                           "GPU against CPU, noise; docs/shading.md) on the chosen CT/MRI "
                           "volumes and a noisy sphere")
    noise: tuple = (0.0, 0.005, 0.01, 0.02)   # noise levels of the study (of the range)
    quick: bool = False

    @classmethod
    def quick_settings(cls, **changes):
        """A quick look (about a minute): 128 pixels, one timed frame, 20000 points, the CT head
        (when present) and Nucleon, reference at T/4."""
        quick = cls(size=128, repeats=1, points=20000, reference_step=0.25,
                    volumes=("ct-head", "nucleon"), quick=True)
        for key, value in changes.items():
            setattr(quick, key, value)
        return quick


# ----------------------------------------------------------------------------
# Duration
_COST_POINT = 2.0e-5     # seconds per angle-table point (all sources, 2 cores)
_COST_VOLUME = 40.0      # seconds per volume at 256 pixels (reference and every method)


def _volume_weight(settings, key):
    scale = (settings.size / 256.0) ** 2 * (0.125 / settings.reference_step)
    return (_COST_VOLUME * scale + 10.0) * (4.0 if key == "mni152" else 1.0)


def estimate_seconds(settings):
    total = settings.points * _COST_POINT + sum(_volume_weight(settings, k)
                                                for k in settings.volumes)
    if settings.pattern:
        total += sum(_pattern_weight(settings, k) for k in settings.volumes
                     if k in PATTERN_VOLUMES) + _noise_weight(settings)
    return total


# ----------------------------------------------------------------------------
# Angle errors
def _estimate(volume, method):
    from .. import io as bccio
    from ..vtkBCCFilters import vtkBCCGradientFilter

    gradient = vtkBCCGradientFilter()
    gradient.SetInputData(volume)
    gradient.SetMethod(method)
    bccio.run_algorithm(gradient, "vtkBCCGradientFilter failed")
    return bccio.detach(gradient.GetOutputDataObject(0))


def _component_interpolators(scheme, volume):
    """Three interpolators of `scheme` over the components of the point array "Gradient"."""
    from vtkmodules.vtkCommonDataModel import vtkImageData

    copy = vtkImageData()
    copy.ShallowCopy(volume)
    copy.GetPointData().SetActiveScalars("Gradient")
    out = []
    for c in range(3):
        from ..vtkBCCFilters import vtkBCCInterpolatorFactory

        interpolator = vtkBCCInterpolatorFactory.NewByName(scheme)
        interpolator.SetViewDirection(*harness.OBLIQUE_VIEW)
        interpolator.SetComponent(c)
        if not interpolator.Initialize(copy):
            raise harness.BenchmarkError("%s cannot reconstruct the gradient array" % scheme)
        out.append(interpolator)
    return out


def angle_statistics(gradients, truth):
    """Mean, RMS and 95th percentile of the angle (degrees) between ``gradients`` and the analytic
    ``truth`` where |truth| >= 0.1 max |truth| (a vanishing estimate counts as 90 degrees)."""
    magnitude = np.linalg.norm(truth, axis=1)
    significant = magnitude >= 0.1 * magnitude.max()
    g, t = gradients[significant], truth[significant]
    length = np.linalg.norm(g, axis=1)
    cosine = np.where(length > 1e-12, np.sum(g * t, axis=1) / np.maximum(length, 1e-300)
                      / magnitude[significant], 0.0)
    angles = np.degrees(np.arccos(np.clip(cosine, -1.0, 1.0)))
    return {"mean": float(angles.mean()), "rms": float(np.sqrt(np.mean(angles ** 2))),
            "p95": float(np.percentile(angles, 95)), "points": int(angles.size)}


def measure_angles(settings, progress):
    """Rows {key, label, mean, rms, p95, rate (M points/s)} of ANGLE_SOURCES on Marschner-Lobb."""
    from ..vtkBCCFilters import vtkBCCAnalyticField

    progress.step("Marschner-Lobb BCC 45x45x90: gradient angles at %d points" % settings.points,
                  settings.points * _COST_POINT)
    volume, field = harness.sample_field(vtkBCCAnalyticField.MARSCHNER_LOBB, "bcc", (45, 45, 90))
    spacing = volume.GetSpacing()
    margin = 3.0 * max(spacing)
    rng = np.random.default_rng(settings.seed)
    xyz = rng.uniform(-1.0 + margin, 1.0 - margin, size=(settings.points, 3))
    truth = np.empty_like(xyz)
    g = [0.0, 0.0, 0.0]
    for n, p in enumerate(xyz.tolist()):
        field.EvaluateGradient(p, g)
        truth[n] = g
    estimates = {}
    rows = []
    for key, label, scheme, how in ANGLE_SOURCES:
        start = time.perf_counter()
        if how == "derivative":
            interpolator = harness.new_interpolator(scheme, volume)
            start = time.perf_counter()
            _, gradients = harness.evaluate(interpolator, xyz, True)
        elif how == "voxel-cd":
            interpolator = harness.new_interpolator(scheme, volume)
            start = time.perf_counter()
            gradients = np.empty_like(xyz)
            for a in range(3):
                offset = np.zeros(3)
                offset[a] = spacing[a]
                plus = harness.evaluate(interpolator, xyz + offset)
                minus = harness.evaluate(interpolator, xyz - offset)
                gradients[:, a] = (plus - minus) / (2.0 * spacing[a])
        else:
            method = how[1]
            if method not in estimates:
                estimates[method] = _estimate(volume, method)
            components = _component_interpolators(scheme, estimates[method])
            start = time.perf_counter()
            gradients = np.stack([harness.evaluate(c, xyz) for c in components], axis=1)
        seconds = time.perf_counter() - start
        row = {"key": key, "label": label, "scheme": scheme}
        row.update(angle_statistics(gradients, truth))
        row["rate"] = settings.points / seconds / 1e6 if seconds > 0 else math.inf
        rows.append(row)
    return rows


# ----------------------------------------------------------------------------
# Images
def surface_property(low, high, threshold, unit):
    """A shaded, surface-like transfer function over [low, high]: opacity 0 below
    low + threshold (high - low), 0.8 from 5% of the range above; bone-white colours."""
    rc = harness.rendering_modules()
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

    prop = rc.vtkVolumeProperty()
    colour = rc.vtkColorTransferFunction()
    colour.AddRGBPoint(low, 0.9, 0.75, 0.6)
    colour.AddRGBPoint(high, 1.0, 1.0, 0.95)
    alpha = vtkPiecewiseFunction()
    r = high - low
    alpha.AddPoint(low, 0.0)
    alpha.AddPoint(low + threshold * r, 0.0)
    alpha.AddPoint(low + (threshold + 0.05) * r, 0.8)
    alpha.AddPoint(high, 0.8)
    prop.SetColor(colour)
    prop.SetScalarOpacity(alpha)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    prop.SetAmbient(0.2)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.3)
    prop.SetSpecularPower(20.0)
    return prop


_CPU_SOURCES = {"interpolator": 0, "array": 1, "estimate": 2, "automatic": 3}


def new_mapper(kind, options, step):
    """The mapper of a method (`kind` of METHODS) with its options."""
    from .. import vtkBCCRendering as rendering
    from ..vtkBCCFilters import vtkBCCInterpolatorFactory

    if kind == "cpu":
        mapper = rendering.vtkBCCRayCastMapper()
        mapper.SetInterpolator(vtkBCCInterpolatorFactory.NewByName(options["scheme"]))
        mapper.SetSampleDistance(step)
        mapper.SetGradientSource(_CPU_SOURCES[options["source"]])
        if "method" in options:
            mapper.SetGradientMethod(options["method"])
        return mapper
    if kind == "gpu":
        mapper = rendering.vtkBCCGPURayCastMapper()
        mapper.SetSchemeByName(options["scheme"])
        mapper.SetGradientSource(options["source"])
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(step)
        return mapper
    if kind == "slicing":
        mapper = rendering.vtkBCCTextureSlicingMapper()
        if "scheme" in options:
            mapper.SetSchemeByName(options["scheme"])
        mapper.SetGradientSource(options["source"])
        return mapper
    # With options["reconstruction"] the input carries vtkBCCGradientFilter's RECONSTRUCTION
    # gradients of that scheme as its "Gradient" array, which the mapper uses when present.
    mapper = rendering.vtkBCCProjectedTetrahedraMapper()
    mapper.SetGradientMethod(options["method"])
    return mapper


def _with_reconstruction_gradient(volume, scheme):
    from .. import io as bccio
    from ..vtkBCCFilters import vtkBCCGradientFilter, vtkBCCInterpolatorFactory

    gradient = vtkBCCGradientFilter()
    gradient.SetInputData(volume)
    gradient.SetMethodToReconstruction()
    gradient.SetScheme(vtkBCCInterpolatorFactory.GetSchemeFromName(scheme))
    bccio.run_algorithm(gradient, "vtkBCCGradientFilter failed")
    return bccio.detach(gradient.GetOutputDataObject(0))


def load_volume(settings, key):
    """(label, CC volume, BCC volume) of a VOLUMES key, or (label, None, None) when absent."""
    _, label, folder, filename, shrink = next(v for v in VOLUMES if v[0] == key)
    base = settings.shared_dir if folder == "shared" else settings.data_dir
    if not base or not os.path.isfile(os.path.join(base, filename)):
        return label, None, None
    if settings.quick and shrink > 1:
        label = label.replace("shrunk %dx" % shrink, "shrunk %dx" % (2 * shrink))
        shrink *= 2
    cc, bcc = harness.data_volumes(base, filename, shrink)
    return label, cc, bcc


def reference_images(settings, cc, bcc, camera, prop, T):
    """The two references of a volume: the BCC quintic box spline with its exact derivative
    (the table's PSNR and cross-hatch) and the Cartesian original under the CC cubic B-spline
    with its exact derivative, independent of every BCC scheme (the quintic reference shares
    the quintic's prefilter, so it hides what that prefilter adds), both at the reference
    sample distance."""
    from .. import vtkBCCRendering as rendering
    from ..vtkBCCFilters import vtkBCCInterpolatorFactory

    images = []
    for volume, scheme in ((bcc, "quintic-box-spline"), (cc, "cc-cubic-bspline")):
        mapper = rendering.vtkBCCRayCastMapper()
        mapper.SetInputData(volume)
        mapper.SetInterpolator(vtkBCCInterpolatorFactory.NewByName(scheme))
        mapper.SetGradientSourceToInterpolator()
        mapper.SetSampleDistance(settings.reference_step * T)
        images.append(harness.render_to_image(mapper, camera, settings.size, prop)[0])
    return images


def measure_volume(settings, key, label, cc, bcc, progress, display):
    """Rows of one volume and its images {method key: image} (the reference under "reference",
    the CC one under "cc-reference")."""
    progress.step("%s: reference (quintic box spline, T/%g) and %d methods"
                  % (label, 1.0 / settings.reference_step, len(settings.methods)),
                  _volume_weight(settings, key))
    low, high = bcc.GetPointData().GetScalars().GetRange()
    T = min(bcc.GetSpacing()[0], bcc.GetSpacing()[1], 2.0 * bcc.GetSpacing()[2])
    prop = surface_property(low, high, settings.threshold, 0.5 * T)
    camera = harness.orthographic_camera(bcc.GetBounds(), harness.OBLIQUE_VIEW)
    reference, cc_reference = reference_images(settings, cc, bcc, camera, prop, T)
    images = {"reference": reference, "cc-reference": cc_reference}
    rows = []
    chosen = [METHODS_BY_KEY[m] for m in settings.methods]
    scenes = {}
    with_reconstruction = None
    for method_key, kind, method_label, options, default in chosen:
        if kind in GL_MAPPERS and not display:
            continue
        data = bcc
        if "reconstruction" in options:
            if with_reconstruction is None:
                with_reconstruction = _with_reconstruction_gradient(bcc, options["reconstruction"])
            data = with_reconstruction
        mapper = new_mapper(kind, options, settings.step * T)
        if kind == "cpu":
            mapper.SetInputData(data)
            image, _ = harness.render_to_image(mapper, camera, settings.size, prop)
            times = []
            for _ in range(settings.repeats):
                times.append(harness.render_to_image(mapper, camera, settings.size, prop)[1])
            images[method_key] = image
            rows.append(_row(key, method_key, method_label, kind, default, image, reference,
                             cc_reference, statistics.median(times)))
        else:
            scene = harness.VolumeScene(data, mapper, prop, settings.size)
            scenes[method_key] = (scene, method_label, kind, default)
    # The OpenGL mappers: an untimed first frame each, then frames alternated between them.
    times = {k: [] for k in scenes}
    for scene, *_ in scenes.values():
        scene.frame(camera)
    for _ in range(settings.repeats):
        for method_key, (scene, *_) in scenes.items():
            times[method_key].append(scene.frame(camera))
    for method_key, (scene, method_label, kind, default) in scenes.items():
        image = scene.rgb()
        images[method_key] = image
        rows.append(_row(key, method_key, method_label, kind, default, image, reference,
                         cc_reference, statistics.median(times[method_key])))
        scene.close()
    order = {m[0]: i for i, m in enumerate(METHODS)}
    rows.sort(key=lambda r: order[r["method"]])
    return rows, images


def _row(volume, method, label, kind, default, image, reference, cc_reference, seconds):
    return {"volume": volume, "method": method, "label": label, "mapper": kind,
            "default": default, "psnr": harness.psnr(image, reference),
            "hatch": harness.flat_region_roughness(image, reference),
            "hatch_cc": harness.flat_region_roughness(image, cc_reference),
            "ms": 1000.0 * seconds}


# ----------------------------------------------------------------------------
# The dotted pattern: which part of the quintic box spline draws the lattice
#: the CT/MRI volumes of the study
PATTERN_VOLUMES = ("ct-head", "mni152")
#: the study's variants: (key, mapper, label, options); the CPU ray caster takes the scheme
#: with a prefilter of vtkBCCQuinticBoxSplineInterpolator::Prefilters (None: the default)
PATTERN_METHODS = (
    ("cpu-quintic", "cpu", "CPU quintic, interpolating, derivative",
     {"scheme": "quintic-box-spline", "prefilter": None}),
    ("cpu-quintic-quasi", "cpu", "CPU quintic, quasi-interpolation, derivative",
     {"scheme": "quintic-box-spline", "prefilter": 1}),
    ("cpu-quintic-none", "cpu", "CPU quintic, no prefilter, derivative",
     {"scheme": "quintic-box-spline", "prefilter": 0}),
    ("cpu-two-lattice", "cpu", "CPU two-lattice, derivative",
     {"scheme": "two-lattice-cubic-bspline", "prefilter": None}),
    ("cpu-bary-derivative", "cpu", "CPU barycentric, derivative",
     {"scheme": "barycentric", "prefilter": None}),
    ("cpu-bary-cd3", "cpu", "CPU barycentric, CD3 (default)",
     {"scheme": "barycentric", "prefilter": None, "source": 3}),
    ("gpu-quintic", "gpu", "GPU quintic, derivative (default)",
     {"scheme": "quintic-box-spline", "source": 0}),
    ("gpu-quintic-cd", "gpu", "GPU quintic, central differences",
     {"scheme": "quintic-box-spline", "source": 1}),
    ("gpu-two-lattice", "gpu", "GPU two-lattice, derivative (default)",
     {"scheme": "two-lattice-cubic-bspline", "source": 0}),
    ("gpu-two-lattice-cd", "gpu", "GPU two-lattice, central differences",
     {"scheme": "two-lattice-cubic-bspline", "source": 1}),
    ("gpu-bary-derivative", "gpu", "GPU barycentric, derivative",
     {"scheme": "barycentric", "source": 0}),
    ("gpu-bary-cd", "gpu", "GPU barycentric, central differences (default)",
     {"scheme": "barycentric", "source": 1}),
    ("gpu-cosine", "gpu", "GPU cosine B-spline, central differences (default)",
     {"scheme": "cosine-bspline", "source": 1}),
)
#: the GPU variants with a CPU variant of the same scheme and derivative: their difference is
#: what the GPU path (float coefficient upload, texture fetches, shader) adds
CPU_COUNTERPARTS = {"gpu-quintic": "cpu-quintic", "gpu-two-lattice": "cpu-two-lattice",
                    "gpu-bary-derivative": "cpu-bary-derivative"}
#: the noise study's variants (keys of PATTERN_METHODS)
NOISE_METHODS = ("cpu-quintic", "cpu-quintic-quasi", "cpu-quintic-none", "cpu-two-lattice",
                 "gpu-quintic", "gpu-quintic-cd", "gpu-two-lattice", "gpu-bary-cd", "gpu-cosine")
#: the study's camera: the oblique view zoomed in this many times on the centre, so that a
#: lattice constant spans several pixels (at the full view it is near the pixels' Nyquist)
PATTERN_ZOOM = 3.0
#: the lattice band of the difference's spectrum, in units of the lattice frequency
#: f_L = sqrt(2) / T (the FCC dual's shortest vectors, (1, 1, 0) 2 pi / T): a 3-D pattern of the
#: lattice's period restricted to a surface and projected shows at |f| from about f_L / 2 (a
#: surface across the vector) up (foreshortening); the low band is the control
LATTICE_BAND = (0.5, 2.0)
LOW_BAND = (0.1, 0.5)


def band_energy(image, reference, pixels_per_T):
    """{"lattice": RMS (% of full scale) of image - reference (luminance, over the reference's
    covered pixels, Hann-windowed) in LATTICE_BAND (capped at the pixels' Nyquist), "low": the
    same in LOW_BAND, "f_L": the lattice frequency in cycles per pixel}."""
    lum = np.asarray(image, float)[..., :3].mean(axis=2)
    ref = np.asarray(reference, float)[..., :3].mean(axis=2)
    covered = harness._gaussian_blur((ref > 0.05).astype(float), 1.0) > 0.999
    n = lum.shape[0]
    window = np.outer(np.hanning(n), np.hanning(lum.shape[1])) * covered
    weight = float(np.sum(window ** 2))
    if weight <= 0.0:
        return {"lattice": math.nan, "low": math.nan, "peak": math.nan, "f_L": math.nan}
    spectrum = np.abs(np.fft.fft2((lum - ref) * window)) ** 2 / (weight * lum.size)
    fy = np.fft.fftfreq(lum.shape[0])[:, None]
    fx = np.fft.fftfreq(lum.shape[1])[None, :]
    radius = np.hypot(fx, fy)
    f_lattice = math.sqrt(2.0) / pixels_per_T
    out = {"f_L": f_lattice}
    for name, (a, b) in (("lattice", LATTICE_BAND), ("low", LOW_BAND)):
        band = (radius >= a * f_lattice) & (radius <= min(b * f_lattice, 0.5))
        out[name] = 100.0 * math.sqrt(float(spectrum[band].sum())) if band.any() else math.nan
    return out


def _pattern_mapper(kind, options, step):
    from .. import vtkBCCRendering as rendering
    from ..vtkBCCFilters import vtkBCCInterpolatorFactory

    if kind == "gpu":
        return new_mapper("gpu", options, step)
    interpolator = vtkBCCInterpolatorFactory.NewByName(options["scheme"])
    interpolator.SetViewDirection(*harness.OBLIQUE_VIEW)
    if options.get("prefilter") is not None:
        interpolator.SetPrefilter(options["prefilter"])
    mapper = rendering.vtkBCCRayCastMapper()
    mapper.SetInterpolator(interpolator)
    mapper.SetSampleDistance(step)
    mapper.SetGradientSource(options.get("source", 0))
    return mapper


def _render(kind, mapper, data, camera, size, prop):
    if kind == "cpu":
        mapper.SetInputData(data)
        return harness.render_to_image(mapper, camera, size, prop)[0]
    scene = harness.VolumeScene(data, mapper, prop, size)
    scene.frame(camera)
    image = scene.rgb()
    scene.close()
    return image


def zoomed_camera(bounds):
    camera = harness.orthographic_camera(bounds, harness.OBLIQUE_VIEW)
    camera.SetParallelScale(camera.GetParallelScale() / PATTERN_ZOOM)
    return camera


def cc_reference_image(settings, cc, camera, prop, T):
    from .. import vtkBCCRendering as rendering
    from ..vtkBCCFilters import vtkBCCInterpolatorFactory

    mapper = rendering.vtkBCCRayCastMapper()
    mapper.SetInputData(cc)
    mapper.SetInterpolator(vtkBCCInterpolatorFactory.NewByName("cc-cubic-bspline"))
    mapper.SetGradientSourceToInterpolator()
    mapper.SetSampleDistance(settings.reference_step * T)
    return harness.render_to_image(mapper, camera, settings.size, prop)[0]


def pattern_rows(settings, study, data, reference, camera, prop, T, methods, display, extra):
    """Rows of the variants ``methods`` on ``data`` against ``reference``; their images."""
    rows, images = [], {}
    pixels_per_T = T * settings.size / (2.0 * camera.GetParallelScale())
    for key, kind, label, options in (m for m in PATTERN_METHODS if m[0] in methods):
        if kind == "gpu" and not display:
            continue
        image = _render(kind, _pattern_mapper(kind, options, settings.step * T), data, camera,
                        settings.size, prop)
        row = {"study": study, "method": key, "label": label, "mapper": kind,
               "hatch_cc": harness.flat_region_roughness(image, reference),
               "psnr_cc": harness.psnr(image, reference)}
        row.update(band_energy(image, reference, pixels_per_T))
        row.update(extra)
        rows.append(row)
        images[key] = image
    for row in rows:
        twin = CPU_COUNTERPARTS.get(row["method"])
        if twin in images:
            row["hatch_cpu"] = harness.flat_region_roughness(images[row["method"]], images[twin])
            row["lattice_cpu"] = band_energy(images[row["method"]], images[twin],
                                             pixels_per_T)["lattice"]
    return rows, images


def measure_pattern_volume(settings, key, label, cc, bcc, progress, display):
    """The study on one CT/MRI volume: rows and {method: image} (the CC reference included)."""
    progress.step("%s: dotted-pattern study (%d variants, zoom %gx)"
                  % (label, len(PATTERN_METHODS), PATTERN_ZOOM), _pattern_weight(settings, key))
    low, high = bcc.GetPointData().GetScalars().GetRange()
    T = min(bcc.GetSpacing()[0], bcc.GetSpacing()[1], 2.0 * bcc.GetSpacing()[2])
    prop = surface_property(low, high, settings.threshold, 0.5 * T)
    camera = zoomed_camera(bcc.GetBounds())
    reference = cc_reference_image(settings, cc, camera, prop, T)
    rows, images = pattern_rows(settings, key, bcc, reference, camera, prop, T,
                                 [m[0] for m in PATTERN_METHODS], display, {"noise": 0.0})
    images["cc-reference"] = reference
    return rows, images


def _with_noise(volume, sigma, seed):
    """A copy of ``volume`` with minus its scalars plus Gaussian noise of ``sigma`` times the
    scalars' range (minus: the sphere's inside becomes the high values the surface transfer
    function makes opaque)."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

    values = -vtk_to_numpy(volume.GetPointData().GetScalars()).astype(float)
    span = values.max() - values.min()
    values = values + np.random.default_rng(seed).normal(0.0, sigma * span, values.shape)
    out = volume.NewInstance()
    out.ShallowCopy(volume)
    out.GetPointData().Initialize()
    array = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
    array.SetName("f")
    out.GetPointData().SetScalars(array)
    return out


#: the noisy sphere: BCC and CC lattices of about equal count filling [-1, 1]^3, and the
#: radius of the drawn surface
SPHERE_DIMS = {"bcc": (45, 45, 90), "cc": (57, 57, 57)}
SPHERE_SURFACE = 0.6


def measure_noise(settings, progress, display):
    """The noise study: the signed-distance sphere (vtkBCCAnalyticField SPHERE) on BCC with
    Gaussian noise of each level, the variants of NOISE_METHODS against the noise-free CC
    original under the CC cubic B-spline."""
    progress.step("noise study: sphere, noise %s of the range"
                  % ", ".join("%g" % n for n in settings.noise), _noise_weight(settings))
    sphere = {lattice: harness.sample_field(1, lattice, dims)[0]
              for lattice, dims in SPHERE_DIMS.items()}
    cc = _with_noise(sphere["cc"], 0.0, 0)
    low, high = cc.GetPointData().GetScalars().GetRange()
    threshold = (0.75 - SPHERE_SURFACE - low) / (high - low)
    T = harness.lattice_constant("bcc", SPHERE_DIMS["bcc"])
    prop = surface_property(low, high, threshold, 0.5 * T)
    camera = zoomed_camera(sphere["bcc"].GetBounds())
    camera.SetParallelScale(camera.GetParallelScale() * PATTERN_ZOOM / 2.0)
    reference = cc_reference_image(settings, cc, camera, prop, T)
    rows, images = [], {}
    for n, sigma in enumerate(settings.noise):
        noisy = _with_noise(sphere["bcc"], sigma, settings.seed + n)
        r, i = pattern_rows(settings, "sphere", noisy, reference, camera, prop, T,
                             NOISE_METHODS, display, {"noise": sigma})
        rows += r
        if sigma == max(settings.noise):
            images = i
    images["cc-reference"] = reference
    return rows, images


def _pattern_weight(settings, key):
    return 2.0 * _volume_weight(settings, key)


def _noise_weight(settings):
    return 8.0 * len(settings.noise) * (settings.size / 256.0) ** 2


def pattern_table(results, study):
    rows = [r for r in results.pattern if r["study"] == study]
    noise = len({r["noise"] for r in rows}) > 1
    header = (["noise (% of range)"] if noise else []) + [
        "variant", "cross-hatch vs CC (%)", "PSNR vs CC (dB)", "lattice band (%)",
        "low band (%)", "lattice / low", "GPU vs CPU: cross-hatch (%)",
        "GPU vs CPU: lattice band (%)"]
    f = harness.format_number
    lines = [(["%.1f" % (100 * r["noise"])] if noise else [])
             + [r["label"], "%.2f" % r["hatch_cc"], "%.2f" % r["psnr_cc"], "%.3f" % r["lattice"],
                "%.3f" % r["low"], "%.2f" % (r["lattice"] / r["low"]),
                f(r.get("hatch_cpu"), 3), f(r.get("lattice_cpu"), 3)] for r in rows]
    return harness.markdown_table(header, lines)


def _pattern_sheet(results, study, path):
    images = results.pattern_images.get(study)
    if not images:
        return False
    reference = images["cc-reference"]
    cells = [(reference, "CC reference")]
    cells += [(images[k], k) for k in ("cpu-quintic", "gpu-quintic") if k in images]
    cells += [(0.5 + 8.0 * (images[g] - images[c]), "%s - %s (x8)" % (g, c))
              for g, c in CPU_COUNTERPARTS.items() if g in images and c in images]
    for key, image in images.items():
        if key != "cc-reference":
            difference = 0.5 + 4.0 * (image - reference)   # the difference, 4x
            cells.append((difference, "%s - reference (x4)" % key))
    grid = [cells[i:i + 4] for i in range(0, len(cells), 4)]
    return harness.image_grid(grid, path, "dotted-pattern study: %s (zoom %gx)"
                              % (study, PATTERN_ZOOM), cell=(3.0, 3.2))


# ----------------------------------------------------------------------------
# The run
@dataclass
class Results:
    settings: Settings
    machine: dict
    angles: list = dataclass_field(default_factory=list)
    rows: list = dataclass_field(default_factory=list)
    images: dict = dataclass_field(default_factory=dict)   # volume key -> {method: image}
    labels: dict = dataclass_field(default_factory=dict)   # volume key -> label
    skipped: list = dataclass_field(default_factory=list)  # (what, why)
    pattern: list = dataclass_field(default_factory=list)  # rows of the dotted-pattern study
    pattern_images: dict = dataclass_field(default_factory=dict)  # study -> {method: image}


def measure(settings, log=print):
    unknown = [v for v in settings.volumes if v not in VOLUME_KEYS]
    unknown += [m for m in settings.methods if m not in METHODS_BY_KEY]
    if unknown:
        raise harness.BenchmarkError("unknown volume or method: %s (volumes: %s; methods: %s)"
                                     % (", ".join(unknown), ", ".join(VOLUME_KEYS),
                                        ", ".join(METHODS_BY_KEY)))
    display = harness.have_display()
    keeper = harness.display_keeper() if display else None
    capabilities = keeper.ReportCapabilities() if keeper else ""
    results = Results(settings, harness.machine_description(capabilities or ""))
    if not display:
        results.skipped.append(("GPU ray caster, texture slicing, projected tetrahedra",
                                "no X display (run under xvfb-run)"))
    harness.set_threads(harness.all_threads())
    progress = harness.Progress("shading benchmark", estimate_seconds(settings), log).start()
    results.angles = measure_angles(settings, progress)
    for key in settings.volumes:
        label, cc, bcc = load_volume(settings, key)
        if bcc is None:
            results.skipped.append((label, "file not found (--data / --volumes folder)"))
            log("skipped %s: file not found" % label)
            continue
        rows, images = measure_volume(settings, key, label, cc, bcc, progress, display)
        if settings.pattern and key in PATTERN_VOLUMES:
            rows_p, images_p = measure_pattern_volume(settings, key, label, cc, bcc, progress,
                                                      display)
            results.pattern += rows_p
            results.pattern_images[key] = images_p
        results.rows += rows
        results.images[key] = images
        results.labels[key] = label + " -> BCC %s" % "x".join(map(str, bcc.GetDimensions()))
    if settings.pattern:
        results.pattern += (noise := measure_noise(settings, progress, display))[0]
        results.pattern_images["sphere"] = noise[1]
    progress.done()
    if keeper:
        keeper.Finalize()
    return results


# ----------------------------------------------------------------------------
# Reporting
def angle_table(results):
    header = ["gradient source", "mean angle (deg)", "RMS angle (deg)", "95% angle (deg)",
              "M points/s"]
    lines = [[r["label"], "%.2f" % r["mean"], "%.2f" % r["rms"], "%.2f" % r["p95"],
              harness.format_number(r["rate"], 3)] for r in results.angles]
    return harness.markdown_table(header, lines)


def volume_table(results, volume):
    rows = [r for r in results.rows if r["volume"] == volume]
    baseline = {}
    for r in rows:
        if r["default"] == "old":
            baseline[r["mapper"]] = r["ms"]
    header = ["method", "default", "PSNR (dB)", "cross-hatch (%)", "cross-hatch vs CC (%)",
              "frame (ms)", "time / old default"]
    lines = []
    for r in rows:
        old = baseline.get(r["mapper"])
        lines.append([r["label"], {"new": "**now**", "old": "before"}.get(r["default"], ""),
                      "%.2f" % r["psnr"], "%.2f" % r["hatch"], "%.2f" % r["hatch_cc"],
                      harness.format_ms(r["ms"]),
                      "%.2f" % (r["ms"] / old) if old else "-"])
    return harness.markdown_table(header, lines)


#: how much lower the new default's PSNR may be and still count as clean as the old one's: a
#: change of the shading gradient moves the PSNR of an image that is no rougher by a few
#: hundredths of a dB (the rounding of 8-bit pixels and of the fine reference)
PSNR_TOLERANCE_DB = 0.1


def summary_rows(results):
    """(target, measured, result) per mapper with an old default: the new default's cross-hatch
    ratio and PSNR against the old one's, on every volume. Cleaner: a lower cross-hatch on every
    volume and a PSNR no more than PSNR_TOLERANCE_DB below the old default's."""
    out = []
    for kind, name in (("cpu", "CPU ray caster"), ("gpu", "GPU ray caster"),
                       ("slicing", "texture slicing")):
        pairs = []
        for volume in results.images:
            rows = {r["default"]: r for r in results.rows
                    if r["volume"] == volume and r["mapper"] == kind and r["default"]}
            if "old" in rows and "new" in rows:
                pairs.append((rows["old"], rows["new"]))
        if not pairs:
            continue
        better = all(n["hatch"] < o["hatch"] and n["psnr"] >= o["psnr"] - PSNR_TOLERANCE_DB
                     for o, n in pairs)
        measured = "; ".join("%s: hatch %.2f -> %.2f, %.2f -> %.2f dB, %.1fx time"
                             % (o["volume"], o["hatch"], n["hatch"], o["psnr"],
                                n["psnr"], n["ms"] / o["ms"]) for o, n in pairs)
        out.append(("%s default shades cleaner than the old one (lower cross-hatch, PSNR at "
                    "most %g dB lower)" % (name, PSNR_TOLERANCE_DB), measured,
                    "yes" if better else "no"))
    return out + prefiltered_rows(results)


#: the prefiltered GPU schemes, with their default gradients, no rougher than the
#: barycentric default (cross-hatch against the CC reference)
PREFILTERED_GPU = ("gpu-quintic", "gpu-two-lattice")


def prefiltered_rows(results):
    """(target, measured, yes / no) per volume: the cross-hatch against the CC reference of
    the GPU quintic box spline and two-lattice cubic B-spline <= the GPU barycentric default's."""
    out = []
    for volume in results.images:
        rows = {r["method"]: r for r in results.rows if r["volume"] == volume}
        if "gpu-bary-cd" not in rows or not any(m in rows for m in PREFILTERED_GPU):
            continue
        base = rows["gpu-bary-cd"]["hatch_cc"]
        mine = [rows[m] for m in PREFILTERED_GPU if m in rows]
        out.append(("%s: GPU quintic and two-lattice cross-hatch <= barycentric's (vs CC)"
                    % volume, "; ".join("%s %.2f" % (r["method"], r["hatch_cc"]) for r in mine)
                    + "; gpu-bary-cd %.2f" % base,
                    "yes" if all(r["hatch_cc"] <= base for r in mine) else "no"))
    return out


def markdown_report(results, command=None):
    s = results.settings
    m = results.machine
    text = harness.markdown_heading("Shading defaults: gradient sources per mapper", command)
    text += ["Machine: %s, %d cores, %s (%s); load %.1f at the start. Times are medians of %d "
             "frames, %d x %d pixels." % (m["cpu"], m["cores"], m["gl_renderer"], m["gl_kind"],
                                          m["load"], s.repeats, s.size, s.size), ""]
    text += ["## Gradient angle error (Marschner-Lobb, BCC 45x45x90, %d random points)" % s.points,
             "",
             "Angle between the gradient and the analytic one where |grad f| >= 0.1 max; the "
             "rate is the evaluation of the gradient alone (all threads).", "",
             angle_table(results), ""]
    text += ["## Shaded images against a fine reference", "",
             "Reference: vtkBCCRayCastMapper with the quintic box spline and its exact derivative "
             "at sample distance T/%g. Ray casters sample at %gT. Cross-hatch: the RMS of the "
             "high-frequency part (minus its Gaussian blur, sigma 1 px) of the luminance of "
             "image - reference over the reference's flat region (covered pixels where the "
             "blurred reference varies least, lower half), in %% of full scale: what the "
             "lattice's cells drawn by a jumping shading gradient add. \"vs CC\": the same "
             "against the Cartesian original under the CC cubic B-spline and its exact "
             "derivative (CPU, same sample distance), independent of every BCC scheme (the "
             "quintic reference shares the quintic's prefilter and hides what it adds; the "
             "prefiltered schemes' target row uses this one). \"now\" marks each mapper's "
             "default, \"before\" the default it replaced." % (1.0 / s.reference_step, s.step),
             ""]
    for volume, label in results.labels.items():
        text += ["### %s" % label, "", volume_table(results, volume), ""]
    summary = summary_rows(results)
    if summary:
        text += ["## Summary", "", harness.markdown_table(["target", "measured", "met"], summary),
                 ""]
    if results.pattern:
        text += pattern_report(results)
    for what, why in results.skipped:
        text.append("Skipped %s: %s." % (what, why))
    return "\n".join(text) + "\n"


def pattern_report(results):
    s = results.settings
    text = ["## The dotted pattern: which part draws the lattice", "",
            "Each candidate isolated: the quintic box spline with its exact derivative "
            "against central differences of its value (GPU, one storage voxel apart), its "
            "prefilter (CPU ray caster: interpolating, quasi-interpolation, none), the GPU's "
            "float coefficient upload against the CPU's evaluation of the same scheme and "
            "derivative, and noise. The oblique view zoomed %gx on the centre (a lattice "
            "constant spans several pixels), %d pixels, ray step %gT; reference: the Cartesian "
            "original under the CC cubic B-spline with its exact derivative (CPU, step T/%g). "
            "Lattice band: the RMS of image - reference (luminance, covered pixels, Hann window) "
            "at spatial frequencies %g-%g f_L, f_L = sqrt(2)/T (the BCC lattice's fundamental; "
            "a lattice pattern on a surface shows there), low band %g-%g f_L the control. GPU "
            "vs CPU: the GPU image against the CPU ray caster's of the same scheme and "
            "derivative (what the GPU path adds: the float coefficient upload, the texture "
            "fetches)." % (PATTERN_ZOOM, s.size, s.step,
                                             1.0 / s.reference_step, LATTICE_BAND[0],
                                             LATTICE_BAND[1], LOW_BAND[0], LOW_BAND[1]), ""]
    for study in results.pattern_images:
        if study == "sphere":
            text += ["### Noise: the signed-distance sphere (BCC %s) with Gaussian noise"
                     % "x".join(map(str, SPHERE_DIMS["bcc"])), "",
                     "Surface at radius %g; the reference is the noise-free CC %s original; "
                     "the noise is added to the BCC samples (a new draw per level)."
                     % (SPHERE_SURFACE, "x".join(map(str, SPHERE_DIMS["cc"]))), ""]
        else:
            text += ["### %s" % results.labels.get(study, study), ""]
        text += [pattern_table(results, study), ""]
    return text


def _image_sheet(results, volume, path):
    images = results.images.get(volume, {})
    if not images:
        return False
    rows = {r["method"]: r for r in results.rows if r["volume"] == volume}
    cells = [(images["reference"], "reference"), (images["cc-reference"], "CC reference")]
    for key, image in images.items():
        if key not in ("reference", "cc-reference"):
            r = rows[key]
            cells.append((image, "%s\n%.1f dB, hatch %.2f" % (r["label"], r["psnr"],
                                                            r["hatch"])))
    per_row = 5
    grid = [cells[i:i + per_row] for i in range(0, len(cells), per_row)]
    return harness.image_grid(grid, path, results.labels[volume], cell=(3.2, 3.5))


def _psnr_time_plot(results, path):
    if not results.rows:
        return False
    plt = harness.pyplot()
    fig, ax = plt.subplots(figsize=(7, 5), constrained_layout=True)
    markers = {"cpu": "o", "gpu": "s", "slicing": "^", "pt": "D"}
    for kind, marker in markers.items():
        rows = [r for r in results.rows if r["mapper"] == kind]
        if rows:
            ax.scatter([r["ms"] for r in rows], [r["psnr"] for r in rows], marker=marker,
                       label=kind)
            for r in rows:
                if r["default"]:
                    ax.annotate(r["default"], (r["ms"], r["psnr"]), fontsize=6)
    ax.set_xscale("log")
    ax.set_xlabel("frame time (ms)")
    ax.set_ylabel("PSNR against the fine reference (dB)")
    ax.set_title("Shaded volumes: quality against frame time per mapper and gradient source")
    ax.legend()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return True


def as_json(results):
    return harness.json_clean({"settings": harness.settings_json(results.settings),
                               "machine": results.machine, "angles": results.angles,
                               "rows": results.rows, "volumes": results.labels,
                               "pattern": results.pattern,
                               "skipped": results.skipped})


def write_report(results, out, command=None):
    figures = [("shading_images_%s.png" % v,
                (lambda path, v=v: _image_sheet(results, v, path))) for v in results.images]
    figures += [("shading_pattern_%s.png" % v, (lambda path, v=v: _pattern_sheet(results, v, path)))
                for v in results.pattern_images]
    figures.append(("shading_psnr_time.png", lambda path: _psnr_time_plot(results, path)))
    return harness.write_outputs(out, ("shading.md", markdown_report(results, command)),
                                 ("shading.json", as_json(results)), figures)


def apply_arguments(settings, args):
    """The command line's check of --volumes (vtkbcc.benchmarks.registry)."""
    if settings.shared_dir is not None and not os.path.isdir(settings.shared_dir):
        raise harness.BenchmarkError("--volumes %s is not a folder" % settings.shared_dir)


def run(settings, out, log=print, command=None):
    results = measure(settings, log)
    return harness.publish(results, out, write_report, markdown_report, log, command)
