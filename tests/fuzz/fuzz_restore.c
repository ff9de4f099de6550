/*
 * ta_restore with hostile blobs, half of them given a valid CRC (so the content checks are
 * what is tested). Invariants: a refused blob leaves the filter as it was; an accepted one
 * steps on without NaN or overflow.
 */
#include <stdint.h>
#include <string.h>

#include "../../src/core/internal.h"
#include "fuzz_util.h"

static ta_filter f, before;
static uint8_t blob[16384];

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ta_config c;
    size_t n;
    ta_status st;
    long k;
    if (size < 1 || size - 1 > sizeof blob) {
        return 0;
    }
    n = size - 1;
    memcpy(blob, data + 1, n);
    if ((data[0] & 1) && n >= 8) {    /* a writer with a bug, not a broken disk: CRC right */
        const uint32_t crc = ta_crc32(blob, n - 4);
        blob[n - 4] = (uint8_t)crc;
        blob[n - 3] = (uint8_t)(crc >> 8);
        blob[n - 2] = (uint8_t)(crc >> 16);
        blob[n - 1] = (uint8_t)(crc >> 24);
    }
    ta_config_default(&c);
    FUZZ_REQUIRE(ta_init(&f, &c) == TA_OK);
    memcpy(&before, &f, sizeof f);
    st = ta_restore(&f, blob, n);
    if (st != TA_OK) {
        FUZZ_REQUIRE(memcmp(&before, &f, sizeof f) == 0);
        return 0;
    }
    fuzz_check_estimate(&f);
    for (k = 0; k < 200; ++k) {
        ta_epoch e;
        fuzz_epoch(k, &e);
        e.t_us = f.t_last_us + 5000 * (k + 1);   /* both within TA_T_MAX_US: no overflow */
        (void)ta_step(&f, &e);
        fuzz_check_estimate(&f);
    }
    return 0;
}
