"""Checks of the ECU library (run after every ECU build; a failed check fails the build).

  symbols: nm finds no heap (malloc/calloc/realloc/free), no stdio, and nothing undefined
           outside libm, libgcc's helpers and memset/memcpy;
  stack:   worst-case stack of every public entry point from GCC's call graph
           (-fcallgraph-info=su), at most --stack-limit bytes (no recursion allowed); an
           indirect call reaches any of the bus layer's plugged-in parts (PLUGGED);
  size:    flash (text + rodata + data) of the library, and of what a firmware keeping every
           public function links of it (--map of ecu/size_probe.c, linked with --gc-sections);
           the firmware table (--firmware NAME=MAP): what each firmware links of libtwinalign,
           libm and libgcc, and whether a float firmware links double-precision code (it fails);
           RAM (data + bss + the caller's ta_filter, or ta_bus).

Usage: check_lib.py --nm NM --size SIZE --lib LIB --objdir DIR --probe PROBE.o --header H...
                    [--map PROBE.map] [--tx-map PROBE_TX.map] [--firmware NAME=MAP ...]
"""

import argparse
import re
import subprocess
import sys
from pathlib import Path

LIBM = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sqrt", "floor", "fabs", "sincos",
        "fmod", "exp", "log", "pow", "hypot", "round", "lround"}
ALLOWED = {"memset", "memcpy", "memmove"} | LIBM | {f + "f" for f in LIBM}
LIBGCC = re.compile(r"^(__aeabi_|__gnu_|__gcc_|__udivmod|__divdi|__moddi|__umoddi|__udivdi|__clz|__ctz)")
EXTERNAL_ALLOWANCE = 256    # bytes assumed for a call into libm/libgcc (not analysed here)
# The bus layer reaches its optional parts through pointers an attach call sets (bus_internal.h,
# vendor.h): an indirect call in a file on the left may reach any function on the right (and,
# for the host's step hook, the external allowance as well), so the worst case holds whatever
# a firmware attaches.
PLUGGED = [
    (r"bus/bus\.c$", r"bus/transfer_feed\.c:imu$|bus/vendor_groups\.c:groups_(take|expire)$"),
    (r"bus/epoch\.c$", r"bus/transfer_feed\.c:master$|bus/guide_feed\.c:step$"),
    (r"bus/outputs\.c$", r"bus/transfer_feed\.c:(estimate|attitude)$|bus/guide_feed\.c:values$"),
    (r"bus/vendor_groups\.c$", r"vendor/(sbg|xsens|oxts)\.c:(decode|validity)$"),
]


def symbols(nm, lib):
    out = subprocess.run([nm, lib], capture_output=True, text=True, check=True).stdout
    defined, undefined = set(), set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[0] == "U":
            undefined.add(parts[1])
        elif len(parts) == 3:
            defined.add(parts[2])
    return defined, undefined - defined


def call_graph(objdir):
    nodes, edges, indirect = {}, {}, []
    for ci in Path(objdir).rglob("*.ci"):
        text = ci.read_text()
        for m in re.finditer(r'node: \{ title: "([^"]+)" label: "[^"]*?\\n[^"]*?\\n(\d+) bytes \(([^)]*)\)', text):
            nodes[m.group(1)] = (int(m.group(2)), m.group(3))
        for m in re.finditer(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"'
                             r'(?: label: "([^":]+))?', text):
            edges.setdefault(m.group(1), set()).add(m.group(2))
            if m.group(2) == "__indirect_call":
                indirect.append((m.group(1), m.group(3) or ""))
    unresolved = []
    for caller, site in indirect:
        known = [targets for where, targets in PLUGGED if re.search(where, site)]
        if not known:
            unresolved.append(f"{caller} ({site})")
        for targets in known:
            edges[caller] |= {n for n in nodes if re.search(targets, n)}
    return nodes, edges, unresolved


def worst(fn, nodes, edges, path=()):
    if fn in path:
        raise RecursionError(" -> ".join(path + (fn,)))
    own = nodes[fn][0] if fn in nodes else EXTERNAL_ALLOWANCE
    callees = [worst(c, nodes, edges, path + (fn,)) for c in edges.get(fn, ())] if fn in nodes else []
    return own + max([0] + callees)


