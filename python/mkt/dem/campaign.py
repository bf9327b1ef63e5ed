"""Campaigns: a grid of state points with common run settings, run in parallel, resumable.

Campaign file (TOML, in dem_calibration/campaigns/), see docs/dem.md::

    name = "mu0_e0.9"              # default: file stem
    description = "..."
    output = "data/mu0_e0.9"       # results; relative to dem_calibration/ (default data/<name>)
    workdir = "runs/dem/mu0_e0.9"  # scratch; relative to the repository (default runs/dem/<name>)
    workers = 1                    # state points run at the same time
    seed = 10007                   # base seed, a prime > 10000

    [[grid]]                       # one or more grids; the union of their products is run
    phi = [0.1, 0.2, 0.3]
    e = [0.9]
    mu = [0.0]

    [run]                          # RunSettings fields (mkt.dem.params.RunSettings)
    n_particles = 2048
    kn_star = 1e6
    ...

Each state point's seed is next_prime(seed + crc32(key) % 1000000), so it does not
depend on the other points of the grid.  Results: one JSON file per point in the
output directory, written atomically as soon as the point finishes, plus
summary.csv (regenerated) and campaign.json (the parsed campaign).
"""
from __future__ import annotations

import csv
import fcntl
import io
import itertools
import os
import signal
import sys
import threading
import time
import tomllib
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator

from .inputs import REPO_ROOT
from .params import RunSettings, StatePoint, is_prime, next_prime
from .runner import PointInterrupted, reanalyse_point
from .store import atomic_write_json, atomic_write_text, load_results, read_json

DEM_DIR = REPO_ROOT / "dem_calibration"
CAMPAIGN_DIR = DEM_DIR / "campaigns"
TOP_KEYS = {"name", "description", "output", "workdir", "workers", "seed", "grid", "run"}
GRID_KEYS = {"phi", "e", "mu"}
PROGRESS_POLL = 2.0  # s between reads of the progress files of remote (Dask) points


class PointFiles:
    """Per-point seed, result file and work directory of a campaign with ``seed``,
    ``output`` and ``workdir`` (the points are anything with a ``key``)."""

    def seed_for(self, sp: Any) -> int:
        """The point's seed: the next prime after seed + crc32(key) mod 1e6."""
        return next_prime(self.seed + zlib.crc32(sp.key.encode()) % 1_000_000)

    def result_path(self, sp: Any) -> Path:
        return self.output / f"{sp.key}.json"

    def point_workdir(self, sp: Any) -> Path:
        return self.workdir / sp.key


@dataclass
class Campaign(PointFiles):
    name: str
    path: Path
    points: list[StatePoint]
    settings: RunSettings
    output: Path
    workdir: Path
    workers: int = 1
    seed: int = 10007
    description: str = ""
    raw: dict[str, Any] = field(default_factory=dict)


def resolve_campaign_path(spec: str | Path) -> Path:
    """A campaign file path, or a name looked up in dem_calibration/campaigns/."""
    p = Path(spec)
    candidates = [p, CAMPAIGN_DIR / p, CAMPAIGN_DIR / f"{p}.toml"]
    for c in candidates:
        if c.is_file():
            return c.resolve()
    raise ValueError(f"campaign file {str(spec)!r} not found (looked at "
                     f"{', '.join(str(c) for c in candidates)})")


def _as_list(name: str, v: Any) -> list:
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return [v]
    if not isinstance(v, list) or not v:
        raise ValueError(f"grid {name} = {v!r} is invalid: expected a number or a non-empty list")
    return v


def read_campaign_toml(path: Path, top_keys: set[str]) -> dict[str, Any]:
    """The tables of a campaign file; ValueError for malformed TOML or a top-level key
    not in ``top_keys``."""
    try:
        raw = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"campaign file {path}: malformed TOML: {exc}") from None
    unknown = sorted(set(raw) - top_keys)
    if unknown:
        raise ValueError(f"campaign file {path}: unknown key(s) {unknown}; valid keys are "
                         f"{sorted(top_keys)}")
    return raw


