"""MJCF generation: a crease pattern plus a scene become a MuJoCo model.

Structure of the generated model (the lab log, ``docs/lab-log.md``, has the measurements
behind each choice):

* one body per vertex, children of the world, bodies 1..n in node order, each with up
  to three world-aligned slide joints (nv = 3 per free node; a fixed axis is a missing
  joint). The body frame is the node's reference position, so qpos is the displacement.
* bars, fold and facet hinges and damping are all computed by the native engine plugin
  ``origami.lattice`` at the passive-force stage. Bars live in the plugin rather than as
  spatial tendons: measured at 0.6x the tendon cost with identical accuracy.
* facets are drawn by a physics-free 2D flex laid over the vertex bodies (no stiffness,
  no collision unless the scene asks for contact, when the same flex collides with the
  ground plane).
* each actuated crease group is one zero-gain ``general`` actuator: its ``data.ctrl``
  entry is the group's input u, read by the plugin; the actuator itself applies no force.
* sensor creases are one plugin sensor whose data are their unwrapped angles (rad).
* option flags switch off every pipeline stage the scene does not use.
"""

from __future__ import annotations

from dataclasses import dataclass
from xml.sax.saxutils import quoteattr

import mujoco
import numpy as np

from origami_mj.mechanics.lattice import LatticeModel
from origami_mj.patterns.pattern import FACET, FOLD, CreasePattern

from .plugin import PLUGIN_NAME, load_plugin
from .scene import Scene

AXES = "xyz"


@dataclass
class LatticeParameters:
    """Per-element arrays of one model, shared by the MJCF writer and numpy mechanics."""

    masses: np.ndarray        # (n,) kg
    bar_rest: np.ndarray      # (nb,) m
    bar_ea: np.ndarray        # (nb,) N
    hinge_k: np.ndarray       # (nh,) N/rad per unit length
    hinge_l0: np.ndarray      # (nh,) m
    hinge_rest: np.ndarray    # (nh,) rad
    hinge_channel: np.ndarray  # (nh,) actuator index or -1
    hinge_weight: np.ndarray  # (nh,) rad
    free: np.ndarray          # (n, 3) bool, False where an axis is fixed

    def lattice_model(self, pattern: CreasePattern, scene: Scene) -> LatticeModel:
        """The numpy reference model (:class:`~origami_mj.mechanics.lattice.LatticeModel`) with
        these parameters and the scene's damping, gravity and force laws."""
        return LatticeModel(
            pattern.bars, self.bar_rest, self.bar_ea, pattern.hinges, self.hinge_k,
            self.hinge_rest, self.hinge_l0, self.masses, scene.damping_ratio,
            scene.gravity if scene.gravity is not None else (0.0, 0.0, 0.0),
            scene.bar_law, scene.hinge_law, scene.damping_law)


def lattice_parameters(pattern: CreasePattern, scene: Scene) -> LatticeParameters:
    """Resolve the scene's material onto the pattern's bars and hinges."""
    scene.validate(pattern)
    n, nh = pattern.n_nodes, pattern.n_hinges
    masses = np.broadcast_to(np.asarray(scene.node_mass, dtype=float), (n,)).copy()
    bar_rest = pattern.bar_lengths()
    hinge_k = np.where(pattern.hinge_kind == FACET, scene.facet_k, 0.0).astype(float)
    hinge_k[pattern.hinge_kind == FOLD] = scene.crease_k
    channel = -np.ones(nh, dtype=int)
    weight = np.zeros(nh)
    for ch, group in enumerate(scene.actuation):
        idx = np.asarray(group.hinges, dtype=int)
        channel[idx] = ch
        weight[idx] = group.weights()
        hinge_k[idx] = scene.actuated_k
    free = np.ones((n, 3), dtype=bool)
    for axis, nodes in scene.fixed_axes.items():
        free[np.asarray(nodes, dtype=int), AXES.index(axis)] = False
    return LatticeParameters(
        masses=masses,
        bar_rest=bar_rest,
        bar_ea=np.broadcast_to(np.asarray(scene.bar_ea, dtype=float), (pattern.n_bars,)).copy(),
        hinge_k=hinge_k,
        hinge_l0=bar_rest[pattern.hinge_bar],
        hinge_rest=pattern.fold_angles(),
        hinge_channel=channel,
        hinge_weight=weight,
        free=free,
    )


