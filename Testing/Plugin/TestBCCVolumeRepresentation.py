"""pvbatch test of the plugin's "BCC Volume" representation.

Usage: pvbatch TestBCCVolumeRepresentation.py <plugin .so> <Testing/Data> <Testing/Temporary>

Shows a small BCC Marschner-Lobb volume (BCC Analytic Source, 24x24x48) and
a Cartesian one (24^3) with Representation 'BCC Volume', drives the colour
map and the opacity function through ParaView's own API
(GetColorTransferFunction / GetOpacityTransferFunction, as the colour-map
editor does), saves 300x300 screenshots (SaveScreenshot) and checks
properties of the pixels and of the mapper:
- the volume is drawn (a sizeable share of non-background pixels) and the
  three optical models give different images; Shade changes the image;
- an all-zero opacity function gives a background-only image (and no
  visible tetrahedron);
- the mapper saw a BCC lattice for the BCC source (the lattice description
  survived ParaView's data delivery) and a Cartesian one for the Cartesian
  source, with the volumes' numbers of tetrahedra (the Delaunay tetrahedra
  that BCC To Tetrahedra makes; 5 per cube);
- the camera is reset around the BCC bounds (the representation reports the
  lattice's bounds, with the odd planes' half shift);
- on Cartesian data the colour map, opacity function and
  ScalarOpacityUnitDistance act as in ParaView's own 'Volume' (GPU ray
  caster): PSNR of each optical model against it above
  STOCK_PSNR_DB[model], pre-integration the closest;
- with opaque geometry in the view (a sphere), the volume is hidden behind
  it (sphere pixels unchanged, |dRGB| <= 3) and covers it in front of it;
- the default mapper is the GPU ray caster with the barycentric scheme: it draws
  the volume, takes ParaView's blend mode and the Scheme property, equals
  ParaView's 'Volume' on Cartesian data (> 27 dB: the same VTK mapper behind
  vtkSmartVolumeMapper's own sample distance) and
  agrees with projected tetrahedra on BCC data (> 25 dB); its BCC image
  matches Testing/Data/Baseline/TestBCCVolumeRepresentation_GPU.png;
- the BCC pre-integrated image matches
  Testing/Data/Baseline/TestBCCVolumeRepresentation.png: PSNR over RGB
  (8 bit, peak 255) above BASELINE_PSNR_DB = 33 dB. The same software
  gives an identical image (infinite PSNR); against the baseline, the other
  optical models give 28-29 dB, the Cartesian volume 25 dB and ParaView's
  'Volume' 18 dB, so 33 dB catches a changed optical model, transfer
  function or lattice mode and leaves room for rounding differences
  between Mesa versions.
Needs an X display (run under xvfb-run). Exits non-zero on any failure.
"""
import functools
import os
import shutil
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, Delete, GetColorTransferFunction,
                             GetDisplayProperties, GetOpacityTransferFunction, Hide,
                             LoadPlugin, Render, SaveScreenshot, Show, Sphere)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

PLUGIN, DATA_DIR, TEMP_DIR = sys.argv[1:4]
BASELINE = os.path.join(DATA_DIR, "Baseline", "TestBCCVolumeRepresentation.png")
BASELINE_PSNR_DB = 33.0
# Cartesian data, BCC Volume against ParaView's 'Volume' (llvmpipe: Linear
# 29-31, Exponential 29-30, Pre-Integrated 37-38 dB). For Pre-Integrated a
# doubled ScalarOpacityUnitDistance gives 25 dB, a colour map over 0.40-0.80
# instead of 0.45-0.75 33 dB, the opacity peak moved from 0.60 to 0.63 31 dB;
# the other two models are approximations, bounded only against gross errors
# (a doubled unit distance gives 22-23 dB).
STOCK_PSNR_DB = {"Linear": 25.0, "Exponential": 25.0, "Pre-Integrated": 34.0}
SIZE = [300, 300]
BACKGROUND = (0, 0, 0)
ARRAY = "f"
OPTICAL_MODELS = ("Linear", "Exponential", "Pre-Integrated")
# Share of the image the volume must cover (it covers about 25%).
MIN_COVERAGE = 0.10
# Mean absolute RGB difference (0-255) over the pixels where either image is
# not background that counts as "a different image" (the optical models
# differ by 6 to 10).
MIN_DIFFERENCE = 2.0
# Opacity: a band of Marschner-Lobb values (a rippled slab), so that the
# transfer function varies inside tetrahedra and the optical models differ.
BAND = [0.0, 0.0, 0.5, 0.0,
        0.45, 0.0, 0.5, 0.0,
        0.6, 1.0, 0.5, 0.0,
        0.75, 0.0, 0.5, 0.0,
        1.0, 0.0, 0.5, 0.0]
