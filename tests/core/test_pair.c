/*
 * The pairing module (twinalign/pair.h) on its own: exact tags, interpolation, the span rule,
 * waiting, the queue limit, reset and flush, with the counters. The bus layer's tests
 * (test_bus.c) run it again behind CAN frames, the runner's (test_runner.py) behind CSVs.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "test_util.h"
#include "twinalign/pair.h"

static ta_timed_sample at(int64_t t_us, ta_real vel_e)
{
    ta_timed_sample e;
    memset(&e, 0, sizeof e);
    e.t_us = t_us;
    e.s.lat = TA_R(0.7);
    e.s.vel[0] = vel_e;
    e.s.heading = TA_R(1e-6) * (ta_real)t_us; /* a slow turn: 1 rad/s */
    return e;
}

static void push(ta_pair *p, int ins, int64_t t_us, ta_real v)
{
    const ta_timed_sample e = at(t_us, v);
    assert_int_equal(ta_pair_push(p, ins, &e), TA_OK);
}

static void test_exact_interpolated_and_span(void **state)
{
    ta_pair p;
    ta_epoch e;
    (void)state;
    assert_int_equal(ta_pair_init(&p, 20000), TA_OK);
    push(&p, 1, 0, 0);
    push(&p, 1, 10000, 10);
    push(&p, 0, 10001, 1);                        /* within 1 us: INS2's own epoch */
    assert_int_equal(ta_pair_next(&p, &e), 1);
    assert_true(e.t_us == 10001 && e.ins2.vel[0] == 10 && e.ins1.vel[0] == 1);
    assert_int_equal(ta_pair_next(&p, &e), 0);
    push(&p, 0, 12500, 1);                         /* waits: INS2 has not passed it */
    assert_int_equal(ta_pair_next(&p, &e), 0);
    assert_int_equal(ta_pair_waiting(&p), 1);
    assert_true(ta_pair_waiting_t(&p, 0) == 12500 && ta_pair_waiting_t(&p, 1) == 0);
    push(&p, 1, 20000, 20);
    assert_int_equal(ta_pair_next(&p, &e), 1);
    assert_close(e.ins2.vel[0], 12.5, 1e-4);       /* linear in velocity */
    assert_close(e.ins2.heading, 0.0125, 1e-5);    /* on the rotation for attitude */
    push(&p, 1, 60000, 60);                        /* 40 ms silence: beyond the 20 ms span */
    push(&p, 0, 40000, 1);
    assert_int_equal(ta_pair_next(&p, &e), 0);
    assert_int_equal(ta_pair_waiting(&p), 0);
    assert_int_equal(p.count.paired, 2);
    assert_int_equal(p.count.interpolated, 1);
    assert_int_equal(p.count.unpaired, 1);
}

