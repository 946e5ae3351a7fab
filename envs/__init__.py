"""Gymnasium environments of origami_mj, importable as ``origami_mj.envs``.

Importing this package registers the environments, and since Gymnasium imports the
module named before the colon, ``gymnasium.make("origami_mj.envs:origami_mj/MiuraReservoir-v0")``
works without importing anything first. Every id also has a native vector env:
``gymnasium.make_vec(id, num_envs=N, vectorization_mode="vector_entry_point")`` steps N
worlds on C threads (:class:`origami_mj.envs._vector.NativeVectorEnv`), and
:class:`origami_mj.envs.SB3VecEnv` wraps it as a Stable-Baselines3 ``VecEnv``.

| id | scene |
|---|---|
| ``origami_mj/MiuraReservoir-v0`` | the Table 5.1 Miura reservoir, feedback creases tracking a target |
| ``origami_mj/KreslingCrawler-v0`` | the one-actuator multistable Kresling crawler in a pipe |
| ``origami_mj/CompliantCrawler-v0`` | the one-actuator compliant bidirectional crawler (Chapter 4) |
| ``origami_mj/MiuraCrawler-v0`` | the reservoir Miura crawler on the ground (5.6.1), feedback signals as actions |
| ``origami_mj/OrigamiQuadruped-v0`` | the arc-Miura quadruped on the ground (5.6.2), the legs' feedback signals as actions (8 by default, 4 with ``design='text'``) |
| ``origami_mj/OrigamiManipulator-v0`` | the hanging Miura-strip manipulator (Section 5.6): reach a point or track a path with its tip |
| ``origami_mj/OrigamiSheet-v0`` | any crease pattern (a FOLD file, a FOLD document or a ``CreasePattern``), its crease groups as actions: fold it to its target state, or crawl on the ground |
"""

from gymnasium.envs.registration import register, registry

from origami_mj.envs._vector import NativeVectorEnv, SB3VecEnv, vector_entry_point

__all__ = ["NativeVectorEnv", "SB3VecEnv"]

_ENVS = {
    "origami_mj/MiuraReservoir-v0": "origami_mj.envs.miura_reservoir:MiuraReservoirEnv",
    "origami_mj/KreslingCrawler-v0": "origami_mj.envs.kresling_crawler:KreslingCrawlerEnv",
    "origami_mj/CompliantCrawler-v0": "origami_mj.envs.compliant_crawler:CompliantCrawlerEnv",
    "origami_mj/MiuraCrawler-v0": "origami_mj.envs.miura_crawler:MiuraCrawlerEnv",
    "origami_mj/OrigamiQuadruped-v0": "origami_mj.envs.quadruped:OrigamiQuadrupedEnv",
    "origami_mj/OrigamiManipulator-v0": "origami_mj.envs.manipulator:OrigamiManipulatorEnv",
    "origami_mj/OrigamiSheet-v0": "origami_mj.envs.origami_sheet:OrigamiSheetEnv",
}

for _id, _entry in _ENVS.items():
    if _id not in registry:
        register(id=_id, entry_point=_entry, vector_entry_point=vector_entry_point(_entry))
