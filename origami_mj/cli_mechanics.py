"""Quasi-static mechanics commands of ``origami-mj`` (Chapters 2-4); no MuJoCo here.

    origami-mj kresling --sides 8 --side-length 0.030 --angle-ratio 0.8 --l0 0.015 --json
    origami-mj cycle --segment 8,0.030,0.8,0.015 --segment 8,0.030,0.6,0.005 --json
    origami-mj figures --out DIR [--quick]

Lengths are metres; ``energy_barrier`` is the normalized strain energy E = eps^2 / 2 of
Eq. 3.11 at the barrier top (times the sheet stiffness K, J, for an energy).
"""

from __future__ import annotations

import json
import math


def _clean(v):
    """JSON-safe copy: NaN/inf -> None, numpy scalars/arrays -> Python."""
    if isinstance(v, dict):
        return {k: _clean(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_clean(x) for x in v]
    if hasattr(v, "tolist"):
        return _clean(v.tolist())
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


def kresling_summary(n_sides: int, side_length: float, angle_ratio: float, l0: float) -> dict:
    """What ``origami-mj kresling`` prints: the segment's states and barrier (SI units)."""
    from origami_mj.mechanics.kresling_energy import KreslingSegment

    seg = KreslingSegment(n_sides, side_length, angle_ratio, l0)
    out = seg.describe()
    lb, eb = seg.energy_barrier()
    out.update(bistable=bool(seg.is_bistable), stable_lengths=list(seg.stable_lengths),
               energy_barrier=float(eb), barrier_length=lb)
    return _clean(out)


def parse_segment(text: str):
    """'N,P,lambda,L0' (sides, side length m, angle ratio, L0 m) -> KreslingSegment."""
    from origami_mj.mechanics.kresling_energy import KreslingSegment

    parts = text.split(",")
    if len(parts) != 4:
        raise ValueError(f"--segment {text!r} is invalid: must be SIDES,SIDE_LENGTH,ANGLE_RATIO,L0 "
                         "(e.g. 8,0.030,0.8,0.015; lengths in m)")
    try:
        n, p, lam, l0 = int(parts[0]), float(parts[1]), float(parts[2]), float(parts[3])
    except ValueError:
        raise ValueError(f"--segment {text!r} is invalid: SIDES must be an integer and "
                         "SIDE_LENGTH, ANGLE_RATIO, L0 numbers") from None
    return KreslingSegment(n, p, lam, l0)


def cycle_summary(segments, n_increments: int = 400) -> dict:
    """What ``origami-mj cycle`` prints: the stretch/compress sweeps' jumps and the gait."""
    from origami_mj.mechanics.equilibrium_path import actuation_cycle, stretch_and_compress

    if len(segments) < 2:
        raise ValueError(f"--segment given {len(segments)} time(s) is invalid: "
                         "a driving module needs at least 2 segments")
    if n_increments < 2:
        raise ValueError(f"--increments={n_increments} is invalid: must be an integer >= 2")
    for i, s in enumerate(segments):
        if not s.is_bistable:
            raise ValueError(f"--segment {i + 1} (lambda={s.angle_ratio}, L0={s.contracted_length} m)"
                             " is invalid: monostable; each segment must be bistable "
                             "(lambda > 0.5, or lambda < 0.5 with L0 > L0*)")
    up, down = stretch_and_compress(segments, n_increments)
    cyc = actuation_cycle(up, down)
    jumps = []
    for path in (up, down):
        for j in path.jumps:
            jumps.append({"direction": path.direction,
                          "total_length": 0.5 * float(path.total_length[j - 1] + path.total_length[j]),
                          "before": [float(v) for v in path.lengths[j - 1]],
                          "after": [float(v) for v in path.lengths[j]]})
    return _clean({
        "segments": [s.describe() for s in segments],
        "increments": n_increments,
        "total_length_range": [float(up.total_length[0]), float(up.total_length[-1])],
        "jumps": jumps,
        "cycle_valid": cyc.valid, "reason": cyc.reason,
        "gait_length": cyc.gait_length,
        "normalized_gait_length": cyc.normalized_gait_length,
        "cutoff_lengths": list(cyc.cutoff_lengths),
        "points": {k: {"total_length": v["total_length"], "lengths": list(v["lengths"])}
                   for k, v in cyc.points.items()},
    })


def _print(out: dict, as_json: bool) -> None:
    if as_json:
        print(json.dumps(_clean(out), indent=2, allow_nan=False))
    else:
        for k, v in out.items():
            print(f"{k:>26}: {v}")


def cmd_kresling(args) -> int:
    _print(kresling_summary(args.sides, args.side_length, args.angle_ratio, args.l0), args.json)
    return 0


def cmd_cycle(args) -> int:
    segs = [parse_segment(s) for s in (args.segment or [])]
    if args.plot:
        from origami_mj.atomic import prepare_output

        if len(segs) != 2:
            raise ValueError(f"--plot with {len(segs)} segments is invalid: the Figure 3.3(b) "
                             "plot is of a two-segment module")
        prepare_output(args.plot)  # a folder or an unwritable place fails before the work
    out = cycle_summary(segs, args.increments)
    if args.plot:
        from origami_mj.mechanics.figures import fig_actuation_cycle

        # the path actually written (".png" is added to a name without an extension)
        out["plot"] = fig_actuation_cycle(args.plot, segments=segs)["path"]
    _print(out, args.json)
    return 0


def cmd_figures(args) -> int:
    from origami_mj.mechanics.figures import write_all

    res = write_all(args.out, quick=args.quick)
    if args.json:
        print(json.dumps(_clean(res), indent=2, allow_nan=False))
    else:
        for path in res["files"]:
            print(path)
    return 0


def register(sub) -> None:
    """Add this module's sub-commands to the ``origami-mj`` sub-parser ``sub``."""
    from origami_mj.cli_types import count

    # plain int/float here: KreslingSegment checks them with the names of Eq. 3.1-3.9
    pk = sub.add_parser("kresling", help="stable lengths and energy barrier of a Kresling segment")
    pk.add_argument("--sides", type=int, default=8, help="polygon sides N (>= 3)")
    pk.add_argument("--side-length", type=float, default=0.030, help="polygon side P, m")
    pk.add_argument("--angle-ratio", type=float, default=0.8, help="lambda in (0, 1]")
    pk.add_argument("--l0", type=float, default=0.015, help="length at state (0), m (>= 0)")
    pk.add_argument("--json", action="store_true")
    pk.set_defaults(func=cmd_kresling)

    pc = sub.add_parser("cycle", help="equilibrium paths and actuation cycle of serial Kresling segments")
    pc.add_argument("--segment", action="append", metavar="N,P,LAMBDA,L0",
                    help="one segment (sides, side length m, angle ratio, L0 m); repeat, >= 2")
    pc.add_argument("--increments", type=count(2, 100000), default=400,
                    help="total-length increments per sweep")
    pc.add_argument("--plot", metavar="PNG", help="write the Figure 3.3(b) actuation-cycle plot here")
    pc.add_argument("--json", action="store_true")
    pc.set_defaults(func=cmd_cycle)

    pf = sub.add_parser("figures", help="write the quasi-static figures (Chapters 2-4) as PNG")
    pf.add_argument("--out", default="out/figures", help="folder for the PNG files")
    pf.add_argument("--quick", action="store_true", help="coarse grids (seconds)")
    pf.add_argument("--json", action="store_true")
    pf.set_defaults(func=cmd_figures)
