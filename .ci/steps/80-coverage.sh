#!/usr/bin/env bash
# Line and branch coverage of src/ by the test suite (scripts/coverage.sh:
# a gcc --coverage build of its own, ctest, gcovr), printed with the
# uncovered lines; docs/COVERAGE.md has the last recorded figures.
# The 98 % line goal of issue 8 is not enforced yet: set
# COIL_COVERAGE_MIN_LINES=98 to fail below it.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
args=()
[[ -z ${COIL_COVERAGE_MIN_LINES:-} ]] || args+=(--min-lines "$COIL_COVERAGE_MIN_LINES")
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
