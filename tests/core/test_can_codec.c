/*
 * The generated codec (src/core/generated/ta_can.c, from dbc/twinalign.dbc) at its resolution
 * and range limits: the contract's arcsecond resolution survives pack and unpack.
 */
#include "test_util.h"

#include <string.h>

#include "bus/generated/ta_can.h"

static void test_attitude_round_trip_at_resolution(void **state)
{
    struct ta_can_ins1_attitude_t a, b;
    uint8_t frame[8];
    const double heading = 359.99999875, pitch = -89.99999875;   /* half an LSB from the ends */
    (void)state;
    memset(&a, 0, sizeof a);
    a.epoch_counter = 255;
    a.heading = ta_can_ins1_attitude_heading_encode(heading);
    a.pitch = ta_can_ins1_attitude_pitch_encode(pitch);
    assert_true(ta_can_ins1_attitude_heading_is_in_range(a.heading));
    assert_true(ta_can_ins1_attitude_pitch_is_in_range(a.pitch));
    assert_int_equal(ta_can_ins1_attitude_pack(frame, &a, sizeof frame), 8);
    assert_int_equal(ta_can_ins1_attitude_unpack(&b, frame, sizeof frame), 0);
    assert_int_equal(b.epoch_counter, 255);
    /* within half an LSB (1.25e-6 deg = 0.0045 arcsec) */
    assert_close(ta_can_ins1_attitude_heading_decode(b.heading), heading, 1.25e-6 + 1e-12);
    assert_close(ta_can_ins1_attitude_pitch_decode(b.pitch), pitch, 1.25e-6 + 1e-12);
    /* outside the physical range: the raw value is refused by the range check */
    assert_false(ta_can_ins1_attitude_pitch_is_in_range(ta_can_ins1_attitude_pitch_encode(0.0) + 36000001));
}

static void test_velocity_and_estimate_limits(void **state)
{
    struct ta_can_ins1_roll_vel_e_t r, r2;
    struct ta_can_ta_estimate_t e, e2;
    uint8_t frame[8];
    (void)state;
    memset(&r, 0, sizeof r);
    r.roll = ta_can_ins1_roll_vel_e_roll_encode(-180.0);
    r.vel_e = ta_can_ins1_roll_vel_e_vel_e_encode(-419.4304);
    assert_true(ta_can_ins1_roll_vel_e_vel_e_is_in_range(r.vel_e));
    assert_int_equal(ta_can_ins1_roll_vel_e_pack(frame, &r, sizeof frame), 8);
    assert_int_equal(ta_can_ins1_roll_vel_e_unpack(&r2, frame, sizeof frame), 0);
    assert_close(ta_can_ins1_roll_vel_e_vel_e_decode(r2.vel_e), -419.4304, 1e-9);
    assert_close(ta_can_ins1_roll_vel_e_roll_decode(r2.roll), -180.0, 1e-9);
    memset(&e, 0, sizeof e);
    e.rolling_counter = 15;
    e.d_theta = ta_can_ta_estimate_d_theta_encode(360.004);      /* 0.01 arcsec LSB */
    e.d_gamma = ta_can_ta_estimate_d_gamma_encode(-41943.04);
    e.conv_psi = 1;
    assert_int_equal(ta_can_ta_estimate_pack(frame, &e, sizeof frame), 8);
    assert_int_equal(ta_can_ta_estimate_unpack(&e2, frame, sizeof frame), 0);
    assert_close(ta_can_ta_estimate_d_theta_decode(e2.d_theta), 360.0, 0.0050001);
    assert_close(ta_can_ta_estimate_d_gamma_decode(e2.d_gamma), -41943.04, 1e-9);
    assert_int_equal(e2.rolling_counter, 15);
    assert_int_equal(e2.conv_psi, 1);
    /* a frame too short for the message is refused */
    assert_true(ta_can_ta_estimate_unpack(&e2, frame, 7) < 0);
}

static void test_time_tag_48_bits(void **state)
{
    struct ta_can_ins2_time_t t, t2;
    uint8_t frame[8];
    (void)state;
    memset(&t, 0, sizeof t);
    t.time_tag = 0xFFFFFFFFFFFFull;    /* the last microsecond before the tag wraps */
    t.att_valid = 1;
    t.nav_ready = 1;
    assert_int_equal(ta_can_ins2_time_pack(frame, &t, sizeof frame), 8);
    assert_int_equal(ta_can_ins2_time_unpack(&t2, frame, sizeof frame), 0);
    assert_true(t2.time_tag == 0xFFFFFFFFFFFFull);
    assert_int_equal(t2.att_valid, 1);
    assert_int_equal(t2.vel_valid, 0);
    assert_int_equal(t2.nav_ready, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_attitude_round_trip_at_resolution),
        cmocka_unit_test(test_velocity_and_estimate_limits),
        cmocka_unit_test(test_time_tag_48_bits),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
