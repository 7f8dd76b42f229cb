"""Tests of the Python binding over the real shared library."""

import gc
import math
import os
import sys
import tracemalloc
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import coil  # noqa: E402

coil.load(os.environ.get("COIL_LIBRARY") or None)

HERE = os.path.dirname(os.path.abspath(__file__))
DEMO = os.path.join(HERE, "..", "..", "..", "examples", "demo", "task1_demo.txt")


def task1_channels():
    return [
        coil.Action("rotation", [-1, 0, 1], rest=0),
        coil.Action("motion", [-1, 0, 1], rest=0),
        coil.Perception("bearing", [-1, 0, 1, 100], role=coil.Role.EVENT, initial=100),
    ]


def feed_demo(learner, until=None):
    with open(DEMO) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                t, rotation, motion, bearing = (float(x) for x in line.split())
                if until is not None and t > until:
                    break
                learner.push("rotation", rotation)
                learner.push("motion", motion)
                learner.push("bearing", bearing)
                learner.step(t)


class Basics(unittest.TestCase):
    def test_version(self):
        self.assertEqual(coil.version() // 10000, 1)
        self.assertRegex(coil.version_string(), r"^1\.\d+\.\d+")

    def test_config_defaults_come_from_the_library(self):
        config = coil.Config()
        self.assertEqual(config.stm_capacity, 25)  # DESIGN.md default
        config = coil.Config(stm_capacity=7, no_match_policy=coil.NoMatch.HOLD)
        self.assertEqual(config.stm_capacity, 7)
        self.assertEqual(config.no_match_policy, coil.NoMatch.HOLD)
        self.assertNotIn("kappa", config.as_dict())  # experimental, not a stable field
        self.assertEqual(config.get_experimental("kappa"), 1.0)
        with self.assertRaises(TypeError):
            coil.Config(no_such_field=1)
        with self.assertRaises(TypeError):
            coil.Config(kappa=1.0)
        with self.assertRaises(AttributeError):
            config.no_such_field = 1

    def test_enums_by_name_read_back_as_enums(self):
        config = coil.Config(conflict_rule="narrowest", no_match_policy="HOLD", mi_measure=0)
        self.assertIs(config.conflict_rule, coil.ConflictRule.NARROWEST)
        self.assertIs(config.no_match_policy, coil.NoMatch.HOLD)
        self.assertIs(config.mi_measure, coil.MiMeasure.BITS)
        self.assertIs(coil.Config().conflict_rule, coil.ConflictRule.NARROWEST)  # the default
        self.assertIs(coil.Config().expectation_fallback, True)
        config.conflict_rule = "highest_mi"
        self.assertIs(config.conflict_rule, coil.ConflictRule.HIGHEST_MI)
        with self.assertRaises(ValueError) as cm:
            coil.Config(conflict_rule="widest")
        self.assertIn("conflict_rule='widest'", str(cm.exception))
        self.assertIn("narrowest", str(cm.exception))
        with self.assertRaises(TypeError):
            coil.Config(stm_capacity="many")
        config = coil.Config(experimental={"item_prototype": "centroid"})
        self.assertIs(config.get_experimental("item_prototype"), coil.Prototype.CENTROID)
        p = coil.Perception("bearing", [0, 1], role="segment", initial=0, scale="nominal")
        self.assertIs(p.role, coil.Role.SEGMENT)
        self.assertIs(p.scale, coil.Scale.NOMINAL)
        with coil.Coil([coil.Action("a", [0, 1]), p]) as learner:
            learner.mode = "act"
            self.assertIs(learner.mode, coil.Mode.ACT)

    def test_errors_name_the_keyword(self):
        with self.assertRaises(TypeError) as cm:
            coil.Action("rotation", [-1, 0, 1], intial=0)
        self.assertIn("coil.Action('rotation') got an unexpected keyword argument 'intial'",
                      str(cm.exception))
        self.assertNotIn("_Channel", str(cm.exception))
        with self.assertRaises(TypeError) as cm:
            coil.Perception("bearing", [0, 1], rest=0)
        self.assertIn("coil.Perception('bearing') got an unexpected keyword argument 'rest'",
                      str(cm.exception))
        with self.assertRaises(TypeError) as cm:
            coil.Config(stm_capacty=3)
        self.assertIn("coil.Config() got an unexpected keyword argument 'stm_capacty'",
                      str(cm.exception))
        with self.assertRaises(TypeError) as cm:  # 0 is not a label: initial is required
            coil.Perception("bearing", [-1, 1, 100])
        self.assertIn("missing keyword argument 'initial'", str(cm.exception))
        self.assertNotIn("rest", str(cm.exception))
        with self.assertRaises(TypeError) as cm:
            coil.Action("speed", [1, 2])
        self.assertIn("missing keyword argument 'rest'", str(cm.exception))
        with self.assertRaises(ValueError) as cm:
            coil.Perception("bearing", [-1, 0, 1, 100], initial=5)
        self.assertIn("initial=5 is not one of its labels", str(cm.exception))
        self.assertEqual(coil.Perception("p", [-1, 0, 1]).initial, 0.0)  # 0 is a label

    def test_load_takes_a_path(self):
        lib = coil.load()
        self.assertIs(coil.load(lib._name), lib)
        with self.assertRaises(RuntimeError):
            coil.load("/nowhere/libcoil.so.1")

    def test_experimental_knobs(self):
        config = coil.Config(experimental={"kappa": 2.5,
                                           "item_prototype": coil.Prototype.CENTROID})
        self.assertEqual(config.get_experimental("kappa"), 2.5)
        self.assertEqual(config.experimental_dict()["item_prototype"], coil.Prototype.CENTROID)
        config.set_experimental(coil.Experimental.MI_SMOOTHING, coil.Smoothing.SUPPORT)
        self.assertEqual(config.get_experimental("mi_smoothing"), coil.Smoothing.SUPPORT)
        with self.assertRaises(coil.CoilError) as cm:
            config.set_experimental("skip_universal_categories", 2)
        self.assertEqual(cm.exception.status, coil.Status.INVALID_ARGUMENT)
        self.assertIn("COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES", cm.exception.message)
        with self.assertRaises(AttributeError):
            config.set_experimental("no_such_knob", 1)
        with coil.Coil(task1_channels(), config) as learner:  # accepted by coil_create
            feed_demo(learner)

    def test_create_failure_raises_with_last_error(self):
        with self.assertRaises(coil.CoilError) as cm:
            coil.Coil([coil.Action("", [-1, 0, 1], rest=0),
                       coil.Perception("p", [0, 1], initial=0)])
        self.assertLess(cm.exception.status, 0)
        self.assertIsInstance(cm.exception.status, coil.Status)
        self.assertTrue(cm.exception.message)
        self.assertIn(cm.exception.message, str(cm.exception))

    def test_feature_helpers(self):
        self.assertAlmostEqual(coil.wrap_angle(3 * math.pi), math.pi)
        self.assertEqual(coil.turn(0.0, -0.5, 0.1, 0.1), 1.0)  # clockwise
        self.assertEqual(coil.turn(0.0, 0.5, 0.1, 0.1), -1.0)
        self.assertEqual(coil.motion(1.0, 0.0, 1.0, 0.0, 0.01, 0.5), 1.0)
        self.assertEqual(coil.motion(0.0, 0.0, 1.0, 0.0, 0.01, 0.5), 0.0)
        cone = dict(half_angle=1.0, ahead_half_angle=0.1)
        self.assertEqual(coil.bearing(0, 0, 0, [(10, 0)], **cone), (coil.Bearing.AHEAD, 0))
        self.assertEqual(coil.bearing(0, 0, 0, [(10, -5)], **cone),
                         (coil.Bearing.CLOCKWISE, 0))
        self.assertEqual(coil.bearing(0, 0, 0, [(-10, 0)], **cone), (coil.Bearing.NONE, None))
        self.assertEqual(coil.bearing(0, 0, 0, [], **cone), (coil.Bearing.NONE, None))


class Instance(unittest.TestCase):
    def setUp(self):
        self.learner = coil.Coil(task1_channels())

    def tearDown(self):
        self.learner.close()

    def test_channels(self):
        names = [c.name for c in self.learner.channels]
        self.assertEqual(names, ["rotation", "motion", "bearing"])
        self.assertEqual(self.learner.channels[2].kind, coil.Kind.PERCEPTION)
        self.assertEqual(self.learner.channels[2].labels, (-1.0, 0.0, 1.0, 100.0))
        self.assertEqual(self.learner.channel_index("motion"), 1)
        with self.assertRaises(coil.CoilError) as cm:
            self.learner.channel_index("nope")
        self.assertEqual(cm.exception.status, coil.Status.UNKNOWN_CHANNEL)

    def test_push_errors_carry_the_sentence(self):
        with self.assertRaises(coil.CoilError) as cm:
            self.learner.push("rotation", 0.5)
        self.assertEqual(cm.exception.status, coil.Status.BAD_VALUE)
        self.assertEqual(cm.exception.message, self.learner.last_error)
        self.assertTrue(cm.exception.message)
        with self.assertRaises(coil.CoilError) as cm:
            self.learner.push(17, 0)
        self.assertEqual(cm.exception.status, coil.Status.UNKNOWN_CHANNEL)

    def test_step_and_timestamps(self):
        d = self.learner.step(0.0)
        self.assertEqual(d.outcome, coil.Outcome.NONE)  # observe mode
        with self.assertRaises(coil.CoilError) as cm:
            self.learner.step(0.0)
        self.assertEqual(cm.exception.status, coil.Status.TIMESTAMP)
        with self.assertRaises(coil.CoilError):
            self.learner.step(float("nan"))

    def test_mode(self):
        self.assertEqual(self.learner.mode, coil.Mode.OBSERVE)
        self.learner.mode = coil.Mode.ACT
        self.assertEqual(self.learner.mode, coil.Mode.ACT)
        with self.assertRaises(coil.CoilError):
            self.learner.mode = 7

    def test_query_and_policy_shape(self):
        feed_demo(self.learner)
        self.learner.mode = coil.Mode.ACT
        policy = self.learner.policy()
        self.assertEqual(list(policy), [(-1.0,), (0.0,), (1.0,), (100.0,)])
        for state, row in policy.items():
            self.assertEqual(list(row.actions), ["rotation", "motion"])
            self.assertIsInstance(row.outcome, coil.Outcome)
            d = self.learner.query(state).copy()
            self.assertEqual(d.actions, row.actions)
            self.assertEqual(d.item_id, row.item_id)
            self.assertEqual(self.learner.query({"bearing": state[0]}), d)
            if row.item_id is None:
                self.assertEqual(row.mutual_information, 0.0)
        with self.assertRaises(coil.CoilError) as cm:
            self.learner.query([0, 0])
        self.assertEqual(cm.exception.status, coil.Status.WRONG_LENGTH)
        with self.assertRaises(coil.CoilError):
            self.learner.query([0.5])

    def test_items_and_stats(self):
        feed_demo(self.learner)
        self.learner.mode = coil.Mode.ACT
        items = self.learner.items()
        self.assertEqual(len(items), self.learner.item_count())
        for item in items:
            self.assertIsInstance(item.kind, coil.ItemKind)
            self.assertTrue(set(item.a_span) <= {"rotation", "motion"})
            self.assertTrue(set(item.p_span) <= {"bearing"})
            self.assertTrue(set(item.prototype) <= set(item.a_span) | set(item.p_span))
            self.assertGreaterEqual(item.id, 1)
            self.assertEqual(self.learner.find_item(item.id), item)
        with self.assertRaises(coil.CoilError) as cm:
            self.learner.item(len(items))
        self.assertEqual(cm.exception.status, coil.Status.OUT_OF_RANGE)
        with self.assertRaises(coil.CoilError) as cm:
            self.learner.find_item(coil.NO_ITEM)
        self.assertEqual(cm.exception.status, coil.Status.NOT_FOUND)
        stats = self.learner.stats()
        self.assertGreater(stats.ticks, 0)

    def test_clock_restarts(self):
        feed_demo(self.learner)
        with self.assertRaises(coil.CoilError) as cm:
            self.learner.step(0.0)
        self.assertEqual(cm.exception.status, coil.Status.TIMESTAMP)
        self.assertIn("coil_clock_reset", cm.exception.message)
        self.learner.reset_clock()
        self.learner.step(0.0)
        self.learner.mode = coil.Mode.ACT  # a switch restarts it too
        self.learner.step(0.0)
        self.assertEqual(self.learner.stats().clock_resets, 2)

    def test_label_names(self):
        channels = [coil.Action("rotation", [-1, 0, 1], rest=0,
                                label_names=["anticlockwise", "none", "clockwise"]),
                    coil.Perception("bearing", [-1, 0, 1, 100], initial=100)]
        with coil.Coil(channels) as learner:
            self.assertEqual(learner.channels[0].label_names,
                             ("anticlockwise", "none", "clockwise"))
            self.assertIsNone(learner.channels[1].label_names)

    def test_act_mode_step_decides(self):
        feed_demo(self.learner)
        self.learner.mode = coil.Mode.ACT
        self.learner.push("bearing", 100)
        d = self.learner.step(1000.0)
        self.assertNotEqual(d.outcome, coil.Outcome.NONE)
        self.assertEqual(list(d.actions), ["rotation", "motion"])

    def test_confidence_and_handing_back(self):
        feed_demo(self.learner)
        self.learner.mode = coil.Mode.ACT
        row = self.learner.policy()[(0.0,)]
        self.assertTrue(0.0 < row.confidence < 1.0)
        self.assertEqual(self.learner.query([0]).confidence, row.confidence)
        self.assertEqual(self.learner.query([0]).copy().confidence, row.confidence)
        with coil.Coil(task1_channels(), coil.Config(handback_below=1.0)) as unsure:
            feed_demo(unsure)
            unsure.mode = coil.Mode.ACT
            unsure.push("bearing", 0)
            d = unsure.step(1000.0)
            self.assertIs(d.outcome, coil.Outcome.HANDED_BACK)
            self.assertEqual(d.confidence, row.confidence)
            self.assertFalse(d.surprise)  # a first decision has nothing to check
            kept = d.copy()
            self.assertEqual((kept.expected_item_id, kept.surprise), (d.expected_item_id, False))
            if d.expected_item_id is not None:
                self.assertIs(unsure.find_item(d.expected_item_id).kind, coil.ItemKind.EXPECTATION)
            self.assertEqual(unsure.stats().handbacks, 1)
        with self.assertRaises(coil.CoilError) as cm:
            coil.Coil(task1_channels(), coil.Config(handback_below=2.0))
        self.assertIn("handback_below", cm.exception.message)

    def test_tree_decisions_name_their_leaf(self):
        # The first 8 s of the demonstration: a few candidates (the tree waits
        # for mtm_min of them, lowered here) and no item (none can clear an
        # mi_threshold of 2), so the SVII-A tree decides every state, each
        # from its leaf.
        config = coil.Config(no_match_policy="tree", mtm_min=2, mi_threshold=2.0)
        with coil.Coil(task1_channels(), config) as tree:
            feed_demo(tree, until=8.0)
            tree.mode = coil.Mode.ACT
            leaves = set()
            for bearing in (-1, 0, 1, 100):
                d = tree.query([bearing])
                self.assertIs(d.outcome, coil.Outcome.TREE)
                self.assertIsNone(d.item_id)
                self.assertGreaterEqual(d.tree_leaf, 1)
                self.assertTrue(0 < d.tree_leaf_agreeing <= d.tree_leaf_cases)
                self.assertTrue(0.0 < d.confidence < 1.0)
                kept = d.copy()
                self.assertEqual((kept.tree_leaf, kept.tree_leaf_cases, kept.tree_leaf_agreeing),
                                 (d.tree_leaf, d.tree_leaf_cases, d.tree_leaf_agreeing))
                leaves.add(d.tree_leaf)
            self.assertGreater(len(leaves), 1)
        feed_demo(self.learner)
        self.learner.mode = coil.Mode.ACT
        d = self.learner.query([0])
        self.assertEqual((d.tree_leaf, d.tree_leaf_cases, d.tree_leaf_agreeing), (None, 0.0, 0.0))

    def test_step_and_query_reuse_the_decision(self):
        feed_demo(self.learner)
        self.learner.mode = coil.Mode.ACT
        first = self.learner.query([1])
        kept = first.copy()
        second = self.learner.query([-1])
        self.assertIs(first, second)
        self.assertEqual(kept.actions["rotation"], 1.0)
        self.assertEqual(second.actions["rotation"], -1.0)
        mine = self.learner.decision()
        self.assertIs(self.learner.query([1], into=mine), mine)
        self.assertEqual(mine.actions["rotation"], 1.0)
        self.assertEqual(second.actions["rotation"], -1.0)
        self.learner.push("bearing", 0)
        self.assertIs(self.learner.step(2000.0, into=mine), mine)
        self.assertEqual(dict(mine.actions), {"rotation": 0.0, "motion": 1.0})
        self.assertIs(mine.outcome, coil.Outcome.MATCHED)
        self.assertIn("MATCHED", repr(mine))

    def test_hot_path_makes_no_objects(self):
        feed_demo(self.learner)
        self.learner.mode = coil.Mode.ACT
        state, named = [0.0], {"bearing": 0.0}
        bearings = [-1.0, 0.0, 1.0, 100.0]

        def run(t0):
            for i in range(2000):
                self.learner.push("bearing", bearings[i % 4])
                self.learner.push(0, 0)
                self.learner.step(t0 + i * 0.1)
                state[0] = bearings[(i + 1) % 4]
                self.learner.query(state)
                named["bearing"] = bearings[(i + 2) % 4]
                self.learner.query(named)

        run(1000.0)
        gc.collect()
        tracemalloc.start()
        try:
            before = tracemalloc.take_snapshot()
            run(2000.0)
            after = tracemalloc.take_snapshot()
        finally:
            tracemalloc.stop()
        # A buffer or a result made per call would be 2000 blocks or more
        # (12000 calls); the interpreter's own caches are a few.
        grown = [s for s in after.compare_to(before, "lineno")
                 if s.count_diff >= 10 and "coil" in s.traceback[0].filename]
        self.assertEqual(grown, [], "memory the binding kept over 2000 ticks")

    def test_close(self):
        self.learner.close()
        self.learner.close()  # twice is fine
        with self.assertRaises(ValueError):
            self.learner.step(1.0)
        self.assertIn("closed", repr(self.learner))

    def test_raw_handle(self):
        self.assertIsInstance(self.learner.handle, int)
        self.assertNotEqual(self.learner.handle, 0)


class Lifetime(unittest.TestCase):
    def test_context_manager_and_gc(self):
        with coil.Coil(task1_channels()) as learner:
            learner.step(0.0)
        self.assertIn("closed", repr(learner))
        for _ in range(100):  # dropped without close(): __del__ destroys
            coil.Coil(task1_channels())
        gc.collect()

    def test_log_callback_is_kept_alive(self):
        seen = []
        learner = coil.Coil(task1_channels(), log=lambda level, msg: seen.append((level, msg)),
                            log_level=coil.LogLevel.DEBUG)
        gc.collect()
        feed_demo(learner)
        learner.mode = coil.Mode.ACT
        learner.close()
        for level, msg in seen:
            self.assertIsInstance(msg, str)

    def test_a_closed_instance_says_so(self):
        learner = coil.Coil(task1_channels())
        learner.close()
        for call in (lambda: learner.push("rotation", 0), lambda: learner.push(0, 0),
                     lambda: learner.step(1.0), lambda: learner.query([0])):
            with self.assertRaises(ValueError):
                call()

    def test_memory_estimate(self):
        self.assertGreater(coil.Coil.memory_estimate(task1_channels()), 0)


class ModelFiles(unittest.TestCase):
    def test_round_trip_gives_the_same_decisions(self):
        import tempfile
        with coil.Coil(task1_channels()) as learner:
            feed_demo(learner)
            data = learner.save()
            self.assertIsInstance(data, bytes)
            self.assertGreater(len(data), 0)
            with tempfile.TemporaryDirectory() as d:
                path = os.path.join(d, "model.coil")
                self.assertEqual(learner.save(path), data)
                with open(path, "rb") as f:
                    self.assertEqual(f.read(), data)
                from_file = coil.Coil.load(path)
            from_bytes = coil.Coil.load(data, task1_channels())
            for other in (from_bytes, from_file):
                self.assertEqual([c.name for c in other.channels],
                                 ["rotation", "motion", "bearing"])
                for state in ([-1], [0], [1], [100]):
                    self.assertEqual(other.query(state).copy(), learner.query(state).copy())
                self.assertEqual(other.save(), data)
                other.close()

    def test_refusals_raise_with_the_sentence(self):
        with coil.Coil(task1_channels()) as learner:
            data = bytearray(learner.save())
        data[len(data) // 2] ^= 0x40
        with self.assertRaises(coil.CoilError) as cm:
            coil.Coil.load(data)
        self.assertEqual(cm.exception.status, coil.Status.BAD_MODEL)
        self.assertIn("coil_load", str(cm.exception))
        other = [coil.Action("spin", [-1, 0, 1], rest=0)] + task1_channels()[1:]
        with coil.Coil(task1_channels()) as learner:
            with self.assertRaises(coil.CoilError) as cm:
                coil.Coil.load(learner.save(), other)
            self.assertEqual(cm.exception.status, coil.Status.MODEL_SCHEMA)
            with self.assertRaises(coil.CoilError) as cm:
                learner.save(os.path.join("no-such-dir", "model.coil"))
            self.assertEqual(cm.exception.status, coil.Status.IO)
        with self.assertRaises(coil.CoilError) as cm:
            coil.Coil.load(os.path.join("no-such-dir", "model.coil"))
        self.assertEqual(cm.exception.status, coil.Status.IO)
        with self.assertRaises(TypeError):
            coil.Coil.load(12)


class ModelsAndActors(unittest.TestCase):
    """One model, many actors (docs/ACTORS.md)."""

    def test_actors_decide_as_the_learner(self):
        config = coil.Config(no_match_policy=coil.NoMatch.RANDOM)
        with coil.Coil(task1_channels(), config) as learner:
            feed_demo(learner)
            learner.mode = "act"  # which files the last A-event: then the snapshot
            model = coil.Model(learner)
            loaded = coil.Model.load(learner.save())
            self.assertEqual(model.channels, ("rotation", "motion", "bearing"))
            self.assertEqual(model.channel_index("bearing"), 2)
            self.assertEqual(loaded.item_count, model.item_count)
            self.assertGreater(model.actor_bytes, 0)
            seed = config.seed  # the learner's: an actor seeded so draws as it does
            a, b = model.actor(seed), loaded.actor(seed)
            self.assertEqual(model.actor_count, 1)
            for i, bearing in enumerate([-1, 0, 0, 1, 100, -1, 1]):
                self.assertEqual(learner.query([bearing]).copy(), a.query([bearing]).copy())
                learner.push("bearing", bearing)
                a.push("bearing", bearing)
                b.push(2, bearing)
                d = learner.step(50.0 + i / 10).copy()
                self.assertEqual(d, a.step(50.0 + i / 10).copy())
                self.assertEqual(d, b.step(50.0 + i / 10).copy())
            with self.assertRaises(coil.CoilError) as e:
                a.push("rotation", 1)
            self.assertEqual(e.exception.status, coil.Status.INVALID_ARGUMENT)
            self.assertIn("action channel", e.exception.message)
            with self.assertRaises(coil.CoilError) as e:
                a.step(0.0)
            self.assertIn("does not increase", e.exception.message)
            with self.assertRaises(coil.CoilError) as e:
                model.close()  # an actor is open
            self.assertIn("live actors", e.exception.message)
            a.close()
            b.close()
            model.close()
            loaded.close()
            with self.assertRaises(ValueError):
                a.step(1.0)


if __name__ == "__main__":
    unittest.main()
