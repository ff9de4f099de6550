/*
 * Transfer alignment (twinalign/transfer.h; docs/filter.md, "Transfer alignment").
 *
 * The covariance is factorised (ud.h), the dual-INS filter's routines: the states are laid out
 * for them, the dynamic ones (phi, dv; F has rows for those only) first.
 */
#include <stddef.h>
#include <string.h>

#include "filter/filter_internal.h"
#include "settings/settings.h"
#include "transfer/transfer_internal.h"
#include "transfer/strapdown.h"
#include "math/ud.h"
#include "twinalign/keys.h"
#include "twinalign/transfer.h"

#define NX TA_TX_NX
#define DEG (TA_PI / 180)
#define DPH (DEG / 3600)              /* deg/h in rad/s */
#define UG TA_R(9.80665e-6)           /* micro-g in m/s^2 */
#define HIST_SPACING_US 5000          /* a history entry at most every 5 ms */
#define NOISE_EVERY 16                /* static-state noise added every this many samples */

typedef char ta_tx_dynamic_first[(TA_TX_VEL + 3 <= TA_NY && TA_TX_NX == TA_NX) ? 1 : -1];
typedef char ta_tx_cfg_first[offsetof(ta_tx, cfg) == 0 ? 1 : -1];

static ta_real sq(ta_real a)
{
    return a * a;
}

void ta_tx_config_default(ta_tx_config *cfg)
{
    if (cfg != NULL) {
        memset(cfg, 0, sizeof *cfg);
        ta_keys_default(TA_KEYS_TRANSFER, cfg);
    }
}

static int sample_ok(const ta_ins_sample *s, ta_real vmax)
{
    const ta_real v[9] = {s->lat, s->lon, s->alt, s->vel[0], s->vel[1], s->vel[2],
                          s->roll, s->pitch, s->heading};
    int i;
    for (i = 0; i < 9; ++i) {
        if (!ta_finite(v[i])) {
            return TA_ERR_NOT_FINITE;
        }
    }
    if (ta_fabs(s->lat) > TA_PI / 2 || s->alt < TA_R(-1e4) || s->alt > TA_R(1e5) ||
        ta_fabs(s->vel[0]) > vmax || ta_fabs(s->vel[1]) > vmax || ta_fabs(s->vel[2]) > vmax ||
        ta_fabs(s->roll) > TA_PI || ta_fabs(s->pitch) > TA_PI / 2 ||
        ta_fabs(s->heading) > 2 * TA_PI) {
        return TA_ERR_RANGE;
    }
    return TA_OK;
}

/* ---- covariance -------------------------------------------------------------------------- */

static ta_real var(const ta_tx *f, int i)
{
    return ta_ud_element(&f->cov, i, i);
}

/* State i made independent of every other with variance v: its row and column of U cleared. */
static void decouple(ta_tx *f, int i, ta_real v)
{
    int j;
    for (j = 0; j < TA_NX; ++j) {
        if (j > i) {
            f->cov.ut[j][i] = 0;
        } else if (j < i) {
            f->cov.ut[i][j] = 0;
        }
    }
    f->cov.d[i] = v;
}

/* The slave's attitude and velocity errors at a start from INS1's attitude C1: the slave is
 * C1 C_hat, so its attitude error is C1 mu plus an independent part e (INS1's own error, the
 * start's time mismatch). In the factors, x_phi = e + C1 x_mu: row i of phi holds C1's row times
 * mu's rows of U, D_phi = var(e); no other state's row refers to phi or dv (they come first). */
static void open_slave(ta_tx *f, const ta_mat3 *c1)
{
    const ta_tx_config *c = &f->cfg;
    int i, j, k;
    for (i = 0; i < 3; ++i) {
        decouple(f, TA_TX_VEL + i, sq(c->init_vel_sigma_mps));
        for (j = i + 1; j < TA_NX; ++j) {
            ta_real u = 0;
            for (k = 0; k < 3; ++k) {
                const int m = TA_TX_MU + k;
                u += c1->m[i][k] * (j == m ? 1 : (j > m ? f->cov.ut[j][m] : 0));
            }
            f->cov.ut[j][TA_TX_PHI + i] = u;
        }
        f->cov.d[TA_TX_PHI + i] = sq(c->init_att_sigma_deg * DEG);
    }
}

