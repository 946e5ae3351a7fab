"""The compliant bidirectional driving module of Chapter 4 as planar MuJoCo linkages.

Each slider-crank bistable mechanism (Figure 4.1(a), Eqs. 4.1-4.9) is one closed
pseudo-rigid-body loop in the horizontal x-y plane (x: the module's axis), hinges about z:

* part A (the mechanism's base, link l1) and part B (link l4) are bodies; B slides along
  x relative to A (a slide joint, coordinate = the mechanism length L). That slide stands
  for the mirror-image and orthogonal slider-cranks of Figure 4.1(b), which keep l4
  parallel to l1 and B on the axis; their stiffness is lumped into the one loop modelled.
* link l2 is a body on a hinge at N1 = A + (0, l1); the joint angle is theta2 (link
  direction u(theta) = (sin theta, -cos theta), i.e. (0, -1) turned by theta about +z),
  with ``stiffness`` = K2 and ``springref`` at theta02: it stores K2 mu2^2 / 2 (Eq. 4.7).
* link l3 is a body on a hinge at N3 = B + (0, l4) (the compliant hinge between l3 and the
  parallel l4); its angle is theta3 (B does not rotate), ``stiffness`` = K3, ``springref``
  at theta03: K3 mu3^2 / 2 (Eq. 4.8).
* the loop is closed at N2 (the free pin between l2 and l3) by a ``connect`` equality
  (the z row of it is redundant in the plane and satisfied identically).

So the potential energy MuJoCo reports (mjENBL_ENERGY) along the closure is exactly
E = K2 mu2^2/2 + K3 mu3^2/2 of Eq. 4.9 (tested against
:meth:`SliderCrankBistable.energy`). The slides carry range limits just inside the
mechanism's stops (rho = l3 +- l2, ``stop_margin`` of the range), which keep the loop off
its toggle (branch-changing) points.

Module (Section 4.2.1): Segment I is the nested tristable (outer mechanism from the tail
part to part ``segI_end``, in parallel with the serial inner pair tail -> ``mid`` ->
``segI_end``: inner mechanisms B-1 and B-2), Segment II the bistable from ``segI_end`` to
``head``. Coordinates: ``inner1_length`` (slide of ``mid``, length of B-1),
``segI_length`` (slide of ``segI_end``), ``segII_length`` (slide of ``head``); B-2's length
is the fixed tendon ``inner2_length`` = segI - inner1 (with its own range limit).
qpos are offsets from the initial state (a stable state of each segment).

Crawler (``ground=True``): a ground plane, gravity, a chassis kept level (the tail part
has x and z slides only: no pitch, roll or yaw, like the Kresling rings on their axis),
frictionless skids (condim 1) under the tail and head parts, and three anchors
(Figure 4.3(a)): anchor ``B1`` on the tail part follows B-1's length, ``B2`` on part
``mid`` follows B-2's length, ``II`` on the head part follows Segment II's length. An
anchor is a pad on a vertical slide joint tied to its element length by a tendon equality
(pad height = slope x (l - l_initial)): the pad is level with the skids at the element's
cut-off length and reaches below them when the element is shorter. The chassis is rigid
in z, so the *lowest* pad carries the robot's weight and grips the ground by friction
(if none is below the skids the robot rests on the frictionless skids). Which part is
anchored is thus decided by the mechanism's state, not scripted. The pads' reaction
loads their elements (slope x weight, ~0.03 N on B-1/B-2 and ~0.08 N on Segment II with
the defaults, against mechanism forces of ~1 N). Default cut-offs (40, 40, 75 mm) and
slopes (0.1, 0.1, 0.3) were picked by a small grid (B-1/B-2 cut-off 35-50 mm, slope
0.1-0.3; Segment II cut-off 75-88 mm) maximising the smaller of the forward and backward
gaits of the two designs of ``CYCLE_DESIGNS``. One position actuator acts on the fixed
tendon ``total_length`` = segI + segII.

Units: m, kg, s, N m/rad.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from origami_mj.mechanics.compliant import (
    DrivingModule,
    SliderCrankBistable,
    table_4_1_module,
)
from origami_mj.patterns.pattern import require

from origami_mj.mjcf.builder import compile_model

__all__ = [
    "INTEGRATORS",
    "CompliantModuleSpec",
    "build_compliant_module",
    "compliant_module_xml",
    "crank_qpos",
    "default_module",
]

ELEMENTS = ("inner1", "inner2", "segII")

#: MJCF integrator names accepted by :class:`CompliantModuleSpec`.
INTEGRATORS = ("Euler", "RK4", "implicit", "implicitfast")


def default_module() -> DrivingModule:
    """Table 4.1 as printed (K2 = 0)."""
    return table_4_1_module()


@dataclass
class CompliantModuleSpec:
    """Parameters of the MuJoCo compliant module / crawler (SI units).

    module: the quasi-static :class:`DrivingModule` whose mechanisms are built.
    states: (Segment I state index into ``tristable.stable_states()``, Segment II state
        index into ``bistable.stable_lengths()``) of the initial configuration.
    part_mass, link_mass: kg per rigid part (4) and per link body (8).
    joint_damping: N s/m on the slides; hinges get it times ``hinge_damping_scale`` m^2.
    stop_margin: slide limits this fraction of each mechanism's range inside its stops.
    ground: build the crawler (plane, gravity, anchors, actuator).
    actuated: add the total-length position actuator (always on with ``ground``); without
        it the module is unloaded.
    cutoffs: element lengths (B-1, B-2, Segment II), m, below which the anchor grips.
    anchor_slope: pad travel per unit of element contraction (B-1, B-2, Segment II).
    pad_radius, pad_mass, skid_depth: m, kg, m (skid bottom below the parts).
    friction: pad-ground sliding friction.
    actuator_kp (N/m), actuator_damping (N s/m): the total-length position actuator.
    gravity: m/s^2.
    timestep: s.
    integrator: MuJoCo integrator name, one of :data:`INTEGRATORS` (default
        "implicitfast"; see :data:`origami_mj.robots.compliant_crawler.robot.ACCURACY_PRESETS`
        for measured error and speed of each).
    noslip_iterations: MuJoCo's noslip post-processing iterations (default 20; 0: off).
        MuJoCo's soft static friction lets a loaded pad creep: without noslip the
        crawler loses 4.5-11 mm of its gait per cycle to it, more at slower actuation
        (``benchmarks/compliant_rate.py``); 20 iterations remove most of it for ~20 %
        more time a step.
    """

    module: DrivingModule = field(default_factory=default_module)
    states: tuple = (0, 0)
    part_mass: float = 0.005
    link_mass: float = 0.0005
    joint_damping: float = 0.3
    hinge_damping_scale: float = 1e-4
    stop_margin: float = 0.01
    ground: bool = False
    actuated: bool = True
    cutoffs: tuple = (0.04, 0.04, 0.075)
    anchor_slope: tuple = (0.1, 0.1, 0.3)
    pad_radius: float = 0.004
    pad_mass: float = 0.001
    skid_depth: float = 0.03
    friction: float = 1.0
    actuator_kp: float = 5000.0
    actuator_damping: float = 20.0
    gravity: tuple = (0.0, 0.0, -9.81)
    timestep: float = 5e-4
    solref_connect: tuple = (0.002, 1.0)
    integrator: str = "implicitfast"
    noslip_iterations: int = 20

    def __post_init__(self):
        require(isinstance(self.module, DrivingModule), "module", self.module, "a DrivingModule")
        st_I = self.module.tristable.stable_states()
        st_II = self.module.bistable.stable_lengths()
        require(len(st_I) >= 1 and len(st_II) >= 1, "module", self.module,
                "segments with stable states")
        require(len(self.states) == 2 and 0 <= self.states[0] < len(st_I)
                and 0 <= self.states[1] < len(st_II), "states", self.states,
                f"(index < {len(st_I)}, index < {len(st_II)})")
        for name in ("part_mass", "link_mass", "joint_damping", "pad_radius", "pad_mass",
                     "skid_depth", "timestep", "actuator_kp"):
            v = getattr(self, name)
            require(math.isfinite(v) and v > 0, name, v, "> 0 and finite")
        require(self.integrator in INTEGRATORS, "integrator", self.integrator,
                f"one of {INTEGRATORS}")
        require(isinstance(self.noslip_iterations, (int, np.integer))
                and 0 <= self.noslip_iterations <= 1000, "noslip_iterations",
                self.noslip_iterations, "an integer in [0, 1000]")
        require(math.isfinite(self.friction) and self.friction >= 0, "friction", self.friction,
                ">= 0")
        require(self.actuator_damping >= 0, "actuator_damping", self.actuator_damping, ">= 0")
        require(0 < self.stop_margin < 0.2, "stop_margin", self.stop_margin, "in (0, 0.2)")
        require(len(self.anchor_slope) == 3 and all(math.isfinite(v) and v > 0
                                                   for v in self.anchor_slope),
                "anchor_slope", self.anchor_slope, "three positive slopes (B-1, B-2, Segment II)")
        require(len(self.cutoffs) == 3 and all(c > 0 for c in self.cutoffs), "cutoffs",
                self.cutoffs, "three positive lengths (B-1, B-2, Segment II), m")
        LI, a = st_I[self.states[0]]
        self._init = {"inner1": a, "inner2": LI - a, "segI": LI,
                      "segII": st_II[self.states[1]]}

    @property
    def initial_lengths(self) -> dict:
        """Initial element lengths {'inner1', 'inner2', 'segI', 'segII'}, m."""
        return dict(self._init)

    @property
    def mechanisms(self) -> dict:
        """The module's mechanisms by body name: the outer and two inner linkages and Segment II."""
        m = self.module
        return {"outer": m.tristable.outer, "inner1": m.tristable.inner,
                "inner2": m.tristable.inner, "segII": m.bistable}


