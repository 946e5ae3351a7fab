"""The reduced (plate-and-tendon) Kresling driving module and crawler, as MJCF.

Model (Section 3.2.1's truss model, in MuJoCo): the end polygons of each generalized
Kresling segment are rigid ring bodies on the pipe axis (world x) that can only slide
along and twist about it. Creases are spatial tendons between polygon vertices: valley
creases (bottom i -> top i+1) are inextensible, which one tendon equality per segment
enforces; mountain creases (bottom i -> top i) are linear springs of rest length B_g and
stiffness K / (N B_g^2), so a segment stores U = K/2 eps^2, eps = b / B_g - 1 (Eqs.
3.10-3.11), and its stable states and energy barrier are Eqs. 3.6-3.9's. The rings'
symmetry makes all N creases of a kind one length, so one valley equality and one
mountain spring of N times the stiffness carry the whole segment exactly; the other
creases are compiled only for drawing (``KreslingModuleSpec.drawing``).

Module alone (no pipe): ring k+1 is a child of ring k with the segment's length slide
``seg{k}_length`` and relative twist ``seg{k}_twist``.

The crawler adds a horizontal pipe of inner radius ``pipe_radius``, gravity, foldable
anchors and one actuator. An anchor is a set of pads on radial slides, deployed by that
segment's contraction (a spring, or a rigid joint equality): the pads reach the pipe at
the segment's cut-off length and press outward below it (Section 3.4.1), so contact and
friction with the pipe decide where the robot is anchored. The tail anchor belongs to
Segment I, the head anchor to Segment II. The actuator is a position actuator on the
total length (a fixed tendon summing the segment slides); it is the only input. The
rings carry no collision geometry (their joints keep them on the axis, a frictionless
centring of the body in the pipe). How the anchors are mounted is ``anchor_mount``:
swivel carriers that only slide (each ring twisting on its own hinge inside them) with
an exact tangent-plane contact per pad, or the pads on the twisting end rings against a
36-panel pipe.

All lengths m, masses kg, stiffness K in J (energy scale of Eq. 3.10).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from origami_mj.patterns.kresling import TABLE_3_1_SEGMENTS, kresling_geometry
from origami_mj.patterns.pattern import require

from origami_mj.mjcf.builder import compile_model


@dataclass
class KreslingModuleSpec:
    """Parameters of a reduced Kresling module / crawler (SI units).

    segments: per-segment design dicts (n_sides, side_length, lambda_ratio,
        contracted_length), default Table 3.1.
    states: initial stable state of each segment (0 contracted, 1 extended).
    stiffness: K of Eq. 3.10, J, per segment (scalar or one per segment).
    ring_mass: kg per ring (3 rings for 2 segments; Table 3.3: 70 g robot).
    length_floor: fraction of L_(0) below which a segment cannot contract (facet
        contact; the truss model alone lets Segment II collapse to zero).
    joint_damping: N s/m on the segment slides (and N m s/rad on twists) for snaps to
        settle.
    pipe_radius: inner radius of the pipe, m (47.5 mm); None: no pipe, no anchors.
    cutoff_lengths: (Segment I, Segment II) lengths at which the tail / head anchors
        touch the pipe, m (Section 3.4.1: the lengths at points c and d).
    anchor_slope: radial pad travel per unit of segment contraction.
    n_pads: pads per anchor (evenly around the ring). pad_radius, pad_mass: m, kg.
    friction: pad-pipe sliding friction coefficient (foam on the pipe wall); 0 frictionless.
    actuator_kp: N/m of the total-length position actuator; actuator_damping N s/m.
    anchor_mount: "swivel" (default): each anchor's pads sit on a carrier that slides
        along the pipe without twisting, the ring twisting freely inside it; every pad
        meets only the pipe wall's tangent plane at its own angle, which for a pad that
        moves radially at a fixed angle is the cylinder's contact exactly. "facet": the
        pads ride on the twisting end rings, as the prototype's facet-mounted anchors do,
        and collide with a 36-panel pipe (friction then also resists the rings' twist;
        about 2x the cost a step).
    anchor_stiffness: N/m of each pad's deployment spring (pad travel against the
        segment's contraction times ``anchor_slope``, critically damped against the
        pad's mass); None: rigid deployment, a joint equality per pad.
    drawing: also compile what carries no physics, for pictures: the other N - 1 mountain
        and valley creases of each segment (zero-stiffness tendons) and the pipe panels
        of a swivel-mounted crawler. Same degrees of freedom, same dynamics.
    gravity: m/s^2 vector or None.
    timestep: s. integrator: MuJoCo's name for it.
    """

    segments: tuple = TABLE_3_1_SEGMENTS
    states: tuple = (0, 1)
    chirality: tuple = (1, -1)
    stiffness: float | tuple = 10.0
    ring_mass: float = 0.02
    length_floor: float = 0.8
    joint_damping: float = 0.5
    pipe_radius: float | None = 0.0475
    pipe_length: float = 1.0
    cutoff_lengths: tuple = (0.0393, 0.0176)
    anchor_slope: float = 0.05
    n_pads: int = 4
    pad_radius: float = 0.003
    pad_mass: float = 0.002
    friction: float = 1.0
    anchor_mount: str = "swivel"
    anchor_stiffness: float | None = 1000.0
    drawing: bool = False
    actuator_kp: float = 3000.0
    actuator_damping: float = 30.0
    gravity: tuple | None = (0.0, 0.0, -9.81)
    timestep: float = 5e-4  # implicitfast; see KRESLING_CRAWLER_PRESETS for what it costs
    integrator: str = "implicitfast"
    geometry: list = field(default_factory=list, repr=False)

    def __post_init__(self):
        require(len(self.segments) >= 1, "segments", self.segments, "at least one segment")
        self.geometry = [kresling_geometry(**s) for s in self.segments]
        n = len(self.segments)
        for name in ("states", "chirality"):
            val = getattr(self, name)
            require(len(val) == n, name, val, f"one entry per segment ({n})")
        for k, g in enumerate(self.geometry):
            require(g["bistable"], f"segments[{k}]", self.segments[k],
                    "a bistable design (lambda > 0.5)")
        for name in ("ring_mass", "pad_radius", "pad_mass", "timestep",
                     "actuator_kp", "pipe_length"):
            v = getattr(self, name)
            require(v > 0 and math.isfinite(v), name, v, "> 0 and finite")
        require(self.friction >= 0 and math.isfinite(self.friction), "friction",
                self.friction, ">= 0 and finite (0: frictionless pads)")
        k = np.broadcast_to(np.asarray(self.stiffness, dtype=float), (n,))
        require(bool(np.all(k > 0)), "stiffness", self.stiffness, "> 0 J")
        require(0 < self.length_floor <= 1, "length_floor", self.length_floor, "in (0, 1]")
        require(self.integrator in INTEGRATORS, "integrator", self.integrator,
                f"one of {INTEGRATORS}")
        require(self.anchor_mount in ANCHOR_MOUNTS, "anchor_mount", self.anchor_mount,
                f"one of {ANCHOR_MOUNTS}")
        if self.anchor_stiffness is not None:
            v = self.anchor_stiffness
            require(v > 0 and math.isfinite(v), "anchor_stiffness", v,
                    "> 0 and finite N/m, or None for a rigid (equality) deployment")
        if self.pipe_radius is not None:
            r = max(g["radius"] for g in self.geometry)
            require(self.pipe_radius > r, "pipe_radius", self.pipe_radius,
                    f"larger than the polygons' circumradius {r:.4g} m")
            require(len(self.cutoff_lengths) == 2 and n == 2, "cutoff_lengths",
                    self.cutoff_lengths, "one per segment of a two-segment module")

    @property
    def n_segments(self) -> int:
        """Number of Kresling segments in the module."""
        return len(self.segments)

    def lengths(self, states=None) -> list[float]:
        """Each segment's height (m) in the stable state ``states`` gives it (0 or 1 per
        segment: the geometry's ``height0`` or ``height1``; default the spec's ``states``)."""
        states = self.states if states is None else states
        return [g["height1"] if s else g["height0"] for g, s in zip(self.geometry, states)]

    def twists(self, states=None) -> list[float]:
        """Each segment's twist (rad, signed by its chirality) in its stable state (``states``
        as in :meth:`lengths`)."""
        states = self.states if states is None else states
        return [c * (g["twist1"] if s else g["twist0"])
                for g, s, c in zip(self.geometry, states, self.chirality)]

    def mountain_stiffness(self, k: int) -> float:
        """Spring stiffness of each mountain crease of segment ``k``, N/m: the segment's
        stiffness (J) over its number of sides and the squared mountain crease length."""
        g = self.geometry[k]
        K = float(np.broadcast_to(np.asarray(self.stiffness, dtype=float),
                                  (self.n_segments,))[k])
        return K / (self.segments[k]["n_sides"] * g["mountain_length"] ** 2)


ANCHOR_MOUNTS = ("swivel", "facet")
INTEGRATORS = ("implicitfast", "Euler", "RK4", "implicit")


def _f(x) -> str:
    return " ".join(repr(float(v)) for v in np.ravel(x))


def _quat_x(angle: float) -> str:
    return _f([math.cos(angle / 2), math.sin(angle / 2), 0.0, 0.0])


def kresling_module_xml(spec: KreslingModuleSpec) -> str:
    """MJCF of the module (with pipe, anchors and actuator when ``pipe_radius`` is set)."""
    crawler = spec.pipe_radius is not None
    g_vec = spec.gravity if spec.gravity is not None else (0.0, 0.0, 0.0)
    lines = [
        '<mujoco model="kresling_module">',
        '  <compiler angle="radian" autolimits="true"/>',
        # elliptic: the pads' friction is a true Coulomb cone (3 rows a contact, not 4)
        f'  <option timestep="{spec.timestep!r}" integrator="{spec.integrator}" cone="elliptic" '
        f'gravity="{_f(g_vec)}">',
        # island="disable": the crawler is one constraint island, discovering it costs ~8 %
        f'    <flag island="disable" contact="{"enable" if crawler else "disable"}" '
        f'gravity="{"enable" if spec.gravity is not None else "disable"}"/>',
        '  </option>',
        '  <visual><global offwidth="1280" offheight="960"/><quality shadowsize="0" offsamples="0"/></visual>',
        '  <default>',
        f'    <joint damping="{spec.joint_damping!r}" armature="1e-5"/>',
        '    <site size="0.001" rgba="0.2 0.2 0.2 1"/>',
        '    <tendon width="0.0008"/>',
        '  </default>',
        '  <worldbody>',
        '    <light pos="0 0 0.6" dir="0 0 -1" directional="true"/>',
    ]
    if crawler:
        lines += _pipe(spec)
    swivel = crawler and spec.anchor_mount == "swivel"
    lines += _swivel_chain(spec) if swivel else _twisting_chain(spec, crawler)
    lines.append('  </worldbody>')
    lines += _tendon_lines(spec, crawler, swivel)
    lines += _constraint_lines(spec, crawler, swivel)
    lines.append('</mujoco>')
    return "\n".join(lines) + "\n"


def _tendon_lines(spec: KreslingModuleSpec, crawler: bool, swivel: bool) -> list:
    """The crease tendons (mountain springs, valley lengths), the total length and twist
    tendons, and the anchors' compliant deployment springs."""
    n_seg = spec.n_segments
    lines = []
    lines.append('  <tendon>')
    for seg in range(n_seg):
        nside = spec.segments[seg]["n_sides"]
        km = spec.mountain_stiffness(seg)
        Bg = spec.geometry[seg]["mountain_length"]
        c = spec.chirality[seg]
        for i in range(nside if spec.drawing else 1):
            # the rings only slide along and twist about the axis, so by symmetry all N
            # mountain creases have one length: one spring of N * k_m carries their force
            # exactly; the others (drawing only) have no stiffness
            stiff = f'stiffness="{nside * km!r}" springlength="{Bg!r}" ' if i == 0 else ""
            lines.append(f'    <spatial name="mountain{seg}_{i}" {stiff}rgba="0.8 0.1 0.1 1">')
            lines.append(f'      <site site="v{seg}_{i}"/><site site="v{seg + 1}_{i}"/></spatial>')
        for i in range(nside if spec.drawing else 1):
            # chirality +1: bottom i -> top i+1; -1: bottom i+1 -> top i
            b, t = (i, (i + 1) % nside) if c > 0 else ((i + 1) % nside, i)
            lines.append(f'    <spatial name="valley{seg}_{i}" rgba="0.1 0.2 0.8 1">')
            lines.append(f'      <site site="v{seg}_{b}"/><site site="v{seg + 1}_{t}"/></spatial>')
    if crawler:
        lines.append('    <fixed name="total_length">')
        for seg in range(n_seg):
            lines.append(f'      <joint joint="seg{seg}_length" coef="1"/>')
        lines.append('    </fixed>')
        if swivel:
            for seg in range(n_seg):
                # the segment's relative twist, for its (internal) twist damping
                lines.append(f'    <fixed name="twist{seg}" damping="{_twist_damping(spec, seg + 1)!r}">')
                lines.append(f'      <joint joint="ring{seg + 1}_twist" coef="1"/>'
                             f'<joint joint="ring{seg}_twist" coef="-1"/>')
                lines.append('    </fixed>')
        if spec.anchor_stiffness is not None:
            # compliant deployment: pad travel + slope * (l - l_init) is a spring of
            # anchor_stiffness N/m at rest 0, so a deployed pad presses on the wall with
            # anchor_stiffness * slope * (cut-off - l) and the reaction loads the segment
            for k, seg in _anchored(spec):
                for j in range(spec.n_pads):
                    # critically damped against the pad's mass, so that the spring is
                    # no stability limit of the step (damping is implicit in implicitfast)
                    damping = 2.0 * math.sqrt(spec.anchor_stiffness * spec.pad_mass)
                    lines.append(f'    <fixed name="deploy{k}_{j}" stiffness="{spec.anchor_stiffness!r}" '
                                 f'damping="{damping!r}" springlength="0">')
                    lines.append(f'      <joint joint="pad{k}_{j}" coef="1"/>'
                                 f'<joint joint="seg{seg}_length" coef="{spec.anchor_slope!r}"/>')
                    lines.append('    </fixed>')
    lines.append('  </tendon>')
    return lines


