"""The compliant bidirectional crawler (Chapter 4), driven by one actuator, in one place.

* :mod:`.model`: the compliant driving module as planar MuJoCo linkages (slider-crank
  bistable mechanisms, Eqs. 4.1-4.9);
* :mod:`.robot`: :class:`CompliantCrawler` on the ground, its design and gait.

The quasi-static theory it is checked against is :mod:`origami_mj.mechanics.compliant`;
the Gymnasium env is ``origami_mj.envs.compliant_crawler`` (``origami_mj/CompliantCrawler-v0``).
"""

from .model import CompliantModuleSpec, build_compliant_module, compliant_module_xml
from .robot import CompliantCrawler, CompliantRecord, design_crawler

__all__ = ["CompliantCrawler", "CompliantModuleSpec", "CompliantRecord", "build_compliant_module",
           "compliant_module_xml", "design_crawler"]
