"""Where the optimiser's evaluations run: local processes, or Ray (one machine or a cluster).

Both backends are a context manager with ``imap_unordered(fn, items)``, yielding
``(i, fn(*items[i]))`` as each finishes; the pool lives for the whole run so the workers
import MuJoCo and the plugin once. Results do not depend on the backend: each evaluation
is a pure function of its design and seed (the runner orders them by index before the
optimiser sees them).

Ray: ``address=None`` starts a local instance with ``workers`` CPUs; an address
('auto', or 'HOST:6379' printed by ``ray start --head``; the RAY_ADDRESS environment
variable works too) joins an existing cluster, whose CPUs then set the parallelism.
"""

from __future__ import annotations

import os
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

__all__ = ["BACKENDS", "make_pool"]

BACKENDS = ("process", "ray")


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


def make_pool(backend: str = "process", workers: int = 1, address: str | None = None):
    """A pool for ``backend`` ('process': ``workers`` local processes, in-process when 1;
    'ray': see the module docstring). Raises ValueError for an unknown backend and
    ImportError (with the install line) when Ray is asked for but missing."""
    if backend not in BACKENDS:
        raise ValueError(f"backend={backend!r} is invalid: must be one of {BACKENDS}")
    if int(workers) != workers or workers < 1:
        raise ValueError(f"workers={workers!r} is invalid: must be an integer >= 1")
    if backend == "ray":
        try:
            import ray  # noqa: F401
        except ImportError:
            raise ImportError("backend='ray' needs Ray: pip install 'origami-mj[cluster]'") \
                from None
        return _Ray(int(workers), address)
    return _Serial() if workers == 1 else _Processes(int(workers))
