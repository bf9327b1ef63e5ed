"""The `mkt` command line: subcommands, output files, messages and exit codes."""
from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from mkt import model
from mkt.cli import main


def run(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mkt.cli", *args], capture_output=True, text=True)


def test_help_lists_subcommands():
    r = run("--help")
    assert r.returncode == 0
    for cmd in ("steady-shear", "plot", "tables", "params"):
        assert cmd in r.stdout


def test_steady_shear_csv_matches_the_library(tmp_path):
    out = tmp_path / "ss.csv"
    assert main(["steady-shear", "--e", "0.9", "--mu", "0.5", "--phi-min", "0.1",
                 "--phi-max", "0.55", "--n", "7", "--csv", str(out)]) == 0
    data = np.genfromtxt(out, delimiter=",", names=True, skip_header=1)
    s = model.steady_shear(data["phi"], 0.9, 0.5)
    np.testing.assert_array_equal(data["T_star"], s.T_star)
    np.testing.assert_array_equal(data["p_star"], s.p_star)
    np.testing.assert_array_equal(data["eta"], s.eta)


@pytest.mark.parametrize("args,needle", [
    (["steady-shear", "--e", "1.5"], "e = 1.5 is outside the valid range (0, 1]"),
    (["steady-shear", "--e", "0.9", "--mu", "2"], "mu = 2.0 is outside the table"),
    (["steady-shear", "--e", "0.9", "--mu", "0.5", "--phi-max", "0.6"], "phi = 0.6"),
    (["steady-shear", "--e", "0.9", "--n", "0"], "--n = 0 must be >= 1"),
    (["tables", "--params", "/nonexistent.json"], "does not exist"),
])
def test_bad_input_exits_nonzero_with_message(args, needle):
    r = run(*args)
    assert r.returncode == 2
    assert needle in r.stderr
    assert "Traceback" not in r.stderr


def test_tables_and_params_files(tmp_path):
    pf = tmp_path / "p.json"
    assert main(["params", "--write", str(pf)]) == 0
    text = pf.read_text().replace('"alpha1": 0.06', '"alpha1": 0.07')
    pf.write_text(text)
    out = tmp_path / "coeffs"
    assert main(["tables", "--params", str(pf), "--out", str(out)]) == 0
    body = out.read_text()
    assert "alpha1           0.07;" in body and "alpha2           0.58;" in body


def test_plot_rheology_writes_pngs(tmp_path):
    assert main(["plot", "rheology", "--out", str(tmp_path), "--mu", "0.1", "--e", "0.9"]) == 0
    pngs = sorted(p.name for p in tmp_path.glob("*.png"))
    assert pngs == ["radial_g0.png", "rheology_mu0.1.png"]
    for p in tmp_path.glob("*.png"):
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and p.stat().st_size > 10_000


# ------------------------------------------- the one error path: mkt.cli.main
def _raise(exc: BaseException):
    def f(*args, **kwargs):
        raise exc
    return f


@pytest.mark.parametrize("exc,status,word", [
    (ValueError("x = 3 is outside the valid range [0, 1]"), 2, "error"),
    (RuntimeError("solver stopped"), 1, "failed"),
    (OSError("disk full"), 1, "failed"),
    (KeyboardInterrupt(), 130, "interrupted"),
])
def test_every_subcommand_error_has_one_exit_status(monkeypatch, capsys, exc, status, word):
    """The `dem` commands had their own main() without the RuntimeError/OSError branch
    (a traceback); now mkt.cli.main handles every subcommand's exceptions."""
    from mkt.dem import engine

    monkeypatch.setattr(engine, "find_engine", _raise(exc))
    assert main(["dem", "engine"]) == status
    err = capsys.readouterr().err
    assert err.startswith(f"mkt dem: {word}") and str(exc) in err and "Traceback" not in err


def test_missing_engine_is_4_and_a_locked_campaign_3(monkeypatch, capsys):
    from mkt.dem import campaign, engine

    monkeypatch.setattr(engine, "find_engine", _raise(engine.EngineNotFound("mkt-liggghts not found")))
    assert main(["dem", "engine"]) == 4
    assert "mkt dem: error: mkt-liggghts not found" in capsys.readouterr().err
    monkeypatch.setattr(campaign, "run_campaign",
                        _raise(campaign.CampaignLocked("campaign is already being run")))
    assert main(["dem", "run", "mu0_e0.9", "--no-progress"]) == 3
    assert "mkt dem: error: campaign is already being run" in capsys.readouterr().err


def test_python_m_mkt_dem_is_mkt_dem():
    """`python -m mkt.dem` goes through the same main(): same status, same message."""
    a = subprocess.run([sys.executable, "-m", "mkt.dem", "check", "/nonexistent.toml"],
                       capture_output=True, text=True)
    b = run("dem", "check", "/nonexistent.toml")
    assert a.returncode == b.returncode == 2
    assert a.stderr == b.stderr and "/nonexistent.toml" in a.stderr


def test_errors_table():
    from mkt.errors import Failed, Interrupted, Locked, MktError, ToolMissing, exit_status

    assert [exit_status(e) for e in (Failed("a"), Locked("b"), ToolMissing("c"), Interrupted("d"),
                                     MktError("e", code=7), ValueError(), KeyboardInterrupt(),
                                     RuntimeError(), OSError())] == [1, 3, 4, 130, 7, 2, 130, 1, 1]
