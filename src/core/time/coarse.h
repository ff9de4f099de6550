/* The pairing's coarse time search (coarse.c; its rules: twinalign/pair.h). Internal to the core. */
#ifndef TWINALIGN_COARSE_H
#define TWINALIGN_COARSE_H

#include "twinalign/pair.h"

/** Start afresh for inputs of these resolutions (velocity [m/s], attitude [rad]; 0: exact). */
void ta_coarse_start(ta_coarse *c, ta_real vel_lsb, ta_real att_lsb);

/** Take one epoch of INS ins; returns the ta_coarse_state after it. O(TA_COARSE_LAGS). */
int ta_coarse_push(ta_coarse *c, int ins, const ta_timed_sample *e);

#endif
