#!/usr/bin/env bash
# Line and branch coverage of src/ by the test suite: a gcc build with
# --coverage (-DCOIL_COVERAGE=ON, -O0) in its own build directory, ctest,
# then gcovr on src/.  Prints the two figures and the uncovered lines.
#
#   scripts/coverage.sh [--min-lines PCT] [--with-examples] [--update-doc] [cmake args ...]
#
#   --min-lines PCT   fail (exit 3) when line coverage is below PCT percent
#   --with-examples   also count the examples' tests (the arena); by default
#                     only the suite in tests/ is measured
#   --update-doc      rewrite docs/COVERAGE.md with the figures
#
# Reports go to <build>/coverage/: summary.json, coverage.txt (per file, with
# the uncovered lines), branches.txt and html/index.html.
#
# Environment: COIL_BUILD_DIR (default build/coverage), COIL_JOBS,
# COIL_TEST_TIMEOUT (seconds per test, default 900).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${COIL_BUILD_DIR:-$root/build/coverage}
jobs=${COIL_JOBS:-$(nproc 2>/dev/null || echo 2)}
min_lines=""
examples=OFF
update_doc=0
cmake_args=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --min-lines)
      [[ $# -ge 2 ]] || { echo "coverage.sh: --min-lines needs a percentage" >&2; exit 2; }
      min_lines=$2
      shift 2
      ;;
    --min-lines=*) min_lines=${1#*=}; shift ;;
    --with-examples) examples=ON; shift ;;
    --update-doc) update_doc=1; shift ;;
    *) cmake_args+=("$1"); shift ;;
  esac
done
say() { echo "coverage.sh: $*"; }

"$root/scripts/setup-debian.sh" --coverage
gcc_version=$(gcc -dumpfullversion 2>/dev/null || gcc -dumpversion)
# gcovr reads the .gcda files with the gcov of the compiler that made them.
gcov=gcov
command -v "gcov-${gcc_version%%.*}" >/dev/null && gcov=gcov-${gcc_version%%.*}

cmake -S "$root" -B "$build" -DCMAKE_C_COMPILER=gcc -DCMAKE_CXX_COMPILER=g++ \
  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS_DEBUG="-O0 -g" -DCMAKE_CXX_FLAGS_DEBUG="-O0 -g" \
  -DCOIL_COVERAGE=ON -DCOIL_BUILD_TESTS=ON -DCOIL_BUILD_BENCH=OFF \
  -DCOIL_BUILD_EXAMPLES="$examples" "${cmake_args[@]}"
cmake --build "$build" --parallel "$jobs"
# Counts from this run only.
find "$build" -name '*.gcda' -delete
# A failing test still leaves its counts: the figures are printed, and the
# script fails at the end.
tests_status=0
(cd "$build" && ctest --output-on-failure --parallel "$jobs" --timeout "${COIL_TEST_TIMEOUT:-900}") ||
  tests_status=$?

out=$build/coverage
rm -rf "$out"
mkdir -p "$out/html"
# The .gcda files are searched for in this build only (by default gcovr
# searches the whole root, and so every other coverage build under build/).
gcovr_args=(--root "$root" --filter "$root/src/" --object-directory "$build"
  --gcov-executable "$gcov" --exclude-unreachable-branches --exclude-throw-branches)
gcovr "${gcovr_args[@]}" --json-summary-pretty --json-summary "$out/summary.json" \
  --txt "$out/coverage.txt" --html-details "$out/html/index.html" "$build" >/dev/null
gcovr "${gcovr_args[@]}" --branches --txt "$out/branches.txt" "$build" >/dev/null

# The figures, from gcovr's summary.
read -r line_pct line_cov line_total branch_pct branch_cov branch_total < <(python3 - "$out/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
def pct(c, t): return 100.0 * c / t if t else 100.0
print("%.1f %d %d %.1f %d %d" % (pct(s["line_covered"], s["line_total"]), s["line_covered"],
      s["line_total"], pct(s["branch_covered"], s["branch_total"]), s["branch_covered"],
      s["branch_total"]))
PY
)
echo
say "per file (lines; 'Missing' lists the uncovered lines):"
sed 's/^/    /' "$out/coverage.txt"
echo
say "src/ line coverage:   $line_pct % ($line_cov of $line_total lines)"
say "src/ branch coverage: $branch_pct % ($branch_cov of $branch_total branches)"
say "reports: $out/coverage.txt, $out/branches.txt, $out/html/index.html"

if [[ $update_doc == 1 ]]; then
  commit=$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)
  dirty=""
  [[ -z $(git -C "$root" status --porcelain -- src tests 2>/dev/null) ]] || dirty=" (with uncommitted changes)"
  suite="the test suite in tests/ (unit, api, header and C++ facade tests)"
  [[ $examples == OFF ]] || suite="the test suite in tests/ and the examples' tests (the arena)"
  {
    echo "# Coverage"
    echo
    echo "Line and branch coverage of the engine (\`src/\`) by $suite,"
    echo "as ctest runs them: a gcc build with \`--coverage\` at -O0 (\`-DCOIL_COVERAGE=ON\`),"
    echo "measured by gcovr with throw and unreachable branches left out."
    echo
    echo "**Regenerate this file** with \`scripts/coverage.sh --update-doc\` (about 4 minutes on"
    echo "2 cores). CI's \`.ci/steps/80-coverage.sh\` runs the same measurement on every run and"
    echo "prints the figures and the uncovered lines."
    echo
    echo "Measured at $commit$dirty on $(date -u +%Y-%m-%d), gcc $gcc_version, $(gcovr --version | head -n 1)."
    echo
    echo "| src/ | covered | total | coverage |"
    echo "|---|---:|---:|---:|"
    echo "| lines | $line_cov | $line_total | **$line_pct %** |"
    echo "| branches | $branch_cov | $branch_total | **$branch_pct %** |"
    echo
    echo "The goal (issue 8) is at least 98 % of lines, with branch coverage reported beside it;"
    echo "\`scripts/coverage.sh --min-lines 98\` fails below that, and CI will turn it on"
    echo "(\`COIL_COVERAGE_MIN_LINES=98\`) once the engine rewrite settles."
    echo
    echo "## Per file"
    echo
    echo "Lines per file; \`Missing\` lists the lines no test runs."
    echo
    echo '```'
    cat "$out/coverage.txt"
    echo '```'
    echo
    echo "Branches per file:"
    echo
    echo '```'
    cat "$out/branches.txt"
    echo '```'
  } >"$root/docs/COVERAGE.md"
  say "wrote docs/COVERAGE.md"
fi

if [[ $tests_status -ne 0 ]]; then
  say "FAILED: some tests failed (ctest exit $tests_status); the figures count what ran" >&2
  exit 1
fi
if [[ -n $min_lines ]]; then
  if python3 -c "import sys; c, t, m = map(float, sys.argv[1:]); sys.exit(0 if 100 * c >= m * t else 1)" \
    "$line_cov" "$line_total" "$min_lines"; then
    say "ok: line coverage $line_pct % >= $min_lines %"
  else
    say "FAILED: line coverage $line_pct % is below --min-lines $min_lines %" >&2
    exit 3
  fi
fi
