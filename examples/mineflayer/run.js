// examples/mineflayer: the paper's Task 1 in Minecraft.  A scripted expert
// bot plays it on a local flying-squid server; an imitator bot watches it
// and learns with libcoil (the Node binding, bindings/node) in observe mode;
// then the expert, the imitator acting alone from libcoil's decisions and a
// random-action bot play at once, each in its own arena, and the referee
// (server.js) counts the targets each one reaches.
//
//   node examples/mineflayer/run.js LIBRARY [RESULT]
//   env: COILMF_DEMO_SECONDS (60), COILMF_ACT_SECONDS (60), COILMF_SEED (1),
//        COILMF_SEARCH (mix | cw), COILMF_NO_MATCH_POLICY (random | hold | none),
//        COILMF_NO_MATCH_RESTART (seconds of rest from no item before the
//        imitator draws an action itself; 0 = never; default 1),
//        COILMF_TIMEOUT (wall seconds before it gives up; DEMO + ACT + 60),
//        COILMF_SERVER_LOG (a file for the server's output)
//
// Prints the result (README.md says what each line means) and writes it to
// RESULT when given.  Exits 1 on any failure, and on the timeout.
'use strict';

const path = require('node:path');
const fs = require('node:fs');
const { fork } = require('node:child_process');

const here = __dirname;
let coil;
try {
  coil = require(path.join(here, '..', '..', 'bindings', 'node'));
} catch (e) {
  fail(`cannot load bindings/node (run \`npm ci\` in bindings/node first): ${e.message}`);
}
const mineflayer = require('mineflayer');
const { Vec3 } = require('vec3');
const A = require('./arena');
const { Expert, seeded } = require('./expert');

const library = process.argv[2];
const resultPath = process.argv[3];
if (!library) fail('usage: node run.js LIBRARY [RESULT]');
const env = (name, fallback) => (process.env[name] === undefined || process.env[name] === '' ? fallback : process.env[name]);
const DEMO_SECONDS = Number(env('COILMF_DEMO_SECONDS', 60));
const ACT_SECONDS = Number(env('COILMF_ACT_SECONDS', 60));
const SEED = Number(env('COILMF_SEED', 1));
const SEARCH = env('COILMF_SEARCH', 'mix');
const NO_MATCH_POLICY = env('COILMF_NO_MATCH_POLICY', 'random');
const NO_MATCH_RESTART = Number(env('COILMF_NO_MATCH_RESTART', 1));
const TIMEOUT = Number(env('COILMF_TIMEOUT', DEMO_SECONDS + ACT_SECONDS + 60));
if (SEARCH !== 'mix' && SEARCH !== 'cw') fail('COILMF_SEARCH: mix or cw');

const RAD = Math.PI / 180;
const TURN_RATE = 120 * RAD; // rad/s; every bot turns this fast at most
const CONE = { halfAngle: 45 * RAD, aheadHalfAngle: 10 * RAD };
const SENSOR_PERIOD = 0.1; // s: the learner's tick (10 Hz)
const PHYSICS_DT = 0.05; // s: mineflayer's physics tick
// The imitator's feature extraction (docs/ARENA.md's Task 1).  The turn's
// dead band is wider than examples/minetest's 10 deg/s: the server sends a
// yaw in 1/256 turns, so a standing expert can seem to turn by 1.4 deg.
const TURN_DEAD_BAND = 20 * RAD;
const MOTION_DEAD_BAND = 0.5;
const FORWARD_HALF_ANGLE = 45 * RAD;

function fail(message) {
  console.error(`mineflayer: FAILED: ${message}`);
  process.exit(1);
}
const log = (message) => console.error(`mineflayer: ${message}`);
const sleep = (s) => new Promise((resolve) => setTimeout(resolve, s * 1000));
const clock0 = performance.now();
const now = () => (performance.now() - clock0) / 1000;

setTimeout(() => fail(`not done within ${TIMEOUT} s (COILMF_TIMEOUT)`), TIMEOUT * 1000).unref();

