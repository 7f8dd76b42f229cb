"""libcoil for Python: learn a task by watching an expert play it.

    import coil

    learner = coil.Coil([
        coil.Action("rotation", [-1, 0, 1], rest=0),
        coil.Action("motion", [-1, 0, 1], rest=0),
        coil.Perception("bearing", [-1, 0, 1, 100], role=coil.Role.EVENT, initial=100),
    ])
    learner.push("rotation", 1)
    learner.step(0.0)
    ...
    learner.mode = coil.Mode.ACT
    for state, row in learner.policy().items(): ...

A thin layer over the C API through ctypes (see coil._capi for how the
shared library is found).  Every failed call raises CoilError carrying the
status and the library's coil_error_get() sentence.  As in C, one Coil
instance belongs to one thread at a time; distinct instances are
independent.
"""

import ctypes
import enum
import math
from dataclasses import dataclass, field
from typing import Dict, Optional, Sequence, Tuple

from . import _capi

__all__ = [
    "Action", "Bearing", "Coil", "CoilError", "Config", "ConflictRule", "Decision", "Experimental",
    "Item", "ItemKind", "Kind", "Limit", "LogLevel", "MiMeasure", "Mode", "NO_ITEM", "NoMatch",
    "Outcome", "Perception", "PolicyRow", "Prototype", "Role", "Scale", "Smoothing", "Stats",
    "Status", "bearing", "motion", "turn", "version", "version_string", "wrap_angle",
]

_lib = _capi.load()


# ------------------------------------------------------------------
# Enumerations (values pinned to the header; tests/test_header.py checks).
# ------------------------------------------------------------------
class Status(enum.IntEnum):
    OK = 0
    NULL_ARGUMENT = -1
    STRUCT_SIZE = -2
    INVALID_ARGUMENT = -3
    OUT_OF_MEMORY = -4
    UNKNOWN_CHANNEL = -5
    BAD_VALUE = -6
    TIMESTAMP = -7
    BUFFER_TOO_SMALL = -8
    WRONG_LENGTH = -9
    OUT_OF_RANGE = -10
    INTERNAL = -11
    NOT_FOUND = -12


class Limit(enum.IntEnum):
    """The header's COIL_MAX_* limits."""
    CHANNELS = 64
    LABELS = 255
    NAME_BYTES = 255
    LABEL_NAMES_BYTES = 65536
    STRUCT_SIZE = 4096
    POLICY_ROWS = 1048576


NO_ITEM = 0  # COIL_NO_ITEM: item ids count up from 1


class Kind(enum.IntEnum):
    ACTION = 0
    PERCEPTION = 1


class Role(enum.IntEnum):
    EVENT = 0
    SEGMENT = 1


class Scale(enum.IntEnum):
    ORDINAL = 0
    NOMINAL = 1


class Mode(enum.IntEnum):
    OBSERVE = 0
    ACT = 1


class NoMatch(enum.IntEnum):
    NONE = 0
    HOLD = 1
    RANDOM = 2


class MiMeasure(enum.IntEnum):
    BITS = 0
    NORMALISED_MIN = 1


class ConflictRule(enum.IntEnum):
    HIGHEST_MI = 0
    MOST_SPECIFIC = 1
    NARROWEST = 2


class ItemKind(enum.IntEnum):
    NONE = -1
    MOTIVATION = 0
    EXPECTATION = 1


class Outcome(enum.IntEnum):
    NONE = 0
    MATCHED = 1
    REPEATED = 2
    NO_MATCH = 3
    RANDOM = 4
    HELD = 5


class LogLevel(enum.IntEnum):
    DEBUG = 0
    INFO = 1
    WARNING = 2


class Bearing(enum.IntEnum):
    ANTICLOCKWISE = -1
    AHEAD = 0
    CLOCKWISE = 1
    NONE = 100


# Experimental (coil/coil_experimental.h): research knobs outside the ABI
# promise.  Their numbers, names and ranges may change in any release.
class Experimental(enum.IntEnum):
    """The knobs of Config(experimental={...}); may change in any release."""
    KAPPA = 1000
    MI_SMOOTHING = 1001
    SKIP_UNIVERSAL_CATEGORIES = 1002
    ITEM_PROTOTYPE = 1003


