#!/usr/bin/env bash
# bindings/lua/coil.lua inside a real Minetest server with mod security on:
# the mod coiltest loads it as docs/BINDINGS.md says (loadfile with the FFI
# from request_insecure_environment and the library's path, no COIL_LIBRARY),
# steps a learner from a globalstep and then makes a coil call fail there.
# Passes when the server logged the load and printed the error's sentence.
#
#   bindings/lua/tests/minetest/run.sh LIBRARY [MINETESTSERVER]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
library=$1
server=${2:-$(command -v minetestserver || echo /usr/games/minetestserver)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
game=$work/home/.minetest/games/coiltestgame
mkdir -p "$game/mods" "$work/world"
echo "name = coiltestgame" >"$game/game.conf"
cp -r "$here/coiltest" "$game/mods/"
mkdir -p "$game/mods/coiltest/lib"
cp "$here/../../coil.lua" "$game/mods/coiltest/"
cp -L "$library" "$game/mods/coiltest/lib/libcoil.so.1"
cat >"$work/minetest.conf" <<CONF
secure.enable_security = true
secure.trusted_mods = coiltest
bind_address = 127.0.0.1
port = $((30000 + RANDOM % 20000))
server_announce = false
CONF
printf 'gameid = coiltestgame\nbackend = dummy\nplayer_backend = dummy\nauth_backend = sqlite3\n' \
  >"$work/world/world.mt"
status=0
(cd "$work" && env -u COIL_LIBRARY -u LD_LIBRARY_PATH HOME="$work/home" timeout 60 "$server" \
  --config "$work/minetest.conf" --world "$work/world" --gameid coiltestgame) \
  >"$work/server.log" 2>&1 || status=$?
fail() {
  cat "$work/server.log" >&2
  echo "minetest: FAILED: $*" >&2
  exit 1
}
[[ $status != 124 ]] || fail "the server did not stop within 60 s"
grep -q "coiltest: libcoil [0-9.]* loaded, COIL_LIBRARY nil" "$work/server.log" ||
  fail "the mod did not load the binding"
grep -q "coiltest: 10 steps" "$work/server.log" || fail "the learner did not step"
line=$(grep "Runtime error from mod 'coiltest'" "$work/server.log" | head -n 1)
[[ $line == *"coil_step: timestamp "*" does not increase"* ]] ||
  fail "the callback's error is not the coil sentence: ${line:-none}"
echo "minetest: $("$server" --version 2>&1 | head -n 1): the binding loaded under mod security;" \
  "the error printed: ${line#*ServerError: }"
