/* The receive IDs of a configuration (ta_bus_rx_ids): what a host's CAN filters pass. */
#include "twinalign/bus.h"

#include "vendor/vendor.h"

int ta_bus_rx_ids(const ta_bus_config *c, uint32_t ids[TA_BUS_MAX_RX_IDS])
{
    int n = 0, i, k;
    if (c == NULL || ids == NULL) {
        return -1;
    }
    for (i = 0; i < 2; ++i) {
        uint32_t own[TA_VENDOR_MAX_IDS];
        int m = ta_vendor_id_list(c->profile[i], own);
        if (c->profile[i] == TA_PROFILE_TWINALIGN) {
            for (k = 0; k < TA_BUS_MSGS; ++k) {
                own[k] = c->ins_base[i] + (uint32_t)k;
            }
            m = TA_BUS_MSGS;
        } else if (c->profile[i] == TA_PROFILE_IMU) {
            own[0] = c->ins_base[i] + TA_IMU_MSG_A;
            own[1] = c->ins_base[i] + TA_IMU_MSG_B;
            m = 2;
        }
        for (k = 0; k < m; ++k) {
            ids[n++] = own[k] + c->id_offset[i];
        }
    }
    return n;
}
