"""pvbatch test: ParaView's "Outline" representation of BCC data draws the lattice's bounds.

Usage: pvbatch TestBCCOutlineRepresentation.py <plugin .so> <Testing/Temporary>

The plugin redefines ParaView's OutlineRepresentation proxy on vtkBCCOutlineRepresentation.
On a BCC volume its box must be the lattice's bounds (design.md: sample (i, j, k) at
o + ((i + p/2) sx, (j + p/2) sy, k sz), p = k mod 2 on the absolute k), which reach half a
spacing beyond the Cartesian index box (origin + spacing * extent) in x and y, not that box.
Checked on:
- a BCC Analytic Source (even sizes and odd sizes, non-zero origin, scaled spacing), a
  Calculator downstream of it, BCC Extract Subset with a VOI starting on an odd (secondary)
  plane and with a single plane, and a BCC .vti opened with ParaView's own XML reader;
- for each: the Outline geometry's bounds equal the lattice bounds computed here from the
  formula (and GetBounds of the fetched vtkBCCImageData), the box has 8 points and 12 edges,
  the Information panel (GetDataInformation) reports the same bounds, and the view's bounds of
  the Outline and of the "BCC Volume" representation (the box ParaView frames and draws around
  a volume in interaction) are the lattice bounds too;
- Cartesian image data (Wavelet) and poly data (Sphere) keep ParaView's own outline (their
  bounds), and switching Outline -> Surface -> Outline on BCC data keeps both right;
- multiblock data (Group Datasets of a BCC source, a BCC Extract Subset and a Wavelet): one
  box per block, each BCC block's the lattice bounds of its own extent, the Wavelet's its
  bounds.
Needs an X display (run under xvfb-run). Exits non-zero on any failure.
"""
import os
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import (Calculator, CreateView, Delete, GroupDatasets, LoadPlugin, Render,
                             Show, Sphere, Wavelet, XMLImageDataReader)
from vtkmodules.vtkIOXML import vtkXMLImageDataWriter

PLUGIN, TEMP_DIR = sys.argv[1:3]
failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def lattice_bounds(image):
    """Bounds of a BCC volume's samples from design.md's lattice formula."""
    e, o, s = image.GetExtent(), image.GetOrigin(), image.GetSpacing()
    k = np.arange(e[4], e[5] + 1)
    shift = 0.5 * (k % 2)
    bounds = []
    for a in range(2):
        index = np.arange(e[2 * a], e[2 * a + 1] + 1)
        x = o[a] + (index[:, None] + shift[None, :]) * s[a]
        bounds += [x.min(), x.max()]
    return np.array(bounds + [o[2] + e[4] * s[2], o[2] + e[5] * s[2]])


