"""The compliant bidirectional crawler of Chapter 4 on the ground, driven by one actuator.

The only input is the commanded total length of the driving module
(:mod:`origami_mj.robots.compliant_crawler.model`: Segment I the nested tristable, Segment II the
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
(92.5-134.8 mm) crawls +36.2 mm/cycle and through Cycle-2's (134.1-162.6 mm)
-35.8 mm/cycle (T = 8 s, cycles 2-3; quasi-static gaits +34.3 and -20.5 mm).

Each design crawls its direction within a few mm per cycle of its quasi-static gait
(the tests pin the bounds; the lab log has the measured numbers).

:meth:`CompliantCrawler.run` steps through ``mujoco.rollout`` and returns a
:class:`CompliantRecord`: the shared
:class:`~origami_mj.robots.kresling_crawler.robot.CrawlerRecord` (``lengths`` = (Segment I,
Segment II), tail force = B-1 + B-2 pads, head force = Segment II pad) plus the inner
lengths and per-anchor pad forces; :func:`~origami_mj.robots.kresling_crawler.robot.gait_analysis`
gives the snap-throughs, anchor switches and head displacement per cycle;
:func:`compliant_analysis` adds the slip of the holding pads at each anchor switch
(:mod:`origami_mj.robots.slip`) and the jump of each half cycle (:func:`cycle_jumps`).
``preset`` ("fast", "balanced", "reference": :data:`ACCURACY_PRESETS`) picks integrator
and timestep by measured error and speed. :func:`sweep` is the slow stretch-and-compress
sweep of the module held at its tail (no ground).

Rate (``benchmarks/compliant_rate.py``): with a 2.5 mm margin the bidirectional design's
Cycle-2 range gave no snap-through at T <= 8 s (the command turned before the module
escaped and the robot moved back by the Segment II pad holding for part of the cycle);
hence the 4 mm margin. Without noslip, friction creep cost the forward gait 4.5-11 mm
per cycle, more at slower actuation.
"""

from __future__ import annotations

import dataclasses
import math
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
from origami_mj.robots.compliant_crawler.model import (
    ELEMENTS,
    CompliantModuleSpec,
    build_compliant_module,
)
from origami_mj.patterns.pattern import require
from origami_mj.validation import check_count, check_length, check_positive, check_real

from origami_mj.robots.kresling_crawler.robot import (MIN_STEPS_PER_CYCLE, CrawlerRecord, gait_analysis,
                                                    rollout_command)
from origami_mj.robots.slip import holding_anchor, switch_slips

__all__ = [
    "ACCURACY_PRESETS",
    "BIDIRECTIONAL_CUTOFFS",
    "QS_BIDIRECTIONAL",
    "QS_CYCLES",
    "CompliantCrawler",
    "CompliantRecord",
    "compliant_analysis",
    "cycle_jumps",
    "cycle_range",
    "cycle_ranges",
    "design_crawler",
    "gait_analysis",
    "quasi_static_cycle",
    "sweep",
]

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS

#: Named accuracy presets: MJCF integrator and timestep (s) of the crawler model.
#: ``preset=None`` keeps the spec's own, whose defaults are "balanced": "fast" is
#: implicitfast at 1 ms, "balanced" implicitfast at 0.5 ms, "reference" Euler at 0.1 ms
#: (with noslip and soft contacts RK4 gains little here). Their gait, jump and pad errors
#: against RK4 at 25 us and their speed are measured by ``benchmarks/compliant_accuracy.py``
#: (the lab log, docs/lab-log.md, has the table).
ACCURACY_PRESETS = {
    "fast": {"integrator": "implicitfast", "timestep": 1e-3},
    "balanced": {"integrator": "implicitfast", "timestep": 5e-4},
    "reference": {"integrator": "Euler", "timestep": 1e-4},
}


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


