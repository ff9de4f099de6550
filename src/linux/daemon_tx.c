/* twinalignd's side of the CAN socket: connecting with a backoff, the frames out through a
 * queue that never blocks the loop, and every loss counted. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/epoll.h>
#include <sys/socket.h>
#include <unistd.h>

#include "daemon.h"
#include "log.h"
#include "socketcan.h"

void daemon_iface_down(const char *why)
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
void daemon_tx_lost(const char *why)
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
        daemon_iface_down(strerror(errno));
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
void daemon_flush_tx(void)
{
    while (D.txq_n > 0 && D.fd >= 0) {
        const int rc = send_one(&D.txq[D.txq_head]);
        if (rc > 0) {
            return; /* still full: at the next tick */
        }
        if (rc < 0 && D.fd >= 0) {
            daemon_tx_lost("send error");
        }
        D.txq_head = (D.txq_head + 1) % TXQ;
        --D.txq_n;
    }
}

void daemon_send_out(int n)
{
    int i;
    daemon_flush_tx();
    for (i = 0; i < n; ++i) {
        int rc = 1;
        if (D.fd < 0) {
            daemon_tx_lost("interface down");
            continue;
        }
        if (D.txq_n == 0) {
            rc = send_one(&D.out[i]);
        }
        if (rc > 0) { /* queue full (or others waiting): keep it, the oldest goes if need be */
            if (D.txq_n == TXQ) {
                D.txq_head = (D.txq_head + 1) % TXQ;
                --D.txq_n;
                daemon_tx_lost("transmit queue full");
            }
            D.txq[(D.txq_head + D.txq_n) % TXQ] = D.out[i];
            ++D.txq_n;
        } else if (rc < 0 && D.fd >= 0) {
            daemon_tx_lost("send error");
        }
    }
}

void daemon_try_connect(int64_t now)
{
    char err[256];
    if (D.fd >= 0 || now < D.reconnect_at) {
        return;
    }
    if (ta_iface_up(D.fd, D.o.iface)) {
        D.fd = ta_sock_open(D.o.iface, &D.s.bus, err, sizeof err);
        if (D.fd >= 0) {
            ta_log(TA_LOG_NOTICE, "%s: %s", D.o.iface, D.reconnects++ ? "reconnected" : "listening");
            D.backoff_us = 100000;
            D.connect_err[0] = '\0';
            return;
        }
        /* said once: without CAN in the kernel every retry fails the same way */
        ta_log(strcmp(err, D.connect_err) != 0 ? TA_LOG_WARNING : TA_LOG_DEBUG, "%s", err);
        snprintf(D.connect_err, sizeof D.connect_err, "%s", err);
    } else if (D.backoff_us >= (int64_t)(D.o.reconnect_max_s * 1e6)) {
        ta_log(TA_LOG_DEBUG, "%s: still down", D.o.iface);
    }
    D.backoff_us *= 2;
    if (D.backoff_us > (int64_t)(D.o.reconnect_max_s * 1e6)) {
        D.backoff_us = (int64_t)(D.o.reconnect_max_s * 1e6);
    }
    D.reconnect_at = now + D.backoff_us;
}
