/*
 * Persistence of the whole filter as a byte blob: little-endian, versioned, CRC-32 at the end.
 *
 *   "TAFS" | u16 version | u8 sizeof(ta_real) | u8 TA_NX | fields | u32 crc32(all before)
 *
 * One walk over the fields serves saving, checking and restoring, so the three cannot disagree
 * on the layout; fields are listed explicitly (no struct dump), so padding never leaks into the
 * format. Restoring checks the whole blob (CRC, then every value) before touching the filter,
 * without a second filter on the stack. Derived quantities (noise model, caches) are recomputed.
 */
#include <stdint.h>
#include <string.h>

#include "state/blob_io.h"
#include "filter/filter_internal.h"
#include "math/nis.h"
#include "settings/settings.h"
#include "twinalign/keys.h"

#define TA_BLOB_VERSION 7u
#define HEADER TA_BLOB_HEADER


/* The time line of a restored state: tags within range, the last fusion's mean time not after
 * the last epoch nor further back than a batch can reach (16 epochs of 60 s at most: 1000 s;
 * found by fuzz_restore: more had the next step propagate beyond any bound), the sum of epoch
 * times since it consistent with their count. */
static int time_line_valid(int64_t t_last, int64_t t_fused, int64_t acc_dt, uint32_t n_vel)
{
    if (t_last > TA_T_MAX_US || t_last < -TA_T_MAX_US || t_fused > TA_T_MAX_US ||
        t_fused < -TA_T_MAX_US || t_fused > t_last || t_last - t_fused > INT64_C(1000000000)) {
        return 0;
    }
    return acc_dt >= 0 && (n_vel == 0 ? acc_dt == 0 : acc_dt < (t_last - t_fused + 1) * (int64_t)n_vel);
}

/* The configuration's persisted keys, in their blob order (key_rows.h, column blob; only
 * filter keys have one): a real for each REAL value, a u32 for the others. Ranges are checked
 * later, on the whole configuration (ta_config_valid). */
static void walk_config(io_t *io, ta_config *cfg)
{
    const ta_key_num *keys = ta_filter_keys.row;
    const size_t n = ta_filter_keys.n;
    size_t i;
    unsigned pos;
    int ins;
    for (pos = 1; pos <= n; ++pos) {
        for (i = 0; i < n && keys[i].blob != pos; ++i) {
        }
        if (i == n) {
            continue; /* no key there (test_keys holds the places contiguous) */
        }
        for (ins = 0; ins <= (keys[i].per_ins ? 1 : 0); ++ins) {
            void *p = ta_key_num_field(&keys[i], cfg, ins);
            if (keys[i].kind == TA_KEY_REAL) {
                ta_real v = *(ta_real *)p;
                v = ta_io_real(io, &v, ANY);
                if (io->mode != IO_SAVE) {
                    *(ta_real *)p = v;
                }
            } else if (keys[i].kind == TA_KEY_ENUM) {
                uint32_t v = (uint32_t)*(int *)p;
                v = ta_io_u32(io, &v, keys[i].ihi);
                if (io->mode != IO_SAVE) {
                    *(int *)p = v <= keys[i].ihi ? (int)v : TA_MODEL_DCM;
                }
            } else {
                uint32_t v = *(uint32_t *)p;
                v = ta_io_u32(io, &v, keys[i].ihi);
                if (io->mode != IO_SAVE) {
                    *(uint32_t *)p = v;
                }
            }
        }
    }
}

/* Every persisted field, in blob order. cfg is f->cfg except when checking, where it is a
 * scratch copy (the configuration is validated as a whole after the walk). */
