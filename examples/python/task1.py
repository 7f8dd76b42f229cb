"""Minimal libcoil from Python: watch the Task 1 demonstration with the
defaults, print the learned policy (expected.txt, exactly).
Run: PYTHONPATH=bindings/python python3 examples/python/task1.py"""

import os
import sys

import coil

OUTCOME = ["none", "matched", "repeated", "no match", "random", "held"]
demo = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "demo", "task1_demo.txt")

with coil.Coil([
        coil.Action("rotation", [-1, 0, 1], rest=0),
        coil.Action("motion", [-1, 0, 1], rest=0),
        coil.Perception("bearing", [-1, 0, 1, 100], role=coil.Role.EVENT, initial=100),
]) as learner:
    with open(demo) as f:
        for line in f:
            fields = line.split()
            if len(fields) != 4 or line.startswith("#"):
                continue
            t, *values = (float(x) for x in fields)
            for channel, value in enumerate(values):
                learner.push(channel, value)
            learner.step(t)
    learner.mode = coil.Mode.ACT
    for (bearing,), row in learner.policy().items():
        print("bearing=%g -> rotation=%g motion=%g (%s, item %d, I=%.2f)" % (
            bearing, row.actions["rotation"], row.actions["motion"], OUTCOME[row.outcome],
            0 if row.item_id is None else row.item_id, row.mutual_information))