EMPTY = [0.0, 0.0, 0.5, 0.0,
         1.0, 0.0, 0.5, 0.0]
UNIT_DISTANCE = 0.25

failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def screenshot(view, name):
    """Render, save <TEMP_DIR>/<name>.png and return it as an (h, w, 3) uint8 array."""
    path = os.path.join(TEMP_DIR, name + ".png")
    Render(view)
    SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    return read_png(path)


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    pixels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)
    return pixels[:, :, :3].copy()


def foreground(pixels):
    return np.any(pixels != np.array(BACKGROUND, dtype=np.uint8), axis=2)


def coverage(pixels):
    return float(np.count_nonzero(foreground(pixels))) / (pixels.shape[0] * pixels.shape[1])


def difference(a, b):
    mask = foreground(a) | foreground(b)
    if not mask.any():
        return 0.0
    return float(np.mean(np.abs(a.astype(np.int32) - b.astype(np.int32))[mask]))


def statistics(rep):
    rep.UpdatePropertyInformation()
    return {name: rep.GetPropertyValue(name) for name in
            ("RenderingBCC", "NumberOfTetrahedra", "NumberOfVisibleTetrahedra",
             "NumberOfDrawnTetrahedra")}


# ---------------------------------------------------------------------------
LoadPlugin(PLUGIN, remote=False, ns=globals())
from vtkbcc.benchmarks.harness import psnr as harness_psnr  # noqa: E402 (after the plugin)

psnr = functools.partial(harness_psnr, peak=255.0)  # of the 8-bit screenshots
check("BCCAnalyticSource" in globals(), "the plugin defines BCCAnalyticSource")

view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
view.Background = [c / 255.0 for c in BACKGROUND]

# One colour map and opacity function (one array name) for both volumes,
# the colours spread over the band of the opacity function.
lut = GetColorTransferFunction(ARRAY)
lut.ApplyPreset("Cool to Warm", True)
lut.AutomaticRescaleRangeMode = "Never"
pwf = GetOpacityTransferFunction(ARRAY)


def set_transfer_functions(opacity):
    # (Rescaling the colour map also rescales its opacity function: set the
    # opacity points afterwards.)
    lut.RescaleTransferFunction(0.45, 0.75)
    pwf.Points = opacity


def place_camera():
    # After a reset, copy the camera into the view's properties so that the
    # values set next count as changes and reach the camera.
    view.SMProxy.SynchronizeCameraProperties()
    view.CameraPosition = [3.2, -4.4, 2.4]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0


