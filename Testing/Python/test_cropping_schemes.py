"""Cropping and clipping planes cut every GPU scheme where the planes are (world coordinates).

vtkBCCGPURayCastMapper hands VTK a texture whose size depends on the scheme (the samples'
layout, or the padded sub-lattice grids of the quintic box spline's texel and linear-fetch
forms and of the two-lattice cubic B-spline). VTK 9.2 maps the cropping planes to texture
coordinates without the texel-centre map of point data that the rays carry (clipping planes
were off by the same amount), which moved the cut by (x - centre) / (n - 1) for a texture of
n texels, differently per scheme; the mapper hands VTK the planes through that map
(TexelCentreMap in vtkBCCGPURayCastMapper.cxx).

Looking down an axis with a parallel projection, the cropped image is the uncropped image
where VTK keeps every region the pixel's ray crosses (vtkVolumeMapper's 27-region flags:
subvolume, fence, inverted fence, cross, inverted cross) and black where it keeps none (rays
kept in part are not checked); the planes lie on pixel edges, half a pixel from the nearest
ray (the old cut was farther off than that). The same for clipping planes parallel to the
view, also on a moved and turned volume. On an oblique view the quintic's sub-lattice forms,
cropped, equal its cell-by-cell form (sample layout), cropped, on the Gaussian blobs (near 0
at the faces, where the layouts' boundary extensions differ, see
test_gpu_quintic_fetches.py). Texture slicing refuses cropping and clipping planes (an error,
no image). Needs a display (run under xvfb-run).
"""
import numpy as np
import pytest
import vtkbcc
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkPlane

from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401 (fixtures)
                           gaussian_blobs, marschner_lobb, point_camera,
                           transfer_function)

Mapper = vtkbcc.vtkBCCGPURayCastMapper
#: (scheme, quintic evaluation or None)
SCHEMES = {"barycentric": ("barycentric", None),
           "sheared": ("alternating-sheared-trilinear", None),
           "quintic-sample-layout": ("quintic-box-spline", Mapper.QUINTIC_SAMPLE_LAYOUT),
           "quintic-texel-fetches": ("quintic-box-spline", Mapper.QUINTIC_TEXEL_FETCHES),
           "quintic-linear-fetches": ("quintic-box-spline", Mapper.QUINTIC_LINEAR_FETCHES),
           "two-lattice": ("two-lattice-cubic-bspline", None)}
FLAGS = ["SubVolume", "Fence", "InvertedFence", "Cross", "InvertedCross"]
SIZE = 160
HALF_WIDTH = 1.2  # the parallel view's half width (world units); the volume is [-1, 1]^3
PIXEL = 2.0 * HALF_WIDTH / SIZE
TOLERANCE = 2.0 / 255.0 + 1e-9


def pixel_edge(k):
    """The world coordinate of the edge between pixel columns k - 1 and k."""
    return -HALF_WIDTH + k * PIXEL


#: Two cut positions on each of the image's axes (pixel edges, off centre: the old cut's error
#: grew with the distance from the centre).
LOW, HIGH = pixel_edge(46), pixel_edge(106)  # -0.51, 0.39
LOW2, HIGH2 = pixel_edge(40), pixel_edge(113)  # -0.6, 0.495


@pytest.fixture(scope="module")
def bcc():
    return marschner_lobb()


def mapper_of(name):
    scheme, form = SCHEMES[name]
    mapper = Mapper()
    assert mapper.SetSchemeByName(scheme)
    if form is not None:
        mapper.SetQuinticEvaluation(form)
    return mapper


def axis_view(data, mapper, axis, prop=None):
    """The parallel view down -axis (z: image columns x, rows y; x: columns y, rows z), each
    pixel PIXEL wide, centred on the origin."""
    scene = VolumeScene(data, mapper, prop or transfer_function(ramp=(0.45, 0.55)), SIZE)
    direction = [0.0, 0.0, 0.0]
    direction[axis] = -1.0
    camera = point_camera(scene.renderer.GetActiveCamera(), direction=direction,
                          scale=HALF_WIDTH, up=(0, 1, 0) if axis == 2 else (0, 0, 1))
    assert camera.GetParallelProjection()
    return scene


def pixel_centres():
    return -HALF_WIDTH + (np.arange(SIZE) + 0.5) * PIXEL


def region_index(values, low, high):
    """0, 1, 2: below `low`, between, above `high` (VTK's region coordinate along one axis)."""
    return np.where(values < low, 0, np.where(values > high, 2, 1))


