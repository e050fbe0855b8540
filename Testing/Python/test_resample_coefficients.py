"""The cubic B-spline CC -> BCC resampling's coefficients (vtkBCCResampleFromCartesian).

The coefficients are prefiltered in place in float unless the output is double or the input
is of a type float does not hold exactly (ComputeCoefficientType; CoefficientScalarType
chooses). Checked here: the double path
equals an independent reference (the interpolation condition solved directly per axis, then
the tensor-product cubic B-spline evaluated at every BCC sample position); the float path
gives the double path's values within float precision for every input type it is used for,
with several components and for an input array in a non-standard (SoA) layout; integer
outputs are the double values rounded wherever the rounding is not a near tie; the
resampled values are point values of the CC cubic B-spline that vtkBCCCartesianInterpolator
("cc-cubic-bspline") reconstructs, next to the faces too, and exact on linear fields at every
site.
"""
import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import VTK_DOUBLE, VTK_FLOAT, VTK_INT, VTK_SHORT, VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkbcc
from vtk_arrays import named_array
from vtkbcc import io as bccio

DIMS = (17, 14, 12)  # x, y, z
ORIGIN = (-1.0, 0.5, 2.0)
SPACING = (0.3, 0.25, 0.4)


def field(components=1):
    """Values 0..250 of a smooth field with detail at every scale, (z, y, x, c)."""
    z, y, x = np.meshgrid(*[np.arange(n, dtype=float) for n in DIMS[::-1]], indexing="ij")
    f = [125.0 + 60.0 * np.sin(0.9 * x + c) * np.cos(0.7 * y) + 60.0 * np.cos(1.3 * z - 0.5 * x)
         for c in range(components)]
    return np.rint(np.stack(f, axis=-1))


def image(values, dtype, soa=False):
    """A vtkImageData of values (z, y, x, c) as dtype, AoS or SoA."""
    data = vtkImageData()
    data.SetDimensions(DIMS)
    data.SetOrigin(ORIGIN)
    data.SetSpacing(SPACING)
    nc = values.shape[-1]
    flat = np.ascontiguousarray(values.reshape(-1, nc).astype(dtype))
    data.GetPointData().SetScalars(named_array(flat, soa))
    return data


def resample(data, output_type=None):
    r = vtkbcc.vtkBCCResampleFromCartesian()
    r.SetMethodToCubicBSpline()
    if output_type == "double":
        r.SetOutputScalarTypeToDouble()
    elif output_type == "float":
        r.SetOutputScalarTypeToFloat()
    r.SetInputData(data)
    r.Update()
    out = r.GetOutput()
    values = vtk_to_numpy(out.GetPointData().GetScalars()).astype(np.float64)
    return out, values.reshape(out.GetNumberOfPoints(), -1)


