"""The harness every benchmark of ``vtkbcc.benchmarks`` is built on.

A benchmark module measures, then writes what it measured; the harness holds
everything two of them would otherwise write twice. Nothing here knows a
particular benchmark, and loading this module does no VTK work (the VTK and
suite modules are imported by the functions that need them).

API
---
Errors and settings
    ``BenchmarkError``: settings a benchmark cannot run with (the command line
    turns it into a usage error, exit status 2).
    ``find_data_dir(files, start=None)``: the Testing/Data folder holding
    ``files`` ($BCC_DATA_DIR, the working directory's, or one above the package).
    ``settings_json(settings)``: a settings dataclass as JSON-ready dict.
Progress and duration (every benchmark announces its duration up front)
    ``Progress(title, estimate, log)``: ``start()`` prints the estimate;
    ``step(label, weight)`` prints ``label`` with the elapsed time and the time
    left (from the estimate, corrected by the pace so far); ``done()`` prints the
    total. Weights are seconds on the reference machine (2 cores, Mesa llvmpipe):
    a module's ``estimate_seconds(settings)`` is the sum of its steps' weights.
    ``format_duration(seconds)``: "45 s", "3.5 min", "1.2 h".
Numbers, tables, json, figures
    ``format_number(value, digits=4)`` ('-' for None, 'inf', 'nan', else %g),
    ``format_ms(value)`` (milliseconds: 1 decimal below 100), ``markdown_table(header,
    lines)``, ``json_clean(value)`` (non-finite floats as strings, tuples as lists,
    recursively), ``write_outputs(out, markdown, content, figures)`` (a benchmark's
    markdown, json and figure files), ``pyplot()`` (matplotlib on the Agg backend),
    ``image_grid(rows, path, suptitle, ...)`` (a sheet of RGB images with titles),
    ``markdown_heading(title, command)``,
    ``publish(...)`` (the end of every ``run``: write, print, list).
Images
    ``psnr(image, reference, peak=1.0)`` (RGB images in [0, 1], the RGB of RGBA ones, or
    any two arrays with ``peak``), ``rms(image, reference)`` of RGB images in [0, 1];
    ``flat_region_roughness(image, reference)``: the cross-hatch / speckle measure of shaded
    images (high-frequency energy of the difference over the reference's flat region, %).
Machine
    ``all_threads()``, ``set_threads(count)`` (vtkSMPTools, STDThread backend),
    ``machine_summary()`` (one line), ``machine_description(capabilities)`` (a dict
    with the CPU, cores, OpenGL renderer and load), ``have_display()``,
    ``display_keeper()`` (a window held open for a run under plain xvfb-run).
Cameras and rendering
    ``OBLIQUE_VIEW``: the suite's benchmark view direction;
    ``orthographic_camera(bounds, direction, view_up=None)``;
    ``render_to_image(mapper, camera, size, prop)``: vtkBCCRayCastMapper.RenderToImage
    as an RGB numpy image, with the seconds it took.
Fields and schemes
    ``sample_field(field_type, lattice, dims)``: a vtkBCCAnalyticField
    (vtkBCCAnalyticField.MARSCHNER_LOBB, ...) sampled on BCC or CC filling
    [-1, 1]^3, with the field; ``lattice_constant(lattice, dims)``;
    ``data_volumes(data_dir, filename, shrink=1)``: a Testing/Data file on CC and
    resampled to BCC; ``lattice_positions(volume)`` (the sample positions of BCC or CC
    image data); ``vtk_points(xyz)``, ``evaluate(interpolator, points, gradients=False)``
    (one EvaluatePoints() call as numpy), ``analytic_values(field, xyz)``;
    ``canonical_scheme(name)`` (the factory's name of a scheme or of one of its
    aliases); ``new_interpolator(name, volume, view_direction=OBLIQUE_VIEW, prefilter=None)``;
    ``scheme_variants()``: the scheme list of a benchmark, one ``SchemeVariant`` per scheme
    and value of its ``Prefilter`` option (a scheme with a ``SetPrefilter(int)``,
    ``GetPrefilter()`` and ``GetPrefilterAsString()`` is one row per accepted value, so new
    schemes and new prefilters appear with no change to a benchmark).

Adding a benchmark
------------------
Write ``vtkbcc/benchmarks/<name>.py`` with a ``Settings`` dataclass (with a
``quick_settings()`` class method), ``DATA_FILES``, ``estimate_seconds(settings)``,
``measure(settings, log=print)`` (a ``Progress`` over its steps) returning its
results, ``markdown_report(results, command=None)``, ``write_report(results, out,
command=None)`` returning the file names, ``summary_rows(results)`` (the
``(target, measured, result)`` rows the composed report shows) with
``SUMMARY_TITLE`` / ``SUMMARY_TEXT``, and ``run(settings, out, log=print,
command=None)`` ending in ``publish``. Its command line is declared in the module
(vtkbcc.benchmarks.registry): ``COMMAND = registry.Command(...)`` and each Settings
field that is an option written ``option(default, help, ...)``; add the module's name
to ``registry.BENCHMARKS`` and its file to Python/CMakeLists.txt (vtkbcc/cli.py does
not change). To have the full report run it, add an entry to ``report.COMPOSED`` (the
module, the name of a bool field of report.Settings that switches it on, whether it
needs an X display) and that field, ``option(True, "skip ...", flag="--no-<name>")``.
Import what you need from this module and the registry (public names only), never
from another benchmark module.
"""
import dataclasses
import json
import math
import os
import platform
import time

