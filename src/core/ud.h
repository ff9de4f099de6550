/*
 * UD-factorised covariance, P = U D U^T with U unit upper triangular (internal to the core).
 *
 * Why: the float32 build must hold variances that differ by 1e-9 along strongly coupled
 * directions (level tilt vs accelerometer bias, platform angle vs misalignment). A factorised
 * form needs half the dynamic range of P itself and stays positive definite by construction.
 * Storage: ta_ud (twinalign.h); entries of u below the diagonal are zero and unused.
 * All routines are O(n^2) except the time update (O(n^2 (n + m)) less the sparsity it uses).
 */
#ifndef TWINALIGN_UD_H
#define TWINALIGN_UD_H

#include "model.h"

/**
 * Thornton's time update for Phi = I + dt F (F sparse) and diagonal process noise
 * qdt[i] = q_i dt (added to the states with qdt > 0):  U D U^T <- Phi U D U^T Phi^T + Q.
 * Modified weighted Gram-Schmidt; rows whose Phi row is the identity and carries no noise
 * (the static tail of the state) cost little because their rows stay sparse.
 */
void ta_ud_time_update(ta_ud *p, const ta_sparse *F, ta_real dt, const ta_real qdt[TA_NX]);

/**
 * Innovation variance s = h P h^T + r of a measurement with sparse row h (idx, val, m
 * nonzeros), without changing anything.
 */
ta_real ta_ud_innovation_variance(const ta_ud *p, const int *idx, const ta_real *val, int m,
                                  ta_real r);

/**
 * Bierman's scalar update for the measurement h x + v, var(v) = r: factors updated in place,
 * gain k (TA_NX) written. Returns the innovation variance s.
 */
ta_real ta_ud_update(ta_ud *p, const int *idx, const ta_real *val, int m, ta_real r,
                     ta_real k[TA_NX]);

/** Agee-Turner rank-one update U D U^T <- U D U^T + c e_i e_i^T, c > 0. */
void ta_ud_add_variance(ta_ud *p, int i, ta_real c);

/** Scale state i of the covariance by s > 0: P <- S P S, S = diag(1, .., s, .., 1). */
void ta_ud_scale_state(ta_ud *p, int i, ta_real s);

/** P_ij of the factorised covariance. O(n). */
ta_real ta_ud_element(const ta_ud *p, int i, int j);

/** The full covariance (tests, tools). O(n^3). */
void ta_ud_to_cov(const ta_ud *p, ta_real out[TA_NX][TA_NX]);

#endif
