#!/usr/bin/env bash
# The ABI guard: the default build's libcoil.so against abi/libcoil.abi
# (docs/ABI.md says what may change and how to renew the baseline).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
build=$(coil_default_build)
"$COIL_ROOT/abi/abi.sh" check "$build"
