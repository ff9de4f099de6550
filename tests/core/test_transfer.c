/*
 * Transfer alignment (twinalign/transfer.h): the slave strapdown against exact motion, and the
 * filter's contract (errors, time order, the wait for the slave, gaps, counters, flags).
 * Accuracy on simulated drives: tests/python/test_transfer.py.
 */
#include <string.h>

#include "test_util.h"

#include "math/earth.h"
#include "filter/filter_internal.h"
#include "state/blob_io.h"
#include "math/rotation.h"
#include "transfer/strapdown.h"
#include "twinalign/keys.h"
#include "twinalign/transfer.h"

#define DEG (3.14159265358979323846 / 180.0)
#define LAT (40.0 * DEG)

/* Earth rate in n (ENU) at LAT. */
static void earth_rate(double w[3])
{
    w[0] = 0;
    w[1] = 7.292115e-5 * cos(LAT);
    w[2] = 7.292115e-5 * sin(LAT);
}

/* v_b = C^T v_n for a C_b^n of heading h (level): psi = -h about up */
static void to_body(double h, const double vn[3], double vb[3])
{
    const double c = cos(-h), s = sin(-h);   /* C = Rz(psi): [c -s; s c] */
    vb[0] = c * vn[0] + s * vn[1];
    vb[1] = -s * vn[0] + c * vn[1];
    vb[2] = vn[2];
}

static void quat_of_heading(double h, ta_real q[4])
{
    ta_mat3 c;
    ta_euler_to_dcm((ta_real)-h, 0, 0, &c);
    ta_dcm_to_quat(&c, q);
}

static double heading_of(const ta_real q[4])
{
    ta_mat3 c;
    ta_real psi, theta, gamma;
    ta_quat_to_dcm(q, &c);
    ta_dcm_to_euler(&c, &psi, &theta, &gamma);
    return -(double)psi;
}

/* At rest on the earth the IMU measures the earth's rate and gravity's reaction: the slave must
 * stay put (earth rate, gravity, Coriolis and their signs). */
static void test_strapdown_at_rest(void **state)
{
    const double T = 0.01, h = 30 * DEG, g = (double)ta_gravity((ta_real)LAT, 50);
    double wn[3], wb[3], fn[3] = {0, 0, 0}, fb[3];
    ta_real q[4], v[3] = {0, 0, 0}, dang[3], dvel[3], prev_a[3] = {0, 0, 0}, prev_v[3] = {0, 0, 0};
    ta_sd_motion mo;
    int k, i;
    (void)state;
    fn[2] = g;
    earth_rate(wn);
    to_body(h, wn, wb);
    to_body(h, fn, fb);
    quat_of_heading(h, q);
    for (i = 0; i < 3; ++i) {
        dang[i] = (ta_real)(wb[i] * T);
        dvel[i] = (ta_real)(fb[i] * T);
    }
    for (k = 0; k < 6000; ++k) {   /* 60 s */
        ta_sd_step(q, v, dang, dvel, prev_a, prev_v, (ta_real)T, (ta_real)LAT, 50, &mo);
        memcpy(prev_a, dang, sizeof dang);
        memcpy(prev_v, dvel, sizeof dvel);
    }
    for (i = 0; i < 3; ++i) {
        assert_close(v[i], 0, 2e-3);                 /* float: 6000 steps of round-off */
        assert_close(mo.w_nb_n[i], 0, 1e-9 + TA_TEST_TOL * 1e-4);
    }
    assert_close(mo.f_n[2], g, 1e-4);
    assert_close(heading_of(q), h, 2e-6 + (double)TA_REAL_EPS * 2000);   /* 0.4 arcsec */
}

/* A turn at 0.5 rad/s for 10 s (increments integrated exactly on a fine grid): the heading
 * after it, with the earth's rate seen in the turning body. */
