"""The sample-period loop: a controller reads the sensors at each sample's start and sets
the controls that the whole period then holds.

Model of computation. A controller (a reservoir's readout, a robot's teacher or readout)
runs at the sample period T_s = k physics steps. :meth:`SampleLoop.periods` yields at the
start t_j of every period with ``data.sensordata`` holding the sensors at t_j; the caller
writes ``data.ctrl`` (and whatever else the forces of the period depend on, e.g. anchor
constraints) before asking for the next period. The loop then steps the period:

* Euler family (``Euler``, ``implicit``, ``implicitfast``, ``discrete``): ``mj_step1``
  came before the yield (positions, velocities and sensors at t_j); after it
  ``mj_passive`` is redone, because the plugin's passive forces were evaluated with the
  previous ctrl (its rest angles are phi0 + W tanh(ctrl)), then ``mj_step2`` and the
  period's k - 1 remaining steps. The period's first step so sees the new controls, as
  the teacher forcing's first step sees its z(t_j).
* RK4: ``mj_forward`` makes the sensors at t_j, then k steps.

Every ``check_every`` periods the simulation's health is checked
(:meth:`~origami_mj.simulation.simulator.LatticeSimulation.check_health`: the plugin's
per-step watch, MuJoCo's warnings, a finite state), raising ``DivergenceError`` with the
state restored to the last good one (:attr:`SampleLoop.good`, which a caller that finds
its own reason to stop, e.g. a runaway output, restores too).

The envs step their worlds in C with controls computed for a whole chunk
(:mod:`origami_mj.envs._native`); their observation is the sensors of the chunk's last
physics step (one physics step of sensor latency), a different loop on purpose: it lets
N worlds step on threads without Python between the steps.
"""

from __future__ import annotations

from typing import Callable, Iterator

import mujoco

from origami_mj.mjcf.presets import EULER_FAMILY
from origami_mj.validation import check_count, require

__all__ = ["SampleLoop"]


class SampleLoop:
    """The sample-period loop of a simulation (see the module docstring).

    Args:
        sim: a :class:`~origami_mj.simulation.simulator.LatticeSimulation`.
        steps_per_sample: k, physics steps per sample period (>= 1).
        check_every: periods between health checks (>= 1; None: the caller checks, as
            the envs do through ``data.warning`` and finiteness).
    """

    def __init__(self, sim, steps_per_sample: int, check_every: int | None = 100):
        self.sim = sim
        self.k = check_count("steps_per_sample", steps_per_sample, minimum=1)
        self.check_every = (None if check_every is None else
                            check_count("check_every", check_every, minimum=1))
        self.split = sim.built.scene.integrator in EULER_FAMILY
        #: the last state that passed a health check (get_state's vector)
        self.good = None

    def periods(self, n: int, before: Callable[[int], None] | None = None,
                after: Callable[[int], None] | None = None,
                final: str | None = "forward") -> Iterator[int]:
        """Yield j = 0 .. n-1 at each period's start, sensors current; step the period
        after the caller's turn.

        ``before(j)`` runs before period j's sensors are made (e.g. to set
        ``data.xfrc_applied``), ``after(j)`` after its steps. ``final``: after the last
        period, 'check' its health, 'forward' (make the final state's sensors, for the
        Euler family; RK4's periods end with them) or None (leave the data as the last
        step left it)."""
        n = check_count("n", n, minimum=1)
        require(final in ("check", "forward", None), "final", final, "'check', 'forward' or None")
        sim, k = self.sim, self.k
        m, d = sim.model, sim.data
        split = self.split
        if not split:
            mujoco.mj_forward(m, d)
        self.good = sim.get_state()
        for j in range(n):
            if before is not None:
                before(j)
            if split:
                mujoco.mj_step1(m, d)
            yield j
            if split:
                # the new controls change the plugin's passive forces (rest angles)
                mujoco.mj_passive(m, d)
                mujoco.mj_step2(m, d)
                if k > 1:
                    mujoco.mj_step(m, d, k - 1)
            else:
                mujoco.mj_step(m, d, k)
                mujoco.mj_forward(m, d)
            if after is not None:
                after(j)
            if self.check_every is not None and (j + 1) % self.check_every == 0:
                sim.check_health(self.good)  # DivergenceError, state restored
                self.good = sim.get_state()
        if final == "check":
            sim.check_health(self.good)
        elif final == "forward" and split:
            mujoco.mj_forward(m, d)  # the sensors of the final state

    def stop(self, error: Exception) -> Exception:
        """Restore the last good state and return ``error`` for the caller to raise."""
        self.sim.set_state(self.good)
        return error