def kept_mask(flags_value, column_regions, row_regions, view_axis, along_regions):
    """Per pixel (rows, columns): 1 where VTK keeps every region the pixel's ray crosses, 0 where
    it keeps none, -1 where some (a partial ray, not checked). Region number = i + 3 j + 9 k over
    the (x, y, z) region coordinates; the ray crosses the view axis's `along_regions`."""
    cols = column_regions[np.newaxis, :]
    rows = row_regions[:, np.newaxis]
    kept = []
    for along in along_regions:
        if view_axis == 2:  # columns x, rows y
            number = cols + 3 * rows + 9 * along
        else:  # view down x: columns y, rows z
            number = along + 3 * cols + 9 * rows
        kept.append((flags_value >> number) & 1)
    total = sum(kept)
    return np.where(total == len(kept), 1, np.where(total == 0, 0, -1))


def crop(mapper, planes, flags):
    mapper.CroppingOn()
    mapper.SetCroppingRegionPlanes(*planes)
    getattr(mapper, "SetCroppingRegionFlagsTo" + flags)()


@pytest.fixture(scope="module")
def uncropped(bcc):
    """Each scheme's uncropped image down z and down x."""
    images = {}
    for name in SCHEMES:
        for axis in (2, 0):
            scene = axis_view(bcc, mapper_of(name), axis)
            images[(name, axis)] = scene.rgb()
            scene.window.Finalize()
    return images


@pytest.mark.parametrize("flags", FLAGS)
@pytest.mark.parametrize("name", list(SCHEMES))
def test_cropping_cuts_each_scheme_at_the_planes(bcc, uncropped, name, flags):
    """Down z (x and y planes cut the image) and down x (y and z planes): the cropped image is
    the uncropped image where every region along the ray is kept and black where none is."""
    centres = pixel_centres()
    regions = region_index(centres, LOW, HIGH), region_index(centres, LOW2, HIGH2)
    cut = 0.0
    for axis in (2, 0):
        # (columns, rows) cut at (LOW, HIGH), (LOW2, HIGH2). The view axis's planes lie outside
        # the volume (the ray in its middle region) where that layer's cut shows (subvolume,
        # crosses), inside it (the ray crosses its three regions) where not (fences).
        mapper = mapper_of(name)
        crop(mapper, [0.0] * 6, flags)
        flags_value = mapper.GetCroppingRegionFlags()
        kept = kept_mask(flags_value, regions[0], regions[1], axis, (1,))
        along = (-2.0, 2.0) if 0.05 < kept.mean() < 0.95 else (LOW, HIGH)
        if along[0] == LOW:
            kept = kept_mask(flags_value, regions[0], regions[1], axis, (0, 1, 2))
        planes = [LOW, HIGH, LOW2, HIGH2] + list(along) if axis == 2 else \
            list(along) + [LOW, HIGH, LOW2, HIGH2]
        mapper.SetCroppingRegionPlanes(*planes)
        image = axis_view(bcc, mapper, axis).rgb()
        expected = np.where(kept[..., np.newaxis] == 1, uncropped[(name, axis)], 0.0)
        error = np.abs(image - expected).max(axis=2)[kept >= 0]
        assert error.max() <= TOLERANCE, (axis, int((error > TOLERANCE).sum()))
        assert (kept >= 0).mean() > 0.5
        cut = max(cut, np.abs(image - uncropped[(name, axis)]).max())
        # The planes read back are the user's (the mapper adjusts them for the frame only).
        assert mapper.GetCroppingRegionPlanes() == pytest.approx(planes)
    assert cut > 0.05  # the planes cut what is drawn


@pytest.mark.parametrize("normal", [(-1.0, 0.0, 0.0), (-1.0, -0.5, 0.0)])
@pytest.mark.parametrize("name", list(SCHEMES))
def test_clipping_plane_cuts_each_scheme_at_the_plane(bcc, uncropped, name, normal):
    """A clipping plane through (HIGH, 0, 0) parallel to the view (down z): the uncropped image
    on the kept side of the plane, black on the other (pixels whose centre lies within a fifth
    of a pixel of the plane's line not checked)."""
    mapper = mapper_of(name)
    plane = vtkPlane()
    plane.SetOrigin(HIGH, 0.0, 0.0)
    plane.SetNormal(*normal)
    mapper.AddClippingPlane(plane)
    image = axis_view(bcc, mapper, 2).rgb()
    x, y = np.meshgrid(pixel_centres(), pixel_centres())
    distance = (normal[0] * (x - HIGH) + normal[1] * y) / np.hypot(normal[0], normal[1])
    expected = np.where((distance > 0)[..., np.newaxis], uncropped[(name, 2)], 0.0)
    error = np.abs(image - expected).max(axis=2)[np.abs(distance) > 0.2 * PIXEL]
    assert error.max() <= TOLERANCE, int((error > TOLERANCE).sum())
    assert np.abs(image - uncropped[(name, 2)]).max() > 0.2  # the plane cuts what is drawn
    # The plane is the user's after the frame (the mapper maps a copy).
    assert plane.GetOrigin() == pytest.approx((HIGH, 0.0, 0.0))


