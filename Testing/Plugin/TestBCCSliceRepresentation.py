"""pvbatch test of the plugin's "BCC Slice" representation of image data.

Usage: pvbatch TestBCCSliceRepresentation.py <plugin .so> <Testing/Temporary>

A BCC analytic field (BCC Analytic Source, Linear x + y + z and Sphere
|x| - 0.75, 24x24x48 filling [-1, 1]^3) is shown with Representation
'BCC Slice' in each SliceMode (an odd XY plane, YZ and XZ planes), in a
200x200 orthographic view down the slice normal, coloured by a grey ramp over
the field's range. Checks, per field and slice:
- the slice is the plane of Resample BCC To Cartesian's grid nearest to the
  Slice index's position on the input's index grid, resampled with the
  barycentric scheme: its image equals the image of that filter plane shown
  as a Cartesian image (max |dRGB| <= 1);
- it agrees with the analytic field sampled on the same plane: the filter
  plane's values (exact up to float rounding for the linear field inside
  the union of the Delaunay tetrahedra, RMS with the jagged boundary) and
  the images (PSNR above SLICE_PSNR_DB[field]);
- it differs from the Cartesian-index reading (ParaView's own Slice of the
  samples without the lattice description, which puts the odd planes' samples
  half a spacing off): that reading is further from the field at the
  positions it claims (RMS and PSNR), by more than a factor / 6 dB;
- ParaView's own 'Slice' on a BCC volume draws nothing and reports an error
  (the pipeline guard refuses its internal vtkExtractVOI);
- a Cartesian volume shown as 'BCC Slice' gives ParaView's own 'Slice' image.
Needs an X display (run under xvfb-run). Exits non-zero on any failure.
"""
import functools
import os
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction, Hide, LoadPlugin,
                             Render, SaveScreenshot, Show, TrivialProducer)
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkLogger, vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader

PLUGIN, TEMP_DIR = sys.argv[1:3]
SIZE = [200, 200]
ARRAY = "f"
DIMS = [24, 24, 48]
FIELDS = {
    "Linear": (lambda x, y, z: x + y + z, (-3.0, 3.0)),
    "Sphere": (lambda x, y, z: np.sqrt(x * x + y * y + z * z) - 0.75, (-0.75, 1.0)),
}
# (SliceMode, Slice index, axis, camera direction, view up): an odd XY plane
# (shifted samples), and YZ / XZ planes through both parities.
SLICES = [("XY Plane", 23, 2, (0, 0, 1), (0, 1, 0)),
          ("YZ Plane", 9, 0, (1, 0, 0), (0, 0, 1)),
          ("XZ Plane", 14, 1, (0, -1, 0), (0, 0, 1))]
# Images of the BCC slice against the field on the same plane (8-bit grey;
# measured: Linear 52-53 dB, Sphere 47-49 dB; the Cartesian-index reading
# 36-38 and 32-36 dB).
SLICE_PSNR_DB = {"Linear": 50.0, "Sphere": 38.0}

failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def rms(a, b):
    return float(np.sqrt(np.mean((np.asarray(a, float) - np.asarray(b, float)) ** 2)))


LoadPlugin(PLUGIN, remote=False, ns=globals())
from vtkbcc.benchmarks.harness import psnr as harness_psnr  # noqa: E402 (after the plugin)

psnr = functools.partial(harness_psnr, peak=255.0)  # of the 8-bit screenshots
resample_to_cartesian = globals().get("ResampleBCCToCartesian") or globals().get("ResampleToCartesian")
view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
view.CameraParallelProjection = 1
lut = GetColorTransferFunction(ARRAY)
lut.AutomaticRescaleRangeMode = "Never"
lut.ColorSpace = "RGB"
frames = [0]


def screenshot(reps, visible):
    """The image of `visible` alone (the other representations of `reps` hidden)."""
    for r in reps:
        r.Visibility = 1 if r is visible else 0
    frames[0] += 1
    path = os.path.join(TEMP_DIR, "TestBCCSliceRepresentation-%02d.png" % frames[0])
    Render(view)
    SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].copy()


def plane_image(origin, spacing, extent, values):
    """A Cartesian one-plane vtkImageData with point array ARRAY = `values` (x fastest)."""
    image = vtkImageData()
    image.SetOrigin(origin)
    image.SetSpacing(spacing)
    image.SetExtent(extent)
    array = numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64).ravel(), deep=1)
    array.SetName(ARRAY)
    image.GetPointData().SetScalars(array)
    return image


def show_image(image):
    producer = TrivialProducer()
    producer.GetClientSideObject().SetOutput(image)
    rep = Show(producer, view)
    rep.Representation = "Slice"
    ColorBy(rep, ("POINTS", ARRAY))
    return rep


