#!/usr/bin/env bash
# @brief The project's C++ formatting: Debian's clang-format (14 on Debian 12) with .clang-format
# (Google style, 110 columns) over every tracked .cpp/.hpp/.h/.c file.
#
#   scripts/format.sh          rewrite the files in place
#   scripts/format.sh --check  change nothing; list the files that are not formatted and fail
#                              (`scripts/setup.sh test` runs this first)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
command -v clang-format >/dev/null || { echo "format: clang-format is missing (scripts/setup.sh installs it)" >&2; exit 1; }
jobs=$(nproc 2>/dev/null || echo 2)

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  list() { git ls-files -z -- '*.cpp' '*.hpp' '*.h' '*.c'; }
else
  list() { find . -path ./build -prune -o -path './build-*' -prune -o \
             \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.c' \) -print0; }
fi

case "${1:-}" in
  "")
    list | xargs -0 -r -P "$jobs" -n 16 clang-format -i --style=file
    ;;
  --check)
    bad=$(list | xargs -0 -r -P "$jobs" -n 16 sh -c \
            'for f; do clang-format --style=file "$f" | cmp -s - "$f" || echo "$f"; done' sh | sort)
    if [ -n "$bad" ]; then
      echo "format: these files are not formatted (run scripts/format.sh):" >&2
      echo "$bad" | sed 's/^/  /' >&2
      exit 1
    fi
    echo "format: $(list | tr -cd '\0' | wc -c) files formatted"
    ;;
  *) echo "usage: scripts/format.sh [--check]" >&2; exit 2 ;;
esac
