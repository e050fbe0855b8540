#!/usr/bin/env python3
"""End-to-end demo of the BCC volume suite on built-in data.

(a) The Marschner-Lobb test signal (f_M = 6, alpha = 0.25 on [-1, 1]^3) sampled
    on a Cartesian 64^3 grid and on BCC lattices: at an equal sample budget
    (262144: BCC 51 x 51 x 102) and at the thesis's equal-quality pairing
    (BCC 45 x 45 x 90, Mattausch 2003 sec. 1.4; Theussl et al. 2001).
(b) The Fuel data set (Testing/Data) resampled to BCC 45 x 45 x 90 with
    trilinear and with prefiltered cubic B-spline reconstruction.
(c) Writes every volume (.vti, plus .sisl for one), PNG slice images and a
    comparison of the Marschner-Lobb slice with the analytic truth.
(d) Prints a statistics table (also in report.md): size, value range, mean,
    and the RMS / max error against the analytic field at random points of
    the common domain, plus the CC -> BCC resampling time per method.
(e) Renders the Marschner-Lobb and Fuel volumes, BCC and Cartesian, with the
    projected-tetrahedra mapper (pre-integration, 512 x 512): images, frame
    times, tetrahedron statistics and the error against the reference ray
    caster (needs a display: scripts/demo.sh runs it under xvfb-run).
(e2) Renders the Marschner-Lobb volumes with the texture-slicing mapper, 3D
    (view-aligned slices, inverse shear) and 2D (slices on the lattice planes).
(g) Renders the same volumes with VTK's GPU ray caster: vtkBCCGPURayCastMapper
    on BCC (barycentric and quintic box spline) beside stock
    vtkGPUVolumeRayCastMapper on CC at the same sample distance, 512 x 512:
    images and frame times (the full benchmark: ``python3 -m vtkbcc gpu``).
(f) Runs the quick speed-against-error report of every reconstruction scheme
    (``python3 -m vtkbcc report --quick``) into <out>/speed-report: error,
    gradient angle, throughput and ray-cast PSNR tables, a speed-against-error
    plot and an image sheet (skip it with --no-report).

Run it with the interpreter that has ParaView's VTK and the built package:

    PYTHONPATH=<build>/lib/python3.11/dist-packages /usr/bin/python3 Examples/Python/demo.py \\
        --out demo-output
"""
import argparse
import math
import os
import platform
import sys
import time

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import vtk  # noqa: E402,F401  (the whole VTK, as users import it)
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy  # noqa: E402

import vtkbcc  # noqa: E402
from vtkbcc import io as bccio  # noqa: E402

FUEL = "fuel_64x64x64_uint8.nhdr"
BUDGET = 262144


# ----------------------------------------------------------------------------
# Volumes
def marschner_lobb(lattice, dims=None, budget=None):
    """The Marschner-Lobb field sampled on [-1, 1]^3 by vtkBCCAnalyticSource."""
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetFieldType(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB)
    if lattice == "bcc":
        source.SetLatticeToBCC()
    else:
        source.SetLatticeToCartesian()
    if dims is not None:
        source.SetSizeModeToDimensions()
        source.SetDimensions(dims)
    else:
        source.SetSizeModeToSampleBudget()
        source.SetSampleBudget(budget)
    bccio.run_algorithm(source, "cannot sample Marschner-Lobb")
    return bccio.detach(source.GetOutputDataObject(0))


def resample_to_bcc(cartesian, method, repeats=3):
    """Cartesian -> BCC 45x45x90-style (default spacing factor sqrt(2)); (volume, median s)."""
    times = []
    for _ in range(repeats):
        resampler = vtkbcc.vtkBCCResampleFromCartesian()
        resampler.SetInputData(cartesian)
        if method == "trilinear":
            resampler.SetMethodToTrilinear()
        else:
            resampler.SetMethodToCubicBSpline()
        start = time.perf_counter()
        bccio.run_algorithm(resampler, "cannot resample with %s" % method)
        times.append(time.perf_counter() - start)
    return bccio.detach(resampler.GetOutputDataObject(0)), float(np.median(times))


# ----------------------------------------------------------------------------
# Reconstruction at arbitrary points
def analytic_truth(points):
    """The Marschner-Lobb field itself (vtkBCCAnalyticField defaults: f_M 6, alpha 0.25)."""
    field = vtkbcc.vtkBCCAnalyticField()
    field.SetFieldTypeToMarschnerLobb()
    return np.array([field.EvaluateAt(x, y, z) for x, y, z in points])


