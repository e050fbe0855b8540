"""Empty-space skipping of vtkBCCTextureSlicingMapper: the image with skipping equals the image
without it within 1/255 (every mode, blend mode and classification, each 3D scheme, BCC and
Cartesian volumes, perspective, a camera inside the volume, a piece starting at an odd plane,
ShearAlongView, NaN samples, a transfer function that changes between frames, many small
islands whose pieces meet along shared edges inside the slices, early ray termination under an
opaque transfer function with geometry in front (its tests by framebuffer fetch and by the
texture give identical images), a volume of many bricks (coarser bricks), a
renderer in part of the window), skipping leaves
out slice area where the volume is empty, a site that only the quintic box spline's wide kernel
reaches is not skipped, and the refusals (cropping, clipping planes) stay. Needs a display (run
under xvfb-run).
"""
import numpy as np
import pytest
import vtkbcc
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPlane

from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401 (fixtures)
                           gaussian_blobs, point_camera, texture_slicer,
                           sphere_actor, transfer_function)

SIZE = 128
TOLERANCE = 1.0 / 255.0 + 1e-9
#: the least slice area skipped on the blobs: 3D slicing draws each slice over boxes of drawn
#: bricks, 2D slicing over the drawn bricks themselves
MIN_SKIPPED = {"3d": 0.05, "2d": 0.15, "2d-blend": 0.15}
MODES = ["3d", "2d", "2d-blend"]
RENDER_MODES = ["composite", "shaded", "tone", "pre-classified", "pre-integrated", "mip",
                "minip", "additive", "isosurface"]
SCHEMES = ["alternative-sheared-trilinear", "nearest", "barycentric", "trilinear-2",
           "cosine-bspline", "quintic-box-spline"]


def blobs(lattice="bcc", dims=(45, 45, 90)):
    """Gaussian blobs (vtkBCCAnalyticField) in [-1, 1]^3: most of the box is near 0."""
    return gaussian_blobs(lattice, dims).GetOutput()


def inverted(data):
    """1 - data: the blobs dark in a bright box (MinIP's case)."""
    out = vtkImageData()
    out.DeepCopy(data)
    values = vtk_to_numpy(out.GetPointData().GetScalars())
    values[:] = 1.0 - values
    out.GetPointData().GetScalars().Modified()
    if vtkbcc.vtkBCCImageData.SafeDownCast(data):
        bcc = vtkbcc.vtkBCCImageData()
        bcc.DeepCopy(data)
        bcc.GetPointData().GetScalars().DeepCopy(out.GetPointData().GetScalars())
        return bcc
    return out


@pytest.fixture(scope="module")
def volumes():
    found = {"bcc": blobs(), "cc": blobs("cc", (64, 64, 64))}
    found.update({key + "-inverted": inverted(value) for key, value in list(found.items())})
    return found


def slicer(mode="3d", render_mode="composite", scheme=None, skipping=True):
    return texture_slicer(mode, render_mode, scheme, skipping=skipping)


def render_property(render_mode, ramp=(0.3, 0.6)):
    shade = render_mode in ("shaded", "tone", "isosurface")
    prop = transfer_function(shade=shade, ramp=ramp, unit=2.0 if render_mode == "additive" else 0.05)
    if render_mode == "isosurface":
        prop.GetIsoSurfaceValues().SetValue(0, 0.5)
    if render_mode == "minip":
        # On the inverted blobs: visible below 0.7, transparent near the bright background.
        alpha = prop.GetScalarOpacity()
        alpha.RemoveAllPoints()
        alpha.AddPoint(0.0, 0.8)
        alpha.AddPoint(0.4, 0.8)
        alpha.AddPoint(0.7, 0.0)
        alpha.AddPoint(1.0, 0.0)
    return prop


