/**
 * @file ta_can.h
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

#ifndef TA_CAN_H
#define TA_CAN_H

#ifdef __cplusplus
extern "C" {
#endif

#include <stdint.h>
#include <stdbool.h>
#include <stddef.h>

#ifndef EINVAL
#    define EINVAL 22
#endif

/* Frame ids. */
#define TA_CAN_INS1_TIME_FRAME_ID (0x100u)
#define TA_CAN_INS1_ATTITUDE_FRAME_ID (0x101u)
#define TA_CAN_INS1_ROLL_VEL_E_FRAME_ID (0x102u)
#define TA_CAN_INS1_VEL_NU_FRAME_ID (0x103u)
#define TA_CAN_INS1_LAT_ALT_FRAME_ID (0x104u)
#define TA_CAN_INS1_LONGITUDE_FRAME_ID (0x105u)
#define TA_CAN_INS2_TIME_FRAME_ID (0x110u)
#define TA_CAN_INS2_ATTITUDE_FRAME_ID (0x111u)
#define TA_CAN_INS2_ROLL_VEL_E_FRAME_ID (0x112u)
#define TA_CAN_INS2_VEL_NU_FRAME_ID (0x113u)
#define TA_CAN_INS2_LAT_ALT_FRAME_ID (0x114u)
#define TA_CAN_INS2_LONGITUDE_FRAME_ID (0x115u)
#define TA_CAN_IMU2_A_FRAME_ID (0x118u)
#define TA_CAN_IMU2_B_FRAME_ID (0x119u)
#define TA_CAN_TA_ESTIMATE_FRAME_ID (0x180u)
#define TA_CAN_TA_ESTIMATE_PSI_FRAME_ID (0x181u)
#define TA_CAN_TA_SIGMA_FRAME_ID (0x182u)
#define TA_CAN_TA_STATUS_FRAME_ID (0x183u)
#define TA_CAN_TA_COMP_ATTITUDE_FRAME_ID (0x184u)
#define TA_CAN_TA_COMP_ROLL_FRAME_ID (0x185u)
#define TA_CAN_TA_TIMING_FRAME_ID (0x186u)
#define TA_CAN_TA_LEVER_FRAME_ID (0x187u)
#define TA_CAN_TA_LEVER_SIGMA_FRAME_ID (0x188u)
#define TA_CAN_TA_GUIDANCE_FRAME_ID (0x189u)

/* Frame lengths in bytes. */
#define TA_CAN_INS1_TIME_LENGTH (8u)
#define TA_CAN_INS1_ATTITUDE_LENGTH (8u)
#define TA_CAN_INS1_ROLL_VEL_E_LENGTH (8u)
#define TA_CAN_INS1_VEL_NU_LENGTH (8u)
#define TA_CAN_INS1_LAT_ALT_LENGTH (8u)
#define TA_CAN_INS1_LONGITUDE_LENGTH (8u)
#define TA_CAN_INS2_TIME_LENGTH (8u)
#define TA_CAN_INS2_ATTITUDE_LENGTH (8u)
#define TA_CAN_INS2_ROLL_VEL_E_LENGTH (8u)
#define TA_CAN_INS2_VEL_NU_LENGTH (8u)
#define TA_CAN_INS2_LAT_ALT_LENGTH (8u)
#define TA_CAN_INS2_LONGITUDE_LENGTH (8u)
#define TA_CAN_IMU2_A_LENGTH (8u)
#define TA_CAN_IMU2_B_LENGTH (8u)
#define TA_CAN_TA_ESTIMATE_LENGTH (8u)
#define TA_CAN_TA_ESTIMATE_PSI_LENGTH (8u)
#define TA_CAN_TA_SIGMA_LENGTH (8u)
#define TA_CAN_TA_STATUS_LENGTH (8u)
#define TA_CAN_TA_COMP_ATTITUDE_LENGTH (8u)
#define TA_CAN_TA_COMP_ROLL_LENGTH (8u)
#define TA_CAN_TA_TIMING_LENGTH (8u)
#define TA_CAN_TA_LEVER_LENGTH (8u)
#define TA_CAN_TA_LEVER_SIGMA_LENGTH (8u)
#define TA_CAN_TA_GUIDANCE_LENGTH (8u)

/* Extended or standard frame types. */
#define TA_CAN_INS1_TIME_IS_EXTENDED (0)
#define TA_CAN_INS1_ATTITUDE_IS_EXTENDED (0)
#define TA_CAN_INS1_ROLL_VEL_E_IS_EXTENDED (0)
#define TA_CAN_INS1_VEL_NU_IS_EXTENDED (0)
#define TA_CAN_INS1_LAT_ALT_IS_EXTENDED (0)
#define TA_CAN_INS1_LONGITUDE_IS_EXTENDED (0)
#define TA_CAN_INS2_TIME_IS_EXTENDED (0)
#define TA_CAN_INS2_ATTITUDE_IS_EXTENDED (0)
#define TA_CAN_INS2_ROLL_VEL_E_IS_EXTENDED (0)
#define TA_CAN_INS2_VEL_NU_IS_EXTENDED (0)
#define TA_CAN_INS2_LAT_ALT_IS_EXTENDED (0)
#define TA_CAN_INS2_LONGITUDE_IS_EXTENDED (0)
#define TA_CAN_IMU2_A_IS_EXTENDED (0)
#define TA_CAN_IMU2_B_IS_EXTENDED (0)
#define TA_CAN_TA_ESTIMATE_IS_EXTENDED (0)
#define TA_CAN_TA_ESTIMATE_PSI_IS_EXTENDED (0)
#define TA_CAN_TA_SIGMA_IS_EXTENDED (0)
#define TA_CAN_TA_STATUS_IS_EXTENDED (0)
#define TA_CAN_TA_COMP_ATTITUDE_IS_EXTENDED (0)
#define TA_CAN_TA_COMP_ROLL_IS_EXTENDED (0)
#define TA_CAN_TA_TIMING_IS_EXTENDED (0)
#define TA_CAN_TA_LEVER_IS_EXTENDED (0)
#define TA_CAN_TA_LEVER_SIGMA_IS_EXTENDED (0)
#define TA_CAN_TA_GUIDANCE_IS_EXTENDED (0)

/* Frame cycle times in milliseconds. */
#define TA_CAN_INS1_TIME_CYCLE_TIME_MS (5u)
#define TA_CAN_INS1_ATTITUDE_CYCLE_TIME_MS (5u)
#define TA_CAN_INS1_ROLL_VEL_E_CYCLE_TIME_MS (5u)
#define TA_CAN_INS1_VEL_NU_CYCLE_TIME_MS (5u)
#define TA_CAN_INS1_LAT_ALT_CYCLE_TIME_MS (20u)
#define TA_CAN_INS1_LONGITUDE_CYCLE_TIME_MS (20u)
#define TA_CAN_INS2_TIME_CYCLE_TIME_MS (5u)
#define TA_CAN_INS2_ATTITUDE_CYCLE_TIME_MS (5u)
#define TA_CAN_INS2_ROLL_VEL_E_CYCLE_TIME_MS (5u)
#define TA_CAN_INS2_VEL_NU_CYCLE_TIME_MS (5u)
#define TA_CAN_INS2_LAT_ALT_CYCLE_TIME_MS (20u)
#define TA_CAN_INS2_LONGITUDE_CYCLE_TIME_MS (20u)
#define TA_CAN_IMU2_A_CYCLE_TIME_MS (10u)
#define TA_CAN_IMU2_B_CYCLE_TIME_MS (10u)
#define TA_CAN_TA_ESTIMATE_CYCLE_TIME_MS (100u)
#define TA_CAN_TA_ESTIMATE_PSI_CYCLE_TIME_MS (100u)
#define TA_CAN_TA_SIGMA_CYCLE_TIME_MS (100u)
#define TA_CAN_TA_STATUS_CYCLE_TIME_MS (1000u)
#define TA_CAN_TA_COMP_ATTITUDE_CYCLE_TIME_MS (100u)
#define TA_CAN_TA_COMP_ROLL_CYCLE_TIME_MS (100u)
#define TA_CAN_TA_TIMING_CYCLE_TIME_MS (100u)
#define TA_CAN_TA_LEVER_CYCLE_TIME_MS (100u)
#define TA_CAN_TA_LEVER_SIGMA_CYCLE_TIME_MS (100u)
#define TA_CAN_TA_GUIDANCE_CYCLE_TIME_MS (1000u)

