// Tests of the Node binding over the real shared library: node --test test/
// The library is $COIL_LIBRARY (else libcoil.so.1); the headers the shipped
// declarations must be are $COIL_INCLUDE (else the source tree's include/).
'use strict';

const test = require('node:test');
const assert = require('node:assert/strict');
const fs = require('node:fs');
const path = require('node:path');

const coil = require('..');
const gen = require('../tools/gen-decls.js');

coil.load(process.env.COIL_LIBRARY || undefined);
const INCLUDE = process.env.COIL_INCLUDE || path.join(__dirname, '..', '..', '..', 'include');
const DEMO = path.join(__dirname, '..', '..', '..', 'examples', 'demo', 'task1_demo.txt');

const task1 = () => new coil.Coil([
  coil.action('rotation', [-1, 0, 1], { rest: 0 }),
  coil.action('motion', [-1, 0, 1], { rest: 0 }),
  coil.perception('bearing', [-1, 0, 1, 100], { role: 'event', initial: 100 }),
]);

const demo = fs.readFileSync(DEMO, 'utf8').split('\n')
  .filter((l) => l.trim() && !l.startsWith('#')).map((l) => l.trim().split(/\s+/).map(Number));

function feed(learner, offset = 0) {
  for (const [t, r, m, b] of demo) {
    learner.push('rotation', r);
    learner.push(1, m);
    learner.push('bearing', b);
    learner.step(t + offset);
  }
}

function throwsCoil(fn, status) {
  let error;
  assert.throws(fn, (e) => { error = e; return e instanceof coil.CoilError; });
  assert.equal(error.statusName, coil.StatusName[status]);
  assert.equal(error.status, status);
  assert.match(error.message, /^coil_\w+: /);
  return error;
}

test("the shipped declarations are the headers' COIL_CDEF blocks", () => {
  const command = 'node bindings/node/tools/gen-decls.js' + (process.env.COIL_INCLUDE ? ` ${INCLUDE}` : '');
  const problem = gen.check(coil.decls, gen.fromHeaders(INCLUDE), command);
  assert.equal(problem, null, problem || '');
  assert.ok(Object.keys(coil.decls.stable.functions).length > 20);
});

test('the extractor takes whole marker lines only', () => {
  const text = ['/* COIL_CDEF_BEGIN: everything from here to COIL_CDEF_END below',
    ' * COIL_CDEF_END (that text in a comment is not the marker) */',
    'COIL_API int coil_a(void); /* a comment */', '', 'int coil_b(int x);   ',
    '/* COIL_CDEF_END */', 'int coil_c(void);'].join('\n');
  assert.equal(gen.extract(text, '/* COIL_CDEF_END */', 'test'), 'int coil_a(void);\nint coil_b(int x);\n');
  assert.throws(() => gen.extract('int x;', '/* COIL_CDEF_END */', 'test'), /COIL_CDEF_BEGIN/);
  const a = { stable: gen.parse('int coil_a(void);\n'), experimental: gen.parse('') };
  const b = { stable: gen.parse('int coil_a(void);\nint coil_b(int x);\n'), experimental: gen.parse('') };
  assert.match(gen.check(a, b, 'REGEN'), /in the header only: coil_b[\s\S]*REGEN/);
});

test('constants, version, load', () => {
  assert.equal(coil.Status.OK, 0);
  assert.equal(coil.Status.BAD_VALUE, -6);
  assert.equal(coil.StatusName[-8], 'BUFFER_TOO_SMALL');
  assert.equal(coil.Outcome.MATCHED, 1);
  assert.equal(coil.Bearing.NONE, 100);
  assert.equal(Math.floor(coil.version() / 10000), 1);
  assert.match(coil.versionString(), /^1\.\d+\.\d+/);
  assert.equal(coil.load(coil.libraryPath), coil);
  assert.throws(() => coil.load('/nowhere/libcoil.so.1'), /^Error: coil.load: the library is loaded already/);
});

