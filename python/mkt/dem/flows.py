"""Wall-bounded DEM flows: bounded plane shear (Couette) and the inclined chute.

The particles and contacts are the calibration's (docs/dem.md sec. 2: linear
spring-dashpot, kt/kn = 2/7, gamman from e, dt = t_c/20); what differs is the
geometry (``mkt.dem.walls``: rough walls of frozen particles, periodic in x and y).

Units: d = 1 m, rho_s = 1 kg/m^3 and

* Couette: the walls move at -U (bottom) and +U (top) along x, U = gammabar H/2 with
  the mean shear rate gammabar = 2U/H = 1 1/s; time unit 1/gammabar (strain), stress
  unit rho_s (gammabar d)^2, T unit (gammabar d)^2.  kn = kn_star rho_s d^3 gammabar^2.
* chute: g = 1 m/s^2 along (sin theta, 0, -cos theta) (x down the slope, z normal to
  the base), time unit sqrt(d/g), velocity unit sqrt(g d), stress unit rho_s g d.
  kn = kn_star rho_s d^3 (gref sqrt(g/d))^2 with gref = reference_shear_rate (0.3, a
  typical shear rate of a dense chute flow in sqrt(g/d)), i.e. the calibration's
  kn* = 1e6 at that shear rate (kn = 9e4 rho_s g d^2, Silbert et al. 2001 used
  2e5 m g/d = 1.05e5 rho_s g d^2).

So the SI numbers written are the dimensionless ones.  Geometry conventions:

* Couette: H is the distance between the centre planes of the two rough layers
  (z = d and z = d + H); the mean solids fraction phi = N (pi d^3/6)/(Lx Ly H).
* chute: the base's rough layer has its centres at z = d; the depth h is set by the
  particle count, N = h Lx Ly phi_ref/(pi d^3/6) with phi_ref = 0.6 (the measured
  thickness of the layer, where phi falls to half its bulk value, is reported too).

One run ("point") goes in chunks with restart files like the homogeneous-shear runner
(``mkt.dem.runner``, whose pieces it reuses); after every chunk the per-atom dump is
reduced to bin sums (``profile_NNNN.npz``) and the global series is re-analysed.
"""
from __future__ import annotations

import math
import platform
import threading
from pathlib import Path
from typing import Any, Callable

import numpy as np

from . import engine as _engine
from .inputs import render
from .runner import (PointInterrupted, RunFailed, _chunk_files, _cleanup_incomplete,
                     _dangerous_builds, _mkt_version, _now, open_progress)
from .flowcases import (FLOW_SCHEMA, PROGRESS_VERSION, TRAJECTORY_SETTINGS, FlowCase,
                        FlowSettings, FlowSetup)
from .flowstats import (BIN_FIELDS, N_RECORD_COLUMNS, GlobalSeries, Window, _entry,
                        analyse_window, bin_dump, classify, global_series, layer_thickness,
                        profiles, read_flow_records, read_wall_dump, wall_velocity_error)
from .stats import blocking, ratio_blocking
from .store import atomic_write_json, read_json
from .walls import fill, rough_wall, write_flow_data


# ---------------------------------------------------------------------------------------
# initial state and input scripts

