/* Rotation conventions of docs/conventions.md, on their known cases. */
#include "test_util.h"

#include "math/rotation.h"

static const double DEG = 3.14159265358979323846 / 180.0;

static void apply(const ta_mat3 *c, const double v[3], double out[3])
{
    int i;
    for (i = 0; i < 3; ++i) {
        out[i] = (double)c->m[i][0] * v[0] + (double)c->m[i][1] * v[1] + (double)c->m[i][2] * v[2];
    }
}

/* Level with H = 90 deg (psi = -90 deg): the forward axis points East. */
static void test_heading_east(void **state)
{
    ta_mat3 c;
    const double fwd[3] = {0, 1, 0};
    double n[3];
    (void)state;
    ta_euler_to_dcm(TA_R(-90.0 * DEG), 0, 0, &c);
    apply(&c, fwd, n);
    assert_close(n[0], 1.0, TA_TEST_TOL);
    assert_close(n[1], 0.0, TA_TEST_TOL);
    assert_close(n[2], 0.0, TA_TEST_TOL);
}

/* Pitch up raises the nose; positive roll puts the right side down. */
static void test_pitch_roll_signs(void **state)
{
    ta_mat3 c;
    const double fwd[3] = {0, 1, 0}, right[3] = {1, 0, 0};
    double n[3];
    (void)state;
    ta_euler_to_dcm(0, TA_R(10.0 * DEG), 0, &c);
    apply(&c, fwd, n);
    assert_true(n[2] > 0.17);
    ta_euler_to_dcm(0, 0, TA_R(10.0 * DEG), &c);
    apply(&c, right, n);
    assert_true(n[2] < -0.17);
}

/* For a level INS1, pitch2 = pitch1 + dtheta, roll2 = roll1 + dgamma, H2 = H1 - dpsi, exactly. */
static void test_level_misalignment(void **state)
{
    const double headings[] = {0.0, 45.0, 123.0, 270.0, 359.0};
    const double mis[3] = {0.1 * DEG, -0.2 * DEG, 0.3 * DEG}; /* dtheta, dgamma, dpsi */
    size_t i;
    (void)state;
    for (i = 0; i < sizeof headings / sizeof headings[0]; ++i) {
        ta_mat3 c1, c21, c2;
        ta_real psi, theta, gamma;
        ta_euler_to_dcm(TA_R(-headings[i] * DEG), 0, 0, &c1);
        ta_euler_to_dcm(TA_R(mis[2]), TA_R(mis[0]), TA_R(mis[1]), &c21);
        ta_mat3_mul(&c1, &c21, &c2); /* C_b2^n = C_b1^n C_b2^b1 */
        ta_dcm_to_euler(&c2, &psi, &theta, &gamma);
        assert_close(theta, mis[0], TA_TEST_TOL);
        assert_close(gamma, mis[1], TA_TEST_TOL);
        assert_close(ta_wrap_pi(TA_R(-(double)psi - (headings[i] * DEG - mis[2]))), 0.0, 8 * TA_TEST_TOL);
    }
}

/* To first order C_b1^b2 = I - [mu x] with mu = (dtheta, dgamma, dpsi) (the paper's Eq. 5). */
static void test_first_order_eq5(void **state)
{
    const double m = 1e-4; /* second-order terms ~1e-8 */
    ta_mat3 c21;
    (void)state;
    ta_euler_to_dcm(TA_R(m), TA_R(2 * m), TA_R(-3 * m), &c21); /* dpsi, dtheta, dgamma */
    /* C_b1^b2 = c21^T; Eq. 5: [[1, dpsi, -dgamma], [-dpsi, 1, dtheta], [dgamma, -dtheta, 1]] */
    assert_close(c21.m[1][0], m, 1e-7);        /* (C_b1^b2)[0][1] = dpsi */
    assert_close(c21.m[2][0], 3 * m, 1e-7);    /* (C_b1^b2)[0][2] = -dgamma */
    assert_close(c21.m[2][1], 2 * m, 1e-7);    /* (C_b1^b2)[1][2] = dtheta */
}

static void test_round_trip(void **state)
{
    const double cases[][3] = {
        {10, 5, -3}, {-170, 80, 120}, {179, -80, -179}, {0.1, 0.1, 0.1}, {-45, 45, 90}};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        ta_mat3 c, ctc;
        ta_real psi, theta, gamma;
        int r, k;
        ta_euler_to_dcm(TA_R(cases[i][0] * DEG), TA_R(cases[i][1] * DEG), TA_R(cases[i][2] * DEG), &c);
        ta_mat3_tmul(&c, &c, &ctc);
        for (r = 0; r < 3; ++r) {
            for (k = 0; k < 3; ++k) {
                assert_close(ctc.m[r][k], r == k ? 1.0 : 0.0, TA_TEST_TOL);
            }
        }
        ta_dcm_to_euler(&c, &psi, &theta, &gamma);
        /* pitch from atan2 (not asin): full precision up to 80 deg, yaw and roll 1/cos(theta) */
        assert_close(theta, cases[i][1] * DEG, 4 * TA_TEST_TOL);
        assert_close(psi, cases[i][0] * DEG, 40 * TA_TEST_TOL);
        assert_close(gamma, cases[i][2] * DEG, 40 * TA_TEST_TOL);
    }
}

static void test_rotvec(void **state)
{
    const double vecs[][3] = {{1e-9, -2e-9, 3e-9}, {0.1, -0.2, 0.3}, {1.0, 0.5, -2.0}};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof vecs / sizeof vecs[0]; ++i) {
        ta_real phi[3], back[3];
        ta_mat3 c;
        int k;
        for (k = 0; k < 3; ++k) {
            phi[k] = TA_R(vecs[i][k]);
        }
        ta_rotvec_to_dcm(phi, &c);
        ta_dcm_to_rotvec(&c, back);
        for (k = 0; k < 3; ++k) {
            assert_close(back[k], phi[k], 4 * TA_TEST_TOL * (1.0 + fabs((double)phi[k])));
        }
    }
    {
        /* a rotation about Up by psi equals Rz(psi) */
        const ta_real phi[3] = {0, 0, TA_R(0.7)};
        ta_mat3 c, rz;
        int r, k;
        ta_rotvec_to_dcm(phi, &c);
        ta_euler_to_dcm(TA_R(0.7), 0, 0, &rz);
        for (r = 0; r < 3; ++r) {
            for (k = 0; k < 3; ++k) {
                assert_close(c.m[r][k], rz.m[r][k], TA_TEST_TOL);
            }
        }
    }
}

static void test_wrap(void **state)
{
    (void)state;
    assert_close(ta_wrap_pi(TA_R(3.5)), 3.5 - 2 * 3.14159265358979323846, TA_TEST_TOL);
    assert_close(ta_wrap_pi(TA_R(-3.5)), -3.5 + 2 * 3.14159265358979323846, TA_TEST_TOL);
    assert_close(ta_wrap_pi(TA_R(1.0)), 1.0, TA_TEST_TOL);
    assert_true((double)ta_wrap_pi(TA_PI) > 3.0);
    assert_true((double)ta_wrap_pi(-TA_PI) > 3.0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_heading_east),      cmocka_unit_test(test_pitch_roll_signs),
        cmocka_unit_test(test_level_misalignment), cmocka_unit_test(test_first_order_eq5),
        cmocka_unit_test(test_round_trip),        cmocka_unit_test(test_rotvec),
        cmocka_unit_test(test_wrap),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
