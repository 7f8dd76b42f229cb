#!/bin/sh
# Runs coil-arena --json over a list of settings and seeds and prints one
# compact table: per setting and seed, Task 1 mean correct and fully
# correct, Task 2 mean correct and Good, and the peer's Task 1 / Task 2
# means; then per setting the mean over the seeds, with the difference from
# its group's reference (the group's first setting).  docs/ARENA.md,
# "Sweeps".
#
#   scripts/arena-sweep.sh                       # distractors 0/2/4/6, sensor_hz 10/4/20, seeds 1-3
#   scripts/arena-sweep.sh --only distractors    # one group
#   scripts/arena-sweep.sh --extra "--set kappa=0" --seeds "1 2 3 4 5"
#   scripts/arena-sweep.sh --setting "roles|event|--distractors 6" \
#                          --setting "roles|segment|--distractors 6 --distractor-role segment"
#
# Options:
#   --arena PATH     the coil-arena binary (default $ARENA, else build/examples/arena/coil-arena)
#   --seeds "S ..."  base seeds (default "1 2 3")
#   --trials N       trials per tactic (default 10: 30 per task, as the paper)
#   --extra "ARGS"   more coil-arena options for every run
#   --setting "GROUP|LABEL|ARGS"  a setting (repeatable; replaces the default list);
#                    the first setting of each group is its reference
#   --only GROUP     keep only that group of the default list (repeatable)
#   --jobs N         runs at a time (default 1)
#   --keep DIR       keep the JSON files in DIR
set -eu

here=$(cd "$(dirname "$0")/.." && pwd)
arena=${ARENA:-$here/build/examples/arena/coil-arena}
seeds="1 2 3"
trials=10
extra=""
settings=""
only=""
jobs=1
keep=""
nl='
'

while [ $# -gt 0 ]; do
  case "$1" in
    --arena) arena=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --trials) trials=$2; shift 2 ;;
    --extra) extra=$2; shift 2 ;;
    --setting) settings="$settings$2$nl"; shift 2 ;;
    --only) only="$only $2"; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --keep) keep=$2; shift 2 ;;
    -h|--help) sed -n '2,26p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "arena-sweep: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

if [ -z "$settings" ]; then
  settings="distractors|0|
distractors|2|--distractors 2
distractors|4|--distractors 4
distractors|6|--distractors 6
sensor_hz|10|
sensor_hz|4|--world sensor_hz=4
sensor_hz|20|--world sensor_hz=20
"
fi
if [ -n "$only" ]; then
  kept=""
  for g in $only; do
    kept="$kept$(printf '%s' "$settings" | grep "^$g|" || true)$nl"
  done
  settings=$kept
fi
if [ ! -x "$arena" ]; then
  echo "arena-sweep: no coil-arena at $arena (build it, or pass --arena PATH)" >&2
  exit 2
fi

if [ -n "$keep" ]; then
  out=$keep
  mkdir -p "$out"
else
  out=$(mktemp -d "${TMPDIR:-/tmp}/arena-sweep.XXXXXX")
  trap 'rm -rf "$out"' EXIT
fi

# One run per distinct (ARGS, seed): settings with the same options (e.g.
# "distractors 0" and "sensor_hz 10") share it.  The file name is a hash
# of the command.
plan="$out/plan.txt"
: > "$plan"
printf '%s' "$settings" | while IFS='|' read -r group label args; do
  [ -n "$group" ] || continue
  for s in $seeds; do
    cmd="--json --no-progress --trials $trials --seed $s $args $extra"
    key=$(printf '%s' "$cmd" | cksum | cut -d' ' -f1)
    printf '%s|%s|%s|%s|%s\n' "$group" "$label" "$s" "$key" "$cmd" >> "$plan"
  done
done

