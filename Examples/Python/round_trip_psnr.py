"""PSNR of the command line's CC -> BCC -> CC round trip on a Cartesian volume.

Usage: python3 round_trip_psnr.py VOLUME [WORKDIR]

Runs ``python3 -m vtkbcc convert VOLUME bcc.vti`` and ``convert bcc.vti cc.vti``
(the default: back onto the recorded Cartesian grid) and, for comparison,
``convert bcc.vti cc_factor.vti --factor 1/sqrt(2)`` (the grid over the BCC
samples' bounds, which drops the last planes), and prints one table: the grid
each gives and its PSNR against the original (peak = the original's value
range), for the restored grid also on its outermost planes and inside them.
"""
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from vtkbcc import io as bccio
from vtkbcc.benchmarks.harness import psnr


def samples(image):
    return vtk_to_numpy(image.GetPointData().GetScalars()).astype(float).reshape(
        image.GetDimensions()[::-1])


def main(volume, workdir):
    def convert(*args):
        subprocess.run([sys.executable, "-m", "vtkbcc", "convert", *args, "-q"], check=True)

    bcc, restored, factor = (os.path.join(workdir, n)
                             for n in ("bcc.vti", "cc.vti", "cc_factor.vti"))
    convert(volume, bcc)
    convert(bcc, restored)
    convert(bcc, factor, "--factor", repr(1.0 / math.sqrt(2.0)))
    original = bccio.read(volume)
    a = samples(original)
    peak = a.max() - a.min()
    print("%s %s, BCC %s" % (os.path.basename(volume), original.GetDimensions(),
                             bccio.read(bcc).GetDimensions()))
    print("| conversion | grid | PSNR (dB) | outermost planes | inside |")
    print("|---|---|---|---|---|")
    r = samples(bccio.read(restored))
    shell = np.ones(a.shape, bool)
    shell[1:-1, 1:-1, 1:-1] = False
    grid = bccio.read(restored).GetDimensions()
    print("| default (recorded grid) | %s | %.2f | %.2f | %.2f |" % (
        "x".join(map(str, grid)), psnr(a, r, peak), psnr(a[shell], r[shell], peak),
        psnr(a[~shell], r[~shell], peak)))
    t = samples(bccio.read(factor))
    nz, ny, nx = t.shape
    print("| --factor 1/sqrt(2) (bounds) | %dx%dx%d | %.2f | - | - |" % (
        nx, ny, nz, psnr(a[:nz, :ny, :nx], t, peak)))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    if len(sys.argv) > 2:
        main(sys.argv[1], sys.argv[2])
    else:
        with tempfile.TemporaryDirectory() as directory:
            main(sys.argv[1], directory)
