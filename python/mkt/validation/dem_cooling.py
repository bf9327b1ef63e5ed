"""DEM of homogeneous cooling (LIGGGHTS, the calibration's particles), resumable campaigns.

A cubic, orthogonal periodic box of N equal spheres, no shear, no gravity; the
contact model and particle properties of the shear calibration (docs/dem.md §2:
hooke/stiffness, kt/kn = 2/7, γt = 0, γn from e, dt = t_c/20), with the velocity
scale √T0 in place of γ̇d: kn* = kn/(ρs d T0) = 1e6.  Initial state: random
non-overlapping positions (mkt.dem.initial.random_packing), Gaussian translational
velocities with zero total momentum rescaled to T = T0 exactly, Gaussian angular
velocities rescaled to the rotational temperature T_r0 = rot_ratio · T0.

Temperatures per unit mass [m²/s²]:

    T   = (Σ|v|² − |Σv|²/N) / (3N)          translational
    T_r = I Σ|ω|² / (3 N m) = d² Σ|ω|²/(30 N)   rotational (I = m d²/10)

Cooling rate: Haff's law T^(−1/2)(t) = T0^(−1/2) + s t; s [1/m] is the slope of
T^(−1/2) [s/m] against t [s]; the scaled rate s* = s d is dimensionless (the model's
s* = K′δΓ/(3φ), mkt.validation.cooling).  Runs go in chunks (restart files), each
chunk analysed; a point stops when T^(−1/2) has grown by ``growth_target``, when the
onset of clustering / the vortex instability has been detected, or after
``max_chunks``.  See docs/validation.md.
"""
from __future__ import annotations

import datetime as _dt
import math
import platform
import re
import sys
import threading
import time
import tomllib
import zlib
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from ..dem import engine as _engine
from ..dem.initial import random_packing
from ..dem.inputs import REPO_ROOT, render
from ..dem.params import ContactParameters, RunSettings, StatePoint, is_prime, next_prime
from ..dem.store import atomic_write_json, read_json

SCHEMA = "mkt.validation.cooling.dem/1"
CAMPAIGN_FILE = REPO_ROOT / "dem_calibration" / "campaigns" / "validation" / "cooling.toml"
PROGRESS_VERSION = 1

# onset thresholds (see onset()): the fraction of the kinetic energy carried by the
# coarse transverse flow on the six modes k = ±2π/L e_a, f_v = 4 R_v/N (R_v = 1, f_v = 4/N
# for uncorrelated velocities), and the density mode R_n (1 for Poisson positions)
ONSET_ENERGY_FRACTION = 0.02
ONSET_DENSITY = 5.0
# the fit window starts once T^(-1/2)/T0^(-1/2) >= START_GROWTH
START_GROWTH = 1.2
# settings that may change between resumes (the others fix the trajectory)
STOPPING_RULES = ("growth_target", "max_chunks", "replicas")


