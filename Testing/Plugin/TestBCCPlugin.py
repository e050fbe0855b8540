"""pvbatch test of the BCCVolume ParaView plugin.

Usage: pvbatch TestBCCPlugin.py <plugin .so> <Testing/Data> <Testing/Temporary>

Loads the plugin, drives every proxy it adds through paraview.simple and checks
the fetched data against independent computations: sample positions from the
lattice definition (docs/design.md: sample (i, j, k) at
o + ((i + p/2) sx, (j + p/2) sy, k sz), p = k mod 2), the analytic fields'
formulas, trilinear interpolation of the Cartesian input, an exact count of the
Delaunay tetrahedra, linear interpolation in that mesh by vtkProbeFilter, and
file round trips. It also checks that the plugin's pipeline guard refuses a
stock Contour on a BCC volume (and only there). Nothing is rendered, so no X
display is needed. Exits non-zero on any failure; ctest also fails the test
when any other error is logged.
"""
import math
import os
import sys

import numpy as np

from paraview import servermanager
from paraview.simple import (Contour, Delete, LoadPlugin, NrrdReader, SaveData, Sphere, Wavelet,
                             XMLImageDataReader)
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_FLOAT, VTK_STRING, VTK_UNSIGNED_CHAR
from vtkmodules.vtkCommonDataModel import VTK_TETRA
from vtkmodules.vtkFiltersCore import vtkContourFilter, vtkProbeFilter

PLUGIN, DATA_DIR, TEMP_DIR = sys.argv[1:4]
LATTICE_ARRAY = "BCCLattice"
GUARD_CLASS = "vtkBCCParaViewPipelineGuard"

failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)


class ErrorCatcher:
    """Collects the error messages an algorithm reports (an observed
    ErrorEvent replaces the output window's message)."""

    def __init__(self, algorithm):
        self.messages = []
        algorithm.AddObserver("ErrorEvent", self.catch)

    @calldata_type(VTK_STRING)
    def catch(self, caller, event, message):
        self.messages.append(message)


def scalars(data):
    return vtk_to_numpy(data.GetPointData().GetScalars()).astype(np.float64)


def has_lattice_description(data):
    return data.GetFieldData().GetArray(LATTICE_ARRAY) is not None


def bcc_positions(image):
    """Sample positions of a BCC volume from the lattice definition (x fastest)."""
    e, o, s = image.GetExtent(), image.GetOrigin(), image.GetSpacing()
    k, j, i = np.meshgrid(np.arange(e[4], e[5] + 1), np.arange(e[2], e[3] + 1),
                          np.arange(e[0], e[1] + 1), indexing="ij")
    p = (k & 1) * 0.5  # parity of the absolute plane index
    return np.stack([o[0] + (i + p) * s[0], o[1] + (j + p) * s[1], o[2] + k * s[2]],
                    axis=-1).reshape(-1, 3)


def marschner_lobb(x, fm=6.0, alpha=0.25):
    """Marschner and Lobb, 'An evaluation of reconstruction filters for volume
    rendering', IEEE Visualization 1994, eq. 4."""
    r = np.hypot(x[:, 0], x[:, 1])
    rho_r = np.cos(2.0 * math.pi * fm * np.cos(math.pi * r / 2.0))
    return (1.0 - np.sin(math.pi * x[:, 2] / 2.0) + alpha * (1.0 + rho_r)) / (2.0 * (1.0 + alpha))


def trilinear(volume, origin, spacing, x):
    """Trilinear interpolation of a Cartesian volume[k, j, i] at points x."""
    u = (x - np.asarray(origin)) / np.asarray(spacing)  # continuous (i, j, k)
    n = np.array(volume.shape[::-1])
    base = np.clip(np.floor(u).astype(int), 0, n - 2)
    t = u - base
    value = np.zeros(len(x))
    for corner in range(8):
        d = np.array([(corner >> a) & 1 for a in range(3)])
        w = np.prod(np.where(d == 1, t, 1.0 - t), axis=1)
        idx = base + d
        value += w * volume[idx[:, 2], idx[:, 1], idx[:, 0]]
    return value


