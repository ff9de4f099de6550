/**
 * @file ta_can.c
 *
 *
 * @copyright Copyright (c) 2018-2019 Erik Moqvist
 *
 * @par License
 * The MIT License (MIT)
 *
 * Permission is hereby granted, free of charge, to any person
 * obtaining a copy of this software and associated documentation
 * files (the "Software"), to deal in the Software without
 * restriction, including without limitation the rights to use, copy,
 * modify, merge, publish, distribute, sublicense, and/or sell copies
 * of the Software, and to permit persons to whom the Software is
 * furnished to do so, subject to the following conditions:
 *
 * The above copyright notice and this permission notice shall be
 * included in all copies or substantial portions of the Software.
 *
 * THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND,
 * EXPRESS OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF
 * MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND
 * NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT HOLDERS
 * BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY, WHETHER IN AN
 * ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM, OUT OF OR IN
 * CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
 * SOFTWARE.
 */

#include <math.h>
#include <string.h>

#include "ta_can.h"

static inline uint8_t pack_left_shift_u8(
    uint8_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint8_t)((uint8_t)(value << shift) & mask);
}

static inline uint8_t pack_left_shift_u16(
    uint16_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint8_t)((uint8_t)(value << shift) & mask);
}

static inline uint8_t pack_left_shift_u32(
    uint32_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint8_t)((uint8_t)(value << shift) & mask);
}

static inline uint8_t pack_left_shift_u64(
    uint64_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint8_t)((uint8_t)(value << shift) & mask);
}

static inline uint8_t pack_right_shift_u16(
    uint16_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint8_t)((uint8_t)(value >> shift) & mask);
}

static inline uint8_t pack_right_shift_u32(
    uint32_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint8_t)((uint8_t)(value >> shift) & mask);
}

static inline uint8_t pack_right_shift_u64(
    uint64_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint8_t)((uint8_t)(value >> shift) & mask);
}

static inline uint16_t unpack_left_shift_u16(
    uint8_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint16_t)((uint16_t)(value & mask) << shift);
}

static inline uint32_t unpack_left_shift_u32(
    uint8_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint32_t)((uint32_t)(value & mask) << shift);
}

static inline uint64_t unpack_left_shift_u64(
    uint8_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint64_t)((uint64_t)(value & mask) << shift);
}

static inline uint8_t unpack_right_shift_u8(
    uint8_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint8_t)((uint8_t)(value & mask) >> shift);
}

static inline uint16_t unpack_right_shift_u16(
    uint8_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint16_t)((uint16_t)(value & mask) >> shift);
}

static inline uint32_t unpack_right_shift_u32(
    uint8_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint32_t)((uint32_t)(value & mask) >> shift);
}

static inline uint64_t unpack_right_shift_u64(
    uint8_t value,
    uint8_t shift,
    uint8_t mask)
{
    return (uint64_t)((uint64_t)(value & mask) >> shift);
}

int ta_can_ins1_time_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_time_t *src_p,
    size_t size)
{
    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    dst_p[1] |= pack_left_shift_u8(src_p->att_valid, 0u, 0x01u);
    dst_p[1] |= pack_left_shift_u8(src_p->vel_valid, 1u, 0x02u);
    dst_p[1] |= pack_left_shift_u8(src_p->pos_valid, 2u, 0x04u);
    dst_p[1] |= pack_left_shift_u8(src_p->nav_ready, 3u, 0x08u);
    dst_p[2] |= pack_left_shift_u64(src_p->time_tag, 0u, 0xffu);
    dst_p[3] |= pack_right_shift_u64(src_p->time_tag, 8u, 0xffu);
    dst_p[4] |= pack_right_shift_u64(src_p->time_tag, 16u, 0xffu);
    dst_p[5] |= pack_right_shift_u64(src_p->time_tag, 24u, 0xffu);
    dst_p[6] |= pack_right_shift_u64(src_p->time_tag, 32u, 0xffu);
    dst_p[7] |= pack_right_shift_u64(src_p->time_tag, 40u, 0xffu);

    return (8);
}

int ta_can_ins1_time_unpack(
    struct ta_can_ins1_time_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    dst_p->att_valid = unpack_right_shift_u8(src_p[1], 0u, 0x01u);
    dst_p->vel_valid = unpack_right_shift_u8(src_p[1], 1u, 0x02u);
    dst_p->pos_valid = unpack_right_shift_u8(src_p[1], 2u, 0x04u);
    dst_p->nav_ready = unpack_right_shift_u8(src_p[1], 3u, 0x08u);
    dst_p->time_tag = unpack_right_shift_u64(src_p[2], 0u, 0xffu);
    dst_p->time_tag |= unpack_left_shift_u64(src_p[3], 8u, 0xffu);
    dst_p->time_tag |= unpack_left_shift_u64(src_p[4], 16u, 0xffu);
    dst_p->time_tag |= unpack_left_shift_u64(src_p[5], 24u, 0xffu);
    dst_p->time_tag |= unpack_left_shift_u64(src_p[6], 32u, 0xffu);
    dst_p->time_tag |= unpack_left_shift_u64(src_p[7], 40u, 0xffu);

    return (0);
}

int ta_can_ins1_time_init(struct ta_can_ins1_time_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins1_time_t));

    return 0;
}

uint8_t ta_can_ins1_time_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins1_time_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins1_time_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

uint8_t ta_can_ins1_time_att_valid_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins1_time_att_valid_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins1_time_att_valid_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ins1_time_vel_valid_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins1_time_vel_valid_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins1_time_vel_valid_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ins1_time_pos_valid_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins1_time_pos_valid_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins1_time_pos_valid_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ins1_time_nav_ready_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins1_time_nav_ready_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins1_time_nav_ready_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint64_t ta_can_ins1_time_time_tag_encode(double value)
{
    return (uint64_t)(round(value));
}

double ta_can_ins1_time_time_tag_decode(uint64_t value)
{
    return ((double)value);
}

bool ta_can_ins1_time_time_tag_is_in_range(uint64_t value)
{
    return (value <= 281474976710655ull);
}

