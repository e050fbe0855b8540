"""Empty-space skipping of vtkBCCGPURayCastMapper (Core/bccOccupancyGrid.h,
Shaders/vtkBCCEmptySpaceSkipping.glsl).

The same frame with and without skipping agrees within 1/255 on every channel of every pixel
(RGBA read back, premultiplied) for each blend mode, cropping, clipping planes, pieces of a
split volume, jittering, perspective, a camera inside the volume, each GPU scheme (the
two-lattice cubic B-spline's occupancy read back from its stacked sub-lattice texture),
Cartesian input, the NATIVE transfer-function range, and a transfer function that changes
between frames (the occupancy follows
it); a single sample just past a brick face, seen inside the neighbouring brick only
through the wide kernels (quintic box spline, two-lattice B-spline), keeps that brick
occupied; the test scenes have most bricks empty, so skipping is exercised
(GetOccupancy). Needs a display (run under xvfb-run).
"""
import numpy as np
import pytest
import vtkbcc
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import (vtkImageData, vtkPiecewiseFunction, vtkPlane,
                                           vtkPlaneCollection)
from vtkmodules.vtkRenderingCore import (vtkColorTransferFunction, vtkRenderWindow, vtkRenderer,
                                         vtkVolume, vtkVolumeProperty, vtkWindowToImageFilter)

from volume_scenes import (_WINDOWS, close_windows, display_keeper, gaussian_blobs,  # noqa: F401 (fixtures)
                           sphere_actor)
from test_pieces import update_piece

SIZE = 128
SCHEMES = ["barycentric", "alternating-sheared-trilinear", "nearest", "trilinear-2",
           "cosine-bspline", "quintic-box-spline", "two-lattice-cubic-bspline"]


def blobs(lattice="bcc", dims=(33, 33, 66)):
    """Gaussian blobs in a mostly constant background (float samples): most bricks of a
    CT-like transfer function are empty. The updated source."""
    return gaussian_blobs(lattice, dims, float_output=True)


def ct_property(low=0.35, high=0.6, opacity=0.6, shade=False):
    """Opacity 0 below `low` (the 'air'), a ramp to `opacity` at `high`; colour ramp."""
    prop = vtkVolumeProperty()
    colour = vtkColorTransferFunction()
    colour.AddRGBPoint(0.0, 0.1, 0.2, 1.0)
    colour.AddRGBPoint(0.5, 0.2, 1.0, 0.3)
    colour.AddRGBPoint(1.0, 1.0, 0.3, 0.1)
    alpha = vtkPiecewiseFunction()
    alpha.AddPoint(0.0, 0.0)
    alpha.AddPoint(low, 0.0)
    alpha.AddPoint(high, opacity)
    alpha.AddPoint(1.0, opacity)
    prop.SetColor(colour)
    prop.SetScalarOpacity(alpha)
    prop.SetScalarOpacityUnitDistance(0.1)
    prop.SetInterpolationTypeToLinear()
    prop.SetShade(shade)
    return prop


class Scene:
    """One volume, one offscreen window with alpha; RGBA (premultiplied, 0-255) per frame."""

    def __init__(self, data, prop, mapper=None, size=SIZE, perspective=False):
        self.mapper = mapper or vtkbcc.vtkBCCGPURayCastMapper()
        self.mapper.SetInputData(data)
        self.volume = vtkVolume()
        self.volume.SetMapper(self.mapper)
        self.volume.SetProperty(prop)
        self.renderer = vtkRenderer()
        self.renderer.AddVolume(self.volume)
        self.renderer.SetBackground(0, 0, 0)
        self.renderer.SetBackgroundAlpha(0)
        self.window = vtkRenderWindow()
        _WINDOWS.append(self.window)
        self.window.SetOffScreenRendering(1)
        self.window.SetAlphaBitPlanes(1)
        self.window.SetSize(size, size)
        self.window.AddRenderer(self.renderer)
        self.size = size
        camera = self.renderer.GetActiveCamera()
        camera.SetFocalPoint(0, 0, 0)
        camera.SetPosition(2.4, -3.2, 2.0)
        camera.SetViewUp(0, 0, 1)
        camera.SetParallelProjection(0 if perspective else 1)
        camera.SetParallelScale(1.5)
        camera.SetViewAngle(35.0)
        camera.SetClippingRange(0.1, 20.0)

    def rgba(self, skipping):
        self.mapper.SetEmptySpaceSkipping(skipping)
        self.window.Render()
        grab = vtkWindowToImageFilter()
        grab.SetInput(self.window)
        grab.SetInputBufferTypeToRGBA()
        grab.ReadFrontBufferOff()
        grab.ShouldRerenderOff()
        grab.Update()
        pixels = vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars())
        return pixels.reshape(self.size, self.size, 4).astype(int)

    def empty_fraction(self):
        bricks = vtkImageData()
        if not self.mapper.GetOccupancy(bricks):
            return 0.0
        occupied = vtk_to_numpy(bricks.GetPointData().GetScalars())
        return float((occupied == 0).mean())

    def compare(self, min_empty=0.2, min_drawn=0.05):
        """Renders with and without skipping: the largest channel difference (0-255), after
        checking that the skipping frame had empty bricks and the image is not empty."""
        on = self.rgba(True)
        empty = self.empty_fraction()
        off = self.rgba(False)
        assert self.empty_fraction() == 0.0  # off: nothing skipped
        assert empty >= min_empty, "only %.2f of the bricks are empty" % empty
        assert (off[..., 3] > 2).mean() >= min_drawn, "the volume is not drawn"
        return int(np.abs(on - off).max())


