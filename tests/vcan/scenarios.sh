#!/bin/sh
# The live part of the vcan end-to-end tests: run with vcan0 up (tools/vcan-run), as root.
# Usage: scenarios.sh DATA_DIR OUT_DIR [RUNS]   (DATA_DIR made by tests/vcan/prepare.py;
#        RUNS: which of "r1 r2 r3 r4 r5 r6 r7 r8 r9", all by default)
# Each run leaves in OUT_DIR the bus recording (<run>.rec.log), the daemon's log
# (<run>.daemon.log) and timing notes (<run>.notes); tests/python/test_vcan.py judges them.
# Full-rate traffic is replayed with can-utils (canplayer) and recorded with candump: under
# software emulation python-can sends about 1,500 frames/s at most, the contract needs 1,800
# at 1x; run r4 puts twinalign-replay and python-can's logger on the bus at a pace they keep.
set -u
DATA=$1
exec 9> "$2.lock"
flock -n 9 || { echo "scenarios.sh: already running for $2" >&2; exit 1; }
OUT=$2
ROOT=${TA_ROOT:-$(cd "$(dirname "$0")/../.." && pwd)}
D=$ROOT/build/twinalignd
RUNS=" ${3:-r1 r2 r3 r4 r5 r6 r7 r8 r9} "
want() { case "$RUNS" in *" $1 "*) return 0 ;; *) return 1 ;; esac; }
mkdir -p "$OUT"
# recordings and state files on a local tmpfs where there is one: the VM's shared folders are
# slow enough to stall a recorder (and to fsync); they are copied to OUT after each run
STATE=$(mktemp -d /run/ta-vcan.XXXXXX 2>/dev/null || echo "$OUT")
# a slow host (software emulation) can hold a frame back for tens of ms: epochs get 200 ms
EXTRA=${TA_VCAN_DAEMON_ARGS:---bus.epoch_timeout_ms 200}
# deep receive queues: under emulation python-can's logger drains ~500 frames/s and catches up later
sysctl -q -w net.core.rmem_max=67108864 net.core.rmem_default=67108864 || true
ms() { date +%s%3N; }
note() { echo "$2" >> "$OUT/$1.notes"; }

start_daemon() { # run extra-args...  (AS_UID set: as that user, no groups, no capabilities;
    # SANDBOX=1: in the systemd unit's sandbox, as uid 65534, through tests/sandbox/unit-sandbox)
    run=$1; shift
    AS=""
    [ -n "${AS_UID:-}" ] && AS="setpriv --reuid=$AS_UID --regid=$AS_UID --clear-groups --inh-caps=-all"
    # (--kill: a call outside the unit's allow-list kills it rather than failing with EPERM, so
    # a clean exit proves it needs none)
    [ "${SANDBOX:-0}" = 1 ] && AS="$ROOT/tests/sandbox/unit-sandbox --kill --user 65534 --"
    # shellcheck disable=SC2086
    $AS "$D" -i vcan0 --state-file "$STATE/$run.state" --save-every-s 1 --log-every-s 10 $EXTRA "$@" \
        2>> "$OUT/$run.daemon.log" &
    DPID=$!
}
stop_daemon() { # run
    t0=$(ms); kill -TERM "$DPID"; wait "$DPID"; rc=$?; t1=$(ms)
    note "$1" "daemon_exit $rc"
    note "$1" "stop_ms $((t1 - t0))"
}
record() { # run file
    REC=$2
    candump -D -L vcan0 >> "$STATE/$REC" 2>> "$OUT/$1.candump.err" &   # -D: through a down
    RPID=$!
}
stop_record() {
    kill -TERM "$RPID" 2>/dev/null; wait "$RPID" 2>/dev/null
    [ "$STATE" = "$OUT" ] || mv "$STATE/$REC" "$OUT/$REC"
}

# r1: 300 s of the paper drive at 3x, no faults: accuracy, equal to offline, nothing lost; and
# twinalign-monitor watching it as a person would, in a terminal (tmux): its screen at the end,
# then q and what it leaves
if want r1; then
rm -f "$OUT"/r1.*
note r1 "in_vm ${TA_VCAN_IN_VM:-0}"
TM="tmux -S $STATE/tmux.sock"
record r1 r1.rec.log
start_daemon r1
TERM=xterm $TM new-session -d -s mon -x 140 -y 50 \
    "$ROOT/.venv/bin/twinalign-monitor -i socketcan -c vcan0 2> $STATE/r1.monitor.err; sleep 600"
