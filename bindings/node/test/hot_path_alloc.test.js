// The hot path allocates nothing on the JS heap.  Each check runs a body
// 10 000 times between two readings of the heap after a full collection
// (the median of five rounds, after two warm-up rounds for the JIT).
//
// What V8 does by itself: a number that is not a small integer, passed to
// a native function, is boxed (a 16-byte HeapNumber per call, raw koffi
// calls too; measured on node 20).  So the checks are: with small-integer
// arguments (labels, integer timestamps) the binding's calls allocate
// nothing at all (under 2 bytes per call, the measurement's own noise);
// with fractional ones, no more than the same raw koffi call
// (coil.fn.coil_xxx) with the same arguments.  The method is checked on a
// loop that allocates one small object per call (it must show 16 bytes or
// more), so that a collection in the middle of a measurement, which would
// hide allocations, fails the test instead of passing it.  ArrayBuffers
// (koffi views, Buffers) must not grow either.
//   node --test test/   (COIL_LIBRARY as for coil.test.js)
'use strict';

const test = require('node:test');
const assert = require('node:assert/strict');
const v8 = require('node:v8');
const vm = require('node:vm');

const coil = require('..');

coil.load(process.env.COIL_LIBRARY || undefined);

const gc = globalThis.gc || (v8.setFlagsFromString('--expose-gc'), vm.runInNewContext('gc'));
const CALLS = 10000;
const ROUNDS = 5;
const NOISE = 2; // bytes per call: less than any object V8 can allocate (a HeapNumber is 16)

// Bytes of JS heap (and of ArrayBuffers) per call of body(i).
function perCall(body) {
  const heap = [];
  const buffers = [];
  for (let round = 0; round < ROUNDS + 2; round++) {
    gc();
    gc();
    const before = process.memoryUsage();
    for (let i = 0; i < CALLS; i++) body(i);
    const after = process.memoryUsage();
    if (round >= 2) {
      heap.push((after.heapUsed - before.heapUsed) / CALLS);
      buffers.push((after.arrayBuffers - before.arrayBuffers) / CALLS);
    }
  }
  const median = (xs) => xs.sort((a, b) => a - b)[xs.length >> 1];
  return { heap: median(heap), buffers: median(buffers), rounds: heap.map((b) => b.toFixed(2)).join(' ') };
}

function noneAllocated(m, what) {
  assert.ok(m.heap < NOISE, `${what}: ${m.heap} bytes of heap per call (rounds: ${m.rounds})`);
  assert.ok(m.buffers <= 0, `${what}: ${m.buffers} bytes of ArrayBuffers per call`);
}

// Results go here, not into a captured `let`: a fractional number stored
// in a closure's variable is itself boxed.
const sink = new Float64Array(1);

function task1Actor() {
  const learner = new coil.Coil([
    coil.action('rotation', [-1, 0, 1], { rest: 0 }),
    coil.action('motion', [-1, 0, 1], { rest: 0 }),
    coil.perception('bearing', [-1, 0, 1, 100], { role: 'event', initial: 100 }),
  ], { no_match_policy: 'random' });
  // A demonstration: search (turn) with nothing in view, walk when ahead.
  let t = 0;
  for (let rep = 0; rep < 20; rep++) {
    for (const [r, m, b] of [[1, 0, 100], [1, 0, 100], [0, 0, 0], [0, 1, 0], [0, 1, 0], [-1, 0, -1], [0, 1, 0]]) {
      learner.push('rotation', r);
      learner.push('motion', m);
      learner.push('bearing', b);
      learner.step(t += 1);
    }
  }
  learner.mode = 'act';
  return learner;
}

test('the measurement sees one small object per call', () => {
  const kept = [];
  const m = perCall((i) => { kept[i] = { i }; });
  assert.ok(m.heap >= 16, `an allocating loop measured ${m.heap} bytes per call (rounds: ${m.rounds}): ` +
    'a collection during the loop hides allocations, so the checks below would prove nothing');
});

