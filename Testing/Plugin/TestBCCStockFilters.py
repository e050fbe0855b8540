"""Stock ParaView filters on BCC data in pvbatch, with the BCCVolume plugin's
pipeline guard: every filter of the Common and Alphabetical menus that would
read the image indices as Cartesian positions is refused with one error that
names the BCC menu item to use instead (and its VTK class); the others give
BCC-correct output (asserted) and keep the lattice description only where
the output is the lattice. Also BCC Extract Subset and BCC Plot Over Line.

Usage: pvbatch TestBCCStockFilters.py <BCCVolume plugin>"""
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import (Calculator, CellSize, Clip, Contour, ExtractSubset, ExtractSurface,
                             Glyph, Gradient, Histogram, IntegrateVariables, LoadPlugin,
                             PassArrays, PlotOverLine, ProbeLocation, PythonCalculator,
                             ResampleToImage, Slice, Threshold, WarpByScalar)
# Wrap vtkPythonCalculator before its first object reaches Python (the test
# observes its errors), or the wrappers would type it as its superclass.
from paraview.modules.vtkPVVTKExtensionsFiltersPython import vtkPythonCalculator  # noqa: F401
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING

PLUGIN = sys.argv[1]
LATTICE_ARRAY = "BCCLattice"
REFUSAL = "would treat the samples of a BCC lattice as Cartesian"

failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


class ErrorCatcher:
    def __init__(self, algorithm):
        self.messages = []
        algorithm.AddObserver("ErrorEvent", self.catch)

    @calldata_type(VTK_STRING)
    def catch(self, caller, event, message):
        self.messages.append(message)


def has_description(data):
    return data.GetFieldData() is not None and data.GetFieldData().GetArray(LATTICE_ARRAY) \
        is not None


def bcc_positions(image):
    e, o, s = image.GetExtent(), image.GetOrigin(), image.GetSpacing()
    k, j, i = np.meshgrid(np.arange(e[4], e[5] + 1), np.arange(e[2], e[3] + 1),
                          np.arange(e[0], e[1] + 1), indexing="ij")
    p = (k & 1) * 0.5
    return np.stack([o[0] + (i + p) * s[0], o[1] + (j + p) * s[1], o[2] + k * s[2]],
                    axis=-1).reshape(-1, 3)


def points(data):
    return vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)


def on_lattice(xyz, lattice, tolerance=1e-6):
    nearest = np.min(np.linalg.norm(xyz[:, None, :] - lattice[None, :, :], axis=2), axis=1)
    return float(np.max(nearest)) if len(nearest) else 0.0


LoadPlugin(PLUGIN, remote=False, ns=globals())

# A linear field f = x + y + z on a true BCC lattice, and the same volume as a
# plain vtkImageData carrying the description (what a stock filter's
# ShallowCopy makes), through Pass Arrays.
source = BCCAnalyticSource(FieldType="Linear", Dimensions=[7, 7, 14], OutputScalarType="Double")
source.UpdatePipeline()
volume = servermanager.Fetch(source)
name = volume.GetPointData().GetScalars().GetName()
lattice = bcc_positions(volume)
values = vtk_to_numpy(volume.GetPointData().GetScalars()).astype(np.float64)
check(np.allclose(values, lattice.sum(axis=1), atol=1e-6), "the test volume is f = x + y + z")
plain = PassArrays(Input=source)

