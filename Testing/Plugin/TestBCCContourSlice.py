"""pvbatch test of the plugin's "BCC Contour" and "BCC Slice" proxies.

Usage: pvbatch TestBCCContourSlice.py <plugin .so>

Loads the plugin, runs both proxies through paraview.simple on the analytic
source (sphere field on the BCC lattice) and checks that the fetched output
is the one the VTK classes give on the same data (same points, triangles and
values), that the plane proxy drives the slice and that the contour values
and array selection reach the filter. Exits non-zero on any failure.
"""
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import LoadPlugin
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPlane

PLUGIN = sys.argv[1]
failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def same(a, b):
    """Identical points, triangles and point arrays."""
    if a.GetNumberOfPoints() != b.GetNumberOfPoints() or a.GetNumberOfCells() != b.GetNumberOfCells():
        return False
    if a.GetNumberOfPoints() == 0:
        return True
    if not np.array_equal(vtk_to_numpy(a.GetPoints().GetData()), vtk_to_numpy(b.GetPoints().GetData())):
        return False
    if not np.array_equal(vtk_to_numpy(a.GetPolys().GetConnectivityArray()),
                          vtk_to_numpy(b.GetPolys().GetConnectivityArray())):
        return False
    for n in range(a.GetPointData().GetNumberOfArrays()):
        name = a.GetPointData().GetArrayName(n)
        other = b.GetPointData().GetArray(name)
        if other is None or not np.array_equal(vtk_to_numpy(a.GetPointData().GetArray(name)),
                                               vtk_to_numpy(other)):
            return False
    return True


LoadPlugin(PLUGIN, remote=False, ns=globals())
import vtkbcc  # noqa: E402  (the plugin's modules, as ParaView's Python loaded them)

for name in ("BCCContour", "BCCSlice"):
    check(name in globals(), "the plugin defines %s" % name)

source = BCCAnalyticSource()  # noqa: F821
source.FieldType = "Sphere"
source.SphereRadius = 0.5
source.Dimensions = [24, 24, 48]
volume = servermanager.Fetch(source)
check(vtkbcc.vtkBCCImageData.HasLatticeDescription(volume), "the source delivers BCC data")
array = volume.GetPointData().GetScalars().GetName()

contour = BCCContour(Input=source)  # noqa: F821
contour.ContourBy = ["POINTS", array]
contour.Isosurfaces = [0.1, 0.3]
surface = servermanager.Fetch(contour)
reference = vtkbcc.vtkBCCContourFilter()
reference.SetInputData(volume)
reference.SetValue(0, 0.1)
reference.SetValue(1, 0.3)
reference.Update()
check(surface.GetNumberOfCells() > 1000, "BCC Contour gives a surface (%d triangles)" % surface.GetNumberOfCells())
check(same(surface, reference.GetOutput()), "BCC Contour equals vtkBCCContourFilter on the same volume")
check(surface.GetPointData().GetNormals() is not None, "BCC Contour writes normals")
radius = np.linalg.norm(vtk_to_numpy(surface.GetPoints().GetData()), axis=1)
check(np.all(((radius > 0.55) & (radius < 0.65)) | ((radius > 0.75) & (radius < 0.85))),
      "the iso-surfaces are the spheres |x| = 0.6 and 0.8")
contour.VertexScheme = "Quintic Box Spline"
roots = servermanager.Fetch(contour)
reference.SetScheme(vtkbcc.vtkBCCInterpolatorFactory.QUINTIC_BOX_SPLINE)
reference.Update()
check(same(roots, reference.GetOutput()),
      "BCC Contour with a vertex scheme equals the VTK class with it")
check(roots.GetNumberOfCells() == surface.GetNumberOfCells(),
      "the vertex scheme keeps the triangles")
contour.VertexScheme = "Barycentric"
contour.VertexPlacement = "Cubic Hermite"
hermite = servermanager.Fetch(contour)
reference.SetScheme(vtkbcc.vtkBCCInterpolatorFactory.BARYCENTRIC)
reference.SetVertexPlacement(vtkbcc.vtkBCCContourFilter.CUBIC_HERMITE)
reference.Update()
check(same(hermite, reference.GetOutput()),
      "BCC Contour with Vertex Placement Cubic Hermite equals the VTK class with it")
check(not same(hermite, surface), "the Hermite placement moves the vertices")
hermite_radius = np.linalg.norm(vtk_to_numpy(hermite.GetPoints().GetData()), axis=1)
check(np.all(((hermite_radius > 0.55) & (hermite_radius < 0.65)) |
             ((hermite_radius > 0.75) & (hermite_radius < 0.85))),
      "the Hermite iso-surfaces are the same spheres")

cut = BCCSlice(Input=source)  # noqa: F821
cut.SliceType = "Plane"
cut.SliceType.Origin = [0.1, -0.05, 0.2]
cut.SliceType.Normal = [0.2, 0.4, 0.9]
slice_output = servermanager.Fetch(cut)
plane = vtkPlane()
plane.SetOrigin(0.1, -0.05, 0.2)
plane.SetNormal(0.2, 0.4, 0.9)
reference = vtkbcc.vtkBCCSliceFilter()
reference.SetInputData(volume)
reference.SetPlane(plane)
reference.Update()
check(slice_output.GetNumberOfCells() > 500, "BCC Slice gives a cut (%d triangles)" % slice_output.GetNumberOfCells())
check(same(slice_output, reference.GetOutput()), "BCC Slice equals vtkBCCSliceFilter with the same plane")
x = vtk_to_numpy(slice_output.GetPoints().GetData()).astype(np.float64)
distance = (x - (0.1, -0.05, 0.2)) @ (np.array([0.2, 0.4, 0.9]) / np.linalg.norm([0.2, 0.4, 0.9]))
check(np.abs(distance).max() < 1e-5, "the slice's points lie on the plane")
cut.Scheme = "Quintic Box Spline"
resampled = servermanager.Fetch(cut)
reference.SetScheme(vtkbcc.vtkBCCInterpolatorFactory.QUINTIC_BOX_SPLINE)
reference.Update()
check(same(resampled, reference.GetOutput()), "BCC Slice with a scheme equals the VTK class with it")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