import numpy as np

#: the view direction (rays travel along it) of the report's images and of the view-dependent
#: schemes, and the first ("oblique") view of the projected-tetrahedra benchmark
OBLIQUE_VIEW = (-0.36, -0.48, -0.8)


class BenchmarkError(ValueError):
    """Settings a benchmark cannot run with (unknown scheme, volume, view, ...)."""


# ----------------------------------------------------------------------------
# Progress and duration
def format_duration(seconds):
    """A duration for people: seconds below 100 s, minutes below 100 min, else hours."""
    if seconds < 100:
        return "%.0f s" % seconds
    if seconds < 6000:
        return "%.1f min" % (seconds / 60.0)
    return "%.1f h" % (seconds / 3600.0)


class Progress:
    """Announces a run's estimated duration, then each step with the time used and left.

    ``estimate`` is the sum of the weights of the steps (seconds on the reference machine,
    2 cores and Mesa llvmpipe); the time left is the remaining weight scaled by the pace of
    the steps so far (the estimate itself before the first step ends), so a faster or
    slower machine corrects it as the run goes.
    """

    def __init__(self, title, estimate, log=print, clock=time.perf_counter):
        self.title = title
        self.estimate = float(estimate)
        self.log = log
        self.clock = clock
        self.started = None
        self.done_weight = 0.0
        self._pending = 0.0      # weight of the step in progress
        self._step_started = None

    def start(self):
        """Print the estimate; the run's clock starts."""
        self.started = self.clock()
        self.log("%s: estimated %s (on 2 cores with software OpenGL; progress below)"
                 % (self.title, format_duration(self.estimate)))
        return self

    def elapsed(self):
        return self.clock() - self.started if self.started is not None else 0.0

    def left(self):
        """Estimated seconds left (the step in progress counted as not started)."""
        remaining = max(self.estimate - self.done_weight, 0.0)
        if self.done_weight > 0.0:
            return remaining * self.elapsed() / self.done_weight
        return remaining

    def step(self, label, weight):
        """Close the previous step and print ``label`` with the elapsed time and the time left."""
        if self.started is None:
            self.start()
        self._close_step()
        self.log("[%s elapsed, about %s left] %s"
                 % (format_duration(self.elapsed()), format_duration(self.left()), label))
        self._pending = float(weight)
        self._step_started = self.clock()

    def _close_step(self):
        if self._step_started is not None:
            self.done_weight += self._pending
            self._pending = 0.0
            self._step_started = None

    def done(self):
        """Close the last step and print the total time against the estimate."""
        self._close_step()
        self.log("%s: done in %s (estimated %s)"
                 % (self.title, format_duration(self.elapsed()), format_duration(self.estimate)))


# ----------------------------------------------------------------------------
# Numbers, tables, json, figures
def format_number(value, digits=4):
    """``value`` with ``digits`` significant digits; '-' for None, 'inf', 'nan'."""
    if value is None:
        return "-"
    if isinstance(value, float) and math.isinf(value):
        return "inf"
    if isinstance(value, float) and math.isnan(value):
        return "nan"
    return "%.*g" % (digits, value)


