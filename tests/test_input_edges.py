"""Bad input at the public edges: a clear error naming the parameter, never a hang,
silent acceptance, unbounded work or a traceback (issue 18's classes, one test each)."""

import math

import numpy as np
import pytest

from origami_mj import cli
from origami_mj.mjcf import ActuatedCreases, Scene, build
from origami_mj.patterns import arc_miura, kresling_segment, miura_ori
from origami_mj.simulation import LatticeSimulation, rest_pattern, rollout_many

from helpers import driven_scene, sheet


def test_check_every_zero_is_refused_not_a_hang():
    p = sheet(3, 3)
    with pytest.raises(ValueError, match=r"check_every=0 is invalid: must be an integer >= 1"):
        LatticeSimulation(build(p, driven_scene(p)), check_every=0)
    sim = LatticeSimulation(build(p, driven_scene(p)))
    for bad in (-1, 2.5, "3", None):
        with pytest.raises((ValueError, TypeError), match="nstep"):
            sim.step(bad)


def test_controls_of_the_wrong_width_or_length_are_refused():
    p = sheet(3, 3)
    sim = LatticeSimulation(build(p, driven_scene(p)))  # one input channel
    t0 = sim.get_state()
    with pytest.raises(ValueError, match=r"controls has shape \(100, 2\): must be \(nstep, 1\)"):
        sim.run(np.zeros((100, 2)))
    with pytest.raises(ValueError, match="controls has shape"):
        sim.run(lambda t: np.column_stack([np.sin(t), np.cos(t)]), nstep=50)
    with pytest.raises(ValueError, match="agree"):
        sim.run(np.zeros((100, 1)), nstep=50)
    with pytest.raises(ValueError, match="non-finite"):
        sim.run(np.full((10, 1), np.nan))
    np.testing.assert_array_equal(sim.get_state(), t0)  # nothing was stepped
    assert sim.run(np.zeros(20)).crease_angles is not None  # (nstep,) for one input is fine
    with pytest.raises(ValueError, match="inputs per step"):
        rollout_many(sim.model, np.zeros((2, 10, 3)))


def test_boolean_masks_are_refused_as_index_arrays():
    p = sheet(3, 3)
    mask = np.zeros(p.n_hinges, dtype=bool)
    mask[p.groups["fold"][:2]] = True
    with pytest.raises(TypeError, match=r"np.flatnonzero"):
        build(p, Scene(sensors=mask))
    with pytest.raises(TypeError, match="boolean"):
        build(p, Scene(actuation=[ActuatedCreases("a", mask)]))
    with pytest.raises(TypeError, match="boolean"):
        build(p, Scene(fixed_axes={"z": np.ones(p.n_nodes, dtype=bool)}))
    # the indices of the same mask work
    build(p, Scene(sensors=np.flatnonzero(mask)))


def test_non_finite_geometry_and_bounds_are_refused():
    p = sheet(3, 3)
    nodes = p.nodes.copy()
    nodes[4, 2] = np.nan
    with pytest.raises(ValueError, match="nodes is invalid"):
        rest_pattern(p, nodes)
    with pytest.raises(ValueError, match=r"nodes has shape"):
        rest_pattern(p, nodes[:-1])
    with pytest.raises(ValueError, match="max_strain=nan"):
        build(p, Scene(max_strain=float("nan")))
    with pytest.raises(ValueError, match="max_excursion"):
        build(p, Scene(max_excursion=-1.0))
    sim = LatticeSimulation(build(p, driven_scene(p)))
    with pytest.raises(ValueError, match="x has shape"):
        sim.set_node_positions(np.zeros((2, 3)))


@pytest.mark.parametrize("make,name", [
    (lambda: miura_ori(5, 5, a=1e300), "a"),
    (lambda: miura_ori(5, 5, b=float("inf")), "b"),
    (lambda: miura_ori(5, 5, sector_angle=float("nan")), "sector_angle"),
    (lambda: miura_ori(5, 5, fold_angle=math.pi / 2), "fold_angle"),
    (lambda: miura_ori(True, 5), "n"),
    (lambda: arc_miura(3, 3, l1=-0.01), "l1"),
    (lambda: kresling_segment(side_length=1e300), "side_length"),
    (lambda: kresling_segment(n_sides=2), "n_sides"),
])
def test_pattern_generators_name_the_bad_parameter(make, name):
    with pytest.raises((ValueError, TypeError), match=rf"^{name}="):
        make()


