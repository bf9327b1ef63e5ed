"""OpenFOAM plumbing: the environment, time directories, fields, series, running.

One place for what every part of mkt that touches OpenFOAM needs (the tutorial
runner and reports ``mkt.cases``, the verification ``mkt.verify.runner``, the C++
tests' helpers ``tests/cpp_cases/foamcase.py``):

* **the environment** (:func:`openfoam_env`): Debian's OpenFOAM v1912 without its
  bashrc (``WM_PROJECT_DIR=/usr/share/openfoam``), Open MPI allowed as root and
  yielding when idle (2 shared cores), the mkt libraries on ``LD_LIBRARY_PATH``;
* **one library location**: ``MKT_PLATFORM``, the installation folder with ``bin/``
  (the closure-evaluation applications) and ``lib/`` (the plug-in libraries),
  default ``<repository>/platform`` (what ``scripts/setup.sh`` installs). A
  ``MKT_PLATFORM`` that names no folder is an error naming the variable;
* **one floating-point rule**: ``FOAM_SIGFPE=true`` in every environment handed to
  OpenFOAM, whatever the caller's environment says. It is the default of
  ``etc/controlDict`` (``trapFpe 1``) made explicit: a NaN or a division by zero
  inside a closure stops the program with a stack trace instead of spreading
  through the fields, so no result is ever computed from a NaN, and a user's
  ``FOAM_SIGFPE=false`` cannot silently switch the check off;
* time directories (:func:`time_dirs`, :func:`latest_time`), fields
  (:func:`read_field`, :func:`cell_centres`) and function-object series joined over
  restarts with one rule (:func:`load_series`);
* running a program with its log (:func:`run_tool`) and a script with a progress
  bar that follows the solver log (:func:`run_with_progress`), and the run time
  read back from the log (:func:`execution`).
"""

from __future__ import annotations

import io
import os
import re
import shutil
import signal
import subprocess
import time
from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

__all__ = ["ROOT", "PLATFORM_VARIABLE", "SetupError", "platform_dir", "lib_dir",
           "openfoam_env", "export_openfoam_env", "write_foam_dict", "ras_dictionary", "is_time", "time_dirs", "latest_time",
           "read_field", "cell_centres", "load_series", "run_tool", "run_with_progress",
           "execution"]

ROOT = Path(__file__).resolve().parents[2]
"""The repository root (python/mkt/foam.py → the folder holding python/)."""
PLATFORM_VARIABLE = "MKT_PLATFORM"
"""The one environment variable for the installation folder (bin/, lib/)."""

_FOAM_DEFAULTS = {
    "WM_PROJECT_DIR": "/usr/share/openfoam",    # Debian: no etc/bashrc to source
    "WM_PROJECT_VERSION": "v1912",
}
_MPI = {
    "OMPI_ALLOW_RUN_AS_ROOT": "1",
    "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
    "OMPI_MCA_btl_vader_single_copy_mechanism": "none",   # containers without CMA
    "OMPI_MCA_mpi_yield_when_idle": "1",                   # do not spin on 2 shared cores
}


class SetupError(ValueError):
    """A program, library or installation folder that is needed is missing (exit 2)."""


# =============================================================================
# environment
# =============================================================================

def platform_dir() -> Path:
    """The installation folder: ``$MKT_PLATFORM``, else <repository>/platform.

    Not checked here (a caller that needs a file in it says which is missing); see
    :func:`lib_dir` for the checked library folder."""
    value = os.environ.get(PLATFORM_VARIABLE)
    return Path(value) if value else ROOT / "platform"


def lib_dir(required: bool = True) -> Path:
    """``platform_dir()/lib``; SetupError naming MKT_PLATFORM when it is not a folder
    (``required=False``: returned unchecked)."""
    lib = platform_dir() / "lib"
    if required and not lib.is_dir():
        if os.environ.get(PLATFORM_VARIABLE):
            raise SetupError(f"{PLATFORM_VARIABLE} = {os.environ[PLATFORM_VARIABLE]!r} has no "
                             f"lib/ folder: point it at an installation made by "
                             f"scripts/setup.sh (or unset it for {ROOT / 'platform'})")
        raise SetupError(f"the mkt libraries are not installed ({lib} is missing): run "
                         f"bash scripts/setup.sh, or set {PLATFORM_VARIABLE}")
    return lib


def openfoam_env(extra: Mapping[str, str] | None = None, *, check_lib: bool = False) -> dict[str, str]:
    """The environment for an OpenFOAM program or a tutorial's Allrun (a copy of
    os.environ with the settings of the module docstring, then ``extra``).

    SetupError if ``MKT_PLATFORM`` is set and has no lib/ folder, or, with
    ``check_lib``, if the default installation is missing."""
    env = dict(os.environ)
    for key, value in _FOAM_DEFAULTS.items():
        env.setdefault(key, value)
    env.update(_MPI)
    env["FOAM_SIGFPE"] = "true"
    lib = lib_dir(required=check_lib or bool(os.environ.get(PLATFORM_VARIABLE)))
    env[PLATFORM_VARIABLE] = str(lib.parent)
    old = env.get("LD_LIBRARY_PATH")
    env["LD_LIBRARY_PATH"] = str(lib) + (":" + old if old else "")
    if extra:
        env.update(extra)
    return env


