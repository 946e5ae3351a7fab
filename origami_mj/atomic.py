"""Atomic file output: a file appears complete or not at all.

Every writer in the library (videos, plots, MJCF assets, JSON summaries, study records)
writes to a temporary file in the destination's folder and renames it over the
destination with ``os.replace`` (atomic on POSIX within one file system). An error or an
interrupt (Ctrl-C) part-way leaves the previous file, or none, and removes the temporary.

    with atomic_path("out/video.mp4") as tmp:   # tmp keeps the ".mp4" suffix
        imageio.mimwrite(tmp, frames)
    atomic_write_text("assets/model.xml", xml)
    append_line("results.jsonl", json.dumps(record))

A JSON object written by :func:`atomic_write_json` or :func:`append_line` into
``benchmarks/results/`` also records where it was measured (commit, MuJoCo version, date,
cores, load average: :func:`origami_mj.provenance.provenance`, under ``"provenance"``); a
result file rewritten with the same content is left as it is, with the provenance of the
run that made its numbers.
"""

from __future__ import annotations

import json
import os
import tempfile
from contextlib import contextmanager

from origami_mj.json_safe import json_safe
from origami_mj.provenance import is_result_file, same_result, with_provenance

__all__ = ["append_line", "atomic_path", "atomic_write_json", "atomic_write_text",
           "prepare_output", "save_figure"]


def prepare_output(path: str) -> str:
    """Create ``path``'s folder if needed and check it can take a file; returns the
    absolute path. Raises OSError (with the path) before any work is done otherwise."""
    path = os.fspath(path)
    if not path:
        raise IsADirectoryError(21, "the output path is empty: name a file", "''")
    if path.endswith(os.sep):
        raise IsADirectoryError(21, "output path names a folder, not a file", path)
    full = os.path.abspath(path)
    if os.path.isdir(full):
        raise IsADirectoryError(21, "output path is a folder, not a file", path)
    folder = os.path.dirname(full)
    probe = folder
    while not os.path.exists(probe):
        probe = os.path.dirname(probe)
    if not os.path.isdir(probe):
        raise NotADirectoryError(20, "a file stands where the output folder should be", probe)
    os.makedirs(folder, exist_ok=True)
    if not os.access(folder, os.W_OK | os.X_OK):
        raise PermissionError(13, "output folder is not writable", folder)
    return full


@contextmanager
def atomic_path(path: str):
    """Yield a temporary path beside ``path`` (same suffix); on success rename it to
    ``path``, on any exception (KeyboardInterrupt included) delete it."""
    full = prepare_output(path)
    folder, base = os.path.split(full)
    stem, ext = os.path.splitext(base)
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{stem}.", suffix=f".tmp{ext}", dir=folder)
    except OSError as exc:  # report the destination, not the temporary name
        raise type(exc)(exc.errno, f"cannot create a file here ({exc.strerror})", path) from None
    os.close(fd)
    try:
        yield tmp
        if not os.path.exists(tmp) or os.path.getsize(tmp) == 0:
            raise OSError(5, "nothing was written", path)
        # mkstemp makes the file 0600; give it the permissions a plain open() would
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, full)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def atomic_write_text(path: str, text: str) -> str:
    """Write ``text`` to ``path`` atomically; returns ``path``."""
    with atomic_path(path) as tmp:
        with open(tmp, "w") as f:
            f.write(text)
    return path


def atomic_write_json(path: str, obj, **dump_kwargs) -> str:
    """``json.dump`` ``obj`` to ``path`` atomically (``indent=2`` unless given), as strict
    JSON: a non-finite number is written as ``null`` (:func:`~origami_mj.json_safe.json_safe`),
    never as ``NaN`` or ``Infinity``, which other readers refuse."""
    dump_kwargs.setdefault("indent", 2)
    dump_kwargs.setdefault("allow_nan", False)
    obj = json_safe(obj)
    if is_result_file(path):
        if same_result(path, obj):
            return path  # the same numbers again (a summary rebuilt): keep when they were made
        obj = with_provenance(obj)
    return atomic_write_text(path, json.dumps(obj, **dump_kwargs) + "\n")


def append_line(path: str, line: str) -> str:
    """Append one record (a line of a JSONL log) so that it is never half written.

    The whole line goes out in ONE ``write(2)`` on an ``O_APPEND`` descriptor, then
    ``fsync``: an exception or Ctrl-C arrives between system calls, so it cannot split a
    record (only a power cut mid-write could; readers skip a torn last line, and a torn
    line left by an older writer is ended here before the new record). Constant cost per
    record, unlike rewriting the log through a temporary file.
    """
    line = line.rstrip("\n")
    if is_result_file(path) and line.startswith("{"):
        line = json.dumps(with_provenance(json.loads(line)))
    data = (line + "\n").encode()
    prepare_output(path)
    fd = os.open(path, os.O_WRONLY | os.O_APPEND | os.O_CREAT, 0o666)
    try:
        size = os.fstat(fd).st_size
        if size:
            with open(path, "rb") as f:
                f.seek(size - 1)
                if f.read(1) != b"\n":
                    data = b"\n" + data
        written = os.write(fd, data)
        if written != len(data):  # not expected for regular files; never leave a half line
            os.write(fd, data[written:])
        os.fsync(fd)
    finally:
        os.close(fd)
    return path


def save_figure(fig, path: str, **savefig_kwargs) -> str:
    """``fig.savefig`` to ``path`` atomically; returns the path written.

    A path without an extension gets ``.png`` (matplotlib's default), so the returned
    path is the file that exists.
    """
    ext = os.path.splitext(path)[1][1:].lower()
    if not ext:
        path, ext = path + ".png", "png"
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format=ext, **savefig_kwargs)
    return path
