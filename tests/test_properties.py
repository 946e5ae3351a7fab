"""Property-based tests (Hypothesis) over the public entry points.

For any generated input, an entry point either raises ValueError/TypeError naming the
parameter, or returns a finite result whose physical checks hold (and a simulation that
diverges raises DivergenceError with the state restored). Few examples per property and
no deadline, so the suite stays fast; the generators favour the edges (0, negatives,
NaN, inf, huge values, booleans, wrong shapes). Examples are derandomized, so CI is
reproducible; ``HYPOTHESIS_EXAMPLES=500 pytest tests/test_properties.py`` explores more.
"""

import contextlib
import io
import json
import math
import os

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from origami_mj import cli
from origami_mj.atomic import atomic_write_text
from origami_mj.mjcf import ActuatedCreases, Scene, build
from origami_mj.patterns import kresling_segment, miura_ori
from origami_mj.simulation import DivergenceError, LatticeSimulation, rest_pattern
from origami_mj.validation import check_count, check_real

from helpers import sheet

FAST = settings(max_examples=int(os.environ.get("HYPOTHESIS_EXAMPLES", 25)), deadline=None,
                derandomize=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])

#: numbers as a careless caller passes them
edgy_floats = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, -1.0, 1e-300, 1e300, float("nan"), float("inf")]),
    st.floats(min_value=1e-4, max_value=0.1))
edgy_values = st.one_of(edgy_floats, st.integers(-5, 20), st.booleans(), st.text(max_size=3),
                        st.none())


def _names_parameter(exc, *names):
    text = str(exc)
    return any(n in text for n in names)


@FAST
@given(value=edgy_values, lo=st.floats(-10, 10), width=st.floats(0, 10))
def test_check_real_returns_an_in_range_number_or_names_itself(value, lo, width):
    try:
        v = check_real("speed", value, lo, lo + width)
    except (ValueError, TypeError) as exc:
        assert str(exc).startswith("speed=")
    else:
        assert math.isfinite(v) and lo <= v <= lo + width


@FAST
@given(value=edgy_values, minimum=st.integers(-3, 3))
def test_check_count_returns_an_integer_or_names_itself(value, minimum):
    try:
        v = check_count("rows", value, minimum=minimum)
    except (ValueError, TypeError) as exc:
        assert str(exc).startswith("rows=")
    else:
        assert isinstance(v, int) and v >= minimum and not isinstance(v, bool)


def _check_miura(p, n, m, a, b):
    p.validate()
    assert p.n_nodes == n * m and np.all(np.isfinite(p.nodes))
    lengths = p.bar_lengths()
    assert np.all(np.isfinite(lengths)) and np.all(lengths > 0)
    phi = p.fold_angles()
    assert np.all((phi > 0) & (phi < 2 * math.pi))
    # each crease line keeps its length: straight creases a, zig-zag ones b
    np.testing.assert_allclose(lengths[p.hinge_bar[p.groups["a_creases"]]], a, rtol=1e-9)
    np.testing.assert_allclose(lengths[p.hinge_bar[p.groups["b_creases"]]], b, rtol=1e-9)


@FAST
@given(n=st.one_of(st.integers(-2, 9), edgy_values), m=st.integers(-2, 9),
       a=edgy_floats, b=edgy_floats,
       gamma=st.one_of(st.floats(-1.0, 2.0), st.just(math.nan)),
       theta=st.one_of(st.floats(-1.0, 2.0), st.just(math.nan)))
def test_miura_ori_is_valid_or_names_the_bad_parameter(n, m, a, b, gamma, theta):
    try:
        p = miura_ori(n, m, a=a, b=b, sector_angle=gamma, fold_angle=theta)
    except (ValueError, TypeError) as exc:
        assert _names_parameter(exc, "n=", "m=", "a=", "b=", "sector_angle=", "fold_angle=")
        return
    _check_miura(p, n, m, a, b)


@FAST
@given(n=st.integers(3, 8), m=st.integers(3, 8), a=st.floats(1e-3, 1.0),
       b=st.floats(1e-3, 1.0), gamma=st.floats(0.05, 1.5), theta=st.floats(0.0, 1.5))
