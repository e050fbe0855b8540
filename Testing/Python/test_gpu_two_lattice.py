"""The two-lattice cubic B-spline on the GPU mappers (Shaders/vtkBCCReconstructionTwoLattice.glsl).

The coefficient accessor of vtkBCCTwoLatticeBSplineInterpolator against its own evaluation
(the 128-term B-spline sum in numpy); vtkBCCGPURayCastMapper and vtkBCCTextureSlicingMapper
with the scheme against the CPU ray caster with the CPU scheme (same camera, transfer
function and step): closest to the CPU two-lattice image of all CPU schemes, the shaded image
with the exact gradient, the exact gradient of a linear field against barycentric's, a volume
whose first plane is odd; the refusals. Needs a display.

Tolerances. The GPU casters put their samples on a global grid, the CPU caster from each
ray's entry, so images of one reconstruction differ by the sampling: measured on this
Marschner-Lobb volume, the CPU two-lattice image against itself at 1.02x the step is 34 dB
(the quintic's 38.7 dB: the two-lattice spline bends near the faces, which a shift of the
samples shows more). The ray caster is therefore compared at half the lattice step, where its
two-lattice image measured 38.2 dB against the CPU one (35.8 against the CPU quintic, 34.4
against barycentric); texture slicing at its slice spacing 35.4 dB (33.8, 32.5). The
thresholds keep 2 dB or more of margin, and "closest to its own CPU scheme" is what
distinguishes a right from a wrong reconstruction (swapped sub-lattices or a shifted plane
give images closer to the other schemes). Hardware filtering on llvmpipe filters float
textures in float (the texelFetch form of the fetches gave the same images); GPUs with 8-bit
filtering weights were not available to measure.
"""
import numpy as np
import pytest
import vtkbcc
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand, vtkFloatArray
from vtkmodules.vtkRenderingCore import vtkColorTransferFunction

from volume_scenes import (VolumeScene, close_windows, display_keeper,  # noqa: F401 (fixtures)
                           point_camera, transfer_function, marschner_lobb, psnr,
                           with_odd_first_plane)
from volume_scenes import linear_field as volume_linear_field, ray_cast

NAME = "two-lattice-cubic-bspline"
CPU_SCHEMES = ["barycentric", "quintic-box-spline", NAME]
SIZE = 160
CPU_DERIVATIVE = vtkbcc.vtkBCCRayCastMapper.GRADIENT_FROM_INTERPOLATOR


@pytest.fixture(scope="module")
def bcc():
    return marschner_lobb()


def ray_caster_scene(data, prop, scheme=NAME):
    scene = VolumeScene(data, vtkbcc.vtkBCCGPURayCastMapper(), prop, SIZE)
    point_camera(scene.renderer.GetActiveCamera())
    assert scene.mapper.SetSchemeByName(scheme)
    return scene


def slicing_scene(data, prop, scheme=NAME):
    mapper = vtkbcc.vtkBCCTextureSlicingMapper()
    mapper.SetModeTo3D()
    assert mapper.SetSchemeByName(scheme)
    scene = VolumeScene(data, mapper, prop, SIZE)
    point_camera(scene.renderer.GetActiveCamera())
    return scene


def errors_of(mapper):
    messages = []
    mapper.AddObserver(vtkCommand.ErrorEvent, lambda obj, event: messages.append(event))
    return messages


def test_scheme_is_supported_on_the_gpu():
    scheme = vtkbcc.vtkBCCInterpolatorFactory.TWO_LATTICE_CUBIC_BSPLINE
    assert vtkbcc.vtkBCCGPURayCastMapper.IsSchemeSupported(scheme)
    mapper = vtkbcc.vtkBCCGPURayCastMapper()
    assert mapper.SetSchemeByName(NAME) and mapper.GetSchemeName() == NAME


def _cubic_bspline(t):
    """Weights of the cubic B-spline at taps floor(u) - 1 .. floor(u) + 2 for fraction t."""
    s = 1.0 - t
    return np.array([s ** 3, 4.0 - 6.0 * t * t + 3.0 * t ** 3, 0.0, t ** 3]) / 6.0


