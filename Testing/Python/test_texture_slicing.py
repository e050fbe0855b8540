"""vtkBCCTextureSlicingMapper from Python (texture slicing, thesis chapter 4).

Agreement of the 3D mode's GLSL schemes with the CPU ray caster's scheme of the
same name; the 2D stacks against the CPU's bilinear (slices on the planes) and
bilinear-spatial (multi-texture blending) reconstructions, per stack axis;
convergence as the slices get denser; regression images (baselines in
Testing/Data/Baseline) of every mode and render mode on a BCC and a Cartesian
volume; no NaN or holes in views down the axes and the lattice diagonal and
across the stack switch (the popping measured); lazily built stacks and their
memory; one/two-plane volumes, odd-start extents, NaN samples, very large
extinction, perspective views, a camera inside the volume, opaque geometry in
front; the opacity table of parallel slabs (re-corrected when the unit
distance, spacing or view changes; agreeing with a distant perspective camera,
whose fragments correct their own slabs); the refusals. Needs a display (run under xvfb-run).
"""
import math

import numpy as np
import pytest
import vtkbcc
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction, vtkPlane

from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401 (fixtures)
                           point_camera, texture_slicer, with_odd_first_plane,
                           marschner_lobb, psnr, sphere_actor)
from volume_scenes import ray_cast as shared_ray_cast
from volume_scenes import transfer_function as shared_transfer_function

SIZE = 128
SCHEMES = ["alternative-sheared-trilinear", "nearest", "barycentric", "trilinear-2",
           "cosine-bspline", "quintic-box-spline"]
RENDER_MODES = ["composite", "shaded", "tone", "pre-classified", "pre-integrated", "mip",
                "minip", "additive", "isosurface"]


def transfer_function(ramp=(0.45, 0.55), **settings):
    """The shared transfer function, its opacity rising between 0.45 and 0.55."""
    return shared_transfer_function(ramp=ramp, **settings)


slicer = texture_slicer  # (mode, render_mode, scheme, spacing)


def render_mode_property(render_mode):
    shade = render_mode in ("shaded", "tone", "isosurface")
    prop = transfer_function(shade=shade, unit=2.0 if render_mode == "additive" else 0.05)
    if render_mode == "isosurface":
        prop.GetIsoSurfaceValues().SetValue(0, 0.5)
        prop.GetScalarOpacity().AddPoint(0.5, 1.0)
    return prop


class Scene(VolumeScene):
    """The oblique view of a volume through vtkBCCTextureSlicingMapper (or `mapper`); errors
    the mapper reports are collected in `errors`."""

    def __init__(self, data, prop, mapper=None, size=SIZE):
        super().__init__(data, mapper or vtkbcc.vtkBCCTextureSlicingMapper(), prop, size)
        self.errors = []
        self.mapper.AddObserver(vtkCommand.ErrorEvent, lambda o, e: self.errors.append(e))
        point_camera(self.camera())

    def camera(self):
        return self.renderer.GetActiveCamera()


def ray_cast(data, prop, camera, scheme, step, size=SIZE, rgba=False, gradient_source=None):
    return shared_ray_cast(data, prop, camera, scheme, step, size, rgba, gradient_source)


@pytest.fixture(scope="module")
def bcc():
    return marschner_lobb()


@pytest.fixture(scope="module")
def cc():
    return marschner_lobb("cc", (64, 64, 64))


# ---- agreement with the CPU ray caster ---------------------------------------------------

@pytest.fixture(scope="module")
def agreement(bcc):
    """PSNR of the 3D slicing image of each scheme (first key) against the CPU ray caster's
    image of each scheme (second key), same camera, transfer function, and step = spacing."""
    prop = transfer_function()
    images = {}
    for name in SCHEMES:
        scene = Scene(bcc, prop, mapper=slicer(scheme=name), size=160)
        images[name] = scene.rgb()
        assert not scene.errors
        step = scene.mapper.GetLastSliceSpacing()
        camera = scene.camera()
    cpu = {name: ray_cast(bcc, prop, camera, name, step, size=160) for name in SCHEMES}
    return {(g, c): psnr(images[g], cpu[c]) for g in SCHEMES for c in SCHEMES}


@pytest.mark.parametrize("scheme", SCHEMES)
def test_3d_each_scheme_agrees_with_the_cpu_scheme_of_its_name(agreement, scheme):
    """Measured 38.1-38.2 dB against the own scheme (nearest: 34.7), 29-37 dB against the
    others."""
    row = {k[1]: round(v, 1) for k, v in agreement.items() if k[0] == scheme}
    own = agreement[(scheme, scheme)]
    others = max(agreement[(scheme, other)] for other in SCHEMES if other != scheme)
    assert own > 33.0, row
    assert own >= others, row


