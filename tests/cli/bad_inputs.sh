#!/bin/sh
# @brief The bad-input sweep (issue 22): every subcommand run the way a careless or hostile user
# would run it, each case under a timeout, counting crashes (killed by a signal), hangs (the
# timeout fired) and clobbered outputs (any change to a folder of pre-existing outputs, or a
# temporary file left in it). Pass: 0 crashes, 0 hangs, 0 clobbered, and every case exits with
# its expected code (and message, where the case names one).
#
# usage: tests/cli/bad_inputs.sh WIFIXR OUT_DIR [SIMULATOR_MANIFEST]
#   BAD_INPUT_TIMEOUT  seconds per case (default 20)
#   BAD_INPUT_VERBOSE  1: print every case, not only the failing ones
#   BAD_INPUT_TIMES    a file: each case's run time in ms is appended to it (to keep the sweep short)
#
# Two kinds of case:
#   check CODE "TEXT" -- ARGS...   a defect fixed in issue 22: exit CODE, and TEXT (a fixed string,
#                                  may be empty) in stdout+stderr
#   any -- ARGS...                 generated combinations (bad files x file options, bad numbers x
#                                  number options): any exit but a crash or a hang, no clobbering
set -u
exe=$1
out=$2
sim_manifest=${3:-}
src=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$out"
mkdir -p "$out"
cd "$out" || exit 1
t=${BAD_INPUT_TIMEOUT:-20}
verbose=${BAD_INPUT_VERBOSE:-0}
cases=0 crashes=0 hangs=0 clobbered=0 wrong=0

# --- Inputs -------------------------------------------------------------------------------------
mkdir -p in scratch guard
data=$src/tests/data/survey
survey=$data/wigle16_quirks.csv
cat >in/b.geojson <<'EOF'
{"type":"FeatureCollection","features":[{"type":"Feature","id":"a","properties":{"building":"yes","height":"12"},"geometry":{"type":"Polygon","coordinates":[[[-76.9430,38.9865],[-76.9425,38.9865],[-76.9425,38.9869],[-76.9430,38.9869],[-76.9430,38.9865]]]}}]}
EOF
"$exe" import-campus --geojson in/b.geojson --out in/scene --map-px 64 >in/setup.log 2>&1 || { echo "setup: import failed"; cat in/setup.log; exit 1; }
# Layers stamped for Sydney, named by a copy of the Maryland scene.
"$exe" simulate-survey --campus blocks --origin -33.86,151.2 --sessions 1 --session-s 30 --size 100 --blocks 1 \
  --out in/aus --bake in/aus.wfl --cell 4m >>in/setup.log 2>&1 || { echo "setup: simulate failed"; cat in/setup.log; exit 1; }
sed 's|"buildings": {|"layers": "../aus.wfl", "buildings": {|' in/scene/scene.json >in/scene/aus_scene.json
scene=in/scene/scene.json
mkfifo in/fifo
mkdir -p in/dir
: >in/empty
head -c 4096 /dev/urandom >in/garbage
head -c 4096 /dev/zero >in/nul
{ head -c 100000 /dev/zero | tr '\0' '['; } >in/deep.json
truncate -s 17M in/big
printf '\033[31mred\033]0;title\007\n' >in/ctrl.txt
# Footprints whose every feature is bad (2-point ring, string coordinates, lat 999).
cat >in/bad_features.geojson <<'EOF'
{"type":"FeatureCollection","features":[
 {"type":"Feature","id":"two","properties":{"building":"yes"},"geometry":{"type":"Polygon","coordinates":[[[0,0],[0.001,0]]]}},
 {"type":"Feature","id":"str","properties":{"building":"yes"},"geometry":{"type":"Polygon","coordinates":[[["a","b"],["c","d"],["e","f"],["a","b"]]]}},
 {"type":"Feature","id":"lat","properties":{"building":"yes"},"geometry":{"type":"Polygon","coordinates":[[[0,999],[0.001,999],[0.001,998],[0,999]]]}}]}
