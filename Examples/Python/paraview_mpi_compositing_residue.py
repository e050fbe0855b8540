"""The residue of ParaView's own parallel volume compositing, for comparison with
Testing/Python/test_mpi.py: stock ParaView's "Volume" representation on a Cartesian
Wavelet (48x48x40, split into pieces by ParaView), a translucent transfer function and an
oblique camera like the BCC test's, rendered serially and with MPI.

    xvfb-run -a pvbatch Examples/Python/paraview_mpi_compositing_residue.py serial.png
    xvfb-run -a mpirun -np 2 --oversubscribe [--allow-run-as-root] pvbatch --mpi \\
        Examples/Python/paraview_mpi_compositing_residue.py mpi.png
    /usr/bin/python3 Examples/Python/paraview_mpi_compositing_residue.py --compare serial.png mpi.png

After the output file, `--bcc-volume PLUGIN.so` shows the volume as the suite's "BCC Volume"
(GPU Ray Casting) instead (Testing/Python/test_mpi.py compares both).

The view's FXAA is off: with MPI, ParaView antialiases the composited image (volumes
included) but not a serial render's volumes (docs/lattice.md, "FXAA").

Measured on the 2-core development VM (ParaView 5.11, Mesa llvmpipe under Xvfb), 2 ranks:
stock "Volume" max 7/255, 0.23% of the pixels above 2/255, PSNR 55.2 dB (each piece's rays
start one step after its own box, so their samples are offset from the serial ray's);
"BCC Volume" max 3/255, no pixel above 2/255 of 57600, PSNR 57.6 dB.
"""
import math
import sys


def render(out, plugin=None):
    from paraview.simple import (ColorBy, LoadPlugin, CreateView, GetColorTransferFunction,
                                 GetOpacityTransferFunction, Render, SaveScreenshot, Show, Wavelet)

    if plugin:
        LoadPlugin(plugin, remote=False, ns=globals())
    source = Wavelet()
    source.WholeExtent = [0, 47, 0, 47, 0, 39]
    view = CreateView("RenderView")
    view.ViewSize = [240, 240]
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    # As Testing/Plugin/BCCPiecesRender.py: FXAA filters the composited image of an MPI run
    # (volumes included) but not a serial render's volumes.
    view.UseFXAA = 0
    rep = Show(source, view)
    rep.Representation = "BCC Volume" if plugin else "Volume"
    ColorBy(rep, ("POINTS", "RTData"))
    lut = GetColorTransferFunction("RTData")
    lut.ApplyPreset("Cool to Warm", True)
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(37.0, 277.0)
    GetOpacityTransferFunction("RTData").Points = [
        37.0, 0.02, 0.5, 0.0, 150.0, 0.05, 0.5, 0.0, 190.0, 0.35, 0.5, 0.0,
        230.0, 0.05, 0.5, 0.0, 277.0, 0.02, 0.5, 0.0]
    rep.ScalarOpacityUnitDistance = 2.0
    centre = [23.5, 23.5, 19.5]
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0] + 70.0, centre[1] - 95.0, centre[2] + 55.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    Render(view)
    SaveScreenshot(out, view, ImageResolution=[240, 240], TransparentBackground=0)


def compare(first, second):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOImage import vtkPNGReader

    def read(path):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        image = reader.GetOutput()
        nx, ny, _ = image.GetDimensions()
        pixels = vtk_to_numpy(image.GetPointData().GetScalars())
        return pixels.reshape(ny, nx, -1)[..., :3].astype(int)

    a, b = read(first), read(second)
    difference = np.abs(a - b).max(axis=-1)
    mse = np.mean((a - b) ** 2.0)
    psnr = math.inf if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse)
    print("max |d| %d/255, %.2f%% of pixels above 2/255, PSNR %.1f dB"
          % (difference.max(), 100.0 * (difference > 2).mean(), psnr))
    return difference.max(), (difference > 2).mean(), psnr


if __name__ == "__main__":
    if sys.argv[1] == "--compare":
        compare(sys.argv[2], sys.argv[3])
    else:
        render(sys.argv[1], sys.argv[3] if len(sys.argv) > 3 and sys.argv[2] == "--bcc-volume"
               else None)