void ta_tx_reopen_biases(ta_tx *f)
{
    int i;
    for (i = 0; i < 3; ++i) {
        decouple(f, TA_TX_BG + i, sq(f->cfg.gyro_bias_dph * DPH));
        decouple(f, TA_TX_BA + i, sq(f->cfg.accel_bias_mg * 1000 * UG));
    }
}

static void add_pending_noise(ta_tx *f)
{
    ta_ud_add_pending(&f->cov, f->q_pending);
    f->since_noise = 0;
}

static void bound(ta_tx *f)
{
    f->count.bounded += ta_ud_bound(&f->cov, f->var_min, f->var_max);
}

static void start_filter(ta_tx *f);

int ta_tx_init(ta_tx *f, const ta_tx_config *cfg)
{
    if (f == NULL || cfg == NULL || ta_tx_config_problem(cfg) != NULL) {
        return TA_ERR_ARG;
    }
    memset(f, 0, sizeof *f);
    f->cfg = *cfg;
    start_filter(f);
    return TA_OK;
}

/* Everything but the configuration to its start: priors, the slave stopped, nothing waiting.
 * cfg comes first in ta_tx, so that what follows it can be cleared at once. */
static void start_filter(ta_tx *f)
{
    const ta_tx_config *c = &f->cfg;
    int i;
    memset((char *)f + offsetof(ta_tx, x), 0, sizeof *f - offsetof(ta_tx, x));
    f->q[0] = f->q_mis[0] = 1;
    f->dt = c->time_offset_ms * TA_R(1e-3);
    for (i = 0; i < NX; ++i) {
        f->cov.ut[i][i] = 1;
        f->cov.d[i] = 1;          /* the slave's rows are set at its start; the spare stays */
        f->var_min[i] = TA_R(1e-30);
        f->var_max[i] = TA_R(1e30);
    }
    for (i = 0; i < 3; ++i) {
        f->lever[i] = c->lever_m[i];
        f->cov.d[TA_TX_BG + i] = sq(c->gyro_bias_dph * DPH);
        f->cov.d[TA_TX_BA + i] = sq(c->accel_bias_mg * 1000 * UG);
        f->cov.d[TA_TX_MU + i] = sq(c->init_mis_sigma_deg * DEG);
        f->cov.d[TA_TX_LEV + i] = c->lever_sigma_m > 0 ? sq(c->lever_sigma_m) : sq(TA_R(1e-4));
    }
    f->cov.d[TA_TX_DT] = c->time_offset_sigma_ms > 0 ? sq(c->time_offset_sigma_ms * TA_R(1e-3))
                                                     : sq(TA_R(1e-7));
    for (i = 0; i < 3; ++i) {
        f->var_min[TA_TX_PHI + i] = f->var_min[TA_TX_MU + i] = sq(TA_R(0.01) * TA_ARCSEC);
        f->var_max[TA_TX_PHI + i] = f->var_max[TA_TX_MU + i] = sq(20 * DEG);
        f->var_min[TA_TX_VEL + i] = sq(TA_R(1e-5));
        f->var_max[TA_TX_VEL + i] = sq(TA_R(100));
        f->var_min[TA_TX_BG + i] = sq(TA_R(1e-4) * DPH);
        f->var_max[TA_TX_BG + i] = sq(10 * c->gyro_bias_dph * DPH) + sq(DPH);
        f->var_min[TA_TX_BA + i] = sq(TA_R(0.01) * UG);
        f->var_max[TA_TX_BA + i] = sq(10 * c->accel_bias_mg * 1000 * UG) + sq(UG);
        f->var_min[TA_TX_LEV + i] = sq(TA_R(1e-4));
        f->var_max[TA_TX_LEV + i] = sq(TA_R(100));
    }
    f->var_min[TA_TX_DT] = sq(TA_R(1e-7));
    f->var_max[TA_TX_DT] = sq(TA_R(1));
    {   /* at most every 5 ms, and at every sample of a slower IMU */
        const int64_t period = ta_span_us(TA_R(1e6) / c->imu_rate_hz);
        f->hist_every_us = period >= HIST_SPACING_US ? 0 : HIST_SPACING_US;
    }
}

