#include "socketcan.h"

#include <errno.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <stdio.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

int64_t ta_mono_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

static int64_t real_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

int ta_sock_open(const char *iface, const ta_bus_config *bus, char *err, size_t errlen)
{
    struct can_filter flt[TA_BUS_MAX_RX_IDS];
    uint32_t ids[TA_BUS_MAX_RX_IDS];
    const int extended = bus->extended, n = ta_bus_rx_ids(bus, ids);
    struct sockaddr_can addr;
    const int on = 1;
    can_err_mask_t emask = CAN_ERR_MASK;
    struct ifreq ifr;
    int fd, i, saved;
    if (strlen(iface) >= IFNAMSIZ) {
        snprintf(err, errlen, "%s: interface name too long", iface);
        errno = EINVAL;
        return -1;
    }
    fd = socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
    if (fd < 0) {
        snprintf(err, errlen, "socket(PF_CAN, SOCK_RAW, CAN_RAW): %s%s", strerror(errno),
                 errno == EAFNOSUPPORT ? " (no CAN support in this kernel: modprobe can-raw?)" : "");
        return -1;
    }
    /* the index asked of the CAN socket itself: if_nametoindex would open a socket of another
     * family (AF_UNIX, then AF_INET), which the systemd unit does not allow (dist/) */
    memset(&ifr, 0, sizeof ifr);
    memcpy(ifr.ifr_name, iface, strlen(iface));
    if (ioctl(fd, SIOCGIFINDEX, &ifr) != 0) {
        snprintf(err, errlen, "%s: no such interface: %s", iface, strerror(errno));
        goto fail;
    }
    for (i = 0; i < n; ++i) {
        struct can_filter *p = &flt[i];
        p->can_id = ids[i];
        if (extended) {
            p->can_id |= CAN_EFF_FLAG;
            p->can_mask = CAN_EFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;
        } else {
            p->can_mask = CAN_SFF_MASK | CAN_EFF_FLAG | CAN_RTR_FLAG;
        }
    }
    if (setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, flt, (socklen_t)(n * (int)sizeof flt[0])) != 0 ||
        setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &emask, sizeof emask) != 0 ||
        setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) != 0) {
        snprintf(err, errlen, "%s: setsockopt: %s", iface, strerror(errno));
        goto fail;
    }
    (void)setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on); /* fine if absent */
    {
        /* room for bursts (a slow moment of the host must not cost frames): up to rmem_max */
        const int rcvbuf = 1 << 20;
        (void)setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
    }
    memset(&addr, 0, sizeof addr);
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (bind(fd, (struct sockaddr *)&addr, sizeof addr) != 0) {
        snprintf(err, errlen, "%s: bind: %s", iface, strerror(errno));
        goto fail;
    }
    return fd;
fail:
    saved = errno;
    close(fd);
    errno = saved;
    return -1;
}

int ta_sock_recv(int fd, ta_can_frame *f, int64_t *rx_us)
{
    struct canfd_frame cf;
    struct iovec iov = {&cf, sizeof cf};
    char ctrl[CMSG_SPACE(sizeof(struct timespec))];
    struct msghdr msg;
    struct cmsghdr *c;
    ssize_t n;
    int64_t stamp = 0;
    memset(&msg, 0, sizeof msg);
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = ctrl;
    msg.msg_controllen = sizeof ctrl;
    n = recvmsg(fd, &msg, MSG_DONTWAIT);
    if (n < 0) {
        return errno == EAGAIN || errno == EWOULDBLOCK ? 0 : -1;
    }
    for (c = CMSG_FIRSTHDR(&msg); c != NULL; c = CMSG_NXTHDR(&msg, c)) {
        if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
            struct timespec ts;
            memcpy(&ts, CMSG_DATA(c), sizeof ts);
            stamp = (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
        }
    }
    {
        /* the kernel stamps on CLOCK_REALTIME; the bus layer wants a clock that never jumps */
        const int64_t mono = ta_mono_us();
        int64_t t = stamp != 0 ? stamp - (real_us() - mono) : mono;
        *rx_us = t > mono ? mono : t;
    }
    memset(f, 0, sizeof *f);
    f->flags = (uint8_t)(((cf.can_id & CAN_EFF_FLAG) ? TA_CAN_EXT : 0u) |
                         ((cf.can_id & CAN_RTR_FLAG) ? TA_CAN_RTR : 0u) |
                         ((cf.can_id & CAN_ERR_FLAG) ? TA_CAN_ERR : 0u) |
                         (n == (ssize_t)CANFD_MTU ? TA_CAN_FD : 0u));
    f->id = cf.can_id & ((cf.can_id & CAN_EFF_FLAG) ? CAN_EFF_MASK : CAN_SFF_MASK);
    if (cf.can_id & CAN_ERR_FLAG) {
        f->id = cf.can_id & CAN_ERR_MASK;
    }
    f->len = cf.len > TA_CAN_MAX_LEN ? TA_CAN_MAX_LEN : cf.len;
    memcpy(f->data, cf.data, f->len);
    return 1;
}

int ta_sock_send(int fd, const ta_can_frame *f)
{
    struct can_frame cf;
    ssize_t n;
    memset(&cf, 0, sizeof cf);
    cf.can_id = f->id | ((f->flags & TA_CAN_EXT) ? CAN_EFF_FLAG : 0u);
    cf.can_dlc = f->len > 8 ? 8 : f->len;
    memcpy(cf.data, f->data, cf.can_dlc);
    n = write(fd, &cf, sizeof cf);
    return n == (ssize_t)sizeof cf ? 0 : -1;
}

int ta_iface_up(int fd, const char *iface)
{
    struct ifreq ifr;
    int own = -1, up = 0;
    if (strlen(iface) >= IFNAMSIZ) {
        return 0;
    }
    if (fd < 0) {
        /* any socket answers SIOCGIFFLAGS: a CAN one, the only family the unit allows */
        own = fd = socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
        if (fd < 0) {
            return 1;  /* cannot ask: ta_sock_open will say why (no CAN in the kernel, ...) */
        }
    }
    memset(&ifr, 0, sizeof ifr);
    memcpy(ifr.ifr_name, iface, strlen(iface));
    if (ioctl(fd, SIOCGIFFLAGS, &ifr) == 0) {
        up = (ifr.ifr_flags & IFF_UP) && (ifr.ifr_flags & IFF_RUNNING);
    }
    if (own >= 0) {
        close(own);
    }
    return up;
}

const char *ta_can_error_str(const ta_can_frame *f, char *buf, size_t len)
{
    const uint32_t c = f->id;
    snprintf(buf, len, "%s%s%s%s%s%s%s", (c & CAN_ERR_BUSOFF) ? "bus-off " : "",
             (c & CAN_ERR_CRTL) ? "controller " : "", (c & CAN_ERR_PROT) ? "protocol " : "",
             (c & CAN_ERR_TX_TIMEOUT) ? "tx-timeout " : "", (c & CAN_ERR_ACK) ? "no-ack " : "",
             (c & CAN_ERR_BUSERROR) ? "bus-error " : "", (c & CAN_ERR_RESTARTED) ? "restarted " : "");
    if (buf[0] == '\0') {
        snprintf(buf, len, "class 0x%X", (unsigned)c);
    } else {
        buf[strlen(buf) - 1] = '\0';
    }
    return buf;
}
