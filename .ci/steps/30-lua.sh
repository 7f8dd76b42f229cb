#!/usr/bin/env bash
# The LuaJIT binding's tests against the installed library and header, and
# the module from an installed layout (<prefix>/share/lua/5.1/coil.lua)
# finding <prefix>/include/coil/coil.h by itself.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
command -v luajit >/dev/null || "$COIL_ROOT/scripts/setup-debian.sh" luajit
prefix=$(coil_install_prefix)
libdir=$(coil_libdir "$prefix")
COIL_LIBRARY=$libdir/libcoil.so.$(coil_abi_major) luajit "$COIL_ROOT/bindings/lua/tests/test_coil.lua"

mkdir -p "$prefix/share/lua/5.1"
cp "$COIL_ROOT/bindings/lua/coil.lua" "$prefix/share/lua/5.1/"
(
  cd /
  COIL_TEST_PREFIX=$prefix LD_LIBRARY_PATH=$libdir LUA_PATH="$prefix/share/lua/5.1/?.lua;;" \
    luajit -e '
    local coil = require "coil"
    local want = os.getenv("COIL_TEST_PREFIX") .. "/share/lua/5.1/../../../include/coil/coil.h"
    assert(coil.header_path == want, "header taken from " .. coil.header_path)
    print("30-lua: require \"coil\" from the installed layout: " .. coil.version_string() ..
          ", declarations from " .. coil.header_path)' 
)
