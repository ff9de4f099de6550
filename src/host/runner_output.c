/* What the runner writes: output files under a temporary name, renamed when the run succeeds
 * and never over an input; the estimate CSV and its summary lines; the state file. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "persist.h"
#include "runner.h"

void write_fields(FILE *fp, const ta_estimate *e)
{
    const unsigned conv = e->flags & 7u;
    fprintf(fp, "%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%u,%u,%lu,%lu,", (double)e->t_us * 1e-6,
            (double)e->angle[0] * ARCSEC_PER_RAD, (double)e->angle[1] * ARCSEC_PER_RAD,
            (double)e->angle[2] * ARCSEC_PER_RAD, (double)e->sigma[0] * ARCSEC_PER_RAD,
            (double)e->sigma[1] * ARCSEC_PER_RAD, (double)e->sigma[2] * ARCSEC_PER_RAD, conv,
            (e->flags & TA_FLAG_HEALTHY) ? 1u : 0u, (unsigned long)e->count.gated,
            (unsigned long)e->count.rejected_input);
    fprintf(fp, "%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%.5f,%u,%u,%u",
            (double)e->time_offset * 1e3, (double)e->sigma_time_offset * 1e3,
            (double)e->lever[0], (double)e->lever[1], (double)e->lever[2],
            (double)e->sigma_lever[0], (double)e->sigma_lever[1], (double)e->sigma_lever[2],
            (e->flags & TA_FLAG_CONV_TIME) ? 1u : 0u, (e->flags & TA_FLAG_CONV_LEVER) ? 1u : 0u,
            (e->flags & TA_FLAG_TIME_UNALIGNED) ? 1u : 0u);
    fprintf(fp, ",%u,%.3f,%.3f,%.1f,%.1f,%.5f,%.3f", (e->flags & TA_FLAG_INCONSISTENT) ? 1u : 0u,
            (double)e->nis[0], (double)e->nis[1], 100.0 * (double)e->gated_frac[0],
            100.0 * (double)e->gated_frac[1], (double)e->noise[0],
            (double)e->noise[1] * ARCSEC_PER_RAD);
    fprintf(fp, ",%lu,%lu", (unsigned long)e->count.mount_changes, (unsigned long)e->count.ins_jumps);
}

void write_row(FILE *fp, const ta_estimate *e)
{
    write_fields(fp, e);
    fputc('\n', fp);
}

void write_guided_row(FILE *fp, const ta_estimate *e, const ta_guide *g)
{
    ta_guidance o;
    int i;
    write_fields(fp, e);
    (void)ta_guide_get(g, e->flags, &o);
    fprintf(fp, ",%s", ta_manoeuvre_name(o.next));
    for (i = 0; i < 3; ++i) {
        fprintf(fp, ",%.0f", (double)o.eta_s[i]);
    }
    fputc('\n', fp);
}

static const char *const QUANTITY[TA_GUIDE_QUANTITIES] = {
    "dtheta", "dgamma", "dpsi", "time_offset", "lever_x", "lever_y", "lever_z"};
static const char *const BIAS[TA_GUIDE_BIASES] = {"gyro_x", "gyro_y", "gyro_z",
                                                  "accel_x", "accel_y", "accel_z"};

int guide_trace_open(guide_trace *t, const char *path)
{
    int m, q;
    memset(t, 0, sizeof *t);
    if (path == NULL) {
        return 0;
    }
    if ((t->fp = out_open(&t->of, path)) == NULL) {
        fprintf(stderr, "%s: %s: cannot write: %s\n", prog, path, strerror(errno));
        return 1;
    }
    fprintf(t->fp, "t,next_manoeuvre");
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        fprintf(t->fp, ",best_%s", QUANTITY[q]);
    }
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        fprintf(t->fp, ",eta_%s_s", QUANTITY[q]);
    }
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        fprintf(t->fp, ",eta_asked_%s_s", QUANTITY[q]);
    }
    for (m = 1; m <= TA_GUIDE_MANOEUVRES; ++m) {
        for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
            fprintf(t->fp, ",gain_%s_%s", ta_manoeuvre_name((uint32_t)m), QUANTITY[q]);
        }
    }
    for (q = 0; q < TA_GUIDE_BIASES; ++q) {
        fprintf(t->fp, ",best_%s", BIAS[q]);
    }
    for (m = 1; m <= TA_GUIDE_MANOEUVRES; ++m) {
        for (q = 0; q < TA_GUIDE_BIASES; ++q) {
            fprintf(t->fp, ",gain_%s_%s", ta_manoeuvre_name((uint32_t)m), BIAS[q]);
        }
    }
    fputc('\n', t->fp);
    return 0;
}

void guide_trace_row(guide_trace *t, int64_t t_us, const ta_guide *g)
{
    ta_guidance o;
    int m, q;
    (void)ta_guide_get(g, 0, &o);
    if (t->fp == NULL || o.cycles == t->cycles) {
        return;
    }
    t->cycles = o.cycles;
    fprintf(t->fp, "%.6f,%s", (double)t_us * 1e-6, ta_manoeuvre_name(o.next));
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        fprintf(t->fp, ",%s", ta_manoeuvre_name(o.best[q]));
    }
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        fprintf(t->fp, ",%.0f", (double)o.eta_s[q]);
    }
    for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
        fprintf(t->fp, ",%.1f", (double)o.eta_asked_s[q]);
    }
    for (m = 0; m < TA_GUIDE_MANOEUVRES; ++m) {
        for (q = 0; q < TA_GUIDE_QUANTITIES; ++q) {
            fprintf(t->fp, ",%.4f", (double)o.gain[m][q]);
        }
    }
    for (q = 0; q < TA_GUIDE_BIASES; ++q) {
        fprintf(t->fp, ",%s", ta_manoeuvre_name(o.best_bias[q]));
    }
    for (m = 0; m < TA_GUIDE_MANOEUVRES; ++m) {
        for (q = 0; q < TA_GUIDE_BIASES; ++q) {
            fprintf(t->fp, ",%.4f", (double)o.bias_gain[m][q]);
        }
    }
    fputc('\n', t->fp);
}

int guide_trace_close(guide_trace *t, int ok)
{
    return t->fp == NULL ? 0 : out_close(&t->of, ok);
}

void print_guidance(const ta_guide *g, const ta_estimate *e)
{
    ta_guidance o;
    int q;
    (void)ta_guide_get(g, e->flags, &o);
    printf("guidance: next %s", ta_manoeuvre_name(o.next));
    for (q = 0; q < 3; ++q) {
        if (o.eta_s[q] == 0) {
            printf("; %s converged", QUANTITY[q]);
        } else {
            if (o.best[q] == TA_MAN_DRIVE) {
                printf("; %s: no manoeuvre helps more than driving on", QUANTITY[q]);
            } else {
                printf("; %s needs %s", QUANTITY[q], ta_manoeuvre_name(o.best[q]));
            }
            if (o.eta_s[q] < 0) {
                printf(" (never at the recent motion)");
            } else {
                printf(" (about %.0f s at the recent motion)", (double)o.eta_s[q]);
            }
        }
    }
    printf("\n");
}

int save_final(const ta_filter *f, const char *path)
{
    char err[512];
    if (path != NULL && ta_state_save(path, f, err, sizeof err) != 0) {
        fprintf(stderr, "%s: --state-out: %s\n", prog, err);
        return 1;
    }
    return 0;
}

/* --state-in: a saved calibration resumed as twinalignd resumes it (a new time line: the INS
 * error states, the mounting and the lever arm re-opened until the data confirm the mounting or
 * find it changed, change.c). The filter must run with the settings it was saved with. */
