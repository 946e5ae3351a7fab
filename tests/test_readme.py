"""The README's Python example runs as written."""

import os
import re


def test_readme_python_example_runs():
    path = os.path.join(os.path.dirname(__file__), "..", "README.md")
    with open(path) as f:
        blocks = re.findall(r"```python\n(.*?)```", f.read(), re.S)
    assert blocks
    namespace: dict = {}
    exec(compile(blocks[0], "README.md", "exec"), namespace)  # noqa: S102
    assert namespace["rec"].crease_angles.shape == (4000, 112)
