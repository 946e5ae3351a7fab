"""origami_mj.robots.slip: per-switch anchor slip on synthetic data, and on the crawler."""

import math

import numpy as np
import pytest

from origami_mj.robots.slip import holding_anchor, switch_slips, total_slip


def _synthetic():
    """Two anchors, 1 kHz, switch 0 -> 1 at t = 1 s and 1 -> 0 at t = 2 s (forward gait).

    Anchor 0 holds until 1 s but slides back 2 mm over [0.9, 1.0); anchor 1 takes over
    and slides back 1 mm over [1.0, 1.05], then holds; meanwhile the free anchor moves
    forward (that is the gait, not slip).
    """
    t = np.arange(0, 3.0, 1e-3)
    x0 = np.zeros_like(t)
    x0 -= 2e-3 * np.clip((t - 0.9) / 0.1, 0, 1)            # slip of the holder before
    x0 += 0.03 * np.clip((t - 1.0) / 1.0, 0, 1)            # free: moves forward
    x1 = 0.1 + 0.03 * np.clip(t / 1.0, 0, 1)               # free until 1 s
    x1 -= 1e-3 * np.clip((t - 1.0) / 0.05, 0, 1)           # slip of the new holder
    f = np.zeros((len(t), 2))
    f[:, 0] = np.where((t < 1.0) | (t >= 2.0), 0.2, 0.0)
    f[:, 1] = np.where((t >= 1.0) & (t < 2.0), 0.2, 0.0)
    return t, np.column_stack([x0, x1]), f


def test_slip_before_and_after_each_switch():
    t, x, f = _synthetic()
    h = holding_anchor(f)
    s = switch_slips(t, x, h, direction=1, pre=0.25, post=0.25, names=("tail", "head"))
    assert [(round(e["time"], 6), e["from"], e["anchor"]) for e in s] == [
        (1.0, "tail", "head"), (2.0, "head", "tail")]
    assert s[0]["slip_before"] == pytest.approx(2e-3, rel=1e-6)
    assert s[0]["slip_after"] == pytest.approx(1e-3, rel=1e-6)
    assert s[0]["slip"] == pytest.approx(3e-3, rel=1e-6)
    assert s[0]["net"] == pytest.approx(-3e-3, rel=1e-6)
    assert s[1]["slip"] == pytest.approx(0.0, abs=1e-12)  # nothing slips around t = 2 s
    assert total_slip(s) == pytest.approx(3e-3, rel=1e-6)
    # the window is clipped: a short post window sees only part of the new holder's slip
    s2 = switch_slips(t, x, h, direction=1, pre=0.0, post=0.025)
    assert s2[0]["slip_before"] == 0.0
    assert s2[0]["slip_after"] == pytest.approx(0.5e-3, rel=1e-2)


def test_direction_decides_what_is_slip():
    t, x, f = _synthetic()
    h = holding_anchor(f)
    fwd = switch_slips(t, x, h, direction=1, pre=0.25, post=0.25)
    back = switch_slips(t, x, h, direction=-1, pre=0.25, post=0.25)
    # the backward-moving holders are slip for a forward crawler, not for a backward one
    assert fwd[0]["slip"] > 0 and back[0]["slip"] == 0.0
    assert back[0]["net"] == fwd[0]["net"]


def test_none_holding_contributes_nothing_and_chatter_is_merged():
    t = np.arange(0, 1.0, 1e-3)
    x = np.column_stack([-0.01 * t, -0.01 * t])       # both drift back all the time
    f = np.zeros((len(t), 2))
    f[t < 0.5, 0] = 0.1                               # anchor 0 holds, then nobody
    assert list(np.unique(holding_anchor(f))) == [-1, 0]
    s = switch_slips(t, x, holding_anchor(f), pre=0.1, post=0.1)
    assert len(s) == 1 and s[0]["anchor"] == "none"
    assert s[0]["slip_after"] == 0.0 and s[0]["slip_before"] == pytest.approx(1e-3, rel=1e-2)
    # two pads sharing the load, the larger force swapping every 5 ms
    g = np.zeros((len(t), 2))
    g[:, 0] = 0.1 + 0.01 * np.sign(np.sin(2 * math.pi * t / 0.01))
    g[:, 1] = 0.1
    g[t >= 0.5, 0] = 0.0
    raw = holding_anchor(g)
    assert np.count_nonzero(np.diff(raw)) > 50
    merged = holding_anchor(g, time=t, min_dwell=0.05)
    assert np.count_nonzero(np.diff(merged)) <= 2


def test_bad_input_raises():
    t, x, f = _synthetic()
    h = holding_anchor(f)
    with pytest.raises(ValueError, match="direction"):
        switch_slips(t, x, h, direction=0)
    with pytest.raises(ValueError, match="holder"):
        switch_slips(t, x, h + 5)
    with pytest.raises(ValueError, match="anchor_x"):
        switch_slips(t, x[:-1], h)
    with pytest.raises(ValueError, match="time"):
        switch_slips(t[::-1], x, h)
    with pytest.raises(ValueError, match="pre"):
        switch_slips(t, x, h, pre=-1.0)
    with pytest.raises(ValueError, match="names"):
        switch_slips(t, x, h, names=("a",))
    with pytest.raises(ValueError, match="floor"):
        holding_anchor(f, floor=-1.0)
    with pytest.raises(ValueError, match="time"):
        holding_anchor(f, min_dwell=0.1)
    with pytest.raises(ValueError, match="forces"):
        holding_anchor(np.full((3, 2), np.nan))


# ---- physics: the compliant crawler's pads slip more with less friction ------------------

def test_low_friction_pads_slip_more():
    from origami_mj.robots.compliant_crawler.robot import compliant_analysis, design_crawler

    out = {}
    for mu in (0.1, 0.01, 0.003):
        cr = design_crawler("forward", cycle_period=4.0, design="bidirectional",
                            preset="fast", friction=mu)
        out[mu] = compliant_analysis(cr.run(2))
    slip = {mu: g["slip_per_cycle"] for mu, g in out.items()}
    # measured (4 s cycles, fast preset): 3.7, 7.4, 9.6 mm per cycle; the Segment II pad
    # taking over after the stretching jump slides 1.9, 5.9, 7.7 mm
    assert slip[0.003] > slip[0.01] > slip[0.1]
    assert slip[0.003] > 2 * slip[0.1]
    at_ii = {mu: max(s["slip"] for s in g["switch_slips"] if s["anchor"] == "II")
             for mu, g in out.items()}
    assert at_ii[0.003] > 3 * at_ii[0.1]
    for g in out.values():
        assert all(s["slip"] >= 0 and s["anchor"] in ("B1", "B2", "II", "none")
                   for s in g["switch_slips"])
    # (the gait itself is not smaller: the free end rides on frictionless skids, so a
    # holding pad resists only inertia and damping; 0.003 still gives ~34 mm per cycle)
