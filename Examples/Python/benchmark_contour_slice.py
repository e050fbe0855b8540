"""BCC Contour and BCC Slice against ParaView's Contour and Slice on the Cartesian original.

For each volume the Cartesian (CC) original is resampled to the equivalent BCC lattice
(vtkBCCResampleFromCartesian, T = sqrt(2) h: 0.707 times the samples, trilinear) and
- Contour: vtkBCCContourFilter on the BCC volume against vtkContourFilter (synchronized
  templates on image data: what ParaView's Contour runs) and vtkFlyingEdges3D on the CC
  original, normals and scalars on; the surface areas are compared to vtkContourFilter's, with,
  for scale, the area of marching tetrahedra on the CC samples themselves (vtkDataSetTriangleFilter
  then vtkContourFilter: the same samples, another interpolant);
- Slice: vtkBCCSliceFilter against vtkCutter (ParaView's Slice on image data) with the
  same oblique plane through the centre.
Times are medians of several runs on this machine, the BCC filters on vtkBCCSMPTools
threads (--threads; the stock filters run on VTK's SMP backend, Sequential in Debian's VTK, so
--threads 1 compares one thread with one thread). "area %" is the BCC output's area against the
stock one's; "CC tets %" the same for marching tetrahedra on the CC samples.

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \
        Examples/Python/benchmark_contour_slice.py [--threads N] [--repeat R] VOLUME:ISO ...
"""
import argparse
import statistics
import sys
import time

import vtkmodules.all as vtk
import vtkbcc
import vtkbcc.io


def median_time(algorithm, repeat):
    times = []
    for _ in range(repeat):
        algorithm.Modified()
        start = time.perf_counter()
        algorithm.Update()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def area(polydata):
    triangles = vtk.vtkTriangleFilter()
    triangles.SetInputData(polydata)
    mass = vtk.vtkMassProperties()
    mass.SetInputConnection(triangles.GetOutputPort())
    mass.Update()
    return mass.GetSurfaceArea()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("volumes", nargs="+", help="PATH:ISO (a Cartesian volume and an iso value)")
    parser.add_argument("--threads", type=int, default=0)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args(argv)
    vtkbcc.vtkBCCSMPTools.SetNumberOfThreads(args.threads)
    print("BCC threads: %d (%s); VTK SMP backend: %s"
          % (vtkbcc.vtkBCCSMPTools.GetEstimatedNumberOfThreads(), vtkbcc.vtkBCCSMPTools.GetBackend(),
             vtk.vtkSMPTools.GetBackend()))
    rows = []
    for spec in args.volumes:
        path, iso = spec.rsplit(":", 1)
        iso = float(iso)
        cc = vtkbcc.io.read(path)
        resample = vtkbcc.vtkBCCResampleFromCartesian()
        resample.SetInputData(cc)
        resample.Update()
        bcc = resample.GetOutput()
        name = path.rsplit("/", 1)[-1].split(".")[0]

        ccContour = vtk.vtkContourFilter()
        ccContour.SetInputData(cc)
        ccContour.SetValue(0, iso)
        ccContour.ComputeNormalsOn()
        ccContour.ComputeScalarsOn()
        flying = vtk.vtkFlyingEdges3D()
        flying.SetInputData(cc)
        flying.SetValue(0, iso)
        flying.ComputeNormalsOn()
        flying.ComputeScalarsOn()
        bccContour = vtkbcc.vtkBCCContourFilter()
        bccContour.SetInputData(bcc)
        bccContour.SetValue(0, iso)
        t_cc = median_time(ccContour, args.repeat)
        t_fe = median_time(flying, args.repeat)
        t_bcc = median_time(bccContour, args.repeat)
        a_cc = area(ccContour.GetOutput())
        a_bcc = area(bccContour.GetOutput())
        tetrahedra = vtk.vtkDataSetTriangleFilter()
        tetrahedra.SetInputData(cc)
        ccTets = vtk.vtkContourFilter()
        ccTets.SetInputConnection(tetrahedra.GetOutputPort())
        ccTets.SetValue(0, iso)
        ccTets.Update()
        a_tets = area(ccTets.GetOutput())
        rows.append(("contour", name, cc.GetNumberOfPoints(), bcc.GetNumberOfPoints(), t_cc, t_fe, t_bcc,
                     ccContour.GetOutput().GetNumberOfCells(), bccContour.GetOutput().GetNumberOfCells(),
                     100.0 * (a_bcc - a_cc) / a_cc, 100.0 * (a_tets - a_cc) / a_cc))

        centre = cc.GetCenter()
        plane = vtk.vtkPlane()
        plane.SetOrigin(centre)
        plane.SetNormal(0.3, 0.5, 0.81)
        cutter = vtk.vtkCutter()
        cutter.SetInputData(cc)
        cutter.SetCutFunction(plane)
        bccSlice = vtkbcc.vtkBCCSliceFilter()
        bccSlice.SetInputData(bcc)
        bccSlice.SetPlane(plane)
        t_cut = median_time(cutter, args.repeat)
        t_slice = median_time(bccSlice, args.repeat)
        a_cut = area(cutter.GetOutput())
        a_slice = area(bccSlice.GetOutput())
        rows.append(("slice", name, cc.GetNumberOfPoints(), bcc.GetNumberOfPoints(), t_cut, float("nan"),
                     t_slice, cutter.GetOutput().GetNumberOfCells(), bccSlice.GetOutput().GetNumberOfCells(),
                     100.0 * (a_slice - a_cut) / a_cut, float("nan")))

    print("%-8s %-32s %10s %10s %9s %9s %9s %8s %8s %10s %10s %9s %11s"
          % ("op", "volume", "CC samples", "BCC samp.", "stock s", "FE3D s", "BCC s", "BCC/stk", "BCC/FE",
             "stock tri", "BCC tri", "area %", "CC tets %"))
    for op, name, ncc, nbcc, t_stock, t_fe, t_bcc, tri_cc, tri_bcc, darea, dtets in rows:
        print("%-8s %-32s %10d %10d %9.4f %9.4f %9.4f %8.2f %8.2f %10d %10d %+9.3f %+11.3f"
              % (op, name, ncc, nbcc, t_stock, t_fe, t_bcc, t_bcc / t_stock, t_bcc / t_fe, tri_cc, tri_bcc,
                 darea, dtets))
    return 0


if __name__ == "__main__":
    sys.exit(main())
