#!/usr/bin/env node
// Per-tick overhead of the Node binding, in one run: each tick three pushes
// and a step (observe mode, then act mode after the Task 1 demonstration),
// through coil.Coil.push/step, through the same C functions called straight
// through koffi (the binding's own koffi functions, a native decision made
// once), and, with --c PATH (bindings/bench/c_tick.c built), in C.  Each
// round runs both, back to back, in alternating order; the ratio is the
// median of the rounds' ratios, the ns per tick the fastest round's.
//
//   node bindings/node/bench/overhead.js [--ticks N] [--rounds R] [--c ./c_tick] [--max-ratio X]
'use strict';

const { execFileSync } = require('node:child_process');
const fs = require('node:fs');
const path = require('node:path');
const coil = require('..');

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
};
const TICKS = Number(option('--ticks', 600));
const ROUNDS = Number(option('--rounds', 41));
const C_TICK = option('--c', null);
const MAX_RATIO = option('--max-ratio', null);
const DEMO = path.join(__dirname, '..', '..', '..', 'examples', 'demo', 'task1_demo.txt');

coil.load();
const demo = fs.readFileSync(DEMO, 'utf8').split('\n').filter((l) => l.trim() && !l.startsWith('#'))
  .map((l) => l.trim().split(/\s+/).map(Number));
const values = Array.from({ length: TICKS }, (_, i) => demo[i % demo.length].slice(1));
const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
const task1 = () => new coil.Coil([coil.action('rotation', [-1, 0, 1]), coil.action('motion', [-1, 0, 1]),
  coil.perception('bearing', [-1, 0, 1, 100], { role: 'event', initial: 100 })]);

const c = {};
if (C_TICK) {
  for (const line of execFileSync(C_TICK, [DEMO, String(TICKS), String(ROUNDS)], { encoding: 'utf8' }).trim().split('\n')) {
    const [mode, ns] = line.split(' ');
    c[mode] = Number(ns);
  }
}

let worst = 0;
for (const mode of ['observe', 'act']) {
  const binding = task1();
  const raw = task1();
  if (mode === 'act') {
    for (const l of [binding, raw]) {
      for (const [t, r, m, b] of demo) {
        l.push(0, r);
        l.push(1, m);
        l.push(2, b);
        l.step(t);
      }
      l.mode = 'act';
    }
  }
  const push = coil.fn.coil_channel_push;
  const step = coil.fn.coil_step;
  const h = raw.handle;
  const decision = raw.decision()._ptr;
  const clock = { binding: 1000, raw: 1000 };
  const runs = {
    binding() {
      let t = clock.binding;
      for (let i = 0; i < TICKS; i++) {
        const v = values[i];
        t += 0.1;
        binding.push('rotation', v[0]);
        binding.push('motion', v[1]);
        binding.push('bearing', v[2]);
        binding.step(t);
      }
      clock.binding = t;
    },
    raw() {
      let t = clock.raw;
      for (let i = 0; i < TICKS; i++) {
        const v = values[i];
        t += 0.1;
        if (push(h, 0, v[0]) || push(h, 1, v[1]) || push(h, 2, v[2]) || step(h, t, decision)) {
          throw new Error(coil.fn.coil_error_get(h));
        }
      }
      clock.raw = t;
    },
  };
  const samples = { binding: [], raw: [] };
  for (let r = 0; r < ROUNDS; r++) {
    for (const name of r % 2 ? ['binding', 'raw'] : ['raw', 'binding']) {
      const start = process.hrtime.bigint();
      runs[name]();
      samples[name].push(Number(process.hrtime.bigint() - start) / TICKS);
    }
  }
  const b = Math.min(...samples.binding);
  const k = Math.min(...samples.raw);
  const ratio = median(samples.binding.map((x, i) => x / samples.raw[i]));
  worst = Math.max(worst, ratio);
  let line = `${mode.padEnd(7)} push x3 + step: binding ${b.toFixed(0).padStart(6)} ns/tick, ` +
    `raw koffi ${k.toFixed(0).padStart(6)} ns/tick, ratio ${ratio.toFixed(2)}`;
  if (c[mode]) line += `; C ${c[mode].toFixed(0)} ns/tick: binding - C = ${(b - c[mode]).toFixed(0)} ns/tick`;
  console.log(line);
  binding.close();
  raw.close();
}
if (MAX_RATIO !== null && worst > Number(MAX_RATIO)) {
  console.log(`ratio ${worst.toFixed(2)} is over --max-ratio ${MAX_RATIO}`);
  process.exit(1);
}
