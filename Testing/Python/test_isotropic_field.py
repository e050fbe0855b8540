"""The isotropic band-limited field and the plane wave of vtkBCCAnalyticField (ISOTROPIC_WAVES,
PLANE_WAVE) against a numpy reference written here from the class documentation: the
Fibonacci directions, the phases of std::mt19937 (numpy's legacy RandomState seeds the same
generator), values and gradients; the properties of a band-limited field (Laplacian -k^2 f,
RMS 1); the source on BCC and CC; the command line; bad parameters."""
import math

import numpy as np
import pytest

import vtkbcc
from vtkbcc import io as bccio

FIELD = vtkbcc.vtkBCCAnalyticField


def reference_waves(count, seed):
    """(directions, phases) of the class comment, computed independently."""
    golden = math.pi * (3.0 - math.sqrt(5.0))
    directions = []
    for n in range(count):
        z = 1.0 - (2.0 * n + 1.0) / count
        r = math.sqrt(max(0.0, 1.0 - z * z))
        directions.append((r * math.cos(golden * n), r * math.sin(golden * n), z))
    raw = np.random.RandomState(seed).randint(0, 2 ** 32, size=count, dtype=np.uint64)
    phases = 2.0 * math.pi * (raw.astype(float) + 0.5) / 2.0 ** 32
    return np.array(directions), phases


def reference_isotropic(x, k, directions, phases):
    """Values (n) and gradients (n x 3) of sqrt(2/N) sum cos(k d . x + phi)."""
    argument = k * x @ directions.T + phases
    scale = math.sqrt(2.0 / len(phases))
    return scale * np.cos(argument).sum(axis=1), -scale * k * np.sin(argument) @ directions


def cxx(field, x):
    values = np.array([field.EvaluateAt(*p) for p in x])
    gradients = np.empty_like(x)
    g = [0.0, 0.0, 0.0]
    for n, p in enumerate(x):
        field.EvaluateGradient(list(p), g)
        gradients[n] = g
    return values, gradients


def isotropic(k=23.0, count=120, seed=7):
    field = FIELD()
    field.SetFieldTypeToIsotropicWaves()
    field.SetWaveNumber(k)
    field.SetNumberOfWaveDirections(count)
    field.SetWaveSeed(seed)
    return field


def test_directions_and_phases_match_the_documented_construction():
    field = isotropic(count=301, seed=12345)
    directions, phases = reference_waves(301, 12345)
    d = [0.0, 0.0, 0.0]
    for n in range(301):
        field.GetWaveDirection(n, d)
        assert d == pytest.approx(directions[n], abs=1e-14)
        assert field.GetWavePhase(n) == pytest.approx(phases[n], abs=1e-12)
    # unit vectors spread over the whole sphere: the mean direction nearly vanishes
    assert np.allclose(np.linalg.norm(directions, axis=1), 1.0)
    assert np.linalg.norm(directions.mean(axis=0)) < 0.01


def test_values_and_gradients_against_numpy():
    k, count, seed = 23.0, 120, 7
    field = isotropic(k, count, seed)
    x = np.random.default_rng(1).uniform(-1.5, 1.5, size=(300, 3))
    values, gradients = cxx(field, x)
    ref_values, ref_gradients = reference_isotropic(x, k, *reference_waves(count, seed))
    assert np.max(np.abs(values - ref_values)) < 1e-11
    assert np.max(np.abs(gradients - ref_gradients)) < 1e-9 * k


def test_band_limited_properties():
    # Every wave has |k| = k: the Laplacian is -k^2 f (finite differences of the C++ field),
    # and the mean square over space is 1 (the sqrt(2/N) normalisation), that of the
    # gradient k^2.
    k = 17.0
    field = isotropic(k, 300, 3)
    x = np.random.default_rng(2).uniform(-1, 1, size=(40, 3))
    step = 1e-3
    for p in x:
        centre = field.EvaluateAt(*p)
        laplacian = sum(field.EvaluateAt(*(p + step * e)) + field.EvaluateAt(*(p - step * e))
                        - 2 * centre for e in np.eye(3)) / step ** 2
        assert laplacian == pytest.approx(-k * k * centre, abs=2e-4 * k * k)
    big = np.random.default_rng(3).uniform(-4, 4, size=(20000, 3))
    values, gradients = cxx(field, big)
    assert np.mean(values ** 2) == pytest.approx(1.0, abs=0.05)
    assert np.mean(np.sum(gradients ** 2, axis=1)) == pytest.approx(k * k, rel=0.05)


def test_plane_wave():
    field = FIELD()
    field.SetFieldTypeToPlaneWave()
    field.SetWaveNumber(9.0)
    field.SetPlaneWaveDirection(1.0, -2.0, 2.0)  # normalised to (1, -2, 2) / 3
    field.SetPlaneWavePhase(0.4)
    assert field.GetFieldTypeAsString() == "PlaneWave"
    d = np.array([1.0, -2.0, 2.0]) / 3.0
    x = np.random.default_rng(4).uniform(-1, 1, size=(100, 3))
    values, gradients = cxx(field, x)
    argument = 9.0 * x @ d + 0.4
    assert np.max(np.abs(values - np.cos(argument))) < 1e-13
    assert np.max(np.abs(gradients + 9.0 * np.sin(argument)[:, None] * d)) < 1e-12