def count_delaunay_tetrahedra(dims):
    """Tetrahedra of the BCC Delaunay tetrahedralisation with all four vertices
    among the samples of a dims box. In doubled lattice coordinates
    (X, Y, Z) = (2i + p, 2j + p, k) every tetrahedron has exactly one edge of
    length 2 between primary sites (s, s + 2 e_a) and one between secondary
    sites, perpendicular to it and through s + e_a + sigma e_c (sigma = +-1):
    the four tetrahedra around each primary edge (one per choice of the axis b
    of the secondary edge and of sigma)."""
    nx, ny, nz = dims

    def inside(X, Y, Z):
        p = Z & 1
        i, j = (X - p) // 2, (Y - p) // 2
        return (Z >= 0) & (Z < nz) & (i >= 0) & (i < nx) & (j >= 0) & (j < ny)

    k, j, i = np.meshgrid(np.arange(0, nz, 2), np.arange(ny), np.arange(nx), indexing="ij")
    site = np.stack([2 * i.ravel(), 2 * j.ravel(), k.ravel()])
    total = 0
    for a in range(3):
        ea = np.eye(3, dtype=int)[a][:, None]
        edge_inside = inside(*(site + 2 * ea))
        for b in range(3):
            if b == a:
                continue
            c = 3 - a - b
            eb, ec = np.eye(3, dtype=int)[b][:, None], np.eye(3, dtype=int)[c][:, None]
            for sigma in (-1, 1):
                middle = site + ea + sigma * ec
                total += int(np.count_nonzero(
                    edge_inside & inside(*(middle - eb)) & inside(*(middle + eb))))
    return total


# ---------------------------------------------------------------------------
# Loading the plugin installs the guard as the default executive.
check(vtkContourFilter().GetExecutive().GetClassName() != GUARD_CLASS,
      "no guard before the plugin is loaded")
# Adds BCCAnalyticSource, BCCSislReader, ... to this module's namespace.
LoadPlugin(PLUGIN, remote=False, ns=globals())
check(vtkContourFilter().GetExecutive().GetClassName() == GUARD_CLASS,
      "loading the plugin installs %s" % GUARD_CLASS)
# paraview.simple names the proxies after their menu labels.
for name in ("BCCAnalyticSource", "BCCSislReader", "BCCRawReader", "ResampleToBCC",
             "ResampleBCCToCartesian", "BCCToTetrahedra", "BCCProbe", "BCCGradient"):
    check(name in globals(), "the plugin defines %s" % name)

# ---------------------------------------------------------------------------
# Analytic source: Marschner-Lobb on the true BCC lattice filling [-1, 1]^3.
source = BCCAnalyticSource()
check(source.GetClientSideObject().GetExecutive().GetClassName() == GUARD_CLASS,
      "ParaView keeps the guard as the executive of a new proxy")
bcc = servermanager.Fetch(source)
check(bcc.GetDimensions() == (45, 45, 90), "analytic source is 45x45x90 by default")
check(has_lattice_description(bcc), "analytic source output carries the lattice description")
check(np.allclose(bcc.GetOrigin(), (-1, -1, -1)), "analytic source origin is the box corner")
check(np.allclose(bcc.GetSpacing(), (2 / 44.5, 2 / 44.5, 2 / 89), rtol=1e-12),
      "analytic source spacing sx = L/(n - 0.5), sz = L/(nz - 1)")
positions = bcc_positions(bcc)
bcc_values = scalars(bcc)
error = np.max(np.abs(bcc_values - marschner_lobb(positions)))
check(error < 1e-6, "analytic source samples Marschner-Lobb at the BCC positions (max error %.2g)"
      % error)

source.FieldType = "Sphere"
source.SphereRadius = 0.5
sphere = servermanager.Fetch(source)
error = np.max(np.abs(scalars(sphere) - (np.linalg.norm(positions, axis=1) - 0.5)))
check(error < 1e-6, "FieldType 'Sphere' samples |x| - R (max error %.2g)" % error)
source.FieldType = "Plane Wave"
source.WaveNumber = 7.0
source.PlaneWaveDirection = [0.0, 0.0, 2.0]
source.PlaneWavePhase = 0.2
wave = servermanager.Fetch(source)
error = np.max(np.abs(scalars(wave) - np.cos(7.0 * positions[:, 2] + 0.2)))
check(error < 1e-6, "FieldType 'Plane Wave' samples cos(k d.x + phi) (max error %.2g)" % error)
source.FieldType = "Isotropic Waves"
source.NumberOfWaveDirections = 40
source.WaveSeed = 3
waves = scalars(servermanager.Fetch(source))
check(0.5 < np.sqrt(np.mean(waves ** 2)) < 1.5 and np.all(np.isfinite(waves)),
      "FieldType 'Isotropic Waves' samples a field of RMS about 1")
