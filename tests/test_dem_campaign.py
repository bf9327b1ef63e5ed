"""Campaign files, validation messages, the CLI, and the recording of failed runs."""
from __future__ import annotations

import json
import os
import stat
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from mkt.dem.campaign import campaign_status, load_campaign, run_campaign
from mkt.dem.params import RunSettings, StatePoint, is_prime
from mkt.dem.store import load_results

GOOD = """
name = "t"
output = "{out}"
workdir = "{work}"
seed = 10007
[grid]
phi = [0.2, 0.3]
e = [0.9]
mu = [0.0, 0.5]
[run]
n_particles = 200
kn_star = 1e5
max_gammadot_hat = 1e-2
chunk_strain = 1.0
max_strain = 2.0
min_strain = 2.0
min_steady_strain = 0.5
min_transient_strain = 0.2
"""


def write(tmp: Path, text: str, name: str = "c.toml") -> Path:
    p = tmp / name
    p.write_text(textwrap.dedent(text).format(out=tmp / "out", work=tmp / "work"))
    return p


def test_good_campaign_parses(tmp_path: Path) -> None:
    c = load_campaign(write(tmp_path, GOOD))
    assert c.name == "t" and len(c.points) == 4
    assert {(p.phi, p.mu) for p in c.points} == {(0.2, 0.0), (0.3, 0.0), (0.2, 0.5), (0.3, 0.5)}
    assert c.settings.n_particles == 200 and c.output == tmp_path / "out"
    seeds = [c.seed_for(p) for p in c.points]
    assert all(s > 10000 and is_prime(s) for s in seeds)
    assert len(set(seeds)) == 4
    # a point's seed does not depend on the rest of the grid
    c2 = load_campaign(write(tmp_path, GOOD.replace("phi = [0.2, 0.3]", "phi = [0.3]"), "d.toml"))
    sp = StatePoint(0.3, 0.9, 0.5)
    assert c2.seed_for(sp) == c.seed_for(sp)
    assert [r.status for r in campaign_status(c)] == ["pending"] * 4


def test_shipped_campaigns_are_valid() -> None:
    from mkt.dem.campaign import CAMPAIGN_DIR
    files = sorted(CAMPAIGN_DIR.glob("*.toml"))
    assert files
    import tomllib
    for f in files:
        if "kind" in tomllib.loads(f.read_text()):  # wall-bounded flows: mkt dem flow
            from mkt.dem.flowcampaign import load_flow_campaign
            assert load_flow_campaign(f).cases
            continue
        c = load_campaign(f)
        assert c.settings.gammadot_hat <= 1e-3 and c.workers == 1


@pytest.mark.parametrize("old,new,words", [
    ("phi = [0.2, 0.3]", "phi = [0.2, 0.75]", ["phi", "0.75", "0 < phi < 0.7"]),
    ("phi = [0.2, 0.3]", "phi = [0.0]", ["phi", "0.0", "0 < phi < 0.7"]),
    ("e = [0.9]", "e = [1.2]", ["e = 1.2", "0 < e <= 1"]),
    ("e = [0.9]", "e = [0]", ["e = 0", "0 < e <= 1"]),
    ("mu = [0.0, 0.5]", "mu = [-0.1]", ["mu = -0.1", "mu >= 0"]),
    ("seed = 10007", "seed = 10008", ["seed", "10008", "primes > 10000"]),
    ("seed = 10007", "seed = 7919", ["seed", "7919", "primes > 10000"]),
    ("n_particles = 200", "n_particles = 1", ["n_particles", "1"]),
    ("kn_star = 1e5", "kn_star = 1e3", ["kn_star", "inertial regime"]),
    ("kn_star = 1e5", "kn_stiff = 1e5", ["unknown run setting", "kn_stiff"]),
    ('name = "t"', 'name = "t"\ncolour = "red"', ["unknown key", "colour"]),
    ("e = [0.9]", 'e = "high"', ["grid e", "high"]),
    ("[grid]", "[grid]\nT = [1]", ["grid keys", "T"]),
    ("mu = [0.0, 0.5]", "mu = [0.0, 0.5", ["malformed TOML"]),
])
def test_bad_campaigns_give_clear_messages(tmp_path: Path, old: str, new: str,
                                           words: list[str]) -> None:
    assert old in GOOD
    with pytest.raises(ValueError) as exc:
        load_campaign(write(tmp_path, GOOD.replace(old, new)))
    for w in words:
        assert w in str(exc.value)


def test_missing_campaign_file() -> None:
    with pytest.raises(ValueError, match="campaign file 'no_such_campaign' not found"):
        load_campaign("no_such_campaign")


def test_run_settings_validation() -> None:
    with pytest.raises(ValueError, match="target_quantities"):
        RunSettings(target_quantities=("p", "viscosity"))
    with pytest.raises(ValueError, match="dt_fraction"):
        RunSettings(dt_fraction=0.5)
    with pytest.raises(ValueError, match="min_strain"):
        RunSettings(min_strain=200.0, max_strain=100.0)


