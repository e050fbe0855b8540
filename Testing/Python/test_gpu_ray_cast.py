"""vtkBCCGPURayCastMapper from Python (VTK's GPU ray caster on BCC volumes).

Agreement of every GLSL scheme with the CPU ray caster's scheme of the same
name (and not with the others); the lattice reading beats the Cartesian one;
regression images (baselines in Testing/Data/Baseline) of VTK's blend modes,
shading, cropping and clipping on a BCC volume; opaque geometry in front; the
BCC bounds, the lattice sample distance, plain image data carrying the lattice
description, and the refusals. Needs a display (run under xvfb-run).
"""
import math

import numpy as np
import pytest
import vtkbcc
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction, vtkPlane
from vtkmodules.vtkRenderingCore import vtkVolumeProperty
from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper

from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401 (fixtures)
                           point_camera, transfer_function,
                           marschner_lobb, psnr, sphere_actor)
from volume_scenes import ray_cast as shared_ray_cast

SIZE = 160
SCHEMES = ["alternating-sheared-trilinear", "nearest", "barycentric", "trilinear-2",
           "cosine-bspline", "quintic-box-spline"]


class Scene(VolumeScene):
    """The oblique view of the BCC volume through vtkBCCGPURayCastMapper (or `mapper`)."""

    def __init__(self, data, prop, mapper=None, size=SIZE):
        super().__init__(data, mapper or vtkbcc.vtkBCCGPURayCastMapper(), prop, size)
        point_camera(self.renderer.GetActiveCamera())


def ray_cast(data, prop, camera, scheme, step, size=SIZE, rgba=False, gradient_source=None):
    return shared_ray_cast(data, prop, camera, scheme, step, size, rgba, gradient_source)


#: the CPU ray caster's exact derivative of the scheme (its default is automatic)
CPU_DERIVATIVE = vtkbcc.vtkBCCRayCastMapper.GRADIENT_FROM_INTERPOLATOR


@pytest.fixture(scope="module")
def bcc():
    return marschner_lobb()


@pytest.fixture(scope="module")
def agreement(bcc):
    """PSNR of the GPU image of each scheme (first key) against the CPU ray caster's image of
    each scheme (second key), same camera, transfer function and sample distance."""
    prop = transfer_function(ramp=(0.45, 0.55))
    gpu = {}
    for name in SCHEMES:
        scene = Scene(bcc, prop, size=256)
        assert scene.mapper.SetSchemeByName(name)
        gpu[name] = scene.rgb()
        step = scene.mapper.GetLastSampleDistance()
        camera = scene.renderer.GetActiveCamera()
    cpu = {name: ray_cast(bcc, prop, camera, name, step, size=256) for name in SCHEMES}
    return {(g, c): psnr(gpu[g], cpu[c]) for g in SCHEMES for c in SCHEMES}


@pytest.mark.parametrize("scheme", SCHEMES)
def test_each_scheme_agrees_with_the_cpu_scheme_of_its_name(agreement, scheme):
    """The GLSL scheme's image is closest to the CPU ray caster's image of the same scheme
    (the residual is the two casters' different sample positions along the rays)."""
    row = {k[1]: round(v, 1) for k, v in agreement.items() if k[0] == scheme}
    own = agreement[(scheme, scheme)]
    others = max(agreement[(scheme, other)] for other in SCHEMES if other != scheme)
    assert own > 30.0, row
    assert own >= others, row


def test_the_lattice_reading_beats_the_cartesian_reading(bcc):
    """Stock VTK on the same samples read as Cartesian is further from the BCC truth."""
    prop = transfer_function()
    ours = Scene(bcc, prop)
    ours_rgb = ours.rgb()
    camera = ours.renderer.GetActiveCamera()
    step = ours.mapper.GetLastSampleDistance()
    cartesian = vtkImageData()
    cartesian.ShallowCopy(bcc)
    vtkbcc.vtkBCCImageData.RemoveLatticeDescription(cartesian)
    stock = vtkOpenGLGPUVolumeRayCastMapper()
    stock.SetAutoAdjustSampleDistances(0)
    stock.SetSampleDistance(step)
    stock_rgb = Scene(cartesian, prop, mapper=stock).rgb()
    truth = ray_cast(bcc, prop, camera, "barycentric", step)
    assert psnr(ours_rgb, truth) > psnr(stock_rgb, truth) + 3.0


