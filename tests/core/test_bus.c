/*
 * The bus layer (twinalign/bus.h): INS frames in, paired epochs through the filter, output
 * frames out. Every assembly edge case of the contract, interpolation against exact values,
 * the output schedule and its rolling counters, and the bus load of the traffic it handles.
 */
#include "test_util.h"

#include <stdint.h>
#include <string.h>

#include "bus/can_codec.h"
#include "bus/generated/ta_can.h"
#include "twinalign/bus.h"

#define PERIOD_US 5000
#define DEG (3.14159265358979323846 / 180.0)
#define ARCSEC (DEG / 3600.0)

static ta_bus bus;        /* large: static, as a firmware would hold it */
static ta_can_frame out[TA_BUS_MAX_OUT];

/* A smooth drive in closed form: heading turns at 3 deg/s, velocity changes linearly, so
 * that linear (velocity) and on-the-rotation (attitude) interpolation are exact. */
static void truth(double t, ta_ins_sample *s)
{
    /* position consistent with the velocity (radii at the start: the drive is 60 m long) */
    const double e2 = 6.69437999014132e-3, sl = sin(0.7), w = 1 - e2 * sl * sl;
    const double rm = 6378137.0 * (1 - e2) / (w * sqrt(w)), rn = 6378137.0 / sqrt(w);
    s->lat = (ta_real)(0.7 + (5.0 * t - 0.125 * t * t) / (rm + 100.0));
    s->lon = (ta_real)(2.0 + (10.0 * t + 0.25 * t * t) / ((rn + 100.0) * cos(0.7)));
    s->alt = (ta_real)(100.0 + 0.005 * t * t);
    s->vel[0] = (ta_real)(10.0 + 0.5 * t);
    s->vel[1] = (ta_real)(5.0 - 0.25 * t);
    s->vel[2] = (ta_real)(0.01 * t);
    s->heading = (ta_real)((30.0 + 3.0 * t) * DEG);
    s->pitch = (ta_real)(2.0 * DEG);
    s->roll = (ta_real)(-1.0 * DEG);
}

/* The frames of one INS epoch, in the order the INS sends them. Returns how many. */
static int epoch_frames(int ins, uint8_t counter, uint64_t tag, const ta_ins_sample *s, int pos,
                        unsigned valid, ta_can_frame *f)
{
    ta_ins_part p[TA_BUS_MSGS];
    int i, n = pos ? 6 : 4;
    memset(p, 0, sizeof p);
    for (i = 0; i < TA_BUS_MSGS; ++i) {
        p[i].counter = counter;
    }
    p[0].flags = (uint8_t)(valid | (pos ? TA_VALID_POS : 0u));
    p[0].tag = tag;
    p[1].v[0] = s->heading;
    p[1].v[1] = s->pitch;
    p[2].v[0] = s->roll;
    p[2].v[1] = s->vel[0];
    p[3].v[0] = s->vel[1];
    p[3].v[1] = s->vel[2];
    p[4].v[0] = s->lat;
    p[4].v[1] = s->alt;
    p[5].v[0] = s->lon;
    for (i = 0; i < n; ++i) {
        memset(&f[i], 0, sizeof f[i]);
        f[i].id = bus.cfg.ins_base[ins] + (uint32_t)i;
        f[i].len = 8;
        f[i].flags = bus.cfg.extended ? TA_CAN_EXT : 0u;
        assert_int_equal(ta_codec_encode_ins(i, &p[i], f[i].data), 0);
    }
    return n;
}

#define VALID (TA_NAV_READY | TA_VALID_ATT | TA_VALID_VEL)

static int feed(const ta_can_frame *f, int n, int64_t rx)
{
    int i, total = 0;
    for (i = 0; i < n; ++i) {
        const int k = ta_bus_on_frame(&bus, &f[i], rx + i * 20, out);
        assert_true(k >= 0 && k <= TA_BUS_MAX_OUT);
        total += k;
    }
    return total;
}

/* Epoch k of INS ins at time tag t0 + k * period (+ offset), received at that time. */
static void send_epoch(int ins, int k, uint64_t t0, int64_t offset_us)
{
    ta_can_frame f[6];
    ta_ins_sample s;
    const int64_t t = (int64_t)k * PERIOD_US + offset_us;
    truth((double)t * 1e-6, &s);
    feed(f, epoch_frames(ins, (uint8_t)k, t0 + (uint64_t)t, &s, k % 4 == 0, VALID, f),
         (int64_t)1000000 + t);
}

static ta_epoch seen[64];
static ta_status seen_st[64];
static int n_seen;

static void record(void *user, const ta_filter *f, const ta_epoch *e, ta_status st)
{
    (void)user;
    (void)f;
    if (n_seen < 64) {
        seen[n_seen] = *e;
        seen_st[n_seen] = st;
    }
    ++n_seen;
}