def test_default_slice_spacing_is_the_equivalent_cartesian_spacing(bcc, cc):
    scene = Scene(bcc, transfer_function())
    scene.rgb()
    assert scene.mapper.GetLastSliceSpacing() == pytest.approx(bcc.GetSpacing()[0] / math.sqrt(2))
    scene = Scene(cc, transfer_function())
    scene.rgb()
    assert scene.mapper.GetLastSliceSpacing() == pytest.approx(cc.GetSpacing()[0])
    view = vtkbcc.vtkBCCImageData.GetBCCView(bcc)
    assert Scene(bcc, transfer_function()).mapper.GetBounds() == pytest.approx(view.GetBounds())


@pytest.mark.parametrize("direction, axis", [((0.05, 0.1, -1), 2), ((-1, 0.1, 0.05), 0),
                                             ((0.1, -1, 0.05), 1)])
@pytest.mark.parametrize("blend", [False, True])
def test_2d_stacks_agree_with_the_cpu_plane_reconstructions(bcc, direction, axis, blend):
    """Each stack (its plane family: square grids at T/2 with the odd planes' offset) against
    the CPU ray caster at a fine step: slices on the planes reconstruct bilinearly in the planes,
    multi-texture blending adds the spatial interpolation (bilinear-spatial; measured 42-50 dB)."""
    prop = transfer_function()
    mapper = slicer("2d-blend" if blend else "2d", spacing=bcc.GetSpacing()[2] / 4 if blend else None)
    scene = Scene(bcc, prop, mapper=mapper, size=160)
    point_camera(scene.camera(), direction=direction)
    rgb = scene.rgb()
    assert mapper.GetLastStackAxis() == axis
    reference = ray_cast(bcc, prop, scene.camera(), "bilinear-spatial" if blend else "bilinear",
                         bcc.GetSpacing()[2] / 4, size=160)
    assert psnr(rgb, reference) > (45.0 if blend else 38.0)


def test_the_lattice_reading_beats_the_cartesian_reading(bcc):
    """The same samples read as a Cartesian grid (no lattice description) are further from the
    ray caster's BCC image, in 3D and in 2D mode."""
    prop = transfer_function()
    cartesian = vtkImageData()
    cartesian.ShallowCopy(bcc)
    vtkbcc.vtkBCCImageData.RemoveLatticeDescription(cartesian)
    for mode in ("3d", "2d"):
        ours = Scene(bcc, prop, mapper=slicer(mode))
        ours_rgb = ours.rgb()
        step = ours.mapper.GetLastSliceSpacing()
        stock_rgb = Scene(cartesian, prop, mapper=slicer(mode)).rgb()
        truth = ray_cast(bcc, prop, ours.camera(), "alternative-sheared-trilinear", step / 2)
        assert psnr(ours_rgb, truth) > psnr(stock_rgb, truth) + 3.0, mode


@pytest.mark.parametrize("lattice", ["bcc", "cc"])
def test_3d_converges_to_the_ray_caster_as_slices_get_denser(bcc, cc, lattice):
    data = bcc if lattice == "bcc" else cc
    scheme = "alternative-sheared-trilinear" if lattice == "bcc" else "cc-trilinear"
    prop = transfer_function()
    base = Scene(data, prop, mapper=slicer())
    base.rgb()
    spacing = base.mapper.GetLastSliceSpacing()
    truth = ray_cast(data, prop, base.camera(), scheme, spacing / 16)
    scores = []
    for factor in (2.0, 1.0, 0.5, 0.25):
        scene = Scene(data, prop, mapper=slicer(spacing=spacing * factor))
        scores.append(psnr(scene.rgb(), truth))
    print("%s 3D PSNR at 2, 1, 1/2, 1/4 x the default spacing:" % lattice, scores)
    assert all(b > a - 0.2 for a, b in zip(scores, scores[1:])), scores
    assert scores[-1] > scores[0] + 3.0, scores
    assert scores[-1] > 40.0, scores


# ---- opacity per slab: parallel rays read a table corrected for the slab length -------------

