"""MPI run of the suite's filters (test_mpi.py drives it: mpirun -np 3 pvbatch --mpi --symmetric).

Every rank updates its piece (rank of size, one ghost level) of each pipeline below; rank 0
gathers the pieces' ghost-free samples (points not marked DUPLICATEPOINT) into the whole
extent and requires them to equal, exactly, the serial output it computes itself, and every
sample of the whole extent to come from some piece:
- BCC -> Cartesian resampling (vtkBCCResampleToCartesian, barycentric);
- Cartesian -> BCC resampling (vtkBCCResampleFromCartesian, cubic B-spline);
- the gradient (vtkBCCGradientFilter, central differences 3) of a BCC volume read from a
  sisl file (vtkBCCSislReader: each rank reads its piece);
- probing (vtkBCCProbeFilter) a BCC volume at the points of a Cartesian grid.
Prints "mpi_filters: N checks passed" on rank 0; exits non-zero on any failure.
"""
import os
import sys
import tempfile

import numpy as np
import vtkmodules.all as vtk
from vtkmodules.util.numpy_support import vtk_to_numpy

import vtkbcc

controller = vtk.vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId()
size = controller.GetNumberOfProcesses()
GHOST = vtk.vtkDataSetAttributes.GhostArrayName()
WORK = sys.argv[1] if len(sys.argv) > 1 else tempfile.gettempdir()


def bcc_source(dims=(14, 13, 29)):
    src = vtkbcc.vtkBCCAnalyticSource()
    src.SetLatticeToBCC()
    src.SetDimensions(*dims)
    return src


def cartesian_source(dims=(17, 15, 19)):
    src = vtkbcc.vtkBCCAnalyticSource()
    src.SetLatticeToCartesian()
    src.SetDimensions(*dims)
    return src


def pipelines():
    """(name, array, factory): factory() returns the last algorithm of a new pipeline."""
    sisl = os.path.join(WORK, "mpi_filters_volume.sisl")
    if rank == 0:
        writer = vtkbcc.vtkBCCSislWriter()
        writer.SetFileName(sisl)
        source = bcc_source((12, 12, 27))  # (an output port does not keep its producer alive)
        writer.SetInputConnection(source.GetOutputPort())
        if writer.Write() != 1:
            raise SystemExit("cannot write " + sisl)
    controller.Barrier()

    def to_cartesian():
        f = vtkbcc.vtkBCCResampleToCartesian()
        source = bcc_source()
        f.SetInputConnection(source.GetOutputPort())
        return f

    def from_cartesian():
        f = vtkbcc.vtkBCCResampleFromCartesian()
        f.SetMethodToCubicBSpline()
        source = cartesian_source()
        f.SetInputConnection(source.GetOutputPort())
        return f

    def gradient():
        reader = vtkbcc.vtkBCCSislReader()
        reader.SetFileName(sisl)
        f = vtkbcc.vtkBCCGradientFilter()
        f.SetInputConnection(reader.GetOutputPort())
        return f

    def probe():
        points = vtk.vtkRTAnalyticSource()  # a Cartesian grid of probe points in [-1, 1]^3
        points.SetWholeExtent(0, 10, 0, 9, 0, 12)
        transform = vtk.vtkImageChangeInformation()
        transform.SetInputConnection(points.GetOutputPort())
        transform.SetOutputOrigin(-0.95, -0.9, -0.97)
        transform.SetOutputSpacing(0.19, 0.2, 0.16)
        f = vtkbcc.vtkBCCProbeFilter()
        f.SetInputConnection(transform.GetOutputPort())
        volume = bcc_source()
        f.SetSourceConnection(volume.GetOutputPort())
        return f

    return [("resample to Cartesian", None, to_cartesian),
            ("resample from Cartesian", None, from_cartesian),
            ("gradient", "Gradient", gradient),
            ("probe", None, probe)]


def values(image, array):
    data = image.GetPointData()
    arr = data.GetArray(array) if array else data.GetScalars()
    return vtk_to_numpy(arr).reshape(image.GetNumberOfPoints(), -1)


failures = []
checks = 0
for name, array, factory in pipelines():
    algorithm = factory()
    algorithm.UpdatePiece(rank, size, 1)
    piece = vtk.vtkImageData()
    piece.ShallowCopy(algorithm.GetOutputDataObject(0))
    if rank != 0:
        controller.Send(piece, 0, 11)
        continue
    serial_algorithm = factory()
    serial_algorithm.Update()
    serial = serial_algorithm.GetOutputDataObject(0)
    expected = values(serial, array)
    gathered = np.full(expected.shape, np.nan)
    covered = np.zeros(expected.shape[0], bool)
    for source in range(size):
        image = piece if source == 0 else controller.ReceiveDataObject(source, 11)
        got = values(image, array)
        ghosts = image.GetPointData().GetArray(GHOST)
        owned = np.ones(len(got), bool) if ghosts is None else \
            (vtk_to_numpy(ghosts) & vtk.vtkDataSetAttributes.DUPLICATEPOINT) == 0
        e = image.GetExtent()
        for pid in np.nonzero(owned)[0]:
            nx, ny = e[1] - e[0] + 1, e[3] - e[2] + 1
            ijk = [e[0] + pid % nx, e[2] + (pid // nx) % ny, e[4] + pid // (nx * ny)]
            sid = serial.ComputePointId(ijk)
            gathered[sid] = got[pid]
            covered[sid] = True
    checks += 1
    if not covered.all():
        failures.append("%s: %d samples in no piece" % (name, (~covered).sum()))
    elif not np.array_equal(gathered, expected):
        failures.append("%s: gathered pieces differ from the serial output (max %g)"
                        % (name, np.nanmax(np.abs(gathered - expected))))
    else:
        print("mpi_filters: %s: %d pieces gathered = serial (%d samples)" % (name, size, len(expected)))

if rank == 0:
    for failure in failures:
        print("mpi_filters: FAILED", failure)
    print("mpi_filters: %d checks passed" % (checks - len(failures)))
controller.Barrier()
if failures:
    sys.exit(1)