/* The covariance over one sample: F has rows for phi and dv only (the biases, mu, dt and r are
 * constants), dynamic noise on phi, dv and the first gyro bias (TA_NY = 7 dynamic states),
 * the other biases' random walk added every NOISE_EVERY samples. */
static void propagate(ta_tx *f, const ta_mat3 *c, const ta_real f_n[3], const ta_real w_in[3],
                      const ta_real w_cor[3], ta_real T)
{
    ta_sparse *F = &f->work.F;
    const ta_tx_config *cf = &f->cfg;
    const ta_real q_att = sq(cf->gyro_arw_dpsh * DEG / 60), q_vel = sq(cf->accel_vrw_ugpshz * UG),
                  q_bg = sq(cf->gyro_bias_rw_dph_sqrth * DPH / 60),
                  q_ba = sq(cf->accel_bias_rw_ug_sqrts * UG);
    ta_real qdt[TA_NY];
    int i, k;
    F->n = 0;
#define PUT(r_, c_, v_) (F->row[F->n] = (uint8_t)(r_), F->col[F->n] = (uint8_t)(c_), F->val[F->n++] = (v_))
    /* phi' = -[w_in x] phi - C dbg */
    PUT(0, 1, w_in[2]);  PUT(0, 2, -w_in[1]);
    PUT(1, 0, -w_in[2]); PUT(1, 2, w_in[0]);
    PUT(2, 0, w_in[1]);  PUT(2, 1, -w_in[0]);
    /* dv' = [f x] phi - [(2 w_ie + w_en) x] dv + C dba */
    PUT(3, 1, -f_n[2]); PUT(3, 2, f_n[1]);
    PUT(4, 0, f_n[2]);  PUT(4, 2, -f_n[0]);
    PUT(5, 0, -f_n[1]); PUT(5, 1, f_n[0]);
    PUT(3, 4, w_cor[2]);  PUT(3, 5, -w_cor[1]);
    PUT(4, 3, -w_cor[2]); PUT(4, 5, w_cor[0]);
    PUT(5, 3, w_cor[1]);  PUT(5, 4, -w_cor[0]);
    for (i = 0; i < 3; ++i) {
        for (k = 0; k < 3; ++k) {
            PUT(i, TA_TX_BG + k, -c->m[i][k]);
            PUT(3 + i, TA_TX_BA + k, c->m[i][k]);
        }
    }
#undef PUT
    TA_ASSERT(F->n <= TA_F_MAX);
    for (i = 0; i < 3; ++i) {
        qdt[TA_TX_PHI + i] = q_att * T;
        qdt[TA_TX_VEL + i] = q_vel * T;
    }
    qdt[TA_TX_BG] = q_bg * T;
    ta_ud_time_update(&f->cov, &f->work, F, T, qdt);
    f->q_pending[TA_TX_BG + 1] += q_bg * T;
    f->q_pending[TA_TX_BG + 2] += q_bg * T;
    for (i = 0; i < 3; ++i) {
        f->q_pending[TA_TX_BA + i] += q_ba * T;
    }
    if (++f->since_noise >= NOISE_EVERY) {
        add_pending_noise(f);
    }
}

/* ---- history ----------------------------------------------------------------------------- */

static const ta_tx_point *hist_at(const ta_tx *f, uint32_t back)
{
    return &f->hist[(f->hist_head + TA_TX_HIST - back) % TA_TX_HIST];
}

/* The slot for a new point at time t: the newest entry again while it is within
 * hist_every_us of the one before it (the spacing kept), a new one otherwise. */
static ta_tx_point *hist_slot(ta_tx *f, int64_t t)
{
    if (!(f->hist_n > 1 && f->hist_every_us > 0 && t - hist_at(f, 1)->t_us < f->hist_every_us)) {
        f->hist_head = (f->hist_head + 1) % TA_TX_HIST;
        if (f->hist_n < TA_TX_HIST) {
            f->hist_n++;
        }
    }
    return &f->hist[f->hist_head];
}

static void hist_push(ta_tx *f, const ta_tx_point *p)
{
    *hist_slot(f, p->t_us) = *p;
}