def load_campaign(spec: str | Path) -> Campaign:
    """Parse and validate a campaign file; raises ValueError with a clear message."""
    path = resolve_campaign_path(spec)
    raw = read_campaign_toml(path, TOP_KEYS)
    name = raw.get("name", path.stem)
    if not isinstance(name, str) or not name or "/" in name:
        raise ValueError(f"campaign name = {name!r} is invalid: expected a non-empty string "
                         f"without '/'")
    grids = raw.get("grid")
    if grids is None:
        raise ValueError(f"campaign file {path}: no [grid] (or [[grid]]) table with phi, e, mu")
    if isinstance(grids, dict):
        grids = [grids]
    points: list[StatePoint] = []
    seen: set[str] = set()
    for g in grids:
        if not isinstance(g, dict):
            raise ValueError(f"campaign file {path}: grid entries must be tables")
        bad = sorted(set(g) - GRID_KEYS)
        missing = sorted(GRID_KEYS - set(g))
        if bad or missing:
            raise ValueError(f"campaign file {path}: grid keys must be exactly phi, e, mu "
                             f"(unknown {bad}, missing {missing})")
        for phi, e, mu in itertools.product(_as_list("phi", g["phi"]), _as_list("e", g["e"]),
                                            _as_list("mu", g["mu"])):
            sp = StatePoint(phi, e, mu)
            if sp.key not in seen:
                seen.add(sp.key)
                points.append(sp)
    run = raw.get("run", {})
    if not isinstance(run, dict):
        raise ValueError(f"campaign file {path}: [run] must be a table")
    settings = RunSettings.from_dict(run)
    seed = raw.get("seed", 10007)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed <= 10000 or not is_prime(seed):
        raise ValueError(f"seed = {seed!r} is invalid: valid values are primes > 10000")
    workers = raw.get("workers", 1)
    if isinstance(workers, bool) or not isinstance(workers, int) or not 1 <= workers <= 64:
        raise ValueError(f"workers = {workers!r} is invalid: valid range is 1 <= workers <= 64")
    output = Path(raw.get("output", f"data/{name}"))
    output = output if output.is_absolute() else DEM_DIR / output
    workdir = Path(raw.get("workdir", f"runs/dem/{name}"))
    workdir = workdir if workdir.is_absolute() else REPO_ROOT / workdir
    points.sort(key=lambda s: (s.mu, s.e, s.phi))
    return Campaign(name=name, path=path, points=points, settings=settings, output=output,
                    workdir=workdir, workers=workers, seed=seed,
                    description=str(raw.get("description", "")), raw=raw)


# ---------------------------------------------------------------------------------------
# status

@dataclass
class PointStatus:
    point: StatePoint
    status: str               # done | failed | pending
    strain: float = 0.0       # strain simulated so far (pending) or total (done)
    detail: str = ""


def point_status(c: Campaign, sp: StatePoint) -> PointStatus:
    rp = c.result_path(sp)
    if rp.exists():
        try:
            d = read_json(rp)
        except Exception:
            d = {}
        if d.get("status") == "done":
            r = d["results"]
            return PointStatus(sp, "done", d["steady"]["total_strain"],
                               f"T*={r['T_star']['mean']:.4g} p*={r['p_star']['mean']:.4g} "
                               f"tau/p={r['eta']['mean']:.4f} ({d['stop_reason']})")
        if d.get("status") == "failed":
            return PointStatus(sp, "failed", 0.0, d.get("error", ""))
    prog = c.point_workdir(sp) / "progress.json"
    strain = 0.0
    if prog.exists():
        try:
            from .params import ContactParameters
            p = read_json(prog)
            strain = p["chunks_done"] * ContactParameters.derive(sp, c.settings).strain_per_chunk
        except Exception:
            pass
    return PointStatus(sp, "pending", strain, "started" if strain > 0 else "")


def campaign_status(c: Campaign) -> list[PointStatus]:
    return [point_status(c, sp) for sp in c.points]


