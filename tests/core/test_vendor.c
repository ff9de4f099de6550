/*
 * Vendor profiles in the bus layer (vendor.h, bus.h "vendor groups"): SBG frames packed with
 * the code cantools generates from dbc/vendor/sbg.dbc, assembled into epochs, their conventions
 * converted (quaternion to heading/pitch/roll, NED to ENU, MSL + undulation), their clock tied
 * to GPS time through the 32-bit wrap and a restart, every malformed frame counted and none
 * fused; a twinalign INS beside an SBG one; the receive clock.
 */
#include "test_util.h"

#include <stdint.h>
#include <string.h>

#include "bus/can_codec.h"
#include "vendor/generated/ta_oxts.h"
#include "vendor/generated/ta_sbg.h"
#include "vendor/generated/ta_xsens.h"
#include "twinalign/bus.h"
#include "vendor/vendor.h"

#define PERIOD_US 5000
#define PI 3.14159265358979323846
#define DEG (PI / 180.0)
#define OFF2 0x200u
#define GPS0_US INT64_C(345600000000) /* GPS time of week at t = 0 */
#define NAV_OK 0xF4u                  /* NAV_POSITION, attitude/heading/velocity/position valid */

static ta_bus bus;
static ta_can_frame out[TA_BUS_MAX_OUT];
static ta_epoch seen[256];
static int n_seen;
static uint32_t stamp0[2] = {123456789u, 0xFFFFFFFFu - 20000u}; /* INS2 wraps after 20 ms */

static void record(void *user, const ta_filter *f, const ta_epoch *e, ta_status st)
{
    (void)user;
    (void)f;
    (void)st;
    if (n_seen < 256) {
        seen[n_seen++] = *e;
    }
}

/* heading turning at 6 deg/s through North (yaw wraps), pitch 3 deg, roll -2 deg */
static void truth(double t, double *hpr, double *ven)
{
    hpr[0] = (-0.2 + 0.1 * t) ;
    hpr[1] = 3.0 * DEG;
    hpr[2] = -2.0 * DEG;
    ven[0] = 10.0 * sin(hpr[0]);
    ven[1] = 10.0 * cos(hpr[0]);
    ven[2] = 0.25;
}

static void frame(uint32_t id, const uint8_t *d, uint8_t len, ta_can_frame *f)
{
    memset(f, 0, sizeof *f);
    f->id = id;
    f->len = len;
    memcpy(f->data, d, len);
}

static void put(const ta_can_frame *f, int64_t rx)
{
    const int k = ta_bus_on_frame(&bus, f, rx, out);
    assert_true(k >= 0 && k <= TA_BUS_MAX_OUT);
}

static int16_t q16(double v)
{
    return (int16_t)lround(v * 32767.0);
}

