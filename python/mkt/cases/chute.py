"""The report of the inclinedChute tutorial: profiles, history, stress balance.

    mkt case report inclinedChute [--run-dir RUN] [--time T] [--out DIR] [--compare [LABEL=]RUN ...]

RUN defaults to runs/inclinedChute. Writes PNG figures (default reports/inclinedChute)
and ``summary.json`` (atomically, mkt.fileio), and prints the check numbers:

* profiles.png   alpha.particles, U.particles/U.air and Theta.particles across the
                 depth at time T (default: the latest written time);
* history.png    the alpha-weighted mean particle velocity and the largest particle
                 velocity (the surface velocity) against time: steady state, or
                 stopping;
* stress.png     the along-slope momentum balance tau(y)/p(y) against tan(theta).

The check (an independent, closed-form truth). At steady, fully developed flow every
layer above depth y is in equilibrium, so the stresses at y carry the weight above:

    tau(y)   = tau_particles + tau_air = (rho_s - rho_air) g sin(theta) int_y^top alpha dy'
    p(y)     =                           (rho_s - rho_air) g cos(theta) int_y^top alpha dy'
    tau/p    = tan(theta)

tau_particles = rho_s nut.particles dU/dy is the whole particle shear stress of the
solver (kinetic + collisional + the yield part of the modified model + the frictional
viscosity, all in nut.particles), evaluated on the faces between cells exactly as the
solver's laplacian does (linear interpolation of nut, two-point gradient);
tau_air = alpha_air mu_air dU_air/dy (laminar air; negligible). Drag between the
phases cancels in the sum. The along-slope pressure gradient of the ambient air
(rho_air g sin(theta), the buoyancy of the particles) is included through the factor
(1 - rho_air/rho_s) of the along-slope acceleration (constant/fvOptions); the normal
buoyancy is applied by the solver (p_rgh). Reported: tau/p_w with p_w the normal stress
from the weight above (the balance; exact at steady state), and tau/p_model with
p_model the model's own particle pressure (kinetic + frictional), which twoPhaseEulerFoam
does not balance exactly against the weight: its granular pressure force is
pPrime*grad(alpha) = (dp/dalpha at fixed Theta) grad(alpha), the Theta-gradient part
(dp/dTheta) grad(Theta) is left out.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from .. import foam
from ..fileio import atomic_write_text, save_figure
from .bed_report import plt as _plt

G_DEFAULT = 9.81
DENSE = 0.3          # alpha above which a cell belongs to the granular layer
W_MIN = 0.05         # balance evaluated where the weight above is > W_MIN * base weight
STOPPED = 1e-3       # m/s: mean particle velocity below which the layer has stopped
NEWTON_LOWER = 0.25  # "lower part": faces with more than this fraction of the base weight above


# ----------------------------------------------------------------------------------
# reading
# ----------------------------------------------------------------------------------

def _dict(path: Path):
    from foamlib import FoamFile

    return FoamFile(path)


def _times(case: Path) -> list[str]:
    return [p.name for p in foam.time_dirs(case, "alpha.particles")]


def setup(case: Path) -> dict:
    """Slope angle, gravity, densities and the particle model of a case."""
    g = np.asarray(_dict(case / "constant" / "g")["value"], dtype=float)
    fvo = _dict(case / "constant" / "fvOptions")
    a = np.asarray(fvo["slopeGravity"]["phaseAccelerationCoeffs"]["acceleration"], dtype=float)
    props = _dict(case / "constant" / "chuteProperties")
    rho_a = float(props["rhoAir"])
    thermo = _dict(case / "constant" / "thermophysicalProperties.particles")
    rho_s = float(thermo["mixture"]["equationOfState"]["rho"])
    air = _dict(case / "constant" / "thermophysicalProperties.air")
    mu_a = float(air["mixture"]["transport"]["mu"])
    g_n = -float(g[1])                       # normal component, g cos(theta)
    g_t = float(a[0]) / (1.0 - rho_a / rho_s)  # along-slope component, g sin(theta)
    theta = math.atan2(g_t, g_n)
    turb = _dict(case / "constant" / "turbulenceProperties.particles")
    model = str(turb["RAS"]["RASModel"])
    coeffs = turb["RAS"][f"{model}Coeffs"]
    return {"theta_deg": math.degrees(theta), "tan_theta": g_t / g_n,
            "g": math.hypot(g_n, g_t), "g_n": g_n, "g_t": g_t, "a_x": float(a[0]),
            "rho_s": rho_s, "rho_air": rho_a, "mu_air": mu_a, "model": model,
            "coeffs": coeffs}


def _frictional_pressure(alpha: np.ndarray, coeffs) -> np.ndarray:
    """Johnson-Jackson frictional pressure (JohnsonJackson and JohnsonJacksonSchaeffer)."""
    fsm = str(coeffs.get("frictionalStressModel", "none"))
    if fsm not in ("JohnsonJackson", "JohnsonJacksonSchaeffer"):
        return np.zeros_like(alpha)
    c = coeffs.get(f"{fsm}Coeffs", coeffs)
    fr, eta, p = float(c["Fr"]), float(c["eta"]), float(c["p"])
    dmin = float(c["alphaDeltaMin"])
    amin, amax = float(coeffs["alphaMinFriction"]), float(coeffs["alphaMax"])
    return fr * np.maximum(alpha - amin, 0.0) ** eta / np.maximum(amax - alpha, dmin) ** p


def fields(case: Path, time: str, info: dict) -> dict:
    """The column at one time, ordered by y (cell centres from writeCellCentres)."""
    tdir = case / time
    y = foam.cell_centres(case, time)[:, 1]
    n = len(y)

    def read(name):
        path = tdir / name
        return foam.read_field(path, n) if path.exists() else None

    out = {"y": y}
    for name in ("alpha.particles", "alpha.air", "Theta.particles", "nut.particles",
                 "nuFric.particles", "ps.particles", "gs0.particles", "p",
                 "U.particles", "U.air"):
        v = read(name)
        if v is not None:
            out[name] = v
    order = np.argsort(y)
    for k in out:
        out[k] = out[k][order]
    if len(np.unique(np.round(out["y"], 12))) != len(out["y"]):
        raise ValueError(f"{case}: the mesh is not one cell wide (the chute report expects "
                         "the quasi-1-D column of the tutorial)")
    return out


def series(case: Path, function: str) -> tuple[np.ndarray, np.ndarray]:
    """A function-object time series joined over restarts (mkt.foam.load_series), every
    column (vectors as three columns)."""
    return foam.load_series(case, function, all_columns=True)


# ----------------------------------------------------------------------------------
# the checks
# ----------------------------------------------------------------------------------

def stress_balance(f: dict, info: dict) -> dict:
    """tau/p on the internal faces of the column (see the module docstring)."""
    y, a = f["y"], f["alpha.particles"]
    n = len(y)
    # cell heights from the face positions (uniform or graded column)
    yf = 0.5 * (y[1:] + y[:-1])
    edges = np.concatenate([[y[0] - (yf[0] - y[0])], yf, [y[-1] + (y[-1] - yf[-1])]])
    dy = np.diff(edges)
    rho_s, rho_a = info["rho_s"], info["rho_air"]
    # weight per area above each internal face (cells j+1 .. n-1)
    above = np.cumsum((a * dy)[::-1])[::-1]          # int_{cell j..top} alpha dy
    m_above = above[1:]                              # above face j+1/2
    w_t = rho_s * info["a_x"] * m_above              # along-slope: the source, exactly
    w_n = (rho_s - rho_a) * info["g_n"] * m_above    # normal
    dyc = np.diff(y)
    nut = f["nut.particles"]
    U = f["U.particles"][:, 0]
    tau_s = rho_s * 0.5 * (nut[1:] + nut[:-1]) * np.diff(U) / dyc
    if "U.air" in f and "alpha.air" in f:
        aa = f["alpha.air"]
        tau_a = info["mu_air"] * 0.5 * (aa[1:] + aa[:-1]) * np.diff(f["U.air"][:, 0]) / dyc
    else:
        tau_a = np.zeros(n - 1)
    tau = tau_s + tau_a
    # the model's own particle pressure: kinetic (+ collisional) + frictional
    coeffs = info["coeffs"]
    if "ps.particles" in f:
        p_kin = f["ps.particles"]
    elif "gs0.particles" in f:       # stock kineticTheory: Lun et al.
        e = float(coeffs["e"])
        p_kin = rho_s * a * f["Theta.particles"] * (1 + 2 * (1 + e) * a * f["gs0.particles"])
    else:
        p_kin = np.full(n, np.nan)
    p_model_c = p_kin + _frictional_pressure(a, coeffs)
    p_model = 0.5 * (p_model_c[1:] + p_model_c[:-1])
    # along-slope momentum per area above each face, and its flux into the part
    # above the face by the normal velocity (compaction, dilation), for the
    # transient balance
    Uy = f["U.particles"][:, 1]
    mom = rho_s * a * U
    flux = rho_s * a * U * Uy
    if "U.air" in f and "alpha.air" in f:
        mom = mom + rho_a * f["alpha.air"] * f["U.air"][:, 0]
        flux = flux + rho_a * f["alpha.air"] * f["U.air"][:, 0] * f["U.air"][:, 1]
    m_mom = np.cumsum((mom * dy)[::-1])[::-1][1:]
    m_flux = 0.5 * (flux[1:] + flux[:-1])
    base = w_n[0]
    sel = (0.5 * (a[1:] + a[:-1]) > DENSE) & (w_n > W_MIN * base)
    return {"y_face": yf, "tau": tau, "tau_particles": tau_s, "tau_air": tau_a,
            "p_weight": w_n, "tau_weight": w_t, "p_model": p_model, "select": sel,
            "momentum_above": m_mom, "momentum_flux": m_flux}


def transient_balance(b0: dict, b1: dict, t0: float, t1: float) -> dict:
    """Newton's second law for the layer above every face, between two written times
    (second order at the midpoint): d/dt M(y) = W_t(y) - tau(y) + F(y), M = along-slope
    momentum per area above y, W_t = along-slope weight per area above y, F = the
    flux of along-slope momentum into that part through the face (alpha rho U_x U_y,
    cell values averaged; matters only near the surface while the layer dilates)."""
    dmdt = (b1["momentum_above"] - b0["momentum_above"]) / (t1 - t0)
    tau = 0.5 * (b0["tau"] + b1["tau"])
    w = 0.5 * (b0["tau_weight"] + b1["tau_weight"])
    flux = 0.5 * (b0["momentum_flux"] + b1["momentum_flux"])
    sel = b0["select"] & b1["select"]
    return {"residual": (tau + dmdt - flux) / w - 1.0, "acceleration_term": dmdt / w,
            "select": sel, "weight_fraction": w / w[0]}


def summarise(case: Path, time: str | None = None, tail: float = 0.25) -> tuple[dict, dict, dict]:
    info = setup(case)
    times = _times(case)
    if not times:
        raise ValueError(f"{case} has no time directories with alpha.particles")
    time = time or times[-1]
    f = fields(case, time, info)
    b = stress_balance(f, info)
    prev = [t for t in times if float(t) < float(time)]
    tr = None
    if prev:
        f0 = fields(case, prev[-1], info)
        if len(f0["y"]) == len(f["y"]):
            tr = transient_balance(stress_balance(f0, info), b, float(prev[-1]), float(time))
    t, mean = series(case, "meanParticleVelocity")
    _t2, umax = series(case, "maxParticleVelocity")
    u = mean[:, 0]
    t_end = float(t[-1])
    u_end = float(u[-1])
    ref = np.interp(t_end - tail, t, u)
    drift = (u_end - ref) / max(abs(u_end), 1e-12)
    if abs(u_end) < STOPPED:
        state = "stopped"
    elif abs(drift) < 0.02:
        state = "steady flow"
    elif drift > 0:
        state = "accelerating"
    else:
        state = "decelerating"
    sel = b["select"]
    tan = info["tan_theta"]
    r_w = b["tau"][sel] / b["p_weight"][sel]
    r_m = b["tau_particles"][sel] / b["p_model"][sel]
    a = f["alpha.particles"]
    dense = a > DENSE
    ys = f["y"]
    # layer thickness: where alpha falls to half of its value in the lower layer
    a_bulk = float(np.median(a[dense])) if np.any(dense) else 0.0
    h = float(np.interp(0.5 * a_bulk, a[::-1], ys[::-1])) if np.any(dense) else 0.0
    s = {
        "case": str(case), "time": float(time), "model": info["model"],
        "theta_deg": info["theta_deg"], "tan_theta": tan,
        "state": state, "t_end": t_end,
        "eta_s": _eta_s(info),
        "mean_velocity_m_s": u_end,
        "surface_velocity_m_s": float(np.max(f["U.particles"][:, 0])),
        "mean_velocity_drift_over_tail": float(drift), "tail_s": tail,
        "layer_thickness_m": h,
        "alpha_max": float(a.max()), "alpha_bulk_median": a_bulk,
        "theta_max_m2_s2": float(f["Theta.particles"].max()),
        "tau_over_p_weight_mean": float(np.mean(r_w)) if r_w.size else math.nan,
        "tau_over_p_weight_max_rel_error": float(np.max(np.abs(r_w / tan - 1))) if r_w.size else math.nan,
        "tau_over_p_model_mean": float(np.nanmean(r_m)) if r_m.size else math.nan,
        "tau_over_p_model_range": [float(np.nanmin(r_m)), float(np.nanmax(r_m))] if r_m.size else [],
        "faces_in_check": int(sel.sum()),
        "newton_previous_time": float(prev[-1]) if tr is not None else None,
        "newton_residual_max": float(np.max(np.abs(tr["residual"][tr["select"]])))
        if tr is not None and np.any(tr["select"]) else math.nan,
        "newton_acceleration_term_max": float(np.max(np.abs(tr["acceleration_term"][tr["select"]])))
        if tr is not None and np.any(tr["select"]) else math.nan,
        "newton_residual_max_lower": float(np.max(np.abs(
            tr["residual"][tr["select"] & (tr["weight_fraction"] > NEWTON_LOWER)])))
        if tr is not None and np.any(tr["select"]) else math.nan,
        "finite": bool(all(np.all(np.isfinite(v)) for v in f.values())),
        "solids_volume_drift": _drift(case),
    }
    s.update(_execution(case))
    return s, f, b


def _eta_s(info: dict) -> float | None:
    """The yield stress ratio eta_s(mu) of the ChialvoSundaresan model (Table II,
    linear in mu, docs/model.md), None for other models."""
    if info["model"] != "ChialvoSundaresan":
        return None
    c = info["coeffs"]
    mu = float(c["mu"])
    mus = np.asarray(c.get("muTable", [0, 0.1, 0.3, 0.5, 1]), dtype=float)
    etas = np.asarray(c.get("etasTable", [0.105, 0.268, 0.357, 0.382, 0.405]), dtype=float)
    return float(np.interp(np.clip(mu, mus[0], mus[-1]), mus, etas))


def _drift(case: Path) -> float:
    try:
        _t, v = series(case, "solidsVolume")
    except ValueError:
        return math.nan
    return float(np.max(np.abs(v[:, 0] / v[0, 0] - 1)))


def _execution(case: Path) -> dict:
    return foam.execution(case / "log.twoPhaseEulerFoam")


# ----------------------------------------------------------------------------------
# figures
# ----------------------------------------------------------------------------------

def figures(runs: dict[str, tuple[Path, dict, dict, dict]], out: Path) -> list[Path]:
    plt = _plt()
    out.mkdir(parents=True, exist_ok=True)
    written = []

    fig, ax = plt.subplots(1, 3, figsize=(12, 4.5), sharey=True)
    for label, (_case, s, f, _b) in runs.items():
        y = f["y"] * 1e3
        ax[0].plot(f["alpha.particles"], y, label=label)
        line, = ax[1].plot(f["U.particles"][:, 0], y, label=f"{label}: particles")
        if "U.air" in f:
            ax[1].plot(f["U.air"][:, 0], y, ls=":", color=line.get_color(), label=f"{label}: air")
        ax[2].semilogx(np.maximum(f["Theta.particles"], 1e-12), y, label=label)
    ax[0].set_xlabel(r"$\alpha_s$")
    ax[0].set_ylabel("y (normal to the slope) [mm]")
    ax[1].set_xlabel(r"$U_x$ along the slope [m/s]")
    ax[2].set_xlabel(r"$\Theta$ [m$^2$/s$^2$]")
    for a in ax:
        a.grid(alpha=0.3)
    ax[1].legend(fontsize=7)
    ax[0].legend(fontsize=7)
    fig.suptitle("profiles across the depth at the last time: " + ", ".join(
        f"{k} t = {v[1]['time']:g} s" for k, v in runs.items()), fontsize=9)
    written.append(save_figure(fig, out / "profiles.png"))
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for label, (case, s, _f, _b) in runs.items():
        t, mean = series(case, "meanParticleVelocity")
        t2, umax = series(case, "maxParticleVelocity")
        line, = ax.plot(t, mean[:, 0], label=f"{label}: mean (alpha-weighted), {s['state']}")
        ax.plot(t2, umax[:, 0], ls="--", color=line.get_color(), lw=0.8, label=f"{label}: max (surface)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel(r"particle velocity along the slope [m/s]")
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    written.append(save_figure(fig, out / "history.png"))
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6, 5))
    shown: list[dict] = []
    for label, (_case, s, _f, b) in runs.items():
        sel = b["select"]
        y = b["y_face"][sel] * 1e3
        line, = ax.plot(b["tau"][sel] / b["p_weight"][sel], y, label=fr"{label}: $\tau/p_w$")
        ax.plot(b["tau_particles"][sel] / b["p_model"][sel], y, ls="--", color=line.get_color(),
                label=fr"{label}: $\tau/p_{{model}}$")
        ax.axvline(s["tan_theta"], color=line.get_color(), ls=":", lw=1,
                   label=fr"{label}: tan $\theta$ = {s['tan_theta']:.4f} ({s['theta_deg']:.1f}°)")
        if s.get("eta_s") is not None and not any(x.get("eta_s") == s["eta_s"] for x in shown):
            ax.axvline(s["eta_s"], color="k", ls="-.", lw=1,
                       label=fr"$\eta_s(\mu)$ = {s['eta_s']:.3f}: no steady flow below (model)")
        shown.append(s)
    ax.set_xlabel(r"$\tau / p$")
    ax.set_ylabel("y [mm]")
    ax.set_xlim(0, 1)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(r"momentum balance: $\tau/p_w$ = tan $\theta$ at steady state", fontsize=9)
    written.append(save_figure(fig, out / "stress.png"))
    plt.close(fig)
    return written


def _label(s: dict, label: str | None) -> str:
    return label or f"{s['model']} {s['theta_deg']:.0f}°"


def chute_report(run: Path, out: Path, time: str | None = None, label: str | None = None,
                 compare: list[str] | None = None, tail: float = 0.25) -> dict[str, dict]:
    """Write the chute figures and summary.json of ``run`` (and of the ``compare``
    runs, each ``[LABEL=]RUN``) to ``out``; returns the summaries (label → numbers)."""
    runs: dict[str, tuple[Path, dict, dict, dict]] = {}
    run = Path(run).resolve()
    s, f, b = summarise(run, time, tail)
    runs[_label(s, label)] = (run, s, f, b)
    for other in compare or []:
        lab, _, path = other.partition("=")
        if not path:
            lab, path = "", other
        if not Path(path).is_dir():
            raise ValueError(f"--compare run folder {path!r} does not exist")
        so, fo, bo = summarise(Path(path).resolve(), None, tail)
        runs[_label(so, lab)] = (Path(path).resolve(), so, fo, bo)
    out = Path(out)
    written = figures(runs, out)
    summary = {k: v[1] for k, v in runs.items()}
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=2) + "\n")
    print_summaries(summary)
    print("figures: " + ", ".join(str(p) for p in written))
    return summary


def print_summaries(summary: dict[str, dict]) -> None:
    """The check numbers of chute_report on the terminal."""
    for label, s in summary.items():
        print(f"{label}: theta = {s['theta_deg']:.2f} deg (tan = {s['tan_theta']:.4f}), "
              f"t = {s['time']:g} s: {s['state']}; mean U = {s['mean_velocity_m_s']:.5g} m/s "
              f"(drift {100 * s['mean_velocity_drift_over_tail']:+.2f} % over the last "
              f"{s['tail_s']:g} s), surface U = {s['surface_velocity_m_s']:.4g} m/s, "
              f"layer {1e3 * s['layer_thickness_m']:.1f} mm, max alpha {s['alpha_max']:.4f}")
        print(f"    tau/p_weight = {s['tau_over_p_weight_mean']:.5f} "
              f"(max |tau/p_w / tan(theta) - 1| = {s['tau_over_p_weight_max_rel_error']:.2e} "
              f"over {s['faces_in_check']} faces); tau/p_model = {s['tau_over_p_model_mean']:.4f} "
              f"(range {s['tau_over_p_model_range'][0]:.4f} .. {s['tau_over_p_model_range'][1]:.4f})"
              if s["tau_over_p_model_range"] else "")
        if s["newton_previous_time"] is not None:
            print(f"    Newton per layer between t = {s['newton_previous_time']:g} and {s['time']:g} s: "
                  f"max |(tau + dM/dt - F)/W_t - 1| = {s['newton_residual_max']:.2e} "
                  f"({s['newton_residual_max_lower']:.2e} where W > {NEWTON_LOWER:g} W_base) "
                  f"(acceleration term up to {s['newton_acceleration_term_max']:.2e} of the weight)")
        if "execution_time_s" in s:
            print(f"    {s['time_steps']} time steps, execution {s['execution_time_s']:.1f} s, "
                  f"clock {s['clock_time_s']:.1f} s; solids volume drift {s['solids_volume_drift']:.1e}")
