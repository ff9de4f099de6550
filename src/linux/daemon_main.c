/*
 * twinalignd: the calibration as a SocketCAN daemon. Both INSs' frames in, the estimate out,
 * through the portable core's bus layer (twinalign/bus.h) unchanged: every received frame goes
 * to ta_bus_on_frame with its kernel receive time, a 200 Hz timerfd deadline calls ta_bus_poll
 * and catches missed epochs and overruns, and the calibration is persisted (persist.h).
 * One thread, one epoll loop: socket, timer, signals.
 */
#include <errno.h>
#include <sched.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/epoll.h>
#include <sys/mman.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include "config_file.h"
#include "log.h"
#include "persist.h"
#include "socketcan.h"
#include "twinalign/bus.h"

#define ARCSEC_PER_RAD 206264.80624709636
#define RX_BATCH 256 /* frames read per wake-up at most: the timer is never starved */
#define TXQ 64       /* output frames held while the transmit queue is full (over 1 s of them) */

static const char *prog = "twinalignd";

/* The daemon's own keys (the filter's and the bus's come from config_file.h). */
typedef struct {
    char iface[64];
    char state_file[1024];
    double save_every_s;
    int realtime;
    int rt_priority;
    double tick_hz;
    double log_every_s;
    double reconnect_max_s;
} daemon_opts;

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
            prog, prog, prog);
}

typedef struct {
    daemon_opts o;
    ta_settings s;
    ta_bus bus;
    int fd;                     /* CAN socket, -1 while the interface is down */
    int ep, in_epoll;           /* the epoll set, and the socket registered in it (or -1) */
    int64_t reconnect_at, backoff_us;
    int stepped;
    int64_t last_step_us, last_rx_us;
    int missed_open;            /* the current lack of epochs is counted already */
    int fault_pending;          /* a bus fault not yet told by a status on the bus */
    unsigned long missed, overruns, tx_errors, tx_lost, rx_errors, error_frames, reconnects;
    int tx_lost_pending;        /* a loss not yet told by a status on the bus */
    ta_can_frame txq[TXQ];      /* frames waiting for room in the socket's transmit queue */
    int txq_head, txq_n;
    unsigned long saves, save_errors;
    uint32_t worst_latency_us;  /* over the whole run, for the log */
    ta_can_frame out[TA_BUS_MAX_OUT];
    ta_tx tx;                   /* transfer alignment (bus.ins2_profile = imu): the bus's filter */
} daemon_state;

static daemon_state D;

static void on_step(void *user, const ta_filter *f, const ta_epoch *e, ta_status st)
{
    (void)user;
    (void)f;
    (void)e;
    (void)st;
    D.stepped = 1;
}

static void iface_down(const char *why)
{
    if (D.fd >= 0) {
        close(D.fd); /* leaves the epoll set with it */
        D.fd = -1;
        D.in_epoll = -1;
    }
    ta_log(TA_LOG_WARNING, "%s: %s; reconnecting", D.o.iface, why);
    ta_bus_report(&D.bus, TA_BUS_HOST_BUS_FAULT, 0);
    D.fault_pending = 1; /* the statuses made while down never reach the bus */
    D.backoff_us = 100000;
    D.reconnect_at = ta_mono_us() + D.backoff_us;
}

/* A frame could not go out and will not: counted, and said in the next status (Tx_Lost). */
static void tx_lost(const char *why)
{
    if (D.tx_lost++ % 1000 == 0) {
        ta_log(TA_LOG_WARNING, "%s: output frame lost: %s (%lu so far)", D.o.iface, why, D.tx_lost);
    }
    ta_bus_report(&D.bus, TA_BUS_HOST_TX_LOST, 0);
    D.tx_lost_pending = 1;
}

/* Send one frame now. Returns 0 sent, 1 the transmit queue is full (try later), -1 lost. */
static int send_one(const ta_can_frame *f)
{
    if (ta_sock_send(D.fd, f) == 0) {
        if (f->id == D.s.bus.out_base + 3u) { /* a status is out, with what it told */
            if (f->data[7] & 1u) {
                D.fault_pending = 0;
            }
            if (f->data[7] & 8u) {
                D.tx_lost_pending = 0;
            }
        }
        return 0;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) {
        return 1;
    }
    if (errno == ENETDOWN || errno == ENODEV || errno == ENXIO) {
        iface_down(strerror(errno));
        return -1;
    }
    if (D.tx_errors++ % 1000 == 0) {
        ta_log(TA_LOG_WARNING, "%s: send: %s (%lu send errors so far)", D.o.iface,
               strerror(errno), D.tx_errors);
    }
    ta_bus_report(&D.bus, TA_BUS_HOST_BUS_FAULT, 0);
    return -1;
}

