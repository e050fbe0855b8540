"""The data keeps its type (issue 18, "Keep the data's type").

Resampling between the lattices keeps the input's scalar type by default
(vtkBCCResampler's OutputScalarType -1: integer types rounded to nearest and
clamped, float stays float, double stays double), in the filters and in the
command line's ``convert``; the rounding error of an integer output stays far
below the error of the resampling itself.
"""
import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkbcc
from vtkbcc import io as bccio

TYPES = ("uint8", "int16", "float32", "float64")
VTK_NAMES = {"uint8": "unsigned char", "int16": "short", "float32": "float", "float64": "double"}


def cartesian(dtype, dims=(13, 11, 9)):
    """Integer values 0..200 of a smooth field on a Cartesian grid, stored as dtype."""
    z, y, x = np.meshgrid(*[np.arange(n, dtype=float) for n in dims[::-1]], indexing="ij")
    f = np.rint(100.0 + 100.0 * np.sin(0.4 * x) * np.cos(0.3 * y) * np.cos(0.2 * z))
    image = vtkImageData()
    image.SetDimensions(dims)
    array = numpy_to_vtk(f.ravel().astype(dtype), deep=True)
    array.SetName("f")
    image.GetPointData().SetScalars(array)
    return image


def scalars(image):
    return vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.float64)


def resample(cls, data, configure=None):
    resampler = cls()
    if configure:
        configure(resampler)
    resampler.SetInputData(data)
    resampler.Update()
    return resampler.GetOutput()


@pytest.mark.parametrize("dtype", TYPES)
@pytest.mark.parametrize("method", [0, 1])
def test_resampling_keeps_the_input_type(dtype, method):
    image = cartesian(dtype)
    bcc = resample(vtkbcc.vtkBCCResampleFromCartesian, image, lambda r: r.SetMethod(method))
    assert bcc.GetPointData().GetScalars().GetDataTypeAsString() == VTK_NAMES[dtype]
    back = resample(vtkbcc.vtkBCCResampleToCartesian, bcc)
    assert back.GetPointData().GetScalars().GetDataTypeAsString() == VTK_NAMES[dtype]
    # The typed output is the double resampling rounded (integers) or converted.
    exact = resample(vtkbcc.vtkBCCResampleFromCartesian, image,
                     lambda r: (r.SetMethod(method), r.SetOutputScalarTypeToDouble()))
    expected = scalars(exact)
    if dtype.startswith("float"):
        tolerance = 1e-5 * np.abs(expected).max() if dtype == "float32" else 0.0
    else:
        info = np.iinfo(dtype)
        expected = np.clip(np.rint(expected), info.min, info.max)
        tolerance = 0.0
    np.testing.assert_allclose(scalars(bcc), expected, rtol=0, atol=tolerance)


def test_float_and_double_choices_remain():
    image = cartesian("uint8")
    for choose, name in ((lambda r: r.SetOutputScalarTypeToFloat(), "float"),
                         (lambda r: r.SetOutputScalarTypeToDouble(), "double")):
        bcc = resample(vtkbcc.vtkBCCResampleFromCartesian, image, choose)
        assert bcc.GetPointData().GetScalars().GetDataTypeAsString() == name
        back = resample(vtkbcc.vtkBCCResampleToCartesian, bcc, choose)
        assert back.GetPointData().GetScalars().GetDataTypeAsString() == name


def test_quantisation_error_below_resampling_error(data_dir):
    """On the 8-bit fuel: rounding to uint8 costs at most half a level (clamping
    aside) and an RMS of at most 1/sqrt(12) of a level, well below the difference
    between two resampling methods (trilinear, cubic B-spline) and below the
    round-trip error CC -> BCC -> CC, the measures of the resampling error."""
    fuel = bccio.read(data_dir / "fuel_64x64x64_uint8.nhdr")
    original = scalars(fuel)
    as_double = {}
    for method in (0, 1):
        typed = resample(vtkbcc.vtkBCCResampleFromCartesian, fuel, lambda r: r.SetMethod(method))
        exact = resample(vtkbcc.vtkBCCResampleFromCartesian, fuel,
                         lambda r: (r.SetMethod(method), r.SetOutputScalarTypeToDouble()))
        rounded, as_double[method] = scalars(typed), scalars(exact)
        inside = (as_double[method] >= 0) & (as_double[method] <= 255)
        assert np.abs(rounded - as_double[method])[inside].max() <= 0.5
        quantisation = np.sqrt(np.mean((rounded - as_double[method]) ** 2))
        assert quantisation <= 1 / np.sqrt(12) + 0.01
        back = resample(vtkbcc.vtkBCCResampleToCartesian, exact,
                        lambda r: r.SetOutputScalarTypeToDouble())
        round_trip = np.sqrt(np.mean((scalars(back) - original) ** 2))
        assert quantisation < 0.5 * round_trip, (quantisation, round_trip)
    between_methods = np.sqrt(np.mean((as_double[0] - as_double[1]) ** 2))
    assert quantisation < 0.5 * between_methods


