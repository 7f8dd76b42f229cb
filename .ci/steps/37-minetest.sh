#!/usr/bin/env bash
# examples/minetest: Task 1 in a real Minetest server (Debian's
# minetest-server, 5.6.1), headless on 127.0.0.1 with mod security on.  The
# imitator watches the scripted expert for 60 s of game time, then the
# expert, the imitator acting alone and a random-action bot play 60 s at once,
# each in its own copy of the arena.  Asserts from the mod's result file:
#   - the learned policy's decision for "vial ahead" (bearing 0) is to walk
#     forward without turning (rotation 0, motion 1);
#   - the imitator's vials per minute are at least half the expert's (same
#     world, same start, same 60 s);
#   - and at least three times the random bot's (and more than none).
# About 2 min 10 s of wall time (the run is bounded by a timeout).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
minetest=$(command -v minetestserver || echo /usr/games/minetestserver)
[[ -x $minetest ]] || "$COIL_ROOT/scripts/setup-debian.sh" minetest-server
minetest=$(command -v minetestserver || echo /usr/games/minetestserver)
prefix=$(coil_install_prefix)
library=$(coil_libdir "$prefix")/libcoil.so.$(coil_abi_major)
unset COIL_LIBRARY

work=$COIL_CI_DIR/minetest
mkdir -p "$work"
result=$work/result.txt
rm -f "$result"
COILARENA_DEMO_SECONDS=60 COILARENA_ACT_SECONDS=60 COILARENA_TIMEOUT=240 MINETESTSERVER=$minetest \
  COILARENA_LOG=$work/server.log \
  "$COIL_ROOT/examples/minetest/run.sh" "$library" "$result" >"$work/run.txt" 2>&1 ||
  { cat "$work/run.txt" >&2; die "examples/minetest/run.sh"; }

field() { awk -v k="$1" -v n="$2" '$1 == k && $2 == n { print $3 }' "$result"; }
ahead=$(grep '^policy bearing=0 ' "$result") || die "no policy line for bearing 0 in $result"
act=$(awk '$1 == "act_seconds" { print $2 }' "$result")
expert=$(field rate expert) imitator=$(field rate imitator) random=$(field rate random)
demo=$(field rate expert_demo)
[[ -n $expert && -n $imitator && -n $random ]] || { cat "$result" >&2; die "rates missing"; }

say "$(head -n 1 "$result"), $(grep '^libcoil' "$result"); $(grep '^items' "$result") learned" \
  "from $(awk '$1 == "demo_seconds" { print $2 }' "$result") s of watching"
say "vials per minute over ${act} s of game time: expert $expert, imitator alone $imitator," \
  "random bot $random (expert while demonstrating: $demo);" \
  "$(grep '^outcomes' "$result"), $(grep '^no_match_restarts' "$result"), $(grep '^wall_seconds' "$result")"
while read -r line; do say "$line"; done < <(grep '^policy' "$result")

[[ $ahead == *" rotation=0 motion=1 "* ]] || die "the policy for 'vial ahead' is not to walk forward: $ahead"
awk -v i="$imitator" -v e="$expert" 'BEGIN { exit !(i >= e / 2) }' ||
  die "the imitator's rate $imitator is under half the expert's $expert"
awk -v i="$imitator" -v r="$random" 'BEGIN { exit !(i > 0 && i >= 3 * r) }' ||
  die "the imitator's rate $imitator is not 3x the random bot's $random"
say "passed: 'vial ahead' -> walk forward; imitator >= half the expert's rate and >= 3x the random bot's"
