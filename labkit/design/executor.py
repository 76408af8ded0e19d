"""Where a design's tasks run: this process, a local process pool, or a Dask cluster.

Every backend is a :class:`concurrent.futures.Executor`: :func:`open_executor` gives a local
pool of spawned processes by default, and with ``scheduler="tcp://HOST:PORT"`` the executor of
a :class:`distributed.Client` connected to that Dask scheduler (a ``LocalCluster``, or a
SLURM/PBS cluster started with ``dask-jobqueue``). :func:`run_tasks` keeps a bounded window of
tasks in flight, hands each result to ``on_result`` as it finishes (the caller streams it to
disk) and, when a local worker process dies (killed, out of memory), builds a new pool and
submits again the tasks that had not finished: a task's result depends only on the task, so a
rerun gives the same record. Dask reschedules the tasks of a lost worker by itself.

On Ctrl-C (SIGINT) the local workers ignore the signal and the parent stops them all at once
(terminated, not waited for) before the ``KeyboardInterrupt`` goes on to the caller; on a Dask
cluster the client is closed, and the scheduler drops the run's tasks.
"""

from __future__ import annotations

import concurrent.futures as futures
import contextlib
import multiprocessing as mp
import os
import signal
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures.process import BrokenProcessPool
from typing import Any, TypeVar

from labkit.errors import SimError

__all__ = ["SerialExecutor", "open_executor", "run_tasks"]

T = TypeVar("T")
R = TypeVar("R")

#: How many times a task is resubmitted after its local worker died before the run stops.
MAX_RESUBMITS = 3


class SerialExecutor(futures.Executor):
    """An executor that runs each task at once in this process (``--workers 1``, tests)."""

    def submit(self, fn: Callable[..., Any], /, *args: Any, **kwargs: Any) -> futures.Future:
        """Run ``fn(*args, **kwargs)`` now; a finished future."""
        future: futures.Future = futures.Future()
        try:
            future.set_result(fn(*args, **kwargs))
        except BaseException as error:  # the caller sees it through future.result()
            future.set_exception(error)
        return future


def _ignore_interrupts() -> None:
    """A local worker's initializer: Ctrl-C is the parent's to handle.

    A terminal sends SIGINT to the whole process group, workers too; each would die with its
    own ``KeyboardInterrupt`` traceback on stderr. The parent stops them (:func:`_stop_workers`).
    """
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _local_pool(workers: int | None) -> futures.Executor:
    count = max(1, workers or os.cpu_count() or 1)
    if count == 1:
        return SerialExecutor()
    return futures.ProcessPoolExecutor(
        max_workers=count, mp_context=mp.get_context("spawn"), initializer=_ignore_interrupts
    )


def _stop_workers(pools: list[futures.Executor]) -> None:
    """Stop the local pools at once (after Ctrl-C): no new task starts, running ones are killed.

    ``shutdown(wait=True)`` would wait for every running task to finish (minutes for a
    simulated study); the work they did is lost, and a resumed run does it again.
    """
    for pool in pools:
        pool.shutdown(wait=False, cancel_futures=True)
    children = mp.active_children()
    for child in children:
        child.terminate()
    for child in children:
        child.join(timeout=10)
        if child.is_alive():
            child.kill()
            child.join(timeout=10)


@contextlib.contextmanager
def open_executor(
    scheduler: str | None = None, *, workers: int | None = None
) -> Iterator[Callable[[], futures.Executor]]:
    """A factory of the run's executor (called again after a local pool broke).

    Parameters
    ----------
    scheduler : str, optional
        A Dask scheduler's address (``tcp://HOST:PORT``); default: a local pool.
    workers : int, optional
        Local worker processes (default one per core; 1 runs in this process).
    """
    if scheduler is None:
        pools: list[futures.Executor] = []

        def local() -> futures.Executor:
            if pools:
                pools[-1].shutdown(wait=False, cancel_futures=True)
            pools.append(_local_pool(workers))
            return pools[-1]

        try:
            yield local
        except KeyboardInterrupt:
            _stop_workers(pools)
            raise
        finally:
            for pool in pools:
                pool.shutdown(wait=True, cancel_futures=True)
        return
    try:
        from distributed import Client
    except ImportError:
        raise SimError(
            "--scheduler needs Dask's distributed package; install labkit's extra: "
            "pip install 'labkit[dask]'"
        ) from None
    try:
        client = Client(scheduler, timeout=30)
    except (OSError, TimeoutError) as error:
        raise SimError(
            f"cannot reach the Dask scheduler at {scheduler}: {error}; start one "
            f"(dask scheduler, or LocalCluster) and pass its tcp:// address"
        ) from None
    try:
        executor = client.get_executor()
        yield lambda: executor
    finally:
        client.close()


def run_tasks(
    tasks: Iterable[T],
    fn: Callable[[T], R],
    executor_factory: Callable[[], futures.Executor],
    on_result: Callable[[T, R], None],
    *,
    window: int = 64,
) -> None:
    """Run ``fn(task)`` for every task, ``on_result(task, result)`` as each finishes.

    At most ``window`` tasks are in flight (so a large design is not pickled at once); one
    with a :class:`SerialExecutor`, which runs a task as it is submitted, so that each
    result reaches ``on_result`` (and the disk) before the next task starts. A local
    pool broken by a dead worker is replaced (``executor_factory()`` again) and the unfinished
    tasks are submitted again, up to :data:`MAX_RESUBMITS` times each; any other error of a
    task stops the run and is raised here.
    """
    queue = list(tasks)
    queue.reverse()  # pop() from the end takes them in the given order
    executor = executor_factory()
    running: dict[futures.Future, T] = {}
    resubmits: dict[int, int] = {}

    def fill() -> None:
        limit = 1 if isinstance(executor, SerialExecutor) else window
        while queue and len(running) < limit:
            task = queue.pop()
            running[executor.submit(fn, task)] = task

    fill()
    while running:
        done, _ = futures.wait(running, return_when=futures.FIRST_COMPLETED)
        broken = False
        for future in done:
            task = running.pop(future)
            try:
                result = future.result()
            except BrokenProcessPool:
                broken = True
                count = resubmits[id(task)] = resubmits.get(id(task), 0) + 1
                if count > MAX_RESUBMITS:
                    raise SimError(
                        f"a task's worker died {count} times (out of memory?); "
                        f"rerun with fewer --workers"
                    ) from None
                queue.append(task)
                continue
            on_result(task, result)
        if broken:
            # Every task still in flight on the broken pool is lost with it: submit them again.
            queue.extend(running.values())
            running.clear()
            executor = executor_factory()
        fill()
