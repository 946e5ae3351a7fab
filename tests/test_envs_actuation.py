"""Physical actuation and action checks of every env (issue 15, items 1-2)."""

import gymnasium as gym
import mujoco
import numpy as np
import pytest

import origami_mj.envs  # noqa: F401

SMALL = {
    "origami_mj/KreslingCrawler-v0": dict(max_episode_steps=50),
    "origami_mj/CompliantCrawler-v0": dict(max_episode_steps=50),
    "origami_mj/MiuraReservoir-v0": dict(rows=5, cols=5, max_episode_steps=50),
    "origami_mj/MiuraCrawler-v0": dict(max_episode_steps=20),
    "origami_mj/OrigamiQuadruped-v0": dict(max_episode_steps=20),
}
IDS = list(SMALL)
CRAWLERS = IDS[:2]


@pytest.fixture(scope="module", params=IDS)
def env(request):
    e = gym.make(request.param, **SMALL[request.param]).unwrapped
    yield e
    e.close()


def test_nan_action_raises_naming_the_action_and_the_box(env):
    env.reset(seed=0)
    a = np.full(env.action_space.shape, np.nan)
    with pytest.raises(ValueError, match=r"action.*NaN.*box"):
        env.step(a)


@pytest.mark.parametrize("shape", ["longer", "batched"])
def test_wrong_shape_raises(env, shape):
    env.reset(seed=0)
    n = env.action_space.shape[0]
    a = np.zeros(n + 1) if shape == "longer" else np.zeros((2, n))
    with pytest.raises(ValueError, match=r"action has shape"):
        env.step(a)


def test_inf_is_clipped_to_the_box(env):
    """+inf acts as the box's upper bound: the same next observation."""
    hi = env.action_space.high
    outs = []
    for a in (np.full(hi.shape, np.inf), hi):
        env.reset(seed=0)
        outs.append(env.step(a)[0])
    np.testing.assert_array_equal(outs[0], outs[1])
    assert np.all(np.isfinite(outs[0]))


@pytest.mark.parametrize("env_id", CRAWLERS)
def test_length_servo_respects_its_speed_and_force_limits(env_id):
    """Bang-bang between the box's bounds: the servo's setpoint never moves faster than
    max_speed, and the force MuJoCo applies never exceeds max_force (measured in the sim,
    every physics step)."""
    e = gym.make(env_id, **SMALL[env_id]).unwrapped
    e.reset(seed=0)
    m, d = e.model, e.data
    lo, hi = e.action_space.low, e.action_space.high
    dt = m.opt.timestep
    setpoints, forces = [], []
    for k in range(20):
        e._prepare(hi if (k // 3) % 2 else lo)
        ctrl = e._chunk_control(0)[:, 0]
        for c in ctrl:  # the same control sequence, stepped one by one to read forces
            d.ctrl[0] = c
            mujoco.mj_step(m, d)
            forces.append(d.actuator_force[0])
        setpoints.extend(ctrl)
    rate = np.abs(np.diff(setpoints)) / dt
    assert rate.max() <= e.servo.max_speed * (1 + 1e-9)
    assert rate.max() > 0.99 * e.servo.max_speed  # the limit binds under bang-bang
    assert np.abs(forces).max() <= e.servo.max_force * (1 + 1e-12)
    e.close()


def test_force_limit_binds_on_the_designed_gait():
    """With a 0.3 N force limit the Kresling servo cannot drive the module through the
    designed triangle wave (it needs ~2.4 N): the length lags the setpoint by centimetres
    and the crawler goes nowhere, while the default 5 N tracks within a millimetre."""
    from origami_mj.robots.kresling_crawler.robot import KreslingCrawler

    c = KreslingCrawler(cycle_period=4.0)
    res = []
    for force in (0.3, 5.0):
        e = gym.make("origami_mj/KreslingCrawler-v0", max_force=force).unwrapped
        _, info = e.reset(seed=0)
        x0, gap = info["head_x"], 0.0
        for k in range(125):
            _, _, term, _, info = e.step([float(c.commanded_length((k + 1) * e.dt))])
            assert not term
            gap = max(gap, abs(e._lengths().sum() - info["setpoint_length"]))
        res.append((gap, info["head_x"] - x0))
        e.close()
    (gap_weak, dx_weak), (gap_ok, dx_ok) = res
    assert gap_weak > 0.01 and gap_ok < 2e-3, res
    assert dx_ok > 0.02 and dx_weak < 0.5 * dx_ok, res


def test_unphysical_speed_flag():
    """The designed triangle gait is never flagged; with the limits lifted, bang-bang
    chatter moves the head faster than the servo could and is."""
    from origami_mj.robots.kresling_crawler.robot import KreslingCrawler

    c = KreslingCrawler(cycle_period=4.0)
    e = gym.make("origami_mj/KreslingCrawler-v0").unwrapped
    e.reset(seed=0)
    flags = [e.step([float(c.commanded_length((k + 1) * e.dt))])[4]["unphysical_speed"]
             for k in range(100)]
    assert not any(flags)
    e.close()
    fast = gym.make("origami_mj/KreslingCrawler-v0", max_speed=5.0, max_force=1e3,
                    speed_flag_factor=2.0 * 0.024 / 5.0).unwrapped  # flag at 48 mm/s
    fast.reset(seed=0)
    lo, hi = fast.action_space.low, fast.action_space.high
    flags = [fast.step(hi if k % 2 else lo)[4]["unphysical_speed"] for k in range(100)]
    assert any(flags)
    fast.close()


@pytest.mark.parametrize("env_id", ["origami_mj/MiuraCrawler-v0"])
def test_rest_angle_rate_limit(env_id):
    """Bang-bang on a ground robot: the rest angles the plugin applies move at most
    max_fold_rate per second (read back from the sim's rest angles)."""
    e = gym.make(env_id, **SMALL[env_id]).unwrapped
    e.reset(seed=0)
    lo, hi = e.action_space.low, e.action_space.high
    sim = e.robot.sim
    rest = [sim.rest_angles()]
    for k in range(10):
        e.step(hi if k % 2 else lo)
        rest.append(sim.rest_angles())
    rate = np.abs(np.diff(rest, axis=0)).max() / e.dt
    # per sample period the rest angle moves at most max_rate * period
    assert rate <= e.fold_limit.max_rate * (1 + 1e-9)
    assert rate > 0.5 * e.fold_limit.max_rate
    e.close()
