/*
 * The transfer filter's calibration as a byte blob (transfer.h: ta_tx_save, ta_tx_restore):
 *
 *   "TATX" | u16 version | u8 sizeof(ta_real) | u8 TA_TX_NX | configuration | misalignment,
 *   time offset, lever arm, biases | D and U of the states from the biases on | counters |
 *   last fusion's tag | u32 crc32(all before)
 *
 * What is kept is what outlives a restart: the mounting (misalignment, lever arm), the time
 * offset, and with them their covariance, which is the trailing block of the factors (the
 * slave's attitude and velocity come first, so no later state's factor entries refer to them).
 * The slave's solution is not kept: it is stale after any pause, and it restarts from the next
 * INS1 record, as after an IMU gap. The biases' means are kept, their variances reopened to the
 * prior: a MEMS IMU's turn-on bias differs from one power-up to the next, and a daemon restart
 * cannot tell whether the IMU was power-cycled.
 */
#include <stddef.h>
#include <string.h>

#include "settings/settings.h"
#include "state/blob_io.h"
#include "math/numeric.h"
#include "transfer/transfer_internal.h"
#include "math/rotation.h"
#include "twinalign/transfer.h"

#define TX_BLOB_VERSION 4u
#define HEADER TA_BLOB_HEADER
#define FIRST TA_TX_BG                 /* the kept block of the factors: states FIRST .. NX-1 */
#define NX TA_TX_NX
#define N_CFG 34                       /* the configuration's reals (walk_config) */
#define N_REALS (N_CFG + 4 + 1 + 3 + 3 + 3 + (NX - FIRST) + (NX - FIRST) * (NX - FIRST - 1) / 2 + \
                 12 + 12 * TA_CHANGES_KEPT + 4 + 4 + 1)
#define N_WORDS (18 + 2 + 2 + 5 + 5 * TA_CHANGES_KEPT + 1 + 1) /* counters, tag, time shift,
                                                                   change watch, orientation */
#define D_MAX TA_R(1e6)                /* beyond every state's var_max (transfer.c) */
#define U_MAX TA_R(1e9)
#define TX_SHIFT_MAX_US INT64_C(2000000) /* beyond the coarse search and the prior's range */

/* every field of ta_tx_config but the last (orientation, an int) is a real and in walk_config's
 * list: a new field fails here */
typedef char ta_tx_config_fields_listed[offsetof(ta_tx_config, orientation) == N_CFG * sizeof(ta_real) &&
                                        sizeof(ta_tx_config) <= (N_CFG + 2) * sizeof(ta_real) ? 1 : -1];

#define CFG(field) offsetof(ta_tx_config, field)
static const size_t CFG_AT[N_CFG] = {
    CFG(imu_rate_hz), CFG(gyro_bias_dph), CFG(accel_bias_mg), CFG(master_gyro_bias_dph),
    CFG(master_accel_bias_ug), CFG(gyro_arw_dpsh), CFG(accel_vrw_ugpshz),
    CFG(gyro_bias_rw_dph_sqrth), CFG(accel_bias_rw_ug_sqrts), CFG(vel_noise_mps),
    CFG(att_noise_arcsec), CFG(init_att_sigma_deg), CFG(init_vel_sigma_mps),
    CFG(init_mis_sigma_deg), CFG(time_offset_ms), CFG(time_offset_sigma_ms), CFG(lever_m[0]),
    CFG(lever_m[1]), CFG(lever_m[2]), CFG(lever_sigma_m), CFG(converged_sigma_arcsec),
    CFG(converged_time_offset_ms), CFG(converged_lever_m), CFG(gate_sigma), CFG(max_gap_s),
    CFG(max_speed_mps), CFG(consistency_window_s),
    CFG(noise_learn_max), CFG(unaligned_after_s), CFG(master_heading_sigma_deg),
    CFG(master_heading_tau_s), CFG(mount_deg[0]), CFG(mount_deg[1]), CFG(mount_deg[2])};

static ta_real *cfg_field(ta_tx_config *c, int i)
{
    return (ta_real *)(void *)((char *)c + CFG_AT[i]);
}

static ta_real cfg_value(const ta_tx_config *c, int i)
{
    return *(const ta_real *)(const void *)((const char *)c + CFG_AT[i]);
}

static void walk_config(io_t *io, ta_tx_config *c)
{
    uint32_t orientation = (uint32_t)c->orientation;
    int i;
    for (i = 0; i < N_CFG; ++i) {
        ta_real *v = cfg_field(c, i);
        const ta_real x = ta_io_real(io, v, FINITE);
        if (io->mode == IO_CHECK) {
            *v = x;                /* checked whole afterwards (ta_tx_config_valid) */
        }
    }
    orientation = ta_io_u32(io, &orientation, TA_TX_ORIENT_NOMINAL);
    if (io->mode != IO_SAVE) {
        c->orientation = (int)orientation;
    }
}

/* |x| <= lim (and finite: the walk checked it) in check mode. */
static void io_bounded(io_t *io, ta_real *v, int n, ta_real lim)
{
    int i;
    for (i = 0; i < n; ++i) {
        const ta_real x = ta_io_real(io, &v[i], FINITE);
        if (io->mode == IO_CHECK && !(x <= lim && x >= -lim)) {
            io->bad = 1;
        }
    }
}

