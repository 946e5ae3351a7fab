"""Run folders: what a resumable run's folder holds, checked before a resume trusts it.

Three kinds of run resume from a folder: ``origami-mj optimize`` (``config.json``,
``evaluations.jsonl``, ``cma_state.pkl``), the design studies (``results.jsonl``) and the
PPO examples (checkpoints). Each folder holds a *manifest*, a JSON object naming the kind
of run, this module's :data:`SCHEMA`, the library version that wrote it and the settings
that make the run what it is (task, objective, search, seed, ...); its records carry the
run's id (:func:`run_id`, a hash of those settings) or are content-addressed. A resume
checks the manifest against the settings asked for and every record against the run,
and anything that does not fit stops it with a :class:`RunFolderError`: ONE line naming
the file, what is wrong with it and what to do. The choices are always the same two:
``--out`` a new folder, or ``--repair``, which keeps every good record and sets the rest
aside (lines appended to ``FILE.rejected``, whole files renamed to ``FILE.rejected``):
nothing is deleted, and a good prefix of a truncated log is never lost.

The one damage a resume repairs by itself is a torn last line without its newline (a
writer killed mid-line; :func:`~origami_mj.atomic.append_line` never leaves one, a power
cut or a copy cut short can): the record was never complete, the lines before it are
kept, and the torn bytes are set aside.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import pickle

from origami_mj.atomic import append_line, atomic_write_json, atomic_write_text

__all__ = ["SCHEMA", "RunFolderError", "check_out", "load_pickle", "open_manifest",
           "read_records", "rejected_files", "run_id", "set_aside", "write_records"]

SCHEMA = 1  # the run-folder format; a manifest from a newer one is refused
REJECTED = ".rejected"
OUT_HINT = "use --out for a new folder"


class RunFolderError(ValueError):
    """A run folder that cannot be resumed as asked (a ``ValueError``: bad input).

    ``path`` is the file at fault, ``problem`` what is wrong with it, ``remedy`` what to
    do; ``str()`` is one line: "PATH: PROBLEM; REMEDY".
    """

    def __init__(self, path: str, problem: str, remedy: str = OUT_HINT):
        self.path, self.problem, self.remedy = os.fspath(path), problem, remedy
        super().__init__(" ".join(f"{self.path}: {problem}; {remedy}".split()))


def repair_hint(kept: int, aside: str) -> str:
    """The remedy of a damaged file: ``--repair`` keeps ``kept`` good records."""
    return (f"rerun with --repair to keep the {kept} good record{'s' * (kept != 1)} "
            f"(the rest is set aside in {os.path.basename(aside)}), or {OUT_HINT}")


def check_out(out, name: str = "out") -> str:
    """``out`` as a folder path; '' (the working directory, by accident) is refused."""
    if isinstance(out, bytes) or not isinstance(out, (str, os.PathLike)):
        raise TypeError(f"{name}={out!r} is invalid: must be a folder path (str)")
    out = os.fspath(out)
    if not out.strip():
        raise ValueError(f"{name}={out!r} is invalid: must name a folder (use '.' for the "
                         "working directory)")
    return out


def library_version() -> str:
    """The installed origami_mj's version (what a run folder's manifest records)."""
    from origami_mj import __version__

    return __version__


def run_id(identity: dict) -> str:
    """A short stable hash of a run's identity (its settings): every record carries it."""
    blob = json.dumps(identity, sort_keys=True, default=str, allow_nan=False)
    return hashlib.sha1(blob.encode()).hexdigest()[:12]


def set_aside(path: str, lines: list[bytes] | None = None) -> str:
    """Keep what a repair removes: ``lines`` appended to ``path.rejected``, or (None) the
    whole file ``path`` renamed to ``path.rejected`` (``.rejected.1``, ... if taken)."""
    aside = path + REJECTED
    if lines is not None:
        for line in lines:
            append_line(aside, line.decode("utf-8", "backslashreplace"))
        return aside
    k = 0
    while os.path.exists(aside):
        k += 1
        aside = f"{path}{REJECTED}.{k}"
    os.replace(path, aside)
    return aside


