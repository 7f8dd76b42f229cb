#!/usr/bin/env bash
# Tests of the coil command (ctest: tool_coil).
#   run_tool_tests.sh COIL MAKE_FIXTURES WORKDIR
set -uo pipefail
coil=$1 fixtures=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
"$fixtures" . || { echo "FAIL: make_fixtures"; exit 1; }

failures=0
pass() { echo "ok: $*"; }
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
# expect CODE "description" command...: runs it (stdout to out.txt, stderr to
# err.txt) and checks its exit code.
expect() {
  local want=$1 what=$2
  shift 2
  "$@" >out.txt 2>err.txt
  local got=$?
  if [[ $got == "$want" ]]; then pass "$what (exit $got)"; else
    fail "$what: exit $got, want $want"
    sed 's/^/    stderr: /' err.txt | head -5
  fi
}
# has FILE TEXT "description": FILE contains TEXT (a fixed string).
has() {
  if grep -qF -- "$2" "$1"; then pass "$3"; else
    fail "$3: $1 lacks '$2'"
    sed 's/^/    /' "$1" | head -20
  fi
}
# lacks FILE TEXT "description": FILE does not contain TEXT.
lacks() {
  if grep -qF -- "$2" "$1"; then
    fail "$3: $1 has '$2'"
    grep -F -- "$2" "$1" | head -5 | sed 's/^/    /'
  else pass "$3"; fi
}
# The JSON output without its "model" field (which names the file).
policy_json() { "$coil" policy --json "$1" | sed 's/"model":"[^"]*",//'; }

# ---------------------------------------------------------------- help
expect 0 "coil --help" "$coil" --help
has out.txt "Exit codes:" "--help lists the exit codes"
has out.txt "4  a file is not a model" "--help says what exit code 4 means"
expect 2 "an unknown subcommand" "$coil" frobnicate
expect 2 "policy without MODEL" "$coil" policy

# ---------------------------------------------------------------- policy
# The fixture's expert turns toward an item to the side, walks onto one
# ahead, and searches clockwise when none is in view: the learned policy.
expect 0 "policy one.coil" "$coil" policy one.coil
has out.txt "bearing  ->  rotation  motion  outcome  item  I     confidence  runner-up" "the policy table's header"
expect 0 "policy --json one.coil" "$coil" policy --json one.coil
for row in '"state":{"bearing":-1},"actions":{"rotation":-1,"motion":0},"outcome":"matched"' \
  '"state":{"bearing":0},"actions":{"rotation":0,"motion":1},"outcome":"matched"' \
  '"state":{"bearing":1},"actions":{"rotation":1,"motion":0},"outcome":"matched"' \
  '"state":{"bearing":100},"actions":{"rotation":1,"motion":0},"outcome":"matched"'; do
  has out.txt "$row" "policy --json: $row"
done
lacks err.txt "[" "no progress bar or message on stderr"
expect 0 "policy two.coil (a named channel)" "$coil" policy two.coil
has out.txt "0        enemy        ->  0         1       matched" "two.coil: ahead and an enemy: walk"
[[ $(grep -c -- '->' out.txt) == 13 ]] && pass "two.coil: a header and 4 x 3 states" || fail "two.coil: not a header and 12 rows"
expect 0 "policy empty.coil" "$coil" policy --json empty.coil
has out.txt '"outcome":"no_match","item":0' "a model that learned nothing matches nothing"

# ---------------------------------------------------------------- items
expect 0 "items --json one.coil" "$coil" items --json one.coil
n=$(grep -o '"id":' out.txt | wc -l)
expect 0 "items one.coil" "$coil" items one.coil
[[ $(($(wc -l <out.txt) - 2)) == "$n" ]] && pass "items: one line per item ($n)" ||
  fail "items: $(wc -l <out.txt) lines for $n items"
has out.txt "id  kind  P-span" "the items table's header"
expect 0 "items empty.coil" "$coil" items empty.coil
has out.txt "no items: the model learned nothing" "items of an empty model"

# ---------------------------------------------------------------- explain
expect 0 "explain one.coil bearing=1" "$coil" explain one.coil bearing=1
has out.txt "decision: rotation=1 motion=0 (matched: item" "explain: the decision"
has out.txt "<- decided" "explain marks the item that decided"
has out.txt "conflict rule narrowest" "explain names the conflict rule"
# The tool's reconstruction of the matching agrees with coil_query in every state.
for b in -1 0 1 100; do
  "$coil" explain one.coil "bearing=$b" >>explain-all.txt 2>&1 || fail "explain bearing=$b"
  for a in none friend enemy; do
    "$coil" explain two.coil "bearing=$b,affiliation=$a" >>explain-all.txt 2>&1 ||
      fail "explain bearing=$b,affiliation=$a"
  done