/* Frames waiting for room in the transmit queue go first, in order; the loop never blocks. */
static void flush_tx(void)
{
    while (D.txq_n > 0 && D.fd >= 0) {
        const int rc = send_one(&D.txq[D.txq_head]);
        if (rc > 0) {
            return; /* still full: at the next tick */
        }
        if (rc < 0 && D.fd >= 0) {
            tx_lost("send error");
        }
        D.txq_head = (D.txq_head + 1) % TXQ;
        --D.txq_n;
    }
}

static void send_out(int n)
{
    int i;
    flush_tx();
    for (i = 0; i < n; ++i) {
        int rc = 1;
        if (D.fd < 0) {
            tx_lost("interface down");
            continue;
        }
        if (D.txq_n == 0) {
            rc = send_one(&D.out[i]);
        }
        if (rc > 0) { /* queue full (or others waiting): keep it, the oldest goes if need be */
            if (D.txq_n == TXQ) {
                D.txq_head = (D.txq_head + 1) % TXQ;
                --D.txq_n;
                tx_lost("transmit queue full");
            }
            D.txq[(D.txq_head + D.txq_n) % TXQ] = D.out[i];
            ++D.txq_n;
        } else if (rc < 0 && D.fd >= 0) {
            tx_lost("send error");
        }
    }
}

static void try_connect(int64_t now)
{
    char err[256];
    if (D.fd >= 0 || now < D.reconnect_at) {
        return;
    }
    if (ta_iface_up(D.o.iface)) {
        D.fd = ta_sock_open(D.o.iface, &D.s.bus, err, sizeof err);
        if (D.fd >= 0) {
            ta_log(TA_LOG_NOTICE, "%s: %s", D.o.iface, D.reconnects++ ? "reconnected" : "listening");
            D.backoff_us = 100000;
            return;
        }
        ta_log(TA_LOG_WARNING, "%s", err);
    } else if (D.backoff_us >= (int64_t)(D.o.reconnect_max_s * 1e6)) {
        ta_log(TA_LOG_DEBUG, "%s: still down", D.o.iface);
    }
    D.backoff_us *= 2;
    if (D.backoff_us > (int64_t)(D.o.reconnect_max_s * 1e6)) {
        D.backoff_us = (int64_t)(D.o.reconnect_max_s * 1e6);
    }
    D.reconnect_at = now + D.backoff_us;
}

/* Something was learnt: a fusion of the dual-INS filter, or of the transfer filter. */
static int learnt(void)
{
    return D.bus.tx != NULL ? D.tx.count.fused > 0 : ta_initialised(&D.bus.filter);
}

/* Returns 1 saved, 0 nothing to save (no state file, nothing learnt yet), -1 failed. */
static int save_state(const char *when)
{
    char err[512];
    if (D.o.state_file[0] == '\0' || !learnt()) {
        return 0; /* nothing learnt yet: keep whatever the file holds */
    }
    if ((D.bus.tx != NULL ? ta_tx_state_save(D.o.state_file, &D.tx, err, sizeof err)
                          : ta_state_save(D.o.state_file, &D.bus.filter, err, sizeof err)) != 0) {
        if (D.save_errors++ % 100 == 0) {
            ta_log(TA_LOG_ERR, "state not saved (%s): %s", when, err);
        }
        return -1;
    }
    ++D.saves;
    ta_log(TA_LOG_DEBUG, "state saved (%s) to %s", when, D.o.state_file);
    return 1;
}