def _f(x) -> str:
    return " ".join(repr(float(v)) for v in np.ravel(x))


def _quat_z(angle: float) -> str:
    return _f([math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)])


def crank_qpos(mech: SliderCrankBistable, L, L_init: float):
    """(q2, q3): hinge offsets of links l2 and l3 closing the loop at length L (m)."""
    t2, t3 = mech.angles(L)
    t20, t30 = mech.angles(L_init)
    return np.asarray(t2) - t20, np.asarray(t3) - t30


def _crank(name, mech: SliderCrankBistable, L0, z, spec, side=1.0):
    """XML pieces of one loop: (bodies in A, bodies in B, connect equality)."""
    l1, l2, l3, l4 = mech.links
    t2, t3 = (float(v) for v in mech.angles(L0))
    m, damp = spec.link_mass, spec.joint_damping * spec.hinge_damping_scale
    # rod inertia about its centre
    def inertial(length, sgn):
        i = m * length ** 2 / 12
        return (f'<inertial pos="0 {sgn * length / 2!r} 0" mass="{m!r}" '
                f'diaginertia="{i!r} {1e-3 * i!r} {i!r}"/>')
    a = [f'<body name="{name}_l2" pos="0 {l1!r} {z!r}" quat="{_quat_z(t2)}">',
         f'  <joint name="{name}_N1" type="hinge" axis="0 0 1" stiffness="{mech.k2!r}" '
         f'springref="{mech.theta02 - t2!r}" damping="{damp!r}"/>',
         f'  {inertial(l2, -1)}',
         f'  <geom type="capsule" fromto="0 0 0 0 {-l2!r} 0" size="0.0015" rgba="0.3 0.3 0.8 1"/>',
         '</body>']
    b = [f'<body name="{name}_l3" pos="0 {l4!r} {z!r}" quat="{_quat_z(t3)}">',
         f'  <joint name="{name}_N3" type="hinge" axis="0 0 1" stiffness="{mech.k3!r}" '
         f'springref="{mech.theta03 - t3!r}" damping="{damp!r}"/>',
         f'  {inertial(l3, 1)}',
         f'  <geom type="capsule" fromto="0 0 0 0 {l3!r} 0" size="0.0012" rgba="0.8 0.4 0.2 1"/>',
         '</body>']
    eq = (f'<connect name="{name}_N2" body1="{name}_l2" body2="{name}_l3" '
          f'anchor="0 {-l2!r} 0" solref="{_f(spec.solref_connect)}"/>')
    return a, b, eq


