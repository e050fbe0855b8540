"""The orthogonal-projection (least-squares) prefilters: the quintic box spline on BCC with
ORTHOGONAL_PROJECTION (exact, FFT) and ORTHOGONAL_PROJECTION_FIR (interpolation solve + 27-tap
FIR), and the Cartesian cubic B-spline with ORTHOGONAL_PROJECTION (Core/bccProjectionPrefilter.h).

A projection does not reproduce the samples; what it promises instead is tested: the measured
RMS error on band-limited plane waves equals the least-squares error that Blu and Unser's
Fourier error kernels predict (computed here with numpy alias sums, independently of the C++
code) and is below the interpolating scheme's by the predicted ratio; linear fields are
reproduced everywhere in the sample bounds; gradients are the derivatives (finite
differences); the out-of-domain policies; a non-finite sample makes every value NaN (the
documented global effect); the factory names, prefilter switching and bad input."""
import math

import numpy as np
import pytest
import vtk
import vtkbcc
from vtk.util import numpy_support

from vtkbcc.benchmarks import prefilters as theory

NEW_SCHEMES = ("quintic-box-spline-projection", "quintic-box-spline-projection-fir",
               "cc-cubic-bspline-projection")


def analytic_volume(field_type, lattice, dims, bounds=(-1, 1, -1, 1, -1, 1)):
    source = vtkbcc.vtkBCCAnalyticSource()
    if lattice == "bcc":
        source.SetLatticeToBCC()
    else:
        source.SetLatticeToCartesian()
    source.SetFieldType(field_type)
    source.SetBounds(*bounds)
    source.SetDimensions(*dims)
    source.SetOutputScalarTypeToDouble()
    source.Update()
    return source.GetOutput()


def bcc_positions(dims, cube_edge):
    """World positions (VTK point order) of a BCC volume with origin 0, sx = sy = 2 sz = T."""
    k, j, i = np.meshgrid(np.arange(dims[2]), np.arange(dims[1]), np.arange(dims[0]),
                          indexing="ij")
    p = (k % 2) / 2.0
    return np.stack([(i + p) * cube_edge, (j + p) * cube_edge, k * cube_edge / 2.0],
                    -1).reshape(-1, 3)


def bcc_volume(dims, cube_edge, values):
    volume = vtkbcc.vtkBCCImageData()
    volume.SetDimensions(*dims)
    volume.SetSpacing(cube_edge, cube_edge, cube_edge / 2.0)
    volume.SetOrigin(0.0, 0.0, 0.0)
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=1)
    array.SetName("f")
    volume.GetPointData().SetScalars(array)
    return volume


def cc_volume(dims, values):
    volume = vtk.vtkImageData()
    volume.SetDimensions(*dims)
    volume.SetSpacing(1.0, 1.0, 1.0)
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(values, dtype=np.float64), deep=1)
    array.SetName("f")
    volume.GetPointData().SetScalars(array)
    return volume


def evaluate(interpolator, xyz, gradients=False):
    points = vtk.vtkPoints()
    points.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(xyz, dtype=np.float64),
                                              deep=1))
    values = vtk.vtkDoubleArray()
    grad = vtk.vtkDoubleArray() if gradients else None
    interpolator.EvaluatePoints(points, values, grad)
    v = numpy_support.vtk_to_numpy(values).copy()
    if gradients:
        return v, numpy_support.vtk_to_numpy(grad).reshape(-1, 3).copy()
    return v


def new(name):
    interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName(name)
    assert interpolator is not None, name
    return interpolator