/* The slave at time t from the history (linear in v and the rates, normalised linear in q).
 * Returns 0, or -1 if t is before the oldest entry or after the newest. */
static int hist_interp(const ta_tx *f, int64_t t, ta_tx_point *out)
{
    uint32_t b;
    if (f->hist_n == 0 || t > hist_at(f, 0)->t_us) {
        return -1;
    }
    for (b = 0; b + 1 < f->hist_n; ++b) {
        const ta_tx_point *hi = hist_at(f, b), *lo = hist_at(f, b + 1);
        if (t >= lo->t_us) {
            const ta_real u = (ta_real)(t - lo->t_us) / (ta_real)(hi->t_us - lo->t_us);
            ta_real dot = 0, s;
            int i;
            for (i = 0; i < 4; ++i) {
                dot += lo->q[i] * hi->q[i];
            }
            s = dot < 0 ? -1 : 1;
            for (i = 0; i < 4; ++i) {
                out->q[i] = (1 - u) * lo->q[i] + u * s * hi->q[i];
            }
            ta_quat_normalise(out->q);
            for (i = 0; i < 3; ++i) {
                out->v[i] = (1 - u) * lo->v[i] + u * hi->v[i];
                out->w_n[i] = (1 - u) * lo->w_n[i] + u * hi->w_n[i];
                out->a_n[i] = (1 - u) * lo->a_n[i] + u * hi->a_n[i];
                out->f_n[i] = (1 - u) * lo->f_n[i] + u * hi->f_n[i];
            }
            out->t_us = t;
            return 0;
        }
    }
    if (t == hist_at(f, 0)->t_us) {
        *out = *hist_at(f, 0);
        return 0;
    }
    return -1;
}

/* ---- the slave's start, the fusion, the feedback ------------------------------------------ */

static void start_slave(ta_tx *f, const ta_ins_sample *m, const ta_real dang[3])
{
    ta_mat3 c1, cm, c2;
    ta_real r_n[3], w_n[3], w_ie[3], w_en[3];
    ta_tx_point p;
    int i;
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
    open_slave(f, &c1);
    f->started = 1;
    f->hist_n = 0;
    memset(&p, 0, sizeof p);
    p.t_us = f->t_imu_us;
    memcpy(p.q, f->q, sizeof p.q);
    memcpy(p.v, f->v, sizeof p.v);
    memcpy(p.w_n, w_n, sizeof p.w_n);
    hist_push(f, &p);
}

/* One scalar z = h x + v, var r, h dense over the states (its nonzeros taken, held states
 * left out): the gate, then Bierman's update and x <- x + k nu. Returns 1 if gated. */
static int scalar(ta_tx *f, const ta_real h[NX], ta_real z, ta_real r)
{
    int *idx = f->hidx, m = 0, i;
    ta_real *val = f->hval, nu = z, s;
    for (i = 0; i < NX; ++i) {
        if (h[i] != 0 && !(i == TA_TX_DT && f->cfg.time_offset_sigma_ms == 0) &&
            !(i >= TA_TX_LEV && i < TA_TX_LEV + 3 && f->cfg.lever_sigma_m == 0)) {
            idx[m] = i;
            val[m++] = h[i];
            nu -= h[i] * f->x[i];
        }
    }
    if (m == 0) {
        return 1;
    }
    s = ta_ud_prepare(&f->cov, idx, val, m, r, &f->work.z);
    if (!(s > 0)) {
        return 1;
    }
    if (f->cfg.gate_sigma > 0 && nu * nu > sq(f->cfg.gate_sigma) * s) {
        f->count.gated++;
        return 1;
    }
    ta_ud_update(&f->cov, &f->work.z, f->work.kg);
    for (i = 0; i < NX; ++i) {
        f->x[i] += f->work.kg[i] * nu;
    }
    return 0;
}

static void feedback(ta_tx *f)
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
static void fuse(ta_tx *f, int64_t t1, const ta_ins_sample *m, const ta_tx_point *sp,
                 ta_real back)
{
    ta_mat3 c1, cs, ma, mb;
    ta_real res[3], r_n[3], lev_v[3], *h = f->h;
    const ta_real ra = sq(f->cfg.att_noise_arcsec * TA_ARCSEC), rv = sq(f->cfg.vel_noise_mps);
    int i, k;
    add_pending_noise(f);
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
        scalar(f, h, res[i], ra);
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
        const ta_real zv = sp->v[i] - m->vel[i] - lev_v[i];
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
        scalar(f, h, zv, rv);
    }
    feedback(f);
    bound(f);
    f->count.fused++;
    f->t_fused_us = t1;
}

