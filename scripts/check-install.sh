#!/usr/bin/env bash
# Install a configured and built tree into a scratch prefix and check that a
# program written only against the installed files builds and runs:
#  - the installed layout (headers, libcoil.so.<ABI major>, libcoil.a,
#    coil.pc, the CMake package);
#  - pkg-config: shared, and static (`pkg-config --static`, libcoil.a);
#  - CMake: find_package(coil 1) with coil::coil and coil::coil_static, and
#    find_package(coil 2) refused (SameMajorVersion).
# The program is the README's C example (the first ```c block, which is
# examples/readme/main.c): it declares the Task 1 channels, watches a scripted
# expert and prints the learned policy, which must be
# examples/readme/expected.txt exactly (each of the four builds is compared;
# a difference fails with diff -u).
#
#   scripts/check-install.sh [BUILD_DIR]     (default: build/)
#
# COIL_EXAMPLE_SOURCE=file.c checks with another program instead, whose
# output is compared with COIL_EXAMPLE_EXPECTED=file if that is set (and
# only its exit status is checked if not).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-${COIL_BUILD_DIR:-$root/build}}" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/coil-install-check.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cc=${CC:-cc}

say() { echo "check-install.sh: $*"; }
die() { echo "check-install.sh: FAILED: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$work/install.log" || {
  cat "$work/install.log" >&2
  die "cmake --install"
}

# --- layout
abi=$(sed -n 's/^set(COIL_ABI_MAJOR \([0-9]*\)).*/\1/p' "$root/CMakeLists.txt")
[[ -n $abi ]] || die "cannot read COIL_ABI_MAJOR from CMakeLists.txt"
for h in "$root"/include/coil/*.h "$root"/include/coil/*.hpp; do
  [[ ! -e $h || -f $prefix/include/coil/$(basename "$h") ]] ||
    die "not installed: include/coil/$(basename "$h")"
done
so=$(find "$prefix" -name "libcoil.so.$abi" | head -n 1)
[[ -n $so ]] || die "not installed: libcoil.so.$abi"
libdir=$(dirname "$so")
[[ -f $libdir/libcoil.a ]] || die "not installed: libcoil.a"
[[ -L $libdir/libcoil.so ]] || die "not installed: the libcoil.so link"
soname=$(objdump -p "$so" | awk '$1 == "SONAME" { print $2 }')
[[ $soname == "libcoil.so.$abi" ]] || die "soname is '$soname', not libcoil.so.$abi"
pcdir=$(dirname "$(find "$prefix" -name coil.pc | head -n 1)")
[[ -f $pcdir/coil.pc ]] || die "not installed: coil.pc"
cmakedir=$(dirname "$(find "$prefix" -name coilConfig.cmake | head -n 1)")
for f in coilConfig.cmake coilConfigVersion.cmake coilTargets.cmake; do
  [[ -f $cmakedir/$f ]] || die "not installed: $f"
done
say "layout ok: ${libdir#"$prefix"/}/libcoil.so.$abi, libcoil.a, coil.pc, cmake/coil"

# --- the program
mkdir -p "$work/src"
if [[ -n ${COIL_EXAMPLE_SOURCE:-} ]]; then
  cp "$COIL_EXAMPLE_SOURCE" "$work/src/example.c"
else
  awk '/^```c$/ { on = 1; next } /^```$/ { if (on) exit } on' "$root/README.md" >"$work/src/example.c"
fi
[[ -s $work/src/example.c ]] || die "no \`\`\`c block in README.md"
if [[ -n ${COIL_EXAMPLE_SOURCE:-} ]]; then
  expected=${COIL_EXAMPLE_EXPECTED:-}
else
  expected=${COIL_EXAMPLE_EXPECTED:-$root/examples/readme/expected.txt}
fi
[[ -z $expected || -f $expected ]] || die "no expected output $expected"
cflags=(-std=c99 -Wall -Wextra -pedantic -Werror)

# Runs a program and says what it printed; fails if it fails, or if what it
# printed on stdout is not $expected exactly.
run() {
  local name=$1 status=0
  shift
  "$@" >"$work/$name.out" 2>"$work/$name.err" || status=$?
  if [[ $status != 0 ]]; then
    cat "$work/$name.out" "$work/$name.err" >&2
    die "$name exited with $status"
  fi
  cat "$work/$name.err" >&2
  if [[ -n $expected ]]; then
    diff -u --label "${expected#"$root"/}" --label "$name (printed)" "$expected" "$work/$name.out" ||
      die "$name printed other lines than ${expected#"$root"/} (diff above: - expected, + printed)"
    say "$name printed ${expected#"$root"/}:"
  else
    say "$name ran:"
  fi
  sed 's/^/    /' "$work/$name.out"
}
# Fails if the program loads libcoil.so dynamically.
static_only() {
  if readelf -d "$1" | grep -q 'NEEDED.*libcoil'; then die "$1 needs libcoil.so"; fi
}

# --- pkg-config
export PKG_CONFIG_PATH=$pcdir
version=$(pkg-config --modversion coil)
say "pkg-config coil: version $version, $(pkg-config --cflags --libs coil)"
# shellcheck disable=SC2046
"$cc" "${cflags[@]}" $(pkg-config --cflags coil) "$work/src/example.c" -o "$work/pc-shared" \
  $(pkg-config --libs coil) -Wl,-rpath,"$libdir" || die "pkg-config shared build"
run pc-shared "$work/pc-shared"
# The static library: the same flags with --static, -lcoil taken as libcoil.a.
# shellcheck disable=SC2046
"$cc" "${cflags[@]}" $(pkg-config --static --cflags coil) "$work/src/example.c" \
  -o "$work/pc-static" $(pkg-config --static --libs coil | sed 's/-lcoil\b/-l:libcoil.a/') ||
  die "pkg-config static build"
static_only "$work/pc-static"
run pc-static "$work/pc-static"

# --- CMake package
cat >"$work/src/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.16)
project(coil_consumer LANGUAGES C)
set(WANT 1 CACHE STRING "version to ask for")
find_package(coil ${WANT} CONFIG REQUIRED)
add_executable(cm-shared example.c)
target_link_libraries(cm-shared PRIVATE coil::coil)
add_executable(cm-static example.c)
target_link_libraries(cm-static PRIVATE coil::coil_static)
foreach(t cm-shared cm-static)
  set_target_properties(${t} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${t} PRIVATE -Wall -Wextra -pedantic -Werror)
endforeach()
CMAKE
cmake -S "$work/src" -B "$work/cm" -DCMAKE_PREFIX_PATH="$prefix" >"$work/cm.log" 2>&1 || {
  cat "$work/cm.log" >&2
  die "find_package(coil 1)"
}
cmake --build "$work/cm" >>"$work/cm.log" 2>&1 || {
  cat "$work/cm.log" >&2
  die "CMake consumer build"
}
static_only "$work/cm/cm-static"
run cm-shared "$work/cm/cm-shared"
run cm-static "$work/cm/cm-static"
if cmake -S "$work/src" -B "$work/cm2" -DCMAKE_PREFIX_PATH="$prefix" -DWANT=2 >/dev/null 2>&1; then
  die "find_package(coil 2) accepted version $version"
fi
say "ok: find_package(coil 1) works, find_package(coil 2) is refused"