/* Signal choices. */
#define TA_CAN_TA_GUIDANCE_NEXT_MANOEUVRE_NONE_CHOICE (0u)
#define TA_CAN_TA_GUIDANCE_NEXT_MANOEUVRE_TURN_CHOICE (1u)
#define TA_CAN_TA_GUIDANCE_NEXT_MANOEUVRE_ACCELERATE_CHOICE (2u)
#define TA_CAN_TA_GUIDANCE_NEXT_MANOEUVRE_CLIMB_CHOICE (3u)
#define TA_CAN_TA_GUIDANCE_NEXT_MANOEUVRE_ROLL_CHOICE (4u)
#define TA_CAN_TA_GUIDANCE_NEXT_MANOEUVRE_DRIVE_CHOICE (5u)

/* Frame Names. */
#define TA_CAN_INS1_TIME_NAME "INS1_Time"
#define TA_CAN_INS1_ATTITUDE_NAME "INS1_Attitude"
#define TA_CAN_INS1_ROLL_VEL_E_NAME "INS1_RollVelE"
#define TA_CAN_INS1_VEL_NU_NAME "INS1_VelNU"
#define TA_CAN_INS1_LAT_ALT_NAME "INS1_LatAlt"
#define TA_CAN_INS1_LONGITUDE_NAME "INS1_Longitude"
#define TA_CAN_INS2_TIME_NAME "INS2_Time"
#define TA_CAN_INS2_ATTITUDE_NAME "INS2_Attitude"
#define TA_CAN_INS2_ROLL_VEL_E_NAME "INS2_RollVelE"
#define TA_CAN_INS2_VEL_NU_NAME "INS2_VelNU"
#define TA_CAN_INS2_LAT_ALT_NAME "INS2_LatAlt"
#define TA_CAN_INS2_LONGITUDE_NAME "INS2_Longitude"
#define TA_CAN_IMU2_A_NAME "IMU2_A"
#define TA_CAN_IMU2_B_NAME "IMU2_B"
#define TA_CAN_TA_ESTIMATE_NAME "TA_Estimate"
#define TA_CAN_TA_ESTIMATE_PSI_NAME "TA_EstimatePsi"
#define TA_CAN_TA_SIGMA_NAME "TA_Sigma"
#define TA_CAN_TA_STATUS_NAME "TA_Status"
#define TA_CAN_TA_COMP_ATTITUDE_NAME "TA_CompAttitude"
#define TA_CAN_TA_COMP_ROLL_NAME "TA_CompRoll"
#define TA_CAN_TA_TIMING_NAME "TA_Timing"
#define TA_CAN_TA_LEVER_NAME "TA_Lever"
#define TA_CAN_TA_LEVER_SIGMA_NAME "TA_LeverSigma"
#define TA_CAN_TA_GUIDANCE_NAME "TA_Guidance"

