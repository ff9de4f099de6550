/*
 * Internal to the bus room: what its files share. bus.c routes each frame to its INS and keeps
 * the receive clock and the streams' liveness; assembly.c assembles the twinalign contract's
 * epochs; vendor_groups.c a vendor unit's output groups and its clock; epoch.c takes an
 * assembled epoch onto the INS time line, pairs and steps; outputs.c schedules and encodes the
 * frames out; transfer_feed.c feeds the transfer filter. The optional parts (a vendor's decoder,
 * the transfer filter) are reached through pointers an attach call sets, so that a firmware
 * links only what it attaches (ecu/check_lib.py resolves these calls for the stack check).
 */
#ifndef TWINALIGN_BUS_INTERNAL_H
#define TWINALIGN_BUS_INTERNAL_H

#include <stdint.h>

#include "twinalign/bus.h"

#define TAG_MASK 0xFFFFFFFFFFFFull /* 48-bit time tag */
#define NEED_CORE 0x0Fu            /* Time, Attitude, RollVelE, VelNU */
#define NEED_POS 0x30u             /* LatAlt, Longitude */
#define CLOCK_RESTART_US 1000000   /* a tag this far back: the INS clock restarted */

enum { SLOT_FREE, SLOT_OPEN, SLOT_WAITING, SLOT_DONE };

/** Transfer alignment's part of the bus layer (transfer_feed.c), plugged in by
 * ta_bus_attach_transfer: the only code of the bus that calls the transfer filter. */
struct ta_bus_tx_plug_s {
    /** An IMU2_A or IMU2_B frame (msg TA_IMU_MSG_A or _B, 8 bytes). */
    void (*imu)(ta_bus *b, int msg, const ta_can_frame *fr, int64_t now);
    /** INS1's complete epoch e at time t [us]: a master record for the slave's filter. */
    void (*master)(ta_bus *b, int64_t t, const ta_ins_sample *e);
    /** The transfer filter's estimate, with its counters as the dual-INS filter's. */
    void (*estimate)(const ta_bus *b, ta_estimate *est);
    /** INS2's attitude in INS1's body frame (ta_tx_attitude); TA_OK or its error. */
    ta_status (*attitude)(const ta_bus *b, ta_real *roll, ta_real *pitch, ta_real *heading);
};

/** The guide's part of the bus layer (guide_feed.c), plugged in by ta_bus_attach_guide. */
struct ta_bus_guide_plug_s {
    /** After the dual-INS filter stepped e (accepted). */
    void (*step)(ta_bus *b, const ta_epoch *e);
    /** The guidance at the estimate's flags: next manoeuvre, whether any cycle completed,
     * the angles' times [s]. */
    void (*values)(const ta_bus *b, uint32_t flags, uint32_t *next, int *valid, ta_real eta[3]);
};

/** A vendor unit's group assembly (vendor_groups.c), plugged in by ta_bus_attach_vendor. */
struct ta_bus_groups_plug_s {
    /** A frame for vendor INS ins: 1 if it is the INS's (taken or counted), 0 if not. */
    int (*take)(ta_bus *b, int ins, const ta_can_frame *fr, int64_t now);
    /** Close the groups open longer than epoch_timeout_us at now. */
    void (*expire)(ta_bus *b, int64_t now);
};

/* bus.c */
int64_t ta_bus_silence_allowed(const ta_bus *b, const ta_bus_ins *s);
void ta_bus_heard(const ta_bus *b, ta_bus_ins *s, int64_t now);

/* epoch.c */
void ta_bus_schedule(ta_bus *b, int64_t t_us);
void ta_bus_deliver(ta_bus *b, int ins, const ta_bus_slot *sl, int64_t now);

/* assembly.c: message msg (TA_MSG_*) of INS ins in the twinalign contract */
void ta_bus_take_contract(ta_bus *b, int ins, int msg, const ta_can_frame *fr, int64_t now);
void ta_bus_expire(ta_bus *b, int64_t now);

/* outputs.c */
int ta_bus_emit(ta_bus *b, int64_t now, ta_can_frame *out);

#endif
