"""The scale run of the memory benchmark: ``python3 -m vtkbcc memory --scale N``.

A synthetic CT-like uint8 volume of N^3 samples (smooth blobs in a body, plus noise; made in
slabs straight to a detached NRRD on disk) is converted to BCC with ``python3 -m vtkbcc
convert`` (the input's type, its default; to a raw BCC file with its sidecar, which every
later stage reads in one read), read back, and rendered in one 256 x 256 frame with
vtkBCCGPURayCastMapper (and the stock vtkGPUVolumeRayCastMapper on the Cartesian original);
then every scheme, mapper and filter a user can select is tried on it, each in a fresh child
process under a memory budget (VTKBCC_MEMORY_BUDGET, the ``--scale-budget``) and a watchdog
that kills the child when its resident size passes ``--scale-rss-limit`` or it runs past
``--scale-timeout``. A stage either works (its peak resident size, from the child's VmHWM,
and its time), refuses up front (the refusal, which names the bytes it would need:
vtkBCCAllocation.h's budget) or is stopped by the watchdog (recorded as such). The llvmpipe
limits (largest 3D texture side, largest 3D texture in bytes, probed with textures allocated
without data) are recorded beside the stages.

Writes memory-scale.md and memory-scale.json; the volumes go to ``--scale-dir`` (default
<out>/scale-files) and are deleted at the end, unless ``--scale-keep`` (with ``--scale-dir``)
keeps them for a later run, which then reuses them. Needs an X display (xvfb-run). Linux only.
"""
import json
import os
import shutil
import subprocess
import sys
import time

from vtkbcc.benchmarks.harness import (BenchmarkError, format_number, machine_summary,
                                       markdown_heading, markdown_table, write_outputs)

GIB = float(1 << 30)
#: (stage, what is tried). Stages run in this order, each in its own child process.
STAGES = (
    ("generate", "synthetic CT-like uint8 N^3 volume written in slabs (detached NRRD)"),
    ("convert", "python3 -m vtkbcc convert CC -> BCC .raw + sidecar (type: the input's)"),
    ("read", "vtkbcc.io.read of the BCC file"),
    ("gpu-barycentric", "vtkBCCGPURayCastMapper, barycentric, first 256^2 frame"),
    ("stock-gpu-cc", "stock vtkGPUVolumeRayCastMapper on the CC original, first 256^2 frame"),
    ("llvmpipe-limits", "llvmpipe: largest 3D texture side and size in bytes"),
    ("gpu-quintic", "vtkBCCGPURayCastMapper, quintic box spline"),
    ("gpu-two-lattice", "vtkBCCGPURayCastMapper, two-lattice cubic B-spline"),
    ("slicing", "vtkBCCTextureSlicingMapper, first frame"),
    ("projected-tetrahedra", "vtkBCCProjectedTetrahedraMapper, first frame"),
    ("cpu-barycentric", "vtkBCCRayCastMapper (CPU), barycentric, 256^2"),
    ("setup-barycentric", "barycentric Initialize"),
    ("setup-cosine-bspline", "cosine B-spline Initialize"),
    ("setup-quintic-box-spline", "quintic box spline Initialize (interpolating prefilter)"),
    ("setup-quintic-box-spline-projection", "quintic box spline, orthogonal projection"),
    ("setup-quintic-box-spline-projection-fir", "quintic box spline, projection FIR"),
    ("setup-two-lattice-cubic-bspline", "two-lattice cubic B-spline Initialize"),
    ("tetrahedra", "vtkBCCImageDataToUnstructuredGrid"),
    ("gradient", "vtkBCCGradientFilter (central differences)"),
    ("to-cartesian", "vtkBCCResampleToCartesian (barycentric, the recorded CC grid)"),
    ("contour", "vtkBCCContourFilter, one iso-value"),
    ("slice", "vtkBCCSliceFilter, one plane"),
    ("clip", "vtkBCCClipFilter, one plane"),
    ("resample-bspline", "vtkBCCResampleFromCartesian, cubic B-spline"),
)


# ----------------------------------------------------------------------------
# The child: one stage, its result as one JSON line on stdout
def _hwm():
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) * 1024 for line in status if line.startswith("VmHWM:"))