def test_convert_keeps_the_type(tmp_path, cli, data_dir):
    source = data_dir / "fuel_64x64x64_uint8.nhdr"
    for extra, name in (((), "unsigned char"), (("--type", "same"), "unsigned char"),
                        (("--type", "float"), "float"), (("--type", "double"), "double")):
        out = tmp_path / ("fuel_%s.vti" % (extra[-1] if extra else "default"))
        status, _, err = cli("convert", source, out, "-q", *extra)
        assert status == 0, err
        data = bccio.read(out)
        assert data.GetPointData().GetScalars().GetDataTypeAsString() == name
        back = tmp_path / ("back_%s.vti" % (extra[-1] if extra else "default"))
        status, _, err = cli("convert", out, back, "-q")
        assert status == 0, err
        assert bccio.read(back).GetPointData().GetScalars().GetDataTypeAsString() == name


# -- interpolators read every input type ---------------------------------------
Factory = vtkbcc.vtkBCCInterpolatorFactory


def integer_volume(lattice, dtype, components=1):
    """Integer values 0..200 of a smooth field on a small BCC (lattice 0) or
    Cartesian (1) volume, stored as dtype; with two components the field is
    component 1 (component 0 holds other values)."""
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetBounds(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    source.SetDimensions(*((9, 9, 18) if lattice == 0 else (11, 11, 11)))
    source.SetLattice(lattice)
    source.SetOutputScalarTypeToDouble()
    source.Update()
    volume = vtkImageData()
    volume.ShallowCopy(source.GetOutputDataObject(0))
    field = np.rint(100.0 + 100.0 * (scalars(volume) - 0.5))
    field = np.clip(field, 0, 200)
    values = field if components == 1 else np.stack([200 - field, field], axis=1)
    array = numpy_to_vtk(np.ascontiguousarray(values.astype(dtype)), deep=True)
    array.SetName("f")
    volume.GetPointData().SetScalars(array)
    return volume


def evaluate(scheme, volume, points, component=0):
    interpolator = Factory.NewByName(Factory.GetSchemeName(scheme))
    interpolator.SetComponent(component)
    assert interpolator.Initialize(volume)
    values = np.empty(len(points))
    gradients = np.empty(3 * len(points))
    interpolator.EvaluateBatch(len(points), points.ravel(), values, gradients)
    return values, gradients


@pytest.mark.parametrize("scheme", range(Factory.GetNumberOfSchemes()))
def test_interpolators_agree_across_input_types(scheme):
    """uint8, int16, float and double volumes holding the same integers, and a
    two-component uint8 volume, give bit-identical values and gradients."""
    lattice = 0 if Factory.IsBCCScheme(scheme) else 1
    rng = np.random.default_rng(scheme)
    points = rng.uniform(-1.2, 1.2, size=(300, 3))  # some beyond the volume (CLAMP)
    reference = evaluate(scheme, integer_volume(lattice, "float64"), points)
    assert np.isfinite(reference[0]).all()
    for dtype in ("uint8", "int16", "float32"):
        result = evaluate(scheme, integer_volume(lattice, dtype), points)
        np.testing.assert_array_equal(result[0], reference[0], err_msg=dtype)
        np.testing.assert_array_equal(result[1], reference[1], err_msg=dtype)
    result = evaluate(scheme, integer_volume(lattice, "uint8", components=2), points, component=1)
    np.testing.assert_array_equal(result[0], reference[0], err_msg="uint8, component 1")