def bcc_barycentric(volume, points):
    """Linear interpolation in the Delaunay tetrahedra (vtkBCCImageData.FindTetrahedron)."""
    bcc = vtkbcc.as_bcc(volume)
    samples = vtk_to_numpy(bcc.GetPointData().GetScalars()).astype(float).tolist()
    ids, weights = [0] * 4, [0.0] * 4
    result = np.full(len(points), np.nan)
    for n, x in enumerate(points.tolist()):
        if bcc.FindTetrahedron(x, ids, weights) >= 0:
            result[n] = (samples[ids[0]] * weights[0] + samples[ids[1]] * weights[1]
                         + samples[ids[2]] * weights[2] + samples[ids[3]] * weights[3])
    return result


def cartesian_trilinear(volume, points):
    """Trilinear interpolation in the voxels (vtkProbeFilter with the CC grid as source)."""
    cloud = vtk.vtkPolyData()
    vtk_points = vtk.vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    cloud.SetPoints(vtk_points)
    probe = vtk.vtkProbeFilter()
    probe.SetInputData(cloud)
    probe.SetSourceData(volume)
    bccio.run_algorithm(probe, "cannot probe")
    output = probe.GetOutput()
    name = volume.GetPointData().GetScalars().GetName()
    values = vtk_to_numpy(output.GetPointData().GetArray(name)).astype(float)
    valid = vtk_to_numpy(output.GetPointData().GetArray(probe.GetValidPointMaskArrayName()))
    return np.where(valid.astype(bool), values, np.nan)


def reconstruct(volume, points):
    if vtkbcc.is_bcc(volume):
        return bcc_barycentric(volume, points)
    return cartesian_trilinear(volume, points)


RECONSTRUCTION = {
    "bcc": "barycentric (linear in the Delaunay tetrahedra, vtkBCCImageData.FindTetrahedron)",
    "cc": "trilinear (vtkProbeFilter on the Cartesian grid)",
}


# ----------------------------------------------------------------------------
# Statistics
def statistics(name, volume, errors=None):
    scalars = volume.GetPointData().GetScalars()
    values = vtk_to_numpy(scalars).astype(float)
    row = {
        "volume": name,
        "lattice": ("BCC" if vtkbcc.is_bcc(volume) else "CC"),
        "dims": "x".join(str(n) for n in volume.GetDimensions()),
        "samples": volume.GetNumberOfPoints(),
        "bytes": scalars.GetNumberOfValues() * scalars.GetDataTypeSize(),
        "min": values.min(), "max": values.max(), "mean": values.mean(),
        "rms": None, "maxerr": None, "outside": None,
    }
    if errors is not None:
        inside = errors[np.isfinite(errors)]
        row["rms"] = float(np.sqrt(np.mean(inside ** 2)))
        row["maxerr"] = float(np.max(np.abs(inside)))
        row["outside"] = int(np.count_nonzero(~np.isfinite(errors)))
    return row


def format_table(rows):
    header = ["volume", "lattice", "dims", "samples", "bytes", "min", "max", "mean",
              "RMS error", "max error"]
    lines = [header]
    for r in rows:
        lines.append([r["volume"], r["lattice"], r["dims"], str(r["samples"]), str(r["bytes"]),
                      "%.4g" % r["min"], "%.4g" % r["max"], "%.4g" % r["mean"],
                      "-" if r["rms"] is None else "%.5f" % r["rms"],
                      "-" if r["maxerr"] is None else "%.5f" % r["maxerr"]])
    widths = [max(len(line[c]) for line in lines) for c in range(len(header))]
    text = ["  ".join(cell.ljust(w) for cell, w in zip(line, widths)) for line in lines]
    text.insert(1, "  ".join("-" * w for w in widths))
    markdown = ["| " + " | ".join(line) + " |" for line in lines]
    markdown.insert(1, "|" + "|".join("---" for _ in header) + "|")
    return "\n".join(text), "\n".join(markdown)


# ----------------------------------------------------------------------------
# Figures
def _edges(centres):
    """Cell edges around sorted sample coordinates (for pcolormesh at true positions)."""
    centres = np.asarray(centres, float)
    step = np.diff(centres)
    return np.concatenate([[centres[0] - step[0] / 2], centres[:-1] + step / 2,
                           [centres[-1] + step[-1] / 2]])


def _plane(volume, positions, values, k):
    """x, y coordinates and the (ny, nx) values of storage plane k."""
    nx, ny, _ = volume.GetDimensions()
    ids = k * nx * ny + np.arange(nx * ny)
    xy = positions[ids].reshape(ny, nx, 3)
    return xy[0, :, 0], xy[:, 0, 1], values[ids].reshape(ny, nx), xy[0, 0, 2]