@dataclass(frozen=True)
class CoolingSettings:
    """How one cooling point is simulated (SI units; defaults d = ρs = T0 = 1).

    n_particles:   default N (the grid may override it per point)
    kn_star:       kn/(ρs d T0)
    kt_over_kn:    kt/kn (2/7)
    dt_fraction:   dt/t_c
    diameter, density, T0: d [m], ρs [kg/m³], initial T [m²/s²]
    rot_ratio:     T_r0/T0
    growth_target: stop once T^(−1/2)/T0^(−1/2) reaches this
    chunks_planned: the planned run (from the Garzó–Dufty rate with eeff) is cut into
                   this many chunks
    max_chunks:    hard limit on chunks
    samples_per_chunk, dumps_per_chunk: sampling of T, T_r and of configurations
    skin_fraction: neighbour skin / d
    replicas:      independent runs per point (different seeds); s* is their mean
    equilibration_collisions: collisions per particle of the elastic, frictionless run
                   that relaxes the random packing before the cooling (0: none)
    """

    n_particles: int = 2048
    kn_star: float = 1.0e6
    kt_over_kn: float = 2.0 / 7.0
    dt_fraction: float = 0.05
    diameter: float = 1.0
    density: float = 1.0
    T0: float = 1.0
    rot_ratio: float = 1.0
    growth_target: float = 2.5
    chunks_planned: int = 4
    max_chunks: int = 10
    samples_per_chunk: int = 100
    dumps_per_chunk: int = 10
    skin_fraction: float = 0.2
    replicas: int = 3
    equilibration_collisions: float = 10.0

    def __post_init__(self) -> None:
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ValueError(f"{f.name} = {v!r} is invalid: expected a finite number")
            if f.type == "int" and not isinstance(v, int):
                raise ValueError(f"{f.name} = {v!r} is invalid: expected an integer")
        checks = [("n_particles", self.n_particles >= 8, "n_particles >= 8"),
                  ("kn_star", self.kn_star >= 1e4, "kn_star >= 1e4"),
                  ("kt_over_kn", self.kt_over_kn >= 0, "kt_over_kn >= 0"),
                  ("dt_fraction", 0 < self.dt_fraction <= 0.2, "0 < dt_fraction <= 0.2"),
                  ("diameter", self.diameter > 0, "diameter > 0"),
                  ("density", self.density > 0, "density > 0"),
                  ("T0", self.T0 > 0, "T0 > 0"),
                  ("rot_ratio", self.rot_ratio >= 0, "rot_ratio >= 0"),
                  ("growth_target", self.growth_target > 1.05, "growth_target > 1.05"),
                  ("chunks_planned", self.chunks_planned >= 1, "chunks_planned >= 1"),
                  ("max_chunks", self.max_chunks >= self.chunks_planned,
                   "max_chunks >= chunks_planned"),
                  ("samples_per_chunk", self.samples_per_chunk >= 10, "samples_per_chunk >= 10"),
                  ("dumps_per_chunk", self.dumps_per_chunk >= 1, "dumps_per_chunk >= 1"),
                  ("skin_fraction", self.skin_fraction > 0, "skin_fraction > 0"),
                  ("replicas", self.replicas >= 1, "replicas >= 1"),
                  ("equilibration_collisions", self.equilibration_collisions >= 0,
                   "equilibration_collisions >= 0")]
        for name, ok, valid in checks:
            if not ok:
                raise ValueError(f"{name} = {getattr(self, name)!r} is invalid: "
                                 f"valid range is {valid}")

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> "CoolingSettings":
        names = {f.name for f in fields(cls)}
        unknown = sorted(set(data) - names)
        if unknown:
            raise ValueError(f"unknown run setting(s) {unknown}: valid names are {sorted(names)}")
        return cls(**data)

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)


@dataclass(frozen=True)
class CoolingPoint:
    """A state point (φ, e, μ) with its particle number N."""

    state: StatePoint
    n_particles: int

    @property
    def key(self) -> str:
        return f"{self.state.key}_N{self.n_particles}"


def contact(cp: CoolingPoint, cs: CoolingSettings) -> ContactParameters:
    """The calibration's contact parameters with γ̇ → √T0/d (kn = kn* ρs d T0)."""
    rs = RunSettings(n_particles=cp.n_particles, kn_star=cs.kn_star, kt_over_kn=cs.kt_over_kn,
                     dt_fraction=cs.dt_fraction, diameter=cs.diameter, density=cs.density,
                     shear_rate=math.sqrt(cs.T0) / cs.diameter)
    return ContactParameters.derive(cp.state, rs)


def s_star_estimate(sp: StatePoint) -> float:
    """Planning estimate of s* = s d: Garzó–Dufty K/(3φ) (CS g0) with eeff of Eq. (22)."""
    from .. import model
    ee = float(model.eeff(sp.e, sp.mu))
    return float(model.K(sp.phi, ee, model.g_CS(sp.phi))) / (3.0 * sp.phi)


# ------------------------------------------------------------------------ campaign file
TOP_KEYS = {"name", "description", "output", "workdir", "seed", "workers", "grid", "run"}
GRID_KEYS = {"phi", "e", "mu", "n_particles"}


@dataclass
class CoolingCampaign:
    name: str
    path: Path
    points: list[CoolingPoint]
    settings: CoolingSettings
    output: Path
    workdir: Path
    seed: int = 10007
    description: str = ""
    raw: dict[str, Any] = field(default_factory=dict)

    def seed_for(self, cp: CoolingPoint) -> int:
        return next_prime(self.seed + zlib.crc32(cp.key.encode()) % 1_000_000)

    def result_path(self, cp: CoolingPoint) -> Path:
        return self.output / f"{cp.key}.json"

    def point_workdir(self, cp: CoolingPoint) -> Path:
        return self.workdir / cp.key


