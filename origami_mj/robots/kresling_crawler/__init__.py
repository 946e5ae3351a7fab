"""The one-actuator multistable Kresling crawler in a pipe (Chapter 3), in one place.

* :mod:`.model`: the reduced (plate-and-tendon) Kresling driving module and crawler as MJCF;
* :mod:`.lattice_model`: a Kresling segment in the full bar-and-hinge lattice, set up to
  match the reduced model (the fidelity check);
* :mod:`.robot`: :class:`KreslingCrawler`, its command, rollout and gait analysis.

The Gymnasium env is ``origami_mj.envs.kresling_crawler`` (``origami_mj/KreslingCrawler-v0``).
"""

from .model import KreslingModuleSpec, build_kresling_module, kresling_module_xml
from .robot import CrawlerRecord, KreslingCrawler, gait_analysis, quasi_static_cycle, rollout_command

__all__ = ["CrawlerRecord", "KreslingCrawler", "KreslingModuleSpec", "build_kresling_module",
           "gait_analysis", "kresling_module_xml", "quasi_static_cycle", "rollout_command"]