/* A state no longer finite is not repaired piecewise: the filter starts over from its priors
 * (the counters and the time line kept), the slave from the next INS1 record. */
static void restart_if_broken(ta_tx *f, uint32_t fused_before)
{
    /* a fusion may have broken the factors: all of it is checked then; a sample alone only
     * moves the slave's solution and the variances (an O(n) look, not O(n^2)) */
    int ok = 1, i;
    if (f->count.fused != fused_before) {
        ok = ta_tx_finite(f);
    } else {
        for (i = 0; i < 4; ++i) {
            ok &= ta_finite(f->q[i]);
        }
        for (i = 0; i < NX; ++i) {
            ok &= f->cov.d[i] > 0 && ta_finite(f->cov.d[i]);
        }
        for (i = 0; i < 3; ++i) {
            ok &= ta_finite(f->v[i]);
        }
    }
    if (!ok) {
        const ta_tx_counters c = f->count;
        const int64_t t_imu = f->t_imu_us, t_master = f->t_master_us, t_fused = f->t_fused_us;
        const int have_imu = f->have_imu, have_master = f->have_master;
        start_filter(f);
        f->count = c;
        f->count.restarts++;
        f->t_imu_us = t_imu;
        f->have_imu = have_imu;
        f->t_master_us = t_master;
        f->have_master = have_master;
        f->t_fused_us = t_fused;
    }
}

/* Fuse (or drop) the waiting records the slave has reached. */
static void serve_pending(ta_tx *f)
{
    while (f->pend_n > 0) {
        const int64_t ts = f->pend[0].t_us + ta_span_us(f->dt * TA_R(1e6));
        if (ts > f->t_imu_us) {
            break;
        }
        if (hist_interp(f, ts, &f->sp) == 0) {    /* in f: an ECU's stack stays small */
            fuse(f, f->pend[0].t_us, &f->pend[0].s, &f->sp,
                 (ta_real)(f->t_imu_us - ts) * TA_R(1e-6));
        } else {
            f->count.too_old++;
        }
        f->lat = f->pend[0].s.lat;
        f->alt = f->pend[0].s.alt;
        memmove(&f->pend[0], &f->pend[1], (f->pend_n - 1) * sizeof f->pend[0]);
        f->pend_n--;
    }
}

int ta_tx_master(ta_tx *f, int64_t t_us, const ta_ins_sample *m)
{
    int rc;
    if (f == NULL || m == NULL) {
        return TA_ERR_ARG;
    }
    if ((rc = sample_ok(m, f->cfg.max_speed_mps)) != TA_OK || t_us > TA_T_MAX_US ||
        t_us < -TA_T_MAX_US) {
        f->count.rejected++;
        return rc != TA_OK ? rc : TA_ERR_RANGE;
    }
    if (f->have_master && t_us <= f->t_master_us) {
        f->count.rejected++;
        return TA_ERR_TIME_ORDER;
    }
    f->have_master = 1;
    f->t_master_us = t_us;
    f->count.master++;
    if (f->pend_n == TA_TX_PENDING) {
        f->count.overflow++;
        return TA_OK;
    }
    f->pend[f->pend_n].t_us = t_us;
    f->pend[f->pend_n].s = *m;
    f->pend_n++;
    if (f->started) {
        const uint32_t fused = f->count.fused;
        serve_pending(f);
        restart_if_broken(f, fused);
    }
    return TA_OK;
}

