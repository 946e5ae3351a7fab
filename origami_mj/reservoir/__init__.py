"""Physical reservoir computing with origami (Chapter 5 of the dissertation)."""

from .sheet import baseline_scene, emulation_input

__all__ = ["baseline_scene", "emulation_input"]
