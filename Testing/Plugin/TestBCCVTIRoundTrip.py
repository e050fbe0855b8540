"""pvbatch test: a BCC .vti opened with ParaView's default reader is BCC, and
"Resample BCC To Cartesian" restores the Cartesian grid a BCC volume came from.

Usage: pvbatch TestBCCVTIRoundTrip.py <plugin .so> <Testing/Temporary>

- A Cartesian volume (smooth analytic field, odd sizes, non-unit spacing and a
  non-zero origin) is resampled by "Resample To BCC" and written with VTK's
  XML writer; opened with OpenDataFile's pick and with ParaView's own
  XMLImageDataReader, the Information panel's data (vtkPVDataInformation) reports the BCC bounds
  (odd planes shifted by half a sample), the tetrahedra as cells and the
  class vtkBCCImageData; a BCC filter accepts it and the "BCC Volume"
  representation renders it as BCC.
- "Resample BCC To Cartesian" with its default Size Mode gives exactly the
  original dimensions, spacing and origin, also when it is created right after
  the reader (before the reader executed).
- A Cartesian .vti keeps its bounds, voxels and class.
Exits non-zero on any failure.
"""
import math
import os
import sys

from paraview import servermanager
from paraview.simple import (LoadPlugin, OpenDataFile, Render, Show, GetActiveViewOrCreate,
                             ColorBy, Delete)
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

PLUGIN, TEMP_DIR = sys.argv[1:3]
failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def close(a, b, tol=1e-12):
    return len(a) == len(b) and all(abs(x - y) <= tol * max(1.0, abs(x), abs(y))
                                    for x, y in zip(a, b))


LoadPlugin(PLUGIN, remote=False, ns=globals())

# The Cartesian original.
DIMS, SPACING, ORIGIN = (23, 19, 17), (0.5, 0.7, 0.9), (1.0, -2.0, 3.0)
image = vtkImageData()
image.SetDimensions(DIMS)
image.SetSpacing(SPACING)
image.SetOrigin(ORIGIN)
values = vtkFloatArray()
values.SetName("f")
values.SetNumberOfTuples(image.GetNumberOfPoints())
for n in range(image.GetNumberOfPoints()):
    x, y, z = image.GetPoint(n)
    values.SetValue(n, math.sin(0.3 * x) * math.cos(0.2 * y) + 0.05 * z * z)
image.GetPointData().SetScalars(values)
cc_path = os.path.join(TEMP_DIR, "TestBCCVTIRoundTrip_cc.vti")
bcc_path = os.path.join(TEMP_DIR, "TestBCCVTIRoundTrip_bcc.vti")
writer = vtkXMLImageDataWriter()
writer.SetInputData(image)
writer.SetFileName(cc_path)
writer.Write()

# Resample To BCC in ParaView; the BCC volume is written with VTK's XML writer.
cc = XMLImageDataReader(FileName=cc_path)  # noqa: F821
to_bcc = ResampleToBCC(Input=cc)  # noqa: F821 -- defined by LoadPlugin
to_bcc.UpdatePipeline()
bcc_data = to_bcc.GetClientSideObject().GetOutputDataObject(0)
check(bcc_data.GetClassName() == "vtkBCCImageData", "Resample To BCC makes a vtkBCCImageData")
check(bcc_data.GetFieldData().GetArray("BCCCartesianGrid") is not None,
      "the BCC volume records its Cartesian grid (BCCCartesianGrid)")
bcc_bounds = list(bcc_data.GetBounds())
bcc_cells = bcc_data.GetNumberOfCells()
bcc_points = bcc_data.GetNumberOfPoints()
bcc_dims = bcc_data.GetDimensions()
writer.SetInputData(bcc_data)
writer.SetFileName(bcc_path)
writer.Write()

# The BCC .vti through ParaView's default reader.
nx, ny, nz = bcc_dims
o, s = bcc_data.GetOrigin(), bcc_data.GetSpacing()
expected = [o[0], o[0] + (nx - 0.5) * s[0], o[1], o[1] + (ny - 0.5) * s[1],
            o[2], o[2] + (nz - 1) * s[2]]
check(close(bcc_bounds, expected), "vtkBCCImageData bounds include the half-shifted odd planes")


def check_bcc_reader(reader, label):
    """The Information panel's data of a reader of the BCC .vti is BCC."""
    reader.UpdatePipeline()
    info = reader.GetDataInformation()
    check(close(list(info.GetBounds()), bcc_bounds),
          "%s: Information panel bounds are the BCC bounds: %s vs %s"
          % (label, list(info.GetBounds()), bcc_bounds))
    check(info.GetNumberOfPoints() == bcc_points and info.GetNumberOfCells() == bcc_cells,
          "%s: Information panel: %d points, %d cells (tetrahedra: %d)"
          % (label, info.GetNumberOfPoints(), info.GetNumberOfCells(), bcc_cells))
    output = reader.GetClientSideObject().GetOutputDataObject(0)
    check(output.GetClassName() == "vtkBCCImageData" and list(output.GetBounds()) == bcc_bounds,
          "%s: the reader's output in the pipeline is a vtkBCCImageData (%s)"
          % (label, output.GetClassName()))


