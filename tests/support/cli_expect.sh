# @brief Shared helpers for the shell CLI tests (POSIX sh; source it after setting $out).
#   expect CODE DESCRIPTION -- command...   runs the command, stdout/stderr to $out/stdout, $out/stderr,
#                                           counts a failure when its exit status is not CODE
#   has FILE TEXT                           counts a failure when FILE lacks the fixed string TEXT
#   finish                                  prints the result and exits 1 if anything failed
fails=0
expect() {
  want=$1; what=$2; shift 3
  "$@" >"$out/stdout" 2>"$out/stderr"
  got=$?
  if [ "$got" -ne "$want" ]; then
    echo "FAIL: $what: exit $got, wanted $want"; cat "$out/stdout" "$out/stderr"; fails=$((fails + 1))
  else
    echo "ok: $what (exit $got)"
  fi
}
has() {
  grep -qF -- "$2" "$1" || { echo "FAIL: $1 lacks: $2"; cat "$1"; fails=$((fails + 1)); }
}
finish() {
  [ "$fails" -eq 0 ] || { echo "$fails failure(s)"; exit 1; }
  echo "all passed"
}
