"""Loads the native ``origami.lattice`` engine plugin into MuJoCo, once per process.

The plugin is compiled by the package build (``pip install``) from
``native/lattice_plugin.c`` against the pinned mujoco wheel. MuJoCo keeps a global
plugin table, so loading twice (or loading a second copy from another path) is an
error; :func:`load_plugin` guards against both.
"""

from __future__ import annotations

import ctypes
import glob
import os

import mujoco

PLUGIN_NAME = "origami.lattice"
BUILT_AGAINST = "4.0.1"

_loaded_path: str | None = None


def plugin_path() -> str:
    """Path of the compiled plugin library shipped next to this module."""
    here = os.path.dirname(os.path.abspath(__file__))
    hits = sorted(glob.glob(os.path.join(here, "_lattice_plugin*.so")))
    if not hits:
        raise RuntimeError(
            "origami_mj's native plugin is not built: reinstall the package "
            "(pip install --no-build-isolation -e .) so setup.py compiles "
            "origami_mj/mjcf/native/lattice_plugin.c"
        )
    return hits[0]


def load_plugin() -> str:
    """Register ``origami.lattice`` with MuJoCo (idempotent); returns the library path."""
    global _loaded_path
    if _loaded_path is not None:
        return _loaded_path
    if mujoco.__version__ != BUILT_AGAINST:
        raise RuntimeError(
            f"origami_mj's plugin is built for mujoco {BUILT_AGAINST}, "
            f"found {mujoco.__version__}: install mujoco=={BUILT_AGAINST}"
        )
    path = plugin_path()
    if _in_mujoco_plugin_dir(path):
        # `origami-mj viewer-plugin` linked it into mujoco's own plugin folder, which
        # `import mujoco` already loaded; loading it again would register it twice
        _loaded_path = path
        return path
    # make libmujoco's symbols global so the plugin's references resolve to the copy the
    # bindings already use, whatever the loader's search path
    lib = os.path.join(os.path.dirname(mujoco.__file__), f"libmujoco.so.{mujoco.__version__}")
    if os.path.exists(lib):
        ctypes.CDLL(lib, mode=ctypes.RTLD_GLOBAL)
    mujoco.mj_loadPluginLibrary(path)
    _loaded_path = path
    return path


def _in_mujoco_plugin_dir(path: str) -> bool:
    plugin_dir = os.path.join(os.path.dirname(mujoco.__file__), "plugin")
    target = os.path.realpath(path)
    return any(os.path.realpath(p) == target
               for p in glob.glob(os.path.join(plugin_dir, "*.so")))


def install_into_mujoco_plugin_dir() -> str:
    """Link the plugin into mujoco's plugin folder so ``python -m mujoco.viewer`` loads it.

    MuJoCo's Python package loads every library in that folder when it is imported, so
    afterwards generated MJCF files open in the stock viewer of this environment.
    """
    plugin_dir = os.path.join(os.path.dirname(mujoco.__file__), "plugin")
    link = os.path.join(plugin_dir, "liborigami_lattice.so")
    if os.path.lexists(link):
        os.remove(link)
    os.symlink(plugin_path(), link)
    return link
