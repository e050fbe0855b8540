"""Frame time of ParaView's "BCC Volume" (GPU ray casting) against ParaView's own
"Volume" on the Cartesian original, on a real-sized volume (pvbatch).

    xvfb-run -a pvbatch Examples/Python/paraview_frame_time.py [volume.nhdr] [BCCVolume.so]

The Cartesian volume (default: the MNI152 brain, 197x233x189, from
../shared/data/volumes when present) is resampled to the equivalent BCC lattice
(BCC Resample From Cartesian, cubic B-spline, T = sqrt(2) h: 0.707x the
samples) and both are shown in one 512x512 view, one at a time, with the same
colour map, opacity function and camera. Frames alternate between the two
representations over several azimuths; the medians and their ratio are
printed, and the ratio is what to read (the machine is shared). Screenshots of
both (and their PSNR) go to $BCC_OUT (default: the temporary directory).
"""
import math
import os
import statistics
import sys
import tempfile
import time

import numpy as np

from paraview.simple import (ColorBy, CreateView, Delete, GetColorTransferFunction,
                             GetOpacityTransferFunction, Hide, LoadPlugin, OpenDataFile, Render,
                             SaveScreenshot, Show)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_VOLUME = os.path.join(HERE, "..", "..", "..", "shared", "data", "volumes",
                              "mni152_t1_197x233x189_uint8.nhdr")
DEFAULT_PLUGIN = "/usr/local/lib/paraview-5.11/plugins/BCCVolume/BCCVolume.so"
VIEWS = 6
ROUNDS = 3
OUT_DIR = os.environ.get("BCC_OUT", tempfile.gettempdir())


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars())
    return pixels.reshape(height, width, -1)[..., :3]


def main(volume_path, plugin):
    if not os.path.exists(volume_path):
        print("skipped: %s is absent" % volume_path)
        return 0
    LoadPlugin(plugin, remote=False, ns=globals())
    cartesian = OpenDataFile(volume_path)
    cartesian.UpdatePipeline()
    print("resampling %s to BCC ..." % os.path.basename(volume_path), flush=True)
    bcc = ResampleToBCC(Input=cartesian)  # noqa: F821 (from the plugin)
    bcc.Method = "Cubic B-Spline"
    bcc.UpdatePipeline()
    array = cartesian.PointData.keys()[0]
    view = CreateView("RenderView")
    view.ViewSize = [512, 512]
    view.OrientationAxesVisibility = 0
    shown = {}
    for label, source, representation in (("Volume (CC)", cartesian, "Volume"),
                                          ("BCC Volume (GPU)", bcc, "BCC Volume")):
        rep = Show(source, view)
        rep.Representation = representation
        ColorBy(rep, ("POINTS", array))
        Hide(source, view)
        shown[label] = (source, rep)
    lut = GetColorTransferFunction(array)
    lut.ApplyPreset("Grayscale", True)
    lut.RescaleTransferFunction(0.0, 255.0)
    GetOpacityTransferFunction(array).Points = [0, 0, 0.5, 0, 60, 0, 0.5, 0, 120, 0.3, 0.5, 0,
                                                255, 0.8, 0.5, 0]
    times = {label: [] for label in shown}
    for label, (source, rep) in shown.items():  # first frames (uploads) not timed
        Show(source, view)
        view.ResetCamera()
        Render(view)
        Hide(source, view)
    camera = view.GetActiveCamera()
    for r in range(ROUNDS):
        for v in range(VIEWS):
            camera.Azimuth(360.0 / VIEWS)
            for label, (source, rep) in shown.items():
                Show(source, view)
                Render(view)  # the visibility change itself
                start = time.perf_counter()
                Render(view)
                view.StillRender()
                times[label].append((time.perf_counter() - start) / 2.0)
                Hide(source, view)
        print("round %d/%d done" % (r + 1, ROUNDS), flush=True)
    images = {}
    for label, (source, rep) in shown.items():
        Show(source, view)
        name = os.path.join(OUT_DIR, "paraview_%s.png" % ("cc" if "CC" in label else "bcc_gpu"))
        SaveScreenshot(name, view, ImageResolution=[512, 512])
        images[label] = read_png(name)
        Hide(source, view)
        print("screenshot %s" % name)
    a, b = images.values()
    mse = float(np.mean((a.astype(float) - b.astype(float)) ** 2))
    print("PSNR BCC Volume (GPU) against Volume (CC): %.1f dB, max |dRGB| %d"
          % (10.0 * math.log10(255.0 ** 2 / mse) if mse > 0 else float("inf"),
             int(np.abs(a.astype(int) - b.astype(int)).max())))
    medians = {label: statistics.median(t) for label, t in times.items()}
    for label, m in medians.items():
        print("%-18s median frame %.1f ms" % (label, 1000.0 * m))
    ratio = medians["BCC Volume (GPU)"] / medians["Volume (CC)"]
    print("ratio BCC Volume (GPU) / Volume (CC): %.2f" % ratio)
    Delete(view)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else DEFAULT_VOLUME,
                  sys.argv[2] if len(sys.argv) > 2 else DEFAULT_PLUGIN))
