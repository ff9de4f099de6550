#include "model.h"

#include "earth.h"

static void put(ta_sparse *f, int r, int c, ta_real v)
{
    f->row[f->n] = (uint8_t)r;
    f->col[f->n] = (uint8_t)c;
    f->val[f->n] = v;
    f->n++;
}

void ta_error_dynamics(const ta_nav *nav, ta_sparse *F)
{
    ta_real rm, rn;
    const ta_real sl = ta_sin(nav->lat), cl = ta_cos(nav->lat);
    const ta_real tl = sl / cl, sec2 = 1 / (cl * cl);
    const ta_real ve = nav->vel[0], vn = nav->vel[1], vu = nav->vel[2];
    const ta_real fe = nav->f_n[0], fn = nav->f_n[1], fu = nav->f_n[2];
    const ta_mat3 *c = &nav->c_b1n;
    ta_real rmh, rnh, w_e, w_n, w_u, a_u;
    int i;

    ta_earth_radii(nav->lat, &rm, &rn);
    rmh = rm + nav->alt;
    rnh = rn + nav->alt;
    /* w_in^n = w_ie^n + w_en^n, and a = 2 w_ie^n + w_en^n (Coriolis + transport) */
    w_e = -vn / rmh;
    w_n = TA_OMEGA_IE * cl + ve / rnh;
    w_u = TA_OMEGA_IE * sl + ve * tl / rnh;
    a_u = 2 * TA_OMEGA_IE * sl + ve * tl / rnh;

    F->n = 0;
    /* dV' = f x phi + dv x (2 w_ie + w_en) - (2 dw_ie + dw_en) x v + C nab  (dV_U = 0) */
    put(F, TA_X_VE, TA_X_VE, (vn * tl - vu) / rnh);
    put(F, TA_X_VE, TA_X_VN, a_u);
    put(F, TA_X_VE, TA_X_PHI_N, -fu);
    put(F, TA_X_VE, TA_X_PHI_U, fn);
    put(F, TA_X_VE, TA_X_DLAT,
        2 * TA_OMEGA_IE * (cl * vn + sl * vu) + ve * vn * sec2 / rnh);
    put(F, TA_X_VN, TA_X_VE, -(a_u + ve * tl / rnh));
    put(F, TA_X_VN, TA_X_VN, -vu / rmh);
    put(F, TA_X_VN, TA_X_PHI_E, fu);
    put(F, TA_X_VN, TA_X_PHI_U, -fe);
    put(F, TA_X_VN, TA_X_DLAT, -(2 * TA_OMEGA_IE * cl * ve + ve * ve * sec2 / rnh));
    for (i = 0; i < 2; ++i) {
        put(F, TA_X_VE + i, TA_X_NAB_X, c->m[i][0]);
        put(F, TA_X_VE + i, TA_X_NAB_Y, c->m[i][1]);
    }
    /* phi' = phi x w_in + dw_in - C eps */
    put(F, TA_X_PHI_E, TA_X_VN, -1 / rmh);
    put(F, TA_X_PHI_E, TA_X_PHI_N, w_u);
    put(F, TA_X_PHI_E, TA_X_PHI_U, -w_n);
    put(F, TA_X_PHI_N, TA_X_VE, 1 / rnh);
    put(F, TA_X_PHI_N, TA_X_PHI_E, -w_u);
    put(F, TA_X_PHI_N, TA_X_PHI_U, w_e);
    put(F, TA_X_PHI_N, TA_X_DLAT, -TA_OMEGA_IE * sl);
    put(F, TA_X_PHI_U, TA_X_VE, tl / rnh);
    put(F, TA_X_PHI_U, TA_X_PHI_E, w_n);
    put(F, TA_X_PHI_U, TA_X_PHI_N, -w_e);
    put(F, TA_X_PHI_U, TA_X_DLAT, TA_OMEGA_IE * cl + ve * sec2 / rnh);
    for (i = 0; i < 3; ++i) {
        put(F, TA_X_PHI_E + i, TA_X_EPS_X, -c->m[i][0]);
        put(F, TA_X_PHI_E + i, TA_X_EPS_Y, -c->m[i][1]);
        put(F, TA_X_PHI_E + i, TA_X_EPS_Z, -c->m[i][2]);
    }
    /* position: dlat' = dV_N / (R_M + h), dlon' = (dV_E + V_E tan L dlat) / ((R_N + h) cos L) */
    put(F, TA_X_DLON, TA_X_VE, 1 / (rnh * cl));
    put(F, TA_X_DLON, TA_X_DLAT, ve * tl / (rnh * cl));
    put(F, TA_X_DLAT, TA_X_VN, 1 / rmh);
}

