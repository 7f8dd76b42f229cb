"""ctypes declarations of the C API in include/coil/coil.h.

Hand-written, and checked against the header's COIL_CDEF block by
tests/test_header.py (every struct field, function signature and enum value),
so that a change to the header that is not made here fails the tests.

The shared library is the path given to coil.load(), else the one named by
the environment variable COIL_LIBRARY (a path), else the one the dynamic
loader finds as libcoil.so.<ABI major> (or what ctypes.util.find_library("coil")
finds).
"""

import ctypes
import ctypes.util
import os

ABI_MAJOR = 1

c_status = ctypes.c_int32


class coil_allocator(ctypes.Structure):
    _fields_ = [
        ("alloc", ctypes.CFUNCTYPE(ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t,
                                   ctypes.c_size_t)),
        ("free", ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t,
                                  ctypes.c_size_t)),
        ("user", ctypes.c_void_p),
    ]


coil_log_fn = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_int32, ctypes.c_char_p)


class coil_config(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_uint32)] + [
        (name, ctypes.c_uint32) for name in (
            "stm_capacity", "mtm_capacity", "mtm_min", "ltm_capacity", "timeline_capacity",
            "max_segments_per_subevent", "max_span_channels", "max_pairs_per_ap_event",
            "max_subevents_per_event", "max_relevant_channels")
    ] + [
        (name, ctypes.c_int32) for name in (
            "expectation_fallback", "no_match_policy", "mi_measure", "conflict_rule",
            "log_level")
    ] + [
        (name, ctypes.c_double) for name in (
            "t_a", "t_p", "mi_threshold", "max_a_event_seconds", "min_a_subevent_seconds",
            "relevance_alpha")
    ] + [
        ("seed", ctypes.c_uint64),
        ("memory_budget", ctypes.c_uint64),
        ("experimental", ctypes.c_double * 8),
        ("allocator", coil_allocator),
        ("log", coil_log_fn),
        ("log_user", ctypes.c_void_p),
    ]


class coil_channel_def(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("kind", ctypes.c_int32),
        ("name", ctypes.c_char_p),
        ("labels", ctypes.POINTER(ctypes.c_double)),
        ("label_names", ctypes.POINTER(ctypes.c_char_p)),
        ("label_count", ctypes.c_uint32),
        ("role", ctypes.c_int32),
        ("rest", ctypes.c_double),
        ("scale", ctypes.c_int32),
        ("snap", ctypes.c_int32),
        ("weight", ctypes.c_double),
    ]


class coil_decision(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("outcome", ctypes.c_int32),
        ("item_id", ctypes.c_uint32),
        ("item_kind", ctypes.c_int32),
        ("mutual_information", ctypes.c_double),
        ("actions", ctypes.POINTER(ctypes.c_double)),
        ("actions_capacity", ctypes.c_uint32),
        ("action_count", ctypes.c_uint32),
    ]


class coil_policy_table(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("row_capacity", ctypes.c_uint32),
        ("row_count", ctypes.c_uint32),
        ("perception_count", ctypes.c_uint32),
        ("action_count", ctypes.c_uint32),
        ("reserved0", ctypes.c_uint32),
        ("perception", ctypes.POINTER(ctypes.c_double)),
        ("actions", ctypes.POINTER(ctypes.c_double)),
        ("outcome", ctypes.POINTER(ctypes.c_int32)),
        ("item_id", ctypes.POINTER(ctypes.c_uint32)),
        ("mutual_information", ctypes.POINTER(ctypes.c_double)),
        ("runner_up_actions", ctypes.POINTER(ctypes.c_double)),
        ("runner_up_item_id", ctypes.POINTER(ctypes.c_uint32)),
        ("runner_up_mutual_information", ctypes.POINTER(ctypes.c_double)),
    ]


class coil_item_info(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("id", ctypes.c_uint32),
        ("kind", ctypes.c_int32),
        ("support", ctypes.c_uint32),
        ("a_span", ctypes.c_uint64),
        ("p_span", ctypes.c_uint64),
        ("radius_a", ctypes.c_double),
        ("radius_p", ctypes.c_double),
        ("mutual_information", ctypes.c_double),
        ("created_at", ctypes.c_double),
        ("prototype", ctypes.POINTER(ctypes.c_double)),
        ("prototype_capacity", ctypes.c_uint32),
        ("prototype_count", ctypes.c_uint32),
    ]


class coil_stats(ctypes.Structure):
    _fields_ = [("struct_size", ctypes.c_uint32), ("reserved0", ctypes.c_uint32)] + [
        (name, ctypes.c_uint64) for name in (
            "ticks", "a_events", "a_events_cut", "p_events", "ap_events", "stm_evicted",
            "candidates", "candidates_evicted", "mi_runs", "items", "items_merged",
            "items_evicted", "timeline_evicted", "subevents_dropped", "pairs_dropped",
            "decisions", "arena_bytes", "arena_bytes_in_use", "arena_high_water",
            "allocator_calls", "relevant_channels", "relevant_capped", "span_sizes_dropped",
            "clock_resets")
    ]


