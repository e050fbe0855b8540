"""vtkBCCProjectedTetrahedraMapper from Python.

Regression images (vtkTesting, baselines in Testing/Data/Baseline) of the three
shading schemes on a BCC and a Cartesian volume; agreement with the reference
ray caster (vtkBCCRayCastMapper) on the same data and transfer function, also
as its sample distance shrinks; closed-form images of homogeneous volumes
(s_f = s_b, very large extinction); degenerate and perspective views; NaN
samples, odd extents, plain image data carrying the lattice description;
structure statistics and rebuilds; positional lights as point lights, as in the
ray caster. Needs a display (run under xvfb-run).
"""
import math

import numpy as np
import pytest
import vtkbcc
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction, vtkLight, vtkVolumeProperty

from volume_scenes import VolumeScene, close_windows, display_keeper  # noqa: F401 (fixtures)
from volume_scenes import marschner_lobb, psnr

SIZE = 160
OBLIQUE = (-0.6, -0.5, -0.62)


def transfer_function(peak=0.5, width=0.15, opacity=0.5, unit=0.1, shade=False):
    prop = vtkVolumeProperty()
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(0.0, 0.2, 0.3, 1.0)
    colour.AddRGBPoint(0.5, 0.9, 0.9, 0.9)
    colour.AddRGBPoint(1.0, 1.0, 0.6, 0.2)
    alpha = vtkPiecewiseFunction()
    alpha.AddPoint(0.0, 0.0)
    if opacity > 0:
        alpha.AddPoint(peak - width, 0.0)
        alpha.AddPoint(peak, opacity)
        alpha.AddPoint(peak + width, 0.0)
    alpha.AddPoint(1.0, 0.0)
    prop.SetColor(colour)
    prop.SetScalarOpacity(alpha)
    prop.SetScalarOpacityUnitDistance(unit)
    prop.SetShade(shade)
    prop.SetAmbient(0.3)
    prop.SetDiffuse(0.6)
    prop.SetSpecular(0.3)
    prop.SetSpecularPower(20.0)
    return prop


def point_camera(camera, direction=OBLIQUE, parallel=True, scale=1.5, angle=30.0):
    direction = np.asarray(direction, float) / np.linalg.norm(direction)
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(*(-4.0 * direction))
    up = (0, 1, 0) if abs(direction[2]) > 0.99 else (0, 0, 1)
    camera.SetViewUp(*up)
    camera.SetParallelProjection(parallel)
    camera.SetParallelScale(scale)
    camera.SetViewAngle(angle)
    camera.SetClippingRange(0.5, 10.0)
    return camera


class Scene(VolumeScene):
    """An offscreen window with one volume drawn by the projected-tetrahedra mapper
    (or by `mapper`)."""

    def __init__(self, data, prop, size=SIZE, mapper=None):
        super().__init__(data, mapper or vtkbcc.vtkBCCProjectedTetrahedraMapper(), prop, size)
        point_camera(self.renderer.GetActiveCamera())


def ray_cast(data, prop, camera, size=SIZE, step=0.005, gradient_array=False):
    caster = vtkbcc.vtkBCCRayCastMapper()
    caster.SetInputData(data)
    caster.SetSampleDistance(step)
    if gradient_array:
        caster.SetGradientSourceToArray()
    image = caster.RenderToImage(camera, size, size, prop)
    assert image is not None
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(size, size, 4)


@pytest.fixture(scope="module")
def volumes():
    return {"bcc": marschner_lobb("bcc", (45, 45, 90)), "cc": marschner_lobb("cc", (64, 64, 64))}


@pytest.mark.parametrize("lattice", ["bcc", "cc"])
@pytest.mark.parametrize("shading", [0, 1, 2], ids=["preint-gouraud", "preint-phong", "preintegrated-gouraud"])
def test_regression_image_of_each_shading_scheme(volumes, tmp_path, lattice, shading):
    scene = Scene(volumes[lattice], transfer_function(shade=True), size=200)
    scene.mapper.SetShadingModel(shading)
    names = ["PreIntegrationGouraud", "PreIntegrationPhong", "PreIntegratedGouraud"]
    scene.regression("test_projected_tetrahedra_%s_%s.png" % (lattice, names[shading]), tmp_path)


