"""vtkBCCResampleFromCartesian's trilinear path.

It computes every output sample's input cell and weights where it uses them and writes
straight into the output array (nothing else of the volume's size is allocated), over one
parallel loop. Checked here: the values equal an independent numpy trilinear interpolation
at the BCC sample positions; they do not depend on the thread count (bit for bit, also for
the cubic B-spline); an input array in a non-standard (SoA) layout gives the same bits as
the same values in the standard layout; a sub-extent request gives the same bits as the
whole volume's samples there.
"""
import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

import vtkbcc
from vtk_arrays import named_array

SPACING = (0.7, 1.1, 0.9)
ORIGIN = (-3.0, 2.0, 5.0)
EXTENT_MIN = (2, -4, 7)


def image(values, soa=False):
    """vtkImageData of values (z, y, x[, c]) with SPACING, ORIGIN and an extent from
    EXTENT_MIN; the scalars in the standard (AoS) or a structure-of-arrays layout."""
    nz, ny, nx = values.shape[:3]
    nc = values.shape[3] if values.ndim == 4 else 1
    flat = np.ascontiguousarray(values.reshape(-1, nc))
    data = vtkImageData()
    data.SetExtent(EXTENT_MIN[0], EXTENT_MIN[0] + nx - 1, EXTENT_MIN[1], EXTENT_MIN[1] + ny - 1,
                   EXTENT_MIN[2], EXTENT_MIN[2] + nz - 1)
    data.SetSpacing(SPACING)
    data.SetOrigin(ORIGIN)
    data.GetPointData().SetScalars(named_array(flat, soa))
    return data


def resample(data, method=0, extent=None, output_type=-1):
    r = vtkbcc.vtkBCCResampleFromCartesian()
    r.SetMethod(method)
    r.SetOutputScalarType(output_type)
    r.SetInputData(data)
    if extent:
        r.UpdateExtent(extent)
    else:
        r.Update()
    out = r.GetOutput()
    values = vtk_to_numpy(out.GetPointData().GetScalars()).copy()
    return out, values.reshape(out.GetNumberOfPoints(), -1)


def bcc_positions(out):
    """Physical positions (n, 3) of the output's samples, x fastest: odd planes shifted by
    half a spacing in x and y."""
    e, o, s = out.GetExtent(), out.GetOrigin(), out.GetSpacing()
    k, j, i = np.meshgrid(*[np.arange(e[2 * a], e[2 * a + 1] + 1) for a in (2, 1, 0)],
                          indexing="ij")
    half = 0.5 * (k % 2)
    return np.stack([o[0] + (i + half) * s[0], o[1] + (j + half) * s[1], o[2] + k * s[2]],
                    axis=-1).reshape(-1, 3)


def trilinear(values, points):
    """Trilinear interpolation of values (z, y, x, c) at physical points, written here
    independently of the filter (clamped to the box)."""
    dims = values.shape[2::-1]
    u = [np.clip((points[:, a] - ORIGIN[a]) / SPACING[a] - EXTENT_MIN[a], 0, dims[a] - 1)
         for a in range(3)]
    i0 = [np.minimum(np.floor(ua).astype(int), dims[a] - 2) for a, ua in enumerate(u)]
    t = [ua - ia for ua, ia in zip(u, i0)]
    result = 0.0
    for dz in (0, 1):
        for dy in (0, 1):
            for dx in (0, 1):
                w = ((t[0] if dx else 1 - t[0]) * (t[1] if dy else 1 - t[1])
                     * (t[2] if dz else 1 - t[2]))
                result = result + w[:, None] * values[i0[2] + dz, i0[1] + dy, i0[0] + dx]
    return result


@pytest.fixture
def restore_threads():
    threads = vtkbcc.vtkBCCSMPTools.GetNumberOfThreads()
    yield
    vtkbcc.vtkBCCSMPTools.SetNumberOfThreads(threads)


def test_trilinear_equals_an_independent_interpolation():
    rng = np.random.default_rng(3)
    values = rng.standard_normal((17, 19, 23, 2))
    out, got = resample(image(values))
    expected = trilinear(values, bcc_positions(out))
    assert got.shape == expected.shape and got.dtype == np.float64
    assert np.max(np.abs(got - expected)) < 1e-12
    # an integer input: the same values rounded to nearest (and clamped)
    integers = np.rint(rng.uniform(0, 255, (11, 12, 13, 1))).astype(np.uint8)
    out, got = resample(image(integers))
    expected = trilinear(integers.astype(np.float64), bcc_positions(out))
    assert got.dtype == np.uint8
    assert np.max(np.abs(got.astype(np.float64) - expected)) <= 0.5 + 1e-9


@pytest.mark.parametrize("method", [0, 1], ids=["trilinear", "cubic-bspline"])
def test_results_do_not_depend_on_the_thread_count(method, restore_threads):
    rng = np.random.default_rng(5)
    cases = [np.rint(rng.uniform(0, 255, (40, 37, 35))).astype(np.uint8),
             rng.standard_normal((30, 31, 29, 3)).astype(np.float32)]
    cases[1][4, 5, 6, 1] = np.nan
    for values in cases:
        data = image(values)
        for extent in (None, (2, 9, 1, 12, 3, 20)):
            results = []
            for threads in (1, 0, 3):
                vtkbcc.vtkBCCSMPTools.SetNumberOfThreads(threads)
                results.append(resample(data, method, extent=extent)[1])
            assert results[0].dtype == values.dtype
            for other in results[1:]:
                assert other.tobytes() == results[0].tobytes()
    if method == 0:  # the NaN reaches only the outputs near it, in its component
        nan = np.isnan(results[0])
        assert nan[:, 1].any() and not nan[:, 1].all() and not nan[:, [0, 2]].any()


def test_sub_extent_equals_the_whole_volume_there():
    values = np.random.default_rng(7).standard_normal((30, 31, 32)).astype(np.float32)
    data = image(values)
    whole, all_values = resample(data)
    extent = (3, 10, 2, 12, 5, 20)
    part, part_values = resample(data, extent=extent)
    assert part.GetExtent() == extent
    nx, ny = whole.GetDimensions()[:2]
    cube = all_values.reshape(-1, ny, nx)
    expected = cube[extent[4]:extent[5] + 1, extent[2]:extent[3] + 1, extent[0]:extent[1] + 1]
    assert part_values.tobytes() == np.ascontiguousarray(expected).ravel().tobytes()


@pytest.mark.parametrize("dtype,components", [("uint16", 3), ("float32", 1), ("int8", 2)])
def test_non_standard_layout_gives_the_same_bits(dtype, components):
    rng = np.random.default_rng(11)
    info = np.iinfo(dtype) if np.dtype(dtype).kind in "iu" else None
    shape = (9, 10, 11, components)
    if info is not None:
        values = rng.integers(info.min, info.max, shape, endpoint=True).astype(dtype)
    else:
        values = rng.standard_normal(shape).astype(dtype)
    for output_type in (-1, 11):  # the input's type, double
        _, standard = resample(image(values), output_type=output_type)
        _, soa = resample(image(values, soa=True), output_type=output_type)
        assert soa.dtype == standard.dtype
        assert soa.dtype == (np.float64 if output_type == 11 else np.dtype(dtype))
        assert soa.tobytes() == standard.tobytes()
