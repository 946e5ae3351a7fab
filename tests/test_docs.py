"""The documentation: the site builds strictly, and every public name has a docstring.

The site's API reference is generated from the docstrings (``docs/hooks/api_pages.py``
walks the packages), so a public function without one is a hole in it.
"""

import importlib
import importlib.util
import inspect
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

def _api_pages():
    spec = importlib.util.spec_from_file_location(
        "api_pages", os.path.join(ROOT, "docs", "hooks", "api_pages.py"))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def _method(obj):
    if isinstance(obj, (staticmethod, classmethod)):
        return obj.__func__
    if isinstance(obj, property):
        return obj.fget
    return obj


def undocumented() -> list[str]:
    """Public functions, classes and methods (defined in a public module, not inherited)
    without a docstring. An override inherits its base's docstring, as in the site."""
    missing = []
    for name in _api_pages().public_modules():
        mod = importlib.import_module(name)
        for attr, obj in vars(mod).items():
            if attr.startswith("_") or getattr(obj, "__module__", None) != name:
                continue
            if inspect.isfunction(obj) and not inspect.getdoc(obj):
                missing.append(f"{name}.{attr}")
            if not inspect.isclass(obj):
                continue
            if not obj.__doc__:
                missing.append(f"{name}.{attr}")
            for meth, member in vars(obj).items():
                if meth.startswith("_") or not inspect.isfunction(_method(member)):
                    continue
                if not inspect.getdoc(getattr(obj, meth)):
                    missing.append(f"{name}.{attr}.{meth}")
    return missing


def test_public_modules_are_found_by_walking_the_packages():
    names = _api_pages().public_modules()
    for expected in ("origami_mj", "origami_mj.envs", "origami_mj.simulation",
                     "origami_mj.units"):
        assert expected in names
    assert not [n for n in names if any(p.startswith("_") for p in n.split("."))]


def test_every_public_function_class_and_method_has_a_docstring():
    offenders = sorted(set(undocumented()))
    assert not offenders, f"{len(offenders)} public names without a docstring:\n" + \
        "\n".join(offenders)


def test_the_docs_site_builds_strictly(tmp_path):
    """``mkdocs build --strict``: a broken internal link, a missing anchor, an absolute
    link, a page left out of the navigation or a module mkdocstrings cannot collect is an
    error."""
    env = dict(os.environ, NO_MKDOCS_2_WARNING="1")
    res = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict",
                          "-f", os.path.join(ROOT, "mkdocs.yml"), "-d", str(tmp_path / "site")],
                         capture_output=True, text=True, cwd=ROOT, env=env)
    assert res.returncode == 0, res.stdout + res.stderr
    assert "WARNING" not in res.stderr, res.stderr
    assert (tmp_path / "site" / "api" / "origami_mj.envs" / "index.html").exists()
    assert (tmp_path / "site" / "lab-log" / "index.html").exists()


def test_top_level_documents_link_to_files_that_exist():
    """README.md, RESULTS.md and CHANGELOG.md are read on GitHub, outside the site: each of
    their relative links and pictures must name a file of the repository."""
    import re

    missing = []
    for doc in ("README.md", "RESULTS.md", "CHANGELOG.md"):
        with open(os.path.join(ROOT, doc)) as f:
            text = f.read()
        for target in re.findall(r"\]\(([^)\s]+)\)", text):
            if "://" in target or target.startswith("#"):
                continue
            if not os.path.exists(os.path.join(ROOT, target.split("#")[0])):
                missing.append(f"{doc}: {target}")
    assert not missing, missing
