"""Per-world env state held as rows of shared arrays (envs/_world_rows.py)."""

import gymnasium as gym
import numpy as np
import pytest

import origami_mj.envs  # noqa: F401
from origami_mj.envs._world_rows import Rows, WorldRow, share_rows


class _Env:
    _u = WorldRow()
    _k = WorldRow(np.int64)

    def __init__(self, k=0, u=(0.0, 0.0)):
        self._k = k
        self._u = np.asarray(u)


def test_a_row_reads_as_a_copy_and_assigning_writes_in_place():
    e = _Env(3, (1.0, 2.0))
    assert e._k == 3 and isinstance(e._k, int)
    u = e._u
    u[0] = 99.0  # a copy: the state is untouched
    assert e._u.tolist() == [1.0, 2.0]
    row = _Env._u.row(e)
    e._u = (5.0, 6.0)
    assert row.tolist() == [5.0, 6.0]  # the same row, written in place
    with pytest.raises(ValueError, match=r"_Env\._u.*\(3,\).*\(2,\)"):
        e._u = np.zeros(3)
    with pytest.raises(AttributeError, match="never set"):
        _Env._u.row(object.__new__(_Env))


def test_shared_rows_keep_values_and_one_table_reads_and_writes_them():
    envs = [_Env(i, (i, -i)) for i in range(5)]
    share_rows(envs)
    assert [e._k for e in envs] == [0, 1, 2, 3, 4]
    assert [e._u.tolist() for e in envs] == [[i, -i] for i in range(5)]
    rows = Rows.of(envs, "_u")
    assert rows.index is None and rows.table.shape == (5, 2)
    rows.set(np.arange(10.0).reshape(5, 2))
    assert envs[3]._u.tolist() == [6.0, 7.0]
    # a subset, out of order: rows picked by index, writes land on those envs only
    sub = Rows.of([envs[4], envs[1]], "_k")
    assert sub.get().tolist() == [4, 1]
    sub.set(np.array([40, 10]))
    assert [e._k for e in envs] == [0, 10, 2, 3, 40]
    sub.set(np.array([7]), run=np.array([1]))
    assert envs[1]._k == 7 and envs[4]._k == 40
    # an env's own assignment shows in the table
    envs[2]._k = -2
    assert Rows.of(envs, "_k").get().tolist() == [0, 7, -2, 3, 40]


def test_rows_of_envs_made_apart_are_read_and_written_one_by_one():
    envs = [_Env(1), _Env(2)]
    rows = Rows.of(envs, "_k")
    assert rows.get().tolist() == [1, 2]
    rows.set(np.array([5, 6]))
    assert [e._k for e in envs] == [5, 6]
    rows.set(np.array([9]), run=np.array([0]))
    assert [e._k for e in envs] == [9, 6]


@pytest.mark.parametrize("env_id,row", [("origami_mj/MiuraReservoir-v0", "_k"),
                                        ("origami_mj/KreslingCrawler-v0", "_prev")])
@pytest.mark.slow
def test_a_vector_envs_worlds_share_their_rows_through_steps_and_resets(env_id, row):
    """The reservoir's step count and the crawler's last command: one table for the
    worlds, written by their steps and by one world's reset alone."""
    v = gym.make_vec(env_id, num_envs=3, vectorization_mode="vector_entry_point", nthread=0)
    venv = v.unwrapped
    v.reset(seed=0)
    acts = np.stack([v.single_action_space.sample() for _ in range(3)])
    for _ in range(2):
        v.step(acts)
    envs = venv.envs
    table = Rows.of(envs, row)
    assert table.index is None  # one table for the three worlds
    before = table.table.copy()
    assert [getattr(e, row) for e in envs] == before.tolist()
    envs[1].reset(seed=5)
    after = table.table.copy()
    assert after[0] == before[0] and after[2] == before[2] and after[1] != before[1]
    v.step(acts)
    assert [getattr(e, row) for e in envs] == table.table.tolist()
    v.close()
