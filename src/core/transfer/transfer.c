/*
 * Transfer alignment (twinalign/transfer.h; docs/filter.md, "Transfer alignment"): the flow of
 * samples and records. Each IMU sample advances the slave's strapdown and the covariance
 * (covariance.c) and lands in the slave's history (history.c); each INS1 record waits until the
 * slave has passed its time, then is fused against the slave there (fusion.c). The outputs are
 * estimate.c's, the state blob transfer_blob.c's.
 */
#include <stddef.h>
#include <string.h>

#include "filter/filter_internal.h"
#include "math/earth.h"
#include "math/nis.h"
#include "time/coarse.h"
#include "settings/settings.h"
#include "transfer/strapdown.h"
#include "transfer/transfer_internal.h"
#include "twinalign/keys.h"

#define HIST_SPACING_US 5000          /* a history entry at most every 5 ms */
/* The coarse search's bin: TA_COARSE_LAGS of them either side reach +-1 s (the default build;
 * +-0.2 s with the ECU presets' narrow TA_TIME_SHIFT), and an aiding INS at 10 Hz fills every
 * other one or so. */
#define TX_COARSE_BIN_US 40000
/* An offset found further than this from the time base in use moves it (the calibration then
 * restarts on the new one); nearer ones are the dt state's (its prior: tx.time_offset_sigma_ms) */
#define TX_COARSE_APPLY_US 50000
#define TX_RATE_MAX_STEP_US 500000    /* no rate across a longer step */

typedef char ta_tx_dynamic_first[(TA_TX_VEL + 3 <= TA_NY && TA_TX_NX == TA_NX) ? 1 : -1];
typedef char ta_tx_cfg_first[offsetof(ta_tx, cfg) == 0 ? 1 : -1];

void ta_tx_config_default(ta_tx_config *cfg)
{
    if (cfg != NULL) {
        memset(cfg, 0, sizeof *cfg);
        ta_keys_default(&ta_tx_keys, cfg);
    }
}

