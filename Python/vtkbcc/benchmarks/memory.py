"""Memory of every stage, BCC beside the stock Cartesian analogue.

``python3 -m vtkbcc memory [--volume FILE] [--size N] [--quick]`` measures, for a Cartesian
volume (default the MNI152 T1 head, 197x233x189 uint8, when found; ``--size N`` a synthetic
N^3 uint8 volume, e.g. 512) and its equivalent BCC volume (T = sqrt(2) h, 29.3% fewer
samples), the peak resident memory each stage adds and its time:

- resampling CC -> BCC (vtkBCCResampleFromCartesian, trilinear and cubic B-spline, output in
  the input's type) beside vtkImageReslice onto a Cartesian grid over the same box whose
  sample count is the nearest to the BCC output's (per axis the count next below or above the
  isotropic one, the combination of the closest product; trilinear; cubic B-spline:
  vtkImageBSplineCoefficients + vtkImageBSplineInterpolator);
- interpolator set-up (vtkBCCInterpolator::Initialize: barycentric, quintic box spline,
  two-lattice cubic B-spline)
  beside vtkImageInterpolator::Initialize (linear) and vtkImageBSplineCoefficients on CC;
- the samples themselves (file payload and what the GPU ray caster's texture holds: the
  array in its own type).

Each stage runs in a fresh child process (peaks are separate): the inputs are made first (the
same in the BCC and the CC child: the CC grid's count comes from the parent, so that the CC
child does not run the BCC filter's pipeline pass, and page in its code, before its stage),
the heap they freed is returned to the system (malloc_trim, so that a stage's arrays count even
where they would fit into it), then the resident high-water mark is reset
(/proc/self/clear_refs, Linux) and the stage runs;
the figure is the high-water mark minus the resident size before, per sample of the stage's
volume. ``--repeat N`` runs every child N times, BCC and CC alternated, and reports the median
peak with its range (a few pages, 4-64 KiB each, vary from run to run: code paged in on first
use, a thread's stack and heap). It asserts nothing (Testing/Python/test_scalar_types.py tests
the types and the in-place interpolators).

``--scale N`` runs the scale stage instead (vtkbcc.benchmarks.memory_scale): a synthetic
CT-like uint8 N^3 volume on disk (e.g. 1024) converted to BCC, read back and rendered with
the GPU ray caster, and every selectable scheme, mapper and filter tried on it under the
memory budget (works, with its peak RSS, or refused up front naming the bytes it needs);
it writes memory-scale.md and memory-scale.json and needs an X display.
"""
import dataclasses
import json
import os
import subprocess
import sys

from vtkbcc.benchmarks.harness import (
    BenchmarkError, Progress, format_number, machine_summary, markdown_heading, markdown_table,
    publish, settings_json, write_outputs)
from vtkbcc.benchmarks.registry import Command, option, positive_float, positive_int

DATA_FILES = ()
DEFAULT_VOLUME = "mni152_t1_197x233x189_uint8.nhdr"

SUMMARY_TITLE = "Memory per stage"
SUMMARY_TEXT = ("Peak memory each stage adds (child processes), BCC beside the stock Cartesian "
                "analogue, bytes per sample and BCC/CC ratio.")

#: (stage, label, BCC stage, CC analogue)
STAGES = (
    ("resample-trilinear", "CC -> BCC trilinear", "vtkBCCResampleFromCartesian (trilinear)",
     "vtkImageReslice (linear), same count"),
    ("resample-bspline", "CC -> BCC cubic B-spline", "vtkBCCResampleFromCartesian (B-spline)",
     "vtkImageBSplineCoefficients + reslice"),
    ("linear-setup", "linear interpolator set-up", "barycentric Initialize",
     "vtkImageInterpolator Initialize"),
    ("spline-setup", "spline interpolator set-up", "quintic box spline Initialize",
     "vtkImageBSplineCoefficients Update"),
    ("two-lattice-setup", "two-lattice spline set-up", "two-lattice cubic B-spline Initialize",
     "vtkImageBSplineCoefficients Update"),
)

