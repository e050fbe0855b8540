"""vtkBCCClipFilter: clipping the implicit Delaunay tetrahedra of a BCC volume.

What is checked:
- agreement with the stock pipeline vtkBCCImageDataToUnstructuredGrid ->
  vtkTableBasedClipDataSet (same plane or scalar value, both sides): kept volume
  and integrated point data (vtkIntegrateAttributes) to 1e-12 relative, the point
  data at every output point equal to the stock output's at the same position;
- exactness for a linear field: the plane clip's point data reproduce the field at
  every output point, a scalar clip of the field equals the clip by its level plane,
  and a box inside the volume (one face by BCC Clip, the others by the stock clip)
  has its exact volume and the field its exact integral;
- conforming output: every face of the output is shared by one or two tetrahedra,
  all positively oriented, and the faces used once have the stock output's
  surface area (a crack would add faces);
- Invert complements the volume (the two sides add up to the whole mesh,
  (number of tetrahedra) sx sy sz / 6);
- a plane missing the volume gives an empty output or the whole mesh;
- integer samples exactly at the clip value; odd extents, one-plane volumes (no
  tetrahedra: empty, no error), NaN samples;
- a plain vtkImageData with the lattice description; Cartesian input and a non-plane
  clip function refused with a clear error;
- per-tetrahedron cell data follow their tetrahedron; pieces with one ghost level add
  up to the serial clip; the output does not depend on the thread count; progress.
"""
import math

import numpy as np
import pytest

import vtkbcc
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkObject
from vtkmodules.vtkCommonCore import mutable
from vtkmodules.vtkCommonDataModel import (vtkCellLocator, vtkImageData, vtkPlane, vtkSphere,
                                           vtkStaticPointLocator)
from vtkmodules.vtkFiltersGeneral import vtkTableBasedClipDataSet
from vtkmodules.vtkFiltersGeometry import vtkDataSetSurfaceFilter
from vtkmodules.vtkFiltersParallel import vtkIntegrateAttributes
from vtkmodules.vtkFiltersCore import (vtkClipPolyData, vtkContourFilter, vtkCutter,
                                      vtkTriangleFilter)


def analytic(dims=(9, 10, 17), field=None, scalar_type="double"):
    src = vtkbcc.vtkBCCAnalyticSource()
    src.SetLatticeToBCC()
    src.SetDimensions(*dims)
    if field is not None:
        src.SetFieldType(4)  # LINEAR
        src.GetField().SetLinearCoefficients(*field)
    if scalar_type == "double":
        src.SetOutputScalarTypeToDouble()
    else:
        src.SetOutputScalarTypeToFloat()
    src.Update()
    return src


def make_plane(origin, normal):
    plane = vtkPlane()
    plane.SetOrigin(*origin)
    plane.SetNormal(*normal)
    return plane


def bcc_clip(data, plane=None, value=0.0, inside_out=False, array=None):
    clip = vtkbcc.vtkBCCClipFilter()
    clip.SetInputData(data)
    clip.SetClipFunction(plane)
    clip.SetValue(value)
    clip.SetInsideOut(inside_out)
    if array:
        clip.SetInputArrayToProcess(0, 0, 0, 0, array)
    clip.Update()
    return clip.GetOutput()


def stock_clip(data, plane=None, value=0.0, inside_out=False):
    convert = vtkbcc.vtkBCCImageDataToUnstructuredGrid()
    convert.SetInputData(data)
    clip = vtkTableBasedClipDataSet()
    clip.SetInputConnection(convert.GetOutputPort())
    if plane is not None:
        clip.SetClipFunction(plane)
    clip.SetValue(value)
    clip.SetInsideOut(inside_out)
    clip.Update()
    return clip.GetOutput()


def integrals(grid):
    """(volume, {point array: integral})."""
    if grid.GetNumberOfCells() == 0:
        return 0.0, {}
    integrate = vtkIntegrateAttributes()
    integrate.SetInputData(grid)
    integrate.Update()
    out = integrate.GetOutput()
    pd = out.GetPointData()
    arrays = {pd.GetArrayName(a): pd.GetArray(a).GetTuple(0) for a in range(pd.GetNumberOfArrays())}
    return out.GetCellData().GetArray("Volume").GetValue(0), arrays


