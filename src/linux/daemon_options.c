/* twinalignd's options and configuration: its own keys, the command line, --print-config. */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "daemon.h"
#include "log.h"

static void opts_default(daemon_opts *o)
{
    memset(o, 0, sizeof *o);
    snprintf(o->state_file, sizeof o->state_file, "%s/twinalignd.state",
             getenv("STATE_DIRECTORY") != NULL ? getenv("STATE_DIRECTORY") : "/var/lib/twinalign");
    o->save_every_s = 10;
    o->rt_priority = 50;
    o->tick_hz = 200;
    o->log_every_s = 60;
    o->reconnect_max_s = 2;
}

static int num(const char *key, const char *v, double lo, double hi, double *out, char *err,
               size_t errlen)
{
    char *end;
    const double x = strtod(v, &end);
    if (end == v || *end != '\0' || !(x >= lo && x <= hi)) {
        snprintf(err, errlen, "%s: expected a number in [%g, %g], got '%s'", key, lo, hi, v);
        return -1;
    }
    *out = x;
    return 0;
}

/* ta_settings_extra: 0 taken, 1 not a daemon key, -1 bad value */
static int daemon_key(void *user, const char *key, const char *v, char *err, size_t errlen)
{
    daemon_opts *o = (daemon_opts *)user;
    double x;
    if (strcmp(key, "iface") == 0) {
        if (strlen(v) >= sizeof o->iface) { /* '' leaves it unset, as --print-config shows it */
            snprintf(err, errlen, "iface: expected an interface name, got '%s'", v);
            return -1;
        }
        strcpy(o->iface, v);
    } else if (strcmp(key, "state_file") == 0) {
        if (strlen(v) >= sizeof o->state_file) {
            snprintf(err, errlen, "state_file: path too long");
            return -1;
        }
        strcpy(o->state_file, v);
    } else if (strcmp(key, "save_every_s") == 0) {
        return num(key, v, 0.1, 86400, &o->save_every_s, err, errlen);
    } else if (strcmp(key, "realtime") == 0) {
        if (num(key, v, 0, 1, &x, err, errlen) != 0 || (x != 0 && x != 1)) {
            snprintf(err, errlen, "realtime: expected 0 or 1, got '%s'", v);
            return -1;
        }
        o->realtime = (int)x;
    } else if (strcmp(key, "rt_priority") == 0) {
        if (num(key, v, 1, 99, &x, err, errlen) != 0) {
            return -1;
        }
        o->rt_priority = (int)x;
    } else if (strcmp(key, "tick_hz") == 0) {
        return num(key, v, 1, 10000, &o->tick_hz, err, errlen);
    } else if (strcmp(key, "log_every_s") == 0) {
        return num(key, v, 0, 86400, &o->log_every_s, err, errlen);
    } else if (strcmp(key, "reconnect_max_s") == 0) {
        return num(key, v, 0.01, 60, &o->reconnect_max_s, err, errlen);
    } else {
        return 1;
    }
    return 0;
}

static void usage(FILE *fp)
{
    fprintf(fp,
            "Usage: %s [options] -i <CAN interface>\n"
            "Calibrate the misalignment of INS2 against INS1 from their frames on SocketCAN\n"
            "(dbc/twinalign.dbc) and broadcast the estimate, its sigma and a status.\n"
            "\n"
            "Options:\n"
            "  -i, --iface <if>        CAN interface, e.g. can0 or vcan0          (key iface)\n"
            "  -c, --config <file>     configuration file of 'key = value' lines\n"
            "      --state-file <file> calibration state, saved and resumed ('' = none)\n"
            "                          (default $STATE_DIRECTORY or /var/lib/twinalign, /twinalignd.state)\n"
            "      --save-every-s <s>  save the state every <s> seconds (default 10)\n"
            "      --reset             do not resume a saved state: calibrate from scratch\n"
            "      --realtime          SCHED_FIFO at --rt-priority (default 50) and mlockall\n"
            "      --tick-hz <hz>      the loop's deadline rate (default 200)\n"
            "      --log-every-s <s>   a status line every <s> seconds (default 60; 0 = never)\n"
            "      --<key> <value>     any other configuration key, e.g. --bus.out_rate_hz 20,\n"
            "                          --ins2.gyro_bias_dph 0.05 (--print-config lists them all)\n"
            "      --print-config      print every key with its value, as a config file, and exit\n"
            "  -v, --verbose           debug messages     -q, --quiet   warnings and errors only\n"
            "  -h, --help              this text\n"
            "\n"
            "Examples:\n"
            "  %s -i can0\n"
            "  %s -i vcan0 --state-file /tmp/ta.state --bus.ins2_base 0x120\n"
            "\n"
            "Signals: SIGTERM and SIGINT save the state and stop; SIGHUP saves it now.\n"
            "Logs go to stderr (journald priorities when run by systemd).\n"
            "Exit status: 0 stopped by a signal, 1 runtime error, 2 usage or configuration error.\n",
            daemon_prog, daemon_prog, daemon_prog);
}

