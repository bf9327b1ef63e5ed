"""Analysis of the wall-bounded DEM flows (mkt.dem.flows): the engine's records and
per-atom snapshots, binned profiles, the steady window, the flow state, h_stop brackets.

Pure functions on arrays and result dictionaries; the case, settings and derived set-up
objects are those of mkt.dem.flows (only their attributes are used).  Units as in
mkt.dem.flows (d = rho_s = 1; Couette gammabar = 1, chute g = 1).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from .samples import dump_frames, read_columns
from .stats import blocking, ratio_blocking, steady_start
from .walls import sphere_volume_below

if TYPE_CHECKING:  # annotations only (mkt.dem.flows imports this module)
    from .flowcases import FlowCase, FlowSettings, FlowSetup

N_RECORD_COLUMNS = 11    # step, F_bottom(3), F_top(3), ke, vcm(3)
BIN_FIELDS = ("n", "vol", "vx", "vy", "vz", "vxx", "vyy", "vzz", "vxz",
              "sxx", "syy", "szz", "sxz", "z", "zz", "zvx", "zvz")


# ---------------------------------------------------------------------------------------
# reading the engine's output

def read_flow_records(path: Path) -> np.ndarray:
    """fix ave/time records of templates/flow.in: (n, 11) array."""
    return read_columns(path, N_RECORD_COLUMNS)


def bin_dump(path: Path, edges: np.ndarray, mass: float, radius: float = 0.5,
             after_step: int = -1) -> tuple[np.ndarray, np.ndarray]:
    """Bin sums of the per-atom snapshots in a dump file.

    Returns (steps, sums) with sums of shape (snapshots, bins, len(BIN_FIELDS)):
    n (particle centres in the bin), vol (sphere volume inside the bin, exact caps),
    sums of v_a, of v_a v_b (xx, yy, zz, xz) and of the per-atom contact stress s_ab
    (pressure x volume, LAMMPS sign), and of z, z^2, z v_x, z v_z (for the mean-velocity
    gradient inside a bin).  Snapshots at steps <= after_step are skipped
    (the first snapshot of a continued chunk repeats the last of the previous one).
    """
    steps, out = [], []
    nb = len(edges) - 1
    for step, a in dump_frames(path):
        if step <= after_step:
            continue
        z, v, s = a[:, 1], a[:, 2:5], a[:, 5:9]
        idx = np.searchsorted(edges, z, side="right") - 1
        ok = (idx >= 0) & (idx < nb)
        res = np.zeros((nb, len(BIN_FIELDS)))
        ii = idx[ok]
        cols = [np.ones(ok.sum()), None, v[ok, 0], v[ok, 1], v[ok, 2],
                v[ok, 0] ** 2, v[ok, 1] ** 2, v[ok, 2] ** 2, v[ok, 0] * v[ok, 2],
                s[ok, 0], s[ok, 1], s[ok, 2], s[ok, 3],
                z[ok], z[ok] ** 2, z[ok] * v[ok, 0], z[ok] * v[ok, 2]]
        for c, col in enumerate(cols):
            if col is not None:
                res[:, c] = np.bincount(ii, weights=col, minlength=nb)
        below = sphere_volume_below(z[:, None], radius, edges[None, :])
        res[:, 1] = (below[:, 1:] - below[:, :-1]).sum(axis=0)
        steps.append(step)
        out.append(res)
    return np.array(steps, dtype=np.int64), np.array(out).reshape(-1, nb, len(BIN_FIELDS))


# ---------------------------------------------------------------------------------------
# analysis

@dataclass
class GlobalSeries:
    """Per-record series: time, wall stresses, kinetic energy, centre-of-mass velocity.

    tau_b = F_x(bottom)/A, tau_t = -F_x(top)/A, p_b = -F_z(bottom)/A, p_t = F_z(top)/A
    (forces the flowing particles exert on the frozen walls; A = Lx Ly), ke: kinetic
    energy of the flowing particles per particle, u: vcm along x.
    """

    time: np.ndarray
    tau_b: np.ndarray
    tau_t: np.ndarray
    p_b: np.ndarray
    p_t: np.ndarray
    ke: np.ndarray
    u: np.ndarray
    v: np.ndarray
    w: np.ndarray

    def __len__(self) -> int:
        return len(self.time)


def global_series(records: np.ndarray, fs: FlowSettings, su: FlowSetup) -> GlobalSeries:
    r = np.asarray(records, dtype=float).reshape(-1, N_RECORD_COLUMNS)
    area = fs.lx * fs.ly
    return GlobalSeries(time=r[:, 0] * su.dt, tau_b=r[:, 1] / area, tau_t=-r[:, 4] / area,
                        p_b=-r[:, 3] / area, p_t=r[:, 6] / area, ke=r[:, 7] / su.n_flow,
                        u=r[:, 8], v=r[:, 9], w=r[:, 10])


def _entry(b) -> dict[str, float]:
    rel = abs(b.sem / b.mean) if b.mean != 0 else math.inf
    return {"mean": b.mean, "sem": b.sem, "rel_sem": rel, "blocks": b.n_blocks,
            "reliable": b.reliable}


@dataclass
class Window:
    start: int            # first record of the averaging window
    start_time: float
    settled: bool
    values: dict[str, dict[str, float]]
    reliable: bool


def analyse_window(gs: GlobalSeries, case: FlowCase, fs: FlowSettings) -> Window | None:
    """Steady window (MSER, stats.steady_start) and block-averaged global means.

    MSER runs on the wall shear stress(es) and the kinetic energy (Couette: both walls;
    chute: basal stress, ke and u).  If the series has not settled, the window is its
    last quarter (after min_transient_time) and settled is False.  None while too few
    records.
    """
    n = len(gs)
    if n < 32:
        return None
    rec = (gs.time[-1] - gs.time[0]) / max(n - 1, 1)
    first = int(np.searchsorted(gs.time, gs.time[0] - rec + fs.min_transient_time))
    if n - first < 32:
        return None
    batch = max(1, int(round(fs.mser_batch_time / rec)))
    if case.kind == "couette":
        test = {"tau_b": gs.tau_b[first:], "tau_t": gs.tau_t[first:], "ke": gs.ke[first:]}
    else:
        test = {"tau_b": gs.tau_b[first:], "ke": gs.ke[first:], "u": gs.u[first:]}
    cut, settled = steady_start(test, batch)
    start = first + cut
    if not settled:  # no steady state found: the last quarter, flagged as not settled
        start = max(first, n - (n - first) // 4)
    if n - start < 32:
        return None
    sl = slice(start, None)
    vals, reliable = {}, True
    for name in ("tau_b", "tau_t", "p_b", "p_t", "ke", "u"):
        if case.kind == "chute" and name in ("tau_t", "p_t"):
            continue
        b = blocking(getattr(gs, name)[sl])
        vals[name] = _entry(b)
        if name in ("tau_b", "u", "ke"):
            reliable &= b.reliable
    if case.kind == "couette":
        tau = 0.5 * (gs.tau_b + gs.tau_t)
        vals["tau_wall"] = _entry(blocking(tau[sl]))
        vals["p_wall"] = _entry(blocking(0.5 * (gs.p_b + gs.p_t)[sl]))
        vals["tau_imbalance"] = _entry(blocking((gs.tau_b - gs.tau_t)[sl]))
        vals["eta_wall"] = _entry(ratio_blocking(tau[sl], 0.5 * (gs.p_b + gs.p_t)[sl]))
    else:
        vals["mu_base"] = _entry(ratio_blocking(gs.tau_b[sl], gs.p_b[sl]))
    t0 = gs.time[start - 1] if start > 0 else gs.time[0] - rec
    return Window(start, float(t0), settled, vals, reliable)


def trend(u: np.ndarray, t: np.ndarray, per: float = 1.0) -> tuple[float, float]:
    """Relative rate of change of u over ``per`` time units, and its standard error:
    (mean2 - mean1)/|mean| * per/(t_2 - t_1), the means (errors by blocking) and the
    mean times t_1, t_2 of the two halves of the series."""
    h = len(u) // 2
    if h < 8:
        return math.nan, math.nan
    b1, b2 = blocking(u[:h]), blocking(u[h:])
    m = 0.5 * (b1.mean + b2.mean)
    dt = float(np.mean(t[h:]) - np.mean(t[:h]))
    if m == 0 or dt <= 0:
        return math.nan, math.nan
    f = per / dt / abs(m)
    return (b2.mean - b1.mean) * f, math.hypot(b1.sem, b2.sem) * f


def classify(gs: GlobalSeries, win: Window | None, case: FlowCase, fs: FlowSettings
             ) -> tuple[str, float, float]:
    """State of a run from its global series: (state, relative trend, its SE).

    chute: "stopped" if the r.m.s. speed of the last record is below stop_speed;
    "accelerating" if u_mean/sqrt(g h) exceeds max_froude, or if u_mean grows by more
    than trend_limit of itself per trend_time (and by more than 3 SE) over the
    averaging window;
    "decelerating" likewise for a decrease; otherwise "steady".
    Couette: "steady" or "unsteady" by the same trend test on the wall shear stress.
    Without a significant trend but with no settled MSER window: "not settled".
    """
    if case.kind == "chute":
        speed = math.sqrt(2.0 * gs.ke[-1] / (math.pi / 6.0))
        if speed < fs.stop_speed:
            return "stopped", math.nan, math.nan
        if gs.u[-1] / math.sqrt(case.h) > fs.max_froude:
            return "accelerating", math.nan, math.nan
        series = gs.u
    else:
        series = 0.5 * (gs.tau_b + gs.tau_t)
    start = win.start if win is not None else len(gs) // 2
    r, se = trend(series[start:], gs.time[start:], fs.trend_time)
    if not math.isfinite(r):
        return "transient", r, se
    if abs(r) > fs.trend_limit and abs(r) > 3.0 * se:
        if case.kind == "couette":
            return "unsteady", r, se
        return ("accelerating" if r > 0 else "decelerating"), r, se
    if win is None or not win.settled:
        return "not settled", r, se
    return "steady", r, se


def profiles(steps: np.ndarray, sums: np.ndarray, start_step: int, fs: FlowSettings,
             su: FlowSetup) -> dict[str, Any]:
    """Binned profiles over the snapshots after start_step, with block-averaged errors.

    phi: volume fraction (exact sphere-slab volumes); ux (mean velocity, Favre: sum v /
    count); T = <|v - u(z)|^2>/3 about the bin's time-averaged mean velocity, with u_x
    linear inside the bin (slope dux_dz from the particles of the bin, so the mean shear
    across a bin is not counted as temperature); the stress
    P_ab = [-sum s_ab + m sum (v_a - u_a)(v_b - u_b)] / V_bin (compression positive,
    contact part from compute stress/atom by particle centre, kinetic part about u);
    p = tr P/3, tau = -P_xz, pzz = P_zz, tau_over_p, tau_over_pzz.
    Bins with fewer than 0.05 particle centres per snapshot on average are None.
    """
    sel = steps > start_step
    s = sums[sel]
    k = len(s)
    edges = su.edges
    zc = 0.5 * (edges[1:] + edges[:-1])
    vbin = fs.lx * fs.ly * np.diff(edges)
    out: dict[str, Any] = {"z": zc.round(6).tolist(), "snapshots": int(k),
                           "bin_width": float(np.diff(edges)[0])}
    names = ("phi", "ux", "uy", "uz", "T", "p", "tau", "pzz", "tau_over_p", "tau_over_pzz",
             "p_contact", "tau_contact", "n_mean", "dux_dz")
    res = {q: {"mean": [], "sem": []} for q in names}
    F = {f: i for i, f in enumerate(BIN_FIELDS)}
    for b in range(len(zc)):
        x = s[:, b, :] if k else np.zeros((0, len(BIN_FIELDS)))
        n = x[:, F["n"]] if k else np.zeros(0)
        vals: dict[str, tuple[float, float]] = {}
        if k >= 8:
            bb = blocking(x[:, F["vol"]] / vbin[b])
            vals["phi"] = (bb.mean, bb.sem)
            vals["n_mean"] = (float(n.mean()), 0.0)
        if k >= 8 and n.mean() >= 0.05:
            u = [x[:, F[c]].sum() / n.sum() for c in ("vx", "vy", "vz")]
            for c, q in zip(("vx", "vy", "vz"), ("ux", "uy", "uz")):
                bb = ratio_blocking(x[:, F[c]], n)
                vals[q] = (bb.mean, bb.sem)
            # fluctuation sums about the fixed window mean u
            def fl(a: str, c: str, ua: float, uc: float) -> np.ndarray:
                key = "v" + a + c
                return (x[:, F[key]] - ua * x[:, F["v" + c]] - uc * x[:, F["v" + a]]
                        + ua * uc * n)
            # u_x varies inside the bin: fluctuations are taken about the bin's linear
            # mean profile u_x + g (z - zbar), g = cov(z, v_x)/var(z) over the window
            N, Z = n.sum(), x[:, F["z"]].sum()
            zbar = Z / N
            varz = x[:, F["zz"]].sum() / N - zbar ** 2
            g = ((x[:, F["zvx"]].sum() / N - zbar * u[0]) / varz) if varz > 1e-12 else 0.0
            dz_v = lambda c, uc: (x[:, F["zv" + c]] - zbar * x[:, F["v" + c]]  # noqa: E731
                                  - uc * x[:, F["z"]] + uc * zbar * n)
            dz2 = x[:, F["zz"]] - 2.0 * zbar * x[:, F["z"]] + zbar ** 2 * n
            kxx = fl("x", "x", u[0], u[0]) - 2.0 * g * dz_v("x", u[0]) + g * g * dz2
            kyy = fl("y", "y", u[1], u[1])
            kzz = fl("z", "z", u[2], u[2])
            kxz = fl("x", "z", u[0], u[2]) - g * dz_v("z", u[2])
            vals["dux_dz"] = (float(g), 0.0)
            bb = ratio_blocking(kxx + kyy + kzz, 3.0 * n)
            vals["T"] = (bb.mean, bb.sem)
            m = su.mass
            Pxx = (-x[:, F["sxx"]] + m * kxx) / vbin[b]
            Pyy = (-x[:, F["syy"]] + m * kyy) / vbin[b]
            Pzz = (-x[:, F["szz"]] + m * kzz) / vbin[b]
            Pxz = (-x[:, F["sxz"]] + m * kxz) / vbin[b]
            p = (Pxx + Pyy + Pzz) / 3.0
            pc = -(x[:, F["sxx"]] + x[:, F["syy"]] + x[:, F["szz"]]) / 3.0 / vbin[b]
            for q, arr in (("p", p), ("tau", -Pxz), ("pzz", Pzz), ("p_contact", pc),
                           ("tau_contact", x[:, F["sxz"]] / vbin[b])):
                bb = blocking(arr)
                vals[q] = (bb.mean, bb.sem)
            if abs(p.mean()) > 0:
                bb = ratio_blocking(-Pxz, p)
                vals["tau_over_p"] = (bb.mean, bb.sem)
            if abs(Pzz.mean()) > 0:
                bb = ratio_blocking(-Pxz, Pzz)
                vals["tau_over_pzz"] = (bb.mean, bb.sem)
        for q in names:
            mval, se = vals.get(q, (None, None))
            res[q]["mean"].append(None if mval is None else float(mval))
            res[q]["sem"].append(None if se is None else float(se))
    out.update(res)
    return out


def layer_thickness(prof: dict[str, Any]) -> float | None:
    """Chute: height above the base's rough-layer plane (z = d) where phi falls to half
    of its bulk value (the median of phi over the lower 3/4 of the occupied bins) [d]."""
    z = np.array(prof["z"], dtype=float)
    phi = np.array([np.nan if v is None else v for v in prof["phi"]["mean"]], dtype=float)
    occ = np.nonzero(np.nan_to_num(phi) > 0.02)[0]
    if len(occ) < 4:
        return None
    bulk = float(np.median(phi[occ[: max(1, 3 * len(occ) // 4)]]))
    above = np.nonzero((np.nan_to_num(phi) < 0.5 * bulk) & (z > z[occ[len(occ) // 2]]))[0]
    if not len(above):
        return None
    i = above[0]
    z1, z0, p1, p0 = z[i], z[i - 1], phi[i], phi[i - 1]
    zh = z0 + (0.5 * bulk - p0) * (z1 - z0) / (p1 - p0) if p1 != p0 else z1
    return float(zh - 1.0)


def read_wall_dump(path: Path) -> list[np.ndarray]:
    """Snapshots of the wall dump (templates/flow.in): arrays of id type x y z vx vy vz
    omegax omegay omegaz, one per snapshot."""
    return [a for _, a in dump_frames(path)]


def wall_velocity_error(snaps: list[np.ndarray], wall_speed: float) -> float:
    """Largest deviation of a wall particle's velocity from its prescribed value
    (type 2: -U e_x, type 3: +U e_x, no rotation), relative to max(U, 1)."""
    err = 0.0
    for a in snaps:
        target = np.zeros((len(a), 6))
        target[:, 0] = np.where(a[:, 1] == 2, -wall_speed, wall_speed)
        err = max(err, float(np.abs(a[:, 5:11] - target).max(initial=0.0)))
    return err / max(wall_speed, 1.0)


def h_stop_brackets(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """h_stop(theta) bracketed by finished chute runs of one (e, mu): for each theta the
    largest h that stopped and the smallest h that flowed (steady or accelerating).

    Returns rows {e, mu, theta, h_stopped, h_flowing, h_stop, h_stop_halfwidth}
    (h_stop the midpoint where both exist, else None).
    """
    rows: dict[tuple, dict[str, Any]] = {}
    for d in results:
        if d.get("status") != "done" or d.get("kind") != "chute":
            continue
        c = d["case"]
        r = rows.setdefault((c["e"], c["mu"], c["theta"]),
                            {"e": c["e"], "mu": c["mu"], "theta": c["theta"],
                             "h_stopped": None, "h_flowing": None})
        if d["state"] == "stopped":
            r["h_stopped"] = max(c["h"], r["h_stopped"] or -1.0)
        elif d["state"] in ("steady", "accelerating"):
            r["h_flowing"] = min(c["h"], r["h_flowing"] or math.inf)
    out = []
    for r in sorted(rows.values(), key=lambda r: (r["mu"], r["e"], r["theta"])):
        a, b = r["h_stopped"], r["h_flowing"]
        ok = a is not None and b is not None and a < b
        r["h_stop"] = 0.5 * (a + b) if ok else None
        r["h_stop_halfwidth"] = 0.5 * (b - a) if ok else None
        out.append(r)
    return out


def core_values(result: dict[str, Any]) -> dict[str, float | None]:
    """Profile means over the core of the layer: the bins whose centres lie in the middle
    half of the gap (Couette: d + H/4 <= z <= d + 3H/4) or of the flowing layer (chute:
    a quarter to three quarters of the measured thickness above the base's wall plane).
    Keys phi_core, T_core, ux_slope_core (du_x/dz by least squares over those bins)."""
    prof, case = result["profiles"], result["case"]
    z = np.array(prof["z"], dtype=float)
    if result["kind"] == "couette":
        lo, hi = 1.0 + 0.25 * case["H"], 1.0 + 0.75 * case["H"]
    else:
        th = result.get("derived", {}).get("thickness")
        if th is None:
            return {"phi_core": None, "T_core": None, "ux_slope_core": None}
        lo, hi = 1.0 + 0.25 * th, 1.0 + 0.75 * th
    sel = (z >= lo) & (z <= hi)
    out: dict[str, float | None] = {}
    for q in ("phi", "T"):
        v = np.array([np.nan if x is None else x for x in prof[q]["mean"]], dtype=float)[sel]
        out[q + "_core"] = float(np.nanmean(v)) if np.isfinite(v).any() else None
    u = np.array([np.nan if x is None else x for x in prof["ux"]["mean"]], dtype=float)
    ok = sel & np.isfinite(u)
    out["ux_slope_core"] = float(np.polyfit(z[ok], u[ok], 1)[0]) if ok.sum() >= 2 else None
    return out


def flow_rule(results: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Pouliquen's (1999) flow-rule points: for every flowing chute run (steady,
    accelerating or not settled) at an angle where h_stop is bracketed
    (h_stop_brackets), Fr = u_mean/sqrt(g h cos theta) against h/h_stop, with the
    error of h/h_stop from the bracket's half-width.  Rows sorted by (mu, e, theta, h)."""
    brackets = {(r["e"], r["mu"], r["theta"]): r for r in h_stop_brackets(results)}
    rows = []
    for d in results:
        if d.get("status") != "done" or d.get("kind") != "chute":
            continue
        if d["state"] in ("stopped", "decelerating") or "froude" not in d["derived"]:
            continue
        c = d["case"]
        b = brackets.get((c["e"], c["mu"], c["theta"]))
        if b is None or b["h_stop"] is None:
            continue
        x = c["h"] / b["h_stop"]
        rows.append({"e": c["e"], "mu": c["mu"], "theta": c["theta"], "h": c["h"],
                     "state": d["state"], "h_over_h_stop": x,
                     "h_over_h_stop_err": x * b["h_stop_halfwidth"] / b["h_stop"],
                     "froude": d["derived"]["froude"], "froude_sem": d["derived"]["froude_sem"]})
    rows.sort(key=lambda r: (r["mu"], r["e"], r["theta"], r["h"]))
    return rows
