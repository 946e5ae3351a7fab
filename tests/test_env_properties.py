"""Property tests (Hypothesis) over every env's constructor arguments and the CLI's
numeric options: a working env (finite observations and rewards) or a clear
ValueError/TypeError naming the argument; a CLI run or one error line, never a traceback.

The generators favour what a careless caller passes: NaN, infinities, zero, negatives,
huge numbers, booleans, strings, None. Examples are derandomized (CI is reproducible);
``HYPOTHESIS_EXAMPLES=200`` explores more.
"""

import contextlib
import io
import math
import os

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import origami_mj.envs  # noqa: F401  (registers the envs)
from helpers import env_entry, env_parameters

from origami_mj import cli
from origami_mj.simulation.divergence import DivergenceError

EXAMPLES = int(os.environ.get("HYPOTHESIS_EXAMPLES", 12))
SETTINGS = settings(max_examples=EXAMPLES, deadline=None, derandomize=True,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much,
                                           HealthCheck.function_scoped_fixture])

#: what each env needs to build and step quickly
SMALL = {
    "origami_mj/KreslingCrawler-v0": {},
    "origami_mj/CompliantCrawler-v0": {},
    "origami_mj/MiuraReservoir-v0": {"rows": 5, "cols": 5},
    "origami_mj/MiuraCrawler-v0": {},
    "origami_mj/OrigamiManipulator-v0": {},
    "origami_mj/OrigamiQuadruped-v0": {},
    "origami_mj/OrigamiSheet-v0": {},
}

edgy = st.one_of(
    st.sampled_from([0.0, -0.0, -1.0, 1e-300, 1e300, math.nan, math.inf, -math.inf]),
    st.floats(allow_nan=True, allow_infinity=True),
    st.floats(min_value=1e-3, max_value=10.0),
    st.integers(-3, 10), st.booleans(), st.text(max_size=3), st.none())


def _numeric_arguments(env_id):
    """The constructor's arguments whose default is a number (or None for an optional one)."""
    params = env_parameters(env_entry(env_id))
    return sorted(n for n, p in params.items()
                  if n not in SMALL[env_id]
                  and (isinstance(p.default, (int, float)) and not isinstance(p.default, bool)))


def _finite(x) -> bool:
    return bool(np.all(np.isfinite(np.asarray(x, dtype=float))))


@pytest.mark.parametrize("env_id", sorted(SMALL))
@SETTINGS
@given(data=st.data())
def test_env_arguments_give_a_working_env_or_name_the_argument(env_id, data):
    names = _numeric_arguments(env_id)
    chosen = data.draw(st.lists(st.sampled_from(names), min_size=1, max_size=2, unique=True))
    kwargs = {**SMALL[env_id], **{n: data.draw(edgy, label=n) for n in chosen}}
    try:
        env = gym.make(env_id, **kwargs)
    except (ValueError, TypeError) as exc:
        assert any(n in str(exc) for n in chosen), (kwargs, str(exc))
        return
    except DivergenceError as exc:
        # a robot whose construction simulates (the manipulator settles under its
        # commands) may diverge under a legal but wild material: said, not silent
        assert "diverged" in str(exc), (kwargs, str(exc))
        return
    try:
        obs, _ = env.reset(seed=0)
        assert _finite(obs)
        env.action_space.seed(0)
        for _ in range(2):
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            assert math.isfinite(reward), (kwargs, reward)
            if terminated:
                assert "diverged" in info or "terminated_by" in info
                break
            assert _finite(obs)
    finally:
        env.close()


#: CLI commands with a numeric option to vary, each cheap to run or refused early
CLI_CASES = [
    (["pattern", "miura", "--json", "--rows", "4", "--cols", "4", "--a"], "--a"),
    (["pattern", "miura", "--json", "--rows"], "--rows"),
    (["kresling", "--json", "--side-length"], "--side-length"),
    (["kresling", "--json", "--angle-ratio"], "--angle-ratio"),
    (["cycle", "--segment", "8,0.030,0.8,0.015", "--segment", "8,0.030,0.6,0.005",
      "--json", "--increments"], "--increments"),
    (["robot", "manipulator", "--switch-path", "figure8", "--cue-seconds"], "--cue-seconds"),
    (["crawl", "kresling", "--period"], "--period"),
    (["robot", "quadruped", "--push"], "--push"),
]

cli_values = st.one_of(
    st.sampled_from(["nan", "inf", "-inf", "-1", "0", "1e300", "-0", "", "abc", "1e-300"]),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-10, 10).map(str))


@pytest.mark.parametrize("argv,flag", CLI_CASES, ids=[c[1] for c in CLI_CASES])
@SETTINGS
@given(value=cli_values)
def test_cli_numeric_options_run_or_fail_in_one_line(argv, flag, value):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            # a value the option accepts starts a long run for some commands: parse only
            if argv[0] in ("robot", "crawl"):
                args = cli.build_parser().parse_args([*argv, value])
                check = getattr(args, "check", None)
                rc = 0
                if check is not None:
                    try:
                        check(args)
                    except ValueError as exc:
                        print(f"origami-mj: error: {exc}", file=err)
                        rc = 2
            else:
                rc = cli.main([*argv, value])
        except SystemExit as exc:
            rc = exc.code
    text = err.getvalue()
    assert "Traceback" not in text
    if rc != 0:
        lines = text.strip().splitlines()
        assert len(lines) == 1 and "error" in lines[0], lines
    else:
        assert "NaN" not in out.getvalue() and "Infinity" not in out.getvalue()
