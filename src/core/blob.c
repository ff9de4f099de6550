/*
 * Persistence of the whole filter as a byte blob: little-endian, versioned, CRC-32 at the end.
 *
 *   "TAFS" | u16 version | u8 sizeof(ta_real) | u8 TA_NX | payload | u32 crc32(all before)
 *
 * The payload lists every field explicitly (no struct dump), so padding and struct layout
 * never leak into the format. Derived quantities (process noise, bounds) are recomputed.
 */
#include <string.h>

#include "internal.h"

#define TA_BLOB_VERSION 1u
#define N_CFG_REALS 20
#define N_COUNTERS 9
/* reals: configuration (+ max_speed), x, U above its diagonal, d, q_hat, INS1's last velocity,
 * pending static-state noise, residual and specific-force sums, last Jacobian, velocity,
 * attitude, latitude and height sums */
#define N_REALS (N_CFG_REALS + 1 + TA_NX + TA_NX * (TA_NX - 1) / 2 + TA_NX + 4 + 3 + (TA_NX - TA_NY) \
                 + 5 + 3 + 9 + 3 + 9 + 2)
/* u32 words: model, fuse_every, time tags (2 + 2 + 2), initialised, fusions since the noise
 * batch, gated runs (2), sum counts (3), counters, CRC */
#define N_U32 (1 + 1 + 2 + 2 + 2 + 1 + 1 + 2 + 3 + N_COUNTERS + 1)
#define HEADER 8

typedef struct {
    uint8_t *p;
    size_t n;
} writer;

typedef struct {
    const uint8_t *p;
    size_t n;
} reader;

static void put_u32(writer *w, uint32_t v)
{
    int i;
    for (i = 0; i < 4; ++i) {
        w->p[w->n++] = (uint8_t)(v >> (8 * i));
    }
}

static uint32_t get_u32(reader *r)
{
    uint32_t v = 0;
    int i;
    for (i = 0; i < 4; ++i) {
        v |= (uint32_t)r->p[r->n++] << (8 * i);
    }
    return v;
}

static void put_real(writer *w, ta_real v)
{
#if defined(TA_USE_FLOAT) && TA_USE_FLOAT
    uint32_t b;
    memcpy(&b, &v, sizeof b);
    put_u32(w, b);
#else
    uint64_t b;
    memcpy(&b, &v, sizeof b);
    put_u32(w, (uint32_t)b);
    put_u32(w, (uint32_t)(b >> 32));
#endif
}

static ta_real get_real(reader *r)
{
    ta_real v;
#if defined(TA_USE_FLOAT) && TA_USE_FLOAT
    const uint32_t b = get_u32(r);
#else
    uint64_t b = get_u32(r);
    b |= (uint64_t)get_u32(r) << 32;
#endif
    memcpy(&v, &b, sizeof v);
    return v;
}

/* The counters, in a fixed order shared by save and restore. */
static void counter_list(ta_counters *c, uint32_t *out[N_COUNTERS])
{
    out[0] = &c->epochs;
    out[1] = &c->used;
    out[2] = &c->rejected_input;
    out[3] = &c->rejected_time;
    out[4] = &c->gaps;
    out[5] = &c->gated;
    out[6] = &c->att_skipped;
    out[7] = &c->bounded;
    out[8] = &c->resets;
}

/* The configuration's reals, in a fixed order shared by save and restore. */
static int cfg_reals(ta_config *c, ta_real **out)
{
    ta_real *list[N_CFG_REALS] = {
        &c->rate_hz, &c->max_gap_s, &c->gyro_bias_dph[0], &c->gyro_bias_dph[1],
        &c->gyro_arw_dpsh[0], &c->gyro_arw_dpsh[1], &c->gyro_bias_rw_dph_sqrth,
        &c->accel_bias_ug[0], &c->accel_bias_ug[1], &c->accel_vrw_ugpshz[0],
        &c->accel_vrw_ugpshz[1], &c->accel_bias_rw_ug_sqrts, &c->vel_noise_mps,
        &c->att_noise_arcsec, &c->init_vel_sigma_mps, &c->init_att_sigma_arcsec,
        &c->init_mis_sigma_deg, &c->converged_sigma_arcsec, &c->gate_sigma, &c->reset_after_s};
    int i;
    for (i = 0; i < N_CFG_REALS; ++i) {
        out[i] = list[i];
    }
    return N_CFG_REALS;
}