EOF
sed 's|"height":"12"|"height":"1e30"|' in/b.geojson >in/tall.geojson
sed 's/9000\]/9000000000]/g' "$src/tests/import/data/west_hall.city.json" >in/tall.city.json
# The guard's two known bypasses (issue 22, item 15): both pass `ptf check`.
cat >in/inout.ptf.glsl <<'EOF'
// Resets its loop variable through an inout parameter.
void reset(inout int k) { k = 0; }
PtfOutput ptf_user(PtfSample s) {
  float a = 0.0;
  for (int i = 0; i < 4; ++i) { a += 0.001; reset(i); }
  return PtfOutput(vec3(a), 0.5);
}
EOF
cat >in/nested.ptf.glsl <<'EOF'
// Three nested 1024-iteration loops.
PtfOutput ptf_user(PtfSample s) {
  float a = 0.0;
  for (int i = 0; i < 1024; ++i)
    for (int j = 0; j < 1024; ++j)
      for (int k = 0; k < 1024; ++k) a += 1e-9;
  return PtfOutput(vec3(a), 0.5);
}
EOF
# A survey with an SSID whose quote never closes, followed by a row with a quoted SSID.
{
  head -n 2 "$data/same_data_v16.csv"
  printf '10:20:30:40:50:01,"unclosed,[ESS],2019-05-02 14:00:01,1,2412,-52,38.986901,-76.942601,22.0,4.0,,,WIFI\n'
  printf '10:20:30:40:50:02,"quoted",[ESS],2019-05-02 14:00:01,6,2437,-64,38.986901,-76.942601,22.0,4.0,,,WIFI\n'
} >in/unclosed.csv

# The guarded outputs: pre-existing files of every kind that no bad run may change.
mkdir -p guard/dir guard/report
printf 'earlier layers\n' >guard/old.wfl
printf 'earlier image\n' >guard/old.png
printf 'a file\n' >guard/file
printf 'earlier report\n' >guard/report/report.html
mkfifo guard/fifo
ln -s old.png guard/link.png
ln -s missing.png guard/dangling.png
chmod 0640 guard/old.wfl
# Kind, mode, size, inode and mtime of everything: a rename over a file changes its inode.
# A temporary file left behind shows up as a new entry.
snapshot() {
  (cd guard && find . -printf '%y %m %s %i %T@ %p -> %l\n') | LC_ALL=C sort | cksum
}
guard_before=$(snapshot)

# --- The runner ---------------------------------------------------------------------------------
run_case() {  # WANT TEXT ARGS... (WANT "any": no exit code wanted)
  want=$1 text=$2
  shift 2
  cases=$((cases + 1))
  [ -z "${BAD_INPUT_TIMES:-}" ] || t0=$(date +%s%N)
  timeout -k 5 "$t" "$exe" "$@" >scratch/stdout 2>scratch/stderr </dev/null
  rc=$?
  [ -z "${BAD_INPUT_TIMES:-}" ] || echo "$((($(date +%s%N) - t0) / 1000000)) ms: $*" >>"$BAD_INPUT_TIMES"
  verdict=ok
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then
    hangs=$((hangs + 1)); verdict=HANG
  elif [ "$rc" -gt 128 ]; then
    crashes=$((crashes + 1)); verdict="CRASH (signal $((rc - 128)))"
  elif [ "$want" != any ] && [ "$rc" -ne "$want" ]; then
    wrong=$((wrong + 1)); verdict="WRONG EXIT (wanted $want)"
  elif [ -n "$text" ] && ! cat scratch/stdout scratch/stderr | grep -qF -- "$text"; then
    wrong=$((wrong + 1)); verdict="WRONG MESSAGE (wanted: $text)"
  fi
  now=$(snapshot)
  if [ "$now" != "$guard_before" ]; then
    clobbered=$((clobbered + 1)); verdict="$verdict, CLOBBERED"
    guard_before=$now
  fi
  if [ "$verdict" != ok ] || [ "$verbose" = 1 ]; then
    echo "$verdict: rc $rc: wifixr $*"
    [ "$verdict" = ok ] || head -c 600 scratch/stderr
  fi
}
check() { want=$1 text=$2; shift 3; run_case "$want" "$text" "$@"; }
any() { shift; run_case any "" "$@"; }

