"""vtkBCCContourFilter and vtkBCCSliceFilter: marching tetrahedra on the implicit Delaunay tetrahedra.

Checked against the materialised mesh (vtkBCCImageDataToUnstructuredGrid followed by
vtkContourFilter / vtkCutter: same points, values and polygons per tetrahedron), against
analytic truth (sphere: second-order convergence of area and volume; linear fields: exact
planes, values and normals), and for topology (watertight, consistently oriented).
"""
import math

import numpy as np
import pytest
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPlane
from vtkmodules.vtkFiltersCore import (vtkCleanPolyData, vtkContourFilter, vtkCutter, vtkMassProperties,
                                      vtkTriangleFilter)

import vtkbcc


def bcc_volume(dims, spacing, f, origin=(0.0, 0.0, 0.0), name="f", extra=True):
    """A vtkBCCImageData sampling f(x, y, z) (numpy) at the lattice positions of design.md."""
    image = vtkbcc.vtkBCCImageData()
    image.SetDimensions(*dims)
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    n = dims[0] * dims[1] * dims[2]
    ids = np.arange(n)
    i, j, k = ids % dims[0], (ids // dims[0]) % dims[1], ids // (dims[0] * dims[1])
    p = (k % 2) * 0.5
    x = origin[0] + (i + p) * spacing[0]
    y = origin[1] + (j + p) * spacing[1]
    z = origin[2] + k * spacing[2]
    values = numpy_to_vtk(np.ascontiguousarray(f(x, y, z), dtype=np.float64), deep=1)
    values.SetName(name)
    image.GetPointData().SetScalars(values)
    if extra:
        other = numpy_to_vtk(np.stack([x, 2 * y - z, x * y], axis=1).astype(np.float32), deep=1)
        other.SetName("xyz")
        image.GetPointData().AddArray(other)
    return image


def points_of(polydata):
    if polydata.GetNumberOfPoints() == 0:
        return np.zeros((0, 3))
    return vtk_to_numpy(polydata.GetPoints().GetData()).astype(np.float64)


def triangles_of(polydata):
    cells = polydata.GetPolys()
    conn = vtk_to_numpy(cells.GetConnectivityArray()) if cells.GetNumberOfCells() else np.zeros(0, int)
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    assert np.all(np.diff(offsets) == 3), "only triangles"
    return conn.reshape(-1, 3)


def match_points(a, b, tolerance):
    """Index m with a[i] ~ b[m[i]] (a bijection), asserting the distances."""
    assert len(a) == len(b)
    if len(a) == 0:
        return np.zeros(0, int)
    order_a = np.lexsort(np.round(a / tolerance / 10).T)
    order_b = np.lexsort(np.round(b / tolerance / 10).T)
    m = np.empty(len(a), int)
    m[order_a] = order_b
    d = np.linalg.norm(a - b[m], axis=1)
    bad = d > tolerance
    if bad.any():  # rounding put a few near-ties in different order: brute force them
        for i in np.nonzero(bad)[0]:
            m[i] = np.argmin(np.linalg.norm(b - a[i], axis=1))
        d = np.linalg.norm(a - b[m], axis=1)
    assert d.max() <= tolerance, d.max()
    assert len(set(m.tolist())) == len(a), "points must match one to one"
    return m


OFFSETS = np.array([(dx, dy, dz) for dx in (-1, 1) for dy in (-1, 1) for dz in (-1, 1)]
                   + [tuple(2 * s * np.eye(3, dtype=int)[a]) for a in range(3) for s in (-1, 1)])


def edges_of_points(volume, x):
    """The lattice edge (two sample ids, sorted) that each cut point lies on."""
    origin, spacing, dims = np.array(volume.GetOrigin()), np.array(volume.GetSpacing()), volume.GetDimensions()
    scale = np.array([spacing[0] / 2, spacing[1] / 2, spacing[2]])
    L = (x - origin) / scale  # doubled lattice coordinates
    # nearest site of either parity (physical metric)
    candidates = []
    for parity in (0, 1):
        site = 2 * np.round((L - parity) / 2) + parity
        candidates.append((site, np.linalg.norm((L - site) * scale, axis=1)))
    near = np.where((candidates[0][1] <= candidates[1][1])[:, None], candidates[0][0], candidates[1][0])
    # the neighbour whose segment holds the point
    best, best_d = None, np.full(len(x), np.inf)
    for off in OFFSETS:
        a, d = near * scale, off * scale
        t = np.clip(np.einsum("ij,j->i", x - origin - a, d) / (d @ d), 0, 1)
        dist = np.linalg.norm(x - origin - a - t[:, None] * d, axis=1)
        better = dist < best_d
        best_d = np.where(better, dist, best_d)
        best = np.where(better[:, None], near + off, best if best is not None else near)

    def pid(site):
        p = site[:, 2] % 2
        i, j, k = (site[:, 0] - p) / 2, (site[:, 1] - p) / 2, site[:, 2]
        return (i + dims[0] * (j + dims[1] * k)).astype(int)

    ends = np.sort(np.stack([pid(near), pid(best)], axis=1), axis=1)
    return ends


def polygons_per_tetrahedron(volume, polydata, point_map=None):
    """{(tetrahedron's four sample ids, contour value): (cut points, total area)}: the cut
    polygon of each tetrahedron, independent of how a quadrilateral is split into
    triangles. A triangle's tetrahedron is the union of its points' lattice edges."""
    x = points_of(polydata)
    edges = edges_of_points(volume, x)
    scalars = polydata.GetPointData().GetScalars()
    result = {}
    for tri in triangles_of(polydata):
        tet = frozenset(edges[tri].ravel().tolist())
        assert len(tet) == 4
        area = 0.5 * np.linalg.norm(np.cross(x[tri[1]] - x[tri[0]], x[tri[2]] - x[tri[0]]))
        mapped = tri if point_map is None else point_map[tri]
        key = (tet, round(scalars.GetValue(int(tri[0])), 6) if scalars is not None else 0)
        ids_set, total = result.get(key, (set(), 0.0))
        result[key] = (ids_set | set(mapped.tolist()), total + area)
    return result


def assert_same_polygons(volume, ours, stock, point_map):
    a = polygons_per_tetrahedron(volume, ours, point_map)
    b = polygons_per_tetrahedron(volume, stock)
    assert a.keys() == b.keys()
    for key in a:
        assert a[key][0] == b[key][0]
        assert a[key][1] == pytest.approx(b[key][1], rel=1e-4, abs=1e-9)


def merged(polydata):
    """The stock filters leave coincident points unmerged in some cases (a volume one sample
    wide); merge exact duplicates before comparing point counts."""
    clean = vtkCleanPolyData()
    clean.SetInputData(polydata)
    clean.SetTolerance(0.0)
    clean.Update()
    return clean.GetOutput()


def stock_contour(volume, values):
    mesh = vtkbcc.vtkBCCImageDataToUnstructuredGrid()
    mesh.SetInputData(volume)
    contour = vtkContourFilter()
    contour.SetInputConnection(mesh.GetOutputPort())
    for n, v in enumerate(values):
        contour.SetValue(n, v)
    contour.ComputeScalarsOn()
    contour.Update()
    return merged(contour.GetOutput())


def bcc_contour(volume, values, **options):
    contour = vtkbcc.vtkBCCContourFilter()
    contour.SetInputData(volume)
    for n, v in enumerate(values):
        contour.SetValue(n, v)
    for key, value in options.items():
        getattr(contour, "Set" + key)(value)
    contour.Update()
    return contour.GetOutput()


def area_and_volume(polydata):
    triangles = vtkTriangleFilter()
    triangles.SetInputData(polydata)
    mass = vtkMassProperties()
    mass.SetInputConnection(triangles.GetOutputPort())
    mass.Update()
    return mass.GetSurfaceArea(), mass.GetVolume()


def blob(x, y, z):
    return np.sin(1.3 * x) * np.cos(0.9 * y) + 0.4 * z - 0.05 * x * z


# -- contour -----------------------------------------------------------------------------


@pytest.mark.parametrize("dims,spacing,origin", [((9, 7, 13), (1.0, 1.0, 0.5), (0.0, 0.0, 0.0)),
                                                 ((6, 11, 8), (0.7, 0.9, 0.4), (-2.0, 1.0, 0.5)),
                                                 ((1, 5, 9), (1.0, 1.0, 0.5), (0.0, 0.0, 0.0))])
def test_contour_equals_stock_pipeline(dims, spacing, origin):
    volume = bcc_volume(dims, spacing, blob, origin)
    values = [-0.3, 0.45, 1.1]
    ours = bcc_contour(volume, values)
    stock = stock_contour(volume, values)
    assert ours.GetNumberOfPoints() == stock.GetNumberOfPoints()
    assert ours.GetNumberOfCells() == stock.GetNumberOfCells()
    if dims[0] > 1:
        assert ours.GetNumberOfCells() > 50
    m = match_points(points_of(ours), points_of(stock), 1e-5)
    # interpolated arrays and the contour value agree at matched points
    for name in ("f", "xyz"):
        a = vtk_to_numpy(ours.GetPointData().GetArray(name))
        b = vtk_to_numpy(stock.GetPointData().GetArray(name))[m]
        assert np.abs(a - b).max() < 1e-5
    # the cut polygon of every tetrahedron: same points, same area
    assert_same_polygons(volume, ours, stock, m)


def sphere_volume(T, radius=1.0):
    n = int(math.ceil(3.0 / T)) + 1
    spacing = (T, T, T / 2)
    return bcc_volume((n, n, 2 * n), spacing, lambda x, y, z: np.sqrt(x * x + y * y + z * z),
                      origin=(-1.5 + 0.013, -1.5 + 0.007, -1.5 + 0.011), extra=False)


def test_sphere_watertight_oriented_and_normals():
    volume = sphere_volume(0.2)
    surface = bcc_contour(volume, [1.0])
    tris = triangles_of(surface)
    assert len(tris) > 500
    directed = {}
    for t in tris:
        for q in range(3):
            edge = (int(t[q]), int(t[(q + 1) % 3]))
            directed[edge] = directed.get(edge, 0) + 1
    # every side shared by exactly two triangles, traversed once each way
    assert all(count == 1 for count in directed.values())
    assert all((b, a) in directed for (a, b) in directed)
    x = points_of(surface)
    normals = vtk_to_numpy(surface.GetPointData().GetNormals())
    # the normals are the normalised negative gradient (vtkContourFilter's convention)
    radial = x / np.linalg.norm(x, axis=1)[:, None]
    assert np.all(np.einsum("ij,ij->i", normals, -radial) > 0.98)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-5)
    # triangles wind counter-clockwise around the normals
    face = np.cross(x[tris[:, 1]] - x[tris[:, 0]], x[tris[:, 2]] - x[tris[:, 0]])
    assert np.all(np.einsum("ij,ij->i", face, normals[tris].mean(axis=1)) > 0)
    # a scalar per point: the contour value
    assert np.all(vtk_to_numpy(surface.GetPointData().GetScalars()) == 1.0)


