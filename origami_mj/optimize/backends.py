"""Where the optimiser's evaluations run: local processes, or Ray (one machine or a cluster).

Both backends are a context manager with ``imap_unordered(fn, items)``, yielding
``(i, fn(*items[i]))`` as each finishes; the pool lives for the whole run so the workers
import MuJoCo and the plugin once. Results do not depend on the backend: each evaluation
is a pure function of its design and seed (the runner orders them by index before the
optimiser sees them).

Threads (``backend='threads'``, :mod:`.shared_teacher_forcing`): the designs handed over together (a
generation's pending candidates) are evaluated in one process, their teacher forcing
stepped together through ``mujoco.rollout`` on ``workers`` threads; ``processes`` > 1
splits them over that many processes, each batching its share (results then come back
per process). It needs the evaluation as a generator (``TaskAPI.evaluate_steps``, the
reservoir tasks).

Ray: ``address=None`` starts a local instance with ``workers`` CPUs; an address
('auto', or 'HOST:6379' printed by ``ray start --head``; the RAY_ADDRESS environment
variable works too) joins an existing cluster, whose CPUs then set the parallelism.
"""

from __future__ import annotations

import os
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

__all__ = ["BACKENDS", "make_pool"]

BACKENDS = ("process", "ray", "threads")


class _Serial:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def imap_unordered(self, fn, items):
        for i, args in enumerate(items):
            yield i, fn(*args)


class _Processes(_Serial):
    def __init__(self, workers):
        self.pool = ProcessPoolExecutor(max_workers=workers)

    def __exit__(self, *exc):
        if self.pool is None:
            return False
        if exc[0] is not None:
            # an interrupt or error: the evaluations in flight (and those already queued to
            # the workers, which cancel_futures cannot reach) are lost anyway, so stop the
            # workers instead of waiting for them (Python < 3.14 has no public call)
            for proc in list(getattr(self.pool, "_processes", {}).values()):
                proc.terminate()
        self.pool.shutdown(wait=exc[0] is None, cancel_futures=True)
        return False

    def imap_unordered(self, fn, items):
        futures = {self.pool.submit(fn, *args): i for i, args in enumerate(items)}
        while futures:
            done, _ = wait(futures, return_when=FIRST_COMPLETED)
            for fut in done:
                yield futures.pop(fut), fut.result()


def _batch(steps, items, nthread):
    from .shared_teacher_forcing import evaluate_batch

    return list(evaluate_batch(steps, items, nthread))


class _Threads(_Processes):
    """:func:`.shared_teacher_forcing.evaluate_batch` on ``threads`` threads, in this process or split
    over ``processes`` worker processes (round robin, so each gets a similar share)."""

    batched = True  # imap_unordered takes a generator function (TaskAPI.evaluate_steps)

    def __init__(self, threads, processes=1):
        self.threads, self.processes = threads, processes
        self.pool = ProcessPoolExecutor(max_workers=processes) if processes > 1 else None

    def imap_unordered(self, steps, items):
        from .shared_teacher_forcing import evaluate_batch

        if self.pool is None:
            yield from evaluate_batch(steps, list(items), self.threads)
            return
        items = list(items)
        blocks = [b for b in (list(range(p, len(items), self.processes))
                              for p in range(self.processes)) if b]
        futures = {self.pool.submit(_batch, steps, [items[i] for i in b], self.threads): b
                   for b in blocks}
        while futures:
            done, _ = wait(futures, return_when=FIRST_COMPLETED)
            for fut in done:
                block = futures.pop(fut)
                for j, rec in fut.result():
                    yield block[j], rec


class _Ray(_Serial):
    def __init__(self, workers, address):
        import ray

        self.ray = ray
        self.started = False
        if not ray.is_initialized():
            address = address or os.environ.get("RAY_ADDRESS") or None
            if address:
                ray.init(address=address, log_to_driver=False)
            else:
                ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
            self.started = True

    def __exit__(self, *exc):
        if self.started:
            self.ray.shutdown()
        return False

    def imap_unordered(self, fn, items):
        remote = self.ray.remote(fn)
        refs = {remote.remote(*args): i for i, args in enumerate(items)}
        while refs:
            ready, _ = self.ray.wait(list(refs), num_returns=1)
            yield refs.pop(ready[0]), self.ray.get(ready[0])


def check_processes(backend: str, processes: int) -> int:
    """``processes`` (the threads backend's worker processes) checked: an integer >= 1,
    and 1 unless ``backend`` is 'threads'."""
    if isinstance(processes, bool) or int(processes) != processes or processes < 1:
        raise ValueError(f"processes={processes!r} is invalid: must be an integer >= 1")
    if processes != 1 and backend != "threads":
        raise ValueError(f"processes={processes!r} is invalid with backend={backend!r}: "
                         "only the 'threads' backend splits its batch over processes "
                         "(use workers)")
    return int(processes)


def make_pool(backend: str = "process", workers: int = 1, address: str | None = None,
              processes: int = 1):
    """A pool for ``backend`` ('process': ``workers`` local processes, in-process when 1;
    'threads': ``workers`` rollout threads in each of ``processes`` processes; 'ray': see
    the module docstring). Raises ValueError for an unknown backend or a bad count and
    ImportError (with the install line) when Ray is asked for but missing."""
    if backend not in BACKENDS:
        raise ValueError(f"backend={backend!r} is invalid: must be one of {BACKENDS}")
    if isinstance(workers, bool) or int(workers) != workers or workers < 1:
        raise ValueError(f"workers={workers!r} is invalid: must be an integer >= 1")
    processes = check_processes(backend, processes)
    if backend == "threads":
        return _Threads(int(workers), processes)
    if backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise ImportError("backend='ray' needs Ray: pip install 'origami-mj[cluster]'") \
                from None
        return _Ray(int(workers), address)
    return _Serial() if workers == 1 else _Processes(int(workers))
