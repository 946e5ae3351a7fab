"""The reservoir robots' envs spell out their robot's arguments (Gymnasium's Ant style):
each is one the robot takes, and an env made with every default builds the very model the
robot class builds with its own defaults, so the env's copies of the defaults cannot drift
from the robot's."""

import dataclasses
import inspect
import os

import mujoco
import pytest

from envs.manipulator import OrigamiManipulatorEnv
from envs.miura_crawler import ENV_FRICTION_CONE, ENV_TIMESTEP, MiuraCrawlerEnv
from envs.origami_sheet import OrigamiSheetCrawlEnv, OrigamiSheetFoldEnv
from envs.quadruped import OrigamiQuadrupedEnv
from origami_mj.mjcf.scene import Scene
from origami_mj.patterns.square_twist import square_twist_fold
from origami_mj.patterns.pattern_source import as_pattern
from origami_mj.robots.manipulator.robot import OrigamiManipulator
from origami_mj.robots.miura_crawler.robot import MiuraCrawler
from origami_mj.robots.quadruped.robot import OrigamiQuadruped
from origami_mj.robots.reservoir_robot import ReservoirRobot
from origami_mj.robots.sheet import SheetRobot

#: env class -> (the robot class, its first argument in the env's signature)
ENVS = {MiuraCrawlerEnv: (MiuraCrawler, "frequency"),
        OrigamiQuadrupedEnv: (OrigamiQuadruped, "gait"),
        OrigamiManipulatorEnv: (OrigamiManipulator, "columns"),
        OrigamiSheetFoldEnv: (SheetRobot, "sensors"),
        OrigamiSheetCrawlEnv: (SheetRobot, "sensors")}


def _names(fn) -> list[str]:
    """The named (not * or **) arguments of ``fn``, ``self`` aside."""
    return [p.name for p in inspect.signature(fn).parameters.values()
            if p.name != "self" and p.kind in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD)]


def _robot_arguments(env_cls) -> list[str]:
    names = _names(env_cls.__init__)
    first = ENVS[env_cls][1]
    return names[names.index(first):]


@pytest.mark.parametrize("env_cls", list(ENVS), ids=lambda c: c.__name__)
def test_every_robot_argument_is_one_the_robot_takes(env_cls):
    robot_cls = ENVS[env_cls][0]
    # the robot's, ReservoirRobot's, and the Scene fields those pass on (``**scene_kwargs``)
    takes = (set(_names(robot_cls.__init__)) | set(_names(ReservoirRobot.__init__))
             | {f.name for f in dataclasses.fields(Scene)})
    listed = _robot_arguments(env_cls)
    assert len(listed) >= 13, listed
    assert not set(listed) - takes, set(listed) - takes
    assert inspect.signature(env_cls.__init__).parameters["scene_kwargs"].kind is \
        inspect.Parameter.VAR_KEYWORD


def _model_text(model, tmp_path, name) -> str:
    path = os.path.join(tmp_path, name)
    mujoco.mj_printModel(model, path)
    with open(path) as f:
        return f.read()


#: where an env's default deliberately differs from its robot's (each stated in the env's
#: Arguments table): the robot is built with these for the comparison
ENV_DEFAULTS = {MiuraCrawlerEnv: {"timestep": ENV_TIMESTEP, "friction_cone": ENV_FRICTION_CONE}}


def _bare(env_cls):
    robot_cls = ENVS[env_cls][0]
    if robot_cls is SheetRobot:
        return SheetRobot(as_pattern(square_twist_fold(), name="pattern"),
                          ground=env_cls is OrigamiSheetCrawlEnv)
    return robot_cls(**ENV_DEFAULTS.get(env_cls, {}))


@pytest.mark.parametrize("env_cls", list(ENVS), ids=lambda c: c.__name__)
def test_the_env_defaults_build_the_robot_defaults_model(env_cls, tmp_path):
    env = env_cls()
    bare = _bare(env_cls)
    # the one thing the env sets on the model: its strain bound, checked by the plugin
    bare.model.numeric("origami_max_strain").data[0] = env.max_strain
    assert _model_text(env.robot.model, tmp_path, "env.txt") == \
        _model_text(bare.model, tmp_path, "robot.txt")
    assert list(env.robot.sensors) == list(bare.sensors)
    env.close()
