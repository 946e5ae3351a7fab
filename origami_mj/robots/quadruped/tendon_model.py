"""Hinges as re-linearised fixed tendons: the lattice's elasticity implicit in MuJoCo.

A prototype of a speed lever for the walking quadruped (docs/lab-log.md, "Quadruped speed
levers"). The lattice's hinge forces live in the native plugin, and MuJoCo treats a
plugin's forces explicitly under every integrator, so the stiffest hinge modes bound the
step. A MuJoCo *fixed tendon* is a linear combination of joint positions, and every vertex
here has three world-aligned slide joints whose positions are its displacement: a hinge's
dihedral angle linearised at the current state,

    phi(x) ~ phi(x_n) + g(x_n) . (x - x_n),     g = d phi / d x  (Eqs. 5.7-5.9),

is a fixed tendon with coefficients g(x_n) over the 12 slide joints of its four vertices,
and the hinge's energy K/2 (phi - phi0)^2 is that tendon's spring with stiffness K = k_b L0
and spring length s = g . q_n - phi(x_n) + phi0 (q: the joints' positions). Under the
``discrete`` integrator tendon stiffness enters the implicit metric. The linearisation is
renewed every ``relinearize_every`` control samples, or every k physics steps
(coefficients in ``model.wrap_prm``, spring lengths in ``model.tendon_lengthspring``):
between renewals the hinge's axis and wings are frozen (a lagged-Jacobian, co-rotational
treatment). The rest angles follow the actuators' controls at each renewal
(phi0 + w tanh(u), Eq. 5.13).

With ``native_bars`` the bars become spatial tendons (stiffness EA/L0, Hookean rather than
Eq. 5.3's EA/l) and the appendix's dashpots (c/2 on the full relative velocity of a bar's
ends) three fixed tendons per bar, one per axis: the plugin then keeps only the sensors.
Otherwise the bars, the damping, the sensors and the hinges not moved to tendons stay in
the plugin.
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from origami_mj.mechanics.lattice import dihedral_angles, dihedral_gradients
from origami_mj.mjcf.builder import AXES, mjcf_xml
from origami_mj.simulation import numerical_warnings

__all__ = ["LinearizedHinges", "teacher_trot"]

HINGE_SETS = ("facets", "folds", "all")


class LinearizedHinges:
    """A MuJoCo model of ``robot``'s lattice whose ``hinges`` are re-linearised tendons.

    Args:
        robot: a built :class:`~origami_mj.robots.reservoir_robot.ReservoirRobot`.
        hinges: 'facets' (the facet diagonals), 'folds' (every fold crease, actuated ones
            included) or 'all'.
        integrator: MuJoCo integrator of the new model ('discrete': tendon stiffness
            implicit).
        timestep: s (default: the robot's).
        relinearize_every: control samples between renewals of the linearisation (-k:
            every k physics steps).
        native_bars: bars and dashpots as tendons too (see the module docstring).
    """

    def __init__(self, robot, hinges: str = "facets", integrator: str = "discrete",
                 timestep: float | None = None, relinearize_every: int = 1,
                 native_bars: bool = False):
        if hinges not in HINGE_SETS:
            raise ValueError(f"hinges={hinges!r} is invalid: must be one of {HINGE_SETS}")
        if int(relinearize_every) != relinearize_every or relinearize_every == 0:
            raise ValueError(f"relinearize_every={relinearize_every!r} is invalid: must be a "
                             "nonzero integer (samples, or -k for every k physics steps)")
        self.robot = robot
        built = robot.built
        p = built.pattern
        par = built.params
        kind = p.hinge_kind
        pick = {"facets": kind == 1, "folds": kind == 0, "all": np.ones(len(kind), bool)}[hinges]
        self.hinges = np.flatnonzero(pick)
        self.quads = np.asarray(p.hinges, dtype=int)[self.hinges]
        # the plugin's hinge law 'current' (appendix) uses the current axis length; the
        # tendon keeps the rest length (the bars hold it to ~1 %)
        self.K = par.hinge_k[self.hinges] * par.hinge_l0[self.hinges]
        self.rest = par.hinge_rest[self.hinges].copy()
        self.channel = par.hinge_channel[self.hinges]
        self.weight = par.hinge_weight[self.hinges]
        kept = dataclasses.replace(par, hinge_k=np.where(pick, 0.0, par.hinge_k))
        zeta = built.scene.damping_ratio
        if native_bars:
            # the plugin keeps only the sensors: bars and dashpots become tendons
            kept = dataclasses.replace(kept, bar_ea=np.full_like(par.bar_ea, 1e-12))
        scene = dataclasses.replace(built.scene, integrator=integrator,
                                    timestep=float(timestep or built.scene.timestep),
                                    damping_ratio=0.0 if native_bars else zeta)
        self.x_ref = p.nodes.copy()
        g0 = dihedral_gradients(self.x_ref, self.quads)
        xml = mjcf_xml(p, scene, kept)
        lines = ["  <tendon>"]
        for t, (quad, g) in enumerate(zip(self.quads, g0)):
            joints = "".join(f'<joint joint="node{a}_{AXES[c]}" coef="{float(g[i, c])!r}"/>'
                             for i, a in enumerate(quad) for c in range(3))
            lines.append(f'    <fixed name="lin{t}" stiffness="{float(self.K[t])!r}" '
                         f'springlength="0">{joints}</fixed>')
        if native_bars:
            xml = _vertex_sites(xml, p.n_nodes)
            bars = np.asarray(p.bars, dtype=int)
            kbar = par.bar_ea / par.bar_rest
            mm = 0.5 * (par.masses[bars[:, 0]] + par.masses[bars[:, 1]])
            cd = zeta * np.sqrt(kbar * mm)  # the appendix dashpot c / 2, per axis
            for e, (a, b) in enumerate(bars):
                lines.append(f'    <spatial name="bar{e}" stiffness="{float(kbar[e])!r}" '
                             f'springlength="{float(par.bar_rest[e])!r}"><site site="v{a}"/>'
                             f'<site site="v{b}"/></spatial>')
            for e, (a, b) in enumerate(bars if zeta > 0 else []):
                for c in range(3):
                    lines.append(f'    <fixed name="dash{e}_{AXES[c]}" damping="{float(cd[e])!r}">'
                                 f'<joint joint="node{a}_{AXES[c]}" coef="-1"/>'
                                 f'<joint joint="node{b}_{AXES[c]}" coef="1"/></fixed>')
        lines.append("  </tendon>")
        xml = xml.replace("</mujoco>", "\n".join(lines) + "\n</mujoco>")
        self.xml = xml
        self.model = _compile(xml)
        self.data = mujoco.MjData(self.model)
        m = self.model
        adr = m.tendon_adr[:len(self.quads)]
        self._wrap = (adr[:, None] + np.arange(12)[None, :]).ravel()
        jid = m.wrap_objid[self._wrap].reshape(-1, 12)
        self._qadr = m.jnt_qposadr[jid]
        self.every = int(relinearize_every)
        self.steps_per_sample = int(round(robot.sample_period / m.opt.timestep))
        self.sample_period = self.steps_per_sample * m.opt.timestep
        self._phi = dihedral_angles(self.x_ref, self.quads)
        self.relinearize()

    def positions(self) -> np.ndarray:
        """(n, 3) vertex positions, m."""
        return self.x_ref + self.data.qpos.reshape(-1, 3)

    def relinearize(self) -> None:
        """Renew each tendon's coefficients and spring length at the current state."""
        m, d = self.model, self.data
        x = self.positions()
        self._phi = dihedral_angles(x, self.quads, reference=self._phi)
        g = dihedral_gradients(x, self.quads).reshape(-1, 12)
        m.wrap_prm[self._wrap] = g.ravel()
        lin = np.sum(g * d.qpos[self._qadr], axis=1)
        u = np.where(self.channel >= 0, d.ctrl[np.maximum(self.channel, 0)], 0.0)
        phi0 = self.rest + self.weight * np.tanh(u)
        s = lin - self._phi + phi0
        m.tendon_lengthspring[:len(s), 0] = s
        m.tendon_lengthspring[:len(s), 1] = s

    def reset(self) -> None:
        """Back to the reference state, the tendons linearised there."""
        mujoco.mj_resetData(self.model, self.data)
        self._phi = dihedral_angles(self.x_ref, self.quads)
        self.relinearize()


def teacher_trot(sim, seconds: float, gait: str = "trot", zero_friction: bool = False) -> dict:
    """Teacher-force ``gait`` on ``sim`` (a :class:`LinearizedHinges`) from rest for
    ``seconds``: speed along +x over the last two thirds (m/s), heading change (rad),
    the body's lowest clearance (m). Raises FloatingPointError when MuJoCo warns."""
    r = sim.robot
    m, d = sim.model, sim.data
    if zero_friction:
        m.geom_friction[:, 0] = 0.0
    sim.reset()
    n = int(round(seconds / sim.sample_period))
    z = r.targets(np.arange(n) * sim.sample_period, gait)
    masses = r._masses
    com = np.empty((n + 1, 3))
    x = sim.positions()
    com[0] = masses @ x / masses.sum()
    h0 = r.heading(x)
    heads, low = [h0], np.inf
    for j in range(n):
        d.ctrl[:z.shape[1]] = r.actuator_controls(z[j])
        if sim.every > 0:
            if j % sim.every == 0:
                sim.relinearize()
            mujoco.mj_step(m, d, sim.steps_per_sample)
        else:  # every -k: renew every k physics steps
            for _ in range(0, sim.steps_per_sample, -sim.every):
                sim.relinearize()
                mujoco.mj_step(m, d, -sim.every)
        warned = numerical_warnings(d)
        # a solver that gives up can leave a finite, exploded state: a vertex a metre away
        if warned or not np.all(np.isfinite(d.qpos)) or np.abs(d.qpos).max() > 1.0:
            raise FloatingPointError(f"diverged at t = {d.time:.4f} s (warnings {warned}, "
                                     f"largest displacement {np.abs(d.qpos).max():.3g} m)")
        x = sim.positions()
        com[j + 1] = masses @ x / masses.sum()
        heads.append(r.heading(x))
        low = min(low, r.body_height(x))
    heads = np.unwrap(heads)
    k = n // 3
    return {"speed": float((com[-1, 0] - com[k, 0]) / ((n - k) * sim.sample_period)),
            "heading_change": float(heads[-1] - heads[0]), "body_min_height": float(low),
            "displacement": float(com[-1, 0] - com[0, 0]), "com": com, "headings": heads}


def _compile(xml: str) -> mujoco.MjModel:
    """Compile with MuJoCo's passive dampers on: the lattice builder switches them off
    (its damping is the plugin's), the tendon dashpots here need them."""
    m = mujoco.MjModel.from_xml_string(xml)
    m.opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_DAMPER)
    return m


def _vertex_sites(xml: str, n: int) -> str:
    """A site at every vertex body's origin (a spatial tendon's ends)."""
    for a in range(n):
        head = f'<body name="node{a}" '
        i = xml.index(head)
        j = xml.index(">", i) + 1
        xml = xml[:j] + f'<site name="v{a}" pos="0 0 0" size="1e-4" group="5"/>' + xml[j:]
    return xml