def _constraint_lines(spec: KreslingModuleSpec, crawler: bool, swivel: bool) -> list:
    """The valley creases' inextensibility and the pads' deployment as equalities, the
    pads' contact pairs, the length actuator and the sensors."""
    n_seg = spec.n_segments
    lines = []
    lines.append('  <equality>')
    for seg in range(n_seg):
        lines.append(f'    <tendon tendon1="valley{seg}_0" solref="0.002 1"/>')
    if crawler and spec.anchor_stiffness is None:
        for k, seg in _anchored(spec):
            for j in range(spec.n_pads):
                # pad travel = slope * (l_init - l): outward as the segment contracts
                lines.append(f'    <joint joint1="pad{k}_{j}" joint2="seg{seg}_length" '
                             f'polycoef="0 {-spec.anchor_slope!r} 0 0 0" solref="0.004 1"/>')
    lines.append('  </equality>')
    if swivel:
        # each pad meets only the pipe wall's tangent plane at its own angle: for a pad that
        # moves radially at a fixed angle this is the cylinder's contact exactly
        lines.append('  <contact>')
        for k, _ in _anchored(spec):
            for j in range(spec.n_pads):
                lines.append(f'    <pair geom1="pad{k}_{j}" geom2="wall{j}" condim="{_condim(spec)}" '
                             f'friction="{spec.friction!r} {spec.friction!r} 0.005 0.0001 0.0001"/>')
        lines.append('  </contact>')
    if crawler:
        lines.append('  <actuator>')
        lines.append(f'    <position name="total_length" tendon="total_length" kp="{spec.actuator_kp!r}" '
                     f'kv="{spec.actuator_damping!r}" ctrlrange="-0.05 0.08"/>')
        lines.append('  </actuator>')
        lines.append('  <sensor>')
        for seg in range(n_seg):
            lines.append(f'    <jointpos name="seg{seg}_length" joint="seg{seg}_length"/>')
        lines.append('    <jointpos name="tail_x" joint="ring0_x"/>')
        for k in (0, n_seg):
            for j in range(spec.n_pads):
                lines.append(f'    <touch name="pad{k}_{j}" site="pad{k}_{j}"/>')
        lines.append('  </sensor>')
    return lines


