/*
 * The filter's contract: configuration checks, every bad-input case (rejected with its status,
 * state untouched, counted), gaps, the estimate, compensation, and the state blob.
 */
#include "test_util.h"

#include <math.h>
#include <string.h>

#include "filter/filter_internal.h"
#include "state/blob_io.h"
#include "math/rotation.h"
#include "twinalign/keys.h"
#include "twinalign/twinalign.h"

static const double DEG = 3.14159265358979323846 / 180.0;
static const double MIS[3] = {0.1 * 3.14159265358979323846 / 180.0, -0.05 * 3.14159265358979323846 / 180.0,
                              0.2 * 3.14159265358979323846 / 180.0};

/* A synthetic drive: 10 m/s, turning at 3 deg/s; INS2 = INS1 rotated by MIS, no errors. */
static void make_epoch(int k, ta_epoch *e)
{
    const double t = 0.005 * k, heading = fmod(0.3 + 3 * DEG * t, 2 * 3.14159265358979323846);
    ta_mat3 c1, c21, c2;
    ta_real psi, th, ga;
    memset(e, 0, sizeof *e);
    e->t_us = (int64_t)k * 5000;
    e->ins1.lat = TA_R(0.7);
    e->ins1.lon = TA_R(2.0);
    e->ins1.alt = 100;
    e->ins1.vel[0] = TA_R(10 * sin(heading));
    e->ins1.vel[1] = TA_R(10 * cos(heading));
    e->ins1.pitch = TA_R(0.02 * sin(0.1 * t));
    e->ins1.roll = TA_R(0.01);
    e->ins1.heading = TA_R(heading);
    e->ins2 = e->ins1;
    ta_euler_to_dcm(-e->ins1.heading, e->ins1.pitch, e->ins1.roll, &c1);
    ta_euler_to_dcm(TA_R(MIS[2]), TA_R(MIS[0]), TA_R(MIS[1]), &c21);
    ta_mat3_mul(&c1, &c21, &c2);
    ta_dcm_to_euler(&c2, &psi, &th, &ga);
    e->ins2.heading = psi > 0 ? 2 * TA_PI - psi : -psi;
    e->ins2.pitch = th;
    e->ins2.roll = ga;
}

static void run(ta_filter *f, int from, int to)
{
    ta_epoch e;
    int k;
    for (k = from; k < to; ++k) {
        make_epoch(k, &e);
        assert_true(ta_step(f, &e) >= 0);
    }
}

static void test_config(void **state)
{
    ta_config c;
    static ta_filter f;
    (void)state;
    ta_config_default(&c);
    assert_int_equal(ta_init(&f, &c), TA_OK);
    assert_int_equal(ta_init(NULL, &c), TA_ERR_ARG);
    assert_int_equal(ta_init(&f, NULL), TA_ERR_ARG);
    c.rate_hz = 0;
    assert_int_equal(ta_init(&f, &c), TA_ERR_ARG);
    ta_config_default(&c);
    c.vel_noise_mps = -1;
    assert_int_equal(ta_init(&f, &c), TA_ERR_ARG);
    ta_config_default(&c);
    c.att_noise_arcsec = TA_R(0.0) / TA_R(0.0) * 0;   /* NaN * 0 is NaN */
    c.att_noise_arcsec = c.att_noise_arcsec != c.att_noise_arcsec ? c.att_noise_arcsec : (ta_real)NAN;
    assert_int_equal(ta_init(&f, &c), TA_ERR_ARG);
    ta_config_default(&c);
    c.model = 7;
    assert_int_equal(ta_init(&f, &c), TA_ERR_ARG);
    ta_config_default(&c);
    c.max_gap_s = TA_R(0.001);   /* shorter than one nominal period */
    assert_int_equal(ta_init(&f, &c), TA_ERR_ARG);
}

static void test_estimate_before_first_epoch(void **state)
{
    ta_config c;
    static ta_filter f;
    ta_estimate e;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    ta_get_estimate(&f, &e);
    assert_int_equal(e.flags & TA_FLAG_INITIALISED, 0);
    assert_true(e.angle[0] == 0 && e.sigma[0] == 0);
}

/* Every bad input: its status, the filter bytes untouched but for the counters. */
static void test_bad_inputs(void **state)
{
    ta_config c;
    static ta_filter f, before;
    ta_epoch good, bad;
    int k;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    run(&f, 0, 400);
    make_epoch(400, &good);
    for (k = 0; k < 24; ++k) {
        ta_status want = TA_ERR_RANGE;
        bad = good;
        switch (k) {
        case 0: bad.ins1.lat = (ta_real)NAN; want = TA_ERR_NOT_FINITE; break;
        case 1: bad.ins2.vel[1] = (ta_real)INFINITY; want = TA_ERR_NOT_FINITE; break;
        case 2: bad.ins1.heading = -(ta_real)INFINITY; want = TA_ERR_NOT_FINITE; break;
        case 3: bad.ins2.roll = (ta_real)NAN; want = TA_ERR_NOT_FINITE; break;
        case 4: bad.ins1.alt = (ta_real)NAN; want = TA_ERR_NOT_FINITE; break;
        case 5: bad.ins2.lon = (ta_real)INFINITY; want = TA_ERR_NOT_FINITE; break;
        case 6: bad.ins1.lat = TA_R(1.6); break;
        case 7: bad.ins2.pitch = TA_R(-1.6); break;
        case 8: bad.ins1.roll = TA_R(3.2); break;
        case 9: bad.ins2.heading = TA_R(7.0); break;
        case 10: bad.ins1.vel[0] = TA_R(301); break;
        case 11: bad.ins2.vel[2] = TA_R(-400); break;
        case 12: bad.ins1.alt = TA_R(-2e4); break;
        case 13: bad.t_us = good.t_us - 5000; want = TA_ERR_TIME_ORDER; break;   /* = last */
        case 14: bad.t_us = good.t_us - 10000; want = TA_ERR_TIME_ORDER; break;  /* backwards */
        case 15: bad.t_us = good.t_us - 3000; want = TA_ERR_TIME_STEP; break;   /* 2 ms step */
        case 16: bad.has_specific_force = 1; bad.f_b1[1] = (ta_real)NAN; want = TA_ERR_NOT_FINITE; break;
        case 17: bad.has_specific_force = 1; bad.f_b1[2] = TA_R(5e3); break;
        case 18: bad.ins2.lat = TA_R(-1.58); break;
        case 19: bad.ins1.pitch = (ta_real)NAN; want = TA_ERR_NOT_FINITE; break;
        case 20: bad.ins2.alt = TA_R(2e5); break;
        case 21: bad.ins1.vel[1] = (ta_real)NAN; want = TA_ERR_NOT_FINITE; break;
        case 22: bad.ins2.heading = TA_R(-6.5); break;
        default: bad.ins2.roll = TA_R(-3.5); break;
        }
        before = f;
        assert_int_equal(ta_step(&f, &bad), want);
        assert_int_equal(f.count.epochs, before.count.epochs + 1);
        assert_int_equal(f.count.rejected_input, before.count.rejected_input + 1);
        f.count = before.count;
        assert_memory_equal(&f, &before, sizeof f);
    }
    assert_int_equal(ta_step(NULL, &good), TA_ERR_ARG);
    assert_int_equal(ta_step(&f, NULL), TA_ERR_ARG);
    /* and the good epoch still goes in afterwards */
    assert_int_equal(ta_step(&f, &good), TA_OK);
}

