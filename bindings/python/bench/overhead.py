"""Per-tick overhead of the Python binding against raw ctypes, in one run.

    python3 bindings/python/bench/overhead.py [--ticks N] [--rounds R] [--c ./c_tick]
                                              [--max-ratio X]

Two learners with the Task 1 channels, in observe mode and then in act
mode, each tick three pushes and a step: one through coil.Coil.push/step,
one through the same C functions called straight through ctypes (argtypes
set, the status checked, a decision struct made once).  Each round runs
both, back to back, in alternating order; the ratio is the median of the
rounds' ratios (a burst of load on a shared machine skews a round or two,
not the median), and the ns per tick are the fastest round's.
With --c PATH (bindings/bench/c_tick.c built), the same ticks in C too.
Prints ns per tick of each and their ratio; exits 1 when a ratio is over
--max-ratio (if given).
"""

import argparse
import ctypes
import os
import statistics
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import coil  # noqa: E402
from coil import _capi  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEMO = os.path.join(HERE, "..", "..", "..", "examples", "demo", "task1_demo.txt")


def channels():
    return [coil.Action("rotation", [-1, 0, 1], rest=0), coil.Action("motion", [-1, 0, 1], rest=0),
            coil.Perception("bearing", [-1, 0, 1, 100], role="event", initial=100)]


def demo():
    ticks = []
    with open(DEMO) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                ticks.append(tuple(float(x) for x in line.split()))
    return ticks


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--ticks", type=int, default=600)
    parser.add_argument("--rounds", type=int, default=41)
    parser.add_argument("--c", help="bindings/bench/c_tick.c, built")
    parser.add_argument("--max-ratio", type=float)
    options = parser.parse_args()
    c = {}
    if options.c:
        lines = subprocess.run([options.c, DEMO, str(options.ticks), str(options.rounds)],
                               check=True, capture_output=True, text=True).stdout.split("\n")
        c = {mode: float(ns) for mode, ns in (line.split() for line in lines if line.strip())}
    lib = coil.load()
    ticks = demo()
    values = [ticks[i % len(ticks)][1:] for i in range(options.ticks)]
    results = {}
    for mode in (coil.Mode.OBSERVE, coil.Mode.ACT):
        binding, raw = coil.Coil(channels()), coil.Coil(channels())
        if mode == coil.Mode.ACT:
            for learner in (binding, raw):
                for t, r, m, b in ticks:
                    learner.push(0, r)
                    learner.push(1, m)
                    learner.push(2, b)
                    learner.step(t)
                learner.mode = mode
        push, step = lib.coil_channel_push, lib.coil_step
        h = raw.handle
        actions = (ctypes.c_double * 2)()
        decision = _capi.coil_decision(struct_size=ctypes.sizeof(_capi.coil_decision),
                                       actions=actions, actions_capacity=2)
        pointer = ctypes.byref(decision)
        clock = {"binding": 1000.0, "raw": 1000.0}

        def run_binding():
            t = clock["binding"]
            for r, m, b in values:
                t += 0.1
                binding.push("rotation", r)
                binding.push("motion", m)
                binding.push("bearing", b)
                binding.step(t)
            clock["binding"] = t

        def run_raw():
            t = clock["raw"]
            for r, m, b in values:
                t += 0.1
                if push(h, 0, r) or push(h, 1, m) or push(h, 2, b) or step(h, t, pointer):
                    raise RuntimeError(lib.coil_error_get(h))
            clock["raw"] = t

        samples = {"binding": [], "raw": []}
        for i in range(options.rounds):
            for name, fn in (("binding", run_binding), ("raw", run_raw))[::1 if i % 2 else -1]:
                start = time.perf_counter_ns()
                fn()
                samples[name].append((time.perf_counter_ns() - start) / options.ticks)
        b, r = min(samples["binding"]), min(samples["raw"])
        ratio = statistics.median(x / y for x, y in zip(samples["binding"], samples["raw"]))
        results[mode.name.lower()] = ratio
        line = "%-7s push x3 + step: binding %6.0f ns/tick, raw ctypes %6.0f ns/tick, ratio %.2f" % (
            mode.name.lower(), b, r, ratio)
        if mode.name.lower() in c:
            ns = c[mode.name.lower()]
            line += "; C %.0f ns/tick: binding - C = %.0f ns/tick" % (ns, b - ns)
        print(line)
        binding.close()
        raw.close()
    worst = max(results.values())
    if options.max_ratio is not None and worst > options.max_ratio:
        print("ratio %.2f is over --max-ratio %.2f" % (worst, options.max_ratio))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
