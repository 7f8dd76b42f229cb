#!/usr/bin/env bash
# The C, C++, Python and Lua examples read the same demonstration
# (examples/demo/task1_demo.txt) and must print the same learned policy.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
command -v luajit >/dev/null || "$COIL_ROOT/scripts/setup-debian.sh" luajit
prefix=$(coil_install_prefix)
libdir=$(coil_libdir "$prefix")
work=$COIL_CI_DIR/embedding-examples
rm -rf "$work"
mkdir -p "$work"
demo=$COIL_ROOT/examples/demo/task1_demo.txt
export COIL_LIBRARY=$libdir/libcoil.so.$(coil_abi_major) PYTHONDONTWRITEBYTECODE=1

for lang in c cpp; do
  cmake -S "$COIL_ROOT/examples/minimal-$lang" -B "$work/$lang" -DCMAKE_PREFIX_PATH="$prefix" \
    >"$work/$lang.log" 2>&1 && cmake --build "$work/$lang" >>"$work/$lang.log" 2>&1 ||
    { cat "$work/$lang.log" >&2; die "examples/minimal-$lang: build"; }
done
"$work/c/coil_minimal_c" "$demo" >"$work/c.out"
"$work/cpp/coil_minimal_cpp" "$demo" >"$work/cpp.out"
PYTHONPATH=$COIL_ROOT/bindings/python python3 "$COIL_ROOT/examples/python/task1.py" "$demo" \
  >"$work/python.out"
LUA_PATH="$COIL_ROOT/bindings/lua/?.lua;;" luajit "$COIL_ROOT/examples/lua/task1.lua" "$demo" \
  >"$work/lua.out"

rows=$(grep -c '^bearing=' "$work/c.out" || true)
[[ $rows == 4 ]] || { cat "$work/c.out"; die "the C example printed $rows policy rows, not 4"; }
for lang in cpp python lua; do
  diff -u "$work/c.out" "$work/$lang.out" || die "the $lang example printed another policy"
done
say "C, C++, Python and Lua print the same policy:"
sed 's/^/    /' "$work/c.out"
# What the demonstration shows (tactic CW); a different choice is the
# learner's business (the arena scores it), so only a note.
want=$'-1 -1 0\n0 0 1\n1 1 0\n100 1 0'
got=$(sed -n 's/^bearing=\([^ ]*\) -> rotation=\([^ ]*\) motion=\([^ ]*\) .*/\1 \2 \3/p' "$work/c.out")
[[ $got == "$want" ]] && say "the policy is the demonstrated one" ||
  say "note: the learned policy is not the demonstrated one (bearing rotation motion): $want"