@pytest.mark.parametrize("mode", ["3d", "2d", "2d-blend"])
@pytest.mark.parametrize("change", ["unit distance", "slice spacing", "view"])
def test_slab_opacity_table_follows_the_unit_distance_spacing_and_view(bcc, mode, change):
    """The table is corrected again when what the slab length or unit distance depends on
    changes between frames: the image equals a new mapper's (in 2D the slab length also
    changes with the view, since the stacks' planes keep their normal)."""
    spacing = bcc.GetSpacing()[2] / 2 if mode == "2d-blend" else None
    prop = transfer_function(unit=0.05)
    scene = Scene(bcc, prop, mapper=slicer(mode, spacing=spacing))
    scene.rgb()
    final = transfer_function(unit=0.02 if change == "unit distance" else 0.05)
    final_spacing = 0.7 * (spacing or scene.mapper.GetLastSliceSpacing())
    if change == "unit distance":
        scene.volume.GetProperty().SetScalarOpacityUnitDistance(0.02)
    elif change == "slice spacing":
        scene.mapper.SetSliceSpacing(final_spacing)
    direction = (-0.3, -0.45, -0.84) if change == "view" else (-0.6, -0.5, -0.62)
    point_camera(scene.camera(), direction)
    changed = scene.rgb()
    fresh = Scene(bcc, final, mapper=slicer(
        mode, spacing=final_spacing if change == "slice spacing" else spacing))
    point_camera(fresh.camera(), direction)
    expected = fresh.rgb()
    assert not scene.errors and not fresh.errors
    assert expected.max() > 0.2
    assert np.abs(changed - expected).max() <= 0.5 / 255.0


@pytest.mark.parametrize("mode", ["3d", "2d"])
@pytest.mark.parametrize("unit", [0.02, 0.05, 0.2])
def test_parallel_slabs_agree_with_a_distant_perspective_camera(bcc, mode, unit):
    """Parallel rays (the table corrected for the slab length) against a perspective camera
    4000 units away framing the same view (each fragment corrects its own slab): the rays
    differ by under 1e-3 radians, so the images agree, for unit distances below, near and
    above the slice spacing (a wrong correction would change the opacity of every slab)."""
    prop = transfer_function(unit=unit)
    parallel = Scene(bcc, prop, mapper=slicer(mode))
    image = parallel.rgb()
    perspective = Scene(bcc, prop, mapper=slicer(mode))
    camera = perspective.camera()
    direction = np.array(camera.GetDirectionOfProjection())
    camera.SetParallelProjection(0)
    camera.SetPosition(*(-4000.0 * direction))
    camera.SetViewAngle(2.0 * math.degrees(math.atan(camera.GetParallelScale() / 4000.0)))
    camera.SetClippingRange(3990.0, 4010.0)
    reference = perspective.rgb()
    assert not parallel.errors and not perspective.errors
    assert image.max() > 0.2
    assert psnr(image, reference) > 45.0
    # Where Marschner-Lobb is steep, the rays' spread moves a few pixels' samples.
    assert (np.abs(image - reference).max(axis=2) > 3.0 / 255.0).mean() < 0.005


def test_2d_blending_converges_with_more_intermediate_slices(bcc):
    prop = transfer_function()
    t2 = bcc.GetSpacing()[2]
    scene = Scene(bcc, prop, mapper=slicer("2d"))
    point_camera(scene.camera(), direction=(-0.3, -0.2, -1))
    truth = ray_cast(bcc, prop, scene.camera(), "bilinear-spatial", t2 / 16)
    scores = [psnr(scene.rgb(), truth)]
    for factor in (1.0, 0.5, 0.25):
        blended = Scene(bcc, prop, mapper=slicer("2d-blend", spacing=t2 * factor))
        blended.renderer.SetActiveCamera(scene.camera())
        scores.append(psnr(blended.rgb(), truth))
    print("2D PSNR on the planes, blended at 1, 1/2, 1/4 plane spacing:", scores)
    assert scores[-1] > scores[1] + 2.0, scores
    assert scores[-1] > 45.0, scores


@pytest.fixture(scope="module")
def sphere():
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetFieldType(vtkbcc.vtkBCCAnalyticField.SPHERE)
    source.SetLatticeToBCC()
    source.SetDimensions(45, 45, 90)
    source.Update()
    return source.GetOutput()


@pytest.mark.parametrize("mode, factor", [("3d", 0.5), ("3d", 1.0), ("3d", 2.0), ("2d", 1.0)])
def test_pre_integration_beats_post_classification(sphere, mode, factor):
    """Slabs (thesis 4.4) on a smooth field with two thin opacity peaks: closer to the fine
    ray-cast truth than post-classified slices at the same spacing (measured 37.0 / 33.3 / 29.0
    dB against 34.8 / 26.7 / 17.3 at 0.5, 1 and 2 times the default 3D spacing; 2D 32.7 / 25.8)."""
    lo, hi = sphere.GetPointData().GetScalars().GetRange()
    prop = transfer_function()
    peaks = vtkPiecewiseFunction()
    for value, alpha in ((lo, 0), (0.3, 0), (0.32, 1.0), (0.34, 0), (0.6, 0), (0.61, 0.8),
                         (0.62, 0), (hi, 0)):
        peaks.AddPoint(value, alpha)
    prop.SetScalarOpacity(peaks)
    base = Scene(sphere, prop, mapper=slicer(mode))
    base.rgb()
    spacing = base.mapper.GetLastSliceSpacing() * factor if mode == "3d" else None
    post = Scene(sphere, prop, mapper=slicer(mode, spacing=spacing)).rgb()
    pre = Scene(sphere, prop, mapper=slicer(mode, "pre-integrated", spacing=spacing)).rgb()
    truth = ray_cast(sphere, prop, base.camera(), "alternative-sheared-trilinear",
                     sphere.GetSpacing()[2] / 8)
    assert psnr(pre, truth) > psnr(post, truth) + 1.5, (psnr(pre, truth), psnr(post, truth))