/* An SBG group: EKF_INFO, EKF_QUAT, EKF_POS, EKF_ALTITUDE, EKF_VEL_NED, sent from rx on. */
static void sbg_group(int ins, uint32_t stamp, double t, int64_t rx)
{
    const uint32_t off = ins ? OFF2 : 0u;
    double hpr[3], v[3];
    uint8_t d[8];
    ta_can_frame f;
    truth(t, hpr, v);
    {
        struct ta_sbg_ekf_info_t m = {stamp};
        ta_sbg_ekf_info_pack(d, &m, sizeof d);
        frame(off + TA_SBG_EKF_INFO_FRAME_ID, d, TA_SBG_EKF_INFO_LENGTH, &f);
        put(&f, rx);
    }
    {
        const double r = hpr[2] / 2, p = hpr[1] / 2, y = hpr[0] / 2;
        struct ta_sbg_ekf_quat_t m;
        m.q0 = q16(cos(r) * cos(p) * cos(y) + sin(r) * sin(p) * sin(y));
        m.q1 = q16(sin(r) * cos(p) * cos(y) - cos(r) * sin(p) * sin(y));
        m.q2 = q16(cos(r) * sin(p) * cos(y) + sin(r) * cos(p) * sin(y));
        m.q3 = q16(cos(r) * cos(p) * sin(y) - sin(r) * sin(p) * cos(y));
        ta_sbg_ekf_quat_pack(d, &m, sizeof d);
        frame(off + TA_SBG_EKF_QUAT_FRAME_ID, d, TA_SBG_EKF_QUAT_LENGTH, &f);
        put(&f, rx + 130);
    }
    {
        struct ta_sbg_ekf_pos_t m = {400000000, 1163400000};   /* 40 N, 116.34 E */
        ta_sbg_ekf_pos_pack(d, &m, sizeof d);
        frame(off + TA_SBG_EKF_POS_FRAME_ID, d, TA_SBG_EKF_POS_LENGTH, &f);
        put(&f, rx + 260);
    }
    {
        struct ta_sbg_ekf_altitude_t m = {50000, -1000};      /* 50 m MSL, undulation -5 m */
        ta_sbg_ekf_altitude_pack(d, &m, sizeof d);
        frame(off + TA_SBG_EKF_ALTITUDE_FRAME_ID, d, TA_SBG_EKF_ALTITUDE_LENGTH, &f);
        put(&f, rx + 390);
    }
    {
        struct ta_sbg_ekf_vel_ned_t m;
        m.velocity_n = (int16_t)lround(v[1] * 100);
        m.velocity_e = (int16_t)lround(v[0] * 100);
        m.velocity_d = (int16_t)lround(-v[2] * 100);
        ta_sbg_ekf_vel_ned_pack(d, &m, sizeof d);
        frame(off + TA_SBG_EKF_VEL_NED_FRAME_ID, d, TA_SBG_EKF_VEL_NED_LENGTH, &f);
        put(&f, rx + 520);
    }
}

static void sbg_status(int ins, uint32_t status, int64_t rx)
{
    struct ta_sbg_status_03_t m = {status, 0};
    uint8_t d[8];
    ta_can_frame f;
    ta_sbg_status_03_pack(d, &m, sizeof d);
    frame((ins ? OFF2 : 0u) + TA_SBG_STATUS_03_FRAME_ID, d, TA_SBG_STATUS_03_LENGTH, &f);
    put(&f, rx);
}

static void sbg_utc(int ins, uint32_t stamp, int64_t gps_us, int64_t rx)
{
    struct ta_sbg_utc_0_t m;
    uint8_t d[8];
    ta_can_frame f;
    m.time_stamp = stamp;
    m.gps_tow = (uint32_t)(gps_us / 1000);
    ta_sbg_utc_0_pack(d, &m, sizeof d);
    frame((ins ? OFF2 : 0u) + TA_SBG_UTC_0_FRAME_ID, d, TA_SBG_UTC_0_LENGTH, &f);
    put(&f, rx);
}

static void start(int p1, int p2)
{
    ta_bus_config c;
    ta_config fc;
    ta_bus_config_default(&c);
    c.profile[0] = p1;
    c.profile[1] = p2;
    c.id_offset[1] = p2 == TA_PROFILE_SBG ? OFF2 : 0u;
    ta_config_default(&fc);
    assert_int_equal(ta_bus_init(&bus, &c, &fc), TA_OK);
    assert_int_equal(ta_bus_attach_profiles(&bus), TA_OK);
    ta_bus_set_hook(&bus, record, NULL);
    n_seen = 0;
}

/* Epoch k of both SBG units (INS2's frames 700 us after INS1's), received 1 ms late. */
static void both(int k)
{
    const int64_t t = (int64_t)k * PERIOD_US;
    int ins;
    for (ins = 0; ins < 2; ++ins) {
        const uint32_t stamp = stamp0[ins] + (uint32_t)t;
        const int64_t rx = 1000000 + t + 1000 + ins * 700;
        if (k % 40 == 0) {
            sbg_status(ins, NAV_OK, rx - 200);
            sbg_utc(ins, stamp, GPS0_US + t, rx - 100);
        }
        sbg_group(ins, stamp, (double)t * 1e-6, rx);
    }
}