static void test_queue_reset_flush_and_errors(void **state)
{
    ta_pair p;
    ta_epoch e;
    int i;
    (void)state;
    assert_int_equal(ta_pair_init(&p, 0), TA_ERR_ARG);
    assert_int_equal(ta_pair_init(NULL, 1), TA_ERR_ARG);
    assert_int_equal(ta_pair_init(&p, 20000), TA_OK);
    for (i = 0; i < TA_PAIR_QUEUE + 3; ++i) {      /* no INS2 yet: the oldest go */
        push(&p, 0, 5000 * i, 0);
    }
    assert_int_equal(ta_pair_waiting(&p), TA_PAIR_QUEUE);
    assert_int_equal(p.count.unpaired, 3);
    assert_true(ta_pair_waiting_t(&p, 0) == 15000);
    ta_pair_reset(&p);                             /* a clock restart: all waiting ones lost */
    assert_int_equal(p.count.unpaired, 3 + TA_PAIR_QUEUE);
    push(&p, 1, 10000, 0);
    push(&p, 0, 3000, 0);                          /* before INS2's first epoch: cannot bracket */
    assert_int_equal(ta_pair_next(&p, &e), 0);
    assert_int_equal(p.count.unpaired, 4 + TA_PAIR_QUEUE);
    push(&p, 0, 12000, 0);                         /* after it: waits for the next one */
    assert_int_equal(ta_pair_next(&p, &e), 0);
    assert_int_equal(ta_pair_waiting(&p), 1);
    push(&p, 1, 15000, 0);
    assert_int_equal(ta_pair_next(&p, &e), 1);
    assert_true(e.t_us == 12000);
    push(&p, 0, 19000, 0);
    ta_pair_flush(&p);                             /* the end of the input */
    assert_int_equal(ta_pair_waiting(&p), 0);
    assert_int_equal(p.count.unpaired, 5 + TA_PAIR_QUEUE);
    assert_int_equal(p.count.paired, 1);
    assert_int_equal(ta_pair_next(NULL, &e), -1);
    assert_int_equal(ta_pair_next(&p, NULL), -1);
    assert_int_equal(ta_pair_push(&p, 2, NULL), TA_ERR_ARG);
    ta_pair_reset(NULL);
    ta_pair_flush(NULL);
    assert_int_equal(ta_pair_waiting(NULL), 0);
}

/* The vehicle's yaw at true time t [s]: turning back and forth (the coarse search needs it). */
static void yawing(double t, double still, ta_timed_sample *e)
{
    const double yaw = still ? 0.3 : 0.3 + 0.3 * sin(0.5 * t) + 0.2 * sin(1.3 * t);
    memset(&e->s, 0, sizeof e->s);
    e->s.lat = TA_R(0.7);
    e->s.alt = 50;
    e->s.heading = TA_R(yaw);
    e->s.vel[0] = TA_R(still ? 0.0 : 10 * sin(yaw));
    e->s.vel[1] = TA_R(still ? 0.0 : 10 * cos(yaw));
}

/* The range the coarse search looks over: +-0.5 s, or +-0.1 s with TA_TIME_SHIFT narrow. */
#define RANGE_US ((int64_t)TA_COARSE_LAGS * TA_COARSE_BIN_US)

/* INS2 300 ms late (its record tagged t is of t - 0.3 s) and -120 ms (60 and -50 ms within a
 * narrow range): the coarse search finds it, the shift follows, the paired INS2 is then of
 * INS1's time; a still vehicle never decides. */
