"""Running one DEM homogeneous-cooling point in LIGGGHTS (mkt.validation.dem_cooling).

Initial state (random packing relaxed by an elastic, frictionless run; velocities at
T0, angular velocities at T_r0), the chunk input scripts, the resumable replicas
(restart files, progress.json) and the point's result record.
"""
from __future__ import annotations

import datetime as _dt
import math
import platform
import re
import threading
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from ..dem import engine as _engine
from ..dem.initial import random_packing
from ..dem.inputs import render
from ..dem.params import ContactParameters, next_prime
from ..dem.runner import open_progress
from ..dem.store import atomic_write_json, read_json
from .dem_cooling_analysis import (ONSET_DENSITY, ONSET_ENERGY_FRACTION, START_GROWTH,
                                   Analysis, analyse, coarse, read_dump, read_samples)
from .dem_cooling_setup import SCHEMA, CoolingPoint, CoolingSettings, contact, s_star_estimate

PROGRESS_VERSION = 1
# settings that may change between resumes (the others fix the trajectory)
STOPPING_RULES = ("growth_target", "max_chunks", "replicas")


# ------------------------------------------------------------------------ initial state
def initial_state(cp: CoolingPoint, cs: CoolingSettings, box: float, seed: int
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Positions [m], velocities [m/s] (T = T0, Σv = 0), angular velocities [1/s] (T_r0)."""
    x = random_packing(cp.n_particles, box, cs.diameter, seed)
    rng = np.random.default_rng(seed + 1)
    v = rng.normal(0.0, 1.0, x.shape)
    v -= v.mean(axis=0)
    v *= math.sqrt(cs.T0 / (np.sum(v * v) / (3 * len(v))))
    w = rng.normal(0.0, 1.0, x.shape)
    if cs.rot_ratio > 0:
        # T_r = d² Σ|ω|²/(30 N)
        w *= math.sqrt(cs.rot_ratio * cs.T0 * 30.0 / cs.diameter ** 2 / np.mean(np.sum(w * w, 1)))
    else:
        w[:] = 0.0
    return x, v, w


def write_data_file(path: Path, x: np.ndarray, v: np.ndarray, w: np.ndarray, box: float,
                    diameter: float, density: float) -> None:
    """LIGGGHTS ``atom_style sphere`` data file, orthogonal box, with angular velocities."""
    n = len(x)
    ids = np.arange(1, n + 1)
    head = ["LIGGGHTS data file: mkt homogeneous cooling initial state", "", f"{n} atoms",
            "1 atom types", "", f"0.0 {box:.17g} xlo xhi", f"0.0 {box:.17g} ylo yhi",
            f"0.0 {box:.17g} zlo zhi", "", "Atoms", ""]
    atoms = np.column_stack([ids, np.ones(n), np.full(n, diameter), np.full(n, density), x])
    with open(path, "w") as fh:
        fh.write("\n".join(head) + "\n")
        np.savetxt(fh, atoms, fmt=["%d", "%d", "%.17g", "%.17g", "%.17g", "%.17g", "%.17g"])
        fh.write("\nVelocities\n\n")
        np.savetxt(fh, np.column_stack([ids, v, w]), fmt=["%d"] + ["%.17g"] * 6)


def _g(x: float) -> str:
    return f"{x:.17g}"


def cooling_script(cp: CoolingPoint, cs: CoolingSettings, par: ContactParameters, *,
                   chunk: int, nsteps: int, sample_every: int, dump_every: int,
                   equilibrate: bool = False) -> str:
    """Input script of one chunk (chunk 0 reads init.data, later ones the last restart).

    ``equilibrate``: the elastic, frictionless run (γn = 0, μ = 0) from packing.data
    that relaxes the random packing's structure before the cooling starts.
    """
    procs = "* * *"
    if equilibrate:
        state = render("start.in", data_file="packing.data", processors=procs)
        pair = render("pair_start.in")
        tag = "equil"
    elif chunk == 0:
        state = render("start.in", data_file="init.data", processors=procs)
        pair = render("pair_start.in")
    else:
        state = render("continue.in", restart_in=f"restart_{chunk - 1:04d}.bin",
                       processors=procs)
        pair = render("pair_continue.in")
    if not equilibrate:
        tag = f"{chunk:04d}"
    sp = cp.state
    return render("cooling.in", phi=sp.phi, e=1.0 if equilibrate else sp.e,
                  mu=_g(0.0 if equilibrate else sp.mu), chunk_index=tag,
                  state_commands=state, pair_commands=pair,
                  skin=_g(cs.skin_fraction * cs.diameter), kn=_g(par.kn), kt=_g(par.kt),
                  gamman=_g(0.0 if equilibrate else par.gamman), dt=_g(par.dt),
                  sample_every=sample_every, samples_file=f"samples_{tag}.dat",
                  dump_every=dump_every, dump_file=f"dump_{tag}.txt",
                  thermo_every=max(nsteps // 10, 1), nsteps=nsteps,
                  restart_out=f"restart_{tag}.bin")


def equilibration_steps(cp: CoolingPoint, cs: CoolingSettings, par: ContactParameters) -> int:
    """Steps of the elastic equilibration: ``equilibration_collisions`` per particle at the
    Enskog collision frequency ω = (24/√π) φ g0(CS) √T0/d."""
    from .. import model
    omega = 24.0 / math.sqrt(math.pi) * cp.state.phi * float(model.g_CS(cp.state.phi)) \
        * math.sqrt(cs.T0) / cs.diameter
    return max(100, int(round(cs.equilibration_collisions / omega / par.dt)))

# ------------------------------------------------------------------------ one point
class PointInterrupted(Exception):
    pass


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def _cleanup(wd: Path, done: int) -> None:
    for f in wd.iterdir():
        m = re.match(r"^(chunk|samples|restart|dump)_(\d{4})\.", f.name)
        if not m:
            continue
        k = int(m.group(2))
        if k >= done or (m.group(1) == "restart" and k < done - 1):
            f.unlink(missing_ok=True)


class _ReplicaFailed(Exception):
    def __init__(self, message: str, log_tail: str = ""):
        super().__init__(message)
        self.log_tail = log_tail


def _run_replica(cp: CoolingPoint, cs: CoolingSettings, seed: int, wd: Path, engine: Path, *,
                 stop: threading.Event | None, log) -> tuple[dict[str, Any], int, str, Analysis]:
    """Run (or resume) one replica in wd; returns (progress, steps per chunk, stop reason,
    analysis).  Raises _ReplicaFailed, PointInterrupted."""
    wd.mkdir(parents=True, exist_ok=True)
    par = contact(cp, cs)
    _engine.kill_stale(wd / "engine.pid")
    s_est = s_star_estimate(cp.state) / cs.diameter  # 1/m
    t_plan = (cs.growth_target - 1.0) / (s_est * math.sqrt(cs.T0))
    nsteps = max(1000, int(round(t_plan / cs.chunks_planned / par.dt)))
    sample_every = max(1, nsteps // cs.samples_per_chunk)
    nsteps = sample_every * cs.samples_per_chunk
    dump_every = nsteps // cs.dumps_per_chunk
    identity = {"state": asdict(cp.state), "n_particles": cp.n_particles, "seed": seed,
                "settings": {k: v for k, v in cs.to_dict().items() if k not in STOPPING_RULES},
                "nsteps": nsteps, "version": PROGRESS_VERSION}
    pf = wd / "progress.json"
    prog = open_progress(wd, {"identity": identity},
                         {"chunks_done": 0, "wall_time": 0.0, "started": _now()})
    _cleanup(wd, prog["chunks_done"])
    while True:
        k = prog["chunks_done"]
        if k > 0:
            an = analyse(cp, cs, wd, k)
            if not np.all(np.isfinite(an.T)) or np.any(an.T <= 0):
                raise _ReplicaFailed("non-finite or non-positive temperature (diverged)")
            if an.onset_time is not None:
                return prog, nsteps, "onset of clustering/vortex detected", an
            if an.growth >= cs.growth_target:
                return prog, nsteps, "growth target reached", an
            if k >= cs.max_chunks:
                return prog, nsteps, "chunk budget spent", an
        if stop is not None and stop.is_set():
            raise PointInterrupted(cp.key)
        if k == 0:
            _equilibrated_start(cp, cs, par, seed, wd, engine, prog, stop)
        script = wd / f"chunk_{k:04d}.in"
        script.write_text(cooling_script(cp, cs, par, chunk=k, nsteps=nsteps,
                                         sample_every=sample_every, dump_every=dump_every))
        out = wd / f"chunk_{k:04d}.out"
        res = _engine.run_engine(script, wd, engine=engine, output=out, stop=stop)
        if res.interrupted:
            raise PointInterrupted(cp.key)
        text = out.read_text(errors="replace")
        errs = [ln for ln in text.splitlines() if ln.startswith("ERROR")]
        if res.returncode != 0 or errs:
            raise _ReplicaFailed(f"engine failed (exit {res.returncode}): "
                                 f"{errs[0] if errs else ''}", _engine.tail(out))
        n_rec = len(read_samples(wd / f"samples_{k:04d}.dat"))
        # fix ave/time also writes the chunk's first step (a duplicate for k > 0)
        if n_rec != cs.samples_per_chunk + 1:
            raise _ReplicaFailed(f"chunk {k} wrote {n_rec} samples, expected "
                                 f"{cs.samples_per_chunk + 1}", _engine.tail(out))
        if f"{cp.n_particles}" not in text.split("Loop time")[0].splitlines()[-1]:
            raise _ReplicaFailed("atoms lost", _engine.tail(out))
        prog["chunks_done"] = k + 1
        prog["wall_time"] += res.wall_time
        atomic_write_json(pf, prog)
        _cleanup(wd, k + 1)
        if log:
            log(f"{cp.key} {wd.name}: chunk {k + 1} done ({res.wall_time:.0f} s)")


def _equilibrated_start(cp: CoolingPoint, cs: CoolingSettings, par: ContactParameters,
                        seed: int, wd: Path, engine: Path, prog: dict[str, Any],
                        stop: threading.Event | None) -> None:
    """init.data: the random packing relaxed by an elastic, frictionless run, then the
    velocities rescaled to T0 (zero momentum) and fresh angular velocities (T_r0)."""
    x, v, w = initial_state(cp, cs, par.box, seed)
    n_eq = equilibration_steps(cp, cs, par) if cs.equilibration_collisions > 0 else 0
    if n_eq:
        write_data_file(wd / "packing.data", x, v, 0 * w, par.box, cs.diameter, cs.density)
        n_eq = (n_eq // 100 + 1) * 100
        script = wd / "equil.in"
        script.write_text(cooling_script(cp, cs, par, chunk=0, nsteps=n_eq, sample_every=n_eq // 100,
                                         dump_every=n_eq, equilibrate=True))
        out = wd / "equil.out"
        res = _engine.run_engine(script, wd, engine=engine, output=out, stop=stop)
        if res.interrupted:
            raise PointInterrupted(cp.key)
        if res.returncode != 0 or "ERROR" in out.read_text(errors="replace"):
            raise _ReplicaFailed(f"equilibration run failed (exit {res.returncode})",
                                 _engine.tail(out))
        step, xv = read_dump(wd / "dump_equil.txt")[-1]
        x = np.mod(xv[:, :3], par.box)
        v = xv[:, 3:] - xv[:, 3:].mean(axis=0)
        v *= math.sqrt(cs.T0 / (np.sum(v * v) / (3 * len(v))))
        prog["equilibration"] = {"steps": n_eq, "wall_time_s": round(res.wall_time, 2),
                                 "collisions_per_particle": cs.equilibration_collisions}
        prog["wall_time"] += res.wall_time
    write_data_file(wd / "init.data", x, v, w, par.box, cs.diameter, cs.density)


def run_point(cp: CoolingPoint, cs: CoolingSettings, seed: int, wd: Path, *,
              campaign: str = "", stop: threading.Event | None = None,
              log=None) -> dict[str, Any]:
    """Run (or resume) the ``replicas`` independent runs of one point (seeds seed, next
    primes) and combine them: s* = mean of the replica slopes, its standard error from
    their scatter (the within-run segment errors are kept beside it).  Returns the result
    record (status done or failed)."""
    engine = _engine.find_engine()
    par = contact(cp, cs)
    reps: list[dict[str, Any]] = []
    s_ = seed
    for r in range(cs.replicas):
        rwd = wd / f"rep{r}"
        try:
            prog, nsteps, reason, an = _run_replica(cp, cs, s_, rwd, engine, stop=stop, log=log)
        except _ReplicaFailed as exc:
            prog = read_json(rwd / "progress.json") if (rwd / "progress.json").exists() else {}
            return _failed(cp, cs, par, seed, campaign, engine, reps,
                           f"replica {r}: {exc}", exc.log_tail)
        reps.append(_replica_record(cp, cs, s_, prog, nsteps, reason, an))
        s_ = next_prime(s_ + 1)
    fits = [r["fit"] for r in reps]
    if any(f is None for f in fits):
        return _failed(cp, cs, par, seed, campaign, engine, reps,
                       "no homogeneous window long enough to fit in replica "
                       f"{[i for i, f in enumerate(fits) if f is None]} (onset too early)", "")
    s = np.array([f["s_star"] for f in fits])
    wall = sum(r["wall_time_s"] for r in reps)
    steps = sum(r["steps"] for r in reps)
    onsets = [r["onset_time_star"] for r in reps if r["onset_time_star"] is not None]
    return {
        "schema": SCHEMA, "status": "done", "campaign": campaign, "key": cp.key,
        "state": asdict(cp.state), "box": {"N": cp.n_particles, "L_over_d": par.box / cs.diameter},
        "s_star": float(s.mean()),
        "s_star_se": float(s.std(ddof=1) / math.sqrt(len(s))) if len(s) > 1
        else float(fits[0]["s_star_se"]),
        "s_star_se_within": float(math.sqrt(sum(f["s_star_se"] ** 2 for f in fits)) / len(fits)),
        "onset_time_star": min(onsets) if onsets else None,
        "onset_replicas": len(onsets),
        "replicas": reps,
        "metadata": _metadata(cp, cs, par, seed, engine, wall, steps),
    }


def _metadata(cp, cs, par, seed, engine, wall: float, steps: int) -> dict[str, Any]:
    return {"engine": str(engine), "engine_version": _engine.engine_version(str(engine)),
            "host": platform.node(), "python": platform.python_version(), "finished": _now(),
            "wall_time_s": round(wall, 2), "steps": steps,
            "particle_steps_per_s": steps * cp.n_particles / wall if wall > 0 else None,
            "seed": seed, "contact": par.to_dict(), "settings": cs.to_dict(),
            "onset_thresholds": {"energy_fraction": ONSET_ENERGY_FRACTION, "R_n": ONSET_DENSITY},
            "fit_start_growth": START_GROWTH,
            "units": "t* = t sqrt(T0)/d, T* = T/T0, s* = s d (s = dT^(-1/2)/dt)"}


def _failed(cp, cs, par, seed, campaign, engine, reps, error: str, log_tail: str
            ) -> dict[str, Any]:
    return {"schema": SCHEMA, "status": "failed", "campaign": campaign, "key": cp.key,
            "state": asdict(cp.state), "box": {"N": cp.n_particles,
                                               "L_over_d": par.box / cs.diameter},
            "error": error, "log_tail": log_tail, "replicas": reps,
            "metadata": _metadata(cp, cs, par, seed, engine,
                                  sum(r["wall_time_s"] for r in reps),
                                  sum(r["steps"] for r in reps))}


def _replica_record(cp, cs, seed, prog, nsteps, reason, an: Analysis) -> dict[str, Any]:
    sc = math.sqrt(cs.T0) / cs.diameter
    fit = an.fit
    if fit is not None:  # times in t*
        fit = dict(fit)
        for k in ("t_start", "t_end"):
            fit[k + "_star"] = fit.pop(k) * sc
        fit.pop("s"), fit.pop("s_se")
        fit["intercept_star"] = fit.pop("intercept") * math.sqrt(cs.T0)
    return {
        "seed": seed, "stop_reason": reason, "chunks": prog.get("chunks_done", 0),
        "steps": prog.get("chunks_done", 0) * nsteps
        + prog.get("equilibration", {}).get("steps", 0),
        "equilibration": prog.get("equilibration"),
        "wall_time_s": round(prog.get("wall_time", 0.0), 2),
        "started": prog.get("started"),
        "onset_time_star": an.onset_time * sc if an.onset_time is not None else None,
        "growth_end": an.growth,
        "fit": fit,
        "s_star": fit["s_star"] if fit else None,
        # t* = t sqrt(T0)/d, T* = T/T0 (instantaneous samples, thinned)
        "series": {"t_star": coarse(an.t * sc, 200), "T_star": coarse(an.T / cs.T0, 200),
                   "Tr_star": coarse(an.Tr / cs.T0, 200)},
        "frames": {"t_star": [round(float(x) * sc, 6) for x in an.t_frames],
                   "R_v": [round(float(x), 4) for x in an.R_v],
                   "R_n": [round(float(x), 4) for x in an.R_n]},
    }