def test_sphere_converges_at_second_order():
    area_errors, volume_errors = [], []
    for T in (0.2, 0.1, 0.05):
        area, enclosed = area_and_volume(bcc_contour(sphere_volume(T), [1.0], ComputeNormals=False))
        area_errors.append(abs(area - 4 * math.pi))
        volume_errors.append(abs(enclosed - 4 * math.pi / 3))
    for errors in (area_errors, volume_errors):
        orders = [math.log2(errors[n] / errors[n + 1]) for n in range(len(errors) - 1)]
        assert min(orders) > 1.7, (errors, orders)
    assert area_errors[-1] / (4 * math.pi) < 2e-3


def test_linear_field_planar_exact():
    a = np.array([0.3, -0.7, 0.5])
    volume = bcc_volume((9, 10, 17), (1.0, 0.8, 0.5), lambda x, y, z: a[0] * x + a[1] * y + a[2] * z,
                        origin=(0.1, 0.2, 0.3))
    values = [-1.0, 0.5, 2.0]
    surface = bcc_contour(volume, values, OutputPointsPrecision=1)  # DOUBLE_PRECISION
    x = points_of(surface)
    f = vtk_to_numpy(surface.GetPointData().GetScalars())
    assert set(np.unique(f).tolist()) == set(values)
    assert np.abs(x @ a - f).max() < 1e-12  # every point on its plane
    normals = vtk_to_numpy(surface.GetPointData().GetNormals())
    assert np.abs(normals + a / np.linalg.norm(a)).max() < 1e-6  # central differences exact
    xyz = vtk_to_numpy(surface.GetPointData().GetArray("xyz"))
    assert np.abs(xyz[:, 0] - x[:, 0]).max() < 1e-5  # linear arrays interpolated exactly
    assert np.abs(xyz[:, 1] - (2 * x[:, 1] - x[:, 2])).max() < 1e-5


