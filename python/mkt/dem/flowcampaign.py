"""Campaigns of wall-bounded DEM flows (Couette, chute): campaign files, status,
running one case after another, reanalysis, and reading the results.

Campaign file (TOML, dem_calibration/campaigns/validation_*.toml; docs/dem.md sec. 10):
``kind`` = "couette" (grid keys H, phi, e, mu) or "chute" (theta, h, e, mu), name,
description, output (relative to dem_calibration/), workdir (relative to the
repository), seed (a prime > 10000), ``[run]`` = mkt.dem.flows.FlowSettings.  The lock,
signal handling and atomic writes are those of mkt.dem.campaign and mkt.dem.store.
"""
from __future__ import annotations

import math
import threading
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .flowcases import FLOW_SCHEMA, KINDS, FlowCase, FlowSettings, FlowSetup
from .flows import reanalyse_flow, run_flow
from .params import next_prime
from .runner import PointInterrupted
from .store import atomic_write_json, read_json


def load_flow_results(directory: Path | str, kind: str | None = None, *,
                      include_failed: bool = False) -> list[dict[str, Any]]:
    """The result files (schema mkt.dem.flow/1) in ``directory``, of one kind if given;
    failed runs only if include_failed.  Sorted by key."""
    import json
    out = []
    for f in sorted(Path(directory).glob("*.json")):
        try:
            d = json.loads(f.read_text())
        except (OSError, json.JSONDecodeError):
            continue
        if not isinstance(d, dict) or d.get("schema") != FLOW_SCHEMA:
            continue
        if kind is not None and d.get("kind") != kind:
            continue
        if d.get("status") == "done" or include_failed:
            out.append(d)
    return out


# ---------------------------------------------------------------------------------------
# campaigns

FLOW_TOP_KEYS = {"name", "description", "kind", "output", "workdir", "seed", "grid", "run"}
GRID_KEYS = {"couette": {"H", "phi", "e", "mu"}, "chute": {"theta", "h", "e", "mu"}}


@dataclass
class FlowCampaign:
    name: str
    kind: str
    path: Path
    cases: list[FlowCase]
    settings: FlowSettings
    output: Path
    workdir: Path
    seed: int
    description: str = ""
    raw: dict[str, Any] | None = None

    def seed_for(self, case: FlowCase) -> int:
        import zlib
        return next_prime(self.seed + zlib.crc32(case.key.encode()) % 1_000_000)

    def result_path(self, case: FlowCase) -> Path:
        return self.output / f"{case.key}.json"

    def case_workdir(self, case: FlowCase) -> Path:
        return self.workdir / case.key


def load_flow_campaign(spec: str | Path) -> FlowCampaign:
    """Parse a Couette/chute campaign file (TOML with ``kind``); ValueError on bad input."""
    import itertools
    import tomllib

    from .campaign import DEM_DIR, resolve_campaign_path
    from .inputs import REPO_ROOT
    from .params import is_prime

    path = resolve_campaign_path(spec)
    try:
        raw = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"campaign file {path}: malformed TOML: {exc}") from None
    unknown = sorted(set(raw) - FLOW_TOP_KEYS)
    if unknown:
        raise ValueError(f"campaign file {path}: unknown key(s) {unknown}; valid keys are "
                         f"{sorted(FLOW_TOP_KEYS)}")
    kind = raw.get("kind")
    if kind not in KINDS:
        raise ValueError(f"campaign file {path}: kind = {kind!r} is invalid: valid values "
                         f"are {KINDS}")
    name = raw.get("name", path.stem)
    grids = raw.get("grid")
    if grids is None:
        raise ValueError(f"campaign file {path}: no [[grid]] table")
    grids = [grids] if isinstance(grids, dict) else grids
    cases, seen = [], set()
    for g in grids:
        keys = GRID_KEYS[kind]
        if set(g) != keys:
            raise ValueError(f"campaign file {path}: {kind} grid keys must be exactly "
                             f"{sorted(keys)} (got {sorted(g)})")
        order = sorted(keys)
        lists = [g[k] if isinstance(g[k], list) else [g[k]] for k in order]
        for combo in itertools.product(*lists):
            c = FlowCase(kind=kind, **dict(zip(order, combo)))
            if c.key not in seen:
                seen.add(c.key)
                cases.append(c)
    settings = FlowSettings.from_dict(raw.get("run", {}))
    for c in cases:
        FlowSetup.derive(c, settings)
    seed = raw.get("seed", 10007)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed <= 10000 or not is_prime(seed):
        raise ValueError(f"seed = {seed!r} is invalid: valid values are primes > 10000")
    output = Path(raw.get("output", f"data/validation/{kind}"))
    output = output if output.is_absolute() else DEM_DIR / output
    workdir = Path(raw.get("workdir", f"runs/dem/{name}"))
    workdir = workdir if workdir.is_absolute() else REPO_ROOT / workdir
    return FlowCampaign(name, kind, path, cases, settings, output, workdir, seed,
                        str(raw.get("description", "")), raw)


