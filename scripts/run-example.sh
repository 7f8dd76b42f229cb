#!/usr/bin/env bash
# Install what the build needs, build, and run the main example: the arena
# (examples/arena, program coil-arena) when it exists, else the smallest
# example that learns the Task 1 demonstration and prints its policy
# (examples/minimal-c), else the C example of the README.
#
#   scripts/run-example.sh [arguments for the example ...]
#
# Environment: COIL_BUILD_DIR (default build/), COIL_JOBS.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${COIL_BUILD_DIR:-$root/build}
jobs=${COIL_JOBS:-$(nproc 2>/dev/null || echo 2)}

"$root/scripts/setup-debian.sh"
cmake -S "$root" -B "$build" -DCOIL_BUILD_EXAMPLES=ON
targets=$(cmake --build "$build" --target help)

# The first of these that the tree defines is built and run.
for name in coil-arena coil_minimal_c; do
  if grep -Eq "(^|[ .])$name(:| |\$)" <<<"$targets"; then
    cmake --build "$build" --parallel "$jobs" --target "$name"
    program=$(find "$build" -type f -name "$name" -perm -u+x | head -n 1)
    echo "run-example.sh: running ${program#"$build"/}" >&2
    exec "$program" "$@"
  fi
done

# No example in the tree: the README's C example, against the build tree.
cmake --build "$build" --parallel "$jobs" --target coil
example=$build/readme-example
awk '/^```c$/ { on = 1; next } /^```$/ { if (on) exit } on' "$root/README.md" >"$example.c"
"${CC:-cc}" -std=c99 -I"$root/include" "$example.c" -o "$example" \
  -L"$build" -Wl,-rpath,"$build" -lcoil
echo "run-example.sh: running the README example" >&2
exec "$example" "$@"
