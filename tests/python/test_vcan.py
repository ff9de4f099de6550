"""twinalignd end to end on real SocketCAN (vcan0): the live runs of tests/vcan/scenarios.sh,
judged here. The runs happen once per session through tools/vcan-run (directly where the kernel
has vcan, in a virtme-ng VM where it has not); TA_NO_VCAN=1 leaves them out.

r1: 300 s of the paper drive at 3x: accuracy, equal to `twinalign --log`, no output lost,
    status bits. r2: 70 s at 1x with INS2 silent for 5 s, garbage frames on the INS IDs and the
    interface down for 1 s (one candump -D recording through it). r3: r1's traffic with the daemon SIGKILLed half-way and restarted.
r4: twinalign-replay and python-can's logger on the same bus.
r5: the 600 s capture with faults at 3x. r6: two SBG units at 1x. r7: an Xsens INS1 and an
    OxTS INS2 at 1x. r8: transfer alignment, INS2 a raw MEMS IMU, at 1x; r8b: the daemon
    started again on r8's state file, 20 s of the drive. r9: the daemon inside its systemd unit's
    sandbox (tests/sandbox/unit-sandbox), --realtime, stopped and resumed. r1 also has
    twinalign-monitor watching the daemon live under tmux.
"""

import json
import os
import re
import shutil
import subprocess

import numpy as np
import pytest

from twinalign import accuracy, can2est, estimate

ROOT = accuracy.ROOT
pytestmark = pytest.mark.skipif(os.environ.get("TA_NO_VCAN") == "1", reason="TA_NO_VCAN=1")


@pytest.fixture(scope="module")
def runs():
    data, out = ROOT / "build" / "vcan-data", ROOT / "build" / "vcan-out"
    subprocess.run([str(ROOT / ".venv" / "bin" / "python"), str(ROOT / "tests" / "vcan" / "prepare.py"),
                    str(data)], check=True)
    if os.environ.get("TA_VCAN_REUSE") != "1" or not (out / "r8b.notes").exists():
        subprocess.run(["rm", "-rf", str(out)], check=True)
        # sh reads a script as it runs it: run a copy, so that editing the tree cannot change it
        script = data / "scenarios.sh"
        shutil.copy(ROOT / "tests" / "vcan" / "scenarios.sh", script)
        r = subprocess.run([str(ROOT / "tools" / "vcan-run"), "--", "sh", str(script),
                            str(data), str(out)], capture_output=True, text=True,
                           env={**os.environ, "TA_ROOT": str(ROOT)})
        print(r.stdout[-3000:], r.stderr[-3000:])
        assert r.returncode == 0, r.stderr[-2000:]
    return data, out


def notes(out, run):
    d = {}
    for line in (out / f"{run}.notes").read_text().splitlines():
        k, *v = line.split()
        v = v[0] if v else ""
        d.setdefault(k, int(v) if v.lstrip("-").isdigit() else v)
    return d


def matches_offline(res, path):
    """Every output row of the recording against the offline row of the same epoch: the worst
    difference of the angles and sigmas (arcsec), and how many rows were compared."""
    est = estimate.read(path)
    index = {int(round(t * 1000)): i for i, t in enumerate(est["t"])}
    worst, n = 0.0, 0
    for r in res.rows:
        i = index.get(int(round(r["t"] * 1000)))
        assert i is not None, f"an output at t = {r['t']} that no offline epoch has"
        for c in ("dtheta_arcsec", "dgamma_arcsec", "dpsi_arcsec", "sigma_dtheta_arcsec",
                  "sigma_dgamma_arcsec", "sigma_dpsi_arcsec"):
            if c.startswith("sigma") and est[c][i] >= 655.35:
                assert r[c] == 655.35
                continue
            worst = max(worst, abs(r[c] - est[c][i]))
        n += 1
    return worst, n


def final_row(path):
    est = estimate.read(path)
    return np.array([est[c][-1] for c in ("dtheta_arcsec", "dgamma_arcsec", "dpsi_arcsec")])


def last_estimate(res):
    r = res.rows[-1]
    return np.array([r["dtheta_arcsec"], r["dgamma_arcsec"], r["dpsi_arcsec"]])