class Pair:
    """The same scene drawn with and without skipping (two windows, one camera)."""

    def __init__(self, data, prop, size=SIZE, **options):
        self.scenes = [VolumeScene(data, slicer(skipping=skipping, **options), prop, size)
                       for skipping in (False, True)]
        self.errors = []
        for scene in self.scenes:
            scene.mapper.AddObserver(vtkCommand.ErrorEvent, lambda o, e: self.errors.append(e))
        self.camera = point_camera(self.scenes[0].renderer.GetActiveCamera())
        self.scenes[1].renderer.SetActiveCamera(self.camera)

    def images(self):
        return [scene.rgb() for scene in self.scenes]

    def compare(self):
        """(max abs difference, fraction of slice area skipped, image without skipping)."""
        full, skipped = self.images()
        assert not self.errors
        return float(np.abs(full - skipped).max()), self.scenes[1].mapper.GetLastSkippedFraction(), full


@pytest.mark.parametrize("lattice", ["bcc", "cc"])
@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("render_mode", RENDER_MODES)
def test_skipping_gives_the_same_image(volumes, lattice, mode, render_mode):
    data = volumes[lattice + ("-inverted" if render_mode == "minip" else "")]
    pair = Pair(data, render_property(render_mode), mode=mode, render_mode=render_mode)
    difference, skipped, full = pair.compare()
    assert full.max() > 0.05  # something is drawn
    assert difference <= TOLERANCE
    assert pair.scenes[0].mapper.GetLastSkippedFraction() == 0.0
    assert skipped > MIN_SKIPPED[mode], skipped  # the blobs leave much of the box empty


@pytest.mark.parametrize("scheme", SCHEMES)
def test_every_scheme_gives_the_same_image(volumes, scheme):
    pair = Pair(volumes["bcc"], render_property("composite"), scheme=scheme)
    difference, skipped, _ = pair.compare()
    assert difference <= TOLERANCE
    assert skipped > MIN_SKIPPED["3d"]


@pytest.mark.parametrize("mode", ["3d", "2d"])
@pytest.mark.parametrize("render_mode", ["composite", "pre-integrated", "isosurface"])
def test_perspective_and_a_camera_inside_the_volume(volumes, mode, render_mode):
    pair = Pair(volumes["bcc"], render_property(render_mode), mode=mode, render_mode=render_mode)
    pair.camera.SetParallelProjection(0)
    pair.camera.SetViewAngle(40)
    difference, _, full = pair.compare()
    assert full.max() > 0.05
    assert difference <= TOLERANCE
    pair.camera.SetPosition(0.05, 0.1, 0.2)  # inside the box, near a blob
    pair.camera.SetFocalPoint(-0.5, -0.4, -0.6)
    pair.camera.SetViewAngle(60)
    pair.camera.SetClippingRange(0.01, 5.0)
    difference, _, _ = pair.compare()
    assert difference <= TOLERANCE


@pytest.mark.parametrize("mode", ["3d", "2d"])
def test_a_piece_starting_at_an_odd_plane(volumes, mode):
    data = vtkbcc.vtkBCCImageData()
    data.DeepCopy(volumes["bcc"])
    extent = data.GetExtent()
    origin = list(data.GetOrigin())
    data.SetExtent(extent[0], extent[1], extent[2], extent[3], extent[4] + 1, extent[5] + 1)
    origin[2] -= data.GetSpacing()[2]
    data.SetOrigin(origin)
    difference, skipped, _ = Pair(data, render_property("composite"), mode=mode).compare()
    assert difference <= TOLERANCE
    assert skipped > MIN_SKIPPED[mode]


def test_shear_along_view(volumes):
    pair = Pair(volumes["bcc"], render_property("shaded"))
    for scene in pair.scenes:
        scene.mapper.ShearAlongViewOn()
    point_camera(pair.camera, direction=(-0.9, -0.3, -0.2))  # principal axis x: the re-laid copy
    difference, skipped, _ = pair.compare()
    assert pair.scenes[1].mapper.GetLastShearAxis() == 0
    assert difference <= TOLERANCE
    assert skipped > MIN_SKIPPED["3d"]


def test_nan_samples(volumes):
    data = vtkImageData()
    data.DeepCopy(volumes["bcc"])
    values = vtk_to_numpy(data.GetPointData().GetScalars())
    values[::997] = np.nan
    data.GetPointData().GetScalars().Modified()
    difference, _, _ = Pair(data, render_property("composite")).compare()
    assert difference <= TOLERANCE


