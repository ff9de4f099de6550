/*
 * twinalign: the offline runner. Two INS CSVs, or a CAN capture, in; the estimate CSV out.
 * CSV mode: INS2 is paired to each INS1 epoch by time tag: used as is when the tags coincide
 * (within 1 us), interpolated between its neighbours otherwise (ta_sample_interpolate).
 * Capture mode (--log): every frame goes through the core's bus layer (twinalign/bus.h), the
 * code the daemon and an ECU run, with the capture's timestamps as receive times.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "candump.h"
#include "config_file.h"
#include "persist.h"
#include "ins_csv.h"
#include "twinalign/twinalign.h"

#define ARCSEC_PER_RAD 206264.80624709636

static const char *prog = "twinalign";

static void usage(FILE *fp)
{
    fprintf(fp,
            "Usage: %s --ins1 A.csv --ins2 B.csv --out EST.csv [options]\n"
            "       %s --log CAPTURE.log [--out EST.csv] [--out-log OUT.log] [--lenient] [options]\n"
            "Estimate the misalignment of INS2 against INS1 from their output logs, or from a\n"
            "candump-format CAN capture of both (dbc/twinalign.dbc; what candump -l and python-can\n"
            "write, classic and FD lines).\n"
            "\n"
            "  --ins1 FILE        reference INS log (INS output CSV, docs/conventions.md)\n"
            "  --ins2 FILE        the other INS's log, same time base\n"
            "  --out FILE         estimate CSV to write ('-' for stdout); with --log optional:\n"
            "                     a row at every estimate output (bus.out_rate_hz)\n"
            "  --log FILE         CAN capture in candump format ('-' for stdin)\n"
            "  --out-log FILE     with --log: write the frames twinalign transmits, candump format\n"
            "  --lenient          with --log: skip and count malformed lines instead of failing\n"
            "  --state-out FILE   save the final calibration state (twinalignd --state-file reads it)\n"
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
            "sigma_dtheta_arcsec,sigma_dgamma_arcsec,sigma_dpsi_arcsec,converged,healthy,gated,rejected\n"
            "(converged: bit 0 dtheta, 1 dgamma, 2 dpsi). Exit status: 0 ok, 1 input error, 2 usage.\n"
            "INS1 epochs that INS2 does not bracket within max_gap_s are skipped and counted.\n"
            "Configuration keys: --print-config lists them (bus.* for the CAN side).\n",
            prog, prog);
}

typedef struct {
    ta_csv_reader rd;
    int64_t t[2];
    ta_ins_sample s[2];
    int n;        /* rows held: 0, 1 or 2 (s[0] older) */
    int eof;
} ins2_window;

/* Advance the INS2 window until it brackets t (or INS2 ends). Returns -1 on a read error. */
static int window_advance(ins2_window *w, int64_t t)
{
    while (!w->eof && (w->n < 2 || w->t[1] < t)) {
        int64_t tn;
        ta_ins_sample sn;
        const int rc = ta_csv_next(&w->rd, &tn, &sn);
        if (rc < 0) {
            return -1;
        }
        if (rc == 0) {
            w->eof = 1;
            break;
        }
        if (w->n == 2) {
            w->t[0] = w->t[1];
            w->s[0] = w->s[1];
            w->n = 1;
        }
        w->t[w->n] = tn;
        w->s[w->n] = sn;
        w->n++;
    }
    return 0;
}

/* INS2 at time t: 1 exact, 2 interpolated, 0 not available. */
static int window_sample(const ins2_window *w, int64_t t, int64_t max_span_us, ta_ins_sample *out)
{
    int i;
    for (i = 0; i < w->n; ++i) {
        if (llabs(w->t[i] - t) <= 1) {
            *out = w->s[i];
            return 1;
        }
    }
    if (w->n == 2 && w->t[0] < t && t < w->t[1] && w->t[1] - w->t[0] <= max_span_us) {
        const ta_real a = (ta_real)((double)(t - w->t[0]) / (double)(w->t[1] - w->t[0]));
        return ta_sample_interpolate(&w->s[0], &w->s[1], a, out) == TA_OK ? 2 : 0;
    }
    return 0;
}