class coil_view_cone(ctypes.Structure):
    _fields_ = [
        ("struct_size", ctypes.c_uint32),
        ("reserved0", ctypes.c_uint32),
        ("half_angle", ctypes.c_double),
        ("ahead_half_angle", ctypes.c_double),
        ("range", ctypes.c_double),
    ]


_P = ctypes.POINTER
_u32, _i32, _u64, _dbl = ctypes.c_uint32, ctypes.c_int32, ctypes.c_uint64, ctypes.c_double
_h = ctypes.c_void_p  # coil_t *

# name: (restype, argtypes), in header order.
FUNCTIONS = {
    "coil_version_get": (_u32, []),
    "coil_version_get_string": (ctypes.c_char_p, []),
    "coil_status_get_string": (ctypes.c_char_p, [c_status]),
    "coil_error_get": (ctypes.c_char_p, [_h]),
    "coil_config_init": (c_status, [_P(coil_config), _u32]),
    "coil_channel_def_init": (c_status, [_P(coil_channel_def), _u32]),
    "coil_memory_estimate": (c_status, [_P(coil_config), _P(coil_channel_def), _u32, _P(_u64)]),
    "coil_create": (c_status, [_P(coil_config), _P(coil_channel_def), _u32, _P(_h)]),
    "coil_destroy": (c_status, [_h]),
    "coil_channel_count": (c_status, [_h, _P(_u32)]),
    "coil_channel_find": (c_status, [_h, ctypes.c_char_p, _P(_u32)]),
    "coil_channel_get_kind": (c_status, [_h, _u32, _P(_i32)]),
    "coil_channel_get_label_count": (c_status, [_h, _u32, _P(_u32)]),
    "coil_channel_get_name": (c_status, [_h, _u32, _P(ctypes.c_char_p)]),
    "coil_channel_get_labels": (c_status, [_h, _u32, _P(_dbl), _u32, _P(_u32)]),
    "coil_channel_get_label_name": (c_status, [_h, _u32, _u32, _P(ctypes.c_char_p)]),
    "coil_channel_push": (c_status, [_h, _u32, _dbl]),
    "coil_step": (c_status, [_h, _dbl, _P(coil_decision)]),
    "coil_clock_reset": (c_status, [_h]),
    "coil_mode_set": (c_status, [_h, _i32]),
    "coil_mode_get": (c_status, [_h, _P(_i32)]),
    "coil_query": (c_status, [_h, _P(_dbl), _u32, _P(coil_decision)]),
    "coil_policy_get": (c_status, [_h, _P(coil_policy_table)]),
    "coil_item_count": (c_status, [_h, _P(_u32)]),
    "coil_item_get": (c_status, [_h, _u32, _P(coil_item_info)]),
    "coil_item_find": (c_status, [_h, _u32, _P(coil_item_info)]),
    "coil_stats_get": (c_status, [_h, _P(coil_stats)]),
    "coil_feature_wrap_angle": (c_status, [_dbl, _P(_dbl)]),
    "coil_feature_classify_turn": (c_status, [_dbl, _dbl, _dbl, _dbl, _P(_dbl)]),
    "coil_feature_classify_motion": (c_status, [_dbl, _dbl, _dbl, _dbl, _dbl, _dbl, _P(_dbl)]),
    "coil_feature_classify_bearing": (c_status, [_dbl, _dbl, _dbl, _P(coil_view_cone), _P(_dbl), _u32,
                                        _P(_dbl), _P(_i32)]),
}


# coil/coil_experimental.h: research knobs outside the ABI promise (may
# change in any release); checked against that header by tests/test_header.py.
EXPERIMENTAL_FUNCTIONS = {
    "coil_config_set_experimental": (c_status, [_P(coil_config), _i32, _dbl]),
    "coil_config_get_experimental": (c_status, [_P(coil_config), _i32, _P(_dbl)]),
}


def library_candidates(path=None):
    """Where the shared library is looked for, in order: `path`, else
    $COIL_LIBRARY, else libcoil.so.<ABI major> and what find_library finds."""
    if path:
        return [path]
    named = os.environ.get("COIL_LIBRARY")
    if named:
        return [named]
    found = ctypes.util.find_library("coil")
    names = ["libcoil.so.%d" % ABI_MAJOR]
    if found and found not in names:
        names.append(found)
    return names


def load(path=None):
    errors = []
    for name in library_candidates(path):
        try:
            lib = ctypes.CDLL(name)
            break
        except OSError as e:
            errors.append(str(e))
    else:
        raise ImportError("coil: cannot load the libcoil shared library (pass its path to "
                          "coil.load, or set COIL_LIBRARY): " + "; ".join(errors))
    for fname, (restype, argtypes) in list(FUNCTIONS.items()) + list(
            EXPERIMENTAL_FUNCTIONS.items()):
        fn = getattr(lib, fname)
        fn.restype = restype
        fn.argtypes = argtypes
    major = lib.coil_version_get() // 10000
    if major != ABI_MAJOR:
        raise ImportError("coil: %s is libcoil %s (ABI %d); this package needs ABI %d" %
                          (lib._name, lib.coil_version_get_string().decode(), major, ABI_MAJOR))
    return lib