def load_campaign(path: str | Path = CAMPAIGN_FILE) -> CoolingCampaign:
    """Parse and validate a cooling campaign file (TOML); ValueError with a clear message."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"cooling campaign file {str(path)!r} not found")
    try:
        raw = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as exc:
        raise ValueError(f"campaign file {path}: malformed TOML: {exc}") from None
    unknown = sorted(set(raw) - TOP_KEYS)
    if unknown:
        raise ValueError(f"campaign file {path}: unknown key(s) {unknown}; valid keys are "
                         f"{sorted(TOP_KEYS)}")
    settings = CoolingSettings.from_dict(raw.get("run", {}))
    grids = raw.get("grid")
    if not grids:
        raise ValueError(f"campaign file {path}: no [[grid]] table with phi, e, mu")
    grids = [grids] if isinstance(grids, dict) else grids
    points: list[CoolingPoint] = []
    seen: set[str] = set()
    for g in grids:
        bad = sorted(set(g) - GRID_KEYS)
        if bad or not {"phi", "e", "mu"} <= set(g):
            raise ValueError(f"campaign file {path}: grid keys are phi, e, mu and optional "
                             f"n_particles (unknown {bad})")
        lst = lambda v: v if isinstance(v, list) else [v]  # noqa: E731
        n = g.get("n_particles", settings.n_particles)
        if isinstance(n, bool) or not isinstance(n, int) or n < 8:
            raise ValueError(f"grid n_particles = {n!r} is invalid: expected an integer >= 8")
        for phi in lst(g["phi"]):
            for e in lst(g["e"]):
                for mu in lst(g["mu"]):
                    cp = CoolingPoint(StatePoint(phi, e, mu), n)
                    if cp.state.key in seen:
                        raise ValueError(f"campaign file {path}: state {cp.state.key} "
                                         f"appears twice")
                    seen.add(cp.state.key)
                    points.append(cp)
    seed = raw.get("seed", 10007)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed <= 10000 or not is_prime(seed):
        raise ValueError(f"seed = {seed!r} is invalid: valid values are primes > 10000")
    name = raw.get("name", path.stem)
    out = Path(raw.get("output", f"data/validation/{name}"))
    out = out if out.is_absolute() else REPO_ROOT / "dem_calibration" / out
    wd = Path(raw.get("workdir", f"runs/validation/{name}"))
    wd = wd if wd.is_absolute() else REPO_ROOT / wd
    # frictionless points first (the engine check against Garzó–Dufty), then cheapest
    # first (planned particle-steps ~ N / s*: dense, inelastic points cool fastest)
    points.sort(key=lambda c: (c.state.mu > 0, c.n_particles / s_star_estimate(c.state)))
    return CoolingCampaign(name=name, path=path, points=points, settings=settings, output=out,
                           workdir=wd, seed=seed, description=str(raw.get("description", "")),
                           raw=raw)


# ------------------------------------------------------------------------ initial state
def initial_state(cp: CoolingPoint, cs: CoolingSettings, box: float, seed: int
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Positions [m], velocities [m/s] (T = T0, Σv = 0), angular velocities [1/s] (T_r0)."""
    x = random_packing(cp.n_particles, box, cs.diameter, seed)
    rng = np.random.default_rng(seed + 1)
    v = rng.normal(0.0, 1.0, x.shape)
    v -= v.mean(axis=0)
    v *= math.sqrt(cs.T0 / (np.sum(v * v) / (3 * len(v))))
    w = rng.normal(0.0, 1.0, x.shape)
    if cs.rot_ratio > 0:
        # T_r = d² Σ|ω|²/(30 N)
        w *= math.sqrt(cs.rot_ratio * cs.T0 * 30.0 / cs.diameter ** 2 / np.mean(np.sum(w * w, 1)))
    else:
        w[:] = 0.0
    return x, v, w


