/* The UD algorithms against the covariance-form equations they replace (dense, double). */
#include "test_util.h"

#include <string.h>

#include "math/ud.h"

static unsigned long lcg = 12345;
static double rnd(void)
{
    lcg = lcg * 6364136223846793005ul + 1442695040888963407ul;
    return (double)((lcg >> 11) & 0xFFFFFFFFFFFFul) / (double)0xFFFFFFFFFFFFul - 0.5;
}

/* A random positive definite covariance as factors, with spread-out scales. */
static void random_ud(ta_ud *p)
{
    int i, j;
    memset(p, 0, sizeof *p);
    for (j = 0; j < TA_NX; ++j) {
        for (i = 0; i < j; ++i) {
            p->ut[j][i] = TA_R(rnd());
        }
        p->ut[j][j] = 1;
        p->d[j] = TA_R(0.1 + rnd() + 0.5);
    }
}

static void dense(const ta_ud *p, double out[TA_NX][TA_NX])
{
    ta_real c[TA_NX][TA_NX];
    int i, j;
    ta_ud_to_cov(p, c);
    for (i = 0; i < TA_NX; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            out[i][j] = (double)c[i][j];
        }
    }
}

static void assert_cov_close(double a[TA_NX][TA_NX], double b[TA_NX][TA_NX], double tol)
{
    int i, j;
    for (i = 0; i < TA_NX; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            assert_close(a[i][j], b[i][j], tol * (1 + fabs(b[i][j])));
        }
    }
}

static void test_time_update(void **state)
{
    ta_ud p;
    static ta_sparse F;
    static ta_work wk;
    ta_real qdt[TA_NY];
    double P[TA_NX][TA_NX], Phi[TA_NX][TA_NX], T[TA_NX][TA_NX], want[TA_NX][TA_NX], got[TA_NX][TA_NX];
    const double dt = 0.05;
    int i, j, k;
    (void)state;
    random_ud(&p);
    dense(&p, P);
    F.n = 0;
    for (i = 0; i < TA_NY; ++i) {              /* dense-ish random dynamics in the head rows */
        for (j = 0; j < TA_NX; ++j) {
            if ((i + 2 * j) % 3 != 0 && F.n < TA_F_MAX) {
                F.row[F.n] = (uint8_t)i;
                F.col[F.n] = (uint8_t)j;
                F.val[F.n] = TA_R(2 * rnd());
                F.n++;
            }
        }
        qdt[i] = (i == 5) ? 0 : TA_R(0.01 * (1 + i));   /* one state without noise */
    }
    for (i = 0; i < TA_NX; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            Phi[i][j] = (i == j);
        }
    }
    {
        double Fd[TA_NX][TA_NX];     /* Phi = I + dt F + dt^2/2 F^2 */
        memset(Fd, 0, sizeof Fd);
        for (k = 0; k < F.n; ++k) {
            Fd[F.row[k]][F.col[k]] += (double)F.val[k];
        }
        for (i = 0; i < TA_NX; ++i) {
            for (j = 0; j < TA_NX; ++j) {
                double f2 = 0;
                int m;
                for (m = 0; m < TA_NX; ++m) {
                    f2 += Fd[i][m] * Fd[m][j];
                }
                Phi[i][j] += dt * Fd[i][j] + 0.5 * dt * dt * f2;
            }
        }
    }
    for (i = 0; i < TA_NX; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            T[i][j] = 0;
            for (k = 0; k < TA_NX; ++k) {
                T[i][j] += Phi[i][k] * P[k][j];
            }
        }
    }
    for (i = 0; i < TA_NX; ++i) {
        for (j = 0; j < TA_NX; ++j) {
            want[i][j] = (i == j && i < TA_NY) ? (double)qdt[i] : 0;
            for (k = 0; k < TA_NX; ++k) {
                want[i][j] += T[i][k] * Phi[j][k];
            }
        }
    }
    ta_ud_time_update(&p, &wk, &F, TA_R(dt), qdt);
    dense(&p, got);
    assert_cov_close(got, want, 100 * TA_TEST_TOL);
    for (j = 0; j < TA_NX; ++j) {
        assert_true(p.d[j] > 0);
        assert_close(p.ut[j][j], 1.0, 0.0);
    }
}

static void test_bierman_equals_kalman(void **state)
{
    ta_ud p;
    ta_ud_meas z;
    ta_real k[TA_NX];
    const int idx[3] = {2, 7, 13};
    const ta_real val[3] = {TA_R(-0.7), TA_R(1.3), TA_R(0.4)};
    const ta_real r = TA_R(0.3);
    double P[TA_NX][TA_NX], got[TA_NX][TA_NX], u[TA_NX], s = (double)r, want;
    int i, j, a;
    (void)state;
    random_ud(&p);
    dense(&p, P);
    for (i = 0; i < TA_NX; ++i) {
        u[i] = 0;
        for (a = 0; a < 3; ++a) {
            u[i] += P[i][idx[a]] * (double)val[a];
        }
    }
    for (a = 0; a < 3; ++a) {
        s += (double)val[a] * u[idx[a]];
    }
    assert_close(ta_ud_prepare(&p, idx, val, 3, r, &z), s, 100 * TA_TEST_TOL * s);
    assert_close(ta_ud_update(&p, &z, k), s, 100 * TA_TEST_TOL * s);
    dense(&p, got);
    for (i = 0; i < TA_NX; ++i) {
        assert_close(k[i], u[i] / s, 100 * TA_TEST_TOL);
        for (j = 0; j < TA_NX; ++j) {
            want = P[i][j] - u[i] * u[j] / s;
            assert_close(got[i][j], want, 200 * TA_TEST_TOL * (1 + fabs(want)));
        }
    }
}

static void test_add_variance_and_scale(void **state)
{
    ta_ud p;
    double P[TA_NX][TA_NX], got[TA_NX][TA_NX];
    const double s = 0.3;
    int i, j;
    (void)state;
    random_ud(&p);
    dense(&p, P);
    ta_ud_add_variance(&p, 9, TA_R(0.25));
    P[9][9] += 0.25;
    dense(&p, got);
    assert_cov_close(got, P, 100 * TA_TEST_TOL);
    ta_ud_scale_state(&p, 4, TA_R(s));
    for (i = 0; i < TA_NX; ++i) {
        P[i][4] *= s;
        P[4][i] *= s;
    }
    dense(&p, got);
    assert_cov_close(got, P, 100 * TA_TEST_TOL);
    for (j = 0; j < TA_NX; ++j) {
        assert_close(ta_ud_element(&p, 4, j), P[4][j], 100 * TA_TEST_TOL * (1 + fabs(P[4][j])));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_time_update),
        cmocka_unit_test(test_bierman_equals_kalman),
        cmocka_unit_test(test_add_variance_and_scale),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