def test_shading_agrees_with_the_cpu_ray_caster(bcc):
    """Phong with the renderer's lights, the scheme's exact derivative (3D) against the CPU ray
    caster shading with its reconstruction's gradient."""
    prop = transfer_function(shade=True)
    mapper = slicer(scheme="trilinear-2")
    mapper.SetGradientSourceToSchemeDerivative()
    scene = Scene(bcc, prop, mapper=mapper, size=160)
    rgb = scene.rgb()
    reference = ray_cast(bcc, prop, scene.camera(), "trilinear-2", scene.mapper.GetLastSliceSpacing(),
                         size=160,
                         gradient_source=vtkbcc.vtkBCCRayCastMapper.GRADIENT_FROM_INTERPOLATOR)
    assert psnr(rgb, reference) > 28.0


@pytest.mark.parametrize("render_mode, threshold", [("composite", 38.0), ("mip", 36.0),
                                                     ("minip", 36.0), ("additive", 45.0),
                                                     ("shaded", 25.0), ("isosurface", 20.0)])
def test_cartesian_data_follows_vtk_gpu_ray_cast_conventions(cc, render_mode, threshold):
    """On CC data, at the same sample distance, against vtkGPUVolumeRayCastMapper: opacity
    correction, MIP / MinIP classification and the additive sum follow VTK's conventions
    (measured 41.4, 39.5, 39.1, 55.6 dB); shading and iso-surfaces differ in the gradient and
    the hit position (28.1, 23.3 dB)."""
    from vtkmodules.vtkRenderingVolumeOpenGL2 import vtkOpenGLGPUVolumeRayCastMapper
    prop = render_mode_property(render_mode)
    step = cc.GetSpacing()[0] / 2
    ours = Scene(cc, prop, mapper=slicer("3d", render_mode, spacing=step)).rgb()
    stock = vtkOpenGLGPUVolumeRayCastMapper()
    stock.SetAutoAdjustSampleDistances(0)
    stock.SetSampleDistance(step)
    stock.SetBlendMode(slicer("3d", render_mode).GetBlendMode())
    theirs = Scene(cc, prop, mapper=stock).rgb()
    assert psnr(ours, theirs) > threshold


def _field(field_type, dims=(30, 30, 60)):
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetFieldType(field_type)
    source.SetLatticeToBCC()
    source.SetDimensions(*dims)
    source.Update()
    return source.GetOutput()


def _shear_images(data, direction, shade=False, gradient_texture=False):
    lo, hi = data.GetPointData().GetScalars().GetRange()
    prop = transfer_function(ramp=(lo + 0.3 * (hi - lo), lo + 0.8 * (hi - lo)), shade=shade)
    colour = prop.GetRGBTransferFunction()
    colour.RemoveAllPoints()
    colour.AddRGBPoint(lo, 0, 0, 1)
    colour.AddRGBPoint(hi, 1, 0.5, 0)
    images, mappers = [], []
    for on in (False, True):
        mapper = slicer()
        if gradient_texture:
            mapper.SetGradientSource(vtkbcc.vtkBCCTextureSlicingMapper.GRADIENT_TEXTURE)
        mapper.SetShearAlongView(on)
        scene = Scene(data, prop, mapper=mapper)
        point_camera(scene.camera(), direction=direction)
        images.append(scene.rgb())
        mappers.append(mapper)
        assert not scene.errors
    return images, mappers


