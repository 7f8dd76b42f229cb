#!/usr/bin/env bash
# Instructions per tick by callgrind (deterministic on a shared machine), for
# the bot of tests/bench/tick_instructions.c: p50, p99 and max over TICKS
# ticks, each counted alone.  Compare two builds as ratios of these counts.
#
#   scripts/tick-instructions.sh [--lib DIR] [--include DIR] [--pre-1.0-api]
#                                [--ticks N] [SCENARIO ...]
#
# DIR of libcoil.so (default build/) and of coil/coil.h (default include/);
# SCENARIO is PERCEPTIONS:idle or PERCEPTIONS:closing (default 2:idle
# 2:closing 8:closing 16:closing 63:closing).  A baseline from before the
# 1.0 names, e.g. the engine before issue 7:
#   git worktree add /tmp/base 9ff7d19 && cmake -S /tmp/base -B /tmp/base/b \
#     -DCMAKE_BUILD_TYPE=Release && cmake --build /tmp/base/b -j2
#   scripts/tick-instructions.sh --lib /tmp/base/b --include /tmp/base/include \
#     --pre-1.0-api 2:idle 2:closing 8:closing 16:closing
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
lib=$root/build include=$root/include defs=() ticks=200 scenarios=()
while (($#)); do
  case $1 in
    --lib) lib=$(cd "$2" && pwd); shift 2 ;;
    --include) include=$(cd "$2" && pwd); shift 2 ;;
    --pre-1.0-api) defs+=(-DCOIL_PRE_1_0_API); shift ;;
    --ticks) ticks=$2; shift 2 ;;
    -h | --help) sed -n '2,17p' "$0"; exit 0 ;;
    *) scenarios+=("$1"); shift ;;
  esac
done
((${#scenarios[@]})) || scenarios=(2:idle 2:closing 8:closing 16:closing 63:closing)
command -v valgrind >/dev/null || { echo "tick-instructions: needs valgrind" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cc -O2 "${defs[@]}" -I"$include" "$root/tests/bench/tick_instructions.c" -o "$work/tick" \
  -L"$lib" -lcoil -Wl,-rpath,"$lib"
printf '%-12s %10s %10s %10s\n' scenario p50 p99 max
for s in "${scenarios[@]}"; do
  mkdir -p "$work/$s"
  (cd "$work/$s" && valgrind --tool=callgrind --callgrind-out-file=cg.%p \
    "$work/tick" "${s%%:*}" "${s##*:}" "$ticks" >/dev/null 2>&1)
  # One dump per timed tick (file cg.PID.K); the first line of totals each.
  for f in "$work/$s"/cg.*.*; do awk '/^(summary|totals):/ {print $2; exit}' "$f"; done |
    sort -n | awk -v s="$s" '{a[NR] = $1}
      END {printf "%-12s %10d %10d %10d\n", s, a[int((NR + 1) / 2)], a[int(NR * 0.99 + 0.5)], a[NR]}'
done