int resume_state(ta_filter *f, const char *path)
{
    char why[256];
    int got;
    if (path == NULL) {
        return 0;
    }
    got = ta_state_load(path, ta_filter_config(f), f, why, sizeof why);
    if (got <= 0) {
        fprintf(stderr, "%s: --state-in %s: %s\n", prog, path, got == 0 ? "no such file" : why);
        return 1;
    }
    (void)ta_rebase(f);
    (void)ta_retest_mounting(f);
    return 0;
}

int resume_state_transfer(ta_tx *f, const char *path)
{
    char why[256];
    int got;
    if (path == NULL) {
        return 0;
    }
    got = ta_tx_state_load(path, &f->cfg, f, why, sizeof why);
    if (got <= 0) {
        fprintf(stderr, "%s: --state-in %s: %s\n", prog, path, got == 0 ? "no such file" : why);
        return 1;
    }
    return 0;
}

int save_final_transfer(const ta_tx *f, const char *path)
{
    char err[512];
    if (path != NULL && ta_tx_state_save(path, f, err, sizeof err) != 0) {
        fprintf(stderr, "%s: --state-out: %s\n", prog, err);
        return 1;
    }
    return 0;
}

/* The run ends on an estimate that cannot be trusted (not finite: the filter was restarting):
 * said, and an error, rather than a file whose last row looks like a result. */