int ta_can_ins1_attitude_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_attitude_t *src_p,
    size_t size)
{
    uint32_t pitch;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    dst_p[1] |= pack_left_shift_u32(src_p->heading, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(src_p->heading, 8u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(src_p->heading, 16u, 0xffu);
    dst_p[4] |= pack_right_shift_u32(src_p->heading, 24u, 0x0fu);
    pitch = (uint32_t)src_p->pitch;
    dst_p[4] |= pack_left_shift_u32(pitch, 4u, 0xf0u);
    dst_p[5] |= pack_right_shift_u32(pitch, 4u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(pitch, 12u, 0xffu);
    dst_p[7] |= pack_right_shift_u32(pitch, 20u, 0x7fu);

    return (8);
}

int ta_can_ins1_attitude_unpack(
    struct ta_can_ins1_attitude_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t pitch;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    dst_p->heading = unpack_right_shift_u32(src_p[1], 0u, 0xffu);
    dst_p->heading |= unpack_left_shift_u32(src_p[2], 8u, 0xffu);
    dst_p->heading |= unpack_left_shift_u32(src_p[3], 16u, 0xffu);
    dst_p->heading |= unpack_left_shift_u32(src_p[4], 24u, 0x0fu);
    pitch = unpack_right_shift_u32(src_p[4], 4u, 0xf0u);
    pitch |= unpack_left_shift_u32(src_p[5], 4u, 0xffu);
    pitch |= unpack_left_shift_u32(src_p[6], 12u, 0xffu);
    pitch |= unpack_left_shift_u32(src_p[7], 20u, 0x7fu);

    if ((pitch & (1u << 26)) != 0u) {
        pitch |= 0xf8000000u;
    }

    dst_p->pitch = (int32_t)pitch;

    return (0);
}

int ta_can_ins1_attitude_init(struct ta_can_ins1_attitude_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins1_attitude_t));

    return 0;
}

uint8_t ta_can_ins1_attitude_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins1_attitude_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins1_attitude_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

uint32_t ta_can_ins1_attitude_heading_encode(double value)
{
    return (uint32_t)(round(value / 2.5e-06));
}

double ta_can_ins1_attitude_heading_decode(uint32_t value)
{
    return ((double)value * 2.5e-06);
}

bool ta_can_ins1_attitude_heading_is_in_range(uint32_t value)
{
    return (value <= 144000000u);
}

int32_t ta_can_ins1_attitude_pitch_encode(double value)
{
    return (int32_t)(round(value / 2.5e-06));
}

double ta_can_ins1_attitude_pitch_decode(int32_t value)
{
    return ((double)value * 2.5e-06);
}

bool ta_can_ins1_attitude_pitch_is_in_range(int32_t value)
{
    return ((value >= -36000000) && (value <= 36000000));
}

int ta_can_ins1_roll_vel_e_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_roll_vel_e_t *src_p,
    size_t size)
{
    uint32_t roll;
    uint32_t vel_e;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    roll = (uint32_t)src_p->roll;
    dst_p[1] |= pack_left_shift_u32(roll, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(roll, 8u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(roll, 16u, 0xffu);
    dst_p[4] |= pack_right_shift_u32(roll, 24u, 0x0fu);
    vel_e = (uint32_t)src_p->vel_e;
    dst_p[4] |= pack_left_shift_u32(vel_e, 4u, 0xf0u);
    dst_p[5] |= pack_right_shift_u32(vel_e, 4u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(vel_e, 12u, 0xffu);
    dst_p[7] |= pack_right_shift_u32(vel_e, 20u, 0x0fu);

    return (8);
}

int ta_can_ins1_roll_vel_e_unpack(
    struct ta_can_ins1_roll_vel_e_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t roll;
    uint32_t vel_e;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    roll = unpack_right_shift_u32(src_p[1], 0u, 0xffu);
    roll |= unpack_left_shift_u32(src_p[2], 8u, 0xffu);
    roll |= unpack_left_shift_u32(src_p[3], 16u, 0xffu);
    roll |= unpack_left_shift_u32(src_p[4], 24u, 0x0fu);

    if ((roll & (1u << 27)) != 0u) {
        roll |= 0xf0000000u;
    }

    dst_p->roll = (int32_t)roll;
    vel_e = unpack_right_shift_u32(src_p[4], 4u, 0xf0u);
    vel_e |= unpack_left_shift_u32(src_p[5], 4u, 0xffu);
    vel_e |= unpack_left_shift_u32(src_p[6], 12u, 0xffu);
    vel_e |= unpack_left_shift_u32(src_p[7], 20u, 0x0fu);

    if ((vel_e & (1u << 23)) != 0u) {
        vel_e |= 0xff000000u;
    }

    dst_p->vel_e = (int32_t)vel_e;

    return (0);
}

int ta_can_ins1_roll_vel_e_init(struct ta_can_ins1_roll_vel_e_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins1_roll_vel_e_t));

    return 0;
}

uint8_t ta_can_ins1_roll_vel_e_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins1_roll_vel_e_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins1_roll_vel_e_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

int32_t ta_can_ins1_roll_vel_e_roll_encode(double value)
{
    return (int32_t)(round(value / 2.5e-06));
}

double ta_can_ins1_roll_vel_e_roll_decode(int32_t value)
{
    return ((double)value * 2.5e-06);
}

bool ta_can_ins1_roll_vel_e_roll_is_in_range(int32_t value)
{
    return ((value >= -72000000) && (value <= 72000000));
}

int32_t ta_can_ins1_roll_vel_e_vel_e_encode(double value)
{
    return (int32_t)(round(value / 5e-05));
}

double ta_can_ins1_roll_vel_e_vel_e_decode(int32_t value)
{
    return ((double)value * 5e-05);
}

bool ta_can_ins1_roll_vel_e_vel_e_is_in_range(int32_t value)
{
    return ((value >= -8388608) && (value <= 8388607));
}

int ta_can_ins1_vel_nu_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_vel_nu_t *src_p,
    size_t size)
{
    uint32_t vel_n;
    uint32_t vel_u;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    vel_n = (uint32_t)src_p->vel_n;
    dst_p[1] |= pack_left_shift_u32(vel_n, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(vel_n, 8u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(vel_n, 16u, 0xffu);
    vel_u = (uint32_t)src_p->vel_u;
    dst_p[4] |= pack_left_shift_u32(vel_u, 0u, 0xffu);
    dst_p[5] |= pack_right_shift_u32(vel_u, 8u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(vel_u, 16u, 0xffu);

    return (8);
}

int ta_can_ins1_vel_nu_unpack(
    struct ta_can_ins1_vel_nu_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t vel_n;
    uint32_t vel_u;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    vel_n = unpack_right_shift_u32(src_p[1], 0u, 0xffu);
    vel_n |= unpack_left_shift_u32(src_p[2], 8u, 0xffu);
    vel_n |= unpack_left_shift_u32(src_p[3], 16u, 0xffu);

    if ((vel_n & (1u << 23)) != 0u) {
        vel_n |= 0xff000000u;
    }

    dst_p->vel_n = (int32_t)vel_n;
    vel_u = unpack_right_shift_u32(src_p[4], 0u, 0xffu);
    vel_u |= unpack_left_shift_u32(src_p[5], 8u, 0xffu);
    vel_u |= unpack_left_shift_u32(src_p[6], 16u, 0xffu);

    if ((vel_u & (1u << 23)) != 0u) {
        vel_u |= 0xff000000u;
    }

    dst_p->vel_u = (int32_t)vel_u;

    return (0);
}

int ta_can_ins1_vel_nu_init(struct ta_can_ins1_vel_nu_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins1_vel_nu_t));

    return 0;
}

uint8_t ta_can_ins1_vel_nu_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins1_vel_nu_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins1_vel_nu_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

int32_t ta_can_ins1_vel_nu_vel_n_encode(double value)
{
    return (int32_t)(round(value / 5e-05));
}

double ta_can_ins1_vel_nu_vel_n_decode(int32_t value)
{
    return ((double)value * 5e-05);
}

bool ta_can_ins1_vel_nu_vel_n_is_in_range(int32_t value)
{
    return ((value >= -8388608) && (value <= 8388607));
}

int32_t ta_can_ins1_vel_nu_vel_u_encode(double value)
{
    return (int32_t)(round(value / 5e-05));
}

double ta_can_ins1_vel_nu_vel_u_decode(int32_t value)
{
    return ((double)value * 5e-05);
}

bool ta_can_ins1_vel_nu_vel_u_is_in_range(int32_t value)
{
    return ((value >= -8388608) && (value <= 8388607));
}

int ta_can_ins1_lat_alt_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_lat_alt_t *src_p,
    size_t size)
{
    uint32_t altitude;
    uint32_t latitude;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    latitude = (uint32_t)src_p->latitude;
    dst_p[1] |= pack_left_shift_u32(latitude, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(latitude, 8u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(latitude, 16u, 0xffu);
    dst_p[4] |= pack_right_shift_u32(latitude, 24u, 0x7fu);
    altitude = (uint32_t)src_p->altitude;
    dst_p[4] |= pack_left_shift_u32(altitude, 7u, 0x80u);
    dst_p[5] |= pack_right_shift_u32(altitude, 1u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(altitude, 9u, 0xffu);
    dst_p[7] |= pack_right_shift_u32(altitude, 17u, 0x7fu);

    return (8);
}

int ta_can_ins1_lat_alt_unpack(
    struct ta_can_ins1_lat_alt_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t altitude;
    uint32_t latitude;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    latitude = unpack_right_shift_u32(src_p[1], 0u, 0xffu);
    latitude |= unpack_left_shift_u32(src_p[2], 8u, 0xffu);
    latitude |= unpack_left_shift_u32(src_p[3], 16u, 0xffu);
    latitude |= unpack_left_shift_u32(src_p[4], 24u, 0x7fu);

    if ((latitude & (1u << 30)) != 0u) {
        latitude |= 0x80000000u;
    }

    dst_p->latitude = (int32_t)latitude;
    altitude = unpack_right_shift_u32(src_p[4], 7u, 0x80u);
    altitude |= unpack_left_shift_u32(src_p[5], 1u, 0xffu);
    altitude |= unpack_left_shift_u32(src_p[6], 9u, 0xffu);
    altitude |= unpack_left_shift_u32(src_p[7], 17u, 0x7fu);

    if ((altitude & (1u << 23)) != 0u) {
        altitude |= 0xff000000u;
    }

    dst_p->altitude = (int32_t)altitude;

    return (0);
}

int ta_can_ins1_lat_alt_init(struct ta_can_ins1_lat_alt_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins1_lat_alt_t));

    return 0;
}

uint8_t ta_can_ins1_lat_alt_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins1_lat_alt_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins1_lat_alt_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

int32_t ta_can_ins1_lat_alt_latitude_encode(double value)
{
    return (int32_t)(round(value / 1e-07));
}

double ta_can_ins1_lat_alt_latitude_decode(int32_t value)
{
    return ((double)value * 1e-07);
}

bool ta_can_ins1_lat_alt_latitude_is_in_range(int32_t value)
{
    return ((value >= -900000000) && (value <= 900000000));
}

int32_t ta_can_ins1_lat_alt_altitude_encode(double value)
{
    return (int32_t)(round(value / 0.01));
}

double ta_can_ins1_lat_alt_altitude_decode(int32_t value)
{
    return ((double)value * 0.01);
}

bool ta_can_ins1_lat_alt_altitude_is_in_range(int32_t value)
{
    return ((value >= -8388608) && (value <= 8388607));
}

int ta_can_ins1_longitude_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_longitude_t *src_p,
    size_t size)
{
    uint32_t longitude;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    longitude = (uint32_t)src_p->longitude;
    dst_p[1] |= pack_left_shift_u32(longitude, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(longitude, 8u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(longitude, 16u, 0xffu);
    dst_p[4] |= pack_right_shift_u32(longitude, 24u, 0xffu);

    return (8);
}

int ta_can_ins1_longitude_unpack(
    struct ta_can_ins1_longitude_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t longitude;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    longitude = unpack_right_shift_u32(src_p[1], 0u, 0xffu);
    longitude |= unpack_left_shift_u32(src_p[2], 8u, 0xffu);
    longitude |= unpack_left_shift_u32(src_p[3], 16u, 0xffu);
    longitude |= unpack_left_shift_u32(src_p[4], 24u, 0xffu);
    dst_p->longitude = (int32_t)longitude;

    return (0);
}

int ta_can_ins1_longitude_init(struct ta_can_ins1_longitude_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins1_longitude_t));

    return 0;
}

uint8_t ta_can_ins1_longitude_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins1_longitude_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins1_longitude_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

int32_t ta_can_ins1_longitude_longitude_encode(double value)
{
    return (int32_t)(round(value / 1e-07));
}

double ta_can_ins1_longitude_longitude_decode(int32_t value)
{
    return ((double)value * 1e-07);
}

bool ta_can_ins1_longitude_longitude_is_in_range(int32_t value)
{
    return ((value >= -1800000000) && (value <= 1800000000));
}

int ta_can_ins2_time_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_time_t *src_p,
    size_t size)
{
    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    dst_p[1] |= pack_left_shift_u8(src_p->att_valid, 0u, 0x01u);
    dst_p[1] |= pack_left_shift_u8(src_p->vel_valid, 1u, 0x02u);
    dst_p[1] |= pack_left_shift_u8(src_p->pos_valid, 2u, 0x04u);
    dst_p[1] |= pack_left_shift_u8(src_p->nav_ready, 3u, 0x08u);
    dst_p[2] |= pack_left_shift_u64(src_p->time_tag, 0u, 0xffu);
    dst_p[3] |= pack_right_shift_u64(src_p->time_tag, 8u, 0xffu);
    dst_p[4] |= pack_right_shift_u64(src_p->time_tag, 16u, 0xffu);
    dst_p[5] |= pack_right_shift_u64(src_p->time_tag, 24u, 0xffu);
    dst_p[6] |= pack_right_shift_u64(src_p->time_tag, 32u, 0xffu);
    dst_p[7] |= pack_right_shift_u64(src_p->time_tag, 40u, 0xffu);

    return (8);
}

int ta_can_ins2_time_unpack(
    struct ta_can_ins2_time_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    dst_p->att_valid = unpack_right_shift_u8(src_p[1], 0u, 0x01u);
    dst_p->vel_valid = unpack_right_shift_u8(src_p[1], 1u, 0x02u);
    dst_p->pos_valid = unpack_right_shift_u8(src_p[1], 2u, 0x04u);
    dst_p->nav_ready = unpack_right_shift_u8(src_p[1], 3u, 0x08u);
    dst_p->time_tag = unpack_right_shift_u64(src_p[2], 0u, 0xffu);
    dst_p->time_tag |= unpack_left_shift_u64(src_p[3], 8u, 0xffu);
    dst_p->time_tag |= unpack_left_shift_u64(src_p[4], 16u, 0xffu);
    dst_p->time_tag |= unpack_left_shift_u64(src_p[5], 24u, 0xffu);
    dst_p->time_tag |= unpack_left_shift_u64(src_p[6], 32u, 0xffu);
    dst_p->time_tag |= unpack_left_shift_u64(src_p[7], 40u, 0xffu);

    return (0);
}

