"""Texture slicing (vtkBCCTextureSlicingMapper) on BCC and CC: frame time and image error.

A benchmark script, not a test (the vtkbcc.benchmarks harness was not on main when the mapper
was written; this script reuses vtkbcc.projected_benchmark's volumes, cameras, frame timing
and ground truth instead). Per volume (Fuel and Neghip: CC 64^3 and resampled to BCC
45x45x90; Marschner-Lobb sampled on both) and view, every method is rendered alternately,
frame by frame, and the median frame time (Render() + glFinish) and the PSNR against the ground
truth of vtkbcc.projected_benchmark.render_truth are printed:

- slicing 3D on BCC per scheme, 3D on CC, 2D (slices on the planes, multi-texture blending at
  half the plane spacing, pre-integrated slabs) on BCC and CC, shaded 3D on BCC and CC;
- vtkGPUVolumeRayCastMapper on CC and vtkBCCGPURayCastMapper on BCC, at the same sample
  distance as the 3D slices (the equivalent CC spacing h = T / sqrt(2));
and the ratios the issue names (BCC 3D sheared / CC 3D, BCC 3D / GPU ray cast CC, BCC 2D / CC
2D). The dense transfer function of projected_benchmark (every sample visible) is used.

    BCC_DATA_DIR=Testing/Data xvfb-run -a /usr/bin/python3 Examples/Python/benchmark_texture_slicing.py \
        [--size 512] [--repeats 5] [--quick]

Prints its expected duration first and progress per volume. Needs an X display.
"""
import argparse
import os
import statistics
import sys
import time

import numpy as np

import vtkbcc
from vtkbcc import projected_benchmark as pb
from vtkbcc.report import psnr


def slicing(volume, lattice, tf, size, mode="3d", scheme=None, blend=False, preint=False,
            shade=False, spacing=None):
    mapper = vtkbcc.vtkBCCTextureSlicingMapper()
    mapper.SetInputData(volume.bcc if lattice == "bcc" else volume.cc)
    if mode == "2d":
        mapper.SetModeTo2D()
        if blend:
            mapper.MultiTextureBlendingOn()
    if scheme:
        mapper.SetSchemeByName(scheme)
    if preint:
        mapper.SetClassificationToPreIntegration()
    if spacing:
        mapper.SetSliceSpacing(spacing)
    return pb.Scene("slicing", mapper, tf.volume_property(shade), volume, size)


def gpu(volume, lattice, tf, size, shade=False):
    if lattice == "cc":
        from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
        mapper = vtkOpenGLGPUVolumeRayCastMapper()
        mapper.SetInputData(volume.cc)
        mapper.AutoAdjustSampleDistancesOff()
        mapper.SetSampleDistance(volume.h)
    else:
        mapper = vtkbcc.vtkBCCGPURayCastMapper()
        mapper.SetInputData(volume.bcc)
    return pb.Scene("gpu", mapper, tf.volume_property(shade), volume, size)


def methods(volume, tf, size):
    h = volume.h
    rows = [
        ("BCC 3D alternative-sheared-trilinear", lambda: slicing(volume, "bcc", tf, size)),
        ("BCC 3D nearest", lambda: slicing(volume, "bcc", tf, size, scheme="nearest")),
        ("BCC 3D barycentric", lambda: slicing(volume, "bcc", tf, size, scheme="barycentric")),
        ("BCC 3D trilinear-2", lambda: slicing(volume, "bcc", tf, size, scheme="trilinear-2")),
        ("BCC 3D cosine-bspline", lambda: slicing(volume, "bcc", tf, size, scheme="cosine-bspline")),
        ("CC 3D trilinear", lambda: slicing(volume, "cc", tf, size)),
        ("BCC 2D", lambda: slicing(volume, "bcc", tf, size, mode="2d")),
        ("CC 2D", lambda: slicing(volume, "cc", tf, size, mode="2d")),
        ("BCC 2D multi-texture (h/2)", lambda: slicing(volume, "bcc", tf, size, mode="2d", blend=True,
                                                      spacing=h / 2)),
        ("CC 2D multi-texture (h/2)", lambda: slicing(volume, "cc", tf, size, mode="2d", blend=True,
                                                     spacing=h / 2)),
        ("BCC 2D pre-integrated", lambda: slicing(volume, "bcc", tf, size, mode="2d", preint=True)),
        ("CC 2D pre-integrated", lambda: slicing(volume, "cc", tf, size, mode="2d", preint=True)),
        ("BCC 3D shaded", lambda: slicing(volume, "bcc", tf, size, shade=True)),
        ("CC 3D shaded", lambda: slicing(volume, "cc", tf, size, shade=True)),
        ("vtkGPUVolumeRayCastMapper CC", lambda: gpu(volume, "cc", tf, size)),
        ("vtkBCCGPURayCastMapper BCC", lambda: gpu(volume, "bcc", tf, size)),
    ]
    return rows