def test_sizes_that_would_exhaust_memory_are_refused_with_the_estimate():
    with pytest.raises(ValueError, match=r"n=10000, m=10000: a Miura-ori sheet "
                                         r"\(100000000 nodes\) would need about [0-9.]+ GiB"):
        miura_ori(10_000, 10_000)
    with pytest.raises(ValueError, match="GiB"):
        kresling_segment(n_sides=10 ** 9)
    p = sheet(3, 3)
    sim = LatticeSimulation(build(p, driven_scene(p)))
    with pytest.raises(ValueError, match=r"a run of 10000000000 steps would need"):
        sim.run(lambda t: np.sin(t)[:, None], nstep=10 ** 10)


def test_robots_and_reservoir_check_their_arguments():
    from origami_mj.reservoir.reservoir import OrigamiReservoir
    from origami_mj.robots.kresling_crawler.robot import KreslingCrawler

    with pytest.raises(ValueError, match="cycle_period=inf"):
        KreslingCrawler(cycle_period=math.inf)
    with pytest.raises(ValueError, match="max_length"):
        KreslingCrawler(max_length=math.inf)
    crawler = KreslingCrawler()
    with pytest.raises(ValueError, match="cycles=nan"):
        crawler.run(cycles=math.nan)
    with pytest.raises(ValueError, match=r"GiB"):
        crawler.run(cycles=1e9)
    p = sheet(5, 5)
    with pytest.raises(TypeError, match="seed"):
        OrigamiReservoir(p, seed="x")
    with pytest.raises(TypeError, match="input_creases is a boolean array"):
        OrigamiReservoir(p, input_creases=np.ones(p.n_hinges, dtype=bool))
    with pytest.raises(TypeError, match="pattern"):
        OrigamiReservoir(pattern="miura")


def _cli(capsys, *argv):
    """Run the CLI in-process; returns (exit code, stderr lines)."""
    try:
        rc = cli.main(list(argv))
    except SystemExit as exc:  # argparse
        rc = exc.code
    err = capsys.readouterr().err.strip().splitlines()
    return rc, err


@pytest.mark.parametrize("argv,text", [
    (("render", "--seconds", "0"), "--seconds: '0' is invalid"),
    (("render", "--fps", "0"), "--fps: '0' is invalid"),
    (("render", "--fps", "-30"), "--fps: '-30' is invalid"),
    (("render", "--fps", "nan"), "--fps: 'nan' is invalid"),
    (("pattern", "miura", "--rows", "2"), "--rows: '2' is invalid"),
    (("record", "KreslingCrawler-v0", "--width", "0"), "--width: '0' is invalid"),
    (("kresling", "--sides", "x"), "argument --sides: invalid int value: 'x'"),
])
def test_cli_rejects_bad_numbers_in_one_line(capsys, argv, text):
    rc, err = _cli(capsys, *argv)
    assert rc == 2 and len(err) == 1 and text in err[0], err


def test_cli_turns_expected_errors_into_one_line(capsys, tmp_path):
    rc, err = _cli(capsys, "pattern", "miura", "--rows", "10000", "--cols", "10000")
    assert rc == 2 and len(err) == 1 and "GiB" in err[0]
    (tmp_path / "afile").write_text("x")
    for out in (str(tmp_path / "afile" / "m.xml"), str(tmp_path)):
        rc, err = _cli(capsys, "export", "miura", "--out", out)
        assert rc == 1 and len(err) == 1 and err[0].startswith("origami-mj: error: "), err
    rc, err = _cli(capsys, "render", "--xml", str(tmp_path / "missing.xml"),
                   "--out", str(tmp_path / "v.mp4"))
    assert rc == 1 and len(err) == 1 and "missing.xml" in err[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["afile"]  # nothing half-written


def test_cycle_plot_reports_only_the_path_it_wrote(capsys, tmp_path):
    seg = ("--segment", "8,0.030,0.8,0.015", "--segment", "8,0.030,0.6,0.005")
    rc, err = _cli(capsys, "cycle", *seg, "--plot", str(tmp_path))
    assert rc == 1 and len(err) == 1 and "folder" in err[0]
    # what `cycle --plot` reports is the figure function's return: the file written
    from origami_mj.mechanics.figures import fig_actuation_cycle

    written = fig_actuation_cycle(str(tmp_path / "cyc"), quick=True)["path"]
    assert written == str(tmp_path / "cyc.png")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cyc.png"]