def exercise(source, label, bcc, expected_tetrahedra):
    rep = Show(source, view)
    domain = rep.SMProxy.GetProperty("Representation").GetDomain("list")
    types = [domain.GetString(i) for i in range(domain.GetNumberOfStrings())]
    check("BCC Volume" in types and "Volume" in types,
          "%s: 'BCC Volume' is a representation of image data (%s)" % (label, ", ".join(types)))

    # ParaView's own volume rendering of the same data, for comparison.
    rep.Representation = "Volume"
    ColorBy(rep, ("POINTS", ARRAY))
    set_transfer_functions(BAND)
    rep.ScalarOpacityUnitDistance = UNIT_DISTANCE
    view.ResetCamera()
    place_camera()
    stock = screenshot(view, "TestBCCVolumeRepresentation-%s-stock" % label)

    rep.Representation = "BCC Volume"
    check(rep.LookupTable.SMProxy == lut.SMProxy
          and rep.ScalarOpacityFunction.SMProxy == pwf.SMProxy,
          "%s: the representation uses the array's colour map and opacity function" % label)
    if bcc:
        # The BCC volume fills exactly [-1, 1]^3 (odd planes shifted by half a
        # spacing); vtkImageData's bounds would end half a spacing early.
        view.GetActiveCamera().SetFocalPoint(0.3, 0.2, 0.1)
        view.ResetCamera()
        focal = view.GetActiveCamera().GetFocalPoint()
        check(np.allclose(focal, (0.0, 0.0, 0.0), atol=1e-9),
              "%s: the camera is reset around the BCC bounds (focal point %s)"
              % (label, tuple(round(c, 6) for c in focal)))
        place_camera()

    # The default mapper: VTK's GPU ray caster sampling the BCC reconstruction.
    check(rep.Mapper == "GPU Ray Casting" and rep.Scheme == "Barycentric",
          "%s: GPU ray casting with the barycentric scheme is the default (%s, %s)"
          % (label, rep.Mapper, rep.Scheme))
    # The shading defaults reach the mappers unchanged (docs/shading.md): the XML defaults
    # are the mappers' own.
    check(rep.GPUGradientSource == "Automatic" and rep.GradientMethod == "Central Differences 3"
          and rep.GradientArrayName == "Gradient",
          "%s: gradient defaults Automatic / Central Differences 3 / 'Gradient' (%s, %s, %s)"
          % (label, rep.GPUGradientSource, rep.GradientMethod, rep.GradientArrayName))
    gpu = screenshot(view, "TestBCCVolumeRepresentation-%s-GPU" % label)
    check(coverage(gpu) > MIN_COVERAGE, "%s, GPU: the volume is drawn (%.1f%% non-background)"
          % (label, 100 * coverage(gpu)))
    check(statistics(rep)["RenderingBCC"] == (1 if bcc else 0),
          "%s, GPU: the mapper drew the data as %s" % (label, "BCC" if bcc else "Cartesian"))
    # Shaded, the default gradient source (Automatic) is central differences for the
    # barycentric scheme: the image of 'Central Differences', not of 'Scheme Derivative'.
    rep.Shade = 1
    automatic = screenshot(view, "TestBCCVolumeRepresentation-%s-GPU-shaded" % label)
    rep.GPUGradientSource = "Central Differences"
    central = screenshot(view, "TestBCCVolumeRepresentation-%s-GPU-shaded-central" % label)
    rep.GPUGradientSource = "Scheme Derivative"
    derivative = screenshot(view, "TestBCCVolumeRepresentation-%s-GPU-shaded-derivative" % label)
    rep.GPUGradientSource = "Automatic"
    rep.Shade = 0
    if bcc:
        check(difference(automatic, central) < 0.01 < difference(automatic, derivative),
              "BCC, GPU: the Automatic gradient source reaches the mapper (mean |dRGB| %.3f to "
              "central differences, %.3f to the scheme derivative)"
              % (difference(automatic, central), difference(automatic, derivative)))
    rep.IsosurfaceValues = [0.6]
    rep.BlendMode = "Isosurface"
    iso = screenshot(view, "TestBCCVolumeRepresentation-%s-GPU-isosurface" % label)
    rep.BlendMode = "Composite"
    check(coverage(iso) > MIN_COVERAGE and difference(iso, gpu) > MIN_DIFFERENCE,
          "%s, GPU: ParaView's blend mode reaches the mapper (the iso-surface differs, mean "
          "|dRGB| %.2f)" % (label, difference(iso, gpu)))
    rep.Scheme = "Quintic Box Spline"
    spline = screenshot(view, "TestBCCVolumeRepresentation-%s-GPU-spline" % label)
    rep.Scheme = "Barycentric"
    if bcc:
        check(difference(spline, gpu) > 0.05,
              "BCC, GPU: the scheme reaches the mapper (mean |dRGB| %.2f)" % difference(spline, gpu))
        print("info: BCC, GPU ray casting against ParaView's 'Volume' (Cartesian reading): "
              "%.1f dB" % psnr(gpu, stock))
    else:
        # On Cartesian data the mapper is VTK's own GPU ray caster (ParaView's 'Volume' goes
        # through vtkSmartVolumeMapper, which picks its own sample distance: 30 dB here).
        check(psnr(gpu, stock) > 27.0, "Cartesian, GPU: close to ParaView's 'Volume' "
              "(PSNR %.1f dB > 27)" % psnr(gpu, stock))
    # Texture slicing (thesis chapter 4), 3D and 2D, against the GPU ray caster.
    rep.Mapper = "Texture Slicing"
    sliced = screenshot(view, "TestBCCVolumeRepresentation-%s-slicing" % label)
    check(coverage(sliced) > MIN_COVERAGE and psnr(sliced, gpu) > 25.0,
          "%s, texture slicing 3D: drawn (%.1f%%) and close to GPU ray casting (PSNR %.1f dB > 25)"
          % (label, 100 * coverage(sliced), psnr(sliced, gpu)))
    rep.SlicingMode = "2D (axis-aligned stacks)"
    sliced2d = screenshot(view, "TestBCCVolumeRepresentation-%s-slicing-2D" % label)
    rep.SlicingMode = "3D (view-aligned)"
    check(coverage(sliced2d) > MIN_COVERAGE and psnr(sliced2d, gpu) > 22.0,
          "%s, texture slicing 2D: drawn (%.1f%%) and close to GPU ray casting (PSNR %.1f dB > 22)"
          % (label, 100 * coverage(sliced2d), psnr(sliced2d, gpu)))
    check(statistics(rep)["RenderingBCC"] == (1 if bcc else 0),
          "%s, texture slicing: the data arrived as %s" % (label, "BCC" if bcc else "Cartesian"))
    if bcc:
        # The two-lattice cubic B-spline on the CPU ray caster (its GPU form: below and
        # test_gpu_two_lattice.py).
        rep.Mapper = "CPU Ray Casting"
        rep.Scheme = "Two-Lattice Cubic B-Spline"
        cpu = screenshot(view, "TestBCCVolumeRepresentation-%s-CPU-two-lattice" % label)
        rep.Scheme = "Barycentric"
        check(coverage(cpu) > MIN_COVERAGE and psnr(cpu, gpu) > 18.0,
              "BCC, CPU ray casting with the two-lattice cubic B-spline: drawn (%.1f%%) and close "
              "to GPU ray casting (PSNR %.1f dB > 18; measured 21.1)"
              % (100 * coverage(cpu), psnr(cpu, gpu)))
        # The same scheme on the GPU ray caster (8 four-channel fetches per sample).
        rep.Mapper = "GPU Ray Casting"
        rep.Scheme = "Two-Lattice Cubic B-Spline"
        gpu_two_lattice = screenshot(view, "TestBCCVolumeRepresentation-%s-GPU-two-lattice" % label)
        rep.Scheme = "Barycentric"
        check(coverage(gpu_two_lattice) > MIN_COVERAGE and
              psnr(gpu_two_lattice, cpu) > psnr(gpu, cpu),
              "BCC, GPU ray casting with the two-lattice cubic B-spline: drawn (%.1f%%) and closer "
              "to the CPU two-lattice image (PSNR %.1f dB) than barycentric's (%.1f dB)"
              % (100 * coverage(gpu_two_lattice), psnr(gpu_two_lattice, cpu), psnr(gpu, cpu)))
    rep.Mapper = "Projected Tetrahedra"

    images = {"GPU": gpu, "slicing": sliced}
    for model in OPTICAL_MODELS:
        rep.OpticalModel = model
        images[model] = screenshot(view, "TestBCCVolumeRepresentation-%s-%s" % (label, model))
        share = coverage(images[model])
        check(share > MIN_COVERAGE, "%s, %s: the volume is drawn (%.1f%% non-background pixels)"
              % (label, model, 100 * share))
    stats = statistics(rep)
    check(stats["RenderingBCC"] == (1 if bcc else 0),
          "%s: the mapper drew the data as %s (the field data arrived)"
          % (label, "BCC" if bcc else "Cartesian"))
    check(stats["NumberOfTetrahedra"] == expected_tetrahedra,
          "%s: the mapper has the %d tetrahedra of the volume (got %d)"
          % (label, expected_tetrahedra, stats["NumberOfTetrahedra"]))
    check(0 < stats["NumberOfVisibleTetrahedra"] < stats["NumberOfTetrahedra"]
          and 0 < stats["NumberOfDrawnTetrahedra"] <= stats["NumberOfVisibleTetrahedra"],
          "%s: only tetrahedra of non-zero opacity are drawn (%d drawn, %d visible of %d)"
          % (label, stats["NumberOfDrawnTetrahedra"], stats["NumberOfVisibleTetrahedra"],
             stats["NumberOfTetrahedra"]))
    for i, a in enumerate(OPTICAL_MODELS):
        for b in OPTICAL_MODELS[i + 1:]:
            d = difference(images[a], images[b])
            check(d > MIN_DIFFERENCE, "%s: %s and %s differ (mean |dRGB| %.2f)" % (label, a, b, d))

    check(psnr(images["Pre-Integrated"], gpu) > 25.0,
          "%s: projected tetrahedra and GPU ray casting agree (PSNR %.1f dB > 25)"
          % (label, psnr(images["Pre-Integrated"], gpu)))
    closeness = {model: psnr(images[model], stock) for model in OPTICAL_MODELS}
    if bcc:
        # ParaView's 'Volume' treats the BCC samples as Cartesian: no bound.
        print("info: %s, PSNR against ParaView's 'Volume' (which ignores the lattice): %s"
              % (label, ", ".join("%s %.1f dB" % kv for kv in closeness.items())))
    else:
        for model in OPTICAL_MODELS:
            check(closeness[model] > STOCK_PSNR_DB[model],
                  "%s, %s: close to ParaView's 'Volume' (PSNR %.1f dB > %.0f dB)"
                  % (label, model, closeness[model], STOCK_PSNR_DB[model]))
        check(max(closeness, key=closeness.get) == "Pre-Integrated",
              "%s: pre-integration is the closest to ParaView's 'Volume'" % label)

    # Shading through ParaView's volume property (Pre-Integrated).
    rep.Shade = 1
    rep.Ambient, rep.Diffuse, rep.Specular = 0.2, 0.8, 0.3
    shaded = screenshot(view, "TestBCCVolumeRepresentation-%s-shaded" % label)
    d = difference(shaded, images["Pre-Integrated"])
    check(coverage(shaded) > MIN_COVERAGE and d > MIN_DIFFERENCE,
          "%s: Shade on changes the image (mean |dRGB| %.2f)" % (label, d))
    rep.Representation = "Volume"
    stock_shaded = screenshot(view, "TestBCCVolumeRepresentation-%s-stock-shaded" % label)
    rep.Representation = "BCC Volume"
    # The mapper sums all of the view's lights (ParaView's light kit), as the
    # stock mapper does: the shaded images are about as bright.
    ratio = shaded.mean() / max(stock_shaded.mean(), 1e-9)
    check(0.85 < ratio < 1.15,
          "%s: shaded as bright as ParaView's 'Volume' (mean RGB %.1f vs %.1f, PSNR %.1f dB)"
          % (label, shaded.mean(), stock_shaded.mean(), psnr(shaded, stock_shaded)))
    if not bcc:
        check(psnr(shaded, stock_shaded) > 30.0,
              "Cartesian: shaded image close to ParaView's 'Volume' (PSNR %.1f dB > 30)"
              % psnr(shaded, stock_shaded))
    rep.Shade = 0
    rep.Ambient, rep.Diffuse, rep.Specular = 0.0, 1.0, 0.0

    # An all-zero opacity function hides everything.
    set_transfer_functions(EMPTY)
    for model in OPTICAL_MODELS:
        rep.OpticalModel = model
        empty = screenshot(view, "TestBCCVolumeRepresentation-%s-%s-empty" % (label, model))
        check(not foreground(empty).any(),
              "%s, %s: an all-zero opacity function gives a background-only image (%d pixels)"
              % (label, model, np.count_nonzero(foreground(empty))))
    check(statistics(rep)["NumberOfVisibleTetrahedra"] == 0,
          "%s: no tetrahedron is visible with an all-zero opacity function" % label)
    set_transfer_functions(BAND)
    rep.OpticalModel = "Pre-Integrated"
    rep.Visibility = 0
    return images


