"""Where evaluations run: one interface, a local thread pool (every core of this machine;
vibwalk.run releases the GIL) or a Dask distributed cluster (--dask ADDRESS)."""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor, as_completed
from typing import Any, Callable, List, Optional, Sequence

__all__ = ["Executor", "LocalExecutor", "DaskExecutor", "make_executor"]


class Executor:
    """map(fn, items, done) -> [fn(item) for item in items], in the items' order;
    done(k) after each completion (progress)."""

    workers = 1
    where = ""

    def map(self, fn: Callable, items: Sequence[Any], done: Optional[Callable[[int], None]] = None) -> List[Any]:
        raise NotImplementedError

    def close(self) -> None:
        pass


class LocalExecutor(Executor):
    def __init__(self, workers: int = 0):
        self.workers = workers if workers > 0 else (os.cpu_count() or 1)
        self.where = f"{self.workers} thread{'s' if self.workers > 1 else ''} on this machine"
        self._pool = ThreadPoolExecutor(max_workers=self.workers)

    def map(self, fn, items, done=None):
        futures = [self._pool.submit(fn, x) for x in items]
        for k, _ in enumerate(as_completed(futures), 1):
            if done:
                done(k)
        return [f.result() for f in futures]

    def close(self):
        self._pool.shutdown(wait=True, cancel_futures=True)


class DaskExecutor(Executor):
    def __init__(self, address: str):
        try:
            from distributed import Client
        except ImportError as e:  # python3-distributed (scripts/setup.sh)
            raise RuntimeError(f"--dask needs the distributed package (apt-get install python3-distributed): {e}")
        self._client = Client(address, timeout=30)
        info = self._client.scheduler_info()
        self.workers = sum(w.get("nthreads", 1) for w in info.get("workers", {}).values()) or 1
        self.where = f"the Dask cluster at {address} ({self.workers} worker threads)"

    def map(self, fn, items, done=None):
        from distributed import as_completed as dask_completed

        futures = self._client.map(fn, list(items), pure=False)
        for k, _ in enumerate(dask_completed(futures), 1):
            if done:
                done(k)
        return self._client.gather(futures)

    def close(self):
        self._client.close()


def make_executor(workers: int = 0, dask: Optional[str] = None) -> Executor:
    return DaskExecutor(dask) if dask else LocalExecutor(workers)