def whole_volume(image):
    sx, sy, sz = image.GetSpacing()
    return vtkbcc.vtkBCCImageData.SafeDownCast(image).GetNumberOfCells() * sx * sy * sz / 6.0


def points(grid):
    return vtk_to_numpy(grid.GetPoints().GetData()).astype(float)


def tets(grid):
    return vtk_to_numpy(grid.GetCells().GetConnectivityArray()).astype(np.int64).reshape(-1, 4)


def signed_volumes(grid):
    x = points(grid)[tets(grid)]
    edges = x[:, 1:] - x[:, :1]
    return np.einsum("ij,ij->i", edges[:, 0], np.cross(edges[:, 1], edges[:, 2])) / 6.0


def assert_close(a, b, rel=1e-12, scale=None):
    scale = max(abs(a), abs(b), 1e-300) if scale is None else scale
    assert abs(a - b) <= rel * scale, (a, b)


PLANES = [
    ((0.1, -0.2, 0.05), (0.3, -0.5, 0.8)),
    ((0.0, 0.0, 0.0), (1.0, 0.0, 0.0)),     # through sample columns: values exactly 0
    ((0.0, 0.0, 0.125), (0.0, 0.0, -1.0)),  # through a plane of samples
    ((-0.3, 0.4, 0.0), (1.0, 1.0, 1.0)),
]


@pytest.mark.parametrize("inside_out", [False, True])
@pytest.mark.parametrize("plane", PLANES)
def test_plane_clip_equals_stock_pipeline(plane, inside_out):
    image = analytic().GetOutput()
    function = make_plane(*plane)
    ours = bcc_clip(image, function, inside_out=inside_out)
    stock = stock_clip(image, function, inside_out=inside_out)
    compare(ours, stock, whole_volume(image))
    assert_conforming(ours, image, function, 0.0, inside_out)


@pytest.mark.parametrize("inside_out", [False, True])
@pytest.mark.parametrize("value", [0.3, 0.5, 0.7])
def test_scalar_clip_equals_stock_pipeline(value, inside_out):
    image = analytic().GetOutput()
    ours = bcc_clip(image, None, value, inside_out)
    stock = stock_clip(image, None, value, inside_out)
    compare(ours, stock, whole_volume(image))
    assert_conforming(ours, image, None, value, inside_out)


def compare(ours, stock, total):
    assert ours.GetNumberOfCells() > 0
    assert set(vtk_to_numpy(ours.GetDistinctCellTypesArray())) == {10}  # VTK_TETRA
    v_ours, a_ours = integrals(ours)
    v_stock, a_stock = integrals(stock)
    assert_close(v_ours, v_stock, scale=total)
    assert a_ours.keys() == a_stock.keys() and a_ours
    for name in a_ours:
        for c_ours, c_stock in zip(a_ours[name], a_stock[name]):
            assert_close(c_ours, c_stock, scale=max(abs(c_stock), total))
    # Point data at matching points; every output point is one of the stock output's.
    locator = vtkStaticPointLocator()
    locator.SetDataSet(stock)
    locator.BuildLocator()
    x = points(ours)
    ids = np.array([locator.FindClosestPoint(p) for p in x])
    assert np.abs(points(stock)[ids] - x).max() < 1e-12
    for a in range(ours.GetPointData().GetNumberOfArrays()):
        name = ours.GetPointData().GetArrayName(a)
        mine = vtk_to_numpy(ours.GetPointData().GetArray(name))
        theirs = vtk_to_numpy(stock.GetPointData().GetArray(name))[ids]
        assert np.allclose(mine, theirs, rtol=1e-12, atol=1e-12)
    # Positive tetrahedra, each point once.
    assert signed_volumes(ours).min() > 0.0
    assert len(np.unique(np.round(x, 12), axis=0)) == len(x)
    assert len(np.unique(tets(ours))) == ours.GetNumberOfPoints()
    return ours


def faces_with_counts(grid):
    t = tets(grid)
    faces = np.concatenate([t[:, [1, 2, 3]], t[:, [0, 2, 3]], t[:, [0, 1, 3]], t[:, [0, 1, 2]]])
    return np.unique(np.sort(faces, axis=1), axis=0, return_counts=True)