int ta_tx_config_grade(ta_tx_config *cfg, ta_tx_grade grade)
{
    /* gyro bias [deg/h], accel bias [mg], ARW, VRW, gyro and accel bias walks */
    static const ta_real g[4][6] = {
        {TA_R(7200), TA_R(50), TA_R(0.5), TA_R(300), TA_R(100), TA_R(100)},
        {TA_R(1000), TA_R(10), TA_R(0.3), TA_R(100), TA_R(20), TA_R(20)},
        {TA_R(10), TA_R(1), TA_R(0.1), TA_R(50), TA_R(1), TA_R(5)},
        {TA_R(0.01), TA_R(0.05), TA_R(0.002), TA_R(5), TA_R(0.001), TA_R(0.1)}};
    if (cfg == NULL || (unsigned)grade > 3u) {
        return TA_ERR_ARG;
    }
    cfg->gyro_bias_dph = g[grade][0];
    cfg->accel_bias_mg = g[grade][1];
    cfg->gyro_arw_dpsh = g[grade][2];
    cfg->accel_vrw_ugpshz = g[grade][3];
    cfg->gyro_bias_rw_dph_sqrth = g[grade][4];
    cfg->accel_bias_rw_ug_sqrts = g[grade][5];
    return TA_OK;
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

static void start_filter(ta_tx *f);

int ta_tx_init(ta_tx *f, const ta_tx_config *cfg)
{
    if (f == NULL || cfg == NULL || !ta_tx_config_valid(cfg)) {
        return TA_ERR_ARG;
    }
    memset(f, 0, sizeof *f);
    f->cfg = *cfg;
    f->shift_us = ta_span_us(cfg->time_offset_ms * TA_R(1e3));   /* the prior's mean */
    if (cfg->time_offset_sigma_ms > 0) {
        ta_coarse_start_bins(&f->coarse, TX_COARSE_BIN_US);
    }
    {   /* the nominal mounting: the estimate's Euler form (conventions.md) */
        ta_mat3 c;
        ta_euler_to_dcm(cfg->mount_deg[2] * DEG, cfg->mount_deg[0] * DEG, cfg->mount_deg[1] * DEG, &c);
        ta_dcm_to_quat(&c, f->q_start);
    }
    ta_tx_orient_reset(f);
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
    f->q[0] = 1;
    memcpy(f->q_mis, f->q_start, sizeof f->q_mis);
    f->dt = 0;                    /* what remains of the time offset beyond shift_us */
    ta_nis_reset(&f->nis[0]);
    ta_nis_reset(&f->nis[1]);
    for (i = 0; i < NX; ++i) {
        f->cov.ut[i][i] = 1;
        f->cov.d[i] = 1;          /* the slave's rows are set at its start; the spare stays */
        f->var_min[i] = TA_R(1e-30);
        f->var_max[i] = TA_R(1e30);
    }
    for (i = 0; i < 3; ++i) {
        f->lever[i] = c->lever_m[i];
        f->cov.d[TA_TX_BG + i] = ta_tx_sq(c->gyro_bias_dph * DPH);
        f->cov.d[TA_TX_BA + i] = ta_tx_sq(c->accel_bias_mg * 1000 * UG);
        f->cov.d[TA_TX_MU + i] = ta_tx_sq(c->init_mis_sigma_deg * DEG);
        f->cov.d[TA_TX_LEV + i] = c->lever_sigma_m > 0 ? ta_tx_sq(c->lever_sigma_m) : ta_tx_sq(TA_R(1e-4));
    }
    f->cov.d[TA_TX_DT] = c->time_offset_sigma_ms > 0 ? ta_tx_sq(c->time_offset_sigma_ms * TA_R(1e-3))
                                                     : ta_tx_sq(TA_R(1e-7));
    for (i = 0; i < 3; ++i) {
        f->var_min[TA_TX_PHI + i] = f->var_min[TA_TX_MU + i] = ta_tx_sq(TA_R(0.01) * TA_ARCSEC);
        f->var_max[TA_TX_PHI + i] = f->var_max[TA_TX_MU + i] = ta_tx_sq(20 * DEG);
        f->var_min[TA_TX_VEL + i] = ta_tx_sq(TA_R(1e-5));
        f->var_max[TA_TX_VEL + i] = ta_tx_sq(TA_R(100));
        f->var_min[TA_TX_BG + i] = ta_tx_sq(TA_R(1e-4) * DPH);
        f->var_max[TA_TX_BG + i] = ta_tx_sq(10 * c->gyro_bias_dph * DPH) + ta_tx_sq(DPH);
        f->var_min[TA_TX_BA + i] = ta_tx_sq(TA_R(0.01) * UG);
        f->var_max[TA_TX_BA + i] = ta_tx_sq(10 * c->accel_bias_mg * 1000 * UG) + ta_tx_sq(UG);
        f->var_min[TA_TX_LEV + i] = ta_tx_sq(TA_R(1e-4));
        f->var_max[TA_TX_LEV + i] = ta_tx_sq(TA_R(100));
    }
    f->var_min[TA_TX_DT] = ta_tx_sq(TA_R(1e-7));
    f->var_max[TA_TX_DT] = ta_tx_sq(TA_R(1));
    /* INS1's heading error: a Gauss-Markov process held as a random walk bounded at its sigma
     * (the static states have no dynamics here; over a flight the two differ little) */
    f->cov.d[TA_TX_EPS_U] = c->master_heading_sigma_deg > 0 ? ta_tx_sq(c->master_heading_sigma_deg * DEG)
                                                          : ta_tx_sq(TA_R(1e-6) * DEG);
    f->var_min[TA_TX_EPS_U] = ta_tx_sq(TA_R(1e-6) * DEG);
    f->var_max[TA_TX_EPS_U] = f->cov.d[TA_TX_EPS_U];
    {   /* at most every 5 ms, and at every sample of a slower IMU */
        const int64_t period = ta_span_us(TA_R(1e6) / c->imu_rate_hz);
        f->hist_every_us = period >= HIST_SPACING_US ? 0 : HIST_SPACING_US;
    }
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

/* The calibration from its priors on the time base shift (the slave from the next INS1
 * record), the counters and the streams' places kept. */
static void restart_calibration(ta_tx *f, int64_t shift)
{
    const ta_tx_counters c = f->count;
    const int64_t t_imu = f->t_imu_us + f->shift_us, t_master = f->t_master_us;
    const int have_imu = f->have_imu, have_master = f->have_master;
    start_filter(f);
    f->count = c;
    f->shift_us = shift;
    f->have_first = 0;
    f->t_imu_us = t_imu - shift;    /* the last sample's tag on the time base */
    f->have_imu = have_imu;
    f->t_master_us = t_master;
    f->have_master = have_master;
}

/* The coarse search found the IMU's clock: if it is not the time base in use, the calibration
 * restarts on it (what was learnt against the wrong one would mislead: a lever arm and a
 * misalignment fitted to 650 ms of lag). The orientation's pairs are dropped only when the base
 * itself moves: a fine filter whose dt wandered off (on a slave whose orientation is not yet
 * known it does) is restarted, but the pairs were taken on the right base. */
static void realign(ta_tx *f)
{
    const int64_t found = -f->coarse.offset_us;   /* INS1's signal at t is the IMU's at t + dt */
    const int64_t now = f->shift_us + ta_span_us(f->dt * TA_R(1e6));
    const int base_moves = found - f->shift_us > TX_COARSE_APPLY_US ||
                           f->shift_us - found > TX_COARSE_APPLY_US;
    if (found - now <= TX_COARSE_APPLY_US && now - found <= TX_COARSE_APPLY_US) {
        return;
    }
    restart_calibration(f, found);
    f->count.realigned++;
    if (base_moves) {
        ta_tx_orient_reset(f);
    }
}

/* The coarse stage found the slave's orientation beyond the fine filter's reach: the
 * calibration restarts from it (what was learnt about the wrong one would mislead). */
static void reorient(ta_tx *f)
{
    ta_tx_orient_solve(f);
    if (f->orient.restart) {
        f->orient.restart = 0;
        memcpy(f->q_start, f->orient.q, sizeof f->q_start);
        restart_calibration(f, f->shift_us);
        f->count.reoriented++;
    }
}

/* INS1's rotation rate, its magnitude (whatever the mounting), from this record and the last,
 * into the coarse search as its stream 1. The rate alone: an aided INS's velocity noise (5 cm/s
 * at 10 Hz: 0.7 m/s^2 in a rate) raised every lag's sum as much as the drone's motion did, and
 * the search never decided. */
static void coarse_master(ta_tx *f, int64_t t_us, const ta_ins_sample *m)
{
    ta_mat3 c;
    int i, k;
    ta_attitude_dcm(m, &c);
    if (f->have1_prev && t_us - f->t1_prev_us <= TX_RATE_MAX_STEP_US) {
        const ta_real inv = TA_R(1e6) / ta_us_real(t_us - f->t1_prev_us);
        ta_real d[3][3], w[3], ch[TA_COARSE_CH];
        for (i = 0; i < 3; ++i) {
            for (k = 0; k < 3; ++k) {
                d[i][k] = c.m[i][0] * f->c1_prev[k][0] + c.m[i][1] * f->c1_prev[k][1] +
                          c.m[i][2] * f->c1_prev[k][2];
            }
        }
        w[0] = (d[2][1] - d[1][2]) * TA_R(0.5) * inv;
        w[1] = (d[0][2] - d[2][0]) * TA_R(0.5) * inv;
        w[2] = (d[1][0] - d[0][1]) * TA_R(0.5) * inv;
        memset(ch, 0, sizeof ch);
        ch[0] = ta_sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
        if (ta_coarse_add(&f->coarse, 1, f->t1_prev_us + (t_us - f->t1_prev_us) / 2, ch) ==
            TA_COARSE_FOUND) {
            realign(f);
        }
    }
    memcpy(f->c1_prev, c.m, sizeof f->c1_prev);
    f->t1_prev_us = t_us;
    f->have1_prev = 1;
}

/* The IMU's, of the sample over (t_us - T, t_us] (raw tags), as stream 0. */
static void coarse_imu(ta_tx *f, const ta_imu_sample *s, int64_t step_us)
{
    const ta_real inv = TA_R(1e6) / ta_us_real(step_us);
    ta_real ch[TA_COARSE_CH];
    memset(ch, 0, sizeof ch);
    ch[0] = ta_sqrt(s->dang[0] * s->dang[0] + s->dang[1] * s->dang[1] + s->dang[2] * s->dang[2]) * inv;
    if (ta_coarse_add(&f->coarse, 0, s->t_us - step_us / 2, ch) == TA_COARSE_FOUND) {
        realign(f);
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
        ta_tx_orient_record(f, f->pend[0].t_us, &f->pend[0].s);
        if (ta_tx_hist_interp(f, ts, &f->sp) == 0) {    /* in f: an ECU's stack stays small */
            ta_tx_fuse(f, f->pend[0].t_us, &f->pend[0].s, &f->sp,
                 ta_us_real(f->t_imu_us - ts) * TA_R(1e-6));
            ta_tx_change_tick(f);   /* here, not in the fusion's deeper frame */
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
    if (f->coarse.state == TA_COARSE_SEARCHING) {
        coarse_master(f, t_us, m);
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
        reorient(f);
    }
    return TA_OK;
}

int ta_tx_imu(ta_tx *f, const ta_imu_sample *raw)
{
    ta_imu_sample shifted;           /* the sample on the time base (its tag less shift_us) */
    const ta_imu_sample *s = &shifted;
    ta_real dang[3], dvel[3], v0[3], T;
    ta_sd_motion mo;
    ta_tx_point *p;
    int i;
    if (f == NULL || raw == NULL) {
        return TA_ERR_ARG;
    }
    shifted = *raw;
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
    if (raw->t_us > TA_T_MAX_US || raw->t_us < -TA_T_MAX_US) {
        f->count.rejected++;
        return TA_ERR_RANGE;
    }
    shifted.t_us = raw->t_us - f->shift_us;
    if (f->have_imu && s->t_us <= f->t_imu_us) {
        f->count.rejected++;
        return TA_ERR_TIME_ORDER;
    }
    T = f->have_imu ? ta_us_real(s->t_us - f->t_imu_us) * TA_R(1e-6) : 0;
    if (f->have_imu && T * f->cfg.imu_rate_hz < TA_R(0.5)) {
        f->count.rejected++;
        return TA_ERR_TIME_STEP;
    }
    if (f->have_imu && f->coarse.state == TA_COARSE_SEARCHING &&
        s->t_us - f->t_imu_us <= TX_RATE_MAX_STEP_US) {
        coarse_imu(f, raw, s->t_us - f->t_imu_us);   /* may move shift_us and t_imu_us alike */
        shifted.t_us = raw->t_us - f->shift_us;
    }
    f->count.imu++;
    if (f->restart_slave) {   /* a lock-out (fusion.c): the slave starts again from INS1 */
        f->restart_slave = 0;
        f->started = 0;
    }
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
            ta_tx_start_slave(f, &m, s->dang);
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
    ta_tx_propagate(f, &mo.c, mo.f_n, mo.w_in, mo.w_cor, T);   /* bounded at each fusion */
    memcpy(f->dang_prev, dang, sizeof dang);
    memcpy(f->dvel_prev, dvel, sizeof dvel);
    p = ta_tx_hist_slot(f, s->t_us);             /* written in place: no copy on the stack */
    p->t_us = s->t_us;
    memcpy(p->q, f->q, sizeof p->q);
    for (i = 0; i < 3; ++i) {
        p->v[i] = f->v[i];
        p->w_n[i] = mo.w_nb_n[i];
        p->a_n[i] = (f->v[i] - v0[i]) / T;
        p->f_n[i] = mo.f_n[i];
        p->w_raw[i] = s->dang[i] / T;
    }
    {
        const uint32_t fused = f->count.fused;
        serve_pending(f);
        restart_if_broken(f, fused);
        reorient(f);
    }
    return TA_OK;
}