def format_ms(value):
    """Milliseconds: '-' for None, no decimals from 100 on, one below."""
    return "-" if value is None else ("%.0f" % value if value >= 100 else "%.1f" % value)


def markdown_table(header, lines):
    """A markdown table of the column names ``header`` and the rows ``lines``."""
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in line) + " |" for line in lines]
    return "\n".join(out)


def json_clean(value):
    """``value`` ready for json.dump: non-finite floats as strings, tuples as lists (deeply)."""
    if isinstance(value, float) and not math.isfinite(value):
        return str(value)
    if isinstance(value, dict):
        return {k: json_clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_clean(v) for v in value]
    return value


def settings_json(settings):
    """The fields of a settings dataclass, tuples as lists."""
    return {k: (list(v) if isinstance(v, tuple) else v) for k, v in vars(settings).items()}


def write_outputs(out, markdown, content, figures=()):
    """Write a benchmark's files into the folder ``out`` (made when missing): ``markdown``
    (file name, text), ``content`` (json file name, json-ready content) and ``figures``
    [(file name, draw(path), which returns False when it has nothing to draw)]; the file
    names written, in that order."""
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, markdown[0]), "w", encoding="utf-8") as stream:
        stream.write(markdown[1])
    with open(os.path.join(out, content[0]), "w", encoding="utf-8") as stream:
        json.dump(content[1], stream, indent=1)
    written = [markdown[0], content[0]]
    for name, draw in figures:
        if draw(os.path.join(out, name)) is not False:
            written.append(name)
    return written


def pyplot():
    """matplotlib.pyplot on the Agg backend (no display needed)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def image_grid(rows, path, suptitle, cell=(2.0, 2.15), interpolation="nearest", dpi=100):
    """A sheet of RGB images, one list of (image, title) per row; False when there is none."""
    rows = [row for row in rows if row]
    if not rows:
        return False
    plt = pyplot()
    columns = max(len(row) for row in rows)
    fig, axes = plt.subplots(len(rows), columns, figsize=(cell[0] * columns, cell[1] * len(rows)),
                             squeeze=False, constrained_layout=True)
    for ax in axes.ravel():
        ax.axis("off")
    for y, row in enumerate(rows):
        for x, (image, title) in enumerate(row):
            ax = axes[y, x]
            ax.imshow(np.clip(image, 0, 1), origin="lower", interpolation=interpolation)
            ax.set_title(title, fontsize=7)
    fig.suptitle(suptitle, fontsize=10)
    fig.savefig(path, dpi=dpi)
    plt.close(fig)
    return True


def markdown_heading(title, command=None):
    """The first lines of a benchmark's markdown: the title and the command that made it."""
    text = ["# %s" % title, ""]
    if command:
        text += ["Generated by `%s`." % command, ""]
    return text


def publish(results, out, write_report, markdown_report, log=print, command=None, written=()):
    """The end of every benchmark's ``run``: write the files, print the tables and the list of
    files (``written``: files already written into ``out`` by composed benchmarks)."""
    written = list(write_report(results, out, command)) + list(written)
    log("")
    log(markdown_report(results, command))
    log("wrote %s to %s" % (", ".join(written), out))
    return results


# ----------------------------------------------------------------------------
# Images
def fibonacci_sphere(count):
    """(count x 3) unit vectors of the Fibonacci sphere, the directions of vtkBCCAnalyticField
    ISOTROPIC_WAVES (the benchmarks average isotropic errors over them)."""
    n = np.arange(count)
    z = 1.0 - (2.0 * n + 1.0) / count
    radius = np.sqrt(np.maximum(0.0, 1.0 - z * z))
    azimuth = math.pi * (3.0 - math.sqrt(5.0)) * n
    return np.stack([radius * np.cos(azimuth), radius * np.sin(azimuth), z], axis=1)


def psnr(image, reference, peak=1.0):
    """Peak signal-to-noise ratio (dB), 10 log10(peak^2 / MSE), of two arrays of one shape
    (inf when they are equal): RGB images in [0, 1] by default, ``peak=255`` for 8-bit ones,
    the value range for volumes. Images (height x width x 3 or 4) are compared on their RGB:
    the alpha of an RGBA image (RenderToImage's premultiplied RGBA) is left out."""
    image, reference = np.asarray(image, float), np.asarray(reference, float)
    if all(a.ndim == 3 and a.shape[-1] in (3, 4) for a in (image, reference)):
        image, reference = image[..., :3], reference[..., :3]
    mse = float(np.mean((image - reference) ** 2))
    return math.inf if mse == 0.0 else 10.0 * math.log10(peak * peak / mse)