def _range(mech, L0, margin):
    lo, hi = mech.length_range
    w = margin * (hi - lo)
    return lo + w - L0, hi - w - L0


def compliant_module_xml(spec: CompliantModuleSpec) -> str:
    """MJCF of the module (the crawler when ``spec.ground``)."""
    L = spec._init
    mech = spec.mechanisms
    crawler = spec.ground
    cranks = {name: _crank(name, mech[name], L[length], offset, spec)
              for name, length, offset in (("outer", "segI", 0.0), ("inner1", "inner1", 0.01),
                                           ("inner2", "inner2", 0.01), ("segII", "segII", 0.0))}
    ranges = {key: _range(mech[name], L[key], spec.stop_margin)
              for name, key in (("outer", "segI"), ("inner1", "inner1"), ("inner2", "inner2"),
                                ("segII", "segII"))}
    g = spec.gravity if crawler else (0.0, 0.0, 0.0)
    lines = [
        '<mujoco model="compliant_module">',
        '  <compiler angle="radian" autolimits="true"/>',
        f'  <option timestep="{spec.timestep!r}" integrator="{spec.integrator}" gravity="{_f(g)}"'
        + (f' noslip_iterations="{int(spec.noslip_iterations)}"' if spec.noslip_iterations else '')
        + '>',
        f'    <flag contact="{"enable" if crawler else "disable"}" energy="enable"/>',
        '  </option>',
        '  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="0" offsamples="0"/></visual>',
        '  <default>',
        f'    <joint damping="{spec.joint_damping!r}" armature="1e-6"/>',
        '    <geom contype="0" conaffinity="0" mass="0"/>',
        '  </default>',
        '  <worldbody>',
        '    <light pos="0 0 1" dir="0 0 -1" directional="true"/>',
    ]
    lines += _compliant_bodies(spec, cranks, ranges)
    lines.append('  </worldbody>')
    lines += _compliant_elements(spec, [c[2] for c in cranks.values()], ranges["inner2"])
    lines.append('</mujoco>')
    return "\n".join(lines) + "\n"


