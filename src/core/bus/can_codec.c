#include "bus/can_codec.h"

#include "bus/generated/ta_can.h"
#include "math/numeric.h"

#define DEG TA_R(0.017453292519943295)
#define ATT_LSB (TA_R(2.5e-6) * DEG)     /* rad */
#define VEL_LSB TA_R(5e-5)               /* m/s */
#define POS_LSB (TA_R(1e-7) * DEG)       /* rad */
#define ALT_LSB TA_R(0.01)               /* m */
#define OUT_LSB TA_R(4.84813681109536e-8) /* 0.01 arcsec in rad */
#define ATT_MAX 36000000L                /* 90 deg in LSBs; heading 4x, roll 2x */
#define DANG_LSB TA_R(2e-7)              /* rad, IMU2 */
#define DVEL_LSB TA_R(1e-4)              /* m/s, IMU2 */
#define DANG_MAX 131071L                 /* 18-bit signed */
#define DVEL_MAX 8191L                   /* 14-bit signed */

static ta_real raw_to(int32_t raw, ta_real lsb)
{
    return (ta_real)raw * lsb;
}

/* round(x / lsb) into [lo, hi]; a NaN gives 0. Returns 1 if x was outside (saturated). */
static int sat(ta_real x, ta_real lsb, int32_t lo, int32_t hi, int32_t *raw)
{
    const ta_real q = x / lsb;
    if (!(q == q)) {
        *raw = 0;
        return 1;
    }
    if (q < (ta_real)lo - TA_R(0.5)) {
        *raw = lo;
        return 1;
    }
    if (q > (ta_real)hi + TA_R(0.5)) {
        *raw = hi;
        return 1;
    }
    *raw = (int32_t)(q >= 0 ? q + TA_R(0.5) : q - TA_R(0.5));
    if (*raw < lo) {
        *raw = lo;
    } else if (*raw > hi) {
        *raw = hi;
    }
    return 0;
}

static int satu(ta_real x, ta_real lsb, uint32_t hi, uint32_t *raw)
{
    int32_t r;
    /* hi fits in int32 for every unsigned output signal and the 28-bit heading (144e6) */
    const int s = sat(x, lsb, 0, (int32_t)hi, &r);
    *raw = (uint32_t)r;
    return s;
}

int ta_codec_decode_ins(int msg, const uint8_t data[8], ta_ins_part *out)
{
    out->flags = 0;
    out->tag = 0;
    out->v[0] = out->v[1] = 0;
    switch (msg) {
    case TA_MSG_TIME: {
        struct ta_can_ins1_time_t m;
        (void)ta_can_ins1_time_unpack(&m, data, 8);
        out->counter = m.epoch_counter;
        out->flags = (uint8_t)((m.att_valid ? TA_VALID_ATT : 0u) | (m.vel_valid ? TA_VALID_VEL : 0u) |
                               (m.pos_valid ? TA_VALID_POS : 0u) | (m.nav_ready ? TA_NAV_READY : 0u));
        out->tag = m.time_tag;
        return 0;
    }
    case TA_MSG_ATTITUDE: {
        struct ta_can_ins1_attitude_t m;
        (void)ta_can_ins1_attitude_unpack(&m, data, 8);
        out->counter = m.epoch_counter;
        out->v[0] = raw_to((int32_t)m.heading, ATT_LSB); /* <= 72e6 when in range */
        out->v[1] = raw_to(m.pitch, ATT_LSB);
        return ta_can_ins1_attitude_heading_is_in_range(m.heading) &&
                       ta_can_ins1_attitude_pitch_is_in_range(m.pitch) ? 0 : -1;
    }
    case TA_MSG_ROLL_VEL_E: {
        struct ta_can_ins1_roll_vel_e_t m;
        (void)ta_can_ins1_roll_vel_e_unpack(&m, data, 8);
        out->counter = m.epoch_counter;
        out->v[0] = raw_to(m.roll, ATT_LSB);
        out->v[1] = raw_to(m.vel_e, VEL_LSB);
        return ta_can_ins1_roll_vel_e_roll_is_in_range(m.roll) &&
                       ta_can_ins1_roll_vel_e_vel_e_is_in_range(m.vel_e) ? 0 : -1;
    }
    case TA_MSG_VEL_NU: {
        struct ta_can_ins1_vel_nu_t m;
        (void)ta_can_ins1_vel_nu_unpack(&m, data, 8);
        out->counter = m.epoch_counter;
        out->v[0] = raw_to(m.vel_n, VEL_LSB);
        out->v[1] = raw_to(m.vel_u, VEL_LSB);
        return ta_can_ins1_vel_nu_vel_n_is_in_range(m.vel_n) &&
                       ta_can_ins1_vel_nu_vel_u_is_in_range(m.vel_u) ? 0 : -1;
    }
    case TA_MSG_LAT_ALT: {
        struct ta_can_ins1_lat_alt_t m;
        (void)ta_can_ins1_lat_alt_unpack(&m, data, 8);
        out->counter = m.epoch_counter;
        out->v[0] = raw_to(m.latitude, POS_LSB);
        out->v[1] = raw_to(m.altitude, ALT_LSB);
        return ta_can_ins1_lat_alt_latitude_is_in_range(m.latitude) &&
                       ta_can_ins1_lat_alt_altitude_is_in_range(m.altitude) ? 0 : -1;
    }
    case TA_MSG_LONGITUDE: {
        struct ta_can_ins1_longitude_t m;
        (void)ta_can_ins1_longitude_unpack(&m, data, 8);
        out->counter = m.epoch_counter;
        out->v[0] = raw_to(m.longitude, POS_LSB);
        return ta_can_ins1_longitude_longitude_is_in_range(m.longitude) ? 0 : -1;
    }
    default:
        return -1;
    }
}

