/*
 * How an ECU firmware drives twinalign: static memory, one ta_bus (bus layer + filter) owned by
 * the firmware, every received CAN frame handed to ta_bus_on_frame with its receive time, the
 * frames it returns transmitted, the calibration kept across power cycles in flash. Built and
 * run for the ECU presets: on QEMU the "CAN controller" is a simulated turning drive of two
 * INSs (packed with the code cantools generates from dbc/twinalign.dbc) and "flash" a RAM page.
 * Its turn rate varies: in a steady level turn INS2's time offset (estimated by default) and the
 * heading misalignment move the attitude difference alike, and dpsi stays unconverged.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "bus/generated/ta_can.h"
#include "twinalign/bus.h"

static ta_bus bus;                   /* the firmware owns it: no heap */
static uint8_t flash_page[8192];     /* flash set aside for the state blob (4.3 KB in double) */
static long transmitted;

/* Board-specific stand-in for the CAN receive FIFO: the frames of epoch k of INS ins. */
static int receive_epoch_frames(long k, int ins, ta_can_frame f[6])
{
    const double t = 0.005 * (double)k, h = fmod(0.3 + 0.05 * t + 0.3 * sin(0.05 * t), 6.283185307179586);
    const double deg = 57.29577951308232, heading = h * deg - (ins ? 100e-6 * deg : 0.0);
    struct ta_can_ins1_time_t tm;
    struct ta_can_ins1_attitude_t at;
    struct ta_can_ins1_roll_vel_e_t rv;
    struct ta_can_ins1_vel_nu_t vn;
    struct ta_can_ins1_lat_alt_t la;
    struct ta_can_ins1_longitude_t lo;
    const uint8_t c = (uint8_t)k;
    int i;
    memset(f, 0, 6 * sizeof *f);
    tm.epoch_counter = c;
    tm.att_valid = tm.vel_valid = tm.nav_ready = tm.pos_valid = 1;
    tm.time_tag = (uint64_t)k * 5000u;
    at.epoch_counter = c;
    at.heading = ta_can_ins1_attitude_heading_encode(fmod(heading + 360.0, 360.0));
    at.pitch = 0;
    rv.epoch_counter = c;
    rv.roll = 0;
    rv.vel_e = ta_can_ins1_roll_vel_e_vel_e_encode(10 * sin(h));
    vn.epoch_counter = c;
    vn.vel_n = ta_can_ins1_vel_nu_vel_n_encode(10 * cos(h));
    vn.vel_u = 0;
    la.epoch_counter = c;
    la.latitude = ta_can_ins1_lat_alt_latitude_encode(0.7 * deg);
    la.altitude = 0;
    lo.epoch_counter = c;
    lo.longitude = 0;
    (void)ta_can_ins1_time_pack(f[0].data, &tm, 8);
    (void)ta_can_ins1_attitude_pack(f[1].data, &at, 8);
    (void)ta_can_ins1_roll_vel_e_pack(f[2].data, &rv, 8);
    (void)ta_can_ins1_vel_nu_pack(f[3].data, &vn, 8);
    (void)ta_can_ins1_lat_alt_pack(f[4].data, &la, 8);
    (void)ta_can_ins1_longitude_pack(f[5].data, &lo, 8);
    for (i = 0; i < 6; ++i) {
        f[i].id = bus.cfg.ins_base[ins] + (uint32_t)i;
        f[i].len = 8;
    }
    return k < 20000;
}

/* Board-specific: put a frame in the CAN transmit mailbox. */
static void can_transmit(const ta_can_frame *f)
{
    (void)f;
    ++transmitted;
}

int main(void)
{
    ta_bus_config bcfg;
    ta_config cfg;
    ta_can_frame rx[6], tx[TA_BUS_MAX_OUT];
    ta_estimate est;
    long k;
    ta_bus_config_default(&bcfg);
    ta_config_default(&cfg);
    if (ta_bus_init(&bus, &bcfg, &cfg) != TA_OK) {
        return 1;
    }
    /* power-up: resume the calibration if the flash holds a valid blob, else start fresh */
    if (ta_restore(&bus.filter, flash_page, sizeof flash_page) == TA_OK) {
        ta_bus_report(&bus, TA_BUS_HOST_RESUMED, 0);
    }
    for (k = 0; receive_epoch_frames(k, 0, rx); ++k) {   /* the CAN receive interrupt */
        int ins, i, j;
        for (ins = 0; ins < 2; ++ins) {
            (void)receive_epoch_frames(k, ins, rx);
            for (i = 0; i < 6; ++i) {
                const int64_t rx_us = (int64_t)k * 5000 + ins * 120 + i * 20; /* a free-running timer */
                const int n = ta_bus_on_frame(&bus, &rx[i], rx_us, tx);
                for (j = 0; j < n; ++j) {
                    can_transmit(&tx[j]);
                }
            }
        }
        if (k % 2000 == 0) {                              /* a log line every 10 s */
            ta_get_estimate(&bus.filter, &est);
            printf("t %7.2f s  dpsi %8.2f +- %6.2f arcsec  flags %02x  frames out %ld\n",
                   (double)est.t_us * 1e-6, (double)est.angle[2] * 206264.8,
                   (double)est.sigma[2] * 206264.8, (unsigned)est.flags, transmitted);
        }
        if (k % 12000 == 0 && ta_save(&bus.filter, flash_page, sizeof flash_page) == 0) {
            return 1;                                     /* the page is too small for the blob */
        }
    }
    ta_get_estimate(&bus.filter, &est);
    printf("dpsi %.2f arcsec (truth 20.63), %lu epochs paired, %ld frames out\n",
           (double)est.angle[2] * 206264.8, (unsigned long)bus.count.paired, transmitted);
    return (est.flags & TA_FLAG_HEALTHY) && fabs((double)est.angle[2] * 206264.8 - 20.6) < 1.0 &&
                   bus.count.paired == 20000 ? 0 : 1;
}
