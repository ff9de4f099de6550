/*
 * The guide's contract (twinalign/guide.h): its configuration checks, the manoeuvres' motion,
 * the prediction against what the filter then does, the choice on drives whose answer is known
 * (straight on: a turn; converged: none), the predicted times, and TA_Guidance on the bus.
 */
#include "test_util.h"

#include <math.h>
#include <string.h>

#include "bus/generated/ta_can.h"
#include "guide/guide_internal.h"
#include "math/rotation.h"
#include "twinalign/bus.h"
#include "twinalign/guide.h"
#include "twinalign/twinalign.h"

static const double PI = 3.14159265358979323846;
static const double DEG = 3.14159265358979323846 / 180.0;
static const double MIS[3] = {0.1 * 3.14159265358979323846 / 180.0,
                              -0.05 * 3.14159265358979323846 / 180.0,
                              0.2 * 3.14159265358979323846 / 180.0};

static ta_filter filter;
static ta_guide guide;

/* 10 m/s; turning at turn_dps deg/s after t_turn (never if negative), or (turn_dps 0 and t_turn
 * 0) weaving: the heading swinging by +-34 deg every 20 s; INS2 = INS1 rotated by MIS, no
 * errors. */
static void make_epoch(int k, double t_turn, double turn_dps, ta_epoch *e)
{
    const double t = 0.005 * k;
    const double turned = t_turn == 0 && turn_dps == 0 ? 0.6 * sin(2 * PI * t / 20)
                          : t_turn >= 0 && t > t_turn ? turn_dps * DEG * (t - t_turn) : 0;
    const double heading = fmod(0.3 + turned + 2 * PI, 2 * PI);
    ta_mat3 c1, c21, c2;
    ta_real psi, th, ga;
    memset(e, 0, sizeof *e);
    e->t_us = (int64_t)k * 5000;
    e->ins1.lat = TA_R(0.7);
    e->ins1.lon = TA_R(2.0);
    e->ins1.alt = 100;
    e->ins1.vel[0] = TA_R(10 * sin(heading));
    e->ins1.vel[1] = TA_R(10 * cos(heading));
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

static void start(int hold_time_and_lever)
{
    ta_config c;
    ta_guide_config g;
    ta_config_default(&c);
    if (hold_time_and_lever) {
        c.time_offset_sigma_ms = 0;
        c.lever_sigma_m = 0;
    }
    assert_int_equal(ta_init(&filter, &c), TA_OK);
    ta_guide_config_default(&g);
    assert_int_equal(ta_guide_init(&guide, &g), TA_OK);
}

static void drive(int from, int to, double t_turn, double turn_dps)
{
    ta_epoch e;
    int k;
    for (k = from; k < to; ++k) {
        make_epoch(k, t_turn, turn_dps, &e);
        assert_true(ta_step(&filter, &e) >= 0);
        assert_int_equal(ta_guide_step(&guide, &filter, &e), TA_OK);
    }
}

static void test_config(void **state)
{
    ta_guide_config c;
    (void)state;
    ta_guide_config_default(&c);
    assert_int_equal(ta_guide_init(&guide, &c), TA_OK);
    assert_int_equal(ta_guide_init(NULL, &c), TA_ERR_ARG);
    assert_int_equal(ta_guide_init(&guide, NULL), TA_ERR_ARG);
    c.step_s = c.horizon_s;          /* a horizon of one step is no prediction */
    assert_int_equal(ta_guide_init(&guide, &c), TA_ERR_ARG);
    ta_guide_config_default(&c);
    c.turn_rate_dps = (ta_real)NAN;
    assert_int_equal(ta_guide_init(&guide, &c), TA_ERR_ARG);
    ta_guide_config_default(&c);
    c.manoeuvres = 1u << 9;          /* no such manoeuvre */
    assert_int_equal(ta_guide_init(&guide, &c), TA_ERR_ARG);
    ta_guide_config_default(&c);
    c.roll_deg = 0;
    assert_int_equal(ta_guide_init(&guide, &c), TA_ERR_ARG);
    assert_string_equal(ta_manoeuvre_name(TA_MAN_NONE), "none");
    assert_string_equal(ta_manoeuvre_name(TA_MAN_TURN), "turn");
    assert_string_equal(ta_manoeuvre_name(TA_MAN_DRIVE), "drive");
    assert_string_equal(ta_manoeuvre_name(99), "?");
    assert_int_equal(ta_guide_step(NULL, &filter, NULL), TA_ERR_ARG);
    assert_int_equal(ta_guide_get(&guide, 0, NULL), TA_ERR_ARG);
}

/* Nothing before the filter's first epoch: drive, every time -1, no cycle. */
static void test_before_the_first_epoch(void **state)
{
    ta_guidance o;
    ta_epoch e;
    int q;
    (void)state;
    start(0);
    make_epoch(0, -1, 0, &e);
    assert_int_equal(ta_guide_step(&guide, &filter, &e), TA_OK);
    assert_int_equal(ta_guide_get(&guide, 0, &o), TA_OK);
    assert_int_equal(o.next, TA_MAN_DRIVE);
    assert_int_equal(o.cycles, 0);
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        assert_true(o.eta_s[q] == -1);
    }
}