run_one() {  # key, then coil-arena's options
  key=$1
  shift
  [ -s "$out/$key.json" ] && return 0
  # shellcheck disable=SC2068
  if ! "$arena" $@ > "$out/$key.json.tmp" 2> "$out/$key.err"; then
    echo "arena-sweep: coil-arena $* failed:" >&2
    cat "$out/$key.err" >&2
    return 1
  fi
  mv "$out/$key.json.tmp" "$out/$key.json"
}

cut -d'|' -f4,5 "$plan" | sort -u > "$out/runs.txt"
total=$(wc -l < "$out/runs.txt")
echo "arena-sweep: $total runs of $arena ($jobs at a time)" >&2
running=0
while IFS='|' read -r key cmd; do
  # shellcheck disable=SC2086
  run_one "$key" $cmd &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait
    running=0
  fi
done < "$out/runs.txt"
wait
for key in $(cut -d'|' -f1 "$out/runs.txt"); do
  [ -s "$out/$key.json" ] || { echo "arena-sweep: a run failed" >&2; exit 1; }
done

python3 - "$out" "$plan" "$(cd "$here" && git rev-parse --short HEAD 2>/dev/null || echo '?')" <<'EOF'
import json, sys

out, plan, rev = sys.argv[1], sys.argv[2], sys.argv[3]
rows = []
for line in open(plan):
    group, label, seed, key, cmd = line.rstrip("\n").split("|", 4)
    j = json.load(open(f"{out}/{key}.json"))
    t1, t2 = j.get("task1", {}), j.get("task2", {})
    rows.append({
        "group": group, "label": label, "seed": seed,
        "t1": t1.get("mean_correct"), "t1full": t1.get("fully_correct"),
        "t2": t2.get("mean_correct"), "t2good": t2.get("good"),
        "p1": t1.get("peer", {}).get("mean_correct"), "p2": t2.get("peer", {}).get("mean_correct"),
        "trials1": t1.get("trials"), "trials2": t2.get("trials"),
    })

cols = [("t1", "T1 mean"), ("t1full", "T1 full"), ("t2", "T2 mean"), ("t2good", "T2 Good"),
        ("p1", "peer T1"), ("p2", "peer T2")]

def fmt(v):
    if v is None:
        return "-"
    s = f"{v:.2f}".rstrip("0").rstrip(".")
    return "0" if s == "-0" else s

def signed(v):
    return "-" if v is None else ("+" if v > 0 else "") + fmt(v)

def mean(vals):
    vals = [v for v in vals if v is not None]
    return sum(vals) / len(vals) if vals else None

print(f"coil-arena sweep at {rev}; Task 1 / Task 2 means in %, fully correct and Good out of "
      f"the trials per task")
head = f"{'setting':<22} {'seed':>5}" + "".join(f" {c[1]:>8}" for c in cols)
print(head)
print("-" * len(head))
groups = []
for r in rows:
    if r["group"] not in groups:
        groups.append(r["group"])
for g in groups:
    labels = []
    for r in rows:
        if r["group"] == g and r["label"] not in labels:
            labels.append(r["label"])
    ref = None
    for lab in labels:
        mine = [r for r in rows if r["group"] == g and r["label"] == lab]
        name = f"{g} {lab}"
        for r in mine:
            print(f"{name:<22} {r['seed']:>5}" + "".join(f" {fmt(r[c[0]]):>8}" for c in cols))
        m = {c[0]: mean([r[c[0]] for r in mine]) for c in cols}
        seeds = ",".join(r["seed"] for r in mine)
        line = f"{name:<22} {'mean':>5}" + "".join(f" {fmt(m[c[0]]):>8}" for c in cols)
        if ref is None:
            ref = m
            line += "   (reference)"
        else:
            d = lambda k: (m[k] - ref[k]) if m[k] is not None and ref[k] is not None else None
            line += (f"   vs reference: T1 {signed(d('t1'))}, T2 {signed(d('t2'))}, "
                     f"T2 Good {signed(d('t2good'))}")
        print(line + f"  [seeds {seeds}]")
    print()
EOF