def rms(image, reference):
    """Root mean square difference of two images."""
    return float(np.sqrt(np.mean((image - reference) ** 2)))


def _gaussian_blur(plane, sigma):
    """``plane`` (2D) convolved with a normalised Gaussian of ``sigma`` pixels (edges clamped)."""
    radius = max(1, int(math.ceil(3.0 * sigma)))
    x = np.arange(-radius, radius + 1, dtype=float)
    kernel = np.exp(-0.5 * (x / sigma) ** 2)
    kernel /= kernel.sum()
    out = np.pad(plane, radius, mode="edge")
    out = np.apply_along_axis(lambda r: np.convolve(r, kernel, mode="valid"), 0, out)
    return np.apply_along_axis(lambda r: np.convolve(r, kernel, mode="valid"), 1, out)


def flat_region_roughness(image, reference, sigma=1.0, coverage=0.05, fraction=0.5):
    """The cross-hatch / speckle measure of a shaded image against a smooth reference, in
    percent of full scale: the RMS of the high-frequency part (luminance minus its Gaussian
    blur of ``sigma`` pixels) of the difference image - reference over the reference's flat
    region. The flat region: pixels whose neighbourhood is covered (reference luminance above
    ``coverage`` within about 2 sigma) and whose blurred reference varies least (the lower
    ``fraction`` of its gradient magnitude). What both images share (the data's own texture,
    sampling rings) cancels; the lattice's cells drawn by a shading gradient that jumps
    between them do not. nan when the reference covers no flat pixel."""
    lum = np.asarray(image, float)[..., :3].mean(axis=2)
    ref = np.asarray(reference, float)[..., :3].mean(axis=2)
    covered = _gaussian_blur((ref > coverage).astype(float), sigma) > 0.999
    if not covered.any():
        return math.nan
    gy, gx = np.gradient(_gaussian_blur(ref, 2.0 * sigma))
    variation = np.hypot(gx, gy)
    flat = covered & (variation <= np.quantile(variation[covered], fraction))
    difference = lum - ref
    high = difference - _gaussian_blur(difference, sigma)
    return 100.0 * float(np.sqrt(np.mean(high[flat] ** 2)))


# ----------------------------------------------------------------------------
# Machine
def all_threads():
    """The number of cores this process may use."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def set_threads(count):
    """vtkSMPTools on the STDThread backend with ``count`` threads."""
    from vtkmodules.vtkCommonCore import vtkSMPTools

    if not vtkSMPTools.SetBackend("STDThread"):
        raise BenchmarkError("this VTK has no STDThread vtkSMPTools backend")
    vtkSMPTools.Initialize(count)


def machine_summary():
    """One line: host, architecture, usable cores, Python version."""
    return "%s, %s, %d CPU(s) usable, Python %s" % (
        platform.node(), platform.machine(), all_threads(), platform.python_version())


def _capability(capabilities, key, needs=""):
    for line in capabilities.splitlines():
        if key in line and needs in line:
            return line.split(":", 1)[1].strip()
    return "unknown"


def machine_description(capabilities=""):
    """The machine as a dict: platform, CPU model, cores, the OpenGL renderer and version
    (from vtkRenderWindow.ReportCapabilities(), when given), its kind, the load average."""
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as stream:
            for line in stream:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    renderer = _capability(capabilities, "renderer string")
    version = _capability(capabilities, "version string", "OpenGL")
    software = "llvmpipe" in renderer.lower() or "softpipe" in renderer.lower()
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else math.nan
    return {"platform": platform.platform(), "cpu": cpu, "cores": all_threads(),
            "gl_renderer": renderer, "gl_version": version,
            "gl_kind": "Mesa llvmpipe software OpenGL (no GPU)" if software else "hardware OpenGL",
            "load": load, "python": platform.python_version()}


def have_display():
    """True when an X display is named (VTK's X render window aborts the process without one)."""
    return bool(os.environ.get("DISPLAY"))


def display_keeper():
    """A small window held open for a whole run: an X server started without -noreset (plain
    xvfb-run) resets when its last client leaves, and a window opened during the reset aborts
    the process ("bad X server connection"); the scenes come and go, this one stays.
    Call Finalize() on it at the end."""
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)
    from vtkmodules.vtkRenderingCore import vtkRenderWindow

    keeper = vtkRenderWindow()
    keeper.SetOffScreenRendering(1)
    keeper.SetSize(8, 8)
    keeper.Render()
    return keeper