def truth(data):
    """The simulated misalignment (dtheta, dgamma, dpsi) in arcsec."""
    return estimate.truth_angles(data / "truth.json")


def daemon_summary(out, run):
    text = (out / f"{run}.daemon.log").read_text()
    stopped = [l for l in text.splitlines() if "stopped:" in l]
    assert stopped, text[-2000:]
    return text, stopped[-1]


def count(summary, name):
    return int(re.search(name + r" (\d+)", summary).group(1))


def test_r1_accuracy_offline_equality_nothing_lost(runs):
    data, out = runs
    n = notes(out, "r1")
    assert n["player_exit"] == 0 and n["daemon_exit"] == 0
    text, _ = daemon_summary(out, "r1")
    inner = int(re.findall(r"stop took (\d+) us", text)[-1])
    print(f"\nr1: SIGTERM to exit {n['stop_ms']} ms seen by the shell, {inner / 1000:.1f} ms in the "
          f"daemon (state saved){' (software-emulated VM)' if n['in_vm'] else ''}")
    assert inner <= 100000
    if not n["in_vm"]:          # under emulation process start-up and exit alone take longer
        assert n["stop_ms"] <= 100
    res = can2est.read(out / "r1.rec.log")
    assert sum(res.lost.values()) == 0, res.lost
    not_sent = int(re.findall(r"output frames lost (\d+)", text)[-1])
    print(f"r1: {not_sent} output frames the daemon could not send; {len(res.rows)} estimate "
          f"groups recorded (300 s of INS time at 10 Hz: 3000 due)")
    live, off = last_estimate(res), final_row(data / "offline300.csv")
    err = live - truth(data)
    worst, rows = matches_offline(res, data / "offline300_all.csv")
    print(f"r1: daemon {live}, offline {off}, truth error {err} arcsec; {rows} outputs equal to "
          f"the offline epochs within {worst:.4f} arcsec")
    # to output resolution: within one 0.01 arcsec LSB of the offline run, output by output.
    # Under software emulation a stalled host can still cost a few of the 60000 epochs (late or
    # incomplete: counted; 51 of 60000 in the worst run seen), which moves the estimate by a few
    # thousandths of an arcsec.
    _, summary = daemon_summary(out, "r1")
    dropped = sum(count(summary, k) for k in ("incomplete", "late", "unpaired"))
    print(f"r1: {count(summary, 'paired')} epochs paired, {dropped} dropped by the bus layer")
    assert count(summary, "paired") >= 59700 and dropped <= 300
    # estimate groups on the INS time line: late under emulation, never fewer (a group is
    # skipped only where dropped epochs leave a whole 0.1 s of it unstepped)
    assert len(res.rows) >= 3000 - dropped // 20 - 2
    assert np.all(np.abs(live - off) <= 0.01 + 5e-5)
    assert worst <= 0.01 + 5e-5 and rows >= 1000
    assert np.all(np.abs(err) <= 0.5)
    # status: both alive and healthy while the traffic ran, both silent after it
    sts = [v for _, v in res.status]
    assert all(v["Model"] == 0 and v["Resumed"] == 0 for v in sts)
    assert any(v["INS1_Alive"] and v["INS2_Alive"] and v["Healthy"] for v in sts)
    assert sts[-1]["INS1_Alive"] == 0 and sts[-1]["INS2_Alive"] == 0
    # the guidance on the bus (TA_Guidance, with every status) says what the offline run says
    off = estimate.read(data / "offline300_all.csv")
    index = {int(round(t * 1000)): i for i, t in enumerate(off["t"])}
    pairs = [(r["next_manoeuvre"], off["next_manoeuvre"][index[int(round(r["t"] * 1000))]])
             for r in res.rows if int(round(r["t"] * 1000)) in index]
    agree = sum(a == b for a, b in pairs)
    print(f"r1: next manoeuvre live as offline in {agree} of {len(pairs)} outputs (TA_Guidance "
          f"is sent at 1 Hz: it lags a change by up to a second)")
    assert len(pairs) >= 1000 and agree >= 0.95 * len(pairs)
    assert res.rows[-1]["next_manoeuvre"] == off["next_manoeuvre"][-1]



