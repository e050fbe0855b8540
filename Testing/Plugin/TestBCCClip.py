"""pvbatch test of the "BCC Clip" proxy of the BCCVolume plugin.

Usage: pvbatch TestBCCClip.py <plugin .so>

Checks, through paraview.simple: the proxy exists with ParaView's Clip properties
(Clip Type Plane / Scalar, Scalars, Value, Invert on by default), the plane starts
where ParaView's Clip puts it, the output is tetrahedra, and its kept volume and
integrated scalars (Integrate Variables) equal those of the stock pipeline
"BCC To Tetrahedra" -> Clip with the same plane or value, on both sides. Nothing is
rendered. Prints "all checks passed" at the end; exits non-zero on a failure.
"""
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import Clip, IntegrateVariables, LoadPlugin
from vtkmodules.util.numpy_support import vtk_to_numpy

PLUGIN = sys.argv[1]
failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def integrals(proxy, name):
    data = servermanager.Fetch(IntegrateVariables(Input=proxy))
    if data.GetNumberOfPoints() == 0:
        return 0.0, 0.0
    return (data.GetCellData().GetArray("Volume").GetValue(0),
            data.GetPointData().GetArray(name).GetValue(0))


def close(a, b, scale):
    return abs(a - b) <= 1e-12 * scale


LoadPlugin(PLUGIN, remote=False, ns=globals())
source = BCCAnalyticSource(Dimensions=[9, 10, 17], OutputScalarType="Double")  # noqa: F821
image = servermanager.Fetch(source)
name = image.GetPointData().GetScalars().GetName()
tetrahedra = BCCToTetrahedra(Input=source)  # noqa: F821
whole, _ = integrals(tetrahedra, name)

clip = BCCClip(Input=source)  # noqa: F821
check(clip.ClipType.GetXMLName() == "Plane", "Clip Type is Plane by default")
check(clip.Invert == 1, "Invert is on by default, as in ParaView's Clip")
stock = Clip(Input=source)
check(np.allclose(clip.ClipType.Origin, stock.ClipType.Origin),
      "the plane starts where ParaView's Clip puts it (the middle of the input's bounds)")
clip.ClipType.Origin = [0.1, -0.2, 0.05]
clip.ClipType.Normal = [0.3, -0.5, 0.8]
stock.Input = tetrahedra
stock.ClipType = "Plane"
stock.ClipType.Origin = [0.1, -0.2, 0.05]
stock.ClipType.Normal = [0.3, -0.5, 0.8]
for invert in (1, 0):
    clip.Invert = invert
    stock.Invert = invert
    out = servermanager.Fetch(clip)
    types = set(vtk_to_numpy(out.GetDistinctCellTypesArray()))
    check(out.GetNumberOfCells() > 0 and types == {10}, "plane clip outputs tetrahedra (Invert %d)" % invert)
    ours, reference = integrals(clip, name), integrals(stock, name)
    check(close(ours[0], reference[0], whole) and close(ours[1], reference[1], whole),
          "plane clip (Invert %d): volume and integral %s equal the stock pipeline's %s"
          % (invert, ours, reference))

clip.ClipType = "Scalar"
clip.Scalars = ["POINTS", name]
clip.Value = 0.4
stock.ClipType = "Scalar"
stock.Scalars = ["POINTS", name]
stock.Value = 0.4
volumes = []
for invert in (1, 0):
    clip.Invert = invert
    stock.Invert = invert
    ours, reference = integrals(clip, name), integrals(stock, name)
    volumes.append(ours[0])
    check(ours[0] > 0 and close(ours[0], reference[0], whole) and close(ours[1], reference[1], whole),
          "scalar clip (Invert %d): volume and integral %s equal the stock pipeline's %s"
          % (invert, ours, reference))
check(close(sum(volumes), whole, whole), "the two sides of the scalar clip make the whole volume")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
