"""Crease-pattern generators: geometry and topology only, no physics, no MuJoCo."""

from .pattern import FACET, FOLD, CreasePattern, build_topology
from .miura import appendix_fixed_axes, miura_cell, miura_ori
from .kresling import (TABLE_3_1_SEGMENTS, kresling_folding, kresling_geometry,
                       kresling_segment, kresling_stack)
from .arc_miura import arc_miura, arc_miura_cell, arc_miura_flat_nodes, arc_miura_fold
from .fold_import import from_fold
from .fold_export import to_fold
from .pattern_source import as_pattern
from .square_twist import square_twist_fold

__all__ = ["FACET", "FOLD", "CreasePattern", "build_topology", "appendix_fixed_axes",
           "miura_cell", "miura_ori",
           "TABLE_3_1_SEGMENTS", "kresling_folding", "kresling_geometry",
           "kresling_segment", "kresling_stack",
           "arc_miura", "arc_miura_cell", "arc_miura_flat_nodes", "arc_miura_fold",
           "from_fold", "to_fold", "square_twist_fold", "as_pattern"]
