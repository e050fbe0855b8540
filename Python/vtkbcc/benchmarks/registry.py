"""How a benchmark declares its command (``python3 -m vtkbcc <name>``): one registry drives
the command line (vtkbcc.cli) and the full report (vtkbcc.benchmarks.report).

A benchmark module declares

- ``COMMAND = Command(name, help, description, ...)``: the subcommand, its ``--out`` folder,
  the help of its ``--quick``, whether it needs an X display, and the help of ``--data``
  (``data=...``, for a module whose Settings have ``data_dir`` and whose ``DATA_FILES`` must
  be in that folder);
- its Settings fields with ``option(default, help, ...)`` in place of a plain default: each
  such field is a command-line option (``--field-name``, or ``flag=``) whose value, when given,
  replaces the field of ``Settings()`` (or of ``Settings.quick_settings()`` under ``--quick``);
  ``nargs="+"`` values become tuples, a bool field is a ``store_true`` flag (``flag="--no-x"``
  turns a True field off);
- optionally ``apply_arguments(settings, args)`` for what one field per option cannot say
  (two options that set one field, a check across options); raise harness.BenchmarkError for a
  bad combination (a usage error, exit status 2).

Adding a field with ``option(...)`` adds its flag; adding a module name to ``BENCHMARKS``
adds its command. Nothing here imports VTK.
"""
import dataclasses
import importlib
import os
import shlex
import sys

from ..arguments import finite_float, positive_float, positive_int, seed  # noqa: F401 (for modules)
from . import harness

__all__ = ["BENCHMARKS", "Command", "option", "modules", "add_command", "settings_from_arguments",
           "run_command", "finite_float", "positive_float", "positive_int", "seed"]

#: the benchmark modules with a command, in the order of ``python3 -m vtkbcc --help``
BENCHMARKS = ("report", "gpu_ray_cast", "projected", "slicing", "prefilters", "memory", "shading",
              "isotropic", "splines", "paraview_ops")


@dataclasses.dataclass(frozen=True)
class Command:
    """The subcommand of a benchmark module."""
    name: str                 # python3 -m vtkbcc <name>
    help: str                 # one line in the command list
    description: str
    epilog: str = None
    out: str = None           # default --out folder (default: <name>-output)
    quick: str = "a quick run"  # help of --quick
    display: bool = False     # refuse to start without an X display
    data: str = None          # help of --data (sets Settings.data_dir); None: no --data
    data_when_quick: bool = True  # search for the data folder under --quick too
    data_unless: tuple = ()   # options (dest names) that, when given, leave data_dir None

    @property
    def out_folder(self):
        return self.out or "%s-output" % self.name


def option(default, help, flag=None, type=None, nargs=None, metavar=None, choices=None):
    """A Settings field that is also a command-line option (see the module docstring)."""
    spec = {"help": help, "flag": flag, "type": type, "nargs": nargs, "metavar": metavar,
            "choices": choices}
    return dataclasses.field(default=default, metadata={"option": spec})


def modules():
    """The benchmark modules of ``BENCHMARKS`` (imported; none of them imports VTK on load)."""
    return [importlib.import_module("%s.%s" % (__package__, name)) for name in BENCHMARKS]


def _options(settings_class):
    for field in dataclasses.fields(settings_class):
        spec = field.metadata.get("option")
        if spec is not None:
            yield field, spec, spec["flag"] or "--" + field.name.replace("_", "-")


def add_command(subparsers, module):
    """Add ``module``'s subcommand to ``subparsers``; returns its parser."""
    command = module.COMMAND
    parser = subparsers.add_parser(command.name, help=command.help,
                                   description=command.description, epilog=command.epilog)
    parser.add_argument("--out", default=command.out_folder,
                        help="output folder (default ./%s)" % command.out_folder)
    if command.data is not None:
        parser.add_argument("--data", metavar="DIR", help=command.data)
    parser.add_argument("--quick", action="store_true", help=command.quick)
    for field, spec, flag in _options(module.Settings):
        if field.type in (bool, "bool"):
            parser.add_argument(flag, dest=field.name, action="store_true", default=None,
                                help=spec["help"])
            continue
        extra = {key: spec[key] for key in ("type", "nargs", "metavar", "choices")
                 if spec[key] is not None}
        parser.add_argument(flag, dest=field.name, help=spec["help"], **extra)
    parser.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    parser.set_defaults(benchmark=module)
    return parser


def data_folder(given, files, search=True):
    """The folder ``given`` (BenchmarkError unless it holds ``files``), else one found near the
    package when ``search`` (harness.find_data_dir), else None."""
    if given is not None:
        if not all(os.path.isfile(os.path.join(given, n)) for n in files):
            raise harness.BenchmarkError("--data %s does not hold %s" % (given, " and ".join(files)))
        return given
    return harness.find_data_dir(files) if search else None


def settings_from_arguments(module, args):
    """``module``'s Settings for the parsed command line ``args``."""
    settings = module.Settings.quick_settings() if args.quick else module.Settings()
    for field, spec, _ in _options(module.Settings):
        value = getattr(args, field.name, None)
        if value is None or (spec["nargs"] in ("+", "*") and not value):
            continue
        if field.type in (bool, "bool"):
            value = not field.default  # the flag turns the default around
        elif isinstance(value, list):
            value = tuple(value)
        setattr(settings, field.name, value)
    command = module.COMMAND
    if command.data is not None and not any(getattr(args, n, None) for n in command.data_unless):
        settings.data_dir = data_folder(args.data, module.DATA_FILES,
                                        search=command.data_when_quick or not args.quick)
    hook = getattr(module, "apply_arguments", None)
    if hook is not None:
        hook(settings, args)
    return settings


def run_command(args, prog):
    """Run the benchmark of the parsed command line ``args`` (``args.benchmark``, ``args.argv``,
    ``args.out``, ``args.quiet``); BenchmarkError for settings it cannot run with."""
    module = args.benchmark
    settings = settings_from_arguments(module, args)
    if module.COMMAND.display and not harness.have_display():
        raise harness.BenchmarkError("no X display (DISPLAY is not set): run it under xvfb-run -a")
    command = " ".join([prog] + [shlex.quote(a) for a in args.argv])
    log = (lambda *_: None) if args.quiet else (lambda text="": print(text, flush=True))
    if not args.quiet and sys.stderr.isatty():
        # The scenes' first frames (coefficients, texture uploads) draw a bar, as filters do.
        from ..commands import TextProgress
        harness.VolumeScene.observe_mapper = TextProgress(True).observe_frames
    try:
        module.run(settings, args.out, log=log, command=command)
    finally:
        harness.VolumeScene.observe_mapper = None
