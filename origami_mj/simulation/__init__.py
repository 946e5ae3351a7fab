"""Simulation of built origami models: stepping, rollouts, batches, settling."""

from .rollouts import initial_state, rollout_many
from .divergence import Trip
from .settle import dynamic_settle, rest_pattern, settle
from .simulator import (BAD_WARNINGS, DivergenceError, LatticeSimulation, Recording,
                        controls_from_function, numerical_warnings)

__all__ = ["BAD_WARNINGS", "DivergenceError", "LatticeSimulation", "Recording", "controls_from_function",
           "dynamic_settle",
           "initial_state", "numerical_warnings", "rest_pattern", "rollout_many", "settle", "Trip"]