done
lacks explain-all.txt "note: this explanation ranks" "explain agrees with the library in all 16 states"
# Withheld actions: with the line blocked, the firing items are left out
# and said to be; the reconstruction still agrees in every state.
expect 0 "explain blocked.coil target=1,blocked=1" "$coil" explain blocked.coil target=1,blocked=1
has out.txt "decision: rotation=0 fire=0" "explain: a blocked target is not fired at"
has out.txt "the SVII-A tree on MTM's candidates decided, leaf" "explain: the tree decided there, and says so"
has out.txt "the tree's leaf is held to the same" "explain: the tree's withheld labels stay at rest"
has out.txt "left out (the expert withholds their action in this state): items" \
  "explain lists the items whose action is withheld"
for t in 0 1; do
  for k in 0 1; do
    "$coil" explain blocked.coil "target=$t,blocked=$k" >>explain-blocked.txt 2>&1 ||
      fail "explain target=$t,blocked=$k"
  done
done
lacks explain-blocked.txt "note: this explanation ranks" "explain agrees with the library in all 4 blocked states"
expect 0 "explain blocked.coil target=1,blocked=0" "$coil" explain blocked.coil target=1,blocked=0
has out.txt "fire=1 (matched" "explain: a clear target is fired at"
expect 0 "explain by label name" "$coil" explain two.coil bearing=0,affiliation=enemy
cp out.txt by-name.txt
expect 0 "explain by label value" "$coil" explain two.coil affiliation=2,bearing=0
cmp -s out.txt by-name.txt && pass "a label by name or by value is the same state" ||
  fail "affiliation=enemy and affiliation=2 differ"
expect 0 "explain empty.coil" "$coil" explain empty.coil bearing=0,affiliation=none
has out.txt "no item matched" "explain with nothing learned"

expect 2 "STATE: an unknown channel" "$coil" explain one.coil range=1
has err.txt "coil: STATE 'range=1': the model has no channel 'range' (its perception channels: bearing)" \
  "the unknown channel's sentence"
expect 2 "STATE: an action channel" "$coil" explain one.coil rotation=1,bearing=0
has err.txt "'rotation' is an action channel" "the action channel's sentence"
expect 2 "STATE: not a label" "$coil" explain two.coil bearing=0,affiliation=purple
has err.txt "'purple' is not a label of affiliation (none (0), friend (1), enemy (2))" \
  "the bad label's sentence lists the labels"
expect 2 "STATE: a channel missing" "$coil" explain two.coil bearing=0
has err.txt "missing: affiliation" "the missing channel's sentence"
expect 2 "STATE: a channel twice" "$coil" explain one.coil bearing=0,bearing=1
has err.txt "'bearing' is given twice" "the repeated channel's sentence"
expect 2 "STATE: not NAME=LABEL" "$coil" explain one.coil bearing
has err.txt "'bearing' is not CHANNEL=LABEL" "the malformed state's sentence"

# ---------------------------------------------------------------- bad model files
expect 3 "a model that does not exist" "$coil" policy nope.coil
has err.txt "coil: nope.coil: " "the missing file is named first"
printf 'hello, world\n' >garbage.coil
expect 4 "a file that is not a model" "$coil" items garbage.coil
has err.txt "coil: garbage.coil: " "the bad file is named first"
has err.txt "not a libcoil model file" "the library's sentence for a non-model"
head -c 100 one.coil >truncated.coil
expect 4 "a truncated model" "$coil" policy truncated.coil
has err.txt "truncated" "the library's sentence for a truncated model"
cp one.coil flipped.coil
printf '\x55' | dd of=flipped.coil bs=1 seek=400 conv=notrunc status=none
expect 4 "a corrupted model" "$coil" explain flipped.coil bearing=0
has err.txt "corrupted" "the library's sentence for a corrupted model"
expect 4 "a recording given as a model" "$coil" policy one.demo

# ---------------------------------------------------------------- --set
expect 0 "settings" "$coil" settings
has out.txt "conflict_rule=narrowest" "settings: the default conflict rule"
expect 0 "settings --set" "$coil" settings --set conflict_rule=highest_mi --set stm_capacity=5 \
  --set seed=18446744073709551615 --set kappa=3
has out.txt "conflict_rule=highest_mi" "--set takes an enumeration's name"
has out.txt "stm_capacity=5" "--set takes a count"
has out.txt "seed=18446744073709551615" "--set keeps every bit of a u64"
has out.txt "kappa=3" "--set takes an experimental knob"
expect 2 "--set an unknown name" "$coil" learn one.demo -o x.coil --set stm_capacty=5
has err.txt "coil: --set stm_capacty=5: no setting 'stm_capacty' (the names: stm_capacity" \
  "the unknown name's sentence lists the names"