def test_bounds_and_sample_distance_come_from_the_lattice(bcc):
    scene = Scene(bcc, transfer_function())
    scene.rgb()
    view = vtkbcc.vtkBCCImageData.GetBCCView(bcc)
    assert scene.mapper.GetBounds() == pytest.approx(view.GetBounds())
    cartesian = vtkImageData()
    cartesian.ShallowCopy(bcc)
    vtkbcc.vtkBCCImageData.RemoveLatticeDescription(cartesian)
    assert view.GetBounds()[1] > cartesian.GetBounds()[1]  # the +T/2 strip of the odd planes
    t = bcc.GetSpacing()[0]
    assert scene.mapper.GetLastSampleDistance() == pytest.approx(t / math.sqrt(2.0), rel=1e-6)
    scene.mapper.SetAutoAdjustSampleDistances(0)
    scene.mapper.SetSampleDistance(0.01)
    scene.rgb()
    assert scene.mapper.GetLastSampleDistance() == pytest.approx(0.01)


def test_plain_image_data_with_the_description_renders_as_bcc(bcc):
    prop = transfer_function()
    plain = vtkImageData()
    plain.ShallowCopy(bcc)
    assert vtkbcc.vtkBCCImageData.HasLatticeDescription(plain)
    assert np.array_equal(Scene(bcc, prop).rgb(), Scene(plain, prop).rgb())


def test_the_full_strip_of_odd_planes_is_drawn(bcc):
    """Looking down z, the +x strip that only odd planes reach (T/2 beyond the primary
    lattice's last column, up to the BCC bound x = 1) is drawn, and nothing beyond the
    samples' box is: the image's right edge lies within a pixel of x = 1."""
    prop = transfer_function(opacity=1.0)
    scene = Scene(bcc, prop, size=200)
    camera = point_camera(scene.renderer.GetActiveCamera(), direction=(0, 0, -1), scale=1.2)
    camera.SetViewUp(0, 1, 0)
    rgb = scene.rgb()
    covered = rgb.sum(axis=2) > 0.02
    columns = np.nonzero(covered.any(axis=0))[0]
    pixel = 2.4 / 200
    right_edge = -1.2 + (columns.max() + 1) * pixel
    primary_last = bcc.GetOrigin()[0] + (bcc.GetDimensions()[0] - 1) * bcc.GetSpacing()[0]
    bcc_bound = bcc.GetBounds()[1]
    assert bcc_bound == pytest.approx(primary_last + 0.5 * bcc.GetSpacing()[0])
    assert bcc_bound - pixel < right_edge <= bcc_bound + pixel


@pytest.mark.parametrize("mode", ["composite", "mip", "minip", "additive", "isosurface",
                                  "composite-shaded"])
def test_regression_image_of_each_blend_mode(bcc, tmp_path, mode):
    prop = transfer_function(shade=mode in ("composite-shaded", "isosurface"))
    scene = Scene(bcc, prop, size=200)
    mapper = scene.mapper
    if mode == "mip":
        mapper.SetBlendModeToMaximumIntensity()
    elif mode == "minip":
        mapper.SetBlendModeToMinimumIntensity()
    elif mode == "additive":
        mapper.SetBlendModeToAdditive()
        prop.SetScalarOpacityUnitDistance(2.0)
    elif mode == "isosurface":
        mapper.SetBlendModeToIsoSurface()
        prop.GetIsoSurfaceValues().SetValue(0, 0.5)
    scene.regression("test_gpu_ray_cast_%s.png" % mode, tmp_path)