@pytest.mark.parametrize("mode", ["3d", "2d"])
def test_transfer_function_changing_between_frames(volumes, mode):
    """The bricks are classified again when the function changes: a ramp that makes the low
    values visible draws where the first one skipped."""
    prop = render_property("composite", ramp=(0.6, 0.9))
    pair = Pair(volumes["bcc"], prop, mode=mode)
    difference, narrow, _ = pair.compare()
    assert difference <= TOLERANCE
    alpha = prop.GetScalarOpacity()
    alpha.RemoveAllPoints()
    alpha.AddPoint(0.0, 0.0)
    alpha.AddPoint(0.05, 0.0)
    alpha.AddPoint(0.4, 0.5)
    alpha.AddPoint(1.0, 0.5)
    difference, wide, _ = pair.compare()
    assert difference <= TOLERANCE
    assert wide < narrow
    alpha.AddPoint(0.0, 0.2)  # everything visible: nothing can be skipped
    difference, none, _ = pair.compare()
    assert difference <= TOLERANCE
    assert none < 1e-9


def test_a_site_only_the_wide_kernel_reaches_is_not_skipped():
    """One non-zero coefficient's worth of signal: a single bright sample beside a brick
    boundary. Its quintic box spline (whose prefiltered coefficients ring into the
    neighbouring bricks) and its sheared trilinear reconstruction are drawn the same with and
    without skipping."""
    data = blobs("bcc", (32, 32, 64))
    values = vtk_to_numpy(data.GetPointData().GetScalars())
    values[:] = 0.0
    dims = data.GetDimensions()
    i, j, k = 15, 16, 32  # the last sample of the first brick column along x (bricks of 16)
    values[i + dims[0] * (j + dims[1] * k)] = 1.0
    data.GetPointData().GetScalars().Modified()
    prop = transfer_function(opacity=1.0, ramp=(0.01, 0.05), unit=0.02)
    for scheme in ("quintic-box-spline", "alternative-sheared-trilinear"):
        pair = Pair(data, prop, scheme=scheme, size=160)
        point_camera(pair.camera, direction=(0, 0, -1), scale=0.2, up=(0, 1, 0))
        pair.camera.SetFocalPoint(*data.GetPoint(i + dims[0] * (j + dims[1] * k)))
        pair.camera.SetPosition(*(np.array(pair.camera.GetFocalPoint()) + [0, 0, 4]))
        difference, skipped, full = pair.compare()
        assert full.max() > 0.1, scheme
        assert difference <= TOLERANCE, scheme
        assert skipped > 0.5, scheme