def frames(path):
    import can
    return [(m.timestamp, m.arbitration_id, bytes(m.data)) for m in can.LogReader(str(path))]


def test_r2_one_x_faults(runs):
    data, out = runs
    n = notes(out, "r2")
    assert n["player_a_exit"] == 0 and n["player_b_exit"] == 0 and n["daemon_exit"] == 0
    rec = frames(out / "r2.rec.log")
    t0 = rec[0][0]
    span = rec[-1][0] - t0
    print(f"\nr2: 69 s of capture (70 s less the second lost to the down) over {span:.1f} s of bus time")
    assert span >= 69.0                     # 1x: the capture's timing, not faster
    # INS2 silent from capture time 30 s: the status says so within 100 ms of its last frame
    ins2 = [t for t, i, _ in rec if 0x110 <= i <= 0x115]
    gaps = np.diff(ins2)
    k = int(np.argmax(gaps))
    last, back = ins2[k], ins2[k + 1]
    assert 4.5 <= back - last <= 5.5
    import cantools
    db = cantools.database.load_file(str(ROOT / "dbc" / "twinalign.dbc"))
    st = [(t, db.decode_message(0x183, d)) for t, i, d in rec if i == 0x183]
    lost = [t for t, v in st if last < t < back and v["INS2_Alive"] == 0]
    assert lost, "no status with INS2_Alive = 0 during the silence"
    print(f"r2: INS2 lost reported {1000 * (lost[0] - last):.0f} ms after its last frame")
    assert lost[0] - last <= 0.100
    assert any(t > back and v["INS2_Alive"] == 1 for t, v in st)
    # the estimate held during the silence and moved again after it
    est = [(t, d) for t, i, d in rec if i == 0x180]
    held = {d[1:] for t, d in est if last + 0.1 < t < back - 0.01}
    assert len(held) == 1
    # garbage on the INS IDs: counted, no crash; the interface down: reconnected, reported
    text, summary = daemon_summary(out, "r2")
    assert count(summary, r"wrong layout") >= 200
    assert "reconnecting" in text and "reconnected" in text
    down, up = n["down_ms"] / 1000.0, n["up_ms"] / 1000.0
    after = [(t, v) for t, v in st if t > down]
    assert any(v["Bus_Fault"] == 1 for t, v in after), "no status with Bus_Fault after the down"
    # the outputs made while the interface was down are counted as lost, and the status says so
    lost_out = int(re.findall(r"output frames lost (\d+)", text)[-1])
    print(f"r2: {lost_out} output frames lost while the interface was down (counted, Tx_Lost)")
    assert lost_out > 0
    assert any(v["Tx_Lost"] == 1 for t, v in st if t > up), "no status with Tx_Lost after the up"
    assert any(i == 0x180 and t > up for t, i, _ in rec)   # outputs go on after the reconnect
    live = np.array([db.decode_message(0x180, d)["DTheta"] for t, i, d in rec if i == 0x180][-1:])
    off = final_row(data / "offline70.csv")[0]
    print(f"r2: final dtheta live {live[0]:.2f}, offline (same traffic) {off:.2f}")
    assert abs(live[0] - off) <= 0.5


def test_r3_sigkill_and_resume(runs):
    data, out = runs
    n = notes(out, "r3")
    assert n["player_exit"] == 0 and n["daemon_exit"] == 0
    text, summary = daemon_summary(out, "r3")
    assert "resumed from" in text
    res = can2est.read(out / "r3.rec.log")
    assert any(v["Resumed"] == 1 for _, v in res.status)
    live = last_estimate(res)
    err = live - truth(data)
    off = final_row(data / "offline300.csv")
    print(f"\nr3: after SIGKILL and restart {live} (offline without {off}), truth error {err}")
    assert np.all(np.abs(err) <= 0.5)


def test_r4_python_can_tools_on_socketcan(runs):
    data, out = runs
    n = notes(out, "r4")
    assert n["replay_exit"] == 0 and n["daemon_exit"] == 0
    # the daemon ran unprivileged (uid 65534, DynamicUser's case) and saved its state
    assert n["daemon_uid"] == 65534 and n["state_owner"] == 65534, n
    res = can2est.read(out / "r4.rec.log")
    assert sum(res.lost.values()) == 0, res.lost
    worst, rows = matches_offline(res, data / "offline4_all.csv")
    print(f"\nr4: {rows} outputs recorded by python-can's logger equal the offline epochs within "
          f"{worst:.4f} arcsec")
    assert worst <= 0.005 + 5e-5 and rows >= 100