/* Signal Names. */
#define TA_CAN_INS1_TIME_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS1_TIME_ATT_VALID_NAME "Att_Valid"
#define TA_CAN_INS1_TIME_VEL_VALID_NAME "Vel_Valid"
#define TA_CAN_INS1_TIME_POS_VALID_NAME "Pos_Valid"
#define TA_CAN_INS1_TIME_NAV_READY_NAME "Nav_Ready"
#define TA_CAN_INS1_TIME_TIME_TAG_NAME "Time_Tag"
#define TA_CAN_INS1_ATTITUDE_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS1_ATTITUDE_HEADING_NAME "Heading"
#define TA_CAN_INS1_ATTITUDE_PITCH_NAME "Pitch"
#define TA_CAN_INS1_ROLL_VEL_E_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS1_ROLL_VEL_E_ROLL_NAME "Roll"
#define TA_CAN_INS1_ROLL_VEL_E_VEL_E_NAME "Vel_E"
#define TA_CAN_INS1_VEL_NU_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS1_VEL_NU_VEL_N_NAME "Vel_N"
#define TA_CAN_INS1_VEL_NU_VEL_U_NAME "Vel_U"
#define TA_CAN_INS1_LAT_ALT_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS1_LAT_ALT_LATITUDE_NAME "Latitude"
#define TA_CAN_INS1_LAT_ALT_ALTITUDE_NAME "Altitude"
#define TA_CAN_INS1_LONGITUDE_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS1_LONGITUDE_LONGITUDE_NAME "Longitude"
#define TA_CAN_INS2_TIME_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS2_TIME_ATT_VALID_NAME "Att_Valid"
#define TA_CAN_INS2_TIME_VEL_VALID_NAME "Vel_Valid"
#define TA_CAN_INS2_TIME_POS_VALID_NAME "Pos_Valid"
#define TA_CAN_INS2_TIME_NAV_READY_NAME "Nav_Ready"
#define TA_CAN_INS2_TIME_TIME_TAG_NAME "Time_Tag"
#define TA_CAN_INS2_ATTITUDE_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS2_ATTITUDE_HEADING_NAME "Heading"
#define TA_CAN_INS2_ATTITUDE_PITCH_NAME "Pitch"
#define TA_CAN_INS2_ROLL_VEL_E_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS2_ROLL_VEL_E_ROLL_NAME "Roll"
#define TA_CAN_INS2_ROLL_VEL_E_VEL_E_NAME "Vel_E"
#define TA_CAN_INS2_VEL_NU_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS2_VEL_NU_VEL_N_NAME "Vel_N"
#define TA_CAN_INS2_VEL_NU_VEL_U_NAME "Vel_U"
#define TA_CAN_INS2_LAT_ALT_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS2_LAT_ALT_LATITUDE_NAME "Latitude"
#define TA_CAN_INS2_LAT_ALT_ALTITUDE_NAME "Altitude"
#define TA_CAN_INS2_LONGITUDE_EPOCH_COUNTER_NAME "Epoch_Counter"
#define TA_CAN_INS2_LONGITUDE_LONGITUDE_NAME "Longitude"
#define TA_CAN_IMU2_A_COUNTER_NAME "Counter"
#define TA_CAN_IMU2_A_TIME_LOW_NAME "Time_Low"
#define TA_CAN_IMU2_A_D_ANG_X_NAME "DAng_X"
#define TA_CAN_IMU2_A_D_ANG_Y_NAME "DAng_Y"
#define TA_CAN_IMU2_B_COUNTER_NAME "Counter"
#define TA_CAN_IMU2_B_D_ANG_Z_NAME "DAng_Z"
#define TA_CAN_IMU2_B_D_VEL_X_NAME "DVel_X"
#define TA_CAN_IMU2_B_D_VEL_Y_NAME "DVel_Y"
#define TA_CAN_IMU2_B_D_VEL_Z_NAME "DVel_Z"
#define TA_CAN_TA_ESTIMATE_ROLLING_COUNTER_NAME "Rolling_Counter"
#define TA_CAN_TA_ESTIMATE_D_THETA_NAME "DTheta"
#define TA_CAN_TA_ESTIMATE_D_GAMMA_NAME "DGamma"
#define TA_CAN_TA_ESTIMATE_CONV_THETA_NAME "Conv_Theta"
#define TA_CAN_TA_ESTIMATE_CONV_GAMMA_NAME "Conv_Gamma"
#define TA_CAN_TA_ESTIMATE_CONV_PSI_NAME "Conv_Psi"
#define TA_CAN_TA_ESTIMATE_HEALTHY_NAME "Healthy"
#define TA_CAN_TA_ESTIMATE_PSI_ROLLING_COUNTER_NAME "Rolling_Counter"
#define TA_CAN_TA_ESTIMATE_PSI_D_PSI_NAME "DPsi"
#define TA_CAN_TA_ESTIMATE_PSI_TIME_TAG_MS_NAME "Time_Tag_ms"
#define TA_CAN_TA_SIGMA_ROLLING_COUNTER_NAME "Rolling_Counter"
#define TA_CAN_TA_SIGMA_SIGMA_D_THETA_NAME "Sigma_DTheta"
#define TA_CAN_TA_SIGMA_SIGMA_D_GAMMA_NAME "Sigma_DGamma"
#define TA_CAN_TA_SIGMA_SIGMA_D_PSI_NAME "Sigma_DPsi"
#define TA_CAN_TA_STATUS_ROLLING_COUNTER_NAME "Rolling_Counter"
#define TA_CAN_TA_STATUS_INS1_ALIVE_NAME "INS1_Alive"
#define TA_CAN_TA_STATUS_INS2_ALIVE_NAME "INS2_Alive"
#define TA_CAN_TA_STATUS_HEALTHY_NAME "Healthy"
#define TA_CAN_TA_STATUS_MODEL_NAME "Model"
#define TA_CAN_TA_STATUS_EPOCHS_PROCESSED_NAME "Epochs_Processed"
#define TA_CAN_TA_STATUS_UPDATES_REJECTED_NAME "Updates_Rejected"
#define TA_CAN_TA_STATUS_WORST_LATENCY_NAME "Worst_Latency"
#define TA_CAN_TA_STATUS_BUS_FAULT_NAME "Bus_Fault"
#define TA_CAN_TA_STATUS_OVERRUN_NAME "Overrun"
#define TA_CAN_TA_STATUS_RESUMED_NAME "Resumed"
#define TA_CAN_TA_STATUS_TX_LOST_NAME "Tx_Lost"
#define TA_CAN_TA_STATUS_UNPAIRED_NAME "Unpaired"
#define TA_CAN_TA_STATUS_INCONSISTENT_NAME "Inconsistent"
#define TA_CAN_TA_STATUS_GATED_NAME "Gated"
#define TA_CAN_TA_STATUS_MOUNT_CHANGED_NAME "Mount_Changed"
#define TA_CAN_TA_COMP_ATTITUDE_ROLLING_COUNTER_NAME "Rolling_Counter"
#define TA_CAN_TA_COMP_ATTITUDE_HEADING_NAME "Heading"
#define TA_CAN_TA_COMP_ATTITUDE_PITCH_NAME "Pitch"
#define TA_CAN_TA_COMP_ROLL_ROLLING_COUNTER_NAME "Rolling_Counter"
#define TA_CAN_TA_COMP_ROLL_ROLL_NAME "Roll"
#define TA_CAN_TA_TIMING_ROLLING_COUNTER_NAME "Rolling_Counter"
#define TA_CAN_TA_TIMING_TIME_OFFSET_NAME "Time_Offset"
#define TA_CAN_TA_TIMING_SIGMA_TIME_OFFSET_NAME "Sigma_Time_Offset"
#define TA_CAN_TA_TIMING_CONV_TIME_NAME "Conv_Time"
#define TA_CAN_TA_TIMING_CONV_LEVER_NAME "Conv_Lever"
#define TA_CAN_TA_TIMING_TIME_UNALIGNED_NAME "Time_Unaligned"
#define TA_CAN_TA_TIMING_TIME_ESTIMATED_NAME "Time_Estimated"
#define TA_CAN_TA_TIMING_LEVER_ESTIMATED_NAME "Lever_Estimated"
#define TA_CAN_TA_TIMING_CHANGE_PENDING_NAME "Change_Pending"
#define TA_CAN_TA_TIMING_UNORIENTED_NAME "Unoriented"
#define TA_CAN_TA_TIMING_MOUNT_CHANGES_NAME "Mount_Changes"
#define TA_CAN_TA_TIMING_INS_JUMPS_NAME "INS_Jumps"
#define TA_CAN_TA_LEVER_ROLLING_COUNTER_NAME "Rolling_Counter"
#define TA_CAN_TA_LEVER_LEVER_X_NAME "Lever_X"
#define TA_CAN_TA_LEVER_LEVER_Y_NAME "Lever_Y"
#define TA_CAN_TA_LEVER_LEVER_Z_NAME "Lever_Z"
#define TA_CAN_TA_LEVER_SIGMA_ROLLING_COUNTER_NAME "Rolling_Counter"
#define TA_CAN_TA_LEVER_SIGMA_SIGMA_LEVER_X_NAME "Sigma_Lever_X"
#define TA_CAN_TA_LEVER_SIGMA_SIGMA_LEVER_Y_NAME "Sigma_Lever_Y"
#define TA_CAN_TA_LEVER_SIGMA_SIGMA_LEVER_Z_NAME "Sigma_Lever_Z"
#define TA_CAN_TA_GUIDANCE_ROLLING_COUNTER_NAME "Rolling_Counter"
#define TA_CAN_TA_GUIDANCE_NEXT_MANOEUVRE_NAME "Next_Manoeuvre"
#define TA_CAN_TA_GUIDANCE_GUIDANCE_VALID_NAME "Guidance_Valid"
#define TA_CAN_TA_GUIDANCE_ETA_D_THETA_NAME "Eta_DTheta"
#define TA_CAN_TA_GUIDANCE_ETA_D_GAMMA_NAME "Eta_DGamma"
#define TA_CAN_TA_GUIDANCE_ETA_D_PSI_NAME "Eta_DPsi"

/**
 * Signals in message INS1_Time.
 *
 * INS1: the epoch's time tag (INS clock, microseconds, wraps after 2^48) and validity; first frame of each epoch
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins1_time_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t att_valid;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t vel_valid;

    /**
     * 1: this epoch's LatAlt and Longitude frames follow, with a valid position; 0: none this epoch (the receiver advances the last position with the velocity)
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t pos_valid;

    /**
     * 1: the INS is navigating (aligned); epochs with 0 are not used
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t nav_ready;

    /**
     * Range: 0..281474976710655 (0..281474976710655 us)
     * Scale: 1
     * Offset: 0
     */
    uint64_t time_tag;
};