def test_contour_values_api_and_empty():
    volume = bcc_volume((6, 6, 9), (1.0, 1.0, 0.5), blob)
    contour = vtkbcc.vtkBCCContourFilter()
    contour.SetInputData(volume)
    contour.GenerateValues(3, -0.5, 0.5)
    assert contour.GetNumberOfContours() == 3 and contour.GetValue(2) == 0.5
    contour.Update()
    many = contour.GetOutput().GetNumberOfCells()
    contour.SetNumberOfContours(1)
    contour.SetValue(0, 0.0)
    contour.Update()
    assert 0 < contour.GetOutput().GetNumberOfCells() < many
    contour.SetValue(0, 100.0)  # above every sample: empty, no error
    contour.Update()
    assert contour.GetOutput().GetNumberOfPoints() == 0
    assert contour.GetOutput().GetNumberOfCells() == 0


def test_threads_do_not_change_result():
    # large enough for the passes to run on threads
    volume = bcc_volume((48, 48, 96), (0.25, 0.25, 0.125), blob)
    plane = make_plane((5.0, 6.0, 5.5), (0.3, 0.2, 0.9))
    outputs = []
    previous = vtkbcc.vtkBCCSMPTools.GetNumberOfThreads()
    try:
        for threads in (1, 3):
            vtkbcc.vtkBCCSMPTools.SetNumberOfThreads(threads)
            outputs.append((bcc_contour(volume, [0.1, 0.6]), bcc_slice(volume, plane)))
    finally:
        vtkbcc.vtkBCCSMPTools.SetNumberOfThreads(previous)
    for a, b in zip(*outputs):
        assert a.GetNumberOfCells() > 1000
        assert np.array_equal(points_of(a), points_of(b))
        assert np.array_equal(triangles_of(a), triangles_of(b))


