"""``python3 -m vtkbcc``: the suite's command-line tools (see vtkbcc.cli)."""
import sys

from .cli import EXIT_INTERRUPTED, main

try:
    status = main()
except KeyboardInterrupt:  # Ctrl-C before the command's own handling (while parsing)
    status = EXIT_INTERRUPTED
sys.exit(status)
