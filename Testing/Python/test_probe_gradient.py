"""Smoke tests from Python: the interpolator factory, the Cartesian schemes,
vtkBCCProbeFilter and vtkBCCGradientFilter on an analytic BCC volume."""
import math

import vtk

import vtkbcc


def _linear_source(lattice_bcc=True):
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetFieldType(4)  # LINEAR
    source.GetField().SetLinearCoefficients(0.5, -1.0, 2.0, 0.25)
    source.SetDimensions(9, 9, 18) if lattice_bcc else source.SetDimensions(9, 9, 9)
    if not lattice_bcc:
        source.SetLatticeToCartesian()
    source.SetOutputScalarTypeToDouble()
    source.Update()
    return source


def test_factory_names():
    factory = vtkbcc.vtkBCCInterpolatorFactory
    assert factory.GetNumberOfSchemes() == factory.NUMBER_OF_SCHEMES == 18
    for scheme in range(factory.GetNumberOfSchemes()):
        name = factory.GetSchemeName(scheme)
        assert factory.GetSchemeFromName(name) == scheme
        assert factory.IsBCCScheme(scheme) == (not name.startswith("cc-"))
    for name in ("cc-trilinear", "cc-cubic-bspline", "cc-catmull-rom", "barycentric"):
        interpolator = factory.NewByName(name)
        assert interpolator is not None and interpolator.GetSchemeName() == name


def test_cartesian_interpolator_linear_precision():
    volume = _linear_source(lattice_bcc=False).GetOutput()
    for method in (0, 1):  # trilinear, cubic B-spline: exact up to the border
        interpolator = vtkbcc.vtkBCCCartesianInterpolator()
        interpolator.SetInterpolationMode(method)
        assert interpolator.Initialize(volume)
        for x in ((0.1, -0.3, 0.7), (-1.0, 1.0, -1.0), (0.93, 0.0, -0.41)):
            expected = 0.5 * x[0] - 1.0 * x[1] + 2.0 * x[2] + 0.25
            assert abs(interpolator.Evaluate(x) - expected) < 1e-9


def test_probe_and_gradient():
    source = _linear_source()
    line = vtk.vtkLineSource()
    line.SetPoint1(-1.5, -0.2, 0.1)
    line.SetPoint2(0.8, 0.3, -0.4)
    line.SetResolution(50)
    probe = vtkbcc.vtkBCCProbeFilter()
    probe.SetInputConnection(line.GetOutputPort())
    probe.SetSourceConnection(source.GetOutputPort())
    probe.SetScheme(vtkbcc.vtkBCCInterpolatorFactory.BARYCENTRIC)
    probe.ComputeGradientsOn()
    probe.Update()
    out = probe.GetOutput()
    mask = out.GetPointData().GetArray("vtkValidPointMask")
    values = out.GetPointData().GetScalars()
    assert out.GetNumberOfPoints() == 51 and mask is not None and values is not None
    inside = 0
    for i in range(out.GetNumberOfPoints()):
        x = out.GetPoint(i)
        if mask.GetComponent(i, 0) and all(abs(c) < 0.8 for c in x):
            inside += 1
            assert abs(values.GetValue(i) - (0.5 * x[0] - x[1] + 2 * x[2] + 0.25)) < 1e-6
    assert 0 < inside < 51
    assert mask.GetComponent(0, 0) == 0  # x = -1.5 is outside the volume

    gradient = vtkbcc.vtkBCCGradientFilter()
    gradient.SetInputConnection(source.GetOutputPort())
    gradient.SetMethodToCentralDifferences3()
    gradient.Update()
    result = gradient.GetOutput()
    assert vtkbcc.is_bcc(result)
    g = result.GetPointData().GetArray("Gradient")
    m = result.GetPointData().GetArray("GradientMagnitude")
    for i in range(0, result.GetNumberOfPoints(), 97):
        gx, gy, gz = g.GetTuple3(i)
        assert abs(gx - 0.5) < 1e-6 and abs(gy + 1.0) < 1e-6 and abs(gz - 2.0) < 1e-6
        assert abs(m.GetValue(i) - math.sqrt(5.25)) < 1e-6