def test_coefficient_accessor_reproduces_the_interpolator():
    """The coefficients GetCoefficients returns, summed with the B-spline weights of both
    sub-lattices (bccReconstructionTwoLattice.h), give Evaluate() at random points of the
    sample bounds, faces included (float coefficients: 1e-5 of the range)."""
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetLatticeToBCC()
    source.SetDimensions(12, 12, 24)
    source.Update()
    data = source.GetOutput()
    spline = vtkbcc.vtkBCCTwoLatticeBSplineInterpolator()
    assert spline.Initialize(data)
    extent = data.GetExtent()
    pad = 3
    grown = [extent[0] - pad, extent[1] + pad, extent[2] - pad, extent[3] + pad,
             extent[4] - 2 * pad, extent[5] + 2 * pad]
    array = vtkFloatArray()
    assert spline.GetCoefficients(grown, array)
    shape = (grown[5] - grown[4] + 1, grown[3] - grown[2] + 1, grown[1] - grown[0] + 1)
    c = vtk_to_numpy(array).reshape(shape).astype(float)
    origin, spacing = np.array(data.GetOrigin()), np.array(data.GetSpacing())
    n = np.array([extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1])
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(200):
        u = rng.uniform([0.0, 0.0, 0.0], [n[0] - 0.5, n[1] - 0.5, n[2] - 1.0])
        x = origin + (u + np.array(extent[0::2])) * spacing
        L = np.array([2.0 * u[0], 2.0 * u[1], u[2]]) + np.array([2 * extent[0], 2 * extent[2],
                                                                   extent[4]])
        value = 0.0
        for s in (0, 1):
            q = 0.5 * (L - s)
            first = np.floor(q).astype(int) - 1
            w = [_cubic_bspline(q[a] - np.floor(q[a])) for a in range(3)]
            for a in range(3):
                w[a][2] = 1.0 - w[a].sum()
            for kz in range(4):
                k = 2 * (first[2] + kz) + s
                for jy in range(4):
                    j = first[1] + jy
                    for ix in range(4):
                        i = first[0] + ix
                        value += (w[0][ix] * w[1][jy] * w[2][kz] *
                                  c[k - grown[4], j - grown[2], i - grown[0]])
        worst = max(worst, abs(value - spline.Evaluate(*x)))
    assert worst < 1e-5


def test_coefficient_accessor_refuses_before_initialize():
    spline = vtkbcc.vtkBCCTwoLatticeBSplineInterpolator()
    errors = errors_of(spline)
    assert not spline.GetCoefficients([0, 1, 0, 1, 0, 1], vtkFloatArray())
    assert errors


@pytest.fixture(scope="module")
def agreement(bcc):
    """PSNR of the GPU two-lattice images (ray caster, 3D texture slicing) against the CPU ray
    caster's image of each CPU scheme, same camera, transfer function and step. (The ray
    caster's z windows shifted by one plane, deliberately, measured 34.3 dB against its own
    CPU scheme, below barycentric's 35.8: the closest-scheme test fails.)"""
    prop = transfer_function(ramp=(0.2, 0.9))
    result = {}
    for label, make, step_of in (
            ("ray caster", ray_caster_scene, lambda m: m.GetLastSampleDistance()),
            ("slicing", slicing_scene, lambda m: m.GetLastSliceSpacing())):
        scene = make(bcc, prop)
        errors = errors_of(scene.mapper)
        image = scene.rgb()
        if label == "ray caster":
            # Half the lattice step: the casters' different sample positions matter less.
            scene.mapper.SetAutoAdjustSampleDistances(0)
            scene.mapper.SetSampleDistance(0.5 * scene.mapper.GetLastSampleDistance())
            image = scene.rgb()
        assert not errors, errors
        camera = scene.renderer.GetActiveCamera()
        step = step_of(scene.mapper)
        result[label] = {name: psnr(image, ray_cast(bcc, prop, camera, name, step, SIZE))
                         for name in CPU_SCHEMES}
    return result


@pytest.mark.parametrize("mapper", ["ray caster", "slicing"])
def test_gpu_image_is_closest_to_the_cpu_two_lattice_image(agreement, mapper):
    row = {k: round(v, 1) for k, v in agreement[mapper].items()}
    print(mapper, row)
    own = agreement[mapper][NAME]
    assert own > 30.0, row
    assert own >= max(v for k, v in agreement[mapper].items() if k != NAME), row


def test_shaded_exact_gradient_agrees_with_the_cpu_derivative(bcc):
    """Phong shading from the exact gradient (12 window fetches per sub-lattice) against the CPU
    ray caster's analytic derivative of the same spline (measured 28.2 dB; the unshaded
    images' sampling residual plus the lighting's sensitivity to it). Weak on the gradient
    itself: the lighting is two-sided (a flipped sign gives the same image) and the composite
    is ambient-heavy; test_gpu_shaded_gradient.py checks the derivative's shading directly."""
    prop = transfer_function(shade=True)
    scene = ray_caster_scene(bcc, prop)
    scene.mapper.SetGradientSourceToSchemeDerivative()
    image = scene.rgb()
    camera = scene.renderer.GetActiveCamera()
    step = scene.mapper.GetLastSampleDistance()
    own = psnr(image, ray_cast(bcc, prop, camera, NAME, step, SIZE,
                               gradient_source=CPU_DERIVATIVE))
    other = psnr(image, ray_cast(bcc, prop, camera, "barycentric", step, SIZE,
                                 gradient_source=CPU_DERIVATIVE))
    print("shaded: own %.1f dB, barycentric %.1f dB" % (own, other))
    assert own > 27.0 and own > other, (own, other)


