/*
 * 10^6 filter steps on the simulated paper scenario (looped, time shifted): the covariance
 * stays symmetric positive definite, the factors finite, the filter healthy. In float this is
 * what the UD factorisation is for. Usage: test_paper_long_<scalar> DATA_DIR (ins1/ins2.csv).
 */
#include "test_util.h"

#include <stdlib.h>
#include <string.h>

#include "ins_csv.h"
#include "twinalign/twinalign.h"
#include "math/ud.h"

static const char *data_dir;

/* P = U D U^T rebuilt in double from the factors (in float too: rebuilding in float would
 * add its own round-off), then Cholesky: 0 if positive definite. */
static int not_pd(const ta_filter *f, double *min_pivot_rel)
{
    double pr[TA_NX][TA_NX], l[TA_NX][TA_NX];
    int i, j, k;
    *min_pivot_rel = 1e300;
    for (i = 0; i < TA_NX; ++i) {
        if (!(f->cov.d[i] > 0)) {
            return 1;
        }
        for (j = 0; j < TA_NX; ++j) {
            double s = 0;
            for (k = i > j ? i : j; k < TA_NX; ++k) {
                s += (double)f->cov.ut[k][i] * (double)f->cov.d[k] * (double)f->cov.ut[k][j];
            }
            pr[i][j] = s;
        }
    }
    for (j = 0; j < TA_NX; ++j) {
        double s = (double)pr[j][j];
        for (k = 0; k < j; ++k) {
            s -= l[j][k] * l[j][k];
        }
        if (!(s > 0)) {
            return 1;
        }
        if (s / (double)pr[j][j] < *min_pivot_rel) {
            *min_pivot_rel = s / (double)pr[j][j];
        }
        l[j][j] = sqrt(s);
        for (i = j + 1; i < TA_NX; ++i) {
            double t = (double)pr[i][j];
            for (k = 0; k < j; ++k) {
                t -= l[i][k] * l[j][k];
            }
            l[i][j] = t / l[j][j];
        }
    }
    return 0;
}

static void test_million_steps_stay_positive_definite(void **state)
{
    char p1[1024], p2[1024];
    ta_csv_reader r1, r2;
    ta_epoch *ep;
    size_t n = 0, cap = 150000, i;
    static ta_filter f;
    ta_config cfg;
    ta_estimate est;
    long steps = 0, checks = 0;
    int loop, bad = 0;
    double worst = 1e300, rel;
    (void)state;
    snprintf(p1, sizeof p1, "%s/ins1.csv", data_dir);
    snprintf(p2, sizeof p2, "%s/ins2.csv", data_dir);
    assert_int_equal(ta_csv_open(&r1, p1), 0);
    assert_int_equal(ta_csv_open(&r2, p2), 0);
    ep = calloc(cap, sizeof *ep);
    assert_non_null(ep);
    while (n < cap) {
        int64_t t2;
        if (ta_csv_next(&r1, &ep[n].t_us, &ep[n].ins1) != 1 || ta_csv_next(&r2, &t2, &ep[n].ins2) != 1) {
            break;
        }
        ++n;
    }
    ta_csv_close(&r1);
    ta_csv_close(&r2);
    assert_true(n > 100000);
    ta_config_default(&cfg);
    ta_init(&f, &cfg);
    for (loop = 0; steps < 1000000; ++loop) {
        const int64_t shift = (int64_t)loop * (ep[n - 1].t_us + 5000);
        for (i = 0; i < n && steps < 1000000; ++i) {
            ta_epoch e = ep[i];
            e.t_us += shift;
            assert_true(ta_step(&f, &e) >= 0);
            ++steps;
            if (steps % 997 == 0) {
                ++checks;
                bad += not_pd(&f, &rel);
                worst = rel < worst ? rel : worst;
            }
        }
    }
    ta_get_estimate(&f, &est);
    printf("%ld steps (%d passes), %ld checks, %d not positive definite, smallest relative "
           "Cholesky pivot %.3g; gated %lu, resets %lu, bounded %lu\n", steps, loop, checks, bad,
           worst, (unsigned long)est.count.gated, (unsigned long)est.count.resets,
           (unsigned long)est.count.bounded);
    printf("final estimate %.4f %.4f %.4f arcsec, sigma %.4f %.4f %.4f\n",
           (double)est.angle[0] * 206264.806, (double)est.angle[1] * 206264.806,
           (double)est.angle[2] * 206264.806, (double)est.sigma[0] * 206264.806,
           (double)est.sigma[1] * 206264.806, (double)est.sigma[2] * 206264.806);
    assert_int_equal(bad, 0);
    assert_true(est.flags & TA_FLAG_HEALTHY);
    for (i = 0; i < 3; ++i) {
        /* still calibrated: each wrap of the loop is an artificial restart of both INSs,
         * which the filter must survive (it re-opens the platform states), not a fair test
         * of accuracy (bench/accuracy.py is) */
        assert_close((double)est.angle[i] * 206264.806, 360.0, 2.0);
    }
    free(ep);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_million_steps_stay_positive_definite),
    };
    if (argc < 2) {
        fprintf(stderr, "usage: %s DATA_DIR\n", argv[0]);
        return 2;
    }
    data_dir = argv[1];
    return cmocka_run_group_tests(tests, NULL, NULL);
}
