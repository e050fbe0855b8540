"""``python3 -m vtkbcc``: inspect, make and convert BCC and Cartesian volumes.

Subcommands::

    info FILE                 describe a volume (lattice, size, range, CC/BCC equivalent)
    make OUT --field F ...    sample an analytic field on a BCC or Cartesian lattice
    convert IN OUT            resample Cartesian <-> BCC, or change a BCC volume's format
    report                    speed against error of every reconstruction scheme
    projected                 projected tetrahedra: BCC vs stock VTK, CC and ray casting
    gpu                       GPU ray casting: BCC schemes vs stock VTK on CC
    slicing                   texture slicing: BCC vs CC and the GPU ray casters
    prefilters                projection prefilters: theory, FIR fit, setup time and memory
    shading                   shading defaults: gradient sources per mapper
    isotropic                 isotropic band-limited fields: BCC and CC frontiers, theory

Exit status: 0 on success, 2 for usage errors (bad options, unknown
extension, a lattice the output format cannot hold), 1 for failures (missing
or unreadable file, a method that does not fit the input's lattice, a VTK
error, a result that is empty or not finite), 130 on Ctrl-C and 143 on
SIGTERM. Errors print one line, never a traceback. An interrupted or failed
command leaves an existing output file as it was (writes go through a staging
folder beside it, removed on every exit path).

``--threads N`` (make, convert, gradient, probe) sets the threads of the
suite's parallel loops (vtkBCCSMPTools; 0 = all cores, the default).
"""
import argparse
import contextlib
import json
import math
import os
import shlex
import sys
import time
import warnings

from vtkmodules.util.vtkConstants import VTK_DOUBLE, VTK_FLOAT

from . import io as bccio
from .benchmarks import harness as bccharness
from .benchmarks import reconstruction as bccreport
from .vtkBCCFilters import (vtkBCCAnalyticField, vtkBCCGradientFilter,
                            vtkBCCResampleFromCartesian, vtkBCCResampleToCartesian)

EXIT_OK = 0
EXIT_FAILURE = 1
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT
EXIT_TERMINATED = 143  # 128 + SIGTERM
#: the largest count or dimension an option takes (VTK's extents are int)
MAX_COUNT = 2 ** 31 - 1
#: the most threads --threads takes
MAX_THREADS = 4096

PROG = "python3 -m vtkbcc"

#: --field choices -> vtkBCCAnalyticField::FieldType
FIELDS = {"marschner-lobb": vtkBCCAnalyticField.MARSCHNER_LOBB,
          "sphere": vtkBCCAnalyticField.SPHERE,
          "chirp": vtkBCCAnalyticField.RADIAL_CHIRP,
          "blobs": vtkBCCAnalyticField.GAUSSIAN_BLOBS,
          "linear": vtkBCCAnalyticField.LINEAR,
          "quadratic": vtkBCCAnalyticField.QUADRATIC,
          "isotropic-waves": vtkBCCAnalyticField.ISOTROPIC_WAVES,
          "plane-wave": vtkBCCAnalyticField.PLANE_WAVE}
#: the fields with a wave number (--wave-number, --kh)
WAVE_FIELDS = ("isotropic-waves", "plane-wave")
#: --method choices per direction -> the resampler's Method value
CC_TO_BCC_METHODS = {"trilinear": vtkBCCResampleFromCartesian.TRILINEAR,
                     "bspline": vtkBCCResampleFromCartesian.CUBIC_BSPLINE}
BCC_TO_CC_METHODS = {"nearest": vtkBCCResampleToCartesian.NEAREST,
                     "barycentric": vtkBCCResampleToCartesian.BARYCENTRIC}
#: gradient --method choices -> vtkBCCGradientFilter::Method
GRADIENT_METHODS = {"cd1": vtkBCCGradientFilter.CENTRAL_DIFFERENCES_1,
                    "cd2": vtkBCCGradientFilter.CENTRAL_DIFFERENCES_2,
                    "cd3": vtkBCCGradientFilter.CENTRAL_DIFFERENCES_3,
                    "sobel": vtkBCCGradientFilter.SOBEL,
                    "adaptive": vtkBCCGradientFilter.ADAPTIVE_GREY_LEVEL,
                    "reconstruction": vtkBCCGradientFilter.RECONSTRUCTION}
#: output formats made for BCC volumes: convert copies a BCC input into them
BCC_FORMATS = (".sisl", ".raw")


def _factory():
    from .vtkBCCFilters import vtkBCCInterpolatorFactory

    return vtkBCCInterpolatorFactory


def all_scheme_names():
    """Names of every reconstruction scheme (vtkBCCInterpolatorFactory numbering)."""
    factory = _factory()
    return [factory.GetSchemeName(n) for n in range(factory.GetNumberOfSchemes())]


def bcc_scheme_names():
    """Names of the schemes that reconstruct BCC volumes."""
    factory = _factory()
    return [factory.GetSchemeName(n) for n in range(factory.GetNumberOfSchemes())
            if factory.IsBCCScheme(n)]


def bcc_scheme_choices():
    """Every name ``--scheme`` accepts for a BCC volume: the names, then the aliases
    (former names, see vtkBCCInterpolatorFactory)."""
    factory = _factory()
    aliases = [factory.GetAlias(n) for n in range(factory.GetNumberOfAliases())
               if factory.IsBCCScheme(factory.GetAliasScheme(n))]
    return bcc_scheme_names() + aliases


def scheme_number(name):
    """The factory number of a scheme name or alias (UsageError for an unknown one)."""
    number = _factory().GetSchemeFromName(name)
    if number < 0:
        raise UsageError("unknown scheme %r; known: %s" % (name, ", ".join(all_scheme_names())))
    return number


class UsageError(Exception):
    """A command line that cannot work whatever the files hold (exit status 2)."""


class LatticeMismatch(Exception):
    """The input's lattice does not fit what was asked (exit status 1)."""


class ResultError(Exception):
    """A command made a volume that must not be written: no samples, or non-finite
    values the input did not have (exit status 1; the output file is left alone)."""


def _non_finite_count(array):
    """How many values of a vtkDataArray are NaN or infinite (0 for integer arrays)."""
    import numpy
    from vtkmodules.util.numpy_support import vtk_to_numpy

    values = vtk_to_numpy(array)
    if not numpy.issubdtype(values.dtype, numpy.floating):
        return 0
    return int(values.size - numpy.count_nonzero(numpy.isfinite(values)))


def check_result(data, what, source=None):
    """ResultError unless ``data`` (made by ``what``) has samples whose point arrays are
    finite wherever ``source``'s are: a resampling of a volume with NaN samples may carry
    them over (and into gradients), but an analytic field or a finite input must give
    finite output."""
    if data is None or data.GetNumberOfPoints() == 0:
        raise ResultError("%s made an empty volume; nothing was written" % what)
    scalars = data.GetPointData().GetScalars()
    if scalars is None or scalars.GetNumberOfTuples() == 0:
        raise ResultError("%s made no samples; nothing was written" % what)
    if _non_finite_count(scalars) == scalars.GetNumberOfValues():
        raise ResultError("%s made only NaN/infinite samples; nothing was written" % what)
    source_scalars = source.GetPointData().GetScalars() if source is not None else None
    source_finite = source_scalars is None or _non_finite_count(source_scalars) == 0
    point_data = data.GetPointData()
    for index in range(point_data.GetNumberOfArrays()):
        array = point_data.GetArray(index)
        if array is None:
            continue
        bad = _non_finite_count(array)
        if bad and source_finite:
            raise ResultError("%s made %d NaN/infinite value(s) of %d in %s (overflow?); "
                              "nothing was written" % (what, bad, array.GetNumberOfValues(),
                                                       array.GetName() or "the scalars"))


# ----------------------------------------------------------------------------
# Progress
class TextProgress:
    """A one-line progress bar on a text stream, fed by VTK ProgressEvents, with the time
    used and an estimate of the time left."""

    def __init__(self, enabled, stream=None, width=32):
        self.enabled = enabled
        self.stream = stream if stream is not None else sys.stderr
        self.width = width
        self._shown = None
        self._started = {}
        self._interactive = self.stream.isatty()

    def callback(self, label):
        """A function of the progress fraction that draws ``label`` and a bar."""
        def update(fraction):
            if not self.enabled:
                return
            percent = int(max(0.0, min(1.0, fraction)) * 100)
            if not self._interactive and percent % 10 and percent != 100:
                return  # a log file gets every tenth step, a terminal every one
            if (label, percent) == self._shown:
                return
            if self._shown is not None and self._shown[0] != label:
                self.stream.write("\n")
            now = time.perf_counter()
            elapsed = now - self._started.setdefault(label, now)
            left = elapsed * (100 - percent) / percent if percent else None
            filled = self.width * percent // 100
            line = "%-12s [%s%s] %3d%% %s%s" % (
                label, "#" * filled, "." * (self.width - filled), percent,
                bccharness.format_duration(elapsed),
                ", about %s left" % bccharness.format_duration(left) if left is not None
                and percent < 100 else "")
            self.stream.write("\r" + line.ljust(self.width + 44))
            self.stream.flush()
            self._shown = (label, percent)
        return update

    def observe(self, algorithm, label):
        """Draw ``algorithm``'s ProgressEvents under ``label``."""
        update = self.callback(label)
        algorithm.AddObserver("ProgressEvent", lambda caller, _event: update(caller.GetProgress()))

    def finish(self):
        """End the bar's line (when one was drawn)."""
        if self._shown is not None:
            self.stream.write("\n")
            self.stream.flush()
            self._shown = None