static void log_status(const char *head)
{
    ta_estimate e;
    const ta_bus_counters *c = &D.bus.count;
    if (D.bus.tx != NULL) {
        const ta_tx_counters *x = &D.tx.count;
        (void)ta_tx_estimate(&D.tx, &e);
        ta_log(TA_LOG_INFO,
               "%s: transfer alignment: dtheta %.2f dgamma %.2f dpsi %.2f arcsec, sigma %.2f %.2f "
               "%.2f, converged %u, %s; INS1 %s, IMU %s; frames %lu (foreign %lu, wrong layout "
               "%lu); INS1 epochs %lu, IMU samples %lu (incomplete %lu, no clock %lu, late %lu); "
               "fused %lu, too old %lu, gated %lu, rejected %lu, gaps %lu, restarts %lu; missed "
               "%lu, overruns %lu; output frames lost %lu; time offset %.3f ms (sigma %.3f)",
               head, (double)e.angle[0] * ARCSEC_PER_RAD, (double)e.angle[1] * ARCSEC_PER_RAD,
               (double)e.angle[2] * ARCSEC_PER_RAD, (double)e.sigma[0] * ARCSEC_PER_RAD,
               (double)e.sigma[1] * ARCSEC_PER_RAD, (double)e.sigma[2] * ARCSEC_PER_RAD,
               e.flags & 7u, (e.flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy",
               ta_bus_alive(&D.bus, 0) ? "alive" : "silent",
               ta_bus_alive(&D.bus, 1) ? "alive" : "silent", (unsigned long)c->frames,
               (unsigned long)c->foreign, (unsigned long)c->wrong_layout,
               (unsigned long)c->epochs[0], (unsigned long)c->epochs[1],
               (unsigned long)c->incomplete, (unsigned long)c->no_clock, (unsigned long)c->late,
               (unsigned long)x->fused, (unsigned long)x->too_old, (unsigned long)x->gated,
               (unsigned long)x->rejected, (unsigned long)x->gaps, (unsigned long)x->restarts,
               D.missed, D.overruns, D.tx_lost, (double)e.time_offset * 1e3,
               (double)e.sigma_time_offset * 1e3);
        return;
    }
    ta_get_estimate(&D.bus.filter, &e);
    ta_log(TA_LOG_INFO,
           "%s: dtheta %.2f dgamma %.2f dpsi %.2f arcsec, sigma %.2f %.2f %.2f, converged %u, %s; "
           "INS1 %s, INS2 %s; frames %lu (foreign %lu, wrong layout %lu, out of range %lu, "
           "duplicates %lu); epochs %lu/%lu, incomplete %lu, invalid %lu, late %lu, paired %lu, "
           "unpaired %lu, clock restarts %lu, no clock %lu; steps %lu, gated %lu, rejected %lu; missed %lu, "
           "overruns %lu, worst latency %u us; error frames %lu, reconnects %lu, saves %lu; "
           "output frames lost %lu, send errors %lu; time offset %.3f ms (sigma %.3f), lever arm "
           "%.3f %.3f %.3f m (sigma %.3f %.3f %.3f)",
           head, (double)e.angle[0] * ARCSEC_PER_RAD, (double)e.angle[1] * ARCSEC_PER_RAD,
           (double)e.angle[2] * ARCSEC_PER_RAD, (double)e.sigma[0] * ARCSEC_PER_RAD,
           (double)e.sigma[1] * ARCSEC_PER_RAD, (double)e.sigma[2] * ARCSEC_PER_RAD,
           e.flags & 7u, (e.flags & TA_FLAG_HEALTHY) ? "healthy" : "NOT healthy",
           ta_bus_alive(&D.bus, 0) ? "alive" : "silent", ta_bus_alive(&D.bus, 1) ? "alive" : "silent",
           (unsigned long)c->frames, (unsigned long)c->foreign, (unsigned long)c->wrong_layout,
           (unsigned long)c->out_of_range, (unsigned long)c->duplicates,
           (unsigned long)c->epochs[0], (unsigned long)c->epochs[1], (unsigned long)c->incomplete,
           (unsigned long)c->invalid, (unsigned long)c->late, (unsigned long)c->paired,
           (unsigned long)c->unpaired, (unsigned long)c->clock_restarts,
           (unsigned long)c->no_clock, (unsigned long)e.count.used, (unsigned long)e.count.gated,
           (unsigned long)e.count.rejected_input, D.missed, D.overruns,
           (unsigned)D.worst_latency_us, D.error_frames, D.reconnects > 0 ? D.reconnects - 1 : 0,
           D.saves, D.tx_lost, D.tx_errors, (double)e.time_offset * 1e3,
           (double)e.sigma_time_offset * 1e3, (double)e.lever[0], (double)e.lever[1],
           (double)e.lever[2], (double)e.sigma_lever[0], (double)e.sigma_lever[1],
           (double)e.sigma_lever[2]);
}

/* Read up to max frames; returns 1 if the socket is drained. */
static int read_frames(int max)
{
    int k;
    for (k = 0; k < max && D.fd >= 0; ++k) {
        ta_can_frame f;
        int64_t rx;
        const int rc = ta_sock_recv(D.fd, &f, &rx);
        if (rc == 0) {
            return 1;
        }
        if (rc < 0) {
            if (errno == ENETDOWN || errno == ENODEV || errno == ENXIO) {
                iface_down(errno == ENETDOWN ? "interface down" : "interface gone");
                return 1;
            }
            if (D.rx_errors++ % 1000 == 0) {
                ta_log(TA_LOG_WARNING, "%s: receive: %s", D.o.iface, strerror(errno));
            }
            return 1;
        }
        D.last_rx_us = rx;
        if (f.flags & TA_CAN_ERR) {
            char why[128];
            if (D.error_frames++ % 100 == 0) {
                ta_log(TA_LOG_WARNING, "%s: error frame: %s (%lu so far)", D.o.iface,
                       ta_can_error_str(&f, why, sizeof why), D.error_frames);
            }
            ta_bus_report(&D.bus, TA_BUS_HOST_BUS_FAULT, 0);
            continue;
        }
        D.stepped = 0;
        send_out(ta_bus_on_frame(&D.bus, &f, rx, D.out));
        if (D.stepped) {
            const int64_t lat = ta_mono_us() - rx;
            const uint32_t l = lat < 0 ? 0u : lat > 100000000 ? 100000000u : (uint32_t)lat;
            ta_bus_report(&D.bus, 0, l);
            if (l > D.worst_latency_us) {
                D.worst_latency_us = l;
            }
            D.last_step_us = rx;
            D.missed_open = 0;
        }
    }
    return D.fd < 0;
}

/* The 200 Hz deadline: outputs due, missed epochs, reconnection, saving, logging. */
static void tick(uint64_t expirations, int64_t period_us, int64_t *next_save, int64_t *next_log)
{
    const int64_t now = ta_mono_us();
    const int64_t epoch_us = (int64_t)(1e6 / (double)D.s.filter.rate_hz);
    if (expirations > 1) {
        D.overruns += (unsigned long)(expirations - 1);
        ta_bus_report(&D.bus, TA_BUS_HOST_OVERRUN, 0);
    }
    if (D.fault_pending) {
        ta_bus_report(&D.bus, TA_BUS_HOST_BUS_FAULT, 0);
    }
    if (D.tx_lost_pending) {
        ta_bus_report(&D.bus, TA_BUS_HOST_TX_LOST, 0);
    }
    flush_tx();
    /* frames waiting in the socket are older than now: they go first, or the poll would time
     * out the epochs they complete */
    if (read_frames(16 * RX_BATCH)) {
        send_out(ta_bus_poll(&D.bus, now, D.out));
    }
    /* both INSs alive, yet no epoch paired for 1.5 periods: an epoch was missed */
    if (ta_bus_alive(&D.bus, 0) && ta_bus_alive(&D.bus, 1) && D.last_step_us > 0 &&
        now - D.last_step_us > epoch_us + epoch_us / 2 && !D.missed_open) {
        ++D.missed;
        D.missed_open = 1;
        ta_bus_report(&D.bus, TA_BUS_HOST_OVERRUN, 0);
    }
    if (D.fd < 0) {
        try_connect(now);
    } else if (now - D.last_rx_us > 1000000 && !ta_iface_up(D.o.iface)) {
        iface_down("interface down");
    }
    if (D.o.state_file[0] != '\0' && now >= *next_save && learnt()) {
        (void)save_state("periodic");
        *next_save = now + (int64_t)(D.o.save_every_s * 1e6);
    }
    if (D.o.log_every_s > 0 && now >= *next_log) {
        log_status("status");
        *next_log = now + (int64_t)(D.o.log_every_s * 1e6);
    }
    if (ta_mono_us() - now > period_us) {
        ++D.overruns; /* this tick's own work took longer than a period */
        ta_bus_report(&D.bus, TA_BUS_HOST_OVERRUN, 0);
    }
}

static void go_realtime(void)
{
    struct sched_param sp;
    memset(&sp, 0, sizeof sp);
    sp.sched_priority = D.o.rt_priority;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) != 0) {
        ta_log(TA_LOG_WARNING, "--realtime: SCHED_FIFO priority %d not permitted (%s): needs "
               "CAP_SYS_NICE or an RLIMIT_RTPRIO (LimitRTPRIO= in the unit); running without it",
               D.o.rt_priority, strerror(errno));
    } else {
        ta_log(TA_LOG_NOTICE, "real-time: SCHED_FIFO priority %d", D.o.rt_priority);
    }
    if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
        ta_log(TA_LOG_WARNING, "--realtime: mlockall not permitted (%s): needs CAP_IPC_LOCK or "
               "an RLIMIT_MEMLOCK (LimitMEMLOCK= in the unit); memory may be paged out",
               strerror(errno));
    } else {
        ta_log(TA_LOG_NOTICE, "real-time: memory locked");
    }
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
            fprintf(stderr, "%s: %s\n", prog, err);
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
                    fprintf(stderr, "%s: %s needs a file\n", prog, a);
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
                fprintf(stderr, "%s: unexpected argument '%s' (see --help)\n", prog, a);
                return 2;
            }
            k = strcspn(a + 2, "=");
            if (k >= sizeof key) {
                fprintf(stderr, "%s: unknown option '%s' (see --help)\n", prog, a);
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
                fprintf(stderr, "%s: %s needs a value (see --help)\n", prog, a);
                return 2;
            }
            if (pass == 0) {
                continue;
            }
            rc = daemon_key(&D.o, key, val, err, sizeof err);
            if (rc == 1) {
                if (!ta_config_has_key(key)) {
                    fprintf(stderr, "%s: unknown option '--%s' (see --help; --print-config lists "
                            "the keys)\n", prog, key);
                    return 2;
                }
                rc = ta_settings_set(&D.s, key, val, err, sizeof err);
            }
            if (rc != 0) {
                fprintf(stderr, "%s: --%s\n", prog, err);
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
static int configure(int argc, char **argv, int *reset)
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
        fprintf(stderr, "%s: configuration: %s\n", prog, why);
        return 2;
    }
    if (print) {
        print_config();
        return 0;
    }
    if (D.o.iface[0] == '\0') {
        fprintf(stderr, "%s: no CAN interface: -i <if> or 'iface = ...' in the config (see --help)\n",
                prog);
        return 2;
    }
    if (ta_bus_init(&D.bus, &D.s.bus, &D.s.filter) != TA_OK) {
        fprintf(stderr, "%s: the configuration is not valid together (see --print-config)\n", prog);
        return 2;
    }
    (void)ta_bus_attach_profiles(&D.bus);
    if (D.s.bus.profile[1] == TA_PROFILE_IMU &&
        ta_bus_attach_transfer(&D.bus, &D.tx, &D.s.tx) != TA_OK) {
        fprintf(stderr, "%s: the transfer-alignment configuration (tx.*) is not valid: %s\n",
                prog, ta_tx_config_problem(&D.s.tx));
        return 2;
    }
    ta_bus_set_hook(&D.bus, on_step, NULL);
    return -1;
}

