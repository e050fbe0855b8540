"""The two-sub-lattice tricubic B-spline (vtkBCCTwoLatticeBSplineInterpolator, scheme
"two-lattice-cubic-bspline"; Csebfalvi, IEEE TVCG 16(3) 2010): the hard cases of the
other schemes (linear and cubic precision, what the regularised solve reproduces at the
samples, continuity, gradients against finite differences, boundary policies, the
documented global effect of a NaN sample, one-plane volumes, odd extents, bad input)
and an error bound on band-limited plane waves against the Cartesian interpolating cubic
B-spline at equal and at 0.707x the sample count."""
import math
import random

import pytest
import vtk
import vtkbcc
from vtk.util import numpy_support
from vtkbcc.benchmarks.harness import fibonacci_sphere, psnr
import numpy as np

NAME = "two-lattice-cubic-bspline"


def new_scheme():
    interp = vtkbcc.vtkBCCInterpolatorFactory.NewByName(NAME)
    assert interp is not None and interp.IsA("vtkBCCTwoLatticeBSplineInterpolator")
    return interp


def bcc_volume(dims, origin, spacing, function, extent_start=(0, 0, 0)):
    """A BCC volume of samples function(x, y, z) (numpy arrays) at the lattice points."""
    image = vtkbcc.vtkBCCImageData()
    lo = extent_start
    image.SetExtent(lo[0], lo[0] + dims[0] - 1, lo[1], lo[1] + dims[1] - 1,
                    lo[2], lo[2] + dims[2] - 1)
    image.SetOrigin(*origin)
    image.SetSpacing(*spacing)
    k, j, i = np.meshgrid(np.arange(lo[2], lo[2] + dims[2]), np.arange(lo[1], lo[1] + dims[1]),
                          np.arange(lo[0], lo[0] + dims[0]), indexing="ij")
    p = (k % 2) * 0.5
    x = origin[0] + (i + p) * spacing[0]
    y = origin[1] + (j + p) * spacing[1]
    z = origin[2] + k * spacing[2]
    values = np.ascontiguousarray(function(x, y, z).ravel(), dtype=np.float64)
    array = numpy_support.numpy_to_vtk(values, deep=True)
    array.SetName("f")
    image.GetPointData().SetScalars(array)
    return image


def cc_volume(n, origin, h, function):
    image = vtk.vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetOrigin(origin, origin, origin)
    image.SetSpacing(h, h, h)
    z, y, x = np.meshgrid(*(origin + np.arange(n) * h,) * 3, indexing="ij")
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(function(x, y, z).ravel()),
                                       deep=True)
    image.GetPointData().SetScalars(array)
    return image


def evaluate(interp, points):
    pts = vtk.vtkPoints()
    pts.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    values, gradients = vtk.vtkDoubleArray(), vtk.vtkDoubleArray()
    interp.EvaluatePoints(pts, values, gradients)
    return numpy_support.vtk_to_numpy(values), numpy_support.vtk_to_numpy(gradients)


def linear(x, y, z):
    return 0.7 * x - 1.3 * y + 0.4 * z + 2.0


def cubic(x, y, z):
    return x * x * y - 0.5 * z * z * z + x * y * z + 0.3 * y * y - x + 1.0


def test_factory_properties_and_regularization():
    factory = vtkbcc.vtkBCCInterpolatorFactory
    scheme = factory.GetSchemeFromName(NAME)
    assert scheme == factory.TWO_LATTICE_CUBIC_BSPLINE
    assert factory.IsBCCScheme(scheme)
    interp = new_scheme()
    assert interp.GetSchemeName() == NAME
    assert interp.GetRequiresBCC() and not interp.GetIsViewDependent()
    assert not interp.GetIsInterpolating()  # regularised: see test_samples_reproduced
    assert interp.GetHasLinearPrecision()
    assert math.isinf(interp.GetSupportRadius())
    assert interp.GetRegularization() == pytest.approx(0.03)
    interp.GlobalWarningDisplayOff()
    for bad in (0.0, -1.0, float("nan"), float("inf")):
        interp.SetRegularization(bad)
        assert interp.GetRegularization() == pytest.approx(0.03)
    interp.GlobalWarningDisplayOn()