def format_status(c: Campaign, rows: list[PointStatus]) -> str:
    counts = {s: sum(r.status == s for r in rows) for s in ("done", "failed", "pending")}
    out = io.StringIO()
    out.write(f"campaign {c.name} ({c.path})\n  results: {c.output}\n  workdir: {c.workdir}\n")
    lock = _lock_holder(c)
    out.write(f"  runner: {'running (pid ' + lock + ')' if lock else 'not running'}\n")
    out.write(f"  {len(rows)} points: {counts['done']} done, {counts['failed']} failed, "
              f"{counts['pending']} pending\n")
    for r in rows:
        s = r.point
        strain = f"{r.strain:6.1f}" if r.strain else "     -"
        out.write(f"  {s.key:28s} {r.status:8s} strain {strain}  {r.detail}\n")
    return out.getvalue()


# ---------------------------------------------------------------------------------------
# running

class CampaignLocked(RuntimeError):
    pass


def _lock_path(c: Campaign) -> Path:
    return c.workdir / "campaign.lock"


def _lock_holder(c: Campaign) -> str:
    """pid of the runner holding the campaign lock, or ''."""
    lp = _lock_path(c)
    if not lp.exists():
        return ""
    with open(lp, "a+") as fh:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            fh.seek(0)
            return fh.read().strip() or "?"
        fcntl.flock(fh, fcntl.LOCK_UN)
    return ""


class _Lock:
    """The campaign's exclusive flock on ``workdir/campaign.lock`` holding the runner's
    pid (any campaign with a ``workdir``); CampaignLocked if another process holds it."""

    def __init__(self, c: Campaign):
        self.path = _lock_path(c)
        self.fh = None

    def __enter__(self):
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self.fh = open(self.path, "a+")
        try:
            fcntl.flock(self.fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            self.fh.seek(0)
            pid = self.fh.read().strip()
            self.fh.close()
            raise CampaignLocked(f"campaign is already being run by another process "
                                 f"(pid {pid or '?'}; lock {self.path})") from None
        self.fh.seek(0)
        self.fh.truncate()
        self.fh.write(f"{os.getpid()}\n")
        self.fh.flush()
        return self

    def __exit__(self, *exc):
        self.fh.seek(0)
        self.fh.truncate()
        fcntl.flock(self.fh, fcntl.LOCK_UN)
        self.fh.close()


SUMMARY_FIELDS = ["phi", "e", "mu", "status", "T_star", "T_star_sem", "p_star", "p_star_sem",
                  "tau_star", "tau_star_sem", "eta", "eta_sem", "start_strain",
                  "averaged_strain", "total_strain", "converged", "N", "kn_star", "seed"]


def write_summary(c: Campaign) -> Path:
    """Regenerate summary.csv in the output directory from the point files."""
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=SUMMARY_FIELDS, lineterminator="\n")
    w.writeheader()
    for d in load_results(c.output, include_failed=True):
        row: dict[str, Any] = {**d["state"], "status": d["status"],
                               "seed": d["metadata"]["seed"], "N": d["metadata"]["N"],
                               "kn_star": d["metadata"]["kn_star"]}
        if d["status"] == "done":
            for q in ("T_star", "p_star", "tau_star", "eta"):
                row[q] = f"{d['results'][q]['mean']:.6g}"
                row[q + "_sem"] = f"{d['results'][q]['sem']:.3g}"
            row.update(start_strain=f"{d['steady']['start_strain']:.2f}",
                       averaged_strain=f"{d['steady']['averaged_strain']:.2f}",
                       total_strain=f"{d['steady']['total_strain']:.2f}",
                       converged=d["converged"])
        w.writerow(row)
    path = c.output / "summary.csv"
    atomic_write_text(path, buf.getvalue())
    return path


@dataclass
class RunReport:
    done: int = 0
    failed: int = 0
    skipped: int = 0
    interrupted: bool = False
    failures: list[str] = field(default_factory=list)


def _extendable(c: Campaign, sp: StatePoint) -> bool:
    """Done without reaching its target, and the campaign's budget is now larger."""
    from .params import ContactParameters
    try:
        d = read_json(c.result_path(sp))
    except Exception:
        return False
    if d.get("status") != "done" or d.get("converged"):
        return False
    chunk = ContactParameters.derive(sp, c.settings).strain_per_chunk
    return d["steady"]["total_strain"] < c.settings.max_strain - 0.5 * chunk - 1e-9