def _seg_slide(spec: KreslingModuleSpec, seg: int, indent: str) -> str:
    """Segment ``seg``'s length joint (offset from its initial length) with its stops."""
    g, L = spec.geometry[seg], spec.lengths()
    lo = spec.length_floor * g["height0"] - L[seg]
    hi = 0.999 * math.sqrt(g["height0"] ** 2 + 2 * g["radius"] ** 2 * (
        1 - math.cos(g["twist0"] + 2 * g["phi"]))) - L[seg]
    # the floor is facet contact: a stiff limit, not MuJoCo's default soft one
    return (f'{indent}<joint name="seg{seg}_length" type="slide" axis="1 0 0" '
            f'range="{lo!r} {hi!r}" solreflimit="0.001 1"/>')


def _ring_contents(spec: KreslingModuleSpec, k: int, indent: str) -> list[str]:
    """Ring k's inertia, drawing disc and crease-end sites (vertex i at angle 2 pi i / N)."""
    r = spec.geometry[max(0, k - 1)]["radius"]
    nside = spec.segments[max(0, k - 1)]["n_sides"]
    ring_i = spec.ring_mass * r * r
    out = [f'{indent}<inertial pos="0 0 0" mass="{spec.ring_mass!r}" '
           f'diaginertia="{ring_i!r} {ring_i / 2!r} {ring_i / 2!r}"/>',
           f'{indent}<geom type="cylinder" size="{r!r} 0.0008" euler="0 1.5707963 0" '
           'contype="0" conaffinity="0" rgba="0.85 0.55 0.2 0.6" mass="0"/>']
    for i in range(nside):
        a = 2 * math.pi * i / nside
        out.append(f'{indent}<site name="v{k}_{i}" pos="0 {r * math.cos(a)!r} {r * math.sin(a)!r}"/>')
    return out