static void walk(io_t *io, ta_filter *f, ta_config *cfg)
{
    uint32_t init = (uint32_t)(f->initialised != 0), n_vel, n_att, n_f, ok, mok;
    int64_t t_last, t_fused, acc_dt, t_start, shift;
    uint32_t *counters[] = {&f->count.epochs, &f->count.used, &f->count.rejected_input,
                            &f->count.rejected_time, &f->count.gaps, &f->count.gated,
                            &f->count.att_skipped, &f->count.bounded, &f->count.resets,
                            &f->count.updates, &f->count.inconsistent,
                            &f->count.mount_changes, &f->count.ins_jumps};
    size_t i;
    int j, k;
    walk_config(io, cfg);
    for (j = 0; j < TA_NX; ++j) {
        const ta_real x = ta_io_real(io, &f->x[j], FINITE);
        if (io->mode == IO_CHECK && !(x * x <= 100 * ta_var_ceiling(j))) {
            io->bad = 1;     /* an error state ten ceiling sigmas out is no state */
        }
    }
    for (j = 0; j < TA_NX; ++j) {
        for (k = 0; k < j; ++k) {  /* column j of U: U_kj */
            const ta_real u = ta_io_real(io, &f->cov.ut[j][k], FINITE);
            if (io->mode == IO_CHECK && io->have_d) {
                io->p[k] += u * u * io->d[j];
            }
        }
    }
    for (j = 0; j < TA_NX; ++j) {
        const ta_real d = ta_io_real(io, &f->cov.d[j], POSITIVE);
        if (io->mode == IO_CHECK && !io->have_d) {
            io->d[j] = d;
        } else if (io->mode == IO_CHECK) {
            io->p[j] += d;   /* variances within 4x the ceiling (bounded every 64 epochs) */
            if (!ta_finite(io->p[j]) || !(io->p[j] <= 4 * ta_var_ceiling(j))) {
                io->bad = 1;
            }
        }
    }
    {
        ta_real qn = 0;                       /* a unit quaternion, or nothing to trust */
        for (j = 0; j < 4; ++j) {
            const ta_real q = ta_io_real(io, &f->q_hat[j], FINITE);
            qn += q * q;
        }
        if (io->mode == IO_CHECK && !(ta_fabs(qn - 1) <= TA_R(1e-4))) {
            io->bad = 1;
        }
    }
    ta_io_reals(io, f->vel1_last, 3, FINITE);
    ta_io_reals(io, f->f_last, 3, FINITE);
    ta_io_reals(io, &f->q_pending[TA_NY], TA_NX - TA_NY, NONNEG);
    ta_io_reals(io, f->acc_r, 5, FINITE);
    ta_io_reals(io, f->acc_f, 3, FINITE);
    ta_io_reals(io, f->acc_v, 3, FINITE);
    for (j = 0; j < 3; ++j) {
        ta_io_reals(io, f->acc_c1[j], 3, FINITE);
        ta_io_reals(io, f->jac[j], 3, FINITE);
    }
    ta_io_real(io, &f->acc_lat, FINITE);
    ta_io_real(io, &f->acc_alt, FINITE);
    ta_io_reals(io, f->acc_hv[0], 4, FINITE);
    ta_io_reals(io, f->acc_hv[1], 4, FINITE);
    ta_io_reals(io, f->acc_ha, 3, FINITE);
    for (j = 0; j < 3; ++j) {
        ta_io_reals(io, f->c1_prev[j], 3, FINITE);
    }
    ta_io_reals(io, f->v1_prev, 3, FINITE);
    ta_io_reals(io, f->w_mid, 3, FINITE);
    ta_io_reals(io, f->a_mid, 3, FINITE);
    t_last = ta_io_i64(io, &f->t_last_us);
    t_fused = ta_io_i64(io, &f->t_fused_us);
    acc_dt = ta_io_i64(io, &f->acc_dt_us);
    init = ta_io_u32(io, &init, 1);
    if (io->mode == IO_LOAD) {
        f->initialised = (int)init;
    }
    ta_io_u32(io, &f->since_noise, 0xFFFFFFFFu);
    ta_io_u32(io, &f->gated_run[0], 0xFFFFFFFFu);
    ta_io_u32(io, &f->gated_run[1], 0xFFFFFFFFu);
    {
        uint32_t fok = (uint32_t)(f->f_last_ok != 0);
        ok = (uint32_t)(f->prev_ok != 0);
        mok = (uint32_t)(f->mid_ok != 0);
        ok = ta_io_u32(io, &ok, 1);
        mok = ta_io_u32(io, &mok, 1);
        fok = ta_io_u32(io, &fok, 1);
        if (io->mode == IO_LOAD) {
            f->prev_ok = (int)ok;
            f->mid_ok = (int)mok;
            f->f_last_ok = (int)fok;
        }
    }
    t_start = ta_io_i64(io, &f->t_start_us);
    shift = ta_io_i64(io, &f->shift_us);
    n_vel = ta_io_u32(io, &f->n_vel, 16);
    n_att = ta_io_u32(io, &f->n_att, 16);
    n_f = ta_io_u32(io, &f->n_f, 16);
    /* a time line without a rate yet (no previous epoch, or only its first) has fused what it
     * summed: epochs summed without a rate would reach the fusion as the rate-less one, which
     * is fused alone (filter.c), or not at all */
    if (io->mode == IO_CHECK &&
        (!time_line_valid(t_last, t_fused, acc_dt, n_vel) || n_att > n_vel || n_f > n_vel ||
         ((!ok || !mok) && n_vel > 0) ||
         t_start > t_last || t_start < -TA_T_MAX_US || shift > TA_SHIFT_MAX_US ||
         shift < -TA_SHIFT_MAX_US)) {
        io->bad = 1;
    }
    for (i = 0; i < sizeof counters / sizeof counters[0]; ++i) {
        ta_io_u32(io, counters[i], 0xFFFFFFFFu);
    }
    /* version 5: the quantisation weights (quantisation.c) */
    ta_io_reals(io, f->acc_w, 5, NONNEG);
    for (j = 0; j < 2; ++j) {
        ta_io_reals(io, f->qz_prev[j], 5, FINITE);
        ta_io_reals(io, f->qz_nu[j], 5, FINITE);
        ta_io_reals(io, f->qz_var[j], 5, NONNEG);
        for (k = 0; k < 5; ++k) {
            size_t m;
            for (m = 0; m < TA_QZ_PERIODS; ++m) {   /* a change and its run in one word */
                uint32_t w = (uint32_t)(uint16_t)f->qz_hist[j][k][m] |
                             (uint32_t)f->qz_runs[j][k][m] << 16;
                w = ta_io_u32(io, &w, 0xFFFFFFFFu);
                if (io->mode == IO_LOAD) {
                    const uint16_t h = (uint16_t)(w & 0xFFFFu);
                    f->qz_hist[j][k][m] = (int16_t)(h >= 0x8000u ? (int32_t)h - 0x10000 : (int32_t)h);
                    f->qz_runs[j][k][m] = (uint16_t)(w >> 16);
                }
            }
        }
    }
    /* version 6: the consistency monitors (nis.c) */
    for (j = 0; j < 2; ++j) {
        ta_nis *m = &f->nis[j];
        const ta_real sum = ta_io_real(io, &m->sum, NONNEG);
        const uint32_t n = ta_io_u32(io, &m->n, 0xFFFFFFFFu);
        const uint32_t g = ta_io_u32(io, &m->gated, 0xFFFFFFFFu);
        const int64_t t0 = ta_io_i64(io, &m->t0_us);
        const ta_real mean = ta_io_real(io, &m->mean, NONNEG);
        const ta_real frac = ta_io_real(io, &m->gated_frac, NONNEG);
        ta_io_u32(io, &m->verdict, TA_NIS_OUT | TA_NIS_GATED);
        ta_io_real(io, &m->white, NONNEG);
        ta_io_u32(io, &m->white_n, TA_NIS_WHITE_N);
        ta_io_u32(io, &m->chain, 2);
        ta_io_reals(io, m->last, 3, FINITE);
        ta_io_reals(io, m->d1, 3, FINITE);
        if (io->mode == IO_CHECK &&
            (g > n || !(sum <= (ta_real)n * TA_NIS_CLIP) || !(mean <= TA_NIS_CLIP) || !(frac <= 1) ||
             (t0 != TA_NIS_NONE && (t0 > t_last || t0 < -TA_T_MAX_US)))) {
            io->bad = 1;
        }
    }
    /* version 7: the vertical velocity difference summed (filter.c, vertical_forcing), a change
     * being told apart, and the changes found (change.c) */
    ta_io_real(io, &f->acc_dvu, FINITE);
    ta_io_watch(io, &f->chg, t_last);
}