int ta_codec_encode_ins(int msg, const ta_ins_part *in, uint8_t data[8])
{
    int s = 0;
    int32_t a, b;
    uint32_t u;
    switch (msg) {
    case TA_MSG_TIME: {
        struct ta_can_ins1_time_t m;
        m.epoch_counter = in->counter;
        m.att_valid = (in->flags & TA_VALID_ATT) ? 1u : 0u;
        m.vel_valid = (in->flags & TA_VALID_VEL) ? 1u : 0u;
        m.pos_valid = (in->flags & TA_VALID_POS) ? 1u : 0u;
        m.nav_ready = (in->flags & TA_NAV_READY) ? 1u : 0u;
        m.time_tag = in->tag & 0xFFFFFFFFFFFFull;
        (void)ta_can_ins1_time_pack(data, &m, 8);
        return 0;
    }
    case TA_MSG_ATTITUDE: {
        struct ta_can_ins1_attitude_t m;
        m.epoch_counter = in->counter;
        s += satu(in->v[0], ATT_LSB, 4 * ATT_MAX, &u);
        s += sat(in->v[1], ATT_LSB, -ATT_MAX, ATT_MAX, &a);
        m.heading = u;
        m.pitch = a;
        (void)ta_can_ins1_attitude_pack(data, &m, 8);
        return s;
    }
    case TA_MSG_ROLL_VEL_E: {
        struct ta_can_ins1_roll_vel_e_t m;
        m.epoch_counter = in->counter;
        s += sat(in->v[0], ATT_LSB, -2 * ATT_MAX, 2 * ATT_MAX, &a);
        s += sat(in->v[1], VEL_LSB, -(1L << 23), (1L << 23) - 1, &b);
        m.roll = a;
        m.vel_e = b;
        (void)ta_can_ins1_roll_vel_e_pack(data, &m, 8);
        return s;
    }
    case TA_MSG_VEL_NU: {
        struct ta_can_ins1_vel_nu_t m;
        m.epoch_counter = in->counter;
        s += sat(in->v[0], VEL_LSB, -(1L << 23), (1L << 23) - 1, &a);
        s += sat(in->v[1], VEL_LSB, -(1L << 23), (1L << 23) - 1, &b);
        m.vel_n = a;
        m.vel_u = b;
        (void)ta_can_ins1_vel_nu_pack(data, &m, 8);
        return s;
    }
    case TA_MSG_LAT_ALT: {
        struct ta_can_ins1_lat_alt_t m;
        m.epoch_counter = in->counter;
        s += sat(in->v[0], POS_LSB, -900000000L, 900000000L, &a);
        s += sat(in->v[1], ALT_LSB, -(1L << 23), (1L << 23) - 1, &b);
        m.latitude = a;
        m.altitude = b;
        (void)ta_can_ins1_lat_alt_pack(data, &m, 8);
        return s;
    }
    case TA_MSG_LONGITUDE: {
        struct ta_can_ins1_longitude_t m;
        m.epoch_counter = in->counter;
        s += sat(in->v[0], POS_LSB, -1800000000L, 1800000000L, &a);
        m.longitude = a;
        (void)ta_can_ins1_longitude_pack(data, &m, 8);
        return s;
    }
    default:
        return 1;
    }
}

