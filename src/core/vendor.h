/*
 * Vendor INS profiles (internal to the core): each vendor's frames, decoded by the C code
 * cantools generates from dbc/vendor/<vendor>.dbc, as the parts of an output group that the
 * bus layer assembles into an epoch (bus.c, "vendor groups"). The physical conventions are
 * converted here: NED to ENU, FRD to right-forward-up, the vendor's angles to
 * docs/conventions.md's heading, pitch and roll.
 */
#ifndef TWINALIGN_VENDOR_H
#define TWINALIGN_VENDOR_H

#include <stdint.h>

#include "twinalign/bus.h"

/** What a vendor frame is to the group assembly. */
enum {
    TA_VP_GROUP = 1, /**< opens a group: stamp = the group's raw time stamp [us] */
    TA_VP_ATT,       /**< v = heading, pitch, roll [rad] */
    TA_VP_VEL,       /**< v = v_E, v_N, v_U [m/s] */
    TA_VP_POS,       /**< v = latitude, longitude [rad] */
    TA_VP_ALT,       /**< v[0] = height above the ellipsoid [m] */
    TA_VP_STATUS,    /**< word = the solution status (ta_vendor_validity reads it) */
    TA_VP_CLOCK,     /**< stamp = the unit's raw time stamp [us] at GPS time of week word [ms] */
    TA_VP_UNUSED     /**< one of the profile's frames that twinalign does not use */
};

typedef struct {
    int kind;        /* TA_VP_* */
    uint32_t stamp;
    uint32_t word;
    ta_real v[3];
} ta_vendor_part;

/** Decode frame id (the profile's own ID: the INS's id_offset taken off) of profile p
 * (TA_PROFILE_*). Returns 1 with part filled, 0 if id is none of the profile's, -1 for a
 * frame of the wrong length, -2 for a value outside its range. O(1). */
int ta_vendor_decode(int p, uint32_t id, const uint8_t *data, uint8_t len, ta_vendor_part *part);

/** Validity bits (TA_VALID_ATT, TA_VALID_VEL, TA_VALID_POS, TA_NAV_READY; can_codec.h) of the
 * profile's solution status word. O(1). */
unsigned ta_vendor_validity(int p, uint32_t word);

/** The lowest and highest of the profile's IDs (before id_offset). O(1). */
void ta_vendor_ids(int p, uint32_t *lo, uint32_t *hi);

/** The profile's output resolution: attitude [arcsec] and velocity [m/s] (0 for twinalign's
 * own contract, whose LSBs are far below any INS's noise). O(1). */
void ta_vendor_lsb(int p, ta_real *att_arcsec, ta_real *vel_mps);

/* Each profile's own (vendor_<name>.c), as ta_vendor_decode / ta_vendor_validity. */
int ta_sbg_decode(uint32_t id, const uint8_t *d, uint8_t len, ta_vendor_part *p);
unsigned ta_sbg_validity(uint32_t s);

#endif
