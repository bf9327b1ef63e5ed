"""Running the tutorials: copy ``tutorials/NAME`` to a run folder and run its Allrun.

``run_case`` copies the tutorial into a run folder (default ``runs/NAME``, git-ignored),
optionally shortens it or edits any dictionary entry of the copy, and runs the case's
own ``Allrun`` (serial, or ``NP`` MPI ranks with decomposePar/reconstructPar) while a
progress bar follows the solver log (:func:`mkt.foam.run_with_progress`). An
interrupted run continues with ``resume=True`` from its latest time (``RESUME=1`` for
the Allrun); ``start_from`` starts a second realisation from a written time of
another run. The tracked tutorial is never written to.
"""

from __future__ import annotations

import os
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .. import foam

ROOT = foam.ROOT
TUTORIALS = ROOT / "tutorials"

__all__ = ["CaseInfo", "CASES", "TUTORIALS", "case_info", "run_case"]


@dataclass(frozen=True)
class CaseInfo:
    name: str
    kind: str          # "bed", "multiphaseBed", "shear" or "chute"
    description: str


CASES: dict[str, CaseInfo] = {
    "fluidisedBed": CaseInfo("fluidisedBed", "bed",
                             "bubbling bed, twoPhaseEulerFoam, ChialvoSundaresan model"),
    "fluidisedBedKineticTheory": CaseInfo("fluidisedBedKineticTheory", "bed",
                                          "the same bed with stock kineticTheory"),
    "reactingFluidisedBed": CaseInfo("reactingFluidisedBed", "bed",
                                     "the bed with reactingTwoPhaseEulerFoam, new model"),
    "multiphaseFluidisedBed": CaseInfo("multiphaseFluidisedBed", "multiphaseBed",
                                       "the reacting bed's solids as two identical phases, "
                                       "reactingMultiphaseEulerFoam"),
    "binaryFluidisedBed": CaseInfo("binaryFluidisedBed", "multiphaseBed",
                                   "binary bed, 300 and 600 um, reactingMultiphaseEulerFoam"),
    "homogeneousShear": CaseInfo("homogeneousShear", "shear",
                                 "periodic simple-shear box of the verification"),
    "inclinedChute": CaseInfo("inclinedChute", "chute",
                              "dense frictional flow down a rough incline"),
}


def case_info(name: str) -> CaseInfo:
    """The tutorial ``name``; ValueError listing the valid names otherwise."""
    if name not in CASES or not (TUTORIALS / name).is_dir():
        valid = [n for n in CASES if (TUTORIALS / n).is_dir()]
        raise ValueError(f"case NAME = {name!r} is not a tutorial; valid names: {valid}")
    return CASES[name]


def _set_entry(path: Path, key: str | tuple[str, ...], value: Any) -> None:
    from foamlib import FoamFile

    FoamFile(path)[key] = value


def _get_entry(path: Path, key: str) -> Any:
    from foamlib import FoamFile

    return FoamFile(path)[key]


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
    case_info(name)
    if np_ < 1:
        raise ValueError(f"--np = {np_} must be >= 1")
    if end_time is not None and not end_time > 0:
        raise ValueError(f"--end-time = {end_time} must be > 0")
    env = foam.openfoam_env({"NP": str(np_)})      # a wrong MKT_PLATFORM stops here
    run = (Path(run_dir) if run_dir is not None else ROOT / "runs" / name).resolve()
    if run == (TUTORIALS / name).resolve():
        raise ValueError(f"--run-dir = {str(run)!r} is the tutorial itself; runs go to a copy")
    control = run / "system" / "controlDict"
    if start_from is not None:
        if resume:
            raise ValueError("--start-from and --resume exclude each other")
        _fork_run(Path(start_from[0]).resolve(), float(start_from[1]), run)
        resume = True
    if resume:
        if not control.exists():
            raise ValueError(f"--resume: run folder {str(run)!r} has no case to resume")
        for dropped in drop_incomplete_latest(run):
            print(f"--resume: dropped {dropped}, an interrupted write (fewer files than "
                  "the time before it)")
        if foam.latest_time(run) <= 0:
            resume = False
    if not resume:
        if run.exists():
            shutil.rmtree(run)
        shutil.copytree(TUTORIALS / name, run, ignore=shutil.ignore_patterns(
            "log.*", "processor*", "postProcessing", "[1-9]*", "0.[0-9]*", "figures"))
    if end_time is not None:
        _set_entry(control, "endTime", end_time)
    if write_interval is not None:
        _set_entry(control, "writeInterval", write_interval)
    for rel, entries in (edits or {}).items():
        for key, value in entries.items():
            _set_entry(run / rel, key, value)
    t_end = float(_get_entry(control, "endTime"))
    if resume:
        env["RESUME"] = "1"
    solver = str(_get_entry(control, "application"))
    foam.run_with_progress(["bash", str(run / "Allrun")], run, run / f"log.{solver}", t_end,
                           env=env, desc=f"{name} (np {np_})", progress=progress,
                           timeout=timeout, bar_position=bar_position)
    return run


def drop_incomplete_latest(run: Path) -> list[Path]:
    """Remove the latest time folder of ``run`` (and of each processor folder) if it holds
    fewer files than the written time before it: a run stopped while writing leaves a
    partial time folder, from which the solver cannot restart. Returns what was removed.
    The time 0 is never compared (it holds the initial fields only) nor removed."""
    dropped = []
    for base in [run, *sorted(run.glob("processor*"))]:
        if not base.is_dir():
            continue
        times = [p for p in foam.time_dirs(base) if float(p.name) > 0]
        if len(times) < 2:
            continue
        last, before = times[-1], times[-2]
        if len(list(last.rglob("*"))) < len(list(before.rglob("*"))):
            shutil.rmtree(last)
            dropped.append(last)
    return dropped


def _fork_run(source: Path, t: float, run: Path) -> None:
    """Copy run ``source`` at its written time t to a new run folder ``run``."""
    if not (source / "system" / "controlDict").exists():
        raise ValueError(f"--start-from: {str(source)!r} is not a run folder (no system/controlDict)")
    times = {float(p.name): p for p in foam.time_dirs(source)}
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
                or (foam.is_time(n) and float(n) != 0.0)]

    shutil.copytree(source, run, ignore=ignore)
    shutil.copytree(match[0], run / match[0].name)
    # the function-object history up to t (load_series drops a segment's rows after
    # the start of the next one, so the rows after t are superseded by the new run)
    history = source / "postProcessing"
    for fn in (history.iterdir() if history.is_dir() else []):
        for start in fn.iterdir():
            if foam.is_time(start.name) and float(start.name) <= t * (1 + 1e-12):
                shutil.copytree(start, run / "postProcessing" / fn.name / start.name)
