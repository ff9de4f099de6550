#include "persist.h"

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "config_file.h"

#define BLOB_MAX 8192

/* n bytes of blob (0: it could not be serialised) to path, atomically. */
static int write_blob(const char *path, const uint8_t *blob, size_t n, char *err, size_t errlen)
{
    char tmp[4096], dir[4096];
    const char *slash;
    size_t off = 0;
    int fd;
    if (n == 0 || snprintf(tmp, sizeof tmp, "%s.tmp", path) >= (int)sizeof tmp) {
        snprintf(err, errlen, "%s: cannot serialise the state", path);
        return -1;
    }
    fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        snprintf(err, errlen, "%s: %s", tmp, strerror(errno));
        return -1;
    }
    while (off < n) {
        const ssize_t w = write(fd, blob + off, n - off);
        if (w < 0 && errno == EINTR) {
            continue;
        }
        if (w <= 0) {
            snprintf(err, errlen, "%s: write: %s", tmp, strerror(errno));
            close(fd);
            unlink(tmp);
            return -1;
        }
        off += (size_t)w;
    }
    if (fsync(fd) != 0 || close(fd) != 0) {
        snprintf(err, errlen, "%s: fsync: %s", tmp, strerror(errno));
        unlink(tmp);
        return -1;
    }
    if (rename(tmp, path) != 0) {
        snprintf(err, errlen, "rename %s -> %s: %s", tmp, path, strerror(errno));
        unlink(tmp);
        return -1;
    }
    /* the rename itself is durable once the directory is synced */
    slash = strrchr(path, '/');
    if (slash == NULL) {
        strcpy(dir, ".");
    } else {
        const size_t k = slash == path ? 1 : (size_t)(slash - path);
        memcpy(dir, path, k < sizeof dir ? k : sizeof dir - 1);
        dir[k < sizeof dir ? k : sizeof dir - 1] = '\0';
    }
    fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        (void)fsync(fd);
        close(fd);
    }
    return 0;
}

int ta_state_save(const char *path, const ta_filter *f, char *err, size_t errlen)
{
    static uint8_t blob[BLOB_MAX];
    return write_blob(path, blob, ta_save(f, blob, sizeof blob), err, errlen);
}

int ta_tx_state_save(const char *path, const ta_tx *f, char *err, size_t errlen)
{
    static uint8_t blob[BLOB_MAX];
    return write_blob(path, blob, ta_tx_save(f, blob, sizeof blob), err, errlen);
}

/* path into blob (cap bytes at most: one more than a state, to see a longer file). Returns 1
 * with *n set, 0 (no such file) or -1 with why set. */
static int read_blob(const char *path, uint8_t *blob, size_t cap, size_t *n_out, char *why,
                     size_t len)
{
    size_t n = 0;
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        if (errno == ENOENT) {
            return 0;
        }
        snprintf(why, len, "cannot read: %s", strerror(errno));
        return -1;
    }
    for (;;) {
        const ssize_t r = read(fd, blob + n, cap - n);
        if (r < 0 && errno == EINTR) {
            continue;
        }
        if (r < 0) {
            snprintf(why, len, "read: %s", strerror(errno));
            close(fd);
            return -1;
        }
        if (r == 0 || (n += (size_t)r) == cap) {
            break;
        }
    }
    close(fd);
    *n_out = n;
    return 1;
}

/* Why a blob of n bytes (a state is size) was refused with st; 0 when st is TA_OK. */
static int refused(ta_status st, size_t n, size_t size, char *why, size_t len)
{
    switch (st) {
    case TA_OK:
        return 0;
    case TA_ERR_BLOB_SIZE:
        snprintf(why, len, "truncated (%zu of %zu bytes)", n, size);
        return -1;
    case TA_ERR_BLOB_CRC:
        snprintf(why, len, "corrupt (CRC-32 mismatch)");
        return -1;
    default:
        snprintf(why, len, "not a state of this build (magic, version, scalar type or content)");
        return -1;
    }
}

static int too_long(size_t n, size_t size, char *why, size_t len)
{
    if (n > size) {
        snprintf(why, len, "%zu bytes, a state is %zu: not a twinalign state file", n, size);
        return 1;
    }
    return 0;
}

int ta_state_load(const char *path, const ta_config *cfg, ta_filter *f, char *why, size_t len)
{
    static uint8_t blob[BLOB_MAX + 1];
    static ta_filter trial;
    size_t n = 0;
    const int got = read_blob(path, blob, sizeof blob, &n, why, len);
    if (got <= 0) {
        return got;
    }
    if (too_long(n, ta_blob_size(), why, len) ||
        refused(ta_restore(&trial, blob, n), n, ta_blob_size(), why, len) != 0) {
        return -1;
    }
    if (!ta_config_equal(ta_filter_config(&trial), cfg)) {
        snprintf(why, len, "saved with other filter settings (start with --reset to use the new ones "
                           "and discard it, or restore the old settings)");
        return -1;
    }
    *f = trial;
    return 1;
}

int ta_tx_state_load(const char *path, const ta_tx_config *cfg, ta_tx *f, char *why, size_t len)
{
    static uint8_t blob[BLOB_MAX + 1];
    static ta_tx trial;
    size_t n = 0;
    const int got = read_blob(path, blob, sizeof blob, &n, why, len);
    if (got <= 0) {
        return got;
    }
    if (too_long(n, ta_tx_blob_size(), why, len) ||
        refused((ta_status)ta_tx_restore(&trial, blob, n), n, ta_tx_blob_size(), why, len) != 0) {
        return -1;
    }
    if (!ta_tx_config_equal(&trial.cfg, cfg)) {
        snprintf(why, len, "saved with other transfer settings (tx.*; start with --reset to use "
                           "the new ones and discard it, or restore the old settings)");
        return -1;
    }
    *f = trial;
    return 1;
}

int ta_state_read_any(const char *path, ta_filter *f, ta_tx *tx, char *why, size_t len)
{
    static uint8_t blob[BLOB_MAX + 1];
    size_t n = 0;
    const int got = read_blob(path, blob, sizeof blob, &n, why, len);
    ta_status st;
    if (got <= 0) {
        if (got == 0) {
            snprintf(why, len, "no such file");
        }
        return -1;
    }
    if (n >= 4 && memcmp(blob, "TATX", 4) == 0) {
        if (too_long(n, ta_tx_blob_size(), why, len) ||
            refused((ta_status)ta_tx_restore(tx, blob, n), n, ta_tx_blob_size(), why, len) != 0) {
            return -1;
        }
        return 2;
    }
    st = ta_restore(f, blob, n);
    if (too_long(n, ta_blob_size(), why, len) || refused(st, n, ta_blob_size(), why, len) != 0) {
        return -1;
    }
    return 1;
}
