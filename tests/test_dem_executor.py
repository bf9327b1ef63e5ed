"""The Dask executor of ``mkt dem run``: same results as the local one, exactly once,
and a worker killed in the middle of a chunk costs only that chunk.

Truths: the local executor's run of the same campaign (same seeds: bit-identical
results expected, the engine is deterministic on one rank); the grid of the campaign
file; the files of the chunks completed before a worker was killed, which must come
through untouched (same inode, same modification time: not re-run, even though a
re-run would write the same bytes); the fixed number of chunks every point needs (the
uncertainty target is unreachable, so each point spends its whole budget).
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from mkt.dem import engine as eng

distributed = pytest.importorskip("distributed")

CAMPAIGN = """
name = "dask"
output = "{out}"
workdir = "{work}"
workers = 2
seed = 10007
[grid]
phi = [0.3, 0.4]
e = [0.9]
mu = [0.0]
[run]
n_particles = 200
kn_star = 1e5
max_gammadot_hat = 1e-2
chunk_strain = 1.0
max_strain = {budget}
min_strain = {budget}
min_steady_strain = 1.0
min_transient_strain = 0.5
target_rel_err = 1e-9
"""
KEYS = [f"phi{p:.3f}_e0.900_mu0.000" for p in (0.3, 0.4)]
CHUNKS = 4
COMPARED = ("results", "steady", "series", "diagnostics", "converged", "stop_reason")


@pytest.fixture(scope="module")
def engine(tmp_path_factory) -> Path:
    return eng.ensure_engine(tmp_path_factory.mktemp("engine-build"))


@pytest.fixture(scope="module")
def cluster(engine: Path):
    """Two single-threaded worker processes (with nannies, which restart a killed one)."""
    old = os.environ.get("MKT_LIGGGHTS")
    os.environ["MKT_LIGGGHTS"] = str(engine)  # inherited by the worker processes
    try:
        with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                      dashboard_address=None, host="127.0.0.1") as cl:
            yield cl
    finally:
        if old is None:
            os.environ.pop("MKT_LIGGGHTS", None)
        else:
            os.environ["MKT_LIGGGHTS"] = old


def _write(tmp: Path, name: str, budget: float = float(CHUNKS)) -> Path:
    cfg = tmp / f"{name}.toml"
    cfg.write_text(CAMPAIGN.format(out=tmp / name / "out", work=tmp / name / "work",
                                   budget=budget))
    return cfg


def _local_run(tmp: Path, engine: Path, budget: float) -> dict[str, dict]:
    """The campaign run with the local executor (two threads)."""
    from mkt.dem.campaign import load_campaign, run_campaign

    old = os.environ.get("MKT_LIGGGHTS")
    os.environ["MKT_LIGGGHTS"] = str(engine)
    try:
        c = load_campaign(_write(tmp, "local", budget))
        rep = run_campaign(c, progress=False)
    finally:
        if old is None:
            os.environ.pop("MKT_LIGGGHTS", None)
        else:
            os.environ["MKT_LIGGGHTS"] = old
    assert rep.done == 2 and rep.failed == 0
    return {k: json.loads((c.output / f"{k}.json").read_text()) for k in KEYS}


@pytest.fixture(scope="module")
def reference(tmp_path_factory, engine: Path) -> dict[str, dict]:
    return _local_run(tmp_path_factory.mktemp("local"), engine, float(CHUNKS))


# The interruption test needs points long enough that the stop (runner poll, scheduler
# cancel, worker poll, engine stop: ~1-2 s) lands before they finish whatever the speed
# of the machine: with 4 chunks of ~0.3 s a fast machine finished both (CI, 2026-12-15).
STOP_CHUNKS = 16


@pytest.fixture(scope="module")
def reference_long(tmp_path_factory, engine: Path) -> dict[str, dict]:
    return _local_run(tmp_path_factory.mktemp("local-long"), engine, float(STOP_CHUNKS))


def _chunks_done(work: Path, key: str) -> int:
    try:
        return json.loads((work / key / "progress.json").read_text())["chunks_done"]
    except (OSError, ValueError, KeyError):
        return 0


def _file_id(p: Path) -> tuple[int, int, str]:
    st = p.stat()
    return st.st_ino, st.st_mtime_ns, hashlib.sha256(p.read_bytes()).hexdigest()


def _engines_in(work: Path) -> list[int]:
    out = []
    for d in Path("/proc").iterdir():
        if d.name.isdigit():
            try:
                if str(Path(os.readlink(d / "cwd"))).startswith(str(work)):
                    out.append(int(d.name))
            except OSError:
                pass
    return out


def _check_final(out: Path, work: Path, reference: dict[str, dict],
                 chunks: int = CHUNKS) -> None:
    assert sorted(p.stem for p in out.glob("phi*.json")) == KEYS      # every point
    assert not list(out.glob(".*.tmp"))
    for k in KEYS:
        d = json.loads((out / f"{k}.json").read_text())
        assert d["status"] == "done" and d["metadata"]["chunks"] == chunks
        for field in COMPARED:                                          # bit-identical
            assert d[field] == reference[k][field], (k, field)
        assert d["metadata"]["seed"] == reference[k]["metadata"]["seed"]
        assert sorted(f.name for f in (work / k).glob("samples_*.dat")) == \
            [f"samples_{i:04d}.dat" for i in range(chunks)]
    rows = (out / "summary.csv").read_text().strip().splitlines()[1:]
    assert len(rows) == len(KEYS)                                      # exactly once


@pytest.mark.liggghts
def test_dask_gives_the_local_results_exactly_once(tmp_path: Path, cluster, reference,
                                                    engine: Path) -> None:
    """Through the command line, on the cluster's address."""
    cfg = _write(tmp_path, "dask")
    r = subprocess.run([sys.executable, "-m", "mkt.dem", "run", str(cfg), "--no-progress",
                        "--executor", "dask", "--scheduler", cluster.scheduler_address],
                       env={**os.environ, "MKT_LIGGGHTS": str(engine)}, capture_output=True,
                       text=True, timeout=180)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "2 finished, 0 failed" in r.stdout
    for k in KEYS:   # progress shown (read from the shared workdir), one result line each
        assert re.search(rf"{k}: strain \d\.\d/{CHUNKS} \(dask\)", r.stderr), r.stderr
        assert sum(f"{k}: done" in ln for ln in r.stderr.splitlines()) == 1
    _check_final(tmp_path / "dask" / "out", tmp_path / "dask" / "work", reference)


