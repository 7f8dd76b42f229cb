#!/usr/bin/env bash
# The Node binding (bindings/node, pure JavaScript over koffi): koffi
# installed from the committed package-lock.json (`npm ci`), the shipped
# declarations checked against the tree's headers (tools/gen-decls.js
# --check says what to regenerate), the tests (node --test) against the
# installed library and headers, and the per-tick overhead against raw koffi
# and against C (bindings/bench/c_tick.c) in the same run.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  "$COIL_ROOT/scripts/setup-debian.sh" nodejs npm
fi
prefix=$(coil_install_prefix)
libdir=$(coil_libdir "$prefix")
library=$libdir/libcoil.so.$(coil_abi_major)
unset COIL_LIBRARY COIL_INCLUDE
node_dir=$COIL_ROOT/bindings/node
say "node $(node --version), npm $(npm --version)"

# koffi's prebuilt binary comes in its platform package: no install script
# is needed (and none runs).
(cd "$node_dir" && npm ci --ignore-scripts --no-audit --no-fund)
node "$node_dir/tools/gen-decls.js" --check
(cd "$node_dir" && COIL_LIBRARY=$library COIL_INCLUDE=$prefix/include node --test test/)

work=$COIL_CI_DIR/node-bench
mkdir -p "$work"
cc -O2 -I"$prefix/include" "$COIL_ROOT/bindings/bench/c_tick.c" -L"$libdir" -lcoil \
  -Wl,-rpath,"$libdir" -o "$work/c_tick"
COIL_LIBRARY=$library node "$node_dir/bench/overhead.js" --c "$work/c_tick"
