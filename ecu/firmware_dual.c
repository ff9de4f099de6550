/*
 * The dual-INS firmware on CAN whose size ecu/check_lib.py reports (the ECU guide's table):
 * what a firmware that calibrates two INSs off the bus calls, and nothing else. Frames come from
 * a volatile mailbox (a CAN controller's receive buffer stands in), the state blob goes to a
 * flash page. TA_FW_VENDOR1 / TA_FW_VENDOR2 name a vendor profile to attach for INS1 / INS2
 * (ta_vendor_sbg, ...); TA_FW_TRANSFER attaches the transfer filter (INS2 a raw IMU), TA_FW_GUIDE
 * the guide (the next manoeuvre on the bus, TA_Guidance). Built
 * and linked by ecu/CMakeLists.txt with --gc-sections, never run.
 */
#include <stdint.h>

#include "twinalign/bus.h"
#include "twinalign/twinalign.h"
#if defined(TA_FW_TRANSFER)
#include "twinalign/transfer.h"
#endif
#if defined(TA_FW_GUIDE)
#include "twinalign/guide.h"
#endif

volatile ta_can_frame ta_fw_mailbox;   /* the CAN controller's receive buffer */
volatile int64_t ta_fw_clock_us;       /* its receive timestamp */
volatile uint32_t ta_fw_filters[TA_BUS_MAX_RX_IDS];
volatile ta_real ta_fw_estimate[3];

static ta_bus bus;
static uint8_t flash_page[8192];
#if defined(TA_FW_TRANSFER)
static ta_tx tx;
#endif
#if defined(TA_FW_GUIDE)
static ta_guide guide;
#endif

static void transmit(const ta_can_frame *f, int n)
{
    int i;
    for (i = 0; i < n; ++i) {
        ta_fw_mailbox.id = f[i].id;    /* the transmit buffer, in this stand-in */
    }
}

int main(void)
{
    ta_bus_config bc;
    ta_config fc;
    ta_can_frame out[TA_BUS_MAX_OUT];
    uint32_t ids[TA_BUS_MAX_RX_IDS];
    ta_estimate est;
    int n, i;
    uint32_t k;
    ta_bus_config_default(&bc);
    ta_config_default(&fc);
#if defined(TA_FW_VENDOR1)
    bc.profile[0] = TA_FW_PROFILE1;
#endif
#if defined(TA_FW_VENDOR2)
    bc.profile[1] = TA_FW_PROFILE2;
    bc.id_offset[1] = 0x40;
#endif
#if defined(TA_FW_TRANSFER)
    bc.profile[1] = TA_PROFILE_IMU;
#endif
    if (ta_bus_init(&bus, &bc, &fc) != TA_OK) {
        return 1;
    }
#if defined(TA_FW_VENDOR1)
    (void)ta_bus_attach_vendor(&bus, 0, &TA_FW_VENDOR1);
#endif
#if defined(TA_FW_VENDOR2)
    (void)ta_bus_attach_vendor(&bus, 1, &TA_FW_VENDOR2);
#endif
#if defined(TA_FW_TRANSFER)
    {
        ta_tx_config xc;
        ta_tx_config_default(&xc);
        if (ta_bus_attach_transfer(&bus, &tx, &xc) != TA_OK) {
            return 1;
        }
    }
#endif
#if defined(TA_FW_GUIDE)
    {
        ta_guide_config gc;
        ta_guide_config_default(&gc);
        if (ta_bus_attach_guide(&bus, &guide, &gc) != TA_OK) {
            return 1;
        }
    }
#endif
    n = ta_bus_rx_ids(&bc, ids);
    for (i = 0; i < n; ++i) {
        ta_fw_filters[i] = ids[i];
    }
    if (ta_restore(&bus.filter, flash_page, sizeof flash_page) == TA_OK) {
        ta_bus_report(&bus, TA_BUS_HOST_RESUMED, 0);
    }
    for (k = 0;; ++k) {
        ta_can_frame f;
        f.id = ta_fw_mailbox.id;
        f.len = ta_fw_mailbox.len;
        f.flags = ta_fw_mailbox.flags;
        for (i = 0; i < TA_CAN_MAX_LEN; ++i) {
            f.data[i] = ta_fw_mailbox.data[i];
        }
        if (f.len != 0) {
            transmit(out, ta_bus_on_frame(&bus, &f, ta_fw_clock_us, out));
        } else {
            transmit(out, ta_bus_poll(&bus, ta_fw_clock_us, out));
        }
        if ((k & 0xFFFFu) == 0 && ta_blob_size() <= sizeof flash_page) {
            ta_get_estimate(&bus.filter, &est);
            ta_fw_estimate[0] = est.angle[0];
            (void)ta_save(&bus.filter, flash_page, sizeof flash_page);
        }
    }
}