static void test_converges_on_turning_drive(void **state)
{
    static const uint32_t every[] = {1, 4, 16};
    ta_config c;
    static ta_filter f;
    ta_estimate e;
    size_t k;
    int i;
    (void)state;
    for (k = 0; k < sizeof every / sizeof every[0]; ++k) {
        ta_config_default(&c);
        c.fuse_every = every[k];
        assert_int_equal(ta_init(&f, &c), TA_OK);
        run(&f, 0, 40000);   /* 200 s, 600 deg of turn */
        ta_get_estimate(&f, &e);
        assert_true(e.flags & TA_FLAG_HEALTHY);
        for (i = 0; i < 3; ++i) {
            assert_close((double)e.angle[i] / 4.84813681109536e-6, MIS[i] / 4.84813681109536e-6, 0.3);
            assert_true(e.flags & (TA_FLAG_CONV_THETA << i));
        }
        assert_int_equal(e.count.used, 40000);
    }
    c.fuse_every = 0;
    assert_int_equal(ta_init(&f, &c), TA_ERR_ARG);
    c.fuse_every = 17;
    assert_int_equal(ta_init(&f, &c), TA_ERR_ARG);
}

static void test_gap_resumes(void **state)
{
    ta_config c;
    static ta_filter f;
    ta_epoch e;
    ta_estimate a, b;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    run(&f, 0, 2000);
    ta_get_estimate(&f, &a);
    make_epoch(3000, &e);      /* 5 s later */
    assert_int_equal(ta_step(&f, &e), TA_GAP);
    ta_get_estimate(&f, &b);
    assert_int_equal(b.count.gaps, 1);
    assert_true(b.flags & TA_FLAG_HEALTHY);
    /* the estimate holds across the gap (a fused epoch, not a jump) */
    assert_close((double)b.angle[2], (double)a.angle[2], 5 * 4.85e-6);
    run(&f, 3001, 6000);
    ta_get_estimate(&f, &b);
    assert_true(b.flags & TA_FLAG_HEALTHY);
    assert_close((double)b.angle[2] / 4.848e-6, MIS[2] / 4.848e-6, 2.0);
}

/* The innovation gate: a 0.5 m/s jump of INS2's velocity is refused (counted), the estimate
 * held; once it persists for reset_after_s the velocity states are re-opened and the filter
 * follows the new level instead of rejecting it for ever. */
static void test_gate_and_reset(void **state)
{
    ta_config c;
    static ta_filter f;
    ta_epoch e;
    ta_estimate a, b;
    int k;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    run(&f, 0, 4000);
    ta_get_estimate(&f, &a);
    assert_int_equal(a.count.gated, 0);
    for (k = 4000; k < 4100; ++k) { /* 0.5 s of the jump: gated, held */
        make_epoch(k, &e);
        e.ins2.vel[0] += TA_R(0.5);
        assert_int_equal(ta_step(&f, &e), TA_OK);
    }
    ta_get_estimate(&f, &b);
    assert_true(b.count.gated >= 100 / c.fuse_every); /* the east row, at every fusion */
    assert_int_equal(b.count.resets, a.count.resets);
    assert_close((double)b.angle[2], (double)a.angle[2], 0.5 * 4.85e-6);
    for (k = 4100; k < 5000; ++k) { /* it persists: the INS jumped, the states re-open */
        make_epoch(k, &e);
        e.ins2.vel[0] += TA_R(0.5);
        assert_int_equal(ta_step(&f, &e), TA_OK);
    }
    ta_get_estimate(&f, &b);
    assert_true(b.count.resets >= a.count.resets + 1);
    assert_true(b.flags & TA_FLAG_HEALTHY);
    assert_close((double)f.x[TA_X_VE], 0.5, 0.05);   /* the new offset is now a velocity error */
    /* and the estimate is as good as it says (15 s of a turn: sigma 14", the error 4") */
    assert_close((double)b.angle[2], MIS[2], (double)b.sigma[2]);
}

/* The drive of make_epoch for 60 s with INS2's attitude 30 arcsec and its velocity 2 cm/s
 * noisier (uniform, rms) than the configured 1 arcsec and 1 mm/s. */
