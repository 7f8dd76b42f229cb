#!/usr/bin/env bash
# The LuaJIT binding: its shipped declarations checked against the installed
# headers (gen_cdef.lua --check says what to regenerate), its tests against
# the installed library (the path given as an argument, no COIL_LIBRARY),
# and the module from an installed layout (<prefix>/share/lua/5.1/coil.lua)
# loaded with the library's path and nothing else: no environment variable,
# no header on disk; inside a Minetest server with mod security
# (bindings/lua/tests/minetest/run.sh); and the per-tick overhead against
# raw FFI calls and C (bindings/bench/c_tick.c) in the same run.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
command -v luajit >/dev/null || "$COIL_ROOT/scripts/setup-debian.sh" luajit
minetest=$(command -v minetestserver || echo /usr/games/minetestserver)
[[ -x $minetest ]] || "$COIL_ROOT/scripts/setup-debian.sh" minetest-server
prefix=$(coil_install_prefix)
libdir=$(coil_libdir "$prefix")
library=$libdir/libcoil.so.$(coil_abi_major)
unset COIL_LIBRARY COIL_INCLUDE

luajit "$COIL_ROOT/bindings/lua/gen_cdef.lua" --check # against the tree's include/
luajit "$COIL_ROOT/bindings/lua/tests/test_coil.lua" "$library" "$prefix/include"

mkdir -p "$prefix/share/lua/5.1"
cp "$COIL_ROOT/bindings/lua/coil.lua" "$prefix/share/lua/5.1/"
mv "$prefix/include" "$prefix/include.hidden" # the module must not need the headers
trap 'mv "$prefix/include.hidden" "$prefix/include"' EXIT
(
  cd /
  COIL_TEST_LIBRARY=$library LUA_PATH="$prefix/share/lua/5.1/?.lua;;" luajit -e '
    local coil = require("coil").load(os.getenv("COIL_TEST_LIBRARY"))
    local l = coil.new{ coil.action("a", {0, 1}, {rest = 0}), coil.perception("p", {0, 1}, {initial = 0}) }
    l:push("a", 1)
    l:step(0)
    local ok, e = pcall(l.step, l, 0)
    assert(not ok and e:find("^coil_step: timestamp 0 does not increase"), tostring(e))
    l:close()
    print("30-lua: require(\"coil\").load(path) from the installed layout: libcoil " ..
          coil.version_string() .. ", no header read; errors read \"" .. e .. "\"")'
)
mv "$prefix/include.hidden" "$prefix/include"
trap - EXIT

# In a real host's sandbox: Minetest with mod security, the mod loading the
# binding as docs/BINDINGS.md says (no environment variable), an error in a
# callback printed with its sentence.
"$COIL_ROOT/bindings/lua/tests/minetest/run.sh" "$library" "$minetest"

work=$COIL_CI_DIR/lua-bench
mkdir -p "$work"
cc -O2 -I"$prefix/include" "$COIL_ROOT/bindings/bench/c_tick.c" -L"$libdir" -lcoil \
  -Wl,-rpath,"$libdir" -o "$work/c_tick"
luajit "$COIL_ROOT/bindings/lua/bench/overhead.lua" "$library" 600 "$work/c_tick"