def reference(values, points):
    """The interpolating cubic B-spline with point-symmetric boundaries, by a direct solve.

    Per axis the interpolation condition s[i] = (c[i-1] + 4 c[i] + c[i+1]) / 6 with the
    point-symmetric extension c[-1] = 2 c[0] - c[1], c[n] = 2 c[n-1] - c[n-2] (so c = s at
    both ends) is a tridiagonal system, solved with numpy.linalg (not the sweep the filter
    uses); the spline is then evaluated on the coefficients extended the same way
    (numpy.pad's odd reflection)."""
    coefficients = values
    for axis, n in zip((2, 1, 0), DIMS):  # array axes (z, y, x) <- x, y, z
        a = np.zeros((n, n))
        a[0, 0] = a[n - 1, n - 1] = 1.0
        for i in range(1, n - 1):
            a[i, i - 1:i + 2] = (1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0)
        coefficients = np.moveaxis(
            np.tensordot(np.linalg.inv(a), np.moveaxis(coefficients, axis, 0), axes=1), 0, axis)
    extended = np.pad(coefficients, [(1, 2), (1, 2), (1, 2), (0, 0)], mode="reflect",
                      reflect_type="odd")
    result = np.zeros((len(points), values.shape[-1]))
    u = (points - np.array(ORIGIN)) / np.array(SPACING)  # continuous indices (x, y, z)
    u = np.clip(u, 0.0, np.array(DIMS) - 1.0)
    i0 = np.floor(u).astype(int)
    t = u - i0
    weights, indices = [], []
    for a in range(3):
        s, ta = 1.0 - t[:, a], t[:, a]
        weights.append(np.stack([s ** 3 / 6, (4 - 6 * ta ** 2 + 3 * ta ** 3) / 6,
                                 (1 + 3 * ta + 3 * ta ** 2 - 3 * ta ** 3) / 6, ta ** 3 / 6],
                                axis=1))
        indices.append(i0[:, a, None] + np.arange(4)[None, :])  # taps i0-1 .. i0+2, padded by 1
    for p in range(4):
        for q in range(4):
            for r in range(4):
                w = weights[0][:, p] * weights[1][:, q] * weights[2][:, r]
                result += w[:, None] * extended[indices[2][:, r], indices[1][:, q],
                                                indices[0][:, p]]
    return result


def positions(bcc):
    return np.array([bcc.GetPoint(i) for i in range(bcc.GetNumberOfPoints())])


def test_coefficient_type():
    r = vtkbcc.vtkBCCResampleFromCartesian()
    assert r.ComputeCoefficientType(VTK_UNSIGNED_CHAR) == VTK_FLOAT
    assert r.ComputeCoefficientType(VTK_SHORT) == VTK_FLOAT
    assert r.ComputeCoefficientType(VTK_FLOAT) == VTK_FLOAT
    assert r.ComputeCoefficientType(VTK_INT) == VTK_DOUBLE  # float does not hold every int32
    assert r.ComputeCoefficientType(VTK_DOUBLE) == VTK_DOUBLE
    r.SetOutputScalarTypeToFloat()
    assert r.ComputeCoefficientType(VTK_UNSIGNED_CHAR) == VTK_FLOAT
    assert r.ComputeCoefficientType(VTK_DOUBLE) == VTK_DOUBLE
    r.SetOutputScalarTypeToDouble()  # a double output: double throughout
    assert r.ComputeCoefficientType(VTK_UNSIGNED_CHAR) == VTK_DOUBLE
    r.SetCoefficientScalarTypeToFloat()  # unless chosen
    assert r.ComputeCoefficientType(VTK_DOUBLE) == VTK_FLOAT
    r.SetCoefficientScalarTypeToDouble()
    assert r.ComputeCoefficientType(VTK_UNSIGNED_CHAR) == VTK_DOUBLE


def test_chosen_coefficient_type():
    """Float coefficients with a double output give the float output's values unrounded;
    double coefficients with a float output give the double output's values in float; a
    type that is neither is refused with the reason."""
    data = image(field(1), "uint8")

    def run(output, coefficients):
        r = vtkbcc.vtkBCCResampleFromCartesian()
        r.SetMethodToCubicBSpline()
        r.SetOutputScalarType(output)
        r.SetCoefficientScalarType(coefficients)
        r.SetInputData(data)
        r.Update()
        return vtk_to_numpy(r.GetOutput().GetPointData().GetScalars()).astype(np.float64)
    np.testing.assert_array_equal(np.float32(run(VTK_DOUBLE, VTK_FLOAT)), run(VTK_FLOAT, -1))
    np.testing.assert_array_equal(run(VTK_FLOAT, VTK_DOUBLE), np.float32(run(VTK_DOUBLE, -1)))
    r = vtkbcc.vtkBCCResampleFromCartesian()
    r.SetMethodToCubicBSpline()
    r.SetCoefficientScalarType(VTK_INT)
    r.SetInputData(data)
    with bccio.capture_vtk_errors(r) as errors:
        assert not r.GetExecutive().Update()
    assert any("CoefficientScalarType must be VTK_FLOAT, VTK_DOUBLE or -1" in e
               for e in errors), errors


