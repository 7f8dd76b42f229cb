#!/usr/bin/env bash
# The Python binding's tests (unittest) against the installed library, and
# the package found through the dynamic loader (no COIL_LIBRARY).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
command -v python3 >/dev/null || "$COIL_ROOT/scripts/setup-debian.sh" python3
prefix=$(coil_install_prefix)
libdir=$(coil_libdir "$prefix")
export PYTHONDONTWRITEBYTECODE=1
COIL_LIBRARY=$libdir/libcoil.so.$(coil_abi_major) \
  python3 -m unittest discover -s "$COIL_ROOT/bindings/python/tests" -v
LD_LIBRARY_PATH=$libdir PYTHONPATH=$COIL_ROOT/bindings/python \
  python3 -c 'import coil; print("20-python: import coil by soname:", coil.version_string())'
