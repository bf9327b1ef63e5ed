"""Locating and running the ``mkt-liggghts`` engine (LIGGGHTS 3.8.0 + triclinic cure).

Engine runs are child processes in their own process group, which is recorded in
a pid file so that a resumed campaign can stop an orphaned run left behind by a
killed runner; on Linux the direct child also gets SIGKILL when the runner dies
(prctl PR_SET_PDEATHSIG).
"""
from __future__ import annotations

import ctypes
import functools
import os
import shutil
import signal
import subprocess
import threading
import time
from dataclasses import dataclass
from pathlib import Path

from .inputs import REPO_ROOT

ENGINE_NAME = "mkt-liggghts"


class EngineNotFound(RuntimeError):
    pass


def find_engine() -> Path:
    """The engine executable: $MKT_LIGGGHTS, then platform/bin, then build dirs, then PATH."""
    env = os.environ.get("MKT_LIGGGHTS")
    candidates = [Path(env)] if env else []
    candidates += [REPO_ROOT / "platform" / "bin" / ENGINE_NAME,
                   REPO_ROOT / "build" / "dem_calibration" / "engine" / ENGINE_NAME]
    which = shutil.which(ENGINE_NAME)
    if which:
        candidates.append(Path(which))
    for c in candidates:
        if c.is_file() and os.access(c, os.X_OK):
            return c.resolve()
    raise EngineNotFound(
        f"{ENGINE_NAME} not found (looked at {[str(c) for c in candidates]}); build it with "
        f"`bash scripts/setup.sh` or set MKT_LIGGGHTS to its path")


@functools.lru_cache(maxsize=None)
def engine_version(engine: str) -> str:
    """Version line of the driver and LIGGGHTS, e.g. 'mkt-liggghts 1.0 (LIGGGHTS ...)'."""
    out = subprocess.run([engine, "--mkt-version"], capture_output=True, text=True,
                         timeout=60, env=mpi_env())
    return out.stdout.strip().splitlines()[-1] if out.stdout.strip() else "unknown"


def mpi_env(base: dict[str, str] | None = None) -> dict[str, str]:
    """Environment for (mpirun) engine runs: allows OpenMPI to run as root."""
    env = dict(os.environ if base is None else base)
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    # never let OpenMPI bind ranks to cores: other work shares this machine
    env.setdefault("OMPI_MCA_hwloc_base_binding_policy", "none")
    # a rank waiting for its neighbour yields the core instead of spinning: on a shared
    # (oversubscribed) machine spinning made 2 ranks 2-4x slower than 1 (measured here)
    env.setdefault("OMPI_MCA_mpi_yield_when_idle", "1")
    return env


try:  # resolved in the parent: the child only makes the call
    _PRCTL = ctypes.CDLL(None, use_errno=True).prctl
except (OSError, AttributeError):  # not Linux
    _PRCTL = None


def _child_setup() -> None:  # runs in the child between fork and exec
    if _PRCTL is not None:
        _PRCTL(1, int(signal.SIGKILL))  # PR_SET_PDEATHSIG: die with the runner thread


@dataclass
class EngineRun:
    returncode: int
    wall_time: float
    interrupted: bool
    output: Path


def _is_engine_process(pid: int) -> bool:
    try:
        cmd = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
    except OSError:
        return False
    return ENGINE_NAME.encode() in cmd or b"mpirun" in cmd


def kill_stale(pidfile: Path) -> bool:
    """Stop an engine process group recorded in pidfile if it still runs. True if killed.

    The pid file names the host ("pid host"): a work directory on a shared file system
    may hold the pid file of an engine of another host (a lost Dask worker), whose pid
    means nothing here; it is only removed.
    """
    try:
        fields = pidfile.read_text().split()
        pgid = int(fields[0])
    except (OSError, ValueError, IndexError):
        return False
    if len(fields) > 1 and fields[1] != os.uname().nodename:
        pidfile.unlink(missing_ok=True)
        return False
    killed = False
    if _is_engine_process(pgid):
        try:
            os.killpg(pgid, signal.SIGKILL)
            killed = True
        except ProcessLookupError:
            pass
        for _ in range(100):
            if not _is_engine_process(pgid):
                break
            time.sleep(0.05)
    pidfile.unlink(missing_ok=True)
    return killed


