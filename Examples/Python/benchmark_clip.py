#!/usr/bin/env python3
"""BCC Clip against ParaView's Clip on the Cartesian original.

Reads a Cartesian volume (Fuel 64^3 of Testing/Data by default; the issue's figure is
on the MNI152 brain of the shared data, given with --data as below), resamples
it to the BCC lattice of equivalent density (vtkBCCResampleFromCartesian, spacing
factor sqrt(2), trilinear), and times, side by side in one run, for each plane and
scalar value:
  - BCC: vtkBCCClipFilter on the BCC volume (tetrahedra),
  - CC:  vtkTableBasedClipDataSet (what ParaView's Clip runs) on the Cartesian volume,
medians of --repeat runs. Prints a table of times, output cells and output sizes
(GetActualMemorySize) and the time ratio BCC / CC. Run with /usr/bin/python3 and the
build's dist-packages on PYTHONPATH:

  PYTHONPATH=<build>/lib/python3.11/dist-packages /usr/bin/python3 \
      Examples/Python/benchmark_clip.py --data /work/shared/data/volumes/mni152_t1_197x233x189_uint8.nhdr

A benchmark, not a test: the numbers depend on the machine and its load.
"""
import argparse
import os
import platform
import statistics
import time

import vtkbcc  # import first: fixes the Python types of the suite's objects
from vtkbcc import io as bccio
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkFiltersGeneral import vtkTableBasedClipDataSet

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DATA = os.path.join(HERE, "..", "..", "Testing", "Data", "fuel_64x64x64_uint8.nhdr")


def median_time(algorithm, repeat):
    algorithm.Update()  # warm-up
    times = []
    for _ in range(repeat):
        algorithm.Modified()
        start = time.perf_counter()
        algorithm.Update()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--data", default=DEFAULT_DATA, help="Cartesian volume (default: Fuel 64^3)")
    parser.add_argument("--repeat", type=int, default=5, help="repetitions per case")
    parser.add_argument("--threads", type=int, default=0, help="vtkBCCSMPTools threads (0: all)")
    args = parser.parse_args()
    vtkbcc.vtkBCCSMPTools.SetNumberOfThreads(args.threads)

    cc = bccio.read(args.data)
    resample = vtkbcc.vtkBCCResampleFromCartesian()
    resample.SetInputData(cc)
    resample.Update()
    bcc = resample.GetOutput()
    name = cc.GetPointData().GetScalars().GetName()
    lo, hi = cc.GetPointData().GetScalars().GetRange()
    centre = cc.GetCenter()
    print("%s: CC %s (%d samples), BCC %s (%d samples); %s, %d cores, %s threads"
          % (os.path.basename(args.data), cc.GetDimensions(), cc.GetNumberOfPoints(),
             bcc.GetDimensions(), bcc.GetNumberOfPoints(), platform.node(), os.cpu_count(),
             vtkbcc.vtkBCCSMPTools.GetEstimatedNumberOfThreads()))

    # (label, plane normal or None for scalars, scalar value, Invert)
    cases = [("plane x, centre", (1.0, 0.0, 0.0), None, True),
             ("plane oblique, centre", (0.3, -0.5, 0.8), None, True),
             ("plane z, centre, Invert off", (0.0, 0.0, 1.0), None, False),
             ("scalar %.4g" % (0.5 * (lo + hi)), None, 0.5 * (lo + hi), True)]
    rows = []
    for label, normal, value, invert in cases:
        bcc_clip = vtkbcc.vtkBCCClipFilter()
        bcc_clip.SetInputData(bcc)
        cc_clip = vtkTableBasedClipDataSet()
        cc_clip.SetInputData(cc)
        bcc_clip.SetInsideOut(invert)
        cc_clip.SetInsideOut(invert)
        if normal is not None:
            plane = vtkPlane()
            plane.SetOrigin(centre)
            plane.SetNormal(normal)
            bcc_clip.SetClipFunction(plane)
            cc_clip.SetClipFunction(plane)
        else:
            bcc_clip.SetValue(value)
            cc_clip.SetValue(value)
            cc_clip.SetInputArrayToProcess(0, 0, 0, 0, name)
        t_bcc = median_time(bcc_clip, args.repeat)
        t_cc = median_time(cc_clip, args.repeat)
        rows.append((label, t_bcc, bcc_clip.GetOutput().GetNumberOfCells(),
                     bcc_clip.GetOutput().GetActualMemorySize() / 1024.0, t_cc,
                     cc_clip.GetOutput().GetNumberOfCells(),
                     cc_clip.GetOutput().GetActualMemorySize() / 1024.0, t_bcc / t_cc))

    print()
    print("| case | BCC Clip (s) | BCC cells | BCC output (MiB) | ParaView Clip on CC (s) | CC cells"
          " | CC output (MiB) | time BCC / CC |")
    print("|---|---|---|---|---|---|---|---|")
    for label, t_bcc, n_bcc, m_bcc, t_cc, n_cc, m_cc, ratio in rows:
        print("| %s | %.3f | %d | %.0f | %.3f | %d | %.0f | %.2f |"
              % (label, t_bcc, n_bcc, m_bcc, t_cc, n_cc, m_cc, ratio))


if __name__ == "__main__":
    main()
