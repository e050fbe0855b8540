"""The shading defaults of every BCC mapper (docs/shading.md).

The documented defaults and their resolution per scheme; the CPU ray caster's automatic source
against the explicit ones and its Cartesian estimate against numpy's central differences; and,
on the Nucleon volume of Testing/Data resampled to BCC (a scan with flat and grooved surfaces),
the shaded images of each mapper's default against a fine reference (vtkBCCRayCastMapper with
the quintic box spline and its exact derivative at T/4): within a stated PSNR, and with less
cross-hatch (vtkbcc.benchmarks.harness.flat_region_roughness, the measure of
``python3 -m vtkbcc shading``) than the default each one replaced. Needs a display.
"""
import numpy as np
import pytest
import vtkbcc
from vtkbcc.benchmarks import harness
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty

from conftest import DATA
from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401 (fixtures)
                           psnr)

SIZE = 128
Factory = vtkbcc.vtkBCCInterpolatorFactory
CPU = vtkbcc.vtkBCCRayCastMapper
GPU = vtkbcc.vtkBCCGPURayCastMapper
Slicing = vtkbcc.vtkBCCTextureSlicingMapper
PT = vtkbcc.vtkBCCProjectedTetrahedraMapper


def test_documented_defaults():
    cpu = CPU()
    assert cpu.GetGradientSource() == CPU.GRADIENT_AUTOMATIC
    assert cpu.GetGradientMethod() == vtkbcc.vtkBCCGradientFilter.CENTRAL_DIFFERENCES_3
    assert cpu.GetGradientArrayName() == "Gradient"
    gpu = GPU()
    assert gpu.GetGradientSource() == GPU.AUTOMATIC
    continuous = {Factory.QUINTIC_BOX_SPLINE}
    for scheme in (Factory.NEAREST, Factory.BARYCENTRIC, Factory.ALTERNATING_SHEARED_TRILINEAR,
                   Factory.TRILINEAR_2, Factory.COSINE_BSPLINE, Factory.QUINTIC_BOX_SPLINE):
        expected = GPU.SCHEME_DERIVATIVE if scheme in continuous else GPU.CENTRAL_DIFFERENCES
        assert gpu.GetEffectiveGradientSource(scheme) == expected, scheme
    gpu.SetGradientSourceToSchemeDerivative()
    assert gpu.GetEffectiveGradientSource(Factory.BARYCENTRIC) == GPU.SCHEME_DERIVATIVE
    slicing = Slicing()
    assert slicing.GetGradientSource() == Slicing.AUTOMATIC
    assert slicing.GetEffectiveGradientSource(True, slicing.GetScheme()) == Slicing.GRADIENT_TEXTURE
    assert slicing.GetEffectiveGradientSource(True, Factory.QUINTIC_BOX_SPLINE) == \
        Slicing.SCHEME_DERIVATIVE
    # Cartesian volumes are sliced trilinearly whatever the scheme: the texture.
    assert slicing.GetEffectiveGradientSource(False, Factory.QUINTIC_BOX_SPLINE) == \
        Slicing.GRADIENT_TEXTURE
    assert PT().GetGradientMethod() == vtkbcc.vtkBCCGradientFilter.CENTRAL_DIFFERENCES_3


# ----------------------------------------------------------------------------
# The CPU ray caster's gradient sources
def _surface_property(low, high, unit, threshold=0.3):
    prop = vtkVolumeProperty()
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(low, 0.9, 0.75, 0.6)
    colour.AddRGBPoint(high, 1.0, 1.0, 0.95)
    alpha = vtkPiecewiseFunction()
    r = high - low
    alpha.AddPoint(low, 0.0)
    alpha.AddPoint(low + threshold * r, 0.0)
    alpha.AddPoint(low + (threshold + 0.05) * r, 0.8)
    alpha.AddPoint(high, 0.8)
    prop.SetColor(colour)
    prop.SetScalarOpacity(alpha)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOn()
    prop.SetAmbient(0.2)
    prop.SetDiffuse(0.7)
    prop.SetSpecular(0.3)
    prop.SetSpecularPower(20.0)
    return prop