def _numbers(values) -> str:
    return " ".join(repr(float(v)) if not float(v).is_integer() else str(int(v))
                    for v in np.ravel(values))


def _bound(value: float) -> str:
    # MJCF has no infinity literal; 1e300 is beyond any strain or angle
    return repr(min(float(value), 1e300))


def mjcf_xml(pattern: CreasePattern, scene: Scene, params: LatticeParameters | None = None,
             draw_facets: bool | None = None, hinge_forces: bool = True) -> str:
    """The MJCF text of ``pattern`` under ``scene`` (``draw_facets`` overrides the scene's).

    ``hinge_forces=False`` keeps the hinges as sensors but applies no hinge force: the
    ablation the benchmarks use to measure what the hinges cost.
    """
    p = params or lattice_parameters(pattern, scene)
    draw = scene.draw_facets if draw_facets is None else draw_facets
    anchors = [] if scene.anchors is None else [int(a) for a in np.ravel(scene.anchors)]
    flags = _option_flags(scene, anchors)
    lines = _header_lines(pattern, scene, flags)
    lines += _plugin_lines(pattern, scene, p, flags["sensor"], hinge_forces)
    lines += _worldbody_lines(pattern, scene, p, anchors)
    lines += _element_lines(pattern, scene, p, anchors, draw, flags["sensor"])
    lines.append('</mujoco>')
    return "\n".join(lines) + "\n"


def _option_flags(scene: Scene, anchors: list) -> dict:
    """MuJoCo's option flags: only what the scene names is enabled."""
    return {
        "contact": scene.contact,
        "constraint": scene.contact or bool(anchors),
        "gravity": scene.gravity is not None,
        "sensor": scene.sensors is not None and len(scene.sensors) > 0,
        "equality": bool(anchors),
        "frictionloss": False,
        "limit": False,
        "actuation": False,  # actuators are control channels with zero gain
        "damper": False,  # no joint or tendon dampers exist; lattice damping is the plugin's
        "autoreset": False,  # divergence must surface, not silently reset the state
        "island": False,
    }


def _header_lines(pattern: CreasePattern, scene: Scene, flags: dict) -> list:
    """The model's compiler, option, statistic and visual elements."""
    flag_attr = " ".join(f'{k}="{"enable" if v else "disable"}"' for k, v in flags.items())
    gravity = scene.gravity if scene.gravity is not None else (0.0, 0.0, 0.0)
    ext = float(np.ptp(pattern.nodes, axis=0).max())
    return [
        f'<mujoco model={quoteattr(pattern.name)}>',
        '  <compiler angle="radian" autolimits="true"/>',
        f'  <option timestep="{float(scene.timestep)!r}" integrator="{scene.integrator}" '
        # MuJoCo's default cone is pyramidal: written only when it is not
        + ('' if scene.friction_cone == "pyramidal" else f'cone="{scene.friction_cone}" ')
        + f'gravity="{_numbers(gravity)}">',
        f'    <flag {flag_attr}/>',
        '  </option>',
        f'  <statistic extent="{ext!r}" center="{_numbers(pattern.nodes.mean(axis=0))}"/>',
        '  <visual><global offwidth="1280" offheight="960"/>'
        '<quality shadowsize="0" offsamples="0"/></visual>',
    ]