def test_contour_array_selection_progress_and_plain_image():
    volume = bcc_volume((8, 7, 12), (1.0, 1.0, 0.5), blob)
    contour = vtkbcc.vtkBCCContourFilter()
    contour.SetInputData(volume)
    contour.SetInputArrayToProcess(0, 0, 0, 0, "xyz")  # points association, by name
    contour.SetArrayComponent(0)  # x
    contour.SetValue(0, 3.3)
    progress = []
    contour.AddObserver(vtkCommand.ProgressEvent, lambda o, e: progress.append(o.GetProgress()))
    contour.Update()
    x = points_of(contour.GetOutput())
    assert len(x) > 0 and np.abs(x[:, 0] - 3.3).max() < 1e-5
    assert progress and progress[-1] == 1.0
    # a plain vtkImageData with the lattice description is BCC too
    plain = vtkImageData()
    plain.ShallowCopy(volume)
    assert vtkbcc.vtkBCCImageData.HasLatticeDescription(plain)
    a = bcc_contour(volume, [0.3])
    b = bcc_contour(plain, [0.3])
    assert np.array_equal(points_of(a), points_of(b))
    assert np.array_equal(triangles_of(a), triangles_of(b))


def test_contour_nan_samples():
    volume = bcc_volume((10, 9, 15), (1.0, 1.0, 0.5), blob)
    f = vtk_to_numpy(volume.GetPointData().GetScalars())
    f[::17] = np.nan
    volume.GetPointData().GetScalars().Modified()
    surface = bcc_contour(volume, [0.2])
    assert surface.GetNumberOfCells() > 0
    assert np.all(np.isfinite(points_of(surface)))
    assert np.all(np.isfinite(vtk_to_numpy(surface.GetPointData().GetNormals())))


QUINTIC = vtkbcc.vtkBCCInterpolatorFactory.QUINTIC_BOX_SPLINE


