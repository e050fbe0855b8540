"""The full benchmark report (``python3 -m vtkbcc report``): the reconstruction schemes
(vtkbcc.benchmarks.reconstruction) and, unless told otherwise, the benchmarks of
``COMPOSED`` (the projected tetrahedra, vtkbcc.benchmarks.projected, and GPU ray
casting, vtkbcc.benchmarks.gpu_ray_cast, texture slicing, vtkbcc.benchmarks.slicing, and the
isotropic band-limited fields, vtkbcc.benchmarks.isotropic), each writing its own files into the
same folder and a summary section into report.md.

The report's Settings are the reconstruction Settings plus one bool per composed benchmark
(``--no-<name>`` turns it off). A composed benchmark is a module with the harness's benchmark
interface (see vtkbcc.benchmarks.harness) and an entry of ``COMPOSED``: (module, the field
of the report's Settings that switches it on, whether it needs an X display). A quick
report runs the quick settings of the composed benchmarks it enables (only the isotropic fields
are on in --quick); the schemes chosen for the report restrict a composed benchmark whose
``schemes`` setting names the factory's schemes (``FACTORY_SCHEMES = True``) too.
"""
import dataclasses

from . import gpu_ray_cast, harness, isotropic, projected, reconstruction, slicing
from .reconstruction import DATA_FILES, Results
from .registry import Command, option

__all__ = ["COMMAND", "COMPOSED", "DATA_FILES", "Results", "Settings", "estimate_seconds", "run",
           "run_composed", "run_projected"]

COMMAND = Command(
    "report", help="speed against error of the reconstruction schemes",
    description="Measure every reconstruction scheme (BCC schemes on BCC volumes, Cartesian "
                "ones on Cartesian volumes, and VTK's trilinear vtkImageInterpolator) on "
                "Marschner-Lobb, the radial chirp and a sphere at equal sample counts: RMS "
                "and max error at random points, gradient angle error, throughput on one "
                "thread and on all, PSNR of ray-cast images against the analytic field, "
                "and ray-casting times beside the thesis's Table 7.2. Writes report.md, "
                "results.json, speed_vs_error.png and images.png and prints the tables. "
                "The full report also runs the projected-tetrahedra, GPU ray-casting and "
                "texture-slicing benchmarks (see 'projected', 'gpu', 'slicing') when an X "
                "display is available, and the isotropic band-limited fields (see "
                "'isotropic'; --quick runs their quick variant): about 25 minutes on 2 shared "
                "cores, --quick about 40 seconds; it prints its estimate first, then every "
                "step with the time left.",
    epilog="Example: python3 -m vtkbcc report --quick --out report-quick",
    out="report-output", quick="10^5 points, two pairings, small images (the README demo)",
    data="folder with %s for the ray-casting timings (default $BCC_DATA_DIR or a Testing/Data "
         "found near the package)" % " and ".join(DATA_FILES))


def _skip(name, what, quick="--quick always skips it"):
    return option(True, "skip the %s benchmark (the full report runs it when an X display is "
                  "available; %s)" % (what, quick), flag="--no-" + name)


@dataclasses.dataclass
class Settings(reconstruction.Settings):
    """The full report: the reconstruction schemes' Settings and which composed benchmarks run."""
    projected: bool = _skip("projected", "projected-tetrahedra")
    gpu: bool = _skip("gpu", "GPU ray-casting")
    slicing: bool = _skip("slicing", "texture-slicing")
    isotropic: bool = option(True, "skip the isotropic band-limited fields (see 'isotropic'; "
                             "--quick runs its quick variant)", flag="--no-isotropic")

    @classmethod
    def quick_settings(cls, **changes):
        """The quick report: the reconstruction's quick settings and the isotropic fields."""
        changes = dict(dict(projected=False, gpu=False, slicing=False), **changes)
        return super().quick_settings(**changes)


def apply_arguments(settings, args):
    """The report's scheme names are the factory's (aliases resolved)."""
    settings.schemes = tuple(harness.canonical_scheme(name) for name in settings.schemes)

