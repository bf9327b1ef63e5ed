"""Where the state points of a campaign run: local threads, or a Dask distributed cluster.

``mkt dem run --executor local`` (default) runs ``workers`` points at once in threads of
the runner; ``--executor dask --scheduler ADDRESS`` sends one task per point to an
existing Dask cluster (``tcp://host:8786`` or a scheduler JSON file, as written by
``dask-mpi --scheduler-file`` or ``dask scheduler --scheduler-file``).

How files move (the same for both executors):

* The point's **work directory** (chunk inputs, samples, restart files,
  ``progress.json``) lives in the campaign's ``workdir``, which must be on a file system
  shared by the runner and every Dask worker: a point whose worker died continues on
  another worker from the last restart file written there (its completed chunks are
  never run again).  Shipping restart files through the scheduler instead would move
  megabytes per chunk and still lose the chunk in progress; a shared scratch directory
  is what every cluster has.  The runner checks at start that each worker sees it.
* The **result record** is *returned by the task* and written by the runner alone
  (atomically, ``mkt.fileio``), while it holds the campaign lock: one writer per
  campaign, so a task that Dask runs twice (a worker lost after it finished, a task
  resubmitted after the runner was killed) can never write a result twice.  The output
  directory need not be shared.

A task is idempotent: it takes the point's lock (``<workdir>/<key>/point.lock``,
``flock``; on NFS Linux turns it into a POSIX lock, which the NFS lock service keeps
across hosts) and then resumes the point from ``progress.json``; a duplicate of a task
waits for the lock and then finds the chunks done (it only re-analyses them).  A point
whose task is cancelled (the runner was interrupted or died: the scheduler releases its
futures) stops its engine within a second and keeps its completed chunks.
"""
from __future__ import annotations

import fcntl
import os
import sys
import threading
import time
import uuid
from concurrent.futures import FIRST_COMPLETED, Future, ThreadPoolExecutor, wait
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Callable, Iterator

from ..errors import Failed, ToolMissing
from .params import RunSettings, StatePoint
from .runner import PointInterrupted, ProgressCallback, run_point
from .store import RESULT_SCHEMA

EXECUTORS = ("local", "dask")
DEFAULT_CONNECT_TIMEOUT = 10.0  # s: how long to try to reach a Dask scheduler
LOCK_POLL = 0.2                 # s: poll interval while waiting for a point's lock
CANCEL_POLL = 0.5               # s: how often a Dask task checks whether it was cancelled


# ---------------------------------------------------------------------------------------
# the task: one state point, idempotent

_thread_locks: dict[str, threading.Lock] = {}
_thread_locks_guard = threading.Lock()


@contextmanager
def point_lock(workdir: Path, stop: threading.Event | None = None) -> Iterator[None]:
    """Exclusive right to run the point in ``workdir`` (blocks until it is free).

    flock excludes other processes (and other hosts on a shared file system); the
    per-path thread lock excludes threads of this process (flock on NFS is a POSIX lock,
    which is per process).  Raises PointInterrupted if ``stop`` is set while waiting.
    """
    workdir.mkdir(parents=True, exist_ok=True)
    path = workdir / "point.lock"
    with _thread_locks_guard:
        tl = _thread_locks.setdefault(str(path.resolve()), threading.Lock())
    while not tl.acquire(timeout=LOCK_POLL):
        if stop is not None and stop.is_set():
            raise PointInterrupted(workdir.name)
    try:
        with open(path, "a+") as fh:
            while True:
                try:
                    fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
                    break
                except BlockingIOError:
                    if stop is not None and stop.is_set():
                        raise PointInterrupted(workdir.name) from None
                    time.sleep(LOCK_POLL)
            try:
                fh.seek(0)
                fh.truncate()
                fh.write(f"{os.getpid()} {os.uname().nodename}\n")
                fh.flush()
                yield
            finally:
                fcntl.flock(fh, fcntl.LOCK_UN)
    finally:
        tl.release()


def failed_record(sp: StatePoint, rs: RunSettings, seed: int, campaign: str,
                  exc: BaseException) -> dict[str, Any]:
    """Result record of a point whose run raised (a bug, a bad work directory)."""
    import traceback
    return {"schema": RESULT_SCHEMA, "status": "failed", "campaign": campaign,
            "key": sp.key, "state": {"phi": sp.phi, "e": sp.e, "mu": sp.mu},
            "error": f"{type(exc).__name__}: {exc}",
            "log_tail": "".join(traceback.format_exception(exc, limit=8)),
            "metadata": {"seed": seed, "N": rs.n_particles, "kn_star": rs.kn_star}}


def point_task(sp: StatePoint, rs: RunSettings, seed: int, workdir: Path, campaign: str, *,
               stop: threading.Event | None = None,
               progress: ProgressCallback | None = None) -> dict[str, Any]:
    """Run (or resume) one point under its lock; returns its result record.

    Any exception but PointInterrupted becomes a failed record (recorded, never fitted).
    """
    with point_lock(workdir, stop):
        try:
            return run_point(sp, rs, seed, workdir, campaign=campaign, stop=stop,
                             progress=progress)
        except PointInterrupted:
            raise
        except Exception as exc:
            return failed_record(sp, rs, seed, campaign, exc)


