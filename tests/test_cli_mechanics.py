"""``origami-mj kresling | cycle | figures``: JSON agrees with the library and the text."""

import json
import math

import numpy as np
import pytest

from origami_mj.cli import main
from origami_mj.mechanics.equilibrium_path import actuation_cycle, stretch_and_compress
from origami_mj.mechanics.kresling_energy import TABLE_3_1, KreslingSegment

T31 = ["--segment", "8,0.030,0.8,0.015", "--segment", "8,0.030,0.6,0.005"]


def _json(capsys, argv):
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out)


def test_kresling_json_matches_library_and_eq_3_9_closed_form(capsys):
    out = _json(capsys, ["kresling", "--sides", "8", "--side-length", "0.030",
                         "--angle-ratio", "0.8", "--l0", "0.015", "--json"])
    seg = KreslingSegment(8, 0.030, 0.8, 0.015)
    assert out["bistable"] is True
    assert out["stable_lengths"] == pytest.approx(list(seg.stable_lengths), rel=1e-12)
    assert out["energy_barrier"] == pytest.approx(seg.energy_barrier()[1], rel=1e-9)
    # state (1) by hand: l1^2 = L0^2 - 2R^2 (cos 2 lambda gamma + cos(2 lambda gamma + 2 phi))
    phi = math.pi / 8
    r = 0.030 / (2 * math.sin(phi))
    a0 = 2 * 0.8 * (math.pi / 2 - phi)
    l1 = math.sqrt(0.015 ** 2 - 2 * r * r * (math.cos(a0) + math.cos(a0 + 2 * phi)))
    assert out["stable_lengths"] == pytest.approx([0.015, l1], rel=1e-9)
    # both states are strain-free (E = 0) and the barrier lies between them
    assert seg.energy(np.array(out["stable_lengths"])) == pytest.approx([0, 0], abs=1e-20)
    assert 0.015 < out["barrier_length"] < l1 and out["energy_barrier"] > 0


def test_kresling_monostable_segment(capsys):
    # lambda < 1/2 and L0 below L0* of Eq. 3.12: no state (1)
    seg = KreslingSegment(8, 0.030, 0.3, 0.001)
    assert seg.critical_contracted_length > 0.001
    out = _json(capsys, ["kresling", "--angle-ratio", "0.3", "--l0", "0.001", "--json"])
    assert out["bistable"] is False and out["classification"] == "monostable"
    assert out["stable_lengths"] == [0.001] and out["energy_barrier"] == 0.0
    assert out["barrier_length"] is None  # NaN is not JSON
    # above L0* the same lambda is bistable
    above = _json(capsys, ["kresling", "--angle-ratio", "0.3", "--l0",
                           str(1.2 * seg.critical_contracted_length), "--json"])
    assert above["bistable"] is True and len(above["stable_lengths"]) == 2


@pytest.mark.parametrize("argv, name", [
    (["kresling", "--angle-ratio", "1.2"], "angle_ratio"),
    (["kresling", "--angle-ratio", "0"], "angle_ratio"),
    (["kresling", "--sides", "2"], "n_sides"),
    (["kresling", "--side-length", "0"], "side_length"),
    (["kresling", "--side-length", "-0.03"], "side_length"),
    (["kresling", "--l0", "-0.01"], ""),
    (["cycle", "--segment", "8,0.030,0.8,0.015"], "--segment"),
    (["cycle", "--segment", "8,0.030,0.8"], "--segment"),
    (["cycle", "--segment", "8,0.030,0.8,0.015", "--segment", "8,0.030,0.3,0.001"], "monostable"),
    (["cycle", "--segment", "8,0.030,1.5,0.015", "--segment", "8,0.030,0.6,0.005"], "angle_ratio"),
])
def test_bad_input_exit_2_with_message(capsys, argv, name):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("origami-mj: error: ") and name in err


def test_cycle_table_3_1_module_jumps_and_gait(capsys):
    out = _json(capsys, ["cycle", *T31, "--increments", "200", "--json"])
    I, II = TABLE_3_1["I"], TABLE_3_1["II"]
    up, down = stretch_and_compress([I, II], 200)
    cyc = actuation_cycle(up, down)
    assert out["gait_length"] == pytest.approx(cyc.gait_length, rel=1e-12)
    # Section 3.3: one jump while stretching (c -> d), one while compressing (f -> g)
    dirs = [j["direction"] for j in out["jumps"]]
    assert dirs == ["stretch", "compress"] and out["cycle_valid"] is True
    s, c = out["jumps"]
    dl = (out["total_length_range"][1] - out["total_length_range"][0]) / 200
    for j in (s, c):
        # a jump happens at (almost) constant total length: the segments trade length
        assert abs(sum(j["before"]) - j["total_length"]) <= dl
        assert abs(sum(j["after"]) - j["total_length"]) <= dl
        assert max(abs(a - b) for a, b in zip(j["after"], j["before"])) > 20 * dl
    # c -> d: Segment I reaches its fully-extended state, Segment II contracts
    assert s["after"][0] == pytest.approx(I.extended_length, rel=0.02)
    assert s["after"][1] < s["before"][1] - 0.01
    # f -> g: Segment I returns to its fully-contracted state, Segment II extends
    assert c["after"][0] == pytest.approx(I.contracted_length, rel=0.2)
    assert c["after"][1] > c["before"][1] + 0.01
    # the stretching jump comes at the larger total length: positive gait
    assert s["total_length"] > c["total_length"]
    assert out["gait_length"] == pytest.approx(s["total_length"] - c["total_length"], rel=1e-9)
    # the idealised analysis over-predicts the 22 mm averaged in the experiment (Table 3.3)
    assert 0.022 < out["gait_length"] < out["total_length_range"][1] - out["total_length_range"][0]


@pytest.mark.slow
def test_figures_command_writes_every_png(tmp_path, capsys):
    from origami_mj.mechanics.figures import FIGURES

    # (no wall-time bound: the project keeps timings out of unit tests, see docs/lab-log.md)
    assert main(["figures", "--out", str(tmp_path), "--quick"]) == 0
    printed = capsys.readouterr().out.split()
    for name in FIGURES:
        f = tmp_path / name
        assert str(f) in printed
        assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and f.stat().st_size > 5000
    assert len(list(tmp_path.glob("*.png"))) == 8
    blocker = tmp_path / "a_file"
    blocker.write_text("x")
    assert main(["figures", "--out", str(blocker), "--quick"]) == 2
    assert "out_dir" in capsys.readouterr().err