def _parent(pid: int) -> int:
    return int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])


@pytest.mark.liggghts
def test_killed_worker_resumes_from_its_last_chunk(tmp_path: Path, cluster, reference
                                                   ) -> None:
    from mkt.dem.campaign import load_campaign, run_campaign

    c = load_campaign(_write(tmp_path, "kill"))
    work = c.workdir
    client = distributed.Client(cluster, set_as_default=False)
    box: dict = {}

    def runner() -> None:
        try:
            box["report"] = run_campaign(c, progress=False, executor="dask", scheduler=client)
        except BaseException as exc:  # pragma: no cover - reported below
            box["error"] = exc

    th = threading.Thread(target=runner)
    th.start()
    try:
        # wait for a point with completed chunks whose next chunk's engine is running
        deadline = time.monotonic() + 120
        victim = None
        while time.monotonic() < deadline and th.is_alive():
            for k in KEYS:
                n = _chunks_done(work, k)
                pidfile = work / k / "engine.pid"
                if 2 <= n < CHUNKS - 1 and pidfile.exists():
                    try:
                        pid = int(pidfile.read_text().split()[0])
                        victim = (k, n, _parent(pid), pid)
                    except (OSError, ValueError, IndexError):
                        continue
                    break
            if victim:
                break
            time.sleep(0.01)
        assert victim, f"no point reached the kill point: {box}"
        key, n, worker_pid, engine_pid = victim
        assert worker_pid in client.run(os.getpid).values()   # a Dask worker process ...
        kept = {f.name: _file_id(f) for f in (work / key).glob("samples_*.dat")
                if int(f.stem.split("_")[1]) < n}
        assert len(kept) == n
        os.kill(worker_pid, signal.SIGKILL)                   # ... killed mid-chunk
        th.join(timeout=180)
        assert not th.is_alive(), "campaign did not finish after the worker was killed"
    finally:
        th.join(timeout=60)
        client.close()
    assert "error" not in box, box.get("error")
    rep = box["report"]
    assert rep.done == 2 and rep.failed == 0 and not rep.interrupted
    for _ in range(100):          # the killed worker's engine died with it
        if not Path(f"/proc/{engine_pid}").exists():
            break
        time.sleep(0.05)
    assert not Path(f"/proc/{engine_pid}").exists() or _engines_in(work) == []
    for name, ident in kept.items():                          # completed chunks not re-run
        assert _file_id(work / key / name) == ident, name
    _check_final(c.output, work, reference)


