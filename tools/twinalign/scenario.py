"""Scenario files (JSON or YAML): parsing, validation with field-named errors, presets.

A scenario names the drive (segments), the two INSs' IMU errors, their misalignment,
lever arm and time offset. `twinalign-sim --show paper` prints a preset to start from;
docs/scenarios.md documents every field.
"""

import json
import math
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

from . import events as events_mod
from .imu import ImuErrors
from .trajectory import Initial, Profile, Segment

PRESETS = ("paper", "straight", "level", "static", "figure8", "installed", "car_swing",
           "car_straight", "aircraft", "drone", "aided")
DEG = math.pi / 180.0


class ScenarioError(ValueError):
    """A scenario that cannot be used; `where` names the offending field."""

    def __init__(self, where, message):
        super().__init__(f"{where}: {message}" if where else message)
        self.where = where


@dataclass
class Aided:
    """A GNSS-aided INS's output errors (a vendor unit's solution): its attitude error per axis
    a first-order Gauss-Markov process, its velocity error white, both stepping at each GNSS
    correction (held between), the position true."""
    att_sigma_arcsec: float
    att_tau_s: float
    vel_sigma_mps: float
    correction_every_s: float


@dataclass
class InsConfig:
    imu: ImuErrors
    initial_attitude_error_arcsec: tuple = (0.0, 0.0, 0.0)   # (E, N, U) platform angles
    aided: object = None                                      # Aided, or None: free-inertial


@dataclass(frozen=True)
class Transfer:
    """INS2 delivers raw increments: INS1 (the master) at master_rate_hz, its records late by
    master_latency_s; INS2's IMU at imu2_rate_hz. The master's records may carry an aided
    solution's output errors (a flight controller's): white attitude noise per axis, a heading
    error wandering as a first-order Gauss-Markov process, white velocity noise, heights rounded."""
    master_rate_hz: float
    master_latency_s: float
    imu2_rate_hz: float
    master_att_noise_deg: float = 0.0
    master_vel_noise_mps: float = 0.0
    master_heading_wander_deg: float = 0.0
    master_heading_wander_tau_s: float = 60.0
    master_alt_lsb_m: float = 0.0


@dataclass
class Scenario:
    name: str
    description: str
    imu_rate_hz: float
    output_rate_hz: float
    initial: Initial
    segments: list
    misalignment_deg: tuple          # (dtheta, dgamma, dpsi)
    lever_arm_m: tuple               # INS2 position in b1 (right, forward, up)
    time_offset_s: float             # INS2 tags = true time + offset
    damping_tau_s: object            # None: free vertical channel
    ins: tuple = field(default_factory=tuple)   # (InsConfig, InsConfig)
    transfer: object = None          # Transfer: INS2 is a raw IMU (transfer-alignment mode)
    source: dict = field(default_factory=dict)  # the validated document, for truth.json
    events: tuple = ()               # events.Event: changes during the drive, by time

    @property
    def profile(self):
        return Profile(self.segments, self.initial)


# --- small typed readers: every error names its field ------------------------------------

def _number(doc, key, where, default=None, minimum=None, maximum=None, positive=False):
    if key not in doc:
        if default is None:
            raise ScenarioError(f"{where}.{key}" if where else key, "required field missing")
        return default
    v = doc[key]
    path = f"{where}.{key}" if where else key
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ScenarioError(path, f"expected a number, got {v!r}")
    v = float(v)
    if not math.isfinite(v):
        raise ScenarioError(path, f"must be finite, got {v!r}")
    if positive and v <= 0.0:
        raise ScenarioError(path, f"must be > 0, got {v!r}")
    if minimum is not None and v < minimum:
        raise ScenarioError(path, f"must be >= {minimum}, got {v!r}")
    if maximum is not None and v > maximum:
        raise ScenarioError(path, f"must be <= {maximum}, got {v!r}")
    return v


def _vector(doc, key, where, default):
    path = f"{where}.{key}" if where else key
    if key not in doc:
        return tuple(default)
    v = doc[key]
    if (not isinstance(v, (list, tuple)) or len(v) != 3
            or any(isinstance(x, bool) or not isinstance(x, (int, float)) for x in v)):
        raise ScenarioError(path, f"expected a list of 3 numbers, got {v!r}")
    if not all(math.isfinite(float(x)) for x in v):
        raise ScenarioError(path, "must be finite")
    return tuple(float(x) for x in v)


def _scalar_or_vector(doc, key, where):
    """A number (1-sigma of a per-axis random draw) or 3 numbers (fixed)."""
    if isinstance(doc.get(key), (list, tuple)):
        return _vector(doc, key, where, (0.0, 0.0, 0.0))
    return _number(doc, key, where, default=0.0, minimum=0.0)


