/*
 * ta_restore and ta_tx_restore (the first byte's bit 1 picks) with hostile blobs, half of them
 * given a valid CRC (so the content checks are what is tested). Invariants: a refused blob
 * leaves the filter as it was; an accepted one steps on (the transfer filter: 300 IMU samples
 * and 30 INS1 records of a drive) without NaN or overflow.
 */
#include <stdint.h>
#include <string.h>

#include "filter/filter_internal.h"
#include "state/blob_io.h"
#include "fuzz_util.h"

static ta_filter f, before;
static ta_tx tx, tx_before;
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
    if (data[0] & 2) {
        ta_tx_config xc;
        ta_tx_config_default(&xc);
        FUZZ_REQUIRE(ta_tx_init(&tx, &xc) == TA_OK);
        memcpy(&tx_before, &tx, sizeof tx);
        if (ta_tx_restore(&tx, blob, n) != TA_OK) {
            FUZZ_REQUIRE(memcmp(&tx_before, &tx, sizeof tx) == 0);
            return 0;
        }
        fuzz_tx_check(&tx);
        for (k = 0; k < 300; ++k) {
            ta_imu_sample s;
            ta_ins_sample m;
            fuzz_tx_drive(k, &s, &m);
            if (k % 10 == 0) {
                (void)ta_tx_master(&tx, s.t_us - 3000, &m);
                fuzz_tx_check(&tx);
            }
            (void)ta_tx_imu(&tx, &s);
            fuzz_tx_check(&tx);
        }
        return 0;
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
