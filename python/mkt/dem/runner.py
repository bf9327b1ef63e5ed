"""One state point: shear in chunks of strain until converged or the budget is spent.

Work directory layout (one per state point)::

    progress.json          chunks completed, wall time, seed (written atomically)
    init.data              initial configuration (chunk 0)
    chunk_0003.in/.out     input script and engine output of chunk 3
    samples_0003.dat       sampled records of chunk 3
    restart_0003.bin       state at the end of chunk 3 (only the newest is kept)

A chunk counts as done only after its samples were checked and progress.json was
replaced; files of a chunk that did not complete (kill -9, power cut) are deleted
on resume and the chunk is run again from the previous restart file.
"""
from __future__ import annotations

import datetime as _dt
import math
import platform
import re
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from . import engine as _engine
from .initial import initial_velocities, random_packing, write_data_file
from .inputs import shear_script
from .params import ContactParameters, RunSettings, StatePoint
from .samples import Series, build_series, read_records
from .stats import blocking, ratio_blocking, steady_start
from .store import RESULT_SCHEMA, atomic_write_json, read_json

PROGRESS_VERSION = 1
# settings that determine the simulated trajectory: if one of them changes, the
# chunks already run cannot be continued and the point starts over.  The others
# (stopping rules, analysis) may change between resumes.
TRAJECTORY_SETTINGS = ("n_particles", "kn_star", "kt_over_kn", "dt_fraction", "diameter",
                       "density", "shear_rate", "chunk_strain", "sample_every",
                       "samples_per_record", "velocity_noise", "skin_fraction")


def open_progress(workdir: Path, identity: dict[str, Any], fresh: dict[str, Any]
                  ) -> dict[str, Any]:
    """The progress record of a point's work directory (``progress.json``).

    An existing record must hold ``identity`` (the entries that fix the simulated
    trajectory: state, settings, seed, format version), otherwise ValueError: its chunks
    cannot be continued. A new one is ``identity`` plus ``fresh`` (the counters), written
    atomically. Used by every chunked DEM runner (shear, wall-bounded flows, cooling).
    """
    prog_file = workdir / "progress.json"
    if prog_file.exists():
        prog = read_json(prog_file)
        if any(prog.get(k) != v for k, v in identity.items()):
            held = {k: prog.get(k) for k in identity}
            raise ValueError(
                f"work directory {workdir} holds a run of {held}, which differs from the "
                f"requested {identity}; delete the directory to start this point over, or "
                f"use another workdir")
        return prog
    prog = {**identity, **fresh}
    atomic_write_json(prog_file, prog)
    return prog


def _identity(rs: RunSettings) -> dict[str, Any]:
    d = rs.to_dict()
    return {k: d[k] for k in TRAJECTORY_SETTINGS}
SERIES_BIN_STRAIN = 0.5  # strain per point of the coarse series stored with a result

ProgressCallback = Callable[[str, float, float, str], None]


class PointInterrupted(Exception):
    """The run of a state point was stopped on request; its progress is kept."""


class RunFailed(Exception):
    """A chunk failed or diverged; message says why, log_tail holds the engine output."""

    def __init__(self, message: str, log_tail: str = ""):
        super().__init__(message)
        self.log_tail = log_tail


def _mkt_version() -> str:
    try:
        from importlib.metadata import version
        return version("mkt")
    except Exception:  # pragma: no cover
        return "unknown"


@dataclass
class Summary:
    """Statistics of the steady part of a run (scaled quantities)."""

    values: dict[str, dict[str, float]]
    start_strain: float
    settled: bool
    averaged_strain: float
    total_strain: float
    n_records: int
    reliable: bool


def summarise(series: Series, rs: RunSettings) -> Summary | None:
    """Steady-state start (MSER on T*, p*, tau*) and block-averaged means with errors.

    Returns None while there are too few records after the minimum transient.
    """
    n = len(series)
    if n < 16:
        return None
    strain = series.strain
    rec_strain = (strain[-1] - strain[0]) / max(n - 1, 1)
    first = int(np.searchsorted(strain, strain[0] - rec_strain + rs.min_transient_strain))
    if n - first < 16:
        return None
    batch = max(1, int(round(rs.mser_batch_strain / rec_strain)))
    cut, settled = steady_start({"T": series.T[first:], "p": series.p[first:],
                                 "tau": series.tau[first:]}, batch)
    start = first + cut
    if n - start < 16:
        return None
    sl = slice(start, None)
    vals: dict[str, dict[str, float]] = {}
    reliable = True
    for name, arr in (("T_star", series.T), ("p_star", series.p), ("tau_star", series.tau),
                      ("p_contact_star", series.p_c), ("tau_contact_star", series.tau_c),
                      ("pxx_star", series.pxx), ("pyy_star", series.pyy),
                      ("pzz_star", series.pzz)):
        b = blocking(arr[sl])
        vals[name] = _entry(b, rec_strain)
        if name in ("T_star", "p_star", "tau_star"):
            reliable &= b.reliable
    b = ratio_blocking(series.tau[sl], series.p[sl])
    vals["eta"] = _entry(b, rec_strain)
    reliable &= b.reliable
    t0 = strain[start - 1] if start > 0 else strain[0] - rec_strain
    return Summary(vals, float(t0), settled, float(strain[-1] - t0),
                   float(strain[-1]), n - start, reliable)


