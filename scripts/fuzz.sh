#!/usr/bin/env bash
# @brief Builds the libFuzzer target with clang + ASan/UBSan and runs it for a bounded time.
# usage: scripts/fuzz.sh [SECONDS]   (default 60; exits non-zero on any crash, leak or report)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
seconds="${1:-60}"
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Debug -DWIFIXR_SANITIZE=ON \
  -DWIFIXR_FUZZ_SECONDS="$seconds" >/dev/null
cmake --build build-fuzz -j2 --target fuzz_wigle_reader
cd build-fuzz && ctest --output-on-failure -L fuzz
