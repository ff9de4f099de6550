/*
 * ta_bus_on_frame / ta_bus_poll with hostile traffic: frames whose IDs mostly hit the INSs'
 * (so the assembly, pairing and filter are reached), any length, flags and payload, receive
 * times that may stall or jump. An input whose length is not a multiple of 13 starts with a
 * header whose first byte picks each INS's profile (twinalign, SBG, Xsens, OxTS; bit 6: INS2 a
 * raw IMU, transfer alignment) and clock: the
 * IDs are then mostly the ones the bus reads (ta_bus_rx_ids), picked by index. Invariants: a call returns 0..TA_BUS_MAX_OUT frames, each of an
 * output ID and 8 bytes; the estimate is never NaN nor converged while unhealthy.
 */
#include <stdint.h>
#include <string.h>

#include "fuzz_util.h"
#include "twinalign/bus.h"

static ta_bus bus;
static ta_tx tx;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ta_bus_config bc;
    ta_config c;
    ta_can_frame out[TA_BUS_MAX_OUT];
    uint32_t ids[TA_BUS_MAX_RX_IDS];
    int n_ids = 0;
    size_t pos = 0;
    int64_t rx = 0;
    ta_bus_config_default(&bc);
    ta_config_default(&c);
    if (size % 13 != 0) {
        pos = size % 13;
        bc.profile[0] = data[0] & 3;
        bc.profile[1] = (data[0] >> 2) & 3;
        bc.clock[0] = (data[0] >> 4) & 1;
        bc.clock[1] = (data[0] >> 5) & 1;
        if (data[0] & 0x40) {            /* INS2 a raw IMU: transfer alignment */
            bc.profile[1] = TA_PROFILE_IMU;
        }
        bc.extended = 1;                 /* room for every offset */
        bc.id_offset[1] = 0x1000;
        n_ids = ta_bus_rx_ids(&bc, ids);
    }
    FUZZ_REQUIRE(ta_bus_init(&bus, &bc, &c) == TA_OK);
    FUZZ_REQUIRE(ta_bus_attach_profiles(&bus) == TA_OK);
    if (bc.profile[1] == TA_PROFILE_IMU) {
        ta_tx_config xc;
        ta_tx_config_default(&xc);
        FUZZ_REQUIRE(ta_bus_attach_transfer(&bus, &tx, &xc) == TA_OK);
    }
    while (pos + 13 <= size) {
        ta_can_frame fr;
        const uint8_t *r = data + pos;
        int n, i;
        pos += 13;
        memset(&fr, 0, sizeof fr);
        /* r[0]: which ID (INS1, INS2, output, anything); r[1]: length and flags; r[2..3] time */
        fr.id = (r[0] & 0x80)  ? (uint32_t)(r[0] & 0x7F) << 4 | (r[1] >> 4)
                : n_ids > 0    ? ids[(r[0] & 0x7F) % n_ids]
                               : bc.ins_base[(r[0] >> 3) & 1] + (uint32_t)(r[0] & 7);
        fr.len = (r[1] & 8) ? (uint8_t)(r[1] & 7) : 8;
        fr.flags = (r[1] & 4) ? (uint8_t)(r[1] >> 4) : 0;
        if (bc.extended) {
            fr.flags = (uint8_t)(fr.flags | TA_CAN_EXT);
        }
        memcpy(fr.data, r + 5, 8);
        rx += (int64_t)(r[2] | r[3] << 8) * ((r[4] & 1) ? 100 : 1) - ((r[4] & 2) ? 1000 : 0);
        n = (r[4] & 4) ? ta_bus_poll(&bus, rx, out) : ta_bus_on_frame(&bus, &fr, rx, out);
        FUZZ_REQUIRE(n >= 0 && n <= TA_BUS_MAX_OUT);
        for (i = 0; i < n; ++i) {
            FUZZ_REQUIRE(out[i].len == 8 && out[i].id >= bc.out_base &&
                         out[i].id < bc.out_base + TA_BUS_OUT_MSGS);
        }
        fuzz_check_estimate(&bus.filter);
        if (bus.tx != NULL) {
            ta_estimate e;
            FUZZ_REQUIRE(ta_tx_estimate(&tx, &e) == TA_OK);
            for (i = 0; i < 3; ++i) {
                FUZZ_REQUIRE(e.angle[i] == e.angle[i] && e.sigma[i] == e.sigma[i]);
                FUZZ_REQUIRE(!(e.flags & (TA_FLAG_CONV_THETA << i)) || (e.flags & TA_FLAG_HEALTHY));
            }
        }
    }
    return 0;
}