int final_unhealthy(const ta_estimate *est)
{
    if (est->flags & TA_FLAG_HEALTHY) {
        return 0;
    }
    fprintf(stderr, "%s: the final estimate is not healthy (the filter's state was not finite "
            "and restarts): no result, no state saved\n", prog);
    return 1;
}

FILE *out_open(out_file *o, const char *path)
{
    o->path = path;
    o->tmp[0] = '\0';
    if (strcmp(path, "-") == 0) {
        o->fp = stdout;
        return o->fp;
    }
    if (snprintf(o->tmp, sizeof o->tmp, "%s.tmp", path) >= (int)sizeof o->tmp) {
        errno = ENAMETOOLONG;
        o->fp = NULL;
        return NULL;
    }
    o->fp = fopen(o->tmp, "w");
    if (o->fp == NULL) {
        o->tmp[0] = '\0';
    }
    return o->fp;
}

/* Close; keep it (rename) when ok, else remove it. Returns 0, or 1 with a message. */
int out_close(out_file *o, int ok)
{
    int rc = 0;
    if (o->fp == NULL || o->fp == stdout) {
        return 0;
    }
    if (fclose(o->fp) != 0 && ok) {
        fprintf(stderr, "%s: %s: write failed: %s\n", prog, o->path, strerror(errno));
        rc = 1;
    }
    o->fp = NULL;
    if (ok && rc == 0 && rename(o->tmp, o->path) != 0) {
        fprintf(stderr, "%s: %s: cannot rename %s over it: %s\n", prog, o->path, o->tmp,
                strerror(errno));
        rc = 1;
    }
    if (!ok || rc != 0) {
        (void)remove(o->tmp);
    }
    return rc;
}

/* Nonzero (with a message) if output would overwrite one of the inputs. */
int same_file(const char *out, const char *what, const char *in, const char *in_what)
{
    struct stat a, b;
    if (out == NULL || in == NULL || strcmp(out, "-") == 0 || strcmp(in, "-") == 0 ||
        stat(out, &a) != 0 || stat(in, &b) != 0) {
        return 0;
    }
    if (a.st_dev == b.st_dev && a.st_ino == b.st_ino) {
        fprintf(stderr, "%s: %s %s is the %s file: it would be overwritten\n", prog, what, out,
                in_what);
        return 1;
    }
    return 0;
}

#define EST_HEADER "t,dtheta_arcsec,dgamma_arcsec,dpsi_arcsec,sigma_dtheta_arcsec," \
                   "sigma_dgamma_arcsec,sigma_dpsi_arcsec,converged,healthy,gated,rejected," \
                   "time_offset_ms,sigma_time_offset_ms,lever_x_m,lever_y_m,lever_z_m," \
                   "sigma_lever_x_m,sigma_lever_y_m,sigma_lever_z_m,conv_time,conv_lever," \
                   "time_unaligned,inconsistent,nis_vel,nis_att,gated_pct_vel,gated_pct_att," \
                   "noise_vel_mps,noise_att_arcsec,mount_changes,ins_jumps"

/* The estimate CSV: stdout for "-"; NULL with a message if it cannot be written. */
FILE *open_estimate_with(out_file *o, const char *out, const char *more_columns)
{
    FILE *fo = out_open(o, out);
    if (fo == NULL) {
        fprintf(stderr, "%s: %s: cannot write: %s\n", prog, out, strerror(errno));
        return NULL;
    }
    fprintf(fo, "%s%s\n", EST_HEADER, more_columns);
    return fo;
}

FILE *open_estimate(out_file *o, const char *out)
{
    return open_estimate_with(o, out, "");
}

/* The consistency monitor's line (and, when it holds, what it means): the last window's mean
 * NIS per group, the gated fraction over the run and in the last window. */