# ---------------------------------------------------------------------------
bcc_source = BCCAnalyticSource(FieldType="Marschner-Lobb", Dimensions=[24, 24, 48],
                               ScalarArrayName=ARRAY)
bcc_tetrahedra = servermanager.Fetch(BCCToTetrahedra(Input=bcc_source)).GetNumberOfCells()
bcc_images = exercise(bcc_source, "BCC", True, bcc_tetrahedra)

cc_source = BCCAnalyticSource(FieldType="Marschner-Lobb", Lattice="Cartesian",
                              Dimensions=[24, 24, 24], ScalarArrayName=ARRAY)
cc_images = exercise(cc_source, "Cartesian", False, 5 * 23 ** 3)

# ---------------------------------------------------------------------------
# Opaque geometry in the same view (ParaView draws it first; the mapper
# depth-tests against it): a sphere above the slab hides the volume behind it
# (its pixels are those of the sphere alone), one below the slab is seen
# through the volume (its pixels change).
def sphere_pixels(center, radius):
    sphere = Sphere(Center=center, Radius=radius, ThetaResolution=32, PhiResolution=32)
    sphere_rep = Show(sphere, view)
    sphere_rep.DiffuseColor = [0.0, 1.0, 0.0]
    bcc_rep.Visibility = 0
    alone = screenshot(view, "TestBCCVolumeRepresentation-sphere-alone")
    bcc_rep.Visibility = 1
    together = screenshot(view, "TestBCCVolumeRepresentation-sphere-volume-%s" % ("front" if center[2] > 0 else "back"))
    Hide(sphere, view)
    Delete(sphere)
    # Pixels where the sphere alone is drawn, its silhouette edge excluded.
    mask = (alone[:, :, 1] > 64) & (alone[:, :, 1] > 2 * alone[:, :, 0].astype(int))
    edge = mask & ~(np.roll(mask, 1, 0) & np.roll(mask, -1, 0) & np.roll(mask, 1, 1)
                    & np.roll(mask, -1, 1))
    inner = mask & ~edge
    d = np.abs(together.astype(np.int32) - alone.astype(np.int32))[inner]
    return int(np.count_nonzero(inner)), float(d.max()) if d.size else 0.0, \
        float(d.mean()) if d.size else 0.0