note r1 "tmux_exit $?"
sleep 1
canplayer -I "$DATA/cap300_x3.log" vcan0=can0
note r1 "player_exit $?"
sleep 2
$TM capture-pane -p -t mon > "$OUT/r1.screen"
$TM send-keys -t mon q
sleep 3
$TM capture-pane -p -S - -t mon > "$OUT/r1.after"
$TM kill-server
cp "$STATE/r1.monitor.err" "$OUT/" 2>/dev/null
stop_daemon r1
stop_record
fi


# r2: 70 s at 1x: INS2 silent 30..35 s, garbage on the INS IDs from 10 s, the interface down
# for 1 s at 45 s
if want r2; then
rm -f "$OUT"/r2.*
record r2 r2.rec.log
start_daemon r2
sleep 1
note r2 "start_ms $(ms)"
(sleep 10; cangen vcan0 -I 111 -L 3 -g 20 -n 200; cangen vcan0 -I 101 -L 8 -D r -g 20 -n 200) \
    2>> "$OUT/r2.cangen.err" &
GPID=$!
canplayer -I "$DATA/cap70_a.log" vcan0=can0
note r2 "player_a_exit $?"
note r2 "down_ms $(ms)"
ip link set vcan0 down
sleep 1
ip link set vcan0 up
note r2 "up_ms $(ms)"
canplayer -I "$DATA/cap70_b.log" vcan0=can0
note r2 "player_b_exit $?"
wait "$GPID"
sleep 1
stop_daemon r2
stop_record
fi


# r3: the r1 traffic, the daemon killed with SIGKILL half-way and started again
if want r3; then
rm -f "$OUT"/r3.*
record r3 r3.rec.log
start_daemon r3
sleep 1
canplayer -I "$DATA/cap300_x3.log" vcan0=can0 &
PPID_=$!
sleep 50
kill -KILL "$DPID"; wait "$DPID" 2>/dev/null
note r3 "killed_ms $(ms)"
start_daemon r3
wait "$PPID_"
note r3 "player_exit $?"
sleep 1
stop_daemon r3
stop_record
fi


# r4: the python-can tools on SocketCAN: twinalign-replay of 4 s at 0.25x, python-can's logger;
# the daemon as an unprivileged user (uid 65534, no groups, no capabilities: what systemd's
# DynamicUser= gives it), its state in a directory of its own
if want r4; then
rm -f "$OUT"/r4.*
python -m can.logger -i socketcan -c vcan0 -f "$STATE/r4.rec.log" > /dev/null 2>> "$OUT/r4.logger.err" &
LPID=$!
chmod 0755 "$STATE"     # mktemp's 0700 would keep the unprivileged daemon out
mkdir -p "$STATE/r4.d" && chown 65534:65534 "$STATE/r4.d"
AS_UID=65534 start_daemon r4 --state-file "$STATE/r4.d/twinalignd.state"
sleep 2
note r4 "daemon_uid $(awk '/^Uid:/ {print $2}' "/proc/$DPID/status" 2>/dev/null)"
sleep 23   # python-can's import takes ~20 s under emulation: the logger must listen first
twinalign-replay "$DATA/cap4.log" -i socketcan -c vcan0 --speed 0.25 2>> "$OUT/r4.replay.err"
note r4 "replay_exit $?"
sleep 1
stop_daemon r4
note r4 "state_owner $(stat -c %u "$STATE/r4.d/twinalignd.state" 2>/dev/null || echo none)"
sleep 30   # the logger catches up with its queue
kill -TERM "$LPID"; wait "$LPID"
note r4 "logger_exit $?"
[ "$STATE" = "$OUT" ] || mv "$STATE/r4.rec.log" "$OUT/r4.rec.log"
fi

# r5: the whole 600 s drive at 3x with faults injected (prepare.py): what the daemon makes of
# it live must be what the bus layer makes of it offline, every estimate group on the INS time
# line on the bus, nothing lost
if want r5; then
rm -f "$OUT"/r5.*
record r5 r5.rec.log
start_daemon r5
sleep 1
canplayer -I "$DATA/cap600_faults_x3.log" vcan0=can0
note r5 "player_exit $?"
sleep 1
stop_daemon r5
stop_record
fi

