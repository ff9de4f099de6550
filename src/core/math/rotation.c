#include "math/rotation.h"

#include <string.h>

void ta_euler_to_dcm(ta_real psi, ta_real theta, ta_real gamma, ta_mat3 *c)
{
    const ta_real sp = ta_sin(psi), cp = ta_cos(psi);
    const ta_real st = ta_sin(theta), ct = ta_cos(theta);
    const ta_real sg = ta_sin(gamma), cg = ta_cos(gamma);
    /* Rx(theta) Ry(gamma) rows, then Rz(psi) mixes the first two */
    const ta_real r1[3] = {cg, 0, sg};
    const ta_real r2[3] = {st * sg, ct, -st * cg};
    int j;
    for (j = 0; j < 3; ++j) {
        c->m[0][j] = cp * r1[j] - sp * r2[j];
        c->m[1][j] = sp * r1[j] + cp * r2[j];
    }
    c->m[2][0] = -ct * sg;
    c->m[2][1] = st;
    c->m[2][2] = ct * cg;
}

void ta_dcm_to_euler(const ta_mat3 *c, ta_real *psi, ta_real *theta, ta_real *gamma)
{
    /* theta from atan2 of its sine over its cosine (sqrt(C31^2 + C33^2) = cos theta >= 0) rather
     * than asin(C32): no clamp, full precision near +-90 deg, and no asin in a firmware */
    const ta_real ct2 = c->m[2][0] * c->m[2][0] + c->m[2][2] * c->m[2][2];
    *theta = ta_atan2(c->m[2][1], ta_sqrt(ct2));
    *gamma = ta_atan2(-c->m[2][0], c->m[2][2]);
    if (ct2 > TA_R(0.01)) {
        *psi = ta_atan2(-c->m[0][1], c->m[1][1]);
    } else {
        /* near theta = +-90 deg (a slave mounted on its nose) C12 and C22 vanish with cos theta;
         * psi from C Ry(gamma)^T's first column, (cos psi, sin psi, 0), which never does */
        const ta_real cg = ta_cos(*gamma), sg = ta_sin(*gamma);
        *psi = ta_atan2(c->m[1][0] * cg + c->m[1][2] * sg, c->m[0][0] * cg + c->m[0][2] * sg);
    }
}

void ta_mat3_mul(const ta_mat3 *a, const ta_mat3 *b, ta_mat3 *c)
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            c->m[i][j] = a->m[i][0] * b->m[0][j] + a->m[i][1] * b->m[1][j] + a->m[i][2] * b->m[2][j];
        }
    }
}

void ta_mat3_tmul(const ta_mat3 *a, const ta_mat3 *b, ta_mat3 *c)
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            c->m[i][j] = a->m[0][i] * b->m[0][j] + a->m[1][i] * b->m[1][j] + a->m[2][i] * b->m[2][j];
        }
    }
}

void ta_mat3_mult(const ta_mat3 *a, const ta_mat3 *b, ta_mat3 *c)
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            c->m[i][j] = a->m[i][0] * b->m[j][0] + a->m[i][1] * b->m[j][1] + a->m[i][2] * b->m[j][2];
        }
    }
}

void ta_rotvec_to_dcm(const ta_real phi[3], ta_mat3 *c)
{
    const ta_real a2 = phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2];
    ta_real s, k;   /* sin(a)/a and (1 - cos(a))/a^2, by series where a is tiny */
    const ta_real k_cross[3][3] = {{0, -phi[2], phi[1]}, {phi[2], 0, -phi[0]}, {-phi[1], phi[0], 0}};
    int i, j;
    if (a2 < TA_R(1e-8)) {
        s = 1 - a2 / 6;
        k = TA_R(0.5) - a2 / 24;
    } else {
        const ta_real a = ta_sqrt(a2);
        s = ta_sin(a) / a;
        k = (1 - ta_cos(a)) / a2;
    }
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            c->m[i][j] = (i == j ? 1 : 0) + s * k_cross[i][j] +
                      k * (phi[i] * phi[j] - (i == j ? a2 : 0));
        }
    }
}

void ta_dcm_to_rotvec(const ta_mat3 *c, ta_real phi[3])
{
    const ta_real v[3] = {TA_R(0.5) * (c->m[2][1] - c->m[1][2]), TA_R(0.5) * (c->m[0][2] - c->m[2][0]),
                          TA_R(0.5) * (c->m[1][0] - c->m[0][1])};
    const ta_real s = ta_sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const ta_real cos_a = TA_R(0.5) * (c->m[0][0] + c->m[1][1] + c->m[2][2] - 1);
    const ta_real a = ta_atan2(s, cos_a);
    /* a / sin(a), by series where the angle is tiny */
    const ta_real f = (s < TA_R(1e-6)) ? 1 + a * a / 6 : a / s;
    int i;
    for (i = 0; i < 3; ++i) {
        phi[i] = v[i] * f;
    }
}