def cycle_range(stretch_jump: float, compress_jump: float, margin: float = 4e-3) -> tuple:
    """Triangle-wave range (min, max), m: ``margin`` past each jump of the cycle.

    4 mm: at 8 s per cycle the bidirectional design's d -> e escape needs more than
    2.5 mm past the quasi-static jump, or the command turns before the module snaps and
    there is no Cycle-2 at all (``benchmarks/compliant_rate.py``)."""
    require(margin > 0, "margin", margin, "> 0 m")
    require(compress_jump < stretch_jump, "compress_jump", compress_jump,
            f"< stretch_jump = {stretch_jump} m (a cycle with positive gait)")
    return compress_jump - margin, stretch_jump + margin


def cycle_ranges(cyc: BidirectionalCycles, margin: float = 4e-3) -> dict:
    """Cycle-1 ('forward': j..c) and Cycle-2 ('backward': h..e) ranges of a four-jump design."""
    require(cyc.valid, "cyc", cyc.reason, "a valid four-jump BidirectionalCycles")
    lt = {k: v["total_length"] for k, v in cyc.points.items()}
    return {"forward": cycle_range(lt["c"], lt["j"], margin),
            "backward": cycle_range(lt["e"], lt["h"], margin)}


def design_crawler(direction: str, cycle_period: float = 8.0, design=None,
                   preset: str | None = None, **spec_kw) -> CompliantCrawler:
    """The crawler driven through the ``direction`` cycle of a design.

    ``design`` None: the :data:`CYCLE_DESIGNS` design of that direction (one design per
    direction, references :data:`QS_CYCLES`); ``"bidirectional"``: the ONE design
    :data:`~origami_mj.mechanics.compliant.BIDIRECTIONAL_DESIGN` with both cycles
    (references :data:`QS_BIDIRECTIONAL`), the same module for either direction, only
    the actuator's length range differs; or a :class:`DrivingModule` (its cycle is found
    by :func:`quasi_static_cycle`, about a minute). ``preset``: a name of
    :data:`ACCURACY_PRESETS` (integrator and timestep), None for the spec's own.
    """
    require(direction in QS_CYCLES, "direction", direction, "'forward' or 'backward'")
    check_positive("cycle_period", cycle_period, unit="s")
    require(preset is None or preset in ACCURACY_PRESETS, "preset", preset,
            f"None or one of {tuple(ACCURACY_PRESETS)}")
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
    return CompliantCrawler(spec, lo, hi, cycle_period, preset=preset, direction=direction)


@dataclass
class CompliantRecord:
    """A crawler run: the shared :class:`CrawlerRecord` plus compliant-specific series."""

    record: CrawlerRecord
    inner_lengths: np.ndarray   # (T, 2) B-1, B-2 lengths, m
    pad_forces: np.ndarray      # (T, 3) normal force on the B-1, B-2, Segment II pads, N
    qvel: np.ndarray | None = None  # (T, nv) joint velocities, m/s and rad/s
    direction: str | None = None    # 'forward' / 'backward' when the crawler knows it

    @property
    def anchor_x(self) -> np.ndarray:
        """(T, 3) x of the B-1 (tail part), B-2 (part mid) and Segment II (head) pads, m."""
        r = self.record
        return np.column_stack([r.tail_x, r.tail_x + self.inner_lengths[:, 0], r.head_x])


