/*
 * The guide's prediction (twinalign/guide.h): a candidate manoeuvre's motion, and one step of
 * the dual-INS filter's covariance under it, with the filter's own F (filter/model.c), process
 * noise and measurement rows (filter/measurement.c), on a dense copy of P.
 */
#include <string.h>

#include "guide/guide_internal.h"
#include "filter/filter_internal.h"
#include "math/earth.h"

#define DEG TA_R(0.017453292519943295)

/* The motion of manoeuvre man at tau seconds into it: the nav quantities F is taken at, INS1's
 * velocity rate (horizontal) and its body rate relative to n, in n. The manoeuvres start level
 * and leave the vehicle as they found it (a turn left then back right, a hill up and down, a
 * roll swing of whole periods when the horizon allows). */
void ta_guide_motion(const ta_guide *g, int man, ta_real tau, ta_nav *nav, ta_real acc[3],
                     ta_real w_n[3])
{
    const ta_guide_config *c = &g->cfg;
    const ta_real T = c->horizon_s, half = T / 2, two_pi = 2 * TA_PI;
    ta_real dpsi = 0, rate_z = 0, a_fwd = 0, a_lat = 0, dth = 0, q_th = 0, dga = 0, q_ga = 0;
    ta_real speed = g->speed, psi, sp, cp;
    ta_ins_sample s;
    int i;
    switch (man + 1) {
    case TA_MAN_TURN: {
        ta_real w = c->turn_rate_dps * DEG;
        if (speed * w > c->max_accel_mps2) {
            w = c->max_accel_mps2 / speed;
        }
        dpsi = tau < half ? w * tau : w * (T - tau);
        rate_z = tau < half ? w : -w;
        a_lat = speed * rate_z;               /* to the left while psi grows */
        break;
    }
    case TA_MAN_ACCELERATE:
        a_fwd = tau < half ? c->accel_mps2 : -c->accel_mps2;
        speed += c->accel_mps2 * (tau < half ? tau : T - tau);
        break;
    case TA_MAN_CLIMB: {
        const ta_real k = two_pi / T;
        dth = c->hill_pitch_deg * DEG * ta_sin(k * tau);
        q_th = c->hill_pitch_deg * DEG * k * ta_cos(k * tau);
        break;
    }
    case TA_MAN_ROLL: {
        const ta_real k = two_pi / c->roll_period_s;
        dga = c->roll_deg * DEG * ta_sin(k * tau);
        q_ga = c->roll_deg * DEG * k * ta_cos(k * tau);
        break;
    }
    default:                                  /* drive on, straight and level */
        break;
    }
    memset(&s, 0, sizeof s);
    s.heading = g->heading - dpsi;            /* psi = -heading */
    s.pitch = g->pitch + dth;
    s.roll = g->roll + dga;
    ta_attitude_dcm(&s, &nav->c_b1n);
    psi = -s.heading;
    sp = ta_sin(psi);
    cp = ta_cos(psi);
    nav->lat = g->lat;
    nav->alt = g->alt;
    /* forward (-sin psi, cos psi, 0), left (-cos psi, -sin psi, 0) */
    acc[0] = -a_fwd * sp - a_lat * cp;
    acc[1] = a_fwd * cp - a_lat * sp;
    acc[2] = 0;
    for (i = 0; i < 3; ++i) {
        nav->vel[i] = speed * nav->c_b1n.m[i][1];
        nav->f_n[i] = acc[i];
        w_n[i] = q_th * nav->c_b1n.m[i][0] + q_ga * nav->c_b1n.m[i][1];
    }
    w_n[2] += rate_z;
    nav->f_n[2] += ta_gravity(g->lat, g->alt);
}

/* P -= (P h)(P h)^T / (h P h + r), h given by its nonzeros: one scalar measurement. */
static void update(ta_guide *g, const int *idx, const ta_real *val, int m, ta_real r)
{
    ta_real ph[TA_NX], s = r;
    int i, j, k;
    for (i = 0; i < TA_NX; ++i) {
        ph[i] = 0;
        for (k = 0; k < m; ++k) {
            ph[i] += g->p[i][idx[k]] * val[k];
        }
    }
    for (k = 0; k < m; ++k) {
        s += val[k] * ph[idx[k]];
    }
    if (!(s > 0)) {
        return;
    }
    for (i = 0; i < TA_NX; ++i) {
        const ta_real a = ph[i] / s;
        for (j = i; j < TA_NX; ++j) {
            g->p[i][j] -= a * ph[j];
            g->p[j][i] = g->p[i][j];
        }
    }
}