def rendering_modules():
    """vtkRenderingCore, with VTK's OpenGL render window and volume mappers loaded."""
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
    from vtkmodules import vtkRenderingCore
    return vtkRenderingCore


def window_rgb(window):
    """The last rendered frame of ``window`` (back buffer, no new render): RGB in [0, 1],
    (rows, columns, 3), rows bottom-up as OpenGL reads them."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    width, height, _ = grab.GetOutput().GetDimensions()
    pixels = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())
    return pixels.reshape(height, width, 3) / 255.0


class VolumeScene:
    """An offscreen window showing one volume (``data``) through one mapper with the volume
    property ``prop``, ``size`` x ``size`` pixels, black background: ``frame(camera)`` renders
    one frame and returns its seconds (after the GL work has finished), ``rgb()`` the last
    frame as floats in [0, 1], ``close()`` releases the window."""

    # A function of a mapper that draws its first frame's progress (the command line sets
    # vtkbcc.commands.TextProgress.observe_frames on a terminal); None draws nothing.
    observe_mapper = None

    def __init__(self, data, mapper, prop, size):
        rc = rendering_modules()
        self.mapper = mapper
        if VolumeScene.observe_mapper is not None:
            VolumeScene.observe_mapper(mapper)
        mapper.SetInputData(data)
        self.volume = rc.vtkVolume()
        self.volume.SetMapper(mapper)
        self.volume.SetProperty(prop)
        self.renderer = rc.vtkRenderer()
        self.renderer.AddVolume(self.volume)
        self.renderer.SetBackground(0, 0, 0)
        self.window = rc.vtkRenderWindow()
        self.window.SetOffScreenRendering(1)
        self.window.SetSize(size, size)
        self.window.AddRenderer(self.renderer)
        self.size = size

    def frame(self, camera):
        self.renderer.GetActiveCamera().DeepCopy(camera)
        start = time.perf_counter()
        self.window.Render()
        self.window.WaitForCompletion()
        return time.perf_counter() - start

    def rgb(self):
        return window_rgb(self.window)

    def close(self):
        self.window.Finalize()


def find_data_dir(files, start=None):
    """A folder holding every one of ``files``: $BCC_DATA_DIR, or the first Testing/Data found
    in the working directory or above ``start`` (default: the package; a build tree inside the
    source tree); None when there is none."""
    candidates = []
    if os.environ.get("BCC_DATA_DIR"):
        candidates.append(os.environ["BCC_DATA_DIR"])
    candidates.append(os.path.join(os.getcwd(), "Testing", "Data"))
    folder = os.path.dirname(os.path.abspath(start or __file__))
    for _ in range(7):
        folder = os.path.dirname(folder)
        candidates.append(os.path.join(folder, "Testing", "Data"))
    for candidate in candidates:
        if all(os.path.isfile(os.path.join(candidate, name)) for name in files):
            return candidate
    return None


# ----------------------------------------------------------------------------
# Cameras and rendering
def orthographic_camera(bounds, direction, view_up=None):
    """An orthographic vtkCamera looking along ``direction`` at the whole box ``bounds``.
    ``view_up`` None: +y, or +z when the view is closer to the xy plane than 0.7."""
    from vtkmodules.vtkRenderingCore import vtkCamera

    centre = np.array([(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)])
    radius = 0.5 * math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)))
    d = np.asarray(direction, float) / np.linalg.norm(direction)
    if view_up is None:
        view_up = (0.0, 1.0, 0.0) if abs(d[2]) > 0.7 else (0.0, 0.0, 1.0)
    camera = vtkCamera()
    camera.ParallelProjectionOn()
    camera.SetFocalPoint(*centre)
    camera.SetPosition(*(centre - 3.0 * radius * d))
    camera.SetViewUp(*view_up)
    camera.SetParallelScale(1.02 * radius)
    camera.SetClippingRange(radius, 5.0 * radius)
    return camera


def render_to_image(mapper, camera, size, prop, dtype=float):
    """(RGB image (size x size x 3, values in [0, 1]), seconds) of
    vtkBCCRayCastMapper.RenderToImage; VTKError with VTK's reason when it fails."""
    from vtkmodules.util.numpy_support import vtk_to_numpy

    from .. import io as bccio

    with bccio.capture_vtk_errors(mapper) as errors:
        start = time.perf_counter()
        image = mapper.RenderToImage(camera, size, size, prop)
        seconds = time.perf_counter() - start
    if image is None:
        raise bccio.VTKError("vtkBCCRayCastMapper failed: %s" % ("; ".join(errors) or "no reason"))
    rgba = vtk_to_numpy(image.GetPointData().GetArray("RGBA")).reshape(size, size, 4)
    return np.array(rgba[:, :, :3], dtype=dtype), seconds