def _twist_damping(spec: KreslingModuleSpec, k: int) -> float:
    # rotational damping of the same time scale as the slides': b R^2
    return spec.joint_damping * spec.geometry[max(0, k - 1)]["radius"] ** 2


def _twisting_chain(spec: KreslingModuleSpec, crawler: bool) -> list[str]:
    """Ring k+1 is a child of ring k with the segment's length slide and relative twist
    (``seg{k}_length``, ``seg{k}_twist``); facet-mounted anchors ride on the end rings."""
    n_seg, L, tw = spec.n_segments, spec.lengths(), spec.twists()
    lines, closers, indent = [], [], "    "
    for k in range(n_seg + 1):
        if k == 0:
            lines.append(f'{indent}<body name="ring0" pos="0 0 0">')
            lines.append(f'{indent}  <joint name="ring0_x" type="slide" axis="1 0 0"/>')
            lines.append(f'{indent}  <joint name="ring0_twist" type="hinge" axis="1 0 0" '
                         f'damping="{_twist_damping(spec, 0)!r}"/>')
        else:
            seg = k - 1
            lines.append(f'{indent}<body name="ring{k}" pos="{L[seg]!r} 0 0" quat="{_quat_x(tw[seg])}">')
            lines.append(_seg_slide(spec, seg, indent + "  "))
            lines.append(f'{indent}  <joint name="seg{seg}_twist" type="hinge" axis="1 0 0" '
                         f'damping="{_twist_damping(spec, k)!r}"/>')
        lines += _ring_contents(spec, k, indent + "  ")
        if crawler and (k == 0 or k == n_seg):
            lines += _anchor(spec, k, indent + "  ")
        closers.append(f"{indent}</body>")
        indent += "  "
    return lines + list(reversed(closers))


