#!/usr/bin/env python3
"""Two-lattice cubic B-spline (two-lattice-cubic-bspline): accuracy, setup cost, CT behaviour.

Four tables, printed (a benchmark, not a test: the numbers depend on the
machine and its load):

1. Isotropic band-limited plane waves (directions on a Fibonacci sphere,
   random phases) at |k|h = 0.6, 1.0, 1.4 (h the CC spacing): RMS error of the
   interpolating CC cubic B-spline on CC n^3, and the ratio of the
   two-lattice spline's RMS to it at equal sample count (T = 2^(1/3) h) and
   at 0.707x the count (T = sqrt(2) h), measured beside the exact Fourier
   error kernel (theory, unregularised and at the chosen lambda).
2. The regularisation lambda: RMS at |k|h = 1.0 and conjugate gradient
   iterations, per lambda (how the default 0.03 was picked).
3. Marschner-Lobb in the centre and over nearly the whole box (the faces'
   mirror boundary: Filters/README.md), beside barycentric and the quintic
   box spline.
4. Real CT / MRI volumes (Cartesian, resampled to the equivalent BCC lattice
   T = sqrt(2) h with the prefiltered cubic B-spline): setup (solve) time on
   one thread and on all, iterations, memory of the coefficients and of the
   solver, the sample misfit f - s at the samples (what the regularisation
   damps), and over- / undershoot beyond the data range at random points,
   beside the interpolating quintic box spline (samples within 5 T of the
   faces apart too).

  PYTHONPATH=<build>/lib/python3.11/dist-packages /usr/bin/python3 \\
      Examples/Python/benchmark_two_lattice.py [--quick] [--data DIR] [--brain]

--quick: 8 directions, CC 28^3 (full: 24 directions, CC 36^3), the head only. --data: the folder of
headsq_quarter_64x64x93_int16.nhdr and mni152_t1_197x233x189_uint8.nhdr
(default ../shared/data/volumes); --brain adds the MNI152 brain (6.1 M BCC
samples; minutes).
"""
import argparse
import math
import os
import platform
import random
import time

import numpy as np

import vtkbcc  # import first: fixes the Python types of the suite's objects
import vtkbcc.io
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints, vtkSMPTools
from vtkmodules.vtkCommonDataModel import vtkImageData

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DATA = os.path.join(HERE, "..", "..", "..", "shared", "data", "volumes")
NAME = "two-lattice-cubic-bspline"


# -- exact Fourier error kernels (theory) -------------------------------------
def _sinc(u):
    return np.sinc(u / np.pi)


_R = np.arange(-4, 5)
_G = np.array(np.meshgrid(_R, _R, _R, indexing="ij")).reshape(3, -1).T
_FCC = _G[(_G.sum(1) % 2) == 0]


def theory_cc(xi, h):
    """Mean squared relative error of the interpolating CC cubic B-spline at frequencies xi."""
    nus = 2 * np.pi / h * _G
    phis = np.prod(_sinc((xi[:, None, :] + nus[None]) * h / 2) ** 4, axis=2)
    a = np.prod(2 / 3 + np.cos(xi * h) / 3, axis=1)
    coef = phis / a[:, None]
    zero = np.all(_G == 0, axis=1)
    return np.abs(1 - coef[:, zero][:, 0]) ** 2 + np.sum(coef[:, ~zero] ** 2, axis=1)


def theory_two_lattice(xi, T, lam):
    """The same for the two-lattice spline, regulariser lam R (bccReconstructionTwoLattice.h)."""
    nus = 2 * np.pi / T * _FCC
    phis = np.prod(_sinc((xi[:, None, :] + nus[None]) * T / 2) ** 4, axis=2) * 2.0
    a = phis.sum(1)
    w = xi * T / 2
    r = ((1 - np.prod(np.cos(w), axis=1)) / 2) ** 4
    coef = phis / (a + lam * r)[:, None]
    zero = np.all(_FCC == 0, axis=1)
    return np.abs(1 - coef[:, zero][:, 0]) ** 2 + np.sum(coef[:, ~zero] ** 2, axis=1)


def fibonacci(n):
    i = np.arange(n) + 0.5
    z = 1 - 2 * i / n
    r = np.sqrt(1 - z * z)
    phi = math.pi * (1 + 5 ** 0.5) * i
    return np.column_stack([r * np.cos(phi), r * np.sin(phi), z])


