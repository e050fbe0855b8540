"""vtkBCCRayCastMapper from Python: headless rendering and its basic properties."""

import numpy as np
import pytest
import vtkbcc
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkRenderingCore import vtkCamera, vtkColorTransferFunction, vtkVolumeProperty
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkbcc.benchmarks.harness import psnr


def _property(opacity_nodes):
    prop = vtkVolumeProperty()
    color = vtkColorTransferFunction()
    color.AddRGBPoint(0.0, 0.2, 0.3, 1.0)
    color.AddRGBPoint(1.0, 1.0, 0.8, 0.3)
    opacity = vtkPiecewiseFunction()
    for x, a in opacity_nodes:
        opacity.AddPoint(x, a)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(0.1)
    prop.ShadeOn()
    return prop


def _camera(direction=(-0.6, -0.5, -0.62), parallel=False):
    camera = vtkCamera()
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(*[-4.0 * d for d in direction])
    camera.SetViewUp(0, 1, 0) if direction[:2] == (0, 0) else camera.SetViewUp(0, 0, 1)
    camera.SetParallelProjection(parallel)
    camera.SetParallelScale(1.5)
    camera.SetClippingRange(0.5, 10.0)
    return camera


@pytest.fixture(scope="module")
def source():
    src = vtkbcc.vtkBCCAnalyticSource()
    src.SetFieldType(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB)
    src.SetDimensions(45, 45, 90)
    src.Update()
    return src


def _rgba(mapper, camera, prop, size=64):
    image = mapper.RenderToImage(camera, size, size, prop)
    assert image is not None
    assert image.GetDimensions() == (size, size, 1)
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(size, size, 4)


def test_headless_image_is_finite_premultiplied_and_close_to_ground_truth(source):
    prop = _property([(0.4, 0.0), (0.5, 0.6), (0.6, 0.0)])
    mapper = vtkbcc.vtkBCCRayCastMapper()
    mapper.SetInputData(source.GetOutput())
    image = _rgba(mapper, _camera(), prop)
    assert np.all(np.isfinite(image))
    assert image.min() >= 0.0 and image.max() <= 1.0
    assert image[..., 3].max() > 0.5
    # Premultiplied: no colour channel exceeds alpha.
    assert np.all(image[..., :3] <= image[..., 3:4] + 1e-6)
    truth = vtkbcc.vtkBCCRayCastMapper()
    truth.SetInputData(source.GetOutput())
    truth.SetAnalyticField(source.GetField())
    assert psnr(image, _rgba(truth, _camera(), prop)) > 25.0


def test_empty_transfer_function_is_transparent(source):
    mapper = vtkbcc.vtkBCCRayCastMapper()
    mapper.SetInputData(source.GetOutput())
    image = _rgba(mapper, _camera(), _property([]))
    assert image[..., 3].max() == 0.0


@pytest.mark.parametrize("direction", [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)])
@pytest.mark.parametrize("parallel", [False, True])
def test_degenerate_views_have_no_nan(source, direction, parallel):
    mapper = vtkbcc.vtkBCCRayCastMapper()
    mapper.SetInputData(source.GetOutput())
    image = _rgba(mapper, _camera(direction, parallel), _property([(-10, 0.02), (10, 0.02)]), 32)
    assert np.all(np.isfinite(image))
    assert image[16, 16, 3] > 0.0  # the central ray crosses the volume


def test_properties_and_bad_input(source):
    mapper = vtkbcc.vtkBCCRayCastMapper()
    assert mapper.GetEarlyRayTerminationThreshold() == pytest.approx(0.99)
    assert mapper.GetGradientArrayName() == "Gradient"
    mapper.SetInputData(source.GetOutput())
    spacing = source.GetOutput().GetSpacing()
    assert mapper.GetEffectiveSampleDistance() == pytest.approx(0.5 * spacing[0])
    mapper.SetSampleDistance(0.05)
    assert mapper.GetEffectiveSampleDistance() == pytest.approx(0.05)
    mapper.GlobalWarningDisplayOff()
    try:
        assert mapper.RenderToImage(_camera(), 0, 8, _property([])) is None
        assert mapper.RenderToImage(None, 8, 8, _property([])) is None
    finally:
        mapper.GlobalWarningDisplayOn()


def test_renders_the_selected_scalars_and_refuses_missing_ones(source):
    """The mapper's scalar selection (vtkBCCVolumeMapperHelper) decides what is reconstructed."""
    from vtkmodules.vtkCommonCore import vtkCommand, vtkFloatArray
    data = source.GetOutput().NewInstance()
    data.ShallowCopy(source.GetOutput())
    active = data.GetPointData().GetScalars()
    inverted = vtkFloatArray()
    inverted.SetName("inverted")
    inverted.SetNumberOfTuples(active.GetNumberOfTuples())
    for i in range(active.GetNumberOfTuples()):
        inverted.SetValue(i, 1.0 - active.GetValue(i))
    data.GetPointData().AddArray(inverted)
    prop = _property([(0.2, 0.0), (0.3, 0.6), (0.4, 0.0)])

    mapper = vtkbcc.vtkBCCRayCastMapper()
    mapper.SetInputData(data)
    default = _rgba(mapper, _camera(), prop, 32)
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectScalarArray("inverted")
    selected = _rgba(mapper, _camera(), prop, 32)
    only = data.NewInstance()
    only.ShallowCopy(data)
    only.GetPointData().SetActiveScalars("inverted")
    reference = vtkbcc.vtkBCCRayCastMapper()
    reference.SetInputData(only)
    assert np.array_equal(selected, _rgba(reference, _camera(), prop, 32))
    assert not np.array_equal(selected, default)

    errors = []
    mapper.SelectScalarArray("missing")
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda *args: errors.append(args))
    assert mapper.RenderToImage(_camera(), 8, 8, prop) is None
    assert errors


