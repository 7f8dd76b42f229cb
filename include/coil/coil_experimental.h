/*
 * libcoil experimental interface: research knobs outside the ABI promise.
 *
 * Everything here may change or disappear in any release, patch releases
 * included: the knobs, their numbers, their ranges, the functions.  Its
 * symbols are exported (coil_*) but the ABI guard (abi/abi.sh) does not
 * pin them: every function here has "experimental" in its name, which is
 * how abi/experimental.abignore leaves it out of the baseline.  Define COIL_EXPERIMENTAL_API before
 * including this header to say you know that (zstd's ZSTD_STATIC_LINKING_ONLY is the model):
 *
 *     #define COIL_EXPERIMENTAL_API
 *     #include <coil/coil_experimental.h>
 *
 * A knob is set in a coil_config (after coil_config_init) and lives in its
 * private `experimental` storage, so a config built without this header is
 * unaffected: coil_config_init writes every knob's default.  The knobs exist
 * for the arena's sweeps (docs/ARENA.md); docs/PARAMETERS.md says what each
 * showed.
 */
#ifndef COIL_COIL_EXPERIMENTAL_H
#define COIL_COIL_EXPERIMENTAL_H

#if !defined(COIL_EXPERIMENTAL_API)
#error \
    "coil/coil_experimental.h: define COIL_EXPERIMENTAL_API before including it (its interface may change in any release)"
#endif

#include "coil.h"

#ifdef __cplusplus
extern "C" {
#endif

/* COIL_CDEF_BEGIN (experimental): plain C declarations for FFI readers, as
 * in coil.h, up to the end marker below. */

/* The knobs, numbered from 1000 so that they never meet a stable value.
 * Values are doubles; an enumeration knob takes its enum's integer. */
enum {
  /* The smoothing constant kappa of the MI filter's 2x2 table; finite,
   * >= 0 [1]. */
  COIL_EXPERIMENTAL_KAPPA = 1000,
  /* How the joint of the 2x2 table is smoothed toward independence:
   * COIL_SMOOTHING_* [COIL_SMOOTHING_GLOBAL]. */
  COIL_EXPERIMENTAL_MI_SMOOTHING = 1001,
  /* 1: the MI search never takes a P-radius whose category holds every
   * perceptual state of its span (such a "category" only tells the
   * perception-first flag apart); 0: the literal search.  0 or 1 [1]. */
  COIL_EXPERIMENTAL_SKIP_UNIVERSAL_CATEGORIES = 1002,
  /* Where a new item's A-prototype comes from: COIL_PROTOTYPE_*
   * [COIL_PROTOTYPE_SEED]. */
  COIL_EXPERIMENTAL_ITEM_PROTOTYPE = 1003,
  /* How recurrence is found: COIL_RECURRENCE_* [COIL_RECURRENCE_STM]. */
  COIL_EXPERIMENTAL_RECURRENCE = 1004
};

/* Values of COIL_EXPERIMENTAL_MI_SMOOTHING. */
enum {
  COIL_SMOOTHING_GLOBAL = 0, /* lambda = N / (N + kappa)                    */
  COIL_SMOOTHING_SUPPORT = 1 /* lambda = n11 / (n11 + kappa)                */
};

/* Values of COIL_EXPERIMENTAL_ITEM_PROTOTYPE. */
enum {
  COIL_PROTOTYPE_SEED = 0,     /* the seed candidate's (the paper)          */
  COIL_PROTOTYPE_CENTROID = 1, /* the mean of the candidates inside both
                                  of its spheres; the radii are kept      */
  COIL_PROTOTYPE_MAJORITY = 2  /* per channel, the label most of those
                                  candidates are nearest to               */
};

/* Values of COIL_EXPERIMENTAL_RECURRENCE (docs/DESIGN.md "Episodic
 * memory"). */
enum {
  COIL_RECURRENCE_STM = 0,     /* a pair recurs when one of the last
                                  stm_capacity AP-events holds it (the
                                  paper's STM, within t_a and t_p)        */
  COIL_RECURRENCE_EPISODIC = 1 /* when any earlier AP-event held it
                                  exactly: the paper's SVII-B episodic
                                  memory, stm_capacity x
                                  max_pairs_per_ap_event distinct pairs
                                  with counts; t_a and t_p must be 0      */
};
/* Set knob `knob` of a config filled by coil_config_init.  An unknown knob
 * or a value outside its range is COIL_ERR_INVALID_ARGUMENT (the config is
 * left as it was).  Thread: any. */
COIL_API coil_status coil_config_set_experimental(coil_config* config, int32_t knob, double value);
/* The knob's value in `config`.  Thread: any. */
COIL_API coil_status coil_config_get_experimental(const coil_config* config, int32_t knob,
                                                  double* out_value);

/* One M-E candidate of mid-term memory in symbolic form (docs/API.md
 * "Candidates"): on each channel of its spans, the declared label nearest
 * its prototype (the mean label of an ordinal channel, the most frequent
 * label of a nominal one); NaN outside them.  `labels` is the caller's
 * buffer with one double per channel (declaration order).  The paper's
 * SVII-A decision tree learns from these (the arena's "cand" row). */
typedef struct coil_experimental_candidate {
  uint32_t struct_size;
  int32_t kind;    /* COIL_ITEM_MOTIVATION (the perception started first)
                      or COIL_ITEM_EXPECTATION (the action did)           */
  uint64_t a_span; /* bit i set: channel i is in the A-span              */
  uint64_t p_span; /* bit i set: channel i is in the P-span              */
  double* labels;
  uint32_t label_capacity;
  uint32_t label_count;
  /* --- Appended to the first layout (written if struct_size covers it). */
  /* 1 when this is the first candidate its closing A-event brought (the
   * candidates up to the next such one came from the same A-event; after
   * eviction the oldest may be the rest of one); else 0.
   * COIL_NO_MATCH_TREE's tree counts equal cases of one A-event once. */
  int32_t batch_start;
} coil_experimental_candidate;
/* The candidates mid-term memory holds now (at most mtm_capacity; the
 * newest last, so that after a step the coil_stats.candidates made since
 * the last call are the last ones, when no more than this).  Thread:
 * instance. */
COIL_API coil_status coil_experimental_candidate_count(const coil_t* coil, uint32_t* out_count);
/* Candidate `index`, 0 the oldest.  An index past the count is
 * COIL_ERR_OUT_OF_RANGE; out->labels too small for the channels,
 * COIL_ERR_BUFFER_TOO_SMALL (nothing written).  Thread: instance. */
COIL_API coil_status coil_experimental_candidate_get(const coil_t* coil, uint32_t index,
                                                     coil_experimental_candidate* out);
/* The perception channels decisions may depend on now, as a mask of
 * channel indices (bit i: channel i): the relevant ones, or the collected
 * ones standing in until one is (docs/DESIGN.md "Relevance").  Items over
 * others are not used, and COIL_NO_MATCH_TREE's tree splits on these
 * alone.  Thread: instance. */
COIL_API coil_status coil_experimental_usable_channels(const coil_t* coil, uint64_t* out_mask);

/* COIL_CDEF_END (experimental) */

#ifdef __cplusplus
}
#endif

#endif /* COIL_COIL_EXPERIMENTAL_H */
