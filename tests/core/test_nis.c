/*
 * The consistency monitor (math/nis.c): the band, a window of innovations that fit their
 * variances passes, one whose variance is 3x what the filter says fails, gated updates count,
 * windows close on time and count only, and a time line that starts again opens a new one.
 */
#include "test_util.h"

#include <math.h>
#include <stdint.h>

#include "math/nis.h"

/* Standard normal deviates, deterministic (an LCG and Box-Muller). */
static double normal(uint64_t *s)
{
    double u1, u2;
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    u1 = ((double)(*s >> 11) + 1.0) / 9007199254740993.0;
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    u2 = (double)(*s >> 11) / 9007199254740992.0;
    return sqrt(-2.0 * log(u1)) * cos(6.283185307179586 * u2);
}

static void test_band(void **state)
{
    (void)state;
    assert_true((double)ta_nis_band(20) > 2.0);           /* few updates: a wide band */
    assert_true(ta_nis_band(20) > ta_nis_band(100));
    assert_close((double)ta_nis_band(5000), 1.5, 1e-6); /* many: the floor */
}

/* A window of n updates at 25 Hz x 5 scalars, their innovations var_ratio times s. */
static int window(ta_nis *m, uint64_t *seed, double var_ratio, int gated_every)
{
    int k, i, closed = 0;
    for (k = 0; k <= 250 && !closed; ++k) {   /* 10 s at 25 Hz, then the tick that closes */
        closed = ta_nis_tick(m, (int64_t)k * 40000, 10000000);
        for (i = 0; i < 5 && !closed; ++i) {
            const double s = 0.01;
            ta_nis_add(m, (ta_real)(sqrt(var_ratio * s) * normal(seed)), (ta_real)s,
                       gated_every > 0 && (k * 5 + i) % gated_every == 0);
        }
    }
    return closed;
}

static void test_fitting_innovations_pass(void **state)
{
    ta_nis m;
    uint64_t seed = 1;
    int w;
    (void)state;
    ta_nis_reset(&m);
    for (w = 0; w < 20; ++w) {
        assert_true(window(&m, &seed, 1.0, 0));
        assert_int_equal(m.verdict, 0);
        assert_close((double)m.mean, 1.0, 0.2);
        m.t0_us = TA_NIS_NONE; /* each window's time line from 0 again */
    }
}

static void test_too_large_innovations_fail(void **state)
{
    ta_nis m;
    uint64_t seed = 2;
    (void)state;
    ta_nis_reset(&m);
    assert_true(window(&m, &seed, 3.0, 0));
    assert_true(m.verdict & TA_NIS_OUT);
    assert_close((double)m.mean, 3.0, 0.4);
    assert_int_equal(m.verdict & TA_NIS_GATED, 0);
}

/* Innovations of the right size, but every fifth update gated (20 %): said; a gated update
 * reads at least as large as the gate, so a filter gating most of its data reads out of band. */
static void test_gated_updates_count(void **state)
{
    ta_nis m;
    uint64_t seed = 3;
    int i;
    (void)state;
    ta_nis_reset(&m);
    assert_true(window(&m, &seed, 1.0, 5));
    assert_true(m.verdict & TA_NIS_GATED);
    assert_close((double)m.gated_frac, 0.2, 0.01);
    ta_nis_reset(&m);
    (void)ta_nis_tick(&m, 0, 10000000);
    for (i = 0; i < 100; ++i) {
        ta_nis_add(&m, 1000, 1, 1);
    }
    assert_true(ta_nis_tick(&m, 10000000, 10000000));
    assert_close((double)m.mean, TA_NIS_CLIP, 1e-6);
    assert_int_equal(m.verdict, TA_NIS_OUT | TA_NIS_GATED);
}

/* The white noise learnt from first differences (the dual filter's batches): residuals of
 * 30 units rms on a ramp of 10 a step learn 900 within 10 %; a chain break keeps a jump of
 * 1e4 between batches out of it; used only within [r, r learn_max^2] and after
 * TA_NIS_WHITE_MIN differences. */
