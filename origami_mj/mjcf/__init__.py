"""MJCF generation: scenes, the builder and the native ``origami.lattice`` plugin."""

from .builder import BuiltModel, LatticeParameters, build, lattice_parameters, mjcf_xml
from .plugin import load_plugin
from .presets import PRESETS, apply_preset
from .scene import ActuatedCreases, Scene

__all__ = ["PRESETS", "apply_preset", "ActuatedCreases", "BuiltModel", "LatticeParameters", "Scene", "build",
           "lattice_parameters", "load_plugin", "mjcf_xml"]
