/* Every compiled-in vendor profile the configuration names (ta_bus_attach_profiles): the
 * hosts' call, which links every profile of TA_PROFILES. */
#include "twinalign/bus.h"

ta_status ta_bus_attach_profiles(ta_bus *b)
{
    int i;
    if (b == NULL) {
        return TA_ERR_ARG;
    }
    for (i = 0; i < 2; ++i) {
        const ta_bus_vendor *v = NULL;
        switch (b->cfg.profile[i]) {
#if TA_WITH_SBG
        case TA_PROFILE_SBG: v = &ta_vendor_sbg; break;
#endif
#if TA_WITH_XSENS
        case TA_PROFILE_XSENS: v = &ta_vendor_xsens; break;
#endif
#if TA_WITH_OXTS
        case TA_PROFILE_OXTS: v = &ta_vendor_oxts; break;
#endif
        default: break;
        }
        if (v != NULL) {
            (void)ta_bus_attach_vendor(b, i, v);   /* the profile is the configuration's */
        }
    }
    return TA_OK;
}