static void test_sbg_groups_decode_and_pair(void **state)
{
    int k;
    (void)state;
    start(TA_PROFILE_SBG, TA_PROFILE_SBG);
    /* the profile's resolution went into the filter: 2/32767 rad, 0.01 m/s */
    assert_true(fabs((double)bus.filter.cfg.att_lsb_arcsec[1] - 12.59) < 1e-3);
    assert_true(fabs((double)bus.filter.cfg.vel_lsb_mps[0] - 0.01) < 1e-6);
    for (k = 0; k < 40; ++k) {
        both(k);
    }
    assert_int_equal(bus.count.epochs[0], 40);
    assert_int_equal(bus.count.epochs[1], 40);          /* through INS2's stamp wrap at 20 ms */
    assert_int_equal(bus.count.wrong_layout + bus.count.out_of_range + bus.count.incomplete +
                         bus.count.invalid + bus.count.no_clock + bus.count.late +
                         bus.count.clock_restarts + bus.count.foreign,
                     0);
    assert_true(bus.count.paired >= 38);
    assert_int_equal(bus.count.interpolated, 0);        /* both on GPS time: the same tags */
    for (k = 0; k < n_seen; ++k) {
        double hpr[3], v[3], t = (double)(seen[k].t_us - GPS0_US) * 1e-6;
        double dh = (double)seen[k].ins1.heading - hpr[0];
        truth(t, hpr, v);
        dh = (double)seen[k].ins1.heading - hpr[0];
        dh -= 2 * PI * floor(dh / (2 * PI) + 0.5);
        assert_true(fabs(dh) < 1e-4);                  /* 12.6 arcsec per LSB */
        assert_true(fabs((double)seen[k].ins2.pitch - hpr[1]) < 1e-4);
        assert_true(fabs((double)seen[k].ins2.roll - hpr[2]) < 1e-4);
        assert_true(fabs((double)seen[k].ins1.vel[0] - v[0]) <= 0.0051);  /* E from NED's E */
        assert_true(fabs((double)seen[k].ins1.vel[1] - v[1]) <= 0.0051);
        assert_true(fabs((double)seen[k].ins1.vel[2] - 0.25) < 1e-6);      /* U = -D */
        assert_true(fabs((double)seen[k].ins1.alt - 45.0) < 1e-4);         /* MSL + N */
        assert_true(fabs((double)seen[k].ins1.lat - 40.0 * DEG) < 1e-6);
    }
}

/* A profile's decoder comes only with its attach call: until then the unit's frames are
 * counted as unattached, never decoded; an attach must match the configured profile. */
static void test_vendor_frames_wait_for_their_attach(void **state)
{
    ta_bus_config c;
    ta_config fc;
    int k;
    (void)state;
    ta_bus_config_default(&c);
    c.profile[0] = c.profile[1] = TA_PROFILE_SBG;
    c.id_offset[1] = OFF2;
    ta_config_default(&fc);
    assert_int_equal(ta_bus_init(&bus, &c, &fc), TA_OK);
    ta_bus_set_hook(&bus, record, NULL);
    n_seen = 0;
    assert_int_equal(ta_bus_attach_vendor(&bus, 0, &ta_vendor_xsens), TA_ERR_ARG);  /* not sbg */
    assert_int_equal(ta_bus_attach_vendor(&bus, 2, &ta_vendor_sbg), TA_ERR_ARG);
    assert_int_equal(ta_bus_attach_vendor(NULL, 0, &ta_vendor_sbg), TA_ERR_ARG);
    assert_int_equal(ta_bus_attach_vendor(&bus, 0, NULL), TA_ERR_ARG);
    assert_int_equal(ta_bus_attach_vendor(&bus, 0, &ta_vendor_sbg), TA_OK);       /* INS1 only */
    for (k = 0; k < 40; ++k) {
        both(k);
    }
    assert_int_equal(bus.count.epochs[0], 40);
    assert_int_equal(bus.count.epochs[1], 0);
    assert_int_equal(bus.count.unattached, 40 * 5 + 2 * 1);   /* 5 per group, status and UTC */
    assert_int_equal(bus.count.foreign, 0);
    assert_int_equal(bus.count.paired, 0);
    assert_int_equal(ta_bus_attach_profiles(NULL), TA_ERR_ARG);
}