def test_factory_names_and_properties():
    factory = vtkbcc.vtkBCCInterpolatorFactory
    box = vtkbcc.vtkBCCQuinticBoxSplineInterpolator
    cc = vtkbcc.vtkBCCCartesianInterpolator
    expected = {"quintic-box-spline-projection": (box, box.ORTHOGONAL_PROJECTION,
                                                  "OrthogonalProjection"),
                "quintic-box-spline-projection-fir": (box, box.ORTHOGONAL_PROJECTION_FIR,
                                                      "OrthogonalProjectionFIR"),
                "cc-cubic-bspline-projection": (cc, cc.ORTHOGONAL_PROJECTION,
                                                "OrthogonalProjection")}
    for name, (cls, prefilter, text) in expected.items():
        interpolator = new(name)
        assert interpolator.IsA(cls.__name__)
        assert interpolator.GetPrefilter() == prefilter
        assert interpolator.GetPrefilterAsString() == text
        assert interpolator.GetSchemeName() == name
        assert factory.GetSchemeName(factory.GetScheme(interpolator)) == name
        assert factory.NewLike(interpolator).GetPrefilter() == prefilter
        assert factory.IsBCCScheme(factory.GetSchemeFromName(name)) == (not name.startswith("cc-"))
        assert not interpolator.GetIsInterpolating()
        assert interpolator.GetHasLinearPrecision()
        assert math.isinf(interpolator.GetSupportRadius())
    # Prefilters without a row of their own keep the class's name.
    quasi = box()
    quasi.SetPrefilterToQuasiInterpolation()
    assert quasi.GetSchemeName() == "quintic-box-spline"
    assert new("cc-cubic-bspline").GetIsInterpolating()
    # Unknown prefilters are refused and change nothing.
    for interpolator, bad in ((box(), 5), (box(), -1), (cc(), 2)):
        before = interpolator.GetPrefilter()
        interpolator.GlobalWarningDisplayOff()
        interpolator.SetPrefilter(bad)
        interpolator.GlobalWarningDisplayOn()
        assert interpolator.GetPrefilter() == before


@pytest.mark.parametrize("name", NEW_SCHEMES)
def test_linear_fields_are_reproduced_everywhere(name):
    lattice = "cc" if name.startswith("cc-") else "bcc"
    dims = (12, 12, 12) if lattice == "cc" else (9, 9, 18)
    volume = analytic_volume(vtkbcc.vtkBCCAnalyticField.LINEAR, lattice, dims)
    interpolator = new(name)
    assert interpolator.Initialize(volume)
    bounds = volume.GetBounds()
    rng = np.random.default_rng(4)
    xyz = rng.uniform([bounds[0], bounds[2], bounds[4]], [bounds[1], bounds[3], bounds[5]],
                      (400, 3))
    xyz[:6] = [[bounds[0], bounds[2], bounds[4]], [bounds[1], bounds[3], bounds[5]],
               [bounds[0], 0.1, 0.2], [bounds[1], -0.3, 0.0], [0.0, bounds[3], bounds[4]],
               [0.2, 0.1, bounds[5]]]
    values, gradients = evaluate(interpolator, xyz, gradients=True)
    field = vtkbcc.vtkBCCAnalyticField()
    field.SetFieldTypeToLinear()
    exact = np.array([field.Evaluate(tuple(p)) for p in xyz])
    exact_gradient = np.zeros(3)
    field.EvaluateGradient(tuple(xyz[10]), exact_gradient)
    assert np.max(np.abs(values - exact)) < 1e-9
    assert np.max(np.abs(gradients - exact_gradient)) < 1e-8


def bcc_theory(w):
    """Relative RMS errors (interpolation, projection, FIR) of a BCC plane wave w (doubled
    units), from the numpy alias sums."""
    w = np.asarray(w, float)[None, :]
    m, s, a = theory.bcc_symbols(w, reach=8)
    fir = theory.fir_symbol(w, theory.fir_weights(theory.CXX_FIR["Nearest"],
                                                  theory.CXX_FIR["Second"]))
    return [math.sqrt(float(e[0])) for e in theory.plane_wave_errors(m, s, a, fir)]


