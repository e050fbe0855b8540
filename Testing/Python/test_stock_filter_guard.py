"""Stock VTK filters on BCC volumes under vtkBCCPipelineGuard (installed by
`import vtkbcc`): each one of the classes behind ParaView's Common and
Alphabetical filters either gives a BCC-correct result (asserted) or is
refused with one error that names the suite's replacement class."""
import numpy as np
import pytest
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import vtkbcc

COEFFICIENTS = (0.5, -1.0, 2.0, 0.25)  # f = 0.5 x - y + 2 z + 0.25
REFUSAL = "would treat the samples of a BCC lattice as Cartesian"


def _volume():
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetFieldType(4)  # LINEAR
    source.GetField().SetLinearCoefficients(*COEFFICIENTS)
    source.SetDimensions(7, 7, 14)
    source.SetOutputScalarTypeToDouble()
    source.Update()
    volume = source.GetOutput()
    assert volume.IsA("vtkBCCImageData")
    return volume


def _plain(volume):
    plain = vtk.vtkImageData()
    plain.ShallowCopy(volume)
    assert not plain.IsA("vtkBCCImageData")
    assert vtkbcc.vtkBCCImageData.HasLatticeDescription(plain)
    return plain


def _positions(data):
    return np.array([data.GetPoint(i) for i in range(data.GetNumberOfPoints())])


class _Errors:
    CallDataType = vtk.VTK_STRING

    def __init__(self, obj):
        self.messages = []
        obj.AddObserver("ErrorEvent", self)

    def __call__(self, caller, event, data=None):
        self.messages.append(str(data))


def _run(algorithm, volume, port=0, update_twice=True):
    algorithm.SetInputDataObject(port, volume)
    errors = _Errors(algorithm)
    algorithm.Update()
    if update_twice:
        algorithm.Update()
    return algorithm.GetOutputDataObject(0), errors.messages


def _plane():
    plane = vtk.vtkPlane()
    plane.SetOrigin(0.1, 0.0, 0.05)
    plane.SetNormal(0.3, 0.5, 1.0)
    return plane


def _cutter():
    f = vtk.vtkCutter()
    f.SetCutFunction(_plane())
    return f


def _plane_cutter():
    f = vtk.vtkPlaneCutter()
    f.SetPlane(_plane())
    return f


def _clip_plane():
    f = vtk.vtkClipDataSet()
    f.SetClipFunction(_plane())
    return f


def _clip_scalar():
    f = vtk.vtkClipDataSet()
    f.SetValue(0.3)
    return f


def _table_clip():
    f = vtk.vtkTableBasedClipDataSet()
    f.SetClipFunction(_plane())
    return f


def _contour():
    f = vtk.vtkContourFilter()
    f.SetValue(0, 0.3)
    return f


def _extract_voi():
    f = vtk.vtkExtractVOI()
    f.SetSampleRate(2, 2, 2)
    return f


def _probe_line():
    f = vtk.vtkProbeLineFilter()
    line = vtk.vtkLineSource()
    line.SetPoint1(-0.9, -0.9, -0.9)
    line.SetPoint2(0.9, 0.9, 0.9)
    f.SetSourceConnection(line.GetOutputPort())
    f.SetController(vtk.vtkDummyController())  # it has none by default outside ParaView
    return f


def _probe_input():
    f = vtk.vtkProbeFilter()
    f.SetSourceData(_volume())
    return f