static uint32_t min_u32(uint32_t a, uint32_t b)
{
    return a < b ? a : b;
}

int ta_codec_encode_out(int msg, const ta_out_values *v, uint8_t counter, uint8_t data[8])
{
    const int32_t lim = (1L << 22) - 1; /* 23-bit signed angles */
    int s = 0;
    int32_t a, b;
    uint32_t u, w, z;
    counter &= 0x0Fu;
    switch (msg) {
    case TA_OUT_ESTIMATE: {
        struct ta_can_ta_estimate_t m;
        m.rolling_counter = counter;
        s += sat(v->angle[0], OUT_LSB, -lim - 1, lim, &a);
        s += sat(v->angle[1], OUT_LSB, -lim - 1, lim, &b);
        m.d_theta = a;
        m.d_gamma = b;
        m.conv_theta = (v->flags & TA_FLAG_CONV_THETA) ? 1u : 0u;
        m.conv_gamma = (v->flags & TA_FLAG_CONV_GAMMA) ? 1u : 0u;
        m.conv_psi = (v->flags & TA_FLAG_CONV_PSI) ? 1u : 0u;
        m.healthy = (v->flags & TA_FLAG_HEALTHY) ? 1u : 0u;
        (void)ta_can_ta_estimate_pack(data, &m, 8);
        return s;
    }
    case TA_OUT_ESTIMATE_PSI: {
        struct ta_can_ta_estimate_psi_t m;
        m.rolling_counter = counter;
        s += sat(v->angle[2], OUT_LSB, -lim - 1, lim, &a);
        m.d_psi = a;
        /* milliseconds modulo 2^32: the tag is an INS clock reading, wrapping by contract */
        m.time_tag_ms = (uint32_t)((uint64_t)(v->t_us < 0 ? 0 : ta_div_floor(v->t_us, 1000, NULL)) & 0xFFFFFFFFu);
        (void)ta_can_ta_estimate_psi_pack(data, &m, 8);
        return s;
    }
    case TA_OUT_SIGMA: {
        struct ta_can_ta_sigma_t m;
        m.rolling_counter = counter;
        s += satu(v->sigma[0], OUT_LSB, 65535u, &u);
        s += satu(v->sigma[1], OUT_LSB, 65535u, &w);
        s += satu(v->sigma[2], OUT_LSB, 65535u, &z);
        m.sigma_d_theta = (uint16_t)u;
        m.sigma_d_gamma = (uint16_t)w;
        m.sigma_d_psi = (uint16_t)z;
        (void)ta_can_ta_sigma_pack(data, &m, 8);
        return s;
    }
    case TA_OUT_STATUS: {
        struct ta_can_ta_status_t m;
        m.rolling_counter = counter;
        m.ins1_alive = v->ins_alive[0] ? 1u : 0u;
        m.ins2_alive = v->ins_alive[1] ? 1u : 0u;
        m.unpaired = v->unpaired ? 1u : 0u;
        m.healthy = (v->flags & TA_FLAG_HEALTHY) ? 1u : 0u;
        m.model = v->model ? 1u : 0u;
        m.epochs_processed = v->epochs & 0xFFFFFFu; /* wraps by contract */
        m.updates_rejected = (uint16_t)min_u32(v->rejected, 65535u);
        m.worst_latency = (uint8_t)min_u32((v->latency_us + 9u) / 10u, 255u);
        m.bus_fault = (v->host_flags & TA_BUS_HOST_BUS_FAULT) ? 1u : 0u;
        m.overrun = (v->host_flags & TA_BUS_HOST_OVERRUN) ? 1u : 0u;
        m.resumed = (v->host_flags & TA_BUS_HOST_RESUMED) ? 1u : 0u;
        m.tx_lost = (v->host_flags & TA_BUS_HOST_TX_LOST) ? 1u : 0u;
        m.inconsistent = (v->flags & TA_FLAG_INCONSISTENT) ? 1u : 0u;
        m.gated = (v->flags & TA_FLAG_GATED) ? 1u : 0u;
        m.mount_changed = (v->flags & TA_FLAG_MOUNT_CHANGED) ? 1u : 0u;
        (void)ta_can_ta_status_pack(data, &m, 8);
        return 0;
    }
    case TA_OUT_COMP_ATTITUDE: {
        struct ta_can_ta_comp_attitude_t m;
        m.rolling_counter = counter;
        s += satu(v->comp[0], ATT_LSB, 4 * ATT_MAX, &u);
        s += sat(v->comp[1], ATT_LSB, -ATT_MAX, ATT_MAX, &a);
        m.heading = u;
        m.pitch = a;
        (void)ta_can_ta_comp_attitude_pack(data, &m, 8);
        return s;
    }
    case TA_OUT_COMP_ROLL: {
        struct ta_can_ta_comp_roll_t m;
        m.rolling_counter = counter;
        s += sat(v->comp[2], ATT_LSB, -2 * ATT_MAX, 2 * ATT_MAX, &a);
        m.roll = a;
        (void)ta_can_ta_comp_roll_pack(data, &m, 8);
        return s;
    }
    case TA_OUT_TIMING: {
        struct ta_can_ta_timing_t m;
        m.rolling_counter = counter;
        s += sat(v->time_offset, TA_R(1e-6), -(1L << 19), (1L << 19) - 1, &a); /* 1 us */
        s += satu(v->sigma_time_offset, TA_R(1e-6), 65535u, &u);
        m.time_offset = a;
        m.sigma_time_offset = (uint16_t)u;
        m.conv_time = (v->flags & TA_FLAG_CONV_TIME) ? 1u : 0u;
        m.conv_lever = (v->flags & TA_FLAG_CONV_LEVER) ? 1u : 0u;
        m.time_unaligned = (v->flags & TA_FLAG_TIME_UNALIGNED) ? 1u : 0u;
        m.time_estimated = v->time_estimated ? 1u : 0u;
        m.lever_estimated = v->lever_estimated ? 1u : 0u;
        m.change_pending = (v->flags & TA_FLAG_CHANGE_PENDING) ? 1u : 0u;
        m.unoriented = (v->flags & TA_FLAG_UNORIENTED) ? 1u : 0u;
        m.mount_changes = (uint8_t)min_u32(v->mount_changes, 255u);
        m.ins_jumps = (uint8_t)min_u32(v->ins_jumps, 255u);
        (void)ta_can_ta_timing_pack(data, &m, 8);
        return s;
    }
    case TA_OUT_LEVER: {
        struct ta_can_ta_lever_t m;
        int32_t c;
        m.rolling_counter = counter;
        s += sat(v->lever[0], TA_R(1e-3), -(1L << 17), (1L << 17) - 1, &a);
        s += sat(v->lever[1], TA_R(1e-3), -(1L << 17), (1L << 17) - 1, &b);
        s += sat(v->lever[2], TA_R(1e-3), -(1L << 17), (1L << 17) - 1, &c);
        m.lever_x = a;
        m.lever_y = b;
        m.lever_z = c;
        (void)ta_can_ta_lever_pack(data, &m, 8);
        return s;
    }
    case TA_OUT_LEVER_SIGMA: {
        struct ta_can_ta_lever_sigma_t m;
        m.rolling_counter = counter;
        s += satu(v->sigma_lever[0], TA_R(1e-4), (1UL << 18) - 1, &u);
        s += satu(v->sigma_lever[1], TA_R(1e-4), (1UL << 18) - 1, &w);
        s += satu(v->sigma_lever[2], TA_R(1e-4), (1UL << 18) - 1, &z);
        m.sigma_lever_x = u;
        m.sigma_lever_y = w;
        m.sigma_lever_z = z;
        (void)ta_can_ta_lever_sigma_pack(data, &m, 8);
        return s;
    }
    case TA_OUT_GUIDANCE: {
        struct ta_can_ta_guidance_t m;
        int32_t c;
        m.rolling_counter = counter;
        m.next_manoeuvre = (uint8_t)(v->next_manoeuvre <= 5u ? v->next_manoeuvre : 5u);
        m.guidance_valid = v->guidance_valid ? 1u : 0u;
        s += sat(v->eta[0], 1, -1, 32767, &a);
        s += sat(v->eta[1], 1, -1, 32767, &b);
        s += sat(v->eta[2], 1, -1, 32767, &c);
        m.eta_d_theta = (int16_t)a;
        m.eta_d_gamma = (int16_t)b;
        m.eta_d_psi = (int16_t)c;
        (void)ta_can_ta_guidance_pack(data, &m, 8);
        return s;
    }
    default:
        return 1;
    }
}