void ta_guide_predict_step(ta_guide *g, const ta_filter *f, int man, ta_real tau)
{
    const ta_real h = g->cfg.step_s;
    const int dt_on = f->cfg.time_offset_sigma_ms > 0, lev_on = f->cfg.lever_sigma_m > 0;
    const ta_real n = g->rate_hz * h;        /* epochs in the step */
    ta_nav nav;
    ta_real acc[3], w[3];
    int i, j, k;
    ta_guide_motion(g, man, tau, &nav, acc, w);
    ta_error_dynamics(&nav, g->rows, &g->F);
    /* Phi's dynamic rows, I + F h + F^2 h^2 / 2 (F has no rows below TA_NY), then A = Phi P */
    for (i = 0; i < TA_NY; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            ta_real f2 = 0;
            for (k = 0; k < TA_NY; ++k) {
                f2 += g->rows[i][k] * g->rows[k][j];
            }
            g->phi[i][j] = (i == j ? 1 : 0) + h * g->rows[i][j] + h * h / 2 * f2;
        }
    }
    for (i = 0; i < TA_NY; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            ta_real a = 0;
            for (k = 0; k < TA_NX; ++k) {
                a += g->phi[i][k] * g->p[k][j];
            }
            g->rows[i][j] = a;
        }
    }
    /* P' = Phi P Phi^T: the static rows of Phi are the identity */
    for (i = 0; i < TA_NY; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            ta_real v = g->rows[i][j];
            if (j < TA_NY) {
                v = 0;
                for (k = 0; k < TA_NX; ++k) {
                    v += g->rows[i][k] * g->phi[j][k];
                }
            }
            g->p[i][j] = v;
            g->p[j][i] = v;
        }
    }
    for (i = 0; i < TA_NX; ++i) {
        g->p[i][i] += f->q_diag[i] * h;
    }
    if (!(n > 0)) {
        return;
    }
    {   /* the velocity rows: dV, the time offset through INS1's acceleration, the lever arm
         * through its rate (w x C_b1^n r) */
        const ta_real r = ta_noise_in_use(f, 0) / n;
        for (i = 0; i < TA_N_VEL; ++i) {
            int idx[5], m = 0;
            ta_real val[5];
            const int a1 = i == 0 ? 1 : 2, a2 = i == 0 ? 2 : 0;
            idx[m] = TA_X_VEL + i;
            val[m++] = 1;
            if (dt_on) {
                idx[m] = TA_X_DT;
                val[m++] = -acc[i];
            }
            for (k = 0; k < TA_N_LEV && lev_on; ++k) {
                idx[m] = TA_X_LEV + k;
                val[m++] = w[a1] * nav.c_b1n.m[a2][k] - w[a2] * nav.c_b1n.m[a1][k];
            }
            update(g, idx, val, m, r);
        }
    }
    {   /* the attitude rows: J (C_b1^n mu - phi - w dt), J the Euler Jacobian where the filter
         * takes Euler rows (the paper's model, rounded outputs), else I */
        const ta_real r = ta_noise_in_use(f, 1) / n;
        ta_real jac[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        if (f->cfg.model == TA_MODEL_PAPER || ta_quantised(&f->cfg)) {
            ta_mat3 chat, p;
            memcpy(chat.m, f->c_est, sizeof chat.m);
            ta_mat3_mul(&nav.c_b1n, &chat, &p);
            if (ta_euler_jacobian(&p, jac) != 0) {
                return;    /* singular: the filter skips these rows too */
            }
        }
        for (i = 0; i < 3; ++i) {
            int idx[7];
            ta_real val[7];
            for (k = 0; k < 3; ++k) {
                idx[k] = TA_X_PHI + k;
                val[k] = -jac[i][k];
                idx[3 + k] = TA_X_MU + k;
                val[3 + k] = jac[i][0] * nav.c_b1n.m[0][k] + jac[i][1] * nav.c_b1n.m[1][k] +
                             jac[i][2] * nav.c_b1n.m[2][k];
            }
            idx[6] = TA_X_DT;
            val[6] = -(jac[i][0] * w[0] + jac[i][1] * w[1] + jac[i][2] * w[2]);
            update(g, idx, val, dt_on ? 7 : 6, r);
        }
    }
}