def inverted(image):
    """A copy of `image` with the scalars s -> 1 - s."""
    out = vtkbcc.vtkBCCImageData()
    out.DeepCopy(image)
    scalars = out.GetPointData().GetScalars()
    values = vtk_to_numpy(scalars)
    values[:] = 1.0 - values
    scalars.Modified()
    return out


@pytest.fixture(scope="module")
def bcc():
    return blobs().GetOutput()


def test_skipping_is_on_by_default():
    assert vtkbcc.vtkBCCGPURayCastMapper().GetEmptySpaceSkipping()


@pytest.mark.parametrize("scheme", SCHEMES)
def test_composite_each_scheme(bcc, scheme):
    scene = Scene(bcc, ct_property())
    assert scene.mapper.SetSchemeByName(scheme)
    assert scene.compare() <= 1


def test_composite_shaded_with_gradient_opacity(bcc):
    prop = ct_property(shade=True)
    gradient = vtkPiecewiseFunction()
    gradient.AddPoint(0.0, 0.2)
    gradient.AddPoint(2.0, 1.0)
    prop.SetGradientOpacity(gradient)
    assert Scene(bcc, prop).compare() <= 1


def spike(dims=(32, 32, 64), site=(17, 15, 31)):
    """A BCC volume of zeros with one sample of 1 at `site` (i, j, k) and one of -1 at the
    first corner (so the scalar range, over which VTK spreads the transfer function, holds
    both signs), float scalars."""
    from vtkmodules.util.numpy_support import numpy_to_vtk

    image = vtkbcc.vtkBCCImageData()
    image.SetDimensions(*dims)
    image.SetSpacing(2.0 / dims[0], 2.0 / dims[0], 1.0 / dims[0])
    image.SetOrigin(-1.0, -1.0, -0.5 * dims[2] / dims[0])
    values = np.zeros(dims[::-1], dtype=np.float32)
    values[site[2], site[1], site[0]] = 1.0
    values[0, 0, 0] = -1.0
    array = numpy_to_vtk(values.ravel(), deep=True)
    array.SetName("spike")
    image.GetPointData().SetScalars(array)
    return image


