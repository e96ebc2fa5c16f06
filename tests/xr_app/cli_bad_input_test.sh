#!/bin/sh
# @brief Bad input never hangs or crashes the CLI (issue 22): special and oversized files, deeply
# nested JSON, --frames 0 and zero or huge report snapshots; every run under a timeout.
set -u
exe=$1
out=$2
sim_manifest=${3:-}  # the simulator runtime manifest: session-loss cases run when it exists
rm -rf "$out"
mkdir -p "$out"
. "$(dirname "$0")/../support/cli_expect.sh"
# A hang exits 124 and a crash exits 128+signal: neither is the wanted code.
t="timeout ${BAD_INPUT_TIMEOUT:-60}"

# --frames 0 would run the walkthrough forever: a usage error naming the option.
expect 2 "walkthrough --frames 0" -- $t "$exe" --simulator --headless --frames 0
has "$out/stderr" "--frames"

# Special files where a file is expected: refused at once, not read forever.
mkfifo "$out/fifo"
expect 1 "ptf check /dev/zero" -- $t "$exe" ptf check /dev/zero
has "$out/stderr" "/dev/zero: not a regular file (a character device)"
expect 1 "ptf check FIFO" -- $t "$exe" ptf check "$out/fifo"
has "$out/stderr" "$out/fifo: not a regular file (a FIFO)"
expect 1 "ptf check DIR" -- $t "$exe" ptf check "$out"
has "$out/stderr" "$out: not a regular file (a directory)"
expect 1 "render --scene /dev/zero" -- $t "$exe" render --scene /dev/zero --out "$out/frame.png"
has "$out/stderr" "/dev/zero: not a regular file"
expect 1 "render --scene DIR" -- $t "$exe" render --scene "$out" --out "$out/frame.png"
has "$out/stderr" "$out: not a regular file (a directory)"
expect 1 "report --requirements /dev/zero" -- $t "$exe" report --requirements /dev/zero --out "$out/report"
has "$out/stderr" "/dev/zero: not a regular file"
expect 1 "report --requirements FIFO" -- $t "$exe" report --requirements "$out/fifo" --out "$out/report"
has "$out/stderr" "$out/fifo: not a regular file (a FIFO)"
[ ! -e "$out/frame.png" ] && [ ! -e "$out/report" ] || { echo "FAIL: output written"; fails=$((fails + 1)); }

# Oversized small inputs: refused by size, not read into memory.
truncate -s 17M "$out/big.ptf.glsl"
expect 1 "ptf check 17 MiB" -- $t "$exe" ptf check "$out/big.ptf.glsl"
has "$out/stderr" "big.ptf.glsl: PTF file larger than 16 MiB"
truncate -s 17M "$out/big.json"
expect 1 "render --scene 17 MiB" -- $t "$exe" render --scene "$out/big.json" --out "$out/frame.png"
has "$out/stderr" "big.json: scene manifest larger than 16 MiB"

# 100k levels of '[' as a value crashed (stack overflow, SIGSEGV) where the value is printed or
# walked; now refused by depth before parsing.
deep() { head -c 100000 /dev/zero | tr '\0' '['; head -c 100000 /dev/zero | tr '\0' ']'; }
{ printf '{"coverage_dbm": '; deep; printf '}'; } >"$out/deep.json"
{
  printf '{"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"building": "yes", "name": '
  deep
  printf '}, "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [0.001, 0], [0.001, 0.001], [0, 0]]]}}]}'
} >"$out/deep.geojson"
expect 1 "report --requirements deep" -- $t "$exe" report --requirements "$out/deep.json" --out "$out/report"
has "$out/stderr" "deep.json: JSON nested deeper than 256 levels"
expect 1 "import-campus --geojson deep" -- $t "$exe" import-campus --geojson "$out/deep.geojson" --out "$out/campus"
has "$out/stderr" "deep.geojson: JSON nested deeper than 256 levels"
expect 1 "render --scene deep" -- $t "$exe" render --scene "$out/deep.json" --out "$out/frame.png"
has "$out/stderr" "deep.json: JSON nested deeper than 256 levels"
# Brackets inside strings do not count.
{ printf '{"coverage_dbm": -70, "x": "'; head -c 1000 /dev/zero | tr '\0' '['; printf '"}'; } >"$out/brackets.json"
expect 1 "requirements with brackets in a string" -- $t "$exe" report --requirements "$out/brackets.json" --out "$out/report"
has "$out/stderr" "brackets.json: x: unknown requirement"
# A long value is quoted as a short excerpt, not in full (60 kB before).
{ printf '{"coverage_dbm": "'; head -c 60000 /dev/zero | tr '\0' 'x'; printf '"}'; } >"$out/long.json"
expect 1 "requirements with a 60 kB value" -- $t "$exe" report --requirements "$out/long.json" --out "$out/report"
has "$out/stderr" "long.json: coverage_dbm"
has "$out/stderr" "(60002 bytes)"
[ "$(wc -c <"$out/stderr")" -lt 1000 ] || { echo "FAIL: message of $(wc -c <"$out/stderr") bytes"; fails=$((fails + 1)); }
[ ! -e "$out/report" ] && [ ! -e "$out/campus" ] || { echo "FAIL: output written"; fails=$((fails + 1)); }

# Report snapshot sizes: 0 crashed the driver and 100000 ran out of memory, both after the
# report folder was half rewritten. Now usage errors before anything is written.
mkdir -p "$out/old_report"
printf 'earlier report\n' >"$out/old_report/report.html"
printf 'scope,name\n' >"$out/old_report/metrics.csv"
before=$(cd "$out/old_report" && ls -la --time-style=full-iso . && cat ./* | cksum)
for size in "--snapshot-width 0" "--snapshot-height 0" "--snapshot-width 100000" "--snapshot-height 100000"; do
  # shellcheck disable=SC2086
  expect 2 "report $size" -- $t "$exe" report --out "$out/old_report" $size
  has "$out/stderr" "${size%% *}"
done
expect 2 "report --out ''" -- $t "$exe" report --out ""
has "$out/stderr" "--out: empty folder name"
after=$(cd "$out/old_report" && ls -la --time-style=full-iso . && cat ./* | cksum)
[ "$before" = "$after" ] || { echo "FAIL: the earlier report folder changed"; fails=$((fails + 1)); }

# A runtime that keeps losing the session: --frames counts across recreated sessions, and after
# three recreations the run gives up (before: recreated ~50 times, --frames never honoured).
if [ -n "$sim_manifest" ] && [ -f "$sim_manifest" ]; then
  export WIFIXR_SIMULATOR_MANIFEST="$sim_manifest"
  expect 0 "--frames 5, session lost every 3 frames" -- \
    env WIFIXR_SIM_LOSE_AFTER_FRAMES=3 WIFIXR_SIM_EYE_WIDTH_PX=64 WIFIXR_SIM_EYE_HEIGHT_PX=64 $t "$exe" --simulator --headless --frames 5
  has "$out/stdout" "OpenXR session lost; recreating it"
  has "$out/stdout" "session ended after"
  expect 1 "--frames 100, session lost every 3 frames" -- \
    env WIFIXR_SIM_LOSE_AFTER_FRAMES=3 WIFIXR_SIM_EYE_WIDTH_PX=64 WIFIXR_SIM_EYE_HEIGHT_PX=64 $t "$exe" --simulator --headless --frames 100
  has "$out/stderr" "the OpenXR session was lost 4 times"
  has "$out/stderr" "giving up after 3 recreations"
else
  echo "skipped: session loss (no simulator manifest)"
fi

finish
