#!/usr/bin/env bash
# @brief The bake against the simulator's ground truth on realistic simulated surveys, with the
# scans as logged and with held readings (docs/SURVEY.md "The held-out scans are not the truth").
# usage: scripts/eval-bake-truth.sh [BUILD_DIR] [OUT_DIR]
#   BUILD_DIR  a build with xr_app/wifixr (default build)
#   OUT_DIR    surveys, eval-bake JSON and the summary (default /tmp/wifixr-eval-truth)
# Environment:
#   SURVEYS      names of the surveys to run (default: generated-seed1 generated-seed3 blocks500-seed7;
#                also known: generated-seed5, the draw kept back to check what was tuned on the others)
#   BAKE_ARGS    extra bake options for every eval-bake run (e.g. "--method scan-kriging")
#   COMPARE      a second method scored beside the default, held (default scan-kriging; empty: none)
# Per survey: simulate-survey --realistic, then eval-bake (leave-one-file-out) with --hold auto and
# --hold off, both with --truth (tables and JSON kept in OUT_DIR). Prints one line per survey: the
# truth against the held-out scans, the bake against the truth as logged and held, IDW against the
# truth (held), the ratio, and the COMPARE method held with its ratio.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build}
out=${2:-/tmp/wifixr-eval-truth}
wifixr=$build/xr_app/wifixr
[ -x "$wifixr" ] || { echo "eval-bake-truth: no $wifixr (build first)" >&2; exit 1; }
mkdir -p "$out"
bake_args=${BAKE_ARGS:-}
compare=${COMPARE-scan-kriging}

declare -A known=(
  [generated-seed1]="--seed 1|"
  [generated-seed3]="--seed 3|"
  [generated-seed5]="--seed 5|"
  [blocks500-seed7]="--campus blocks --size 500 --seed 7|--cell 4m"
)
read -r -a names <<<"${SURVEYS:-generated-seed1 generated-seed3 blocks500-seed7}"
summary=$out/summary.txt
: > "$summary"
for name in "${names[@]}"; do
  [ -n "${known[$name]+x}" ] || { echo "eval-bake-truth: unknown survey '$name'" >&2; exit 2; }
  IFS='|' read -r sim_args eval_args <<<"${known[$name]}"
  dir=$out/$name
  rm -rf "$dir"
  # shellcheck disable=SC2086
  "$wifixr" simulate-survey --realistic $sim_args --out "$dir" >/dev/null
  run() {  # run TAG PREDICTORS OPTIONS...
    local tag=$1 predictors=$2
    shift 2
    # shellcheck disable=SC2086
    "$wifixr" eval-bake "$dir"/*.csv $eval_args $bake_args "$@" --truth "$dir/truth.wfl" \
      --predictors "$predictors" --json "$out/$name.$tag.json" >"$out/$name.$tag.txt"
  }
  run auto bake,idw,nearest,mean,kriging,truth --hold auto
  run off bake,idw --hold off
  [ -z "$compare" ] || run compare bake --hold auto --method "$compare"
  # Table rows: NAME n RMSE MAE bias | 3 distance bands | RMSE bias against the truth.
  row() { awk -v who="$2" '$1 == who && $6 == "|" { print; exit }' "$1"; }
  read -r _ _ t_rmse _ t_bias _ <<<"$(row "$out/$name.auto.txt" truth)"
  b1=$(row "$out/$name.auto.txt" bake | awk '{ print $(NF-1), $NF }')
  i1=$(row "$out/$name.auto.txt" idw | awk '{ print $(NF-1), $NF }')
  b0=$(row "$out/$name.off.txt" bake | awk '{ print $(NF-1), $NF }')
  ratio() { awk -v b="${1%% *}" -v i="${i1%% *}" 'BEGIN { printf "%.2f", b / i }'; }
  line=$(printf '%-18s truth vs scans %s / %s | bake vs truth: logged %s, held %s | IDW (held) %s | bake/IDW %s' \
    "$name" "$t_rmse" "$t_bias" "${b0/ / \/ }" "${b1/ / \/ }" "${i1/ / \/ }" "$(ratio "$b1")")
  if [ -n "$compare" ]; then
    c1=$(row "$out/$name.compare.txt" bake | awk '{ print $(NF-1), $NF }')
    line+=$(printf ' | %s (held) %s, /IDW %s' "$compare" "${c1/ / \/ }" "$(ratio "$c1")")
  fi
  echo "$line" | tee -a "$summary"
done
echo "wrote $summary"