def pending_points(c: Campaign, retry_failed: bool = False, extend: bool = False
                   ) -> list[StatePoint]:
    """Points to run: pending ones, failed ones if retry_failed, and with extend the
    finished ones that spent their budget without reaching the target when the
    campaign's max_strain has since been raised (they continue from their chunks)."""
    out = []
    for sp in c.points:
        st = point_status(c, sp).status
        if (st == "pending" or (st == "failed" and retry_failed)
                or (st == "done" and extend and _extendable(c, sp))):
            out.append(sp)
    return out


def run_campaign(c: Campaign, *, workers: int | None = None, retry_failed: bool = False,
                 extend: bool = False, progress: bool = True,
                 stop: threading.Event | None = None, executor: Any = "local",
                 scheduler: Any = None,
                 connect_timeout: float | None = None) -> RunReport:
    """Run every pending point of campaign c (see module doc); resumable at any time.

    executor: "local" (``workers`` threads here), "dask" (one task per point on the Dask
    cluster at ``scheduler``: an address, a scheduler file or a distributed.Client; the
    workdir must be shared, see mkt.dem.executor), or an executor object.  Either way
    each result is returned by its task and written here, atomically, exactly once.

    SIGINT/SIGTERM (when called from the main thread) stop the engines, keep the
    completed chunks and return with interrupted=True; points in progress stay pending.
    """
    from tqdm import tqdm

    from .executor import DEFAULT_CONNECT_TIMEOUT, TaskLost, failed_record, make_executor
    from .params import ContactParameters

    workers = workers or c.workers
    stop = stop or threading.Event()
    report = RunReport()
    with _Lock(c):
        c.output.mkdir(parents=True, exist_ok=True)
        _remove_stale_temporaries(c)
        atomic_write_json(c.output / "campaign.json",
                          {"name": c.name, "file": str(c.path), "description": c.description,
                           "campaign": c.raw})
        todo = pending_points(c, retry_failed, extend)
        report.skipped = len(c.points) - len(todo)
        if not todo:
            write_summary(c)
            return report
        running: dict[str, str] = {}
        running_lock = threading.Lock()
        bar = None

        def on_progress(key: str, strain: float, budget: float, msg: str) -> None:
            with running_lock:
                running[key] = f"{key} {strain:.0f}/{budget:.0f} {msg}"
                text = " | ".join(running.values())
            if progress:
                bar.set_postfix_str(text, refresh=True)
            else:  # one line per chunk, for log files
                print(f"{_stamp()} {key}: strain {strain:.1f}/{budget:.0f} {msg}",
                      file=sys.stderr, flush=True)

        ex = make_executor(executor, workers=workers, stop=stop, progress=on_progress,
                           scheduler=scheduler,
                           connect_timeout=(DEFAULT_CONNECT_TIMEOUT if connect_timeout is None
                                            else connect_timeout))
        seen_chunks: dict[str, int] = {}
        next_poll = 0.0

        def poll_progress(keys: list[StatePoint]) -> None:
            """Remote tasks: progress from the progress.json files in the shared workdir."""
            for sp in keys:
                try:
                    n = read_json(c.point_workdir(sp) / "progress.json")["chunks_done"]
                except Exception:
                    continue
                if seen_chunks.get(sp.key) != n:
                    seen_chunks[sp.key] = n
                    per = ContactParameters.derive(sp, c.settings).strain_per_chunk
                    on_progress(sp.key, n * per, c.settings.max_strain, f"({ex.name})")

        old = _install_signal_handlers(stop)
        try:
            ex.check_shared(c.workdir)
            bar = tqdm(total=len(todo), desc=f"dem {c.name}", unit="pt",
                       disable=not progress, dynamic_ncols=True, file=sys.stderr)
            futs: dict[Any, StatePoint] = {}
            queue = list(todo)
            while queue or futs:
                while queue and len(futs) < ex.slots and not stop.is_set():
                    sp = queue.pop(0)
                    futs[ex.submit(sp, c.settings, c.seed_for(sp), c.point_workdir(sp),
                                   c.name)] = sp
                if not futs:
                    break
                done = ex.wait(list(futs), 0.5)
                for f in done:
                    sp = futs.pop(f)
                    try:
                        res = ex.result(f)
                    except PointInterrupted:
                        report.interrupted = True
                        continue
                    except TaskLost as exc:
                        res = failed_record(sp, c.settings, c.seed_for(sp), c.name, exc)
                    # the one writer of results: atomic, once per point
                    atomic_write_json(c.result_path(sp), res)
                    write_summary(c)
                    with running_lock:
                        running.pop(sp.key, None)
                    if res["status"] == "done":
                        report.done += 1
                    else:
                        report.failed += 1
                        report.failures.append(f"{sp.key}: {res.get('error')}")
                    bar.update(1)
                    if not progress:
                        print(f"{_stamp()} {sp.key}: {_one_line(res)}", file=sys.stderr,
                              flush=True)
                if not ex.reports_progress and time.monotonic() >= next_poll:
                    poll_progress(list(futs.values()))
                    next_poll = time.monotonic() + PROGRESS_POLL
                if stop.is_set():
                    report.interrupted = True
                    if ex.interrupt(list(futs)):  # remote tasks: cancelled, not awaited
                        futs.clear()
        finally:
            _restore_signal_handlers(old)
            if bar is not None:
                bar.close()
            ex.close()
    return report


