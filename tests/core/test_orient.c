/*
 * Transfer alignment's coarse stage (transfer/orient.c, ta_tx_orient): Wahba's problem and the
 * eigen-decompositions under it (math/wahba.h), then the stage on a swinging vehicle with the
 * slave turned sideways, upside down or anyhow, and on a motion that cannot fix it. Accuracy on
 * simulated drives: tests/python/test_orientation.py.
 */
#include <string.h>

#include "test_util.h"

#include "math/earth.h"
#include "math/rotation.h"
#include "math/wahba.h"
#include "twinalign/transfer.h"

#define DEG (3.14159265358979323846 / 180.0)
#define LAT (40.0 * DEG)

static void test_sym_eig(void **state)
{
    ta_real a[4][4] = {{4, 1, -2, 0.5}, {1, 3, 0.25, 1}, {-2, 0.25, 5, -1}, {0.5, 1, -1, 2}}, e[4][4],
            v[4][4];
    int i, j, k;
    (void)state;
    memcpy(e, a, sizeof e);
    ta_sym_eig(4, e, v);
    for (i = 0; i < 4; ++i) {   /* A = V diag V^T, V orthonormal */
        for (j = 0; j < 4; ++j) {
            double s = 0, o = 0;
            for (k = 0; k < 4; ++k) {
                s += (double)v[i][k] * (double)e[k][k] * (double)v[j][k];
                o += (double)v[k][i] * (double)v[k][j];
            }
            assert_close(s, a[i][j], 1e3 * TA_TEST_TOL);
            assert_close(o, i == j ? 1.0 : 0.0, 1e3 * TA_TEST_TOL);
            if (i != j) {
                assert_close(e[i][j], 0.0, 1e3 * TA_TEST_TOL);
            }
        }
    }
}

/* Wahba: B = sum a b^T with a = R b exactly gives R back, whatever R (a 180 deg turn too). */
static void test_wahba_recovers_any_rotation(void **state)
{
    static const double rv[4][3] = {{0.3, -0.2, 0.1}, {0, 0, 3.14159265358979}, {1.2, -2.0, 0.7},
                                    {0, 3.14159265358979, 0}};
    uint32_t seed = 3;
    int r, n, i, j;
    (void)state;
    for (r = 0; r < 4; ++r) {
        ta_real phi[3] = {(ta_real)rv[r][0], (ta_real)rv[r][1], (ta_real)rv[r][2]}, q[4], b[3][3];
        ta_mat3 c, got;
        ta_rotvec_to_dcm(phi, &c);
        memset(b, 0, sizeof b);
        for (n = 0; n < 20; ++n) {
            double x[3], y[3];
            for (i = 0; i < 3; ++i) {
                x[i] = ta_test_wobble(&seed);
            }
            for (i = 0; i < 3; ++i) {
                y[i] = (double)c.m[i][0] * x[0] + (double)c.m[i][1] * x[1] + (double)c.m[i][2] * x[2];
            }
            for (i = 0; i < 3; ++i) {
                for (j = 0; j < 3; ++j) {
                    b[i][j] += (ta_real)(y[i] * x[j]);
                }
            }
        }
        (void)ta_wahba((const ta_real(*)[3])b, q);
        ta_quat_to_dcm(q, &got);
        for (i = 0; i < 3; ++i) {
            for (j = 0; j < 3; ++j) {
                assert_close(got.m[i][j], c.m[i][j], 1e4 * TA_TEST_TOL);
            }
        }
    }
}

/* INS1's attitude at t: a vehicle swinging in roll and pitch while it turns to and fro. */
static void attitude(double t, int swing, ta_mat3 *c)
{
    const double psi = 0.6 * sin(0.31 * t) + 0.004 * t;
    const double theta = swing ? 0.15 * sin(0.9 * t + 0.4) : 0;
    const double gamma = swing ? 0.25 * sin(1.3 * t) : 0;
    ta_euler_to_dcm((ta_real)psi, (ta_real)theta, (ta_real)gamma, c);
}

