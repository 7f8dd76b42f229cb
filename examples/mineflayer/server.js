// The flying-squid server of examples/mineflayer and its referee, run by
// run.js as a child process (node's IPC channel): 127.0.0.1, offline mode,
// Minecraft 1.19.4, a free port the OS picks, a superflat world with three
// walled arenas, nothing saved to disk.
//
// The referee is the only code that reads the server's state: it puts the
// targets into the floor, scores a player that reaches one in its own arena
// (its feet within PICKUP of the target's centre), removes the target and
// puts it back RESPAWN s later, and teleports players when run.js asks.  The
// bots (run.js) see only what a Minecraft client sees.
//
// Messages from run.js: {id, op: 'teleport', name, x, y, z} |
// {id, op: 'reset', arena} (all four targets back, scores of that arena 0) |
// {id, op: 'score', name, arena} (score name in arena; arena -1: nowhere) |
// {id, op: 'counts'} | {id, op: 'stop'}.  Each is answered {id, ...}.
// Sent first: {op: 'ready', port, version}.
'use strict';

const { Vec3 } = require('vec3');
const mcServer = require('flying-squid');
const defaults = require('flying-squid/config/default-settings.json');
const A = require('./arena');

const VERSION = '1.19.4';

const serv = mcServer.createMCServer({
  ...defaults,
  host: '127.0.0.1',
  port: 0, // the OS picks a free one; sent to run.js
  'online-mode': false,
  version: VERSION,
  logging: false,
  worldFolder: undefined, // nothing on disk
  generation: { name: 'superflat', options: { seed: 1 } },
  'view-distance': 3,
  gameMode: 1, // creative: no damage, no hunger
  'max-entities': 10, // the players count
  'everybody-op': false,
  'player-list-text': { header: { text: 'libcoil' }, footer: { text: 'examples/mineflayer' } },
});

let blocks = null; // state ids
const scoring = new Map(); // player name -> arena it scores in
const counts = new Map(); // player name -> targets reached
const targets = []; // {arena, x, z, cx, cz, present, back_at}

const now = () => performance.now() / 1000;

// flying-squid 1.12.0 sends a joining player's tab-list entry to everyone
// else (serv._sendPlayerList writes with _writeOthers) but never tells the
// joining player who is online already; mineflayer then ignores the
// named_entity_spawn of those players (unknown uuid), so a bot that joins
// second never sees the first one.  serv._sendPlayerList is redefined for
// every joining player just before 'newPlayer', so wrap it there: the
// joiner also gets the whole list, before the server spawns the others for
// it (player.updateAndSpawn comes after).
serv.on('newPlayer', () => {
  const original = serv._sendPlayerList;
  serv._sendPlayerList = (toPlayer) => {
    original(toPlayer);
    toPlayer._client.write('player_info', {
      action: { add_player: true },
      data: serv.players.map((p) => ({
        uuid: p.uuid, player: { name: p.username, properties: p.profileProperties }, gamemode: p.gameMode, latency: 0,
      })),
    });
  };
});

async function setBlock(x, y, z, state) {
  await serv.setBlock(serv.overworld, new Vec3(x, y, z), state);
}

async function build() {
  const b = serv.registry.blocksByName;
  blocks = { air: 0, floor: b.grass_block.defaultState, wall: b.stone.defaultState, target: b.gold_block.defaultState };
  for (let a = 0; a < A.ARENAS; a++) {
    const { x0, z0 } = A.origin(a);
    for (let y = A.STAND_Y; y < A.STAND_Y + A.WALL_HEIGHT; y++) {
      for (let x = x0 - 1; x <= x0 + A.W; x++) {
        await setBlock(x, y, z0 - 1, blocks.wall);
        await setBlock(x, y, z0 + A.H, blocks.wall);
      }
      for (let z = z0; z < z0 + A.H; z++) {
        await setBlock(x0 - 1, y, z, blocks.wall);
        await setBlock(x0 + A.W, y, z, blocks.wall);
      }
    }
    for (const t of A.targetBlocks(a)) targets.push({ arena: a, ...t, present: false, back_at: 0 });
  }
  for (let a = 0; a < A.ARENAS; a++) await reset(a);
  // Every player spawns at the gallery (flying-squid's own spawn points are random).
  serv.getSpawnPoint = async () => new Vec3(A.GALLERY.x, A.STAND_Y, A.GALLERY.z);
}

async function place(t, present) {
  t.present = present;
  await setBlock(t.x, A.FLOOR_Y, t.z, present ? blocks.target : blocks.floor);
}

async function reset(arena) {
  for (const t of targets) if (t.arena === arena) await place(t, true);
  for (const [name, a] of scoring) if (a === arena) counts.set(name, 0);
}

// 20 Hz, the server's tick: reach and respawn.
function referee() {
  const t0 = now();
  for (const t of targets) {
    if (!t.present && t.back_at > 0 && t0 >= t.back_at) {
      t.back_at = 0;
      place(t, true);
    }
  }
  for (const p of serv.players) {
    const arena = scoring.get(p.username);
    if (arena === undefined || arena < 0) continue;
    for (const t of targets) {
      if (t.arena !== arena || !t.present) continue;
      const dx = p.position.x - t.cx;
      const dz = p.position.z - t.cz;
      if (dx * dx + dz * dz <= A.PICKUP * A.PICKUP) {
        t.back_at = t0 + A.RESPAWN;
        place(t, false);
        counts.set(p.username, (counts.get(p.username) || 0) + 1);
      }
    }
  }
}

async function handle(m) {
  switch (m.op) {
    case 'teleport': {
      const p = serv.players.find((q) => q.username === m.name);
      if (!p) throw new Error(`no player ${m.name}`);
      await p.teleport(new Vec3(m.x, m.y, m.z));
      // flying-squid sends chunks only as a player walks (more than 16
      // blocks from where it last sent them); a teleport far away must ask.
      await p.worldSendRestOfChunks();
      return {};
    }
    case 'reset':
      await reset(m.arena);
      return {};
    case 'score':
      scoring.set(m.name, m.arena);
      counts.set(m.name, 0);
      return {};
    case 'counts':
      return { counts: Object.fromEntries(counts) };
    case 'stop':
      setTimeout(() => process.exit(0), 50);
      return {};
    default:
      throw new Error(`unknown op ${m.op}`);
  }
}

process.on('message', (m) => {
  handle(m).then((r) => process.send({ id: m.id, ...r }), (e) => process.send({ id: m.id, error: String(e && e.stack) }));
});
process.on('disconnect', () => process.exit(0)); // run.js is gone

serv.on('error', (e) => { console.error('server:', e); process.exit(1); });
serv.waitForReady(10000).then(async () => {
  await build();
  setInterval(referee, 50);
  process.send({ op: 'ready', port: serv.listeningPort, version: VERSION });
}, (e) => { console.error('server: not ready:', e); process.exit(1); });
