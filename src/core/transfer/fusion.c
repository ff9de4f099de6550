/* The slave's start from INS1's record, the fusion of a record's attitude and velocity
 * differences as sequential scalars, and the feedback of the errors into the slave. */
#include <string.h>

#include "filter/filter_internal.h"
#include "math/nis.h"
#include "math/numeric.h"
#include "math/rotation.h"
#include "math/ud.h"
#include "transfer/strapdown.h"
#include "transfer/transfer_internal.h"

#define GATED_RUN_US 1000000   /* as the dual-INS filter's reset_after_s default */

void ta_tx_start_slave(ta_tx *f, const ta_ins_sample *m, const ta_real dang[3])
{
    ta_mat3 c1, cm, c2;
    ta_real r_n[3], w_n[3], w_ie[3], w_en[3];
    ta_tx_point p;
    int i;
    if (f->resumed) {   /* a restored calibration: the slave may have been refitted meanwhile */
        f->resumed = 0;
        (void)ta_tx_change_suspect(f, 1);
    }
    ta_attitude_dcm(m, &c1);
    ta_quat_to_dcm(f->q_mis, &cm);
    ta_mat3_mul(&c1, &cm, &c2);
    ta_dcm_to_quat(&c2, f->q);
    ta_sd_rates(m->lat, m->alt, m->vel, w_ie, w_en);
    for (i = 0; i < 3; ++i) {   /* the body rate, from the sample that starts it */
        w_n[i] = (c2.m[i][0] * dang[0] + c2.m[i][1] * dang[1] + c2.m[i][2] * dang[2]) *
                     f->cfg.imu_rate_hz - w_ie[i] - w_en[i];
        r_n[i] = c1.m[i][0] * f->lever[0] + c1.m[i][1] * f->lever[1] + c1.m[i][2] * f->lever[2];
    }
    f->v[0] = m->vel[0] + w_n[1] * r_n[2] - w_n[2] * r_n[1];
    f->v[1] = m->vel[1] + w_n[2] * r_n[0] - w_n[0] * r_n[2];
    f->v[2] = m->vel[2] + w_n[0] * r_n[1] - w_n[1] * r_n[0];
    f->lat = m->lat;
    f->alt = m->alt;
    memset(f->dang_prev, 0, sizeof f->dang_prev);
    memset(f->dvel_prev, 0, sizeof f->dvel_prev);
    memset(f->x, 0, sizeof f->x);
    ta_tx_open_slave(f, &c1);
    f->gated_run[0] = f->gated_run[1] = 0;
    ta_nis_chain_break(&f->nis[0]);   /* a new slave: no difference across its start */
    ta_nis_chain_break(&f->nis[1]);
    f->started = 1;
    f->hist_n = 0;
    memset(&p, 0, sizeof p);
    p.t_us = f->t_imu_us;
    memcpy(p.q, f->q, sizeof p.q);
    memcpy(p.v, f->v, sizeof p.v);
    memcpy(p.w_n, w_n, sizeof p.w_n);
    for (i = 0; i < 3; ++i) {
        p.w_raw[i] = dang[i] * f->cfg.imu_rate_hz;
    }
    ta_tx_hist_push(f, &p);
}

/* One scalar z = h x + v, var r, h dense over the states (its nonzeros taken, held states
 * left out): the gate, then Bierman's update and x <- x + k nu; *post the residual it leaves
 * (nu r / s; nu if gated). Returns 1 if gated. */
static int scalar(ta_tx *f, int group, const ta_real h[NX], ta_real z, ta_real r, ta_real *post)
{
    int *idx = f->hidx, m = 0, i;
    ta_real *val = f->hval, nu = z, s;
    for (i = 0; i < NX; ++i) {
        if (h[i] != 0 && !(i == TA_TX_DT && f->cfg.time_offset_sigma_ms == 0) &&
            !(i == TA_TX_EPS_U && f->cfg.master_heading_sigma_deg == 0) &&
            !(i >= TA_TX_LEV && i < TA_TX_LEV + 3 && f->cfg.lever_sigma_m == 0)) {
            idx[m] = i;
            val[m++] = h[i];
            nu -= h[i] * f->x[i];
        }
    }
    *post = nu;
    if (m == 0) {
        return 1;
    }
    s = ta_ud_prepare(&f->cov, idx, val, m, r, &f->work.z);
    if (!(s > 0)) {
        return 1;
    }
    f->count.updates++;
    if (f->cfg.gate_sigma > 0 && nu * nu > ta_tx_sq(f->cfg.gate_sigma) * s) {
        f->count.gated++;
        ta_nis_add(&f->nis[group], nu, s, 1);
        return 1;
    }
    ta_nis_add(&f->nis[group], nu, s, 0);
    *post = nu * r / s;
    ta_ud_update(&f->cov, &f->work.z, f->work.kg);
    for (i = 0; i < NX; ++i) {
        f->x[i] += f->work.kg[i] * nu;
    }
    return 0;
}