source.FieldType = "Marschner-Lobb"

source.SizeMode = "Sample Budget"
source.SampleBudget = 2 * 32 ** 3
check(servermanager.Fetch(source).GetDimensions() == (32, 32, 64),
      "a sample budget of 2*32^3 gives a 32x32x64 BCC lattice")
source.SizeMode = "Dimensions"

# Switching the lattice of the same proxy: ParaView's post filter keeps its
# (vtkBCCImageData) output object; the Cartesian data must not become BCC.
source.Lattice = "Cartesian"
switched = servermanager.Fetch(source)
check(not has_lattice_description(switched),
      "a source switched from BCC to Cartesian delivers Cartesian data (no lattice description)")
source.Lattice = "BCC"
check(has_lattice_description(servermanager.Fetch(source)),
      "switched back to BCC, the output carries the lattice description again")

# ---------------------------------------------------------------------------
# Cartesian 64^3 fuel -> BCC 45x45x90 by trilinear interpolation.
fuel_reader = NrrdReader(FileName=os.path.join(DATA_DIR, "fuel_64x64x64_uint8.nhdr"))
fuel = servermanager.Fetch(fuel_reader)
fuel_volume = scalars(fuel).reshape(fuel.GetDimensions()[::-1])
to_bcc = ResampleToBCC(Input=fuel_reader)
fuel_bcc = servermanager.Fetch(to_bcc)
check(fuel_bcc.GetDimensions() == (45, 45, 90), "fuel 64^3 resamples to 45x45x90")
check(has_lattice_description(fuel_bcc), "resampled fuel carries the lattice description")
check(np.allclose(fuel_bcc.GetSpacing(), (math.sqrt(2), math.sqrt(2), math.sqrt(2) / 2)),
      "resampled fuel spacing is (sqrt2 h, sqrt2 h, sqrt2 h / 2)")
expected = trilinear(fuel_volume, fuel.GetOrigin(), fuel.GetSpacing(), bcc_positions(fuel_bcc))
error = np.max(np.abs(scalars(fuel_bcc) - expected))
check(fuel_bcc.GetPointData().GetScalars().GetDataType() == VTK_UNSIGNED_CHAR,
      "Resample To BCC keeps the uint8 type of the fuel by default")
check(error <= 0.5 + 1e-9, "resampled fuel is trilinear interpolation at the BCC positions, "
      "rounded to uint8 (max error %.2g)" % error)
to_bcc.OutputScalarType = "Float"
fuel_float = servermanager.Fetch(to_bcc)
error = np.max(np.abs(scalars(fuel_float) - expected))
check(fuel_float.GetPointData().GetScalars().GetDataType() == VTK_FLOAT and error < 1e-3,
      "with OutputScalarType Float it equals trilinear interpolation (max error %.2g)" % error)
to_cc = ResampleBCCToCartesian(Input=to_bcc)
check(servermanager.Fetch(to_cc).GetPointData().GetScalars().GetDataType() == VTK_FLOAT,
      "Resample BCC To Cartesian keeps the float type of its input by default")
Delete(to_cc)

# ---------------------------------------------------------------------------
# BCC -> tetrahedra.
tets_filter = BCCToTetrahedra(Input=source)
tets = servermanager.Fetch(tets_filter)
expected_cells = count_delaunay_tetrahedra((45, 45, 90))
check(tets.GetNumberOfPoints() == 45 * 45 * 90, "tetrahedral mesh keeps every sample as a point")
check(tets.GetNumberOfCells() == expected_cells, "tetrahedral mesh has the %d Delaunay tetrahedra "
      "of the box (got %d)" % (expected_cells, tets.GetNumberOfCells()))
cell_types = vtk_to_numpy(tets.GetCellTypesArray())
check(bool(np.all(cell_types == VTK_TETRA)), "every cell is a VTK_TETRA")
points = vtk_to_numpy(tets.GetPoints().GetData()).astype(np.float64)
check(np.allclose(points, positions, atol=1e-12), "mesh point ids are the sample ids")
check(np.array_equal(scalars(tets), bcc_values), "mesh point data are the samples")
connectivity = vtk_to_numpy(tets.GetCells().GetConnectivityArray()).reshape(-1, 4)
corners = points[connectivity]
pairs = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]
lengths = np.sort(np.stack([np.linalg.norm(corners[:, a] - corners[:, b], axis=1)
                            for a, b in pairs], axis=1), axis=1)
