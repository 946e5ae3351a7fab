"""The multistable Kresling crawler in a pipe (Chapter 3), driven by one actuator.

The only input is the commanded total length of the two-segment driving module, a
triangle wave between ``min_length`` and ``max_length``; the segment lengths, the
snap-throughs between them and the switching of the anchoring from tail to head emerge
from the model (:mod:`origami_mj.robots.kresling_crawler.model`): bistable segments, anchors whose
radial reach follows their segment's length, contact and friction with the pipe.

:meth:`KreslingCrawler.run` steps through ``mujoco.rollout`` (the loop in C) and returns
a :class:`CrawlerRecord`; :func:`gait_analysis` finds the snap-throughs (a segment
changing length much faster than the commanded total), which anchor holds the pipe
(touch sensors on the pads), and the displacement per cycle.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import mujoco
import numpy as np
from mujoco import rollout

from origami_mj.robots.kresling_crawler.model import KreslingModuleSpec, build_kresling_module
from origami_mj.patterns.pattern import require
from origami_mj.simulation.simulator import DivergenceError, numerical_warnings
from origami_mj.validation import (check_count, check_length, check_memory, check_positive,
                                   check_real)

from origami_mj.robots.slip import holding_anchor, switch_slips

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS
MIN_STEPS_PER_CYCLE = 50  # the shortest cycle_period, in timesteps

#: Accuracy presets of the crawler scene, measured by ``benchmarks/crawler_accuracy.py``
#: (two cycles of the default scenario against RK4 at 25 us; docs/lab-log.md has the table).
KRESLING_CRAWLER_PRESETS = {
    "fast": {"integrator": "implicitfast", "timestep": 2.5e-3},
    "balanced": {"integrator": "implicitfast", "timestep": 5e-4},
    "reference": {"integrator": "RK4", "timestep": 1e-4},
}


@dataclass
class CrawlerRecord:
    """Time series of a crawler run (SI units), one row per ``record_every`` steps."""

    time: np.ndarray            # (T,) s
    commanded_length: np.ndarray  # (T,) m
    lengths: np.ndarray         # (T, 2) segment lengths, m
    tail_x: np.ndarray          # (T,) tail ring position along the pipe, m
    head_x: np.ndarray          # (T,) head ring position, m
    tail_force: np.ndarray      # (T,) total normal force on the tail anchor pads, N
    head_force: np.ndarray      # (T,) same for the head anchor, N
    wall_seconds: float
    cycle_period: float
    qpos: np.ndarray | None = None  # (T, nq) for replay / video
    cpu_seconds: float | None = None  # CPU time of the simulation (immune to other jobs)


class KreslingCrawler:
    """The Table 3.1-3.3 crawler in a 47.5 mm pipe with a triangle-wave length command.

    Args:
        spec: the module/crawler parameters (default: Table 3.1 segments, Table 3.2-like
            anchors, 20 g rings).
        min_length, max_length: the triangle wave's range of the total length, m.
        cycle_period: s per actuation cycle (Table 3.3: 6.7 s for the prototype).
        preset: "fast", "balanced" or "reference" (:data:`KRESLING_CRAWLER_PRESETS`):
            sets the spec's integrator and timestep; None keeps the spec's.
    """

    def __init__(self, spec: KreslingModuleSpec | None = None, min_length: float = 0.040,
                 max_length: float = 0.088, cycle_period: float = 4.0,
                 preset: str | None = None):
        self.spec = spec or KreslingModuleSpec()
        if preset is not None:
            require(preset in KRESLING_CRAWLER_PRESETS, "preset", preset,
                    f"one of {tuple(KRESLING_CRAWLER_PRESETS)}")
            self.spec = dataclasses.replace(self.spec, **KRESLING_CRAWLER_PRESETS[preset])
        self.preset = preset
        require(self.spec.pipe_radius is not None, "spec.pipe_radius", None,
                "a pipe radius (the crawler needs the pipe)")
        check_length("max_length", max_length)
        check_real("min_length", min_length, 0.0, max_length, lo_open=True, hi_open=True,
                   unit="m (below max_length)")
        check_positive("cycle_period", cycle_period, unit="s")
        # a cycle must be resolved by the integrator (and by the 2 ms records after it)
        shortest = MIN_STEPS_PER_CYCLE * self.spec.timestep
        check_real("cycle_period", cycle_period, shortest, unit=(
            f"s: at least {MIN_STEPS_PER_CYCLE} timesteps of {self.spec.timestep:g} s, so "
            "that the triangle wave is resolved"))
        # Section 3.4.3: two identical segments snap together, not in turn: no cycle
        require(len({tuple(sorted(seg.items())) for seg in self.spec.segments}) > 1,
                "spec.segments", self.spec.segments,
                "two different segments (identical ones, lambda_I = lambda_II, make no "
                "actuation cycle)")
        self.min_length, self.max_length = float(min_length), float(max_length)
        self.cycle_period = float(cycle_period)
        self.model, self.xml = build_kresling_module(self.spec)
        self.data = mujoco.MjData(self.model)
        mujoco.mj_forward(self.model, self.data)
        self.initial_length = float(sum(self.spec.lengths()))
        m = self.model
        self._seg = [m.joint(f"seg{k}_length").qposadr[0] for k in range(2)]
        self._tail = m.joint("ring0_x").qposadr[0]
        pads = self.spec.n_pads
        adr = m.sensor("pad0_0").adr[0]
        self._touch_tail = slice(adr, adr + pads)
        adr = m.sensor(f"pad{self.spec.n_segments}_0").adr[0]
        self._touch_head = slice(adr, adr + pads)

    def drawing_model(self) -> mujoco.MjModel:
        """The same crawler with every crease and the pipe wall compiled for pictures
        (``spec.drawing``): same qpos layout, so a run's ``qpos`` replays on it."""
        return build_kresling_module(dataclasses.replace(self.spec, drawing=True))[0]

    def commanded_length(self, t: np.ndarray) -> np.ndarray:
        """Total length command, m: from the initial length down to ``min_length``, then a
        triangle wave min -> max -> min of period ``cycle_period``."""
        t = np.asarray(t, dtype=float)
        lo, hi, T = self.min_length, self.max_length, self.cycle_period
        ramp = 0.25 * T  # the first quarter period brings the module to min_length
        frac = np.clip(t / ramp, 0.0, 1.0)
        start = self.initial_length + (lo - self.initial_length) * frac
        ph = np.mod(np.maximum(t - ramp, 0.0) / T, 1.0)
        tri = lo + (hi - lo) * np.where(ph < 0.5, 2 * ph, 2 - 2 * ph)
        return np.where(t < ramp, start, tri)

    def run(self, cycles: float = 3.0, record_every: int | None = None) -> CrawlerRecord:
        """Run ``cycles`` actuation cycles (plus the initial ramp) from the initial state.

        ``record_every`` steps per recorded row (default: every 2 ms of simulated time,
        fine enough to resolve a snap-through).
        """
        check_positive("cycles", cycles)
        if record_every is not None:
            check_count("record_every", record_every, minimum=1)
        m, d = self.model, self.data
        t_end = 0.25 * self.cycle_period + cycles * self.cycle_period
        timing = {}
        state, sensors, wall = rollout_command(m, d, self.commanded_length, self.initial_length,
                                               t_end, record_every, timing)
        qpos = state[:, 1:1 + m.nq]
        lengths = np.column_stack([self.spec.lengths()[k] + qpos[:, self._seg[k]]
                                   for k in range(2)])
        tail = qpos[:, self._tail]
        t = state[:, 0]
        return CrawlerRecord(
            time=t, commanded_length=self.commanded_length(t), lengths=lengths,
            tail_x=tail, head_x=tail + lengths.sum(axis=1),
            tail_force=sensors[:, self._touch_tail].sum(axis=1),
            head_force=sensors[:, self._touch_head].sum(axis=1),
            wall_seconds=wall, cycle_period=self.cycle_period, qpos=qpos,
            cpu_seconds=timing["cpu"])


