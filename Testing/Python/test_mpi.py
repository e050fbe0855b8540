"""MPI runs: `mpirun -np 2 pvbatch --mpi` renders "BCC Volume" like the serial pvbatch, and a
3-rank run of the filters gathers to the serial output (Testing/Python/mpi_filters.py).

Skipped, with the reason, only where MPI or pvbatch is absent (scripts/setup.sh installs
openmpi-bin). Open MPI's settings the runs need (running as root, more ranks than cores) are
passed here, not taken from the user's shell. The rendering tests need a display (xvfb-run).
"""
import glob
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader

HERE = Path(__file__).resolve().parent
RENDER_SCRIPT = HERE.parent / "Plugin" / "BCCPiecesRender.py"
MPIRUN = shutil.which("mpirun")
PVBATCH = shutil.which("pvbatch")
TIMEOUT = 400

pytestmark = pytest.mark.skipif(
    not MPIRUN or not PVBATCH,
    reason="MPI is absent (mpirun: %s, pvbatch: %s); scripts/setup.sh installs openmpi-bin"
    % (MPIRUN, PVBATCH))


def plugin():
    build = os.environ.get("BCC_BUILD_DIR")
    candidates = glob.glob(os.path.join(build, "lib*", "paraview-*", "plugins", "BCCVolume",
                                        "BCCVolume.so")) if build else []
    candidates += glob.glob("/usr/local/lib*/paraview-*/plugins/BCCVolume/BCCVolume.so")
    if not candidates:
        pytest.fail("the BCCVolume plugin was not found (set BCC_BUILD_DIR)")
    return candidates[0]


