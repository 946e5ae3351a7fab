"""origami_mj: origami and compliant multistable mechanisms as MuJoCo simulations.

Layers, data flowing one way: ``patterns`` (geometry) -> ``mjcf`` (scene and MuJoCo model,
with the native ``origami.lattice`` plugin) -> ``simulation`` -> tasks and environments.
``mechanics`` holds the quasi-static theory (numpy/scipy, no MuJoCo).

Importing the package registers the native plugin with MuJoCo (once per process), so a
generated MJCF file loads with ``mujoco.MjModel.from_xml_path`` afterwards, and chooses
headless EGL rendering when no display is present and ``MUJOCO_GL`` is unset.
"""

import os as _os

if "MUJOCO_GL" not in _os.environ and not _os.environ.get("DISPLAY"):
    _os.environ["MUJOCO_GL"] = "egl"  # must precede the first `import mujoco`

from .mjcf.plugin import load_plugin as _load_plugin  # noqa: E402

_load_plugin()

__version__ = "0.1.0"

from .mechanics.folding import fold  # noqa: E402,F401  (origami_mj.fold: fold any pattern)
