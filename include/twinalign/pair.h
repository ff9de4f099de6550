/*
 * twinalign pairing: INS2 brought to each INS1 epoch's time tag. One module for every input
 * path: the bus layer (bus.h) feeds it the epochs it assembles from CAN, the offline runner the
 * rows of two CSV files, so a CSV pair and the same data as a capture are paired by the same
 * code.
 *
 * Rules. Each INS1 epoch gets INS2's epoch when the tags agree within 1 us, else INS2
 * interpolated between the two INS2 epochs around it (ta_sample_interpolate: linear in position
 * and velocity, on the rotation for attitude) when they are at most max_span_us apart: never
 * across a longer silence. INS1 epochs wait (up to TA_PAIR_QUEUE of them, oldest dropped when
 * full) for INS2 to pass their tag; those INS2 cannot bracket are dropped and counted
 * (unpaired). Epochs of each INS must come with increasing tags (the caller's assembly or
 * reader guarantees it); the two streams may interleave in any order.
 *
 * C99, no heap, no OS calls; every call O(1) except ta_pair_next's bounded drop loop
 * (O(TA_PAIR_QUEUE)).
 */
#ifndef TWINALIGN_PAIR_H
#define TWINALIGN_PAIR_H

#include <stdint.h>

#include "twinalign/twinalign.h"

#ifdef __cplusplus
extern "C" {
#endif

#define TA_PAIR_QUEUE 16 /**< INS1 epochs waiting for INS2 (80 ms at 200 Hz) */

/** An INS epoch with its time tag. */
typedef struct {
    int64_t t_us;       /**< time tag [us] */
    ta_ins_sample s;
} ta_timed_sample;

/** Counters; they only grow (until ta_pair_init). */
typedef struct {
    uint32_t paired;       /**< INS1 epochs paired (exact + interpolated) */
    uint32_t interpolated; /**< of which interpolated */
    uint32_t unpaired;     /**< INS1 epochs dropped: no INS2 around them, or the queue full */
} ta_pair_counters;

/** The pairing state. Treat as opaque; read it through the functions below. */
typedef struct {
    uint32_t max_span_us;
    ta_timed_sample queue[TA_PAIR_QUEUE]; /* INS1 epochs waiting, oldest at head */
    int head, n;
    ta_timed_sample prev, last;           /* INS2's two newest epochs */
    int n2;                               /* of them held: 0, 1 or 2 */
    ta_pair_counters count;
} ta_pair;

/** Start empty with the given span [us] (> 0). Returns TA_OK, or TA_ERR_ARG (NULL, span 0). */
ta_status ta_pair_init(ta_pair *p, uint32_t max_span_us);

/** Forget both streams (an INS clock restarted): waiting INS1 epochs count as unpaired. O(1).
 * NULL is ignored. */
void ta_pair_reset(ta_pair *p);

/** Offer one epoch of INS ins (0 = INS1, 1 = INS2). Returns TA_OK, or TA_ERR_ARG. */
ta_status ta_pair_push(ta_pair *p, int ins, const ta_timed_sample *e);

/**
 * The next paired epoch, oldest first: 1 with out->t_us, out->ins1 and out->ins2 set (the
 * specific-force fields are left as they are), 0 when the oldest waiting INS1 epoch still
 * waits for INS2 (or none waits), -1 on NULL. INS1 epochs INS2 can no longer bracket are
 * dropped on the way (counted). Call until it returns 0 after every push.
 */
int ta_pair_next(ta_pair *p, ta_epoch *out);

/** The counters. O(1). NULL for a NULL p. */
const ta_pair_counters *ta_pair_counts(const ta_pair *p);

/** INS1 epochs waiting. O(1). */
int ta_pair_waiting(const ta_pair *p);

/** Time tag of the i-th waiting INS1 epoch (0 = oldest); 0 if there is none. O(1). */
int64_t ta_pair_waiting_t(const ta_pair *p, int i);

/** Give up the waiting INS1 epochs (the end of the input): they count as unpaired. O(1). */
void ta_pair_flush(ta_pair *p);

#ifdef __cplusplus
}
#endif

#endif /* TWINALIGN_PAIR_H */