@pytest.mark.parametrize("lattice", ["bcc", "cc"])
@pytest.mark.parametrize("model", [0, 1, 2], ids=["linear", "exponential", "pre-integrated"])
def test_regression_image_of_each_optical_model(volumes, tmp_path, lattice, model):
    """The scene of Testing/Cxx/TestBCCProjectedTetrahedraMapper.cxx, built from
    Python, against the same baselines."""
    scene = Scene(volumes[lattice], transfer_function(), size=200)
    scene.mapper.SetOpticalModel(model)
    camera = scene.renderer.GetActiveCamera()
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(2.4, 2.0, 2.5)
    camera.SetViewUp(0, 0, 1)
    camera.SetParallelProjection(1)
    camera.SetParallelScale(1.5)
    camera.SetClippingRange(0.5, 10.0)
    scene.regression("TestBCCProjectedTetrahedraMapper_%s_%s.png" % (
        lattice.upper(), ["Linear", "Exponential", "PreIntegrated"][model]), tmp_path)


def test_schemes_and_models_give_different_images(volumes):
    """The regression baselines can fail: the variants differ well beyond 8-bit noise."""
    scene = Scene(volumes["bcc"], transfer_function(shade=True))
    images = []
    for shading in range(3):
        scene.mapper.SetShadingModel(shading)
        images.append(scene.rgb())
    scene.volume.GetProperty().ShadeOff()
    for model in range(3):
        scene.mapper.SetOpticalModel(model)
        images.append(scene.rgb())
    for i in range(len(images)):
        for j in range(i + 1, len(images)):
            assert psnr(images[i], images[j]) < 45.0, (i, j)


@pytest.mark.parametrize("lattice,model,bound", [
    ("bcc", 2, 38.0), ("bcc", 1, 32.0), ("bcc", 0, 32.0),
    ("cc", 2, 38.0), ("cc", 1, 32.0), ("cc", 0, 32.0)])
def test_agrees_with_the_ray_caster(volumes, lattice, model, bound):
    """Same data, transfer function and camera; the ray caster reconstructs with
    barycentric (BCC: the same piecewise-linear field) or trilinear (CC)."""
    prop = transfer_function()
    scene = Scene(volumes[lattice], prop)
    scene.mapper.SetOpticalModel(model)
    image = scene.rgb()
    reference = ray_cast(volumes[lattice], prop, scene.renderer.GetActiveCamera())
    value = psnr(image, reference)
    print("%s model %d: PSNR %.2f dB against the ray caster" % (lattice, model, value))
    assert value > bound


def test_pre_integration_approaches_the_ray_caster_as_its_step_shrinks(volumes):
    prop = transfer_function(width=0.05, opacity=0.8)  # a sharp transfer function
    scene = Scene(volumes["bcc"], prop)
    image = scene.rgb()
    camera = scene.renderer.GetActiveCamera()
    values = [psnr(image, ray_cast(volumes["bcc"], prop, camera, step=step))
              for step in (0.08, 0.02, 0.005)]
    print("PSNR against ray casts with steps 0.08, 0.02, 0.005:", values)
    assert values[0] < values[1] < values[2]
    assert values[2] > 36.0


def test_shading_agrees_with_the_ray_caster_on_the_same_gradients(volumes):
    gradient = vtkbcc.vtkBCCGradientFilter()
    gradient.SetInputData(volumes["bcc"])
    gradient.Update()
    data = gradient.GetOutput()
    prop = transfer_function(shade=True)
    scene = Scene(data, prop)
    reference = ray_cast(data, prop, scene.renderer.GetActiveCamera(), gradient_array=True)
    for shading, bound in ((1, 30.0), (0, 28.0)):
        scene.mapper.SetShadingModel(shading)
        value = psnr(scene.rgb(), reference)
        print("shading %d: PSNR %.2f dB against the shaded ray caster" % (shading, value))
        assert value > bound