# ----------------------------------------------------------------------------
# Describing a volume
def _equivalent_extent(resampler, data):
    """Output dimensions, spacing and origin the resampler would produce for ``data``.

    Only the resampler's RequestInformation runs, so ``info`` reports exactly
    what ``convert`` would make, without resampling anything.
    """
    from vtkmodules.vtkCommonDataModel import vtkDataObject
    from vtkmodules.vtkCommonExecutionModel import vtkStreamingDemandDrivenPipeline

    resampler.SetInputData(data)
    bccio.run_algorithm(resampler, "cannot size the equivalent lattice", information_only=True)
    info = resampler.GetOutputInformation(0)
    extent = info.Get(vtkStreamingDemandDrivenPipeline.WHOLE_EXTENT())
    dims = [extent[2 * a + 1] - extent[2 * a] + 1 for a in range(3)]
    return dims, list(info.Get(vtkDataObject.SPACING())), list(info.Get(vtkDataObject.ORIGIN()))


def describe(data, path=None):
    """A dict describing the volume ``data`` (what ``info --json`` prints)."""
    from . import as_bcc, is_bcc

    bcc = is_bcc(data)
    volume = as_bcc(data) if bcc else data
    scalars = data.GetPointData().GetScalars()
    result = {}
    if path is not None:
        result["file"] = os.fspath(path)
        result["format"] = bccio.format_name(path)
    result["lattice"] = "bcc" if bcc else "cc"
    result["dimensions"] = list(data.GetDimensions())
    result["extent"] = list(data.GetExtent())
    result["spacing"] = list(data.GetSpacing())
    result["origin"] = list(data.GetOrigin())
    result["bounds"] = list(volume.GetBounds())
    result["samples"] = data.GetNumberOfPoints()
    if scalars is not None:
        components = scalars.GetNumberOfComponents()
        result["array"] = scalars.GetName()
        result["scalar_type"] = scalars.GetDataTypeAsString()
        result["components"] = components
        result["value_range"] = [list(scalars.GetRange(c)) for c in range(components)]
    if bcc:
        result["true_bcc"] = bool(volume.IsTrueBCC())
        result["lattice_spacing"] = volume.GetLatticeSpacing()
        result["primary_samples"] = volume.GetNumberOfSamplesOfSubLattice(0)
        result["secondary_samples"] = volume.GetNumberOfSamplesOfSubLattice(1)
        result["tetrahedra"] = volume.GetNumberOfCells()
        from .vtkBCCFilters import vtkBCCResampleToCartesian
        resampler = vtkBCCResampleToCartesian()
        dims, spacing, origin = _equivalent_extent(resampler, volume)
        if resampler.GetUsedSourceGrid():
            rule = "the Cartesian grid it was resampled from (field data BCCCartesianGrid)"
        else:
            rule = "CC spacing T/sqrt(2) over the same bounds (Theussl et al. 2001)"
        lattice = "cc"
    else:
        result["voxels"] = data.GetNumberOfCells()
        from .vtkBCCFilters import vtkBCCResampleFromCartesian
        dims, spacing, origin = _equivalent_extent(vtkBCCResampleFromCartesian(), data)
        rule = "BCC cube edge T = sqrt(2) h (Theussl et al. 2001)"
        lattice = "bcc"
    result["equivalent"] = {
        "lattice": lattice, "dimensions": dims, "spacing": spacing, "origin": origin,
        "samples": dims[0] * dims[1] * dims[2], "rule": rule,
    }
    return result


def _format_number(value):
    return "%.6g" % value


def _format_triple(values, separator=" "):
    return separator.join(_format_number(v) for v in values)


def format_description(d):
    """The human-readable text of a describe() dict."""
    rows = []
    if "file" in d:
        rows.append(("file", "%s (%s)" % (d["file"], d["format"])))
    if d["lattice"] == "bcc":
        kind = "true" if d["true_bcc"] else "scaled"
        rows.append(("lattice", "BCC (%s, T = %s)" % (kind, _format_number(d["lattice_spacing"]))))
    else:
        rows.append(("lattice", "Cartesian"))
    rows.append(("dimensions", " x ".join(str(n) for n in d["dimensions"])))
    rows.append(("spacing", _format_triple(d["spacing"])))
    rows.append(("origin", _format_triple(d["origin"])))
    b = d["bounds"]
    rows.append(("bounds", " x ".join("[%s, %s]" % (_format_number(b[2 * a]),
                                                     _format_number(b[2 * a + 1]))
                                       for a in range(3))))
    if "scalar_type" in d:
        rows.append(("scalars", "%s: %s, %d component%s" % (
            d["array"] or "(unnamed)", d["scalar_type"], d["components"],
            "" if d["components"] == 1 else "s")))
        rows.append(("value range", "; ".join("[%s, %s]" % (_format_number(lo), _format_number(hi))
                                               for lo, hi in d["value_range"])))
    else:
        rows.append(("scalars", "(none)"))
    if d["lattice"] == "bcc":
        rows.append(("samples", "%d (primary %d, secondary %d)" % (
            d["samples"], d["primary_samples"], d["secondary_samples"])))
        rows.append(("tetrahedra", str(d["tetrahedra"])))
    else:
        rows.append(("samples", str(d["samples"])))
        rows.append(("voxels", str(d["voxels"])))
    e = d["equivalent"]
    rows.append(("equivalent %s" % ("CC" if e["lattice"] == "cc" else "BCC"),
                 "%s = %d samples, spacing %s (%s)" % (
                     " x ".join(str(n) for n in e["dimensions"]), e["samples"],
                     _format_triple(e["spacing"]), e["rule"])))
    width = max(len(name) for name, _ in rows)
    return "\n".join("%-*s  %s" % (width, name, value) for name, value in rows)


# ----------------------------------------------------------------------------
# Argument parsing
def _integer(text, low, high):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError("%r is not an integer" % text) from None
    if value < low:
        raise argparse.ArgumentTypeError(
            "%d is not positive" % value if low == 1 else "%d is below %d" % (value, low))
    if value > high:
        raise argparse.ArgumentTypeError("%d is too large (at most %d)" % (value, high))
    return value


def _positive_int(text):
    return _integer(text, 1, MAX_COUNT)


def _thread_count(text):
    return _integer(text, 0, MAX_THREADS)


def _header_size(text):
    return _integer(text, 0, 2 ** 62)


def _seed(text):
    return _integer(text, 0, 2 ** 31 - 1)


