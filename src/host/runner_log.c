/*
 * The runner's capture mode (--log): every frame of a candump capture goes through the core's
 * bus layer (twinalign/bus.h), the code the daemon and an ECU run, with the capture's
 * timestamps as receive times; the output frames to --out-log, the filter's steps to rows.
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "candump.h"
#include "runner.h"
#include "twinalign/bus.h"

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
    const ta_guide *guide; /* the dual-INS filter's guide: its columns */
    guide_trace trace;
    uint32_t fused_seen;
} log_rows;

static void on_step(void *user, const ta_filter *f, const ta_epoch *e, ta_status st)
{
    log_rows *r = (log_rows *)user;
    ++r->steps;
    if (r->guide != NULL && st >= 0) {
        guide_trace_row(&r->trace, e->t_us, r->guide);
    }
    r->step_errors += st < 0;
    r->gaps += st == TA_GAP;
    if (r->every && r->fo != NULL && st >= 0) {
        ta_estimate est;
        ta_get_estimate(f, &est);
        write_guided_row(r->fo, &est, r->guide);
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
            write_guided_row(rows->fo, &est, rows->guide);
        }
    }
    return 0;
}

typedef struct {
    ta_bus bus;
    ta_tx tx;          /* transfer alignment: the bus's filter for an IMU INS2 */
    ta_guide guide;    /* otherwise the guide */
    line_reader rd;
    out_file est, olog;
    FILE *fi, *flog;
    log_rows rows;
    char iface[32];
    unsigned long lineno, skipped, frames;
    int64_t t_last;
} log_run;

/* Every line of the capture through the bus layer. Returns 0, or an exit status. */
static int feed_capture(log_run *r, const runner_opts *o)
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
    if (r->rows.tx == NULL) {
        print_changes(&r->bus.filter, est);
        print_guidance(&r->guide, est);
    }
}

static int epochs_missing(const ta_bus *b)
{
    return b->count.epochs[0] == 0 || b->count.epochs[1] == 0;
}

/* The end of a capture run: the estimate, why nothing was estimated, the state. */
static int finish_log(log_run *r, const ta_settings *s, const runner_opts *o)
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

int run_log(const ta_settings *s, const runner_opts *o)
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
    } else {
        if (ta_bus_attach_guide(&r.bus, &r.guide, &s->guide) != TA_OK) {
            fprintf(stderr, "%s: invalid guide configuration\n", prog);
            return 2;
        }
        r.rows.guide = &r.guide;
    }
    if (r.rows.tx != NULL ? resume_state_transfer(&r.tx, o->state_in) != 0
                          : resume_state(&r.bus.filter, o->state_in) != 0) {
        return 1;
    }
    if (o->state_in != NULL) {
        ta_bus_report(&r.bus, TA_BUS_HOST_RESUMED, 0);
    }
    r.rows.every = s->bus.out_period_us == 0;
    ta_bus_set_hook(&r.bus, on_step, &r.rows);
    if (o->out != NULL &&
        (r.rows.fo = open_estimate_with(&r.est, o->out,
                                        r.rows.tx != NULL ? TRANSFER_COLUMNS : GUIDE_COLUMNS))
            == NULL) {
        return 1;
    }
    if (o->out_log != NULL && (r.flog = out_open(&r.olog, o->out_log)) == NULL) {
        fprintf(stderr, "%s: %s: cannot write: %s\n", prog, o->out_log, strerror(errno));
        out_close(&r.est, 0);
        return 1;
    }
    if (r.rows.tx != NULL && o->guidance != NULL) {
        fprintf(stderr, "%s: --guidance: transfer alignment (bus.ins2_profile = imu) has no "
                "guide\n", prog);
        out_close(&r.est, 0);
        out_close(&r.olog, 0);
        return 2;
    }
    if (guide_trace_open(&r.rows.trace, o->guidance) != 0) {
        out_close(&r.est, 0);
        out_close(&r.olog, 0);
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
    if (out_close(&r.olog, rc == 0) != 0 || out_close(&r.est, rc == 0) != 0 ||
        guide_trace_close(&r.rows.trace, rc == 0) != 0) {
        rc = 1;
    }
    return rc;
}