static void test_coarse_search_finds_the_offset(void **state)
{
    static ta_pair p;
    static const int64_t offsets[2] = {RANGE_US >= 500000 ? 300000 : RANGE_US * 6 / 10,
                                       RANGE_US >= 500000 ? -120000 : -RANGE_US / 2};
    ta_config c;
    ta_epoch out;
    int j, k, n;
    (void)state;
    ta_config_default(&c);
    for (j = 0; j < 2; ++j) {
        double worst = 0;
        assert_int_equal(ta_pair_init(&p, 20000), TA_OK);
        assert_int_equal(ta_pair_time_config(&p, &c), TA_OK);
        assert_int_equal(ta_pair_coarse_state(&p), TA_COARSE_SEARCHING);
        n = 0;
        for (k = 0; k < 8000; ++k) {          /* 40 s at 200 Hz, pushed in tag order */
            ta_timed_sample a, b;
            const int64_t t = (int64_t)k * 5000;
            yawing((double)t * 1e-6, 0, &a);
            yawing((double)(t - offsets[j]) * 1e-6, 0, &b);
            a.t_us = b.t_us = t;
            assert_int_equal(ta_pair_push(&p, 1, &b), TA_OK);
            assert_int_equal(ta_pair_push(&p, 0, &a), TA_OK);
            while (ta_pair_next(&p, &out) > 0) {
                if (ta_pair_coarse_state(&p) == TA_COARSE_FOUND && out.ins2_shift_us != 0) {
                    double d = fmod(fabs((double)(out.ins2.heading - out.ins1.heading)), 2 * 3.14159265358979323846);
                    d = d > 3.14159265358979323846 ? 2 * 3.14159265358979323846 - d : d;
                    worst = d > worst ? d : worst;
                    ++n;
                }
            }
        }
        print_message("offset %ld us: found %ld us, shift %ld, %d epochs after, worst heading %.2e rad\n",
                      (long)offsets[j], (long)ta_pair_coarse_offset(&p), (long)ta_pair_shift(&p), n, worst);
        assert_int_equal(ta_pair_coarse_state(&p), TA_COARSE_FOUND);
        assert_true(llabs(ta_pair_coarse_offset(&p) - offsets[j]) <= 5000);   /* within 5 ms */
        assert_true(ta_pair_shift(&p) == ta_pair_coarse_offset(&p));
        assert_true(n > 4000);
        assert_true(worst < 0.005 * 0.8);    /* yaw rate <= 0.41 rad/s: 5 ms of it at most */
    }
    /* a vehicle that does not move: nothing to align by */
    assert_int_equal(ta_pair_init(&p, 20000), TA_OK);
    assert_int_equal(ta_pair_time_config(&p, &c), TA_OK);
    for (k = 0; k < 8000; ++k) {
        ta_timed_sample a, b;
        yawing(0.005 * k, 1, &a);
        b = a;
        a.t_us = b.t_us = (int64_t)k * 5000;
        (void)ta_pair_push(&p, 1, &b);
        (void)ta_pair_push(&p, 0, &a);
        while (ta_pair_next(&p, &out) > 0) {
        }
    }
    assert_int_equal(ta_pair_coarse_state(&p), TA_COARSE_SEARCHING);
    assert_true(ta_pair_shift(&p) == 0);
    /* a known offset: no search, the configured shift */
    c.time_offset_ms = TA_R(12.5);
    c.time_offset_sigma_ms = 0;
    assert_int_equal(ta_pair_time_config(&p, &c), TA_OK);
    assert_int_equal(ta_pair_coarse_state(&p), TA_COARSE_OFF);
    assert_true(ta_pair_shift(&p) == 12500);
    assert_int_equal(ta_pair_set_shift(&p, (int64_t)1 << 41), TA_ERR_ARG);
    assert_int_equal(ta_pair_time_config(NULL, &c), TA_ERR_ARG);
}

/* An offset beyond the range searched is never "found" at the range's edge: the search goes on
 * (the filter's status then says unaligned), the shift stays where it was. */
static void test_coarse_search_beyond_its_range_decides_nothing(void **state)
{
    static ta_pair p;
    const int64_t offset = 2 * RANGE_US;
    ta_config c;
    ta_epoch out;
    int k;
    (void)state;
    ta_config_default(&c);
    assert_int_equal(ta_pair_init(&p, 20000), TA_OK);
    assert_int_equal(ta_pair_time_config(&p, &c), TA_OK);
    for (k = 0; k < 8000; ++k) {
        ta_timed_sample a, b;
        const int64_t t = (int64_t)k * 5000;
        yawing((double)t * 1e-6, 0, &a);
        yawing((double)(t - offset) * 1e-6, 0, &b);
        a.t_us = b.t_us = t;
        assert_int_equal(ta_pair_push(&p, 1, &b), TA_OK);
        assert_int_equal(ta_pair_push(&p, 0, &a), TA_OK);
        while (ta_pair_next(&p, &out) > 0) {
        }
    }
    assert_int_equal(ta_pair_coarse_state(&p), TA_COARSE_SEARCHING);
    assert_true(ta_pair_shift(&p) == 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exact_interpolated_and_span),
        cmocka_unit_test(test_queue_reset_flush_and_errors),
        cmocka_unit_test(test_coarse_search_finds_the_offset),
        cmocka_unit_test(test_coarse_search_beyond_its_range_decides_nothing),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