static void start(const ta_bus_config *cfg)
{
    ta_bus_config c;
    ta_config fc;
    ta_bus_config_default(&c);
    if (cfg != NULL) {
        c = *cfg;
    }
    ta_config_default(&fc);
    assert_int_equal(ta_bus_init(&bus, &c, &fc), TA_OK);
    ta_bus_set_hook(&bus, record, NULL);
    n_seen = 0;
}

static void test_codec_round_trip_resolution_and_limits(void **state)
{
    const double lsb_att = 2.5e-6 * DEG, lsb_pos = 1e-7 * DEG;
    ta_ins_part p, q;
    uint8_t d[8];
    (void)state;
    memset(&p, 0, sizeof p);
    p.counter = 201;
    p.v[0] = (ta_real)(359.9999 * DEG); /* 20 LSBs below the end of the range */
    p.v[1] = (ta_real)(-89.9999975 * DEG); /* half an LSB inside */
    assert_int_equal(ta_codec_encode_ins(TA_MSG_ATTITUDE, &p, d), 0);
    assert_int_equal(ta_codec_decode_ins(TA_MSG_ATTITUDE, d, &q), 0);
    assert_int_equal(q.counter, 201);
    assert_close(q.v[0], p.v[0], 0.5 * lsb_att + 8 * TA_TEST_TOL);
    assert_close(q.v[1], p.v[1], 0.5 * lsb_att + 2 * TA_TEST_TOL);
    p.v[0] = (ta_real)(-0.4 * DEG); /* outside [0, 360]: saturated, reported */
    assert_int_equal(ta_codec_encode_ins(TA_MSG_ATTITUDE, &p, d), 1);
    assert_int_equal(ta_codec_decode_ins(TA_MSG_ATTITUDE, d, &q), 0);
    assert_close(q.v[0], 0.0, 1e-12);
    p.v[0] = (ta_real)(-179.9999 * DEG);
    p.v[1] = (ta_real)419.43035;
    assert_int_equal(ta_codec_encode_ins(TA_MSG_ROLL_VEL_E, &p, d), 0);
    assert_int_equal(ta_codec_decode_ins(TA_MSG_ROLL_VEL_E, d, &q), 0);
    assert_close(q.v[0], p.v[0], 0.5 * lsb_att + 8 * TA_TEST_TOL);
    assert_close(q.v[1], 419.43035, 2.5e-5 + 419.0 * TA_TEST_TOL);
    p.v[1] = (ta_real)419.44; /* beyond the 23-bit range */
    assert_int_equal(ta_codec_encode_ins(TA_MSG_ROLL_VEL_E, &p, d), 1);
    p.v[0] = (ta_real)(89.9999 * DEG);
    p.v[1] = (ta_real)-83886.08;
    assert_int_equal(ta_codec_encode_ins(TA_MSG_LAT_ALT, &p, d), 0);
    assert_int_equal(ta_codec_decode_ins(TA_MSG_LAT_ALT, d, &q), 0);
    assert_close(q.v[0], p.v[0], 0.5 * lsb_pos + 2 * TA_TEST_TOL);
    assert_close(q.v[1], -83886.08, 0.005 + 83886.0 * TA_TEST_TOL);
    p.tag = 0xFFFFFFFFFFFFull;
    p.flags = TA_NAV_READY | TA_VALID_POS;
    assert_int_equal(ta_codec_encode_ins(TA_MSG_TIME, &p, d), 0);
    assert_int_equal(ta_codec_decode_ins(TA_MSG_TIME, d, &q), 0);
    assert_true(q.tag == 0xFFFFFFFFFFFFull);
    assert_int_equal(q.flags, TA_NAV_READY | TA_VALID_POS);
    /* a raw pitch beyond 90 deg on the bus is refused by the generated range check */
    {
        struct ta_can_ins1_attitude_t m;
        memset(&m, 0, sizeof m);
        m.pitch = 36000001;
        (void)ta_can_ins1_attitude_pack(d, &m, 8);
        assert_int_equal(ta_codec_decode_ins(TA_MSG_ATTITUDE, d, &q), -1);
    }
}

static void test_output_encoding_limits(void **state)
{
    ta_out_values v;
    uint8_t d[8];
    struct ta_can_ta_estimate_t e;
    struct ta_can_ta_sigma_t s;
    (void)state;
    memset(&v, 0, sizeof v);
    v.angle[0] = (ta_real)(41943.03 * ARCSEC);
    v.angle[1] = (ta_real)(-1.235 * ARCSEC);
    v.flags = TA_FLAG_CONV_PSI | TA_FLAG_HEALTHY;
    assert_int_equal(ta_codec_encode_out(TA_OUT_ESTIMATE, &v, 0x1F, d), 0);
    assert_int_equal(ta_can_ta_estimate_unpack(&e, d, 8), 0);
    assert_int_equal(e.rolling_counter, 0xF);
    assert_int_equal(e.d_theta, 4194303);
    assert_true(e.d_gamma == -124 || e.d_gamma == -123); /* -1.235 at 0.01 LSB */
    assert_int_equal(e.conv_theta + 2 * e.conv_gamma + 4 * e.conv_psi + 8 * e.healthy, 12);
    v.angle[0] = (ta_real)(50000.0 * ARCSEC); /* beyond the range: saturated, counted */
    assert_int_equal(ta_codec_encode_out(TA_OUT_ESTIMATE, &v, 0, d), 1);
    assert_int_equal(ta_can_ta_estimate_unpack(&e, d, 8), 0);
    assert_int_equal(e.d_theta, 4194303);
    v.sigma[0] = (ta_real)(1e4 * ARCSEC);
    v.sigma[1] = (ta_real)(0.004 * ARCSEC);
    v.sigma[2] = (ta_real)(655.35 * ARCSEC);
    assert_int_equal(ta_codec_encode_out(TA_OUT_SIGMA, &v, 3, d), 1);
    assert_int_equal(ta_can_ta_sigma_unpack(&s, d, 8), 0);
    assert_int_equal(s.sigma_d_theta, 65535);
    assert_int_equal(s.sigma_d_gamma, 0);
    assert_int_equal(s.sigma_d_psi, 65535);
}