/* The learnt part of f; cfg is walked into *cfg (its own copy in check mode). */
static void walk(io_t *io, ta_tx *f, ta_tx_config *cfg)
{
    uint32_t *const w[18] = {&f->count.imu, &f->count.imu_used, &f->count.master,
                             &f->count.fused, &f->count.too_old, &f->count.overflow,
                             &f->count.rejected, &f->count.gaps, &f->count.gated,
                             &f->count.bounded, &f->count.restarts, &f->count.updates,
                             &f->count.inconsistent, &f->count.reopened, &f->count.realigned,
                             &f->count.mount_changes, &f->count.ins_jumps,
                             &f->count.reoriented};
    ta_real norm = 0;
    int64_t t_fused;
    int i, j;
    walk_config(io, cfg);
    for (i = 0; i < 4; ++i) {
        const ta_real q = ta_io_real(io, &f->q_mis[i], FINITE);
        norm += q * q;
    }
    if (io->mode == IO_CHECK && !(norm > TA_R(0.998) && norm < TA_R(1.002))) {
        io->bad = 1;
    }
    io_bounded(io, &f->dt, 1, TA_R(1));
    io_bounded(io, f->lever, 3, TA_R(100));
    io_bounded(io, f->bg, 3, TA_R(1));         /* rad/s: 57 deg/s */
    io_bounded(io, f->ba, 3, TA_R(10));        /* m/s^2: 1 g */
    for (i = FIRST; i < NX; ++i) {
        const ta_real d = ta_io_real(io, &f->cov.d[i], POSITIVE);
        if (io->mode == IO_CHECK && !(d <= D_MAX)) {
            io->bad = 1;
        }
    }
    for (i = FIRST; i < NX; ++i) {
        for (j = i + 1; j < NX; ++j) {
            io_bounded(io, &f->cov.ut[j][i], 1, U_MAX);
        }
    }
    for (i = 0; i < (int)(sizeof w / sizeof w[0]); ++i) {
        (void)ta_io_u32(io, w[i], 0xFFFFFFFFu);
    }
    t_fused = ta_io_i64(io, &f->t_fused_us);
    if (io->mode == IO_CHECK && (t_fused > TA_T_MAX_US || t_fused < -TA_T_MAX_US)) {
        io->bad = 1;
    }
    {   /* version 2: the time base (the shift the coarse search found, or the prior's) */
        const int64_t s = ta_io_i64(io, &f->shift_us);
        if (io->mode == IO_CHECK && (s > TX_SHIFT_MAX_US || s < -TX_SHIFT_MAX_US)) {
            io->bad = 1;
        }
    }
    /* version 3: a change being told apart, the changes found (change.c) */
    ta_io_watch(io, &f->chg, t_fused);
    /* version 4: the mounting a calibration starts from, the coarse stage's outcome (orient.c):
     * a slave found mounted sideways is not searched for again at every start */
    norm = 0;
    for (i = 0; i < 4; ++i) {
        const ta_real q = ta_io_real(io, &f->q_start[i], FINITE);
        norm += q * q;
    }
    for (i = 0; i < 4; ++i) {
        const ta_real q = ta_io_real(io, &f->orient.q[i], FINITE);
        norm += q * q;
    }
    if (io->mode == IO_CHECK && !(norm > TA_R(1.996) && norm < TA_R(2.004))) {
        io->bad = 1;
    }
    io_bounded(io, &f->orient.sigma, 1, TA_PI);
    {
        uint32_t st = (uint32_t)f->orient.state;
        st = ta_io_u32(io, &st, TA_TX_ORIENT_GIVEN);
        if (io->mode == IO_LOAD) {
            f->orient.state = (int)st;
        }
    }
}

size_t ta_tx_blob_size(void)
{
    return HEADER + N_REALS * sizeof(ta_real) + (size_t)4 * N_WORDS + 4;
}

size_t ta_tx_save(const ta_tx *f, uint8_t *buf, size_t cap)
{
    /* the walk takes a non-const filter for loading; in IO_SAVE it only reads it */
    ta_tx *src = (ta_tx *)(uintptr_t)f; /* NOLINT(performance-no-int-to-ptr) */
    io_t io;
    if (f == NULL || buf == NULL || cap < ta_tx_blob_size() || !ta_tx_finite(f)) {
        return 0; /* a broken state is never saved */
    }
    ta_blob_begin(&io, buf, "TATX", TX_BLOB_VERSION, NX);
    walk(&io, src, &src->cfg);
    return ta_blob_seal(&io);
}

int ta_tx_restore(ta_tx *f, const uint8_t *buf, size_t len)
{
    ta_tx_config cfg, ignored;
    io_t io;
    ta_status st;
    if (f == NULL || buf == NULL) {
        return TA_ERR_ARG;
    }
    if ((st = ta_blob_open(buf, len, "TATX", TX_BLOB_VERSION, NX, ta_tx_blob_size())) != TA_OK) {
        return st;
    }
    /* check every value; f is only read for addresses */
    memset(&io, 0, sizeof io);
    io.mode = IO_CHECK;
    io.in = buf;
    io.n = HEADER;
    memset(&cfg, 0, sizeof cfg);
    walk(&io, f, &cfg);
    if (io.bad || !ta_tx_config_valid(&cfg)) {
        return TA_ERR_BLOB_FORMAT;
    }
    /* load onto a started filter: the slave stopped, its rows opened at its next start */
    (void)ta_tx_init(f, &cfg);
    io.mode = IO_LOAD;
    io.n = HEADER;
    walk(&io, f, &ignored);
    ta_quat_normalise(f->q_mis);
    ta_tx_reopen_biases(f);
    f->resumed = 1;   /* the slave may have been refitted meanwhile: tested at its start */
    return TA_OK;
}

int ta_tx_config_equal(const ta_tx_config *a, const ta_tx_config *b)
{
    int i;
    if (a == NULL || b == NULL) {
        return 0;
    }
    for (i = 0; i < N_CFG; ++i) {
        if (!(cfg_value(a, i) == cfg_value(b, i))) {
            return 0;
        }
    }
    return a->orientation == b->orientation;
}