def _paths(folder):
    """The Cartesian header and samples, the BCC file and its sidecar."""
    return (os.path.join(folder, "cc.nhdr"), os.path.join(folder, "cc.raw"),
            os.path.join(folder, "bcc.raw"), os.path.join(folder, "bcc.raw.json"))


def generate(folder, n, slab=32):
    """A CT-like uint8 n^3 volume: an ellipsoidal body (soft tissue ~60) holding brighter
    smooth Gaussian blobs (organs, bone; each evaluated within 3 radii of its centre), plus
    uniform noise; written slab by slab (a few slabs in memory at a time)."""
    import numpy as np

    header, raw = _paths(folder)[:2]
    rng = np.random.default_rng(18)
    blobs = [(rng.uniform(-0.5, 0.5, 3), rng.uniform(0.08, 0.25), rng.uniform(60, 160))
             for _ in range(12)]
    axis = np.linspace(-1.0, 1.0, n, dtype=np.float32)
    h = 2.0 / (n - 1)
    xy = (axis[None, :] / 0.85) ** 2 + (axis[:, None] / 0.7) ** 2
    with open(raw, "wb") as out:
        for k0 in range(0, n, slab):
            z = axis[k0:k0 + slab]
            body = xy[None] + (z[:, None, None] / 0.95) ** 2 < 1.0
            field = np.where(body, np.float32(60.0), np.float32(0.0))
            for centre, radius, height in blobs:
                lo = [max(0, int((c - 3 * radius + 1) / h)) for c in centre]
                hi = [min(n, int((c + 3 * radius + 1) / h) + 1) for c in centre]
                zlo, zhi = max(lo[2], k0), min(hi[2], k0 + len(z))
                if zlo >= zhi:
                    continue
                dx = (axis[lo[0]:hi[0]] - centre[0]) ** 2
                dy = (axis[lo[1]:hi[1]] - centre[1]) ** 2
                dz = (axis[zlo:zhi] - centre[2]) ** 2
                r2 = (dz[:, None, None] + dy[None, :, None] + dx[None, None, :]) / radius ** 2
                field[zlo - k0:zhi - k0, lo[1]:hi[1], lo[0]:hi[0]] += height * np.exp(-r2)
            field += rng.integers(0, 12, field.shape, dtype=np.uint8)
            out.write(np.clip(field, 0, 255).astype(np.uint8).tobytes())
    with open(header, "w") as out:
        out.write("NRRD0004\ntype: uint8\ndimension: 3\nsizes: %d %d %d\n"
                  "spacings: 1 1 1\nencoding: raw\nendian: little\ndata file: cc.raw\n"
                  % (n, n, n))


def _render(data, mapper, scheme=None):
    from vtkbcc.benchmarks.harness import VolumeScene, rendering_modules

    rc = rendering_modules()
    if scheme:
        if not mapper.SetSchemeByName(scheme):
            raise BenchmarkError("no scheme %s" % scheme)
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction

    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(0, 0.0)
    opacity.AddPoint(50, 0.0)
    opacity.AddPoint(255, 0.1)
    color = rc.vtkColorTransferFunction()
    color.AddRGBPoint(0, 0, 0, 0)
    color.AddRGBPoint(255, 1, 1, 1)
    prop = rc.vtkVolumeProperty()
    prop.SetScalarOpacity(opacity)
    prop.SetColor(color)
    prop.SetInterpolationTypeToLinear()
    scene = VolumeScene(data, mapper, prop, 256)
    scene.renderer.ResetCamera()
    scene.window.Render()
    scene.window.WaitForCompletion()
    lit = float(scene.rgb().max())
    scene.window.Finalize()
    return {"max_pixel": lit}