# ----------------------------------------------------------------------------
# Fields and schemes
def sample_field(field_type, lattice, dims, **parameters):
    """(volume, vtkBCCAnalyticField) of the field ``field_type`` (vtkBCCAnalyticField::FieldTypes)
    sampled in double precision on ``lattice`` ("bcc" or "cc") of ``dims`` filling [-1, 1]^3.
    ``parameters``: field properties by name, e.g. ``WaveNumber=20.0`` calls
    ``SetWaveNumber(20.0)`` on the field."""
    from vtkmodules.util.vtkConstants import VTK_DOUBLE

    from .. import io as bccio
    from ..vtkBCCFilters import vtkBCCAnalyticSource

    source = vtkBCCAnalyticSource()
    source.SetFieldType(field_type)
    for name, value in parameters.items():
        setter = getattr(source.GetField(), "Set" + name)
        if isinstance(value, (tuple, list)):
            setter(*value)
        else:
            setter(value)
    if lattice == "bcc":
        source.SetLatticeToBCC()
    else:
        source.SetLatticeToCartesian()
    source.SetSizeModeToDimensions()
    source.SetDimensions(*dims)
    source.SetOutputScalarType(VTK_DOUBLE)
    bccio.run_algorithm(source, "cannot sample field type %d on %s" % (field_type, lattice))
    return bccio.detach(source.GetOutputDataObject(0)), source.GetField()


def data_volumes(data_dir, filename, shrink=1):
    """(CC volume, BCC volume) of a Testing/Data file: the file as read (shrunk by ``shrink``
    with averaging when > 1) and its trilinear resampling to BCC (vtkBCCResampleFromCartesian)."""
    from .. import io as bccio
    from ..vtkBCCFilters import vtkBCCResampleFromCartesian

    cc = bccio.read(os.path.join(data_dir, filename))
    if shrink > 1:
        from vtkmodules.vtkImagingCore import vtkImageShrink3D

        shrinker = vtkImageShrink3D()
        shrinker.SetInputData(cc)
        shrinker.SetShrinkFactors(shrink, shrink, shrink)
        shrinker.AveragingOn()
        bccio.run_algorithm(shrinker, "cannot shrink %s" % filename)
        cc = bccio.detach(shrinker.GetOutputDataObject(0))
    resampler = vtkBCCResampleFromCartesian()
    resampler.SetInputData(cc)
    resampler.SetMethodToTrilinear()
    bccio.run_algorithm(resampler, "cannot resample %s to BCC" % filename)
    return cc, bccio.detach(resampler.GetOutputDataObject(0))


def vtk_points(xyz):
    """(n x 3) positions as double vtkPoints."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonCore import vtkPoints

    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz, dtype=float), deep=True))
    return points


def evaluate(interpolator, points, gradients=False):
    """The values of ``interpolator`` (initialised) at ``points`` (n x 3 positions or
    vtkPoints) by one EvaluatePoints() call, as a numpy array; with ``gradients``, (values,
    n x 3 gradients)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkDoubleArray

    if not hasattr(points, "GetNumberOfPoints"):
        points = vtk_points(points)
    values = vtkDoubleArray()
    grads = vtkDoubleArray() if gradients else None
    interpolator.EvaluatePoints(points, values, grads)
    values = vtk_to_numpy(values).copy()
    return (values, vtk_to_numpy(grads).reshape(-1, 3).copy()) if gradients else values