def _plugin_lines(pattern: CreasePattern, scene: Scene, p: LatticeParameters,
                  sensors: bool, hinge_forces: bool) -> list:
    """The ``origami.lattice`` plugin instance with the bars and hinges as its config, and
    its divergence bounds as numerics."""
    lines = ['  <extension>', f'    <plugin plugin="{PLUGIN_NAME}">',
             '      <instance name="lattice">']
    hinge_rows = np.column_stack([
        pattern.hinges, p.hinge_k, p.hinge_l0, p.hinge_rest, p.hinge_channel, p.hinge_weight])
    bar_rows = np.column_stack([pattern.bars, p.bar_rest, p.bar_ea])
    config = {
        "nnode": str(pattern.n_nodes),
        "node_body0": "1",
        "bars": _numbers(bar_rows),
        "hinges": _numbers(hinge_rows),
        "zeta": repr(float(scene.damping_ratio)),
        "bar_law": scene.bar_law,
        "hinge_law": scene.hinge_law,
        "sensors": _numbers(scene.sensors) if sensors else "",
        "hinge_forces": "on" if hinge_forces else "off",
        # with equal masses both laws give the same forces; 'mean' costs one sqrt less
        "damping_law": ("node" if scene.damping_law == "node" and np.ptp(p.masses) > 0
                        else "mean"),
    }
    for key, val in config.items():
        lines.append(f'        <config key="{key}" value="{val}"/>')
    lines += ['      </instance>', '    </plugin>', '  </extension>']
    # the plugin's divergence bounds; numerics (not plugin config) so that they can be
    # changed on a compiled model (model.numeric_data) without recompiling
    lines += ['  <custom>']
    for key in ("max_strain", "max_excursion"):
        lines.append(f'    <numeric name="origami_{key}" data="{_bound(getattr(scene, key))}"/>')
    lines += ['  </custom>']
    return lines


def _worldbody_lines(pattern: CreasePattern, scene: Scene, p: LatticeParameters,
                     anchors: list) -> list:
    """One body per vertex with its slide joints, mass, contact sphere and sites; the
    light, the ground and the anchors' world ends."""
    node_contact = scene.contact and scene.contact_geometry == "nodes"
    ext = float(np.ptp(pattern.nodes, axis=0).max())
    lines = ['  <worldbody>']
    site_at: dict = {}
    for name, node in scene.sites.items():
        site_at.setdefault(int(node), []).append(name)
    for a in range(pattern.n_nodes):
        lines.append(f'    <body name="node{a}" pos="{_numbers(pattern.nodes[a])}">')
        for c in range(3):
            if p.free[a, c]:
                axis = " ".join("1" if t == c else "0" for t in range(3))
                lines.append(f'      <joint name="node{a}_{AXES[c]}" type="slide" axis="{axis}"/>')
        lines.append(f'      <inertial pos="0 0 0" mass="{float(p.masses[a])!r}" diaginertia="1e-9 1e-9 1e-9"/>')
        if node_contact:
            # point contact: collides with the ground only (contype 2 vs conaffinity 2)
            lines.append(f'      <geom name="foot{a}" type="sphere" size="{float(scene.node_radius)!r}" '
                         f'contype="2" conaffinity="0" condim="{1 if scene.friction == 0 else 3}" mass="0" group="3" '
                         f'friction="{float(scene.friction)!r} 0.005 0.0001"/>')
        for name in site_at.get(a, ()):
            lines.append(f'      <site name="{name}" pos="0 0 0" size="{float(scene.node_radius)!r}" group="4"/>')
        if a in anchors:
            lines.append(f'      <site name="grip{a}" pos="0 0 0" size="{float(scene.node_radius)!r}" group="4"/>')
        lines.append('    </body>')
    lines.append(f'    <light pos="{_numbers(pattern.nodes.mean(axis=0) + [0, 0, 4 * ext])}" '
                 'dir="0 0 -1" directional="true"/>')
    if scene.contact:
        # nodes mode: the ground collides with the feet (contype 2) and with flex (1)
        ground_collide = 'contype="1" conaffinity="3" ' if node_contact else ''
        # MuJoCo gives a contact the larger condim of its two geoms: the ground must say
        # condim 1 too, or a frictionless scene gets 3-D contacts (measured: they pass
        # horizontal force at friction 0 and a gait then travels on a frictionless floor)
        lines.append(f'    <geom name="ground" type="plane" size="0 0 1" {ground_collide}'
                     f'condim="{1 if scene.friction == 0 else 3}" '
                     f'pos="0 0 {float(scene.ground_height)!r}" friction="{float(scene.friction)!r} 0.005 0.0001" '
                     'rgba="0.8 0.8 0.8 1"/>')
    for a in anchors:
        # the world end of an anchor; a controller moves it to where the node grips
        lines.append(f'    <site name="ground{a}" pos="{_numbers(pattern.nodes[a])}" size="0.0005" group="4"/>')
    lines.append('  </worldbody>')
    return lines