def _swivel_chain(spec: KreslingModuleSpec) -> list[str]:
    """Carriers ``anchor{k}`` that only slide along the pipe (``ring0_x``, then each
    segment's ``seg{k}_length``), each holding ring k on its own absolute twist hinge
    ``ring{k}_twist``; the anchors' pads sit on the end carriers, so they keep their angle
    about the pipe axis (the anchors are on swivels: friction holds them axially and the
    rings twist freely inside them). Same degrees of freedom as the twisting chain."""
    n_seg, L, tw = spec.n_segments, spec.lengths(), spec.twists()
    lines, closers, indent = [], [], "    "
    angle = 0.0
    for k in range(n_seg + 1):
        if k == 0:
            lines.append(f'{indent}<body name="anchor0" pos="0 0 0">')
            lines.append(f'{indent}  <joint name="ring0_x" type="slide" axis="1 0 0"/>')
        else:
            lines.append(f'{indent}<body name="anchor{k}" pos="{L[k - 1]!r} 0 0">')
            lines.append(_seg_slide(spec, k - 1, indent + "  "))
            angle += tw[k - 1]
        lines += _carrier_inertial(spec, indent + "  ")
        lines.append(f'{indent}  <body name="ring{k}" quat="{_quat_x(angle)}">')
        # ring 0's twist is damped against the world, the others relative to the ring
        # below (fixed tendons "twist{k}"), as in the twisting chain
        damp = _twist_damping(spec, 0) if k == 0 else 0.0
        lines.append(f'{indent}    <joint name="ring{k}_twist" type="hinge" axis="1 0 0" damping="{damp!r}"/>')
        lines += _ring_contents(spec, k, indent + "    ")
        lines.append(f'{indent}  </body>')
        if k == 0 or k == n_seg:
            lines += _anchor(spec, k, indent + "  ")
        closers.append(f"{indent}</body>")
        indent += "  "
    return lines + list(reversed(closers))