def test_miura_ori_in_range_is_a_valid_sheet(n, m, a, b, gamma, theta):
    _check_miura(miura_ori(n, m, a=a, b=b, sector_angle=gamma, fold_angle=theta), n, m, a, b)


def _check_kresling(p, sides, side):
    p.validate()
    assert p.n_nodes == 2 * sides
    # the end polygons keep their side length
    x = p.nodes[p.node_sets["ring0"]]
    np.testing.assert_allclose(np.linalg.norm(np.roll(x, -1, axis=0) - x, axis=1), side,
                               rtol=1e-9)


@FAST
@given(sides=st.integers(-1, 12), side=edgy_floats,
       lam=st.one_of(st.floats(-0.5, 1.5), st.just(math.nan)),
       l0=edgy_floats, state=st.sampled_from([0, 1, 2, True]))
def test_kresling_segment_is_valid_or_names_the_bad_parameter(sides, side, lam, l0, state):
    try:
        p = kresling_segment(sides, side, lam, l0, state=state)
    except (ValueError, TypeError) as exc:
        assert _names_parameter(exc, "n_sides=", "side_length=", "lambda_ratio=",
                                "contracted_length=", "state=")
        return
    _check_kresling(p, sides, side)


@FAST
@given(sides=st.integers(3, 12), side=st.floats(1e-3, 0.5), lam=st.floats(0.55, 0.95),
       l0_frac=st.floats(0.05, 0.9))
def test_kresling_segment_in_range_is_valid(sides, side, lam, l0_frac):
    _check_kresling(kresling_segment(sides, side, lam, l0_frac * side, state=1), sides, side)


index_lists = st.one_of(
    st.lists(st.integers(-3, 12), max_size=6),
    st.lists(st.booleans(), min_size=8, max_size=8),
    st.lists(st.floats(-2, 50), max_size=3))


@FAST
@given(mass=edgy_floats, ea=edgy_floats, zeta=edgy_floats, dt=edgy_floats,
       max_strain=edgy_floats, sensors=index_lists, inputs=index_lists,
       weight=st.one_of(st.floats(-4, 4), st.just(math.nan)))
def test_scene_builds_and_steps_or_names_the_bad_parameter(mass, ea, zeta, dt, max_strain,
                                                           sensors, inputs, weight):
    p = sheet(3, 3)  # 8 hinges: the index lists reach past them
    try:
        scene = Scene(node_mass=mass, bar_ea=ea, damping_ratio=zeta, timestep=dt,
                      max_strain=max_strain, sensors=np.asarray(sensors),
                      actuation=[ActuatedCreases("in", np.asarray(inputs), weight)])
        built = build(p, scene)
    except (ValueError, TypeError) as exc:
        assert _names_parameter(exc, "node_mass", "bar_ea", "damping_ratio", "timestep",
                                "max_strain", "sensors", "actuation", "weight")
        return
    sim = LatticeSimulation(built)
    start = sim.get_state()
    try:
        sim.step(20, ctrl=[1.0])
    except DivergenceError as exc:
        assert exc.time >= 0 and (exc.crease is None or 0 <= exc.crease < p.n_hinges)
        assert np.all(np.isfinite(sim.get_state()))  # restored to a good state
        return
    h = sim.health()
    assert h["status"] == 0 and h["max_strain"] <= max_strain
    assert np.all(np.isfinite(sim.node_positions())) and sim.time > start[0]


@FAST
@given(mass=st.floats(1e-3, 0.05), ea=st.floats(100.0, 300.0), zeta=st.floats(0.0, 1.0),
       inputs=st.lists(st.integers(0, 7), min_size=1, max_size=3, unique=True),
       weight=st.floats(-1.0, 1.0), u=st.floats(-5, 5))