class Smoothing(enum.IntEnum):
    """Values of Experimental.MI_SMOOTHING (may change in any release)."""
    GLOBAL = 0
    SUPPORT = 1


class Prototype(enum.IntEnum):
    """Values of Experimental.ITEM_PROTOTYPE (may change in any release)."""
    SEED = 0
    CENTROID = 1
    MAJORITY = 2


def _enum(cls, value):
    try:
        return cls(value)
    except ValueError:  # a value from a newer library
        return value


# ------------------------------------------------------------------
# Errors.
# ------------------------------------------------------------------
class CoilError(Exception):
    """A failed libcoil call: .status (Status) and .message (coil_error_get)."""

    def __init__(self, status, message, function=None):
        self.status = _enum(Status, status)
        self.message = message
        self.function = function
        name = self.status.name if isinstance(self.status, Status) else str(status)
        text = "%s: %s" % (name, message) if message else name
        super().__init__("%s: %s" % (function, text) if function else text)


def _check(status, handle, function):
    if status != 0:
        raise CoilError(status, _lib.coil_error_get(handle).decode("utf-8", "replace"),
                        function)


def version() -> int:
    """The library's version number, major * 10000 + minor * 100 + patch."""
    return _lib.coil_version_get()


def version_string() -> str:
    return _lib.coil_version_get_string().decode()


# ------------------------------------------------------------------
# Configuration.
# ------------------------------------------------------------------
class Config:
    """The instance parameters, starting from coil_config_init's defaults.

    Config(stm_capacity=30, no_match_policy=coil.NoMatch.HOLD); attributes
    read and write the fields of coil_config (the allocator, the log
    callback and the private experimental storage are not exposed: pass
    log= to Coil).  Research knobs of coil/coil_experimental.h, which may
    change in any release: Config(experimental={"kappa": 1.0}) or
    config.set_experimental("item_prototype", coil.Prototype.CENTROID),
    with the names of Experimental in lower case.
    """

    FIELDS = tuple(n for n, _ in _capi.coil_config._fields_ if n not in (
        "struct_size", "allocator", "log", "log_user", "log_level", "experimental"))
    EXPERIMENTAL = tuple(k.name.lower() for k in Experimental)

    def __init__(self, experimental=None, **fields):
        raw = _capi.coil_config()
        _check(_lib.coil_config_init(ctypes.byref(raw), ctypes.sizeof(raw)), None,
               "coil_config_init")
        object.__setattr__(self, "_raw", raw)
        for name, value in fields.items():
            setattr(self, name, value)
        for name, value in (experimental or {}).items():
            self.set_experimental(name, value)

    def __getattr__(self, name):
        if name in Config.FIELDS:
            return getattr(self._raw, name)
        raise AttributeError(name)

    def __setattr__(self, name, value):
        if name not in Config.FIELDS:
            raise AttributeError("coil.Config has no field %r" % name)
        setattr(self._raw, name, int(value) if isinstance(value, (bool, enum.IntEnum)) else value)

    @staticmethod
    def _knob(name):
        if isinstance(name, Experimental):
            return name
        try:
            return Experimental[str(name).upper()]
        except KeyError:
            raise AttributeError("coil.Config has no experimental knob %r (%s)" % (
                name, ", ".join(Config.EXPERIMENTAL))) from None

    def set_experimental(self, name, value):
        """Set a research knob (coil_config_set_experimental; may change in any release)."""
        knob = Config._knob(name)
        _check(_lib.coil_config_set_experimental(ctypes.byref(self._raw), int(knob),
                                                 float(value)), None,
               "coil_config_set_experimental")

    def get_experimental(self, name) -> float:
        knob = Config._knob(name)
        out = ctypes.c_double()
        _check(_lib.coil_config_get_experimental(ctypes.byref(self._raw), int(knob),
                                                 ctypes.byref(out)), None,
               "coil_config_get_experimental")
        return out.value

    def as_dict(self) -> Dict[str, object]:
        """The stable fields (experimental knobs: experimental_dict)."""
        return {n: getattr(self._raw, n) for n in Config.FIELDS}

    def experimental_dict(self) -> Dict[str, float]:
        return {n: self.get_experimental(n) for n in Config.EXPERIMENTAL}

    def __repr__(self):
        return "coil.Config(%s)" % ", ".join("%s=%r" % kv for kv in self.as_dict().items())