# ---------------------------------------------------------------------------
# Refused, with the menu item and the VTK class of the replacement.
REFUSED = [
    ("Slice", lambda i: Slice(Input=i), '"BCC Slice"', "vtkBCCSliceFilter"),
    ("Clip (plane)", lambda i: Clip(Input=i), '"BCC Clip"', "vtkBCCClipFilter"),
    ("Clip (scalar)", lambda i: Clip(Input=i, ClipType="Scalar", Scalars=["POINTS", name],
                                     Value=0.3), '"BCC Clip"', "vtkBCCClipFilter"),
    ("Contour", lambda i: Contour(Input=i, ContourBy=["POINTS", name], Isosurfaces=[0.3]),
     '"BCC Contour"', "vtkBCCContourFilter"),
    ("Extract Subset", lambda i: ExtractSubset(Input=i, SampleRateI=2, SampleRateJ=2,
                                               SampleRateK=2),
     '"BCC Extract Subset"', "vtkBCCExtractVOI"),
    ("Plot Over Line", lambda i: PlotOverLine(Input=i), '"BCC Plot Over Line"',
     "vtkBCCProbeLineFilter"),
    ("Resample To Image", lambda i: ResampleToImage(Input=i), '"Resample BCC To Cartesian"',
     "vtkBCCResampleToCartesian"),
    ("Gradient", lambda i: Gradient(Input=i), '"BCC Gradient"', "vtkBCCGradientFilter"),
    ("Cell Size", lambda i: CellSize(Input=i), '"BCC To Tetrahedra"',
     "vtkBCCImageDataToUnstructuredGrid"),
    ("Extract Surface", lambda i: ExtractSurface(Input=i), '"BCC To Tetrahedra"',
     "vtkBCCImageDataToUnstructuredGrid"),
    ("Warp By Scalar", lambda i: WarpByScalar(Input=i, Scalars=["POINTS", name]),
     '"BCC To Tetrahedra"', "vtkBCCImageDataToUnstructuredGrid"),
    ("Python Calculator (gradient)",
     lambda i: PythonCalculator(Input=i, Expression="gradient(%s)" % name, ArrayName="g"),
     '"BCC Gradient"', "vtkBCCGradientFilter"),
]
for label, make, item, vtk_class in REFUSED:
    for tag, upstream in (("BCC", source), ("plain BCC", plain)):
        proxy = make(upstream)
        errors = ErrorCatcher(proxy.GetClientSideObject())
        proxy.UpdatePipeline()
        output = servermanager.Fetch(proxy)
        proxy.UpdatePipeline()
        n = output.GetNumberOfPoints() if hasattr(output, "GetNumberOfPoints") else 0
        check(n == 0, "%s on %s data: empty output" % (label, tag))
        check(len(errors.messages) == 1 and REFUSAL in errors.messages[0]
              and item in errors.messages[0] and vtk_class in errors.messages[0],
              "%s on %s data: one error naming %s (%s)" % (label, tag, item, vtk_class))
        if len(errors.messages) != 1 or item not in "".join(errors.messages):
            print("       got: %r" % errors.messages)

# ---------------------------------------------------------------------------
# BCC-correct, asserted.

# Threshold: tetrahedra of the lattice; not a lattice itself.
out = servermanager.Fetch(Threshold(Input=source, Scalars=["POINTS", name],
                                    LowerThreshold=-0.5, UpperThreshold=1.5))
check(out.GetNumberOfCells() > 0 and on_lattice(points(out), lattice) < 1e-6,
      "Threshold: every output point is a BCC sample")
check(not has_description(out), "Threshold: its vtkUnstructuredGrid carries no description")

# Probe Location: the tetrahedral (barycentric) interpolant, exact for f.
for tag, upstream in (("BCC", source), ("plain BCC", plain)):
    probe = ProbeLocation(Input=upstream, ProbeType="Fixed Radius Point Source")
    probe.ProbeType.Center = [0.123, -0.311, 0.417]
    out = servermanager.Fetch(probe)
    value = out.GetPointData().GetArray(name).GetValue(0) if out.GetNumberOfPoints() else None
    # (at the probe point as stored: the point source makes float points)
    check(value is not None and abs(value - sum(out.GetPoint(0))) < 1e-12,
          "Probe Location on %s data: exact for a linear field (%r)" % (tag, value))

# Integrate Variables: over the Delaunay tetrahedra (BCC To Tetrahedra).
tets = BCCToTetrahedra(Input=source)
ours = servermanager.Fetch(IntegrateVariables(Input=source))
ref = servermanager.Fetch(IntegrateVariables(Input=tets))
vol, vol_ref = (d.GetCellData().GetArray("Volume").GetValue(0) for d in (ours, ref))
f_int, f_ref = (d.GetPointData().GetArray(name).GetValue(0) for d in (ours, ref))
check(abs(vol - vol_ref) < 1e-12 * vol_ref and abs(f_int - f_ref) < 1e-12 * vol_ref,
      "Integrate Variables: volume %.6f and integral equal those of BCC To Tetrahedra" % vol)