def _remove_stale_temporaries(c: Campaign) -> None:
    """Temporary files of atomic writes cut short by kill -9 (we hold the lock: no writer)."""
    dirs = [c.output] + [c.point_workdir(sp) for sp in c.points]
    for d in dirs:
        if d.is_dir():
            for f in d.glob(".*.tmp"):
                f.unlink(missing_ok=True)


def _stamp() -> str:
    import datetime
    return datetime.datetime.now().strftime("%Y-%m-%d %H:%M:%S")


def _one_line(res: dict[str, Any]) -> str:
    if res["status"] != "done":
        return f"FAILED: {res.get('error')}"
    r = res["results"]
    return (f"done ({res['stop_reason']}, {res['steady']['total_strain']:.0f} strain, "
            f"steady from {res['steady']['start_strain']:.1f}): "
            f"T*={r['T_star']['mean']:.4g}±{r['T_star']['sem']:.2g} "
            f"p*={r['p_star']['mean']:.4g}±{r['p_star']['sem']:.2g} "
            f"tau/p={r['eta']['mean']:.4f}±{r['eta']['sem']:.2g}")


def _install_signal_handlers(stop: threading.Event, label: str = "mkt dem"):
    """SIGINT/SIGTERM set ``stop`` (engines are stopped, completed chunks kept; the
    message starts with ``label``); a second signal raises KeyboardInterrupt.  Returns
    the previous handlers (None outside the main thread: nothing installed)."""
    if threading.current_thread() is not threading.main_thread():
        return None

    def handler(signum, frame):
        if stop.is_set():  # second signal: leave at once (engines die with their parent)
            raise KeyboardInterrupt
        stop.set()
        print(f"\n{label}: {signal.Signals(signum).name} received: stopping the runs "
              f"(completed chunks are kept; run again to resume)", file=sys.stderr)

    old = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    for s in old:
        signal.signal(s, handler)
    return old


def _restore_signal_handlers(old) -> None:
    if old:
        for s, h in old.items():
            signal.signal(s, h)


def reanalyse_campaign(c: Campaign) -> int:
    """Recompute every finished point's result from its kept samples; returns the count."""
    n = 0
    with _Lock(c):
        for sp in c.points:
            rp = c.result_path(sp)
            if not rp.exists():
                continue
            old = read_json(rp)
            if old.get("status") != "done":
                continue
            res = reanalyse_point(sp, c.settings, c.seed_for(sp), c.point_workdir(sp),
                                  campaign=c.name, previous=old)
            atomic_write_json(rp, res)
            n += 1
        write_summary(c)
    return n


def iter_results(c: Campaign) -> Iterator[dict[str, Any]]:
    """Finished ("done") results of the campaign's points (failed ones are left out)."""
    for sp in c.points:
        rp = c.result_path(sp)
        if rp.exists():
            d = read_json(rp)
            if d.get("status") == "done":
                yield d