int ta_can_ins2_time_init(struct ta_can_ins2_time_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins2_time_t));

    return 0;
}

uint8_t ta_can_ins2_time_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins2_time_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins2_time_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

uint8_t ta_can_ins2_time_att_valid_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins2_time_att_valid_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins2_time_att_valid_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ins2_time_vel_valid_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins2_time_vel_valid_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins2_time_vel_valid_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ins2_time_pos_valid_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins2_time_pos_valid_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins2_time_pos_valid_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ins2_time_nav_ready_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins2_time_nav_ready_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins2_time_nav_ready_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint64_t ta_can_ins2_time_time_tag_encode(double value)
{
    return (uint64_t)(round(value));
}

double ta_can_ins2_time_time_tag_decode(uint64_t value)
{
    return ((double)value);
}

bool ta_can_ins2_time_time_tag_is_in_range(uint64_t value)
{
    return (value <= 281474976710655ull);
}

int ta_can_ins2_attitude_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_attitude_t *src_p,
    size_t size)
{
    uint32_t pitch;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    dst_p[1] |= pack_left_shift_u32(src_p->heading, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(src_p->heading, 8u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(src_p->heading, 16u, 0xffu);
    dst_p[4] |= pack_right_shift_u32(src_p->heading, 24u, 0x0fu);
    pitch = (uint32_t)src_p->pitch;
    dst_p[4] |= pack_left_shift_u32(pitch, 4u, 0xf0u);
    dst_p[5] |= pack_right_shift_u32(pitch, 4u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(pitch, 12u, 0xffu);
    dst_p[7] |= pack_right_shift_u32(pitch, 20u, 0x7fu);

    return (8);
}

int ta_can_ins2_attitude_unpack(
    struct ta_can_ins2_attitude_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t pitch;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    dst_p->heading = unpack_right_shift_u32(src_p[1], 0u, 0xffu);
    dst_p->heading |= unpack_left_shift_u32(src_p[2], 8u, 0xffu);
    dst_p->heading |= unpack_left_shift_u32(src_p[3], 16u, 0xffu);
    dst_p->heading |= unpack_left_shift_u32(src_p[4], 24u, 0x0fu);
    pitch = unpack_right_shift_u32(src_p[4], 4u, 0xf0u);
    pitch |= unpack_left_shift_u32(src_p[5], 4u, 0xffu);
    pitch |= unpack_left_shift_u32(src_p[6], 12u, 0xffu);
    pitch |= unpack_left_shift_u32(src_p[7], 20u, 0x7fu);

    if ((pitch & (1u << 26)) != 0u) {
        pitch |= 0xf8000000u;
    }

    dst_p->pitch = (int32_t)pitch;

    return (0);
}

int ta_can_ins2_attitude_init(struct ta_can_ins2_attitude_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins2_attitude_t));

    return 0;
}

uint8_t ta_can_ins2_attitude_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins2_attitude_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins2_attitude_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

uint32_t ta_can_ins2_attitude_heading_encode(double value)
{
    return (uint32_t)(round(value / 2.5e-06));
}

double ta_can_ins2_attitude_heading_decode(uint32_t value)
{
    return ((double)value * 2.5e-06);
}

bool ta_can_ins2_attitude_heading_is_in_range(uint32_t value)
{
    return (value <= 144000000u);
}

int32_t ta_can_ins2_attitude_pitch_encode(double value)
{
    return (int32_t)(round(value / 2.5e-06));
}

double ta_can_ins2_attitude_pitch_decode(int32_t value)
{
    return ((double)value * 2.5e-06);
}

bool ta_can_ins2_attitude_pitch_is_in_range(int32_t value)
{
    return ((value >= -36000000) && (value <= 36000000));
}

int ta_can_ins2_roll_vel_e_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_roll_vel_e_t *src_p,
    size_t size)
{
    uint32_t roll;
    uint32_t vel_e;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    roll = (uint32_t)src_p->roll;
    dst_p[1] |= pack_left_shift_u32(roll, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(roll, 8u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(roll, 16u, 0xffu);
    dst_p[4] |= pack_right_shift_u32(roll, 24u, 0x0fu);
    vel_e = (uint32_t)src_p->vel_e;
    dst_p[4] |= pack_left_shift_u32(vel_e, 4u, 0xf0u);
    dst_p[5] |= pack_right_shift_u32(vel_e, 4u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(vel_e, 12u, 0xffu);
    dst_p[7] |= pack_right_shift_u32(vel_e, 20u, 0x0fu);

    return (8);
}

int ta_can_ins2_roll_vel_e_unpack(
    struct ta_can_ins2_roll_vel_e_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t roll;
    uint32_t vel_e;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    roll = unpack_right_shift_u32(src_p[1], 0u, 0xffu);
    roll |= unpack_left_shift_u32(src_p[2], 8u, 0xffu);
    roll |= unpack_left_shift_u32(src_p[3], 16u, 0xffu);
    roll |= unpack_left_shift_u32(src_p[4], 24u, 0x0fu);

    if ((roll & (1u << 27)) != 0u) {
        roll |= 0xf0000000u;
    }

    dst_p->roll = (int32_t)roll;
    vel_e = unpack_right_shift_u32(src_p[4], 4u, 0xf0u);
    vel_e |= unpack_left_shift_u32(src_p[5], 4u, 0xffu);
    vel_e |= unpack_left_shift_u32(src_p[6], 12u, 0xffu);
    vel_e |= unpack_left_shift_u32(src_p[7], 20u, 0x0fu);

    if ((vel_e & (1u << 23)) != 0u) {
        vel_e |= 0xff000000u;
    }

    dst_p->vel_e = (int32_t)vel_e;

    return (0);
}

int ta_can_ins2_roll_vel_e_init(struct ta_can_ins2_roll_vel_e_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins2_roll_vel_e_t));

    return 0;
}

uint8_t ta_can_ins2_roll_vel_e_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins2_roll_vel_e_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins2_roll_vel_e_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

int32_t ta_can_ins2_roll_vel_e_roll_encode(double value)
{
    return (int32_t)(round(value / 2.5e-06));
}

double ta_can_ins2_roll_vel_e_roll_decode(int32_t value)
{
    return ((double)value * 2.5e-06);
}

bool ta_can_ins2_roll_vel_e_roll_is_in_range(int32_t value)
{
    return ((value >= -72000000) && (value <= 72000000));
}

int32_t ta_can_ins2_roll_vel_e_vel_e_encode(double value)
{
    return (int32_t)(round(value / 5e-05));
}

double ta_can_ins2_roll_vel_e_vel_e_decode(int32_t value)
{
    return ((double)value * 5e-05);
}

bool ta_can_ins2_roll_vel_e_vel_e_is_in_range(int32_t value)
{
    return ((value >= -8388608) && (value <= 8388607));
}

int ta_can_ins2_vel_nu_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_vel_nu_t *src_p,
    size_t size)
{
    uint32_t vel_n;
    uint32_t vel_u;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    vel_n = (uint32_t)src_p->vel_n;
    dst_p[1] |= pack_left_shift_u32(vel_n, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(vel_n, 8u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(vel_n, 16u, 0xffu);
    vel_u = (uint32_t)src_p->vel_u;
    dst_p[4] |= pack_left_shift_u32(vel_u, 0u, 0xffu);
    dst_p[5] |= pack_right_shift_u32(vel_u, 8u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(vel_u, 16u, 0xffu);

    return (8);
}

int ta_can_ins2_vel_nu_unpack(
    struct ta_can_ins2_vel_nu_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t vel_n;
    uint32_t vel_u;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    vel_n = unpack_right_shift_u32(src_p[1], 0u, 0xffu);
    vel_n |= unpack_left_shift_u32(src_p[2], 8u, 0xffu);
    vel_n |= unpack_left_shift_u32(src_p[3], 16u, 0xffu);

    if ((vel_n & (1u << 23)) != 0u) {
        vel_n |= 0xff000000u;
    }

    dst_p->vel_n = (int32_t)vel_n;
    vel_u = unpack_right_shift_u32(src_p[4], 0u, 0xffu);
    vel_u |= unpack_left_shift_u32(src_p[5], 8u, 0xffu);
    vel_u |= unpack_left_shift_u32(src_p[6], 16u, 0xffu);

    if ((vel_u & (1u << 23)) != 0u) {
        vel_u |= 0xff000000u;
    }

    dst_p->vel_u = (int32_t)vel_u;

    return (0);
}

int ta_can_ins2_vel_nu_init(struct ta_can_ins2_vel_nu_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins2_vel_nu_t));

    return 0;
}

uint8_t ta_can_ins2_vel_nu_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins2_vel_nu_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins2_vel_nu_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

int32_t ta_can_ins2_vel_nu_vel_n_encode(double value)
{
    return (int32_t)(round(value / 5e-05));
}

double ta_can_ins2_vel_nu_vel_n_decode(int32_t value)
{
    return ((double)value * 5e-05);
}

bool ta_can_ins2_vel_nu_vel_n_is_in_range(int32_t value)
{
    return ((value >= -8388608) && (value <= 8388607));
}

int32_t ta_can_ins2_vel_nu_vel_u_encode(double value)
{
    return (int32_t)(round(value / 5e-05));
}

double ta_can_ins2_vel_nu_vel_u_decode(int32_t value)
{
    return ((double)value * 5e-05);
}

bool ta_can_ins2_vel_nu_vel_u_is_in_range(int32_t value)
{
    return ((value >= -8388608) && (value <= 8388607));
}

int ta_can_ins2_lat_alt_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_lat_alt_t *src_p,
    size_t size)
{
    uint32_t altitude;
    uint32_t latitude;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    latitude = (uint32_t)src_p->latitude;
    dst_p[1] |= pack_left_shift_u32(latitude, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(latitude, 8u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(latitude, 16u, 0xffu);
    dst_p[4] |= pack_right_shift_u32(latitude, 24u, 0x7fu);
    altitude = (uint32_t)src_p->altitude;
    dst_p[4] |= pack_left_shift_u32(altitude, 7u, 0x80u);
    dst_p[5] |= pack_right_shift_u32(altitude, 1u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(altitude, 9u, 0xffu);
    dst_p[7] |= pack_right_shift_u32(altitude, 17u, 0x7fu);

    return (8);
}

int ta_can_ins2_lat_alt_unpack(
    struct ta_can_ins2_lat_alt_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t altitude;
    uint32_t latitude;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    latitude = unpack_right_shift_u32(src_p[1], 0u, 0xffu);
    latitude |= unpack_left_shift_u32(src_p[2], 8u, 0xffu);
    latitude |= unpack_left_shift_u32(src_p[3], 16u, 0xffu);
    latitude |= unpack_left_shift_u32(src_p[4], 24u, 0x7fu);

    if ((latitude & (1u << 30)) != 0u) {
        latitude |= 0x80000000u;
    }

    dst_p->latitude = (int32_t)latitude;
    altitude = unpack_right_shift_u32(src_p[4], 7u, 0x80u);
    altitude |= unpack_left_shift_u32(src_p[5], 1u, 0xffu);
    altitude |= unpack_left_shift_u32(src_p[6], 9u, 0xffu);
    altitude |= unpack_left_shift_u32(src_p[7], 17u, 0x7fu);

    if ((altitude & (1u << 23)) != 0u) {
        altitude |= 0xff000000u;
    }

    dst_p->altitude = (int32_t)altitude;

    return (0);
}

int ta_can_ins2_lat_alt_init(struct ta_can_ins2_lat_alt_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins2_lat_alt_t));

    return 0;
}

uint8_t ta_can_ins2_lat_alt_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins2_lat_alt_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins2_lat_alt_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

int32_t ta_can_ins2_lat_alt_latitude_encode(double value)
{
    return (int32_t)(round(value / 1e-07));
}

double ta_can_ins2_lat_alt_latitude_decode(int32_t value)
{
    return ((double)value * 1e-07);
}

bool ta_can_ins2_lat_alt_latitude_is_in_range(int32_t value)
{
    return ((value >= -900000000) && (value <= 900000000));
}

int32_t ta_can_ins2_lat_alt_altitude_encode(double value)
{
    return (int32_t)(round(value / 0.01));
}

double ta_can_ins2_lat_alt_altitude_decode(int32_t value)
{
    return ((double)value * 0.01);
}

bool ta_can_ins2_lat_alt_altitude_is_in_range(int32_t value)
{
    return ((value >= -8388608) && (value <= 8388607));
}

int ta_can_ins2_longitude_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_longitude_t *src_p,
    size_t size)
{
    uint32_t longitude;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->epoch_counter, 0u, 0xffu);
    longitude = (uint32_t)src_p->longitude;
    dst_p[1] |= pack_left_shift_u32(longitude, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(longitude, 8u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(longitude, 16u, 0xffu);
    dst_p[4] |= pack_right_shift_u32(longitude, 24u, 0xffu);

    return (8);
}

int ta_can_ins2_longitude_unpack(
    struct ta_can_ins2_longitude_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t longitude;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->epoch_counter = unpack_right_shift_u8(src_p[0], 0u, 0xffu);
    longitude = unpack_right_shift_u32(src_p[1], 0u, 0xffu);
    longitude |= unpack_left_shift_u32(src_p[2], 8u, 0xffu);
    longitude |= unpack_left_shift_u32(src_p[3], 16u, 0xffu);
    longitude |= unpack_left_shift_u32(src_p[4], 24u, 0xffu);
    dst_p->longitude = (int32_t)longitude;

    return (0);
}

int ta_can_ins2_longitude_init(struct ta_can_ins2_longitude_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ins2_longitude_t));

    return 0;
}