def scheme_values(volume, scheme, polydata):
    """The reconstruction of `scheme` on `volume` at the points of `polydata`."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName(
        vtkbcc.vtkBCCInterpolatorFactory.GetSchemeName(scheme))
    assert interpolator.Initialize(volume)
    values = vtkDoubleArray()
    interpolator.EvaluatePoints(polydata.GetPoints(), values)
    return vtk_to_numpy(values)


def test_root_scheme_places_vertices_on_the_scheme_surface():
    volume = sphere_volume(0.2)
    linear = bcc_contour(volume, [1.0], OutputPointsPrecision=1)
    roots = bcc_contour(volume, [1.0], OutputPointsPrecision=1, Scheme=QUINTIC)
    # the same triangles (the tetrahedra's connectivity), the points moved along their edges
    assert np.array_equal(triangles_of(linear), triangles_of(roots))
    x_linear, x_roots = points_of(linear), points_of(roots)
    moved = np.linalg.norm(x_roots - x_linear, axis=1)
    assert moved.max() < 0.2 * math.sqrt(3) / 2  # within a (nearest-neighbour) edge
    # on the quintic box spline's iso-surface: its residual is far below the linear cuts'
    before = np.abs(scheme_values(volume, QUINTIC, linear) - 1.0)
    after = np.abs(scheme_values(volume, QUINTIC, roots) - 1.0)
    assert np.sqrt(np.mean(after ** 2)) < 0.1 * np.sqrt(np.mean(before ** 2))
    # and closer to the sphere the samples come from (the quintic reconstructs |x| better)
    radial_linear = np.abs(np.linalg.norm(x_linear, axis=1) - 1.0)
    radial_roots = np.abs(np.linalg.norm(x_roots, axis=1) - 1.0)
    assert radial_roots.max() < 0.25 * radial_linear.max()
    area_linear, _ = area_and_volume(linear)
    area_roots, _ = area_and_volume(roots)
    assert abs(area_roots - 4 * math.pi) < abs(area_linear - 4 * math.pi)
    # the normals and the scalars follow the refined cuts
    normals = vtk_to_numpy(roots.GetPointData().GetNormals())
    assert np.all(np.einsum("ij,ij->i", normals, -x_roots / np.linalg.norm(x_roots, axis=1)[:, None])
                  > 0.98)
    assert np.all(vtk_to_numpy(roots.GetPointData().GetScalars()) == 1.0)


def test_root_scheme_exact_on_a_linear_field():
    # every BCC scheme with linear precision has the linear cut as its root (away from the
    # faces, where the quintic box spline's extension is not linear)
    a = np.array([0.3, -0.7, 0.5])
    volume = bcc_volume((12, 12, 24), (1.0, 1.0, 0.5), lambda x, y, z: a @ np.array([x, y, z]),
                        extra=False)
    linear = bcc_contour(volume, [0.4], OutputPointsPrecision=1)
    roots = bcc_contour(volume, [0.4], OutputPointsPrecision=1, Scheme=QUINTIC)
    assert np.array_equal(triangles_of(linear), triangles_of(roots))
    x = points_of(roots)
    inside = np.all((x > 3.0) & (x < [8.0, 8.0, 8.0]), axis=1)
    assert inside.sum() > 50
    assert np.abs(x[inside] @ a - 0.4).max() < 1e-6
    assert np.abs(x[inside] - points_of(linear)[inside]).max() < 1e-5


def test_root_scheme_follows_changes_and_refuses_cartesian_schemes():
    volume = sphere_volume(0.25)
    contour = vtkbcc.vtkBCCContourFilter()
    contour.SetInputData(volume)
    contour.SetValue(0, 1.0)
    contour.SetScheme(QUINTIC)
    contour.SetOutputPointsPrecision(1)
    contour.Update()
    first = points_of(contour.GetOutput())
    # a new contour value re-uses the set-up; a changed array must not
    contour.SetValue(0, 0.9)
    contour.Update()
    assert np.abs(np.linalg.norm(points_of(contour.GetOutput()), axis=1) - 0.9).max() < 0.01
    values = volume.GetPointData().GetScalars()
    numpy_values = vtk_to_numpy(values)
    numpy_values *= 2.0
    values.Modified()
    contour.SetValue(0, 2.0)
    contour.Update()
    again = points_of(contour.GetOutput())
    assert again.shape == first.shape
    assert np.abs(again - first).max() < 1e-6  # 2 |x| = 2 is the same sphere, same roots
    assert np.abs(scheme_values(volume, QUINTIC, contour.GetOutput()) - 2.0).max() < 0.05
    # a Cartesian scheme is refused
    messages = []
    observer = contour.AddObserver(vtkCommand.ErrorEvent, lambda o, e: messages.append(e))
    contour.SetScheme(vtkbcc.vtkBCCInterpolatorFactory.CC_TRILINEAR)
    contour.Update()
    contour.RemoveObserver(observer)
    assert messages
    assert contour.GetOutput().GetNumberOfPoints() == 0


@pytest.mark.parametrize("make", [vtkbcc.vtkBCCContourFilter, vtkbcc.vtkBCCSliceFilter])
def test_non_bcc_input_refused(make):
    image = vtkImageData()
    image.SetDimensions(5, 5, 5)
    image.AllocateScalars(10, 1)  # VTK_FLOAT
    algorithm = make()
    algorithm.SetInputData(image)
    if isinstance(algorithm, vtkbcc.vtkBCCContourFilter):
        algorithm.SetValue(0, 0.0)
    messages = []
    observer = algorithm.AddObserver(vtkCommand.ErrorEvent, lambda o, e: messages.append(e))
    algorithm.Update()
    algorithm.RemoveObserver(observer)
    assert messages, "a Cartesian image must be refused"
    assert algorithm.GetOutput().GetNumberOfPoints() == 0


# -- slice -------------------------------------------------------------------------------


def stock_slice(volume, plane):
    mesh = vtkbcc.vtkBCCImageDataToUnstructuredGrid()
    mesh.SetInputData(volume)
    cutter = vtkCutter()
    cutter.SetInputConnection(mesh.GetOutputPort())
    cutter.SetCutFunction(plane)
    cutter.Update()
    return merged(cutter.GetOutput())


def bcc_slice(volume, plane, **options):
    cut = vtkbcc.vtkBCCSliceFilter()
    cut.SetInputData(volume)
    cut.SetPlane(plane)
    for key, value in options.items():
        getattr(cut, "Set" + key)(value)
    cut.Update()
    return cut.GetOutput()


def make_plane(origin, normal):
    plane = vtkPlane()
    plane.SetOrigin(*origin)
    plane.SetNormal(*normal)
    return plane


@pytest.mark.parametrize("dims,normal", [((9, 8, 15), (0.3, -0.5, 0.8)), ((7, 12, 9), (1.0, 0.0, 0.0)),
                                         ((10, 6, 11), (0.0, 0.0, 1.0)), ((5, 5, 21), (0.0, 1.0, 0.2)),
                                         ((8, 9, 2), (0.6, 0.3, 0.4))])
def test_slice_equals_cutter_on_tetrahedra(dims, normal):
    volume = bcc_volume(dims, (1.0, 1.2, 0.5), blob, origin=(0.3, -1.0, 2.0))
    bounds = volume.GetBounds()
    centre = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) + 0.0123 * (a + 1) for a in range(3)]
    plane = make_plane(centre, normal)
    ours = bcc_slice(volume, plane)
    stock = stock_slice(volume, plane)
    assert ours.GetNumberOfCells() == stock.GetNumberOfCells() > 0
    m = match_points(points_of(ours), points_of(stock), 1e-5)
    for name in ("f", "xyz"):
        a = vtk_to_numpy(ours.GetPointData().GetArray(name))
        b = vtk_to_numpy(stock.GetPointData().GetArray(name))[m]
        assert np.abs(a - b).max() < 1e-5
    ours.GetPointData().SetActiveScalars(None)
    stock.GetPointData().SetActiveScalars(None)
    assert_same_polygons(volume, ours, stock, m)
    # triangles face the plane's normal
    x = points_of(ours)
    tris = triangles_of(ours)
    face = np.cross(x[tris[:, 1]] - x[tris[:, 0]], x[tris[:, 2]] - x[tris[:, 0]])
    assert np.all(face @ np.asarray(normal) > -1e-9)


def test_slice_linear_exact_and_resampled_scheme():
    a = np.array([0.4, -0.2, 0.9])
    volume = bcc_volume((10, 10, 19), (1.0, 1.0, 0.5), lambda x, y, z: a @ np.stack([x, y, z]) + 1.0)
    plane = make_plane((4.2, 4.9, 4.4), (0.2, 0.9, -0.3))
    cut = bcc_slice(volume, plane, OutputPointsPrecision=1)
    x = points_of(cut)
    assert np.abs((x - (4.2, 4.9, 4.4)) @ np.array([0.2, 0.9, -0.3])).max() < 1e-12  # on the plane
    f = vtk_to_numpy(cut.GetPointData().GetScalars())
    assert np.abs(f - (x @ a + 1.0)).max() < 1e-12  # barycentric: exact on linear fields
    # another scheme: the values are that scheme's reconstruction at the points
    scheme = vtkbcc.vtkBCCInterpolatorFactory.QUINTIC_BOX_SPLINE
    resampled = bcc_slice(volume, plane, OutputPointsPrecision=1, Scheme=scheme)
    interpolator = vtkbcc.vtkBCCInterpolatorFactory.NewByName(
        vtkbcc.vtkBCCInterpolatorFactory.GetSchemeName(scheme))
    assert interpolator.Initialize(volume)
    expected = np.array([interpolator.Evaluate(p) for p in points_of(resampled)])
    values = vtk_to_numpy(resampled.GetPointData().GetScalars())
    assert resampled.GetPointData().GetScalars().GetName() == "f"
    assert np.abs(values - expected).max() < 1e-12
    assert np.array_equal(points_of(resampled), x)


def test_empty_and_single_sample_volumes():
    for dims in ((1, 1, 1), (2, 1, 1), (3, 3, 2)):
        volume = bcc_volume(dims, (1.0, 1.0, 0.5), blob)
        assert bcc_contour(volume, [0.05]).GetNumberOfCells() == stock_contour(volume, [0.05]).GetNumberOfCells()
        plane = make_plane((0.5, 0.5, 0.25), (1, 1, 1))
        assert bcc_slice(volume, plane).GetNumberOfCells() == stock_slice(volume, plane).GetNumberOfCells()


def test_slice_degenerate_cases():
    volume = bcc_volume((7, 6, 9), (1.0, 1.0, 0.5), blob)
    # a plane that misses the volume: empty, no error
    missing = bcc_slice(volume, make_plane((0, 0, 100), (0, 0, 1)))
    assert missing.GetNumberOfPoints() == 0 and missing.GetNumberOfCells() == 0
    # one plane of samples has no tetrahedra
    flat = bcc_volume((7, 6, 1), (1.0, 1.0, 0.5), blob)
    assert bcc_slice(flat, make_plane((3, 3, 0), (1, 0, 0))).GetNumberOfCells() == 0
    assert stock_slice(flat, make_plane((3, 3, 0), (1, 0, 0))).GetNumberOfCells() == 0
    # a zero normal is refused
    cut = vtkbcc.vtkBCCSliceFilter()
    cut.SetInputData(volume)
    cut.SetPlane(make_plane((1, 1, 1), (0, 0, 0)))
    messages = []
    cut.AddObserver(vtkCommand.ErrorEvent, lambda o, e: messages.append(e))
    cut.Update()
    assert messages
    # the plane's modification re-executes the filter
    plane = make_plane((3.1, 2.1, 2.05), (0, 0, 1))
    cut = vtkbcc.vtkBCCSliceFilter()
    cut.SetInputData(volume)
    cut.SetPlane(plane)
    cut.Update()
    z0 = points_of(cut.GetOutput())[:, 2]
    plane.SetOrigin(3.1, 2.1, 3.05)
    cut.Update()
    z1 = points_of(cut.GetOutput())[:, 2]
    assert np.allclose(z0, 2.05) and np.allclose(z1, 3.05)


# -- cubic Hermite vertex placement ----------------------------------------------------------

HERMITE = vtkbcc.vtkBCCContourFilter.CUBIC_HERMITE


def assert_watertight_and_oriented(surface):
    directed = {}
    for t in triangles_of(surface):
        for q in range(3):
            edge = (int(t[q]), int(t[(q + 1) % 3]))
            directed[edge] = directed.get(edge, 0) + 1
    assert all(count == 1 for count in directed.values())
    assert all((b, a) in directed for (a, b) in directed)


def edge_parameters(volume, surface):
    """For every point of `surface`: the ids of its lattice edge's two samples, their
    positions and the point's parameter t along the edge (from the first end)."""
    x = points_of(surface)
    ends = edges_of_points(volume, x)
    sites = vtk_to_numpy(vtkbcc_points(volume))
    x0, x1 = sites[ends[:, 0]], sites[ends[:, 1]]
    t = np.einsum("ij,ij->i", x - x0, x1 - x0) / np.einsum("ij,ij->i", x1 - x0, x1 - x0)
    return ends, x0, x1, t


