"""Physical reservoir computing with origami (Chapter 5 of the dissertation).

* :mod:`.sheet`: the Table 5.1 baseline sheet and the emulation input.
* :mod:`.readout`: the linear readout (Eqs. 5.15-5.17), MSE / NMSE, multiplexing.
* :mod:`.tasks`: target generators (Table 5.2, Eqs. 5.18-5.20).
* :mod:`.reservoir`: :class:`OrigamiReservoir` (teacher forcing, training, closed loop).
* :mod:`.robustness`: recovery from rest, long runs, the 5.3.2 sensor/actuator failure test.
* :mod:`.esn`: a numpy echo-state network with hand-picked settings (dependency-free);
  :mod:`.esn_reservoirpy` / :mod:`.esn_search`: the reference ESN (ReservoirPy, extra
  ``esn``) under the origami's protocol and its CMA-ES hyperparameter search.
"""

from .readout import LinearReadout, combined_mse, mse, multiplex, nmse
from .reservoir import ClosedLoopResult, OrigamiReservoir, TrainResult, feedback_weight
from .sheet import baseline_pattern, baseline_scene, emulation_input

__all__ = [
           "ClosedLoopResult",
           "LinearReadout",
           "OrigamiReservoir",
           "TrainResult",
           "baseline_pattern",
           "baseline_scene",
           "combined_mse",
           "emulation_input",
           "feedback_weight",
           "mse",
           "multiplex",
           "nmse",
]