def test_r5_faults_live_equal_offline(runs):
    """600 s at 3x with loss, duplicates, reordering, bit flips, NaN-coded values, an INS2
    outage and INS1's clock jumping 10 s ahead at 590 s (the run the hardening issue measured
    8,818 lost output frames on): every estimate group on the bus, none lost, each equal to the
    offline run on the same traffic; the jump said (Unpaired) and the estimate held."""
    data, out = runs
    n = notes(out, "r5")
    assert n["player_exit"] == 0 and n["daemon_exit"] == 0
    res = can2est.read(out / "r5.rec.log")
    text, summary = daemon_summary(out, "r5")
    not_sent = int(re.findall(r"output frames lost (\d+)", text)[-1])
    # with duplicated and reordered frames the epoch timeout, on receive time, decides which
    # copy makes an epoch, and the VM's receive times are not the capture's: a bit-flipped
    # heading taken live and not offline (one run: 1.1 deg, right after a clock restart had
    # widened the gate) sends the two apart. So the reference is the offline run on what the
    # daemon received, as candump recorded it (the same kernel receive times); the capture's
    # offline run is reported beside it.
    ref = out / "r5.offline_all.csv"
    subprocess.run([str(ROOT / "build" / "twinalign"), "--log", str(out / "r5.rec.log"), "--rate",
                    "0", "-q", "--set", "bus.epoch_timeout_ms=200", "--out", str(ref)], check=True)
    worst, rows = matches_offline(res, ref)
    live, off = last_estimate(res), final_row(ref)
    err = live - truth(data)
    print(f"\nr5: the capture's offline run ends {final_row(data / 'offline600f.csv') - live} arcsec "
          "from the live one")
    print(f"r5: {len(res.rows)} estimate groups recorded (590 s of INS time paired: 5900 due), "
          f"{sum(res.lost.values())} frames lost by the rolling counters, {not_sent} the daemon could "
          f"not send; outputs equal to offline within {worst:.4f} arcsec; truth error {err} arcsec; "
          f"counted: {count(summary, 'out of range')} out of range, {count(summary, 'duplicates')} "
          f"duplicates, {count(summary, 'incomplete')} incomplete, {count(summary, 'gated')} gated")
    assert sum(res.lost.values()) == 0, res.lost
    # 590 s of INS time at 10 Hz, less the 5 s outage (held on receive time instead), less 1 %
    # for stretches that 10 % frame loss leaves without a complete epoch
    assert len(res.rows) >= 5800
    assert worst <= 0.01 + 5e-5 and np.all(np.abs(live - off) <= 0.01 + 5e-5)
    assert np.all(np.abs(err) <= 0.5)
    assert count(summary, "out of range") > 0 and count(summary, "duplicates") > 0
    sts = [v for _, v in res.status]
    assert any(v["INS2_Alive"] == 0 for v in sts) and sts[-1]["INS2_Alive"] == 0
    assert any(v["INS1_Alive"] and v["INS2_Alive"] and v["Healthy"] for v in sts)
    # the jump: both alive, nothing pairs, said at once; the estimate held from 590 s on
    assert any(v["Unpaired"] and v["INS1_Alive"] and v["INS2_Alive"] for v in sts)
    assert res.rows[-1]["t"] < 590.1


