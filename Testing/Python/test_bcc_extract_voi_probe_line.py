"""vtkBCCExtractVOI (BCC Extract Subset) and vtkBCCProbeLineFilter (BCC Plot
Over Line).

Extract Subset: for every rate triple up to 4 whose parities agree, every
output sample lies exactly on an input sample with the same values, the output
is a vtkBCCImageData of spacing rate x spacing (so its positions form the
scaled BCC lattice by construction), and it holds every input sample of that
lattice inside the VOI that a full row can hold; mixed parities are refused
with the reason. Plot Over Line: ParaView's line sampling, the values of
vtkBCCProbeFilter at the same points, exact for a linear field with the
barycentric scheme."""
import itertools
import math

import numpy as np
import pytest
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import vtkbcc

COEFFICIENTS = (0.5, -1.0, 2.0, 0.25)  # f = 0.5 x - y + 2 z + 0.25


def _linear_volume(dims=(9, 10, 17)):
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetFieldType(4)  # LINEAR
    source.GetField().SetLinearCoefficients(*COEFFICIENTS)
    source.SetDimensions(*dims)
    source.SetOutputScalarTypeToDouble()
    source.Update()
    volume = source.GetOutput()
    # A second, 2-component array: (x, -z) at the samples.
    xyz = np.array([volume.GetPoint(i) for i in range(volume.GetNumberOfPoints())])
    two = vtk.vtkDoubleArray()
    two.SetName("xz")
    two.SetNumberOfComponents(2)
    for x, _, z in xyz:
        two.InsertNextTuple2(x, -z)
    volume.GetPointData().AddArray(two)
    return volume, xyz


def _positions(image):
    return np.array([image.GetPoint(i) for i in range(image.GetNumberOfPoints())])


class _Errors:
    CallDataType = vtk.VTK_STRING

    def __init__(self, obj):
        self.messages = []
        obj.AddObserver("ErrorEvent", self)

    def __call__(self, caller, event, data=None):
        self.messages.append(str(data))


def _extract(volume, voi, rate):
    extract = vtkbcc.vtkBCCExtractVOI()
    extract.SetInputData(volume)
    extract.SetVOI(*voi)
    extract.SetSampleRate(*rate)
    errors = _Errors(extract)
    extract.Update()
    return extract.GetOutput(), errors.messages


def _lattice_positions(origin, spacing, extent):
    """All positions of a BCC lattice (storage scheme of vtkBCCImageData)."""
    out = []
    for k in range(extent[4], extent[5] + 1):
        p = k % 2
        for j in range(extent[2], extent[3] + 1):
            for i in range(extent[0], extent[1] + 1):
                out.append((origin[0] + (i + p / 2) * spacing[0],
                            origin[1] + (j + p / 2) * spacing[1], origin[2] + k * spacing[2]))
    return np.array(out)


@pytest.mark.parametrize("rate", [r for r in itertools.product(range(1, 5), repeat=3)
                                  if len({v % 2 for v in r}) == 1])
@pytest.mark.parametrize("voi", [(0, 100, 0, 100, 0, 100), (1, 7, 2, 8, 3, 15),
                                 (2, 6, 0, 9, 1, 16)])