/**
 * Signals in message INS1_Attitude.
 *
 * INS1: heading (clockwise from north) and pitch (nose up), 2.5e-6 deg = 4.4e-8 rad = 0.009 arcsec
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins1_attitude_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: 0..144000000 (0..360 deg)
     * Scale: 2.5e-06
     * Offset: 0
     */
    uint32_t heading;

    /**
     * Range: -36000000..36000000 (-90..90 deg)
     * Scale: 2.5e-06
     * Offset: 0
     */
    int32_t pitch;
};

/**
 * Signals in message INS1_RollVelE.
 *
 * INS1: roll (right side down) and east velocity
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins1_roll_vel_e_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: -72000000..72000000 (-180..180 deg)
     * Scale: 2.5e-06
     * Offset: 0
     */
    int32_t roll;

    /**
     * Range: -8388608..8388607 (-419.4304..419.43035 m/s)
     * Scale: 5e-05
     * Offset: 0
     */
    int32_t vel_e;
};

/**
 * Signals in message INS1_VelNU.
 *
 * INS1: north and up velocity
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins1_vel_nu_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: -8388608..8388607 (-419.4304..419.43035 m/s)
     * Scale: 5e-05
     * Offset: 0
     */
    int32_t vel_n;

    /**
     * Range: -8388608..8388607 (-419.4304..419.43035 m/s)
     * Scale: 5e-05
     * Offset: 0
     */
    int32_t vel_u;
};

/**
 * Signals in message INS1_LatAlt.
 *
 * INS1: latitude and height above the ellipsoid (may come at a lower rate than attitude)
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins1_lat_alt_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: -900000000..900000000 (-90..90 deg)
     * Scale: 1e-07
     * Offset: 0
     */
    int32_t latitude;

    /**
     * Range: -8388608..8388607 (-83886.08..83886.07 m)
     * Scale: 0.01
     * Offset: 0
     */
    int32_t altitude;
};

/**
 * Signals in message INS1_Longitude.
 *
 * INS1: longitude (may come at a lower rate than attitude)
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins1_longitude_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: -1800000000..1800000000 (-180..180 deg)
     * Scale: 1e-07
     * Offset: 0
     */
    int32_t longitude;
};

/**
 * Signals in message INS2_Time.
 *
 * INS2: the epoch's time tag (INS clock, microseconds, wraps after 2^48) and validity; first frame of each epoch
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins2_time_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t att_valid;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t vel_valid;

    /**
     * 1: this epoch's LatAlt and Longitude frames follow, with a valid position; 0: none this epoch (the receiver advances the last position with the velocity)
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t pos_valid;

    /**
     * 1: the INS is navigating (aligned); epochs with 0 are not used
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t nav_ready;

    /**
     * Range: 0..281474976710655 (0..281474976710655 us)
     * Scale: 1
     * Offset: 0
     */
    uint64_t time_tag;
};

/**
 * Signals in message INS2_Attitude.
 *
 * INS2: heading (clockwise from north) and pitch (nose up), 2.5e-6 deg = 4.4e-8 rad = 0.009 arcsec
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins2_attitude_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: 0..144000000 (0..360 deg)
     * Scale: 2.5e-06
     * Offset: 0
     */
    uint32_t heading;

    /**
     * Range: -36000000..36000000 (-90..90 deg)
     * Scale: 2.5e-06
     * Offset: 0
     */
    int32_t pitch;
};

/**
 * Signals in message INS2_RollVelE.
 *
 * INS2: roll (right side down) and east velocity
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins2_roll_vel_e_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: -72000000..72000000 (-180..180 deg)
     * Scale: 2.5e-06
     * Offset: 0
     */
    int32_t roll;

    /**
     * Range: -8388608..8388607 (-419.4304..419.43035 m/s)
     * Scale: 5e-05
     * Offset: 0
     */
    int32_t vel_e;
};

/**
 * Signals in message INS2_VelNU.
 *
 * INS2: north and up velocity
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins2_vel_nu_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: -8388608..8388607 (-419.4304..419.43035 m/s)
     * Scale: 5e-05
     * Offset: 0
     */
    int32_t vel_n;

    /**
     * Range: -8388608..8388607 (-419.4304..419.43035 m/s)
     * Scale: 5e-05
     * Offset: 0
     */
    int32_t vel_u;
};

/**
 * Signals in message INS2_LatAlt.
 *
 * INS2: latitude and height above the ellipsoid (may come at a lower rate than attitude)
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins2_lat_alt_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: -900000000..900000000 (-90..90 deg)
     * Scale: 1e-07
     * Offset: 0
     */
    int32_t latitude;

    /**
     * Range: -8388608..8388607 (-83886.08..83886.07 m)
     * Scale: 0.01
     * Offset: 0
     */
    int32_t altitude;
};

/**
 * Signals in message INS2_Longitude.
 *
 * INS2: longitude (may come at a lower rate than attitude)
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ins2_longitude_t {
    /**
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t epoch_counter;

    /**
     * Range: -1800000000..1800000000 (-180..180 deg)
     * Scale: 1e-07
     * Offset: 0
     */
    int32_t longitude;
};

/**
 * Signals in message IMU2_A.
 *
 * INS2 as a raw IMU (bus.ins2_profile = imu, transfer alignment; at bus.ins2_base + 8): the sample's time and angular increments x, y (INS2's body axes right, forward, up) over (t_prev, t]; first frame of each sample
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_imu2_a_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t counter;

    /**
     * the low 24 bits of the sample's time tag (microseconds on INS1's time base; the receiver takes the full tag nearest its last IMU tag, or INS1's, within 8.4 s)
     *
     * Range: 0..16777215 (0..16777215 us)
     * Scale: 1
     * Offset: 0
     */
    uint32_t time_low;

    /**
     * increments are sent as differences of the rounded running sums, so that the rounding does not accumulate (the sum of what was sent is within one LSB of the true sum)
     *
     * Range: -131072..131071 (-0.02621..0.02621 rad)
     * Scale: 2e-07
     * Offset: 0
     */
    int32_t d_ang_x;

    /**
     * Range: -131072..131071 (-0.02621..0.02621 rad)
     * Scale: 2e-07
     * Offset: 0
     */
    int32_t d_ang_y;
};

/**
 * Signals in message IMU2_B.
 *
 * INS2 as a raw IMU (at bus.ins2_base + 9): angular increment z and the velocity increments of the sample IMU2_A opened (the same Counter)
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_imu2_b_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t counter;

    /**
     * Range: -131072..131071 (-0.02621..0.02621 rad)
     * Scale: 2e-07
     * Offset: 0
     */
    int32_t d_ang_z;

    /**
     * Range: -8192..8191 (-0.8192..0.8191 m/s)
     * Scale: 0.0001
     * Offset: 0
     */
    int16_t d_vel_x;

    /**
     * Range: -8192..8191 (-0.8192..0.8191 m/s)
     * Scale: 0.0001
     * Offset: 0
     */
    int16_t d_vel_y;

    /**
     * Range: -8192..8191 (-0.8192..0.8191 m/s)
     * Scale: 0.0001
     * Offset: 0
     */
    int16_t d_vel_z;
};

