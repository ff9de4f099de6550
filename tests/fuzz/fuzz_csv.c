/*
 * The INS CSV reader (src/host/ins_csv.c) on any text. Invariants: each row is refused with a
 * file:line:col message, or read with finite values in SI and a time tag after the previous one
 * and within TA_CSV_T_MAX_S.
 */
#include <stdint.h>
#include <string.h>

#include "fuzz_util.h"
#include "ins_csv.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ta_csv_reader r;
    FILE *fp;
    int64_t last = 0;
    int have = 0, rows = 0;
    if (size == 0 || (fp = fmemopen((void *)(uintptr_t)data, size, "r")) == NULL) {
        return 0;
    }
    if (ta_csv_open_stream(&r, fp, "fuzz.csv") != 0) {
        FUZZ_REQUIRE(strncmp(r.err, "fuzz.csv:", 9) == 0);
        ta_csv_close(&r);
        return 0;
    }
    for (;;) {
        int64_t t;
        ta_ins_sample s;
        const int rc = ta_csv_next(&r, &t, &s);
        FUZZ_REQUIRE(rc >= -1 && rc <= 1);
        if (rc < 0) {
            FUZZ_REQUIRE(strncmp(r.err, "fuzz.csv:", 9) == 0);
            break;
        }
        if (rc == 0 || ++rows > 10000) {
            break;
        }
        FUZZ_REQUIRE(!have || t > last);
        FUZZ_REQUIRE(t <= (int64_t)(TA_CSV_T_MAX_S * 1e6) && t >= -(int64_t)(TA_CSV_T_MAX_S * 1e6));
        FUZZ_REQUIRE(isfinite((double)s.lat) && isfinite((double)s.heading) &&
                     isfinite((double)s.vel[2]));
        last = t;
        have = 1;
    }
    ta_csv_close(&r);
    return 0;
}
