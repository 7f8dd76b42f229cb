#!/bin/sh
# Learning curves (issue 9, docs/ARENA.md "Confidence and handing back"):
# Task 1 with demonstrations of 10 to 120 s, per demonstration length the
# mean over the seeds of
#   - the share of key states right, for COIL, the peer and the tree
#     (the paper's scoring, 30 trials a seed);
#   - vials a minute acting alone: COIL's imitator, and the expert;
#   - vials a minute with hand-backs (handback_below, default 0.5: the
#     imitator acts and the expert takes over while it hands back), the
#     share of acting ticks handed back and the items made while acting.
# Prints a Markdown table.
#
#   scripts/arena-curves.sh                          # seeds 1-5, 10 20 30 60 90 120 s
#   scripts/arena-curves.sh --seeds "1 2" --lengths "10 60" --handback 0.7
set -eu

here=$(cd "$(dirname "$0")/.." && pwd)
arena=${ARENA:-$here/build/examples/arena/coil-arena}
seeds="1 2 3 4 5"
lengths="10 20 30 60 90 120"
handback=0.5
while [ $# -gt 0 ]; do
  case $1 in
    --arena) arena=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --lengths) lengths=$2; shift 2 ;;
    --handback) handback=$2; shift 2 ;;
    *) echo "arena-curves.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$arena" ] || { echo "arena-curves.sh: no coil-arena at $arena (build it first)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for len in $lengths; do
  for s in $seeds; do
    "$arena" --task 1 --trials 10 --seed "$s" --no-progress --world demo_seconds="$len" \
      --json >"$work/plain-$len-$s.json"
    "$arena" --task 1 --trials 10 --seed "$s" --no-progress --world demo_seconds="$len" \
      --set handback_below="$handback" --json >"$work/back-$len-$s.json"
  done
done
python3 - "$work" "$handback" "$lengths" "$seeds" <<'PY'
import json, sys
work, handback, lengths, seeds = sys.argv[1], sys.argv[2], sys.argv[3].split(), sys.argv[4].split()
def mean(xs):
    return sum(xs) / len(xs) if xs else 0.0
print("| demo (s) | COIL right | peer right | tree right | vials/min COIL alone | vials/min expert "
      "| vials/min, hand-backs below %s | ticks handed back | items made acting |" % handback)
print("|---|---|---|---|---|---|---|---|---|")
for n in lengths:
    plain = [json.load(open("%s/plain-%s-%s.json" % (work, n, s)))["task1"] for s in seeds]
    back = [json.load(open("%s/back-%s-%s.json" % (work, n, s)))["task1"] for s in seeds]
    trials = [t for b in back for t in b["per_trial"]]
    print("| %s | %.1f %% | %.1f %% | %.1f %% | %.2f | %.2f | %.2f | %.1f %% | %.2f |" % (
        n, mean([p["mean_correct"] for p in plain]), mean([p["peer"]["mean_correct"] for p in plain]),
        mean([p["tree"]["mean_correct"] for p in plain]),
        mean([p["acting"]["imitator_vials_per_min"] for p in plain]),
        mean([p["acting"]["expert_vials_per_min"] for p in plain]),
        mean([b["acting"]["imitator_vials_per_min"] for b in back]),
        100 * mean([t["handback_share"] for t in trials]),
        mean([t["items_made_acting"] for t in trials])))
PY
