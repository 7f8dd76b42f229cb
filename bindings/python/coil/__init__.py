"""libcoil for Python: learn a task by watching an expert play it.

    import coil

    learner = coil.Coil([
        coil.Action("rotation", [-1, 0, 1], rest=0),
        coil.Action("motion", [-1, 0, 1], rest=0),
        coil.Perception("bearing", [-1, 0, 1, 100], role="event", initial=100),
    ], coil.Config(conflict_rule="narrowest"))
    learner.push("rotation", 1)
    learner.step(0.0)
    ...
    learner.mode = coil.Mode.ACT
    for state, row in learner.policy().items(): ...

A thin layer over the C API through ctypes (coil._capi holds the
declarations).  The shared library is the one given to coil.load(path), else
$COIL_LIBRARY, else libcoil.so.1 through the dynamic loader; it is loaded on
first use when coil.load was not called.  Every failed call raises CoilError
carrying the status and the library's coil_error_get() sentence.  As in C,
one Coil instance belongs to one thread at a time; distinct instances are
independent.

Hot path: push, step and query make no ctypes buffer and no result object.
step and query return the learner's own Decision, whose fields read the C
decision of the last step or query (decision.copy() keeps one), or fill the
Decision given as `into` (learner.decision() makes one).
"""

import ctypes
import enum
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Dict, Optional, Sequence, Tuple

from . import _capi

__all__ = [
    "Action", "Actor", "Bearing", "ChannelInfo", "Coil", "CoilError", "Config", "ConflictRule", "Decision",
    "Experimental", "Item", "ItemKind", "Kind", "Limit", "LogLevel", "MiMeasure", "Mode", "Model",
    "NO_ITEM", "NoMatch", "Outcome", "Perception", "PolicyRow", "Prototype", "Recurrence", "Role",
    "Scale",
    "Smoothing", "Stats", "Status", "bearing", "load", "motion", "turn", "version",
    "version_string", "wrap_angle",
]

_lib = None  # the loaded library (ctypes.CDLL), set by load()


def load(path: Optional[str] = None):
    """Load the shared library: `path` (a file path, or a name the dynamic
    loader finds), else $COIL_LIBRARY, else libcoil.so.1.  Called by itself
    on first use; a second call with another path raises RuntimeError.
    Returns the ctypes.CDLL."""
    global _lib
    if _lib is not None:
        if path is not None and path != _lib._name:
            raise RuntimeError("coil.load: the library is loaded already (%s), not %s"
                               % (_lib._name, path))
        return _lib
    _lib = _capi.load(path)
    return _lib


def _need():
    return _lib if _lib is not None else load()


# ------------------------------------------------------------------
# Enumerations, from the header's constants (coil/_decls.py, generated).
# ------------------------------------------------------------------
def _group(name, prefix, doc, extra=None):
    members = dict(extra or {})
    members.update((k[len(prefix):], v) for k, v in _capi.CONSTANTS.items() if k.startswith(prefix))
    cls = enum.IntEnum(name, members, module=__name__)
    cls.__doc__ = doc
    return cls


Status = _group("Status", "COIL_ERR_", "coil_status values (COIL_OK, COIL_ERR_*).", {"OK": 0})
Limit = _group("Limit", "COIL_MAX_", "The header's COIL_MAX_* limits.")
Kind = _group("Kind", "COIL_KIND_", "Channel kinds (COIL_KIND_*).")
Role = _group("Role", "COIL_ROLE_", "Perception channel roles (COIL_ROLE_*).")
Scale = _group("Scale", "COIL_SCALE_", "Channel scales (COIL_SCALE_*).")
Mode = _group("Mode", "COIL_MODE_", "Modes (COIL_MODE_*).")
NoMatch = _group("NoMatch", "COIL_NO_MATCH_", "No-match policies (COIL_NO_MATCH_*).")
MiMeasure = _group("MiMeasure", "COIL_MI_", "What the MI filter maximises (COIL_MI_*).")
ConflictRule = _group("ConflictRule", "COIL_CONFLICT_", "How matching items rank (COIL_CONFLICT_*).")
ItemKind = _group("ItemKind", "COIL_ITEM_", "Item kinds (COIL_ITEM_*).")
Outcome = _group("Outcome", "COIL_OUTCOME_", "Decision outcomes (COIL_OUTCOME_*).")
LogLevel = _group("LogLevel", "COIL_LOG_", "Log levels (COIL_LOG_*).")
Bearing = _group("Bearing", "COIL_BEARING_", "The bearing helper's labels (COIL_BEARING_*).")
RecordingEntry = _group("RecordingEntry", "COIL_RECORDING_",
                        "What coil_recording_reader_next read (COIL_RECORDING_*).")
