"""PPO (Stable-Baselines3) on ``origami_mj/MiuraCrawler-v0``: learn the two feedback signals.

    .venv/bin/python examples/train_ppo_miura_crawler.py --total-timesteps 20000
    .venv/bin/python examples/train_ppo_miura_crawler.py --smoke --json     # seconds, for CI

The agent replaces the reservoir's readout of the Section 5.6.1 crawler: it commands the
two channels' feedback signals (rate-limited rest-angle actuators, rescaled to [-1, 1]);
the reward is the centre of mass's forward speed (+y) minus an actuation cost. Same
machinery as ``train_ppo_kresling_crawler.py`` (native vector env, ``VecNormalize``,
checkpoints, evaluation callback, final video, ``learning_curve.png``, ``summary.json``),
all in ``--out``.
"""

from __future__ import annotations

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from train_ppo_kresling_crawler import main as _main  # noqa: E402

ENV_ID = "origami_mj.envs:origami_mj/MiuraCrawler-v0"


def main(argv=None) -> int:
    return _main(argv, env_id=ENV_ID, name="ppo_miura_crawler",
                 default_out="out/train_ppo_miura_crawler")


if __name__ == "__main__":
    sys.exit(main())