# r6: 120 s of two SBG units at 1x (their own messages, dbc/vendor/sbg.dbc): the daemon with
# the SBG profile on both INSs, what it makes of it live equal to the offline run
if want r6; then
rm -f "$OUT"/r6.*
record r6 r6.rec.log
start_daemon r6 --bus.ins1_profile sbg --bus.ins2_profile sbg --bus.ins2_id_offset 0x200
sleep 1
canplayer -I "$DATA/cap_sbg120.log" vcan0=can0
note r6 "player_exit $?"
sleep 1
stop_daemon r6
stop_record
fi

# r7: 120 s of an Xsens INS1 (200 Hz, big-endian) and an OxTS INS2 (100 Hz, GPS time) at 1x:
# two vendors on one bus, each on its own profile and clock
if want r7; then
rm -f "$OUT"/r7.*
record r7 r7.rec.log
start_daemon r7 --bus.ins1_profile xsens --bus.ins2_profile oxts
sleep 1
canplayer -I "$DATA/cap_mixed120.log" vcan0=can0
note r7 "player_exit $?"
sleep 1
stop_daemon r7
stop_record
fi

# r8: transfer alignment live: 100 s of a master INS (10 Hz, 15 ms late) and a raw MEMS IMU
# (IMU2_A/IMU2_B at 100 Hz) at 1x into the daemon with bus.ins2_profile = imu
if want r8; then
rm -f "$OUT"/r8.*
record r8 r8.rec.log
start_daemon r8 --bus.ins2_profile imu
sleep 1
canplayer -I "$DATA/cap_imu.log" vcan0=can0
note r8 "player_exit $?"
sleep 1
stop_daemon r8
stop_record
note r8 "state_bytes $(stat -c %s "$STATE/r8.state" 2>/dev/null || echo 0)"
# r8b: the daemon started again on r8's state file (saved at SIGTERM), 20 s of the same drive
# from its start: the calibration resumed on a new time line, the slave started anew
rm -f "$OUT"/r8b.*
cp "$STATE/r8.state" "$STATE/r8b.state" 2>/dev/null
record r8b r8b.rec.log
start_daemon r8b --bus.ins2_profile imu
sleep 1
canplayer -I "$DATA/cap_imu20.log" vcan0=can0
note r8b "player_exit $?"
sleep 1
stop_daemon r8b
stop_record
fi
# r9: the daemon inside its systemd unit's sandbox (dist/twinalignd.service as
# tests/sandbox/unit-sandbox applies it: the system-call allow-list, AF_CAN only, no writable
# executable memory, no namespaces, no capabilities, umask 0077, uid 65534) with --realtime:
# 120 s of the drive at 3x, SIGTERM (the state saved), started again on its state, the next
# 30 s; and the probe of what the sandbox refuses (tests/sandbox/probe.py)
if want r9; then
rm -f "$OUT"/r9.*
chmod 0755 "$STATE"
mkdir -p "$STATE/r9.d" && chown 65534:65534 "$STATE/r9.d"
"$ROOT/tests/sandbox/unit-sandbox" --user 65534 -- /usr/bin/python3 "$ROOT/tests/sandbox/probe.py" \
    "$STATE/r9.d" > "$OUT/r9.probe.json" 2> "$OUT/r9.probe.err"
note r9 "probe_exit $?"
r9_leg() { # capture note-key: the sandboxed daemon on its state file through one capture
    SANDBOX=1 start_daemon r9 --state-file "$STATE/r9.d/twinalignd.state" --realtime
    sleep 1
    canplayer -I "$DATA/$1" vcan0=can0
    note r9 "$2 $?"
    sleep 1
    stop_daemon r9
}
record r9 r9.rec.log
r9_leg cap120_x3.log player_exit
note r9 "state_mode $(stat -c %a "$STATE/r9.d/twinalignd.state" 2>/dev/null || echo none)"
note r9 "state_owner $(stat -c %u "$STATE/r9.d/twinalignd.state" 2>/dev/null || echo none)"
r9_leg cap150_x3.log player2_exit
stop_record
fi

echo "scenarios done"
