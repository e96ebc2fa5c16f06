#!/usr/bin/env bash
# @brief The bake against the simulator's ground truth on realistic simulated surveys, with the
# scans as logged and with held readings (docs/SURVEY.md "The held-out scans are not the truth").
# usage: scripts/eval-bake-truth.sh [BUILD_DIR] [OUT_DIR]
#   BUILD_DIR  a build with xr_app/wifixr (default build)
#   OUT_DIR    surveys, eval-bake JSON and the summary (default /tmp/wifixr-eval-truth)
# Per survey: simulate-survey --realistic, then eval-bake (leave-one-file-out) with --hold auto and
# --hold off, both with --truth (tables and JSON kept in OUT_DIR). Prints one line per survey: the truth against the held-out scans,
# the bake against the truth as logged and held, IDW against the truth (held), and the ratio.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
out=${2:-/tmp/wifixr-eval-truth}
wifixr=$build/xr_app/wifixr
[ -x "$wifixr" ] || { echo "eval-bake-truth: no $wifixr (build first)" >&2; exit 1; }
mkdir -p "$out"

surveys=(
  "generated-seed1|--seed 1|"
  "generated-seed3|--seed 3|"
  "blocks500-seed7|--campus blocks --size 500 --seed 7|--cell 4m"
)
summary=$out/summary.txt
: > "$summary"
for s in "${surveys[@]}"; do
  IFS='|' read -r name sim_args eval_args <<<"$s"
  dir=$out/$name
  rm -rf "$dir"
  # shellcheck disable=SC2086
  "$wifixr" simulate-survey --realistic $sim_args --out "$dir" >/dev/null
  for hold in auto off; do
    # shellcheck disable=SC2086
    "$wifixr" eval-bake "$dir"/*.csv $eval_args --hold "$hold" --truth "$dir/truth.wfl" \
      --predictors bake,idw,nearest,mean,kriging,truth --json "$out/$name.$hold.json" >"$out/$name.$hold.txt"
  done
  # Table rows: NAME n RMSE MAE bias | 3 distance bands | RMSE bias against the truth.
  row() { awk -v who="$2" '$1 == who && $6 == "|" { print; exit }' "$1"; }
  read -r _ _ t_rmse _ t_bias _ <<<"$(row "$out/$name.auto.txt" truth)"
  b1=$(row "$out/$name.auto.txt" bake | awk '{ print $(NF-1), $NF }')
  i1=$(row "$out/$name.auto.txt" idw | awk '{ print $(NF-1), $NF }')
  b0=$(row "$out/$name.off.txt" bake | awk '{ print $(NF-1), $NF }')
  printf '%-18s truth vs scans %s / %s | bake vs truth: logged %s, held %s | IDW (held) %s | bake/IDW %s\n' \
    "$name" "$t_rmse" "$t_bias" "${b0/ / \/ }" "${b1/ / \/ }" "${i1/ / \/ }" \
    "$(awk -v b="${b1%% *}" -v i="${i1%% *}" 'BEGIN { printf "%.2f", b / i }')" | tee -a "$summary"
done
echo "wrote $summary"