def grid_points(origin, spacing, extent):
    """x, y, z of the points of an extent, each an array in VTK point order (x fastest)."""
    axes = [origin[a] + spacing[a] * np.arange(extent[2 * a], extent[2 * a + 1] + 1)
            for a in range(3)]
    z, y, x = np.meshgrid(axes[2], axes[1], axes[0], indexing="ij")
    return x, y, z


def plane_values(image, axis, index):
    """The point values of plane `index` (along `axis`) of `image`, as (z, y, x) with one flat axis."""
    e = image.GetExtent()
    dims = [e[1] - e[0] + 1, e[3] - e[2] + 1, e[5] - e[4] + 1]
    values = vtk_to_numpy(image.GetPointData().GetArray(ARRAY)).reshape(dims[2], dims[1], dims[0])
    sl = [slice(None)] * 3
    sl[2 - axis] = slice(index - e[2 * axis], index - e[2 * axis] + 1)
    return values[tuple(sl)]


for field, (function, value_range) in FIELDS.items():
    lut.RGBPoints = [value_range[0], 0.0, 0.0, 0.0, value_range[1], 1.0, 1.0, 1.0]
    source = BCCAnalyticSource(FieldType=field, Dimensions=DIMS, ScalarArrayName=ARRAY)
    bcc = servermanager.Fetch(source)
    resampled = servermanager.Fetch(resample_to_cartesian(Input=source))
    o, s, ext = bcc.GetOrigin(), bcc.GetSpacing(), bcc.GetExtent()
    O, H, EXT = resampled.GetOrigin(), resampled.GetSpacing(), resampled.GetExtent()
    rep = Show(source, view)
    rep.Representation = "BCC Slice"
    ColorBy(rep, ("POINTS", ARRAY))
    # The stock reading of the same samples: the array without the lattice description.
    plain = vtkImageData()
    plain.SetOrigin(o)
    plain.SetSpacing(s)
    plain.SetExtent(ext)
    plain.GetPointData().SetScalars(bcc.GetPointData().GetArray(ARRAY))
    cartesian_rep = show_image(plain)
    for mode, index, axis, direction, up in SLICES:
        label = "%s, %s %d" % (field, mode, index)
        rep.SliceMode = mode
        rep.Slice = index
        cartesian_rep.SliceMode = mode
        cartesian_rep.Slice = index
        # The filter's plane nearest to the index's position on the input grid.
        position = o[axis] + (ext[2 * axis] + index) * s[axis]
        plane = int(min(max(round((position - O[axis]) / H[axis]), EXT[2 * axis]), EXT[2 * axis + 1]))
        plane_extent = list(EXT)
        plane_extent[2 * axis] = plane_extent[2 * axis + 1] = plane
        filter_values = plane_values(resampled, axis, plane)
        truth = function(*grid_points(O, H, plane_extent))
        # The Cartesian-index reading: the samples of index plane `index`, claimed at
        # o + i s, and the field at those claimed positions.
        index_extent = list(ext)
        index_extent[2 * axis] = index_extent[2 * axis + 1] = ext[2 * axis] + index
        index_values = plane_values(plain, axis, ext[2 * axis] + index)
        claimed_truth = function(*grid_points(o, s, index_extent))
        rms_bcc, rms_index = rms(filter_values, truth), rms(index_values, claimed_truth)
        # Inside the union of the Delaunay tetrahedra (a lattice spacing from the sample
        # bounds' faces: the boundary is jagged) barycentric interpolation is exact on the
        # linear field; the points outside take their nearest sample.
        points = grid_points(O, H, plane_extent)
        inside = np.ones(truth.shape, bool)
        for a in range(3):
            margin = s[a] if a < 2 else 2.0 * s[a]
            low, high = O[a], O[a] + (EXT[2 * a + 1] - EXT[2 * a]) * H[a]
            if a != axis:
                inside &= (points[a] >= low + margin) & (points[a] <= high - margin)
        interior = float(np.max(np.abs(filter_values - truth)[inside]))
        tolerance = 1e-5 if field == "Linear" else 0.05
        check(interior < tolerance and rms_bcc < 0.02,
              "%s: the resampled plane %d matches the field (max |error| %.1e < %.0e inside the "
              "tetrahedra, RMS %.2e with the boundary)" % (label, plane, interior, tolerance, rms_bcc))
        check(rms_index > 3 * rms_bcc + 1e-3,
              "%s: the Cartesian-index reading is further from the field (RMS %.2e vs %.2e)"
              % (label, rms_index, rms_bcc))

        # Images: the camera down the normal, centred on the plane.
        centre = [0.0, 0.0, 0.0]
        centre[axis] = position
        view.CameraFocalPoint = centre
        view.CameraPosition = [centre[a] + 5.0 * direction[a] for a in range(3)]
        view.CameraViewUp = list(up)
        view.CameraParallelScale = 1.15
        reference_rep = show_image(plane_image(O, H, plane_extent, truth))
        filter_rep = show_image(plane_image(O, H, plane_extent, filter_values))
        claimed_rep = show_image(plane_image(o, s, index_extent, claimed_truth))
        reps = [rep, cartesian_rep, reference_rep, filter_rep, claimed_rep]
        bcc_image = screenshot(reps, rep)
        rep.UpdatePropertyInformation()
        check(rep.GetPropertyValue("SlicingBCC") == 1, "%s: the slice resampled the BCC lattice" % label)
        drawn = float(np.count_nonzero(bcc_image.sum(axis=2))) / (SIZE[0] * SIZE[1])
        check(drawn > 0.5, "%s: the BCC slice is drawn (%.0f%% of the view)" % (label, 100 * drawn))
        filter_image = screenshot(reps, filter_rep)
        d = int(np.abs(bcc_image.astype(int) - filter_image.astype(int)).max())
        check(d <= 1, "%s: the BCC slice is plane %d of Resample BCC To Cartesian (max |dRGB| %d)"
              % (label, plane, d))
        reference_image = screenshot(reps, reference_rep)
        p_bcc = psnr(bcc_image, reference_image)
        check(p_bcc > SLICE_PSNR_DB[field], "%s: the BCC slice shows the field on the plane "
              "(PSNR %.1f dB > %.0f)" % (label, p_bcc, SLICE_PSNR_DB[field]))
        index_image = screenshot(reps, cartesian_rep)
        claimed_image = screenshot(reps, claimed_rep)
        p_index = psnr(index_image, claimed_image)
        check(p_index < p_bcc - 6.0, "%s: the Cartesian-index reading is wrong where the BCC slice "
              "is right (PSNR %.1f vs %.1f dB)" % (label, p_index, p_bcc))
        for r in (reference_rep, filter_rep, claimed_rep):
            Hide(r.Input, view)
    Hide(source, view)
    Hide(cartesian_rep.Input, view)