def _llvmpipe_limits():
    """The largest 3D texture side (GL_MAX_3D_TEXTURE_SIZE) and which 1-byte 3D textures the
    driver allocates (vtkTextureObject::Allocate3D returns true even when glTexImage3D fails
    with GL_OUT_OF_MEMORY: the failure is its error message; llvmpipe fills what it
    allocates, so each try costs its bytes of memory until it is released)."""
    from vtkbcc import io as bccio
    from vtkbcc.benchmarks.harness import rendering_modules
    from vtkmodules.vtkRenderingOpenGL2 import vtkTextureObject
    from vtkmodules.util import vtkConstants

    rc = rendering_modules()
    window = rc.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(8, 8)
    window.Render()
    side = vtkTextureObject.GetMaximumTextureSize3D(window)
    capabilities = window.ReportCapabilities()
    renderer = capabilities.split("OpenGL renderer string:")[-1].split("\n")[0].strip()
    result = {"max_3d_side": side, "renderer": renderer}
    tries = []
    for w, h, d in ((1024, 1024, 1024), (1024, 1024, 1536), (1024, 1024, 1792),
                    (1024, 1024, 2047)):
        if max(w, h, d) > side:
            continue
        texture = vtkTextureObject()
        texture.SetContext(window)
        with bccio.capture_vtk_errors(texture) as errors:
            texture.Allocate3D(w, h, d, 1, vtkConstants.VTK_UNSIGNED_CHAR)
        tries.append({"dims": [w, h, d], "bytes": w * h * d, "ok": not errors,
                      "error": errors[0] if errors else ""})
        texture.ReleaseGraphicsResources(window)
    result["allocate3d"] = tries
    window.Finalize()
    return result


def _watch(obj):
    """Writes obj's VTK progress to the file named by VTKBCC_SCALE_PROGRESS (the parent reads
    how far a stage got when it stops it)."""
    path = os.environ.get("VTKBCC_SCALE_PROGRESS")
    if not path:
        return obj
    from vtkmodules.util.misc import calldata_type
    from vtkmodules.util.vtkConstants import VTK_DOUBLE
    from vtkmodules.vtkCommonCore import vtkCommand

    @calldata_type(VTK_DOUBLE)
    def report(_caller, _event, value):
        if value is not None:
            with open(path, "w") as out:
                out.write("%.4f" % value)
    obj.AddObserver(vtkCommand.ProgressEvent, report)
    return obj


def _rss():
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) * 1024 for line in status if line.startswith("VmRSS:"))


def _stage(stage, folder, n):
    """Runs one stage; returns extra facts for the report (raises BenchmarkError on failure)."""
    import vtkbcc
    from vtkbcc import io as bccio

    header, _, bcc_path = _paths(folder)[:3]
    if stage == "generate":
        generate(folder, n)
        return {"cc_bytes": n ** 3}
    if stage == "convert":
        from vtkbcc import cli
        # A raw BCC file with its sidecar: every later stage reads it, in one read (the
        # formats' speeds are the compression benchmark's, docs/benchmarks/compression.md).
        status = cli.main(["convert", header, bcc_path, "-q"])
        if status != 0:
            raise BenchmarkError("convert exited with %d" % status)
        return {"bcc_file_bytes": os.path.getsize(bcc_path)}
    if stage == "llvmpipe-limits":
        return _llvmpipe_limits()
    if stage in ("stock-gpu-cc", "resample-bspline"):
        cc = bccio.read(header)
        if stage == "stock-gpu-cc":
            from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
            return _render(cc, vtkOpenGLGPUVolumeRayCastMapper())
        resampler = vtkbcc.vtkBCCResampleFromCartesian()
        resampler.SetMethodToCubicBSpline()
        return _update(resampler, cc)
    data = bccio.read(bcc_path)
    facts = {"bcc_dims": list(data.GetDimensions()), "bcc_samples": data.GetNumberOfPoints()}
    if stage == "read":
        return facts
    mappers = {"gpu-barycentric": (vtkbcc.vtkBCCGPURayCastMapper, "barycentric"),
               "gpu-quintic": (vtkbcc.vtkBCCGPURayCastMapper, "quintic-box-spline"),
               "gpu-two-lattice": (vtkbcc.vtkBCCGPURayCastMapper, "two-lattice-cubic-bspline"),
               "slicing": (vtkbcc.vtkBCCTextureSlicingMapper, None),
               "projected-tetrahedra": (vtkbcc.vtkBCCProjectedTetrahedraMapper, None),
               "cpu-barycentric": (vtkbcc.vtkBCCRayCastMapper, None)}
    if stage in mappers:
        cls, scheme = mappers[stage]
        facts.update(_render(data, _watch(cls()), scheme))
        return facts
    if stage.startswith("setup-"):
        interpolator = _watch(
            vtkbcc.vtkBCCInterpolatorFactory.NewByName(stage[len("setup-"):]))
        facts["estimate_bytes"] = interpolator.EstimateInitializeBytes(data)
        with bccio.capture_vtk_errors() as errors:
            ok = interpolator.Initialize(data)
        if not ok:
            raise BenchmarkError("; ".join(errors) or "Initialize failed")
        return facts
    from vtkmodules.vtkCommonDataModel import vtkPlane
    plane = vtkPlane()
    plane.SetOrigin(data.GetCenter())
    plane.SetNormal(0.3, 0.5, 0.81)
    algorithm = {"tetrahedra": vtkbcc.vtkBCCImageDataToUnstructuredGrid,
                 "gradient": vtkbcc.vtkBCCGradientFilter,
                 "to-cartesian": vtkbcc.vtkBCCResampleToCartesian,
                 "contour": vtkbcc.vtkBCCContourFilter,
                 "slice": vtkbcc.vtkBCCSliceFilter,
                 "clip": vtkbcc.vtkBCCClipFilter}[stage]()
    if stage == "contour":
        algorithm.SetValue(0, 100.0)
    elif stage == "slice":
        algorithm.SetPlane(plane)
    elif stage == "clip":
        algorithm.SetClipFunction(plane)
    facts.update(_update(algorithm, data))
    return facts