def initial_state(case: FlowCase, fs: FlowSettings, su: FlowSetup, seed: int, path: Path
                  ) -> int:
    """Write the LIGGGHTS data file of the initial state; returns the number of atoms."""
    rng = np.random.default_rng(seed)
    lx, ly = fs.lx, fs.ly
    bottom = rough_wall(lx, ly, 1.0, 1.0, +1, fs.wall_coverage, rng)
    if case.kind == "couette":
        H, U = case.H, su.wall_speed
        top = rough_wall(lx, ly, 1.0, 1.0 + H, -1, fs.wall_coverage, rng)
        xf = fill(su.n_flow, lx, ly, 2.0 + 1e-3, H - 1e-3, 1.0, rng)
        vf = rng.normal(0.0, fs.velocity_noise, xf.shape)
        vf -= vf.mean(axis=0)
        vf[:, 0] += U * (2.0 * (xf[:, 2] - (1.0 + 0.5 * H)) / H)
        zlo, zhi = -1.0, H + 3.0
    else:
        top = np.zeros((0, 3))
        zmax = 2.0 + 2.5 * case.h + 5.0
        xf = fill(su.n_flow, lx, ly, 2.0 + 1e-3, zmax, 1.0, rng, lowest=True)
        vf = rng.normal(0.0, fs.velocity_noise, xf.shape)
        vf -= vf.mean(axis=0)
        zlo, zhi = -1.0, float(xf[:, 2].max()) + 2.0
        U = 0.0
    x = np.vstack([xf, bottom, top])
    v = np.vstack([vf, np.tile([-U, 0.0, 0.0], (len(bottom), 1)),
                   np.tile([U, 0.0, 0.0], (len(top), 1))])
    types = np.concatenate([np.ones(len(xf)), np.full(len(bottom), 2), np.full(len(top), 3)])
    write_flow_data(path, x, v, types.astype(int), (0.0, lx, 0.0, ly, zlo, zhi), 1.0, 1.0)
    return len(x)


def _g(x: float) -> str:
    return f"{x:.17g}"


def flow_script(case: FlowCase, fs: FlowSettings, su: FlowSetup, *, chunk_index: int,
                files: dict[str, Path], data_file: str | None = None,
                restart_in: str | None = None) -> str:
    """Input script of one chunk (templates/flow.in)."""
    if (data_file is None) == (restart_in is None):
        raise ValueError("give exactly one of data_file and restart_in")
    zb = "f" if case.kind == "couette" else "fm"
    if data_file is not None:
        state = (f"units           si\natom_style      sphere\natom_modify     map array\n"
                 f"boundary        p p {zb}\nnewton          off\nprocessors      * * *\n"
                 f"read_data       {data_file}")
        pair = render("pair_start.in")
    else:
        state = render("continue.in", restart_in=restart_in, processors="* * *")
        pair = render("pair_continue.in")
    if case.kind == "chute":
        th = math.radians(case.theta)
        grav = (f"fix grav flow gravity {_g(su.gravity)} vector {_g(math.sin(th))} 0 "
                f"{_g(-math.cos(th))}")
        label = f"theta={case.theta:g} h={case.h:g} e={case.e:g} mu={case.mu:g}"
    else:
        grav = "# no gravity"
        label = f"H={case.H:g} phi={case.phi:g} e={case.e:g} mu={case.mu:g} U={su.wall_speed:g}"
    nine = lambda v: " ".join([_g(v)] * 9)  # noqa: E731
    return render(
        "flow.in", kind=case.kind, case_label=label, chunk_index=chunk_index,
        state_commands=state, pair_commands=pair, skin=_g(fs.skin_fraction),
        kn9=nine(su.kn), kt9=nine(su.kt), gamman9=nine(su.gamman), zero9=nine(0.0),
        mu9=nine(case.mu), dt=_g(su.dt), gravity_commands=grav,
        sample_every=fs.sample_every, samples_per_record=fs.samples_per_record,
        steps_per_record=su.steps_per_record, samples_file=files["samples"].name,
        dump_every=su.dump_every, dump_file=files["dump"].name,
        thermo_every=su.thermo_every, nsteps=su.steps_per_chunk,
        restart_out=files["restart"].name)


def _files(wd: Path, k: int) -> dict[str, Path]:
    f = _chunk_files(wd, k)
    f["dump"] = wd / f"dump_{k:04d}.txt"
    f["profile"] = wd / f"profile_{k:04d}.npz"
    return f


# ---------------------------------------------------------------------------------------
# one run

ProgressCallback = Callable[[str, float, float, str], None]


def _identity(fs: FlowSettings) -> dict[str, Any]:
    d = fs.to_dict()
    return {k: d[k] for k in TRAJECTORY_SETTINGS}