def _condim(spec: KreslingModuleSpec) -> int:
    return 3 if spec.friction > 0 else 1  # 1: normal force only (frictionless)


def _carrier_inertial(spec: KreslingModuleSpec, indent: str) -> list[str]:
    """A swivel carrier's hub: one pad's mass (MuJoCo needs a moving body to have some)."""
    i = spec.pad_mass * spec.pipe_radius ** 2
    return [f'{indent}<inertial pos="0 0 0" mass="{spec.pad_mass!r}" '
            f'diaginertia="{i!r} {i / 2!r} {i / 2!r}"/>']


def _anchored(spec: KreslingModuleSpec):
    """(ring, segment) of the tail and head anchors."""
    n = spec.n_segments
    return ((0, 0), (n, n - 1))


def _pipe(spec: KreslingModuleSpec, n_panels: int = 36) -> list[str]:
    """The pipe wall: 36 box panels (collision geometry for facet-mounted pads, drawing
    only for swivel-mounted ones, which meet one tangent plane per pad angle)."""
    out = []
    t = 0.004
    rp = spec.pipe_radius
    half_w = rp * math.tan(math.pi / n_panels) * 1.05
    x_mid = spec.pipe_length / 2 - 0.1
    collide = 'contype="2" conaffinity="1"' if spec.anchor_mount == "facet" else \
        'contype="0" conaffinity="0"'
    for p in range(n_panels if spec.anchor_mount == "facet" or spec.drawing else 0):
        psi = 2 * math.pi * p / n_panels
        rc = rp + t / 2
        out.append(f'    <geom name="pipe{p}" type="box" size="{spec.pipe_length / 2!r} {half_w!r} {t / 2!r}" '
                   f'pos="{x_mid!r} {rc * math.cos(psi)!r} {rc * math.sin(psi)!r}" '
                   f'quat="{_quat_x(psi - math.pi / 2)}" friction="{spec.friction!r} 0.005 0.0001" '
                   f'rgba="0.7 0.75 0.8 0.25" {collide}/>')
    if spec.anchor_mount == "swivel":
        for j in range(spec.n_pads):
            a = 2 * math.pi * (j + 0.5) / spec.n_pads
            ca, sa = math.cos(a), math.sin(a)
            # a plane's normal is its z axis: pointing from the wall to the pipe axis
            out.append(f'    <geom name="wall{j}" type="plane" size="{spec.pipe_length / 2!r} 0.005 0.001" '
                       f'pos="{x_mid!r} {rp * ca!r} {rp * sa!r}" zaxis="0 {-ca!r} {-sa!r}" '
                       'contype="0" conaffinity="0" group="3" rgba="0 0 0 0"/>')
    return out