static void test_learns_white_noise_from_differences(void **state)
{
    ta_nis m;
    uint64_t seed = 5;
    ta_real r[3];
    int k, b, i;
    (void)state;
    ta_nis_reset(&m);
    assert_true(ta_nis_noise(&m, 4, 100) == 40000);  /* nothing learnt yet: the bound */
    for (b = 0; b < 200; ++b) {
        ta_nis_chain_break(&m);
        for (k = 0; k < 8; ++k) {
            for (i = 0; i < 3; ++i) {
                r[i] = (ta_real)(1e4 * b + 10.0 * k + 30.0 * normal(&seed));
            }
            ta_nis_diff1(&m, r, 3);
        }
    }
    assert_int_equal(m.white_n, TA_NIS_WHITE_N);
    assert_close((double)m.white, 900.0, 90.0);
    assert_close((double)ta_nis_noise(&m, 4, 100), (double)m.white, 1e-9);
    assert_true(ta_nis_noise(&m, 4, 10) == 400);       /* at most learn_max^2 r */
    assert_true(ta_nis_noise(&m, 2000, 100) == 2000);  /* never below the configured */
    assert_true(ta_nis_noise(&m, 4, 1) == 4);          /* learn_max 1: as configured */
}

/* Second differences with the corrections added back (transfer alignment): a drifting slave
 * error (a quadratic), a filter that takes 60 % of each residual out (post = 0.4 z), white
 * noise of 5 rms: 25 learnt within 10 %, whatever the filter's share. */
static void test_learns_white_noise_through_corrections(void **state)
{
    ta_nis m;
    uint64_t seed = 6;
    double slave = 0;   /* the slave's error */
    ta_real z[1], post[1];
    int k;
    (void)state;
    ta_nis_reset(&m);
    for (k = 0; k < 3000; ++k) {
        z[0] = (ta_real)(slave + 5.0 * normal(&seed));
        post[0] = (ta_real)(0.4 * (double)z[0]);
        slave -= (double)(z[0] - post[0]);   /* the correction fed back */
        slave += 0.05 + 1e-4 * k;            /* and the slave drifts on, ever faster */
        ta_nis_diff2(&m, z, post, 1);
    }
    assert_close((double)m.white, 25.0, 2.5);
}

/* A window closes only after its time and with TA_NIS_MIN_N updates; a time line that goes
 * back opens a new window there; a NaN innovation adds nothing. */
static void test_window_rules(void **state)
{
    ta_nis m;
    int i;
    (void)state;
    ta_nis_reset(&m);
    assert_int_equal(ta_nis_tick(&m, 5000000, 10000000), 0);  /* opens at 5 s */
    for (i = 0; i < (int)TA_NIS_MIN_N - 1; ++i) {
        ta_nis_add(&m, 1, 1, 0);
    }
    assert_int_equal(ta_nis_tick(&m, 14000000, 10000000), 0);  /* too soon */
    assert_int_equal(ta_nis_tick(&m, 16000000, 10000000), 0);  /* too few */
    ta_nis_add(&m, (ta_real)NAN, 1, 0);
    assert_true(m.sum == (ta_real)(TA_NIS_MIN_N - 1));
    assert_int_equal(ta_nis_tick(&m, 16000000, 10000000), 1);
    assert_true(m.t0_us == 16000000);
    assert_int_equal(ta_nis_tick(&m, 1000, 10000000), 0);       /* a new time line */
    assert_true(m.t0_us == 1000);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_band),
        cmocka_unit_test(test_fitting_innovations_pass),
        cmocka_unit_test(test_too_large_innovations_fail),
        cmocka_unit_test(test_gated_updates_count),
        cmocka_unit_test(test_window_rules),
        cmocka_unit_test(test_learns_white_noise_from_differences),
        cmocka_unit_test(test_learns_white_noise_through_corrections),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