uint8_t ta_can_ins2_longitude_epoch_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ins2_longitude_epoch_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ins2_longitude_epoch_counter_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

int32_t ta_can_ins2_longitude_longitude_encode(double value)
{
    return (int32_t)(round(value / 1e-07));
}

double ta_can_ins2_longitude_longitude_decode(int32_t value)
{
    return ((double)value * 1e-07);
}

bool ta_can_ins2_longitude_longitude_is_in_range(int32_t value)
{
    return ((value >= -1800000000) && (value <= 1800000000));
}

int ta_can_imu2_a_pack(
    uint8_t *dst_p,
    const struct ta_can_imu2_a_t *src_p,
    size_t size)
{
    uint32_t d_ang_x;
    uint32_t d_ang_y;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->counter, 0u, 0x0fu);
    dst_p[0] |= pack_left_shift_u32(src_p->time_low, 4u, 0xf0u);
    dst_p[1] |= pack_right_shift_u32(src_p->time_low, 4u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(src_p->time_low, 12u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(src_p->time_low, 20u, 0x0fu);
    d_ang_x = (uint32_t)src_p->d_ang_x;
    dst_p[3] |= pack_left_shift_u32(d_ang_x, 4u, 0xf0u);
    dst_p[4] |= pack_right_shift_u32(d_ang_x, 4u, 0xffu);
    dst_p[5] |= pack_right_shift_u32(d_ang_x, 12u, 0x3fu);
    d_ang_y = (uint32_t)src_p->d_ang_y;
    dst_p[5] |= pack_left_shift_u32(d_ang_y, 6u, 0xc0u);
    dst_p[6] |= pack_right_shift_u32(d_ang_y, 2u, 0xffu);
    dst_p[7] |= pack_right_shift_u32(d_ang_y, 10u, 0xffu);

    return (8);
}

int ta_can_imu2_a_unpack(
    struct ta_can_imu2_a_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t d_ang_x;
    uint32_t d_ang_y;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    dst_p->time_low = unpack_right_shift_u32(src_p[0], 4u, 0xf0u);
    dst_p->time_low |= unpack_left_shift_u32(src_p[1], 4u, 0xffu);
    dst_p->time_low |= unpack_left_shift_u32(src_p[2], 12u, 0xffu);
    dst_p->time_low |= unpack_left_shift_u32(src_p[3], 20u, 0x0fu);
    d_ang_x = unpack_right_shift_u32(src_p[3], 4u, 0xf0u);
    d_ang_x |= unpack_left_shift_u32(src_p[4], 4u, 0xffu);
    d_ang_x |= unpack_left_shift_u32(src_p[5], 12u, 0x3fu);

    if ((d_ang_x & (1u << 17)) != 0u) {
        d_ang_x |= 0xfffc0000u;
    }

    dst_p->d_ang_x = (int32_t)d_ang_x;
    d_ang_y = unpack_right_shift_u32(src_p[5], 6u, 0xc0u);
    d_ang_y |= unpack_left_shift_u32(src_p[6], 2u, 0xffu);
    d_ang_y |= unpack_left_shift_u32(src_p[7], 10u, 0xffu);

    if ((d_ang_y & (1u << 17)) != 0u) {
        d_ang_y |= 0xfffc0000u;
    }

    dst_p->d_ang_y = (int32_t)d_ang_y;

    return (0);
}

int ta_can_imu2_a_init(struct ta_can_imu2_a_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_imu2_a_t));

    return 0;
}

uint8_t ta_can_imu2_a_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_imu2_a_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_imu2_a_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

uint32_t ta_can_imu2_a_time_low_encode(double value)
{
    return (uint32_t)(round(value));
}

double ta_can_imu2_a_time_low_decode(uint32_t value)
{
    return ((double)value);
}

bool ta_can_imu2_a_time_low_is_in_range(uint32_t value)
{
    return (value <= 16777215u);
}

int32_t ta_can_imu2_a_d_ang_x_encode(double value)
{
    return (int32_t)(round(value / 2e-07));
}

double ta_can_imu2_a_d_ang_x_decode(int32_t value)
{
    return ((double)value * 2e-07);
}

bool ta_can_imu2_a_d_ang_x_is_in_range(int32_t value)
{
    return ((value >= -131072) && (value <= 131071));
}

int32_t ta_can_imu2_a_d_ang_y_encode(double value)
{
    return (int32_t)(round(value / 2e-07));
}

double ta_can_imu2_a_d_ang_y_decode(int32_t value)
{
    return ((double)value * 2e-07);
}

bool ta_can_imu2_a_d_ang_y_is_in_range(int32_t value)
{
    return ((value >= -131072) && (value <= 131071));
}

int ta_can_imu2_b_pack(
    uint8_t *dst_p,
    const struct ta_can_imu2_b_t *src_p,
    size_t size)
{
    uint16_t d_vel_x;
    uint16_t d_vel_y;
    uint16_t d_vel_z;
    uint32_t d_ang_z;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->counter, 0u, 0x0fu);
    d_ang_z = (uint32_t)src_p->d_ang_z;
    dst_p[0] |= pack_left_shift_u32(d_ang_z, 4u, 0xf0u);
    dst_p[1] |= pack_right_shift_u32(d_ang_z, 4u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(d_ang_z, 12u, 0x3fu);
    d_vel_x = (uint16_t)src_p->d_vel_x;
    dst_p[2] |= pack_left_shift_u16(d_vel_x, 6u, 0xc0u);
    dst_p[3] |= pack_right_shift_u16(d_vel_x, 2u, 0xffu);
    dst_p[4] |= pack_right_shift_u16(d_vel_x, 10u, 0x0fu);
    d_vel_y = (uint16_t)src_p->d_vel_y;
    dst_p[4] |= pack_left_shift_u16(d_vel_y, 4u, 0xf0u);
    dst_p[5] |= pack_right_shift_u16(d_vel_y, 4u, 0xffu);
    dst_p[6] |= pack_right_shift_u16(d_vel_y, 12u, 0x03u);
    d_vel_z = (uint16_t)src_p->d_vel_z;
    dst_p[6] |= pack_left_shift_u16(d_vel_z, 2u, 0xfcu);
    dst_p[7] |= pack_right_shift_u16(d_vel_z, 6u, 0xffu);

    return (8);
}

int ta_can_imu2_b_unpack(
    struct ta_can_imu2_b_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint16_t d_vel_x;
    uint16_t d_vel_y;
    uint16_t d_vel_z;
    uint32_t d_ang_z;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    d_ang_z = unpack_right_shift_u32(src_p[0], 4u, 0xf0u);
    d_ang_z |= unpack_left_shift_u32(src_p[1], 4u, 0xffu);
    d_ang_z |= unpack_left_shift_u32(src_p[2], 12u, 0x3fu);

    if ((d_ang_z & (1u << 17)) != 0u) {
        d_ang_z |= 0xfffc0000u;
    }

    dst_p->d_ang_z = (int32_t)d_ang_z;
    d_vel_x = unpack_right_shift_u16(src_p[2], 6u, 0xc0u);
    d_vel_x |= unpack_left_shift_u16(src_p[3], 2u, 0xffu);
    d_vel_x |= unpack_left_shift_u16(src_p[4], 10u, 0x0fu);

    if ((d_vel_x & (1u << 13)) != 0u) {
        d_vel_x |= 0xc000u;
    }

    dst_p->d_vel_x = (int16_t)d_vel_x;
    d_vel_y = unpack_right_shift_u16(src_p[4], 4u, 0xf0u);
    d_vel_y |= unpack_left_shift_u16(src_p[5], 4u, 0xffu);
    d_vel_y |= unpack_left_shift_u16(src_p[6], 12u, 0x03u);

    if ((d_vel_y & (1u << 13)) != 0u) {
        d_vel_y |= 0xc000u;
    }

    dst_p->d_vel_y = (int16_t)d_vel_y;
    d_vel_z = unpack_right_shift_u16(src_p[6], 2u, 0xfcu);
    d_vel_z |= unpack_left_shift_u16(src_p[7], 6u, 0xffu);

    if ((d_vel_z & (1u << 13)) != 0u) {
        d_vel_z |= 0xc000u;
    }

    dst_p->d_vel_z = (int16_t)d_vel_z;

    return (0);
}

