#!/bin/sh
# Learning curves (issue 9, docs/ARENA.md "Confidence and handing back"):
# per task, demonstrations of 10 to 120 s (Task 1 demo_seconds, Task 2
# task2_cap -- its demonstration also ends when every enemy is down --,
# Task 3 task3_seconds), per length the mean over the seeds of
#   - the share of the scored states right, for COIL, the peer, the tree and
#     the SVII-A tree on the candidates (the paper's scoring, 30 trials a seed);
#   - acting alone (COIL's imitator, and the expert in the same worlds):
#     Task 1 vials a minute; Task 2 enemies down and friend hits; Task 3
#     vials, enemies down and friend hits in 60 s;
#   - the same with hand-backs (handback_below, default 0.5: the imitator
#     acts and the expert takes over while it hands back), the share of
#     acting ticks handed back, the items made while acting, and COIL's
#     share right scored again after acting (what it learned online).
# Prints one Markdown table per task.
#
#   scripts/arena-curves.sh                          # tasks 1-3, seeds 1-5, 10 20 30 60 90 120 s
#   scripts/arena-curves.sh --tasks 1 --seeds "1 2" --lengths "10 60" --handback 0.7
set -eu

here=$(cd "$(dirname "$0")/.." && pwd)
arena=${ARENA:-$here/build/examples/arena/coil-arena}
tasks="1 2 3"
seeds="1 2 3 4 5"
lengths="10 20 30 60 90 120"
handback=0.5
while [ $# -gt 0 ]; do
  case $1 in
    --arena) arena=$2; shift 2 ;;
    --tasks) tasks=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --lengths) lengths=$2; shift 2 ;;
    --handback) handback=$2; shift 2 ;;
    *) echo "arena-curves.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$arena" ] || { echo "arena-curves.sh: no coil-arena at $arena (build it first)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for task in $tasks; do
  case $task in
    1) length=demo_seconds ;;
    2) length=task2_cap ;;
    3) length=task3_seconds ;;
    *) echo "arena-curves.sh: no task $task (1, 2 or 3)" >&2; exit 2 ;;
  esac
  for len in $lengths; do
    for s in $seeds; do
      "$arena" --task "$task" --trials 10 --seed "$s" --no-progress --world "$length=$len" \
        --json >"$work/plain-$task-$len-$s.json"
      "$arena" --task "$task" --trials 10 --seed "$s" --no-progress --world "$length=$len" \
        --set handback_below="$handback" --json >"$work/back-$task-$len-$s.json"
    done
  done
done
python3 - "$work" "$handback" "$tasks" "$lengths" "$seeds" <<'PY'
import json, sys
work, handback = sys.argv[1], sys.argv[2]
tasks, lengths, seeds = sys.argv[3].split(), sys.argv[4].split(), sys.argv[5].split()
def mean(xs):
    return sum(xs) / len(xs) if xs else 0.0
def load(kind, task, n):
    return [json.load(open("%s/%s-%s-%s-%s.json" % (work, kind, task, n, s)))["task" + task]
            for s in seeds]
def trials(runs):
    return [t for r in runs for t in r["per_trial"]]
def pct(x):
    return "%.1f %%" % x
# Per task: its acting figures, as (column title, per-trial field or None
# for the run's "acting" object, key).
acting = {
    "1": [("vials/min", "acting", "imitator_vials_per_min", "expert_vials_per_min")],
    "2": [("enemies down", "trial", "imitator_enemies_down", "expert_enemies_down"),
          ("friend hits", "trial", "imitator_friend_hits", "expert_friend_hits")],
    "3": [("vials", "trial", "imitator_vials", "expert_vials"),
          ("enemies down", "trial", "imitator_enemies_down", "expert_enemies_down"),
          ("friend hits", "trial", "imitator_friend_hits", "expert_friend_hits")],
}
names = {"1": "Task 1 (vials)", "2": "Task 2 (friends and enemies)", "3": "Task 3 (all three)"}
for task in tasks:
    cols = ["demo (s)", "COIL right", "peer right", "tree right", "cand right"]
    for title, _, _, _ in acting[task]:
        cols += ["%s COIL alone" % title, "%s expert" % title,
                 "%s, hand-backs below %s" % (title, handback)]
    cols += ["ticks handed back", "items made acting", "COIL right after acting"]
    print("\n%s\n" % names[task])
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))
    for n in lengths:
        plain, back = load("plain", task, n), load("back", task, n)
        pt, bt = trials(plain), trials(back)
        # Task 2's demonstration ends early when every enemy is down: the
        # mean length it had.
        demo = n if task != "2" else "%s (%.1f)" % (n, mean([t["demo_seconds"] for t in pt]))
        row = [demo, pct(mean([p["mean_correct"] for p in plain])),
               pct(mean([p["peer"]["mean_correct"] for p in plain])),
               pct(mean([p["tree"]["mean_correct"] for p in plain])),
               pct(mean([p["cand"]["mean_correct"] for p in plain]))]
        for _, where, mine, theirs in acting[task]:
            if where == "acting":
                row += ["%.2f" % mean([p["acting"][mine] for p in plain]),
                        "%.2f" % mean([p["acting"][theirs] for p in plain]),
                        "%.2f" % mean([b["acting"][mine] for b in back])]
            else:
                row += ["%.2f" % mean([t[mine] for t in pt]), "%.2f" % mean([t[theirs] for t in pt]),
                        "%.2f" % mean([t[mine] for t in bt])]
        row += [pct(100 * mean([t["handback_share"] for t in bt])),
                "%.2f" % mean([t["items_made_acting"] for t in bt]),
                pct(mean([t["correct_after_acting"] for t in bt]))]
        print("| " + " | ".join(str(x) for x in row) + " |")
PY
