"""MJCF generation: scenes, the builder and the native ``origami.lattice`` plugin."""

from .builder import BuiltModel, LatticeParameters, build, lattice_parameters, mjcf_xml
from .plugin import load_plugin
from .scene import ActuatedCreases, Scene

__all__ = ["ActuatedCreases", "BuiltModel", "LatticeParameters", "Scene", "build",
           "lattice_parameters", "load_plugin", "mjcf_xml"]
