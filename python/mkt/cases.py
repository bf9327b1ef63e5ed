"""Tutorial cases: run them with progress, and report on the results.

``mkt case run NAME`` copies ``tutorials/NAME`` into a run folder (default
``runs/NAME``), optionally shortens it, and runs the case's own ``Allrun`` (serial,
or ``--np N`` with decomposePar/reconstructPar) while a progress bar follows the
solver log. An interrupted run continues with ``--resume`` from its latest time.
``mkt case report NAME`` writes PNG figures and a ``summary.json`` for a finished
run: bed pressure drop against time and against the bed weight, bed height and
expansion, solids-fraction snapshots, time-averaged solids-fraction profiles, the
solids inventory, and the comparison of two runs (the new model against stock
kinetic theory on the same bed).

Definitions used in the report (see also tutorials/*/README.md):

* pressure drop Δp = ⟨p⟩inlet − ⟨p⟩outlet − ρgas g L (area averages; the gas
  hydrostatic head over the column height L is removed so that Δp is the part that
  supports the bed);
* bed weight per area W = ms g (1 − ρgas/ρs)/A, ms = ρs ∫ αs dV, A = inlet area;
* bed height = the lowest height above which the horizontally averaged solids
  fraction stays below half its initial packed value (0.55/2); expansion = height /
  initial height;
* "fluidised" averages are taken over t ≥ ``--t-start`` (default: the later half of
  the run);
* the standard error of the time-averaged Δp/W is estimated by block averaging
  (mkt.dem.stats.blocking); a slugging bed needs many seconds for it to fall to 1 %;
  ``--pool RUN_DIR:T_START`` pools the average with independent runs of the same bed
  (e.g. a second run resumed from a written time of the first: the flow is chaotic,
  and the 8-digit rounding of the restart fields is enough for the two to part within
  a few seconds — measured in tutorials/fluidisedBed/README.md; discard that part
  with T_START);
* phase-pressure force F: the upward force per area of the solvers' −pPrime ∇α term
  on the solids (``phase_pressure_force``, when the run writes ``pPrime``), from the
  written snapshots; reported beside Δp as a diagnostic (the other terms of the
  mixture momentum balance — solids stress on the inlet face, acceleration — are not
  measured).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .fileio import atomic_write_text, save_figure

ROOT = Path(__file__).resolve().parents[2]
TUTORIALS = ROOT / "tutorials"
PLATFORM_LIB = ROOT / "platform" / "lib"
G = 9.81
HEIGHT_THRESHOLD = 0.5 * 0.55
"""Bed surface: row-averaged solids fraction of half the initial packed value 0.55."""
MIN_SERIES = 16
"""Fewest values of a series whose time-average error is estimated (block averaging)."""

__all__ = ["CASES", "run_case", "report", "load_series", "add_subparser"]


@dataclass(frozen=True)
class CaseInfo:
    name: str
    kind: str          # "bed", "shear" or "chute"
    description: str


CASES: dict[str, CaseInfo] = {
    "fluidisedBed": CaseInfo("fluidisedBed", "bed",
                             "bubbling bed, twoPhaseEulerFoam, ChialvoSundaresan model"),
    "fluidisedBedKineticTheory": CaseInfo("fluidisedBedKineticTheory", "bed",
                                          "the same bed with stock kineticTheory"),
    "reactingFluidisedBed": CaseInfo("reactingFluidisedBed", "bed",
                                     "the bed with reactingTwoPhaseEulerFoam, new model"),
    "homogeneousShear": CaseInfo("homogeneousShear", "shear",
                                 "periodic simple-shear box of the verification"),
    "inclinedChute": CaseInfo("inclinedChute", "chute",
                              "dense frictional flow down a rough incline"),
}


OPENFOAM_ENV = {
    "WM_PROJECT_DIR": "/usr/share/openfoam",   # Debian: do not source etc/bashrc
    "WM_PROJECT_VERSION": "v1912",
    "OMPI_ALLOW_RUN_AS_ROOT": "1",
    "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
}


def openfoam_env() -> dict[str, str]:
    """The environment OpenFOAM programs need here (also set in os.environ, for the
    OpenFOAM utilities that foamlib calls)."""
    for key, value in OPENFOAM_ENV.items():
        os.environ.setdefault(key, value)
    env = dict(os.environ)
    env.setdefault("MKT_LIB_DIR", str(PLATFORM_LIB))
    return env


def _case_info(name: str) -> CaseInfo:
    if name not in CASES or not (TUTORIALS / name).is_dir():
        valid = [n for n in CASES if (TUTORIALS / n).is_dir()]
        raise ValueError(f"case NAME = {name!r} is not a tutorial; valid names: {valid}")
    return CASES[name]


# =============================================================================
# running
# =============================================================================

def _set_entry(path: Path, key: str | tuple[str, ...], value: Any) -> None:
    from foamlib import FoamFile

    FoamFile(path)[key] = value


def _get_entry(path: Path, key: str) -> Any:
    from foamlib import FoamFile

    return FoamFile(path)[key]


def _latest_time(run_dir: Path) -> float:
    times = []
    for base in [run_dir, *sorted(run_dir.glob("processor*"))]:
        for p in base.iterdir() if base.is_dir() else []:
            try:
                times.append(float(p.name))
            except ValueError:
                pass
    return max(times, default=0.0)


def run_case(name: str, run_dir: str | os.PathLike[str] | None = None, *, np_: int = 1,
             end_time: float | None = None, write_interval: float | None = None,
             resume: bool = False, progress: bool = True, timeout: float | None = None,
             edits: dict[str, dict[str | tuple[str, ...], Any]] | None = None,
             bar_position: int = 0,
             start_from: tuple[str | os.PathLike[str], float] | None = None) -> Path:
    """Copy tutorial ``name`` to ``run_dir`` and run its Allrun; returns the run folder.

    ``end_time``/``write_interval`` shorten or change the run (system/controlDict of
    the copy). ``edits`` = {relative file: {key: value}} changes any other
    dictionary entry of the copy (e.g. a coarser mesh for tests); a nested entry's key
    is a tuple, e.g. ("solvers", '"alpha.*"', "tolerance"). ``resume=True``
    continues an interrupted run from its latest time instead of starting afresh.
    ``start_from=(other run folder, t)`` starts a new run from the written time t of
    another run of the same case (its case files, mesh, the time directory t and its
    function-object history up to t): a second, independent realisation of a chaotic
    flow for pooled time averages (``mkt case report --pool``).
    """
    _case_info(name)
    if np_ < 1:
        raise ValueError(f"--np = {np_} must be >= 1")
    if end_time is not None and not end_time > 0:
        raise ValueError(f"--end-time = {end_time} must be > 0")
    run = (Path(run_dir) if run_dir is not None else ROOT / "runs" / name).resolve()
    control = run / "system" / "controlDict"
    if start_from is not None:
        if resume:
            raise ValueError("--start-from and --resume exclude each other")
        _fork_run(Path(start_from[0]).resolve(), float(start_from[1]), run)
        resume = True
    if resume:
        if not control.exists():
            raise ValueError(f"--resume: run folder {str(run)!r} has no case to resume")
        if _latest_time(run) <= 0:
            resume = False
    if not resume:
        if run.exists():
            shutil.rmtree(run)
        shutil.copytree(TUTORIALS / name, run, ignore=shutil.ignore_patterns(
            "log.*", "processor*", "postProcessing", "[1-9]*", "0.[0-9]*"))
    if end_time is not None:
        _set_entry(control, "endTime", end_time)
    if write_interval is not None:
        _set_entry(control, "writeInterval", write_interval)
    for rel, entries in (edits or {}).items():
        for key, value in entries.items():
            _set_entry(run / rel, key, value)
    t_end = float(_get_entry(control, "endTime"))
    env = openfoam_env()
    env["NP"] = str(np_)
    if resume:
        env["RESUME"] = "1"
    solver = str(_get_entry(control, "application"))
    log = run / f"log.{solver}"
    t0 = time.time()
    proc = subprocess.Popen(["sh", str(run / "Allrun")], cwd=run, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            start_new_session=True)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=t_end, desc=f"{name} (np {np_})", unit="s sim", position=bar_position,
                   bar_format="{l_bar}{bar}| {n:.4g}/{total:.4g} s [{elapsed}<{remaining}]")
    pattern = re.compile(r"^Time = ([0-9.eE+-]+)\s*$", re.M)
    pos, last = 0, 0.0
    try:
        while proc.poll() is None:
            time.sleep(0.5)
            if timeout is not None and time.time() - t0 > timeout:
                raise TimeoutError(f"case {name} exceeded {timeout} s")
            if log.exists():
                with open(log, errors="replace") as fh:
                    fh.seek(pos)
                    chunk = fh.read()
                    pos = fh.tell()
                found = pattern.findall(chunk)
                if found and bar is not None:
                    t = float(found[-1])
                    bar.update(max(0.0, t - last))
                    last = t
    except BaseException:
        os.killpg(proc.pid, signal.SIGTERM)
        proc.wait()
        raise
    finally:
        if bar is not None:
            bar.close()
    out = proc.stdout.read() if proc.stdout else ""
    if proc.returncode != 0:
        raise RuntimeError(f"case {name} failed in {run} (exit {proc.returncode}):\n{out[-3000:]}")
    return run


def _fork_run(source: Path, t: float, run: Path) -> None:
    """Copy run ``source`` at its written time t to a new run folder ``run``."""
    if not (source / "system" / "controlDict").exists():
        raise ValueError(f"--start-from: {str(source)!r} is not a run folder (no system/controlDict)")
    times = {float(p.name): p for p in _time_dirs(source)}
    match = [v for k, v in times.items() if abs(k - t) <= 1e-9 * max(1.0, abs(t))]
    if not match or t <= 0:
        written = ", ".join(f"{k:g}" for k in sorted(times) if k > 0) or "none"
        raise ValueError(f"--start-from: {str(source)!r} has no written time {t:g} "
                         f"(written times > 0: {written})")
    if run == source:
        raise ValueError("--start-from: the new run folder is the source run")
    if run.exists():
        shutil.rmtree(run)

    def ignore(folder: str, names: list[str]) -> list[str]:
        if Path(folder) != source:
            return []
        return [n for n in names if n.startswith(("log.", "processor")) or n == "postProcessing"
                or (_is_time(n) and float(n) != 0.0)]

    shutil.copytree(source, run, ignore=ignore)
    shutil.copytree(match[0], run / match[0].name)
    # the function-object history up to t (load_series drops a segment's rows after
    # the start of the next one, so the rows after t are superseded by the new run)
    history = source / "postProcessing"
    for fn in (history.iterdir() if history.is_dir() else []):
        for start in fn.iterdir():
            if _is_time(start.name) and float(start.name) <= t * (1 + 1e-12):
                shutil.copytree(start, run / "postProcessing" / fn.name / start.name)


# =============================================================================
# reading results
# =============================================================================

def load_series(run: Path, function: str) -> tuple[np.ndarray, np.ndarray]:
    """Time series of a function object (postProcessing/<function>/<t>/*.dat), joined
    across restarts; returns (time, value), times strictly increasing.

    A run that was interrupted and resumed from its latest written time has a segment
    per start time; the interrupted process usually wrote past the time the next
    segment restarts from. Its rows after that restart time are dropped: the resumed
    run (started from the written fields) is the trajectory that continues."""
    base = run / "postProcessing" / function
    if not base.is_dir():
        raise ValueError(f"run {str(run)!r} has no postProcessing/{function}")
    segments = []
    for start in sorted((p for p in base.iterdir() if _is_time(p.name)), key=lambda p: float(p.name)):
        rows = [np.loadtxt(dat, comments="#", ndmin=2)[:, :2] for dat in sorted(start.glob("*.dat"))]
        rows = [r for r in rows if r.size]
        if rows:
            segments.append((float(start.name), np.concatenate(rows)))
    if not segments:
        raise ValueError(f"run {str(run)!r}: postProcessing/{function} is empty")
    kept = []
    for i, (_start, data) in enumerate(segments):
        if i + 1 < len(segments):
            data = data[data[:, 0] <= segments[i + 1][0] * (1 + 1e-12)]
        kept.append(data)
    data = np.concatenate(kept)
    t, idx = np.unique(data[:, 0], return_index=True)
    return t, data[idx, 1]


def _gas_density(run: Path, p: float) -> float:
    """Ideal-gas density of the continuous phase at pressure p (from its thermo file)."""
    from foamlib import FoamFieldFile, FoamFile

    thermo = FoamFile(run / "constant" / "thermophysicalProperties.air")
    mw = float(thermo["mixture"]["specie"]["molWeight"])
    T = FoamFieldFile(run / "0" / "T.air").internal_field
    T = float(np.mean(T))
    return p * mw * 1e-3 / (8.314462618 * T)


def _solids_density(run: Path) -> float:
    from foamlib import FoamFile

    thermo = FoamFile(run / "constant" / "thermophysicalProperties.particles")
    return float(thermo["mixture"]["equationOfState"]["rho"])


def _snapshots(run: Path) -> tuple[np.ndarray, np.ndarray, list[np.ndarray]]:
    """Cell centres and alpha.particles at every written time (reconstructed)."""
    from foamlib import FoamCase

    openfoam_env()
    case = FoamCase(run)
    times = [case[i] for i in range(len(case))]
    times = [t for t in times if (t.path / "alpha.particles").exists()]
    centres = np.asarray(times[0].cell_centers().internal_field)
    alphas = [np.asarray(t["alpha.particles"].internal_field, dtype=float) for t in times]
    return np.array([t.time for t in times]), centres, alphas


def _row_profile(centres: np.ndarray, alpha: np.ndarray, axis: int = 1):
    """Horizontally averaged alpha against the coordinate ``axis`` (structured mesh)."""
    y = np.round(centres[:, axis], 10)
    ys, inv = np.unique(y, return_inverse=True)
    prof = np.bincount(inv, weights=alpha) / np.bincount(inv)
    return ys, prof


def bed_height(centres: np.ndarray, alpha: np.ndarray, threshold: float) -> float:
    """Lowest height above which the row-averaged solids fraction stays below threshold."""
    ys, prof = _row_profile(centres, alpha)
    above = prof >= threshold
    if not np.any(above):
        return 0.0
    i = int(np.max(np.nonzero(above)[0]))
    if i + 1 >= len(ys):
        return float(ys[-1])
    # linear interpolation of the crossing between rows i and i+1
    p0, p1 = prof[i], prof[i + 1]
    w = (p0 - threshold) / (p0 - p1) if p0 != p1 else 0.0
    return float(ys[i] + w * (ys[i + 1] - ys[i]))


def time_averaged_alpha(run: Path, times: np.ndarray, alphas: list[np.ndarray],
                        t_start: float) -> tuple[np.ndarray, str]:
    """Time-averaged solids fraction: the solver's every-step fieldAverage
    (alpha.particlesMean at the latest time, averaged from its timeStart) when the
    run has one, else the mean of the written snapshots with t ≥ t_start."""
    from foamlib import FoamFieldFile, FoamFile

    latest = _time_dirs(run)[-1]
    mean_file = latest / "alpha.particlesMean"
    if mean_file.exists():
        try:
            ts = float(FoamFile(run / "system" / "controlDict")["functions"]["fieldAverage1"]["timeStart"])
        except (KeyError, TypeError):
            ts = 0.0
        if ts < float(latest.name):
            field = np.asarray(FoamFieldFile(mean_file).internal_field, dtype=float)
            return field, f"fieldAverage every step, {ts:g} s ≤ t ≤ {float(latest.name):g} s"
    sel = [a for tt, a in zip(times, alphas) if tt >= t_start]
    if not sel:
        sel = alphas[-1:]
    return np.mean(sel, axis=0), f"{len(sel)} snapshots, t ≥ {t_start:g} s"


def _time_dirs(run: Path) -> list[Path]:
    """The (reconstructed) time directories of a run, in time order."""
    return sorted((p for p in run.iterdir() if _is_time(p.name)), key=lambda p: float(p.name))


def _is_time(name: str) -> bool:
    try:
        float(name)
        return True
    except ValueError:
        return False


def _execution(run: Path) -> dict[str, float]:
    logs = sorted(run.glob("log.*Foam"))
    if not logs:
        return {}
    text = logs[0].read_text(errors="replace")
    ex = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s", text)
    ts = re.findall(r"^Time = ([0-9.eE+-]+)\s*$", text, re.M)
    if not ex or not ts:
        return {}
    wall = float(ex[-1])
    steps = len(ts)
    sim = float(ts[-1]) - float(ts[0])
    return {"execution_time_s": wall, "time_steps": steps,
            "seconds_per_step": wall / steps,
            "seconds_per_simulated_second": wall / sim if sim > 0 else math.nan}


def _geometry(run: Path) -> tuple[float, float]:
    """Column length (y extent) and inlet area (x × z extent) from blockMeshDict."""
    from foamlib import FoamFile

    bm = FoamFile(run / "system" / "blockMeshDict")
    verts = np.asarray(bm["vertices"], dtype=float) * float(bm.get("scale", 1) or 1)
    ext = verts.max(axis=0) - verts.min(axis=0)
    return float(ext[1]), float(ext[0] * ext[2])


def pressure_drop(run: Path) -> tuple[np.ndarray, np.ndarray, float]:
    """(t, Δp, ρgas): inlet minus outlet area-averaged p minus the gas head ρgas g L."""
    t_in, p_in = load_series(run, "inletPressure")
    t_out, p_out = load_series(run, "outletPressure")
    n = min(len(t_in), len(t_out))
    length, _area = _geometry(run)
    rho_g = _gas_density(run, float(np.mean(p_out[:n])))
    return t_in[:n], p_in[:n] - p_out[:n] - rho_g * G * length, rho_g


# The names under which the solvers interpolate the phase-pressure diffusivity of the
# ChialvoSundaresan model to the faces (twoPhaseEulerFoam pU/pEqn.H; the reacting
# family's MomentumTransferPhaseSystem), to find the scheme fvSchemes gives them.
PPRIME_INTERPOLATION_NAMES = (
    "interpolate((rAU.particles*(turbulentDispersionModel:D+pPrime.particles)))",
    "interpolate((rAU.particles*pPrime.particles))",
    "interpolate(pPrime.particles)",
)


def pprime_interpolation(run: Path) -> str:
    """The interpolation scheme of the phase-pressure diffusivity in ``system/fvSchemes``:
    the first ``interpolationSchemes`` key (a regular expression, as OpenFOAM reads it)
    that matches one of PPRIME_INTERPOLATION_NAMES, else ``default``."""
    from foamlib import FoamFile

    schemes = FoamFile(run / "system" / "fvSchemes")["interpolationSchemes"]
    for key, value in schemes.items():
        if key == "default":
            continue
        pattern = key.strip('"')
        if any(re.fullmatch(pattern, n) or n == pattern for n in PPRIME_INTERPOLATION_NAMES):
            return str(value).split()[0]
    return str(schemes["default"]).split()[0]


def phase_pressure_force(run: Path, centres: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(t, F): the upward force per bed area of the solvers' phase-pressure term.

    twoPhaseEulerFoam and reactingTwoPhaseEulerFoam apply the particle pressure as the
    face flux interpolate(rAU pPrime) snGrad(α) (pU/pEqn.H): a force −pPrime ∇α on the
    solids, not −∇p. Summed over a column of the structured mesh it is
    F = Σ_interior horizontal faces pPrime_f (α_below − α_above) (pPrime_f interpolated
    as fvSchemes says: the average of the two cells for ``linear``, the smaller one for
    ``localMin``; no contribution from the inlet and outlet faces, where α is
    zero-gradient), averaged over the columns. Read at the written times that hold
    ``pPrime.particles`` (``writeDiagnostics on`` in the ChialvoSundaresan RAS model);
    empty arrays otherwise, and for other interpolation schemes. In the time-averaged
    mixture momentum balance of a bed, W = Δp + F + (the solids stress on the inlet
    face and the wall shear, not computed here). Not
    meaningful where α exceeds φc: pPrime of the regularised branch is ~1e7 Pa and
    more, and the written digits of α do not resolve the differences it multiplies.
    """
    from foamlib import FoamFieldFile

    scheme = pprime_interpolation(run)
    if scheme not in ("linear", "localMin"):
        return np.array([]), np.array([])

    x = np.round(centres[:, 0], 10)
    y = np.round(centres[:, 1], 10)
    xs, ix = np.unique(x, return_inverse=True)
    ys, iy = np.unique(y, return_inverse=True)
    if len(xs) * len(ys) != len(centres):
        return np.array([]), np.array([])          # not a structured 2D mesh
    ts, fs = [], []
    for p in _time_dirs(run):
        fp, fa = p / "pPrime.particles", p / "alpha.particles"
        if not (fp.exists() and fa.exists()):
            continue
        grid_p = np.zeros((len(ys), len(xs)))
        grid_a = np.zeros((len(ys), len(xs)))
        grid_p[iy, ix] = np.asarray(FoamFieldFile(fp).internal_field, dtype=float)
        grid_a[iy, ix] = np.asarray(FoamFieldFile(fa).internal_field, dtype=float)
        if scheme == "linear":
            pf = 0.5 * (grid_p[1:] + grid_p[:-1])   # uniform mesh: weights 1/2
        else:
            pf = np.minimum(grid_p[1:], grid_p[:-1])
        ts.append(float(p.name))
        fs.append(float(np.mean(np.sum(pf * (grid_a[:-1] - grid_a[1:]), axis=0))))
    return np.array(ts), np.array(fs)


def _solids_mass_and_weight(run: Path, rho_g: float) -> tuple[np.ndarray, float]:
    """(solids mass series [kg], bed weight per area W [Pa] from the initial mass)."""
    _length, area = _geometry(run)
    _tv, vs = load_series(run, "solidsVolume")
    rho_s = _solids_density(run)
    mass = rho_s * vs
    return mass, float(mass[0] * G * (1.0 - rho_g / rho_s) / area)


def pooled_time_average(chains: list[np.ndarray]) -> dict[str, Any]:
    """Time average of one quantity over independent runs ("chains") of the same case.

    Each chain is a series sampled at the same constant interval. The pooled mean is
    the sample-weighted mean Σ nᵢ x̄ᵢ / N; as the chains are independent, its standard
    error is √(Σ (nᵢ/N)² sᵢ²), sᵢ the block-averaging error of chain i. Also returns
    each chain's (n, mean, standard error) and, for two or more chains, the largest
    |x̄ᵢ − pooled mean| in units of its own standard error (consistency of the chains).

    A block-averaging error from a few blocks is itself uncertain (±1/√(2(k−1)) for k
    blocks), so a second estimate is returned: batch means pooled over the chains
    (batches of 2^(L−1), 2^L, 2^(L+1) values, L the blocking level of the longest
    chain; sizes with at least 8 batches in all), SE = std(batch means)/√K. Batches
    too short for the correlation time bias it low for a positively correlated
    series and high for an oscillating one (a slugging bed's Δp: neighbouring 0.5 s
    batch means correlate at −0.6), so ``standard_error_max``, the largest of all
    these estimates, is the one to test a tolerance with.
    """
    from .dem.stats import blocking

    if not chains:
        raise ValueError("pooled_time_average: no chains")
    xs = [np.asarray(x, dtype=float) for x in chains]
    for i, x in enumerate(xs):
        if x.ndim != 1 or len(x) < MIN_SERIES:
            raise ValueError(f"pooled_time_average: chain {i} has {x.size} values, "
                             f"needs >= {MIN_SERIES}")
    blocks = [blocking(x) for x in xs]
    n = np.array([len(x) for x in xs], dtype=float)
    m = np.array([b.mean for b in blocks])
    se = np.array([b.sem for b in blocks])
    w = n / n.sum()
    mean = float(w @ m)
    out: dict[str, Any] = {
        "mean": mean, "standard_error": float(np.sqrt(w**2 @ se**2)),
        "chains": [{"samples": len(x), "mean": b.mean, "standard_error": b.sem}
                   for x, b in zip(xs, blocks)]}
    if len(xs) > 1:
        out["max_chain_deviation_in_standard_errors"] = float(np.max(np.abs(m - mean) / se))
    level = blocks[int(np.argmax(n))].level
    batch_se = {}
    for size in (2 ** max(level - 1, 0), 2 ** level, 2 ** (level + 1)):
        z = [x[len(x) % size:].reshape(-1, size).mean(axis=1) for x in xs if len(x) >= size]
        z = np.concatenate(z) if z else np.array([])
        if len(z) >= 8:
            batch_se[int(size)] = float(np.std(z, ddof=1) / math.sqrt(len(z)))
    out["batch_means_standard_errors"] = batch_se
    out["standard_error_max"] = max([out["standard_error"], *batch_se.values()])
    return out


def _dp_over_weight(run: Path, t_start: float) -> tuple[np.ndarray, np.ndarray]:
    """(t, Δp/W) of a bed run for t ≥ t_start; ValueError if fewer than MIN_SERIES samples."""
    t, dp, rho_g = pressure_drop(Path(run))
    _mass, weight = _solids_mass_and_weight(Path(run), rho_g)
    sel = t >= t_start
    if np.count_nonzero(sel) < MIN_SERIES:
        raise ValueError(f"run {str(run)!r}: fewer than {MIN_SERIES} pressure-drop samples after "
                         f"t = {t_start:g} s (it ends at {t[-1]:g} s)")
    return t[sel], dp[sel] / weight


def pooled_dp_over_weight(chains: list[tuple[Path, float]],
                          figure: str | os.PathLike[str] | None = None) -> dict[str, Any]:
    """Pooled time average of Δp/W over independent runs of one bed, each as
    (run folder, start of its average [s]); see pooled_time_average. ``figure``: also
    draw each run's running average with the pooled result and the ±3 % band (PNG)."""
    series = [_dp_over_weight(run, t_start) for run, t_start in chains]
    out = pooled_time_average([x for _t, x in series])
    for c, (run, t_start), (t, _x) in zip(out["chains"], chains, series):
        c.update(run=str(run), t_start=float(t_start), t_end=float(t[-1]))
    if figure is not None:
        plt = _plt()
        fig, ax = plt.subplots(figsize=(8, 4))
        for (run, _ts), (t, x), c in zip(chains, series, out["chains"]):
            running = np.cumsum(x) / np.arange(1, len(x) + 1)
            ax.plot(t, running, lw=1.2, label=f"{Path(run).name}: running average from "
                                              f"{c['t_start']:g} s, end {c['mean']:.4f} ± "
                                              f"{c['standard_error']:.4f}")
        t_last = max(float(t[-1]) for t, _x in series)
        ax.errorbar([t_last], [out["mean"]], yerr=[2 * out["standard_error_max"]], fmt="ks",
                    capsize=4, label=f"pooled: {out['mean']:.4f} ± {out['standard_error']:.4f} "
                                     f"(bar: ±2 × the largest error estimate, "
                                     f"{out['standard_error_max']:.4f})")
        ax.axhline(1.0, color="k", ls="--", lw=1)
        ax.axhspan(0.97, 1.03, color="0.85", zorder=0, label="Δp = W ± 3 %")
        ax.set_ylim(0.85, 1.15)
        ax.set_xlabel("t [s]")
        ax.set_ylabel(r"time average of $\Delta p / W$")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
        save_figure(fig, Path(figure))
        plt.close(fig)
    return out


def _standard_error(x: np.ndarray) -> float:
    """Standard error of the time average of a correlated series (block averaging,
    mkt.dem.stats.blocking: the same method as the DEM statistics); NaN if too short."""
    from .dem.stats import blocking

    if len(x) < MIN_SERIES:
        return math.nan
    return blocking(np.asarray(x, dtype=float)).sem


def _written_min_max(run: Path, field: str) -> list[tuple[float, float]]:
    """(min, max) of a written cell field at every time directory that holds it."""
    from foamlib import FoamFieldFile

    out = []
    for p in _time_dirs(run):
        if (p / field).exists():
            v = np.asarray(FoamFieldFile(p / field).internal_field, dtype=float)
            out.append((float(np.min(v)), float(np.max(v))))
    return out


def bed_summary(run: Path, t_start: float | None = None,
                snapshots: tuple | None = None, drop: tuple | None = None,
                force: tuple | None = None) -> dict[str, Any]:
    """Numbers of a fluidised-bed run (definitions in the module docstring).

    ``snapshots``, ``drop`` and ``force``: the results of _snapshots, pressure_drop and
    phase_pressure_force for this run when the caller has them already."""
    run = Path(run)
    t, dp, rho_g = drop if drop is not None else pressure_drop(run)
    mass, weight = _solids_mass_and_weight(run, rho_g)
    if t_start is None:
        t_start = 0.5 * float(t[-1])
    sel = t >= t_start
    times, centres, alphas = snapshots if snapshots is not None else _snapshots(run)
    heights = np.array([bed_height(centres, a, HEIGHT_THRESHOLD) for a in alphas])
    h0 = heights[0] if heights[0] > 0 else math.nan
    selh = times >= t_start
    out = {
        "run": str(run),
        "t_end": float(t[-1]),
        "t_start_average": float(t_start),
        "bed_weight_per_area_Pa": float(weight),
        "dp_mean_Pa": float(np.mean(dp[sel])),
        "dp_std_Pa": float(np.std(dp[sel])),
        "dp_over_weight": float(np.mean(dp[sel]) / weight),
        "dp_over_weight_standard_error": _standard_error(dp[sel] / weight),
        "gas_density_kg_m3": rho_g,
        "solids_mass_initial_kg": float(mass[0]),
        "solids_mass_relative_drift_max": float(np.max(np.abs(mass / mass[0] - 1.0))),
        "bed_height_initial_m": float(h0),
        "bed_height_mean_m": float(np.mean(heights[selh])) if np.any(selh) else math.nan,
        "bed_expansion_mean": float(np.mean(heights[selh]) / h0) if np.any(selh) else math.nan,
        "snapshots": len(times),
        "min_alpha": float(min(a.min() for a in alphas)),
        "max_alpha": float(max(a.max() for a in alphas)),
        "finite": bool(all(np.all(np.isfinite(a)) for a in alphas)),
    }
    thetas = _written_min_max(run, "Theta.particles")
    if thetas:
        out["min_Theta"], out["max_Theta"] = min(v[0] for v in thetas), max(v[1] for v in thetas)
        out["finite"] = out["finite"] and all(math.isfinite(v[0]) and math.isfinite(v[1])
                                              for v in thetas)
    tf, force = force if force is not None else phase_pressure_force(run, centres)
    sel_f = tf >= t_start
    if np.count_nonzero(sel_f) >= 2:
        # Δp at the same instants (its series is written every few steps)
        dp_f = np.interp(tf[sel_f], t, dp)
        bal = (dp_f + force[sel_f]) / weight
        out.update({
            "phase_pressure_force_mean_Pa": float(np.mean(force[sel_f])),
            "phase_pressure_force_snapshots": int(np.count_nonzero(sel_f)),
            "dp_at_snapshots_over_weight": float(np.mean(dp_f) / weight),
            "dp_plus_F_over_weight": float(np.mean(bal)),
            # snapshots 1/writeInterval apart, treated as independent: a lower bound
            "dp_plus_F_naive_standard_error": float(np.std(bal, ddof=1) / math.sqrt(len(bal))),
        })
    out.update(_execution(run))
    return out


# =============================================================================
# report
# =============================================================================

def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def report(runs: dict[str, Path], out_dir: str | os.PathLike[str],
           t_start: float | None = None) -> dict[str, Any]:
    """Write the bed report for one or more runs (label → run folder); returns summaries.

    With two or more runs the figures overlay them (e.g. the new model against stock
    kinetic theory on the same bed).
    """
    plt = _plt()
    out = Path(out_dir)
    summaries: dict[str, Any] = {}
    series = {}
    forces = {}
    for label, run in runs.items():
        snaps = _snapshots(run)
        drop = pressure_drop(run)
        forces[label] = phase_pressure_force(run, snaps[1])
        summaries[label] = bed_summary(run, t_start, snaps, drop, forces[label])
        series[label] = (drop[0], drop[1], *snaps)

    # 1. pressure drop against time
    fig, ax = plt.subplots(figsize=(8, 4))
    for label, (t, dp, _times, _centres, _alphas) in series.items():
        sm = summaries[label]
        line, = ax.plot(t, dp, lw=0.8,
                        label=f"{label}: mean of t ≥ t_start {sm['dp_mean_Pa']:.0f} Pa = "
                              f"({sm['dp_over_weight']:.3f} ± "
                              f"{sm['dp_over_weight_standard_error']:.3f}) W")
        tf, force = forces[label]
        if len(tf):
            bal = summaries[label].get("dp_plus_F_over_weight", math.nan)
            ax.plot(tf, np.interp(tf, t, dp) + force, "o", ms=3, color=line.get_color(),
                    label=f"{label}: Δp + phase-pressure force F (mean of t ≥ t_start: "
                          f"{bal:.3f} W)")
    w = next(iter(summaries.values()))["bed_weight_per_area_Pa"]
    ax.axhline(w, color="k", ls="--", lw=1, label=f"bed weight / area = {w:.0f} Pa")
    ax.axhspan(0.97 * w, 1.03 * w, color="0.85", zorder=0, label="±3 %")
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"$\Delta p$ across the bed [Pa]")
    ax.set_ylim(0, 2 * w)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save_figure(fig, out / "pressure_drop.png")
    plt.close(fig)

    # 2. bed height against time
    fig, ax = plt.subplots(figsize=(8, 4))
    for label, (_t, _dp, times, centres, alphas) in series.items():
        h = [bed_height(centres, a, HEIGHT_THRESHOLD) for a in alphas]
        ax.plot(times, h, "o-", ms=3, label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("bed height [m]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save_figure(fig, out / "bed_height.png")
    plt.close(fig)

    # 3. snapshots of the solids fraction
    for label, (_t, _dp, times, centres, alphas) in series.items():
        k = min(8, len(times))
        pick = np.unique(np.linspace(0, len(times) - 1, k).round().astype(int))
        fig, axes = plt.subplots(1, len(pick), figsize=(1.6 * len(pick) + 1, 6), sharey=True)
        axes = np.atleast_1d(axes)
        x, y = centres[:, 0], centres[:, 1]
        for ax, i in zip(axes, pick):
            im = ax.tricontourf(x, y, alphas[i], levels=np.linspace(0, 0.65, 27), cmap="viridis")
            ax.set_title(f"t = {times[i]:.2f} s", fontsize=8)
            ax.set_aspect("equal")
            ax.set_xticks([])
        fig.colorbar(im, ax=axes.tolist(), label=r"$\alpha_s$", shrink=0.8)
        fig.suptitle(f"solids fraction, {label}")
        save_figure(fig, out / f"snapshots_{label}.png")
        plt.close(fig)

    # 4. time-averaged solids fraction profiles
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for label, (_t, _dp, times, centres, alphas) in series.items():
        mean, what = time_averaged_alpha(runs[label], times, alphas,
                                         summaries[label]["t_start_average"])
        summaries[label]["profile_average"] = what
        ys, prof = _row_profile(centres, mean, axis=1)
        line, = axes[0].plot(prof, ys, label=f"{label}: {what}")
        yc = np.round(centres[:, 1], 10)
        ylev = np.unique(yc)
        for target, ls in ((0.15, "-"), (0.3, "--")):
            row = ylev[np.argmin(np.abs(ylev - target))]
            m = yc == row
            order = np.argsort(centres[m, 0])
            axes[1].plot(centres[m, 0][order], mean[m][order], ls, color=line.get_color(),
                         label=f"{label}, y = {row:.2f} m")
    axes[0].set_xlabel(r"$\langle\alpha_s\rangle$ (horizontal and time average)")
    axes[0].set_ylabel("height y [m]")
    axes[1].set_xlabel("x [m]")
    axes[1].set_ylabel(r"$\langle\alpha_s\rangle$ (time average)")
    axes[0].set_xlim(0, 0.65)
    for ax, loc in zip(axes, ("upper right", "best")):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, loc=loc)
    save_figure(fig, out / "profiles.png")
    plt.close(fig)

    atomic_write_text(out / "summary.json", json.dumps(summaries, indent=2) + "\n")
    return summaries


# =============================================================================
# CLI
# =============================================================================

def _cmd_list(args: argparse.Namespace) -> int:
    for name, info in CASES.items():
        mark = "" if (TUTORIALS / name).is_dir() else "  (not available)"
        print(f"{name:28s} {info.description}{mark}")
    return 0


def _run_and_time(option: str, spec: str, what: str) -> tuple[Path, float]:
    """Parse the RUN_DIR:<what> value of a CLI option."""
    path, sep, ts = spec.rpartition(":")
    if not sep or not path:
        raise ValueError(f"{option} {spec!r}: expected RUN_DIR:{what}")
    try:
        return Path(path), float(ts)
    except ValueError:
        raise ValueError(f"{option} {spec!r}: {what} {ts!r} is not a number") from None


def _cmd_run(args: argparse.Namespace) -> int:
    start_from = _run_and_time("--start-from", args.start_from, "TIME") if args.start_from else None
    run = run_case(args.name, args.run_dir, np_=args.np, end_time=args.end_time,
                   write_interval=args.write_interval, resume=args.resume,
                   progress=not args.quiet, start_from=start_from)
    print(f"finished: {run}")
    if args.report:
        return _cmd_report(argparse.Namespace(name=args.name, run_dir=str(run), out=None,
                                              compare=args.compare, t_start=None, pool=None))
    return 0


def _cmd_report(args: argparse.Namespace) -> int:
    info = _case_info(args.name)
    run = Path(args.run_dir) if args.run_dir else ROOT / "runs" / args.name
    if not run.is_dir():
        raise ValueError(f"run folder {str(run)!r} does not exist (run `mkt case run {args.name}` first)")
    out = Path(args.out) if args.out else ROOT / "reports" / args.name
    if info.kind != "bed":
        raise ValueError(f"case {args.name!r} ({info.kind}) has no bed report; see its README")
    runs = {args.name: run}
    for other in args.compare or []:
        label, _, path = other.partition("=")
        if not path:
            label, path = Path(other).name, other
        if not Path(path).is_dir():
            raise ValueError(f"--compare run folder {path!r} does not exist")
        runs[label] = Path(path)
    pool = [_run_and_time("--pool", spec, "T_START") for spec in args.pool or []]
    for path, _t in pool:
        if not path.is_dir():
            raise ValueError(f"--pool run folder {str(path)!r} does not exist")
    summaries = report(runs, out, args.t_start)
    _print_summaries(summaries)
    if pool:
        chains = [(run, summaries[args.name]["t_start_average"])] + pool
        pooled = pooled_dp_over_weight(chains, figure=out / "pressure_drop_pooled.png")
        summaries[args.name]["dp_over_weight_pooled"] = pooled
        atomic_write_text(out / "summary.json", json.dumps(summaries, indent=2) + "\n")
        for c in pooled["chains"]:
            print(f"  chain {c['run']} ({c['t_start']:g}-{c['t_end']:g} s): dp/weight = "
                  f"{c['mean']:.4f} ± {c['standard_error']:.4f}")
        batch = ", ".join(f"{v:.4f}" for v in pooled["batch_means_standard_errors"].values())
        print(f"  pooled over {len(chains)} independent runs: dp/weight = {pooled['mean']:.4f} "
              f"± {pooled['standard_error']:.4f} (standard error; batch means: {batch}; "
              f"largest {pooled['standard_error_max']:.4f}; pressure_drop_pooled.png)")
    print(f"report: {out}")
    return 0


def _cmd_compare(args: argparse.Namespace) -> int:
    """Run the new-model bed and the stock bed side by side (one core each), then report."""
    from concurrent.futures import ThreadPoolExecutor

    names = [args.name, args.reference]
    for n in names:
        if _case_info(n).kind != "bed":
            raise ValueError(f"case {n!r} is not a fluidised bed")
    base = Path(args.runs)
    with ThreadPoolExecutor(max_workers=2) as pool:
        futures = [pool.submit(run_case, n, base / n, np_=args.np, end_time=args.end_time,
                               progress=not args.quiet, bar_position=i)
                   for i, n in enumerate(names)]
        runs = [f.result() for f in futures]
    out = Path(args.out) if args.out else ROOT / "reports" / args.name
    summaries = report({args.name: runs[0], args.reference: runs[1]}, out, args.t_start)
    _print_summaries(summaries)
    s0, s1 = summaries[args.name], summaries[args.reference]
    if "seconds_per_step" in s0 and "seconds_per_step" in s1:
        print(f"time per step, {args.name}/{args.reference}: "
              f"{s0['seconds_per_step'] / s1['seconds_per_step']:.3f} (run side by side)")
    print(f"report: {out}")
    return 0


def _print_summaries(summaries: dict[str, Any]) -> None:
    for label, s in summaries.items():
        print(f"{label}: dp/weight = {s['dp_over_weight']:.4f} "
              f"(dp {s['dp_mean_Pa']:.1f} ± {s['dp_std_Pa']:.1f} Pa, weight {s['bed_weight_per_area_Pa']:.1f} Pa), "
              f"expansion {s['bed_expansion_mean']:.3f}, mass drift {s['solids_mass_relative_drift_max']:.2e}, "
              f"{s.get('seconds_per_simulated_second', float('nan')):.0f} s per simulated s")
        print(f"  time average dp/weight = {s['dp_over_weight']:.3f} "
              f"± {s['dp_over_weight_standard_error']:.3f} (standard error, block averaging)")
        if "dp_plus_F_over_weight" in s:
            print(f"  phase-pressure force F = {s['phase_pressure_force_mean_Pa']:.0f} Pa "
                  f"({s['phase_pressure_force_snapshots']} snapshots), "
                  f"(dp + F)/weight = {s['dp_plus_F_over_weight']:.3f}")
        if "min_Theta" in s:
            print(f"  Theta in [{s['min_Theta']:.3g}, {s['max_Theta']:.3g}] m2/s2, "
                  f"{'all fields finite' if s['finite'] else 'NON-FINITE VALUES'}")


def add_subparser(subparsers: argparse._SubParsersAction) -> None:
    p = subparsers.add_parser("case", help="run tutorial cases and report on them",
                              description="Run the tutorials in tutorials/ and write reports.")
    sub = p.add_subparsers(dest="case_command", metavar="ACTION", required=True)
    q = sub.add_parser("list", help="list the tutorial cases")
    q.set_defaults(func=_cmd_list)
    q = sub.add_parser("run", help="run a tutorial (copy to a run folder, Allrun, progress bar)")
    q.add_argument("name", help="tutorial name (see `mkt case list`)")
    q.add_argument("--np", type=int, default=1, help="MPI ranks (decomposePar/reconstructPar); default 1")
    q.add_argument("--end-time", type=float, help="simulated end time, s (default: the tutorial's)")
    q.add_argument("--write-interval", type=float, help="write interval, s")
    q.add_argument("--run-dir", help="run folder (default runs/NAME)")
    q.add_argument("--resume", action="store_true", help="continue an interrupted run from its latest time")
    q.add_argument("--start-from", metavar="RUN_DIR:TIME",
                   help="start from the written time TIME of another run of the same case "
                        "(a second realisation of the flow, for `report --pool`)")
    q.add_argument("--report", action="store_true", help="write the report when finished")
    q.add_argument("--compare", action="append", metavar="[LABEL=]RUN_DIR",
                   help="with --report: overlay another run (repeatable)")
    q.add_argument("--quiet", action="store_true", help="no progress bar")
    q.set_defaults(func=_cmd_run)
    q = sub.add_parser("report", help="write the report of a finished run")
    q.add_argument("name", help="tutorial name")
    q.add_argument("--run-dir", help="run folder (default runs/NAME)")
    q.add_argument("--out", help="report folder (default reports/NAME)")
    q.add_argument("--compare", action="append", metavar="[LABEL=]RUN_DIR",
                   help="overlay another run (repeatable), e.g. stock=runs/fluidisedBedKineticTheory")
    q.add_argument("--t-start", type=float, help="start of the time averages, s (default: half the run)")
    q.add_argument("--pool", action="append", metavar="RUN_DIR:T_START",
                   help="pool the time-averaged dp/weight with an independent run of the same "
                        "bed, averaged from T_START s (repeatable); e.g. a run started with "
                        "`run --start-from`, its first seconds (still close to the source) discarded")
    q.set_defaults(func=_cmd_report)
    q = sub.add_parser("compare", help="run a bed with the new model and with stock kinetic "
                                       "theory side by side, then report both",
                       description="Run two bed tutorials concurrently (one core each by "
                                   "default) and write the comparison report.")
    q.add_argument("name", nargs="?", default="fluidisedBed", help="new-model bed (default fluidisedBed)")
    q.add_argument("--reference", default="fluidisedBedKineticTheory",
                   help="stock bed (default fluidisedBedKineticTheory)")
    q.add_argument("--end-time", type=float, help="simulated end time of both, s")
    q.add_argument("--np", type=int, default=1, help="MPI ranks per run (default 1)")
    q.add_argument("--runs", default=str(ROOT / "runs"), help="folder for the run folders (default runs/)")
    q.add_argument("--out", help="report folder (default reports/NAME)")
    q.add_argument("--t-start", type=float, help="start of the time averages, s (default: half the run)")
    q.add_argument("--quiet", action="store_true", help="no progress bars")
    q.set_defaults(func=_cmd_compare)


if __name__ == "__main__":  # pragma: no cover
    from .cli import main

    sys.exit(main(["case", *sys.argv[1:]]))