test('config: defaults, enums by name, errors naming the keyword', () => {
  const d = coil.defaultConfig();
  assert.equal(d.stm_capacity, 25);
  assert.equal(d.conflict_rule, coil.ConflictRule.NARROWEST);
  assert.equal(d.experimental.kappa, 1);
  const l = new coil.Coil([coil.action('a', [0, 1]), coil.perception('p', [0, 1])],
    { conflict_rule: 'highest_mi', no_match_policy: 'HOLD', seed: 7, experimental: { item_prototype: 'centroid' } });
  l.close();
  assert.throws(() => new coil.Coil([], { conflict_rule: 'widest' }), /conflict_rule="widest" is not a coil.ConflictRule/);
  assert.throws(() => new coil.Coil([], { stm_capacty: 3 }), /coil.Coil: no config field 'stm_capacty'/);
  assert.throws(() => coil.action('a', [0, 1], { intial: 0 }), /coil.action\("a"\): no option 'intial'/);
  assert.throws(() => coil.perception('p', [-1, 1]), /missing option 'initial'/);
  assert.throws(() => coil.perception('p', [-1, 0, 1], { initial: 5 }), /initial=5 is not one of its labels/);
  assert.throws(() => coil.perception('p', [0, 1], { role: 'sometimes' }), /role="sometimes" is not a coil.Role/);
  const e = throwsCoil(() => new coil.Coil([coil.action('', [0, 1]), coil.perception('p', [0, 1])]),
    coil.Status.INVALID_ARGUMENT);
  assert.match(e.message, /^coil_create: /);
});

test('channels', () => {
  const l = task1();
  assert.deepEqual(l.channels.map((c) => c.name), ['rotation', 'motion', 'bearing']);
  assert.equal(l.channels[2].kind, coil.Kind.PERCEPTION);
  assert.deepEqual(l.channels[2].labels, [-1, 0, 1, 100]);
  assert.equal(l.channels[2].labelNames, null);
  assert.equal(l.channelIndex('motion'), 1);
  throwsCoil(() => l.channelIndex('nope'), coil.Status.UNKNOWN_CHANNEL);
  l.close();
  const named = new coil.Coil([coil.action('r', [-1, 0, 1], { label_names: ['ccw', 'none', 'cw'] }),
    coil.perception('b', [0, 1])]);
  assert.deepEqual(named.channels[0].labelNames, ['ccw', 'none', 'cw']);
  named.close();
});

test('push and step errors carry the sentence', () => {
  const l = task1();
  const e = throwsCoil(() => l.push('rotation', 0.5), coil.Status.BAD_VALUE);
  assert.equal(e.message, l.lastError);
  assert.match(e.message, /^coil_channel_push: value 0.5 is not a declared label/);
  throwsCoil(() => l.push(17, 0), coil.Status.UNKNOWN_CHANNEL);
  throwsCoil(() => l.push('nope', 0), coil.Status.UNKNOWN_CHANNEL);
  assert.equal(l.step(0).outcome, coil.Outcome.NONE);
  throwsCoil(() => l.step(0), coil.Status.TIMESTAMP);
  throwsCoil(() => l.step(NaN), coil.Status.TIMESTAMP);
  l.close();
  assert.throws(() => l.step(1), /coil_step: the learner is closed/);
  assert.throws(() => l.push('rotation', 0), /coil_channel_push: the learner is closed/);
  l.close();
  assert.equal(String(l), 'coil.Coil(closed)');
});

test('mode and clock', () => {
  const l = task1();
  assert.equal(l.mode, coil.Mode.OBSERVE);
  feed(l);
  const e = throwsCoil(() => l.step(0), coil.Status.TIMESTAMP);
  assert.match(e.message, /coil_clock_reset/);
  l.resetClock();
  l.step(0);
  l.mode = 'act';
  assert.equal(l.mode, coil.Mode.ACT);
  l.step(0);
  assert.equal(l.stats().clock_resets, 2);
  throwsCoil(() => { l.mode = 7; }, coil.Status.INVALID_ARGUMENT);
  l.close();
});

test('policy, query and items after the demonstration', () => {
  const l = task1();
  feed(l);
  l.mode = coil.Mode.ACT;
  const policy = l.policy();
  assert.deepEqual(policy.map((r) => r.perception.bearing), [-1, 0, 1, 100]);
  assert.deepEqual(policy.map((r) => r.actions.rotation), [-1, 0, 1, 1]);
  for (const row of policy) {
    const d = l.query([row.perception.bearing]);
    assert.deepEqual({ ...d.actions }, row.actions);
    assert.equal(d.itemId, row.itemId);
    assert.equal(d.confidence, row.confidence);
    assert.ok(row.confidence >= 0 && row.confidence < 1);
    assert.equal(l.query({ bearing: row.perception.bearing }).itemId, row.itemId);
  }
  throwsCoil(() => l.query([0, 0]), coil.Status.WRONG_LENGTH);
  throwsCoil(() => l.query([0.5]), coil.Status.BAD_VALUE);
  const items = l.items();
  assert.equal(items.length, l.itemCount());
  for (const it of items) {
    assert.ok(it.id >= 1);
    assert.ok(it.aSpan.every((n) => n === 'rotation' || n === 'motion'));
    assert.deepEqual(l.findItem(it.id), it);
  }
  throwsCoil(() => l.item(items.length), coil.Status.OUT_OF_RANGE);
  throwsCoil(() => l.findItem(coil.NO_ITEM), coil.Status.NOT_FOUND);
  assert.ok(l.stats().ticks > 0);
  assert.ok(coil.memoryEstimate([coil.action('a', [0, 1]), coil.perception('p', [0, 1])]) > 0);
  l.close();
});