T = bcc.GetSpacing()[0]
shape = np.array([math.sqrt(3) / 2 * T] * 4 + [T] * 2)
check(np.allclose(lengths, shape, rtol=1e-9),
      "every tetrahedron has 4 edges sqrt(3)/2 T and 2 edges T")

# ---------------------------------------------------------------------------
# BCC -> Cartesian (barycentric) against vtkProbeFilter on the tetrahedral mesh.
to_cc = ResampleBCCToCartesian(Input=source)
cc = servermanager.Fetch(to_cc)
check(not has_lattice_description(cc), "Cartesian resampling output is not marked BCC")
check(np.allclose(cc.GetSpacing(), np.array([T, T, T]) / math.sqrt(2)),
      "Cartesian spacing is (sx, sy, 2 sz) / sqrt2")
probe = vtkProbeFilter()
probe.SetInputData(cc)
probe.SetSourceData(tets)
probe.Update()
valid = vtk_to_numpy(probe.GetOutput().GetPointData().GetArray("vtkValidPointMask")) == 1
probed = vtk_to_numpy(probe.GetOutput().GetPointData().GetArray(
    bcc.GetPointData().GetScalars().GetName())).astype(np.float64)
error = np.max(np.abs(scalars(cc)[valid] - probed[valid]))
check(np.count_nonzero(valid) > 0.9 * cc.GetNumberOfPoints(),
      "most Cartesian points lie inside the tetrahedral mesh")
check(error < 1e-5, "barycentric resampling equals linear interpolation in the mesh "
      "(max error %.2g)" % error)

# ---------------------------------------------------------------------------
# sisl round trip (writer chosen by extension, then the sisl reader).
sisl_file = os.path.join(TEMP_DIR, "TestBCCPlugin.sisl")
SaveData(sisl_file, proxy=source)
sisl = servermanager.Fetch(BCCSislReader(FileName=sisl_file))
check(sisl.GetDimensions() == (45, 45, 90), "sisl file reads back 45x45x90")
check(has_lattice_description(sisl), "sisl reader output carries the lattice description")
check(os.path.isfile(sisl_file + ".json"), "ParaView's sisl writer writes the sidecar")
check(np.allclose(sisl.GetSpacing(), bcc.GetSpacing()) and np.allclose(sisl.GetOrigin(),
                                                                        bcc.GetOrigin()),
      "the sisl reader applies the sidecar: the geometry of the written volume comes back "
      "(spacing %s, written %s)" % (sisl.GetSpacing(), bcc.GetSpacing()))
check(np.array_equal(scalars(sisl), bcc_values), "sisl round trip keeps every sample")
plain_sisl = servermanager.Fetch(BCCSislReader(FileName=sisl_file, UseSidecar=0))
check(np.allclose(plain_sisl.GetSpacing(), (2, 2, 1)),
      "without the sidecar the sisl reader uses sisl's coordinates (2, 2, 1)")
# Rewritten without a sidecar, the old one is removed: it cannot be applied to the new file.
SaveData(sisl_file, proxy=source, WriteSidecar=0)
check(not os.path.exists(sisl_file + ".json"), "writing with WriteSidecar off removes the old sidecar")
# A stale sidecar (written for another file) is an error, not ignored: the reader is
# made (and observed) first, then the sidecar goes stale.
stale_reader = BCCSislReader(FileName=sisl_file)
errors_seen = []
stale_algorithm = stale_reader.GetClientSideObject()
stale_algorithm.AddObserver(
    "ErrorEvent", calldata_type(VTK_STRING)(lambda c, e, m: errors_seen.append(m)))
stale_algorithm.GetExecutive().AddObserver("ErrorEvent", lambda c, e: None)
with open(sisl_file + ".json", "w") as stream:
    stream.write('{"format": "vtkbcc-sisl", "version": 1, "scalar_type": "float32", '
                 '"spacing": [5, 5, 2.5], "origin": [0, 0, 0], "array_name": "f", '
                 '"file_size": 12}\n')
stale_algorithm.Modified()
stale_algorithm.Update()
check(stale_algorithm.GetErrorCode() != 0 and any("stale" in m for m in errors_seen),
      "a stale sisl sidecar is an error (%s)" % (errors_seen[-1].strip().splitlines()[-1]
                                                 if errors_seen else "no error"))
