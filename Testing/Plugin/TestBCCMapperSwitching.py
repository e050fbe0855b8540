"""pvbatch test: switching the "BCC Volume" Mapper among all four mappers.

Usage: pvbatch TestBCCMapperSwitching.py <plugin .so> <Testing/Temporary>

Shows a small BCC Marschner-Lobb volume (BCC Analytic Source) with
Representation 'BCC Volume' coloured by its scalars in a 160x160 view and
walks A -> B -> A for every ordered pair A != B of GPU Ray Casting, Texture
Slicing, Projected Tetrahedra and CPU Ray Casting, rendering after each
switch. On B, between two renders, the Scheme (Quintic Box Spline), the
BlendMode (Isosurface at 0.7; the ray casters and texture slicing
draw it, projected tetrahedra composite), Shade, the opacity function and the colour map
are changed, rendered, and set back. Checks:
- every render draws the volume (non-background pixels);
- a mapper's image with the reference settings equals its first image
  (within one 8-bit level): nothing of the other mappers' or of the changed
  settings' state leaks into a frame;
- the changed settings reach the mappers that use them (the image differs).
Before the fix of vtkBCCGPURayCastMapper (its shader replacements were kept
on a raw pointer to the shader property of ParaView's per-mapper vtkVolume,
deleted on every Mapper change), returning to GPU Ray Casting was a SIGSEGV.
Needs an X display (run under xvfb-run). Exits non-zero on any failure.
"""
import itertools
import os
import sys

import numpy as np

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction,
                             GetOpacityTransferFunction, LoadPlugin, Render, SaveScreenshot, Show)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

PLUGIN, TEMP_DIR = sys.argv[1:3]
SIZE = [160, 160]
ARRAY = "f"
MAPPERS = ["GPU Ray Casting", "Texture Slicing", "Projected Tetrahedra", "CPU Ray Casting"]
# The volume covers about a third of the view.
MIN_COVERAGE = 0.05
# Largest per-channel difference (0-255) to a mapper's first image.
TOLERANCE = 1
OPACITY = [0.0, 0.0, 0.5, 0.0,
           0.3, 0.0, 0.5, 0.0,
           0.6, 0.8, 0.5, 0.0,
           1.0, 0.8, 0.5, 0.0]
CHANGED_OPACITY = [0.0, 0.0, 0.5, 0.0,
                   0.5, 0.0, 0.5, 0.0,
                   1.0, 1.0, 0.5, 0.0]

failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


def screenshot(view, name):
    """Renders, saves <TEMP_DIR>/<name>.png and returns it as an (h, w, 3) uint8 array."""
    path = os.path.join(TEMP_DIR, "TestBCCMapperSwitching-" + name + ".png")
    Render(view)
    SaveScreenshot(path, view, ImageResolution=SIZE, TransparentBackground=0)
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    w, h, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(h, w, -1)[:, :, :3].copy()


def coverage(pixels):
    return float(np.count_nonzero(np.any(pixels != 0, axis=2))) / (pixels.shape[0] * pixels.shape[1])


def max_difference(a, b):
    return int(np.max(np.abs(a.astype(np.int32) - b.astype(np.int32))))


LoadPlugin(PLUGIN, remote=False, ns=globals())
view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]

source = BCCAnalyticSource(FieldType="Marschner-Lobb", Dimensions=[16, 16, 32],
                           ScalarArrayName=ARRAY)
rep = Show(source, view)
rep.Representation = "BCC Volume"
rep.IsosurfaceValues = [0.7]
ColorBy(rep, ("POINTS", ARRAY))
lut = GetColorTransferFunction(ARRAY)
lut.ApplyPreset("Cool to Warm", True)
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(0.0, 1.0)
pwf = GetOpacityTransferFunction(ARRAY)
pwf.Points = OPACITY
reference_colours = list(lut.RGBPoints)
view.ResetCamera()
view.SMProxy.SynchronizeCameraProperties()
view.CameraPosition = [3.2, -4.4, 2.4]
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30.0

first = {}
frames = 0


def frame(mapper, label, compare=True):
    """Renders with `mapper`; checks that it draws and, for `compare`, that it equals its first image."""
    global frames
    frames += 1
    pixels = screenshot(view, "%02d" % (frames % 100))
    share = coverage(pixels)
    check(share > MIN_COVERAGE, "%s: %s draws the volume (%.1f%% non-background)"
          % (label, mapper, 100 * share))
    if compare:
        reference = first.setdefault(mapper, pixels)
        d = max_difference(pixels, reference)
        check(d <= TOLERANCE, "%s: %s gives its first image (max |dRGB| %d)" % (label, mapper, d))
    return pixels


def change_settings():
    rep.Scheme = "Quintic Box Spline"
    rep.BlendMode = "Isosurface"
    rep.Shade = 1
    pwf.Points = CHANGED_OPACITY
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.RescaleTransferFunction(0.0, 1.0)
    pwf.Points = CHANGED_OPACITY


def restore_settings():
    rep.Scheme = "Barycentric"
    rep.BlendMode = "Composite"
    rep.Shade = 0
    lut.RGBPoints = reference_colours
    pwf.Points = OPACITY


for a, b in itertools.permutations(MAPPERS, 2):
    label = "%s -> %s -> %s" % (a, b, a)
    rep.Mapper = a
    frame(a, label)
    rep.Mapper = b
    plain = frame(b, label)
    change_settings()
    changed = frame(b, label + ", changed settings", compare=False)
    check(max_difference(changed, plain) > TOLERANCE,
          "%s: the changed settings reach %s (max |dRGB| %d)" % (label, b, max_difference(changed, plain)))
    restore_settings()
    frame(b, label + ", settings restored")
    rep.Mapper = a
    frame(a, label)

check(sorted(first) == sorted(MAPPERS), "every mapper drew (%s)" % ", ".join(sorted(first)))
print("%d frames" % frames)
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