int ta_can_imu2_b_init(struct ta_can_imu2_b_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_imu2_b_t));

    return 0;
}

uint8_t ta_can_imu2_b_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_imu2_b_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_imu2_b_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

int32_t ta_can_imu2_b_d_ang_z_encode(double value)
{
    return (int32_t)(round(value / 2e-07));
}

double ta_can_imu2_b_d_ang_z_decode(int32_t value)
{
    return ((double)value * 2e-07);
}

bool ta_can_imu2_b_d_ang_z_is_in_range(int32_t value)
{
    return ((value >= -131072) && (value <= 131071));
}

int16_t ta_can_imu2_b_d_vel_x_encode(double value)
{
    return (int16_t)(round(value / 0.0001));
}

double ta_can_imu2_b_d_vel_x_decode(int16_t value)
{
    return ((double)value * 0.0001);
}

bool ta_can_imu2_b_d_vel_x_is_in_range(int16_t value)
{
    return ((value >= -8192) && (value <= 8191));
}

int16_t ta_can_imu2_b_d_vel_y_encode(double value)
{
    return (int16_t)(round(value / 0.0001));
}

double ta_can_imu2_b_d_vel_y_decode(int16_t value)
{
    return ((double)value * 0.0001);
}

bool ta_can_imu2_b_d_vel_y_is_in_range(int16_t value)
{
    return ((value >= -8192) && (value <= 8191));
}

int16_t ta_can_imu2_b_d_vel_z_encode(double value)
{
    return (int16_t)(round(value / 0.0001));
}

double ta_can_imu2_b_d_vel_z_decode(int16_t value)
{
    return ((double)value * 0.0001);
}

bool ta_can_imu2_b_d_vel_z_is_in_range(int16_t value)
{
    return ((value >= -8192) && (value <= 8191));
}

int ta_can_ta_estimate_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_estimate_t *src_p,
    size_t size)
{
    uint32_t d_gamma;
    uint32_t d_theta;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->rolling_counter, 0u, 0x0fu);
    d_theta = (uint32_t)src_p->d_theta;
    dst_p[0] |= pack_left_shift_u32(d_theta, 4u, 0xf0u);
    dst_p[1] |= pack_right_shift_u32(d_theta, 4u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(d_theta, 12u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(d_theta, 20u, 0x07u);
    d_gamma = (uint32_t)src_p->d_gamma;
    dst_p[3] |= pack_left_shift_u32(d_gamma, 3u, 0xf8u);
    dst_p[4] |= pack_right_shift_u32(d_gamma, 5u, 0xffu);
    dst_p[5] |= pack_right_shift_u32(d_gamma, 13u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(d_gamma, 21u, 0x03u);
    dst_p[6] |= pack_left_shift_u8(src_p->conv_theta, 2u, 0x04u);
    dst_p[6] |= pack_left_shift_u8(src_p->conv_gamma, 3u, 0x08u);
    dst_p[6] |= pack_left_shift_u8(src_p->conv_psi, 4u, 0x10u);
    dst_p[6] |= pack_left_shift_u8(src_p->healthy, 5u, 0x20u);

    return (8);
}

int ta_can_ta_estimate_unpack(
    struct ta_can_ta_estimate_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t d_gamma;
    uint32_t d_theta;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->rolling_counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    d_theta = unpack_right_shift_u32(src_p[0], 4u, 0xf0u);
    d_theta |= unpack_left_shift_u32(src_p[1], 4u, 0xffu);
    d_theta |= unpack_left_shift_u32(src_p[2], 12u, 0xffu);
    d_theta |= unpack_left_shift_u32(src_p[3], 20u, 0x07u);

    if ((d_theta & (1u << 22)) != 0u) {
        d_theta |= 0xff800000u;
    }

    dst_p->d_theta = (int32_t)d_theta;
    d_gamma = unpack_right_shift_u32(src_p[3], 3u, 0xf8u);
    d_gamma |= unpack_left_shift_u32(src_p[4], 5u, 0xffu);
    d_gamma |= unpack_left_shift_u32(src_p[5], 13u, 0xffu);
    d_gamma |= unpack_left_shift_u32(src_p[6], 21u, 0x03u);

    if ((d_gamma & (1u << 22)) != 0u) {
        d_gamma |= 0xff800000u;
    }

    dst_p->d_gamma = (int32_t)d_gamma;
    dst_p->conv_theta = unpack_right_shift_u8(src_p[6], 2u, 0x04u);
    dst_p->conv_gamma = unpack_right_shift_u8(src_p[6], 3u, 0x08u);
    dst_p->conv_psi = unpack_right_shift_u8(src_p[6], 4u, 0x10u);
    dst_p->healthy = unpack_right_shift_u8(src_p[6], 5u, 0x20u);

    return (0);
}

int ta_can_ta_estimate_init(struct ta_can_ta_estimate_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ta_estimate_t));

    return 0;
}

uint8_t ta_can_ta_estimate_rolling_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_estimate_rolling_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_estimate_rolling_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

int32_t ta_can_ta_estimate_d_theta_encode(double value)
{
    return (int32_t)(round(value / 0.01));
}

double ta_can_ta_estimate_d_theta_decode(int32_t value)
{
    return ((double)value * 0.01);
}

bool ta_can_ta_estimate_d_theta_is_in_range(int32_t value)
{
    return ((value >= -4194304) && (value <= 4194303));
}

int32_t ta_can_ta_estimate_d_gamma_encode(double value)
{
    return (int32_t)(round(value / 0.01));
}

double ta_can_ta_estimate_d_gamma_decode(int32_t value)
{
    return ((double)value * 0.01);
}

bool ta_can_ta_estimate_d_gamma_is_in_range(int32_t value)
{
    return ((value >= -4194304) && (value <= 4194303));
}

uint8_t ta_can_ta_estimate_conv_theta_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_estimate_conv_theta_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_estimate_conv_theta_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_estimate_conv_gamma_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_estimate_conv_gamma_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_estimate_conv_gamma_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_estimate_conv_psi_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_estimate_conv_psi_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_estimate_conv_psi_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_estimate_healthy_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_estimate_healthy_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_estimate_healthy_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

int ta_can_ta_estimate_psi_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_estimate_psi_t *src_p,
    size_t size)
{
    uint32_t d_psi;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->rolling_counter, 0u, 0x0fu);
    d_psi = (uint32_t)src_p->d_psi;
    dst_p[0] |= pack_left_shift_u32(d_psi, 4u, 0xf0u);
    dst_p[1] |= pack_right_shift_u32(d_psi, 4u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(d_psi, 12u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(d_psi, 20u, 0x07u);
    dst_p[3] |= pack_left_shift_u32(src_p->time_tag_ms, 3u, 0xf8u);
    dst_p[4] |= pack_right_shift_u32(src_p->time_tag_ms, 5u, 0xffu);
    dst_p[5] |= pack_right_shift_u32(src_p->time_tag_ms, 13u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(src_p->time_tag_ms, 21u, 0xffu);
    dst_p[7] |= pack_right_shift_u32(src_p->time_tag_ms, 29u, 0x07u);

    return (8);
}

int ta_can_ta_estimate_psi_unpack(
    struct ta_can_ta_estimate_psi_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t d_psi;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->rolling_counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    d_psi = unpack_right_shift_u32(src_p[0], 4u, 0xf0u);
    d_psi |= unpack_left_shift_u32(src_p[1], 4u, 0xffu);
    d_psi |= unpack_left_shift_u32(src_p[2], 12u, 0xffu);
    d_psi |= unpack_left_shift_u32(src_p[3], 20u, 0x07u);

    if ((d_psi & (1u << 22)) != 0u) {
        d_psi |= 0xff800000u;
    }

    dst_p->d_psi = (int32_t)d_psi;
    dst_p->time_tag_ms = unpack_right_shift_u32(src_p[3], 3u, 0xf8u);
    dst_p->time_tag_ms |= unpack_left_shift_u32(src_p[4], 5u, 0xffu);
    dst_p->time_tag_ms |= unpack_left_shift_u32(src_p[5], 13u, 0xffu);
    dst_p->time_tag_ms |= unpack_left_shift_u32(src_p[6], 21u, 0xffu);
    dst_p->time_tag_ms |= unpack_left_shift_u32(src_p[7], 29u, 0x07u);

    return (0);
}

int ta_can_ta_estimate_psi_init(struct ta_can_ta_estimate_psi_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ta_estimate_psi_t));

    return 0;
}

uint8_t ta_can_ta_estimate_psi_rolling_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_estimate_psi_rolling_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_estimate_psi_rolling_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

int32_t ta_can_ta_estimate_psi_d_psi_encode(double value)
{
    return (int32_t)(round(value / 0.01));
}

double ta_can_ta_estimate_psi_d_psi_decode(int32_t value)
{
    return ((double)value * 0.01);
}

bool ta_can_ta_estimate_psi_d_psi_is_in_range(int32_t value)
{
    return ((value >= -4194304) && (value <= 4194303));
}

uint32_t ta_can_ta_estimate_psi_time_tag_ms_encode(double value)
{
    return (uint32_t)(round(value));
}

double ta_can_ta_estimate_psi_time_tag_ms_decode(uint32_t value)
{
    return ((double)value);
}

bool ta_can_ta_estimate_psi_time_tag_ms_is_in_range(uint32_t value)
{
    (void)value;

    return (true);
}