@pytest.mark.liggghts
@pytest.mark.slow
def test_interrupted_dask_run_stops_the_engines_and_resumes(tmp_path: Path, cluster,
                                                            reference_long) -> None:
    """Stopping the runner cancels the tasks: the workers stop their engines (chunks
    kept) and a second run finishes the points with the same results."""
    from mkt.dem.campaign import load_campaign, run_campaign

    c = load_campaign(_write(tmp_path, "stop", float(STOP_CHUNKS)))
    work = c.workdir
    stop = threading.Event()
    with distributed.Client(cluster, set_as_default=False) as client:
        def trip() -> None:
            deadline = time.monotonic() + 120
            while time.monotonic() < deadline:
                if any(1 <= _chunks_done(work, k) for k in KEYS):
                    break
                time.sleep(0.01)
            stop.set()

        threading.Thread(target=trip, daemon=True).start()
        rep = run_campaign(c, progress=False, executor="dask", scheduler=client, stop=stop)
        assert rep.interrupted
        t0 = time.monotonic()
        while _engines_in(work) and time.monotonic() - t0 < 20:
            time.sleep(0.05)
        assert not _engines_in(work), "cancelled tasks left engines running"
        assert time.monotonic() - t0 < 15
        partial = [k for k in KEYS if 1 <= _chunks_done(work, k) < STOP_CHUNKS]
        assert partial, ("nothing was half-way at the interruption",
                         {k: _chunks_done(work, k) for k in KEYS}, rep)
        rep = run_campaign(c, progress=False, executor="dask", scheduler=client)
    assert rep.done + rep.skipped == 2 and rep.failed == 0
    _check_final(c.output, work, reference_long, STOP_CHUNKS)


# ------------------------------------------------------------------ bad input
def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _run(args: list[str], tmp: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mkt.dem", "run", *args], capture_output=True,
                          text=True, timeout=60, cwd=tmp)


def test_unreachable_scheduler_is_a_clear_fast_error(tmp_path: Path) -> None:
    cfg = _write(tmp_path, "bad")
    address = f"tcp://127.0.0.1:{_free_port()}"
    t0 = time.monotonic()
    r = _run([str(cfg), "--executor", "dask", "--scheduler", address,
              "--connect-timeout", "1"], tmp_path)
    assert r.returncode == 1, r.stdout + r.stderr
    assert address in r.stderr and "Dask scheduler" in r.stderr
    assert "Traceback" not in r.stderr
    assert time.monotonic() - t0 < 20
    assert not list((tmp_path / "bad" / "out").glob("phi*.json"))   # nothing recorded


@pytest.mark.parametrize("args,words", [
    (["--executor", "dask"], ["--scheduler"]),
    (["--scheduler", "tcp://127.0.0.1:1"], ["--scheduler", "--executor dask"]),
    (["--executor", "dask", "--scheduler", "tcp://127.0.0.1:1", "--connect-timeout", "0"],
     ["--connect-timeout", "> 0"]),
])
def test_bad_executor_arguments(tmp_path: Path, args: list[str], words: list[str]) -> None:
    cfg = _write(tmp_path, "bad")
    r = _run([str(cfg), *args], tmp_path)
    assert r.returncode == 2, r.stdout + r.stderr
    assert all(w in r.stderr for w in words), r.stderr


class _FakeClient:
    def __init__(self, seen):
        self.seen = seen

    def run(self, fn, path):
        assert Path(path).is_file()            # the probe exists while the workers look
        return self.seen


def test_workdir_not_shared_is_refused(tmp_path: Path, capsys) -> None:
    """A worker that cannot see the runner's workdir: an error naming it (negative
    control of the check), before anything is submitted; no workers yet: a warning."""
    from mkt.dem.executor import DaskExecutor
    from mkt.errors import Failed

    ex = DaskExecutor(_FakeClient({"tcp://127.0.0.1:40001": True, "tcp://127.0.0.1:40002": False}))
    with pytest.raises(Failed, match=r"not visible on Dask worker\(s\) \['tcp://127.0.0.1:40002'\]"):
        ex.check_shared(tmp_path / "work")
    DaskExecutor(_FakeClient({"tcp://127.0.0.1:40001": True})).check_shared(tmp_path / "work")
    DaskExecutor(_FakeClient({})).check_shared(tmp_path / "work")
    assert "no workers yet" in capsys.readouterr().err
    assert not list((tmp_path / "work").iterdir())   # the probe is removed
