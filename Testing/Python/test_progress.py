"""Long set-ups report progress (issue 18, "Progress and responsiveness").

Initialize() of every reconstruction scheme sends vtkCommand ProgressEvent
from 0 to 1.0 (the prefiltered schemes also in between), and BCC To Tetrahedra
(vtkBCCImageDataToUnstructuredGrid) reports its passes up to 1.0.
"""
import pytest
from vtkmodules.vtkCommonCore import vtkCommand

import vtkbcc

Factory = vtkbcc.vtkBCCInterpolatorFactory
PREFILTERED = ("quintic-box-spline", "quintic-box-spline-projection",
               "quintic-box-spline-projection-fir", "two-lattice-cubic-bspline",
               "cc-cubic-bspline", "cc-cubic-bspline-projection")


def volume(lattice):
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetDimensions(*((12, 12, 24) if lattice == 0 else (16, 16, 16)))
    source.SetLattice(lattice)
    source.Update()
    return source.GetOutputDataObject(0)


@pytest.mark.parametrize("scheme", range(Factory.GetNumberOfSchemes()))
def test_initialize_reports_progress_to_one(scheme):
    name = Factory.GetSchemeName(scheme)
    interpolator = Factory.NewByName(name)
    values = []

    def observe(caller, event, calldata):
        values.append(calldata)
    observe.CallDataType = 11  # VTK_DOUBLE: the call data is a double*
    interpolator.AddObserver(vtkCommand.ProgressEvent, observe)
    assert interpolator.Initialize(volume(0 if Factory.IsBCCScheme(scheme) else 1))
    assert values, name
    assert values[0] == 0.0 and values[-1] == 1.0, (name, values)
    assert all(0.0 <= v <= 1.0 for v in values)
    assert values == sorted(values), (name, values)
    if name in PREFILTERED:
        assert any(0.0 < v < 1.0 for v in values), (name, values)


def test_refused_initialize_does_not_reach_one():
    interpolator = Factory.NewByName("barycentric")
    values = []

    def observe(caller, event, calldata):
        values.append(calldata)
    observe.CallDataType = 11
    interpolator.AddObserver(vtkCommand.ProgressEvent, observe)
    interpolator.SetComponent(3)  # the analytic volume has one component
    assert not interpolator.Initialize(volume(0))
    assert 1.0 not in values


def test_tetrahedra_conversion_reports_progress_to_one():
    converter = vtkbcc.vtkBCCImageDataToUnstructuredGrid()
    converter.SetInputData(volume(0))
    values = []
    converter.AddObserver(vtkCommand.ProgressEvent,
                          lambda caller, event: values.append(caller.GetProgress()))
    converter.Update()
    assert len(values) > 2 and values[-1] == 1.0
    assert values == sorted(values)


def filter_progress(algorithm):
    values = []
    algorithm.AddObserver(vtkCommand.ProgressEvent,
                          lambda caller, event: values.append(caller.GetProgress()))
    algorithm.Update()
    return values


def test_filters_forward_the_set_up_progress():
    """Probe, BCC -> CC resampling with a scheme, and the reconstruction gradient
    report the interpolator's set-up as the first half of their progress (so
    ParaView's progress bar moves during a prefilter) and end at 1.0."""
    from vtkmodules.vtkFiltersSources import vtkPointSource

    bcc = volume(0)
    points = vtkPointSource()
    points.SetRadius(0.5)
    points.SetNumberOfPoints(2000)
    probe = vtkbcc.vtkBCCProbeFilter()
    probe.SetInputConnection(points.GetOutputPort())
    probe.SetSourceData(bcc)
    probe.SetInterpolator(Factory.NewByName("quintic-box-spline"))
    resample = vtkbcc.vtkBCCResampleToCartesian()
    resample.SetInputData(bcc)
    resample.SetScheme(Factory.QUINTIC_BOX_SPLINE)
    gradient = vtkbcc.vtkBCCGradientFilter()
    gradient.SetInputData(bcc)
    gradient.SetMethod(gradient.RECONSTRUCTION)
    gradient.SetScheme(Factory.QUINTIC_BOX_SPLINE)
    for algorithm in (probe, resample, gradient):
        values = filter_progress(algorithm)
        name = algorithm.GetClassName()
        assert values[-1] == 1.0, (name, values)
        assert values == sorted(values), (name, values)
        assert any(0.0 < v < 0.5 for v in values) and 0.5 in values, (name, values)
