/*
 * The filter's models (internal to the core): error dynamics F as a sparse list, and the
 * attitude measurement Jacobians of both models. docs/filter.md derives every entry.
 * Everything here is pure and allocation-free; tests compare it with finite differences.
 */
#ifndef TWINALIGN_MODEL_H
#define TWINALIGN_MODEL_H

#include "math/rotation.h"
#include "twinalign/twinalign.h"

/** Navigation quantities the error dynamics are linearised about (INS1, mid-interval). */
typedef struct {
    ta_real lat;     /**< [rad] */
    ta_real alt;     /**< [m] */
    ta_real vel[3];  /**< E, N, U [m/s] */
    ta_real f_n[3];  /**< specific force in n [m/s^2] */
    ta_mat3 c_b1n;   /**< C_b1^n */
} ta_nav;

/**
 * F of the error model at nav (continuous time, dx/dt = F x): its dynamic rows densely in rows
 * (the static tail has none), and the same as the nonzero list F. O(TA_NY TA_NX).
 */
void ta_error_dynamics(const ta_nav *nav, ta_real rows[TA_NY][TA_NX], ta_sparse *F);

/** Dense copy of a sparse matrix (for tests and analysis tools). O(n^2). */
void ta_sparse_to_dense(const ta_sparse *s, ta_real out[TA_NX][TA_NX]);

/** Specific force in n from INS1's velocity change over dt: dv/dt + (2 w_ie + w_en) x v - g. */
void ta_specific_force(ta_real lat, ta_real alt, const ta_real v_prev[3], const ta_real v[3],
                       ta_real dt, ta_real f_n[3]);

/**
 * Jacobian of the Euler angles (theta, gamma, psi) of exp([rho x]) P with respect to rho at
 * rho = 0, rows in that order (psi = yaw = -heading). The paper's Eqs. 17-19 are this at
 * P = C_b1^n. Returns 0, or -1 where it is singular (|cos theta| or a denominator < 1e-6),
 * leaving j unspecified.
 */
int ta_euler_jacobian(const ta_mat3 *p, ta_real j[3][3]);

/**
 * Attitude residual and its Jacobian for the model, about the prediction
 * P = E C_b1^n C_hat, with e_phi = E = exp(-[phi x]) and c_hat the whole misalignment estimate
 * (mu included), both computed once per fusion by the caller:
 *   dcm:   r = log(C_b2^n P^T) (rotation vector in n), J = I; with euler_rows nonzero
 *          r = J log(C_b2^n P^T) and J the Euler Jacobian above (rows of Euler increments:
 *          rounded Euler angles have independent errors per angle, not per axis of n);
 *   paper: r = Euler(C_b2^n) - Euler(P) (theta, gamma, psi; gamma and psi wrapped), J as above.
 * The measurement is r = J (C_b1^n mu - dphi). Returns 0, or -1 if J is singular (the paper
 * model, or euler_rows).
 */
int ta_attitude_residual(int model, int euler_rows, const ta_mat3 *c_b1n, const ta_mat3 *c_b2n,
                         const ta_mat3 *e_phi, const ta_mat3 *c_hat, ta_real r[3], ta_real j[3][3]);

#endif
