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
 * strings), per instance until coil_destroy (channel names), or valid until
 * the next call on the same instance or thread (error sentences).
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

/* COIL_CDEF_BEGIN: everything from here to COIL_CDEF_END is plain C
 * declarations that FFI readers (LuaJIT ffi.cdef, cffi) take as they are,
 * once the word COIL_API is removed. */

/* ------------------------------------------------------------------ */
/* Status codes: 0 is success, failures are negative and pinned.       */
/* ------------------------------------------------------------------ */
typedef int32_t coil_status;
enum {
  COIL_OK = 0,
  COIL_ERR_NULL_ARGUMENT = -1,    /* a required pointer is NULL           */
  COIL_ERR_STRUCT_SIZE = -2,      /* struct_size too small or zero        */
  COIL_ERR_INVALID_ARGUMENT = -3, /* a value is out of its allowed range  */
  COIL_ERR_OUT_OF_MEMORY = -4,    /* allocator failed or budget exceeded  */
  COIL_ERR_UNKNOWN_CHANNEL = -5,  /* channel index or name not declared   */
  COIL_ERR_BAD_VALUE = -6,        /* NaN, infinity or undeclared label    */
  COIL_ERR_TIMESTAMP = -7,        /* timestamp not finite or not increasing */
  COIL_ERR_BUFFER_TOO_SMALL = -8, /* output capacity too small; count says
                                     how much is needed                   */
  COIL_ERR_WRONG_LENGTH = -9,     /* an input array has the wrong length  */
  COIL_ERR_OUT_OF_RANGE = -10,    /* an index past the end                */
  COIL_ERR_INTERNAL = -11         /* a bug in libcoil; please report it   */
};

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
  COIL_NO_MATCH_NONE = 0,  /* no decision: rest labels, outcome NO_MATCH   */
  COIL_NO_MATCH_HOLD = 1,  /* hold the last action, outcome HELD           */
  COIL_NO_MATCH_RANDOM = 2 /* a seeded random action, outcome RANDOM       */
};