class CompliantCrawler:
    """The Chapter 4 crawler on flat ground with a triangle-wave total-length command.

    Args:
        spec: module/crawler parameters (``ground`` is forced on).
        min_length, max_length: the triangle wave's total-length range, m.
        cycle_period: s per actuation cycle.
        preset: a name of :data:`ACCURACY_PRESETS` ("fast", "balanced", "reference"): it
            replaces the spec's integrator and timestep; None keeps the spec's (whose
            defaults are "balanced").
        direction: 'forward' / 'backward' (which way the range should drive the robot:
            :func:`compliant_analysis` measures slip against it); None: unknown, the
            analysis takes the sign of the displacement.
    """

    def __init__(self, spec: CompliantModuleSpec, min_length: float, max_length: float,
                 cycle_period: float = 4.0, preset: str | None = None,
                 direction: str | None = None):
        require(isinstance(spec, CompliantModuleSpec), "spec", spec, "a CompliantModuleSpec")
        require(spec.ground, "spec.ground", spec.ground, "True (the crawler needs the ground)")
        check_length("max_length", max_length)
        check_real("min_length", min_length, 0.0, max_length, lo_open=True, hi_open=True,
                   unit="m (below max_length)")
        check_positive("cycle_period", cycle_period, unit="s")
        require(preset is None or preset in ACCURACY_PRESETS, "preset", preset,
                f"None or one of {tuple(ACCURACY_PRESETS)}")
        require(direction in (None, "forward", "backward"), "direction", direction,
                "None, 'forward' or 'backward'")
        if preset is not None:
            spec = dataclasses.replace(spec, **ACCURACY_PRESETS[preset])
        self.preset, self.direction = preset, direction
        self.spec = spec
        # a cycle must be resolved by the integrator (as the Kresling crawler's)
        shortest = MIN_STEPS_PER_CYCLE * spec.timestep
        check_real("cycle_period", cycle_period, shortest, unit=(
            f"s: at least {MIN_STEPS_PER_CYCLE} timesteps of {spec.timestep:g} s, so that "
            "the triangle wave is resolved"))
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
        check_positive("cycles", cycles)
        if record_every is not None:
            check_count("record_every", record_every, minimum=1)
        m, d = self.model, self.data
        timing = {}
        state, sensors, wall = rollout_command(m, d, self.commanded_length, self.initial_length,
                                               (0.25 + cycles) * self.cycle_period, record_every,
                                               timing)  # raises DivergenceError on a blow-up
        q = state[:, 1:1 + m.nq]
        L0 = self._L0
        a = L0["inner1"] + q[:, self._adr["inner1_length"]]
        lI = L0["segI"] + q[:, self._adr["segI_length"]]
        lII = L0["segII"] + q[:, self._adr["segII_length"]]
        tail = q[:, self._adr["root_x"]]
        pads = sensors[:, self._touch]
        qvel = state[:, 1 + m.nq:1 + m.nq + m.nv]
        t = state[:, 0]
        rec = CrawlerRecord(
            time=t, commanded_length=self.commanded_length(t),
            lengths=np.column_stack([lI, lII]), tail_x=tail, head_x=tail + lI + lII,
            tail_force=pads[:, 0] + pads[:, 1], head_force=pads[:, 2],
            wall_seconds=wall, cycle_period=self.cycle_period, qpos=q,
            cpu_seconds=timing.get("cpu"))
        return CompliantRecord(rec, np.column_stack([a, lI - a]), pads, qvel, self.direction)


