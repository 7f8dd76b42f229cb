#!/usr/bin/env bash
# Programs built only against the installed files, run, and compared:
#  - examples/minimal-c with pkg-config, shared and static (libcoil.a);
#  - examples/minimal-c and examples/minimal-cpp with find_package(coil) and
#    coil::coil, then coil::coil_static; minimal-cpp also with -fno-exceptions;
#  - the C++ facade tests (tests/cpp) against the installed coil.hpp, with
#    each compiler there is (g++, clang++).
# Every program must print its example's expected.txt exactly.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
prefix=$(coil_install_prefix)
libdir=$(coil_libdir "$prefix")
work=$COIL_CI_DIR/embedding-consumers
rm -rf "$work"
mkdir -p "$work"
demo=$COIL_ROOT/examples/demo/task1_demo.txt
cc=${CC:-cc}
warn=(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror)

needs_no_libcoil_so() {
  if readelf -d "$1" | grep -q 'NEEDED.*libcoil'; then die "$1 loads libcoil.so"; fi
}
run() {  # name program: runs it on the demonstration, keeps its output
  local status=0
  "$2" "$demo" >"$work/$1.out" 2>"$work/$1.err" || status=$?
  if [[ $status -ne 0 ]]; then
    cat "$work/$1.err" >&2
    die "$1 exited with $status"
  fi
  [[ -s $work/$1.out ]] || die "$1 printed nothing"
  say "$1 ok"
}

# --- pkg-config
export PKG_CONFIG_PATH=$(dirname "$(find "$prefix" -name coil.pc -print -quit)")
say "pkg-config coil $(pkg-config --modversion coil): $(pkg-config --cflags --libs coil)"
src=$COIL_ROOT/examples/minimal-c/main.c
# shellcheck disable=SC2046
"$cc" -std=c99 "${warn[@]}" -DTASK1_DEMO='""' $(pkg-config --cflags coil) "$src" \
  -o "$work/pc-shared" $(pkg-config --libs coil) -Wl,-rpath,"$libdir" || die "pkg-config shared build"
run pc-shared "$work/pc-shared"
# shellcheck disable=SC2046
"$cc" -std=c99 "${warn[@]}" -DTASK1_DEMO='""' $(pkg-config --static --cflags coil) "$src" \
  -o "$work/pc-static" $(pkg-config --static --libs coil | sed 's/-lcoil\b/-l:libcoil.a/') ||
  die "pkg-config static build"
needs_no_libcoil_so "$work/pc-static"
run pc-static "$work/pc-static"

# --- find_package(coil CONFIG REQUIRED), the examples' own CMakeLists
cmake_consumer() {  # name source-dir static(ON/OFF) [cmake args...]
  local name=$1 dir=$2 static=$3
  shift 3
  cmake -S "$dir" -B "$work/$name" -DCMAKE_PREFIX_PATH="$prefix" -DCOIL_EXAMPLE_STATIC="$static" \
    "$@" >"$work/$name.log" 2>&1 || { cat "$work/$name.log" >&2; die "$name: configure"; }
  cmake --build "$work/$name" >>"$work/$name.log" 2>&1 || {
    cat "$work/$name.log" >&2
    die "$name: build"
  }
}
cmake_consumer cm-c-shared "$COIL_ROOT/examples/minimal-c" OFF
cmake_consumer cm-c-static "$COIL_ROOT/examples/minimal-c" ON
cmake_consumer cm-cpp-shared "$COIL_ROOT/examples/minimal-cpp" OFF
cmake_consumer cm-cpp-static "$COIL_ROOT/examples/minimal-cpp" ON
cmake_consumer cm-cpp-noexcept "$COIL_ROOT/examples/minimal-cpp" OFF -DCMAKE_CXX_FLAGS=-fno-exceptions
needs_no_libcoil_so "$work/cm-c-static/coil_minimal_c"
needs_no_libcoil_so "$work/cm-cpp-static/coil_minimal_cpp"
run cm-c-shared "$work/cm-c-shared/coil_minimal_c"
run cm-c-static "$work/cm-c-static/coil_minimal_c"
run cm-cpp-shared "$work/cm-cpp-shared/coil_minimal_cpp"
run cm-cpp-static "$work/cm-cpp-static/coil_minimal_cpp"
run cm-cpp-noexcept "$work/cm-cpp-noexcept/coil_minimal_cpp"

for name in pc-shared pc-static cm-c-shared cm-c-static cm-cpp-shared cm-cpp-static cm-cpp-noexcept; do
  example=minimal-c
  [[ $name != cm-cpp-* ]] || example=minimal-cpp
  diff -u --label "examples/$example/expected.txt" --label "$name (printed)" \
    "$COIL_ROOT/examples/$example/expected.txt" "$work/$name.out" ||
    die "$name printed other lines than examples/$example/expected.txt (- expected, + printed)"
done
say "all consumers print their example's expected.txt:"
sed 's/^/    /' "$work/pc-shared.out"

# --- the C++ facade tests against the installed header, per compiler
for cxx in g++ clang++; do
  command -v "$cxx" >/dev/null || { say "($cxx not installed: skipped)"; continue; }
  cmake -S "$COIL_ROOT/tests/cpp" -B "$work/cpp-$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
    -DCMAKE_CXX_COMPILER="$cxx" >"$work/cpp-$cxx.log" 2>&1 &&
    cmake --build "$work/cpp-$cxx" >>"$work/cpp-$cxx.log" 2>&1 ||
    { cat "$work/cpp-$cxx.log" >&2; die "tests/cpp with $cxx: build"; }
  (cd "$work/cpp-$cxx" && ctest --output-on-failure) || die "tests/cpp with $cxx"
done