#: (benchmark module, the Settings flag that runs it, needs an X display)
COMPOSED = (
    (projected, "projected", True),
    (gpu_ray_cast, "gpu", True),
    (slicing, "slicing", True),
    (isotropic, "isotropic", False),
)


def _enabled(settings):
    return [(module, display) for module, flag, display in COMPOSED
            if getattr(settings, flag) and (harness.have_display() or not display)]


def composed_settings(module, settings):
    """The Settings of the composed benchmark ``module`` for the report ``settings``: its quick
    settings for a quick report, with the report's data folder where it has one and the schemes
    chosen for the report when its ``schemes`` are the factory's (``FACTORY_SCHEMES``)."""
    fields = {f.name for f in dataclasses.fields(module.Settings)}
    changes = {}
    if "data_dir" in fields:
        changes["data_dir"] = settings.data_dir
    schemes = tuple(n for n in settings.schemes if n != reconstruction.VTK_REFERENCE)
    if getattr(module, "FACTORY_SCHEMES", False) and schemes:
        changes["schemes"] = schemes
    if settings.quick:
        return module.Settings.quick_settings(**changes)
    return module.Settings(**changes)


def estimate_seconds(settings):
    """Estimated seconds of run(settings) on the reference machine."""
    total = reconstruction.estimate_seconds(settings, extras=True)
    for module, _ in _enabled(settings):
        total += module.estimate_seconds(composed_settings(module, settings))
    return total


def run_composed(module, flag, needs_display, settings, results, out, log=print):
    """Run the composed benchmark ``module`` into ``out`` unless ``settings.<flag>`` is off
    (or it needs a display and there is none: a note says so); adds its summary section to
    ``results``; the file names it wrote."""
    if not getattr(settings, flag):
        return []
    name = module.COMMAND.name  # its command: python3 -m vtkbcc <name>
    if needs_display and not harness.have_display():
        results.notes.append("%s benchmark skipped: no X display (run the report under "
                             "xvfb-run -a, or pass --no-%s)"
                             % (module.SUMMARY_TITLE.lower().replace(" ", "-"), flag))
        return []
    has_data = "data_dir" in {f.name for f in dataclasses.fields(module.Settings)}
    command = "python3 -m vtkbcc %s%s --out %s%s" % (
        name, " --quick" if settings.quick else "", out,
        " --data %s" % settings.data_dir if settings.data_dir and has_data else "")
    log("%s (%s):" % (module.SUMMARY_TITLE.lower(), "python3 -m vtkbcc %s" % name))
    measured = module.measure(composed_settings(module, settings), log=log)
    written = module.write_report(measured, out, command=command)
    results.summaries.append((module.SUMMARY_TITLE, module.SUMMARY_TEXT,
                              module.summary_rows(measured)))
    return written


def run_projected(settings, results, out, log=print):
    """The projected-tetrahedra part of the report (see run_composed); the file names."""
    return run_composed(projected, "projected", True, settings, results, out, log)


def run(settings, out, log=print, command=None):
    """Measure everything, write the files to ``out`` and print the tables; the Results
    of the reconstruction schemes (with the composed benchmarks' summaries)."""
    parts = ["reconstruction schemes %s" % harness.format_duration(
        reconstruction.estimate_seconds(settings, extras=True))]
    for module, _ in _enabled(settings):
        parts.append("%s %s" % (module.SUMMARY_TITLE.lower(), harness.format_duration(
            module.estimate_seconds(composed_settings(module, settings)))))
    log("full report: estimated %s in all (%s)" % (
        harness.format_duration(estimate_seconds(settings)), ", ".join(parts)))
    results = reconstruction.measure_all(settings, log)
    written = []
    for module, flag, display in COMPOSED:
        written += run_composed(module, flag, display, settings, results, out, log)
    return harness.publish(results, out, reconstruction.write_report,
                           reconstruction.markdown_report, log, command, written)
