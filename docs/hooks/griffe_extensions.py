"""Griffe extensions for the API reference.

``EnvsUnderOrigami``: setuptools maps ``origami_mj.envs`` to ``envs/`` (``package-dir`` in
pyproject.toml), which griffe's static finder does not follow; this attaches the statically
loaded ``envs`` package under ``origami_mj`` so that ``::: origami_mj.envs.<module>``
resolves.

``SphinxRolesAsCode``: the docstrings name other objects with Sphinx roles
(``:class:`X```, ``:meth:`~a.b```), which Markdown would print as typed; they are shown
as code spans (the name, without a leading ``~``).
"""

from __future__ import annotations

import os
import re

import griffe

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class EnvsUnderOrigami(griffe.Extension):
    """Attach ``envs/`` to the loaded ``origami_mj`` package as its member ``envs``."""

    def on_package(self, *, pkg: griffe.Module, loader: griffe.GriffeLoader, **kwargs) -> None:
        """After ``origami_mj`` is loaded, load ``envs/`` and make it ``origami_mj.envs``."""
        if pkg.name != "origami_mj" or "envs" in pkg.members:
            return
        envs = griffe.load(os.path.join(ROOT, "envs"), search_paths=[ROOT],
                           docstring_parser=loader.docstring_parser,
                           docstring_options=loader.docstring_options,
                           extensions=loader.extensions)
        pkg.set_member("envs", envs)


_ROLE = re.compile(r":(?:attr|class|data|exc|func|meth|mod|obj):`~?([^`]+)`")


class SphinxRolesAsCode(griffe.Extension):
    """Show ``:role:`name``` in docstrings as the code span ``name``."""

    def on_instance(self, *, obj: griffe.Object, **kwargs) -> None:
        """Rewrite the roles of each object's docstring as it is loaded."""
        if obj.docstring is not None and ":`" in obj.docstring.value:
            obj.docstring.value = _ROLE.sub(r"`\1`", obj.docstring.value)