NO_ITEM = _capi.CONSTANTS["COIL_NO_ITEM"]  # item ids count up from 1
# Experimental (coil/coil_experimental.h): research knobs outside the ABI
# promise.  Their numbers, names and ranges may change in any release.
Experimental = _group("Experimental", "COIL_EXPERIMENTAL_",
                      "The knobs of Config(experimental={...}); may change in any release.")
Smoothing = _group("Smoothing", "COIL_SMOOTHING_",
                   "Values of Experimental.MI_SMOOTHING (may change in any release).")
Prototype = _group("Prototype", "COIL_PROTOTYPE_",
                   "Values of Experimental.ITEM_PROTOTYPE (may change in any release).")
Recurrence = _group("Recurrence", "COIL_RECURRENCE_",
                    "Values of Experimental.RECURRENCE (may change in any release).")


def _enum(cls, value):
    """A value the library wrote, as `cls` when it is one of its members."""
    try:
        return cls(value)
    except ValueError:  # a value from a newer library
        return value


def _member(cls, value, where, keyword):
    """A value the user wrote for `keyword` (a member, its name in any case,
    or its number) as `cls`; ValueError naming `where` and `keyword` otherwise."""
    if isinstance(value, cls):
        return value
    if isinstance(value, str):
        try:
            return cls[value.upper()]
        except KeyError:
            pass
    elif isinstance(value, (int, float)) and not isinstance(value, bool) and value == int(value):
        try:
            return cls(int(value))
        except ValueError:
            pass
    raise ValueError("%s: %s=%r is not a coil.%s (%s)" % (
        where, keyword, value, cls.__name__, ", ".join(m.name.lower() for m in cls)))


def _unexpected(public, keyword, accepted):
    return TypeError("%s got an unexpected keyword argument %r (it takes %s)" % (
        public, keyword, ", ".join(accepted)))


# ------------------------------------------------------------------
# Errors.
# ------------------------------------------------------------------
class CoilError(Exception):
    """A failed libcoil call: .status (Status), .message (coil_error_get)
    and .function (the C function)."""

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
    return _need().coil_version_get()


def version_string() -> str:
    return _need().coil_version_get_string().decode()


# ------------------------------------------------------------------
# Configuration.
# ------------------------------------------------------------------
class Config:
    """The instance parameters, starting from coil_config_init's defaults.

    Config(stm_capacity=30, no_match_policy="hold"); attributes read and
    write the fields of coil_config (the allocator, the log callback and the
    private experimental storage are not exposed: pass log= to Coil).  The
    enumeration fields take a member, its name (any case) or its number and
    read back as the member: no_match_policy (NoMatch), mi_measure
    (MiMeasure), conflict_rule (ConflictRule); expectation_fallback reads
    back as a bool.  Research knobs of coil/coil_experimental.h, which may
    change in any release: Config(experimental={"kappa": 1.0}) or
    config.set_experimental("item_prototype", "centroid"), with the names of
    Experimental in lower case.
    """

    FIELDS = tuple(n for n, _ in _capi.coil_config._fields_ if n not in (
        "struct_size", "allocator", "log", "log_user", "log_level", "experimental"))
    ENUMS = {"no_match_policy": NoMatch, "mi_measure": MiMeasure, "conflict_rule": ConflictRule}
    BOOLS = ("expectation_fallback",)
    EXPERIMENTAL = tuple(k.name.lower() for k in Experimental)
    EXPERIMENTAL_ENUMS = {"mi_smoothing": Smoothing, "item_prototype": Prototype,
                          "recurrence": Recurrence}

    def __init__(self, experimental=None, **fields):
        raw = _capi.coil_config()
        _check(_need().coil_config_init(ctypes.byref(raw), ctypes.sizeof(raw)), None,
               "coil_config_init")
        object.__setattr__(self, "_raw", raw)
        for name, value in fields.items():
            if name not in Config.FIELDS:
                raise _unexpected("coil.Config()", name, Config.FIELDS + ("experimental",))
            self._set(name, value, "coil.Config()")
        for name, value in (experimental or {}).items():
            self.set_experimental(name, value)

    def _set(self, name, value, where):
        if name in Config.ENUMS:
            value = int(_member(Config.ENUMS[name], value, where, name))
        elif isinstance(value, bool):
            value = int(value)
        elif not isinstance(value, (int, float)):
            raise TypeError("%s: %s=%r is not a number" % (where, name, value))
        try:
            setattr(self._raw, name, value)
        except TypeError:
            raise TypeError("%s: %s=%r is not an integer" % (where, name, value)) from None

    def __getattr__(self, name):
        if name in Config.FIELDS:
            value = getattr(self._raw, name)
            if name in Config.ENUMS:
                return _enum(Config.ENUMS[name], value)
            if name in Config.BOOLS:
                return bool(value)
            return value
        raise AttributeError("coil.Config has no field %r" % name)

    def __setattr__(self, name, value):
        if name not in Config.FIELDS:
            raise AttributeError("coil.Config has no field %r" % name)
        self._set(name, value, "coil.Config")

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
        kind = Config.EXPERIMENTAL_ENUMS.get(knob.name.lower())
        if kind is not None:
            value = _member(kind, value, "coil.Config.set_experimental", knob.name.lower())
        _check(_need().coil_config_set_experimental(ctypes.byref(self._raw), int(knob),
                                                    float(value)), None,
               "coil_config_set_experimental")

    def get_experimental(self, name):
        """A knob's value: a float, or the member for mi_smoothing and item_prototype."""
        knob = Config._knob(name)
        out = ctypes.c_double()
        _check(_need().coil_config_get_experimental(ctypes.byref(self._raw), int(knob),
                                                    ctypes.byref(out)), None,
               "coil_config_get_experimental")
        kind = Config.EXPERIMENTAL_ENUMS.get(knob.name.lower())
        if kind is not None and out.value == int(out.value):
            return _enum(kind, int(out.value))
        return out.value

    def as_dict(self) -> Dict[str, object]:
        """The stable fields (experimental knobs: experimental_dict)."""
        return {n: getattr(self, n) for n in Config.FIELDS}

    def experimental_dict(self) -> Dict[str, object]:
        return {n: self.get_experimental(n) for n in Config.EXPERIMENTAL}

    def __repr__(self):
        return "coil.Config(%s)" % ", ".join("%s=%r" % kv for kv in self.as_dict().items())