static void test_sbg_malformed_counted_never_fused(void **state)
{
    uint8_t d[8] = {0};
    ta_can_frame f;
    int k;
    (void)state;
    start(TA_PROFILE_SBG, TA_PROFILE_SBG);
    sbg_group(0, stamp0[0], 0.0, 1000000);      /* before any clock tie */
    sbg_group(0, stamp0[0] + 5000, 0.005, 1005000);
    assert_int_equal(bus.count.no_clock, 2);
    for (k = 0; k < 40; ++k) {
        both(k);
    }
    n_seen = 0;
    memset(&bus.count, 0, sizeof bus.count);
    frame(TA_SBG_EKF_QUAT_FRAME_ID, d, 6, &f);  /* wrong DLC */
    put(&f, 1300000);
    frame(TA_SBG_EKF_QUAT_FRAME_ID, d, 8, &f);  /* a zero quaternion */
    put(&f, 1300001);
    f.flags = TA_CAN_FD;                        /* an FD frame on an SBG ID */
    put(&f, 1300002);
    {
        struct ta_sbg_ekf_pos_t m = {950000000, 0};   /* 95 deg N */
        ta_sbg_ekf_pos_pack(d, &m, sizeof d);
        frame(TA_SBG_EKF_POS_FRAME_ID, d, 8, &f);
        put(&f, 1300003);
    }
    assert_int_equal(bus.count.wrong_layout, 2);
    assert_int_equal(bus.count.out_of_range, 2);
    sbg_status(0, 0x72u, 1300010);             /* AHRS mode (2): heading, no navigation */
    sbg_group(0, stamp0[0] + 300000, 0.3, 1300100);
    sbg_status(0, NAV_OK & ~0x40u, 1305010);   /* velocity not valid */
    sbg_group(0, stamp0[0] + 305000, 0.305, 1305100);
    assert_int_equal(bus.count.invalid, 2);
    {   /* a group whose opener was lost: incomplete when the next one opens */
        struct ta_sbg_ekf_vel_ned_t m = {0, 0, 0};
        ta_sbg_ekf_vel_ned_pack(d, &m, sizeof d);
        frame(TA_SBG_EKF_VEL_NED_FRAME_ID, d, 6, &f);
        put(&f, 1309000);
    }
    sbg_status(0, NAV_OK, 1310010);
    sbg_group(0, stamp0[0] + 310000, 0.31, 1310100);
    assert_int_equal(bus.count.incomplete, 1);
    assert_int_equal(bus.count.epochs[0], 1);   /* the last one only */
    assert_int_equal(n_seen, 0);                /* INS2 silent since: nothing paired, or fused */
    sbg_status(0, NAV_OK, 1310010);
    frame(TA_SBG_STATUS_01_FRAME_ID, d, 8, &f); /* the unit's, unused: not foreign */
    put(&f, 1310200);
    assert_int_equal(bus.count.foreign, 0);
    sbg_group(0, stamp0[0] + 315000, 0.315, 1310100 + 2000001);   /* status 2 s old */
    assert_int_equal(bus.count.no_clock, 1);
}

