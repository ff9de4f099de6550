/* What the dual-INS filter's files share (filter.c, fusion.c, the measurements, the noise
 * model, the estimate, the quantisation weights), and what its state blob restores through.
 * Internal to the core. */
#ifndef TWINALIGN_FILTER_INTERNAL_H
#define TWINALIGN_FILTER_INTERNAL_H

#include "math/numeric.h"
#include "math/rotation.h"
#include "twinalign/twinalign.h"

/** Nonzero if the state, the quaternion and the factors are finite and D positive. O(n^2). */
int ta_filter_finite(const ta_filter *f);

/** The largest variance state i may have (the filter keeps it below; a restored state must be). */
ta_real ta_var_ceiling(int i);

/** Initial covariance, process noise, variance bounds and measurement noise from f->cfg. */
void ta_set_noise(ta_filter *f);

/** As ta_set_noise, leaving the covariance as it is. */
void ta_noise_model(ta_filter *f);

/** Whether a measurement group learns its white noise (0 velocity, 1 attitude): not with a
 * configured output resolution, whose rounding weights stand instead (measurement.c). */
int ta_noise_learnt(const ta_filter *f, int group);

/** The measurement variance in use for a group [per epoch]: learnt (math/nis.h) or as
 * configured. O(1). */
ta_real ta_noise_in_use(const ta_filter *f, int group);

/** The estimate's misalignment angles and lever arm with their sigmas (ta_get_estimate's, without
 * its flags and health check: the change test's, on the step's stack). O(1). */
void ta_estimate_values(const ta_filter *f, ta_real angle[3], ta_real sigma[3], ta_real lever[3],
                        ta_real sigma_lever[3]);

/** The misalignment estimate C_b2^b1 = exp([mu x]) C_hat. */
void ta_estimate_dcm(const ta_filter *f, ta_mat3 *c);

/** C_b^n of an INS sample (conventions: Rz(-heading) Rx(pitch) Ry(roll)). */
void ta_attitude_dcm(const ta_ins_sample *s, ta_mat3 *c);

/** Recompute the fields derived from the state once per fusion (e_phi, c_est). */
void ta_refresh_derived(ta_filter *f);

/**
 * One scalar measurement z = h x + v, var(v) = r, h given by its m nonzeros (idx, val), of
 * measurement group 0 (velocity) or 1 (attitude): Bierman's update of the factors, innovation
 * gate (cfg.gate_sigma), the group's consistency monitor, the state correction summed into dx. innov is the residual against the prior; the part of this fusion already in
 * dx is taken off it here. Returns 0, or 1 if the gate rejected it (counted). O(n^2).
 */
int ta_scalar_update(ta_filter *f, int group, const int *idx, const ta_real *val, int m,
                     ta_real innov, ta_real r, ta_real dx[TA_NX]);

/* Changes in service (change.c). ta_change_suspect: a group re-opened on evidence (its updates
 * gated), or quietly (quiet != 0: a resume or a long gap, no jump counted if the mounting held); a
 * calibrated filter re-opens its mounting and lever arm and keeps the calibration aside. ta_change_tick: at each fusion, after the correction, tells a mounting change from a
 * solution jump once the data can. O(n^2) each (the estimate), ta_change_tick O(1) when no
 * change is open. */
void ta_change_suspect(ta_filter *f, int quiet);
void ta_change_tick(ta_filter *f);

/** INS1's motion at an epoch, from the step since the previous one (measurement.c): what the
 * time offset and the lever arm act through. All zero on a time line's first epoch. */
typedef struct {
    ta_real w[3];  /**< body rate relative to n, in n, w_nb^n [rad/s] */
    ta_real a[3];  /**< velocity rate in n [m/s^2] */
    ta_real wl[3]; /**< w at t - dt (the lever arm's velocity at INS2's record) */
} ta_motion;

/** INS1's rates over the step since the previous epoch (of its middle, t - h/2), brought to
 * t - dt/2 where the measurements need them (w, a) and to t - dt (wl); the step's own rates are
 * kept in f for the next epoch's extrapolation. */
void ta_ins1_motion(ta_filter *f, const ta_epoch *e, const ta_mat3 *c1, ta_motion *m);

/** The lever arm estimate in n: C_b1^n r. */
void ta_lever_n(const ta_filter *f, const ta_mat3 *c1, ta_real r_n[3]);

/* out = exp([rho x]) c to second order in rho, for |rho| < 0.02 rad (measurement.c). */
void ta_rotate_small(const ta_real rho[3], const ta_mat3 *c, ta_mat3 *out);

/* The measurements (measurement.c): a residual into the sums at every epoch, a fusion of the
 * averages at every fusion (each returns nonzero if an update was gated). */
/* Quantised outputs (quantisation.c): whether any LSB is set, and this epoch's weights of the
 * five residuals (dV_E, dV_N, theta, gamma, psi), r / (r + rounding variance), in (0, 1]. */
int ta_quantised(const ta_config *c);
void ta_quantisation_weights(ta_filter *f, const ta_epoch *e, ta_real w[5]);

void ta_velocity_residual(ta_filter *f, const ta_epoch *e, const ta_mat3 *c1, const ta_motion *m,
                          const ta_real wq[5]);
int ta_velocity_fuse(ta_filter *f, ta_real dx[TA_NX]);
void ta_attitude_residual_sum(ta_filter *f, const ta_epoch *e, const ta_mat3 *c1,
                              const ta_mat3 *c2, const ta_motion *m, const ta_real wq[5]);
int ta_attitude_fuse(ta_filter *f, const ta_mat3 *c1, ta_real dx[TA_NX]);

#endif