REFUSED = [
    ("Slice (vtkCutter)", _cutter, "vtkBCCSliceFilter"),
    ("Slice (vtkPlaneCutter)", _plane_cutter, "vtkBCCSliceFilter"),
    ("Clip by plane (vtkClipDataSet)", _clip_plane, "vtkBCCClipFilter"),
    ("Clip by scalar (vtkClipDataSet)", _clip_scalar, "vtkBCCClipFilter"),
    ("Clip (vtkTableBasedClipDataSet)", _table_clip, "vtkBCCClipFilter"),
    ("Contour (vtkContourFilter)", _contour, "vtkBCCContourFilter"),
    ("Contour (vtkFlyingEdges3D)", vtk.vtkFlyingEdges3D, "vtkBCCContourFilter"),
    ("Extract Subset (vtkExtractVOI)", _extract_voi, "vtkBCCExtractVOI"),
    ("Plot Over Line (vtkProbeLineFilter)", _probe_line, "vtkBCCProbeLineFilter"),
    ("Probe at BCC points (vtkProbeFilter input)", _probe_input, "vtkBCCProbeFilter"),
    ("Resample To Image (vtkResampleToImage)", vtk.vtkResampleToImage,
     "vtkBCCResampleToCartesian"),
    ("Gradient (vtkGradientFilter)", vtk.vtkGradientFilter, "vtkBCCGradientFilter"),
    ("Gradient (vtkImageGradient)", vtk.vtkImageGradient, "vtkBCCGradientFilter"),
    ("Cell Size (vtkCellSizeFilter)", vtk.vtkCellSizeFilter,
     "vtkBCCImageDataToUnstructuredGrid"),
    ("Extract Surface (vtkDataSetSurfaceFilter)", vtk.vtkDataSetSurfaceFilter,
     "vtkBCCImageDataToUnstructuredGrid"),
    ("Extract Surface (vtkGeometryFilter)", vtk.vtkGeometryFilter,
     "vtkBCCImageDataToUnstructuredGrid"),
    ("Warp By Scalar (vtkWarpScalar)", vtk.vtkWarpScalar, "vtkBCCImageDataToUnstructuredGrid"),
    ("Transform (vtkTransformFilter)", vtk.vtkTransformFilter,
     "vtkBCCImageDataToUnstructuredGrid"),
    ("Tetrahedralize (vtkDataSetTriangleFilter)", vtk.vtkDataSetTriangleFilter,
     "vtkBCCImageDataToUnstructuredGrid"),
]


@pytest.mark.parametrize("plain", [False, True], ids=["vtkBCCImageData", "plain"])
@pytest.mark.parametrize("name,make,replacement", REFUSED, ids=[r[0] for r in REFUSED])
def test_refused_with_the_replacement(name, make, replacement, plain):
    volume = _volume()
    algorithm = make()
    if isinstance(algorithm, vtk.vtkTransformFilter):
        algorithm.SetTransform(vtk.vtkTransform())
    output, errors = _run(algorithm, _plain(volume) if plain else volume)
    # One error (two updates without a change), naming the replacement class
    # and no ParaView menu item.
    assert len(errors) == 1, errors
    assert REFUSAL in errors[0] and replacement in errors[0], errors[0]
    assert '"BCC' not in errors[0]
    assert output.GetNumberOfPoints() == 0 if output.IsA("vtkDataSet") else True
    # A Cartesian image is not refused.
    cartesian = vtk.vtkRTAnalyticSource()
    cartesian.SetWholeExtent(-4, 4, -4, 4, -4, 4)
    cartesian.Update()
    again = make()
    if isinstance(again, vtk.vtkTransformFilter):
        again.SetTransform(vtk.vtkTransform())
    if isinstance(again, (vtk.vtkContourFilter, vtk.vtkClipDataSet)):
        again.SetValue(0, 150) if isinstance(again, vtk.vtkContourFilter) else again.SetValue(150)
    if isinstance(again, vtk.vtkProbeFilter):
        again.SetSourceData(cartesian.GetOutput())
    _, errors = _run(again, cartesian.GetOutput())
    assert not [e for e in errors if REFUSAL in e]


def test_threshold_keeps_the_lattice_points():
    volume = _volume()
    threshold = vtk.vtkThreshold()
    threshold.SetLowerThreshold(0.0)
    threshold.SetUpperThreshold(1.0)
    threshold.SetInputArrayToProcess(0, 0, 0, 0, volume.GetPointData().GetScalars().GetName())
    output, errors = _run(threshold, volume)
    assert not errors and output.GetNumberOfCells() > 0
    # Every point is a lattice sample (single-precision output points).
    lattice, points = _positions(volume), _positions(output)
    nearest = np.min(np.linalg.norm(points[:, None, :] - lattice[None, :, :], axis=2), axis=1)
    assert np.max(nearest) < 1e-6
    assert output.GetCellType(0) == vtk.VTK_TETRA
    # A vtkUnstructuredGrid is not a lattice: no description.
    assert output.GetFieldData().GetArray(vtkbcc.vtkBCCImageData.GetLatticeArrayName()) is None
    # On a plain image its points would be Cartesian: refused.
    _, errors = _run(vtk.vtkThreshold(), _plain(volume))
    assert len(errors) == 1 and REFUSAL in errors[0] and "GetBCCView" in errors[0]