static void test_sbg_restart_ties_the_clock_anew(void **state)
{
    int k;
    (void)state;
    start(TA_PROFILE_SBG, TA_PROFILE_SBG);
    for (k = 0; k < 40; ++k) {
        both(k);
    }
    for (k = 40; k < 120; ++k) {
        if (k == 50) {   /* INS2 restarts: its stamps jump (here 2^31 us on from the last) */
            stamp0[1] = 0x80000000u - 250000u;
        }
        both(k);
    }
    /* its groups between the restart and its next UTC_0 (at k = 80) have no clock */
    assert_int_equal(bus.count.no_clock, 30);
    assert_int_equal(bus.count.epochs[1], 90);
    assert_int_equal(bus.count.late + bus.count.clock_restarts, 0);  /* GPS time runs on */
    assert_true(bus.count.paired >= 110 - 40);
    stamp0[1] = 0xFFFFFFFFu - 20000u;
}

static void test_twinalign_beside_sbg_and_the_receive_clock(void **state)
{
    ta_bus_config c;
    ta_config fc;
    int k;
    (void)state;
    for (int clock = TA_CLOCK_OWN; clock <= TA_CLOCK_RECEIVE; ++clock) {
        ta_bus_config_default(&c);
        c.profile[1] = TA_PROFILE_SBG;
        c.id_offset[1] = 0x400;                 /* SBG 0x500..0x537, clear of 0x100..0x105 */
        c.clock[0] = c.clock[1] = clock;
        ta_config_default(&fc);
        assert_int_equal(ta_bus_init(&bus, &c, &fc), TA_OK);
        assert_int_equal(ta_bus_attach_vendor(&bus, 1, &ta_vendor_sbg), TA_OK);
        ta_bus_set_hook(&bus, record, NULL);
        n_seen = 0;
        for (k = 0; k < 40; ++k) {
            const int64_t t = (int64_t)k * PERIOD_US, rx = 1000000 + t;
            double hpr[3], v[3];
            ta_ins_part p[6];
            ta_can_frame f;
            uint8_t d[8];
            int i;
            truth((double)t * 1e-6, hpr, v);
            memset(p, 0, sizeof p);
            p[0].flags = TA_NAV_READY | TA_VALID_ATT | TA_VALID_VEL | TA_VALID_POS;
            p[0].tag = (uint64_t)(GPS0_US + t);  /* INS1 tags GPS time */
            p[1].v[0] = (ta_real)hpr[0];
            p[1].v[1] = (ta_real)hpr[1];
            p[2].v[0] = (ta_real)hpr[2];
            p[4].v[0] = (ta_real)(40 * DEG);
            for (i = 0; i < 6; ++i) {
                p[i].counter = (uint8_t)k;
                frame(0x100u + (uint32_t)i, d, 8, &f);
                ta_codec_encode_ins(i, &p[i], f.data);
                put(&f, rx + i * 20);
            }
            if (k % 40 == 0) {
                struct ta_sbg_status_03_t m = {NAV_OK, 0};
                struct ta_sbg_utc_0_t u;
                u.time_stamp = stamp0[0] + (uint32_t)t;
                u.gps_tow = (uint32_t)((GPS0_US + t) / 1000);
                ta_sbg_status_03_pack(d, &m, sizeof d);
                frame(0x400 + TA_SBG_STATUS_03_FRAME_ID, d, 6, &f);
                put(&f, rx + 200);
                ta_sbg_utc_0_pack(d, &u, sizeof d);
                frame(0x400 + TA_SBG_UTC_0_FRAME_ID, d, 8, &f);
                put(&f, rx + 300);
            }
            {
                struct ta_sbg_ekf_info_t m = {stamp0[0] + (uint32_t)t};
                struct ta_sbg_ekf_quat_t q = {q16(1), 0, 0, 0};
                struct ta_sbg_ekf_vel_ned_t vn = {0, 0, 0};
                ta_sbg_ekf_info_pack(d, &m, sizeof d);
                frame(0x400 + TA_SBG_EKF_INFO_FRAME_ID, d, 4, &f);
                put(&f, rx + 1000);
                ta_sbg_ekf_quat_pack(d, &q, sizeof d);
                frame(0x400 + TA_SBG_EKF_QUAT_FRAME_ID, d, 8, &f);
                put(&f, rx + 1130);
                ta_sbg_ekf_vel_ned_pack(d, &vn, sizeof d);
                frame(0x400 + TA_SBG_EKF_VEL_NED_FRAME_ID, d, 6, &f);
                put(&f, rx + 1260);
            }
            if (k % 4 == 0) {                   /* position at 50 Hz: the others advance it */
                struct ta_sbg_ekf_pos_t m = {400000000, 1163400000};
                struct ta_sbg_ekf_altitude_t a = {50000, 0};
                ta_sbg_ekf_pos_pack(d, &m, sizeof d);
                frame(0x400 + TA_SBG_EKF_POS_FRAME_ID, d, 8, &f);
                put(&f, rx + 1390);
                ta_sbg_ekf_altitude_pack(d, &a, sizeof d);
                frame(0x400 + TA_SBG_EKF_ALTITUDE_FRAME_ID, d, 6, &f);
                put(&f, rx + 1520);
            }
        }
        /* the last group closes when it times out */
        assert_true(ta_bus_poll(&bus, 1000000 + 40 * PERIOD_US + 30000, out) >= 0);
        assert_int_equal(bus.count.epochs[0], 40);
        assert_int_equal(bus.count.epochs[1], 40);
        assert_true(bus.count.paired >= 38);
        if (clock == TA_CLOCK_OWN) {            /* the same GPS time: exact */
            assert_int_equal(bus.count.interpolated, 0);
            assert_true(seen[0].t_us >= GPS0_US);
        } else {                                /* receive times, 1 ms apart: interpolated */
            assert_int_equal(bus.count.interpolated, bus.count.paired);
            assert_true(seen[0].t_us < 2000000);
        }
    }
}

