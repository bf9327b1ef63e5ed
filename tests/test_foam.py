"""mkt.foam: the one OpenFOAM environment, the library location, the series reader.

No OpenFOAM needed (synthetic files)."""
from __future__ import annotations

import numpy as np
import pytest

from mkt import foam


def test_environment_rules(monkeypatch, tmp_path):
    # FOAM_SIGFPE: always on, whatever the caller's environment says
    monkeypatch.setenv("FOAM_SIGFPE", "false")
    monkeypatch.delenv("MKT_PLATFORM", raising=False)
    env = foam.openfoam_env()
    assert env["FOAM_SIGFPE"] == "true"
    assert env["MKT_PLATFORM"] == str(foam.ROOT / "platform")
    assert env["LD_LIBRARY_PATH"].split(":")[0] == str(foam.ROOT / "platform" / "lib")
    assert env["WM_PROJECT_DIR"] and env["OMPI_MCA_mpi_yield_when_idle"] == "1"
    assert foam.openfoam_env({"NP": "2"})["NP"] == "2"
    # MKT_PLATFORM is the one variable: an installation elsewhere is used...
    (tmp_path / "inst" / "lib").mkdir(parents=True)
    monkeypatch.setenv("MKT_PLATFORM", str(tmp_path / "inst"))
    env = foam.openfoam_env()
    assert env["LD_LIBRARY_PATH"].split(":")[0] == str(tmp_path / "inst" / "lib")
    # ...and one that points nowhere is an error naming the variable and its value
    monkeypatch.setenv("MKT_PLATFORM", str(tmp_path / "nowhere"))
    with pytest.raises(foam.SetupError, match=r"MKT_PLATFORM = '.*nowhere' has no lib/"):
        foam.openfoam_env()


def test_no_second_library_variable():
    """MKT_LIB_DIR was the second name of the library location; none is left."""
    hits = []
    for sub in ("python", "tests", "scripts", "tutorials", "docs"):
        for p in (foam.ROOT / sub).rglob("*"):
            if p.is_file() and p.suffix not in (".pyc", ".so") and p.name != "test_foam.py":
                try:
                    if "MKT_LIB_DIR" in p.read_text(errors="ignore"):
                        hits.append(str(p.relative_to(foam.ROOT)))
                except OSError:
                    pass
    assert not hits, hits


def test_time_dirs_and_latest_time(tmp_path):
    for name in ("0", "0.5", "10", "2e-1", "constant", "0.orig"):
        (tmp_path / name).mkdir()
    (tmp_path / "processor0" / "12").mkdir(parents=True)
    (tmp_path / "0.5" / "alpha.particles").write_text("")
    assert [p.name for p in foam.time_dirs(tmp_path)] == ["0", "2e-1", "0.5", "10"]
    assert [p.name for p in foam.time_dirs(tmp_path, "alpha.particles")] == ["0.5"]
    assert foam.latest_time(tmp_path) == 12.0


def test_vector_series_and_the_restart_rule(tmp_path):
    """Vectors are read as three columns; the resumed segment wins after its start."""
    def write(start, times, u):
        d = tmp_path / "postProcessing" / "meanU" / start
        d.mkdir(parents=True)
        rows = "\n".join(f"{t:.2f}\t({u} {2 * u} 0)\t{3 * u}" for t in times)
        (d / "volFieldValue.dat").write_text("# Time\tU\tTheta\n" + rows + "\n")

    write("0", np.arange(1, 13) * 0.1, 1.0)        # interrupted: wrote to 1.2 s
    write("1", np.arange(11, 21) * 0.1, 5.0)       # resumed from 1.0 s
    t, v = foam.load_series(tmp_path, "meanU", all_columns=True)
    np.testing.assert_allclose(t, np.arange(1, 21) * 0.1)
    assert v.shape == (20, 4)
    late = t > 1.0 + 1e-9
    np.testing.assert_array_equal(v[~late], np.tile([1.0, 2.0, 0.0, 3.0], (10, 1)))
    np.testing.assert_array_equal(v[late], np.tile([5.0, 10.0, 0.0, 15.0], (10, 1)))
    t1, v1 = foam.load_series(tmp_path, "meanU")
    np.testing.assert_array_equal(v1, v[:, 0])
    with pytest.raises(ValueError, match="no postProcessing/missing"):
        foam.load_series(tmp_path, "missing")


def test_execution_from_a_log(tmp_path):
    log = tmp_path / "log.twoPhaseEulerFoam"
    log.write_text("Time = 0.1\n\nExecutionTime = 2 s  ClockTime = 3 s\n\n"
                   "Time = 0.2\n\nExecutionTime = 4 s  ClockTime = 7 s\n\nEnd\n")
    ex = foam.execution(log)
    assert ex == {"execution_time_s": 4.0, "clock_time_s": 7.0, "time_steps": 2,
                  "seconds_per_step": 2.0, "seconds_per_simulated_second": pytest.approx(40.0)}
    assert foam.execution(tmp_path / "none") == {}