COMMAND = Command(
    "memory", help="peak memory per stage, BCC beside the stock Cartesian analogue",
    description="Peak resident memory each stage adds (resampling CC -> BCC, interpolator "
                "set-ups; each in a fresh child process) and its time, for BCC and for the "
                "stock Cartesian analogue (vtkImageReslice, vtkImageInterpolator, "
                "vtkImageBSplineCoefficients), in bytes per sample, with the BCC/CC ratio; "
                "and the bytes of the samples. Writes memory.md and memory.json. Linux only "
                "(/proc); no X display needed.",
    epilog="Example: python3 -m vtkbcc memory --size 512 --out memory-512",
    quick="a synthetic 48^3 volume")

#: The BCC interpolator of each set-up stage (vtkBCCInterpolatorFactory names).
SETUP_SCHEMES = {"linear-setup": "barycentric", "spline-setup": "quintic-box-spline",
                 "two-lattice-setup": "two-lattice-cubic-bspline"}


@dataclasses.dataclass
class Settings:
    # a Cartesian volume file; empty: DEFAULT_VOLUME or synthetic
    volume: str = option("", "Cartesian volume (default: the MNI152 T1 head when found)",
                         metavar="FILE")
    # > 0: a synthetic size^3 uint8 volume instead of a file
    size: int = option(0, "a synthetic N^3 uint8 volume instead (e.g. 512)", type=positive_int,
                       metavar="N")
    stages: tuple = tuple(s[0] for s in STAGES)
    repeat: int = option(1, "run every child N times, BCC and CC alternated, and report the "
                         "median peak and its range (default 1)", type=positive_int, metavar="N")
    baseline: str = option("", "memory.json of an earlier build: its rows beside this run's",
                           metavar="JSON")
    # > 0: the scale run (memory_scale) on a synthetic scale^3 CT-like volume
    scale: int = option(0, "the scale run instead: a synthetic CT-like N^3 uint8 volume on disk "
                        "converted, read, rendered and every scheme/mapper/filter tried under "
                        "the memory budget (e.g. 1024; needs an X display)", type=positive_int,
                        metavar="N")
    scale_dir: str = option("", "folder for the scale run's volumes (default OUT/scale-files; "
                            "deleted afterwards)", metavar="DIR")
    scale_budget: float = option(10.0, "the scale run's memory budget, GiB "
                                 "(VTKBCC_MEMORY_BUDGET of each stage; default 10)",
                                 type=positive_float, metavar="GIB")
    scale_rss_limit: float = option(12.0, "the scale run's watchdog: kill a stage above this "
                                    "resident size, GiB (default 12)", type=positive_float,
                                    metavar="GIB")
    scale_timeout: int = option(150, "the scale run's time limit per stage, seconds "
                                "(default 150)", type=positive_int, metavar="S")
    scale_stages: tuple = option((), "only these stages of the scale run (and the generate and "
                                 "convert stages they need)", nargs="+", metavar="STAGE")
    scale_keep: bool = option(False, "keep the scale run's volumes in --scale-dir, and reuse "
                              "them when a later run finds them there (generate and convert "
                              "are then reported as reused)")

    @classmethod
    def quick_settings(cls):
        return cls(size=48)


# ----------------------------------------------------------------------------
# The child process: one stage on one lattice
def _synthetic(size):
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData

    axis = np.linspace(-1.0, 1.0, size)
    z, y, x = np.meshgrid(axis, axis, axis, indexing="ij", sparse=True)
    field = 127.5 + 127.5 * np.cos(6.0 * np.sqrt(x * x + y * y + z * z)) * np.exp(-(x * x))
    image = vtkImageData()
    image.SetDimensions(size, size, size)
    image.SetSpacing(2.0 / (size - 1), 2.0 / (size - 1), 2.0 / (size - 1))
    array = numpy_to_vtk(np.rint(field).astype(np.uint8).ravel(), deep=True)
    array.SetName("values")
    image.GetPointData().SetScalars(array)
    return image


def _cartesian(source):
    if source.startswith("synthetic:"):
        return _synthetic(int(source.split(":")[1]))
    from vtkbcc import io as bccio
    return bccio.read(source)


def _bcc(cc, method=0):
    import vtkbcc

    resampler = vtkbcc.vtkBCCResampleFromCartesian()
    resampler.SetMethod(method)
    resampler.SetInputData(cc)
    resampler.Update()
    return resampler


