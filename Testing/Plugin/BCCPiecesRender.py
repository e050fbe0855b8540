"""pvbatch script of the MPI tests (TestBCCMPI.py drives it; not a test by itself).

Usage:
  pvbatch BCCPiecesRender.py <plugin .so> write <volume.sisl>
      writes a BCC Marschner-Lobb volume (BCC Analytic Source) as a sisl file;
  [mpirun -np N] pvbatch [--mpi] BCCPiecesRender.py <plugin .so> render <volume.sisl> <mapper> <out.png>
      reads the file with the BCC Sisl Reader (each rank reads its piece with ghost planes),
      shows it as "BCC Volume" with the given Mapper ("GPU Ray Casting", "Projected
      Tetrahedra", "CPU Ray Casting") on a translucent transfer function, from a fixed
      oblique camera, and saves a screenshot.
"""
import sys

from paraview.simple import (ColorBy, CreateView, GetColorTransferFunction,
                             GetOpacityTransferFunction, LoadPlugin, Render, SaveData,
                             SaveScreenshot, Show)

PLUGIN, MODE = sys.argv[1:3]
LoadPlugin(PLUGIN, remote=False, ns=globals())
# 24 x 24 x 40 samples: two pieces split along k at plane 19 (odd), three at 13 and 26.
DIMENSIONS = [24, 24, 40]
ARRAY = "f"
SIZE = [240, 240]

if MODE == "write":
    source = BCCAnalyticSource()  # noqa: F821 (defined by the plugin)
    source.Dimensions = DIMENSIONS
    SaveData(sys.argv[3], proxy=source)
    sys.exit(0)

FILE, MAPPER, OUTPUT = sys.argv[3:6]
reader = BCCSislReader(FileName=FILE)  # noqa: F821 (defined by the plugin)
# sisl's own geometry (spacing 2 2 1) and the array name below, not the sidecar
# that SaveData wrote beside the file: the camera is set for that geometry.
reader.UseSidecar = 0
reader.ScalarArrayName = ARRAY
reader.DataScalarType = "Float"  # BCC Analytic Source writes float32 (said, not inferred)
view = CreateView("RenderView")
view.ViewSize = SIZE
view.OrientationAxesVisibility = 0
if hasattr(view, "UseColorPaletteForBackground"):
    view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
# No FXAA: with MPI, VTK's vtkSynchronizedRenderers antialiases the composited image with
# FXAA, volumes included, while a serial render applies FXAA before the volumes are drawn
# (vtkOpenGLRenderer), so the two differ wherever the image has contrast (up to 26/255 here)
# whatever the pieces do. ParaView's default for UseFXAA comes from the user's settings.
view.UseFXAA = 0
rep = Show(reader, view)
rep.Representation = "BCC Volume"
rep.Mapper = MAPPER
ColorBy(rep, ("POINTS", ARRAY))
lut = GetColorTransferFunction(ARRAY)
lut.ApplyPreset("Cool to Warm", True)
lut.AutomaticRescaleRangeMode = "Never"
lut.RescaleTransferFunction(0.0, 1.0)
pwf = GetOpacityTransferFunction(ARRAY)
# Translucent everywhere, more in a band: every ray crosses the piece boundary
# through partly transparent material.
pwf.Points = [0.0, 0.02, 0.5, 0.0,
              0.45, 0.05, 0.5, 0.0,
              0.6, 0.35, 0.5, 0.0,
              0.75, 0.05, 0.5, 0.0,
              1.0, 0.02, 0.5, 0.0]
rep.ScalarOpacityUnitDistance = 2.0
view.ResetCamera()
view.SMProxy.SynchronizeCameraProperties()
# Oblique: the rays cross the boundary plane between the pieces at a slant.
centre = [24.5, 24.5, 19.5]
view.CameraFocalPoint = centre
view.CameraPosition = [centre[0] + 70.0, centre[1] - 95.0, centre[2] + 55.0]
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30.0
Render(view)
SaveScreenshot(OUTPUT, view, ImageResolution=SIZE, TransparentBackground=0)
print("BCCPiecesRender: wrote", OUTPUT)
