/*
 * twinalign pairing: INS2 brought to each INS1 epoch's time tag. One module for every input
 * path: the bus layer (bus.h) feeds it the epochs it assembles from CAN, the offline runner the
 * rows of two CSV files, so a CSV pair and the same data as a capture are paired by the same
 * code.
 *
 * Rules. INS2's tags are first moved by the time shift (see below): its epoch tagged t counts as
 * of t - shift. Each INS1 epoch gets INS2's epoch when the tags agree within 1 us, else INS2
 * interpolated between the two INS2 epochs around it (ta_sample_interpolate: linear in position
 * and velocity, on the rotation for attitude) when they are at most max_span_us apart: never
 * across a longer silence. INS1 epochs wait (up to TA_PAIR_QUEUE of them, oldest dropped when
 * full) for INS2 to pass their tag; INS2's last TA_PAIR_HISTORY epochs are kept for INS1 epochs
 * that come later; those INS2 cannot bracket are dropped and counted (unpaired). Epochs of each
 * INS must come with increasing tags (the caller's assembly or reader guarantees it); the two
 * streams may interleave in any order.
 *
 * Time shift and coarse search. The shift [us] is what the caller sets (ta_pair_set_shift: the
 * configured time offset) until the coarse search finds the offset between the two streams:
 * it bins each stream's rotation rate (w_nb^n, from consecutive attitudes: the same vector for
 * both INSs whatever their misalignment and lever arm) and acceleration in TA_COARSE_BIN_US
 * bins by tag, sums the squared differences of INS2's bins against INS1's at every lag within
 * +-TA_COARSE_LAGS bins (+-0.5 s by default), and decides once the best lag is unambiguous: a
 * minimum below a twentieth of the mean, every lag three bins or more away at least three
 * times as high, not at the edge, with 5 s of bins in. Sub-bin by a parabola through the
 * minimum (a few ms). The shift becomes the found offset if it differs from the shift by more
 * than TA_COARSE_APPLY_US (TA_COARSE_APPLY_QUANTISED_US for quantised outputs; smaller offsets
 * are the filter's time-offset state's). A stream
 * without rotation or acceleration changes never decides: ta_pair_coarse_state says so. The
 * paired epoch carries the shift it was paired with (ta_epoch.ins2_shift_us): the filter adds
 * it to its estimate of the remaining offset.
 *
 * Sizes (compile-time; CMake's TA_TIME_SHIFT sets them for the library and whoever links it):
 * TA_PAIR_QUEUE and TA_PAIR_HISTORY bound the offset the shift can bridge, TA_COARSE_LAGS the
 * one the coarse search can find. wide (the default): 128 each, 0.64 s at 200 Hz, and +-0.5 s;
 * narrow (the ECU presets): 24 each, 0.12 s, and +-0.1 s, for 11 KiB less RAM in float.
 *
 * C99, no heap, no OS calls; every call O(1) except ta_pair_next's bounded drop loop
 * (O(TA_PAIR_QUEUE)) and its O(log TA_PAIR_HISTORY) search, and ta_pair_push during the coarse
 * search (O(TA_COARSE_LAGS) per bin).
 */
#ifndef TWINALIGN_PAIR_H
#define TWINALIGN_PAIR_H

#include <stdint.h>

#include "twinalign/twinalign.h"

#ifdef __cplusplus
extern "C" {
#endif

#ifndef TA_PAIR_QUEUE
#define TA_PAIR_QUEUE 128 /**< INS1 epochs waiting for INS2 (0.64 s at 200 Hz) */
#endif
#ifndef TA_PAIR_HISTORY
#define TA_PAIR_HISTORY 128 /**< INS2 epochs kept for INS1 epochs to come (0.64 s at 200 Hz) */
#endif
#ifndef TA_COARSE_LAGS
#define TA_COARSE_LAGS 25 /**< coarse search: lags either side, in bins (+-0.5 s) */
#endif
#define TA_COARSE_BIN_US 20000   /**< coarse search bin [us] */
#define TA_COARSE_APPLY_US 10000 /**< a found offset further than this from the shift moves it */
#define TA_COARSE_APPLY_QUANTISED_US 60000 /**< the same for quantised outputs (ta_config's
                                      att_lsb_arcsec, vel_lsb_mps): their rates, from rounded
                                      values 5 ms apart, cannot tell lags within 3 bins apart
                                      (the paper drive through SBG frames: one seed in ten found
                                      -30 ms for 0); the time-offset state takes such offsets */
#define TA_COARSE_CH 6           /**< channels: rotation rate (3), 0.05 s x acceleration (3) */
#define TA_COARSE_RING (2 * TA_COARSE_LAGS + 1)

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