def flow_status(c: FlowCampaign) -> list[tuple[FlowCase, str, str]]:
    """(case, done|failed|pending, detail) for every case of the campaign."""
    rows = []
    for case in c.cases:
        rp = c.result_path(case)
        if rp.exists():
            d = read_json(rp)
            if d.get("status") == "done":
                rows.append((case, "done", _one_line(d)))
                continue
            if d.get("status") == "failed":
                rows.append((case, "failed", d.get("error", "")))
                continue
        pf = c.case_workdir(case) / "progress.json"
        det = ""
        if pf.exists():
            p = read_json(pf)
            su = FlowSetup.derive(case, c.settings)
            det = f"started, time {p['chunks_done'] * su.time_per_chunk:.0f}/{c.settings.max_time:g}"
        rows.append((case, "pending", det))
    return rows


def _one_line(d: dict[str, Any]) -> str:
    g = d["global"]
    t = d["steady"]["total_time"]
    if d["kind"] == "couette":
        return (f"{d['state']} ({d['stop_reason']}, t {t:.0f}): tau_wall "
                f"{g['tau_wall']['mean']:.4g}±{g['tau_wall']['sem']:.2g} tau/p "
                f"{g['eta_wall']['mean']:.3f}, wall wall time {d['metadata']['wall_time_s']:.0f} s")
    u = g.get("u") or {"mean": math.nan, "sem": math.nan}
    mb = g.get("mu_base") or {"mean": math.nan}
    return (f"{d['state']} ({d['stop_reason']}, t {t:.0f}): u_mean {u['mean']:.4g}±"
            f"{u['sem']:.2g} Fr {d['derived'].get('froude', math.nan):.3g} tau/p(base) "
            f"{mb['mean']:.4f} (tan theta {d['derived']['tan_theta']:.4f}), "
            f"{d['metadata']['wall_time_s']:.0f} s")


SUMMARY_FIELDS = ("key", "kind", "status", "state", "stop_reason", "e", "mu", "H", "phi",
                  "theta", "h", "tau_wall", "tau_wall_sem", "p_wall", "eta_wall",
                  "eta_wall_sem", "u_mean", "u_mean_sem", "froude", "mu_base", "mu_base_sem",
                  "tan_theta", "acceleration_from_base", "thickness", "phi_core", "T_core",
                  "ux_slope_core", "total_time", "averaged_time", "N_flow", "wall_time_s",
                  "particle_steps_per_s")


def write_flow_summary(directory: Path) -> Path:
    """Regenerate summary.csv in a results directory from its result files (one row per
    case; core values from flowstats.core_values)."""
    import csv
    import io

    from .flowstats import core_values
    from .store import atomic_write_text

    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=SUMMARY_FIELDS, lineterminator="\n",
                       extrasaction="ignore")
    w.writeheader()
    for d in load_flow_results(directory, include_failed=True):
        row: dict[str, Any] = {"key": d["key"], "kind": d["kind"], "status": d["status"],
                               **d["case"]}
        if d["status"] == "done":
            g, der, md = d["global"], d["derived"], d["metadata"]
            row.update(state=d["state"], stop_reason=d["stop_reason"],
                       total_time=f"{d['steady']['total_time']:.2f}",
                       averaged_time=f"{d['steady']['averaged_time']:.2f}",
                       N_flow=md["N_flow"], wall_time_s=md["wall_time_s"],
                       particle_steps_per_s=md["particle_steps_per_s"])
            pairs = (("tau_wall", "tau_wall"), ("p_wall", "p_wall"), ("eta_wall", "eta_wall"),
                     ("u_mean", "u"), ("mu_base", "mu_base"))
            for name, q in pairs:
                if g.get(q):
                    row[name] = f"{g[q]['mean']:.6g}"
                    if name + "_sem" in SUMMARY_FIELDS:
                        row[name + "_sem"] = f"{g[q]['sem']:.3g}"
            for q in ("froude", "tan_theta", "acceleration_from_base", "thickness"):
                if der.get(q) is not None:
                    row[q] = f"{der[q]:.6g}"
            for q, v in core_values(d).items():
                row[q] = "" if v is None else f"{v:.6g}"
        w.writerow(row)
    path = Path(directory) / "summary.csv"
    atomic_write_text(path, buf.getvalue())
    return path


