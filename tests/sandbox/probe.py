"""What a process is allowed: run inside a sandbox (tests/sandbox/unit-sandbox) and outside it,
print one JSON object, each probe's outcome "ok" or the errno's name.

  probe.py DIR     (DIR: a directory the process may write, for the file-mode probe)

Every probe is of something an unprivileged process may normally do (a socket of any family,
writable executable memory, its own CPU affinity, setuid to its own uid, a user namespace, ...),
so that a refusal is the sandbox's and not the kernel's permission check. Used by
tests/python/test_sandbox.py on this machine and by the vcan run r9 in the VM.
"""
import ctypes
import errno
import json
import mmap
import os
import socket
import sys

libc = ctypes.CDLL(None, use_errno=True)
libc.mmap.restype = ctypes.c_void_p
libc.mmap.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int, ctypes.c_int, ctypes.c_int,
                      ctypes.c_long]
libc.mprotect.argtypes = [ctypes.c_void_p, ctypes.c_size_t, ctypes.c_int]
CLONE_NEWUSER, CLONE_NEWNET = 0x10000000, 0x40000000
PER_BSD = 0x0006


def outcome(fn):
    try:
        fn()
        return "ok"
    except OSError as e:
        return errno.errorcode.get(e.errno, str(e.errno))


def in_child(fn):
    """fn's outcome in a child process: a namespace it enters must not change the probes after."""
    r, w = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(r)
        os.write(w, outcome(fn).encode())
        os._exit(0)
    os.close(w)
    got = os.read(r, 64).decode()
    os.close(r)
    os.waitpid(pid, 0)
    return got


def check(ret):
    if ret == -1 or ret is None:
        raise OSError(ctypes.get_errno(), "")
    return ret


def sock(family, kind, proto=0):
    socket.socket(family, kind, proto).close()


def wx_mmap():
    mmap.mmap(-1, 4096, prot=mmap.PROT_READ | mmap.PROT_WRITE | mmap.PROT_EXEC).close()


def mprotect_exec():
    addr = libc.mmap(None, 4096, mmap.PROT_READ | mmap.PROT_WRITE,
                     mmap.MAP_PRIVATE | mmap.MAP_ANONYMOUS, -1, 0)
    if addr in (None, ctypes.c_void_p(-1).value):
        raise OSError(ctypes.get_errno(), "mmap")
    check(libc.mprotect(addr, 4096, mmap.PROT_READ | mmap.PROT_EXEC))


def fifo():
    os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(10))
    os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))


def status(key):
    for line in open("/proc/self/status"):
        if line.startswith(key + ":"):
            return line.split()[1]
    return None


def main(d):
    path = os.path.join(d, "probe.file")
    with open(path, "w") as f:
        f.write("x")
    mode = oct(os.stat(path).st_mode & 0o777)
    os.unlink(path)
    out = {
        "socket_inet": outcome(lambda: sock(socket.AF_INET, socket.SOCK_DGRAM)),
        "socket_inet6": outcome(lambda: sock(socket.AF_INET6, socket.SOCK_DGRAM)),
        "socket_unix": outcome(lambda: sock(socket.AF_UNIX, socket.SOCK_DGRAM)),
        "socket_netlink": outcome(lambda: sock(socket.AF_NETLINK, socket.SOCK_RAW)),
        "socket_can": outcome(lambda: sock(socket.AF_CAN, socket.SOCK_RAW, socket.CAN_RAW)),
        "mmap_wx": outcome(wx_mmap),
        "mprotect_exec": outcome(mprotect_exec),
        "unshare_user": in_child(lambda: check(libc.unshare(CLONE_NEWUSER))),
        "unshare_net": in_child(lambda: check(libc.unshare(CLONE_NEWNET))),
        "setuid_self": outcome(lambda: os.setuid(os.getuid())),
        "sched_setaffinity": outcome(lambda: os.sched_setaffinity(0, os.sched_getaffinity(0))),
        "personality_bsd": in_child(lambda: check(libc.personality(PER_BSD))),
        "sched_fifo": outcome(fifo),
        "mlockall": outcome(lambda: check(libc.mlockall(1)) and None),
        "uid": os.getuid(),
        "file_mode": mode,
        "cap_bounding": status("CapBnd"),
        "cap_effective": status("CapEff"),
        "no_new_privs": status("NoNewPrivs"),
        "seccomp": status("Seccomp"),
    }
    print(json.dumps(out, indent=1, sort_keys=True))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
