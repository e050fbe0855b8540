"""Value types of ``python3 -m vtkbcc``'s options (argparse ``type=`` callables).

Each turns a command-line word into a value or raises argparse.ArgumentTypeError with the
reason, so a bad value is a usage error (exit status 2) naming the option. The volume
commands (vtkbcc.cli) and the benchmarks' option fields (vtkbcc.benchmarks.registry) share
them.
"""
import argparse
import math

#: the largest count or dimension an option takes (VTK's extents are int)
MAX_COUNT = 2 ** 31 - 1
#: the most threads --threads takes
MAX_THREADS = 4096


def integer(text, low, high):
    """``text`` as an int in [low, high]."""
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


def positive_int(text):
    return integer(text, 1, MAX_COUNT)


def thread_count(text):
    return integer(text, 0, MAX_THREADS)


def header_size(text):
    return integer(text, 0, 2 ** 62)


def seed(text):
    return integer(text, 0, 2 ** 31 - 1)


def dimension(text):
    value = positive_int(text)
    if value < 2:
        raise argparse.ArgumentTypeError("a dimension must be at least 2, got %d" % value)
    return value


def finite_float(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("%r is not a number" % text) from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError("%s is not a finite number" % text)
    return value


def positive_float(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError("%r is not a number" % text) from None
    if not value > 0 or not math.isfinite(value):
        raise argparse.ArgumentTypeError("%s is not a positive number" % text)
    return value
