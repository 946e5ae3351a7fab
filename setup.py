"""Builds the native MuJoCo engine plugin (origami.lattice) against the pinned mujoco wheel.

The plugin is a plain shared library, not a Python module: it links libmujoco from the
mujoco package by its soname (the process has already loaded that library when
``import mujoco`` ran) and registers itself when MuJoCo loads it with
``mj_loadPluginLibrary``; the same library exports the vector envs' batched state copies
(``native/world_states.c``, called through ctypes). Everything else about the package is in pyproject.toml.
"""

import os

import mujoco
from setuptools import Extension, setup

MUJOCO_DIR = os.path.dirname(mujoco.__file__)

lattice_plugin = Extension(
    "origami_mj.mjcf._lattice_plugin",
    sources=["origami_mj/mjcf/native/lattice_plugin.c",
             "origami_mj/mjcf/native/world_states.c",
             "origami_mj/mjcf/native/step_worlds.c",
             "origami_mj/mjcf/native/anchor_rule.c",
             "origami_mj/mjcf/native/body_state.c"],
    include_dirs=[os.path.join(MUJOCO_DIR, "include")],
    library_dirs=[MUJOCO_DIR],
    extra_compile_args=["-O3", "-std=c11", "-fno-math-errno", "-Wall", "-Wno-unused-parameter"],
    extra_link_args=[f"-l:libmujoco.so.{mujoco.__version__}", f"-Wl,-rpath,{MUJOCO_DIR}"],
)

setup(ext_modules=[lattice_plugin])