def run_engine(script: Path, workdir: Path, *, ranks: int = 1, engine: Path | None = None,
               output: Path | None = None, stop: threading.Event | None = None,
               poll: float = 0.5) -> EngineRun:
    """Run one input script in workdir; stdout+stderr go to ``output``.

    If ``stop`` is set while the run is going, the process group gets SIGTERM (then
    SIGKILL after 10 s) and the result has interrupted=True.
    """
    engine = engine or find_engine()
    output = output or workdir / (script.stem + ".out")
    cmd = [str(engine), "-in", script.name, "-log", "none"]
    if ranks > 1:
        mpirun = shutil.which("mpirun")
        if mpirun is None:
            raise EngineNotFound("mpirun not found (install openmpi-bin) but ranks > 1")
        extra = ["--oversubscribe"] if ranks > (os.cpu_count() or 1) else []
        cmd = [mpirun, "-np", str(ranks), *extra, *cmd]
    pidfile = workdir / "engine.pid"
    t0 = time.monotonic()
    interrupted = False
    with open(output, "w") as out:
        proc = subprocess.Popen(cmd, cwd=workdir, stdout=out, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, env=mpi_env(),
                                start_new_session=True, preexec_fn=_child_setup)
        pidfile.write_text(f"{proc.pid} {os.uname().nodename}\n")
        try:
            while True:
                try:
                    proc.wait(timeout=poll)
                    break
                except subprocess.TimeoutExpired:
                    if stop is not None and stop.is_set():
                        interrupted = True
                        _terminate(proc)
                        break
        except BaseException:
            _terminate(proc)
            raise
        finally:
            pidfile.unlink(missing_ok=True)
    return EngineRun(proc.returncode if proc.returncode is not None else -9,
                     time.monotonic() - t0, interrupted, output)


def _terminate(proc: subprocess.Popen) -> None:
    for sig, wait in ((signal.SIGTERM, 10.0), (signal.SIGKILL, 10.0)):
        try:
            os.killpg(proc.pid, sig)
        except ProcessLookupError:
            return
        try:
            proc.wait(timeout=wait)
            return
        except subprocess.TimeoutExpired:
            continue


def tail(path: Path, lines: int = 40) -> str:
    """Last ``lines`` lines of a text file ('' if missing)."""
    try:
        with open(path, "rb") as fh:
            fh.seek(0, os.SEEK_END)
            size = fh.tell()
            fh.seek(max(0, size - 64 * 1024))
            data = fh.read().decode(errors="replace")
    except OSError:
        return ""
    return "\n".join(data.splitlines()[-lines:])


def ensure_engine(build_dir: Path | None = None) -> Path:
    """The engine (find_engine), building it with CMake into build_dir if it is missing.

    Raises EngineNotFound if it can neither be found nor built (e.g. no libliggghts-dev).
    """
    try:
        return find_engine()
    except EngineNotFound:
        pass
    import tempfile
    src = REPO_ROOT / "dem_calibration" / "engine"
    bdir = Path(build_dir) if build_dir else Path(tempfile.mkdtemp(prefix="mkt-liggghts-build-"))
    for cmd in (["cmake", "-S", str(src), "-B", str(bdir), "-DCMAKE_BUILD_TYPE=Release"],
                ["cmake", "--build", str(bdir)]):
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise EngineNotFound(f"building {ENGINE_NAME} failed ({' '.join(cmd)}):\n"
                                 f"{r.stdout[-2000:]}\n{r.stderr[-2000:]}")
    exe = bdir / ENGINE_NAME
    if not exe.is_file():
        raise EngineNotFound(f"building {ENGINE_NAME} produced no executable in {bdir} "
                             f"(is libliggghts-dev installed?)")
    return exe.resolve()