os.remove(sisl_file + ".json")

# raw round trip, with the non-default plane layout.
raw_file = os.path.join(TEMP_DIR, "TestBCCPlugin.bccraw")
SaveData(raw_file, proxy=source, Layout="Separate Cosets")
# A raw file does not describe itself: the file name comes last, once the
# reader knows the dimensions (it reports an error for unset ones).
raw = servermanager.Fetch(BCCRawReader(
    DataDimensions=[45, 45, 90], DataScalarType="Float", Layout="Separate Cosets",
    DataSpacing=list(bcc.GetSpacing()), DataOrigin=list(bcc.GetOrigin()), FileName=raw_file))
check(has_lattice_description(raw), "raw reader output carries the lattice description")
check(np.allclose(raw.GetSpacing(), bcc.GetSpacing()), "raw reader applies DataSpacing")
check(np.array_equal(scalars(raw), bcc_values), "raw round trip keeps every sample")
# The raw writer's sidecar describes the file: the reader needs no property.
described = servermanager.Fetch(BCCRawReader(FileName=raw_file))
check(described.GetDimensions() == (45, 45, 90)
      and np.allclose(described.GetSpacing(), bcc.GetSpacing())
      and np.array_equal(scalars(described), bcc_values),
      "the raw reader applies the sidecar (dimensions, type, layout, geometry)")

# ParaView's XML image-data writer and reader keep the lattice description.
vti_file = os.path.join(TEMP_DIR, "TestBCCPlugin.vti")
SaveData(vti_file, proxy=source)
vti_reader = XMLImageDataReader(FileName=[vti_file])
vti = servermanager.Fetch(vti_reader)
check(has_lattice_description(vti), ".vti round trip keeps the lattice description")
check(vti.GetDimensions() == bcc.GetDimensions()
      and np.allclose(vti.GetOrigin(), bcc.GetOrigin())
      and np.allclose(vti.GetSpacing(), bcc.GetSpacing()), ".vti round trip keeps the geometry")
check(np.array_equal(scalars(vti), bcc_values), ".vti round trip keeps every sample")
vti_tets = servermanager.Fetch(BCCToTetrahedra(Input=vti_reader))
check(vti_tets.GetNumberOfCells() == expected_cells,
      "a BCC filter accepts the plain image data read back from .vti")

# ---------------------------------------------------------------------------
# BCC Probe: linear fields are reproduced exactly by the linear schemes, by
# the orthogonal-projection prefilters (their enumeration texts) and by the
# two-lattice cubic B-spline (whose linear trend is solved exactly), and their
# gradient is the constant coefficient vector.
linear = BCCAnalyticSource(FieldType="Linear", Dimensions=[12, 12, 24], OutputScalarType="Double")
linear_cc = BCCAnalyticSource(FieldType="Linear", Lattice="Cartesian", Dimensions=[12, 12, 12],
                              OutputScalarType="Double")
sphere_points = Sphere(Radius=0.8, ThetaResolution=24, PhiResolution=24)
probed_points = vtk_to_numpy(servermanager.Fetch(sphere_points).GetPoints().GetData())
linear_truth = probed_points.sum(axis=1)  # vtkBCCAnalyticField's default LINEAR: x + y + z
for volume, lattice, scheme in ((linear, "BCC", "Barycentric"),
                                (linear, "BCC", "Quintic Box Spline (Orthogonal Projection)"),
                                (linear, "BCC", "Quintic Box Spline (Projection, 27-Tap FIR)"),
                                (linear, "BCC", "Two-Lattice Cubic B-Spline"),
                                (linear_cc, "Cartesian", "CC Trilinear"),
                                (linear_cc, "Cartesian", "CC Cubic B-Spline (Orthogonal Projection)")):
    probe_proxy = BCCProbe(Input=sphere_points, Source=volume, Scheme=scheme, ComputeGradients=1)
    probed = servermanager.Fetch(probe_proxy)
    name = probed.GetPointData().GetScalars().GetName()
    error = np.max(np.abs(vtk_to_numpy(probed.GetPointData().GetArray(name)) - linear_truth))
    check(error < 1e-6, "BCC Probe with %s reproduces a linear field on %s samples (max error %.2g)"
          % (scheme, lattice, error))
    mask = vtk_to_numpy(probed.GetPointData().GetArray("vtkValidPointMask"))
    check(bool(np.all(mask == 1)), "every probed point inside the volume is marked valid")
    gradient = vtk_to_numpy(probed.GetPointData().GetArray("Gradient"))
    check(gradient.shape == (len(probed_points), 3) and np.allclose(gradient, 1.0, atol=1e-9),
          "BCC Probe with %s gives the constant gradient (1, 1, 1) of x + y + z" % scheme)

