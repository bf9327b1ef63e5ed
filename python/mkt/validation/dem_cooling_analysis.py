"""Analysis of one DEM homogeneous-cooling run (mkt.validation.dem_cooling).

Reads the LIGGGHTS output of the chunks (sampled sums, configuration dumps), computes
the translational and rotational temperatures

    T   = (Σ|v|² − |Σv|²/N) / (3N)          translational
    T_r = I Σ|ω|² / (3 N m) = d² Σ|ω|²/(30 N)   rotational (I = m d²/10)

detects the onset of clustering / the vortex instability on the box's longest modes and
fits Haff's law T^(−1/2)(t) = T0^(−1/2) + s t over the homogeneous window (s* = s d).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..dem.samples import dump_frames, read_columns
from .dem_cooling_setup import CoolingPoint, CoolingSettings, contact

# onset thresholds (see onset()): the fraction of the kinetic energy carried by the
# coarse transverse flow on the six modes k = ±2π/L e_a, f_v = 4 R_v/N (R_v = 1, f_v = 4/N
# for uncorrelated velocities), and the density mode R_n (1 for Poisson positions)
ONSET_ENERGY_FRACTION = 0.02
ONSET_DENSITY = 5.0
# the fit window starts once T^(-1/2)/T0^(-1/2) >= START_GROWTH
START_GROWTH = 1.2


# ------------------------------------------------------------------------ reading output
def read_samples(path: Path) -> np.ndarray:
    """fix ave/time file: columns step, Σvx², Σvy², Σvz², Σvx, Σvy, Σvz, Σ|ω|², Pc_xx,yy,zz."""
    return read_columns(path, 11)


def read_dump(path: Path) -> list[tuple[int, np.ndarray]]:
    """Frames of a ``dump custom id x y z vx vy vz`` file: (step, (n, 6) array)."""
    return [(step, a[:, 1:7]) for step, a in dump_frames(path)]


def temperatures(rec: np.ndarray, n: int, d: float) -> tuple[np.ndarray, np.ndarray]:
    """T and T_r [m²/s²] from sampled sums (module doc)."""
    s2 = rec[:, 1] + rec[:, 2] + rec[:, 3]
    m2 = rec[:, 4] ** 2 + rec[:, 5] ** 2 + rec[:, 6] ** 2
    return (s2 - m2 / n) / (3 * n), d * d * rec[:, 7] / (30.0 * n)


def S_hard_sphere(phi: float) -> float:
    """Long-wavelength structure factor of equilibrium hard spheres (Carnahan–Starling):
    S(0) = (1 − φ)⁴/(1 + 4φ + 4φ² − 4φ³ + φ⁴)."""
    return (1 - phi) ** 4 / (1 + 4 * phi + 4 * phi ** 2 - 4 * phi ** 3 + phi ** 4)


def mode_diagnostics(xv: np.ndarray, box: float, phi: float) -> tuple[float, float]:
    """Clustering / vortex indicators of one configuration on the modes k = 2π/L e_a.

    R_v = mean over a and the two transverse components b ≠ a of
          |Σ_j v_jb exp(−i k x_ja)|² / (N T)   (1 for uncorrelated velocities)
    R_n = mean over a of |Σ_j exp(−i k x_ja)|² / N
          (1 for Poisson points, as the random initial state; S_HS(0) < 1 for an
          equilibrium hard-sphere fluid; ≫ 1 for clusters)
    """
    x, v = xv[:, :3], xv[:, 3:]
    v = v - v.mean(axis=0)
    n = len(x)
    T = np.sum(v * v) / (3 * n)
    ph = np.exp(-2j * np.pi * x / box)          # (n, 3): e^{-ikx_a} for k along a
    rv, rn = [], []
    for a in range(3):
        rn.append(abs(ph[:, a].sum()) ** 2 / n)
        for b in range(3):
            if b != a:
                rv.append(abs(np.sum(v[:, b] * ph[:, a])) ** 2 / (n * T))
    return float(np.mean(rv)), float(np.mean(rn))


# ------------------------------------------------------------------------ analysis
@dataclass
class Analysis:
    t: np.ndarray             # s
    T: np.ndarray
    Tr: np.ndarray
    t_frames: np.ndarray
    R_v: np.ndarray
    R_n: np.ndarray
    onset_time: float | None  # s (None: none detected)
    fit: dict[str, Any] | None
    growth: float             # T^(-1/2)/T0^(-1/2) at the end


def onset(t_frames: np.ndarray, R_v: np.ndarray, R_n: np.ndarray, n: int) -> float | None:
    """Time of the first of two consecutive configurations with f_v = 4 R_v/N >
    ONSET_ENERGY_FRACTION (the coarse flow of the vortex/shear mode carries more than
    that share of the kinetic energy, so T is biased by as much) or R_n > ONSET_DENSITY
    (clusters); None: not detected."""
    hot = (4.0 * R_v / n > ONSET_ENERGY_FRACTION) | (R_n > ONSET_DENSITY)
    for i in range(len(hot) - 1):
        if hot[i] and hot[i + 1]:
            return float(t_frames[i])
    if len(hot) and hot[-1] and len(hot) == 1:
        return float(t_frames[-1])
    return None


def fit_window(t: np.ndarray, T: np.ndarray, T0: float, t_end: float) -> tuple[int, int]:
    """Indices [i0, i1) of the homogeneous window: from the first sample at which
    T^(−1/2) has grown by START_GROWTH (the velocity-distribution and the fastest part
    of the rotational–translational transient are over: a few collisions per particle)
    to the last sample before t_end (the onset, or the end of the run)."""
    y = 1.0 / np.sqrt(T / T0)
    i1 = int(np.searchsorted(t, t_end, side="right"))
    i0 = int(np.argmax(y >= START_GROWTH)) if np.any(y >= START_GROWTH) else i1
    return i0, i1


def fit_rate(t: np.ndarray, T: np.ndarray, i0: int, i1: int, d: float,
             segments: int = 8) -> dict[str, Any] | None:
    """Least-squares slope s of T^(−1/2) against t over [i0, i1) and s* = s d; the standard
    error from the scatter of the slopes of ``segments`` consecutive sub-windows."""
    if i1 - i0 < 4 * segments:
        return None
    tt, y = t[i0:i1], 1.0 / np.sqrt(T[i0:i1])
    s, c = np.polyfit(tt, y, 1)
    slopes = [np.polyfit(a, b, 1)[0] for a, b in
              zip(np.array_split(tt, segments), np.array_split(y, segments))]
    se = float(np.std(slopes, ddof=1) / math.sqrt(segments))
    resid = y - (s * tt + c)
    h = len(tt) // 2
    halves = [float(np.polyfit(tt[:h], y[:h], 1)[0] * d), float(np.polyfit(tt[h:], y[h:], 1)[0] * d)]
    return {"s_star_halves": halves, "s": float(s), "s_se": se, "s_star": float(s * d), "s_star_se": se * d,
            "intercept": float(c), "t_start": float(tt[0]), "t_end": float(tt[-1]),
            "max_rel_residual": float(np.max(np.abs(resid / y))),
            "samples": int(i1 - i0), "segments": segments}


def analyse(cp: CoolingPoint, cs: CoolingSettings, wd: Path, chunks: int) -> Analysis:
    par = contact(cp, cs)
    recs = np.vstack([read_samples(wd / f"samples_{k:04d}.dat")[(1 if k else 0):]
                      for k in range(chunks)])
    t = recs[:, 0] * par.dt
    T, Tr = temperatures(recs, cp.n_particles, cs.diameter)
    frames = []
    for k in range(chunks):
        frames += read_dump(wd / f"dump_{k:04d}.txt")
    tf, rv, rn = [], [], []
    seen = set()
    for step, xv in frames:
        if step in seen:
            continue
        seen.add(step)
        a, b = mode_diagnostics(xv, par.box, cp.state.phi)
        tf.append(step * par.dt)
        rv.append(a)
        rn.append(b)
    tf_a, rv_a, rn_a = np.array(tf), np.array(rv), np.array(rn)
    t_on = onset(tf_a, rv_a, rn_a, cp.n_particles)
    t_end = t_on if t_on is not None else float(t[-1])
    i0, i1 = fit_window(t, T, cs.T0, t_end)
    fit = fit_rate(t, T / cs.T0 * cs.T0, i0, i1, cs.diameter)
    if fit is not None:
        fit["growth_start"] = float(math.sqrt(cs.T0 / T[i0]))
        fit["growth_end"] = float(math.sqrt(cs.T0 / T[i1 - 1]))
        fit["Tr_over_T_start"] = float(Tr[i0] / T[i0])
        fit["Tr_over_T_end"] = float(Tr[i1 - 1] / T[i1 - 1])
    growth = float(math.sqrt(cs.T0 / T[-1]))
    return Analysis(t, T, Tr, tf_a, rv_a, rn_a, t_on, fit, growth)


def coarse(a: np.ndarray, n: int) -> list[float]:
    """Every len(a)//n-th value (instantaneous samples, not averages: T^(−1/2) is fitted)."""
    step = max(1, len(a) // n)
    return [float(f"{x:.6g}") for x in a[::step]]