def _indent(lines, n):
    return [" " * n + s for s in lines]


def _part_inertial(pm: float) -> str:
    """A rigid part's inertial element (``pm`` kg, a small isotropic inertia)."""
    return (f'<inertial pos="0 0 0" mass="{pm!r}" diaginertia="{pm * 1e-4!r} '
            f'{pm * 1e-4!r} {pm * 1e-4!r}"/>')


def _pad_lines(spec: CompliantModuleSpec, key: str, n: int) -> list:
    """The anchor pad of element ``key``, indented ``n`` (none off the ground)."""
    if not spec.ground:
        return []
    r = spec.pad_radius
    # pad bottom level with the skids at the cut-off length
    k = ELEMENTS.index(key)
    zc0 = -spec.skid_depth + r - spec.anchor_slope[k] * (spec.cutoffs[k] - spec._init[key])
    return _indent([f'<body name="pad_{key}" pos="0 0 {zc0!r}" gravcomp="1">',
                    f'  <joint name="pad_{key}" type="slide" axis="0 0 1" damping="0.5"/>',
                    f'  <geom name="pad_{key}" type="sphere" size="{r!r}" mass="{spec.pad_mass!r}" '
                    f'friction="{spec.friction!r} 0.005 0.0001" condim="3" contype="1" '
                    'conaffinity="0" rgba="0.9 0.3 0.6 1"/>',
                    f'  <site name="pad_{key}" type="sphere" size="{1.3 * r!r}" rgba="0 0 0 0"/>',
                    '</body>'], n)


def _skid_lines(spec: CompliantModuleSpec, name: str, n: int) -> list:
    """A frictionless skid under part ``name``, indented ``n`` (none off the ground)."""
    if not spec.ground:
        return []
    r = spec.pad_radius
    return _indent([f'<geom name="skid_{name}" type="sphere" size="{r!r}" '
                    f'pos="0 0 {-spec.skid_depth + r!r}" condim="1" contype="1" conaffinity="0" '
                    'mass="0" rgba="0.5 0.5 0.5 1"/>'], n)


