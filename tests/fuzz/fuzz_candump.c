/*
 * The candump line parser (src/host/candump.c) on any line. Invariants: it returns -1 (with a
 * message), 0 or 1; a parsed frame is within its limits and formats back into a line that
 * parses to the same frame.
 */
#include <stdint.h>
#include <string.h>

#include "candump.h"
#include "fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char line[1024], again[256], iface[32], iface2[32], err[128];
    ta_can_frame f, g;
    int64_t t, t2;
    int rc;
    if (size >= sizeof line) {
        return 0;
    }
    memcpy(line, data, size);
    line[size] = '\0';
    err[0] = '\0';
    rc = ta_candump_parse(line, &t, iface, sizeof iface, &f, err, sizeof err);
    FUZZ_REQUIRE(rc >= -1 && rc <= 1);
    if (rc < 0) {
        FUZZ_REQUIRE(err[0] != '\0');
        return 0;
    }
    if (rc == 0) {
        return 0;
    }
    FUZZ_REQUIRE(f.len <= TA_CAN_MAX_LEN);
    FUZZ_REQUIRE(f.id <= ((f.flags & TA_CAN_EXT) ? 0x1FFFFFFFu : 0x7FFu) || (f.flags & TA_CAN_ERR));
    FUZZ_REQUIRE(ta_candump_format(again, sizeof again, t, iface, &f) > 0);
    again[strcspn(again, "\n")] = '\0';
    FUZZ_REQUIRE(ta_candump_parse(again, &t2, iface2, sizeof iface2, &g, err, sizeof err) == 1);
    FUZZ_REQUIRE(t2 == t && g.id == f.id && g.len == f.len && g.flags == f.flags &&
                 memcmp(g.data, f.data, f.len) == 0 && strcmp(iface, iface2) == 0);
    return 0;
}
