"""Seed corpora for the libFuzzer harnesses, from the simulator (tests/fuzz/run calls it).

usage: make_corpus.py BUILD_DIR OUT_DIR   (BUILD_DIR holds the release twinalign, for a state)
Writes OUT_DIR/<harness>/seed-*: the paper drive's first seconds as CSV rows, as a candump
capture, as bus records (fuzz_bus's format), state blobs of short calibrations (dual-INS and
transfer), and the printed configuration."""

import struct
import subprocess
import sys
import tempfile
from pathlib import Path

from twinalign import ins2can, scenario, sim


def write(d, name, data):
    d.mkdir(parents=True, exist_ok=True)
    (d / name).write_bytes(data if isinstance(data, bytes) else data.encode())


def bus_records(capture_lines):
    """fuzz_bus records: id selector, len/flags, 16-bit receive step [us], mode, 8 data bytes."""
    out, last = bytearray(), None
    for line in capture_lines:
        ts, _, frame = line.split()[:3]
        t = int(round(float(ts.strip("()")) * 1e6))
        cid, data = frame.split("#")
        cid = int(cid, 16)
        ins, msg = (0, cid - 0x100) if cid < 0x110 else (1, cid - 0x110)
        dt = 0 if last is None else min(t - last, 0xFFFF)
        last = t
        out += bytes([ins << 3 | msg, 0]) + struct.pack("<H", dt) + b"\0" + bytes.fromhex(data)
    return bytes(out)


# what ta_bus_rx_ids gives fuzz_bus for SBG on both INSs (INS2 at offset 0x1000): INS1's IDs,
# then INS2's, in dbc/vendor/sbg.dbc's order
SBG_IDS = [0x100, 0x102, 0x110, 0x111, 0x130, 0x131, 0x132, 0x134, 0x135, 0x137]


def imu_records(capture_lines):
    """fuzz_bus input for transfer alignment (header bit 6: INS2 a raw IMU at offset 0x1000):
    ta_bus_rx_ids gives INS1's six IDs, then IMU2_A and IMU2_B."""
    ids = [0x100 + k for k in range(6)] + [0x118, 0x119]
    out, last = bytearray([0x40]), None
    for line in capture_lines:
        ts, _, frame = line.split()[:3]
        t = int(round(float(ts.strip("()")) * 1e6))
        cid, data = frame.split("#")
        dt = 0 if last is None else min(t - last, 0xFFFF)
        last = t
        out += bytes([ids.index(int(cid, 16)), 0]) + struct.pack("<H", dt) + b"\0" + bytes.fromhex(data)
    return bytes(out)


def vendor_records(capture_lines, ids, off2, profiles):
    """fuzz_bus input for vendor profiles: the header byte (profiles), then records whose id
    selector is the index into ta_bus_rx_ids's list (INS1's IDs, then INS2's)."""
    out, last = bytearray([profiles]), None
    for line in capture_lines:
        ts, _, frame = line.split()[:3]
        t = int(round(float(ts.strip("()")) * 1e6))
        cid, data = frame.split("#")
        cid = int(cid, 16)
        ins = 1 if cid >= off2 else 0
        idx = ids.index(cid - (off2 if ins else 0))
        payload = bytes.fromhex(data)
        dt = 0 if last is None else min(t - last, 0xFFFF)
        last = t
        sel = ins * len(ids) + idx
        flags = 0 if len(payload) == 8 else 8 | len(payload)
        out += bytes([sel, flags]) + struct.pack("<H", dt) + b"\0" + payload.ljust(8, b"\0")
    return bytes(out)