static void test_epochs_in_order_pair_exactly(void **state)
{
    int k;
    (void)state;
    start(NULL);
    for (k = 0; k < 40; ++k) {
        send_epoch(0, k, 5000000, 0);
        send_epoch(1, k, 5000000, 0);
    }
    assert_int_equal(bus.count.epochs[0], 40);
    assert_int_equal(bus.count.epochs[1], 40);
    assert_int_equal(bus.count.paired, 40);
    assert_int_equal(bus.count.interpolated, 0);
    assert_int_equal(bus.count.step_errors, 0);
    assert_int_equal(n_seen, 40);
    assert_true(seen[39].t_us == 5000000 + 39 * PERIOD_US);
    assert_int_equal(bus.filter.count.used, 40);
    assert_true(ta_bus_alive(&bus, 0) && ta_bus_alive(&bus, 1));
}

static void test_position_advanced_between_fixes(void **state)
{
    ta_ins_sample s;
    int k;
    (void)state;
    start(NULL);
    for (k = 0; k < 8; ++k) {
        send_epoch(0, k, 0, 0);
        send_epoch(1, k, 0, 0);
    }
    /* epoch 7 had no position frames: the last fix (epoch 4) advanced with the velocity */
    truth(7 * PERIOD_US * 1e-6, &s);
    assert_close(seen[7].ins1.lat, s.lat, 2e-9 + 8 * TA_TEST_TOL); /* 1 cm */
    assert_close(seen[7].ins1.lon, s.lon, 3e-9 + 16 * TA_TEST_TOL);
    assert_close(seen[7].ins1.alt, s.alt, 0.006 + 128 * TA_TEST_TOL);
    assert_int_equal(bus.count.no_position, 0);
}

static void test_no_position_before_first_fix(void **state)
{
    (void)state;
    start(NULL);
    send_epoch(0, 1, 0, 0); /* counter 1: no position frames */
    assert_int_equal(bus.count.no_position, 1);
    assert_int_equal(bus.count.epochs[0], 0);
}

static void test_frames_reordered_within_and_across_epochs(void **state)
{
    ta_can_frame a[6], b[6], mix[12];
    ta_ins_sample s;
    int na, nb;
    (void)state;
    start(NULL);
    truth(0, &s);
    na = epoch_frames(0, 10, 1000, &s, 1, VALID, a);
    truth(0.005, &s);
    nb = epoch_frames(0, 11, 6000, &s, 1, VALID, b);
    /* epoch 10 begins backwards (its time frame still to come), epoch 11 comes whole with its
     * time frame last, then the rest of epoch 10: 11 waits for 10, both leave in order */
    mix[0] = a[5];
    mix[1] = a[4];
    mix[2] = a[3];
    memcpy(mix + 3, b + 1, (size_t)(nb - 1) * sizeof *b);
    mix[3 + nb - 1] = b[0];
    mix[3 + nb] = a[2];
    mix[4 + nb] = a[1];
    mix[5 + nb] = a[0];
    feed(mix, na + nb, 100000);
    assert_int_equal(bus.count.epochs[0], 2);
    assert_int_equal(bus.count.late, 0);
    assert_true(ta_pair_waiting(&bus.pair) == 2 && ta_pair_waiting_t(&bus.pair, 0) == 1000 &&
                ta_pair_waiting_t(&bus.pair, 1) == 6000);
}

static void test_duplicates_dropped(void **state)
{
    ta_can_frame f[6];
    ta_ins_sample s;
    int n;
    (void)state;
    start(NULL);
    truth(0, &s);
    n = epoch_frames(0, 7, 0, &s, 1, VALID, f);
    feed(f, 3, 0);
    feed(f + 1, 1, 100); /* the attitude frame again, before completion */
    feed(f + 3, n - 3, 200);
    feed(f, n, 300);     /* the whole epoch again after completion */
    assert_int_equal(bus.count.epochs[0], 1);
    assert_int_equal(bus.count.duplicates, 1 + n);
}