def public_entry_points(header):
    text = Path(header).read_text()
    return sorted(set(re.findall(r"^\S.*?\b(ta_\w+)\(", text, re.M)))


def main():
    ap = argparse.ArgumentParser()
    for a in ("--nm", "--size", "--lib", "--objdir", "--probe"):
        ap.add_argument(a, required=True)
    ap.add_argument("--header", required=True, action="append", help="public header (repeatable)")
    ap.add_argument("--map", help="map file of the size probe firmware")
    ap.add_argument("--tx-map", help="map file of the transfer-alignment size probe firmware")
    ap.add_argument("--firmware", action="append", default=[], metavar="NAME=MAP",
                    help="a firmware's map file for the size table (repeatable)")
    ap.add_argument("--stack-limit", type=int, default=2048)
    ap.add_argument("--name", default="ECU")
    args = ap.parse_args()
    ok = True

    defined, undefined = symbols(args.nm, args.lib)
    bad = sorted(s for s in undefined if s not in ALLOWED and not LIBGCC.match(s))
    heap = sorted(s for s in undefined | defined if s in {"malloc", "calloc", "realloc", "free"})
    print(f"{args.name}: undefined symbols: {' '.join(sorted(undefined)) or 'none'}")
    if bad or heap:
        print(f"{args.name}: FAIL: not allowed in the ECU library: {' '.join(bad + heap)}")
        ok = False

    nodes, edges, unresolved = call_graph(args.objdir)
    if not nodes:
        print(f"{args.name}: FAIL: no call graph (.ci) files under {args.objdir}")
        return 1
    if unresolved:
        print(f"{args.name}: FAIL: indirect calls whose targets PLUGGED does not name: "
              f"{' '.join(sorted(set(unresolved)))}")
        ok = False
    print(f"{args.name}: worst-case stack per public entry point (bytes; calls into libm/libgcc "
          f"counted as {EXTERNAL_ALLOWANCE}):")
    public = sorted(set().union(*(public_entry_points(h) for h in args.header)))
    for fn in public:
        if fn not in nodes:
            continue
        try:
            w = worst(fn, nodes, edges)
        except RecursionError as e:
            print(f"  {fn}: FAIL: recursion {e}")
            ok = False
            continue
        dyn = " (dynamic frame)" if "dynamic" in nodes[fn][1] and "bounded" not in nodes[fn][1] else ""
        flag = "" if w <= args.stack_limit else f"  FAIL: above {args.stack_limit}"
        ok &= w <= args.stack_limit and not dyn
        print(f"  {fn:24s} {w:6d}{dyn}{flag}")

    out = subprocess.run([args.size, "-t", args.lib], capture_output=True, text=True, check=True).stdout
    total = out.strip().splitlines()[-1].split()
    text, data, bss = int(total[0]), int(total[1]), int(total[2])
    probe = subprocess.run([args.nm, "-S", args.probe], capture_output=True, text=True, check=True).stdout
    m = re.search(r"^\w+ (\w+) \w ta_probe_filter$", probe, re.M)
    filt = int(m.group(1), 16) if m else 0
    m = re.search(r"^\w+ (\w+) \w ta_probe_bus$", probe, re.M)
    whole = int(m.group(1), 16) if m else 0
    m = re.search(r"^\w+ (\w+) \w ta_probe_tx$", probe, re.M)
    tx = int(m.group(1), 16) if m else 0
    m = re.search(r"^\w+ (\w+) \w ta_probe_guide$", probe, re.M)
    guide = int(m.group(1), 16) if m else 0
    print(f"{args.name}: RAM of the guide (ta_guide, include/twinalign/guide.h): {guide} bytes")
    print(f"{args.name}: flash {text + data} bytes (text+rodata {text}, data {data}); "
          f"RAM {data + bss + filt} bytes with the filter alone (data {data}, bss {bss}, "
          f"ta_filter {filt}), {data + bss + whole} with the bus layer (ta_bus {whole})")
    if args.map:
        kept, missing = linked_size(args.map, Path(args.lib).name, public)
        print(f"{args.name}: flash linked into a firmware that keeps every public function "
              f"(--gc-sections): {kept} bytes")
        if missing:
            print(f"{args.name}: FAIL: public functions missing from ecu/size_probe.c: "
                  f"{' '.join(missing)}")
            ok = False
    if args.tx_map:
        tx_public = [fn for fn in public if fn.startswith("ta_tx_")]
        kept, missing = linked_size(args.tx_map, Path(args.lib).name, tx_public)
        print(f"{args.name}: transfer alignment alone (ecu/size_probe_tx.c): flash linked "
              f"{kept} bytes, RAM ta_tx {tx} bytes")
        if missing:
            print(f"{args.name}: FAIL: transfer functions missing from ecu/size_probe_tx.c: "
                  f"{' '.join(missing)}")
            ok = False
    if args.firmware:
        print(f"{args.name}: firmware sizes (bytes of flash linked with --gc-sections: "
              f"text, rodata, data):")
        print(f"  {'firmware':16s} {'twinalign':>9s} {'libm':>6s} {'libgcc':>6s} {'total':>6s}"
              f" {'KiB':>5s}  double-precision code linked")
        for spec in args.firmware:
            name, path = spec.split("=", 1)
            by_lib, doubles = firmware_size(path)
            lib, libm, libgcc = (by_lib.get(k, 0) for k in (Path(args.lib).name, "libm.a",
                                                              "libgcc.a"))
            total = lib + libm + libgcc
            shown = ("its scalar type" if args.name == "double" and doubles
                     else " ".join(doubles) or "none")
            print(f"  {name:16s} {lib:9d} {libm:6d} {libgcc:6d} {total:6d} {total / 1024:5.1f}"
                  f"  {shown}")
            if args.name == "float" and doubles:
                print(f"{args.name}: FAIL: firmware {name} links double-precision code: "
                      f"{' '.join(doubles)}")
                ok = False
    return 0 if ok else 1


