/*
 * Rotations in the project's conventions (docs/conventions.md), internal to the core.
 *
 * Frames: n = East-North-Up, b = Right-Forward-Up. Matrices are ta_mat3 (row-major m[row][col]).
 *   C_b^n   = Rz(psi) Rx(theta) Ry(gamma),  psi = -heading (right-handed about Up)
 *   C_b2^b1 = Rz(dpsi) Rx(dtheta) Ry(dgamma)
 * All functions are pure, O(1), and allocate nothing.
 */
#ifndef TWINALIGN_ROTATION_H
#define TWINALIGN_ROTATION_H

#include "twinalign/scalar.h"

/** A 3x3 matrix, m[row][col]; a struct so that const-correct passing is legal C99. */
typedef struct {
    ta_real m[3][3];
} ta_mat3;

/** C = Rz(psi) Rx(theta) Ry(gamma); angles in radians, any range. */
void ta_euler_to_dcm(ta_real psi, ta_real theta, ta_real gamma, ta_mat3 *c);

/**
 * Inverse of ta_euler_to_dcm for a proper rotation: theta in [-pi/2, pi/2], psi and gamma
 * in (-pi, pi]. At theta = +-pi/2 psi and gamma are not separable; the split returned
 * is then arbitrary but their combination reproduces c.
 */
void ta_dcm_to_euler(const ta_mat3 *c, ta_real *psi, ta_real *theta, ta_real *gamma);

/** C = A B. c may not alias a or b. */
void ta_mat3_mul(const ta_mat3 *a, const ta_mat3 *b, ta_mat3 *c);

/** C = A^T B. c may not alias a or b. */
void ta_mat3_tmul(const ta_mat3 *a, const ta_mat3 *b, ta_mat3 *c);

/** C = A B^T. c may not alias a or b. */
void ta_mat3_mult(const ta_mat3 *a, const ta_mat3 *b, ta_mat3 *c);

/** C = exp([phi x]) exactly (Rodrigues); phi in radians. */
void ta_rotvec_to_dcm(const ta_real phi[3], ta_mat3 *c);

/** phi with exp([phi x]) = c, for rotation angles below pi. */
void ta_dcm_to_rotvec(const ta_mat3 *c, ta_real phi[3]);

/** C of the unit quaternion q = (w, x, y, z) (scalar first). */
void ta_quat_to_dcm(const ta_real q[4], ta_mat3 *c);

/** Unit quaternion (w >= 0) of the rotation matrix c (Shepperd's method). */
void ta_dcm_to_quat(const ta_mat3 *c, ta_real q[4]);

/** The unit quaternion (w, x, y, z) of exp([phi x]) (series near zero). */
void ta_rotvec_to_quat(const ta_real phi[3], ta_real p[4]);

/** q scaled to unit norm (q nonzero). */
void ta_quat_normalise(ta_real q[4]);

/** q <- q(phi) * q, renormalised: the rotation exp([phi x]) applied on the left. */
void ta_quat_rotate_left(ta_real q[4], const ta_real phi[3]);

/** Wrap an angle to (-pi, pi]. */
ta_real ta_wrap_pi(ta_real a);

#endif /* TWINALIGN_ROTATION_H */
