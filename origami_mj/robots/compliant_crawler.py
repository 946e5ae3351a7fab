"""The compliant bidirectional crawler of Chapter 4 on the ground, driven by one actuator.

The only input is the commanded total length of the driving module
(:mod:`origami_mj.mjcf.compliant_module`: Segment I the nested tristable, Segment II the
bistable, as closed MuJoCo linkages with hinge stiffnesses K2, K3), a triangle wave over
the length range of one actuation cycle of Figure 4.2(b), passing each of the cycle's two
jumps by ``margin`` (:func:`cycle_range`):

* Cycle-1 (forward): stretching jump b -> c (Segment I extends, II contracts), compressing
  jump i -> j (I contracts, II extends);
* Cycle-2 (backward): stretching jump d -> e (I contracts to its semi-contracted state,
  II extends), compressing jump g -> h (I extends, II contracts).

The snap-throughs, the inner split of Segment I (which of B-1 / B-2 is contracted) and
which anchor carries the robot emerge from the simulation; nothing is scripted.

Designs. With Table 4.1's geometry the mechanics model
(:data:`~origami_mj.mechanics.compliant.CYCLE_DESIGNS`) found no single stiffness set
with both cycles (the later geometry search did: see below); its two nearest designs
(Segment II's K3 halved; K2_II = 0 for Cycle-2, K2_II = 0.6 K2c for Cycle-1) each have
one. :func:`design_crawler` builds the crawler of either, with the quasi-static
references in :data:`QS_CYCLES`. :func:`cycle_ranges` gives both ranges for a design whose
:class:`BidirectionalCycles` is valid (four jumps; for the design below use
``bidirectional_cycles(..., require_interleave=False)``).

ONE design with both cycles (``design_crawler(direction, design="bidirectional")``,
:data:`~origami_mj.mechanics.compliant.BIDIRECTIONAL_DESIGN`, anchors
:data:`BIDIRECTIONAL_CUTOFFS`): the same MuJoCo robot driven through Cycle-1's range
(94.0-133.3 mm) crawls +28.2 mm/cycle and through Cycle-2's (135.6-161.1 mm)
-14.0 mm/cycle (T = 8 s, cycles 2-3; quasi-static gaits 34.3 and 20.5 mm). The anchor
cut-offs trade the two: (30, 30, 67) mm gives +35.9 / -12.1, (34, 34, 58) mm +17.3 / -20.1.

Measured (T = 8 s per cycle, 0.5 ms step, cycles 2-3; the first starts from state (0, 0)):
Cycle-1 design +39.7 mm/cycle (quasi-static 40.1 mm), Cycle-2 design -34.0 mm/cycle
(quasi-static 25.5 mm; the wave passes each jump by 2.5 mm and the dynamic jumps land
further, at 178.6 / 149.9 mm against the quasi-static 176.3 / 150.8 mm); forward jumps
within 1 mm of the quasi-static total lengths; about 14-20x real time.

:meth:`CompliantCrawler.run` steps through ``mujoco.rollout`` and returns a
:class:`CompliantRecord`: the shared
:class:`~origami_mj.robots.kresling_crawler.CrawlerRecord` (``lengths`` = (Segment I,
Segment II), tail force = B-1 + B-2 pads, head force = Segment II pad) plus the inner
lengths and per-anchor pad forces; :func:`~origami_mj.robots.kresling_crawler.gait_analysis`
gives the snap-throughs, anchor switches and head displacement per cycle. :func:`sweep`
is the slow stretch-and-compress sweep of the module held at its tail (no ground).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np
from mujoco import rollout

from origami_mj.mechanics.compliant import (
    CYCLE_DESIGNS,
    BidirectionalCycles,
    DrivingModule,
    bidirectional_module,
    module_paths,
    reversal_cycles,
    table_4_1_module,
)
from origami_mj.mjcf.compliant_module import (
    ELEMENTS,
    CompliantModuleSpec,
    build_compliant_module,
)
from origami_mj.patterns.pattern import require

from .kresling_crawler import CrawlerRecord, gait_analysis, rollout_command

__all__ = [
    "BIDIRECTIONAL_CUTOFFS",
    "QS_BIDIRECTIONAL",
    "QS_CYCLES",
    "CompliantCrawler",
    "CompliantRecord",
    "cycle_range",
    "cycle_ranges",
    "design_crawler",
    "gait_analysis",
    "quasi_static_cycle",
    "sweep",
]

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS


#: Quasi-static reference cycles of the two designs of
#: :data:`origami_mj.mechanics.compliant.CYCLE_DESIGNS` (``reversal_cycles`` on
#: ``module_paths(module, 160)``; recompute with :func:`quasi_static_cycle`):
#: total lengths (m) of the stretching and compressing jumps and the gait (m).
QS_CYCLES = {
    "forward": {"design": "cycle_1_forward", "stretch_jump": 0.15180, "compress_jump": 0.11172,
                "gait": 0.04008},
    "backward": {"design": "cycle_2_backward", "stretch_jump": 0.17630,
                 "compress_jump": 0.15084, "gait": 0.02546},
}


#: Quasi-static cycles of the ONE bidirectional design
#: :data:`~origami_mj.mechanics.compliant.BIDIRECTIONAL_DESIGN` (``reversal_cycles`` on
#: ``module_paths(bidirectional_module(), 160)``), as :data:`QS_CYCLES`.
QS_BIDIRECTIONAL = {
    "forward": {"design": "bidirectional", "stretch_jump": 0.13080, "compress_jump": 0.09648,
                "gait": 0.03432},
    "backward": {"design": "bidirectional", "stretch_jump": 0.15862,
                 "compress_jump": 0.13811, "gait": 0.02051},
}


#: Anchor cut-offs (B-1, B-2, Segment II), m, of the bidirectional design's crawler (its
#: inner mechanisms are shorter than Table 4.1's: stable 15 / 44 mm against 21 / 56 mm).
#: Picked from a small grid (B-1/B-2 28-38 mm, Segment II 58-70 mm; 8 s cycles): larger
#: Segment II cut-offs favour Cycle-1, smaller ones Cycle-2; this one keeps both.
BIDIRECTIONAL_CUTOFFS = (0.032, 0.032, 0.065)


def quasi_static_cycle(module: DrivingModule, direction: str, n_increments: int = 160):
    """The quasi-static :class:`ReversalCycle` of ``module`` going ``direction`` (slow)."""
    require(direction in ("forward", "backward"), "direction", direction,
            "'forward' or 'backward'")
    paths = module_paths(module, n_increments)
    cycles = [c for c in reversal_cycles(module, paths, n_increments) if c.direction == direction]
    require(len(cycles) > 0, "module", module, f"a design with a {direction} cycle")
    return max(cycles, key=lambda c: c.gait_length)


def cycle_range(stretch_jump: float, compress_jump: float, margin: float = 2.5e-3) -> tuple:
    """Triangle-wave range (min, max), m: ``margin`` past each jump of the cycle."""
    require(margin > 0, "margin", margin, "> 0 m")
    require(compress_jump < stretch_jump, "compress_jump", compress_jump,
            f"< stretch_jump = {stretch_jump} m (a cycle with positive gait)")
    return compress_jump - margin, stretch_jump + margin


def cycle_ranges(cyc: BidirectionalCycles, margin: float = 2.5e-3) -> dict:
    """Cycle-1 ('forward': j..c) and Cycle-2 ('backward': h..e) ranges of a four-jump design."""
    require(cyc.valid, "cyc", cyc.reason, "a valid four-jump BidirectionalCycles")
    lt = {k: v["total_length"] for k, v in cyc.points.items()}
    return {"forward": cycle_range(lt["c"], lt["j"], margin),
            "backward": cycle_range(lt["e"], lt["h"], margin)}


def design_crawler(direction: str, cycle_period: float = 8.0, design=None,
                   **spec_kw) -> CompliantCrawler:
    """The crawler driven through the ``direction`` cycle of a design.

    ``design`` None: the :data:`CYCLE_DESIGNS` design of that direction (one design per
    direction, references :data:`QS_CYCLES`); ``"bidirectional"``: the ONE design
    :data:`~origami_mj.mechanics.compliant.BIDIRECTIONAL_DESIGN` with both cycles
    (references :data:`QS_BIDIRECTIONAL`), the same module for either direction, only
    the actuator's length range differs; or a :class:`DrivingModule` (its cycle is found
    by :func:`quasi_static_cycle`, about a minute).
    """
    require(direction in QS_CYCLES, "direction", direction, "'forward' or 'backward'")
    if design is None:
        ref = QS_CYCLES[direction]
        mod = table_4_1_module(**CYCLE_DESIGNS[ref["design"]])
    elif isinstance(design, str):
        require(design == "bidirectional", "design", design,
                "None, 'bidirectional' or a DrivingModule")
        ref = QS_BIDIRECTIONAL[direction]
        mod = bidirectional_module()
        spec_kw.setdefault("cutoffs", BIDIRECTIONAL_CUTOFFS)
    else:
        require(isinstance(design, DrivingModule), "design", design,
                "None, 'bidirectional' or a DrivingModule")
        mod = design
        c = quasi_static_cycle(mod, direction)
        ref = {"stretch_jump": c.stretch_jump["total_length"],
               "compress_jump": c.compress_jump["total_length"]}
    spec = CompliantModuleSpec(module=mod, ground=True, **spec_kw)
    lo, hi = cycle_range(ref["stretch_jump"], ref["compress_jump"])
    return CompliantCrawler(spec, lo, hi, cycle_period)


@dataclass
class CompliantRecord:
    """A crawler run: the shared :class:`CrawlerRecord` plus compliant-specific series."""

    record: CrawlerRecord
    inner_lengths: np.ndarray   # (T, 2) B-1, B-2 lengths, m
    pad_forces: np.ndarray      # (T, 3) normal force on the B-1, B-2, Segment II pads, N


class CompliantCrawler:
    """The Chapter 4 crawler on flat ground with a triangle-wave total-length command.

    Args:
        spec: module/crawler parameters (``ground`` is forced on).
        min_length, max_length: the triangle wave's total-length range, m.
        cycle_period: s per actuation cycle.
    """

    def __init__(self, spec: CompliantModuleSpec, min_length: float, max_length: float,
                 cycle_period: float = 4.0):
        require(isinstance(spec, CompliantModuleSpec), "spec", spec, "a CompliantModuleSpec")
        require(spec.ground, "spec.ground", spec.ground, "True (the crawler needs the ground)")
        require(0 < min_length < max_length, "min_length", min_length,
                f"in (0, max_length={max_length})")
        require(cycle_period > 0, "cycle_period", cycle_period, "> 0 s")
        self.spec = spec
        self.min_length, self.max_length = float(min_length), float(max_length)
        self.cycle_period = float(cycle_period)
        self.model, self.xml = build_compliant_module(spec)
        self.data = mujoco.MjData(self.model)
        L = spec.initial_lengths
        self.initial_length = L["segI"] + L["segII"]
        self._L0 = L
        m = self.model
        self._adr = {n: m.joint(n).qposadr[0] for n in
                     ("root_x", "inner1_length", "segI_length", "segII_length")}
        self._touch = [m.sensor(f"pad_{k}").adr[0] for k in ELEMENTS]

    def commanded_length(self, t):
        """Total length, m: initial -> ``min_length`` over a quarter period, then a
        triangle wave min -> max -> min of period ``cycle_period``."""
        t = np.asarray(t, dtype=float)
        lo, hi, T = self.min_length, self.max_length, self.cycle_period
        ramp = 0.25 * T
        start = self.initial_length + (lo - self.initial_length) * np.clip(t / ramp, 0, 1)
        ph = np.mod(np.maximum(t - ramp, 0.0) / T, 1.0)
        tri = lo + (hi - lo) * np.where(ph < 0.5, 2 * ph, 2 - 2 * ph)
        return np.where(t < ramp, start, tri)

    def run(self, cycles: float = 2.0, record_every: int | None = None) -> CompliantRecord:
        """Run ``cycles`` actuation cycles (plus the initial ramp) from the initial state."""
        require(cycles > 0, "cycles", cycles, "> 0")
        m, d = self.model, self.data
        state, sensors, wall = rollout_command(m, d, self.commanded_length, self.initial_length,
                                               (0.25 + cycles) * self.cycle_period, record_every)
        q = state[:, 1:1 + m.nq]
        L0 = self._L0
        a = L0["inner1"] + q[:, self._adr["inner1_length"]]
        lI = L0["segI"] + q[:, self._adr["segI_length"]]
        lII = L0["segII"] + q[:, self._adr["segII_length"]]
        tail = q[:, self._adr["root_x"]]
        pads = sensors[:, self._touch]
        t = state[:, 0]
        rec = CrawlerRecord(
            time=t, commanded_length=self.commanded_length(t),
            lengths=np.column_stack([lI, lII]), tail_x=tail, head_x=tail + lI + lII,
            tail_force=pads[:, 0] + pads[:, 1], head_force=pads[:, 2],
            wall_seconds=wall, cycle_period=self.cycle_period, qpos=q)
        return CompliantRecord(rec, np.column_stack([a, lI - a]), pads)


def sweep(spec: CompliantModuleSpec, duration: float = 8.0, lengths=None,
          min_jump: float = 3e-3, jump_rate: float = 4.0) -> dict:
    """Slow stretch-then-compress sweep of the module held at its tail (no ground).

    The total length is driven linearly from the initial (state (0, 0)) length to
    ``lengths[1]`` in ``duration / 2`` and back to ``lengths[0]``. Returns
    {'time', 'commanded', 'lengths' (T, 3: B-1, B-2, Segment II), 'stretch_jumps',
    'compress_jumps'} where a jump is {'total_length', 'time', 'before', 'after'}
    (before/after: (l_I, l_II), m) found where a segment moves faster than ``jump_rate`` x
    the command rate and by more than ``min_jump`` m.
    """
    require(isinstance(spec, CompliantModuleSpec) and not spec.ground and spec.actuated,
            "spec", spec, "an actuated CompliantModuleSpec with ground=False")
    require(duration > 0, "duration", duration, "> 0 s")
    m, _ = build_compliant_module(spec)
    d = mujoco.MjData(m)
    L = spec.initial_lengths
    l0 = L["segI"] + L["segII"]
    if lengths is None:
        sI = spec.module.tristable.stable_states()[-1][0]
        sII = spec.module.bistable.stable_lengths()[-1]
        lengths = (l0, sI + sII)
    lo, hi = lengths
    dt = m.opt.timestep
    n = int(round(duration / dt))
    t = (np.arange(n) + 0.5) * dt
    half = duration / 2
    cmd = np.where(t < half, l0 + (hi - l0) * t / half, hi + (lo - hi) * (t - half) / half)
    mujoco.mj_forward(m, d)
    state0 = np.empty(mujoco.mj_stateSize(m, STATE))
    mujoco.mj_getState(m, d, state0, STATE)
    state, _ = rollout.rollout(m, d, state0[None], (cmd - l0)[None, :, None])
    every = max(1, int(round(1e-3 / dt)))
    state = state[0, ::every]
    q = state[:, 1:1 + m.nq]
    a = L["inner1"] + q[:, m.joint("inner1_length").qposadr[0]]
    lI = L["segI"] + q[:, m.joint("segI_length").qposadr[0]]
    lII = L["segII"] + q[:, m.joint("segII_length").qposadr[0]]
    tt = state[:, 0]
    c = cmd[::every]
    seg = np.column_stack([lI, lII])
    rate = np.abs(np.diff(seg, axis=0)).max(axis=1) / np.diff(tt)
    vcmd = abs(hi - l0) / half
    snap = rate > jump_rate * vcmd
    out = {"time": tt, "commanded": c, "lengths": np.column_stack([a, lI - a, lII]),
           "stretch_jumps": [], "compress_jumps": []}
    out["stretch_jumps"], out["compress_jumps"] = _events(tt, c, seg, snap, half, min_jump)
    return out


def _events(tt, c, seg, snap, half, min_jump, gap=0.05, settle=0.05):
    """Group snapping samples (closer than ``gap`` s) into jumps; keep those that move a
    segment by more than ``min_jump`` m between just before and ``settle`` s after."""
    idx = np.flatnonzero(snap)
    up, down = [], []
    if len(idx) == 0:
        return up, down
    dtr = tt[1] - tt[0]
    groups = np.split(idx, np.flatnonzero(np.diff(idx) * dtr > gap) + 1)
    for g in groups:
        i, k = int(g[0]), int(g[-1])
        k2 = min(len(tt) - 1, k + 1 + int(round(settle / dtr)))
        b, a = seg[max(i - 1 - int(round(settle / dtr)), 0)], seg[k2]
        if np.max(np.abs(a - b)) < min_jump:
            continue
        jmp = {"total_length": float(c[i]), "time": float(tt[i]),
               "before": tuple(float(v) for v in b), "after": tuple(float(v) for v in a)}
        (up if tt[i] < half else down).append(jmp)
    return up, down