/* The manoeuvres' motion: a turn to the left first (psi grows), its acceleration to the left,
 * back on the heading it started at; a hill pitches up first; driving on keeps everything. */
static void test_manoeuvre_motion(void **state)
{
    ta_nav nav;
    ta_real acc[3], w[3];
    (void)state;
    start(0);
    guide.speed = 10;
    guide.heading = 0;   /* north */
    guide.lat = TA_R(0.7);
    guide.alt = 100;
    ta_guide_motion(&guide, TA_MAN_TURN - 1, 1, &nav, acc, w);
    assert_true(w[2] > 0);                      /* psi grows: to the left */
    assert_true(acc[0] < 0);                    /* heading north, left is west */
    assert_close(sqrt((double)(acc[0] * acc[0] + acc[1] * acc[1])), 10 * w[2], 1e-5); /* v w */
    assert_true(nav.vel[0] < 0 && nav.vel[1] > 0);
    ta_guide_motion(&guide, TA_MAN_TURN - 1, guide.cfg.horizon_s, &nav, acc, w);
    assert_close(nav.vel[0], 0, 1e-4);          /* back on its heading */
    ta_guide_motion(&guide, TA_MAN_CLIMB - 1, 1, &nav, acc, w);
    assert_true(nav.vel[2] > 0);                /* up the hill */
    ta_guide_motion(&guide, TA_MAN_ACCELERATE - 1, 1, &nav, acc, w);
    assert_true(acc[1] > 0 && nav.vel[1] > 10);
    ta_guide_motion(&guide, TA_MAN_DRIVE - 1, 7, &nav, acc, w);
    assert_close(acc[0], 0, 1e-9);
    assert_close(nav.vel[1], 10, 1e-5);
    assert_close(nav.f_n[2], 9.80, 0.01);
}

/* Straight on: dtheta and dgamma lack what only a turn (or a roll) gives: a turn is asked for
 * both, the present motion never gets there (-1). Then the turn asked is driven: what the
 * prediction said it would take (eta_asked) is what it takes, within a factor of 2. */
