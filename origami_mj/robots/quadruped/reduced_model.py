"""A reduced quadruped: a rigid body on four two-joint legs, calibrated to the lattice's gaits.

Not a reduction of the arc-Miura lattice (:class:`~origami_mj.robots.quadruped.robot.
OrigamiQuadruped`, the reference model) but a stand-in for it, built only from MuJoCo's own
elements (no plugin), so that it steps ~100x faster and could run on MuJoCo's GPU
backends: one free rigid body for the Miura body and bridge, and per leg

* a *hip* hinge about y at the leg's top (the swing: it moves the foot along x), and
* a *knee* slide along the leg (the lift: it raises the foot),

each driven by a position actuator (stiffness ``kp``, damping ``kv``, a force limit)
whose set-point is a linear combination of the leg's two fold commands, the swing and
lift channels' rest-angle offsets u = W tanh(z) (rad) of the lattice. The foot is two
spheres at the ends of the lattice's row of four foot vertices (53.6 mm along y; a capsule
lying on the plane gets one contact when it tilts, and the robot spins on it), on the
ground with the same Coulomb friction. The set-point gains, stiffnesses, damping and masses are
calibrated so that the teacher-forced gaits travel as the lattice's do
(``benchmarks/quadruped_reduced.py``); :data:`REDUCED_PARAMS` holds the calibrated values.
Legs are numbered as the lattice's: 1 front-left, 2 front-right, 3 rear-left, 4 rear-right.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import mujoco
import numpy as np

from origami_mj.validation import check_positive, check_real, require

__all__ = ["GAIT_PARAMS", "LEG_XY", "REDUCED_PARAMS", "ReducedParams", "foot_speed_limit",
           "reduced_quadruped_xml"]

#: (x, y) of each leg's foot row centre, m (the lattice's feet: x = +-12.1 mm, rows
#: y = +-17.9 .. +-71.5 mm), legs 1 FL, 2 FR, 3 RL, 4 RR
LEG_XY = ((0.0121, 0.0447), (0.0121, -0.0447), (-0.0121, 0.0447), (-0.0121, -0.0447))
HIP_HEIGHT = 0.0316       # m, where the legs join the body (the lattice's leg tops)
FOOT_HALF_LENGTH = 0.0268  # m, half the lattice's row of foot vertices along y
BODY_HALF = (0.009, 0.0715, 0.0069)  # m, the Miura body's box half-sizes
BODY_CENTRE_Z = 0.0435    # m


@dataclass(frozen=True)
class ReducedParams:
    """The reduced model's physical parameters (SI).

    ``swing_gain`` and ``lift_gain``: (front, rear) pairs of (gain on the swing command,
    gain on the lift command); the hip's set-point is ``swing_gain . (u_s, u_l)`` rad and
    the knee's ``lift_gain . (u_s, u_l)`` m, u in rad. The rear legs are the front legs
    mirrored in x, as in the lattice.
    """

    hip_kp: float = 2e-3        # N m / rad, hip stiffness
    hip_kv: float = 2e-5        # N m s / rad
    knee_kp: float = 10.0       # N / m, the leg's axial stiffness
    knee_kv: float = 0.05       # N s / m
    body_mass: float = 6.8e-4   # kg (the lattice's 68 body and bridge vertices)
    leg_mass: float = 1.4e-4    # kg, each of the two links of a leg (28 vertices per leg)
    foot_radius: float = 5e-4   # m
    swing_gain: tuple = ((0.1, 0.0), (0.2, 0.0))  # rad/rad: (front, rear) x (u_s, u_l)
    lift_gain: tuple = ((0.0, 1e-3), (0.0, 1e-3))  # m/rad
    hip_armature: float = 0.0   # kg m^2, the hip's added (rotor) inertia
    knee_armature: float = 0.0  # kg, the knee's added inertia
    hip_force: float = 0.02     # N m, the hip actuator's moment limit
    knee_force: float = 0.2     # N, the knee actuator's force limit
    foot_friction: float = 1.0  # the feet's Coulomb coefficient over the ground's (slip)
    extras: dict = field(default_factory=dict)

    def with_vector(self, names, values) -> "ReducedParams":
        """A copy with the named scalars (``'swing_gain.0.1'``: an entry of a gain table)
        set to ``values``."""
        out = {f: getattr(self, f) for f in ("swing_gain", "lift_gain")}
        out = {k: [list(r) for r in v] for k, v in out.items()}
        simple = {}
        for name, v in zip(names, values):
            if "." in name:
                base, i, j = name.split(".")
                out[base][int(i)][int(j)] = float(v)
            else:
                simple[name] = float(v)
        return replace(self, **simple, **{k: tuple(tuple(r) for r in v) for k, v in out.items()})

    def check(self) -> "ReducedParams":
        """These parameters, each checked finite and > 0 (a ``ValueError`` names one that is
        not)."""
        for name in ("hip_kp", "hip_kv", "knee_kp", "knee_kv", "body_mass", "leg_mass",
                     "foot_radius", "hip_force", "knee_force", "foot_friction"):
            check_positive(name, getattr(self, name))
        for name in ("hip_armature", "knee_armature"):
            check_real(name, getattr(self, name), 0.0)
        for name in ("swing_gain", "lift_gain"):
            g = np.asarray(getattr(self, name), dtype=float)
            require(g.shape == (2, 2) and np.all(np.isfinite(g)), name, getattr(self, name),
                    "a finite (front, rear) x (swing, lift) 2 x 2 table")
        return self


GAIT_PARAMS = ReducedParams(
    hip_kp=0.2384, hip_kv=0.02204, hip_armature=3.628e-4,
    knee_kp=20.76, knee_kv=1.920, knee_armature=0.03147,
    swing_gain=((-0.03736, -0.1884), (0.08235, 0.08185)),
    lift_gain=((5.631e-4, 4.513e-4), (-5.967e-4, -9.242e-4)))
"""The first calibration's parameters (``benchmarks/quadruped_reduced.py calibrate``,
evaluation 83ebf2c7b94ecb9f, rounded to 4 digits), fitted on the three teacher gaits only:
legs whose joints have one natural frequency, 25.6 rad/s (armature, which adds inertia but
no weight, brings them down to it), and damping ratio 1.18; the masses are the lattice's
(1.8 g)."""

REDUCED_PARAMS = ReducedParams(
    hip_kp=0.9141, hip_kv=0.1192, hip_armature=2.888e-3,
    knee_kp=16.63, knee_kv=2.170, knee_armature=0.02754,
    swing_gain=((-0.008656, -0.1555), (0.07196, 0.1484)),
    lift_gain=((6.579e-4, -5.178e-6), (-7.170e-4, -8.344e-4)),
    foot_friction=0.8529)
"""The calibrated parameters (``benchmarks/quadruped_reduced_commands.py calibrate``,
evaluation 6683ba2a178c238b, rounded to 4 digits): the three teacher gaits within the
issue's bounds and, as near as this model gets, the lattice under random, saturated and
faster commands and the first learned policies' actions; stiffer, slower hips than
:data:`GAIT_PARAMS` (17.8 rad/s, damping ratio 1.16) and feet at 0.85 of the ground's
friction."""


def reduced_quadruped_xml(params: ReducedParams = REDUCED_PARAMS, friction: float = 0.4,
                          timestep: float = 2e-3, integrator: str = "implicitfast") -> str:
    """MJCF of the reduced quadruped standing on the ground (only MuJoCo-native elements)."""
    params.check()
    check_real("friction", friction, 0.0)
    check_real("timestep", timestep, 0.0, 0.01, lo_open=True, unit="s")
    require(integrator in ("Euler", "implicitfast", "implicit"), "integrator", integrator,
            "'Euler', 'implicitfast' or 'implicit'")
    p = params
    condim = 1 if friction == 0 else 3  # frictionless: normal force only (both geoms say so)
    fr = f'friction="{friction!r} 0.005 0.0001" condim="{condim}"'
    # the feet's own coefficient (priority: a foot-ground contact takes the foot's)
    foot_fr = fr if p.foot_friction == 1.0 else (
        f'friction="{friction * p.foot_friction!r} 0.005 0.0001" condim="{condim}" priority="1"')
    r = p.foot_radius
    leg_len = HIP_HEIGHT - r  # hip to foot axis: the foot rests on the ground at rest
    bx, by, bz = BODY_HALF
    legs = []
    for k, (x, y) in enumerate(LEG_XY, start=1):
        legs.append(f"""
      <body name="thigh{k}" pos="{x!r} {y!r} {HIP_HEIGHT - BODY_CENTRE_Z!r}">
        <joint name="hip{k}" type="hinge" axis="0 1 0" armature="{p.hip_armature!r}"/>
        <geom type="capsule" fromto="0 0 0 0 0 {-0.5 * leg_len!r}" size="{r!r}" mass="{p.leg_mass!r}" contype="0" conaffinity="0"/>
        <body name="shin{k}" pos="0 0 {-0.5 * leg_len!r}">
          <joint name="knee{k}" type="slide" axis="0 0 1" armature="{p.knee_armature!r}"/>
          <geom type="capsule" fromto="0 0 0 0 0 {-0.5 * leg_len!r}" size="{r!r}" mass="{0.2 * p.leg_mass!r}" contype="0" conaffinity="0"/>
          <geom name="foot{k}a" type="sphere" pos="0 {FOOT_HALF_LENGTH!r} {-0.5 * leg_len!r}" size="{r!r}" mass="{0.4 * p.leg_mass!r}" {foot_fr}/>
          <geom name="foot{k}b" type="sphere" pos="0 {-FOOT_HALF_LENGTH!r} {-0.5 * leg_len!r}" size="{r!r}" mass="{0.4 * p.leg_mass!r}" {foot_fr}/>
        </body>
      </body>""")
    acts = []
    for k in range(1, 5):
        acts.append(f'    <position name="hip{k}" joint="hip{k}" kp="{p.hip_kp!r}" kv="{p.hip_kv!r}" '
                    f'forcerange="{-p.hip_force!r} {p.hip_force!r}" ctrlrange="-1 1"/>')
        acts.append(f'    <position name="knee{k}" joint="knee{k}" kp="{p.knee_kp!r}" kv="{p.knee_kv!r}" '
                    f'forcerange="{-p.knee_force!r} {p.knee_force!r}" ctrlrange="-0.02 0.02"/>')
    return f"""<mujoco model="reduced_quadruped">
  <option timestep="{timestep!r}" integrator="{integrator}" gravity="0 0 -9.81"/>
  <compiler angle="radian"/>
  <visual><headlight ambient="0.4 0.4 0.4" diffuse="0.7 0.7 0.7"/></visual>
  <default><geom rgba="0.93 0.87 0.72 1"/></default>
  <worldbody>
    <light pos="0 0 1" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="plane" size="1 1 0.01" rgba="0.45 0.5 0.55 1" {fr}/>
    <body name="torso" pos="0 0 {BODY_CENTRE_Z!r}">
      <freejoint name="root"/>
      <geom name="body" type="box" size="{bx!r} {by!r} {bz!r}" mass="{p.body_mass!r}" {fr}/>{''.join(legs)}
    </body>
  </worldbody>
  <actuator>
{chr(10).join(acts)}
  </actuator>