/* The saved calibration, unless --reset: resumed on a new time line, or reported and ignored. */
static void resume_state(int reset)
{
    char why[512];
    ta_estimate e;
    int got;
    if (reset) {
        ta_log(TA_LOG_NOTICE, "--reset: calibrating from scratch (%s will be overwritten)",
               D.o.state_file);
        return;
    }
    if (D.bus.tx != NULL) {   /* transfer alignment: its calibration; the slave starts anew */
        got = ta_tx_state_load(D.o.state_file, &D.s.tx, &D.tx, why, sizeof why);
        if (got > 0) {
            (void)ta_tx_estimate(&D.tx, &e);
        }
    } else {   /* compared with the configuration in effect: the bus adds a vendor's resolution */
        const ta_config in_effect = *ta_filter_config(&D.bus.filter);
        got = ta_state_load(D.o.state_file, &in_effect, &D.bus.filter, why, sizeof why);
        if (got > 0) {
            (void)ta_rebase(&D.bus.filter);
            ta_get_estimate(&D.bus.filter, &e);
        }
    }
    if (got > 0) {
        ta_bus_report(&D.bus, TA_BUS_HOST_RESUMED, 0);
        ta_log(TA_LOG_NOTICE, "resumed from %s: dtheta %.2f dgamma %.2f dpsi %.2f arcsec, "
               "sigma %.2f %.2f %.2f", D.o.state_file, (double)e.angle[0] * ARCSEC_PER_RAD,
               (double)e.angle[1] * ARCSEC_PER_RAD, (double)e.angle[2] * ARCSEC_PER_RAD,
               (double)e.sigma[0] * ARCSEC_PER_RAD, (double)e.sigma[1] * ARCSEC_PER_RAD,
               (double)e.sigma[2] * ARCSEC_PER_RAD);
    } else if (got == 0) {
        ta_log(TA_LOG_NOTICE, "no saved state at %s: calibrating from scratch", D.o.state_file);
    } else {
        ta_log(TA_LOG_WARNING, "state file %s ignored: %s; calibrating from scratch",
               D.o.state_file, why);
    }
}