def _cycle_problem(events, time, period, n_cycles, min_change=0.01):
    """Why the snaps of the cycles after the first are not one stretch and one compress
    jump per cycle (segment I changing by more than ``min_change`` m), or None."""
    if n_cycles < 2:
        return None
    ramp = 0.25 * period
    for c in range(1, n_cycles):
        t0, t1 = ramp + c * period, ramp + (c + 1) * period
        ev = [e for e in events if t0 <= e["time"] < t1 and abs(e["segment_change"][0]) > min_change]
        up = sum(e["segment_change"][0] > 0 for e in ev)
        down = len(ev) - up
        if up == 0 or down == 0:
            kind = "stretching" if up == 0 else "compressing"
            return (f"cycle {c + 1} has no {kind} snap-through: the length range does not reach "
                    "the module's jump, or the design has none (no actuation cycle)")
    return None


def quasi_static_cycle(spec: KreslingModuleSpec | None = None, n_increments: int = 300):
    """Appendix B's actuation cycle (:class:`~origami_mj.mechanics.equilibrium_path.
    ActuationCycle`) of the crawler's module, each segment floored at
    ``spec.length_floor`` x its contracted length as the MuJoCo model is: the quasi-static
    prediction the crawler's jumps and gait are compared with."""
    from origami_mj.mechanics.equilibrium_path import (Segment, actuation_cycle, as_segment,
                                                       stretch_and_compress)
    from origami_mj.mechanics.kresling_energy import KreslingSegment

    spec = spec or KreslingModuleSpec()
    segs = []
    for p in spec.segments:
        s = KreslingSegment(p["n_sides"], p["side_length"], p["lambda_ratio"], p["contracted_length"])
        a = as_segment(s)
        floor = spec.length_floor * s.stable_lengths[0]
        segs.append(Segment(a.energy, (max(a.bounds[0], floor), a.bounds[1]), a.contracted,
                            a.extended, a.gradient, a.curvature))
    return actuation_cycle(*stretch_and_compress(segs, n_increments=n_increments))