def plot_volume_slice(volume, title, path, unit=""):
    """A z-slice of a volume; for BCC a primary and a secondary plane at true positions."""
    values = vtk_to_numpy(volume.GetPointData().GetScalars()).astype(float)
    if values.ndim > 1:
        values = values[:, 0]
    positions = vtk.vtkPoints()
    if vtkbcc.is_bcc(volume):
        vtkbcc.as_bcc(volume).GetPoints(positions)
    else:
        for n in range(volume.GetNumberOfPoints()):
            positions.InsertNextPoint(volume.GetPoint(n))
    positions = vtk_to_numpy(positions.GetData())
    nz = volume.GetDimensions()[2]
    k = (nz // 2) & ~1  # an even (primary) plane near the middle
    if not vtkbcc.is_bcc(volume):
        x, y, plane, z = _plane(volume, positions, values, k)
        vmin, vmax = plane.min(), plane.max()
        fig, ax = plt.subplots(figsize=(5.6, 4.8), constrained_layout=True)
        mesh = ax.pcolormesh(_edges(x), _edges(y), plane, cmap="viridis", vmin=vmin, vmax=vmax)
        ax.set_title("%s\nplane k = %d (z = %.3f)" % (title, k, z))
        ax.set_xlabel("x" + unit)
        ax.set_ylabel("y" + unit)
        ax.set_aspect("equal")
        fig.colorbar(mesh, ax=ax, label="value")
        fig.savefig(path, dpi=110)
        plt.close(fig)
        return
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.9), constrained_layout=True)
    planes = [_plane(volume, positions, values, k), _plane(volume, positions, values, k + 1)]
    vmin = min(p[2].min() for p in planes)
    vmax = max(p[2].max() for p in planes)
    for ax, (x, y, plane, z), kind, kk in zip(axes, planes, ("primary", "secondary"), (k, k + 1)):
        mesh = ax.pcolormesh(_edges(x), _edges(y), plane, cmap="viridis", vmin=vmin, vmax=vmax)
        ax.set_title("%s plane k = %d (z = %.3f)\nsamples at x = %.3f + i sx" % (
            kind, kk, z, x[0]))
        ax.set_xlabel("x" + unit)
        ax.set_ylabel("y" + unit)
        ax.set_aspect("equal")
    fig.colorbar(mesh, ax=axes[:2], label="value", shrink=0.9)
    # Zoom on the liveliest 6x6 window: the two planes' samples are offset by
    # half a cell in x and y.
    ax = axes[2]
    size = 6
    primary = planes[0][2]
    windows = [(np.ptp(primary[j:j + size, i:i + size]), j, i)
               for j in range(primary.shape[0] - size + 1)
               for i in range(primary.shape[1] - size + 1)]
    _, j0, i0 = max(windows)
    for (x, y, plane, z), marker, kind in zip(planes, ("s", "o"), ("primary", "secondary")):
        gx, gy = np.meshgrid(x[i0:i0 + size], y[j0:j0 + size])
        ax.scatter(gx, gy, c=plane[j0:j0 + size, i0:i0 + size], cmap="viridis", vmin=vmin,
                   vmax=vmax, marker=marker, s=120, edgecolors="k", linewidths=0.8,
                   label="%s plane (z = %.3f)" % (kind, z))
    ax.set_title("zoom: sample positions of both planes\n(colour = value)")
    ax.set_xlabel("x" + unit)
    ax.set_ylabel("y" + unit)
    ax.set_aspect("equal")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=2, fontsize=8)
    fig.suptitle(title, fontsize=13)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_comparison(volumes, margin, path, resolution=220):
    """Marschner-Lobb at z = 0: analytic truth, each reconstruction and its error."""
    t = np.linspace(-1 + margin, 1 - margin, resolution)
    gx, gy = np.meshgrid(t, t)
    points = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)])
    truth = analytic_truth(points).reshape(gx.shape)
    columns = [("analytic truth\n", truth, None)]
    for name, volume in volumes:
        value = reconstruct(volume, points).reshape(gx.shape)
        label = "%s\n%s %s" % (name, "BCC" if vtkbcc.is_bcc(volume) else "CC",
                               "x".join(map(str, volume.GetDimensions())))
        columns.append((label, value, value - truth))
    fig, axes = plt.subplots(2, len(columns), figsize=(4.2 * len(columns), 8.2),
                             constrained_layout=True)
    extent = (t[0], t[-1], t[0], t[-1])
    error_limit = max(np.nanmax(np.abs(err)) for _, _, err in columns[1:])
    for c, (name, value, error) in enumerate(columns):
        image = axes[0, c].imshow(value, origin="lower", extent=extent, cmap="viridis",
                                  vmin=truth.min(), vmax=truth.max())
        axes[0, c].set_title(name)
        if error is None:
            axes[1, c].axis("off")
            axes[1, c].text(0.5, 0.5, "Marschner-Lobb\nf_M = 6, alpha = 0.25\nslice z = 0",
                            ha="center", va="center", fontsize=12, transform=axes[1, c].transAxes)
        else:
            err_image = axes[1, c].imshow(error, origin="lower", extent=extent, cmap="RdBu_r",
                                          vmin=-error_limit, vmax=error_limit)
            rms = np.sqrt(np.nanmean(error ** 2))
            axes[1, c].set_title("error (RMS %.4f, max %.4f)" % (rms, np.nanmax(np.abs(error))))
        for row in (0, 1):
            if row == 0 or error is not None:
                axes[row, c].set_xlabel("x")
                axes[row, c].set_ylabel("y")
    fig.colorbar(image, ax=axes[0, :], label="value", shrink=0.85)
    fig.colorbar(err_image, ax=axes[1, :], label="reconstruction - truth", shrink=0.85)
    fig.suptitle("Marschner-Lobb slice z = 0: CC trilinear vs BCC barycentric", fontsize=14)
    fig.savefig(path, dpi=100)
    plt.close(fig)