test('handing back under config handback_below', () => {
  const l = new coil.Coil([
    coil.action('rotation', [-1, 0, 1], { rest: 0 }),
    coil.action('motion', [-1, 0, 1], { rest: 0 }),
    coil.perception('bearing', [-1, 0, 1, 100], { role: 'event', initial: 100 }),
  ], { handback_below: 1.0 });
  feed(l);
  l.mode = coil.Mode.ACT;
  l.push('bearing', 0);
  const d = l.step(1000);
  assert.equal(d.outcome, coil.Outcome.HANDED_BACK);
  assert.equal(d.outcomeName, 'HANDED_BACK');
  assert.ok(d.confidence > 0 && d.confidence < 1);
  assert.equal(d.copy().confidence, d.confidence);
  assert.equal(d.surprise, false);
  assert.equal(d.copy().expectedItemId, d.expectedItemId);
  assert.equal(Number(l.stats().handbacks), 1);
  l.close();
});

test('a decision of the SVII-A tree names its leaf', () => {
  // The first 8 s of the demonstration: a few candidates (the tree waits
  // for mtm_min of them, lowered here), no item (none clears an
  // mi_threshold of 2).
  const l = new coil.Coil([
    coil.action('rotation', [-1, 0, 1], { rest: 0 }),
    coil.action('motion', [-1, 0, 1], { rest: 0 }),
    coil.perception('bearing', [-1, 0, 1, 100], { role: 'event', initial: 100 }),
  ], { no_match_policy: 'tree', mtm_min: 2, mi_threshold: 2 });
  for (const [t, r, m, b] of demo) {
    if (t > 8) break;
    l.push('rotation', r);
    l.push('motion', m);
    l.push('bearing', b);
    l.step(t);
  }
  l.mode = coil.Mode.ACT;
  const leaves = new Set();
  for (const bearing of [-1, 0, 1, 100]) {
    const d = l.query([bearing]);
    assert.equal(d.outcome, coil.Outcome.TREE);
    assert.ok(d.treeLeaf >= 1);
    assert.ok(d.treeLeafAgreeing > 0 && d.treeLeafAgreeing <= d.treeLeafCases);
    assert.ok(d.confidence > 0 && d.confidence < 1);
    assert.equal(d.copy().treeLeafCases, d.treeLeafCases);
    leaves.add(d.treeLeaf);
  }
  assert.ok(leaves.size > 1);
  l.close();
  const m = task1();
  feed(m);
  m.mode = coil.Mode.ACT;
  const d = m.query([0]);
  assert.equal(d.treeLeaf, null);
  assert.equal(d.treeLeafCases, 0);
  m.close();
});

