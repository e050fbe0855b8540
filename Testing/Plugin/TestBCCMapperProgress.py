"""pvbatch test: the "BCC Volume" representation's first frame moves ParaView's progress.

Usage: pvbatch TestBCCMapperProgress.py <plugin .so>

ParaView observes the progress of the VTK objects its proxies create (vtkSIProxy registers
them with vtkPVProgressHandler), not of the mappers a representation holds; the "BCC Volume"
representation forwards its mappers' first-frame progress (vtkBCCVolumeMapperHelper::
FrameProgress) as its own, so the progress handler (what drives the GUI's progress bar)
reports the stages by name while a frame sets up. For each mapper, the first render of a new
Marschner-Lobb volume with the quintic box spline and (but for the projected tetrahedra, which
have one scheme) a render after a scheme change must reach the handler with a stage's text; a
render with nothing changed but the camera must not, except for the CPU ray caster, which
reports its rays every frame. Needs an X display (run under xvfb-run). Exits non-zero on any failure.
"""
import sys

from paraview import servermanager
from paraview.simple import ColorBy, CreateView, Hide, LoadPlugin, Render, Show
from vtkmodules.vtkCommonCore import vtkCommand

PLUGIN = sys.argv[1]
#: per mapper, the stage its first frame must report. The handler drops events closer than its
#: interval, so a stage with only its first and last report (the projected tetrahedra's set-up
#: stages, each short on this volume) can be dropped under load: for that mapper any one of its
#: set-up stages is accepted (test_mapper_progress.py checks every stage on the mapper itself).
MAPPERS = {"GPU Ray Casting": {"Computing the quintic box spline coefficients"},
           "Texture Slicing": {"Computing the quintic box spline coefficients"},
           "Projected Tetrahedra": {"Reading the samples", "Building the visibility structure",
                                    "Estimating the gradients",
                                    "Building the pre-integration tables"},
           "CPU Ray Casting": {"Initializing the quintic-box-spline interpolator"}}

failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


LoadPlugin(PLUGIN, remote=False, ns=globals())
handler = servermanager.ActiveConnection.Session.GetProgressHandler()
handler.SetProgressInterval(0.01)  # the shortest: the stages of a small volume are short
seen = []
handler.AddObserver(vtkCommand.ProgressEvent,
                    lambda caller, event: seen.append((caller.GetLastProgressText(),
                                                       caller.GetLastProgress())))

view = CreateView("RenderView")
view.ViewSize = [96, 96]


def rendered(what):
    """The handler's reports (text, percent) during a render."""
    del seen[:]
    Render(view)
    check(all(0 <= p <= 100 for _, p in seen), "%s: the progress stays in [0, 100]" % what)
    return set(text for text, _ in seen)


for number, (mapper, stage) in enumerate(MAPPERS.items()):
    # New samples for each mapper: its first frame sets everything up.
    source = BCCAnalyticSource(FieldType="Marschner-Lobb", Dimensions=[32, 32, 64],
                               ScalarArrayName="f%d" % number)
    rep = Show(source, view)
    rep.Representation = "BCC Volume"
    rep.Mapper = mapper
    rep.Scheme = "Quintic Box Spline"
    ColorBy(rep, ("POINTS", "f%d" % number))
    view.ResetCamera()
    texts = rendered(mapper + ", first frame")
    check(bool(stage & texts), "%s: the first frame reports one of %s (got %s)"
          % (mapper, sorted(stage), sorted(texts)))
    view.CameraPosition = [3.0, -4.0, 2.5 + number]
    texts = rendered(mapper + ", new view")
    if mapper == "CPU Ray Casting":
        check(texts <= {"Casting rays"}, "%s: a new view reports its rays only (got %s)"
              % (mapper, sorted(texts)))
    else:
        check(not texts, "%s: a new view reports nothing (got %s)" % (mapper, sorted(texts)))
    if mapper != "Projected Tetrahedra":
        rep.Scheme = "Barycentric"
        rendered(mapper + ", barycentric")
        rep.Scheme = "Quintic Box Spline"
        texts = rendered(mapper + ", scheme change")
        check(bool(stage & texts), "%s: a scheme change reports one of %s again (got %s)"
              % (mapper, sorted(stage), sorted(texts)))
    Hide(source, view)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
