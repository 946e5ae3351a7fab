"""WorldStepper (envs/_native.py): output arrays kept between chunks never mix worlds."""

import gymnasium as gym
import numpy as np

import origami_mj.envs  # noqa: F401
from origami_mj.envs._native import WorldStepper


def _worlds(n):
    envs = [gym.make("origami_mj/OrigamiQuadruped-v0", reset_noise_scale=1e-4).unwrapped
            for _ in range(n)]
    for i, e in enumerate(envs):
        e.reset(seed=i)  # different starting states
        e._prepare(np.full(e.action_space.shape, 0.5 * (i + 1)))
    return envs


def test_kept_buffers_give_what_fresh_ones_give_for_every_batch_size():
    """Chunks on 3 worlds, then 2 of them (a smaller batch: the first rows of the kept
    arrays), then 3 again: the same states as a new stepper (new arrays) per chunk."""
    kept, fresh = _worlds(3), _worlds(3)
    stepper = WorldStepper(kept[0]._world()[0], nthread=2)
    for j, group in enumerate([[0, 1, 2], [0, 2], [2, 1, 0]]):
        for envs, s in ((kept, stepper), (fresh, WorldStepper(fresh[0]._world()[0], 2))):
            ctrl = np.stack([envs[i]._chunk_control(j) for i in group])
            worlds = [envs[i]._world() for i in group]
            ok = s.step([w[0] for w in worlds], [w[1] for w in worlds], ctrl,
                        envs[0].control_spec)
            assert ok.all()
            if s is not stepper:
                s.close()
        for a, b in zip(kept, fresh):
            assert np.array_equal(a.robot.data.qpos, b.robot.data.qpos)
            assert np.array_equal(a.robot.data.sensordata, b.robot.data.sensordata)
    # and the worlds did move apart (each its own action and start)
    q = [e.robot.data.qpos for e in kept]
    assert not np.array_equal(q[0], q[1]) and not np.array_equal(q[1], q[2])
    stepper.close()


def test_plugin_rebinds_models_with_the_same_config_but_not_their_masses():
    """One MjData serving models whose plugin config is the same (the N models of a
    vector env: the plugin keeps its parsed config and re-reads only the node bindings)
    but whose node masses differ: each world moves as its own model alone does, so the
    bindings (masses, reference positions) are the new model's, not the parsed one's."""
    import mujoco
    from mujoco import rollout

    from origami_mj.mjcf import build

    from helpers import driven_scene, sheet

    p = sheet(5, 5)
    scene = driven_scene(p, sensors=p.groups["fold"])
    light, heavy = build(p, scene).model, build(p, scene).model
    heavy.body_mass[1:] *= 3.0  # the node bodies (body 0 is the world)
    t = np.arange(200) * scene.timestep
    ctrl = np.sin(2 * np.pi * 3.0 * t)[:, None]
    models = [light, heavy, light, heavy]
    state0 = np.empty((4, mujoco.mj_stateSize(light, mujoco.mjtState.mjSTATE_FULLPHYSICS)))
    for i, m in enumerate(models):
        d = mujoco.MjData(m)
        mujoco.mj_forward(m, d)
        mujoco.mj_getState(m, d, state0[i], mujoco.mjtState.mjSTATE_FULLPHYSICS)
    _, sens = rollout.rollout(models, [mujoco.MjData(light)], state0,
                              np.stack([ctrl] * 4))
    for i, m in enumerate(models):
        d = mujoco.MjData(m)
        mujoco.mj_forward(m, d)
        alone = []
        for k in range(len(t)):
            d.ctrl[:] = ctrl[k]
            mujoco.mj_step(m, d)
            alone.append(d.sensordata.copy())
        np.testing.assert_array_equal(sens[i], np.array(alone))
    assert not np.allclose(sens[0], sens[1])  # the masses do change the motion


_PICKLED_DATA = """
import pickle, mujoco, numpy as np
from origami_mj.mjcf import build
from helpers import driven_scene, sheet
p = sheet(4, 4)
m = build(p, driven_scene(p, sensors=p.groups["fold"])).model
d = mujoco.MjData(m)
d.ctrl[:] = 0.7
mujoco.mj_step(m, d, 30)
copy = pickle.loads(pickle.dumps(d))  # the bindings copy plugin_data as a raw number
mujoco.mj_step(m, d, 50)
mujoco.mj_step(m, copy, 50)
assert np.array_equal(copy.qpos, d.qpos) and np.array_equal(copy.sensordata, d.sensordata)
del copy, d  # each data frees only its own plugin instance
print("ok")
"""


def test_an_unpickled_mjdata_steps_as_the_original_and_nothing_is_freed_twice():
    """MuJoCo's Python bindings unpickle an MjData by copying its plugin_data pointer, not
    through the plugin's copy callback: the plugin gives the copy its own instance at its
    first evaluation and frees only its own (before: 'double free' at exit, an abort)."""
    import os
    import subprocess
    import sys

    here = os.path.dirname(os.path.abspath(__file__))
    res = subprocess.run([sys.executable, "-c", _PICKLED_DATA], cwd=here, capture_output=True,
                         text=True, timeout=120, env=dict(os.environ, PYTHONPATH=here))
    assert res.returncode == 0 and res.stdout.strip() == "ok", res.stderr[-2000:]