int ta_can_ta_sigma_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_sigma_t *src_p,
    size_t size)
{
    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->rolling_counter, 0u, 0x0fu);
    dst_p[0] |= pack_left_shift_u16(src_p->sigma_d_theta, 4u, 0xf0u);
    dst_p[1] |= pack_right_shift_u16(src_p->sigma_d_theta, 4u, 0xffu);
    dst_p[2] |= pack_right_shift_u16(src_p->sigma_d_theta, 12u, 0x0fu);
    dst_p[2] |= pack_left_shift_u16(src_p->sigma_d_gamma, 4u, 0xf0u);
    dst_p[3] |= pack_right_shift_u16(src_p->sigma_d_gamma, 4u, 0xffu);
    dst_p[4] |= pack_right_shift_u16(src_p->sigma_d_gamma, 12u, 0x0fu);
    dst_p[4] |= pack_left_shift_u16(src_p->sigma_d_psi, 4u, 0xf0u);
    dst_p[5] |= pack_right_shift_u16(src_p->sigma_d_psi, 4u, 0xffu);
    dst_p[6] |= pack_right_shift_u16(src_p->sigma_d_psi, 12u, 0x0fu);

    return (8);
}

int ta_can_ta_sigma_unpack(
    struct ta_can_ta_sigma_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->rolling_counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    dst_p->sigma_d_theta = unpack_right_shift_u16(src_p[0], 4u, 0xf0u);
    dst_p->sigma_d_theta |= unpack_left_shift_u16(src_p[1], 4u, 0xffu);
    dst_p->sigma_d_theta |= unpack_left_shift_u16(src_p[2], 12u, 0x0fu);
    dst_p->sigma_d_gamma = unpack_right_shift_u16(src_p[2], 4u, 0xf0u);
    dst_p->sigma_d_gamma |= unpack_left_shift_u16(src_p[3], 4u, 0xffu);
    dst_p->sigma_d_gamma |= unpack_left_shift_u16(src_p[4], 12u, 0x0fu);
    dst_p->sigma_d_psi = unpack_right_shift_u16(src_p[4], 4u, 0xf0u);
    dst_p->sigma_d_psi |= unpack_left_shift_u16(src_p[5], 4u, 0xffu);
    dst_p->sigma_d_psi |= unpack_left_shift_u16(src_p[6], 12u, 0x0fu);

    return (0);
}

int ta_can_ta_sigma_init(struct ta_can_ta_sigma_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ta_sigma_t));

    return 0;
}

uint8_t ta_can_ta_sigma_rolling_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_sigma_rolling_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_sigma_rolling_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

uint16_t ta_can_ta_sigma_sigma_d_theta_encode(double value)
{
    return (uint16_t)(round(value / 0.01));
}

double ta_can_ta_sigma_sigma_d_theta_decode(uint16_t value)
{
    return ((double)value * 0.01);
}

bool ta_can_ta_sigma_sigma_d_theta_is_in_range(uint16_t value)
{
    (void)value;

    return (true);
}

uint16_t ta_can_ta_sigma_sigma_d_gamma_encode(double value)
{
    return (uint16_t)(round(value / 0.01));
}

double ta_can_ta_sigma_sigma_d_gamma_decode(uint16_t value)
{
    return ((double)value * 0.01);
}

bool ta_can_ta_sigma_sigma_d_gamma_is_in_range(uint16_t value)
{
    (void)value;

    return (true);
}

uint16_t ta_can_ta_sigma_sigma_d_psi_encode(double value)
{
    return (uint16_t)(round(value / 0.01));
}

double ta_can_ta_sigma_sigma_d_psi_decode(uint16_t value)
{
    return ((double)value * 0.01);
}

bool ta_can_ta_sigma_sigma_d_psi_is_in_range(uint16_t value)
{
    (void)value;

    return (true);
}

int ta_can_ta_status_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_status_t *src_p,
    size_t size)
{
    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->rolling_counter, 0u, 0x0fu);
    dst_p[0] |= pack_left_shift_u8(src_p->ins1_alive, 4u, 0x10u);
    dst_p[0] |= pack_left_shift_u8(src_p->ins2_alive, 5u, 0x20u);
    dst_p[0] |= pack_left_shift_u8(src_p->healthy, 6u, 0x40u);
    dst_p[0] |= pack_left_shift_u8(src_p->model, 7u, 0x80u);
    dst_p[1] |= pack_left_shift_u32(src_p->epochs_processed, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(src_p->epochs_processed, 8u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(src_p->epochs_processed, 16u, 0xffu);
    dst_p[4] |= pack_left_shift_u16(src_p->updates_rejected, 0u, 0xffu);
    dst_p[5] |= pack_right_shift_u16(src_p->updates_rejected, 8u, 0xffu);
    dst_p[6] |= pack_left_shift_u8(src_p->worst_latency, 0u, 0xffu);
    dst_p[7] |= pack_left_shift_u8(src_p->bus_fault, 0u, 0x01u);
    dst_p[7] |= pack_left_shift_u8(src_p->overrun, 1u, 0x02u);
    dst_p[7] |= pack_left_shift_u8(src_p->resumed, 2u, 0x04u);
    dst_p[7] |= pack_left_shift_u8(src_p->tx_lost, 3u, 0x08u);
    dst_p[7] |= pack_left_shift_u8(src_p->unpaired, 4u, 0x10u);
    dst_p[7] |= pack_left_shift_u8(src_p->inconsistent, 5u, 0x20u);
    dst_p[7] |= pack_left_shift_u8(src_p->gated, 6u, 0x40u);
    dst_p[7] |= pack_left_shift_u8(src_p->mount_changed, 7u, 0x80u);

    return (8);
}

int ta_can_ta_status_unpack(
    struct ta_can_ta_status_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->rolling_counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    dst_p->ins1_alive = unpack_right_shift_u8(src_p[0], 4u, 0x10u);
    dst_p->ins2_alive = unpack_right_shift_u8(src_p[0], 5u, 0x20u);
    dst_p->healthy = unpack_right_shift_u8(src_p[0], 6u, 0x40u);
    dst_p->model = unpack_right_shift_u8(src_p[0], 7u, 0x80u);
    dst_p->epochs_processed = unpack_right_shift_u32(src_p[1], 0u, 0xffu);
    dst_p->epochs_processed |= unpack_left_shift_u32(src_p[2], 8u, 0xffu);
    dst_p->epochs_processed |= unpack_left_shift_u32(src_p[3], 16u, 0xffu);
    dst_p->updates_rejected = unpack_right_shift_u16(src_p[4], 0u, 0xffu);
    dst_p->updates_rejected |= unpack_left_shift_u16(src_p[5], 8u, 0xffu);
    dst_p->worst_latency = unpack_right_shift_u8(src_p[6], 0u, 0xffu);
    dst_p->bus_fault = unpack_right_shift_u8(src_p[7], 0u, 0x01u);
    dst_p->overrun = unpack_right_shift_u8(src_p[7], 1u, 0x02u);
    dst_p->resumed = unpack_right_shift_u8(src_p[7], 2u, 0x04u);
    dst_p->tx_lost = unpack_right_shift_u8(src_p[7], 3u, 0x08u);
    dst_p->unpaired = unpack_right_shift_u8(src_p[7], 4u, 0x10u);
    dst_p->inconsistent = unpack_right_shift_u8(src_p[7], 5u, 0x20u);
    dst_p->gated = unpack_right_shift_u8(src_p[7], 6u, 0x40u);
    dst_p->mount_changed = unpack_right_shift_u8(src_p[7], 7u, 0x80u);

    return (0);
}

int ta_can_ta_status_init(struct ta_can_ta_status_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ta_status_t));

    return 0;
}

uint8_t ta_can_ta_status_rolling_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_rolling_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_rolling_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

uint8_t ta_can_ta_status_ins1_alive_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_ins1_alive_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_ins1_alive_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_status_ins2_alive_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_ins2_alive_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_ins2_alive_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_status_healthy_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_healthy_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_healthy_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_status_model_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_model_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_model_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint32_t ta_can_ta_status_epochs_processed_encode(double value)
{
    return (uint32_t)(round(value));
}

double ta_can_ta_status_epochs_processed_decode(uint32_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_epochs_processed_is_in_range(uint32_t value)
{
    return (value <= 16777215u);
}

uint16_t ta_can_ta_status_updates_rejected_encode(double value)
{
    return (uint16_t)(round(value));
}

double ta_can_ta_status_updates_rejected_decode(uint16_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_updates_rejected_is_in_range(uint16_t value)
{
    (void)value;

    return (true);
}

uint8_t ta_can_ta_status_worst_latency_encode(double value)
{
    return (uint8_t)(round(value / 10.0));
}

double ta_can_ta_status_worst_latency_decode(uint8_t value)
{
    return ((double)value * 10.0);
}

bool ta_can_ta_status_worst_latency_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

uint8_t ta_can_ta_status_bus_fault_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_bus_fault_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_bus_fault_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_status_overrun_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_overrun_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_overrun_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_status_resumed_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_resumed_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_resumed_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_status_tx_lost_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_tx_lost_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_tx_lost_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_status_unpaired_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_unpaired_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_unpaired_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_status_inconsistent_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_inconsistent_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_inconsistent_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_status_gated_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_gated_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_gated_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_status_mount_changed_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_status_mount_changed_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_status_mount_changed_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

int ta_can_ta_comp_attitude_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_comp_attitude_t *src_p,
    size_t size)
{
    uint32_t pitch;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->rolling_counter, 0u, 0x0fu);
    dst_p[0] |= pack_left_shift_u32(src_p->heading, 4u, 0xf0u);
    dst_p[1] |= pack_right_shift_u32(src_p->heading, 4u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(src_p->heading, 12u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(src_p->heading, 20u, 0xffu);
    pitch = (uint32_t)src_p->pitch;
    dst_p[4] |= pack_left_shift_u32(pitch, 0u, 0xffu);
    dst_p[5] |= pack_right_shift_u32(pitch, 8u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(pitch, 16u, 0xffu);
    dst_p[7] |= pack_right_shift_u32(pitch, 24u, 0x07u);

    return (8);
}

int ta_can_ta_comp_attitude_unpack(
    struct ta_can_ta_comp_attitude_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t pitch;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->rolling_counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    dst_p->heading = unpack_right_shift_u32(src_p[0], 4u, 0xf0u);
    dst_p->heading |= unpack_left_shift_u32(src_p[1], 4u, 0xffu);
    dst_p->heading |= unpack_left_shift_u32(src_p[2], 12u, 0xffu);
    dst_p->heading |= unpack_left_shift_u32(src_p[3], 20u, 0xffu);
    pitch = unpack_right_shift_u32(src_p[4], 0u, 0xffu);
    pitch |= unpack_left_shift_u32(src_p[5], 8u, 0xffu);
    pitch |= unpack_left_shift_u32(src_p[6], 16u, 0xffu);
    pitch |= unpack_left_shift_u32(src_p[7], 24u, 0x07u);

    if ((pitch & (1u << 26)) != 0u) {
        pitch |= 0xf8000000u;
    }

    dst_p->pitch = (int32_t)pitch;

    return (0);
}

int ta_can_ta_comp_attitude_init(struct ta_can_ta_comp_attitude_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ta_comp_attitude_t));

    return 0;
}

uint8_t ta_can_ta_comp_attitude_rolling_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_comp_attitude_rolling_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_comp_attitude_rolling_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

uint32_t ta_can_ta_comp_attitude_heading_encode(double value)
{
    return (uint32_t)(round(value / 2.5e-06));
}

double ta_can_ta_comp_attitude_heading_decode(uint32_t value)
{
    return ((double)value * 2.5e-06);
}

bool ta_can_ta_comp_attitude_heading_is_in_range(uint32_t value)
{
    return (value <= 144000000u);
}

int32_t ta_can_ta_comp_attitude_pitch_encode(double value)
{
    return (int32_t)(round(value / 2.5e-06));
}

double ta_can_ta_comp_attitude_pitch_decode(int32_t value)
{
    return ((double)value * 2.5e-06);
}

bool ta_can_ta_comp_attitude_pitch_is_in_range(int32_t value)
{
    return ((value >= -36000000) && (value <= 36000000));
}

int ta_can_ta_comp_roll_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_comp_roll_t *src_p,
    size_t size)
{
    uint32_t roll;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->rolling_counter, 0u, 0x0fu);
    roll = (uint32_t)src_p->roll;
    dst_p[0] |= pack_left_shift_u32(roll, 4u, 0xf0u);
    dst_p[1] |= pack_right_shift_u32(roll, 4u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(roll, 12u, 0xffu);
    dst_p[3] |= pack_right_shift_u32(roll, 20u, 0xffu);

    return (8);
}

