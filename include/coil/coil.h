/*
 * libcoil — learn a task by watching an expert play it.
 *
 * COIL (Cross-channel Observation and Imitation Learning, Wood & Bryson)
 * watches action and perception channels, segments them into events, keeps
 * the action/perception pairs that co-occur and recur, and keeps as
 * Motivation and Expectation items those whose mutual information is high.
 * In act mode it chooses actions from what it learned.  The algorithm is
 * specified in docs/DESIGN.md.
 *
 * Names (docs/API.md): every function is coil_<object>_<verb>, the object
 * first, then what is done to it: coil_config_init, coil_channel_push,
 * coil_mode_set, coil_item_find, coil_stats_get.  A read of one property is
 * the verb get with the property after it (coil_channel_get_name).  The
 * instance itself is the object of coil_create, coil_destroy, coil_step and
 * coil_query, whose object part is the library's name alone.  Types are
 * coil_<noun> (coil_t for the instance), constants COIL_<GROUP>_<NAME>.
 *
 * ABI rules (see docs/ABI.md):
 *  - every struct passed in starts with `uint32_t struct_size`; the library
 *    reads only the fields that size covers, and fields are only appended;
 *    a size larger than the library knows is accepted only when the unknown
 *    tail is all zero, and none larger than COIL_MAX_STRUCT_SIZE;
 *  - every status and enumeration value is pinned and never reused;
 *  - output buffers are the caller's: capacity in, count out;
 *  - strings are NUL-terminated UTF-8; no bool, long, bitfield or varargs.
 *
 * Thread-safety: an instance (coil_t) belongs to one thread at a time.  No
 * call on one instance may run concurrently with another call on the same
 * instance, including the const ones (they may write the instance's error
 * sentence).  Distinct instances share no mutable state and may be used from
 * different threads at the same time.  The functions that take no instance
 * (version, status strings, init functions, feature helpers, estimate) are
 * safe from any thread.
 *
 * Ownership: the library copies what it needs (names, labels, the config)
 * during coil_create and keeps no pointer into the caller's structs or
 * arrays.  The exceptions are the callbacks and their user pointers
 * (config.allocator, config.log, config.log_user): they are called for the
 * instance's whole life, up to and including coil_destroy, and must stay
 * valid that long.  Output buffers are only written during the call that
 * receives them.  Strings the library returns are static (version, status
 * strings), per instance until coil_destroy (channel and label names), or
 * valid until the next call on the same instance or thread (error
 * sentences).
 *
 * Experimental: coil/coil_experimental.h (behind COIL_EXPERIMENTAL_API)
 * holds research knobs whose interface may change in any release; nothing
 * in this header depends on it.
 *
 * Per function below, "Thread:" repeats which rule applies:
 *   any      - safe from any thread at any time (touches no instance);
 *   instance - the instance's thread only (see above).
 */
#ifndef COIL_COIL_H
#define COIL_COIL_H

#include <stddef.h>
#include <stdint.h>

#if defined(COIL_STATIC_DEFINE)
#define COIL_API
#elif defined(_WIN32)
#if defined(COIL_BUILDING_LIBRARY)
#define COIL_API __declspec(dllexport)
#else
#define COIL_API __declspec(dllimport)
#endif
#elif defined(__GNUC__) || defined(__clang__)
#define COIL_API __attribute__((visibility("default")))
#else
#define COIL_API
#endif

#define COIL_VERSION_MAJOR 1
#define COIL_VERSION_MINOR 0
#define COIL_VERSION_PATCH 0
/* major * 10000 + minor * 100 + patch */
#define COIL_VERSION_NUMBER 10000