# ------------------------------------------------------------------
# Channels.
# ------------------------------------------------------------------
class _Channel:
    kind = None

    def __init__(self, name: str, labels: Sequence[float], *, scale=None, snap=None, weight=None,
                 label_names: Optional[Sequence[str]] = None):
        self.name = name
        self.labels = tuple(float(x) for x in labels)
        self.scale = scale
        self.snap = snap
        self.weight = weight
        self.label_names = tuple(label_names) if label_names is not None else None
        self._rest = None
        self._role = None

    def _to_c(self, keep):
        d = _capi.coil_channel_def()
        _check(_lib.coil_channel_def_init(ctypes.byref(d), ctypes.sizeof(d)), None,
               "coil_channel_def_init")
        d.kind = int(self.kind)
        name = self.name.encode("utf-8")
        labels = (ctypes.c_double * len(self.labels))(*self.labels)
        keep += [name, labels]
        d.name = name
        d.labels = labels
        d.label_count = len(self.labels)
        if self.label_names is not None:
            encoded = [s.encode("utf-8") for s in self.label_names]
            names = (ctypes.c_char_p * len(encoded))(*encoded)
            keep += [encoded, names]
            d.label_names = names
        for attr, value in (("rest", self._rest), ("role", self._role), ("scale", self.scale),
                            ("snap", self.snap), ("weight", self.weight)):
            if value is not None:
                setattr(d, attr, float(value) if attr in ("rest", "weight") else int(value))
        return d


class Action(_Channel):
    """An action channel; rest is the "not doing this" label."""

    kind = Kind.ACTION

    def __init__(self, name, labels, *, rest=None, **kw):
        super().__init__(name, labels, **kw)
        self._rest = rest

    rest = property(lambda self: self._rest)

    def __repr__(self):
        return "coil.Action(%r, %r, rest=%r)" % (self.name, list(self.labels), self._rest)


class Perception(_Channel):
    """A perception channel; initial is its value before the first push."""

    kind = Kind.PERCEPTION

    def __init__(self, name, labels, *, role=None, initial=None, **kw):
        super().__init__(name, labels, **kw)
        self._role = role
        self._rest = initial

    role = property(lambda self: self._role)
    initial = property(lambda self: self._rest)

    def __repr__(self):
        return "coil.Perception(%r, %r, role=%r, initial=%r)" % (
            self.name, list(self.labels), self._role, self._rest)


def _defs(channels, keep):
    defs = [c._to_c(keep) for c in channels]
    array = (_capi.coil_channel_def * len(defs))(*defs)
    keep.append(array)
    return array, len(defs)


# ------------------------------------------------------------------
# Value types.
# ------------------------------------------------------------------
@dataclass(frozen=True)
class Decision:
    outcome: Outcome
    item_id: Optional[int]         # None when no item was used
    item_kind: Optional[ItemKind]
    mutual_information: float
    actions: Dict[str, float]      # action channel name -> label, in order


@dataclass(frozen=True)
class PolicyRow:
    actions: Dict[str, float]
    outcome: Outcome
    item_id: Optional[int]
    mutual_information: float
    runner_up_actions: Dict[str, float]
    runner_up_item_id: Optional[int]
    runner_up_mutual_information: float


@dataclass(frozen=True)
class Item:
    id: int
    kind: ItemKind
    support: int
    a_span: Tuple[str, ...]        # channel names in the A-span
    p_span: Tuple[str, ...]
    radius_a: float
    radius_p: float
    mutual_information: float
    created_at: float
    prototype: Dict[str, float]    # channel -> the prototype's value, spanned channels only


@dataclass(frozen=True)
class ChannelInfo:
    index: int
    name: str
    kind: Kind
    labels: Tuple[float, ...]
    label_names: Optional[Tuple[str, ...]] = None  # None when declared without names


Stats = dataclass(frozen=True)(type("Stats", (), {
    "__annotations__": {n: int for n, _ in _capi.coil_stats._fields_
                        if n not in ("struct_size", "reserved0")},
    "__doc__": "Counters since the instance was made (coil_stats).",
}))


def _id(value):
    return None if value == NO_ITEM else value


def _index(value):
    return None if value < 0 else value