def _dask_task(fn: Callable[..., Any], *args: Any) -> Any:
    """``fn(*args, stop=event)`` on a Dask worker; the event is set (fn should then stop
    and raise PointInterrupted) when the scheduler cancels the task."""
    stop = threading.Event()
    done = threading.Event()
    try:  # thread-local: must be read in the task's own thread
        from distributed import get_worker
        from distributed.worker import thread_state
        worker, key = get_worker(), thread_state.key
    except Exception:  # not on a worker: nothing to watch
        worker = key = None
    if worker is not None:
        threading.Thread(target=_watch_cancel, args=(worker, key, stop, done), daemon=True,
                         name="mkt-dem-cancel-watch").start()
    try:
        return fn(*args, stop=stop)
    finally:
        done.set()


def _point_task_on_worker(sp: StatePoint, rs: RunSettings, seed: int, workdir: str,
                          campaign: str, *, stop: threading.Event) -> dict[str, Any]:
    return point_task(sp, rs, seed, Path(workdir), campaign, stop=stop)


def _watch_cancel(worker: Any, key: Any, stop: threading.Event, done: threading.Event
                  ) -> None:
    """Set ``stop`` once the scheduler no longer wants task ``key`` (runner gone, futures
    cancelled): the worker marks an executing task it was told to forget 'cancelled'
    but cannot interrupt its thread."""
    while not done.wait(CANCEL_POLL):
        try:
            ts = worker.state.tasks.get(key)
            state = ts.state if ts is not None else "forgotten"
        except Exception:
            return
        if state in ("cancelled", "released", "forgotten"):
            stop.set()
            return


def _sees_path(path: str) -> bool:
    return os.path.isfile(path)


# ---------------------------------------------------------------------------------------
# executors

class TaskLost(Exception):
    """A Dask task failed through no exception of its own (workers died running it)."""


class LocalExecutor:
    """``workers`` points at once in threads of this process (the engines are children)."""

    name = "local"
    reports_progress = True  # tasks call the progress callback themselves

    def __init__(self, workers: int, stop: threading.Event,
                 progress: ProgressCallback | None = None):
        self.slots = workers
        self._stop = stop
        self._progress = progress
        self._pool = ThreadPoolExecutor(max_workers=workers, thread_name_prefix="dem")

    def check_shared(self, workdir: Path) -> None:
        pass

    def submit(self, sp: StatePoint, rs: RunSettings, seed: int, workdir: Path,
               campaign: str) -> Future:
        """A shear state point (point_task)."""
        return self.submit_task(point_task, sp, rs, seed, workdir, campaign, name=sp.key)

    def submit_task(self, fn: Callable[..., Any], *args: Any, name: str = "") -> Future:
        """Any idempotent task ``fn(*args, stop=Event, progress=callback)`` (another
        flow type's point): it must stop with PointInterrupted when ``stop`` is set."""
        return self._pool.submit(fn, *args, stop=self._stop, progress=self._progress)

    def wait(self, handles: list, timeout: float) -> set:
        done, _ = wait(handles, timeout=timeout, return_when=FIRST_COMPLETED)
        return done

    def result(self, handle: Future) -> dict[str, Any]:
        return handle.result()

    def interrupt(self, handles: list) -> bool:
        """Ask running points to stop; False: their futures still complete (wait for them)."""
        self._stop.set()
        return False

    def close(self) -> None:
        self._pool.shutdown(wait=True)


def dask_client(scheduler: str, connect_timeout: float = DEFAULT_CONNECT_TIMEOUT):
    """A distributed.Client on ``scheduler`` (address or scheduler file).

    Raises ToolMissing without dask, ValueError for an empty address, Failed (naming the
    address) if no scheduler answers within ``connect_timeout`` seconds.
    """
    if not isinstance(scheduler, str) or not scheduler.strip():
        raise ValueError(f"--scheduler = {scheduler!r} is invalid: expected a Dask scheduler "
                         f"address (tcp://host:port) or a scheduler JSON file")
    if not connect_timeout > 0:
        raise ValueError(f"--connect-timeout = {connect_timeout!r} is invalid: valid range is "
                         f"> 0 seconds")
    try:
        from distributed import Client
    except ImportError:
        raise ToolMissing('the dask executor needs dask.distributed: '
                          'pip install "mkt[dask]" (or "dask[distributed]")') from None
    kw: dict[str, Any] = {"timeout": connect_timeout, "set_as_default": False}
    if Path(scheduler).is_file():
        kw["scheduler_file"] = scheduler
    else:
        kw["address"] = scheduler
    try:
        return Client(**kw)
    except (OSError, TimeoutError, ValueError) as exc:
        raise Failed(f"cannot reach the Dask scheduler at {scheduler!r} within "
                     f"{connect_timeout:g} s ({type(exc).__name__}: {exc})") from None


