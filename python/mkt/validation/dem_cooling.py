"""DEM of homogeneous cooling (LIGGGHTS, the calibration's particles), resumable campaigns.

A cubic, orthogonal periodic box of N equal spheres, no shear, no gravity; the
contact model and particle properties of the shear calibration (docs/dem.md §2:
hooke/stiffness, kt/kn = 2/7, γt = 0, γn from e, dt = t_c/20), with the velocity
scale √T0 in place of γ̇d: kn* = kn/(ρs d T0) = 1e6.  Initial state: random
non-overlapping positions (mkt.dem.initial.random_packing), Gaussian translational
velocities with zero total momentum rescaled to T = T0 exactly, Gaussian angular
velocities rescaled to the rotational temperature T_r0 = rot_ratio · T0.

Temperatures per unit mass [m²/s²]:

    T   = (Σ|v|² − |Σv|²/N) / (3N)          translational
    T_r = I Σ|ω|² / (3 N m) = d² Σ|ω|²/(30 N)   rotational (I = m d²/10)

Cooling rate: Haff's law T^(−1/2)(t) = T0^(−1/2) + s t; s [1/m] is the slope of
T^(−1/2) [s/m] against t [s]; the scaled rate s* = s d is dimensionless (the model's
s* = K′δΓ/(3φ), mkt.validation.cooling).  Runs go in chunks (restart files), each
chunk analysed; a point stops when T^(−1/2) has grown by ``growth_target``, when the
onset of clustering / the vortex instability has been detected, or after
``max_chunks``.  See docs/validation.md.

This module holds the campaign (file, loop, stored results); the settings are in
dem_cooling_setup, the analysis of a run in dem_cooling_analysis, the LIGGGHTS runs of
one point in dem_cooling_runs (their public names are importable from here).
"""
from __future__ import annotations

import datetime as _dt
import sys
import threading
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from ..dem.campaign import (CampaignLocked, PointFiles, _install_signal_handlers, _Lock,
                            _restore_signal_handlers, read_campaign_toml)
from ..dem.inputs import REPO_ROOT
from ..dem.params import StatePoint, is_prime
from ..dem.store import atomic_write_json, read_json
from .dem_cooling_analysis import (ONSET_DENSITY, ONSET_ENERGY_FRACTION,  # noqa: F401
                                   START_GROWTH, Analysis, S_hard_sphere, analyse, coarse,
                                   fit_rate, fit_window, mode_diagnostics, onset, read_dump,
                                   read_samples, temperatures)
from .dem_cooling_runs import (PROGRESS_VERSION, STOPPING_RULES,  # noqa: F401
                               PointInterrupted, cooling_script, equilibration_steps,
                               initial_state, run_point, write_data_file)
from .dem_cooling_setup import (SCHEMA, CoolingPoint, CoolingSettings,  # noqa: F401
                                contact, s_star_estimate)

CAMPAIGN_FILE = REPO_ROOT / "dem_calibration" / "campaigns" / "validation" / "cooling.toml"


# ------------------------------------------------------------------------ campaign file
TOP_KEYS = {"name", "description", "output", "workdir", "seed", "workers", "grid", "run"}
GRID_KEYS = {"phi", "e", "mu", "n_particles"}


@dataclass
class CoolingCampaign(PointFiles):
    """A cooling campaign file: its points (sorted), settings and folders."""

    name: str
    path: Path
    points: list[CoolingPoint]
    settings: CoolingSettings
    output: Path
    workdir: Path
    seed: int = 10007
    description: str = ""
    raw: dict[str, Any] = field(default_factory=dict)