def test_stable_scenes_stay_healthy(mass, ea, zeta, inputs, weight, u):
    """Well below the stable step the watch never trips and the
    bars stay within the strain bound. (Table 5.1's hinges on bars of EA = 50 N, half the
    table's, driven by a 1 rad step without damping, strain them by 0.37 at a converged
    step: a physical limit of the bound, so the material range here starts at 100 N.)"""
    p = sheet(3, 3)  # 8 hinges
    # ~1/20 of the stable step: at 0.05 sqrt(m/EA), heavy damping (zeta = 1) already
    # makes RK4 blow up, which the watch rightly reports (found by this test)
    dt = 0.01 * math.sqrt(mass / ea)
    scene = Scene(node_mass=mass, bar_ea=ea, damping_ratio=zeta, timestep=dt,
                  actuation=[ActuatedCreases("in", np.asarray(inputs), weight)])
    sim = LatticeSimulation(build(p, scene))
    sim.step(200, ctrl=[u])
    h = sim.health()
    assert h["status"] == 0 and h["max_strain"] < 0.1
    assert h["max_excursion"] < math.pi
    assert np.all(np.isfinite(sim.node_positions()))


@pytest.fixture(scope="module")
def driven_sim():
    p = sheet(3, 3)
    scene = Scene(actuation=[ActuatedCreases("in", p.groups["fold"][:3], 0.5)],
                  sensors=p.groups["fold"], timestep=2.5e-4)
    return LatticeSimulation(build(p, scene))


@settings(FAST, suppress_health_check=[HealthCheck.function_scoped_fixture,
                                       HealthCheck.too_slow])
@given(rows=st.integers(0, 40), cols=st.integers(0, 3),
       fill=st.one_of(st.floats(-1e3, 1e3), st.sampled_from([np.nan, np.inf, 1e300])))
def test_run_gives_finite_angles_or_a_clear_error(driven_sim, rows, cols, fill):
    sim = driven_sim
    sim.reset()
    before = sim.get_state()
    controls = np.full((rows, cols), fill)
    try:
        rec = sim.run(controls)
    except ValueError as exc:
        assert "controls" in str(exc)
        np.testing.assert_array_equal(sim.get_state(), before)
        return
    except DivergenceError:
        assert np.all(np.isfinite(sim.get_state()))
        return
    assert rows >= 1 and cols == 1 and math.isfinite(fill)
    assert rec.crease_angles.shape == (rows, len(sim.built.scene.sensors))
    assert np.all(np.isfinite(rec.crease_angles))
    # tanh saturates: no input can move a rest angle by more than the weight
    assert np.all(np.abs(sim.rest_angles() - sim.built.params.hinge_rest) <= 0.5 + 1e-12)


@FAST
@given(scale=st.floats(-0.002, 0.002), where=st.integers(0, 15),
       bad=st.sampled_from([None, np.nan, np.inf]))
def test_rest_pattern_accepts_finite_shapes_and_refuses_the_rest(scale, where, bad):
    p = sheet(4, 4)
    nodes = p.nodes.copy()
    nodes[where] += scale
    if bad is not None:
        nodes[where, 0] = bad
        with pytest.raises(ValueError, match="nodes"):
            rest_pattern(p, nodes)
        return
    settled = rest_pattern(p, nodes)
    np.testing.assert_array_equal(settled.nodes, nodes)
    assert np.all(settled.bar_lengths() > 0)


@FAST
@given(rows=st.one_of(st.integers(-3, 12), st.just(10 ** 6)),
       a=st.sampled_from(["0.016", "0", "-1", "nan", "inf", "1e300", "x", "1e-3"]))
@pytest.mark.slow
def test_cli_pattern_prints_counts_or_one_error_line(rows, a):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            rc = cli.main(["pattern", "miura", "--rows", str(rows), "--cols", "4", "--a", a,
                           "--json"])
        except SystemExit as exc:
            rc = exc.code
    if rc == 0:
        counts = json.loads(out.getvalue())
        assert counts["nodes"] == 4 * rows
        assert counts["fold_creases"] + counts["facet_hinges"] > 0
    else:
        lines = err.getvalue().strip().splitlines()
        assert rc == 2 and len(lines) == 1 and "error" in lines[0], lines
        assert "Traceback" not in err.getvalue()


@FAST
@given(text=st.text(max_size=200))
def test_atomic_text_round_trips(tmp_path_factory, text):
    path = tmp_path_factory.mktemp("atomic") / "f.txt"
    if not text:
        with pytest.raises(OSError):
            atomic_write_text(str(path), text)
        assert not path.exists()
        return
    atomic_write_text(str(path), text)
    with open(path, newline="") as f:
        assert f.read() == text
    assert [q.name for q in path.parent.iterdir()] == ["f.txt"]
