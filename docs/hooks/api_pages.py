"""MkDocs hook: the API reference, one page per public module, found by walking the packages.

Nothing here lists a module: every module of ``origami_mj`` (the folder ``origami_mj/``) and
of ``origami_mj.envs`` (the folder ``envs/``) whose dotted name has no part starting with
an underscore gets a page ``api/<dotted.name>.md`` holding ``::: dotted.name``, which
mkdocstrings renders from the docstrings. A module that moves or appears shows up at the
next build; one that disappears leaves no broken link. The top-level RESULTS.md becomes the
page ``results.md``, so that strict mode checks its links into the lab log.
"""

from __future__ import annotations

import os
import pkgutil

from mkdocs.structure.files import File

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
#: package name -> its folder, relative to the repository root
PACKAGES = {"origami_mj": "origami_mj", "origami_mj.envs": "envs"}


def _walk(package: str, path: str):
    # the folder's modules and subpackages, recursively, without importing anything (the
    # build reads the source; it needs neither the plugin built nor the package installed)
    for info in pkgutil.iter_modules([path]):
        name = f"{package}.{info.name}"
        yield name
        if info.ispkg:
            yield from _walk(name, os.path.join(path, info.name))


def public_modules() -> list[str]:
    """Dotted names of every public module and package under :data:`PACKAGES`, sorted."""
    names = set()
    for package, folder in PACKAGES.items():
        names.add(package)
        names.update(_walk(package, os.path.join(ROOT, folder)))
    # origami_mj's folder has no envs/ (setuptools maps origami_mj.envs to the folder envs/)
    return sorted(n for n in names if not any(p.startswith("_") for p in n.split(".")))


def _page(name: str) -> str:
    return f"api/{name}.md"


def _content(name: str) -> str:
    return f"::: {name}\n"


def on_config(config):
    """Append the generated API section to the navigation."""
    pages = ["api/index.md"] + [{name: _page(name)} for name in public_modules()]
    config["nav"] = list(config["nav"] or []) + [{"API reference": pages}]
    return config


def on_files(files, config):
    """Add one generated page per public module, and RESULTS.md as ``results.md``."""
    with open(os.path.join(ROOT, "RESULTS.md")) as f:
        # its links into the lab log, relative to the repository root there, are siblings here
        results = f.read().replace("](docs/lab-log.md", "](lab-log.md")
    files.append(File.generated(config, "results.md", content=results))
    index = ["# API reference", "",
             "Generated from the docstrings of every public module (units are SI: m, kg, s, N, "
             "rad, unless a name says otherwise).", ""]
    index += [f"- [`{name}`]({name}.md)" for name in public_modules()]
    files.append(File.generated(config, "api/index.md", content="\n".join(index) + "\n"))
    for name in public_modules():
        files.append(File.generated(config, _page(name), content=_content(name)))
    return files

