"""The volume commands of ``python3 -m vtkbcc`` (vtkbcc.cli parses their options):
``info`` (describe), ``make``, ``convert``, ``gradient`` and ``probe``, the progress bar they
draw and the checks of what they write. Each ``command_<name>(args)`` takes the parsed
arguments and returns the exit status; UsageError, LatticeMismatch and ResultError are the
failures vtkbcc.cli turns into exit statuses 2, 1 and 1.
"""
import json
import math
import os
import sys
import time

from vtkmodules.util.vtkConstants import VTK_DOUBLE, VTK_FLOAT

from . import io as bccio
from .benchmarks import harness as bccharness
from .vtkBCCFilters import (vtkBCCAnalyticField, vtkBCCGradientFilter,
                            vtkBCCResampleFromCartesian, vtkBCCResampleToCartesian)

#: the exit status of a command that did its work (vtkbcc.cli has the others)
EXIT_OK = 0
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

    def observe_frames(self, mapper, label="first frame"):
        """Draw the set-up progress of ``mapper``'s frames (a BCC mapper's first frame, or one
        after a change: coefficients, structures, texture uploads) under ``label``, one line
        per frame. Only the events that name a stage are drawn: the mapper's own pipeline pass
        (no stage text, no work) and frames that set nothing up draw nothing."""
        update = self.callback(label)

        def on_progress(caller, _event):
            if caller.GetProgressText():
                update(caller.GetProgress())

        def on_end(_caller, _event):
            if self._shown is not None and self._shown[0] == label:
                self.finish()
                self._started.pop(label, None)  # the next frame's clock starts anew

        mapper.AddObserver("ProgressEvent", on_progress)
        mapper.AddObserver("EndEvent", on_end)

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
    compression = getattr(args, "compression", None)
    if compression is not None:
        try:
            bccio.check_compression(bccio.format_of(path), compression)
        except ValueError as error:
            raise UsageError("--compression %s: %s" % (compression, error)) from None
        given["compression"] = compression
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
        quantisation = None
        if target != lattice and not args.quiet:
            quantisation = _quantisation_error(resampler, result, progress)
        start = time.perf_counter()
        bccio.write(result, args.output, progress=progress.callback("writing"), **write_options)
        write_seconds = time.perf_counter() - start
    finally:
        progress.finish()
    _say(args, "wrote %s: %s from %s %s (%s, %.2f s; write %.2f s)" % (
        args.output, _summary(result), "BCC" if lattice == "bcc" else "Cartesian",
        " x ".join(str(n) for n in data.GetDimensions()), how, seconds, write_seconds))
    if quantisation is not None:
        _say(args, "quantisation to %s: RMS %.4g, max %.4g (data units, against the same "
                   "resampling in double; %d samples clamped to the type's range)"
             % quantisation)
    return EXIT_OK


def _quantisation_error(resampler, result, progress):
    """(type name, RMS, max, clamped count) of storing ``result`` in its integer type.

    Rounding to nearest costs at most 1/2; a larger error is a value clamped to the
    type's range (counted). None for a float type.

    Runs ``resampler`` again with double output (8 bytes per value more, released on
    return; a cubic B-spline keeps the coefficient type of the first run, so the values
    are the same ones unrounded) and compares the samples where that resampling is finite
    (an integer type stores NaN as 0), in chunks so that no further full-size temporaries
    are made.
    """
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy

    scalars = result.GetPointData().GetScalars()
    if scalars.GetDataType() in (VTK_FLOAT, VTK_DOUBLE):
        return None
    if hasattr(resampler, "SetCoefficientScalarType"):
        source = resampler.GetInputDataObject(0, 0).GetPointData().GetScalars()
        resampler.SetCoefficientScalarType(resampler.ComputeCoefficientType(source.GetDataType()))
    resampler.SetOutputScalarType(VTK_DOUBLE)
    progress.observe(resampler, "quantisation error")
    bccio.run_algorithm(resampler, "cannot resample in double")
    exact = vtk_to_numpy(resampler.GetOutputDataObject(0).GetPointData().GetScalars()).ravel()
    rounded = vtk_to_numpy(scalars).ravel()
    count, squares, largest, clamped = 0, 0.0, 0.0, 0
    chunk = 1 << 20
    for start in range(0, exact.size, chunk):
        reference = exact[start:start + chunk]
        finite = np.isfinite(reference)
        error = rounded[start:start + chunk][finite].astype(np.float64) - reference[finite]
        if error.size:
            count += error.size
            squares += float(np.dot(error, error))
            largest = max(largest, float(np.max(np.abs(error))))
            clamped += int(np.count_nonzero(np.abs(error) > 0.5 + 1e-9))
    del exact
    resampler.SetInputData(None)
    resampler.GetOutputDataObject(0).Initialize()
    rms = math.sqrt(squares / count) if count else 0.0
    return scalars.GetDataTypeAsString(), rms, largest, clamped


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
