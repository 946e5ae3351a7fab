"""PPO (Stable-Baselines3) on ``origami_mj/OrigamiQuadruped-v0``: learn the four leg signals.

    .venv/bin/python examples/train_ppo_quadruped.py --total-timesteps 20000 --episode-seconds 8
    .venv/bin/python examples/train_ppo_quadruped.py --smoke --json     # seconds, for CI
    # the learnable env and the teacher curriculum (benchmarks/learning_curves.py, quadruped_bc)
    .venv/bin/python examples/train_ppo_quadruped.py --env-kwargs \
        '{"phase_observation": true, "fall_tilt": 0.5, "fall_forfeits_progress": true}' \
        --bc-seconds 8 --log-std-init -2 --learning-rate 1e-4 --n-envs 8 --n-steps 64 \
        --batch-size 128 --max-wall-seconds 600
    # from scratch on the reduced model (no native vector env: a DummyVecEnv of 8 worlds)
    .venv/bin/python examples/train_ppo_quadruped.py --env-kwargs \
        '{"model": "reduced", "phase_observation": true}' --log-std-init -1 \
        --n-envs 8 --n-steps 256 --batch-size 128 --max-wall-seconds 1050

The agent replaces the reservoir's readout: it commands the four legs' feedback signals
(``RescaleAction`` to [-1, 1]); the reward is the body's forward speed (x) minus an
actuation cost. Same machinery as ``train_ppo_kresling_crawler.py`` (native vector env,
``VecNormalize``, checkpoints, evaluation callback, final video, ``learning_curve.png``
with the random policy's return as a line, ``summary.json``), all in ``--out``.
"""

from __future__ import annotations

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from train_ppo_kresling_crawler import main as _main  # noqa: E402

ENV_ID = "origami_mj.envs:origami_mj/OrigamiQuadruped-v0"


def main(argv=None) -> int:
    return _main(argv, env_id=ENV_ID, name="ppo_quadruped",
                 default_out="out/train_ppo_quadruped")


if __name__ == "__main__":
    sys.exit(main())
