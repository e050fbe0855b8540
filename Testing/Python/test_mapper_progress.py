"""The mappers' first frame reports its set-up (issue 18, "Progress and responsiveness").

Each of the four BCC mappers (a vtkAlgorithm) brackets the expensive work of a frame with
StartEvent and EndEvent, with ProgressEvents rising from 0 to exactly 1.0 in between and the
progress text naming the stage (vtkBCCVolumeMapperHelper::FrameProgress): the prefiltered
schemes' coefficients (the interpolator's own progress forwarded into the stage, one bar), the
samples' copies, gradient estimates, visibility structure, occupancy grid and texture upload.
A frame that rebuilds and uploads nothing reports nothing (the CPU ray caster reports the rays
it casts, every frame, as VTK's ray casters do, but no set-up); a scheme change, or new
samples, reports again.

A report is one StartEvent ... EndEvent span. The mapper's own pipeline pass (vtkVolume::Update
runs the mapper's executive whenever the mapper was modified, as for any VTK mapper) is a span
of its own with an empty progress text and no work; the tests look at the frame's span, the
one whose events name a stage.
"""
import pytest
from vtkmodules.vtkCommonCore import vtkCommand

import vtkbcc
from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401
                           marschner_lobb, point_camera, transfer_function)

Factory = vtkbcc.vtkBCCInterpolatorFactory
COEFFICIENTS = {"quintic-box-spline": "Computing the quintic box spline coefficients",
                "two-lattice-cubic-bspline":
                    "Computing the two-lattice cubic B-spline coefficients"}
# The prefiltered schemes (their Initialize solves for coefficients): BCC, and Cartesian ones
# that the CPU ray caster takes on Cartesian data.
PREFILTERED = ("quintic-box-spline", "quintic-box-spline-projection",
               "quintic-box-spline-projection-fir", "two-lattice-cubic-bspline")
CC_PREFILTERED = ("cc-cubic-bspline", "cc-cubic-bspline-projection")
DIMS = (14, 14, 28)


class Recorder:
    """The spans (StartEvent ... EndEvent) a mapper reports: lists of (progress, text)."""

    def __init__(self, mapper):
        self.spans = []
        self.open = False
        self.stray = []  # progress outside a span
        mapper.AddObserver(vtkCommand.StartEvent, self._start)
        mapper.AddObserver(vtkCommand.ProgressEvent, self._progress)
        mapper.AddObserver(vtkCommand.EndEvent, self._end)

    def _start(self, caller, event):
        assert not self.open, "StartEvent inside a span"
        self.spans.append([])
        self.open = True

    def _progress(self, caller, event):
        entry = (caller.GetProgress(), caller.GetProgressText())
        (self.spans[-1] if self.open else self.stray).append(entry)

    def _end(self, caller, event):
        assert self.open, "EndEvent without StartEvent"
        self.open = False
        assert caller.GetProgressText() in (None, ""), "the stage text outlives the frame"

    def take(self):
        """The spans reported since the last take(); every span closed, monotone in [0, 1]
        and ending at 1.0; no progress outside a span."""
        spans, self.spans = self.spans, []
        assert not self.open and not self.stray, self.stray
        for span in spans:
            values = [v for v, _ in span]
            assert values and values[0] == 0.0 and values[-1] == 1.0, span
            assert all(0.0 <= v <= 1.0 for v in values), span
            assert values == sorted(values), span
        return spans

    def frame_span(self):
        """The one span of the last frame that names stages (None when there is none)."""
        spans = [s for s in self.take() if any(text for _, text in s)]
        assert len(spans) <= 1, spans
        return spans[0] if spans else None


def texts(span):
    return [text for _, text in span]


def stage_values(span, text):
    return [v for v, t in span if t == text]


def scene(mapper, scheme=None, shade=False, lattice="bcc"):
    if scheme is not None:
        assert mapper.SetSchemeByName(scheme)
    dims = DIMS if lattice == "bcc" else (20, 20, 20)
    view = VolumeScene(marschner_lobb(lattice, dims), mapper, transfer_function(shade=shade), 48)
    point_camera(view.renderer.GetActiveCamera())
    return view, Recorder(mapper)


def gpu_mapper():
    return vtkbcc.vtkBCCGPURayCastMapper()


def slicing_mapper():
    return vtkbcc.vtkBCCTextureSlicingMapper()


@pytest.mark.parametrize("make", [gpu_mapper, slicing_mapper], ids=["gpu", "slicing"])
@pytest.mark.parametrize("scheme", sorted(COEFFICIENTS))
def test_gpu_mappers_report_the_coefficients_and_the_upload(make, scheme):
    view, recorder = scene(make(), scheme)
    view.window.Render()
    span = recorder.frame_span()
    assert span is not None
    stage = COEFFICIENTS[scheme]
    assert stage in texts(span) and "Uploading the volume texture" in texts(span), span
    # The prefilter's own progress moves inside the stage (forwarded, not restarted).
    inside = stage_values(span, stage)
    assert len(set(inside)) >= 4 and 0.0 < max(inside) < 1.0, span
    assert texts(span).index(stage) < texts(span).index("Uploading the volume texture")

    # Nothing changed: nothing reported (the mapper's pipeline does not run either).
    view.window.Render()
    assert recorder.take() == []

    # A scheme change computes other coefficients and uploads them: reported again.
    other = [s for s in sorted(COEFFICIENTS) if s != scheme][0]
    assert view.mapper.SetSchemeByName(other)
    view.window.Render()
    span = recorder.frame_span()
    assert span is not None and COEFFICIENTS[other] in texts(span), span
    assert stage not in texts(span)

    # A scheme without coefficients still loads its texture (the samples replace them).
    assert view.mapper.SetSchemeByName("barycentric")
    view.window.Render()
    span = recorder.frame_span()
    assert span is not None and "Uploading the volume texture" in texts(span), span
    assert not any(text in COEFFICIENTS.values() for text in texts(span)), span