def vtkbcc_points(volume):
    mesh = vtkbcc.vtkBCCImageDataToUnstructuredGrid()
    mesh.SetInputData(volume)
    mesh.Update()
    return mesh.GetOutput().GetPoints().GetData()


def monotone_hermite(a, b, d0, d1, t):
    """The Fritsch-Carlson limited cubic Hermite interpolant (values a, b, derivatives d0, d1
    per unit t) at t, written independently of the filter."""
    s = b - a
    alpha, beta = np.maximum(d0 / s, 0.0), np.maximum(d1 / s, 0.0)
    r = np.sqrt(alpha ** 2 + beta ** 2)
    scale = np.where(r > 3.0, 3.0 / np.maximum(r, 1e-300), 1.0)
    d0, d1 = alpha * scale * s, beta * scale * s
    h00, h10 = 2 * t ** 3 - 3 * t ** 2 + 1, t ** 3 - 2 * t ** 2 + t
    h01, h11 = -2 * t ** 3 + 3 * t ** 2, t ** 3 - t ** 2
    return h00 * a + h10 * d0 + h01 * b + h11 * d1


def test_hermite_vertices_are_roots_of_the_edge_cubic():
    volume = bcc_volume((12, 11, 22), (0.5, 0.5, 0.25), blob, origin=(-0.2, 0.1, 0.05))
    iso = 0.3
    linear = bcc_contour(volume, [iso], OutputPointsPrecision=1)
    hermite = bcc_contour(volume, [iso], OutputPointsPrecision=1, VertexPlacement=HERMITE)
    # the tetrahedra's triangles, each point moved along its own edge
    assert np.array_equal(triangles_of(linear), triangles_of(hermite))
    ends, x0, x1, t = edge_parameters(volume, hermite)
    assert np.array_equal(ends, edges_of_points(volume, points_of(linear)))
    assert t.min() >= -1e-9 and t.max() <= 1 + 1e-9
    # the edge's cubic from the samples and vtkBCCGradientFilter's central differences 2
    gradient = vtkbcc.vtkBCCGradientFilter()
    gradient.SetInputData(volume)
    gradient.SetMethod(vtkbcc.vtkBCCGradientFilter.CENTRAL_DIFFERENCES_2)
    gradient.Update()
    g = vtk_to_numpy(gradient.GetOutput().GetPointData().GetArray("Gradient"))
    f = vtk_to_numpy(volume.GetPointData().GetScalars())
    e = x1 - x0
    a, b = f[ends[:, 0]] - iso, f[ends[:, 1]] - iso
    d0 = np.einsum("ij,ij->i", g[ends[:, 0]], e)
    d1 = np.einsum("ij,ij->i", g[ends[:, 1]], e)
    residual = monotone_hermite(a, b, d0, d1, t)
    assert np.abs(residual).max() < 1e-9
    moved = np.abs(t - a / (a - b))
    assert np.median(moved) > 1e-3  # the cubic's root, not the linear cut


