#!/usr/bin/env bash
# @brief One entry point for a fresh Debian 12 machine: install packages, build, then run.
#
#   scripts/setup.sh demo   install + build + run the main job on the bundled default campus
#   scripts/setup.sh test   install + check the formatting + build + run every test (also the ASan/UBSan
#                           unit build and a bounded libFuzzer run of every parser: WIFIXR_FUZZ_SECONDS
#                           each, default 4)
#   scripts/setup.sh build  install + build only
#
# Idempotent: packages already installed are not reinstalled (apt is not even called), an
# existing build folder is reused incrementally.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build_dir=${WIFIXR_BUILD_DIR:-$root/build}
asan_dir=${WIFIXR_ASAN_BUILD_DIR:-$root/build-asan}
jobs=$(nproc 2>/dev/null || echo 2)

log() { printf '\033[1m[setup]\033[0m %s\n' "$*"; }

install_packages() {
  local wanted missing=()
  wanted=$(grep -v '^\s*#' scripts/packages.txt | grep -v '^\s*$')
  for p in $wanted; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    log "all $(echo "$wanted" | wc -l) Debian packages present"
    return
  fi
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo=sudo
  fi
  log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update
  $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

# configure_and_build DIR [TARGET] -- CMAKE_ARGS...
configure_and_build() {
  local dir=$1 target=$2; shift 2
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    log "configuring $dir"
    cmake -S "$root" -B "$dir" -G Ninja -DWIFIXR_WERROR=ON "$@"
  fi
  log "building $dir${target:+ (target $target)}"
  cmake --build "$dir" -j "$jobs" ${target:+--target "$target"}
}

run_tests() {
  local status=0
  log "checking the C++ formatting (scripts/format.sh --check)"
  "$root/scripts/format.sh" --check || status=1
  configure_and_build "$build_dir" "" -DCMAKE_BUILD_TYPE=RelWithDebInfo
  log "running the test suite (build: $build_dir)"
  (cd "$build_dir" && ctest --output-on-failure -j "$jobs" --timeout 900) || status=1
  configure_and_build "$asan_dir" wifixr_unit_tests -DCMAKE_BUILD_TYPE=Debug -DWIFIXR_SANITIZE=ON \
    -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DCMAKE_C_FLAGS_DEBUG=-g1  # line tables are all the reports need
  log "running unit tests under AddressSanitizer + UndefinedBehaviorSanitizer (leaks fail)"
  (cd "$asan_dir" && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
     ctest --output-on-failure -j "$jobs" -L unit --timeout 900) || status=1
  local fuzz_s=${WIFIXR_FUZZ_SECONDS:-3}
  log "fuzzing every parser for $fuzz_s s each (13 targets, as many at once as there are cores; libFuzzer + ASan/UBSan; any crash, leak or report fails)"
  "$root/scripts/fuzz.sh" all "$fuzz_s" || status=1
  if [ $status -ne 0 ]; then
    echo "setup: some tests failed (see above)" >&2
  fi
  return $status
}

run_demo() {
  configure_and_build "$build_dir" "" -DCMAKE_BUILD_TYPE=RelWithDebInfo
  log "running the main job on the bundled default campus"
  "$build_dir/xr_app/wifixr" demo --out "$root/out"
}

mode=${1:-}
case "$mode" in
  demo) install_packages; run_demo ;;
  test) install_packages; run_tests ;;
  build) install_packages; configure_and_build "$build_dir" "" -DCMAKE_BUILD_TYPE=RelWithDebInfo ;;
  *) echo "usage: scripts/setup.sh demo|test|build" >&2; exit 2 ;;
esac
