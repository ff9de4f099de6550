#include "persist.h"

#include <errno.h>
#include <fcntl.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "config_file.h"

#define BLOB_MAX 8192

int ta_state_save(const char *path, const ta_filter *f, char *err, size_t errlen)
{
    static uint8_t blob[BLOB_MAX];
    char tmp[4096], dir[4096];
    const size_t n = ta_save(f, blob, sizeof blob);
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

int ta_state_load(const char *path, const ta_config *cfg, ta_filter *f, char *why, size_t len)
{
    static uint8_t blob[BLOB_MAX + 1];
    static ta_filter trial;
    size_t n = 0;
    ta_status st;
    int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        if (errno == ENOENT) {
            return 0;
        }
        snprintf(why, len, "cannot read: %s", strerror(errno));
        return -1;
    }
    for (;;) {
        const ssize_t r = read(fd, blob + n, sizeof blob - n);
        if (r < 0 && errno == EINTR) {
            continue;
        }
        if (r < 0) {
            snprintf(why, len, "read: %s", strerror(errno));
            close(fd);
            return -1;
        }
        if (r == 0 || (n += (size_t)r) == sizeof blob) {
            break;
        }
    }
    close(fd);
    if (n > ta_blob_size()) {
        snprintf(why, len, "%zu bytes, a state is %zu: not a twinalign state file", n, ta_blob_size());
        return -1;
    }
    st = ta_restore(&trial, blob, n);
    switch (st) {
    case TA_OK:
        break;
    case TA_ERR_BLOB_SIZE:
        snprintf(why, len, "truncated (%zu of %zu bytes)", n, ta_blob_size());
        return -1;
    case TA_ERR_BLOB_CRC:
        snprintf(why, len, "corrupt (CRC-32 mismatch)");
        return -1;
    default:
        snprintf(why, len, "not a state of this build (magic, version, scalar type or content)");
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