def test_linear_precision_everywhere_with_odd_extents():
    # Odd dimensions, and an extent starting at odd i, j and k.
    volume = bcc_volume((7, 9, 13), (-0.3, 0.2, 0.1), (0.2, 0.2, 0.1), linear, (1, 3, 5))
    interp = new_scheme()
    assert interp.Initialize(volume)
    bounds = volume.GetBounds()
    rng = np.random.default_rng(1)
    points = np.column_stack([rng.uniform(bounds[2 * a], bounds[2 * a + 1], 400)
                              for a in range(3)])
    # The corners and faces of the bounds too.
    points[:8] = [[bounds[a], bounds[2 + b], bounds[4 + c]]
                  for a in (0, 1) for b in (0, 1) for c in (0, 1)]
    values, gradients = evaluate(interp, points)
    assert np.max(np.abs(values - linear(*points.T))) < 1e-10
    assert np.max(np.abs(gradients - [0.7, -1.3, 0.4])) < 1e-9


def test_cubic_precision_in_the_interior():
    volume = bcc_volume((24, 24, 48), (-1, -1, -1), (2 / 23.5, 2 / 23.5, 1 / 23.5), cubic)
    interp = new_scheme()
    assert interp.Initialize(volume)
    rng = np.random.default_rng(2)
    points = rng.uniform(-0.12, 0.12, (300, 3))  # about 10 T from every face
    values, _ = evaluate(interp, points)
    assert np.max(np.abs(values - cubic(*points.T))) < 1e-5


def smooth_wave(x, y, z):
    return np.cos(2.1 * x - 1.4 * y + 0.9 * z + 0.3)


def test_samples_reproduced_to_the_regularisation():
    """At the samples the reconstruction is f - lambda R c. Smooth data come back
    closely away from the faces (measured on this wave: 2.6e-4 beyond 5 T, 2e-3 at
    2-5 T, 2e-2 within 1 T, where the mirror extension's kink feeds R c); white noise,
    whose energy reaches the coset-alternating mode, is damped there instead."""
    volume = bcc_volume((20, 20, 40), (-1, -1, -1), (0.1, 0.1, 0.05), smooth_wave)
    interp = new_scheme()
    assert interp.Initialize(volume)
    scalars = numpy_support.vtk_to_numpy(volume.GetPointData().GetScalars())
    points = np.array([volume.GetPoint(i) for i in range(volume.GetNumberOfPoints())])
    bounds = np.array(volume.GetBounds())
    distance = np.min(np.abs(points[:, :, None] - bounds.reshape(3, 2)[None]), axis=(1, 2)) / 0.1
    interior = distance >= 5.0
    values, _ = evaluate(interp, points)
    smooth_misfit = np.abs(values - scalars)
    assert np.max(smooth_misfit[interior]) < 1e-3
    assert np.max(smooth_misfit) < 0.05

    rng = np.random.default_rng(3)
    noise = rng.uniform(-1, 1, scalars.shape)
    volume.GetPointData().GetScalars().DeepCopy(numpy_support.numpy_to_vtk(noise))
    assert interp.Initialize(volume)
    values, _ = evaluate(interp, points)
    noise_misfit = np.max(np.abs(values - noise)[interior])
    assert noise_misfit > 100 * np.max(smooth_misfit[interior])
    # A smaller lambda reproduces the noise better.
    interp.SetRegularization(0.003)  # recomputes the coefficients
    tighter, _ = evaluate(interp, points)
    assert np.max(np.abs(tighter - noise)[interior]) < noise_misfit


def test_continuity_and_gradient_against_finite_differences():
    rng = np.random.default_rng(4)
    noise = rng.uniform(-1, 1, 9 * 8 * 15)
    volume = bcc_volume((9, 8, 15), (0, 0, 0), (1.0, 1.0, 0.5),
                        lambda x, y, z: noise.reshape(x.shape))
    interp = new_scheme()
    assert interp.Initialize(volume)
    points = rng.uniform([0.5, 0.5, 0.5], [7.5, 6.5, 6.5], (200, 3))
    _, gradients = evaluate(interp, points)
    h = 1e-5
    for a in range(3):
        step = np.zeros(3)
        step[a] = h
        plus, _ = evaluate(interp, points + step)
        minus, _ = evaluate(interp, points - step)
        assert np.max(np.abs((plus - minus) / (2 * h) - gradients[:, a])) < 1e-6
    # Across the cell faces of both sub-lattices (integer and half-integer x, y;
    # every plane z): value and gradient continuous (the spline is C2).
    faces = []
    for a in range(3):
        for t in (2.0, 2.5, 3.0, 3.5):
            p = np.array([3.3, 2.7, 3.2])
            p[a] = t if a < 2 else t
            faces.append(p)
    faces = np.array(faces)
    for a in range(3):
        step = np.zeros(3)
        step[a] = 1e-9
        v1, g1 = evaluate(interp, faces + step)
        v0, g0 = evaluate(interp, faces - step)
        assert np.max(np.abs(v1 - v0)) < 1e-7
        assert np.max(np.abs(g1 - g0)) < 1e-6


