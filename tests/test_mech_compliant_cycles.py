"""Chapter 4 / Figure 4.2: Cycle-1 (forward) and Cycle-2 (backward) of the nearest designs."""

import numpy as np
import pytest

from origami_mj.mechanics.compliant import (
    CYCLE_DESIGNS, module_paths, reversal_cycle, table_4_1_module)

N_INC = 80


def _seed(paths, direction, pick):
    p = paths.stretch if direction == "stretch" else paths.compress
    L = np.c_[p.lengths[:, 0] + p.lengths[:, 1], p.lengths[:, 2]]
    big = [j for j in p.jumps if np.abs(L[j] - L[j - 1]).max() > 3e-3]
    j = pick(big, L)
    return p.lengths[j], p.total_length[j]


@pytest.mark.slow
def test_cycle_1_forward():
    mod = table_4_1_module(**CYCLE_DESIGNS["cycle_1_forward"])
    P = module_paths(mod, N_INC)
    # seed: the stretch jump b -> c (Segment I extends)
    x, lt = _seed(P, "stretch", lambda big, L: [j for j in big if L[j, 0] > L[j - 1, 0]][0])
    cyc = reversal_cycle(mod, x, lt, "compress", N_INC)
    assert cyc.closed and cyc.direction == "forward"
    s, c = cyc.stretch_jump, cyc.compress_jump
    # b -> c: Segment I jumps to a large length, Segment II to fully contracted (~58 mm)
    assert s["after"][0] - s["before"][0] > 0.025
    assert s["after"][1] == pytest.approx(mod.bistable.stable_lengths()[0], abs=1.5e-3)
    # i -> j: Segment I to fully contracted (~42 mm), Segment II extends
    assert c["after"][0] == pytest.approx(mod.tristable.stable_lengths()[0], abs=1.5e-3)
    assert c["after"][1] > c["before"][1] + 0.005
    assert cyc.gait_length == pytest.approx(0.040, abs=0.002)  # 40 mm with this model


@pytest.mark.slow
def test_cycle_2_backward():
    mod = table_4_1_module(**CYCLE_DESIGNS["cycle_2_backward"])
    P = module_paths(mod, N_INC)
    # seed: the compress jump g -> h (Segment I extends, Segment II contracts)
    x, lt = _seed(P, "compress", lambda big, L: [j for j in big if L[j, 0] > L[j - 1, 0]][0])
    cyc = reversal_cycle(mod, x, lt, "stretch", N_INC)
    assert cyc.closed and cyc.direction == "backward"
    s, c = cyc.stretch_jump, cyc.compress_jump
    # d -> e: Segment I contracts to a semi-contracted length, Segment II extends
    assert s["after"][0] < s["before"][0] and s["after"][1] > s["before"][1]
    assert mod.tristable.stable_lengths()[0] + 0.02 < s["after"][0]  # not fully contracted
    # g -> h: Segment I extends, Segment II to fully contracted
    assert c["after"][0] > c["before"][0] + 0.008
    assert c["after"][1] == pytest.approx(mod.bistable.stable_lengths()[0], abs=1.5e-3)
    assert cyc.gait_length == pytest.approx(0.0255, abs=0.002)  # 25.5 mm with this model
