"""Where and with what a result was measured: commit, MuJoCo version, date, cores, load.

Numbers from a shared machine are only comparable with their circumstances, so every
result file under ``benchmarks/results/`` carries them: :func:`origami_mj.atomic.atomic_write_json`
and :func:`origami_mj.atomic.append_line` add :func:`provenance` as the key ``"provenance"``
of each JSON object they write there (:func:`is_result_file`). Other files are written as
given, and a result file rewritten with the same content keeps the provenance of the run
that made it (:func:`same_result`).
"""

from __future__ import annotations

import datetime
import functools
import json
import os
import platform
import subprocess

__all__ = ["KEY", "RESULTS_DIR", "is_result_file", "provenance", "same_result",
           "with_provenance"]

#: the key a result record's metadata is stored under
KEY = "provenance"
_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
#: the folder of the committed benchmark results
RESULTS_DIR = os.path.join(_ROOT, "benchmarks", "results")


@functools.lru_cache(maxsize=1)
def _static() -> dict:
    # what does not change within a process: the commit, versions and the machine
    import mujoco

    def git(*args):
        try:
            res = subprocess.run(["git", "-C", _ROOT, *args], capture_output=True, text=True,
                                 timeout=10)
        except (OSError, subprocess.SubprocessError):
            return None
        return res.stdout.strip() if res.returncode == 0 else None

    commit = git("rev-parse", "--short", "HEAD")
    dirty = git("status", "--porcelain", "--untracked-files=no")
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # not on every platform
        cores = os.cpu_count()
    return {"commit": commit, "dirty": bool(dirty) if dirty is not None else None,
            "mujoco": mujoco.__version__, "python": platform.python_version(),
            "machine": platform.machine(), "cores": cores, "cpu_count": os.cpu_count()}


def provenance() -> dict:
    """The circumstances of a measurement made now, JSON-ready.

    Keys: ``commit`` (short hash of the checkout's HEAD, None outside git), ``dirty``
    (uncommitted changes to tracked files), ``mujoco`` (version), ``python``, ``machine``
    (architecture), ``cores`` (CPUs this process may run on), ``cpu_count`` (the
    machine's), ``date`` (UTC, ISO 8601, s) and ``load_average`` (1, 5 and 15 min, the
    number of runnable processes).
    """
    out = dict(_static())
    out["date"] = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    try:
        out["load_average"] = [round(v, 2) for v in os.getloadavg()]
    except OSError:  # not available on this platform
        out["load_average"] = None
    return out


def is_result_file(path: str) -> bool:
    """True when ``path`` lies inside :data:`RESULTS_DIR` (a committed benchmark result)."""
    full = os.path.abspath(os.fspath(path))
    return os.path.commonpath([full, RESULTS_DIR]) == RESULTS_DIR


def same_result(path: str, obj) -> bool:
    """True when the JSON file ``path`` already holds ``obj``, provenance aside (a summary
    rebuilt from the same records): rewriting it would date old numbers as new."""
    try:
        with open(path) as f:
            old = json.load(f)
    except (OSError, ValueError):
        return False
    def text(o):  # compared as JSON text: tuples are lists there, and NaN equals NaN
        o = {k: v for k, v in o.items() if k != KEY} if isinstance(o, dict) else o
        return json.dumps(o, sort_keys=True)

    try:
        return text(old) == text(obj)
    except (TypeError, ValueError):  # not JSON-serialisable: the write will say so
        return False


def with_provenance(obj):
    """``obj`` with :func:`provenance` under :data:`KEY` if it is a dict without one (a
    copy; other objects are returned as they are)."""
    if isinstance(obj, dict) and KEY not in obj:
        return {**obj, KEY: provenance()}
    return obj