def _same_count_grid(cc, bcc_samples):
    """(dims, spacing) of a CC grid over cc's box with a sample count nearest to bcc_samples:
    per axis the count next below or above the isotropic one (cc's spacing scaled by
    (cc samples / bcc_samples)^(1/3)), the combination whose product is the closest, each
    axis spanning the box."""
    import itertools
    import math

    dims = cc.GetDimensions()
    scale = (dims[0] * dims[1] * dims[2] / float(bcc_samples)) ** (1.0 / 3.0)
    choices = [sorted({max(2, math.floor(m)), max(2, math.ceil(m))})
               for m in ((d - 1) / scale + 1.0 for d in dims)]
    best = min(itertools.product(*choices),
               key=lambda n: (abs(n[0] * n[1] * n[2] - bcc_samples), n))
    spacing = [(d - 1) * h / (n - 1) for d, h, n in zip(dims, cc.GetSpacing(), best)]
    return list(best), spacing


def _same_count_reslice(cc, bcc_samples):
    """vtkImageReslice onto the _same_count_grid of cc."""
    from vtkmodules.vtkImagingCore import vtkImageReslice

    dims, spacing = _same_count_grid(cc, bcc_samples)
    bounds = cc.GetBounds()
    reslice = vtkImageReslice()
    reslice.SetOutputSpacing(*spacing)
    reslice.SetOutputOrigin(bounds[0], bounds[2], bounds[4])
    reslice.SetOutputExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1)
    return reslice


def _child(stage, lattice, source, bcc_samples=0):
    """Runs one stage in this process; prints json {"peak": bytes, "seconds", "samples"}.
    bcc_samples: the BCC output's count (the resampling stages' CC grid)."""
    import time

    import vtkbcc
    from vtkmodules.vtkImagingCore import vtkImageBSplineCoefficients, vtkImageInterpolator

    cc = _cartesian(source)
    run = None
    samples = cc.GetNumberOfPoints()
    if stage.startswith("resample"):
        method = 0 if stage == "resample-trilinear" else 1
        if lattice == "bcc":
            resampler = vtkbcc.vtkBCCResampleFromCartesian()
            resampler.SetMethod(method)
            resampler.SetInputData(cc)
            run = resampler.Update
            samples = None
        else:
            reslice = _same_count_reslice(cc, bcc_samples)
            if method == 0:
                reslice.SetInputData(cc)
                reslice.SetInterpolationModeToLinear()
            else:
                from vtkmodules.vtkImagingCore import vtkImageBSplineInterpolator
                coefficients = vtkImageBSplineCoefficients()
                coefficients.SetInputData(cc)
                reslice.SetInputConnection(coefficients.GetOutputPort())
                reslice.SetInterpolator(vtkImageBSplineInterpolator())
            run = reslice.Update
            samples = None
    else:
        volume = _bcc(cc).GetOutput() if lattice == "bcc" else cc
        samples = volume.GetNumberOfPoints()
        if lattice == "bcc":
            interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName(SETUP_SCHEMES[stage])
            run = lambda: interpolator.Initialize(volume)  # noqa: E731
        elif stage == "linear-setup":
            interpolator = vtkImageInterpolator()
            interpolator.SetInterpolationModeToLinear()
            run = lambda: interpolator.Initialize(volume)  # noqa: E731
        else:
            coefficients = vtkImageBSplineCoefficients()
            coefficients.SetInputData(volume)
            run = coefficients.Update
    _release_free_heap()
    with open("/proc/self/clear_refs", "w") as clear:
        clear.write("5")  # the high-water mark restarts at the resident size (Linux)
    before = _status_bytes("VmRSS:")
    start = time.perf_counter()
    cpu = time.process_time()
    run()
    seconds = time.perf_counter() - start
    cpu = time.process_time() - cpu
    peak = _status_bytes("VmHWM:") - before
    if samples is None:  # the resampling's output
        samples = (resampler if lattice == "bcc" else reslice).GetOutput().GetNumberOfPoints()
    print(json.dumps({"peak": peak, "seconds": seconds, "cpu_seconds": cpu, "samples": samples}))


def _release_free_heap():
    """Returns the heap that making the inputs freed to the system (glibc malloc_trim), so
    that a stage's allocations count even where they would fit into that freed memory."""
    import ctypes
    import ctypes.util

    try:
        ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):
        pass


def _status_bytes(key):
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) * 1024 for line in status if line.startswith(key))