/* The walk's state fields, counted (tests hold the total equal to what ta_save writes); the
 * configuration's come from the key table. */
#define N_STATE_REALS (TA_NX + TA_NX * (TA_NX - 1) / 2 + TA_NX + 4 + 3 + 3 + (TA_NX - TA_NY) + \
                       5 + 3 + 3 + 9 + 9 + 2 + 8 + 3 + 5 + 30 + 9 + 3 + 6 + 2 * 10 + \
                       1 + 12 + 12 * TA_CHANGES_KEPT)
#define N_STATE_WORDS (5 * 2 + 9 + 9 + 1 + 10 * TA_QZ_PERIODS + 2 + 2 * (5 + 2) + 2 + \
                       2 + 2 + 1 + 5 * TA_CHANGES_KEPT)

size_t ta_blob_size(void)
{
    const ta_key_num *keys = ta_filter_keys.row;
    const size_t n = ta_filter_keys.n;
    size_t i, reals = N_STATE_REALS, words = N_STATE_WORDS;
    for (i = 0; i < n; ++i) {
        if (keys[i].blob != 0) {
            const size_t values = keys[i].per_ins ? 2u : 1u;
            if (keys[i].kind == TA_KEY_REAL) {
                reals += values;
            } else {
                words += values;
            }
        }
    }
    return HEADER + reals * sizeof(ta_real) + 4 * words + 4;
}