@pytest.mark.parametrize("components", [1, 2])
def test_double_path_equals_a_direct_solve(components):
    values = field(components)
    bcc, result = resample(image(values, np.float64))
    expected = reference(values, positions(bcc))
    assert np.abs(result - expected).max() <= 1e-10 * np.abs(values).max()


@pytest.mark.parametrize("dtype", ["uint8", "int16", "float32"])
@pytest.mark.parametrize("components", [1, 2])
@pytest.mark.parametrize("soa", [False, True])
def test_float_coefficients_within_float_precision(dtype, components, soa):
    """Float output (float coefficients) against double output (double coefficients, the
    double path): within a few float roundings of the coefficients' size."""
    values = field(components)
    if dtype == "int16":
        values = 100.0 * values - 12000.0  # the int16 range
    data = image(values, dtype, soa)
    _, single = resample(data, "float")
    _, double = resample(data, "double")
    bound = 8 * np.finfo(np.float32).eps * np.abs(values).max()
    difference = np.abs(single - double).max()
    assert difference <= bound, (difference, bound)
    # The SoA input gives what the same values in the standard layout give.
    if soa:
        _, aos = resample(image(values, dtype), "float")
        np.testing.assert_array_equal(single, aos)


@pytest.mark.parametrize("dtype", ["uint8", "int16"])
def test_integer_output_is_the_double_result_rounded(dtype):
    values = field(2)
    if dtype == "int16":
        values = 100.0 * values - 12000.0
    info = np.iinfo(dtype)
    data = image(values, dtype)
    _, typed = resample(data)
    _, double = resample(data, "double")
    rounded = np.clip(np.rint(double), info.min, info.max)
    tie = np.abs(np.abs(double - np.floor(double)) - 0.5) < 1e-3
    assert (typed == rounded)[~tie].all()
    assert (np.abs(typed - rounded) <= 1)[tie].all()


def test_same_spline_as_the_cc_cubic_bspline_interpolator():
    """At every BCC site, the faces' neighbourhood included, the resampled value is the
    value of vtkBCCCartesianInterpolator's cubic B-spline (bccReconstructionCartesian.h, an
    independent implementation: Thomas sweep, point-symmetric coefficient lookup) on the
    same CC volume, so a benchmark's BCC volume samples its CC reference field."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints
    from vtkbcc.vtkBCCFilters import vtkBCCInterpolatorFactory

    data = image(field(1), "float64")
    bcc, values = resample(data, "double")
    interpolator = vtkBCCInterpolatorFactory.NewByName("cc-cubic-bspline")
    assert interpolator.Initialize(data)
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for x in positions(bcc):
        points.InsertNextPoint(x)
    expected = vtkDoubleArray()
    interpolator.EvaluatePoints(points, expected)
    expected = vtk_to_numpy(expected)
    np.testing.assert_allclose(values[:, 0], expected, rtol=0, atol=1e-9 * 250)


def test_linear_fields_exact_at_every_site():
    """The point-symmetric boundary keeps linear signals linear: a linear field is
    reproduced at every BCC site, including those within the kernel's reach of a face
    (a mirror boundary bends it there)."""
    z, y, x = np.meshgrid(*[np.arange(n, dtype=float) for n in DIMS[::-1]], indexing="ij")
    linear = (3.0 + 2.0 * x - 1.5 * y + 0.75 * z)[..., None]
    bcc, values = resample(image(linear, "float64"), "double")
    u = (positions(bcc) - np.array(ORIGIN)) / np.array(SPACING)
    np.testing.assert_allclose(values[:, 0], 3.0 + 2.0 * u[:, 0] - 1.5 * u[:, 1] + 0.75 * u[:, 2],
                               rtol=0, atol=1e-10)
