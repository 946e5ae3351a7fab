"""``origami-mj pattern``, ``export`` and ``viewer-plugin``: crease patterns and model files.

    origami-mj pattern miura --rows 9 --cols 9 --a 0.016 --b 0.010 --sector-deg 50 --fold-deg 60 --json
    origami-mj export miura --out assets/miura_9x9.xml
    origami-mj export all --out assets
    origami-mj viewer-plugin     # link the plugin into mujoco's folder for mujoco.viewer

Lengths are metres, angles degrees where the flag says ``-deg``.
"""

from __future__ import annotations

import argparse
import math

import numpy as np

from origami_mj.atomic import atomic_write_text, prepare_output

from .common import add_json, count, finite, positive, report


def add_miura_args(p: argparse.ArgumentParser) -> None:
    """The Miura-ori sheet's options (Table 5.1's by default)."""
    p.add_argument("--rows", type=count(3), default=9, help="nodes along y (m), >= 3")
    p.add_argument("--cols", type=count(3), default=9, help="nodes along x (n), >= 3")
    p.add_argument("--a", type=positive, default=0.016, help="straight crease length, m")
    p.add_argument("--b", type=positive, default=0.010, help="zig-zag crease length, m")
    p.add_argument("--sector-deg", type=finite, default=50.0,
                   help="sector angle gamma, deg, in (0, 90)")
    p.add_argument("--fold-deg", type=finite, default=60.0,
                   help="fold angle theta, deg, in [0, 90)")


def miura_from_args(args):
    """The Miura-ori pattern of :func:`add_miura_args`' options."""
    from origami_mj.patterns import miura_ori

    return miura_ori(args.cols, args.rows, a=args.a, b=args.b,
                     sector_angle=math.radians(args.sector_deg),
                     fold_angle=math.radians(args.fold_deg))


def default_scene(pattern, seed: int):
    """The baseline reservoir scene of ``pattern`` without gravity, facets drawn."""
    from origami_mj.reservoir.sheet import baseline_scene

    return baseline_scene(pattern, np.random.default_rng(seed), gravity=False,
                          draw_facets=True)


def register(sub) -> None:
    """Add ``pattern``, ``export`` and ``viewer-plugin`` to ``sub``."""
    pp = sub.add_parser("pattern", help="generate a crease pattern and print its counts")
    pp_sub = pp.add_subparsers(dest="kind", required=True)
    pm = pp_sub.add_parser("miura", help="Miura-ori sheet")
    add_miura_args(pm)
    add_json(pm)
    pm.set_defaults(func=cmd_pattern)

    pe = sub.add_parser("export", help="write the MJCF of a pattern (opens in mujoco.viewer)")
    pe_sub = pe.add_subparsers(dest="kind", required=True)
    pem = pe_sub.add_parser("miura", help="the Miura-ori sheet's MJCF")
    add_miura_args(pem)
    pem.add_argument("--seed", type=count(0), default=0, help="seed of the input creases")
    pem.add_argument("--out", default="assets/miura_9x9.xml", help="the .xml file to write")
    pem.set_defaults(func=cmd_export)
    pea = pe_sub.add_parser("all", help="every default model, into a folder")
    pea.add_argument("--out", default="assets", help="the folder to write into")
    pea.set_defaults(func=cmd_export_all)

    from .fold import add_file_commands

    add_file_commands(pp_sub, pe_sub)  # pattern fold FILE, export fold PATTERN

    pv = sub.add_parser("viewer-plugin", help="make `python -m mujoco.viewer` load the plugin")
    pv.set_defaults(func=cmd_viewer_plugin)


def cmd_pattern(args) -> int:
    """Print the pattern's counts."""
    return report(miura_from_args(args).summary(), args.json, indent=None)


def cmd_export(args) -> int:
    """Write the pattern's MJCF (atomically) and print its path."""
    from origami_mj.mjcf.builder import mjcf_xml

    pattern = miura_from_args(args)
    prepare_output(args.out)
    xml = mjcf_xml(pattern, default_scene(pattern, args.seed), draw_facets=True)
    atomic_write_text(args.out, xml)
    print(args.out)
    return 0


def cmd_export_all(args) -> int:
    """Write every default model's MJCF into ``--out``."""
    from origami_mj.default_models import write_default_models

    for path in write_default_models(args.out):
        print(path)
    return 0


def cmd_viewer_plugin(args) -> int:
    """Link the plugin into mujoco's plugin folder; print where."""
    from origami_mj.mjcf.plugin import install_into_mujoco_plugin_dir

    print(install_into_mujoco_plugin_dir())
    return 0
