/* The little-endian walk the state blobs are written, checked and read with (blob.c for the
 * dual-INS filter, transfer_blob.c for transfer alignment): one walk over a blob's fields in
 * each of the three modes, so that saving, checking and restoring cannot disagree on the
 * layout. Internal to the core. */
#ifndef TA_BLOB_IO_H
#define TA_BLOB_IO_H

#include <stddef.h>
#include <stdint.h>

#include "twinalign/twinalign.h"

enum io_mode { IO_SAVE, IO_CHECK, IO_LOAD };
enum check { ANY, FINITE, POSITIVE, NONNEG };

typedef struct {
    enum io_mode mode;
    uint8_t *out;
    const uint8_t *in;
    size_t n;
    int bad;            /* a value failed its check */
    /* checking the covariance takes two passes: the first keeps D, the second sums
     * P_ii = D_i + sum_k>i U_ik^2 D_k as U goes by */
    int have_d;
    ta_real d[TA_NX], p[TA_NX];
} io_t;

/* k bytes at the cursor: written from b (save), or read into b (check, load). */
void ta_io_bytes(io_t *io, uint8_t *b, size_t k);
/* A u32; in check mode io->bad when it exceeds max. Returns the value walked. */
uint32_t ta_io_u32(io_t *io, uint32_t *v, uint32_t max);
int64_t ta_io_i64(io_t *io, int64_t *v);
/* A real (its IEEE bits); in check mode io->bad when it fails c. */
ta_real ta_io_real(io_t *io, ta_real *v, enum check c);
void ta_io_reals(io_t *io, ta_real *v, int n, enum check c);

/** CRC-32 (zlib's polynomial, reflected, init and final xor 0xFFFFFFFF) of n bytes. O(n). */
uint32_t ta_crc32(const uint8_t *p, size_t n);

#define TA_BLOB_HEADER 8 /* magic (4), version (u16), sizeof(ta_real), the state count */

/* The header of a blob: magic (4 characters), version, this build's scalar size, nx; io set
 * to save at the first field. */
void ta_blob_begin(io_t *io, uint8_t *buf, const char *magic, unsigned version, unsigned nx);
/* The CRC-32 of everything walked appended; returns the blob's length. */
size_t ta_blob_seal(io_t *io);
/* A blob's header and CRC against those expected (its whole length: size): TA_OK,
 * TA_ERR_BLOB_SIZE, TA_ERR_BLOB_FORMAT or TA_ERR_BLOB_CRC. */
ta_status ta_blob_open(const uint8_t *buf, size_t len, const char *magic, unsigned version,
                       unsigned nx, size_t size);

/** A filter's change watch (math/change.h), in the same order in every blob: 12 + 12 *
 * TA_CHANGES_KEPT reals, 5 + 5 * TA_CHANGES_KEPT words; its times checked against t_last. */
void ta_io_watch(io_t *io, ta_change_watch *w, int64_t t_last);

#endif
