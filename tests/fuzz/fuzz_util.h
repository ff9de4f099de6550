/* Shared by the libFuzzer harnesses: the invariants every one checks, and a synthetic drive. */
#ifndef TA_FUZZ_UTIL_H
#define TA_FUZZ_UTIL_H

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "twinalign/transfer.h"
#include "twinalign/twinalign.h"

#define FUZZ_REQUIRE(c)                                                                   \
    do {                                                                                  \
        if (!(c)) {                                                                       \
            fprintf(stderr, "invariant broken at %s:%d: %s\n", __FILE__, __LINE__, #c);   \
            abort();                                                                      \
        }                                                                                 \
    } while (0)

/* a + b wrapped like the hardware (the harness's own sum must not be the UB it reports) */
static inline int64_t fuzz_add_wrap(int64_t a, int64_t b)
{
    return (int64_t)((uint64_t)a + (uint64_t)b);
}

/* The estimate is finite; an axis converged only when the filter is healthy and its sigma is
 * below the threshold. */
static inline void fuzz_check_estimate(const ta_filter *f)
{
    ta_estimate e;
    int i;
    ta_get_estimate(f, &e);
    for (i = 0; i < 3; ++i) {
        FUZZ_REQUIRE(isfinite((double)e.angle[i]) && isfinite((double)e.sigma[i]));
        if (e.flags & (TA_FLAG_CONV_THETA << i)) {
            FUZZ_REQUIRE(e.flags & TA_FLAG_HEALTHY);
            FUZZ_REQUIRE(e.sigma[i] < ta_filter_config(f)->converged_sigma_arcsec * TA_ARCSEC);
        }
    }
}

/* Epoch k of a plausible drive (10 m/s, turning, INS2 misaligned by 0.1 deg). */
static inline void fuzz_epoch(long k, ta_epoch *e)
{
    const double t = 0.005 * (double)k, h = fmod(0.3 + 0.05 * t, 6.283185307179586);
    memset(e, 0, sizeof *e);
    e->t_us = (int64_t)k * 5000;
    e->ins1.lat = (ta_real)0.7;
    e->ins1.lon = (ta_real)2.0;
    e->ins1.alt = 100;
    e->ins1.vel[0] = (ta_real)(10 * sin(h));
    e->ins1.vel[1] = (ta_real)(10 * cos(h));
    e->ins1.pitch = (ta_real)(0.02 * sin(0.1 * t));
    e->ins1.roll = (ta_real)0.01;
    e->ins1.heading = (ta_real)h;
    e->ins2 = e->ins1;
    e->ins2.heading = (ta_real)(h - 0.00175);
    e->ins2.pitch = (ta_real)(e->ins1.pitch + 0.00175);
}

/* Transfer alignment: the estimate is finite, an axis converged only while healthy and below
 * its threshold. */
static inline void fuzz_tx_check(const ta_tx *f)
{
    ta_estimate e;
    ta_real bg[3], sbg[3], ba[3], sba[3];
    int i;
    FUZZ_REQUIRE(ta_tx_estimate(f, &e) == TA_OK);
    FUZZ_REQUIRE(ta_tx_biases(f, bg, sbg, ba, sba) == TA_OK);
    for (i = 0; i < 3; ++i) {
        FUZZ_REQUIRE(isfinite((double)e.angle[i]) && isfinite((double)e.sigma[i]));
        if (e.flags & (TA_FLAG_CONV_THETA << i)) {
            FUZZ_REQUIRE(e.flags & TA_FLAG_HEALTHY);
            FUZZ_REQUIRE(e.sigma[i] < f->cfg.converged_sigma_arcsec * TA_ARCSEC);
        }
    }
    FUZZ_REQUIRE(isfinite((double)e.time_offset));
}

/* Sample k of a drive: 10 m/s, turning at 0.05 rad/s, rolling gently; INS1 every 10th. */
static inline void fuzz_tx_drive(long k, ta_imu_sample *s, ta_ins_sample *m)
{
    const double t = 0.01 * (double)k, h = 0.3 + 0.05 * t, g = 9.80;
    memset(s, 0, sizeof *s);
    memset(m, 0, sizeof *m);
    s->t_us = (int64_t)k * 10000;
    s->dang[1] = (ta_real)(0.001 * cos(t));
    s->dang[2] = (ta_real)(-0.0005);
    s->dvel[0] = (ta_real)(0.005 * sin(t));
    s->dvel[2] = (ta_real)(g * 0.01);
    m->lat = (ta_real)0.7;
    m->lon = (ta_real)2.0;
    m->alt = 100;
    m->vel[0] = (ta_real)(10 * sin(h));
    m->vel[1] = (ta_real)(10 * cos(h));
    m->roll = (ta_real)(0.1 * sin(t));
    m->heading = (ta_real)h;
}

#endif