static void test_incomplete_epoch_times_out(void **state)
{
    ta_can_frame f[6];
    ta_ins_sample s;
    int n;
    (void)state;
    start(NULL);
    truth(0, &s);
    n = epoch_frames(0, 3, 0, &s, 1, VALID, f);
    feed(f, 2, 0);
    feed(f + 3, n - 3, 100); /* RollVelE never comes */
    assert_int_equal(bus.count.incomplete, 0);
    assert_int_equal(ta_bus_poll(&bus, 19000, out), 0); /* status went out at the start */
    assert_int_equal(bus.count.incomplete, 0);
    (void)ta_bus_poll(&bus, 20101, out);
    assert_int_equal(bus.count.incomplete, 1);
    assert_int_equal(bus.count.epochs[0], 0);
    /* the late RollVelE now opens a fresh epoch, which times out in turn */
    feed(f + 2, 1, 20200);
    (void)ta_bus_poll(&bus, 60000, out);
    assert_int_equal(bus.count.incomplete, 2);
    assert_int_equal(bus.count.epochs[0], 0);
}

static void test_counter_and_time_tag_wrap(void **state)
{
    const uint64_t t0 = 0xFFFFFFFFFFFFull - 600 * PERIOD_US; /* the tag wraps at epoch 600 */
    int k;
    (void)state;
    start(NULL);
    for (k = 0; k < 1000; ++k) { /* the counter wraps 3 times */
        send_epoch(0, k, t0, 0);
        send_epoch(1, k, t0, 0);
    }
    assert_int_equal(bus.count.epochs[0], 1000);
    assert_int_equal(bus.count.paired, 1000);
    assert_int_equal(bus.count.late + bus.count.duplicates + bus.count.incomplete, 0);
    assert_int_equal(bus.count.step_errors, 0);
    assert_true(bus.filter.t_last_us == (int64_t)t0 + 999 * PERIOD_US);
}

static void test_wrong_layout_foreign_out_of_range_invalid(void **state)
{
    ta_can_frame f[6], g;
    ta_ins_sample s;
    int n;
    (void)state;
    start(NULL);
    truth(0, &s);
    n = epoch_frames(1, 0, 0, &s, 1, VALID, f);
    g = f[1];
    g.len = 7;
    feed(&g, 1, 0);
    g.len = 8;
    g.flags = TA_CAN_FD;
    feed(&g, 1, 0);
    g.flags = TA_CAN_RTR;
    feed(&g, 1, 0);
    assert_int_equal(bus.count.wrong_layout, 3);
    g.flags = TA_CAN_EXT; /* the same number as a 29-bit ID is not ours */
    feed(&g, 1, 0);
    g = f[1];
    g.id = 0x7FF;
    feed(&g, 1, 0);
    g.flags = TA_CAN_ERR;
    g.id = f[1].id;
    feed(&g, 1, 0);
    assert_int_equal(bus.count.foreign, 3);
    g = f[1];
    {
        struct ta_can_ins1_attitude_t m;
        assert_int_equal(ta_can_ins1_attitude_unpack(&m, g.data, 8), 0);
        m.pitch = 36000001; /* 90.0000025 deg */
        (void)ta_can_ins1_attitude_pack(g.data, &m, 8);
    }
    feed(&g, 1, 0);
    assert_int_equal(bus.count.out_of_range, 1);
    feed(f, n, 10);
    assert_int_equal(bus.count.epochs[1], 1);
    /* an INS that is not navigating: epoch counted invalid, not used */
    n = epoch_frames(1, 1, 5000, &s, 1, TA_VALID_ATT | TA_VALID_VEL, f);
    feed(f, n, 5000);
    assert_int_equal(bus.count.invalid, 1);
    assert_int_equal(bus.count.epochs[1], 1);
}

static void test_late_epoch_dropped(void **state)
{
    (void)state;
    start(NULL);
    send_epoch(0, 4, 0, 0);
    send_epoch(0, 5, 0, 0);
    send_epoch(0, 3, 0, 0); /* an older time tag after its successors: a replayed epoch */
    assert_int_equal(bus.count.epochs[0], 2);
    assert_int_equal(bus.count.late, 1);
}

static void test_ins_clock_restart_reanchors(void **state)
{
    int k;
    (void)state;
    start(NULL);
    for (k = 0; k < 300; ++k) { /* both INSs restart their clocks after 1 s */
        const uint64_t t0 = k < 200 ? 50000000u : (uint64_t)0 - 200 * PERIOD_US + 1000000u;
        send_epoch(0, k, t0, 0);
        send_epoch(1, k, t0, 0);
    }
    assert_int_equal(bus.count.clock_restarts, 2);
    assert_int_equal(bus.count.late, 0);
    assert_int_equal(bus.count.step_errors, 0);
    assert_int_equal(bus.count.paired, 299); /* INS1's first epoch of the new line is dropped */
    assert_int_equal(bus.count.unpaired, 1);  /* when INS2's restart empties the pairing */
    assert_int_equal(bus.filter.count.gaps, 1);
    assert_int_equal(bus.filter.count.resets, 1); /* one re-anchoring for both restarts */
    assert_true(bus.filter.t_last_us == 1000000 + 99 * PERIOD_US);
}