# -- volumes and evaluation ---------------------------------------------------
def bcc_volume(dims, origin, spacing, function):
    image = vtkbcc.vtkBCCImageData()
    image.SetDimensions(*dims)
    image.SetOrigin(*origin)
    image.SetSpacing(*spacing)
    k, j, i = np.meshgrid(np.arange(dims[2]), np.arange(dims[1]), np.arange(dims[0]),
                          indexing="ij")
    p = (k % 2) * 0.5
    values = function(origin[0] + (i + p) * spacing[0], origin[1] + (j + p) * spacing[1],
                      origin[2] + k * spacing[2])
    image.GetPointData().SetScalars(
        numpy_support.numpy_to_vtk(np.ascontiguousarray(values.ravel()), deep=True))
    return image


def cc_volume(n, origin, h, function):
    image = vtkImageData()
    image.SetDimensions(n, n, n)
    image.SetOrigin(origin, origin, origin)
    image.SetSpacing(h, h, h)
    z, y, x = np.meshgrid(*(origin + np.arange(n) * h,) * 3, indexing="ij")
    image.GetPointData().SetScalars(
        numpy_support.numpy_to_vtk(np.ascontiguousarray(function(x, y, z).ravel()), deep=True))
    return image


def evaluate(interp, points):
    pts = vtkPoints()
    pts.SetData(numpy_support.numpy_to_vtk(np.ascontiguousarray(points), deep=True))
    values = vtkDoubleArray()
    interp.EvaluatePoints(pts, values)
    return numpy_support.vtk_to_numpy(values)


def new(name, lam=None):
    interp = vtkbcc.vtkBCCInterpolatorFactory.NewByName(name)
    if lam is not None:
        interp.SetRegularization(lam)
    return interp


def plane_wave_rms(make, volume_of, directions, kh, h, points, seed):
    rng = random.Random(seed)
    total, iterations = 0.0, []
    for d in directions:
        k = d * kh / h
        phase = rng.uniform(0, 2 * math.pi)

        def wave(x, y, z, k=k, phase=phase):
            return np.cos(k[0] * x + k[1] * y + k[2] * z + phase)

        interp = make()
        if not interp.Initialize(volume_of(wave)):
            raise RuntimeError("Initialize failed")
        total += np.mean((evaluate(interp, points) - wave(*points.T)) ** 2)
    return math.sqrt(total / len(directions)), (np.median(iterations) if iterations else 0)


def lattices(n):
    h = 2.0 / (n - 1)
    result = []
    for label, density in (("equal count", 1.0), ("0.707x count", 1 / math.sqrt(2))):
        T = h * (2.0 / density) ** (1.0 / 3.0)
        m = int(math.ceil(2.0 / T)) + 1
        result.append((label, T, m))
    return h, result


def table_band_limited(args, directions, points):
    n = args.cc
    h, bcc_lattices = lattices(n)
    print("\n1. Isotropic plane waves, %d directions, CC %d^3 on [-1,1]^3, RMS over %d points in "
          "[-0.3,0.3]^3" % (len(directions), n, len(points)))
    print("| kh | CC cubic B-spline RMS | lattice | BCC dims | two-lattice RMS | ratio measured | "
          "ratio theory (lambda 0, 0.03) | CG iterations (median) |")
    print("|---|---|---|---|---|---|---|---|")
    theory_dirs = fibonacci(300)

    def cartesian():
        interp = vtkbcc.vtkBCCCartesianInterpolator()
        interp.SetInterpolationModeToCubicBSpline()
        return interp

    for kh in (0.6, 1.0, 1.4):
        cc, _ = plane_wave_rms(cartesian, lambda f: cc_volume(n, -1.0, h, f), directions, kh, h,
                               points, 11)
        tcc = math.sqrt(theory_cc(theory_dirs * kh / h, h).mean())
        for label, T, m in bcc_lattices:
            rms, iterations = plane_wave_rms(
                lambda: new(NAME),
                lambda f, T=T, m=m: bcc_volume((m, m, 2 * m), (-1, -1, -1), (T, T, T / 2), f),
                directions, kh, h, points, 11)
            t0 = math.sqrt(theory_two_lattice(theory_dirs * kh / h, T, 0.0).mean()) / tcc
            t1 = math.sqrt(theory_two_lattice(theory_dirs * kh / h, T, 0.03).mean()) / tcc
            print("| %.1f | %.3e | %s | %dx%dx%d | %.3e | %.3f | %.3f, %.3f | %d |"
                  % (kh, cc, label, m, m, 2 * m, rms, rms / cc, t0, t1, iterations), flush=True)


