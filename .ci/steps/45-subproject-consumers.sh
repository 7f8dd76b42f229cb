#!/usr/bin/env bash
# libcoil built inside a consumer's project (tests/consumers/subproject):
#  (a) add_subdirectory(<libcoil source tree>);
#  (b) FetchContent from a local archive of the source tree (URL file://,
#      with URL_HASH; no network);
# each configured where CMocka and Google Benchmark cannot be found
# (pkg-config sees an empty directory, find_package(benchmark|cmocka)
# disabled; checked first: a libcoil configure that needs them fails).
# Each consumer builds and runs its programs (coil::coil, coil::coil_static),
# and must show no libcoil test, benchmark or example target, no libcoil
# test in ctest, the options off, and no -Werror on libcoil's sources.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
work=$COIL_CI_DIR/subproject-consumers
rm -rf "$work"
mkdir -p "$work/empty-pkgconfig"
consumer=$COIL_ROOT/tests/consumers/subproject

# Where CMocka and Google Benchmark are invisible.
hidden() {
  env PKG_CONFIG_LIBDIR="$work/empty-pkgconfig" PKG_CONFIG_PATH= "$@"
}
hide_args=(-DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON -DCMAKE_DISABLE_FIND_PACKAGE_cmocka=ON)

# --- the hiding works: libcoil's own configure with tests (or benchmarks) fails
if hidden cmake -S "$COIL_ROOT" -B "$work/needs-cmocka" -DCOIL_BUILD_TESTS=ON -DCOIL_BUILD_BENCH=OFF \
  -DCOIL_BUILD_EXAMPLES=OFF "${hide_args[@]}" >"$work/needs-cmocka.log" 2>&1; then
  die "CMocka is not hidden: libcoil configured with COIL_BUILD_TESTS=ON"
fi
grep -q "need CMocka" "$work/needs-cmocka.log" ||
  { cat "$work/needs-cmocka.log" >&2; die "the configure without CMocka failed for another reason"; }
if cmake -S "$COIL_ROOT" -B "$work/needs-benchmark" -DCOIL_BUILD_TESTS=ON -DCOIL_BUILD_BENCH=ON \
  -DCOIL_BUILD_EXAMPLES=OFF -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
  >"$work/needs-benchmark.log" 2>&1; then
  die "Google Benchmark is not hidden: libcoil configured with COIL_BUILD_BENCH=ON"
fi
grep -q "need Google Benchmark" "$work/needs-benchmark.log" ||
  { cat "$work/needs-benchmark.log" >&2; die "the configure without Google Benchmark failed for another reason"; }
say "hidden: a libcoil configure that needs CMocka or Google Benchmark fails here"

# --- a local archive of the source tree, as a release download would be
tar -C "$COIL_ROOT" --exclude=./build --exclude=./.git --transform 's,^\.,libcoil-src,' \
  -czf "$work/libcoil-src.tar.gz" .
hash=SHA256=$(sha256sum "$work/libcoil-src.tar.gz" | cut -d' ' -f1)

check_consumer() {  # name [cmake args...]
  local name=$1 dir=$work/$1
  shift
  hidden cmake -S "$consumer" -B "$dir" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON "${hide_args[@]}" "$@" \
    >"$dir.log" 2>&1 || { cat "$dir.log" >&2; die "$name: configure"; }
  hidden cmake --build "$dir" --parallel "$COIL_JOBS" >>"$dir.log" 2>&1 ||
    { tail -n 60 "$dir.log" >&2; die "$name: build"; }
  # Options: off by default in a subproject.
  local opt
  for opt in COIL_BUILD_TESTS COIL_BUILD_BENCH COIL_BUILD_EXAMPLES COIL_WARNINGS_AS_ERRORS; do
    grep -q "^$opt:BOOL=OFF$" "$dir/CMakeCache.txt" ||
      die "$name: $opt is not OFF ($(grep "^$opt:" "$dir/CMakeCache.txt" || echo unset))"
  done
  # Targets: the consumer's two programs and libcoil's libraries, nothing else.
  local targets extra
  targets=$(cmake --build "$dir" --target help | sed -n 's/^\.\.\. \([^ ]*\).*/\1/p' |
    grep -Ev '\.(o|i|s)$' | sort)
  extra=$(grep -Evx 'all|clean|depend|edit_cache|rebuild_cache|install|install/local|install/strip|list_install_components|test|consumer_shared|consumer_static|coil|coil_static|coil_objects' \
    <<<"$targets" || true)
  [[ -z $extra ]] || die "$name: libcoil made targets a consumer does not want: $(tr '\n' ' ' <<<"$extra")"
  # ctest: only the consumer's own tests.
  local tests
  tests=$(cd "$dir" && ctest -N | sed -n 's/^ *Test *#[0-9]*: *//p' | sort | tr '\n' ' ')
  [[ $tests == "consumer_shared consumer_static " ]] || die "$name: ctest lists: $tests"
  # No -Werror on libcoil's own sources.
  if grep -E '"command".*-Werror.*/src/[a-z_]+/[a-z_]+\.cpp' "$dir/compile_commands.json" >/dev/null; then
    die "$name: libcoil's sources are compiled with -Werror in a consumer's build"
  fi
  (cd "$dir" && ctest --output-on-failure) >>"$dir.log" 2>&1 || { tail -n 40 "$dir.log" >&2; die "$name: run"; }
  if readelf -d "$dir/consumer_static" | grep -q 'NEEDED.*libcoil'; then
    die "$name: consumer_static loads libcoil.so"
  fi
  say "$name: built and ran consumer_shared and consumer_static; targets: $(tr '\n' ' ' <<<"$targets")"
}

check_consumer add-subdirectory -DCOIL_CONSUMER_MODE=subdirectory -DCOIL_SOURCE_DIR="$COIL_ROOT"
check_consumer fetchcontent -DCOIL_CONSUMER_MODE=fetchcontent \
  -DCOIL_URL="file://$work/libcoil-src.tar.gz" -DCOIL_URL_HASH="$hash"
"$work/fetchcontent/consumer_static" | sed 's/^/    /'
say "ok: add_subdirectory and FetchContent consumers without CMocka or Google Benchmark"