def main():
    build, out = Path(sys.argv[1]), Path(sys.argv[2])
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        sim.write_outputs(sim.simulate(scenario.load("paper"), seed=1), tmp)
        for name in ("ins1", "ins2"):
            lines = (tmp / f"{name}.csv").read_text().splitlines()
            (tmp / f"{name}_s.csv").write_text("\n".join(lines[:801]) + "\n")
        csv = (tmp / "ins1_s.csv").read_text().splitlines()
        write(out / "fuzz_csv", "seed-rows", "\n".join(csv[:60]) + "\n")
        write(out / "fuzz_csv", "seed-header", csv[0] + "\n")
        ins2can.convert(tmp / "ins1_s.csv", tmp / "ins2_s.csv", tmp / "cap.log")
        cap = (tmp / "cap.log").read_text().splitlines()
        for i in range(0, 120, 6):
            write(out / "fuzz_candump", f"seed-{i:03d}", cap[i] + "\n")
        write(out / "fuzz_candump", "seed-fd", "(1.000000) can0 123##1001122334455667788\n")
        write(out / "fuzz_candump", "seed-err", "(1.000000) can0 20000080#0000000000000000\n")
        write(out / "fuzz_bus", "seed-drive", bus_records(cap[:3000]))
        write(out / "fuzz_bus", "seed-short", bus_records(cap[:60]))
        ins2can.convert(tmp / "ins1_s.csv", tmp / "ins2_s.csv", tmp / "sbg.log",
                        profiles=("sbg", "sbg"), id_offsets=(0, 0x200))
        sbg = (tmp / "sbg.log").read_text().splitlines()
        write(out / "fuzz_bus", "seed-sbg", vendor_records(sbg[:3000], SBG_IDS, 0x200, 0x05))
        state = tmp / "s.state"
        subprocess.run([str(build / "twinalign"), "--ins1", str(tmp / "ins1_s.csv"), "--ins2",
                        str(tmp / "ins2_s.csv"), "--out", str(tmp / "e.csv"), "-q",
                        "--state-out", str(state)], check=True)
        write(out / "fuzz_restore", "seed-state", b"\x00" + state.read_bytes())
        write(out / "fuzz_restore", "seed-state-crc", b"\x01" + state.read_bytes())
        printed = subprocess.run([str(build / "twinalign"), "--print-config"], check=True,
                                 capture_output=True, text=True).stdout
        write(out / "fuzz_config", "seed-printed", printed)
        write(out / "fuzz_config", "seed-short", "model = paper\nrate_hz = 5\nmax_gap_s = 0.5\n")
        write(out / "fuzz_step", "seed-plain", b"\x00\x00\x00" * 40)
        write(out / "fuzz_step", "seed-time", b"\x03\x20\x10" + struct.pack("<q", 5000) * 17)
        write(out / "fuzz_step", "seed-value", b"\x04\x06\x05" + struct.pack("<d", 1.0) * 6)
        from twinalign import transfer_sim
        transfer_sim.write_outputs(transfer_sim.simulate(scenario.load("car_swing"), seed=1), tmp / "tx")
        ins2can.convert_imu(tmp / "tx" / "ins1.csv", tmp / "tx" / "imu2.csv", tmp / "imu.log")
        write(out / "fuzz_bus", "seed-imu", imu_records((tmp / "imu.log").read_text().splitlines()[:1500]))
        txs = tmp / "tx.state"
        subprocess.run([str(build / "twinalign"), "--ins1", str(tmp / "tx" / "ins1.csv"), "--imu2",
                        str(tmp / "tx" / "imu2.csv"), "--out", str(tmp / "tx.csv"), "-q",
                        "--state-out", str(txs)], check=True)
        write(out / "fuzz_restore", "seed-tx-state", b"\x02" + txs.read_bytes())
        write(out / "fuzz_restore", "seed-tx-state-crc", b"\x03" + txs.read_bytes())
        write(out / "fuzz_transfer", "seed-drive", b"\x00" + b"\x00\x00\x1f" * 100)
        write(out / "fuzz_transfer", "seed-value", b"\x00" + b"\x00\x00\x1f" * 20 +
              b"\x04\x06\x00" + struct.pack("<d", 1.0))


if __name__ == "__main__":
    main()
