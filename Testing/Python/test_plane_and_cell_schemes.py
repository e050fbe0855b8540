"""Smoke test of the nearest-sample, plane-stack and cell schemes (Mattausch 2003,
3.1-3.4: vtkBCCImageInterpolator's modes NEAREST to TRILINEAR_6) from Python: each
scheme initializes on a BCC volume, reproduces the samples,
reproduces linear fields where it promises linear precision, gives gradients
through EvaluatePoints, honours the out-of-domain policy, refuses Cartesian
volumes and bad properties, and breaks view-direction ties deterministically."""
import math

import pytest
import vtkbcc
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints

Image = vtkbcc.vtkBCCImageInterpolator

SCHEMES = [
    ("nearest", Image.NEAREST, False),
    ("bilinear", Image.BILINEAR, False),
    ("simplified-trilinear", Image.SIMPLIFIED_TRILINEAR, False),
    ("bilinear-spatial", Image.BILINEAR_SPATIAL, True),
    ("barycentric", Image.BARYCENTRIC, True),
    ("trilinear-2", Image.TRILINEAR_2, True),
    ("trilinear-6", Image.TRILINEAR_6, True),
]


def make(mode):
    scheme = Image()
    scheme.SetInterpolationMode(mode)
    return scheme


def linear_volume(lattice=0):
    source = vtkbcc.vtkBCCAnalyticSource()
    source.GetField().SetFieldTypeToLinear()
    source.GetField().SetLinearCoefficients(0.5, -1.0, 2.0, 0.25)
    source.SetBounds(-2.0, 0.0, -1.5, 0.5, -1.0, 1.0)
    source.SetDimensions(8, 8, 16)
    source.SetLattice(lattice)
    source.SetOutputScalarTypeToDouble()
    source.Update()
    return source.GetOutputDataObject(0)


def linear(x, y, z):
    return 0.5 * x - 1.0 * y + 2.0 * z + 0.25


@pytest.mark.parametrize("name,mode,is_linear", SCHEMES)
def test_scheme(name, mode, is_linear):
    image = linear_volume()
    scheme = make(mode)
    assert scheme.GetSchemeName() == name
    assert scheme.GetIsInterpolating()
    assert scheme.GetHasLinearPrecision() == is_linear
    assert scheme.Initialize(image)

    # The samples are reproduced.
    scalars = image.GetPointData().GetScalars()
    for point_id in range(0, image.GetNumberOfPoints(), 37):
        x = image.GetPoint(point_id)
        assert scheme.Evaluate(x) == pytest.approx(scalars.GetTuple1(point_id), abs=1e-12)

    # Batch evaluation with gradients, well inside the volume.
    points = vtkPoints()
    for i in range(200):
        t = i / 199.0
        points.InsertNextPoint(-1.5 + t, -1.0 + 0.9 * t, -0.5 + 0.8 * (1.0 - t))
    values = vtkDoubleArray()
    gradients = vtkDoubleArray()
    scheme.EvaluatePoints(points, values, gradients)
    assert values.GetNumberOfTuples() == 200 and gradients.GetNumberOfComponents() == 3
    for i in range(200):
        value = values.GetValue(i)
        assert math.isfinite(value)
        if is_linear:
            assert value == pytest.approx(linear(*points.GetPoint(i)), rel=1e-6, abs=1e-9)
            assert gradients.GetTuple3(i) == pytest.approx((0.5, -1.0, 2.0), abs=1e-6)

    # Out-of-domain policies.
    far = (30.0, -20.0, 40.0)
    scheme.SetOutOfDomainPolicyToConstant()
    scheme.SetOutOfDomainValue(7.5)
    assert scheme.Evaluate(far) == 7.5
    scheme.SetOutOfDomainPolicyToNaN()
    assert math.isnan(scheme.Evaluate(far))
    assert scheme.GetSupportRadius() > 0.0


@pytest.mark.parametrize("name,mode,is_linear", SCHEMES)
def test_refuses_cartesian(name, mode, is_linear):
    scheme = make(mode)
    scheme.GlobalWarningDisplayOff()
    assert not scheme.Initialize(linear_volume(lattice=1))
    assert not scheme.IsInitialized()


def test_view_ties_and_properties():
    bilinear = make(Image.BILINEAR)
    bilinear.SetViewDirection(1.0, 1.0, 0.0)
    assert bilinear.GetPlaneStackAxis() == 0
    bilinear.SetViewDirection(0.0, 1.0, -1.0)
    assert bilinear.GetPlaneStackAxis() == 1
    simplified = make(Image.SIMPLIFIED_TRILINEAR)
    simplified.SetViewDirection(-0.3, 0.2, -1.0)
    assert simplified.GetPlaneStackAxis() == 2
    assert simplified.GetShearDirections() == (1, -1)
    trilinear = make(Image.TRILINEAR_6)
    trilinear.GlobalWarningDisplayOff()
    trilinear.SetInterpolationMode(Image.NUMBER_OF_INTERPOLATION_MODES)
    assert trilinear.GetInterpolationMode() == Image.TRILINEAR_6
    trilinear.SetInterpolationMode(Image.TRILINEAR_2)
    assert trilinear.GetSchemeName() == "trilinear-2"