size_t ta_save(const ta_filter *f, uint8_t *buf, size_t cap)
{
    /* the walk takes a non-const filter for loading; in IO_SAVE it only reads it */
    ta_filter *src = (ta_filter *)(uintptr_t)f; /* NOLINT(performance-no-int-to-ptr) */
    io_t io;
    if (f == NULL || buf == NULL || cap < ta_blob_size() || !ta_filter_finite(f)) {
        return 0; /* a broken state is never saved */
    }
    ta_blob_begin(&io, buf, "TAFS", TA_BLOB_VERSION, TA_NX);
    walk(&io, src, &src->cfg);
    return ta_blob_seal(&io);
}

ta_status ta_restore(ta_filter *f, const uint8_t *buf, size_t len)
{
    ta_config cfg;
    io_t io;
    ta_status st;
    int i;
    if (f == NULL || buf == NULL) {
        return TA_ERR_ARG;
    }
    if ((st = ta_blob_open(buf, len, "TAFS", TA_BLOB_VERSION, TA_NX, ta_blob_size())) != TA_OK) {
        return st;
    }
    /* passes 1 and 2: check every value (the second with D known, for the variances); f is
     * only read for addresses */
    memset(&io, 0, sizeof io);
    io.mode = IO_CHECK;
    io.in = buf;
    for (i = 0; i < 2; ++i) {
        io.n = HEADER;
        cfg = f->cfg;
        walk(&io, f, &cfg);
        if (io.bad || !ta_config_valid(&cfg)) {
            return TA_ERR_BLOB_FORMAT;
        }
        io.have_d = 1;
    }
    /* pass 3: load */
    memset(f, 0, sizeof *f);
    io.mode = IO_LOAD;
    io.n = HEADER;
    walk(&io, f, &f->cfg);
    for (i = 0; i < TA_NX; ++i) {
        f->cov.ut[i][i] = 1;
    }
    ta_noise_model(f);
    ta_refresh_derived(f);
    return TA_OK;
}