bcc_rep = GetDisplayProperties(bcc_source, view)
count, largest, mean = sphere_pixels([0.38, -0.53, 0.29], 0.15)
check(count > 300 and largest <= 3,
      "a sphere in front of the volume hides it (%d sphere pixels, max |dRGB| %.0f)"
      % (count, largest))
count, largest, mean = sphere_pixels([0.0, 0.0, -0.75], 0.2)
check(count > 300 and mean > 5,
      "a sphere behind the volume is seen through it (%d sphere pixels, mean |dRGB| %.1f)"
      % (count, mean))
bcc_rep.Visibility = 0

# ---------------------------------------------------------------------------
# Regression against the committed baseline (the BCC pre-integrated image).
current = bcc_images["Pre-Integrated"]
shutil.copyfile(os.path.join(TEMP_DIR, "TestBCCVolumeRepresentation-BCC-Pre-Integrated.png"),
                os.path.join(TEMP_DIR, "TestBCCVolumeRepresentation.png"))
if not os.path.exists(BASELINE):
    check(False, "baseline %s exists (this run's image: %s/TestBCCVolumeRepresentation.png)"
          % (BASELINE, TEMP_DIR))
else:
    baseline = read_png(BASELINE)
    check(baseline.shape == current.shape, "the baseline is %dx%d" % tuple(SIZE))
    if baseline.shape == current.shape:
        value = psnr(current, baseline)
        check(value > BASELINE_PSNR_DB, "the BCC pre-integrated image matches the baseline "
              "(PSNR %.1f dB > %.0f dB)" % (value, BASELINE_PSNR_DB))

