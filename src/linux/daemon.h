/* What the daemon's files share (twinalignd: daemon_main.c the loop; daemon_options.c options
 * and configuration; daemon_tx.c the socket and the transmit queue; daemon_state.c the state
 * file; daemon_status.c the log's status lines). */
#ifndef TWINALIGN_DAEMON_H
#define TWINALIGN_DAEMON_H

#include <stdint.h>
#include <stdio.h>

#include "config_file.h"
#include "twinalign/bus.h"

#define ARCSEC_PER_RAD 206264.80624709636

#define TXQ 64       /* output frames held while the transmit queue is full (over 1 s of them) */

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

typedef struct {
    daemon_opts o;
    ta_settings s;
    ta_bus bus;
    int fd;                     /* CAN socket, -1 while the interface is down */
    int ep, in_epoll;           /* the epoll set, and the socket registered in it (or -1) */
    int64_t reconnect_at, backoff_us;
    char connect_err[256];     /* the last failure to open the socket, said once */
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
    ta_guide guide;             /* otherwise the guide (ta_bus_attach_guide) */
} daemon_state;

extern const char *daemon_prog;

extern daemon_state D;

int daemon_configure(int argc, char **argv, int *reset);
void daemon_iface_down(const char *why);
void daemon_tx_lost(const char *why);
void daemon_flush_tx(void);
void daemon_send_out(int n);
void daemon_try_connect(int64_t now);
int daemon_learnt(void);
int daemon_save_state(const char *when);
void daemon_resume_state(int reset);
void daemon_check_state_dir(void);
void daemon_on_step(void *user, const ta_filter *f, const ta_epoch *e, ta_status st);
void daemon_log_status(const char *head);
void daemon_log_changes(void);
/* The guide's next manoeuvre, told when it changes (looked at once a second of now [us]: the
 * estimate it reads is O(n^2), the tick runs at 200 Hz). */
void daemon_log_guidance(int64_t now);

#endif