/* INS2 epochs offset by fractions of a period: INS2 at INS1's tag equals the truth there. */
static void offset_case(int64_t offset_us)
{
    int k, i;
    start(NULL);
    for (k = 0; k < 30; ++k) {
        send_epoch(0, k, 1000000, 0);
        send_epoch(1, k, 1000000, offset_us);
    }
    assert_true(n_seen >= 27);
    assert_int_equal(bus.count.interpolated, bus.count.paired);
    for (i = 0; i < n_seen; ++i) {
        ta_ins_sample s;
        truth((double)(seen[i].t_us - 1000000) * 1e-6, &s);
        /* quantisation on the bus: attitude 1.25e-6 deg, velocity 2.5e-5 m/s */
        assert_close(seen[i].ins2.heading, s.heading, 2.2e-8 + 16 * TA_TEST_TOL);
        assert_close(seen[i].ins2.pitch, s.pitch, 2.2e-8 + 2 * TA_TEST_TOL);
        assert_close(seen[i].ins2.roll, s.roll, 2.2e-8 + 2 * TA_TEST_TOL);
        assert_close(seen[i].ins2.vel[0], s.vel[0], 2.5e-5 + 16 * TA_TEST_TOL);
        assert_close(seen[i].ins2.vel[1], s.vel[1], 2.5e-5 + 16 * TA_TEST_TOL);
        assert_close(seen[i].ins2.vel[2], s.vel[2], 2.5e-5 + 16 * TA_TEST_TOL);
    }
}

static void test_interpolation_at_fractional_offsets(void **state)
{
    static const int64_t offsets[] = {-3750, -1000, -2, 250, 1300, 2500, 4990};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof offsets / sizeof offsets[0]; ++i) {
        offset_case(offsets[i]);
    }
    /* within 1 us the tags count as the same epoch: no interpolation */
    start(NULL);
    send_epoch(0, 0, 1000000, 0);
    send_epoch(1, 0, 1000000, 1);
    assert_int_equal(bus.count.paired, 1);
    assert_int_equal(bus.count.interpolated, 0);
}

static void test_stream_silence_holds_then_resumes(void **state)
{
    int k;
    (void)state;
    start(NULL);
    for (k = 0; k < 200; ++k) {
        send_epoch(0, k, 0, 0);
        if (k < 100 || k >= 140) { /* INS2 silent for 200 ms */
            send_epoch(1, k, 0, 0);
        }
        if (k == 109) { /* 50 ms after INS2's last epoch: still alive */
            assert_true(ta_bus_alive(&bus, 1));
        }
        if (k == 110) {
            assert_false(ta_bus_alive(&bus, 1));
            assert_true(ta_bus_alive(&bus, 0));
            assert_int_equal(bus.alive_sent, 1u); /* the status told the bus at once */
        }
    }
    assert_true(ta_bus_alive(&bus, 1));
    assert_int_equal(bus.count.paired, 160);
    assert_int_equal(bus.count.interpolated, 0); /* never across the silence */
    assert_int_equal(bus.count.unpaired, 40);
    assert_int_equal(bus.filter.count.gaps, 1);
    assert_int_equal(bus.count.step_errors, 0);
}

static void test_outputs_schedule_values_and_counters(void **state)
{
    ta_bus_config c;
    int k, n_est = 0, n_status = 0, i;
    uint8_t expect_rc = 0;
    (void)state;
    ta_bus_config_default(&c);
    c.out_base = 0x1F000000u;
    c.ins_base[0] = 0x1F000010u;
    c.ins_base[1] = 0x1F000020u;
    c.extended = 1;
    start(&c);
    for (k = 0; k < 400; ++k) { /* 2 s */
        ta_can_frame f[6];
        ta_ins_sample s;
        int ins;
        const int64_t t = (int64_t)k * PERIOD_US;
        truth((double)t * 1e-6, &s);
        for (ins = 0; ins < 2; ++ins) {
            const int n = epoch_frames(ins, (uint8_t)k, (uint64_t)t, &s, k % 4 == 0, VALID, f);
            int j;
            for (j = 0; j < n; ++j) {
                const int m = ta_bus_on_frame(&bus, &f[j], t + 20 * j, out);
                for (i = 0; i < m; ++i) {
                    assert_true(out[i].flags == TA_CAN_EXT && out[i].len == 8);
                    if (out[i].id == 0x1F000000u) {
                        struct ta_can_ta_estimate_t e;
                        ta_estimate est;
                        ta_get_estimate(&bus.filter, &est);
                        assert_int_equal(ta_can_ta_estimate_unpack(&e, out[i].data, 8), 0);
                        assert_int_equal(e.rolling_counter, expect_rc);
                        expect_rc = (uint8_t)((expect_rc + 1) & 15);
                        assert_close(e.d_theta * 0.01 * ARCSEC, est.angle[0], 0.005 * ARCSEC + 1e-9);
                        ++n_est;
                    } else if (out[i].id == 0x1F000003u) {
                        struct ta_can_ta_status_t st;
                        assert_int_equal(ta_can_ta_status_unpack(&st, out[i].data, 8), 0);
                        assert_int_equal(st.rolling_counter, n_status);
                        if (t >= 1000000) { /* the periodic one, after 1 s */
                            assert_true(st.ins1_alive && st.ins2_alive && st.healthy);
                            assert_int_equal(st.worst_latency, 13); /* 123 us, rounded up */
                            assert_int_equal(st.overrun, 1);
                        }
                        ++n_status;
                    } else {
                        assert_true(out[i].id >= 0x1F000001u && out[i].id <= 0x1F000008u);
                    }
                }
            }
        }
        if (k == 10) {
            ta_bus_report(&bus, TA_BUS_HOST_OVERRUN, 123);
        }
    }
    assert_int_equal(n_est, 20);   /* 10 Hz over 2 s */
    /* at the start, as INS1 and then INS2 come alive, and after 1 s */
    assert_int_equal(n_status, 4);
    /* the first group, before the first fusion (the time line's first epoch is not fused: it
     * has no rate), carries the prior sigmas (3600 arcsec), sent saturated at 655.35 */
    assert_int_equal(bus.count.encode_clamped, 3);
}

