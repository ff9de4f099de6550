/*
 * twinalignd: the calibration as a SocketCAN daemon. Both INSs' frames in, the estimate out,
 * through the portable core's bus layer (twinalign/bus.h) unchanged: every received frame goes
 * to ta_bus_on_frame with its kernel receive time, a 200 Hz timerfd deadline calls ta_bus_poll
 * and catches missed epochs and overruns, and the calibration is persisted (daemon_state.c).
 * One thread, one epoll loop: socket, timer, signals (this file).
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

#include "daemon.h"
#include "log.h"
#include "socketcan.h"

#define RX_BATCH 256 /* frames read per wake-up at most: the timer is never starved */

const char *daemon_prog = "twinalignd";

daemon_state D;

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
                daemon_iface_down(errno == ENETDOWN ? "interface down" : "interface gone");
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
        daemon_send_out(ta_bus_on_frame(&D.bus, &f, rx, D.out));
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
static void daemon_tick(uint64_t expirations, int64_t period_us, int64_t *next_save, int64_t *next_log)
{
    const int64_t now = ta_mono_us();
    const int64_t epoch_us = (int64_t)(1e6 / (double)D.s.filter.rate_hz);
    daemon_log_changes();
    daemon_log_guidance(now);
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
    daemon_flush_tx();
    /* frames waiting in the socket are older than now: they go first, or the poll would time
     * out the epochs they complete */
    if (read_frames(16 * RX_BATCH)) {
        daemon_send_out(ta_bus_poll(&D.bus, now, D.out));
    }
    /* both INSs alive, yet no epoch paired for 1.5 periods: an epoch was missed */
    if (ta_bus_alive(&D.bus, 0) && ta_bus_alive(&D.bus, 1) && D.last_step_us > 0 &&
        now - D.last_step_us > epoch_us + epoch_us / 2 && !D.missed_open) {
        ++D.missed;
        D.missed_open = 1;
        ta_bus_report(&D.bus, TA_BUS_HOST_OVERRUN, 0);
    }
    if (D.fd < 0) {
        daemon_try_connect(now);
    } else if (now - D.last_rx_us > 1000000 && !ta_iface_up(D.fd, D.o.iface)) {
        daemon_iface_down("interface down");
    }
    if (D.o.state_file[0] != '\0' && now >= *next_save && daemon_learnt()) {
        (void)daemon_save_state("periodic");
        *next_save = now + (int64_t)(D.o.save_every_s * 1e6);
    }
    if (D.o.log_every_s > 0 && now >= *next_log) {
        daemon_log_status("status");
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
            (void)daemon_save_state("SIGHUP");
            continue;
        }
        t0 = ta_mono_us();
        saved = daemon_save_state(si.ssi_signo == SIGTERM ? "SIGTERM" : "SIGINT");
        daemon_log_status("stopped");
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
        daemon_iface_down(e ? strerror(e) : "socket error");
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
                    daemon_tick(exp, period_us, &next_save, &next_log);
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
    if ((rc = daemon_configure(argc, argv, &reset)) >= 0) {
        return rc;
    }
    if (D.bus.tx != NULL) {
        ta_log(TA_LOG_NOTICE, "transfer alignment (bus.ins2_profile = imu): INS2 a raw IMU");
    }
    if (D.o.state_file[0] != '\0') {
        daemon_resume_state(reset);
        daemon_check_state_dir();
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
    daemon_try_connect(ta_mono_us());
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