# --- Defects fixed in issue 22, one case or more each -------------------------------------------
# 6. Outputs that exist and are not regular files are refused (the rename replaced them).
check 1 "guard/fifo: exists and is not a regular file (a FIFO)" -- bake "$survey" --out guard/fifo
check 1 "guard/dir: exists and is not a regular file (a directory)" -- bake "$survey" --out guard/dir
# A device node: a copy of /dev/null's inside the guarded folder (root only), never the real one,
# so a broken build run as root replaces nothing that matters.
if mknod guard/null c 1 3 2>/dev/null; then
  guard_before=$(snapshot)
  check 1 "guard/null: exists and is not a regular file (a character device)" -- bake "$survey" --out guard/null
fi
check 1 "symlink to a missing file" -- bake "$survey" --out guard/dangling.png
check 1 "a FIFO" -- render --scene "$scene" --size 16x16 --out guard/fifo
check 1 "a FIFO" -- simulate-survey --campus blocks --sessions 1 --session-s 10 --size 100 --blocks 1 --out scratch/sim --bake guard/fifo
# 7. Every output checked before any is written: no .wfl when --geotiff is a file.
check 1 "guard/file: exists and is not a folder (a file)" -- bake "$survey" --out guard/new.wfl --geotiff guard/file
# 8. render --out newdir/ created the folder, then failed; --out "" named no path.
check 1 "guard/newdir/: names a folder, not a file" -- render --scene "$scene" --size 16x16 --out guard/newdir/
check 2 "--out: no output path given" -- render --scene "$scene" --size 16x16 --out ""
check 1 "exists and is not a regular file (a directory)" -- render --scene "$scene" --size 16x16 --out guard/dir
# 9. --capture naming a file: every capture failed and the run exited 0.
if [ -n "$sim_manifest" ] && [ -f "$sim_manifest" ]; then
  export WIFIXR_SIMULATOR_MANIFEST="$sim_manifest"
  check 1 "guard/file: exists and is not a folder (a file); expected the capture folder (--capture)" -- \
    --simulator --headless --frames 2 --capture guard/file
  # The walkthrough's enumerated options name what they accept.
  check 2 "--volume-resolution must be auto, half or full, got 'quarter'" -- \
    --simulator --headless --frames 1 --volume-resolution quarter
  check 2 "--stereo must be auto, multiview or per-view, got 'both'" -- --simulator --headless --frames 1 --stereo both
fi
# 10. Layers stamped for another origin rendered over this campus byte for byte.
check 2 "re-bake them for this scene" -- render --scene in/scene/aus_scene.json --size 16x16 --out scratch/aus.png
check 1 "re-bake them for this scene" -- report --scene in/scene/aus_scene.json --no-snapshots --out scratch/aus_report
# 11. Non-finite numbers in options fell back to defaults or rendered a blank sky.
check 2 "--eye-pos must be x,y,z" -- render --scene "$scene" --size 16x16 --out scratch/n.png --eye-pos nan,0,10
for opt in --fov --iso --iso-width --falloff --step --box-top --box-bottom --front-clip --threshold --slice-height; do
  check 2 "$opt: expected a finite number, got 'nan'" -- render --scene "$scene" --size 16x16 --out scratch/n.png $opt nan