/* A host that falls behind (issue: frames lost on vcan under emulation): 2 s of traffic whose
 * receive times stall for 0.5 s at a time and then jump (a backlog read at once, a tick between
 * the frames with the present time). The estimate groups follow the INS time line: one per
 * 0.1 s of it, late but none dropped. Then INS2 goes silent: the estimate is held on the bus
 * every 0.1 s of receive time. */
static void test_outputs_follow_the_ins_time_line(void **state)
{
    int k, n_est = 0, i, m;
    int64_t rx = 0;
    (void)state;
    start(NULL);
    for (k = 0; k < 400; ++k) {
        ta_can_frame f[6];
        ta_ins_sample s;
        int ins;
        const int64_t t = (int64_t)k * PERIOD_US;
        truth((double)t * 1e-6, &s);
        if (k % 100 == 0) {
            rx = t + 450000;                       /* the backlog is read 0.45 s late */
            m = ta_bus_poll(&bus, rx + 50000, out); /* and a tick in between, later still */
            for (i = 0; i < m; ++i) {
                n_est += out[i].id == 0x180;
            }
        }
        for (ins = 0; ins < 2; ++ins) {
            const int n = epoch_frames(ins, (uint8_t)k, (uint64_t)t, &s, k % 4 == 0, VALID, f);
            int j;
            for (j = 0; j < n; ++j) {
                m = ta_bus_on_frame(&bus, &f[j], rx, out);
                for (i = 0; i < m; ++i) {
                    n_est += out[i].id == 0x180;
                }
            }
        }
    }
    assert_int_equal(bus.count.paired, 400);
    assert_true(n_est >= 20 && n_est <= 24); /* 20 on the INS time line, a hold at each stall */
    n_est = 0;
    for (k = 0; k < 10; ++k) {                 /* 1 s without epochs: held at 10 Hz */
        rx += 100000;
        m = ta_bus_poll(&bus, rx, out);
        for (i = 0; i < m; ++i) {
            n_est += out[i].id == 0x180;
        }
    }
    assert_true(n_est >= 9 && n_est <= 10);
}

/* Both INSs alive but INS2's clock jumps 10 s ahead: nothing pairs any more; the status says so
 * (Unpaired) within the stream timeout and at once, the estimate is held; when the tags meet
 * again the bit clears. */
static void test_unpaired_when_the_tags_do_not_meet(void **state)
{
    int k, i, m, first_unpaired = -1, cleared = 0;
    (void)state;
    start(NULL);
    for (k = 0; k < 600; ++k) {
        ta_can_frame f[6];
        ta_ins_sample s;
        int ins;
        const int64_t t = (int64_t)k * PERIOD_US;
        truth((double)t * 1e-6, &s);
        for (ins = 0; ins < 2; ++ins) {
            const uint64_t jump = (ins == 1 && k >= 200 && k < 400) ? 10000000u : 0u;
            const int n = epoch_frames(ins, (uint8_t)k, (uint64_t)t + jump, &s, k % 4 == 0, VALID, f);
            int j;
            for (j = 0; j < n; ++j) {
                m = ta_bus_on_frame(&bus, &f[j], t + 20 * j, out);
                for (i = 0; i < m; ++i) {
                    struct ta_can_ta_status_t st;
                    if (out[i].id != 0x183) {
                        continue;
                    }
                    assert_int_equal(ta_can_ta_status_unpack(&st, out[i].data, 8), 0);
                    if (st.unpaired && first_unpaired < 0) {
                        first_unpaired = k;
                        assert_true(st.ins1_alive && st.ins2_alive);
                    }
                    if (!st.unpaired && first_unpaired >= 0 && k >= 400) {
                        cleared = k;
                    }
                }
            }
        }
    }
    assert_true(first_unpaired >= 200 && first_unpaired <= 200 + 12); /* within 50 ms + a period */
    assert_true(cleared >= 400 && cleared <= 412);
}