def cycle_jumps(res: CompliantRecord, skip_first: bool = True, jump_rate: float = 5.0,
                min_jump: float = 3e-3, gap: float = 0.01) -> dict:
    """The stretching and compressing jump of each cycle.

    In each half cycle, a snap is a run of samples where Segment I changes length faster
    than ``jump_rate`` x the commanded total-length rate (runs closer than ``gap`` s
    merged); the run that moves Segment I most is the half cycle's jump if it moves it by
    at least ``min_jump`` m (in the compressing half, only runs moving it the other way
    than the cycle's stretching jump). At short periods the command becomes as fast as
    the snap and no jump passes the rate test: the half cycle then reports None. Returns {'stretch', 'compress'}: lists, one entry per cycle
    (cycle 1 left out when ``skip_first``: it starts from state (0, 0)), each None (no
    jump: the module followed the command continuously) or {'time' (s, the onset),
    'commanded' (m, the commanded total length there), 'total_length' (m, the actual
    l_I + l_II there: compare with the quasi-static jump), 'segment_change' ([dl_I, dl_II]
    over the run, m), 'duration' (s)}.
    """
    r = res.record
    T, ramp = r.cycle_period, 0.25 * r.cycle_period
    t, lI = r.time, r.lengths[:, 0]
    tot = r.lengths.sum(axis=1)
    n = int(round((t[-1] - ramp) / T))
    dt = np.diff(t)
    v_cmd = 2 * abs(np.max(r.commanded_length) - np.min(r.commanded_length)) / T
    fast = np.abs(np.diff(lI)) / dt > jump_rate * v_cmd
    out = {"stretch": [], "compress": []}
    for c in range(1 if skip_first else 0, n):
        sign = 0.0  # the compressing jump must undo the stretching one: opposite dl_I
        for key, (a, b) in (("stretch", (0.0, 0.5)), ("compress", (0.5, 1.0))):
            sel = np.flatnonzero((t[:-1] >= ramp + (c + a) * T) & (t[:-1] < ramp + (c + b) * T))
            idx = sel[fast[sel]]
            best = None
            if len(idx):
                runs = np.split(idx, np.flatnonzero(np.diff(t[idx]) > gap) + 1)
                for g in runs:
                    i0, i1 = int(g[0]), int(g[-1]) + 1
                    d = r.lengths[i1] - r.lengths[i0]
                    # (a stretching snap still running when the command turns would
                    # otherwise pass for the compressing jump at fast actuation)
                    if (abs(d[0]) >= min_jump and sign * d[0] <= 0
                            and (best is None or abs(d[0]) > abs(best[2][0]))):
                        best = (i0, i1, d)
            if best is not None and key == "stretch":
                sign = float(np.sign(best[2][0]))
            if best is None:
                out[key].append(None)
                continue
            i0, i1, d = best
            out[key].append({"time": float(t[i0]), "commanded": float(r.commanded_length[i0]),
                             "total_length": float(tot[i0]), "segment_change": d.tolist(),
                             "duration": float(t[i1] - t[i0])})
    return out


def compliant_analysis(res: CompliantRecord, direction: str | None = None,
                       window: float | None = None, floor: float = 1e-3,
                       min_dwell: float | None = None) -> dict:
    """:func:`gait_analysis` of the run plus the compliant crawler's own outcome.

    Adds ``switch_slips`` (:func:`~origami_mj.robots.slip.switch_slips`: for each switch of
    the holding pad (B1, B2, II or none), the wrong-direction travel of the pads that
    should hold (force-weighted over the touching pads: B-1 and B-2 often share the load),
    over ``window`` s before the switch for the old holder and after it for the new one;
    default window T/8, each side clipped half-way to the neighbouring switches),
    ``slip_per_cycle`` (m, the slips summed and divided by the number of cycles),
    ``jumps`` (:func:`cycle_jumps`) and ``direction``.

    Args:
        direction: 'forward' / 'backward'; default the run's, else the displacement's sign.
        floor: N, contact force below which a pad is not holding.
        min_dwell: s, holds shorter than this are merged (default min(0.1 s, T/20): the
            B-1/B-2 pads share the load after a jump and swap the larger force every few
            ms, which is not a switch).
    """
    r = res.record
    T = r.cycle_period
    g = gait_analysis(r)
    direction = direction or res.direction or ("forward" if g["displacement"] >= 0
                                               else "backward")
    require(direction in ("forward", "backward"), "direction", direction,
            "'forward' or 'backward'")
    window = T / 8 if window is None else window
    require(math.isfinite(window) and window > 0, "window", window, "> 0 s and finite")
    min_dwell = min(0.1, T / 20) if min_dwell is None else min_dwell
    holder = holding_anchor(res.pad_forces, floor=floor, time=r.time, min_dwell=min_dwell)
    sign = 1.0 if direction == "forward" else -1.0
    slips = switch_slips(r.time, res.anchor_x, holder, direction=sign, pre=window,
                         post=window, names=("B1", "B2", "II"), forces=res.pad_forces)
    n = max(1, len(g["gait_lengths"]))
    g.update({"direction": direction, "switch_slips": slips,
              "slip_per_cycle": float(sum(s["slip"] for s in slips) / n),
              "jumps": cycle_jumps(res)})
    return g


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