@pytest.mark.parametrize("module", ["mkt.dem", "mkt.cli"])
def test_cli_bad_input_exits_nonzero(tmp_path: Path, module: str) -> None:
    bad = write(tmp_path, GOOD.replace("phi = [0.2, 0.3]", "phi = [0.9]"))
    args = [sys.executable, "-m", module] + ([] if module == "mkt.dem" else ["dem"])
    for sub in ("run", "status", "check") if module == "mkt.dem" else ("run",):
        r = subprocess.run(args + [sub, str(bad)], capture_output=True, text=True, timeout=60)
        assert r.returncode == 2, (sub, r.stdout, r.stderr)
        assert "phi = 0.9" in r.stderr and "0 < phi < 0.7" in r.stderr
        assert "Traceback" not in r.stderr
    r = subprocess.run(args + ["run", str(tmp_path / "nothere.toml")], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 2 and "not found" in r.stderr


def test_cli_status_and_check(tmp_path: Path) -> None:
    f = write(tmp_path, GOOD)
    r = subprocess.run([sys.executable, "-m", "mkt.dem", "status", str(f)], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 0 and "4 points: 0 done, 0 failed, 4 pending" in r.stdout
    r = subprocess.run([sys.executable, "-m", "mkt.dem", "check", str(f)], capture_output=True,
                       text=True, timeout=60)
    assert r.returncode == 0 and r.stdout.count("seed") == 4


# ------------------------------------------------------------------ failed runs
FAKE_ENGINE = r'''#!{python}
"""Stand-in engine: {mode}."""
import re, sys
args = sys.argv[1:]
if "--mkt-version" in args:
    print("fake engine 0"); sys.exit(0)
script = open(args[args.index("-in") + 1]).read()
if "{mode}" == "error":
    print("LIGGGHTS (fake)"); print("ERROR: Lost atoms: original 200 current 199 (fake)")
    sys.exit(1)
samples = re.search(r"file (samples_\S+)", script).group(1)
restart = re.search(r"^write_restart\s+(\S+)", script, re.M).group(1)
nsteps = sum(int(n) for n in re.findall(r"^run\s+(\d+)", script, re.M))
per = int(re.search(r"fix samp all ave/time \d+ \d+ (\d+)", script).group(1))
with open(samples, "w") as fh:
    fh.write("# fake\n# TimeStep ...\n")
    for k in range(nsteps // per):
        fh.write(" ".join([str((k + 1) * per)] + ["nan"] * 11) + "\n")
open(restart, "w").write("fake")
print("Loop time of 1 on 1 procs")
'''


def fake_engine(tmp: Path, mode: str) -> Path:
    p = tmp / f"fake-{mode}"
    p.write_text(FAKE_ENGINE.format(python=sys.executable, mode=mode))
    p.chmod(p.stat().st_mode | stat.S_IEXEC)
    return p


@pytest.mark.parametrize("mode,words", [("error", ["engine", "Lost atoms"]),
                                        ("nan", ["non-finite", "diverged"])])
def test_failed_run_is_recorded_and_kept_out_of_fits(tmp_path: Path, monkeypatch, mode: str,
                                                     words: list[str]) -> None:
    monkeypatch.setenv("MKT_LIGGGHTS", str(fake_engine(tmp_path, mode)))
    c = load_campaign(write(tmp_path, GOOD.replace("mu = [0.0, 0.5]", "mu = [0.0]")
                            .replace("phi = [0.2, 0.3]", "phi = [0.2]")))
    rep = run_campaign(c, progress=False)
    assert rep.failed == 1 and rep.done == 0
    d = json.loads(c.result_path(c.points[0]).read_text())
    assert d["status"] == "failed"
    assert all(w in d["error"] + d["log_tail"] for w in words)
    if mode == "error":
        assert "Lost atoms" in d["log_tail"]
    assert load_results(c.output) == []                      # never enters a fit
    assert len(load_results(c.output, include_failed=True)) == 1
    assert [r.status for r in campaign_status(c)] == ["failed"]
    # not run again unless asked
    before = c.result_path(c.points[0]).read_text()
    assert run_campaign(c, progress=False).skipped == 1
    assert c.result_path(c.points[0]).read_text() == before
    rep = run_campaign(c, progress=False, retry_failed=True)
    assert rep.failed == 1 and rep.skipped == 0
    # CLI: exit status 1 when a point failed
    r = subprocess.run([sys.executable, "-m", "mkt.dem", "run", str(c.path), "--retry-failed",
                        "--no-progress"], capture_output=True, text=True, timeout=120,
                       env={**os.environ, "MKT_LIGGGHTS": str(fake_engine(tmp_path, mode))})
    assert r.returncode == 1 and "FAILED" in r.stdout
