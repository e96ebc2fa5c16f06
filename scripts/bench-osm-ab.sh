#!/usr/bin/env bash
# @brief A/B of the .osm reader: bench_import --format osm (10,000 generated buildings) with this
# tree's assets/src/import/osm_xml.cpp and with BASE's, alternated on the same machine, then the
# best times of each and new/base.
#
# Usage: scripts/bench-osm-ab.sh [--rounds N] [--build DIR] [--json FILE] [BASE] [-- BENCH_ARGS...]
#   BASE        a git revision whose osm_xml.cpp is the "base" side (default main)
#   --rounds N  base, new, base, new, ... N times each (default 3; each run is best of 3 repeats)
#   --build DIR the configured build folder (default build); bench_import_osm_base is added to it
#               (tests/bench/CMakeLists.txt, WIFIXR_BENCH_OSM_XML_BASE): it is bench_import with
#               BASE's reader linked in place of the library's, everything else the same
#   --json FILE the summary (default docs/bench/bench_import_osm_ab.json); each run's JSON and log
#               go to DIR/bench-osm-ab/
#   BENCH_ARGS  passed to both (default --buildings 10000)
# Wall time on shared cores drifts with other jobs: the rounds alternate so both sides see it.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

rounds=3
build=build
json=docs/bench/bench_import_osm_ab.json
base=main
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --json) json="$2"; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    --) shift; break ;;
    *) base="$1"; shift ;;
  esac
done
args=("$@")
[[ ${#args[@]} -gt 0 ]] || args=(--buildings 10000)
[[ -f "$build/CMakeCache.txt" ]] || { echo "bench-osm-ab.sh: $build is not a configured build folder" >&2; exit 2; }

out="$build/bench-osm-ab"
mkdir -p "$out"
base_src="$(pwd)/$out/osm_xml_base.cpp"
git show "$base:assets/src/import/osm_xml.cpp" > "$base_src.tmp"
# Rewritten only when it changed, so that a second run does not recompile it.
cmp -s "$base_src.tmp" "$base_src" 2>/dev/null && rm "$base_src.tmp" || mv "$base_src.tmp" "$base_src"
cmake "$build" -DWIFIXR_BENCH_OSM_XML_BASE="$base_src" > /dev/null
cmake --build "$build" -j2 --target bench_import bench_import_osm_base

for ((r = 1; r <= rounds; r++)); do
  for side in base new; do
    exe="$build/tests/bench/bench_import"
    [[ "$side" == base ]] && exe="$build/tests/bench/bench_import_osm_base"
    echo "round $r, $side"
    "$exe" --format osm "${args[@]}" --json "$out/$side-$r.json" > "$out/$side-$r.log"
  done
done

# The least of a key over one side's runs.
best() { sed -n "s/.*\"$2\": \([0-9.e+-]*\).*/\1/p" "$out/$1"-*.json | sort -g | head -1; }
read_base=$(best base read_osm_xml_s) read_new=$(best new read_osm_xml_s)
import_base=$(best base import_s) import_new=$(best new import_s)
bytes=$(sed -n 's/.*"osm_bytes": \([0-9]*\).*/\1/p' "$out/new-1.json")
buildings=$(sed -n 's/.*"buildings": \([0-9]*\).*/\1/p' "$out/new-1.json")
awk -v rb="$read_base" -v rn="$read_new" -v ib="$import_base" -v in_="$import_new" 'BEGIN {
  printf "%-34s %10s %10s %8s\n", "step (best of all runs)", "base s", "new s", "new/base"
  printf "%-34s %10.4f %10.4f %8.3f\n", "read_osm_xml (parse + features)", rb, rn, rn / rb
  printf "%-34s %10.4f %10.4f %8.3f\n", "import_campus (whole import)", ib, in_, in_ / ib
}'
awk -v base="$base" -v head="$(git rev-parse --short HEAD)" -v basec="$(git rev-parse --short "$base")" \
  -v n="$buildings" -v bytes="$bytes" -v rounds="$rounds" -v rb="$read_base" -v rn="$read_new" \
  -v ib="$import_base" -v in_="$import_new" 'BEGIN {
  printf "{\n  \"benchmark\": \"bench_import --format osm\",\n  \"buildings\": %d,\n  \"osm_bytes\": %d,\n", n, bytes
  printf "  \"base\": \"%s (%s)\",\n  \"new\": \"%s\",\n  \"rounds\": %d,\n", base, basec, head, rounds
  printf "  \"read_osm_xml_s\": {\"base\": %.4f, \"new\": %.4f, \"new_over_base\": %.3f},\n", rb, rn, rn / rb
  printf "  \"import_s\": {\"base\": %.4f, \"new\": %.4f, \"new_over_base\": %.3f}\n}\n", ib, in_, in_ / ib
}' > "$json"
echo "wrote $json"
