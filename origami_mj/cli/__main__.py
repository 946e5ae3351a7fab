"""``python -m origami_mj.cli``: the same as the ``origami-mj`` command."""

import sys

from origami_mj.cli import main

sys.exit(main())