def export_openfoam_env() -> None:
    """Set WM_PROJECT_DIR/WM_PROJECT_VERSION in os.environ if unset, for the OpenFOAM
    utilities that foamlib runs itself (``postProcess -func writeCellCentres``)."""
    for key, value in _FOAM_DEFAULTS.items():
        os.environ.setdefault(key, value)


_DICT_HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  {note}
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {obj};
}}

"""


def write_foam_dict(path: Path, body: str, cls: str = "dictionary",
                    note: str = "written by mkt") -> None:
    """An OpenFOAM dictionary or field file: the FoamFile header (``class`` cls,
    ``object`` the file name, ``note`` in the banner comment), then ``body``; the
    parent folders are made."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(_DICT_HEADER.format(note=note, cls=cls, obj=path.name) + body + "\n")


def ras_dictionary(model: str, coeffs: str) -> str:
    """The body of a phase's ``turbulenceProperties`` selecting the RAS model ``model``
    (turbulence on, coefficients printed) with the lines ``coeffs`` (already indented
    by 8) in its ``<model>Coeffs`` sub-dictionary."""
    return (f"simulationType  RAS;\nRAS\n{{\n    RASModel        {model};\n"
            f"    turbulence      on;\n    printCoeffs     on;\n    {model}Coeffs\n    {{\n"
            f"{coeffs}\n    }}\n}}\n")


# =============================================================================
# time directories and fields
# =============================================================================

def is_time(name: str) -> bool:
    """A folder name that is a time (OpenFOAM writes times as numbers)."""
    try:
        float(name)
        return True
    except ValueError:
        return False


def time_dirs(case: str | os.PathLike[str], field: str | None = None) -> list[Path]:
    """The time directories of a case (not of its processor folders), in time order;
    with ``field``, only those that hold that field file."""
    case = Path(case)
    out = [p for p in case.iterdir() if p.is_dir() and is_time(p.name)
           and (field is None or (p / field).exists())]
    return sorted(out, key=lambda p: float(p.name))


def latest_time(case: str | os.PathLike[str]) -> float:
    """The latest written time of a case, its processor folders included; 0 if none."""
    case = Path(case)
    times = [float(p.name) for base in [case, *sorted(case.glob("processor*"))]
             if base.is_dir() for p in base.iterdir() if p.is_dir() and is_time(p.name)]
    return max(times, default=0.0)


def read_field(path: str | os.PathLike[str], n_cells: int | None = None) -> np.ndarray:
    """The internal field of a field file as float64 (foamlib: exact ascii and binary).

    A uniform field is expanded to ``n_cells`` values (shape (n,) or (n, 3)) when
    ``n_cells`` is given; otherwise it is returned as written (a scalar or a vector)."""
    from foamlib import FoamFieldFile

    v = np.asarray(FoamFieldFile(Path(path)).internal_field, dtype=np.float64)
    if n_cells is not None:
        if v.ndim == 0:
            return np.full(n_cells, float(v))
        if v.ndim == 1 and v.shape == (3,) and n_cells != 3:
            return np.tile(v, (n_cells, 1))
    return v


def cell_centres(case: str | os.PathLike[str], time_name: str | None = None) -> np.ndarray:
    """Cell centres (n, 3) of a case at a time (default its first time directory), by
    ``postProcess -func writeCellCentres`` through foamlib."""
    from foamlib import FoamCase

    export_openfoam_env()
    fc = FoamCase(Path(case))
    t = fc[time_name] if time_name is not None else fc[0]
    return np.asarray(t.cell_centers().internal_field, dtype=np.float64)


# =============================================================================
# function-object series
# =============================================================================

_PARENS = str.maketrans("()", "  ")


def _read_dat(path: Path) -> np.ndarray:
    """Rows of a function-object .dat file: every number of a line, vectors' brackets
    dropped; (0, 0) if it has no rows."""
    text = path.read_text(errors="replace").translate(_PARENS)
    rows = np.loadtxt(io.StringIO(text), comments="#", ndmin=2)
    return rows