/* Run a stationary-position vehicle for seconds: INS1 at 10 Hz, the slave's increments at 100
 * Hz in b2 = b1 turned by mount (C_b2^b1). The slave's gyros see no earth rate (its bias
 * state takes it). */
static void run(ta_tx *f, const ta_mat3 *mount, int swing, double seconds, ta_estimate *first_conv)
{
    const double g = (double)ta_gravity((ta_real)LAT, 50);
    int64_t t;
    int have_conv = 0;
    for (t = 10000; t <= (int64_t)(seconds * 1e6); t += 10000) {
        ta_mat3 c0, c1, d;
        ta_real rv[3], fb1[3];
        ta_imu_sample s;
        int i;
        attitude((double)(t - 10000) * 1e-6, swing, &c0);
        attitude((double)t * 1e-6, swing, &c1);
        ta_mat3_tmul(&c0, &c1, &d);       /* the body's turn over the sample, in b1 */
        ta_dcm_to_rotvec(&d, rv);
        for (i = 0; i < 3; ++i) {         /* at rest: the specific force is gravity's reaction */
            fb1[i] = (ta_real)(0.5 * ((double)c0.m[2][i] + (double)c1.m[2][i]) * g * 0.01);
        }
        s.t_us = t;
        for (i = 0; i < 3; ++i) {         /* b2's components: C_b2^b1^T x */
            s.dang[i] = mount->m[0][i] * rv[0] + mount->m[1][i] * rv[1] + mount->m[2][i] * rv[2];
            s.dvel[i] = mount->m[0][i] * fb1[0] + mount->m[1][i] * fb1[1] + mount->m[2][i] * fb1[2];
        }
        assert_int_equal(ta_tx_imu(f, &s), TA_OK);
        if (t % 100000 == 0) {
            ta_ins_sample m;
            ta_real psi, theta, gamma;
            ta_estimate e;
            memset(&m, 0, sizeof m);
            m.lat = (ta_real)LAT;
            m.alt = 50;
            ta_dcm_to_euler(&c1, &psi, &theta, &gamma);
            m.roll = gamma;
            m.pitch = theta;
            m.heading = psi > 0 ? (ta_real)(2 * 3.14159265358979) - psi : -psi;
            assert_int_equal(ta_tx_master(f, t, &m), TA_OK);
            ta_tx_estimate(f, &e);
            if (e.flags & TA_FLAG_UNORIENTED) {   /* nothing on top of an unknown mounting */
                assert_int_equal(e.flags & (TA_FLAG_CONV_THETA | TA_FLAG_CONV_GAMMA |
                                            TA_FLAG_CONV_PSI | TA_FLAG_CONV_TIME |
                                            TA_FLAG_CONV_LEVER), 0);
            } else if (!have_conv && first_conv != NULL) {
                *first_conv = e;
                have_conv = 1;
            }
        }
    }
}

static void config(ta_tx_config *c)
{
    ta_tx_config_default(c);
    c->time_offset_sigma_ms = 0;   /* the clocks agree: no time search to wait for */
    c->lever_sigma_m = 0;
}

/* The angle [deg] between the orientation found and the truth. */
static double angle_to(const ta_real q[4], const ta_mat3 *truth)
{
    ta_mat3 c, d;
    ta_real rv[3];
    ta_quat_to_dcm(q, &c);
    ta_mat3_mult(truth, &c, &d);
    ta_dcm_to_rotvec(&d, rv);
    return sqrt((double)(rv[0] * rv[0] + rv[1] * rv[1] + rv[2] * rv[2])) / DEG;
}