static void test_config_refused(void **state)
{
    ta_bus_config c;
    ta_config fc;
    (void)state;
    ta_config_default(&fc);
    ta_bus_config_default(&c);
    c.ins_base[1] = 0x103; /* overlaps INS1's six */
    assert_int_equal(ta_bus_init(&bus, &c, &fc), TA_ERR_ARG);
    ta_bus_config_default(&c);
    c.out_base = 0x7FB; /* 0x7FB..0x800 does not fit in 11 bits */
    assert_int_equal(ta_bus_init(&bus, &c, &fc), TA_ERR_ARG);
    c.extended = 1;
    assert_int_equal(ta_bus_init(&bus, &c, &fc), TA_OK);
    ta_bus_config_default(&c);
    c.epoch_timeout_us = 0;
    assert_int_equal(ta_bus_init(&bus, &c, &fc), TA_ERR_ARG);
    ta_bus_config_default(&c);
    fc.rate_hz = -1;
    assert_int_equal(ta_bus_init(&bus, &c, &fc), TA_ERR_ARG);
    assert_int_equal(ta_bus_on_frame(NULL, out, 0, out), -1);
}

/* Bus load of one second of what the bus layer handles: both INSs at 200 Hz (position at
 * 50 Hz) and the outputs it transmits, with worst-case bit stuffing at 1 Mbit/s. */
static double frame_bits(int extended, int len)
{
    const int g = extended ? 54 : 34;
    return g + 8 * len + 13 + (g + 8 * len - 1) / 4;
}

static double measured_load(int extended)
{
    ta_bus_config c;
    double bits = 0;
    int k, i;
    ta_bus_config_default(&c);
    c.extended = extended;
    if (extended) {
        c.ins_base[0] |= 0x10000000u;
        c.ins_base[1] |= 0x10000000u;
        c.out_base |= 0x10000000u;
    }
    start(&c);
    for (k = 0; k < 200; ++k) {
        ta_can_frame f[6];
        ta_ins_sample s;
        int ins;
        const int64_t t = (int64_t)k * PERIOD_US;
        truth((double)t * 1e-6, &s);
        for (ins = 0; ins < 2; ++ins) {
            const int n = epoch_frames(ins, (uint8_t)k, (uint64_t)t, &s, k % 4 == 0, VALID, f);
            for (i = 0; i < n; ++i) {
                const int m = ta_bus_on_frame(&bus, &f[i], t + 1, out);
                int j;
                bits += frame_bits(extended, f[i].len);
                for (j = 0; j < m; ++j) {
                    bits += frame_bits(extended, out[j].len);
                }
            }
        }
    }
    return bits / 1e6;
}

static void test_bus_load(void **state)
{
    const double l11 = measured_load(0), l29 = measured_load(1);
    (void)state;
    print_message("bus load at 1 Mbit/s, worst-case stuffing: %.1f %% (11-bit), %.1f %% (29-bit)\n",
                  100 * l11, 100 * l29);
    /* the DBC's cycle times give 25.4 % and 30.1 % (tests/python/test_dbc.py) */
    assert_close(l11, 0.2539, 0.0005);
    assert_close(l29, 0.3010, 0.0005);
    assert_true(l29 <= 0.35);
}

/* One IMU sample as IMU2_A and IMU2_B (transfer alignment): level at rest, heading 30 deg. */
static void imu_frames(uint8_t counter, uint64_t tag, ta_can_frame f[2])
{
    ta_imu_part a, b;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    a.counter = b.counter = counter;
    a.t_low = (uint32_t)(tag & 0xFFFFFFu);
    b.v[3] = TA_R(0.098);           /* gravity's reaction over 10 ms */
    memset(f, 0, 2 * sizeof f[0]);
    f[0].id = bus.cfg.ins_base[1] + TA_IMU_MSG_A;
    f[1].id = bus.cfg.ins_base[1] + TA_IMU_MSG_B;
    f[0].len = f[1].len = 8;
    assert_int_equal(ta_codec_encode_imu(TA_IMU_MSG_A, &a, f[0].data), 0);
    assert_int_equal(ta_codec_encode_imu(TA_IMU_MSG_B, &b, f[1].data), 0);
}

