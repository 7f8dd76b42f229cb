#!/usr/bin/env python3
"""Writes fuzz_actors' seeds (tests/fuzz/fuzz_actors.cpp's byte format) into
CORPUS/fuzz_actors/: a README-like demonstration under each no-match
policy, then actor 0 pushing, stepping and querying in lockstep with the
learner, and every other operation with good and bad operands.

    python3 tests/fuzz/make_actor_seeds.py tests/fuzz/corpus
"""
import os
import sys


def enc(rot, mot, bear, seen=0):
    """One demonstration tick: label indices of rotation, motion, bearing, seen."""
    return rot + 3 * mot + 9 * bear + 36 * seen


def demonstration():
    """Search clockwise, see the item on a side, stop, turn to it, walk onto it."""
    out = []
    for rep in range(12):
        side = 2 if rep % 2 else 0
        out += [enc(1, 1, 3)] * 3 + [enc(2, 1, 3)] * 6 + [enc(1, 1, side)] * 2
        out += [enc(side, 1, side)] * 6 + [enc(1, 1, 1)] * 2 + [enc(1, 2, 1)] * 8 + [enc(1, 2, 3)]
    return out


def ops(kinds):
    """(operation, argument) pairs; actor 0 for all but make/destroy."""
    out = []
    for i, (kind, arg) in enumerate(kinds):
        out += [kind * 5 + (1 + i % 4 if kind == 0 else 0), arg]
    return out


def main():
    corpus = os.path.join(sys.argv[1] if len(sys.argv) > 1 else "tests/fuzz/corpus",
                          "fuzz_actors")
    os.makedirs(corpus, exist_ok=True)
    demo = demonstration()
    ticks = len(demo) // 2
    walk = []
    for i in range(60):  # push a bearing, step 0.1 s on, query
        walk += [(1, 2 + 6 * (2 + i % 4)), (2, 1), (4, i % 12)]
    other = [(0, 3), (0, 8), (1, 5), (2, 2), (3, 15), (3, 14), (5, 0), (2, 3), (6, 1), (6, 0),
             (4, 9), (1, 0), (1, 6)]
    seeds = {
        "readme_none": [0, 7, ticks] + demo[:2 * ticks] + ops(walk),
        "readme_hold": [1, 9, ticks] + demo[:2 * ticks] + ops(walk + other),
        "readme_random": [2, 0x5E, ticks] + demo[:2 * ticks] + ops(other + walk),
        "nothing_learned_random": [2, 3, 0] + ops(walk[:30] + other),
    }
    for name, data in seeds.items():
        with open(os.path.join(corpus, name), "wb") as f:
            f.write(bytes(data))
    print("make_actor_seeds: wrote %d seeds into %s" % (len(seeds), corpus))


if __name__ == "__main__":
    main()
