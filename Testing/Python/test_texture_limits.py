"""The OpenGL driver's texture limits (issue 18, "Scale"): refused, never a wrong image.

Every 3D texture a BCC mapper uploads is checked against the driver's GL_MAX_3D_TEXTURE_SIZE
(2D array stacks: GL_MAX_TEXTURE_SIZE, GL_MAX_ARRAY_TEXTURE_LAYERS) before anything is copied
for it, and against the driver's GL_OUT_OF_MEMORY at the allocation (a texture the VTK
superclass uploads is probed first); Rendering/vtkBCCTextureLimits.h. A refusal is one error
that names the texture, its texel count and bytes, the limit and what to do instead, and the
frame stays empty; the same scene renders once the limit allows it.

The real side limit is met by a thin BCC volume, 3 x 3 samples and longer than
GL_MAX_3D_TEXTURE_SIZE along z (a few kB). The other textures and the out-of-memory path use
the documented testing hooks VTKBCC_MAX_3D_TEXTURE_SIZE (a lower side limit) and
VTKBCC_MAX_TEXTURE_BYTES (a texture above it fails as on GL_OUT_OF_MEMORY).
"""
import re

import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkRenderingOpenGL2 import vtkTextureObject

import vtkbcc
from vtkbcc import io as bccio
from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401
                           transfer_function)


def field(dims):
    """A smooth uint8 field of dims (x fastest) in [20, 220]."""
    z, y, x = np.meshgrid(*[np.arange(n, dtype=float) for n in dims[::-1]], indexing="ij")
    f = np.rint(120.0 + 100.0 * np.sin(0.4 * x + 0.1) * np.cos(0.3 * y) * np.cos(0.05 * z))
    array = numpy_to_vtk(f.ravel().astype(np.uint8), deep=True)
    array.SetName("f")
    return array


def bcc_volume(dims):
    volume = vtkbcc.vtkBCCImageData()
    volume.SetDimensions(dims)
    volume.SetSpacing(2.0, 2.0, 1.0)
    volume.GetPointData().SetScalars(field(dims))
    return volume


def cartesian(dims):
    image = vtkImageData()
    image.SetDimensions(dims)
    image.GetPointData().SetScalars(field(dims))
    return image


def gpu(scheme=None):
    mapper = vtkbcc.vtkBCCGPURayCastMapper()
    if scheme:
        assert mapper.SetSchemeByName(scheme)
    return mapper


def slicing(mode_2d=False):
    mapper = vtkbcc.vtkBCCTextureSlicingMapper()
    if mode_2d:
        mapper.SetModeTo2D()
    return mapper


def frame(scene):
    """One frame: (errors of the mapper, the image's largest value)."""
    with bccio.capture_vtk_errors(scene.mapper) as errors:
        rgb = scene.rgb()
    return errors, float(np.asarray(rgb).max())


def refusal(errors, limit):
    """The one error of a refused frame, checked for what it must name."""
    assert len(errors) == 1, errors
    text = errors[0]
    assert re.search(r"\d+ x \d+ x \d+ texels", text), text
    assert re.search(r"\d+ bytes", text), text
    assert limit in text, text
    assert "nothing was drawn" in text, text
    return text


def assert_draws_without(monkeypatch, hook, scene):
    """With the testing hook unset, the same scene's next frame draws without an error."""
    monkeypatch.delenv(hook)
    scene.mapper.Modified()
    errors, lit = frame(scene)
    assert not errors, errors
    assert lit > 0.0


def named_bytes(text):
    return int(re.search(r"B each: (\d+) bytes", text).group(1))


@pytest.fixture(scope="module")
def max_side(display_keeper):  # noqa: F811
    side = vtkTextureObject.GetMaximumTextureSize3D(display_keeper)
    assert side > 0
    return side


@pytest.mark.parametrize("make,per_sample,planes_per_texel", [
    (lambda: gpu(), 1, 1), (lambda: gpu("quintic-box-spline"), 2, 2), (lambda: slicing(), 1, 1)],
    ids=["gpu-barycentric", "gpu-quintic", "slicing-3d"])
def test_thin_volume_over_the_real_side_limit(max_side, make, per_sample, planes_per_texel):
    # (the quintic's default paired layout holds two planes per texel plane)
    dims = (3, 3, planes_per_texel * max_side + 5)
    volume = bcc_volume(dims)
    scene = VolumeScene(volume, make(), transfer_function(opacity=1.0, unit=0.5), 48)
    errors, lit = frame(scene)
    text = refusal(errors, "GL_MAX_3D_TEXTURE_SIZE is %d" % max_side)
    # (the quintic's layout pads the coefficients a little)
    along = re.search(r"(\d+) texels along z", text)
    assert along and int(along.group(1)) * planes_per_texel >= dims[2], text
    assert "vtkBCCExtractVOI" in text, text
    assert named_bytes(text) >= per_sample * volume.GetNumberOfPoints()
    assert lit == 0.0  # an empty frame, not a wrong one