def spike_brick_occupied(scene):
    """Whether the last frame's brick just before u_x = 16, at the spike's y and z, is occupied."""
    scene.rgba(True)
    bricks = vtkImageData()
    assert scene.mapper.GetOccupancy(bricks)
    occupied = vtk_to_numpy(bricks.GetPointData().GetScalars()).reshape(
        bricks.GetDimensions()[::-1])
    size = int(round(bricks.GetSpacing()[0] / spike().GetSpacing()[0]))  # brick edge, samples
    return bool(occupied[31 // size, 15 // size, 16 // size - 1])


@pytest.mark.parametrize("scheme", ["quintic-box-spline", "two-lattice-cubic-bspline"])
def test_sample_past_a_brick_face_reached_by_wide_kernels(scheme):
    """One sample just past a brick face (site i = 17 of an odd plane, u_x = 17.5; a brick of 2
    or 4 samples ends at u_x = 16) gives, under the interpolating wide kernels, values at the
    points of the brick before (their negative lobe there: the transfer function shows both
    signs and hides only values near 0). That brick is empty for barycentric
    interpolation (its reach ends at u_x = 17) and must stay occupied for the wide kernels; the
    images with and without skipping agree."""
    prop = ct_property()
    alpha = prop.GetScalarOpacity()
    alpha.RemoveAllPoints()
    for x, y in ((-1.0, 0.8), (-0.02, 0.8), (-0.01, 0.0), (0.01, 0.0), (0.02, 0.8),
                 (1.0, 0.8)):
        alpha.AddPoint(x, y)
    prop.SetScalarOpacityUnitDistance(0.05)
    scenes = {}
    for name in ("barycentric", scheme):
        scene = Scene(spike(), prop)
        assert scene.mapper.SetSchemeByName(name)
        scenes[name] = scene
    assert not spike_brick_occupied(scenes["barycentric"])
    assert spike_brick_occupied(scenes[scheme])
    assert scenes[scheme].compare(min_empty=0.4, min_drawn=0.002) <= 1


@pytest.mark.parametrize("mode", ["mip", "minip", "average", "additive", "isosurface"])
def test_each_blend_mode(bcc, mode):
    prop = ct_property()
    scene = Scene(bcc, prop)
    mapper = scene.mapper
    min_empty, min_drawn = 0.2, 0.05
    if mode == "mip":
        mapper.SetBlendModeToMaximumIntensity()
    elif mode == "minip":
        # The blobs inverted (high background): opacity 0 from 0.8 up, so the background
        # bricks are empty and MinIP shows the blobs' low cores.
        scene.mapper.SetInputData(inverted(bcc))
        mapper.SetBlendModeToMinimumIntensity()
        alpha = prop.GetScalarOpacity()
        alpha.RemoveAllPoints()
        alpha.AddPoint(0.0, 0.8)
        alpha.AddPoint(0.6, 0.8)
        alpha.AddPoint(0.8, 0.0)
        alpha.AddPoint(1.0, 0.0)
    elif mode == "average":
        mapper.SetBlendModeToAverageIntensity()
        mapper.SetAverageIPScalarRange(0.3, 1.0)
    elif mode == "additive":
        mapper.SetBlendModeToAdditive()
    else:
        mapper.SetBlendModeToIsoSurface()
        prop.GetIsoSurfaceValues().SetValue(0, 0.5)
        prop.SetShade(True)
        min_drawn = 0.02
    assert scene.compare(min_empty=min_empty, min_drawn=min_drawn) <= 1


def test_mip_keeps_transparent_maxima(bcc):
    """MIP with the high values transparent: a skipped brick's maximum could hide (with
    opacity 0) a smaller visible maximum elsewhere on the ray; such bricks are not empty."""
    prop = ct_property()
    alpha = prop.GetScalarOpacity()
    alpha.RemoveAllPoints()
    alpha.AddPoint(0.0, 0.0)
    alpha.AddPoint(0.2, 0.0)
    alpha.AddPoint(0.3, 0.8)
    alpha.AddPoint(0.5, 0.0)
    alpha.AddPoint(1.0, 0.0)
    scene = Scene(bcc, prop)
    scene.mapper.SetBlendModeToMaximumIntensity()
    assert scene.compare() <= 1


def test_native_transfer_function_range(bcc):
    """The NATIVE scalar-opacity range type: VTK spreads the function's own range over the
    array's range (its texture's normalisation); the classification reads the table the same
    way."""
    prop = ct_property()
    alpha = prop.GetScalarOpacity()
    alpha.RemoveAllPoints()
    # Over [0, 2]: a sample v of the blobs (range about [0, 1]) reads it at 2 v, so the
    # samples above 0.4 are visible (read in data units, those above 0.8 would be).
    for x, y in ((0.0, 0.0), (0.8, 0.0), (1.2, 0.6), (2.0, 0.6)):
        alpha.AddPoint(x, y)
    scene = Scene(bcc, prop)
    scene.mapper.SetScalarOpacityRangeType(1)  # vtkGPUVolumeRayCastMapper.NATIVE
    assert scene.compare() <= 1


def test_cropping_and_clipping_planes(bcc):
    scene = Scene(bcc, ct_property())
    mapper = scene.mapper
    mapper.CroppingOn()
    mapper.SetCroppingRegionPlanes(-0.6, 0.5, -1, 1, -0.7, 0.8)
    mapper.SetCroppingRegionFlagsToSubVolume()
    assert scene.compare(min_drawn=0.01) <= 1
    mapper.CroppingOff()
    plane = vtkPlane()
    plane.SetOrigin(0.1, 0.0, 0.0)
    plane.SetNormal(0.6, 0.3, -0.74)
    planes = vtkPlaneCollection()
    planes.AddItem(plane)
    mapper.SetClippingPlanes(planes)
    assert scene.compare(min_drawn=0.01) <= 1


def test_jittering_and_perspective(bcc):
    scene = Scene(bcc, ct_property(), perspective=True)
    assert scene.compare() <= 1
    scene.mapper.UseJitteringOn()
    assert scene.compare() <= 1


def test_camera_inside_the_volume(bcc):
    scene = Scene(bcc, ct_property(), perspective=True)
    camera = scene.renderer.GetActiveCamera()
    camera.SetPosition(0.3, -0.45, 0.2)
    camera.SetFocalPoint(-0.5, 0.6, -0.3)
    camera.SetViewAngle(70.0)
    camera.SetClippingRange(0.01, 10.0)
    assert scene.compare(min_drawn=0.02) <= 1


def test_transfer_function_change_between_frames(bcc):
    """The occupancy is reclassified when the transfer function changes: a frame after a
    change equals the frame of a fresh mapper with that function, with and without skipping."""
    prop = ct_property(low=0.6, high=0.8)
    scene = Scene(bcc, prop)
    before = scene.rgba(True)
    empty_before = scene.empty_fraction()
    alpha = prop.GetScalarOpacity()
    alpha.RemoveAllPoints()
    for x, y in ((0.0, 0.0), (0.25, 0.0), (0.5, 0.6), (1.0, 0.6)):
        alpha.AddPoint(x, y)
    after = scene.rgba(True)
    empty_after = scene.empty_fraction()
    assert empty_after < empty_before  # more of the volume is visible now
    assert np.abs(after - before).max() > 20  # the change shows
    assert np.abs(after - scene.rgba(False)).max() <= 1
    fresh = Scene(bcc, ct_property(low=0.25, high=0.5))
    assert np.abs(after - fresh.rgba(False)).max() <= 1


def test_pieces_with_skipping_composite_like_without(bcc):
    """Each piece of a split volume (ghost planes, the owned region drawn) gives the same image
    with and without skipping, so the ownership of samples is unchanged."""
    source = blobs()
    whole = source.GetOutput().GetExtent()
    for piece in range(2):
        image = update_piece(source, piece, 2, 3)
        scene = Scene(image, ct_property())
        scene.mapper.SetWholeExtent(whole)
        assert scene.compare(min_empty=0.1, min_drawn=0.02) <= 1


def test_cartesian_input(bcc):
    cc = blobs("cc", (33, 33, 33)).GetOutput()
    scene = Scene(cc, ct_property())
    assert scene.compare() <= 1
    source = blobs("cc", (33, 33, 33))
    piece = update_piece(source, 1, 2, 1)
    scene = Scene(piece, ct_property())
    scene.mapper.SetWholeExtent(source.GetOutput().GetExtent())
    assert scene.compare(min_empty=0.1, min_drawn=0.02) <= 1


def test_isosurface_with_cropping_and_pieces(bcc):
    """Iso-surfaces where cropping or a piece's owned region leaves samples out are not skipped
    (VTK compares each sample with the last one it took, across the gap): no empty bricks in
    the frame, and the same image; with clipping planes they are skipped."""
    prop = ct_property()
    prop.GetIsoSurfaceValues().SetValue(0, 0.5)
    prop.SetShade(True)
    scene = Scene(bcc, prop)
    scene.mapper.SetBlendModeToIsoSurface()
    scene.mapper.CroppingOn()
    scene.mapper.SetCroppingRegionPlanes(-0.3, 0.6, -0.9, 0.2, -0.5, 0.7)
    scene.mapper.SetCroppingRegionFlagsToCross()
    assert scene.compare(min_empty=0.0, min_drawn=0.01) <= 1
    scene.rgba(True)
    assert scene.empty_fraction() == 0.0
    scene.mapper.CroppingOff()
    assert scene.compare(min_drawn=0.01) <= 1  # skipped again
    # VTK clips each ray's ends (no samples left out inside it): still skipped.
    plane = vtkPlane()
    plane.SetOrigin(0.1, 0.0, 0.0)
    plane.SetNormal(0.6, 0.3, -0.74)
    planes = vtkPlaneCollection()
    planes.AddItem(plane)
    scene.mapper.SetClippingPlanes(planes)
    assert scene.compare(min_drawn=0.005) <= 1
    source = blobs()
    whole = source.GetOutput().GetExtent()
    for piece in range(2):
        scene = Scene(update_piece(source, piece, 2, 3), prop)
        scene.mapper.SetBlendModeToIsoSurface()
        scene.mapper.SetWholeExtent(whole)
        assert scene.compare(min_empty=0.0, min_drawn=0.005) <= 1
        scene.rgba(True)
        assert scene.empty_fraction() == 0.0


def cube(lattice="bcc", dims=(32, 32, 64), low=-0.45, high=0.4):
    """Zeros with a cube of ones over [low, high]^3 (float samples): sharp faces, so the
    first and last samples of a ray inside the occupied bricks are visible under a transfer
    function that shows every value above 0."""
    from vtkmodules.util.numpy_support import numpy_to_vtk

    if lattice == "bcc":
        image = vtkbcc.vtkBCCImageData()
        spacing = (2.0 / dims[0], 2.0 / dims[0], 1.0 / dims[0])
    else:
        image = vtkImageData()
        spacing = (2.0 / dims[0],) * 3
    image.SetDimensions(*dims)
    image.SetSpacing(*spacing)
    image.SetOrigin(-1.0, -1.0, -0.5 * (dims[2] - 1) * spacing[2])
    points = np.array([image.GetPoint(n) for n in range(image.GetNumberOfPoints())])
    inside = np.all((points >= low) & (points <= high), axis=1)
    array = numpy_to_vtk(inside.astype(np.float32), deep=True)
    array.SetName("cube")
    image.GetPointData().SetScalars(array)
    return image


def faint_property():
    """Opacity 0 up to 0.003 (beyond the classification's margin of two table entries) and a
    faint 0.05 from 0.006 up, colour by value: every sample with a value on the cube's faces
    adds to the pixel, and the rays cross the cube."""
    prop = ct_property()
    alpha = prop.GetScalarOpacity()
    alpha.RemoveAllPoints()
    for x, y in ((0.0, 0.0), (0.003, 0.0), (0.006, 0.05), (1.0, 0.05)):
        alpha.AddPoint(x, y)
    prop.SetScalarOpacityUnitDistance(0.02)
    return prop


@pytest.mark.parametrize("lattice", ["bcc", "cc"])
@pytest.mark.parametrize("mode", ["composite", "additive", "isosurface"])
def test_rays_keep_the_samples_at_the_faces_of_occupied_bricks(lattice, mode):
    """The ray is cut to its samples from the first to the last one in an occupied brick: on a
    cube whose faces jump from 0 to 1 within one site, every sample with a value there
    visible, the image with skipping equals the one without, orthographic and perspective,
    with jittering, Cartesian and BCC, two iso-values."""
    prop = faint_property()
    if mode == "isosurface":
        prop.GetIsoSurfaceValues().SetValue(0, 0.3)
        prop.GetIsoSurfaceValues().SetValue(1, 0.6)
    for perspective, jittering in ((False, False), (True, True)):
        scene = Scene(cube(lattice, (32, 32, 64) if lattice == "bcc" else (32, 32, 32)),
                      prop, perspective=perspective)
        if mode == "additive":
            scene.mapper.SetBlendModeToAdditive()
        elif mode == "isosurface":
            scene.mapper.SetBlendModeToIsoSurface()
        scene.mapper.SetUseJittering(jittering)
        assert scene.compare(min_empty=0.3, min_drawn=0.1) <= 1


def test_opaque_geometry_ends_the_rays():
    """An opaque sphere inside the volume: VTK ends each ray at the depth buffer, and the cut
    to the occupied bricks keeps that end."""
    scene = Scene(cube(), faint_property())
    scene.renderer.AddActor(sphere_actor(0.3, (0.1, -0.1, 0.0)))
    assert scene.compare(min_empty=0.3, min_drawn=0.1) <= 1
