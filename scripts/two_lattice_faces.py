#!/usr/bin/env python3
"""Why the two-lattice cubic B-spline trails the quintic box spline on Fuel (issue 19): the CPU
schemes, without the GPU, on the data of `python3 -m vtkbcc gpu`.

The GPU benchmark's Fuel and Neghip are CC 64^3 (Testing/Data), resampled to BCC 45x45x90 by
vtkBCCResampleFromCartesian's interpolating cubic B-spline (Unser's mirror boundary, 8-bit output,
rounded and clamped); the truth is vtkBCCRayCastMapper on the CC data under the factory's
"cc-cubic-bspline" (the point-symmetric boundary of bccReconstructionCartesian.h) at 0.25 h. This
script prints, with the benchmark's own scene (transfer function, views, truth; its functions):

1. CPU ray-cast PSNR (vtkBCCRayCastMapper, both schemes, default regularisation 0.03 and the
   values given with --lambdas) at the truth's step 0.25 h and at the GPU's step h, for three
   BCC volumes of Fuel: the benchmark's; the same sites with their samples taken from the
   reference (gpu_ray_cast.reference_samples: 8-bit, rounded); the CC volume with the faces'
   outermost sample planes replaced by their neighbours (gpu_ray_cast.without_face_planes: on
   Fuel the -x face holds a 4x6 block of 255 in a plane of 0 next to ~92, the inlet), resampled as
   the benchmark does and judged against its own truth; for the first also the share of the
   squared error in the footprint of those planes and the PSNR outside it.
2. Point samples (as the benchmark's "Where the error lies" table, FACE_POINTS random points):
   the opacity-weighted RMS error by distance from the faces for the regularisations given, on
   Marschner-Lobb (analytic truth), Fuel and Neghip. A smaller regularisation lowers Fuel's
   point error (below the quintic's total at 0.003) but not its rendering PSNR at the GPU's
   step (part 1), and raises the total on Marschner-Lobb and Neghip, where the default is the
   best of those tried.

Run (about 2 minutes at 256 pixels here):
  PYTHONPATH=build/lib/python3.11/dist-packages xvfb-run -a /usr/bin/python3 \\
      scripts/two_lattice_faces.py --data Testing/Data [--size 256] [--lambdas 0.01 0.003]
"""
import argparse
import os

import numpy as np

from vtkbcc import io as bccio
from vtkbcc.benchmarks import gpu_ray_cast as gb
from vtkbcc.benchmarks import harness

SCHEMES = (("box-spline", None), ("two-lattice", None))


def cpu(bcc, scheme, regularization, prop, views, size, step):
    """vtkBCCRayCastMapper images of ``bcc`` under the factory scheme of the GPU scheme key."""
    from vtkbcc.vtkBCCFilters import vtkBCCInterpolatorFactory
    from vtkbcc.vtkBCCRendering import vtkBCCRayCastMapper

    caster = vtkBCCRayCastMapper()
    caster.SetInputData(bcc)
    interpolator = vtkBCCInterpolatorFactory.NewByName(gb.SCHEMES_BY_KEY[scheme][2])
    if regularization is not None:
        interpolator.SetRegularization(regularization)
    caster.SetInterpolator(interpolator)
    caster.SetSampleDistance(step)
    return [np.clip(harness.render_to_image(caster, camera, size, prop)[0], 0.0, 1.0)
            for camera in views]


def renderings(data, size, lambdas):
    cc = bccio.read(os.path.join(data, "fuel_64x64x64_uint8.nhdr"))
    h = gb.cc_spacing(cc)
    low, high = cc.GetPointData().GetScalars().GetRange()
    prop = gb.transfer_function(low, high, h)
    views = gb.cameras(cc.GetBounds(), 3)
    truth = gb.truth_images(None, cc, None, prop, views, size, 0.25 * h)
    bcc = gb.resampled(cc)
    cc_without = gb.without_face_planes(cc)
    truth_without = gb.truth_images(None, cc_without, None, prop, views, size, 0.25 * h)
    masks = gb.face_plane_footprint(truth, truth_without)
    volumes = (("benchmark's BCC Fuel", bcc, truth),
               ("samples from the reference", gb.reference_samples(cc, bcc), truth),
               ("without the faces' sample planes", gb.resampled(cc_without), truth_without))
    schemes = SCHEMES + tuple(("two-lattice", lam) for lam in lambdas)
    print("1. Fuel, CPU ray casting, %d px, 3 views, PSNR dB against the truth (0.25 h); "
          "footprint of the faces' planes: %.2f%% of the pixels" % (size, 100.0 * masks.mean()))
    for name, volume, reference in volumes:
        for step in (0.25 * h, h):
            cells = []
            for scheme, lam in schemes:
                images = cpu(volume, scheme, lam, prop, views, size, step)
                cell = "%s%s %.3f" % (scheme, "" if lam is None else " (lambda %g)" % lam,
                                      gb.mean_psnr(images, reference))
                if volume is bcc:
                    share, outside = gb.split_error(images, reference, masks)
                    cell += " [%.1f%% in the footprint, %.3f outside]" % (100.0 * share, outside)
                cells.append(cell)
            print("  %-34s step %.2f h: %s" % (name, step / h, "; ".join(cells)), flush=True)


def points(data, lambdas):
    print("2. Point samples: opacity-weighted RMS error, %% of the range, by distance from the "
          "faces (%s)" % ", ".join("%g-%g h" % b for b in gb.FACE_BANDS))
    volumes = [("marschner-lobb", "Marschner-Lobb")
               + gb.marschner_lobb(gb.Settings(), gb.Settings().ml_bcc_dims)]
    for key, filename in (("fuel", "fuel_64x64x64_uint8.nhdr"),
                          ("neghip", "neghip_64x64x64_uint8.nhdr")):
        volumes.append((key, key.capitalize()) + gb.data_volume(data, filename))
    for key, label, cc, bcc, field in volumes:
        low, high = cc.GetPointData().GetScalars().GetRange()
        prop = gb.transfer_function(low, high, gb.cc_spacing(cc))
        for lam in (None,) + tuple(lambdas):
            rows = gb.face_band_errors(key, label, cc, bcc, field, prop,
                                       ("box-spline", "two-lattice") if lam is None
                                       else ("two-lattice",), regularization=lam)
            for r in rows:
                if r["scheme"] is None:
                    continue
                print("  %-15s %-12s %-14s all %.4g | %s" % (
                    label, r["scheme"], "default" if lam is None else "lambda %g" % lam,
                    r["all"], " | ".join("-" if b is None else "%.4g" % b for b in r["bands"])))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="Testing/Data")
    parser.add_argument("--size", type=int, default=256)
    parser.add_argument("--lambdas", type=float, nargs="*", default=[0.01, 0.003])
    args = parser.parse_args()
    keeper = harness.display_keeper()
    renderings(args.data, args.size, args.lambdas)
    points(args.data, args.lambdas)
    keeper.Finalize()


if __name__ == "__main__":
    main()