def rollout_command(model, data, command, initial_length: float, t_end: float,
                    record_every: int | None = None, timing: dict | None = None):
    """Run a length-commanded robot from reset through ``mujoco.rollout``.

    ``command(t)`` is the total length (m); the actuator's ctrl is its offset from
    ``initial_length``, sampled at each step's midpoint (held over the step). Returns the
    recorded states, sensor data (every ``record_every`` steps; default every 2 ms) and
    the wall time; ``timing``, if given, also receives ``wall`` and ``cpu`` (s: the
    simulation's CPU time, the cost on one core even when other jobs share it).
    Raises DivergenceError (a RuntimeError) if the run diverged.
    """
    m, d = model, data
    if record_every is None:
        record_every = max(1, int(round(2e-3 / m.opt.timestep)))
    mujoco.mj_resetData(m, d)
    mujoco.mj_forward(m, d)
    dt = m.opt.timestep
    check_positive("t_end", t_end, unit="s")
    # mujoco.rollout returns every step's state and sensor data
    check_memory(f"a run of {t_end:g} s at {dt:g} s steps",
                 8.0 * (t_end / dt) * (mujoco.mj_stateSize(m, STATE) + m.nsensordata + m.nu))
    nstep = int(round(t_end / dt))
    t_mid = (np.arange(nstep) + 0.5) * dt
    ctrl = (command(t_mid) - initial_length)[:, None]
    state0 = np.empty(mujoco.mj_stateSize(m, STATE))
    mujoco.mj_getState(m, d, state0, STATE)
    t0, c0 = time.perf_counter(), time.process_time()
    state, sensors = rollout.rollout(m, d, state0[None], ctrl[None])
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    if timing is not None:
        timing.update(wall=wall, cpu=cpu)
    state, sensors = state[0], sensors[0]
    # an instability warning means MuJoCo reset the data mid-run (time jumps back)
    warned = numerical_warnings(d)
    if warned or not np.all(np.isfinite(state)) or np.any(np.diff(state[:, 0]) <= 0):
        where = np.flatnonzero(np.diff(state[:, 0]) <= 0)
        t_bad = float(state[where[0], 0]) if where.size else float("nan")
        raise DivergenceError(
            f"the crawler simulation diverged at t = {t_bad:.4g} s "
            f"({', '.join(warned) or 'non-finite state'}) at timestep {dt:.3g} s: "
            "reduce the timestep", time=t_bad, crease=None)
    state, sensors = state[::record_every], sensors[::record_every]
    return state, sensors, wall