/**
 * Signals in message TA_Estimate.
 *
 * twinalign: misalignment dtheta, dgamma (INS2 in INS1's body frame, conventions.md), converged flags
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ta_estimate_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t rolling_counter;

    /**
     * Range: -4194304..4194303 (-41943.04..41943.03 arcsec)
     * Scale: 0.01
     * Offset: 0
     */
    int32_t d_theta;

    /**
     * Range: -4194304..4194303 (-41943.04..41943.03 arcsec)
     * Scale: 0.01
     * Offset: 0
     */
    int32_t d_gamma;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t conv_theta;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t conv_gamma;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t conv_psi;

    /**
     * filter state and covariance finite, variances positive
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t healthy;
};

/**
 * Signals in message TA_EstimatePsi.
 *
 * twinalign: misalignment dpsi and the INS1 time tag of the estimate (milliseconds, wraps)
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ta_estimate_psi_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t rolling_counter;

    /**
     * Range: -4194304..4194303 (-41943.04..41943.03 arcsec)
     * Scale: 0.01
     * Offset: 0
     */
    int32_t d_psi;

    /**
     * Range: 0..4294967295 (0..4294967295 ms)
     * Scale: 1
     * Offset: 0
     */
    uint32_t time_tag_ms;
};

/**
 * Signals in message TA_Sigma.
 *
 * twinalign: 1-sigma of the three angles (saturates at 655.35)
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ta_sigma_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t rolling_counter;

    /**
     * Range: 0..65535 (0..655.35 arcsec)
     * Scale: 0.01
     * Offset: 0
     */
    uint16_t sigma_d_theta;

    /**
     * Range: 0..65535 (0..655.35 arcsec)
     * Scale: 0.01
     * Offset: 0
     */
    uint16_t sigma_d_gamma;

    /**
     * Range: 0..65535 (0..655.35 arcsec)
     * Scale: 0.01
     * Offset: 0
     */
    uint16_t sigma_d_psi;
};

/**
 * Signals in message TA_Status.
 *
 * twinalign: streams alive, filter healthy, model (0 dcm, 1 paper), epochs (wraps), updates rejected (saturates), worst loop latency
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ta_status_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t rolling_counter;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t ins1_alive;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t ins2_alive;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t healthy;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t model;

    /**
     * Range: 0..16777215 (0..16777215 -)
     * Scale: 1
     * Offset: 0
     */
    uint32_t epochs_processed;

    /**
     * innovation-gated updates plus rejected input epochs, saturating
     *
     * Range: 0..65535 (0..65535 -)
     * Scale: 1
     * Offset: 0
     */
    uint16_t updates_rejected;

    /**
     * worst per-epoch processing latency since the last status message, saturating
     *
     * Range: 0..255 (0..2550 us)
     * Scale: 10
     * Offset: 0
     */
    uint8_t worst_latency;

    /**
     * a bus error, bus-off or interface-down event since the last status message
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t bus_fault;

    /**
     * a missed 200 Hz deadline or an overrun since the last status message
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t overrun;

    /**
     * the calibration was resumed from a saved state at start
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t resumed;

    /**
     * output frames could not be sent (transmit queue full, send errors) since the last status message; the rolling counters show which
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t tx_lost;

    /**
     * both INSs alive, yet no epoch paired for the stream timeout (or three epoch periods of the slower INS): their time tags do not meet (different time bases, a jump of one clock); the estimate is held
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t unpaired;

    /**
     * the last consistency window's innovations (velocity or attitude) were larger than the filter's own uncertainty allows: the data do not support the estimate's sigmas; no Conv_ bit is set while it holds
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t inconsistent;

    /**
     * more than 10 % of the last consistency window's updates were rejected by the innovation gate
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t gated;

    /**
     * INS2's mounting (or the lever arm) was found changed in service and its new value has not re-converged: no Conv_ bit is set while it holds
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t mount_changed;
};

/**
 * Signals in message TA_CompAttitude.
 *
 * twinalign: INS2's heading and pitch compensated into INS1's body frame (the paper's Fig. 14, live)
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ta_comp_attitude_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t rolling_counter;

    /**
     * Range: 0..144000000 (0..360 deg)
     * Scale: 2.5e-06
     * Offset: 0
     */
    uint32_t heading;

    /**
     * Range: -36000000..36000000 (-90..90 deg)
     * Scale: 2.5e-06
     * Offset: 0
     */
    int32_t pitch;
};

/**
 * Signals in message TA_CompRoll.
 *
 * twinalign: INS2's roll compensated into INS1's body frame
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ta_comp_roll_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t rolling_counter;

    /**
     * Range: -72000000..72000000 (-180..180 deg)
     * Scale: 2.5e-06
     * Offset: 0
     */
    int32_t roll;
};

/**
 * Signals in message TA_Timing.
 *
 * twinalign: INS2's time offset (its record tagged t is of time t - offset, conventions.md) with its 1-sigma (saturates: at least), converged and alignment flags
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ta_timing_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t rolling_counter;

    /**
     * Range: -524288..524287 (-524.288..524.287 ms)
     * Scale: 0.001
     * Offset: 0
     */
    int32_t time_offset;

    /**
     * Range: 0..65535 (0..65.535 ms)
     * Scale: 0.001
     * Offset: 0
     */
    uint16_t sigma_time_offset;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t conv_time;

    /**
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t conv_lever;

    /**
     * the time offset is estimated and not converged after unaligned_after_s: the streams could not be aligned in time; no misalignment axis reads converged
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t time_unaligned;

    /**
     * 1: the time offset is estimated; 0: held at its configured value (Sigma_Time_Offset 0)
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t time_estimated;

    /**
     * 1: the lever arm is estimated; 0: held at its configured value
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t lever_estimated;

    /**
     * the data jumped: the mounting is estimated anew until the data tell a moved mounting from a jump of an INS's solution (Inconsistent is set meanwhile)
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t change_pending;

    /**
     * transfer alignment: the slave's orientation is not yet found from the data (the coarse stage searches): nothing reads converged, the sigmas read their maximum
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t unoriented;

    /**
     * changes of INS2's mounting or lever arm found since the calibration began (saturates)
     *
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t mount_changes;

    /**
     * jumps of an INS's own solution absorbed, the mounting kept (saturates)
     *
     * Range: 0..255 (0..255 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t ins_jumps;
};

/**
 * Signals in message TA_Lever.
 *
 * twinalign: lever arm, INS2's position relative to INS1 in INS1's body frame (right, forward, up)
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ta_lever_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t rolling_counter;

    /**
     * Range: -131072..131071 (-131.072..131.071 m)
     * Scale: 0.001
     * Offset: 0
     */
    int32_t lever_x;

    /**
     * Range: -131072..131071 (-131.072..131.071 m)
     * Scale: 0.001
     * Offset: 0
     */
    int32_t lever_y;

    /**
     * Range: -131072..131071 (-131.072..131.071 m)
     * Scale: 0.001
     * Offset: 0
     */
    int32_t lever_z;
};

/**
 * Signals in message TA_LeverSigma.
 *
 * twinalign: 1-sigma of the lever arm components (saturates: at least); 0 when held at the configured value
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ta_lever_sigma_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t rolling_counter;

    /**
     * Range: 0..262143 (0..26.2143 m)
     * Scale: 0.0001
     * Offset: 0
     */
    uint32_t sigma_lever_x;

    /**
     * Range: 0..262143 (0..26.2143 m)
     * Scale: 0.0001
     * Offset: 0
     */
    uint32_t sigma_lever_y;

    /**
     * Range: 0..262143 (0..26.2143 m)
     * Scale: 0.0001
     * Offset: 0
     */
    uint32_t sigma_lever_z;
};