size_t ta_blob_size(void)
{
    return HEADER + N_REALS * sizeof(ta_real) + 4 * N_U32;
}

uint32_t ta_crc32(const uint8_t *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    size_t i;
    int k;
    for (i = 0; i < n; ++i) {
        c ^= p[i];
        for (k = 0; k < 8; ++k) {
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
        }
    }
    return c ^ 0xFFFFFFFFu;
}

size_t ta_save(const ta_filter *f, uint8_t *buf, size_t cap)
{
    writer w;
    ta_config cfg;
    ta_real *cr[N_CFG_REALS];
    int i, j;
    ta_counters cnt;
    uint32_t *cl[N_COUNTERS];
    if (f == NULL || buf == NULL || cap < ta_blob_size()) {
        return 0;
    }
    w.p = buf;
    w.n = 0;
    buf[0] = 'T';
    buf[1] = 'A';
    buf[2] = 'F';
    buf[3] = 'S';
    buf[4] = (uint8_t)(TA_BLOB_VERSION & 0xFF);
    buf[5] = (uint8_t)(TA_BLOB_VERSION >> 8);
    buf[6] = (uint8_t)sizeof(ta_real);
    buf[7] = (uint8_t)TA_NX;
    w.n = HEADER;
    cfg = f->cfg;
    cfg_reals(&cfg, cr);
    for (i = 0; i < N_CFG_REALS; ++i) {
        put_real(&w, *cr[i]);
    }
    put_real(&w, cfg.max_speed_mps);
    put_u32(&w, (uint32_t)cfg.model);
    put_u32(&w, cfg.fuse_every);
    for (i = 0; i < TA_NX; ++i) {
        put_real(&w, f->x[i]);
    }
    for (i = 0; i < TA_NX; ++i) {
        for (j = i + 1; j < TA_NX; ++j) {
            put_real(&w, f->cov.ut[j][i]);
        }
    }
    for (i = 0; i < TA_NX; ++i) {
        put_real(&w, f->cov.d[i]);
    }
    for (i = 0; i < 4; ++i) {
        put_real(&w, f->q_hat[i]);
    }
    for (i = 0; i < 3; ++i) {
        put_real(&w, f->vel1_last[i]);
    }
    for (i = TA_NY; i < TA_NX; ++i) {
        put_real(&w, f->q_pending[i]);
    }
    for (i = 0; i < 5; ++i) {
        put_real(&w, f->acc_r[i]);
    }
    for (i = 0; i < 3; ++i) {
        put_real(&w, f->acc_f[i]);
        put_real(&w, f->acc_v[i]);
        for (j = 0; j < 3; ++j) {
            put_real(&w, f->jac[i][j]);
            put_real(&w, f->acc_c1[i][j]);
        }
    }
    put_real(&w, f->acc_lat);
    put_real(&w, f->acc_alt);
    put_u32(&w, (uint32_t)((uint64_t)f->t_last_us & 0xFFFFFFFFu));
    put_u32(&w, (uint32_t)((uint64_t)f->t_last_us >> 32));
    put_u32(&w, (uint32_t)((uint64_t)f->t_fused_us & 0xFFFFFFFFu));
    put_u32(&w, (uint32_t)((uint64_t)f->t_fused_us >> 32));
    put_u32(&w, (uint32_t)((uint64_t)f->acc_dt_us & 0xFFFFFFFFu));
    put_u32(&w, (uint32_t)((uint64_t)f->acc_dt_us >> 32));
    put_u32(&w, (uint32_t)(f->initialised != 0));
    put_u32(&w, f->since_noise);
    put_u32(&w, f->gated_run[0]);
    put_u32(&w, f->gated_run[1]);
    put_u32(&w, f->n_vel);
    put_u32(&w, f->n_att);
    put_u32(&w, f->n_f);
    cnt = f->count;
    counter_list(&cnt, cl);
    for (i = 0; i < N_COUNTERS; ++i) {
        put_u32(&w, *cl[i]);
    }
    put_u32(&w, ta_crc32(buf, w.n));
    return w.n;
}