/* A calibrated filter's lock-out tested for a change (change.c): the slave kept, its errors
 * re-opened with the mounting, counted. Returns 0 if the filter had nothing calibrated to test. */
static int test_change(ta_tx *f)
{
    if (!ta_tx_change_suspect(f, 0)) {
        return 0;
    }
    ta_tx_reopen_slave_errors(f);
    f->count.reopened++;
    return 1;
}

/* Each group's consistency window (nis.c), at a fusion of INS1's record tagged t1. A window
 * that closes with most of its updates gated is a lock-out (the slave drifted off beyond its
 * sigmas while the noise was set too low, or INS1's solution jumped): a calibrated filter tests
 * it for a change (change.c: the slave kept, its errors and the mounting re-opened); one not yet
 * calibrated restarts the slave from the next INS1 record, as after an IMU gap (its attitude and
 * velocity anew; biases, mounting, time offset and lever arm kept), so that the estimate follows
 * the data again; if they still disagree, the next window says so (TA_FLAG_INCONSISTENT). */
static void monitor(ta_tx *f, int64_t t1)
{
    const int64_t window_us = ta_span_us(f->cfg.consistency_window_s * TA_R(1e6));
    int g;
    for (g = 0; g < 2; ++g) {
        if (!ta_nis_tick(&f->nis[g], t1, window_us)) {
            continue;
        }
        if (f->nis[g].verdict & TA_NIS_OUT) {
            f->count.inconsistent++;
        }
        if (f->nis[g].gated_frac > TA_R(0.5) && !f->restart_slave) {
            if (!test_change(f)) {
                f->restart_slave = 1;   /* at the next IMU sample: not inside this record's serving */
                f->count.reopened++;
            }
        } else if ((f->nis[g].verdict & TA_NIS_OUT) && !f->restart_slave) {
            /* a calibrated filter whose data left its band without locking it out (a slave
             * turned by a degree is gated only in part): tested as a lock-out is */
            (void)test_change(f);
        }
    }
}

/* A calibrated filter whose group had an update gated on every record for a second has seen
 * its data jump (a turned slave, INS1's solution stepping): tested at once, not at the end of
 * the window (change.c), the slave kept and its errors re-opened with the mounting. */
static void track_gating(ta_tx *f, int g, int gated, int64_t t1)
{
    if (!gated) {
        f->gated_run[g] = 0;
        return;
    }
    if (!f->gated_run[g]) {
        f->gated_run[g] = 1;
        f->gated_since_us[g] = t1;
    } else if (t1 - f->gated_since_us[g] >= GATED_RUN_US && !f->restart_slave) {
        f->gated_run[g] = 0;
        (void)test_change(f);
    }
}

void ta_tx_feedback(ta_tx *f)
{
    ta_real phi[3], mu[3], dv[3];
    uint32_t b;
    int i;
    for (i = 0; i < 3; ++i) {
        phi[i] = f->x[TA_TX_PHI + i];
        dv[i] = f->x[TA_TX_VEL + i];
        mu[i] = f->x[TA_TX_MU + i];
        f->bg[i] += f->x[TA_TX_BG + i];
        f->ba[i] += f->x[TA_TX_BA + i];
        f->lever[i] += f->x[TA_TX_LEV + i];
        f->v[i] -= dv[i];
    }
    ta_quat_rotate_left(f->q, phi);        /* C = (I + [phi x]) C_hat */
    ta_quat_rotate_left(f->q_mis, mu);     /* C_b2^b1 = exp([mu x]) C_hat */
    f->dt += f->x[TA_TX_DT];
    f->eps_u += f->x[TA_TX_EPS_U];
    f->eps_u = f->eps_u > TA_R(0.2) ? TA_R(0.2) : (f->eps_u < TA_R(-0.2) ? TA_R(-0.2) : f->eps_u);
    /* hostile records can push the whole values anywhere: they stay where time arithmetic and
     * a restart can handle them (the variances are bounded; these are the values) */
    f->dt = f->dt > 1 ? 1 : (f->dt < -1 ? -1 : f->dt);
    for (i = 0; i < 3; ++i) {
        f->lever[i] = f->lever[i] > 1000 ? 1000 : (f->lever[i] < -1000 ? -1000 : f->lever[i]);
    }
    for (b = 0; b < f->hist_n; ++b) {      /* the history carries the same errors */
        ta_tx_point *p = &f->hist[(f->hist_head + TA_TX_HIST - b) % TA_TX_HIST];
        ta_quat_rotate_left(p->q, phi);
        for (i = 0; i < 3; ++i) {
            p->v[i] -= dv[i];
        }
    }
    memset(f->x, 0, sizeof f->x);
}

/* Fuse INS1's record m (tag t1) against the slave at t1 + dt_hat, sp, dt_back seconds before
 * the slave's newest state, to which the error states belong. */