# ------------------------------------------------------------------
# Channels.
# ------------------------------------------------------------------
class _Channel:
    kind = None
    _public = None
    _options = ()

    def __init__(self, name, labels, options):
        self.name = name
        self.labels = tuple(float(x) for x in labels)
        where = "%s(%r)" % (self._public, name)
        for keyword in options:
            if keyword not in self._options:
                raise _unexpected(where, keyword, self._options)
        self.scale = None if options.get("scale") is None else _member(
            Scale, options["scale"], where, "scale")
        self.snap = options.get("snap")
        self.weight = options.get("weight")
        names = options.get("label_names")
        self.label_names = tuple(names) if names is not None else None
        self._role = None
        self._rest = None

    def _rest_value(self, keyword, value):
        """The rest or initial label: given (a declared label), or 0 when
        omitted and 0 is a label; otherwise the keyword is required."""
        where = "%s(%r)" % (self._public, self.name)
        labels = ", ".join("%g" % x for x in self.labels)
        if value is None:
            if 0.0 in self.labels:
                return 0.0
            raise TypeError("%s: missing keyword argument %r (one of its labels: %s; 0, the "
                            "default, is not one)" % (where, keyword, labels))
        if float(value) not in self.labels:
            raise ValueError("%s: %s=%r is not one of its labels (%s)" % (
                where, keyword, value, labels))
        return float(value)

    def _to_c(self, keep):
        d = _capi.coil_channel_def()
        _check(_lib.coil_channel_def_init(ctypes.byref(d), ctypes.sizeof(d)), None,
               "coil_channel_def_init")
        d.kind = int(self.kind)
        name = self.name.encode("utf-8")
        labels = (ctypes.c_double * max(1, len(self.labels)))(*self.labels)
        keep += [name, labels]
        d.name = name
        d.labels = labels
        d.label_count = len(self.labels)
        if self.label_names is not None:
            encoded = [s.encode("utf-8") for s in self.label_names]
            names = (ctypes.c_char_p * max(1, len(encoded)))(*encoded)
            keep += [encoded, names]
            d.label_names = names
        for attr, value in (("rest", self._rest), ("role", self._role), ("scale", self.scale),
                            ("snap", self.snap), ("weight", self.weight)):
            if value is not None:
                setattr(d, attr, float(value) if attr in ("rest", "weight") else int(value))
        return d


class Action(_Channel):
    """An action channel: Action(name, labels, rest=, scale=, snap=, weight=,
    label_names=).  rest is the "not doing this" label; it may be omitted
    when 0 is a label (then it is 0)."""

    kind = Kind.ACTION
    _public = "coil.Action"
    _options = ("rest", "scale", "snap", "weight", "label_names")

    def __init__(self, name, labels, **options):
        super().__init__(name, labels, options)
        self._rest = self._rest_value("rest", options.get("rest"))

    rest = property(lambda self: self._rest)

    def __repr__(self):
        return "coil.Action(%r, %r, rest=%r)" % (self.name, list(self.labels), self._rest)