def test_boundary_policies():
    volume = bcc_volume((10, 10, 20), (0, 0, 0), (1.0, 1.0, 0.5), smooth_wave)
    interp = new_scheme()
    assert interp.Initialize(volume)
    bounds = volume.GetBounds()
    inside = (bounds[1], 4.2, 5.1)       # on the upper x face
    outside = (bounds[1] + 0.7, 4.2, 5.1)
    face_value, face_gradient = evaluate(interp, np.array([inside]))
    value, gradient = evaluate(interp, np.array([outside]))  # CLAMP (default)
    assert value[0] == pytest.approx(face_value[0], abs=1e-12)
    assert gradient[0, 0] == 0.0
    assert gradient[0, 1:] == pytest.approx(face_gradient[0, 1:], abs=1e-12)
    interp.SetOutOfDomainPolicyToConstant()
    interp.SetOutOfDomainValue(-7.0)
    value, gradient = evaluate(interp, np.array([outside, inside]))
    assert value[0] == -7.0 and list(gradient[0]) == [0.0, 0.0, 0.0]
    assert value[1] == pytest.approx(face_value[0], abs=1e-12)
    interp.SetOutOfDomainPolicyToNaN()
    value, gradient = evaluate(interp, np.array([outside, inside]))
    assert math.isnan(value[0]) and np.all(np.isnan(gradient[0]))
    assert math.isfinite(value[1])


def test_nan_sample_is_a_documented_global_effect():
    volume = bcc_volume((8, 8, 16), (0, 0, 0), (1.0, 1.0, 0.5), smooth_wave)
    volume.GetPointData().GetScalars().SetTuple1(100, float("nan"))
    interp = new_scheme()
    assert interp.Initialize(volume)
    value, _ = evaluate(interp, np.array([[0.2, 0.3, 0.1], [6.0, 6.0, 7.0]]))
    assert np.all(np.isnan(value))  # every coefficient depends on every sample


def test_refuses_one_plane_cartesian_and_uninitialised():
    interp = new_scheme()
    assert math.isnan(interp.Evaluate(0.0, 0.0, 0.0))
    messages = []
    interp.AddObserver("ErrorEvent", lambda obj, event: messages.append(event))
    one_plane = bcc_volume((6, 6, 1), (0, 0, 0), (1.0, 1.0, 0.5), smooth_wave)
    assert not interp.Initialize(one_plane)
    cartesian = cc_volume(5, 0.0, 1.0, smooth_wave)
    assert not interp.Initialize(cartesian)
    assert len(messages) == 2
    # Two planes (one per sub-lattice) are enough.
    assert interp.Initialize(bcc_volume((6, 6, 2), (0, 0, 0), (1.0, 1.0, 0.5), linear))


def plane_wave_rms(make_interpolator, volume_of, directions, kh, h, points, seed):
    """RMS error over the directions of cos(k.x + phase), |k| = kh / h."""
    rng = random.Random(seed)
    total = 0.0
    for d in directions:
        k = d * kh / h
        phase = rng.uniform(0, 2 * math.pi)

        def wave(x, y, z, k=k, phase=phase):
            return np.cos(k[0] * x + k[1] * y + k[2] * z + phase)

        interp = make_interpolator()
        assert interp.Initialize(volume_of(wave))
        values, _ = evaluate(interp, points)
        total += np.mean((values - wave(*points.T)) ** 2)
    return math.sqrt(total / len(directions))


