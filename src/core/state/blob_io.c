/* The blob walk's primitives (blob_io.h): little-endian, reals as their IEEE bits. */
#include <string.h>

#include "math/numeric.h"
#include "state/blob_io.h"

void ta_io_bytes(io_t *io, uint8_t *b, size_t k)
{
    size_t i;
    for (i = 0; i < k; ++i, ++io->n) {
        if (io->mode == IO_SAVE) {
            io->out[io->n] = b[i];
        } else if (io->mode == IO_CHECK || io->mode == IO_LOAD) {
            b[i] = io->in[io->n];
        }
    }
}

uint32_t ta_io_u32(io_t *io, uint32_t *v, uint32_t max)
{
    uint8_t b[4];
    uint32_t x = *v;
    int i;
    for (i = 0; i < 4; ++i) {
        b[i] = (uint8_t)(x >> (8 * i));
    }
    ta_io_bytes(io, b, 4);
    x = (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
    if (io->mode == IO_CHECK && x > max) {
        io->bad = 1;
    }
    if (io->mode == IO_LOAD) {
        *v = x;
    }
    return x;
}

int64_t ta_io_i64(io_t *io, int64_t *v)
{
    uint32_t lo = (uint32_t)((uint64_t)*v & 0xFFFFFFFFu), hi = (uint32_t)((uint64_t)*v >> 32);
    uint64_t u;
    int64_t x;
    lo = ta_io_u32(io, &lo, 0xFFFFFFFFu);
    hi = ta_io_u32(io, &hi, 0xFFFFFFFFu);
    u = ((uint64_t)hi << 32) | lo;
    memcpy(&x, &u, sizeof x); /* two's complement, without an implementation-defined cast */
    if (io->mode == IO_LOAD) {
        *v = x;
    }
    return x;
}

ta_real ta_io_real(io_t *io, ta_real *v, enum check c)
{
#if defined(TA_USE_FLOAT) && TA_USE_FLOAT
    uint32_t b;
    ta_real x;
    memcpy(&b, v, sizeof b);
    b = ta_io_u32(io, &b, 0xFFFFFFFFu);
    memcpy(&x, &b, sizeof x);
#else
    uint64_t b;
    uint32_t lo, hi;
    ta_real x;
    memcpy(&b, v, sizeof b);
    lo = (uint32_t)b;
    hi = (uint32_t)(b >> 32);
    lo = ta_io_u32(io, &lo, 0xFFFFFFFFu);
    hi = ta_io_u32(io, &hi, 0xFFFFFFFFu);
    b = ((uint64_t)hi << 32) | lo;
    memcpy(&x, &b, sizeof x);
#endif
    if (io->mode == IO_CHECK && ((c != ANY && !ta_finite(x)) || (c == POSITIVE && !(x > 0)) ||
                                 (c == NONNEG && !(x >= 0)))) {
        io->bad = 1;
    }
    if (io->mode == IO_LOAD) {
        *v = x;
    }
    return x;
}

void ta_io_reals(io_t *io, ta_real *v, int n, enum check c)
{
    int i;
    for (i = 0; i < n; ++i) {
        ta_io_real(io, &v[i], c);
    }
}

void ta_blob_begin(io_t *io, uint8_t *buf, const char *magic, unsigned version, unsigned nx)
{
    memcpy(buf, magic, 4);
    buf[4] = (uint8_t)(version & 0xFFu);
    buf[5] = (uint8_t)(version >> 8);
    buf[6] = (uint8_t)sizeof(ta_real);
    buf[7] = (uint8_t)nx;
    memset(io, 0, sizeof *io);
    io->mode = IO_SAVE;
    io->out = buf;
    io->n = TA_BLOB_HEADER;
}

size_t ta_blob_seal(io_t *io)
{
    const uint32_t crc = ta_crc32(io->out, io->n);
    int i;
    for (i = 0; i < 4; ++i) {
        io->out[io->n++] = (uint8_t)(crc >> (8 * i));
    }
    return io->n;
}

ta_status ta_blob_open(const uint8_t *buf, size_t len, const char *magic, unsigned version,
                       unsigned nx, size_t size)
{
    uint32_t crc;
    if (len < TA_BLOB_HEADER) {
        return TA_ERR_BLOB_SIZE;
    }
    if (buf[0] != (uint8_t)magic[0] || buf[1] != (uint8_t)magic[1] ||
        buf[2] != (uint8_t)magic[2] || buf[3] != (uint8_t)magic[3] ||
        (unsigned)(buf[4] | (buf[5] << 8)) != version ||
        buf[6] != sizeof(ta_real) || buf[7] != nx) {
        return TA_ERR_BLOB_FORMAT;
    }
    if (len < size) {
        return TA_ERR_BLOB_SIZE;
    }
    crc = (uint32_t)buf[size - 4] | (uint32_t)buf[size - 3] << 8 | (uint32_t)buf[size - 2] << 16 |
          (uint32_t)buf[size - 1] << 24;
    return crc == ta_crc32(buf, size - 4) ? TA_OK : TA_ERR_BLOB_CRC;
}

uint32_t ta_crc32(const uint8_t *p, size_t n)
{
    uint32_t c = 0xFFFFFFFFu;
    size_t i;
    int k;
    for (i = 0; i < n; ++i) {
        c ^= p[i];
        for (k = 0; k < 8; ++k) {
            c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
        }
    }
    return c ^ 0xFFFFFFFFu;
}

void ta_io_watch(io_t *io, ta_change_watch *w, int64_t t_last)
{
    const uint32_t st = ta_io_u32(io, &w->state, 2);
    int64_t tc;
    uint32_t m;
    ta_io_u32(io, &w->quiet, 1);
    tc = ta_io_i64(io, &w->t_us);
    ta_io_reals(io, w->angle, 3, FINITE);
    ta_io_reals(io, w->sigma, 3, NONNEG);
    ta_io_reals(io, w->lever, 3, FINITE);
    ta_io_reals(io, w->sigma_lever, 3, NONNEG);
    ta_io_u32(io, &w->n, 0xFFFFFFFFu);
    for (m = 0; m < TA_CHANGES_KEPT; ++m) {
        ta_change *c = &w->kept[m];
        const int64_t t0 = ta_io_i64(io, &c->t_us), t1 = ta_io_i64(io, &c->t_found_us);
        ta_io_reals(io, c->before, 3, FINITE);
        ta_io_reals(io, c->after, 3, FINITE);
        ta_io_reals(io, c->lever_before, 3, FINITE);
        ta_io_reals(io, c->lever_after, 3, FINITE);
        ta_io_u32(io, &c->reconverged, 1);
        if (io->mode == IO_CHECK && (t0 > t1 || t1 > TA_T_MAX_US || t0 < -TA_T_MAX_US)) {
            io->bad = 1;
        }
    }
    if (io->mode == IO_CHECK && st != 0 && (tc > t_last || tc < -TA_T_MAX_US)) {
        io->bad = 1;
    }
}
