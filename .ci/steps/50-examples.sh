#!/usr/bin/env bash
# The examples against the installed library, each compared with the
# expected output written beside it (examples/*/expected.txt): the README's
# (examples/readme, which makes its demonstration itself) and the C, C++,
# Python and Lua ones, which read examples/demo/task1_demo.txt.  Each must
# print its expected.txt exactly (diff -u shows the difference); they all
# print the same learned policy.  The ctest tests example_* do the same
# against the build tree (examples/CMakeLists.txt).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
command -v luajit >/dev/null || "$COIL_ROOT/scripts/setup-debian.sh" luajit
prefix=$(coil_install_prefix)
libdir=$(coil_libdir "$prefix")
work=$COIL_CI_DIR/embedding-examples
rm -rf "$work"
mkdir -p "$work"
examples=$COIL_ROOT/examples
demo=$examples/demo/task1_demo.txt
export COIL_LIBRARY=$libdir/libcoil.so.$(coil_abi_major) PYTHONDONTWRITEBYTECODE=1

for example in readme minimal-c minimal-cpp; do
  cmake -S "$examples/$example" -B "$work/$example" -DCMAKE_PREFIX_PATH="$prefix" \
    >"$work/$example.log" 2>&1 && cmake --build "$work/$example" >>"$work/$example.log" 2>&1 ||
    { cat "$work/$example.log" >&2; die "examples/$example: build"; }
done
"$work/readme/coil_readme_example" >"$work/readme.out"
"$work/minimal-c/coil_minimal_c" "$demo" >"$work/minimal-c.out"
"$work/minimal-cpp/coil_minimal_cpp" "$demo" >"$work/minimal-cpp.out"
PYTHONPATH=$COIL_ROOT/bindings/python python3 "$examples/python/task1.py" "$demo" \
  >"$work/python.out"
LUA_PATH="$COIL_ROOT/bindings/lua/?.lua;;" luajit "$examples/lua/task1.lua" "$demo" \
  >"$work/lua.out"

failed=()
for example in readme minimal-c minimal-cpp python lua; do
  if diff -u --label "examples/$example/expected.txt" --label "examples/$example (printed)" \
    "$examples/$example/expected.txt" "$work/$example.out"; then
    say "examples/$example prints its expected.txt"
  else
    failed+=("$example")
  fi
done
[[ ${#failed[@]} == 0 ]] ||
  die "printed other lines than their expected.txt (diff above: - expected, + printed): ${failed[*]}"
say "every example prints the learned policy:"
sed 's/^/    /' "$work/readme.out"
