"""Slice groups of vtkBCCTextureSlicingMapper (SlicesPerFragment): one polygon on the front slice of
two (or more) neighbouring ones, each fragment compositing its own slab and the ones behind it,
gives the image of single slices within 1/255: every blend mode and classification, each 3D
scheme, BCC and Cartesian volumes, with empty-space skipping on and off, slice counts that the
group size does and does not divide (the farthest slices a smaller group), parallel and
perspective views, a camera inside the volume, axis-aligned views, ShearAlongView, opaque
geometry in front (early ray termination), and a bright layer whose near face only the slices
behind a group's front one reach, inside the volume and at its face (the groups' pieces must
cover what every slice of the group draws: a grid that skips by the front slice alone fails
it). The quintic box spline and 2D mode draw single slices. Needs a display (run under
xvfb-run).
"""
import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkCommand

from test_texture_slicing_skipping import inverted, render_property
from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401 (fixtures)
                           gaussian_blobs, point_camera, sphere_actor, texture_slicer,
                           transfer_function)

SIZE = 128
TOLERANCE = 1.0 / 255.0 + 1e-9
RENDER_MODES = ["composite", "shaded", "tone", "pre-classified", "pre-integrated", "mip",
                "minip", "additive", "isosurface"]
SCHEMES = ["alternative-sheared-trilinear", "nearest", "barycentric", "trilinear-2",
           "cosine-bspline", "two-lattice-cubic-bspline"]


@pytest.fixture(scope="module")
def volumes():
    found = {"bcc": gaussian_blobs("bcc", (45, 45, 90)).GetOutput(),
             "cc": gaussian_blobs("cc", (64, 64, 64)).GetOutput()}
    found.update({key + "-inverted": inverted(value) for key, value in list(found.items())})
    return found