static void test_straight_asks_a_turn_and_the_turn_does_it(void **state)
{
    ta_guidance o;
    int q, k;
    double predicted;
    (void)state;
    start(1);
    drive(0, 200 * 40, -1, 0);
    assert_int_equal(ta_guide_get(&guide, 0, &o), TA_OK);
    assert_true(o.cycles >= 5);
    assert_int_equal(o.next, TA_MAN_TURN);
    assert_int_equal(o.best[0], TA_MAN_TURN);
    assert_int_equal(o.best[1], TA_MAN_TURN);
    assert_true(o.eta_s[0] == -1 && o.eta_s[1] == -1);
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        for (k = 0; k < TA_GUIDE_MANOEUVRES; ++k) {
            assert_true(o.gain[k][q] >= 0 && o.gain[k][q] < 2);
        }
    }
    assert_true(o.gain[TA_MAN_TURN - 1][0] > 1);        /* the turn would converge it */
    /* the horizontal accelerometer biases hide in the tilt until the body turns */
    assert_int_equal(o.best_bias[3], TA_MAN_TURN);
    assert_int_equal(o.best_bias[4], TA_MAN_TURN);
    assert_true(o.bias_gain[TA_MAN_TURN - 1][3] > TA_R(0.5) &&
                o.bias_gain[TA_MAN_DRIVE - 1][3] < TA_R(0.1));
    assert_true(o.gain[TA_MAN_DRIVE - 1][0] < TA_R(0.1)); /* driving on would not */
    predicted = (double)o.eta_asked_s[0];
    assert_true(predicted > 0 && predicted <= (double)guide.cfg.horizon_s);
    /* the turn, at the guide's rate (10 deg/s): how long until dtheta's sigma is there */
    for (k = 200 * 40; k < 200 * 80; ++k) {
        ta_estimate est;
        drive(k, k + 1, 40.0, 10.0);
        ta_get_estimate(&filter, &est);
        if (est.sigma[0] < filter.cfg.converged_sigma_arcsec * TA_ARCSEC) {
            break;
        }
    }
    {
        const double took = (k - 200 * 40 + 1) * 0.005;
        print_message("dtheta: predicted %.1f s by a turn, took %.2f s\n", predicted, took);
        assert_true(took <= 2 * predicted && took >= predicted / 2);
    }
}

/* A steady turn leaves dpsi where it was: its heading platform angle shows in the velocity only
 * through the centripetal acceleration, fixed in the body like an accelerometer bias; the guide
 * says a turn (the left and right one, whose acceleration changes side) and never at the
 * present motion. */
static void test_steady_turn_leaves_dpsi(void **state)
{
    ta_guidance o;
    ta_estimate est;
    (void)state;
    start(1);
    drive(0, 200 * 60, 1.0, 3.0);
    ta_get_estimate(&filter, &est);
    assert_int_equal(ta_guide_get(&guide, 0, &o), TA_OK);
    assert_int_equal(est.flags & 7u, 3u);
    assert_true(est.sigma[2] > 10 * filter.cfg.converged_sigma_arcsec * TA_ARCSEC);
    assert_true(o.eta_s[0] == 0 && o.eta_s[1] == 0 && o.eta_s[2] == -1);
    assert_int_equal(o.best[2], TA_MAN_TURN);
    assert_int_equal(o.next, TA_MAN_TURN);
}

/* Weaving, the time offset and the lever arm held: everything converges, the guide says none,
 * every predicted time 0. */
static void test_converged_says_none(void **state)
{
    ta_guidance o;
    ta_estimate est;
    (void)state;
    start(1);
    drive(0, 200 * 90, 0.0, 0.0);
    ta_get_estimate(&filter, &est);
    assert_int_equal(ta_guide_get(&guide, 0, &o), TA_OK);
    assert_int_equal(est.flags & 7u, 7u);
    assert_int_equal(o.next, TA_MAN_NONE);
    assert_true(o.eta_s[0] == 0 && o.eta_s[1] == 0 && o.eta_s[2] == 0);
    assert_true(o.best[0] == TA_MAN_NONE && o.best[2] == TA_MAN_NONE);
}

/* The guide reads the filter, never changes it: the same drive with and without it gives the
 * same state, byte for byte. */
static void test_reads_only(void **state)
{
    static ta_filter other;
    ta_epoch e;
    ta_config c;
    int k;
    (void)state;
    start(0);
    ta_config_default(&c);
    assert_int_equal(ta_init(&other, &c), TA_OK);
    for (k = 0; k < 200 * 12; ++k) {
        make_epoch(k, 5.0, 3.0, &e);
        assert_true(ta_step(&filter, &e) >= 0);
        assert_true(ta_step(&other, &e) >= 0);
        assert_int_equal(ta_guide_step(&guide, &filter, &e), TA_OK);
    }
    assert_memory_equal(filter.x, other.x, sizeof filter.x);
    assert_memory_equal(&filter.cov, &other.cov, sizeof filter.cov);
}