void print_consistency(const ta_estimate *e)
{
    const ta_real *nis = e->nis, *gated_frac = e->gated_frac;
    const uint32_t gated = e->count.gated, updates = e->count.updates, flags = e->flags;
    const uint32_t windows_out = e->count.inconsistent;
    printf("consistency: NIS velocity %.2f, attitude %.2f (about 1 when the data fit); %lu of %lu "
           "updates gated (%.1f %%; last window %.0f %%, %.0f %%); %lu windows out of band\n",
           (double)nis[0], (double)nis[1], (unsigned long)gated, (unsigned long)updates,
           updates > 0 ? 100.0 * gated / updates : 0.0, 100.0 * (double)gated_frac[0],
           100.0 * (double)gated_frac[1], (unsigned long)windows_out);
    printf("noise in use (learnt from the data, never below the configured): velocity %.4f m/s, "
           "attitude %.2f arcsec\n",
           (double)e->noise[0], (double)e->noise[1] * ARCSEC_PER_RAD);
    if (flags & TA_FLAG_CHANGE_PENDING) {
        printf("CHANGE PENDING: the data jumped; the mounting is being estimated anew until the "
               "data tell a moved mounting from a jump of an INS's solution (a turn settles "
               "it): no axis reads converged\n");
    } else if (flags & TA_FLAG_INCONSISTENT) {
        printf("INCONSISTENT: the innovations are larger than the estimate's sigmas allow (INS "
               "noise set too low, or a model that does not fit the data): no axis reads "
               "converged\n");
    } else if (flags & TA_FLAG_GATED) {
        printf("GATED: more than 10 %% of the last window's updates were rejected by the gate\n");
    }
}

/* The changes in service a filter found (change.c), most recent last. */
static void print_change_list(const ta_change *c, int n, const ta_estimate *e, const char *unit)
{
    int i;
    printf("changes: %lu of %s mounting found, %lu jumps of an INS's solution absorbed%s\n",
           (unsigned long)e->count.mount_changes, unit, (unsigned long)e->count.ins_jumps,
           (e->flags & TA_FLAG_MOUNT_CHANGED) ? "; MOUNT CHANGED, the new one not re-converged" : "");
    for (i = n - 1; i >= 0; --i) {
        printf("  at %.1f s (found at %.1f s): %.2f %.2f %.2f -> %.2f %.2f %.2f arcsec, lever arm "
               "%.3f %.3f %.3f -> %.3f %.3f %.3f m%s\n", (double)c[i].t_us * 1e-6,
               (double)c[i].t_found_us * 1e-6, (double)c[i].before[0] * ARCSEC_PER_RAD,
               (double)c[i].before[1] * ARCSEC_PER_RAD, (double)c[i].before[2] * ARCSEC_PER_RAD,
               (double)c[i].after[0] * ARCSEC_PER_RAD, (double)c[i].after[1] * ARCSEC_PER_RAD,
               (double)c[i].after[2] * ARCSEC_PER_RAD, (double)c[i].lever_before[0],
               (double)c[i].lever_before[1], (double)c[i].lever_before[2],
               (double)c[i].lever_after[0], (double)c[i].lever_after[1],
               (double)c[i].lever_after[2], c[i].reconverged ? "" : " (re-estimating)");
    }
}

void print_changes(const ta_filter *f, const ta_estimate *e)
{
    ta_change c[TA_CHANGES_KEPT];
    print_change_list(c, ta_get_changes(f, c, TA_CHANGES_KEPT), e, "INS2's");
}

void print_changes_transfer(const ta_tx *f, const ta_estimate *e)
{
    ta_change c[TA_CHANGES_KEPT];
    print_change_list(c, ta_tx_get_changes(f, c, TA_CHANGES_KEPT), e, "the slave's");
}