/* A temporary left by a save that was killed half-way goes; then find out now, not at the
 * first save, whether the state can be written at all. */
static void check_state_dir(void)
{
    char dir[1024], tmp[1100];
    const char *slash = strrchr(D.o.state_file, '/');
    snprintf(tmp, sizeof tmp, "%s.tmp", D.o.state_file);
    if (access(tmp, F_OK) == 0) {
        if (unlink(tmp) == 0) {
            ta_log(TA_LOG_NOTICE, "removed %s, left by a save that did not finish", tmp);
        } else {
            ta_log(TA_LOG_WARNING, "cannot remove %s (%s)", tmp, strerror(errno));
        }
    }
    if (access(D.o.state_file, F_OK) == 0) {
        return;
    }
    snprintf(dir, sizeof dir, "%.*s", slash == NULL ? 1 : (int)(slash - D.o.state_file),
             slash == NULL ? "." : (slash == D.o.state_file ? "/" : D.o.state_file));
    if (access(dir, W_OK) != 0) {
        ta_log(TA_LOG_ERR, "state directory %s not writable (%s): the calibration will "
               "not survive a restart (--state-file, or StateDirectory= in the unit)",
               dir, strerror(errno));
    }
}

/* Signals as a file descriptor, the deadline timer, the epoll set. Returns 0, or -1 (logged). */
static int setup_loop(int *sfd, int *tfd, int64_t *period_us)
{
    struct epoll_event ev;
    struct itimerspec its;
    sigset_t sigs;
    sigemptyset(&sigs);
    sigaddset(&sigs, SIGTERM);
    sigaddset(&sigs, SIGINT);
    sigaddset(&sigs, SIGHUP);
    signal(SIGPIPE, SIG_IGN);
    if (sigprocmask(SIG_BLOCK, &sigs, NULL) != 0 ||
        (*sfd = signalfd(-1, &sigs, SFD_NONBLOCK | SFD_CLOEXEC)) < 0 ||
        (*tfd = timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC)) < 0 ||
        (D.ep = epoll_create1(EPOLL_CLOEXEC)) < 0) {
        ta_log(TA_LOG_ERR, "cannot set up the loop: %s", strerror(errno));
        return -1;
    }
    *period_us = (int64_t)(1e6 / D.o.tick_hz);
    memset(&its, 0, sizeof its);
    its.it_interval.tv_sec = (time_t)(*period_us / 1000000);
    its.it_interval.tv_nsec = (long)(*period_us % 1000000) * 1000;
    its.it_value = its.it_interval;
    if (timerfd_settime(*tfd, 0, &its, NULL) != 0) {
        ta_log(TA_LOG_ERR, "timerfd_settime: %s", strerror(errno));
        return -1;
    }
    memset(&ev, 0, sizeof ev);
    ev.events = EPOLLIN;
    ev.data.fd = *tfd;
    epoll_ctl(D.ep, EPOLL_CTL_ADD, *tfd, &ev);
    ev.data.fd = *sfd;
    epoll_ctl(D.ep, EPOLL_CTL_ADD, *sfd, &ev);
    return 0;
}