static void test_found_in_any_orientation(void **state)
{
    /* sideways (yaw 90), upside down (roll 180), on its nose (pitch 90), anyhow, and as INS1 */
    static const double mounts[5][3] = {{0, 0, 90}, {0, 180, 0}, {90, 0, 0}, {33, -120, 75}, {0, 0, 0}};
    static ta_tx f;
    int k;
    (void)state;
    for (k = 0; k < 5; ++k) {
        ta_tx_config c;
        ta_mat3 mount;
        ta_estimate e;
        config(&c);
        ta_euler_to_dcm((ta_real)(mounts[k][2] * DEG), (ta_real)(mounts[k][0] * DEG),
                        (ta_real)(mounts[k][1] * DEG), &mount);
        assert_int_equal(ta_tx_init(&f, &c), TA_OK);
        run(&f, &mount, 1, 60, NULL);
        assert_int_equal(f.orient.state, TA_TX_ORIENT_FOUND);
        assert_true(angle_to(f.orient.q, &mount) < 0.5);
        assert_true(f.orient.sigma < (ta_real)(0.5 * DEG) && f.orient.fit < (ta_real)0.33);
        /* restarted from it when turned beyond the fine filter's reach, not otherwise */
        assert_int_equal(f.count.reoriented, k < 4 ? 1u : 0u);
        ta_tx_estimate(&f, &e);
        assert_int_equal(e.flags & TA_FLAG_UNORIENTED, 0);
        assert_true(angle_to(f.q_mis, &mount) < 0.2);
        {   /* the public view of it: the same rotation in the estimate's Euler form */
            ta_real a[3], sigma;
            ta_mat3 got;
            ta_real q[4];
            assert_int_equal(ta_tx_orientation(&f, a, &sigma), TA_TX_ORIENT_FOUND);
            assert_true(sigma > 0 && sigma < (ta_real)(0.5 * DEG));
            ta_euler_to_dcm(a[2], a[0], a[1], &got);
            ta_dcm_to_quat(&got, q);
            assert_true(angle_to(q, &mount) < 0.5);
        }
    }
}

/* A yaw-only motion, level: the rates fix one axis, gravity the same one: the rotation about it
 * stays open, so the stage never decides and nothing reads converged (run() checks), and after
 * unaligned_after_s the streams read unaligned. */
static void test_single_axis_never_decides(void **state)
{
    static ta_tx f;
    ta_tx_config c;
    ta_mat3 mount;
    ta_estimate e;
    (void)state;
    config(&c);
    ta_euler_to_dcm((ta_real)(90 * DEG), 0, 0, &mount);
    assert_int_equal(ta_tx_init(&f, &c), TA_OK);
    run(&f, &mount, 0, 90, NULL);
    assert_int_equal(f.orient.state, TA_TX_ORIENT_SEARCHING);
    ta_tx_estimate(&f, &e);
    assert_true((e.flags & TA_FLAG_UNORIENTED) && (e.flags & TA_FLAG_TIME_UNALIGNED));
    assert_true(f.orient.sigma > (ta_real)(0.5 * DEG));
}

/* tx.orientation = nominal: the bracket's angles trusted, no stage; the fine filter starts there. */
static void test_nominal_skips_the_search(void **state)
{
    static ta_tx f;
    ta_tx_config c;
    ta_mat3 mount;
    ta_estimate e;
    (void)state;
    config(&c);
    c.orientation = TA_TX_ORIENT_NOMINAL;
    c.mount_deg[1] = 180;
    ta_euler_to_dcm(0, 0, (ta_real)(180 * DEG), &mount);
    assert_int_equal(ta_tx_init(&f, &c), TA_OK);
    assert_true(angle_to(f.q_mis, &mount) < 1e-3);
    run(&f, &mount, 1, 40, &e);
    assert_int_equal(f.orient.state, TA_TX_ORIENT_GIVEN);
    assert_int_equal(f.count.reoriented, 0);
    assert_true(angle_to(f.q_mis, &mount) < 0.1);
    c.orientation = 2;   /* out of its range */
    assert_int_equal(ta_tx_init(&f, &c), TA_ERR_ARG);
}

