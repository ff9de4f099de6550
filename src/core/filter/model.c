#include "filter/model.h"

#include "math/earth.h"

void ta_error_dynamics(const ta_nav *nav, ta_real fy[TA_NY][TA_NX], ta_sparse *F)
{
    /* Derivation: docs/filter.md. The rows are built densely (only the TA_NY dynamic rows
     * exist), then emitted as the nonzero list. */
    ta_real rm, rn, rmh, rnh, drm, drn;
    const ta_real sl = ta_sin(nav->lat), cl = ta_cos(nav->lat);
    const ta_real tl = sl / cl, sec2 = 1 / (cl * cl);
    const ta_real ve = nav->vel[0], vn = nav->vel[1], vu = nav->vel[2];
    const ta_real *fnav = nav->f_n;
    const ta_mat3 *c = &nav->c_b1n;
    ta_real w_in[3], a[3];
    /* partial derivatives of w_en^n and w_ie^n by the states dV_E, dV_N, dlat */
    ta_real den[3][3], die[3];
    static const int src[3] = {TA_X_VE, TA_X_VN, TA_X_DLAT};
    int i, j, k;

    ta_earth_radii(nav->lat, &rm, &rn);
    rmh = rm + nav->alt;
    rnh = rn + nav->alt;
    {
        const ta_real w = 1 - TA_WGS84_E2 * sl * sl;
        drm = 3 * rm * TA_WGS84_E2 * sl * cl / w;   /* dR_M / dlat */
        drn = rn * TA_WGS84_E2 * sl * cl / w;       /* dR_N / dlat */
    }
    w_in[0] = -vn / rmh;
    w_in[1] = TA_OMEGA_IE * cl + ve / rnh;
    w_in[2] = TA_OMEGA_IE * sl + ve * tl / rnh;
    a[0] = w_in[0];                                  /* a = 2 w_ie + w_en */
    a[1] = w_in[1] + TA_OMEGA_IE * cl;
    a[2] = w_in[2] + TA_OMEGA_IE * sl;
    den[0][0] = 0;              den[0][1] = 1 / rnh;  den[0][2] = tl / rnh;       /* d/dV_E */
    den[1][0] = -1 / rmh;       den[1][1] = 0;        den[1][2] = 0;              /* d/dV_N */
    den[2][0] = vn * drm / (rmh * rmh);                                           /* d/dlat */
    den[2][1] = -ve * drn / (rnh * rnh);
    den[2][2] = ve * sec2 / rnh - ve * tl * drn / (rnh * rnh);
    die[0] = 0;
    die[1] = -TA_OMEGA_IE * sl;
    die[2] = TA_OMEGA_IE * cl;

    for (i = 0; i < TA_NY; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            fy[i][j] = 0;
        }
    }
    /* dV' = f x phi + dv x a - (2 dw_ie + dw_en) x v + C_b1^n nab   (dV_U held at 0) */
    fy[TA_X_VE][TA_X_PHI_N] = -fnav[2];
    fy[TA_X_VE][TA_X_PHI_U] = fnav[1];
    fy[TA_X_VN][TA_X_PHI_E] = fnav[2];
    fy[TA_X_VN][TA_X_PHI_U] = -fnav[0];
    fy[TA_X_VE][TA_X_VN] += a[2];
    fy[TA_X_VN][TA_X_VE] -= a[2];
    /* phi' = phi x w_in + dw_in - C_b1^n eps */
    fy[TA_X_PHI_E][TA_X_PHI_N] = w_in[2];
    fy[TA_X_PHI_E][TA_X_PHI_U] = -w_in[1];
    fy[TA_X_PHI_N][TA_X_PHI_E] = -w_in[2];
    fy[TA_X_PHI_N][TA_X_PHI_U] = w_in[0];
    fy[TA_X_PHI_U][TA_X_PHI_E] = w_in[1];
    fy[TA_X_PHI_U][TA_X_PHI_N] = -w_in[0];
    for (k = 0; k < 3; ++k) {
        const int col = src[k];
        const ta_real m = (k == 2) ? 1 : 0;       /* only dlat moves w_ie */
        const ta_real b[3] = {den[k][0] + 2 * m * die[0], den[k][1] + 2 * m * die[1],
                              den[k][2] + 2 * m * die[2]};
        fy[TA_X_VE][col] -= b[1] * vu - b[2] * vn;       /* -(b x v)_E */
        fy[TA_X_VN][col] -= b[2] * ve - b[0] * vu;       /* -(b x v)_N */
        for (i = 0; i < 3; ++i) {
            fy[TA_X_PHI_E + i][col] += den[k][i] + m * die[i];
        }
    }
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            fy[TA_X_PHI_E + i][TA_X_EPS_X + j] = -c->m[i][j];
        }
    }
    for (i = 0; i < 2; ++i) {
        for (j = 0; j < 3; ++j) {
            fy[TA_X_VE + i][TA_X_NAB_X + j] = c->m[i][j];
        }
    }
    /* position: dlon' = d/dx [V_E / ((R_N + h) cos L)], dlat' = d/dx [V_N / (R_M + h)] */
    fy[TA_X_DLON][TA_X_VE] = 1 / (rnh * cl);
    fy[TA_X_DLON][TA_X_DLAT] = ve * (tl / (rnh * cl) - drn / (rnh * rnh * cl));
    fy[TA_X_DLAT][TA_X_VN] = 1 / rmh;
    fy[TA_X_DLAT][TA_X_DLAT] = -vn * drm / (rmh * rmh);

    F->n = 0;
    for (i = 0; i < TA_NY; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            if (fy[i][j] != 0 && F->n < TA_F_MAX) {
                F->row[F->n] = (uint8_t)i;
                F->col[F->n] = (uint8_t)j;
                F->val[F->n] = fy[i][j];
                F->n++;
            }
        }
    }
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

int ta_attitude_residual(int model, int euler_rows, const ta_mat3 *c_b1n, const ta_mat3 *c_b2n,
                         const ta_mat3 *e_phi, const ta_mat3 *c_hat, ta_real r[3], ta_real j[3][3])
{
    ta_mat3 a, p;
    ta_mat3_mul(c_b1n, c_hat, &a);     /* C_b1^n C_hat */
    ta_mat3_mul(e_phi, &a, &p);        /* predicted C_b2^n */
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
        if (euler_rows) {
            ta_real rr[3];
            if (ta_euler_jacobian(&p, j) != 0) {
                return -1;
            }
            for (i = 0; i < 3; ++i) {
                rr[i] = j[i][0] * r[0] + j[i][1] * r[1] + j[i][2] * r[2];
            }
            for (i = 0; i < 3; ++i) {
                r[i] = rr[i];
            }
            return 0;
        }
        for (i = 0; i < 3; ++i) {
            for (k = 0; k < 3; ++k) {
                j[i][k] = (i == k) ? 1 : 0;
            }
        }
    }
    return 0;
}
