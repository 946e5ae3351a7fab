"""N worlds in one C call (origami_mj/simulation/world_states.py, native/world_states.c and
step_worlds.c): the copies equal the per-world MuJoCo call or numpy expression they
replace, stepping in place equals ``mujoco.rollout``, and a chunk finds exactly the
worlds that went non-finite or whose clock was reset."""

import mujoco
import numpy as np
import pytest

from origami_mj.simulation.world_states import (WorldPool, addresses, gather, get_states,
                                          output_table, scatter, step_worlds)
from origami_mj.mjcf import build

from helpers import driven_scene, sheet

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
    # rows of a field: only those are read
    assert np.array_equal(gather(datas, "sensordata", 2, 5),
                          np.stack([d.sensordata[2:5] for d in datas]))
    w = gather(datas, "warning")
    assert np.array_equal(w[:, :, 1], np.stack([d.warning.number for d in datas]))
    assert w[2, 1, 1] == 3 and w[:, :, 1].sum() == 3
    # a later list of other worlds (the address cache is per list): their own values
    m2, d2 = _worlds(2, seed=1)
    assert np.array_equal(gather(d2, "qpos"), np.stack([d.qpos for d in d2]))


def test_scatter_writes_each_worlds_row_and_checks_the_shape():
    models, datas = _worlds(3)
    eq = np.array([[1], [0], [1]], dtype=np.uint8)[:, :0]  # the sheet has no equality
    scatter(datas, "eq_active", eq)  # zero columns: nothing to write, no error
    q = np.random.default_rng(5).normal(0, 1e-3, (3, models[0].nq))
    scatter(datas, "qpos", q)
    for d, row in zip(datas, q):
        assert np.array_equal(d.qpos, row)
    rows = np.arange(3 * 2, dtype=float).reshape(3, 2)
    scatter(datas, "qvel", rows, 1, 3)  # rows 1:3 only
    assert np.array_equal(gather(datas, "qvel", 1, 3), rows)
    assert np.array_equal(gather(datas, "qpos"), q)  # the other fields untouched
    with pytest.raises(ValueError, match="must be"):
        scatter(datas, "qpos", q[:2])
    with pytest.raises(ValueError, match="warning"):
        scatter(datas, "warning", np.zeros((3, 8, 2), dtype=np.int32))


def _states(models, datas, spec=STATE):
    out = np.empty((len(models), mujoco.mj_stateSize(models[0], spec)))
    get_states(addresses(models), addresses(datas), out, spec)
    return out


@pytest.mark.parametrize("nthread", [0, 2])
def test_step_worlds_equals_rollout_bit_for_bit(nthread):
    """Each world stepped in place equals ``mujoco.rollout`` from the same state under the
    same controls (zero warm start): final state, last sensors and controls; a broadcast
    control view (every step the same row) reads as its materialised copy."""
    from mujoco import rollout

    models, datas = _worlds(5)
    init = _states(models, datas)
    rng = np.random.default_rng(3)
    nstep, nu = 7, models[0].nu
    ctrl = rng.uniform(-1, 1, (5, nstep, nu))
    held = np.broadcast_to(rng.uniform(-1, 1, (5, 1, nu)), (5, nstep, nu))
    pool = WorldPool(models[0], 5, nthread) if nthread else None
    for u in (ctrl, held):
        state, sens = rollout.rollout(models, [mujoco.MjData(models[0])], init,
                                      np.ascontiguousarray(u), nstep=nstep,
                                      initial_warmstart=np.zeros((5, models[0].nv)))
        ok = step_worlds(pool, addresses(models), addresses(datas), u,
                         int(mujoco.mjtState.mjSTATE_CTRL))
        assert ok.all()
        assert np.array_equal(_states(models, datas), state[:, -1])
        assert np.array_equal(np.stack([d.sensordata for d in datas]), sens[:, -1])
        assert np.array_equal(np.stack([d.ctrl for d in datas]), u[:, -1])
        init = state[:, -1].copy()
    # the fields copied out after each world's chunk equal what gather reads afterwards
    fields = (("qpos", 0, None), ("sensordata", 1, 4), ("plugin_state", 2, 3),
              ("warning", 0, None))
    ok, out = step_worlds(pool, addresses(models), addresses(datas), ctrl,
                          int(mujoco.mjtState.mjSTATE_CTRL), output_table(datas, fields))
    assert ok.all() and list(out) == list(fields)
    for f in fields:
        assert np.array_equal(out[f], gather(datas, *f)), f
    if pool is not None:
        pool.close()


@pytest.mark.parametrize("nthread", [0, 2])
def test_step_worlds_flags_non_finite_and_reset_worlds(nthread):
    """A world whose state goes NaN, that raises MuJoCo's bad-value warning (the builder
    disables the auto-reset) or that MuJoCo auto-resets (its model re-enables it: the
    clock goes back to 0 and stepping stops there) is not ok, the warning counted in its
    own data; the other worlds step on untouched by them."""
    models, datas = _worlds(4)
    ref_models, ref_datas = _worlds(4)
    datas[1].qpos[0] = np.nan
    datas[2].qvel[0] = 1e12  # past mjMAXVAL: mj_checkVel warns
    datas[3].qvel[0] = 1e12  # and resets this world
    models[3].opt.disableflags &= ~int(mujoco.mjtDisableBit.mjDSBL_AUTORESET)
    t0 = datas[0].time
    pool = WorldPool(models[0], 4, nthread) if nthread else None
    u = np.zeros((4, 5, models[0].nu))
    spec = int(mujoco.mjtState.mjSTATE_CTRL)
    ok = step_worlds(pool, addresses(models), addresses(datas), u, spec)
    assert ok.tolist() == [True, False, False, False]
    dt = models[0].opt.timestep
    assert datas[3].time == pytest.approx(dt)  # reset to 0, one step, then stopped
    assert datas[2].time == pytest.approx(t0 + 5 * dt)  # not reset: stepped on
    for w in (2, 3):
        assert datas[w].warning[mujoco.mjtWarning.mjWARN_BADQVEL].number > 0
    assert datas[0].time == pytest.approx(t0 + 5 * dt)
    step_worlds(None, addresses(ref_models), addresses(ref_datas), u, spec)
    assert np.array_equal(datas[0].qpos, ref_datas[0].qpos)
    if pool is not None:
        pool.close()


def test_mismatched_sizes_raise():
    models, datas = _worlds(2)
    ns = mujoco.mj_stateSize(models[0], STATE)
    with pytest.raises(ValueError, match="state size"):
        get_states(addresses(models), addresses(datas), np.empty((2, ns - 1)), STATE)
    spec = int(mujoco.mjtState.mjSTATE_CTRL)
    with pytest.raises(ValueError, match="control size"):
        step_worlds(None, addresses(models), addresses(datas),
                    np.zeros((2, 3, models[0].nu + 1)), spec)
    with pytest.raises(ValueError, match="must agree"):
        step_worlds(None, addresses(models), addresses(datas),
                    np.zeros((3, 3, models[0].nu)), spec)
    pool = WorldPool(models[0], 1, 2)
    with pytest.raises(ValueError, match="exceed the pool"):
        step_worlds(pool, addresses(models), addresses(datas),
                    np.zeros((2, 3, models[0].nu)), spec)
    pool.close()
