"""Simulation of built origami models: stepping, rollouts, batches, settling."""

from .batch import initial_state, rollout_many
from .settle import dynamic_settle, rest_pattern, settle
from .simulator import DivergenceError, LatticeSimulation, Recording

__all__ = ["DivergenceError", "LatticeSimulation", "Recording", "dynamic_settle",
           "initial_state", "rest_pattern", "rollout_many", "settle"]