/* Read at the estimate's flags: what is flagged converged reads so at once; all flagged is none. */
static void test_read_at_the_flags(void **state)
{
    ta_guidance o;
    const uint32_t all = TA_FLAG_CONV_THETA | TA_FLAG_CONV_GAMMA | TA_FLAG_CONV_PSI |
                         TA_FLAG_CONV_TIME | TA_FLAG_CONV_LEVER | TA_FLAG_HEALTHY;
    (void)state;
    start(0);
    drive(0, 200 * 30, -1, 0);
    assert_int_equal(ta_guide_get(&guide, TA_FLAG_CONV_THETA | TA_FLAG_HEALTHY, &o), TA_OK);
    assert_true(o.eta_s[0] == 0 && o.best[0] == TA_MAN_NONE && o.eta_s[1] != 0);
    assert_int_equal(o.next, TA_MAN_TURN);
    assert_int_equal(ta_guide_get(&guide, all, &o), TA_OK);
    assert_int_equal(o.next, TA_MAN_NONE);
    assert_int_equal(ta_guide_get(&guide, all & ~TA_FLAG_CONV_LEVER, &o), TA_OK);
    assert_int_equal(o.next, TA_MAN_TURN);     /* the lever arm is estimated: not yet none */
}

/* A new time line (an earlier tag) starts the rates anew rather than reading a negative span. */
static void test_new_time_line(void **state)
{
    ta_guidance o;
    ta_epoch e;
    (void)state;
    start(1);
    drive(0, 200 * 20, -1, 0);
    make_epoch(10, -1, 0, &e);
    assert_int_equal(ta_guide_step(&guide, &filter, &e), TA_OK);
    assert_int_equal(ta_guide_get(&guide, 0, &o), TA_OK);
    assert_true(o.eta_s[0] == -1);
}

/* On the bus: TA_Guidance with every status once attached; none without; not with transfer. */
static void test_on_the_bus(void **state)
{
    static ta_bus bus;
    ta_bus_config bc;
    ta_config fc;
    ta_guide_config gc;
    ta_can_frame out[TA_BUS_MAX_OUT];
    int n, i, seen = 0;
    (void)state;
    ta_bus_config_default(&bc);
    ta_config_default(&fc);
    ta_guide_config_default(&gc);
    bc.profile[1] = TA_PROFILE_IMU;
    assert_int_equal(ta_bus_init(&bus, &bc, &fc), TA_OK);
    assert_int_equal(ta_bus_attach_guide(&bus, &guide, &gc), TA_ERR_ARG);
    ta_bus_config_default(&bc);
    assert_int_equal(ta_bus_init(&bus, &bc, &fc), TA_OK);
    assert_int_equal(ta_bus_attach_guide(NULL, &guide, &gc), TA_ERR_ARG);
    n = ta_bus_poll(&bus, 2000000, out);
    for (i = 0; i < n; ++i) {
        assert_true(out[i].id != bc.out_base + 9);     /* not attached: not sent */
    }
    assert_int_equal(ta_bus_attach_guide(&bus, &guide, &gc), TA_OK);
    n = ta_bus_poll(&bus, 4000000, out);
    for (i = 0; i < n; ++i) {
        if (out[i].id == bc.out_base + 9) {
            struct ta_can_ta_guidance_t m;
            assert_int_equal(ta_can_ta_guidance_unpack(&m, out[i].data, 8), 0);
            assert_int_equal(m.guidance_valid, 0);      /* no epoch yet: no prediction */
            assert_int_equal(m.next_manoeuvre, TA_MAN_DRIVE);
            assert_int_equal(m.eta_d_theta, -1);
            ++seen;
        }
    }
    assert_int_equal(seen, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_config),
        cmocka_unit_test(test_before_the_first_epoch),
        cmocka_unit_test(test_manoeuvre_motion),
        cmocka_unit_test(test_straight_asks_a_turn_and_the_turn_does_it),
        cmocka_unit_test(test_steady_turn_leaves_dpsi),
        cmocka_unit_test(test_converged_says_none),
        cmocka_unit_test(test_reads_only),
        cmocka_unit_test(test_read_at_the_flags),
        cmocka_unit_test(test_new_time_line),
        cmocka_unit_test(test_on_the_bus),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