GPU_BASELINE = os.path.join(DATA_DIR, "Baseline", "TestBCCVolumeRepresentation_GPU.png")
shutil.copyfile(os.path.join(TEMP_DIR, "TestBCCVolumeRepresentation-BCC-GPU.png"),
                os.path.join(TEMP_DIR, "TestBCCVolumeRepresentation_GPU.png"))
if not os.path.exists(GPU_BASELINE):
    check(False, "baseline %s exists (this run's image: %s/TestBCCVolumeRepresentation_GPU.png)"
          % (GPU_BASELINE, TEMP_DIR))
else:
    value = psnr(bcc_images["GPU"], read_png(GPU_BASELINE))
    check(value > BASELINE_PSNR_DB, "the BCC GPU ray-cast image matches its baseline "
          "(PSNR %.1f dB > %.0f dB)" % (value, BASELINE_PSNR_DB))

SLICING_BASELINE = os.path.join(DATA_DIR, "Baseline", "TestBCCVolumeRepresentation_Slicing.png")
shutil.copyfile(os.path.join(TEMP_DIR, "TestBCCVolumeRepresentation-BCC-slicing.png"),
                os.path.join(TEMP_DIR, "TestBCCVolumeRepresentation_Slicing.png"))
if not os.path.exists(SLICING_BASELINE):
    check(False, "baseline %s exists (this run's image: %s/TestBCCVolumeRepresentation_Slicing.png)"
          % (SLICING_BASELINE, TEMP_DIR))
else:
    value = psnr(bcc_images["slicing"], read_png(SLICING_BASELINE))
    check(value > BASELINE_PSNR_DB, "the BCC texture-slicing image matches its baseline "
          "(PSNR %.1f dB > %.0f dB)" % (value, BASELINE_PSNR_DB))

# Release the view (and its GL resources) while the X connection is alive:
# sys.exit() would otherwise tear it down from an exit handler and crash.
Delete(view)
del view
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
