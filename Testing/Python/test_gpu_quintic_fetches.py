"""The quintic box spline's three GPU evaluations (vtkBCCGPURayCastMapper.QuinticEvaluation).

The paired texel form (value and gradient in the sorted frame, 22 texel fetches of a site and its
partner as 12-bit fixed point) and the 16 hardware linear fetches (float sub-lattice grids)
reconstruct the same function: their images agree to 8-bit rounding on every blend mode, shaded,
with an odd first plane and with empty-space skipping off (iso-surfaces but for the few rays that
graze the surface within the quantisation). The
sample-layout form (32 float texel fetches cell by cell) reconstructs it too. Every layout's
padding holds the CPU evaluator's coefficients beyond the faces (its boundary extension), so
every form equals the CPU kernel up to the faces. Point values: the MIP of a small random volume along
oblique rays agrees with the maximum of vtkBCCQuinticBoxSplineInterpolator.Evaluate along the
same rays (the reconstruction, not only the image, is the CPU kernel's). Needs a display (run
under xvfb-run).
"""
import re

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
def test_the_sub_lattice_forms_give_the_same_image(bcc, case):
    data = with_odd_first_plane(bcc) if case == "odd-first-plane" else bcc
    mode = case if case in ("mip", "isosurface") else "composite"
    images = {form: quintic_image(data, transfer_function(ramp=(0.45, 0.55),
                                                          shade=case in ("shaded", "isosurface")),
                                  form, mode, skipping=case != "no-skipping")
              for form in FORMS}
    reference = images["texel-fetches"]
    assert reference.max() > 0.2  # something is drawn
    difference = np.abs(images["linear-fetches"] - reference).max(axis=2)
    if mode == "isosurface":
        # The texel form's 12-bit coefficients move values by at most half a step (about
        # 1e-4 of the range here): only rays that graze the surface may hit or miss it.
        assert np.mean(difference > 2.0 / 255.0 + 1e-9) <= 1e-3
    else:
        assert difference.max() <= 2.0 / 255.0 + 1e-9


def test_switching_forms_on_one_mapper(bcc):
    """The uploaded texture follows the form (paired texels, float sub-lattice grids, samples'
    layout) and back."""
    prop = transfer_function(ramp=(0.45, 0.55))
    mapper = Mapper()
    mapper.SetSchemeByName("quintic-box-spline")
    scene = VolumeScene(bcc, mapper, prop, SIZE)
    point_camera(scene.renderer.GetActiveCamera())
    images = []
    for form in ("sample-layout", "linear-fetches", "sample-layout", "texel-fetches",
                 "linear-fetches", "texel-fetches"):
        mapper.SetQuinticEvaluation(FORMS[form])
        images.append(scene.rgb())
    mapper.SetSchemeByName("barycentric")
    barycentric = scene.rgb()
    assert np.array_equal(images[2], images[0])  # the samples' layout again
    assert np.array_equal(images[4], images[1])  # the float grids again after the paired texels
    assert np.array_equal(images[5], images[3])
    assert np.abs(images[3] - images[1]).max() <= 2.0 / 255.0 + 1e-9
    # the layouts agree up to the faces (each pads with the CPU evaluator's coefficients)
    assert np.abs(images[1] - images[0]).max() <= 2.0 / 255.0 + 1e-9
    assert np.abs(barycentric - images[1]).max() > 10.0 / 255.0