static void test_gps_time_of_week(void **state)
{
    (void)state;
    assert_true(ta_vendor_gps_tow_us(2026, 1, 4, 0, 0, 0, 0, 0) == 0);          /* week 2400 */
    assert_true(ta_vendor_gps_tow_us(2026, 1, 8, 0, 0, 0, 0, 0) == INT64_C(345600000000));
    assert_true(ta_vendor_gps_tow_us(2026, 1, 8, 0, 0, 0, 500, 18) == INT64_C(345618000500));
    assert_true(ta_vendor_gps_tow_us(2026, 1, 10, 23, 59, 59, 999999, 18) == INT64_C(17999999));
    assert_true(ta_vendor_gps_tow_us(2024, 2, 29, 12, 0, 0, 0, 0) ==            /* a leap day */
                ((INT64_C(4) * 24 + 12) * 3600) * 1000000);
    assert_true(ta_vendor_gps_tow_us(1980, 1, 5, 0, 0, 0, 0, 0) == -1);
    assert_true(ta_vendor_gps_tow_us(2026, 13, 1, 0, 0, 0, 0, 0) == -1);
    assert_true(ta_vendor_gps_tow_us(2026, 1, 1, 24, 0, 0, 0, 0) == -1);
}

/* ZYX quaternion (scalar first) of yaw, pitch, roll [rad], as int16 at 1/32767 */
static void quat16(double yaw, double pitch, double roll, int16_t q[4])
{
    const double r = roll / 2, p = pitch / 2, y = yaw / 2;
    q[0] = q16(cos(r) * cos(p) * cos(y) + sin(r) * sin(p) * sin(y));
    q[1] = q16(sin(r) * cos(p) * cos(y) - cos(r) * sin(p) * sin(y));
    q[2] = q16(cos(r) * sin(p) * cos(y) + sin(r) * cos(p) * sin(y));
    q[3] = q16(cos(r) * cos(p) * sin(y) - sin(r) * sin(p) * cos(y));
}

