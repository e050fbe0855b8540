"""The quintic box spline's three GPU evaluations (vtkBCCGPURayCastMapper.QuinticEvaluation).

The sample-layout form (32 texel fetches cell by cell), the sub-lattice texel form (weights in
the sorted frame, 32 texel fetches) and the 16 hardware linear fetches reconstruct the same
function: their images agree to 8-bit rounding on every blend mode, shaded, with an odd first
plane and with empty-space skipping off. Point values: the MIP of a small random volume along
oblique rays agrees with the maximum of vtkBCCQuinticBoxSplineInterpolator.Evaluate along the
same rays (the reconstruction, not only the image, is the CPU kernel's). Needs a display (run
under xvfb-run).
"""
import numpy as np
import pytest
import vtkbcc
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkVolumeProperty

from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401 (fixtures)
                           marschner_lobb, point_camera, transfer_function, with_odd_first_plane)

Mapper = vtkbcc.vtkBCCGPURayCastMapper
FORMS = {"sample-layout": Mapper.QUINTIC_SAMPLE_LAYOUT,
         "texel-fetches": Mapper.QUINTIC_TEXEL_FETCHES,
         "linear-fetches": Mapper.QUINTIC_LINEAR_FETCHES}
SIZE = 160


@pytest.fixture(scope="module")
def bcc():
    return marschner_lobb()


def quintic_image(data, prop, form, mode="composite", skipping=True):
    mapper = Mapper()
    assert mapper.SetSchemeByName("quintic-box-spline")
    mapper.SetQuinticEvaluation(FORMS[form])
    mapper.SetEmptySpaceSkipping(skipping)
    if mode == "mip":
        mapper.SetBlendModeToMaximumIntensity()
    elif mode == "isosurface":
        mapper.SetBlendModeToIsoSurface()
        prop.GetIsoSurfaceValues().SetValue(0, 0.5)
    scene = VolumeScene(data, mapper, prop, SIZE)
    point_camera(scene.renderer.GetActiveCamera())
    return scene.rgb()


def test_the_default_is_the_sub_lattice_texel_form():
    assert Mapper().GetQuinticEvaluation() == Mapper.QUINTIC_TEXEL_FETCHES


@pytest.mark.parametrize("case", ["composite", "shaded", "mip", "isosurface", "odd-first-plane",
                                  "no-skipping"])
def test_the_three_forms_give_the_same_image(bcc, case):
    data = with_odd_first_plane(bcc) if case == "odd-first-plane" else bcc
    mode = case if case in ("mip", "isosurface") else "composite"
    images = {form: quintic_image(data, transfer_function(ramp=(0.45, 0.55),
                                                          shade=case in ("shaded", "isosurface")),
                                  form, mode, skipping=case != "no-skipping")
              for form in FORMS}
    reference = images["sample-layout"]
    assert reference.max() > 0.2  # something is drawn
    for form in ("texel-fetches", "linear-fetches"):
        assert np.abs(images[form] - reference).max() <= 2.0 / 255.0 + 1e-9, form


def test_switching_forms_on_one_mapper(bcc):
    """The uploaded texture follows the form (sub-lattice grids, samples' layout) and back."""
    prop = transfer_function(ramp=(0.45, 0.55))
    mapper = Mapper()
    mapper.SetSchemeByName("quintic-box-spline")
    scene = VolumeScene(bcc, mapper, prop, SIZE)
    point_camera(scene.renderer.GetActiveCamera())
    images = []
    for form in ("sample-layout", "linear-fetches", "sample-layout", "texel-fetches"):
        mapper.SetQuinticEvaluation(FORMS[form])
        images.append(scene.rgb())
    mapper.SetSchemeByName("barycentric")
    barycentric = scene.rgb()
    for image in images[1:]:
        assert np.abs(image - images[0]).max() <= 2.0 / 255.0 + 1e-9
    assert np.abs(barycentric - images[0]).max() > 10.0 / 255.0


