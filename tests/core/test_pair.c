/*
 * The pairing module (twinalign/pair.h) on its own: exact tags, interpolation, the span rule,
 * waiting, the queue limit, reset and flush, with the counters. The bus layer's tests
 * (test_bus.c) run it again behind CAN frames, the runner's (test_runner.py) behind CSVs.
 */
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

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exact_interpolated_and_span),
        cmocka_unit_test(test_queue_reset_flush_and_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