int ta_can_ta_comp_roll_unpack(
    struct ta_can_ta_comp_roll_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t roll;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->rolling_counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    roll = unpack_right_shift_u32(src_p[0], 4u, 0xf0u);
    roll |= unpack_left_shift_u32(src_p[1], 4u, 0xffu);
    roll |= unpack_left_shift_u32(src_p[2], 12u, 0xffu);
    roll |= unpack_left_shift_u32(src_p[3], 20u, 0xffu);

    if ((roll & (1u << 27)) != 0u) {
        roll |= 0xf0000000u;
    }

    dst_p->roll = (int32_t)roll;

    return (0);
}

int ta_can_ta_comp_roll_init(struct ta_can_ta_comp_roll_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ta_comp_roll_t));

    return 0;
}

uint8_t ta_can_ta_comp_roll_rolling_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_comp_roll_rolling_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_comp_roll_rolling_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

int32_t ta_can_ta_comp_roll_roll_encode(double value)
{
    return (int32_t)(round(value / 2.5e-06));
}

double ta_can_ta_comp_roll_roll_decode(int32_t value)
{
    return ((double)value * 2.5e-06);
}

bool ta_can_ta_comp_roll_roll_is_in_range(int32_t value)
{
    return ((value >= -72000000) && (value <= 72000000));
}

int ta_can_ta_timing_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_timing_t *src_p,
    size_t size)
{
    uint32_t time_offset;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->rolling_counter, 0u, 0x0fu);
    time_offset = (uint32_t)src_p->time_offset;
    dst_p[0] |= pack_left_shift_u32(time_offset, 4u, 0xf0u);
    dst_p[1] |= pack_right_shift_u32(time_offset, 4u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(time_offset, 12u, 0xffu);
    dst_p[3] |= pack_left_shift_u16(src_p->sigma_time_offset, 0u, 0xffu);
    dst_p[4] |= pack_right_shift_u16(src_p->sigma_time_offset, 8u, 0xffu);
    dst_p[5] |= pack_left_shift_u8(src_p->conv_time, 0u, 0x01u);
    dst_p[5] |= pack_left_shift_u8(src_p->conv_lever, 1u, 0x02u);
    dst_p[5] |= pack_left_shift_u8(src_p->time_unaligned, 2u, 0x04u);
    dst_p[5] |= pack_left_shift_u8(src_p->time_estimated, 3u, 0x08u);
    dst_p[5] |= pack_left_shift_u8(src_p->lever_estimated, 4u, 0x10u);
    dst_p[5] |= pack_left_shift_u8(src_p->change_pending, 5u, 0x20u);
    dst_p[5] |= pack_left_shift_u8(src_p->unoriented, 6u, 0x40u);
    dst_p[6] |= pack_left_shift_u8(src_p->mount_changes, 0u, 0xffu);
    dst_p[7] |= pack_left_shift_u8(src_p->ins_jumps, 0u, 0xffu);

    return (8);
}

int ta_can_ta_timing_unpack(
    struct ta_can_ta_timing_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t time_offset;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->rolling_counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    time_offset = unpack_right_shift_u32(src_p[0], 4u, 0xf0u);
    time_offset |= unpack_left_shift_u32(src_p[1], 4u, 0xffu);
    time_offset |= unpack_left_shift_u32(src_p[2], 12u, 0xffu);

    if ((time_offset & (1u << 19)) != 0u) {
        time_offset |= 0xfff00000u;
    }

    dst_p->time_offset = (int32_t)time_offset;
    dst_p->sigma_time_offset = unpack_right_shift_u16(src_p[3], 0u, 0xffu);
    dst_p->sigma_time_offset |= unpack_left_shift_u16(src_p[4], 8u, 0xffu);
    dst_p->conv_time = unpack_right_shift_u8(src_p[5], 0u, 0x01u);
    dst_p->conv_lever = unpack_right_shift_u8(src_p[5], 1u, 0x02u);
    dst_p->time_unaligned = unpack_right_shift_u8(src_p[5], 2u, 0x04u);
    dst_p->time_estimated = unpack_right_shift_u8(src_p[5], 3u, 0x08u);
    dst_p->lever_estimated = unpack_right_shift_u8(src_p[5], 4u, 0x10u);
    dst_p->change_pending = unpack_right_shift_u8(src_p[5], 5u, 0x20u);
    dst_p->unoriented = unpack_right_shift_u8(src_p[5], 6u, 0x40u);
    dst_p->mount_changes = unpack_right_shift_u8(src_p[6], 0u, 0xffu);
    dst_p->ins_jumps = unpack_right_shift_u8(src_p[7], 0u, 0xffu);

    return (0);
}

int ta_can_ta_timing_init(struct ta_can_ta_timing_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ta_timing_t));

    return 0;
}

uint8_t ta_can_ta_timing_rolling_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_timing_rolling_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_timing_rolling_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

int32_t ta_can_ta_timing_time_offset_encode(double value)
{
    return (int32_t)(round(value / 0.001));
}

double ta_can_ta_timing_time_offset_decode(int32_t value)
{
    return ((double)value * 0.001);
}

bool ta_can_ta_timing_time_offset_is_in_range(int32_t value)
{
    return ((value >= -524288) && (value <= 524287));
}

uint16_t ta_can_ta_timing_sigma_time_offset_encode(double value)
{
    return (uint16_t)(round(value / 0.001));
}

double ta_can_ta_timing_sigma_time_offset_decode(uint16_t value)
{
    return ((double)value * 0.001);
}

bool ta_can_ta_timing_sigma_time_offset_is_in_range(uint16_t value)
{
    (void)value;

    return (true);
}

uint8_t ta_can_ta_timing_conv_time_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_timing_conv_time_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_timing_conv_time_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_timing_conv_lever_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_timing_conv_lever_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_timing_conv_lever_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_timing_time_unaligned_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_timing_time_unaligned_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_timing_time_unaligned_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_timing_time_estimated_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_timing_time_estimated_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_timing_time_estimated_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_timing_lever_estimated_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_timing_lever_estimated_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_timing_lever_estimated_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_timing_change_pending_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_timing_change_pending_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_timing_change_pending_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_timing_unoriented_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_timing_unoriented_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_timing_unoriented_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

uint8_t ta_can_ta_timing_mount_changes_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_timing_mount_changes_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_timing_mount_changes_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

uint8_t ta_can_ta_timing_ins_jumps_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_timing_ins_jumps_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_timing_ins_jumps_is_in_range(uint8_t value)
{
    (void)value;

    return (true);
}

int ta_can_ta_lever_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_lever_t *src_p,
    size_t size)
{
    uint32_t lever_x;
    uint32_t lever_y;
    uint32_t lever_z;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->rolling_counter, 0u, 0x0fu);
    lever_x = (uint32_t)src_p->lever_x;
    dst_p[0] |= pack_left_shift_u32(lever_x, 4u, 0xf0u);
    dst_p[1] |= pack_right_shift_u32(lever_x, 4u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(lever_x, 12u, 0x3fu);
    lever_y = (uint32_t)src_p->lever_y;
    dst_p[2] |= pack_left_shift_u32(lever_y, 6u, 0xc0u);
    dst_p[3] |= pack_right_shift_u32(lever_y, 2u, 0xffu);
    dst_p[4] |= pack_right_shift_u32(lever_y, 10u, 0xffu);
    lever_z = (uint32_t)src_p->lever_z;
    dst_p[5] |= pack_left_shift_u32(lever_z, 0u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(lever_z, 8u, 0xffu);
    dst_p[7] |= pack_right_shift_u32(lever_z, 16u, 0x03u);

    return (8);
}

int ta_can_ta_lever_unpack(
    struct ta_can_ta_lever_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint32_t lever_x;
    uint32_t lever_y;
    uint32_t lever_z;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->rolling_counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    lever_x = unpack_right_shift_u32(src_p[0], 4u, 0xf0u);
    lever_x |= unpack_left_shift_u32(src_p[1], 4u, 0xffu);
    lever_x |= unpack_left_shift_u32(src_p[2], 12u, 0x3fu);

    if ((lever_x & (1u << 17)) != 0u) {
        lever_x |= 0xfffc0000u;
    }

    dst_p->lever_x = (int32_t)lever_x;
    lever_y = unpack_right_shift_u32(src_p[2], 6u, 0xc0u);
    lever_y |= unpack_left_shift_u32(src_p[3], 2u, 0xffu);
    lever_y |= unpack_left_shift_u32(src_p[4], 10u, 0xffu);

    if ((lever_y & (1u << 17)) != 0u) {
        lever_y |= 0xfffc0000u;
    }

    dst_p->lever_y = (int32_t)lever_y;
    lever_z = unpack_right_shift_u32(src_p[5], 0u, 0xffu);
    lever_z |= unpack_left_shift_u32(src_p[6], 8u, 0xffu);
    lever_z |= unpack_left_shift_u32(src_p[7], 16u, 0x03u);

    if ((lever_z & (1u << 17)) != 0u) {
        lever_z |= 0xfffc0000u;
    }

    dst_p->lever_z = (int32_t)lever_z;

    return (0);
}

int ta_can_ta_lever_init(struct ta_can_ta_lever_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ta_lever_t));

    return 0;
}

