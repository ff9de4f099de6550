"""twinalign-sim: simulate two INSs on one vehicle with a known misalignment."""

import argparse
import sys
import time
from pathlib import Path

from . import scenario, sim

EPILOG = """\
scenarios:
  presets: paper (default), straight, level, static, figure8, installed, aided; with INS2 a raw
  IMU (transfer alignment): car_swing, car_straight, aircraft, drone
  --show NAME prints a preset as JSON: copy it, edit it, pass the file to --scenario.
  Fields are documented in docs/scenarios.md.

output (in --out):
  ins1.csv, ins2.csv  INS output CSV (docs/conventions.md), one row per epoch
                      (transfer scenarios: ins1.csv and imu2.csv, the IMU CSV)
  truth.csv           INS1's true state in the same format
  truth.json          misalignment (arcsec), lever arm, time offset, realised IMU errors, seed
  trajectory.png, attitude.png, speed.png   (unless --no-plots)

examples:
  twinalign-sim --scenario paper --seed 1 --out out/paper
  twinalign-sim --show paper > my.json && twinalign-sim --scenario my.json --out out/my
  twinalign-sim --event "mount_step t_s=300 step_arcsec=108,-72,360" --out out/moved
"""


def build_parser():
    p = argparse.ArgumentParser(
        prog="twinalign-sim", description=__doc__.split(":", 1)[1].strip(),
        epilog=EPILOG, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenario", default="paper", metavar="NAME|FILE",
                   help="preset name or scenario file (.json, .yaml); default: paper")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0); each INS "
                   "draws from its own stream of it")
    p.add_argument("--out", type=Path, metavar="DIR", help="output folder (created)")
    p.add_argument("--ideal", action="store_true", help="leave out every IMU error")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG figures")
    p.add_argument("--show", metavar="NAME", choices=scenario.PRESETS,
                   help="print a preset scenario as JSON and exit")
    p.add_argument("--list", action="store_true", help="list the presets and exit")
    p.add_argument("--event", action="append", default=[], metavar="'TYPE key=value ...'",
                   help="add a change during the drive (repeatable): mount_step t_s= "
                   "step_arcsec=; lever_step t_s= step_m=; ins_jump ins= t_s= att_arcsec= "
                   "vel_mps= pos_m= (docs/scenarios.md, events)")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing but errors")
    return p


def main(argv=None):
    args = build_parser().parse_args(argv)
    if args.list:
        for name in scenario.PRESETS:
            sc = scenario.load(name)
            print(f"{name:12s} {sc.profile.duration:6.0f} s  {sc.description}")
        return 0
    if args.show:
        sys.stdout.write(scenario.preset_text(args.show))
        return 0
    if args.out is None:
        print("twinalign-sim: error: --out DIR is required (see --help)", file=sys.stderr)
        return 2
    if args.seed < 0:
        print("twinalign-sim: error: --seed must be >= 0", file=sys.stderr)
        return 2
    try:
        sc = scenario.load(args.scenario, [scenario.event_spec(e) for e in args.event])
    except scenario.ScenarioError as e:
        print(f"twinalign-sim: error: {args.scenario}: {e}", file=sys.stderr)
        return 2
    if sc.transfer is not None:
        return transfer(sc, args)
    t0 = time.perf_counter()
    res = sim.simulate(sc, seed=args.seed, ideal=args.ideal)
    t_sim = time.perf_counter() - t0
    try:
        sim.write_outputs(res, args.out)
        if not args.no_plots:
            from . import plots
            plots.simulation_figures(res, args.out)
    except OSError as e:
        print(f"twinalign-sim: error: writing {args.out}: {e.strerror}", file=sys.stderr)
        return 1
    if not args.quiet:
        m = sc.misalignment_deg
        print(f"scenario {sc.name}: {res.t_true[-1]:.0f} s, {len(res.t_true)} epochs per INS "
              f"at {sc.output_rate_hz:g} Hz (IMU {sc.imu_rate_hz:g} Hz), seed {args.seed}")
        print(f"misalignment dtheta {m[0] * 3600:.3f}\"  dgamma {m[1] * 3600:.3f}\"  "
              f"dpsi {m[2] * 3600:.3f}\"")
        for ev in sc.events:
            print(f"at {ev.t_s:g} s: {describe(ev)}")
        print(f"simulated in {t_sim:.1f} s; wrote {args.out}/")
    return 0


def describe(ev):
    if ev.kind == "mount_step":
        return "INS2's mounting turns by dtheta %g\" dgamma %g\" dpsi %g\"" % ev.step_arcsec
    if ev.kind == "lever_step":
        return "INS2 moves by %g %g %g m (right, forward, up)" % ev.step_m
    return (f"INS{ev.ins}'s solution jumps: attitude %g %g %g\" (E, N, U), velocity %g %g %g m/s, "
            "position %g %g %g m" % (ev.att_arcsec + ev.vel_mps + ev.pos_m))


def transfer(sc, args):
    """A scenario with a transfer section: INS1's records and INS2's IMU increments."""
    from . import transfer_sim
    if args.ideal:
        print("twinalign-sim: error: --ideal is for two INSs (a transfer scenario: give ins2.imu "
              "no errors instead)", file=sys.stderr)
        return 2
    t0 = time.perf_counter()
    res = transfer_sim.simulate(sc, seed=args.seed)
    t_sim = time.perf_counter() - t0
    try:
        transfer_sim.write_outputs(res, args.out)
    except OSError as e:
        print(f"twinalign-sim: error: writing {args.out}: {e.strerror}", file=sys.stderr)
        return 1
    if not args.quiet:
        m, tr = sc.misalignment_deg, sc.transfer
        print(f"scenario {sc.name} (transfer alignment): {res.t_true[-1]:.0f} s, "
              f"{len(res.t_master)} INS1 records at {tr.master_rate_hz:g} Hz "
              f"({tr.master_latency_s * 1e3:g} ms late), {len(res.imu_t)} IMU samples at "
              f"{tr.imu2_rate_hz:g} Hz, seed {args.seed}")
        print(f"misalignment dtheta {m[0] * 3600:.3f}\"  dgamma {m[1] * 3600:.3f}\"  "
              f"dpsi {m[2] * 3600:.3f}\"; time offset {transfer_sim.time_offset(sc) * 1e3:g} ms")
        print(f"simulated in {t_sim:.1f} s; wrote {args.out}/ (ins1.csv, imu2.csv, truth.csv, "
              "truth.json; no plots)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