def test_calculator_values_and_coordinates():
    volume = _volume()
    name = volume.GetPointData().GetScalars().GetName()
    for source in (volume, _plain(volume)):
        calc = vtk.vtkArrayCalculator()
        calc.AddScalarArrayName(name)
        calc.SetFunction("2*%s" % name)
        calc.SetResultArrayName("twice")
        output, errors = _run(calc, source)
        assert not errors
        # The guard hands the output on as a vtkBCCImageData: same lattice.
        assert output.IsA("vtkBCCImageData")
        assert np.array_equal(_positions(output), _positions(volume))
        assert np.array_equal(vtk_to_numpy(output.GetPointData().GetArray("twice")),
                              2 * vtk_to_numpy(volume.GetPointData().GetScalars()))
    # Coordinates: the BCC positions on a vtkBCCImageData, refused on a plain
    # image (ParaView's names).
    calc = vtk.vtkArrayCalculator()
    calc.AddCoordinateScalarVariable("coordsX", 0)
    calc.SetFunction("coordsX")
    calc.SetResultArrayName("x")
    output, errors = _run(calc, volume)
    assert not errors
    assert np.allclose(vtk_to_numpy(output.GetPointData().GetArray("x")),
                       _positions(volume)[:, 0], atol=1e-12)
    calc = vtk.vtkArrayCalculator()
    calc.AddCoordinateScalarVariable("coordsX", 0)
    calc.SetFunction("coordsX")
    _, errors = _run(calc, _plain(volume))
    assert len(errors) == 1 and REFUSAL in errors[0]


def test_histogram_of_the_samples():
    volume = _volume()
    values = vtk_to_numpy(volume.GetPointData().GetScalars())
    histogram = vtk.vtkExtractHistogram()
    histogram.SetBinCount(7)
    histogram.SetInputArrayToProcess(0, 0, 0, 0, volume.GetPointData().GetScalars().GetName())
    output, errors = _run(histogram, volume)
    assert not errors and output.IsA("vtkTable")
    counts = vtk_to_numpy(output.GetColumnByName("bin_values"))
    assert counts.sum() == values.size
    expected, _ = np.histogram(values, bins=7, range=(values.min(), values.max()))
    assert np.array_equal(counts, expected)
    assert output.GetFieldData().GetArray(vtkbcc.vtkBCCImageData.GetLatticeArrayName()) is None


def test_integrate_variables_over_the_tetrahedra():
    volume = _volume()
    name = volume.GetPointData().GetScalars().GetName()
    integrate = vtk.vtkIntegrateAttributes()
    output, errors = _run(integrate, volume)
    tets = vtkbcc.vtkBCCImageDataToUnstructuredGrid()
    tets.SetInputData(volume)
    reference = vtk.vtkIntegrateAttributes()
    reference.SetInputConnection(tets.GetOutputPort())
    reference.Update()
    ref = reference.GetOutput()
    assert not errors
    vol = output.GetCellData().GetArray("Volume").GetValue(0)
    assert abs(vol - ref.GetCellData().GetArray("Volume").GetValue(0)) < 1e-12 * vol
    f = output.GetPointData().GetArray(name).GetValue(0)
    assert abs(f - ref.GetPointData().GetArray(name).GetValue(0)) < 1e-12 * abs(vol)


def test_glyphs_at_the_lattice_points():
    volume = _volume()
    glyph = vtk.vtkGlyph3D()
    point = vtk.vtkPointSource()
    point.SetNumberOfPoints(1)
    point.SetRadius(0.0)
    point.SetCenter(0.0, 0.0, 0.0)
    glyph.SetSourceConnection(point.GetOutputPort())
    glyph.ScalingOff()
    glyph.OrientOff()
    output, errors = _run(glyph, volume)
    assert not errors
    assert np.allclose(_positions(output), _positions(volume), atol=1e-6)
    _, errors = _run(vtk.vtkGlyph3D(), _plain(volume))
    assert len(errors) == 1 and REFUSAL in errors[0]


def test_plain_outputs_become_bcc_and_cartesian_stays_cartesian():
    volume = _volume()
    passing = vtk.vtkPassArrays()
    output, errors = _run(passing, _plain(volume))
    assert not errors and output.IsA("vtkBCCImageData")
    assert np.array_equal(_positions(output), _positions(volume))
    # The same filter given a Cartesian image next gives a plain Cartesian one.
    cartesian = vtk.vtkRTAnalyticSource()
    cartesian.SetWholeExtent(-2, 2, -2, 2, -2, 2)
    cartesian.Update()
    passing.SetInputData(cartesian.GetOutput())
    passing.Update()
    output = passing.GetOutputDataObject(0)
    assert not output.IsA("vtkBCCImageData")
    assert not vtkbcc.vtkBCCImageData.HasLatticeDescription(output)
    assert np.array_equal(_positions(output), _positions(cartesian.GetOutput()))
