"""What the rendering tests share: the benchmarks' offscreen scene
(vtkbcc.benchmarks.harness.VolumeScene: one volume through one mapper) with a frame rendered
per read-back, its window closed after each test and a vtkTesting regression check against
Testing/Data/Baseline, and the fixtures that keep the X connection alive and close the windows.

Also what the GPU mappers' tests share: the transfer function, the orthographic oblique camera,
the Marschner-Lobb volume, the CPU ray caster's image of a scheme, and the harness's PSNR.

A test module imports ``VolumeScene`` and the two fixtures (``display_keeper``,
``close_windows``: importing them registers them with pytest in that module).
"""
import pytest

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkRenderingCore import (vtkActor, vtkColorTransferFunction, vtkPolyDataMapper,
                                         vtkRenderWindow, vtkVolumeProperty)
from vtkmodules.vtkTestingRendering import vtkTesting
import vtkbcc
from vtkbcc.benchmarks import harness
from vtkbcc.benchmarks.harness import psnr  # noqa: F401 (the tests' PSNR)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL render window)
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401

from conftest import DATA

_WINDOWS = []


@pytest.fixture(scope="module", autouse=True)
def display_keeper():
    """One window open for the whole module: an X server (Xvfb without -noreset) resets when
    its last client leaves, and a window opened during the reset fails ("bad X server
    connection")."""
    keeper = vtkRenderWindow()
    keeper.SetOffScreenRendering(1)
    keeper.SetSize(8, 8)
    keeper.Render()
    yield keeper


@pytest.fixture(autouse=True)
def close_windows(display_keeper):
    """Each window holds an X connection: close the scenes' windows after every test."""
    yield
    while _WINDOWS:
        _WINDOWS.pop().Finalize()


class VolumeScene(harness.VolumeScene):
    """The harness's offscreen ``size`` x ``size`` window with ``data`` drawn by ``mapper`` under
    ``prop`` (same arguments), closed after the test (``close_windows``)."""

    def __init__(self, data, mapper, prop, size):
        super().__init__(data, mapper, prop, size)
        _WINDOWS.append(self.window)

    def rgb(self):
        """Renders one frame; RGB in [0, 1], rows bottom-up like RenderToImage."""
        self.window.Render()
        return super().rgb()  # one frame per call (statistics are per frame)

    def regression(self, name, tmp_path, threshold=15.0):
        """vtkTesting's regression test of the window against Testing/Data/Baseline/``name``
        (the image of a failed run lands in ``tmp_path``)."""
        self.window.Render()
        testing = vtkTesting()
        for argument in ("-V", str(DATA / "Baseline" / name), "-T", str(tmp_path)):
            testing.AddArgument(argument)
        testing.SetRenderWindow(self.window)
        assert testing.RegressionTest(threshold) == vtkTesting.PASSED, "see %s" % tmp_path



def transfer_function(opacity=0.5, unit=0.05, shade=False, ramp=(0.3, 0.8)):
    """Blue-green-red over [0, 1]; opacity 0 below ramp[0], rising to `opacity` at ramp[1]
    and flat above; linear interpolation; Phong material for `shade`."""
    prop = vtkVolumeProperty()
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(0.0, 0.1, 0.2, 1.0)
    colour.AddRGBPoint(0.5, 0.2, 1.0, 0.3)
    colour.AddRGBPoint(1.0, 1.0, 0.3, 0.1)
    alpha = vtkPiecewiseFunction()
    alpha.AddPoint(0.0, 0.0)
    alpha.AddPoint(ramp[0], 0.0)
    alpha.AddPoint(ramp[1], opacity)
    alpha.AddPoint(1.0, opacity)
    prop.SetColor(colour)
    prop.SetScalarOpacity(alpha)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetInterpolationTypeToLinear()
    prop.SetShade(shade)
    prop.SetAmbient(0.3)
    prop.SetDiffuse(0.6)
    prop.SetSpecular(0.3)
    prop.SetSpecularPower(20.0)
    return prop


def point_camera(camera, direction=(-0.6, -0.5, -0.62), scale=1.5, up=(0, 0, 1)):
    """An orthographic camera at distance 4 looking along `direction` at the origin."""
    direction = np.asarray(direction, float) / np.linalg.norm(direction)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(*(-4.0 * direction))
    camera.SetViewUp(*up)
    camera.SetParallelProjection(1)
    camera.SetParallelScale(scale)
    camera.SetClippingRange(0.5, 10.0)
    return camera


def analytic_source(field, lattice="bcc", dims=(45, 45, 90), float_output=False,
                    linear_coefficients=None):
    """The updated vtkBCCAnalyticSource of `field` (a vtkBCCAnalyticField field type) on a BCC
    or Cartesian ("cc") lattice of `dims` filling [-1, 1]^3 (float samples when asked; the
    LINEAR field's (a, b, c, d) when given)."""
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetFieldType(field)
    if linear_coefficients is not None:
        source.GetField().SetLinearCoefficients(*linear_coefficients)
    if lattice == "bcc":
        source.SetLatticeToBCC()
    else:
        source.SetLatticeToCartesian()
    source.SetDimensions(*dims)
    if float_output:
        source.SetOutputScalarTypeToFloat()
    source.Update()
    return source


