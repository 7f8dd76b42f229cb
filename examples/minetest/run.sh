#!/usr/bin/env bash
# Runs the coilarena game (examples/minetest/game) in a headless Minetest
# server on 127.0.0.1 with mod security on: the expert plays Task 1, the
# imitator watches for DEMO seconds, then the expert, the imitator alone and
# a random-action bot play ACT seconds each in their own copy of the arena.
# Prints the result file the mod writes (see README.md), and copies it to
# RESULT when given.
#
#   examples/minetest/run.sh LIBRARY [RESULT]
#   env: MINETESTSERVER (default: minetestserver on PATH, else
#        /usr/games/minetestserver), COILARENA_DEMO_SECONDS (60),
#        COILARENA_ACT_SECONDS (60), COILARENA_SEED (1),
#        COILARENA_TIMEOUT (wall seconds, default DEMO + ACT + 60),
#        COILARENA_LOG (a file to copy the server's log to),
#        COILARENA_SEARCH (mix: the expert searches clockwise or
#        anticlockwise, a coin per search, the default; cw: clockwise),
#        COILARENA_NO_MATCH_POLICY (none, hold or random: the default),
#        COILARENA_NO_MATCH_RESTART (seconds of rest from no item before the
#        mod draws an action itself; 0 = never; default 1)
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
library=${1:?usage: run.sh LIBRARY [RESULT]}
library=$(cd "$(dirname "$library")" && pwd)/$(basename "$library")
out=${2:-}
server=${MINETESTSERVER:-$(command -v minetestserver || echo /usr/games/minetestserver)}
demo=${COILARENA_DEMO_SECONDS:-60}
act=${COILARENA_ACT_SECONDS:-60}
seed=${COILARENA_SEED:-1}
limit=${COILARENA_TIMEOUT:-$((${demo%.*} + ${act%.*} + 60))}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

game=$work/home/.minetest/games/coilarena
mkdir -p "$game" "$work/world"
cp -r "$here/game/." "$game/"
mod=$game/mods/coilarena
mkdir -p "$mod/lib"
cp "$here/../../bindings/lua/coil.lua" "$mod/"
cp -L "$library" "$mod/lib/libcoil.so.1"
cat >"$work/minetest.conf" <<CONF
secure.enable_security = true
secure.trusted_mods = coilarena
bind_address = 127.0.0.1
port = $((30000 + RANDOM % 20000))
server_announce = false
mg_name = singlenode
dedicated_server_step = 0.02
max_forceloaded_blocks = 16
coilarena.demo_seconds = $demo
coilarena.act_seconds = $act
coilarena.seed = $seed
coilarena.search = ${COILARENA_SEARCH:-mix}
coilarena.no_match_policy = ${COILARENA_NO_MATCH_POLICY:-random}
coilarena.no_match_restart = ${COILARENA_NO_MATCH_RESTART:-1}
coilarena.result = $work/result.txt
CONF
printf 'gameid = coilarena\nbackend = dummy\nplayer_backend = dummy\nauth_backend = sqlite3\n' \
  >"$work/world/world.mt"

status=0
start=$(date +%s)
(cd "$work" && env -u COIL_LIBRARY -u LD_LIBRARY_PATH HOME="$work/home" timeout "$limit" "$server" \
  --config "$work/minetest.conf" --world "$work/world" --gameid coilarena) \
  >"$work/server.log" 2>&1 || status=$?
wall=$(($(date +%s) - start))
[[ -z ${COILARENA_LOG:-} ]] || cp "$work/server.log" "$COILARENA_LOG"
if [[ $status != 0 || ! -s $work/result.txt ]]; then
  tail -n 60 "$work/server.log" >&2
  [[ $status == 124 ]] && echo "minetest: the server did not stop within $limit s" >&2
  echo "minetest: FAILED: the server exited with status $status and ${work}/result.txt is" \
    "$([[ -s $work/result.txt ]] && echo there || echo missing)" >&2
  exit 1
fi
echo "wall_seconds $wall" >>"$work/result.txt"
cat "$work/result.txt"
[[ -z $out ]] || cp "$work/result.txt" "$out"
