"""Figure 3.5 gait-length sweep: physics at a few points, resumable JSON lines, plots."""

import json
import math

import numpy as np
import pytest

from origami_mj.mechanics import gait_sweep as gs

N_INC = 100


@pytest.mark.slow
def test_gait_rises_with_lambda_II_and_equal_ratios_fail():
    lo = gs.gait_point(0.8, 0.55, 0.015, n_increments=N_INC)
    hi = gs.gait_point(0.8, 0.7, 0.015, n_increments=N_INC)
    assert lo["mode"] == hi["mode"] == "ok"
    # Section 3.4.3: at fixed lambda_I the normalized gait increases with lambda_II
    assert hi["normalized_gait_length"] > lo["normalized_gait_length"] + 0.3
    # normalized by l_t,min = 2 L0
    assert hi["normalized_gait_length"] == pytest.approx(hi["gait_length"] / 0.030)
    assert 1.5 < hi["normalized_gait_length"] < 2.0  # 1.77 with this model
    # case (iii): lambda_I = lambda_II
    assert gs.gait_point(0.8, 0.8, 0.015, n_increments=60)["mode"] == "equal_angle_ratios"


def test_failure_modes_fewer_jumps_and_monostable():
    # nearly equal, strongly bistable segments with small L0: no jump while stretching
    r = gs.gait_point(0.95, 0.9, 0.005, n_increments=N_INC)
    assert r["mode"] == "fewer_than_two_jumps"
    assert min(r["stretch_jumps"], r["compress_jumps"]) == 0
    assert math.isnan(r["gait_length"])
    # lambda < 0.5 below L0* (Eq. 3.12) has no second stable state
    assert gs.gait_point(0.6, 0.3, 0.015)["mode"] == "monostable"


def _fake_point(calls):
    def f(a, b, c, *, n_sides, side_length, n_increments):
        calls.append((a, b, c))
        return {"key": gs.sweep_key(n_sides, side_length, a, b, c, n_increments),
                "lambda_I": a, "lambda_II": b, "L0": c, "mode": "ok" if a > b else
                "equal_angle_ratios", "normalized_gait_length": a + b if a > b else float("nan"),
                "gait_length": 0.0, "stretch_jumps": 1, "compress_jumps": 1}
    return f


def test_sweep_writes_each_result_and_resumes(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr(gs, "gait_point", _fake_point(calls))
    path = tmp_path / "sweep.jsonl"
    lI, lII, L0 = [0.7, 0.9], [0.6, 0.7], [0.01, 0.02]
    recs = gs.gait_sweep(lI, lII, L0, str(path), progress=False)
    assert len(recs) == len(calls) == 2 * 4  # only lambda_I >= lambda_II: 4 per L0
    lines = path.read_text().splitlines()
    assert len(lines) == 8 and all(json.loads(l)["key"] for l in lines)
    # simulate an interruption: drop two records and leave a half-written line
    path.write_text("\n".join(lines[:6]) + "\n" + lines[6][:20])
    calls.clear()
    recs2 = gs.gait_sweep(lI, lII, L0, str(path), progress=True)
    assert len(calls) == 2  # only the missing points are recomputed
    assert [r["key"] for r in recs2] == [r["key"] for r in recs]
    calls.clear()
    gs.gait_sweep(lI, lII, L0, str(path), progress=False)
    assert calls == []  # complete: nothing to do
    g, code = gs.gait_grid(recs2, lI, lII, 0.01)
    assert g[1, 0] == pytest.approx(1.5) and np.isnan(g[0, 1])  # (0.7, 0.7): equal
    assert code[0, 1] == gs.FAILURE_MODES.index("equal_angle_ratios")
    png = tmp_path / "maps.png"
    gs.plot_gait_maps(recs2, lI, lII, L0, str(png))
    assert png.stat().st_size > 1000


def test_invalid_inputs(tmp_path):
    with pytest.raises(ValueError, match="lambda_I_values"):
        gs.gait_sweep([1.2], [0.6], [0.01], str(tmp_path / "x.jsonl"))
    with pytest.raises(ValueError, match="L0_values"):
        gs.gait_sweep([0.8], [0.6], [-0.01], str(tmp_path / "x.jsonl"))
    with pytest.raises(ValueError, match="lambda_I"):
        gs.gait_point(0.6, 0.8, 0.01)
    with pytest.raises(ValueError, match="side_length|angle_ratio"):
        gs.gait_point(0.8, 0.6, 0.01, side_length=-0.03)
