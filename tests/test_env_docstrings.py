"""Every registered env's class docstring follows Gymnasium's MuJoCo envs: the eight
sections in order, and an Arguments table that names every constructor argument."""

import inspect
import re

import gymnasium as gym
import pytest

import origami_mj.envs  # noqa: F401 (registers the envs)
from helpers import env_entry, env_parameters

ENV_IDS = sorted(i for i in gym.registry if i.startswith("origami_mj/"))

SECTIONS = ("Description", "Action Space", "Observation Space", "Rewards", "Starting State",
            "Episode End", "Arguments", "Version History")

# a table row's first cell: ``name`` or name (a header or separator row is skipped below)
ROW = re.compile(r"^\s*\|\s*(?:``(?P<quoted>[^`|]+)``|(?P<bare>[^|`\s][^|]*?))\s*\|")


def env_class(env_id: str):
    return env_entry(env_id)


def section(doc: str, heading: str) -> str:
    """The text of ``## heading`` up to the next ``## `` heading."""
    m = re.search(rf"^\s*## {re.escape(heading)}\s*$(.*?)(?=^\s*## |\Z)", doc, re.M | re.S)
    assert m, f"no '## {heading}' section"
    return m.group(1)


def table_names(text: str) -> set[str]:
    names = set()
    for line in text.splitlines():
        m = ROW.match(line)
        if m and not re.fullmatch(r":?-+:?", (m.group("bare") or "").strip()):
            names.add((m.group("quoted") or m.group("bare")).strip())
    return names


def init_parameters(cls) -> list[str]:
    """The entry point's named arguments (a function's: its own and its env classes')."""
    return list(env_parameters(cls))


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_docstring_has_the_sections_in_order(env_id):
    doc = inspect.getdoc(env_class(env_id))
    headings = re.findall(r"^## (.+?)\s*$", doc, re.M)
    assert tuple(headings) == SECTIONS, f"{env_id}: sections {headings}"


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_arguments_table_names_every_constructor_argument(env_id):
    cls = env_class(env_id)
    params = init_parameters(cls)
    assert params, f"{env_id}: found no constructor arguments (a wrapped __init__?)"
    names = table_names(section(inspect.getdoc(cls), "Arguments"))
    missing = [p for p in params if p not in names]
    assert not missing, f"{env_id}: Arguments table lacks {missing}"


def test_the_table_parser_reads_both_row_forms_and_skips_headers():
    text = "| name | type |\n|---|---|\n| ``a_b`` | int |\n| c | float |\nprose | x |"
    assert table_names(text) == {"name", "a_b", "c"}


def test_the_seven_envs_are_checked():
    assert len(ENV_IDS) == 7, ENV_IDS