/* --show-state: what a state file holds (either filter's), its changes in service last. */
int show_state(const char *path)
{
    static ta_filter f;
    static ta_tx tx;
    static const char *axis[3] = {"dtheta", "dgamma", "dpsi"};
    char why[256];
    ta_estimate e;
    int i;
    const int kind = ta_state_read_any(path, &f, &tx, why, sizeof why);
    if (kind < 0) {
        fprintf(stderr, "%s: --show-state %s: %s\n", prog, path, why);
        return 1;
    }
    if (kind == 2) {
        (void)ta_tx_estimate(&tx, &e);
    } else {
        ta_get_estimate(&f, &e);
    }
    printf("%s: %s, %s, %zu bytes; last %s at %.6f s\n", path,
           kind == 2 ? "transfer-alignment calibration (ta_tx_save)" : "dual-INS state (ta_save)",
           sizeof(ta_real) == sizeof(float) ? "float" : "double",
           kind == 2 ? ta_tx_blob_size() : ta_blob_size(),
           kind == 2 ? "fusion" : "epoch", (double)e.t_us * 1e-6);
    for (i = 0; i < 3; ++i) {
        printf("%-7s %12.4f arcsec  sigma %8.4f  %s\n", axis[i],
               (double)e.angle[i] * ARCSEC_PER_RAD, (double)e.sigma[i] * ARCSEC_PER_RAD,
               (e.flags & (TA_FLAG_CONV_THETA << i)) ? "converged" : "not converged");
    }
    printf("time offset %9.4f ms  sigma %8.4f; lever arm %.4f %.4f %.4f m  sigma %.4f %.4f %.4f\n",
           (double)e.time_offset * 1e3, (double)e.sigma_time_offset * 1e3, (double)e.lever[0],
           (double)e.lever[1], (double)e.lever[2], (double)e.sigma_lever[0],
           (double)e.sigma_lever[1], (double)e.sigma_lever[2]);
    printf("%s%s%s%s%s; %lu updates (%lu gated), %lu windows out of band, %lu re-opened\n",
           (e.flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy",
           (e.flags & TA_FLAG_UNORIENTED) ? ", UNORIENTED" : "",
           (e.flags & TA_FLAG_CHANGE_PENDING) ? ", CHANGE PENDING" : "",
           (e.flags & TA_FLAG_MOUNT_CHANGED) ? ", MOUNT CHANGED" : "",
           (e.flags & TA_FLAG_INCONSISTENT) ? ", inconsistent" : "",
           (unsigned long)e.count.updates, (unsigned long)e.count.gated,
           (unsigned long)e.count.inconsistent, (unsigned long)e.count.resets);
    if (kind == 2) {
        static const char *const how[3] = {"not yet found (searched at the next start)",
                                           "found from the data", "nominal (tx.orientation)"};
        printf("orientation: %s; the calibration starts from C_b2^b1 = (%.6f, %.6f, %.6f, %.6f)"
               "\n", how[tx.orient.state >= 0 && tx.orient.state <= 2 ? tx.orient.state : 0],
               (double)tx.q_start[0], (double)tx.q_start[1], (double)tx.q_start[2],
               (double)tx.q_start[3]);
        print_changes_transfer(&tx, &e);
    } else {
        print_changes(&f, &e);
    }
    return 0;
}

/* The summary's last lines: model, health, consistency, the three angles. */
void print_estimate(const ta_settings *s, const ta_estimate *est)
{
    static const char *axis[3] = {"dtheta", "dgamma", "dpsi"};
    int i;
    printf("model %s, %s\n", s->filter.model == TA_MODEL_PAPER ? "paper" : "dcm",
           (est->flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy");
    print_consistency(est);
    for (i = 0; i < 3; ++i) {
        printf("%-7s %12.4f arcsec  sigma %8.4f  %s\n", axis[i],
               (double)est->angle[i] * ARCSEC_PER_RAD, (double)est->sigma[i] * ARCSEC_PER_RAD,
               (est->flags & (TA_FLAG_CONV_THETA << i)) ? "converged" : "not converged");
    }
    printf("time offset %9.4f ms  sigma %8.4f  %s\n", (double)est->time_offset * 1e3,
           (double)est->sigma_time_offset * 1e3,
           s->filter.time_offset_sigma_ms > 0
               ? ((est->flags & TA_FLAG_TIME_UNALIGNED) ? "NOT aligned: too little motion to find it"
                  : (est->flags & TA_FLAG_CONV_TIME) ? "converged" : "not converged")
               : "configured");
    printf("lever arm   %.4f %.4f %.4f m  sigma %.4f %.4f %.4f  %s\n", (double)est->lever[0],
           (double)est->lever[1], (double)est->lever[2], (double)est->sigma_lever[0],
           (double)est->sigma_lever[1], (double)est->sigma_lever[2],
           s->filter.lever_sigma_m > 0 ? ((est->flags & TA_FLAG_CONV_LEVER) ? "converged" : "not converged")
                                       : "configured");
}