def test_the_paired_texture_holds_half_the_bytes(bcc, monkeypatch):
    """The default form's texture (two 12-bit coefficients per float texel) takes about half the
    bytes of the float sub-lattice grids: read from the refusal of a texture budget below both
    (vtkBCCTextureLimits' VTKBCC_MAX_TEXTURE_BYTES testing hook)."""
    from vtkbcc import io as bccio

    monkeypatch.setenv("VTKBCC_MAX_TEXTURE_BYTES", "1000")
    named = {}
    for form in ("texel-fetches", "linear-fetches"):
        mapper = Mapper()
        assert mapper.SetSchemeByName("quintic-box-spline")
        mapper.SetQuinticEvaluation(FORMS[form])
        scene = VolumeScene(bcc, mapper, transfer_function(), 48)
        with bccio.capture_vtk_errors(mapper) as errors:
            scene.rgb()
        assert len(errors) == 1, errors
        texels = re.search(r"(\d+) x (\d+) x (\d+) texels", errors[0])
        named[form] = int(re.search(r"B each: (\d+) bytes", errors[0]).group(1))
        assert named[form] == 4 * np.prod([int(g) for g in texels.groups()])
    # both pad by BoxSplinePadding sites per side; the paired grid has one plane of texels per
    # two planes of samples
    assert named["texel-fetches"] <= 0.55 * named["linear-fetches"]
    nx, ny, nz = bcc.GetDimensions()
    assert named["texel-fetches"] <= 4 * (nx + 6) * (ny + 6) * (nz // 2 + 7)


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


def ray_maxima(interpolator, camera, size, bounds, step, ends=False):
    """Per pixel (rows bottom-up) the largest value of `interpolator` on the pixel's
    orthographic ray at spacing `step`, over the part of the ray inside `bounds`; with `ends`,
    also whether it lies at either end of that part (within 4 steps)."""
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
    at_end = np.zeros((size, size), bool)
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
        masked = np.where(inside, f, -np.inf)
        maxima[row] = masked.max(axis=1)
        where = masked.argmax(axis=1)
        first = inside.argmax(axis=1)
        last = inside.shape[1] - 1 - inside[:, ::-1].argmax(axis=1)
        at_end[row] = (where - first < 4) | (last - where < 4)
    return (maxima, at_end) if ends else maxima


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


def face_volume(axis, side, dims=(12, 12, 24)):
    """A BCC volume on [-1, 1]^3 with a smooth ridge parallel to one face, one sample spacing
    T inside it (0.2 + 0.8 exp(-((d - T) / 0.6 T)^2) at distance d, modulated along the face):
    the maximum along most rays lies within 2 samples of that face, where the sites the GPU
    reads beyond the face carry weight."""
    data = marschner_lobb(dims=dims)
    points = np.array([data.GetPoint(i) for i in range(data.GetNumberOfPoints())])
    bounds = data.GetBounds()
    face = bounds[2 * axis] if side == "low" else bounds[2 * axis + 1]
    T = data.GetSpacing()[0]
    d = np.abs(points[:, axis] - face)
    u, v = (points[:, a] for a in range(3) if a != axis)
    values = 0.2 + 0.8 * np.exp(-((d - T) / (0.6 * T)) ** 2) * (0.8 + 0.2 * np.cos(2 * u) * np.cos(3 * v))
    array = numpy_to_vtk(values.astype(np.float32), deep=1)
    array.SetName("values")
    data.GetPointData().SetScalars(array)
    return data


FACE_FORMS = ("texel-fetches", "linear-fetches", "sample-layout")
FACES = [(axis, side) for axis in range(3) for side in ("low", "high")]


@pytest.mark.parametrize("face", FACES, ids=["%s-%s" % ("xyz"[a], s) for a, s in FACES])
def test_values_within_two_samples_of_each_face_are_the_cpu_kernels(face):
    """Each form's texture padding holds the CPU evaluator's coefficients beyond the faces (its
    boundary extension), so the GPU reconstructs vtkBCCQuinticBoxSplineInterpolator up to the
    faces: with the largest samples within 2 samples of one face, the MIP along each ray (its
    maximum near that face) equals the CPU kernel's maximum along the ray, for every form. Rays whose maximum lies where they enter or leave the volume are left
    out (there the value depends on where the first sample falls, not on the reconstruction)."""
    axis, side = face
    data = face_volume(axis, side)
    spline = vtkbcc.vtkBCCQuinticBoxSplineInterpolator()
    spline.SetPrefilterToInterpolating()
    assert spline.Initialize(data)
    low, high = 0.0, 1.3
    size = 32
    h = min(data.GetSpacing()[2], data.GetSpacing()[0] / np.sqrt(2.0))
    # The rays enter through the face (the ray caster's loop has a bounded number of steps).
    direction = [-0.6, -0.5, -0.62]
    direction[axis] = 0.6 if side == "low" else -0.6
    cpu = None
    for form in FACE_FORMS:
        mapper = Mapper()
        assert mapper.SetSchemeByName("quintic-box-spline")
        mapper.SetQuinticEvaluation(FORMS[form])
        mapper.SetBlendModeToMaximumIntensity()
        mapper.SetAutoAdjustSampleDistances(0)
        mapper.SetSampleDistance(h / 16.0)
        scene = VolumeScene(data, mapper, gray_mip_property(low, high), size)
        camera = point_camera(scene.renderer.GetActiveCamera(), direction=direction, scale=1.2)
        gpu = scene.rgb()[..., 0]
        if cpu is None:
            bounds = mapper.GetBounds()
            cpu, at_end = ray_maxima(spline, camera, size, bounds, h / 64.0, ends=True)
            cpu = (cpu - low) / (high - low)
            hit = np.isfinite(cpu) & (cpu > 0.5 / 1.3) & ~at_end  # maxima near the face
            assert hit.sum() > 100
        error = np.abs(gpu - np.clip(cpu, 0.0, 1.0))[hit]
        assert error.max() <= 2.0 / 255.0, (form, error.max() * 255, np.sort(error)[-5:] * 255)


SLICING_CASES = ["random"] + ["ridge-%s-%s" % ("xyz"[a], s) for a, s in FACES]


@pytest.mark.parametrize("case", SLICING_CASES)
def test_texture_slicing_mip_equals_the_cpu_kernels_maximum(case):
    """vtkBCCTextureSlicingMapper evaluates the same paired sorted-frame form (the shared GLSL):
    with dense slices its MIP equals the CPU kernel's maximum along the rays to 8-bit rounding,
    in the middle of the volume and up to each face (the padding holds the CPU evaluator's
    coefficients beyond the faces; the cell-by-cell form clamps there and fails the faces)."""
    from volume_scenes import texture_slicer

    if case == "random":
        data, direction, low, high = random_volume(), [-0.6, -0.5, -0.62], -0.2, 1.2
    else:
        axis, side = "xyz".index(case.split("-")[1]), case.split("-")[2]
        data, low, high = face_volume(axis, side), 0.0, 1.3
        direction = [-0.6, -0.5, -0.62]
        direction[axis] = 0.6 if side == "low" else -0.6
    spline = vtkbcc.vtkBCCQuinticBoxSplineInterpolator()
    spline.SetPrefilterToInterpolating()
    assert spline.Initialize(data)
    size = 32
    h = min(data.GetSpacing()[2], data.GetSpacing()[0] / np.sqrt(2.0))
    mapper = texture_slicer(render_mode="mip", scheme="quintic-box-spline", spacing=h / 16.0)
    scene = VolumeScene(data, mapper, gray_mip_property(low, high), size)
    camera = point_camera(scene.renderer.GetActiveCamera(), direction=direction, scale=1.2)
    gpu = scene.rgb()[..., 0]
    cpu, at_end = ray_maxima(spline, camera, size, data.GetBounds(), h / 64.0, ends=True)
    cpu = (cpu - low) / (high - low)
    hit = np.isfinite(cpu) & (cpu > (0.2 if case == "random" else 0.5 / 1.3)) & ~at_end
    assert hit.sum() > 100
    error = np.abs(gpu - np.clip(cpu, 0.0, 1.0))[hit]
    assert error.max() <= 2.0 / 255.0, (error.max() * 255, np.sort(error)[-5:] * 255)


SLICING_MODES = ["composite", "shaded", "tone", "pre-integrated", "pre-integrated-shaded", "mip",
                 "minip", "additive", "isosurface", "isosurface-shaded"]


def blob_volume(dims=(20, 20, 40), inverted=False):
    """A broad Gaussian on [-1, 1]^3 (0.9 at the centre, below 0.03 at the faces; `inverted`:
    one minus it): smooth at the lattice's resolution, so every accurate scheme reconstructs
    nearly the same function."""
    data = marschner_lobb(dims=dims)
    points = np.array([data.GetPoint(i) for i in range(data.GetNumberOfPoints())])
    values = 0.9 * np.exp(-np.sum(points ** 2, axis=1) / 0.3)
    values = 1.0 - values if inverted else values
    array = numpy_to_vtk(values.astype(np.float32), deep=1)
    array.SetName("values")
    data.GetPointData().SetScalars(array)
    return data


@pytest.mark.parametrize("mode", SLICING_MODES)
def test_texture_slicing_modes_agree_with_barycentric_on_a_smooth_field(mode):
    """Every render mode of the paired form, those that reconstruct a fragment at several
    points (slab back, iso-surface hit, gradient: one loop) included, gives the image of the
    barycentric scheme, an independent reconstruction, on a field smooth at the lattice's
    resolution (both are within about 1e-3 of it), to a few 8-bit levels."""
    from volume_scenes import texture_slicer

    data = blob_volume(inverted=mode == "minip")  # (MinIP: the minimum in the middle)
    base = mode.replace("-shaded", "")
    shaded = mode.endswith("shaded") or base == "tone"
    images = {}
    for scheme in ("quintic-box-spline", "barycentric"):
        prop = transfer_function(ramp=(0.0, 0.6) if mode == "minip" else (0.2, 0.8), shade=shaded)
        prop.GetIsoSurfaceValues().SetValue(0, 0.5)
        mapper = texture_slicer(render_mode=base, scheme=scheme)
        scene = VolumeScene(data, mapper, prop, 64)
        point_camera(scene.renderer.GetActiveCamera())
        images[scheme] = scene.rgb()
    quintic = images["quintic-box-spline"]
    assert quintic.max() > 0.2  # drawn
    difference = np.abs(quintic - images["barycentric"])
    assert difference.max() <= 6.0 / 255.0, difference.max() * 255
    assert difference.mean() <= 0.5 / 255.0, difference.mean() * 255