def lattice_positions(volume):
    """Sample positions of design.md's lattice definition (k parity on the absolute index)."""
    dims = volume.GetDimensions()
    origin, spacing = volume.GetOrigin(), volume.GetSpacing()
    k, j, i = np.meshgrid(*[np.arange(n) for n in dims[::-1]], indexing="ij")
    parity = (k % 2) if vtkbcc.is_bcc(volume) else 0 * k
    x = origin[0] + (i + parity / 2) * spacing[0]
    y = origin[1] + (j + parity / 2) * spacing[1]
    z = origin[2] + k * spacing[2]
    return np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)


@pytest.mark.parametrize("lattice", ["bcc", "cc"])
def test_source_samples_the_field(lattice):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    source = vtkbcc.vtkBCCAnalyticSource()
    if lattice == "bcc":
        source.SetLatticeToBCC()
        source.SetDimensions(8, 8, 16)
    else:
        source.SetLatticeToCartesian()
        source.SetDimensions(10, 10, 10)
    source.SetOutputScalarTypeToDouble()
    source.SetFieldType(FIELD.ISOTROPIC_WAVES)
    source.SetWaveNumber(11.0)
    source.SetNumberOfWaveDirections(50)
    source.SetWaveSeed(5)
    assert source.GetNumberOfWaveDirections() == 50 and source.GetWaveSeed() == 5
    source.Update()
    volume = source.GetOutput()
    assert volume.GetPointData().GetScalars().GetName() == "IsotropicWaves"
    values = vtk_to_numpy(volume.GetPointData().GetScalars())
    expected, _ = reference_isotropic(lattice_positions(volume), 11.0, *reference_waves(50, 5))
    assert np.max(np.abs(values - expected)) < 1e-11


def test_bad_parameters_fail_with_reasons():
    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetDimensions(4, 4, 8)
    source.SetFieldType(FIELD.PLANE_WAVE)
    source.SetPlaneWaveDirection(0.0, 0.0, 0.0)
    with pytest.raises(bccio.VTKError, match="PlaneWaveDirection .* must be finite and non-zero"):
        bccio.run_algorithm(source, "cannot sample")
    source.SetPlaneWaveDirection(0.0, 1.0, 0.0)
    source.SetWaveNumber(math.nan)
    with pytest.raises(bccio.VTKError, match="WaveNumber is nan"):
        bccio.run_algorithm(source, "cannot sample")
    field = isotropic(count=10)
    field.SetNumberOfWaveDirections(0)  # clamped
    assert field.GetNumberOfWaveDirections() == 1
    d = [9.0, 9.0, 9.0]
    with bccio.capture_vtk_errors(field) as errors:
        field.GetWaveDirection(1, d)
    assert d == [9.0, 9.0, 9.0] and "out of range" in errors[0]


def test_cli_make(tmp_path, cli):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    out = tmp_path / "iso.vti"
    status, _, err = cli("make", out, "--field", "isotropic-waves", "--lattice", "bcc", "--dims",
                         "10", "10", "20", "--kh", "1.2", "--directions", "40", "--seed", "9",
                         "--type", "double")
    assert status == 0, err
    volume = bccio.read(str(out))
    spacing = volume.GetSpacing()
    h = (spacing[0] * spacing[1] * spacing[2]) ** (1.0 / 3.0)  # volume per sample
    values = vtk_to_numpy(volume.GetPointData().GetScalars())
    expected, _ = reference_isotropic(lattice_positions(volume), 1.2 / h, *reference_waves(40, 9))
    assert np.max(np.abs(values - expected)) < 1e-10
    plane = tmp_path / "plane.vti"
    status, _, err = cli("make", plane, "--field", "plane-wave", "--lattice", "cc", "--dims",
                         "6", "6", "6", "--wave-number", "3", "--direction", "0", "0", "2",
                         "--phase", "0.5", "--type", "double")
    assert status == 0, err
    volume = bccio.read(str(plane))
    z = lattice_positions(volume)[:, 2]
    assert np.allclose(vtk_to_numpy(volume.GetPointData().GetScalars()), np.cos(3 * z + 0.5))
    for bad, message in ((("--field", "sphere", "--kh", "1"), "--kh applies to the fields"),
                         (("--field", "plane-wave", "--directions", "5"),
                          "--directions applies to the field isotropic-waves"),
                         (("--field", "plane-wave", "--direction", "0", "0", "0"),
                          "--direction must be finite and non-zero")):
        status, _, err = cli("make", tmp_path / "bad.vti", "--lattice", "cc", "--dims", "4", "4",
                             "4", *bad)
        assert status == 2 and message in err, err


def test_changing_a_wave_parameter_reexecutes_the_source():
    from vtkmodules.util.numpy_support import vtk_to_numpy

    source = vtkbcc.vtkBCCAnalyticSource()
    source.SetDimensions(6, 6, 12)
    source.SetFieldType(FIELD.ISOTROPIC_WAVES)
    source.SetNumberOfWaveDirections(30)
    source.Update()
    first = vtk_to_numpy(source.GetOutput().GetPointData().GetScalars()).copy()
    for change in (lambda: source.SetWaveSeed(2), lambda: source.SetNumberOfWaveDirections(31),
                   lambda: source.SetWaveNumber(21.0)):
        change()
        source.Update()
        values = vtk_to_numpy(source.GetOutput().GetPointData().GetScalars())
        assert not np.allclose(values, first)
        first = values.copy()