// ------------------------------------------------------------------
// The server (server.js, a child process) and its referee.
// ------------------------------------------------------------------
const serverLog = env('COILMF_SERVER_LOG', null);
const server = fork(path.join(here, 'server.js'), [], { stdio: ['ignore', 'pipe', 'pipe', 'ipc'] });
const serverOut = [];
for (const stream of [server.stdout, server.stderr]) stream.on('data', (chunk) => serverOut.push(chunk));
let serverReady;
const ready = new Promise((resolve) => { serverReady = resolve; });
const pending = new Map();
let nextId = 1;
server.on('message', (m) => {
  if (m.op === 'ready') return serverReady(m);
  const p = pending.get(m.id);
  pending.delete(m.id);
  if (m.error) p.reject(new Error(`server: ${m.error}`));
  else p.resolve(m);
});
server.on('exit', (code) => {
  if (!stopping) {
    process.stderr.write(Buffer.concat(serverOut).toString().split('\n').slice(-40).join('\n'));
    fail(`the server exited (status ${code})`);
  }
});
const ask = (m) => new Promise((resolve, reject) => {
  const id = nextId++;
  pending.set(id, { resolve, reject });
  server.send({ id, ...m });
});
let stopping = false;
function stopServer() {
  stopping = true;
  if (serverLog) fs.writeFileSync(serverLog, Buffer.concat(serverOut));
  server.kill();
}

// ------------------------------------------------------------------
// A bot's body: carries out (rot, mot) each physics tick, and sees the
// targets of an arena in its own copy of the world (the gold blocks in the
// floor, as the server sent them).
// ------------------------------------------------------------------
class Body {
  constructor(bot) {
    this.bot = bot;
    this.rot = 0; // 1 clockwise (yaw decreasing), -1 anticlockwise
    this.mot = 0; // 1 forward, -1 backward
    this.rate = TURN_RATE;
    this.controller = null; // called each physics tick before the action is carried out
    this.gold = bot.registry.blocksByName.gold_block.defaultState;
    this.probe = new Vec3(0, 0, 0);
    this.flat = new Float64Array(2 * A.W * A.H);
    this.views = [];
    for (let n = 0; n <= A.W * A.H; n++) this.views.push(this.flat.subarray(0, 2 * n));
    this.bearingOut = [0, null];
    bot.on('physicsTick', () => this.tick());
  }

  tick() {
    if (this.controller) this.controller(PHYSICS_DT);
    if (this.rot !== 0) this.bot.look(this.bot.entity.yaw - this.rot * this.rate * PHYSICS_DT, 0, true);
    this.bot.setControlState('forward', this.mot > 0);
    this.bot.setControlState('back', this.mot < 0);
  }

  halt() {
    this.rot = 0;
    this.mot = 0;
    this.controller = null;
    this.bot.clearControlStates();
  }

  // This bot's own pose in the helpers' frame.
  pose() {
    const e = this.bot.entity;
    return { x: A.helperX(e.position.x), y: A.helperY(e.position.z), heading: coil.wrapAngle(A.headingOf(e.yaw)) };
  }

  // The targets of arena a this bot's world holds now, in the helpers' frame.
  targets(a) {
    const { x0, z0 } = A.origin(a);
    let n = 0;
    for (let x = x0; x < x0 + A.W; x++) {
      for (let z = z0; z < z0 + A.H; z++) {
        if (this.bot.world.getBlockStateId(this.probe.set(x, A.FLOOR_Y, z)) === this.gold) {
          this.flat[2 * n] = A.helperX(x + 0.5);
          this.flat[2 * n + 1] = A.helperY(z + 0.5);
          n++;
        }
      }
    }
    return this.views[n];
  }

  // What an observer at (x, y, heading) would see of arena a, by this
  // bot's world: { label, k (index into the targets, or null), rel (the
  // attended target's bearing from the heading, anticlockwise) }.
  look(a, x, y, heading) {
    const targets = this.targets(a);
    const [label, k] = coil.bearing(x, y, heading, targets, CONE, this.bearingOut);
    let rel = 0;
    if (k !== null) rel = coil.wrapAngle(Math.atan2(targets[2 * k + 1] - y, targets[2 * k] - x) - heading);
    return { label, k, rel };
  }
}