/**
 * Signals in message TA_Guidance.
 *
 * twinalign: what the data need next (the dual-INS filter's covariance run forward under each manoeuvre, include/twinalign/guide.h) and the seconds each angle would take to converge at the recent motion
 *
 * All signal values are as on the CAN bus.
 */
struct ta_can_ta_guidance_t {
    /**
     * Range: 0..15 (0..15 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t rolling_counter;

    /**
     * none once every estimated quantity has converged; drive: no manoeuvre does clearly better than driving on
     *
     * Range: 0..5 (0..5 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t next_manoeuvre;

    /**
     * 0 until the first prediction (transfer alignment has none: 0 throughout)
     *
     * Range: 0..1 (0..1 -)
     * Scale: 1
     * Offset: 0
     */
    uint8_t guidance_valid;

    /**
     * 0 converged, -1 never at the recent motion; saturates
     *
     * Range: -1..32767 (-1..32767 s)
     * Scale: 1
     * Offset: 0
     */
    int16_t eta_d_theta;

    /**
     * Range: -1..32767 (-1..32767 s)
     * Scale: 1
     * Offset: 0
     */
    int16_t eta_d_gamma;

    /**
     * Range: -1..32767 (-1..32767 s)
     * Scale: 1
     * Offset: 0
     */
    int16_t eta_d_psi;
};