def test_scheme_is_chosen_as_on_the_gpu_mappers(source):
    """SetScheme / SetSchemeByName / GetSchemeName: the factory's numbering and names, as on
    vtkBCCGPURayCastMapper; the scheme draws what the factory's interpolator draws."""
    from vtkmodules.vtkCommonCore import vtkCommand
    factory = vtkbcc.vtkBCCInterpolatorFactory
    mapper = vtkbcc.vtkBCCRayCastMapper()
    gpu = vtkbcc.vtkBCCGPURayCastMapper()
    assert mapper.GetScheme() == gpu.GetScheme() == factory.BARYCENTRIC
    assert mapper.GetSchemeName() == gpu.GetSchemeName() == factory.GetSchemeName(factory.BARYCENTRIC)
    for scheme in range(factory.GetNumberOfSchemes()):
        mapper.SetScheme(scheme)
        gpu.SetScheme(scheme)
        assert mapper.GetScheme() == scheme
        assert mapper.GetSchemeName() == gpu.GetSchemeName() == factory.GetSchemeName(scheme)
    assert mapper.SetSchemeByName(factory.GetSchemeName(factory.COSINE_BSPLINE))
    assert mapper.GetScheme() == factory.COSINE_BSPLINE

    errors = []
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda *args: errors.append(args))
    assert not mapper.SetSchemeByName("no-such-scheme")
    mapper.SetScheme(factory.GetNumberOfSchemes())
    mapper.SetScheme(-1)
    assert len(errors) == 3
    assert mapper.GetScheme() == factory.COSINE_BSPLINE  # refusals keep the scheme

    prop = _property([(0.4, 0.0), (0.5, 0.6), (0.6, 0.0)])
    mapper.SetInputData(source.GetOutput())
    by_scheme = _rgba(mapper, _camera(), prop, 32)
    by_interpolator = vtkbcc.vtkBCCRayCastMapper()
    by_interpolator.SetInputData(source.GetOutput())
    by_interpolator.SetInterpolator(factory.NewByName(factory.GetSchemeName(factory.COSINE_BSPLINE)))
    assert np.array_equal(by_scheme, _rgba(by_interpolator, _camera(), prop, 32))
    mapper.SetScheme(factory.BARYCENTRIC)
    assert not np.array_equal(by_scheme, _rgba(mapper, _camera(), prop, 32))


def test_an_interpolator_of_ones_own_takes_precedence_over_the_scheme(source):
    factory = vtkbcc.vtkBCCInterpolatorFactory
    prop = _property([(0.4, 0.0), (0.5, 0.6), (0.6, 0.0)])
    mapper = vtkbcc.vtkBCCRayCastMapper()
    mapper.SetInputData(source.GetOutput())
    mapper.SetScheme(factory.NEAREST)
    nearest = _rgba(mapper, _camera(), prop, 32)
    mapper.SetScheme(factory.BARYCENTRIC)
    barycentric = _rgba(mapper, _camera(), prop, 32)
    assert not np.array_equal(nearest, barycentric)
    mapper.SetInterpolator(factory.NewByName(factory.GetSchemeName(factory.NEAREST)))
    assert mapper.GetScheme() == factory.BARYCENTRIC
    assert np.array_equal(_rgba(mapper, _camera(), prop, 32), nearest)
    mapper.SetInterpolator(None)
    assert np.array_equal(_rgba(mapper, _camera(), prop, 32), barycentric)


def test_bcc_schemes_draw_cartesian_inputs_trilinearly():
    """On a Cartesian input a BCC scheme draws as cc-trilinear (as the GPU ray caster draws
    Cartesian data); a Cartesian scheme on a BCC input is refused."""
    from vtkmodules.vtkCommonCore import vtkCommand
    from vtkmodules.vtkImagingCore import vtkRTAnalyticSource
    factory = vtkbcc.vtkBCCInterpolatorFactory
    wavelet = vtkRTAnalyticSource()
    wavelet.SetWholeExtent(-8, 8, -8, 8, -8, 8)
    wavelet.Update()
    image = wavelet.GetOutput()
    image.SetSpacing(0.1, 0.1, 0.1)
    prop = _property([(120.0, 0.0), (160.0, 0.5), (200.0, 0.0)])
    mapper = vtkbcc.vtkBCCRayCastMapper()
    mapper.SetInputData(image)
    mapper.SetScheme(factory.QUINTIC_BOX_SPLINE)
    trilinear = vtkbcc.vtkBCCRayCastMapper()
    trilinear.SetInputData(image)
    trilinear.SetScheme(factory.CC_TRILINEAR)
    drawn = _rgba(mapper, _camera(), prop, 32)
    assert drawn[..., 3].max() > 0.0
    assert np.array_equal(drawn, _rgba(trilinear, _camera(), prop, 32))

    src = vtkbcc.vtkBCCAnalyticSource()
    src.SetDimensions(9, 9, 18)
    src.Update()
    trilinear.SetInputData(src.GetOutput())
    errors = []
    trilinear.AddObserver(vtkCommand.ErrorEvent, lambda *args: errors.append(args))
    assert trilinear.RenderToImage(_camera(), 8, 8, prop) is None
    assert errors
