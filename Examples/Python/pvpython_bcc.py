"""Rung 4 of the examples: the suite in ParaView's Python (pvpython / pvbatch).

    pvbatch Examples/Python/pvpython_bcc.py [path/to/BCCVolume.so [screenshot.png]]

Loads the BCCVolume plugin, resamples the Fuel dataset to the equivalent BCC
lattice (64^3 -> 45x45x90), estimates gradients on it, probes it along a line
with the quintic box spline, shows it with the "BCC Volume" representation
(GPU ray casting with the barycentric scheme, then texture slicing in 3D, then
projected tetrahedra, pre-integrated), saves a screenshot of each, and prints what came out. Without arguments the plugin is looked for where the README's
install puts it and the screenshot goes to the temporary directory. Rendering
needs an X display (xvfb-run -a pvbatch ...).
"""
import os
import sys

from paraview import servermanager
import tempfile

from paraview.simple import (ColorBy, CreateView, Delete, GetColorTransferFunction,
                             GetOpacityTransferFunction, Line, LoadPlugin, OpenDataFile, Render,
                             SaveScreenshot, Show)

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_PLUGIN = "/usr/local/lib/paraview-5.11/plugins/BCCVolume/BCCVolume.so"


def main(plugin, screenshot):
    # The plugin's proxies (ResampleToBCC, BCCToTetrahedra, BCCGradient,
    # BCCProbe, ...) appear in this module's namespace.
    LoadPlugin(plugin, remote=False, ns=globals())
    ResampleToBCC, BCCToTetrahedra, BCCGradient, BCCProbe = (
        globals()[name] for name in ("ResampleToBCC", "BCCToTetrahedra", "BCCGradient", "BCCProbe"))
    fuel = OpenDataFile(os.path.join(HERE, "..", "..", "Testing", "Data",
                                     "fuel_64x64x64_uint8.nhdr"))
    bcc = ResampleToBCC(Input=fuel)
    volume = servermanager.Fetch(bcc)
    print("Fuel resampled to BCC:", "x".join(map(str, volume.GetDimensions())),
          "samples, lattice description:",
          volume.GetFieldData().GetArray("BCCLattice") is not None)
    tetrahedra = servermanager.Fetch(BCCToTetrahedra(Input=bcc))
    print("Delaunay tetrahedra:", tetrahedra.GetNumberOfCells())
    gradient = servermanager.Fetch(BCCGradient(Input=bcc))
    magnitude = gradient.GetPointData().GetArray("GradientMagnitude")
    print("gradient magnitude range (central differences 3):", magnitude.GetRange())
    line = Line(Point1=[0, 0, 0], Point2=[63, 63, 63], Resolution=8)
    probe = BCCProbe(Input=line, Source=bcc)
    probe.Scheme = "Quintic Box Spline"
    probed = servermanager.Fetch(probe)
    values = probed.GetPointData().GetArray(0)
    print("quintic box spline along the diagonal:",
          " ".join("%.1f" % values.GetValue(n) for n in range(values.GetNumberOfTuples())))

    # Direct volume rendering of the BCC samples: the "BCC Volume"
    # representation, coloured by ParaView's transfer functions; by default
    # VTK's GPU ray caster reconstructing the lattice (vtkBCCGPURayCastMapper).
    view = CreateView("RenderView")
    view.ViewSize = [400, 400]
    view.OrientationAxesVisibility = 0
    shown = Show(bcc, view)
    shown.Representation = "BCC Volume"
    name = volume.GetPointData().GetScalars().GetName()
    ColorBy(shown, ("POINTS", name))
    GetColorTransferFunction(name).ApplyPreset("Cool to Warm", True)
    GetColorTransferFunction(name).RescaleTransferFunction(0.0, 255.0)
    GetOpacityTransferFunction(name).Points = [0, 0, 0.5, 0, 40, 0, 0.5, 0, 110, 0.6, 0.5, 0,
                                               255, 0.9, 0.5, 0]
    view.CameraFocalPoint = [31.5, 31.5, 31.5]
    view.CameraPosition = [160.0, -90.0, 130.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    Render(view)
    gpu_screenshot = os.path.splitext(screenshot)[0] + "_gpu.png"
    SaveScreenshot(gpu_screenshot, view, ImageResolution=[400, 400])
    print("BCC Volume (%s, %s): screenshot %s" % (shown.Mapper, shown.Scheme, gpu_screenshot))

    # Texture slicing, view-aligned slices reconstructing the lattice (vtkBCCTextureSlicingMapper).
    shown.Mapper = "Texture Slicing"
    shown.SlicingMode = "3D (view-aligned)"
    Render(view)
    slicing_screenshot = os.path.splitext(screenshot)[0] + "_slicing.png"
    SaveScreenshot(slicing_screenshot, view, ImageResolution=[400, 400])
    shown.UpdatePropertyInformation()
    print("BCC Volume (%s, %s): %.3f s per frame, screenshot %s" % (
        shown.Mapper, shown.SlicingMode, shown.GetPropertyValue("LastRenderTime"),
        slicing_screenshot))

    # The same with the lattice's tetrahedra (vtkBCCProjectedTetrahedraMapper).
    shown.Mapper = "Projected Tetrahedra"
    shown.OpticalModel = "Pre-Integrated"
    Render(view)
    SaveScreenshot(screenshot, view, ImageResolution=[400, 400])
    shown.UpdatePropertyInformation()
    print("BCC Volume: %d of %d tetrahedra visible, screenshot %s" % (
        shown.GetPropertyValue("NumberOfVisibleTetrahedra"),
        shown.GetPropertyValue("NumberOfTetrahedra"), screenshot))
    Delete(view)  # release the view's OpenGL context before the X connection goes
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else DEFAULT_PLUGIN,
                  sys.argv[2] if len(sys.argv) > 2 else
                  os.path.join(tempfile.gettempdir(), "fuel_bcc_volume.png")))