# BCC Gradient: every difference estimator is exact on a linear field at every
# sample, the border included (one-sided there).
gradient_filter = BCCGradient(Input=linear)
for method in ("Central Differences 1", "Central Differences 2", "Central Differences 3",
               "Sobel", "Adaptive Grey Level"):
    gradient_filter.Method = method
    estimated = servermanager.Fetch(gradient_filter)
    check(has_lattice_description(estimated), "BCC Gradient output stays BCC (%s)" % method)
    gradient = vtk_to_numpy(estimated.GetPointData().GetArray("Gradient"))
    magnitude = vtk_to_numpy(estimated.GetPointData().GetArray("GradientMagnitude"))
    check(gradient.shape == (12 * 12 * 24, 3) and np.allclose(gradient, 1.0, atol=1e-9)
          and np.allclose(magnitude, math.sqrt(3), atol=1e-9),
          "BCC Gradient (%s) of x + y + z is (1, 1, 1) at every sample" % method)
gradient_filter.Method = "Reconstruction"
gradient_filter.Scheme = "Barycentric"
estimated = servermanager.Fetch(gradient_filter)
interior = np.all(np.abs(bcc_positions(estimated)) < 0.8, axis=1)
gradient = vtk_to_numpy(estimated.GetPointData().GetArray("Gradient"))
check(np.allclose(gradient[interior], 1.0, atol=1e-9),
      "BCC Gradient (Reconstruction, Barycentric) of x + y + z is (1, 1, 1) inside the volume")

# Resample BCC To Cartesian with a chosen scheme: barycentric reproduces the
# linear field inside the volume.
to_cc_scheme = ResampleBCCToCartesian(Input=linear, Scheme="Barycentric")
cc_linear = servermanager.Fetch(to_cc_scheme)
cc_points = np.array([cc_linear.GetPoint(n) for n in range(cc_linear.GetNumberOfPoints())])
inside = np.all(np.abs(cc_points) < 0.8, axis=1)
error = np.max(np.abs(scalars(cc_linear)[inside] - cc_points[inside].sum(axis=1)))
check(bool(inside.any()) and error < 1e-5,
      "Resample BCC To Cartesian with Scheme 'Barycentric' reproduces x + y + z (max error %.2g)"
      % error)

# Scheme 8's former enumeration text stays accepted (scripts that set it by text).
for text in ("Alternating Sheared Trilinear", "Alternative Sheared Trilinear"):
    to_cc_scheme.Scheme = text
    check(to_cc_scheme.GetProperty("Scheme").SMProperty.GetElement(0) == 8,
          "Resample BCC To Cartesian accepts Scheme '%s' (scheme 8)" % text)

# ---------------------------------------------------------------------------
# The guard: a stock Contour refuses the BCC volume, and works elsewhere.
array_name = bcc.GetPointData().GetScalars().GetName()
refused = Contour(Input=source, ContourBy=["POINTS", array_name], Isosurfaces=[0.5])
errors = ErrorCatcher(refused.GetClientSideObject())
refused.UpdatePipeline()
refused_output = servermanager.Fetch(refused)
check(refused_output.GetNumberOfPoints() == 0, "stock Contour on the BCC volume gives no output")
check(len(errors.messages) == 1
      and all("would treat the samples of a BCC lattice as Cartesian" in m
              and '"BCC Contour"' in m for m in errors.messages),
      "stock Contour on the BCC volume reports one error naming the alternative")
if not errors.messages:
    print("       (no error was reported)")

allowed = servermanager.Fetch(Contour(Input=tets_filter, ContourBy=["POINTS", array_name],
                                      Isosurfaces=[0.5]))
check(allowed.GetNumberOfPoints() > 0, "stock Contour on the tetrahedral mesh works")
cartesian = servermanager.Fetch(Contour(Input=Wavelet(), ContourBy=["POINTS", "RTData"],
                                        Isosurfaces=[150]))
check(cartesian.GetNumberOfPoints() > 0, "stock Contour on Cartesian image data works")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
