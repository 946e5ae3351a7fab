"""Compliant multistable mechanisms of Chapter 4, split by concept:

* :mod:`.mechanisms`: the pseudo-rigid-body slider-crank bistable (Eqs. 4.1-4.9), the
  nested tristable, the driving module and Table 4.1 as read;
* :mod:`.cycles`: equilibrium paths of a driving module under a length sweep, its jumps and
  actuation (reversal) cycles, and the local search that found :data:`CYCLE_DESIGNS`;
* :mod:`.bidirectional`: the fast grid model of a driving module's path and
  :data:`BIDIRECTIONAL_DESIGN`, one module with both of Figure 4.2's cycles, and why
  Figure 4.2's ordering of the two cycles cannot occur quasi-statically;
* :mod:`.bidirectional_search`: the systematic search that found it.

Everything is re-exported here, so ``from origami_mj.mechanics.compliant import X`` works
for every public name. Units: lengths m, angles rad, stiffness N m/rad, energy J, force N.
"""

from .bidirectional import *  # noqa: F401,F403
from .bidirectional import __all__ as _bidirectional_all
from .bidirectional_search import *  # noqa: F401,F403
from .bidirectional_search import __all__ as _search_all
from .cycles import *  # noqa: F401,F403
from .cycles import __all__ as _cycles_all
from .mechanisms import *  # noqa: F401,F403
from .mechanisms import __all__ as _mechanisms_all

__all__ = [*_mechanisms_all, *_cycles_all, *_bidirectional_all, *_search_all]
