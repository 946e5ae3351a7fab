"""origami_mj.mechanics.figures: each figure's plotted numbers carry the physics."""

import math

import numpy as np
import pytest

from origami_mj.mechanics import figures
from origami_mj.mechanics.fluidic_free_stroke import TABLE_2_1


def _png(path):
    assert path.read_bytes()[:4] == b"\x89PNG"


def test_miura_kinematics_locks_at_45_deg(tmp_path):
    out = figures.fig_miura_kinematics(tmp_path / "m.png", quick=True)
    _png(tmp_path / "m.png")
    assert out["fold_angle_of_max_volume"] == pytest.approx(math.pi / 4, abs=1e-12)
    # V = A L = 2 n a^2 b sin^2(gamma) sin(2 theta) at the lock, n = 3
    assert out["max_volume"] == pytest.approx(6 * 0.031 ** 2 * 0.025 * 0.75, rel=1e-12)


def test_free_stroke_figure_monotone_and_bounded_by_locking(tmp_path):
    out = figures.fig_free_stroke(tmp_path / "s.png", quick=True)
    _png(tmp_path / "s.png")
    for name, mod in TABLE_2_1.items():
        s = np.array(out[name])
        assert s[0] == 0.0 and np.all(np.diff(s) > 0)
        assert s[-1] < mod.max_free_stroke()
    smax = np.array(out["max_free_stroke"])
    assert np.all(smax > 0)
    assert np.all(np.diff(smax, axis=1) > 0)  # more folded rest state: larger locking stroke


def test_block_force_deformation_figure_non_uniformity(tmp_path):
    out = figures.fig_block_force_deformation(tmp_path / "d.png", quick=True)
    _png(tmp_path / "d.png")
    assert out["80"]["nonuniformity"] > 3 * out["55"]["nonuniformity"]
    for key in ("55", "68", "80"):
        st = np.array(out[key]["cell_strain"])
        assert st.min() < 0 < st.max()  # some cells contract, others extend


def test_kresling_energy_figure_states(tmp_path):
    out = figures.fig_kresling_energy(tmp_path / "k.png", quick=True)
    _png(tmp_path / "k.png")
    assert len(out["0.5"]["stable_lengths"]) == 1 and out["0.5"]["energy_barrier"] == 0.0
    bars = [out[k]["energy_barrier"] for k in ("0.6", "0.7", "0.8", "0.9")]
    assert all(b > 0 for b in bars) and all(x < y for x, y in zip(bars, bars[1:]))


def test_write_all_rejects_a_file_as_folder(tmp_path):
    f = tmp_path / "x.png"
    f.write_text("")
    with pytest.raises(ValueError, match="out_dir"):
        figures.write_all(str(f), quick=True)