test("step and query reuse the learner's Decision; copy() and decision() keep one", () => {
  const l = task1();
  feed(l);
  l.mode = coil.Mode.ACT;
  const a = l.query([1]);
  const kept = a.copy();
  const b = l.query([-1]);
  assert.equal(a, b);
  assert.equal(kept.actions.rotation, 1);
  assert.equal(b.actions.rotation, -1);
  const mine = l.decision();
  assert.equal(l.query([1], mine), mine);
  assert.equal(mine.actions.rotation, 1);
  assert.equal(b.actions.rotation, -1);
  l.push('bearing', 0);
  assert.equal(l.step(2000, mine), mine);
  assert.deepEqual({ ...mine.actions }, { rotation: 0, motion: 1 });
  assert.equal(mine.outcomeName, 'MATCHED');
  assert.match(String(mine), /^Decision\(MATCHED/);
  l.close();
});

test('learners and decisions dropped without close() are collected', async () => {
  const gc = globalThis.gc || require('node:vm').runInNewContext('gc', Object.assign(
    Object.create(null), (require('node:v8').setFlagsFromString('--expose-gc'), {})));
  for (let i = 0; i < 200; i++) {
    const l = task1();
    l.decision();
    l.step(0);
  }
  gc();
  await new Promise((resolve) => setTimeout(resolve, 10));
  gc();
});

test('log callback', () => {
  let lines = 0;
  const l = new coil.Coil([coil.action('rotation', [-1, 0, 1]), coil.perception('bearing', [-1, 0, 1, 100], { initial: 100 })],
    {}, { log: (level, message) => { assert.equal(typeof message, 'string'); lines += 1; }, logLevel: 'debug' });
  for (let i = 1; i < 2000; i++) {
    l.push(0, i % 7 < 3 ? 1 : 0);
    l.push(1, i % 11 < 4 ? 0 : 100);
    l.step(i * 0.1);
  }
  l.mode = 'act';
  l.close();
  assert.ok(lines >= 0);
});

test('feature helpers', () => {
  assert.ok(Math.abs(coil.wrapAngle(3 * Math.PI) - Math.PI) < 1e-12);
  assert.equal(coil.turn(0, -0.5, 0.1, 0.1), 1);
  assert.equal(coil.turn(0, 0.5, 0.1, 0.1), -1);
  assert.equal(coil.motion(1, 0, 1, 0, 0.01, 0.5), 1);
  const cone = { halfAngle: 1, aheadHalfAngle: 0.1 };
  assert.deepEqual(coil.bearing(0, 0, 0, [[10, 0]], cone), [coil.Bearing.AHEAD, 0]);
  assert.deepEqual(coil.bearing(0, 0, 0, [[10, -5]], cone), [coil.Bearing.CLOCKWISE, 0]);
  assert.deepEqual(coil.bearing(0, 0, 0, [], cone), [coil.Bearing.NONE, null]);
  const into = [0, 0];
  assert.equal(coil.bearing(0, 0, 0, new Float64Array([-3, 0, 10, 0]), cone, into), into);
  assert.deepEqual(into, [coil.Bearing.AHEAD, 1]);
  assert.throws(() => coil.turn(0, 1, 0, 0), /^CoilError: coil_feature_classify_turn: dt is 0/);
});

test('save and load: the same decisions, the same bytes', () => {
  const os = require('node:os');
  const learner = task1();
  feed(learner);
  const bytes = learner.save();
  assert.ok(Buffer.isBuffer(bytes) && bytes.length > 0);
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'coil-model-'));
  const file = path.join(dir, 'model.coil');
  assert.deepEqual(learner.save(file), bytes);
  assert.deepEqual(fs.readFileSync(file), bytes);
  const fromBytes = coil.Coil.load(bytes, [
    coil.action('rotation', [-1, 0, 1], { rest: 0 }),
    coil.action('motion', [-1, 0, 1], { rest: 0 }),
    coil.perception('bearing', [-1, 0, 1, 100], { role: 'event', initial: 100 }),
  ]);
  const fromFile = coil.Coil.load(file);
  fs.rmSync(dir, { recursive: true });
  for (const other of [fromBytes, fromFile]) {
    assert.deepEqual(other.channels.map((c) => c.name), ['rotation', 'motion', 'bearing']);
    for (const b of [-1, 0, 1, 100]) {
      assert.deepEqual(other.query([b]).copy(), learner.query([b]).copy());
    }
    assert.deepEqual(other.save(), bytes);
    other.close();
  }
  const bad = Buffer.from(bytes);
  bad[bad.length >> 1] ^= 0x40;
  throwsCoil(() => coil.Coil.load(bad), coil.Status.BAD_MODEL);
  throwsCoil(() => coil.Coil.load(bytes, [
    coil.action('spin', [-1, 0, 1], { rest: 0 }),
    coil.action('motion', [-1, 0, 1], { rest: 0 }),
    coil.perception('bearing', [-1, 0, 1, 100], { role: 'event', initial: 100 }),
  ]), coil.Status.MODEL_SCHEMA);
  throwsCoil(() => coil.Coil.load('no-such-dir/model.coil'), coil.Status.IO);
  throwsCoil(() => learner.save('no-such-dir/model.coil'), coil.Status.IO);
  assert.throws(() => coil.Coil.load(12), TypeError);
  learner.close();
});

