"""PPO (Stable-Baselines3) on ``origami_mj/OrigamiManipulator-v0``: reach a point with the tip.

    .venv/bin/python examples/train_ppo_manipulator.py --total-timesteps 20000
    .venv/bin/python examples/train_ppo_manipulator.py --smoke --json     # seconds, for CI

The agent replaces the reservoir's readout of the hanging Miura-strip manipulator (issue
17): it commands the three feedback groups' signals (rate-limited rest-angle actuators,
rescaled to [-1, 1]); the reward is minus the tip's distance to the target point (mm)
minus an actuation cost. Same machinery as ``train_ppo_kresling_crawler.py`` (native
vector env, ``VecNormalize``, checkpoints, evaluation callback, final video,
``learning_curve.png``, ``summary.json``), all in ``--out``.
"""

from __future__ import annotations

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from train_ppo_kresling_crawler import main as _main  # noqa: E402

ENV_ID = "origami_mj.envs:origami_mj/OrigamiManipulator-v0"


def main(argv=None) -> int:
    return _main(argv, env_id=ENV_ID, name="ppo_manipulator",
                 default_out="out/train_ppo_manipulator")


if __name__ == "__main__":
    sys.exit(main())