def _extendable(c: FlowCampaign, case: FlowCase) -> bool:
    """Done because its time budget was spent, and the campaign's budget is now larger."""
    try:
        d = read_json(c.result_path(case))
    except (OSError, ValueError):
        return False
    if d.get("status") != "done" or d.get("stop_reason") != "time budget spent":
        return False
    chunk = FlowSetup.derive(case, c.settings).time_per_chunk
    return d["steady"]["total_time"] < c.settings.max_time - 0.5 * chunk - 1e-9


def reanalyse_flow_campaign(c: FlowCampaign) -> int:
    """Recompute every finished case's result from its kept chunks; returns the count."""
    from .campaign import _Lock
    n = 0
    with _Lock(c):
        for case in c.cases:
            rp = c.result_path(case)
            if not rp.exists():
                continue
            old = read_json(rp)
            if old.get("status") != "done":
                continue
            atomic_write_json(rp, reanalyse_flow(case, c.settings, c.seed_for(case),
                                                 c.case_workdir(case), campaign=c.name,
                                                 previous=old))
            n += 1
        write_flow_summary(c.output)
    return n


def run_flow_campaign(c: FlowCampaign, *, retry_failed: bool = False, extend: bool = False,
                      stop: threading.Event | None = None, log=None) -> dict[str, int]:
    """Run every pending case of c, one after the other (resumable; one runner per
    campaign, file lock).  Results are written atomically as each case finishes.
    extend: also continue the cases that spent their time budget when the campaign's
    max_time has since been raised (from their kept chunks)."""
    import sys

    from .campaign import (CampaignLocked, _install_signal_handlers, _Lock,  # noqa: F401
                           _restore_signal_handlers, _stamp)
    from .store import RESULT_SCHEMA  # noqa: F401

    log = log or sys.stderr
    stop = stop or threading.Event()
    counts = {"done": 0, "failed": 0, "skipped": 0, "interrupted": 0}
    with _Lock(c):
        c.output.mkdir(parents=True, exist_ok=True)
        atomic_write_json(c.output / f"campaign_{c.name}.json",
                          {"name": c.name, "file": str(c.path), "description": c.description,
                           "campaign": c.raw})
        old = _install_signal_handlers(stop)
        try:
            for case, st, _ in flow_status(c):
                if ((st == "done" and not (extend and _extendable(c, case)))
                        or (st == "failed" and not retry_failed)):
                    counts["skipped"] += 1
                    continue
                if stop.is_set():
                    counts["interrupted"] = 1
                    break

                def on_progress(key, t, budget, msg):
                    print(f"{_stamp()} {key}: time {t:.1f}/{budget:g} {msg}", file=log,
                          flush=True)
                try:
                    res = run_flow(case, c.settings, c.seed_for(case), c.case_workdir(case),
                                   campaign=c.name, stop=stop, progress=on_progress)
                except PointInterrupted:
                    counts["interrupted"] = 1
                    break
                except Exception as exc:  # recorded, the campaign goes on
                    import traceback
                    res = {"schema": FLOW_SCHEMA, "status": "failed", "campaign": c.name,
                           "key": case.key, "kind": case.kind, "case": case.to_dict(),
                           "error": f"{type(exc).__name__}: {exc}",
                           "log_tail": traceback.format_exc()[-4000:],
                           "metadata": {"seed": c.seed_for(case)}}
                atomic_write_json(c.result_path(case), res)
                write_flow_summary(c.output)
                counts[res["status"]] += 1
                line = _one_line(res) if res["status"] == "done" else "FAILED: " + res["error"]
                print(f"{_stamp()} {case.key}: {line}", file=log, flush=True)
        finally:
            _restore_signal_handlers(old)
    return counts