def _load_chunks(wd: Path, done: int, edges: np.ndarray) -> tuple[list[np.ndarray], list[np.ndarray],
                                               list[np.ndarray]]:
    recs, steps, sums = [], [], []
    for k in range(done):
        f = _files(wd, k)
        recs.append(read_flow_records(f["samples"]))
        with np.load(f["profile"]) as z:
            if ("edges" not in z or not np.array_equal(z["edges"], edges)
                    or z["sums"].shape[-1] != len(BIN_FIELDS)):
                raise ValueError(f"{f['profile']}: bins or binned fields differ from the current ones; "
                                 f"delete {wd} to start this case over")
            steps.append(z["steps"])
            sums.append(z["sums"])
    return recs, steps, sums


def _cleanup(wd: Path, done: int) -> None:
    _cleanup_incomplete(wd, done)
    for pat in ("dump_*.txt", "profile_*.npz"):
        for f in wd.glob(pat):
            if int(f.stem.split("_")[1]) >= done:
                f.unlink(missing_ok=True)
    for f in wd.glob("dump_*.txt"):
        f.unlink(missing_ok=True)  # binned into profile_*.npz once the chunk counted
    for f in wd.glob("walls_*.txt"):  # checked; the newest is kept
        if int(f.stem.split("_")[1]) != done - 1:
            f.unlink(missing_ok=True)


def _finished(case: FlowCase, fs: FlowSettings, gs: GlobalSeries, win: Window | None,
              total: float) -> tuple[bool, str]:
    """Whether the run can stop, and why."""
    state, r, se = classify(gs, win, case, fs)
    if case.kind == "chute" and state == "stopped":
        return True, "stopped"
    if case.kind == "chute" and state == "accelerating" and not math.isfinite(r):
        return True, f"accelerating (u_mean/sqrt(g h) > {fs.max_froude:g})"
    if total >= fs.max_time - 0.5 * FlowSetup.derive(case, fs).time_per_chunk - 1e-9:
        return True, "time budget spent"
    if win is None or not win.settled or not win.reliable or state != "steady":
        return False, ""
    averaged = gs.time[-1] - win.start_time
    if total < fs.min_time - 1e-9 or averaged < fs.min_steady_time - 1e-9:
        return False, ""
    q = "tau_wall" if case.kind == "couette" else "u"
    if win.values[q]["rel_sem"] <= fs.target_rel_err:
        return True, "target reached"
    return False, ""


