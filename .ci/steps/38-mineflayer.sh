#!/usr/bin/env bash
# examples/mineflayer: Task 1 in Minecraft (Java 1.19.4) on a local
# flying-squid 1.12.0 server (127.0.0.1, offline mode, a free port), with
# mineflayer 4.25.0 bots and libcoil through the Node binding.  The
# imitator watches the scripted expert for 60 s, then the expert, the
# imitator acting alone and a random-action bot play 60 s at once, each in
# its own arena.  Packages from the committed package-lock.json files
# (`npm ci`, bindings/node and examples/mineflayer).  Asserts from the
# result file:
#   - the learned policy's decision for "target ahead" (bearing 0) is to
#     walk forward without turning (rotation 0, motion 1);
#   - the imitator's targets per minute are at least half the expert's
#     (same arena layout, same start, same 60 s);
#   - and at least three times the random bot's (and more than none).
# About 2 min 10 s of wall time (bounded by a timeout).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  "$COIL_ROOT/scripts/setup-debian.sh" nodejs npm
fi
prefix=$(coil_install_prefix)
library=$(coil_libdir "$prefix")/libcoil.so.$(coil_abi_major)
unset COIL_LIBRARY COIL_INCLUDE
example=$COIL_ROOT/examples/mineflayer
say "node $(node --version), npm $(npm --version)"

# No package here needs an install script (koffi ships prebuilt binaries
# in its platform packages; mineflayer and flying-squid are plain JS).
(cd "$COIL_ROOT/bindings/node" && npm ci --ignore-scripts --no-audit --no-fund)
(cd "$example" && npm ci --ignore-scripts --no-audit --no-fund)

work=$COIL_CI_DIR/mineflayer
mkdir -p "$work"
result=$work/result.txt
rm -f "$result"
status=0
COILMF_DEMO_SECONDS=60 COILMF_ACT_SECONDS=60 COILMF_TIMEOUT=200 COILMF_SERVER_LOG=$work/server.log \
  timeout -k 10 240 node "$example/run.js" "$library" "$result" >"$work/run.txt" 2>&1 || status=$?
if [[ $status != 0 || ! -s $result ]]; then
  tail -n 60 "$work/run.txt" >&2
  [[ $status == 124 ]] && echo "(killed by timeout after 240 s)" >&2
  die "examples/mineflayer/run.js exited with status $status"
fi

field() { awk -v k="$1" -v n="$2" '$1 == k && $2 == n { print $3 }' "$result"; }
ahead=$(grep '^policy bearing=0 ' "$result") || die "no policy line for bearing 0 in $result"
act=$(awk '$1 == "act_seconds" { print $2 }' "$result")
expert=$(field rate expert) imitator=$(field rate imitator) random=$(field rate random)
demo=$(field rate expert_demo)
[[ -n $expert && -n $imitator && -n $random ]] || { cat "$result" >&2; die "rates missing"; }

say "$(head -n 1 "$result"); $(grep '^libcoil' "$result"); $(grep '^items' "$result") learned" \
  "from $(awk '$1 == "demo_seconds" { print $2 }' "$result") s of watching; $(grep '^frame_check' "$result")"
say "targets per minute over ${act} s: expert $expert, imitator alone $imitator," \
  "random bot $random (expert while demonstrating: $demo);" \
  "$(grep '^walked' "$result"); $(grep '^outcomes' "$result"), $(grep '^no_match_restarts' "$result")," \
  "$(grep '^wall_seconds' "$result")"
while read -r line; do say "$line"; done < <(grep '^policy' "$result")

[[ $ahead == *" rotation=0 motion=1 "* ]] || die "the policy for 'target ahead' is not to walk forward: $ahead"
awk -v i="$imitator" -v e="$expert" 'BEGIN { exit !(i >= e / 2) }' ||
  die "the imitator's rate $imitator is under half the expert's $expert"
awk -v i="$imitator" -v r="$random" 'BEGIN { exit !(i > 0 && i >= 3 * r) }' ||
  die "the imitator's rate $imitator is not 3x the random bot's $random"
say "passed: 'target ahead' -> walk forward; imitator >= half the expert's rate and >= 3x the random bot's"