def analytic_values(field, xyz):
    """vtkBCCAnalyticField ``field`` at the (n x 3) positions ``xyz``."""
    return np.array([field.EvaluateAt(x, y, z) for x, y, z in np.asarray(xyz).tolist()])


def lattice_positions(volume):
    """The (n x 3) sample positions of a BCC volume (design.md: the odd planes, by absolute
    index k, shifted by half a cell along x and y) or of Cartesian image data, in point order."""
    from .. import is_bcc

    e, o, s = volume.GetExtent(), volume.GetOrigin(), volume.GetSpacing()
    k, j, i = np.meshgrid(np.arange(e[4], e[5] + 1), np.arange(e[2], e[3] + 1),
                          np.arange(e[0], e[1] + 1), indexing="ij")
    p = (k % 2) * 0.5 if is_bcc(volume) else 0.0
    return np.column_stack([(o[0] + (i + p) * s[0]).ravel(), (o[1] + (j + p) * s[1]).ravel(),
                            (o[2] + k * s[2]).ravel()])


def lattice_constant(lattice, dims):
    """The cube edge of a lattice filling [-1, 1]^3 (vtkBCCAnalyticSource's placement):
    CC h = 2/(n - 1); BCC T = sx = 2/(nx - 0.5)."""
    return 2.0 / (dims[0] - 1) if lattice == "cc" else 2.0 / (dims[0] - 0.5)


def canonical_scheme(name):
    """The factory's own name of the scheme ``name`` (which may be an alias); ``name`` itself
    when the factory does not know it."""
    from ..vtkBCCFilters import vtkBCCInterpolatorFactory as factory

    number = factory.GetSchemeFromName(name)
    return factory.GetSchemeName(number) if number >= 0 else name


def new_interpolator(name, volume, view_direction=OBLIQUE_VIEW, prefilter=None):
    """The factory's scheme ``name`` initialised on ``volume`` (with ``prefilter``, a value of
    its SetPrefilter(), when not None); BenchmarkError for an unknown scheme, VTKError (with
    VTK's reason) when the scheme refuses the volume or the prefilter."""
    from .. import io as bccio
    from ..vtkBCCFilters import vtkBCCInterpolatorFactory

    interpolator = vtkBCCInterpolatorFactory.NewByName(name)
    if interpolator is None:
        raise BenchmarkError("vtkBCCInterpolatorFactory has no scheme %r" % name)
    interpolator.SetViewDirection(*view_direction)
    if prefilter is not None:
        with bccio.capture_vtk_errors(interpolator) as errors:
            interpolator.SetPrefilter(prefilter)
        if errors or interpolator.GetPrefilter() != prefilter:
            raise bccio.VTKError("%s refuses prefilter %r: %s"
                                 % (name, prefilter, "; ".join(errors) or "no reason given"))
    with bccio.capture_vtk_errors(interpolator) as errors:
        ready = interpolator.Initialize(volume)
    if not ready:
        raise bccio.VTKError("%s refuses the volume: %s"
                             % (name, "; ".join(errors) or "no reason given"))
    return interpolator


@dataclasses.dataclass(frozen=True)
class SchemeVariant:
    """One row of a benchmark's scheme list: a factory scheme, with one value of its
    ``Prefilter`` option when it has one (``prefilter`` None: the scheme has no such option).
    ``label``: the scheme's name, followed by ``:`` and the prefilter's name in lower case
    with hyphens ("quintic-box-spline:quasi-interpolation") for a scheme with more than one
    variant (``only``: this is the scheme's one variant, labelled by its name alone);
    ``default``: whether this is the scheme's default configuration."""
    scheme: str
    is_bcc: bool
    prefilter: int = None
    prefilter_name: str = None
    default: bool = True
    only: bool = False

    @property
    def label(self):
        if self.prefilter is None or self.only:
            return self.scheme
        return "%s:%s" % (self.scheme, self.prefilter_name)

    def new_interpolator(self, volume, view_direction=OBLIQUE_VIEW):
        """This variant initialised on ``volume`` (see new_interpolator)."""
        return new_interpolator(self.scheme, volume, view_direction, self.prefilter)


#: the prefilter values probed on every scheme with a SetPrefilter() (an enum of the scheme's
#: class; values it refuses are skipped)
PREFILTER_PROBE = range(16)