[[ -e x.coil ]] && fail "a refused --set wrote a model" || pass "a refused --set writes nothing"
expect 2 "--set a bad count" "$coil" replay one.demo --set stm_capacity=-1
has err.txt "--set stm_capacity=-1: not a count" "the bad count's sentence"
expect 2 "--set a bad name for an enumeration" "$coil" settings --set conflict_rule=loudest
has err.txt "not an integer or one of highest_mi, most_specific, narrowest" "the enumeration's names"
expect 2 "--set without =" "$coil" settings --set conflict_rule
has err.txt "give it as NAME=VALUE" "the malformed --set's sentence"
expect 2 "--set a callback" "$coil" settings --set log=1
has err.txt "a command line cannot set" "callbacks cannot be set"
expect 2 "--set a value the library refuses" "$coil" learn one.demo -o x.coil --set stm_capacity=0
has err.txt "coil: one.demo: the learner refuses the configuration: " "the library's refusal"
has err.txt "stm_capacity" "the refusal names the field"

# ---------------------------------------------------------------- learn and replay
expect 0 "learn one.demo" "$coil" learn one.demo -o learned.coil
has out.txt "learned 600 ticks from one.demo:" "learn says what it learned"
[[ ! -s err.txt ]] && pass "no progress bar when stderr is not a terminal" || fail "learn wrote on stderr"
if diff <(policy_json one.coil) <(policy_json learned.coil) >/dev/null; then
  pass "the model learned from the recording has the recording instance's policy"
else fail "learn: another policy than the recording instance's"; fi
diff <("$coil" items one.coil) <("$coil" items learned.coil) >/dev/null &&
  pass "... and its items" || fail "learn: other items than the recording instance's"
expect 0 "learn two.demo" "$coil" learn two.demo -o learned2.coil
diff <(policy_json two.coil) <(policy_json learned2.coil) >/dev/null &&
  pass "two.demo: the same policy" || fail "two.demo: another policy"
expect 0 "learn --set" "$coil" learn one.demo -o set.coil --set conflict_rule=highest_mi
"$coil" explain set.coil bearing=0 >out.txt 2>&1
has out.txt "conflict rule highest_mi" "--set reaches the learned model"
expect 0 "replay one.demo" "$coil" replay one.demo
has out.txt "overall  600" "replay: the overall line counts every tick"
has out.txt "rotation=-1 motion=0 (matched, item" "replay: the imitator's decision per state"
expect 0 "replay --json one.demo" "$coil" replay --json one.demo
has out.txt '"agreement":{"ticks":600,' "replay --json"

expect 3 "a recording that does not exist" "$coil" learn nope.demo -o x.coil
has err.txt "coil: nope.demo: " "the missing recording is named first"
printf 'hello, world\n' >garbage.demo
expect 4 "a file that is not a recording" "$coil" replay garbage.demo
has err.txt "coil: garbage.demo: " "the bad recording is named first"
head -c 700 one.demo >truncated.demo
expect 4 "a truncated recording" "$coil" learn truncated.demo -o x.coil
has err.txt "coil: truncated.demo: " "the truncated recording is named first"
[[ -e x.coil ]] && fail "a bad recording wrote a model" || pass "a bad recording writes nothing"
expect 3 "learn into a directory that does not exist" "$coil" learn one.demo -o no/such/dir.coil
has err.txt "coil: no/such/dir.coil: " "the unwritable model is named first"

# ---------------------------------------------------------------- report
expect 0 "report two.coil two.demo" "$coil" report two.coil two.demo -o two.html
has two.html '<script id="coil-data" type="application/json">{"model":"two.coil"' "the data is embedded"
has two.html '"timeline":{"ticks":1200,' "the timeline is embedded"
has two.html '"a_events":[{' "the A-events are embedded"
lacks two.html 'src=' "the page loads nothing (no src=)"
lacks two.html 'href=' "the page links nothing (no href=)"
lacks two.html '@DATA@' "every marker is replaced"
expect 0 "report without a recording" "$coil" report one.coil -o one.html
has one.html '"timeline":null' "no recording, no timeline"
expect 2 "report with another schema's recording" "$coil" report two.coil one.demo -o x.html
has err.txt "coil: one.demo: its channels (rotation, motion, bearing) are not the model's" \
  "the schema mismatch's sentence"
expect 3 "report into a directory that does not exist" "$coil" report one.coil -o no/such/x.html
has err.txt "coil: no/such/x.html: cannot be written" "the unwritable report is named first"

if [[ $failures == 0 ]]; then
  echo "all coil tool tests passed"
else
  echo "$failures coil tool test(s) FAILED"
  exit 1
fi
