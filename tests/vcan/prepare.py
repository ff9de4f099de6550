"""Captures and offline references for the vcan end-to-end runs (tests/vcan/scenarios.sh).

Made on the host before the VM boots (Python is slow under software emulation): the paper
drive (seed 3) and its capture; the first 300 s time-scaled for a 3x replay; 70 s at 1x with
INS2 silent from 30 to 35 s, cut at 45 s and 46 s around an interface down/up; 4 s for the
python-can tools; the whole 600 s with faults injected (twinalign-faults: 10 % loss, duplicates,
reordering within 5 ms, bit flips and NaN-coded values over 100..400 s, INS2 silent 5 s at 300 s,
INS1's time tags 10 s ahead from 590 s on),
time-scaled for a 3x replay; the first 120 s as two SBG units send them (twinalign-ins2can
--profile1 sbg --profile2 sbg, INS2 at ID offset 0x200) for a 1x replay; the first 120 s as an
Xsens INS1 and an OxTS INS2 (100 Hz) send them, for a 1x replay; the car_swing drive (seed 3)
with INS2 a raw MEMS IMU (transfer alignment: INS1 at 10 Hz, 15 ms late, the IMU's IMU2_A/IMU2_B
at 100 Hz), 100 s for a 1x replay; and `twinalign --log` on each, the offline results the daemon
must match.
Usage: prepare.py OUT_DIR
"""

import subprocess
import sys
from pathlib import Path

import can

from twinalign import faults, ins2can, scenario, sim

SBG = ("--set", "bus.ins1_profile=sbg", "--set", "bus.ins2_profile=sbg",
       "--set", "bus.ins2_id_offset=0x200")
# Xsens (IDs 0x05-0x76) and OxTS (0x600-0x607) do not overlap: both at their default IDs
MIXED = ("--set", "bus.ins1_profile=xsens", "--set", "bus.ins2_profile=oxts")
IMU = ("--set", "bus.ins2_profile=imu")

ROOT = Path(__file__).resolve().parents[2]
INS2 = range(0x110, 0x116)


def lines_of(path):
    out = []
    for line in path.read_text().splitlines(keepends=True):
        if line.startswith("("):
            t = float(line[1:line.index(")")])
            out.append((t, int(line.split()[2].split("#")[0], 16), line))
    return out


def write(path, rows, scale=1.0, t0=0.0):
    with open(path, "w") as f:
        for t, _, line in rows:
            ts = (t - t0) / scale
            f.write(f"({ts:.6f})" + line[line.index(")") + 1:])


def offline(cap, est, *extra):
    """The final estimate (est) and one row per epoch (est with _all), for row-by-row checks."""
    exe = str(ROOT / "build" / "twinalign")
    subprocess.run([exe, "--log", str(cap), "--out", str(est), "-q", *extra], check=True)
    subprocess.run([exe, "--log", str(cap), "--rate", "0", "-q", "--out",
                    str(est.with_name(est.stem + "_all.csv")), *extra], check=True)


def main(out):
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if not (out / "cap.log").exists():
        sim.write_outputs(sim.simulate(scenario.load("paper"), seed=3), out)
        ins2can.convert(out / "ins1.csv", out / "ins2.csv", out / "cap.log")
    rows = lines_of(out / "cap.log")
    r300 = [r for r in rows if r[0] < 300.0]
    write(out / "cap300.log", r300)
    write(out / "cap300_x3.log", r300, scale=3.0)
    fault = [r for r in rows if r[0] < 70.0 and not (30.0 <= r[0] < 35.0 and r[1] in INS2)]
    write(out / "cap70_fault.log", fault)
    write(out / "cap70_a.log", [r for r in fault if r[0] < 45.0])
    write(out / "cap70_b.log", [r for r in fault if r[0] >= 46.0])
    write(out / "cap4.log", [r for r in rows if r[0] < 4.0])
    # r9 (the daemon in its unit's sandbox): 120 s of the drive at 3x, then the next 30 s
    write(out / "cap120_x3.log", [r for r in rows if r[0] < 120.0], scale=3.0)
    write(out / "cap150_x3.log", [r for r in rows if 120.0 <= r[0] < 150.0], scale=3.0, t0=120.0)
    offline(out / "cap300.log", out / "offline300.csv")
    # the 1x run loses 45..46 s to the interface down/up: its reference skips that second
    write(out / "cap70_ref.log", [r for r in fault if not (45.0 <= r[0] < 46.0)])
    offline(out / "cap70_ref.log", out / "offline70.csv")
    offline(out / "cap4.log", out / "offline4.csv")
    if not (out / "cap600_faults.log").exists():
        msgs = list(can.LogReader(str(out / "cap.log")))
        for i, fault in enumerate(("loss", "duplicate", "reorder", "bitflip", "nan", "outage")):
            msgs = faults.inject(msgs, fault, seed=11 + i)
        msgs = faults.inject(msgs, "jump1", at=590.0)
        with can.Logger(str(out / "cap600_faults.log")) as w:
            for m in msgs:
                w.on_message_received(m)
    write(out / "cap600_faults_x3.log", lines_of(out / "cap600_faults.log"), scale=3.0)
    # with lost frames the epoch timeout decides which epochs complete: the reference replays the
    # 3x capture (its receive times) with the daemon's setting (scenarios.sh, EXTRA)
    offline(out / "cap600_faults_x3.log", out / "offline600f.csv", "--set",
            "bus.epoch_timeout_ms=200")
    if not (out / "cap_sbg.log").exists():
        ins2can.convert(out / "ins1.csv", out / "ins2.csv", out / "cap_sbg.log",
                        profiles=("sbg", "sbg"), id_offsets=(0, 0x200), seed=3)
    write(out / "cap_sbg120.log", [r for r in lines_of(out / "cap_sbg.log") if r[0] < 120.0])
    offline(out / "cap_sbg120.log", out / "offline_sbg120.csv", *SBG)
    if not (out / "cap_mixed.log").exists():
        ins2can.convert(out / "ins1.csv", out / "ins2.csv", out / "cap_mixed.log",
                        profiles=("xsens", "oxts"), seed=3)
    write(out / "cap_mixed120.log", [r for r in lines_of(out / "cap_mixed.log") if r[0] < 120.0])
    offline(out / "cap_mixed120.log", out / "offline_mixed120.csv", *MIXED)
    if not (out / "cap_imu.log").exists():
        from twinalign import transfer_sim
        tx = out / "transfer"
        transfer_sim.write_outputs(transfer_sim.simulate(scenario.load("car_swing"), seed=3), tx)
        ins2can.convert_imu(tx / "ins1.csv", tx / "imu2.csv", out / "cap_imu.log")
    offline(out / "cap_imu.log", out / "offline_imu.csv", *IMU)
    write(out / "cap_imu20.log", [r for r in lines_of(out / "cap_imu.log") if r[0] < 20.0])


if __name__ == "__main__":
    main(sys.argv[1])
