#!/usr/bin/env bash
# The main job: set up, build, install, then run the end-to-end demo on
# built-in data. Images and report.md land in OUT_DIR (default: demo-output).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bash "$here/scripts/setup.sh"
bash "$here/scripts/build.sh"
# The projected-tetrahedra renderings need an X display: use Xvfb when there is none.
runner=()
if [ -z "${DISPLAY:-}" ]; then runner=(xvfb-run -a -s "-screen 0 1024x768x24 -noreset"); fi
"${runner[@]}" /usr/bin/python3 "$here/Examples/Python/demo.py" --out "${OUT_DIR:-$here/demo-output}"
