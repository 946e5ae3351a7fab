"""Figure 3.5: gait-length maps of the two-segment Kresling module, resumable, as a PNG.

    python examples/mechanics_gait_sweep.py [--out out/mechanics] [--json]
        [--lambdas 0.55,0.6,...] [--l0 0.005,0.010,0.015,0.020] [--increments 150]

Each (lambda_I, lambda_II, L0) result is appended to <out>/gait_sweep.jsonl as soon as it
is computed; rerunning the same command resumes an interrupted sweep (finished keys are
skipped). Writes <out>/gait_maps.png (colour: normalized gait length; symbols: the failure
modes of Section 3.4.3). N = 8, P = 30 mm as in the figure. With --json prints the
records (lengths in m).
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

from origami_mj.mechanics.gait_sweep import gait_sweep, plot_gait_maps  # noqa: E402


def _floats(text, name):
    try:
        return [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise ValueError(f"{name}={text!r} is invalid: must be comma-separated numbers")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join("out", "mechanics"))
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--lambdas", default="0.55,0.6,0.65,0.7,0.75,0.8,0.85,0.9,0.95,1.0",
                    help="angle ratios used for both lambda_I and lambda_II")
    ap.add_argument("--l0", default="0.005,0.010,0.015,0.020", help="L0 values, m")
    ap.add_argument("--increments", type=int, default=150)
    args = ap.parse_args(argv)
    lam = _floats(args.lambdas, "lambdas")
    L0 = _floats(args.l0, "l0")
    os.makedirs(args.out, exist_ok=True)
    recs = gait_sweep(lam, lam, L0, os.path.join(args.out, "gait_sweep.jsonl"),
                      n_increments=args.increments, progress=not args.json)
    plot_gait_maps(recs, lam, lam, L0, os.path.join(args.out, "gait_maps.png"))
    if args.json:
        print(json.dumps(recs, indent=1))
    else:
        modes = collections.Counter(r["mode"] for r in recs)
        print(f"{len(recs)} points: " + ", ".join(f"{k} {v}" for k, v in sorted(modes.items())))
        print(f"map in {os.path.join(args.out, 'gait_maps.png')}")


if __name__ == "__main__":
    main()
