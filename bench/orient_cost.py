"""The coarse orientation stage's cost (transfer/orient.c): callgrind's inclusive instructions
of ta_tx_orient_record (every INS1 record while the stage searches) and ta_tx_orient_solve
(ta_wahba: two per solve), from a callgrind profile of a run on a slave turned
90 deg in yaw. Usage: orient_cost.py CALLGRIND_OUT RECORDS_SEARCHED"""

import re
import sys


def inclusive(path):
    """{function: (inclusive instructions, calls)} from a callgrind out file (cfn/calls lines)."""
    names, calls, incl = {}, {}, {}
    cfn = pending = None
    for line in open(path):
        m = re.match(r"(c?fn)=\((\d+)\)(?: (.*))?", line)
        if m:
            kind, ident, name = m.groups()
            if name:
                names[ident] = name.strip()
            if kind == "cfn":    # a fn= line only names its function (the id map)
                cfn = names.get(ident)
            continue
        m = re.match(r"calls=(\d+)", line)
        if m:
            pending = int(m.group(1))
            continue
        m = re.match(r"[+-]?\d+ (\d+)", line)
        if m and pending is not None:    # the cost line after calls= is the call's inclusive cost
            calls[cfn] = calls.get(cfn, 0) + pending
            incl[cfn] = incl.get(cfn, 0) + int(m.group(1))
            pending = None
    return {k: (incl[k], calls[k]) for k in incl}


def main():
    prof, searched = sys.argv[1], int(sys.argv[2])
    c = inclusive(prof)
    rec, n_rec = c.get("ta_tx_orient_record", (0, 0))
    sol, n_sol = c.get("ta_tx_orient_solve", (0, 0))
    wah, n_wah = c.get("ta_wahba", (0, 0))
    # ta_tx_orient_solve is called after every served record and returns at once unless a solve
    # is due (at most once a second); once found, ta_tx_orient_record returns at once too
    print(f"  orientation stage: {(rec + sol) / max(1, searched):,.0f} instructions per INS1 "
          f"record over the {searched} it searched (pairing {rec / max(1, searched):,.0f}; "
          f"ta_tx_orient_solve {sol:,} in all over {n_sol:,} calls, each sample's check included, "
          f"{n_wah // 2} solve(s) of two Wahba solutions of {wah / max(1, n_wah):,.0f})")

if __name__ == "__main__":
    main()