static void test_imu_pair_transfer_alignment(void **state)
{
    static ta_tx tx;
    ta_bus_config c;
    ta_tx_config xc;
    ta_can_frame f[6];
    ta_ins_sample s;
    uint32_t ids[TA_BUS_MAX_RX_IDS];
    /* start just below the 24-bit wrap of Time_Low: the full tag must cross it */
    const uint64_t t0 = (1u << 24) - 150000u;
    int k, n;
    (void)state;
    ta_bus_config_default(&c);
    ta_tx_config_default(&xc);
    start(&c);
    assert_int_equal(ta_bus_attach_transfer(&bus, &tx, &xc), TA_ERR_ARG);   /* not imu */
    c.profile[1] = TA_PROFILE_IMU;
    start(&c);
    assert_int_equal(ta_bus_attach_transfer(&bus, &tx, &xc), TA_OK);
    n = ta_bus_rx_ids(&c, ids);
    assert_int_equal(n, 8);
    assert_int_equal(ids[6], 0x118);
    assert_int_equal(ids[7], 0x119);
    imu_frames(0, t0, f);                   /* before any INS1 epoch: no time base yet */
    feed(f, 2, (int64_t)t0);
    assert_int_equal(bus.count.no_clock, 1);
    memset(&s, 0, sizeof s);
    s.lat = (ta_real)0.7;
    s.alt = 100;
    s.heading = (ta_real)(30 * DEG);
    for (k = 1; k <= 60; ++k) {             /* 600 ms at 100 Hz, INS1 at 10 Hz */
        const uint64_t t = t0 + (uint64_t)k * 10000u;
        if (k % 10 == 1) {
            feed(f, epoch_frames(0, (uint8_t)k, t - 5000u, &s, 1, VALID, f), (int64_t)t - 5000);
        }
        imu_frames((uint8_t)(k & 15), t, f);
        feed(f, 2, (int64_t)t);
        if (k > 21) {   /* INS1's 10 Hz, learnt from two intervals: alive between its epochs */
            assert_true(ta_bus_alive(&bus, 0));
        }
    }
    assert_int_equal(bus.count.epochs[1], 60);
    assert_true(tx.count.imu == 60 && tx.count.fused >= 4);
    assert_true(bus.imu.t_us == (int64_t)(t0 + 600000u));   /* unwrapped across 2^24 us */
    assert_true(bus.imu.t_us > (int64_t)(1u << 24));
    /* a B without its A, an A whose B never comes, a short frame: counted, not taken */
    imu_frames(3, t0 + 610000u, f);
    feed(&f[1], 1, (int64_t)t0 + 610000);
    assert_int_equal(bus.count.incomplete, 1);
    feed(f, 1, (int64_t)t0 + 610000);
    imu_frames(4, t0 + 620000u, f);
    feed(f, 2, (int64_t)t0 + 620000);       /* A again: the previous A incomplete */
    assert_int_equal(bus.count.incomplete, 2);
    f[0].len = 7;
    feed(f, 1, (int64_t)t0 + 630000);
    assert_int_equal(bus.count.wrong_layout, 1);
    assert_int_equal(bus.count.epochs[1], 61);
    assert_true(ta_bus_alive(&bus, 1));
    /* the slave refuses a sample at the last one's time (late) and one 2 ms after it (a step
     * below half the 10 ms period): counted apart, neither taken */
    assert_int_equal(bus.count.late + bus.count.step_errors, 0);
    imu_frames(5, t0 + 620000u, f);
    feed(f, 2, (int64_t)t0 + 640000);
    assert_int_equal(bus.count.late, 1);
    imu_frames(6, t0 + 622000u, f);
    feed(f, 2, (int64_t)t0 + 642000);
    assert_int_equal(bus.count.step_errors, 1);
    assert_int_equal(bus.count.epochs[1], 61);
    assert_int_equal(tx.count.imu, 61);
    /* silent for more than three of its periods: not alive (the IMU still is) */
    imu_frames(7, t0 + 1000000u, f);
    feed(f, 2, (int64_t)t0 + 1000000);
    assert_false(ta_bus_alive(&bus, 0));
    assert_true(ta_bus_alive(&bus, 1));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_codec_round_trip_resolution_and_limits),
        cmocka_unit_test(test_output_encoding_limits),
        cmocka_unit_test(test_epochs_in_order_pair_exactly),
        cmocka_unit_test(test_position_advanced_between_fixes),
        cmocka_unit_test(test_no_position_before_first_fix),
        cmocka_unit_test(test_frames_reordered_within_and_across_epochs),
        cmocka_unit_test(test_duplicates_dropped),
        cmocka_unit_test(test_incomplete_epoch_times_out),
        cmocka_unit_test(test_counter_and_time_tag_wrap),
        cmocka_unit_test(test_wrong_layout_foreign_out_of_range_invalid),
        cmocka_unit_test(test_late_epoch_dropped),
        cmocka_unit_test(test_ins_clock_restart_reanchors),
        cmocka_unit_test(test_interpolation_at_fractional_offsets),
        cmocka_unit_test(test_stream_silence_holds_then_resumes),
        cmocka_unit_test(test_outputs_schedule_values_and_counters),
        cmocka_unit_test(test_outputs_follow_the_ins_time_line),
        cmocka_unit_test(test_unpaired_when_the_tags_do_not_meet),
        cmocka_unit_test(test_config_refused),
        cmocka_unit_test(test_bus_load),
        cmocka_unit_test(test_imu_pair_transfer_alignment),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
