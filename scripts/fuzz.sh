#!/usr/bin/env bash
# @brief Builds the libFuzzer targets with clang + ASan/UBSan and runs them for a bounded time.
# usage: scripts/fuzz.sh [TARGET|all] [SECONDS]
#   TARGET   one of: wigle_reader layers manifest geojson osm cityjson trees requirements what_if
#            pins ptf_source sim_path sim_config (tests/fuzz/CMakeLists.txt); default all
#   SECONDS  per target (default 10: all thirteen in about a minute on 2 cores)
# Exits non-zero on any crash, leak, timeout or sanitizer report. New inputs found are kept in
# build-fuzz/fuzz-corpus/TARGET; the seed corpus is tests/fuzz/corpus/TARGET (tests/data/survey
# for the survey reader).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
target="${1:-all}"
seconds="${2:-10}"
case "$target" in
  [0-9]*) seconds=$target; target=all ;;  # the old form: scripts/fuzz.sh SECONDS
esac
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Debug -DWIFIXR_SANITIZE=ON \
  -DWIFIXR_FUZZ_SECONDS="$seconds" >/dev/null
if [ "$target" = all ]; then
  cmake --build build-fuzz -j2 --target fuzz_wigle_reader wifixr_fuzz_targets
  cd build-fuzz && ctest --output-on-failure -L fuzz -j "$(nproc 2>/dev/null || echo 2)"  # each target runs SECONDS of wall time
else
  cmake --build build-fuzz -j2 --target "fuzz_$target"
  cd build-fuzz && ctest --output-on-failure -L fuzz -R "^fuzz_${target}\$"
fi
