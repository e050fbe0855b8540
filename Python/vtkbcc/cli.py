"""``python3 -m vtkbcc``: inspect, make and convert BCC and Cartesian volumes.

Subcommands::

    info FILE                 describe a volume (lattice, size, range, CC/BCC equivalent)
    make OUT --field F ...    sample an analytic field on a BCC or Cartesian lattice
    convert IN OUT            resample Cartesian <-> BCC, or change a BCC volume's format
    gradient IN OUT           estimate gradients on the samples of a BCC volume
    probe VOLUME --at X Y Z   reconstruct values (and gradients) at points
    report, gpu, projected, slicing, prefilters, memory, shading, isotropic, paraview-ops
                              the benchmarks: each module of vtkbcc.benchmarks.registry's
                              BENCHMARKS declares its command and options there

The volume commands are in vtkbcc.commands; this module parses the command line and turns
their failures into exit statuses.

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
import os
import sys
import warnings

from . import io as bccio
from .arguments import dimension as _dimension
from .arguments import finite_float as _finite_float
from .arguments import header_size as _header_size
from .arguments import positive_float as _positive_float
from .arguments import positive_int as _positive_int
from .arguments import seed as _seed
from .arguments import thread_count as _thread_count
from .benchmarks import harness as bccharness
from .commands import (  # noqa: F401 (check_result, describe, ...: the commands' interface)
    EXIT_OK, BCC_TO_CC_METHODS, CC_TO_BCC_METHODS, FIELDS, GRADIENT_METHODS, LatticeMismatch, ResultError,
    TextProgress, UsageError, all_scheme_names, bcc_scheme_choices, bcc_scheme_names,
    check_result, command_convert, command_gradient, command_info, command_make, command_probe,
    describe, format_description, scheme_number)

EXIT_FAILURE = 1
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT
EXIT_TERMINATED = 143  # 128 + SIGTERM

PROG = "python3 -m vtkbcc"

# ----------------------------------------------------------------------------
# Argument parsing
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
    group = parser.add_argument_group("output encoding", "how the output file is written")
    group.add_argument("--layout", choices=("interleaved", "cosets"),
                       help="plane order of a BCC .raw output (default interleaved)")
    group.add_argument("--byte-order", choices=("little", "big"),
                       help="byte order of a .raw output (default little)")
    group.add_argument("--compression", choices=bccio.COMPRESSIONS,
                       help="compression of the output: .vti takes none, zlib or lz4 "
                            "(default auto: zlib below %d MiB of samples, lz4 from there on, "
                            "where zlib's write would dominate); .mha/.mhd none or zlib "
                            "(default none); .raw and .sisl none only"
                            % (bccio.AUTO_LZ4_BYTES // 2 ** 20))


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


def _add_info(sub):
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


def _add_make(sub):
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


def _add_convert(sub):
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


def _add_gradient(sub):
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


def _add_probe(sub):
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

    _add_info(sub)
    _add_make(sub)
    _add_convert(sub)
    _add_gradient(sub)
    _add_probe(sub)

    from .benchmarks import registry

    for module in registry.modules():
        registry.add_command(sub, module).set_defaults(func=command_benchmark)

    return parser


def command_benchmark(args):
    """A benchmark's command (vtkbcc.benchmarks.registry: its options are its Settings)."""
    from .benchmarks import registry

    try:
        registry.run_command(args, PROG)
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
