#!/usr/bin/env bash
# Tests of the coil command (ctest: tool_coil).
#   run_tool_tests.sh COIL MAKE_FIXTURES WORKDIR
set -uo pipefail
coil=$1 fixtures=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
"$fixtures" . || { echo "FAIL: make_fixtures"; exit 1; }

failures=0
pass() { echo "ok: $*"; }
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
# expect CODE "description" command...: runs it (stdout to out.txt, stderr to
# err.txt) and checks its exit code.
expect() {
  local want=$1 what=$2
  shift 2
  "$@" >out.txt 2>err.txt
  local got=$?
  if [[ $got == "$want" ]]; then pass "$what (exit $got)"; else
    fail "$what: exit $got, want $want"
    sed 's/^/    stderr: /' err.txt | head -5
  fi
}
# has FILE TEXT "description": FILE contains TEXT (a fixed string).
has() {
  if grep -qF -- "$2" "$1"; then pass "$3"; else
    fail "$3: $1 lacks '$2'"
    sed 's/^/    /' "$1" | head -20
  fi
}