def random_volume(dims=(12, 12, 24), seed=19):
    """A BCC volume of random samples under a Gaussian envelope (largest inside, small at the
    box), on [-1, 1]^3: its interpolating coefficients vary from site to site."""
    data = marschner_lobb(dims=dims)
    points = np.array([data.GetPoint(i) for i in range(data.GetNumberOfPoints())])
    rng = np.random.default_rng(seed)
    values = np.exp(-np.sum(points ** 2, axis=1) / 0.4) * (0.5 + 0.5 * rng.random(len(points)))
    array = numpy_to_vtk(values.astype(np.float32), deep=1)
    array.SetName("values")
    data.GetPointData().SetScalars(array)
    return data


def gray_mip_property(low, high):
    """Opaque grey ramp from `low` (black) to `high` (white)."""
    prop = vtkVolumeProperty()
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(low, 0.0, 0.0, 0.0)
    colour.AddRGBPoint(high, 1.0, 1.0, 1.0)
    opacity = vtkPiecewiseFunction()
    opacity.AddPoint(low, 1.0)
    opacity.AddPoint(high, 1.0)
    prop.SetColor(colour)
    prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear()
    return prop


def ray_maxima(interpolator, camera, size, bounds, step):
    """Per pixel (rows bottom-up) the largest value of `interpolator` on the pixel's
    orthographic ray at spacing `step`, over the part of the ray inside `bounds`."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints

    focal = np.array(camera.GetFocalPoint())
    forward = np.array(camera.GetDirectionOfProjection())
    right = np.cross(forward, camera.GetViewUp())
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    scale = camera.GetParallelScale()
    ndc = (2.0 * (np.arange(size) + 0.5) / size) - 1.0
    lo, hi = np.array(bounds[0::2]), np.array(bounds[1::2])
    reach = np.linalg.norm(hi - lo)
    t = np.arange(-reach, reach, step)
    maxima = np.full((size, size), -np.inf)
    for row, v in enumerate(ndc):
        origins = focal + scale * (ndc[:, None] * right + v * up)           # (size, 3)
        xyz = origins[:, None, :] + t[None, :, None] * forward              # (size, T, 3)
        inside = np.all((xyz >= lo) & (xyz <= hi), axis=2)
        points = vtkPoints()
        points.SetData(numpy_to_vtk(xyz.reshape(-1, 3).copy(), deep=1))
        values = vtkDoubleArray()
        interpolator.EvaluatePoints(points, values)
        from vtkmodules.util.numpy_support import vtk_to_numpy
        f = vtk_to_numpy(values).reshape(xyz.shape[:2])
        maxima[row] = np.where(inside, f, -np.inf).max(axis=1)
    return maxima


@pytest.mark.parametrize("form", sorted(FORMS))
def test_mip_equals_the_cpu_kernels_maximum_along_each_ray(form):
    """MIP reads the reconstruction back: with a fine ray step the GPU maximum along each ray
    is the CPU kernel's (vtkBCCQuinticBoxSplineInterpolator, interpolating prefilter) to 8-bit
    rounding plus the step's sampling error."""
    data = random_volume()
    spline = vtkbcc.vtkBCCQuinticBoxSplineInterpolator()
    spline.SetPrefilterToInterpolating()
    assert spline.Initialize(data)
    low, high = -0.2, 1.2
    size = 32
    mapper = Mapper()
    assert mapper.SetSchemeByName("quintic-box-spline")
    mapper.SetQuinticEvaluation(FORMS[form])
    mapper.SetBlendModeToMaximumIntensity()
    mapper.SetAutoAdjustSampleDistances(0)
    h = min(data.GetSpacing()[2], data.GetSpacing()[0] / np.sqrt(2.0))
    mapper.SetSampleDistance(h / 16.0)
    scene = VolumeScene(data, mapper, gray_mip_property(low, high), size)
    camera = point_camera(scene.renderer.GetActiveCamera(), scale=1.2)
    gpu = scene.rgb()[..., 0]
    bounds = mapper.GetBounds()
    cpu = (ray_maxima(spline, camera, size, bounds, h / 64.0) - low) / (high - low)
    hit = np.isfinite(cpu) & (cpu > 0.2)  # rays through the volume's middle
    assert hit.sum() > 200
    error = np.abs(gpu - np.clip(cpu, 0.0, 1.0))[hit]
    assert error.max() <= 2.0 / 255.0, (error.max() * 255, np.sort(error)[-5:] * 255)
