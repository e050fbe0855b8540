"""pvbatch test of ParaView's geometry representations (Outline, Points, Surface, Wireframe,
Surface With Edges) on BCC data.

Usage: pvbatch TestBCCGeometryRepresentations.py <plugin .so>

ParaView draws these representations from vtkPVGeometryFilter's output, which the pipeline
guard cannot refuse (the filter brings its own executive). For image data the filter takes the
six faces of the index box. A BCC volume reaches it as a vtkBCCImageData (the guard's output
bookkeeping), whose points are the lattice's sample positions (odd planes shifted by half a
spacing in x and y), so the faces' points must be the true positions of the boundary samples
and carry those samples' values. Checked on a BCC Analytic Source (linear field x + 2y + 3z,
so a point's value also tells where its sample is) and on a Calculator downstream of it (a
value filter whose image output the guard turns back into BCC data):
- Points, Surface, Wireframe and Surface With Edges: every point drawn is a sample of the
  lattice (distance below 1e-6 of the spacing), its value is that sample's value, and points
  on the odd planes lie half a spacing off the Cartesian index positions (the representation
  does not read the samples as Cartesian);
- the geometry's bounds are the lattice's bounds (GetBounds of the BCC volume), which extend
  half a spacing beyond the Cartesian index box in x and y.
- Outline: the box of the lattice's bounds (the plugin's vtkBCCOutlineRepresentation; ParaView's
  own would draw the Cartesian index box, half a spacing short in x and y). The Outline's own
  cases are in TestBCCOutlineRepresentation.py.
Needs an X display (run under xvfb-run). Exits non-zero on any failure.
"""
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import Calculator, CreateView, Delete, LoadPlugin, Render, Show
from vtkmodules.util.numpy_support import vtk_to_numpy

PLUGIN = sys.argv[1]
DIMS = [9, 8, 14]
REPRESENTATIONS = ("Points", "Surface", "Wireframe", "Surface With Edges")

failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def lattice_points(image):
    """The sample positions of a BCC volume (design.md's lattice), x fastest."""
    e, o, s = image.GetExtent(), image.GetOrigin(), image.GetSpacing()
    k, j, i = np.meshgrid(np.arange(e[4], e[5] + 1), np.arange(e[2], e[3] + 1),
                          np.arange(e[0], e[1] + 1), indexing="ij")
    p = (k % 2) * 0.5
    return np.column_stack([(o[0] + (i + p) * s[0]).ravel(), (o[1] + (j + p) * s[1]).ravel(),
                            (o[2] + k * s[2]).ravel()])


def rendered_polydata(display):
    data = display.GetClientSideObject().GetActiveRepresentation().GetRenderedDataObject(0)
    while data is not None and data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    return data


LoadPlugin(PLUGIN, remote=False, ns=globals())
source = BCCAnalyticSource(FieldType="Linear")  # noqa: F821 (from the plugin)
source.Dimensions = DIMS
source.ScalarArrayName = "f"
calculator = Calculator(Input=source, Function="2*f", ResultArrayName="g")
view = CreateView("RenderView")
view.ViewSize = [120, 120]

for label, proxy, name, scale in (("BCC Analytic Source", source, "f", 1.0),
                                  ("Calculator on it", calculator, "g", 2.0)):
    proxy.UpdatePipeline()
    volume = servermanager.Fetch(proxy)
    check(volume.IsA("vtkBCCImageData"), "%s: the data is a vtkBCCImageData" % label)
    lattice = lattice_points(volume)
    spacing = np.asarray(volume.GetSpacing())
    samples = vtk_to_numpy(volume.GetPointData().GetArray(name)).astype(float)
    cartesian_box = np.array([[volume.GetOrigin()[a] + volume.GetExtent()[2 * a] * spacing[a],
                               volume.GetOrigin()[a] + volume.GetExtent()[2 * a + 1] * spacing[a]]
                              for a in range(3)]).ravel()
    true_bounds = np.asarray(volume.GetBounds())
    check(abs(true_bounds[1] - cartesian_box[1] - 0.5 * spacing[0]) < 1e-9,
          "%s: the lattice bounds extend half a spacing beyond the index box" % label)
    display = Show(proxy, view)
    for representation in REPRESENTATIONS:
        display.Representation = representation
        Render(view)
        geometry = rendered_polydata(display)
        if geometry is None or geometry.GetNumberOfPoints() == 0:
            check(False, "%s, %s: something is drawn" % (label, representation))
            continue
        x = vtk_to_numpy(geometry.GetPoints().GetData()).astype(float)
        # the nearest sample of each point (a small volume: brute force)
        distance = np.linalg.norm(x[:, None, :] - lattice[None, :, :], axis=2)
        nearest = distance.argmin(axis=1)
        offset = distance[np.arange(len(x)), nearest].max()
        check(offset < 1e-6 * spacing.min(),
              "%s, %s: %d points, each a sample at its lattice position (max offset %.2g)"
              % (label, representation, len(x), offset))
        values = geometry.GetPointData().GetArray(name)
        check(values is not None and np.abs(
            vtk_to_numpy(values).astype(float) - samples[nearest]).max() < 1e-5 * scale,
              "%s, %s: each point carries its sample's value" % (label, representation))
        odd = (np.rint((x[:, 2] - volume.GetOrigin()[2]) / spacing[2]).astype(int) % 2) == 1
        shift = (x[odd, 0] - volume.GetOrigin()[0]) / spacing[0]
        check(odd.any() and np.abs(shift - np.floor(shift) - 0.5).max() < 1e-6,
              "%s, %s: odd-plane points half a spacing off the index grid" % (label,
                                                                              representation))
        check(np.allclose(geometry.GetBounds(), true_bounds, atol=1e-6),
              "%s, %s: bounds are the lattice's %s" % (label, representation,
                                                       np.round(true_bounds, 4).tolist()))
    display.Representation = "Outline"
    Render(view)
    outline = rendered_polydata(display)
    check(np.allclose(outline.GetBounds(), true_bounds, atol=1e-6),
          "%s, Outline: box %s is the lattice's bounds, not the Cartesian index box %s"
          % (label, np.round(outline.GetBounds(), 4).tolist(), np.round(cartesian_box, 4).tolist()))
    Delete(display)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
