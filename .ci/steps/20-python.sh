#!/usr/bin/env bash
# The Python binding: its generated declarations (coil/_decls.py) checked
# against the tree's headers (gen_decls.py --check says what to regenerate);
# its tests (unittest) against the installed library and headers; the package installed offline with pip (`pip install
# ./bindings/python`: its in-tree build backend needs nothing from an index)
# into a fresh virtual environment and imported by soname from there; and the
# per-tick overhead of push x3 + step against raw ctypes (at most 2x) and C
# (bindings/bench/c_tick.c) in the same run.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
command -v python3 >/dev/null || "$COIL_ROOT/scripts/setup-debian.sh" python3
python3 -c 'import venv, ensurepip' 2>/dev/null || "$COIL_ROOT/scripts/setup-debian.sh" python3-venv
prefix=$(coil_install_prefix)
libdir=$(coil_libdir "$prefix")
library=$libdir/libcoil.so.$(coil_abi_major)
export PYTHONDONTWRITEBYTECODE=1
unset COIL_LIBRARY

python3 "$COIL_ROOT/bindings/python/gen_decls.py" --check # against the tree's include/
COIL_LIBRARY=$library COIL_HEADER=$prefix/include/coil/coil.h \
  python3 -m unittest discover -s "$COIL_ROOT/bindings/python/tests" -v

venv=$COIL_CI_DIR/python-venv
rm -rf "$venv"
python3 -m venv "$venv"
"$venv/bin/python" -m pip install --no-index --disable-pip-version-check --quiet \
  "$COIL_ROOT/bindings/python"
(
  cd /
  LD_LIBRARY_PATH=$libdir "$venv/bin/python" -c '
import coil, sys
assert coil.__file__.startswith(sys.prefix), coil.__file__
c = coil.Config(conflict_rule="narrowest")
print("20-python: pip-installed coil from", coil.__file__, "by soname:", coil.version_string(),
      "conflict_rule", repr(c.conflict_rule))'
)

work=$COIL_CI_DIR/python-bench
mkdir -p "$work"
cc -O2 -I"$prefix/include" "$COIL_ROOT/bindings/bench/c_tick.c" -L"$libdir" -lcoil \
  -Wl,-rpath,"$libdir" -o "$work/c_tick"
COIL_LIBRARY=$library python3 "$COIL_ROOT/bindings/python/bench/overhead.py" --c "$work/c_tick" \
  --max-ratio 2
