"""Wall-bounded DEM flows (mkt.dem.flows, mkt.dem.walls): geometry, a tiny Couette cell
and a tiny chute through the runner, checked against conservation laws and statics."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from mkt.dem.flowcampaign import load_flow_campaign
from mkt.dem.flows import FlowCase, FlowSettings, FlowSetup, reanalyse_flow, run_flow
from mkt.dem.flowstats import bin_dump, h_stop_brackets, profiles, read_wall_dump, wall_velocity_error
from mkt.dem.walls import fill, floor_layer, rough_wall, sphere_volume_below


# ---------------------------------------------------------------------------------------
# geometry (no engine)

def test_sphere_slab_volumes_add_up_to_the_sphere():
    rng = np.random.default_rng(3)
    zc = rng.uniform(0.0, 10.0, 50)
    edges = np.linspace(-1.0, 11.0, 25)
    below = sphere_volume_below(zc[:, None], 0.5, edges[None, :])
    per_bin = below[:, 1:] - below[:, :-1]
    assert np.allclose(per_bin.sum(axis=1), math.pi / 6.0, rtol=1e-12)
    # a centred slab of half-width r/2 holds 11/16 of the sphere (closed form)
    v = sphere_volume_below(0.0, 0.5, 0.25) - sphere_volume_below(0.0, 0.5, -0.25)
    assert v == pytest.approx(11.0 / 16.0 * math.pi / 6.0, rel=1e-12)


def _write_dump(path, snaps):
    with open(path, "w") as fh:
        for step, a in snaps:
            fh.write(f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n{len(a)}\n"
                     "ITEM: BOX BOUNDS pp pp ff\n0 1\n0 1\n0 1\n"
                     "ITEM: ATOMS id z vx vy vz c_sa[1] c_sa[2] c_sa[3] c_sa[5]\n")
            np.savetxt(fh, a, fmt="%.10g")


def test_binned_profiles_recover_a_known_shear_flow(tmp_path):
    """Synthetic snapshots: u_x = G z, Gaussian fluctuations of variance T0 per component,
    uniform positions, a contact stress of known mean: the profiles return G z, T0 (not
    T0 + (G dz)^2/36: the shear across a bin is not temperature), phi and P."""
    rng = np.random.default_rng(11)
    G, T0, n, nsnap = 2.0, 0.05, 4000, 40
    snaps = []
    for k in range(nsnap):
        z = rng.uniform(2.0, 8.0, n)
        v = rng.normal(0.0, math.sqrt(T0), (n, 3))
        v[:, 0] += G * z
        s = np.column_stack([np.full(n, -1.5), np.full(n, -1.5), np.full(n, -1.5),
                             np.full(n, 0.3)])
        snaps.append((100 * (k + 1), np.column_stack([np.arange(1, n + 1), z, v, s])))
    _write_dump(tmp_path / "d.txt", snaps)
    edges = np.linspace(0.0, 10.0, 11)
    steps, sums = bin_dump(tmp_path / "d.txt", edges, math.pi / 6.0, after_step=100)
    assert len(steps) == nsnap - 1  # the snapshot at step <= after_step is skipped
    fs = FlowSettings(lx=10.0, ly=10.0)

    class Su:  # the two attributes profiles() uses
        mass = math.pi / 6.0
        edges = np.linspace(0.0, 10.0, 11)
    pr = profiles(steps, sums, 0, fs, Su)
    inner = [i for i, zc in enumerate(pr["z"]) if 3.0 < zc < 7.0]
    for i in inner:
        zc = pr["z"][i]
        assert pr["ux"]["mean"][i] == pytest.approx(G * zc, abs=4 * pr["ux"]["sem"][i] + 1e-3)
        assert pr["T"]["mean"][i] == pytest.approx(T0, abs=4 * pr["T"]["sem"][i])
        assert pr["dux_dz"]["mean"][i] == pytest.approx(G, rel=0.05)
        # 400 centres per unit height in a 10 x 10 box: phi = 4 (pi/6)... per snapshot
        assert pr["phi"]["mean"][i] == pytest.approx(n / 6.0 / 100.0 * math.pi / 6.0, rel=0.03)
        # contact stress: -sum s / V = 1.5 per particle / V_bin; kinetic part rho phi T
        nb = n / 6.0
        assert pr["p_contact"]["mean"][i] == pytest.approx(1.5 * nb / 100.0, rel=0.05)
    # negative control: without the in-bin gradient the bias would have been detectable
    bias = (G * 1.0) ** 2 / 36.0
    assert bias > 10 * max(pr["T"]["sem"][i] for i in inner)


def test_walls_and_fill_do_not_overlap_and_the_floor_has_no_hole():
    rng = np.random.default_rng(5)
    lx = ly = 7.0
    bottom = rough_wall(lx, ly, 1.0, 1.0, +1, 0.45, rng)
    top = rough_wall(lx, ly, 1.0, 9.0, -1, 0.45, rng)
    flow = fill(150, lx, ly, 2.001, 7.999, 1.0, rng)
    x = np.vstack([bottom, top, flow])
    d = x[:, None, :] - x[None, :, :]
    d[..., 0] -= lx * np.round(d[..., 0] / lx)
    d[..., 1] -= ly * np.round(d[..., 1] / ly)
    r = np.sqrt((d ** 2).sum(-1)) + 2.0 * np.eye(len(x))
    assert r.min() >= 1.0 - 1e-9
    # floor: touching rows; a sphere of diameter d passes a hole only if the largest
    # empty circle in the plane has a radius >= d: sample the plane finely
    fl = floor_layer(lx, ly, 1.0, 0.0)
    g = np.stack(np.meshgrid(np.linspace(0, lx, 141), np.linspace(0, ly, 141)), -1).reshape(-1, 2)
    dd = g[:, None, :] - fl[None, :, :2]
    dd[..., 0] -= lx * np.round(dd[..., 0] / lx)
    dd[..., 1] -= ly * np.round(dd[..., 1] / ly)
    largest_gap = np.sqrt((dd ** 2).sum(-1)).min(axis=1).max()
    assert largest_gap < 1.0


def test_bad_input_is_refused_naming_the_parameter():
    with pytest.raises(ValueError, match="theta"):
        FlowCase("chute", e=0.9, mu=0.5, theta=75.0, h=10.0)
    with pytest.raises(ValueError, match="theta"):
        FlowCase("chute", e=0.9, mu=0.5, theta=0.0, h=10.0)
    with pytest.raises(ValueError, match="h = 0"):
        FlowCase("chute", e=0.9, mu=0.5, theta=20.0, h=0.0)
    with pytest.raises(ValueError, match="h = -3"):
        FlowCase("chute", e=0.9, mu=0.5, theta=20.0, h=-3.0)
    with pytest.raises(ValueError, match="H = 2"):
        FlowCase("couette", e=0.9, mu=0.5, H=2.0, phi=0.3)
    with pytest.raises(ValueError, match="phi"):
        FlowCase("couette", e=0.9, mu=0.5, H=20.0, phi=0.7)
    with pytest.raises(ValueError, match="e = 1.2"):
        FlowCase("couette", e=1.2, mu=0.5, H=20.0, phi=0.3)
    with pytest.raises(ValueError, match="kind"):
        FlowCase("hopper", e=0.9, mu=0.5)
    with pytest.raises(ValueError, match="unknown run setting"):
        FlowSettings.from_dict({"lx": 10.0, "gap": 3})
    with pytest.raises(ValueError, match="do not fit"):
        fill(10_000, 4.0, 4.0, 2.0, 5.0, 1.0, np.random.default_rng(1))


def test_the_committed_campaign_files_are_valid():
    root = Path(__file__).resolve().parents[1] / "dem_calibration" / "campaigns"
    files = sorted(root.glob("validation_c*.toml"))
    assert files
    for f in files:
        c = load_flow_campaign(f)
        assert c.cases and c.kind in ("couette", "chute")


# ---------------------------------------------------------------------------------------
# the engine

@pytest.fixture(scope="module")
def engine(tmp_path_factory) -> Path:
    """mkt-liggghts: the installed one, else built now (never skipped)."""
    from mkt.dem import engine as eng
    return eng.ensure_engine(tmp_path_factory.mktemp("engine-build"))


TINY = dict(lx=5.7, ly=5.7, snapshot_time=0.1, min_transient_time=0.5, mser_batch_time=0.1,
            thermo_time=0.5)


@pytest.mark.liggghts
def test_tiny_couette_walls_momentum_balance_and_resume(engine, tmp_path):
    case = FlowCase("couette", e=0.9, mu=0.5, H=6.0, phi=0.4)
    fs = FlowSettings(chunk_time=1.5, max_time=4.5, min_time=4.5, **TINY)
    su = FlowSetup.derive(case, fs)
    wd = tmp_path / "c"
    r = run_flow(case, fs, 10007, wd, engine=engine)
    assert r["status"] == "done", r.get("error")
    assert r["metadata"]["chunks"] == 3
    # the walls kept their prescribed velocity +-U (and no rotation) to round-off
    snaps = read_wall_dump(wd / "walls_2.txt")
    assert len(snaps) == 2 and len(snaps[0]) == r["metadata"]["N_atoms"] - su.n_flow
    assert wall_velocity_error(snaps, su.wall_speed) < 1e-12
    assert set(np.unique(snaps[0][:, 1])) == {2.0, 3.0}
    # negative control: the check sees a wrong wall speed
    assert wall_velocity_error(snaps, 1.01 * su.wall_speed) > 1e-3
    # every flowing particle stays between the walls (particle count conserved)
    with np.load(wd / "profile_0002.npz") as z:
        n_per_snapshot = z["sums"][:, :, 0].sum(axis=1)
        vol_per_snapshot = z["sums"][:, :, 1].sum(axis=1)
    assert np.all(n_per_snapshot == su.n_flow)
    assert np.allclose(vol_per_snapshot, su.n_flow * math.pi / 6.0, rtol=1e-9)
    g = r["global"]
    # momentum balance: the shear stress on both walls is the same (time average)
    imb = g["tau_imbalance"]
    assert abs(imb["mean"]) < 4.0 * imb["sem"] + 0.05 * g["tau_wall"]["mean"]
    assert g["tau_wall"]["mean"] > 0 and g["p_wall"]["mean"] > 0
    # the mean velocity profile is odd about the centre: -U side below, +U side above
    ux = [u for u in r["profiles"]["ux"]["mean"] if u is not None]
    assert ux[0] < 0 < ux[-1]
    # resume: a second call finds the finished chunks and runs nothing
    r2 = run_flow(case, fs, 10007, wd, engine=engine)
    assert r2["metadata"]["chunks"] == 3
    assert r2["global"]["tau_wall"]["mean"] == pytest.approx(g["tau_wall"]["mean"], rel=1e-12)
    # the result recomputed from the kept chunks is the same
    r3 = reanalyse_flow(case, fs, 10007, wd, previous=r)
    assert r3["profiles"]["T"]["mean"] == r["profiles"]["T"]["mean"]
    assert r3["stop_reason"] == r["stop_reason"]
    # the summary table holds the same numbers
    import csv
    from mkt.dem.flowcampaign import write_flow_summary
    from mkt.dem.store import atomic_write_json
    atomic_write_json(tmp_path / "out" / f"{case.key}.json", r)
    row = next(csv.DictReader(open(write_flow_summary(tmp_path / "out"))))
    assert row["key"] == case.key and row["state"] == r["state"]
    assert float(row["tau_wall"]) == pytest.approx(g["tau_wall"]["mean"], rel=1e-5)
    assert 0.3 < float(row["phi_core"]) < 0.5
    # another seed in the same workdir is refused
    with pytest.raises(ValueError, match="seed"):
        run_flow(case, fs, 10009, wd, engine=engine)


@pytest.mark.liggghts
def test_tiny_chute_below_the_friction_angle_stops_with_basal_tau_over_p_tan_theta(
        engine, tmp_path):
    theta = 12.0
    case = FlowCase("chute", e=0.9, mu=0.5, theta=theta, h=3.0)
    fs = FlowSettings(chunk_time=10.0, max_time=60.0, min_time=0.0, stop_speed=1e-3,
                      reference_shear_rate=0.3, **TINY)
    su = FlowSetup.derive(case, fs)
    r = run_flow(case, fs, 10007, tmp_path / "s", engine=engine)
    assert r["status"] == "done", r.get("error")
    assert r["state"] == "stopped", (r["state"], r["stop_reason"])
    g = r["global"]
    # statics (Newton): the base carries the layer's weight, tau/p = tan(theta)
    assert g["mu_base"]["mean"] == pytest.approx(math.tan(math.radians(theta)), abs=2e-3)
    w = su.n_flow * su.mass * math.cos(math.radians(theta)) / (fs.lx * fs.ly)
    assert g["p_b"]["mean"] == pytest.approx(w, rel=2e-3)
    # negative control: not the tangent of a nearby angle
    assert abs(g["mu_base"]["mean"] - math.tan(math.radians(theta + 1.0))) > 0.01
    # no flowing particle left the box above the base and all are counted
    assert r["metadata"]["N_atoms"] > su.n_flow


def test_h_stop_is_bracketed_by_the_largest_stopped_and_smallest_flowing_depth():
    def res(theta, h, state):
        return {"status": "done", "kind": "chute", "state": state,
                "case": {"kind": "chute", "e": 0.9, "mu": 0.5, "theta": theta, "h": h}}
    rows = h_stop_brackets([res(22, 5, "stopped"), res(22, 8, "stopped"), res(22, 12, "steady"),
                            res(22, 20, "accelerating"), res(24, 10, "steady"),
                            res(26, 4, "decelerating"), {"status": "failed", "kind": "chute"}])
    by = {r["theta"]: r for r in rows}
    assert (by[22]["h_stopped"], by[22]["h_flowing"], by[22]["h_stop"],
            by[22]["h_stop_halfwidth"]) == (8, 12, 10.0, 2.0)
    assert by[24]["h_stop"] is None and by[24]["h_flowing"] == 10
    # a decelerating run neither stopped nor flows steadily: it brackets nothing
    assert by[26]["h_stopped"] is None and by[26]["h_flowing"] is None
    # flow rule: Fr of the flowing runs against h/h_stop where h_stop is bracketed
    from mkt.dem.flowstats import flow_rule
    flowing = [res(22, 12, "steady"), res(22, 5, "stopped"), res(22, 8, "stopped"),
               res(24, 10, "steady")]
    for d in flowing:
        d["derived"] = {"froude": 0.1 * d["case"]["h"], "froude_sem": 0.01}
    fr = flow_rule(flowing)
    assert len(fr) == 1 and fr[0]["h"] == 12
    assert fr[0]["h_over_h_stop"] == pytest.approx(1.2)
    assert fr[0]["h_over_h_stop_err"] == pytest.approx(1.2 * 2.0 / 10.0)
    assert fr[0]["froude"] == pytest.approx(1.2)


def test_cli_refuses_a_bad_campaign_with_exit_status_2(tmp_path, capsys):
    from mkt.cli import main
    bad = tmp_path / "bad.toml"
    bad.write_text('kind = "chute"\n[[grid]]\ntheta = [70.0]\nh = [10.0]\ne = [0.9]\n'
                   'mu = [0.5]\n')
    assert main(["dem", "flow", "check", str(bad)]) == 2
    err = capsys.readouterr().err
    assert "theta = 70.0 is invalid" in err and "0 < theta < 60" in err
    bad.write_text('kind = "couette"\n[[grid]]\nH = [20.0]\nphi = [0.3]\ne = [0.9]\n'
                   'mu = [0.5]\n[run]\nlx = 1.0\n')
    assert main(["dem", "flow", "check", str(bad)]) == 2
    assert "lx = 1.0 is invalid" in capsys.readouterr().err