@pytest.mark.parametrize("modes", [(4, 4, 2), (6, 2, 4)])
def test_bcc_plane_wave_errors_match_the_least_squares_theory(modes):
    # A product of cosines, mirror-symmetric about the outermost sample planes, with an even
    # number of planes (the box is then centrally symmetric and the linear trend vanishes), so
    # the mirror extension is exact and the periodic theory holds in the whole volume.
    dims, cube_edge = (14, 14, 28), 1.0
    widths = np.array([2 * dims[0] - 1, 2 * dims[1] - 1, dims[2] - 1], float)  # doubled units
    w = np.pi * np.array(modes) / widths
    k = w / (cube_edge / 2.0)   # world units: a doubled unit is T/2 along every axis

    def f(xyz):
        return np.prod(np.cos(k * xyz), axis=-1)

    volume = bcc_volume(dims, cube_edge, f(bcc_positions(dims, cube_edge)))
    bounds = volume.GetBounds()
    rng = np.random.default_rng(7)
    xyz = rng.uniform([bounds[0], bounds[2], bounds[4]], [bounds[1], bounds[3], bounds[5]],
                      (30000, 3))
    norm = math.sqrt(float(np.mean(f(xyz) ** 2)))
    measured = {}
    for name in ("quintic-box-spline", "quintic-box-spline-projection",
                 "quintic-box-spline-projection-fir"):
        interpolator = new(name)
        assert interpolator.Initialize(volume)
        measured[name] = math.sqrt(float(np.mean((evaluate(interpolator, xyz) - f(xyz)) ** 2)))
        measured[name] /= norm
    interpolation, projection, fir = bcc_theory(w)
    print("BCC |w| = %.3f: measured %s, theory %.5f %.5f %.5f"
          % (np.linalg.norm(w), measured, interpolation, projection, fir))
    assert measured["quintic-box-spline"] == pytest.approx(interpolation, rel=0.03)
    assert measured["quintic-box-spline-projection"] == pytest.approx(projection, rel=0.03)
    assert measured["quintic-box-spline-projection-fir"] == pytest.approx(fir, rel=0.03)
    ratio = measured["quintic-box-spline-projection"] / measured["quintic-box-spline"]
    assert ratio == pytest.approx(projection / interpolation, rel=0.03)
    assert ratio < 0.7
    assert measured["quintic-box-spline-projection-fir"] < 1.1 * projection


def cc_axis_terms(w):
    """(M^, S, A) of the 1D cubic B-spline at w, A by an alias sum (independent of the closed
    form in the C++ code)."""
    k = 2 * np.pi * np.arange(-60, 61)
    sinc = lambda x: np.sinc(x / np.pi)
    return sinc(w / 2) ** 4, (4 + 2 * np.cos(w)) / 6, float(np.sum(sinc((w + k) / 2) ** 8))


def test_cc_plane_wave_errors_match_the_least_squares_theory():
    # A product of sines vanishing on the faces: odd about them, as the boundary extension.
    n = 20
    w = np.pi * np.array([3, 5, 2]) / (n - 1)

    def f(xyz):
        return np.prod(np.sin(w * xyz), axis=-1)

    k, j, i = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    grid = np.stack([i, j, k], -1).reshape(-1, 3).astype(float)
    volume = cc_volume((n, n, n), f(grid))
    rng = np.random.default_rng(2)
    xyz = rng.uniform(0, n - 1, (30000, 3))
    norm = math.sqrt(float(np.mean(f(xyz) ** 2)))
    measured = {}
    for name in ("cc-cubic-bspline", "cc-cubic-bspline-projection"):
        interpolator = new(name)
        assert interpolator.Initialize(volume)
        measured[name] = math.sqrt(float(np.mean((evaluate(interpolator, xyz) - f(xyz)) ** 2)))
        measured[name] /= norm
    predicted = {}
    for name in measured:
        cross, square = 1.0, 1.0
        for wa in w:
            m, s, a = cc_axis_terms(wa)
            alpha = 1 / s if name == "cc-cubic-bspline" else m / a
            cross *= alpha * m
            square *= alpha ** 2 * a
        predicted[name] = math.sqrt(1 - 2 * cross + square)
    print("CC: measured %s, theory %s" % (measured, predicted))
    for name in measured:
        assert measured[name] == pytest.approx(predicted[name], rel=0.03)
    assert measured["cc-cubic-bspline-projection"] < 0.75 * measured["cc-cubic-bspline"]


@pytest.mark.parametrize("name", NEW_SCHEMES)
def test_gradients_continuity_and_samples(name):
    lattice = "cc" if name.startswith("cc-") else "bcc"
    dims = (24, 24, 24) if lattice == "cc" else (17, 17, 34)
    volume = analytic_volume(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB, lattice, dims)
    interpolator = new(name)
    assert interpolator.Initialize(volume)
    rng = np.random.default_rng(5)
    xyz = rng.uniform(-0.9, 0.9, (200, 3))
    values, gradients = evaluate(interpolator, xyz, gradients=True)
    h = 1e-5
    for axis in range(3):
        step = np.zeros(3)
        step[axis] = h
        difference = (evaluate(interpolator, xyz + step) - evaluate(interpolator, xyz - step)) / (2 * h)
        assert np.max(np.abs(difference - gradients[:, axis])) < 1e-5 * (1 + np.max(np.abs(gradients)))
    # Continuous (C2 kernels): tiny steps make tiny changes everywhere along a line.
    line = np.stack([np.linspace(-0.95, 0.95, 4001), np.full(4001, 0.123), np.full(4001, -0.31)], -1)
    along = evaluate(interpolator, line)
    assert np.max(np.abs(np.diff(along))) < 2 * 1.9 / 4000 * np.max(np.abs(gradients)) + 1e-12
    # Not interpolating: the Marschner-Lobb samples (not band-limited) are not returned.
    scalars = numpy_support.vtk_to_numpy(volume.GetPointData().GetScalars())
    ids = np.arange(0, volume.GetNumberOfPoints(), 37)
    at_samples = evaluate(interpolator, np.array([volume.GetPoint(int(p)) for p in ids]))
    assert np.max(np.abs(at_samples - scalars[ids])) > 1e-3