static void test_xsens_frames(void **state)
{
    uint8_t d[8];
    ta_vendor_part p;
    (void)state;
    {   /* sensor x forward, y left, z up in ENU: heading 30 deg is yaw 60 deg, pitch 3 deg
         * nose up is -3 deg; big-endian on the wire */
        struct ta_xsens_quaternion_t m;
        int16_t q[4];
        quat16(60 * DEG, -3 * DEG, -2 * DEG, q);
        m.q0 = q[0];
        m.q1 = q[1];
        m.q2 = q[2];
        m.q3 = q[3];
        ta_xsens_quaternion_pack(d, &m, sizeof d);
        assert_int_equal(d[0], (uint8_t)((uint16_t)q[0] >> 8));
        assert_int_equal(ta_vendor_xsens.decode(0x21, d, 8, &p), 1);
        assert_int_equal(p.kind, TA_VP_ATT);
        assert_true(fabs((double)p.v[0] - 30 * DEG) < 1e-4);
        assert_true(fabs((double)p.v[1] - 3 * DEG) < 1e-4);
        assert_true(fabs((double)p.v[2] + 2 * DEG) < 1e-4);
        assert_int_equal(ta_vendor_xsens.decode(0x21, d, 7, &p), -1);
        memset(d, 0, sizeof d);
        assert_int_equal(ta_vendor_xsens.decode(0x21, d, 8, &p), -2);
    }
    {
        struct ta_xsens_velocity_xyz_t m = {64, -32, 1};     /* ENU, 2^-6 m/s */
        ta_xsens_velocity_xyz_pack(d, &m, sizeof d);
        assert_int_equal(ta_vendor_xsens.decode(0x76, d, 6, &p), 1);
        assert_true(p.v[0] == 1 && p.v[1] == TA_R(-0.5) && p.v[2] == TA_R(0.015625));
    }
    {   /* UTC 2026-01-07 23:59:42.0001 is GPS 2026-01-08 00:00:00.0001 */
        struct ta_xsens_utc_time_t m = {26, 1, 7, 23, 59, 42, 1};
        ta_xsens_utc_time_pack(d, &m, sizeof d);
        assert_int_equal(ta_vendor_xsens.decode(0x07, d, 8, &p), 1);
        assert_int_equal(p.kind, TA_VP_GROUP_TIE);
        assert_true(p.ref_us == INT64_C(345600000100));
        m.tenth_ms = 10000;
        ta_xsens_utc_time_pack(d, &m, sizeof d);
        assert_int_equal(ta_vendor_xsens.decode(0x07, d, 8, &p), -2);
    }
    {
        struct ta_xsens_sample_time_t m = {0xDEADBEEFu};
        ta_xsens_sample_time_pack(d, &m, sizeof d);
        assert_int_equal(d[0], 0xDE);
        assert_int_equal(ta_vendor_xsens.decode(0x05, d, 4, &p), 1);
        assert_true(p.kind == TA_VP_GROUP && p.stamp == 0xDEADBEEFu);
    }
    assert_int_equal(ta_vendor_xsens.validity(0x1u), 0);      /* no filter */
    assert_int_equal(ta_vendor_xsens.validity(0x2u),
                     TA_NAV_READY | TA_VALID_ATT | TA_VALID_VEL);
    assert_int_equal(ta_vendor_xsens.validity(0x6u) & TA_VALID_POS, TA_VALID_POS);
    assert_int_equal(ta_vendor_xsens.decode(0x300, d, 8, &p), 0);  /* not its */
}

