"""Simulation of built origami models: stepping, rollouts, batches, settling."""

from .batch import initial_state, rollout_many
from .settle import dynamic_settle, rest_pattern, settle
from .simulator import DivergenceError, LatticeSimulation, Recording, controls_from_function

__all__ = ["DivergenceError", "LatticeSimulation", "Recording", "controls_from_function",
           "dynamic_settle",
           "initial_state", "rest_pattern", "rollout_many", "settle"]