def test_r6_sbg_profile_live_equals_offline(runs):
    """Two SBG units in their own messages (issue 13): the daemon with bus.insN_profile = sbg
    pairs every epoch on GPS time through the units' UTC_0 ties, its outputs equal the offline
    run's epoch by epoch, nothing lost, nothing malformed."""
    data, out = runs
    n = notes(out, "r6")
    assert n["player_exit"] == 0 and n["daemon_exit"] == 0
    res = can2est.read(out / "r6.rec.log")
    assert sum(res.lost.values()) == 0, res.lost
    _, summary = daemon_summary(out, "r6")
    dropped = sum(count(summary, k) for k in ("incomplete", "late", "unpaired"))
    print(f"\nr6: {count(summary, 'paired')} SBG epochs paired, {dropped} dropped by the bus "
          f"layer, {len(res.rows)} estimate groups recorded (120 s at 10 Hz: 1200 due)")
    assert count(summary, "paired") >= 23800 and dropped <= 120
    assert count(summary, "wrong layout") == 0 and count(summary, "no clock") == 0
    worst, rows = matches_offline(res, data / "offline_sbg120_all.csv")
    live, off = last_estimate(res), final_row(data / "offline_sbg120.csv")
    print(f"r6: daemon {live}, offline {off}, truth error {live - truth(data)} arcsec; {rows} "
          f"outputs equal to the offline epochs within {worst:.4f} arcsec")
    assert worst <= 0.01 + 5e-5 and rows >= 1000
    assert np.all(np.abs(live - off) <= 0.01 + 5e-5)


def test_r7_xsens_and_oxts_live_equal_offline(runs):
    """Two vendors on one bus (issue 13): an Xsens INS1 at 200 Hz (big-endian, UtcTime ties of
    its sample time) and an OxTS INS2 at 100 Hz (GPS DateTime), the daemon on bus.ins1_profile =
    xsens, bus.ins2_profile = oxts: every INS1 epoch paired against the interpolated OxTS
    stream, the outputs equal to the offline run's epoch by epoch, nothing lost or malformed."""
    data, out = runs
    n = notes(out, "r7")
    assert n["player_exit"] == 0 and n["daemon_exit"] == 0
    res = can2est.read(out / "r7.rec.log")
    assert sum(res.lost.values()) == 0, res.lost
    _, summary = daemon_summary(out, "r7")
    dropped = sum(count(summary, k) for k in ("incomplete", "late", "unpaired"))
    print(f"\nr7: {count(summary, 'paired')} Xsens epochs paired with OxTS, {dropped} dropped by "
          f"the bus layer, {len(res.rows)} estimate groups recorded (120 s at 10 Hz: 1200 due)")
    assert count(summary, "paired") >= 23800 and dropped <= 120
    assert count(summary, "wrong layout") == 0 and count(summary, "no clock") == 0
    worst, rows = matches_offline(res, data / "offline_mixed120_all.csv")
    live, off = last_estimate(res), final_row(data / "offline_mixed120.csv")
    print(f"r7: daemon {live}, offline {off}, truth error {live - truth(data)} arcsec; {rows} "
          f"outputs equal to the offline epochs within {worst:.4f} arcsec")
    assert worst <= 0.01 + 5e-5 and rows >= 1000
    assert np.all(np.abs(live - off) <= 0.01 + 5e-5)


def test_r8_transfer_alignment_live_equals_offline(runs):
    """Transfer alignment in the daemon (issue 14): INS1 at 10 Hz, 15 ms late, and a raw MEMS
    IMU (IMU2_A/IMU2_B at 100 Hz) on vcan0, twinalignd with bus.ins2_profile = imu: every IMU
    sample taken, every INS1 record fused, the outputs equal to `twinalign --log` epoch by
    epoch, nothing lost, and the estimate within 1 arcmin of the truth with its sigma."""
    data, out = runs
    n = notes(out, "r8")
    assert n["player_exit"] == 0 and n["daemon_exit"] == 0
    res = can2est.read(out / "r8.rec.log")
    assert sum(res.lost.values()) == 0, res.lost
    text, _ = daemon_summary(out, "r8")
    line = [l for l in text.splitlines() if "transfer alignment:" in l][-1]
    samples = int(re.search(r"IMU samples (\d+)", line).group(1))
    fused = int(re.search(r"fused (\d+)", line).group(1))
    print(f"\nr8: {samples} IMU samples, {fused} INS1 records fused, {len(res.rows)} estimate "
          "groups recorded")
    assert samples >= 9990 and fused >= 990
    assert int(re.search(r"wrong layout (\d+)", line).group(1)) == 0
    worst, rows = matches_offline(res, data / "offline_imu_all.csv")
    live, off = last_estimate(res), final_row(data / "offline_imu.csv")
    truth_doc = json.loads((data / "transfer" / "truth.json").read_text())
    t = np.array([truth_doc["misalignment_arcsec"][a] for a in ("dtheta", "dgamma", "dpsi")])
    print(f"r8: daemon {live}, offline {off}, truth error {live - t} arcsec; {rows} outputs "
          f"equal to the offline epochs within {worst:.4f} arcsec")
    assert worst <= 0.01 + 5e-5 and rows >= 990
    assert np.all(np.abs(live - off) <= 0.01 + 5e-5)
    assert np.all(np.abs(live - t) <= 60.0)
    assert n["state_bytes"] > 0            # its calibration saved at SIGTERM
    # the 10 Hz master reads alive through the drive (three of its periods allowed, not 50 ms):
    # no status from 2 s in to the last that saw INS1 has it silent while the 100 Hz IMU is
    # alive (a stall of the emulated host silences both, the IMU first: that is timing)
    st = res.status
    t0, t1 = st[0][0], max(t for t, v in st if v["INS1_Alive"])
    mid = [v for t, v in st if t0 + 2.0 < t < t1]
    bad = [dict(v) for v in mid if v["INS2_Alive"] and not v["INS1_Alive"]]
    assert len(mid) >= 90 and not bad, bad[:3]


