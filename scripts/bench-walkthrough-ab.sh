#!/usr/bin/env bash
# @brief A/B two builds with bench_walkthrough: the same paths, eyes and runs for each build's
# `wifixr`, alternated, then per run the two medians and B/A.
#
# Usage: scripts/bench-walkthrough-ab.sh [--rounds N] [--out DIR] BUILD_A BUILD_B [-- BENCH_ARGS...]
#   BUILD_A, BUILD_B  build folders; each needs xr_app/wifixr with the trace's frame_ms (this
#                     benchmark's era or later). BUILD_A's tests/bench/bench_walkthrough drives both.
#   --rounds N        A, B, A, B, ... N times each (default 1); the medians are over the rounds' medians
#   --out DIR         where the JSON of every round goes (default build-ab/)
#   BENCH_ARGS        passed to bench_walkthrough (e.g. --frames 60 --eyes 320x360)
# Wall time on shared cores drifts with other jobs: alternate rounds and read the ratios.
set -euo pipefail

rounds=1
out="build-ab"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) break ;;
  esac
done
if [[ $# -lt 2 ]]; then
  echo "bench-walkthrough-ab.sh: need BUILD_A and BUILD_B (try --help)" >&2
  exit 2
fi
a="$(cd "$1" && pwd)"
b="$(cd "$2" && pwd)"
shift 2
[[ "${1:-}" == "--" ]] && shift
bench="$a/tests/bench/bench_walkthrough"
for f in "$bench" "$a/xr_app/wifixr" "$b/xr_app/wifixr"; do
  [[ -x "$f" ]] || { echo "bench-walkthrough-ab.sh: $f not found (build it first)" >&2; exit 2; }
done
mkdir -p "$out"

for ((r = 1; r <= rounds; r++)); do
  for side in a b; do
    build="$a"
    [[ "$side" == b ]] && build="$b"
    echo "round $r, build $side ($build)"
    "$bench" --exe "$build/xr_app/wifixr" --json "$out/$side-$r.json" "$@" > "$out/$side-$r.log"
  done
done

# One result per line in the JSON: pull "path volume median_ms" out of each file.
medians() {
  sed -n 's/.*"path": "\([a-z]*\)".*"volume": \([a-z]*\), "median_ms": \([0-9.e+-]*\).*/\1 \2 \3/p' "$@"
}
middle() { sort -g | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }

printf '%-9s %-7s %12s %12s %8s\n' path volume "A median ms" "B median ms" "B/A"
for path in exterior interior; do
  for volume in true false; do
    ma=$(medians "$out"/a-*.json | awk -v p="$path" -v v="$volume" '$1 == p && $2 == v {print $3}' | middle)
    mb=$(medians "$out"/b-*.json | awk -v p="$path" -v v="$volume" '$1 == p && $2 == v {print $3}' | middle)
    awk -v p="$path" -v v="$volume" -v a="$ma" -v b="$mb" \
      'BEGIN {printf "%-9s %-7s %12.1f %12.1f %8.2f\n", p, (v == "true" ? "on" : "off"), a, b, b / a}'
  done
done
