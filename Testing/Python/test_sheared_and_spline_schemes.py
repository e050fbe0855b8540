"""Smoke tests of the sheared-cell and spline BCC reconstruction schemes from Python:
sheared trilinear (thesis 3.5), alternating sheared trilinear (3.6; the modes
SHEARED_TRILINEAR and ALTERNATING_SHEARED_TRILINEAR of vtkBCCImageInterpolator), the
cosine-weighted B-spline (Csebfalvi 2013) and the quintic box spline
(Entezari et al. 2008) with each prefilter."""
import math

import pytest
import vtk
import vtkbcc


def make_volume(field_type, dims=(16, 16, 32), bounds=(-1, 1, -1, 1, -1, 1)):
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetLatticeToBCC()
    source.SetFieldType(field_type)
    source.SetBounds(*bounds)
    source.SetDimensions(*dims)
    source.SetOutputScalarTypeToDouble()
    source.Update()
    return source.GetOutput()


def make_image_interpolator(mode):
    interp = vtkbcc.vtkBCCImageInterpolator()
    interp.SetInterpolationMode(mode)
    return interp


def make(name):
    if name == "sheared-trilinear":
        return make_image_interpolator(vtkbcc.vtkBCCImageInterpolator.SHEARED_TRILINEAR)
    if name == "alternating-sheared-trilinear":
        return make_image_interpolator(
            vtkbcc.vtkBCCImageInterpolator.ALTERNATING_SHEARED_TRILINEAR)
    if name == "cosine-bspline":
        return vtkbcc.vtkBCCCosineBSplineInterpolator()
    box = vtkbcc.vtkBCCQuinticBoxSplineInterpolator()
    if name.endswith("none"):
        box.SetPrefilterToNone()
    elif name.endswith("quasi-interpolation"):
        box.SetPrefilterToQuasiInterpolation()
    return box


SCHEMES = ["sheared-trilinear", "alternating-sheared-trilinear", "cosine-bspline",
           "quintic-box-spline/none",
           "quintic-box-spline/quasi-interpolation", "quintic-box-spline/interpolating"]


@pytest.mark.parametrize("name", SCHEMES)
def test_properties_and_linear_precision(name):
    interp = make(name)
    assert interp.GetSchemeName() == name.split("/")[0]
    assert interp.GetHasLinearPrecision()
    assert interp.GetIsInterpolating() == (not name.startswith("quintic")
                                           or name.endswith("/interpolating"))
    assert interp.GetSupportRadius() > 0
    volume = make_volume(vtkbcc.vtkBCCAnalyticField.LINEAR)
    assert interp.Initialize(volume)
    field = vtkbcc.vtkBCCAnalyticField()
    field.SetFieldTypeToLinear()
    points = vtk.vtkPoints()
    for x in (-0.3, 0.0, 0.21):
        for y in (-0.1, 0.37):
            for z in (-0.25, 0.0, 0.3):
                points.InsertNextPoint(x, y, z)
    values, gradients = vtk.vtkDoubleArray(), vtk.vtkDoubleArray()
    interp.EvaluatePoints(points, values, gradients)
    for i in range(points.GetNumberOfPoints()):
        p = points.GetPoint(i)
        assert values.GetValue(i) == pytest.approx(field.Evaluate(p), rel=1e-6, abs=1e-9)
        g = [0.0, 0.0, 0.0]
        field.EvaluateGradient(p, g)
        assert gradients.GetTuple3(i) == pytest.approx(tuple(g), rel=1e-6, abs=1e-9)


@pytest.mark.parametrize("name", SCHEMES)
def test_out_of_domain_and_bad_input(name):
    interp = make(name)
    assert math.isnan(interp.Evaluate(0.0, 0.0, 0.0))  # not initialized
    cartesian = vtk.vtkImageData()
    cartesian.SetDimensions(3, 3, 3)
    cartesian.AllocateScalars(vtk.VTK_DOUBLE, 1)
    interp.GlobalWarningDisplayOff()
    assert not interp.Initialize(cartesian)
    interp.GlobalWarningDisplayOn()
    assert interp.Initialize(make_volume(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB))
    interp.SetOutOfDomainPolicyToNaN()
    assert math.isnan(interp.Evaluate(3.0, 0.0, 0.0))
    assert math.isfinite(interp.Evaluate(0.1, 0.2, -0.1))
    interp.SetOutOfDomainPolicyToConstant()
    interp.SetOutOfDomainValue(4.0)
    assert interp.Evaluate(3.0, 3.0, 3.0) == pytest.approx(4.0)


def test_view_dependence_and_prefilter():
    sheared = make("sheared-trilinear")
    assert sheared.GetIsViewDependent()
    sheared.SetViewDirection(0.0, 1.0, 1.0)  # tie between y and z: y
    assert sheared.GetPlaneStackAxis() == 1
    assert not make("alternating-sheared-trilinear").GetIsViewDependent()
    box = vtkbcc.vtkBCCQuinticBoxSplineInterpolator()
    assert box.GetPrefilter() == box.INTERPOLATING and box.GetIsInterpolating()
    box.SetPrefilterToQuasiInterpolation()
    assert box.Initialize(make_volume(vtkbcc.vtkBCCAnalyticField.QUADRATIC, (24, 24, 48)))
    field = vtkbcc.vtkBCCAnalyticField()
    field.SetFieldTypeToQuadratic()
    p = (0.13, -0.22, 0.05)
    assert box.Evaluate(p) == pytest.approx(field.Evaluate(p), abs=1e-9)
    box.SetPrefilterToNone()
    assert box.GetPrefilterAsString() == "None"
    assert abs(box.Evaluate(p) - field.Evaluate(p)) > 1e-5


def test_interpolating_prefilter_reproduces_the_samples():
    box = vtkbcc.vtkBCCQuinticBoxSplineInterpolator()  # INTERPOLATING by default
    assert box.GetPrefilterAsString() == "Interpolating" and math.isinf(box.GetSupportRadius())
    volume = make_volume(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB)
    assert box.Initialize(volume)
    scalars = volume.GetPointData().GetScalars()
    for point_id in range(0, volume.GetNumberOfPoints(), 97):
        # The solve runs in float: single-precision rounding of the coefficients.
        assert box.Evaluate(volume.GetPoint(point_id)) == pytest.approx(
            scalars.GetTuple1(point_id), abs=2e-7)


def test_cosine_bspline_properties_and_factory():
    interp = vtkbcc.vtkBCCCosineBSplineInterpolator()
    assert not interp.GetIsViewDependent()
    assert interp.GetSupportRadius() == pytest.approx(math.sqrt(3.0))  # cube diagonal, T = 1
    assert interp.GetLambda() == 1.0
    made = vtkbcc.vtkBCCInterpolatorFactory.NewByName("cosine-bspline")
    assert made is not None and made.IsA("vtkBCCCosineBSplineInterpolator")
    interp.SetLambda(0.5)  # the blend no longer vanishes at the other sub-lattice
    assert not interp.GetIsInterpolating()
