/*
 * twinalign: the offline runner. Two INS CSVs, or a CAN capture, in; the estimate CSV out.
 * CSV mode: the rows of both files go through the core's pairing (twinalign/pair.h), the code
 * the bus layer pairs CAN epochs with: INS2 used as is when the tags coincide (within 1 us),
 * interpolated between its neighbours otherwise, never across more than bus.pair_max_span_ms.
 * Capture mode (--log): every frame goes through the core's bus layer (twinalign/bus.h), the
 * code the daemon and an ECU run, with the capture's timestamps as receive times.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "candump.h"
#include "config_file.h"
#include "persist.h"
#include "ins_csv.h"
#include "runner.h"
#include "twinalign/pair.h"
#include "twinalign/twinalign.h"


const char *const prog = "twinalign";

static void usage(FILE *fp)
{
    fprintf(fp,
            "Usage: %s --ins1 A.csv --ins2 B.csv --out EST.csv [options]\n"
            "       %s --ins1 A.csv --imu2 IMU.csv --out EST.csv [options]   (transfer alignment)\n"
            "       %s --log CAPTURE.log [--out EST.csv] [--out-log OUT.log] [--lenient] [options]\n"
            "Estimate the misalignment of INS2 against INS1 from their output logs, or from a\n"
            "candump-format CAN capture of both (dbc/twinalign.dbc; what candump -l and python-can\n"
            "write, classic and FD lines).\n"
            "\n"
            "  --ins1 FILE        reference INS log (INS output CSV, docs/conventions.md)\n"
            "  --ins2 FILE        the other INS's log, same time base\n"
            "  --imu2 FILE        INS2 as a raw IMU (IMU CSV, conventions.md): transfer alignment,\n"
            "                     its strapdown run inside the filter (tx.* keys); the estimate\n"
            "                     CSV then adds the slave's biases (bg_*_dph, ba_*_mg, sigmas)\n"
            "  --out FILE         estimate CSV to write ('-' for stdout); with --log optional:\n"
            "                     a row at every estimate output (bus.out_rate_hz)\n"
            "  --log FILE         CAN capture in candump format ('-' for stdin)\n"
            "  --out-log FILE     with --log: write the frames twinalign transmits, candump format\n"
            "  --lenient          with --log: skip and count malformed lines instead of failing\n"
            "  --state-out FILE   save the final calibration state (twinalignd --state-file reads it;\n"
            "                     in transfer alignment the calibration of ta_tx_save)\n"
            "  --model dcm|paper  attitude measurement model (default dcm)\n"
            "  --config FILE      filter configuration, 'key = value' lines\n"
            "  --set KEY=VALUE    one configuration key (repeatable; after --config)\n"
            "  --rate HZ          estimate rows per second (default 10; 0 = every epoch); with\n"
            "                     --log it sets bus.out_rate_hz (0: a row per epoch, no frames)\n"
            "  --print-config     print the configuration in effect and exit\n"
            "  -q, --quiet        no summary\n"
            "  -h, --help         this text\n"
            "\n"
            "Estimate CSV columns: t,dtheta_arcsec,dgamma_arcsec,dpsi_arcsec,\n"
            "sigma_dtheta_arcsec,sigma_dgamma_arcsec,sigma_dpsi_arcsec,converged,healthy,gated,rejected,\n"
            "time_offset_ms,sigma_time_offset_ms,lever_x_m,lever_y_m,lever_z_m,sigma_lever_x_m,\n"
            "sigma_lever_y_m,sigma_lever_z_m,conv_time,conv_lever,time_unaligned\n"
            "(converged: bit 0 dtheta, 1 dgamma, 2 dpsi; a sigma of 0: held at its configured value). Outputs are written under NAME.tmp and\n"
            "renamed when the run succeeds: a failed run leaves none. Exit status: 0 ok; 1 input\n"
            "error, or no epoch paired or accepted; 2 usage or configuration error.\n"
            "INS1 epochs that INS2 does not bracket within bus.pair_max_span_ms are skipped and\n"
            "counted.\n"
            "Configuration keys: --print-config lists them (bus.* for the CAN side, tx.* for\n"
            "transfer alignment).\n",
            prog, prog, prog);
}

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
}

static void write_row(FILE *fp, const ta_estimate *e)
{
    write_fields(fp, e);
    fputc('\n', fp);
}

/* ---- capture mode -------------------------------------------------------------------- */

