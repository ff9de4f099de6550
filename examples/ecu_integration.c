/*
 * How an ECU firmware drives twinalign: static memory, one filter owned by the firmware,
 * state kept across power cycles in flash. Built and run for the ECU presets (on QEMU the
 * "CAN" is a simulated turning drive and "flash" a RAM page).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "twinalign/twinalign.h"

static ta_filter filter;             /* the firmware owns the filter: no heap */
static uint8_t flash_page[2048];     /* a flash sector set aside for the state blob */

/* Board-specific: decode the frames of one epoch of both INSs (the CAN codec does this). */
static int can_receive_epoch(long k, ta_epoch *e)
{
    const double t = 0.005 * (double)k, h = fmod(0.3 + 0.05 * t, 6.283185307179586);
    memset(e, 0, sizeof *e);
    e->t_us = (int64_t)k * 5000;
    e->ins1.lat = (ta_real)0.7;
    e->ins1.vel[0] = (ta_real)(10 * sin(h));
    e->ins1.vel[1] = (ta_real)(10 * cos(h));
    e->ins1.heading = (ta_real)h;
    e->ins2 = e->ins1;
    e->ins2.heading = (ta_real)fmod(h - 100e-6 + 6.283185307179586, 6.283185307179586);  /* dpsi */
    return k < 20000;
}

/* Board-specific: send the estimate (the CAN codec packs it). */
static void can_transmit_estimate(const ta_estimate *est)
{
    printf("t %7.2f s  dpsi %8.2f +- %6.2f arcsec  flags %02x\n", (double)est->t_us * 1e-6,
           (double)est->angle[2] * 206264.8, (double)est->sigma[2] * 206264.8, (unsigned)est->flags);
}

int main(void)
{
    ta_config cfg;
    ta_epoch e;
    ta_estimate est;
    long k;
    ta_config_default(&cfg);
    /* power-up: resume the calibration if the flash holds a valid blob, else start fresh */
    if (ta_restore(&filter, flash_page, sizeof flash_page) != TA_OK) {
        ta_init(&filter, &cfg);
    }
    for (k = 0; can_receive_epoch(k, &e); ++k) {   /* the 200 Hz loop */
        if (ta_step(&filter, &e) < 0) {
            continue;                                /* counted inside; the state is untouched */
        }
        if (k % 2000 == 0) {                         /* outputs at 0.1 Hz here */
            ta_get_estimate(&filter, &est);
            can_transmit_estimate(&est);
        }
        if (k % 12000 == 0 && ta_save(&filter, flash_page, sizeof flash_page) == 0) {
            return 1;                                /* the page is too small for the blob */
        }
    }
    ta_get_estimate(&filter, &est);
    can_transmit_estimate(&est);
    return (est.flags & TA_FLAG_HEALTHY) && fabs((double)est.angle[2] * 206264.8 - 20.6) < 1.0 ? 0 : 1;
}