def test_r8b_transfer_calibration_resumed(runs):
    """The daemon in transfer mode restarted on the state file r8 left: it says it resumed, with
    r8's final estimate and uncertainty; the status says Resumed, the slave starts anew on the new
    time line (every INS1 record of the 20 s fused), and the estimate stays within 1 arcmin of the
    truth. Its first outputs carry r8's angles: either with r8's uncertainty, or, the mounting
    being re-tested on the new time line (a slave refitted while the daemon was off), flagged
    Change_Pending (inconsistent) rather than converged."""
    data, out = runs
    n = notes(out, "r8b")
    assert n["player_exit"] == 0 and n["daemon_exit"] == 0
    text, _ = daemon_summary(out, "r8b")
    m = re.search(r"resumed from \S+: dtheta (\S+) dgamma (\S+) dpsi (\S+) arcsec, "
                  r"sigma (\S+) (\S+) (\S+)", text)
    assert m, text[-2000:]
    resumed = np.array([float(m.group(i)) for i in (1, 2, 3)])
    r8 = last_estimate(can2est.read(out / "r8.rec.log"))
    res = can2est.read(out / "r8b.rec.log")
    assert sum(res.lost.values()) == 0, res.lost
    assert any(v["Resumed"] == 1 for _, v in res.status)
    first, live = res.rows[0], last_estimate(res)
    sig0 = [first[f"sigma_{a}_arcsec"] for a in ("dtheta", "dgamma", "dpsi")]
    def fused_in(run_text):
        line = [l for l in run_text.splitlines() if "transfer alignment:" in l][-1]
        return int(re.search(r"fused (\d+)", line).group(1))
    fused = fused_in(text) - fused_in(daemon_summary(out, "r8")[0])   # the counters go on
    truth_doc = json.loads((data / "transfer" / "truth.json").read_text())
    t = np.array([truth_doc["misalignment_arcsec"][a] for a in ("dtheta", "dgamma", "dpsi")])
    print(f"\nr8b: resumed at {resumed} (r8 ended at {r8}), first output sigma {sig0}, "
          f"{fused} records fused, final {live}, truth error {live - t} arcsec")
    assert np.all(np.abs(resumed - r8) <= 0.5)   # its last output, and any fusion after it
    ang0 = np.array([first[f"{a}_arcsec"] for a in ("dtheta", "dgamma", "dpsi")])
    assert np.all(np.abs(ang0 - r8) <= 60.0)
    assert max(sig0) < 60.0 or (first["inconsistent"] == 1 and first["converged"] == 0)
    assert fused >= 195
    assert np.all(np.abs(live - t) <= 60.0)


