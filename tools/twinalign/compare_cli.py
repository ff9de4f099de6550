"""twinalign-compare: score an estimate CSV against the simulator's truth.json and plot it."""

import argparse
import sys
from pathlib import Path

import numpy as np

from . import estimate


def main(argv=None):
    p = argparse.ArgumentParser(prog="twinalign-compare", description=__doc__.split(":", 1)[1].strip())
    p.add_argument("--est", required=True, type=Path, help="estimate CSV (twinalign --out)")
    p.add_argument("--truth", required=True, type=Path, help="truth.json of twinalign-sim")
    p.add_argument("--out", type=Path, help="folder for convergence.png and residual.png")
    p.add_argument("--title", default="", help="figure title suffix")
    args = p.parse_args(argv)
    try:
        est = estimate.read(args.est)
        truth = estimate.truth_angles(args.truth)
    except (OSError, ValueError, KeyError) as e:
        print(f"twinalign-compare: error: {e}", file=sys.stderr)
        return 1
    t, err, sig = estimate.errors(est, truth)
    if len(t) == 0:
        print(f"twinalign-compare: error: {args.est}: no estimate rows", file=sys.stderr)
        return 1
    conv = est.get("converged", np.zeros_like(t)).astype(int)
    head5, head1 = '|err| < 5" from', '|err| < 1" from'
    print(f"{'axis':7s} {'truth':>10s} {'estimate':>10s} {'error':>8s} {'sigma':>7s}  "
          f"{head5:>16s} {head1:>16s}  flag")
    s5, s1 = estimate.settle_time(t, err, 5.0), estimate.settle_time(t, err, 1.0)
    for k, a in enumerate(estimate.AXES):
        flag = "converged" if conv[-1] & (1 << k) else "not converged"
        print(f"{a:7s} {truth[k]:10.3f} {truth[k] + err[-1, k]:10.3f} {err[-1, k]:8.3f} "
              f"{sig[-1, k]:7.3f}  {s5[k]:14.1f} s {s1[k]:14.1f} s  {flag}")
    print(f"(arcsec; final epoch t = {t[-1]:.1f} s)")
    if args.out:
        args.out.mkdir(parents=True, exist_ok=True)
        for path in estimate.figures(est, truth, args.out, args.title):
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