void ta_sparse_to_dense(const ta_sparse *s, ta_real out[TA_NX][TA_NX])
{
    int i, j;
    for (i = 0; i < TA_NX; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            out[i][j] = 0;
        }
    }
    for (i = 0; i < s->n; ++i) {
        out[s->row[i]][s->col[i]] += s->val[i];
    }
}

void ta_specific_force(ta_real lat, ta_real alt, const ta_real v_prev[3], const ta_real v[3],
                       ta_real dt, ta_real f_n[3])
{
    ta_real rm, rn, vm[3], a[3];
    const ta_real sl = ta_sin(lat), cl = ta_cos(lat);
    int i;
    ta_earth_radii(lat, &rm, &rn);
    for (i = 0; i < 3; ++i) {
        vm[i] = TA_R(0.5) * (v_prev[i] + v[i]);
    }
    a[0] = -vm[1] / (rm + alt);
    a[1] = 2 * TA_OMEGA_IE * cl + vm[0] / (rn + alt);
    a[2] = 2 * TA_OMEGA_IE * sl + vm[0] * sl / cl / (rn + alt);
    f_n[0] = (v[0] - v_prev[0]) / dt + (a[1] * vm[2] - a[2] * vm[1]);
    f_n[1] = (v[1] - v_prev[1]) / dt + (a[2] * vm[0] - a[0] * vm[2]);
    f_n[2] = (v[2] - v_prev[2]) / dt + (a[0] * vm[1] - a[1] * vm[0]) + ta_gravity(lat, alt);
}

int ta_euler_jacobian(const ta_mat3 *p, ta_real j[3][3])
{
    const ta_real p11 = p->m[0][0], p12 = p->m[0][1], p13 = p->m[0][2];
    const ta_real p21 = p->m[1][0], p22 = p->m[1][1], p23 = p->m[1][2];
    const ta_real p31 = p->m[2][0], p32 = p->m[2][1], p33 = p->m[2][2];
    const ta_real ct2 = 1 - p32 * p32;
    const ta_real dg = p31 * p31 + p33 * p33;
    const ta_real dp = p12 * p12 + p22 * p22;
    ta_real ct;
    if (ct2 < TA_R(1e-12) || dg < TA_R(1e-12) || dp < TA_R(1e-12)) {
        return -1;
    }
    ct = ta_sqrt(ct2);
    /* d(P) = [rho x] P; theta = asin(P32), gamma = atan2(-P31, P33), psi = atan2(-P12, P22) */
    j[0][0] = p22 / ct;
    j[0][1] = -p12 / ct;
    j[0][2] = 0;
    j[1][0] = (p31 * p23 - p33 * p21) / dg;
    j[1][1] = (p33 * p11 - p31 * p13) / dg;
    j[1][2] = 0;
    j[2][0] = -p12 * p32 / dp;
    j[2][1] = -p22 * p32 / dp;
    j[2][2] = 1;
    return 0;
}

int ta_attitude_residual(ta_model model, const ta_mat3 *c_b1n, const ta_mat3 *c_b2n,
                         const ta_mat3 *c_hat, const ta_real phi[3], ta_real r[3],
                         ta_real j[3][3])
{
    ta_mat3 a, p, e;
    const ta_real mphi[3] = {-phi[0], -phi[1], -phi[2]};
    ta_mat3_mul(c_b1n, c_hat, &a);     /* C_b1^n C_hat */
    ta_rotvec_to_dcm(mphi, &e);        /* exp(-[phi x]) */
    ta_mat3_mul(&e, &a, &p);           /* predicted C_b2^n */
    if (model == TA_MODEL_PAPER) {
        ta_real psi1, th1, ga1, psi2, th2, ga2;
        if (ta_euler_jacobian(&p, j) != 0) {
            return -1;
        }
        ta_dcm_to_euler(c_b2n, &psi2, &th2, &ga2);
        ta_dcm_to_euler(&p, &psi1, &th1, &ga1);
        r[0] = th2 - th1;
        r[1] = ta_wrap_pi(ga2 - ga1);
        r[2] = ta_wrap_pi(psi2 - psi1);
    } else {
        ta_mat3 m;
        int i, k;
        ta_mat3_mult(c_b2n, &p, &m);   /* C_b2^n P^T */
        ta_dcm_to_rotvec(&m, r);
        for (i = 0; i < 3; ++i) {
            for (k = 0; k < 3; ++k) {
                j[i][k] = (i == k) ? 1 : 0;
            }
        }
    }
    return 0;
}