uint8_t ta_can_ta_lever_rolling_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_lever_rolling_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_lever_rolling_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

int32_t ta_can_ta_lever_lever_x_encode(double value)
{
    return (int32_t)(round(value / 0.001));
}

double ta_can_ta_lever_lever_x_decode(int32_t value)
{
    return ((double)value * 0.001);
}

bool ta_can_ta_lever_lever_x_is_in_range(int32_t value)
{
    return ((value >= -131072) && (value <= 131071));
}

int32_t ta_can_ta_lever_lever_y_encode(double value)
{
    return (int32_t)(round(value / 0.001));
}

double ta_can_ta_lever_lever_y_decode(int32_t value)
{
    return ((double)value * 0.001);
}

bool ta_can_ta_lever_lever_y_is_in_range(int32_t value)
{
    return ((value >= -131072) && (value <= 131071));
}

int32_t ta_can_ta_lever_lever_z_encode(double value)
{
    return (int32_t)(round(value / 0.001));
}

double ta_can_ta_lever_lever_z_decode(int32_t value)
{
    return ((double)value * 0.001);
}

bool ta_can_ta_lever_lever_z_is_in_range(int32_t value)
{
    return ((value >= -131072) && (value <= 131071));
}

int ta_can_ta_lever_sigma_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_lever_sigma_t *src_p,
    size_t size)
{
    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->rolling_counter, 0u, 0x0fu);
    dst_p[0] |= pack_left_shift_u32(src_p->sigma_lever_x, 4u, 0xf0u);
    dst_p[1] |= pack_right_shift_u32(src_p->sigma_lever_x, 4u, 0xffu);
    dst_p[2] |= pack_right_shift_u32(src_p->sigma_lever_x, 12u, 0x3fu);
    dst_p[2] |= pack_left_shift_u32(src_p->sigma_lever_y, 6u, 0xc0u);
    dst_p[3] |= pack_right_shift_u32(src_p->sigma_lever_y, 2u, 0xffu);
    dst_p[4] |= pack_right_shift_u32(src_p->sigma_lever_y, 10u, 0xffu);
    dst_p[5] |= pack_left_shift_u32(src_p->sigma_lever_z, 0u, 0xffu);
    dst_p[6] |= pack_right_shift_u32(src_p->sigma_lever_z, 8u, 0xffu);
    dst_p[7] |= pack_right_shift_u32(src_p->sigma_lever_z, 16u, 0x03u);

    return (8);
}

int ta_can_ta_lever_sigma_unpack(
    struct ta_can_ta_lever_sigma_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->rolling_counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    dst_p->sigma_lever_x = unpack_right_shift_u32(src_p[0], 4u, 0xf0u);
    dst_p->sigma_lever_x |= unpack_left_shift_u32(src_p[1], 4u, 0xffu);
    dst_p->sigma_lever_x |= unpack_left_shift_u32(src_p[2], 12u, 0x3fu);
    dst_p->sigma_lever_y = unpack_right_shift_u32(src_p[2], 6u, 0xc0u);
    dst_p->sigma_lever_y |= unpack_left_shift_u32(src_p[3], 2u, 0xffu);
    dst_p->sigma_lever_y |= unpack_left_shift_u32(src_p[4], 10u, 0xffu);
    dst_p->sigma_lever_z = unpack_right_shift_u32(src_p[5], 0u, 0xffu);
    dst_p->sigma_lever_z |= unpack_left_shift_u32(src_p[6], 8u, 0xffu);
    dst_p->sigma_lever_z |= unpack_left_shift_u32(src_p[7], 16u, 0x03u);

    return (0);
}

int ta_can_ta_lever_sigma_init(struct ta_can_ta_lever_sigma_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ta_lever_sigma_t));

    return 0;
}

uint8_t ta_can_ta_lever_sigma_rolling_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_lever_sigma_rolling_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_lever_sigma_rolling_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

uint32_t ta_can_ta_lever_sigma_sigma_lever_x_encode(double value)
{
    return (uint32_t)(round(value / 0.0001));
}

double ta_can_ta_lever_sigma_sigma_lever_x_decode(uint32_t value)
{
    return ((double)value * 0.0001);
}

bool ta_can_ta_lever_sigma_sigma_lever_x_is_in_range(uint32_t value)
{
    return (value <= 262143u);
}

uint32_t ta_can_ta_lever_sigma_sigma_lever_y_encode(double value)
{
    return (uint32_t)(round(value / 0.0001));
}

double ta_can_ta_lever_sigma_sigma_lever_y_decode(uint32_t value)
{
    return ((double)value * 0.0001);
}

bool ta_can_ta_lever_sigma_sigma_lever_y_is_in_range(uint32_t value)
{
    return (value <= 262143u);
}

uint32_t ta_can_ta_lever_sigma_sigma_lever_z_encode(double value)
{
    return (uint32_t)(round(value / 0.0001));
}

double ta_can_ta_lever_sigma_sigma_lever_z_decode(uint32_t value)
{
    return ((double)value * 0.0001);
}

bool ta_can_ta_lever_sigma_sigma_lever_z_is_in_range(uint32_t value)
{
    return (value <= 262143u);
}

int ta_can_ta_guidance_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_guidance_t *src_p,
    size_t size)
{
    uint16_t eta_d_gamma;
    uint16_t eta_d_psi;
    uint16_t eta_d_theta;

    if (size < 8u) {
        return (-EINVAL);
    }

    memset(&dst_p[0], 0, 8);

    dst_p[0] |= pack_left_shift_u8(src_p->rolling_counter, 0u, 0x0fu);
    dst_p[0] |= pack_left_shift_u8(src_p->next_manoeuvre, 4u, 0x70u);
    dst_p[0] |= pack_left_shift_u8(src_p->guidance_valid, 7u, 0x80u);
    eta_d_theta = (uint16_t)src_p->eta_d_theta;
    dst_p[1] |= pack_left_shift_u16(eta_d_theta, 0u, 0xffu);
    dst_p[2] |= pack_right_shift_u16(eta_d_theta, 8u, 0xffu);
    eta_d_gamma = (uint16_t)src_p->eta_d_gamma;
    dst_p[3] |= pack_left_shift_u16(eta_d_gamma, 0u, 0xffu);
    dst_p[4] |= pack_right_shift_u16(eta_d_gamma, 8u, 0xffu);
    eta_d_psi = (uint16_t)src_p->eta_d_psi;
    dst_p[5] |= pack_left_shift_u16(eta_d_psi, 0u, 0xffu);
    dst_p[6] |= pack_right_shift_u16(eta_d_psi, 8u, 0xffu);

    return (8);
}

int ta_can_ta_guidance_unpack(
    struct ta_can_ta_guidance_t *dst_p,
    const uint8_t *src_p,
    size_t size)
{
    uint16_t eta_d_gamma;
    uint16_t eta_d_psi;
    uint16_t eta_d_theta;

    if (size < 8u) {
        return (-EINVAL);
    }

    dst_p->rolling_counter = unpack_right_shift_u8(src_p[0], 0u, 0x0fu);
    dst_p->next_manoeuvre = unpack_right_shift_u8(src_p[0], 4u, 0x70u);
    dst_p->guidance_valid = unpack_right_shift_u8(src_p[0], 7u, 0x80u);
    eta_d_theta = unpack_right_shift_u16(src_p[1], 0u, 0xffu);
    eta_d_theta |= unpack_left_shift_u16(src_p[2], 8u, 0xffu);
    dst_p->eta_d_theta = (int16_t)eta_d_theta;
    eta_d_gamma = unpack_right_shift_u16(src_p[3], 0u, 0xffu);
    eta_d_gamma |= unpack_left_shift_u16(src_p[4], 8u, 0xffu);
    dst_p->eta_d_gamma = (int16_t)eta_d_gamma;
    eta_d_psi = unpack_right_shift_u16(src_p[5], 0u, 0xffu);
    eta_d_psi |= unpack_left_shift_u16(src_p[6], 8u, 0xffu);
    dst_p->eta_d_psi = (int16_t)eta_d_psi;

    return (0);
}

int ta_can_ta_guidance_init(struct ta_can_ta_guidance_t *msg_p)
{
    if (msg_p == NULL) return -1;

    memset(msg_p, 0, sizeof(struct ta_can_ta_guidance_t));

    return 0;
}

uint8_t ta_can_ta_guidance_rolling_counter_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_guidance_rolling_counter_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_guidance_rolling_counter_is_in_range(uint8_t value)
{
    return (value <= 15u);
}

uint8_t ta_can_ta_guidance_next_manoeuvre_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_guidance_next_manoeuvre_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_guidance_next_manoeuvre_is_in_range(uint8_t value)
{
    return (value <= 5u);
}

uint8_t ta_can_ta_guidance_guidance_valid_encode(double value)
{
    return (uint8_t)(round(value));
}

double ta_can_ta_guidance_guidance_valid_decode(uint8_t value)
{
    return ((double)value);
}

bool ta_can_ta_guidance_guidance_valid_is_in_range(uint8_t value)
{
    return (value <= 1u);
}

int16_t ta_can_ta_guidance_eta_d_theta_encode(double value)
{
    return (int16_t)(round(value));
}

double ta_can_ta_guidance_eta_d_theta_decode(int16_t value)
{
    return ((double)value);
}

bool ta_can_ta_guidance_eta_d_theta_is_in_range(int16_t value)
{
    return (value >= -1);
}

int16_t ta_can_ta_guidance_eta_d_gamma_encode(double value)
{
    return (int16_t)(round(value));
}

double ta_can_ta_guidance_eta_d_gamma_decode(int16_t value)
{
    return ((double)value);
}

bool ta_can_ta_guidance_eta_d_gamma_is_in_range(int16_t value)
{
    return (value >= -1);
}

int16_t ta_can_ta_guidance_eta_d_psi_encode(double value)
{
    return (int16_t)(round(value));
}

double ta_can_ta_guidance_eta_d_psi_decode(int16_t value)
{
    return ((double)value);
}

bool ta_can_ta_guidance_eta_d_psi_is_in_range(int16_t value)
{
    return (value >= -1);
}