class DaskExecutor:
    """One task per point on a Dask cluster; progress is read from the shared workdir."""

    name = "dask"
    reports_progress = False

    def __init__(self, client, *, own_client: bool = False):
        self.client = client
        self._own = own_client
        self.slots = 1 << 30  # the scheduler queues them: submit every point at once

    def check_shared(self, workdir: Path) -> None:
        """Fail unless every worker sees a file the runner just wrote in ``workdir``."""
        workdir.mkdir(parents=True, exist_ok=True)
        probe = workdir / f".shared-probe-{uuid.uuid4().hex}"
        probe.write_text("mkt\n")
        try:
            seen = self.client.run(_sees_path, str(probe.resolve()))
        except Exception as exc:
            raise Failed(f"checking the Dask workers failed ({type(exc).__name__}: {exc}); "
                         f"every worker needs the mkt package (the same checkout and venv "
                         f"as the runner)") from None
        finally:
            probe.unlink(missing_ok=True)
        if not seen:  # e.g. batch jobs of dask-jobqueue still queued: points wait for them
            print(f"mkt dem: warning: the Dask cluster has no workers yet; the points wait "
                  f"for them (the shared-workdir check of {workdir} is skipped)",
                  file=sys.stderr)
            return
        blind = sorted(w for w, ok in seen.items() if not ok)
        if blind:
            raise Failed(f"the campaign workdir {workdir} is not visible on Dask worker(s) "
                         f"{blind}: it must be on a file system shared by the runner and "
                         f"every worker (set workdir in the campaign file)")

    def submit(self, sp: StatePoint, rs: RunSettings, seed: int, workdir: Path,
               campaign: str):
        """A shear state point (point_task on a worker)."""
        return self.submit_task(_point_task_on_worker, sp, rs, seed, str(workdir.resolve()),
                                campaign, name=f"{campaign}-{sp.key}")

    def submit_task(self, fn: Callable[..., Any], *args: Any, name: str = "task"):
        """Any idempotent task ``fn(*args, stop=Event)`` (module-level, picklable): the
        event is set when the task is cancelled; fn must then raise PointInterrupted.
        Its files must live in the shared workdir; its result is returned."""
        key = f"mkt-dem-{name}-{uuid.uuid4().hex[:8]}"
        return self.client.submit(_dask_task, fn, *args, key=key, pure=False)

    def wait(self, handles: list, timeout: float) -> set:
        # distributed.wait would need this client as the process-wide default
        deadline = time.monotonic() + timeout
        while True:
            done = {f for f in handles if f.done()}
            if done or time.monotonic() >= deadline:
                return done
            time.sleep(0.02)

    def result(self, handle) -> dict[str, Any]:
        """The task's record; PointInterrupted if it was stopped or cancelled (the point
        stays pending), TaskLost if it failed outside point_task (workers lost, mkt
        missing on a worker, ...): recorded as failed."""
        import asyncio
        import concurrent.futures

        from distributed import KilledWorker
        try:
            return handle.result()
        except PointInterrupted:
            raise
        except (asyncio.CancelledError, concurrent.futures.CancelledError):
            raise PointInterrupted(str(handle.key)) from None  # scheduler lost, cancelled
        except KilledWorker as exc:  # the point's task took down several workers
            raise TaskLost(f"KilledWorker: {exc}") from None
        except Exception as exc:
            raise TaskLost(f"{type(exc).__name__}: {exc}") from None

    def interrupt(self, handles: list) -> bool:
        """Cancel the tasks (their engines stop within ~1 s, chunks kept); True: done."""
        if handles:
            self.client.cancel(handles)
        return True

    def close(self) -> None:
        if self._own:
            self.client.close()


def make_executor(kind: str | Any = "local", *, workers: int = 1,
                  stop: threading.Event | None = None,
                  progress: ProgressCallback | None = None, scheduler: Any = None,
                  connect_timeout: float = DEFAULT_CONNECT_TIMEOUT):
    """An executor: 'local', 'dask' (with ``scheduler`` an address, a scheduler file or
    a distributed.Client), or an executor object (returned as is)."""
    if not isinstance(kind, str):
        return kind
    if kind not in EXECUTORS:
        raise ValueError(f"--executor = {kind!r} is invalid: valid values are {list(EXECUTORS)}")
    if kind == "local":
        if scheduler is not None:
            raise ValueError(f"--scheduler = {scheduler!r} is only used with --executor dask")
        return LocalExecutor(workers, stop or threading.Event(), progress)
    if scheduler is None:
        raise ValueError("--executor dask needs --scheduler ADDRESS (tcp://host:port or a "
                         "scheduler JSON file)")
    if not isinstance(scheduler, str):  # a distributed.Client
        return DaskExecutor(scheduler)
    return DaskExecutor(dask_client(scheduler, connect_timeout), own_client=True)