# ----------------------------------------------------------------------------
# ----------------------------------------------------------------------------
# Projected tetrahedra
def band_transfer_function(low, high, shade=False):
    """Colour ramp over [low, high]; opacity a band in the middle of it."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty

    span = high - low
    prop = vtkVolumeProperty()
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(low, 0.2, 0.3, 1.0)
    colour.AddRGBPoint(low + 0.5 * span, 0.95, 0.95, 0.9)
    colour.AddRGBPoint(high, 1.0, 0.55, 0.15)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(low, 0.0)
    opacity.AddPoint(low + 0.35 * span, 0.0)
    opacity.AddPoint(low + 0.5 * span, 0.6)
    opacity.AddPoint(low + 0.65 * span, 0.0)
    opacity.AddPoint(high, 0.0)
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(0.1)
    prop.SetShade(shade)
    return prop


def oblique_scene(mapper, volume, prop, size):
    """An offscreen window showing `volume` through `mapper`, orthographic, from the oblique
    view of the demo; returns (window, camera)."""
    from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer, vtkVolume

    mapper.SetInputData(volume)
    actor = vtkVolume()
    actor.SetMapper(mapper)
    actor.SetProperty(prop)
    renderer = vtkRenderer()
    renderer.AddVolume(actor)
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(size, size)
    window.AddRenderer(renderer)
    bounds = mapper.GetBounds()
    centre = [(bounds[2 * a] + bounds[2 * a + 1]) / 2 for a in range(3)]
    radius = 0.5 * math.sqrt(sum((bounds[2 * a + 1] - bounds[2 * a]) ** 2 for a in range(3)))
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(*centre)
    camera.SetPosition(*[c + 3.0 * radius * d for c, d in zip(centre, (0.58, 0.5, 0.64))])
    camera.SetViewUp(0, 0, 1)
    camera.SetParallelProjection(1)
    camera.SetParallelScale(radius)
    renderer.ResetCameraClippingRange()
    return window, camera


def grab_window(window, path=None):
    """The window's image (RGB in [0, 1], rows bottom-up), written to `path` as PNG when given;
    returns (image, the vtkWindowToImageFilter)."""
    from vtkmodules.vtkIOImage import vtkPNGWriter
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter

    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    grab.ShouldRerenderOff()
    grab.Update()
    if path:
        writer = vtkPNGWriter()
        writer.SetFileName(path)
        writer.SetInputConnection(grab.GetOutputPort())
        writer.Write()
    width, height, _ = grab.GetOutput().GetDimensions()
    pixels = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())
    return pixels.reshape(height, width, 3) / 255.0, grab


def psnr_against_ray_caster(window, grab, camera, volume, prop, size):
    """PSNR of the window's image against the CPU ray caster on the same samples (its
    default scheme: barycentric on BCC, trilinear on CC) at a fine step, both at a quarter
    of the pixels (the window is resized for it)."""
    caster = vtkbcc.vtkBCCRayCastMapper()
    caster.SetInputData(volume)
    caster.SetSampleDistance(0.1 * caster.GetEffectiveSampleDistance())
    small = max(32, size // 4)
    reference = vtk_to_numpy(caster.RenderToImage(camera, small, small, prop)
                             .GetPointData().GetScalars()).reshape(small, small, 4)[..., :3]
    window.SetSize(small, small)
    window.Render()
    grab.Modified()
    grab.Update()
    shot = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).reshape(small, small, 3) / 255.0
    mse = float(np.mean((shot - reference) ** 2))
    return 10 * math.log10(1 / mse) if mse > 0 else float("inf")


def render_projected(volume, prop, size, path, repeats=3):
    """Draws `volume` with vtkBCCProjectedTetrahedraMapper (orthographic, oblique);
    returns the statistics row and the image (RGB in [0, 1], rows bottom-up)."""
    mapper = vtkbcc.vtkBCCProjectedTetrahedraMapper()
    window, camera = oblique_scene(mapper, volume, prop, size)
    started = time.perf_counter()
    window.Render()
    first = time.perf_counter() - started
    build = mapper.GetLastStructureBuildTime()
    frames = []
    for _ in range(repeats):
        started = time.perf_counter()
        window.Render()
        frames.append(time.perf_counter() - started)
    image, grab = grab_window(window, path)
    psnr = psnr_against_ray_caster(window, grab, camera, volume, prop, size)
    window.Finalize()
    return {
        "tetrahedra": mapper.GetNumberOfTetrahedra(),
        "visible": mapper.GetNumberOfVisibleTetrahedra(),
        "complexes": mapper.GetNumberOfVisibleComplexes(),
        "memory": mapper.GetStructureMemorySize(),
        "first": first, "build": build, "frame": float(np.median(frames)),
        "psnr": psnr,
    }, image


def render_slicing(volume, prop, size, path, mode, repeats=3):
    """Draws `volume` with vtkBCCTextureSlicingMapper in `mode` ("3D" or "2D") from the
    demo's oblique view; returns the frame time (median), the slice count and the PSNR
    against the CPU ray caster (its default scheme, fine step) at a quarter of the pixels."""
    mapper = vtkbcc.vtkBCCTextureSlicingMapper()
    if mode == "2D":
        mapper.SetModeTo2D()
    window, camera = oblique_scene(mapper, volume, prop, size)
    window.Render()
    frames = []
    for _ in range(repeats):
        started = time.perf_counter()
        window.Render()
        window.WaitForCompletion()
        frames.append(time.perf_counter() - started)
    _, grab = grab_window(window, path)
    psnr = psnr_against_ray_caster(window, grab, camera, volume, prop, size)
    slices = mapper.GetLastSliceCount()
    window.Finalize()
    return {"frame": float(np.median(frames)), "slices": slices, "psnr": psnr}


def slicing_section(pairs, size, out):
    """Texture slicing (3D and 2D) of every (label, stem, volume, range); markdown lines and
    the image names."""
    lines = ["| mapper mode, volume | slices | frame (median of 3) | PSNR vs ray caster |",
             "|---|---|---|---|"]
    names = []
    for label, stem, volume, (low, high) in pairs:
        for mode in ("3D", "2D"):
            name = "slicing_%s_%s.png" % (stem, mode.lower())
            stats = render_slicing(volume, band_transfer_function(low, high), size, out(name), mode)
            names.append(name)
            lines.append("| %s slicing, %s | %d | %.3f s | %.1f dB |" % (
                mode, label, stats["slices"], stats["frame"], stats["psnr"]))
            print("  %s slicing %-18s %4d slices, frame %.3f s, PSNR %.1f dB vs ray caster"
                  % (mode, label, stats["slices"], stats["frame"], stats["psnr"]), flush=True)
    return lines, names


def render_gpu(volume, prop, size, path, scheme=None, repeats=3):
    """Draws `volume` with vtkBCCGPURayCastMapper (`scheme`) or, for scheme None, stock
    vtkGPUVolumeRayCastMapper, orthographic and oblique, at the CC-equivalent sample distance;
    writes the image and returns the median frame seconds."""
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

    if scheme is None:
        mapper = vtkOpenGLGPUVolumeRayCastMapper()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(min(volume.GetSpacing()))
    else:
        mapper = vtkbcc.vtkBCCGPURayCastMapper()  # its automatic step: T / sqrt(2)
        mapper.SetSchemeByName(scheme)
    window, _ = oblique_scene(mapper, volume, prop, size)
    window.Render()
    frames = []
    for _ in range(repeats):
        started = time.perf_counter()
        window.Render()
        window.WaitForCompletion()
        frames.append(time.perf_counter() - started)
    grab_window(window, path)
    window.Finalize()
    return float(np.median(frames))


def gpu_section(pairs, size, out):
    """GPU ray casting of every (label, stem, CC volume, BCC volume, range); markdown lines
    and image names."""
    lines = ["| volume | stock CC frame | BCC barycentric frame (/ CC) | BCC quintic box spline "
             "frame (/ CC) |", "|---|---|---|---|"]
    names = []
    for label, stem, cc, bcc, (low, high) in pairs:
        prop = band_transfer_function(low, high)
        prop.SetInterpolationTypeToLinear()
        times = {}
        for key, volume, scheme in (("cc", cc, None), ("barycentric", bcc, "barycentric"),
                                    ("quintic-box-spline", bcc, "quintic-box-spline")):
            name = "gpu_%s_%s.png" % (stem, key)
            times[key] = render_gpu(volume, prop, size, out(name), scheme)
            names.append(name)
        print("  %-14s stock CC %.3f s, BCC barycentric %.3f s (%.2fx), quintic box spline "
              "%.3f s (%.2fx)" % (label, times["cc"], times["barycentric"],
                                  times["barycentric"] / times["cc"], times["quintic-box-spline"],
                                  times["quintic-box-spline"] / times["cc"]), flush=True)
        lines.append("| %s | %.3f s | %.3f s (%.2f) | %.3f s (%.2f) |" % (
            label, times["cc"], times["barycentric"], times["barycentric"] / times["cc"],
            times["quintic-box-spline"], times["quintic-box-spline"] / times["cc"]))
    return lines, names


def projected_section(pairs, size, out):
    """Renders every (label, stem, volume, transfer-function range); returns markdown
    lines and the image names. BCC and CC volumes of one data set share the range."""
    rows, names = [], []
    for label, stem, volume, (low, high) in pairs:
        stats, _ = render_projected(volume, band_transfer_function(low, high), size,
                                    out("pt_%s.png" % stem))
        names.append("pt_%s.png" % stem)
        rows.append((label, stats))
        print("  %-24s %9d tets, %8d visible, frame %.3f s (first %.3f s, structure %.3f s), "
              "PSNR %.1f dB vs ray caster" % (label, stats["tetrahedra"], stats["visible"],
                                               stats["frame"], stats["first"], stats["build"],
                                               stats["psnr"]), flush=True)
    lines = ["| volume | tetrahedra | visible | visible complexes | structure bytes | "
             "first frame | frame (median of 3) | PSNR vs ray caster |", "|---|---|---|---|---|---|---|---|"]
    for label, r in rows:
        lines.append("| %s | %d | %d (%.1f%%) | %d | %d | %.3f s | %.3f s | %.1f dB |" % (
            label, r["tetrahedra"], r["visible"], 100.0 * r["visible"] / max(1, r["tetrahedra"]),
            r["complexes"], r["memory"], r["first"], r["frame"], r["psnr"]))
    by_label = dict(rows)
    for bcc, cc in (("ML BCC 45x45x90", "ML CC 64^3"), ("Fuel BCC 45x45x90", "Fuel CC 64^3")):
        if bcc in by_label and cc in by_label:
            lines.append("")
            lines.append("%s / %s frame time: %.2f" % (bcc, cc, by_label[bcc]["frame"] / by_label[cc]["frame"]))
    return lines, names


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="demo-output", help="output folder (default ./demo-output)")
    parser.add_argument("--data", default=os.path.join(here, "..", "..", "Testing", "Data"),
                        help="folder holding %s (default: the repository's Testing/Data)" % FUEL)
    parser.add_argument("--points", type=int, default=100000,
                        help="random points for the error statistics (default 100000)")
    parser.add_argument("--seed", type=int, default=2003, help="random seed (default 2003)")
    parser.add_argument("--no-report", action="store_true",
                        help="skip the speed-against-error report of the schemes (f)")
    parser.add_argument("--size", type=int, default=512,
                        help="image size of the projected-tetrahedra renderings (default 512)")
    args = parser.parse_args(argv)
    fuel_path = os.path.join(args.data, FUEL)
    if not os.path.isfile(fuel_path):
        parser.error("cannot find %s (use --data DIR)" % fuel_path)
    os.makedirs(args.out, exist_ok=True)
    started = time.perf_counter()

    def out(name):
        return os.path.join(args.out, name)

    # (a) Marschner-Lobb on CC and BCC
    print("sampling Marschner-Lobb ...", flush=True)
    ml = [
        ("ML CC", "ml_cc_64", marschner_lobb("cc", dims=(64, 64, 64))),
        ("ML BCC equal samples", "ml_bcc_budget", marschner_lobb("bcc", budget=BUDGET)),
        ("ML BCC equal quality", "ml_bcc_45", marschner_lobb("bcc", dims=(45, 45, 90))),
    ]
    # The common domain: inside every lattice's tetrahedra/voxels (a margin of
    # the largest BCC cube edge T keeps clear of the lattices' ragged faces).
    margin = max(vtkbcc.as_bcc(v).GetLatticeSpacing() for _, _, v in ml if vtkbcc.is_bcc(v))
    rng = np.random.default_rng(args.seed)
    points = rng.uniform(-1 + margin, 1 - margin, size=(args.points, 3))
    truth = analytic_truth(points)
    rows = []
    for label, stem, volume in ml:
        print("  %-22s %s: reconstructing at %d points" % (
            label, "x".join(map(str, volume.GetDimensions())), len(points)), flush=True)
        rows.append(statistics(label, volume, reconstruct(volume, points) - truth))
        bccio.write(volume, out(stem + ".vti"))
    bccio.write(ml[2][2], out("ml_bcc_45.sisl"))

    # (b) Fuel resampled to BCC
    print("resampling Fuel to BCC ...", flush=True)
    fuel = bccio.read(fuel_path)
    rows.append(statistics("Fuel CC", fuel))
    fuel_bcc, timings = {}, {}
    for method in ("trilinear", "bspline"):
        fuel_bcc[method], timings[method] = resample_to_bcc(fuel, method)
        label = "Fuel BCC %s" % method
        rows.append(statistics(label, fuel_bcc[method]))
        bccio.write(fuel_bcc[method], out("fuel_bcc_%s.vti" % method))

    # (c) figures
    print("drawing figures ...", flush=True)
    figures = []
    for label, stem, volume in ml:
        plot_volume_slice(volume, "%s (%s)" % (label, "x".join(map(str, volume.GetDimensions()))),
                          out(stem + "_slice.png"))
        figures.append(stem + "_slice.png")
    plot_volume_slice(fuel, "Fuel, Cartesian 64^3", out("fuel_cc_slice.png"), unit=" (voxels)")
    figures.append("fuel_cc_slice.png")
    for method in ("trilinear", "bspline"):
        plot_volume_slice(fuel_bcc[method], "Fuel resampled to BCC 45x45x90 (%s)" % method,
                          out("fuel_bcc_%s_slice.png" % method), unit=" (voxels)")
        figures.append("fuel_bcc_%s_slice.png" % method)
    plot_comparison([(label, volume) for label, _, volume in ml], margin,
                    out("ml_comparison.png"))
    figures.append("ml_comparison.png")

    # (e) projected tetrahedra
    print("rendering with vtkBCCProjectedTetrahedraMapper ...", flush=True)
    pt_lines, pt_figures = projected_section([
        ("ML BCC 45x45x90", "ml_bcc_45", ml[2][2], (0.0, 1.0)),
        ("ML CC 64^3", "ml_cc_64", ml[0][2], (0.0, 1.0)),
        ("Fuel BCC 45x45x90", "fuel_bcc_bspline", fuel_bcc["bspline"], (0.0, 255.0)),
        ("Fuel CC 64^3", "fuel_cc", fuel, (0.0, 255.0))],
        args.size, out)
    figures += pt_figures

    # (e2) texture slicing
    print("rendering with vtkBCCTextureSlicingMapper ...", flush=True)
    slicing_lines, slicing_figures = slicing_section([
        ("ML BCC 45x45x90", "ml_bcc_45", ml[2][2], (0.0, 1.0)),
        ("ML CC 64^3", "ml_cc_64", ml[0][2], (0.0, 1.0))], args.size, out)
    figures += slicing_figures

    # (g) GPU ray casting
    print("rendering with vtkBCCGPURayCastMapper and vtkGPUVolumeRayCastMapper ...", flush=True)
    gpu_lines, gpu_figures = gpu_section([
        ("ML", "ml", ml[0][2], ml[2][2], (0.0, 1.0)),
        ("Fuel", "fuel", fuel, fuel_bcc["bspline"], (0.0, 255.0))], args.size, out)
    figures += gpu_figures

    # (d) report
    text_table, markdown_table = format_table(rows)
    outside = sum(r["outside"] or 0 for r in rows)
    timing_lines = ["| method | median time (3 runs) |", "|---|---|"] + [
        "| %s | %.3f s |" % (m, s) for m, s in timings.items()]
    machine = "%s, %s, %d CPU(s), Python %s" % (platform.node(), platform.machine(),
                                                os.cpu_count() or 0, platform.python_version())
    report = "\n".join([
        "# BCC demo report", "",
        "Volumes, their sizes and value ranges; for the Marschner-Lobb volumes the error "
        "against the analytic field at %d uniform random points in [%.4f, %.4f]^3 "
        "(the common domain; %d points fell outside a reconstruction)." % (
            len(points), -1 + margin, 1 - margin, outside), "",
        "Reconstruction: BCC volumes %s; CC volumes %s." % (RECONSTRUCTION["bcc"],
                                                           RECONSTRUCTION["cc"]), "",
        markdown_table, "",
        "Fuel has no analytic truth: its rows give size and value range only (the cubic "
        "B-spline is interpolating, so it may over- and undershoot the data's range).", "",
        "## Fuel 64^3 -> BCC 45x45x90 resampling time (vtkBCCResampleFromCartesian)", "",
        "\n".join(timing_lines), "",
        "Machine: %s. Times are for context only (shared machine)." % machine, "",
        "## Projected tetrahedra (vtkBCCProjectedTetrahedraMapper, pre-integrated, %dx%d)" % (
            args.size, args.size), "",
        "Orthographic oblique view, a band transfer function; the PSNR compares a %dx%d "
        "rendering with the reference ray caster (barycentric on BCC, trilinear on CC, step "
        "T/20). The full benchmark (stock VTK, the GPU ray caster, thesis Table 7.4): "
        "`python3 -m vtkbcc projected`." % (max(32, args.size // 4), max(32, args.size // 4)), "",
        "\n".join(pt_lines), "",
        "## Texture slicing (vtkBCCTextureSlicingMapper, %dx%d)" % (args.size, args.size), "",
        "The same view and transfer function: 3D view-aligned slices (the inverse shear of "
        "thesis 4.5 on BCC) and 2D slices on the lattice planes. The full benchmark: "
        "`python3 -m vtkbcc slicing`.", "",
        "\n".join(slicing_lines), "",
        "## GPU ray casting (vtkBCCGPURayCastMapper on BCC 45x45x90, stock "
        "vtkGPUVolumeRayCastMapper on CC 64^3, %dx%d)" % (args.size, args.size), "",
        "Same view and transfer function, sample distance h on both (T/sqrt(2) on BCC), median "
        "of 3 frames; images gpu_*.png. Ratios, speed against error and the thesis's Table 7.2: "
        "`python3 -m vtkbcc gpu`.", "",
        "\n".join(gpu_lines), "",
        "## Files", "",
        "\n".join("- %s" % name for name in sorted(os.listdir(args.out))
                  if name.endswith((".vti", ".sisl", ".png"))), "",
    ])
    if not args.no_report:
        report += "\n".join([
            "## Speed against error of every reconstruction scheme", "",
            "See speed-report/report.md (`python3 -m vtkbcc report --quick`), with "
            "speed-report/speed_vs_error.png and speed-report/images.png.", ""])
    with open(out("report.md"), "w", encoding="utf-8") as stream:
        stream.write(report)
    print()
    print(text_table)
    print()
    print("reconstruction: BCC %s;\n                CC %s" % (RECONSTRUCTION["bcc"],
                                                             RECONSTRUCTION["cc"]))
    for method, seconds in timings.items():
        print("Fuel CC -> BCC %-9s %.3f s (median of 3)" % (method, seconds))

    # (f) speed against error of every scheme
    if not args.no_report:
        from vtkbcc.benchmarks import report as bccreport

        print("\nspeed against error of the reconstruction schemes (quick report) ...", flush=True)
        settings = bccreport.Settings.quick_settings(points=args.points, seed=args.seed,
                                                     data_dir=args.data)
        bccreport.run(settings, out("speed-report"),
                      log=lambda text="": print(text, flush=True),
                      command="python3 -m vtkbcc report --quick --points %d --seed %d --data %s"
                              % (args.points, args.seed, args.data))
    print("\nwrote %d figures, the volumes and report.md to %s in %.1f s"
          % (len(figures), args.out, time.perf_counter() - started))
    return 0


if __name__ == "__main__":
    sys.exit(main())