def _mapping(doc, key, where, required=True):
    path = f"{where}.{key}" if where else key
    if key not in doc:
        if required:
            raise ScenarioError(path, "required section missing")
        return {}
    v = doc[key]
    if not isinstance(v, dict):
        raise ScenarioError(path, f"expected a mapping, got {type(v).__name__}")
    return v


def _no_unknown(doc, allowed, where):
    for k in doc:
        if k not in allowed:
            hint = ", ".join(sorted(allowed))
            raise ScenarioError(f"{where}.{k}" if where else str(k), f"unknown field (known: {hint})")


# --- sections ------------------------------------------------------------------------------

_IMU_KEYS = {f for f in ImuErrors.__dataclass_fields__}


def _imu(doc, where):
    _no_unknown(doc, _IMU_KEYS, where)
    kw = {}
    for k in _IMU_KEYS:
        if k in ("gyro_bias_dph", "gyro_sf_ppm", "accel_bias_ug", "accel_sf_ppm"):
            kw[k] = _scalar_or_vector(doc, k, where)
        elif k.endswith("_tau_s"):
            kw[k] = _number(doc, k, where, default=3600.0, positive=True)
        else:
            kw[k] = _number(doc, k, where, default=0.0, minimum=0.0)
    return ImuErrors(**kw)


def _ins(doc, key):
    sec = _mapping(doc, key, "", required=False)
    _no_unknown(sec, {"imu", "initial_attitude_error_arcsec", "aided"}, key)
    imu = _imu(_mapping(sec, "imu", key, required=False), f"{key}.imu")
    err = _vector(sec, "initial_attitude_error_arcsec", key, (0.0, 0.0, 0.0))
    aided = None
    if "aided" in sec:
        a = _mapping(sec, "aided", key)
        w = f"{key}.aided"
        _no_unknown(a, {"att_sigma_arcsec", "att_tau_s", "vel_sigma_mps", "correction_every_s"}, w)
        aided = Aided(att_sigma_arcsec=_number(a, "att_sigma_arcsec", w, default=20.0, minimum=0.0),
                      att_tau_s=_number(a, "att_tau_s", w, default=120.0, positive=True),
                      vel_sigma_mps=_number(a, "vel_sigma_mps", w, default=0.02, minimum=0.0),
                      correction_every_s=_number(a, "correction_every_s", w, default=1.0,
                                                 positive=True))
    return InsConfig(imu=imu, initial_attitude_error_arcsec=err, aided=aided)


_SEGMENT_KEYS = {
    "static": set(),
    "cruise": set(),
    "accelerate": {"accel_mps2", "speed_change_mps"},
    "decelerate": {"decel_mps2", "speed_change_mps"},
    "turn": {"rate_dps", "angle_deg"},
    "pitch": {"rate_dps", "angle_deg"},
    "roll": {"rate_dps", "angle_deg"},
    "maneuver": {"accel_mps2", "heading_rate_dps", "pitch_rate_dps", "roll_rate_dps"},
}


def _one_of(doc, keys, where):
    given = [k for k in keys if k in doc]
    if len(given) != 1:
        raise ScenarioError(where, f"give exactly one of {' or '.join(keys)}")
    return given[0]


def _segment(doc, where):
    if not isinstance(doc, dict):
        raise ScenarioError(where, f"expected a mapping, got {type(doc).__name__}")
    kind = doc.get("type")
    if kind not in _SEGMENT_KEYS:
        raise ScenarioError(f"{where}.type", f"expected one of {', '.join(_SEGMENT_KEYS)}, got {kind!r}")
    _no_unknown(doc, {"type", "duration_s", "ramp_s"} | _SEGMENT_KEYS[kind], where)
    dur = _number(doc, "duration_s", where, positive=True)
    ramp = _number(doc, "ramp_s", where, default=min(1.0, 0.5 * dur), positive=True)
    if ramp > 0.5 * dur:
        raise ScenarioError(f"{where}.ramp_s", f"must be <= duration_s / 2 = {0.5 * dur}, got {ramp}")
    eff = dur - ramp              # a plateau value v changes the integral by v * (dur - ramp)
    kw = {}
    if kind in ("accelerate", "decelerate"):
        k = _one_of(doc, ["accel_mps2" if kind == "accelerate" else "decel_mps2", "speed_change_mps"], where)
        mag = _number(doc, k, where, positive=True)
        rate = mag / eff if k == "speed_change_mps" else mag
        kw["accel"] = rate if kind == "accelerate" else -rate
    elif kind in ("turn", "pitch", "roll"):
        k = _one_of(doc, ["rate_dps", "angle_deg"], where)
        val = _number(doc, k, where)
        rate = (val / eff if k == "angle_deg" else val) * DEG
        kw[{"turn": "heading_rate", "pitch": "pitch_rate", "roll": "roll_rate"}[kind]] = rate
    elif kind == "maneuver":
        kw["accel"] = _number(doc, "accel_mps2", where, default=0.0)
        kw["heading_rate"] = _number(doc, "heading_rate_dps", where, default=0.0) * DEG
        kw["pitch_rate"] = _number(doc, "pitch_rate_dps", where, default=0.0) * DEG
        kw["roll_rate"] = _number(doc, "roll_rate_dps", where, default=0.0) * DEG
    return Segment(kind=kind, duration=dur, ramp=ramp, **kw)