function join(port, username) {
  return new Promise((resolve, reject) => {
    const bot = mineflayer.createBot({
      host: '127.0.0.1', port, username, version: '1.19.4', auth: 'offline', viewDistance: 'tiny', logErrors: false,
    });
    bot.once('spawn', () => resolve(bot));
    bot.once('error', reject);
    bot.once('kicked', (reason) => reject(new Error(`${username} was kicked: ${reason}`)));
    bot.once('end', (reason) => { if (!stopping) fail(`${username} was disconnected: ${reason}`); });
  });
}

// Put a bot at (u, v) of arena a facing the helper heading: the server
// teleports it, the bot turns itself.
async function place(body, name, a, u, v, heading) {
  const { x0, z0 } = A.origin(a);
  const x = x0 + u, z = z0 + v;
  // The server's position packet (mineflayer's forcedMove) does not come
  // when the bot already stands there (everyone spawns at the gallery, where
  // the imitator is placed): wait a second for it, then look where the bot is.
  const there = () => Math.hypot(body.bot.entity.position.x - x, body.bot.entity.position.z - z) < 0.5;
  for (let attempt = 0; ; attempt++) {
    let onMove;
    const moved = new Promise((resolve) => { onMove = resolve; body.bot.once('forcedMove', onMove); });
    await ask({ op: 'teleport', name, x, y: A.STAND_Y, z });
    const came = await Promise.race([moved.then(() => true), sleep(1).then(() => false)]);
    if (!came) body.bot.removeListener('forcedMove', onMove);
    if (came || there()) break;
    if (attempt >= 5) fail(`${name}: no teleport to arena ${a} (${x}, ${z}) after ${attempt + 1} tries`);
  }
  // mineflayer's physics (and so walking) stops where its world has no
  // chunk: wait for the server to send the arena's.
  for (let i = 0; !body.bot.blockAt(body.bot.entity.position); i++) {
    if (i > 200) fail(`${name}: the server sent no chunk at arena ${a} within 10 s`);
    await sleep(0.05);
  }
  await body.bot.look(A.yawOf(heading), 0, true);
}

