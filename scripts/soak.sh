#!/usr/bin/env bash
# @brief Soak run: the walkthrough on the simulator, headless, for N frames (default 5000) at a
# small eye size; fails on any error or when resident memory at the end exceeds the value after
# warm-up (frame 500) by more than 5 %. Prints the figures and writes build/soak.json.
#   scripts/soak.sh [FRAMES] [EYE_PX]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WIFIXR_BUILD_DIR:-$root/build}
frames=${1:-5000}
eye=${2:-96}
log=$build/soak.log
start=$(date +%s.%N)
WIFIXR_SIM_EYE_WIDTH_PX=$eye WIFIXR_SIM_EYE_HEIGHT_PX=$eye WIFIXR_SIM_PACING=fast \
  "$build/xr_app/wifixr" --simulator --headless --validation --frames "$frames" > "$log" 2>&1
end=$(date +%s.%N)
grep -q "session ended after" "$log" || { echo "soak: the session did not end cleanly, see $log" >&2; exit 1; }
warm=$(awk '$1=="frame" && $2>=500 {print $4; exit}' "$log")
last=$(awk '$1=="frame" {v=$4} END {print v}' "$log")
rendered=$(sed -n 's/.*session ended after \([0-9]*\) rendered.*/\1/p' "$log")
python3 - "$warm" "$last" "$rendered" "$start" "$end" "$eye" "$build/soak.json" <<'PY'
import json, sys
warm, last, rendered = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
secs = float(sys.argv[5]) - float(sys.argv[4])
growth = (last - warm) / warm * 100.0
out = {"frames": rendered, "eye_px": int(sys.argv[6]), "seconds": round(secs, 1),
       "ms_per_frame": round(secs * 1000.0 / max(rendered, 1), 2),
       "rss_after_warmup_kib": warm, "rss_end_kib": last, "rss_growth_percent": round(growth, 2)}
print(json.dumps(out, indent=2))
open(sys.argv[7], "w").write(json.dumps(out, indent=2) + "\n")
sys.exit(0 if growth <= 5.0 else 1)
PY