def test_hermite_exact_on_quadratics():
    # central differences 2 are exact on quadratics away from the faces and the limited
    # cubic Hermite interpolant reproduces a quadratic that is monotone on the edge, so
    # those vertices lie on the exact level set |x|^2 = 1
    volume = bcc_volume((16, 16, 32), (0.2, 0.2, 0.1), lambda x, y, z: x * x + y * y + z * z,
                        origin=(-1.5 + 0.013, -1.5 + 0.007, -1.5 + 0.011), extra=False)
    hermite = bcc_contour(volume, [1.0], OutputPointsPrecision=1, VertexPlacement=HERMITE)
    linear = bcc_contour(volume, [1.0], OutputPointsPrecision=1)
    _, x0, x1, _ = edge_parameters(volume, hermite)
    e = x1 - x0
    f0, f1 = (x0 ** 2).sum(axis=1), (x1 ** 2).sum(axis=1)
    monotone = ((2 * x0 * e).sum(axis=1) * (f1 - f0) >= 0) & ((2 * x1 * e).sum(axis=1) * (f1 - f0) >= 0)
    assert monotone.mean() > 0.95
    assert_watertight_and_oriented(hermite)  # a closed surface inside the volume
    r2 = (points_of(hermite) ** 2).sum(axis=1)
    assert np.abs(r2[monotone] - 1.0).max() < 1e-9
    assert np.abs(r2 - 1.0).max() < 0.5 * np.abs((points_of(linear) ** 2).sum(axis=1) - 1.0).max()


