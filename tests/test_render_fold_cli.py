"""``origami-mj render FILE.fold``: an imported crease pattern folding, rendered headless."""

import json
import math
import os

import imageio.v3 as iio
import numpy as np
from helpers import miura_fold_document, needs_gl

from origami_mj import cli


def write_miura(path, theta=math.radians(60.0)):
    """A flat 3 x 3 Miura crease pattern with the fold angles of the sheet at ``theta``."""
    path.write_text(json.dumps(miura_fold_document(3, 3, theta)))
    return str(path)


@needs_gl
def test_a_fold_file_renders_folded_and_flat(tmp_path):
    src = write_miura(tmp_path / "miura.fold")
    folded, flat = str(tmp_path / "folded.png"), str(tmp_path / "flat.png")
    assert cli.main(["render", src, "--seconds", "0.5", "--freq", "0", "--out", folded,
                     "--width", "160", "--height", "120"]) == 0
    assert cli.main(["render", src, "--seconds", "0.5", "--freq", "0", "--percent", "0",
                     "--out", flat, "--width", "160", "--height", "120"]) == 0
    a, b = iio.imread(folded), iio.imread(flat)
    assert a.shape == b.shape == (120, 160, 3) and a.std() > 1.0
    assert np.abs(a.astype(float) - b.astype(float)).mean() > 1.0  # folding changed the view


def test_render_names_a_bad_kind_and_a_missing_file(tmp_path, capsys):
    out = str(tmp_path / "x.png")
    assert cli.main(["render", "kresling", "--out", out]) == 2
    assert "kind='kresling'" in capsys.readouterr().err
    assert cli.main(["render", str(tmp_path / "none.fold"), "--out", out]) == 1
    assert "no such FOLD file" in capsys.readouterr().err
    assert not os.path.exists(out)