def run_flow(case: FlowCase, fs: FlowSettings, seed: int, workdir: Path, *,
             campaign: str = "", stop: threading.Event | None = None,
             engine: Path | None = None, progress: ProgressCallback | None = None
             ) -> dict[str, Any]:
    """Run (or resume) one flow; returns its result record (status done / failed).

    Raises PointInterrupted if ``stop`` is set first (completed chunks are kept).
    """
    workdir.mkdir(parents=True, exist_ok=True)
    su = FlowSetup.derive(case, fs)
    engine = engine or _engine.find_engine()
    _engine.kill_stale(workdir / "engine.pid")
    prog_file = workdir / "progress.json"
    prog = open_progress(workdir, {"version": PROGRESS_VERSION, "case": case.to_dict(),
                                   "trajectory": _identity(fs), "seed": seed},
                         {"chunks_done": 0, "wall_time": 0.0, "dangerous_builds": 0,
                          "last_step": 0, "started": _now(), "n_atoms": None})
    _cleanup(workdir, prog["chunks_done"])
    edges = su.edges
    recs, steps, sums = _load_chunks(workdir, prog["chunks_done"], edges)

    def state_now():
        gs = global_series(np.vstack(recs) if recs else np.zeros((0, N_RECORD_COLUMNS)), fs, su)
        return gs, (analyse_window(gs, case, fs) if len(gs) else None)

    gs, win = state_now()
    reason = ""
    try:
        while True:
            total = prog["chunks_done"] * su.time_per_chunk
            if len(gs):
                fin, reason = _finished(case, fs, gs, win, total)
                if fin:
                    break
            if stop is not None and stop.is_set():
                raise PointInterrupted(case.key)
            k = prog["chunks_done"]
            if progress:
                progress(case.key, total, fs.max_time, _progress_msg(case, gs, win))
            f = _files(workdir, k)
            if k == 0:
                prog["n_atoms"] = initial_state(case, fs, su, seed, workdir / "init.data")
                atomic_write_json(prog_file, prog)
                script = flow_script(case, fs, su, chunk_index=k, files=f, data_file="init.data")
            else:
                script = flow_script(case, fs, su, chunk_index=k, files=f,
                                     restart_in=_files(workdir, k - 1)["restart"].name)
            f["in"].write_text(script)
            res = _engine.run_engine(f["in"], workdir, ranks=fs.ranks, engine=engine,
                                     output=f["out"], stop=stop)
            if res.interrupted:
                raise PointInterrupted(case.key)
            if res.returncode != 0:
                raise RunFailed(f"engine exited with code {res.returncode}",
                                _engine.tail(f["out"]))
            rec = _check_flow_chunk(f, su, prog["n_atoms"])
            st, sm = bin_dump(f["dump"], edges, su.mass, after_step=prog["last_step"])
            if len(st) != su.steps_per_chunk // su.dump_every:
                raise RunFailed(f"chunk dump holds {len(st)} snapshots, expected "
                                f"{su.steps_per_chunk // su.dump_every}", _engine.tail(f["out"]))
            np.savez_compressed(f["profile"], steps=st, sums=sm, edges=edges)
            recs.append(rec)
            steps.append(st)
            sums.append(sm)
            prog["chunks_done"] = k + 1
            prog["last_step"] = int(rec[-1, 0])
            prog["wall_time"] += res.wall_time
            prog["dangerous_builds"] += _dangerous_builds(f["out"])
            atomic_write_json(prog_file, prog)
            _cleanup(workdir, prog["chunks_done"])
            gs, win = state_now()
    except RunFailed as exc:
        return _flow_failed(case, fs, su, seed, campaign, engine, prog, str(exc), exc.log_tail)
    return _flow_done(case, fs, su, seed, campaign, engine, prog, gs, win, steps, sums, reason)


def reanalyse_flow(case: FlowCase, fs: FlowSettings, seed: int, workdir: Path, *,
                   campaign: str = "", previous: dict[str, Any] | None = None
                   ) -> dict[str, Any]:
    """The result of a finished case recomputed from the chunks kept in its workdir
    (no engine run); the stop reason of ``previous`` is kept.  ValueError if the
    workdir holds no run of this case."""
    su = FlowSetup.derive(case, fs)
    pf = workdir / "progress.json"
    if not pf.exists():
        raise ValueError(f"no progress.json in {workdir}: nothing to reanalyse")
    prog = read_json(pf)
    if prog.get("trajectory") != _identity(fs) or prog.get("seed") != seed:
        raise ValueError(f"{workdir} holds a run with other settings or seed")
    recs, steps, sums = _load_chunks(workdir, prog["chunks_done"], su.edges)
    if not recs:
        raise ValueError(f"{workdir}: no completed chunk")
    gs = global_series(np.vstack(recs), fs, su)
    win = analyse_window(gs, case, fs)
    engine = Path((previous or {}).get("metadata", {}).get("engine") or _engine.find_engine())
    reason = (previous or {}).get("stop_reason") or _finished(
        case, fs, gs, win, prog["chunks_done"] * su.time_per_chunk)[1]
    res = _flow_done(case, fs, su, seed, campaign, engine, prog, gs, win, steps, sums, reason)
    if previous and "metadata" in previous:
        res["metadata"]["finished"] = previous["metadata"].get("finished")
        res["metadata"]["reanalysed"] = _now()
    return res