# ParaView's own 'Slice' on BCC data is refused with an error naming the 'BCC
# Slice' representation (the pipeline guard refuses its internal vtkExtractVOI),
# never an empty image without one.
# The error goes to a string output window for the check (the log's stderr
# output is off meanwhile).
source = BCCAnalyticSource(FieldType="Sphere", Dimensions=DIMS, ScalarArrayName=ARRAY)
stock_rep = Show(source, view)
ColorBy(stock_rep, ("POINTS", ARRAY))
stock_rep.SliceMode = "XY Plane"
stock_rep.Slice = 23
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraPosition = [0.0, 0.0, 5.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
previous_window = vtkOutputWindow.GetInstance()
previous_window.Register(None)
capture = vtkStringOutputWindow()
vtkOutputWindow.SetInstance(capture)
verbosity = vtkLogger.GetCurrentVerbosityCutoff()
vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
stock_rep.Representation = "Slice"
refused = screenshot([stock_rep], stock_rep)
vtkLogger.SetStderrVerbosity(verbosity)
vtkOutputWindow.SetInstance(previous_window)
previous_window.UnRegister(None)
# (The message without VTK's "ERROR: In <file>, line <n>" prefix, which would
# read as a logged error.)
message = capture.GetOutput().strip()
message = message[message.find("vtkExtractVOI"):] if "vtkExtractVOI" in message else message
check("\"BCC Slice\" representation" in message and not refused.any(),
      "BCC data: ParaView's 'Slice' draws nothing and names the 'BCC Slice' representation (%s)"
      % message.replace("\n", " ")[:300])
Hide(source, view)

# Cartesian data: 'BCC Slice' is ParaView's own 'Slice'.
cc = BCCAnalyticSource(FieldType="Sphere", Lattice="Cartesian", Dimensions=[24, 24, 24],
                       ScalarArrayName=ARRAY)
cc_rep = Show(cc, view)
ColorBy(cc_rep, ("POINTS", ARRAY))
cc_rep.SliceMode = "XY Plane"
cc_rep.Slice = 7
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraPosition = [0.0, 0.0, 5.0]
view.CameraViewUp = [0.0, 1.0, 0.0]
cc_rep.Representation = "Slice"
stock = screenshot([cc_rep], cc_rep)
cc_rep.Representation = "BCC Slice"
ours = screenshot([cc_rep], cc_rep)
cc_rep.UpdatePropertyInformation()
check(cc_rep.GetPropertyValue("SlicingBCC") == 0, "Cartesian: the slice is ParaView's own (SlicingBCC 0)")
check(np.count_nonzero(stock.sum(axis=2)) > 0 and np.array_equal(stock, ours),
      "Cartesian: 'BCC Slice' gives ParaView's 'Slice' image")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
