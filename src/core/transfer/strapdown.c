/* The slave strapdown (strapdown.h; docs/filter.md, "Transfer alignment"). */
#include "transfer/strapdown.h"

#include <string.h>

#include "math/earth.h"

static void cross(const ta_real a[3], const ta_real b[3], ta_real c[3])
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}

void ta_sd_rates(ta_real lat, ta_real alt, const ta_real v[3], ta_real w_ie[3], ta_real w_en[3])
{
    ta_real rm, rn;
    ta_earth_radii(lat, &rm, &rn);
    w_ie[0] = 0;
    w_ie[1] = TA_OMEGA_IE * ta_cos(lat);
    w_ie[2] = TA_OMEGA_IE * ta_sin(lat);
    w_en[0] = -v[1] / (rm + alt);
    w_en[1] = v[0] / (rn + alt);
    w_en[2] = v[0] * ta_sin(lat) / ta_cos(lat) / (rn + alt);
}

void ta_quat_rotate_right(ta_real q[4], const ta_real phi[3])
{
    ta_real p[4], r[4];
    ta_rotvec_to_quat(phi, p);
    r[0] = q[0] * p[0] - q[1] * p[1] - q[2] * p[2] - q[3] * p[3];
    r[1] = q[0] * p[1] + q[1] * p[0] + q[2] * p[3] - q[3] * p[2];
    r[2] = q[0] * p[2] - q[1] * p[3] + q[2] * p[0] + q[3] * p[1];
    r[3] = q[0] * p[3] + q[1] * p[2] - q[2] * p[1] + q[3] * p[0];
    ta_quat_normalise(r);
    memcpy(q, r, sizeof r);
}

void ta_sd_step(ta_real q[4], ta_real v[3], const ta_real dang[3], const ta_real dvel[3],
                const ta_real prev_dang[3], const ta_real prev_dvel[3], ta_real T, ta_real lat,
                ta_real alt, ta_sd_motion *m)
{
    ta_real w_ie[3], w_en[3], zeta[3], cor[3], c1[3], c2[3], c3[3], dv_b[3], dv_n[3], phi[3],
        rot[3];
    const ta_mat3 *c = &m->c;
    const ta_real g = ta_gravity(lat, alt);
    int i;
    ta_sd_rates(lat, alt, v, w_ie, w_en);
    ta_quat_to_dcm(q, &m->c);
    for (i = 0; i < 3; ++i) {
        m->w_in[i] = w_ie[i] + w_en[i];
        m->w_cor[i] = 2 * w_ie[i] + w_en[i];
        zeta[i] = m->w_in[i] * T;
    }
    /* the velocity increment in the body frame of the sample's start */
    cross(dang, dvel, c1);
    cross(prev_dang, dvel, c2);
    cross(prev_dvel, dang, c3);
    for (i = 0; i < 3; ++i) {
        dv_b[i] = dvel[i] + c1[i] / 2 + (c2[i] + c3[i]) / 12;
    }
    for (i = 0; i < 3; ++i) {
        dv_n[i] = c->m[i][0] * dv_b[0] + c->m[i][1] * dv_b[1] + c->m[i][2] * dv_b[2];
        m->f_n[i] = (c->m[i][0] * dvel[0] + c->m[i][1] * dvel[1] + c->m[i][2] * dvel[2]) / T;
        m->w_nb_n[i] = (c->m[i][0] * dang[0] + c->m[i][1] * dang[1] + c->m[i][2] * dang[2]) / T -
                       m->w_in[i];
    }
    cross(zeta, dv_n, rot);     /* the navigation frame's turn over the sample */
    cross(m->w_cor, v, cor);
    for (i = 0; i < 3; ++i) {
        v[i] += dv_n[i] - rot[i] / 2 - cor[i] * T;
    }
    v[2] -= g * T;
    /* attitude: the body's turn (with coning) on the right, the frame's on the left */
    cross(prev_dang, dang, c1);
    for (i = 0; i < 3; ++i) {
        phi[i] = dang[i] + c1[i] / 12;
        zeta[i] = -zeta[i];
    }
    ta_quat_rotate_right(q, phi);
    ta_quat_rotate_left(q, zeta);
}