def test_hermite_sphere_converges_at_second_order_below_the_linear_cut():
    errors = {key: ([], []) for key in ("linear", "hermite")}
    for T in (0.2, 0.1, 0.05):
        for key, options in (("linear", {}), ("hermite", {"VertexPlacement": HERMITE})):
            area, enclosed = area_and_volume(
                bcc_contour(sphere_volume(T), [1.0], ComputeNormals=False, **options))
            errors[key][0].append(abs(area - 4 * math.pi))
            errors[key][1].append(abs(enclosed - 4 * math.pi / 3))
    for area_or_volume in (0, 1):
        e = errors["hermite"][area_or_volume]
        orders = [math.log2(e[n] / e[n + 1]) for n in range(len(e) - 1)]
        assert min(orders) > 1.7, (e, orders)
        assert all(h < lin for h, lin in zip(e, errors["linear"][area_or_volume]))


def test_hermite_linear_field_normals_threads_and_nan():
    a = np.array([0.3, -0.7, 0.5])
    volume = bcc_volume((9, 10, 17), (1.0, 0.8, 0.5), lambda x, y, z: a[0] * x + a[1] * y + a[2] * z,
                        origin=(0.1, 0.2, 0.3))
    for method in (0, 1):  # normals from their own estimator or from the Hermite gradients
        surface = bcc_contour(volume, [-1.0, 0.5, 2.0], OutputPointsPrecision=1,
                              VertexPlacement=HERMITE, NormalMethod=method)
        f = vtk_to_numpy(surface.GetPointData().GetScalars())
        assert np.abs(points_of(surface) @ a - f).max() < 1e-12  # the linear cut, exact
        normals = vtk_to_numpy(surface.GetPointData().GetNormals())
        assert np.abs(normals + a / np.linalg.norm(a)).max() < 1e-6
    big = bcc_volume((48, 48, 96), (0.25, 0.25, 0.125), blob)
    outputs = []
    previous = vtkbcc.vtkBCCSMPTools.GetNumberOfThreads()
    try:
        for threads in (1, 3):
            vtkbcc.vtkBCCSMPTools.SetNumberOfThreads(threads)
            outputs.append(bcc_contour(big, [0.1, 0.6], VertexPlacement=HERMITE))
    finally:
        vtkbcc.vtkBCCSMPTools.SetNumberOfThreads(previous)
    assert np.array_equal(points_of(outputs[0]), points_of(outputs[1]))
    nan = bcc_volume((10, 9, 15), (1.0, 1.0, 0.5), blob)
    values = vtk_to_numpy(nan.GetPointData().GetScalars())
    values[::17] = np.nan
    surface = bcc_contour(nan, [0.2], VertexPlacement=HERMITE)
    assert surface.GetNumberOfCells() > 0
    assert np.all(np.isfinite(points_of(surface)))
    # the placement is named, clamped and applies to the Barycentric scheme only
    contour = vtkbcc.vtkBCCContourFilter()
    assert contour.GetVertexPlacement() == vtkbcc.vtkBCCContourFilter.LINEAR_CUT
    contour.SetVertexPlacementToCubicHermite()
    assert contour.GetVertexPlacementAsString() == "CubicHermite"
    contour.SetVertexPlacement(7)
    assert contour.GetVertexPlacement() == HERMITE
    sphere = sphere_volume(0.25)
    roots = bcc_contour(sphere, [1.0], Scheme=QUINTIC)
    both = bcc_contour(sphere, [1.0], Scheme=QUINTIC, VertexPlacement=HERMITE)
    assert np.array_equal(points_of(roots), points_of(both))