def linear_field(coefficients, lattice="bcc", dims=(45, 45, 90)):
    """a x + b y + c z + d (double samples) on a BCC or Cartesian lattice of `dims` filling
    [-1, 1]^3: every scheme's gradient is (a, b, c) there."""
    return analytic_source(vtkbcc.vtkBCCAnalyticField.LINEAR, lattice, dims,
                           linear_coefficients=coefficients).GetOutput()


def marschner_lobb(lattice="bcc", dims=(45, 45, 90)):
    """Marschner-Lobb sampled on a BCC or Cartesian ("cc") lattice of `dims` filling [-1, 1]^3."""
    return analytic_source(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB, lattice, dims).GetOutput()


def sphere_actor(radius, centre=(0.0, 0.0, 0.0), resolution=24, color=(1.0, 0.0, 1.0)):
    """An opaque polygonal sphere (geometry to mix with a volume in a scene)."""
    sphere = vtkSphereSource()
    sphere.SetRadius(radius)
    sphere.SetCenter(*centre)
    sphere.SetThetaResolution(resolution)
    sphere.SetPhiResolution(resolution)
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(sphere.GetOutputPort())
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*color)
    return actor


def gaussian_blobs(lattice="bcc", dims=(45, 45, 90), float_output=False):
    """The Gaussian blobs source (most of the box near 0: a CT-like transfer function leaves
    most bricks empty) on a BCC or Cartesian lattice of `dims`."""
    return analytic_source(vtkbcc.vtkBCCAnalyticField.GAUSSIAN_BLOBS, lattice, dims, float_output)


def with_odd_first_plane(bcc):
    """A copy of the BCC volume `bcc` moved one plane down in the extent (its first plane has
    an odd absolute index k, a secondary plane), at the same positions."""
    data = vtkbcc.vtkBCCImageData()
    data.DeepCopy(bcc)
    extent = data.GetExtent()
    origin = list(data.GetOrigin())
    data.SetExtent(extent[0], extent[1], extent[2], extent[3], extent[4] + 1, extent[5] + 1)
    origin[2] -= data.GetSpacing()[2]
    data.SetOrigin(origin)
    return data


def texture_slicer(mode="3d", render_mode="composite", scheme=None, spacing=None, skipping=None):
    """A vtkBCCTextureSlicingMapper for `mode` (3d, 2d, 2d-blend) and a render mode (composite,
    shaded, tone, pre-classified, pre-integrated, mip, minip, additive, isosurface); empty-space
    skipping as given (None: the mapper's default)."""
    mapper = vtkbcc.vtkBCCTextureSlicingMapper()
    if skipping is not None:
        mapper.SetEmptySpaceSkipping(skipping)
    if mode != "3d":
        mapper.SetModeTo2D()
    if mode == "2d-blend":
        mapper.MultiTextureBlendingOn()
    if spacing:
        mapper.SetSliceSpacing(spacing)
    if scheme:
        assert mapper.SetSchemeByName(scheme)
    if render_mode == "tone":
        mapper.ToneShadingOn()
    elif render_mode == "pre-classified":
        mapper.SetClassificationToPre()
    elif render_mode == "pre-integrated":
        mapper.SetClassificationToPreIntegration()
    elif render_mode == "mip":
        mapper.SetBlendModeToMaximumIntensity()
    elif render_mode == "minip":
        mapper.SetBlendModeToMinimumIntensity()
    elif render_mode == "additive":
        mapper.SetBlendModeToAdditive()
    elif render_mode == "isosurface":
        mapper.SetBlendModeToIsoSurface()
    return mapper


def ray_cast(data, prop, camera, scheme, step, size, rgba=False, gradient_source=None):
    """vtkBCCRayCastMapper's image of `data` with the factory scheme `scheme` at sample distance
    `step`: RGB clipped to [0, 1], or the premultiplied float RGBA for `rgba`; `gradient_source`
    (vtkBCCRayCastMapper.GradientSources) replaces the mapper's default (automatic)."""
    caster = vtkbcc.vtkBCCRayCastMapper()
    caster.SetInputData(data)
    caster.SetInterpolator(vtkbcc.vtkBCCInterpolatorFactory.NewByName(scheme))
    if gradient_source is not None:
        caster.SetGradientSource(gradient_source)
    caster.SetSampleDistance(step)
    image = caster.RenderToImage(camera, size, size, prop)
    assert image is not None
    out = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(size, size, 4)
    return out if rgba else np.clip(out[..., :3], 0.0, 1.0)