def islands(lattice, dims, count=60, radius=0.09, seed=19):
    """`count` small Gaussian islands at random places in [-1, 1]^3 (the maximum of them), on
    the lattice and dims of gaussian_blobs: under a narrow opacity ramp the drawn bricks are
    scattered, so 3D skipping cuts the slices into many pieces of different sizes."""
    data = blobs(lattice, dims)
    centres = np.random.default_rng(seed).uniform(-0.9, 0.9, (count, 3))
    nx, ny, nz = data.GetDimensions()
    origin, spacing = np.array(data.GetOrigin()), np.array(data.GetSpacing())
    k, j, i = np.meshgrid(np.arange(nz), np.arange(ny), np.arange(nx), indexing="ij")
    shift = 0.5 * ((k + data.GetExtent()[4]) % 2) if lattice == "bcc" else 0.0
    x = origin[0] + (i + shift) * spacing[0]
    y = origin[1] + (j + shift) * spacing[1]
    z = origin[2] + k * spacing[2]
    field = np.zeros(x.shape)
    for c in centres:
        field = np.maximum(field, np.exp(-((x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2)
                                         / radius ** 2))
    probe = nx // 3 + nx * (ny // 2 + ny * (nz // 2))  # the positions are the lattice's
    assert np.allclose(data.GetPoint(probe), (x.flat[probe], y.flat[probe], z.flat[probe]))
    vtk_to_numpy(data.GetPointData().GetScalars())[:] = field.ravel()
    data.GetPointData().GetScalars().Modified()
    return data


@pytest.mark.parametrize("lattice", ["bcc", "cc"])
@pytest.mark.parametrize("direction", [(-0.6, -0.5, -0.62), (0.3, -0.8, 0.5), (0.05, 0.1, -0.99)])
def test_many_small_islands_give_no_cracks(lattice, direction):
    """Where the pieces of neighbouring boxes of drawn bricks meet inside a slice, they share
    their vertices: nearly opaque islands scattered over the volume, so that a pixel missed or
    drawn twice along a shared edge would show, give the same image as without skipping."""
    data = islands(lattice, (64, 64, 128) if lattice == "bcc" else (96, 96, 96))
    prop = transfer_function(opacity=0.9, ramp=(0.45, 0.5), unit=0.02)
    pair = Pair(data, prop, size=256)
    point_camera(pair.camera, direction=direction, scale=1.2)
    difference, skipped, full = pair.compare()
    assert full.max() > 0.3
    assert difference <= TOLERANCE
    assert skipped > 0.15, skipped


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("render_mode", ["composite", "shaded", "pre-classified", "pre-integrated",
                                         "isosurface"])
def test_opaque_pixels_end_their_rays(volumes, mode, render_mode):
    """Early ray termination (composite and iso-surface blending, front to back): under a nearly
    opaque transfer function most pixels reach full opacity inside the blobs, and the slices
    behind them are left out; a sphere in front hides part of the volume (the scene's depth
    and the termination share the depth test). The same image within 1/255."""
    prop = transfer_function(opacity=1.0, ramp=(0.2, 0.35), unit=0.005,
                             shade=render_mode in ("shaded", "isosurface"))
    if render_mode == "isosurface":
        prop.GetIsoSurfaceValues().SetValue(0, 0.5)
    pair = Pair(volumes["bcc"], prop, mode=mode, render_mode=render_mode)
    for scene in pair.scenes:
        scene.renderer.AddActor(sphere_actor(0.25, (0.4, 0.3, 0.45)))
    difference, _, full = pair.compare()
    assert (full.max(axis=2) > 0.3).mean() > 0.03  # bright, opaque blobs
    assert ((full[..., 0] > 0.5) & (full[..., 1] < 0.2) & (full[..., 2] > 0.5)).any()  # the sphere
    assert difference <= TOLERANCE


@pytest.mark.parametrize("lattice", ["bcc", "cc"])
@pytest.mark.parametrize("mode", ["3d", "2d"])
@pytest.mark.parametrize("render_mode", ["composite", "pre-integrated", "isosurface"])
@pytest.mark.parametrize("projection", ["parallel", "perspective"])
def test_termination_tests_by_framebuffer_fetch_give_the_same_image(volumes, lattice, mode,
                                                                    render_mode, projection):
    """FramebufferFetch: the early ray termination tests read the composite in place
    (EXT_shader_framebuffer_fetch) instead of sampling it between draw-buffer switches. Both
    test the same pixels after the same slabs, so the images are identical (opaque blobs, most
    pixels end early; a sphere in front hides part of the volume); with FramebufferFetch on, the
    frame says it read the framebuffer (skipped where the driver lacks the extension), off or
    without skipping it does not."""
    prop = transfer_function(opacity=1.0, ramp=(0.2, 0.35), unit=0.005,
                             shade=render_mode == "isosurface")
    if render_mode == "isosurface":
        prop.GetIsoSurfaceValues().SetValue(0, 0.5)
    scenes = [VolumeScene(volumes[lattice], slicer(mode, render_mode), prop, SIZE)
              for _ in range(2)]
    camera = point_camera(scenes[0].renderer.GetActiveCamera())
    if projection == "perspective":
        camera.SetParallelProjection(0)
        camera.SetViewAngle(40)
    errors = []
    for scene, fetch in zip(scenes, (True, False)):
        scene.mapper.SetFramebufferFetch(fetch)
        scene.mapper.AddObserver(vtkCommand.ErrorEvent, lambda o, e: errors.append(e))
        scene.renderer.SetActiveCamera(camera)
        scene.renderer.AddActor(sphere_actor(0.25, (0.4, 0.3, 0.45)))
    fetched, sampled = (scene.rgb() for scene in scenes)
    assert not errors
    assert not scenes[1].mapper.GetLastFramebufferFetch()
    if not scenes[0].mapper.GetLastFramebufferFetch():
        pytest.skip("the OpenGL driver has no EXT_shader_framebuffer_fetch")
    assert (sampled.max(axis=2) > 0.3).mean() > 0.03  # bright, opaque blobs
    assert np.array_equal(fetched, sampled)
    scenes[0].mapper.EmptySpaceSkippingOff()  # back to front: no termination tests
    scenes[0].rgb()
    assert not scenes[0].mapper.GetLastFramebufferFetch()


@pytest.mark.parametrize("lattice", ["bcc", "cc"])
@pytest.mark.parametrize("render_mode", ["composite", "mip", "isosurface"])
def test_a_volume_of_many_bricks_gives_the_same_image(lattice, render_mode):
    """Above 16384 bricks of 4^3 samples, 3D skipping takes coarser bricks (8^3 here): the
    image is still the same as without skipping."""
    data = blobs(lattice, (84, 84, 168) if lattice == "bcc" else (112, 112, 112))
    pair = Pair(data, render_property(render_mode), render_mode=render_mode)
    difference, skipped, full = pair.compare()
    assert full.max() > 0.05
    assert difference <= TOLERANCE
    assert skipped > MIN_SKIPPED["3d"], skipped


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("render_mode", ["composite", "mip", "isosurface"])
def test_a_renderer_in_part_of_the_window(volumes, mode, render_mode):
    """A renderer's viewport in part of the window, the volume reaching beyond it: the
    passes between and after the slices (early ray termination, the MIP resolve) cover the
    volume's rectangle on the screen within the viewport, so the image is the same with and
    without skipping, and the same as a window of the viewport's size."""
    prop = render_property(render_mode)
    pair = Pair(volumes["bcc"], prop, mode=mode, render_mode=render_mode)
    for scene in pair.scenes:
        scene.renderer.SetViewport(0.25, 0.125, 0.75, 0.875)  # pixels 32-96 x 16-112
    point_camera(pair.camera, scale=0.6)
    pair.camera.SetFocalPoint(0.3, 0.2, 0.1)
    difference, skipped, full = pair.compare()
    assert full.max() > 0.05
    outside = np.ones(full.shape[:2], bool)
    outside[16:112, 32:96] = False
    assert full[outside].max() == 0.0
    assert difference <= TOLERANCE
    alone = VolumeScene(volumes["bcc"], slicer(mode, render_mode), prop, 64)
    alone.window.SetSize(64, 96)
    alone.renderer.SetActiveCamera(pair.camera)
    image = alone.rgb()
    assert image.shape == (96, 64, 3)
    assert np.abs(image - pair.images()[1][16:112, 32:96]).max() <= TOLERANCE
    if render_mode == "composite":
        # Every pixel the CPU ray caster draws is drawn (nothing is cut off).
        caster = vtkbcc.vtkBCCRayCastMapper()
        caster.SetInputData(volumes["bcc"])
        caster.SetSampleDistance(alone.mapper.GetLastSliceSpacing())
        cpu = caster.RenderToImage(pair.camera, 64, 96, prop)
        cpu = vtk_to_numpy(cpu.GetPointData().GetScalars()).reshape(96, 64, 4)[..., :3]
        drawn = cpu.max(axis=2) > 0.1
        assert drawn.mean() > 0.2
        assert (image.max(axis=2)[drawn] > 0.02).all()


@pytest.mark.parametrize("case", ["cropping", "clipping"])
def test_refusals_stay(volumes, case):
    pair = Pair(volumes["bcc"], render_property("composite"))
    mapper = pair.scenes[1].mapper
    if case == "cropping":
        mapper.CroppingOn()
    else:
        plane = vtkPlane()
        plane.SetNormal(1, 0, 0)
        mapper.AddClippingPlane(plane)
    pair.scenes[1].rgb()
    assert pair.errors and mapper.GetLastSkippedFraction() == 0.0
