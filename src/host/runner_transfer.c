/*
 * twinalign --ins1 A.csv --imu2 B.csv: transfer alignment (twinalign/transfer.h) from INS1's
 * output CSV and INS2's IMU CSV. The two files are merged on their time tags: every INS1
 * record goes to the filter once the IMU stream has reached its tag, and each IMU sample after
 * the records at or before it, as a live receiver would see them.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ins_csv.h"
#include "runner.h"
#include "twinalign/pair.h"
#include "twinalign/transfer.h"

#define DPH_PER_RADPS 206264.80624709636 /* rad/s -> deg/h: the same factor as rad -> arcsec */
#define MG_PER_MPS2 (1000.0 / 9.80665)

const char *const TRANSFER_COLUMNS =
    ",bg_x_dph,bg_y_dph,bg_z_dph,sigma_bg_x_dph,sigma_bg_y_dph,sigma_bg_z_dph,"
    "ba_x_mg,ba_y_mg,ba_z_mg,sigma_ba_x_mg,sigma_ba_y_mg,sigma_ba_z_mg,unoriented";

typedef struct {
    ta_tx f;
    ta_csv_reader r1, r2;
    FILE *fo;
    int64_t period_us, next_out;
    int have_out;
    uint32_t fused_seen;
} tx_run;

void transfer_estimate(const ta_tx *f, ta_estimate *e)
{
    ta_tx_estimate(f, e);
}

void write_transfer_row(FILE *fo, const ta_tx *f)
{
    ta_estimate e;
    ta_real bg[3], sbg[3], ba[3], sba[3];
    int i;
    transfer_estimate(f, &e);
    ta_tx_biases(f, bg, sbg, ba, sba);
    write_fields(fo, &e);
    for (i = 0; i < 3; ++i) {
        fprintf(fo, ",%.4f", (double)bg[i] * DPH_PER_RADPS);
    }
    for (i = 0; i < 3; ++i) {
        fprintf(fo, ",%.4f", (double)sbg[i] * DPH_PER_RADPS);
    }
    for (i = 0; i < 3; ++i) {
        fprintf(fo, ",%.5f", (double)ba[i] * MG_PER_MPS2);
    }
    for (i = 0; i < 3; ++i) {
        fprintf(fo, ",%.5f", (double)sba[i] * MG_PER_MPS2);
    }
    fprintf(fo, ",%d\n", (e.flags & TA_FLAG_UNORIENTED) ? 1 : 0);
}

static void write_tx_row(tx_run *r)
{
    write_transfer_row(r->fo, &r->f);
}

/* A row when a record was fused and the period is due (every fused record for rate 0). */
static void maybe_row(tx_run *r)
{
    const int64_t t = r->f.t_fused_us;
    if (r->f.count.fused == r->fused_seen) {
        return;
    }
    r->fused_seen = r->f.count.fused;
    if (!r->have_out || r->period_us == 0 || t >= r->next_out) {
        write_tx_row(r);
        r->next_out = (r->have_out ? r->next_out : t) + r->period_us;
        if (r->period_us > 0 && r->next_out <= t) {
            r->next_out += ((t - r->next_out) / r->period_us + 1) * r->period_us;
        }
        r->have_out = 1;
    }
}