def _finite_float(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("%r is not a number" % text) from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError("%s is not a finite number" % text)
    return value


def _dimension(text):
    value = _positive_int(text)
    if value < 2:
        raise argparse.ArgumentTypeError("a dimension must be at least 2, got %d" % value)
    return value


def _positive_float(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("%r is not a number" % text) from None
    if not value > 0 or not math.isfinite(value):
        raise argparse.ArgumentTypeError("%s is not a positive number" % text)
    return value


def _add_raw_input_options(parser):
    group = parser.add_argument_group(
        "headerless input",
        "describe a .raw input without a .json sidecar (they override the sidecar); "
        "--raw-type, --raw-spacing and --raw-origin also apply to .sisl input")
    group.add_argument("--raw-lattice", choices=("bcc", "cc"), help="lattice (default bcc)")
    group.add_argument("--raw-dims", nargs=3, type=_positive_int, metavar=("NX", "NY", "NZ"),
                       help="storage dimensions")
    group.add_argument("--raw-type", choices=sorted(bccio.SCALAR_TYPES),
                       help="element type")
    group.add_argument("--raw-components", type=_positive_int, metavar="N",
                       help="components per sample (default 1)")
    group.add_argument("--raw-byte-order", choices=("little", "big"),
                       help="byte order (default little)")
    group.add_argument("--raw-header-size", type=_header_size, metavar="BYTES",
                       help="bytes to skip at the start (default 0)")
    group.add_argument("--raw-layout", choices=("interleaved", "cosets"),
                       help="plane order: interleaved (k = 0, 1, 2, ...; the default) or "
                            "cosets (all primary planes, then all secondary)")
    group.add_argument("--raw-spacing", nargs=3, type=_positive_float, metavar=("SX", "SY", "SZ"),
                       help="sample spacing (default 1 1 0.5 for BCC, 1 1 1 for CC)")
    group.add_argument("--raw-origin", nargs=3, type=_finite_float, metavar=("OX", "OY", "OZ"),
                       help="origin (default 0 0 0)")


def _add_raw_output_options(parser):
    group = parser.add_argument_group("headerless output", "how a .raw output is written")
    group.add_argument("--layout", choices=("interleaved", "cosets"),
                       help="plane order of a BCC .raw output (default interleaved)")
    group.add_argument("--byte-order", choices=("little", "big"),
                       help="byte order of a .raw output (default little)")


def _add_common_options(parser):
    group = parser.add_argument_group("output control")
    group.add_argument("--progress", action="store_true",
                       help="draw a progress bar on stderr even when it is not a terminal")
    group.add_argument("-q", "--quiet", action="store_true",
                       help="print nothing but errors (no progress bar, no summary)")
    _add_threads_option(group)


def _add_threads_option(parser):
    parser.add_argument("--threads", type=_thread_count, metavar="N",
                        help="threads of the suite's parallel loops (0 = all cores, the "
                             "default; 1 = one thread); vtkBCCSMPTools, also VTKBCC_THREADS")


def build_parser():
    """The argparse parser of ``python3 -m vtkbcc``."""
    parser = argparse.ArgumentParser(
        prog=PROG,
        description="Inspect, make and convert volumes on Body-Centered Cubic (BCC) and "
                    "Cartesian (CC) lattices.",
        epilog="Formats by extension: %s (.nhdr/.nrrd read only; .sisl BCC only; .mha/.mhd "
               "Cartesian only). A .raw file is described by a <file>.raw.json sidecar, "
               "written with it. Exit status: 0 ok, 1 failure, 2 usage error."
               % ", ".join(bccio.READABLE_EXTENSIONS))
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    sub.required = True

    info = sub.add_parser(
        "info", help="describe a volume",
        description="Print a volume's lattice, dimensions, spacing, origin, bounds, scalars, "
                    "value range, sample and cell counts, and its equivalent on the other "
                    "lattice (Theussl et al. 2001: a BCC lattice of cube edge T = sqrt(2) h "
                    "matches a CC grid of spacing h).")
    info.add_argument("file", metavar="FILE", help="volume to describe")
    info.add_argument("--json", action="store_true", help="print JSON instead of text")
    _add_raw_input_options(info)
    info.set_defaults(func=command_info)

    make = sub.add_parser(
        "make", help="sample an analytic field",
        description="Sample an analytic field on a BCC or Cartesian lattice filling a box "
                    "(vtkBCCAnalyticSource) and write it.",
        epilog="Example: %s make ml.vti --field marschner-lobb --lattice bcc --budget 262144"
               % PROG)
    make.add_argument("output", metavar="OUT", help="file to write (.vti, .sisl, .raw, .mha)")
    make.add_argument("--field", required=True, choices=list(FIELDS),
                      help="the analytic field")
    make.add_argument("--lattice", required=True, choices=("bcc", "cc"), help="sampling lattice")
    size = make.add_mutually_exclusive_group(required=True)
    size.add_argument("--dims", nargs=3, type=_dimension, metavar=("NX", "NY", "NZ"),
                      help="samples per axis (BCC: nz = 2 nx makes a true BCC lattice)")
    size.add_argument("--budget", type=_positive_int, metavar="N",
                      help="total sample count to approach (BCC n x n x 2n, CC n^3)")
    make.add_argument("--bounds", nargs=6, type=_finite_float,
                      metavar=("XMIN", "XMAX", "YMIN", "YMAX", "ZMIN", "ZMAX"),
                      help="physical box (default -1 1 -1 1 -1 1)")
    make.add_argument("--fm", type=_finite_float, help="Marschner-Lobb f_M (default 6)")
    make.add_argument("--alpha", type=_finite_float, help="Marschner-Lobb alpha (default 0.25)")
    make.add_argument("--chirp-c", type=_finite_float, metavar="C",
                      help="chirp c in cos(c^2 r^2)")
    make.add_argument("--radius", type=_positive_float, help="sphere radius (default 0.75)")
    make.add_argument("--seed", type=_seed,
                      help="seed of the blobs or of the isotropic waves' phases (default 1)")
    wave = make.add_mutually_exclusive_group()
    wave.add_argument("--wave-number", type=_positive_float, metavar="K",
                      help="isotropic-waves / plane-wave: |k| in radians per unit length "
                           "(default 20)")
    wave.add_argument("--kh", type=_positive_float, metavar="KH",
                      help="isotropic-waves / plane-wave: |k| h, h the spacing of a Cartesian grid "
                           "of the output's sample density (the cube root of the volume per "
                           "sample: h for CC, T / 2^(1/3) for a BCC lattice of cube edge T)")
    make.add_argument("--directions", type=_positive_int, metavar="N",
                      help="isotropic-waves: number of wave directions (Fibonacci sphere; "
                           "default 300)")
    make.add_argument("--direction", nargs=3, type=_finite_float, metavar=("X", "Y", "Z"),
                      help="plane-wave: direction of the wave vector (default 1 0 0)")
    make.add_argument("--phase", type=_finite_float, help="plane-wave: phase in radians (default 0)")
    make.add_argument("--type", choices=("float", "double"), default="float",
                      help="scalar type (default float)")
    _add_raw_output_options(make)
    _add_common_options(make)
    make.set_defaults(func=command_make)

    convert = sub.add_parser(
        "convert", help="resample Cartesian <-> BCC or change format",
        description="Resample a Cartesian volume to BCC (vtkBCCResampleFromCartesian), a BCC "
                    "volume to Cartesian (vtkBCCResampleToCartesian), or copy a BCC volume "
                    "into another format. Without --to, a Cartesian input becomes BCC and a "
                    "BCC input becomes Cartesian, except that a BCC input written to a "
                    "BCC format (.sisl, .raw) is copied. --to bcc on a BCC input (or "
                    "--to cc on a Cartesian one) is a lossless format conversion. A BCC "
                    "volume made from a Cartesian one records that grid (field data "
                    "BCCCartesianGrid), and BCC -> CC without --dims/--factor restores it "
                    "exactly (dimensions, spacing, origin).",
        epilog="Example: %s convert fuel.nhdr fuel_bcc.vti --method bspline" % PROG)
    convert.add_argument("input", metavar="IN", help="volume to read")
    convert.add_argument("output", metavar="OUT", help="file to write")
    convert.add_argument("--to", choices=("bcc", "cc"), help="lattice of the output")
    convert.add_argument("--method", choices=list(CC_TO_BCC_METHODS) + list(BCC_TO_CC_METHODS),
                         help="reconstruction: trilinear (default) or bspline (prefiltered "
                              "cubic B-spline) for CC -> BCC; barycentric (default, linear "
                              "in the Delaunay tetrahedra) or nearest for BCC -> CC")
    convert.add_argument("--scheme", choices=bcc_scheme_choices(), metavar="SCHEME",
                         help="BCC -> CC with any BCC reconstruction scheme instead of "
                              "--method: %s" % ", ".join(bcc_scheme_names()))
    sizing = convert.add_mutually_exclusive_group()
    sizing.add_argument("--dims", nargs=3, type=_dimension, metavar=("NX", "NY", "NZ"),
                        help="output dimensions")
    sizing.add_argument("--factor", type=_positive_float, metavar="F",
                        help="spacing factor: BCC T = F h (default sqrt(2)) for CC -> BCC, "
                             "CC h = F T for BCC -> CC (default: the recorded Cartesian grid "
                             "of a volume made from one, else F = 1/sqrt(2))")
    convert.add_argument("--type", choices=("same", "float", "double"),
                         help="output scalar type of a resampling (default same: the "
                              "input's type, rounded and clamped for integer types, so "
                              "uint8 stays 1 byte per sample; a format copy keeps it always)")
    _add_raw_input_options(convert)
    _add_raw_output_options(convert)
    _add_common_options(convert)
    convert.set_defaults(func=command_convert)

    gradient = sub.add_parser(
        "gradient", help="estimate gradients on the samples of a BCC volume",
        description="Write a BCC volume with the arrays Gradient and GradientMagnitude "
                    "(vtkBCCGradientFilter): central differences 1, 2 or 3 (thesis eq. "
                    "3.8-3.11), Sobel, adaptive grey level, or the analytic gradient of a "
                    "reconstruction scheme at the samples.",
        epilog="Example: %s gradient ml.vti ml_grad.vti --method cd3" % PROG)
    gradient.add_argument("input", metavar="IN", help="BCC volume to read")
    gradient.add_argument("output", metavar="OUT", help="BCC volume to write (.vti)")
    gradient.add_argument("--method", choices=list(GRADIENT_METHODS), default="cd3",
                          help="estimator (default cd3)")
    gradient.add_argument("--scheme", choices=bcc_scheme_choices(), metavar="SCHEME",
                          help="scheme of --method reconstruction: %s"
                               % ", ".join(bcc_scheme_names()))
    _add_raw_input_options(gradient)
    _add_common_options(gradient)
    gradient.set_defaults(func=command_gradient)

    probe = sub.add_parser(
        "probe", help="reconstruct a volume's value (and gradient) at points",
        description="Evaluate a reconstruction scheme (vtkBCCInterpolator) at world "
                    "positions and print one line per point: x y z value [gx gy gz].",
        epilog="Example: %s probe ml.vti --scheme quintic-box-spline --at 0 0 0 --at 0.1 0 0"
               % PROG)
    probe.add_argument("input", metavar="VOLUME", help="volume to read (BCC or Cartesian)")
    probe.add_argument("--at", nargs=3, type=_finite_float, action="append",
                       metavar=("X", "Y", "Z"),
                       help="a point (repeat for more)")
    probe.add_argument("--points-file", metavar="FILE",
                       help="text file with one 'x y z' (or x,y,z) per line")
    probe.add_argument("--scheme", metavar="SCHEME",
                       help="scheme name (default barycentric for BCC, cc-trilinear for CC): %s"
                            % ", ".join(all_scheme_names()))
    probe.add_argument("--view", nargs=3, type=_finite_float, metavar=("DX", "DY", "DZ"),
                       help="view direction of the view-dependent schemes")
    probe.add_argument("--gradient", action="store_true", help="also print the gradient")
    probe.add_argument("--json", action="store_true", help="print JSON instead of text")
    _add_raw_input_options(probe)
    probe.add_argument("-q", "--quiet", action="store_true", help="print nothing but results")
    probe.add_argument("--progress", action="store_true", help=argparse.SUPPRESS)
    _add_threads_option(probe)
    probe.set_defaults(func=command_probe)

    report = sub.add_parser(
        "report", help="speed against error of the reconstruction schemes",
        description="Measure every reconstruction scheme (BCC schemes on BCC volumes, Cartesian "
                    "ones on Cartesian volumes, and VTK's trilinear vtkImageInterpolator) on "
                    "Marschner-Lobb, the radial chirp and a sphere at equal sample counts: RMS "
                    "and max error at random points, gradient angle error, throughput on one "
                    "thread and on all, PSNR of ray-cast images against the analytic field, "
                    "and ray-casting times beside the thesis's Table 7.2. Writes report.md, "
                    "results.json, speed_vs_error.png and images.png and prints the tables. "
                    "The full report also runs the projected-tetrahedra, GPU ray-casting and "
                    "texture-slicing benchmarks (see 'projected', 'gpu', 'slicing') when an X "
                    "display is available, and the isotropic band-limited fields (see "
                    "'isotropic'; --quick runs their quick variant): about 25 minutes on 2 shared "
                    "cores, --quick about 40 seconds; it prints its estimate first, then every "
                    "step with the time left.",
        epilog="Example: %s report --quick --out report-quick" % PROG)
    report.add_argument("--out", default="report-output",
                        help="output folder (default ./report-output)")
    report.add_argument("--quick", action="store_true",
                        help="10^5 points, two pairings, small images (the README demo)")
    report.add_argument("--points", type=_positive_int, metavar="N",
                        help="random points per field (default 10^6; --quick 10^5)")
    report.add_argument("--pairings", nargs="+", metavar="P",
                        help="lattice pairings among: %s" % ", ".join(
                            p.key for p in bccreport.PAIRINGS))
    report.add_argument("--fields", nargs="+", metavar="F", choices=list(bccreport.FIELDS),
                        help="fields among: %s (default all)" % ", ".join(bccreport.FIELDS))
    report.add_argument("--schemes", nargs="+", metavar="S",
                        help="scheme names (GetSchemeName(), or %s; default all)"
                             % bccreport.VTK_REFERENCE)
    report.add_argument("--image-size", type=_positive_int, metavar="PIXELS",
                        help="side of the PSNR images (default 160; --quick 64)")
    report.add_argument("--timing-image-size", type=_positive_int, metavar="PIXELS",
                        help="side of the ray-casting timing images (default 256; --quick 96)")
    report.add_argument("--repeats", type=_positive_int, metavar="N",
                        help="runs per throughput figure, the median is kept (default 5; --quick 3)")
    report.add_argument("--threads", type=_positive_int, metavar="N",
                        help="threads of the 'all threads' figures (default: every usable core)")
    report.add_argument("--seed", type=_seed, help="random seed (default 2003)")
    report.add_argument("--data", metavar="DIR",
                        help="folder with %s for the ray-casting timings (default $BCC_DATA_DIR "
                             "or a Testing/Data found near the package)"
                             % " and ".join(bccreport.DATA_FILES))
    report.add_argument("--no-raycast-timings", action="store_true",
                        help="skip the ray-casting timings")
    report.add_argument("--no-projected", action="store_true",
                        help="skip the projected-tetrahedra benchmark (the full report runs it "
                             "when an X display is available; --quick always skips it)")
    report.add_argument("--no-slicing", action="store_true",
                        help="skip the texture-slicing benchmark (the full report runs it when an "
                             "X display is available; --quick always skips it)")
    report.add_argument("--no-gpu", action="store_true",
                        help="skip the GPU ray-casting benchmark (the full report runs it when an "
                             "X display is available; --quick always skips it)")
    report.add_argument("--no-isotropic", action="store_true",
                        help="skip the isotropic band-limited fields (see 'isotropic'; --quick "
                             "runs its quick variant)")
    report.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    report.set_defaults(func=command_report)

    gpu = sub.add_parser(
        "gpu", help="GPU ray casting: BCC schemes against vtkGPUVolumeRayCastMapper on CC",
        description="vtkBCCGPURayCastMapper with every GPU scheme on Marschner-Lobb (BCC 45x45x90 "
                    "and 51x51x102 against CC 64^3), Fuel and Neghip (CC 64^3 and their cubic "
                    "B-spline resampling to BCC) and, with --brain, the MNI152 brain, against "
                    "VTK's vtkGPUVolumeRayCastMapper on the Cartesian volume at the same sample "
                    "distance: frame-time ratios (interleaved frames, medians over views) and "
                    "PSNR against the ground truth (CPU ray caster on the analytic field or the "
                    "CC data under the cubic B-spline); MIP and iso-surface; the thesis's Table "
                    "7.2 beside. Writes gpu_ray_cast.md, gpu_ray_cast.json and "
                    "gpu_ray_cast_speed_error.png. Needs an X display. About 8 minutes here "
                    "(2 shared cores, software OpenGL), --quick about a minute; it prints its "
                    "estimate first, then every step with the time left.",
        epilog="Example: xvfb-run -a %s gpu --out gpu-bench --data Testing/Data "
               "--brain ../shared/data/volumes/mni152_t1_197x233x189_uint8.nhdr" % PROG)
    gpu.add_argument("--out", default="gpu-output", help="output folder (default ./gpu-output)")
    gpu.add_argument("--data", metavar="DIR",
                     help="folder with the Fuel and Neghip files (default $BCC_DATA_DIR or a "
                          "Testing/Data found near the package; without it Marschner-Lobb only)")
    gpu.add_argument("--brain", metavar="NHDR",
                     help="the MNI152 brain (197x233x189); skipped with a message when absent")
    gpu.add_argument("--quick", action="store_true",
                     help="128 pixels, one view, Marschner-Lobb only (about a minute)")
    gpu.add_argument("--size", type=_positive_int, metavar="PIXELS",
                     help="window size (default 512; --quick 128)")
    gpu.add_argument("--repeats", type=_positive_int, metavar="N",
                     help="timed frames per view and mapper (default 3)")
    gpu.add_argument("--schemes", nargs="+", metavar="S",
                     help="GPU schemes among: sheared, nearest, barycentric, trilinear-2, cosine, "
                          "box-spline (default all)")
    gpu.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    gpu.set_defaults(func=command_gpu)

    projected = sub.add_parser(
        "projected", help="projected tetrahedra: BCC against stock VTK, CC and ray casting",
        description="Benchmark vtkBCCProjectedTetrahedraMapper on Fuel, Neghip (BCC 45x45x90 "
                    "resampled from CC 64^3) and Marschner-Lobb with a sparse and a dense "
                    "transfer function: (a) against stock vtkProjectedTetrahedraMapper on the "
                    "identical tetrahedral mesh, (b) BCC against the mapper's CC mode per "
                    "optical model and shading scheme, (c) against vtkGPUVolumeRayCastMapper "
                    "with each image's error against a ground truth, (d) structure statistics "
                    "beside the thesis's Table 7.4, and the EXACT against the TRAVERSAL "
                    "visibility order. Writes projected.md, projected.json, projected_times.png "
                    "and projected_images.png and prints the tables. Needs an X display "
                    "(xvfb-run -a). A full run takes 6 to 10 minutes on 2 shared cores with "
                    "software OpenGL (--quick about 1 minute); it prints its estimate first, "
                    "then every step with the time left.",
        epilog="Example: xvfb-run -a %s projected --quick --out projected-quick" % PROG)
    projected.add_argument("--out", default="projected-output",
                           help="output folder (default ./projected-output)")
    projected.add_argument("--data", metavar="DIR",
                           help="folder with fuel_64x64x64_uint8.nhdr and "
                                "neghip_64x64x64_uint8.nhdr (default $BCC_DATA_DIR or a "
                                "Testing/Data found near the package; without one, "
                                "Marschner-Lobb only)")
    projected.add_argument("--quick", action="store_true",
                           help="data volumes shrunk to 32^3 (BCC 22x22x44), Marschner-Lobb CC "
                                "32^3 / BCC 23x23x46, 256 pixels, the oblique view, fewer frames")
    projected.add_argument("--size", type=_positive_int, metavar="PIXELS",
                           help="window side in pixels (default 512; --quick 256)")
    projected.add_argument("--repeats", type=_positive_int, metavar="N",
                           help="timed frames per view after the first, sparse TF (default 5; "
                                "--quick 2)")
    projected.add_argument("--dense-repeats", type=_positive_int, metavar="N",
                           help="timed frames with the dense TF, first view only (default 3)")
    projected.add_argument("--stock-repeats", type=_positive_int, metavar="N",
                           help="timed frames of stock vtkProjectedTetrahedraMapper, first view "
                                "only (default 1: seconds per frame on a million tetrahedra)")
    projected.add_argument("--views", nargs="+", metavar="V",
                           help="views among oblique, near-axis, near-diagonal (default all; "
                                "the first one is the view of the images and the dense TF)")
    projected.add_argument("--volumes", nargs="+", metavar="VOL",
                           help="volumes among fuel, neghip, marschner-lobb (default all)")
    projected.add_argument("--models", nargs="+", metavar="M",
                           help="optical models / shading schemes among linear, exponential, "
                                "pre-int, pre-int-gouraud, pre-int-phong, pre-integrated-gouraud "
                                "(default all; pre-int is always measured)")
    projected.add_argument("--no-stock", action="store_true",
                           help="skip stock vtkProjectedTetrahedraMapper")
    projected.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    projected.set_defaults(func=command_projected)

    slicing = sub.add_parser(
        "slicing", help="texture slicing: BCC against CC and the GPU ray casters",
        description="Benchmark vtkBCCTextureSlicingMapper (thesis chapter 4) on Fuel, Neghip "
                    "(BCC 45x45x90 resampled from CC 64^3) and Marschner-Lobb: 3D slicing per "
                    "scheme and 2D slicing (on the planes, multi-texture blending, "
                    "pre-integrated) on BCC and CC, shaded 3D, vtkGPUVolumeRayCastMapper on CC "
                    "and vtkBCCGPURayCastMapper on BCC; median frame times of alternated frames "
                    "and PSNR against a ground truth; the issue's ratios beside the thesis's "
                    "Table 7.3. Writes slicing.md, slicing.json and slicing_times.png. Needs an "
                    "X display (xvfb-run -a). About 4 minutes on 2 shared cores with software "
                    "OpenGL (--quick under a minute).",
        epilog="Example: xvfb-run -a %s slicing --quick --out slicing-quick" % PROG)
    slicing.add_argument("--out", default="slicing-output",
                         help="output folder (default ./slicing-output)")
    slicing.add_argument("--data", metavar="DIR",
                         help="folder with fuel_64x64x64_uint8.nhdr and neghip_64x64x64_uint8.nhdr "
                              "(default $BCC_DATA_DIR or a Testing/Data found near the package; "
                              "without one, Marschner-Lobb only)")
    slicing.add_argument("--brain", metavar="NHDR",
                         help="the MNI152 brain (197x233x189): frame times of 3D/2D slicing and "
                              "the GPU ray casters; skipped with a message when absent")
    slicing.add_argument("--quick", action="store_true",
                         help="256 pixels, 2 frames, the oblique view, data volumes shrunk")
    slicing.add_argument("--size", type=_positive_int, metavar="PIXELS",
                         help="window side in pixels (default 512)")
    slicing.add_argument("--repeats", type=_positive_int, metavar="N",
                         help="timed frames per view after the first (default 5)")
    slicing.add_argument("--views", nargs="+", metavar="V",
                         help="views among oblique, near-axis, near-diagonal (default oblique "
                              "near-axis)")
    slicing.add_argument("--volumes", nargs="+", metavar="VOL",
                         help="volumes among fuel, neghip, marschner-lobb (default all)")
    slicing.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    slicing.set_defaults(func=command_slicing)

    prefilters = sub.add_parser(
        "prefilters", help="projection prefilters: theory, FIR fit, setup time and memory",
        description="The orthogonal-projection prefilters of the quintic box spline (BCC) and "
                    "the cubic B-spline (CC): their RMS error on isotropic band-limited plane "
                    "waves from the exact Fourier error kernels, the 27-tap FIR fit, and the "
                    "time and peak memory of Initialize() for every prefilter. Writes "
                    "prefilters.md and prefilters.json. No X display needed.",
        epilog="Example: %s prefilters --quick --out prefilters-quick" % PROG)
    prefilters.add_argument("--out", default="prefilters-output",
                            help="output folder (default ./prefilters-output)")
    prefilters.add_argument("--quick", action="store_true",
                            help="one small volume pair, one repetition, no memory measurement")
    prefilters.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    prefilters.set_defaults(func=command_prefilters)
    memory = sub.add_parser(
        "memory", help="peak memory per stage, BCC beside the stock Cartesian analogue",
        description="Peak resident memory each stage adds (resampling CC -> BCC, interpolator "
                    "set-ups; each in a fresh child process) and its time, for BCC and for the "
                    "stock Cartesian analogue (vtkImageReslice, vtkImageInterpolator, "
                    "vtkImageBSplineCoefficients), in bytes per sample, with the BCC/CC ratio; "
                    "and the bytes of the samples. Writes memory.md and memory.json. Linux only "
                    "(/proc); no X display needed.",
        epilog="Example: %s memory --size 512 --out memory-512" % PROG)
    memory.add_argument("--volume", metavar="FILE",
                        help="Cartesian volume (default: the MNI152 T1 head when found)")
    memory.add_argument("--size", type=_positive_int, metavar="N",
                        help="a synthetic N^3 uint8 volume instead (e.g. 512)")
    memory.add_argument("--out", default="memory-output",
                        help="output folder (default ./memory-output)")
    memory.add_argument("--quick", action="store_true", help="a synthetic 48^3 volume")
    memory.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    memory.set_defaults(func=command_memory)
    shading = sub.add_parser(
        "shading", help="shading defaults: gradient sources of every mapper",
        description="Benchmark the gradient sources of every BCC mapper for shading: the angle "
                    "error against the analytic gradient of Marschner-Lobb (BCC 45x45x90) and "
                    "shaded images of CT-like volumes (the CT head and MNI152 brain of --volumes, "
                    "Fuel, Neghip, Nucleon of --data) resampled to BCC, per mapper and gradient "
                    "source: PSNR against a fine reference (quintic box spline, T/8), the "
                    "cross-hatch ratio over flat regions, median frame times. Writes shading.md, "
                    "shading.json and PNGs. The OpenGL mappers need an X display (xvfb-run -a; "
                    "skipped without one). About 5 minutes on 2 shared cores with software "
                    "OpenGL (--quick under 2 minutes).",
        epilog="Example: xvfb-run -a %s shading --quick --volumes ../shared/data/volumes" % PROG)
    shading.add_argument("--out", default="shading-output",
                         help="output folder (default ./shading-output)")
    shading.add_argument("--data", metavar="DIR",
                         help="folder with fuel, neghip and nucleon .nhdr (default $BCC_DATA_DIR "
                              "or a Testing/Data found near the package)")
    shading.add_argument("--volumes", metavar="DIR",
                         help="folder with headsq_quarter_64x64x93_int16.nhdr and "
                              "mni152_t1_197x233x189_uint8.nhdr (e.g. ../shared/data/volumes); "
                              "each is skipped with a message when absent")
    shading.add_argument("--only", nargs="+", metavar="VOL",
                         help="volumes among ct-head, mni152, fuel, neghip, nucleon (default all; "
                              "--quick: ct-head nucleon)")
    shading.add_argument("--quick", action="store_true",
                         help="128 pixels, one timed frame, 20000 points, reference at T/4")
    shading.add_argument("--size", type=_positive_int, metavar="PIXELS",
                         help="image side in pixels (default 256)")
    shading.add_argument("--repeats", type=_positive_int, metavar="N",
                         help="timed frames per method (default 3)")
    shading.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    shading.set_defaults(func=command_shading)
    isotropic = sub.add_parser(
        "isotropic", help="isotropic band-limited fields: BCC and CC frontiers and theory",
        description="Every scheme variant (one per scheme and prefilter) on sums of plane waves "
                    "with directions spread evenly over the sphere (random phases) at several "
                    "|k| h, on CC, BCC of equal sample count and BCC of 0.707x the count: RMS "
                    "error, single-threaded time per point (variants interleaved), the frontier "
                    "table, the predicted errors of Blu and Unser's exact Fourier error kernel, "
                    "and the error per direction of single plane waves. Writes isotropic.md, "
                    "isotropic.json, isotropic_speed_vs_error.png and isotropic_directions.png "
                    "and prints the tables.",
        epilog="Example: %s isotropic --quick --out isotropic-quick" % PROG)
    isotropic.add_argument("--out", default="isotropic-output",
                           help="output folder (default ./isotropic-output)")
    isotropic.add_argument("--quick", action="store_true",
                           help="CC 32^3, |k|h 0.6 1.0 1.4, 2 10^4 points, 16 plane waves")
    isotropic.add_argument("--kh", nargs="+", type=_positive_float, metavar="KH",
                           help="|k| h values (default 0.6 0.8 1.0 1.2 1.4)")
    isotropic.add_argument("--points", type=_positive_int, metavar="N",
                           help="random points (default 2 10^5; --quick 2 10^4)")
    isotropic.add_argument("--directions", type=_positive_int, metavar="N",
                           help="wave directions of the isotropic field (default 300)")
    isotropic.add_argument("--plane-waves", type=_positive_int, metavar="N",
                           help="directions of the error per direction (default 48; --quick 16)")
    isotropic.add_argument("--rounds", type=_positive_int, metavar="N",
                           help="interleaved timing rounds, the median is kept (default 7)")
    isotropic.add_argument("--schemes", nargs="+", metavar="S",
                           help="scheme names (default every scheme; each prefilter of a scheme "
                                "is its own variant)")
    isotropic.add_argument("--seed", type=_seed, help="random seed of the points (default 2010)")
    isotropic.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    isotropic.set_defaults(func=command_isotropic)

    paraview_ops = sub.add_parser(
        "paraview-ops", help="BCC Contour/Slice/Clip/Plot Over Line against ParaView's on CC",
        description="ParaView's Contour, Slice, Clip and Plot Over Line on the Cartesian original "
                    "against the plugin's BCC Contour, BCC Slice, BCC Clip and BCC Plot Over Line "
                    "on its equivalent BCC resampling (0.707x the samples), through ParaView's "
                    "proxies in this process: time ratios (medians, stock and BCC alternated) and "
                    "the accuracy of every BCC output against the CC data probed at its points, "
                    "beside the BCC samples' own error. Writes paraview_ops.md, paraview_ops.json "
                    "and paraview_ops.png. Without --brain/--head it runs on Fuel and Neghip.",
        epilog="Example: %s paraview-ops --out ops --brain "
               "../shared/data/volumes/mni152_t1_197x233x189_uint8.nhdr --head "
               "../shared/data/volumes/headsq_quarter_64x64x93_int16.nhdr" % PROG)
    paraview_ops.add_argument("--out", default="paraview-ops-output",
                              help="output folder (default ./paraview-ops-output)")
    paraview_ops.add_argument("--data", metavar="DIR",
                              help="folder with Fuel and Neghip (used without --brain/--head)")
    paraview_ops.add_argument("--brain", metavar="NHDR", help="the MNI152 brain (197x233x189)")
    paraview_ops.add_argument("--head", metavar="NHDR", help="a CT head volume")
    paraview_ops.add_argument("--plugin", metavar="SO",
                              help="BCCVolume.so (default: beside the package, or "
                                   "$BCC_PARAVIEW_PLUGIN)")
    paraview_ops.add_argument("--operations", nargs="+", metavar="OP",
                              help="among contour, slice, clip, plot-over-line (default all)")
    paraview_ops.add_argument("--repeats", type=_positive_int, metavar="N",
                              help="timed executions per operation and side (default 3)")
    paraview_ops.add_argument("--quick", action="store_true", help="one execution each")
    paraview_ops.add_argument("-q", "--quiet", action="store_true",
                              help="print nothing but errors")
    paraview_ops.set_defaults(func=command_paraview_ops)
    return parser


# ----------------------------------------------------------------------------
# Commands
def _raw_read_options(args, path):
    names = {"raw_lattice": "lattice", "raw_dims": "dims", "raw_type": "scalar_type",
             "raw_components": "components", "raw_byte_order": "byte_order",
             "raw_header_size": "header_size", "raw_layout": "layout",
             "raw_spacing": "spacing", "raw_origin": "origin"}
    given = {key: getattr(args, attr) for attr, key in names.items()
             if getattr(args, attr, None) is not None}
    ext = os.path.splitext(path)[1].lower()
    if ext == ".raw":
        return given
    allowed = {"scalar_type", "spacing", "origin"} if ext == ".sisl" else set()
    refused = sorted(set(given) - allowed)
    if refused:
        flags = [flag for flag, key in names.items() if key in refused]
        raise UsageError("%s apply to .raw input only, not %s" % (
            ", ".join("--" + f.replace("_", "-") for f in flags), os.path.basename(path)))
    return given


def _raw_write_options(args, path):
    given = {key: getattr(args, key) for key in ("layout", "byte_order")
             if getattr(args, key, None) is not None}
    if given and os.path.splitext(path)[1].lower() != ".raw":
        raise UsageError("--layout/--byte-order apply to .raw output only")
    return given


def _check_output(path, lattice):
    """UsageError unless ``path``'s format can hold a ``lattice`` volume."""
    try:
        bccio.check_writable(path, lattice)
    except bccio.FormatError as error:
        raise UsageError(str(error)) from None


def _progress(args):
    enabled = not args.quiet and (args.progress or sys.stderr.isatty())
    return TextProgress(enabled)


def _say(args, text):
    if not args.quiet:
        print(text, file=sys.stderr)


def _summary(data):
    from . import is_bcc

    dims = " x ".join(str(n) for n in data.GetDimensions())
    return "%s %s (%d samples)" % ("BCC" if is_bcc(data) else "Cartesian", dims,
                                   data.GetNumberOfPoints())


def command_info(args):
    """``info``: describe a volume."""
    options = _raw_read_options(args, args.file)
    data = bccio.read(args.file, **options)
    description = describe(data, args.file)
    if args.json:
        print(json.dumps(description, indent=2))
    else:
        print(format_description(description))
    return EXIT_OK


def command_make(args):
    """``make``: sample an analytic field and write it."""
    from .vtkBCCFilters import vtkBCCAnalyticSource

    write_options = _raw_write_options(args, args.output)
    _check_output(args.output, args.lattice)
    if args.bounds is not None:
        b = args.bounds
        if not all(b[2 * a] < b[2 * a + 1] for a in range(3)):
            raise UsageError("--bounds needs XMIN < XMAX, YMIN < YMAX and ZMIN < ZMAX, got %s"
                             % " ".join(_format_number(v) for v in b))
    source = vtkBCCAnalyticSource()
    if args.lattice == "bcc":
        source.SetLatticeToBCC()
    else:
        source.SetLatticeToCartesian()
    if args.bounds is not None:
        source.SetBounds(args.bounds)
    if args.dims is not None:
        source.SetSizeModeToDimensions()
        source.SetDimensions(args.dims)
    else:
        source.SetSizeModeToSampleBudget()
        source.SetSampleBudget(args.budget)
    source.SetOutputScalarType(VTK_DOUBLE if args.type == "double" else VTK_FLOAT)
    source.SetFieldType(FIELDS[args.field])
    if args.fm is not None:
        source.SetMarschnerLobbFM(args.fm)
    if args.alpha is not None:
        source.SetMarschnerLobbAlpha(args.alpha)
    if args.chirp_c is not None:
        source.SetChirpC(args.chirp_c)
    if args.radius is not None:
        source.SetSphereRadius(args.radius)
    if args.seed is not None:
        source.SetBlobSeed(args.seed)
        source.SetWaveSeed(args.seed)
    _set_wave_options(args, source)
    progress = _progress(args)
    progress.observe(source, "sampling")
    try:
        bccio.run_algorithm(source, "cannot sample the %s field" % args.field)
        data = bccio.detach(source.GetOutputDataObject(0))
        check_result(data, "sampling the %s field" % args.field)
        bccio.write(data, args.output, progress=progress.callback("writing"), **write_options)
    finally:
        progress.finish()
    _say(args, "wrote %s: %s, %s" % (args.output, _summary(data), args.field))
    return EXIT_OK


def _set_wave_options(args, source):
    """The wave options of ``make`` (refused for fields without waves)."""
    given = [name for name in ("wave_number", "kh", "directions", "direction", "phase")
             if getattr(args, name) is not None]
    if given and args.field not in WAVE_FIELDS:
        raise UsageError("--%s applies to the fields %s, not %s" % (
            given[0].replace("_", "-"), " and ".join(WAVE_FIELDS), args.field))
    for name, field in (("directions", "isotropic-waves"), ("direction", "plane-wave"),
                        ("phase", "plane-wave")):
        if getattr(args, name) is not None and args.field != field:
            raise UsageError("--%s applies to the field %s only" % (name, field))
    if args.direction is not None:
        if not all(math.isfinite(c) for c in args.direction) or not any(args.direction):
            raise UsageError("--direction must be finite and non-zero")
        source.SetPlaneWaveDirection(*args.direction)
    if args.phase is not None:
        source.SetPlaneWavePhase(args.phase)
    if args.directions is not None:
        source.SetNumberOfWaveDirections(args.directions)
    if args.wave_number is not None:
        source.SetWaveNumber(args.wave_number)
    if args.kh is not None:
        from vtkmodules.vtkCommonDataModel import vtkDataObject

        bccio.run_algorithm(source, "cannot place the lattice", information_only=True)
        sx, sy, sz = source.GetOutputInformation(0).Get(vtkDataObject.SPACING())
        source.SetWaveNumber(args.kh / (sx * sy * sz) ** (1.0 / 3.0))


def _plan_conversion(args, lattice):
    """The output lattice of ``convert``, checking every option against it."""
    if args.to is not None:
        target = args.to
    elif lattice == "cc":
        target = "bcc"
    else:
        target = "bcc" if bccio.format_of(args.output) in BCC_FORMATS else "cc"
    resample = target != lattice
    if args.scheme is not None:
        if args.method is not None:
            raise UsageError("--scheme and --method both choose the reconstruction: give one")
        if not resample or lattice != "bcc":
            raise UsageError("--scheme reconstructs a BCC volume for BCC -> CC resampling, "
                             "but this is %s -> %s" % (lattice.upper(), target.upper()))
    if args.method is not None:
        wanted = "cc" if args.method in CC_TO_BCC_METHODS else "bcc"
        if not resample:
            raise UsageError("--method %s resamples, but %s -> %s is a format copy" % (
                args.method, lattice.upper(), target.upper()))
        if wanted != lattice:
            raise LatticeMismatch("%s is %s, but --method %s resamples a %s volume (use %s)" % (
                args.input, "BCC" if lattice == "bcc" else "Cartesian", args.method,
                "Cartesian" if wanted == "cc" else "BCC",
                " or ".join(CC_TO_BCC_METHODS if lattice == "cc" else BCC_TO_CC_METHODS)))
    if not resample and (args.dims is not None or args.factor is not None):
        raise UsageError("--dims/--factor need a resampling, but %s -> %s is a format copy"
                         % (lattice.upper(), target.upper()))
    if not resample and args.type not in (None, "same"):
        raise UsageError("--type needs a resampling; a format copy keeps the scalar type")
    _check_output(args.output, target)
    return target


def command_convert(args):
    """``convert``: resample between the lattices or change the format."""
    read_options = _raw_read_options(args, args.input)
    write_options = _raw_write_options(args, args.output)
    if os.path.isfile(args.input):
        bccio.read_format_of(args.input)
    else:
        bccio.format_of(args.input)
    bccio.check_writable(args.output)
    progress = _progress(args)
    try:
        data = bccio.read(args.input, progress=progress.callback("reading"), **read_options)
        lattice = bccio.lattice_of(data)
        target = _plan_conversion(args, lattice)
        start = time.perf_counter()
        if target == lattice:
            result, how = data, "format copy"
        else:
            if target == "bcc":
                from .vtkBCCFilters import vtkBCCResampleFromCartesian

                resampler = vtkBCCResampleFromCartesian()
                method = args.method or "trilinear"
                resampler.SetMethod(CC_TO_BCC_METHODS[method])
            else:
                from .vtkBCCFilters import vtkBCCResampleToCartesian

                resampler = vtkBCCResampleToCartesian()
                if args.scheme is not None:
                    method = args.scheme
                    resampler.SetScheme(scheme_number(args.scheme))
                else:
                    method = args.method or "barycentric"
                    resampler.SetMethod(BCC_TO_CC_METHODS[method])
            if args.dims is not None:
                resampler.SetSizeModeToDimensions()
                resampler.SetOutputDimensions(args.dims)
            elif args.factor is not None:
                resampler.SetSizeModeToSpacingFactor()
                resampler.SetSpacingFactor(args.factor)
            if args.type is not None:
                resampler.SetOutputScalarType(
                    {"float": VTK_FLOAT, "double": VTK_DOUBLE, "same": -1}[args.type])
            resampler.SetInputData(data)
            progress.observe(resampler, "resampling")
            bccio.run_algorithm(resampler, "cannot resample %s" % args.input)
            result = bccio.detach(resampler.GetOutputDataObject(0))
            how = "%s resampling" % method
        check_result(result, "converting %s" % args.input, source=data)
        seconds = time.perf_counter() - start
        bccio.write(result, args.output, progress=progress.callback("writing"), **write_options)
    finally:
        progress.finish()
    _say(args, "wrote %s: %s from %s %s (%s, %.2f s)" % (
        args.output, _summary(result), "BCC" if lattice == "bcc" else "Cartesian",
        " x ".join(str(n) for n in data.GetDimensions()), how, seconds))
    return EXIT_OK


def command_gradient(args):
    """``gradient``: estimate gradients on the samples of a BCC volume."""
    from .vtkBCCFilters import vtkBCCGradientFilter

    if args.scheme is not None and args.method != "reconstruction":
        raise UsageError("--scheme is the reconstruction of --method reconstruction")
    if bccio.format_of(args.output) != ".vti":
        raise UsageError("gradient writes a .vti volume (it keeps the gradient arrays); got %s"
                         % args.output)
    bccio.check_writable(args.output)
    read_options = _raw_read_options(args, args.input)
    progress = _progress(args)
    try:
        data = bccio.read(args.input, progress=progress.callback("reading"), **read_options)
        if bccio.lattice_of(data) != "bcc":
            raise LatticeMismatch("%s is Cartesian; gradient estimates BCC gradients "
                                  "(convert it to BCC first)" % args.input)
        estimator = vtkBCCGradientFilter()
        estimator.SetMethod(GRADIENT_METHODS[args.method])
        if args.scheme is not None:
            estimator.SetScheme(scheme_number(args.scheme))
        estimator.SetInputData(data)
        progress.observe(estimator, "gradients")
        bccio.run_algorithm(estimator, "cannot estimate the gradients of %s" % args.input)
        result = bccio.detach(estimator.GetOutputDataObject(0))
        check_result(result, "estimating the gradients of %s" % args.input, source=data)
        bccio.write(result, args.output, progress=progress.callback("writing"))
    finally:
        progress.finish()
    _say(args, "wrote %s: %s with Gradient, GradientMagnitude (%s)" % (
        args.output, _summary(result), args.method))
    return EXIT_OK


def _probe_points(args):
    points = [tuple(p) for p in (args.at or [])]
    if args.points_file:
        try:
            with open(args.points_file) as stream:
                for number, line in enumerate(stream, 1):
                    text = line.split("#", 1)[0].replace(",", " ").split()
                    if not text:
                        continue
                    if len(text) != 3:
                        raise UsageError("%s:%d: expected 'x y z', got %r"
                                         % (args.points_file, number, line.strip()))
                    try:
                        points.append(tuple(float(v) for v in text))
                    except ValueError:
                        raise UsageError("%s:%d: not a number in %r"
                                         % (args.points_file, number, line.strip())) from None
        except OSError as error:
            raise FileNotFoundError(error.errno, error.strerror, args.points_file) from None
    if not points:
        raise UsageError("probe needs points: --at X Y Z or --points-file FILE")
    return points


def command_probe(args):
    """``probe``: evaluate a reconstruction scheme at points."""
    from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkPoints

    points = _probe_points(args)
    data = bccio.read(args.input, **_raw_read_options(args, args.input))
    lattice = bccio.lattice_of(data)
    name = args.scheme or ("barycentric" if lattice == "bcc" else "cc-trilinear")
    number = scheme_number(name)
    if _factory().IsBCCScheme(number) != (lattice == "bcc"):
        raise LatticeMismatch("%s is %s, but scheme %s reconstructs %s volumes" % (
            args.input, "BCC" if lattice == "bcc" else "Cartesian", name,
            "BCC" if _factory().IsBCCScheme(number) else "Cartesian"))
    interpolator = _factory().NewByName(name)
    if args.view is not None:
        interpolator.SetViewDirection(args.view)
    if not interpolator.Initialize(data):
        raise bccio.VTKError("%s cannot reconstruct %s" % (name, args.input))
    xyz = vtkPoints()
    xyz.SetDataTypeToDouble()
    for p in points:
        xyz.InsertNextPoint(p)
    values = vtkDoubleArray()
    gradients = vtkDoubleArray() if args.gradient else None
    interpolator.EvaluatePoints(xyz, values, gradients)
    rows = []
    for n, p in enumerate(points):
        row = {"point": list(p), "value": values.GetValue(n)}
        if gradients is not None:
            row["gradient"] = list(gradients.GetTuple3(n))
        rows.append(row)
    if args.json:
        print(json.dumps({"scheme": name, "volume": args.input, "results": rows}, indent=2))
    else:
        for row in rows:
            fields = row["point"] + [row["value"]] + row.get("gradient", [])
            print(" ".join(_format_number(v) for v in fields))
    return EXIT_OK


def command_report(args):
    settings = (bccreport.Settings.quick_settings() if args.quick else bccreport.Settings())
    for option, attribute in (("points", "points"), ("image_size", "image_size"),
                              ("timing_image_size", "timing_image_size"), ("repeats", "repeats"),
                              ("threads", "threads"), ("seed", "seed")):
        if getattr(args, option) is not None:
            setattr(settings, attribute, getattr(args, option))
    for option in ("pairings", "fields", "schemes"):
        if getattr(args, option):
            setattr(settings, option, tuple(getattr(args, option)))
    settings.schemes = tuple(bccharness.canonical_scheme(name) for name in settings.schemes)
    if args.data is not None:
        if not all(os.path.isfile(os.path.join(args.data, n)) for n in bccreport.DATA_FILES):
            raise UsageError("--data %s does not hold %s" % (
                args.data, " and ".join(bccreport.DATA_FILES)))
        settings.data_dir = args.data
    else:
        settings.data_dir = bccharness.find_data_dir(bccreport.DATA_FILES)
    settings.raycast_timings = not args.no_raycast_timings
    if args.no_projected:
        settings.projected = False
    if args.no_gpu:
        settings.gpu = False
    if args.no_slicing:
        settings.slicing = False
    if args.no_isotropic:
        settings.isotropic = False
    command = " ".join([PROG] + [shlex.quote(a) for a in args.argv])
    log = (lambda *_: None) if args.quiet else (lambda text="": print(text, flush=True))
    from .benchmarks import report as bccfull

    try:
        bccfull.run(settings, args.out, log=log, command=command)
    except bccharness.BenchmarkError as error:
        raise UsageError(str(error)) from None
    return EXIT_OK


def command_projected(args):
    from .benchmarks import projected as bccprojected

    settings = (bccprojected.Settings.quick_settings() if args.quick
                else bccprojected.Settings())
    for option in ("size", "repeats", "dense_repeats", "stock_repeats"):
        if getattr(args, option) is not None:
            setattr(settings, option, getattr(args, option))
    for option in ("views", "volumes", "models"):
        if getattr(args, option):
            setattr(settings, option, tuple(getattr(args, option)))
    if args.no_stock:
        settings.stock = False
    settings.data_dir = _benchmark_data_dir(args, bccprojected.DATA_FILES)
    return _run_display_benchmark(bccprojected, settings, args)


def _benchmark_data_dir(args, files, search=True):
    """The --data folder (refused unless it holds ``files``), else one found near the
    package when ``search``, else None."""
    if args.data is not None:
        if not all(os.path.isfile(os.path.join(args.data, n)) for n in files):
            raise UsageError("--data %s does not hold %s" % (args.data, " and ".join(files)))
        return args.data
    return bccharness.find_data_dir(files) if search else None


def _run_display_benchmark(module, settings, args):
    """Run a benchmark module that draws (needs an X display) with the command's log."""
    if not bccharness.have_display():
        raise UsageError("no X display (DISPLAY is not set): run it under xvfb-run -a")
    command = " ".join([PROG] + [shlex.quote(a) for a in args.argv])
    log = (lambda *_: None) if args.quiet else (lambda text="": print(text, flush=True))
    try:
        module.run(settings, args.out, log=log, command=command)
    except bccharness.BenchmarkError as error:
        raise UsageError(str(error)) from None
    return EXIT_OK


def command_isotropic(args):
    from .benchmarks import isotropic as bccisotropic

    settings = (bccisotropic.Settings.quick_settings() if args.quick
                else bccisotropic.Settings())
    for option, attribute in (("points", "points"), ("directions", "wave_directions"),
                              ("plane_waves", "plane_wave_directions"), ("rounds", "rounds"),
                              ("seed", "seed")):
        if getattr(args, option) is not None:
            setattr(settings, attribute, getattr(args, option))
    if args.kh:
        settings.kh = tuple(args.kh)
    if args.schemes:
        settings.schemes = tuple(args.schemes)
    command = " ".join([PROG] + [shlex.quote(a) for a in args.argv])
    log = (lambda *_: None) if args.quiet else (lambda text="": print(text, flush=True))
    try:
        bccisotropic.run(settings, args.out, log=log, command=command)
    except bccharness.BenchmarkError as error:
        raise UsageError(str(error)) from None
    return EXIT_OK


def command_paraview_ops(args):
    from .benchmarks import paraview_ops as bccops

    settings = bccops.Settings.quick_settings() if args.quick else bccops.Settings()
    if args.repeats is not None:
        settings.repeats = args.repeats
    if args.operations:
        settings.operations = tuple(args.operations)
    settings.brain, settings.head, settings.plugin = args.brain, args.head, args.plugin
    if not (args.brain or args.head):
        settings.data_dir = _benchmark_data_dir(args, bccops.DATA_FILES)
    command = " ".join([PROG] + [shlex.quote(a) for a in args.argv])
    log = (lambda *_: None) if args.quiet else (lambda text="": print(text, flush=True))
    try:
        bccops.run(settings, args.out, log=log, command=command)
    except bccharness.BenchmarkError as error:
        raise UsageError(str(error)) from None
    return EXIT_OK


def command_gpu(args):
    from .benchmarks import gpu_ray_cast as bccgpu

    settings = bccgpu.Settings.quick_settings() if args.quick else bccgpu.Settings()
    for option in ("size", "repeats"):
        if getattr(args, option) is not None:
            setattr(settings, option, getattr(args, option))
    if args.schemes:
        settings.schemes = tuple(args.schemes)
    settings.data_dir = _benchmark_data_dir(args, bccgpu.DATA_FILES, search=not args.quick)
    settings.brain = args.brain
    return _run_display_benchmark(bccgpu, settings, args)


def command_slicing(args):
    from .benchmarks import slicing as bccslicing

    settings = bccslicing.Settings.quick_settings() if args.quick else bccslicing.Settings()
    for option in ("size", "repeats"):
        if getattr(args, option) is not None:
            setattr(settings, option, getattr(args, option))
    for option in ("views", "volumes"):
        if getattr(args, option):
            setattr(settings, option, tuple(getattr(args, option)))
    settings.data_dir = _benchmark_data_dir(args, bccslicing.DATA_FILES)
    settings.brain = args.brain
    return _run_display_benchmark(bccslicing, settings, args)


def command_prefilters(args):
    from .benchmarks import prefilters as bccprefilters

    settings = bccprefilters.Settings.quick_settings() if args.quick else bccprefilters.Settings()
    command = " ".join([PROG] + [shlex.quote(a) for a in args.argv])
    log = (lambda *_: None) if args.quiet else (lambda text="": print(text, flush=True))
    try:
        bccprefilters.run(settings, args.out, log=log, command=command)
    except bccharness.BenchmarkError as error:
        raise UsageError(str(error)) from None
    return EXIT_OK


def command_memory(args):
    from .benchmarks import memory as bccmemory

    settings = bccmemory.Settings.quick_settings() if args.quick else bccmemory.Settings()
    if args.volume is not None:
        settings.volume, settings.size = args.volume, 0
    if args.size is not None:
        settings.size = args.size
    command = " ".join([PROG] + [shlex.quote(a) for a in args.argv])
    log = (lambda *_: None) if args.quiet else (lambda text="": print(text, flush=True))
    try:
        bccmemory.run(settings, args.out, log=log, command=command)
    except bccharness.BenchmarkError as error:
        raise UsageError(str(error)) from None
    return EXIT_OK


def command_shading(args):
    from .benchmarks import shading as bccshading

    settings = bccshading.Settings.quick_settings() if args.quick else bccshading.Settings()
    for option in ("size", "repeats"):
        if getattr(args, option) is not None:
            setattr(settings, option, getattr(args, option))
    if args.only:
        settings.volumes = tuple(args.only)
    settings.data_dir = _benchmark_data_dir(args, bccshading.DATA_FILES)
    if args.volumes is not None and not os.path.isdir(args.volumes):
        raise UsageError("--volumes %s is not a folder" % args.volumes)
    settings.shared_dir = args.volumes
    command = " ".join([PROG] + [shlex.quote(a) for a in args.argv])
    log = (lambda *_: None) if args.quiet else (lambda text="": print(text, flush=True))
    try:
        bccshading.run(settings, args.out, log=log, command=command)
    except bccharness.BenchmarkError as error:
        raise UsageError(str(error)) from None
    return EXIT_OK


def _set_threads(args):
    threads = getattr(args, "threads", None)
    if threads is not None and args.command != "report":  # report's --threads is its own
        from .vtkBCCDataModel import vtkBCCSMPTools

        vtkBCCSMPTools.SetNumberOfThreads(threads)


def main(argv=None):
    """Run the command line ``argv`` (default sys.argv[1:]); returns the exit status."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as done:  # --help (0) or an argparse usage error (2)
        return done.code
    args.argv = list(argv) if argv is not None else sys.argv[1:]
    try:
        with bccio.deferred_signals(), warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always", RuntimeWarning)
            try:
                _set_threads(args)
                return args.func(args)
            finally:
                for warning in caught:
                    print("%s %s: warning: %s" % (PROG, args.command, warning.message),
                          file=sys.stderr)
    except BrokenPipeError:  # the reader of our output went away (e.g. `| head`)
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_FAILURE
    except (UsageError, bccio.FormatError) as error:
        status, message = EXIT_USAGE, str(error)
    except (LatticeMismatch, ResultError, OSError, ValueError) as error:
        status, message = EXIT_FAILURE, str(error)
    except OverflowError as error:  # a number too large for VTK's C++ types
        status, message = EXIT_FAILURE, "a value is out of range: %s" % error
    except TypeError as error:  # a value VTK's wrapping refuses
        status, message = EXIT_FAILURE, "an invalid value: %s" % error
    except MemoryError:
        status, message = EXIT_FAILURE, "out of memory (the volume is too large)"
    except RecursionError:
        status, message = EXIT_FAILURE, "the input is nested too deeply to process"
    except KeyboardInterrupt:
        status, message = EXIT_INTERRUPTED, "interrupted; existing output files are unchanged"
    except bccio.Terminated:
        status, message = EXIT_TERMINATED, "terminated; existing output files are unchanged"
    print("%s %s: error: %s" % (PROG, args.command, message), file=sys.stderr)
    return status