def triangle_area(x, tri):
    return 0.5 * np.linalg.norm(np.cross(x[tri[:, 1]] - x[tri[:, 0]], x[tri[:, 2]] - x[tri[:, 0]]),
                                axis=1).sum()


def polydata_area(algorithm):
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(algorithm.GetOutputPort())
    triangles.Update()
    out = triangles.GetOutput()
    if out.GetNumberOfPolys() == 0:
        return 0.0
    triangles = vtk_to_numpy(out.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    return triangle_area(points(out), triangles)


def assert_conforming(ours, image, plane, value, inside_out, ties=False):
    """Faces used by one tetrahedron lie on the clip surface or on the mesh's boundary
    (their centroids on the boundary surface), with the areas of the stock cut
    (vtkCutter / vtkContourFilter of the mesh) and of the stock clip of the mesh's
    boundary: an interior crack would add faces. With samples exactly at Value
    (ties) the stock cut and clip count flat pieces differently: only the
    geometric test is made."""
    faces, counts = faces_with_counts(ours)
    assert counts.max() <= 2
    x = points(ours)
    if plane is not None:
        s = (x - np.array(plane.GetOrigin())) @ np.array(plane.GetNormal())
    else:
        s = vtk_to_numpy(ours.GetPointData().GetScalars()).astype(float) - value
    once = faces[counts == 1]
    scale = np.abs(s).max()
    on_cut = np.all(np.abs(s[once]) <= 1e-12 * scale, axis=1)
    mesh = vtkbcc.vtkBCCImageDataToUnstructuredGrid()
    mesh.SetInputData(image)
    surface = vtkDataSetSurfaceFilter()
    surface.SetInputConnection(mesh.GetOutputPort())
    surface.Update()
    locator = vtkCellLocator()
    locator.SetDataSet(surface.GetOutput())
    locator.BuildLocator()
    closest, cell, sub, d2 = [0.0, 0.0, 0.0], mutable(0), mutable(0), mutable(0.0)
    for face in once[~on_cut]:
        locator.FindClosestPoint(x[face].mean(axis=0), closest, cell, sub, d2)
        assert d2 < 1e-24, "a face used once inside the volume (a crack)"
    if ties:
        return
    if plane is not None:
        section = vtkCutter()
        section.SetCutFunction(plane)
    else:
        section = vtkContourFilter()
        section.SetValue(0, value)
    section.SetInputConnection(mesh.GetOutputPort())
    assert_close(triangle_area(x, once[on_cut]), polydata_area(section), rel=1e-9)
    boundary = vtkClipPolyData()
    boundary.SetInputConnection(surface.GetOutputPort())
    if plane is not None:
        boundary.SetClipFunction(plane)
    boundary.SetValue(0.0 if plane is not None else value)
    boundary.SetInsideOut(inside_out)
    # (vtkClipPolyData clips scalars in single precision; a missing face is ~1e-3 of it)
    assert_close(triangle_area(x, once[~on_cut]), polydata_area(boundary), rel=1e-6)


@pytest.mark.parametrize("inside_out", [False, True])
def test_integer_samples_at_the_clip_value(inside_out):
    """uint8 samples with many exactly at Value: points on the cut stand for the cut
    points of their edges; still the stock result, conforming, no flat cells."""
    image = analytic((9, 10, 17)).GetOutput()
    values = vtk_to_numpy(image.GetPointData().GetScalars())
    steps = numpy_to_vtk(np.round(values * 6).astype(np.uint8), deep=1)
    steps.SetName("steps")
    image.GetPointData().SetScalars(steps)
    assert (vtk_to_numpy(steps) == 3).sum() > 50
    ours = bcc_clip(image, None, 3.0, inside_out)
    stock = stock_clip(image, None, 3.0, inside_out)
    compare(ours, stock, whole_volume(image))
    assert_conforming(ours, image, None, 3.0, inside_out, ties=True)
    # Samples at Value belong to one side: the sides still add up to the whole.
    other = bcc_clip(image, None, 3.0, not inside_out)
    assert_close(integrals(ours)[0] + integrals(other)[0], whole_volume(image))


def test_linear_field_is_reproduced_exactly():
    a, b, c, d = 0.5, -1.0, 2.0, 0.25
    image = analytic((8, 9, 16), field=(a, b, c, d)).GetOutput()
    name = image.GetPointData().GetScalars().GetName()
    normal = (a, b, c)
    origin = (0.1, 0.0, 0.0)
    plane_clip = bcc_clip(image, make_plane(origin, normal))
    x = points(plane_clip)
    f = vtk_to_numpy(plane_clip.GetPointData().GetArray(name))
    assert np.abs(f - (x @ np.array(normal) + d)).max() < 1e-12
    level = float(np.dot(normal, origin) + d)
    on_plane = np.abs(x @ np.array(normal) - np.dot(normal, origin)) < 1e-12
    assert on_plane.sum() > 0 and np.abs(f[on_plane] - level).max() < 1e-12
    scalar_clip = bcc_clip(image, None, level)
    assert_close(integrals(plane_clip)[0], integrals(scalar_clip)[0], scale=whole_volume(image))


@pytest.mark.parametrize("inside_out", [False, True])
def test_clipped_box_volume_and_linear_integral_are_exact(inside_out):
    """BCC Clip by one face plane of a box inside the volume, the stock clip by the
    other five: the box's exact volume, and the exact integral of a linear field
    (its value at the box's centre times the volume)."""
    a, b, c, d = 0.5, -1.0, 2.0, 0.25
    image = analytic((10, 11, 19), field=(a, b, c, d)).GetOutput()
    lo, hi = np.array([-0.6, -0.55, -0.7]), np.array([0.5, 0.4, 0.65])
    # The BCC clip keeps z <= hi_z (InsideOut) or z >= lo_z.
    first = make_plane(hi, (0, 0, 1)) if inside_out else make_plane(lo, (0, 0, 1))
    clip = vtkbcc.vtkBCCClipFilter()
    clip.SetInputData(image)
    clip.SetClipFunction(first)
    clip.SetInsideOut(inside_out)
    port = clip.GetOutputPort()
    faces = [(lo, (1, 0, 0)), (lo, (0, 1, 0)), (hi, (-1, 0, 0)), (hi, (0, -1, 0)),
             (hi, (0, 0, -1)) if not inside_out else (lo, (0, 0, 1))]
    keep = []
    for origin, normal in faces:
        stock = vtkTableBasedClipDataSet()
        stock.SetInputConnection(port)
        stock.SetClipFunction(make_plane(origin, normal))
        port = stock.GetOutputPort()
        keep.append(stock)
    keep[-1].Update()
    volume, arrays = integrals(keep[-1].GetOutput())
    exact = float(np.prod(hi - lo))
    assert_close(volume, exact)
    centre = 0.5 * (lo + hi)
    name = image.GetPointData().GetScalars().GetName()
    assert_close(arrays[name][0], exact * (a * centre[0] + b * centre[1] + c * centre[2] + d))


@pytest.mark.parametrize("plane", [None] + PLANES)
def test_invert_complements(plane):
    image = analytic((7, 8, 13)).GetOutput()
    function = make_plane(*plane) if plane else None
    kept = integrals(bcc_clip(image, function, 0.4, False))[0]
    removed = integrals(bcc_clip(image, function, 0.4, True))[0]
    assert kept > 0 and removed > 0
    assert_close(kept + removed, whole_volume(image))


def test_plane_missing_the_volume():
    image = analytic((7, 8, 13)).GetOutput()
    away = make_plane((0.0, 0.0, 5.0), (0.2, 0.1, 1.0))
    empty = bcc_clip(image, away)
    assert empty.GetNumberOfCells() == 0 and empty.GetNumberOfPoints() == 0
    everything = bcc_clip(image, away, inside_out=True)
    convert = vtkbcc.vtkBCCImageDataToUnstructuredGrid()
    convert.SetInputData(image)
    convert.Update()
    assert everything.GetNumberOfCells() == convert.GetOutput().GetNumberOfCells()
    assert everything.GetNumberOfPoints() == len(np.unique(tets(convert.GetOutput())))
    assert_close(integrals(everything)[0], whole_volume(image))
    # The kept tetrahedra are the mesh's own (same sample points).
    def corners(grid):
        return {tuple(sorted(map(tuple, np.round(points(grid)[t], 12)))) for t in tets(grid)}
    assert corners(everything) == corners(convert.GetOutput())


def test_odd_extent_equals_stock_pipeline():
    """A volume whose extent starts on odd indices (odd planes keep their parity)."""
    image = vtkbcc.vtkBCCImageData()
    image.SetExtent(1, 7, 3, 8, 3, 14)
    image.SetSpacing(0.3, 0.3, 0.15)
    image.SetOrigin(-1.0, -0.5, -0.2)
    x = np.array([image.GetPoint(i) for i in range(image.GetNumberOfPoints())])
    values = numpy_to_vtk(np.sin(2 * x[:, 0]) * np.cos(3 * x[:, 1]) + x[:, 2], deep=1)
    values.SetName("f")
    image.GetPointData().SetScalars(values)
    centre = x.mean(axis=0)
    function = make_plane(centre, (0.2, 0.6, -0.7))
    for plane, value in ((function, 0.0), (None, float(np.median(vtk_to_numpy(values))))):
        ours = compare(bcc_clip(image, plane, value), stock_clip(image, plane, value),
                       whole_volume(image))
        assert_conforming(ours, image, plane, value, False)


@pytest.mark.parametrize("dims", [(6, 7, 1), (1, 1, 1)])
def test_volumes_without_tetrahedra_give_empty_output(dims):
    image = analytic(dims).GetOutput()
    errors = []
    for function in (make_plane((0, 0, 0), (0.3, 0.2, 1.0)), None):
        clip = vtkbcc.vtkBCCClipFilter()
        clip.AddObserver(vtkCommand.ErrorEvent, lambda *a: errors.append(a))
        clip.SetInputData(image)
        clip.SetClipFunction(function)
        clip.SetInsideOut(True)
        clip.Update()
        assert clip.GetOutput().GetNumberOfCells() == 0
        assert clip.GetOutput().GetNumberOfPoints() == 0
    assert not errors


def test_nan_samples():
    image = analytic((8, 9, 15)).GetOutput()
    values = vtk_to_numpy(image.GetPointData().GetScalars())
    values[::7] = np.nan
    image.GetPointData().GetScalars().Modified()
    scalar = bcc_clip(image, None, 0.3)
    assert scalar.GetNumberOfCells() > 0
    assert np.isfinite(points(scalar)).all()
    assert signed_volumes(scalar).min() > 0.0
    # Tetrahedra with a NaN vertex are dropped: no NaN sample is used.
    assert np.isfinite(vtk_to_numpy(scalar.GetPointData().GetScalars())).all()
    plane = bcc_clip(image, make_plane((0, 0, 0), (0, 1, 1)))
    assert plane.GetNumberOfCells() > 0 and np.isfinite(points(plane)).all()


def test_plain_image_data_with_description():
    bcc = analytic((7, 8, 13)).GetOutput()
    plain = vtkImageData()
    plain.ShallowCopy(bcc)
    assert plain.GetClassName() == "vtkImageData"
    assert vtkbcc.vtkBCCImageData.HasLatticeDescription(plain)
    function = make_plane((0.1, 0.1, 0.1), (1.0, 2.0, 3.0))
    a, b = bcc_clip(plain, function), bcc_clip(bcc, function)
    assert np.array_equal(points(a), points(b)) and np.array_equal(tets(a), tets(b))
    fd = a.GetFieldData()
    assert fd.GetArray(vtkbcc.vtkBCCImageData.GetLatticeArrayName()) is None


def test_bad_input_is_refused_with_the_reason():
    """Cartesian input, a clip function that is no plane, a zero normal, a missing
    array: an error that names the reason (captured from the output window), an empty
    output."""
    from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
    window = vtkStringOutputWindow()
    previous = vtkOutputWindow.GetInstance()
    vtkOutputWindow.SetInstance(window)
    try:
        src = vtkbcc.vtkBCCAnalyticSource()
        src.SetLatticeToCartesian()
        src.SetDimensions(6, 6, 6)
        clip = vtkbcc.vtkBCCClipFilter()
        clip.SetInputConnection(src.GetOutputPort())
        clip.SetClipFunction(make_plane((0, 0, 0), (1, 0, 0)))
        clip.Update()
        assert "is not a BCC volume" in window.GetOutput()
        assert clip.GetOutput().GetNumberOfCells() == 0
        clip.SetInputData(analytic((5, 5, 9)).GetOutput())
        clip.SetClipFunction(vtkSphere())
        clip.Update()
        assert "vtkSphere" in window.GetOutput() and "vtkPlane" in window.GetOutput()
        clip.SetClipFunction(make_plane((0, 0, 0), (0, 0, 0)))
        clip.Update()
        assert "nonzero normal" in window.GetOutput()
        clip.SetClipFunction(None)
        clip.SetInputArrayToProcess(0, 0, 0, 0, "missing")
        clip.Update()
        assert "'missing'" in window.GetOutput()
    finally:
        vtkOutputWindow.SetInstance(previous)


def test_cell_data_follow_their_tetrahedron():
    image = analytic((6, 7, 11)).GetOutput()
    n = image.GetNumberOfCells()
    ids = numpy_to_vtk(np.arange(n, dtype=np.float64), deep=1)
    ids.SetName("tet")
    image.GetCellData().AddArray(ids)
    out = bcc_clip(image, make_plane((0.05, 0, 0), (1, 0.4, 0.3)))
    source = vtk_to_numpy(out.GetCellData().GetArray("tet")).astype(np.int64)
    convert = vtkbcc.vtkBCCImageDataToUnstructuredGrid()
    convert.SetInputData(image)
    convert.Update()
    mesh = convert.GetOutput()
    mesh_x = points(mesh)[tets(mesh)]
    centroid = points(out)[tets(out)].mean(axis=1)
    # The centroid of each output cell lies in its source tetrahedron.
    for cell in range(0, len(source), 7):
        v = mesh_x[source[cell]]
        w = np.linalg.solve((v[1:] - v[0]).T, centroid[cell] - v[0])
        assert w.min() > -1e-9 and w.sum() < 1 + 1e-9


@pytest.mark.parametrize("pieces", [2, 3])
def test_pieces_add_up_to_the_serial_clip(pieces):
    src = vtkbcc.vtkBCCAnalyticSource()
    src.SetLatticeToBCC()
    src.SetDimensions(7, 6, 19)
    src.SetOutputScalarTypeToDouble()
    clip = vtkbcc.vtkBCCClipFilter()
    clip.SetInputConnection(src.GetOutputPort())
    clip.SetClipFunction(make_plane((0.1, 0.0, 0.05), (0.3, 0.4, 0.9)))
    clip.Update()
    serial_cells = clip.GetOutput().GetNumberOfCells()
    serial = integrals(clip.GetOutput())
    cells, volume = 0, 0.0
    for piece in range(pieces):
        clip.UpdatePiece(piece, pieces, 1)
        cells += clip.GetOutput().GetNumberOfCells()
        volume += integrals(clip.GetOutput())[0]
    assert cells == serial_cells
    assert_close(volume, serial[0])


def test_thread_count_does_not_change_the_output():
    image = analytic((11, 12, 21)).GetOutput()
    function = make_plane((0.05, 0.1, 0.0), (0.4, -0.3, 0.8))
    threads = vtkbcc.vtkBCCSMPTools.GetNumberOfThreads()
    try:
        vtkbcc.vtkBCCSMPTools.SetNumberOfThreads(1)
        one = bcc_clip(image, function)
        vtkbcc.vtkBCCSMPTools.SetNumberOfThreads(4)
        four = bcc_clip(image, function)
    finally:
        vtkbcc.vtkBCCSMPTools.SetNumberOfThreads(threads)
    assert np.array_equal(points(one), points(four))
    assert np.array_equal(tets(one), tets(four))


def test_progress_and_cost_follow_the_output():
    image = analytic((11, 12, 21)).GetOutput()
    clip = vtkbcc.vtkBCCClipFilter()
    progress = []
    clip.AddObserver(vtkCommand.ProgressEvent,
                     lambda obj, event: progress.append(obj.GetProgress()))
    clip.SetInputData(image)
    # A plane that keeps a corner: only a few cells.
    clip.SetClipFunction(make_plane((0.8, 0.8, 0.8), (1, 1, 1)))
    clip.Update()
    assert progress and progress[-1] == 1.0 and progress == sorted(progress)
    out = clip.GetOutput()
    assert 0 < out.GetNumberOfCells() < 0.05 * image.GetNumberOfCells()
    compare(out, stock_clip(image, make_plane((0.8, 0.8, 0.8), (1, 1, 1))), whole_volume(image))
