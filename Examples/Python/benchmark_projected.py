#!/usr/bin/env python3
"""Projected tetrahedra on BCC volumes against stock VTK, the mapper's CC mode and the GPU ray
caster: ``python3 -m vtkbcc projected`` with the repository's Testing/Data (Fuel, Neghip).

    PYTHONPATH=<build>/lib/python3.11/dist-packages xvfb-run -a /usr/bin/python3 \\
        Examples/Python/benchmark_projected.py --out projected-output

Every option of ``python3 -m vtkbcc projected --help`` is accepted (--quick for a short look).
A benchmark, not a test: the numbers depend on the machine and its load.
"""
import os
import sys

from vtkbcc import cli

if __name__ == "__main__":
    arguments = sys.argv[1:]
    if "--data" not in arguments:
        here = os.path.dirname(os.path.abspath(__file__))
        arguments += ["--data", os.path.join(here, "..", "..", "Testing", "Data")]
    sys.exit(cli.main(["projected"] + arguments))
