/*
 * On the emulated board: the paper scenario (simulated on the host, read over semihosting)
 * through the core built for this target, against the host double build's estimate on the
 * same data (within 0.3 arcsec). Prints both.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ins_csv.h"
#include "twinalign/twinalign.h"

static ta_filter filter;

static int last_row(const char *path, double est[3])
{
    char line[512], last[512] = "";
    FILE *fp = fopen(path, "r");
    if (fp == NULL) {
        return -1;
    }
    while (fgets(line, sizeof line, fp) != NULL) {
        memcpy(last, line, sizeof last);
    }
    fclose(fp);
    return sscanf(last, "%*f,%lf,%lf,%lf", &est[0], &est[1], &est[2]) == 3 ? 0 : -1;
}

int main(void)
{
    ta_csv_reader r1, r2;
    ta_config cfg;
    ta_epoch e;
    ta_estimate est;
    double ref[3];
    long n = 0;
    int i, ok = 1;
    memset(&e, 0, sizeof e);
    if (ta_csv_open(&r1, TA_DATA_DIR "/ins1.csv") != 0 || ta_csv_open(&r2, TA_DATA_DIR "/ins2.csv") != 0) {
        printf("cannot open the simulated data in %s\n", TA_DATA_DIR);
        return 1;
    }
    if (last_row(TA_DATA_DIR "/host-double.csv", ref) != 0) {
        printf("cannot read the host reference %s/host-double.csv\n", TA_DATA_DIR);
        return 1;
    }
    ta_config_default(&cfg);
    ta_init(&filter, &cfg);
    for (;;) {
        int64_t t2;
        const int a = ta_csv_next(&r1, &e.t_us, &e.ins1), b = ta_csv_next(&r2, &t2, &e.ins2);
        if (a != 1 || b != 1 || t2 != e.t_us) {
            if (a < 0 || b < 0 || (a == 1 && t2 != e.t_us)) {
                printf("bad input: %s%s\n", r1.err, r2.err);
                return 1;
            }
            break;
        }
        if (ta_step(&filter, &e) < 0) {
            ok = 0;
        }
        ++n;
    }
    ta_get_estimate(&filter, &est);
    printf("%ld epochs, %s scalar; estimate (arcsec) vs host double:\n", n,
           sizeof(ta_real) == 4 ? "float" : "double");
    for (i = 0; i < 3; ++i) {
        const double got = (double)est.angle[i] * 206264.80624709636;
        printf("  %-6s %11.4f  host %11.4f  diff %+.4f  sigma %.4f\n", i == 0 ? "dtheta" : i == 1 ? "dgamma" : "dpsi",
               got, ref[i], got - ref[i], (double)est.sigma[i] * 206264.80624709636);
        ok &= fabs(got - ref[i]) < 0.3;
    }
    ok &= (est.flags & TA_FLAG_HEALTHY) != 0 && (est.flags & 7u) == 7u && n > 100000;
    printf("%s\n", ok ? "PASS" : "FAIL");
    return ok ? 0 : 1;
}