_TOP_KEYS = {"name", "description", "imu_rate_hz", "output_rate_hz", "initial", "segments",
             "misalignment_deg", "lever_arm_m", "time_offset_s", "vertical_damping", "ins1", "ins2",
             "transfer", "events"}


def _transfer(doc, imu_rate, out_rate):
    if "transfer" not in doc:
        return None
    sec = _mapping(doc, "transfer", "")
    _no_unknown(sec, {"master_rate_hz", "master_latency_s", "imu2_rate_hz", "master_att_noise_deg",
                      "master_vel_noise_mps", "master_heading_wander_deg",
                      "master_heading_wander_tau_s", "master_alt_lsb_m"}, "transfer")
    master = _number(sec, "master_rate_hz", "transfer", default=out_rate, positive=True)
    latency = _number(sec, "master_latency_s", "transfer", default=0.0, minimum=0.0, maximum=0.2)
    imu2 = _number(sec, "imu2_rate_hz", "transfer", default=100.0, minimum=50.0, maximum=1000.0)
    for key, rate, of in (("master_rate_hz", master, out_rate), ("imu2_rate_hz", imu2, imu_rate)):
        r = of / rate
        if abs(r - round(r)) > 1e-9 or round(r) < 1:
            base = "output_rate_hz" if key == "master_rate_hz" else "imu_rate_hz"
            raise ScenarioError(f"transfer.{key}", f"{base} ({of:g}) must be an integer multiple "
                                f"of it ({rate:g})")
    errs = {k: _number(sec, k, "transfer", default=0.0, minimum=0.0)
            for k in ("master_att_noise_deg", "master_vel_noise_mps", "master_heading_wander_deg",
                      "master_alt_lsb_m")}
    tau = _number(sec, "master_heading_wander_tau_s", "transfer", default=60.0, positive=True)
    return Transfer(master, latency, imu2, master_heading_wander_tau_s=tau, **errs)


def parse(doc, name="scenario"):
    """Validate a scenario document (already loaded from JSON/YAML) into a Scenario."""
    if not isinstance(doc, dict):
        raise ScenarioError("", f"a scenario is a mapping at top level, got {type(doc).__name__}")
    _no_unknown(doc, _TOP_KEYS, "")
    imu_rate = _number(doc, "imu_rate_hz", "", default=400.0, positive=True)
    out_rate = _number(doc, "output_rate_hz", "", default=200.0, positive=True)
    ratio = imu_rate / out_rate
    if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
        raise ScenarioError("output_rate_hz", f"imu_rate_hz ({imu_rate:g}) must be an integer "
                            f"multiple of output_rate_hz ({out_rate:g})")
    ini = _mapping(doc, "initial", "")
    init_keys = {"lat_deg", "lon_deg", "alt_m", "heading_deg", "pitch_deg", "roll_deg", "speed_mps"}
    _no_unknown(ini, init_keys, "initial")
    initial = Initial(
        lat=_number(ini, "lat_deg", "initial", minimum=-85.0, maximum=85.0) * DEG,
        lon=_number(ini, "lon_deg", "initial", minimum=-180.0, maximum=360.0) * DEG,
        alt=_number(ini, "alt_m", "initial", default=0.0, minimum=-1000.0, maximum=20000.0),
        heading=_number(ini, "heading_deg", "initial", default=0.0) * DEG,
        pitch=_number(ini, "pitch_deg", "initial", default=0.0, minimum=-80.0, maximum=80.0) * DEG,
        roll=_number(ini, "roll_deg", "initial", default=0.0, minimum=-180.0, maximum=180.0) * DEG,
        speed=_number(ini, "speed_mps", "initial", default=0.0, minimum=0.0))
    segs = doc.get("segments")
    if not isinstance(segs, list) or not segs:
        raise ScenarioError("segments", "expected a non-empty list of segments")
    segments = [_segment(s, f"segments[{i}]") for i, s in enumerate(segs)]
    _check_motion(segments, initial)
    mis = _mapping(doc, "misalignment_deg", "")
    _no_unknown(mis, {"dtheta", "dgamma", "dpsi"}, "misalignment_deg")
    # any orientation (conventions' Euler form: dtheta the middle angle, within +-90)
    misalignment = tuple(_number(mis, k, "misalignment_deg", minimum=-lim, maximum=lim)
                         for k, lim in (("dtheta", 90.0), ("dgamma", 180.0), ("dpsi", 180.0)))
    damp = _mapping(doc, "vertical_damping", "", required=False)
    _no_unknown(damp, {"enabled", "time_constant_s"}, "vertical_damping")
    enabled = damp.get("enabled", True)
    if not isinstance(enabled, bool):
        raise ScenarioError("vertical_damping.enabled", f"expected true or false, got {enabled!r}")
    tau = _number(damp, "time_constant_s", "vertical_damping", default=20.0, positive=True)
    transfer = _transfer(doc, imu_rate, out_rate)
    duration = sum(sg.duration for sg in segments)
    evs = events_mod.parse(doc, duration, transfer is not None, ScenarioError, _number, _vector)
    desc = doc.get("description", "")
    if not isinstance(desc, str):
        raise ScenarioError("description", "expected a string")
    return Scenario(
        name=str(doc.get("name", name)), description=desc,
        imu_rate_hz=imu_rate, output_rate_hz=out_rate, initial=initial, segments=segments,
        misalignment_deg=misalignment,
        lever_arm_m=_vector(doc, "lever_arm_m", "", (0.0, 0.0, 0.0)),
        time_offset_s=_number(doc, "time_offset_s", "", default=0.0, minimum=-1.0, maximum=1.0),
        damping_tau_s=tau if enabled else None,
        ins=(_ins(doc, "ins1"), _ins(doc, "ins2")),
        transfer=transfer, source=doc, events=evs)


