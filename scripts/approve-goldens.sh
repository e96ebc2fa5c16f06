#!/usr/bin/env bash
# @brief Copy reviewed actual images from the last test run over the goldens.
#   scripts/approve-goldens.sh NAME...   approve the named images (e.g. scene_all)
#   scripts/approve-goldens.sh --all     approve every actual image of the last run
# Look at build/test-output/images/NAME.actual.png (and .diff.png) before approving.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${WIFIXR_BUILD_DIR:-$root/build}/test-output/images
[ $# -gt 0 ] || { echo "usage: scripts/approve-goldens.sh NAME... | --all" >&2; exit 2; }
if [ "$1" = "--all" ]; then
  set -- $(cd "$out" 2>/dev/null && ls *.actual.png 2>/dev/null | sed 's/\.actual\.png$//')
  [ $# -gt 0 ] || { echo "no actual images in $out" >&2; exit 1; }
fi
for name in "$@"; do
  src=$out/$name.actual.png
  [ -f "$src" ] || { echo "no $src (did the test run and fail?)" >&2; exit 1; }
  cp "$src" "$root/tests/goldens/$name.png"
  echo "approved tests/goldens/$name.png"
done