static void noisy_drive(ta_filter *f, const ta_config *c, ta_estimate *out)
{
    ta_epoch e;
    uint32_t seed = 11;
    int k, i;
    assert_int_equal(ta_init(f, c), TA_OK);
    for (k = 0; k < 12000; ++k) {
        make_epoch(k, &e);
        e.ins2.roll += (ta_real)(ta_test_wobble(&seed) * 52 * 4.848e-6);
        e.ins2.pitch += (ta_real)(ta_test_wobble(&seed) * 52 * 4.848e-6);
        e.ins2.heading += (ta_real)(ta_test_wobble(&seed) * 52 * 4.848e-6);
        for (i = 0; i < 2; ++i) {
            e.ins2.vel[i] += (ta_real)(ta_test_wobble(&seed) * 0.035);
        }
        assert_true(ta_step(f, &e) >= 0);
    }
    ta_get_estimate(f, out);
}

/* The consistency monitor and the noise learnt. On the drive as configured the windows pass
 * and nothing is learnt (the noise stays at the configured values). Noisier than configured,
 * the white noise is learnt (within 10 % of what was added) and the estimate is honest: within
 * 3 sigma, consistent. With learning off (noise_learn_max 1) the same data read inconsistent
 * and nothing converged; before the monitor they read converged, dpsi far off. */
static void test_consistency_monitor(void **state)
{
    ta_config c;
    static ta_filter f;
    ta_estimate a;
    int i;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    run(&f, 0, 12000);   /* 60 s */
    ta_get_estimate(&f, &a);
    assert_int_equal(a.flags & (TA_FLAG_INCONSISTENT | TA_FLAG_GATED), 0);
    assert_true(a.nis[0] > 0 && (double)a.nis[0] < 1.5 && a.nis[1] > 0 && (double)a.nis[1] < 1.5);
    assert_int_equal(a.count.inconsistent, 0);
    assert_true(a.count.updates > 0 && a.count.gated == 0);
    assert_close((double)a.noise[0], 1e-3, 1e-9);
    assert_close((double)a.noise[1], 4.84813681e-6, 1e-12);
    noisy_drive(&f, &c, &a);
    assert_true(a.flags & TA_FLAG_HEALTHY);
    assert_int_equal(a.flags & TA_FLAG_INCONSISTENT, 0);
    assert_close((double)a.noise[0], 0.0202, 0.002);
    assert_close((double)a.noise[1] / 4.848e-6, 30.0, 3.0);
    for (i = 0; i < 3; ++i) {
        assert_true(fabs((double)a.angle[i] - MIS[i]) <= 3 * (double)a.sigma[i]);
    }
    c.att_lsb_arcsec[1] = TA_R(0.5);  /* rounded attitudes keep their weights, learn nothing */
    noisy_drive(&f, &c, &a);
    assert_close((double)a.noise[1], 4.84813681e-6, 1e-12);
    assert_close((double)a.noise[0], 0.0202, 0.002);
    c.att_lsb_arcsec[1] = 0;
    c.noise_learn_max = 1;
    noisy_drive(&f, &c, &a);
    assert_true(a.flags & TA_FLAG_HEALTHY);
    assert_true(a.flags & TA_FLAG_INCONSISTENT);
    assert_int_equal(a.flags & (TA_FLAG_CONV_THETA | TA_FLAG_CONV_GAMMA | TA_FLAG_CONV_PSI |
                                TA_FLAG_CONV_TIME | TA_FLAG_CONV_LEVER), 0);
    assert_true((double)a.nis[0] > 1.5 || (double)a.nis[1] > 1.5);
    assert_true(a.count.inconsistent >= 3 && a.count.gated > 0);
    assert_close((double)a.noise[1], 4.84813681e-6, 1e-12);
}

/* A resumed calibration on a new time line (an earlier one): it carries on, converged. */
static void test_rebase_new_time_line(void **state)
{
    ta_config c;
    static ta_filter f;
    ta_epoch e;
    ta_estimate a, b;
    int k;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    assert_int_equal(ta_rebase(&f), TA_OK); /* before the first epoch: nothing to do */
    assert_int_equal(f.rebase, 0);
    run(&f, 20000, 30000);
    ta_get_estimate(&f, &a);
    make_epoch(100, &e); /* the INS clock started again */
    assert_int_equal(ta_step(&f, &e), TA_ERR_TIME_ORDER);
    assert_int_equal(ta_rebase(&f), TA_OK);
    assert_int_equal(ta_step(&f, &e), TA_GAP);
    ta_get_estimate(&f, &b);
    assert_close((double)b.angle[2], (double)a.angle[2], 5 * 4.85e-6);
    assert_int_equal(b.count.resets, a.count.resets + 1);
    for (k = 101; k < 4000; ++k) {
        make_epoch(k, &e);
        assert_int_equal(ta_step(&f, &e), TA_OK);
    }
    ta_get_estimate(&f, &b);
    assert_true(b.flags & TA_FLAG_HEALTHY);
    assert_close((double)b.angle[2] / 4.848e-6, MIS[2] / 4.848e-6, 2.0);
    assert_int_equal(ta_rebase(NULL), TA_ERR_ARG);
}

static void test_compensate(void **state)
{
    ta_config c;
    static ta_filter f;
    ta_epoch e;
    ta_real roll, pitch, heading;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    run(&f, 0, 20000);
    make_epoch(20000, &e);
    assert_int_equal(ta_compensate(&f, &e.ins2, &roll, &pitch, &heading), TA_OK);
    /* INS2 compensated into b1 is INS1, to the estimate's accuracy (arcsec) */
    assert_close((double)pitch, (double)e.ins1.pitch, 3e-5);
    assert_close((double)roll, (double)e.ins1.roll, 3e-5);
    assert_close((double)ta_wrap_pi(heading - e.ins1.heading), 0.0, 3e-5);
    assert_int_equal(ta_compensate(NULL, &e.ins2, &roll, &pitch, &heading), TA_ERR_ARG);
}