def table_lambda(args, directions, points):
    n = args.cc
    h, bcc_lattices = lattices(n)
    label, T, m = bcc_lattices[0]
    kh = 1.0
    print("\n2. Regularisation at |k|h = %.1f, %s (BCC %dx%dx%d)" % (kh, label, m, m, 2 * m))
    print("| lambda | RMS | theory RMS (exact kernel) | CG iterations (median) |")
    print("|---|---|---|---|")
    theory_dirs = fibonacci(300)
    for lam in (0.003, 0.01, 0.03, 0.1, 0.3):
        rms, iterations = plane_wave_rms(
            lambda lam=lam: new(NAME, lam),
            lambda f: bcc_volume((m, m, 2 * m), (-1, -1, -1), (T, T, T / 2), f),
            directions, kh, h, points, 11)
        theory = math.sqrt(theory_two_lattice(theory_dirs * kh / h, T, lam).mean() / 2)
        print("| %g | %.3e | %.3e | %d |" % (lam, rms, theory, iterations), flush=True)


def table_marschner_lobb(args):
    print("\n3. Marschner-Lobb (f_M = 6, alpha = 0.25), RMS over 20000 random points, in the "
          "centre and over nearly the whole box")
    print("| BCC dims | region | barycentric | quintic-box-spline | two-lattice-cubic-bspline |")
    print("|---|---|---|---|---|")
    for dims in ((33, 33, 66), (45, 45, 90)):
        source = vtkbcc.vtkBCCAnalyticSource()
        source.SetFieldType(vtkbcc.vtkBCCAnalyticField.MARSCHNER_LOBB)
        source.SetDimensions(*dims)
        source.SetOutputScalarTypeToDouble()
        source.Update()
        field = source.GetField()
        rng = np.random.default_rng(0)
        for region in (0.5, 0.95):
            points = rng.uniform(-region, region, (20000, 3))
            truth = np.array([field.Evaluate(p) for p in points])
            cells = []
            for scheme in ("barycentric", "quintic-box-spline", NAME):
                interp = new(scheme)
                interp.Initialize(source.GetOutput())
                cells.append("%.2e" % math.sqrt(np.mean((evaluate(interp, points) - truth) ** 2)))
            print("| %dx%dx%d | [-%g,%g]^3 | %s |" % (dims + (region, region, " | ".join(cells))),
                  flush=True)


def timed_initialize(interp, volume, threads):
    vtkSMPTools.Initialize(threads)
    start = time.perf_counter()
    ok = interp.Initialize(volume)
    elapsed = time.perf_counter() - start
    if not ok:
        raise RuntimeError("Initialize failed")
    return elapsed