@pytest.mark.parametrize("kh", [0.8, 1.2])
def test_plane_wave_error_against_the_cartesian_cubic_bspline(kh):
    """Band-limited plane waves over evenly spread directions, at |k|h = kh (h the CC
    spacing): the two-lattice spline's RMS error is a fraction of the interpolating CC
    cubic B-spline's at equal sample count and at 0.707x the count. Exact Fourier error
    kernels give 0.13-0.15x and 0.21-0.24x (Filters/README.md); the bounds leave room
    for the finite number of directions and the boundary."""
    n = 24
    h = 2.0 / (n - 1)  # CC n^3 on [-1, 1]^3
    directions = fibonacci_sphere(12)
    rng = np.random.default_rng(5)
    points = rng.uniform(-0.35, 0.35, (2000, 3))  # central region: no boundary effect

    def cartesian():
        interp = vtkbcc.vtkBCCCartesianInterpolator()
        interp.SetInterpolationModeToCubicBSpline()
        return interp

    cc = plane_wave_rms(cartesian, lambda f: cc_volume(n, -1.0, h, f), directions, kh, h,
                        points, 7)
    ratios = []
    for density, bound in ((1.0, 0.3), (1 / math.sqrt(2), 0.5)):
        # BCC of T with 2 / T^3 = density / h^3 samples per unit volume.
        T = h * (2.0 / density) ** (1.0 / 3.0)
        m = int(math.ceil(2.0 / T)) + 1

        def bcc_of(f, T=T, m=m):
            return bcc_volume((m, m, 2 * m), (-1, -1, -1), (T, T, T / 2), f)

        bcc = plane_wave_rms(new_scheme, bcc_of, directions, kh, h, points, 7)
        ratios.append(bcc / cc)
        assert bcc < bound * cc, (density, bcc, cc)
    print("|k|h %.1f: CC cubic B-spline RMS %.3e, two-lattice / CC: %.3f (equal count), "
          "%.3f (0.707x)" % (kh, cc, ratios[0], ratios[1]))


def test_selectable_in_the_ray_caster_and_the_gpu_mappers():
    """The CPU ray caster renders with the scheme, close to the analytic truth (on this
    small Marschner-Lobb volume the image is a little further from it than barycentric's,
    28.6 dB: the faces' mirror boundary, Filters/README.md); the GPU ray caster and the
    slicing mapper have its GLSL form (test_gpu_two_lattice.py)."""
    from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction
    from vtkmodules.vtkRenderingCore import (vtkCamera, vtkColorTransferFunction,
                                             vtkVolumeProperty)
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetFieldType(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB)
    source.SetDimensions(33, 33, 66)
    source.Update()
    prop = vtkVolumeProperty()
    color = vtkColorTransferFunction()
    color.AddRGBPoint(0.0, 0.2, 0.3, 1.0)
    color.AddRGBPoint(1.0, 1.0, 0.8, 0.3)
    opacity = vtkPiecewiseFunction()
    for x, a in ((0.4, 0.0), (0.5, 0.6), (0.6, 0.0)):
        opacity.AddPoint(x, a)
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(0.1)
    camera = vtkCamera()
    camera.SetFocalPoint(0, 0, 0)
    camera.SetPosition(2.4, 2.0, 2.5)
    camera.SetViewUp(0, 0, 1)
    camera.SetClippingRange(0.5, 10.0)

    def render(interpolator=None, field=None):
        mapper = vtkbcc.vtkBCCRayCastMapper()
        mapper.SetInputData(source.GetOutput())
        if interpolator is not None:
            mapper.SetInterpolator(interpolator)
        if field is not None:
            mapper.SetAnalyticField(field)
        image = mapper.RenderToImage(camera, 48, 48, prop)
        assert image is not None
        return numpy_support.vtk_to_numpy(image.GetPointData().GetScalars()).reshape(48, 48, 4)

    truth = render(field=source.GetField())
    ours = render(new_scheme())
    barycentric = render()
    assert np.all(np.isfinite(ours)) and ours[..., 3].max() > 0.3

    assert psnr(ours, truth) > 25.0  # measured 26.4 dB
    assert psnr(barycentric, truth) > 25.0
    assert not np.array_equal(ours, barycentric)  # the interpolator was used

    scheme = vtkbcc.vtkBCCInterpolatorFactory.TWO_LATTICE_CUBIC_BSPLINE
    assert vtkbcc.vtkBCCGPURayCastMapper.IsSchemeSupported(scheme)
    assert vtkbcc.vtkBCCTextureSlicingMapper.IsSchemeSupported(scheme)


def test_command_line_probe(tmp_path, cli):
    path = tmp_path / "linear.vti"
    status, _, err = cli("make", path, "--field", "linear", "--lattice", "bcc",
                         "--dims", "12", "12", "24", "--type", "double", "-q")
    assert status == 0, err
    status, out, err = cli("probe", path, "--scheme", NAME, "--gradient", "--json",
                           "--at", "0.1", "0.2", "-0.35", "--at", "-0.9", "0.95", "0.99")
    assert status == 0, err
    import json
    result = json.loads(out)
    assert result["scheme"] == NAME
    for row in result["results"]:
        assert row["value"] == pytest.approx(sum(row["point"]), abs=1e-9)
        np.testing.assert_allclose(row["gradient"], [1, 1, 1], atol=1e-8)