def environment():
    env = dict(os.environ)
    import vtkbcc
    package_dir = str(Path(vtkbcc.__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join([package_dir] + [p for p in [env.get("PYTHONPATH")] if p])
    # Open MPI: shared-memory transport without the single-copy mechanism that fails in
    # containers, no warnings about unused network interfaces.
    env["OMPI_MCA_btl_vader_single_copy_mechanism"] = "none"
    env["OMPI_MCA_btl_base_warn_component_unused"] = "0"
    return env


def mpirun(ranks, *arguments):
    command = [MPIRUN, "-np", str(ranks), "--oversubscribe"]
    if os.geteuid() == 0:
        command.append("--allow-run-as-root")
    return run(command + [PVBATCH, "--mpi"] + list(arguments))


def run(command):
    result = subprocess.run(command, env=environment(), capture_output=True, text=True,
                            timeout=TIMEOUT)
    return result.returncode, result.stdout + result.stderr


def read_png(path):
    reader = vtkPNGReader()
    reader.SetFileName(str(path))
    reader.Update()
    image = reader.GetOutput()
    nx, ny, _ = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(ny, nx, -1)[..., :3].astype(int)


def test_filters_gather_to_serial_on_3_ranks(tmp_path):
    code, output = mpirun(3, "--symmetric", str(HERE / "mpi_filters.py"), str(tmp_path))
    assert code == 0, output
    assert "mpi_filters: 4 checks passed" in output, output


@pytest.fixture(scope="module")
def volume(tmp_path_factory):
    path = tmp_path_factory.mktemp("mpi") / "ml.sisl"
    code, output = run([PVBATCH, str(RENDER_SCRIPT), plugin(), "write", str(path)])
    assert code == 0 and path.exists(), output
    return path


# Translucent transfer function, 240 x 240 pixels, Mesa llvmpipe, no FXAA (see
# BCCPiecesRender.py). The criterion: every pixel of `mpirun -np 2 pvbatch --mpi`
# within 2/255 of the serial pvbatch image (24 x 24 x 40 Marschner-Lobb, split at the odd
# plane 19; three ranks split at 13 and 26). What is left is the 8-bit rounding of each
# rank's image and of IceT's composites: measured, GPU ray casting and projected tetrahedra
# max 2/255 on 2 ranks (PSNR 58.6 / 58.7 dB), 3/255 on 3 ranks (0.03% of the pixels). With
# FXAA on, ParaView antialiases the parallel image but not the serial one (26/255, 1.0% of
# the pixels above 2/255). Before the GPU ray caster took its rays from the camera instead
# of the rasterised box, four pixels on the silhouette and the piece boundary differed by
# 5-7/255.
MAX_PIXEL_DIFFERENCE = {2: 2, 3: 3}
MIN_PSNR_DB = 55.0


@pytest.mark.parametrize("ranks", [2, 3])
@pytest.mark.parametrize("mapper", ["GPU Ray Casting", "Projected Tetrahedra"])
def test_ranks_render_like_serial(tmp_path, volume, mapper, ranks):
    serial, parallel = tmp_path / "serial.png", tmp_path / "mpi.png"
    code, output = run([PVBATCH, str(RENDER_SCRIPT), plugin(), "render", str(volume), mapper,
                        str(serial)])
    assert code == 0 and "ERR|" not in output, output
    code, output = mpirun(ranks, str(RENDER_SCRIPT), plugin(), "render", str(volume), mapper,
                          str(parallel))
    assert code == 0 and "ERR|" not in output and "WARN|" not in output, output
    a, b = read_png(serial), read_png(parallel)
    assert (a.sum(axis=-1) > 0).mean() > 0.2, "the volume is not drawn"
    difference = np.abs(a - b).max(axis=-1)
    mse = np.mean((a - b) ** 2.0)
    psnr = math.inf if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse)
    print("%s, %d ranks: PSNR %.1f dB, max |d| %d/255, %d pixels above 2/255"
          % (mapper, ranks, psnr, difference.max(), (difference > 2).sum()))
    assert difference.max() <= MAX_PIXEL_DIFFERENCE[ranks]
    assert psnr >= MIN_PSNR_DB


def test_cpu_ray_casting_is_refused_on_pieces(tmp_path, volume):
    code, output = mpirun(2, str(RENDER_SCRIPT), plugin(), "render", str(volume),
                          "CPU Ray Casting", str(tmp_path / "cpu.png"))
    assert "cannot draw a piece of a split volume" in output, output


STOCK_SCRIPT = HERE.parents[1] / "Examples" / "Python" / "paraview_mpi_compositing_residue.py"


def _residue(tmp_path, name, *extra):
    serial, parallel = tmp_path / (name + "_serial.png"), tmp_path / (name + "_mpi.png")
    code, output = run([PVBATCH, str(STOCK_SCRIPT), str(serial)] + list(extra))
    assert code == 0 and "ERR|" not in output, output
    code, output = mpirun(2, str(STOCK_SCRIPT), str(parallel), *extra)
    assert code == 0 and "ERR|" not in output, output
    a, b = read_png(serial), read_png(parallel)
    assert (a.sum(axis=-1) > 0).mean() > 0.2, "the volume is not drawn"
    difference = np.abs(a - b).max(axis=-1)
    return difference.max(), (difference > 2).mean()


def test_cartesian_pieces_composite_like_serial(tmp_path):
    """ "BCC Volume" on a Cartesian volume that ParaView splits (a Wavelet): the pieces are
    cropped like ParaView's own "Volume" representation does, and the GPU ray caster samples
    the serial ray's grid on them, so the MPI image stays within the 8-bit rounding of the
    serial one (measured: max 3/255, no pixel above 2/255 of 57600), closer than stock
    ParaView's "Volume" (7/255, 0.23% of the pixels above 2/255: each piece's rays start a
    step after its own box)."""
    stock_max, stock_share = _residue(tmp_path, "stock")
    ours_max, ours_share = _residue(tmp_path, "bcc", "--bcc-volume", plugin())
    print("max |d|, pixels above 2/255: stock Volume %d/255, %.2f%%; BCC Volume %d/255, %.2f%%"
          % (stock_max, 100 * stock_share, ours_max, 100 * ours_share))
    assert ours_max <= 3
    assert ours_share <= 0.001