def test_r9_daemon_inside_its_unit_sandbox(runs):
    """The daemon inside dist/twinalignd.service's rules (tests/sandbox/unit-sandbox: the
    system-call allow-list, AF_CAN alone, no writable executable memory, no namespaces, no
    capabilities, umask 0077, uid 65534) with --realtime on a replayed capture: SCHED_FIFO and
    mlockall granted, the calibration saved at SIGTERM (readable by it alone) and resumed, the
    resumed estimate on the truth; nothing it needs refused. The probe in the same VM: a CAN
    socket allowed, every other family and what test_sandbox.py lists refused."""
    data, out = runs
    notes_ = {}
    for line in (out / "r9.notes").read_text().splitlines():
        k, v = line.split(maxsplit=1)
        notes_.setdefault(k, []).append(v)
    print(f"\nr9: {notes_}")
    assert notes_["probe_exit"] == ["0"], (out / "r9.probe.err").read_text()[-2000:]
    assert notes_["player_exit"] == ["0"] and notes_["player2_exit"] == ["0"]
    assert notes_["daemon_exit"] == ["0", "0"]
    assert notes_["state_mode"] == ["600"] and notes_["state_owner"] == ["65534"]
    got = json.loads((out / "r9.probe.json").read_text())
    print(f"r9 probe: {got}")
    from test_sandbox import REFUSED
    for k, why in REFUSED.items():
        assert got[k] == why, (k, got[k])
    assert got["socket_can"] == "ok" and got["sched_fifo"] == "ok" and got["mlockall"] == "ok"
    assert got["uid"] == 65534 and int(got["cap_bounding"], 16) == 0 and got["seccomp"] == "2"
    text = (out / "r9.daemon.log").read_text()
    assert text.count("real-time: SCHED_FIFO priority") == 2, text[-3000:]
    assert text.count("real-time: memory locked") == 2
    assert "not permitted" not in text and "Operation not permitted" not in text, text[-3000:]
    assert text.count("vcan0: listening") == 2 and text.count("resumed from") == 1
    stops = re.findall(r"stop took \d+ us \(([^)]*)\)", text)
    assert len(stops) == 2 and "nothing to save" not in stops[0], stops
    res = can2est.read(out / "r9.rec.log")
    # the restarted daemon's rolling counters start again: one step of each (4 bits), no more
    assert all(v <= 15 for v in res.lost.values()), res.lost
    err = last_estimate(res) - truth(data)
    print(f"r9: {len(res.rows)} estimate groups, the resumed estimate {err} arcsec from the truth")
    assert len(res.rows) >= 1000 and np.all(np.abs(err) <= 1.0)


def test_r1_monitor_live_under_tmux(runs):
    """The monitor on vcan0 as a person sees it (tmux in the VM, during r1): at the end of the
    traffic its screen shows the daemon's last estimate (the recording's, to its 0.01 arcsec
    resolution; the offline run's within 0.02), the next manoeuvre, the streams; q quits and
    leaves the export summary. It never sent a frame (the recording has no frame on an ID
    outside the INSs' and twinalign's)."""
    data, out = runs
    n = notes(out, "r1")
    assert n["tmux_exit"] == 0
    screen = (out / "r1.screen").read_text()
    print(screen)
    res = can2est.read(out / "r1.rec.log")
    last = res.rows[-1]
    off = estimate.read(data / "offline300.csv")
    for a in ("dtheta", "dgamma", "dpsi"):
        line = next(l for l in screen.splitlines() if l.strip().startswith(a + " "))
        value, sigma = (float(x.rstrip('"')) for x in line.split()[1:3])
        assert value == pytest.approx(last[f"{a}_arcsec"], abs=0.006)
        assert sigma == pytest.approx(last[f"sigma_{a}_arcsec"], abs=0.006)
        assert abs(value - off[f"{a}_arcsec"][-1]) <= 0.02
    assert f"next manoeuvre: {last['next_manoeuvre']}" in screen.lower()
    assert "streams: INS1" in screen and "lost (rolling counters)" in screen
    after = (out / "r1.after").read_text()
    assert '"t_s"' in after and "dtheta_arcsec" in after
    import can
    ids = {m.arbitration_id for m in can.LogReader(str(out / "r1.rec.log"))}
    assert ids <= set(range(0x100, 0x106)) | set(range(0x110, 0x116)) | set(range(0x180, 0x18A))
