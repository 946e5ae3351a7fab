"""Gymnasium environments of origami_mj, importable as ``origami_mj.envs``.

Importing this package registers the environments, and since Gymnasium imports the
module named before the colon, ``gymnasium.make("origami_mj.envs:origami_mj/MiuraReservoir-v0")``
works without importing anything first.

| id | scene |
|---|---|
| ``origami_mj/MiuraReservoir-v0`` | the Table 5.1 Miura reservoir, feedback creases tracking a target |
| ``origami_mj/KreslingCrawler-v0`` | the one-actuator multistable Kresling crawler in a pipe |
| ``origami_mj/CompliantCrawler-v0`` | the one-actuator compliant bidirectional crawler (Chapter 4) |

The Miura crawler and quadruped environments arrive with their scenes.
"""

from gymnasium.envs.registration import register, registry

_ENVS = {
    "origami_mj/MiuraReservoir-v0": "origami_mj.envs.miura_reservoir:MiuraReservoirEnv",
    "origami_mj/KreslingCrawler-v0": "origami_mj.envs.kresling_crawler:KreslingCrawlerEnv",
    "origami_mj/CompliantCrawler-v0": "origami_mj.envs.compliant_crawler:CompliantCrawlerEnv",
}

for _id, _entry in _ENVS.items():
    if _id not in registry:
        register(id=_id, entry_point=_entry)