@pytest.fixture(scope="module")
def nucleon():
    """(Cartesian Nucleon 41^3, its trilinear resampling to BCC 28x28x57)."""
    return harness.data_volumes(str(DATA), "nucleon_41x41x41_uint8.nhdr")


def _lattice_constant(volume):
    s = volume.GetSpacing()
    return min(s[0], s[1], 2.0 * s[2]) if vtkbcc.is_bcc(volume) else min(s)


def _scene_setup(volume):
    low, high = volume.GetPointData().GetScalars().GetRange()
    T = _lattice_constant(volume)
    return (_surface_property(low, high, 0.5 * T),
            harness.orthographic_camera(volume.GetBounds(), harness.OBLIQUE_VIEW), T)


def _cpu_image(volume, scheme=None, source=None, step=0.5, method=None, size=SIZE):
    prop, camera, T = _scene_setup(volume)
    mapper = CPU()
    mapper.SetInputData(volume)
    if scheme:
        mapper.SetInterpolator(Factory.NewByName(scheme))
    if source is not None:
        mapper.SetGradientSource(source)
    if method is not None:
        mapper.SetGradientMethod(method)
    mapper.SetSampleDistance(step * T)
    return harness.render_to_image(mapper, camera, size, prop)[0]


def _with_gradient(volume, gradient):
    copy = vtkImageData()
    copy.ShallowCopy(volume)
    array = numpy_to_vtk(np.ascontiguousarray(gradient, dtype=np.float64), deep=True)
    array.SetName("Gradient")
    copy.GetPointData().AddArray(array)
    return copy


def test_cpu_automatic_resolves_per_scheme_and_input(nucleon):
    _, bcc = nucleon
    automatic = _cpu_image(bcc)
    # Barycentric (the default scheme): the CD3 estimate at the samples.
    assert np.array_equal(automatic, _cpu_image(bcc, source=CPU.GRADIENT_FROM_ESTIMATE))
    assert not np.array_equal(automatic, _cpu_image(bcc, source=CPU.GRADIENT_FROM_INTERPOLATOR))
    # The estimate is vtkBCCGradientFilter's, reconstructed barycentrically like an input array.
    gradient = vtkbcc.vtkBCCGradientFilter()
    gradient.SetInputData(bcc)
    gradient.Update()
    with_array = gradient.GetOutput()
    assert np.array_equal(automatic, _cpu_image(with_array, source=CPU.GRADIENT_FROM_ARRAY))
    # GradientMethod is honoured.
    sobel = _cpu_image(bcc, source=CPU.GRADIENT_FROM_ESTIMATE,
                       method=vtkbcc.vtkBCCGradientFilter.SOBEL)
    assert not np.array_equal(automatic, sobel)
    # The quintic box spline: its own (continuous) derivative.
    assert np.array_equal(_cpu_image(bcc, "quintic-box-spline"),
                          _cpu_image(bcc, "quintic-box-spline", CPU.GRADIENT_FROM_INTERPOLATOR))
    # An input with a "Gradient" array: the array, whatever the scheme.
    zero = _with_gradient(bcc, np.zeros((bcc.GetNumberOfPoints(), 3)))
    assert np.array_equal(_cpu_image(zero), _cpu_image(zero, source=CPU.GRADIENT_FROM_ARRAY))
    assert not np.array_equal(_cpu_image(zero), automatic)