def _update(algorithm, data):
    from vtkbcc import io as bccio

    _watch(algorithm)
    algorithm.SetInputData(data)
    with bccio.capture_vtk_errors(algorithm) as errors:
        ok = algorithm.GetExecutive().Update()
    if not ok or errors:
        raise BenchmarkError("; ".join(errors) or "the update failed")
    output = algorithm.GetOutputDataObject(0)
    return {"output_points": output.GetNumberOfPoints(),
            "output_cells": output.GetNumberOfCells()}


def child(stage, folder, n):
    start = time.perf_counter()
    record = {"stage": stage}
    try:
        from vtkbcc import io as bccio
        with bccio.capture_vtk_errors() as errors:
            record.update(_stage(stage, folder, n))
        # Refusals up front: the memory budget's, and the OpenGL driver's texture limits.
        budget = [e for e in errors if "Memory budget:" in e or "OpenGL driver" in e]
        if budget:
            record.update(result="refused", message=budget[0])
        elif errors and stage in ("gpu-barycentric", "stock-gpu-cc", "gpu-quintic",
                                  "gpu-two-lattice", "slicing", "projected-tetrahedra",
                                  "cpu-barycentric"):
            record.update(result="failed", message=errors[0])
        else:
            record.update(result="works")
    except BenchmarkError as error:
        text = str(error)
        record.update(result="refused" if "Memory budget:" in text else "failed",
                      message=text[text.find("Memory budget:"):] if "Memory budget:" in text
                      else text)
    record.update(seconds=time.perf_counter() - start, cpu=time.process_time(), peak=_hwm())
    print(json.dumps(record), flush=True)


# ----------------------------------------------------------------------------
# The parent: one child per stage under the watchdog
def _available():
    with open("/proc/meminfo") as meminfo:
        return next(int(line.split()[1]) * 1024 for line in meminfo
                    if line.startswith("MemAvailable:"))


def _child_rss(pid):
    try:
        with open("/proc/%d/status" % pid) as status:
            return next(int(line.split()[1]) * 1024 for line in status
                        if line.startswith("VmRSS:"))
    except (OSError, StopIteration):
        return 0


def _child_cpu(pid):
    """User and system CPU seconds of a running child (/proc/PID/stat), 0 when gone."""
    try:
        with open("/proc/%d/stat" % pid) as stat:
            fields = stat.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / float(os.sysconf("SC_CLK_TCK"))
    except (OSError, IndexError, ValueError):
        return 0.0


def _progress(path):
    try:
        with open(path) as text:
            return float(text.read().strip() or "nan")
    except (OSError, ValueError):
        return None