def load_campaign(path: str | Path = CAMPAIGN_FILE) -> CoolingCampaign:
    """Parse and validate a cooling campaign file (TOML); ValueError with a clear message."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"cooling campaign file {str(path)!r} not found")
    raw = read_campaign_toml(path, TOP_KEYS)
    settings = CoolingSettings.from_dict(raw.get("run", {}))
    grids = raw.get("grid")
    if not grids:
        raise ValueError(f"campaign file {path}: no [[grid]] table with phi, e, mu")
    grids = [grids] if isinstance(grids, dict) else grids
    points: list[CoolingPoint] = []
    seen: set[str] = set()
    for g in grids:
        bad = sorted(set(g) - GRID_KEYS)
        if bad or not {"phi", "e", "mu"} <= set(g):
            raise ValueError(f"campaign file {path}: grid keys are phi, e, mu and optional "
                             f"n_particles (unknown {bad})")
        lst = lambda v: v if isinstance(v, list) else [v]  # noqa: E731
        n = g.get("n_particles", settings.n_particles)
        if isinstance(n, bool) or not isinstance(n, int) or n < 8:
            raise ValueError(f"grid n_particles = {n!r} is invalid: expected an integer >= 8")
        for phi in lst(g["phi"]):
            for e in lst(g["e"]):
                for mu in lst(g["mu"]):
                    cp = CoolingPoint(StatePoint(phi, e, mu), n)
                    if cp.state.key in seen:
                        raise ValueError(f"campaign file {path}: state {cp.state.key} "
                                         f"appears twice")
                    seen.add(cp.state.key)
                    points.append(cp)
    seed = raw.get("seed", 10007)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed <= 10000 or not is_prime(seed):
        raise ValueError(f"seed = {seed!r} is invalid: valid values are primes > 10000")
    name = raw.get("name", path.stem)
    out = Path(raw.get("output", f"data/validation/{name}"))
    out = out if out.is_absolute() else REPO_ROOT / "dem_calibration" / out
    wd = Path(raw.get("workdir", f"runs/validation/{name}"))
    wd = wd if wd.is_absolute() else REPO_ROOT / wd
    # frictionless points first (the engine check against Garzó–Dufty), then cheapest
    # first (planned particle-steps ~ N / s*: dense, inelastic points cool fastest)
    points.sort(key=lambda c: (c.state.mu > 0, c.n_particles / s_star_estimate(c.state)))
    return CoolingCampaign(name=name, path=path, points=points, settings=settings, output=out,
                           workdir=wd, seed=seed, description=str(raw.get("description", "")),
                           raw=raw)


# ------------------------------------------------------------------------ campaign run
def point_status(c: CoolingCampaign, cp: CoolingPoint) -> str:
    rp = c.result_path(cp)
    if rp.exists():
        try:
            return read_json(rp).get("status", "pending")
        except Exception:
            return "pending"
    return "pending"


def run_campaign(c: CoolingCampaign, *, retry_failed: bool = False, progress: bool = True,
                 stop: threading.Event | None = None) -> dict[str, int]:
    """Run every pending point (one at a time); finished points are skipped, each result
    written atomically once.  SIGINT/SIGTERM stop after keeping the completed chunks."""
    from tqdm import tqdm

    from ..errors import Locked

    stop = stop or threading.Event()
    todo = [p for p in c.points
            if point_status(c, p) == "pending" or (retry_failed and point_status(c, p) == "failed")]
    counts = {"done": 0, "failed": 0, "skipped": len(c.points) - len(todo), "interrupted": 0}

    def log(msg: str) -> None:
        print(f"{_dt.datetime.now():%Y-%m-%d %H:%M:%S} {msg}", file=sys.stderr, flush=True)

    lock = _Lock(c)
    try:
        lock.__enter__()
    except CampaignLocked as exc:
        raise Locked(f"cooling campaign {c.name}: {exc}") from None
    old = _install_signal_handlers(stop, label="cooling campaign")
    try:
        c.output.mkdir(parents=True, exist_ok=True)
        bar = tqdm(total=len(todo), desc=f"cooling {c.name}", unit="pt", disable=not progress,
                   file=sys.stderr)
        for cp in todo:
            if stop.is_set():
                counts["interrupted"] = 1
                break
            bar.set_postfix_str(cp.key)
            log(f"{cp.key}: start (N = {cp.n_particles}, L/d = "
                f"{contact(cp, c.settings).box / c.settings.diameter:.1f})")
            try:
                res = run_point(cp, c.settings, c.seed_for(cp), c.point_workdir(cp),
                                campaign=c.name, stop=stop, log=None if progress else log)
            except PointInterrupted:
                counts["interrupted"] = 1
                break
            except Exception as exc:  # a bug or bad work directory: record it, go on
                import traceback
                res = {"schema": SCHEMA, "status": "failed", "campaign": c.name, "key": cp.key,
                       "state": asdict(cp.state), "error": f"{type(exc).__name__}: {exc}",
                       "log_tail": traceback.format_exc(limit=8)}
            atomic_write_json(c.result_path(cp), res)
            counts[res["status"]] += 1
            bar.update(1)
            if res["status"] == "done":
                log(f"{cp.key}: done s* = {res['s_star']:.4g} +- {res['s_star_se']:.2g}, "
                    f"onset t* = {res['onset_time_star']}, "
                    f"{res['metadata']['wall_time_s']:.0f} s, "
                    f"{res['metadata']['particle_steps_per_s']:.3g} particle-steps/s")
            else:
                log(f"{cp.key}: FAILED {res.get('error')}")
        bar.close()
    finally:
        _restore_signal_handlers(old)
        lock.__exit__(None, None, None)
    return counts


def load_results(output: Path, include_failed: bool = False) -> list[dict[str, Any]]:
    """Committed point records (failed ones left out unless asked)."""
    out = []
    for f in sorted(Path(output).glob("*.json")):
        d = read_json(f)
        if d.get("schema") != SCHEMA:
            continue
        if d.get("status") == "done" or include_failed:
            out.append(d)
    return out


def main(argv: list[str] | None = None) -> int:
    """``python -m mkt.validation.dem_cooling [campaign.toml] [--no-progress] [--retry-failed]``"""
    import argparse
    ap = argparse.ArgumentParser(prog="mkt-validation-dem-cooling")
    ap.add_argument("campaign", nargs="?", default=str(CAMPAIGN_FILE))
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--retry-failed", action="store_true")
    a = ap.parse_args(argv)
    c = load_campaign(a.campaign)
    t0 = time.monotonic()
    counts = run_campaign(c, retry_failed=a.retry_failed, progress=not a.no_progress)
    print(f"cooling campaign {c.name}: {counts} in {time.monotonic() - t0:.0f} s", file=sys.stderr)
    return 130 if counts["interrupted"] else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