/** Coarse search state: one stream's binning (internal). */
typedef struct {
    int have;                   /* a previous sample */
    int64_t t_us;               /* its tag */
    ta_real c[3][3], v[3];      /* its attitude C_b^n and velocity */
    int have_bin;
    int64_t bin;                /* the bin being filled */
    ta_real sum[TA_COARSE_CH];
    uint32_t n;
    int64_t done;               /* last bin completed (valid once have_bin) */
    ta_real ring[TA_COARSE_RING][TA_COARSE_CH]; /* completed bins, by bin number mod size */
    int64_t stamp[TA_COARSE_RING];              /* which bin each slot holds (-1: none) */
} ta_coarse_stream;

/** Coarse search state (internal). */
typedef struct {
    int enabled;                /* searching */
    ta_real acc_weight;         /* s: the acceleration channels' weight against the rates */
    ta_real noise_floor;        /* (rad/s)^2: one rounding step's squared rate in a bin */
    int64_t bin_us;             /* the bin (TA_COARSE_BIN_US for the pairing) */
    int state;                  /* ta_coarse_state */
    ta_coarse_stream s[2];
    int have_center;
    int64_t center;             /* next INS2 bin to compare */
    ta_real ssd[TA_COARSE_RING];
    uint32_t cnt[TA_COARSE_RING];
    uint32_t centers;
    ta_real mean[TA_COARSE_RING]; /* scratch of a decision: the mean squared difference per lag */
    int64_t offset_us;          /* what it found */
} ta_coarse;

/** Coarse search outcome (ta_pair_coarse_state). */
typedef enum {
    TA_COARSE_OFF = 0,      /**< not searching (not enabled, or reset) */
    TA_COARSE_SEARCHING = 1,/**< not decided yet: too little motion so far */
    TA_COARSE_FOUND = 2     /**< decided: ta_pair_coarse_offset */
} ta_coarse_state;

/** The pairing state. Treat as opaque; read it through the functions below. */
typedef struct {
    uint32_t max_span_us;
    int64_t shift_us;                     /* INS2's epoch tagged t counts as of t - shift */
    int64_t apply_us;                     /* a coarse offset further than this moves it */
    ta_real vel_lsb;                      /* the coarser INS's velocity resolution [m/s] */
    ta_real att_lsb;                      /* and attitude resolution [rad] */
    ta_timed_sample queue[TA_PAIR_QUEUE]; /* INS1 epochs waiting, oldest at head */
    int head, n;
    ta_timed_sample hist[TA_PAIR_HISTORY]; /* INS2's newest epochs (raw tags), oldest at h_head */
    int h_head, h_n;
    ta_coarse coarse;
    ta_pair_counters count;
} ta_pair;

/** Start empty with the given span [us] (> 0). Returns TA_OK, or TA_ERR_ARG (NULL, span 0). */
ta_status ta_pair_init(ta_pair *p, uint32_t max_span_us);

/** Forget both streams (an INS clock restarted): waiting INS1 epochs count as unpaired; the
 * coarse search starts again if it was enabled; the shift is kept. O(1). NULL is ignored. */
void ta_pair_reset(ta_pair *p);

/** Set the time shift [us], |shift| <= 2^40 (see the header comment). O(1).
 * Returns TA_OK, or TA_ERR_ARG (NULL, out of range). */
ta_status ta_pair_set_shift(ta_pair *p, int64_t shift_us);

/** From a filter configuration: the shift to its time_offset_ms, and the coarse search on when
 * the offset is estimated (time_offset_sigma_ms > 0), off when it is known. What the bus layer
 * and the offline runner do at start. O(1). Returns TA_OK, or TA_ERR_ARG (NULL). */
ta_status ta_pair_time_config(ta_pair *p, const ta_config *cfg);

/** The shift in effect [us]. O(1). 0 for NULL. */
int64_t ta_pair_shift(const ta_pair *p);

/** Start (on != 0) or stop the coarse search. Starting forgets what it had gathered. O(1).
 * NULL is ignored. */
void ta_pair_coarse_enable(ta_pair *p, int on);

/** Where the coarse search is (ta_coarse_state). O(1). TA_COARSE_OFF for NULL. */
int ta_pair_coarse_state(const ta_pair *p);

/** The offset it found [us] (INS2's epoch tagged t is of time t - offset); 0 before. O(1). */
int64_t ta_pair_coarse_offset(const ta_pair *p);

/** Offer one epoch of INS ins (0 = INS1, 1 = INS2). Returns TA_OK, or TA_ERR_ARG. */
ta_status ta_pair_push(ta_pair *p, int ins, const ta_timed_sample *e);

/**
 * The next paired epoch, oldest first: 1 with out->t_us, out->ins1, out->ins2 and
 * out->ins2_shift_us set (the specific-force fields are left as they are), 0 when the oldest
 * waiting INS1 epoch still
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