/* Pending signals: SIGHUP saves; SIGTERM/SIGINT save and return 1 (stop). */
static int on_signals(int sfd)
{
    struct signalfd_siginfo si;
    while (read(sfd, &si, sizeof si) == (ssize_t)sizeof si) {
        int64_t t0;
        int saved;
        if (si.ssi_signo == SIGHUP) {
            (void)save_state("SIGHUP");
            continue;
        }
        t0 = ta_mono_us();
        saved = save_state(si.ssi_signo == SIGTERM ? "SIGTERM" : "SIGINT");
        log_status("stopped");
        ta_log(TA_LOG_INFO, "stop took %ld us (%s)", (long)(ta_mono_us() - t0),
               saved > 0 ? "state saved" : saved == 0 ? "nothing to save" : "state NOT saved");
        return 1;
    }
    return 0;
}

/* The socket reported an event: frames, or an error that takes the interface down. */
static void on_socket(uint32_t events)
{
    if (events & (EPOLLERR | EPOLLHUP) && !(events & EPOLLIN)) {
        int e = 0;
        socklen_t l = sizeof e;
        getsockopt(D.fd, SOL_SOCKET, SO_ERROR, &e, &l);
        iface_down(e ? strerror(e) : "socket error");
    } else {
        (void)read_frames(RX_BATCH);
    }
}