int ta_codec_decode_imu(int msg, const uint8_t data[8], ta_imu_part *out)
{
    out->t_low = 0;
    out->v[0] = out->v[1] = out->v[2] = out->v[3] = 0;
    if (msg == TA_IMU_MSG_A) {
        struct ta_can_imu2_a_t m;
        (void)ta_can_imu2_a_unpack(&m, data, 8);
        out->counter = m.counter;
        out->t_low = m.time_low;
        out->v[0] = raw_to(m.d_ang_x, DANG_LSB);
        out->v[1] = raw_to(m.d_ang_y, DANG_LSB);
    } else {
        struct ta_can_imu2_b_t m;
        (void)ta_can_imu2_b_unpack(&m, data, 8);
        out->counter = m.counter;
        out->v[0] = raw_to(m.d_ang_z, DANG_LSB);
        out->v[1] = raw_to(m.d_vel_x, DVEL_LSB);
        out->v[2] = raw_to(m.d_vel_y, DVEL_LSB);
        out->v[3] = raw_to(m.d_vel_z, DVEL_LSB);
    }
    return 0;
}

int ta_codec_encode_imu(int msg, const ta_imu_part *in, uint8_t data[8])
{
    int s = 0;
    int32_t a, b, c, d;
    if (msg == TA_IMU_MSG_A) {
        struct ta_can_imu2_a_t m;
        m.counter = (uint8_t)(in->counter & 15u);
        m.time_low = in->t_low & 0xFFFFFFu;
        s += sat(in->v[0], DANG_LSB, -DANG_MAX - 1, DANG_MAX, &a);
        s += sat(in->v[1], DANG_LSB, -DANG_MAX - 1, DANG_MAX, &b);
        m.d_ang_x = a;
        m.d_ang_y = b;
        (void)ta_can_imu2_a_pack(data, &m, 8);
    } else {
        struct ta_can_imu2_b_t m;
        m.counter = (uint8_t)(in->counter & 15u);
        s += sat(in->v[0], DANG_LSB, -DANG_MAX - 1, DANG_MAX, &a);
        s += sat(in->v[1], DVEL_LSB, -DVEL_MAX - 1, DVEL_MAX, &b);
        s += sat(in->v[2], DVEL_LSB, -DVEL_MAX - 1, DVEL_MAX, &c);
        s += sat(in->v[3], DVEL_LSB, -DVEL_MAX - 1, DVEL_MAX, &d);
        m.d_ang_z = a;
        m.d_vel_x = (int16_t)b;
        m.d_vel_y = (int16_t)c;
        m.d_vel_z = (int16_t)d;
        (void)ta_can_imu2_b_pack(data, &m, 8);
    }
    return s;
}
