"""Gymnasium environments of origami_mj, importable as ``origami_mj.envs``.

Importing this package registers the environments, and since Gymnasium imports the
module named before the colon, ``gymnasium.make("origami_mj.envs:origami_mj/MiuraReservoir-v0")``
works without importing anything first. Each id registers its
``max_episode_steps`` (the table's last column): ``gymnasium.make`` adds ``TimeLimit``,
the native vector env counts the same steps (the env classes never truncate). Every id
also has a native vector env:
``gymnasium.make_vec(id, num_envs=N, vectorization_mode="vector_entry_point")`` steps N
worlds on C threads (:class:`origami_mj.envs._vector.NativeVectorEnv`), and
:class:`origami_mj.envs.SB3VecEnv` wraps it as a Stable-Baselines3 ``VecEnv``.

| id | scene | max_episode_steps |
|---|---|---|
| ``origami_mj/MiuraReservoir-v0`` | the Table 5.1 Miura reservoir, feedback creases tracking a target | 2000 |
| ``origami_mj/KreslingCrawler-v0`` | the one-actuator multistable Kresling crawler in a pipe | 500 |
| ``origami_mj/CompliantCrawler-v0`` | the one-actuator compliant bidirectional crawler (Chapter 4) | 600 |
| ``origami_mj/MiuraCrawler-v0`` | the reservoir Miura crawler on the ground (5.6.1), feedback signals as actions | 400 |
| ``origami_mj/OrigamiQuadruped-v0`` | the arc-Miura quadruped on the ground (5.6.2), the legs' feedback signals as actions (8 by default, 4 with ``design='text'``) | 400 |
| ``origami_mj/OrigamiManipulator-v0`` | the hanging Miura-strip manipulator (Section 5.6): reach a point or track a path with its tip | 200 |
| ``origami_mj/OrigamiSheet-v0`` | any crease pattern (a FOLD file, a FOLD document or a ``CreasePattern``), its crease groups as actions: fold it to its target state, or crawl on the ground | 200 |
"""

from gymnasium.envs.registration import register, registry

from origami_mj.envs._vector import (NativeVectorEnv, SB3VecEnv, has_native_vector_env,
                                     vector_entry_point)

__all__ = ["NativeVectorEnv", "SB3VecEnv", "has_native_vector_env"]

#: id -> (entry point, registered max_episode_steps: 20 s of the reservoir's 10 ms samples, 20 s
#: of the Kresling and 24 s of the compliant crawler's 40 ms steps, 20 s of the Miura
#: crawler's and the quadruped's and 10 s of the manipulator's and the sheet's 50 ms steps)
_ENVS = {
    "origami_mj/MiuraReservoir-v0": ("origami_mj.envs.miura_reservoir:MiuraReservoirEnv", 2000),
    "origami_mj/KreslingCrawler-v0": ("origami_mj.envs.kresling_crawler:KreslingCrawlerEnv", 500),
    "origami_mj/CompliantCrawler-v0": ("origami_mj.envs.compliant_crawler:CompliantCrawlerEnv",
                                       600),
    "origami_mj/MiuraCrawler-v0": ("origami_mj.envs.miura_crawler:MiuraCrawlerEnv", 400),
    "origami_mj/OrigamiQuadruped-v0": ("origami_mj.envs.quadruped:quadruped_env", 400),
    "origami_mj/OrigamiManipulator-v0": ("origami_mj.envs.manipulator:OrigamiManipulatorEnv", 200),
    "origami_mj/OrigamiSheet-v0": ("origami_mj.envs.origami_sheet:OrigamiSheetEnv", 200),
}

for _id, (_entry, _steps) in _ENVS.items():
    if _id not in registry:
        register(id=_id, entry_point=_entry, max_episode_steps=_steps,
                 vector_entry_point=vector_entry_point(_entry))
