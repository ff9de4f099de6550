/*
 * Transfer alignment (twinalign/transfer.h) with hostile inputs: a plausible drive of IMU
 * samples and INS1 records whose fields (time tags, increments, every record value) the fuzzer
 * overwrites with raw bits. Invariants: a refused input leaves the filter as it was (counters
 * aside); the estimate is finite, an axis converged only while healthy and below its
 * threshold; no UB (the harness runs under ASan and UBSan).
 */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "fuzz_util.h"
#include "twinalign/transfer.h"

static ta_tx f, before;

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ta_tx_config c;
    size_t pos = 1;
    long k = 0;
    if (size < 1) {
        return 0;
    }
    ta_tx_config_default(&c);
    if (data[0] & 1) {
        c.time_offset_sigma_ms = 0;
    }
    if (data[0] & 2) {
        c.lever_sigma_m = 0;
    }
    FUZZ_REQUIRE(ta_tx_init(&f, &c) == TA_OK);
    while (pos + 3 <= size && k < 1000) {
        const uint8_t mode = data[pos], field = data[pos + 1], repeat = data[pos + 2];
        int r;
        pos += 3;
        for (r = 0; r <= repeat % 32; ++r) {
            ta_imu_sample s;
            ta_ins_sample m;
            int64_t tm;
            int st;
            fuzz_tx_drive(k++, &s, &m);
            tm = s.t_us - 3000;
            if (mode & 1) {           /* a raw time tag of the sample or the record */
                int64_t t;
                if (pos + sizeof t > size) {
                    return 0;
                }
                memcpy(&t, data + pos, sizeof t);
                pos += sizeof t;
                if (field & 1) {
                    tm = (mode & 2) ? fuzz_add_wrap(tm, t >> (field % 64)) : t;
                } else {
                    s.t_us = (mode & 2) ? fuzz_add_wrap(s.t_us, t >> (field % 64)) : t;
                }
            }
            if (mode & 4) {           /* one raw value of the sample or the record */
                ta_real v;
                if (pos + sizeof v > size) {
                    return 0;
                }
                memcpy(&v, data + pos, sizeof v);
                pos += sizeof v;
                if (field & 2) {
                    ((ta_real *)(void *)&m)[(field >> 2) % (sizeof m / sizeof(ta_real))] = v;
                } else {
                    ta_real *p = (field & 4) ? s.dvel : s.dang;
                    p[(field >> 3) % 3] = v;
                }
            }
            if ((mode & 8) || k % 10 == 0) {
                memcpy(&before, &f, sizeof f);
                st = ta_tx_master(&f, tm, &m);
                if (st < 0) {
                    before.count = f.count;
                    FUZZ_REQUIRE(memcmp(&before, &f, sizeof f) == 0);
                }
                fuzz_tx_check(&f);
            }
            memcpy(&before, &f, sizeof f);
            st = ta_tx_imu(&f, &s);
            if (st < 0) {
                before.count = f.count;
                FUZZ_REQUIRE(memcmp(&before, &f, sizeof f) == 0);
            }
            fuzz_tx_check(&f);
        }
    }
    return 0;
}