static void test_blob_round_trip(void **state)
{
    ta_config c;
    static ta_filter f, g;
    static uint8_t blob[8192];
    ta_estimate ef, eg;
    size_t n;
    (void)state;
    ta_config_default(&c);
    c.model = TA_MODEL_PAPER;
    ta_init(&f, &c);
    run(&f, 0, 3000);
    n = ta_save(&f, blob, sizeof blob);
    assert_int_equal(n, ta_blob_size());
    assert_true(n < sizeof blob);
    assert_int_equal(ta_save(&f, blob, n - 1), 0);
    assert_int_equal(ta_save(&f, NULL, n), 0);
    ta_config_default(&c);
    ta_init(&g, &c);
    assert_int_equal(ta_restore(&g, blob, n), TA_OK);
    assert_int_equal(g.cfg.model, TA_MODEL_PAPER);
    /* continuing both gives the same bits */
    run(&f, 3000, 5000);
    run(&g, 3000, 5000);
    ta_get_estimate(&f, &ef);
    ta_get_estimate(&g, &eg);
    assert_memory_equal(&ef, &eg, sizeof ef);
    assert_memory_equal(&f, &g, sizeof f);
}

/* Bytes of the configuration in the blob: a real per REAL value, a word per other value. */
static size_t config_bytes(void)
{
    size_t n, i, b = 0;
    const ta_key *k = ta_keys(&n);
    for (i = 0; i < n; ++i) {
        if (k[i].blob != 0) {
            b += (k[i].per_ins ? 2u : 1u) * (k[i].kind == TA_KEY_REAL ? sizeof(ta_real) : 4u);
        }
    }
    return b;
}

/* Offsets into the blob (the walk's order, blob.c): x after the configuration, then U, D, ...;
 * the three time fields after the state's 199 reals. */
#define OFF_X (8 + config_bytes())
#define OFF_D (OFF_X + (TA_NX + TA_NX * (TA_NX - 1) / 2) * sizeof(ta_real))
/* x, U, D, q_hat, vel1_last, f_last, q_pending, the sums (31 reals), the rates (29) */
#define OFF_T_LAST (OFF_X + (2 * TA_NX + TA_NX * (TA_NX - 1) / 2 + 4 + 3 + 3 + (TA_NX - TA_NY) + 31 + 29) * sizeof(ta_real))

static void put_crc(uint8_t *b, size_t n)
{
    const uint32_t crc = ta_crc32(b, n - 4);
    b[n - 4] = (uint8_t)crc;
    b[n - 3] = (uint8_t)(crc >> 8);
    b[n - 2] = (uint8_t)(crc >> 16);
    b[n - 1] = (uint8_t)(crc >> 24);
}

static void put_i64(uint8_t *b, int64_t v)
{
    int i;
    for (i = 0; i < 8; ++i) {
        b[i] = (uint8_t)((uint64_t)v >> (8 * i));
    }
}

/* CRC-valid blobs whose content would harm the next step (shared/fuzz-findings): refused,
 * the filter untouched. */