def load_series(run: str | os.PathLike[str], function: str,
                all_columns: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Time series of a function object (postProcessing/<function>/<t>/*.dat), joined
    across restarts; returns (time, value) with times strictly increasing: the first
    value column (1-D), or every value column (2-D, vectors as three columns) with
    ``all_columns``.

    The restart rule: a run that was interrupted and resumed from its latest written
    time has a segment per start time; the interrupted process usually wrote past the
    time the next segment restarts from. Its rows after that restart time are
    dropped: the resumed run (started from the written fields) is the trajectory that
    continues."""
    run = Path(run)
    base = run / "postProcessing" / function
    if not base.is_dir():
        raise ValueError(f"run {str(run)!r} has no postProcessing/{function}")
    segments = []
    for start in sorted((p for p in base.iterdir() if is_time(p.name)), key=lambda p: float(p.name)):
        rows = [_read_dat(dat) for dat in sorted(start.glob("*.dat"))]
        rows = [r for r in rows if r.size]
        if rows:
            width = min(r.shape[1] for r in rows)
            segments.append((float(start.name), np.concatenate([r[:, :width] for r in rows])))
    if not segments:
        raise ValueError(f"run {str(run)!r}: postProcessing/{function} is empty")
    width = min(d.shape[1] for _s, d in segments)
    kept = []
    for i, (_start, data) in enumerate(segments):
        if i + 1 < len(segments):
            data = data[data[:, 0] <= segments[i + 1][0] * (1 + 1e-12)]
        kept.append(data[:, :width])
    data = np.concatenate(kept)
    t, idx = np.unique(data[:, 0], return_index=True)
    return t, (data[idx, 1:] if all_columns else data[idx, 1])


# =============================================================================
# running
# =============================================================================

def run_tool(args: Sequence[str | os.PathLike[str]], cwd: str | os.PathLike[str], log: str, *,
             env: Mapping[str, str] | None = None, timeout: float | None = None,
             check: bool = True) -> subprocess.CompletedProcess:
    """Run an OpenFOAM program in ``cwd`` with :func:`openfoam_env` (+ ``env``); its
    output (stdout and stderr) goes to ``cwd/log`` and ``.stdout`` of the result.
    SetupError if the program is not installed; RuntimeError with the end of the log
    if it fails and ``check``."""
    cwd = Path(cwd).resolve()
    exe = str(args[0])
    if os.sep not in exe and shutil.which(exe) is None:
        raise SetupError(f"{exe} not found on PATH (install the Debian openfoam package)")
    full = openfoam_env({"PWD": str(cwd), **(env or {})})
    proc = subprocess.run([str(a) for a in args], cwd=cwd, env=full, stdout=subprocess.PIPE,
                          stderr=subprocess.STDOUT, text=True, errors="replace", timeout=timeout)
    (cwd / log).write_text(proc.stdout)
    if check and proc.returncode != 0:
        tail = "\n".join(proc.stdout.splitlines()[-25:])
        raise RuntimeError(f"{Path(exe).name} failed (exit {proc.returncode}) in {cwd}; "
                           f"end of {log}:\n{tail}")
    return proc


_TIME_LINE = re.compile(r"^Time = ([0-9.eE+-]+)\s*$", re.M)


def run_with_progress(args: Sequence[str | os.PathLike[str]], cwd: str | os.PathLike[str],
                      log: Path, t_end: float, *, env: Mapping[str, str] | None = None,
                      desc: str = "", progress: bool = True, timeout: float | None = None,
                      bar_position: int = 0) -> str:
    """Run ``args`` (e.g. a case's Allrun) in ``cwd`` while a progress bar follows the
    ``Time = `` lines of the solver log ``log`` up to ``t_end``; returns the script's
    output. On an exception (timeout, Ctrl-C) the whole process group is stopped;
    RuntimeError with the end of the output if the script fails."""
    t0 = time.time()
    proc = subprocess.Popen([str(a) for a in args], cwd=cwd, env=dict(env or openfoam_env()),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            errors="replace", start_new_session=True)
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=t_end, desc=desc, unit="s sim", position=bar_position,
                   bar_format="{l_bar}{bar}| {n:.4g}/{total:.4g} s [{elapsed}<{remaining}]")
    pos, last = 0, 0.0
    try:
        while proc.poll() is None:
            time.sleep(0.5)
            if timeout is not None and time.time() - t0 > timeout:
                raise TimeoutError(f"{desc or args[0]} exceeded {timeout} s")
            if bar is not None and log.exists():
                with open(log, errors="replace") as fh:
                    fh.seek(pos)
                    chunk = fh.read()
                    pos = fh.tell()
                found = _TIME_LINE.findall(chunk)
                if found:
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
        raise RuntimeError(f"{desc or args[0]} failed in {cwd} (exit {proc.returncode}):\n{out[-3000:]}")
    return out


def execution(log: str | os.PathLike[str]) -> dict[str, float]:
    """Run time of a solver from its log: the last ``ExecutionTime`` (CPU) and
    ``ClockTime`` [s], the number of time steps, and the seconds per step and per
    simulated second; {} if the log has none."""
    log = Path(log)
    if not log.exists():
        return {}
    text = log.read_text(errors="replace")
    ex = re.findall(r"ExecutionTime = ([0-9.eE+-]+) s\s+ClockTime = ([0-9.eE+-]+) s", text)
    ts = _TIME_LINE.findall(text)
    if not ex or not ts:
        return {}
    cpu, clock = float(ex[-1][0]), float(ex[-1][1])
    sim = float(ts[-1]) - float(ts[0])
    return {"execution_time_s": cpu, "clock_time_s": clock, "time_steps": len(ts),
            "seconds_per_step": cpu / len(ts),
            "seconds_per_simulated_second": cpu / sim if sim > 0 else float("nan")}