/* Lines of a file read in large blocks (fgets costs as much as parsing a candump line). */
typedef struct {
    FILE *fp;
    char buf[1 << 16];
    size_t pos, end;
    int eof;
} line_reader;

/* The next line, NUL-terminated, without its newline; NULL at the end. *too_long: the line
 * did not fit in the buffer (it is skipped). */
static char *next_line(line_reader *r, int *too_long)
{
    *too_long = 0;
    for (;;) {
        char *start = r->buf + r->pos;
        char *nl = r->pos < r->end ? memchr(start, '\n', r->end - r->pos) : NULL;
        if (nl != NULL) {
            *nl = '\0';
            r->pos = (size_t)(nl - r->buf) + 1;
            return start;
        }
        if (r->eof) {
            if (r->pos < r->end) { /* last line without a newline */
                r->buf[r->end] = '\0';
                r->pos = r->end;
                return start;
            }
            return NULL;
        }
        if (r->pos == 0 && r->end == sizeof r->buf - 1) { /* no newline in a full buffer */
            *too_long = 1;
            r->pos = r->end = 0;
            continue;
        }
        memmove(r->buf, start, r->end - r->pos);
        r->end -= r->pos;
        r->pos = 0;
        {
            const size_t n = fread(r->buf + r->end, 1, sizeof r->buf - 1 - r->end, r->fp);
            r->end += n;
            if (n == 0) {
                r->eof = 1;
            }
        }
    }
}

typedef struct {
    FILE *fo;       /* estimate CSV, or NULL */
    int every;      /* a row per filter step (--rate 0) */
    unsigned long steps, step_errors, gaps;
    const ta_tx *tx; /* transfer alignment (bus.ins2_profile = imu): its rows */
    uint32_t fused_seen;
} log_rows;

static void on_step(void *user, const ta_filter *f, const ta_epoch *e, ta_status st)
{
    log_rows *r = (log_rows *)user;
    (void)e;
    ++r->steps;
    r->step_errors += st < 0;
    r->gaps += st == TA_GAP;
    if (r->every && r->fo != NULL && st >= 0) {
        ta_estimate est;
        ta_get_estimate(f, &est);
        write_row(r->fo, &est);
    }
}

/* Frames out: into the output capture, and a CSV row per TA_Estimate. */
static int handle_out(const ta_bus *b, const ta_can_frame *out, int n, int64_t t_us,
                      const char *iface, FILE *flog, log_rows *rows)
{
    int i;
    for (i = 0; i < n; ++i) {
        if (flog != NULL) {
            char line[200];
            if (ta_candump_format(line, sizeof line, t_us, iface, &out[i]) < 0 ||
                fputs(line, flog) == EOF) {
                return -1;
            }
        }
        if (out[i].id == b->cfg.out_base && rows->fo != NULL && !rows->every) {
            ta_estimate est;
            if (rows->tx != NULL) {
                write_transfer_row(rows->fo, rows->tx);
                continue;
            }
            ta_get_estimate(&b->filter, &est);
            write_row(rows->fo, &est);
        }
    }
    return 0;
}

