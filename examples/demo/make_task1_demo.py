"""Writes examples/demo/task1_demo.txt: the Task 1 demonstration every
example learns from, 60 s of a scripted expert at 10 Hz.

    python3 examples/demo/make_task1_demo.py > examples/demo/task1_demo.txt

The expert is the one in examples/readme/main.c (the README's example), with
the same seed and the same random numbers, so it makes the same 600 ticks:
with nothing in view it looks, then searches turning clockwise; when an item
comes into view it stops, turns toward it until it is ahead, stops, and
walks onto it.  Every action is held for several ticks, and every hold's
length, and the side an item appears on, is drawn from a linear
congruential generator with a fixed seed: the file never changes (a test,
example_demo_generator, regenerates it and compares).
"""

TICKS = 600  # 60 s at 10 Hz
state = 1  # the generator's seed


def between(lo, hi):
    """A number in [lo, hi]: the C example's LCG (Numerical Recipes')."""
    global state
    state = (state * 1664525 + 1013904223) & 0xFFFFFFFF
    return lo + (state >> 16) % (hi - lo + 1)


ticks = []


def hold(n, rotation, motion, bearing):
    """The expert holds rotation and motion for n ticks while the bearing is bearing."""
    for _ in range(n):
        if len(ticks) < TICKS:
            ticks.append((rotation, motion, bearing))


while len(ticks) < TICKS:  # one item: find it, turn toward it, walk onto it
    hold(between(2, 4), 0, 0, 100)  # nothing in view: a look round
    hold(between(4, 10), 1, 0, 100)  # search, turning clockwise
    side = 1 if between(0, 1) else -1  # an item comes into view on one side
    hold(between(0, 1), 1, 0, side)  # still turning: the reaction time
    hold(between(1, 3), 0, 0, side)  # stop
    hold(between(4, 8), side, 0, side)  # turn toward it
    hold(between(0, 1), side, 0, 0)  # it is ahead: the reaction time
    hold(between(1, 3), 0, 0, 0)  # stop
    hold(between(5, 15), 0, 1, 0)  # walk onto it
    hold(between(0, 1), 0, 1, 100)  # reached: it is gone

print("""\
# Task 1 demonstration, shared by every example: 60 s of a scripted expert
# at 10 Hz, written by examples/demo/make_task1_demo.py (do not edit).
# One tick per line: t rotation motion bearing.
# rotation, motion: -1, 0, 1 (rest 0); bearing: -1 anticlockwise, 0 ahead,
# 1 clockwise, 100 nothing visible (the value before the first tick).
# t rotation motion bearing""")
for k, (rotation, motion, bearing) in enumerate(ticks):
    print("%.1f %d %d %d" % (k / 10, rotation, motion, bearing))