class Scenes:
    """The same scene drawn with slice groups of `group` (default: the mapper's) and with single
    slices (two windows, one camera)."""

    def __init__(self, data, prop, size=SIZE, skipping=True, group=4, **options):
        self.scenes = []
        self.errors = []
        self.group = group
        for slices in (group, 1):
            mapper = texture_slicer(skipping=skipping, **options)
            mapper.SetSlicesPerFragment(slices)
            mapper.AddObserver(vtkCommand.ErrorEvent, lambda o, e: self.errors.append(e))
            self.scenes.append(VolumeScene(data, mapper, prop, size))
        self.camera = point_camera(self.scenes[0].renderer.GetActiveCamera())
        self.scenes[1].renderer.SetActiveCamera(self.camera)

    @property
    def grouped(self):
        return self.scenes[0].mapper

    def compare(self, isosurface=False):
        """(max abs difference, image of the single slices); both frames drew. An iso-surface
        crossing that lies on a slice (within rounding) is found by one slab of a group, whose
        fragment reads that point once, while single slices read it twice, in the fragments of
        both slabs, and may count it twice or not at all: there (`isosurface`) the difference
        is that of the other pixels once at most 0.1% of the pixels are set aside."""
        grouped, single = [scene.rgb() for scene in self.scenes]
        assert not self.errors
        assert self.scenes[1].mapper.GetLastSliceGroups() == 0
        assert self.grouped.GetLastSliceCount() == self.scenes[1].mapper.GetLastSliceCount()
        difference = np.abs(grouped - single).max(axis=2).ravel()
        if isosurface:
            difference = np.sort(difference)[:len(difference) - len(difference) // 1000]
        return float(difference.max()), single


def assert_grouped(scenes):
    """The frame drew groups of scenes.group slices, the farthest slices a smaller group (one
    slice alone: no group)."""
    mapper, k = scenes.grouped, scenes.group
    count = mapper.GetLastSliceCount()
    assert count > 5 and mapper.GetLastSliceGroups() == count // k + (1 if count % k > 1 else 0)


@pytest.mark.parametrize("group", [2, 4])
@pytest.mark.parametrize("skipping", [True, False])
@pytest.mark.parametrize("lattice", ["bcc", "cc"])
@pytest.mark.parametrize("render_mode", RENDER_MODES)
def test_groups_give_the_image_of_single_slices(volumes, lattice, render_mode, skipping, group):
    data = volumes[lattice + ("-inverted" if render_mode == "minip" else "")]
    scenes = Scenes(data, render_property(render_mode), skipping=skipping, group=group,
                    render_mode=render_mode)
    difference, single = scenes.compare(render_mode == "isosurface")
    assert single.max() > 0.05  # something is drawn
    assert difference <= TOLERANCE
    assert_grouped(scenes)
    if skipping:
        assert scenes.grouped.GetLastSkippedFraction() > 0.05


@pytest.mark.parametrize("scheme", SCHEMES)
def test_every_scheme_in_groups(volumes, scheme):
    scenes = Scenes(volumes["bcc"], render_property("shaded"), scheme=scheme)
    difference, _ = scenes.compare()
    assert difference <= TOLERANCE
    assert_grouped(scenes)


def test_the_quintic_box_spline_draws_single_slices(volumes):
    scenes = Scenes(volumes["bcc"], render_property("composite"), scheme="quintic-box-spline",
                    size=96)
    difference, _ = scenes.compare()
    assert difference == 0.0
    assert scenes.grouped.GetLastSliceGroups() == 0


def test_2d_mode_draws_single_slices(volumes):
    scenes = Scenes(volumes["bcc"], render_property("composite"), mode="2d")
    difference, _ = scenes.compare()
    assert difference == 0.0
    assert scenes.grouped.GetLastSliceGroups() == 0


@pytest.mark.parametrize("group", [2, 3, 4])
@pytest.mark.parametrize("render_mode", ["composite", "pre-integrated", "isosurface"])
def test_counts_the_group_does_not_divide(volumes, render_mode, group):
    """Spacings around the default give every remainder of the slice count (the box moved off
    the origin, about which a symmetric box always cuts an odd number of planes); the farthest
    slices form a smaller group."""
    data = type(volumes["bcc"])()
    data.DeepCopy(volumes["bcc"])
    origin = data.GetOrigin()
    data.SetOrigin(origin[0] + 0.3, origin[1] + 0.1, origin[2])
    remainders = set()
    for spacing in (0.034, 0.036, 0.038, 0.040, 0.042, 0.044):
        scenes = Scenes(data, render_property(render_mode), render_mode=render_mode,
                        spacing=spacing, group=group)
        difference, _ = scenes.compare(render_mode == "isosurface")
        assert difference <= TOLERANCE, spacing
        assert_grouped(scenes)
        remainders.add(scenes.grouped.GetLastSliceCount() % group)
    assert remainders == set(range(group))


@pytest.mark.parametrize("skipping", [True, False])
@pytest.mark.parametrize("render_mode", ["composite", "pre-integrated", "isosurface", "mip"])
def test_perspective_and_a_camera_inside_the_volume(volumes, render_mode, skipping):
    scenes = Scenes(volumes["bcc"], render_property(render_mode), skipping=skipping,
                    render_mode=render_mode)
    scenes.camera.SetParallelProjection(0)
    scenes.camera.SetViewAngle(40)
    difference, single = scenes.compare(render_mode == "isosurface")
    assert single.max() > 0.05
    assert difference <= TOLERANCE
    assert_grouped(scenes)
    scenes.camera.SetPosition(0.05, 0.1, 0.2)  # inside the box, near a blob
    scenes.camera.SetFocalPoint(-0.5, -0.4, -0.6)
    scenes.camera.SetViewAngle(60)
    scenes.camera.SetClippingRange(0.01, 5.0)
    difference, _ = scenes.compare(render_mode == "isosurface")
    assert difference <= TOLERANCE


@pytest.mark.parametrize("direction", [(0, 0, -1), (0, -1, 0), (-1, 0, 0), (0.3, -0.1, -0.95)])
def test_axis_aligned_and_near_axis_views(volumes, direction):
    scenes = Scenes(volumes["bcc"], render_property("composite"))
    point_camera(scenes.camera, direction=direction, up=(0, 1, 0) if direction[1] == 0 else
                 (0, 0, 1))
    difference, _ = scenes.compare()
    assert difference <= TOLERANCE
    assert_grouped(scenes)


def test_shear_along_view(volumes):
    scenes = Scenes(volumes["bcc"], render_property("shaded"))
    for scene in scenes.scenes:
        scene.mapper.ShearAlongViewOn()
    point_camera(scenes.camera, direction=(-0.9, 0.2, -0.3))
    difference, _ = scenes.compare()
    assert difference <= TOLERANCE
    assert scenes.grouped.GetLastShearAxis() == 0
    assert_grouped(scenes)


@pytest.mark.parametrize("render_mode", ["composite", "isosurface"])
def test_opaque_geometry_in_front_and_early_ray_termination(volumes, render_mode):
    prop = render_property(render_mode)
    if render_mode == "composite":
        prop.GetScalarOpacity().AddPoint(0.6, 1.0)  # opaque cores: rays end early
        prop.SetScalarOpacityUnitDistance(0.01)
    scenes = Scenes(volumes["bcc"], prop, render_mode=render_mode)
    for scene in scenes.scenes:
        scene.renderer.AddActor(sphere_actor(0.25, centre=(0.3, 0.3, 0.3)))
    difference, _ = scenes.compare(render_mode == "isosurface")
    assert difference <= TOLERANCE
    assert_grouped(scenes)


def occupied_layer(near, depth, dims=(40, 40, 80), axis=2):
    """A BCC volume in [-1, 1]^3: 1 for near <= (x, y or z: `axis`) <= near + depth, 0 elsewhere
    (the skipping grid draws the bricks of that layer only)."""
    data = gaussian_blobs("bcc", dims).GetOutput()
    scalars = data.GetPointData().GetScalars()
    z = np.array([data.GetPoint(i)[axis] for i in range(data.GetNumberOfPoints())])
    values = ((z >= near) & (z <= near + depth)).astype(float)
    scalars.DeepCopy(numpy_to_vtk(values, deep=1, array_type=scalars.GetDataType()))
    return data


@pytest.mark.parametrize("group", [2, 4])
@pytest.mark.parametrize("near", [-0.2, -1.0])
def test_a_front_face_only_the_back_slices_of_a_group_reach(near, group):
    """Looking along +z, a little tilted, at a bright layer from z = near (inside the volume, or
    at its face): with slices 3-4 samples apart, the near face crosses the slices across the
    image, so that at some pixels it lies between a group's slices. There the group's front
    slice lies in front of the layer (in an otherwise empty brick, or outside the box), and its
    fragments must still be drawn and add the slabs behind, or the first slab of the layer is
    lost (opaque enough to show)."""
    prop = transfer_function(opacity=0.9, ramp=(0.4, 0.5), unit=0.05)
    scenes = Scenes(occupied_layer(near, 0.3), prop, spacing=0.15, size=96, group=group)
    point_camera(scenes.camera, direction=(0.15, 0.1, 1.0), up=(0, 1, 0))
    difference, single = scenes.compare()
    assert single.max() > 0.2
    assert difference <= TOLERANCE
    assert_grouped(scenes)
    assert scenes.grouped.GetLastSkippedFraction() > 0.3


@pytest.mark.parametrize("group", [2, 4])
@pytest.mark.parametrize("axis", [0, 1])
def test_an_oblique_face_across_the_axis_share_of_the_reach(axis, group):
    """Looking obliquely (the ray's x or y component the larger) at a bright layer bounded along x
    or y: the skipping grid's reach grows on each axis by that axis's share of the steps to the
    slabs behind a group's front slice, and a share too small there loses the layer's first slab
    where its near face lies between a group's slices."""
    prop = transfer_function(opacity=0.9, ramp=(0.4, 0.5), unit=0.05)
    scenes = Scenes(occupied_layer(-0.2, 0.6, axis=axis), prop, spacing=0.3, size=96,
                    group=group)
    direction = [0.45, 0.45, 0.6]
    direction[axis] = 1.0
    point_camera(scenes.camera, direction=tuple(direction), up=(0, 0, 1))
    difference, single = scenes.compare()
    assert single.max() > 0.2
    assert difference <= TOLERANCE
    assert_grouped(scenes)
    assert scenes.grouped.GetLastSkippedFraction() > 0.1