void ta_tx_fuse(ta_tx *f, int64_t t1, const ta_ins_sample *m, const ta_tx_point *sp,
               ta_real back)
{
    ta_mat3 c1, cs, ma, mb;
    ta_real res[3], r_n[3], lev_v[3], zv[3], post_a[3], post_v[3], *h = f->h;
    int gated_att = 0, gated_vel = 0;
    const ta_real ra = ta_nis_noise(&f->nis[1], ta_tx_sq(f->cfg.att_noise_arcsec * TA_ARCSEC),
                                    f->cfg.noise_learn_max);
    const ta_real rv = ta_nis_noise(&f->nis[0], ta_tx_sq(f->cfg.vel_noise_mps), f->cfg.noise_learn_max);
    int i, k;
    ta_tx_add_pending_noise(f);
    if (f->count.fused > 0 && t1 > f->t_fused_us) {   /* a Gauss-Markov's mean decays */
        const ta_real a = ta_us_real(t1 - f->t_fused_us) * TA_R(1e-6) / f->cfg.master_heading_tau_s;
        f->eps_u *= a < 1 ? 1 - a : 0;
    }
    ta_attitude_dcm(m, &c1);
    ta_quat_to_dcm(f->q_mis, &ma);
    ta_mat3_mul(&c1, &ma, &mb);            /* C_b1^n C_hat */
    ta_quat_to_dcm(sp->q, &cs);
    ta_mat3_mult(&cs, &mb, &ma);           /* Z = C_hat_b2^n (C_b1^n C_hat)^T */
    ta_dcm_to_rotvec(&ma, res);
    /* z_att = -phi(t_s) - w dt_err + C1 mu,  phi(t_s) = phi + C dbg back */
    for (i = 0; i < 3; ++i) {
        memset(f->h, 0, sizeof f->h);
        h[TA_TX_PHI + i] = -1;
        for (k = 0; k < 3; ++k) {
            h[TA_TX_BG + k] = -cs.m[i][k] * back;
            h[TA_TX_MU + k] = c1.m[i][k];
        }
        h[TA_TX_DT] = -sp->w_n[i];
        if (i == 2) {     /* INS1's heading error turns the residual about up */
            h[TA_TX_EPS_U] = 1;
            res[2] -= f->eps_u;
        }
        gated_att |= scalar(f, 1, h, res[i], ra, &post_a[i]);
    }
    /* z_v = v_hat(t_s) - v1 - w x C1 r = dv(t_s) - a dt_err + [w x] C1 dr,
     * dv(t_s) = dv - ([f x] phi + C dba) back */
    for (i = 0; i < 3; ++i) {
        r_n[i] = c1.m[i][0] * f->lever[0] + c1.m[i][1] * f->lever[1] + c1.m[i][2] * f->lever[2];
    }
    lev_v[0] = sp->w_n[1] * r_n[2] - sp->w_n[2] * r_n[1];
    lev_v[1] = sp->w_n[2] * r_n[0] - sp->w_n[0] * r_n[2];
    lev_v[2] = sp->w_n[0] * r_n[1] - sp->w_n[1] * r_n[0];
    for (i = 0; i < 3; ++i) {
        const ta_real *w = sp->w_n, *fn = sp->f_n;
        zv[i] = sp->v[i] - m->vel[i] - lev_v[i];
        /* rows of [w x] and [f x] */
        const ta_real wx[3][3] = {{0, -w[2], w[1]}, {w[2], 0, -w[0]}, {-w[1], w[0], 0}};
        const ta_real fx[3][3] = {{0, -fn[2], fn[1]}, {fn[2], 0, -fn[0]}, {-fn[1], fn[0], 0}};
        memset(f->h, 0, sizeof f->h);
        h[TA_TX_VEL + i] = 1;
        for (k = 0; k < 3; ++k) {
            h[TA_TX_PHI + k] = -fx[i][k] * back;
            h[TA_TX_BA + k] = -cs.m[i][k] * back;
            h[TA_TX_LEV + k] = wx[i][0] * c1.m[0][k] + wx[i][1] * c1.m[1][k] + wx[i][2] * c1.m[2][k];
        }
        h[TA_TX_DT] = -sp->a_n[i];
        gated_vel |= scalar(f, 0, h, zv[i], rv, &post_v[i]);
    }
    ta_nis_diff2(&f->nis[1], res, post_a, 3);   /* INS1's white noise, learnt (nis.h) */
    ta_nis_diff2(&f->nis[0], zv, post_v, 3);
    ta_tx_feedback(f);
    track_gating(f, 0, gated_vel, t1);
    track_gating(f, 1, gated_att, t1);
    monitor(f, t1);
    if (!f->have_first) {
        f->t_first_us = t1;
        f->have_first = 1;
    }
    ta_tx_bound(f);
    f->count.fused++;
    f->t_fused_us = t1;
}
