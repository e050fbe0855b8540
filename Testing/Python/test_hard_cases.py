"""Hard inputs across the filters: they must end in a clear error and an empty
output, never a crash (each case runs in a subprocess, so an abort fails the
test instead of killing pytest)."""
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import vtkbcc

PACKAGE_PARENT = str(Path(vtkbcc.__file__).resolve().parents[1])


def run_case(body, environment=None):
    """Run ``body`` in a fresh interpreter (``environment``: variables to add); returns (exit
    status, stdout+stderr)."""
    script = textwrap.dedent("""
        import sys
        sys.path.insert(0, %r)
        import vtk, vtkbcc
        from vtkmodules.util.misc import calldata_type
        errors = []
        @calldata_type(vtk.VTK_STRING)
        def on_error(caller, event, message):
            errors.append(message)
            print("ERROR:", message)
        def update(algorithm):
            algorithm.AddObserver("ErrorEvent", on_error)
            algorithm.Update()
            return algorithm.GetOutputDataObject(0)
    """ % PACKAGE_PARENT) + textwrap.dedent(body)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          timeout=120, env=dict(os.environ, **(environment or {})))
    return done.returncode, done.stdout + done.stderr


def overcommit_refuses_huge_allocations():
    try:
        return Path("/proc/sys/vm/overcommit_memory").read_text().strip() in ("0", "2")
    except OSError:
        return False


@pytest.mark.skipif(not overcommit_refuses_huge_allocations(),
                    reason="malloc cannot refuse a 200 GiB request on this kernel setting")
@pytest.mark.parametrize("body", [
    # 5.4e10 float samples (200 GiB): a clear out-of-memory error, no output.
    """
    s = vtkbcc.vtkBCCAnalyticSource(); s.SetDimensions(3000, 3000, 6000)
    out = update(s)
    assert errors and out.GetNumberOfPoints() == 0
    print("OK")
    """,
    """
    b = vtkbcc.vtkBCCImageData(); b.SetDimensions(2000, 2000, 4000)
    t = vtkbcc.vtkBCCImageDataToUnstructuredGrid(); t.SetInputData(b)
    out = update(t)
    assert errors and out.GetNumberOfCells() == 0
    print("OK")
    """,
    """
    i = vtk.vtkImageData(); i.SetDimensions(8, 8, 8); i.AllocateScalars(vtk.VTK_FLOAT, 1)
    r = vtkbcc.vtkBCCResampleFromCartesian(); r.SetInputData(i)
    r.SetSizeModeToDimensions(); r.SetOutputDimensions(3000, 3000, 6000)
    out = update(r)
    assert errors and out.GetNumberOfPoints() == 0
    print("OK")
    """,
], ids=["source", "tetrahedra", "resampler"])
@pytest.mark.parametrize("guard", ["budget", "allocator"])
def test_out_of_memory_is_an_error(body, guard):
    """"budget": the memory budget (vtkBCCAllocation.h, MemAvailable here) refuses before
    allocating, naming the bytes; "allocator": with a budget above the request the failed
    allocation itself becomes the error."""
    environment = {"VTKBCC_MEMORY_BUDGET": str(10 ** 15)} if guard == "allocator" else None
    status, output = run_case(body, environment)
    assert status == 0 and "OK" in output, output
    if guard == "budget":
        assert "Memory budget:" in output and "bytes" in output, output
    else:
        assert "Out of memory" in output, output


@pytest.mark.parametrize("body", [
    # Dimensions whose sample count overflows the limits.
    """
    s = vtkbcc.vtkBCCAnalyticSource(); s.SetDimensions(100000, 100000, 200000)
    assert update(s).GetNumberOfPoints() == 0 and errors
    print("OK")
    """,
    # A Cartesian volume of one plane cannot become BCC.
    """
    i = vtk.vtkImageData(); i.SetDimensions(16, 16, 1); i.AllocateScalars(vtk.VTK_UNSIGNED_CHAR, 1)
    r = vtkbcc.vtkBCCResampleFromCartesian(); r.SetInputData(i)
    assert update(r).GetNumberOfPoints() == 0 and errors
    print("OK")
    """,
    # NaN and Inf samples: no crash; only outputs whose support holds them change.
    """
    import math
    i = vtk.vtkImageData(); i.SetDimensions(8, 8, 8); i.AllocateScalars(vtk.VTK_FLOAT, 1)
    a = i.GetPointData().GetScalars(); a.Fill(1.0)
    a.SetValue(100, float("nan")); a.SetValue(200, float("inf"))
    r = vtkbcc.vtkBCCResampleFromCartesian(); r.SetInputData(i)
    out = update(r)
    values = [out.GetPointData().GetScalars().GetValue(n) for n in range(out.GetNumberOfPoints())]
    bad = sum(1 for v in values if not math.isfinite(v))
    assert not errors and 0 < bad < len(values) // 10, bad
    t = vtkbcc.vtkBCCImageDataToUnstructuredGrid(); t.SetInputConnection(r.GetOutputPort())
    assert update(t).GetNumberOfCells() > 0
    print("OK")
    """,
    # One BCC plane has samples but no tetrahedra; converting it is still fine.
    """
    s = vtkbcc.vtkBCCAnalyticSource(); s.SetDimensions(8, 8, 1)
    t = vtkbcc.vtkBCCImageDataToUnstructuredGrid(); t.SetInputConnection(s.GetOutputPort())
    mesh = update(t)
    assert mesh.GetNumberOfPoints() == 64 and mesh.GetNumberOfCells() == 0 and not errors
    c = vtkbcc.vtkBCCResampleToCartesian(); c.SetInputConnection(s.GetOutputPort())
    assert update(c).GetNumberOfPoints() > 0 and not errors
    print("OK")
    """,
], ids=["overflowing-dims", "one-plane-cartesian", "nan-inf-samples", "one-plane-bcc"])
def test_hard_inputs(body):
    status, output = run_case(body)
    assert status == 0 and "OK" in output, output