class Perception(_Channel):
    """A perception channel: Perception(name, labels, initial=, role=,
    scale=, snap=, weight=, label_names=).  initial is its value before the
    first push; it may be omitted when 0 is a label (then it is 0)."""

    kind = Kind.PERCEPTION
    _public = "coil.Perception"
    _options = ("initial", "role", "scale", "snap", "weight", "label_names")

    def __init__(self, name, labels, **options):
        super().__init__(name, labels, options)
        where = "%s(%r)" % (self._public, name)
        self._role = None if options.get("role") is None else _member(Role, options["role"],
                                                                       where, "role")
        self._rest = self._rest_value("initial", options.get("initial"))

    role = property(lambda self: self._role)
    initial = property(lambda self: self._rest)

    def __repr__(self):
        return "coil.Perception(%r, %r, role=%r, initial=%r)" % (
            self.name, list(self.labels), self._role, self._rest)


def _defs(channels, keep):
    defs = [c._to_c(keep) for c in channels]
    array = (_capi.coil_channel_def * max(1, len(defs)))(*defs)
    keep.append(array)
    return array, len(defs)


# ------------------------------------------------------------------
# Value types.
# ------------------------------------------------------------------
_OUTCOMES = {int(m): m for m in Outcome}
_ITEM_KINDS = {int(m): m for m in ItemKind if m >= 0}


class _Actions(Mapping):
    """A decision's actions: action channel name -> label, read from the
    decision's C buffer (a view: it follows the decision)."""

    __slots__ = ("_raw", "_buf", "_names", "_index")

    def __init__(self, raw, buf, names):
        self._raw, self._buf, self._names = raw, buf, names
        self._index = {n: i for i, n in enumerate(names)}

    def __getitem__(self, name):
        i = self._index[name]
        if i >= self._raw.action_count:
            raise KeyError(name)
        return self._buf[i]

    def __iter__(self):
        return iter(self._names[:self._raw.action_count])

    def __len__(self):
        return min(self._raw.action_count, len(self._names))

    def __repr__(self):
        return repr(dict(self))


class Decision:
    """A decision: outcome (Outcome), item_id (None when no item was used),
    item_kind (ItemKind or None), mutual_information, confidence (0..1,
    docs/API.md "Confidence"), expected_item_id and surprise (act mode,
    docs/API.md "Expectations"), tree_leaf, tree_leaf_cases and
    tree_leaf_agreeing (the SVII-A tree's leaf that decided and its evidence,
    docs/API.md "The SVII-A tree"; None, 0, 0 otherwise), actions (a mapping
    action channel name -> label, in declaration order).  Its fields read
    its C decision, so a learner's own Decision shows the last step or
    query; copy() gives one that keeps its values."""

    __slots__ = ("_raw", "_buf", "_ptr", "actions")

    def __init__(self, action_names):
        n = len(action_names)
        self._buf = (ctypes.c_double * max(1, n))()
        self._raw = _capi.coil_decision(struct_size=ctypes.sizeof(_capi.coil_decision),
                                        actions=self._buf, actions_capacity=n)
        self._ptr = ctypes.pointer(self._raw)
        self.actions = _Actions(self._raw, self._buf, tuple(action_names))

    @property
    def outcome(self):
        value = self._raw.outcome
        return _OUTCOMES.get(value, value)

    @property
    def item_id(self):
        value = self._raw.item_id
        return None if value == NO_ITEM else value

    @property
    def item_kind(self):
        value = self._raw.item_kind
        return None if value < 0 else _ITEM_KINDS.get(value, value)

    @property
    def mutual_information(self):
        return self._raw.mutual_information

    @property
    def confidence(self):
        return self._raw.confidence

    @property
    def expected_item_id(self):
        """Act mode: the Expectation item predicting what the action leads
        to, or None."""
        value = self._raw.expected_item_id
        return None if value == NO_ITEM else value

    @property
    def surprise(self):
        """Act mode: this new state is none that was predicted."""
        return bool(self._raw.surprise)

    @property
    def tree_leaf(self):
        """The SVII-A tree's leaf that decided (Outcome.TREE), numbered from
        1, or None."""
        value = self._raw.tree_leaf
        return None if value == 0 else value

    @property
    def tree_leaf_cases(self):
        """The weight of that leaf's cases (0 when the tree did not decide)."""
        return self._raw.tree_leaf_cases

    @property
    def tree_leaf_agreeing(self):
        """Of them, the weight of those proposing this decision's action."""
        return self._raw.tree_leaf_agreeing

    def copy(self) -> "Decision":
        """A Decision with this one's values, which no later call changes."""
        other = Decision(self.actions._names)
        ctypes.memmove(other._buf, self._buf, ctypes.sizeof(self._buf))
        for name in ("outcome", "item_id", "item_kind", "mutual_information", "confidence",
                     "expected_item_id", "surprise", "tree_leaf", "tree_leaf_cases",
                     "tree_leaf_agreeing", "action_count"):
            setattr(other._raw, name, getattr(self._raw, name))
        return other

    def _key(self):
        return (self.outcome, self.item_id, self.item_kind, self.mutual_information,
                self.confidence, dict(self.actions))

    def __eq__(self, other):
        return isinstance(other, Decision) and self._key() == other._key()

    __hash__ = None

    def __repr__(self):
        outcome = self.outcome
        return "coil.Decision(outcome=%s, item_id=%r, item_kind=%s, mutual_information=%r, " \
               "confidence=%r, actions=%r)" % (getattr(outcome, "name", outcome), self.item_id,
                                               getattr(self.item_kind, "name", self.item_kind),
                                               self.mutual_information, self.confidence,
                                               self.actions)