def _run_child(stage, lattice, source, bcc_samples):
    env = dict(os.environ)
    package_root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env["PYTHONPATH"] = os.pathsep.join(p for p in (package_root, env.get("PYTHONPATH")) if p)
    out = subprocess.run([sys.executable, "-m", "vtkbcc.benchmarks.memory", "--child", stage,
                          lattice, source, str(bcc_samples)], capture_output=True, text=True,
                         env=env, timeout=1800)
    if out.returncode != 0:
        raise BenchmarkError("stage %s (%s) failed: %s" % (stage, lattice,
                                                            out.stderr.strip()[-400:]))
    return json.loads(out.stdout.strip().splitlines()[-1])


# ----------------------------------------------------------------------------
def _source(settings):
    if settings.size > 0:
        return "synthetic:%d" % settings.size
    if settings.volume:
        return settings.volume
    from vtkbcc.benchmarks.harness import find_data_dir
    for folder in (find_data_dir((DEFAULT_VOLUME,)), "/work/shared/data/volumes"):
        if folder and os.path.isfile(os.path.join(folder, DEFAULT_VOLUME)):
            return os.path.join(folder, DEFAULT_VOLUME)
    raise BenchmarkError("no volume: give --volume FILE or --size N (%s not found)"
                         % DEFAULT_VOLUME)


def estimate_seconds(settings):
    n = (settings.size ** 3) if settings.size > 0 else 8.7e6
    return settings.repeat * (4.0 * len(settings.stages) + n / 1e6 * 3.0 * len(settings.stages))