def _check_flow_chunk(f: dict[str, Path], su: FlowSetup, n_atoms: int | None) -> np.ndarray:
    out = f["out"].read_text(errors="replace") if f["out"].exists() else ""
    err = [ln for ln in out.splitlines() if ln.startswith("ERROR")]
    if err:
        raise RunFailed(f"engine error: {err[0]}", _engine.tail(f["out"]))
    for name in ("samples", "restart", "dump"):
        if not f[name].exists():
            raise RunFailed(f"engine finished without its {name} file", _engine.tail(f["out"]))
    rec = read_flow_records(f["samples"])
    expected = su.steps_per_chunk // su.steps_per_record
    if len(rec) != expected:
        raise RunFailed(f"chunk wrote {len(rec)} records, expected {expected}",
                        _engine.tail(f["out"]))
    if not np.all(np.isfinite(rec)):
        raise RunFailed("non-finite values in the sampled wall forces (diverged)",
                        _engine.tail(f["out"]))
    wf = f["in"].parent / f"walls_{int(f['in'].stem.split('_')[1])}.txt"
    if wf.exists():
        err = wall_velocity_error(read_wall_dump(wf), su.wall_speed)
        if err > 1e-9:
            raise RunFailed(f"wall particles changed their velocity (relative error "
                            f"{err:.2e}): walls not frozen", _engine.tail(f["out"]))
    import re
    m = re.findall(r"^\s*\d+\s+(\d+)\s+\S+\s*$", out, flags=re.M)
    if n_atoms is not None and m and int(m[-1]) != n_atoms:
        raise RunFailed(f"atoms lost: {m[-1]} of {n_atoms} left", _engine.tail(f["out"]))
    return rec


def _progress_msg(case: FlowCase, gs: GlobalSeries, win: Window | None) -> str:
    if not len(gs):
        return "starting"
    if case.kind == "couette":
        t = 0.5 * (gs.tau_b[-1] + gs.tau_t[-1])
        msg = f"tau_wall {t:.4g}"
        if win is not None:
            msg += f" avg {win.values['tau_wall']['mean']:.4g} ({100 * win.values['tau_wall']['rel_sem']:.1f}%)"
        return msg
    return f"u_mean {gs.u[-1]:.4g} ke {gs.ke[-1]:.3g} tau/p {gs.tau_b[-1] / max(gs.p_b[-1], 1e-300):.3f}"


def _flow_metadata(case, fs, su, seed, engine, prog) -> dict[str, Any]:
    steps = prog.get("chunks_done", 0) * su.steps_per_chunk
    wall = prog.get("wall_time", 0.0)
    return {
        "engine": str(engine), "engine_version": _engine.engine_version(str(engine)),
        "mkt_version": _mkt_version(), "host": platform.node(),
        "python": platform.python_version(), "numpy": np.__version__,
        "started": prog.get("started"), "finished": _now(), "wall_time_s": round(wall, 2),
        "chunks": prog.get("chunks_done", 0), "steps": steps,
        "N_flow": su.n_flow, "N_atoms": prog.get("n_atoms"),
        "box": {"lx": fs.lx, "ly": fs.ly, "z_bins": list(su.z_bins)},
        "kn": su.kn, "kn_star": fs.kn_star, "dt": su.dt, "dt_over_tc": fs.dt_fraction,
        "particle_steps_per_s": (round((prog.get("n_atoms") or 0) * steps / wall)
                                 if wall > 0 else None),
        "contact": {k: getattr(su, k) for k in ("mass", "meff", "kn", "kt", "gamman", "t_c",
                                                "dt")},
        "setup": su.to_dict(), "seed": seed, "ranks": fs.ranks,
        "dangerous_builds": prog.get("dangerous_builds", 0), "settings": fs.to_dict(),
        "units": ("d = rho_s = 1; Couette: gammabar = 2U/H = 1 (time = strain, stress in "
                  "rho_s (gammabar d)^2); chute: g = 1 (time in sqrt(d/g), stress in "
                  "rho_s g d, velocity in sqrt(g d))"),
    }


