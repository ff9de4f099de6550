/*
 * twinalign: the offline runner. Two INS CSVs in, the estimate CSV out.
 * INS2 is paired to each INS1 epoch by time tag: used as is when the tags coincide (within
 * 1 us), interpolated between its neighbours otherwise (ta_sample_interpolate).
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config_file.h"
#include "ins_csv.h"
#include "twinalign/twinalign.h"

#define ARCSEC_PER_RAD 206264.80624709636

static const char *prog = "twinalign";

static void usage(FILE *fp)
{
    fprintf(fp,
            "Usage: %s --ins1 A.csv --ins2 B.csv --out EST.csv [options]\n"
            "Estimate the misalignment of INS2 against INS1 from their output logs.\n"
            "\n"
            "  --ins1 FILE        reference INS log (INS output CSV, docs/conventions.md)\n"
            "  --ins2 FILE        the other INS's log, same time base\n"
            "  --out FILE         estimate CSV to write ('-' for stdout)\n"
            "  --model dcm|paper  attitude measurement model (default dcm)\n"
            "  --config FILE      filter configuration, 'key = value' lines\n"
            "  --set KEY=VALUE    one configuration key (repeatable; after --config)\n"
            "  --rate HZ          estimate rows per second (default 10; 0 = every epoch)\n"
            "  --print-config     print the configuration in effect and exit\n"
            "  -q, --quiet        no summary\n"
            "  -h, --help         this text\n"
            "\n"
            "Estimate CSV columns: t,dtheta_arcsec,dgamma_arcsec,dpsi_arcsec,\n"
            "sigma_dtheta_arcsec,sigma_dgamma_arcsec,sigma_dpsi_arcsec,converged,healthy,gated,rejected\n"
            "(converged: bit 0 dtheta, 1 dgamma, 2 dpsi). Exit status: 0 ok, 1 input error, 2 usage.\n"
            "INS1 epochs that INS2 does not bracket within max_gap_s are skipped and counted.\n",
            prog);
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

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"ins1", required_argument, 0, '1'}, {"ins2", required_argument, 0, '2'},
        {"out", required_argument, 0, 'o'},  {"model", required_argument, 0, 'm'},
        {"config", required_argument, 0, 'c'}, {"set", required_argument, 0, 's'},
        {"rate", required_argument, 0, 'r'}, {"print-config", no_argument, 0, 'p'},
        {"quiet", no_argument, 0, 'q'},      {"help", no_argument, 0, 'h'},
        {0, 0, 0, 0}};
    const char *in1 = NULL, *in2 = NULL, *out = NULL, *model = NULL, *config = NULL;
    const char *sets[64];
    int nsets = 0, quiet = 0, print_config = 0, c, i;
    double rate = 10.0;
    char err[512];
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
            break;
        }
        case 'p': print_config = 1; break;
        case 'q': quiet = 1; break;
        case 'h': usage(stdout); return 0;
        default: usage(stderr); return 2;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "%s: unexpected argument '%s' (see --help)\n", prog, argv[optind]);
        return 2;
    }
    ta_config_default(&cfg);
    if (config != NULL && ta_config_load(&cfg, config, err, sizeof err) != 0) {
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
        if (ta_config_set(&cfg, key, eq + 1, err, sizeof err) != 0) {
            fprintf(stderr, "%s: --set: %s\n", prog, err);
            return 2;
        }
    }
    if (model != NULL && ta_config_set(&cfg, "model", model, err, sizeof err) != 0) {
        fprintf(stderr, "%s: --%s\n", prog, err);
        return 2;
    }
    if (print_config) {
        ta_config_print(&cfg, stdout);
        return 0;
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
    return 0;
}