def test_blend_modes_give_different_images(bcc):
    """The regression baselines can fail: the modes differ well beyond 8-bit noise."""
    images = {}
    for mode in ("composite", "mip", "minip", "isosurface"):
        scene = Scene(bcc, transfer_function(shade=mode == "isosurface"))
        getattr(scene.mapper, {"composite": "SetBlendModeToComposite",
                               "mip": "SetBlendModeToMaximumIntensity",
                               "minip": "SetBlendModeToMinimumIntensity",
                               "isosurface": "SetBlendModeToIsoSurface"}[mode])()
        scene.volume.GetProperty().GetIsoSurfaceValues().SetValue(0, 0.5)
        images[mode] = scene.rgb()
    names = sorted(images)
    for i, a in enumerate(names):
        for b in names[i + 1:]:
            assert psnr(images[a], images[b]) < 30.0, (a, b)


def test_shaded_scheme_derivative_agrees_with_the_cpu_shading(bcc):
    """The exact scheme gradient on the GPU shades like the CPU ray caster's exact derivative,
    and like VTK's central differences of the same reconstruction."""
    prop = transfer_function(shade=True)
    scene = Scene(bcc, prop)
    scene.mapper.SetSchemeByName("barycentric")
    scene.mapper.SetGradientSourceToSchemeDerivative()
    exact = scene.rgb()
    scene.mapper.SetGradientSourceToCentralDifferences()
    central = scene.rgb()
    truth = ray_cast(bcc, prop, scene.renderer.GetActiveCamera(), "barycentric",
                     scene.mapper.GetLastSampleDistance(), gradient_source=CPU_DERIVATIVE)
    assert psnr(exact, truth) > 27.0
    assert psnr(exact, central) > 27.0


def test_cropping_and_clipping_planes_remove_their_half(bcc, tmp_path):
    prop = transfer_function(opacity=1.0)
    full = Scene(bcc, prop).rgb()
    cropped = Scene(bcc, prop)
    cropped.mapper.CroppingOn()
    cropped.mapper.SetCroppingRegionPlanes(-1.0, 0.0, -1.0, 1.1, -1.0, 1.0)
    cropped.mapper.SetCroppingRegionFlagsToSubVolume()
    cropped_rgb = cropped.rgb()
    clipped = Scene(bcc, prop)
    plane = vtkPlane()
    plane.SetOrigin(0, 0, 0)
    plane.SetNormal(-1, 0, 0)  # keeps x < 0
    clipped.mapper.AddClippingPlane(plane)
    clipped_rgb = clipped.rgb()
    lit = lambda rgb: float((rgb.sum(axis=2) > 0.05).mean())
    for rgb in (cropped_rgb, clipped_rgb):
        assert 0.2 * lit(full) < lit(rgb) < 0.8 * lit(full)
    assert psnr(cropped_rgb, clipped_rgb) > 25.0  # the same half, two VTK features


def test_opaque_geometry_in_front_hides_the_volume(bcc):
    scene = Scene(bcc, transfer_function(opacity=1.0))
    # vtkSphereSource's default resolution.
    actor = sphere_actor(0.2, 0.6 * np.asarray(scene.renderer.GetActiveCamera().GetPosition()),
                         resolution=8, color=(1, 0, 0))
    actor.GetProperty().SetAmbient(1.0)
    actor.GetProperty().SetDiffuse(0.0)
    scene.renderer.AddActor(actor)
    rgb = scene.rgb()
    centre = rgb[SIZE // 2, SIZE // 2]
    assert centre == pytest.approx([1.0, 0.0, 0.0], abs=1.0 / 255)


def _errors(mapper):
    messages = []
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: messages.append(event))
    return messages


def test_refusals_are_errors(bcc):
    scene = Scene(bcc, transfer_function())
    errors = _errors(scene.mapper)
    scene.mapper.SetSchemeByName("bilinear")  # no GPU form
    scene.rgb()
    assert errors
    assert not vtkbcc.vtkBCCGPURayCastMapper.IsSchemeSupported(
        vtkbcc.vtkBCCInterpolatorFactory.BILINEAR)
    errors.clear()
    scene.mapper.SetPartitions(2, 1, 1)
    assert errors
    errors.clear()
    assert not scene.mapper.SetSchemeByName("no-such-scheme")
    assert errors