SIDE_LIMITED = {
    "gpu-barycentric": (lambda: gpu(), "volume texture"),
    "gpu-quintic": (lambda: gpu("quintic-box-spline"), "float coefficient texture"),
    "gpu-two-lattice": (lambda: gpu("two-lattice-cubic-bspline"), "float coefficient texture"),
    "slicing-3d": (lambda: slicing(), "volume texture"),
    "slicing-2d": (lambda: slicing(True), "2D texture stack"),
}


@pytest.mark.parametrize("name", sorted(SIDE_LIMITED))
def test_side_limit_hook(monkeypatch, name, display_keeper):  # noqa: F811
    make, texture = SIDE_LIMITED[name]
    scene = VolumeScene(bcc_volume((17, 16, 30)), make(), transfer_function(), 48)
    monkeypatch.setenv("VTKBCC_MAX_3D_TEXTURE_SIZE", "12")
    errors, lit = frame(scene)
    text = refusal(errors, "is 12 (VTKBCC_MAX_3D_TEXTURE_SIZE testing hook)")
    assert texture in text, text
    assert lit == 0.0
    assert_draws_without(monkeypatch, "VTKBCC_MAX_3D_TEXTURE_SIZE", scene)


def test_cartesian_input_side_limit_hook(monkeypatch, display_keeper):  # noqa: F811
    scene = VolumeScene(cartesian((12, 14, 24)), gpu(), transfer_function(), 48)
    monkeypatch.setenv("VTKBCC_MAX_3D_TEXTURE_SIZE", "16")
    errors, lit = frame(scene)
    text = refusal(errors, "24 texels along z, GL_MAX_3D_TEXTURE_SIZE is 16")
    assert named_bytes(text) == 12 * 14 * 24
    assert lit == 0.0
    assert_draws_without(monkeypatch, "VTKBCC_MAX_3D_TEXTURE_SIZE", scene)


OUT_OF_MEMORY = {
    # the texture the GPU ray caster's superclass uploads is probed
    "gpu-barycentric": (lambda: gpu(), "volume texture", 1),
    "gpu-quintic": (lambda: gpu("quintic-box-spline"), "float coefficient texture", 2),
    # the mappers' own uploads read the error flag
    "slicing-3d": (lambda: slicing(), "volume texture", 1),
    "projected-tetrahedra": (lambda: vtkbcc.vtkBCCProjectedTetrahedraMapper(),
                             "pre-integration table", None),
}


def test_two_lattice_windows_texture_refused(monkeypatch, display_keeper):  # noqa: F811
    """The GPU ray caster's two-lattice spline also uploads the coefficients' z windows, four
    floats per texel of the coefficient texture: a budget that holds the one-float coefficient
    texture (23 x 22 x 42 texels, 85,008 bytes) but not the windows (340,032 bytes) refuses
    the windows texture, by name, with an empty frame."""
    scene = VolumeScene(bcc_volume((17, 16, 30)), gpu("two-lattice-cubic-bspline"),
                        transfer_function(), 48)
    monkeypatch.setenv("VTKBCC_MAX_TEXTURE_BYTES", "200000")
    errors, lit = frame(scene)
    text = refusal(errors, "GL_OUT_OF_MEMORY (VTKBCC_MAX_TEXTURE_BYTES testing hook)")
    assert "two-lattice coefficient windows texture" in text, text
    assert named_bytes(text) == 16 * 23 * 22 * 42, text
    assert lit == 0.0
    assert_draws_without(monkeypatch, "VTKBCC_MAX_TEXTURE_BYTES", scene)


@pytest.mark.parametrize("name", sorted(OUT_OF_MEMORY))
def test_out_of_memory_hook(monkeypatch, name, display_keeper):  # noqa: F811
    make, texture, per_sample = OUT_OF_MEMORY[name]
    volume = bcc_volume((17, 16, 30))
    scene = VolumeScene(volume, make(), transfer_function(), 48)
    monkeypatch.setenv("VTKBCC_MAX_TEXTURE_BYTES", "1000")
    errors, lit = frame(scene)
    text = refusal(errors, "GL_OUT_OF_MEMORY (VTKBCC_MAX_TEXTURE_BYTES testing hook)")
    assert texture in text, text
    if per_sample:
        # (the quintic's default sub-lattice layout pads the coefficients)
        assert named_bytes(text) >= per_sample * volume.GetNumberOfPoints()
    assert lit == 0.0
    assert_draws_without(monkeypatch, "VTKBCC_MAX_TEXTURE_BYTES", scene)