test('act-mode push (by name and index), step and reading the decision allocate nothing', () => {
  const learner = task1Actor();
  const bearings = [100, 100, 0, 0, -1, 1, 0, 100];
  const clock = new Int32Array([1000]); // integer timestamps: no boxing
  const m = perCall((i) => {
    learner.push('bearing', bearings[i & 7]);
    learner.push(2, bearings[(i + 1) & 7]);
    const d = learner.step((clock[0] += 1));
    sink[0] += d.outcome + d.actions.rotation + d.actions.motion + (d.itemId === null ? 0 : 1);
  });
  noneAllocated(m, 'push + step + reads');
  learner.close();
});

test('step with fractional timestamps allocates no more than the raw koffi call', () => {
  const learner = task1Actor();
  const raw = coil.fn.coil_step;
  const h = learner.handle;
  const into = learner.decision();
  const clock = new Float64Array([1000]);
  const binding = perCall(() => { learner.step((clock[0] += 0.1), into); });
  const direct = perCall(() => { raw(h, (clock[0] += 0.1), into._ptr); });
  assert.ok(binding.heap <= direct.heap + NOISE,
    `step(t): ${binding.heap} bytes per call, raw koffi coil_step ${direct.heap} (rounds: ${binding.rounds} / ${direct.rounds})`);
  assert.ok(binding.buffers <= 0);
  learner.close();
});

test('query into a kept state and decision allocates nothing', () => {
  const learner = task1Actor();
  const state = new Float64Array(1);
  const into = learner.decision();
  const m = perCall((i) => {
    state[0] = i & 1 ? 0 : 100;
    sink[0] += learner.query(state, into).actions.motion;
  });
  noneAllocated(m, 'query');
  learner.close();
});

test('the feature helpers allocate nothing (small-integer arguments)', () => {
  const targets = new Float64Array([2.5, 2.5, 17.5, 2.5, 2.5, 11.5, 17.5, 11.5]);
  const cone = { halfAngle: Math.PI / 4, aheadHalfAngle: Math.PI / 18 };
  const into = [0, null];
  const m = perCall((i) => {
    const heading = (i % 7) - 3;
    coil.bearing(10, 7, heading, targets, cone, into);
    sink[0] += into[0] + (into[1] === null ? 0 : into[1]);
    sink[0] += coil.turn(heading, heading + 1, 1, 0);
    sink[0] += coil.motion(1, 2, 1, heading, 0, 1);
    sink[0] += coil.wrapAngle(heading * 3);
  });
  noneAllocated(m, 'bearing + turn + motion + wrapAngle');
});

test('a helper with a fractional argument allocates no more than the raw koffi call', () => {
  const raw = coil.fn.coil_feature_wrap_angle;
  const out = new Float64Array(1);
  const binding = perCall((i) => { sink[0] += coil.wrapAngle(i * 0.01); });
  const direct = perCall((i) => { raw(i * 0.01, out); sink[0] += out[0]; });
  assert.ok(binding.heap <= direct.heap + NOISE,
    `wrapAngle(x): ${binding.heap} bytes per call, raw koffi ${direct.heap} (rounds: ${binding.rounds} / ${direct.rounds})`);
});

test('actor push, step and query allocate nothing', () => {
  const learner = task1Actor();
  const model = new coil.Model(learner);
  learner.close();
  const actor = model.actor();
  const bearings = [100, 100, 0, 0, -1, 1, 0, 100];
  const clock = new Int32Array([1000]);
  const state = new Float64Array(1);
  const into = actor.decision();
  const m = perCall((i) => {
    actor.push('bearing', bearings[i & 7]);
    actor.push(2, bearings[(i + 1) & 7]);
    const d = actor.step((clock[0] += 1));
    sink[0] += d.outcome + d.actions.rotation + d.actions.motion + (d.itemId === null ? 0 : 1);
    state[0] = i & 1 ? 0 : 100;
    sink[0] += actor.query(state, into).actions.motion;
  });
  noneAllocated(m, 'actor push + step + query + reads');
  actor.close();
  model.close();
});
