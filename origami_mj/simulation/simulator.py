"""Stepping a built origami model, with divergence surfaced as an error.

Model of computation: the state is MuJoCo's (qpos = node displacements from their
reference positions, qvel, ctrl = the actuated groups' inputs u, plugin_state = each
hinge's continuous angle). :meth:`LatticeSimulation.step` advances it with ``mj_step`` in
chunks; the native plugin checks every step for divergence (bar strain, crease excursion,
non-finite state: :mod:`origami_mj.simulation.divergence`) and latches what it saw, which
is read after each chunk together with MuJoCo's numerical warnings (the builder disables
MuJoCo's silent auto-reset, so a blow-up stays visible). On divergence the state is
restored to the last good chunk and :class:`DivergenceError` names the time, the worst
crease and the worst bar. :meth:`run` records crease angles under an open-loop control
sequence through ``mujoco.rollout`` (the loop in C, no Python per step);
:mod:`origami_mj.simulation.rollouts` runs many designs or inputs at once.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from origami_mj.mjcf.builder import BuiltModel, build
from origami_mj.simulation.world_states import gather
from origami_mj.validation import check_count, check_finite_array, check_memory, check_positive

from . import divergence
from .divergence import DivergenceError

#: MuJoCo's numerical-instability warnings. After one of them ``mj_step`` silently resets
#: the data (the auto-reset), so a finite state does not prove a healthy run.
BAD_WARNINGS = (mujoco.mjtWarning.mjWARN_BADQACC, mujoco.mjtWarning.mjWARN_BADQPOS,
                mujoco.mjtWarning.mjWARN_BADQVEL)
_BAD = BAD_WARNINGS


def numerical_warnings(data: mujoco.MjData) -> list[str]:
    """Names of the instability warnings ``data`` has raised since its last reset."""
    n = data.warning.number  # one array of every warning's count: 0.6 us, not 1.4 per item
    return [mujoco.mjtWarning(w).name for w in BAD_WARNINGS if n[int(w)] > 0]
STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS


def controls_from_function(u, nstep: int, timestep: float, t0: float = 0.0,
                           sampling: str = "midpoint") -> np.ndarray:
    """Per-step inputs from a function of time u(t) (t in s), shape (nstep, nu).

    MuJoCo holds ``ctrl`` constant over a step. ``sampling='midpoint'`` evaluates u at
    t0 + (k + 1/2) dt, which makes that hold second-order accurate (the right choice for
    RK4); ``'start'`` evaluates it at t0 + k dt, which suits semi-implicit Euler (see
    :mod:`origami_mj.mjcf.presets` and docs/lab-log.md for the measurements).
    """
    offsets = {"midpoint": 0.5, "start": 0.0}
    if sampling not in offsets:
        raise ValueError(f"sampling={sampling!r} is invalid: must be 'midpoint' or 'start'")
    t = t0 + (np.arange(int(nstep)) + offsets[sampling]) * timestep
    out = np.asarray(u(t), dtype=float)
    return out.reshape(len(t), -1)


def node_positions_of(sims, datas=None, nodes=None, qpos=None) -> np.ndarray:
    """(n, nodes, 3) node positions, m, of n :class:`LatticeSimulation` s of one pattern
    (what each one's ``node_positions`` gives, for all at once). ``datas``: the sims'
    data list, ``qpos``: their (n, nq) qpos rows, if at hand; ``nodes``: only these nodes
    (indices), in that order."""
    s0 = sims[0]
    q = (gather([s.data for s in sims] if datas is None else datas, "qpos") if qpos is None
         else qpos)
    if nodes is None and s0._qblock is not None:
        # the same sum as below (x0 + the node's qpos), a third of its cost
        return s0.pattern.nodes + q[:, s0._qblock].reshape(len(q), -1, 3)
    if nodes is None:
        free, adr, x0 = s0._free, s0._qadr[s0._free], s0.pattern.nodes
    else:
        qadr = s0._qadr[nodes]
        free, x0 = qadr >= 0, s0.pattern.nodes[nodes]
        adr = qadr[free]
    x = np.repeat(x0[None], len(sims), axis=0)
    x[:, free] += q[:, adr]
    return x


@dataclass
class Recording:
    """Time series from :meth:`LatticeSimulation.run` (SI units)."""

    time: np.ndarray            # (T,) s, the time of each recorded state
    crease_angles: np.ndarray | None  # (T, n_sensors) rad, unwrapped (None if not recorded)
    qpos: np.ndarray | None = None  # (T, nq) m


class LatticeSimulation:
    """A built origami model and its MuJoCo data, with physics accessors.

    Args:
        built: the output of :func:`origami_mj.mjcf.builder.build`.
        check_every: steps between reads of the plugin's divergence record in
            :meth:`step` (the plugin itself checks every step; this sets how far back the
            state is restored on divergence), >= 1.
        max_strain, max_excursion: override the scene's divergence bounds (bar strain
            |l/L0 - 1|; crease |phi - phi_rest|, rad; > 0, ``math.inf`` for none). They are
            written into the compiled model (``model.numeric_data``), so they hold for
            every simulation and rollout of this model; None keeps the model's values.
    """

    def __init__(self, built: BuiltModel, check_every: int = 50,
                 max_strain: float | None = None, max_excursion: float | None = None):
        if not isinstance(built, BuiltModel):
            raise TypeError(f"built={type(built).__name__} is invalid: must be a BuiltModel "
                            "(origami_mj.mjcf.build(pattern, scene))")
        self.built = built
        self.model = built.model
        self.check_every = check_count("check_every", check_every, minimum=1)
        for name, val in (("max_strain", max_strain), ("max_excursion", max_excursion)):
            if val is not None:
                check_positive(name, val, allow_inf=True)
                self.model.numeric(f"origami_{name}").data[0] = min(float(val), 1e300)
        self.data = mujoco.MjData(self.model)
        self._qadr = built.node_qpos_address()
        self._free = self._qadr >= 0
        # every node free, its coordinates one block of qpos (and of qvel) in node order:
        # the batched accessors then read the block instead of indexing node by node
        adr = self._qadr.ravel()
        self._qblock = (slice(int(adr[0]), int(adr[0]) + adr.size) if self._free.all()
                        and np.array_equal(adr, adr[0] + np.arange(adr.size)) else None)
        self._lattice = built.lattice_model()
        self._state_adr = int(self.model.plugin_stateadr[0])
        self._nh = built.pattern.n_hinges
        mujoco.mj_forward(self.model, self.data)

    @classmethod
    def from_pattern(cls, pattern, scene=None, **kwargs) -> "LatticeSimulation":
        """Build ``pattern`` in ``scene`` and wrap it (``kwargs`` go to the constructor)."""
        return cls(build(pattern, scene), **kwargs)

    # -- state ------------------------------------------------------------------------
    @property
    def time(self) -> float:
        """Simulated time, s."""
        return float(self.data.time)

    @property
    def pattern(self):
        """The crease pattern the model was built from."""
        return self.built.pattern

    def reset(self) -> None:
        """Back to the reference state at rest, t = 0, zero inputs."""
        mujoco.mj_resetData(self.model, self.data)
        mujoco.mj_forward(self.model, self.data)

    def get_state(self) -> np.ndarray:
        """The full physics state (time, qpos, qvel, ctrl, plugin state, ...)."""
        state = np.empty(mujoco.mj_stateSize(self.model, STATE))
        mujoco.mj_getState(self.model, self.data, state, STATE)
        return state

    @property
    def max_strain(self) -> float:
        """The bar-strain divergence bound of this model (|l/L0 - 1|)."""
        return float(self.model.numeric("origami_max_strain").data[0])

    @property
    def max_excursion(self) -> float:
        """The crease-excursion divergence bound of this model, rad."""
        return float(self.model.numeric("origami_max_excursion").data[0])

    def set_state(self, state: np.ndarray) -> None:
        """Restore a state from :meth:`get_state` (the divergence record with it)."""
        size = mujoco.mj_stateSize(self.model, STATE)
        state = check_finite_array("state", state, shape=(size,))
        mujoco.mj_setState(self.model, self.data, state, STATE)
        mujoco.mj_forward(self.model, self.data)

    def divergence(self) -> divergence.Trip | None:
        """What the plugin's divergence watch latched since the last reset (None: healthy)."""
        return divergence.trip_of(list(divergence.record(self.model, self.data).values()))

    def health(self) -> dict:
        """The plugin's divergence record: status, trip details, and the largest strain and
        crease excursion (rad) of any step since the last reset."""
        return divergence.record(self.model, self.data)

    # -- physics accessors ------------------------------------------------------------
    def node_positions(self) -> np.ndarray:
        """(n, 3) current node positions, m."""
        x = self.pattern.nodes.copy()
        x[self._free] += self.data.qpos[self._qadr[self._free]]
        return x

    def node_velocities(self) -> np.ndarray:
        """(n, 3) current node velocities, m/s."""
        v = np.zeros((self.pattern.n_nodes, 3))
        dof = self._qadr  # slide joints: qpos and dof addresses coincide (nq == nv)
        v[self._free] = self.data.qvel[dof[self._free]]
        return v

    def set_node_positions(self, x: np.ndarray) -> None:
        """Place the nodes (fixed coordinates are ignored) and recompute derived data."""
        x = check_finite_array("x", x, shape=self.pattern.nodes.shape)
        self.data.qpos[self._qadr[self._free]] = (x - self.pattern.nodes)[self._free]
        mujoco.mj_forward(self.model, self.data)

    def _continuous_reference(self) -> np.ndarray:
        # the plugin keeps (angle, cos, sin) per hinge; the angle is the continuous one
        return self.data.plugin_state[self._state_adr:self._state_adr + 3 * self._nh:3]

    def crease_angles(self) -> np.ndarray:
        """(n_hinges,) dihedral angles, rad, continuous through 0 / 2 pi."""
        from origami_mj.mechanics.lattice import dihedral_angles

        return dihedral_angles(self.node_positions(), self.pattern.hinges,
                               self._continuous_reference())

    def rest_angles(self) -> np.ndarray:
        """(n_hinges,) current rest angles: phi0 + W tanh(u) on actuated creases, rad."""
        p = self.built.params
        rest = p.hinge_rest.copy()
        act = p.hinge_channel >= 0
        rest[act] += p.hinge_weight[act] * np.tanh(self.data.ctrl[p.hinge_channel[act]])
        return rest

    def energy(self) -> dict:
        """Kinetic and potential energies (J) and their sum ``total``."""
        pot = self._lattice.energy(self.node_positions(), self.rest_angles(),
                                   self._continuous_reference())
        v = self.node_velocities()
        kin = 0.5 * float(np.sum(self.built.params.masses[:, None] * v * v))
        out = {"kinetic": kin, **{k: val for k, val in pot.items() if k != "total"}}
        out["potential"] = pot["total"]
        out["total"] = kin + pot["total"]
        return out

    # -- stepping ---------------------------------------------------------------------
    def set_ctrl(self, ctrl) -> None:
        """Set the actuated groups' inputs u (one per group)."""
        ctrl = np.atleast_1d(check_finite_array("ctrl", ctrl))
        if ctrl.shape != (self.model.nu,):
            raise ValueError(f"ctrl has shape {ctrl.shape}: must be ({self.model.nu},), "
                             "one input per actuated crease group")
        self.data.ctrl[:] = ctrl

    def step(self, nstep: int = 1, ctrl=None) -> None:
        """Advance ``nstep`` (>= 0) steps with inputs held at ``ctrl`` (if given).

        Raises DivergenceError, with the state restored to a good one, when the plugin's
        per-step watch trips (it sees every state a step starts from, so the state the
        last step reached is checked by the next step or ``mj_forward``).
        """
        left = check_count("nstep", nstep)
        if ctrl is not None:
            self.set_ctrl(ctrl)
        earlier = None
        while left > 0:
            chunk = min(left, self.check_every)
            good = self.get_state()
            mujoco.mj_step(self.model, self.data, chunk)
            self.check_health(good, earlier)
            earlier = good
            left -= chunk

    def run(self, controls=None, nstep: int | None = None,
            record_qpos: bool = False, record_angles: bool = True) -> Recording:
        """Open-loop run through ``mujoco.rollout``; the loop is in C.

        Args:
            controls: (nstep, nu) inputs, one row per step; or a function u(t) of time
                (s), sampled by :func:`controls_from_function` where the integrator wants
                it (midpoint for RK4, start for the Euler family); or None to hold the
                current ctrl.
            nstep: number of steps when ``controls`` is None or a function.
            record_qpos: also return qpos after each step.
            record_angles: return crease angles (sensor data, or computed from the
                states when the scene has no sensors; False skips that work).
        Returns one sample per step. With sensors, MuJoCo evaluates them at the start
        of each step, so sample i is the state at ``t0 + i * timestep``; without sensors
        the angles are computed from the states after each step (``t0 + (i+1) dt``).
        ``time`` holds the sample times either way; ``qpos`` is after each step.
        """
        from mujoco import rollout

        controls, start, reference = self.prepare_run(controls, nstep)
        state, sensordata = rollout.rollout(self.model, self.data, start[None],
                                            controls[None], persistent_pool=False)
        return self.finish_run(start, reference, state[0], sensordata[0], record_qpos,
                               record_angles)

    def prepare_run(self, controls=None, nstep: int | None = None):
        """The first half of :meth:`run`: (per-step controls (nstep, nu), the start state,
        the continuous angle reference at the start), checked. A batched driver
        (:mod:`origami_mj.optimize.shared_teacher_forcing`) rolls several designs' runs out together and
        hands each one's rows to :meth:`finish_run`."""
        m = self.model
        if callable(controls):
            if nstep is None:
                raise ValueError("nstep must be given when controls is a function")
            from origami_mj.mjcf.presets import input_sampling

            nstep = check_count("nstep", nstep, minimum=1)
            self._check_run_memory(nstep)
            controls = controls_from_function(controls, nstep, m.opt.timestep, self.time,
                                              input_sampling(self.built.scene.integrator))
        if controls is None:
            if nstep is None:
                raise ValueError("nstep must be given when controls is None")
            nstep = check_count("nstep", nstep, minimum=1)
            self._check_run_memory(nstep)
            controls = np.tile(self.data.ctrl, (nstep, 1))
        controls = self._control_rows(controls, nstep)
        return controls, self.get_state(), self._continuous_reference().copy()

    def finish_run(self, start, reference, state, sensordata, record_qpos: bool = False,
                   record_angles: bool = True) -> Recording:
        """The second half of :meth:`run`: check the rolled-out rows ``state`` (nstep,
        nstate) and ``sensordata`` of a run from ``start`` (DivergenceError with the state
        restored to ``start``; MuJoCo's warnings are read off this simulation's data), set
        the final state and return the Recording."""
        m = self.model
        trip = divergence.first_trip(m, state)
        warned = [w for w in _BAD if self.data.warning[w].number]
        if trip is not None or warned or not np.all(np.isfinite(state[-1])):
            for w in warned:
                self.data.warning[w].number = 0
            self.set_state(start)
            note = f" The state was restored to the start of the run (t = {start[0]:.6g} s)."
            if trip is not None:
                raise divergence.error(trip[1], self.pattern, m, self.built.scene.integrator,
                                       note)
            bad = ~np.all(np.isfinite(state), axis=1)
            first = int(np.argmax(bad)) if bad.any() else len(state) - 1
            names = ", ".join(mujoco.mjtWarning(w).name for w in warned) or "non-finite state"
            raise DivergenceError(
                f"simulation diverged within {first + 1} steps of t = {start[0]:.6g} s "
                f"({names}; timestep {m.opt.timestep:g} s, integrator "
                f"{self.built.scene.integrator}); reduce the timestep." + note,
                float(start[0]), None, reason=names)
        mujoco.mj_setState(m, self.data, state[-1], STATE)
        mujoco.mj_forward(m, self.data)  # this evaluates the final state too
        trip = self.divergence()
        if trip is not None:
            self.set_state(start)
            raise divergence.error(
                trip, self.pattern, m, self.built.scene.integrator,
                f" The state was restored to the start of the run (t = {start[0]:.6g} s).")
        t = state[:, 0]
        if m.nsensordata:
            angles = sensordata
            t = t - m.opt.timestep
        elif record_angles:
            angles = self._angles_from_states(state, reference)
        else:
            angles = None
        qpos = state[:, 1:1 + m.nq] if record_qpos else None
        return Recording(time=t, crease_angles=angles, qpos=qpos)

    def _check_run_memory(self, nstep: int) -> None:
        # mujoco.rollout returns every step's state and sensor data, plus the angles here
        m = self.model
        check_memory(f"a run of {nstep} steps", 8.0 * nstep * (
            mujoco.mj_stateSize(m, STATE) + m.nsensordata + m.nq + self._nh))

    def _control_rows(self, controls, nstep) -> np.ndarray:
        """(nstep, nu) finite inputs from what :meth:`run` was given, or a ValueError."""
        nu = self.model.nu
        c = check_finite_array("controls", controls)
        if c.ndim == 1 and nu == 1:
            c = c[:, None]
        if c.ndim != 2 or c.shape[1] != nu or c.shape[0] < 1:
            raise ValueError(f"controls has shape {np.shape(controls)}: must be (nstep, {nu}), "
                             f"one row per step and one column per actuated group"
                             + (" (or (nstep,))" if nu == 1 else ""))
        self._check_run_memory(c.shape[0])
        if nstep is not None and c.shape[0] != nstep:
            raise ValueError(f"controls has {c.shape[0]} rows but nstep={nstep!r}: they must "
                             "agree (or leave nstep out)")
        return c

    def _angles_from_states(self, state, reference):
        """Continuous crease angles of every row of ``state`` (vectorised over time)."""
        from origami_mj.mechanics.lattice import dihedral_angles

        m = self.model
        x = np.broadcast_to(self.pattern.nodes, (len(state),) + self.pattern.nodes.shape).copy()
        x[:, self._free] += state[:, 1:1 + m.nq][:, self._qadr[self._free]]
        raw = dihedral_angles(x, self.pattern.hinges)
        # unwrap along time from the continuous angles at the start of the run
        return np.unwrap(np.vstack([reference[None], raw]), axis=0)[1:]

    def check_health(self, good_state: np.ndarray, earlier: np.ndarray | None = None) -> None:
        """Raise DivergenceError (state restored to ``good_state``) if the plugin's watch
        tripped, MuJoCo warned or the state is not finite.

        A step evaluates the state it starts from, so a trip at ``good_state``'s own time
        means that state was already bad: then ``earlier`` (the good state before it, if
        given) is restored instead.
        """
        d = self.data
        trip = self.divergence()
        warned = [w for w in _BAD if d.warning[w].number > 0]
        finite = np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))
        if trip is None and finite and not warned:
            return
        for w in warned:
            d.warning[w].number = 0
        note = (" The state was restored to the last good one "
                f"(t = {good_state[0]:.6g} s).")
        if trip is not None:
            if trip.time <= good_state[0] and earlier is not None:
                good_state = earlier
                note = (" The state was restored to the last good one "
                        f"(t = {good_state[0]:.6g} s).")
            self.set_state(good_state)
            raise divergence.error(trip, self.pattern, self.model, self.built.scene.integrator,
                                   note)
        t_bad = float(d.time)
        # the worst crease is read off the blown-up state when it is still finite (that is
        # where the instability shows), else off the last good state
        where = "at the diverged state" if finite else "at the last good state"
        if not finite:
            self.set_state(good_state)
        dev = np.abs(self.crease_angles() - self.rest_angles())
        worst = int(np.argmax(dev))
        self.set_state(good_state)
        kind = "fold crease" if self.pattern.hinge_kind[worst] == 0 else "facet hinge"
        names = ", ".join(mujoco.mjtWarning(w).name for w in warned) or "non-finite state"
        raise DivergenceError(
            f"simulation diverged between t = {good_state[0]:.6g} s and t = {t_bad:.6g} s "
            f"({names}); worst crease: hinge {worst} ({kind}, nodes "
            f"{self.pattern.hinges[worst].tolist()}, {dev[worst]:.3g} rad from rest {where}). "
            f"Timestep {self.model.opt.timestep:g} s with {self.built.scene.integrator} is "
            "past the stable step: reduce it." + note,
            float(good_state[0]), worst, reason=names)
