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
#include "settings/settings.h"
#include "transfer/strapdown.h"
#include "transfer/transfer_internal.h"
#include "twinalign/keys.h"

#define HIST_SPACING_US 5000          /* a history entry at most every 5 ms */

typedef char ta_tx_dynamic_first[(TA_TX_VEL + 3 <= TA_NY && TA_TX_NX == TA_NX) ? 1 : -1];
typedef char ta_tx_cfg_first[offsetof(ta_tx, cfg) == 0 ? 1 : -1];

void ta_tx_config_default(ta_tx_config *cfg)
{
    if (cfg != NULL) {
        memset(cfg, 0, sizeof *cfg);
        ta_keys_default(&ta_tx_keys, cfg);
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

static void start_filter(ta_tx *f);

int ta_tx_init(ta_tx *f, const ta_tx_config *cfg)
{
    if (f == NULL || cfg == NULL || !ta_tx_config_valid(cfg)) {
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

/* Fuse (or drop) the waiting records the slave has reached. */
static void serve_pending(ta_tx *f)
{
    while (f->pend_n > 0) {
        const int64_t ts = f->pend[0].t_us + ta_span_us(f->dt * TA_R(1e6));
        if (ts > f->t_imu_us) {
            break;
        }
        if (ta_tx_hist_interp(f, ts, &f->sp) == 0) {    /* in f: an ECU's stack stays small */
            ta_tx_fuse(f, f->pend[0].t_us, &f->pend[0].s, &f->sp,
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
    }
    {
        const uint32_t fused = f->count.fused;
        serve_pending(f);
        restart_if_broken(f, fused);
    }
    return TA_OK;
}
