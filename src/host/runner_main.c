/*
 * twinalign: the offline runner. Two INS CSVs (runner_csv.c), a CAN capture (runner_log.c), or
 * an INS1 CSV and an IMU CSV (runner_transfer.c) in; the estimate CSV out (runner_output.c).
 * This file: the command line and the settings, and the mode they choose.
 */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "config_file.h"
#include "runner.h"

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
            "  --state-in FILE    resume a saved calibration first, as twinalignd does (the same\n"
            "                     settings; the mounting re-tested against the data: a changed\n"
            "                     one is found, counted in mount_changes, and estimated anew)\n"
            "  --show-state FILE  print what a state file holds (either filter's: estimate,\n"
            "                     counters, the changes of the mounting it found) and exit\n"
            "  --guidance FILE    a CSV row per guidance cycle: the manoeuvre asked, each\n"
            "                     quantity's best one, the predicted times to converge, and the\n"
            "                     share of the missing information each manoeuvre would bring\n"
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
            "sigma_lever_y_m,sigma_lever_z_m,conv_time,conv_lever,time_unaligned,inconsistent,\n"
            "nis_vel,nis_att,gated_pct_vel,gated_pct_att,noise_vel_mps,noise_att_arcsec,\n"
            "mount_changes,ins_jumps (dual INS, also: next_manoeuvre,eta_dtheta_s,eta_dgamma_s,\n"
            "eta_dpsi_s: what the data need next, seconds to converge at the recent motion)\n"
            "(converged: bit 0 dtheta, 1 dgamma, 2 dpsi; a sigma of 0: held at its configured value). Outputs are written under NAME.tmp and\n"
            "renamed when the run succeeds: a failed run leaves none. Exit status: 0 ok; 1 input\n"
            "error, or no epoch paired or accepted; 2 usage or configuration error.\n"
            "INS1 epochs that INS2 does not bracket within bus.pair_max_span_ms are skipped and\n"
            "counted.\n"
            "Configuration keys: --print-config lists them (bus.* for the CAN side, tx.* for\n"
            "transfer alignment).\n",
            prog, prog, prog);
}

/* Returns -1 to go on, or the exit status. */
static int parse_cli(int argc, char **argv, runner_opts *o)
{
    static const struct option opts[] = {
        {"ins1", required_argument, 0, '1'}, {"ins2", required_argument, 0, '2'},
        {"imu2", required_argument, 0, 'I'},
        {"out", required_argument, 0, 'o'},  {"model", required_argument, 0, 'm'},
        {"config", required_argument, 0, 'c'}, {"set", required_argument, 0, 's'},
        {"rate", required_argument, 0, 'r'}, {"print-config", no_argument, 0, 'p'},
        {"log", required_argument, 0, 'l'},  {"out-log", required_argument, 0, 'L'},
        {"lenient", no_argument, 0, 'n'},  {"state-out", required_argument, 0, 'S'},
        {"state-in", required_argument, 0, 'R'},
        {"show-state", required_argument, 0, 'W'},
        {"guidance", required_argument, 0, 'G'},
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
        case 'R': o->state_in = optarg; break;
        case 'W': o->show_state = optarg; break;
        case 'G': o->guidance = optarg; break;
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
static int load_settings(const runner_opts *o, ta_settings *s)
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
    runner_opts o;
    ta_settings settings;
    int rc = parse_cli(argc, argv, &o);
    if (rc >= 0) {
        return rc;
    }
    if (o.show_state != NULL) {
        if (o.in1 != NULL || o.in2 != NULL || o.imu2 != NULL || o.log != NULL) {
            fprintf(stderr, "%s: --show-state FILE goes alone (it runs nothing)\n", prog);
            return 2;
        }
        return show_state(o.show_state);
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
    if (o.state_in != NULL && o.in1 == NULL && o.log == NULL) {
        fprintf(stderr, "%s: --state-in resumes a run: give its inputs (--ins1 and --ins2 or "
                "--imu2, or --log)\n", prog);
        return 2;
    }
    if (o.imu2 != NULL) {
        if (o.in2 != NULL || o.log != NULL || o.out_log != NULL || o.lenient) {
            fprintf(stderr, "%s: --imu2 goes with --ins1, --out, --state-out and --state-in only (no --ins2, "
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
        if (o.guidance != NULL) {
            fprintf(stderr, "%s: --guidance: transfer alignment (--imu2) has no guide\n", prog);
            return 2;
        }
        return run_transfer(&settings, o.in1, o.imu2, o.out, o.state_out, o.state_in, o.rate, o.quiet);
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
