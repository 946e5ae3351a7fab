"""The quadruped experiment's reports of its closed loop's parts: each gait's part after a
readout switch, and the gait after a lateral push."""

from __future__ import annotations

import numpy as np

from origami_mj.robots.gait_phase import phase_aligned_mse

from .gaits import expected_lags

__all__ = ["aligned_mse", "parts_report", "push_report"]


def aligned_mse(robot, cl, gait, start, stop) -> float:
    """The phase-aligned MSE of the closed loop's outputs against ``gait`` over samples
    [start, stop)."""
    # a switch or a push shifts the oscillation's phase: compare shapes over the
    # best shift within one period, the same measure as the main report's
    return phase_aligned_mse(cl.outputs[start:stop], cl.time[start:stop],
                             lambda t: robot.targets(t, gait), robot.frequency,
                             robot.sample_period)

def parts_report(robot, cl, headings, sequence, bounds, ns, nr) -> dict:
    """``parts`` (each gait's part of the closed loop) and ``switched_to``."""
    ax = robot.travel_axis
    parts = []
    for i, gname in enumerate(sequence):
        a, b = bounds[i], bounds[i + 1]
        a_set = a + ns + (nr if i else 0)
        seconds = (b - a) * robot.sample_period
        d_part = float(cl.com[b - 1, ax] - cl.com[a, ax])
        parts.append({
            "gait": gname, "at": float(cl.time[a] - cl.time[0]), "seconds": seconds,
            "displacement": d_part,
            "speed_body_lengths_per_s": d_part / seconds / robot.body_length,
            "heading_change_deg": float(np.degrees(headings[b] - headings[a])),
            "mse_phase_aligned": aligned_mse(robot, cl, gname, a_set, b),
            "amplitude": np.ptp(cl.outputs[a_set:b, :4], axis=0).tolist(),
            **robot._lags(cl, a_set, b),
            "phase_lags_expected": expected_lags(gname).tolist()})
    return {"parts": parts,
            "switched_to": {k: v for k, v in parts[1].items()
                            if k not in ("seconds", "displacement",
                                         "speed_body_lengths_per_s")}}

def push_report(robot, cl, push, main_seconds, ns, end_main) -> dict:
    """The lateral push's shift, and the gait after it."""
    ax = robot.travel_axis
    k0 = int(round(main_seconds / 3.0 / robot.sample_period))
    after = k0 + ns
    lat = cl.com[k0:after, 1 - ax] - cl.com[k0, 1 - ax]
    v_after = (cl.com[end_main - 1, ax] - cl.com[after, ax]) / \
        max(robot.sample_period, (end_main - 1 - after) * robot.sample_period)
    return {"impulse": push, "at": main_seconds / 3.0,
            "lateral_shift": float(lat[np.argmax(np.abs(lat))]),
            "mse_phase_aligned": aligned_mse(robot, cl, robot.gait, after, end_main),
            "speed_after_body_lengths_per_s": float(v_after / robot.body_length),
            **robot._lags(cl, after, end_main)}