static void test_strapdown_turn(void **state)
{
    const double T = 0.01, rate = 0.5, h0 = 10 * DEG, g = (double)ta_gravity((ta_real)LAT, 0);
    double wn[3];
    ta_real q[4], v[3] = {0, 0, 0}, prev_a[3] = {0, 0, 0}, prev_v[3] = {0, 0, 0};
    ta_sd_motion mo;
    int k, i, j;
    (void)state;
    earth_rate(wn);
    quat_of_heading(h0, q);
    for (k = 0; k < 1000; ++k) {
        double da[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
        ta_real dang[3], dvel[3];
        for (j = 0; j < 100; ++j) {   /* midpoint sums over 100 sub-steps */
            const double t = (k + (j + 0.5) / 100) * T, h = h0 + rate * t;
            const double up[3] = {0, 0, g};
            double wb[3], fb[3];
            to_body(h, wn, wb);
            to_body(h, up, fb);
            wb[2] -= rate;     /* heading clockwise: yaw (about up) decreases */
            for (i = 0; i < 3; ++i) {
                da[i] += wb[i] * T / 100;
                dv[i] += fb[i] * T / 100;
            }
        }
        for (i = 0; i < 3; ++i) {
            dang[i] = (ta_real)da[i];
            dvel[i] = (ta_real)dv[i];
        }
        ta_sd_step(q, v, dang, dvel, prev_a, prev_v, (ta_real)T, (ta_real)LAT, 0, &mo);
        memcpy(prev_a, dang, sizeof dang);
        memcpy(prev_v, dvel, sizeof dvel);
    }
    {
        double dh = heading_of(q) - (h0 + rate * 10.0);
        while (dh > 3.14159265358979) dh -= 2 * 3.14159265358979323846;
        while (dh < -3.14159265358979) dh += 2 * 3.14159265358979323846;
        assert_close(dh, 0, 1e-6 + (double)TA_REAL_EPS * 1000);
    }
    assert_close(mo.w_nb_n[2], -rate, 1e-6 + TA_TEST_TOL);
    for (i = 0; i < 3; ++i) {
        assert_close(v[i], 0, 3e-3);
    }
}

/* C^T v for C = Rz(psi) Ry(gamma) (level heading -psi, rolled by gamma about forward). */
static void rolled_body(double psi, double gamma, const double vn[3], double vb[3])
{
    const double cz = cos(psi), sz = sin(psi), cy = cos(gamma), sy = sin(gamma);
    /* Rz^T v */
    const double a = cz * vn[0] + sz * vn[1], b = -sz * vn[0] + cz * vn[1], c = vn[2];
    /* Ry^T (a, b, c): Ry = [[cy,0,sy],[0,1,0],[-sy,0,cy]] */
    vb[0] = cy * a - sy * c;
    vb[1] = b;
    vb[2] = sy * a + cy * c;
}

/* Rolling at 0.5 rad/s at rest for 10 s: gravity turns in the body at every sample, so the
 * velocity stays at 0 only with the rotation and sculling corrections right. */
static void test_strapdown_roll(void **state)
{
    const double T = 0.01, rate = 0.5, psi = -30 * DEG, g = (double)ta_gravity((ta_real)LAT, 0);
    double wn[3];
    ta_real q[4], v[3] = {0, 0, 0}, prev_a[3] = {0, 0, 0}, prev_v[3] = {0, 0, 0};
    ta_sd_motion mo;
    ta_mat3 c;
    int k, i, j;
    (void)state;
    earth_rate(wn);
    quat_of_heading(-psi, q);
    for (k = 0; k < 1000; ++k) {
        double da[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
        ta_real dang[3], dvel[3];
        for (j = 0; j < 100; ++j) {
            const double t = (k + (j + 0.5) / 100) * T, up[3] = {0, 0, g};
            double wb[3], fb[3];
            rolled_body(psi, rate * t, wn, wb);
            rolled_body(psi, rate * t, up, fb);
            wb[1] += rate;
            for (i = 0; i < 3; ++i) {
                da[i] += wb[i] * T / 100;
                dv[i] += fb[i] * T / 100;
            }
        }
        for (i = 0; i < 3; ++i) {
            dang[i] = (ta_real)da[i];
            dvel[i] = (ta_real)dv[i];
        }
        ta_sd_step(q, v, dang, dvel, prev_a, prev_v, (ta_real)T, (ta_real)LAT, 0, &mo);
        memcpy(prev_a, dang, sizeof dang);
        memcpy(prev_v, dvel, sizeof dvel);
    }
    for (i = 0; i < 3; ++i) {
        assert_close(v[i], 0, 2e-3);   /* without the rotation correction: 0.25 m/s */
    }
    {   /* rolled by 5 rad: C = Rz(psi) Ry(5) */
        ta_real psi_, theta_, gamma_;
        double dg;
        ta_quat_to_dcm(q, &c);
        ta_dcm_to_euler(&c, &psi_, &theta_, &gamma_);
        dg = (double)gamma_ - 5.0 + 2 * 3.14159265358979323846;
        assert_close(dg, 0, 1e-5 + (double)TA_REAL_EPS * 1000);
        assert_close(psi_, psi, 1e-5 + (double)TA_REAL_EPS * 1000);
    }
}

/* Sculling: a 10 Hz roll oscillation (0.01 rad) with a 10 Hz lateral force (1 m/s^2) in phase
 * rectifies into a vertical acceleration the 100 Hz samples alone do not show. The 100 Hz
 * strapdown (two-sample sculling) against the same strapdown at 100x the rate, on the same
 * exact increments: the velocities agree to a fraction of what the sculling term is worth. */
static void sculling_run(int sub, double *vz)
{
    const double A = 0.01, B = 1.0, w = 2 * 3.14159265358979323846 * 10, T = 0.01 / sub;
    const double g = (double)ta_gravity(0, 0), psi = 0.3;
    double wn[3] = {0, 7.292115e-5, 0};
    ta_real q[4], v[3] = {0, 0, 0}, prev_a[3] = {0, 0, 0}, prev_v[3] = {0, 0, 0};
    ta_sd_motion mo;
    ta_mat3 c;
    long k, n = (long)(2.0 / T);
    int i, j;
    ta_euler_to_dcm((ta_real)psi, 0, 0, &c);
    ta_dcm_to_quat(&c, q);
    for (k = 0; k < n; ++k) {
        double da[3] = {0, 0, 0}, dv[3] = {0, 0, 0};
        ta_real dang[3], dvel[3];
        const int m = 4000 / sub;      /* the force's integral on a fine grid */
        for (j = 0; j < m; ++j) {
            const double t = (k + (j + 0.5) / m) * T, th = A * sin(w * t);
            const double up[3] = {0, 0, g};
            double fb[3], wb[3];
            /* C = Rz(psi) Rx(th): body x is the roll axis here */
            const double cz = cos(psi), sz = sin(psi), ct = cos(th), st = sin(th);
            const double a = cz * up[0] + sz * up[1], b = -sz * up[0] + cz * up[1], cc = up[2];
            const double ea = cz * wn[0] + sz * wn[1], eb = -sz * wn[0] + cz * wn[1], ec = wn[2];
            fb[0] = a;
            fb[1] = ct * b + st * cc + B * sin(w * t);
            fb[2] = -st * b + ct * cc;
            wb[0] = ea + A * w * cos(w * t);
            wb[1] = ct * eb + st * ec;
            wb[2] = -st * eb + ct * ec;
            for (i = 0; i < 3; ++i) {
                da[i] += wb[i] * T / m;
                dv[i] += fb[i] * T / m;
            }
        }
        for (i = 0; i < 3; ++i) {
            dang[i] = (ta_real)da[i];
            dvel[i] = (ta_real)dv[i];
        }
        ta_sd_step(q, v, dang, dvel, prev_a, prev_v, (ta_real)T, 0, 0, &mo);
        memcpy(prev_a, dang, sizeof dang);
        memcpy(prev_v, dvel, sizeof dvel);
    }
    *vz = (double)v[2];
}

static void test_strapdown_sculling(void **state)
{
    double fine, coarse;
    (void)state;
    sculling_run(100, &fine);     /* 10 kHz: the reference */
    sculling_run(1, &coarse);     /* 100 Hz */
    print_message("sculling: v_up after 2 s, 100 Hz %.6f m/s, 10 kHz %.6f m/s\n", coarse, fine);
    assert_true(fabs(fine) > 0.005);              /* the rectified A B / 2 over 2 s: 0.01 m/s */
    assert_close(coarse, fine, 0.02 * fabs(fine) + (double)TA_REAL_EPS * 2e3); /* without the sculling term: 6 % off */
}

static void test_config(void **state)
{
    ta_tx_config c;
    static ta_tx f;
    (void)state;
    ta_tx_config_default(&c);
    assert_null(ta_tx_config_problem(&c));
    assert_close(c.gyro_bias_dph, 1000, 0);
    assert_close(c.accel_bias_mg, 10, 0);
    assert_int_equal(ta_tx_init(&f, &c), TA_OK);
    c.imu_rate_hz = 20;
    assert_string_equal(ta_tx_config_problem(&c), "tx.imu_rate_hz");
    assert_int_equal(ta_tx_init(&f, &c), TA_ERR_ARG);
    ta_tx_config_default(&c);
    c.max_gap_s = TA_R(0.01);
    assert_non_null(strstr(ta_tx_config_problem(&c), "tx.max_gap_s"));
    assert_int_equal(ta_tx_init(NULL, &c), TA_ERR_ARG);
    assert_int_equal(ta_tx_init(&f, NULL), TA_ERR_ARG);
    assert_non_null(ta_key_find("tx.lever_sigma_m", NULL));
    /* the grades: industrial is the defaults; each valid; nothing but the six keys moves */
    {
        ta_tx_config d, g;
        ta_tx_config_default(&d);
        g = d;
        assert_int_equal(ta_tx_config_grade(&g, TA_TX_INDUSTRIAL), TA_OK);
        assert_memory_equal(&g, &d, sizeof g);
        assert_int_equal(ta_tx_config_grade(&g, TA_TX_CONSUMER), TA_OK);
        assert_close(g.gyro_bias_dph, 7200, 0);
        assert_close(g.accel_bias_mg, 50, 0);
        assert_null(ta_tx_config_problem(&g));
        g.gyro_bias_dph = d.gyro_bias_dph;
        g.accel_bias_mg = d.accel_bias_mg;
        g.gyro_arw_dpsh = d.gyro_arw_dpsh;
        g.accel_vrw_ugpshz = d.accel_vrw_ugpshz;
        g.gyro_bias_rw_dph_sqrth = d.gyro_bias_rw_dph_sqrth;
        g.accel_bias_rw_ug_sqrts = d.accel_bias_rw_ug_sqrts;
        assert_memory_equal(&g, &d, sizeof g);
        assert_int_equal(ta_tx_config_grade(&g, TA_TX_TACTICAL), TA_OK);
        assert_null(ta_tx_config_problem(&g));
        assert_int_equal(ta_tx_config_grade(&g, TA_TX_NAVIGATION), TA_OK);
        assert_null(ta_tx_config_problem(&g));
        assert_int_equal(ta_tx_config_grade(&g, (ta_tx_grade)4), TA_ERR_ARG);
        assert_int_equal(ta_tx_config_grade(NULL, TA_TX_CONSUMER), TA_ERR_ARG);
    }
}

/* A level vehicle at rest, heading 30 deg: INS1's record and the IMU's exact sample. */
static ta_ins_sample master(void)
{
    ta_ins_sample m;
    memset(&m, 0, sizeof m);
    m.lat = (ta_real)LAT;
    m.alt = 50;
    m.heading = (ta_real)(30 * DEG);
    return m;
}

static ta_imu_sample imu(int64_t t_us)
{
    const double g = (double)ta_gravity((ta_real)LAT, 50), up[3] = {0, 0, g};
    double wn[3], wb[3], fb[3];
    ta_imu_sample s;
    int i;
    earth_rate(wn);
    to_body(30 * DEG, wn, wb);
    to_body(30 * DEG, up, fb);
    s.t_us = t_us;
    for (i = 0; i < 3; ++i) {
        s.dang[i] = (ta_real)(wb[i] * 0.01);
        s.dvel[i] = (ta_real)(fb[i] * 0.01);
    }
    return s;
}

static void test_inputs_refused_unchanged(void **state)
{
    static ta_tx f, before;
    ta_tx_config c;
    ta_imu_sample s;
    ta_ins_sample m = master();
    (void)state;
    ta_tx_config_default(&c);
    assert_int_equal(ta_tx_init(&f, &c), TA_OK);
    assert_int_equal(ta_tx_imu(&f, NULL), TA_ERR_ARG);
    assert_int_equal(ta_tx_master(NULL, 0, &m), TA_ERR_ARG);
    s = imu(10000);
    assert_int_equal(ta_tx_imu(&f, &s), TA_OK);
    before = f;
    s = imu(20000);
    s.dang[1] = TA_R(0.0) / TA_R(0.0);
    assert_int_equal(ta_tx_imu(&f, &s), TA_ERR_NOT_FINITE);
    s = imu(20000);
    s.dvel[2] = 200;
    assert_int_equal(ta_tx_imu(&f, &s), TA_ERR_RANGE);
    s = imu(10000);
    assert_int_equal(ta_tx_imu(&f, &s), TA_ERR_TIME_ORDER);
    s = imu(12000);     /* 2 ms: below half the 10 ms period */
    assert_int_equal(ta_tx_imu(&f, &s), TA_ERR_TIME_STEP);
    m.lat = 2;
    assert_int_equal(ta_tx_master(&f, 15000, &m), TA_ERR_RANGE);
    m = master();
    m.vel[0] = TA_R(1.0) / TA_R(0.0);
    assert_int_equal(ta_tx_master(&f, 15000, &m), TA_ERR_NOT_FINITE);
    /* only the counter of refusals moved */
    assert_int_equal(f.count.rejected, 6);
    f.count.rejected = before.count.rejected;
    assert_memory_equal(&f, &before, sizeof f);
}

static void test_waits_starts_fuses_and_restarts(void **state)
{
    static ta_tx f;
    ta_tx_config c;
    ta_estimate e;
    ta_ins_sample m = master();
    ta_imu_sample s;
    ta_real r, p, h;
    int64_t t;
    int k;
    (void)state;
    ta_tx_config_default(&c);
    assert_int_equal(ta_tx_init(&f, &c), TA_OK);
    assert_int_equal(ta_tx_attitude(&f, &r, &p, &h), TA_ERR_ARG);   /* not started */
    assert_int_equal(ta_tx_master(&f, 100000, &m), TA_OK);         /* waits for the IMU */
    assert_int_equal(f.pend_n, 1);
    assert_int_equal(ta_tx_master(&f, 100000, &m), TA_ERR_TIME_ORDER);
    for (t = 10000; t < 100000; t += 10000) {
        s = imu(t);
        assert_int_equal(ta_tx_imu(&f, &s), TA_OK);
        assert_false(f.started);
    }
    s = imu(100000);                                                /* reaches the record */
    assert_int_equal(ta_tx_imu(&f, &s), TA_OK);
    assert_true(f.started);
    assert_int_equal(ta_tx_attitude(&f, &r, &p, &h), TA_OK);
    assert_close(h, 30 * DEG, 1e-6);
    ta_tx_estimate(&f, &e);
    assert_false(e.flags & TA_FLAG_INITIALISED);                   /* nothing fused yet */
    for (k = 2; k <= 50; ++k) {                                     /* 10 Hz records for 5 s */
        for (; t < k * 100000; t += 10000) {
            s = imu(t + 10000);
            assert_int_equal(ta_tx_imu(&f, &s), TA_OK);
        }
        assert_int_equal(ta_tx_master(&f, (int64_t)k * 100000, &m), TA_OK);
    }
    s = imu(t + 10000);
    assert_int_equal(ta_tx_imu(&f, &s), TA_OK);
    t += 10000;
    ta_tx_estimate(&f, &e);
    assert_int_equal(f.count.fused, 49);
    assert_true(e.flags & TA_FLAG_INITIALISED);
    assert_true(e.flags & TA_FLAG_HEALTHY);
    assert_false(e.flags & (TA_FLAG_CONV_THETA | TA_FLAG_CONV_GAMMA | TA_FLAG_CONV_PSI));
    assert_int_equal(e.t_us, 5000000);
    /* a record older than the history reaches: dropped, counted */
    f.t_master_us = 0;
    assert_int_equal(ta_tx_master(&f, 1000, &m), TA_OK);
    assert_int_equal(f.count.too_old, 1);
    f.t_master_us = 5000000;
    /* a gap: the slave stops, and the next record restarts it */
    s = imu(t + 500000);
    assert_int_equal(ta_tx_imu(&f, &s), TA_GAP);
    assert_false(f.started);
    assert_int_equal(f.count.gaps, 1);
    assert_int_equal(ta_tx_master(&f, t + 500000, &m), TA_OK);
    s = imu(t + 510000);
    assert_int_equal(ta_tx_imu(&f, &s), TA_OK);
    assert_true(f.started);
    ta_tx_estimate(&f, &e);
    assert_true(e.flags & TA_FLAG_HEALTHY);
}

static void test_pending_overflow(void **state)
{
    static ta_tx f;
    ta_tx_config c;
    ta_ins_sample m = master();
    int k;
    (void)state;
    ta_tx_config_default(&c);
    assert_int_equal(ta_tx_init(&f, &c), TA_OK);
    for (k = 1; k <= TA_TX_PENDING + 3; ++k) {   /* no IMU sample: all wait */
        assert_int_equal(ta_tx_master(&f, (int64_t)k * 100000, &m), TA_OK);
    }
    assert_int_equal(f.pend_n, TA_TX_PENDING);
    assert_int_equal(f.count.overflow, 3);
    assert_int_equal(f.count.master, TA_TX_PENDING + 3);
}

/* At rest for 5 s, records at 10 Hz: the filter of test_waits_starts_fuses_and_restarts. */
static int64_t run_at_rest(ta_tx *f, int64_t t0, int records)
{
    ta_ins_sample m = master();
    ta_imu_sample s;
    int64_t t = t0;
    int k;
    for (k = 1; k <= records; ++k) {
        for (; t < t0 + (int64_t)k * 100000; t += 10000) {
            s = imu(t + 10000);
            assert_int_equal(ta_tx_imu(f, &s), TA_OK);
        }
        assert_int_equal(ta_tx_master(f, t0 + (int64_t)k * 100000, &m), TA_OK);
    }
    return t;
}

/* 60 s at rest, INS1's attitude 300 arcsec and its velocity 5 cm/s noisier (uniform, rms)
 * than its configured 5 arcsec and 5 mm/s (a flight controller's solution taken for a
 * navigation INS's). */
static void noisy_master(ta_tx *f, const ta_tx_config *c, ta_estimate *e)
{
    ta_ins_sample m;
    ta_imu_sample s;
    uint32_t seed = 7;
    int64_t t = 0;
    int k, i;
    assert_int_equal(ta_tx_init(f, c), TA_OK);
    for (k = 1; k <= 600; ++k) {
        for (; t < (int64_t)k * 100000; t += 10000) {
            s = imu(t + 10000);
            assert_int_equal(ta_tx_imu(f, &s), TA_OK);
        }
        m = master();
        m.roll += (ta_real)(ta_test_wobble(&seed) * 520 * 4.848e-6);
        m.pitch += (ta_real)(ta_test_wobble(&seed) * 520 * 4.848e-6);
        m.heading += (ta_real)(ta_test_wobble(&seed) * 520 * 4.848e-6);
        for (i = 0; i < 3; ++i) {
            m.vel[i] = (ta_real)(ta_test_wobble(&seed) * 0.087);
        }
        assert_int_equal(ta_tx_master(f, (int64_t)k * 100000, &m), TA_OK);
    }
    assert_int_equal(ta_tx_estimate(f, e), TA_OK);
}

/* The consistency monitor and the noise learnt: at rest with INS1 as configured the windows
 * pass and the noise stays as configured; with INS1 far noisier its noise is learnt (within
 * 15 %) and the estimate is honest (each axis within 3 sigma of the truth, 0); with learning
 * off (tx.noise_learn_max 1) the same data read inconsistent and nothing converged. */
static void test_consistency_monitor(void **state)
{
    ta_tx_config c;
    static ta_tx f;
    ta_estimate e;
    int i;
    (void)state;
    ta_tx_config_default(&c);
    assert_int_equal(ta_tx_init(&f, &c), TA_OK);
    (void)run_at_rest(&f, 0, 600);
    assert_int_equal(ta_tx_estimate(&f, &e), TA_OK);
    assert_int_equal(e.flags & (TA_FLAG_INCONSISTENT | TA_FLAG_GATED), 0);
    assert_true(e.nis[0] > 0 && e.nis[1] > 0 && (double)e.nis[1] < 1.5);
    assert_int_equal(f.count.inconsistent, 0);
    assert_int_equal(f.count.updates, 6 * f.count.fused);
    assert_close((double)e.noise[0], 0.005, 1e-9);
    noisy_master(&f, &c, &e);
    assert_true(e.flags & TA_FLAG_HEALTHY);
    assert_int_equal(e.flags & TA_FLAG_INCONSISTENT, 0);
    assert_close((double)e.noise[0], 0.0502, 0.0075);
    assert_close((double)e.noise[1] / 4.848e-6, 300.0, 45.0);
    for (i = 0; i < 3; ++i) {
        assert_true(fabs((double)e.angle[i]) <= 3 * (double)e.sigma[i]);
    }
    c.noise_learn_max = 1;
    noisy_master(&f, &c, &e);
    assert_true(e.flags & TA_FLAG_HEALTHY);
    assert_true(e.flags & TA_FLAG_INCONSISTENT);
    assert_int_equal(e.flags & (TA_FLAG_CONV_THETA | TA_FLAG_CONV_GAMMA | TA_FLAG_CONV_PSI |
                                TA_FLAG_CONV_TIME | TA_FLAG_CONV_LEVER), 0);
    assert_true((double)e.nis[1] > 1.5);
    assert_true(f.count.inconsistent >= 3);
    assert_true(f.count.gated > 0 && f.count.updates == 6 * f.count.fused);
}

static void test_calibration_blob(void **state)
{
    static ta_tx f, g;
    static uint8_t blob[4096], bad[4096];
    ta_tx_config c, other;
    ta_estimate e, r;
    ta_real bg[3], sbg[3], ba[3], sba[3], bg2[3], sbg2[3], ba2[3], sba2[3];
    const size_t n = ta_tx_blob_size();
    int k;
    (void)state;
    assert_true(n <= sizeof blob);
    ta_tx_config_default(&c);
    c.lever_m[1] = TA_R(0.5);
    c.orientation = TA_TX_ORIENT_NOMINAL;   /* at rest nothing could find it (test_orient.c) */
    assert_int_equal(ta_tx_init(&f, &c), TA_OK);
    (void)run_at_rest(&f, 0, 50);
    assert_int_equal(ta_tx_save(&f, blob, n - 1), 0);
    assert_int_equal(ta_tx_save(NULL, blob, n), 0);
    assert_int_equal(ta_tx_save(&f, blob, n), n);
    ta_tx_estimate(&f, &e);
    ta_tx_biases(&f, bg, sbg, ba, sba);
    /* restored: the mounting and its covariance exact, the biases' means kept and their
     * variances at the prior, the slave stopped, a new time line taken */
    memset(&g, 0x5A, sizeof g);
    assert_int_equal(ta_tx_restore(&g, blob, n), TA_OK);
    assert_true(ta_tx_config_equal(&g.cfg, &c));
    ta_tx_estimate(&g, &r);
    assert_true(r.flags & TA_FLAG_INITIALISED && r.flags & TA_FLAG_HEALTHY);
    for (k = 0; k < 3; ++k) {
        assert_close(r.angle[k], e.angle[k], 1e-12);
        assert_close(r.sigma[k], e.sigma[k], 1e-12);
        assert_close(r.lever[k], e.lever[k], 1e-12);
        assert_close(r.sigma_lever[k], e.sigma_lever[k], 1e-12);
    }
    assert_close(r.time_offset, e.time_offset, 1e-12);
    assert_close(r.sigma_time_offset, e.sigma_time_offset, 1e-12);
    ta_tx_biases(&g, bg2, sbg2, ba2, sba2);
    for (k = 0; k < 3; ++k) {
        assert_close(bg2[k], bg[k], 1e-12);
        assert_close(ba2[k], ba[k], 1e-12);
        assert_true(sbg2[k] > 100 * sbg[k] && sba2[k] > sba[k]);
    }
    assert_false(g.started || g.have_imu || g.have_master || g.pend_n || g.hist_n);
    assert_int_equal(g.count.fused, f.count.fused);
    /* it goes on from there, on a time line of its own */
    (void)run_at_rest(&g, 900000000, 20);
    assert_int_equal(g.count.fused, f.count.fused + 19);
    ta_tx_estimate(&g, &r);
    assert_true(r.flags & TA_FLAG_HEALTHY);
    /* refused, g untouched: short, foreign, corrupt, or valid bytes out of range */
    memcpy(bad, blob, n);
    g = f;
    assert_int_equal(ta_tx_restore(&g, blob, n - 1), TA_ERR_BLOB_SIZE);
    assert_int_equal(ta_tx_restore(&g, blob, 4), TA_ERR_BLOB_SIZE);
    assert_int_equal(ta_tx_restore(NULL, blob, n), TA_ERR_ARG);
    bad[3] = 'S';
    assert_int_equal(ta_tx_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    bad[3] = 'X';
    bad[n / 2] ^= 0x40;
    assert_int_equal(ta_tx_restore(&g, bad, n), TA_ERR_BLOB_CRC);
    {   /* valid bytes out of range, the CRC made right: the misalignment quaternion's scalar
         * part zeroed (off unit norm), then a time offset of 2 s */
        /* 34 real keys and tx.orientation's word */
        const size_t q0 = 8 + 34 * sizeof(ta_real) + 4, dt = q0 + 4 * sizeof(ta_real);
        ta_real q;
        memcpy(&q, blob + q0, sizeof q);
        assert_true(q == f.q_mis[0]);   /* the place is the quaternion's (a key more moves it) */
        const ta_real two = 2;
        uint32_t crc;
        memcpy(bad, blob, n);
        memset(bad + q0, 0, sizeof(ta_real));
        crc = ta_crc32(bad, n - 4);
        for (k = 0; k < 4; ++k) {
            bad[n - 4 + (size_t)k] = (uint8_t)(crc >> (8 * k));
        }
        assert_int_equal(ta_tx_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
        memcpy(bad, blob, n);
        memcpy(bad + dt, &two, sizeof two);     /* little-endian host */
        crc = ta_crc32(bad, n - 4);
        for (k = 0; k < 4; ++k) {
            bad[n - 4 + (size_t)k] = (uint8_t)(crc >> (8 * k));
        }
        assert_int_equal(ta_tx_restore(&g, bad, n), TA_ERR_BLOB_FORMAT);
    }
    assert_memory_equal(&g, &f, sizeof g);
    other = c;
    other.gate_sigma = 5;
    assert_false(ta_tx_config_equal(&other, &c));
    assert_false(ta_tx_config_equal(NULL, &c));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_strapdown_at_rest),
        cmocka_unit_test(test_strapdown_turn),
        cmocka_unit_test(test_strapdown_roll),
        cmocka_unit_test(test_strapdown_sculling),
        cmocka_unit_test(test_config),
        cmocka_unit_test(test_inputs_refused_unchanged),
        cmocka_unit_test(test_waits_starts_fuses_and_restarts),
        cmocka_unit_test(test_pending_overflow),
        cmocka_unit_test(test_calibration_blob),
        cmocka_unit_test(test_consistency_monitor),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