default = OpenDataFile(bcc_path)
check_bcc_reader(default, "OpenDataFile's pick (%s)" % default.GetXMLName())
reader = XMLImageDataReader(FileName=bcc_path)  # noqa: F821 -- ParaView's own reader
check_bcc_reader(reader, "XMLImageDataReader")

# A BCC filter accepts it.
tets = BCCToTetrahedra(Input=reader)  # noqa: F821
tets.UpdatePipeline()
check(tets.GetDataInformation().GetNumberOfCells() == bcc_cells,
      "BCC To Tetrahedra on the reader: %d tetrahedra" % tets.GetDataInformation().GetNumberOfCells())

# The "BCC Volume" representation sees BCC.
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [64, 64]
rep = Show(reader, view)
rep.Representation = "BCC Volume"
ColorBy(rep, ("POINTS", "f"))
Render(view)
rep.UpdatePropertyInformation()
check(rep.GetPropertyValue("RenderingBCC") == 1, "the BCC Volume representation renders BCC")
Delete(rep)
Delete(view)
del rep, view

# Round trip: the default "Resample BCC To Cartesian" restores the grid.
back = ResampleBCCToCartesian(Input=reader)  # noqa: F821
back.UpdatePipeline()
result = back.GetClientSideObject().GetOutputDataObject(0)
check(result.GetDimensions() == DIMS and result.GetSpacing() == SPACING
      and result.GetOrigin() == ORIGIN,
      "round trip: %s %s %s" % (result.GetDimensions(), result.GetSpacing(), result.GetOrigin()))
check(result.GetFieldData().GetArray("BCCCartesianGrid") is None
      and result.GetFieldData().GetArray("BCCLattice") is None,
      "the Cartesian result carries no BCC description")
back_info = back.GetDataInformation()
check(back_info.GetNumberOfPoints() == DIMS[0] * DIMS[1] * DIMS[2]
      and close(list(back_info.GetBounds()),
                [ORIGIN[a // 2] + (a % 2) * (DIMS[a // 2] - 1) * SPACING[a // 2]
                 for a in range(6)]),
      "round trip in the Information panel: %s" % list(back_info.GetBounds()))
# Barycentric interpolation errs by about (h^2/8) |f''| inside; the outermost
# planes, beyond the BCC samples' hull, take the nearest sample's value
# (finite, within the field's change over one BCC spacing).
inner = outer = 0.0
for n in range(result.GetNumberOfPoints()):
    i, j, k = n % DIMS[0], (n // DIMS[0]) % DIMS[1], n // (DIMS[0] * DIMS[1])
    difference = abs(result.GetPointData().GetScalars().GetValue(n) - values.GetValue(n))
    if 0 < i < DIMS[0] - 1 and 0 < j < DIMS[1] - 1 and 0 < k < DIMS[2] - 1:
        inner = max(inner, difference)
    else:
        outer = max(outer, difference)
check(inner < 0.05 and outer < 1.0 and math.isfinite(outer),
      "round-trip values: max error %.3g inside, %.3g on the outermost planes (range %.3g)"
      % (inner, outer, values.GetRange()[1] - values.GetRange()[0]))

# Created before the reader executed: the information pass brings it up to date.
fresh = XMLImageDataReader(FileName=bcc_path)  # noqa: F821
fresh_back = ResampleBCCToCartesian(Input=fresh)  # noqa: F821
whole = fresh_back.GetClientSideObject().GetOutputInformation(0).Get(
    vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT())
check(list(whole) == [0, DIMS[0] - 1, 0, DIMS[1] - 1, 0, DIMS[2] - 1],
      "round trip created on an unexecuted reader announces the original extent %s" % list(whole))
fresh_back.UpdatePipeline()
check(fresh_back.GetClientSideObject().GetOutputDataObject(0).GetDimensions() == DIMS,
      "and delivers it")
fresh_back.SizeMode = "Spacing Factor"
fresh_back.UpdatePipeline()
old = fresh_back.GetClientSideObject().GetOutputDataObject(0)
check(old.GetDimensions() != DIMS, "Size Mode Spacing Factor keeps today's grid %s"
      % (old.GetDimensions(),))

# A Cartesian .vti is unchanged.
cc2 = XMLImageDataReader(FileName=cc_path)  # noqa: F821
cc2.UpdatePipeline()
cc_info = cc2.GetDataInformation()
check(close(list(cc_info.GetBounds()), list(image.GetBounds()))
      and cc_info.GetNumberOfCells() == image.GetNumberOfCells()
      and cc_info.DataInformation.GetDataClassName() == "vtkImageData",
      "a Cartesian .vti keeps its bounds, %d voxels and class %s"
      % (cc_info.GetNumberOfCells(), cc_info.DataInformation.GetDataClassName()))
check(cc2.GetClientSideObject().GetOutputDataObject(0).GetClassName() == "vtkImageData",
      "the Cartesian reader's output stays a vtkImageData")

# The same reader object reading BCC, then Cartesian, then BCC again.
reader.FileName = cc_path
reader.UpdatePipeline()
check(reader.GetDataInformation().DataInformation.GetDataClassName() == "vtkImageData"
      and reader.GetDataInformation().GetNumberOfCells() == image.GetNumberOfCells(),
      "a reader switched to a Cartesian file delivers Cartesian data")
reader.FileName = bcc_path
reader.UpdatePipeline()
check(close(list(reader.GetDataInformation().GetBounds()), bcc_bounds),
      "and BCC again when switched back")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