# ------------------------------------------------------------------
# The learner.
# ------------------------------------------------------------------
class Coil:
    """One libcoil instance (coil_t).  Use as a context manager or call close()."""

    def __init__(self, channels, config: Optional[Config] = None, *, log=None,
                 log_level=LogLevel.INFO):
        config = config if config is not None else Config()
        raw = _capi.coil_config.from_buffer_copy(config._raw)
        self._log = None
        if log is not None:
            def trampoline(_user, level, message):
                log(_enum(LogLevel, level), message.decode("utf-8", "replace"))
            self._log = _capi.coil_log_fn(trampoline)  # kept alive with the instance
            raw.log = self._log
            raw.log_level = int(log_level)
        keep = []
        defs, count = _defs(channels, keep)
        handle = ctypes.c_void_p()
        self._handle = None
        _check(_lib.coil_create(ctypes.byref(raw), defs, count, ctypes.byref(handle)), None,
               "coil_create")
        self._handle = handle
        self.channels = tuple(self._channel_info(i) for i in range(self._count()))
        self._actions = tuple(c.name for c in self.channels if c.kind == Kind.ACTION)
        self._perceptions = tuple(c.name for c in self.channels if c.kind == Kind.PERCEPTION)

    @staticmethod
    def memory_estimate(channels, config: Optional[Config] = None) -> int:
        """Bytes coil_create would ask the allocator for."""
        config = config if config is not None else Config()
        keep = []
        defs, count = _defs(channels, keep)
        out = ctypes.c_uint64()
        _check(_lib.coil_memory_estimate(ctypes.byref(config._raw), defs, count,
                                         ctypes.byref(out)), None, "coil_memory_estimate")
        return out.value

    # -- lifetime ------------------------------------------------------
    def close(self):
        """Destroy the instance; further calls raise ValueError."""
        if self._handle is not None:
            handle, self._handle = self._handle, None
            _lib.coil_destroy(handle)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        if getattr(self, "_handle", None) is not None:
            self.close()

    @property
    def handle(self) -> int:
        """The raw coil_t* as an integer address (still owned by this object)."""
        return self._h().value

    @property
    def last_error(self) -> str:
        return _lib.coil_error_get(self._h()).decode("utf-8", "replace")

    def _h(self):
        if self._handle is None:
            raise ValueError("coil: the instance is closed")
        return self._handle

    # -- channels ------------------------------------------------------
    def _count(self):
        n = ctypes.c_uint32()
        _check(_lib.coil_channel_count(self._h(), ctypes.byref(n)), self._handle,
               "coil_channel_count")
        return n.value

    def _channel_info(self, index):
        h = self._h()
        kind, count = ctypes.c_int32(), ctypes.c_uint32()
        _check(_lib.coil_channel_get_kind(h, index, ctypes.byref(kind)), h,
               "coil_channel_get_kind")
        _check(_lib.coil_channel_get_label_count(h, index, ctypes.byref(count)), h,
               "coil_channel_get_label_count")
        name = ctypes.c_char_p()
        _check(_lib.coil_channel_get_name(h, index, ctypes.byref(name)), h, "coil_channel_get_name")
        labels = (ctypes.c_double * count.value)()
        _check(_lib.coil_channel_get_labels(h, index, labels, count.value, ctypes.byref(count)), h,
               "coil_channel_get_labels")
        names = []
        for k in range(count.value):
            label_name = ctypes.c_char_p()
            _check(_lib.coil_channel_get_label_name(h, index, k, ctypes.byref(label_name)), h,
                   "coil_channel_get_label_name")
            if label_name.value is not None:
                names.append(label_name.value.decode("utf-8"))
        return ChannelInfo(index, name.value.decode("utf-8"), _enum(Kind, kind.value),
                           tuple(labels[:count.value]), tuple(names) if names else None)

    def channel_index(self, name: str) -> int:
        out = ctypes.c_uint32()
        _check(_lib.coil_channel_find(self._h(), name.encode("utf-8"), ctypes.byref(out)),
               self._handle, "coil_channel_find")
        return out.value

    def _index(self, channel):
        return self.channel_index(channel) if isinstance(channel, str) else int(channel)

    # -- the tick ------------------------------------------------------
    def push(self, channel, value: float):
        """Set a channel (name or index) for the tick being built."""
        h = self._h()
        _check(_lib.coil_channel_push(h, self._index(channel), float(value)), h,
               "coil_channel_push")

    def step(self, timestamp: float) -> Decision:
        """Close the tick starting at timestamp; in act mode, the decision."""
        h = self._h()
        raw, buf = self._decision_buffer()
        _check(_lib.coil_step(h, float(timestamp), ctypes.byref(raw)), h, "coil_step")
        return self._decision(raw, buf)

    @property
    def mode(self) -> Mode:
        out = ctypes.c_int32()
        _check(_lib.coil_mode_get(self._h(), ctypes.byref(out)), self._handle, "coil_mode_get")
        return _enum(Mode, out.value)

    @mode.setter
    def mode(self, mode):
        """Switching mode also restarts the clock (coil_mode_set)."""
        h = self._h()
        _check(_lib.coil_mode_set(h, int(mode)), h, "coil_mode_set")

    def reset_clock(self):
        """The next step may carry any finite timestamp (coil_clock_reset)."""
        h = self._h()
        _check(_lib.coil_clock_reset(h), h, "coil_clock_reset")

    # -- what was learned ----------------------------------------------
    def query(self, perception) -> Decision:
        """The act-mode decision for a state: a sequence with one label per
        perception channel (declaration order), or a dict name -> label."""
        if isinstance(perception, dict):
            perception = [perception[n] for n in self._perceptions]
        values = (ctypes.c_double * len(perception))(*[float(x) for x in perception])
        h = self._h()
        raw, buf = self._decision_buffer()
        _check(_lib.coil_query(h, values, len(perception), ctypes.byref(raw)), h, "coil_query")
        return self._decision(raw, buf)

    def policy(self) -> Dict[Tuple[float, ...], PolicyRow]:
        """The whole policy: perception labels (a tuple, one per perception
        channel) -> PolicyRow, in odometer order."""
        h = self._h()
        t = _capi.coil_policy_table(struct_size=ctypes.sizeof(_capi.coil_policy_table))
        status = _lib.coil_policy_get(h, ctypes.byref(t))
        if status not in (0, Status.BUFFER_TOO_SMALL):
            _check(status, h, "coil_policy_get")
        rows, pc, ac = t.row_count, t.perception_count, t.action_count
        perception = (ctypes.c_double * max(1, rows * pc))()
        actions = (ctypes.c_double * max(1, rows * ac))()
        runner = (ctypes.c_double * max(1, rows * ac))()
        mi = (ctypes.c_double * max(1, rows))()
        runner_mi = (ctypes.c_double * max(1, rows))()
        outcome = (ctypes.c_int32 * max(1, rows))()
        item = (ctypes.c_uint32 * max(1, rows))()
        runner_item = (ctypes.c_uint32 * max(1, rows))()
        t.row_capacity = rows
        t.perception, t.actions, t.runner_up_actions = perception, actions, runner
        t.mutual_information, t.runner_up_mutual_information = mi, runner_mi
        t.outcome, t.item_id, t.runner_up_item_id = outcome, item, runner_item
        if rows:
            _check(_lib.coil_policy_get(h, ctypes.byref(t)), h, "coil_policy_get")
        table = {}
        for r in range(t.row_count):
            key = tuple(perception[r * pc:(r + 1) * pc])
            table[key] = PolicyRow(
                actions=dict(zip(self._actions, actions[r * ac:(r + 1) * ac])),
                outcome=_enum(Outcome, outcome[r]),
                item_id=_id(item[r]),
                mutual_information=mi[r],
                runner_up_actions=dict(zip(self._actions, runner[r * ac:(r + 1) * ac])),
                runner_up_item_id=_id(runner_item[r]),
                runner_up_mutual_information=runner_mi[r])
        return table

    def item_count(self) -> int:
        out = ctypes.c_uint32()
        _check(_lib.coil_item_count(self._h(), ctypes.byref(out)), self._handle,
               "coil_item_count")
        return out.value

    def item(self, index: int) -> Item:
        """Item `index` of LTM (0 = the oldest held): a snapshot order that a
        later step may shift; follow an item by its id (find_item)."""
        h = self._h()
        return self._item(lambda info: _lib.coil_item_get(h, index, info), "coil_item_get")

    def find_item(self, item_id: int) -> Item:
        """The item with this id; CoilError (Status.NOT_FOUND) once LTM no longer holds it."""
        h = self._h()
        return self._item(lambda info: _lib.coil_item_find(h, item_id, info), "coil_item_find")

    def _item(self, read, function):
        h = self._h()
        n = len(self.channels)
        values = (ctypes.c_double * max(1, n))()
        info = _capi.coil_item_info(struct_size=ctypes.sizeof(_capi.coil_item_info),
                                    prototype=values, prototype_capacity=n)
        _check(read(ctypes.byref(info)), h, function)
        names = [c.name for c in self.channels]
        count = min(info.prototype_count, n)
        return Item(id=info.id, kind=_enum(ItemKind, info.kind), support=info.support,
                    a_span=tuple(nm for i, nm in enumerate(names) if info.a_span >> i & 1),
                    p_span=tuple(nm for i, nm in enumerate(names) if info.p_span >> i & 1),
                    radius_a=info.radius_a, radius_p=info.radius_p,
                    mutual_information=info.mutual_information, created_at=info.created_at,
                    prototype={names[i]: values[i] for i in range(count)
                               if not math.isnan(values[i])})

    def items(self):
        """All of LTM, oldest first."""
        return [self.item(i) for i in range(self.item_count())]

    def stats(self) -> "Stats":
        h = self._h()
        raw = _capi.coil_stats(struct_size=ctypes.sizeof(_capi.coil_stats))
        _check(_lib.coil_stats_get(h, ctypes.byref(raw)), h, "coil_stats_get")
        return Stats(**{n: getattr(raw, n) for n in Stats.__annotations__})

    # -- helpers -------------------------------------------------------
    def _decision_buffer(self):
        n = len(self._actions)
        buf = (ctypes.c_double * max(1, n))()
        raw = _capi.coil_decision(struct_size=ctypes.sizeof(_capi.coil_decision), actions=buf,
                                  actions_capacity=n)
        return raw, buf

    def _decision(self, raw, buf):
        count = min(raw.action_count, len(self._actions))
        return Decision(outcome=_enum(Outcome, raw.outcome), item_id=_id(raw.item_id),
                        item_kind=None if raw.item_kind < 0 else _enum(ItemKind, raw.item_kind),
                        mutual_information=raw.mutual_information,
                        actions=dict(zip(self._actions[:count], buf[:count])))

    def __repr__(self):
        if self._handle is None:
            return "<coil.Coil closed>"
        return "<coil.Coil %s>" % ", ".join(c.name for c in self.channels)