def _entry(b, rec_strain: float) -> dict[str, float]:
    rel = abs(b.sem / b.mean) if b.mean != 0 else math.inf
    return {"mean": b.mean, "sem": b.sem, "rel_sem": rel, "blocks": b.n_blocks,
            "block_strain": b.block_length * rec_strain}


TARGET_NAMES = {"p": "p_star", "T": "T_star", "tau": "tau_star", "eta": "eta"}


def converged(s: Summary | None, rs: RunSettings, chunk_strain: float = 0.0) -> bool:
    """Target reached: steady state found, enough averaged strain, errors below target.

    Strain limits are met to within half a chunk (chunks hold whole records).
    """
    if s is None or not s.settled or not s.reliable:
        return False
    slack = 0.5 * chunk_strain + 1e-9
    if s.total_strain < rs.min_strain - slack or s.averaged_strain < rs.min_steady_strain - slack:
        return False
    return all(s.values[TARGET_NAMES[q]]["rel_sem"] <= rs.target_rel_err
               for q in rs.target_quantities)


def coarse_series(series: Series, bin_strain: float = SERIES_BIN_STRAIN) -> dict[str, list]:
    """Bin averages of the scaled series over ``bin_strain`` (for plots of transients)."""
    n = len(series)
    if n == 0:
        return {}
    rec = (series.strain[-1] - series.strain[0]) / max(n - 1, 1) if n > 1 else bin_strain
    per = max(1, int(round(bin_strain / rec)))
    m = (n // per) * per
    out: dict[str, list] = {"strain": series.strain[per - 1:m:per].round(4).tolist()}
    for name, arr in (("T_star", series.T), ("p_star", series.p), ("tau_star", series.tau)):
        out[name] = arr[:m].reshape(-1, per).mean(axis=1).round(6).tolist()
    return out


def _chunk_files(wd: Path, k: int) -> dict[str, Path]:
    return {"in": wd / f"chunk_{k:04d}.in", "out": wd / f"chunk_{k:04d}.out",
            "samples": wd / f"samples_{k:04d}.dat", "restart": wd / f"restart_{k:04d}.bin"}


_CHUNK_RE = re.compile(r"^(chunk|samples|restart)_(\d{4})\.")


def _cleanup_incomplete(wd: Path, chunks_done: int) -> None:
    """Delete files of chunks >= chunks_done and restart files older than the newest."""
    for f in wd.iterdir():
        m = _CHUNK_RE.match(f.name)
        if not m:
            continue
        k = int(m.group(2))
        if k >= chunks_done or (m.group(1) == "restart" and k < chunks_done - 1):
            f.unlink(missing_ok=True)


def _check_chunk(files: dict[str, Path], expected_records: int, n_particles: int) -> np.ndarray:
    out = files["out"].read_text(errors="replace") if files["out"].exists() else ""
    err = [ln for ln in out.splitlines() if ln.startswith("ERROR")]
    if err:
        raise RunFailed(f"engine error: {err[0]}", _engine.tail(files["out"]))
    if not files["samples"].exists() or not files["restart"].exists():
        raise RunFailed("engine finished without samples or restart file",
                        _engine.tail(files["out"]))
    rec = read_records(files["samples"])
    if len(rec) != expected_records:
        raise RunFailed(f"chunk wrote {len(rec)} records, expected {expected_records}",
                        _engine.tail(files["out"]))
    if not np.all(np.isfinite(rec)):
        raise RunFailed("non-finite values in the sampled stresses (diverged)",
                        _engine.tail(files["out"]))
    m = re.findall(r"^\s*\d+\s+(\d+)\s+\S+\s+\S+\s+\S+\s*$", out, flags=re.M)
    if m and int(m[-1]) != n_particles:
        raise RunFailed(f"atoms lost: {m[-1]} of {n_particles} left", _engine.tail(files["out"]))
    return rec


def _dangerous_builds(out: Path) -> int:
    try:
        m = re.findall(r"Dangerous builds = (\d+)", out.read_text(errors="replace"))
    except OSError:
        return 0
    return int(m[-1]) if m else 0


def run_point(sp: StatePoint, rs: RunSettings, seed: int, workdir: Path, *,
              campaign: str = "", stop: threading.Event | None = None,
              engine: Path | None = None, progress: ProgressCallback | None = None
              ) -> dict[str, Any]:
    """Run (or resume) one state point; returns its result record (status done/failed).

    Raises PointInterrupted if ``stop`` is set before the point finished; the
    completed chunks are kept and a later call resumes after the last of them.
    """
    workdir.mkdir(parents=True, exist_ok=True)
    cp = ContactParameters.derive(sp, rs)
    engine = engine or _engine.find_engine()
    _engine.kill_stale(workdir / "engine.pid")
    prog_file = workdir / "progress.json"
    prog = open_progress(workdir, {"version": PROGRESS_VERSION, "state": _state(sp),
                                   "trajectory": _identity(rs), "seed": seed},
                         {"chunks_done": 0, "wall_time": 0.0, "dangerous_builds": 0,
                          "started": _now()})
    _cleanup_incomplete(workdir, prog["chunks_done"])

    expected = cp.steps_per_chunk // cp.steps_per_record
    records = [read_records(_chunk_files(workdir, k)["samples"])
               for k in range(prog["chunks_done"])]
    series = _series(records, rs, cp)
    summary = summarise(series, rs) if len(series) else None
    key = sp.key
    try:
        while True:
            total = prog["chunks_done"] * cp.strain_per_chunk
            if converged(summary, rs, cp.strain_per_chunk):
                reason = "target reached"
                break
            if total >= rs.max_strain - 0.5 * cp.strain_per_chunk - 1e-9:
                reason = "strain budget spent"
                break
            if stop is not None and stop.is_set():
                raise PointInterrupted(key)
            k = prog["chunks_done"]
            if progress:
                progress(key, total, rs.max_strain, _progress_msg(summary, rs))
            files = _chunk_files(workdir, k)
            if k == 0:
                x = random_packing(rs.n_particles, cp.box, rs.diameter, seed)
                v = initial_velocities(x, cp.box, rs.shear_rate, rs.diameter,
                                       rs.velocity_noise, seed)
                write_data_file(workdir / "init.data", x, v, cp.box, rs.diameter, rs.density)
                script = shear_script(sp, rs, cp, chunk_index=k, nsteps=cp.steps_per_chunk,
                                      samples_file=files["samples"].name,
                                      restart_out=files["restart"].name, data_file="init.data")
            else:
                script = shear_script(sp, rs, cp, chunk_index=k, nsteps=cp.steps_per_chunk,
                                      samples_file=files["samples"].name,
                                      restart_out=files["restart"].name,
                                      restart_in=_chunk_files(workdir, k - 1)["restart"].name)
            files["in"].write_text(script)
            res = _engine.run_engine(files["in"], workdir, ranks=rs.ranks, engine=engine,
                                     output=files["out"], stop=stop)
            if res.interrupted:
                raise PointInterrupted(key)
            if res.returncode != 0:
                raise RunFailed(f"engine exited with code {res.returncode}",
                                _engine.tail(files["out"]))
            rec = _check_chunk(files, expected, rs.n_particles)
            records.append(rec)
            series = _series(records, rs, cp)
            _check_divergence(series, files["out"])
            prog["chunks_done"] = k + 1
            prog["wall_time"] += res.wall_time
            prog["dangerous_builds"] += _dangerous_builds(files["out"])
            atomic_write_json(prog_file, prog)
            _cleanup_incomplete(workdir, prog["chunks_done"])
            summary = summarise(series, rs)
    except RunFailed as exc:
        return _failed(sp, rs, cp, seed, campaign, engine, prog, str(exc), exc.log_tail)
    if summary is None:
        return _failed(sp, rs, cp, seed, campaign, engine, prog,
                       "strain budget spent before a steady state could be analysed", "")
    return _done(sp, rs, cp, seed, campaign, engine, prog, summary, series, reason)


def _progress_msg(s: Summary | None, rs: RunSettings) -> str:
    if s is None:
        return "transient"
    errs = " ".join(f"{q}:{100 * s.values[TARGET_NAMES[q]]['rel_sem']:.1f}%"
                    for q in rs.target_quantities)
    return f"avg {s.averaged_strain:.0f} {errs}"


def _series(records: list[np.ndarray], rs: RunSettings, cp: ContactParameters) -> Series:
    r = np.vstack(records) if records else np.zeros((0, 12))
    return build_series(r, n_particles=rs.n_particles, mass=cp.mass, volume=cp.box ** 3,
                        dt=cp.dt, shear_rate=rs.shear_rate, diameter=rs.diameter,
                        density=rs.density)


def _check_divergence(series: Series, out: Path) -> None:
    bad = ~np.isfinite(series.T) | (series.T > 1e8) | (series.T <= 0)
    if np.any(bad):
        raise RunFailed("granular temperature non-finite, non-positive or > 1e8 (gammadot d)^2 "
                        "(diverged)", _engine.tail(out))
    if np.nanmax(series.drift) > 1e-6:
        raise RunFailed(f"peculiar momentum not conserved (|<v'>|/sqrt(T) = "
                        f"{np.nanmax(series.drift):.2e}): Lees-Edwards boundary broken",
                        _engine.tail(out))


def _state(sp: StatePoint) -> dict[str, float]:
    return {"phi": sp.phi, "e": sp.e, "mu": sp.mu}


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def _metadata(rs: RunSettings, cp: ContactParameters, seed: int, engine: Path,
              prog: dict[str, Any]) -> dict[str, Any]:
    return {
        "engine": str(engine),
        "engine_version": _engine.engine_version(str(engine)),
        "mkt_version": _mkt_version(),
        "host": platform.node(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "started": prog.get("started"),
        "finished": _now(),
        "wall_time_s": round(prog.get("wall_time", 0.0), 2),
        "chunks": prog.get("chunks_done", 0),
        "N": rs.n_particles,
        "kn_star": rs.kn_star,
        "gammadot_hat": rs.gammadot_hat,
        "dt_over_tc": rs.dt_fraction,
        "contact": cp.to_dict(),
        "seed": seed,
        "ranks": rs.ranks,
        "dangerous_builds": prog.get("dangerous_builds", 0),
        "settings": rs.to_dict(),
    }


def _done(sp, rs, cp, seed, campaign, engine, prog, s: Summary, series: Series,
          reason: str) -> dict[str, Any]:
    return {
        "schema": RESULT_SCHEMA,
        "status": "done",
        "campaign": campaign,
        "key": sp.key,
        "state": _state(sp),
        "converged": reason == "target reached",
        "stop_reason": reason,
        "results": s.values,
        "steady": {"start_strain": s.start_strain, "settled": s.settled,
                   "averaged_strain": s.averaged_strain, "total_strain": s.total_strain,
                   "records": s.n_records, "blocking_reliable": s.reliable,
                   "method": "MSER on T*, p*, tau* (max truncation); blocking "
                             "(Flyvbjerg-Petersen, Jonsson level test, AR(1) correction)"},
        "diagnostics": {"max_drift": float(np.nanmax(series.drift)) if len(series) else None},
        "metadata": _metadata(rs, cp, seed, engine, prog),
        "series": coarse_series(series),
    }


def _failed(sp, rs, cp, seed, campaign, engine, prog, message: str, log_tail: str
            ) -> dict[str, Any]:
    return {
        "schema": RESULT_SCHEMA,
        "status": "failed",
        "campaign": campaign,
        "key": sp.key,
        "state": _state(sp),
        "error": message,
        "log_tail": log_tail,
        "metadata": _metadata(rs, cp, seed, engine, prog),
    }


def reanalyse_point(sp: StatePoint, rs: RunSettings, seed: int, workdir: Path, *,
                    campaign: str = "", engine: Path | None = None,
                    previous: dict[str, Any] | None = None) -> dict[str, Any]:
    """Recompute the result of a finished point from the samples kept in its workdir.

    The stop reason of ``previous`` (the old result) is kept; raises ValueError if the
    workdir holds no completed chunks of this point.
    """
    cp = ContactParameters.derive(sp, rs)
    prog_file = workdir / "progress.json"
    if not prog_file.exists():
        raise ValueError(f"no progress.json in {workdir}: nothing to reanalyse")
    prog = read_json(prog_file)
    if prog.get("trajectory") != _identity(rs) or prog.get("seed") != seed:
        raise ValueError(f"{workdir} holds a run with other settings or seed")
    records = [read_records(_chunk_files(workdir, k)["samples"])
               for k in range(prog["chunks_done"])]
    series = _series(records, rs, cp)
    summary = summarise(series, rs) if len(series) else None
    if summary is None:
        raise ValueError(f"{workdir}: too few records to analyse")
    engine = engine or _engine.find_engine()
    reason = (previous or {}).get("stop_reason") or (
        "target reached" if converged(summary, rs, cp.strain_per_chunk)
        else "strain budget spent")
    res = _done(sp, rs, cp, seed, campaign, engine, prog, summary, series, reason)
    if previous and "metadata" in previous:
        res["metadata"]["finished"] = previous["metadata"].get("finished")
        res["metadata"]["reanalysed"] = _now()
    return res