static void test_blob_rejects_harmful_content(void **state)
{
    ta_config c;
    static ta_filter f, g, keep;
    static uint8_t blob[8192], bad[8192];
    size_t n;
    ta_real v;
    ta_epoch e;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    run(&f, 0, 501);
    n = ta_save(&f, blob, sizeof blob);
    assert_int_equal(n, ta_blob_size());
    memcpy(bad, blob, n);                           /* the offsets are right: unchanged is fine */
    assert_int_equal(ta_restore(&g, bad, n), TA_OK);
    ta_init(&g, &c);
    keep = g;
    memcpy(bad, blob, n);                           /* t_fused -4.7e18, t_last 4.5e18 */
    put_i64(bad + OFF_T_LAST, INT64_C(4500000000000000000));
    put_i64(bad + OFF_T_LAST + 8, INT64_C(-4700000000000000000));
    put_crc(bad, n);
    assert_int_equal(ta_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    memcpy(bad, blob, n);                           /* the last fusion 2000 s back (fuzz_restore) */
    put_i64(bad + OFF_T_LAST + 8, f.t_last_us - INT64_C(2000000000));
    put_crc(bad, n);
    assert_int_equal(ta_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    memcpy(bad, blob, n);                           /* the last fusion after the last epoch */
    put_i64(bad + OFF_T_LAST + 8, f.t_last_us + 1000);
    put_crc(bad, n);
    assert_int_equal(ta_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    memcpy(bad, blob, n);                           /* a variance of 1e30: no covariance */
    v = TA_R(1e30);
    memcpy(bad + OFF_D + 3 * sizeof v, &v, sizeof v);
    put_crc(bad, n);
    assert_int_equal(ta_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    memcpy(bad, blob, n);                           /* U entries that make P_00 huge */
    v = TA_R(1e15);
    memcpy(bad + OFF_X + 16 * sizeof v, &v, sizeof v); /* ut[1][0] = U_01 */
    put_crc(bad, n);
    assert_int_equal(ta_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    memcpy(bad, blob, n);                           /* a platform angle of 1e3 rad */
    v = TA_R(1e3);
    memcpy(bad + OFF_X + TA_X_PHI_E * sizeof v, &v, sizeof v);
    put_crc(bad, n);
    assert_int_equal(ta_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    assert_memory_equal(&g, &keep, sizeof g);
    /* a NaN state is never saved */
    g = f;
    g.x[TA_X_MU_PSI] = (ta_real)NAN;
    assert_int_equal(ta_save(&g, bad, sizeof bad), 0);
    /* and the restored good one steps on */
    assert_int_equal(ta_restore(&g, blob, n), TA_OK);
    make_epoch(501, &e);
    assert_int_equal(ta_step(&g, &e), TA_OK);
}

/* Time tags: beyond TA_T_MAX_US refused before any arithmetic; a jump far back is a time-order
 * error, not an overflowed "gap". */
static void test_time_limits(void **state)
{
    ta_config c;
    static ta_filter f, keep;
    ta_epoch e;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    make_epoch(0, &e);
    e.t_us = INT64_C(4000000000000000000);           /* 4e18 us: beyond the range */
    assert_int_equal(ta_step(&f, &e), TA_ERR_RANGE);
    e.t_us = TA_T_MAX_US;
    assert_int_equal(ta_step(&f, &e), TA_OK);
    keep = f;
    e.t_us = -TA_T_MAX_US;                           /* the largest step back there is */
    assert_int_equal(ta_step(&f, &e), TA_ERR_TIME_ORDER);
    e.t_us = INT64_C(-6000000000000000000);
    assert_int_equal(ta_step(&f, &e), TA_ERR_RANGE);
    keep.count = f.count;
    assert_memory_equal(&f, &keep, sizeof f);        /* refused: nothing but the counters moved */
}

/* A jump forward by 3e6 s (two sessions concatenated): the estimate is kept, the INS error
 * states re-opened; nothing becomes NaN, and the calibration carries on. */
static void test_long_gap_keeps_the_estimate(void **state)
{
    ta_config c;
    static ta_filter f;
    ta_epoch e;
    ta_estimate a, b;
    int k;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    run(&f, 0, 6000);
    ta_get_estimate(&f, &a);
    for (k = 6000; k < 10000; ++k) {
        make_epoch(k, &e);
        e.t_us += INT64_C(3000000000000);            /* + 3e6 s */
        assert_true(ta_step(&f, &e) >= 0);
        if (k == 6000) {
            ta_get_estimate(&f, &b);
            assert_int_equal(b.count.gaps, a.count.gaps + 1);
            assert_true(b.flags & TA_FLAG_HEALTHY);
            assert_close((double)b.angle[2], (double)a.angle[2], 0.5 * 4.85e-6);
        }
    }
    ta_get_estimate(&f, &b);
    assert_true(b.flags & TA_FLAG_HEALTHY);
    assert_true(ta_finite(b.sigma[2]) && b.sigma[2] > 0);
    assert_close((double)b.angle[2] / 4.848e-6, MIS[2] / 4.848e-6, 2.0);
    assert_true(b.count.resets >= a.count.resets + 1);
    /* gaps within TA_GAP_PROPAGATE_MAX_S are propagated: 5 min later, still healthy */
    make_epoch(10000, &e);
    e.t_us += INT64_C(3000000000000) + INT64_C(300000000);
    assert_int_equal(ta_step(&f, &e), TA_GAP);
    ta_get_estimate(&f, &b);
    assert_true(b.flags & TA_FLAG_HEALTHY);
}

/* fuzz_step's finding: a gap of 586 s after 11 epochs of a 14-epoch batch used to average the
 * gap epoch with those 11, putting the fusion 537 s before it; a second gap then had more than
 * 600 s to propagate (TA_ASSERT in the host build). The epochs before a gap are fused first. */
static void test_gap_after_a_partial_batch(void **state)
{
    ta_config c;
    static ta_filter f;
    ta_epoch e;
    ta_estimate a;
    int k;
    (void)state;
    ta_config_default(&c);
    c.fuse_every = 14;
    ta_init(&f, &c);
    for (k = 0; k < 4000; ++k) {
        make_epoch(k, &e);
        if (k >= 1000) {
            e.t_us += INT64_C(586158984);            /* + 586 s */
        }
        if (k >= 2000) {
            e.t_us += INT64_C(590000000);            /* and again */
        }
        assert_true(ta_step(&f, &e) >= 0);
        if (k == 1000) {
            assert_int_equal(f.t_fused_us, e.t_us);   /* fused at the gap epoch itself */
        }
    }
    ta_get_estimate(&f, &a);
    assert_int_equal(a.count.gaps, 2);
    assert_true(a.flags & TA_FLAG_HEALTHY);
    assert_close((double)a.angle[2] / 4.848e-6, MIS[2] / 4.848e-6, 2.0);
}

/* The last line of defence: a state that went NaN never reads as an estimate, and the next
 * fusion restarts the calibration. */
static void test_nan_state_never_an_estimate(void **state)
{
    ta_config c;
    static ta_filter f;
    ta_epoch e;
    ta_estimate a;
    int k;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    run(&f, 0, 1000);
    f.cov.d[TA_X_MU_PSI] = (ta_real)NAN;            /* whatever the cause */
    ta_get_estimate(&f, &a);
    assert_true(ta_finite(a.angle[2]) && ta_finite(a.sigma[2]));
    assert_false(a.flags & (TA_FLAG_HEALTHY | TA_FLAG_CONV_THETA | TA_FLAG_CONV_GAMMA |
                            TA_FLAG_CONV_PSI));
    for (k = 1000; k < 1010; ++k) {
        make_epoch(k, &e);
        assert_true(ta_step(&f, &e) >= 0);
    }
    ta_get_estimate(&f, &a);
    assert_true(a.flags & TA_FLAG_HEALTHY);          /* restarted, finite */
    assert_true(a.count.resets >= 1);
}

static void test_blob_rejects_damage(void **state)
{
    ta_config c;
    static ta_filter f, g, keep;
    static uint8_t blob[8192], bad[8192];
    size_t n, i;
    (void)state;
    ta_config_default(&c);
    ta_init(&f, &c);
    run(&f, 0, 500);
    n = ta_save(&f, blob, sizeof blob);
    ta_init(&g, &c);
    run(&g, 0, 10);
    keep = g;
    assert_int_equal(ta_restore(&g, blob, n - 1), TA_ERR_BLOB_SIZE);
    assert_int_equal(ta_restore(&g, blob, 3), TA_ERR_BLOB_SIZE);
    assert_int_equal(ta_restore(NULL, blob, n), TA_ERR_ARG);
    for (i = 0; i < n; i += 37) {          /* any flipped bit: caught, g untouched */
        memcpy(bad, blob, n);
        bad[i] ^= 0x10;
        assert_true(ta_restore(&g, bad, n) < 0);
    }
    memcpy(bad, blob, n);
    bad[6] = (uint8_t)(sizeof(ta_real) == 4 ? 8 : 4);   /* the other scalar type */
    assert_int_equal(ta_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    memcpy(bad, blob, n);
    bad[0] = 'X';
    assert_int_equal(ta_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    memcpy(bad, blob, n);
    bad[4] = 99;                                        /* another version */
    assert_int_equal(ta_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    /* CRC-valid but invalid content (a buggy writer): a NaN variance */
    memcpy(bad, blob, n);
    {
        size_t off = OFF_X;                          /* x[0], after the configuration */
        const ta_real nan = (ta_real)NAN;
        uint32_t crc;
        memcpy(&bad[off], &nan, sizeof nan);
        crc = ta_crc32(bad, n - 4);
        bad[n - 4] = (uint8_t)crc;
        bad[n - 3] = (uint8_t)(crc >> 8);
        bad[n - 2] = (uint8_t)(crc >> 16);
        bad[n - 1] = (uint8_t)(crc >> 24);
        assert_int_equal(ta_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    }
    assert_memory_equal(&g, &keep, sizeof g);
    /* the CRC is zlib's */
    assert_int_equal(ta_crc32((const uint8_t *)"123456789", 9), 0xCBF43926u);
}

/* A manoeuvring drive (heading, pitch, roll and speed all changing) at continuous time t [s]:
 * INS1's sample, its C_b1^n, and its body rate w_nb^n (central difference of C). */
static void manoeuvre(double t, ta_ins_sample *s, ta_mat3 *c, double w[3])
{
    const double hd = 0.3 + 3 * DEG * t + 20 * DEG * sin(0.05 * t), sp = 10 + 2 * sin(0.03 * t);
    ta_mat3 a, b;
    double d[3][3];
    int i, k;
    memset(s, 0, sizeof *s);
    s->lat = TA_R(0.7);
    s->lon = TA_R(2.0);
    s->alt = 100;
    s->vel[0] = TA_R(sp * sin(hd));
    s->vel[1] = TA_R(sp * cos(hd));
    s->pitch = TA_R(0.03 * sin(0.1 * t));
    s->roll = TA_R(0.01 + 0.03 * sin(0.07 * t));
    s->heading = TA_R(fmod(hd, 2 * 3.14159265358979323846));
    ta_euler_to_dcm(-(ta_real)hd, s->pitch, s->roll, c);
    ta_euler_to_dcm(-(ta_real)(hd + (3 * DEG + DEG * cos(0.05 * t)) * 1e-4),
                    TA_R(0.03 * sin(0.1 * (t + 1e-4))), TA_R(0.01 + 0.03 * sin(0.07 * (t + 1e-4))), &a);
    ta_euler_to_dcm(-(ta_real)(hd - (3 * DEG + DEG * cos(0.05 * t)) * 1e-4),
                    TA_R(0.03 * sin(0.1 * (t - 1e-4))), TA_R(0.01 + 0.03 * sin(0.07 * (t - 1e-4))), &b);
    for (i = 0; i < 3; ++i) {
        for (k = 0; k < 3; ++k) {   /* dC/dt C^T = [w x] */
            d[i][k] = ((double)(a.m[i][0] - b.m[i][0]) * (double)c->m[k][0] +
                       (double)(a.m[i][1] - b.m[i][1]) * (double)c->m[k][1] +
                       (double)(a.m[i][2] - b.m[i][2]) * (double)c->m[k][2]) / 2e-4;
        }
    }
    w[0] = 0.5 * (d[2][1] - d[1][2]);
    w[1] = 0.5 * (d[0][2] - d[2][0]);
    w[2] = 0.5 * (d[1][0] - d[0][1]);
}

/* Epoch k of the manoeuvring drive with INS2 lev metres away (in b1) and its records dt_s old:
 * its record tagged t is the vehicle at t - dt_s, seen from INS2's point. */
static void installed_epoch(int k, double dt_s, const double lev[3], ta_epoch *e)
{
    ta_mat3 c1, c21, c2;
    double w[3], u[3];
    ta_ins_sample s2;
    ta_real psi, th, ga;
    int i;
    memset(e, 0, sizeof *e);
    e->t_us = (int64_t)k * 5000;
    manoeuvre(0.005 * k, &e->ins1, &c1, w);
    manoeuvre(0.005 * k - dt_s, &s2, &c1, w);
    for (i = 0; i < 3; ++i) {
        u[i] = (double)c1.m[i][0] * lev[0] + (double)c1.m[i][1] * lev[1] + (double)c1.m[i][2] * lev[2];
    }
    s2.vel[0] += TA_R(w[1] * u[2] - w[2] * u[1]);
    s2.vel[1] += TA_R(w[2] * u[0] - w[0] * u[2]);
    s2.vel[2] += TA_R(w[0] * u[1] - w[1] * u[0]);
    ta_euler_to_dcm(TA_R(MIS[2]), TA_R(MIS[0]), TA_R(MIS[1]), &c21);
    ta_mat3_mul(&c1, &c21, &c2);
    ta_dcm_to_euler(&c2, &psi, &th, &ga);
    s2.heading = psi > 0 ? 2 * TA_PI - psi : -psi;
    s2.pitch = th;
    s2.roll = ga;
    e->ins2 = s2;
}

/* A known time offset and lever arm (8 ms, 1.7 m) are compensated: the estimate is as good as
 * without them; held at zero instead (the paper's filter) the same data give a worse one. The
 * estimation of both is measured on simulated drives (tests/python/test_timing.py). */
static void test_time_offset_and_lever_arm(void **state)
{
    static const double lev[3] = {0.8, 1.5, 0.3};
    static ta_filter f;
    ta_config c;
    ta_epoch e;
    ta_estimate est;
    double known_err = 0, ignored_err = 0;
    int k, i;
    (void)state;
    ta_config_default(&c);
    c.time_offset_ms = 8;
    c.time_offset_sigma_ms = 0;
    c.lever_m[0] = TA_R(lev[0]);
    c.lever_m[1] = TA_R(lev[1]);
    c.lever_m[2] = TA_R(lev[2]);
    c.lever_sigma_m = 0;
    assert_int_equal(ta_init(&f, &c), TA_OK);
    for (k = 0; k < 40000; ++k) {              /* 200 s */
        installed_epoch(k, 0.008, lev, &e);
        assert_true(ta_step(&f, &e) >= 0);
    }
    ta_get_estimate(&f, &est);
    assert_true(est.flags & TA_FLAG_HEALTHY);
    assert_true(est.sigma_time_offset == 0 && est.sigma_lever[0] == 0);
    /* Found by the consistency monitor, not yet resolved: in float, the lever arm's velocity
     * (w x r, w from consecutive float attitudes) carries rounding beyond the 1 mm/s velocity
     * noise on this 1.7 m lever arm (velocity NIS about 7, 9 % of those updates gated), so the
     * float build says inconsistent and claims no convergence; the estimate itself is good */
    if (sizeof(ta_real) == 8) {
        assert_true((est.flags & (TA_FLAG_CONV_TIME | TA_FLAG_CONV_LEVER)) == (TA_FLAG_CONV_TIME | TA_FLAG_CONV_LEVER));
        assert_int_equal(est.flags & TA_FLAG_INCONSISTENT, 0);
    } else if (!(est.flags & TA_FLAG_INCONSISTENT)) {
        assert_true((est.flags & (TA_FLAG_CONV_TIME | TA_FLAG_CONV_LEVER)) == (TA_FLAG_CONV_TIME | TA_FLAG_CONV_LEVER));
    } else {
        assert_int_equal(est.flags & (TA_FLAG_CONV_TIME | TA_FLAG_CONV_LEVER), 0);
    }
    assert_close((double)est.time_offset, 0.008, 1e-9);
    for (i = 0; i < 3; ++i) {
        assert_close((double)est.lever[i], lev[i], 1e-6);
        /* float: the 8 ms compensated by the rates, 1e-7 relative, on a 1.7 m lever arm */
        assert_close((double)est.angle[i], MIS[i], (sizeof(ta_real) == 4 ? 1.5 : 0.5) * 4.848e-6);
        known_err += fabs((double)est.angle[i] - MIS[i]);
    }
    c.time_offset_ms = 0;                     /* ignored: held at 0 */
    c.lever_m[0] = c.lever_m[1] = c.lever_m[2] = 0;
    assert_int_equal(ta_init(&f, &c), TA_OK);
    for (k = 0; k < 40000; ++k) {
        installed_epoch(k, 0.008, lev, &e);
        assert_true(ta_step(&f, &e) >= 0);
    }
    ta_get_estimate(&f, &est);
    for (i = 0; i < 3; ++i) {
        ignored_err += fabs((double)est.angle[i] - MIS[i]);
    }
    print_message("sum of |errors|: compensated %.3f, ignored %.3f arcsec; gated %u\n",
                  known_err / 4.848e-6, ignored_err / 4.848e-6, (unsigned)est.count.gated);
    assert_true(ignored_err > 5 * known_err || est.count.gated > 100);
}

/* A calibration that starts (or resumes after a gap) in a turn: the first epoch of a time line
 * has no rate yet, and fused as if it had none it pinned dpsi - phi_U without the w dt that
 * the data hold, so the filter was sure of a wrong offset (0.73 +- 0.07 ms at 20 s against
 * 8 ms; at 60 s dpsi 64 arcsec off, "converged"). Now the offset is found, within its sigma. */
static void test_time_offset_found_starting_in_a_turn(void **state)
{
    static const double lev[3] = {0, 0, 0};
    static ta_filter f;
    ta_config c;
    ta_epoch e;
    ta_estimate est;
    int k, i, resumed = 0;
    (void)state;
    ta_config_default(&c);
    c.lever_sigma_m = 0;
    assert_int_equal(ta_init(&f, &c), TA_OK);
    for (k = 0; k < 40000; ++k) {               /* 200 s, a 1 s gap at 100 s, in the turn */
        if (k >= 20000 && k < 20200) {
            continue;
        }
        installed_epoch(k, 0.008, lev, &e);
        resumed += ta_step(&f, &e) == TA_GAP;
        if (k == 3999 || k == 39999) {
            ta_get_estimate(&f, &est);
            print_message("t %.0f s: dt %.4f +- %.4f ms, errors %.3f %.3f %.3f arcsec\n", 0.005 * k,
                          (double)est.time_offset * 1e3, (double)est.sigma_time_offset * 1e3,
                          ((double)est.angle[0] - MIS[0]) / 4.848e-6, ((double)est.angle[1] - MIS[1]) / 4.848e-6,
                          ((double)est.angle[2] - MIS[2]) / 4.848e-6);
            assert_true(fabs((double)est.time_offset - 0.008) < 3 * (double)est.sigma_time_offset + 1e-6);
            for (i = 0; i < 3; ++i) {
                const double err = fabs((double)est.angle[i] - MIS[i]);
                assert_true(err < 3 * (double)est.sigma[i] + 0.05 * 4.848e-6);
            }
        }
    }
    assert_int_equal(resumed, 1);
    assert_true(est.flags & TA_FLAG_CONV_TIME);
    assert_close((double)est.time_offset, 0.008, 5e-5);
}

/* The pairing's shift: epochs paired with another shift move the offset the state holds the
 * other way, so the reported offset is continuous; one that the filter cannot bridge restarts. */
static void test_time_shift_is_followed(void **state)
{
    static const double lev[3] = {0, 0, 0};
    static ta_filter f;
    ta_config c;
    ta_epoch e;
    ta_estimate a, b;
    int k;
    uint32_t resets;
    (void)state;
    ta_config_default(&c);
    assert_int_equal(ta_init(&f, &c), TA_OK);
    for (k = 0; k < 20000; ++k) {
        installed_epoch(k, 0.012, lev, &e);
        assert_true(ta_step(&f, &e) >= 0);
    }
    ta_get_estimate(&f, &a);
    resets = a.count.resets;
    for (k = 20000; k < 24000; ++k) {        /* the pairing now takes INS2 12 ms later */
        installed_epoch(k, 0.0, lev, &e);
        e.ins2_shift_us = 12000;
        assert_true(ta_step(&f, &e) >= 0);
    }
    ta_get_estimate(&f, &b);
    assert_int_equal(ta_time_shift(&f), 12000);
    /* the same offset, reported: continuous across the change of shift */
    assert_close((double)b.time_offset, (double)a.time_offset, 1e-3);
    assert_int_equal(b.count.resets, resets);
    e.ins2_shift_us = 400000;                 /* 0.4 s more: beyond 3 prior sigmas, a restart */
    installed_epoch(24000, -0.388, lev, &e);
    e.ins2_shift_us = 400000;
    assert_true(ta_step(&f, &e) >= 0);
    ta_get_estimate(&f, &b);
    assert_int_equal(b.count.resets, resets + 1);
    assert_close((double)b.time_offset, 0.4, 1e-7);             /* the new shift, prior 0 */
    e.ins2_shift_us = (int64_t)1 << 41;                          /* out of range */
    assert_int_equal(ta_step(&f, &e), TA_ERR_RANGE);
}

/* INS1's specific force along the synthetic drive: body x 0, forward ramping, up g. */
static void specific_force(int k, ta_epoch *e)
{
    e->has_specific_force = 1;
    e->f_b1[0] = 0;
    e->f_b1[1] = TA_R(1e-3 * k);
    e->f_b1[2] = TA_R(9.8);
}

/* The propagation from one fusion's mean time to the next takes INS1's attitude and specific
 * force at the middle of that interval, here the mean of the two batches' means (issue 16:
 * taking the new batch's alone lagged them by half a batch, which in every turn moved dpsi;
 * the filter brings the attitude back along INS1's rate, the specific force it averages). The
 * dynamic rows of F hold -C_b1^n (tilt by drift) and the specific force (velocity by tilt). */
static void test_propagation_takes_the_interval_middle(void **state)
{
    ta_config c;
    static ta_filter f;
    ta_epoch e;
    double c_mid[3][3] = {{0}}, f_mid[3] = {0}, worst_c = 0, lag = 0;
    int k, i, j;
    (void)state;
    ta_config_default(&c);
    c.fuse_every = 8;
    assert_int_equal(ta_init(&f, &c), TA_OK);
    /* epoch 0 fuses alone, then every 8th: the last two batches are 777..784 and 785..792 */
    for (k = 0; k <= 792; ++k) {
        make_epoch(k, &e);
        specific_force(k, &e);
        assert_true(ta_step(&f, &e) >= 0);
        if (k >= 777) {
            ta_mat3 c1;
            ta_attitude_dcm(&e.ins1, &c1);
            for (i = 0; i < 3; ++i) {
                for (j = 0; j < 3; ++j) {
                    c_mid[i][j] += (double)c1.m[i][j] / 16;
                    f_mid[i] += (double)c1.m[i][j] * (double)e.f_b1[j] / 16;
                }
            }
        }
    }
    assert_int_equal(f.n_vel, 0);   /* epoch 792 fused */
    for (i = 0; i < 3; ++i) {
        for (j = 0; j < 3; ++j) {
            const double d = fabs(-(double)f.work.rows[TA_X_PHI_E + i][TA_X_EPS_X + j] - c_mid[i][j]);
            worst_c = d > worst_c ? d : worst_c;
        }
    }
    /* the heading the rows were taken at, against the interval's middle (epoch 784.5) */
    lag = atan2(-(double)f.work.rows[TA_X_PHI_E][TA_X_EPS_Y], -(double)f.work.rows[TA_X_PHI_N][TA_X_EPS_Y]) -
          (0.3 + 3 * DEG * 0.005 * 784.5);
    printf("F at the interval's middle: C_b1^n within %.1e, heading %.1e rad off (a half-batch lag "
           "would be %.1e); f_N %.6f against %.6f m/s^2\n", worst_c, lag, 3 * DEG * 0.02,
           (double)f.work.rows[TA_X_VE][TA_X_PHI_U], f_mid[1]);
    assert_true(worst_c < 2e-6);
    assert_true(fabs(lag) < 2e-6);
    assert_close((double)f.work.rows[TA_X_VE][TA_X_PHI_U], f_mid[1], 2e-5);   /* f_N */
    assert_close((double)f.work.rows[TA_X_VN][TA_X_PHI_U], -f_mid[0], 2e-5);  /* -f_E */
}

static void test_status_strings(void **state)
{
    int s;
    (void)state;
    for (s = -10; s <= 1; ++s) {
        assert_non_null(ta_status_str((ta_status)s));
    }
    assert_string_equal(ta_status_str(TA_ERR_TIME_ORDER), "time tag not after the last epoch");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_config),
        cmocka_unit_test(test_estimate_before_first_epoch),
        cmocka_unit_test(test_bad_inputs),
        cmocka_unit_test(test_gate_and_reset),
        cmocka_unit_test(test_consistency_monitor),
        cmocka_unit_test(test_converges_on_turning_drive),
        cmocka_unit_test(test_gap_resumes),
        cmocka_unit_test(test_rebase_new_time_line),
        cmocka_unit_test(test_compensate),
        cmocka_unit_test(test_blob_round_trip),
        cmocka_unit_test(test_blob_rejects_damage),
        cmocka_unit_test(test_blob_rejects_harmful_content),
        cmocka_unit_test(test_time_limits),
        cmocka_unit_test(test_long_gap_keeps_the_estimate),
        cmocka_unit_test(test_nan_state_never_an_estimate),
        cmocka_unit_test(test_gap_after_a_partial_batch),
        cmocka_unit_test(test_time_offset_and_lever_arm),
        cmocka_unit_test(test_time_shift_is_followed),
        cmocka_unit_test(test_time_offset_found_starting_in_a_turn),
        cmocka_unit_test(test_propagation_takes_the_interval_middle),
        cmocka_unit_test(test_status_strings),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
