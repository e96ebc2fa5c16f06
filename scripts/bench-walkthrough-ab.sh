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

# Per run (path and volume: auto, full or off), the median over the rounds of each build's median.
python3 - "$out" <<'PY'
import glob, json, os, statistics, sys
out = sys.argv[1]
runs = {}
for f in sorted(glob.glob(os.path.join(out, "[ab]-*.json"))):
    side = os.path.basename(f)[0]
    for r in json.load(open(f))["results"]:
        vol = r.get("volume_resolution", "on") if r["volume"] else "off"
        runs.setdefault((r["path"], vol), {}).setdefault(side, []).append(r["median_ms"])
print(f'{"path":9} {"volume":7} {"A median ms":>12} {"B median ms":>12} {"B/A":>8}')
for (path, vol), v in sorted(runs.items()):
    if "a" in v and "b" in v:
        a, b = statistics.median(v["a"]), statistics.median(v["b"])
        print(f"{path:9} {vol:7} {a:12.1f} {b:12.1f} {b / a:8.2f}")
PY