int ta_tx_imu(ta_tx *f, const ta_imu_sample *s)
{
    ta_real dang[3], dvel[3], v0[3], T;
    ta_sd_motion mo;
    ta_tx_point *p;
    int i;
    if (f == NULL || s == NULL) {
        return TA_ERR_ARG;
    }
    for (i = 0; i < 3; ++i) {
        if (!ta_finite(s->dang[i]) || !ta_finite(s->dvel[i])) {
            f->count.rejected++;
            return TA_ERR_NOT_FINITE;
        }
        if (ta_fabs(s->dang[i]) > 1 || ta_fabs(s->dvel[i]) > 100) {
            f->count.rejected++;
            return TA_ERR_RANGE;
        }
    }
    if (s->t_us > TA_T_MAX_US || s->t_us < -TA_T_MAX_US) {
        f->count.rejected++;
        return TA_ERR_RANGE;
    }
    if (f->have_imu && s->t_us <= f->t_imu_us) {
        f->count.rejected++;
        return TA_ERR_TIME_ORDER;
    }
    T = f->have_imu ? (ta_real)(s->t_us - f->t_imu_us) * TA_R(1e-6) : 0;
    if (f->have_imu && T * f->cfg.imu_rate_hz < TA_R(0.5)) {
        f->count.rejected++;
        return TA_ERR_TIME_STEP;
    }
    f->count.imu++;
    if (f->have_imu && T > f->cfg.max_gap_s) {   /* the slave cannot bridge it: restart */
        f->count.gaps++;
        f->started = 0;
        f->t_imu_us = s->t_us;
        f->pend_n = 0;
        return TA_GAP;
    }
    f->have_imu = 1;
    f->t_imu_us = s->t_us;
    if (!f->started) {
        /* the newest waiting record the slave has reached starts it */
        int started = 0;
        ta_ins_sample m;
        while (f->pend_n > 0 && f->pend[0].t_us + ta_span_us(f->dt * TA_R(1e6)) <= s->t_us) {
            m = f->pend[0].s;
            memmove(&f->pend[0], &f->pend[1], (f->pend_n - 1) * sizeof f->pend[0]);
            f->pend_n--;
            started = 1;
        }
        if (started) {
            start_slave(f, &m, s->dang);
        }
        return TA_OK;
    }
    f->count.imu_used++;
    for (i = 0; i < 3; ++i) {
        dang[i] = s->dang[i] - f->bg[i] * T;
        dvel[i] = s->dvel[i] - f->ba[i] * T;
        v0[i] = f->v[i];
    }
    ta_sd_step(f->q, f->v, dang, dvel, f->dang_prev, f->dvel_prev, T, f->lat, f->alt, &mo);
    propagate(f, &mo.c, mo.f_n, mo.w_in, mo.w_cor, T);   /* bounded at each fusion */
    memcpy(f->dang_prev, dang, sizeof dang);
    memcpy(f->dvel_prev, dvel, sizeof dvel);
    p = hist_slot(f, s->t_us);             /* written in place: no copy on the stack */
    p->t_us = s->t_us;
    memcpy(p->q, f->q, sizeof p->q);
    for (i = 0; i < 3; ++i) {
        p->v[i] = f->v[i];
        p->w_n[i] = mo.w_nb_n[i];
        p->a_n[i] = (f->v[i] - v0[i]) / T;
        p->f_n[i] = mo.f_n[i];
    }
    {
        const uint32_t fused = f->count.fused;
        serve_pending(f);
        restart_if_broken(f, fused);
    }
    return TA_OK;
}

/* ---- outputs ------------------------------------------------------------------------------ */

int ta_tx_finite(const ta_tx *f)
{
    int i, j;
    for (i = 0; i < 4; ++i) {
        if (!ta_finite(f->q[i]) || !ta_finite(f->q_mis[i])) {
            return 0;
        }
    }
    for (i = 0; i < NX; ++i) {
        if (!(f->cov.d[i] > 0) || !ta_finite(f->cov.d[i]) || !ta_finite(f->x[i])) {
            return 0;
        }
        for (j = 0; j < NX; ++j) {
            if (!ta_finite(f->cov.ut[i][j])) {
                return 0;
            }
        }
    }
    for (i = 0; i < 3; ++i) {
        if (!ta_finite(f->v[i]) || !ta_finite(f->bg[i]) || !ta_finite(f->ba[i]) ||
            !ta_finite(f->lever[i])) {
            return 0;
        }
    }
    return ta_finite(f->dt);
}