def test_one_plane_bcc_volume_is_refused():
    thin = marschner_lobb(dims=(8, 8, 1))
    scene = Scene(thin, transfer_function())
    errors = _errors(scene.mapper)
    rgb = scene.rgb()
    assert errors
    assert np.isfinite(rgb).all()


def test_cartesian_input_renders_as_the_superclass():
    cc = marschner_lobb("cc", (32, 32, 32))
    prop = transfer_function()
    ours = Scene(cc, prop).rgb()
    stock = Scene(cc, prop, mapper=vtkOpenGLGPUVolumeRayCastMapper()).rgb()
    assert np.array_equal(ours, stock)


def test_odd_first_plane_keeps_its_parity(bcc):
    """A piece starting at plane k = 1 (VTK rebases extents to 0): the first plane stays an odd
    (secondary) plane. Against the CPU ray caster on the same piece, and a copy whose
    extent is renumbered from 0 (parity lost) that must look different."""
    dims = bcc.GetDimensions()
    values = vtk_to_numpy(bcc.GetPointData().GetScalars()).reshape(dims[2], dims[1], dims[0])
    from vtkmodules.util.numpy_support import numpy_to_vtk

    def piece(first_k):
        image = vtkImageData()
        image.SetExtent(0, dims[0] - 1, 0, dims[1] - 1, first_k, first_k + dims[2] - 2)
        origin = list(bcc.GetOrigin())
        origin[2] += (1 - first_k) * bcc.GetSpacing()[2]  # plane 1 of the volume at its place
        image.SetOrigin(origin)
        image.SetSpacing(bcc.GetSpacing())
        array = numpy_to_vtk(values[1:].ravel().copy(), deep=1)
        array.SetName("values")
        image.GetPointData().SetScalars(array)
        vtkbcc.vtkBCCImageData.AddLatticeDescription(image)
        return image

    prop = transfer_function()
    odd, renumbered = piece(1), piece(0)
    # Above plane 2 the piece reconstructs what the whole volume does there.
    z = bcc.GetOrigin()[2] + 2 * bcc.GetSpacing()[2]
    images = []
    for data in (bcc, odd, renumbered):
        scene = Scene(data, prop)
        scene.mapper.CroppingOn()
        scene.mapper.SetCroppingRegionPlanes(-2, 2, -2, 2, z, 2)
        scene.mapper.SetCroppingRegionFlagsToSubVolume()
        images.append(scene.rgb())
    whole, gpu, wrong = images
    assert psnr(gpu, whole) > 50.0
    assert psnr(wrong, whole) < 45.0


def test_gradient_opacity_agrees_with_the_cpu_ray_caster(bcc):
    """VTK's gradient opacity on the scheme's exact gradient changes the image as the CPU ray
    caster's gradient opacity on the same scheme does. vtkBCCRayCastMapper applies the
    function to |grad f| (data units per world unit); VTK's GPU ray caster, as on Cartesian
    data, to |grad f| times the mean cell spacing."""
    scene = Scene(bcc, transfer_function())
    without = scene.rgb()
    mean_spacing = float(np.mean(bcc.GetSpacing()))
    cpu_gradient = vtkPiecewiseFunction()
    gpu_gradient = vtkPiecewiseFunction()
    for g, a in ((0.0, 0.0), (2.0, 0.2), (6.0, 1.0), (1000.0, 1.0)):
        cpu_gradient.AddPoint(g, a)
        gpu_gradient.AddPoint(g * mean_spacing, a)
    weighted = transfer_function()
    weighted.SetGradientOpacity(gpu_gradient)
    gpu = Scene(bcc, weighted)
    gpu.mapper.SetGradientSourceToSchemeDerivative()
    with_gradient = gpu.rgb()
    cpu_prop = transfer_function()
    cpu_prop.SetGradientOpacity(cpu_gradient)
    truth = ray_cast(bcc, cpu_prop, gpu.renderer.GetActiveCamera(), "barycentric",
                     gpu.mapper.GetLastSampleDistance(), gradient_source=CPU_DERIVATIVE)
    assert psnr(with_gradient, without) < 30.0
    assert psnr(with_gradient, truth) > 33.0
    assert psnr(with_gradient, truth) > psnr(without, truth) + 6.0


