"""Writing a BCC volume as .vti with each compression method: write time, read time, size.

    PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 \
        Testing/Benchmarks/BenchmarkVTICompression.py [--volume PATH...] [--size N] [--snapshot FILE.md]

Resamples each volume to BCC in its own type (vtkBCCResampleFromCartesian, trilinear, the
equivalent lattice), then writes it with vtkbcc.io.write (staged, verified, moved: what
`convert` does) once per method (none, zlib, lz4, and what 'auto' picks), three times each,
and reads it back with vtkbcc.io.read (the checked reader): median times, file size and the
samples' exactness. Volumes: the --volume files (default the MNI152 brain and the CT head of
/work/shared/data/volumes when present) and a synthetic N^3 uint8 volume (default 384: a smooth field in a ball, zero
outside, plus uniform noise of 0..3 as on CT). It also prints the quantisation error of the
integer output (RMS and max of rounding, against the double resampling) beside the resampling
error (RMS of BCC -> the original grid against the original samples). Prints tables and,
with --snapshot, writes them to FILE.md; nothing is asserted.
"""
import argparse
import os
import statistics
import sys
import tempfile
import time

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_DOUBLE
from vtkmodules.vtkCommonDataModel import vtkImageData

from vtkbcc import io as bccio
from vtkbcc.vtkBCCFilters import vtkBCCResampleFromCartesian, vtkBCCResampleToCartesian

SHARED = "/work/shared/data/volumes"
DEFAULT_VOLUMES = [os.path.join(SHARED, name) for name in (
    "mni152_t1_197x233x189_uint8.nhdr", "headsq_quarter_64x64x93_int16.nhdr")]


def synthetic(n):
    rng = np.random.default_rng(1)
    z, y, x = np.mgrid[0:n, 0:n, 0:n].astype(np.float32) / n
    v = 127.5 + 100 * np.sin(9 * x) * np.cos(7 * y) * np.sin(5 * z + 2 * x)
    v[(x - .5) ** 2 + (y - .5) ** 2 + (z - .5) ** 2 > .2] = 0
    v += rng.uniform(0, 3, v.shape).astype(np.float32)
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    array = numpy_to_vtk(np.clip(v, 0, 255).astype(np.uint8).ravel(), deep=1)
    array.SetName("Scalars")
    image.GetPointData().SetScalars(array)
    return image


def resample(cartesian, output_type=-1):
    resampler = vtkBCCResampleFromCartesian()
    resampler.SetInputData(cartesian)
    resampler.SetOutputScalarType(output_type)
    start = time.perf_counter()
    bccio.run_algorithm(resampler, "cannot resample")
    return bccio.detach(resampler.GetOutputDataObject(0)), time.perf_counter() - start


def errors(cartesian, bcc):
    """(quantisation RMS, max, resampling RMS) in data units."""
    exact, _ = resample(cartesian, VTK_DOUBLE)
    rounded = vtk_to_numpy(bcc.GetPointData().GetScalars()).astype(np.float64)
    q = rounded - vtk_to_numpy(exact.GetPointData().GetScalars())
    back = vtkBCCResampleToCartesian()
    back.SetInputData(exact)
    back.Update()
    r = vtk_to_numpy(back.GetOutput().GetPointData().GetScalars()) - \
        vtk_to_numpy(cartesian.GetPointData().GetScalars()).astype(np.float64)
    return np.sqrt(np.mean(q * q)), np.max(np.abs(q)), np.sqrt(np.mean(r * r))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--volume", nargs="*", default=[
        path for path in DEFAULT_VOLUMES if os.path.exists(path)])
    parser.add_argument("--size", type=int, default=384)
    parser.add_argument("--snapshot")
    args = parser.parse_args()
    volumes = []
    for path in args.volume:
        volumes.append((os.path.basename(path), bccio.read(path)))
    volumes.append(("synthetic %d^3 uint8" % args.size, synthetic(args.size)))
    lines = ["| volume | BCC samples | resampling s | method | write s | read s | size MB | "
             "size / raw | exact |", "|---|---|---|---|---|---|---|---|---|"]
    quant = ["| volume | type | quantisation RMS | quantisation max | resampling RMS |",
             "|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as folder:
        for name, cartesian in volumes:
            bcc, seconds = resample(cartesian)
            scalars = bcc.GetPointData().GetScalars()
            raw = scalars.GetDataSize() * scalars.GetDataTypeSize()
            reference = vtk_to_numpy(scalars)
            auto = bccio.compression_of(".vti", bcc, {})
            for method in ("none", "zlib", "lz4"):
                path = os.path.join(folder, "%s.vti" % method)
                writes, reads = [], []
                for _ in range(3):
                    start = time.perf_counter()
                    bccio.write(bcc, path, compression=method)
                    writes.append(time.perf_counter() - start)
                    start = time.perf_counter()
                    back = bccio.read(path)
                    reads.append(time.perf_counter() - start)
                exact = np.array_equal(vtk_to_numpy(back.GetPointData().GetScalars()), reference)
                lines.append("| %s | %d | %.2f | %s%s | %.2f | %.2f | %.1f | %.2f | %s |" % (
                    name, bcc.GetNumberOfPoints(), seconds, method,
                    " (auto)" if method == auto else "", statistics.median(writes),
                    statistics.median(reads), os.path.getsize(path) / 1e6,
                    os.path.getsize(path) / raw, "yes" if exact else "NO"))
                print(lines[-1], flush=True)
            qrms, qmax, rrms = errors(cartesian, bcc)
            quant.append("| %s | %s | %.4f | %.4f | %.4f |" % (
                name, scalars.GetDataTypeAsString(), qrms, qmax, rrms))
            print(quant[-1], flush=True)
    text = "\n".join(lines) + "\n\n" + "\n".join(quant) + "\n"
    print()
    print(text)
    if args.snapshot:
        with open(args.snapshot, "w", encoding="utf-8") as stream:
            stream.write("# .vti compression: write time, read time, size\n\n"
                         "Generated by `PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 "
                         "Testing/Benchmarks/BenchmarkVTICompression.py --snapshot "
                         "docs/benchmarks/compression.md` (%s); medians of 3; write = "
                         "vtkbcc.io.write (staged, verified, moved), read = vtkbcc.io.read (the "
                         "checked reader); 'auto' is `convert`'s default. The quantisation table: "
                         "RMS and max of rounding the BCC samples to the integer type against the "
                         "double resampling, beside the resampling error (RMS of BCC -> the "
                         "original grid against its samples), in data units.\n\n%s"
                         % (time.strftime("%Y-%m-%d", time.gmtime()), text))


if __name__ == "__main__":
    sys.exit(main())
