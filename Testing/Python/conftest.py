"""pytest configuration for the vtkbcc Python tests.

The package is taken from the build tree named by the environment variable
BCC_BUILD_DIR (``<build>/lib/python3.X/dist-packages``) or, without it, from
wherever ``import vtkbcc`` finds an installed copy. Run with /usr/bin/python3
(the interpreter that has ParaView's VTK):

    BCC_BUILD_DIR=/path/to/build /usr/bin/python3 -m pytest Testing/Python
"""
import glob
import os
import subprocess
import sys
from pathlib import Path

import pytest


def _build_site_dirs():
    build = os.environ.get("BCC_BUILD_DIR")
    if not build:
        return []
    pattern = os.path.join(build, "lib*", "python3*", "*-packages")
    return [d for d in sorted(glob.glob(pattern)) if os.path.isdir(os.path.join(d, "vtkbcc"))]


_SITE_DIRS = _build_site_dirs()
if os.environ.get("BCC_BUILD_DIR") and not _SITE_DIRS:
    raise pytest.UsageError("BCC_BUILD_DIR=%s has no lib/python3*/dist-packages/vtkbcc"
                            % os.environ["BCC_BUILD_DIR"])
sys.path[:0] = _SITE_DIRS

import vtkmodules.all  # noqa: E402,F401  (the whole VTK, as `import vtk` gives users)
import vtkbcc  # noqa: E402

REPOSITORY = Path(__file__).resolve().parents[2]
DATA = REPOSITORY / "Testing" / "Data"


@pytest.fixture(autouse=True)
def _restore_global_warning_display():
    """vtkObject's global warning display is process-wide, and with it off VTK raises
    no ErrorEvent: a test that switches it off (to silence an expected error) must not
    hide the errors later tests observe, whatever order the files run in."""
    from vtkmodules.vtkCommonCore import vtkObject

    display = vtkObject.GetGlobalWarningDisplay()
    yield
    vtkObject.SetGlobalWarningDisplay(display)


@pytest.fixture(scope="session")
def data_dir():
    """Testing/Data of this repository."""
    return DATA


@pytest.fixture
def cli(capsys):
    """Run ``python3 -m vtkbcc ARGS`` in-process: returns (status, stdout, stderr)."""
    from vtkbcc import cli as bcccli

    def run(*args):
        status = bcccli.main([str(a) for a in args])
        out, err = capsys.readouterr()
        return status, out, err
    return run


@pytest.fixture(scope="session")
def module_env():
    """Environment for a ``python3 -m vtkbcc`` subprocess that finds this vtkbcc."""
    env = dict(os.environ)
    package_parent = str(Path(vtkbcc.__file__).resolve().parents[1])
    env["PYTHONPATH"] = os.pathsep.join([package_parent] + [p for p in [env.get("PYTHONPATH")] if p])
    return env


@pytest.fixture
def run_module(module_env):
    """Run ``sys.executable -m vtkbcc ARGS`` as a subprocess (a CompletedProcess)."""
    def run(*args, **kwargs):
        return subprocess.run([sys.executable, "-m", "vtkbcc"] + [str(a) for a in args],
                              env=module_env, capture_output=True, text=True, timeout=300,
                              **kwargs)
    return run
