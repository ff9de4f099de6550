/*
 * The slave strapdown of the transfer-alignment mode (transfer.c): one IMU sample of attitude
 * and velocity in n = ENU, b = INS2's body (right, forward, up). Internal to the core.
 */
#ifndef TWINALIGN_STRAPDOWN_H
#define TWINALIGN_STRAPDOWN_H

#include "math/rotation.h"
#include "twinalign/scalar.h"

/** What one step saw, for the covariance and the history: all at the sample's start. */
typedef struct {
    ta_mat3 c;          /* C_b^n before the update */
    ta_real w_in[3];    /* w_ie + w_en [rad/s] */
    ta_real w_cor[3];   /* 2 w_ie + w_en [rad/s] (Coriolis) */
    ta_real f_n[3];     /* specific force in n over the sample, C dvel / T [m/s^2] */
    ta_real w_nb_n[3];  /* body rate relative to n, in n: C dang / T - w_in [rad/s] */
} ta_sd_motion;

/** Earth rate w_ie^n and transport rate w_en^n [rad/s] at latitude lat [rad], height alt [m],
 * velocity v (E, N, U) [m/s]. */
void ta_sd_rates(ta_real lat, ta_real alt, const ta_real v[3], ta_real w_ie[3], ta_real w_en[3]);

/**
 * One update over T seconds from compensated increments (dang [rad], dvel [m/s], over the
 * sample) and the previous sample's (prev_dang, prev_dvel; zeros at a start):
 *   attitude: q <- q(-w_in T) q q(dang + prev_dang x dang / 12)   (two-sample coning),
 *   velocity: v <- v + (I - [w_in T x] / 2) C dv_b + (g - (2 w_ie + w_en) x v) T,
 *             dv_b = dvel + dang x dvel / 2 + (prev_dang x dvel + prev_dvel x dang) / 12
 *             (rotation and two-sample sculling), g = (0, 0, -gravity(lat, alt)).
 * q: C_b^n (scalar first, renormalised). w_ie, w_en from ta_sd_rates at the old velocity.
 * m receives what the step used and saw (ta_sd_motion), so that a caller computes none of it
 * again. O(1).
 */
void ta_sd_step(ta_real q[4], ta_real v[3], const ta_real dang[3], const ta_real dvel[3],
                const ta_real prev_dang[3], const ta_real prev_dvel[3], ta_real T, ta_real lat,
                ta_real alt, ta_sd_motion *m);

/** q <- q q(phi), renormalised: the rotation exp([phi x]) applied on the right (body side). */
void ta_quat_rotate_right(ta_real q[4], const ta_real phi[3]);

#endif
