"""A scene: the material, the effects wanted and the numerics of one simulation.

The MJCF builder compiles only what a scene names: no collision geometry without
``contact``, no gravity unless ``gravity`` is set, no sensors or actuators that are not
asked for, no damping computation when ``damping_ratio`` is 0, and a fixed node axis is
a missing slide joint rather than a constraint.

Parameters are SI. The defaults are Table 5.1 of the dissertation read literally in SI
(7 g nodes, EA = 100 N, k_b = 0.2525 N/rad for creases, 10 for facets, 1 for actuated
creases, zeta = 0.2). :func:`appendix_scene` reproduces the numerics of the appendix's
MATLAB code instead (see :mod:`origami_mj.units`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from origami_mj.validation import check_indices, check_real

INTEGRATORS = ("Euler", "RK4", "implicit", "implicitfast", "discrete")
#: MuJoCo's friction cones (``<option cone=...>``)
FRICTION_CONES = ("pyramidal", "elliptic")
EARTH_GRAVITY = (0.0, 0.0, -9.81)
#: Default divergence bounds (see :class:`Scene`): a bar stretched or shortened by a fifth,
#: or a crease turned more than pi rad from its rest angle (facets through each other).
DEFAULT_MAX_STRAIN = 0.2
DEFAULT_MAX_EXCURSION = math.pi


@dataclass
class ActuatedCreases:
    """A group of creases driven by one control channel (one MuJoCo actuator).

    The rest angle of each crease becomes phi0 + weight * tanh(u), u = data.ctrl of the
    group's actuator (Eqs. 5.12-5.13). ``weight`` is in rad, scalar or one per crease.
    """

    name: str
    hinges: np.ndarray
    weight: float | np.ndarray = 0.5

    def weights(self) -> np.ndarray:
        """The rest-angle weight W of each crease of the group, rad (one per hinge)."""
        return np.broadcast_to(np.asarray(self.weight, dtype=float), (len(self.hinges),)).copy()


def _numbers(name, val):
    try:
        return np.asarray(val, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name}={val!r} is invalid: must be a number or an array "
                        "of numbers") from None


def _positive(name, val):
    arr = _numbers(name, val)
    if arr.size == 0 or not np.all(np.isfinite(arr)) or np.any(arr <= 0):
        raise ValueError(f"{name}={val!r} is invalid: must be > 0 and finite")


def _nonneg(name, val):
    arr = _numbers(name, val)
    if not np.all(np.isfinite(arr)) or np.any(arr < 0):
        raise ValueError(f"{name}={val!r} is invalid: must be >= 0 and finite")


@dataclass
class Scene:
    """Material, effects and numerics of an origami simulation (SI units).

    Material:
        node_mass: kg per node (scalar or one per node).
        bar_ea: axial rigidity EA, N (scalar, or one per bar in pattern order).
        crease_k: fold-crease stiffness per unit length k_b, N/rad (scalar, or one per
            fold crease in pattern order).
        facet_k: facet-diagonal stiffness per unit length, N/rad.
        actuated_k: stiffness per unit length of actuated creases, N/rad.
        damping_ratio: zeta of Eq. 5.11; 0 switches damping off (not computed at all).
        damping_law: how a bar's dashpot c = 2 zeta sqrt(EA/l m) takes the node mass m:
            'mean' (the mean of its two nodes: equal and opposite forces, reciprocal,
            momentum-conserving) or 'node' (Appendix C.1's ``myode``: each node its own
            mass, so with unequal masses the pair is NOT equal and opposite and the
            damping is not reciprocal). Equal masses give identical forces.
        bar_law: 'current' (Eq. 5.3: stiffness EA/l) or 'rest' (Hookean EA/L0).
        hinge_law: 'rest' (K_b = k_b L0, conservative) or 'current' (K_b = k_b l, as the
            appendix code).
    Effects:
        gravity: None (off) or the acceleration vector, m/s^2.
        contact: a ground plane at z = ``ground_height`` and collision with it.
        contact_geometry: what touches the ground: 'flex' (the facets, a triangle mesh;
            exact but ~4x a step) or 'nodes' (a sphere of ``node_radius`` m per vertex,
            the point contact of the dissertation's robots, cheap).
        friction: sliding friction coefficient of the ground contact (0: frictionless,
            normal force only, MuJoCo condim 1).
        friction_cone: MuJoCo's friction cone, 'pyramidal' (its default: the Coulomb cone
            as a four-sided pyramid) or 'elliptic' (the cone itself; MuJoCo's Newton
            solver then converges in fewer iterations).
        anchors: node indices that can be pinned to the ground (None: no anchors). Each
            is a site-based ``connect`` equality between the node and a world site,
            compiled inactive; a controller switches it with ``data.eq_active`` and
            moves the world site (``model.site_pos``) to where the node grips.
        fixed_axes: {'x'|'y'|'z': node indices} whose coordinate is held (no joint).
        actuation: the actuated crease groups, one control channel each.
        sensors: hinge indices whose angles are MuJoCo sensor data (None: no sensor).
        sites: {name: node index} named MuJoCo sites at nodes (e.g. a manipulator's
            ``tip``), read from ``data.site_xpos``.
        draw_facets: add a physics-free flex that draws the facets as shaded surfaces (off by
            default: it costs ~17 % of a step; renderers build a drawing twin by themselves).
    Numerics:
        timestep: s. integrator: one of INTEGRATORS.
        max_strain: divergence bound on any bar's strain |l/L0 - 1|, checked by the plugin
            at every force evaluation (so at every step). Past its stable step an explicit
            integrator can blow a sheet up without ever producing a NaN (the Eq. 5.3 bar
            force saturates at EA), so finiteness alone is not enough.
        max_excursion: divergence bound on any crease's |phi - phi_rest| (rad, from its
            current rest angle), checked likewise. ``math.inf`` disables a bound.
    """

    node_mass: float | np.ndarray = 0.007
    bar_ea: float | np.ndarray = 100.0
    crease_k: float | np.ndarray = 0.2525
    facet_k: float = 10.0
    actuated_k: float = 1.0
    damping_ratio: float = 0.2
    damping_law: str = "mean"
    bar_law: str = "current"
    hinge_law: str = "rest"
    gravity: tuple | None = None
    contact: bool = False
    ground_height: float = 0.0
    friction: float = 1.0
    friction_cone: str = "pyramidal"
    contact_geometry: str = "flex"
    node_radius: float = 1e-3
    anchors: np.ndarray | None = None
    fixed_axes: dict = field(default_factory=dict)
    actuation: list = field(default_factory=list)
    sensors: np.ndarray | None = None
    sites: dict = field(default_factory=dict)
    draw_facets: bool = False
    timestep: float = 5e-4
    integrator: str = "RK4"
    max_strain: float = DEFAULT_MAX_STRAIN
    max_excursion: float = DEFAULT_MAX_EXCURSION

    def replace(self, **changes) -> "Scene":
        """A copy of this scene with the given fields changed."""
        return replace(self, **changes)

    def validate(self, pattern) -> None:
        """Raise ValueError naming any parameter outside its valid range."""
        self._check_material()
        self._check_options(pattern)
        self._check_fixed_axes(pattern)
        self._check_actuation(pattern)
        self._check_sensors_and_sites(pattern)

    def _check_material(self) -> None:
        """The material's and the numerics' numbers, and the divergence bounds."""
        _positive("node_mass", self.node_mass)
        # MuJoCo refuses a moving body whose mass is below mjMINVAL
        if np.min(np.asarray(self.node_mass, dtype=float)) <= 1e-15:
            raise ValueError(f"node_mass={self.node_mass!r} is invalid: must exceed 1e-15 kg "
                             "(MuJoCo's least body mass)")
        _positive("bar_ea", self.bar_ea)
        _nonneg("crease_k", self.crease_k)
        _nonneg("facet_k", self.facet_k)
        _nonneg("actuated_k", self.actuated_k)
        _nonneg("damping_ratio", self.damping_ratio)
        _positive("timestep", self.timestep)
        _nonneg("friction", self.friction)
        _positive("node_radius", self.node_radius)
        for name in ("max_strain", "max_excursion"):
            val = getattr(self, name)
            if not isinstance(val, (int, float, np.floating, np.integer)) or not val > 0:
                raise ValueError(f"{name}={val!r} is invalid: must be a number > 0 "
                                 "(math.inf disables the bound)")

    def _check_options(self, pattern) -> None:
        """Contact, flags, anchors, the arrays' shapes, the force laws, the integrator and
        gravity."""
        if self.contact_geometry not in ("flex", "nodes"):
            raise ValueError(f"contact_geometry={self.contact_geometry!r} is invalid: "
                             "must be 'flex' or 'nodes'")
        check_real("ground_height", self.ground_height, unit="m")
        for name in ("contact", "draw_facets"):
            if getattr(self, name) not in (True, False) or isinstance(getattr(self, name), str):
                raise TypeError(f"{name}={getattr(self, name)!r} is invalid: must be True or False")
        if self.anchors is not None:
            check_indices("anchors", self.anchors, pattern.n_nodes, "node", unique=True)
        mass = np.asarray(self.node_mass, dtype=float)
        if mass.ndim and mass.shape != (pattern.n_nodes,):
            raise ValueError(
                f"node_mass has shape {mass.shape}: must be a scalar or ({pattern.n_nodes},)")
        ea = np.asarray(self.bar_ea, dtype=float)
        if ea.ndim and ea.shape != (pattern.n_bars,):
            raise ValueError(
                f"bar_ea has shape {ea.shape}: must be a scalar or ({pattern.n_bars},) bars")
        ck = np.asarray(self.crease_k, dtype=float)
        nfold = len(pattern.fold_creases)
        if ck.ndim and ck.shape != (nfold,):
            raise ValueError(
                f"crease_k has shape {ck.shape}: must be a scalar or ({nfold},) fold creases")
        if self.damping_law not in ("mean", "node"):
            raise ValueError(f"damping_law={self.damping_law!r} is invalid: must be 'mean' "
                             "or 'node'")
        if self.bar_law not in ("current", "rest"):
            raise ValueError(f"bar_law={self.bar_law!r} is invalid: must be 'current' or 'rest'")
        if self.hinge_law not in ("current", "rest"):
            raise ValueError(
                f"hinge_law={self.hinge_law!r} is invalid: must be 'rest' or 'current'")
        if self.integrator not in INTEGRATORS:
            raise ValueError(
                f"integrator={self.integrator!r} is invalid: must be one of {INTEGRATORS}")
        if self.friction_cone not in FRICTION_CONES:
            raise ValueError(f"friction_cone={self.friction_cone!r} is invalid: must be one "
                             f"of {FRICTION_CONES}")
        if self.gravity is not None:
            g = np.asarray(self.gravity, dtype=float)
            if g.shape != (3,) or not np.all(np.isfinite(g)):
                raise ValueError(f"gravity={self.gravity!r} is invalid: must be None or 3 finite values")

    def _check_fixed_axes(self, pattern) -> None:
        """The boundary conditions: node indices per world axis."""
        if not isinstance(self.fixed_axes, dict):
            raise TypeError(f"fixed_axes={self.fixed_axes!r} is invalid: must be a dict "
                            "{'x'|'y'|'z': node indices}")
        for axis, nodes in self.fixed_axes.items():
            if axis not in ("x", "y", "z"):
                raise ValueError(f"fixed_axes key {axis!r} is invalid: must be 'x', 'y' or 'z'")
            check_indices(f"fixed_axes[{axis!r}]", nodes, pattern.n_nodes, "node")

    def _check_actuation(self, pattern) -> None:
        """The actuated crease groups: distinct names, disjoint creases, |weight| < pi."""
        if not isinstance(self.actuation, (list, tuple)):
            raise TypeError(f"actuation={self.actuation!r} is invalid: must be a list of "
                            "ActuatedCreases")
        seen: set[int] = set()
        names: set[str] = set()
        for group in self.actuation:
            if not isinstance(group, ActuatedCreases):
                raise TypeError(f"actuation has a {type(group).__name__}: must be a list of "
                                "ActuatedCreases")
            if group.name in names:
                raise ValueError(f"actuation group name {group.name!r} is used twice")
            names.add(group.name)
            idx = check_indices(f"actuation group {group.name!r} hinges", group.hinges,
                                pattern.n_hinges, "hinge", unique=True)
            if seen & set(idx.tolist()):
                raise ValueError(f"actuation group {group.name!r} shares creases with another group")
            seen |= set(idx.tolist())
            w = np.asarray(group.weight, dtype=float)
            if w.ndim and w.shape != (idx.size,):
                raise ValueError(f"actuation group {group.name!r} weight has shape {w.shape}: "
                                 f"must be a scalar or ({idx.size},), one per crease")
            w = group.weights()
            if not np.all(np.isfinite(w)) or np.any(np.abs(w) >= math.pi):
                raise ValueError(
                    f"actuation group {group.name!r} weight={group.weight!r} is invalid: "
                    "|weight| must be < pi rad")

    def _check_sensors_and_sites(self, pattern) -> None:
        """The sensor creases and the named sites' nodes."""
        if self.sensors is not None:
            check_indices("sensors", self.sensors, pattern.n_hinges, "hinge")
        if not isinstance(self.sites, dict):
            raise TypeError(f"sites={self.sites!r} is invalid: must be a dict {{name: node}}")
        for name, node in self.sites.items():
            if not (isinstance(name, str) and name.isidentifier()):
                raise ValueError(f"site name {name!r} is invalid: must be an identifier")
            check_indices(f"sites[{name!r}]", [node], pattern.n_nodes, "node")