@pytest.mark.parametrize("flags", FLAGS)
def test_sub_lattice_forms_crop_as_the_cell_by_cell_form(flags):
    """Oblique view, planes inside the volume on every axis: the quintic's texel and linear-fetch
    forms, cropped, equal its sample-layout form, cropped. On the Gaussian blobs (near 0 at the
    faces, where the layouts' boundary extensions differ) the uncropped forms agree too."""
    blobs = gaussian_blobs().GetOutput()
    planes = (-0.2, 0.25, -0.15, 0.3, -0.1, 0.2)
    images = {}
    for name in ("quintic-sample-layout", "quintic-texel-fetches", "quintic-linear-fetches"):
        for cropped in (False, True):
            mapper = mapper_of(name)
            if cropped:
                crop(mapper, planes, flags)
            scene = VolumeScene(blobs, mapper, transfer_function(ramp=(0.2, 0.5)), SIZE)
            point_camera(scene.renderer.GetActiveCamera())
            images[(name, cropped)] = scene.rgb()
            scene.window.Finalize()
    for cropped in (False, True):
        reference = images[("quintic-sample-layout", cropped)]
        assert reference.max() > 0.2
        for name in ("quintic-texel-fetches", "quintic-linear-fetches"):
            error = np.abs(images[(name, cropped)] - reference).max(axis=2)
            assert error.max() <= TOLERANCE, (name, cropped, int((error > TOLERANCE).sum()))
    uncropped = images[("quintic-sample-layout", False)]
    assert np.abs(images[("quintic-sample-layout", True)] - uncropped).max() > 0.2  # cut


@pytest.mark.parametrize("scheme", ["quintic-box-spline", "two-lattice-cubic-bspline"])
@pytest.mark.parametrize("feature", ["cropping", "clipping"])
def test_texture_slicing_refuses_cropping_and_clipping(bcc, scheme, feature):
    """Texture slicing draws no cut: it reports an error and no image, on every scheme."""
    mapper = vtkbcc.vtkBCCTextureSlicingMapper()
    mapper.SetModeTo3D()
    assert mapper.SetSchemeByName(scheme)
    if feature == "cropping":
        crop(mapper, (LOW, HIGH, LOW2, HIGH2, -2.0, 2.0), "SubVolume")
    else:
        plane = vtkPlane()
        plane.SetNormal(-1.0, 0.0, 0.0)
        mapper.AddClippingPlane(plane)
    errors = []
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda caller, event: errors.append(event))
    image = axis_view(bcc, mapper, 2).rgb()
    assert errors
    assert image.max() == 0.0


@pytest.mark.parametrize("name", ["barycentric", "quintic-texel-fetches", "two-lattice"])
def test_clipping_plane_on_a_moved_volume(bcc, name):
    """The volume moved and turned by its matrix (a quarter turn about z, a shift of whole
    pixels): the clipping plane (world coordinates) still cuts at its place."""
    images = []
    for clipped in (False, True):
        mapper = mapper_of(name)
        plane = vtkPlane()
        plane.SetOrigin(HIGH, 0.0, 0.0)
        plane.SetNormal(-1.0, 0.0, 0.0)
        if clipped:
            mapper.AddClippingPlane(plane)
        scene = axis_view(bcc, mapper, 2)
        scene.volume.RotateZ(90.0)
        scene.volume.SetPosition(-20 * PIXEL, 6 * PIXEL, 0.0)
        images.append(scene.rgb())
    kept = (pixel_centres() < HIGH)[np.newaxis, :, np.newaxis]
    assert np.abs(images[1] - np.where(kept, images[0], 0.0)).max() <= TOLERANCE
    assert np.abs(images[1] - images[0]).max() > 0.2