static int save_final(const ta_filter *f, const char *path)
{
    char err[512];
    if (path != NULL && ta_state_save(path, f, err, sizeof err) != 0) {
        fprintf(stderr, "%s: --state-out: %s\n", prog, err);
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
static int final_unhealthy(const ta_estimate *est)
{
    if (est->flags & TA_FLAG_HEALTHY) {
        return 0;
    }
    fprintf(stderr, "%s: the final estimate is not healthy (the filter's state was not finite "
            "and restarts): no result, no state saved\n", prog);
    return 1;
}

/* What the command line asked for. */
typedef struct {
    const char *in1, *in2, *imu2, *out, *model, *config, *log, *out_log, *state_out;
    const char *sets[64];
    int nsets, lenient, quiet, print_config, rate_set;
    double rate; /* estimate rows per second, CSV mode */
} options;

static FILE *out_open(out_file *o, const char *path)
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
static int same_file(const char *out, const char *what, const char *in, const char *in_what)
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
                   "time_unaligned"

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

static FILE *open_estimate(out_file *o, const char *out)
{
    return open_estimate_with(o, out, "");
}

/* The summary's last lines: model, health, the three angles. */
static void print_estimate(const ta_settings *s, const ta_estimate *est)
{
    static const char *axis[3] = {"dtheta", "dgamma", "dpsi"};
    int i;
    printf("model %s, %s\n", s->filter.model == TA_MODEL_PAPER ? "paper" : "dcm",
           (est->flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy");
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

/* ---- capture mode -------------------------------------------------------------------- */

typedef struct {
    ta_bus bus;
    ta_tx tx;          /* transfer alignment: the bus's filter for an IMU INS2 */
    line_reader rd;
    out_file est, olog;
    FILE *fi, *flog;
    log_rows rows;
    char iface[32];
    unsigned long lineno, skipped, frames;
    int64_t t_last;
} log_run;

/* Every line of the capture through the bus layer. Returns 0, or an exit status. */
static int feed_capture(log_run *r, const options *o)
{
    ta_can_frame out_frames[TA_BUS_MAX_OUT];
    char err[128];
    for (;;) {
        ta_can_frame f;
        int64_t t;
        int rc, n, too_long;
        char *line = next_line(&r->rd, &too_long);
        if (line == NULL) {
            break;
        }
        ++r->lineno;
        if (too_long) {
            rc = -1;
            snprintf(err, sizeof err, "line longer than %d characters", (int)sizeof r->rd.buf - 2);
        } else {
            rc = ta_candump_parse(line, &t, r->iface, sizeof r->iface, &f, err, sizeof err);
        }
        if (rc < 0) {
            if (!o->lenient) {
                fprintf(stderr, "%s: %s:%lu: %s (--lenient skips such lines)\n", prog, o->log,
                        r->lineno, err);
                return 1;
            }
            ++r->skipped;
            continue;
        }
        if (rc == 0) {
            continue;
        }
        ++r->frames;
        r->t_last = t;
        n = ta_bus_on_frame(&r->bus, &f, t, out_frames);
        if (r->rows.tx != NULL && r->rows.every && r->rows.fo != NULL &&
            r->tx.count.fused != r->rows.fused_seen) {   /* --rate 0: a row per fused record */
            r->rows.fused_seen = r->tx.count.fused;
            write_transfer_row(r->rows.fo, &r->tx);
        }
        if (handle_out(&r->bus, out_frames, n, t, r->iface, r->flog, &r->rows) != 0) {
            fprintf(stderr, "%s: %s: write failed: %s\n", prog, o->out_log, strerror(errno));
            return 1;
        }
    }
    if (ferror(r->fi)) {
        fprintf(stderr, "%s: %s: read failed: %s\n", prog, o->log, strerror(errno));
        return 1;
    }
    return 0;
}

static void print_log_summary(const log_run *r, const ta_settings *s, const ta_estimate *est)
{
    const ta_bus_counters *c = &r->bus.count;
    printf("frames: %lu (%lu malformed lines skipped), %lu foreign, %lu wrong layout, "
           "%lu out of range, %lu duplicates\n",
           r->frames, r->skipped, (unsigned long)c->foreign, (unsigned long)c->wrong_layout,
           (unsigned long)c->out_of_range, (unsigned long)c->duplicates);
    printf("epochs: %lu INS1, %lu INS2 (%lu incomplete, %lu invalid, %lu late, %lu without "
           "position, %lu without clock or status); %lu paired (%lu interpolated), %lu unpaired\n",
           (unsigned long)c->epochs[0], (unsigned long)c->epochs[1],
           (unsigned long)c->incomplete, (unsigned long)c->invalid, (unsigned long)c->late,
           (unsigned long)c->no_position, (unsigned long)c->no_clock, (unsigned long)c->paired,
           (unsigned long)c->interpolated, (unsigned long)c->unpaired);
    printf("filter: %lu steps, %lu rejected, %lu gaps, %lu updates gated; %lu frames out\n",
           r->rows.steps, r->rows.step_errors, r->rows.gaps, (unsigned long)est->count.gated,
           (unsigned long)c->outputs);
    print_estimate(s, est);
}

static int epochs_missing(const ta_bus *b)
{
    return b->count.epochs[0] == 0 || b->count.epochs[1] == 0;
}

/* The end of a capture run: the estimate, why nothing was estimated, the state. */
static int finish_log(log_run *r, const ta_settings *s, const options *o)
{
    ta_estimate est;
    if (r->rows.tx != NULL) {
        transfer_estimate(&r->tx, &est);
        if (!o->quiet) {
            const ta_bus_counters *c = &r->bus.count;
            printf("frames: %lu (%lu malformed lines skipped), %lu foreign, %lu wrong layout; "
                   "%lu INS1 epochs, %lu IMU samples (%lu incomplete, %lu without clock)\n",
                   r->frames, r->skipped, (unsigned long)c->foreign,
                   (unsigned long)c->wrong_layout, (unsigned long)c->epochs[0],
                   (unsigned long)c->epochs[1], (unsigned long)c->incomplete,
                   (unsigned long)c->no_clock);
            print_transfer_counts(&r->tx);
            print_transfer_estimate(&r->tx, s);
        }
        if (r->tx.count.fused == 0) {
            fprintf(stderr, "%s: %s: no INS1 record was fused: %s\n", prog, o->log,
                    epochs_missing(&r->bus) ? "no complete INS1 epoch or IMU sample (IDs: "
                    "bus.ins1_base, bus.ins2_base + 8 and + 9, bus.extended)"
                    : "the IMU's time tags do not reach past INS1's (different time bases?)");
            return 1;
        }
        return final_unhealthy(&est) ? 1 : save_final_transfer(&r->tx, o->state_out);
    }
    ta_get_estimate(&r->bus.filter, &est);
    if (!o->quiet) {
        print_log_summary(r, s, &est);
    }
    if (r->bus.count.paired == 0) {
        fprintf(stderr, "%s: %s: no paired epoch: %s\n", prog, o->log,
                r->bus.count.epochs[0] == 0 || r->bus.count.epochs[1] == 0
                    ? "no complete epoch of INS1 or INS2 (IDs: bus.ins1_base, bus.ins2_base, "
                      "bus.extended)"
                    : "the INSs' time tags never meet (different time bases?)");
        return 1;
    }
    if (est.count.used == 0) {
        fprintf(stderr, "%s: %s: no epoch accepted: all %lu paired epochs were rejected "
                "(out of range, not finite or out of time order)\n", prog, o->log,
                (unsigned long)r->bus.count.paired);
        return 1;
    }
    if (final_unhealthy(&est)) {
        return 1;
    }
    return save_final(&r->bus.filter, o->state_out);
}

static int run_log(const ta_settings *s, const options *o)
{
    static log_run r;
    int rc;
    memset(&r, 0, sizeof r);
    snprintf(r.iface, sizeof r.iface, "twinalign");
    r.fi = strcmp(o->log, "-") == 0 ? stdin : fopen(o->log, "r");
    if (r.fi == NULL) {
        fprintf(stderr, "%s: %s: cannot open: %s\n", prog, o->log, strerror(errno));
        return 1;
    }
    if (ta_bus_init(&r.bus, &s->bus, &s->filter) != TA_OK) {
        fprintf(stderr, "%s: invalid configuration\n", prog);
        return 2;
    }
    (void)ta_bus_attach_profiles(&r.bus);
    if (s->bus.profile[1] == TA_PROFILE_IMU) {
        if (ta_bus_attach_transfer(&r.bus, &r.tx, &s->tx) != TA_OK) {
            fprintf(stderr, "%s: invalid transfer configuration\n", prog);
            return 2;
        }
        r.rows.tx = &r.tx;
    }
    r.rows.every = s->bus.out_period_us == 0;
    ta_bus_set_hook(&r.bus, on_step, &r.rows);
    if (o->out != NULL &&
        (r.rows.fo = open_estimate_with(&r.est, o->out, r.rows.tx != NULL ? TRANSFER_COLUMNS : ""))
            == NULL) {
        return 1;
    }
    if (o->out_log != NULL && (r.flog = out_open(&r.olog, o->out_log)) == NULL) {
        fprintf(stderr, "%s: %s: cannot write: %s\n", prog, o->out_log, strerror(errno));
        out_close(&r.est, 0);
        return 1;
    }
    r.rd.fp = r.fi;
    rc = feed_capture(&r, o);
    /* the final estimate goes out too: the receive clock moves on by two output periods (the
     * estimate is held on the bus 1.5 periods after the last group), and at least by an epoch
     * timeout, so that a vendor unit's last group (closed by the next one's opener, which
     * never comes) is stepped as a live receiver's timer would */
    if (rc == 0 && (r.rows.tx != NULL ? r.tx.count.fused > 0 : ta_initialised(&r.bus.filter))) {
        ta_can_frame out_frames[TA_BUS_MAX_OUT];
        const int64_t hold = 2 * (int64_t)s->bus.out_period_us,
                      expire = (int64_t)s->bus.epoch_timeout_us + 1;
        const int64_t t_end = r.t_last + (hold > expire ? hold : expire);
        const int n = ta_bus_poll(&r.bus, t_end, out_frames);
        if (handle_out(&r.bus, out_frames, n, t_end, r.iface, r.flog, &r.rows) != 0) {
            fprintf(stderr, "%s: %s: write failed: %s\n", prog, o->out_log, strerror(errno));
            rc = 1;
        }
    }
    if (r.fi != stdin) {
        fclose(r.fi);
    }
    if (rc == 0) {
        rc = finish_log(&r, s, o);
    }
    /* outputs are kept only for a run that succeeded */
    if (out_close(&r.olog, rc == 0) != 0 || out_close(&r.est, rc == 0) != 0) {
        rc = 1;
    }
    return rc;
}

/* ---- CSV mode ------------------------------------------------------------------------ */

typedef struct {
    ta_filter f;
    ta_pair pair;
    ta_csv_reader r1, r2;
    int eof2, have2;
    int64_t last2_t;       /* time tag of the newest INS2 row pushed */
    FILE *fo;
    int64_t period_us, next_out;
    int have_out;
    unsigned long n1, rejected, gaps;
} csv_run;

/* Push INS2 rows into the pairing until one is at or after t (or INS2 ends). */
static int feed_ins2(csv_run *r, int64_t t)
{
    while (!r->eof2 && (!r->have2 || r->last2_t < t)) {
        ta_timed_sample e;
        const int rc = ta_csv_next(&r->r2, &e.t_us, &e.s);
        if (rc < 0) {
            fprintf(stderr, "%s: %s\n", prog, r->r2.err);
            return -1;
        }
        if (rc == 0) {
            r->eof2 = 1;
            break;
        }
        (void)ta_pair_push(&r->pair, 1, &e);
        r->have2 = 1;
        r->last2_t = e.t_us;
    }
    return 0;
}

/* Step the filter with every paired epoch; a row every period (the first one too). */
static void step_pairs(csv_run *r)
{
    ta_epoch e;
    while (ta_pair_next(&r->pair, &e) > 0) {
        ta_status st;
        e.has_specific_force = 0;
        st = ta_step(&r->f, &e);
        if (st < 0) {
            ++r->rejected;
            continue;
        }
        r->gaps += st == TA_GAP;
        if (!r->have_out || r->period_us == 0 || e.t_us >= r->next_out) {
            ta_estimate est;
            ta_get_estimate(&r->f, &est);
            write_row(r->fo, &est);
            r->next_out = (r->have_out ? r->next_out : e.t_us) + r->period_us;
            if (r->period_us > 0 && r->next_out <= e.t_us) { /* after a gap: the next due time */
                r->next_out += ((e.t_us - r->next_out) / r->period_us + 1) * r->period_us;
            }
            r->have_out = 1;
        }
    }
}

static void print_csv_summary(const csv_run *r, const ta_settings *s, const ta_estimate *est)
{
    const ta_pair_counters *c = ta_pair_counts(&r->pair);
    printf("epochs: %lu INS1, %lu paired (%lu exact, %lu interpolated), %lu unpaired, "
           "%lu rejected, %lu gaps, %lu updates gated\n",
           r->n1, (unsigned long)c->paired, (unsigned long)(c->paired - c->interpolated),
           (unsigned long)c->interpolated, (unsigned long)c->unpaired, r->rejected, r->gaps,
           (unsigned long)est->count.gated);
    print_estimate(s, est);
}

/* Every INS1 row, with INS2 fed ahead of it, through the pairing and the filter. Returns 0, or
 * an exit status. */
static int feed_csv(csv_run *r)
{
    for (;;) {
        ta_timed_sample e1;
        const int rc = ta_csv_next(&r->r1, &e1.t_us, &e1.s);
        if (rc < 0) {
            fprintf(stderr, "%s: %s\n", prog, r->r1.err);
            return 1;
        }
        if (rc == 0) {
            break;
        }
        ++r->n1;
        if (feed_ins2(r, e1.t_us + ta_pair_shift(&r->pair)) != 0) { /* INS2 data of t */
            return 1;
        }
        (void)ta_pair_push(&r->pair, 0, &e1);
        step_pairs(r);
    }
    ta_pair_flush(&r->pair);
    return 0;
}

static int run_csv(const ta_settings *s, const options *o)
{
    static csv_run r;
    out_file est_out;
    ta_estimate est;
    int rc;
    memset(&r, 0, sizeof r);
    if (ta_init(&r.f, &s->filter) != TA_OK ||
        ta_pair_init(&r.pair, s->bus.pair_max_span_us) != TA_OK ||
        ta_pair_time_config(&r.pair, &s->filter) != TA_OK) {
        fprintf(stderr, "%s: invalid configuration\n", prog);
        return 2;
    }
    if (ta_csv_open(&r.r1, o->in1) != 0) {
        fprintf(stderr, "%s: %s\n", prog, r.r1.err);
        return 1;
    }
    if (ta_csv_open(&r.r2, o->in2) != 0) {
        fprintf(stderr, "%s: %s\n", prog, r.r2.err);
        ta_csv_close(&r.r1);
        return 1;
    }
    if ((r.fo = open_estimate(&est_out, o->out)) == NULL) {
        return 1;
    }
    r.period_us = o->rate > 0 ? (int64_t)llround(1e6 / o->rate) : 0;
    rc = feed_csv(&r);
    ta_csv_close(&r.r1);
    ta_csv_close(&r.r2);
    ta_get_estimate(&r.f, &est);
    if (rc == 0 && r.have_out && est.t_us != 0 && r.period_us > 0 &&
        r.next_out - r.period_us != est.t_us) {
        write_row(r.fo, &est);   /* the final estimate always ends the file */
    }
    if (rc == 0 && ta_pair_counts(&r.pair)->paired == 0) {
        fprintf(stderr, "%s: no INS1 epoch has an INS2 epoch at or around its time: "
                "different time bases?\n", prog);
        rc = 1;
    }
    if (rc == 0 && !o->quiet) {
        print_csv_summary(&r, s, &est);
    }
    if (rc == 0 && est.count.used == 0) {
        fprintf(stderr, "%s: no epoch accepted: all %lu paired epochs were rejected (out of "
                "range, not finite or out of time order)\n", prog,
                (unsigned long)ta_pair_counts(&r.pair)->paired);
        rc = 1;
    }
    if (rc == 0 && final_unhealthy(&est)) {
        rc = 1;
    }
    if (rc == 0) {
        rc = save_final(&r.f, o->state_out);
    }
    if (out_close(&est_out, rc == 0) != 0) {
        rc = 1;
    }
    return rc;
}

/* ---- set-up ---------------------------------------------------------------------------- */

/* Returns -1 to go on, or the exit status. */
static int parse_cli(int argc, char **argv, options *o)
{
    static const struct option opts[] = {
        {"ins1", required_argument, 0, '1'}, {"ins2", required_argument, 0, '2'},
        {"imu2", required_argument, 0, 'I'},
        {"out", required_argument, 0, 'o'},  {"model", required_argument, 0, 'm'},
        {"config", required_argument, 0, 'c'}, {"set", required_argument, 0, 's'},
        {"rate", required_argument, 0, 'r'}, {"print-config", no_argument, 0, 'p'},
        {"log", required_argument, 0, 'l'},  {"out-log", required_argument, 0, 'L'},
        {"lenient", no_argument, 0, 'n'},  {"state-out", required_argument, 0, 'S'},
        {"quiet", no_argument, 0, 'q'},      {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    int c;
    memset(o, 0, sizeof *o);
    o->rate = 10.0;
    while ((c = getopt_long(argc, argv, "qh", opts, NULL)) != -1) {
        switch (c) {
        case '1': o->in1 = optarg; break;
        case '2': o->in2 = optarg; break;
        case 'I': o->imu2 = optarg; break;
        case 'o': o->out = optarg; break;
        case 'm': o->model = optarg; break;
        case 'c': o->config = optarg; break;
        case 's':
            if (o->nsets == 64) {
                fprintf(stderr, "%s: too many --set options\n", prog);
                return 2;
            }
            o->sets[o->nsets++] = optarg;
            break;
        case 'r': {
            char *end;
            o->rate = strtod(optarg, &end);
            if (end == optarg || *end != '\0' || !(o->rate == 0 || (o->rate >= 1e-3 && o->rate <= 1e6))) {
                fprintf(stderr, "%s: --rate: expected 0 or a number in [0.001, 1e6], got '%s'\n",
                        prog, optarg);
                return 2;
            }
            o->rate_set = 1;
            break;
        }
        case 'p': o->print_config = 1; break;
        case 'l': o->log = optarg; break;
        case 'L': o->out_log = optarg; break;
        case 'n': o->lenient = 1; break;
        case 'S': o->state_out = optarg; break;
        case 'q': o->quiet = 1; break;
        case 'h': usage(stdout); return 0;
        default: usage(stderr); return 2;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "%s: unexpected argument '%s' (see --help)\n", prog, argv[optind]);
        return 2;
    }
    return -1;
}

/* Defaults, then --config, --set, --model and --rate, then the whole is checked. Returns -1
 * to go on, or the exit status. */
static int load_settings(const options *o, ta_settings *s)
{
    char err[512];
    int i;
    ta_settings_default(s);
    if (o->config != NULL && ta_settings_load(s, o->config, NULL, NULL, err, sizeof err) != 0) {
        fprintf(stderr, "%s: %s\n", prog, err);
        return 1;
    }
    for (i = 0; i < o->nsets; ++i) {
        char key[128];
        const char *eq = strchr(o->sets[i], '=');
        if (eq == NULL || (size_t)(eq - o->sets[i]) >= sizeof key) {
            fprintf(stderr, "%s: --set: expected KEY=VALUE, got '%s'\n", prog, o->sets[i]);
            return 2;
        }
        memcpy(key, o->sets[i], (size_t)(eq - o->sets[i]));
        key[eq - o->sets[i]] = '\0';
        if (ta_settings_set(s, key, eq + 1, err, sizeof err) != 0) {
            fprintf(stderr, "%s: --set: %s\n", prog, err);
            return 2;
        }
    }
    if (o->model != NULL && ta_settings_set(s, "model", o->model, err, sizeof err) != 0) {
        fprintf(stderr, "%s: --%s\n", prog, err);
        return 2;
    }
    if (o->rate_set && o->log != NULL) {
        char v[32];
        snprintf(v, sizeof v, "%.17g", o->rate);
        if (ta_settings_set(s, "bus.out_rate_hz", v, err, sizeof err) != 0) {
            fprintf(stderr, "%s: --rate: %s\n", prog, err);
            return 2;
        }
    }
    if (ta_settings_check(s, err, sizeof err) != 0) {
        fprintf(stderr, "%s: configuration: %s\n", prog, err);
        return 2;
    }
    return -1;
}

int main(int argc, char **argv)
{
    options o;
    ta_settings settings;
    int rc = parse_cli(argc, argv, &o);
    if (rc >= 0) {
        return rc;
    }
    if ((rc = load_settings(&o, &settings)) >= 0) {
        return rc;
    }
    if (o.print_config) {
        ta_settings_print(&settings, stdout);
        return 0;
    }
    if (same_file(o.out, "--out", o.in1, "--ins1") || same_file(o.out, "--out", o.in2, "--ins2") ||
        same_file(o.out, "--out", o.log, "--log") || same_file(o.out_log, "--out-log", o.log, "--log") ||
        same_file(o.out_log, "--out-log", o.out, "--out") ||
        same_file(o.state_out, "--state-out", o.in1, "--ins1") ||
        same_file(o.state_out, "--state-out", o.in2, "--ins2") ||
        same_file(o.state_out, "--state-out", o.log, "--log")) {
        return 2;
    }
    if (o.imu2 != NULL) {
        if (o.in2 != NULL || o.log != NULL || o.out_log != NULL || o.lenient) {
            fprintf(stderr, "%s: --imu2 goes with --ins1, --out and --state-out only (no --ins2, "
                    "--log, --out-log, --lenient)\n", prog);
            return 2;
        }
        if (o.in1 == NULL || o.out == NULL) {
            fprintf(stderr, "%s: --imu2 needs --ins1 and --out (see --help)\n", prog);
            return 2;
        }
        if (same_file(o.out, "--out", o.imu2, "--imu2") ||
            same_file(o.state_out, "--state-out", o.imu2, "--imu2")) {
            return 2;
        }
        return run_transfer(&settings, o.in1, o.imu2, o.out, o.state_out, o.rate, o.quiet);
    }
    if (o.log != NULL) {
        if (o.in1 != NULL || o.in2 != NULL) {
            fprintf(stderr, "%s: --log reads both INSs from the capture: no --ins1/--ins2\n", prog);
            return 2;
        }
        return run_log(&settings, &o);
    }
    if (o.out_log != NULL || o.lenient) {
        fprintf(stderr, "%s: --out-log and --lenient go with --log\n", prog);
        return 2;
    }
    if (o.in1 == NULL || o.in2 == NULL || o.out == NULL) {
        fprintf(stderr, "%s: --ins1, --ins2 and --out are required (see --help)\n", prog);
        return 2;
    }
    return run_csv(&settings, &o);
}
