/* The bus layer's keys (ta_bus_config): their numbers from key_rows.h, and the rules between
 * them (profiles in the build, IDs that fit and do not overlap). */
#include <stddef.h>

#include "settings/settings.h"
#include "twinalign/bus.h"
#include "vendor/vendor.h"

#define TA_ROWS_BUS
#include "settings/key_numbers.h"

const ta_key_rows ta_bus_keys = {ROWS, sizeof ROWS / sizeof ROWS[0]};

static int overlap(uint32_t a, uint32_t na, uint32_t b, uint32_t nb)
{
    return a < b + nb && b < a + na;
}

/* The rules in the order they are checked: 1, 2 a profile not compiled in; 3, 4, 5 INS1's,
 * INS2's, the outputs' IDs beyond the ID width; 6 INS1's and INS2's IDs overlap; 7, 8 INS1's,
 * INS2's and the outputs' overlap. */
int ta_bus_config_rule(const ta_bus_config *c)
{
    const uint32_t limit = c->extended ? (1ul << 29) : (1ul << 11);
    uint32_t lo[3], hi[3];
    int i;
    if (!ta_vendor_available(c->profile[0])) {
        return 1;
    }
    if (!ta_vendor_available(c->profile[1])) {
        return 2;
    }
    for (i = 0; i < 2; ++i) {      /* each INS's IDs: [lo, hi] */
        ta_vendor_ids(c->profile[i], &lo[i], &hi[i]);
        if (c->profile[i] == TA_PROFILE_TWINALIGN || c->profile[i] == TA_PROFILE_IMU) {
            if (c->ins_base[i] >= limit || limit - c->ins_base[i] <= hi[i]) {
                return 3 + i;
            }
            lo[i] += c->ins_base[i];
            hi[i] += c->ins_base[i];
        }
        if (c->id_offset[i] >= limit || limit - c->id_offset[i] <= hi[i]) {
            return 3 + i;
        }
        lo[i] += c->id_offset[i];
        hi[i] += c->id_offset[i];
    }
    if (c->out_base >= limit || limit - c->out_base < TA_BUS_OUT_MSGS) {
        return 5;
    }
    lo[2] = c->out_base;
    hi[2] = c->out_base + TA_BUS_OUT_MSGS - 1;
    if (overlap(lo[0], hi[0] - lo[0] + 1, lo[1], hi[1] - lo[1] + 1)) {
        return 6;
    }
    for (i = 0; i < 2; ++i) {
        if (overlap(lo[i], hi[i] - lo[i] + 1, lo[2], hi[2] - lo[2] + 1)) {
            return 7 + i;
        }
    }
    return 0;
}

int ta_bus_config_valid(const ta_bus_config *c)
{
    return c != NULL && ta_keys_first_bad(&ta_bus_keys, c) < 0 && ta_bus_config_rule(c) == 0;
}
