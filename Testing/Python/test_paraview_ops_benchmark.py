"""The ParaView-operations benchmark (vtkbcc.benchmarks.paraview_ops, ``python3 -m vtkbcc
paraview-ops``) on Fuel and Neghip.

Checks that a quick run writes its files with a row per volume and operation whose figures are
finite, that the reference samples of a cut are exactly the ends of the lattice edges it crosses
(brute force over the sample positions; the Delaunay tetrahedra's edges are among them), and that the contour of the smooth Fuel volume has
the stock contour's area within 1%; never speed. The benchmark runs in a subprocess (it loads
ParaView and the plugin).
"""
import json
import math

import numpy as np
import pytest

from vtkbcc.benchmarks import paraview_ops as ops


def test_cut_edge_ends_are_the_ends_of_the_crossed_lattice_edges():
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkbcc import vtkBCCAnalyticSource, vtkBCCImageDataToUnstructuredGrid

    for dims, extent_start in (((5, 4, 7), 0), ((4, 5, 6), 1)):
        source = vtkBCCAnalyticSource()
        source.SetDimensions(*dims)
        source.Update()
        bcc = source.GetOutput()
        if extent_start:
            e = list(bcc.GetExtent())
            e[4] += extent_start
            e[5] += extent_start
            bcc.SetExtent(e)
        positive = np.random.default_rng(7).random(bcc.GetNumberOfPoints()) > 0.5
        mark = ops._cut_edge_ends(bcc, positive)

        # the lattice's sample positions are the materialised tetrahedra's points
        tetrahedra = vtkBCCImageDataToUnstructuredGrid()
        tetrahedra.SetInputData(bcc)
        tetrahedra.Update()
        points = ops._lattice_points(bcc)
        assert np.allclose(points, vtk_to_numpy(tetrahedra.GetOutput().GetPoints().GetData()))
        # brute force: the lattice edges join nearest neighbours (offsets of half a spacing in x
        # and y and one plane in z) and second neighbours (a cube edge apart along one axis:
        # one spacing in x or y, two planes in z), in units of this scaled lattice's spacing
        spacing = np.asarray(bcc.GetSpacing())
        offsets = np.abs(points[:, None, :] - points[None, :, :]) / spacing
        nearest = np.all(np.isclose(offsets, [0.5, 0.5, 1.0]), axis=2)
        second = np.zeros_like(nearest)
        for axis in range(3):
            edge = np.zeros(3)
            edge[axis] = 2.0 if axis == 2 else 1.0
            second |= np.all(np.isclose(offsets, edge), axis=2)
        edges = nearest | second
        crossed = edges & (positive[:, None] != positive[None, :])
        assert np.array_equal(mark, crossed.any(axis=1))
        # and every edge of a Delaunay tetrahedron is one of them
        cells = vtk_to_numpy(tetrahedra.GetOutput().GetCells().GetConnectivityArray()).reshape(-1, 4)
        for a in range(4):
            for b in range(a + 1, 4):
                assert edges[cells[:, a], cells[:, b]].all()


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory, data_dir):
    import subprocess
    import sys
    import os
    import vtkbcc

    out = tmp_path_factory.mktemp("ops")
    env = dict(os.environ)
    env["PYTHONPATH"] = os.path.dirname(os.path.dirname(os.path.abspath(vtkbcc.__file__)))
    done = subprocess.run([sys.executable, "-m", "vtkbcc", "paraview-ops", "--quick", "--data",
                           str(data_dir), "--out", str(out), "-q"],
                          env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    with open(out / "paraview_ops.json", encoding="utf-8") as stream:
        return out, json.load(stream)


def test_a_row_per_volume_and_operation_with_finite_figures(quick_run):
    out, content = quick_run
    for name in ("paraview_ops.md", "paraview_ops.json", "paraview_ops.png"):
        assert (out / name).is_file()
    rows = content["table"]
    assert sorted({(r["volume"], r["operation"]) for r in rows}) == sorted(
        (v, o) for v in ("fuel", "neghip") for o in ops.OPERATION_KEYS)
    for row in rows:
        for key in ("stock_ms", "bcc_ms", "time_ratio", "bcc_rms", "reference_rms", "rms_ratio"):
            assert row[key] is not None and math.isfinite(row[key]) and row[key] > 0, (row, key)
        assert row["bcc_cells"] > 0 and row["stock_cells"] > 0
        assert row["reference_samples"] > 0


def test_smooth_contour_area_agrees_with_the_stock_contour(quick_run):
    _, content = quick_run
    (fuel,) = [r for r in content["table"] if r["volume"] == "fuel" and r["operation"] == "contour"
               and r["variant"] is None]
    assert fuel["area_difference"] < ops.AREA_TARGET
    # the interpolants' level sets on a grid twice as fine bracket ParaView's Contour closely
    for area in fuel["upsampled_areas"].values():
        assert abs(area / fuel["stock_area"] - 1.0) < 0.05
    assert fuel["iso_density"] is not None and fuel["iso_density"] > 0


def test_iso_density_of_uniform_values_is_one():
    values = np.concatenate([np.zeros(5000), np.linspace(0.0, 100.0, 64001)])
    assert abs(ops._iso_density(values, 50.0) - 1.0) < 0.02


def test_root_scheme_rows_keep_the_triangles(quick_run):
    _, content = quick_run
    for volume in ("fuel", "neghip"):
        rows = [r for r in content["table"] if r["volume"] == volume and r["operation"] == "contour"]
        by_variant = {r["variant"]: r for r in rows}
        assert set(by_variant) == {None} | {v[0] for v in ops.CONTOUR_VARIANTS if v}
        linear = by_variant[None]
        roots = by_variant["%s roots" % ops.ROOT_SCHEME[0]]
        hermite = by_variant["%s vertices" % ops.HERMITE[0]]
        assert roots["scheme"] == ops.ROOT_SCHEME[0] and hermite["scheme"] is None
        # the vertices move along their edges; the triangles are the same
        for moved in (roots, hermite):
            assert moved["bcc_cells"] == linear["bcc_cells"]
            assert moved["bcc_first_ms"] > 0 and math.isfinite(moved["area_difference"])
        # the smooth placements bring the area of the smooth Fuel volume closer to the stock one
        if volume == "fuel":
            assert hermite["area_difference"] < ops.AREA_TARGET


def _grid(shape, spacing, field):
    axes = [np.arange(n) * h for n, h in zip(shape, spacing)]
    x, y, z = np.meshgrid(*axes, indexing="ij")
    return field(x, y, z)


def test_cc_tetrahedra_control_is_exact_on_a_linear_field():
    # the plane x + 2y + 3z = c cuts the box in a polygon; marching cubes is exact on it, and so
    # is marching tetrahedra with either placement (the Hermite cubic of a linear field is linear)
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkFiltersCore import vtkContourFilter

    shape, spacing = (9, 7, 8), (1.0, 1.3, 0.7)
    values = _grid(shape, spacing, lambda x, y, z: x + 2.0 * y + 3.0 * z)
    image = vtkImageData()
    image.SetDimensions(*shape)
    image.SetSpacing(*spacing)
    array = numpy_to_vtk(values.transpose(2, 1, 0).ravel().copy())
    array.SetName("f")
    image.GetPointData().SetScalars(array)
    contour = vtkContourFilter()
    contour.SetInputData(image)
    contour.SetValue(0, 11.3)
    contour.Update()
    exact = ops._surface_area(contour.GetOutput())
    assert exact > 0
    for hermite in (False, True):
        area = ops._marching_tetrahedra_area(values, spacing, 11.3, hermite)
        assert abs(area / exact - 1.0) < 1e-6, (hermite, area, exact)
    # the CC image path reads the samples in VTK's x-fastest order
    assert abs(ops._cc_tetrahedra_hermite_area(image, "f", 11.3) / exact - 1.0) < 1e-6


def test_cc_tetrahedra_hermite_control_converges_on_a_sphere():
    # |x - c|^2 = r^2: the Hermite vertices lie closer to the sphere than the linear cuts, and
    # both areas converge at second order
    center, radius = np.array([6.1, 5.7, 6.3]), 4.0
    errors = {False: [], True: []}
    for h in (0.5, 0.25):
        shape = tuple(int(round(12.0 / h)) + 1 for _ in range(3))
        values = _grid(shape, (h, h, h), lambda x, y, z: (x - center[0]) ** 2 +
                       (y - center[1]) ** 2 + (z - center[2]) ** 2)
        for hermite in errors:
            area = ops._marching_tetrahedra_area(values, (h, h, h), radius ** 2, hermite)
            errors[hermite].append(abs(area / (4.0 * math.pi * radius ** 2) - 1.0))
    for hermite, (coarse, fine) in errors.items():
        assert fine < coarse / 3.0, (hermite, errors)
    assert errors[True][1] < errors[False][1]


def test_hermite_rows_carry_the_cc_tetrahedra_control(quick_run):
    _, content = quick_run
    for row in content["table"]:
        if row["operation"] != "contour":
            continue
        if row["variant"] == "%s vertices" % ops.HERMITE[0]:
            assert row["cc_tetrahedra_area"] > 0
        if row["variant"] is None:
            assert len(row["iso_sensitivity"]) == len(ops.ISO_STEPS)
            assert all(math.isfinite(x) for x in row["iso_sensitivity"])


def _image(values, spacing, origin=(0.0, 0.0, 0.0)):
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.util.numpy_support import numpy_to_vtk

    image = vtkImageData()
    image.SetDimensions(*values.shape)
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    array = numpy_to_vtk(np.ascontiguousarray(values.transpose(2, 1, 0)).ravel().copy())
    array.SetName("f")
    image.GetPointData().SetScalars(array)
    return image


def _contour(image, iso):
    from vtkmodules.vtkFiltersCore import vtkContourFilter

    contour = vtkContourFilter()
    contour.SetInputData(image)
    contour.SetValue(0, iso)
    contour.Update()
    return contour.GetOutput()


def _sphere_image(h, center, extent=12.0, origin=(0.0, 0.0, 0.0)):
    shape = tuple(int(round(extent / h)) + 1 for _ in range(3))
    values = _grid(shape, (h, h, h), lambda x, y, z: (x + origin[0] - center[0]) ** 2 +
                   (y + origin[1] - center[1]) ** 2 + (z + origin[2] - center[2]) ** 2)
    return _image(values, (h, h, h), origin)


def test_cc_cubes_hermite_control_is_exact_on_a_linear_field_and_converges_on_a_sphere():
    # a linear field: the Hermite root of every edge is its linear cut, so the control keeps
    # ParaView's area (the triangles and their vertices)
    shape, spacing = (9, 7, 8), (1.0, 1.3, 0.7)
    image = _image(_grid(shape, spacing, lambda x, y, z: x + 2.0 * y + 3.0 * z), spacing,
                   origin=(0.3, -0.2, 0.1))
    stock = _contour(image, 11.3)
    exact = ops._surface_area(stock)
    assert abs(ops._cc_cubes_hermite_area(image, "f", 11.3, stock) / exact - 1.0) < 1e-6
    # a sphere |x - c|^2 = r^2: the vertices move onto it, closer than the linear cuts (which
    # lie outside it: the field is convex along every edge), and the area converges
    center, radius = np.array([6.1, 5.7, 6.3]), 4.0
    truth = 4.0 * math.pi * radius ** 2
    errors = {"linear": [], "hermite": []}
    for h in (1.0, 0.5):
        image = _sphere_image(h, center)
        stock = _contour(image, radius ** 2)
        errors["linear"].append(abs(ops._surface_area(stock) / truth - 1.0))
        errors["hermite"].append(abs(ops._cc_cubes_hermite_area(image, "f", radius ** 2, stock)
                                     / truth - 1.0))
    for name, (coarse, fine) in errors.items():
        assert fine < coarse / 2.5, (name, errors)
    assert errors["hermite"][1] < errors["linear"][1], errors


def test_level_set_references_converge_on_a_sphere():
    # the level sets of both interpolants of samples of |x - c|^2 approach the sphere as the
    # grid is refined, and the extrapolated limit is closer to it than the finest term
    center, radius = np.array([6.1, 5.7, 6.3]), 4.0
    truth = 4.0 * math.pi * radius ** 2
    image = _sphere_image(1.0, center, origin=(0.25, -0.5, 0.0))
    references = ops._level_set_areas(image, radius ** 2, (1, 2, 4))
    assert set(references) == set(ops.LEVEL_SET_KINDS)
    stock = ops._surface_area(_contour(image, radius ** 2))
    for kind, refined in references.items():
        factors = dict(refined["factors"])
        assert sorted(factors) == [1, 2, 4]
        # one times finer is marching cubes on the samples: ParaView's Contour
        assert abs(factors[1] / stock - 1.0) < 1e-6, kind  # float resampling
        errors = [abs(factors[k] / truth - 1.0) for k in (1, 2, 4)]
        assert errors[2] < errors[1] < errors[0], (kind, errors)
        assert abs(refined["limit"] / truth - 1.0) < errors[2], (kind, refined, truth)
        assert refined["by_part"] is None
    # a grid over REFINED_MAX_POINTS is skipped, not evaluated
    too_fine = int(round((ops.REFINED_MAX_POINTS ** (1 / 3) - 1) / 12.0)) + 2
    skipped = ops._level_set_areas(image, radius ** 2, (2, too_fine))
    assert [k for k, _ in skipped["trilinear"]["factors"]] == [2]
    assert skipped["trilinear"]["limit"] is None


def test_area_decomposition_of_two_spheres():
    # two separate spheres: two components, the larger one the largest; the parts (blocks in
    # quarters of the reference surface's area, then outside its blocks) add up to the area
    def field(x, y, z):
        big = np.sqrt((x - 5.0) ** 2 + (y - 6.0) ** 2 + (z - 6.0) ** 2) - 3.5
        small = np.sqrt((x - 11.5) ** 2 + (y - 6.0) ** 2 + (z - 6.0) ** 2) - 1.5
        return np.minimum(big, small)

    h = 0.5
    shape = (int(14.0 / h) + 1, int(12.0 / h) + 1, int(12.0 / h) + 1)
    image = _image(_grid(shape, (h, h, h), field), (h, h, h))
    surface = _contour(image, 0.0)
    bins = ops._gradient_bins(image, "f", surface)
    decomposition = ops._area_decomposition(image, surface, bins)
    area = ops._surface_area(surface)
    assert decomposition["components"] == 2
    assert abs(decomposition["area"] / area - 1.0) < 1e-12
    big = 4.0 * math.pi * 3.5 ** 2
    assert abs(decomposition["largest_component"] / big - 1.0) < 0.03
    parts = decomposition["by_part"]
    assert len(parts) == ops.DECOMPOSITION_PARTS + 1
    assert abs(sum(parts) / area - 1.0) < 1e-12
    assert parts[-1] == 0.0  # the surface the parts come from lies in its own blocks
    # quarters of the area, up to one block's share
    for part in parts[:-1]:
        assert abs(part / area - 1.0 / ops.DECOMPOSITION_PARTS) < 0.08, parts
    assert decomposition["degenerate_triangles"] == 0
    assert 0.0 <= decomposition["sliver_area"] < area
    # a surface elsewhere counts outside
    moved = ops._area_decomposition(image, _contour(image, 2.0), bins)
    assert moved["by_part"][-1] > 0.0


def test_contour_rows_carry_the_references_and_decompositions(quick_run):
    _, content = quick_run
    for row in content["table"]:
        if row["operation"] != "contour":
            continue
        decomposition = row["bcc_decomposition"]
        assert abs(decomposition["area"] / row["bcc_area"] - 1.0) < 1e-9
        assert abs(sum(decomposition["by_part"]) / row["bcc_area"] - 1.0) < 1e-9
        assert 0 < decomposition["largest_component"] <= decomposition["area"]
        if row["variant"] is None:
            assert abs(row["stock_decomposition"]["area"] / row["stock_area"] - 1.0) < 1e-9
            for kind in ops.LEVEL_SET_KINDS:
                refined = row["level_sets"][kind]
                assert [k for k, _ in refined["factors"]] == [2, 4]
                assert refined["limit"] > 0 and len(refined["by_part"]) == ops.DECOMPOSITION_PARTS + 1
            assert [k for k, *_ in row["finer_bcc_areas"]] == [2]
            octahedra = row["bcc_octahedra_areas"]
            assert octahedra["octahedra"] > 0
            assert octahedra["minimum"][1] <= octahedra["delaunay"][1]
        if row["variant"] == "%s vertices" % ops.HERMITE[0]:
            assert row["cc_cubes_hermite_area"] > 0


def _bcc(dims, spacing, field, origin=(0.0, 0.0, 0.0)):
    import vtkbcc
    from vtkmodules.util.numpy_support import numpy_to_vtk

    image = vtkbcc.vtkBCCImageData()
    image.SetDimensions(*dims)
    image.SetSpacing(*spacing)
    image.SetOrigin(*origin)
    x = ops._lattice_points(image)
    array = numpy_to_vtk(np.ascontiguousarray(field(x[:, 0], x[:, 1], x[:, 2]), dtype=float),
                         deep=True)
    array.SetName("f")
    image.GetPointData().SetScalars(array)
    return image


def _bcc_contour_area(image, iso, placement):
    from vtkbcc.vtkBCCFilters import vtkBCCContourFilter

    contour = vtkBCCContourFilter()
    contour.SetInputData(image)
    contour.SetValue(0, iso)
    contour.SetVertexPlacement(placement)
    contour.ComputeNormalsOff()
    contour.Update()
    return ops._surface_area(contour.GetOutput())


def test_octahedra_control_reproduces_bcc_contour_and_bounds_the_topologies():
    # a sphere well inside the volume: every tetrahedron it cuts lies in an inner octahedron,
    # so the Delaunay split is BCC Contour's own surface (an independent implementation: same
    # area with linear cuts, and with the Hermite vertices up to the root solvers' tolerance);
    # a data-dependent split and the area-minimising one differ, the latter is the least
    center, radius = np.array([2.05, 1.95, 2.1]), 1.3
    image = _bcc((13, 13, 24), (0.35, 0.35, 0.175),
                 lambda x, y, z: (x - center[0]) ** 2 + (y - center[1]) ** 2 + (z - center[2]) ** 2)
    areas = ops._bcc_octahedra_areas(image, "f", radius ** 2)
    assert areas["octahedra"] > 0
    for placement in (0, 1):
        filtered = _bcc_contour_area(image, radius ** 2, placement)
        assert abs(areas["delaunay"][placement] / filtered - 1.0) < 1e-6, (placement, areas)
        assert areas["minimum"][placement] <= areas["rule"][placement] + 1e-9
        assert areas["minimum"][placement] <= areas["delaunay"][placement] + 1e-9
        assert areas["minimum"][placement] < areas["delaunay"][placement]
    # a linear field: every split interpolates it exactly, so all topologies agree
    image = _bcc((9, 8, 14), (0.4, 0.45, 0.2), lambda x, y, z: x + 2.0 * y - 1.5 * z)
    areas = ops._bcc_octahedra_areas(image, "f", 1.7)
    for placement in (0, 1):
        delaunay = areas["delaunay"][placement]
        assert delaunay > 0
        assert abs(areas["rule"][placement] / delaunay - 1.0) < 1e-9
        assert abs(areas["minimum"][placement] / delaunay - 1.0) < 1e-9
    # the control's Hermite roots keep an end that lies on the iso value
    t = ops._monotone_hermite_roots(np.array([0.0, -1.0]), np.array([2.0, 0.0]),
                                    np.array([1.0, 1.0]), np.array([1.0, 1.0]))
    assert t.tolist() == [0.0, 1.0]