</mujoco>
"""


def setpoint_matrix(params: ReducedParams) -> np.ndarray:
    """(8, 8) map from the 8 channel commands u (rad; legs 1-4 swing, then legs 1-4 lift)
    to the 8 actuator set-points (hip1, knee1, ..., hip4, knee4: rad, m)."""
    S = np.zeros((8, 8))
    sg, lg = np.asarray(params.swing_gain, float), np.asarray(params.lift_gain, float)
    for k in range(4):
        fr = 0 if k < 2 else 1
        S[2 * k, k], S[2 * k, 4 + k] = sg[fr]
        S[2 * k + 1, k], S[2 * k + 1, 4 + k] = lg[fr]
    return S


def foot_speed_limit(params: ReducedParams, max_fold_rate: float) -> float:
    """The fastest a foot can move relative to the body, m/s, when every channel's
    rest-angle offset changes at ``max_fold_rate`` rad/s (the env's fold-rate limit):
    per leg, the hip set-point's rate times the hip-to-foot length plus the knee
    set-point's rate, the largest over the legs. A servo follows a rate-limited set-point
    no faster than the set-point moves when it is not underdamped (its impulse response
    does not change sign), and a body that walks on its feet, without a flight phase,
    moves no faster than they do relative to it."""
    check_positive("max_fold_rate", max_fold_rate, unit="rad/s")
    S = np.abs(setpoint_matrix(params))
    leg_len = HIP_HEIGHT - params.foot_radius
    return float(max_fold_rate * np.max(S[0::2].sum(1) * leg_len + S[1::2].sum(1)))


def build(params: ReducedParams = REDUCED_PARAMS, **kw):
    """(model, data) of :func:`reduced_quadruped_xml`, forward-computed at rest."""
    m = mujoco.MjModel.from_xml_string(reduced_quadruped_xml(params, **kw))
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    return m, d


def yaw(quat) -> float:
    """Heading of a body's x axis seen from above, rad (from its w, x, y, z quaternion)."""
    w, x, y, z = quat
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