def run_stage(stage, folder, n, budget, rss_limit, timeout):
    env = dict(os.environ)
    progress_path = os.path.join(folder, "progress-%s" % stage)
    if os.path.exists(progress_path):
        os.remove(progress_path)
    env["VTKBCC_SCALE_PROGRESS"] = progress_path
    package_root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env["PYTHONPATH"] = os.pathsep.join(p for p in (package_root, env.get("PYTHONPATH")) if p)
    env["VTKBCC_MEMORY_BUDGET"] = str(int(budget))
    start = time.perf_counter()
    process = subprocess.Popen([sys.executable, "-m", "vtkbcc.benchmarks.memory_scale",
                                "--child", stage, folder, str(n)], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, env=env)
    seen, killed, cpu = 0, None, 0.0
    while process.poll() is None:
        rss = _child_rss(process.pid)
        seen = max(seen, rss)
        cpu = max(cpu, _child_cpu(process.pid))
        if rss > rss_limit:
            killed = "killed by the watchdog at %.1f GiB resident (limit %.1f GiB)" % (
                rss / GIB, rss_limit / GIB)
        elif time.perf_counter() - start > timeout:
            killed = "stopped at the time limit (%d s)" % timeout
        if killed:
            process.kill()
            break
        time.sleep(0.2)
    out, err = process.communicate()
    seconds = time.perf_counter() - start
    reached = _progress(progress_path)
    if os.path.exists(progress_path):
        os.remove(progress_path)
    if killed:
        if reached is not None:
            killed += ", at progress %.2f" % reached
        killed += " after %.0f s of CPU time" % cpu
        return {"stage": stage, "result": "stopped", "message": killed, "peak": seen,
                "seconds": seconds, "cpu": cpu, "progress": reached}
    lines = [line for line in out.splitlines() if line.startswith("{")]
    if process.returncode != 0 or not lines:
        return {"stage": stage, "result": "died", "peak": seen, "seconds": seconds,
                "message": "exit status %d: %s" % (process.returncode, err.strip()[-300:])}
    record = json.loads(lines[-1])
    record["peak"] = max(record.get("peak", 0), seen)
    return record


def measure(settings, out, log=print):
    n = settings.scale
    samples = float(n) ** 3
    need = 14 * GIB if n >= 768 else 4 * GIB
    available = _available()
    if available < need:
        raise BenchmarkError("the scale run at %d^3 needs %.0f GiB available, %.1f GiB are "
                             "(free -g); try later" % (n, need / GIB, available / GIB))
    folder = settings.scale_dir or os.path.join(out, "scale-files")
    os.makedirs(folder, exist_ok=True)
    free_disk = shutil.disk_usage(folder).free
    if free_disk < 3.0 * samples:
        raise BenchmarkError("%s has %.1f GiB free, the scale run needs %.1f GiB"
                             % (folder, free_disk / GIB, 3.0 * samples / GIB))
    budget = settings.scale_budget * GIB
    rss_limit = settings.scale_rss_limit * GIB
    keep = settings.scale_keep and bool(settings.scale_dir)
    load_start = "%.1f" % os.getloadavg()[0]
    rows = []
    try:
        for stage, label in STAGES:
            if settings.scale_stages and stage not in settings.scale_stages \
                    and stage not in ("generate", "convert"):
                continue
            made = _paths(folder)[1] if stage == "generate" else _paths(folder)[3]
            if keep and stage in ("generate", "convert") and os.path.exists(made):
                log("  %s: reused (%s)" % (stage, made))
                rows.append({"stage": stage, "label": label, "result": "reused", "peak": 0,
                             "seconds": 0.0, "message": "the volume of an earlier run "
                             "(--scale-keep)"})
                continue
            log("  %s ..." % stage)
            # Making and converting the volume have no time limit of their own (the run
            # needs them); the watchdog's memory limit holds for every stage.
            # The headline frames get five times the limit of the others.
            timeout = 3600 if stage in ("generate", "convert") else settings.scale_timeout * (
                5 if stage in ("gpu-barycentric", "stock-gpu-cc") else 1)
            record = run_stage(stage, folder, n, budget, rss_limit, timeout)
            record["label"] = label
            rows.append(record)
            log("    %s, peak %.2f GiB, %.1f s%s" % (
                record["result"], record["peak"] / GIB, record["seconds"],
                (": " + record["message"][:160]) if record.get("message") else ""))
            if stage in ("generate", "convert") and record["result"] != "works":
                break
    finally:
        for name in _paths(folder):
            if os.path.exists(name) and not keep:
                os.remove(name)
        if not settings.scale_dir:
            shutil.rmtree(folder, ignore_errors=True)
    return {"machine": machine_summary(), "n": n, "budget": budget, "rss_limit": rss_limit,
            "timeout": settings.scale_timeout, "available_at_start": available, "rows": rows,
            "load_start": load_start, "load_end": "%.1f" % os.getloadavg()[0]}