int ta_tx_estimate(const ta_tx *f, ta_estimate *out)
{
    ta_mat3 cm;
    ta_real psi, theta, gamma, conv;
    int i;
    if (f == NULL || out == NULL) {
        return TA_ERR_ARG;
    }
    memset(out, 0, sizeof *out);
    out->t_us = f->t_fused_us;
    if (!ta_tx_finite(f)) {
        for (i = 0; i < 3; ++i) {
            out->sigma[i] = TA_PI;
        }
        if (f->count.fused > 0) {
            out->flags |= TA_FLAG_INITIALISED;
        }
        return TA_OK;
    }
    out->flags |= TA_FLAG_HEALTHY;
    ta_quat_to_dcm(f->q_mis, &cm);
    ta_dcm_to_euler(&cm, &psi, &theta, &gamma);
    out->angle[0] = theta;
    out->angle[1] = gamma;
    out->angle[2] = psi;
    conv = f->cfg.converged_sigma_arcsec * TA_ARCSEC;
    for (i = 0; i < 3; ++i) {
        const ta_real pm = var(f, TA_TX_MU + i), pl = var(f, TA_TX_LEV + i);
        out->sigma[i] = ta_sqrt(pm > 0 ? pm : 0);
        out->lever[i] = f->lever[i];
        out->sigma_lever[i] = f->cfg.lever_sigma_m > 0 ? ta_sqrt(pl > 0 ? pl : 0) : 0;
    }
    out->time_offset = f->dt;
    {
        const ta_real pt = var(f, TA_TX_DT);
        out->sigma_time_offset = f->cfg.time_offset_sigma_ms > 0 ? ta_sqrt(pt > 0 ? pt : 0) : 0;
    }
    if (f->count.fused > 0) {
        out->flags |= TA_FLAG_INITIALISED;
        for (i = 0; i < 3; ++i) {
            if (out->sigma[i] < conv) {
                out->flags |= (uint32_t)TA_FLAG_CONV_THETA << i;
            }
        }
    }
    if (f->cfg.time_offset_sigma_ms == 0 ||
        out->sigma_time_offset < f->cfg.converged_time_offset_ms * TA_R(1e-3)) {
        out->flags |= TA_FLAG_CONV_TIME;
    }
    if (f->cfg.lever_sigma_m == 0 ||
        (out->sigma_lever[0] < f->cfg.converged_lever_m &&
         out->sigma_lever[1] < f->cfg.converged_lever_m &&
         out->sigma_lever[2] < f->cfg.converged_lever_m)) {
        out->flags |= TA_FLAG_CONV_LEVER;
    }
    return TA_OK;
}

int ta_tx_biases(const ta_tx *f, ta_real bg[3], ta_real sigma_bg[3], ta_real ba[3],
                 ta_real sigma_ba[3])
{
    int i;
    if (f == NULL || bg == NULL || sigma_bg == NULL || ba == NULL || sigma_ba == NULL) {
        return TA_ERR_ARG;
    }
    for (i = 0; i < 3; ++i) {
        const ta_real pg = var(f, TA_TX_BG + i), pa = var(f, TA_TX_BA + i);
        bg[i] = f->bg[i];
        ba[i] = f->ba[i];
        sigma_bg[i] = ta_sqrt((pg > 0 ? pg : 0) + sq(f->cfg.master_gyro_bias_dph * DPH));
        sigma_ba[i] = ta_sqrt((pa > 0 ? pa : 0) + sq(f->cfg.master_accel_bias_ug * UG));
    }
    return TA_OK;
}

int ta_tx_attitude(const ta_tx *f, ta_real *roll, ta_real *pitch, ta_real *heading)
{
    ta_mat3 c2, cm, c1;
    ta_real psi, theta, gamma;
    if (f == NULL || roll == NULL || pitch == NULL || heading == NULL || !f->started) {
        return TA_ERR_ARG;
    }
    ta_quat_to_dcm(f->q, &c2);
    ta_quat_to_dcm(f->q_mis, &cm);
    ta_mat3_mult(&c2, &cm, &c1);
    ta_dcm_to_euler(&c1, &psi, &theta, &gamma);
    *roll = gamma;
    *pitch = theta;
    *heading = psi > 0 ? 2 * TA_PI - psi : -psi;
    return TA_OK;
}