void print_transfer_estimate(const ta_tx *f, const ta_settings *s)
{
    static const char *axis[3] = {"dtheta", "dgamma", "dpsi"};
    ta_estimate e;
    ta_real bg[3], sbg[3], ba[3], sba[3];
    int i;
    transfer_estimate(f, &e);
    ta_tx_biases(f, bg, sbg, ba, sba);
    printf("%s\n", (e.flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy");
    print_consistency(&e);
    for (i = 0; i < 3; ++i) {
        printf("%-7s %12.2f arcsec  sigma %8.2f  %s\n", axis[i],
               (double)e.angle[i] * ARCSEC_PER_RAD, (double)e.sigma[i] * ARCSEC_PER_RAD,
               (e.flags & (TA_FLAG_CONV_THETA << i)) ? "converged" : "not converged");
    }
    printf("time offset %9.3f ms  sigma %7.3f  %s\n", (double)e.time_offset * 1e3,
           (double)e.sigma_time_offset * 1e3,
           s->tx.time_offset_sigma_ms > 0 ? ((e.flags & TA_FLAG_CONV_TIME) ? "converged"
                                                                            : "not converged")
                                          : "configured");
    printf("lever arm   %.3f %.3f %.3f m  sigma %.3f %.3f %.3f  %s\n", (double)e.lever[0],
           (double)e.lever[1], (double)e.lever[2], (double)e.sigma_lever[0],
           (double)e.sigma_lever[1], (double)e.sigma_lever[2],
           s->tx.lever_sigma_m > 0 ? ((e.flags & TA_FLAG_CONV_LEVER) ? "converged" : "not converged")
                                   : "configured");
    printf("gyro bias   %.2f %.2f %.2f deg/h  sigma %.2f %.2f %.2f\n",
           (double)bg[0] * DPH_PER_RADPS, (double)bg[1] * DPH_PER_RADPS,
           (double)bg[2] * DPH_PER_RADPS, (double)sbg[0] * DPH_PER_RADPS,
           (double)sbg[1] * DPH_PER_RADPS, (double)sbg[2] * DPH_PER_RADPS);
    printf("accel bias  %.3f %.3f %.3f mg  sigma %.3f %.3f %.3f\n", (double)ba[0] * MG_PER_MPS2,
           (double)ba[1] * MG_PER_MPS2, (double)ba[2] * MG_PER_MPS2,
           (double)sba[0] * MG_PER_MPS2, (double)sba[1] * MG_PER_MPS2,
           (double)sba[2] * MG_PER_MPS2);
    if (f->orient.state == TA_TX_ORIENT_GIVEN) {
        printf("orientation: nominal (tx.orientation = nominal, or resumed)\n");
    } else if (f->orient.state == TA_TX_ORIENT_FOUND) {
        ta_real a[3], sigma;
        (void)ta_tx_orientation(f, a, &sigma);
        printf("orientation: found at %.1f s, dtheta %.2f dgamma %.2f dpsi %.2f deg (predicted "
               "sigma %.3f deg, fit %.3f); the calibration restarted from it %lu times\n",
               (double)f->orient.t_found_us * 1e-6, (double)a[0] * DEG_PER_RAD,
               (double)a[1] * DEG_PER_RAD, (double)a[2] * DEG_PER_RAD,
               (double)sigma * DEG_PER_RAD, (double)f->orient.fit,
               (unsigned long)f->count.reoriented);
    } else {
        printf("orientation: NOT found (the time base not settled, too little rotation, or rates "
               "that do not fit one: predicted "
               "sigma %.2f deg); nothing reads converged\n",
               (double)f->orient.sigma * DEG_PER_RAD);
    }
}

void print_transfer_counts(const ta_tx *f)
{
    const ta_tx_counters *c = &f->count;
    printf("transfer alignment: %lu IMU samples (%lu used), %lu INS1 records: %lu fused, %lu "
           "too old, %lu overflowed; %lu rejected, %lu gaps, %lu updates gated, %lu restarts\n",
           (unsigned long)c->imu, (unsigned long)c->imu_used, (unsigned long)c->master,
           (unsigned long)c->fused, (unsigned long)c->too_old, (unsigned long)c->overflow,
           (unsigned long)c->rejected, (unsigned long)c->gaps, (unsigned long)c->gated,
           (unsigned long)c->restarts);
}

/* The next INS1 record into m unless one is held. Returns 0, or 1 after a read error. */
static int next_record(tx_run *r, ta_timed_sample *m, int *have_m, int *eof1)
{
    if (!*have_m && !*eof1) {
        const int r1 = ta_csv_next(&r->r1, &m->t_us, &m->s);
        if (r1 < 0) {
            fprintf(stderr, "%s: %s\n", prog, r->r1.err);
            return 1;
        }
        *eof1 = r1 == 0;
        *have_m = r1 == 1;
    }
    return 0;
}

/* Merge the two files on their tags, the IMU's on the time base the filter found (its clock
 * 650 ms off INS1's: a receiver gets its sample tagged t when INS1's tagged t - 650 ms comes),
 * so that neither stream runs ahead of what the other's buffers hold. Returns 0 or an exit
 * status. */
static int feed(tx_run *r)
{
    ta_timed_sample m;
    int have_m = 0, eof1 = 0;
    for (;;) {
        ta_imu_sample u;
        const int rc = ta_imu_csv_next(&r->r2, &u);
        if (rc < 0) {
            fprintf(stderr, "%s: %s\n", prog, r->r2.err);
            return 1;
        }
        if (rc == 0) {
            break;
        }
        for (;;) {   /* the INS1 records at or before this sample */
            if (next_record(r, &m, &have_m, &eof1) != 0) {
                return 1;
            }
            if (!have_m || m.t_us > u.t_us - ta_tx_time_shift(&r->f)) {
                break;   /* the IMU's tag on the time base: as a receiver gets them */
            }
            (void)ta_tx_master(&r->f, m.t_us, &m.s);
            maybe_row(r);
            have_m = 0;
        }
        (void)ta_tx_imu(&r->f, &u);
        maybe_row(r);
    }
    /* after the IMU's last sample: the records its time (less the offset) still reaches, as a
     * receiver gets them (a late master's last records come after the IMU's last sample) */
    for (;;) {
        if (next_record(r, &m, &have_m, &eof1) != 0) {
            return 1;
        }
        if (!have_m || !r->f.have_imu ||
            m.t_us + (int64_t)((double)r->f.dt * 1e6) > r->f.t_imu_us) {
            break;
        }
        (void)ta_tx_master(&r->f, m.t_us, &m.s);
        maybe_row(r);
        have_m = 0;
    }
    return 0;
}

int run_transfer(const ta_settings *s, const char *ins1, const char *imu2, const char *out,
                 const char *state_out, const char *state_in, double rate, int quiet)
{
    static tx_run r;
    out_file est_out;
    int rc;
    memset(&r, 0, sizeof r);
    if (ta_tx_init(&r.f, &s->tx) != TA_OK) {
        fprintf(stderr, "%s: invalid transfer configuration: %s\n", prog,
                ta_tx_config_problem(&s->tx));
        return 2;
    }
    if (resume_state_transfer(&r.f, state_in) != 0) {
        return 1;
    }
    if (ta_csv_open(&r.r1, ins1) != 0) {
        fprintf(stderr, "%s: %s\n", prog, r.r1.err);
        return 1;
    }
    if (ta_imu_csv_open(&r.r2, imu2) != 0) {
        fprintf(stderr, "%s: %s\n", prog, r.r2.err);
        ta_csv_close(&r.r1);
        return 1;
    }
    if ((r.fo = open_estimate_with(&est_out, out, TRANSFER_COLUMNS)) == NULL) {
        ta_csv_close(&r.r1);
        ta_csv_close(&r.r2);
        return 1;
    }
    r.period_us = rate > 0 ? (int64_t)llround(1e6 / rate) : 0;
    rc = feed(&r);
    ta_csv_close(&r.r1);
    ta_csv_close(&r.r2);
    if (rc == 0 && r.f.count.fused == 0) {
        fprintf(stderr, "%s: no INS1 record was fused: %s\n", prog,
                r.f.count.master == 0 ? "INS1 has no record"
                : r.f.count.imu == 0 ? "the IMU file has no sample"
                : "the IMU samples do not reach past INS1's records (different time bases?)");
        rc = 1;
    }
    if (rc == 0 && r.have_out && r.period_us > 0 && r.next_out - r.period_us != r.f.t_fused_us) {
        write_tx_row(&r);   /* the final estimate always ends the file */
    }
    if (rc == 0 && !quiet) {
        print_transfer_counts(&r.f);
        print_transfer_estimate(&r.f, s);
    }
    if (rc == 0) {
        ta_estimate e;
        transfer_estimate(&r.f, &e);
        if (!(e.flags & TA_FLAG_HEALTHY)) {
            fprintf(stderr, "%s: the filter ended unhealthy (non-finite or negative variances): "
                    "the estimate is not to be used\n", prog);
            rc = 1;
        }
    }
    if (rc == 0) {
        rc = save_final_transfer(&r.f, state_out);
    }
    if (out_close(&est_out, rc == 0) != 0) {
        rc = 1;
    }
    return rc;
}
