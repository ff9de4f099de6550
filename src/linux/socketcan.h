/* A raw SocketCAN socket for twinalignd: kernel filters for the INS IDs, error frames,
 * CAN FD frames accepted (so that FD frames on an INS ID are seen and counted), kernel receive
 * timestamps, non-blocking. Linux only. */
#ifndef TWINALIGN_SOCKETCAN_H
#define TWINALIGN_SOCKETCAN_H

#include <stddef.h>
#include <stdint.h>

#include "twinalign/bus.h"

/**
 * Open and bind a CAN_RAW socket on iface, receiving only the IDs the bus layer reads with
 * configuration bus (ta_bus_rx_ids: each INS's profile; 11- or 29-bit as bus->extended says)
 * and every error frame. Returns the descriptor, or -1 with err set (errno kept).
 */
int ta_sock_open(const char *iface, const ta_bus_config *bus, char *err, size_t errlen);

/**
 * Receive one frame. Returns 1 with *f and *rx_us (the kernel's receive time, on
 * CLOCK_MONOTONIC, microseconds), 0 if none is waiting, -1 on an error (errno: ENETDOWN when
 * the interface went down, ...).
 */
int ta_sock_recv(int fd, ta_can_frame *f, int64_t *rx_us);

/** Send one classic frame. Returns 0, or -1 (errno: ENOBUFS when the queue is full, ...). */
int ta_sock_send(int fd, const ta_can_frame *f);

/**
 * Nonzero if iface exists and is up and running, asked through fd (an open CAN socket) or, if
 * fd < 0, a CAN socket opened for the question. Opens no socket of another family (the systemd
 * unit allows AF_CAN only). Nonzero too when no CAN socket can be opened at all: the caller's
 * ta_sock_open then reports why.
 */
int ta_iface_up(int fd, const char *iface);

/** CLOCK_MONOTONIC in microseconds. */
int64_t ta_mono_us(void);

/** A short description of an error frame's class bits (bus-off, controller, ...). */
const char *ta_can_error_str(const ta_can_frame *f, char *buf, size_t len);

#endif