/**
 * Pack message INS1_Time.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins1_time_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_time_t *src_p,
    size_t size);

/**
 * Unpack message INS1_Time.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins1_time_unpack(
    struct ta_can_ins1_time_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS1_Time.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins1_time_init(struct ta_can_ins1_time_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins1_time_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_time_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_time_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins1_time_att_valid_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_time_att_valid_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_time_att_valid_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins1_time_vel_valid_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_time_vel_valid_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_time_vel_valid_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins1_time_pos_valid_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_time_pos_valid_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_time_pos_valid_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins1_time_nav_ready_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_time_nav_ready_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_time_nav_ready_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint64_t ta_can_ins1_time_time_tag_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_time_time_tag_decode(uint64_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_time_time_tag_is_in_range(uint64_t value);

/**
 * Pack message INS1_Attitude.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins1_attitude_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_attitude_t *src_p,
    size_t size);

/**
 * Unpack message INS1_Attitude.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins1_attitude_unpack(
    struct ta_can_ins1_attitude_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS1_Attitude.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins1_attitude_init(struct ta_can_ins1_attitude_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins1_attitude_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_attitude_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_attitude_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint32_t ta_can_ins1_attitude_heading_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_attitude_heading_decode(uint32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_attitude_heading_is_in_range(uint32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins1_attitude_pitch_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_attitude_pitch_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_attitude_pitch_is_in_range(int32_t value);

/**
 * Pack message INS1_RollVelE.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins1_roll_vel_e_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_roll_vel_e_t *src_p,
    size_t size);

/**
 * Unpack message INS1_RollVelE.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins1_roll_vel_e_unpack(
    struct ta_can_ins1_roll_vel_e_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS1_RollVelE.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins1_roll_vel_e_init(struct ta_can_ins1_roll_vel_e_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins1_roll_vel_e_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_roll_vel_e_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_roll_vel_e_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins1_roll_vel_e_roll_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_roll_vel_e_roll_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_roll_vel_e_roll_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins1_roll_vel_e_vel_e_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_roll_vel_e_vel_e_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_roll_vel_e_vel_e_is_in_range(int32_t value);

/**
 * Pack message INS1_VelNU.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins1_vel_nu_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_vel_nu_t *src_p,
    size_t size);

/**
 * Unpack message INS1_VelNU.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins1_vel_nu_unpack(
    struct ta_can_ins1_vel_nu_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS1_VelNU.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins1_vel_nu_init(struct ta_can_ins1_vel_nu_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins1_vel_nu_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_vel_nu_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_vel_nu_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins1_vel_nu_vel_n_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_vel_nu_vel_n_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_vel_nu_vel_n_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins1_vel_nu_vel_u_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_vel_nu_vel_u_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_vel_nu_vel_u_is_in_range(int32_t value);

/**
 * Pack message INS1_LatAlt.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins1_lat_alt_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_lat_alt_t *src_p,
    size_t size);

/**
 * Unpack message INS1_LatAlt.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins1_lat_alt_unpack(
    struct ta_can_ins1_lat_alt_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS1_LatAlt.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins1_lat_alt_init(struct ta_can_ins1_lat_alt_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins1_lat_alt_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_lat_alt_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_lat_alt_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins1_lat_alt_latitude_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_lat_alt_latitude_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_lat_alt_latitude_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins1_lat_alt_altitude_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_lat_alt_altitude_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_lat_alt_altitude_is_in_range(int32_t value);

/**
 * Pack message INS1_Longitude.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins1_longitude_pack(
    uint8_t *dst_p,
    const struct ta_can_ins1_longitude_t *src_p,
    size_t size);

/**
 * Unpack message INS1_Longitude.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins1_longitude_unpack(
    struct ta_can_ins1_longitude_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS1_Longitude.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins1_longitude_init(struct ta_can_ins1_longitude_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins1_longitude_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_longitude_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_longitude_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins1_longitude_longitude_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins1_longitude_longitude_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins1_longitude_longitude_is_in_range(int32_t value);

/**
 * Pack message INS2_Time.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins2_time_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_time_t *src_p,
    size_t size);

/**
 * Unpack message INS2_Time.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins2_time_unpack(
    struct ta_can_ins2_time_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS2_Time.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins2_time_init(struct ta_can_ins2_time_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins2_time_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_time_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_time_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins2_time_att_valid_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_time_att_valid_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_time_att_valid_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins2_time_vel_valid_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_time_vel_valid_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_time_vel_valid_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins2_time_pos_valid_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_time_pos_valid_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_time_pos_valid_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins2_time_nav_ready_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_time_nav_ready_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_time_nav_ready_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint64_t ta_can_ins2_time_time_tag_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_time_time_tag_decode(uint64_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_time_time_tag_is_in_range(uint64_t value);

/**
 * Pack message INS2_Attitude.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins2_attitude_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_attitude_t *src_p,
    size_t size);

/**
 * Unpack message INS2_Attitude.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins2_attitude_unpack(
    struct ta_can_ins2_attitude_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS2_Attitude.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins2_attitude_init(struct ta_can_ins2_attitude_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins2_attitude_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_attitude_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_attitude_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint32_t ta_can_ins2_attitude_heading_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_attitude_heading_decode(uint32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_attitude_heading_is_in_range(uint32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins2_attitude_pitch_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_attitude_pitch_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_attitude_pitch_is_in_range(int32_t value);

/**
 * Pack message INS2_RollVelE.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins2_roll_vel_e_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_roll_vel_e_t *src_p,
    size_t size);

/**
 * Unpack message INS2_RollVelE.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins2_roll_vel_e_unpack(
    struct ta_can_ins2_roll_vel_e_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS2_RollVelE.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins2_roll_vel_e_init(struct ta_can_ins2_roll_vel_e_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins2_roll_vel_e_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_roll_vel_e_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_roll_vel_e_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins2_roll_vel_e_roll_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_roll_vel_e_roll_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_roll_vel_e_roll_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins2_roll_vel_e_vel_e_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_roll_vel_e_vel_e_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_roll_vel_e_vel_e_is_in_range(int32_t value);

/**
 * Pack message INS2_VelNU.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins2_vel_nu_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_vel_nu_t *src_p,
    size_t size);

/**
 * Unpack message INS2_VelNU.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins2_vel_nu_unpack(
    struct ta_can_ins2_vel_nu_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS2_VelNU.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins2_vel_nu_init(struct ta_can_ins2_vel_nu_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins2_vel_nu_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_vel_nu_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_vel_nu_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins2_vel_nu_vel_n_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_vel_nu_vel_n_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_vel_nu_vel_n_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins2_vel_nu_vel_u_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_vel_nu_vel_u_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_vel_nu_vel_u_is_in_range(int32_t value);

/**
 * Pack message INS2_LatAlt.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins2_lat_alt_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_lat_alt_t *src_p,
    size_t size);

/**
 * Unpack message INS2_LatAlt.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins2_lat_alt_unpack(
    struct ta_can_ins2_lat_alt_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS2_LatAlt.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins2_lat_alt_init(struct ta_can_ins2_lat_alt_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins2_lat_alt_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_lat_alt_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_lat_alt_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins2_lat_alt_latitude_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_lat_alt_latitude_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_lat_alt_latitude_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins2_lat_alt_altitude_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_lat_alt_altitude_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_lat_alt_altitude_is_in_range(int32_t value);

/**
 * Pack message INS2_Longitude.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ins2_longitude_pack(
    uint8_t *dst_p,
    const struct ta_can_ins2_longitude_t *src_p,
    size_t size);

/**
 * Unpack message INS2_Longitude.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ins2_longitude_unpack(
    struct ta_can_ins2_longitude_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from INS2_Longitude.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ins2_longitude_init(struct ta_can_ins2_longitude_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ins2_longitude_epoch_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_longitude_epoch_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_longitude_epoch_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ins2_longitude_longitude_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ins2_longitude_longitude_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ins2_longitude_longitude_is_in_range(int32_t value);

/**
 * Pack message IMU2_A.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_imu2_a_pack(
    uint8_t *dst_p,
    const struct ta_can_imu2_a_t *src_p,
    size_t size);

/**
 * Unpack message IMU2_A.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_imu2_a_unpack(
    struct ta_can_imu2_a_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from IMU2_A.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_imu2_a_init(struct ta_can_imu2_a_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_imu2_a_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_imu2_a_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_imu2_a_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint32_t ta_can_imu2_a_time_low_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_imu2_a_time_low_decode(uint32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_imu2_a_time_low_is_in_range(uint32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_imu2_a_d_ang_x_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_imu2_a_d_ang_x_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_imu2_a_d_ang_x_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_imu2_a_d_ang_y_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_imu2_a_d_ang_y_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_imu2_a_d_ang_y_is_in_range(int32_t value);

/**
 * Pack message IMU2_B.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_imu2_b_pack(
    uint8_t *dst_p,
    const struct ta_can_imu2_b_t *src_p,
    size_t size);

/**
 * Unpack message IMU2_B.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_imu2_b_unpack(
    struct ta_can_imu2_b_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from IMU2_B.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_imu2_b_init(struct ta_can_imu2_b_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_imu2_b_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_imu2_b_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_imu2_b_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_imu2_b_d_ang_z_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_imu2_b_d_ang_z_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_imu2_b_d_ang_z_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int16_t ta_can_imu2_b_d_vel_x_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_imu2_b_d_vel_x_decode(int16_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_imu2_b_d_vel_x_is_in_range(int16_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int16_t ta_can_imu2_b_d_vel_y_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_imu2_b_d_vel_y_decode(int16_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_imu2_b_d_vel_y_is_in_range(int16_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int16_t ta_can_imu2_b_d_vel_z_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_imu2_b_d_vel_z_decode(int16_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_imu2_b_d_vel_z_is_in_range(int16_t value);

/**
 * Pack message TA_Estimate.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ta_estimate_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_estimate_t *src_p,
    size_t size);

/**
 * Unpack message TA_Estimate.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ta_estimate_unpack(
    struct ta_can_ta_estimate_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from TA_Estimate.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ta_estimate_init(struct ta_can_ta_estimate_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_estimate_rolling_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_estimate_rolling_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_estimate_rolling_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ta_estimate_d_theta_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_estimate_d_theta_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_estimate_d_theta_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ta_estimate_d_gamma_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_estimate_d_gamma_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_estimate_d_gamma_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_estimate_conv_theta_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_estimate_conv_theta_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_estimate_conv_theta_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_estimate_conv_gamma_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_estimate_conv_gamma_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_estimate_conv_gamma_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_estimate_conv_psi_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_estimate_conv_psi_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_estimate_conv_psi_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_estimate_healthy_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_estimate_healthy_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_estimate_healthy_is_in_range(uint8_t value);

/**
 * Pack message TA_EstimatePsi.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ta_estimate_psi_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_estimate_psi_t *src_p,
    size_t size);

/**
 * Unpack message TA_EstimatePsi.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ta_estimate_psi_unpack(
    struct ta_can_ta_estimate_psi_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from TA_EstimatePsi.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ta_estimate_psi_init(struct ta_can_ta_estimate_psi_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_estimate_psi_rolling_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_estimate_psi_rolling_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_estimate_psi_rolling_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ta_estimate_psi_d_psi_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_estimate_psi_d_psi_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_estimate_psi_d_psi_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint32_t ta_can_ta_estimate_psi_time_tag_ms_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_estimate_psi_time_tag_ms_decode(uint32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_estimate_psi_time_tag_ms_is_in_range(uint32_t value);

/**
 * Pack message TA_Sigma.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ta_sigma_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_sigma_t *src_p,
    size_t size);

/**
 * Unpack message TA_Sigma.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ta_sigma_unpack(
    struct ta_can_ta_sigma_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from TA_Sigma.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ta_sigma_init(struct ta_can_ta_sigma_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_sigma_rolling_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_sigma_rolling_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_sigma_rolling_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint16_t ta_can_ta_sigma_sigma_d_theta_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_sigma_sigma_d_theta_decode(uint16_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_sigma_sigma_d_theta_is_in_range(uint16_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint16_t ta_can_ta_sigma_sigma_d_gamma_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_sigma_sigma_d_gamma_decode(uint16_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_sigma_sigma_d_gamma_is_in_range(uint16_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint16_t ta_can_ta_sigma_sigma_d_psi_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_sigma_sigma_d_psi_decode(uint16_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_sigma_sigma_d_psi_is_in_range(uint16_t value);

/**
 * Pack message TA_Status.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ta_status_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_status_t *src_p,
    size_t size);

/**
 * Unpack message TA_Status.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ta_status_unpack(
    struct ta_can_ta_status_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from TA_Status.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ta_status_init(struct ta_can_ta_status_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_rolling_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_rolling_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_rolling_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_ins1_alive_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_ins1_alive_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_ins1_alive_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_ins2_alive_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_ins2_alive_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_ins2_alive_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_healthy_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_healthy_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_healthy_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_model_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_model_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_model_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint32_t ta_can_ta_status_epochs_processed_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_epochs_processed_decode(uint32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_epochs_processed_is_in_range(uint32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint16_t ta_can_ta_status_updates_rejected_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_updates_rejected_decode(uint16_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_updates_rejected_is_in_range(uint16_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_worst_latency_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_worst_latency_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_worst_latency_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_bus_fault_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_bus_fault_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_bus_fault_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_overrun_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_overrun_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_overrun_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_resumed_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_resumed_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_resumed_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_tx_lost_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_tx_lost_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_tx_lost_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_unpaired_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_unpaired_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_unpaired_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_inconsistent_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_inconsistent_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_inconsistent_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_gated_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_gated_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_gated_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_status_mount_changed_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_status_mount_changed_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_status_mount_changed_is_in_range(uint8_t value);

/**
 * Pack message TA_CompAttitude.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ta_comp_attitude_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_comp_attitude_t *src_p,
    size_t size);

/**
 * Unpack message TA_CompAttitude.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ta_comp_attitude_unpack(
    struct ta_can_ta_comp_attitude_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from TA_CompAttitude.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ta_comp_attitude_init(struct ta_can_ta_comp_attitude_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_comp_attitude_rolling_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_comp_attitude_rolling_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_comp_attitude_rolling_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint32_t ta_can_ta_comp_attitude_heading_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_comp_attitude_heading_decode(uint32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_comp_attitude_heading_is_in_range(uint32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ta_comp_attitude_pitch_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_comp_attitude_pitch_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_comp_attitude_pitch_is_in_range(int32_t value);

/**
 * Pack message TA_CompRoll.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ta_comp_roll_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_comp_roll_t *src_p,
    size_t size);

/**
 * Unpack message TA_CompRoll.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ta_comp_roll_unpack(
    struct ta_can_ta_comp_roll_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from TA_CompRoll.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ta_comp_roll_init(struct ta_can_ta_comp_roll_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_comp_roll_rolling_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_comp_roll_rolling_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_comp_roll_rolling_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ta_comp_roll_roll_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_comp_roll_roll_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_comp_roll_roll_is_in_range(int32_t value);

/**
 * Pack message TA_Timing.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ta_timing_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_timing_t *src_p,
    size_t size);

/**
 * Unpack message TA_Timing.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ta_timing_unpack(
    struct ta_can_ta_timing_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from TA_Timing.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ta_timing_init(struct ta_can_ta_timing_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_timing_rolling_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_rolling_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_rolling_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ta_timing_time_offset_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_time_offset_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_time_offset_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint16_t ta_can_ta_timing_sigma_time_offset_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_sigma_time_offset_decode(uint16_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_sigma_time_offset_is_in_range(uint16_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_timing_conv_time_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_conv_time_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_conv_time_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_timing_conv_lever_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_conv_lever_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_conv_lever_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_timing_time_unaligned_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_time_unaligned_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_time_unaligned_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_timing_time_estimated_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_time_estimated_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_time_estimated_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_timing_lever_estimated_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_lever_estimated_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_lever_estimated_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_timing_change_pending_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_change_pending_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_change_pending_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_timing_unoriented_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_unoriented_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_unoriented_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_timing_mount_changes_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_mount_changes_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_mount_changes_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_timing_ins_jumps_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_timing_ins_jumps_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_timing_ins_jumps_is_in_range(uint8_t value);

/**
 * Pack message TA_Lever.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ta_lever_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_lever_t *src_p,
    size_t size);

/**
 * Unpack message TA_Lever.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ta_lever_unpack(
    struct ta_can_ta_lever_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from TA_Lever.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ta_lever_init(struct ta_can_ta_lever_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_lever_rolling_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_lever_rolling_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_lever_rolling_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ta_lever_lever_x_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_lever_lever_x_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_lever_lever_x_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ta_lever_lever_y_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_lever_lever_y_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_lever_lever_y_is_in_range(int32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int32_t ta_can_ta_lever_lever_z_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_lever_lever_z_decode(int32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_lever_lever_z_is_in_range(int32_t value);

/**
 * Pack message TA_LeverSigma.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ta_lever_sigma_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_lever_sigma_t *src_p,
    size_t size);

/**
 * Unpack message TA_LeverSigma.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ta_lever_sigma_unpack(
    struct ta_can_ta_lever_sigma_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from TA_LeverSigma.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ta_lever_sigma_init(struct ta_can_ta_lever_sigma_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_lever_sigma_rolling_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_lever_sigma_rolling_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_lever_sigma_rolling_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint32_t ta_can_ta_lever_sigma_sigma_lever_x_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_lever_sigma_sigma_lever_x_decode(uint32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_lever_sigma_sigma_lever_x_is_in_range(uint32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint32_t ta_can_ta_lever_sigma_sigma_lever_y_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_lever_sigma_sigma_lever_y_decode(uint32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_lever_sigma_sigma_lever_y_is_in_range(uint32_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint32_t ta_can_ta_lever_sigma_sigma_lever_z_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_lever_sigma_sigma_lever_z_decode(uint32_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_lever_sigma_sigma_lever_z_is_in_range(uint32_t value);

/**
 * Pack message TA_Guidance.
 *
 * @param[out] dst_p Buffer to pack the message into.
 * @param[in] src_p Data to pack.
 * @param[in] size Size of dst_p.
 *
 * @return Size of packed data, or negative error code.
 */