ta_status ta_restore(ta_filter *f, const uint8_t *buf, size_t len)
{
    reader r;
    ta_filter tmp;
    ta_real *cr[N_CFG_REALS];
    uint32_t model, init, since, runs[2], nsum[3], counters[N_COUNTERS], lo, hi, flo, fhi;
    uint32_t *cl[N_COUNTERS];
    ta_real acc[5], accf[3], jac[9], accv[3], accc[9], alat, aalt;
    uint32_t dlo, dhi;
    ta_real x[TA_NX], uu[TA_NX * (TA_NX - 1) / 2], dd[TA_NX], q[4], vel[3], qp[TA_NX], qn = 0;
    const size_t size = ta_blob_size();
    int i, j, k;
    if (f == NULL || buf == NULL) {
        return TA_ERR_ARG;
    }
    if (len < HEADER || buf[0] != 'T' || buf[1] != 'A' || buf[2] != 'F' || buf[3] != 'S') {
        return len < HEADER ? TA_ERR_BLOB_SIZE : TA_ERR_BLOB_FORMAT;
    }
    if ((buf[4] | (buf[5] << 8)) != (int)TA_BLOB_VERSION || buf[6] != sizeof(ta_real) ||
        buf[7] != TA_NX) {
        return TA_ERR_BLOB_FORMAT;
    }
    if (len < size) {
        return TA_ERR_BLOB_SIZE;
    }
    r.p = buf;
    r.n = size - 4;
    if (get_u32(&r) != ta_crc32(buf, size - 4)) {
        return TA_ERR_BLOB_CRC;
    }
    memset(&tmp, 0, sizeof tmp);
    r.n = HEADER;
    cfg_reals(&tmp.cfg, cr);
    for (i = 0; i < N_CFG_REALS; ++i) {
        *cr[i] = get_real(&r);
    }
    tmp.cfg.max_speed_mps = get_real(&r);
    model = get_u32(&r);
    tmp.cfg.model = model == 1u ? TA_MODEL_PAPER : TA_MODEL_DCM;
    tmp.cfg.fuse_every = get_u32(&r);
    for (i = 0; i < TA_NX; ++i) {
        x[i] = get_real(&r);
    }
    for (i = 0; i < TA_NX * (TA_NX - 1) / 2; ++i) {
        uu[i] = get_real(&r);
    }
    for (i = 0; i < TA_NX; ++i) {
        dd[i] = get_real(&r);
    }
    for (i = 0; i < 4; ++i) {
        q[i] = get_real(&r);
    }
    for (i = 0; i < 3; ++i) {
        vel[i] = get_real(&r);
    }
    for (i = 0; i < TA_NX; ++i) {
        qp[i] = i < TA_NY ? 0 : get_real(&r);
    }
    for (i = 0; i < 5; ++i) {
        acc[i] = get_real(&r);
    }
    for (i = 0; i < 3; ++i) {
        accf[i] = get_real(&r);
        accv[i] = get_real(&r);
        for (j = 0; j < 3; ++j) {
            jac[3 * i + j] = get_real(&r);
            accc[3 * i + j] = get_real(&r);
        }
    }
    alat = get_real(&r);
    aalt = get_real(&r);
    lo = get_u32(&r);
    hi = get_u32(&r);
    flo = get_u32(&r);
    fhi = get_u32(&r);
    dlo = get_u32(&r);
    dhi = get_u32(&r);
    init = get_u32(&r);
    since = get_u32(&r);
    runs[0] = get_u32(&r);
    runs[1] = get_u32(&r);
    for (i = 0; i < 3; ++i) {
        nsum[i] = get_u32(&r);
    }
    for (i = 0; i < N_COUNTERS; ++i) {
        counters[i] = get_u32(&r);
    }
    /* content checks: a CRC-valid blob from a buggy writer is still not trusted */
    if (model > 1u || init > 1u || !ta_config_valid(&tmp.cfg)) {
        return TA_ERR_BLOB_FORMAT;
    }
    for (i = 0; i < TA_NX; ++i) {
        if (!ta_finite(x[i]) || !ta_finite(qp[i]) || qp[i] < 0) {
            return TA_ERR_BLOB_FORMAT;
        }
    }
    for (i = 0; i < 9; ++i) {
        if (!ta_finite(jac[i]) || !ta_finite(accc[i]) || (i < 5 && !ta_finite(acc[i])) ||
            (i < 3 && (!ta_finite(accf[i]) || !ta_finite(accv[i])))) {
            return TA_ERR_BLOB_FORMAT;
        }
    }
    if (!ta_finite(alat) || !ta_finite(aalt)) {
        return TA_ERR_BLOB_FORMAT;
    }
    if (nsum[0] > 16 || nsum[1] > 16 || nsum[2] > 16) {
        return TA_ERR_BLOB_FORMAT;
    }
    for (i = 0; i < 4; ++i) {
        if (!ta_finite(q[i])) {
            return TA_ERR_BLOB_FORMAT;
        }
        qn += q[i] * q[i];
    }
    if (ta_fabs(qn - 1) > TA_R(1e-4)) {
        return TA_ERR_BLOB_FORMAT;
    }
    ta_set_noise(&tmp);
    for (i = 0, k = 0; i < TA_NX; ++i) {
        if (!ta_finite(dd[i]) || !(dd[i] > 0) || !ta_finite(vel[i % 3])) {
            return TA_ERR_BLOB_FORMAT;
        }
        tmp.cov.d[i] = dd[i];
        for (j = i + 1; j < TA_NX; ++j, ++k) {
            if (!ta_finite(uu[k])) {
                return TA_ERR_BLOB_FORMAT;
            }
            tmp.cov.ut[j][i] = uu[k];
        }
    }
    memcpy(tmp.x, x, sizeof x);
    memcpy(tmp.q_hat, q, sizeof q);
    memcpy(tmp.vel1_last, vel, sizeof vel);
    memcpy(tmp.q_pending, qp, sizeof qp);
    tmp.since_noise = since;
    tmp.t_last_us = (int64_t)(((uint64_t)hi << 32) | lo);
    tmp.t_fused_us = (int64_t)(((uint64_t)fhi << 32) | flo);
    memcpy(tmp.acc_r, acc, sizeof acc);
    memcpy(tmp.acc_f, accf, sizeof accf);
    memcpy(tmp.acc_v, accv, sizeof accv);
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            tmp.jac[i][j] = jac[3 * i + j];
            tmp.acc_c1[i][j] = accc[3 * i + j];
        }
    }
    tmp.acc_lat = alat;
    tmp.acc_alt = aalt;
    tmp.acc_dt_us = (int64_t)(((uint64_t)dhi << 32) | dlo);
    tmp.n_vel = nsum[0];
    tmp.n_att = nsum[1];
    tmp.n_f = nsum[2];
    tmp.initialised = (int)init;
    counter_list(&tmp.count, cl);
    for (i = 0; i < N_COUNTERS; ++i) {
        *cl[i] = counters[i];
    }
    ta_refresh_derived(&tmp);
    tmp.gated_run[0] = runs[0];
    tmp.gated_run[1] = runs[1];
    *f = tmp;
    return TA_OK;
}