RATIOS = [
    ("BCC 3D sheared / CC 3D slicing (target <= 1.0; thesis 2.5)",
     "BCC 3D alternative-sheared-trilinear", "CC 3D trilinear"),
    ("BCC 3D sheared slicing / vtkGPUVolumeRayCastMapper CC (target <= 1.0)",
     "BCC 3D alternative-sheared-trilinear", "vtkGPUVolumeRayCastMapper CC"),
    ("CC 3D slicing / vtkGPUVolumeRayCastMapper CC", "CC 3D trilinear",
     "vtkGPUVolumeRayCastMapper CC"),
    ("BCC 2D / CC 2D slicing (target <= 0.8; thesis 1.39)", "BCC 2D", "CC 2D"),
    ("BCC 2D multi-texture / CC 2D multi-texture (thesis 0.97)", "BCC 2D multi-texture (h/2)",
     "CC 2D multi-texture (h/2)"),
    ("BCC 2D pre-integrated / CC (thesis 1.14)", "BCC 2D pre-integrated", "CC 2D pre-integrated"),
    ("BCC 3D shaded / CC 3D shaded (thesis 1.58)", "BCC 3D shaded", "CC 3D shaded"),
]


def plot(table, path):
    """Frame time against image error: one point per method and volume (mean over the views)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    volumes = sorted({v for v, _, _ in table})
    labels = [l for l in dict.fromkeys(l for _, _, l in table) if "shaded" not in l]
    figure, axes = plt.subplots(1, len(volumes), figsize=(6 * len(volumes), 5.5), squeeze=False)
    markers = "osD^v<>ph*XP+x12"
    for axis, volume in zip(axes[0], volumes):
        for n, label in enumerate(labels):
            rows = [table[k] for k in table if k[0] == volume and k[2] == label]
            ms = statistics.mean(r[0] for r in rows)
            db = statistics.mean(r[1] for r in rows)
            colour = "tab:blue" if label.startswith("BCC") else (
                "tab:orange" if label.startswith("CC") else "tab:green")
            axis.scatter(ms, db, marker=markers[n % len(markers)], color=colour, label=label)
        axis.set_title(volume)
        axis.set_xlabel("median frame time (ms)")
        axis.set_ylabel("PSNR against the truth (dB)")
        axis.grid(alpha=0.3)
    axes[0][-1].legend(fontsize=7, loc="best")
    figure.tight_layout()
    figure.savefig(path, dpi=90)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--views", default="oblique,near-axis,near-diagonal")
    parser.add_argument("--volumes", default="fuel,neghip,marschner-lobb")
    parser.add_argument("--quick", action="store_true", help="256 pixels, 2 repeats, one view")
    parser.add_argument("--plot", default=None,
                        help="write the speed-against-error plot (PNG) here")
    args = parser.parse_args(argv)
    if args.quick:
        args.size, args.repeats, args.views = 256, 2, "oblique"
    views = args.views.split(",")
    data_dir = os.environ.get("BCC_DATA_DIR")
    keys = [k for k in args.volumes.split(",") if k == "marschner-lobb" or data_dir]
    settings = pb.Settings(size=args.size, data_dir=data_dir)
    count = len(keys) * 16 * len(views) * (args.repeats + 1)
    print("texture-slicing benchmark: %d volumes x 16 methods x %d views x %d frames at %d^2; "
          "expect about %d s on 2 llvmpipe cores" % (len(keys), len(views), args.repeats + 1,
                                                      args.size, count * 0.25 * (args.size / 512) ** 2
                                                      + 20 * len(keys) * len(views)), flush=True)
    keeper = pb.display_keeper()
    start = time.perf_counter()
    table = {}
    try:
        for key in keys:
            volume = pb.load_volume(key, settings)
            tf = volume.tfs["dense"]
            rows = methods(volume, tf, args.size)
            scenes = [make() for _, make in rows]
            print("%s: %d methods, BCC %s / CC %s" % (volume.label, len(rows), volume.bcc.GetDimensions(),
                                                     volume.cc.GetDimensions()), flush=True)
            pb.measure_scenes(scenes, views, args.repeats)
            for view in views:
                truth = pb.render_truth(volume, tf, settings, view)
                for (label, _), scene in zip(rows, scenes):
                    table[(volume.label, view, label)] = (
                        1000 * scene.median(view), psnr(scene.images[view], truth), scene.errors)
            for scene in scenes:
                scene.close()
            print("  done after %.0f s" % (time.perf_counter() - start), flush=True)
    finally:
        keeper.Finalize()
    labels = [label for label, _ in methods(volume, tf, 8)]
    print("\n| volume | view | method | ms (median) | PSNR dB |\n|---|---|---|---|---|")
    for (vol, view, label), (ms, db, errors) in table.items():
        note = " (%s)" % "; ".join(errors) if errors else ""
        # The truth is unshaded: no PSNR for the shaded rows.
        shown = "-" if "shaded" in label else "%.1f" % db
        print("| %s | %s | %s%s | %.1f | %s |" % (vol, view, label, note, ms, shown))
    print("\n| ratio (median over volumes and views of the per-view ratio) | value |\n|---|---|")
    for text, a, b in RATIOS:
        values = [table[(v, w, a)][0] / table[(v, w, b)][0] for (v, w, l) in table if l == a]
        print("| %s | %.2f |" % (text, statistics.median(values)))
    if args.plot:
        plot(table, args.plot)
        print("\nplot: %s" % args.plot)
    print("\n(%d methods; total %.0f s)" % (len(labels), time.perf_counter() - start))
    return 0


if __name__ == "__main__":
    sys.exit(main())
