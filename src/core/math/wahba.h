/*
 * Wahba's problem and the small symmetric eigen-decompositions it needs (internal to the core):
 * transfer alignment's coarse stage (transfer/orient.c) finds a slave's orientation with them.
 * Deterministic, no allocation; cyclic Jacobi rotations, at most TA_EIG_SWEEPS sweeps.
 */
#ifndef TWINALIGN_WAHBA_H
#define TWINALIGN_WAHBA_H

#include "twinalign/scalar.h"

#define TA_EIG_SWEEPS 16

/**
 * Eigen-decomposition of the symmetric n x n matrix a (n = 3 or 4; only its first n rows and
 * columns are used): on return a's diagonal holds the eigenvalues, v's columns the unit
 * eigenvectors (v[k][j]: component k of the j-th; v may be NULL when only the values are
 * wanted), in no particular order; a's off-diagonal entries are then near zero. O(n^3) per sweep.
 */
void ta_sym_eig(int n, ta_real a[4][4], ta_real v[4][4]);

/**
 * The rotation R that maximises trace(R^T B) for B = sum w a b^T, i.e. that best maps each b
 * onto its a (a ~ R b) in the weighted least-squares sense of Wahba (1965), by Davenport's
 * q-method: q is the eigenvector of the largest eigenvalue of the 4x4 matrix built from B.
 * q: unit quaternion, scalar first, of R (ta_quat_to_dcm gives R). Returns that largest
 * eigenvalue (= trace(R^T B) at the optimum); a B of rank below 2 leaves R partly arbitrary
 * (the caller tests the information the pairs carry). O(1).
 */
ta_real ta_wahba(const ta_real b[3][3], ta_real q[4]);

#endif
