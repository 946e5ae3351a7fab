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


def public_modules() -> list[str]:
    """Dotted names of every public module and package under :data:`PACKAGES`, sorted."""
    names = set()
    for package, folder in PACKAGES.items():
        path = os.path.join(ROOT, folder)
        names.add(package)
        for info in pkgutil.walk_packages([path], prefix=package + "."):
            if info.name == "origami_mj.envs" or any(p.startswith("_") for p in info.name.split(".")):
                continue
            names.add(info.name)
    # walk_packages lists origami_mj's own folder only: origami_mj.envs comes from envs/
    return sorted(names)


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