int ta_can_ta_guidance_pack(
    uint8_t *dst_p,
    const struct ta_can_ta_guidance_t *src_p,
    size_t size);

/**
 * Unpack message TA_Guidance.
 *
 * @param[out] dst_p Object to unpack the message into.
 * @param[in] src_p Message to unpack.
 * @param[in] size Size of src_p.
 *
 * @return zero(0) or negative error code.
 */
int ta_can_ta_guidance_unpack(
    struct ta_can_ta_guidance_t *dst_p,
    const uint8_t *src_p,
    size_t size);

/**
 * Init message fields to default values from TA_Guidance.
 *
 * @param[in] msg_p Message to init.
 *
 * @return zero(0) on success or (-1) in case of nullptr argument.
 */
int ta_can_ta_guidance_init(struct ta_can_ta_guidance_t *msg_p);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_guidance_rolling_counter_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_guidance_rolling_counter_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_guidance_rolling_counter_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_guidance_next_manoeuvre_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_guidance_next_manoeuvre_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_guidance_next_manoeuvre_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
uint8_t ta_can_ta_guidance_guidance_valid_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_guidance_guidance_valid_decode(uint8_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_guidance_guidance_valid_is_in_range(uint8_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int16_t ta_can_ta_guidance_eta_d_theta_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_guidance_eta_d_theta_decode(int16_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_guidance_eta_d_theta_is_in_range(int16_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int16_t ta_can_ta_guidance_eta_d_gamma_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_guidance_eta_d_gamma_decode(int16_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_guidance_eta_d_gamma_is_in_range(int16_t value);

/**
 * Encode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to encode.
 *
 * @return Encoded signal.
 */
int16_t ta_can_ta_guidance_eta_d_psi_encode(double value);

/**
 * Decode given signal by applying scaling and offset.
 *
 * @param[in] value Signal to decode.
 *
 * @return Decoded signal.
 */
double ta_can_ta_guidance_eta_d_psi_decode(int16_t value);

/**
 * Check that given signal is in allowed range.
 *
 * @param[in] value Signal to check.
 *
 * @return true if in range, false otherwise.
 */
bool ta_can_ta_guidance_eta_d_psi_is_in_range(int16_t value);


#ifdef __cplusplus
}
#endif

#endif