def homogeneous_box(value=0.5, dims=(12, 12, 24), lattice="bcc"):
    image = vtkbcc.vtkBCCImageData() if lattice == "bcc" else vtkImageData()
    image.SetDimensions(*dims)
    spacing = (2.0 / (dims[0] - 1), 2.0 / (dims[1] - 1), 2.0 / (dims[2] - 1))
    if lattice == "bcc":  # samples x in [0, (n-1) s] plus the odd planes' half shift
        spacing = (2.0 / (dims[0] - 0.5), 2.0 / (dims[1] - 0.5), 2.0 / (dims[2] - 1))
    image.SetSpacing(*spacing)
    image.SetOrigin(-1, -1, -1)
    values = np.full(dims[0] * dims[1] * dims[2], value)
    image.GetPointData().SetScalars(numpy_to_vtk(values, deep=1))
    return image


def homogeneous_scene(lattice, model, opacity, unit):
    data = homogeneous_box(lattice=lattice)
    prop = vtkVolumeProperty()
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(0.0, 1.0, 0.5, 0.25)
    colour.AddRGBPoint(1.0, 1.0, 0.5, 0.25)
    alpha = vtkPiecewiseFunction()
    alpha.AddPoint(0.0, opacity)
    alpha.AddPoint(1.0, opacity)
    prop.SetColor(colour)
    prop.SetScalarOpacity(alpha)
    prop.SetScalarOpacityUnitDistance(unit)
    scene = Scene(data, prop)
    scene.mapper.SetOpticalModel(model)
    point_camera(scene.renderer.GetActiveCamera(), direction=(0, 0, -1), scale=1.2)
    image = scene.rgb()
    assert np.isfinite(image).all()
    assert image[:4].max() == 0.0  # outside the box: background
    return data, image[SIZE // 4: 3 * SIZE // 4, SIZE // 4: 3 * SIZE // 4]


@pytest.mark.parametrize("lattice", ["bcc", "cc"])
@pytest.mark.parametrize("model", [0, 1, 2])
@pytest.mark.parametrize("opacity,unit", [(0.3, 1.0), (1.0, 1e-6)], ids=["moderate", "huge-extinction"])
def test_homogeneous_volume_matches_the_closed_form(lattice, model, opacity, unit):
    """Every segment has s_f = s_b: alpha = 1 - exp(-tau L), colour = c alpha,
    L the chord through the tetrahedra. Looking exactly down z, the Cartesian
    cells give L = 2 everywhere; the BCC tetrahedra end in a zigzag between the
    first (last) two planes, so there L lies in [2 - 2 s_z, 2], the same L for
    two extinctions (checked through the colour ratio and the implied L)."""
    data, centre = homogeneous_scene(lattice, model, opacity, unit)
    tau = -math.log(max(1.0 - opacity, 1e-300)) / unit
    colour = np.array([1.0, 0.5, 0.25])
    # Associated colour c alpha: the channel ratios hold for every pixel.
    alpha = centre[..., 0]
    assert np.abs(centre[..., 1] - 0.5 * alpha).max() < 1.5 / 255
    if opacity == 1.0 or lattice == "cc":
        expected = -math.expm1(-tau * 2.0) * colour
        error = np.abs(centre - expected).max()
        print("%s model %d opacity %g: max error %.4f" % (lattice, model, opacity, error))
        # The linear model interpolates opacity instead of the exponential:
        # exact only on the thick vertices, hence its looser bound.
        assert error < (2.5 / 255 if model else 0.25)
    if lattice == "bcc" and model and opacity < 1.0:
        chord = -np.log(np.clip(1.0 - alpha, 1e-6, 1.0)) / tau
        dz = data.GetSpacing()[2]
        print("bcc model %d: chord %.4f .. %.4f (box depth 2, plane spacing %.4f)"
              % (model, chord.min(), chord.max(), dz))
        assert chord.min() > 2.0 - 2.0 * dz - 0.02 and chord.max() < 2.0 + 0.02
        _, other = homogeneous_scene(lattice, model, 0.6, unit)
        tau2 = -math.log(0.4) / unit
        chord2 = -np.log(np.clip(1.0 - other[..., 0], 1e-6, 1.0)) / tau2
        assert np.abs(chord2 - chord).max() < 0.03


@pytest.mark.parametrize("direction", [(0, 0, -1), (-1, 0, 0), (0, -1, 0), (-1, -1, -1), (-1, -1, 0),
                                       (-1, 0, -1e-4), (-0.3, -1, -1e-3)],
                         ids=["down-z", "down-x", "down-y", "diagonal", "face-diagonal", "grazing-z", "grazing"])
@pytest.mark.parametrize("lattice", ["bcc", "cc"])
def test_degenerate_views_have_no_holes(volumes, direction, lattice):
    prop = transfer_function()
    scene = Scene(volumes[lattice], prop)
    point_camera(scene.renderer.GetActiveCamera(), direction=direction)
    image = scene.rgb()
    reference = ray_cast(volumes[lattice], prop, scene.renderer.GetActiveCamera(), step=0.01)
    # Pixels the ray caster covers, away from the silhouette (the ray caster
    # clamps to the bounding box; the tetrahedra of a BCC lattice end in a
    # zigzag between the outermost planes).
    covered = reference[..., 3] > 0.05
    for axis in (0, 1):
        covered = covered & np.roll(covered, 2, axis) & np.roll(covered, -2, axis)
    holes = int(np.count_nonzero(covered & (image.max(axis=2) == 0)))
    value = psnr(image, reference)
    print("%s %s: PSNR %.2f dB, %d holes" % (lattice, direction, value, holes))
    assert holes == 0
    assert value > 30.0


@pytest.mark.parametrize("order", [0, 1], ids=["exact", "traversal"])
def test_perspective_error_is_small(volumes, order):
    prop = transfer_function()
    for lattice in ("bcc", "cc"):
        scene = Scene(volumes[lattice], prop)
        scene.mapper.SetVisibilityOrder(order)
        point_camera(scene.renderer.GetActiveCamera(), parallel=False, angle=40.0)
        value = psnr(scene.rgb(), ray_cast(volumes[lattice], prop, scene.renderer.GetActiveCamera()))
        print("%s perspective, order %d: PSNR %.2f dB against the ray caster" % (lattice, order, value))
        assert value > 32.0


def test_exact_order_is_at_least_as_close_to_the_ray_caster_as_the_traversal(volumes):
    prop = transfer_function(opacity=0.9)
    scene = Scene(volumes["bcc"], prop)
    point_camera(scene.renderer.GetActiveCamera(), direction=(0.05, 1.0, -1.0))
    reference = ray_cast(volumes["bcc"], prop, scene.renderer.GetActiveCamera())
    exact = scene.rgb()
    scene.mapper.SetVisibilityOrder(1)
    traversal = scene.rgb()
    print("order: exact %.2f dB, traversal %.2f dB against the ray caster; %.2f dB between them"
          % (psnr(exact, reference), psnr(traversal, reference), psnr(exact, traversal)))
    assert psnr(exact, reference) >= psnr(traversal, reference) - 0.05
    assert psnr(exact, traversal) < math.inf  # the orders really differ for this view


def test_nan_samples_are_skipped_without_artefacts(volumes):
    data = vtkbcc.vtkBCCImageData()
    data.DeepCopy(volumes["bcc"])
    values = vtk_to_numpy(data.GetPointData().GetScalars())
    rng = np.random.default_rng(3)
    values[rng.choice(values.size, values.size // 100, replace=False)] = np.nan
    values[:10] = np.inf
    data.GetPointData().GetScalars().Modified()
    prop = transfer_function()
    clean = Scene(volumes["bcc"], prop).rgb()
    scene = Scene(data, prop)
    image = scene.rgb()
    assert np.isfinite(image).all()
    assert 0 < scene.mapper.GetNumberOfVisibleTetrahedra() < 1033824
    assert psnr(image, clean) > 18.0  # 1% of the samples gone: a few dark specks


def test_plain_image_with_the_lattice_description_renders_as_bcc(volumes):
    plain = vtkImageData()
    plain.ShallowCopy(volumes["bcc"])  # what ParaView hands a representation
    assert plain.GetClassName() == "vtkImageData"
    prop = transfer_function()
    scene = Scene(plain, prop)
    image = scene.rgb()
    assert scene.mapper.IsRenderingBCC()
    assert psnr(image, Scene(volumes["bcc"], prop).rgb()) == math.inf


def test_odd_extent_start_matches_the_ray_caster():
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetFieldType(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB)
    source.SetLatticeToBCC()
    source.SetDimensions(31, 31, 61)
    source.Update()
    data = vtkbcc.vtkBCCImageData()
    data.DeepCopy(source.GetOutput())
    extent = data.GetExtent()
    origin = list(data.GetOrigin())
    spacing = data.GetSpacing()
    # Shift the extent by one plane (odd first k) and the origin back: same samples.
    data.SetExtent(extent[0], extent[1], extent[2], extent[3], extent[4] + 1, extent[5] + 1)
    origin[2] -= spacing[2]
    data.SetOrigin(origin)
    prop = transfer_function()
    scene = Scene(data, prop)
    value = psnr(scene.rgb(), ray_cast(data, prop, scene.renderer.GetActiveCamera()))
    print("odd first plane: PSNR %.2f dB against the ray caster" % value)
    assert value > 34.0


def test_statistics_and_rebuilds(volumes):
    prop = transfer_function(peak=0.96, width=0.02)  # a narrow band near the maximum
    scene = Scene(volumes["bcc"], prop)
    scene.rgb()
    m = scene.mapper
    total, visible = m.GetNumberOfTetrahedra(), m.GetNumberOfVisibleTetrahedra()
    complexes, virtual, q = (m.GetNumberOfVisibleComplexes(), m.GetNumberOfVirtualComplexes(),
                             m.GetNumberOfComplexVertices())
    print("BCC 45x45x90 sparse: %d tets, %d visible (%.2f%%), %d complexes (%.2f tets each), "
          "%d virtual, q = %d, %d bytes (thesis formula %d)"
          % (total, visible, 100.0 * visible / total, complexes, visible / complexes, virtual, q,
             m.GetStructureMemorySize(), m.GetThesisMemoryEstimate()))
    assert total == 1033824
    assert 0 < visible < 0.25 * total
    assert complexes < visible <= 12 * complexes
    assert m.GetThesisMemoryEstimate() == 13 * 45 * 45 * 90 + 17 * (complexes + virtual) + 25 * q
    assert m.GetLastStructureBuildTime() > 0.0
    scene.rgb()
    assert m.GetLastStructureBuildTime() == 0.0  # unchanged: reused
    prop.GetScalarOpacity().AddPoint(0.9, 0.2)
    scene.rgb()
    assert m.GetLastStructureBuildTime() > 0.0  # transfer function changed: rebuilt
    assert m.GetNumberOfVisibleTetrahedra() > visible


def test_input_without_scalars_reports_an_error():
    image = vtkImageData()
    image.SetDimensions(4, 4, 4)
    scene = Scene(image, transfer_function())
    errors = []
    scene.mapper.AddObserver(vtkCommand.ErrorEvent, lambda *args: errors.append(args))
    scene.window.Render()
    assert errors


@pytest.mark.parametrize("parallel", [True, False], ids=["orthographic", "perspective"])
@pytest.mark.parametrize("lattice", ["bcc", "cc"])
def test_zoomed_view_skips_complexes_off_screen(volumes, lattice, parallel):
    """Complexes outside the viewport are not drawn; what is on screen is unchanged."""
    prop = transfer_function()
    scene = Scene(volumes[lattice], prop)
    point_camera(scene.renderer.GetActiveCamera(), parallel=parallel, scale=0.4, angle=10.0)
    image = scene.rgb()
    drawn, visible = scene.mapper.GetNumberOfDrawnTetrahedra(), scene.mapper.GetNumberOfVisibleTetrahedra()
    value = psnr(image, ray_cast(volumes[lattice], prop, scene.renderer.GetActiveCamera()))
    print("zoomed %s %s: %d of %d visible tetrahedra drawn, PSNR %.2f dB"
          % (lattice, "orthographic" if parallel else "perspective", drawn, visible, value))
    assert drawn < 0.6 * visible
    assert value > 36.0


def test_state_changes_are_picked_up(volumes):
    """Switching input lattice, table size, model and transfer function between
    frames gives what a fresh mapper gives (no stale structures or textures)."""
    prop = transfer_function(shade=True)
    scene = Scene(volumes["bcc"], prop)
    scene.mapper.SetShadingModel(2)
    scene.rgb()
    scene.mapper.SetInputData(volumes["cc"])
    switched = scene.rgb()
    assert not scene.mapper.IsRenderingBCC()
    fresh = Scene(volumes["cc"], prop)
    fresh.mapper.SetShadingModel(2)
    assert psnr(switched, fresh.rgb()) == math.inf
    scene.mapper.SetPreIntegrationScalarResolution(32)
    coarse = scene.rgb()
    print("table 32 against 128 texels: %.2f dB" % psnr(coarse, switched))
    assert 30.0 < psnr(coarse, switched) < math.inf
    prop.GetScalarOpacity().AddPoint(0.8, 0.3)
    edited = scene.rgb()
    fresh = Scene(volumes["cc"], prop)
    fresh.mapper.SetShadingModel(2)
    fresh.mapper.SetPreIntegrationScalarResolution(32)
    assert psnr(edited, fresh.rgb()) == math.inf
    assert psnr(edited, coarse) < 40.0


def test_shading_toggle_keeps_the_structure(volumes):
    """Only the opacity function (and the data) decide the visibility structure."""
    prop = transfer_function()
    scene = Scene(volumes["bcc"], prop)
    scene.rgb()
    assert scene.mapper.GetLastStructureBuildTime() > 0.0
    prop.ShadeOn()
    prop.SetDiffuse(0.5)
    scene.rgb()
    assert scene.mapper.GetLastStructureBuildTime() == 0.0
    prop.GetRGBTransferFunction().AddRGBPoint(0.5, 1.0, 0.0, 0.0)  # colour only
    red = scene.rgb()
    assert scene.mapper.GetLastStructureBuildTime() == 0.0
    assert red[..., 0].sum() > 1.5 * red[..., 1].sum()  # the new colour is drawn


def test_positional_lights_are_point_lights_in_both_mappers(volumes):
    """One light rule for every BCC mapper (vtkBCCVolumeMapperHelper): a positional
    light is a point light, for the projected tetrahedra as for the ray caster."""
    gradient = vtkbcc.vtkBCCGradientFilter()
    gradient.SetInputData(volumes["bcc"])
    gradient.Update()
    data = gradient.GetOutput()
    prop = transfer_function(shade=True)

    def lit(mapper, positional):
        light = vtkLight()
        light.SetPositional(positional)
        light.SetPosition(0.3, -1.6, 1.4)  # close to the volume: a point light differs
        light.SetFocalPoint(0, 0, 0)
        light.SetColor(1.0, 0.9, 0.8)
        scene = Scene(data, prop, mapper=mapper)
        scene.renderer.AddLight(light)
        return scene.rgb()

    caster = vtkbcc.vtkBCCRayCastMapper()
    caster.SetGradientSourceToArray()
    caster.SetSampleDistance(0.005)
    reference = lit(caster, True)
    for shading in (0, 1):
        mapper = vtkbcc.vtkBCCProjectedTetrahedraMapper()
        mapper.SetShadingModel(shading)
        point = psnr(lit(mapper, True), reference)
        mapper = vtkbcc.vtkBCCProjectedTetrahedraMapper()
        mapper.SetShadingModel(shading)
        directional = psnr(lit(mapper, False), reference)
        print("shading %d against the ray caster's point light: point light %.2f dB, "
              "directional %.2f dB" % (shading, point, directional))
        assert point > 32.0 and point > directional + 2.0