ta_real ta_wrap_pi(ta_real a)
{
    const ta_real two_pi = 2 * TA_PI;
    a -= two_pi * ta_floor((a + TA_PI) / two_pi);
    return (a <= -TA_PI) ? a + two_pi : a;
}

void ta_quat_to_dcm(const ta_real q[4], ta_mat3 *c)
{
    const ta_real w = q[0], x = q[1], y = q[2], z = q[3];
    c->m[0][0] = 1 - 2 * (y * y + z * z);
    c->m[0][1] = 2 * (x * y - w * z);
    c->m[0][2] = 2 * (x * z + w * y);
    c->m[1][0] = 2 * (x * y + w * z);
    c->m[1][1] = 1 - 2 * (x * x + z * z);
    c->m[1][2] = 2 * (y * z - w * x);
    c->m[2][0] = 2 * (x * z - w * y);
    c->m[2][1] = 2 * (y * z + w * x);
    c->m[2][2] = 1 - 2 * (x * x + y * y);
}

void ta_dcm_to_quat(const ta_mat3 *c, ta_real q[4])
{
    const ta_real tr = c->m[0][0] + c->m[1][1] + c->m[2][2];
    ta_real s;
    int i;
    if (tr >= c->m[0][0] && tr >= c->m[1][1] && tr >= c->m[2][2]) {
        s = 2 * ta_sqrt(1 + tr);
        q[0] = s / 4;
        q[1] = (c->m[2][1] - c->m[1][2]) / s;
        q[2] = (c->m[0][2] - c->m[2][0]) / s;
        q[3] = (c->m[1][0] - c->m[0][1]) / s;
    } else if (c->m[0][0] >= c->m[1][1] && c->m[0][0] >= c->m[2][2]) {
        s = 2 * ta_sqrt(1 + c->m[0][0] - c->m[1][1] - c->m[2][2]);
        q[0] = (c->m[2][1] - c->m[1][2]) / s;
        q[1] = s / 4;
        q[2] = (c->m[0][1] + c->m[1][0]) / s;
        q[3] = (c->m[0][2] + c->m[2][0]) / s;
    } else if (c->m[1][1] >= c->m[2][2]) {
        s = 2 * ta_sqrt(1 - c->m[0][0] + c->m[1][1] - c->m[2][2]);
        q[0] = (c->m[0][2] - c->m[2][0]) / s;
        q[1] = (c->m[0][1] + c->m[1][0]) / s;
        q[2] = s / 4;
        q[3] = (c->m[1][2] + c->m[2][1]) / s;
    } else {
        s = 2 * ta_sqrt(1 - c->m[0][0] - c->m[1][1] + c->m[2][2]);
        q[0] = (c->m[1][0] - c->m[0][1]) / s;
        q[1] = (c->m[0][2] + c->m[2][0]) / s;
        q[2] = (c->m[1][2] + c->m[2][1]) / s;
        q[3] = s / 4;
    }
    if (q[0] < 0) {
        for (i = 0; i < 4; ++i) {
            q[i] = -q[i];
        }
    }
}

void ta_rotvec_to_quat(const ta_real phi[3], ta_real p[4])
{
    const ta_real a2 = phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2];
    ta_real hs;
    if (a2 < TA_R(1e-8)) {      /* cos(a/2) and sin(a/2)/a by series */
        p[0] = 1 - a2 / 8;
        hs = TA_R(0.5) - a2 / 48;
    } else {
        const ta_real a = ta_sqrt(a2);
        p[0] = ta_cos(a / 2);
        hs = ta_sin(a / 2) / a;
    }
    p[1] = phi[0] * hs;
    p[2] = phi[1] * hs;
    p[3] = phi[2] * hs;
}

void ta_quat_normalise(ta_real q[4])
{
    const ta_real n = 1 / ta_sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    int i;
    for (i = 0; i < 4; ++i) {
        q[i] *= n;
    }
}

void ta_quat_rotate_left(ta_real q[4], const ta_real phi[3])
{
    ta_real p[4], r[4];
    ta_rotvec_to_quat(phi, p);
    r[0] = p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3];
    r[1] = p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2];
    r[2] = p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1];
    r[3] = p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0];
    ta_quat_normalise(r);
    memcpy(q, r, sizeof r);
}