/* A saved state keeps what the stage found: a restored slave is not searched for again. */
static void test_blob_keeps_the_orientation(void **state)
{
    static ta_tx f, g;
    static uint8_t blob[4096];
    ta_tx_config c;
    ta_mat3 mount;
    size_t n;
    (void)state;
    config(&c);
    ta_euler_to_dcm((ta_real)(-90 * DEG), 0, 0, &mount);
    assert_int_equal(ta_tx_init(&f, &c), TA_OK);
    run(&f, &mount, 1, 60, NULL);
    assert_int_equal(f.orient.state, TA_TX_ORIENT_FOUND);
    assert_true(ta_tx_blob_size() <= sizeof blob);
    n = ta_tx_save(&f, blob, sizeof blob);
    assert_true(n == ta_tx_blob_size());
    assert_int_equal(ta_tx_restore(&g, blob, n), TA_OK);
    assert_int_equal(g.orient.state, TA_TX_ORIENT_FOUND);
    assert_true(angle_to(g.q_start, &mount) < 0.5 && angle_to(g.q_mis, &mount) < 0.2);
}

/* Every one of the 48 axis namings: the 24 right-handed ones give the rotation whose columns are
 * the named directions (through the Euler form and back), the 24 mirrored ones are refused. */
static void test_axes_name_the_rotation(void **state)
{
    static const char letters[] = "rlfbud";
    static const double dir[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    int a, b, c, proper = 0;
    (void)state;
    for (a = 0; a < 6; ++a) {
        for (b = 0; b < 6; ++b) {
            for (c = 0; c < 6; ++c) {
                const char name[4] = {letters[a], letters[b], letters[c], '\0'};
                const int distinct = a / 2 != b / 2 && b / 2 != c / 2 && a / 2 != c / 2;
                ta_tx_config cfg, before;
                ta_mat3 m;
                double det;
                int i;
                ta_tx_config_default(&cfg);
                before = cfg;
                det = distinct ? dir[a][0] * (dir[b][1] * dir[c][2] - dir[b][2] * dir[c][1]) -
                                     dir[a][1] * (dir[b][0] * dir[c][2] - dir[b][2] * dir[c][0]) +
                                     dir[a][2] * (dir[b][0] * dir[c][1] - dir[b][1] * dir[c][0])
                               : 0;
                if (det < 0.5) {
                    assert_int_equal(ta_tx_config_axes(&cfg, name), TA_ERR_ARG);
                    assert_memory_equal(&cfg, &before, sizeof cfg);
                    continue;
                }
                proper++;
                assert_int_equal(ta_tx_config_axes(&cfg, name), TA_OK);
                assert_int_equal(cfg.orientation, TA_TX_ORIENT_NOMINAL);
                ta_euler_to_dcm((ta_real)((double)cfg.mount_deg[2] * DEG), (ta_real)((double)cfg.mount_deg[0] * DEG),
                                (ta_real)((double)cfg.mount_deg[1] * DEG), &m);
                for (i = 0; i < 3; ++i) {
                    assert_close(m.m[i][0], dir[a][i], 1e3 * TA_TEST_TOL);
                    assert_close(m.m[i][1], dir[b][i], 1e3 * TA_TEST_TOL);
                    assert_close(m.m[i][2], dir[c][i], 1e3 * TA_TEST_TOL);
                }
            }
        }
    }
    assert_int_equal(proper, 24);
    {
        ta_tx_config cfg;
        ta_tx_config_default(&cfg);
        assert_int_equal(ta_tx_config_axes(&cfg, "rfux"), TA_ERR_ARG);
        assert_int_equal(ta_tx_config_axes(&cfg, "rf"), TA_ERR_ARG);
        assert_int_equal(ta_tx_config_axes(NULL, "rfu"), TA_ERR_ARG);
        assert_int_equal(ta_tx_config_axes(&cfg, NULL), TA_ERR_ARG);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sym_eig),
        cmocka_unit_test(test_wahba_recovers_any_rotation),
        cmocka_unit_test(test_found_in_any_orientation),
        cmocka_unit_test(test_single_axis_never_decides),
        cmocka_unit_test(test_nominal_skips_the_search),
        cmocka_unit_test(test_blob_keeps_the_orientation),
        cmocka_unit_test(test_axes_name_the_rotation),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