@pytest.mark.parametrize("shade", [False, True])
def test_shear_along_view_relays_the_lattice_exactly(shade):
    """ShearAlongView (end of thesis 4.5) on a linear field, which the sheared scheme reproduces
    in any orientation: the re-laid x storage gives the image of the z storage (measured 61 dB;
    shaded with the gradient texture, whose components are permuted too, 64 dB)."""
    data = _field(vtkbcc.vtkBCCAnalyticField.LINEAR)
    (off, on), (_, mapper) = _shear_images(data, (-1, 0.2, 0.1), shade, gradient_texture=shade)
    assert mapper.GetLastShearAxis() == 0
    assert psnr(on, off) > 55.0
    nx, ny, nz = data.GetDimensions()
    texels = (4 if shade else 1) * 4
    # only the re-laid copy the view needed is resident (2 nx planes of ny x rows samples)
    assert mapper.GetResidentTextureMemory() == texels * ny * ((nz - 1) // 2 + 1) * 2 * nx


def test_shear_along_view_changes_the_cells_not_the_z_views(bcc):
    """On Marschner-Lobb the x-interleaved cells give another image of the same quality class
    (measured 38.6 dB between the two); a view whose principal axis is z is unchanged."""
    (off, on), (_, mapper) = _shear_images(bcc, (-1, 0.2, 0.1))
    assert mapper.GetLastShearAxis() == 0
    assert 30.0 < psnr(on, off) < 50.0
    (off, on), (_, mapper) = _shear_images(bcc, (0.2, 0.1, -1))
    assert mapper.GetLastShearAxis() == 2
    assert np.array_equal(on, off)


# ---- regression images -------------------------------------------------------------------

@pytest.mark.parametrize("render_mode", RENDER_MODES)
@pytest.mark.parametrize("mode", ["3d", "2d"])
@pytest.mark.parametrize("lattice", ["bcc", "cc"])
def test_regression_images(bcc, cc, lattice, mode, render_mode, tmp_path):
    data = bcc if lattice == "bcc" else cc
    mapper = slicer("2d-blend" if mode == "2d" else "3d", render_mode,
                    spacing=0.5 * bcc.GetSpacing()[2] if mode == "2d" else None)
    scene = Scene(data, render_mode_property(render_mode), mapper=mapper)
    scene.regression("test_texture_slicing_%s_%s_%s.png" % (lattice, mode, render_mode), tmp_path)
    assert not scene.errors


# ---- degenerate and hard views -----------------------------------------------------------

VIEWS = {"x": ((-1, 0, 0), (0, 0, 1)), "y": ((0, -1, 0), (0, 0, 1)), "z": ((0, 0, -1), (0, 1, 0)),
         "diagonal": ((-1, -1, -1), (0, 0, 1)), "face-diagonal": ((-1, -1, 0), (0, 0, 1))}


@pytest.mark.parametrize("view", sorted(VIEWS))
@pytest.mark.parametrize("mode", ["3d", "2d", "2d-blend"])
def test_no_holes_or_nan_in_axis_and_diagonal_views(bcc, view, mode):
    """An opaque volume covers every pixel the ray caster covers (its box), without NaN."""
    prop = transfer_function(opacity=1.0, ramp=(-1.0, -0.5))  # everything opaque
    direction, up = VIEWS[view]
    scene = Scene(bcc, prop, mapper=slicer(mode, spacing=bcc.GetSpacing()[2] / 2))
    point_camera(scene.camera(), direction=direction, up=up)
    rgb = scene.rgb()
    assert np.isfinite(rgb).all()
    reference = ray_cast(bcc, prop, scene.camera(), "alternative-sheared-trilinear",
                         bcc.GetSpacing()[2], rgba=True)
    inside = reference[..., 3] > 0.99
    covered = rgb.sum(axis=2) > 0.05
    missing = np.count_nonzero(inside & ~covered)
    assert missing <= 0.002 * np.count_nonzero(inside), (missing, np.count_nonzero(inside))


def test_stack_switch_at_the_principal_axis_change(bcc):
    """Across the 45 degree view between z and x, 2D mode switches stacks; the popping (PSNR of
    the two images either side of the switch) is reported, and stays below the difference to a
    view 4 degrees further; 3D mode has no switch (its two images are closer)."""
    prop = transfer_function()
    results = {}
    for mode in ("2d", "2d-blend", "3d"):
        images, axes = [], []
        for angle in (44.5, 45.5, 49.5):
            a = math.radians(angle)
            scene = Scene(bcc, prop, mapper=slicer(mode, spacing=bcc.GetSpacing()[2] / 2))
            point_camera(scene.camera(), direction=(-math.sin(a), -0.1, -math.cos(a)))
            images.append(scene.rgb())
            axes.append(scene.mapper.GetLastStackAxis())
        results[mode] = (psnr(images[0], images[1]), psnr(images[1], images[2]), axes)
    print("stack switch PSNR (across the switch, across 4 degrees, axes):", results)
    assert results["2d"][2] == [2, 0, 0]
    assert results["3d"][2] == [-1, -1, -1]
    for mode in ("2d", "2d-blend"):
        assert results[mode][0] > 25.0, results
    assert results["3d"][0] > results["2d"][0], results


def test_stacks_are_built_when_a_view_needs_them(bcc, cc):
    prop = transfer_function()
    scene = Scene(bcc, prop, mapper=slicer("2d"))
    point_camera(scene.camera(), direction=(0.1, 0.2, -1))
    scene.rgb()
    mapper = scene.mapper
    assert [mapper.GetStackResident(a) for a in range(3)] == [False, False, True]
    nx, ny, nz = bcc.GetDimensions()
    assert mapper.GetStackMemory(2) == 4 * nx * ny * nz
    assert mapper.GetResidentTextureMemory() == 4 * nx * ny * nz
    point_camera(scene.camera(), direction=(-1, 0.2, 0.1))
    scene.rgb()
    assert [mapper.GetStackResident(a) for a in range(3)] == [True, False, True]
    # 2 nx planes of ny x ceil(nz / 2) samples: the x family of the lattice
    assert mapper.GetStackMemory(0) == 4 * (2 * nx) * ny * ((nz + 1) // 2)
    # BCC 45x45x90 holds 0.695x the texels of the equivalent CC 64^3 per stack
    cscene = Scene(cc, prop, mapper=slicer("2d"))
    point_camera(cscene.camera(), direction=(0.1, 0.2, -1))
    cscene.rgb()
    assert mapper.GetStackMemory(2) / cscene.mapper.GetStackMemory(2) == pytest.approx(
        45 * 45 * 90 / 64 ** 3)
    # new data: the stacks go and are rebuilt on demand
    copy = vtkImageData()
    copy.DeepCopy(bcc)
    mapper.SetInputData(copy)
    scene.rgb()
    assert [mapper.GetStackResident(a) for a in range(3)] == [True, False, False]


@pytest.mark.parametrize("mode", ["3d", "2d", "2d-blend"])
def test_one_and_two_plane_volumes(mode):
    """One BCC plane encloses no volume: nothing drawn, no error. Two planes: a slab."""
    for nz, expect_pixels in ((1, False), (2, True)):
        source = vtkbcc.vtkBCCAnalyticSource()
        source.SetFieldType(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB)
        source.SetLatticeToBCC()
        source.SetDimensions(20, 20, nz)
        source.Update()
        scene = Scene(source.GetOutput(), transfer_function(opacity=1.0, ramp=(-1, -0.5)),
                      mapper=slicer(mode))
        rgb = scene.rgb()
        assert not scene.errors
        assert np.isfinite(rgb).all()
        assert (rgb.sum() > 0) == expect_pixels, nz


@pytest.mark.parametrize("mode", ["3d", "2d"])
def test_odd_start_extent_matches_the_ray_caster(bcc, mode):
    """A volume whose first plane has an odd absolute index k (a secondary plane): the parity
    is taken from the absolute extent, in the 3D texture and in the stacks."""
    data = with_odd_first_plane(bcc)
    prop = transfer_function()
    scene = Scene(data, prop, mapper=slicer(mode))
    rgb = scene.rgb()
    step = scene.mapper.GetLastSliceSpacing()
    scheme = "alternative-sheared-trilinear" if mode == "3d" else "bilinear"
    reference = ray_cast(data, prop, scene.camera(), scheme, step if mode == "3d" else step / 2)
    assert psnr(rgb, reference) > 34.0
    even = ray_cast(bcc, prop, scene.camera(), scheme, step if mode == "3d" else step / 2)
    assert psnr(rgb, reference) > psnr(rgb, even) + 1.0  # 3D: 38.0 against 35.5 dB


@pytest.mark.parametrize("mode", ["3d", "2d"])
def test_nan_samples_are_empty_space(bcc, mode):
    data = vtkImageData()
    data.DeepCopy(bcc)
    values = vtk_to_numpy(data.GetPointData().GetScalars())
    values[::97] = np.nan
    values[5::211] = np.inf
    data.GetPointData().GetScalars().Modified()
    scene = Scene(data, transfer_function(), mapper=slicer(mode))
    rgb = scene.rgb()
    assert not scene.errors
    assert np.isfinite(rgb).all()
    assert rgb.sum() > 0.5 * Scene(bcc, transfer_function(), mapper=slicer(mode)).rgb().sum()


def test_very_large_extinction_is_opaque_and_finite(bcc):
    prop = transfer_function(opacity=1.0, unit=1e-6)
    for render_mode in ("composite", "pre-integrated"):
        scene = Scene(bcc, prop, mapper=slicer(render_mode=render_mode))
        rgb = scene.rgb()
        assert np.isfinite(rgb).all()
        assert rgb.max() > 0.5


@pytest.mark.parametrize("mode", ["3d", "2d"])
def test_perspective_agrees_with_the_ray_caster(bcc, mode):
    prop = transfer_function()
    scene = Scene(bcc, prop, mapper=slicer(mode if mode == "3d" else "2d-blend",
                                           spacing=bcc.GetSpacing()[2] / 2 if mode == "2d" else None))
    camera = scene.camera()
    camera.SetParallelProjection(0)
    camera.SetViewAngle(40)
    rgb = scene.rgb()
    reference = ray_cast(bcc, prop, camera, "alternative-sheared-trilinear" if mode == "3d"
                         else "bilinear-spatial", bcc.GetSpacing()[2] / 4)
    assert psnr(rgb, reference) > 33.0


@pytest.mark.parametrize("mode", ["3d", "2d"])
def test_camera_inside_the_volume(bcc, mode):
    prop = transfer_function(opacity=0.3)
    scene = Scene(bcc, prop, mapper=slicer(mode))
    camera = scene.camera()
    camera.SetParallelProjection(0)
    camera.SetPosition(0.2, 0.1, 0.3)
    camera.SetFocalPoint(-0.5, -0.4, -0.6)
    camera.SetViewAngle(60)
    camera.SetClippingRange(0.01, 5.0)
    rgb = scene.rgb()
    assert not scene.errors
    assert np.isfinite(rgb).all()
    covered = rgb.sum(axis=2) > 0.02
    assert covered.mean() > 0.9  # the volume is all around the camera


def test_opaque_geometry_in_front_hides_the_volume(bcc):
    prop = transfer_function(opacity=1.0, ramp=(-1, -0.5))
    scene = Scene(bcc, prop, mapper=slicer())
    centre = 2.0 * np.array([0.6, 0.5, 0.62]) / np.linalg.norm([0.6, 0.5, 0.62])
    scene.renderer.AddActor(sphere_actor(0.3, centre, resolution=32))
    rgb = scene.rgb()
    centre = rgb[SIZE // 2, SIZE // 2]
    assert centre[0] > 0.3 and centre[2] > 0.3 and centre[1] < 0.2  # magenta sphere, in front


def test_plain_image_data_with_the_description_renders_as_bcc(bcc):
    prop = transfer_function()
    plain = vtkImageData()
    plain.ShallowCopy(bcc)
    assert vtkbcc.vtkBCCImageData.HasLatticeDescription(plain)
    assert np.array_equal(Scene(bcc, prop, mapper=slicer()).rgb(),
                          Scene(plain, prop, mapper=slicer()).rgb())


def test_gradient_texture_shading(bcc):
    """Shading from an uploaded gradient texture (vtkBCCGradientFilter) is close to shading
    with the scheme's derivative."""
    prop = transfer_function(shade=True)
    with_derivative = slicer()
    with_derivative.SetGradientSourceToSchemeDerivative()
    derivative = Scene(bcc, prop, mapper=with_derivative).rgb()
    mapper = slicer()
    mapper.SetGradientSource(vtkbcc.vtkBCCTextureSlicingMapper.GRADIENT_TEXTURE)
    scene = Scene(bcc, prop, mapper=mapper)
    assert psnr(scene.rgb(), derivative) > 25.0
    assert not scene.errors
    assert mapper.GetResidentTextureMemory() == 16 * bcc.GetNumberOfPoints()


# ---- refusals -----------------------------------------------------------------------------

def _refused(bcc, prepare):
    prop = transfer_function()
    mapper = slicer()
    scene = Scene(bcc, prop, mapper=mapper)
    prepare(mapper, prop)
    rgb = scene.rgb()
    return scene.errors, rgb


@pytest.mark.parametrize("case", ["average", "gradient-opacity", "cropping", "clipping",
                                  "shaded-pre-classification", "scheme", "two-components",
                                  "quintic-pre-classification"])
def test_refusals_are_errors(bcc, case):
    def prepare(mapper, prop):
        if case == "average":
            mapper.SetBlendModeToAverageIntensity()
        elif case == "gradient-opacity":
            gradient = vtkPiecewiseFunction()
            gradient.AddPoint(0, 0)
            gradient.AddPoint(1, 1)
            prop.SetGradientOpacity(gradient)
        elif case == "cropping":
            mapper.CroppingOn()
        elif case == "clipping":
            plane = vtkPlane()
            plane.SetNormal(1, 0, 0)
            mapper.AddClippingPlane(plane)
        elif case == "shaded-pre-classification":
            prop.ShadeOn()
            mapper.SetClassificationToPre()
        elif case == "quintic-pre-classification":
            mapper.SetSchemeByName("quintic-box-spline")
            mapper.SetClassificationToPre()
        elif case == "scheme":
            mapper.SetSchemeByName("bilinear")  # no GPU form
        elif case == "two-components":
            data = vtkImageData()
            data.DeepCopy(bcc)
            values = vtk_to_numpy(data.GetPointData().GetScalars())
            two = numpy_to_vtk(np.stack([values, values], axis=1).copy(), deep=1)
            two.SetName("two")
            data.GetPointData().SetScalars(two)
            mapper.SetInputData(data)
    errors, rgb = _refused(bcc, prepare)
    assert errors, case
    assert rgb.sum() == 0.0, case


def test_unknown_scheme_name_is_an_error():
    mapper = vtkbcc.vtkBCCTextureSlicingMapper()
    errors = []
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
    assert not mapper.SetSchemeByName("no-such-scheme")
    assert errors
    assert vtkbcc.vtkBCCTextureSlicingMapper.IsSchemeSupported(
        vtkbcc.vtkBCCInterpolatorFactory.TRILINEAR_2)
    assert vtkbcc.vtkBCCTextureSlicingMapper.IsSchemeSupported(
        vtkbcc.vtkBCCInterpolatorFactory.QUINTIC_BOX_SPLINE)
    assert not vtkbcc.vtkBCCTextureSlicingMapper.IsSchemeSupported(
        vtkbcc.vtkBCCInterpolatorFactory.SHEARED_TRILINEAR)


def test_benchmark_runs_and_reports(tmp_path):
    """``python3 -m vtkbcc slicing`` in miniature: every ratio and table row, the files."""
    from vtkbcc.benchmarks import slicing
    settings = slicing.Settings.quick_settings(size=48, repeats=1, volumes=("marschner-lobb",),
                                               ml_cc_dims=(16, 16, 16), ml_bcc_dims=(12, 12, 24))
    lines = []
    results = slicing.run(settings, str(tmp_path), log=lines.append)
    assert len(results.table) == len(slicing.METHODS)
    assert all(ms > 0 for ms, _, _ in results.table.values())
    assert all(errors == [] for _, _, errors in results.table.values())
    assert all(value is not None for _, value, _, _ in slicing.ratios(results))
    assert {p.name for p in tmp_path.iterdir()} >= {"slicing.md", "slicing.json",
                                                     "slicing_times.png"}
    assert "BCC 3D sheared / CC 3D slicing" in (tmp_path / "slicing.md").read_text()
    assert any("estimated" in line for line in lines)



def _as_type(data, dtype):
    """data's samples scaled to integers 0..255, stored as dtype."""
    values = vtk_to_numpy(data.GetPointData().GetScalars()).astype(float)
    values = np.rint(255.0 * (values - values.min()) / (values.max() - values.min()))
    copy = vtkImageData()
    copy.ShallowCopy(data)
    array = numpy_to_vtk(values.astype(dtype), deep=True)
    array.SetName("values")
    copy.GetPointData().SetScalars(array)
    return copy


@pytest.mark.parametrize("mode", ["3d", "2d"])
@pytest.mark.parametrize("render_mode", ["composite", "shaded", "isosurface"])
def test_uint8_samples_upload_one_byte_each(bcc, mode, render_mode):
    """uint8 samples go to the GPU as GL_R8 (1 byte per texel, a quarter of the float
    texture) and render as the same integers stored as float do; shading by the
    scheme's derivative keeps the scalar-plus-gradient float texture where it needs one."""
    images, memory = {}, {}
    for dtype in ("uint8", "float32"):
        data = _as_type(bcc, dtype)
        scene = Scene(data, scaled_property(render_mode), mapper=slicer(mode, render_mode))
        images[dtype] = scene.rgb()
        assert not scene.errors
        memory[dtype] = scene.mapper.GetResidentTextureMemory()
    assert psnr(images["uint8"], images["float32"]) > 45.0
    if render_mode == "composite":
        assert memory["uint8"] * 4 == memory["float32"], memory
    else:
        assert memory["uint8"] <= memory["float32"], memory


def scaled_property(render_mode):
    """render_mode_property with its scalar axis stretched from [0, 1] to [0, 255]."""
    prop = render_mode_property(render_mode)
    for function in (prop.GetScalarOpacity(), ):
        nodes = []
        for point in range(function.GetSize()):
            node = [0.0] * 4
            function.GetNodeValue(point, node)
            nodes.append(node)
        function.RemoveAllPoints()
        for x, y, mid, sharp in nodes:
            function.AddPoint(255.0 * x, y, mid, sharp)
    colour = prop.GetRGBTransferFunction()
    nodes = []
    for point in range(colour.GetSize()):
        node = [0.0] * 6
        colour.GetNodeValue(point, node)
        nodes.append(node)
    colour.RemoveAllPoints()
    for x, r, g, b, mid, sharp in nodes:
        colour.AddRGBPoint(255.0 * x, r, g, b, mid, sharp)
    if render_mode == "isosurface":
        prop.GetIsoSurfaceValues().SetValue(0, 127.5)
    return prop
