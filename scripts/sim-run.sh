#!/usr/bin/env bash
# @brief Run any OpenXR application on the wifixr simulator (our OpenXR runtime).
#
# Usage: scripts/sim-run.sh [-b BUILD_DIR] [--window] [--xvfb] [--] COMMAND [ARGS...]
#   -b BUILD_DIR  build folder holding simulator/wifixr_simulator.json (default: ./build)
#   --window      desktop-window mode (WIFIXR_SIM_MODE=window)
#   --xvfb        run under a private virtual X server (xvfb-run), e.g. for window mode in CI
# Any WIFIXR_SIM_* variable already set is passed through (see docs/SIMULATOR.md).
set -euo pipefail

build_dir="build"
use_xvfb=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    -b) build_dir="$2"; shift 2 ;;
    --window) export WIFIXR_SIM_MODE=window; shift ;;
    --xvfb) use_xvfb=1; shift ;;
    --) shift; break ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) break ;;
  esac
done
if [[ $# -eq 0 ]]; then
  echo "sim-run.sh: no command given (try --help)" >&2
  exit 2
fi

manifest="$(cd "$build_dir" 2>/dev/null && pwd)/simulator/wifixr_simulator.json"
if [[ ! -f "$manifest" ]]; then
  echo "sim-run.sh: $manifest not found; build first: cmake --build $build_dir --target wifixr_simulator" >&2
  exit 1
fi
export XR_RUNTIME_JSON="$manifest"

if [[ $use_xvfb -eq 1 ]]; then
  exec xvfb-run -a -s "-screen 0 1920x1080x24 -nolisten tcp" "$@"
fi
exec "$@"
