"""Griffe extension: read the folder ``envs/`` as the subpackage ``origami_mj.envs``.

setuptools maps ``origami_mj.envs`` to ``envs/`` (``package-dir`` in pyproject.toml), which
griffe's static finder does not follow; this attaches the statically loaded ``envs``
package under ``origami_mj`` so that ``::: origami_mj.envs.<module>`` resolves.
"""

from __future__ import annotations

import os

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
                           docstring_options=loader.docstring_options)
        pkg.set_member("envs", envs)