test('models and actors decide as the learner in act mode', () => {
  const os = require('node:os');
  const seed = 7;
  const learner = new coil.Coil([
    coil.action('rotation', [-1, 0, 1], { rest: 0 }),
    coil.action('motion', [-1, 0, 1], { rest: 0 }),
    coil.perception('bearing', [-1, 0, 1, 100], { role: 'event', initial: 100 }),
  ], { no_match_policy: 'random', seed });
  feed(learner);
  learner.mode = 'act'; // which files the last A-event: then the snapshot
  const model = new coil.Model(learner);
  const bytes = learner.save();
  const loaded = coil.Model.load(bytes);
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'coil-model-'));
  const file = path.join(dir, 'model.coil');
  learner.save(file);
  const fromFile = coil.Model.load(file);
  fs.rmSync(dir, { recursive: true });
  assert.deepEqual(model.channels.map((c) => c.name), ['rotation', 'motion', 'bearing']);
  assert.deepEqual(model.actionNames, ['rotation', 'motion']);
  assert.equal(model.channels[2].kind, coil.Kind.PERCEPTION);
  assert.equal(model.channelIndex('bearing'), 2);
  assert.equal(loaded.itemCount(), model.itemCount());
  assert.equal(fromFile.itemCount(), learner.itemCount());
  assert.ok(model.actorBytes() > 0);
  const [a, b, c] = [model.actor({ seed }), loaded.actor({ seed }), fromFile.actor({ seed: BigInt(seed) })];
  assert.equal(model.actorCount(), 1);
  for (const bearing of [-1, 0, 1, 100]) { // every perceptual state
    const want = learner.query([bearing]).copy();
    assert.deepEqual(a.query([bearing]).copy(), want);
    assert.deepEqual(b.query({ bearing }).copy(), want);
    assert.deepEqual(c.query(new Float64Array([bearing])).copy(), want);
  }
  const mine = a.decision();
  [-1, 0, 0, 1, 100, -1, 1].forEach((bearing, i) => {
    const t = 50 + i / 10;
    learner.push('bearing', bearing);
    a.push('bearing', bearing);
    b.push(2, bearing);
    c.push('bearing', bearing);
    const want = learner.step(t).copy();
    assert.deepEqual(a.step(t).copy(), want);
    assert.equal(b.step(t, mine), mine);
    assert.deepEqual(mine.copy(), want);
    assert.deepEqual(c.step(t).copy(), want);
  });
  let e = throwsCoil(() => a.push('rotation', 1), coil.Status.INVALID_ARGUMENT);
  assert.match(e.message, /^coil_actor_channel_push: .*action channel/);
  e = throwsCoil(() => a.push('nope', 1), coil.Status.UNKNOWN_CHANNEL);
  assert.match(e.message, /^coil_model_channel_find: .+/);
  throwsCoil(() => model.channelIndex('nope'), coil.Status.UNKNOWN_CHANNEL);
  e = throwsCoil(() => a.step(0), coil.Status.TIMESTAMP);
  assert.match(e.message, /does not increase/);
  a.resetClock();
  a.step(0);
  throwsCoil(() => a.query([0, 0]), coil.Status.WRONG_LENGTH);
  e = throwsCoil(() => model.close(), coil.Status.INVALID_ARGUMENT);
  assert.match(e.message, /^coil_model_destroy: .*live actors/);
  assert.equal(model.closed, false);
  assert.equal(model.actorCount(), 1);
  a.close();
  a.close();
  assert.throws(() => a.step(1), /^Error: coil_actor_step: the actor is closed/);
  model.close();
  model.close();
  assert.ok(model.closed);
  assert.throws(() => model.actor(), /^Error: coil_actor_create: the model is closed/);
  assert.throws(() => loaded.actor({ seed: -1 }), TypeError);
  throwsCoil(() => coil.Model.load(bytes.subarray(0, 40)), coil.Status.BAD_MODEL);
  throwsCoil(() => coil.Model.load('no-such-dir/model.coil'), coil.Status.IO);
  assert.throws(() => coil.Model.load(12), TypeError);
  for (const x of [b, c, loaded, fromFile, learner]) x.close();
});

test('actors dropped with their models are collected, actors first', async () => {
  const v8 = require('node:v8');
  const vm = require('node:vm');
  const gc = globalThis.gc || (v8.setFlagsFromString('--expose-gc'), vm.runInNewContext('gc'));
  const learner = task1();
  feed(learner);
  let kept = new coil.Model(learner).actor();
  for (let i = 0; i < 200; i++) new coil.Model(learner).actor();
  gc();
  await new Promise((resolve) => setTimeout(resolve, 10));
  gc();
  assert.equal(kept.model.actorCount(), 1); // its model lives on
  kept.push('bearing', 0);
  kept.step(1);
  kept = null;
  learner.close();
  gc();
  await new Promise((resolve) => setTimeout(resolve, 10));
  gc();
});

test('a library that cannot be loaded is named in the error', () => {
  // A fresh process: this one has loaded the library already.
  const { spawnSync } = require('node:child_process');
  const script = "try { require('..').load('/nonexistent/dir/libcoil.so.1'); } " +
    'catch (e) { process.stdout.write(e.message); }';
  const r = spawnSync(process.execPath, ['-e', script], { cwd: __dirname, encoding: 'utf8' });
  assert.match(r.stdout, /cannot load the libcoil shared library/);
  assert.match(r.stdout, /\/nonexistent\/dir\/libcoil\.so\.1: /);
});