def _kebab(name):
    """"QuasiInterpolation" -> "quasi-interpolation"."""
    out = []
    for n, c in enumerate(name):
        if c.isupper() and n > 0 and not name[n - 1].isupper():
            out.append("-")
        out.append(c.lower())
    return "".join(out).replace("_", "-").replace(" ", "-")


def _probe_volume(is_bcc):
    """A small volume of smooth random blobs, to tell reconstructions apart."""
    from ..vtkBCCFilters import vtkBCCAnalyticField, vtkBCCAnalyticSource

    source = vtkBCCAnalyticSource()
    if is_bcc:
        source.SetLatticeToBCC()
        source.SetDimensions(10, 10, 20)
    else:
        source.SetLatticeToCartesian()
        source.SetDimensions(12, 12, 12)
    source.SetSizeModeToDimensions()
    source.SetFieldType(vtkBCCAnalyticField.GAUSSIAN_BLOBS)
    source.Update()
    return source.GetOutputDataObject(0)


def _reconstructs_alike(first, second, volume):
    """Whether two interpolators give the same values at points inside ``volume``."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints

    points = vtkPoints()
    points.SetDataTypeToDouble()
    for n in range(24):  # a fixed spread over the inner half of the box [-1, 1]^3
        points.InsertNextPoint(0.5 * math.sin(1.7 * n + 0.3), 0.5 * math.sin(2.3 * n + 1.1),
                               0.5 * math.sin(3.1 * n + 2.0))
    values = []
    for interpolator in (first, second):
        if not interpolator.Initialize(volume):
            return False
        out = vtkDoubleArray()
        interpolator.EvaluatePoints(points, out, None)
        values.append([out.GetValue(n) for n in range(out.GetNumberOfTuples())])
    return values[0] == values[1]


def scheme_variants():
    """Every SchemeVariant this build makes: each scheme of vtkBCCInterpolatorFactory, in the
    factory's order, once per prefilter its class accepts when it has the option (a
    ``SetPrefilter(int)`` with ``GetPrefilter()`` and ``GetPrefilterAsString()``; the default
    first), else once. A prefilter is left out where it is no variant: when the factory
    names that configuration as another scheme (e.g. quintic-box-spline-projection: it is
    listed under its own name), or when it reconstructs exactly like the scheme's default
    (a prefilter the scheme's mode does not use, e.g. cc-trilinear's). Schemes added to the
    factory or prefilters added to a scheme's enum appear here with no change to any
    benchmark."""
    from .. import io as bccio
    from ..vtkBCCFilters import vtkBCCInterpolatorFactory as factory

    variants = []
    volumes = {}
    with bccio.capture_vtk_errors():
        for number in range(factory.GetNumberOfSchemes()):
            name = factory.GetSchemeName(number)
            probe = factory.NewByName(name)  # (the Python wrapping has no New(int))
            if probe is None:
                continue
            is_bcc = bool(factory.IsBCCScheme(number))
            if not all(hasattr(probe, m) for m in ("SetPrefilter", "GetPrefilter",
                                                    "GetPrefilterAsString")):
                variants.append(SchemeVariant(name, is_bcc))
                continue
            default = probe.GetPrefilter()
            accepted = []
            for value in PREFILTER_PROBE:
                candidate = factory.NewByName(name)
                with bccio.capture_vtk_errors(candidate) as errors:
                    candidate.SetPrefilter(value)
                label = _kebab(candidate.GetPrefilterAsString() or "")
                # (a class that takes any value without complaint names the unknown ones
                # alike: each name counts once)
                if (errors or candidate.GetPrefilter() != value or not label
                        or label in [name for _, name in accepted]):
                    continue
                if value != default:
                    if factory.GetScheme(candidate) != number:
                        continue  # another factory row is this configuration
                    if is_bcc not in volumes:
                        volumes[is_bcc] = _probe_volume(is_bcc)
                    if _reconstructs_alike(candidate, factory.NewByName(name), volumes[is_bcc]):
                        continue  # the prefilter does not change this scheme
                accepted.append((value, label))
            accepted.sort(key=lambda entry: entry[0] != default)
            variants += [SchemeVariant(name, is_bcc, value, label, value == default,
                                       len(accepted) == 1)
                         for value, label in accepted]
    return variants
