"""The quadruped's designs: 'walking' (two feedback groups per leg, paper-light, walks on
friction) and 'text' (Section 5.6.2's one group per leg, the appendix material)."""

from __future__ import annotations

import math

from origami_mj.mjcf.scene import EARTH_GRAVITY
from origami_mj.robots.reservoir_robot import ROBOT_PRESETS

__all__ = ["DESIGNS", "PAPER_NODE_MASS"]


PAPER_NODE_MASS = 1e-5
"""kg per vertex of the walking design (10 mg; 1.8 g for the 180 vertices: the weight of a
card robot of this size, ~0.014 m^2 of 130 g/m^2 card)."""

DESIGNS = {
    "walking": {"leg_creases": "swing_lift", "frequency": 1.5, "feedback_weights": 1.0,
                "lift_weight": 0.5, "lift_phase": 0.25 * math.pi,
                "node_mass": PAPER_NODE_MASS, "gravity": EARTH_GRAVITY,
                "presets": {"fast": 1.25e-4, "balanced": 1e-4, "reference": 5e-5},
                "crease_k_range": None,
                "timestep": 1.25e-4, "train_seconds": 20.0, "train_noise": 1e-2},
    "text": {"leg_creases": "hip", "frequency": 1.0, "feedback_weights": 0.5,
             "lift_weight": None, "lift_phase": None, "node_mass": None, "gravity": None,
             "presets": ROBOT_PRESETS, "timestep": 1e-3, "train_seconds": 120.0,
             "train_noise": 1e-3,
             "crease_k_range": (0.005, 0.5)},
}
"""The quadruped's designs: feedback crease groups per leg, gait frequency (Hz), feedback
weights W (rad) of the swing and lift groups, the lift signal's phase (rad), the vertex
mass (kg; None: the appendix material's 10 g) and gravity (m/s^2; None: the appendix's),
the timestep (s) and its presets, the teacher-forcing time (s) the CLI uses and its
state noise (rad; 1e-2 for the walking design: at the text's 1e-3 its closed loop ran
0.7 % fast, 1.511 Hz, and its phase-aligned MSE per 30 s was 0.09 against 0.011), and the
fold creases' stiffness draw (None: Table 5.1's uniform k_b, so the robot is mirror
symmetric left/right and a symmetric gait walks straight; C.1's random draw turned the
walking bound by -36 deg in 20 s). See the
module docstring; the levers' contributions are measured in docs/lab-log.md ("Quadruped
walking")."""
