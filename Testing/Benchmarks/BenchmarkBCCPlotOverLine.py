"""BCC Plot Over Line against ParaView's Plot Over Line, in pvbatch.

Reads a Cartesian volume (default: the MNI152 T1 template of the shared
data), converts it with Resample To BCC (vtkBCCResampleFromCartesian,
defaults), and times, side by side on the same machine:
- stock Plot Over Line on the Cartesian original, uniform sampling and the
  default cell-boundary sampling;
- BCC Plot Over Line (barycentric) on the BCC volume,
along the bounds' diagonal with Resolution 1000 (Plot Over Line's default).
both for a new filter's first update and for updates after moving the line
(median of the repetitions; each is a pvbatch UpdatePipeline). Prints a
table with the time ratios against the stock uniform sampling and the
RMS difference of the BCC values from the stock Cartesian ones at the same
points, and writes a PNG bar chart when matplotlib is available.

Usage: pvbatch BenchmarkBCCPlotOverLine.py <BCCVolume plugin> [volume] [repetitions] [png]"""
import statistics
import sys
import time

import numpy as np
from paraview import servermanager
from paraview.simple import LoadPlugin, PlotOverLine
from vtkmodules.util.numpy_support import vtk_to_numpy

PLUGIN = sys.argv[1]
VOLUME = sys.argv[2] if len(sys.argv) > 2 else \
    "/work/shared/data/volumes/mni152_t1_197x233x189_uint8.nhdr"
REPETITIONS = int(sys.argv[3]) if len(sys.argv) > 3 else 5
PNG = sys.argv[4] if len(sys.argv) > 4 else "BenchmarkBCCPlotOverLine.png"

LoadPlugin(PLUGIN, remote=False, ns=globals())
cc = BCCCheckedImageReader(FileName=VOLUME)
cc.UpdatePipeline()
bcc = ResampleToBCC(Input=cc)
bcc.UpdatePipeline()
bounds = cc.GetDataInformation().GetBounds()
p1, p2 = [bounds[0], bounds[2], bounds[4]], [bounds[1], bounds[3], bounds[5]]


def first(make):
    """Seconds of a new filter's first update (the volume up to date)."""
    proxy = make()
    start = time.perf_counter()
    proxy.UpdatePipeline()
    return time.perf_counter() - start, proxy


def moved(proxy):
    """Median seconds of an update after moving the line's end point."""
    times = []
    for r in range(REPETITIONS):
        proxy.Point2 = [p2[0] - 0.5 * (r % 2 + 1), p2[1], p2[2]]
        start = time.perf_counter()
        proxy.UpdatePipeline()
        times.append(time.perf_counter() - start)
    proxy.Point2 = p2
    proxy.UpdatePipeline()
    return statistics.median(times)


MAKERS = [
    ("Plot Over Line (CC, uniform)",
     lambda: PlotOverLine(Input=cc, Point1=p1, Point2=p2, SamplingPattern="Sample Uniformly",
                          Resolution=1000)),
    ("Plot Over Line (CC, cell boundaries)",
     lambda: PlotOverLine(Input=cc, Point1=p1, Point2=p2)),
    ("BCC Plot Over Line (BCC, barycentric)",
     lambda: BCCPlotOverLine(Input=bcc, Point1=p1, Point2=p2, Resolution=1000)),
]
rows, proxies = [], []
for label, make in MAKERS:
    seconds, proxy = first(make)
    rows.append((label, seconds, moved(proxy)))
    proxies.append(proxy)
uniform, ours = proxies[0], proxies[2]

reference = servermanager.Fetch(uniform)
mine = servermanager.Fetch(ours)
name = mine.GetPointData().GetScalars().GetName()
ref_values = vtk_to_numpy(reference.GetPointData().GetArray(name)).astype(np.float64)
ref_mask = vtk_to_numpy(reference.GetPointData().GetArray("vtkValidPointMask")) == 1
values = vtk_to_numpy(mine.GetPointData().GetArray(name)).astype(np.float64)
mask = vtk_to_numpy(mine.GetPointData().GetArray("vtkValidPointMask")) == 1
both = ref_mask & mask
rms = float(np.sqrt(np.mean((values[both] - ref_values[both]) ** 2)))

print("volume: %s (%s samples Cartesian, %s BCC); line: bounds diagonal, 1001 points; "
      "moved: median of %d" % (VOLUME, cc.GetDataInformation().GetNumberOfPoints(),
                               bcc.GetDataInformation().GetNumberOfPoints(), REPETITIONS))
print("%-40s %14s %8s %14s %8s" % ("operation", "first [ms]", "ratio", "moved [ms]", "ratio"))
for label, once, again in rows:
    print("%-40s %14.2f %8.2f %14.2f %8.2f" % (label, 1e3 * once, once / rows[0][1],
                                               1e3 * again, again / rows[0][2]))
print("RMS of BCC Plot Over Line - stock Plot Over Line (CC, uniform) at the same %d points: "
      "%.3f" % (int(both.sum()), rms))
# The yardstick of the measurement protocol: the BCC samples themselves
# against the Cartesian data probed (trilinear) at their positions.
at_samples = servermanager.Fetch(BCCProbe(Input=bcc, Source=cc, Scheme="CC Trilinear"))
cc_at_samples = vtk_to_numpy(at_samples.GetPointData().GetArray(name)).astype(np.float64)
samples = vtk_to_numpy(servermanager.Fetch(bcc).GetPointData().GetArray(name)).astype(np.float64)
rms_samples = float(np.sqrt(np.mean((samples - cc_at_samples) ** 2)))
print("RMS of the BCC samples - the Cartesian data at their positions: %.3f" % rms_samples)
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 3))
    y = np.arange(len(rows))
    ax.barh(y - 0.2, [1e3 * r[1] for r in rows], height=0.4, label="first update")
    ax.barh(y + 0.2, [1e3 * r[2] for r in rows], height=0.4, label="line moved")
    ax.set_yticks(y, [r[0] for r in rows])
    ax.set_xlabel("time [ms]")
    ax.legend()
    ax.set_title("Plot Over Line, %s" % VOLUME.rsplit("/", 1)[-1])
    fig.tight_layout()
    fig.savefig(PNG)
    print("wrote %s" % PNG)
except ImportError:
    pass