#ifdef __cplusplus
extern "C" {
#endif

/* COIL_CDEF_BEGIN: everything from here to the matching end marker below is
 * plain C declarations that FFI readers (LuaJIT ffi.cdef, cffi) take as they
 * are, once the word COIL_API is removed. */

/* ------------------------------------------------------------------ */
/* Status codes: 0 is success, failures are negative and pinned.       */
/* ------------------------------------------------------------------ */
typedef int32_t coil_status;
enum {
  COIL_OK = 0,
  COIL_ERR_NULL_ARGUMENT = -1,    /* a required pointer is NULL             */
  COIL_ERR_STRUCT_SIZE = -2,      /* struct_size too small, too large
                                     (COIL_MAX_STRUCT_SIZE), or a newer
                                     struct whose unknown tail is not zero  */
  COIL_ERR_INVALID_ARGUMENT = -3, /* a value is out of its allowed range    */
  COIL_ERR_OUT_OF_MEMORY = -4,    /* allocator failed or budget exceeded    */
  COIL_ERR_UNKNOWN_CHANNEL = -5,  /* channel index or name not declared     */
  COIL_ERR_BAD_VALUE = -6,        /* NaN, infinity or undeclared label      */
  COIL_ERR_TIMESTAMP = -7,        /* timestamp not finite or not increasing */
  COIL_ERR_BUFFER_TOO_SMALL = -8, /* output capacity too small; count says
                                     how much is needed                     */
  COIL_ERR_WRONG_LENGTH = -9,     /* an input array has the wrong length    */
  COIL_ERR_OUT_OF_RANGE = -10,    /* an index past the end, or a policy of
                                     more than COIL_MAX_POLICY_ROWS rows    */
  COIL_ERR_INTERNAL = -11,        /* a bug in libcoil; please report it     */
  COIL_ERR_NOT_FOUND = -12        /* no item has that id (evicted, or never
                                     made)                                  */
};

/* Limits, fixed for the ABI's life. */
enum {
  COIL_MAX_CHANNELS = 64,             /* channels of one instance           */
  COIL_MAX_LABELS = 255,              /* labels of one channel              */
  COIL_MAX_NAME_BYTES = 255,          /* a channel or label name, without
                                         its NUL                            */
  COIL_MAX_LABEL_NAMES_BYTES = 65536, /* every label name of an instance,
                                         each with its NUL, together        */
  COIL_MAX_STRUCT_SIZE = 4096,        /* the largest struct_size accepted   */
  COIL_MAX_POLICY_ROWS = 1048576      /* rows coil_policy_get computes at
                                         most (2^20)                        */
};

/* Item ids count up from 1; 0 means "no item". */
enum { COIL_NO_ITEM = 0 };

/* Channel kinds. */
enum { COIL_KIND_ACTION = 0, COIL_KIND_PERCEPTION = 1 };

/* Perception channel roles (DESIGN.md step 2). */
enum {
  COIL_ROLE_EVENT = 0,  /* a change starts a new P-event                 */
  COIL_ROLE_SEGMENT = 1 /* a change only splits P-segments of the event  */
};

/* Channel scales (DESIGN.md "Metrics"). */
enum {
  COIL_SCALE_ORDINAL = 0, /* distance |mean x - mean y|                    */
  COIL_SCALE_NOMINAL = 1  /* total-variation distance of label fractions   */
};

/* Modes. */
enum { COIL_MODE_OBSERVE = 0, COIL_MODE_ACT = 1 };

/* What to do in act mode when no item matches the perceptual state. */
enum {
  COIL_NO_MATCH_NONE = 0,   /* no decision: rest labels, outcome NO_MATCH   */
  COIL_NO_MATCH_HOLD = 1,   /* hold the last action, outcome HELD           */
  COIL_NO_MATCH_RANDOM = 2, /* a seeded random action, outcome RANDOM      */
  COIL_NO_MATCH_TREE = 3    /* the paper's SVII-A decision tree on the
                               M-E candidates in mid-term memory decides
                               (docs/DESIGN.md "The SVII-A tree"), outcome
                               TREE; NO_MATCH while MTM holds fewer than
                               mtm_min candidates; the default            */
};

/* What the mutual-information filter maximises (and the unit of
 * mi_threshold and of every reported mutual_information). */
enum {
  COIL_MI_BITS = 0,          /* I(A; P) in bits (the paper)                 */
  COIL_MI_NORMALISED_MIN = 1 /* I(A; P) / min(H(A), H(P)): I normalised by
                                the smaller entropy, in [0, 1].  Not
                                Theil's uncertainty coefficient, which
                                divides by one chosen entropy            */
};

/* How act mode ranks the items that match a state. */
enum {
  COIL_CONFLICT_HIGHEST_MI = 0,    /* highest I first (the paper)           */
  COIL_CONFLICT_MOST_SPECIFIC = 1, /* widest P-span first, then highest I  */
  COIL_CONFLICT_NARROWEST = 2      /* widest P-span, then smallest P-radius,
                                      then highest I                      */
};

/* Item kinds. */
enum {
  COIL_ITEM_NONE = -1, /* a decision made without an item                 */
  COIL_ITEM_MOTIVATION = 0,
  COIL_ITEM_EXPECTATION = 1
};

/* Decision outcomes. */
enum {
  COIL_OUTCOME_NONE = 0,        /* observe mode: no decision was made          */
  COIL_OUTCOME_MATCHED = 1,     /* an item matched the new perceptual state    */
  COIL_OUTCOME_REPEATED = 2,    /* state unchanged: the last decision again    */
  COIL_OUTCOME_NO_MATCH = 3,    /* nothing matched: rest labels                */
  COIL_OUTCOME_RANDOM = 4,      /* nothing matched: a seeded random action     */
  COIL_OUTCOME_HELD = 5,        /* nothing matched: the last action held       */
  COIL_OUTCOME_HANDED_BACK = 6, /* act mode, confidence under
                                   config->handback_below: the host acts (the
                                   expert or a person) and pushes what it
                                   did, which the instance learns from;
                                   actions hold what it would have done   */
  COIL_OUTCOME_TREE = 7         /* nothing matched: the SVII-A tree decided
                                   (COIL_NO_MATCH_TREE); no item, the
                                   confidence of the tree's leaf            */
};

/* Log levels passed to the log callback. */
enum { COIL_LOG_DEBUG = 0, COIL_LOG_INFO = 1, COIL_LOG_WARNING = 2 };

/* Labels returned by the bearing helper (the paper's Task 1 classes). */
enum {
  COIL_BEARING_ANTICLOCKWISE = -1,
  COIL_BEARING_AHEAD = 0,
  COIL_BEARING_CLOCKWISE = 1,
  COIL_BEARING_NONE = 100
};

/* ------------------------------------------------------------------ */
/* Host-supplied memory and logging.                                   */
/* ------------------------------------------------------------------ */

/* alloc returns memory of at least `size` bytes aligned to `align` (a power
 * of two no larger than 64), or NULL.  free receives the same size and
 * align that alloc was given.  Both are called only from coil_create and
 * coil_destroy of the instance they were given to (and, for an instance
 * that records, from coil_recording_start and coil_recording_stop); a tick
 * never allocates. */
typedef struct coil_allocator {
  void* (*alloc)(void* user, size_t size, size_t align);
  void (*free)(void* user, void* ptr, size_t size, size_t align);
  void* user;
} coil_allocator;

/* Called synchronously from the thread using the instance, from inside a
 * libcoil call: it must not call back into the same instance.  `message` is
 * valid only during the call. */
typedef void (*coil_log_fn)(void* user, int32_t level, const char* message);

/* ------------------------------------------------------------------ */
/* Configuration.  Fill with coil_config_init, then edit.  Every field */
/* says its unit, its range and (in brackets) the default that         */
/* coil_config_init writes; docs/PARAMETERS.md says why each default.  */
/* Fields are grouped by size (32-bit, then 64-bit, then pointers), so */
/* the struct has no padding; later versions append at the end.        */
/* ------------------------------------------------------------------ */
typedef struct coil_config {
  /* Bytes of the caller's struct: sizeof(coil_config), written by
   * coil_config_init. */
  uint32_t struct_size;
  /* AP-events short-term memory keeps for the recurrence test; 1..2^20
   * [25, the paper's]. */
  uint32_t stm_capacity;
  /* Candidates medium-term memory keeps; 1..2^20 [384]. */
  uint32_t mtm_capacity;
  /* Candidates MTM must hold before the mutual-information filter runs;
   * 1..2^20 [10]. */
  uint32_t mtm_min;
  /* Items long-term memory keeps (the least supported x I goes first);
   * 1..2^20 [64]. */
  uint32_t ltm_capacity;
  /* Change records kept for reading events back (one per tick on which a
   * channel changed); 2..2^20 [256]. */
  uint32_t timeline_capacity;
  /* Most segments in one subevent (a run of consecutive segments);
   * 1..1024 [1]. */
  uint32_t max_segments_per_subevent;
  /* Most channels in one A- or P-span; 1..64 [4]. */
  uint32_t max_span_channels;
  /* Distinct coinciding A/P subevent pairs an STM entry keeps; 1..65535
   * [32]. */
  uint32_t max_pairs_per_ap_event;
  /* Distinct subevent values one side of an event keeps; 1..65536 [128]. */
  uint32_t max_subevents_per_event;
  /* Most perception channels learning collects evidence on at once, the
   * strongest first; 1..64 [6]. */
  uint32_t max_relevant_channels;
  /* 1: Expectation items take part in act mode: they decide when no
   * Motivation item matches, and one whose P-span strictly contains the
   * Motivation winner's refines it (docs/DESIGN.md, "Generating behaviour");
   * 0: Motivation items only, the paper's behaviour.  0 or 1 [1]. */
  int32_t expectation_fallback;
  /* What act mode does when no item matches: COIL_NO_MATCH_*
   * [COIL_NO_MATCH_TREE]. */
  int32_t no_match_policy;
  /* What the MI filter maximises, and so the unit of mi_threshold:
   * COIL_MI_* [COIL_MI_NORMALISED_MIN]. */
  int32_t mi_measure;
  /* How act mode ranks matching items: COIL_CONFLICT_*
   * [COIL_CONFLICT_NARROWEST]. */
  int32_t conflict_rule;
  /* Least level passed to `log`: COIL_LOG_*, or COIL_LOG_WARNING + 1 for
   * nothing [COIL_LOG_INFO]. */
  int32_t log_level;
  /* Largest distance between two A-subevents that still match (DESIGN.md
   * "Metrics": label positions on [0, 1] times the channel weights);
   * finite, >= 0 [0, the paper's]. */
  double t_a;
  /* The same for P-subevents; finite, >= 0 [0, the paper's]. */
  double t_p;
  /* Smallest score that makes an item, in mi_measure's unit (bits, or
   * 0..1 for COIL_MI_NORMALISED_MIN); finite, >= 0 [0.05]. */
  double mi_threshold;
  /* Seconds after which an open A-event is closed (cut); finite, >= 0,
   * 0 = no limit [10]. */
  double max_a_event_seconds;
  /* Seconds: an A-subevent shorter than this (less half a tick) makes no
   * candidate; finite, >= 0, 0 = none dropped (the paper) [0.25]. */
  double min_a_subevent_seconds;
  /* Family-wise error rate at which a perception channel is taken to be
   * one the expert's actions depend on (DESIGN.md "Relevance"), and an
   * action to be withheld where the demonstration shows the expert never
   * doing it (an item proposing it does not decide there: DESIGN.md
   * "Withheld actions"); 0..1, 1 = every channel and nothing withheld (the
   * paper) [0.1]. */
  double relevance_alpha;
  /* Seeds the random no-match action; any value [0x5EED]. */
  uint64_t seed;
  /* Bytes the instance may take; coil_create refuses a setup that needs
   * more.  0 = no limit [0]. */
  uint64_t memory_budget;
  /* Private: the research knobs of coil/coil_experimental.h, written by
   * coil_config_init (their defaults) and coil_config_set_experimental
   * only.  Leave them alone. */
  double experimental[8];
  /* The instance's memory; all NULL = the C library's aligned_alloc and
   * free; alloc and free both or neither [all NULL]. */
  coil_allocator allocator;
  /* Log callback; NULL = no logging [NULL]. */
  coil_log_fn log;
  /* Passed to `log` [NULL]. */
  void* log_user;
  /* --- Appended to the first layout (a smaller struct_size: the default). */
  /* Automatic switching (docs/API.md "Handing back"): in act mode, a new
   * decision whose confidence is under this is not taken; the step returns
   * COIL_OUTCOME_HANDED_BACK, and until a decision is confident enough the
   * instance observes what the host pushes (it learns online).  0..1;
   * 0 = always act (the paper) [0]. */
  double handback_below;
} coil_config;

/* One channel.  Fill with coil_channel_def_init, then edit.  An array of
 * these is read with channels[0].struct_size as its stride; every element
 * must carry the same struct_size. */
typedef struct coil_channel_def {
  uint32_t struct_size;
  int32_t kind;                   /* COIL_KIND_*                          */
  const char* name;               /* UTF-8, unique, 1..COIL_MAX_NAME_BYTES
                                     bytes                                */
  const double* labels;           /* label_count distinct finite labels   */
  const char* const* label_names; /* NULL, or label_count UTF-8 names of
                                     at most COIL_MAX_NAME_BYTES bytes
                                     (kept: coil_channel_get_label_name)   */
  uint32_t label_count;           /* 1..255 (2.. for an action channel)   */
  int32_t role;                   /* perception only: COIL_ROLE_*         */
  double rest;                    /* action: the "not doing this" label;
                                     perception: the value before the
                                     first push. Must be a declared label. */
  int32_t scale;                  /* COIL_SCALE_*                         */
  int32_t snap;                   /* 1: off-label values snap to the
                                     nearest label; 0: they are an error   */
  double weight;                  /* distance weight, 1e-100..1e100 (1)   */
} coil_channel_def;

/* ------------------------------------------------------------------ */
/* Outputs.                                                            */
/* ------------------------------------------------------------------ */

/* A decision.  `actions` is the caller's buffer of `actions_capacity`
 * doubles; the library writes one label per action channel, in declaration
 * order, and sets action_count.  actions may be NULL with capacity 0. */
typedef struct coil_decision {
  uint32_t struct_size;
  int32_t outcome;           /* COIL_OUTCOME_*                           */
  uint32_t item_id;          /* the item used, or COIL_NO_ITEM           */
  int32_t item_kind;         /* COIL_ITEM_*, or COIL_ITEM_NONE           */
  double mutual_information; /* the item's I, or 0                       */
  double* actions;
  uint32_t actions_capacity;
  uint32_t action_count;
  /* --- Appended to the first layout (written if struct_size covers it). */
  /* How sure the decision is, 0..1 (docs/API.md "Confidence"): (the
   * evidence of the matching items that propose this action + 1/2) / (all
   * the matching items' evidence + 1), an item's evidence its support
   * times its I; for COIL_OUTCOME_TREE, C4.5's estimate of its leaf's
   * accuracy; 0 when neither decided. */
  double confidence;
  /* Act mode (coil_step, coil_actor_step; docs/API.md "Expectations"):
   * the Expectation item that best predicts what this decision's action
   * leads to, or COIL_NO_ITEM when none does (and in queries). */
  uint32_t expected_item_id;
  /* 1 when this decision's new state is one no Expectation item predicted
   * for the last decision's action, though some predicted another (a
   * surprise); else 0. */
  int32_t surprise;
  /* What the SVII-A tree decided from (COIL_OUTCOME_TREE, and a repeat of
   * such a decision; docs/API.md "The SVII-A tree"): the weight of the
   * leaf's cases (candidates; one that does not know a split's channel
   * shares its weight among the branches), and of those whose action is
   * this decision's; 0 and 0 when the tree did not decide. */
  double tree_leaf_cases;
  double tree_leaf_agreeing;
  /* The leaf, numbered from 1 in the tree as it was fitted when it
   * decided; 0 when the tree did not decide. */
  uint32_t tree_leaf;
} coil_decision;

/* The whole policy: one row per combination of declared perception labels,
 * rows in odometer order (the last perception channel varies fastest), so
 * row_count is the product of the perception channels' label counts (at
 * most COIL_MAX_POLICY_ROWS).  Every array is the caller's and holds
 * `row_capacity` rows; matrices are row-major.  Any array may be NULL if
 * the caller does not want it.  If row_capacity is too small, nothing but
 * the three counts is written, row_count says how many rows are needed and
 * the call returns COIL_ERR_BUFFER_TOO_SMALL. */
typedef struct coil_policy_table {
  uint32_t struct_size;
  uint32_t row_capacity;       /* in                                       */
  uint32_t row_count;          /* out                                      */
  uint32_t perception_count;   /* out: perception channels (columns)       */
  uint32_t action_count;       /* out: action channels (columns)           */
  uint32_t reserved0;          /* must be 0                                */
  double* perception;          /* row_capacity x perception_count          */
  double* actions;             /* row_capacity x action_count: the choice  */
  int32_t* outcome;            /* COIL_OUTCOME_* of the choice             */
  uint32_t* item_id;           /* the item chosen, or COIL_NO_ITEM         */
  double* mutual_information;  /* its I                                    */
  double* runner_up_actions;   /* the best matching item proposing another
                                  action; rest labels if none              */
  uint32_t* runner_up_item_id; /* or COIL_NO_ITEM                         */
  double* runner_up_mutual_information;
  /* --- Appended to the first layout (used if struct_size covers it). */
  double* confidence; /* the choice's, as coil_decision.confidence      */
  uint32_t* tree_leaf; /* the choice's, as coil_decision.tree_leaf      */
} coil_policy_table;

/* One long-term-memory item.  `prototype` is the caller's buffer with one
 * double per channel (declaration order): the item's prototype on that
 * channel, as its time-weighted mean label on an ordinal channel and its
 * most frequent label on a nominal one; NaN outside the item's spans. */
typedef struct coil_item_info {
  uint32_t struct_size;
  uint32_t id;      /* >= 1, unique among the items LTM holds, kept while
                       the item lives (merges keep it)                    */
  int32_t kind;     /* COIL_ITEM_MOTIVATION or COIL_ITEM_EXPECTATION      */
  uint32_t support; /* candidates that built it (merges add up)          */
  uint64_t a_span;  /* bit i set: channel i is in the A-span             */
  uint64_t p_span;  /* bit i set: channel i is in the P-span             */
  double radius_a;
  double radius_p;
  double mutual_information;
  double created_at; /* timestamp of the step that made it (on the clock
                        of its time: coil_clock_reset does not move it)  */
  double* prototype;
  uint32_t prototype_capacity;
  uint32_t prototype_count;
} coil_item_info;

/* Counters since coil_create. */
typedef struct coil_stats {
  uint32_t struct_size;
  uint32_t reserved0;
  uint64_t ticks;
  uint64_t a_events;
  uint64_t a_events_cut; /* closed by max length or a full timeline */
  uint64_t p_events;
  uint64_t ap_events;
  uint64_t stm_evicted;
  uint64_t candidates;         /* M-E candidates made                 */
  uint64_t candidates_evicted; /* dropped from a full MTM             */
  uint64_t mi_runs;            /* mutual-information filter runs      */
  uint64_t items;              /* items made (merges not counted)     */
  uint64_t items_merged;
  uint64_t items_evicted;      /* dropped from a full LTM             */
  uint64_t timeline_evicted;   /* change records dropped              */
  uint64_t subevents_dropped;  /* over max_subevents_per_event        */
  uint64_t pairs_dropped;      /* over max_pairs_per_ap_event         */
  uint64_t decisions;          /* act-mode decisions                  */
  uint64_t arena_bytes;        /* bytes the instance holds            */
  uint64_t arena_bytes_in_use; /* of which in use now                 */
  uint64_t arena_high_water;   /* most ever in use                    */
  uint64_t allocator_calls;    /* calls to alloc since coil_create    */
  uint64_t relevant_channels;  /* perception channels learning uses now */
  uint64_t relevant_capped;    /* channels that passed the relevance test
                                  but were over max_relevant_channels, at
                                  the last A-event                     */
  uint64_t span_sizes_dropped; /* A- or P-sets that dropped every span of
                                  some size to fit max_subevents_per_event */
  uint64_t clock_resets;       /* coil_clock_reset calls and mode
                                  switches (each restarts the clock)   */
  /* --- Appended to the first layout (written if struct_size covers it). */
  uint64_t handbacks;      /* hand-backs begun (act mode)           */
  uint64_t handback_ticks; /* act-mode ticks observed while handed
                              back (learned online)                */
  uint64_t predictions;    /* act-mode decisions on a new state that
                              some Expectation item had predicted the
                              outcome of (checked for a surprise)   */
  uint64_t surprises;      /* of which the new state was none of the
                              predicted ones                        */
} coil_stats;

/* Parameters of the bearing helper.  Angles in radians. */
typedef struct coil_view_cone {
  uint32_t struct_size;
  uint32_t reserved0;      /* must be 0                                   */
  double half_angle;       /* targets farther off-centre are not seen     */
  double ahead_half_angle; /* within this of the heading: "ahead"         */
  double range;            /* farther targets are not seen; <= 0: no limit */
} coil_view_cone;

typedef struct coil_t coil_t;

/* ------------------------------------------------------------------ */
/* Version and status. Safe from any thread; static strings.           */
/* ------------------------------------------------------------------ */
COIL_API uint32_t coil_version_get(void);           /* COIL_VERSION_NUMBER */
COIL_API const char* coil_version_get_string(void); /* "1.0.0"             */
COIL_API const char* coil_status_get_string(coil_status status);

/* The sentence saying what the last failed call on `coil` got wrong ("" if
 * none).  With coil == NULL: the last failure of a call that had no
 * instance (coil_create, init, helpers) on this thread.  Never NULL; valid
 * until the next call on the same instance (or thread, for NULL). */
COIL_API const char* coil_error_get(const coil_t* coil);

/* ------------------------------------------------------------------ */
/* Set-up.                                                             */
/* ------------------------------------------------------------------ */

/* Fill every field with its default.  struct_size is the caller's
 * sizeof(coil_config), at least the first version's and at most
 * COIL_MAX_STRUCT_SIZE; the fields this library knows get their defaults,
 * the rest of the caller's struct (a newer header's fields) is zeroed, and
 * config->struct_size is set to struct_size.  Thread: any. */
COIL_API coil_status coil_config_init(coil_config* config, uint32_t struct_size);
/* The same for a channel definition: kind action, role event, scale
 * ordinal, snap 0, weight 1, every pointer NULL.  Thread: any. */
COIL_API coil_status coil_channel_def_init(coil_channel_def* def, uint32_t struct_size);

/* Bytes coil_create would ask the allocator for (all of it, at once).
 * Returns what coil_create would return before it calls the allocator,
 * checking in the same order: the config, the channels, the memory budget
 * (COIL_ERR_OUT_OF_MEMORY, with *out_bytes still set), then the bound on
 * one tick's work (COIL_ERR_INVALID_ARGUMENT naming the cap to lower;
 * docs/DESIGN.md "Bounded cost").  Thread: any. */
COIL_API coil_status coil_memory_estimate(const coil_config* config,
                                          const coil_channel_def* channels, uint32_t channel_count,
                                          uint64_t* out_bytes);

/* Create an instance.  config may be NULL for defaults.  Channels are
 * numbered 0..channel_count-1 in the order given (at most
 * COIL_MAX_CHANNELS; at least one action and one perception channel).  The
 * one allocation an instance ever makes happens here (the only other is a
 * recorder's buffer, coil_recording_start); it holds copies of every name
 * and label name.  On failure *out is NULL, nothing is left
 * allocated, and coil_error_get(NULL) says why.  Thread: any (the new
 * instance then belongs to the calling thread until handed over). */
COIL_API coil_status coil_create(const coil_config* config, const coil_channel_def* channels,
                                 uint32_t channel_count, coil_t** out);

/* Free the instance and everything it holds.  NULL is accepted.  Every
 * string the instance returned (channel and label names, error sentence)
 * becomes invalid.  Thread: instance. */
COIL_API coil_status coil_destroy(coil_t* coil);

/* ------------------------------------------------------------------ */
/* Channels.  Thread: instance.                                        */
/* ------------------------------------------------------------------ */
COIL_API coil_status coil_channel_count(const coil_t* coil, uint32_t* out_count);
COIL_API coil_status coil_channel_find(const coil_t* coil, const char* name, uint32_t* out_index);
/* Kind (COIL_KIND_*) of channel `index`. */
COIL_API coil_status coil_channel_get_kind(const coil_t* coil, uint32_t index, int32_t* out_kind);
/* Number of labels of channel `index`. */
COIL_API coil_status coil_channel_get_label_count(const coil_t* coil, uint32_t index,
                                                  uint32_t* out_count);
/* The channel's name; valid while the instance lives. */
COIL_API coil_status coil_channel_get_name(const coil_t* coil, uint32_t index,
                                           const char** out_name);
/* The channel's labels, in declaration order. */
COIL_API coil_status coil_channel_get_labels(const coil_t* coil, uint32_t index, double* labels,
                                             uint32_t capacity, uint32_t* out_count);
/* The name of label `label_index` (declaration order) of channel `index`,
 * valid while the instance lives; *out_name is NULL when the channel was
 * declared without label_names.  COIL_ERR_OUT_OF_RANGE past its labels. */
COIL_API coil_status coil_channel_get_label_name(const coil_t* coil, uint32_t index,
                                                 uint32_t label_index, const char** out_name);

/* ------------------------------------------------------------------ */
/* The tick.  Thread: instance.  None of these allocate.               */
/* ------------------------------------------------------------------ */

/* Set channel `channel`'s value (an action or a perception channel) for
 * the tick being built (sample and hold: a channel not pushed keeps its
 * last value).  A rejected value changes nothing. */
COIL_API coil_status coil_channel_push(coil_t* coil, uint32_t channel, double value);

/* Close the tick that starts at `timestamp` (seconds, finite, larger than
 * the previous step's unless the clock was restarted since: see
 * coil_clock_reset).  Observe mode: segmentation, co-occurrence,
 * recurrence and mutual-information filtering.  Act mode: writes the
 * decision for the imitator's perceptual state.  decision may be NULL. */
COIL_API coil_status coil_step(coil_t* coil, double timestamp, coil_decision* decision);

/* Restart the clock: the next coil_step may carry any finite timestamp
 * (for a host whose clock restarted, or whose timestamps stopped
 * increasing: a step at DBL_MAX, or t + dt == t).  Everything learned is
 * kept, and so are the held channel values and act mode's last decision.
 * In observe mode the open A-event is closed at the end of the last tick
 * (its length taken to be the tick before it) and filed like any other,
 * or dropped when that end is not a finite time after its start; the
 * events that follow start afresh.  Items keep their created_at on the
 * old clock.  Changing the mode (coil_mode_set) restarts the clock too. */
COIL_API coil_status coil_clock_reset(coil_t* coil);

/* Switch mode (COIL_MODE_*).  Leaving observe mode closes the open A-event
 * and files what it yields; entering it starts fresh events.  Either way
 * the clock restarts (the next step may carry any finite timestamp) and
 * what was learned is kept.  Setting the current mode changes nothing. */
COIL_API coil_status coil_mode_set(coil_t* coil, int32_t mode);
COIL_API coil_status coil_mode_get(const coil_t* coil, int32_t* out_mode);

/* ------------------------------------------------------------------ */
/* What was learned.  None of these change what the instance learned   */
/* or its random stream.  Thread: instance (even though they take a    */
/* const pointer: they use the instance's scratch memory and error     */
/* sentence).                                                          */
/* ------------------------------------------------------------------ */

/* The act-mode decision for a perceptual state: one value per perception
 * channel, in declaration order (snapped like a push).  A random no-match
 * action is drawn from the seed and the state, so it is repeatable.  Its
 * cost is one pass over LTM's items. */
COIL_API coil_status coil_query(const coil_t* coil, const double* perception,
                                uint32_t perception_count, coil_decision* decision);

/* The decision for every perceptual state (see coil_policy_table): its
 * cost is row_count coil_query decisions, so at most
 * COIL_MAX_POLICY_ROWS x (items in LTM) item matches.  A channel set whose
 * label counts multiply to more than COIL_MAX_POLICY_ROWS is refused with
 * COIL_ERR_OUT_OF_RANGE before anything is computed or written (ask
 * coil_query for the states you need instead). */
COIL_API coil_status coil_policy_get(const coil_t* coil, coil_policy_table* table);

/* Items in LTM now. */
COIL_API coil_status coil_item_count(const coil_t* coil, uint32_t* out_count);
/* Item `index` of LTM, 0 = the oldest held.  Indices are a snapshot: an
 * item made or evicted by a later step shifts them, so follow an item by
 * its id (coil_item_find). */
COIL_API coil_status coil_item_get(const coil_t* coil, uint32_t index, coil_item_info* out);
/* The item with this id, if LTM still holds it; COIL_ERR_NOT_FOUND if not
 * (evicted, never made, or COIL_NO_ITEM).  Cost: one pass over LTM. */
COIL_API coil_status coil_item_find(const coil_t* coil, uint32_t id, coil_item_info* out);

COIL_API coil_status coil_stats_get(const coil_t* coil, coil_stats* out);

/* ------------------------------------------------------------------ */
/* Feature extraction (DESIGN.md step 1).  Angles in radians, measured  */
/* anticlockwise (x right, y up); a clockwise turn is label 1.          */
/* Thread: any (a failure sets this thread's coil_error_get(NULL)).     */
/* ------------------------------------------------------------------ */

/* angle wrapped into (-pi, pi]. */
COIL_API coil_status coil_feature_wrap_angle(double angle, double* out);

/* Turning direction between two headings `dt` seconds apart: 1 clockwise,
 * -1 anticlockwise, 0 when the turn rate is at most `dead_band` rad/s. */
COIL_API coil_status coil_feature_classify_turn(double heading_before, double heading_after,
                                                double dt, double dead_band, double* out_label);

/* Motion relative to heading from a displacement over `dt` seconds: 0 when
 * the speed is at most `dead_band`, 1 when the displacement is within
 * `forward_half_angle` of `heading`, -1 otherwise ("other than forward"). */
COIL_API coil_status coil_feature_classify_motion(double dx, double dy, double dt, double heading,
                                                  double dead_band, double forward_half_angle,
                                                  double* out_label);

/* The bearing class (COIL_BEARING_*) of the visible target nearest the
 * centre of view of an observer at (x, y) facing `heading`.  targets_xy
 * holds target_count (x, y) pairs.  out_target_index (may be NULL) gets the
 * chosen target's index, or -1 when none is visible. */
COIL_API coil_status coil_feature_classify_bearing(double x, double y, double heading,
                                                   const coil_view_cone* cone,
                                                   const double* targets_xy, uint32_t target_count,
                                                   double* out_label, int32_t* out_target_index);

/* ------------------------------------------------------------------ */
/* Model files (docs/FORMAT.md): what an instance learned, kept.        */
/* A model holds the channels, the configuration (less the allocator   */
/* and log callbacks) and every piece of learning state: a loaded      */
/* instance answers every query as the saved one did and, observing    */
/* on, learns exactly what the saved one would have.  The file is      */
/* little-endian and versioned, with a CRC-32C over the whole of it.   */
/* ------------------------------------------------------------------ */

/* Statuses of the model calls (pinned like the ones above). */
enum {
  COIL_ERR_IO = -13,            /* a file could not be opened, read or
                                   written, or a read/write callback
                                   failed                               */
  COIL_ERR_BAD_MODEL = -14,     /* not a model file, or a truncated or
                                   corrupted one                        */
  COIL_ERR_MODEL_VERSION = -15, /* the model needs a newer libcoil       */
  COIL_ERR_MODEL_SCHEMA = -16   /* the model's channels are not the ones
                                   coil_load_options.channels expects   */
};

/* Writes `size` bytes of a model; returns 0 when they were all written,
 * anything else to stop the save (COIL_ERR_IO). */
typedef int32_t (*coil_write_fn)(void* user, const void* data, uint64_t size);
/* Reads up to `size` bytes of a model into `buffer` and sets *out_read to
 * how many it read (fewer than `size` only at the end of the stream);
 * returns 0, or anything else on a failure (COIL_ERR_IO).  The loader asks
 * for exactly the model's bytes and never reads past its end. */
typedef int32_t (*coil_read_fn)(void* user, void* buffer, uint64_t size, uint64_t* out_read);

/* How a model is loaded.  Fill with coil_load_options_init, then edit;
 * NULL options are the defaults. */
typedef struct coil_load_options {
  uint32_t struct_size;
  /* 0 and channels NULL: take the model's channels, whatever they are
   * [0].  Otherwise the channels the caller expects (read as coil_create
   * reads its array); a model declaring others is refused with
   * COIL_ERR_MODEL_SCHEMA and a sentence naming the first difference. */
  uint32_t channel_count;
  const coil_channel_def* channels;
  /* The new instance's memory, as coil_config.allocator; also used for
   * the load's own buffers [all NULL]. */
  coil_allocator allocator;
  /* The new instance's log callback and its user pointer [NULL]. */
  coil_log_fn log;
  void* log_user;
} coil_load_options;

/* Fill with the defaults (as coil_config_init does).  Thread: any. */
COIL_API coil_status coil_load_options_init(coil_load_options* options, uint32_t struct_size);

/* Save the instance's model into the caller's buffer.  *out_size is set to
 * the model's size in bytes; if capacity is smaller (buffer may then be
 * NULL) nothing is written and the call returns COIL_ERR_BUFFER_TOO_SMALL,
 * which makes a size query.  The same state always saves to the same
 * bytes.  Nothing of the instance changes.  Thread: instance. */
COIL_API coil_status coil_save(const coil_t* coil, void* buffer, uint64_t capacity,
                               uint64_t* out_size);
/* Save to a file (created or replaced, whole or not at all).  The model is
 * written to a new temporary file in the same directory (the path plus
 * ".tmp-" and a unique suffix), flushed, synced and closed, then renamed
 * over `path`.  On any failure (COIL_ERR_IO) the temporary alone is
 * removed and `path` is left exactly as it was; an existing `path` that
 * is not a regular file (a device, a directory) is refused before
 * anything is created.  A replaced file keeps its permission bits; a
 * symbolic link at `path` is replaced by the file, not followed.  The
 * directory must be writable.  Thread: instance. */
COIL_API coil_status coil_save_file(const coil_t* coil, const char* path);
/* Save through a write callback, in chunks of at most 4096 bytes.
 * Thread: instance. */
COIL_API coil_status coil_save_stream(const coil_t* coil, coil_write_fn write, void* user);

/* Make a new instance from a model of `size` bytes.  A truncated,
 * corrupted, newer-version (COIL_ERR_MODEL_VERSION) or other-schema
 * (COIL_ERR_MODEL_SCHEMA) model is refused, coil_error_get(NULL) says
 * which, and *out is NULL with nothing left allocated.  The allocator is
 * called as coil_create calls it, and for the label copies of the load.
 * Thread: any (the new instance then belongs to the calling thread). */
COIL_API coil_status coil_load(const void* data, uint64_t size, const coil_load_options* options,
                               coil_t** out);
/* The same from a file (read whole into a buffer from the allocator). */
COIL_API coil_status coil_load_file(const char* path, const coil_load_options* options,
                                    coil_t** out);
/* The same through a read callback (the model's bytes into a buffer from
 * the allocator). */
COIL_API coil_status coil_load_stream(coil_read_fn read, void* user,
                                      const coil_load_options* options, coil_t** out);

/* ------------------------------------------------------------------ */
/* Recorded demonstrations (docs/FORMAT.md "Recorded demonstrations"):  */
/* a line-oriented UTF-8 text of what an observing instance learns      */
/* from: the channel schema in a header, then one line per observe-mode */
/* tick (its timestamp and every channel's label) and one per clock     */
/* restart.  Replaying a recording into a fresh instance with the same  */
/* configuration gives it the model of the instance that recorded it   */
/* (bit for bit, when that instance recorded from its creation and only */
/* observed).                                                           */
/* ------------------------------------------------------------------ */

/* Statuses of the recording calls (pinned like the ones above). */
enum {
  COIL_ERR_BAD_RECORDING = -17,   /* not a recording, or a malformed,
                                     truncated or newer-version one      */
  COIL_ERR_RECORDING_SCHEMA = -18 /* the recording's channels are not the
                                     instance's                          */
};

/* What coil_recording_reader_next read. */
enum {
  COIL_RECORDING_END = 0,        /* the recording's end line: nothing more */
  COIL_RECORDING_TICK = 1,       /* a tick: a timestamp and every label    */
  COIL_RECORDING_CLOCK_RESET = 2 /* the clock restarted (coil_clock_reset,
                                    or the instance left observe mode)  */
};

enum {
  /* The longest line of a recording, in bytes, without its newline. */
  COIL_MAX_RECORDING_LINE_BYTES = 4096
};

/* Start recording: the header (format line and channel schema) is written
 * at once through `write`, then every coil_step that learns (observe mode,
 * or act mode handed back) writes its tick (the labels held at that step,
 * the timestamp) and every close of what it learned (coil_clock_reset,
 * coil_mode_set leaving observe mode or a hand-back, the end of a
 * hand-back) a reset line, each in one call to `write`.  The recorder's buffer (about 4 KiB)
 * is the one allocation made here, from the instance's allocator; a tick
 * never allocates.  When `write` returns non-zero, the call that wrote
 * (coil_step, coil_clock_reset, coil_mode_set) has still done its work
 * (the tick was learned) but returns COIL_ERR_IO with a sentence saying
 * so, and recording stops; coil_recording_stop then reports the failure
 * again and frees the buffer.  What the instance learns never depends on
 * recording.  COIL_ERR_INVALID_ARGUMENT if a recording is already running.
 * `write` and `user` must stay valid until coil_recording_stop or
 * coil_destroy.  Thread: instance. */
COIL_API coil_status coil_recording_start(coil_t* coil, coil_write_fn write, void* user);

/* Stop recording: writes the end line and frees the recorder's buffer.
 * COIL_ERR_IO if a write failed (now, or earlier: the recording is
 * incomplete); COIL_ERR_INVALID_ARGUMENT if no recording was started.
 * coil_destroy stops a running recording without writing its end line.
 * Thread: instance. */
COIL_API coil_status coil_recording_stop(coil_t* coil);

/* A recording being read, one line at a time: its memory is one block
 * taken at open (about 350 KiB, whatever the recording's length). */
typedef struct coil_recording_reader coil_recording_reader;

/* How a reader is opened.  Fill with coil_recording_options_init; NULL
 * options are the defaults. */
typedef struct coil_recording_options {
  uint32_t struct_size;
  uint32_t reserved0; /* must be 0 */
  /* The reader's memory, as coil_config.allocator [all NULL]. */
  coil_allocator allocator;
} coil_recording_options;

/* Fill with the defaults.  Thread: any. */
COIL_API coil_status coil_recording_options_init(coil_recording_options* options,
                                                 uint32_t struct_size);

/* Open a reader and read the recording's header (up to its "ticks" line).
 * A malformed header is refused (COIL_ERR_BAD_RECORDING) with a sentence
 * naming the line and what was wrong, and *out is NULL.  Errors of every
 * reader call go to this thread's coil_error_get(NULL).
 * From `size` bytes at `data`, which must stay valid and unchanged until
 * the reader is closed (the reader reads them in place). Thread: any (the
 * reader then belongs to one thread at a time). */
COIL_API coil_status coil_recording_reader_open(const void* data, uint64_t size,
                                                const coil_recording_options* options,
                                                coil_recording_reader** out);
/* The same from a file (kept open until the reader is closed). */
COIL_API coil_status coil_recording_reader_open_file(const char* path,
                                                     const coil_recording_options* options,
                                                     coil_recording_reader** out);
/* The same through a read callback, called for chunks of up to 4096
 * bytes; `read` and `user` must stay valid until the reader is closed. */
COIL_API coil_status coil_recording_reader_open_stream(coil_read_fn read, void* user,
                                                       const coil_recording_options* options,
                                                       coil_recording_reader** out);
/* Close the reader (NULL is accepted).  Every pointer it returned becomes
 * invalid.  Thread: the reader's. */
COIL_API coil_status coil_recording_reader_close(coil_recording_reader* reader);

/* Channels the header declares (1..COIL_MAX_CHANNELS). */
COIL_API coil_status coil_recording_reader_channel_count(const coil_recording_reader* reader,
                                                         uint32_t* out_count);
/* Channel `index`'s definition, written into *out as far as
 * out->struct_size covers (fill it with coil_channel_def_init first).  Its
 * pointers (name, labels, label_names) are the reader's, valid until it is
 * closed.  An array of these, in index order, is what coil_create takes to
 * make an instance of the recording's schema.  COIL_ERR_OUT_OF_RANGE past
 * the channels. */
COIL_API coil_status coil_recording_reader_get_channel(const coil_recording_reader* reader,
                                                       uint32_t index, coil_channel_def* out);

/* Read the next line that holds something: *out_kind is COIL_RECORDING_*.
 * A tick sets *out_timestamp and writes one label per channel (channel
 * order) into `values` (capacity `capacity`, *out_count the channel
 * count); a clock reset and the end write only *out_kind (and *out_count
 * 0).  After the end every call returns COIL_RECORDING_END again.  A
 * capacity below the channel count is COIL_ERR_BUFFER_TOO_SMALL with
 * *out_count the count needed, and nothing is read.  A malformed line is
 * COIL_ERR_BAD_RECORDING with a sentence naming its line ("line 12: 3
 * values, the header declares 4 channels"); the reader then stays at that
 * error.  out_timestamp may be NULL.  Thread: the reader's. */
COIL_API coil_status coil_recording_reader_next(coil_recording_reader* reader, int32_t* out_kind,
                                                double* out_timestamp, double* values,
                                                uint32_t capacity, uint32_t* out_count);

/* Where the reader is: the number of the last line read (1 = the format
 * line) and the bytes read from the recording so far (for a progress bar);
 * either pointer may be NULL.  Thread: the reader's. */
COIL_API coil_status coil_recording_reader_get_position(const coil_recording_reader* reader,
                                                        uint64_t* out_line, uint64_t* out_bytes);

/* Feed every remaining line of the reader into `coil`, which must be in
 * observe mode and declare exactly the recording's channels (else
 * COIL_ERR_INVALID_ARGUMENT or COIL_ERR_RECORDING_SCHEMA, naming the first
 * difference, before anything changes): each tick pushes every channel's
 * label and steps at its timestamp, each clock reset calls
 * coil_clock_reset, until the end line.  A malformed line, or a tick the
 * instance refuses (a timestamp not after its clock's), stops the replay
 * with that status and a sentence naming the line (in the instance's
 * coil_error_get); the lines before it have been learned.  Thread: the
 * instance's (and the reader's). */
COIL_API coil_status coil_recording_replay(coil_t* coil, coil_recording_reader* reader);

/* ================================================================== */
/* One model, many actors (docs/ACTORS.md).                            */
/* ================================================================== */
/* A model (coil_model) is a read-only snapshot of what an instance
 * learned: as much as an act-mode decision reads (channels, LTM items, the
 * relevance mask, the act settings).  An actor (coil_actor) is one bot
 * acting from a model: it holds only its perception labels, its clock,
 * its last decision and its random stream, a few hundred bytes
 * (coil_model_get_actor_bytes).  coil_actor_step gives exactly the
 * decision an act-mode instance with the same learned state gives.
 *
 * Ownership: the caller owns both.  A model must outlive its actors:
 * coil_model_destroy with live actors returns COIL_ERR_INVALID_ARGUMENT,
 * says how many, and leaves the model as it is.
 *
 * Threads: a model never changes after creation, so any number of threads
 * may use it (and create actors from it) at once with no locking.  An
 * actor belongs to one thread at a time, as an instance does; different
 * actors may be used on different threads at once.  Destroying a model
 * while another thread creates an actor from it is the caller's race.
 *
 * Errors: models and actors hold no error sentence (an actor stays small).
 * A failed call on either says what was wrong in the calling thread's
 * sentence, coil_error_get(NULL), valid until the next failing call on
 * that thread.  Bad input changes neither object.
 *
 * Memory: a model and each actor are one block each from an allocator:
 * the model's from the instance's config.allocator (coil_model_create) or
 * the load options' (coil_model_load*), an actor's from its options'
 * allocator, else the model's.  Push, step and query never allocate. */

typedef struct coil_model coil_model;
typedef struct coil_actor coil_actor;

/* A model from the instance's learned state now: a copy, so the instance
 * may go on learning (or be destroyed).  Nothing of the instance changes.
 * Thread: the instance's. */
COIL_API coil_status coil_model_create(const coil_t* coil, coil_model** out);
/* A model from a model file saved with coil_save*, read by the same loader
 * as coil_load* (and refused as it refuses: truncated, corrupted, newer
 * version, other schema).  options as for coil_load [NULL]: its allocator
 * serves the load and the model.  Thread: any. */
COIL_API coil_status coil_model_load(const void* data, uint64_t size,
                                     const coil_load_options* options, coil_model** out);
COIL_API coil_status coil_model_load_file(const char* path, const coil_load_options* options,
                                          coil_model** out);
COIL_API coil_status coil_model_load_stream(coil_read_fn read, void* user,
                                            const coil_load_options* options, coil_model** out);
/* NULL is a no-op.  COIL_ERR_INVALID_ARGUMENT while actors of it live. */
COIL_API coil_status coil_model_destroy(coil_model* model);

/* The model's channels, indexed as in the instance it came from (so a host
 * can map names to the indices coil_actor_channel_push takes). */
COIL_API coil_status coil_model_channel_count(const coil_model* model, uint32_t* out_count);
COIL_API coil_status coil_model_channel_find(const coil_model* model, const char* name,
                                             uint32_t* out_index);
COIL_API coil_status coil_model_channel_get_kind(const coil_model* model, uint32_t index,
                                                 int32_t* out_kind);
/* The channel's name (UTF-8, valid while the model lives). */
COIL_API coil_status coil_model_channel_get_name(const coil_model* model, uint32_t index,
                                                 const char** out_name);
/* The LTM items the model holds. */
COIL_API coil_status coil_model_item_count(const coil_model* model, uint32_t* out_count);
/* Bytes one actor of this model takes from its allocator. */
COIL_API coil_status coil_model_get_actor_bytes(const coil_model* model, uint64_t* out_bytes);
/* Actors of this model not yet destroyed. */
COIL_API coil_status coil_model_get_actor_count(const coil_model* model, uint32_t* out_count);

/* How an actor is made.  Fill with coil_actor_options_init, then edit. */
typedef struct coil_actor_options {
  uint32_t struct_size;
  uint32_t reserved0; /* must be 0 */
  /* The actor's COIL_NO_MATCH_RANDOM stream [0].  An actor seeded with
   * the learner's config.seed draws what that instance draws in act mode;
   * give each bot its own seed to make them differ. */
  uint64_t seed;
  /* The actor's block [all NULL: the model's allocator]. */
  coil_allocator allocator;
} coil_actor_options;

/* Thread: any. */
COIL_API coil_status coil_actor_options_init(coil_actor_options* options, uint32_t struct_size);
/* A new actor of `model` [options NULL: the defaults].  Before its first
 * push each perception channel holds its rest label.  Thread: any. */
COIL_API coil_status coil_actor_create(const coil_model* model, const coil_actor_options* options,
                                       coil_actor** out);
/* NULL is a no-op. */
COIL_API coil_status coil_actor_destroy(coil_actor* actor);
/* Set a perception channel's label (global channel index, as the model's
 * channels; a value as coil_channel_push takes it).  An action channel is
 * COIL_ERR_INVALID_ARGUMENT: the actor's actions are its decisions. */
COIL_API coil_status coil_actor_channel_push(coil_actor* actor, uint32_t channel, double value);
/* Decide for the labels pushed, at `timestamp` (finite, increasing): as
 * coil_step in act mode (outcome MATCHED, REPEATED while the state holds,
 * NO_MATCH, RANDOM or HELD).  decision may be NULL. */
COIL_API coil_status coil_actor_step(coil_actor* actor, double timestamp, coil_decision* decision);
/* The next step may carry any finite timestamp; the last decision stays. */
COIL_API coil_status coil_actor_clock_reset(coil_actor* actor);
/* What the model decides for a perceptual state, as coil_query: one label
 * per perception channel; a random action is drawn from the learner's
 * seed and the state.  The actor's state and stream are left alone. */
COIL_API coil_status coil_actor_query(coil_actor* actor, const double* perception,
                                      uint32_t perception_count, coil_decision* decision);

/* COIL_CDEF_END */

#ifdef __cplusplus
}
#endif

#endif /* COIL_COIL_H */