static void test_oxts_frames(void **state)
{
    uint8_t d[8];
    ta_vendor_part p;
    (void)state;
    {
        struct ta_oxts_date_time_t m = {26, 20, 1, 8, 37, 5, 0, 0};   /* GPS time, .37 s */
        ta_oxts_date_time_pack(d, &m, sizeof d);
        assert_int_equal(ta_vendor_oxts.decode(0x600, d, 8, &p), 1);
        assert_int_equal(p.kind, TA_VP_GROUP_GPS);
        assert_true(p.ref_us == INT64_C(345605370000));
        m.time_hsecond = 100;
        ta_oxts_date_time_pack(d, &m, sizeof d);
        assert_int_equal(ta_vendor_oxts.decode(0x600, d, 8, &p), -2);
    }
    {
        struct ta_oxts_heading_pitch_roll_t m = {27000, 150, -225};   /* 270, 1.5, -2.25 deg */
        ta_oxts_heading_pitch_roll_pack(d, &m, sizeof d);
        assert_int_equal(ta_vendor_oxts.decode(0x607, d, 6, &p), 1);
        assert_true(fabs((double)p.v[0] - 270 * DEG) < 1e-6);
        assert_true(fabs((double)p.v[1] - 1.5 * DEG) < 1e-6);
        assert_true(fabs((double)p.v[2] + 2.25 * DEG) < 1e-6);
        assert_int_equal(ta_vendor_oxts.decode(0x607, d, 5, &p), -1);  /* short */
        m.angle_heading = 36000;
        ta_oxts_heading_pitch_roll_pack(d, &m, sizeof d);
        assert_int_equal(ta_vendor_oxts.decode(0x607, d, 8, &p), -2);
    }
    {
        struct ta_oxts_velocity_t m = {100, -250, 5, 269};           /* N 1, E -2.5, D 0.05 */
        ta_oxts_velocity_pack(d, &m, sizeof d);
        assert_int_equal(ta_vendor_oxts.decode(0x603, d, 8, &p), 1);
        assert_true(fabs((double)p.v[0] + 2.5) < 1e-6 && fabs((double)p.v[1] - 1) < 1e-6 &&
                    fabs((double)p.v[2] + 0.05) < 1e-6);
    }
    assert_int_equal(ta_vendor_oxts.decode(0x604, d, 8, &p), 1);  /* unused */
    assert_int_equal(p.kind, TA_VP_UNUSED);
    assert_int_equal(ta_vendor_oxts.decode(0x608, d, 8, &p), 0);
    assert_null(ta_vendor_oxts.validity);          /* its status is not read */
    assert_non_null(ta_vendor_sbg.validity);
    assert_non_null(ta_vendor_xsens.validity);
}

static void test_rx_ids_for_acceptance_filters(void **state)
{
    ta_bus_config c;
    uint32_t ids[TA_BUS_MAX_RX_IDS];
    int n, i, hits = 0;
    (void)state;
    ta_bus_config_default(&c);
    n = ta_bus_rx_ids(&c, ids);
    assert_int_equal(n, 12);
    assert_true(ids[0] == 0x100 && ids[5] == 0x105 && ids[6] == 0x110 && ids[11] == 0x115);
    c.profile[0] = c.profile[1] = TA_PROFILE_SBG;
    c.id_offset[1] = OFF2;
    n = ta_bus_rx_ids(&c, ids);
    assert_int_equal(n, 20);
    for (i = 0; i < n; ++i) {
        hits += ids[i] == 0x130 || ids[i] == 0x331 || ids[i] == 0x310;  /* INFO, QUAT, UTC_0 */
    }
    assert_int_equal(hits, 3);
    c.profile[1] = TA_PROFILE_OXTS;
    c.id_offset[1] = 0x100;
    n = ta_bus_rx_ids(&c, ids);
    assert_int_equal(n, 18);
    assert_true(ids[10] == 0x700 && ids[17] == 0x707);
    assert_int_equal(ta_bus_rx_ids(NULL, ids), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sbg_groups_decode_and_pair),
        cmocka_unit_test(test_vendor_frames_wait_for_their_attach),
        cmocka_unit_test(test_sbg_malformed_counted_never_fused),
        cmocka_unit_test(test_sbg_restart_ties_the_clock_anew),
        cmocka_unit_test(test_twinalign_beside_sbg_and_the_receive_clock),
        cmocka_unit_test(test_gps_time_of_week),
        cmocka_unit_test(test_xsens_frames),
        cmocka_unit_test(test_oxts_frames),
        cmocka_unit_test(test_rx_ids_for_acceptance_filters),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