// ------------------------------------------------------------------
// The run.
// ------------------------------------------------------------------
async function main() {
  coil.load(library);
  const { port, version } = await ready;
  log(`flying-squid on 127.0.0.1:${port} (Minecraft ${version}); joining three bots`);
  const bots = {};
  for (const name of ['expert', 'imitator', 'random']) bots[name] = new Body(await join(port, name));
  const { expert, imitator, random } = bots;
  // The imitator must see the expert as a player it can name (server.js's
  // player-list fix): wait for the entity.
  for (let i = 0; !imitator.bot.players.expert?.entity; i++) {
    if (i > 100) fail("the imitator never saw the expert's entity (flying-squid's player list?)");
    await sleep(0.05);
  }

  // The frame: walking forward for 0.5 s at the start heading must move the
  // bot along that heading in the helpers' frame (A.headingOf).
  await place(expert, 'expert', 0, A.START.u, A.START.v, A.START.heading);
  const before = expert.pose();
  expert.mot = 1;
  await sleep(0.5);
  expert.halt();
  const after = expert.pose();
  const walked = Math.atan2(after.y - before.y, after.x - before.x);
  const frameError = Math.abs(coil.wrapAngle(walked - A.START.heading)) / RAD;
  if (!(frameError < 5) || Math.hypot(after.x - before.x, after.y - before.y) < 0.5) {
    fail(`the frame mapping is wrong: walking at heading ${A.START.heading} went toward ${walked.toFixed(3)}`);
  }

  const learner = new coil.Coil([
    coil.action('rotation', [-1, 0, 1], { rest: 0 }),
    coil.action('motion', [-1, 0, 1], { rest: 0 }),
    coil.perception('bearing', [-1, 0, 1, 100], { initial: 100, role: 'event', scale: 'nominal' }),
  ], { no_match_policy: NO_MATCH_POLICY, seed: SEED });

  // --- Demonstration: the expert plays arena 0; the imitator stands in
  // the gallery south of it and watches.
  for (const name of ['expert', 'imitator', 'random']) await ask({ op: 'score', name, arena: -1 });
  await place(expert, 'expert', 0, A.START.u, A.START.v, A.START.heading);
  await place(imitator, 'imitator', 0, A.GALLERY.x - A.origin(0).x0, A.GALLERY.z - A.origin(0).z0, Math.PI / 2);
  await ask({ op: 'reset', arena: 0 });
  await ask({ op: 'score', name: 'expert', arena: 0 });
  const script = new Expert(seeded(SEED), { turnRate: TURN_RATE, search: SEARCH });
  const drive = (body, brain, arena) => (dt) => {
    const p = body.pose();
    brain.step(body.look(arena, p.x, p.y, p.heading), dt);
    body.rot = brain.rot;
    body.rate = brain.rate;
    body.mot = brain.mot;
  };
  expert.controller = drive(expert, script, 0);

  // Each sensor cycle the imitator reads the expert's entity as its own
  // client has it (position, yaw), maps it to the helpers' frame, and
  // pushes what the expert did (rotation, motion) and what the expert saw
  // (the bearing of the target nearest the centre of the EXPERT's view,
  // from the blocks in the imitator's world), then steps.
  let watched = null;
  let observed = 0;
  const demoStart = now();
  await periodic(DEMO_SECONDS, (t) => {
    const e = imitator.bot.players.expert?.entity;
    if (!e) return;
    const x = A.helperX(e.position.x);
    const y = A.helperY(e.position.z);
    const heading = coil.wrapAngle(A.headingOf(e.yaw));
    if (watched) {
      const dt = t - watched.t;
      learner.push('rotation', coil.turn(watched.heading, heading, dt, TURN_DEAD_BAND));
      learner.push('motion', coil.motion(x - watched.x, y - watched.y, dt, heading, MOTION_DEAD_BAND, FORWARD_HALF_ANGLE));
      learner.push('bearing', imitator.look(0, x, y, heading).label);
      learner.step(t);
      observed++;
    }
    watched = { t, x, y, heading };
  });
  const demoSeconds = now() - demoStart;
  const demoExpert = (await ask({ op: 'counts' })).counts.expert;

  // --- Act: three arenas, the same start, all targets in place.
  learner.mode = 'act';
  const items = learner.itemCount();
  const policy = [-1, 0, 1, 100].map((b) => {
    const d = learner.query([b]);
    return `policy bearing=${b} rotation=${d.actions.rotation} motion=${d.actions.motion} ` +
      `outcome=${d.outcomeName} item=${d.itemId}`;
  });
  for (const line of policy) log(line);
  expert.halt();
  for (const name of ['expert', 'imitator', 'random']) await ask({ op: 'score', name, arena: -1 });
  const arenaOf = { expert: 0, imitator: 1, random: 2 };
  for (const [name, a] of Object.entries(arenaOf)) await place(bots[name], name, a, A.START.u, A.START.v, A.START.heading);
  for (const [name, a] of Object.entries(arenaOf)) {
    await ask({ op: 'reset', arena: a });
    await ask({ op: 'score', name, arena: a });
  }
  script.reset();
  expert.controller = drive(expert, script, 0);
  const rng = seeded(SEED + 1);
  const draw = () => Math.floor(rng() * 3) - 1;
  let holdUntil = 0;
  const outcomes = {};
  let restarts = 0;
  let restSince = null;
  log(`${items} items learned from ${observed} ticks; acting for ${ACT_SECONDS} s beside the expert and a random bot`);
  // How far each bot walked (a check that all three moved), metres.
  const walkedPath = { expert: 0, imitator: 0, random: 0 };
  const lastPose = {};
  for (const name of Object.keys(walkedPath)) lastPose[name] = bots[name].pose();
  const actStart = now();
  await periodic(ACT_SECONDS, (t) => {
    for (const name of Object.keys(walkedPath)) {
      const q = bots[name].pose();
      walkedPath[name] += Math.hypot(q.x - lastPose[name].x, q.y - lastPose[name].y);
      lastPose[name] = q;
    }
    // The imitator: its own pose and view, libcoil's decision carried out
    // until the next cycle.
    const p = imitator.pose();
    learner.push('bearing', imitator.look(1, p.x, p.y, p.heading).label);
    const d = learner.step(t);
    outcomes[d.outcomeName] = (outcomes[d.outcomeName] || 0) + 1;
    imitator.rot = d.actions.rotation;
    imitator.mot = d.actions.motion;
    if (d.itemId === null && imitator.rot === 0 && imitator.mot === 0) {
      if (restSince === null) restSince = t;
      if (NO_MATCH_RESTART > 0 && t - restSince >= NO_MATCH_RESTART) {
        restarts++;
        do { imitator.rot = draw(); imitator.mot = draw(); } while (imitator.rot === 0 && imitator.mot === 0);
        restSince = null;
      }
    } else {
      restSince = null;
    }
    // The random bot: a uniformly random (rotation, motion), held 0.3-1.5 s.
    if (t >= holdUntil) {
      random.rot = draw();
      random.mot = draw();
      holdUntil = t + 0.3 + 1.2 * rng();
    }
  });
  const actSeconds = now() - actStart;
  const counts = (await ask({ op: 'counts' })).counts;
  for (const b of Object.values(bots)) b.halt();

  const rate = (n, s) => ((n * 60) / s).toFixed(2);
  const lines = [
    `mineflayer ${require('mineflayer/package.json').version}, flying-squid ${require('flying-squid/package.json').version},` +
      ` minecraft-protocol ${require('minecraft-protocol/package.json').version}, Minecraft ${version}`,
    `libcoil ${coil.versionString()}`,
    `frame_check walked ${(walked / RAD).toFixed(1)} deg at heading ${(A.START.heading / RAD).toFixed(1)} deg`,
    `demo_seconds ${demoSeconds.toFixed(2)}`,
    `act_seconds ${actSeconds.toFixed(2)}`,
    `observed_ticks ${observed}`,
    `items ${items}`,
    ...policy,
  ];
  for (const [name, n, s] of [['expert_demo', demoExpert, demoSeconds], ['expert', counts.expert, actSeconds],
    ['imitator', counts.imitator, actSeconds], ['random', counts.random, actSeconds]]) {
    lines.push(`targets ${name} ${n} ${s.toFixed(2)}`, `rate ${name} ${rate(n, s)}`);
  }
  lines.push(`walked ${Object.entries(walkedPath).map(([k, v]) => `${k}=${v.toFixed(0)}m`).join(' ')}`);
  lines.push(`outcomes ${Object.keys(outcomes).sort().map((k) => `${k}=${outcomes[k]}`).join(' ')}`);
  lines.push(`no_match_restarts ${restarts}`);
  lines.push(`wall_seconds ${now().toFixed(1)}`);
  const text = lines.join('\n') + '\n';
  process.stdout.write(text);
  if (resultPath) fs.writeFileSync(resultPath, text);
  learner.close();
  stopping = true;
  for (const b of Object.values(bots)) b.bot.quit();
  await ask({ op: 'stop' }).catch(() => {});
  stopServer();
  process.exit(0);
}

// Calls fn(t) every SENSOR_PERIOD of the wall clock for `seconds`; t
// strictly increases (the learner rejects a repeated timestamp).
function periodic(seconds, fn) {
  return new Promise((resolve, reject) => {
    const start = now();
    let last = -Infinity;
    const timer = setInterval(() => {
      const t = now();
      try {
        if (t > last) fn(t);
        last = t;
      } catch (e) {
        clearInterval(timer);
        reject(e);
        return;
      }
      if (t - start >= seconds) {
        clearInterval(timer);
        resolve();
      }
    }, SENSOR_PERIOD * 1000);
  });
}

main().catch((e) => fail(e && e.stack ? e.stack : String(e)));