def _check_motion(segments, initial):
    """Speed never negative, static means standing still, pitch within +-80 deg."""
    speed, pitch = initial.speed, initial.pitch
    for i, s in enumerate(segments):
        if s.kind == "static" and abs(speed) > 1e-9:
            raise ScenarioError(f"segments[{i}]", f"static while moving at {speed:.3f} m/s (use cruise)")
        speed += s.accel * (s.duration - s.ramp)
        pitch += s.pitch_rate * (s.duration - s.ramp)
        if speed < -1e-9:
            raise ScenarioError(f"segments[{i}]", f"speed would become negative ({speed:.3f} m/s)")
        if abs(pitch) > 80.0 * DEG:
            raise ScenarioError(f"segments[{i}]", f"pitch would reach {pitch / DEG:.1f} deg (limit 80)")


def load_document(path):
    """Read a JSON or YAML scenario file into a plain document."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise ScenarioError("", f"cannot read {path}: {e.strerror}") from None
    if path.suffix.lower() in (".yaml", ".yml"):
        import yaml
        try:
            return yaml.safe_load(text)
        except yaml.YAMLError as e:
            raise ScenarioError("", f"not valid YAML: {e}") from None
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise ScenarioError("", f"not valid JSON: {e.msg} at line {e.lineno} column {e.colno}") from None


def preset_text(name):
    return resources.files("twinalign").joinpath("scenarios", f"{name}.json").read_text()


def event_spec(text):
    """An event from the command line: "TYPE key=value ..." (lists comma-separated), e.g.
    "mount_step t_s=300 step_arcsec=108,-72,360" -> the scenario document's form."""
    words = text.split()
    if not words:
        raise ScenarioError("--event", "empty")
    ev = {"type": words[0]}
    for w in words[1:]:
        key, eq, val = w.partition("=")
        if not eq or not key:
            raise ScenarioError(f"--event {words[0]}", f"expected key=value, got {w!r}")
        try:
            nums = [float(x) for x in val.split(",")]
        except ValueError:
            raise ScenarioError(f"--event {words[0]}.{key}", f"expected numbers, got {val!r}") from None
        ev[key] = nums if "," in val else (int(nums[0]) if key == "ins" else nums[0])
    return ev


def document(spec):
    """A preset name or a file path -> its document, validated (a Scenario parses from it).
    Raises ScenarioError."""
    doc = (json.loads(preset_text(spec)) if spec in PRESETS and not Path(spec).is_file()
           else load_document(spec))
    parse(doc)
    return doc


def load(spec, extra_events=()):
    """A preset name or a file path -> Scenario, with extra events (documents, event_spec)
    appended to its own. Raises ScenarioError."""
    if spec in PRESETS and not Path(spec).is_file():
        doc, name = json.loads(preset_text(spec)), spec
    else:
        doc, name = load_document(spec), Path(spec).stem
    if extra_events and isinstance(doc, dict):
        doc = dict(doc)
        doc["events"] = list(doc.get("events", [])) + list(extra_events)
    return parse(doc, name=name)