done
check 2 "--clip: expected E,N,DX,DY" -- render --scene "$scene" --size 16x16 --synthetic-networks --out scratch/n.png --clip nan,0,1,0
check 2 "--smoothing: expected a finite number, got 'inf'" -- bake "$survey" --out scratch/n.wfl --smoothing inf
check 2 "--storey-m: expected a finite number, got '1e999'" -- import-campus --geojson in/b.geojson --out scratch/imp --storey-m 1e999
check 2 "--cell: expected a positive length" -- bake "$survey" --out scratch/n.wfl --cell nan
# 12. simulate-survey: 1e10 s wrote 0 rows and exited 0; 1e7 m said only std::bad_alloc.
check 2 "--session-s: must be 1..86400" -- simulate-survey --out scratch/sim --session-s 1e10
check 2 "--size: must be above 10 and at most 5000 m" -- simulate-survey --out scratch/sim --size 1e7
check 2 "--seed: must not be negative" -- simulate-survey --out scratch/sim --seed -1
check 2 "--sessions: must be 1..100" -- simulate-survey --out scratch/sim --sessions 100000
# 14. import-campus: inverted bounds, far origins, 1e30 heights.
check 2 "--margin-m: must be 0..10000 m" -- import-campus --geojson in/b.geojson --out scratch/imp --margin-m -1000
check 1 "--origin: the buildings reach" -- import-campus --geojson in/b.geojson --out scratch/imp --origin 0,0
check 2 "--origin: latitude -90..90" -- import-campus --geojson in/b.geojson --out scratch/imp --origin 999,0
check 1 "above the 1000 m limit for a building" -- import-campus --geojson in/tall.geojson --out scratch/imp
check 1 "the limit is 1000 m" -- import-campus --cityjson in/tall.city.json --out scratch/imp
# 15. The PTF loop guard's bypasses: accepted, and bounded when drawn (before: the volume vanished
# or the render never ended).
check 0 "ok" -- ptf check in/inout.ptf.glsl
check 0 "ok" -- ptf check in/nested.ptf.glsl
check 0 "wrote scratch/inout.png" -- render --scene "$scene" --synthetic-networks --volume reference --size 8x8 \
  --out scratch/inout.png --ptf in/inout.ptf.glsl
# 16. An unclosed quote swallowed the next row silently.
check 0 "unclosed_quote" -- survey-info in/unclosed.csv
# Messages: each names the file or option and the reason.
check 1 "in/dir: not a regular file (a directory)" -- import-campus --geojson in/dir --out scratch/imp
check 1 "feature(s) skipped; " -- import-campus --geojson in/bad_features.geojson --out scratch/imp
check 1 "grid of 1e-09 m cells would have" -- bake "$survey" --out scratch/n.wfl --cell 1e-9
check 1 "expected the demo output folder (--out)" -- demo --no-walk --out guard/file
check 1 "in/dir: not a regular file (a directory)" -- report --requirements in/dir --out scratch/rep
check 1 "in/fifo: not a regular file (a FIFO); expected a pins file" -- report --scene "$scene" --pins in/fifo --no-snapshots --out scratch/rep
check 2 "" -- render --scene "$scene" --size 16x16 --out scratch/c.png --passes "$(cat in/ctrl.txt)"
if grep -q "$(printf '\033')" scratch/stderr; then
  echo "FAIL: a control character from the input reached the terminal"; wrong=$((wrong + 1))
fi
check 1 "in/fifo: not a regular file (a FIFO)" -- ptf check in/fifo