def write_data_file(path: Path, x: np.ndarray, v: np.ndarray, w: np.ndarray, box: float,
                    diameter: float, density: float) -> None:
    """LIGGGHTS ``atom_style sphere`` data file, orthogonal box, with angular velocities."""
    n = len(x)
    ids = np.arange(1, n + 1)
    head = ["LIGGGHTS data file: mkt homogeneous cooling initial state", "", f"{n} atoms",
            "1 atom types", "", f"0.0 {box:.17g} xlo xhi", f"0.0 {box:.17g} ylo yhi",
            f"0.0 {box:.17g} zlo zhi", "", "Atoms", ""]
    atoms = np.column_stack([ids, np.ones(n), np.full(n, diameter), np.full(n, density), x])
    with open(path, "w") as fh:
        fh.write("\n".join(head) + "\n")
        np.savetxt(fh, atoms, fmt=["%d", "%d", "%.17g", "%.17g", "%.17g", "%.17g", "%.17g"])
        fh.write("\nVelocities\n\n")
        np.savetxt(fh, np.column_stack([ids, v, w]), fmt=["%d"] + ["%.17g"] * 6)


def _g(x: float) -> str:
    return f"{x:.17g}"


def cooling_script(cp: CoolingPoint, cs: CoolingSettings, par: ContactParameters, *,
                   chunk: int, nsteps: int, sample_every: int, dump_every: int,
                   equilibrate: bool = False) -> str:
    """Input script of one chunk (chunk 0 reads init.data, later ones the last restart).

    ``equilibrate``: the elastic, frictionless run (γn = 0, μ = 0) from packing.data
    that relaxes the random packing's structure before the cooling starts.
    """
    procs = "* * *"
    if equilibrate:
        state = render("start.in", data_file="packing.data", processors=procs)
        pair = render("pair_start.in")
        tag = "equil"
    elif chunk == 0:
        state = render("start.in", data_file="init.data", processors=procs)
        pair = render("pair_start.in")
    else:
        state = render("continue.in", restart_in=f"restart_{chunk - 1:04d}.bin",
                       processors=procs)
        pair = render("pair_continue.in")
    if not equilibrate:
        tag = f"{chunk:04d}"
    sp = cp.state
    return render("cooling.in", phi=sp.phi, e=1.0 if equilibrate else sp.e,
                  mu=_g(0.0 if equilibrate else sp.mu), chunk_index=tag,
                  state_commands=state, pair_commands=pair,
                  skin=_g(cs.skin_fraction * cs.diameter), kn=_g(par.kn), kt=_g(par.kt),
                  gamman=_g(0.0 if equilibrate else par.gamman), dt=_g(par.dt),
                  sample_every=sample_every, samples_file=f"samples_{tag}.dat",
                  dump_every=dump_every, dump_file=f"dump_{tag}.txt",
                  thermo_every=max(nsteps // 10, 1), nsteps=nsteps,
                  restart_out=f"restart_{tag}.bin")


def equilibration_steps(cp: CoolingPoint, cs: CoolingSettings, par: ContactParameters) -> int:
    """Steps of the elastic equilibration: ``equilibration_collisions`` per particle at the
    Enskog collision frequency ω = (24/√π) φ g0(CS) √T0/d."""
    from .. import model
    omega = 24.0 / math.sqrt(math.pi) * cp.state.phi * float(model.g_CS(cp.state.phi)) \
        * math.sqrt(cs.T0) / cs.diameter
    return max(100, int(round(cs.equilibration_collisions / omega / par.dt)))


# ------------------------------------------------------------------------ reading output
def read_samples(path: Path) -> np.ndarray:
    """fix ave/time file: columns step, Σvx², Σvy², Σvz², Σvx, Σvy, Σvz, Σ|ω|², Pc_xx,yy,zz."""
    rows = [ln.split() for ln in open(path) if ln.strip() and not ln.lstrip().startswith("#")]
    a = np.array(rows, dtype=float).reshape(-1, 11)
    return a


def read_dump(path: Path) -> list[tuple[int, np.ndarray]]:
    """Frames of a ``dump custom id x y z vx vy vz`` file: (step, (n, 6) array)."""
    frames = []
    with open(path) as fh:
        lines = fh.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            j = i + 9  # after "ITEM: ATOMS ..."
            data = np.array([ln.split() for ln in lines[j:j + n]], dtype=float)
            frames.append((step, data[:, 1:7]))
            i = j + n
        else:
            i += 1
    return frames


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


# ------------------------------------------------------------------------ one point
class PointInterrupted(Exception):
    pass


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


def _cleanup(wd: Path, done: int) -> None:
    for f in wd.iterdir():
        m = re.match(r"^(chunk|samples|restart|dump)_(\d{4})\.", f.name)
        if not m:
            continue
        k = int(m.group(2))
        if k >= done or (m.group(1) == "restart" and k < done - 1):
            f.unlink(missing_ok=True)


class _ReplicaFailed(Exception):
    def __init__(self, message: str, log_tail: str = ""):
        super().__init__(message)
        self.log_tail = log_tail


def _run_replica(cp: CoolingPoint, cs: CoolingSettings, seed: int, wd: Path, engine: Path, *,
                 stop: threading.Event | None, log) -> tuple[dict[str, Any], int, str, Analysis]:
    """Run (or resume) one replica in wd; returns (progress, steps per chunk, stop reason,
    analysis).  Raises _ReplicaFailed, PointInterrupted."""
    wd.mkdir(parents=True, exist_ok=True)
    par = contact(cp, cs)
    _engine.kill_stale(wd / "engine.pid")
    s_est = s_star_estimate(cp.state) / cs.diameter  # 1/m
    t_plan = (cs.growth_target - 1.0) / (s_est * math.sqrt(cs.T0))
    nsteps = max(1000, int(round(t_plan / cs.chunks_planned / par.dt)))
    sample_every = max(1, nsteps // cs.samples_per_chunk)
    nsteps = sample_every * cs.samples_per_chunk
    dump_every = nsteps // cs.dumps_per_chunk
    identity = {"state": asdict(cp.state), "n_particles": cp.n_particles, "seed": seed,
                "settings": {k: v for k, v in cs.to_dict().items() if k not in STOPPING_RULES},
                "nsteps": nsteps, "version": PROGRESS_VERSION}
    pf = wd / "progress.json"
    prog = read_json(pf) if pf.exists() else {}
    if prog and prog.get("identity") != identity:
        raise ValueError(f"work directory {wd} holds a run with other settings "
                         f"({prog.get('identity')}); delete it to start this point over")
    if not prog:
        prog = {"identity": identity, "chunks_done": 0, "wall_time": 0.0, "started": _now()}
        atomic_write_json(pf, prog)
    _cleanup(wd, prog["chunks_done"])
    while True:
        k = prog["chunks_done"]
        if k > 0:
            an = analyse(cp, cs, wd, k)
            if not np.all(np.isfinite(an.T)) or np.any(an.T <= 0):
                raise _ReplicaFailed("non-finite or non-positive temperature (diverged)")
            if an.onset_time is not None:
                return prog, nsteps, "onset of clustering/vortex detected", an
            if an.growth >= cs.growth_target:
                return prog, nsteps, "growth target reached", an
            if k >= cs.max_chunks:
                return prog, nsteps, "chunk budget spent", an
        if stop is not None and stop.is_set():
            raise PointInterrupted(cp.key)
        if k == 0:
            _equilibrated_start(cp, cs, par, seed, wd, engine, prog, stop)
        script = wd / f"chunk_{k:04d}.in"
        script.write_text(cooling_script(cp, cs, par, chunk=k, nsteps=nsteps,
                                         sample_every=sample_every, dump_every=dump_every))
        out = wd / f"chunk_{k:04d}.out"
        res = _engine.run_engine(script, wd, engine=engine, output=out, stop=stop)
        if res.interrupted:
            raise PointInterrupted(cp.key)
        text = out.read_text(errors="replace")
        errs = [ln for ln in text.splitlines() if ln.startswith("ERROR")]
        if res.returncode != 0 or errs:
            raise _ReplicaFailed(f"engine failed (exit {res.returncode}): "
                                 f"{errs[0] if errs else ''}", _engine.tail(out))
        n_rec = len(read_samples(wd / f"samples_{k:04d}.dat"))
        # fix ave/time also writes the chunk's first step (a duplicate for k > 0)
        if n_rec != cs.samples_per_chunk + 1:
            raise _ReplicaFailed(f"chunk {k} wrote {n_rec} samples, expected "
                                 f"{cs.samples_per_chunk + 1}", _engine.tail(out))
        if f"{cp.n_particles}" not in text.split("Loop time")[0].splitlines()[-1]:
            raise _ReplicaFailed("atoms lost", _engine.tail(out))
        prog["chunks_done"] = k + 1
        prog["wall_time"] += res.wall_time
        atomic_write_json(pf, prog)
        _cleanup(wd, k + 1)
        if log:
            log(f"{cp.key} {wd.name}: chunk {k + 1} done ({res.wall_time:.0f} s)")


def _equilibrated_start(cp: CoolingPoint, cs: CoolingSettings, par: ContactParameters,
                        seed: int, wd: Path, engine: Path, prog: dict[str, Any],
                        stop: threading.Event | None) -> None:
    """init.data: the random packing relaxed by an elastic, frictionless run, then the
    velocities rescaled to T0 (zero momentum) and fresh angular velocities (T_r0)."""
    x, v, w = initial_state(cp, cs, par.box, seed)
    n_eq = equilibration_steps(cp, cs, par) if cs.equilibration_collisions > 0 else 0
    if n_eq:
        write_data_file(wd / "packing.data", x, v, 0 * w, par.box, cs.diameter, cs.density)
        n_eq = (n_eq // 100 + 1) * 100
        script = wd / "equil.in"
        script.write_text(cooling_script(cp, cs, par, chunk=0, nsteps=n_eq, sample_every=n_eq // 100,
                                         dump_every=n_eq, equilibrate=True))
        out = wd / "equil.out"
        res = _engine.run_engine(script, wd, engine=engine, output=out, stop=stop)
        if res.interrupted:
            raise PointInterrupted(cp.key)
        if res.returncode != 0 or "ERROR" in out.read_text(errors="replace"):
            raise _ReplicaFailed(f"equilibration run failed (exit {res.returncode})",
                                 _engine.tail(out))
        step, xv = read_dump(wd / "dump_equil.txt")[-1]
        x = np.mod(xv[:, :3], par.box)
        v = xv[:, 3:] - xv[:, 3:].mean(axis=0)
        v *= math.sqrt(cs.T0 / (np.sum(v * v) / (3 * len(v))))
        prog["equilibration"] = {"steps": n_eq, "wall_time_s": round(res.wall_time, 2),
                                 "collisions_per_particle": cs.equilibration_collisions}
        prog["wall_time"] += res.wall_time
    write_data_file(wd / "init.data", x, v, w, par.box, cs.diameter, cs.density)


def run_point(cp: CoolingPoint, cs: CoolingSettings, seed: int, wd: Path, *,
              campaign: str = "", stop: threading.Event | None = None,
              log=None) -> dict[str, Any]:
    """Run (or resume) the ``replicas`` independent runs of one point (seeds seed, next
    primes) and combine them: s* = mean of the replica slopes, its standard error from
    their scatter (the within-run segment errors are kept beside it).  Returns the result
    record (status done or failed)."""
    engine = _engine.find_engine()
    par = contact(cp, cs)
    reps: list[dict[str, Any]] = []
    s_ = seed
    for r in range(cs.replicas):
        rwd = wd / f"rep{r}"
        try:
            prog, nsteps, reason, an = _run_replica(cp, cs, s_, rwd, engine, stop=stop, log=log)
        except _ReplicaFailed as exc:
            prog = read_json(rwd / "progress.json") if (rwd / "progress.json").exists() else {}
            return _failed(cp, cs, par, seed, campaign, engine, reps,
                           f"replica {r}: {exc}", exc.log_tail)
        reps.append(_replica_record(cp, cs, s_, prog, nsteps, reason, an))
        s_ = next_prime(s_ + 1)
    fits = [r["fit"] for r in reps]
    if any(f is None for f in fits):
        return _failed(cp, cs, par, seed, campaign, engine, reps,
                       "no homogeneous window long enough to fit in replica "
                       f"{[i for i, f in enumerate(fits) if f is None]} (onset too early)", "")
    s = np.array([f["s_star"] for f in fits])
    wall = sum(r["wall_time_s"] for r in reps)
    steps = sum(r["steps"] for r in reps)
    onsets = [r["onset_time_star"] for r in reps if r["onset_time_star"] is not None]
    return {
        "schema": SCHEMA, "status": "done", "campaign": campaign, "key": cp.key,
        "state": asdict(cp.state), "box": {"N": cp.n_particles, "L_over_d": par.box / cs.diameter},
        "s_star": float(s.mean()),
        "s_star_se": float(s.std(ddof=1) / math.sqrt(len(s))) if len(s) > 1
        else float(fits[0]["s_star_se"]),
        "s_star_se_within": float(math.sqrt(sum(f["s_star_se"] ** 2 for f in fits)) / len(fits)),
        "onset_time_star": min(onsets) if onsets else None,
        "onset_replicas": len(onsets),
        "replicas": reps,
        "metadata": _metadata(cp, cs, par, seed, engine, wall, steps),
    }


def _metadata(cp, cs, par, seed, engine, wall: float, steps: int) -> dict[str, Any]:
    return {"engine": str(engine), "engine_version": _engine.engine_version(str(engine)),
            "host": platform.node(), "python": platform.python_version(), "finished": _now(),
            "wall_time_s": round(wall, 2), "steps": steps,
            "particle_steps_per_s": steps * cp.n_particles / wall if wall > 0 else None,
            "seed": seed, "contact": par.to_dict(), "settings": cs.to_dict(),
            "onset_thresholds": {"energy_fraction": ONSET_ENERGY_FRACTION, "R_n": ONSET_DENSITY},
            "fit_start_growth": START_GROWTH,
            "units": "t* = t sqrt(T0)/d, T* = T/T0, s* = s d (s = dT^(-1/2)/dt)"}


def _failed(cp, cs, par, seed, campaign, engine, reps, error: str, log_tail: str
            ) -> dict[str, Any]:
    return {"schema": SCHEMA, "status": "failed", "campaign": campaign, "key": cp.key,
            "state": asdict(cp.state), "box": {"N": cp.n_particles,
                                               "L_over_d": par.box / cs.diameter},
            "error": error, "log_tail": log_tail, "replicas": reps,
            "metadata": _metadata(cp, cs, par, seed, engine,
                                  sum(r["wall_time_s"] for r in reps),
                                  sum(r["steps"] for r in reps))}


def _replica_record(cp, cs, seed, prog, nsteps, reason, an: Analysis) -> dict[str, Any]:
    sc = math.sqrt(cs.T0) / cs.diameter
    fit = an.fit
    if fit is not None:  # times in t*
        fit = dict(fit)
        for k in ("t_start", "t_end"):
            fit[k + "_star"] = fit.pop(k) * sc
        fit.pop("s"), fit.pop("s_se")
        fit["intercept_star"] = fit.pop("intercept") * math.sqrt(cs.T0)
    return {
        "seed": seed, "stop_reason": reason, "chunks": prog.get("chunks_done", 0),
        "steps": prog.get("chunks_done", 0) * nsteps
        + prog.get("equilibration", {}).get("steps", 0),
        "equilibration": prog.get("equilibration"),
        "wall_time_s": round(prog.get("wall_time", 0.0), 2),
        "started": prog.get("started"),
        "onset_time_star": an.onset_time * sc if an.onset_time is not None else None,
        "growth_end": an.growth,
        "fit": fit,
        "s_star": fit["s_star"] if fit else None,
        # t* = t sqrt(T0)/d, T* = T/T0 (instantaneous samples, thinned)
        "series": {"t_star": coarse(an.t * sc, 200), "T_star": coarse(an.T / cs.T0, 200),
                   "Tr_star": coarse(an.Tr / cs.T0, 200)},
        "frames": {"t_star": [round(float(x) * sc, 6) for x in an.t_frames],
                   "R_v": [round(float(x), 4) for x in an.R_v],
                   "R_n": [round(float(x), 4) for x in an.R_n]},
    }


# ------------------------------------------------------------------------ campaign run
def point_status(c: CoolingCampaign, cp: CoolingPoint) -> str:
    rp = c.result_path(cp)
    if rp.exists():
        try:
            return read_json(rp).get("status", "pending")
        except Exception:
            return "pending"
    return "pending"


def run_campaign(c: CoolingCampaign, *, retry_failed: bool = False, progress: bool = True,
                 stop: threading.Event | None = None) -> dict[str, int]:
    """Run every pending point (one at a time); finished points are skipped, each result
    written atomically once.  SIGINT/SIGTERM stop after keeping the completed chunks."""
    from tqdm import tqdm

    from ..errors import Locked

    stop = stop or threading.Event()
    todo = [p for p in c.points
            if point_status(c, p) == "pending" or (retry_failed and point_status(c, p) == "failed")]
    counts = {"done": 0, "failed": 0, "skipped": len(c.points) - len(todo), "interrupted": 0}

    def log(msg: str) -> None:
        print(f"{_dt.datetime.now():%Y-%m-%d %H:%M:%S} {msg}", file=sys.stderr, flush=True)

    lock = _lock(c.workdir / "campaign.lock")
    if lock is None:
        raise Locked(f"cooling campaign {c.name} is already being run by another process "
                     f"(lock {c.workdir / 'campaign.lock'})")
    old = _install_signal_handlers(stop)
    try:
        c.output.mkdir(parents=True, exist_ok=True)
        bar = tqdm(total=len(todo), desc=f"cooling {c.name}", unit="pt", disable=not progress,
                   file=sys.stderr)
        for cp in todo:
            if stop.is_set():
                counts["interrupted"] = 1
                break
            bar.set_postfix_str(cp.key)
            log(f"{cp.key}: start (N = {cp.n_particles}, L/d = "
                f"{contact(cp, c.settings).box / c.settings.diameter:.1f})")
            try:
                res = run_point(cp, c.settings, c.seed_for(cp), c.point_workdir(cp),
                                campaign=c.name, stop=stop, log=None if progress else log)
            except PointInterrupted:
                counts["interrupted"] = 1
                break
            except Exception as exc:  # a bug or bad work directory: record it, go on
                import traceback
                res = {"schema": SCHEMA, "status": "failed", "campaign": c.name, "key": cp.key,
                       "state": asdict(cp.state), "error": f"{type(exc).__name__}: {exc}",
                       "log_tail": traceback.format_exc(limit=8)}
            atomic_write_json(c.result_path(cp), res)
            counts[res["status"]] += 1
            bar.update(1)
            if res["status"] == "done":
                log(f"{cp.key}: done s* = {res['s_star']:.4g} +- {res['s_star_se']:.2g}, "
                    f"onset t* = {res['onset_time_star']}, "
                    f"{res['metadata']['wall_time_s']:.0f} s, "
                    f"{res['metadata']['particle_steps_per_s']:.3g} particle-steps/s")
            else:
                log(f"{cp.key}: FAILED {res.get('error')}")
        bar.close()
    finally:
        _restore_signal_handlers(old)
        lock.close()
    return counts


def _lock(path: Path):
    """An exclusive flock on ``path`` (the open file; closing it releases), or None if
    another process holds it."""
    import fcntl
    import os
    path.parent.mkdir(parents=True, exist_ok=True)
    fh = open(path, "a+")
    try:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        fh.close()
        return None
    fh.seek(0)
    fh.truncate()
    fh.write(f"{os.getpid()}\n")
    fh.flush()
    return fh


def _install_signal_handlers(stop: threading.Event):
    """SIGINT/SIGTERM set ``stop`` (engines are stopped, completed chunks kept); a second
    signal raises KeyboardInterrupt.  Only from the main thread."""
    import signal
    if threading.current_thread() is not threading.main_thread():
        return None

    def handler(signum, frame):
        if stop.is_set():
            raise KeyboardInterrupt
        stop.set()
        print(f"\ncooling campaign: {signal.Signals(signum).name} received: stopping "
              f"(completed chunks are kept; run again to resume)", file=sys.stderr)

    old = {s_: signal.getsignal(s_) for s_ in (signal.SIGINT, signal.SIGTERM)}
    for s_ in old:
        signal.signal(s_, handler)
    return old


def _restore_signal_handlers(old) -> None:
    import signal
    if old:
        for s_, h in old.items():
            signal.signal(s_, h)


def load_results(output: Path, include_failed: bool = False) -> list[dict[str, Any]]:
    """Committed point records (failed ones left out unless asked)."""
    out = []
    for f in sorted(Path(output).glob("*.json")):
        d = read_json(f)
        if d.get("schema") != SCHEMA:
            continue
        if d.get("status") == "done" or include_failed:
            out.append(d)
    return out


def main(argv: list[str] | None = None) -> int:
    """``python -m mkt.validation.dem_cooling [campaign.toml] [--no-progress] [--retry-failed]``"""
    import argparse
    ap = argparse.ArgumentParser(prog="mkt-validation-dem-cooling")
    ap.add_argument("campaign", nargs="?", default=str(CAMPAIGN_FILE))
    ap.add_argument("--no-progress", action="store_true")
    ap.add_argument("--retry-failed", action="store_true")
    a = ap.parse_args(argv)
    c = load_campaign(a.campaign)
    t0 = time.monotonic()
    counts = run_campaign(c, retry_failed=a.retry_failed, progress=not a.no_progress)
    print(f"cooling campaign {c.name}: {counts} in {time.monotonic() - t0:.0f} s", file=sys.stderr)
    return 130 if counts["interrupted"] else 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
