/*
 * The core's model matrices for analysis tools (libtwinalign_model.so, double, loaded by
 * tools/twinalign/model.py): so the observability analysis uses exactly the filter's F and H.
 * Arrays are row-major doubles; matrices C are C_b^n or C_b2^b1 in the conventions' order.
 */
#include <string.h>

#include "filter/filter_internal.h"
#include "filter/model.h"

int ta_export_nx(void);
void ta_export_F(double lat, double alt, const double vel[3], const double f_n[3],
                 const double c_b1n[9], double *F);
int ta_export_H(int model, const double c_b1n[9], const double c_b2n[9], const double c_hat[9],
                const double w[3], const double a[3], double *H);
void ta_export_prior(double *p0, double *r);

int ta_export_nx(void)
{
    return TA_NX;
}

static void to_mat(const double *a, ta_mat3 *m)
{
    int i, j;
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            m->m[i][j] = (ta_real)a[3 * i + j];
        }
    }
}

/* F (TA_NX x TA_NX) of the error dynamics at INS1's state. */
void ta_export_F(double lat, double alt, const double vel[3], const double f_n[3],
                 const double c_b1n[9], double *F)
{
    ta_nav nav;
    static ta_sparse s;
    static ta_real rows[TA_NY][TA_NX];
    int i, j;
    nav.lat = (ta_real)lat;
    nav.alt = (ta_real)alt;
    for (i = 0; i < 3; ++i) {
        nav.vel[i] = (ta_real)vel[i];
        nav.f_n[i] = (ta_real)f_n[i];
    }
    to_mat(c_b1n, &nav.c_b1n);
    ta_error_dynamics(&nav, rows, &s);
    for (i = 0; i < TA_NX; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            F[i * TA_NX + j] = i < TA_NY ? (double)rows[i][j] : 0.0;
        }
    }
}

/* H (5 x TA_NX): dV_E, dV_N, then the three attitude residual rows of the model, about
 * phi = 0, dt = 0 and the misalignment estimate c_hat, with INS1's body rate w (w_nb^n [rad/s])
 * and velocity rate a [m/s^2] in n for the time offset and lever arm columns (measurement.c's
 * rows at dt = 0). Returns 0, or -1 where the model is singular. */
int ta_export_H(int model, const double c_b1n[9], const double c_b2n[9], const double c_hat[9],
                const double w[3], const double a[3], double *H)
{
    ta_mat3 c1, c2, ch, eye;
    ta_real r[3], j[3][3];
    const ta_real zero[3] = {0, 0, 0};
    int i, k;
    to_mat(c_b1n, &c1);
    to_mat(c_b2n, &c2);
    to_mat(c_hat, &ch);
    ta_rotvec_to_dcm(zero, &eye);
    memset(H, 0, sizeof(double) * 5 * TA_NX);
    H[0 * TA_NX + TA_X_VE] = 1;
    H[1 * TA_NX + TA_X_VN] = 1;
    for (i = 0; i < 2; ++i) {
        const int a1 = i == 0 ? 1 : 2, a2 = i == 0 ? 2 : 0; /* (w x u)_i = w_a1 u_a2 - w_a2 u_a1 */
        H[i * TA_NX + TA_X_DT] = -a[i];
        for (k = 0; k < 3; ++k) {
            H[i * TA_NX + TA_X_LEV + k] = w[a1] * (double)c1.m[a2][k] - w[a2] * (double)c1.m[a1][k];
        }
    }
    if (ta_attitude_residual(model == 1 ? TA_MODEL_PAPER : TA_MODEL_DCM, 0, &c1, &c2, &eye, &ch, r, j) != 0) {
        return -1;
    }
    for (i = 0; i < 3; ++i) {
        for (k = 0; k < 3; ++k) {
            H[(2 + i) * TA_NX + TA_X_PHI_E + k] = -(double)j[i][k];
            H[(2 + i) * TA_NX + TA_X_MU_THETA + k] =
                (double)(j[i][0] * c1.m[0][k] + j[i][1] * c1.m[1][k] + j[i][2] * c1.m[2][k]);
        }
        H[(2 + i) * TA_NX + TA_X_DT] = -((double)j[i][0] * w[0] + (double)j[i][1] * w[1] +
                                          (double)j[i][2] * w[2]);
    }
    return 0;
}

/* Prior sigmas squared (TA_NX) and measurement variances (5) of the default configuration. */
void ta_export_prior(double *p0, double *r)
{
    static ta_filter f;
    ta_config cfg;
    int i;
    ta_config_default(&cfg);
    ta_init(&f, &cfg);
    for (i = 0; i < TA_NX; ++i) {
        p0[i] = (double)f.cov.d[i];
    }
    for (i = 0; i < 5; ++i) {
        r[i] = (double)f.r_e[i < 2 ? 0 : 1];
    }
}
