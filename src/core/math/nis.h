/*
 * The consistency monitor both filters keep per measurement group (ta_nis, twinalign.h): are
 * the innovations as large as the filter's own uncertainty says they should be? A scalar
 * update's normalised innovation squared, nu^2 / (h P h' + r), is chi-square with one degree
 * of freedom when the model fits, and the sequential updates of one fusion are independent of
 * each other (each innovation is taken after the ones before it), so a window's sum over n of
 * them is chi-square with n. Innovations too large for it (noise set too low, a correlated
 * error the model treats as white, a model that does not fit) make the estimate's sigmas lie;
 * too small only make them pessimistic. Gated updates count too (clipped): a filter that gates
 * most of its data is the first thing this must see.
 */
#ifndef TWINALIGN_NIS_H
#define TWINALIGN_NIS_H

#include <stdint.h>

#include "twinalign/twinalign.h"

/** Each NIS is clipped here (6 sigma, the default gate): one outlier moves a window's sum by
 * at most this, a window gated throughout reads this. */
#define TA_NIS_CLIP 36

/** A window is tested only with at least this many updates in it (else it stays open). */
#define TA_NIS_MIN_N 20u

/** ta_nis.verdict bits: the window's mean NIS above its band; more than TA_NIS_GATED_FRAC of
 * its updates gated. */
#define TA_NIS_OUT 1u
#define TA_NIS_GATED 2u
#define TA_NIS_GATED_FRAC TA_R(0.1)

/** The band's upper edge for a mean of n NIS: the chi-square(n) quantile at z = 3.72 (one
 * window in 10^4 of a filter that fits goes over it; Wilson-Hilferty), divided by n, but at
 * least TA_NIS_FLOOR: over hundreds of updates the test would otherwise see a variance 10 %
 * off, which moves no estimate by its sigma. O(1). */
#define TA_NIS_FLOOR TA_R(1.5)
ta_real ta_nis_band(uint32_t n);

/** ta_nis.t0_us of no window open. */
#define TA_NIS_NONE INT64_MIN

/** Start empty: no window closed, none open. O(1). */
void ta_nis_reset(ta_nis *m);

/** One scalar update's innovation nu and its variance s (> 0), gated or not. O(1). */
void ta_nis_add(ta_nis *m, ta_real nu, ta_real s, int gated);

/** At a fusion at t_us: opens the window if none is, closes and tests it once it has lasted
 * window_us with at least TA_NIS_MIN_N updates in it. Returns 1 if a window closed (its
 * verdict, mean and gated fraction are then in m), else 0. O(1). */
int ta_nis_tick(ta_nis *m, int64_t t_us, int64_t window_us);

/*
 * The white noise each filter learns for a group, from the differences of its residuals
 * rather than from its innovations: a difference of neighbouring residuals cancels what the
 * states explain (they change slowly against the measurement rate) and keeps the white noise,
 * whatever the filter's covariance says; learning it from the innovations instead (covariance
 * matching, Sage-Husa) feeds an overconfident covariance back into the noise, and a noise set
 * 30x too low then corrupted the states before it was learnt (measured: dpsi 200 arcsec off at
 * a 3 arcsec sigma, "converged"). The mean of the differences squared over their variance
 * factor is a running mean over the last TA_NIS_WHITE_N of them.
 */
#define TA_NIS_WHITE_N 1000u  /* the running mean's memory [differences] */
#define TA_NIS_WHITE_MIN 10u  /* differences before the learnt noise is used */

/** A new chain of residuals starts (a new batch, a restarted slave): no difference across. */
void ta_nis_chain_break(ta_nis *m);

/** The dual filter: the n <= 3 components of one epoch's residual r, the state held since the
 * chain began (within one batch): first differences, variance 2 sigma^2 each. O(n). */
void ta_nis_diff1(ta_nis *m, const ta_real *r, int n);

/** Transfer alignment: one record's residuals z (taken against the slave as corrected after
 * the last record) and post, the posterior residuals the same record leaves (what the slave
 * corrected by this record's update would read; nu r / s of a scalar update, nu if gated).
 * z_k - post_(k-1) is the change of the data between two records whatever the correction was
 * (the correction moves both alike), and its difference over three records cancels the slave's
 * drift: second differences, variance 6 sigma^2 each. O(n). */
void ta_nis_diff2(ta_nis *m, const ta_real *z, const ta_real *post, int n);

/** The variance to use for a group configured at r [per residual]: the white noise learnt,
 * but never below r (on data quieter than configured the sigmas stay pessimistic) nor above
 * learn_max^2 r; before TA_NIS_WHITE_MIN differences were taken, learn_max^2 r (an update
 * fused with a noise 30x too low counts as 900 later ones: the first ones, made before the
 * noise is known, must not decide the estimate); r when learn_max <= 1. O(1). */
ta_real ta_nis_noise(const ta_nis *m, ta_real r, ta_real learn_max);

#endif
