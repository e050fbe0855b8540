#!/usr/bin/env bash
# Set up, build, install, then run every test: the C++, example and pvbatch
# tests through ctest, the Python tests through pytest (ctest can run those
# too, label "Python"; here pytest runs them once, directly), each under Xvfb.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${BUILD_DIR:-$here/build}
bash "$here/scripts/setup.sh"
BUILD_DIR="$build" bash "$here/scripts/build.sh"
cd "$build"
status=0
xvfb-run -a -s "-screen 0 1024x768x24 -noreset" ctest --output-on-failure -j "$(nproc)" -LE Python || status=1
BCC_BUILD_DIR="$build" xvfb-run -a -s "-screen 0 1024x768x24 -noreset" \
  /usr/bin/python3 -m pytest -q "$here/Testing/Python" || status=1
exit $status
