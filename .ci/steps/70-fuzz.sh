#!/usr/bin/env bash
# The libFuzzer targets (tests/fuzz, docs/FUZZING.md): built with clang and
# -fsanitize=fuzzer,address,undefined, each run for COIL_FUZZ_SECONDS
# (default 60), COIL_JOBS at a time, from a scratch copy of its committed
# seed corpus.  Any finding (a crash, a sanitizer report, a leak, a broken
# status contract, a timeout, a unit slower than 20 s) fails the step; the
# input that found it is printed as hex so it can be rebuilt from the log
# (docs/FUZZING.md says how to reproduce it).
# Nothing is written into the source tree.
#
#   COIL_FUZZ_SECONDS=600 .ci/steps/70-fuzz.sh     (a longer run)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
seconds=${COIL_FUZZ_SECONDS:-60}
"$COIL_ROOT/scripts/setup-debian.sh" --fuzz >/dev/null

build=$COIL_CI_DIR/fuzz
work=$COIL_CI_DIR/fuzz-run
rm -rf "$work"
mkdir -p "$work"
say "building the fuzz targets with clang in $build"
cmake -S "$COIL_ROOT" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCOIL_BUILD_FUZZ=ON -DCOIL_BUILD_TESTS=OFF -DCOIL_BUILD_BENCH=OFF -DCOIL_BUILD_EXAMPLES=OFF \
  -DCOIL_WARNINGS_AS_ERRORS=ON >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log" >&2; die "configure"; }
cmake --build "$build" --parallel "$COIL_JOBS" --target coil_fuzz coil_fuzz_seeds \
  coil_fuzz_recording_seeds \
  >"$work/build.log" 2>&1 || { tail -n 60 "$work/build.log" >&2; die "build"; }

# The committed seeds are what make_seeds.cpp writes (the corpus may hold
# more, e.g. inputs of fixed findings kept as regressions).
"$build/tests/fuzz/coil_fuzz_seeds" "$work/seeds" >/dev/null
mkdir -p "$work/seeds/fuzz_recording"
"$build/tests/fuzz/coil_fuzz_recording_seeds" "$work/seeds" >/dev/null
(cd "$work/seeds" && find . -type f) | while read -r f; do
  cmp -s "$work/seeds/$f" "$COIL_ROOT/tests/fuzz/corpus/$f" ||
    die "tests/fuzz/corpus/${f#./} is not what make_seeds writes: regenerate the seeds (docs/FUZZING.md)"
done

mapfile -t targets <"$build/tests/fuzz/fuzz-targets.txt"
[[ ${#targets[@]} -gt 0 ]] || die "no fuzz targets in $build/tests/fuzz/fuzz-targets.txt"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The targets run COIL_JOBS at a time (each is one process on one core),
# then each is reported in order.
run_target() {
  local t=$1 corpus=$work/corpus/$1 artifacts=$work/artifacts/$1
  local status=0
  "$build/tests/fuzz/$t" -max_total_time="$seconds" -timeout=25 -report_slow_units=20 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" \
    >"$work/$t.log" 2>&1 || status=$?
  echo "$status" >"$work/$t.status"
}
for t in "${targets[@]}"; do
  mkdir -p "$work/corpus/$t" "$work/artifacts/$t"
  [[ -d $COIL_ROOT/tests/fuzz/corpus/$t ]] || die "no seed corpus tests/fuzz/corpus/$t"
  cp "$COIL_ROOT/tests/fuzz/corpus/$t"/* "$work/corpus/$t/"
done
jobs_at_once=${COIL_JOBS:-2}
for ((i = 0; i < ${#targets[@]}; i += jobs_at_once)); do
  batch=("${targets[@]:i:jobs_at_once}")
  for t in "${batch[@]}"; do
    say "$t: $(find "$work/corpus/$t" -type f | wc -l) seeds, ${seconds} s"
    run_target "$t" &
  done
  wait
done
failed=0
for t in "${targets[@]}"; do
  artifacts=$work/artifacts/$t
  status=$(cat "$work/$t.status" 2>/dev/null || echo 1)
  stats=$(sed -n 's/^stat::\(number_of_executed_units\|average_exec_per_sec\|new_units_added\|peak_rss_mb\): *\([0-9]*\)/\1=\2/p' \
    "$work/$t.log" | tr '\n' ' ')
  found=$(find "$artifacts" -type f | head -n 5)
  if [[ $status -ne 0 || -n $found ]]; then
    failed=1
    echo "----- $t: exit $status; the end of its log:" >&2
    grep -v '^#[0-9]' "$work/$t.log" | tail -n 60 >&2
    for f in $found; do
      echo "----- $t finding $(basename "$f") ($(stat -c %s "$f") bytes), as hex (xxd -r -p to rebuild):" >&2
      head -c 4096 "$f" | od -An -tx1 -v | tr -d ' \n' | fold -w 128 >&2
      echo >&2
    done
    say "$t: FINDING (see above); reproduce with: $build/tests/fuzz/$t <input file>"
  else
    say "$t: no finding; $stats"
  fi
done
[[ $failed == 0 ]] || die "a fuzz target found something"
say "ok: ${#targets[@]} targets, ${seconds} s each, no finding"
