/*
 * ta_bus_on_frame / ta_bus_poll with hostile traffic: frames whose IDs mostly hit the INSs'
 * (so the assembly, pairing and filter are reached), any length, flags and payload, receive
 * times that may stall or jump. Invariants: a call returns 0..TA_BUS_MAX_OUT frames, each of
 * an output ID and 8 bytes; the estimate is never NaN nor converged while unhealthy.
 */
#include <stdint.h>
#include <string.h>

#include "fuzz_util.h"
#include "twinalign/bus.h"

static ta_bus bus;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ta_bus_config bc;
    ta_config c;
    ta_can_frame out[TA_BUS_MAX_OUT];
    size_t pos = 0;
    int64_t rx = 0;
    ta_bus_config_default(&bc);
    ta_config_default(&c);
    FUZZ_REQUIRE(ta_bus_init(&bus, &bc, &c) == TA_OK);
    while (pos + 13 <= size) {
        ta_can_frame fr;
        const uint8_t *r = data + pos;
        int n, i;
        pos += 13;
        memset(&fr, 0, sizeof fr);
        /* r[0]: which ID (INS1, INS2, output, anything); r[1]: length and flags; r[2..3] time */
        fr.id = (r[0] & 0x80) ? (uint32_t)(r[0] & 0x7F) << 4 | (r[1] >> 4)
                              : bc.ins_base[(r[0] >> 3) & 1] + (uint32_t)(r[0] & 7);
        fr.len = (r[1] & 8) ? (uint8_t)(r[1] & 7) : 8;
        fr.flags = (r[1] & 4) ? (uint8_t)(r[1] >> 4) : 0;
        memcpy(fr.data, r + 5, 8);
        rx += (int64_t)(r[2] | r[3] << 8) * ((r[4] & 1) ? 100 : 1) - ((r[4] & 2) ? 1000 : 0);
        n = (r[4] & 4) ? ta_bus_poll(&bus, rx, out) : ta_bus_on_frame(&bus, &fr, rx, out);
        FUZZ_REQUIRE(n >= 0 && n <= TA_BUS_MAX_OUT);
        for (i = 0; i < n; ++i) {
            FUZZ_REQUIRE(out[i].len == 8 && out[i].id >= bc.out_base &&
                         out[i].id < bc.out_base + TA_BUS_OUT_MSGS);
        }
        fuzz_check_estimate(&bus.filter);
    }
    return 0;
}
