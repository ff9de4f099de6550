/* What the transfer filter's files share (transfer.c: samples and records; covariance.c;
 * history.c; fusion.c; estimate.c; transfer_blob.c). Internal to the core. */
#ifndef TWINALIGN_TRANSFER_INTERNAL_H
#define TWINALIGN_TRANSFER_INTERNAL_H

#include "math/rotation.h"
#include "twinalign/transfer.h"

#define NX TA_TX_NX
#define DEG (TA_PI / 180)
#define DPH (DEG / 3600)              /* deg/h in rad/s */
#define UG TA_R(9.80665e-6)           /* micro-g in m/s^2 */

static inline ta_real ta_tx_sq(ta_real a)
{
    return a * a;
}

/* covariance.c */

/** The variance of state i. O(n). */
ta_real ta_tx_var(const ta_tx *f, int i);

/** The slave's attitude and velocity rows opened at a start from INS1's attitude c1. O(n^2). */
void ta_tx_open_slave(ta_tx *f, const ta_mat3 *c1);

/** The static states' noise gathered since the last call added to the covariance. O(n). */
void ta_tx_add_pending_noise(ta_tx *f);

/** Every variance into [var_min, var_max]. O(n^2). */
void ta_tx_bound(ta_tx *f);

/** The covariance over one sample of T s: the slave's DCM c, specific force f_n, the rates
 * w_in (of the navigation frame) and w_cor (Coriolis) in n. O(n^2). */
void ta_tx_propagate(ta_tx *f, const ta_mat3 *c, const ta_real f_n[3], const ta_real w_in[3],
                     const ta_real w_cor[3], ta_real T);

/* history.c */

/** The slot for a new point at time t (the newest again while within hist_every_us). O(1). */
ta_tx_point *ta_tx_hist_slot(ta_tx *f, int64_t t);

/** Push point p. O(1). */
void ta_tx_hist_push(ta_tx *f, const ta_tx_point *p);

/** The slave at time t, interpolated; 0, or -1 if t is outside the history. O(TA_TX_HIST). */
int ta_tx_hist_interp(const ta_tx *f, int64_t t, ta_tx_point *out);

/* fusion.c */

/** Start the slave from INS1's record m and the first sample's increments dang. O(n^2). */
void ta_tx_start_slave(ta_tx *f, const ta_ins_sample *m, const ta_real dang[3]);

/** Fuse INS1's record m (tag t1) against the slave at t1 + dt_hat, sp, back seconds before the
 * slave's newest state; then feedback and bounds. O(n^2) per scalar. */
void ta_tx_fuse(ta_tx *f, int64_t t1, const ta_ins_sample *m, const ta_tx_point *sp,
                ta_real back);

/** The biases decoupled from every other state at their prior variances, their means kept
 * (a restored calibration: transfer_blob.c). O(TA_TX_NX). */
void ta_tx_reopen_biases(ta_tx *f);

/** Whether every state, factor and estimate of the transfer filter is finite. O(n^2). */
int ta_tx_finite(const ta_tx *f);

/* Changes in service (change.c): a lock-out of a calibrated filter re-opens the mounting and the
 * lever arm with the slave's restart (quiet: a restored calibration, no jump counted if the
 * mounting held), as does a window out of its band; at each fusion's end the test goes on. The error states folded into the
 * whole values (fusion.c). */
int ta_tx_change_suspect(ta_tx *f, int quiet);   /* 1 if a test was opened */
void ta_tx_change_tick(ta_tx *f);
void ta_tx_feedback(ta_tx *f);
void ta_tx_reopen_mounting(ta_tx *f);
void ta_tx_reopen_slave_errors(ta_tx *f);

/* The coarse stage of the slave's orientation (orient.c; transfer.h, ta_tx_orient). */

/** The stage anew (searching, or not run with tx.orientation = nominal). O(1). */
void ta_tx_orient_reset(ta_tx *f);

/** INS1's record m (tag t1), which the slave has reached: paired with the slave at the middle of
 * the interval since the last one (f->sp as scratch); a solve made due at most once a second.
 * O(TA_TX_HIST). */
void ta_tx_orient_record(ta_tx *f, int64_t t1, const ta_ins_sample *m);

/** The solve made due, if one is (called after the records are served, so that its frame is not
 * on the fusion's): decides, and sets orient.restart when the orientation found is beyond the
 * reach of the mounting the calibration started from. O(1): two 4x4 and one 3x3 Jacobi
 * decompositions. */
void ta_tx_orient_solve(ta_tx *f);

#endif