@dataclass(frozen=True)
class PolicyRow:
    actions: Dict[str, float]
    outcome: Outcome
    item_id: Optional[int]
    mutual_information: float
    runner_up_actions: Dict[str, float]
    runner_up_item_id: Optional[int]
    runner_up_mutual_information: float
    confidence: float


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
    """One libcoil instance (coil_t): Coil(channels, config=None, log=None,
    log_level=LogLevel.INFO).  Use as a context manager or call close()."""

    def __init__(self, channels, config: Optional[Config] = None, *, log=None,
                 log_level=LogLevel.INFO):
        lib = _need()
        self._handle = None
        self._hv = None
        self._index = {}
        config = config if config is not None else Config()
        if not isinstance(config, Config):
            raise TypeError("coil.Coil(config=%r): a coil.Config" % (config,))
        raw = _capi.coil_config.from_buffer_copy(config._raw)
        self._log = None
        if log is not None:
            def trampoline(_user, level, message):
                log(_enum(LogLevel, level), message.decode("utf-8", "replace"))
            self._log = _capi.coil_log_fn(trampoline)  # kept alive with the instance
            raw.log = self._log
            raw.log_level = int(_member(LogLevel, log_level, "coil.Coil()", "log_level"))
        keep = []
        defs, count = _defs(channels, keep)
        handle = ctypes.c_void_p()
        _check(lib.coil_create(ctypes.byref(raw), defs, count, ctypes.byref(handle)), None,
               "coil_create")
        self._adopt(handle)

    def _adopt(self, handle):
        lib = _lib
        self._handle = handle
        self._hv = handle.value
        self.channels = tuple(self._channel_info(i) for i in range(self._count()))
        self._actions = tuple(c.name for c in self.channels if c.kind == Kind.ACTION)
        self._perceptions = tuple(c.name for c in self.channels if c.kind == Kind.PERCEPTION)
        # Channel names and indices -> index, for push.
        self._index = {c.name: c.index for c in self.channels}
        self._index.update({c.index: c.index for c in self.channels})
        self._np = len(self._perceptions)
        self._state = (ctypes.c_double * (self._np + 1))()  # +1: a state too long
        self._out = Decision(self._actions)
        self._push = lib.coil_channel_push
        self._step = lib.coil_step
        self._query = lib.coil_query

    # -- model files (docs/FORMAT.md) ----------------------------------
    def save(self, path=None) -> bytes:
        """The model's bytes (coil_save).  With a path, also writes them to
        that file, replaced whole or not at all (coil_save_file)."""
        h = self._h()
        size = ctypes.c_uint64()
        status = _lib.coil_save(h, None, 0, ctypes.byref(size))
        if status not in (0, Status.BUFFER_TOO_SMALL):
            self._fail(status, "coil_save")
        buf = ctypes.create_string_buffer(max(1, size.value))
        _check(_lib.coil_save(h, buf, size.value, ctypes.byref(size)), h, "coil_save")
        if path is not None:
            _check(_lib.coil_save_file(h, os.fsencode(path)), h, "coil_save_file")
        return buf.raw[:size.value]

    @classmethod
    def load(cls, source, channels=None, *, log=None) -> "Coil":
        """A new instance from a model: bytes (coil_load) or a path
        (coil_load_file).  `channels` (as for Coil()) are the ones expected:
        a model declaring others raises CoilError MODEL_SCHEMA.  `log` as
        for Coil(); the log level is the saved one."""
        lib = _need()
        options = _capi.coil_load_options()
        _check(lib.coil_load_options_init(ctypes.byref(options), ctypes.sizeof(options)), None,
               "coil_load_options_init")
        keep = []
        if channels is not None:
            defs, count = _defs(channels, keep)
            options.channels = defs
            options.channel_count = count
        self = cls.__new__(cls)
        self._handle = None
        self._hv = None
        self._index = {}
        self._log = None
        if log is not None:
            def trampoline(_user, level, message):
                log(_enum(LogLevel, level), message.decode("utf-8", "replace"))
            self._log = _capi.coil_log_fn(trampoline)  # kept alive with the instance
            options.log = self._log
        handle = ctypes.c_void_p()
        if isinstance(source, (bytes, bytearray, memoryview)):
            data = bytes(source)
            _check(lib.coil_load(data, len(data), ctypes.byref(options), ctypes.byref(handle)),
                   None, "coil_load")
        elif isinstance(source, (str, os.PathLike)):
            _check(lib.coil_load_file(os.fsencode(source), ctypes.byref(options),
                                      ctypes.byref(handle)), None, "coil_load_file")
        else:
            raise TypeError("coil.Coil.load(%r): bytes or a path" % (source,))
        self._adopt(handle)
        return self

    @staticmethod
    def memory_estimate(channels, config: Optional[Config] = None) -> int:
        """Bytes coil_create would ask the allocator for."""
        lib = _need()
        config = config if config is not None else Config()
        keep = []
        defs, count = _defs(channels, keep)
        out = ctypes.c_uint64()
        _check(lib.coil_memory_estimate(ctypes.byref(config._raw), defs, count,
                                        ctypes.byref(out)), None, "coil_memory_estimate")
        return out.value

    # -- lifetime ------------------------------------------------------
    def close(self):
        """Destroy the instance; further calls raise ValueError."""
        if self._handle is not None:
            handle, self._handle, self._hv = self._handle, None, None
            self._index = {}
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
        """coil_error_get: the sentence of the last failed call on this instance."""
        return _lib.coil_error_get(self._h()).decode("utf-8", "replace")

    def _h(self):
        if self._handle is None:
            raise ValueError("coil: the instance is closed")
        return self._handle

    def _fail(self, status, function):
        self._h()
        _check(status, self._handle, function)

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
        labels = (ctypes.c_double * max(1, count.value))()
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
        """The 0-based index of the channel called `name` (coil_channel_find)."""
        out = ctypes.c_uint32()
        _check(_lib.coil_channel_find(self._h(), str(name).encode("utf-8"), ctypes.byref(out)),
               self._handle, "coil_channel_find")
        return out.value

    # -- the tick ------------------------------------------------------
    def push(self, channel, value: float):
        """Set a channel (name or 0-based index) for the tick being built."""
        try:
            status = self._push(self._hv, self._index[channel], value)
        except KeyError:
            self._h()
            if isinstance(channel, str):
                self.channel_index(channel)  # raises UNKNOWN_CHANNEL with the sentence
            status = _lib.coil_channel_push(self._hv, int(channel) & 0xFFFFFFFF, float(value))
        except ctypes.ArgumentError:
            raise TypeError("coil.Coil.push(%r, %r): the value must be a number" % (
                channel, value)) from None
        if status:
            self._fail(status, "coil_channel_push")

    def step(self, timestamp: float, into: Optional[Decision] = None) -> Decision:
        """Close the tick starting at timestamp.  Returns the learner's
        Decision (outcome NONE in observe mode), or fills and returns `into`."""
        d = self._out if into is None else into
        try:
            status = self._step(self._hv, timestamp, d._ptr)
        except ctypes.ArgumentError:
            raise TypeError("coil.Coil.step(%r): the timestamp must be a number" % (
                timestamp,)) from None
        if status:
            self._fail(status, "coil_step")
        return d

    def decision(self) -> Decision:
        """A new Decision to pass as step(t, into=) or query(state, into=)."""
        return Decision(self._actions)

    @property
    def mode(self) -> Mode:
        """Mode.OBSERVE or Mode.ACT; set it with a member or a name ("act")."""
        out = ctypes.c_int32()
        _check(_lib.coil_mode_get(self._h(), ctypes.byref(out)), self._handle, "coil_mode_get")
        return _enum(Mode, out.value)

    @mode.setter
    def mode(self, mode):
        """Switching mode also restarts the clock (coil_mode_set)."""
        h = self._h()
        value = mode if isinstance(mode, int) and not isinstance(mode, Mode) else int(
            _member(Mode, mode, "coil.Coil", "mode"))
        _check(_lib.coil_mode_set(h, value), h, "coil_mode_set")

    def reset_clock(self):
        """The next step may carry any finite timestamp (coil_clock_reset)."""
        h = self._h()
        _check(_lib.coil_clock_reset(h), h, "coil_clock_reset")

    # -- what was learned ----------------------------------------------
    def query(self, perception, into: Optional[Decision] = None) -> Decision:
        """The act-mode decision for a state: a sequence with one label per
        perception channel (declaration order), or a dict name -> label.
        Returns the learner's Decision, or fills and returns `into`."""
        state = self._state
        if isinstance(perception, dict):
            n = self._np
            try:
                for i, name in enumerate(self._perceptions):
                    state[i] = perception[name]
            except KeyError as e:
                raise KeyError("coil.Coil.query: the state has no value for %s" % e) from None
        else:
            n = len(perception)
            for i in range(min(n, self._np + 1)):
                state[i] = perception[i]
            n = min(n, self._np + 1)
        d = self._out if into is None else into
        status = self._query(self._hv, state, n, d._ptr)
        if status:
            self._fail(status, "coil_query")
        return d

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
        confidence = (ctypes.c_double * max(1, rows))()
        outcome = (ctypes.c_int32 * max(1, rows))()
        item = (ctypes.c_uint32 * max(1, rows))()
        runner_item = (ctypes.c_uint32 * max(1, rows))()
        t.row_capacity = rows
        t.perception, t.actions, t.runner_up_actions = perception, actions, runner
        t.mutual_information, t.runner_up_mutual_information = mi, runner_mi
        t.outcome, t.item_id, t.runner_up_item_id = outcome, item, runner_item
        t.confidence = confidence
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
                runner_up_mutual_information=runner_mi[r],
                confidence=confidence[r])
        return table

    def item_count(self) -> int:
        """Items in long-term memory now."""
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
        """All of LTM, oldest first (a list of Item)."""
        return [self.item(i) for i in range(self.item_count())]

    def stats(self) -> "Stats":
        """The counters of coil_stats, as a Stats."""
        h = self._h()
        raw = _capi.coil_stats(struct_size=ctypes.sizeof(_capi.coil_stats))
        _check(_lib.coil_stats_get(h, ctypes.byref(raw)), h, "coil_stats_get")
        return Stats(**{n: getattr(raw, n) for n in Stats.__annotations__})

    def __repr__(self):
        if self._handle is None:
            return "<coil.Coil closed>"
        return "<coil.Coil %s>" % ", ".join(c.name for c in self.channels)


