// The scripted expert of examples/mineflayer: Task 1 with a reaction time,
// pauses and aim noise, as examples/minetest's (a smaller version of
// examples/arena's noise model).  Nothing in view, it turns on the spot,
// clockwise or anticlockwise by a coin per search (the paper's Mix tactic;
// search 'cw': always clockwise); a target comes into view, it carries on
// for a reaction time, stops, turns toward the target nearest the centre of
// its view, stops, walks onto it (steering when it drifts), and after
// reaching it (the target is gone) carries on briefly and pauses.
//
// step(view, dt) takes what the bot sees (view.k: the attended target's
// index or null, view.rel: its bearing relative to the heading, radians,
// anticlockwise) and sets this.rot (1 clockwise, -1 anticlockwise),
// this.rate (rad/s) and this.mot (1 forward).
'use strict';

const RAD = Math.PI / 180;

class Expert {
  constructor(rng, { turnRate, search = 'mix' }) {
    this.rng = rng;
    this.turnRate = turnRate;
    this.search = search;
    this.reset();
  }

  reset() {
    this.mode = 'pause';
    this.timer = 0;
    this.rot = 0;
    this.mot = 0;
    this.rate = this.turnRate;
  }

  uniform(lo, hi) { return lo + (hi - lo) * this.rng(); }

  pause(lo, hi) {
    this.mode = 'pause';
    this.timer = this.uniform(lo, hi);
    this.rot = 0;
    this.mot = 0;
  }

  step({ k, rel }, dt) {
    this.timer -= dt;
    switch (this.mode) {
      case 'pause':
        this.rot = 0;
        this.mot = 0;
        if (this.timer <= 0) {
          if (k !== null) {
            this.mode = 'orient';
            this.aim = this.uniform(0.5, 3) * RAD; // stops this far off
          } else {
            this.mode = 'search';
            this.rate = this.turnRate * this.uniform(0.75, 1);
            this.dir = this.search === 'mix' ? (this.rng() < 0.5 ? -1 : 1) : 1;
          }
        }
        break;
      case 'search': // nothing in view: turn on the spot
        this.rot = this.dir;
        this.mot = 0;
        if (k !== null) {
          this.mode = 'react';
          this.timer = this.uniform(0.1, 0.3);
        }
        break;
      case 'react': // carries on for its reaction time, then stops
        if (this.timer <= 0) this.pause(0.1, 0.3);
        break;
      case 'orient': // turn on the spot toward the attended target
        if (k === null) {
          this.pause(0.1, 0.3);
        } else if (Math.abs(rel) <= this.aim) {
          this.rot = 0;
          this.mot = 0;
          this.mode = 'settle';
          this.timer = this.uniform(0.15, 0.5);
        } else {
          this.rot = rel > 0 ? -1 : 1;
          this.mot = 0;
          this.rate = Math.min(this.turnRate * 0.9, Math.abs(rel) / dt);
        }
        break;
      case 'settle': // stopped, then walks
        this.rot = 0;
        this.mot = 0;
        if (this.timer <= 0) {
          this.mode = 'run';
          this.mot = 1;
        }
        break;
      case 'run': // walk onto it, steering at 45 deg/s when it drifts more than 3 deg
        if (k === null) {
          this.mode = 'carry';
          this.timer = this.uniform(0.1, 0.3);
        } else {
          this.mot = 1;
          if (Math.abs(rel) > 3 * RAD) {
            this.rot = rel > 0 ? -1 : 1;
            this.rate = 45 * RAD;
          } else if (Math.abs(rel) < 1 * RAD) {
            this.rot = 0;
          }
        }
        break;
      case 'carry': // reached (the target is gone): carries on, then pauses
        if (this.timer <= 0) this.pause(0.25, 0.9);
        break;
      default:
        throw new Error(`expert: no mode ${this.mode}`);
    }
  }
}

// A seeded generator of uniform numbers in [0, 1) (mulberry32).
function seeded(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

module.exports = { Expert, seeded };
