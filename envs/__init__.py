"""Gymnasium environments of origami_mj, importable as ``origami_mj.envs``.

Importing this package registers the environments, and since Gymnasium imports the
module named before the colon, ``gymnasium.make("origami_mj.envs:origami_mj/MiuraReservoir-v0")``
works without importing anything first.

| id | scene |
|---|---|
| ``origami_mj/MiuraReservoir-v0`` | the Table 5.1 Miura reservoir, feedback creases tracking a target |
| ``origami_mj/KreslingCrawler-v0`` | the one-actuator multistable Kresling crawler in a pipe |
| ``origami_mj/CompliantCrawler-v0`` | the one-actuator compliant bidirectional crawler (Chapter 4) |
| ``origami_mj/MiuraCrawler-v0`` | the reservoir Miura crawler on the ground (5.6.1), feedback signals as actions |
| ``origami_mj/OrigamiQuadruped-v0`` | the arc-Miura quadruped on the ground (5.6.2), four leg signals as actions |
"""

from gymnasium.envs.registration import register, registry

_ENVS = {
    "origami_mj/MiuraReservoir-v0": "origami_mj.envs.miura_reservoir:MiuraReservoirEnv",
    "origami_mj/KreslingCrawler-v0": "origami_mj.envs.kresling_crawler:KreslingCrawlerEnv",
    "origami_mj/CompliantCrawler-v0": "origami_mj.envs.compliant_crawler:CompliantCrawlerEnv",
    "origami_mj/MiuraCrawler-v0": "origami_mj.envs.miura_crawler:MiuraCrawlerEnv",
    "origami_mj/OrigamiQuadruped-v0": "origami_mj.envs.quadruped:OrigamiQuadrupedEnv",
}

for _id, _entry in _ENVS.items():
    if _id not in registry:
        register(id=_id, entry_point=_entry)