def _anchor(spec: KreslingModuleSpec, ring: int, indent: str) -> list[str]:
    """Pads on radial slides; their rest radius puts them at the pipe at the cut-off."""
    seg = 0 if ring == 0 else spec.n_segments - 1
    l_init = spec.lengths()[seg]
    l_cut = spec.cutoff_lengths[seg]
    # outer pad radius at segment length l: pipe_radius + slope * (l_cut - l)
    r0 = spec.pipe_radius + spec.anchor_slope * (l_cut - l_init) - spec.pad_radius
    out = []
    for j in range(spec.n_pads):
        a = 2 * math.pi * (j + 0.5) / spec.n_pads
        ca, sa = math.cos(a), math.sin(a)
        # gravcomp: the pad hangs on the folding facets, not on its slide joint
        out.append(f'{indent}<body name="pad{ring}_{j}_body" pos="0 {r0 * ca!r} {r0 * sa!r}" '
                   'gravcomp="1">')
        out.append(f'{indent}  <joint name="pad{ring}_{j}" type="slide" axis="0 {ca!r} {sa!r}" damping="0.05"/>')
        collide = 'contype="1" conaffinity="2"' if spec.anchor_mount == "facet" else \
            'contype="0" conaffinity="0"'  # swivel: explicit pairs with the wall planes
        out.append(f'{indent}  <geom name="pad{ring}_{j}" type="sphere" size="{spec.pad_radius!r}" '
                   f'mass="{spec.pad_mass!r}" friction="{spec.friction!r} 0.005 0.0001" '
                   f'{collide} condim="{_condim(spec)}" rgba="0.2 0.7 0.3 1"/>')
        out.append(f'{indent}  <site name="pad{ring}_{j}" type="sphere" size="{1.3 * spec.pad_radius!r}" '
                   'rgba="0 0 0 0"/>')
        out.append(f'{indent}</body>')
    return out


def build_kresling_module(spec: KreslingModuleSpec | None = None):
    """Compile the module; returns (model, xml)."""
    spec = spec or KreslingModuleSpec()
    xml = kresling_module_xml(spec)
    return compile_model(xml), xml