def test_odd_first_plane_keeps_its_parity(bcc):
    """A volume starting on an odd plane (the first plane is of the odd sub-lattice): the
    texture's blocks start on the other planes, and the image follows the CPU on that volume,
    not on the even one."""
    data = with_odd_first_plane(bcc)
    prop = transfer_function(ramp=(0.2, 0.9))
    scene = ray_caster_scene(data, prop)
    image = scene.rgb()
    camera = scene.renderer.GetActiveCamera()
    step = scene.mapper.GetLastSampleDistance()
    odd = psnr(image, ray_cast(data, prop, camera, NAME, step, SIZE))
    even = psnr(image, ray_cast(bcc, prop, camera, NAME, step, SIZE))
    print("odd first plane: %.1f dB, against the even volume %.1f dB" % (odd, even))
    assert odd > 30.0 and odd > even + 1.0, (odd, even)


def test_refusals(bcc):
    """Texture slicing's pre-classification cannot classify coefficients; a piece of a split
    volume cannot reproduce the global solve."""
    mapper = vtkbcc.vtkBCCTextureSlicingMapper()
    mapper.SetModeTo3D()
    mapper.SetSchemeByName(NAME)
    mapper.SetClassificationToPre()
    scene = VolumeScene(bcc, mapper, transfer_function(), 64)
    errors = errors_of(mapper)
    scene.rgb()
    assert errors


def test_scheme_changes_on_one_mapper(bcc):
    """Switching between the prefiltered schemes and barycentric on one mapper and unchanged
    input, repeated frames: each frame equals a fresh mapper's frame of that scheme (the
    coefficient texture, with its own extent, never stays behind; the second frame of the
    two-lattice spline reuses its coefficients)."""
    prop = transfer_function(ramp=(0.2, 0.9))
    fresh = {name: ray_caster_scene(bcc, prop, name).rgb()
             for name in ("barycentric", "quintic-box-spline", NAME)}
    scene = ray_caster_scene(bcc, prop, NAME)
    errors = errors_of(scene.mapper)
    for name in (NAME, NAME, "barycentric", NAME, "quintic-box-spline", NAME, "barycentric"):
        assert scene.mapper.SetSchemeByName(name)
        image = scene.rgb()
        assert np.abs(image - fresh[name]).max() <= 1.0 / 255.0 + 1e-6, name
    assert not errors, errors


def linear_field(coefficients=(0.35, -0.55, 0.75, 3.0)):
    """The BCC volume (45x45x90, double samples) of a x + b y + c z + d over [-1, 1]^3: the
    spline reproduces linear fields exactly up to the faces (its trend), so its gradient is
    (a, b, c) at every point; the offset d makes any derivative weights that do not sum to
    zero show."""
    return volume_linear_field(coefficients)


@pytest.mark.parametrize("direction", [(-0.6, -0.5, -0.62), (0.9, 0.3, 0.05)])
def test_exact_gradient_of_a_linear_field(direction):
    """The iso-surface of a linear field (a plane), white and shaded from the exact gradient
    (value and gradient from 24 window fetches): the same image as with the barycentric
    scheme's gradient, also exact on linear fields, within 1.5/255 on every pixel well inside
    the plane (measured 1/255; one view at 0.4, one grazing at 0.2 to the plane). Measured with
    deliberately wrong derivative weights: weights that sum to 0.01 instead of 0 (the field's
    offset 3 shows them) 16-20/255 along z (the windows' weights), 48-51/255 along x and y (the
    folded fetches); d3 = 0.4 t^2 instead of 0.5 t^2 (a 10% error of the first moment) 2/255
    along z and along x."""
    data = linear_field()
    prop = transfer_function(shade=True)
    white = vtkColorTransferFunction()
    white.AddRGBPoint(0.0, 1.0, 1.0, 1.0)
    prop.SetColor(white)
    prop.GetIsoSurfaceValues().SetValue(0, 3.1)
    images = {}
    for name in (NAME, "barycentric"):
        scene = ray_caster_scene(data, prop, name)
        point_camera(scene.renderer.GetActiveCamera(), direction=direction)
        scene.mapper.SetBlendModeToIsoSurface()
        scene.mapper.SetGradientSourceToSchemeDerivative()
        images[name] = scene.rgb()
    hit = images["barycentric"].sum(axis=2) > 0.05
    # pixels whose 5x5 neighbourhood is all on the plane (away from its silhouette)
    inner = hit.copy()
    for dy in range(-2, 3):
        for dx in range(-2, 3):
            inner &= np.roll(np.roll(hit, dy, axis=0), dx, axis=1)
    assert inner.sum() > 1000, inner.sum()
    difference = np.abs(images[NAME][inner] - images["barycentric"][inner]).max() * 255.0
    print("linear field %s: %.2f/255 from barycentric" % (direction, difference))
    assert difference <= 1.5, difference