static void write_row(FILE *fp, const ta_estimate *e)
{
    const unsigned conv = e->flags & 7u;
    fprintf(fp, "%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%u,%u,%lu,%lu\n", (double)e->t_us * 1e-6,
            (double)e->angle[0] * ARCSEC_PER_RAD, (double)e->angle[1] * ARCSEC_PER_RAD,
            (double)e->angle[2] * ARCSEC_PER_RAD, (double)e->sigma[0] * ARCSEC_PER_RAD,
            (double)e->sigma[1] * ARCSEC_PER_RAD, (double)e->sigma[2] * ARCSEC_PER_RAD, conv,
            (e->flags & TA_FLAG_HEALTHY) ? 1u : 0u, (unsigned long)e->count.gated,
            (unsigned long)e->count.rejected_input);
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

static int run_log(const ta_settings *s, const char *in, const char *out, const char *out_log,
                   int lenient, int quiet, const char *state_out)
{
    static ta_bus bus;
    static const char *axis[3] = {"dtheta", "dgamma", "dpsi"};
    FILE *fi = strcmp(in, "-") == 0 ? stdin : fopen(in, "r");
    FILE *flog = NULL;
    static line_reader rd;
    char iface[32] = "twinalign", err[128];
    unsigned long lineno = 0, skipped = 0, frames = 0;
    int64_t t_last = 0;
    ta_can_frame out_frames[TA_BUS_MAX_OUT];
    log_rows rows;
    ta_estimate est;
    int i;
    memset(&rows, 0, sizeof rows);
    if (fi == NULL) {
        fprintf(stderr, "%s: %s: cannot open: %s\n", prog, in, strerror(errno));
        return 1;
    }
    if (ta_bus_init(&bus, &s->bus, &s->filter) != TA_OK) {
        fprintf(stderr, "%s: invalid configuration\n", prog);
        return 2;
    }
    rows.every = s->bus.out_period_us == 0;
    ta_bus_set_hook(&bus, on_step, &rows);
    if (out != NULL) {
        rows.fo = strcmp(out, "-") == 0 ? stdout : fopen(out, "w");
        if (rows.fo == NULL) {
            fprintf(stderr, "%s: %s: cannot write: %s\n", prog, out, strerror(errno));
            return 1;
        }
        fprintf(rows.fo, "t,dtheta_arcsec,dgamma_arcsec,dpsi_arcsec,sigma_dtheta_arcsec,"
                         "sigma_dgamma_arcsec,sigma_dpsi_arcsec,converged,healthy,gated,rejected\n");
    }
    if (out_log != NULL && (flog = fopen(out_log, "w")) == NULL) {
        fprintf(stderr, "%s: %s: cannot write: %s\n", prog, out_log, strerror(errno));
        return 1;
    }
    rd.fp = fi;
    rd.pos = rd.end = 0;
    rd.eof = 0;
    for (;;) {
        ta_can_frame f;
        int64_t t;
        int rc, n, too_long;
        char *line = next_line(&rd, &too_long);
        if (line == NULL) {
            break;
        }
        ++lineno;
        if (too_long) {
            rc = -1;
            snprintf(err, sizeof err, "line longer than %d characters", (int)sizeof rd.buf - 2);
        } else {
            rc = ta_candump_parse(line, &t, iface, sizeof iface, &f, err, sizeof err);
        }
        if (rc < 0) {
            if (!lenient) {
                fprintf(stderr, "%s: %s:%lu: %s (--lenient skips such lines)\n", prog, in, lineno,
                        err);
                return 1;
            }
            ++skipped;
            continue;
        }
        if (rc == 0) {
            continue;
        }
        ++frames;
        t_last = t;
        n = ta_bus_on_frame(&bus, &f, t, out_frames);
        if (handle_out(&bus, out_frames, n, t, iface, flog, &rows) != 0) {
            fprintf(stderr, "%s: %s: write failed: %s\n", prog, out_log, strerror(errno));
            return 1;
        }
    }
    if (ferror(fi)) {
        fprintf(stderr, "%s: %s: read failed: %s\n", prog, in, strerror(errno));
        return 1;
    }
    /* the final estimate goes out too: the receive clock moves on by one output period */
    if (s->bus.out_period_us > 0 && bus.filter.initialised) {
        const int64_t t_end = t_last + (int64_t)s->bus.out_period_us;
        const int n = ta_bus_poll(&bus, t_end, out_frames);
        if (handle_out(&bus, out_frames, n, t_end, iface, flog, &rows) != 0) {
            fprintf(stderr, "%s: %s: write failed: %s\n", prog, out_log, strerror(errno));
            return 1;
        }
    }
    if (fi != stdin) {
        fclose(fi);
    }
    if (flog != NULL && fclose(flog) != 0) {
        fprintf(stderr, "%s: %s: write failed: %s\n", prog, out_log, strerror(errno));
        return 1;
    }
    if (rows.fo != NULL && rows.fo != stdout && fclose(rows.fo) != 0) {
        fprintf(stderr, "%s: %s: write failed: %s\n", prog, out, strerror(errno));
        return 1;
    }
    ta_get_estimate(&bus.filter, &est);
    if (!quiet) {
        const ta_bus_counters *c = &bus.count;
        printf("frames: %lu (%lu malformed lines skipped), %lu foreign, %lu wrong layout, "
               "%lu out of range, %lu duplicates\n",
               frames, skipped, (unsigned long)c->foreign, (unsigned long)c->wrong_layout,
               (unsigned long)c->out_of_range, (unsigned long)c->duplicates);
        printf("epochs: %lu INS1, %lu INS2 (%lu incomplete, %lu invalid, %lu late, %lu without "
               "position); %lu paired (%lu interpolated), %lu unpaired\n",
               (unsigned long)c->epochs[0], (unsigned long)c->epochs[1],
               (unsigned long)c->incomplete, (unsigned long)c->invalid, (unsigned long)c->late,
               (unsigned long)c->no_position, (unsigned long)c->paired,
               (unsigned long)c->interpolated, (unsigned long)c->unpaired);
        printf("filter: %lu steps, %lu rejected, %lu gaps, %lu updates gated; %lu frames out\n",
               rows.steps, rows.step_errors, rows.gaps, (unsigned long)est.count.gated,
               (unsigned long)c->outputs);
        printf("model %s, %s\n", s->filter.model == TA_MODEL_PAPER ? "paper" : "dcm",
               (est.flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy");
        for (i = 0; i < 3; ++i) {
            printf("%-7s %12.4f arcsec  sigma %8.4f  %s\n", axis[i],
                   (double)est.angle[i] * ARCSEC_PER_RAD, (double)est.sigma[i] * ARCSEC_PER_RAD,
                   (est.flags & (TA_FLAG_CONV_THETA << i)) ? "converged" : "not converged");
        }
    }
    if (bus.count.paired == 0) {
        fprintf(stderr, "%s: %s: no paired epoch: %s\n", prog, in,
                bus.count.epochs[0] == 0 || bus.count.epochs[1] == 0
                    ? "no complete epoch of INS1 or INS2 (IDs: bus.ins1_base, bus.ins2_base, "
                      "bus.extended)"
                    : "the INSs' time tags never meet (different time bases?)");
        return 1;
    }
    return save_final(&bus.filter, state_out);
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"ins1", required_argument, 0, '1'}, {"ins2", required_argument, 0, '2'},
        {"out", required_argument, 0, 'o'},  {"model", required_argument, 0, 'm'},
        {"config", required_argument, 0, 'c'}, {"set", required_argument, 0, 's'},
        {"rate", required_argument, 0, 'r'}, {"print-config", no_argument, 0, 'p'},
        {"log", required_argument, 0, 'l'},  {"out-log", required_argument, 0, 'L'},
        {"lenient", no_argument, 0, 'n'},  {"state-out", required_argument, 0, 'S'},
        {"quiet", no_argument, 0, 'q'},      {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    const char *in1 = NULL, *in2 = NULL, *out = NULL, *model = NULL, *config = NULL;
    const char *log = NULL, *out_log = NULL, *state_out = NULL;
    int lenient = 0, rate_set = 0;
    const char *sets[64];
    int nsets = 0, quiet = 0, print_config = 0, c, i;
    double rate = 10.0;
    char err[512];
    ta_settings settings;
    ta_config cfg;
    static ta_filter f;
    ta_csv_reader r1;
    ins2_window w;
    FILE *fo;
    unsigned long n1 = 0, exact = 0, interp = 0, unpaired = 0, rejected = 0, gaps = 0;
    int64_t next_out = 0, period_us;
    int have_out = 0;
    ta_estimate est;

    while ((c = getopt_long(argc, argv, "qh", opts, NULL)) != -1) {
        switch (c) {
        case '1': in1 = optarg; break;
        case '2': in2 = optarg; break;
        case 'o': out = optarg; break;
        case 'm': model = optarg; break;
        case 'c': config = optarg; break;
        case 's':
            if (nsets == 64) {
                fprintf(stderr, "%s: too many --set options\n", prog);
                return 2;
            }
            sets[nsets++] = optarg;
            break;
        case 'r': {
            char *end;
            rate = strtod(optarg, &end);
            if (end == optarg || *end != '\0' || !(rate >= 0) || rate > 1e6) {
                fprintf(stderr, "%s: --rate: expected a number >= 0, got '%s'\n", prog, optarg);
                return 2;
            }
            rate_set = 1;
            break;
        }
        case 'p': print_config = 1; break;
        case 'l': log = optarg; break;
        case 'L': out_log = optarg; break;
        case 'n': lenient = 1; break;
        case 'S': state_out = optarg; break;
        case 'q': quiet = 1; break;
        case 'h': usage(stdout); return 0;
        default: usage(stderr); return 2;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "%s: unexpected argument '%s' (see --help)\n", prog, argv[optind]);
        return 2;
    }
    ta_settings_default(&settings);
    if (config != NULL && ta_settings_load(&settings, config, NULL, NULL, err, sizeof err) != 0) {
        fprintf(stderr, "%s: %s\n", prog, err);
        return 1;
    }
    for (i = 0; i < nsets; ++i) {
        char key[128];
        const char *eq = strchr(sets[i], '=');
        if (eq == NULL || (size_t)(eq - sets[i]) >= sizeof key) {
            fprintf(stderr, "%s: --set: expected KEY=VALUE, got '%s'\n", prog, sets[i]);
            return 2;
        }
        memcpy(key, sets[i], (size_t)(eq - sets[i]));
        key[eq - sets[i]] = '\0';
        if (ta_settings_set(&settings, key, eq + 1, err, sizeof err) != 0) {
            fprintf(stderr, "%s: --set: %s\n", prog, err);
            return 2;
        }
    }
    if (model != NULL && ta_settings_set(&settings, "model", model, err, sizeof err) != 0) {
        fprintf(stderr, "%s: --%s\n", prog, err);
        return 2;
    }
    if (rate_set && log != NULL) {
        char v[32];
        snprintf(v, sizeof v, "%.17g", rate);
        if (ta_settings_set(&settings, "bus.out_rate_hz", v, err, sizeof err) != 0) {
            fprintf(stderr, "%s: --rate: %s\n", prog, err);
            return 2;
        }
    }
    if (print_config) {
        ta_settings_print(&settings, stdout);
        return 0;
    }
    cfg = settings.filter;
    if (log != NULL) {
        if (in1 != NULL || in2 != NULL) {
            fprintf(stderr, "%s: --log reads both INSs from the capture: no --ins1/--ins2\n", prog);
            return 2;
        }
        return run_log(&settings, log, out, out_log, lenient, quiet, state_out);
    }
    if (out_log != NULL || lenient) {
        fprintf(stderr, "%s: --out-log and --lenient go with --log\n", prog);
        return 2;
    }
    if (in1 == NULL || in2 == NULL || out == NULL) {
        fprintf(stderr, "%s: --ins1, --ins2 and --out are required (see --help)\n", prog);
        return 2;
    }
    if (ta_init(&f, &cfg) != TA_OK) {
        fprintf(stderr, "%s: invalid configuration\n", prog);
        return 2;
    }
    if (ta_csv_open(&r1, in1) != 0) {
        fprintf(stderr, "%s: %s\n", prog, r1.err);
        return 1;
    }
    memset(&w, 0, sizeof w);
    if (ta_csv_open(&w.rd, in2) != 0) {
        fprintf(stderr, "%s: %s\n", prog, w.rd.err);
        return 1;
    }
    fo = strcmp(out, "-") == 0 ? stdout : fopen(out, "w");
    if (fo == NULL) {
        fprintf(stderr, "%s: %s: cannot write: %s\n", prog, out, strerror(errno));
        return 1;
    }
    fprintf(fo, "t,dtheta_arcsec,dgamma_arcsec,dpsi_arcsec,sigma_dtheta_arcsec,"
                "sigma_dgamma_arcsec,sigma_dpsi_arcsec,converged,healthy,gated,rejected\n");
    period_us = rate > 0 ? (int64_t)llround(1e6 / rate) : 0;
    for (;;) {
        ta_epoch e;
        int rc = ta_csv_next(&r1, &e.t_us, &e.ins1), got;
        ta_status st;
        if (rc < 0) {
            fprintf(stderr, "%s: %s\n", prog, r1.err);
            return 1;
        }
        if (rc == 0) {
            break;
        }
        ++n1;
        if (window_advance(&w, e.t_us) != 0) {
            fprintf(stderr, "%s: %s\n", prog, w.rd.err);
            return 1;
        }
        got = window_sample(&w, e.t_us, (int64_t)llround((double)cfg.max_gap_s * 1e6), &e.ins2);
        if (got == 0) {
            ++unpaired;
            continue;
        }
        exact += got == 1;
        interp += got == 2;
        e.has_specific_force = 0;
        st = ta_step(&f, &e);
        if (st < 0) {
            ++rejected;
            continue;
        }
        gaps += st == TA_GAP;
        if (!have_out || period_us == 0 || e.t_us >= next_out) {
            ta_get_estimate(&f, &est);
            write_row(fo, &est);
            next_out = (have_out ? next_out : e.t_us) + period_us;
            while (period_us > 0 && next_out <= e.t_us) {
                next_out += period_us;
            }
            have_out = 1;
        }
    }
    ta_get_estimate(&f, &est);
    if (have_out && est.t_us != 0 && period_us > 0 && next_out - period_us != est.t_us) {
        write_row(fo, &est);   /* the final estimate always ends the file */
    }
    if (fo != stdout && fclose(fo) != 0) {
        fprintf(stderr, "%s: %s: write failed: %s\n", prog, out, strerror(errno));
        return 1;
    }
    ta_csv_close(&r1);
    ta_csv_close(&w.rd);
    if (n1 - unpaired == 0) {
        fprintf(stderr, "%s: no INS1 epoch has an INS2 epoch at or around its time: "
                "different time bases?\n", prog);
        return 1;
    }
    if (!quiet) {
        static const char *axis[3] = {"dtheta", "dgamma", "dpsi"};
        printf("epochs: %lu INS1, %lu paired (%lu exact, %lu interpolated), %lu unpaired, "
               "%lu rejected, %lu gaps, %lu updates gated\n",
               n1, exact + interp, exact, interp, unpaired, rejected, gaps,
               (unsigned long)est.count.gated);
        printf("model %s, %s\n", cfg.model == TA_MODEL_PAPER ? "paper" : "dcm",
               (est.flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy");
        for (i = 0; i < 3; ++i) {
            printf("%-7s %12.4f arcsec  sigma %8.4f  %s\n", axis[i],
                   (double)est.angle[i] * ARCSEC_PER_RAD, (double)est.sigma[i] * ARCSEC_PER_RAD,
                   (est.flags & (TA_FLAG_CONV_THETA << i)) ? "converged" : "not converged");
        }
    }
    return save_final(&f, state_out);
}
