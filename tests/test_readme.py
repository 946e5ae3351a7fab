"""The README's Python example runs as written."""

import os
import re
import sys


def test_readme_python_example_runs():
    path = os.path.join(os.path.dirname(__file__), "..", "README.md")
    with open(path) as f:
        blocks = re.findall(r"```python\n(.*?)```", f.read(), re.S)
    assert blocks
    namespace: dict = {}
    exec(compile(blocks[0], "README.md", "exec"), namespace)  # noqa: S102
    assert namespace["rec"].crease_angles.shape == (4000, 112)


def _readme_numbers():
    import importlib.util

    path = os.path.join(os.path.dirname(__file__), "..", "benchmarks", "readme_numbers.py")
    spec = importlib.util.spec_from_file_location("readme_numbers", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules["readme_numbers"] = mod  # dataclasses look their module up there
    spec.loader.exec_module(mod)
    return mod


def _text(mod, claim) -> str:
    with open(mod.doc_of(claim)) as f:
        return f.read()


def test_every_readme_number_claim_finds_its_sentence():
    """benchmarks/readme_numbers.py regenerates these numbers, in the README or the docs
    page each moved to; each sentence must stay findable (exactly once) so that the script
    can check and rewrite it."""
    mod = _readme_numbers()
    for claim in mod.CLAIMS:
        assert all(g for g in mod.find(_text(mod, claim), claim).groups()), claim.name
    assert any(mod.doc_of(c) == mod.README for c in mod.CLAIMS)  # the README keeps some


def test_quick_readme_numbers_match_a_fresh_run():
    mod = _readme_numbers()
    for claim in mod.CLAIMS:
        if claim.quick:
            assert claim.values() == list(mod.find(_text(mod, claim), claim).groups()), \
                claim.name
