#include "candump.h"

#include <stdio.h>
#include <string.h>

#define CAN_ERR_FLAG 0x20000000ul

/* hex digit values, -1 elsewhere: the parser's inner loop is a table look-up */
static signed char HEX[256];
static int hex_ready;

static void hex_init(void)
{
    int c;
    for (c = 0; c < 256; ++c) {
        HEX[c] = (signed char)(c >= '0' && c <= '9' ? c - '0'
                               : c >= 'a' && c <= 'f' ? c - 'a' + 10
                               : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1);
    }
    hex_ready = 1;
}

static int hexval(char c)
{
    return HEX[(unsigned char)c];
}

static int fail(char *err, size_t errlen, const char *line, const char *at, const char *why)
{
    snprintf(err, errlen, "column %ld: %s", (long)(at - line) + 1, why);
    return -1;
}

int ta_candump_parse(const char *line, int64_t *t_us, char *iface, size_t iflen, ta_can_frame *f,
                     char *err, size_t errlen)
{
    const char *p = line, *q;
    int64_t sec = 0, frac = 0;
    int nfrac = 0, digits = 0, i;
    unsigned long id = 0;
    size_t n;
    if (!hex_ready) {
        hex_init();
    }
    while (*p == ' ' || *p == '\t') {
        ++p;
    }
    if (*p == '\0' || *p == '\n' || *p == '\r') {
        return 0;
    }
    if (*p != '(') {
        return fail(err, errlen, line, p, "expected '(' and a timestamp");
    }
    for (++p; *p >= '0' && *p <= '9'; ++p, ++digits) {
        if (digits >= 12) {
            return fail(err, errlen, line, p, "timestamp too large");
        }
        sec = sec * 10 + (*p - '0');
    }
    if (digits == 0 || *p != '.') {
        return fail(err, errlen, line, p, "expected a timestamp 'seconds.fraction'");
    }
    for (++p; *p >= '0' && *p <= '9' && nfrac < 6; ++p, ++nfrac) {
        frac = frac * 10 + (*p - '0');
    }
    while (*p >= '0' && *p <= '9') { /* digits beyond microseconds */
        ++p;
    }
    if (nfrac == 0 || *p != ')') {
        return fail(err, errlen, line, p, "expected the timestamp's fraction and ')'");
    }
    for (i = nfrac; i < 6; ++i) {
        frac *= 10;
    }
    *t_us = sec * 1000000 + frac;
    ++p;
    if (*p != ' ') {
        return fail(err, errlen, line, p, "expected ' ' and an interface name");
    }
    while (*p == ' ') {
        ++p;
    }
    for (q = p; *q != '\0' && *q != ' ' && *q != '\t' && *q != '\n'; ++q) {
    }
    if (q == p || *q != ' ') {
        return fail(err, errlen, line, q, "expected an interface name, ' ' and a frame");
    }
    n = (size_t)(q - p) < iflen ? (size_t)(q - p) : iflen - 1;
    memcpy(iface, p, n);
    iface[n] = '\0';
    for (p = q; *p == ' '; ++p) {
    }
    f->len = 0; /* a remote request carries no data: its bytes read as zero */
    memset(f->data, 0, 8);
    f->flags = 0;
    for (q = p; hexval(*q) >= 0; ++q) {
        id = (id << 4) | (unsigned long)hexval(*q);
    }
    if (*q != '#' || (q - p != 3 && q - p != 8)) {
        return fail(err, errlen, line, q, "expected an ID of 3 or 8 hex digits and '#'");
    }
    if (q - p == 8) {
        if (id & CAN_ERR_FLAG) {
            f->flags |= TA_CAN_ERR;
            id &= 0x1FFFFFFFul;
        } else if (id > 0x1FFFFFFFul) {
            return fail(err, errlen, line, p, "29-bit ID out of range");
        } else {
            f->flags |= TA_CAN_EXT;
        }
    } else if (id > 0x7FFul) {
        return fail(err, errlen, line, p, "11-bit ID above 0x7FF");
    }
    f->id = (uint32_t)id;
    p = q + 1;
    if (*p == 'R' || *p == 'r') {
        f->flags |= TA_CAN_RTR;
        ++p;
        if (*p >= '0' && *p <= '8') {
            f->len = (uint8_t)(*p - '0');
            ++p;
        }
    } else {
        size_t max = 8;
        if (*p == '#') {
            if (hexval(p[1]) < 0) {
                return fail(err, errlen, line, p + 1, "expected the CAN FD flags nibble");
            }
            f->flags |= TA_CAN_FD;
            max = TA_CAN_MAX_LEN;
            p += 2;
        }
        {
            /* local copies: stores into f->data may alias the line, which would reload all */
            size_t len = 0;
            for (;;) {
                const int hi = hexval(p[0]);
                int lo;
                if (hi < 0) {
                    if (*p == '.') {
                        ++p;
                        continue;
                    }
                    break;
                }
                lo = hexval(p[1]);
                if (lo < 0) {
                    f->len = (uint8_t)len;
                    return fail(err, errlen, line, p + 1, "odd number of hex digits in the data");
                }
                if (len >= max) {
                    f->len = (uint8_t)len;
                    return fail(err, errlen, line, p, "too many data bytes");
                }
                f->data[len++] = (uint8_t)(hi * 16 + lo);
                p += 2;
            }
            f->len = (uint8_t)len;
        }
        if (*p == '_' && f->len == 8 && !(f->flags & TA_CAN_FD) && hexval(p[1]) >= 9) {
            p += 2; /* len8_dlc: DLC 9..15 of an 8-byte classic frame */
        }
    }
    while (*p == ' ' || *p == '\t') {
        ++p;
    }
    if ((*p == 'R' || *p == 'T') && (p[1] == '\0' || p[1] == '\n' || p[1] == '\r' || p[1] == ' ')) {
        ++p; /* python-can's direction field: received or transmitted */
    }
    while (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n') {
        ++p;
    }
    if (*p != '\0') {
        return fail(err, errlen, line, p, "unexpected character after the frame");
    }
    return 1;
}

int ta_candump_format(char *buf, size_t cap, int64_t t_us, const char *iface, const ta_can_frame *f)
{
    int n, i;
    unsigned long id = f->id;
    if (f->flags & TA_CAN_ERR) {
        id |= CAN_ERR_FLAG;
    }
    n = snprintf(buf, cap, (f->flags & (TA_CAN_EXT | TA_CAN_ERR)) ? "(%lld.%06lld) %s %08lX#"
                                                                  : "(%lld.%06lld) %s %03lX#",
                 (long long)(t_us / 1000000), (long long)(t_us % 1000000), iface, id);
    if (n < 0 || (size_t)n >= cap) {
        return -1;
    }
    if (f->flags & TA_CAN_RTR) { /* a remote request's DLC, as candump writes it: R<dlc> */
        n += f->len > 0 ? snprintf(buf + n, cap - (size_t)n, "R%u", (unsigned)(f->len > 8 ? 8 : f->len))
                        : snprintf(buf + n, cap - (size_t)n, "R");
    } else {
        if (f->flags & TA_CAN_FD) {
            n += snprintf(buf + n, cap - (size_t)n, "#0");
        }
        for (i = 0; i < f->len && (size_t)n < cap; ++i) {
            n += snprintf(buf + n, cap - (size_t)n, "%02X", f->data[i]);
        }
    }
    if ((size_t)n + 2 > cap) {
        return -1;
    }
    buf[n++] = '\n';
    buf[n] = '\0';
    return n;
}