# Histogram: of the sample values.
out = servermanager.Fetch(Histogram(Input=source, SelectInputArray=["POINTS", name],
                                    BinCount=9))
counts = vtk_to_numpy(out.GetColumnByName("bin_values"))
expected, _ = np.histogram(values, bins=9, range=(values.min(), values.max()))
check(np.array_equal(counts, expected), "Histogram: the counts of the sample values")

# Calculator and Python Calculator: values at the same samples, still BCC;
# coordinates are the BCC positions.
for tag, upstream in (("BCC", source), ("plain BCC", plain)):
    out = servermanager.Fetch(Calculator(Input=upstream, Function="2*%s" % name,
                                         ResultArrayName="twice"))
    check(has_description(out) and np.array_equal(
        vtk_to_numpy(out.GetPointData().GetArray("twice")), 2 * values),
        "Calculator on %s data: 2 f at the samples, still BCC" % tag)
    out = servermanager.Fetch(PythonCalculator(Input=upstream, Expression="2*%s" % name,
                                               ArrayName="twice"))
    check(has_description(out) and np.allclose(
        vtk_to_numpy(out.GetPointData().GetArray("twice")), 2 * values, atol=0),
        "Python Calculator on %s data: 2 f at the samples, still BCC" % tag)
out = servermanager.Fetch(Calculator(Input=source, Function="coordsX", ResultArrayName="x"))
check(np.allclose(vtk_to_numpy(out.GetPointData().GetArray("x")), lattice[:, 0], atol=1e-12),
      "Calculator: coordsX is the BCC x of each sample")

# Glyph: at the samples.
glyph = Glyph(Input=source, GlyphType="2D Glyph", GlyphMode="Every Nth Point", Stride=1,
              ScaleArray=["POINTS", "No scale array"], OrientationArray=["POINTS",
                                                                         "No orientation array"])
glyph.GlyphType.GlyphType = "Vertex"
out = servermanager.Fetch(glyph)
check(out.GetNumberOfPoints() == len(lattice) and on_lattice(points(out), lattice) < 1e-6,
      "Glyph: one glyph at every BCC sample (%d)" % out.GetNumberOfPoints())
check(not has_description(out), "Glyph: its polydata carries no description")

# ---------------------------------------------------------------------------
# The replacements.
subset = BCCExtractSubset(Input=source, SampleRate=[2, 2, 2])
out = servermanager.Fetch(subset)
sub = bcc_positions(out)
check(out.GetNumberOfPoints() > 0 and has_description(out)
      and on_lattice(sub, lattice) < 1e-12
      and np.allclose(vtk_to_numpy(out.GetPointData().GetScalars()), sub.sum(axis=1),
                      atol=1e-6),
      "BCC Extract Subset (2, 2, 2): a BCC lattice of input samples with their values")
bad = BCCExtractSubset(Input=source, SampleRate=[2, 2, 1])
errors = ErrorCatcher(bad.GetClientSideObject())
out = servermanager.Fetch(bad)
check(out.GetNumberOfPoints() == 0 and any("do not keep a BCC lattice" in m
                                           for m in errors.messages),
      "BCC Extract Subset (2, 2, 1): refused with the reason")

line = BCCPlotOverLine(Input=source, Point1=[-0.8, -0.7, -0.9], Point2=[0.9, 0.6, 0.8],
                       Resolution=50)
out = servermanager.Fetch(line)
xyz = points(out)
mask = vtk_to_numpy(out.GetPointData().GetArray("vtkValidPointMask")) == 1
f = vtk_to_numpy(out.GetPointData().GetArray(name))
check(out.GetNumberOfPoints() == 51 and mask.all()
      and np.max(np.abs(f - xyz.sum(axis=1))) < 1e-12
      and out.GetPointData().GetArray("arc_length") is not None,
      "BCC Plot Over Line: 51 points, exact for a linear field, with arc_length")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