def gait_analysis(rec: CrawlerRecord, jump_rate: float = 5.0) -> dict:
    """Snap-throughs, anchor switches and displacement per cycle of a crawler run.

    A snap-through is a sample where a segment's length changes more than ``jump_rate``
    times faster than the commanded total length; each event gives the commanded
    ``total_length`` (the actuator's input) and the measured ``module_length`` (the sum of
    the segment lengths, what the quasi-static path's jump lengths are) at its start, m.
    The anchoring segment is the one whose pads press on the pipe harder.
    ``switch_slips`` (:func:`origami_mj.robots.slip.switch_slips`, windows of T/8) is the
    wrong-way travel of the end that should hold around each switch of the holding end,
    ``slip_per_cycle`` their sum per cycle (m), ``unanchored_fraction`` the share of the
    run in which neither anchor touches the pipe. ``cycle_problem`` is None when every
    cycle after the first has a stretching and a compressing snap, else the reason.
    """
    dt = np.diff(rec.time)
    rate_cmd = np.abs(np.diff(rec.commanded_length)) / dt
    scale = np.median(rate_cmd[rate_cmd > 0]) if np.any(rate_cmd > 0) else 1.0
    rates = np.abs(np.diff(rec.lengths, axis=0)) / dt[:, None]
    snapping = np.any(rates > jump_rate * scale, axis=1)
    # count separate snap events
    starts = np.flatnonzero(snapping & ~np.concatenate([[False], snapping[:-1]]))
    events = []
    for s in starts:
        e = s
        while e + 1 < len(snapping) and snapping[e + 1]:
            e += 1
        events.append({"time": float(rec.time[s]),
                       "total_length": float(rec.commanded_length[s]),
                       "module_length": float(rec.lengths[s].sum()),
                       "segment_change": (rec.lengths[e + 1] - rec.lengths[s]).tolist()})
    anchored = np.where(rec.tail_force > rec.head_force, "tail", "head")
    anchored = np.where(np.maximum(rec.tail_force, rec.head_force) > 1e-6, anchored, "none")
    switches = [{"time": float(rec.time[i]), "to": str(anchored[i])}
                for i in range(1, len(anchored)) if anchored[i] != anchored[i - 1]]
    T = rec.cycle_period
    ramp = 0.25 * T
    n_cycles = int(round((rec.time[-1] - ramp) / T))  # the last sample is one record early
    per_cycle = []
    for c in range(n_cycles):
        i0 = int(np.argmin(np.abs(rec.time - (ramp + c * T))))
        i1 = int(np.argmin(np.abs(rec.time - (ramp + (c + 1) * T))))
        per_cycle.append(float(rec.head_x[i1] - rec.head_x[i0]))
    duration = rec.time[-1] - rec.time[0]
    problem = _cycle_problem(events, rec.time, T, n_cycles)
    # slip of the holding end around each switch of the holder (tail, head or none)
    forces = np.column_stack([rec.tail_force, rec.head_force])
    holder = holding_anchor(forces, floor=1e-3, time=rec.time, min_dwell=min(0.1, T / 20))
    slips = switch_slips(rec.time, np.column_stack([rec.tail_x, rec.head_x]), holder,
                         pre=T / 8, post=T / 8, names=("tail", "head"), forces=forces)
    tail_steps = np.diff(rec.tail_x)
    return {
        "snap_throughs": events,
        "anchor_switches": switches,
        "gait_lengths": per_cycle,
        "displacement": float(rec.head_x[-1] - rec.head_x[0]),
        "tail_progress": float(tail_steps[tail_steps > 0].sum()),
        "tail_backslip": float(-tail_steps[tail_steps < 0].sum()),
        "switch_slips": slips,
        "slip_per_cycle": float(sum(x["slip"] for x in slips) / max(1, len(per_cycle))),
        # time with neither anchor on the wall: the module then moves without a footing
        "unanchored_fraction": float(np.mean(holder < 0)),
        # None, or why the run is not the two-jump actuation cycle (reported, not hidden)
        "cycle_problem": problem,
        "mean_speed": float((rec.head_x[-1] - rec.head_x[0]) / duration),
        "real_time_factor": float(duration / rec.wall_seconds),
        "cpu_real_time_factor": (float(duration / rec.cpu_seconds)
                                 if rec.cpu_seconds else None),
    }