def markdown_report(results, command=None):
    text = markdown_heading("Memory at scale: a %d^3 Cartesian CT to BCC" % results["n"], command)
    rows = {r["stage"]: r for r in results["rows"]}
    read = rows.get("read", {})
    text += ["Machine: %s; %.1f GiB available at the start (MemAvailable)." % (
        results["machine"], results["available_at_start"] / GIB), "",
        "Volume: synthetic CT-like uint8 %d^3 (%d samples, blobs in a body plus noise); BCC "
        "%s (%s samples) after `convert` (T = sqrt(2) h, the input's type)." % (
            results["n"], results["n"] ** 3,
            "x".join(map(str, read.get("bcc_dims", []))) or "?",
            read.get("bcc_samples", "?")), "",
        "Each stage ran in a fresh child process with VTKBCC_MEMORY_BUDGET = %.1f GiB (the "
        "budget of vtkBCCAllocation.h, set below MemAvailable because the machine is shared), "
        "under a watchdog that kills it above %.1f GiB resident or after %d s. Peak RSS: the "
        "child's whole resident high-water mark (VmHWM), the volume it read included; "
        "B/sample: that peak per BCC sample; s: the child's wall time, reading the volume "
        "included (the two headline frames, gpu-barycentric and stock-gpu-cc, had five times "
        "the limit); CPU s: the child's CPU time, all threads (a stopped stage: how far its "
        "progress events got). Load average at the start %s, at the end %s (%d CPUs, shared)."
        % (results["budget"] / GIB, results["rss_limit"] / GIB, results["timeout"],
           results.get("load_start", "?"), results.get("load_end", "?"),
           os.cpu_count() or 0), ""]
    lines = []
    for r in results["rows"]:
        detail = r.get("message", "")
        if r["stage"] == "convert" and r.get("bcc_file_bytes"):
            detail = "BCC file %.3f GiB" % (r["bcc_file_bytes"] / GIB)
        if r["stage"] == "generate" and r.get("cc_bytes"):
            detail = "CC raw file %.3f GiB" % (r["cc_bytes"] / GIB)
        if "max_pixel" in r and r["result"] == "works":
            detail = "frame max pixel %.3f" % r["max_pixel"]
        if r["stage"] == "llvmpipe-limits" and "max_3d_side" in r:
            tries = ", ".join("%s (%.2f GiB): %s" % (
                "x".join(map(str, t["dims"])), t["bytes"] / GIB,
                "ok" if t["ok"] else "GL out of memory") for t in r.get("allocate3d", []))
            detail = "%s: GL_MAX_3D_TEXTURE_SIZE %d; uint8 3D textures %s" % (
                r.get("renderer", "?"), r["max_3d_side"], tries)
        samples = read.get("bcc_samples")
        per_sample = (format_number(r["peak"] / float(samples), 3)
                      if samples and r["result"] in ("works", "refused", "stopped") else "")
        lines.append([r["stage"], r["label"], r["result"], format_number(r["peak"] / GIB, 3),
                      per_sample, format_number(r["seconds"], 3),
                      format_number(r["cpu"], 3) if r.get("cpu") else "",
                      detail.replace("|", "/")])
    text += [markdown_table(["stage", "what", "result", "peak RSS (GiB)", "B/sample", "s",
                             "CPU s", "detail"], lines)]
    return "\n".join(text)


def write_report(results, out, command=None):
    return write_outputs(out, ("memory-scale.md", markdown_report(results, command)),
                         ("memory-scale.json", results))


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "--child":
        child(sys.argv[2], sys.argv[3], int(sys.argv[4]))
    else:
        sys.exit("usage: python3 -m vtkbcc memory --scale N (this module's --child is internal)")