# ------------------------------------------------------------------
# Feature extraction helpers (DESIGN.md step 1).  Radians, anticlockwise.
# ------------------------------------------------------------------
class Model:
    """A read-only snapshot of what an instance learned (coil_model), shared
    by many Actors (docs/ACTORS.md): Model(coil) copies a Coil's learned
    state now; Model.load(source) reads a model's bytes or file.  close()
    while actors of it are open raises CoilError INVALID_ARGUMENT; an Actor
    keeps its Model alive."""

    def __init__(self, coil: "Coil"):
        lib = _need()
        self._handle = None
        handle = ctypes.c_void_p()
        _check(lib.coil_model_create(coil._h(), ctypes.byref(handle)), None, "coil_model_create")
        self._adopt(handle)

    @classmethod
    def load(cls, source) -> "Model":
        """A model from bytes (coil_model_load) or a path (coil_model_load_file)."""
        lib = _need()
        self = cls.__new__(cls)
        self._handle = None
        handle = ctypes.c_void_p()
        if isinstance(source, (bytes, bytearray, memoryview)):
            data = bytes(source)
            _check(lib.coil_model_load(data, len(data), None, ctypes.byref(handle)), None,
                   "coil_model_load")
        elif isinstance(source, (str, os.PathLike)):
            _check(lib.coil_model_load_file(os.fsencode(source), None, ctypes.byref(handle)),
                   None, "coil_model_load_file")
        else:
            raise TypeError("coil.Model.load(%r): bytes or a path" % (source,))
        self._adopt(handle)
        return self

    def _adopt(self, handle):
        self._handle = handle
        names, kinds = [], []
        for i in range(self._get("coil_model_channel_count", ctypes.c_uint32)):
            name, kind = ctypes.c_char_p(), ctypes.c_int32()
            _check(_lib.coil_model_channel_get_name(handle, i, ctypes.byref(name)), None,
                   "coil_model_channel_get_name")
            _check(_lib.coil_model_channel_get_kind(handle, i, ctypes.byref(kind)), None,
                   "coil_model_channel_get_kind")
            names.append(name.value.decode("utf-8"))
            kinds.append(_enum(Kind, kind.value))
        self.channels = tuple(names)
        self._actions = tuple(n for n, k in zip(names, kinds) if k == Kind.ACTION)
        self._index = {n: i for i, n in enumerate(names)}
        self._index.update({i: i for i in range(len(names))})

    def _h(self):
        if self._handle is None:
            raise ValueError("coil: the model is closed")
        return self._handle

    def _get(self, function, ctype):
        out = ctype()
        _check(getattr(_lib, function)(self._h(), ctypes.byref(out)), None, function)
        return out.value

    @property
    def item_count(self) -> int:
        return self._get("coil_model_item_count", ctypes.c_uint32)

    @property
    def actor_bytes(self) -> int:
        """Bytes one actor of this model takes (coil_model_get_actor_bytes)."""
        return self._get("coil_model_get_actor_bytes", ctypes.c_uint64)

    @property
    def actor_count(self) -> int:
        """Actors of this model not yet closed."""
        return self._get("coil_model_get_actor_count", ctypes.c_uint32)

    def channel_index(self, name: str) -> int:
        out = ctypes.c_uint32()
        _check(_lib.coil_model_channel_find(self._h(), str(name).encode("utf-8"),
                                            ctypes.byref(out)), None, "coil_model_channel_find")
        return out.value

    def actor(self, seed: int = 0) -> "Actor":
        """A new actor with this COIL_NO_MATCH_RANDOM seed (coil_actor_create)."""
        return Actor(self, seed)

    def close(self):
        if self._handle is not None:
            _check(_lib.coil_model_destroy(self._handle), None, "coil_model_destroy")
            self._handle = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        if getattr(self, "_handle", None) is not None and _lib is not None:
            _lib.coil_model_destroy(self._handle)
            self._handle = None