def test_extract_subset_keeps_the_lattice(rate, voi):
    volume, xyz = _linear_volume()
    out, errors = _extract(volume, voi, rate)
    assert not errors
    assert out.IsA("vtkBCCImageData") and vtkbcc.vtkBCCImageData.HasLatticeDescription(out)
    assert out.GetNumberOfPoints() > 0
    spacing = np.array(volume.GetSpacing())
    assert np.allclose(out.GetSpacing(), spacing * rate, rtol=0, atol=1e-15)
    # Every output sample is an input sample, with the same values (exact).
    index = {tuple(np.round(x / 1e-9).astype(np.int64)): i for i, x in enumerate(xyz)}
    pos = _positions(out)
    values_in = vtk_to_numpy(volume.GetPointData().GetArray("xz"))
    values_out = vtk_to_numpy(out.GetPointData().GetArray("xz"))
    scalars_in = vtk_to_numpy(volume.GetPointData().GetScalars())
    scalars_out = vtk_to_numpy(out.GetPointData().GetScalars())
    for o, x in enumerate(pos):
        key = tuple(np.round(x / 1e-9).astype(np.int64))
        assert key in index, "output sample %d at %s is no input sample" % (o, x)
        i = index[key]
        assert np.linalg.norm(xyz[i] - x) < 1e-12
        assert scalars_out[o] == scalars_in[i] and np.array_equal(values_out[o], values_in[i])
    # The output's positions are the BCC lattice of its origin, spacing and
    # extent (the storage scheme, absolute k parity).
    expected = _lattice_positions(out.GetOrigin(), out.GetSpacing(), out.GetExtent())
    assert np.allclose(pos, expected, rtol=0, atol=1e-12)
    # Nothing of that lattice inside the VOI's box is lost but the samples a
    # shorter odd row cannot hold: each output row has as many samples as the
    # shorter of the even and odd rows the VOI holds.
    whole = volume.GetExtent()
    lo = [max(voi[2 * a], whole[2 * a]) for a in range(3)]
    hi = [min(voi[2 * a + 1], whole[2 * a + 1]) for a in range(3)]
    assert out.GetDimensions()[2] == (hi[2] - lo[2]) // rate[2] + 1
    for a in range(2):
        shift = (rate[a] - 1) // 2 if rate[2] % 2 else rate[a] // 2
        rows = [(hi[a] - lo[a]) // rate[a] + 1, (hi[a] - lo[a] - shift) // rate[a] + 1]
        assert out.GetDimensions()[a] == min(rows)


@pytest.mark.parametrize("rate", [(2, 2, 1), (1, 1, 2), (2, 1, 2), (1, 2, 3), (3, 3, 2)])
def test_extract_subset_refuses_mixed_parities(rate):
    volume, _ = _linear_volume()
    out, errors = _extract(volume, (0, 100, 0, 100, 0, 100), rate)
    assert out.GetNumberOfPoints() == 0
    assert errors and "do not keep a BCC lattice" in errors[0]
    assert not vtkbcc.vtkBCCExtractVOI.KeepsLattice(rate)


def test_extract_subset_true_bcc_and_identity():
    volume, xyz = _linear_volume()
    same, errors = _extract(volume, (0, 100, 0, 100, 0, 100), (1, 1, 1))
    assert not errors and same.GetDimensions() == volume.GetDimensions()
    assert np.array_equal(_positions(same), xyz)
    # Equal rates keep a true BCC lattice (sx = sy = 2 sz).
    volume, _ = _linear_volume((9, 9, 18))
    sx, sy, sz = volume.GetSpacing()
    assert abs(sx - sy) < 1e-15 and abs(sx - 2 * sz) < 1e-15
    for r in (2, 3):
        out, errors = _extract(volume, (0, 100, 0, 100, 0, 100), (r, r, r))
        sx, sy, sz = out.GetSpacing()
        assert not errors and abs(sx - sy) < 1e-15 and abs(sx - 2 * sz) < 1e-15


def test_extract_subset_empty_voi_is_an_error():
    volume, _ = _linear_volume()
    out, errors = _extract(volume, (50, 60, 0, 3, 0, 3), (1, 1, 1))
    assert out.GetNumberOfPoints() == 0 and errors and "VOI" in errors[0]


def test_extract_subset_reads_a_plain_image_with_the_description():
    volume, xyz = _linear_volume()
    plain = vtk.vtkImageData()
    plain.ShallowCopy(volume)
    assert not plain.IsA("vtkBCCImageData")
    out, errors = _extract(plain, (0, 100, 0, 100, 0, 100), (2, 2, 2))
    ref, _ = _extract(volume, (0, 100, 0, 100, 0, 100), (2, 2, 2))
    assert not errors and np.array_equal(_positions(out), _positions(ref))


def _probe_line(volume, p1, p2, resolution, scheme=None):
    line = vtkbcc.vtkBCCProbeLineFilter()
    line.SetInputData(volume)
    line.SetPoint1(*p1)
    line.SetPoint2(*p2)
    line.SetResolution(resolution)
    if scheme is not None:
        line.SetScheme(scheme)
    line.Update()
    return line.GetOutput()


def test_plot_over_line_is_exact_for_a_linear_field():
    volume, _ = _linear_volume()
    p1, p2 = (-0.9, -0.8, -0.95), (0.85, 0.9, 0.9)
    out = _probe_line(volume, p1, p2, 200)
    assert out.GetNumberOfPoints() == 201 and out.GetNumberOfCells() == 1
    assert out.GetCell(0).GetNumberOfPoints() == 201
    pos = _positions(out)
    t = np.linspace(0.0, 1.0, 201)[:, None]
    assert np.allclose(pos, np.array(p1) + t * (np.array(p2) - np.array(p1)), atol=1e-14)
    arc = vtk_to_numpy(out.GetPointData().GetArray("arc_length"))
    assert np.allclose(arc, t[:, 0] * math.dist(p1, p2), atol=1e-14)
    mask = vtk_to_numpy(out.GetPointData().GetArray("vtkValidPointMask"))
    a, b, c, d = COEFFICIENTS
    f = vtk_to_numpy(out.GetPointData().GetScalars())
    assert out.GetPointData().GetScalars().GetName() == volume.GetPointData().GetScalars().GetName()
    inside = mask == 1
    assert inside.sum() > 150
    truth = a * pos[:, 0] + b * pos[:, 1] + c * pos[:, 2] + d
    assert np.max(np.abs(f[inside] - truth[inside])) < 1e-12
    xz = vtk_to_numpy(out.GetPointData().GetArray("xz"))
    assert xz.shape == (201, 2)
    assert np.max(np.abs(xz[inside, 0] - pos[inside, 0])) < 1e-12
    assert np.max(np.abs(xz[inside, 1] + pos[inside, 2])) < 1e-12


@pytest.mark.parametrize("scheme", [4, 0, 9, 10])
def test_plot_over_line_agrees_with_the_probe(scheme):
    volume, _ = _linear_volume()
    p1, p2 = (-1.2, 0.3, -0.7), (0.7, -0.2, 1.3)
    out = _probe_line(volume, p1, p2, 97, scheme)
    probe = vtkbcc.vtkBCCProbeFilter()
    probe.SetInputData(out)
    probe.SetSourceData(volume)
    probe.SetScheme(scheme)
    probe.Update()
    name = volume.GetPointData().GetScalars().GetName()
    ours = vtk_to_numpy(out.GetPointData().GetArray(name))
    theirs = vtk_to_numpy(probe.GetOutput().GetPointData().GetArray(name))
    assert np.array_equal(ours, theirs)
    assert np.array_equal(vtk_to_numpy(out.GetPointData().GetArray("vtkValidPointMask")),
                          vtk_to_numpy(probe.GetOutput().GetPointData().GetArray(
                              "vtkValidPointMask")))