/* How the joint of the 2x2 table is smoothed toward independence. */
enum {
  COIL_SMOOTHING_GLOBAL = 0, /* lambda = N / (N + kappa)                    */
  COIL_SMOOTHING_SUPPORT = 1 /* lambda = n11 / (n11 + kappa)                */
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

/* Where a new item's A-prototype comes from. */
enum {
  COIL_PROTOTYPE_SEED = 0,     /* the seed candidate's (the paper)          */
  COIL_PROTOTYPE_CENTROID = 1, /* the mean of the candidates inside both
                                  of its spheres; the radii are kept      */
  COIL_PROTOTYPE_MAJORITY = 2  /* per channel, the label most of those
                                 candidates are nearest to               */
};

/* Item kinds. */
enum { COIL_ITEM_MOTIVATION = 0, COIL_ITEM_EXPECTATION = 1 };

/* Decision outcomes. */
enum {
  COIL_OUTCOME_NONE = 0,     /* observe mode: no decision was made          */
  COIL_OUTCOME_MATCHED = 1,  /* an item matched the new perceptual state    */
  COIL_OUTCOME_REPEATED = 2, /* state unchanged: the last decision again    */
  COIL_OUTCOME_NO_MATCH = 3, /* nothing matched: rest labels                */
  COIL_OUTCOME_RANDOM = 4,   /* nothing matched: a seeded random action     */
  COIL_OUTCOME_HELD = 5      /* nothing matched: the last action held       */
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
 * coil_destroy of the instance they were given to; a tick never allocates. */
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
/* Configuration.  Fill with coil_config_init, then edit.              */
/* ------------------------------------------------------------------ */
typedef struct coil_config {
  uint32_t struct_size;
  uint32_t stm_capacity;              /* AP-events kept in STM (25)        */
  double t_a;                         /* A-subevent match threshold (0)    */
  double t_p;                         /* P-subevent match threshold (0)    */
  uint32_t mtm_capacity;              /* candidates kept in MTM            */
  uint32_t mtm_min;                   /* candidates before MI filtering    */
  double mi_threshold;                /* smallest I that makes an item     */
  double kappa;                       /* smoothing constant of the joint   */
  uint32_t max_segments_per_subevent; /* longest run of segments           */
  uint32_t max_span_channels;         /* most channels in one span         */
  double max_a_event_seconds;         /* an A-event closes at this length  */
  int32_t expectation_fallback;       /* 1: use Expectation items when no
                                         Motivation item matches            */
  int32_t no_match_policy;            /* COIL_NO_MATCH_*                   */
  uint64_t seed;                      /* seeds the random no-match action  */
  uint32_t ltm_capacity;              /* items kept in LTM                 */
  uint32_t timeline_capacity;         /* change records kept for events    */
  uint32_t max_pairs_per_ap_event;    /* distinct coinciding pairs stored  */
  uint32_t max_subevents_per_event;   /* distinct subevent values per event */
  int32_t mi_smoothing;               /* COIL_SMOOTHING_*                  */
  int32_t mi_measure;                 /* COIL_MI_*                         */
  int32_t conflict_rule;              /* COIL_CONFLICT_*                   */
  int32_t reserved0;                  /* must be 0                         */
  coil_allocator allocator;           /* all NULL: the C library's         */
  uint64_t memory_budget;             /* bytes; 0 = no limit               */
  coil_log_fn log;                    /* NULL: no logging                  */
  void* log_user;
  int32_t log_level;                 /* least level passed to log         */
  int32_t reserved1;                 /* must be 0                         */
  int32_t skip_universal_categories; /* 1: the MI search never takes a
                                        P-radius whose category holds every
                                        perceptual state of its span (such
                                        a "category" only tells the
                                        perception-first flag apart);
                                        0: the literal search (1)          */
  int32_t reserved2;                 /* must be 0                         */
  int32_t item_prototype;            /* COIL_PROTOTYPE_*: the A-prototype,
                                        whose nearest labels are the
                                        item's action                      */
  int32_t reserved3;                 /* must be 0                         */
  double min_a_subevent_seconds;     /* A-subevents shorter than this make
                                        no candidate (0: none dropped)     */
  double relevance_alpha;            /* 0..1: items over a perception
                                        channel decide only once the
                                        demonstration shows the expert's
                                        actions depend on it, at this
                                        family-wise error rate; 1: every
                                        channel (0.3)                      */
  uint32_t max_relevant_channels;    /* 1..64: most perception channels
                                        learning collects evidence on at
                                        once, the strongest first (6)      */
  uint32_t reserved4;                /* must be 0                         */
} coil_config;

/* One channel.  Fill with coil_channel_def_init, then edit. */
typedef struct coil_channel_def {
  uint32_t struct_size;
  int32_t kind;                   /* COIL_KIND_*                          */
  const char* name;               /* UTF-8, unique, not empty             */
  const double* labels;           /* label_count distinct finite labels   */
  const char* const* label_names; /* NULL, or label_count UTF-8 names     */
  uint32_t label_count;           /* 1..255 (2.. for an action channel)   */
  int32_t role;                   /* perception only: COIL_ROLE_*         */
  double rest;                    /* action: the "not doing this" label;
                                     perception: the value before the
                                     first push. Must be a declared label. */
  int32_t scale;                  /* COIL_SCALE_*                         */
  int32_t snap;                   /* 1: off-label values snap to the
                                     nearest label; 0: they are an error   */
  double weight;                  /* distance weight, > 0 (1)             */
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
  int32_t item_id;           /* the item used, or -1                     */
  int32_t item_kind;         /* COIL_ITEM_*, or -1                       */
  double mutual_information; /* the item's I, or 0                       */
  double* actions;
  uint32_t actions_capacity;
  uint32_t action_count;
} coil_decision;

/* The whole policy: one row per combination of declared perception labels,
 * rows in odometer order (the last perception channel varies fastest).
 * Every array is the caller's and holds `row_capacity` rows; matrices are
 * row-major.  Any array may be NULL if the caller does not want it.  If
 * row_capacity is too small, nothing is written, row_count says how many
 * rows are needed and the call returns COIL_ERR_BUFFER_TOO_SMALL. */
typedef struct coil_policy_table {
  uint32_t struct_size;
  uint32_t row_capacity;     /* in                                       */
  uint32_t row_count;        /* out                                      */
  uint32_t perception_count; /* out: perception channels (columns)       */
  uint32_t action_count;     /* out: action channels (columns)           */
  uint32_t reserved0;
  double* perception;         /* row_capacity x perception_count          */
  double* actions;            /* row_capacity x action_count: the choice  */
  int32_t* outcome;           /* COIL_OUTCOME_* of the choice             */
  int32_t* item_id;           /* the item chosen, or -1                   */
  double* mutual_information; /* its I                                    */
  double* runner_up_actions;  /* the best matching item proposing another
                                 action; rest labels if none              */
  int32_t* runner_up_item_id; /* or -1                                    */
  double* runner_up_mutual_information;
} coil_policy_table;

/* One long-term-memory item.  `means` is the caller's buffer with one
 * double per channel (declaration order): the prototype's time-weighted
 * mean label on an ordinal channel, its most frequent label on a nominal
 * one, NaN outside the item's spans. */
typedef struct coil_item_info {
  uint32_t struct_size;
  uint32_t id;      /* stable while the item lives                       */
  int32_t kind;     /* COIL_ITEM_*                                       */
  uint32_t support; /* candidates that built it (merges add up)          */
  uint64_t a_span;  /* bit i set: channel i is in the A-span             */
  uint64_t p_span;  /* bit i set: channel i is in the P-span             */
  double radius_a;
  double radius_p;
  double mutual_information;
  double created_at; /* timestamp of the step that made it               */
  double* means;
  uint32_t means_capacity;
  uint32_t means_count;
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
} coil_stats;

/* Parameters of the bearing helper.  Angles in radians. */
typedef struct coil_view_cone {
  uint32_t struct_size;
  uint32_t reserved0;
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
 * sizeof(coil_config); only that many bytes are written.  Thread: any. */
COIL_API coil_status coil_config_init(coil_config* config, uint32_t struct_size);
COIL_API coil_status coil_channel_def_init(coil_channel_def* def, uint32_t struct_size);

/* Bytes coil_create would ask the allocator for (all of it, at once).
 * Thread: any. */
COIL_API coil_status coil_memory_estimate(const coil_config* config,
                                          const coil_channel_def* channels, uint32_t channel_count,
                                          uint64_t* out_bytes);

/* Create an instance.  config may be NULL for defaults.  Channels are
 * numbered 0..channel_count-1 in the order given (at most 64; at least one
 * action and one perception channel).  The one allocation an instance ever
 * makes happens here.  On failure *out is NULL, nothing is left allocated,
 * and coil_error_get(NULL) says why.  Thread: any (the new instance then
 * belongs to the calling thread until handed over). */
COIL_API coil_status coil_create(const coil_config* config, const coil_channel_def* channels,
                                 uint32_t channel_count, coil_t** out);

/* Free the instance and everything it holds.  NULL is accepted.  Every
 * string the instance returned (channel names, error sentence) becomes
 * invalid.  Thread: instance. */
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

/* ------------------------------------------------------------------ */
/* The tick.  Thread: instance.  None of these allocate.               */
/* ------------------------------------------------------------------ */

/* Set channel `channel`'s value for the tick being built (sample and hold:
 * a channel not pushed keeps its last value).  A rejected value changes
 * nothing. */
COIL_API coil_status coil_channel_push(coil_t* coil, uint32_t channel, double value);

/* Close the tick that starts at `timestamp` (seconds, finite, larger than
 * the previous step's).  Observe mode: segmentation, co-occurrence,
 * recurrence and mutual-information filtering.  Act mode: writes the
 * decision for the imitator's perceptual state.  decision may be NULL. */
COIL_API coil_status coil_step(coil_t* coil, double timestamp, coil_decision* decision);

/* Switch mode (COIL_MODE_*).  Leaving observe mode closes the open A-event
 * and files what it yields; entering it starts fresh events.  What was
 * learned is kept either way. */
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
 * action is drawn from the seed and the state, so it is repeatable. */
COIL_API coil_status coil_query(const coil_t* coil, const double* perception,
                                uint32_t perception_count, coil_decision* decision);

COIL_API coil_status coil_policy_get(const coil_t* coil, coil_policy_table* table);

COIL_API coil_status coil_item_count(const coil_t* coil, uint32_t* out_count);
/* Item `index` (0 = oldest) of LTM. */
COIL_API coil_status coil_item_get(const coil_t* coil, uint32_t index, coil_item_info* out);

COIL_API coil_status coil_stats_get(const coil_t* coil, coil_stats* out);

/* ------------------------------------------------------------------ */
/* Feature extraction (DESIGN.md step 1).  Angles in radians, measured  */
/* anticlockwise (x right, y up); a clockwise turn is label 1.          */
/* Thread: any (a failure sets this thread's coil_error_get(NULL)).    */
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

/* COIL_CDEF_END */

#ifdef __cplusplus
}
#endif

#endif /* COIL_COIL_H */
