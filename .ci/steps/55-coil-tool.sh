#!/usr/bin/env bash
# The coil command (tools/coil, docs/TOOL.md) end to end, installed: the
# README's round trip runs as written (the arena records one Task 1 trial
# with --record, `coil learn`, `coil policy`, `coil report`) and must print
# the README's block; `coil policy --json` must give the policy the arena
# itself reports for that trial (its JSON's per_trial[0].learned, the
# paper's four perceptual classes); `coil replay` runs on it; the
# report, which headless Chromium renders with no console message at all (the
# page writes none when it succeeds) and with its "rendered" sentinel in the
# DOM.  Artefacts in $COIL_CI_DIR/coil-tool: the recording, the model, the
# page and its screenshot (report.png), and Chromium's logs.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.bash"
command -v chromium >/dev/null || "$COIL_ROOT/scripts/setup-debian.sh" chromium
command -v python3 >/dev/null || "$COIL_ROOT/scripts/setup-debian.sh" python3

prefix=$(coil_install_prefix)
coil=$prefix/bin/coil
[[ -x $coil ]] || die "cmake --install put no bin/coil in $prefix (COIL_BUILD_TOOLS needs CLI11: libcli11-dev)"
build=$(coil_default_build)
arena=$build/examples/arena/coil-arena
[[ -x $arena ]] || die "no $arena in the default build"
work=$COIL_CI_DIR/coil-tool
rm -rf "$work"
mkdir -p "$work"
cd "$work"

# ------------------------------------------------------------ the README's round trip
# Its commands, with the build's arena and the installed coil for the paths.
readme=$COIL_ROOT/README.md
block() { # the fenced block after the line holding $1
  awk -v m="$1" 'index($0, m) { f = 1; next } f && /^```/ { if (g) exit; g = 1; next } g { print }' "$readme"
}
commands=$(block "<!-- the round trip: .ci/steps/55-coil-tool.sh")
printed=$(block "<!-- printed by coil learn and coil policy above -->")
[[ -n $commands && -n $printed ]] || die "README.md lacks the round trip's blocks"
commands=${commands//build\/examples\/arena\/coil-arena/\"\$arena\"}
commands=${commands//build\/tools\/coil\/coil/\"\$coil\"}
(set -e; eval "$commands") >readme.out 2>readme.err ||
  { cat readme.err >&2; die "the README's round trip failed"; }
diff -u --label "README.md (the round trip's output)" --label "printed" <(printf '%s\n' "$printed") \
  readme.out || die "the README's round trip printed other lines than the README shows (- README, + printed)"
say "the README's round trip prints what the README shows"
[[ -s report.html ]] || die "the round trip wrote no report.html"

# The same trial again, with the arena's JSON account of what it learned.
"$arena" --task 1 --trials 1 --tactic cw --seed 1 --no-progress --record again.demo \
  --json-out arena.json >arena.txt 2>arena.err || { cat arena.err >&2; die "coil-arena --json-out"; }
cmp -s trial.demo again.demo || die "coil-arena recorded another demonstration the second time"
"$coil" policy --json trial.coil >policy.json || die "coil policy --json"
"$coil" items trial.coil >items.txt
"$coil" replay trial.demo >replay.txt || die "coil replay"

# The arena's Task 1 scoring classes each decision as the paper does
# (examples/arena/scoring.cpp classify1): turn ACW, turn CW, move, other.
python3 - arena.json policy.json <<'PY' || die "coil learn did not reproduce the arena's policy"
import json, sys
arena = json.load(open(sys.argv[1]))["task1"]["per_trial"][0]["learned"]
policy = json.load(open(sys.argv[2]))
def classify(row):
    if row["outcome"] not in ("matched", "random", "held"):
        return "other"
    a = row["actions"]
    rot, mot = a["rotation"], a["motion"]
    if mot == 0 and rot == -1: return "turn ACW"
    if mot == 0 and rot == 1: return "turn CW"
    if rot == 0 and mot == 1: return "move"
    return "other"
ours = []
for bearing in (-1, 0, 1, 100):  # the paper's Table I columns
    rows = [r for r in policy["rows"] if r["state"]["bearing"] == bearing]
    if len(rows) != 1:
        sys.exit("55-coil-tool: %d policy rows for bearing %s (the arena's Task 1 has bearing alone)"
                 % (len(rows), bearing))
    ours.append(classify(rows[0]))
print("55-coil-tool: the arena learned %s; coil learn on its recording: %s" % (arena, ours))
sys.exit(0 if ours == arena else 1)
PY

# ------------------------------------------------------------ the report, rendered
chromium_run() {
  local profile
  profile=$(mktemp -d)
  timeout 90 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$profile" --enable-logging=stderr --v=0 --window-size=1280,2000 "$@" \
    "file://$work/report.html"
  local status=$?
  rm -rf "$profile"
  return $status
}
chromium_run --screenshot="$work/report.png" >chromium-screenshot.out 2>chromium-screenshot.log ||
  { tail -n 20 chromium-screenshot.log >&2; die "chromium --screenshot"; }
chromium_run --dump-dom >report.dom 2>chromium-dom.log ||
  { tail -n 20 chromium-dom.log >&2; die "chromium --dump-dom"; }
# Chromium logs every console message of the page as INFO:CONSOLE, whatever its level.
if grep -h ':CONSOLE' chromium-screenshot.log chromium-dom.log >console.txt; then
  cat console.txt >&2
  die "the report wrote on the console (above): it must render without a message"
fi
grep -q '\[rendered\]</title>' report.dom || die "the report's title lacks [rendered] (report.dom)"
grep -q 'id="coil-rendered"' report.dom || die "the report has no #coil-rendered sentinel"
[[ -s report.png ]] || die "chromium wrote no screenshot"
say "the report renders in headless Chromium with no console message; screenshot $work/report.png"
