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

#include "twinalign/twinalign.h"  /* ta_ud, ta_work, ta_sparse */

/**
 * Time update U D U^T <- Phi U D U^T Phi^T + Q for Phi = I + dt F + dt^2/2 F^2 (F sparse,
 * nonzero only in rows < TA_NY) and diagonal noise qdt[i] = q_i dt on the dynamic states.
 *
 * With the static states z = x[TA_NY..] last, P_zz (so U_zz, D_z) is unchanged, the coupling
 * block follows U_yz <- Phi_yy U_yz + Phi_yz U_zz exactly, and only the dynamic block needs
 * Thornton's modified weighted Gram-Schmidt on [Phi_yy U_yy | G_y]: O(TA_NY^2 (TA_NY + m))
 * instead of O(TA_NX^3). Noise on static states is added with ta_ud_add_variance.
 * wk: scratch (a, b, w), so the stack stays small.
 */
void ta_ud_time_update(ta_ud *p, ta_work *wk, const ta_sparse *F, ta_real dt,
                       const ta_real qdt[TA_NY]);

/** A scalar measurement projected on the factors: f = U^T h^T, v = D f, s = h P h^T + r. */

/**
 * Project the measurement h x + v, var(v) = r, h sparse (idx, val, m nonzeros), onto the
 * factors without changing them. Returns the innovation variance s (for gating).
 */
ta_real ta_ud_prepare(const ta_ud *p, const int *idx, const ta_real *val, int m, ta_real r,
                      ta_ud_meas *z);

/**
 * Bierman's scalar update with a prepared measurement (the factors must not have changed
 * since ta_ud_prepare): factors updated in place, gain k (TA_NX) written. Returns s.
 */
ta_real ta_ud_update(ta_ud *p, const ta_ud_meas *z, ta_real k[TA_NX]);

/** A measurement fused without gating or monitoring (a pseudo-measurement, change.c): h x with
 * variance r (h sparse: idx, val, m nonzeros), innov = z - h x; the factors updated in place and
 * x corrected by k innov, wk's z and kg its scratch. O(n^2). */
void ta_ud_fuse(ta_ud *p, ta_work *wk, ta_real x[TA_NX], const int *idx, const ta_real *val,
                int m, ta_real innov, ta_real r);

/** Agee-Turner rank-one update U D U^T <- U D U^T + c e_i e_i^T, c > 0. */
void ta_ud_add_variance(ta_ud *p, int i, ta_real c);

/** The static states' noise accumulated in pending (indices TA_NY..) added to the factors
 * (ta_ud_add_variance each), pending zeroed. O(n^2) per nonzero entry. */
void ta_ud_add_pending(ta_ud *p, ta_real pending[TA_NX]);

/** Scale state i of the covariance by s > 0: P <- S P S, S = diag(1, .., s, .., 1). */
void ta_ud_scale_state(ta_ud *p, int i, ta_real s);

/**
 * Keep every variance within [vmin_i, vmax_i]: a variance above its ceiling is scaled down
 * (the state keeps its correlations), one below its floor gets the missing variance added, a
 * non-positive or non-finite factor restarts its state uncorrelated at its floor. Returns how
 * many states were bounded. O(n^3) worst case (n^2 per state bounded, n per state checked).
 */
uint32_t ta_ud_bound(ta_ud *p, const ta_real vmin[TA_NX], const ta_real vmax[TA_NX]);

/** P_ij of the factorised covariance. O(n). */
ta_real ta_ud_element(const ta_ud *p, int i, int j);

/** The full covariance (tests, tools). O(n^3). */
void ta_ud_to_cov(const ta_ud *p, ta_real out[TA_NX][TA_NX]);

#endif
