#!/usr/bin/env bash
# @brief `wifixr report` on the default campus (generated, surveyed and baked on first use), then
# the HTML page opened in headless Chromium: it loads without console errors, asks for nothing
# from the network, and every image decodes (naturalWidth > 0, counted by the page itself).
# The screenshot stays in OUT/screenshot.png as the test's artifact.
# usage: cli_report_chromium_test.sh WIFIXR CHROMIUM OUT
set -euo pipefail
wifixr=$1 chromium=$2 out=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
command -v "$chromium" >/dev/null || fail "'$chromium' not found: install Debian's chromium (scripts/packages.txt)"
rm -rf "$out" && mkdir -p "$out"
export WIFIXR_CAMPUS_DIR="$out/campus"
"$wifixr" report --out "$out/report" --snapshot-width 320 --snapshot-height 200 | tee "$out/report.log"
page="$out/report/report.html"
[ -s "$page" ] || fail "no report.html"
for f in metrics.json metrics.csv access_points.csv map_dead_zones.png map_cochannel_overlap.png \
         map_strongest_network.png map_confidence.png snapshot_overview.png compare_overlap_after.png \
         compare_cochannel_before.png compare_cochannel_after.png; do
  [ -s "$out/report/$f" ] || fail "missing $f"
done
# The what-if pair must show the change (a channel change keeps every field; the pair shows the
# contention volume): identical PNG bytes would mean identical pictures.
cmp -s "$out/report/compare_cochannel_before.png" "$out/report/compare_cochannel_after.png" &&
  fail "the co-channel before/after snapshots are identical"
if grep -Eo '(src|href)="[a-z]+://[^"]*' "$page" | grep -v '^src="data:' | grep -q .; then
  fail "the page references the network: $(grep -Eo '(src|href)="[a-z]+://[^"]*' "$page" | head -3)"
fi
expected=$(grep -o 'data-expected="[0-9]*"' "$page" | grep -o '[0-9]*')
[ "${expected:-0}" -ge 10 ] || fail "the page holds only ${expected:-0} images"

flags=(--headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run --hide-scrollbars
       --user-data-dir="$out/chromium-profile" --enable-logging=stderr --v=0 --log-level=0 --virtual-time-budget=10000)
# The checks below must be able to fail: a page with a script error and a broken image trips both.
printf '%s' '<html><body><img src="missing.png"><p id="image-check" data-ok="0"></p><script>nosuch();</script></body></html>' \
  >"$out/broken.html"
"$chromium" "${flags[@]}" --dump-dom "file://$out/broken.html" >/dev/null 2>"$out/chromium-broken.log" || true
grep -q 'Uncaught ReferenceError' "$out/chromium-broken.log" || fail "console errors would not be seen (see $out/chromium-broken.log)"
"$chromium" "${flags[@]}" --dump-dom "file://$page" >"$out/dom.html" 2>"$out/chromium-dom.log" || true
"$chromium" "${flags[@]}" --window-size=1280,3000 --screenshot="$out/screenshot.png" "file://$page" \
  >/dev/null 2>"$out/chromium-shot.log" || true
ok=$(grep -o 'id="image-check"[^>]*data-ok="[^"]*"' "$out/dom.html" | grep -o 'data-ok="[^"]*"' | grep -o '"[^"]*"' | tr -d '"' || true)
[ -n "$ok" ] || fail "the page's image check did not run (see $out/chromium-dom.log)"
[ "$ok" = "$expected" ] || fail "only $ok of $expected images decoded"
if grep -E 'CONSOLE|Uncaught|ERR_FILE_NOT_FOUND|Failed to load' "$out/chromium-dom.log" | grep -Eiv 'dbus|gpu|sandbox' | grep -q .; then
  fail "console errors: $(grep -E 'CONSOLE|Uncaught|Failed to load' "$out/chromium-dom.log" | head -5)"
fi
[ -s "$out/screenshot.png" ] || fail "no screenshot (see $out/chromium-shot.log)"
# Bad input: clear messages, non-zero exits, nothing written.
printf '{"coverage_dbm": "-67 dBm"}' >"$out/bad.json"
set +e
msg=$("$wifixr" report --out "$out/bad1" --requirements "$out/bad.json" --no-snapshots 2>&1); rc=$?
set -e
[ $rc -eq 1 ] && grep -q 'coverage_dbm: expected a number of dBm' <<<"$msg" || fail "bad requirements: rc $rc, '$msg'"
[ ! -e "$out/bad1/report.html" ] || fail "a report was written despite bad requirements"
set +e
msg=$("$wifixr" report --out "$out/bad2" --what-if "channel nosuch/ch1 6" --no-snapshots 2>&1); rc=$?
set -e
[ $rc -eq 1 ] && grep -q "unknown network 'nosuch/ch1'" <<<"$msg" || fail "unknown network: rc $rc, '$msg'"
[ ! -e "$out/bad2/report.html" ] || fail "a report was written despite a bad what-if"
echo "report page: $ok of $expected images decoded, no console errors; screenshot $out/screenshot.png"