def _compliant_bodies(spec: CompliantModuleSpec, cranks: dict, ranges: dict) -> list:
    """The ground and the module's chain of parts: tail, mid, Segment I's end, head, with
    the cranks' links and the pads."""
    L, pm, crawler = spec._init, spec.part_mass, spec.ground
    (outer_a, outer_b, _), (in1_a, in1_b, _), (in2_a, in2_b, _), (s2_a, s2_b, _) = (
        cranks[k] for k in ("outer", "inner1", "inner2", "segII"))
    z0 = spec.skid_depth + 0.001 if crawler else 0.0
    lines = []
    if crawler:
        lines.append(f'    <geom name="ground" type="plane" size="2 0.5 0.1" condim="1" '
                     f'friction="{spec.friction!r} 0.005 0.0001" contype="0" conaffinity="1" '
                     'rgba="0.8 0.85 0.9 1"/>')
    lines.append(f'    <body name="tail" pos="0 0 {z0!r}">')
    if crawler:
        lines.append('      <joint name="root_x" type="slide" axis="1 0 0" damping="0"/>')
        lines.append('      <joint name="root_z" type="slide" axis="0 0 1" damping="0"/>')
    lines.append(f'      {_part_inertial(pm)}')
    lines.append('      <geom type="box" size="0.004 0.03 0.004" rgba="0.2 0.6 0.3 1"/>')
    lines += _skid_lines(spec, "tail", 6)
    lines += _pad_lines(spec, "inner1", 6)
    lines += _indent(outer_a + in1_a, 6)
    # part mid: between B-1 and B-2
    lines.append(f'      <body name="mid" pos="{L["inner1"]!r} 0 0">')
    lines.append(f'        <joint name="inner1_length" type="slide" axis="1 0 0" '
                 f'range="{_f(ranges["inner1"])}" solreflimit="0.002 1"/>')
    lines.append(f'        {_part_inertial(pm)}')
    lines.append('        <geom type="box" size="0.003 0.02 0.003" pos="0 0.02 0.01" rgba="0.2 0.6 0.3 1"/>')
    lines += _pad_lines(spec, "inner2", 8)
    lines += _indent(in1_b + in2_a, 8)
    lines.append('      </body>')
    # part segI_end = A of Segment II
    lines.append(f'      <body name="segI_end" pos="{L["segI"]!r} 0 0">')
    lines.append(f'        <joint name="segI_length" type="slide" axis="1 0 0" '
                 f'range="{_f(ranges["segI"])}" solreflimit="0.002 1"/>')
    lines.append(f'        {_part_inertial(pm)}')
    lines.append('        <geom type="box" size="0.004 0.03 0.004" rgba="0.2 0.6 0.3 1"/>')
    lines += _indent(outer_b + in2_b + s2_a, 8)
    lines.append(f'        <body name="head" pos="{L["segII"]!r} 0 0">')
    lines.append(f'          <joint name="segII_length" type="slide" axis="1 0 0" '
                 f'range="{_f(ranges["segII"])}" solreflimit="0.002 1"/>')
    lines.append(f'          {_part_inertial(pm)}')
    lines.append('          <geom type="box" size="0.004 0.03 0.004" rgba="0.2 0.6 0.3 1"/>')
    lines += _skid_lines(spec, "head", 10)
    lines += _pad_lines(spec, "segII", 10)
    lines += _indent(s2_b, 10)
    lines.append('        </body>')
    lines.append('      </body>')
    lines.append('    </body>')
    return lines


def _compliant_elements(spec: CompliantModuleSpec, crank_equalities: list, r_in2) -> list:
    """The length tendons, the cranks' loop closures and the pads' deployment as
    equalities, the length actuator and the pads' touch sensors."""
    crawler = spec.ground
    lines = ['  <tendon>']
    lines.append('    <fixed name="total_length"><joint joint="segI_length" coef="1"/>'
                 '<joint joint="segII_length" coef="1"/></fixed>')
    lines.append(f'    <fixed name="inner2_length" range="{_f(r_in2)}" solreflimit="0.002 1">'
                 '<joint joint="segI_length" coef="1"/><joint joint="inner1_length" coef="-1"/></fixed>')
    if crawler:
        lines.append('    <fixed name="inner1_length"><joint joint="inner1_length" coef="1"/></fixed>')
        lines.append('    <fixed name="segII_length"><joint joint="segII_length" coef="1"/></fixed>')
        for key in ELEMENTS:
            lines.append(f'    <fixed name="pad_{key}"><joint joint="pad_{key}" coef="1"/></fixed>')
    lines.append('  </tendon>')
    lines.append('  <equality>')
    for eq in crank_equalities:
        lines.append('    ' + eq)
    if crawler:
        for key in ELEMENTS:
            src = {"inner1": "inner1_length", "inner2": "inner2_length",
                   "segII": "segII_length"}[key]
            lines.append(f'    <tendon tendon1="pad_{key}" tendon2="{src}" '
                         f'polycoef="0 {spec.anchor_slope[ELEMENTS.index(key)]!r} 0 0 0" '
                         'solref="0.004 1"/>')
    lines.append('  </equality>')
    if crawler or spec.actuated:
        lines.append('  <actuator>')
        lines.append(f'    <position name="total_length" tendon="total_length" '
                     f'kp="{spec.actuator_kp!r}" kv="{spec.actuator_damping!r}"/>')
        lines.append('  </actuator>')
    if crawler:
        lines.append('  <sensor>')
        for key in ELEMENTS:
            lines.append(f'    <touch name="pad_{key}" site="pad_{key}"/>')
        lines.append('  </sensor>')
    return lines


def build_compliant_module(spec: CompliantModuleSpec | None = None):
    """Compile the module; returns (model, xml)."""
    spec = spec or CompliantModuleSpec()
    xml = compliant_module_xml(spec)
    return compile_model(xml), xml