@pytest.mark.parametrize("name", NEW_SCHEMES)
def test_out_of_domain_policies_and_nan(name):
    lattice = "cc" if name.startswith("cc-") else "bcc"
    dims = (10, 10, 10) if lattice == "cc" else (7, 7, 14)
    volume = analytic_volume(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB, lattice, dims)
    interpolator = new(name)
    assert interpolator.Initialize(volume)
    bounds = volume.GetBounds()
    inside = (0.5 * (bounds[0] + bounds[1]), 0.3, bounds[5])
    outside = (inside[0], inside[1], bounds[5] + 0.4)
    interpolator.SetOutOfDomainPolicyToClamp()
    values, gradients = evaluate(interpolator, np.array([inside, outside]), gradients=True)
    assert values[1] == pytest.approx(values[0], abs=1e-12)
    assert gradients[1][2] == 0.0 and gradients[1][0] == pytest.approx(gradients[0][0], abs=1e-9)
    interpolator.SetOutOfDomainPolicyToConstant()
    interpolator.SetOutOfDomainValue(-7.0)
    assert interpolator.Evaluate(outside) == -7.0
    assert interpolator.Evaluate(inside) == pytest.approx(values[0], abs=1e-12)
    interpolator.SetOutOfDomainPolicyToNaN()
    assert math.isnan(interpolator.Evaluate(outside))
    assert math.isfinite(interpolator.Evaluate(inside))
    # One non-finite sample: every coefficient depends on it (documented global effect).
    volume.GetPointData().GetScalars().SetTuple1(volume.GetNumberOfPoints() // 2, float("nan"))
    volume.Modified()
    interpolator.SetOutOfDomainPolicyToClamp()
    assert interpolator.Initialize(volume)
    far = (bounds[0], bounds[2], bounds[4])
    assert math.isnan(interpolator.Evaluate(far)) and math.isnan(interpolator.Evaluate(inside))


def test_switching_prefilters_and_thin_volumes():
    volume = analytic_volume(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB, "bcc", (9, 9, 18))
    box = vtkbcc.vtkBCCQuinticBoxSplineInterpolator()
    assert box.Initialize(volume)
    p = (0.1, -0.2, 0.3)
    interpolating = box.Evaluate(p)
    box.SetPrefilterToOrthogonalProjection()
    projected = box.Evaluate(p)
    box.SetPrefilterToOrthogonalProjectionFIR()
    fir = box.Evaluate(p)
    assert abs(projected - interpolating) > 1e-6 and abs(fir - interpolating) > 1e-6
    box.SetPrefilterToInterpolating()
    assert box.Evaluate(p) == pytest.approx(interpolating, abs=1e-12)
    cc_volume_ = analytic_volume(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB, "cc", (12, 12, 12))
    cc = vtkbcc.vtkBCCCartesianInterpolator()
    cc.SetInterpolationModeToCubicBSpline()
    assert cc.Initialize(cc_volume_)
    before = cc.Evaluate(p)
    cc.SetPrefilterToOrthogonalProjection()
    assert abs(cc.Evaluate(p) - before) > 1e-6
    # The BCC projections need two samples along each axis; they say so.
    thin = analytic_volume(vtkbcc.vtkBCCAnalyticField.LINEAR, "bcc", (1, 6, 12))
    for name in NEW_SCHEMES[:2]:
        interpolator = new(name)
        interpolator.GlobalWarningDisplayOff()
        assert not interpolator.Initialize(thin)
        interpolator.GlobalWarningDisplayOn()
        assert math.isnan(interpolator.Evaluate(0.0, 0.0, 0.0))