# --- Generated: bad files x every file option ---------------------------------------------------
for f in /dev/zero in/fifo in/dir in/missing in/empty in/garbage in/nul in/deep.json in/big in/ctrl.txt; do
  any -- render --scene "$f" --size 16x16 --out scratch/g.png
  any -- render --scene "$scene" --size 16x16 --out scratch/g.png --ptf "$f"
  any -- report --scene "$f" --no-snapshots --out scratch/g_report
  any -- report --scene "$scene" --requirements "$f" --no-snapshots --out scratch/g_report
  any -- report --scene "$scene" --pins "$f" --no-snapshots --out scratch/g_report
  any -- import-campus --geojson "$f" --out scratch/g_imp
  any -- import-campus --osm "$f" --out scratch/g_imp
  any -- import-campus --cityjson "$f" --out scratch/g_imp
  any -- import-campus --geojson in/b.geojson --trees "$f" --out scratch/g_imp
  any -- import-campus --geojson in/b.geojson --map "$f" --map-bounds 38.986,-76.944,38.988,-76.941 --out scratch/g_imp
  any -- import-campus --geojson in/b.geojson --map in/scene/map.png --map-world "$f" --out scratch/g_imp
  any -- bake --scene "$f" --out scratch/g.wfl
  # Survey files may be pipes on purpose (`bake <(zcat walk.csv.gz)`): a FIFO waits for its
  # writer, so here it gets one that writes garbage.
  if [ "$f" = in/fifo ]; then
    for cmd in "bake in/fifo --out scratch/g.wfl" "survey-info in/fifo" "eval-bake in/fifo"; do
      timeout 10 sh -c 'cat in/garbage >in/fifo' >/dev/null 2>&1 &
      # shellcheck disable=SC2086
      any -- $cmd
    done
  else
    any -- bake "$f" --out scratch/g.wfl
    any -- survey-info "$f"
    any -- eval-bake "$f"
  fi
  any -- ptf check "$f"
  # The same files named as outputs where they exist (they must not be replaced).
  case $f in in/missing | /dev/*) ;; *) any -- bake "$survey" --out "$f" ;; esac
done
# Outputs into the guarded folder, every command.
for o in guard/fifo guard/dir guard/file guard/old.wfl/x guard/dangling.png guard/ guard/newdir/ ""; do
  any -- bake "$survey" --out "$o" --cell nan
  any -- render --scene "$scene" --size 16x16 --out "$o" --fov nan
  any -- report --scene in/scene/aus_scene.json --no-snapshots --out "$o"
  any -- import-campus --geojson in/bad_features.geojson --out "$o"
  any -- demo --no-walk --no-volume --scene in/missing --out "$o"
  any -- simulate-survey --out "$o" --sessions 0
  any -- eval-bake "$survey" --json "$o" --cell nan
done
# --- Generated: bad numbers x number options ----------------------------------------------------
# (Numbers that parse make render draw a frame, ~0.5 s each: those run for two options only.)
for v in nan inf -inf 1e999 abc "" 0x10; do
  for opt in --fov --iso --iso-width --falloff --step --box-top --box-bottom --front-clip --threshold --slice-height; do
    any -- render --scene "$scene" --size 8x8 --volume none --out scratch/num.png $opt "$v"
  done
  any -- render --scene "$scene" --size 8x8 --synthetic-networks --out scratch/num.png --clip "$v,0,1,0"
done
for v in -1 0 1e308 " 3"; do
  any -- render --scene "$scene" --size 8x8 --synthetic-networks --out scratch/num.png --step "$v"
  any -- render --scene "$scene" --size 8x8 --out scratch/num.png --fov "$v"
done
for v in nan inf 1e999 -1 0 abc "" " 3"; do
  any -- render --scene "$scene" --size "${v}x8" --out scratch/num.png
  any -- render --scene "$scene" --size 8x8 --eye-pos "$v,0,10" --out scratch/num.png
  for opt in --cell --smoothing --max-accuracy --mask --clamp-min --clamp-max --threads --margin --min-samples --top; do
    any -- bake "$survey" --out scratch/num.wfl $opt "$v"
  done
  for opt in --sessions --receivers --session-s --size --blocks --seed --campus-seed; do
    any -- simulate-survey --campus blocks --sessions 1 --session-s 10 --size 100 --blocks 1 --out scratch/num_sim $opt "$v"
  done
  for opt in --margin-m --storey-m --default-height-m --map-px --cityjson-ground-z --show; do
    any -- import-campus --geojson in/b.geojson --out scratch/num_imp --map-px 64 $opt "$v"
  done
  any -- import-campus --geojson in/b.geojson --out scratch/num_imp --map-px 64 --origin "$v,-76.94"
  any -- report --scene "$scene" --out scratch/num_report --snapshot-width "$v"
  any -- survey-info "$survey" --max-accuracy "$v"
  any -- survey-info "$survey" --list "$v"
done

echo "bad-input sweep: $cases cases: $crashes crashes, $hangs hangs, $clobbered clobbered, $wrong wrong exit or message"
[ "$crashes" -eq 0 ] && [ "$hangs" -eq 0 ] && [ "$clobbered" -eq 0 ] && [ "$wrong" -eq 0 ]