def _median_run(runs):
    """The run of median peak (the lower middle one of an even count), with every run's peak
    ("peaks"), the range of the peaks ("peak_min", "peak_max") and the median wall and CPU
    times of all runs ("seconds", "cpu_seconds")."""
    import statistics

    peaks = [r["peak"] for r in runs]
    median = dict(sorted(runs, key=lambda r: r["peak"])[(len(runs) - 1) // 2])
    median.update(peaks=peaks, peak_min=min(peaks), peak_max=max(peaks),
                  seconds=statistics.median(r["seconds"] for r in runs),
                  cpu_seconds=statistics.median(r["cpu_seconds"] for r in runs))
    return median


def measure(settings, log=print):
    source = _source(settings)
    baseline = None
    if settings.baseline:
        try:
            with open(settings.baseline) as handle:
                baseline = json.load(handle)
        except (OSError, ValueError) as error:
            raise BenchmarkError("cannot read the baseline %s: %s" % (settings.baseline, error))
    progress = Progress("memory", estimate_seconds(settings), log).start()
    cc = _cartesian(source)
    bcc = _bcc(cc).GetOutput()
    scalar = cc.GetPointData().GetScalars()
    payload = {"cc_samples": cc.GetNumberOfPoints(), "bcc_samples": bcc.GetNumberOfPoints(),
               "cc_type": scalar.GetDataTypeAsString(),
               "bcc_type": bcc.GetPointData().GetScalars().GetDataTypeAsString(),
               "cc_bytes": cc.GetNumberOfPoints() * scalar.GetDataTypeSize(),
               "bcc_bytes": bcc.GetNumberOfPoints()
               * bcc.GetPointData().GetScalars().GetDataTypeSize()}
    rows = []
    for stage, label, bcc_name, cc_name in STAGES:
        if stage not in settings.stages:
            continue
        progress.step(label, estimate_seconds(settings) / len(settings.stages))
        runs = {"bcc": [], "cc": []}
        for _ in range(settings.repeat):
            for lattice in ("bcc", "cc"):
                runs[lattice].append(_run_child(stage, lattice, source,
                                                payload["bcc_samples"]))
        rows.append({"stage": stage, "label": label, "bcc_name": bcc_name, "cc_name": cc_name,
                     "bcc": _median_run(runs["bcc"]), "cc": _median_run(runs["cc"])})
    progress.done()
    results = {"settings": settings_json(settings), "machine": machine_summary(),
               "source": source, "dims": list(cc.GetDimensions()),
               "bcc_dims": list(bcc.GetDimensions()), "payload": payload, "rows": rows,
               "load": list(os.getloadavg())}
    if baseline is not None:
        results["baseline"] = {"source": baseline.get("source", ""),
                               "rows": baseline.get("rows", [])}
    return results


def _ratio(a, b):
    return a / b if b else float("nan")


#: peaks below this are the measurement's grain (pages, a thread's stack and heap)
NEGLIGIBLE_BYTES = 64 * 1024


def _peak_ratio(bcc, cc):
    """BCC/CC of two peaks; '0 / 0' when neither stage adds more than NEGLIGIBLE_BYTES."""
    if max(bcc, cc) < NEGLIGIBLE_BYTES:
        return "0 / 0"
    return "%.4f" % _ratio(bcc, cc)


def markdown_report(results, command=None):
    text = markdown_heading("Memory per stage: BCC beside the stock Cartesian analogue", command)
    p = results["payload"]
    load = results.get("load")
    text += ["Machine: %s%s. Volume: %s, Cartesian %s (%d samples, %s); BCC %s (%d samples, %s)."
             % (results["machine"], "; load average %.1f at the end" % load[0] if load else "",
                os.path.basename(results["source"]),
                "x".join(map(str, results["dims"])), p["cc_samples"], p["cc_type"],
                "x".join(map(str, results["bcc_dims"])), p["bcc_samples"], p["bcc_type"]), "",
             "## Samples (file payload, GPU ray caster texture: the array in its type)", ""]
    text += [markdown_table(["", "BCC (MiB)", "CC (MiB)", "BCC / CC"],
                            [["scalars", format_number(p["bcc_bytes"] / 2.0 ** 20, 4),
                              format_number(p["cc_bytes"] / 2.0 ** 20, 4),
                              format_number(_ratio(p["bcc_bytes"], p["cc_bytes"]), 3)]])]
    repeat = results["settings"].get("repeat", 1)
    text += ["", "## Peak memory added per stage (fresh child process each)", "",
             "B/sample: per sample of the stage's volume (the resampling's output; the "
             "interpolated volume); the CC resampling goes to a grid over the same box of the "
             "count nearest to the BCC output's (samples in the last column)."
             + (" Each child ran %d times, BCC and CC alternated: peak is the median run's, "
                "range the smallest and largest peak, s the median time, the ratio that of the "
                "median peaks." % repeat
                if repeat > 1 else ""), ""]
    lines = []

    def mib(value):
        return format_number(value / 2.0 ** 20, 4)

    for r in results["rows"]:
        b, c = r["bcc"], r["cc"]
        spread = ([mib(b.get("peak_min", b["peak"])) + " - " + mib(b.get("peak_max", b["peak"]))],
                  [mib(c.get("peak_min", c["peak"])) + " - " + mib(c.get("peak_max", c["peak"]))])
        lines.append([r["label"], r["bcc_name"], mib(b["peak"])]
                     + (spread[0] if repeat > 1 else [])
                     + [format_number(b["peak"] / b["samples"], 3), format_number(b["seconds"], 3),
                        r["cc_name"], mib(c["peak"])]
                     + (spread[1] if repeat > 1 else [])
                     + [format_number(c["peak"] / c["samples"], 3), format_number(c["seconds"], 3),
                        _peak_ratio(b["peak"], c["peak"]),
                        "%d / %d" % (b["samples"], c["samples"])])
    text += [markdown_table(["stage", "BCC", "peak (MiB)"] + (["range"] if repeat > 1 else [])
                            + ["B/sample", "s", "CC analogue", "peak (MiB)"]
                            + (["range"] if repeat > 1 else [])
                            + ["B/sample", "s", "BCC/CC peak", "samples BCC / CC"], lines)]
    text += ["", "## Targets (issue 18)", "",
             markdown_table(["target", "measured", "result"], summary_rows(results))]
    text += _baseline_report(results)
    return "\n".join(text)


def _baseline_report(results):
    """Before (the baseline's BCC rows) beside after (this run's), per stage."""
    baseline = results.get("baseline")
    if not baseline:
        return []
    before = {r["stage"]: r["bcc"] for r in baseline["rows"]}
    lines = []
    for r in results["rows"]:
        old, new = before.get(r["stage"]), r["bcc"]

        def cells(m):
            if not m:
                return ["-", "-", "-"]
            cpu = m.get("cpu_seconds")
            return [format_number(m["peak"] / m["samples"], 3), format_number(m["seconds"], 3),
                    format_number(cpu, 3) if cpu is not None else "-"]
        lines.append([r["label"]] + cells(old) + cells(new)
                     + [_peak_ratio(new["peak"], r["cc"]["peak"])])
    return ["", "## Before and after (BCC stages; before: %s)" % os.path.basename(
        baseline["source"]), "",
        "Before: the baseline build's memory.json (--baseline), measured on the same machine "
        "just before this run; s is wall time, cpu the process CPU time (all threads).", "",
        markdown_table(["stage", "before B/sample", "before s", "before cpu s", "after B/sample",
                        "after s", "after cpu s", "after BCC/CC peak"], lines)]


def write_report(results, out, command=None):
    return write_outputs(out, ("memory.md", markdown_report(results, command)),
                         ("memory.json", results))


#: issue 18's targets: scalar bytes BCC/CC for integer data, conversion and interpolator
#: set-up peaks BCC/CC, the two-lattice set-up's time against the quintic's and its peak
TARGET_SCALAR_BYTES = 0.72
TARGET_PEAK_RATIO = 1.0
TARGET_TWO_LATTICE_TIME = 2.0
TARGET_TWO_LATTICE_BYTES = 16.0


def _verdict(ok):
    return "PASS" if ok else "MISS"


def summary_rows(results):
    """(target, measured, result) rows: PASS / MISS against issue 18's targets."""
    p = results["payload"]
    integer = p["cc_type"] not in ("float", "double")
    ratio = _ratio(p["bcc_bytes"], p["cc_bytes"])
    rows = [("scalar bytes BCC/CC <= %.2f (integer data)" % TARGET_SCALAR_BYTES,
             format_number(ratio, 3),
             _verdict(ratio <= TARGET_SCALAR_BYTES) if integer else "n/a (float data)")]
    for r in results["rows"]:
        b, c = r["bcc"], r["cc"]
        measured = _peak_ratio(b["peak"], c["peak"])
        if len(b.get("peaks", ())) > 1:
            pairs = [x / y for x, y in zip(b["peaks"], c["peaks"]) if y]
            if pairs and measured != "0 / 0":
                measured += " (runs %.4f - %.4f)" % (min(pairs), max(pairs))
        result = ("n/a (both below %d KiB)" % (NEGLIGIBLE_BYTES // 1024)
                  if max(b["peak"], c["peak"]) < NEGLIGIBLE_BYTES
                  else _verdict(b["peak"] <= TARGET_PEAK_RATIO * c["peak"]))
        rows.append(("%s peak BCC/CC <= %.1f" % (r["label"], TARGET_PEAK_RATIO), measured,
                     result))
    by_stage = {r["stage"]: r for r in results["rows"]}
    two, quintic = by_stage.get("two-lattice-setup"), by_stage.get("spline-setup")
    if two and quintic:
        t = _ratio(two["bcc"]["seconds"], quintic["bcc"]["seconds"])
        rows.append(("two-lattice set-up time <= %.0fx the quintic's" % TARGET_TWO_LATTICE_TIME,
                     format_number(t, 3) + "x", _verdict(t <= TARGET_TWO_LATTICE_TIME)))
    if two:
        per = two["bcc"]["peak"] / two["bcc"]["samples"]
        rows.append(("two-lattice set-up peak <= %.0f B/sample" % TARGET_TWO_LATTICE_BYTES,
                     format_number(per, 3), _verdict(per <= TARGET_TWO_LATTICE_BYTES)))
    return rows


def apply_arguments(settings, args):
    """--volume replaces the synthetic volume of --quick unless --size is given too."""
    if args.volume is not None and args.size is None:
        settings.size = 0


def run(settings, out, log=print, command=None):
    if settings.scale > 0:
        from vtkbcc.benchmarks import memory_scale
        from vtkbcc.benchmarks.harness import have_display
        if not have_display():
            raise BenchmarkError("the scale run renders: run it under xvfb-run -a")
        results = memory_scale.measure(settings, out, log)
        return publish(results, out, memory_scale.write_report, memory_scale.markdown_report,
                       log, command)
    results = measure(settings, log)
    return publish(results, out, write_report, markdown_report, log, command)


if __name__ == "__main__":
    if len(sys.argv) == 6 and sys.argv[1] == "--child":
        _child(sys.argv[2], sys.argv[3], sys.argv[4], int(sys.argv[5]))
    else:
        sys.exit("usage: python3 -m vtkbcc memory (this module's --child is internal)")
