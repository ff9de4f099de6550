/*
 * Physical values <-> the frames of dbc/twinalign.dbc, on top of the pack/unpack code cantools
 * generates (generated/ta_can.c). Internal to the core. The generated per-signal encode and
 * decode helpers work in double; these convert raw integers with ta_real arithmetic instead,
 * so that float builds carry no double emulation, and check every range before packing
 * (the generated encode of an out-of-range value is undefined behaviour).
 * INS2's messages have INS1's layout (tests/python/test_dbc.py holds them equal), so both
 * are decoded with INS1's functions.
 */
#ifndef TWINALIGN_CAN_CODEC_H
#define TWINALIGN_CAN_CODEC_H

#include <stdint.h>

#include "twinalign/bus.h"
#include "vendor/vendor.h"  /* the validity bits (TA_VALID_*, TA_NAV_READY) */

/** Message indices within an INS's six (ID = base + index). */
enum { TA_MSG_TIME, TA_MSG_ATTITUDE, TA_MSG_ROLL_VEL_E, TA_MSG_VEL_NU, TA_MSG_LAT_ALT,
       TA_MSG_LONGITUDE };

/** What one INS frame carries. v[] by message: Attitude heading, pitch [rad]; RollVelE roll
 * [rad], v_E [m/s]; VelNU v_N, v_U [m/s]; LatAlt lat [rad], alt [m]; Longitude lon [rad]. */
typedef struct {
    uint8_t counter;
    uint8_t flags;   /* Time only */
    uint64_t tag;    /* Time only: raw 48-bit microseconds */
    ta_real v[2];
} ta_ins_part;

/** Decode message msg (TA_MSG_*) from 8 data bytes. Returns 0, or -1 if a signal is outside
 * its DBC range. O(1). */
int ta_codec_decode_ins(int msg, const uint8_t data[8], ta_ins_part *out);

/** Encode message msg of an INS epoch (the inverse, for tests and simulators on the target).
 * Returns 0, or 1 if a value was saturated to its range. */
int ta_codec_encode_ins(int msg, const ta_ins_part *in, uint8_t data[8]);


/** What one IMU frame carries. A: t_low (24 bits of the time tag, us), v[0], v[1] = angular
 * increments x, y [rad]; B: v[0] = angular increment z [rad], v[1..3] = velocity increments
 * x, y, z [m/s] (INS2's body axes right, forward, up). */
typedef struct {
    uint8_t counter;  /* 4 bits */
    uint32_t t_low;
    ta_real v[4];
} ta_imu_part;

/** Decode IMU message msg (TA_IMU_MSG_*). Returns 0 (the signals span their whole raw
 * ranges: nothing to refuse). O(1). */
int ta_codec_decode_imu(int msg, const uint8_t data[8], ta_imu_part *out);

/** Encode IMU message msg: each increment rounded to its LSB. Returns the number of values
 * saturated to their range (0 normally). O(1). */
int ta_codec_encode_imu(int msg, const ta_imu_part *in, uint8_t data[8]);

/** Everything the ten output messages carry. */
typedef struct {
    ta_real angle[3], sigma[3];  /* [rad] */
    int64_t t_us;
    uint32_t flags;              /* TA_FLAG_* */
    ta_real comp[3];             /* compensated heading, pitch, roll [rad] */
    int ins_alive[2];
    int unpaired;              /* both alive, nothing paired for a stream timeout */
    int model;
    uint32_t epochs, rejected, latency_us, host_flags;
    ta_real time_offset, sigma_time_offset;   /* [s] */
    ta_real lever[3], sigma_lever[3];         /* [m] */
    int time_estimated, lever_estimated;
    uint32_t mount_changes, ins_jumps;        /* counts since the calibration began */
    uint32_t next_manoeuvre;                  /* the guide's (ta_manoeuvre) */
    int guidance_valid;
    ta_real eta[3];                           /* [s]: 0 converged, -1 never */
} ta_out_values;

/** Output message indices (ID = out_base + index). */
enum { TA_OUT_ESTIMATE, TA_OUT_ESTIMATE_PSI, TA_OUT_SIGMA, TA_OUT_STATUS, TA_OUT_COMP_ATTITUDE,
       TA_OUT_COMP_ROLL, TA_OUT_TIMING, TA_OUT_LEVER, TA_OUT_LEVER_SIGMA, TA_OUT_GUIDANCE };

/** Encode output message msg (TA_OUT_*) with the given 4-bit rolling counter. Returns the
 * number of values saturated to their range (0 normally). O(1). */
int ta_codec_encode_out(int msg, const ta_out_values *v, uint8_t counter, uint8_t data[8]);

#endif
