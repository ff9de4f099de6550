/*
 * candump log lines (what `candump -l` and python-can's CanutilsLogWriter write):
 *   (1436509052.249713) can0 123#DEADBEEF          classic, 11-bit ID (3 hex digits)
 *   (1436509052.249713) can0 1F334455#1122334455667788_B   29-bit ID, len8_dlc suffix
 *   (1436509052.249713) can0 123##1112233           CAN FD: flags nibble, then data
 *   (1436509052.249713) can0 123#R                  remote request (optional length)
 *   (1436509052.249713) can0 20000080#0000000000000000   error frame (CAN_ERR_FLAG)
 * Data bytes may be separated by '.'; python-can adds a direction field (R or T) at the end.
 * Host side (libc).
 */
#ifndef TWINALIGN_CANDUMP_H
#define TWINALIGN_CANDUMP_H

#include <stddef.h>
#include <stdint.h>

#include "twinalign/bus.h"

/**
 * Parse one line (trailing newline allowed). Returns 1 with *t_us (the timestamp in
 * microseconds, exact), iface (NUL-terminated, truncated to iflen) and *f filled; 0 for a
 * blank line; -1 for a malformed one, with err holding "column N: reason".
 */
int ta_candump_parse(const char *line, int64_t *t_us, char *iface, size_t iflen, ta_can_frame *f,
                     char *err, size_t errlen);

/** Format f as a candump line (with '\n') into buf. Returns its length, or -1 if cap is too
 * small (cap >= 180 always suffices). */
int ta_candump_format(char *buf, size_t cap, int64_t t_us, const char *iface, const ta_can_frame *f);

#endif
