/* The vendor profiles' dispatch (vendor.h): a switch, not function pointers, so that the
 * stack check of ecu/check_lib.py sees every call. */
#include "vendor.h"

int ta_vendor_decode(int p, uint32_t id, const uint8_t *data, uint8_t len, ta_vendor_part *part)
{
    switch (p) {
    case TA_PROFILE_SBG: return ta_sbg_decode(id, data, len, part);
    default: return 0;
    }
}

unsigned ta_vendor_validity(int p, uint32_t word)
{
    switch (p) {
    case TA_PROFILE_SBG: return ta_sbg_validity(word);
    default: return 0;
    }
}

void ta_vendor_ids(int p, uint32_t *lo, uint32_t *hi)
{
    switch (p) {
    case TA_PROFILE_SBG: *lo = 0x100u; *hi = 0x137u; break;
    default: *lo = 0; *hi = TA_BUS_MSGS - 1; break;  /* twinalign: from bus.insN_base */
    }
}

void ta_vendor_lsb(int p, ta_real *att_arcsec, ta_real *vel_mps)
{
    switch (p) {
    case TA_PROFILE_SBG:   /* EKF_QUAT: 2 / 32767 rad of rotation; EKF_VEL_NED */
        *att_arcsec = TA_R(12.59);
        *vel_mps = TA_R(0.01);
        break;
    default:
        *att_arcsec = 0;
        *vel_mps = 0;
        break;
    }
}