@pytest.mark.parametrize("make", [gpu_mapper, slicing_mapper], ids=["gpu", "slicing"])
def test_new_samples_are_reported_again(make):
    view, recorder = scene(make(), "barycentric")
    view.window.Render()
    assert recorder.frame_span() is not None
    view.window.Render()
    assert recorder.take() == []
    view.volume.GetMapper().GetInput().GetPointData().GetScalars().Modified()
    view.window.Render()
    span = recorder.frame_span()
    assert span is not None and "Uploading the volume texture" in texts(span), span


@pytest.mark.parametrize("make", [gpu_mapper, slicing_mapper], ids=["gpu", "slicing"])
def test_cartesian_volumes_report_their_upload(make):
    view, recorder = scene(make(), lattice="cc")
    view.window.Render()
    span = recorder.frame_span()
    assert span is not None and "Uploading the volume texture" in texts(span), span
    view.window.Render()
    assert recorder.take() == []


def test_gpu_camera_change_reports_nothing():
    view, recorder = scene(gpu_mapper(), "quintic-box-spline")
    view.window.Render()
    assert recorder.frame_span() is not None
    view.renderer.GetActiveCamera().Azimuth(30)
    view.window.Render()
    assert recorder.take() == []


def test_projected_tetrahedra_report_the_structures_and_the_first_sort():
    view, recorder = scene(vtkbcc.vtkBCCProjectedTetrahedraMapper(), shade=True)
    view.window.Render()
    span = recorder.frame_span()
    assert span is not None
    for stage in ("Reading the samples", "Building the visibility structure",
                  "Estimating the gradients", "Sorting and drawing the tetrahedra"):
        assert stage in texts(span), (stage, span)
    assert texts(span)[-1] == "Sorting and drawing the tetrahedra"
    # The gradient filter's progress is forwarded into its stage.
    inside = stage_values(span, "Estimating the gradients")
    assert len(set(inside)) >= 3, span

    # A new view sorts again, but sets nothing up: nothing reported.
    view.renderer.GetActiveCamera().Azimuth(30)
    view.window.Render()
    assert recorder.take() == []

    # Another opacity function rebuilds the visibility structure only.
    view.volume.GetProperty().GetScalarOpacity().AddPoint(0.9, 0.1)
    view.window.Render()
    span = recorder.frame_span()
    assert span is not None and "Building the visibility structure" in texts(span), span
    assert "Reading the samples" not in texts(span)


@pytest.mark.parametrize("scheme", PREFILTERED + CC_PREFILTERED + ("barycentric",))
def test_cpu_ray_caster_reports_the_set_up_and_the_rays(scheme):
    lattice = "cc" if scheme in CC_PREFILTERED else "bcc"
    view, recorder = scene(vtkbcc.vtkBCCRayCastMapper(), scheme, lattice=lattice)
    view.window.Render()
    span = recorder.frame_span()
    assert span is not None
    stage = "Initializing the %s interpolator" % scheme
    assert texts(span)[0] == stage and texts(span)[-1] == "Casting rays", span
    if scheme in PREFILTERED + CC_PREFILTERED:
        inside = stage_values(span, stage)
        assert len(set(inside)) >= 4 and max(inside) < 1.0, span

    # Nothing changed: the rays are cast (and reported from 0 to 1.0), nothing is set up.
    view.window.Render()
    span = recorder.frame_span()
    assert span is not None and set(texts(span)) == {"Casting rays"}, span

    # A scheme change initializes the new interpolator.
    other = ("cc-catmull-rom" if lattice == "cc"
             else "quintic-box-spline" if scheme != "quintic-box-spline" else "barycentric")
    assert view.mapper.SetSchemeByName(other)
    view.window.Render()
    span = recorder.frame_span()
    assert span is not None and texts(span)[0] == "Initializing the %s interpolator" % other


def test_command_line_bar_draws_the_first_frame():
    """The command line's bar (vtkbcc.commands.TextProgress, what the benchmarks' scenes draw
    on a terminal) shows a frame's set-up, one line ending at 100%, and nothing for a frame
    that sets nothing up or for the mapper's own pipeline pass."""
    import io

    from vtkbcc.commands import TextProgress

    stream = io.StringIO()
    bar = TextProgress(True, stream=stream)
    view, _ = scene(gpu_mapper(), "quintic-box-spline")
    bar.observe_frames(view.mapper)
    view.window.Render()
    lines = [line.strip() for line in stream.getvalue().replace("\r", "\n").splitlines()
             if line.strip()]
    assert lines and all(line.startswith("first frame") for line in lines), lines
    assert lines[-1].split("]")[1].split()[0] == "100%", lines
    assert stream.getvalue().endswith("\n")
    drawn = stream.getvalue()
    view.renderer.GetActiveCamera().Azimuth(20)
    view.window.Render()
    assert stream.getvalue() == drawn