/* argv: "--key value" / "--key=value" for every key; a few flags of our own. */
static int parse_args(int argc, char **argv, int *reset, int *print_config)
{
    const char *config = NULL;
    char err[512];
    int i, pass;
    /* pass 0 finds the config file (it comes first, flags override it), pass 1 the rest */
    for (pass = 0; pass < 2; ++pass) {
        if (pass == 1 && config != NULL &&
            ta_settings_load(&D.s, config, daemon_key, &D.o, err, sizeof err) != 0) {
            fprintf(stderr, "%s: %s\n", daemon_prog, err);
            return 2;
        }
        for (i = 1; i < argc; ++i) {
            const char *a = argv[i], *val = NULL;
            char key[128];
            size_t k;
            int rc;
            if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
                if (pass == 0) {
                    usage(stdout);
                    exit(0);
                }
                continue;
            }
            if (strcmp(a, "-c") == 0 || strcmp(a, "--config") == 0 || strncmp(a, "--config=", 9) == 0) {
                const char *v = strncmp(a, "--config=", 9) == 0 ? a + 9
                                : i + 1 < argc ? argv[++i] : NULL;
                if (v == NULL) {
                    fprintf(stderr, "%s: %s needs a file\n", daemon_prog, a);
                    return 2;
                }
                config = v;
                continue;
            }
            if (strcmp(a, "--reset") == 0 || strcmp(a, "--realtime") == 0 ||
                strcmp(a, "--print-config") == 0 || strcmp(a, "-v") == 0 ||
                strcmp(a, "--verbose") == 0 || strcmp(a, "-q") == 0 || strcmp(a, "--quiet") == 0) {
                if (pass == 1) {
                    if (strcmp(a, "--reset") == 0) {
                        *reset = 1;
                    } else if (strcmp(a, "--realtime") == 0) {
                        D.o.realtime = 1;
                    } else if (strcmp(a, "--print-config") == 0) {
                        *print_config = 1;
                    } else if (a[1] == 'v' || a[2] == 'v') {
                        ta_log_set_level(TA_LOG_DEBUG);
                    } else {
                        ta_log_set_level(TA_LOG_WARNING);
                    }
                }
                continue;
            }
            if (strcmp(a, "-i") == 0) {
                a = "--iface";
            }
            if (strncmp(a, "--", 2) != 0 || a[2] == '\0') {
                fprintf(stderr, "%s: unexpected argument '%s' (see --help)\n", daemon_prog, a);
                return 2;
            }
            k = strcspn(a + 2, "=");
            if (k >= sizeof key) {
                fprintf(stderr, "%s: unknown option '%s' (see --help)\n", daemon_prog, a);
                return 2;
            }
            memcpy(key, a + 2, k);
            key[k] = '\0';
            for (k = 0; key[k] != '\0'; ++k) { /* --save-every-s is the key save_every_s */
                if (key[k] == '-') {
                    key[k] = '_';
                }
            }
            if (a[2 + strlen(key)] == '=') {
                val = a + 3 + strlen(key);
            } else if (i + 1 < argc) {
                val = argv[++i];
            } else {
                fprintf(stderr, "%s: %s needs a value (see --help)\n", daemon_prog, a);
                return 2;
            }
            if (pass == 0) {
                continue;
            }
            rc = daemon_key(&D.o, key, val, err, sizeof err);
            if (rc == 1) {
                if (!ta_config_has_key(key)) {
                    fprintf(stderr, "%s: unknown option '--%s' (see --help; --print-config lists "
                            "the keys)\n", daemon_prog, key);
                    return 2;
                }
                rc = ta_settings_set(&D.s, key, val, err, sizeof err);
            }
            if (rc != 0) {
                fprintf(stderr, "%s: --%s\n", daemon_prog, err);
                return 2;
            }
        }
    }
    return 0;
}

static void print_config(void)
{
    printf("iface = %s\nstate_file = %s\nsave_every_s = %g\nrealtime = %d\nrt_priority = %d\n"
           "tick_hz = %g\nlog_every_s = %g\nreconnect_max_s = %g\n",
           D.o.iface, D.o.state_file, D.o.save_every_s, D.o.realtime, D.o.rt_priority,
           D.o.tick_hz, D.o.log_every_s, D.o.reconnect_max_s);
    ta_settings_print(&D.s, stdout);
}

/* Options, configuration file and flags, checked as a whole. Returns -1 to go on, or the
 * exit status. */
int daemon_configure(int argc, char **argv, int *reset)
{
    char why[512];
    int print = 0, rc;
    opts_default(&D.o);
    ta_settings_default(&D.s);
    D.fd = -1;
    D.in_epoll = -1;
    if ((rc = parse_args(argc, argv, reset, &print)) != 0) {
        return rc;
    }
    if (ta_settings_check(&D.s, why, sizeof why) != 0) {
        fprintf(stderr, "%s: configuration: %s\n", daemon_prog, why);
        return 2;
    }
    if (print) {
        print_config();
        return 0;
    }
    if (D.o.iface[0] == '\0') {
        fprintf(stderr, "%s: no CAN interface: -i <if> or 'iface = ...' in the config (see --help)\n",
                daemon_prog);
        return 2;
    }
    if (ta_bus_init(&D.bus, &D.s.bus, &D.s.filter) != TA_OK) {
        fprintf(stderr, "%s: the configuration is not valid together (see --print-config)\n", daemon_prog);
        return 2;
    }
    (void)ta_bus_attach_profiles(&D.bus);
    if (D.s.bus.profile[1] == TA_PROFILE_IMU &&
        ta_bus_attach_transfer(&D.bus, &D.tx, &D.s.tx) != TA_OK) {
        fprintf(stderr, "%s: the transfer-alignment configuration (tx.*) is not valid: %s\n",
                daemon_prog, ta_tx_config_problem(&D.s.tx));
        return 2;
    }
    if (D.s.bus.profile[1] != TA_PROFILE_IMU &&
        ta_bus_attach_guide(&D.bus, &D.guide, &D.s.guide) != TA_OK) {
        fprintf(stderr, "%s: the guide's configuration is not valid\n", daemon_prog);
        return 2;
    }
    ta_bus_set_hook(&D.bus, daemon_on_step, NULL);
    return -1;
}
