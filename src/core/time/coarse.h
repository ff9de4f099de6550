/* The pairing's coarse time search (coarse.c; its rules: twinalign/pair.h). Internal to the core. */
#ifndef TWINALIGN_COARSE_H
#define TWINALIGN_COARSE_H

#include "twinalign/pair.h"

/** Start afresh for inputs of these resolutions (velocity [m/s], attitude [rad]; 0: exact). */
void ta_coarse_start(ta_coarse *c, ta_real vel_lsb, ta_real att_lsb);

/** Take one epoch of INS ins; returns the ta_coarse_state after it. O(TA_COARSE_LAGS). */
int ta_coarse_push(ta_coarse *c, int ins, const ta_timed_sample *e);

/** As ta_coarse_start for exact inputs, with bins of bin_us (0 < bin_us < 65,536): lags reach +-TA_COARSE_LAGS
 * bins of it (transfer alignment's search, whose channels are its own). O(TA_COARSE_LAGS). */
void ta_coarse_start_bins(ta_coarse *c, int64_t bin_us);

/** One sample of stream ins's TA_COARSE_CH channels, of time t_us (increasing per stream), as
 * ta_coarse_push takes an epoch's rates: stream 1's bins are compared against stream 0's at
 * every lag, so stream 1 is the sparser one; the offset found is that of stream 1's time base
 * against stream 0's (a stream-1 signal tagged t is stream 0's tagged t - offset). Returns the
 * ta_coarse_state after it. O(TA_COARSE_LAGS). */
int ta_coarse_add(ta_coarse *c, int ins, int64_t t_us, const ta_real ch[TA_COARSE_CH]);

#endif
