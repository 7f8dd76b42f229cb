#!/usr/bin/env bash
# Line and branch coverage of src/ by the test suite (scripts/coverage.sh:
# a gcc --coverage build of its own, ctest, gcovr), printed with the
# uncovered lines; docs/COVERAGE.md has the last recorded figures.
# Fails below issue 8's goal, 98 % of src/'s lines (COIL_COVERAGE_MIN_LINES
# sets another bar; 0 only reports); branch coverage is printed beside it.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
args=(--min-lines "${COIL_COVERAGE_MIN_LINES:-98}")
log=$COIL_CI_DIR/coverage.log
mkdir -p "$COIL_CI_DIR"
status=0
COIL_BUILD_DIR=$COIL_CI_DIR/coverage "$COIL_ROOT/scripts/coverage.sh" "${args[@]}" >"$log" 2>&1 ||
  status=$?
if [[ $status -ne 0 ]]; then
  tail -n 80 "$log" >&2
  die "scripts/coverage.sh exited with $status (log: $log)"
fi
# The per-file table and the two figures.
sed -n '/^coverage.sh: per file/,$p' "$log"
