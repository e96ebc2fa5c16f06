#!/bin/sh
# @brief `wifixr generate-campus` end to end: exit codes 0/1/2, files written, same seed same bytes.
set -u
exe=$1
out=$2
rm -rf "$out"
mkdir -p "$out"
. "$(dirname "$0")/../support/cli_expect.sh"
expect 0 "help" -- "$exe" generate-campus --help
grep -q -- "--seed" "$out/stdout" || { echo "FAIL: --help does not mention --seed"; fails=$((fails + 1)); }
expect 2 "missing --out" -- "$exe" generate-campus --seed 3
expect 2 "bad number" -- "$exe" generate-campus --seed x --out "$out/x"
expect 2 "out-of-range building count" -- "$exe" generate-campus --buildings 0 --out "$out/x"
expect 2 "--realistic-survey without --survey" -- "$exe" generate-campus --realistic-survey --out "$out/x"
grep -q -- "needs --survey" "$out/stderr" || { echo "FAIL: --realistic-survey alone does not say it needs --survey"; fails=$((fails + 1)); }
expect 0 "generate seed 5" -- "$exe" generate-campus --seed 5 --out "$out/a"
grep -q "buildings" "$out/stdout" || { echo "FAIL: no summary printed"; fails=$((fails + 1)); }
for f in scene.json buildings.glb tree.glb map.png trees.csv; do
  [ -s "$out/a/$f" ] || { echo "FAIL: $f missing"; fails=$((fails + 1)); }
done
expect 0 "generate seed 5 again" -- "$exe" generate-campus --seed 5 --out "$out/b"
for f in scene.json buildings.glb tree.glb map.png trees.csv; do
  cmp -s "$out/a/$f" "$out/b/$f" || { echo "FAIL: $f differs between runs"; fails=$((fails + 1)); }
done
touch "$out/plainfile"
expect 1 "output folder is a file" -- "$exe" generate-campus --out "$out/plainfile"
grep -q "plainfile" "$out/stderr" || { echo "FAIL: failure message does not name the folder"; fails=$((fails + 1)); }
expect 1 "too many buildings for the area" -- "$exe" generate-campus --buildings 900 --out "$out/c"
finish
