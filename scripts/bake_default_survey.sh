#!/usr/bin/env bash
# @brief Makes the default campus's survey and baked layers with the user pipeline:
# simulated WiGLE 1.6 sessions (two receivers, six sessions) → `wifixr bake` settings → layers.
# usage: scripts/bake_default_survey.sh CAMPUS_DIR [WIFIXR]
#   writes CAMPUS_DIR/survey/session*_receiver*.csv, CAMPUS_DIR/survey/truth.wfl and
#   CAMPUS_DIR/wifi.layers (the manifest's "layers"), all deterministic for the fixed seed.
set -euo pipefail
campus="${1:?usage: $0 CAMPUS_DIR [WIFIXR]}"
wifixr="${2:-build/xr_app/wifixr}"
"$wifixr" simulate-survey --seed 1 --out "$campus/survey" --bake "$campus/wifi.layers"