def _read_json_object(path: str):
    """(object, None) or (None, what is wrong) for a JSON file that should hold an object."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as exc:
        return None, f"cannot be read ({exc.strerror})"
    if not data.strip():
        return None, "is empty"
    try:
        obj = json.loads(data)
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        return None, f"is not JSON ({exc})"
    if not isinstance(obj, dict):
        return None, f"holds a JSON {type(obj).__name__}, not a run manifest (an object)"
    return obj, None


def open_manifest(path: str, kind: str, want: dict, compare, *, data_files=(),
                  repair: bool = False, legacy: dict | None = None) -> dict:
    """Check the run manifest at ``path`` against ``want`` (or write it); returns the
    manifest in force.

    ``want``: the run's settings; the manifest written is ``{kind, schema, library,
    **want}``. ``compare``: the keys that must match on resume (a resumed run keeps
    its manifest's other entries). ``data_files``: the folder's other files: a missing or
    unreadable manifest beside any of them stops the resume (with ``repair``: a fresh
    manifest is written, and the records are checked against it by their run id).
    ``legacy``: if given, a manifest without ``kind`` (written before this module) is
    read as schema 0 with these defaults filled in.
    """
    have, problem = (None, "is missing") if not os.path.exists(path) else _read_json_object(path)
    if have is not None:
        if "kind" not in have and legacy is not None:
            have = {**legacy, **have, "kind": kind, "schema": have.get("schema", 0)}
        have, problem = _manifest_problem(path, have, kind, compare)
    if have is None:
        present = [os.path.basename(f) for f in data_files if os.path.exists(f)]
        if present and not repair:
            raise RunFolderError(path, f"{problem}, but the folder holds {', '.join(present)}",
                                 "rerun with --repair to write it anew for this run (the "
                                 f"records are checked against it), or {OUT_HINT}")
        if os.path.exists(path):
            set_aside(path)
        fresh = {"kind": kind, "schema": SCHEMA, "library": library_version(), **want}
        atomic_write_json(path, fresh)
        return fresh
    for k in compare:
        if have.get(k) != want.get(k):
            raise RunFolderError(path, f"holds a run with {k}={have.get(k)!r}, not "
                                 f"{want.get(k)!r}",
                                 f"resume with that run's settings, or {OUT_HINT}")
    return have


def _manifest_problem(path, have: dict, kind: str, compare):
    """(manifest, None), or (None, why it is no manifest); another kind's or a newer
    schema's manifest is a RunFolderError (a repair must not overwrite it)."""
    if "kind" not in have:
        return None, "holds no 'kind': not a run manifest"
    if have["kind"] != kind:
        raise RunFolderError(path, f"is not a {kind} run's manifest (kind={have['kind']!r})")
    schema = have.get("schema")
    if not isinstance(schema, int) or isinstance(schema, bool) or schema < 0:
        return None, f"has schema={schema!r}, not a run-folder schema (an integer >= 0)"
    if schema > SCHEMA:
        raise RunFolderError(path, f"was written by a newer origami_mj (schema {schema}; "
                             f"this one reads up to {SCHEMA})", f"upgrade origami_mj, or {OUT_HINT}")
    lacking = [k for k in compare if k not in have]
    if lacking:
        return None, f"lacks its {lacking[0]!r} entry: not a whole run manifest"
    return have, None


def _parse(line: bytes):
    """A JSON object from one line, or a string saying why it is not one."""
    try:
        rec = json.loads(line)
    except (ValueError, UnicodeDecodeError) as exc:
        return f"is not a JSON record ({exc})"
    if not isinstance(rec, dict):
        return f"holds a JSON {type(rec).__name__}, not a record (an object)"
    return rec


def read_records(path: str, check, *, key: str = "key", repair: bool = False) -> list[dict]:
    """The records of the JSON-lines log ``path`` in file order (missing file: none).

    ``check(record) -> None | str``: what is wrong with a parsed record (a missing field,
    another run's id, ...). A bad line, or a second record with the same ``key``, stops
    with a :class:`RunFolderError` naming the line; with ``repair`` the bad lines are set
    aside and the log rewritten with the good ones. A torn last line (no newline, not a
    record) is set aside and cut off without asking.
    """
    if not os.path.exists(path):
        return []
    with open(path, "rb") as f:
        data = f.read()
    lines = data.splitlines(keepends=True)
    good, bad, seen, first = [], [], {}, None
    torn = None
    for n, line in enumerate(lines, 1):
        if not line.strip():
            continue
        rec = _parse(line)
        if isinstance(rec, dict):
            problem = check(rec) if key in rec else f"lacks its {key!r} field"
            if problem is None and rec.get(key) in seen:
                problem = f"repeats {key}={rec[key]!r} of line {seen[rec[key]]}"
        else:
            problem = rec
        if problem is None:
            seen[rec[key]] = n
            good.append((line, rec))
        elif n == len(lines) and not line.endswith(b"\n") and not isinstance(rec, dict):
            torn = line  # a writer killed mid-line: the record was never complete
        else:
            bad.append(line)
            first = first or f"line {n} {problem}"
    if first and not repair:
        raise RunFolderError(path, first, repair_hint(len(good), path + REJECTED))
    if torn is not None or bad:
        set_aside(path, bad + ([torn] if torn is not None else []))
        write_records(path, [ln if ln.endswith(b"\n") else ln + b"\n" for ln, _ in good])
    return [rec for _, rec in good]


def write_records(path: str, lines: list[bytes]) -> str:
    """Rewrite a JSON-lines log atomically from whole ``lines`` (each ends in newline)."""
    if not lines:
        if os.path.exists(path):
            os.remove(path)
        return path
    return atomic_write_text(path, b"".join(lines).decode())


def load_pickle(path: str, check, remedy: str):
    """``pickle.load`` of a folder's state file; an unreadable pickle, or one whose
    content ``check(obj) -> None | str`` refuses, is a :class:`RunFolderError`."""
    try:
        with open(path, "rb") as f:
            obj = pickle.load(f)
    except Exception as exc:  # noqa: BLE001 - any unpickling failure means the same
        what = "is empty" if os.path.getsize(path) == 0 else \
            f"cannot be unpickled ({type(exc).__name__}: {exc})"
        raise RunFolderError(path, f"{what}: truncated or not a state file", remedy) from None
    problem = check(obj)
    if problem is not None:
        raise RunFolderError(path, problem, remedy)
    return obj


def rejected_files(folder: str) -> list[str]:
    """The files a repair set aside in ``folder`` (``*.rejected``, ``*.rejected.N``)."""
    return sorted(f for f in os.listdir(folder) if REJECTED in f) \
        if os.path.isdir(folder) else []


def finite_number(v) -> bool:
    """A JSON number that is finite (not bool)."""
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
