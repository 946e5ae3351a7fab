"""Named accuracy presets: integrator, timestep and input sampling.

| preset    | integrator | timestep | input sampled at |
|-----------|------------|----------|------------------|
| fast      | Euler      | 0.4 ms   | step start       |
| balanced  | RK4        | 0.5 ms   | step midpoint    |
| reference | RK4        | 0.1 ms   | step midpoint    |

What each costs in time and gives in accuracy on the 9x9 Table 5.1 baseline is measured
by ``benchmarks/lattice_speed.py`` (RESULTS.md, "Lattice speed and accuracy"). The stable
step scales with sqrt(m / EA): for stiffer bars or lighter nodes scale ``timestep``
accordingly (the simulator raises DivergenceError past it).

Why the sampling differs: MuJoCo holds ``ctrl`` over a step. For RK4 the hold is
second-order accurate when u is sampled at the step's midpoint (start-sampling costs two
orders of magnitude at 0.5 ms). Semi-implicit Euler updates positions with the
end-of-step velocity, a half-step lead that start-sampling's half-step lag cancels
(3.6x smaller error at 0.4 ms than midpoint sampling).
"""

from __future__ import annotations

PRESETS = {
    "fast": {"integrator": "Euler", "timestep": 4e-4},
    "balanced": {"integrator": "RK4", "timestep": 5e-4},
    "reference": {"integrator": "RK4", "timestep": 1e-4},
}

EULER_FAMILY = ("Euler", "implicit", "implicitfast", "discrete")


def apply_preset(scene, name: str):
    """A copy of ``scene`` with the preset's integrator and timestep."""
    if name not in PRESETS:
        raise ValueError(f"preset={name!r} is invalid: must be one of {tuple(PRESETS)}")
    return scene.replace(**PRESETS[name])


def input_sampling(integrator: str) -> str:
    """Where in a step to sample a continuous input for this integrator (see above)."""
    return "start" if integrator in EULER_FAMILY else "midpoint"
