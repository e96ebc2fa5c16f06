#!/usr/bin/env bash
# @brief Every member a header's comments name (an identifier ending in '_') is declared in that
# header: a comment about a member that was renamed or removed misleads the next reader.
# Usage: doc_members_test.sh HEADER...   (exit 1 and one line per stale name)
set -euo pipefail
status=0
for h in "$@"; do
  # Declarations: `type name_;`, `name_{...}`, `name_ = ...`, `name_[...]`, `name_(...)` outside comments.
  code=$(sed -e 's|//.*$||' "$h")
  for name in $(grep -o '//.*' "$h" | grep -oP '\b[a-z][a-z0-9_]*[a-z0-9]_(?![\w*])' | sort -u); do
    if ! grep -qE "\b${name}\s*(;|\{|=|\[|\()" <<<"$code"; then
      echo "$h: a comment names ${name}, which the header does not declare"
      status=1
    fi
  done
done
exit $status