class Actor:
    """One bot acting from a Model (coil_actor): push perceptions, step,
    query.  One thread at a time; errors carry the calling thread's
    sentence."""

    def __init__(self, model: Model, seed: int = 0):
        options = _capi.coil_actor_options()
        _check(_lib.coil_actor_options_init(ctypes.byref(options), ctypes.sizeof(options)), None,
               "coil_actor_options_init")
        options.seed = int(seed) & 0xFFFFFFFFFFFFFFFF
        self._handle = None
        self._model = model  # the model outlives its actors
        handle = ctypes.c_void_p()
        _check(_lib.coil_actor_create(model._h(), ctypes.byref(options), ctypes.byref(handle)),
               None, "coil_actor_create")
        self._handle = handle
        self._out = Decision(model._actions)
        n = len(model.channels) - len(model._actions)
        self._state = (ctypes.c_double * (n + 1))()

    def _h(self):
        if self._handle is None:
            raise ValueError("coil: the actor is closed")
        return self._handle

    def push(self, channel, value: float):
        """Set a perception channel (name or 0-based index)."""
        index = self._model._index.get(channel)
        if index is None:
            if isinstance(channel, str):
                self._model.channel_index(channel)  # raises UNKNOWN_CHANNEL
            index = int(channel) & 0xFFFFFFFF
        _check(_lib.coil_actor_channel_push(self._h(), index, float(value)), None,
               "coil_actor_channel_push")

    def step(self, timestamp: float, into: Optional[Decision] = None) -> Decision:
        """Decide for the labels pushed (coil_actor_step)."""
        d = self._out if into is None else into
        _check(_lib.coil_actor_step(self._h(), float(timestamp), d._ptr), None, "coil_actor_step")
        return d

    def reset_clock(self):
        _check(_lib.coil_actor_clock_reset(self._h()), None, "coil_actor_clock_reset")

    def query(self, perception, into: Optional[Decision] = None) -> Decision:
        """The model's decision for a state: one label per perception channel."""
        n = min(len(perception), len(self._state))
        for i in range(n):
            self._state[i] = perception[i]
        d = self._out if into is None else into
        _check(_lib.coil_actor_query(self._h(), self._state, len(perception), d._ptr), None,
               "coil_actor_query")
        return d

    def close(self):
        if self._handle is not None:
            handle, self._handle = self._handle, None
            _lib.coil_actor_destroy(handle)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        if getattr(self, "_handle", None) is not None and _lib is not None:
            self.close()