def test_cpu_cartesian_estimate_is_central_differences(nucleon):
    """On Cartesian data the estimate is central differences (one-sided at the border), here
    against numpy.gradient handed over as an array."""
    cc, _ = nucleon
    dims = cc.GetDimensions()
    values = vtk_to_numpy(cc.GetPointData().GetScalars()).astype(float).reshape(dims[::-1])
    spacing = cc.GetSpacing()
    gz, gy, gx = np.gradient(values, spacing[2], spacing[1], spacing[0])
    gradient = np.stack([gx.ravel(), gy.ravel(), gz.ravel()], axis=1)
    estimate = _cpu_image(cc, source=CPU.GRADIENT_FROM_ESTIMATE)
    given = _cpu_image(_with_gradient(cc, gradient), source=CPU.GRADIENT_FROM_ARRAY)
    assert np.max(np.abs(estimate - given)) < 1e-4
    assert np.array_equal(_cpu_image(cc), estimate)  # cc-trilinear: automatic = estimate


# ----------------------------------------------------------------------------
# Images of the defaults against the fine reference
@pytest.fixture(scope="module")
def reference(nucleon):
    """The fine reference: quintic box spline with its exact derivative at T/4."""
    _, bcc = nucleon
    return _cpu_image(bcc, "quintic-box-spline", CPU.GRADIENT_FROM_INTERPOLATOR, step=0.25)


def _gl_image(volume, mapper):
    prop, camera, T = _scene_setup(volume)
    if isinstance(mapper, GPU):
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(0.5 * T)
    scene = VolumeScene(volume, mapper, prop, SIZE)
    scene.renderer.GetActiveCamera().DeepCopy(camera)
    return scene.rgb()


def _mapper(kind, source=None):
    mapper = {"gpu": GPU, "slicing": Slicing, "pt": PT}[kind]()
    if source is not None:
        mapper.SetGradientSource(source)
    return mapper


#: (mapper, old default's gradient source, PSNR the default reaches (dB), measured 2026-12:
#: CPU 56.0 / old 48.1, GPU 32.9 / 32.9 (GPU and CPU images differ by their sampling),
#: slicing 53.4 / 44.0, projected tetrahedra 53.4 (CD3 was already its default))
CASES = [("cpu", CPU.GRADIENT_FROM_INTERPOLATOR, 52.0),
         ("gpu", GPU.SCHEME_DERIVATIVE, 31.0),
         ("slicing", Slicing.SCHEME_DERIVATIVE, 50.0),
         ("pt", None, 50.0)]


@pytest.mark.parametrize("kind,old_source,min_psnr", CASES, ids=[c[0] for c in CASES])
def test_default_shading_is_clean(nucleon, reference, kind, old_source, min_psnr):
    """The default's image is within `min_psnr` of the fine reference, and its cross-hatch over
    the flat region is below 0.4% of full scale and under 60% of the old default's (measured:
    0.25% against 0.70-1.08%)."""
    _, bcc = nucleon
    if kind == "cpu":
        image = _cpu_image(bcc)
        old = _cpu_image(bcc, source=old_source)
    else:
        image = _gl_image(bcc, _mapper(kind))
        old = None if old_source is None else _gl_image(bcc, _mapper(kind, old_source))
    hatch = harness.flat_region_roughness(image, reference)
    assert psnr(image, reference) >= min_psnr
    assert hatch < 0.4
    if old is not None:
        old_hatch = harness.flat_region_roughness(old, reference)
        assert hatch < 0.6 * old_hatch, (hatch, old_hatch)
        assert psnr(image, reference) >= psnr(old, reference) - 0.1


def test_cross_hatch_measure_sees_the_cells(nucleon, reference):
    """The measure itself: zero for the reference, and the barycentric derivative's
    cross-hatch raises it well above the smooth quintic image at the same sample distance."""
    _, bcc = nucleon
    assert harness.flat_region_roughness(reference, reference) == 0.0
    smooth = harness.flat_region_roughness(_cpu_image(bcc, "quintic-box-spline"), reference)
    hatched = harness.flat_region_roughness(
        _cpu_image(bcc, source=CPU.GRADIENT_FROM_INTERPOLATOR), reference)
    assert hatched > 2.5 * smooth