# ------------------------------------------------------------------
# Feature extraction helpers (DESIGN.md step 1).  Radians, anticlockwise.
# ------------------------------------------------------------------
def _feature(fn, name, *args):
    out = ctypes.c_double()
    _check(fn(*[float(a) for a in args], ctypes.byref(out)), None, name)
    return out.value


def wrap_angle(angle: float) -> float:
    """angle wrapped into (-pi, pi]."""
    return _feature(_lib.coil_feature_wrap_angle, "coil_feature_wrap_angle", angle)


def turn(heading_before, heading_after, dt, dead_band) -> float:
    """1 clockwise, -1 anticlockwise, 0 within the dead band (rad/s)."""
    return _feature(_lib.coil_feature_classify_turn, "coil_feature_classify_turn", heading_before, heading_after,
                    dt, dead_band)


def motion(dx, dy, dt, heading, dead_band, forward_half_angle) -> float:
    """0 still, 1 forward, -1 other than forward."""
    return _feature(_lib.coil_feature_classify_motion, "coil_feature_classify_motion", dx, dy, dt, heading,
                    dead_band, forward_half_angle)


def bearing(x, y, heading, targets, *, half_angle, ahead_half_angle, range=0.0):
    """(label, index) of the visible target nearest the centre of view;
    targets is a sequence of (x, y); index is None when none is visible."""
    cone = _capi.coil_view_cone(struct_size=ctypes.sizeof(_capi.coil_view_cone),
                                half_angle=half_angle, ahead_half_angle=ahead_half_angle,
                                range=range)
    flat = [float(c) for xy in targets for c in xy]
    xy = (ctypes.c_double * max(1, len(flat)))(*flat)
    label, index = ctypes.c_double(), ctypes.c_int32()
    _check(_lib.coil_feature_classify_bearing(float(x), float(y), float(heading), ctypes.byref(cone), xy,
                                     len(flat) // 2, ctypes.byref(label), ctypes.byref(index)),
           None, "coil_feature_classify_bearing")
    return label.value, _index(index.value)