def cartesian_box(image):
    e, o, s = image.GetExtent(), image.GetOrigin(), image.GetSpacing()
    return np.array([o[a // 2] + e[a] * s[a // 2] for a in range(6)])


def rendered_polydata(display):
    data = display.GetClientSideObject().GetActiveRepresentation().GetRenderedDataObject(0)
    while data is not None and data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    return data


def view_bounds(view, display):
    return np.array(view.GetClientSideObject().ComputeVisibleBounds(
        display.GetClientSideObject()))


def check_outline(label, view, display, expected):
    # the outline's points are float32: a tolerance of 1e-6 of the box's size
    tolerance = 1e-6 * max(1.0, float(np.abs(expected).max()))
    display.Representation = "Outline"
    Render(view)
    outline = rendered_polydata(display)
    if outline is None or outline.GetNumberOfPoints() == 0:
        check(False, "%s: the Outline draws something" % label)
        return
    check(np.allclose(outline.GetBounds(), expected, rtol=0, atol=tolerance),
          "%s: Outline box %s = expected %s" % (label, np.round(outline.GetBounds(), 4).tolist(),
                                                np.round(expected, 4).tolist()))
    check(outline.GetNumberOfPoints() == 8 and outline.GetNumberOfLines() == 12,
          "%s: the Outline is a box (%d points, %d lines)"
          % (label, outline.GetNumberOfPoints(), outline.GetNumberOfLines()))
    check(np.allclose(view_bounds(view, display), expected, rtol=0, atol=tolerance),
          "%s: the view's bounds of the Outline are the same box" % label)


LoadPlugin(PLUGIN, remote=False, ns=globals())
view = CreateView("RenderView")
view.ViewSize = [96, 96]

even = BCCAnalyticSource(FieldType="Linear")  # noqa: F821 (from the plugin)
even.Dimensions = [8, 6, 10]
even.ScalarArrayName = "f"
odd = BCCAnalyticSource(FieldType="Linear")  # noqa: F821
odd.Dimensions = [7, 9, 11]
odd.ScalarArrayName = "f"
calculator = Calculator(Input=odd, Function="2*f", ResultArrayName="g")
subset = BCCExtractSubset(Input=odd, VOI=[1, 5, 2, 6, 3, 9])  # noqa: F821 (k starts odd)
plane = BCCExtractSubset(Input=odd, VOI=[0, 6, 0, 8, 5, 5])  # noqa: F821 (one odd plane)

# A BCC .vti (non-unit origin and spacing) opened with ParaView's own XML reader.
odd.UpdatePipeline()
written = servermanager.Fetch(odd)
written.SetOrigin(1.5, -2.0, 0.25)
written.SetSpacing(0.4, 0.4, 0.2)
vti = os.path.join(TEMP_DIR, "TestBCCOutlineRepresentation.vti")
writer = vtkXMLImageDataWriter()
writer.SetFileName(vti)
writer.SetInputData(written)
check(writer.Write() == 1, "the BCC .vti is written")
reader = XMLImageDataReader(FileName=[vti])

cases = (("BCC Analytic Source 8x6x10", even, "f"), ("BCC Analytic Source 7x9x11", odd, "f"),
         ("Calculator on it", calculator, "g"), ("BCC Extract Subset, odd first k", subset, "f"),
         ("BCC Extract Subset, one odd plane", plane, "f"),
         ("BCC .vti by ParaView's XML reader", reader, "f"))
for label, proxy, array in cases:
    proxy.UpdatePipeline()
    volume = servermanager.Fetch(proxy)
    check(volume.IsA("vtkBCCImageData"), "%s: the data is a vtkBCCImageData" % label)
    expected = lattice_bounds(volume)
    check(np.allclose(volume.GetBounds(), expected, rtol=0, atol=1e-12),
          "%s: vtkBCCImageData::GetBounds is the lattice formula's" % label)
    box = cartesian_box(volume)
    check(np.abs(expected - box).max() > 0.25 * min(volume.GetSpacing()[:2]),
          "%s: the lattice bounds differ from the Cartesian index box %s"
          % (label, np.round(box, 4).tolist()))
    check(np.allclose(proxy.GetDataInformation().GetBounds(), expected, rtol=0, atol=1e-9),
          "%s: the Information panel's bounds are the lattice's" % label)
    display = Show(proxy, view)
    check_outline(label, view, display, expected)
    if label.endswith("8x6x10"):
        display.Representation = "Surface"
        Render(view)
        check(np.allclose(rendered_polydata(display).GetBounds(), expected, atol=1e-9),
              "%s: Surface after Outline has the lattice bounds" % label)
        check_outline(label + ", Outline again", view, display, expected)
    if "one odd plane" not in label:
        display.Representation = "BCC Volume"
        display.ColorArrayName = ["POINTS", array]
        Render(view)
        check(np.allclose(view_bounds(view, display), expected, rtol=0, atol=1e-9),
              "%s: the view's bounds of the BCC Volume are the lattice's %s"
              % (label, np.round(view_bounds(view, display), 4).tolist()))
    Delete(display)

# Data that is not BCC keeps ParaView's outline.
for label, proxy in (("Wavelet (Cartesian image data)", Wavelet()),
                     ("Sphere (poly data)", Sphere(Center=[1, 2, 3], Radius=0.7))):
    proxy.UpdatePipeline()
    data = servermanager.Fetch(proxy)
    check(not data.IsA("vtkBCCImageData"), "%s: the data is not BCC" % label)
    display = Show(proxy, view)
    check_outline(label, view, display, np.asarray(data.GetBounds()))
    Delete(display)

# Multiblock data: ParaView's filter draws one box per block, a BCC block's from its index box.
wavelet = Wavelet()
group = GroupDatasets(Input=[odd, subset, wavelet])
group.UpdatePipeline()
blocks = servermanager.Fetch(group)
expected_boxes = []
for index in range(blocks.GetNumberOfBlocks()):
    block = blocks.GetBlock(index)
    expected_boxes.append(lattice_bounds(block) if block.IsA("vtkBCCImageData")
                          else np.asarray(block.GetBounds()))
check([blocks.GetBlock(i).IsA("vtkBCCImageData") for i in range(3)] == [True, True, False],
      "Group Datasets: the two BCC blocks stay BCC, the Wavelet Cartesian")
display = Show(group, view)
display.Representation = "Outline"
Render(view)
rendered = display.GetClientSideObject().GetActiveRepresentation().GetRenderedDataObject(0)
iterator = rendered.NewIterator()
iterator.InitTraversal()
boxes = []
while not iterator.IsDoneWithTraversal():
    boxes.append(iterator.GetCurrentDataObject())
    iterator.GoToNextItem()
check(len(boxes) == 3, "Group Datasets: one outline per block (%d)" % len(boxes))
for label, box, expected in zip(("BCC source block", "BCC Extract Subset block", "Wavelet block"),
                                boxes, expected_boxes):
    check(box.GetNumberOfPoints() == 8 and box.GetNumberOfLines() == 12,
          "Group Datasets, %s: a box (%d points, %d lines)"
          % (label, box.GetNumberOfPoints(), box.GetNumberOfLines()))
    check(np.allclose(box.GetBounds(), expected, rtol=0, atol=1e-5),
          "Group Datasets, %s: Outline box %s = expected %s"
          % (label, np.round(box.GetBounds(), 4).tolist(), np.round(expected, 4).tolist()))
Delete(display)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
