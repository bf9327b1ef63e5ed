"""``ranks`` (``mkt dem run --ranks N``): one state point on 2 MPI ranks.

Truths: the same point on one rank (independent run): the steady-state statistics
must agree within their standard errors.  Not bit for bit: with 2 ranks each contact
force is computed on the rank owning the atom, ghost atoms carry copies, and the
per-rank partial sums of the stress (compute reduce / pressure) are added in another
order, so round-off differs in the last bits from the first step on, and the chaotic
trajectory (Lyapunov time ~ a collision time) diverges within a strain unit — the
records differ, the averages agree.  Conservation: the particle count and the box
(edges L, tilt within +-L/2) after a sheared run through 8 box flips, read back from
the last restart file; the peculiar momentum stays zero (the box-flip repair holds in
parallel: the runner fails a point whose |<v'>|/sqrt(T) exceeds 1e-6).
"""
from __future__ import annotations

import math
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from mkt.dem import engine as eng
from mkt.dem.params import ContactParameters, RunSettings, StatePoint
from mkt.dem.samples import read_records

SP = StatePoint(0.4, 0.9, 0.5)
SEED = 10007
STRAIN = 8.0


def _settings(ranks: int) -> RunSettings:
    return RunSettings(n_particles=200, kn_star=1e5, max_gammadot_hat=1e-2, chunk_strain=2.0,
                       max_strain=STRAIN, min_strain=STRAIN, min_steady_strain=1.0,
                       min_transient_strain=2.0, target_rel_err=1e-9, ranks=ranks)


@pytest.fixture(scope="module")
def engine(tmp_path_factory) -> Path:
    return eng.ensure_engine(tmp_path_factory.mktemp("engine-build"))


@pytest.fixture(scope="module")
def runs(tmp_path_factory, engine: Path) -> dict[int, tuple[dict, Path]]:
    from mkt.dem.runner import run_point

    if shutil.which("mpirun") is None:
        pytest.skip("needs mpirun (openmpi-bin)")
    out = {}
    for ranks in (1, 2):
        wd = tmp_path_factory.mktemp(f"ranks{ranks}")
        res = run_point(SP, _settings(ranks), SEED, wd, engine=engine)
        assert res["status"] == "done", res.get("error", "") + res.get("log_tail", "")
        out[ranks] = (res, wd)
    return out


def _box(engine: Path, wd: Path, restart: str, ranks: int) -> list[float]:
    (wd / "box.in").write_text(
        "atom_modify map array\n"
        f"read_restart {restart}\n"
        + "".join(f"variable b{q} equal {q}\n" for q in ("atoms", "lx", "ly", "lz", "xy",
                                                          "xz", "yz"))
        + 'print "MKTBOX ${batoms} ${blx} ${bly} ${blz} ${bxy} ${bxz} ${byz}"\n')
    cmd = [str(engine), "-in", "box.in", "-log", "none"]
    if ranks > 1:
        cmd = ["mpirun", "-np", str(ranks), "--oversubscribe", *cmd]
    r = subprocess.run(cmd, cwd=wd, capture_output=True, text=True, timeout=60,
                       env=eng.mpi_env())
    m = re.findall(r"^MKTBOX (.*)$", r.stdout, flags=re.M)
    assert r.returncode == 0 and m, r.stdout[-2000:] + r.stderr[-2000:]
    return [float(x) for x in m[-1].split()]


@pytest.mark.liggghts
def test_two_ranks_really_ran_in_parallel(runs) -> None:
    res, wd = runs[2]
    assert res["metadata"]["ranks"] == 2
    outs = sorted(wd.glob("chunk_*.out"))
    assert len(outs) == 4 and all("on 2 procs" in f.read_text() for f in outs)
    assert "on 1 procs" in (runs[1][1] / "chunk_0000.out").read_text()
    # not bitwise: the records part (see the module docstring) ...
    a = read_records(runs[1][1] / "samples_0003.dat")
    b = read_records(wd / "samples_0003.dat")
    assert a.shape == b.shape and not np.array_equal(a, b)


@pytest.mark.liggghts
@pytest.mark.parametrize("q", ["T_star", "p_star", "tau_star", "eta"])
def test_two_ranks_give_the_same_statistics(runs, q: str) -> None:
    r1, r2 = runs[1][0]["results"][q], runs[2][0]["results"][q]
    z = (r2["mean"] - r1["mean"]) / math.hypot(r1["sem"], r2["sem"])
    assert abs(z) < 3.5, (q, r1, r2, z)
    assert r1["rel_sem"] < 0.1 and r2["rel_sem"] < 0.1   # the comparison is not vacuous


@pytest.mark.liggghts
@pytest.mark.parametrize("ranks", [1, 2])
def test_particles_and_box_unchanged_through_box_flips(runs, engine: Path, ranks: int) -> None:
    res, wd = runs[ranks]
    cp = ContactParameters.derive(SP, _settings(ranks))
    L = cp.box
    # several flips happened: the tilt grows by L per strain unit but stays within L/2
    xz = [float(ln.split()[4]) for f in sorted(wd.glob("chunk_*.out"))
          for ln in f.read_text().splitlines()
          if re.match(r"^\s*\d+\s+\d+\s+\S+\s+\S+\s+\S+\s*$", ln)]
    assert len(xz) > 20 and max(abs(x) for x in xz) <= 0.5 * L * (1 + 1e-9)
    assert res["metadata"]["chunks"] * 2.0 == STRAIN               # i.e. 8 flips
    atoms, lx, ly, lz, xy, xz_end, yz = _box(engine, wd, "restart_0003.bin", ranks)
    assert atoms == 200
    assert (lx, ly, lz) == pytest.approx((L, L, L), rel=1e-12)
    assert xy == 0 and yz == 0 and abs(xz_end) <= 0.5 * L
    assert res["diagnostics"]["max_drift"] < 1e-9                   # Lees-Edwards intact


@pytest.mark.parametrize("value", ["0", "-2", "257"])
def test_non_positive_rank_count_is_refused(tmp_path: Path, value: str) -> None:
    cfg = tmp_path / "c.toml"
    cfg.write_text(f'output = "{tmp_path}/out"\nworkdir = "{tmp_path}/work"\n'
                   "[grid]\nphi = 0.3\ne = 0.9\nmu = 0\n")
    r = subprocess.run([sys.executable, "-m", "mkt.dem", "run", str(cfg), "--ranks", value],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2, r.stdout + r.stderr
    assert "--ranks" in r.stderr and value in r.stderr and "1 <= ranks <= 256" in r.stderr
    assert not (tmp_path / "work").exists()                          # nothing started
