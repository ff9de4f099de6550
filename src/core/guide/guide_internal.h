/* What the guide's two files share (internal to the core): guide.c runs the cycle, the ticks
 * and the choice; predict.c the manoeuvres' motion and the covariance step under it. */
#ifndef TWINALIGN_GUIDE_INTERNAL_H
#define TWINALIGN_GUIDE_INTERNAL_H

#include "filter/model.h"
#include "twinalign/guide.h"

/** Manoeuvre man's (ta_manoeuvre - 1) motion tau seconds into it, from the motion the cycle
 * started from (g->lat ... g->roll): the nav quantities F is taken at, INS1's horizontal
 * velocity rate acc and its body rate relative to n, w_n, both in n. O(1). */
void ta_guide_motion(const ta_guide *g, int man, ta_real tau, ta_nav *nav, ta_real acc[3],
                     ta_real w_n[3]);

/** One step of g->p under manoeuvre man at tau (the step's middle): Phi P Phi^T + Q h, then
 * the velocity and attitude rows at f's noise in use and g's epoch rate. O(TA_NY TA_NX^2). */
void ta_guide_predict_step(ta_guide *g, const ta_filter *f, int man, ta_real tau);

#endif