def table_volumes(args, paths):
    print("\n4. CT / MRI volumes resampled to the equivalent BCC lattice (T = sqrt(2) h, "
          "prefiltered cubic B-spline)")
    print("| volume | BCC dims | scheme | setup 1 thread (s) | setup %d threads (s) | "
          "CG iterations | "
          "memory: coefficients + solver (MB) | sample misfit max / RMS (of range) | "
          "the same beyond 5 T from the faces | "
          "overshoot / undershoot beyond the data range (of range) |" % (os.cpu_count() or 1))
    print("|---|---|---|---|---|---|---|---|---|---|")
    all_threads = os.cpu_count() or 1
    for path in paths:
        cartesian = vtkbcc.io.read(path)
        resample = vtkbcc.vtkBCCResampleFromCartesian()
        resample.SetMethodToCubicBSpline()
        resample.SetOutputScalarType(11)  # VTK_DOUBLE
        resample.SetInputData(cartesian)
        resample.Update()
        bcc = resample.GetOutput()
        dims = bcc.GetDimensions()
        samples = numpy_support.vtk_to_numpy(bcc.GetPointData().GetScalars()).astype(np.float64)
        lo, hi = samples.min(), samples.max()
        span = hi - lo
        rng = np.random.default_rng(1)
        bounds = bcc.GetBounds()
        points = np.column_stack([rng.uniform(bounds[2 * a], bounds[2 * a + 1], 200000)
                                  for a in range(3)])
        ids = rng.choice(bcc.GetNumberOfPoints(), 20000, replace=False)
        at_samples = np.array([bcc.GetPoint(int(i)) for i in ids])
        T = bcc.GetSpacing()[0]
        interior = np.min(np.abs(at_samples[:, :, None] - np.array(bounds).reshape(3, 2)[None]),
                          axis=(1, 2)) >= 5 * T
        for scheme in (NAME, "quintic-box-spline"):
            # Sites solved for (the two-lattice solve extends the volume by one
            # extrapolated layer: 1 site along x and y, 2 planes along z, per side) and
            # the padded coefficients held afterwards (3, 3, 5 more per side; the box
            # spline pads by 3, 3, 4).
            grow = (1, 1, 2) if scheme == NAME else (0, 0, 0)
            pad = (3, 3, 5) if scheme == NAME else (3, 3, 4)
            n = np.prod([dims[a] + 2 * grow[a] for a in range(3)])
            padded = np.prod([dims[a] + 2 * (grow[a] + pad[a]) for a in range(3)])
            interp = new(scheme)
            one = timed_initialize(interp, bcc, 1)
            interp = new(scheme)
            many = timed_initialize(interp, bcc, all_threads)
            iterations = "-"  # the solves are direct (bccBoxSplinePrefilter.h)
            # The float solve in place, then the padded float coefficients.
            memory = (padded + n) * 4 / 1e6
            misfit = evaluate(interp, at_samples) - samples[ids]
            values = evaluate(interp, points)
            inner = misfit[interior]
            print("| %s | %dx%dx%d | %s | %.2f | %.2f | %s | %.0f | %.2e / %.2e | %.2e / %.2e | "
                  "%.2e / %.2e |"
                  % (os.path.basename(path).split(".")[0], dims[0], dims[1], dims[2], scheme,
                     one, many, iterations, memory, np.max(np.abs(misfit)) / span,
                     math.sqrt(np.mean(misfit ** 2)) / span, np.max(np.abs(inner)) / span,
                     math.sqrt(np.mean(inner ** 2)) / span, max(0.0, values.max() - hi) / span,
                     max(0.0, lo - values.min()) / span), flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="8 directions, CC 28^3, head only")
    parser.add_argument("--data", default=DEFAULT_DATA, help="folder of the CT / MRI volumes")
    parser.add_argument("--brain", action="store_true", help="add the MNI152 brain (minutes)")
    parser.add_argument("--no-volumes", action="store_true", help="skip table 3")
    args = parser.parse_args()
    # CC n^3 on [-1, 1]^3; errors in [-0.3, 0.3]^3, more than 5 T from the faces
    # (the mirror boundary's effect shrinks about 2.5x per T: Filters/README.md).
    args.cc = 28 if args.quick else 36
    directions = fibonacci(8 if args.quick else 24)
    rng = np.random.default_rng(3)
    points = rng.uniform(-0.3, 0.3, (2000 if args.quick else 5000, 3))
    if not vtkSMPTools.SetBackend("STDThread"):
        print("STDThread backend unavailable; using %s" % vtkSMPTools.GetBackend())
    print("machine: %s, %s, %d logical CPUs, load average %s; VTK SMP backend %s"
          % (platform.node(), platform.processor() or platform.machine(), os.cpu_count() or 1,
             " ".join("%.1f" % v for v in os.getloadavg()), vtkSMPTools.GetBackend()))
    start = time.perf_counter()
    table_band_limited(args, directions, points)
    table_lambda(args, directions, points)
    table_marschner_lobb(args)
    if not args.no_volumes:
        paths = [os.path.join(args.data, "headsq_quarter_64x64x93_int16.nhdr")]
        if args.brain:
            paths.append(os.path.join(args.data, "mni152_t1_197x233x189_uint8.nhdr"))
        missing = [p for p in paths if not os.path.isfile(p)]
        if missing:
            print("\n4. skipped: not found: %s" % ", ".join(missing))
        else:
            table_volumes(args, paths)
    print("\ntotal %.0f s" % (time.perf_counter() - start))


if __name__ == "__main__":
    main()