def test_two_dimensional_transfer_function(bcc):
    """TF_2D through the scheme's gradient: a table constant along the gradient axis gives
    the 1D image; one that hides low gradients changes it."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    prop = transfer_function()
    reference = Scene(bcc, prop).rgb()
    colour, alpha = prop.GetRGBTransferFunction(), prop.GetScalarOpacity()
    lo, hi = bcc.GetPointData().GetScalars().GetRange()
    width, height = 128, 16
    values = lo + (hi - lo) * (np.arange(width) + 0.5) / width
    row = np.array([list(colour.GetColor(v)) + [alpha.GetValue(v)] for v in values], np.float32)

    def table(gradient_weight):
        cells = np.repeat(row[None, :, :], height, axis=0)
        cells[..., 3] *= gradient_weight[:, None]
        image = vtkImageData()
        image.SetDimensions(width, height, 1)
        array = numpy_to_vtk(cells.reshape(-1, 4).copy(), deep=1)
        image.GetPointData().SetScalars(array)
        return image

    flat = transfer_function()
    flat.SetTransferFunctionMode(vtkVolumeProperty.TF_2D)
    flat.SetTransferFunction2D(table(np.ones(height, np.float32)))
    flat_rgb = Scene(bcc, flat).rgb()
    steep = transfer_function()
    steep.SetTransferFunctionMode(vtkVolumeProperty.TF_2D)
    steep.SetTransferFunction2D(table(np.linspace(0.0, 1.0, height, dtype=np.float32) ** 2))
    steep_rgb = Scene(bcc, steep).rgb()
    assert psnr(flat_rgb, reference) > 28.0  # the 128-texel table against VTK's 1D tables
    assert psnr(steep_rgb, reference) < psnr(flat_rgb, reference) - 5.0


def test_jittering_and_picking(bcc):
    from vtkmodules.vtkCommonDataModel import vtkDataObject
    from vtkmodules.vtkRenderingCore import vtkHardwareSelector
    prop = transfer_function(opacity=1.0)
    scene = Scene(bcc, prop)
    plain = scene.rgb()
    scene.mapper.SetUseJittering(1)
    jittered = scene.rgb()
    assert np.isfinite(jittered).all()
    assert 30.0 < psnr(jittered, plain) < math.inf
    # Hardware selection finds the volume where it is drawn and nothing beside it.
    selector = vtkHardwareSelector()
    selector.SetRenderer(scene.renderer)
    selector.SetFieldAssociation(vtkDataObject.FIELD_ASSOCIATION_CELLS)
    selector.SetArea(SIZE // 2 - 5, SIZE // 2 - 5, SIZE // 2 + 5, SIZE // 2 + 5)
    hit = selector.Select()
    assert hit.GetNumberOfNodes() == 1
    assert hit.GetNode(0).GetProperties().Get(hit.GetNode(0).PROP()) is scene.volume
    selector.SetArea(0, 0, 4, 4)
    assert selector.Select().GetNumberOfNodes() == 0


def _feature_scene(bcc, feature):
    """A 200-pixel scene of the BCC volume with one VTK feature switched on."""
    from vtkmodules.util.numpy_support import numpy_to_vtk
    prop = transfer_function(opacity=0.8, shade=feature in ("gradient-opacity", "geometry"))
    if feature == "gradient-opacity":
        gradient = vtkPiecewiseFunction()
        gradient.AddPoint(0.0, 0.0)
        gradient.AddPoint(0.15, 1.0)
        prop.SetGradientOpacity(gradient)
    if feature == "tf2d":
        lo, hi = bcc.GetPointData().GetScalars().GetRange()
        values = lo + (hi - lo) * (np.arange(64) + 0.5) / 64
        colour, alpha = prop.GetRGBTransferFunction(), prop.GetScalarOpacity()
        row = np.array([list(colour.GetColor(v)) + [alpha.GetValue(v)] for v in values], np.float32)
        cells = np.repeat(row[None], 16, axis=0)
        cells[..., 3] *= np.linspace(1.0, 0.0, 16, dtype=np.float32)[:, None]
        table = vtkImageData()
        table.SetDimensions(64, 16, 1)
        table.GetPointData().SetScalars(numpy_to_vtk(cells.reshape(-1, 4).copy(), deep=1))
        prop.SetTransferFunctionMode(vtkVolumeProperty.TF_2D)
        prop.SetTransferFunction2D(table)
    scene = Scene(bcc, prop, size=200)
    mapper = scene.mapper
    if feature == "cropping":
        mapper.CroppingOn()
        mapper.SetCroppingRegionPlanes(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5)
        mapper.SetCroppingRegionFlagsToInvertedCross()
    elif feature == "clipping":
        plane = vtkPlane()
        plane.SetOrigin(0.2, 0.0, 0.0)
        plane.SetNormal(-1.0, -0.5, 0.3)
        mapper.AddClippingPlane(plane)
    elif feature == "jitter":
        mapper.SetUseJittering(1)
    elif feature == "geometry":
        scene.renderer.AddActor(sphere_actor(0.5, resolution=48, color=(1.0, 0.9, 0.2)))
    elif feature == "perspective":
        scene.renderer.GetActiveCamera().SetParallelProjection(0)
        scene.renderer.GetActiveCamera().SetViewAngle(40.0)
    return scene


FEATURES = ["gradient-opacity", "tf2d", "cropping", "clipping", "jitter", "geometry", "perspective"]


@pytest.mark.parametrize("feature", FEATURES)
def test_regression_image_of_each_vtk_feature(bcc, tmp_path, feature):
    _feature_scene(bcc, feature).regression("test_gpu_ray_cast_%s.png" % feature, tmp_path)


def test_vtk_features_change_the_image(bcc):
    """The feature baselines can fail: each feature's image differs from the plain one."""
    plain = Scene(bcc, transfer_function(opacity=0.8), size=200).rgb()
    for feature in FEATURES:
        rgb = _feature_scene(bcc, feature).rgb()
        assert np.isfinite(rgb).all()
        assert psnr(rgb, plain) < 40.0, feature


def test_tone_shading(bcc, tmp_path):
    """Gooch tone shading on top of VTK's lighting: its own regression image, different from
    Phong, the opacity (hence the covered pixels) kept; refused without Shade."""
    prop = transfer_function(opacity=0.8, shade=True)
    phong = Scene(bcc, prop, size=200)
    phong_rgb = phong.rgb()
    tone = Scene(bcc, prop, size=200)
    tone.mapper.ToneShadingOn()
    tone_rgb = tone.rgb()
    assert psnr(tone_rgb, phong_rgb) < 25.0
    covered = lambda rgb: rgb.sum(axis=2) > 0.02
    assert abs(covered(tone_rgb).mean() - covered(phong_rgb).mean()) < 0.02
    # cool (blue) and warm (yellow) tones both present
    lit = tone_rgb[covered(tone_rgb)]
    assert (lit[:, 2] > lit[:, 0]).any() and (lit[:, 0] > lit[:, 2]).any()
    tone.regression("test_gpu_ray_cast_tone.png", tmp_path)
    unshaded = Scene(bcc, transfer_function(), size=64)
    unshaded.mapper.ToneShadingOn()
    errors = _errors(unshaded.mapper)
    unshaded.rgb()
    assert errors
