#!/usr/bin/env bash
# Install what the build needs, configure, build, and run every test.
#
#   scripts/test.sh [cmake configure arguments ...]
#
# Warnings are errors here (-DCOIL_WARNINGS_AS_ERRORS=ON, which a later
# -DCOIL_WARNINGS_AS_ERRORS=OFF among the arguments overrides); a project
# that embeds libcoil does not get -Werror.
#
# Environment: COIL_BUILD_DIR (default build/), COIL_JOBS (default: the
# number of processors), COIL_TEST_TIMEOUT (seconds per test, default 600),
# CC/CXX as usual for the compiler.  For example
#   COIL_BUILD_DIR=build/asan scripts/test.sh -DCOIL_SANITIZE=ON
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${COIL_BUILD_DIR:-$root/build}
jobs=${COIL_JOBS:-$(nproc 2>/dev/null || echo 2)}

"$root/scripts/setup-debian.sh"
cmake -S "$root" -B "$build" -DCOIL_BUILD_TESTS=ON -DCOIL_WARNINGS_AS_ERRORS=ON "$@"
cmake --build "$build" --parallel "$jobs"
cd "$build"
ctest --output-on-failure --parallel "$jobs" --timeout "${COIL_TEST_TIMEOUT:-600}"