/* The loop until SIGTERM/SIGINT (returns 0) or a broken epoll (1). */
static int run_loop(int sfd, int tfd, int64_t period_us)
{
    int64_t next_save = ta_mono_us() + (int64_t)(D.o.save_every_s * 1e6);
    int64_t next_log = ta_mono_us() + (int64_t)(D.o.log_every_s * 1e6);
    for (;;) {
        struct epoll_event evs[4];
        int n, i;
        if (D.fd >= 0 && D.in_epoll != D.fd) {
            struct epoll_event ev;
            memset(&ev, 0, sizeof ev);
            ev.events = EPOLLIN;
            ev.data.fd = D.fd;
            if (epoll_ctl(D.ep, EPOLL_CTL_ADD, D.fd, &ev) == 0) {
                D.in_epoll = D.fd;
            }
        }
        n = epoll_wait(D.ep, evs, 4, -1);
        if (n < 0 && errno != EINTR) {
            ta_log(TA_LOG_ERR, "epoll_wait: %s", strerror(errno));
            return 1;
        }
        for (i = 0; i < n; ++i) {
            const int fd = evs[i].data.fd;
            if (fd == sfd) {
                if (on_signals(sfd)) {
                    return 0;
                }
            } else if (fd == tfd) {
                uint64_t exp = 0;
                if (read(tfd, &exp, sizeof exp) == (ssize_t)sizeof exp) {
                    tick(exp, period_us, &next_save, &next_log);
                }
            } else if (fd == D.fd) {
                on_socket(evs[i].events);
            }
        }
    }
}

int main(int argc, char **argv)
{
    int reset = 0, rc, tfd = -1, sfd = -1;
    int64_t period_us;
    if ((rc = configure(argc, argv, &reset)) >= 0) {
        return rc;
    }
    if (D.bus.tx != NULL) {
        ta_log(TA_LOG_NOTICE, "transfer alignment (bus.ins2_profile = imu): INS2 a raw IMU");
    }
    if (D.o.state_file[0] != '\0') {
        resume_state(reset);
        check_state_dir();
    } else {
        ta_log(TA_LOG_NOTICE, "no state file: the calibration starts from scratch at every start");
    }
    if (D.o.realtime) {
        go_realtime();
    }
    if (setup_loop(&sfd, &tfd, &period_us) != 0) {
        return 1;
    }
    D.reconnect_at = 0;
    D.backoff_us = 100000;
    D.last_rx_us = ta_mono_us();
    try_connect(ta_mono_us());
    if (D.fd < 0) {
        ta_log(TA_LOG_WARNING, "%s: not up yet; retrying every %g s at most", D.o.iface,
               D.o.reconnect_max_s);
    }
    {
        static const char *const prof[] = {"twinalign", "sbg", "xsens", "oxts"};
        const int p1 = D.s.bus.profile[0], p2 = D.s.bus.profile[1];
        const uint32_t at1 = p1 == TA_PROFILE_TWINALIGN ? D.s.bus.ins_base[0] : 0u;
        const uint32_t at2 = p2 == TA_PROFILE_TWINALIGN ? D.s.bus.ins_base[1] : 0u;
        ta_log(TA_LOG_INFO,
               "running on %s: INS1 %s at 0x%X, INS2 %s at 0x%X, outputs 0x%X (%s IDs), %g Hz "
               "deadline",
               D.o.iface, prof[p1 & 3], (unsigned)(at1 + D.s.bus.id_offset[0]), prof[p2 & 3],
               (unsigned)(at2 + D.s.bus.id_offset[1]), (unsigned)D.s.bus.out_base,
               D.s.bus.extended ? "29-bit" : "11-bit", D.o.tick_hz);
    }
    return run_loop(sfd, tfd, period_us);
}
