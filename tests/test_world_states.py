"""Batched state copies in C (origami_mj/mjcf/world_states.py, native/world_states.c):
each equals the per-world MuJoCo call or numpy expression it replaces, and a chunk's end
finds exactly the worlds that went non-finite or whose clock was reset."""

import mujoco
import numpy as np
import pytest

from origami_mj.mjcf.world_states import addresses, end_chunk, gather, get_states
from origami_mj.mjcf import build

from conftest import driven_scene, sheet

STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS


def _worlds(n, seed=0):
    p = sheet(4, 4)
    scene = driven_scene(p, sensors=p.groups["fold"])
    models = [build(p, scene).model for _ in range(n)]
    datas = [mujoco.MjData(m) for m in models]
    rng = np.random.default_rng(seed)
    for m, d in zip(models, datas):
        d.qpos[:] = rng.normal(0, 1e-3, m.nq)
        d.qvel[:] = rng.normal(0, 1e-2, m.nv)
        d.ctrl[:] = rng.uniform(-1, 1, m.nu)
        mujoco.mj_step(m, d, 3)  # the plugin's state and the sensors filled in
    return models, datas


def test_get_states_and_gather_equal_the_per_world_calls():
    models, datas = _worlds(4)
    datas[2].warning[1].number = 3  # a warning count to read back
    ns = mujoco.mj_stateSize(models[0], STATE)
    out = np.empty((4, ns))
    get_states(addresses(models), addresses(datas), out, STATE)
    for m, d, row in zip(models, datas, out):
        ref = np.empty(ns)
        mujoco.mj_getState(m, d, ref, STATE)
        assert np.array_equal(row, ref)
    for field in ("qpos", "qvel", "ctrl", "sensordata", "plugin_state", "eq_active"):
        got = gather(datas, field)
        ref = np.stack([getattr(d, field) for d in datas])
        assert got.dtype == ref.dtype and np.array_equal(got, ref), field
    w = gather(datas, "warning")
    assert np.array_equal(w[:, :, 1], np.stack([d.warning.number for d in datas]))
    assert w[2, 1, 1] == 3 and w[:, :, 1].sum() == 3
    # a later list of other worlds (the address cache is per list): their own values
    m2, d2 = _worlds(2, seed=1)
    assert np.array_equal(gather(d2, "qpos"), np.stack([d.qpos for d in d2]))


def test_end_chunk_flags_non_finite_and_reset_worlds_and_writes_only_healthy_ones():
    models, datas = _worlds(5)
    ns = mujoco.mj_stateSize(models[0], STATE)
    ma, da = addresses(models), addresses(datas)
    init = np.empty((5, ns))
    get_states(ma, da, init, STATE)
    final = init.copy()
    final[:, 1:] = init[::-1, 1:]  # the other worlds' states...
    final[:, 0] = init[:, 0] + 0.01  # ...with the clock advanced by 0.01 s
    final[1, 7] = np.nan  # world 1 went non-finite
    final[3, 0] = 0.0  # world 3 was auto-reset (its clock back at 0)
    nsens = models[0].nsensordata
    # strided views, as the stepper passes the last step of rollout's outputs
    big = np.zeros((5, 3, ns))
    big[:, -1] = final
    sens = np.zeros((5, 3, nsens))
    sens[:, -1] = np.arange(5 * nsens).reshape(5, nsens)
    sens[4, -1, 0] = np.inf  # world 4's sensors went non-finite
    ctrl = np.zeros((5, 3, models[0].nu + 2))
    ctrl[:, -1, :models[0].nu] = 0.25
    before = [(d.qpos.copy(), d.sensordata.copy(), d.ctrl.copy()) for d in datas]
    ok = end_chunk(ma, da, init[:, 0], 0.01, 1e-9, big[:, -1], STATE, sens[:, -1],
                   ctrl[:, -1, :models[0].nu])
    assert ok.tolist() == [True, False, True, False, False]
    for w, (m, d) in enumerate(zip(models, datas)):
        if ok[w]:
            got = np.empty(ns)
            mujoco.mj_getState(m, d, got, STATE)
            assert np.array_equal(got, final[w])
            assert np.array_equal(d.sensordata, sens[w, -1])
            assert np.all(d.ctrl == 0.25)
        else:  # left as it was
            assert np.array_equal(d.qpos, before[w][0])
            assert np.array_equal(d.sensordata, before[w][1])
            assert np.array_equal(d.ctrl, before[w][2])


def test_mismatched_sizes_raise():
    models, datas = _worlds(2)
    ns = mujoco.mj_stateSize(models[0], STATE)
    with pytest.raises(ValueError, match="state size"):
        get_states(addresses(models), addresses(datas), np.empty((2, ns - 1)), STATE)
    with pytest.raises(ValueError, match="must be float64"):
        end_chunk(addresses(models), addresses(datas), np.zeros(2), 0.01, 1e-9,
                  np.zeros((2, ns), dtype=np.float32), STATE, np.zeros((2, 3)))
    with pytest.raises(ValueError, match="sizes do not match"):
        end_chunk(addresses(models), addresses(datas), np.zeros(2), 0.0, 1.0,
                  np.zeros((2, ns)), STATE, np.zeros((2, models[0].nsensordata + 1)))