def _coarse(gs: GlobalSeries, n_bins: int = 200) -> dict[str, list]:
    n = len(gs)
    per = max(1, n // n_bins)
    m = (n // per) * per
    out = {"time": gs.time[per - 1:m:per].round(4).tolist()}
    for q in ("tau_b", "tau_t", "p_b", "p_t", "ke", "u"):
        out[q] = getattr(gs, q)[:m].reshape(-1, per).mean(axis=1).tolist()
    return out


def _flow_done(case, fs, su, seed, campaign, engine, prog, gs, win, steps, sums,
               reason) -> dict[str, Any]:
    state, r, se = classify(gs, win, case, fs)
    if win is None:  # stopped or run away before a window could be analysed: last 25 %
        start = int(0.75 * len(gs))
        start_time = float(gs.time[start - 1]) if start else 0.0
        vals = {}
        for name in ("tau_b", "p_b", "ke", "u"):
            arr = getattr(gs, name)[start:]
            vals[name] = _entry(blocking(arr)) if len(arr) >= 4 else None
        if case.kind == "chute" and len(gs) - start >= 4:
            vals["mu_base"] = _entry(ratio_blocking(gs.tau_b[start:], gs.p_b[start:]))
        settled = False
    else:
        start, start_time, vals, settled = win.start, win.start_time, win.values, win.settled
    st = np.concatenate(steps) if steps else np.zeros(0, dtype=np.int64)
    sm = np.concatenate(sums) if sums else np.zeros((0, len(su.edges) - 1, len(BIN_FIELDS)))
    start_step = int(round(start_time / su.dt))
    if np.count_nonzero(st > start_step) < 8:  # stopped early: the last snapshots
        start_step = int(st[max(0, len(st) - 8) - 1]) if len(st) > 8 else -1
    prof = profiles(st, sm, start_step, fs, su)
    derived: dict[str, Any] = {}
    if case.kind == "chute":
        th = math.radians(case.theta)
        derived["tan_theta"] = math.tan(th)
        derived["h_count"] = case.h
        derived["thickness"] = layer_thickness(prof)
        u = vals.get("u")
        if u is not None:
            derived["froude"] = u["mean"] / math.sqrt(case.h * math.cos(th))
            derived["froude_sem"] = u["sem"] / math.sqrt(case.h * math.cos(th))
            derived["froude_definition"] = "u_mean / sqrt(g cos(theta) h_count)"
        derived["weight_pressure"] = su.n_flow * su.mass * math.cos(th) / (fs.lx * fs.ly)
        mb = vals.get("mu_base")
        if mb is not None:  # M du/dt = M g sin(theta) - tau_b A and p_b A = M g cos(theta)
            derived["acceleration_from_base"] = math.sin(th) - math.cos(th) * mb["mean"]
            derived["acceleration_from_base_sem"] = math.cos(th) * mb["sem"]
    else:
        derived["wall_speed"] = su.wall_speed
        derived["mean_shear_rate"] = 2.0 * su.wall_speed / case.H
    return {
        "schema": FLOW_SCHEMA, "status": "done", "campaign": campaign, "key": case.key,
        "kind": case.kind, "case": case.to_dict(), "state": state,
        "trend": {"relative": r, "sem": se, "quantity": "u_mean" if case.kind == "chute"
                  else "tau_wall", "limit": fs.trend_limit, "per_time": fs.trend_time,
                  "definition": "relative change per per_time from the means of the two "
                                "halves of the averaging window"},
        "converged": reason == "target reached", "stop_reason": reason,
        "global": vals, "derived": derived, "profiles": prof,
        "steady": {"start_time": start_time, "settled": settled,
                   "averaged_time": float(gs.time[-1] - start_time) if len(gs) else 0.0,
                   "total_time": float(gs.time[-1]) if len(gs) else 0.0,
                   "records": int(len(gs) - start),
                   "method": "MSER (stats.steady_start) on the wall shear stress(es), the "
                             "kinetic energy (and u_mean for the chute); blocking errors"},
        "metadata": _flow_metadata(case, fs, su, seed, engine, prog),
        "series": _coarse(gs),
    }


def _flow_failed(case, fs, su, seed, campaign, engine, prog, message, log_tail) -> dict[str, Any]:
    return {"schema": FLOW_SCHEMA, "status": "failed", "campaign": campaign, "key": case.key,
            "kind": case.kind, "case": case.to_dict(), "error": message, "log_tail": log_tail,
            "metadata": _flow_metadata(case, fs, su, seed, engine, prog)}
