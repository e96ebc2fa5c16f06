#!/usr/bin/env bash
# @brief A/B two builds with bench_volume: the same cases with each build's own bench_volume,
# alternated, then per case and march the least process CPU ms of each build and B/A.
#
# Usage: scripts/bench-volume-ab.sh [--rounds N] [--out DIR] [--json FILE] BUILD_A BUILD_B [CASE...]
#   BUILD_A, BUILD_B  build folders, each with tests/bench/bench_volume
#   --rounds N        A, B, A, B, ... N times each (default 2)
#   --out DIR         where each run's JSON goes (default build-ab/volume)
#   --json FILE       the summary as JSON (default DIR/summary.json)
#   CASE              a bench_volume --filter (SIZE/NETWORKS/CAMERA/MIX, e.g. 512/5/interior/all);
#                     default: 512/5/interior/all 512/5/grazing/all 1024/5/exterior/all 1024/1/exterior/base
# Columns compared: shells_ms and half_ms (the one-ray-per-pixel and the half-resolution march),
# floor_ms as the control (the same pass in both builds: B/A away from 1 is the noise).
# Process CPU time is the bench's measure: other jobs on the cores move it less than wall time.
set -euo pipefail

rounds=2
out="build-ab/volume"
json=
while [[ $# -gt 0 ]]; do
  case "$1" in
    --rounds) rounds="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --json) json="$2"; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) break ;;
  esac
done
if [[ $# -lt 2 ]]; then
  echo "bench-volume-ab.sh: need BUILD_A and BUILD_B (try --help)" >&2
  exit 2
fi
a="$(cd "$1" && pwd)"
b="$(cd "$2" && pwd)"
shift 2
cases=("$@")
[[ ${#cases[@]} -gt 0 ]] || cases=(512/5/interior/all 512/5/grazing/all 1024/5/exterior/all 1024/1/exterior/base)
for build in "$a" "$b"; do
  [[ -x "$build/tests/bench/bench_volume" ]] || { echo "bench-volume-ab.sh: no $build/tests/bench/bench_volume" >&2; exit 2; }
done
mkdir -p "$out"
rm -f "$out"/*.json

for ((r = 1; r <= rounds; r++)); do
  for c in "${cases[@]}"; do
    for side in a b; do
      build="$a"
      [[ "$side" == b ]] && build="$b"
      name="$side-$r-${c//\//_}"
      "$build/tests/bench/bench_volume" --sizes "${c%%/*}" --psnr-size 0 --filter "$c" --json "$out/$name.json" \
        > "$out/$name.log"
    done
  done
  echo "round $r done"
done

python3 - "$out" "${json:-$out/summary.json}" "$a" "$b" <<'EOF'
import glob, json, os, sys
out, dest, build_a, build_b = sys.argv[1:5]
best = {}
for f in glob.glob(os.path.join(out, "*.json")):
    side = os.path.basename(f)[0]
    for r in json.load(open(f))["results"]:
        case = f'{r["size"]}/{r["networks"]}/{r["camera"]}/{r["mix"]}'
        for k in ("floor_ms", "shells_ms", "half_ms"):
            if r.get(k, -1) > 0:
                slot = best.setdefault((case, k), {})
                slot[side] = min(slot.get(side, 1e30), r[k])
rows = []
print(f'{"case":28} {"pass":10} {"A ms":>9} {"B ms":>9} {"B/A":>6}')
for (case, k), v in sorted(best.items()):
    if "a" in v and "b" in v:
        print(f'{case:28} {k[:-3]:10} {v["a"]:9.1f} {v["b"]:9.1f} {v["b"] / v["a"]:6.2f}')
        rows.append({"case": case, "pass": k[:-3], "a_ms": v["a"], "b_ms": v["b"], "b_over_a": v["b"] / v["a"]})
with open(dest + ".tmp", "w") as f:
    json.dump({"a": build_a, "b": build_b, "measure": "least process CPU ms over the rounds", "results": rows}, f, indent=1)
os.replace(dest + ".tmp", dest)
print("wrote", dest)
EOF