# libgcc's double-precision objects (_arm_muldf3.o, _fixunsdfdi.o, ...) and libm's double
# functions (lib_a-s_round.o; the float ones are sf_, ef_, kf_)
DOUBLE_CODE = re.compile(r"^(_arm_\w*df\w*|_\w*df\w*|lib_a-[sek]_\w+)\.o$")


def firmware_size(map_path):
    """Bytes per archive of the sections a firmware's link kept, and the double-precision
    objects among them. Long section names wrap onto the next line in a GNU ld map."""
    text = Path(map_path).read_text()
    text = text[text.index("Linker script and memory map"):]
    text = re.sub(r"^( \.\S+)\n\s+", r"\1 ", text, flags=re.M)
    by_lib, doubles = {}, set()
    pat = re.compile(r"^ \.(?:text|rodata|data)\S*\s+0x([0-9a-f]+)\s+0x([0-9a-f]+)\s+(\S+)$", re.M)
    for m in pat.finditer(text):
        addr, size, where = int(m.group(1), 16), int(m.group(2), 16), m.group(3)
        a = re.search(r"([^/]+\.a)\(([^)]+)\)$", where)
        if addr == 0 or size == 0 or not a:
            continue
        by_lib[a.group(1)] = by_lib.get(a.group(1), 0) + size
        if a.group(1) in ("libm.a", "libgcc.a") and DOUBLE_CODE.match(a.group(2)):
            if a.group(2) != "lib_a-s_lib_ver.o":     # libm's version word, no arithmetic
                doubles.add(a.group(2)[:-2])
    return by_lib, sorted(doubles)


def linked_size(map_path, lib_name, public):
    """Bytes of lib_name's input sections kept in the link, and public functions not kept."""
    text = Path(map_path).read_text()
    text = text[text.index("Linker script and memory map"):]
    size = 0
    kept = set()
    pat = re.compile(r"^ (\.(?:text|rodata|data)\S*)\s+0x[0-9a-f]+\s+0x([0-9a-f]+)\s+\S*"
                     + re.escape(lib_name) + r"\(", re.M)
    for m in pat.finditer(text):
        size += int(m.group(2), 16)
        if m.group(1).startswith(".text."):
            kept.add(m.group(1)[len(".text."):])
    return size, sorted(set(public) - kept)


if __name__ == "__main__":
    sys.exit(main())