def test_filters_take_the_scheme():
    """Resample BCC To Cartesian, the probe and the gradient filter (method
    RECONSTRUCTION) with the scheme number: exact on a linear field."""
    scheme = vtkbcc.vtkBCCInterpolatorFactory.TWO_LATTICE_CUBIC_BSPLINE
    volume = bcc_volume((10, 10, 20), (-1, -1, -1), (0.2, 0.2, 0.1), linear)

    resample = vtkbcc.vtkBCCResampleToCartesian()
    resample.SetInputData(volume)
    resample.SetScheme(scheme)
    resample.Update()
    cc = resample.GetOutput()
    assert cc.GetNumberOfPoints() > 0
    cc_points = np.array([cc.GetPoint(i) for i in range(0, cc.GetNumberOfPoints(), 5)])
    cc_values = numpy_support.vtk_to_numpy(cc.GetPointData().GetScalars())[::5]
    assert np.max(np.abs(cc_values - linear(*cc_points.T))) < 1e-6  # float output

    line = vtk.vtkLineSource()
    line.SetPoint1(-0.9, -0.7, -0.95)
    line.SetPoint2(0.7, 0.75, 0.85)
    line.SetResolution(30)
    probe = vtkbcc.vtkBCCProbeFilter()
    probe.SetInputConnection(line.GetOutputPort())
    probe.SetSourceData(volume)
    probe.SetScheme(scheme)
    probe.ComputeGradientsOn()
    probe.Update()
    out = probe.GetOutput()
    points = numpy_support.vtk_to_numpy(out.GetPoints().GetData()).astype(np.float64)
    values = numpy_support.vtk_to_numpy(out.GetPointData().GetScalars())
    assert np.max(np.abs(values - linear(*points.T))) < 1e-9
    gradient = numpy_support.vtk_to_numpy(out.GetPointData().GetArray("Gradient"))
    assert np.max(np.abs(gradient - [0.7, -1.3, 0.4])) < 1e-8

    gradient_filter = vtkbcc.vtkBCCGradientFilter()
    gradient_filter.SetInputData(volume)
    gradient_filter.SetMethodToReconstruction()
    gradient_filter.SetScheme(scheme)
    gradient_filter.Update()
    g = numpy_support.vtk_to_numpy(gradient_filter.GetOutput().GetPointData().GetArray("Gradient"))
    # At the samples, faces included (the faces' clamped axes are not clamped: the
    # samples lie within the bounds).
    assert np.max(np.abs(g - [0.7, -1.3, 0.4])) < 1e-8


def test_faces_error_no_worse_than_the_quintic_box_spline():
    """Within 5 T of the faces of Marschner-Lobb (BCC 33x33x66 on [-1, 1]^3) the
    two-lattice spline, with the quintic box spline's boundary extension (trend and
    mirror), is no less accurate than the interpolating quintic box spline, and it is
    more accurate in the interior (RMS over 4000 random points)."""
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetLatticeToBCC()
    source.SetFieldType(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB)
    source.SetBounds(-1, 1, -1, 1, -1, 1)
    source.SetDimensions(33, 33, 66)
    source.SetOutputScalarTypeToDouble()
    source.Update()
    volume = source.GetOutput()
    field = vtkbcc.vtkBCCAnalyticField()
    field.SetFieldType(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB)
    bounds = np.array(volume.GetBounds())
    rng = np.random.default_rng(5)
    points = np.column_stack([rng.uniform(bounds[2 * a], bounds[2 * a + 1], 4000)
                              for a in range(3)])
    truth = np.array([field.Evaluate(p) for p in points])
    distance = np.min(np.minimum(points - bounds[0::2], bounds[1::2] - points),
                      axis=1) / volume.GetSpacing()[0]
    rms = {}
    for name in ("quintic-box-spline", "two-lattice-cubic-bspline"):
        interp = vtkbcc.vtkBCCInterpolatorFactory.NewByName(name)
        assert interp.Initialize(volume)
        error = np.array([interp.Evaluate(p) for p in points]) - truth
        rms[name] = [np.sqrt(np.mean(error[m] ** 2)) for m in (distance < 5, distance >= 5)]
    faces, interior = rms["two-lattice-cubic-bspline"]
    assert faces <= rms["quintic-box-spline"][0]
    assert interior < 0.5 * rms["quintic-box-spline"][1]