def _feature(name, *args):
    out = ctypes.c_double()
    _check(getattr(_need(), name)(*[float(a) for a in args], ctypes.byref(out)), None, name)
    return out.value


def wrap_angle(angle: float) -> float:
    """angle wrapped into (-pi, pi]."""
    return _feature("coil_feature_wrap_angle", angle)


def turn(heading_before, heading_after, dt, dead_band) -> float:
    """1 clockwise, -1 anticlockwise, 0 within the dead band (rad/s)."""
    return _feature("coil_feature_classify_turn", heading_before, heading_after, dt, dead_band)


def motion(dx, dy, dt, heading, dead_band, forward_half_angle) -> float:
    """0 still, 1 forward, -1 other than forward."""
    return _feature("coil_feature_classify_motion", dx, dy, dt, heading, dead_band,
                    forward_half_angle)


def bearing(x, y, heading, targets, *, half_angle, ahead_half_angle, range=0.0):
    """(label, index) of the visible target nearest the centre of view;
    targets is a sequence of (x, y); index is None when none is visible."""
    cone = _capi.coil_view_cone(struct_size=ctypes.sizeof(_capi.coil_view_cone),
                                half_angle=half_angle, ahead_half_angle=ahead_half_angle,
                                range=range)
    flat = [float(c) for xy in targets for c in xy]
    xy = (ctypes.c_double * max(1, len(flat)))(*flat)
    label, index = ctypes.c_double(), ctypes.c_int32()
    _check(_need().coil_feature_classify_bearing(float(x), float(y), float(heading),
                                                 ctypes.byref(cone), xy, len(flat) // 2,
                                                 ctypes.byref(label), ctypes.byref(index)),
           None, "coil_feature_classify_bearing")
    return label.value, _index(index.value)
