"""Shading from the schemes' own derivative in the GPU mappers, checked against an independent
gradient on a field whose gradient is known exactly.

The field is linear, a x + b y + c z + d (vtkBCCAnalyticField.LINEAR), so its gradient (a, b, c)
is the same everywhere and every scheme here reproduces it exactly away from the faces
(barycentric, the quintic box spline and the two-lattice cubic B-spline reproduce linear
fields). Its iso-surface is a plane, drawn white under the renderer's headlight with a nearly
pure diffuse and specular material (ambient 0.05, opaque) and a view at 33 degrees to the
normal, where the Lambert term still changes by half a degree's sine per degree of the normal. The reference is the same
scene with a gradient that does not come from the scheme's derivative code: the ray caster's
central differences (VTK's computeGradient) and texture slicing's gradient texture
(vtkBCCGradientFilter, central differences), both exact on linear fields. Compared on the
pixels whose 5x5 neighbourhood is all on the plane.

Why the older shaded tests barely notice gradient errors: both mappers light two-sided by
default (VTK's renderer TwoSidedLighting for the ray caster; texture slicing turns the normal
towards the viewer), so a gradient of the wrong sign gives the same image; and the
Marschner-Lobb comparison in test_gpu_two_lattice.py is ambient-heavy (0.3) and bounded by the
sampling residual of compositing (28 dB). Here the ray caster is also rendered with two-sided
lighting off, where the sign shows.

Bounds: measured differences plus a margin (MEAN_BOUND, P99_BOUND); the sabotage measurements
quoted with them are from deliberately wrong GLSL, reverted. Needs a display.
"""
import numpy as np
import pytest
import vtkbcc
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction

from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401 (fixtures)
                           linear_field, point_camera, transfer_function)

SIZE = 96
SCHEMES = ["two-lattice-cubic-bspline", "quintic-box-spline", "barycentric"]
COEFFICIENTS = (0.35, -0.55, 0.75, 3.0)
ISO = 3.1
DIRECTION = (0.2, -0.9, 0.35)  # the field's gradient points away from the camera
# Bounds on the inner pixels' largest channel difference, in 1/255 (difference()). Measured
# with the right gradients (llvmpipe): mean 0.18-1.31, 99th percentile 1-4 in the ray caster;
# mean <= 0.03, 99th percentile <= 1 in texture slicing. Measured with deliberately wrong
# gradients at the mappers' call sites (vtkBCCGPURayCastGradient.glsl computeGradient,
# vtkBCCTextureSlicingFS.glsl gradientAt and the quintic's one-evaluation gradient), reverted:
# sign flipped: one-sided ray caster mean 173/255 (fails), two-sided and texture slicing
# unchanged (the lighting is symmetric); x and y swapped: mean 135-169/255 ray caster, 138/255
# slicing; z halved: 29-30/255 and 34/255; z scaled by 0.9: 5.1-6.2/255 and 5/255 (all fail).
MEAN_BOUND = 2.5
P99_BOUND = 6.0


@pytest.fixture(scope="module")
def plane():
    return linear_field(COEFFICIENTS, dims=(24, 24, 48))


def white_diffuse():
    prop = transfer_function(opacity=1.0, shade=True)
    white = vtkColorTransferFunction()
    white.AddRGBPoint(0.0, 1.0, 1.0, 1.0)
    prop.SetColor(white)
    prop.GetIsoSurfaceValues().SetValue(0, ISO)
    prop.SetAmbient(0.05)
    prop.SetDiffuse(0.8)
    prop.SetSpecular(0.5)
    prop.SetSpecularPower(8.0)
    return prop


def render(data, mapper, scheme, two_sided=True):
    assert mapper.SetSchemeByName(scheme)
    mapper.SetBlendModeToIsoSurface()
    scene = VolumeScene(data, mapper, white_diffuse(), SIZE)
    point_camera(scene.renderer.GetActiveCamera(), direction=DIRECTION)
    scene.renderer.SetTwoSidedLighting(two_sided)
    return scene.rgb()


def inner_pixels(image):
    hit = image.sum(axis=2) > 0.05
    inner = hit.copy()
    for dy in range(-2, 3):
        for dx in range(-2, 3):
            inner &= np.roll(np.roll(hit, dy, axis=0), dx, axis=1)
    assert inner.sum() > 1000, inner.sum()
    return inner


def difference(image, reference):
    """The mean and the 99th percentile over the inner pixels of the largest channel difference,
    in 1/255, and the reference's mean level on them. A wrong gradient of a linear field is
    wrong on every pixel and moves the mean; the percentile leaves out the few pixels where the
    ray caster's central differences are off (up to 15/255 with barycentric)."""
    inner = inner_pixels(reference)
    per_pixel = np.abs(image[inner] - reference[inner]).max(axis=1) * 255.0
    return per_pixel.mean(), np.percentile(per_pixel, 99.0), reference[inner].mean() * 255.0


def ray_caster(source):
    mapper = vtkbcc.vtkBCCGPURayCastMapper()
    if source == "scheme":
        mapper.SetGradientSourceToSchemeDerivative()
    else:
        mapper.SetGradientSourceToCentralDifferences()
    return mapper


def slicer(source):
    mapper = vtkbcc.vtkBCCTextureSlicingMapper()
    mapper.SetModeTo3D()
    if source == "scheme":
        mapper.SetGradientSourceToSchemeDerivative()
    else:
        mapper.SetGradientSourceToGradientTexture()
    return mapper


@pytest.mark.parametrize("two_sided", [True, False], ids=["two-sided", "one-sided"])
@pytest.mark.parametrize("scheme", SCHEMES)
def test_ray_caster_scheme_gradient_shades_like_central_differences(plane, scheme, two_sided):
    """vtkBCCGPURayCastMapper, iso-surface of the linear field: shaded from the scheme's
    derivative against shaded from central differences."""
    image = render(plane, ray_caster("scheme"), scheme, two_sided)
    reference = render(plane, ray_caster("central"), scheme, two_sided)
    mean, p99, level = difference(image, reference)
    print("ray caster %s %s: mean %.2f/255, p99 %.1f/255 (plane at %.1f/255)"
          % (scheme, "two-sided" if two_sided else "one-sided", mean, p99, level))
    assert level > 120.0, level  # the plane is lit (one-sided: its normal faces the light)
    assert mean <= MEAN_BOUND and p99 <= P99_BOUND, (mean, p99)


@pytest.mark.parametrize("scheme", SCHEMES)
def test_texture_slicing_scheme_gradient_shades_like_the_gradient_texture(plane, scheme):
    """vtkBCCTextureSlicingMapper (3D), iso-surface of the linear field: shaded from the
    scheme's derivative against barycentric shaded from the gradient texture (two-sided by
    design: a gradient of the wrong sign cannot show; swapped or scaled components do)."""
    image = render(plane, slicer("scheme"), scheme)
    # the gradient texture serves barycentric only (prefiltered schemes refuse it); the plane
    # and its exact normal are the same for all three schemes
    reference = render(plane, slicer("texture"), "barycentric")
    mean, p99, level = difference(image, reference)
    print("texture slicing %s: mean %.2f/255, p99 %.1f/255 (plane at %.1f/255)"
          % (scheme, mean, p99, level))
    assert level > 120.0, level
    assert mean <= MEAN_BOUND and p99 <= P99_BOUND, (mean, p99)