def _element_lines(pattern: CreasePattern, scene: Scene, p: LatticeParameters,
                   anchors: list, draw: bool, sensors: bool) -> list:
    """The anchors' equality constraints, the facets' flex (drawn, or for contact), the
    actuation channels and the crease sensors."""
    n = pattern.n_nodes
    flex_contact = scene.contact and scene.contact_geometry == "flex"
    lines = []
    if anchors:
        lines.append('  <equality>')
        for a in anchors:
            lines.append(f'    <connect name="anchor{a}" site1="grip{a}" site2="ground{a}" active="false" solref="{2 * float(scene.timestep)!r} 1"/>')
        lines.append('  </equality>')
    if draw or flex_contact:
        collide = 'contype="1" conaffinity="1"' if flex_contact else 'contype="0" conaffinity="0"'
        bodies = " ".join(f"node{a}" for a in range(n))
        lines += [
            '  <deformable>',
            f'    <flex name="facets" dim="2" body="{bodies}" element="{_numbers(pattern.faces)}" '
            'rgba="0.95 0.8 0.45 1" radius="0.0005">',
            '      <edge stiffness="0" damping="0"/>',
            f'      <contact {collide} selfcollide="none" condim="{1 if scene.friction == 0 else 3}" '
            f'friction="{float(scene.friction)!r} 0.005 0.0001"/>',
            '    </flex>',
            '  </deformable>',
        ]
    if scene.actuation:
        target = next(f"node{a}_{AXES[c]}" for a in range(n) for c in range(3) if p.free[a, c])
        lines.append('  <actuator>')
        for group in scene.actuation:
            lines.append(f'    <general name={quoteattr(group.name)} joint="{target}" '
                         'gainprm="0" biasprm="0 0 0" ctrllimited="false"/>')
        lines.append('  </actuator>')
    if sensors:
        lines += ['  <sensor>', '    <plugin name="crease_angles" instance="lattice"/>',
                  '  </sensor>']
    return lines


_EXPECTED_WARNING = "is not rigid and has no equality constraints or passive forces"


def compile_model(xml: str) -> mujoco.MjModel:
    """Compile, dropping only MuJoCo's warning that the drawing flex has no physics.

    The flex is deliberately physics-free (the plugin supplies every force); any other
    warning is passed on to the previous handler.
    """
    previous = mujoco.get_mju_user_warning()

    def handler(msg):
        if _EXPECTED_WARNING in msg:
            return
        if previous is not None:
            previous(msg)
        else:
            print(f"MuJoCo warning: {msg}")

    mujoco.set_mju_user_warning(handler)
    try:
        return mujoco.MjModel.from_xml_string(xml)
    finally:
        mujoco.set_mju_user_warning(previous)


@dataclass
class BuiltModel:
    """A compiled model with what produced it: pattern, scene and parameters."""

    pattern: CreasePattern
    scene: Scene
    params: LatticeParameters
    xml: str
    model: mujoco.MjModel

    @property
    def n_channels(self) -> int:
        """Number of actuation channels (the scene's actuated crease groups)."""
        return len(self.scene.actuation)

    def lattice_model(self) -> LatticeModel:
        """The numpy reference model of this built model (same forces as the plugin)."""
        return self.params.lattice_model(self.pattern, self.scene)

    def node_qpos_address(self) -> np.ndarray:
        """(n, 3) qpos address of each node coordinate, -1 where fixed."""
        m = self.model
        adr = -np.ones((self.pattern.n_nodes, 3), dtype=int)
        for a in range(self.pattern.n_nodes):
            for c in range(3):
                if self.params.free[a, c]:
                    adr[a, c] = m.jnt_qposadr[m.joint(f"node{a}_{AXES[c]}").id]
        return adr


def build(pattern: CreasePattern, scene: Scene | None = None,
          draw_facets: bool | None = None) -> BuiltModel:
    """Compile ``pattern`` under ``scene`` into a MuJoCo model (loads the plugin first)."""
    scene = scene or Scene()
    load_plugin()
    params = lattice_parameters(pattern, scene)
    xml = mjcf_xml(pattern, scene, params, draw_facets=draw_facets)
    model = compile_model(xml)
    for a in (0, pattern.n_nodes - 1):  # the plugin's node numbering relies on this
        if model.body(f"node{a}").id != a + 1:
            raise RuntimeError("node bodies must be bodies 1..n in node order")
    return BuiltModel(pattern, scene, params, xml, model)
