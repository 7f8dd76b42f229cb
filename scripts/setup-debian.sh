#!/usr/bin/env bash
# Install the Debian packages libcoil needs to build and test, and nothing
# if they are all there already.  Debian 12 (bookworm) or later.
#
#   scripts/setup-debian.sh [--ci] [--fuzz] [--coverage] [extra-package ...]
#
#   --ci             also what .ci/run needs (clang and its sanitizer runtimes,
#                    for the sanitizer build)
#   --fuzz           clang with libFuzzer and the sanitizer runtimes
#                    (tests/fuzz, docs/FUZZING.md)
#   --coverage       gcovr (scripts/coverage.sh, docs/COVERAGE.md)
#   extra-package    more packages (a .ci/steps/ script can ask for its own)
#
# Runs apt-get as root, or through sudo.  COIL_SKIP_SETUP=1 skips it all
# (for machines that are set up some other way).
set -euo pipefail

if [[ ${COIL_SKIP_SETUP:-0} == 1 ]]; then
  exit 0
fi

packages=(
  g++ make cmake pkg-config binutils # compiler, build, nm/objdump
  libeigen3-dev libfmt-dev           # inside the engine (header-only use)
  libcmocka-dev                      # the tests
  libbenchmark-dev                   # tests/bench (built, not run by ctest)
  libcli11-dev                       # tools/coil, the coil command (header-only)
)
for arg in "$@"; do
  case $arg in
    --ci) packages+=(clang libclang-rt-dev) ;;
    --fuzz) packages+=(clang libclang-rt-dev) ;;
    --coverage) packages+=(gcovr) ;;
    -*) echo "setup-debian.sh: unknown option $arg" >&2; exit 2 ;;
    *) packages+=("$arg") ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup-debian.sh: all ${#packages[@]} packages are installed"
  exit 0
fi

if [[ $(id -u) -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null; then
  as_root=(sudo)
else
  echo "setup-debian.sh: need root (or sudo) to install: ${missing[*]}" >&2
  exit 1
fi
echo "setup-debian.sh: installing ${missing[*]}"
"${as_root[@]}" apt-get update
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive \
  apt-get install -y --no-install-recommends "${missing[@]}"
